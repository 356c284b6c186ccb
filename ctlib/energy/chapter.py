"""The numbers and tables of the energy chapter (notebooks/04_energy.py).

:func:`run` evaluates the hourly model of :mod:`ctlib.energy` once for the six bundled sites
(typical days, best week, the PV × battery sweep, the harvest fit α); :func:`summary` returns
every number the chapter quotes, with units in its keys. The run is cached per
(parameters, PV model): the sweep takes a few seconds.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import cache

import numpy as np
import pandas as pd

from ctlib import params, screening
from ctlib.energy import analysis, battery, pv, sites, weather, wind
from ctlib.energy.analysis import HarvestAlpha
from ctlib.energy.battery import DispatchResult
from ctlib.params import ReferenceParams

__all__ = [
    "DISPATCH_DEFAULTS",
    "DUTY_DEFAULTS",
    "EXTRA_MODULE_AREA_M2",
    "EnergyRun",
    "run",
    "summary",
]

#: Area of one extra PV module for the "one extra panel module" readout (a ~400 Wp mono-Si
#: module is about 1.9–2.0 m²) [chosen]. [m²]
EXTRA_MODULE_AREA_M2 = 2.0


@dataclass(frozen=True)
class DutyCycle:
    """The duty-cycle defaults of :func:`ctlib.energy.battery.duty_load_w`.

    Attributes
    ----------
    active_w : float
        Operating draw. [W]
    idle_w : float
        Housekeeping draw. [W]
    start_hour, end_hour : int
        Clock hours of the operating window, start ≤ h < end. [h]
    """

    active_w: float = 2000.0
    idle_w: float = 50.0
    start_hour: int = 9
    end_hour: int = 15


@dataclass(frozen=True)
class BatteryLimits:
    """The dispatch defaults of :func:`ctlib.energy.battery.dispatch`.

    Attributes
    ----------
    soc_start_frac, soc_min_frac, soc_max_frac : float
        State of charge at the start and its band, as fractions of capacity. [-]
    eta_charge, eta_discharge : float
        Efficiency of each direction. [-]
    max_charge_w, max_discharge_w : float
        Power limits at the bus. [W]
    """

    soc_start_frac: float = 0.5
    soc_min_frac: float = 0.10
    soc_max_frac: float = 0.95
    eta_charge: float = 0.96
    eta_discharge: float = 0.96
    max_charge_w: float = 5000.0
    max_discharge_w: float = 5000.0


#: The load the chapter quotes (the defaults of ``duty_load_w``; a test keeps them equal).
DUTY_DEFAULTS = DutyCycle()
#: The battery the chapter quotes (the defaults of ``dispatch``; a test keeps them equal).
DISPATCH_DEFAULTS = BatteryLimits()


@dataclass(frozen=True)
class EnergyRun:
    """The hourly model evaluated for the chapter at one parameter set and PV model.

    Attributes
    ----------
    ids : tuple of str
        Site ids, in the order of ``data/sites.csv``.
    names : dict
        Site id → display name.
    area_m2, battery_wh, energy_wh_per_decare : float
        The reference PV area [m²], battery [Wh] and delivered energy per decare [Wh/dec].
    pv_model : str
        ``"paper"`` or ``"pvlib"``.
    daily : dict
        Site id → decares a day the harvest alone pays for (365 values). [dec/day]
    pcts : dict
        Site id → (P10, P50, P90) of ``daily``. [dec/day]
    start_day : dict
        Site id → first day of the brightest week. [day of year]
    week : dict
        Site id → (DispatchResult, flows) of the brightest week.
    sweep : ndarray, shape (site, battery, area)
        Annual grid hours over :data:`~ctlib.energy.analysis.SWEEP_AREAS_M2` ×
        :data:`~ctlib.energy.analysis.SWEEP_BATTERY_WH`. [h]
    star : dict
        Site id → annual grid hours at the reference hardware. [h]
    harvest_kwh : dict
        Site id → annual PV + wind harvest at the reference area. [kWh]
    fit : HarvestAlpha
        The harvest coefficient α per site and its median.
    konya_plus_h : int
        Konya's grid hours with one extra module of :data:`EXTRA_MODULE_AREA_M2`. [h]
    """

    ids: tuple[str, ...]
    names: dict[str, str]
    area_m2: float
    battery_wh: float
    energy_wh_per_decare: float
    pv_model: str
    daily: dict[str, np.ndarray]
    pcts: dict[str, np.ndarray]
    start_day: dict[str, int]
    week: dict[str, tuple[DispatchResult, dict]]
    sweep: np.ndarray
    star: dict[str, int]
    harvest_kwh: dict[str, float]
    fit: HarvestAlpha
    konya_plus_h: int

    @property
    def min_grid(self) -> dict[str, int]:
        """Site id → the fewest annual grid hours over the sweep [h]."""
        return {s: int(self.sweep[k].min()) for k, s in enumerate(self.ids)}

    @property
    def rows(self) -> pd.Index:
        """Table rows: the place names of the sites."""
        return pd.Index([self.names[s].split(",")[0] for s in self.ids], name="site")

    def summary(self) -> dict[str, float | int | str]:
        """Every number the chapter quotes; see :func:`summary`."""
        return _summary(self)

    def sites_frame(self) -> pd.DataFrame:
        """The six sites: latitude [°], climate, published and synthesised GHI [kWh/m²/yr]."""
        site = {s: sites.load_site(s) for s in self.ids}
        ghi = {s: weather.site_weather(s).annual_ghi_kwh_m2 for s in self.ids}
        return pd.DataFrame(
            {
                "latitude [°]": [site[s].lat_deg for s in self.ids],
                "climate": [site[s].climate for s in self.ids],
                "published GHI [kWh/m²/yr]": [site[s].published_ghi_kwh_m2 for s in self.ids],
                "source": [site[s].ghi_source for s in self.ids],
                "synthesised GHI [kWh/m²/yr]": [ghi[s] for s in self.ids],
                "deviation [%]": [_dev_pct(site[s], ghi[s]) for s in self.ids],
            },
            index=self.rows,
        )

    def grid_frame(self) -> pd.DataFrame:
        """Grid and harvest figures of each site.

        GHI [kWh/m²/yr], annual harvest [kWh], grid hours at the reference and the sweep's fewest
        [h].
        """
        return pd.DataFrame(
            {
                "synthesised GHI [kWh/m²/yr]": [
                    weather.site_weather(s).annual_ghi_kwh_m2 for s in self.ids
                ],
                "annual harvest at 15 m² [kWh]": [self.harvest_kwh[s] for s in self.ids],
                "grid hours at 15 m², 9 kWh": [self.star[s] for s in self.ids],
                "minimum over the sweep [h]": [self.min_grid[s] for s in self.ids],
            },
            index=self.rows,
        )

    def alpha_frame(self) -> pd.DataFrame:
        """The harvest coefficient α [-] fitted at each site."""
        return pd.DataFrame({"α [-]": [self.fit.per_site[s] for s in self.ids]}, index=self.rows)

    def off_reference(self) -> tuple[pd.DataFrame, pd.DataFrame]:
        """A year at the first site for three (PV area [m²], battery [Wh]) designs.

        Grid hours, grid import [kWh] and curtailment [kWh].
        """
        designs = pd.DataFrame(
            {"pv_area_m2": [8.0, 25.0, 40.0], "battery_wh": [4000.0, 9000.0, 20000.0]}
        )
        year = analysis.simulate_year(
            weather.site_weather(self.ids[0]),
            pv_area_m2=designs["pv_area_m2"].to_numpy(),
            battery_wh=designs["battery_wh"].to_numpy(),
            pv_model=self.pv_model,
        )
        out = pd.DataFrame(
            {
                "grid_hours": year.grid_hours,
                "grid_kwh": year.grid_wh / 1e3,
                "curtailed_kwh": year.curtailed_wh / 1e3,
            }
        )
        return designs, out

    def headline(self) -> dict[str, float]:
        """The chapter's headline numbers (its last output, pinned by nbval)."""
        ghi = {s: weather.site_weather(s).annual_ghi_kwh_m2 for s in self.ids}
        return {
            **{f"ghi_{s}": ghi[s] for s in self.ids},
            **{f"p50_{s}": self.pcts[s][1] for s in self.ids},
            "grid_hours_star_Konya_TR": self.star["Konya_TR"],
            "grid_hours_star_SaoPaulo_BR": self.star["SaoPaulo_BR"],
            "min_grid_Palencia_ES": self.min_grid["Palencia_ES"],
            "min_grid_Beauce_FR": self.min_grid["Beauce_FR"],
            "best_week_grid_hours": sum(int(self.week[s][0].grid_hours) for s in self.ids),
            "alpha": self.fit.alpha,
        }


def _dev_pct(site: sites.Site, ghi_kwh_m2: float) -> float:
    return 100 * (ghi_kwh_m2 / site.published_ghi_kwh_m2 - 1)


@cache
def _run(p: ReferenceParams, pv_model: str) -> EnergyRun:
    pv.check_pv_model(pv_model)
    e_dec_wh = float(screening.evaluate(p).scalar()["energy_wh_per_decare"])
    area_m2, battery_wh = float(p.pv_area_m2), float(p.battery_wh)
    ids = tuple(sites.site_ids())
    wx = {s: weather.site_weather(s) for s in ids}
    daily = {s: analysis.daily_decares(wx[s], area_m2, e_dec_wh, pv_model=pv_model) for s in ids}
    start_day = {s: analysis.brightest_window(wx[s]) for s in ids}
    week = {
        s: analysis.simulate_window(wx[s], start_day[s], 7, area_m2, battery_wh, pv_model=pv_model)
        for s in ids
    }
    areas, caps = analysis.SWEEP_AREAS_M2, analysis.SWEEP_BATTERY_WH
    sweep = analysis.grid_hours_sweep([wx[s] for s in ids], areas, caps, pv_model=pv_model)
    star = {
        s: int(analysis.simulate_year(wx[s], area_m2, battery_wh, pv_model=pv_model).grid_hours)
        for s in ids
    }
    konya_plus = analysis.simulate_year(
        wx["Konya_TR"], area_m2 + EXTRA_MODULE_AREA_M2, battery_wh, pv_model=pv_model
    )
    return EnergyRun(
        ids=ids,
        names={s: sites.load_site(s).name for s in ids},
        area_m2=area_m2,
        battery_wh=battery_wh,
        energy_wh_per_decare=e_dec_wh,
        pv_model=pv_model,
        daily=daily,
        pcts={s: analysis.percentiles(daily[s]) for s in ids},
        start_day=start_day,
        week=week,
        sweep=sweep,
        star=star,
        harvest_kwh={s: analysis.harvest_w(wx[s], area_m2, pv_model).sum() / 1e3 for s in ids},
        fit=analysis.harvest_alpha(ids, area_m2, pv_model=pv_model),
        konya_plus_h=int(konya_plus.grid_hours),
    )


def run(p: ReferenceParams | None = None, pv_model: str = "paper") -> EnergyRun:
    """Evaluate the chapter's hourly model (cached per parameter set and PV model).

    Parameters
    ----------
    p : ReferenceParams, optional
        Reference parameters (default :func:`ctlib.params.reference`): the PV area, battery
        and, through the screening model, the energy per decare.
    pv_model : str
        ``"paper"`` (the paper's PV model) or ``"pvlib"`` (``ctlib.energy.pvchain``).

    Returns
    -------
    EnergyRun
    """
    return _run(params.reference() if p is None else p, pv_model)


def _summary(r: EnergyRun) -> dict[str, float | int | str]:
    ids, pcts, star, min_grid = r.ids, r.pcts, r.star, r.min_grid
    site = {s: sites.load_site(s) for s in ids}
    ghi = {s: weather.site_weather(s).annual_ghi_kwh_m2 for s in ids}
    dev_pct = {s: _dev_pct(site[s], ghi[s]) for s in ids}
    clip_pct = {s: 100 * weather.clear_sky_clipping_share(site[s]) for s in ids}
    _, hour, _ = weather.calendar()
    load_day_w = battery.duty_load_w(hour[:24])
    p50 = {s: pcts[s][1] for s in ids}
    areas, caps = analysis.SWEEP_AREAS_M2, analysis.SWEEP_BATTERY_WH
    zero_cells = r.sweep == 0  # (site, battery, area)
    area_zero = float(areas[zero_cells.any(axis=(0, 1))].min()) if zero_cells.any() else np.nan
    duty, bat = DUTY_DEFAULTS, DISPATCH_DEFAULTS
    weeks = [r.week[s][0] for s in ids]
    per_site: dict[str, float | int] = {}
    for s in ids:
        per_site[f"ghi_{s}_kwh_m2"] = ghi[s]
        for q, v in zip(("p10", "p50", "p90"), pcts[s], strict=True):
            per_site[f"{q}_{s}_decares_per_day"] = float(v)
        per_site[f"star_{s}_h"] = star[s]
        per_site[f"min_{s}_h"] = min_grid[s]
    beauce = r.sweep[ids.index("Beauce_FR")] if "Beauce_FR" in ids else np.zeros(1)
    return {
        "area_m2": r.area_m2,
        "battery_kwh": r.battery_wh / 1e3,
        "energy_wh_per_decare": r.energy_wh_per_decare,
        "n_sites": len(ids),
        "rated_speed_m_s": wind.rated_speed_m_s(),
        "rated_power_w": wind.RATED_POWER_W,
        "swept_m2": wind.SWEPT_AREA_M2,
        "power_coeff_ratio": wind.POWER_COEFF,
        "air_density_kg_m3": wind.AIR_DENSITY_KG_M3,
        "cut_in_m_s": wind.CUT_IN_M_S,
        "cut_out_m_s": wind.CUT_OUT_M_S,
        "n_hours_per_year": f"{weather.HOURS_PER_YEAR:,}".replace(",", " "),
        "n_other_weeks": weather.HOURS_PER_YEAR // (24 * 7) - 1,
        "diurnal_amplitude_k": weather.DIURNAL_AMPLITUDE_K,
        "diurnal_peak_h": weather.DIURNAL_PEAK_HOUR,
        "module_eff_ratio": pv.MODULE_EFF,
        "soiling_ratio": pv.SOILING_FACTOR,
        "inverter_eff_ratio": pv.INVERTER_EFF,
        "alpha_ideal_ratio": pv.MODULE_EFF * pv.SOILING_FACTOR * pv.INVERTER_EFF,
        "active_kw": duty.active_w / 1e3,
        "idle_w": duty.idle_w,
        "start_hour": float(duty.start_hour),
        "end_hour": float(duty.end_hour),
        "bat_max_kw": max(bat.max_charge_w, bat.max_discharge_w) / 1e3,
        "bat_eta_pct": 100 * bat.eta_charge,
        "soc_min_pct": 100 * bat.soc_min_frac,
        "soc_max_pct": 100 * bat.soc_max_frac,
        "load_day_kwh": load_day_w.sum() / 1e3,
        "annual_load_kwh": 365 * load_day_w.sum() / 1e3,
        "dev_max_five_pct": max(abs(dev_pct[s]) for s in ids if s != "Ludhiana_IN"),
        "dev_ludhiana_pct": dev_pct["Ludhiana_IN"],
        "clip_ludhiana_pct": clip_pct["Ludhiana_IN"],
        "kt_year_ludhiana_kwh_m2": weather.clearness_scaled_annual_kwh_m2(site["Ludhiana_IN"]),
        "published_ludhiana_kwh_m2": site["Ludhiana_IN"].published_ghi_kwh_m2,
        "clip_konya_pct": clip_pct["Konya_TR"],
        "clip_beauce_pct": clip_pct["Beauce_FR"],
        "p50_low_decares_per_day": min(p50.values()),
        "p50_high_decares_per_day": max(p50.values()),
        "p50_low_site": r.names[min(p50, key=p50.get)],
        "p50_high_site": r.names[max(p50, key=p50.get)],
        "p10_beauce_decares_per_day": pcts["Beauce_FR"][0],
        "p10_ludhiana_decares_per_day": pcts["Ludhiana_IN"][0],
        "week_grid_total_h": sum(int(w.grid_hours) for w in weeks),
        "week_soc_low_pct": min(100 * w.soc_low_wh / r.battery_wh for w in weeks),
        "week_soc_high_pct": max(100 * w.soc_high_wh / r.battery_wh for w in weeks),
        "start_saopaulo_day": r.start_day["SaoPaulo_BR"],
        "star_konya_h": star["Konya_TR"],
        "star_saopaulo_h": star["SaoPaulo_BR"],
        "star_min_h": min(star.values()),
        "star_max_h": max(star.values()),
        "min_palencia_h": min_grid["Palencia_ES"],
        "min_beauce_h": min_grid["Beauce_FR"],
        "min_konya_h": min_grid["Konya_TR"],
        "min_desmoines_h": min_grid["DesMoines_US"],
        "konya_plus_h": r.konya_plus_h,
        "module_m2": EXTRA_MODULE_AREA_M2,
        "n_beauce_cells_below_100h": int(np.count_nonzero(beauce < 100)),
        "harvest_konya_kwh": r.harvest_kwh["Konya_TR"],
        "harvest_beauce_kwh": r.harvest_kwh["Beauce_FR"],
        "harvest_max_kwh": max(r.harvest_kwh.values()),
        "alpha_ratio": r.fit.alpha,
        "alpha_min_ratio": min(r.fit.per_site.values()),
        "alpha_max_ratio": max(r.fit.per_site.values()),
        "area_min_m2": float(areas[0]),
        "area_zero_m2": area_zero,
        "area_max_m2": float(areas[-1]),
        "cap_min_kwh": float(caps[0] / 1e3),
        "cap_max_kwh": float(caps[-1] / 1e3),
        "daily_load_active_kwh": float(load_day_w[load_day_w == load_day_w.max()].sum()) / 1e3,
        **per_site,
    }


def summary(p: ReferenceParams | None = None, pv_model: str = "paper") -> dict:
    """Every number the energy chapter quotes, with units in the keys.

    Parameters
    ----------
    p : ReferenceParams, optional
        Reference parameters (default :func:`ctlib.params.reference`).
    pv_model : str
        ``"paper"`` or ``"pvlib"``.

    Returns
    -------
    dict
        The reference hardware (``area_m2``, ``battery_kwh``, ``energy_wh_per_decare``); the
        model constants of the turbine (``rated_*``, ``cut_*_m_s``, ``swept_m2``,
        ``power_coeff_ratio``, ``air_density_kg_m3``), the synthesiser (``n_hours_per_year``
        as printed text, ``diurnal_*``), the PV model (``*_ratio``), the duty cycle and the
        battery (``active_kw``, ``idle_w``, ``start_hour``, ``end_hour``, ``bat_*``,
        ``soc_*_pct``, ``load_day_kwh``, ``annual_load_kwh``); the site checks
        (``dev_*_pct``, ``clip_*_pct``, ``*_kwh_m2``); the daily decares
        (``p10_*``/``p50_*``/``p90_*_decares_per_day``, per site too); the best week
        (``week_*``, ``start_saopaulo_day``); the grid hours (``star_*_h`` at the reference,
        ``min_*_h`` the sweep's fewest, ``konya_plus_h``, ``area_zero_m2``); the harvest
        (``harvest_*_kwh``) and α (``alpha_*ratio``); the sweep's ranges (``area_*_m2``,
        ``cap_*_kwh``). Per-site keys use the site id (``star_Konya_TR_h``).
    """
    return run(p, pv_model).summary()
