"""How right is the paper's energy model? A check against NREL PVWatts v8 and pvlib.

The study's PV model (``ctlib.energy.pv.pv_power_w``) is run side by side with two
independent ones on the three real typical-year files that pvlib ships (TMY3 Greensboro NC,
TMY3 Sand Point AK, TMY2 Miami FL), all for a 3 kW horizontal array with the same 5 %
soiling:

* **PVWatts v8** through ``PySAM.Pvwattsv8`` (NREL's System Advisor Model, offline): fixed
  open rack, tilt 0, standard module, 5 % losses (the soiling), 96 % nominal inverter
  efficiency, DC/AC ratio 1.15;
* **our pvlib chain** (``ctlib.energy.pvchain``): SAPM cell temperature, physical AOI loss,
  PVWatts inverter curve.

The difference between the paper and the chain is taken apart by switching one effect at a
time from the paper's choice to the chain's (cell temperature, angle of incidence,
inverter), starting from the paper model. The wind turbine's annual energy is compared with
``windpowerlib`` (its power-curve and power-coefficient models, the latter with the air
density of the file and a logarithmic wind profile to the rotor height).

``run(Config()) -> Result``; ``Result.summary()`` gives the headline numbers (units in the
keys) and ``Result.frame()`` the annual table. ``site_results(pv_model)`` reruns the paper's
six-site readouts under either PV model.
"""

from __future__ import annotations

import datetime as _dt
from dataclasses import dataclass, field
from functools import cache
from pathlib import Path

import numpy as np
import pandas as pd

from ctlib.energy import pv, pvchain, wind
from ctlib.energy.weather import DAYS_PER_MONTH, HOURS_PER_YEAR, Weather, calendar
from ctlib.errors import DataFileError, ParameterError
from ctlib.validation import check_in_range, check_positive

__all__ = [
    "DECOMPOSITION_STEPS",
    "PVWATTS_AGREEMENT_TOL",
    "SITE_STATEMENTS",
    "TMY_FILES",
    "Config",
    "Result",
    "TypicalYear",
    "pvwatts_ac_w",
    "read_pvlib_tmy",
    "run",
    "site_by_model",
    "site_changes",
    "site_conclusions",
    "site_results",
    "site_side_by_side",
    "windpowerlib_energy_kwh",
]

#: The typical-year files shipped in pvlib's ``data`` folder: label -> (file, format).
TMY_FILES = {
    "Greensboro_NC": ("723170TYA.CSV", "tmy3"),
    "SandPoint_AK": ("703165TY.csv", "tmy3"),
    "Miami_FL": ("12839.tm2", "tmy2"),
}
#: Stated agreement of our chain with PVWatts v8 on the annual AC energy [-]. Budget of the
#: known model differences: PVWatts' cover-loss curve passes about 1.5 % more of the beam and
#: 2 % more of the diffuse light than pvlib's physical model with Marion's integral (about
#: −1.5 % together); SAPM runs the cells 2–4 K warmer than PVWatts' thermal model (about
#: −1 %); γ 0.40 against PVWatts' 0.37 %/K (about −0.1 %).
PVWATTS_AGREEMENT_TOL = 0.03
#: The one-effect-at-a-time steps: label -> pv_chain switches (all others the paper's).
DECOMPOSITION_STEPS = {
    "cell temperature": {"temperature_model": "sapm"},
    "angle of incidence": {"aoi_model": "physical"},
    "inverter": {"inverter_model": "pvwatts"},
}
_PAPER_SWITCHES = {"temperature_model": "paper", "aoi_model": None, "inverter_model": "paper"}
_G_REF_W_M2 = 1000.0


@dataclass(frozen=True)
class TypicalYear:
    """One typical-year file, read for the comparison.

    Attributes
    ----------
    label : str
        Site label (``TMY_FILES`` key).
    weather : Weather
        The 8 760 hours (row k is the k-th hour of the year, local standard time).
    pressure_pa : ndarray
        Station pressure [Pa].
    lat_deg, lon_deg, tz_h, elevation_m : float
        Location, UTC offset of the file's clock [h] and elevation [m].
    geometry : pvchain.SolarGeometry
        Sun position at mid-hour (pvlib SPA).
    """

    label: str
    weather: Weather
    pressure_pa: np.ndarray
    lat_deg: float
    lon_deg: float
    tz_h: float
    elevation_m: float
    geometry: pvchain.SolarGeometry = field(repr=False)


def _pvlib_data_file(name: str) -> Path:
    import pvlib

    path = Path(pvlib.__file__).parent / "data" / name
    if not path.exists():
        raise DataFileError(f"{path}: typical-year file not found in the installed pvlib")
    return path


@cache
def read_pvlib_tmy(label: str) -> TypicalYear:
    """Read one of pvlib's shipped typical-year files (``TMY_FILES``), cached.

    TMY3 through ``pvlib.iotools.read_tmy3``, TMY2 through ``read_tmy2`` (its temperature and
    wind come in tenths of a unit and are converted). Both formats hold hour-ending
    averages in local standard time, so row k covers [k, k + 1) h from 1 January 00:00; the
    sun is placed at mid-hour.

    Raises
    ------
    ParameterError
        If ``label`` is not a key of ``TMY_FILES``.
    DataFileError
        If the file is missing or not one full hourly year.
    """
    from pvlib import iotools

    if label not in TMY_FILES:
        raise ParameterError(f"label: got {label!r}; allowed {tuple(TMY_FILES)}")
    name, fmt = TMY_FILES[label]
    path = _pvlib_data_file(name)
    if fmt == "tmy3":
        df, meta = iotools.read_tmy3(str(path), map_variables=True)
        cols = {k: df[k] for k in ("ghi", "dni", "dhi", "temp_air", "wind_speed")}
        pressure_pa = df["pressure"].to_numpy(dtype=float) * 100.0
    else:
        df, meta = iotools.read_tmy2(str(path))
        cols = {
            "ghi": df["GHI"],
            "dni": df["DNI"],
            "dhi": df["DHI"],
            "temp_air": df["DryBulb"] / 10.0,
            "wind_speed": df["Wspd"] / 10.0,
        }
        pressure_pa = df["Pressure"].to_numpy(dtype=float) * 100.0
    if len(df) != HOURS_PER_YEAR:
        raise DataFileError(f"{path}: expected {HOURS_PER_YEAR} hourly rows, got {len(df)}")
    values = {k: v.to_numpy(dtype=float) for k, v in cols.items()}
    for k, v in values.items():
        if not np.all(np.isfinite(v)):
            raise DataFileError(f"{path}: column {k} has missing values")
    day, hour, month = calendar()
    wx = Weather(
        label,
        values["ghi"],
        values["dhi"],
        values["dni"],
        values["wind_speed"],
        values["temp_air"],
        day,
        hour,
        month,
        source=str(path),
    )
    lat, lon = float(meta["latitude"]), float(meta["longitude"])
    tz_h, alt = float(meta["TZ"]), float(meta["altitude"])
    tz = _dt.timezone(_dt.timedelta(hours=tz_h))
    times = pd.date_range("2001-01-01 00:30", periods=HOURS_PER_YEAR, freq="h", tz=tz)
    geom = pvchain.geometry_from_times(times, lat, lon, alt)
    return TypicalYear(label, wx, pressure_pa, lat, lon, tz_h, alt, geom)


def pvwatts_ac_w(
    ty: TypicalYear,
    capacity_kw: float = 3.0,
    *,
    tilt_deg: float = 0.0,
    losses_pct: float = 100.0 * (1.0 - pv.SOILING_FACTOR),
    inverter_eff_pct: float = 100.0 * pv.INVERTER_EFF,
    dc_ac_ratio: float = pvchain.DC_AC_RATIO,
) -> dict[str, np.ndarray]:
    """Run NREL PVWatts v8 (``PySAM.Pvwattsv8``) on a typical year.

    The weather goes in as ``solar_resource_data`` (the same arrays the other models see),
    with the sun at mid-hour (minute 30). Fixed open rack, standard module, azimuth 180°.

    Returns
    -------
    dict
        Hourly ``ac_w``, ``dc_w``, ``poa_w_m2``, ``tcell_c`` and ``aoi_deg`` (PVWatts outputs).
    """
    import PySAM.Pvwattsv8 as pvwatts

    check_positive("capacity_kw", capacity_kw, "kW")
    check_in_range("tilt_deg", tilt_deg, 0.0, 90.0)
    check_in_range("losses_pct", losses_pct, 0.0, 99.0)
    check_in_range("inverter_eff_pct", inverter_eff_pct, 90.0, 99.5)  # PVWatts' own range
    check_in_range("dc_ac_ratio", dc_ac_ratio, 0.5, 3.0)
    w = ty.weather
    t = pd.date_range("2001-01-01 00:00", periods=HOURS_PER_YEAR, freq="h")
    model = pvwatts.new()
    model.SolarResource.solar_resource_data = {
        "lat": ty.lat_deg,
        "lon": ty.lon_deg,
        "tz": ty.tz_h,
        "elev": ty.elevation_m,
        "year": [2001] * HOURS_PER_YEAR,
        "month": t.month.tolist(),
        "day": t.day.tolist(),
        "hour": t.hour.tolist(),
        "minute": [30] * HOURS_PER_YEAR,
        "dn": w.dni_w_m2.tolist(),
        "df": w.dhi_w_m2.tolist(),
        "gh": w.ghi_w_m2.tolist(),
        "tdry": w.temp_air_c.tolist(),
        "wspd": w.wind_m_s.tolist(),
    }
    sd = model.SystemDesign
    sd.system_capacity = float(capacity_kw)
    sd.dc_ac_ratio = float(dc_ac_ratio)
    sd.inv_eff = float(inverter_eff_pct)
    sd.losses = float(losses_pct)
    sd.array_type = 0  # fixed, open rack
    sd.tilt = float(tilt_deg)
    sd.azimuth = 180.0
    sd.module_type = 0  # standard
    sd.gcr = 0.4
    model.execute()
    out = model.Outputs.export()  # copy while the model is alive
    return {
        "ac_w": np.asarray(out["ac"], dtype=float),
        "dc_w": np.asarray(out["dc"], dtype=float),
        "poa_w_m2": np.asarray(out["poa"], dtype=float),
        "tcell_c": np.asarray(out["tcell"], dtype=float),
        "aoi_deg": np.asarray(out["aoi"], dtype=float),
    }


def windpowerlib_energy_kwh(
    ty: TypicalYear, hub_height_m: float = 10.0, roughness_m: float = 0.1
) -> dict[str, float]:
    """Annual energy of the paper's turbine by ``windpowerlib`` [kWh/yr].

    ``"power_curve"``: the turbine's curve ``min(½ρAv³C_p, P_r)`` sampled every 0.05 m/s,
    wind at the file's 10 m (no density correction) — the same model, an independent
    implementation. ``"density"``: the power-coefficient model ``½ ρ A v³ c_p(v)`` with
    ``c_p(v) = min(C_p, P_r / (½ ρ₀ A v³))`` and ρ from the file's pressure and temperature
    (barometric), at 10 m. ``"hub"``: the same at ``hub_height_m`` with the logarithmic profile
    ``v_h = v_10 ln(h/z₀) / ln(10/z₀)``.
    """
    from windpowerlib import ModelChain, WindTurbine

    h = float(check_in_range("hub_height_m", hub_height_m, 1.0, 200.0))
    z0 = float(check_in_range("roughness_m", roughness_m, 1e-4, 2.0))
    if z0 >= h:
        raise ParameterError(f"roughness_m: got {z0}; must be below hub_height_m = {h}")
    w = ty.weather
    idx = pd.date_range("2001-01-01", periods=HOURS_PER_YEAR, freq="h")
    cols = pd.MultiIndex.from_tuples(
        [("wind_speed", 10), ("temperature", 2), ("pressure", 0), ("roughness_length", 0)],
        names=["variable_name", "height"],
    )
    data = np.column_stack(
        [w.wind_m_s, w.temp_air_c + 273.15, ty.pressure_pa, np.full(HOURS_PER_YEAR, z0)]
    )
    frame = pd.DataFrame(data, index=idx, columns=cols)
    v = np.arange(0.0, 30.0 + 1e-9, 0.05)
    curve = pd.DataFrame({"wind_speed": v, "value": wind.wind_power_w(v)})
    inside = (v >= wind.CUT_IN_M_S) & (v <= wind.CUT_OUT_M_S)
    p_free = 0.5 * wind.AIR_DENSITY_KG_M3 * wind.SWEPT_AREA_M2 * np.maximum(v, 1e-9) ** 3
    cp = np.where(inside, np.minimum(wind.POWER_COEFF, wind.RATED_POWER_W / p_free), 0.0)
    cp_curve = pd.DataFrame({"wind_speed": v, "value": cp})
    diameter_m = float(np.sqrt(4.0 * wind.SWEPT_AREA_M2 / np.pi))  # same swept area
    out = {}
    for key, height, kind in (
        ("power_curve", 10.0, "power_curve"),
        ("density", 10.0, "power_coefficient_curve"),
        ("hub", h, "power_coefficient_curve"),
    ):
        turbine = WindTurbine(
            hub_height=height,
            power_curve=curve if kind == "power_curve" else None,
            power_coefficient_curve=cp_curve if kind != "power_curve" else None,
            rotor_diameter=diameter_m if kind != "power_curve" else None,
        )
        chain = ModelChain(
            turbine,
            wind_speed_model="logarithmic",
            density_model="barometric",
            power_output_model=kind,
            density_correction=False,
        ).run_model(frame)
        out[key] = float(np.asarray(chain.power_output, dtype=float).sum() / 1e3)
    return out


@dataclass(frozen=True)
class Config:
    """Inputs of the validation.

    Attributes
    ----------
    files : tuple of str
        ``TMY_FILES`` labels to run.
    capacity_kw : float
        DC rating of the array [kW]; the area is ``capacity / (1000 W/m² · η₂₅)`` (3 kW = 15 m²).
    temperature_model : str
        Cell-temperature model of the chain (``"sapm"`` or ``"faiman"``).
    hub_height_m, roughness_m : float
        Rotor height [m] and roughness length [m] of the wind-profile case.
    """

    files: tuple[str, ...] = tuple(TMY_FILES)
    capacity_kw: float = 3.0
    temperature_model: str = "sapm"
    hub_height_m: float = 3.0
    roughness_m: float = 0.1

    def __post_init__(self) -> None:
        """Validate the fields (ParameterError naming the field, the value and the range)."""
        if not self.files:
            raise ParameterError("files: need at least one typical-year label")
        for label in self.files:
            if label not in TMY_FILES:
                raise ParameterError(f"files: got {label!r}; allowed {tuple(TMY_FILES)}")
        check_in_range("capacity_kw", self.capacity_kw, 0.0, 1e4, lower_inclusive=False)
        if self.temperature_model not in ("sapm", "faiman"):
            raise ParameterError(
                f"temperature_model: got {self.temperature_model!r}; allowed ('sapm', 'faiman')"
            )
        check_in_range("hub_height_m", self.hub_height_m, 1.0, 200.0)
        check_in_range("roughness_m", self.roughness_m, 1e-4, 2.0)

    @property
    def area_m2(self) -> float:
        """Array area [m²] at the paper's module efficiency."""
        return 1e3 * self.capacity_kw / (_G_REF_W_M2 * pv.MODULE_EFF)


@dataclass(frozen=True)
class Result:
    """Outcome of ``run``.

    Attributes
    ----------
    config : Config
    annual : DataFrame
        Per file: GHI [kWh/m²/yr], annual AC energy of each model [kWh/yr], their ratios,
        irradiance-weighted cell-temperature rise [K] of each model.
    monthly : DataFrame
        Per file and month: AC energy of each model [kWh] and the ratios to PVWatts.
    decomposition : DataFrame
        Per file: change of the paper's annual energy [%] when one effect at a time is
        switched to the chain's, the chain's total change and the interaction remainder.
    wind : DataFrame
        Per file: annual turbine energy [kWh/yr], ours and windpowerlib's three cases.
    """

    config: Config
    annual: pd.DataFrame
    monthly: pd.DataFrame
    decomposition: pd.DataFrame
    wind: pd.DataFrame

    def frame(self) -> pd.DataFrame:
        """The annual table (one row per file)."""
        return self.annual.copy()

    def summary(self) -> dict[str, float]:
        """Headline numbers, units in the keys."""
        a, d, wd = self.annual, self.decomposition, self.wind
        out: dict[str, float] = {
            "max_abs_pvlib_vs_pvwatts_pct": float(100 * (a["pvlib/pvwatts"] - 1).abs().max()),
            "max_abs_paper_vs_pvwatts_pct": float(100 * (a["paper/pvwatts"] - 1).abs().max()),
        }
        for label in a.index:
            out[f"paper_{label}_kwh"] = float(a.loc[label, "paper_kwh"])
            out[f"pvwatts_{label}_kwh"] = float(a.loc[label, "pvwatts_kwh"])
            out[f"pvlib_{label}_kwh"] = float(a.loc[label, "pvlib_kwh"])
            out[f"pvwatts_cell_rise_{label}_k"] = float(a.loc[label, "pvwatts_cell_rise_k"])
            for step in d.columns:
                key = "_".join(step.replace("(", "").replace(")", "").split())
                out[f"effect_{key}_{label}_pct"] = float(d.loc[label, step])
            out[f"wind_ours_{label}_kwh"] = float(wd.loc[label, "ours_kwh"])
            out[f"wind_windpowerlib_{label}_kwh"] = float(wd.loc[label, "windpowerlib_curve_kwh"])
        return out

    def ranges(self) -> dict[str, float]:
        """Spread over the files of the quantities the chapter quotes (glue-ready).

        Keys: ``{paper,pvlib}_vs_pvwatts_{lo,hi}_pct`` (annual ratio − 1), the
        irradiance-weighted cell rise ``rise_{pvwatts,pvlib}_{lo,hi}_k``, the decomposition
        ``{temp,aoi,inverter,chain}_{lo,hi}_pct`` (AOI and inverter as losses, positive) and
        ``interaction_max_pct``, the largest monthly gap of the chain to PVWatts
        ``monthly_pvlib_max_pct``, and for the turbine the largest gap of windpowerlib's curve
        ``wind_curve_max_pct`` and the rotor-height loss ``hub_loss_{lo,hi}_pct``.
        """
        a, d, wd, m = self.annual, self.decomposition, self.wind, self.monthly
        out: dict[str, float] = {}

        def spread(key: str, values: pd.Series) -> None:
            out[f"{key}_lo"], out[f"{key}_hi"] = float(values.min()), float(values.max())

        spread("paper_vs_pvwatts_pct", 100 * (a["paper/pvwatts"] - 1))
        spread("pvlib_vs_pvwatts_pct", 100 * (a["pvlib/pvwatts"] - 1))
        spread("rise_pvwatts_k", a["pvwatts_cell_rise_k"])
        spread("rise_pvlib_k", a["pvlib_cell_rise_k"])
        spread("temp_pct", d["cell temperature"])
        spread("aoi_pct", -d["angle of incidence"])
        spread("inverter_pct", -d["inverter"])
        spread("chain_pct", d["all (chain)"])
        out["interaction_max_pct"] = float(d["interaction"].abs().max())
        out["monthly_pvlib_max_pct"] = float((100 * (m["pvlib/pvwatts"] - 1)).abs().max())
        curve = wd["windpowerlib_curve_kwh"] / wd["ours_kwh"]
        out["wind_curve_max_pct"] = float((100 * (curve - 1)).abs().max())
        spread(
            "hub_loss_pct", 100 * (1 - wd["windpowerlib_hub_kwh"] / wd["windpowerlib_density_kwh"])
        )
        return out


def _weighted_rise_k(t_cell: np.ndarray, t_air: np.ndarray, g: np.ndarray) -> float:
    return float(np.average(t_cell - t_air, weights=np.maximum(g, 0.0)))


def run(config: Config | None = None) -> Result:
    """Run the three models on the typical-year files of ``config`` (defaults: all three).

    Annual and monthly AC energy of the paper model, PVWatts v8 and the chain, the
    one-effect-at-a-time decomposition (each effect's change in % of the paper's energy;
    the remainder is the interaction) and the turbine against windpowerlib.
    """
    cfg = Config() if config is None else config
    area = cfg.area_m2
    month_index = np.repeat(np.arange(1, 13), np.array(DAYS_PER_MONTH) * 24)
    annual_rows, monthly_rows, decomp_rows, wind_rows = [], [], [], []
    for label in cfg.files:  # three files, each a vectorised year
        ty = read_pvlib_tmy(label)
        w, geom = ty.weather, ty.geometry
        paper_w = pv.pv_power_w(w.ghi_w_m2, w.temp_air_c, area)
        chain = pvchain.pv_chain(w, geom, temperature_model=cfg.temperature_model)
        chain_w = chain.ac_w_per_m2 * area
        pvw = pvwatts_ac_w(ty, cfg.capacity_kw)
        e = {"paper": paper_w.sum() / 1e3, "pvwatts": pvw["ac_w"].sum() / 1e3}
        e["pvlib"] = chain_w.sum() / 1e3
        annual_rows.append(
            {
                "file": label,
                "ghi_kwh_m2": w.annual_ghi_kwh_m2,
                "paper_kwh": e["paper"],
                "pvwatts_kwh": e["pvwatts"],
                "pvlib_kwh": e["pvlib"],
                "paper/pvwatts": e["paper"] / e["pvwatts"],
                "pvlib/pvwatts": e["pvlib"] / e["pvwatts"],
                "paper/pvlib": e["paper"] / e["pvlib"],
                "paper_cell_rise_k": pv.CELL_OFFSET_K,
                "pvlib_cell_rise_k": _weighted_rise_k(chain.temp_cell_c, w.temp_air_c, chain.poa_w_m2),
                "pvwatts_cell_rise_k": _weighted_rise_k(pvw["tcell_c"], w.temp_air_c, pvw["poa_w_m2"]),
            }
        )  # fmt: skip
        for m in range(1, 13):
            sel = month_index == m
            mp, mw, mc = (
                paper_w[sel].sum() / 1e3,
                pvw["ac_w"][sel].sum() / 1e3,
                chain_w[sel].sum() / 1e3,
            )
            monthly_rows.append(
                {"file": label, "month": m, "paper_kwh": mp, "pvwatts_kwh": mw, "pvlib_kwh": mc,
                 "paper/pvwatts": mp / mw, "pvlib/pvwatts": mc / mw}
            )  # fmt: skip
        row = {"file": label}
        base = e["paper"]
        for step, switch in DECOMPOSITION_STEPS.items():
            sw = {**_PAPER_SWITCHES, **switch}
            if step == "cell temperature":
                sw["temperature_model"] = cfg.temperature_model
            e_step = pvchain.pv_chain(w, geom, **sw).ac_w_per_m2.sum() * area / 1e3
            row[step] = 100.0 * (e_step / base - 1.0)
        row["all (chain)"] = 100.0 * (e["pvlib"] / base - 1.0)
        row["interaction"] = row["all (chain)"] - sum(row[s] for s in DECOMPOSITION_STEPS)
        decomp_rows.append(row)
        wpl = windpowerlib_energy_kwh(ty, cfg.hub_height_m, cfg.roughness_m)
        wind_rows.append(
            {
                "file": label,
                "mean_wind_m_s": float(w.wind_m_s.mean()),
                "ours_kwh": float(wind.wind_power_w(w.wind_m_s).sum() / 1e3),
                "windpowerlib_curve_kwh": wpl["power_curve"],
                "windpowerlib_density_kwh": wpl["density"],
                "windpowerlib_hub_kwh": wpl["hub"],
            }
        )
    return Result(
        cfg,
        pd.DataFrame(annual_rows).set_index("file"),
        pd.DataFrame(monthly_rows).set_index(["file", "month"]),
        pd.DataFrame(decomp_rows).set_index("file"),
        pd.DataFrame(wind_rows).set_index("file"),
    )


def site_results(pv_model: str = "paper", sites: tuple[str, ...] | None = None) -> pd.DataFrame:
    """The paper's six-site energy readouts under one PV model.

    Per site: annual PV + wind harvest at the reference hardware [kWh/yr], grid hours at
    15 m² and 9 kWh [h/yr], P10/P50/P90 of the daily decares on harvest alone [dec/day],
    the minimum grid hours over the 10 × 10 PV × battery sweep [h/yr], the smallest swept PV
    area with a zero-grid-hour cell [m²] (NaN where no cell reaches zero), the grid hours of
    the brightest week [h] and the harvest coefficient α [-] (all from
    ``ctlib.energy.analysis`` with ``pv_model``).
    """
    from ctlib.energy import analysis
    from ctlib.energy.sites import site_ids
    from ctlib.energy.weather import site_weather

    pv.check_pv_model(pv_model)
    ids = tuple(site_ids() if sites is None else sites)
    wx = [site_weather(s) for s in ids]
    a_ref, b_ref = analysis.REFERENCE_PV_AREA_M2, analysis.REFERENCE_BATTERY_WH
    sweep = analysis.grid_hours_sweep(wx, pv_model=pv_model)
    fit = analysis.harvest_alpha(ids, a_ref, pv_model=pv_model)
    rows = []
    for k, (s, w) in enumerate(zip(ids, wx, strict=True)):  # six sites
        pcts = analysis.percentiles(analysis.daily_decares(w, a_ref, pv_model=pv_model))
        zero = (sweep[k] == 0).any(axis=0)  # over batteries, per area
        week, _ = analysis.simulate_window(
            w, analysis.brightest_window(w), 7, a_ref, b_ref, pv_model=pv_model
        )
        rows.append(
            {
                "site": s,
                "harvest_kwh": float(analysis.harvest_w(w, a_ref, pv_model).sum() / 1e3),
                "grid_hours_ref_h": int(
                    analysis.simulate_year(w, a_ref, b_ref, pv_model=pv_model).grid_hours
                ),
                "p10_dec_per_day": float(pcts[0]),
                "p50_dec_per_day": float(pcts[1]),
                "p90_dec_per_day": float(pcts[2]),
                "min_grid_hours_h": int(sweep[k].min()),
                "area_zero_m2": float(analysis.SWEEP_AREAS_M2[zero].min())
                if zero.any()
                else np.nan,
                "best_week_grid_hours_h": int(week.grid_hours),
                "alpha": fit.per_site[s],
            }
        )
    frame = pd.DataFrame(rows).set_index("site")
    frame.attrs["alpha_median"] = fit.alpha
    return frame


def site_changes(paper: pd.DataFrame, chain: pd.DataFrame) -> dict[str, float]:
    """What the chain changes in the six-site readouts (two ``site_results`` frames).

    Keys: ``harvest_loss_{lo,hi}_pct`` (annual harvest, positive = less), ``grid_rise_{lo,hi}_pct``
    (grid hours at the reference), ``sweep_rise_{lo,hi}_h`` (minimum over the sweep),
    ``p50_drop_max`` and ``p10_drop_max`` [dec/day], ``alpha_{paper,pvlib}`` and
    ``alpha_change_pct``, ``area_zero_{paper,pvlib}_m2``.
    """
    if list(paper.index) != list(chain.index):
        raise ParameterError("chain: the two site_results frames must cover the same sites")
    loss = 100 * (1 - chain["harvest_kwh"] / paper["harvest_kwh"])
    rise = 100 * (chain["grid_hours_ref_h"] / paper["grid_hours_ref_h"] - 1)
    sweep = chain["min_grid_hours_h"] - paper["min_grid_hours_h"]
    a_p, a_c = paper.attrs["alpha_median"], chain.attrs["alpha_median"]
    return {
        "harvest_loss_lo_pct": float(loss.min()),
        "harvest_loss_hi_pct": float(loss.max()),
        "grid_rise_lo_pct": float(rise.min()),
        "grid_rise_hi_pct": float(rise.max()),
        "sweep_rise_lo_h": float(sweep.min()),
        "sweep_rise_hi_h": float(sweep.max()),
        "p50_drop_max": float((paper["p50_dec_per_day"] - chain["p50_dec_per_day"]).max()),
        "p10_drop_max": float((paper["p10_dec_per_day"] - chain["p10_dec_per_day"]).max()),
        "alpha_paper": float(a_p),
        "alpha_pvlib": float(a_c),
        "alpha_change_pct": float(100 * (a_c / a_p - 1)),
        "area_zero_paper_m2": float(paper["area_zero_m2"].min()),
        "area_zero_pvlib_m2": float(chain["area_zero_m2"].min()),
    }


#: The paper's site statements checked under each PV model (spec D-26 and the energy chapter).
SITE_STATEMENTS = {
    "no site runs without the grid at 15 m² and 9 kWh": lambda f: bool(
        (f["grid_hours_ref_h"] > 0).all()
    ),
    "the brightest week needs no grid hour at any site": lambda f: bool(
        (f["best_week_grid_hours_h"] == 0).all()
    ),
    "only Ludhiana and São Paulo reach zero grid hours in the sweep": lambda f: (
        set(f.index[f["min_grid_hours_h"] == 0]) == {"Ludhiana_IN", "SaoPaulo_BR"}
    ),
    "Beauce keeps several hundred grid hours whatever the hardware": lambda f: bool(
        f.loc["Beauce_FR", "min_grid_hours_h"] >= 300
    ),
    "the ranking of the sites by grid hours at the reference": lambda f: list(
        f["grid_hours_ref_h"].sort_values().index
    ),
}


def site_conclusions(results: dict[str, pd.DataFrame]) -> pd.DataFrame:
    """Which of the paper's site statements hold under each PV model.

    ``results`` maps a model name to its ``site_results`` frame (all six sites). Each
    statement of ``SITE_STATEMENTS`` is evaluated per model; the table says ``"holds"`` or
    ``"fails"``, and for the ranking whether it equals the paper model's (``"same"`` /
    ``"changes"``). The attribute ``n_hold`` counts the statements that hold under all models.
    """
    if "paper" not in results:
        raise ParameterError(f"results: need the 'paper' model; got {sorted(results)}")
    table, n_hold = {}, 0
    ranking = "the ranking of the sites by grid hours at the reference"
    for text, test in SITE_STATEMENTS.items():
        values = {m: test(f) for m, f in results.items()}
        if text == ranking:
            base = values["paper"]
            row = {m: "same" if v == base else "changes" for m, v in values.items()}
            row["paper"] = "reference"
        else:
            row = {m: "holds" if v else "fails" for m, v in values.items()}
            n_hold += all(values.values())
        table[text] = row
    frame = pd.DataFrame.from_dict(table, orient="index")
    frame.index.name = "the paper's statement"
    frame.attrs["n_hold"] = n_hold
    frame.attrs["n_statements"] = len(SITE_STATEMENTS) - 1
    frame.attrs["ranking_same"] = all(v in ("same", "reference") for v in frame.loc[ranking])
    return frame


#: Readouts of ``site_results`` shown side by side, with their table headings.
SIDE_BY_SIDE_COLUMNS = {
    "grid_hours_ref_h": "grid h at 15 m², 9 kWh",
    "min_grid_hours_h": "min grid h over sweep",
    "p10_dec_per_day": "P10 [dec/day]",
    "p50_dec_per_day": "P50 [dec/day]",
    "p90_dec_per_day": "P90 [dec/day]",
    "alpha": "α [-]",
}


#: Column headings of :func:`site_by_model` (units in brackets).
SITE_BY_MODEL_COLUMNS = {
    "grid_hours_ref_h": "grid hours, reference hardware [h/yr]",
    "min_grid_hours_h": "min grid hours over sweep [h/yr]",
    "p10_dec_per_day": "P10 [dec/day]",
    "p50_dec_per_day": "P50 [dec/day]",
    "p90_dec_per_day": "P90 [dec/day]",
    "alpha": "α [-]",
}


def site_by_model(results: dict[str, pd.DataFrame]) -> pd.DataFrame:
    """The six-site readouts of every PV model, one row per site and model.

    The same numbers as :func:`site_side_by_side`, but long instead of wide: six readout
    columns (:data:`SITE_BY_MODEL_COLUMNS`, units in the headings) rather than one per readout
    and model, so that the table fits the text width of the PDF at the normal table size.

    Parameters
    ----------
    results : dict of str to DataFrame
        Model name -> :func:`site_results` frame (sites as rows).

    Returns
    -------
    DataFrame
        Indexed by ``("site", "PV model")``, the models of a site in adjacent rows in the
        order of ``results``.
    """
    if not results:
        raise ParameterError("results: need at least one model's site_results")
    cols = SITE_BY_MODEL_COLUMNS
    long = pd.concat(
        {m: f[list(cols)].rename(columns=cols) for m, f in results.items()}, names=["PV model"]
    )
    long = long.swaplevel(0, 1)
    sites = list(dict.fromkeys(long.index.get_level_values(0)))
    order = pd.MultiIndex.from_product([sites, list(results)])
    long = long.reindex(order)
    long.index.names = ["site", "PV model"]
    return long


def site_side_by_side(results: dict[str, pd.DataFrame]) -> pd.DataFrame:
    """One table of the six-site readouts, each readout's models in adjacent columns.

    Columns ``"<heading> (<model>)"`` in the order of ``SIDE_BY_SIDE_COLUMNS``, then model.
    """
    if not results:
        raise ParameterError("results: need at least one model's site_results")
    cols = SIDE_BY_SIDE_COLUMNS
    wide = pd.concat({m: f[list(cols)].rename(columns=cols) for m, f in results.items()}, axis=1)
    wide = wide.swaplevel(axis=1)[list(cols.values())]
    wide.columns = [f"{c} ({m})" for c, m in wide.columns]
    return wide
