"""``python -m pgagen``: the command line (:mod:`pgagen.cli`)."""

from pgagen.cli import main

raise SystemExit(main())
