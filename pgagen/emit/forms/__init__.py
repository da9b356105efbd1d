"""Emit: the form registry (docs/design.md §7) — one module per kernel form, language-neutral."""
