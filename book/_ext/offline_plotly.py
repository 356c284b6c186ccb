"""Sphinx extension: serve plotly.js from the book itself, so the explorable figures work offline.

The explorable figures (``ctlib.figures.interactive``) emit a ``<div>`` and a script calling
``Plotly.newPlot``; they never load plotly.js themselves and never point at a CDN. This
extension copies the ``plotly.min.js`` that ships inside the plotly wheel (the same version
that wrote the figures) into the HTML build's static files and adds it, once, to the pages
that hold such a figure (Sphinx lets ``add_js_file`` act on one page when it is called from
``html-page-context``). Other pages do not load the 5 MB script. Other builders (the PDF)
take the figures' static PNG instead (``nb_mime_priority_overrides`` in ``_config.yml``).
"""

from __future__ import annotations

import shutil
from pathlib import Path
from typing import Any

from sphinx.application import Sphinx
from sphinx.errors import ExtensionError

#: name of the script in ``_static``
SCRIPT = "plotly.min.js"
#: class of the ``<div>`` that plotly.io.to_html writes for every figure
MARKER = "plotly-graph-div"


def _bundled_js() -> Path:
    try:
        import plotly
    except ImportError as exc:  # pragma: no cover - plotly is a dependency of ctlib
        raise ExtensionError("offline_plotly: the package plotly is missing") from exc
    js = Path(plotly.__file__).parent / "package_data" / SCRIPT
    if not js.is_file():
        raise ExtensionError(f"offline_plotly: {js} not found in the plotly wheel")
    return js


def _add_static(app: Sphinx) -> None:
    if app.builder.format != "html":
        return
    source = _bundled_js()
    staging = Path(app.outdir).parent / "plotly_static"
    target = staging / SCRIPT
    if not target.exists() or target.stat().st_size != source.stat().st_size:
        staging.mkdir(parents=True, exist_ok=True)
        tmp = target.with_suffix(".tmp")
        shutil.copyfile(source, tmp)
        tmp.replace(target)  # atomic: a reader never sees half a file
    app.config.html_static_path.append(str(staging))


def _add_script(
    app: Sphinx, pagename: str, templatename: str, context: dict[str, Any], doctree: Any
) -> None:
    if app.builder.format == "html" and MARKER in context.get("body", ""):
        app.add_js_file(SCRIPT)


def setup(app: Sphinx) -> dict[str, bool]:
    app.connect("builder-inited", _add_static)
    app.connect("html-page-context", _add_script)
    return {"parallel_read_safe": True, "parallel_write_safe": True}
