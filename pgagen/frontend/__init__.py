"""Stage 1 (parse): the expression parser and the spec schema."""
