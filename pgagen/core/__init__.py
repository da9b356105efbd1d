"""Stage 0: the algebra, polynomials, profiles and the kind registry."""
