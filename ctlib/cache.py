"""Results computed once and kept on disk, keyed on everything they depend on.

A result stored here is read back only while its key is unchanged. The key
(:func:`source_key`) hashes the library's source (every file under ``ctlib/``), the data
(every file under ``data/``), ``pyproject.toml``, ``constraints.txt`` and the Python version;
a result keyed on a configuration adds the configuration's pickle (every field). Editing a
model, a data file or the environment therefore changes every key, and nothing stale is ever
served. Files are written atomically (a reader sees the old file or the new one), and
concurrent writers of one result are serialised by a lock file, so two processes that need the
same study at the same time (two pages of the book, the audit and a test) compute it once.

The results live in the build folder of the checkout (``_build/cache/<name>-<hash>.pkl``, or
under ``$CTLIB_BUILD_DIR``). Outside a checkout (an installed wheel), or with
``$CTLIB_NO_CACHE`` set, nothing is stored: every call computes. This module is in the bottom layer so that the audit and the chapters can read
the studies through it; :mod:`ctlib.book.cache` adds the build's claims audit.
"""

from __future__ import annotations

import contextlib
import hashlib
import os
import pickle
import re
import sys
import tempfile
from collections.abc import Callable, Iterator
from pathlib import Path
from typing import Any, TypeVar

from ctlib.errors import DataFileError

__all__ = [
    "NO_CACHE_ENV",
    "build_dir",
    "cached",
    "check_name",
    "checkout_root",
    "locked",
    "source_key",
    "study",
    "write_atomic",
]

T = TypeVar("T")

#: Set (to anything but ``0``) to compute every :func:`cached` result afresh, storing nothing.
NO_CACHE_ENV = "CTLIB_NO_CACHE"

_SAFE_NAME = re.compile(r"[A-Za-z0-9_][A-Za-z0-9_.\-]{0,99}")


def check_name(name: Any, what: str = "study name") -> str:
    """A study or site name that is safe as a file name (no separators, no ``..``).

    Raises
    ------
    DataFileError
        If ``name`` is not a string of letters, digits, ``_``, ``-`` and ``.`` (not first),
        at most 100 characters, or contains ``..``.
    """
    if not isinstance(name, str) or not _SAFE_NAME.fullmatch(name) or ".." in name:
        raise DataFileError(
            f"{what} {name!r} is not a safe file name: use letters, digits, '_', '-' and '.' "
            "(not first; no '..', no path separators), at most 100 characters"
        )
    return name


def write_atomic(path: str | Path, data: str | bytes) -> Path:
    """Write ``data`` to a temporary file beside ``path`` and rename it into place.

    A reader never sees a half-written ``path``: it is the old file or the new one.
    """
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    try:
        mode = path.stat().st_mode & 0o777  # keep the permissions of the file replaced
    except OSError:
        umask = os.umask(0)
        os.umask(umask)
        mode = 0o666 & ~umask
    fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.", suffix=".partial")
    try:
        os.fchmod(fd, mode)
        with os.fdopen(fd, "wb") as fh:
            fh.write(data.encode() if isinstance(data, str) else data)
            fh.flush()
            os.fsync(fh.fileno())
        os.replace(tmp, path)
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise
    return path


def checkout_root() -> Path | None:
    """The checkout this ctlib was imported from, or None for an installed copy."""
    root = Path(__file__).resolve().parents[1]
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
def locked(path: Path) -> Iterator[None]:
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
    check_name(name, "cache name")
    build = build_dir()
    if build is None or os.environ.get(NO_CACHE_ENV, "") not in ("", "0"):
        return compute()
    try:  # every bit of the configuration (a repr may abbreviate an array with "...")
        material = pickle.dumps(config, protocol=4)
    except (pickle.PicklingError, TypeError, AttributeError):
        material = repr(config).encode()
    digest = hashlib.sha256(f"{source_key()}\0{name}\0".encode() + material).hexdigest()[:24]
    path = build / "cache" / f"{name}-{digest}.pkl"
    with locked(path.with_name(f".{path.name}.lock")):
        with contextlib.suppress(OSError, pickle.UnpicklingError, EOFError, AttributeError):
            return pickle.loads(path.read_bytes())  # our own build folder
        result = compute()
        try:
            data = pickle.dumps(result, protocol=4)
        except (pickle.PicklingError, TypeError, AttributeError):
            return result  # not storable: computed every time, never stale
        with contextlib.suppress(OSError):  # a read-only build folder: not stored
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
