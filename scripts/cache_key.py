"""Keep the book's execution cache only while what the notebooks compute with is unchanged.

jupyter-cache, which Jupyter Book uses to skip notebooks that did not change, hashes only a
notebook's code cells: after an edit of the library or the data it would serve stale pages.
This script hashes what the notebooks depend on besides their own code — every file under
``ctlib/`` and ``data/``, ``pyproject.toml``, ``constraints.txt`` and the Python version — and
clears the execution cache (``_build/.jupyter_cache``, ``_build/jupyter_execute``, both made
by the build itself) when the hash differs from the one stored with the cache.

Usage (``make book``): ``python scripts/cache_key.py _build``
"""

from __future__ import annotations

import hashlib
import shutil
import sys
from pathlib import Path

from ctlib.book.studies import write_atomic

ROOT = Path(__file__).resolve().parents[1]
CACHED = (".jupyter_cache", "jupyter_execute")


def key() -> str:
    digest = hashlib.sha256(sys.version.encode())
    files = [ROOT / "pyproject.toml", ROOT / "constraints.txt"]
    for folder in ("ctlib", "data"):
        files += sorted(
            p for p in (ROOT / folder).rglob("*") if p.is_file() and "__pycache__" not in p.parts
        )
    for path in files:
        digest.update(path.relative_to(ROOT).as_posix().encode() + b"\0")
        digest.update(path.read_bytes() + b"\0")
    return digest.hexdigest()


def main(argv: list[str]) -> int:
    build = Path(argv[0]) if argv else ROOT / "_build"
    stamp = build / ".execution-key"
    new = key()
    old = stamp.read_text().strip() if stamp.exists() else ""
    if new == old:
        print("execution cache kept: library, data and environment unchanged")
        return 0
    for name in CACHED:
        shutil.rmtree(build / name, ignore_errors=True)
    build.mkdir(parents=True, exist_ok=True)
    write_atomic(stamp, new + "\n")
    print("execution cache cleared: library, data or environment changed" if old else
          "execution cache started")  # fmt: skip
    return 0


if __name__ == "__main__":
    raise SystemExit(main(sys.argv[1:]))
