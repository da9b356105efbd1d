"""Shared test settings: the guided tour's transcribed tables live in the repository (tests/data/).

Figure 1 (the 3D Cayley table) and Table 4 (the 3D Hodge duals) of Dorst & De Keninck (2022)
are facts from the paper, transcribed as JSON; the tests read nothing outside the checkout.
"""

from __future__ import annotations

from pathlib import Path

PAPER_DATA = Path(__file__).resolve().parent / "data"
