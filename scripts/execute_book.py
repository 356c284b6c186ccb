"""Execute the book's notebooks into its execution cache, several at a time, before Sphinx runs.

``jupyter-book build`` executes the notebooks it does not find in its cache one after another
in one process. This script executes them first, ``--jobs`` at a time (one process per
notebook), exactly as the build would — the same reader (jupytext, py:percent), the same
executor (jupyter-cache's ``single_nb_execution``, with the notebook's folder as working
directory, the book's timeout, errors not allowed) — and stores each executed notebook in the
build's jupyter-cache (``_build/.jupyter_cache``), so the Sphinx build then finds every
notebook cached and only renders. A notebook already in the cache (its code cells unchanged
since it was executed) is not executed again; ``scripts/cache_key.py`` clears the cache when
the library, the data or the environment change, so nothing here can serve a stale page.

The notebooks are those of ``_toc.yml`` (``.py`` files), minus the book's
``execute.exclude_patterns``. Slowest first (the times of the last run are kept in
``_build/.execution-times.json``), so the two workers finish together; the claims audit
that the landing and audit pages read is computed once, by the first task, and those two pages
run last.

Usage (``make book``): ``python scripts/execute_book.py --jobs 2 _build``
"""

from __future__ import annotations

import argparse
import fnmatch
import json
import os
import sys
import time
from concurrent.futures import ProcessPoolExecutor, as_completed
from pathlib import Path

import yaml

ROOT = Path(__file__).resolve().parents[1]
TIMES = ".execution-times.json"
#: notebooks already found in the cache: name -> [mtime_ns, size] (in the cache folder)
SEEN = "ctlib-seen.json"


def toc_notebooks(root: Path = ROOT) -> list[Path]:
    """The ``.py`` notebooks of ``_toc.yml`` that the book executes, in the order of the toc."""
    toc = yaml.safe_load((root / "_toc.yml").read_text(encoding="utf-8"))
    config = yaml.safe_load((root / "_config.yml").read_text(encoding="utf-8"))
    excluded = (config.get("execute") or {}).get("exclude_patterns") or []
    files: list[str] = []

    def walk(node: object) -> None:
        if isinstance(node, dict):
            if isinstance(node.get("file"), str):
                files.append(node["file"])
            for value in node.values():
                walk(value)
        elif isinstance(node, list):
            for item in node:
                walk(item)

    if isinstance(toc.get("root"), str):
        files.append(toc["root"])  # the landing page
    walk(toc)
    paths = []
    for name in files:
        path = root / f"{name}.py"
        rel = path.relative_to(root).as_posix()
        if path.is_file() and not any(fnmatch.fnmatch(rel, pat) for pat in excluded):
            paths.append(path)
    return paths


def read(path: Path):  # -> nbformat.NotebookNode
    """The notebook as the book reads it (``nb_custom_formats``: jupytext, py:percent)."""
    import jupytext

    return jupytext.reads(path.read_text(encoding="utf-8"), fmt="py:percent")


#: Seconds to wait for a cell's outputs after its execute reply (nbclient's default is 4).
IOPUB_TIMEOUT_S = 120


def _execute(path: str, timeout: int) -> tuple[str, object, float, str | None]:
    """Execute one notebook in this worker process (as myst-nb's cache mode does)."""
    from jupyter_cache.executors.utils import single_nb_execution

    nb = read(Path(path))
    start = time.perf_counter()
    # nbclient waits only 4 s by default for a cell's last outputs after its reply and then
    # drops them without an error; on a loaded machine that silently lost the last glue values
    # of a chapter. Wait longer, and fail rather than store a notebook with missing outputs.
    result = single_nb_execution(
        nb,
        cwd=str(Path(path).parent),
        timeout=timeout,
        allow_errors=False,
        meta_override=True,
        iopub_timeout=IOPUB_TIMEOUT_S,
        raise_on_iopub_timeout=True,
    )
    seconds = time.perf_counter() - start
    return path, nb, seconds, None if result.err is None else result.exc_string


def _audit(build: str) -> float:
    """Compute the build's claims audit (``_build/audit/claims.json``) in this worker."""
    from ctlib.book import cache

    start = time.perf_counter()
    cache.audit_frame(build)
    return time.perf_counter() - start


def _uses_audit(path: Path) -> bool:
    return "cache.audit_frame()" in path.read_text(encoding="utf-8")


def main(argv: list[str]) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("build", nargs="?", default=str(ROOT / "_build"))
    parser.add_argument("-j", "--jobs", type=int, default=os.cpu_count() or 1)
    parser.add_argument("--only", default="*", help="only the notebooks matching this pattern")
    args = parser.parse_args(argv)
    if args.jobs < 1:
        parser.error(f"--jobs {args.jobs}: needs at least 1 process")
    from jupyter_cache import get_cache
    from jupyter_cache.base import CacheBundleIn

    from ctlib.cache import write_atomic

    build = Path(args.build)
    config = yaml.safe_load((ROOT / "_config.yml").read_text(encoding="utf-8"))
    timeout = int((config.get("execute") or {}).get("timeout", 600))
    cache = get_cache(str(build / ".jupyter_cache"))
    times_file = build / TIMES
    try:
        times = json.loads(times_file.read_text(encoding="utf-8"))
    except (OSError, ValueError):
        times = {}
    # Notebooks found in the cache by an earlier run, by file date and size: reading and
    # hashing all of them costs a second per build. The record lives in the cache folder, which
    # scripts/cache_key.py removes whole; a notebook whose file changed is hashed again.
    seen_file = build / ".jupyter_cache" / SEEN
    try:
        seen = json.loads(seen_file.read_text(encoding="utf-8"))
    except (OSError, ValueError):
        seen = {}
    todo = []
    for path in toc_notebooks():
        name = path.relative_to(ROOT).as_posix()
        if not fnmatch.fnmatch(name, args.only):
            continue
        stat = path.stat()
        if seen.get(name) == [stat.st_mtime_ns, stat.st_size]:
            continue
        try:
            cache.match_cache_notebook(read(path))
            seen[name] = [stat.st_mtime_ns, stat.st_size]
        except KeyError:
            seen.pop(name, None)
            todo.append(path)
    if (build / ".jupyter_cache").is_dir():
        write_atomic(seen_file, json.dumps(seen, indent=1, sort_keys=True) + "\n")
    rel = {str(p): p.relative_to(ROOT).as_posix() for p in todo}
    # slowest first; the pages that read the claims audit last, while a worker computes the
    # audit first (once, for both: ctlib.book.cache.audit_frame), so no worker waits for it
    todo.sort(key=lambda p: -float(times.get(rel[str(p)], p.stat().st_size / 1e3)))
    audit_pages = [p for p in todo if _uses_audit(p)]
    todo = [p for p in todo if p not in audit_pages] + audit_pages
    print(f"[execute] {len(todo)} notebooks to execute, {args.jobs} at a time", flush=True)
    if not todo:
        return 0
    failed = []
    start = time.perf_counter()
    os.environ["CTLIB_BUILD_DIR"] = str(build.resolve())  # where the kernels find the audit
    with ProcessPoolExecutor(max_workers=min(args.jobs, len(todo) + bool(audit_pages))) as pool:
        futures = [pool.submit(_audit, str(build))] if audit_pages else []
        futures += [pool.submit(_execute, str(p), timeout) for p in todo]
        for future in as_completed(futures):
            if future is futures[0] and audit_pages:
                print(f"[execute] claims audit: {future.result():.1f} s", flush=True)
                continue
            path, nb, seconds, error = future.result()
            name = rel[path]
            times[name] = round(seconds, 2)
            if error is not None:
                failed.append(name)
                print(f"[execute] FAILED {name} ({seconds:.1f} s)\n{error}", flush=True)
                continue
            cache.cache_notebook_bundle(
                CacheBundleIn(nb, path, data={"execution_seconds": seconds}),
                check_validity=False,
                overwrite=True,
            )
            print(f"[execute] {name}: {seconds:.1f} s", flush=True)
    write_atomic(times_file, json.dumps(times, indent=1, sort_keys=True) + "\n")
    print(f"[execute] done in {time.perf_counter() - start:.1f} s", flush=True)
    if failed:
        print(f"[execute] {len(failed)} notebooks failed: {', '.join(failed)}", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    raise SystemExit(main(sys.argv[1:]))
