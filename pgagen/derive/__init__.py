"""Stage 2-3 (derive): evaluation of a parsed expression, closed forms."""
