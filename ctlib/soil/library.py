"""The two implement libraries of the draft model and the soil-texture factors.

Reads and checks the bundled tables once per process:

* ``data/d497_conventional.csv``: the 12 tractor implements with their ASABE D497.7
  coefficients (A, B, C), width basis, depth dependence and typical depth T*;
* ``data/d497_codesigned.csv``: the 10 co-designed implements, in the sampler's visiting
  order, each with the conventional implement it replaces (its *partner*);
* ``data/texture_factors.csv``: the category-level texture factors F_i (fine/medium/coarse);
* ``data/agronomic_equivalence.csv``: per co-designed operation, where the draft reduction
  comes from and whether the pass is agronomically equivalent (paper tab:agronomic).
"""

from __future__ import annotations

from functools import cache

import numpy as np
import pandas as pd

from ctlib.data import read_table
from ctlib.errors import DataFileError, ParameterError

__all__ = [
    "LIBRARIES",
    "TEXTURES",
    "TEXTURE_MODES",
    "agronomic_table",
    "codesigned",
    "conventional",
    "implement",
    "implements",
    "pairs",
    "texture_factor",
]

CONVENTIONAL_FILE = "d497_conventional.csv"
CODESIGNED_FILE = "d497_codesigned.csv"
TEXTURE_FILE = "texture_factors.csv"
AGRONOMIC_FILE = "agronomic_equivalence.csv"

#: Names of the two libraries.
LIBRARIES = ("codesigned", "conventional")
#: Soil-texture classes of D497.7 (fine = clay-rich, coarse = sandy).
TEXTURES = ("fine", "medium", "coarse")
#: ``"category"``: the original study's category averages (default, decision D-42);
#: ``"d497"``: D497.7's per-implement F1/F2/F3 (co-designed tools inherit their partner's).
TEXTURE_MODES = ("category", "d497")

_COMMON = (
    "id",
    "label",
    "operation",
    "category",
    "a",
    "b",
    "c",
    "width_unit",
    "width_count",
    "depth_dependent",
    "typical_depth_cm",
)
_CONVENTIONAL_COLUMNS = (*_COMMON, "fi_d497_fine", "fi_d497_medium", "fi_d497_coarse", "note")
_CODESIGNED_COLUMNS = ("order", *_COMMON, "partner", "replaces", "rationale")


def _as_bool(name: str, column: pd.Series) -> pd.Series:
    text = column.astype(str).str.strip().str.lower()
    bad = ~text.isin(["true", "false"])
    if bad.any():
        raise DataFileError(
            f"{name}: depth_dependent must be true or false, got {column[bad].iloc[0]!r}"
        )
    return text == "true"


def _check_library(name: str, frame: pd.DataFrame) -> pd.DataFrame:
    """Type and range checks shared by both implement tables."""
    if frame["id"].duplicated().any():
        raise DataFileError(
            f"{name}: duplicated implement id {frame['id'][frame['id'].duplicated()].iloc[0]!r}"
        )
    frame = frame.copy()
    frame["depth_dependent"] = _as_bool(name, frame["depth_dependent"])
    for col in ("a", "b", "c", "width_count", "typical_depth_cm"):
        frame[col] = pd.to_numeric(frame[col], errors="coerce")
    for col in ("a", "b", "c", "width_count"):
        vals = frame[col]
        if vals.isna().any() or (vals < 0).any():
            row = frame.loc[vals.isna() | (vals < 0), "id"].iloc[0]
            raise DataFileError(f"{name}: {col} of {row!r} must be a number >= 0")
    if (frame["a"] + frame["b"] + frame["c"] <= 0).any():
        raise DataFileError(f"{name}: every implement needs a positive A, B or C")
    if (frame["width_count"] <= 0).any():
        raise DataFileError(f"{name}: width_count must be > 0")
    dep = frame["depth_dependent"]
    depth = frame["typical_depth_cm"]
    bad = dep & ~(depth > 0)
    if bad.any():
        raise DataFileError(
            f"{name}: depth-dependent implement {frame.loc[bad, 'id'].iloc[0]!r} "
            "needs a typical_depth_cm > 0"
        )
    bad = ~dep & depth.notna()
    if bad.any():
        raise DataFileError(
            f"{name}: implement {frame.loc[bad, 'id'].iloc[0]!r} is not depth-dependent "
            "and must leave typical_depth_cm empty"
        )
    return frame.set_index("id")


@cache
def _texture_table() -> pd.DataFrame:
    frame = read_table(TEXTURE_FILE, required_columns=("category", *TEXTURES)).set_index("category")
    vals = frame[list(TEXTURES)].to_numpy(dtype=float)
    if not np.all((vals > 0) & (vals <= 1)):
        raise DataFileError(f"{TEXTURE_FILE}: texture factors must lie in (0, 1]")
    return frame


@cache
def _conventional() -> pd.DataFrame:
    frame = _check_library(
        CONVENTIONAL_FILE, read_table(CONVENTIONAL_FILE, required_columns=_CONVENTIONAL_COLUMNS)
    )
    _check_categories(CONVENTIONAL_FILE, frame)
    return frame


@cache
def _codesigned() -> pd.DataFrame:
    frame = read_table(CODESIGNED_FILE, required_columns=_CODESIGNED_COLUMNS)
    frame = frame.sort_values("order", kind="stable")
    frame = _check_library(CODESIGNED_FILE, frame)
    _check_categories(CODESIGNED_FILE, frame)
    unknown = sorted(set(frame["partner"]) - set(_conventional().index))
    if unknown:
        raise DataFileError(f"{CODESIGNED_FILE}: partner(s) {unknown} not in {CONVENTIONAL_FILE}")
    return frame


def _check_categories(name: str, frame: pd.DataFrame) -> None:
    unknown = sorted(set(frame["category"]) - set(_texture_table().index))
    if unknown:
        raise DataFileError(f"{name}: category {unknown} has no row in {TEXTURE_FILE}")


def conventional() -> pd.DataFrame:
    """The 12 conventional D497.7 implements, indexed by id (copy)."""
    return _conventional().copy()


def codesigned() -> pd.DataFrame:
    """The 10 co-designed implements in the sampler's visiting order, indexed by id (copy)."""
    return _codesigned().copy()


def implements(library: str | None = None) -> pd.DataFrame:
    """Implements of one library (``"codesigned"``, ``"conventional"``) or of both (``None``).

    The combined table has a ``library`` column and the co-designed tools first.
    """
    if library is None:
        cod = codesigned().assign(library="codesigned")
        conv = conventional().assign(library="conventional")
        return pd.concat([cod, conv], sort=False)
    if library not in LIBRARIES:
        raise ParameterError(f"library: got {library!r}; allowed are {list(LIBRARIES)} or None")
    return codesigned() if library == "codesigned" else conventional()


def implement(implement_id: str) -> pd.Series:
    """One implement's row (either library), with a clear error for an unknown id."""
    cod, conv = _codesigned(), _conventional()
    if not isinstance(implement_id, str):
        raise ParameterError(f"implement: expected an implement id string, got {implement_id!r}")
    if implement_id in cod.index:
        return cod.loc[implement_id].copy()
    if implement_id in conv.index:
        return conv.loc[implement_id].copy()
    known = ", ".join([*cod.index, *conv.index])
    raise ParameterError(f"implement: unknown implement {implement_id!r}; known are {known}")


def pairs() -> pd.DataFrame:
    """The conventional <-> co-designed pairing of tab:codesigned-library.

    Returns
    -------
    DataFrame
        Indexed by co-designed id (visiting order) with columns ``partner`` (conventional id),
        ``operation``, ``codesigned_label``, ``conventional_label``.
    """
    cod, conv = _codesigned(), _conventional()
    return pd.DataFrame(
        {
            "partner": cod["partner"],
            "operation": cod["operation"],
            "codesigned_label": cod["label"],
            "conventional_label": conv.loc[cod["partner"], "label"].to_numpy(),
        },
        index=cod.index,
    )


def texture_factor(implement_id: str, texture: str = "medium", mode: str = "category") -> float:
    """Soil-texture factor F_i of one implement.

    Parameters
    ----------
    implement_id : str
        Implement id of either library.
    texture : {"fine", "medium", "coarse"}
        D497.7 texture class; the book uses ``"medium"`` throughout.
    mode : {"category", "d497"}
        ``"category"``: the original study's category averages (default, decision D-42);
        ``"d497"``: D497.7's per-implement factors, a co-designed tool taking its partner's.

    Returns
    -------
    float
        F_i. [-]
    """
    if texture not in TEXTURES:
        raise ParameterError(f"texture: got {texture!r}; allowed are {list(TEXTURES)}")
    if mode not in TEXTURE_MODES:
        raise ParameterError(f"texture_mode: got {mode!r}; allowed are {list(TEXTURE_MODES)}")
    row = implement(implement_id)
    if mode == "category":
        return float(_texture_table().loc[row["category"], texture])
    conv_id = (
        row["partner"]
        if "partner" in row.index and isinstance(row["partner"], str)
        else implement_id
    )
    return float(_conventional().loc[conv_id, f"fi_d497_{texture}"])


@cache
def _agronomic() -> pd.DataFrame:
    frame = read_table(
        AGRONOMIC_FILE,
        required_columns=("codesigned", "operation", "reduction_source", "equivalence"),
    ).set_index("codesigned")
    missing = sorted(set(_codesigned().index) - set(frame.index))
    extra = sorted(set(frame.index) - set(_codesigned().index))
    if missing or extra:
        raise DataFileError(
            f"{AGRONOMIC_FILE}: rows must match the co-designed library "
            f"(missing {missing}, unknown {extra})"
        )
    return frame


def agronomic_table() -> pd.DataFrame:
    """Paper tab:agronomic (copy).

    Draft-reduction source and agronomic-equivalence status per co-designed operation, indexed by
    co-designed id in the paper's row order.
    """
    return _agronomic().copy()
