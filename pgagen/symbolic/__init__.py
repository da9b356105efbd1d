"""Stage 2 (derive, values): symbolic multivectors and their products."""
