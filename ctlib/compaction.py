"""Soil compaction: running gear, contact pressures, compacted area and contact-energy index.

The architectural claim is that only the light carriage rolls inside the field, while a
tractor drives over the field on every pass. This module turns it into the four metrics of
paper sec:compaction-metrics for a tractor and the carriage on the same field:

* **contact pressure** of each wheel, ``p_i = W_i / A_i``; the vehicle's mean pressure is the
  load-weighted mean ``Σ W_i p_i / Σ W_i``, its maximum the largest ``p_i``;
* **compacted area** per season: the tractor covers ``A · f_t · passes`` with the coverage
  fraction ``f_t = min(track / gauge, 1)`` (track = both wheel tracks, 0.9 m, over the 1.8 m
  gauge, so 0.5; decision D-11); the carriage covers its path length × its roller track ×
  passes, the path being one mid-line per planner band (Σ x-extent of the θ = 0, L = 50 m
  strip plan, ``carriage_path_mode="band_midline"``, which reproduces tab:compaction) or one
  crossing of every worked strip (``"per_strip"``, the conservative reading);
* **compacted fraction** = compacted area / (A · passes);
* **contact-energy index** ``passes · Σ_wheels p_i² A_i`` [kPa² m²], quadratic in pressure
  because the stress under a load grows roughly with the square of the surface load.

Wheel data: ``data/vehicles_compaction.csv`` (spec data.md §9). A season has four passes.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import cache
from typing import Literal

import numpy as np
import pandas as pd
import shapely
from numpy.typing import ArrayLike, NDArray
from shapely.geometry import LineString, MultiLineString

from ctlib import fields_io, layout
from ctlib.constants import GRAVITY_M_S2
from ctlib.data import data_path, read_table
from ctlib.errors import DataFileError, ParameterError
from ctlib.params import ReferenceParams, reference
from ctlib.validation import as_scalar, check_in_range, check_positive

__all__ = [
    "CARRIAGE_PATH_MODES",
    "EXAMPLE_FIELDS",
    "HEADLINE_KEYS",
    "OFF_REFERENCE_DESIGNS",
    "PASSES_PER_SEASON",
    "VEHICLES_FILE",
    "RunningGear",
    "accounting_table",
    "carriage_paths",
    "contact_energy_index",
    "contact_pressure_kpa",
    "corpus_compaction",
    "example_fields_table",
    "field_compaction",
    "gear_table",
    "off_reference_cases",
    "running_gear",
    "summary",
    "tractor_paths",
    "wheels",
]

VEHICLES_FILE = "vehicles_compaction.csv"
#: Field operations per cropping season (sec:compaction-metrics). [-]
PASSES_PER_SEASON = 4
_COLUMNS = (
    "vehicle",
    "wheel_group",
    "count",
    "load_per_wheel_n",
    "contact_area_m2",
    "track_width_m",
    "gauge_m",
    "source",
)


@cache
def _wheels(mtime: float) -> pd.DataFrame:
    table = read_table(VEHICLES_FILE, required_columns=_COLUMNS)
    for col in ("count", "load_per_wheel_n", "contact_area_m2", "track_width_m", "gauge_m"):
        values = pd.to_numeric(table[col], errors="coerce")
        bad = ~(values > 0)
        if bad.any():
            row = table.loc[bad].iloc[0]
            raise DataFileError(
                f"{VEHICLES_FILE}: {col} of {row['vehicle']}/{row['wheel_group']} is "
                f"{row[col]!r}; it must be a number > 0"
            )
        table[col] = values
    return table


def wheels() -> pd.DataFrame:
    """Wheel groups of the reference tractor and the carriage (data.md §9)."""
    return _wheels(data_path(VEHICLES_FILE).stat().st_mtime).copy()


def contact_pressure_kpa(load_n: ArrayLike, contact_area_m2: ArrayLike) -> NDArray[np.float64]:
    """Mean contact pressure of a wheel, p = W / A [kPa].

    Parameters
    ----------
    load_n : array_like
        Wheel load W. [N]
    contact_area_m2 : array_like
        Contact patch A. [m²]
    """
    load = check_positive("load_n", load_n, unit="N")
    area = check_positive("contact_area_m2", contact_area_m2, unit="m2")
    return load / area / 1e3


def contact_energy_index(
    pressure_kpa: ArrayLike,
    contact_area_m2: ArrayLike,
    count: ArrayLike = 1,
    passes: ArrayLike = PASSES_PER_SEASON,
) -> NDArray[np.float64]:
    """Contact-energy index of wheels, passes · count · p² · A (summed over the last axis).

    Implements sec:compaction-metrics, Σ p² A_patch × passes. [kPa² m²]
    """
    p = check_positive("pressure_kpa", pressure_kpa, unit="kPa")
    a = check_positive("contact_area_m2", contact_area_m2, unit="m2")
    n = check_positive("count", count)
    k = check_positive("passes", passes)
    return k * np.sum(n * p**2 * a, axis=-1)


@dataclass(frozen=True)
class RunningGear:
    """Running gear of one vehicle, aggregated over its wheels (from :func:`running_gear`)."""

    vehicle: str
    n_wheels: int
    """Number of wheels or rollers. [-]"""
    total_load_n: float
    """Weight on the ground. [N]"""
    mass_kg: float
    """Equivalent mass, load / g. [kg]"""
    contact_area_m2: float
    """Sum of the contact patches. [m²]"""
    mean_pressure_kpa: float
    """Load-weighted mean contact pressure Σ W_i p_i / Σ W_i. [kPa]"""
    max_pressure_kpa: float
    """Largest wheel pressure. [kPa]"""
    index_per_pass: float
    """Σ_wheels p_i² A_i of one pass. [kPa² m²]"""
    path_width_m: float
    """Width of soil a pass runs over: both wheel tracks, 2 × widest track. [m]"""
    gauge_m: float
    """Lateral spacing of successive passes (tractor) / roller gauge (carriage). [m]"""

    @property
    def coverage_fraction(self) -> float:
        """Share of the field a pass runs over when driven across it at gauge spacing [-]."""
        return min(self.path_width_m / self.gauge_m, 1.0)

    def index(self, passes: float = PASSES_PER_SEASON) -> float:
        """Contact-energy index of ``passes`` passes [kPa² m²]."""
        return as_scalar("passes", check_positive("passes", passes)) * self.index_per_pass


def running_gear(vehicle: str, total_mass_kg: float | None = None) -> RunningGear:
    """Aggregate a vehicle's wheels into loads, pressures and the per-pass index.

    Parameters
    ----------
    vehicle : {"tractor", "carriage"}
        Vehicle of ``data/vehicles_compaction.csv``.
    total_mass_kg : float, optional
        Scale all wheel loads so the vehicle weighs this much (contact areas fixed, as for
        rigid rollers); default the table's loads. [kg]
    """
    table = wheels()
    rows = table[table["vehicle"] == vehicle]
    if rows.empty:
        raise ParameterError(
            f"vehicle: got {vehicle!r}; allowed are {sorted(table['vehicle'].unique())}"
        )
    count = rows["count"].to_numpy(float)
    load = rows["load_per_wheel_n"].to_numpy(float)
    if total_mass_kg is not None:
        mass = as_scalar("total_mass_kg", check_positive("total_mass_kg", total_mass_kg, unit="kg"))
        load = load * mass * GRAVITY_M_S2 / np.sum(count * load)
    area = rows["contact_area_m2"].to_numpy(float)
    p = contact_pressure_kpa(load, area)
    total = float(np.sum(count * load))
    return RunningGear(
        vehicle=vehicle,
        n_wheels=int(count.sum()),
        total_load_n=total,
        mass_kg=total / GRAVITY_M_S2,
        contact_area_m2=float(np.sum(count * area)),
        mean_pressure_kpa=float(np.sum(count * load * p) / total),
        max_pressure_kpa=float(p.max()),
        index_per_pass=float(contact_energy_index(p, area, count, 1)),
        path_width_m=2.0 * float(rows["track_width_m"].max()),
        gauge_m=float(rows["gauge_m"].iloc[0]),
    )


def field_compaction(
    fields: pd.DataFrame,
    *,
    passes: float = PASSES_PER_SEASON,
    span_m: float = 50.0,
    strip_width_m: float = 1.5,
    carriage_path_mode: Literal["band_midline", "per_strip"] = "band_midline",
    tractor_coverage_fraction: float | None = None,
    carriage_mass_kg: float | None = None,
) -> pd.DataFrame:
    """Season compaction of the tractor and the carriage on each field (tab:compaction).

    Parameters
    ----------
    fields : DataFrame
        Fields with a ``geometry`` column in metres (:mod:`ctlib.fields_io`).
    passes : float
        Passes per season. [-]
    span_m : float
        Span of the θ = 0 strip plan whose band mid-lines the carriage follows. [m]
    strip_width_m : float
        Worked strip width, for ``carriage_path_mode="per_strip"``. [m]
    carriage_path_mode : {"band_midline", "per_strip"}
        Carriage path: one mid-line per band (paper, D-11) or every strip crossed.
    tractor_coverage_fraction : float, optional
        Share of the field the tractor runs over per pass; default track / gauge = 0.5.
    carriage_mass_kg : float, optional
        Carriage weight; default the wheel table's 2.5 kN. [kg]

    Returns
    -------
    DataFrame
        Per field: ``area_m2``, ``tractor_m2``, ``carriage_m2`` (season compacted area [m²]),
        ``tractor_pct``, ``carriage_pct`` (compacted fraction [%]), ``area_reduction_pct``
        [%], ``tractor_index``, ``carriage_index`` [kPa² m²] and ``index_ratio`` [-].
    """
    k = as_scalar("passes", check_positive("passes", passes))
    width = as_scalar("strip_width_m", check_positive("strip_width_m", strip_width_m, unit="m"))
    tractor = running_gear("tractor")
    carriage = running_gear("carriage", carriage_mass_kg)
    f_t = (
        tractor.coverage_fraction
        if tractor_coverage_fraction is None
        else as_scalar(
            "tractor_coverage_fraction",
            check_in_range("tractor_coverage_fraction", tractor_coverage_fraction, 0, 1),
        )
    )
    grid = layout.eta_grid(fields, [0.0], [span_m])
    area = grid.area_m2[:, 0, 0]
    if carriage_path_mode == "band_midline":
        path_m = grid.billed_length_m[:, 0, 0]
    elif carriage_path_mode == "per_strip":
        path_m = area / width
    else:
        raise ParameterError(
            f"carriage_path_mode: got {carriage_path_mode!r}; "
            "allowed are 'band_midline' and 'per_strip'"
        )
    exposed = area * k  # both capped at the field area on every pass
    tractor_m2 = np.minimum(area * f_t * k, exposed)
    carriage_m2 = np.minimum(path_m * carriage.path_width_m * k, exposed)
    out = pd.DataFrame(
        {
            "area_m2": area,
            "tractor_m2": tractor_m2,
            "carriage_m2": carriage_m2,
            "tractor_pct": 100 * tractor_m2 / exposed,
            "carriage_pct": 100 * carriage_m2 / exposed,
            "area_reduction_pct": 100 * (1 - carriage_m2 / tractor_m2),
            "tractor_index": tractor.index(k),
            "carriage_index": carriage.index(k),
        },
        index=fields.index,
    )
    out["index_ratio"] = out["tractor_index"] / out["carriage_index"]
    return out


def tractor_paths(polygon: object, spacing_m: float = 1.8, angle_deg: float = 0.0) -> LineString:
    """Boustrophedon tractor route over a field (for drawing, fig:f12).

    Parallel passes at ``spacing_m``, joined end to end, clipped to the field.

    Parameters
    ----------
    polygon : shapely Polygon or MultiPolygon
        Field in metres.
    spacing_m : float
        Distance between passes (the gauge). [m]
    angle_deg : float
        Direction of the passes, from the y axis, in [-360, 360]. [deg]

    Raises
    ------
    ctlib.errors.ParameterError
        Non-positive spacing, or an angle that is not one finite number in [-360, 360].
    """
    spacing = as_scalar("spacing_m", check_positive("spacing_m", spacing_m, unit="m"))
    angle_deg = as_scalar(
        "angle_deg", check_in_range("angle_deg", angle_deg, -360.0, 360.0, unit="deg")
    )
    geom = layout._as_geoms([polygon])[0]
    c = shapely.centroid(geom)
    turned = shapely.affinity.rotate(geom, -angle_deg, origin=c)
    minx, miny, maxx, maxy = turned.bounds
    x = np.arange(minx + spacing / 2, maxx, spacing)
    bottom, top = np.full_like(x, miny - 1), np.full_like(x, maxy + 1)
    # alternate direction on every pass (boustrophedon); the turns are on the headland
    flip = np.arange(x.size) % 2 == 1
    ys = np.where(flip[:, None], np.column_stack([top, bottom]), np.column_stack([bottom, top]))
    coords = np.stack([np.repeat(x[:, None], 2, axis=1), ys], axis=-1).reshape(-1, 2)
    route = shapely.affinity.rotate(LineString(coords), angle_deg, origin=c)
    return route


def carriage_paths(polygon: object, span_m: float = 50.0) -> MultiLineString:
    """Carriage band mid-lines of the θ = 0 strip plan (the green lines of fig:f12)."""
    return layout.plan(polygon, 0.0, span_m).cable_lay


# ----------------------------------------------------------------------------------------------
# The chapter's numbers and tables (notebooks/07_compaction)
# ----------------------------------------------------------------------------------------------

#: The three corpus fields of tab:compaction (the layout chapter's strip-plan examples).
EXAMPLE_FIELDS: tuple[str, ...] = ("field_001", "field_011", "field_031")
#: Carriage path accountings (decision D-11: the paper's band mid-lines, or every strip).
CARRIAGE_PATH_MODES: tuple[str, ...] = ("band_midline", "per_strip")
#: Off-reference designs of the chapter's regression rows (one design per position).
OFF_REFERENCE_DESIGNS: dict[str, tuple[float, ...]] = {
    "span_m": (30.0, 80.0, 120.0),
    "strip_width_m": (1.0, 2.0, 3.0),
    "passes": (2.0, 4.0, 6.0),
}
#: Headline quantity of the chapter -> key of :func:`summary` (the notebook's last table).
HEADLINE_KEYS: dict[str, str] = {
    "tractor_mean_pressure_kpa": "tractor_mean_kpa",
    "carriage_mean_pressure_kpa": "carriage_mean_kpa",
    "pressure_ratio": "pressure_ratio",
    "contact_area_ratio": "area_ratio",
    "index_ratio": "index_ratio",
    "field_001_carriage_pct": "field_001_carriage_pct",
    "field_011_carriage_pct": "field_011_carriage_pct",
    "field_031_carriage_pct": "field_031_carriage_pct",
    "field_001_area_reduction_pct": "field_001_area_reduction_pct",
    "field_031_area_reduction_pct": "field_031_area_reduction_pct",
    "corpus_min_area_reduction_pct": "red_min_corpus_pct",
    "per_strip_carriage_pct": "strip_carriage_pct",
}


def _params(params: ReferenceParams | None) -> ReferenceParams:
    p = reference() if params is None else params
    if not isinstance(p, ReferenceParams):
        raise ParameterError(f"params: expected a ReferenceParams, got {type(p).__name__}")
    if p.shape != ():
        raise ParameterError(f"params: the parameter set must be scalar, got shape {p.shape}")
    return p


def _mode(carriage_path_mode: str) -> str:
    if carriage_path_mode not in CARRIAGE_PATH_MODES:
        raise ParameterError(
            f"carriage_path_mode: got {carriage_path_mode!r}; allowed are "
            + " and ".join(repr(m) for m in CARRIAGE_PATH_MODES)
        )
    return carriage_path_mode


def corpus_compaction(
    params: ReferenceParams | None = None,
    *,
    passes: float = PASSES_PER_SEASON,
    carriage_path_mode: str = "band_midline",
    carriage_mass_kg: float | None = None,
) -> pd.DataFrame:
    """:func:`field_compaction` of the bundled corpus (:func:`ctlib.fields_io.corpus`).

    At the span and strip width of ``params``, with the corpus' ``shape_class`` column added.
    """
    p = _params(params)
    fields = fields_io.corpus()
    out = field_compaction(
        fields,
        passes=passes,
        span_m=float(p.span_m),
        strip_width_m=float(p.strip_width_m),
        carriage_path_mode=_mode(carriage_path_mode),  # type: ignore[arg-type]
        carriage_mass_kg=carriage_mass_kg,
    )
    out.insert(0, "shape_class", fields["shape_class"])
    return out


def summary(
    params: ReferenceParams | None = None,
    *,
    passes: float = PASSES_PER_SEASON,
    carriage_path_mode: str = "band_midline",
) -> dict[str, float | int | str]:
    """Every number the compaction chapter quotes, units in the keys.

    Parameters
    ----------
    params : ReferenceParams, optional
        Scalar parameter set (default: the reference): span, strip width, carriage mass.
    passes : float
        Passes per season k. [-]
    carriage_path_mode : {"band_midline", "per_strip"}
        Carriage path accounting of the main results (decision D-11).

    Returns
    -------
    dict
        * running gear: ``tractor_mass_t`` [t], ``tractor_mass_kg``, ``carriage_mass_kg``,
          ``param_carriage_kg`` (the parameter set's structural mass) [kg]; mean and maximum
          contact pressures ``*_mean_kpa``, ``*_max_kpa`` (p_j = W_j / A_j, load-weighted) and
          ``carriage_250_kpa`` (at the structural mass) [kPa]; contact areas ``*_area_m2``
          [m²]; ``tractor_track_m``, ``tractor_gauge_m``, ``roller_width_m``, ``span_m``,
          ``strip_width_m`` [m]; ``tractor_coverage_frac`` [-]; ``n_wheels_tractor``,
          ``n_wheels_carriage``;
        * ratios [-]: ``pressure_ratio``, ``pressure_sq_ratio``, ``area_ratio``, and the
          contact-energy index I = k Σ p_j² A_j, ``tractor_index_kpa2_m2``,
          ``carriage_index_kpa2_m2`` [kPa² m²], ``index_ratio`` (gear), ``corpus_index_ratio``
          and ``corpus_min_index_ratio`` (per field), ``index_ratio_250`` (structural mass);
        * compacted area over ``n_passes`` passes on ``n_fields`` fields [%]:
          ``field_<nnn>_{tractor,carriage,area_reduction}_pct`` for the example fields, their
          ranges ``red_{min,max}_ex_pct``, ``carr_{min,max}_ex_pct``, ``tractor_pct_ex``;
          the corpus ``red_min_corpus_pct``, ``red_median_corpus_pct`` and where it is
          smallest, ``red_min_field`` (id), ``red_min_class`` (text), ``red_min_ha`` [ha];
          per-strip accounting on field_001 ``strip_carriage_pct``, ``strip_red_pct``.
    """
    p = _params(params)
    tractor = running_gear("tractor")
    carriage = running_gear("carriage")
    heavy = running_gear("carriage", float(p.carriage_mass_kg))
    season = corpus_compaction(p, passes=passes, carriage_path_mode=carriage_path_mode)
    per_strip = corpus_compaction(p, passes=passes, carriage_path_mode="per_strip")
    structural = corpus_compaction(
        p,
        passes=passes,
        carriage_path_mode=carriage_path_mode,
        carriage_mass_kg=float(p.carriage_mass_kg),
    )
    ex = season.loc[list(EXAMPLE_FIELDS)]
    worst = season["area_reduction_pct"].idxmin()
    ratio = tractor.mean_pressure_kpa / carriage.mean_pressure_kpa
    out: dict[str, float | int | str] = {
        "tractor_mass_t": tractor.mass_kg / 1e3,
        "tractor_mass_kg": tractor.mass_kg,
        "tractor_mean_kpa": tractor.mean_pressure_kpa,
        "tractor_max_kpa": tractor.max_pressure_kpa,
        "tractor_area_m2": tractor.contact_area_m2,
        "tractor_track_m": tractor.path_width_m,
        "tractor_gauge_m": tractor.gauge_m,
        "tractor_coverage_frac": tractor.coverage_fraction,
        "n_wheels_tractor": tractor.n_wheels,
        "n_wheels_carriage": carriage.n_wheels,
        "carriage_mass_kg": carriage.mass_kg,
        "carriage_mean_kpa": carriage.mean_pressure_kpa,
        "carriage_max_kpa": carriage.max_pressure_kpa,
        "carriage_area_m2": carriage.contact_area_m2,
        "roller_width_m": carriage.path_width_m,
        "n_passes": passes,
        "pressure_ratio": ratio,
        "pressure_sq_ratio": ratio**2,
        "area_ratio": tractor.contact_area_m2 / carriage.contact_area_m2,
        "tractor_index_kpa2_m2": tractor.index(passes),
        "carriage_index_kpa2_m2": carriage.index(passes),
        "index_ratio": tractor.index(passes) / carriage.index(passes),
        "corpus_index_ratio": float(season["index_ratio"].iloc[0]),
        "corpus_min_index_ratio": float(season["index_ratio"].min()),
        "red_min_ex_pct": float(ex["area_reduction_pct"].min()),
        "red_max_ex_pct": float(ex["area_reduction_pct"].max()),
        "carr_min_ex_pct": float(ex["carriage_pct"].min()),
        "carr_max_ex_pct": float(ex["carriage_pct"].max()),
        "tractor_pct_ex": float(ex["tractor_pct"].max()),
        "red_min_corpus_pct": float(season["area_reduction_pct"].min()),
        "red_median_corpus_pct": float(season["area_reduction_pct"].median()),
        "red_min_field": str(worst),
        "red_min_class": str(season.loc[worst, "shape_class"]).replace("_", " "),
        "red_min_ha": float(season.loc[worst, "area_m2"] / 1e4),
        "strip_carriage_pct": float(per_strip["carriage_pct"].iloc[0]),
        "strip_red_pct": float(per_strip["area_reduction_pct"].iloc[0]),
        "strip_width_m": float(p.strip_width_m),
        "span_m": float(p.span_m),
        "param_carriage_kg": float(p.carriage_mass_kg),
        "carriage_250_kpa": heavy.mean_pressure_kpa,
        "index_ratio_250": float(structural["index_ratio"].iloc[0]),
        "n_fields": len(season),
    }
    for fid in EXAMPLE_FIELDS:
        for col in ("tractor_pct", "carriage_pct", "area_reduction_pct"):
            out[f"{fid}_{col}"] = float(season.loc[fid, col])
    return out


def gear_table() -> pd.DataFrame:
    """The two running gears (tab:vehicle-pressures).

    Wheels, mass [kg], contact area [m²], mean and maximum contact pressure [kPa].
    """
    tractor, carriage = running_gear("tractor"), running_gear("carriage")
    return pd.DataFrame(
        {
            "wheels": [f"{tractor.n_wheels} (front + rear)", f"{carriage.n_wheels} wide rollers"],
            "mass [kg]": [tractor.mass_kg, carriage.mass_kg],
            "contact area [m²]": [tractor.contact_area_m2, carriage.contact_area_m2],
            "mean p [kPa]": [tractor.mean_pressure_kpa, carriage.mean_pressure_kpa],
            "max p [kPa]": [tractor.max_pressure_kpa, carriage.max_pressure_kpa],
        },
        index=pd.Index(["80 hp 4WD tractor", "CableTract carriage"], name="vehicle"),
    )


def example_fields_table(
    params: ReferenceParams | None = None,
    *,
    passes: float = PASSES_PER_SEASON,
    carriage_path_mode: str = "band_midline",
) -> pd.DataFrame:
    """tab:compaction for :data:`EXAMPLE_FIELDS`.

    Class, compacted fractions [%], area reduction [%] and index reduction [×].
    """
    season = corpus_compaction(params, passes=passes, carriage_path_mode=carriage_path_mode)
    ex = season.loc[list(EXAMPLE_FIELDS)]
    return pd.DataFrame(
        {
            "class": ex["shape_class"],
            "tractor compacted [%]": ex["tractor_pct"],
            "carriage compacted [%]": ex["carriage_pct"],
            "area reduction [%]": ex["area_reduction_pct"],
            "index reduction [×]": ex["index_ratio"],
        }
    )


def accounting_table(
    params: ReferenceParams | None = None, *, passes: float = PASSES_PER_SEASON
) -> pd.DataFrame:
    """field_001 under three accountings.

    Band mid-lines with the wheel-table load (paper), every strip crossed, and band mid-lines at the
    structural carriage mass; carriage compacted [%], area reduction [%] and index reduction [×].
    """
    p = _params(params)
    cases = [
        corpus_compaction(p, passes=passes),
        corpus_compaction(p, passes=passes, carriage_path_mode="per_strip"),
        corpus_compaction(p, passes=passes, carriage_mass_kg=float(p.carriage_mass_kg)),
    ]
    rows = [c.loc["field_001"] for c in cases]
    return pd.DataFrame(
        {
            "carriage compacted [%]": [r["carriage_pct"] for r in rows],
            "area reduction [%]": [r["area_reduction_pct"] for r in rows],
            "index reduction [×]": [r["index_ratio"] for r in rows],
        },
        index=pd.Index(
            [
                "band mid-lines, wheel-table load (paper)",
                f"every {p.strip_width_m:g} m strip crossed",
                f"band mid-lines, {p.carriage_mass_kg:g} kg structural mass",
            ],
            name="field_001, accounting",
        ),
    )


def off_reference_cases() -> tuple[pd.DataFrame, pd.DataFrame]:
    """Inputs and outputs of the compaction model away from the reference.

    Inputs: :data:`OFF_REFERENCE_DESIGNS` (span [m], strip width [m], passes); outputs: corpus means
    of the first four columns of :func:`field_compaction` (areas [m²] and the tractor's compacted
    fraction [%]).
    """
    inputs = pd.DataFrame({k: list(v) for k, v in OFF_REFERENCE_DESIGNS.items()})
    fields = fields_io.corpus()
    rows = [
        field_compaction(fields, span_m=s, strip_width_m=w, passes=n).select_dtypes("number").mean()
        for s, w, n in inputs.itertuples(index=False)
    ]
    return inputs, pd.DataFrame(rows).iloc[:, :4]
