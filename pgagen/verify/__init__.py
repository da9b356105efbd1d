"""Stage 6 (verify): compile and run emitted kernels against the reference."""
