"""``jupyter-book`` with a doctree folder of the caller's choosing.

``jupyter-book build`` keeps Sphinx's environment and doctrees in ``_build/.doctrees`` for
every builder. ``make book`` runs the HTML and the LaTeX builds side by side after a small
edit, and two Sphinx processes must not share one environment (each would pickle it over the
other's), so the LaTeX build keeps its own (``_build/.doctrees-latex``). Jupyter Book 1 has no
option for it: this passes ``doctreedir`` to its ``build_sphinx`` and otherwise runs the
``jupyter-book`` command line unchanged.

Usage: ``python scripts/jb_build.py --doctrees=_build/.doctrees-latex build . --builder pdflatex``
"""

from __future__ import annotations

import functools
import sys
from pathlib import Path


def main(argv: list[str]) -> int:
    if not argv or not argv[0].startswith("--doctrees="):
        print("usage: jb_build.py --doctrees=DIR <jupyter-book arguments>", file=sys.stderr)
        return 2
    doctrees = Path(argv[0].split("=", 1)[1]).resolve()
    import jupyter_book.sphinx
    from jupyter_book.cli.main import main as cli

    # jupyter_book.cli.main.build imports build_sphinx from this module when it runs
    jupyter_book.sphinx.build_sphinx = functools.partial(
        jupyter_book.sphinx.build_sphinx, doctreedir=str(doctrees)
    )
    return cli(argv[1:], prog_name="jupyter-book", standalone_mode=True) or 0


if __name__ == "__main__":
    raise SystemExit(main(sys.argv[1:]))
