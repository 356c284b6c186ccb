"""Assessing one farm: its own weather file and its own fields, one verdict for the season.

:func:`assess` chains the models the chapters use, for one site and one farm:

1. **the site** from a typical-year file (EPW, PVGIS, TMY3, TMY2; :mod:`ctlib.energy.tmy`),
   with the name and coordinates of the file's header (:func:`read_site`);
2. **the hourly year** of the chosen hardware (``pv_area_m2``, ``battery_wh``) under the
   book's duty cycle (:func:`ctlib.energy.analysis.simulate_year`), the daily decares the
   harvest alone pays for, and the sizing sweep over PV area × battery
   (:func:`ctlib.energy.analysis.grid_hours_sweep`);
3. **the farm**: every field planned at its best orientation (:func:`ctlib.layout.farm_summary`),
   its rounds, Anchor setups and hours in both accountings of :func:`ctlib.layout.time_budget`;
4. **the season budget** (:func:`season_budget`, :func:`season_capacity`): the hours the
   fields need against the hours the season offers, and day by day the decares that time and
   the day's harvest both allow;
5. **economics, compaction and life-cycle CO₂** at the farm's own annual hectares
   (:mod:`ctlib.economics`, :mod:`ctlib.compaction`, :mod:`ctlib.lca`).

The season is ``days`` consecutive days (``op_days_per_year`` of the parameters, 170 at the
reference) of ``hours_per_day`` working hours (``op_window_h``, 10 h); it starts on a given
day or, by default, on the first day of the sunniest window of that length in the file
(:func:`ctlib.energy.analysis.brightest_window`), the most favourable placement. A season may
run over the new year when its start is given.

The verdict (:func:`verdict`) is "yes" when the decares that both time and the harvest allow
over the season's days reach the decares the farm needs; the binding constraint is the
smaller of the two season capacities taken alone. The feasibility flags of the screening
model (:data:`ctlib.screening.FLAGS`), evaluated at the farm's shape efficiency and at the
file's season-mean harvest (:func:`screening_harvest`), are reported beside it; a flag never
changes the verdict's numbers.

Time accounting: the default is ``"per_round"`` (each round across the span charged at the
screening model's speed and setup time); ``"paper"`` is the original study's coarser
accounting (decision D-12), which needs about a quarter of the hours.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Literal

import numpy as np
import pandas as pd
import shapely
from numpy.typing import NDArray
from shapely.geometry import LineString, MultiLineString

from ctlib import compaction, economics, fields_io, layout, lca, screening
from ctlib.constants import DECARES_PER_HA, WH_PER_KWH
from ctlib.energy import analysis, pvchain, tmy, wind
from ctlib.energy.battery import DispatchResult
from ctlib.energy.weather import Weather
from ctlib.errors import DataFileError, ParameterError
from ctlib.params import ReferenceParams
from ctlib.params import reference as reference_params
from ctlib.validation import as_scalar, check_in_range

__all__ = [
    "ACCOUNTINGS",
    "DEFAULT_ACCOUNTING",
    "Assessment",
    "Season",
    "SiteInfo",
    "assess",
    "darkest_window",
    "farm_params",
    "field_hours",
    "nogrid_sizing",
    "parameter_table",
    "read_site",
    "screening_harvest",
    "season_budget",
    "season_capacity",
    "season_window",
    "simulate_week",
    "strip_lines",
    "verdict",
    "verdict_text",
]

Accounting = Literal["per_round", "paper"]
#: Time accountings of :func:`ctlib.layout.time_budget`, the default first.
ACCOUNTINGS: tuple[str, ...] = ("per_round", "paper")
#: The accounting the assessment uses unless told otherwise.
DEFAULT_ACCOUNTING: Accounting = "per_round"
#: Days of the calendar of a typical year (29 February dropped). [d]
DAYS_PER_YEAR = 365
_FORMAT_NAMES = {
    "epw": "EnergyPlus weather file (EPW)",
    "pvgis_csv": "PVGIS typical meteorological year (CSV)",
    "pvgis_json": "PVGIS typical meteorological year (JSON)",
    "tmy3": "NSRDB typical meteorological year (TMY3)",
    "tmy2": "NSRDB typical meteorological year (TMY2)",
}


# ----------------------------------------------------------------------------------------------
# The site
# ----------------------------------------------------------------------------------------------


@dataclass(frozen=True)
class SiteInfo:
    """What a typical-year file says about its site (from :func:`read_site`)."""

    name: str
    """Station name of the header (city, state, country where given)."""
    lat_deg: float
    """Latitude, north positive. [deg]"""
    lon_deg: float
    """Longitude, east positive. [deg]"""
    elevation_m: float
    """Elevation above sea level (NaN-free: 0 when the header has none). [m]"""
    file_format: str
    """One of :data:`ctlib.energy.tmy.FORMATS`."""
    file_name: str
    """Base name of the file."""

    @property
    def format_label(self) -> str:
        """The format in words."""
        return _FORMAT_NAMES[self.file_format]


def _header_meta(path: Path, fmt: str) -> dict[str, Any]:
    """Name, latitude, longitude and elevation from the file's header, via ``pvlib.iotools``."""
    import io

    from pvlib import iotools

    raw = path.read_bytes()
    try:
        text = raw.decode("utf-8-sig")
    except UnicodeDecodeError:
        text = raw.decode("latin-1")
    if fmt == "epw":
        _, meta = iotools.read_epw(io.StringIO(text))
        parts = [meta.get("city"), meta.get("state-prov"), meta.get("country")]
        elevation = meta.get("altitude")
    elif fmt == "tmy3":
        _, meta = iotools.read_tmy3(io.StringIO(text), map_variables=True)
        parts = [meta.get("Name"), meta.get("State")]
        elevation = meta.get("altitude")
    elif fmt == "tmy2":
        _, meta = iotools.read_tmy2(str(path))
        parts = [meta.get("City"), meta.get("State")]
        elevation = meta.get("altitude")
    else:
        fmt_name = "csv" if fmt == "pvgis_csv" else "json"
        src = io.BytesIO(raw) if fmt == "pvgis_csv" else io.StringIO(text)
        _, meta = iotools.read_pvgis_tmy(src, pvgis_format=fmt_name, map_variables=True)
        inputs = meta["inputs"]
        meta = inputs.get("location", inputs)
        parts = []
        elevation = meta.get("elevation")
    words = [str(p).strip().strip("\"'").strip() for p in parts if p not in (None, "", "-")]
    return {
        "name": ", ".join(w for w in words if w and w.lower() != "nan"),
        "lat_deg": float(meta["latitude"]),
        "lon_deg": float(meta["longitude"]),
        "elevation_m": float(elevation) if elevation not in (None, "") else 0.0,
    }


def read_site(path: str | Path, fmt: str | None = None) -> tuple[Weather, SiteInfo]:
    """Read a typical-year file: the hourly year and what its header says of the site.

    Parameters
    ----------
    path : path
        EPW, PVGIS TMY (CSV or JSON), TMY3 or TMY2 file.
    fmt : str, optional
        Format, recognised from the content if omitted (see
        :func:`ctlib.energy.tmy.read_typical_year`).

    Returns
    -------
    weather : Weather
        8 760 hourly rows.
    site : SiteInfo
        Name, coordinates, elevation and format. A file whose header names no station is
        named after its coordinates.

    Raises
    ------
    ctlib.errors.DataFileError
        The one-line refusals of :func:`ctlib.energy.tmy.read_typical_year`.
    """
    path = Path(path)
    weather = tmy.read_typical_year(path, fmt=fmt)
    found = tmy.detect_format(path.read_bytes()[:4096].decode("latin-1"))
    if found is None:  # read_typical_year has accepted the file, so this cannot happen
        raise DataFileError(f"{path}: format not recognised")
    try:
        meta = _header_meta(path, found)
    except (ValueError, KeyError, TypeError, OSError) as exc:
        raise DataFileError(f"{path}: header not readable ({type(exc).__name__}: {exc})") from None
    name = meta["name"] or f"{meta['lat_deg']:.3f}°, {meta['lon_deg']:.3f}°"
    site = SiteInfo(
        name=name,
        lat_deg=meta["lat_deg"],
        lon_deg=meta["lon_deg"],
        elevation_m=meta["elevation_m"],
        file_format=found,
        file_name=path.name,
    )
    return weather, site


# ----------------------------------------------------------------------------------------------
# The season
# ----------------------------------------------------------------------------------------------


@dataclass(frozen=True)
class Season:
    """A working season: ``days`` consecutive days from ``start_day``, ``hours_per_day`` each."""

    start_day: int
    """First day of the season, 1…365 (day of the non-leap year)."""
    days: int
    """Length of the season. [d]"""
    hours_per_day: float
    """Working hours of a season day. [h/d]"""
    placed: str = "given"
    """``"given"`` or ``"brightest"`` (the sunniest window of the file)."""

    def __post_init__(self) -> None:
        """Validate the fields (ParameterError naming the field, the value and the range)."""
        if not isinstance(self.days, int | np.integer) or not 1 <= self.days <= DAYS_PER_YEAR:
            raise ParameterError(
                f"season days: got {self.days!r}; allowed a whole number of days 1…{DAYS_PER_YEAR}"
            )
        if not isinstance(self.start_day, int | np.integer) or not (
            1 <= self.start_day <= DAYS_PER_YEAR
        ):
            raise ParameterError(
                f"season start day: got {self.start_day!r}; allowed 1…{DAYS_PER_YEAR}"
            )
        check_in_range("hours_per_day", self.hours_per_day, 0.0, 24.0, lower_inclusive=False)

    @property
    def available_h(self) -> float:
        """Working hours of the whole season, days × hours per day [h]."""
        return float(self.days * self.hours_per_day)

    @property
    def end_day(self) -> int:
        """Last day of the season (wraps past 365 into the next year's days 1, 2, ...)."""
        return (self.start_day - 1 + self.days - 1) % DAYS_PER_YEAR + 1

    def mask(self) -> NDArray[np.bool_]:
        """365 flags: the days of the year inside the season."""
        offset = (np.arange(DAYS_PER_YEAR) - (self.start_day - 1)) % DAYS_PER_YEAR
        return offset < self.days


def season_window(
    weather: Weather,
    days: int,
    hours_per_day: float,
    start_day: int | None = None,
) -> Season:
    """The season of ``days`` days: from ``start_day``, else the file's sunniest window.

    The default placement is the first day of the ``days``-day window with the largest GHI
    sum, inside the calendar year (:func:`ctlib.energy.analysis.brightest_window`).

    Raises
    ------
    ParameterError
        ``days`` not a whole number in 1…365, ``start_day`` outside 1…365, ``hours_per_day``
        outside (0, 24].
    """
    if isinstance(days, float) and float(days).is_integer():
        days = int(days)
    Season(1, days, hours_per_day)  # validates days and hours before the window search
    if start_day is None:
        return Season(analysis.brightest_window(weather, days), days, hours_per_day, "brightest")
    return Season(start_day, days, hours_per_day, "given")


def darkest_window(weather: Weather, days: int = 7) -> int:
    """Start day (1…365) of the ``days``-day window with the smallest GHI sum.

    The counterpart of :func:`ctlib.energy.analysis.brightest_window` (same window rule: fully
    inside the calendar year, the first minimum).
    """
    if not 1 <= days <= DAYS_PER_YEAR:
        raise ParameterError(f"days: got {days!r}; allowed 1…{DAYS_PER_YEAR}")
    sums = np.convolve(weather.daily_ghi_wh_m2, np.ones(days), mode="valid")
    return int(np.argmin(sums)) + 1


def screening_harvest(
    weather: Weather, season: Season, params: ReferenceParams, pv_model: str = "paper"
) -> dict[str, float]:
    """Flat-harvest parameters of the screening model that reproduce the file's season mean.

    The screening model harvests ``p_PV A_PV h_sun + P_w h_wind`` a day. Over the season's
    days of the file this sets

    * ``solar_hours_h`` = mean daily PV energy per m² / ``pv_specific_w_m2`` (the file's
      equivalent full-power hours at the flat specific power), and
    * ``wind_power_w`` = mean daily wind energy / ``wind_hours_h``,

    so that :func:`ctlib.screening.evaluate` sees the file's harvest instead of the flat
    reference (6 h of sun, 100 W of wind for 12 h).

    Returns
    -------
    dict
        ``solar_hours_h`` [h/day] and ``wind_power_w`` [W], to pass to
        :meth:`ctlib.params.ReferenceParams.replace`.
    """
    mask = np.repeat(season.mask(), 24)
    pv_per_m2_w = np.asarray(pvchain.weather_pv_w(weather, 1.0, pv_model), dtype=float).reshape(-1)
    wind_w = np.asarray(wind.wind_power_w(weather.wind_m_s), dtype=float)
    pv_wh_per_m2_day = float(pv_per_m2_w[mask].sum()) / season.days
    wind_wh_day = float(wind_w[mask].sum()) / season.days
    specific = as_scalar("pv_specific_w_m2", params.pv_specific_w_m2)
    wind_hours = as_scalar("wind_hours_h", params.wind_hours_h)
    if specific <= 0 or wind_hours <= 0:
        raise ParameterError(
            "pv_specific_w_m2 and wind_hours_h: both must be > 0 to express a file's harvest "
            f"in screening hours (got {specific:g} W/m², {wind_hours:g} h/day)"
        )
    return {
        "solar_hours_h": min(pv_wh_per_m2_day / specific, 24.0),
        "wind_power_w": wind_wh_day / wind_hours,
    }


def farm_params(
    overrides: dict[str, Any] | None = None,
    season_days: int | None = None,
    hours_per_day: float | None = None,
) -> ReferenceParams:
    """The reference parameters with ``overrides``.

    The season's days and hours, when given, set ``op_days_per_year`` and ``op_window_h`` (so the
    screening model sees the same season).
    """
    p = reference_params(**dict(overrides or {}))
    season: dict[str, float] = {}
    if season_days is not None:
        season["op_days_per_year"] = season_days
    if hours_per_day is not None:
        season["op_window_h"] = hours_per_day
    return p.replace(**season) if season else p


def season_budget(hours_needed_h: float, season: Season) -> dict[str, float | bool]:
    """Hours the fields need against the hours the season offers.

    Returns
    -------
    dict
        ``needed_h``, ``available_h`` (days × hours per day), ``margin_h`` (available less
        needed) [h], ``use_frac`` (needed / available) [-] and ``fits`` (needed ≤ available).
    """
    needed = as_scalar("hours_needed_h", check_in_range("hours_needed_h", hours_needed_h, 0.0))
    available = season.available_h
    return {
        "needed_h": needed,
        "available_h": available,
        "margin_h": available - needed,
        "use_frac": needed / available,
        "fits": bool(needed <= available),
    }


def season_capacity(
    daily_energy_dec: NDArray[np.float64],
    time_dec_per_day: float,
    season: Season,
) -> dict[str, float | int]:
    """Decares the season allows, day by day the smaller of time and the day's harvest.

    ``capacity = Σ_season days min(time_dec_per_day, daily_energy_dec[d])``; time alone
    allows ``time_dec_per_day × days``, the harvest alone ``Σ_season daily_energy_dec``.

    Parameters
    ----------
    daily_energy_dec : ndarray, 365 values
        Decares the day's harvest pays for (:func:`ctlib.energy.analysis.daily_decares`).
        [dec/day]
    time_dec_per_day : float
        Decares a season day's working hours allow at the farm's hours per decare. [dec/day]
    season : Season

    Returns
    -------
    dict
        ``combined_dec``, ``time_dec``, ``energy_dec`` [dec] and ``n_energy_bound_days``
        (season days on which the harvest, not the time, limits the work).
    """
    daily = np.asarray(daily_energy_dec, dtype=float)
    if daily.shape != (DAYS_PER_YEAR,):
        raise ParameterError(
            f"daily_energy_dec: expected {DAYS_PER_YEAR} values, got shape {daily.shape}"
        )
    rate = as_scalar(
        "time_dec_per_day", check_in_range("time_dec_per_day", time_dec_per_day, 0.0, None)
    )
    in_season = daily[season.mask()]
    return {
        "combined_dec": float(np.minimum(in_season, rate).sum()),
        "time_dec": rate * season.days,
        "energy_dec": float(in_season.sum()),
        "n_energy_bound_days": int(np.count_nonzero(in_season < rate)),
    }


def verdict(needed_dec: float, capacity: dict[str, float | int]) -> dict[str, Any]:
    """Whether the season covers the farm's work off grid, and what binds.

    Returns
    -------
    dict
        ``offgrid_feasible`` (the combined capacity reaches ``needed_dec``),
        ``binding_constraint`` (``"time"`` or ``"energy"``: the smaller capacity alone) and
        ``capacity_to_need_ratio`` (combined capacity / need) [-].
    """
    need = as_scalar("needed_dec", check_in_range("needed_dec", needed_dec, 0.0, None))
    combined = float(capacity["combined_dec"])
    binding = "time" if capacity["time_dec"] <= capacity["energy_dec"] else "energy"
    return {
        "offgrid_feasible": bool(combined >= need),
        "binding_constraint": binding,
        "capacity_to_need_ratio": combined / need if need > 0 else float("inf"),
    }


def verdict_text(s: dict[str, Any]) -> str:
    """The verdict of a :meth:`Assessment.summary` in one or two sentences (numbers from it)."""
    head = (
        f"the {s['needed_dec']:,.0f} decares of this season's work need {s['needed_h']:,.0f} h "
        f"({s['accounting'].replace('_', '-')} accounting) of the {s['available_h']:,.0f} working "
        f"hours of {s['n_season_days']} season days"
    )
    limits = (
        f"time and the day's harvest together allow {s['combined_capacity_dec']:,.0f} decares "
        f"({s['capacity_to_need_ratio']:.2g} times the work); the harvest is the tighter limit "
        f"on {s['n_energy_bound_days']} of the {s['n_season_days']} days"
    )
    if s["offgrid_feasible"]:
        return f"Yes: {head}, and {limits}. The binding constraint is {s['binding_constraint']}."
    if not s["season_fits"]:
        return (
            f"No: {head}; the season is too short by {-s['margin_h']:,.0f} h. The binding "
            f"constraint is {s['binding_constraint']}."
        )
    return (
        f"No: {head}, but {limits}, so {s['grid_kwh_per_yr']:,.0f} kWh would have to come from "
        f"the grid. The binding constraint is {s['binding_constraint']}."
    )


# ----------------------------------------------------------------------------------------------
# The farm
# ----------------------------------------------------------------------------------------------


def field_hours(
    per_field: pd.DataFrame, params: ReferenceParams, accounting: Accounting
) -> NDArray[np.float64]:
    """Operating plus setup hours of each field in one accounting (no road travel) [h].

    Each field is budgeted alone with :func:`ctlib.layout.time_budget` (``tour_m = 0``), so
    the farm's total is the sum over the fields plus the road tour.
    """
    if accounting not in ACCOUNTINGS:
        raise ParameterError(f"accounting: got {accounting!r}; allowed {ACCOUNTINGS}")
    hours = []
    for _, row in per_field.iterrows():  # a farm's handful of fields
        b = layout.time_budget(
            row["area_ha"] * 1e4,
            row["eta"],
            row["pieces"],
            row["rounds"],
            0.0,
            mode=accounting,
            params=params,
        )
        hours.append(b["operating_h"] + b["setup_h"])
    return np.asarray(hours, dtype=float)


def strip_lines(plan: layout.StripPlan, polygon: object) -> MultiLineString:
    """The worked strips of a plan, one line per round across the band, clipped to the field.

    Each piece of ``plan`` is cut, in the sweep frame, by lines across its band every
    ``strip_width_m`` (the first half a strip in); the lines are rotated back into the field's
    frame (for drawing the rounds on the farm map).
    """
    if not plan.n_pieces:
        return MultiLineString()
    geom = shapely.make_valid(polygon) if not shapely.is_valid(polygon) else polygon
    origin = shapely.centroid(geom)
    turn = shapely.affinity.rotate
    lines = []
    for piece in plan.pieces:  # one Anchor placement each: tens per farm
        flat = turn(piece, -plan.angle_deg, origin=origin)
        x0, y0, x1, y1 = flat.bounds
        xs = np.arange(x0 + plan.strip_width_m / 2, x1, plan.strip_width_m)
        cuts = shapely.linestrings(
            np.stack(
                [
                    np.column_stack([xs, np.full_like(xs, y0)]),
                    np.column_stack([xs, np.full_like(xs, y1)]),
                ],
                axis=1,
            )
        )
        inside = shapely.intersection(cuts, flat)
        parts = shapely.get_parts(inside)
        parts = parts[shapely.get_type_id(parts) == 1]
        lines.extend(turn(g, plan.angle_deg, origin=origin) for g in parts)
    return MultiLineString([LineString(g) for g in lines])


def nogrid_sizing(
    sweep_grid_h: NDArray[np.int64],
    areas_m2: NDArray[np.float64],
    battery_wh: NDArray[np.float64],
    params: ReferenceParams,
) -> dict[str, float | int | bool]:
    """The cheapest PV area × battery of a sweep that needs no grid hour.

    Cost = ``pv_eur_per_m2 · A + battery_eur_per_kwh · E / 1000``. When no cell of the sweep
    is free of grid hours, the cheapest of the cells with the fewest grid hours is returned.

    Parameters
    ----------
    sweep_grid_h : ndarray, shape (n_battery, n_area)
        Annual grid hours (:func:`ctlib.energy.analysis.grid_hours_sweep` of one site).
    areas_m2, battery_wh : ndarray
        The sweep's axes. [m², Wh]

    Returns
    -------
    dict
        ``nogrid_found``, ``pv_area_m2`` [m²], ``battery_kwh`` [kWh], ``grid_h_per_yr``
        [h/yr], ``hardware_eur`` [EUR] and ``n_nogrid_cells``.
    """
    hours = np.asarray(sweep_grid_h)
    area = np.asarray(areas_m2, dtype=float)
    cap = np.asarray(battery_wh, dtype=float)
    if hours.shape != (cap.size, area.size):
        raise ParameterError(
            f"sweep_grid_h: shape {hours.shape} does not match battery x area "
            f"({cap.size}, {area.size})"
        )
    cost = (
        float(params.pv_eur_per_m2) * area[None, :]
        + float(params.battery_eur_per_kwh) * cap[:, None] / WH_PER_KWH
    )
    best = hours == hours.min()
    i, j = np.unravel_index(np.argmin(np.where(best, cost, np.inf)), hours.shape)
    return {
        "nogrid_found": bool(hours.min() == 0),
        "pv_area_m2": float(area[j]),
        "battery_kwh": float(cap[i] / WH_PER_KWH),
        "grid_h_per_yr": int(hours[i, j]),
        "hardware_eur": float(cost[i, j]),
        "n_nogrid_cells": int(np.count_nonzero(hours == 0)),
    }


# ----------------------------------------------------------------------------------------------
# The assessment
# ----------------------------------------------------------------------------------------------


@dataclass(frozen=True, eq=False)
class Assessment:
    """Everything :func:`assess` computed for one site and one farm.

    The numbers the report quotes are :meth:`summary`; the per-field table is
    :meth:`fields_frame`; the arrays are kept for the figures.
    """

    site: SiteInfo
    weather: Weather
    fields: pd.DataFrame
    """Fields as read (metres), indexed by id."""
    params: ReferenceParams
    """Parameters of the assessment (overrides, season, the farm's annual hectares)."""
    screening_params: ReferenceParams
    """``params`` at the farm's shape efficiency and the file's season-mean harvest."""
    pv_model: str
    accounting: str
    passes: int
    season: Season
    per_field: pd.DataFrame
    """:func:`ctlib.layout.farm_summary` per field, with ``hours_<accounting>`` columns."""
    budget: pd.DataFrame
    """:func:`ctlib.layout.farm_summary` budget (rows ``paper``, ``per_round``)."""
    plans: tuple[layout.StripPlan, ...]
    """Best-orientation strip plan of each field (for the map)."""
    daily_dec: NDArray[np.float64]
    """Decares a day's harvest pays for at this farm's energy per decare. [dec/day]"""
    year: DispatchResult
    """Hourly dispatch of the year (series recorded)."""
    sweep_grid_h: NDArray[np.int64]
    """Annual grid hours over battery × PV area (sizing map)."""
    sweep_areas_m2: NDArray[np.float64]
    sweep_battery_wh: NDArray[np.float64]
    brightest_start_day: int
    darkest_start_day: int
    _summary: dict[str, Any] = field(repr=False)
    flag_reasons: dict[str, str] = field(default_factory=dict)
    compaction_table: pd.DataFrame | None = None

    def summary(self) -> dict[str, float | int | str | bool]:
        """Every number the report quotes, units in the keys (see :func:`assess`)."""
        return dict(self._summary)

    def fields_frame(self) -> pd.DataFrame:
        """Per field: area, orientation, shape efficiency, Anchor setups, rounds and hours.

        Area [ha], best orientation [deg], shape efficiency ``eta_frac`` [-], Anchor setups, rounds
        and hours in both accountings (``per_round_h``, ``paper_h``) [h].
        """
        cols = {
            "area_ha": "area_ha",
            "best_angle_deg": "best_angle_deg",
            "eta": "eta_frac",
            "pieces": "n_anchor_setups",
            "rounds": "n_rounds",
        }
        out = self.per_field[list(cols)].rename(columns=cols)
        for acc in ACCOUNTINGS:
            out[f"{acc}_h"] = self.per_field[f"hours_{acc}"]
        return out


def _weeks(
    weather: Weather,
    daily_dec: NDArray[np.float64],
    start: int,
    p: ReferenceParams,
    pv_model: str,
    prefix: str,
) -> dict[str, float | int]:
    week, _ = analysis.simulate_window(
        weather, start, 7, float(p.pv_area_m2), float(p.battery_wh), pv_model=pv_model
    )
    sl = slice(start - 1, start + 6)
    return {
        f"{prefix}_week_start_day": int(start),
        f"{prefix}_week_ghi_kwh_m2": float(weather.daily_ghi_wh_m2[sl].sum() / WH_PER_KWH),
        f"{prefix}_week_dec": float(daily_dec[sl].sum()),
        f"{prefix}_week_grid_h": int(week.grid_hours),
    }


def assess(
    weather_file: str | Path,
    fields_file: str | Path,
    *,
    overrides: dict[str, Any] | None = None,
    season_days: int | None = None,
    hours_per_day: float | None = None,
    season_start_day: int | None = None,
    passes: int = 1,
    accounting: Accounting = DEFAULT_ACCOUNTING,
    pv_model: str = "paper",
    crs: str | None = None,
) -> Assessment:
    """Assess one farm on one site for one season (see the module docstring).

    Parameters
    ----------
    weather_file : path
        Typical-year file (EPW, PVGIS TMY CSV/JSON, TMY3, TMY2).
    fields_file : path
        GeoJSON of the field outlines (:func:`ctlib.fields_io.read_fields`).
    overrides : dict, optional
        ``name -> value`` changes of the reference parameters (hardware, prices, ...).
    season_days : int, optional
        Days of the season (default ``op_days_per_year``, 170). [d]
    hours_per_day : float, optional
        Working hours of a season day (default ``op_window_h``, 10). [h]
    season_start_day : int, optional
        First day of the season (default: the start of the sunniest window of that length).
    passes : int
        Times every field is worked in the season (the annual hectares are the farm's area
        × passes). [-]
    accounting : {"per_round", "paper"}
        Time accounting of the season budget (both are reported).
    pv_model : {"paper", "pvlib"}
        PV model of the hourly year (:mod:`ctlib.energy.analysis`).
    crs : str, optional
        Coordinate system of ``fields_file`` (see :func:`ctlib.fields_io.read_fields`).

    Returns
    -------
    Assessment
        Its :meth:`~Assessment.summary` keys, by group (units in the names):

        * verdict: ``verdict`` ("yes"/"no"), ``offgrid_feasible``, ``binding_constraint``,
          ``capacity_to_need_ratio``, ``n_flags``, ``flags`` (comma-separated names or "none");
        * site: ``site_name``, ``site_file``, ``site_format``, ``lat_deg``, ``lon_deg``,
          ``elevation_m``, ``annual_ghi_kwh_m2``, ``mean_temp_c``, ``min_temp_c``,
          ``max_temp_c``, ``mean_wind_m_s``;
        * hourly year: ``pv_model``, ``pv_area_m2``, ``battery_kwh``, ``grid_h_per_yr``,
          ``grid_kwh_per_yr_duty``, ``n_offgrid_days``, ``n_offgrid_days_season``,
          ``daily_p10_dec``, ``daily_p50_dec``, ``daily_p90_dec`` (per day),
          ``brightest_week_*`` and ``darkest_week_*`` (start day, GHI [kWh/m²], decares on
          the harvest, grid hours);
        * sizing: ``sweep_min_grid_h_per_yr``, ``nogrid_found``, ``nogrid_pv_area_m2``,
          ``nogrid_battery_kwh``, ``nogrid_grid_h_per_yr``, ``nogrid_hardware_eur``,
          ``n_nogrid_cells``, ``sweep_*_min/max`` axes;
        * farm: ``n_fields``, ``farm_area_ha``, ``shape_efficiency_frac`` (area-weighted),
          ``n_anchor_setups``, ``n_rounds``, ``tour_m``, ``<accounting>_operating_h``,
          ``_setup_h``, ``_travel_h``, ``_total_h`` for both accountings,
          ``per_round_to_paper_ratio``, ``energy_wh_per_round``, ``energy_wh_per_decare``;
        * season: ``accounting``, ``passes``, ``season_start_day``, ``season_end_day``,
          ``season_placed``, ``n_season_days``, ``hours_per_day_h``, ``needed_h``,
          ``available_h``, ``margin_h``, ``season_use_pct``, ``season_fits``,
          ``needed_dec``, ``time_dec_per_day``, ``time_capacity_dec``,
          ``energy_capacity_dec``, ``combined_capacity_dec``, ``n_energy_bound_days``,
          ``energy_needed_kwh``, ``season_harvest_kwh``, ``grid_kwh_per_yr``;
        * screening at this site: ``solar_hours_h``, ``wind_power_w``,
          ``screening_dec_per_day``;
        * economics: ``worked_ha_per_yr``, ``npv_replacement_eur``, ``npv_additive_eur``,
          ``payback_replacement_yr``, ``payback_additive_yr``,
          ``breakeven_additive_ha_per_yr``, ``breakeven_replacement_ha_per_yr``;
        * compaction: ``tractor_compacted_ha``, ``carriage_compacted_ha``,
          ``compaction_avoided_ha``, ``compaction_reduction_pct``, ``contact_index_ratio``;
        * life-cycle CO₂: ``co2_<vehicle>_kg_per_ha_yr`` for the three vehicles,
          ``co2_saved_vs_diesel_kg_per_yr``, ``co2_saved_vs_electric_kg_per_yr``.

    Raises
    ------
    ctlib.errors.DataFileError
        A bad weather or field file (the readers' one-line messages).
    ctlib.errors.ParameterError
        A bad override, season, pass count, accounting or PV model.
    """
    if accounting not in ACCOUNTINGS:
        raise ParameterError(f"accounting: got {accounting!r}; allowed {ACCOUNTINGS}")
    if (
        isinstance(passes, bool)
        or not isinstance(passes, int | np.integer)
        or not 1 <= passes <= 50
    ):
        raise ParameterError(f"passes: got {passes!r}; allowed a whole number 1…50")
    weather, site = read_site(weather_file)
    fields = fields_io.read_fields(fields_file, crs=crs)
    base = farm_params(overrides, season_days, hours_per_day)
    days = as_scalar("op_days_per_year", base.op_days_per_year)
    if not float(days).is_integer() or days > DAYS_PER_YEAR:
        raise ParameterError(
            f"season days (op_days_per_year): value {days:g} is not a whole number of days "
            f"1…{DAYS_PER_YEAR}"
        )
    season = season_window(weather, int(days), float(base.op_window_h), season_start_day)

    # --- the farm: plans, rounds, hours
    per_field, budget = layout.farm_summary(fields, params=base)
    span, width = float(base.span_m), float(base.strip_width_m)
    plans = tuple(
        layout.plan(g, a, span, width)
        for g, a in zip(fields["geometry"], per_field["best_angle_deg"], strict=True)
    )
    per_field = per_field.copy()
    for acc in ACCOUNTINGS:
        per_field[f"hours_{acc}"] = field_hours(per_field, base, acc)  # type: ignore[arg-type]
    farm_ha = float(per_field["area_ha"].sum())
    eta_farm = float(np.average(per_field["eta"], weights=per_field["area_ha"]))
    n_rounds = int(per_field["rounds"].sum())
    worked_ha = farm_ha * passes
    p = base.replace(farm_area_ha_per_yr=worked_ha)

    # --- the screening model at this farm and this site
    harvest = screening_harvest(weather, season, p, pv_model)
    p_screen = p.replace(shape_efficiency=min(eta_farm, 1.0), **harvest)
    result = screening.evaluate(p_screen)
    scalar = result.scalar()
    reasons = result.flag_reasons()
    energy_round_wh = float(scalar["energy_wh_per_round"])

    # --- the season: hours, energy, capacity
    hours_needed = passes * float(budget.loc[accounting, "total_h"])
    seasonal = season_budget(hours_needed, season)
    needed_dec = worked_ha * DECARES_PER_HA
    energy_needed_wh = passes * n_rounds * energy_round_wh
    e_dec = energy_needed_wh / needed_dec
    daily = analysis.daily_decares(weather, float(p.pv_area_m2), e_dec, pv_model=pv_model)
    time_rate = needed_dec / hours_needed * season.hours_per_day if hours_needed > 0 else np.inf
    capacity = season_capacity(daily, time_rate, season)
    decision = verdict(needed_dec, capacity)
    # grid energy to do, within the season's time, the work the harvest cannot pay for
    grid_dec = max(min(needed_dec, capacity["time_dec"]) - capacity["combined_dec"], 0.0)
    grid_kwh = grid_dec * e_dec / WH_PER_KWH
    harvest_w = analysis.harvest_w(weather, float(p.pv_area_m2), pv_model).reshape(-1)
    season_harvest_kwh = float(harvest_w[np.repeat(season.mask(), 24)].sum() / WH_PER_KWH)

    # --- the hourly year and the sizing map
    year = analysis.simulate_year(
        weather, float(p.pv_area_m2), float(p.battery_wh), record=True, pv_model=pv_model
    )
    grid_days = year.grid_import_wh.reshape(DAYS_PER_YEAR, 24).max(axis=1) > 0
    p10, p50, p90 = analysis.percentiles(daily)
    bright = analysis.brightest_window(weather, 7)
    dark = darkest_window(weather, 7)
    areas, caps = analysis.SWEEP_AREAS_M2, analysis.SWEEP_BATTERY_WH
    sweep = analysis.grid_hours_sweep([weather], areas, caps, pv_model=pv_model)[0]
    sizing = nogrid_sizing(sweep, areas, caps, p)

    # --- economics, compaction, life-cycle CO2 at the farm's annual hectares
    npv_rep = float(economics.npv_replacement_eur(p, grid_kwh_per_yr=grid_kwh))
    npv_add = float(economics.npv_additive_eur(p, grid_kwh_per_yr=grid_kwh))
    pay_rep = float(
        economics.discounted_payback_yr(p, frame="replacement", grid_kwh_per_yr=grid_kwh)
    )
    pay_add = float(economics.discounted_payback_yr(p, frame="additive", grid_kwh_per_yr=grid_kwh))
    be_add = float(
        economics.breakeven_farm_area_ha_per_yr(p, frame="additive", grid_kwh_per_yr=grid_kwh)
    )
    be_rep = float(
        economics.breakeven_farm_area_ha_per_yr(p, frame="replacement", grid_kwh_per_yr=grid_kwh)
    )
    comp = compaction.field_compaction(fields, span_m=span, strip_width_m=width)
    tractor_ha = float(comp["tractor_m2"].sum() / 1e4)
    carriage_ha = float(comp["carriage_m2"].sum() / 1e4)
    co2 = lca.life_cycle_co2(p, cabletract_grid_kwh_per_ha=grid_kwh / worked_ha)
    co2_ha = {k: float(v.total_kg_per_ha_yr) for k, v in co2.items()}

    tb = {acc: budget.loc[acc] for acc in ACCOUNTINGS}
    summary: dict[str, Any] = {
        # verdict
        "verdict": "yes" if decision["offgrid_feasible"] else "no",
        "offgrid_feasible": decision["offgrid_feasible"],
        "binding_constraint": decision["binding_constraint"],
        "capacity_to_need_ratio": decision["capacity_to_need_ratio"],
        "n_flags": len(reasons),
        "flags": ", ".join(reasons) if reasons else "none",
        # site
        "site_name": site.name,
        "site_file": site.file_name,
        "site_format": site.format_label,
        "lat_deg": site.lat_deg,
        "lon_deg": site.lon_deg,
        "elevation_m": site.elevation_m,
        "annual_ghi_kwh_m2": weather.annual_ghi_kwh_m2,
        "mean_temp_c": float(weather.temp_air_c.mean()),
        "min_temp_c": float(weather.temp_air_c.min()),
        "max_temp_c": float(weather.temp_air_c.max()),
        "mean_wind_m_s": float(weather.wind_m_s.mean()),
        # hourly year
        "pv_model": pv_model,
        "pv_area_m2": float(p.pv_area_m2),
        "battery_kwh": float(p.battery_wh) / WH_PER_KWH,
        "grid_h_per_yr": int(year.grid_hours),
        "grid_kwh_per_yr_duty": float(year.grid_wh) / WH_PER_KWH,
        "n_offgrid_days": int(np.count_nonzero(~grid_days)),
        "n_offgrid_days_season": int(np.count_nonzero(~grid_days & season.mask())),
        "daily_p10_dec": float(p10),
        "daily_p50_dec": float(p50),
        "daily_p90_dec": float(p90),
        **_weeks(weather, daily, bright, p, pv_model, "brightest"),
        **_weeks(weather, daily, dark, p, pv_model, "darkest"),
        # sizing
        "sweep_min_grid_h_per_yr": int(sweep.min()),
        "nogrid_found": sizing["nogrid_found"],
        "nogrid_pv_area_m2": sizing["pv_area_m2"],
        "nogrid_battery_kwh": sizing["battery_kwh"],
        "nogrid_grid_h_per_yr": sizing["grid_h_per_yr"],
        "nogrid_hardware_eur": sizing["hardware_eur"],
        "n_nogrid_cells": sizing["n_nogrid_cells"],
        "sweep_pv_area_min_m2": float(areas.min()),
        "sweep_pv_area_max_m2": float(areas.max()),
        "sweep_battery_min_kwh": float(caps.min()) / WH_PER_KWH,
        "sweep_battery_max_kwh": float(caps.max()) / WH_PER_KWH,
        # farm
        "n_fields": len(per_field),
        "farm_area_ha": farm_ha,
        "shape_efficiency_frac": eta_farm,
        "n_anchor_setups": int(per_field["pieces"].sum()),
        "n_rounds": n_rounds,
        "tour_m": float(budget.attrs["tour_m"]),
        **{
            f"{acc}_{k}": float(tb[acc][k])
            for acc in ACCOUNTINGS
            for k in ("operating_h", "setup_h", "travel_h", "total_h")
        },
        "per_round_to_paper_ratio": float(tb["per_round"]["total_h"] / tb["paper"]["total_h"]),
        "energy_wh_per_round": energy_round_wh,
        "energy_wh_per_decare": e_dec,
        # season
        "accounting": accounting,
        "passes": int(passes),
        "season_start_day": season.start_day,
        "season_end_day": season.end_day,
        "season_placed": season.placed,
        "n_season_days": season.days,
        "hours_per_day_h": season.hours_per_day,
        "needed_h": seasonal["needed_h"],
        "available_h": seasonal["available_h"],
        "margin_h": seasonal["margin_h"],
        "season_use_pct": 100.0 * float(seasonal["use_frac"]),
        "season_fits": seasonal["fits"],
        "needed_dec": needed_dec,
        "time_dec_per_day": float(time_rate),
        "time_capacity_dec": float(capacity["time_dec"]),
        "energy_capacity_dec": float(capacity["energy_dec"]),
        "combined_capacity_dec": float(capacity["combined_dec"]),
        "n_energy_bound_days": int(capacity["n_energy_bound_days"]),
        "energy_needed_kwh": energy_needed_wh / WH_PER_KWH,
        "season_harvest_kwh": season_harvest_kwh,
        "grid_kwh_per_yr": grid_kwh,
        # screening at this site
        "solar_hours_h": harvest["solar_hours_h"],
        "wind_power_w": harvest["wind_power_w"],
        "screening_dec_per_day": float(scalar["decares_per_day"]),
        # economics
        "worked_ha_per_yr": worked_ha,
        "npv_replacement_eur": npv_rep,
        "npv_additive_eur": npv_add,
        "payback_replacement_yr": pay_rep,
        "payback_additive_yr": pay_add,
        "breakeven_additive_ha_per_yr": be_add,
        "breakeven_replacement_ha_per_yr": be_rep,
        "horizon_yr": int(p.horizon_yr),
        "payback_replacement_within_horizon": bool(npv_rep >= 0 or pay_rep < float(p.horizon_yr)),
        "payback_additive_within_horizon": bool(npv_add >= 0 or pay_add < float(p.horizon_yr)),
        # compaction
        "tractor_compacted_ha": tractor_ha,
        "carriage_compacted_ha": carriage_ha,
        "compaction_avoided_ha": tractor_ha - carriage_ha,
        "compaction_reduction_pct": 100.0 * (1.0 - carriage_ha / tractor_ha),
        "contact_index_ratio": float(comp["index_ratio"].iloc[0]),
        # life-cycle CO2
        **{f"co2_{k}_kg_per_ha_yr": v for k, v in co2_ha.items()},
        "co2_saved_vs_diesel_kg_per_yr": (co2_ha["diesel_tractor"] - co2_ha["cabletract"])
        * worked_ha,
        "co2_saved_vs_electric_kg_per_yr": (co2_ha["electric_tractor"] - co2_ha["cabletract"])
        * worked_ha,
    }
    summary["verdict_text"] = verdict_text(summary)
    summary["flags_text"] = (
        "; ".join(f"{k}: {v}" for k, v in reasons.items()) if reasons else "none raised"
    )
    return Assessment(
        site=site,
        weather=weather,
        fields=fields,
        params=p,
        screening_params=p_screen,
        pv_model=pv_model,
        accounting=accounting,
        passes=int(passes),
        season=season,
        per_field=per_field,
        budget=budget,
        plans=plans,
        daily_dec=daily,
        year=year,
        sweep_grid_h=sweep,
        sweep_areas_m2=np.asarray(areas, dtype=float),
        sweep_battery_wh=np.asarray(caps, dtype=float),
        brightest_start_day=bright,
        darkest_start_day=dark,
        _summary=summary,
        flag_reasons=reasons,
        compaction_table=comp,
    )


def simulate_week(a: Assessment, start_day: int) -> tuple[DispatchResult, dict]:
    """Hourly dispatch of the seven days from ``start_day`` with the assessment's hardware.

    See :func:`ctlib.energy.analysis.simulate_window`.
    """
    return analysis.simulate_window(
        a.weather,
        start_day,
        7,
        float(a.params.pv_area_m2),
        float(a.params.battery_wh),
        pv_model=a.pv_model,
    )


def parameter_table(a: Assessment) -> pd.DataFrame:
    """The parameters of an assessment that differ from the book's reference.

    With their unit and reference value (the annual area is the farm's own).
    """
    from ctlib.params import specs

    table = specs()
    rows = {
        name: {
            "value": f"{float(value):.6g}",
            "unit": table[name].unit,
            "reference": f"{float(table[name].value):.6g}",
        }
        for name, value in a.params.overrides().items()
    }
    return pd.DataFrame.from_dict(rows, orient="index").rename_axis("parameter")
