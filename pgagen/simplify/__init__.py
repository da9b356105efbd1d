"""Stage 3 (simplify): sandwich rewrites and the normalization ideal."""
