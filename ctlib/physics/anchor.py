"""Anchor reaction envelope: how many helical augers hold a given cable load (sec:anchor)."""

from __future__ import annotations

from functools import cache

import numpy as np
import pandas as pd
from numpy.typing import ArrayLike, NDArray

from ctlib.data import read_table
from ctlib.errors import DataFileError, ParameterError
from ctlib.validation import (
    as_scalar,
    check_in_range,
    check_integer,
    check_nonnegative,
    check_positive,
)

__all__ = [
    "ANCHOR_AUGERS",
    "AUGER_SAFETY_FACTOR",
    "MAIN_UNIT_AUGERS",
    "NOMINAL",
    "WORST_CASE",
    "ZONES",
    "allowable_load_n",
    "anchor_zone",
    "auger_capacity_n",
    "auger_table",
    "augers_required",
    "capacity_table",
    "nominal_capacity_n",
]

#: Working safety factor on the anchor load (paper sec:anchor).
AUGER_SAFETY_FACTOR = 1.15


def augers_required(
    load_n: ArrayLike, capacity_n: ArrayLike, safety_factor: ArrayLike = AUGER_SAFETY_FACTOR
) -> NDArray[np.int64]:
    """Number of helical augers needed to hold an anchor load.

    Implements n = max(1, ceil(SF * T / c)) of sec:anchor (spec decision D-09).

    Parameters
    ----------
    load_n : array_like
        Anchor load T (cable tension at the anchor, or the draft). [N]
    capacity_n : array_like
        Lateral working capacity of one auger c (400 N loose sand, 2000 N medium-dense). [N]
    safety_factor : array_like
        Working safety factor SF, at least 1. [-]

    Returns
    -------
    numpy.ndarray of int
        Auger count, broadcast over the inputs.
    """
    load = check_nonnegative("load_n", load_n, unit="N")
    cap = check_positive("capacity_n", capacity_n, unit="N")
    sf = check_in_range("safety_factor", safety_factor, 1.0, None)
    # A tiny relative guard keeps exact multiples (e.g. 9 x 400 N / 1.15) from rounding up
    # through floating-point noise.
    ratio = sf * load / cap
    return np.maximum(1, np.ceil(ratio * (1 - 1e-12))).astype(np.int64)


# --- capacity references and the anchor envelope (sec:anchor, fig:f2) -----------------------

#: Augers installed on the Anchor (3 x 3) and on the Main Unit (paper sec:anchor; data.md §3).
ANCHOR_AUGERS = 9
MAIN_UNIT_AUGERS = 4

#: Ids of the two capacity references in ``data/anchor_capacity.csv``.
WORST_CASE = "khand_2024"
NOMINAL = "magnum_2024"

CAPACITY_FILE = "anchor_capacity.csv"
_CAPACITY_COLUMNS = ("id", "reference", "capacity_n", "soil", "head", "role", "basis", "source")

#: Zone labels of :func:`anchor_zone` (decision D-10).
ZONES = ("loose-sand feasible", "medium-dense only", "beyond the Anchor")


@cache
def _capacity_table() -> pd.DataFrame:
    table = read_table(CAPACITY_FILE, required_columns=_CAPACITY_COLUMNS)
    values = pd.to_numeric(table["capacity_n"], errors="coerce")
    bad = ~np.isfinite(values) | (values <= 0)
    if bad.any():
        row = table.loc[bad.idxmax()]
        raise DataFileError(
            f"{CAPACITY_FILE}: {row['id']}: capacity_n = {row['capacity_n']}; "
            "a positive number of newtons is required"
        )
    table["capacity_n"] = values.astype(float)
    missing = {WORST_CASE, NOMINAL} - set(table["id"])
    if missing:
        raise DataFileError(f"{CAPACITY_FILE}: missing reference(s) {sorted(missing)}")
    return table.set_index("id")


def capacity_table() -> pd.DataFrame:
    """Per-auger lateral capacity references with soil, head fixity, role and source."""
    return _capacity_table().copy()


def auger_capacity_n(reference: str) -> float:
    """Per-auger lateral working capacity of reference ``"khand_2024"`` or ``"magnum_2024"`` [N]."""
    table = _capacity_table()
    if reference not in table.index:
        raise ParameterError(
            f"reference: unknown capacity reference {reference!r}; known are {list(table.index)}"
        )
    return float(table.loc[reference, "capacity_n"])


def nominal_capacity_n(n_augers: ArrayLike, capacity_n: ArrayLike) -> NDArray[np.float64]:
    """Nominal capacity of an auger group, n c (the 9-auger lines 3.6 / 18 kN of fig:f2) [N]."""
    n = check_positive("n_augers", n_augers)
    cap = check_positive("capacity_n", capacity_n, unit="N")
    return n * cap


def allowable_load_n(
    n_augers: ArrayLike, capacity_n: ArrayLike, safety_factor: ArrayLike = AUGER_SAFETY_FACTOR
) -> NDArray[np.float64]:
    """Largest load an auger group holds at the working safety factor, n c / SF [N]."""
    sf = check_in_range("safety_factor", safety_factor, 1.0, None)
    return nominal_capacity_n(n_augers, capacity_n) / sf


def anchor_zone(
    load_n: ArrayLike,
    installed_augers: int = ANCHOR_AUGERS,
    worst_case_n: float | None = None,
    nominal_n: float | None = None,
    safety_factor: float = AUGER_SAFETY_FACTOR,
) -> NDArray[np.str_]:
    """Soil regime in which the installed Anchor holds a load (decision D-10).

    "loose-sand feasible" if the worst-case count is within the installed augers,
    "medium-dense only" if only the nominal count is, "beyond the Anchor" otherwise.

    Parameters
    ----------
    load_n : array_like
        Anchor load (P50 draft of an implement, or its anchor tension). [N]
    installed_augers : int
        Augers on the Anchor, >= 1; default 9.
    worst_case_n, nominal_n : float, optional
        Per-auger capacities; default the Khand 400 N and Magnum 2000 N references. [N]
    safety_factor : float
        Working safety factor of the counts; default 1.15.

    Returns
    -------
    numpy.ndarray of str
        One of :data:`ZONES` per load.
    """
    installed = check_integer("installed_augers", installed_augers, 1, None)
    worst = (
        auger_capacity_n(WORST_CASE)
        if worst_case_n is None
        else as_scalar("worst_case_n", check_positive("worst_case_n", worst_case_n, unit="N"))
    )
    nominal = (
        auger_capacity_n(NOMINAL)
        if nominal_n is None
        else as_scalar("nominal_n", check_positive("nominal_n", nominal_n, unit="N"))
    )
    n_worst = augers_required(load_n, worst, safety_factor)
    n_nominal = augers_required(load_n, nominal, safety_factor)
    return np.where(
        n_worst <= installed,
        ZONES[0],
        np.where(n_nominal <= installed, ZONES[1], ZONES[2]),
    )


def auger_table(loads_n: pd.Series, safety_factor: float = AUGER_SAFETY_FACTOR) -> pd.DataFrame:
    """Auger counts of named loads on every capacity reference, with the Anchor zone.

    Parameters
    ----------
    loads_n : pandas.Series
        Loads indexed by name (implement, reference point). [N]
    safety_factor : float
        Working safety factor, a single number >= 1; default 1.15.

    Returns
    -------
    pandas.DataFrame
        Columns ``load_n``, ``augers_<reference>`` for each reference, ``zone``.
    """
    if not isinstance(loads_n, pd.Series):
        raise ParameterError(
            f"loads_n: expected a pandas Series of loads in N indexed by name, "
            f"got {type(loads_n).__name__}"
        )
    load = check_nonnegative("loads_n", loads_n.to_numpy(), unit="N")
    safety_factor = as_scalar(
        "safety_factor", check_in_range("safety_factor", safety_factor, 1.0, None)
    )
    out = pd.DataFrame({"load_n": load}, index=loads_n.index)
    for ref, cap in _capacity_table()["capacity_n"].items():
        out[f"augers_{ref}"] = augers_required(load, cap, safety_factor)
    out["zone"] = anchor_zone(load, safety_factor=safety_factor)
    return out
