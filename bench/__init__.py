"""pgagen's benchmark harness (behind `pgagen bench`; see bench/harness.py).

Loaded by :mod:`pgagen.bench` from the ``bench/`` folder beside the ``pgagen`` package (a
source checkout or editable install), or from ``$PGAGEN_BENCH_DIR``; it is not installed as
a package of its own.  Run directly with ``python -m bench`` from the repository root.
"""
