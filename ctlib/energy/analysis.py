"""Energy analyses of the hourly model (paper sec:phase3-findings, eq:harvest; spec models §10).

* ``daily_decares`` — decares a day the harvest alone would cover (fig:f6, tab:phase3-pcts);
* ``brightest_window`` and ``simulate_window`` — each site's best week (fig:f7);
* ``grid_hours_sweep`` — annual grid hours over PV area × battery size for many sites in
  one dispatch pass (fig:f8);
* ``harvest_alpha`` — the linear harvest coefficient α of the envelope (eq:harvest).

Every function takes ``pv_model="paper"`` (the paper's one-line PV model, the default: the
reproduction is unchanged) or ``"pvlib"`` (the physical chain of ``ctlib.energy.pvchain``).
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from functools import cache

import numpy as np
from numpy.typing import ArrayLike, NDArray

from ctlib.energy.battery import DispatchResult, dispatch, duty_load_w
from ctlib.energy.pv import check_pv_model, pv_power_w
from ctlib.energy.sites import site_ids
from ctlib.energy.weather import DAYS_PER_MONTH, Weather, check_weather, site_weather
from ctlib.errors import ParameterError
from ctlib.validation import as_scalar, check_in_range, check_positive

__all__ = [
    "REFERENCE_BATTERY_WH",
    "REFERENCE_PV_AREA_M2",
    "SWEEP_AREAS_M2",
    "SWEEP_BATTERY_WH",
    "HarvestAlpha",
    "brightest_window",
    "calendar_grid",
    "daily_decares",
    "grid_hours_sweep",
    "harvest_alpha",
    "harvest_w",
    "net_power_w",
    "percentiles",
    "reference_energy_wh_per_decare",
    "simulate_window",
    "simulate_year",
]

#: The co-designed hardware (paper tab:codesigned-params).
REFERENCE_PV_AREA_M2 = 15.0
REFERENCE_BATTERY_WH = 9000.0
#: The fig:f8 sweep (spec models §10).
SWEEP_AREAS_M2 = np.linspace(4.0, 30.0, 10)
SWEEP_BATTERY_WH = np.linspace(2000.0, 24000.0, 10)


@cache
def reference_energy_wh_per_decare() -> float:
    """Delivered energy per decare at the reference [Wh/dec] (screening model, ≈ 889.5)."""
    from ctlib import params, screening

    return float(screening.evaluate(params.reference()).scalar()["energy_wh_per_decare"])


def _pv_per_m2_w(weather: Weather, pv_model: str) -> NDArray[np.float64]:
    """Hourly AC power of one square metre of array [W/m²] by the chosen PV model."""
    if check_pv_model(pv_model) == "paper":
        return pv_power_w(weather.ghi_w_m2, weather.temp_air_c, 1.0)
    from ctlib.energy.pvchain import pv_chain

    return pv_chain(weather).ac_w_per_m2


def harvest_w(
    weather: Weather, pv_area_m2: ArrayLike = REFERENCE_PV_AREA_M2, pv_model: str = "paper"
) -> NDArray:
    """Hourly PV + wind power [W], shape ``(8760, *np.shape(pv_area_m2))``.

    ``pv_model`` is ``"paper"`` (default) or ``"pvlib"`` (``ctlib.energy.pvchain``).
    """
    from ctlib.energy.wind import wind_power_w

    check_weather(weather)
    area = np.asarray(pv_area_m2, dtype=float)
    pv_per_m2 = _pv_per_m2_w(weather, pv_model)
    wind = wind_power_w(weather.wind_m_s)
    shape = (-1,) + (1,) * area.ndim
    return pv_per_m2.reshape(shape) * check_positive("pv_area_m2", area, "m2") + wind.reshape(shape)


def net_power_w(
    weather: Weather,
    pv_area_m2: ArrayLike = REFERENCE_PV_AREA_M2,
    pv_model: str = "paper",
    **load,
) -> NDArray:
    """Hourly harvest minus duty load [W], shape ``(8760, *np.shape(pv_area_m2))``.

    ``load`` is passed to ``ctlib.energy.battery.duty_load_w``; ``pv_model`` to ``harvest_w``.
    """
    area = np.asarray(pv_area_m2, dtype=float)
    demand = duty_load_w(weather.hour, weather.day_of_year, **load)
    return harvest_w(weather, area, pv_model) - demand.reshape((-1,) + (1,) * area.ndim)


def daily_decares(
    weather: Weather,
    pv_area_m2: float = REFERENCE_PV_AREA_M2,
    energy_wh_per_decare: float | None = None,
    pv_model: str = "paper",
) -> NDArray[np.float64]:
    """Decares per day the day's raw harvest alone could cover, 365 values [dec/day].

    ``Σ_day (P_PV + P_w) / E_dec`` — no battery, no duty cap (fig:f6; spec models §10).
    """
    e_dec = (
        reference_energy_wh_per_decare()
        if energy_wh_per_decare is None
        else as_scalar(
            "energy_wh_per_decare",
            check_positive("energy_wh_per_decare", energy_wh_per_decare, "Wh/dec"),
        )
    )
    harvest = harvest_w(weather, pv_area_m2, pv_model)
    return harvest.reshape(365, 24).sum(axis=1) / e_dec


def percentiles(values: ArrayLike, q: Sequence[float] = (10, 50, 90)) -> NDArray[np.float64]:
    """Linear-interpolation percentiles (numpy default) of ``values`` at ``q`` [%]."""
    check_in_range("q", np.asarray(q, dtype=float), 0.0, 100.0)
    return np.percentile(np.asarray(values, dtype=float), q)


def calendar_grid(daily: ArrayLike) -> NDArray[np.float64]:
    """365 daily values as a 12 × 31 month × day-of-month grid (NaN marks non-days).

    The NaNs are only the blank cells of the calendar heatmap (31 April does not exist).
    """
    d = np.asarray(daily, dtype=float)
    if d.shape != (365,):
        raise ParameterError(f"daily: expected 365 values, got shape {d.shape}")
    grid = np.full((12, 31), np.nan)
    start = 0
    for m, n in enumerate(DAYS_PER_MONTH):  # 12 months, not a loop over samples
        grid[m, :n] = d[start : start + n]
        start += n
    return grid


def brightest_window(weather: Weather, days: int = 7) -> int:
    """Start day (1…365) of the ``days``-day window with the largest GHI sum.

    The window lies fully inside the calendar year (no wrap-around; decision D-51).
    """
    if not 1 <= days <= 365:
        raise ParameterError(f"days: got {days!r}; allowed 1…365")
    daily = weather.daily_ghi_wh_m2
    sums = np.convolve(daily, np.ones(days), mode="valid")
    return int(np.argmax(sums)) + 1


def simulate_year(
    weather: Weather,
    pv_area_m2: ArrayLike = REFERENCE_PV_AREA_M2,
    battery_wh: ArrayLike = REFERENCE_BATTERY_WH,
    *,
    record: bool = False,
    load: dict | None = None,
    pv_model: str = "paper",
    **battery,
) -> DispatchResult:
    """Full-year dispatch from 50 % SoC for every (area, battery) broadcast cell.

    ``pv_model`` is ``"paper"`` (default) or ``"pvlib"`` (``ctlib.energy.pvchain``).
    """
    net = net_power_w(weather, pv_area_m2, pv_model, **(load or {}))
    return dispatch(net, battery_wh, record=record, **battery)


def simulate_window(
    weather: Weather,
    start_day: int,
    days: int = 7,
    pv_area_m2: float = REFERENCE_PV_AREA_M2,
    battery_wh: float = REFERENCE_BATTERY_WH,
    pv_model: str = "paper",
    **battery,
) -> tuple[DispatchResult, dict[str, NDArray[np.float64]]]:
    """Dispatch over ``days`` days from ``start_day`` (SoC starts at 50 %), hourly series kept.

    Returns
    -------
    result : DispatchResult
        With the hourly series recorded.
    flows : dict
        The window's hourly ``pv_w``, ``wind_w``, ``load_w`` and ``hour_of_window``.
    """
    from ctlib.energy.wind import wind_power_w

    if not 1 <= start_day <= 366 - days:
        raise ParameterError(
            f"start_day: got {start_day!r}; a {days}-day window needs 1…{366 - days}"
        )
    sl = slice(24 * (start_day - 1), 24 * (start_day - 1 + days))
    if check_pv_model(pv_model) == "paper":
        pv = pv_power_w(weather.ghi_w_m2, weather.temp_air_c, pv_area_m2)[sl]
    else:
        pv = _pv_per_m2_w(weather, pv_model)[sl] * float(pv_area_m2)
    wind = wind_power_w(weather.wind_m_s)[sl]
    load = duty_load_w(weather.hour[sl])
    result = dispatch(pv + wind - load, battery_wh, record=True, **battery)
    flows = {"pv_w": pv, "wind_w": wind, "load_w": load, "hour_of_window": np.arange(24 * days)}
    return result, flows


def grid_hours_sweep(
    weathers: Sequence[Weather],
    pv_area_m2: ArrayLike = SWEEP_AREAS_M2,
    battery_wh: ArrayLike = SWEEP_BATTERY_WH,
    pv_model: str = "paper",
    **battery,
) -> NDArray[np.int64]:
    """Annual grid hours for every site × battery × PV area, in one pass over the hours.

    ``pv_model`` is ``"paper"`` (default) or ``"pvlib"`` (``ctlib.energy.pvchain``).

    Returns
    -------
    ndarray of int, shape (n_sites, n_battery, n_area)
    """
    area = np.asarray(pv_area_m2, dtype=float).ravel()
    cap = np.asarray(battery_wh, dtype=float).ravel()
    # net: (8760, site, 1, area) broadcast against capacity (1, battery, 1)
    net = np.stack([net_power_w(w, area, pv_model) for w in weathers], axis=1)[:, :, None, :]
    return dispatch(net, cap[None, :, None], **battery).grid_hours


@dataclass(frozen=True)
class HarvestAlpha:
    """Linear PV harvest coefficient α of eq:harvest (decision D-44).

    Attributes
    ----------
    alpha : float
        Median over the sites [-] (paper 0.169).
    per_site : dict
        Site id → α_site = annual raw PV energy / (A × synthesised annual GHI) [-].
    """

    alpha: float
    per_site: dict[str, float]


def harvest_alpha(
    sites: Sequence[str] | None = None,
    pv_area_m2: float = REFERENCE_PV_AREA_M2,
    pv_model: str = "paper",
) -> HarvestAlpha:
    """Fit the linear annual harvest ``E = α · A · GHI`` per site and take the median.

    Implements eq:harvest with decision D-44: PV only, raw (no battery, no curtailment),
    divided by the *synthesised* annual GHI of the same weather; α = median over the sites
    (six bundled sites by default). The envelope chapter uses α. ``pv_model="pvlib"`` fits
    the same coefficient to the physical chain of ``ctlib.energy.pvchain``.

    Parameters
    ----------
    sites : sequence of str, optional
        Site ids (default: the six bundled sites).
    pv_area_m2 : float
        PV area of the fit, one number > 0 (α does not depend on it). [m2]
    pv_model : str
        ``"paper"`` or ``"pvlib"``.

    Raises
    ------
    ctlib.errors.ParameterError
        No site, an unknown model, or a ``pv_area_m2`` that is not one positive number.
    """
    check_pv_model(pv_model)
    pv_area_m2 = as_scalar("pv_area_m2", check_positive("pv_area_m2", pv_area_m2, unit="m2"))
    ids = tuple(site_ids() if sites is None else sites)
    if not ids:
        raise ParameterError("sites: need at least one site id")
    per_site = {}
    for sid in ids:  # a handful of sites
        w = site_weather(sid)
        if pv_model == "paper":
            e_pv_wh = float(pv_power_w(w.ghi_w_m2, w.temp_air_c, pv_area_m2).sum())
        else:
            e_pv_wh = float((_pv_per_m2_w(w, pv_model) * pv_area_m2).sum())
        per_site[sid] = e_pv_wh / (pv_area_m2 * w.annual_ghi_kwh_m2 * 1e3)
    return HarvestAlpha(float(np.median(list(per_site.values()))), per_site)
