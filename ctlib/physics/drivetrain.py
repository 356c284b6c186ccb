"""Decomposed drivetrain efficiency: six sourced components instead of one lumped 0.5 (sec:drivetrain).

The one-way chain battery -> cable is the product of six component efficiencies
(eq:eta-chain); two presets are bundled in ``data/drivetrain_presets.csv``. The one-way
product sizes the motor; the energy budget uses an effective efficiency that adds a small
four-quadrant recovery credit (decision D-03).
"""

from __future__ import annotations

from functools import cache

import numpy as np
import pandas as pd
from numpy.typing import ArrayLike, NDArray

from ctlib.data import read_table
from ctlib.errors import DataFileError, ParameterError
from ctlib.validation import check_in_range, check_integer, check_unit_interval

__all__ = [
    "COMPONENTS",
    "DRIVETRAIN_FILE",
    "PRESETS",
    "REGEN_CREDIT_FACTOR",
    "chain_efficiency",
    "component_efficiencies",
    "decomposition_table",
    "effective_efficiency",
    "one_way_efficiency",
    "presets_table",
]

DRIVETRAIN_FILE = "drivetrain_presets.csv"
_COLUMNS = ("preset", "order", "component_id", "component", "symbol", "efficiency", "source")

#: The bundled presets: low-cost baseline and best-of-class premium.
PRESETS = ("baseline", "premium")
#: Components of the chain in the order of eq:eta-chain.
COMPONENTS = ("motor", "inverter", "gearbox", "drum", "sheave", "cable")
#: Multiplier from the one-way product to the energy-budget efficiency (0.518 / 0.50, D-03).
REGEN_CREDIT_FACTOR = 1.036


@cache
def _table() -> pd.DataFrame:
    table = read_table(DRIVETRAIN_FILE, required_columns=_COLUMNS)
    eff = pd.to_numeric(table["efficiency"], errors="coerce")
    bad = ~np.isfinite(eff) | (eff <= 0) | (eff > 1)
    if bad.any():
        row = table.loc[bad.idxmax()]
        raise DataFileError(
            f"{DRIVETRAIN_FILE}: {row['preset']}/{row['component_id']}: efficiency "
            f"{row['efficiency']} outside the allowed range (0, 1]"
        )
    table["efficiency"] = eff.astype(float)
    for preset in PRESETS:
        got = tuple(table.loc[table["preset"] == preset].sort_values("order")["component_id"])
        if got != COMPONENTS:
            raise DataFileError(
                f"{DRIVETRAIN_FILE}: preset {preset!r} has components {list(got)}; "
                f"expected {list(COMPONENTS)}"
            )
    return table


def presets_table() -> pd.DataFrame:
    """The bundled component efficiencies, one row per preset and component (long format)."""
    return _table().copy()


def _check_preset(preset: str) -> str:
    presets = tuple(_table()["preset"].unique())
    if preset not in presets:
        raise ParameterError(
            f"preset: unknown drivetrain preset {preset!r}; known are {list(presets)}"
        )
    return preset


def component_efficiencies(preset: str = "baseline") -> pd.Series:
    """Efficiencies of the six components of a preset, indexed by component id [-]."""
    table = _table()
    rows = table.loc[table["preset"] == _check_preset(preset)].sort_values("order")
    return pd.Series(rows["efficiency"].to_numpy(), index=rows["component_id"], name=preset)


def chain_efficiency(efficiencies: ArrayLike, axis: int = -1) -> NDArray[np.float64] | float:
    """One-way drivetrain efficiency as the product of its components.

    Implements eq:eta-chain, eta = eta_motor eta_ctrl eta_gearbox eta_drum eta_pulley eta_cable.
    Vectorised: a (n_samples, 6) array of sampled components gives n_samples chain values.

    Parameters
    ----------
    efficiencies : array_like
        Component efficiencies, each in (0, 1], along ``axis``. [-]
    axis : int
        Axis holding the components, in [-ndim, ndim - 1] of ``efficiencies``.

    Returns
    -------
    float or numpy.ndarray
        Product along ``axis``. [-]
    """
    eff = check_unit_interval("efficiencies", efficiencies)
    if eff.ndim == 0:
        raise ParameterError(
            "efficiencies: expected an array of component efficiencies, got a scalar"
        )
    axis = check_integer("axis", axis, -eff.ndim, eff.ndim - 1)
    prod = np.prod(eff, axis=axis)
    return float(prod) if np.ndim(prod) == 0 else prod


def one_way_efficiency(preset: str = "baseline", *, printed: bool = False) -> float:
    """One-way chain product of a bundled preset.

    Parameters
    ----------
    preset : {"baseline", "premium"}
        Preset of ``data/drivetrain_presets.csv``.
    printed : bool
        Return the product rounded to two decimals as the paper prints and uses it for motor
        sizing (0.50 / 0.74; tab:motor reproduces only with these) instead of the exact
        product (0.5014 / 0.7425).

    Returns
    -------
    float
        eta. [-]
    """
    eta = float(chain_efficiency(component_efficiencies(preset).to_numpy()))
    return round(eta, 2) if printed else eta


def effective_efficiency(
    eta_one_way: ArrayLike, regen_credit_factor: ArrayLike = REGEN_CREDIT_FACTOR
) -> NDArray[np.float64] | float:
    """Energy-budget efficiency: the one-way chain times the four-quadrant recovery credit.

    The credit factor 1.036 reproduces the paper's 0.50 -> 0.518 (about 3.5 %); it is an
    assumption of the paper, not derived from eq:regen (decision D-03).

    Parameters
    ----------
    eta_one_way : array_like
        One-way chain efficiency, in (0, 1]. [-]
    regen_credit_factor : array_like
        Multiplier, >= 1. [-]

    Returns
    -------
    float or numpy.ndarray
        eta_eff, at most 1. [-]

    Raises
    ------
    ctlib.errors.ParameterError
        If the credited efficiency would exceed 1.
    """
    eta = check_unit_interval("eta_one_way", eta_one_way)
    k = check_in_range("regen_credit_factor", regen_credit_factor, 1.0, None)
    eff = eta * k
    if np.any(eff > 1):
        eta_b, k_b = np.broadcast_arrays(eta, k)
        i = int(np.argmax(np.ravel(eff > 1)))
        e, f = float(np.ravel(eta_b)[i]), float(np.ravel(k_b)[i])
        raise ParameterError(
            f"regen_credit_factor: {f:g} x eta_one_way {e:g} gives an effective efficiency "
            f"{e * f:g} above 1; the allowed range of the product is (0, 1]"
        )
    return float(eff) if eff.ndim == 0 else eff


def decomposition_table() -> pd.DataFrame:
    """tab:eta-decomposition: component efficiencies of both presets, their sources and products.

    Returns
    -------
    pandas.DataFrame
        Index: component names plus a final ``"Product"`` row; columns: one per preset and
        ``source``.
    """
    table = _table()
    base = table.loc[table["preset"] == PRESETS[0]].sort_values("order").set_index("component_id")
    out = pd.DataFrame(index=pd.Index(base["component"].tolist(), name="component"))
    for preset in PRESETS:
        out[preset] = component_efficiencies(preset).to_numpy()
    out["source"] = [s.split(" (paper")[0] for s in base["source"]]
    product = pd.DataFrame(
        {**{p: [one_way_efficiency(p)] for p in PRESETS}, "source": ["eq:eta-chain"]},
        index=pd.Index(["Product"], name="component"),
    )
    return pd.concat([out, product])
