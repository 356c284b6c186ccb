"""The book build's helpers: pages follow re-execution, the notebook scan, the LaTeX build."""

from __future__ import annotations

import importlib.util
import os
import sys
from pathlib import Path

import nbformat
import pytest

ROOT = Path(__file__).resolve().parents[2]


def _load(name: str, path: Path):
    spec = importlib.util.spec_from_file_location(name, path)
    module = importlib.util.module_from_spec(spec)
    sys.modules.setdefault(name, module)
    spec.loader.exec_module(module)
    return module


deps = _load("execution_deps", ROOT / "book" / "_ext" / "execution_deps.py")


def _cache_notebook(cache_dir: Path, source: Path, value: int) -> None:
    from jupyter_cache import get_cache
    from jupyter_cache.base import CacheBundleIn

    nb = nbformat.v4.new_notebook(cells=[nbformat.v4.new_code_cell("x = 1")])
    nb.cells[0].outputs = [nbformat.v4.new_output("stream", text=f"{value}\n")]
    get_cache(str(cache_dir)).cache_notebook_bundle(
        CacheBundleIn(nb, str(source.resolve())), check_validity=False, overwrite=True
    )


def test_a_page_depends_on_its_executed_notebook(tmp_path):
    """Executing the notebook again rewrites the file the page depends on; clearing removes it."""
    source = tmp_path / "chapter.py"
    source.write_text("# %%\nx = 1\n")
    cache_dir = tmp_path / ".jupyter_cache"
    assert deps.executed_notebooks(cache_dir, source) == []  # no cache yet
    _cache_notebook(cache_dir, source, 1)
    (first,) = deps.executed_notebooks(cache_dir, source)
    assert first.is_file() and first.name == "base.ipynb"
    assert deps.executed_notebooks(cache_dir, tmp_path / "other.py") == []
    os.utime(first, ns=(1, 1))  # as if executed long ago
    _cache_notebook(cache_dir, source, 2)  # executed again (a library edit): same code cells
    (again,) = deps.executed_notebooks(cache_dir, source)
    assert again == first and again.stat().st_mtime_ns > 1  # newer: Sphinx reads the page again


def _execute_book(root: Path, monkeypatch):
    module = _load("execute_book_under_test", ROOT / "scripts" / "execute_book.py")
    monkeypatch.setattr(module, "ROOT", root)
    monkeypatch.setattr(module, "toc_notebooks", lambda: sorted(root.glob("*.py")))
    return module


def test_execute_book_hashes_only_notebooks_whose_file_changed(tmp_path, monkeypatch):
    root = tmp_path / "book"
    root.mkdir()
    (root / "_config.yml").write_text("execute:\n  timeout: 60\n")
    page = root / "page.py"
    page.write_text("# %%\nx = 1\n")
    module = _execute_book(root, monkeypatch)
    build = tmp_path / "_build"
    from jupyter_cache import get_cache
    from jupyter_cache.base import CacheBundleIn

    get_cache(str(build / ".jupyter_cache")).cache_notebook_bundle(
        CacheBundleIn(module.read(page), str(page)), check_validity=False, overwrite=True
    )
    assert module.main([str(build)]) == 0  # found in the cache: nothing to execute
    seen = build / ".jupyter_cache" / module.SEEN
    assert "page.py" in seen.read_text()

    def unread(path):
        raise AssertionError(f"{path} read again")

    monkeypatch.setattr(module, "read", unread)
    assert module.main([str(build)]) == 0  # same file: not read, not hashed
    os.utime(page, ns=(page.stat().st_atime_ns, page.stat().st_mtime_ns + 10**9))
    with pytest.raises(AssertionError, match="read again"):
        module.main([str(build)])  # a newer file is hashed again


def test_jb_build_needs_its_doctree_folder(capsys):
    module = _load("jb_build", ROOT / "scripts" / "jb_build.py")
    assert module.main(["build", "."]) == 2
    assert "--doctrees=DIR" in capsys.readouterr().err


def test_make_pdf_and_assess_run_latexmk_alike():
    """`make pdf` (Makefile LATEXMK_ENV) and `ctlib assess --pdf` give latexmk one setting."""
    from ctlib.book import assess

    line = next(
        line for line in (ROOT / "Makefile").read_text().splitlines()
        if line.startswith("LATEXMK_ENV =")
    )  # fmt: skip
    make_env = dict(word.split("=", 1) for word in line.split("=", 1)[1].split())
    make_env = {k: v.replace("$(CURDIR)", str(ROOT)) for k, v in make_env.items()}
    assert make_env == assess.LATEXMK_ENV
