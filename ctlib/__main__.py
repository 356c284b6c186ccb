"""``python -m ctlib``: the command line (see :mod:`ctlib.cli`)."""

from ctlib.cli import main

if __name__ == "__main__":
    raise SystemExit(main())
