"""The build's claims audit, computed once per build, and the build's on-disk study results.

:func:`audit_frame` stores the claims audit in ``_build/audit/claims.json`` (keyed on
:func:`ctlib.cache.source_key`: the library, the data and the environment), so the landing
page and the audit page of one build compute it once. The study results that the audit, the
chapters and the tests share are kept by :mod:`ctlib.cache` (``_build/cache/``); its names are
re-exported here, where the book's scripts have always found them.
"""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

import pandas as pd

from ctlib.cache import (
    build_dir,
    cached,
    checkout_root,
    locked,
    source_key,
    study,
    write_atomic,
)

__all__ = [
    "AUDIT_FILE",
    "audit_frame",
    "build_dir",
    "cached",
    "checkout_root",
    "source_key",
    "study",
]

#: Where the claims audit of a build is stored, relative to the build folder.
AUDIT_FILE = Path("audit") / "claims.json"
_FORMAT = 1  # bump when the stored layout changes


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

    build = build_dir() if build is None else Path(build)
    if build is None:
        return audit.audit_frame()
    path = build / AUDIT_FILE
    key = source_key()
    records = _read_json(path, key)
    if records is None:
        with locked(path.with_name(f".{path.name}.lock")):
            records = _read_json(path, key)  # another page may have computed it meanwhile
            if records is None:
                records = audit.audit_records()
                text = json.dumps({"format": _FORMAT, "key": key, "records": records}, indent=0)
                write_atomic(path, text + "\n")
    return pd.DataFrame(records)
