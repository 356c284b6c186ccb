"""On-disk results of the book build, keyed on everything they depend on.

A result stored here is read back only while its key is unchanged. The key
(:func:`source_key`) hashes the library's source (every file under ``ctlib/``), the data
(every file under ``data/``), ``pyproject.toml``, ``constraints.txt`` and the Python version;
a result keyed on a configuration adds the configuration's ``repr`` (frozen dataclasses print
every field). Editing a model, a data file or the environment therefore changes every key,
and nothing stale is ever served. Files are written atomically (a reader sees the old file or
the new one), and concurrent writers of one result are serialised by a lock file, so two
pages executed at the same time compute it once.

The results live in the build folder of the checkout (``_build/``, or ``$CTLIB_BUILD_DIR``):
``_build/audit/claims.json`` (the claims audit, computed once per build and read by the
landing page and the audit page) and ``_build/cache/<name>-<hash>.pkl`` (:func:`cached`).
Outside a checkout (an installed wheel) nothing is stored: every call computes.
"""

from __future__ import annotations

import contextlib
import hashlib
import json
import os
import pickle
import re
import sys
from collections.abc import Callable, Iterator
from pathlib import Path
from typing import Any, TypeVar

import pandas as pd

__all__ = [
    "AUDIT_FILE",
    "audit_frame",
    "build_dir",
    "cached",
    "checkout_root",
    "source_key",
    "study",
]

T = TypeVar("T")

#: Where the claims audit of a build is stored, relative to the build folder.
AUDIT_FILE = Path("audit") / "claims.json"
_FORMAT = 1  # bump when the stored layout changes


def checkout_root() -> Path | None:
    """The checkout this ctlib was imported from, or None for an installed copy."""
    root = Path(__file__).resolve().parents[2]
    if (root / "pyproject.toml").is_file() and (root / "ctlib").is_dir():
        return root
    return None


def build_dir() -> Path | None:
    """The build folder: ``$CTLIB_BUILD_DIR`` if set, else the checkout's ``_build``."""
    env = os.environ.get("CTLIB_BUILD_DIR")
    if env:
        return Path(env)
    root = checkout_root()
    return None if root is None else root / "_build"


def source_key(root: str | Path | None = None) -> str:
    """SHA-256 of what every computed result depends on besides its own arguments.

    Parameters
    ----------
    root : path, optional
        The checkout (default: the one this ctlib was imported from; for an installed copy,
        the installed package and its bundled data are hashed instead).

    Returns
    -------
    str
        Hex digest over the Python version, ``pyproject.toml``, ``constraints.txt`` and every
        file (path and bytes) under ``ctlib/`` and ``data/``, ``__pycache__`` excepted.
    """
    root = checkout_root() if root is None else Path(root)
    digest = hashlib.sha256(sys.version.encode())
    if root is None:  # an installed copy: the package (its data is bundled inside it)
        base = Path(__file__).resolve().parents[1]
        files = sorted(p for p in base.rglob("*") if p.is_file() and "__pycache__" not in p.parts)
        base = base.parent
    else:
        base = root
        files = [root / "pyproject.toml", root / "constraints.txt"]
        for folder in ("ctlib", "data"):
            files += sorted(
                p
                for p in (root / folder).rglob("*")
                if p.is_file() and "__pycache__" not in p.parts
            )
    for path in files:
        digest.update(path.relative_to(base).as_posix().encode() + b"\0")
        digest.update(path.read_bytes() + b"\0")
    return digest.hexdigest()


@contextlib.contextmanager
def _locked(path: Path) -> Iterator[None]:
    """Hold an exclusive lock on ``path`` (created if missing; POSIX ``flock``)."""
    path.parent.mkdir(parents=True, exist_ok=True)
    try:
        import fcntl
    except ImportError:  # not POSIX: no lock, at worst a result is computed twice
        yield
        return
    with open(path, "a+b") as fh:
        fcntl.flock(fh.fileno(), fcntl.LOCK_EX)
        try:
            yield
        finally:
            fcntl.flock(fh.fileno(), fcntl.LOCK_UN)


def _read_json(path: Path, key: str) -> Any:
    try:
        stored = json.loads(path.read_text(encoding="utf-8"))
    except (OSError, ValueError):
        return None
    if not isinstance(stored, dict) or stored.get("key") != key or stored.get("format") != _FORMAT:
        return None
    return stored.get("records")


def audit_frame(build: str | Path | None = None) -> pd.DataFrame:
    """The claims audit (:func:`ctlib.audit.audit_frame`), computed once per build.

    Read from ``<build>/audit/claims.json`` when it was computed from the same library, data
    and environment (:func:`source_key`); otherwise computed, stored (atomically, under a
    lock, so concurrent pages compute it once) and returned.

    Parameters
    ----------
    build : path, optional
        The build folder (default :func:`build_dir`); nothing is stored outside a checkout.

    Returns
    -------
    DataFrame
        Equal to :func:`ctlib.audit.audit_frame` (the records round-trip exactly through JSON).
    """
    from ctlib import audit
    from ctlib.book.studies import write_atomic

    build = build_dir() if build is None else Path(build)
    if build is None:
        return audit.audit_frame()
    path = build / AUDIT_FILE
    key = source_key()
    records = _read_json(path, key)
    if records is None:
        with _locked(path.with_name(f".{path.name}.lock")):
            records = _read_json(path, key)  # another page may have computed it meanwhile
            if records is None:
                records = audit.audit_records()
                text = json.dumps({"format": _FORMAT, "key": key, "records": records}, indent=0)
                write_atomic(path, text + "\n")
    return pd.DataFrame(records)


def cached(name: str, compute: Callable[[], T], *, config: object = None) -> T:
    """``compute()``, stored on disk under ``name`` and the key of the code, data and config.

    Parameters
    ----------
    name : str
        What is computed (a file-name stem: letters, digits, ``_``, ``-``, ``.``).
    compute : callable
        Returns the result (picklable).
    config : object, optional
        Everything the result depends on besides the library and the data; its pickle (or,
        if it cannot be pickled, its ``repr``) is part of the key.

    Returns
    -------
    object
        The stored result when its key matches, else a freshly computed (and stored) one.
    """
    from ctlib.book.studies import check_name, write_atomic

    check_name(name, "cache name")
    build = build_dir()
    if build is None:
        return compute()
    try:  # every bit of the configuration (a repr may abbreviate an array with "...")
        material = pickle.dumps(config, protocol=4)
    except (pickle.PicklingError, TypeError, AttributeError):
        material = repr(config).encode()
    digest = hashlib.sha256(f"{source_key()}\0{name}\0".encode() + material).hexdigest()[:24]
    path = build / "cache" / f"{name}-{digest}.pkl"
    with _locked(path.with_name(f".{path.name}.lock")):
        with contextlib.suppress(OSError, pickle.UnpicklingError, EOFError, AttributeError):
            return pickle.loads(path.read_bytes())  # our own build folder
        result = compute()
        try:
            data = pickle.dumps(result, protocol=4)
        except (pickle.PicklingError, TypeError, AttributeError):
            return result  # not storable: computed every time, never stale
        write_atomic(path, data)
    return result


def study(
    run: Callable[..., T],
    config: object = None,
    params: object = None,
    seed: int | None = None,
) -> T:
    """A verification study's ``run(config, params[, seed])``, through the disk cache.

    The face every study has (``ctlib.verification.sN_x.run``); the key is the study's module
    and name, ``config``, ``params`` and the seed (pickled: every field), and :func:`source_key` (the library, the data, the environment). So a page that
    runs a study the audit (or another page) of the same build already ran reads its result.

    Parameters
    ----------
    run : callable
        The study's ``run`` function.
    config, params : object, optional
        Passed to ``run`` (None: the study's defaults, which the source key covers).
    seed : int, optional
        Passed to ``run`` when given (random studies only).

    Returns
    -------
    object
        The study's ``Result``, equal to ``run(config, params[, seed])``.

    Examples
    --------
    >>> from ctlib.verification import s1_depth
    >>> result = study(s1_depth.run, s1_depth.Config())  # doctest: +SKIP
    """
    kwargs: dict[str, Any] = {"config": config, "params": params}
    if seed is not None:
        kwargs["seed"] = seed
    full = f"{run.__module__}.{run.__qualname__}"
    name = re.sub(r"[^A-Za-z0-9_.-]|\.\.+", "_", full)[-100:].lstrip(".")
    return cached(name, lambda: run(**kwargs), config=(full, sorted(kwargs.items())))
