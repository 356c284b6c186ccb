"""Discounted cash flow of a CableTract purchase against a diesel tractor (paper sec:economics).

The chain has five links (paper sec:cashflow, spec models §11):

1. **Capex** from the itemised bill: Main Unit, Anchor, battery (EUR/kWh x kWh), PV (EUR/m² x m²),
   wind turbine and installation (:func:`capex_from_items_eur`).
2. **Annual cash flow**, the same every year (:func:`annual_cash_flow`)::

       S = L_ha A p_d + f_D C_D - f_CT C_CT - p_grid E_grid - c_cable

   diesel fuel and diesel-tractor maintenance avoided, CableTract maintenance, residual grid
   imports and the optional cable-replacement line.
3. **Capital at risk** Δ: ``C_CT - C_D`` when the CableTract replaces a tractor the farmer would
   have bought anyway (*replacement frame*), the full ``C_CT`` when it is bought on top
   (*additive frame*, :func:`capex_at_risk_eur`).
4. **NPV** over the horizon H at rate r, with one battery replacement in year Y_b::

       NPV = -Δ + S AF(r, H) - C_bat (1 + r)^-Y_b ,    AF(r, H) = Σ_{t=1..H} (1 + r)^-t

5. **Discounted payback**: the year the cumulative discounted savings repay Δ, linearly
   interpolated inside the crossing year (no battery term); its r → 0 limit is Δ / S.

Textbook primitives (:func:`annuity_factor`, :func:`capital_recovery_factor`,
:func:`present_value_eur`, :func:`npv_of_flows_eur`, :func:`payback_yr`) take plain arrays; the
model functions take a :class:`~ctlib.params.ReferenceParams` whose fields may be arrays, so a
farm-size x discount-rate grid, a Monte Carlo sample or an envelope grid is one call:

>>> import numpy as np
>>> from ctlib import economics, params
>>> p = params.reference()
>>> round(float(economics.npv_replacement_eur(p)), 1)
3575.2
>>> grid = p.replace(farm_area_ha_per_yr=np.array([[1.0], [100.0]]),
...                  discount_rate=np.array([0.05, 0.08, 0.12]))
>>> economics.npv_replacement_eur(grid).round(0).tolist()
[[261.0, 124.0, 10.0], [17525.0, 14360.0, 11338.0]]

**Public interface** (used by the uncertainty, envelope, variant and competitor chapters).
Every model function returns arrays of the broadcast shape of the parameters and
``grid_kwh_per_yr``:

``capex_from_items_eur(params)``
    Itemised capex. [EUR]
``annual_cash_flow(params, *, grid_kwh_per_yr=0.0, frame="replacement", additive_keeps_diesel_maintenance=True)``
    :class:`CashFlow` of the annual lines and ``net_saving_eur_per_yr``. [EUR/yr]
``npv_replacement_eur(params, *, grid_kwh_per_yr=0.0)``
    Replacement-frame NPV (calls :func:`npv_eur`). [EUR]
``npv_additive_eur(params, *, grid_kwh_per_yr=0.0, keeps_diesel_maintenance=True)``
    Additive-frame NPV (calls :func:`npv_eur`). [EUR]
``discounted_payback_yr(params, *, frame="replacement", grid_kwh_per_yr=0.0, additive_keeps_diesel_maintenance=True)``
    Discounted payback of the capital at risk. [yr]
``breakeven_farm_area_ha_per_yr(params, *, frame="additive", grid_kwh_per_yr=0.0, additive_keeps_diesel_maintenance=True)``
    Annual area at which the NPV is zero. [ha/yr]
``tornado(params=None, drivers=None, *, grid_kwh_per_yr=0.0)``
    One-at-a-time NPV sensitivity over the drivers of ``data/tornado_drivers.csv``.

The residual grid energy ``grid_kwh_per_yr`` is an argument rather than a parameter because it
is an output of the energy models (zero at the off-grid reference); it broadcasts with the
parameters.
"""

from __future__ import annotations

from dataclasses import dataclass, fields
from functools import cache
from typing import Literal

import numpy as np
import pandas as pd
from numpy.typing import ArrayLike, NDArray

from ctlib import lca, screening
from ctlib.constants import DECARES_PER_HA, HA_PER_DECARE, WH_PER_KWH
from ctlib.data import read_table
from ctlib.errors import DataFileError, ParameterError
from ctlib.params import (
    DERIVED,
    ReferenceParams,
    diesel_fuel_eur_per_decare,
    reference,
    specs,
)
from ctlib.validation import (
    as_float_array,
    as_scalar,
    check_finite,
    check_in_range,
    check_nonnegative,
    check_params,
    guard_params,
)

__all__ = [
    "FARM_SIZES_HA_PER_YR",
    "FRAMES",
    "HEADLINE_KEYS",
    "OFF_REFERENCE_DESIGNS",
    "PAYBACK_MAX_CELLS",
    "PAYBACK_MAX_HORIZON_YR",
    "RATES",
    "RATE_COLORS",
    "CashFlow",
    "annual_cash_flow",
    "annuity_factor",
    "battery_pack_eur",
    "battery_replacement_pv_eur",
    "breakeven_farm_area_ha_per_yr",
    "cable_line_cases",
    "cable_replacement_lines",
    "capex_at_risk_eur",
    "capex_from_items_eur",
    "capital_recovery_factor",
    "cash_flow_by_year_eur",
    "cash_flow_table",
    "cumulative_discounted_position_eur",
    "diesel_lcoe_eur_per_ha",
    "discounted_payback_yr",
    "driver_bound_text",
    "farm_area_for_payback_ha_per_yr",
    "farm_size_report_table",
    "farm_size_table",
    "lcoe_eur_per_ha",
    "npv_additive_eur",
    "npv_eur",
    "npv_of_flows_eur",
    "npv_replacement_eur",
    "off_reference_cases",
    "parameter_table",
    "payback_yr",
    "present_value_eur",
    "reference_with_itemised_capex",
    "summary",
    "tornado",
    "tornado_drivers",
    "tornado_table",
]

Array = NDArray[np.float64]
Frame = Literal["replacement", "additive"]

#: The two purchase frames: replace a tractor (only the capex difference at risk) or add a machine.
FRAMES: tuple[str, ...] = ("replacement", "additive")
#: Farm sizes of the paper's tab:npv-farmsize and fig:f16. [ha/yr]
FARM_SIZES_HA_PER_YR: tuple[float, ...] = (1.0, 5.0, 10.0, 25.0, 50.0, 100.0)
#: Discount rates of tab:npv-farmsize. [1/yr]
RATES: tuple[float, ...] = (0.05, 0.08, 0.12)

#: Line colours of the three discount rates in the farm-size figures (Okabe-Ito; the reference
#: rate takes the CableTract green of ``plotting.COLORS``).
RATE_COLORS: dict[float, str] = {0.05: "#56B4E9", 0.08: "#009E73", 0.12: "#D55E00"}

# Below this |r| the annuity factor uses its Taylor series (the closed form divides by r).
_SMALL_RATE = 1e-9

TORNADO_FILE = "tornado_drivers.csv"
_TORNADO_COLUMNS = ("driver", "label", "parameter", "lower", "upper", "unit", "tag", "note")
CABLE_FILE = "cable_replacement_lines.csv"
# Capex items: a tornado driver on one of these moves the capex (and its maintenance) too; they
# are the inputs of the derived entry, so the list cannot drift from the bill.
CAPEX_ITEMS = DERIVED["capex_eur"].inputs


# ----------------------------------------------------------------------------------------------
# Validation helpers
# ----------------------------------------------------------------------------------------------


def _rate(rate: ArrayLike, name: str = "rate") -> Array:
    """Discount rate: finite and > -1 (a rate of -100 % makes every discount factor infinite)."""
    return check_in_range(name, rate, -1.0, None, lower_inclusive=False, unit="1/yr")


def _horizon(horizon_yr: ArrayLike, name: str = "horizon_yr", upper: float | None = None) -> Array:
    """Horizon: an integer number of years, at least one (at most ``upper`` when given)."""
    h = check_in_range(name, horizon_yr, 1.0, upper, unit="yr")
    if not np.all(h == np.round(h)):
        bad = float(h[h != np.round(h)].flat[0]) if h.ndim else float(h)
        raise ParameterError(f"{name}: expected a whole number of years (>= 1), got {bad:g}")
    return h


def _frame(frame: str) -> str:
    if frame not in FRAMES:
        raise ParameterError(f"frame: got {frame!r}; allowed values are {', '.join(FRAMES)}")
    return frame


def _grid(grid_kwh_per_yr: ArrayLike) -> Array:
    return check_nonnegative("grid_kwh_per_yr", grid_kwh_per_yr, unit="kWh/yr")


def _check_battery_year(params: ReferenceParams) -> None:
    """The single replacement must fall inside the horizon (decision D-28)."""
    year = np.asarray(params.battery_replacement_year, dtype=float)
    horizon = np.asarray(params.horizon_yr, dtype=float)
    beyond = year > horizon
    if np.any(beyond):
        y = float(np.broadcast_to(year, beyond.shape)[beyond].flat[0])
        h = float(np.broadcast_to(horizon, beyond.shape)[beyond].flat[0])
        raise ParameterError(
            f"battery_replacement_year: value {y:g} yr is outside the allowed range [1, {h:g}] yr "
            f"(the single battery replacement must fall within horizon_yr = {h:g} yr)"
        )


# ----------------------------------------------------------------------------------------------
# Textbook primitives
# ----------------------------------------------------------------------------------------------


def annuity_factor(rate: ArrayLike, horizon_yr: ArrayLike) -> Array:
    """Present value of 1 EUR paid at the end of each of ``horizon_yr`` years.

    ``AF(r, H) = Σ_{t=1..H} (1 + r)^-t = (1 - (1 + r)^-H) / r``, and ``H`` in the limit r → 0.

    Parameters
    ----------
    rate : array_like
        Discount rate, > -1. [1/yr]
    horizon_yr : array_like
        Number of years, a whole number >= 1. [yr]

    Returns
    -------
    numpy.ndarray
        Annuity factor (8.559479 at 8 %, 15 yr). [yr]
    """
    r = _rate(rate)
    h = _horizon(horizon_yr)
    small = np.abs(r) < _SMALL_RATE
    r_safe = np.where(small, 1.0, r)
    closed = (1.0 - (1.0 + r_safe) ** (-h)) / r_safe
    # Second-order series about r = 0 keeps the limit exact without dividing by ~0.
    series = h - 0.5 * h * (h + 1.0) * r
    return np.where(small, series, closed)


def capital_recovery_factor(rate: ArrayLike, horizon_yr: ArrayLike) -> Array:
    """Capital recovery factor ``CRF = r (1 + r)^n / ((1 + r)^n - 1)`` [1/yr].

    The inverse of the annuity factor (``1/n`` at r = 0). 0.116830 at 8 %, 15 yr.

    The identity ``CRF = 1 / AF`` holds for every r > -1, so it is used for all rates (the
    original study's guard "r <= 0 → 1/n" only differs for negative rates, which no analysis of
    the paper uses).
    """
    return 1.0 / annuity_factor(rate, horizon_yr)


def present_value_eur(amount_eur: ArrayLike, rate: ArrayLike, year: ArrayLike) -> Array:
    """Present value ``amount (1 + r)^-year`` of ``amount_eur`` due at the end of ``year`` [EUR]."""
    a = check_finite("amount_eur", amount_eur)
    r = _rate(rate)
    t = check_nonnegative("year", year, unit="yr")
    return a * (1.0 + r) ** (-t)


def npv_of_flows_eur(flows_eur: ArrayLike, rate: ArrayLike) -> Array:
    """Net present value of a cash-flow stream ``Σ_t F_t (1 + r)^-t``.

    Parameters
    ----------
    flows_eur : array_like
        Cash flows along the last axis, year 0 first (``flows[..., t]`` is paid at the end of
        year t). [EUR]
    rate : array_like
        Discount rate, > -1, broadcasting with ``flows_eur[..., 0]``. [1/yr]

    Returns
    -------
    numpy.ndarray
        NPV with the shape of ``flows_eur[..., 0]`` broadcast with ``rate``. [EUR]
    """
    f = check_finite("flows_eur", flows_eur)
    if f.ndim == 0:
        raise ParameterError("flows_eur: expected at least one year of cash flows (an array)")
    r = _rate(rate)
    years = np.arange(f.shape[-1], dtype=float)
    discount = (1.0 + r[..., None]) ** (-years)
    return np.sum(f * discount, axis=-1)


#: Longest horizon of :func:`payback_yr` [yr]: the cumulative position is tabulated year by
#: year, so the horizon is a work limit (project horizons are 1-50 yr, reference_params.csv).
PAYBACK_MAX_HORIZON_YR = 1000
#: Work limit of :func:`payback_yr`: cases x years of the tabulated position (400 MB). [-]
PAYBACK_MAX_CELLS = 50_000_000


def payback_yr(
    investment_eur: ArrayLike,
    annual_saving_eur: ArrayLike,
    rate: ArrayLike,
    horizon_yr: ArrayLike,
) -> Array:
    """Discounted payback of an investment repaid by a constant annual saving.

    The cumulative discounted position after n years is ``-Δ + S AF(r, n)``; the payback is the
    first year n in which it reaches zero, interpolated linearly inside that year:
    ``(n - 1) + (Δ - S AF(r, n - 1)) / (S (1 + r)^-n)`` (paper sec:cashflow). At r = 0 this is
    exactly ``Δ / S``.

    Parameters
    ----------
    investment_eur : array_like
        Capital at risk Δ (may be ≤ 0). [EUR]
    annual_saving_eur : array_like
        Constant annual saving S, paid at the end of each year. [EUR/yr]
    rate : array_like
        Discount rate, > -1. [1/yr]
    horizon_yr : array_like
        Horizon, whole years in [1, :data:`PAYBACK_MAX_HORIZON_YR`]. [yr]

    Returns
    -------
    numpy.ndarray
        Payback [yr]: 0 when Δ ≤ 0 and S ≥ 0 (nothing to repay); ``inf`` when S ≤ 0 otherwise
        (never repaid); the horizon when S > 0 but the horizon ends first (spec models §11).
    """
    delta = check_finite("investment_eur", investment_eur)
    saving = check_finite("annual_saving_eur", annual_saving_eur)
    r = _rate(rate)
    h = _horizon(horizon_yr, upper=PAYBACK_MAX_HORIZON_YR)
    delta, saving, r, h = np.broadcast_arrays(delta, saving, r, h)
    cells = h.size * (int(h.max()) + 1 if h.size else 1)
    if cells > PAYBACK_MAX_CELLS:  # work limit: the position is tabulated year by year
        raise ParameterError(
            f"horizon_yr: {h.size} cases x {int(h.max()) + 1} years = {cells:.3g} cells "
            f"exceed the limit of {PAYBACK_MAX_CELLS:.0e}; evaluate fewer cases at a time"
        )
    n_max = int(h.max()) if h.size else 1
    years = np.arange(0, n_max + 1, dtype=float)
    disc = (1.0 + r[..., None]) ** (-years)
    disc[..., 0] = 0.0  # year 0 carries the investment only
    cum_af = np.cumsum(disc, axis=-1)
    position = -delta[..., None] + saving[..., None] * cum_af
    reached = (position >= 0.0) & (years >= 1.0) & (years <= h[..., None])
    any_reached = reached.any(axis=-1)
    n = np.where(any_reached, np.argmax(reached, axis=-1), 1)
    idx = n[..., None]
    before = np.take_along_axis(position, idx - 1, axis=-1)[..., 0]
    step = saving * np.take_along_axis(disc, idx, axis=-1)[..., 0]
    with np.errstate(divide="ignore", invalid="ignore"):
        interpolated = (n - 1) + (-before) / step
    out = np.where(any_reached, interpolated, h)
    out = np.where(saving <= 0.0, np.inf, out)
    out = np.where((delta <= 0.0) & (saving >= 0.0), 0.0, out)
    return out


# ----------------------------------------------------------------------------------------------
# The CableTract cash flow
# ----------------------------------------------------------------------------------------------


def capex_from_items_eur(params: ReferenceParams) -> Array:
    """CableTract capex from its itemised bill (paper tab:econparams, sec:cashflow step 1).

    ``C_CT = C_MU + C_A + c_bat E_bat + c_PV A_PV + C_w + C_inst`` = 35 870 EUR at the reference.
    [EUR]

    ``capex_eur`` is a derived entry of the parameter set (:data:`ctlib.params.DERIVED`), so it
    equals this bill unless a variant or a sample pinned it; this function evaluates the bill
    itself (less ``regen_drive_eur`` when ``regen_drive_fitted`` is 0).
    """
    check_params("params", params)
    return np.asarray(DERIVED["capex_eur"].compute(params.to_dict()), dtype=float)


def reference_with_itemised_capex(**overrides: object) -> ReferenceParams:
    """The reference parameter set with overrides, ``capex_eur`` following its bill.

    Since ``capex_eur`` is derived (:data:`ctlib.params.DERIVED`), :func:`ctlib.params.reference`
    already recomputes it from its items; an explicit ``capex_eur`` in ``overrides`` is taken as
    a pinned value (the economics notebook's override interface).
    """
    pin = ("capex_eur",) if "capex_eur" in overrides else ()
    return reference(pin=pin, **overrides)


def battery_pack_eur(params: ReferenceParams) -> Array:
    """Price of one battery pack, ``c_bat E_bat`` (3 420 EUR), paid again at replacement [EUR]."""
    return np.asarray(params.battery_eur_per_kwh * params.battery_wh / WH_PER_KWH, dtype=float)


def battery_replacement_pv_eur(params: ReferenceParams) -> Array:
    """Present value of the single pack replacement in ``battery_replacement_year`` [EUR].

    3420 / 1.08^8 = 1847.7 EUR at the reference; decision D-28.

    Raises
    ------
    ParameterError
        If the replacement year lies beyond the horizon.
    """
    _check_battery_year(params)
    return present_value_eur(
        battery_pack_eur(params), params.discount_rate, params.battery_replacement_year
    )


@dataclass(frozen=True, eq=False)
class CashFlow:
    """The annual lines of tab:cashflow; savings positive, costs negative [EUR/yr].

    Every field has the broadcast shape of the inputs and ``net_saving_eur_per_yr`` is the sum
    of the five lines.
    """

    fuel_avoided_eur_per_yr: Array
    """Diesel not burned, ``L_ha A p_d`` (+420 at the reference). [EUR/yr]"""
    diesel_maintenance_avoided_eur_per_yr: Array
    """Maintenance of the retired tractor, ``f_D C_D`` (+1 750). [EUR/yr]"""
    cabletract_maintenance_eur_per_yr: Array
    """CableTract maintenance, ``-f_CT C_CT`` (-1 434.8). [EUR/yr]"""
    grid_eur_per_yr: Array
    """Residual grid imports, ``-p_grid E_grid`` (0 off grid). [EUR/yr]"""
    cable_replacement_eur_per_yr: Array
    """Optional cable-replacement line, ``-c_cable`` (0 in the reference NPV). [EUR/yr]"""
    net_saving_eur_per_yr: Array
    """Net annual saving S (+735.2). [EUR/yr]"""

    def lines(self) -> dict[str, Array]:
        """The fields as a dict, in table order."""
        return {f.name: getattr(self, f.name) for f in fields(self)}


def annual_cash_flow(
    params: ReferenceParams,
    *,
    grid_kwh_per_yr: ArrayLike = 0.0,
    frame: Frame = "replacement",
    additive_keeps_diesel_maintenance: bool = True,
) -> CashFlow:
    """Annual cash flow of CableTract against the diesel tractor (paper tab:cashflow).

    ``S = L_ha A p_d + f_D C_D - f_CT C_CT - p_grid E_grid - c_cable`` with ``L_ha`` the diesel
    use per hectare (10 x ``diesel_l_per_decare``), ``A`` the annual area, ``p_d`` the diesel
    price, ``f_D C_D`` the avoided tractor maintenance, ``f_CT C_CT`` the CableTract maintenance
    (on ``params.capex_eur``) and ``c_cable`` the optional cable line.

    Parameters
    ----------
    params : ReferenceParams
        Parameter set; fields may be arrays.
    grid_kwh_per_yr : array_like
        Residual grid import (0 at the off-grid reference). [kWh/yr]
    frame : {"replacement", "additive"}
        In the additive frame no tractor is retired.
    additive_keeps_diesel_maintenance : bool
        Additive frame only: keep the diesel-maintenance saving (default, decision D-23: the
        paper's -31 425 EUR and ≈240 ha need it) or drop it (the consistent alternative).

    Returns
    -------
    CashFlow
    """
    frame = _frame(frame)  # type: ignore[assignment]
    p = params
    grid = _grid(grid_kwh_per_yr)
    fuel = diesel_fuel_eur_per_decare(p) / HA_PER_DECARE * p.farm_area_ha_per_yr
    maint_d = p.diesel_maintenance_frac * p.diesel_tractor_eur
    if frame == "additive" and not additive_keeps_diesel_maintenance:
        maint_d = 0.0 * maint_d
    maint_ct = -p.cabletract_maintenance_frac * p.capex_eur
    grid_eur = 0.0 - p.grid_price_eur_kwh * grid  # 0.0 - x avoids a printed "-0"
    cable = 0.0 - np.asarray(p.cable_replacement_eur_per_yr, dtype=float)
    # Every line takes the full broadcast shape of the parameters (and the grid import).
    shape = np.broadcast_shapes(p.shape, grid.shape)
    fuel, maint_d, maint_ct, grid_eur, cable = (
        np.broadcast_to(np.asarray(x, dtype=float), shape)
        for x in (fuel, maint_d, maint_ct, grid_eur, cable)
    )
    net = fuel + maint_d + maint_ct + grid_eur + cable
    return CashFlow(
        fuel_avoided_eur_per_yr=fuel,
        diesel_maintenance_avoided_eur_per_yr=maint_d,
        cabletract_maintenance_eur_per_yr=maint_ct,
        grid_eur_per_yr=grid_eur,
        cable_replacement_eur_per_yr=cable,
        net_saving_eur_per_yr=net,
    )


def capex_at_risk_eur(params: ReferenceParams, frame: Frame = "replacement") -> Array:
    """Capital at risk Δ: ``C_CT - C_D`` (replacement, 870 EUR) or ``C_CT`` (additive) [EUR]."""
    if _frame(frame) == "replacement":
        return np.asarray(params.capex_eur - params.diesel_tractor_eur, dtype=float)
    return np.asarray(params.capex_eur, dtype=float)


def npv_eur(
    params: ReferenceParams,
    *,
    frame: Frame = "replacement",
    grid_kwh_per_yr: ArrayLike = 0.0,
    additive_keeps_diesel_maintenance: bool = True,
) -> Array:
    """NPV against the diesel tractor, ``-Δ + S AF(r, H) - C_bat (1 + r)^-Y_b`` (spec models §11).

    Parameters
    ----------
    params : ReferenceParams
        Parameter set; fields may be arrays (farm size, rate, prices, ...).
    frame : {"replacement", "additive"}
        Purchase frame (see :func:`capex_at_risk_eur`).
    grid_kwh_per_yr : array_like
        Residual grid import. [kWh/yr]
    additive_keeps_diesel_maintenance : bool
        See :func:`annual_cash_flow` (decision D-23).

    Returns
    -------
    numpy.ndarray
        NPV [EUR]: +3 575.2 (replacement) and -31 424.8 (additive) at the reference.
    """
    cf = annual_cash_flow(
        params,
        grid_kwh_per_yr=grid_kwh_per_yr,
        frame=frame,
        additive_keeps_diesel_maintenance=additive_keeps_diesel_maintenance,
    )
    af = annuity_factor(params.discount_rate, params.horizon_yr)
    return (
        -capex_at_risk_eur(params, frame)
        + cf.net_saving_eur_per_yr * af
        - battery_replacement_pv_eur(params)
    )


def npv_replacement_eur(params: ReferenceParams, *, grid_kwh_per_yr: ArrayLike = 0.0) -> Array:
    """Replacement-frame NPV: only the capex difference to the tractor is at risk [EUR]."""
    return npv_eur(params, frame="replacement", grid_kwh_per_yr=grid_kwh_per_yr)


def npv_additive_eur(
    params: ReferenceParams,
    *,
    grid_kwh_per_yr: ArrayLike = 0.0,
    keeps_diesel_maintenance: bool = True,
) -> Array:
    """Additive-frame NPV: the whole capex at risk, no tractor retired [EUR].

    Decision D-23 on the maintenance line.
    """
    return npv_eur(
        params,
        frame="additive",
        grid_kwh_per_yr=grid_kwh_per_yr,
        additive_keeps_diesel_maintenance=keeps_diesel_maintenance,
    )


def discounted_payback_yr(
    params: ReferenceParams,
    *,
    frame: Frame = "replacement",
    grid_kwh_per_yr: ArrayLike = 0.0,
    additive_keeps_diesel_maintenance: bool = True,
) -> Array:
    """Discounted payback of the capital at risk [yr].

    1.300 yr on the 870 EUR increment at the reference; the battery replacement is not part of it
    (spec models §11). See :func:`payback_yr` for the interpolation and the special values.
    """
    cf = annual_cash_flow(
        params,
        grid_kwh_per_yr=grid_kwh_per_yr,
        frame=frame,
        additive_keeps_diesel_maintenance=additive_keeps_diesel_maintenance,
    )
    return payback_yr(
        capex_at_risk_eur(params, frame),
        cf.net_saving_eur_per_yr,
        params.discount_rate,
        params.horizon_yr,
    )


def breakeven_farm_area_ha_per_yr(
    params: ReferenceParams,
    *,
    frame: Frame = "additive",
    grid_kwh_per_yr: ArrayLike = 0.0,
    additive_keeps_diesel_maintenance: bool = True,
) -> Array:
    """Annual area at which the NPV is zero (≈243.5 ha/yr in the additive frame).

    The NPV is linear in the area A (only the fuel line depends on it, at ``L_ha p_d`` per
    hectare), so ``A* = A - NPV(A) / (L_ha p_d AF)``, independent of the A in ``params``.
    ``grid_kwh_per_yr`` is held fixed while A varies.

    Returns
    -------
    numpy.ndarray
        Break-even area [ha/yr]; 0 when the NPV is positive at any size, ``inf`` when it never
        turns positive (no diesel saving per hectare).
    """
    p = params
    npv = npv_eur(
        p,
        frame=frame,
        grid_kwh_per_yr=grid_kwh_per_yr,
        additive_keeps_diesel_maintenance=additive_keeps_diesel_maintenance,
    )
    slope = (
        diesel_fuel_eur_per_decare(p)
        / HA_PER_DECARE
        * annuity_factor(p.discount_rate, p.horizon_yr)
    )
    slope, npv, area = np.broadcast_arrays(slope, npv, np.asarray(p.farm_area_ha_per_yr, float))
    npv_at_zero = npv - slope * area
    with np.errstate(divide="ignore", invalid="ignore"):
        a_star = np.where(slope > 0, -npv_at_zero / np.where(slope > 0, slope, 1.0), np.inf)
    a_star = np.where((slope <= 0) & (npv_at_zero >= 0), 0.0, a_star)
    return np.maximum(a_star, 0.0)


def farm_area_for_payback_ha_per_yr(
    params: ReferenceParams,
    payback_yr: ArrayLike,
    *,
    frame: Frame = "replacement",
    grid_kwh_per_yr: ArrayLike = 0.0,
    additive_keeps_diesel_maintenance: bool = True,
) -> Array:
    """Annual area at which the discounted payback equals ``payback_yr``.

    ≈37.2 ha/yr for one year at the reference; decision D-34.

    Inverts :func:`payback_yr` in closed form: with ``n - 1 = floor(T)`` and ``f = T - (n - 1)``
    the payback is T when ``S = Δ / (AF(r, n - 1) + f (1 + r)^-n)``, and S is linear in the area
    at ``L_ha p_d`` per hectare. The payback falls as the area grows, so any larger farm pays
    back sooner.

    Parameters
    ----------
    params : ReferenceParams
        Parameter set (its ``farm_area_ha_per_yr`` is not used).
    payback_yr : array_like
        Target payback, in (0, horizon]. [yr]

    Returns
    -------
    numpy.ndarray
        Area [ha/yr]; 0 if even the smallest farm pays back within ``payback_yr`` (or nothing
        is at risk), ``inf`` if no area does (no diesel saving per hectare).
    """
    p = params
    target = check_in_range("payback_yr", payback_yr, 0.0, None, lower_inclusive=False, unit="yr")
    horizon = np.asarray(p.horizon_yr, dtype=float)
    if np.any(target > horizon):
        raise ParameterError(
            f"payback_yr: value {float(np.max(target)):g} yr is beyond the horizon "
            f"({float(np.min(horizon)):g} yr); the payback is only defined within it"
        )
    r = _rate(p.discount_rate, "discount_rate")
    whole = np.floor(target)
    frac = target - whole
    small = np.abs(r) < _SMALL_RATE
    r_safe = np.where(small, 1.0, r)
    af_whole = np.where(small, whole, (1.0 - (1.0 + r_safe) ** (-whole)) / r_safe)
    saving_needed = capex_at_risk_eur(p, frame) / (af_whole + frac * (1.0 + r) ** (-(whole + 1.0)))
    cf = annual_cash_flow(
        p,
        grid_kwh_per_yr=grid_kwh_per_yr,
        frame=frame,
        additive_keeps_diesel_maintenance=additive_keeps_diesel_maintenance,
    )
    per_ha = diesel_fuel_eur_per_decare(p) / HA_PER_DECARE
    per_ha, saving_needed, net, area = np.broadcast_arrays(
        np.asarray(per_ha, dtype=float),
        saving_needed,
        cf.net_saving_eur_per_yr,
        np.asarray(p.farm_area_ha_per_yr, dtype=float),
    )
    saving_at_zero = net - per_ha * area
    with np.errstate(divide="ignore", invalid="ignore"):
        a_star = np.where(
            per_ha > 0, (saving_needed - saving_at_zero) / np.where(per_ha > 0, per_ha, 1.0), np.inf
        )
    a_star = np.where((per_ha <= 0) & (saving_at_zero >= saving_needed), 0.0, a_star)
    return np.maximum(a_star, 0.0)


def lcoe_eur_per_ha(params: ReferenceParams, *, grid_kwh_per_yr: ArrayLike = 0.0) -> Array:
    """Levelised cost of CableTract work per hectare (decision D-52; not in the paper).

    ``((C_CT + PV(C_bat)) CRF + f_CT C_CT + p_grid E_grid + c_cable) / A`` = 233.7 EUR/ha at the
    reference. The cable line is zero at the reference and is included so that the cost follows
    :func:`annual_cash_flow`. [EUR/ha]
    """
    p = params
    grid = _grid(grid_kwh_per_yr)
    crf = capital_recovery_factor(p.discount_rate, p.horizon_yr)
    annual = (
        (p.capex_eur + battery_replacement_pv_eur(p)) * crf
        + p.cabletract_maintenance_frac * p.capex_eur
        + p.grid_price_eur_kwh * grid
        + p.cable_replacement_eur_per_yr
    )
    return np.broadcast_to(annual / p.farm_area_ha_per_yr, np.broadcast_shapes(p.shape, grid.shape))


def diesel_lcoe_eur_per_ha(params: ReferenceParams) -> Array:
    """Levelised cost of the diesel tractor per hectare [EUR/ha].

    ``(C_D CRF + f_D C_D + L_ha A p_d) / A`` = 250.4 EUR/ha at the reference (D-52).
    """
    p = params
    crf = capital_recovery_factor(p.discount_rate, p.horizon_yr)
    fuel = diesel_fuel_eur_per_decare(p) / HA_PER_DECARE * p.farm_area_ha_per_yr
    annual = p.diesel_tractor_eur * crf + p.diesel_maintenance_frac * p.diesel_tractor_eur + fuel
    return np.broadcast_to(annual / p.farm_area_ha_per_yr, p.shape)


def cash_flow_by_year_eur(
    params: ReferenceParams,
    *,
    frame: Frame = "replacement",
    grid_kwh_per_yr: ArrayLike = 0.0,
    additive_keeps_diesel_maintenance: bool = True,
) -> Array:
    """Undiscounted yearly cash flows, year 0 to H along the last axis [EUR].

    ``-Δ`` in year 0, ``S`` in every later year and the pack price subtracted in the replacement
    year. Its NPV (:func:`npv_of_flows_eur`) equals :func:`npv_eur`. The horizon must be a scalar.
    """
    h = np.asarray(params.horizon_yr)
    if h.ndim:
        raise ParameterError("horizon_yr: cash_flow_by_year_eur needs a single horizon, got array")
    _check_battery_year(params)
    cf = annual_cash_flow(
        params,
        grid_kwh_per_yr=grid_kwh_per_yr,
        frame=frame,
        additive_keeps_diesel_maintenance=additive_keeps_diesel_maintenance,
    )
    delta = capex_at_risk_eur(params, frame)
    pack = battery_pack_eur(params)
    year_b = np.asarray(params.battery_replacement_year, dtype=float)
    s, delta, pack, year_b = np.broadcast_arrays(cf.net_saving_eur_per_yr, delta, pack, year_b)
    years = np.arange(int(h) + 1, dtype=float)
    flows = np.where(years >= 1, s[..., None], -delta[..., None])
    return flows - np.where(years == year_b[..., None], pack[..., None], 0.0)


def cumulative_discounted_position_eur(
    params: ReferenceParams,
    *,
    frame: Frame = "replacement",
    grid_kwh_per_yr: ArrayLike = 0.0,
    additive_keeps_diesel_maintenance: bool = True,
) -> Array:
    """Cumulative discounted cash position at the end of each year 0..H (last axis) [EUR].

    ``Σ_{t<=n} F_t (1 + r)^-t`` of :func:`cash_flow_by_year_eur`, battery replacement included. The
    last entry is the NPV.
    """
    flows = cash_flow_by_year_eur(
        params,
        frame=frame,
        grid_kwh_per_yr=grid_kwh_per_yr,
        additive_keeps_diesel_maintenance=additive_keeps_diesel_maintenance,
    )
    years = np.arange(flows.shape[-1], dtype=float)
    r = _rate(params.discount_rate, "discount_rate")
    return np.cumsum(flows * (1.0 + r[..., None]) ** (-years), axis=-1)


def farm_size_table(
    params: ReferenceParams | None = None,
    farm_sizes_ha_per_yr: ArrayLike = FARM_SIZES_HA_PER_YR,
    rates: ArrayLike = RATES,
) -> pd.DataFrame:
    """Replacement-frame NPV per farm size and rate, with payback and LCOE.

    The payback and LCOE are at ``params``' own rate (paper tab:npv-farmsize plus the D-52 LCOE
    column), one vectorised call each.

    Returns
    -------
    DataFrame
        Index ``farm_size_ha_per_yr``; columns ``npv_<r>pct_eur`` for each rate, ``payback_yr``,
        ``lcoe_eur_per_ha`` and ``diesel_lcoe_eur_per_ha``.
    """
    p = reference() if params is None else params
    areas = check_in_range(
        "farm_sizes_ha_per_yr", farm_sizes_ha_per_yr, 0.0, None, lower_inclusive=False
    ).ravel()
    r = as_float_array("rates", rates).ravel()
    grid = p.replace(farm_area_ha_per_yr=areas[:, None], discount_rate=r[None, :])
    npv = npv_replacement_eur(grid)
    at_rate = p.replace(farm_area_ha_per_yr=areas)
    out = pd.DataFrame(
        {f"npv_{100 * rate:g}pct_eur": npv[:, j] for j, rate in enumerate(r)},
        index=pd.Index(areas, name="farm_size_ha_per_yr"),
    )
    out["payback_yr"] = discounted_payback_yr(at_rate)
    out["lcoe_eur_per_ha"] = lcoe_eur_per_ha(at_rate)
    out["diesel_lcoe_eur_per_ha"] = diesel_lcoe_eur_per_ha(at_rate)
    return out


# ----------------------------------------------------------------------------------------------
# Data: cable lines and the tornado drivers
# ----------------------------------------------------------------------------------------------


def cable_replacement_lines() -> dict[str, float]:
    """Annualised cable-replacement costs from ``data/cable_replacement_lines.csv`` [EUR/yr].

    Steel 60, Dyneema 180; paper sec:v-s2.
    """
    table = read_table(CABLE_FILE, required_columns=("cable", "eur_per_yr", "source"))
    return {str(k): float(v) for k, v in zip(table["cable"], table["eur_per_yr"], strict=True)}


@cache
def _tornado_table() -> pd.DataFrame:
    table = read_table(TORNADO_FILE, required_columns=_TORNADO_COLUMNS)
    return _validate_drivers(table, TORNADO_FILE)


def _validate_drivers(table: pd.DataFrame, where: str) -> pd.DataFrame:
    missing = [c for c in _TORNADO_COLUMNS if c not in table.columns]
    if missing:
        raise DataFileError(f"{where}: missing required column(s) {missing}")
    known = specs()
    for row in table.itertuples(index=False):
        if row.parameter not in known:
            raise DataFileError(
                f"{where}: driver {row.driver!r}: unknown parameter {row.parameter!r}"
            )
        spec = known[row.parameter]
        spec.validate(float(row.lower))
        spec.validate(float(row.upper))
        if not float(row.lower) < float(row.upper):
            raise DataFileError(
                f"{where}: driver {row.driver!r}: lower {row.lower:g} must be below upper "
                f"{row.upper:g}"
            )
    if table["driver"].duplicated().any():
        raise DataFileError(f"{where}: duplicated driver name(s)")
    return table


def tornado_drivers() -> pd.DataFrame:
    """The tornado's drivers and bounds (``data/tornado_drivers.csv``; spec models §12, D-27)."""
    return _tornado_table().copy()


def tornado(
    params: ReferenceParams | None = None,
    drivers: pd.DataFrame | None = None,
    *,
    grid_kwh_per_yr: float = 0.0,
) -> pd.DataFrame:
    """One-at-a-time sensitivity of the replacement-frame NPV (paper sec:tornado, fig:f14).

    Each driver is moved alone to its lower and its upper bound, every other parameter staying at
    ``params``. A driver on a capex item (Main Unit, Anchor, battery price, install, ...) moves
    ``capex_eur`` by the same amount, and with it the 4 % maintenance; the tractor price moves the
    capex difference and the tractor's maintenance; the battery price also applies to the
    replacement pack. All 2 x n cases are one vectorised NPV evaluation.

    Parameters
    ----------
    params : ReferenceParams, optional
        Scalar baseline (default: the reference).
    drivers : DataFrame, optional
        Driver table with the columns of ``data/tornado_drivers.csv`` (default: that file).
    grid_kwh_per_yr : float
        Residual grid import held fixed, one number >= 0. [kWh/yr]

    Returns
    -------
    DataFrame
        One row per driver, sorted by decreasing swing: ``label``, ``parameter``, ``lower``,
        ``upper``, ``unit``, ``tag``, ``npv_lower_eur``, ``npv_upper_eur``, ``npv_min_eur``,
        ``npv_max_eur``, ``swing_eur`` and ``crosses_zero`` (the adverse end is negative);
        ``attrs["baseline_npv_eur"]`` holds the baseline.
    """
    p = reference() if params is None else params
    if p.shape != ():
        raise ParameterError(
            f"tornado: the baseline parameter set must be scalar, got arrays of shape {p.shape}"
        )
    grid = as_scalar("grid_kwh_per_yr", _grid(grid_kwh_per_yr))
    table = tornado_drivers() if drivers is None else _validate_drivers(drivers.copy(), "drivers")
    n = len(table)
    base = p.to_dict()
    cases: dict[str, Array] = {}
    for i, row in enumerate(table.itertuples(index=False)):
        col = cases.setdefault(row.parameter, np.full(2 * n, float(base[row.parameter])))
        col[2 * i], col[2 * i + 1] = float(row.lower), float(row.upper)
    moved = p.replace(**cases)  # an unpinned capex follows its items by itself
    if "capex_eur" in p.pinned and any(name in CAPEX_ITEMS for name in cases):
        moved = moved.replace(
            capex_eur=p.capex_eur + capex_from_items_eur(moved) - capex_from_items_eur(p)
        )
    npv = np.broadcast_to(npv_replacement_eur(moved, grid_kwh_per_yr=grid), (2 * n,))
    out = table.set_index("driver")[["label", "parameter", "lower", "upper", "unit", "tag"]].copy()
    out["npv_lower_eur"] = npv[0::2]
    out["npv_upper_eur"] = npv[1::2]
    out["npv_min_eur"] = np.minimum(npv[0::2], npv[1::2])
    out["npv_max_eur"] = np.maximum(npv[0::2], npv[1::2])
    out["swing_eur"] = out["npv_max_eur"] - out["npv_min_eur"]
    out["crosses_zero"] = out["npv_min_eur"] < 0.0
    out = out.sort_values("swing_eur", ascending=False, kind="stable")
    out.attrs["baseline_npv_eur"] = float(npv_replacement_eur(p, grid_kwh_per_yr=grid))
    return out


# ----------------------------------------------------------------------------------------------
# The chapter's numbers and tables (notebooks/05_economics)
# ----------------------------------------------------------------------------------------------

#: Farm sizes and rates of the off-reference regression rows of the chapter (inputs that differ
#: from the reference; one design per position). [ha/yr], [1/yr], [EUR]
OFF_REFERENCE_DESIGNS: dict[str, tuple[float, ...]] = {
    "farm_area_ha_per_yr": (5.0, 60.0, 200.0),
    "discount_rate": (0.03, 0.12, 0.05),
    "main_unit_eur": (12000.0, 25000.0, 17800.0),
}

#: Headline quantity of the chapter -> key of :func:`summary` (the notebook's last table).
HEADLINE_KEYS: dict[str, str] = {
    "net_saving_eur_per_yr": "saving_eur",
    "npv_replacement_eur": "npv_rep_eur",
    "payback_yr": "payback_yr",
    "npv_additive_eur": "npv_add_eur",
    "breakeven_additive_ha_per_yr": "breakeven_add_ha",
    "battery_replacement_pv_eur": "battery_pv_eur",
    "npv_dyneema_eur": "dyneema_npv_eur",
    "npv_1ha_8pct_eur": "npv_1ha_8pct_eur",
    "npv_100ha_8pct_eur": "npv_100ha_8pct_eur",
    "lcoe_eur_per_ha": "lcoe_ct_eur_per_ha",
    "tornado_top_swing_eur": "tor_top_swing_eur",
    "co2_cabletract_kg_per_ha_yr": "ct_co2_kg_per_ha_yr",
    "co2_diesel_kg_per_ha_yr": "dt_co2_kg_per_ha_yr",
    "co2_electric_kg_per_ha_yr": "ev_co2_kg_per_ha_yr",
}


def cable_line_cases(params: ReferenceParams | None = None) -> pd.DataFrame:
    """The reference purchase with each cable-replacement line added to the annual costs.

    The lines are those of :func:`cable_replacement_lines`.

    ``S_cable = S - c_cable``; the NPV and the discounted payback follow from :func:`npv_eur` and
    :func:`discounted_payback_yr` with ``cable_replacement_eur_per_yr = c_cable``. At the
    reference these are the values of
    :func:`ctlib.verification.s2_cable.model.npv_with_cable_line`.

    Returns
    -------
    DataFrame
        Index ``cable`` (``steel``, ``dyneema``); columns ``eur_per_yr`` [EUR/yr],
        ``net_saving_eur_per_yr`` [EUR/yr], ``npv_eur`` [EUR] and ``payback_yr`` [yr].
    """
    p = reference() if params is None else params
    lines = cable_replacement_lines()
    eur = np.array(list(lines.values()), dtype=float)
    q = p.replace(cable_replacement_eur_per_yr=eur)
    return pd.DataFrame(
        {
            "eur_per_yr": eur,
            "net_saving_eur_per_yr": np.broadcast_to(
                annual_cash_flow(q).net_saving_eur_per_yr, eur.shape
            ),
            "npv_eur": np.broadcast_to(npv_replacement_eur(q), eur.shape),
            "payback_yr": np.broadcast_to(discounted_payback_yr(q), eur.shape),
        },
        index=pd.Index(list(lines), name="cable"),
    )


def driver_bound_text(value: float, unit: str) -> str:
    """Short label of a tornado driver bound in the unit a reader expects (kEUR, %, L/ha)."""
    if unit == "EUR":
        return f"{value / 1e3:g} kEUR"
    if unit == "1/yr":
        return f"{100 * value:g} %"
    if unit == "L/dec":
        return f"{value * DECARES_PER_HA:g} L/ha"
    return f"{value:g} {unit}"


def summary(params: ReferenceParams | None = None) -> dict[str, float | int]:
    """Every number the economics chapter quotes, units in the keys.

    Parameters
    ----------
    params : ReferenceParams, optional
        Scalar parameter set (default: the reference; the chapter passes
        :func:`reference_with_itemised_capex`).

    Returns
    -------
    dict
        * inputs restated: ``capex_eur``, ``main_unit_eur``, ``anchor_eur``, ``tractor_eur``
          [EUR], ``farm_area_ha_per_yr``, ``diesel_l_per_ha``, ``diesel_price_eur_per_l``,
          maintenance shares and the rate ``*_pct`` [%], ``horizon_yr``,
          ``battery_replacement_yr`` [yr]; ``n_economic`` entries of the economic group;
        * capex: ``capex_items_eur`` (the bill), ``battery_pack_eur``, ``pv_capex_eur``,
          ``wind_turbine_eur``, ``install_eur``, ``delta_eur`` (capital at risk, replacement
          frame) [EUR], ``anchor_share_pct``, ``install_share_pct`` [%];
        * the reference year and the NPV (eq. NPV = -Δ + S AF - C_bat (1+r)^-Y_b): the annual
          lines ``fuel_eur``, ``diesel_maint_eur``, ``ct_maint_eur`` (negative: a cost),
          ``grid_eur``, ``saving_eur``, ``saving_no_maint_eur`` [EUR/yr]; ``annuity_factor_yr``
          (AF) [yr], ``crf_per_yr`` (1/AF) [1/yr], ``battery_pv_eur``, ``npv_rep_eur``,
          ``npv_add_eur``, ``npv_add_consistent_eur`` [EUR]; ``payback_yr``, ``payback_r0_yr``
          [yr]; the additive break-even areas ``breakeven_add_ha``,
          ``breakeven_add_consistent_ha`` [ha/yr];
        * cable lines (:func:`cable_line_cases`): ``steel_eur``, ``dyneema_eur``,
          ``dyneema_saving_eur`` [EUR/yr], ``*_npv_eur``, ``dyneema_npv_drop_eur`` [EUR],
          ``*_payback_yr`` [yr];
        * farm size (:func:`farm_size_table`): ``npv_<a>ha_<r>pct_eur`` for every cell [EUR],
          ``payback_<a>ha_yr`` [yr], ``npv_min_cell_eur``, ``n_positive`` cells,
          ``area_payback_1yr_ha_per_yr`` and ``unit_capacity_ha`` (one unit's off-grid season)
          [ha/yr], ``lcoe_ct_eur_per_ha``, ``lcoe_diesel_eur_per_ha`` [EUR/ha];
        * tornado (:func:`tornado`): ``n_drivers``, ``n_chosen_drivers``, ``n_flips`` (drivers
          that can turn the NPV negative), ``n_tractor_price_rank`` (rank by swing),
          ``tractor_lo_keur``, ``tractor_hi_keur`` [kEUR], ``tractor_cheaper_eur``,
          ``tor_<driver>_{lo,hi}_eur``, ``tor_byear_swing_eur``, ``tor_top_swing_eur``,
          ``tor_baseline_eur`` [EUR], ``second_battery_yr`` [yr];
        * life-cycle CO₂: the keys of :func:`ctlib.lca.summary`.
    """
    p = reference() if params is None else params
    if p.shape != ():
        raise ParameterError(f"summary: the parameter set must be scalar, got shape {p.shape}")
    cf = annual_cash_flow(p)
    capex_items = float(capex_from_items_eur(p))
    delta = float(capex_at_risk_eur(p))
    npv_rep = float(npv_replacement_eur(p))
    cables = cable_line_cases(p)
    farm = farm_size_table(p)
    npv_cells = farm.filter(like="npv_").to_numpy()
    tor = tornado(p)
    out: dict[str, float | int] = {
        "n_economic": sum(1 for s in specs().values() if s.group == "economic"),
        "capex_eur": float(p.capex_eur),
        "capex_items_eur": capex_items,
        "main_unit_eur": float(p.main_unit_eur),
        "anchor_eur": float(p.anchor_eur),
        "anchor_share_pct": float(100 * p.anchor_eur / p.main_unit_eur),
        "install_share_pct": float(100 * p.install_eur / (capex_items - p.install_eur)),
        "battery_pack_eur": float(battery_pack_eur(p)),
        "pv_capex_eur": float(p.pv_eur_per_m2 * p.pv_area_m2),
        "wind_turbine_eur": float(p.wind_turbine_eur),
        "install_eur": float(p.install_eur),
        "tractor_eur": float(p.diesel_tractor_eur),
        "delta_eur": delta,
        "farm_area_ha_per_yr": float(p.farm_area_ha_per_yr),
        "diesel_l_per_ha": float(p.diesel_l_per_decare * DECARES_PER_HA),
        "diesel_price_eur_per_l": float(p.diesel_price_eur_l),
        "ct_maint_pct": float(100 * p.cabletract_maintenance_frac),
        "diesel_maint_pct": float(100 * p.diesel_maintenance_frac),
        "rate_pct": float(100 * p.discount_rate),
        "horizon_yr": p.horizon_yr,
        "battery_replacement_yr": p.battery_replacement_year,
        "second_battery_yr": 2 * p.battery_replacement_year,
        "fuel_eur": float(cf.fuel_avoided_eur_per_yr),
        "diesel_maint_eur": float(cf.diesel_maintenance_avoided_eur_per_yr),
        "ct_maint_eur": -float(cf.cabletract_maintenance_eur_per_yr),
        "grid_eur": float(cf.grid_eur_per_yr),
        "saving_eur": float(cf.net_saving_eur_per_yr),
        "saving_no_maint_eur": float(cf.net_saving_eur_per_yr)
        - float(cf.diesel_maintenance_avoided_eur_per_yr),
        "annuity_factor_yr": float(annuity_factor(p.discount_rate, p.horizon_yr)),
        "crf_per_yr": float(capital_recovery_factor(p.discount_rate, p.horizon_yr)),
        "battery_pv_eur": float(battery_replacement_pv_eur(p)),
        "npv_rep_eur": npv_rep,
        "npv_add_eur": float(npv_additive_eur(p)),
        "npv_add_consistent_eur": float(npv_additive_eur(p, keeps_diesel_maintenance=False)),
        "payback_yr": float(discounted_payback_yr(p)),
        "payback_r0_yr": float(
            payback_yr(delta, cf.net_saving_eur_per_yr, 0.0, p.horizon_yr)  # type: ignore[arg-type]
        ),
        "breakeven_add_ha": float(breakeven_farm_area_ha_per_yr(p)),
        "breakeven_add_consistent_ha": float(
            breakeven_farm_area_ha_per_yr(p, additive_keeps_diesel_maintenance=False)
        ),
        "lcoe_ct_eur_per_ha": float(lcoe_eur_per_ha(p)),
        "lcoe_diesel_eur_per_ha": float(diesel_lcoe_eur_per_ha(p)),
    }
    for name, row in cables.iterrows():
        out[f"{name}_eur"] = float(row["eur_per_yr"])
        out[f"{name}_saving_eur"] = float(row["net_saving_eur_per_yr"])
        out[f"{name}_npv_eur"] = float(row["npv_eur"])
        out[f"{name}_payback_yr"] = float(row["payback_yr"])
    out["dyneema_npv_drop_eur"] = npv_rep - out["dyneema_npv_eur"]
    for area, row in farm.iterrows():
        for rate in RATES:
            col = f"npv_{100 * rate:g}pct_eur"
            out[f"npv_{area:g}ha_{100 * rate:g}pct_eur"] = float(row[col])
        out[f"payback_{area:g}ha_yr"] = float(row["payback_yr"])
    out["npv_min_cell_eur"] = float(npv_cells.min())
    out["n_positive"] = int((npv_cells > 0).sum())
    out["area_payback_1yr_ha_per_yr"] = float(farm_area_for_payback_ha_per_yr(p, 1.0))
    out["unit_capacity_ha"] = float(
        screening.evaluate(p).decares_per_day_offgrid * p.op_days_per_year * HA_PER_DECARE
    )
    tractor = tor.loc["tractor_price"]
    out.update(
        {
            "n_drivers": len(tor),
            "n_chosen_drivers": int((tor["tag"] == "chosen").sum()),
            "n_flips": int(tor["crosses_zero"].sum()),
            "n_tractor_price_rank": 1 + int(tor.index.get_loc("tractor_price")),
            "tractor_lo_keur": float(tractor["lower"]) / 1e3,
            "tractor_hi_keur": float(tractor["upper"]) / 1e3,
            "tractor_cheaper_eur": float(p.diesel_tractor_eur - tractor["lower"]),
            "tor_baseline_eur": float(tor.attrs["baseline_npv_eur"]),
            "tor_top_swing_eur": float(tor["swing_eur"].iloc[0]),
            "tor_tractor_lo_eur": float(tractor["npv_lower_eur"]),
            "tor_tractor_hi_eur": float(tractor["npv_upper_eur"]),
            "tor_farm_lo_eur": float(tor.loc["farm_area", "npv_lower_eur"]),
            "tor_farm_hi_eur": float(tor.loc["farm_area", "npv_upper_eur"]),
            "tor_ctm_lo_eur": float(tor.loc["cabletract_maintenance", "npv_min_eur"]),
            "tor_dm_lo_eur": float(tor.loc["diesel_maintenance", "npv_min_eur"]),
            "tor_mu_lo_eur": float(tor.loc["main_unit_capex", "npv_min_eur"]),
            "tor_dprice_lo_eur": float(tor.loc["diesel_price", "npv_min_eur"]),
            "tor_dprice_hi_eur": float(tor.loc["diesel_price", "npv_max_eur"]),
            "tor_dprice_adverse_eur": float(tor.loc["diesel_price", "npv_lower_eur"]),
            "tor_dprice_favourable_eur": float(tor.loc["diesel_price", "npv_upper_eur"]),
            "tor_dvol_lo_eur": float(tor.loc["diesel_volume", "npv_min_eur"]),
            "tor_dvol_hi_eur": float(tor.loc["diesel_volume", "npv_max_eur"]),
            "tor_dvol_adverse_eur": float(tor.loc["diesel_volume", "npv_lower_eur"]),
            "tor_dvol_favourable_eur": float(tor.loc["diesel_volume", "npv_upper_eur"]),
            "tor_byear_swing_eur": float(tor.loc["battery_year", "swing_eur"]),
        }
    )
    out.update(lca.summary(p))
    return out


def parameter_table(params: ReferenceParams | None = None) -> pd.DataFrame:
    """The economic parameter group as the chapter lists it.

    Symbol, value (text), unit, provenance tag, meaning and source, indexed by parameter name.
    """
    p = reference() if params is None else params
    econ = p.to_frame(group="economic")
    return pd.DataFrame(
        {
            "symbol": econ["symbol"],
            "value": [f"{v:,.10g}" for v in econ["value"]],
            "unit": econ["unit"],
            "tag": econ["tag"],
            "meaning": econ["description"],
            "source": econ["source"],
        },
        index=econ.index.rename("parameter"),
    )


def cash_flow_table(params: ReferenceParams | None = None) -> pd.DataFrame:
    """The reference year as the chapter shows it (paper tab:cashflow).

    Each annual line, the capital at risk, the battery's present value, both NPVs, the discounted
    payback and the cable-line variants, as signed text in EUR (payback in yr); one column ``EUR``.
    """
    p = reference() if params is None else params
    s = summary(p)
    rows = {
        f"Diesel fuel avoided ({s['diesel_l_per_ha']:g} L/ha x {s['farm_area_ha_per_yr']:g} ha x "
        f"{s['diesel_price_eur_per_l']:.2f} EUR/L)": s["fuel_eur"],
        f"Diesel maintenance avoided ({s['diesel_maint_pct']:g} % x "
        f"{s['tractor_eur']:,.0f} EUR)": s["diesel_maint_eur"],
        f"CableTract maintenance ({s['ct_maint_pct']:g} % x {s['capex_eur']:,.0f} EUR)": -s[
            "ct_maint_eur"
        ],
        "Residual grid electricity (off-grid reference)": s["grid_eur"],
        "Net annual saving": s["saving_eur"],
        f"Capex difference ({s['capex_eur']:,.0f} - {s['tractor_eur']:,.0f})": -s["delta_eur"],
        f"Battery replacement in year {s['battery_replacement_yr']:g}, present value": -s[
            "battery_pv_eur"
        ],
        f"NPV vs diesel at {s['rate_pct']:g} %, {s['horizon_yr']:g} yr (replacement frame)": s[
            "npv_rep_eur"
        ],
        "Additive frame NPV (full capex at risk, no tractor retired)": s["npv_add_eur"],
    }
    texts = [f"{v:+,.1f}" for v in rows.values()]
    labels = list(rows)
    texts.append(f"{s['payback_yr']:.3f} yr")
    labels.append(f"Discounted payback on the {s['delta_eur']:,.0f} EUR increment")
    for name, c in cable_line_cases(p).iterrows():
        texts.append(
            f"saving {c['net_saving_eur_per_yr']:+,.1f}, NPV {c['npv_eur']:+,.1f}, "
            f"payback {c['payback_yr']:.3f} yr"
        )
        labels.append(f"with the {str(name).capitalize()} cable line (-{c['eur_per_yr']:g} EUR/yr)")
    return pd.DataFrame({"EUR": texts}, index=pd.Index(labels))


def farm_size_report_table(params: ReferenceParams | None = None) -> pd.DataFrame:
    """:func:`farm_size_table` with the chapter's column labels (units in brackets).

    The farm size is the text index ``farm size [ha/yr]``.
    """
    p = reference() if params is None else params
    farm = farm_size_table(p)
    table = pd.DataFrame(
        {
            **{f"NPV @ {100 * r:g} % [EUR]": farm[f"npv_{100 * r:g}pct_eur"] for r in RATES},
            f"payback @ {100 * float(p.discount_rate):g} % [yr]": farm["payback_yr"],
            "LCOE CableTract [EUR/ha] (not in paper)": farm["lcoe_eur_per_ha"],
            "LCOE diesel [EUR/ha] (not in paper)": farm["diesel_lcoe_eur_per_ha"],
        }
    )
    table.index = pd.Index([f"{a:g}" for a in farm.index], name="farm size [ha/yr]")
    return table


def tornado_table(params: ReferenceParams | None = None) -> pd.DataFrame:
    """:func:`tornado` as the chapter lists it.

    Bounds in a reader's units, tag, NPV at each bound and swing (signed text, EUR) and whether the
    driver can turn the NPV negative.
    """
    tor = tornado(params)
    return pd.DataFrame(
        {
            "bounds": [
                f"{driver_bound_text(lo, u)} / {driver_bound_text(hi, u)}"
                for lo, hi, u in zip(tor["lower"], tor["upper"], tor["unit"], strict=True)
            ],
            "tag": tor["tag"].to_numpy(),
            "NPV at lower [EUR]": [f"{v:+,.0f}" for v in tor["npv_lower_eur"]],
            "NPV at upper [EUR]": [f"{v:+,.0f}" for v in tor["npv_upper_eur"]],
            "swing [EUR]": [f"{v:,.0f}" for v in tor["swing_eur"]],
            "can turn negative": ["yes" if v else "no" for v in tor["crosses_zero"]],
        },
        index=pd.Index(tor["label"].tolist(), name="driver"),
    )


def off_reference_cases() -> tuple[pd.DataFrame, pd.DataFrame]:
    """Inputs and outputs of the cash-flow model at three designs away from the reference.

    Inputs: :data:`OFF_REFERENCE_DESIGNS`; outputs: capex, both NPVs, payback (EUR and yr in the
    column names).
    """
    inputs = pd.DataFrame({k: list(v) for k, v in OFF_REFERENCE_DESIGNS.items()})
    q = reference(**{k: inputs[k].to_numpy() for k in inputs})
    outputs = pd.DataFrame(
        {
            "capex_eur": q.capex_eur,
            "npv_replacement_eur": npv_replacement_eur(q),
            "npv_additive_eur": npv_additive_eur(q),
            "payback_yr": discounted_payback_yr(q),
        }
    )
    return inputs, outputs


guard_params(globals())
