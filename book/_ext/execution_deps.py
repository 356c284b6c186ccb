"""Sphinx extension: a notebook page is read again whenever its notebook is executed again.

Sphinx reads a page again when its source file or a file it depends on is newer than the
page's doctree. After an edit of the library or the data, ``make book`` clears the execution
cache and executes every notebook again (``scripts/cache_key.py``, ``scripts/execute_book.py``)
while the notebooks' sources stay as they were: a page read again only through the images it
depended on, and a notebook page without images (the landing page, the audit, chapter 11)
kept the outputs of the previous library in the HTML and the PDF.

So each notebook page depends on its executed notebooks in jupyter-cache
(``.jupyter_cache/executed/<hash>/base.ipynb``, every record stored for its source): executing
the notebook again rewrites that file, clearing the cache removes it, and either makes Sphinx
read the page again.
"""

from __future__ import annotations

from pathlib import Path

from docutils import nodes
from sphinx.application import Sphinx

#: jupyter-cache keeps one engine per cache folder (opening one per page would cost a connection)
_CACHES: dict[str, object] = {}


def executed_notebooks(cache_path: str | Path, source: str | Path) -> list[Path]:
    """The executed notebooks jupyter-cache holds for the notebook ``source`` (existing files)."""
    cache_path = Path(cache_path)
    if not (cache_path / "global.db").is_file():
        return []
    from jupyter_cache import get_cache
    from jupyter_cache.cache.db import NbCacheRecord

    if str(cache_path) not in _CACHES:
        _CACHES[str(cache_path)] = get_cache(str(cache_path))
    cache = _CACHES[str(cache_path)]
    records = NbCacheRecord.records_from_uri(str(Path(source).resolve()), cache.db)
    files = (cache_path / "executed" / r.hashkey / "base.ipynb" for r in records)
    return sorted(f for f in files if f.is_file())


def _note_executed_notebooks(app: Sphinx, doctree: nodes.document) -> None:
    env = app.env
    config = getattr(env, "mystnb_config", None)
    if config is None or not config.execution_cache_path:
        return
    for path in executed_notebooks(config.execution_cache_path, env.doc2path(env.docname)):
        env.note_dependency(str(path))


def setup(app: Sphinx) -> dict[str, object]:
    app.connect("doctree-read", _note_executed_notebooks)
    return {"parallel_read_safe": True, "parallel_write_safe": True}
