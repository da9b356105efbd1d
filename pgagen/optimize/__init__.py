"""Stage 4 (optimize): straight-line programs, shaping, factoring, CSE, op counts."""
