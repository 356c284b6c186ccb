"""Keep the book's execution cache only while what the notebooks compute with is unchanged.

jupyter-cache, which Jupyter Book uses to skip notebooks that did not change, hashes only a
notebook's code cells: after an edit of the library or the data it would serve stale pages.
This script hashes what the notebooks depend on besides their own code — every file under
``ctlib/`` and ``data/``, ``pyproject.toml``, ``constraints.txt`` and the Python version
(:func:`ctlib.book.cache.source_key`, the key of the build's other on-disk results too) — and
clears the execution cache (``_build/.jupyter_cache``, the notebook outputs Sphinx wrote from it,
``_build/jupyter_execute`` and ``_build/latex_execute``) and the
study results (``_build/cache``), all made by the build itself, when the hash differs from the
one stored with the cache.

``--atlas-fresh`` instead answers whether the site atlas pages (``book/atlas/generated``,
written by ``make atlas``) were made from the same library, data, environment and study
files (``studies/``): exit 0 if so (the build may skip the atlas), 1 if they must be
re-executed. ``--atlas-done`` records that they were (``book/atlas/.generated-key``, beside
the pages: a clean build folder keeps atlas pages that are still current).

Usage (``make book``): ``python scripts/cache_key.py _build``
"""

from __future__ import annotations

import hashlib
import shutil
import sys
from pathlib import Path

from ctlib.cache import source_key, write_atomic

ROOT = Path(__file__).resolve().parents[1]
CACHED = (".jupyter_cache", "jupyter_execute", "latex_execute", "cache")
ATLAS_PAGES = ROOT / "book" / "atlas" / "generated"
#: The key the atlas pages were made with; beside the pages (not in _build), so a clean build
#: folder keeps pages that are still current.
ATLAS_STAMP = ROOT / "book" / "atlas" / ".generated-key"


def key() -> str:
    """The hash of the library, the data and the environment (see the module docstring)."""
    return source_key(ROOT)


def atlas_key() -> str:
    """:func:`key` and every file under ``studies/`` (the atlas matrix and its template)."""
    digest = hashlib.sha256(key().encode())
    for path in sorted(p for p in (ROOT / "studies").rglob("*") if p.is_file()):
        digest.update(path.relative_to(ROOT).as_posix().encode() + b"\0")
        digest.update(path.read_bytes() + b"\0")
    return digest.hexdigest()


def atlas(done: bool) -> int:
    """``--atlas-fresh`` (exit 0: the atlas pages are current) or ``--atlas-done``."""
    stamp = ATLAS_STAMP
    if done:
        write_atomic(stamp, atlas_key() + "\n")
        return 0
    fresh = (
        (ATLAS_PAGES / "run.json").is_file()
        and stamp.is_file()
        and stamp.read_text().strip() == atlas_key()
    )
    print("atlas pages kept: library, data, environment and studies unchanged" if fresh else
          "atlas pages to execute")  # fmt: skip
    return 0 if fresh else 1


def main(argv: list[str]) -> int:
    flags = {a for a in argv if a.startswith("--")}
    argv = [a for a in argv if not a.startswith("--")]
    build = Path(argv[0]) if argv else ROOT / "_build"
    if flags - {"--atlas-fresh", "--atlas-done"}:
        print(f"unknown option(s): {sorted(flags)}", file=sys.stderr)
        return 2
    if flags:
        return atlas("--atlas-done" in flags)
    stamp = build / ".execution-key"
    new = key()
    old = stamp.read_text().strip() if stamp.exists() else ""
    if new == old:
        print("execution cache kept: library, data and environment unchanged")
        return 0
    # Without a stamp there is nothing stale to clear: the study results a test or a page
    # stored in a new build folder (_build/cache, keyed themselves) were made by this code.
    for name in CACHED if old else ():
        shutil.rmtree(build / name, ignore_errors=True)
    build.mkdir(parents=True, exist_ok=True)
    write_atomic(stamp, new + "\n")
    print("execution cache cleared: library, data or environment changed" if old else
          "execution cache started")  # fmt: skip
    return 0


if __name__ == "__main__":
    raise SystemExit(main(sys.argv[1:]))
