"""The operating envelope: energy balance and economics over climate × farm size (sec:envelope).

A 60 × 60 grid of annual global horizontal irradiation (GHI, 800–2300 kWh/m²/yr, linear) and
annual worked area (1–1000 ha/yr, logarithmic); in every cell (spec models.md §18):

* harvest from the linear PV fit of eq:harvest, ``E_harv = α A_PV GHI`` (α = 0.169, PV only,
  decisions D-33 and D-44; the energy chapter's fit :func:`ctlib.energy.analysis.harvest_alpha` gives
  0.1695, and the tests assert the two agree within 0.005);
* demand ``E_dem = e_ha A + E_idle``: the screening model's energy per hectare (one
  :func:`ctlib.screening.evaluate` call, 8.89 kWh/ha) times the area, plus an idle load of
  50 W all year (438 kWh/yr, D-33);
* annual surplus ``E_harv − E_dem``, grid import ``max(0, E_dem − E_harv)`` and its share of
  the demand;
* replacement- and additive-frame NPV and the replacement-frame discounted payback from
  :mod:`ctlib.economics`, with the farm size and the grid import as arrays (one call each).

>>> from ctlib import envelope
>>> s = envelope.sweep().summary()
>>> round(s["npv_positive_replacement_pct"]), round(s["payback_max_yr"], 2)
(100, 3.06)
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any, Literal

import numpy as np
import pandas as pd
from numpy.typing import ArrayLike, NDArray

from ctlib import economics, params, screening
from ctlib.constants import HA_PER_DECARE, WH_PER_KWH
from ctlib.errors import ParameterError
from ctlib.params import ReferenceParams
from ctlib.validation import (
    check_in_range,
    check_integer,
    check_nonnegative,
    check_positive,
    check_scalar,
    guard_params,
)

__all__ = [
    "ALPHA",
    "AREA_RANGE_HA_PER_YR",
    "FLAT_WIND_KWH_PER_YR",
    "GHI_RANGE_KWH_M2",
    "GRID_SIZE",
    "HEADLINE",
    "HOURS_PER_YEAR",
    "IDLE_KWH_PER_YR",
    "IDLE_POWER_W",
    "INVESTOR_THRESHOLD_YR",
    "MAX_AXIS_POINTS",
    "OFF_REFERENCE_DESIGNS",
    "OFF_SEASON_IDLE_KWH_PER_YR",
    "REFERENCE_CHOICES",
    "SITE_AREA_HA_PER_YR",
    "SITE_TABLE_FORMATS",
    "EnvelopeResult",
    "annual_demand_kwh",
    "annual_harvest_kwh",
    "area_axis",
    "energy_kwh_per_ha",
    "energy_positive_ghi_kwh_m2",
    "ghi_axis",
    "off_reference",
    "single_unit_capacity_ha_per_yr",
    "site_balance_table",
    "site_points",
    "summary",
    "sweep",
]

Array = NDArray[np.float64]

#: Linear PV harvest coefficient of eq:harvest used by the envelope (paper 0.169, D-44). [-]
ALPHA = 0.169
#: Annual GHI range of the sweep (linear spacing). [kWh/m²/yr]
GHI_RANGE_KWH_M2 = (800.0, 2300.0)
#: Annual worked-area range of the sweep (logarithmic spacing). [ha/yr]
AREA_RANGE_HA_PER_YR = (1.0, 1000.0)
#: Cells per axis of the paper's sweep.
GRID_SIZE = 60
#: Idle housekeeping load charged all year (D-33). [W]
IDLE_POWER_W = 50.0
HOURS_PER_YEAR = 8760.0
#: The idle load over the year, 50 W × 8760 h (D-33). [kWh/yr]
IDLE_KWH_PER_YR = IDLE_POWER_W * HOURS_PER_YEAR / WH_PER_KWH
#: D-33's alternative idle load, charged outside the working season only. [kWh/yr]
OFF_SEASON_IDLE_KWH_PER_YR = 234.0
#: D-33's alternative flat annual yield of the wind turbine. [kWh/yr]
FLAT_WIND_KWH_PER_YR = 876.0
#: The modelling choices of the paper's envelope (eq:harvest PV only, idle all year, D-33/D-44):
#: the chapter checks the paper's values only at these.
REFERENCE_CHOICES = {"alpha": ALPHA, "idle_kwh_per_yr": IDLE_KWH_PER_YR, "wind_kwh_per_yr": 0.0}
#: Payback threshold of an investor, drawn as a contour in fig:f21. [yr]
INVESTOR_THRESHOLD_YR = 2.0
#: Annual area at which the six sites are placed in fig:f21. [ha/yr]
SITE_AREA_HA_PER_YR = 25.0
#: Most points an axis of the sweep may have (the grid holds n_ghi × n_area cells).
MAX_AXIS_POINTS = 10_000


def ghi_axis(
    n: int = GRID_SIZE, lower: float = GHI_RANGE_KWH_M2[0], upper: float = GHI_RANGE_KWH_M2[1]
) -> Array:
    """Linearly spaced annual GHI values of the sweep [kWh/m²/yr].

    ``n`` points (an integer, 2 to :data:`MAX_AXIS_POINTS`) from ``lower`` to ``upper``, one
    number each with ``0 < lower < upper``.
    """
    count, lo, hi = _check_axis("ghi", n, lower, upper, "kWh/m2/yr")
    return np.linspace(lo, hi, count)


def area_axis(
    n: int = GRID_SIZE,
    lower: float = AREA_RANGE_HA_PER_YR[0],
    upper: float = AREA_RANGE_HA_PER_YR[1],
) -> Array:
    """Logarithmically spaced annual worked areas of the sweep [ha/yr].

    ``n`` points (an integer, 2 to :data:`MAX_AXIS_POINTS`) from ``lower`` to ``upper``, one
    number each with ``0 < lower < upper``.
    """
    count, lo, hi = _check_axis("area", n, lower, upper, "ha/yr")
    return np.logspace(np.log10(lo), np.log10(hi), count)


def _check_axis(axis: str, n: Any, lower: Any, upper: Any, unit: str) -> tuple[int, float, float]:
    """An axis' point count in [2, :data:`MAX_AXIS_POINTS`] and its bounds ``0 < lower < upper``.

    The bounds are one finite number each (an infinite bound gave NaN cells); the messages
    name the argument (``n``, ``lower``, ``upper``).
    """
    count = check_integer("n", n, 2, MAX_AXIS_POINTS)
    lo = check_scalar("lower", lower, 0.0, lower_inclusive=False, unit=unit)
    hi = check_scalar("upper", upper, 0.0, lower_inclusive=False, unit=unit)
    if not hi > lo:
        raise ParameterError(
            f"upper: the {axis} axis' upper bound {hi:g} must exceed its lower bound {lo:g}"
        )
    return count, lo, hi


def annual_harvest_kwh(
    ghi_kwh_m2: ArrayLike, pv_area_m2: ArrayLike, alpha: ArrayLike = ALPHA
) -> Array:
    """Annual PV harvest of the linear fit, ``α A_PV GHI`` (implements eq:harvest) [kWh/yr].

    Parameters
    ----------
    ghi_kwh_m2 : array_like
        Annual global horizontal irradiation. [kWh/m²/yr]
    pv_area_m2 : array_like
        PV area. [m²]
    alpha : array_like
        Fitted harvest coefficient, in (0, 1]. [-]
    """
    ghi = check_nonnegative("ghi_kwh_m2", ghi_kwh_m2, unit="kWh/m2/yr")
    area = check_nonnegative("pv_area_m2", pv_area_m2, unit="m2")
    a = check_in_range("alpha", alpha, 0.0, 1.0, lower_inclusive=False)
    return a * area * ghi


def annual_demand_kwh(
    area_ha_per_yr: ArrayLike,
    energy_kwh_per_ha: ArrayLike,
    idle_kwh_per_yr: ArrayLike = IDLE_POWER_W * HOURS_PER_YEAR / WH_PER_KWH,
) -> Array:
    """Annual electrical demand, ``e_ha A + E_idle`` [kWh/yr]."""
    area = check_nonnegative("area_ha_per_yr", area_ha_per_yr, unit="ha/yr")
    e_ha = check_nonnegative("energy_kwh_per_ha", energy_kwh_per_ha, unit="kWh/ha")
    idle = check_nonnegative("idle_kwh_per_yr", idle_kwh_per_yr, unit="kWh/yr")
    return e_ha * area + idle


def energy_kwh_per_ha(
    p: ReferenceParams | None = None, throughput_mode: Literal["energy", "min"] = "energy"
) -> float:
    """Delivered energy per hectare of a (scalar) design, from one screening call [kWh/ha]."""
    p = params.reference() if p is None else p
    if p.shape != ():
        raise ParameterError(
            f"envelope: the parameter set has array fields of shape {p.shape}; the envelope "
            "sweeps climate and farm size for one design"
        )
    r = screening.evaluate(p, throughput_mode=throughput_mode)
    return float(r.energy_wh_per_decare) / HA_PER_DECARE / WH_PER_KWH


def single_unit_capacity_ha_per_yr(p: ReferenceParams | None = None) -> float:
    """Area one unit covers in a year at the off-grid throughput, dec/day × days / 10 [ha/yr].

    ≈197 ha/yr at the reference (paper ≈200): beyond it the envelope's farm implies a fleet.
    """
    p = params.reference() if p is None else p
    r = screening.evaluate(p)
    return float(r.decares_per_day) * float(p.op_days_per_year) * HA_PER_DECARE


@dataclass(frozen=True, eq=False)
class EnvelopeResult:
    """All cells of the envelope; 2-d fields have shape ``(n_ghi, n_area)`` (GHI on axis 0)."""

    ghi_kwh_m2: Array
    """GHI axis. [kWh/m²/yr]"""
    area_ha_per_yr: Array
    """Annual worked-area axis. [ha/yr]"""
    alpha: float
    energy_kwh_per_ha: float
    idle_kwh_per_yr: float
    harvest_kwh: Array
    """Annual harvest per GHI row (PV, plus any wind), shape ``(n_ghi, 1)``. [kWh/yr]"""
    demand_kwh: Array
    """Annual demand per area column, shape ``(1, n_area)``. [kWh/yr]"""
    surplus_kwh: Array
    """Annual harvest minus demand. [kWh/yr]"""
    grid_kwh: Array
    """Annual grid import, max(0, demand − harvest). [kWh/yr]"""
    grid_share: Array
    """Grid import over demand. [-]"""
    npv_replacement_eur: Array
    """NPV of the replacement frame (870 EUR at risk at the reference). [EUR]"""
    npv_additive_eur: Array
    """NPV of the additive frame (the whole capex at risk). [EUR]"""
    payback_yr: Array
    """Replacement-frame discounted payback. [yr]"""

    @property
    def shape(self) -> tuple[int, int]:
        """(n_ghi, n_area)."""
        return (self.ghi_kwh_m2.size, self.area_ha_per_yr.size)

    def summary(self) -> dict[str, float]:
        """The statistics the paper quotes for fig:f21 (percentages of the cells).

        Keys: ``cells``, ``npv_positive_replacement_pct``, ``npv_positive_additive_pct``,
        ``energy_positive_pct``, ``payback_max_yr``, ``payback_median_yr``,
        ``payback_min_yr``, ``payback_within_threshold_pct`` (≤ 2 yr),
        ``worst_npv_replacement_eur``, ``best_npv_replacement_eur``.
        """
        return {
            "cells": float(self.surplus_kwh.size),
            "npv_positive_replacement_pct": 100.0 * float(np.mean(self.npv_replacement_eur > 0)),
            "npv_positive_additive_pct": 100.0 * float(np.mean(self.npv_additive_eur > 0)),
            "energy_positive_pct": 100.0 * float(np.mean(self.surplus_kwh >= 0)),
            "payback_max_yr": float(self.payback_yr.max()),
            "payback_median_yr": float(np.median(self.payback_yr)),
            "payback_min_yr": float(self.payback_yr.min()),
            "payback_within_threshold_pct": 100.0
            * float(np.mean(self.payback_yr <= INVESTOR_THRESHOLD_YR)),
            "worst_npv_replacement_eur": float(self.npv_replacement_eur.min()),
            "best_npv_replacement_eur": float(self.npv_replacement_eur.max()),
        }

    def frame(self) -> pd.DataFrame:
        """One row per cell (GHI-major order) with every field."""
        g, a = np.meshgrid(self.ghi_kwh_m2, self.area_ha_per_yr, indexing="ij")
        shape = self.shape
        cols = {
            "ghi_kwh_m2": g,
            "area_ha_per_yr": a,
            "harvest_kwh": np.broadcast_to(self.harvest_kwh, shape),
            "demand_kwh": np.broadcast_to(self.demand_kwh, shape),
            "surplus_kwh": self.surplus_kwh,
            "grid_kwh": self.grid_kwh,
            "grid_share": self.grid_share,
            "npv_replacement_eur": self.npv_replacement_eur,
            "npv_additive_eur": self.npv_additive_eur,
            "payback_yr": self.payback_yr,
        }
        return pd.DataFrame({k: np.ravel(v) for k, v in cols.items()})


def sweep(
    p: ReferenceParams | None = None,
    *,
    ghi_kwh_m2: ArrayLike | None = None,
    area_ha_per_yr: ArrayLike | None = None,
    alpha: float = ALPHA,
    idle_kwh_per_yr: float = IDLE_KWH_PER_YR,
    wind_kwh_per_yr: float = 0.0,
    throughput_mode: Literal["energy", "min"] = "energy",
) -> EnvelopeResult:
    """Evaluate the envelope over the GHI × farm-size grid (fig:f21).

    Parameters
    ----------
    p : ReferenceParams, optional
        The design (scalar fields; default the reference). Its farm size is replaced by the
        area axis; the PV area, prices, rate and horizon are its own.
    ghi_kwh_m2, area_ha_per_yr : array_like, optional
        The axes (default: 60 linear GHI values 800–2300, 60 log areas 1–1000).
    alpha : float
        Harvest coefficient of eq:harvest, one number in (0, 1] (default 0.169).
    idle_kwh_per_yr : float
        Idle load over the year, one number ≥ 0 (default 50 W × 8760 h = 438 kWh; 234 kWh is
        the off-season-only alternative of D-33). [kWh/yr]
    wind_kwh_per_yr : float
        Annual wind harvest added to every cell, one number ≥ 0 (default 0: eq:harvest is PV
        only; 876 kWh is D-33's alternative). [kWh/yr]
    throughput_mode : {"energy", "min"}
        Passed to the screening call (energy per decare does not depend on it).
    """
    a = check_scalar("alpha", alpha, 0.0, 1.0, lower_inclusive=False)
    idle = check_scalar("idle_kwh_per_yr", idle_kwh_per_yr, 0.0, unit="kWh/yr")
    wind = check_scalar("wind_kwh_per_yr", wind_kwh_per_yr, 0.0, unit="kWh/yr")
    p = params.reference() if p is None else p
    e_ha = energy_kwh_per_ha(p, throughput_mode)
    ghi = ghi_axis() if ghi_kwh_m2 is None else check_positive("ghi_kwh_m2", ghi_kwh_m2)
    area = (
        area_axis()
        if area_ha_per_yr is None
        else check_positive("area_ha_per_yr", area_ha_per_yr, unit="ha/yr")
    )
    for name, axis in (("ghi_kwh_m2", ghi), ("area_ha_per_yr", area)):
        if axis.ndim != 1 or axis.size == 0:
            raise ParameterError(
                f"{name}: expected a 1-d axis of at least one value, got shape {axis.shape}"
            )
    harvest = annual_harvest_kwh(ghi[:, None], p.pv_area_m2, a) + wind
    demand = annual_demand_kwh(area[None, :], e_ha, idle)
    surplus = harvest - demand
    grid = np.maximum(demand - harvest, 0.0)
    # The economics broadcast over the farm-size axis and the grid import of every cell.
    cells = p.replace(farm_area_ha_per_yr=area[None, :])
    npv_rep = economics.npv_replacement_eur(cells, grid_kwh_per_yr=grid)
    npv_add = economics.npv_additive_eur(cells, grid_kwh_per_yr=grid)
    payback = economics.discounted_payback_yr(cells, frame="replacement", grid_kwh_per_yr=grid)
    shape = (ghi.size, area.size)
    return EnvelopeResult(
        ghi_kwh_m2=ghi,
        area_ha_per_yr=area,
        alpha=a,
        energy_kwh_per_ha=e_ha,
        idle_kwh_per_yr=idle,
        harvest_kwh=harvest,
        demand_kwh=demand,
        surplus_kwh=surplus,
        grid_kwh=grid,
        grid_share=grid / np.broadcast_to(demand, shape),
        npv_replacement_eur=np.broadcast_to(npv_rep, shape),
        npv_additive_eur=np.broadcast_to(npv_add, shape),
        payback_yr=np.broadcast_to(payback, shape),
    )


def site_points(
    p: ReferenceParams | None = None,
    *,
    area_ha_per_yr: float = SITE_AREA_HA_PER_YR,
    alpha: float = ALPHA,
    idle_kwh_per_yr: float = IDLE_KWH_PER_YR,
) -> pd.DataFrame:
    """The bundled climate sites placed in the envelope at their published annual GHI.

    Parameters
    ----------
    p : ReferenceParams, optional
        Scalar design (default: the reference); its PV area sets the harvest.
    area_ha_per_yr : float
        Annual worked area of every site, one number ≥ 0. [ha/yr]
    alpha : float
        Harvest coefficient α of the linear fit, one number in (0, 1]. [-]
    idle_kwh_per_yr : float
        Idle load over the year, one number ≥ 0. [kWh/yr]

    Returns
    -------
    DataFrame
        Index ``site_id``; columns ``name``, ``ghi_kwh_m2``, ``area_ha_per_yr``,
        ``harvest_kwh``, ``demand_kwh``, ``surplus_kwh``, ``energy_positive``.
    """
    from ctlib.energy import site_table

    area = check_scalar("area_ha_per_yr", area_ha_per_yr, 0.0, unit="ha/yr")
    a = check_scalar("alpha", alpha, 0.0, 1.0, lower_inclusive=False)
    idle = check_scalar("idle_kwh_per_yr", idle_kwh_per_yr, 0.0, unit="kWh/yr")
    p = params.reference() if p is None else p
    sites = site_table().set_index("site_id")
    ghi = sites["published_ghi_kwh_m2"].to_numpy(float)
    harvest = annual_harvest_kwh(ghi, p.pv_area_m2, a)
    demand = annual_demand_kwh(area, energy_kwh_per_ha(p), idle)
    surplus = harvest - demand
    return pd.DataFrame(
        {
            "name": sites["name"],
            "ghi_kwh_m2": ghi,
            "area_ha_per_yr": area,
            "harvest_kwh": harvest,
            "demand_kwh": float(demand),
            "surplus_kwh": surplus,
            "energy_positive": surplus >= 0,
        },
        index=sites.index,
    )


def energy_positive_ghi_kwh_m2(
    area_ha_per_yr: float = 25.0, p: ReferenceParams | None = None
) -> float:
    """Annual GHI above which the linear harvest covers the annual demand of one farm size.

    Inverts ``α A_PV GHI = e_ha A + E_idle`` for GHI, with :data:`ALPHA` and the design's PV
    area (moved here from the audit, where it was model code).

    Parameters
    ----------
    area_ha_per_yr : float
        Annual worked area [ha/yr], 25 by default.
    p : ReferenceParams, optional
        Scalar design; the reference by default.

    Returns
    -------
    float
        Break-even annual GHI [kWh/m²/yr].
    """
    area = check_scalar("area_ha_per_yr", area_ha_per_yr, 0.0, lower_inclusive=False, unit="ha/yr")
    p = params.reference() if p is None else p
    demand = float(annual_demand_kwh(area, energy_kwh_per_ha(p)))
    return demand / (ALPHA * float(p.pv_area_m2))


def summary(
    p: ReferenceParams | None = None,
    *,
    alpha: float = ALPHA,
    idle_kwh_per_yr: float = IDLE_KWH_PER_YR,
    wind_kwh_per_yr: float = 0.0,
) -> dict[str, float | int | str]:
    """Every number the envelope chapter quotes, units in the keys.

    Parameters
    ----------
    p : ReferenceParams, optional
        Scalar design (default: the reference).
    alpha : float
        Harvest coefficient of eq:harvest. [-]
    idle_kwh_per_yr, wind_kwh_per_yr : float
        Idle load and flat wind yield of the sweep (D-33). [kWh/yr]

    Returns
    -------
    dict
        *The grid*: ``n_cells``, ``n_ghi_steps``, ``n_area_steps``, its ends
        ``ghi_lo_kwh_m2``/``ghi_hi_kwh_m2`` [kWh/m²/yr] and ``area_lo_ha_per_yr``/
        ``area_hi_ha_per_yr`` [ha/yr]. *The cell model*: ``alpha`` (used) and the energy
        chapter's fit ``alpha_fit`` with its site range ``alpha_fit_lo``/``alpha_fit_hi`` [-],
        ``pv_area_m2``, ``energy_kwh_per_ha``, the idle load ``idle_kwh_per_yr`` [kWh/yr] and
        ``idle_w`` [W], the harvest range ``harvest_lo_kwh_per_yr``/``harvest_hi_kwh_per_yr``,
        the prices and rates ``grid_price_eur_kwh``, ``diesel_price_eur_l``, ``rate_pct``,
        ``horizon_yr``, the capital at risk ``delta_eur``. *The statistics of the cells* [%]:
        ``npv_pos_rep_pct``, ``npv_pos_add_pct``, ``energy_pos_pct``, ``payback_2yr_pct``; the
        paybacks ``payback_min_yr``/``payback_median_yr``/``payback_max_yr``, the NPV range
        ``worst_npv_eur``/``best_npv_eur``, the largest farm paying back beyond the investor
        threshold ``slow_area_max_ha_per_yr``, the smallest farm of positive additive NPV
        ``add_area_min_ha_per_yr``, the break-even area at the lowest GHI
        ``breakeven_lowest_ghi_ha_per_yr``, one unit's ``capacity_ha_per_yr``. *The
        reference farm*: ``net_saving_eur_per_yr``, ``maint_saving_eur_per_yr`` and the years
        the maintenance saving alone takes to repay the capital at risk, ``maint_payback_yr``.
        *The sites* at ``site_area_ha_per_yr``: ``n_sites_positive``, the surpluses
        ``beauce_surplus_kwh``/``ludhiana_surplus_kwh`` [kWh/yr], the sites of lowest and
        highest surplus ``lowest_surplus_site``/``highest_surplus_site`` with
        ``lowest_site_surplus_kwh``/``highest_site_surplus_kwh``. *D-33's alternatives*: the
        off-season idle load ``off_season_idle_kwh_per_yr`` and flat wind yield
        ``flat_wind_kwh_per_yr``, with ``alt_idle_energy_pos_pct`` (smaller idle load),
        ``alt_wind_energy_pos_pct``/``alt_wind_npv_rep_pct``/``alt_wind_npv_add_pct`` (both),
        ``alt_beauce_surplus_kwh``/``alt_ludhiana_surplus_kwh``; ``investor_yr`` is the payback
        threshold [yr].
    """
    from ctlib.energy import harvest_alpha

    p = params.reference() if p is None else p
    env = sweep(p, alpha=alpha, idle_kwh_per_yr=idle_kwh_per_yr, wind_kwh_per_yr=wind_kwh_per_yr)
    s = env.summary()
    sites = site_points(p, alpha=alpha, idle_kwh_per_yr=idle_kwh_per_yr)
    fit = harvest_alpha()
    off = {"alpha": alpha, "idle_kwh_per_yr": OFF_SEASON_IDLE_KWH_PER_YR}
    alt_idle = sweep(p, **off).summary()
    alt_wind = sweep(p, wind_kwh_per_yr=FLAT_WIND_KWH_PER_YR, **off).summary()
    alt_sites = site_points(p, **off)
    cash = economics.annual_cash_flow(p)
    delta = float(economics.capex_at_risk_eur(p))
    maint_saving = float(
        cash.diesel_maintenance_avoided_eur_per_yr + cash.cabletract_maintenance_eur_per_yr
    )
    area = np.broadcast_to(env.area_ha_per_yr, env.shape)
    slow = env.payback_yr > INVESTOR_THRESHOLD_YR
    paying = env.npv_additive_eur > 0
    lowest, highest = sites["surplus_kwh"].idxmin(), sites["surplus_kwh"].idxmax()
    return {
        "n_cells": s["cells"],
        "ghi_lo_kwh_m2": env.ghi_kwh_m2[0],
        "ghi_hi_kwh_m2": env.ghi_kwh_m2[-1],
        "area_lo_ha_per_yr": env.area_ha_per_yr[0],
        "area_hi_ha_per_yr": env.area_ha_per_yr[-1],
        "alpha": alpha,
        "alpha_fit": fit.alpha,
        "alpha_fit_lo": min(fit.per_site.values()),
        "alpha_fit_hi": max(fit.per_site.values()),
        "pv_area_m2": p.pv_area_m2,
        "energy_kwh_per_ha": env.energy_kwh_per_ha,
        "idle_kwh_per_yr": idle_kwh_per_yr,
        "idle_w": idle_kwh_per_yr * WH_PER_KWH / HOURS_PER_YEAR,
        "harvest_lo_kwh_per_yr": float(env.harvest_kwh.min()),
        "harvest_hi_kwh_per_yr": float(env.harvest_kwh.max()),
        "grid_price_eur_kwh": p.grid_price_eur_kwh,
        "delta_eur": delta,
        "npv_pos_rep_pct": s["npv_positive_replacement_pct"],
        "npv_pos_add_pct": s["npv_positive_additive_pct"],
        "energy_pos_pct": s["energy_positive_pct"],
        "payback_max_yr": s["payback_max_yr"],
        "payback_median_yr": s["payback_median_yr"],
        "payback_min_yr": s["payback_min_yr"],
        "payback_2yr_pct": s["payback_within_threshold_pct"],
        "slow_area_max_ha_per_yr": float(area[slow].max()) if slow.any() else 0,
        # inf: no farm of the grid has a positive additive NPV (e.g. a huge idle load)
        "add_area_min_ha_per_yr": float(area[paying].min()) if paying.any() else float("inf"),
        "worst_npv_eur": s["worst_npv_replacement_eur"],
        "best_npv_eur": s["best_npv_replacement_eur"],
        "capacity_ha_per_yr": single_unit_capacity_ha_per_yr(p),
        "breakeven_lowest_ghi_ha_per_yr": float(
            (alpha * p.pv_area_m2 * env.ghi_kwh_m2[0] - idle_kwh_per_yr) / env.energy_kwh_per_ha
        ),
        "site_area_ha_per_yr": SITE_AREA_HA_PER_YR,
        "beauce_surplus_kwh": sites.loc["Beauce_FR", "surplus_kwh"],
        "ludhiana_surplus_kwh": sites.loc["Ludhiana_IN", "surplus_kwh"],
        "lowest_surplus_site": lowest,
        "highest_surplus_site": highest,
        "lowest_site_surplus_kwh": sites.loc[lowest, "surplus_kwh"],
        "highest_site_surplus_kwh": sites.loc[highest, "surplus_kwh"],
        "n_sites_positive": int(sites["energy_positive"].sum()),
        "alt_idle_energy_pos_pct": alt_idle["energy_positive_pct"],
        "alt_wind_energy_pos_pct": alt_wind["energy_positive_pct"],
        "alt_wind_npv_rep_pct": alt_wind["npv_positive_replacement_pct"],
        "alt_wind_npv_add_pct": alt_wind["npv_positive_additive_pct"],
        "alt_beauce_surplus_kwh": alt_sites.loc["Beauce_FR", "surplus_kwh"],
        "alt_ludhiana_surplus_kwh": alt_sites.loc["Ludhiana_IN", "surplus_kwh"],
        "horizon_yr": p.horizon_yr,
        "rate_pct": 100 * p.discount_rate,
        "diesel_price_eur_l": p.diesel_price_eur_l,
        "net_saving_eur_per_yr": float(cash.net_saving_eur_per_yr),
        "maint_saving_eur_per_yr": maint_saving,
        "maint_payback_yr": delta / maint_saving,
        "n_ghi_steps": len(env.ghi_kwh_m2),
        "n_area_steps": len(env.area_ha_per_yr),
        "off_season_idle_kwh_per_yr": OFF_SEASON_IDLE_KWH_PER_YR,
        "flat_wind_kwh_per_yr": FLAT_WIND_KWH_PER_YR,
        "investor_yr": INVESTOR_THRESHOLD_YR,
    }


#: Headline table of the chapter (the nbval baseline pins it): row name -> summary key.
HEADLINE = {
    "npv_positive_replacement_pct": "npv_pos_rep_pct",
    "npv_positive_additive_pct": "npv_pos_add_pct",
    "energy_positive_pct": "energy_pos_pct",
    "payback_max_yr": "payback_max_yr",
    "payback_median_yr": "payback_median_yr",
    "payback_min_yr": "payback_min_yr",
    "worst_npv_replacement_eur": "worst_npv_eur",
    "alpha_fit": "alpha_fit",
    "beauce_surplus_kwh": "beauce_surplus_kwh",
    "ludhiana_surplus_kwh": "ludhiana_surplus_kwh",
}

#: Display format of each column of :func:`site_balance_table`.
SITE_TABLE_FORMATS = {
    "published GHI [kWh/m²/yr]": "{:,.0f}",
    "harvest [kWh/yr]": "{:,.0f}",
    "demand at 25 ha [kWh/yr]": "{:,.0f}",
    "surplus [kWh/yr]": "{:+,.0f}",
}


def site_balance_table(
    p: ReferenceParams | None = None,
    *,
    alpha: float = ALPHA,
    idle_kwh_per_yr: float = IDLE_KWH_PER_YR,
) -> pd.DataFrame:
    """The sites' annual energy balance at :data:`SITE_AREA_HA_PER_YR`, largest surplus first.

    Index: site name; columns ``published GHI [kWh/m²/yr]``, ``harvest [kWh/yr]``,
    ``demand at 25 ha [kWh/yr]`` and ``surplus [kWh/yr]`` (numbers; the book formats them with
    :data:`SITE_TABLE_FORMATS`).
    """
    sites = site_points(p, alpha=alpha, idle_kwh_per_yr=idle_kwh_per_yr)
    table = sites[["name", "ghi_kwh_m2", "harvest_kwh", "demand_kwh", "surplus_kwh"]]
    return (
        table.sort_values("surplus_kwh", ascending=False)
        .set_index("name")
        .rename(columns=dict(zip(table.columns[1:], SITE_TABLE_FORMATS, strict=True)))
    )


#: Fixed designs of the chapter's off-reference regression table (inputs that differ from
#: the reference).
OFF_REFERENCE_DESIGNS = {
    "span_m": (30.0, 80.0, 120.0),
    "draft_n": (2500.0, 1200.0, 4000.0),
    "pv_area_m2": (8.0, 25.0, 40.0),
}


def off_reference() -> tuple[pd.DataFrame, pd.DataFrame]:
    """One unit's capacity and the replacement NPV at :data:`OFF_REFERENCE_DESIGNS`.

    Returns (inputs, outputs) frames, one row per design: ``capacity_ha_per_yr`` [ha/yr] and
    ``npv_replacement_eur`` [EUR].
    """
    inputs = pd.DataFrame({k: list(v) for k, v in OFF_REFERENCE_DESIGNS.items()})
    designs = [params.reference(**row) for row in inputs.to_dict("records")]
    outputs = pd.DataFrame(
        {
            "capacity_ha_per_yr": [single_unit_capacity_ha_per_yr(q) for q in designs],
            "npv_replacement_eur": [float(economics.npv_replacement_eur(q)) for q in designs],
        }
    )
    return inputs, outputs


guard_params(globals())
