"""Coverage planner: strip decomposition, shape efficiency and the time budget of a farm.

The cable can only work a rectangle of one span's depth: the Anchor sits on one side of a band
of height ``L`` (the span), the Main Unit on the other, and both step along the band while the
carriage works strip after strip. The planner (paper sec:strip, spec models.md §14)

1. rotates a field by ``-θ`` so that the bands run along x,
2. tiles its bounding box with ``n = ceil(h / L)`` bands of height ``L``,
3. intersects each band with the field; every polygonal part of an intersection is a
   **piece**, one Anchor placement, billed over its x-extent (the length the pair of modules
   must travel along the band),
4. measures the shape efficiency ``η = A / Σ_pieces (L · x-extent)`` (paper eq:eta-shape,
   capped at 1),

and keeps the best of 12 orientations 0°, 15°, ..., 165° (the first maximum). Every step is a
vectorised shapely 2 call over all (field, orientation, span) combinations at once, so the
whole corpus at four spans is one pass (see ``benchmarks/bench_layout.py``).

The time budget of a farm (paper fig:f11) adds operation, setup and the road tour between the
fields, in the paper's accounting (decision D-12) or per round from the screening model's
speed and setup time.
"""

from __future__ import annotations

import json
from collections.abc import Sequence
from dataclasses import dataclass
from functools import cache
from typing import Literal

import numpy as np
import pandas as pd
import shapely
from numpy.typing import ArrayLike, NDArray
from shapely.geometry import LineString, MultiLineString

from ctlib import fields_io, screening
from ctlib.data import data_path
from ctlib.errors import ParameterError
from ctlib.params import ReferenceParams
from ctlib.params import reference as reference_params
from ctlib.validation import as_scalar, check_in_range, check_nonnegative, check_positive

__all__ = [
    "ANGLES_DEG",
    "CLASS_COLORS",
    "CLASS_DESCRIPTIONS",
    "CLASS_SHORT_NAMES",
    "EXAMPLE_FIELDS",
    "EXTENT_TOLERANCE_M",
    "HEADLINE_KEYS",
    "OFF_REFERENCE_SPANS_M",
    "ORIGINAL_STUDY_TOUR_M",
    "PAPER_BUDGET",
    "PLAN_COLORS",
    "SCREENING_DEFAULT_ETA",
    "SHAPE_CLASSES",
    "SWEEP_SPANS_M",
    "BestPlan",
    "CorpusAnalysis",
    "StripGrid",
    "StripPlan",
    "best_orientation",
    "class_statistics",
    "corpus_analysis",
    "corpus_table",
    "eta_class_table",
    "eta_grid",
    "farm_summary",
    "farm_table",
    "farm_tour",
    "off_reference_cases",
    "plan",
    "reference_farm",
    "repairs_table",
    "summary",
    "time_budget",
]

#: The 12 candidate sweep orientations of sec:strip. [deg]
ANGLES_DEG: NDArray[np.float64] = 15.0 * np.arange(12)
#: Corpus classes in the order of tab:corpus.
SHAPE_CLASSES = ("rectangle", "L_shape", "irregular_convex", "irregular_concave", "real_shape")
#: Smallest intersection part counted as a piece. [m²]
MIN_PIECE_AREA_M2 = 1e-6
#: Absolute tolerance on a field's extent when counting bands (h / L) and rounds
#: (x-extent / w). [m] A field read in longitude/latitude and projected to metres carries
#: projection and round-trip noise of ~1e-8 to 1e-7 m in its extent, so an extent that is an
#: exact multiple of the span or the strip width came out a hair above it and the relative
#: guard of 1e-9 it replaced counted an extra, empty band (a sliver piece) or round. 1 cm is
#: far above that noise and far below any span or strip width; the last band or round absorbs
#: the remainder up to it.
EXTENT_TOLERANCE_M = 0.01

#: Constants of the paper's time-budget accounting (original study, decision D-12) [orig].
PAPER_BUDGET: dict[str, float] = {
    "swath_m": 2.0,  # worked width per pass of the budget [m]
    "work_speed_m_per_h": 3000.0,  # working speed of the budget [m/h]
    "setup_h_per_field": 0.5,  # bringing both modules to a field [h]
    "setup_h_per_piece": 0.05,  # one Anchor placement [h]
    "transit_speed_m_per_h": 6000.0,  # road speed between fields [m/h]
}

#: Colours of the strip-plan drawings (fig:f10): field green, cable lay red.
PLAN_COLORS: dict[str, str] = {"outline": "#009E73", "piece": "#009E73", "cable_lay": "#D62728"}
#: One colour per corpus class (fig:f9), colour-blind-safe.
CLASS_COLORS: dict[str, str] = {
    "rectangle": "#0072B2",
    "L_shape": "#56B4E9",
    "irregular_convex": "#E69F00",
    "irregular_concave": "#D55E00",
    "real_shape": "#CC79A7",
}

Geoms = NDArray[np.object_]


#: Largest number of strips per field :func:`eta_grid` accepts (work limit).
MAX_STRIPS_PER_FIELD = 20_000


def _as_geoms(polygons: object) -> Geoms:
    if isinstance(polygons, pd.DataFrame):
        polygons = polygons["geometry"].to_numpy()
    elif isinstance(polygons, pd.Series):
        polygons = polygons.to_numpy()
    arr = np.atleast_1d(np.asarray(polygons, dtype=object))
    ok = shapely.is_geometry(arr)
    if not ok.all() or arr.ndim != 1:
        raise ParameterError("polygons: expected a 1-d sequence of shapely polygons")
    kinds = shapely.get_type_id(arr)
    if not np.isin(kinds, (3, 6)).all():
        raise ParameterError("polygons: every geometry must be a Polygon or MultiPolygon")
    if not shapely.is_valid(arr).all():
        bad = int(np.flatnonzero(~shapely.is_valid(arr))[0])
        raise ParameterError(
            f"polygons[{bad}]: invalid polygon ({shapely.is_valid_reason(arr[bad])}); "
            "read files with ctlib.fields_io.read_fields, which repairs or rejects them"
        )
    area = shapely.area(arr)
    if (area <= 0).any():
        raise ParameterError(
            f"polygons[{int(np.flatnonzero(area <= 0)[0])}]: zero area; a field needs area > 0 m²"
        )
    return arr


def _rotate(geoms: Geoms, angles_deg: NDArray[np.float64]) -> Geoms:
    """Rotate each geometry by ``-angle`` about its own centroid (vectorised)."""
    centroids = shapely.get_coordinates(shapely.centroid(geoms))
    xy, index = shapely.get_coordinates(geoms, return_index=True)
    theta = -np.deg2rad(angles_deg)[index]
    dx, dy = xy[:, 0] - centroids[index, 0], xy[:, 1] - centroids[index, 1]
    c, s = np.cos(theta), np.sin(theta)
    rotated = np.column_stack(
        [centroids[index, 0] + c * dx - s * dy, centroids[index, 1] + s * dx + c * dy]
    )
    return shapely.set_coordinates(shapely.from_wkb(shapely.to_wkb(geoms)), rotated)


@dataclass(frozen=True, eq=False)
class _Pieces:
    """All pieces of a batch of (geometry, span) decompositions, in the strip frame."""

    owner: NDArray[np.intp]  # index of the decomposition each piece belongs to
    band: NDArray[np.intp]  # band number within its decomposition
    geoms: Geoms  # piece polygons (rotated frame)
    x_extent_m: NDArray[np.float64]  # billed length of each piece
    band_mid_y_m: NDArray[np.float64]  # mid-line of the band (rotated frame)


def _count(extent_m: NDArray[np.float64], step_m: ArrayLike) -> NDArray[np.float64]:
    """Bands or rounds of width ``step_m`` that cover ``extent_m``: ceil((h - tol) / L), >= 1.

    An extent at most :data:`EXTENT_TOLERANCE_M` above a whole number of steps counts that
    whole number (projection noise of a lon/lat field is not an extra band or round).
    """
    return np.maximum(1, np.ceil((extent_m - EXTENT_TOLERANCE_M) / step_m))


def _decompose(rotated: Geoms, span_m: NDArray[np.float64]) -> _Pieces:
    """Tile each rotated geometry with bands of its span and cut it into pieces."""
    bounds = shapely.bounds(rotated)
    minx, miny, maxx, maxy = bounds.T
    n_bands = _count(maxy - miny, span_m).astype(np.intp)
    owner = np.repeat(np.arange(len(rotated)), n_bands)
    # band number within each decomposition: 0..n-1
    band = np.arange(owner.size) - np.repeat(np.cumsum(n_bands) - n_bands, n_bands)
    lo = miny[owner] + band * span_m[owner]
    # the last band reaches the field's top: it absorbs a remainder within the tolerance
    hi = np.where(band == n_bands[owner] - 1, maxy[owner], lo + span_m[owner])
    bands = shapely.box(minx[owner], lo, maxx[owner], hi)
    cut = shapely.intersection(bands, rotated[owner])
    parts, part_of = shapely.get_parts(cut, return_index=True)
    keep = (shapely.get_type_id(parts) == 3) & (shapely.area(parts) > MIN_PIECE_AREA_M2)
    parts, part_of = parts[keep], part_of[keep]
    pb = shapely.bounds(parts)
    return _Pieces(
        owner=owner[part_of],
        band=band[part_of],
        geoms=parts,
        x_extent_m=pb[:, 2] - pb[:, 0],
        band_mid_y_m=0.5 * (lo + hi)[part_of],
    )


@dataclass(frozen=True, eq=False)
class StripGrid:
    """Strip decompositions of fields x orientations x spans (from :func:`eta_grid`).

    Every array has shape ``(n_fields, n_angles, n_spans)``.
    """

    angles_deg: NDArray[np.float64]
    """Orientations evaluated. [deg]"""
    spans_m: NDArray[np.float64]
    """Cable spans evaluated. [m]"""
    area_m2: NDArray[np.float64]
    """Field area (broadcast). [m²]"""
    eta: NDArray[np.float64]
    """Shape efficiency A / Σ L·x-extent, capped at 1 (eq:eta-shape). [-]"""
    pieces: NDArray[np.int64]
    """Number of pieces = Anchor placements. [-]"""
    billed_length_m: NDArray[np.float64]
    """Σ x-extent of the pieces (the carriage's band mid-line path at that plan). [m]"""

    def best_index(self) -> NDArray[np.intp]:
        """Index of the best orientation per (field, span): the first maximum of η."""
        return np.argmax(self.eta, axis=1)

    def best(self, field: str = "eta") -> NDArray:
        """A field of the grid at the best orientation, shape ``(n_fields, n_spans)``."""
        values = getattr(self, field) if field != "angle_deg" else None
        idx = self.best_index()[:, None, :]
        if values is None:
            return self.angles_deg[idx[:, 0, :]]
        return np.take_along_axis(values, idx, axis=1)[:, 0, :]


def _check_work(geoms: object, span_m: float, name: str) -> None:
    """Work limit before any work.

    A span far below the field size means millions of strip cells (a 1 mm span once ran for ever).
    """
    extent_m = max(
        (float(np.hypot(g.bounds[2] - g.bounds[0], g.bounds[3] - g.bounds[1])) for g in geoms),
        default=0.0,
    )
    if extent_m / span_m > MAX_STRIPS_PER_FIELD:
        raise ParameterError(
            f"{name}: value {span_m:g} m would cut a {extent_m:,.0f} m field into more than "
            f"{MAX_STRIPS_PER_FIELD:,} strips; the span must be at least "
            f"{extent_m / MAX_STRIPS_PER_FIELD:.3g} m for these fields"
        )


def eta_grid(
    polygons: object,
    angles_deg: ArrayLike = ANGLES_DEG,
    spans_m: ArrayLike = 50.0,
) -> StripGrid:
    """Shape efficiency of every field at every orientation and span, in one vectorised pass.

    Implements sec:strip and eq:eta-shape: η(θ, L) = min(A / Σ_pieces L·x-extent, 1).

    Parameters
    ----------
    polygons : sequence of shapely polygons, or a fields DataFrame with a ``geometry`` column
        Valid fields in metres (see :func:`ctlib.fields_io.read_fields`).
    angles_deg : array_like
        Sweep orientations θ, at least one, in [-360, 360]. [deg]
    spans_m : array_like
        Cable spans L, at least one, > 0 (and not so small that a field needs more than
        :data:`MAX_STRIPS_PER_FIELD` strips). [m]

    Returns
    -------
    StripGrid
        Arrays of shape (fields, angles, spans).

    Examples
    --------
    >>> from shapely.geometry import box
    >>> g = eta_grid([box(0, 0, 100, 100)], spans_m=[50, 30])
    >>> g.eta[0, 0].round(3).tolist(), g.pieces[0, 0].tolist()
    ([1.0, 0.833], [2, 4])
    """
    geoms = _as_geoms(polygons)
    angles = np.atleast_1d(check_in_range("angles_deg", angles_deg, -360.0, 360.0, unit="deg"))
    spans = np.atleast_1d(check_positive("spans_m", spans_m, unit="m"))
    if angles.ndim != 1 or spans.ndim != 1:
        raise ParameterError("angles_deg and spans_m must be scalars or 1-d arrays")
    for name, values in (("angles_deg", angles), ("spans_m", spans)):
        if values.size == 0:
            raise ParameterError(f"{name}: got an empty array; at least one value is required")
    nf, na, ns = len(geoms), len(angles), len(spans)
    _check_work(geoms, float(spans.min()), "spans_m")
    # One rotated copy per (field, angle); the spans share it.
    rot = _rotate(np.repeat(geoms, na), np.tile(angles, nf))
    rot_all = np.repeat(rot, ns)
    span_all = np.tile(spans, nf * na)
    pieces = _decompose(rot_all, span_all)
    n = nf * na * ns
    billed = np.bincount(pieces.owner, weights=pieces.x_extent_m, minlength=n)
    count = np.bincount(pieces.owner, minlength=n)
    area = np.repeat(shapely.area(geoms), na * ns)
    eta = np.minimum(area / (span_all * billed), 1.0)
    shape = (nf, na, ns)
    return StripGrid(
        angles_deg=angles,
        spans_m=spans,
        area_m2=area.reshape(shape),
        eta=eta.reshape(shape),
        pieces=count.reshape(shape),
        billed_length_m=billed.reshape(shape),
    )


@dataclass(frozen=True, eq=False)
class StripPlan:
    """One field's strip plan at one orientation and span (from :func:`plan`)."""

    angle_deg: float
    """Sweep orientation θ. [deg]"""
    span_m: float
    """Cable span L. [m]"""
    strip_width_m: float
    """Worked width of one round w. [m]"""
    area_m2: float
    """Field area. [m²]"""
    eta: float
    """Shape efficiency (eq:eta-shape). [-]"""
    pieces: Geoms
    """Piece polygons in the field's own frame (one Anchor placement each)."""
    band: NDArray[np.intp]
    """Band number of each piece. [-]"""
    x_extent_m: NDArray[np.float64]
    """Billed length of each piece. [m]"""
    rounds: NDArray[np.int64]
    """Rounds per piece, ceil(x-extent / w). [-]"""
    cable_lay: MultiLineString
    """Mid-line across each piece along the band (length = x-extent), in the field's frame
    (the lines of fig:f10; the carriage mid-line path of fig:f12)."""

    @property
    def n_pieces(self) -> int:
        """Anchor placements of the plan [-]."""
        return len(self.pieces)

    @property
    def billed_length_m(self) -> float:
        """Σ x-extent [m]."""
        return float(self.x_extent_m.sum())

    @property
    def n_rounds(self) -> int:
        """Σ rounds [-]."""
        return int(self.rounds.sum())


def plan(
    polygon: object,
    angle_deg: float = 0.0,
    span_m: float = 50.0,
    strip_width_m: float = 1.5,
) -> StripPlan:
    """Strip plan of one field, with the piece geometry and cable lay for drawing.

    Parameters
    ----------
    polygon : shapely Polygon or MultiPolygon
        Valid field in metres.
    angle_deg : float
        Sweep orientation θ. [deg]
    span_m : float
        Cable span L. [m]
    strip_width_m : float
        Worked width of one round w, for the round count. [m]
    """
    geoms = _as_geoms([polygon])
    angle = as_scalar(
        "angle_deg", check_in_range("angle_deg", angle_deg, -360.0, 360.0, unit="deg")
    )
    span = as_scalar("span_m", check_positive("span_m", span_m, unit="m"))
    width = as_scalar("strip_width_m", check_positive("strip_width_m", strip_width_m, unit="m"))
    _check_work(geoms, span, "span_m")
    rot = _rotate(geoms, np.array([angle]))
    pcs = _decompose(rot, np.array([span]))
    pb = shapely.bounds(pcs.geoms)
    # drawn along the middle of each piece's own y-range, so short pieces at a band's edge
    # get their line on the piece rather than on the band's centre line
    mid_y = 0.5 * (pb[:, 1] + pb[:, 3])
    lines = [
        LineString([(x0, y), (x1, y)]) for x0, x1, y in zip(pb[:, 0], pb[:, 2], mid_y, strict=True)
    ]
    # Rotate pieces and lines back about the same centroid (the field's).
    cx, cy = shapely.get_coordinates(shapely.centroid(geoms))[0]
    back = shapely.affinity.rotate
    pieces = np.array([back(g, angle, origin=(cx, cy)) for g in pcs.geoms], dtype=object)
    lay = MultiLineString([back(ln, angle, origin=(cx, cy)) for ln in lines])
    area = float(shapely.area(geoms[0]))
    billed = float(pcs.x_extent_m.sum())
    return StripPlan(
        angle_deg=angle,
        span_m=span,
        strip_width_m=width,
        area_m2=area,
        eta=min(area / (span * billed), 1.0),
        pieces=pieces,
        band=pcs.band,
        x_extent_m=pcs.x_extent_m,
        rounds=_count(pcs.x_extent_m, width).astype(np.int64),
        cable_lay=lay,
    )


@dataclass(frozen=True, eq=False)
class BestPlan:
    """Best orientation of each field at one span (from :func:`best_orientation`)."""

    angle_deg: NDArray[np.float64]
    """Best orientation θ*. [deg]"""
    eta: NDArray[np.float64]
    """η at θ*. [-]"""
    pieces: NDArray[np.int64]
    """Pieces at θ*. [-]"""
    eta_fixed: NDArray[np.float64]
    """η at the fixed orientation θ = 0 (what a planner without the sweep gets). [-]"""


def best_orientation(
    polygons: object, span_m: float = 50.0, angles_deg: ArrayLike = ANGLES_DEG
) -> BestPlan:
    """Best of the candidate orientations per field (first maximum of η), at one span.

    ``span_m`` is one positive number [m]; ``angles_deg`` at least one orientation [deg].
    """
    geoms = _as_geoms(polygons)
    span = as_scalar("span_m", check_positive("span_m", span_m, unit="m"))
    _check_work(geoms, span, "span_m")
    grid = eta_grid(geoms, angles_deg, [span])
    idx = grid.best_index()[:, 0]
    rows = np.arange(len(idx))
    zero = int(np.argmin(np.abs(grid.angles_deg)))
    return BestPlan(
        angle_deg=grid.angles_deg[idx],
        eta=grid.eta[rows, idx, 0],
        pieces=grid.pieces[rows, idx, 0],
        eta_fixed=grid.eta[:, zero, 0],
    )


def class_statistics(eta: ArrayLike, classes: Sequence[str]) -> pd.DataFrame:
    """Median, P10 and P90 of η per class (tab:eta-classes), numpy's linear percentiles.

    Returns a frame indexed by class (corpus order where known) with columns ``n``,
    ``median``, ``p10``, ``p90``.
    """
    frame = pd.DataFrame({"eta": np.asarray(eta, dtype=float), "cls": list(classes)})
    order = [c for c in SHAPE_CLASSES if c in set(frame["cls"])]
    order += sorted(set(frame["cls"]) - set(order))
    grouped = frame.groupby("cls")["eta"]
    out = pd.DataFrame(
        {
            "n": grouped.size(),
            "median": grouped.median(),
            "p10": grouped.quantile(0.10),
            "p90": grouped.quantile(0.90),
        }
    ).loc[order]
    out.index.name = "shape_class"
    return out


def farm_tour(
    polygons: object,
    legs_m: ArrayLike | None = None,
    depot_xy_m: tuple[float, float] | None = None,
) -> tuple[NDArray[np.intp], NDArray[np.float64]]:
    """Closed road tour depot → fields → depot.

    With ``legs_m`` (n + 1 road legs for the fields in the given order, the last one back to
    the depot) those lengths are used as given. Otherwise the tour is built nearest-neighbour
    from the depot over the straight-line distances between field centroids, which is a lower
    bound on the road distance.

    Parameters
    ----------
    polygons : fields
        Fields in metres.
    legs_m : array_like, optional
        Road legs. [m]
    depot_xy_m : (float, float), optional
        Depot position; default the centroid of the first field. [m]

    Returns
    -------
    order, legs_m : ndarray
        Visiting order (field indices) and the n + 1 leg lengths. [m]
    """
    geoms = _as_geoms(polygons)
    n = len(geoms)
    if legs_m is not None:
        legs = np.atleast_1d(check_nonnegative("legs_m", legs_m, unit="m"))
        if legs.shape != (n + 1,):
            raise ParameterError(
                f"legs_m: got {legs.size} legs for {n} fields; a closed tour needs {n + 1}"
            )
        return np.arange(n), legs
    xy = shapely.get_coordinates(shapely.centroid(geoms))
    here = xy[0] if depot_xy_m is None else np.asarray(depot_xy_m, dtype=float)
    depot = here.copy()
    left = list(range(n))
    order, legs = [], []
    while left:  # n is a farm's field count: a short loop of vectorised distance steps
        d = np.hypot(*(xy[left] - here).T)
        k = int(np.argmin(d))
        order.append(left.pop(k))
        legs.append(float(d[k]))
        here = xy[order[-1]]
    legs.append(float(np.hypot(*(here - depot))))
    return np.asarray(order, dtype=np.intp), np.asarray(legs)


def time_budget(
    area_m2: ArrayLike,
    eta: ArrayLike,
    pieces: ArrayLike,
    rounds: ArrayLike,
    tour_m: float,
    *,
    mode: Literal["paper", "per_round"] = "paper",
    params: ReferenceParams | None = None,
    **paper_constants: float,
) -> dict[str, float]:
    """Season time budget of a farm: operation, setup and inter-field travel.

    ``mode="paper"`` (default, decision D-12) is the original study's accounting, with the
    constants of :data:`PAPER_BUDGET` (override by keyword)::

        operating_h = Σ (A / swath) / η / work_speed
        setup_h     = Σ (setup_h_per_field + setup_h_per_piece · pieces)

    ``mode="per_round"`` charges each round (one strip across the span) at the screening
    model's speed and setup time (``params``: span_m L, speed_ref_kmh v, op_time_ratio r_o,
    setup_time_s t_s)::

        operating_h = Σ rounds · L / v / r_o,   setup_h = Σ rounds · t_s

    Travel is the closed tour at the transit speed in both modes.

    Parameters
    ----------
    area_m2, eta, pieces, rounds : array_like
        Per field: area [m²], best-orientation η [-], pieces [-] and rounds [-] at θ*.
    tour_m : float
        Closed-tour length. [m]
    mode : {"paper", "per_round"}
    params : ReferenceParams, optional
        Screening parameters (default the reference).

    Returns
    -------
    dict
        ``operating_h``, ``setup_h``, ``travel_h``, ``total_h`` [h], ``setup_share``
        [-], ``operating_to_setup`` and ``operating_to_travel`` [-].
    """
    unknown = set(paper_constants) - set(PAPER_BUDGET)
    if unknown:
        raise ParameterError(f"unknown time-budget constant(s) {sorted(unknown)}")
    k = {**PAPER_BUDGET, **paper_constants}
    for name, value in k.items():
        check_positive(name, value)
    area = check_positive("area_m2", area_m2, unit="m2")
    eta_ = check_in_range("eta", eta, 0.0, 1.0, lower_inclusive=False)
    n_pieces = check_nonnegative("pieces", pieces)
    n_rounds = check_nonnegative("rounds", rounds)
    tour = as_scalar("tour_m", check_nonnegative("tour_m", tour_m, unit="m"))
    if mode == "paper":
        operating_h = float(np.sum(area / k["swath_m"] / eta_ / k["work_speed_m_per_h"]))
        setup_h = float(np.sum(k["setup_h_per_field"] + k["setup_h_per_piece"] * n_pieces))
    elif mode == "per_round":
        p = reference_params() if params is None else params
        speed_m_per_h = float(p.speed_ref_kmh) * 1e3
        operating_h = float(np.sum(n_rounds) * p.span_m / speed_m_per_h / p.op_time_ratio)
        setup_h = float(np.sum(n_rounds) * p.setup_time_s / 3600.0)
    else:
        raise ParameterError(f"mode: got {mode!r}; allowed are 'paper' and 'per_round'")
    travel_h = tour / k["transit_speed_m_per_h"]
    total_h = operating_h + setup_h + travel_h
    return {
        "operating_h": operating_h,
        "setup_h": setup_h,
        "travel_h": travel_h,
        "total_h": total_h,
        "setup_share": setup_h / total_h,
        "operating_to_setup": operating_h / setup_h if setup_h > 0 else np.inf,
        "operating_to_travel": operating_h / travel_h if travel_h > 0 else np.inf,
    }


def farm_summary(
    fields: pd.DataFrame,
    *,
    span_m: float | None = None,
    strip_width_m: float | None = None,
    legs_m: ArrayLike | None = None,
    params: ReferenceParams | None = None,
) -> tuple[pd.DataFrame, pd.DataFrame]:
    """Plan every field of a farm at its best orientation and budget the season.

    Parameters
    ----------
    fields : DataFrame
        From :func:`ctlib.fields_io.read_fields` (``geometry`` in metres). If ``legs_m`` is
        not given and the frame's ``attrs`` carry ``road_legs_m``, those road legs are used;
        otherwise a nearest-neighbour tour between centroids.
    span_m, strip_width_m : float, optional
        Cable span L and strip width w (default the reference parameters). [m]
    legs_m : array_like, optional
        Closed-tour road legs, n + 1 values. [m]
    params : ReferenceParams, optional
        Screening parameters (speed, setup time) of the per-round budget.

    Returns
    -------
    per_field, budget : DataFrame
        One row per field (area, θ*, η, pieces, rounds, η at θ = 0) and the budget in both
        accountings (rows ``paper``, ``per_round``).
    """
    p = reference_params() if params is None else params
    span = float(p.span_m if span_m is None else span_m)
    width = float(p.strip_width_m if strip_width_m is None else strip_width_m)
    geoms = _as_geoms(fields)
    best = best_orientation(geoms, span)
    rounds = np.array(
        [plan(g, a, span, width).n_rounds for g, a in zip(geoms, best.angle_deg, strict=True)],
        dtype=np.int64,
    )
    if legs_m is None:
        legs_m = fields.attrs.get("road_legs_m")
    order, legs = farm_tour(geoms, legs_m)
    per_field = pd.DataFrame(
        {
            "shape_class": fields["shape_class"].to_numpy()
            if "shape_class" in fields
            else ["user"] * len(geoms),
            "area_ha": shapely.area(geoms) / 1e4,
            "best_angle_deg": best.angle_deg,
            "eta": best.eta,
            "eta_theta0": best.eta_fixed,
            "pieces": best.pieces,
            "rounds": rounds,
            "tour_position": np.argsort(order) + 1,
        },
        index=fields.index,
    )
    budget = pd.DataFrame(
        {
            mode: time_budget(
                per_field["area_ha"].to_numpy() * 1e4,
                best.eta,
                best.pieces,
                rounds,
                float(legs.sum()),
                mode=mode,
                params=p.replace(span_m=span, strip_width_m=width),
            )
            for mode in ("paper", "per_round")
        }
    ).T
    budget.index.name = "accounting"
    budget.attrs["tour_m"] = float(legs.sum())
    return per_field, budget


# ----------------------------------------------------------------------------------------------
# The chapter's numbers and tables (notebooks/06_layout)
# ----------------------------------------------------------------------------------------------

#: The flat shape efficiency screening studies use and the paper criticises. [-]
SCREENING_DEFAULT_ETA = 0.85
#: Spans of the chapter's span sweep (the reference span is added). [m]
SWEEP_SPANS_M: tuple[float, ...] = (30.0, 50.0, 75.0, 100.0)
#: Spans of the off-reference regression rows. [m]
OFF_REFERENCE_SPANS_M: tuple[float, ...] = (20.0, 80.0, 150.0)
#: Closed tour of the original study's farm, whose fields all share one origin (D-13). [m]
ORIGINAL_STUDY_TOUR_M = 508.0
#: The three corpus fields whose strip plans the chapter draws.
EXAMPLE_FIELDS: tuple[str, ...] = ("field_001", "field_011", "field_031")
#: One-line description of each corpus class (the rectangles' aspect range is added).
CLASS_DESCRIPTIONS: dict[str, str] = {
    "L_shape": "rectangle with one corner removed",
    "irregular_convex": "random star-shaped n-gon, n = 6-11, nearly convex",
    "irregular_concave": "notched star-shaped n-gon, n = 8-15; 10 with 1-2 round obstacles",
    "real_shape": "river-edge strip, road frontage, pentagon, quarter circle, two-lobe peanut",
}
#: Headline quantity of the chapter -> key of :func:`summary` (the notebook's last table).
HEADLINE_KEYS: dict[str, str] = {
    "corpus_nominal_ha": "nominal_ha",
    "corpus_valid_ha": "valid_ha",
    "median_eta_L50": "median_eta_frac",
    "median_eta_L30": "median_L30_eta_frac",
    "median_eta_L75": "median_L75_eta_frac",
    "median_eta_L100": "median_L100_eta_frac",
    "median_eta_L_shape": "median_L_eta_frac",
    "median_eta_real_shape": "median_real_eta_frac",
    "median_eta_convex": "median_convex_eta_frac",
    "median_eta_concave": "median_concave_eta_frac",
    "throughput_at_default_eta": "tp_default_dec_per_day",
    "throughput_at_median_eta": "tp_median_dec_per_day",
    "farm_operating_h": "op_h",
    "farm_setup_h": "setup_h",
    "farm_travel_h": "travel_h",
    "farm_setup_share": "setup_share_frac",
    "farm_per_round_operating_h": "round_op_h",
    "farm_per_round_setup_h": "round_setup_h",
}
#: Short name of each shape class in the summary keys and the ledger ids (``n_rect_fields``,
#: ``lay_eta_rect_median``); the audit reads it from here.
CLASS_SHORT_NAMES = {
    "rectangle": "rect",
    "L_shape": "L",
    "real_shape": "real",
    "irregular_convex": "convex",
    "irregular_concave": "concave",
}


@dataclass(frozen=True, eq=False)
class CorpusAnalysis:
    """The bundled corpus planned at the chapter's spans (from :func:`corpus_analysis`)."""

    fields: pd.DataFrame
    """The corpus (:func:`ctlib.fields_io.corpus`)."""
    grid: StripGrid
    """All fields x :data:`ANGLES_DEG` x spans (:data:`SWEEP_SPANS_M` and the span)."""
    span_m: float
    """Span of the best-orientation columns below. [m]"""
    best_eta: NDArray[np.float64]
    """Best-orientation η per field at ``span_m``. [-]"""
    best_angle_deg: NDArray[np.float64]
    """Best orientation per field at ``span_m``. [deg]"""
    eta_fixed: NDArray[np.float64]
    """η at θ = 0 per field at ``span_m``. [-]"""
    stats: pd.DataFrame
    """:func:`class_statistics` of ``best_eta``."""
    stats_fixed: pd.DataFrame
    """:func:`class_statistics` of ``eta_fixed``."""
    median_by_span: dict[float, float]
    """Corpus median of the best-orientation η per span. [m] -> [-]"""


def corpus_analysis(span_m: float = 50.0) -> CorpusAnalysis:
    """Plan the bundled corpus (:func:`ctlib.fields_io.corpus`) at every orientation.

    At the spans :data:`SWEEP_SPANS_M` plus ``span_m``; best orientation and class statistics at
    ``span_m`` [m]. One :func:`eta_grid` pass.
    """
    span = as_scalar("span_m", check_positive("span_m", span_m, unit="m"))
    return _corpus_analysis(float(span))


@cache
def _corpus_analysis(span_m: float) -> CorpusAnalysis:
    fields = fields_io.corpus()
    classes = fields["shape_class"]
    grid = eta_grid(fields, ANGLES_DEG, np.union1d(SWEEP_SPANS_M, [span_m]))
    k = int(np.flatnonzero(grid.spans_m == span_m)[0])
    best_eta = grid.best("eta")[:, k]
    eta_fixed = grid.eta[:, 0, k]
    return CorpusAnalysis(
        fields=fields,
        grid=grid,
        span_m=span_m,
        best_eta=best_eta,
        best_angle_deg=grid.best("angle_deg")[:, k],
        eta_fixed=eta_fixed,
        stats=class_statistics(best_eta, classes),
        stats_fixed=class_statistics(eta_fixed, classes),
        median_by_span={
            float(L): float(np.median(grid.best("eta")[:, i])) for i, L in enumerate(grid.spans_m)
        },
    )


def reference_farm(params: ReferenceParams | None = None) -> tuple[pd.DataFrame, pd.DataFrame]:
    """:func:`farm_summary` of the bundled five-field farm (:func:`ctlib.fields_io.farm`)."""
    return farm_summary(fields_io.farm(), params=reference_params() if params is None else params)


def summary(params: ReferenceParams | None = None) -> dict[str, float | int]:
    """Every number the field-geometry chapter quotes, units in the keys.

    Parameters
    ----------
    params : ReferenceParams, optional
        Scalar parameter set (default: the reference): span, strip width, speed, setup time.

    Returns
    -------
    dict
        * corpus: ``n_fields``, ``n_repaired``, ``n_holes_drawn``, ``n_holes_kept``;
          ``nominal_ha``, ``valid_ha``, ``mean_ha`` [ha];
        * planner: ``span_m``, ``span_lo_m``, ``span_hi_m``, ``strip_width_m`` [m];
          ``n_angles``, ``angle_first_deg``, ``angle_last_deg``, ``angle_step_deg`` [deg];
        * shape efficiency η = min(A / Σ L ℓ_i, 1) at the best orientation [-]:
          ``median_eta_frac`` (corpus), ``median_<class>_eta_frac`` (class medians),
          ``median_L<span>_eta_frac`` (corpus median per sweep span), ``default_eta_frac``,
          ``eta_gap_frac``; the losses ``L_penalty_pts``, ``convex_concave_pts``,
          ``loss_<class>_pts`` (best orientation against θ = 0) and their mean
          ``fixed_loss_mean_pts`` [percentage points]; ``n_<class>_fields`` per class;
        * screening throughput at η = 1, the default and the median, ``tp_*_dec_per_day``
          [dec/day], ``tp_loss_pct`` [%];
        * the five-field farm: ``farm_ha`` [ha], ``n_farm_pieces``, ``n_farm_rounds``,
          ``tour_m`` [m]; paper accounting ``op_h``, ``setup_h``, ``travel_h``, ``total_h``
          [h], ``setup_share_pct``, ``zero_setup_gain_pct`` [%], ``setup_share_frac``,
          ``op_to_setup_ratio``, ``op_to_travel_ratio`` [-]; per-round accounting
          ``round_op_h``, ``round_setup_h``, ``round_total_h`` [h], ``round_setup_share_pct``
          [%], ``round_op_to_setup_ratio`` [-];
        * inputs restated: ``speed_ref_kmh``, ``setup_time_s``, ``op_time_ratio``; the paper
          budget's constants ``paper_swath_m``, ``paper_speed_kmh``, ``transit_kmh``,
          ``paper_setup_field_h``, ``paper_setup_piece_min``, and ``orig_tour_h`` (the
          original study's tour at the transit speed).
    """
    p = reference_params() if params is None else params
    if not isinstance(p, ReferenceParams):
        raise ParameterError(f"params: expected a ReferenceParams, got {type(p).__name__}")
    if p.shape != ():
        raise ParameterError(f"summary: the parameter set must be scalar, got shape {p.shape}")
    c = corpus_analysis(float(p.span_m))
    fields, stats, fixed = c.fields, c.stats, c.stats_fixed
    median = float(np.median(c.best_eta))
    tp = {
        eta: float(screening.evaluate(p.replace(shape_efficiency=eta)).decares_per_day_offgrid)
        for eta in (1.0, SCREENING_DEFAULT_ETA, median)
    }
    farm_fields, budget = reference_farm(p)
    paper_b, round_b = budget.loc["paper"], budget.loc["per_round"]
    drawn = json.loads(data_path(fields_io.CORPUS_FILE).read_text())["features"]
    out: dict[str, float | int] = {
        "n_fields": len(fields),
        "nominal_ha": float(fields["nominal_area_ha"].sum()),
        "valid_ha": float(fields["area_ha"].sum()),
        "mean_ha": float(fields["nominal_area_ha"].mean()),
        "n_repaired": len(fields.attrs["repairs"]),
        "n_holes_drawn": sum(len(f["geometry"]["coordinates"]) - 1 for f in drawn),
        "n_holes_kept": int(sum(len(getattr(g, "interiors", [])) for g in fields["geometry"])),
        "span_m": float(p.span_m),
        "n_angles": len(ANGLES_DEG),
        "angle_first_deg": float(ANGLES_DEG[0]),
        "angle_last_deg": float(ANGLES_DEG[-1]),
        "angle_step_deg": float(ANGLES_DEG[1] - ANGLES_DEG[0]),
        "span_lo_m": SWEEP_SPANS_M[0],
        "span_hi_m": SWEEP_SPANS_M[-1],
        "median_eta_frac": median,
        "default_eta_frac": SCREENING_DEFAULT_ETA,
        "eta_gap_frac": SCREENING_DEFAULT_ETA - median,
        "L_penalty_pts": float(100 * (1 - stats.loc["L_shape", "median"])),
        "rect_L_penalty_pts": float(
            100 * (stats.loc["rectangle", "median"] - stats.loc["L_shape", "median"])
        ),
        "convex_concave_pts": float(
            100
            * (stats.loc["irregular_convex", "median"] - stats.loc["irregular_concave", "median"])
        ),
    }
    for cls, short in CLASS_SHORT_NAMES.items():
        out[f"median_{short}_eta_frac"] = float(stats.loc[cls, "median"])
        out[f"p10_{short}_eta_frac"] = float(stats.loc[cls, "p10"])
        out[f"p90_{short}_eta_frac"] = float(stats.loc[cls, "p90"])
        out[f"n_{short}_fields"] = int((fields["shape_class"] == cls).sum())
    losses = [
        100 * (stats.loc[cls, "median"] - fixed.loc[cls, "median"])
        for cls in ("irregular_convex", "irregular_concave", "real_shape")
    ]
    for cls, loss in zip(("convex", "concave", "real"), losses, strict=True):
        out[f"loss_{cls}_pts"] = float(loss)
    out["fixed_loss_mean_pts"] = float(np.mean(losses))
    for span, value in c.median_by_span.items():
        out[f"median_L{span:g}_eta_frac"] = value
    out.update(
        {
            "tp_one_dec_per_day": tp[1.0],
            "tp_default_dec_per_day": tp[SCREENING_DEFAULT_ETA],
            "tp_median_dec_per_day": tp[median],
            "tp_loss_pct": 100 * (1 - tp[median] / tp[SCREENING_DEFAULT_ETA]),
            "tp_loss_dec_per_day": tp[SCREENING_DEFAULT_ETA] - tp[median],
            "farm_ha": float(farm_fields["area_ha"].sum()),
            "n_farm_pieces": int(farm_fields["pieces"].sum()),
            "n_farm_rounds": int(farm_fields["rounds"].sum()),
            "tour_m": float(budget.attrs["tour_m"]),
            "op_h": float(paper_b["operating_h"]),
            "setup_h": float(paper_b["setup_h"]),
            "travel_h": float(paper_b["travel_h"]),
            "total_h": float(paper_b["total_h"]),
            "setup_share_frac": float(paper_b["setup_share"]),
            "setup_share_pct": float(100 * paper_b["setup_share"]),
            "op_to_setup_ratio": float(paper_b["operating_to_setup"]),
            "op_to_travel_ratio": float(paper_b["operating_to_travel"]),
            "zero_setup_gain_pct": float(
                100 * (paper_b["total_h"] / (paper_b["total_h"] - paper_b["setup_h"]) - 1)
            ),
            "round_op_h": float(round_b["operating_h"]),
            "round_setup_h": float(round_b["setup_h"]),
            "round_total_h": float(round_b["total_h"]),
            "round_setup_share_pct": float(100 * round_b["setup_share"]),
            "round_op_to_setup_ratio": float(round_b["operating_to_setup"]),
            "strip_width_m": float(p.strip_width_m),
            "speed_ref_kmh": float(p.speed_ref_kmh),
            "setup_time_s": float(p.setup_time_s),
            "op_time_ratio": float(p.op_time_ratio),
            "paper_swath_m": PAPER_BUDGET["swath_m"],
            "paper_speed_kmh": PAPER_BUDGET["work_speed_m_per_h"] / 1e3,
            "paper_setup_field_h": PAPER_BUDGET["setup_h_per_field"],
            "paper_setup_piece_min": 60 * PAPER_BUDGET["setup_h_per_piece"],
            "transit_kmh": PAPER_BUDGET["transit_speed_m_per_h"] / 1e3,
            "orig_tour_h": ORIGINAL_STUDY_TOUR_M / PAPER_BUDGET["transit_speed_m_per_h"],
        }
    )
    return out


def corpus_table() -> pd.DataFrame:
    """The corpus by class (tab:corpus): count, description, area range and total [ha]."""
    c = corpus_analysis()
    fields = c.fields
    classes = fields["shape_class"]
    bounds = np.array([g.bounds for g in fields.loc[classes == "rectangle", "geometry"]])
    aspect = (bounds[:, 3] - bounds[:, 1]) / (bounds[:, 2] - bounds[:, 0])
    descriptions = {
        "rectangle": f"axis-aligned, aspect 1:{aspect.min():.0f} to 1:{aspect.max():.0f}",
        **CLASS_DESCRIPTIONS,
    }
    by_class = fields.groupby("shape_class")["area_ha"]
    table = pd.DataFrame(
        {
            "n": by_class.size(),
            "description": pd.Series(descriptions),
            "area range [ha]": by_class.min().map("{:.2f}".format)
            + "–"
            + by_class.max().map("{:.2f}".format),
            "total [ha]": by_class.sum().map("{:.2f}".format),
        }
    ).loc[list(SHAPE_CLASSES)]
    table.index.name = "class"
    return table


def repairs_table() -> pd.DataFrame:
    """The corpus fields the reader repaired, indexed by field id.

    Reason, method, ring areas and repaired area [m²].
    """
    c = corpus_analysis()
    repairs = pd.DataFrame(c.fields.attrs["repairs"]).set_index("id")
    return repairs[["reason", "method", "rings_area_m2", "area_after_m2"]].rename(
        columns={"rings_area_m2": "ring areas [m²]", "area_after_m2": "repaired area [m²]"}
    )


def eta_class_table(params: ReferenceParams | None = None) -> pd.DataFrame:
    """Class statistics of the best-orientation η at the span of ``params`` (tab:eta-classes).

    ``n``, ``median``, ``P10``, ``P90`` and the median at θ = 0 [-].
    """
    p = reference_params() if params is None else params
    c = corpus_analysis(float(p.span_m))
    return pd.DataFrame(
        {
            "n": c.stats["n"],
            "median": c.stats["median"],
            "P10": c.stats["p10"],
            "P90": c.stats["p90"],
            "median at θ = 0": c.stats_fixed["median"],
        }
    )


def farm_table(params: ReferenceParams | None = None) -> pd.DataFrame:
    """The five-field farm per field (from :func:`reference_farm`).

    Class, area [ha], best orientation [deg], η [-], pieces and rounds.
    """
    farm_fields, _ = reference_farm(params)
    return farm_fields[["shape_class", "area_ha", "best_angle_deg", "eta", "pieces", "rounds"]]


def off_reference_cases() -> tuple[pd.DataFrame, pd.DataFrame]:
    """Inputs and outputs of the planner away from the reference span.

    Inputs: span [m], :data:`OFF_REFERENCE_SPANS_M`; outputs: corpus median and minimum of the
    best-orientation η [-].
    """
    inputs = pd.DataFrame({"span_m": list(OFF_REFERENCE_SPANS_M)})
    grid = eta_grid(fields_io.corpus(), ANGLES_DEG, inputs["span_m"].to_numpy())
    best = np.nanmax(np.asarray(grid.eta), axis=1)
    outputs = pd.DataFrame(
        {"eta_median": np.nanmedian(best, axis=0), "eta_min": np.nanmin(best, axis=0)}
    )
    return inputs, outputs
