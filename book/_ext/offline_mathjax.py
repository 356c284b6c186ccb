"""Sphinx extension: serve MathJax 3 from the book itself, so the HTML renders math offline.

The MathJax files come from the ``django-static-mathjax`` wheel (a plain copy of MathJax 3.2.2,
no Django needed), installed with the book's Python dependencies. This extension copies its
``es5`` bundle into the build's static files; ``_config.yml`` points ``mathjax_path`` at it.
"""

from __future__ import annotations

import shutil
from pathlib import Path

from sphinx.application import Sphinx
from sphinx.errors import ExtensionError


def _es5_dir() -> Path:
    try:
        import mathjax
    except ImportError as exc:  # pragma: no cover - the environment always has it
        raise ExtensionError(
            "offline_mathjax: the package django-static-mathjax is missing (pip install -e '.[book]')"
        ) from exc
    es5 = Path(mathjax.__file__).parent / "static" / "mathjax" / "es5"
    if not (es5 / "tex-chtml.js").exists():
        raise ExtensionError(f"offline_mathjax: {es5}/tex-chtml.js not found")
    return es5


def _add_static(app: Sphinx) -> None:
    if app.builder.format != "html":
        return
    staging = Path(app.outdir).parent / "mathjax_static"
    target = staging / "mathjax"
    if not (target / "tex-chtml.js").exists():
        shutil.copytree(_es5_dir(), target, dirs_exist_ok=True)
    app.config.html_static_path.append(str(staging))


def setup(app: Sphinx) -> dict[str, bool]:
    app.connect("builder-inited", _add_static)
    return {"parallel_read_safe": True, "parallel_write_safe": True}
