"""Locating and reading the bundled data files under ``data/``.

All model inputs live in ``data/`` at the repository root, each file with its source named in
``data/SOURCES.md``. Set the environment variable ``CTLIB_DATA`` to point ctlib at another
data folder (for instance a copy with your own sites or prices).
"""

from __future__ import annotations

import os
from collections.abc import Iterable
from functools import cache
from pathlib import Path

import pandas as pd

from ctlib.errors import DataFileError

__all__ = ["data_dir", "data_path", "read_table"]


def data_dir() -> Path:
    """Folder holding the bundled data (``$CTLIB_DATA`` or ``<repo>/data``)."""
    env = os.environ.get("CTLIB_DATA")
    return Path(env) if env else Path(__file__).resolve().parents[1] / "data"


def data_path(name: str) -> Path:
    """Path of a bundled data file, with a clear error if it is missing."""
    path = data_dir() / name
    if not path.exists():
        raise DataFileError(f"data file {name!r} not found in {data_dir()}")
    return path


@cache
def _read_csv_cached(path: str, mtime: float) -> pd.DataFrame:
    return pd.read_csv(path, comment=None, skipinitialspace=True)


def read_table(name: str, required_columns: Iterable[str] = ()) -> pd.DataFrame:
    """Read a bundled CSV table, checking its required columns.

    The table is parsed once per process (cached on path and modification time) and a copy is
    returned, so callers may modify it freely.

    Parameters
    ----------
    name : str
        File name relative to the data folder, e.g. ``"reference_params.csv"``.
    required_columns : iterable of str
        Columns that must be present.

    Raises
    ------
    DataFileError
        If the file is missing or a required column is absent.
    """
    path = data_path(name)
    frame = _read_csv_cached(str(path), path.stat().st_mtime)
    missing = [c for c in required_columns if c not in frame.columns]
    if missing:
        raise DataFileError(f"{name}: missing required column(s) {missing}")
    return frame.copy()
