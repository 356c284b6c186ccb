"""Reading field outlines from GeoJSON into a local metric frame, with validation and repair.

The coverage planner measures lengths and areas, so every polygon must be in metres and
valid before it is decomposed. :func:`read_fields` accepts

* files in projected metres (the bundled corpus declares ``"LOCAL_METRES"``; any projected
  CRS named in a ``crs`` member is honoured), and
* files in WGS84 longitude/latitude (the RFC 7946 default), which are projected with pyproj to
  a Lambert azimuthal equal-area frame centred on the farm, so areas are exact and lengths are
  distorted by less than a millionth over a few kilometres.

Invalid polygons are never measured silently:

* an unclosed ring is closed, with a logged warning;
* a self-intersecting outline, or an obstacle (hole) that crosses the outline, is repaired with
  ``buffer(0)`` (spec models.md §14; five corpus fields need it, decision D-45) when that
  keeps the region the rings describe (outline minus obstacles); if ``buffer(0)`` would drop
  part of the field (a figure-eight outline) the parts are kept with ``make_valid`` instead.
  Either way a warning is logged naming the field and both areas;
* a ring with fewer than three distinct points, a polygon of zero area, non-finite
  coordinates, a non-polygon geometry or a duplicated id raise
  :class:`~ctlib.errors.DataFileError` naming the field and the value.
"""

from __future__ import annotations

import json
import logging
from collections.abc import Iterable, Sequence
from functools import cache
from pathlib import Path
from typing import Any, Literal

import numpy as np
import pandas as pd
import shapely
from numpy.typing import NDArray
from pyproj import CRS, Transformer
from shapely.geometry import MultiPolygon, Polygon

from ctlib.data import data_path
from ctlib.errors import DataFileError

__all__ = [
    "CORPUS_FILE",
    "FARM_FILE",
    "LOCAL_CRS_NAMES",
    "corpus",
    "farm",
    "fields_from_geojson",
    "local_frame",
    "read_fields",
    "repair_polygon",
    "to_geojson",
]

log = logging.getLogger(__name__)

CORPUS_FILE = "fields/fields.geojson"
FARM_FILE = "fields/farm_5field.geojson"
#: ``crs`` names meaning "already in local metres, no geographic reference".
LOCAL_CRS_NAMES = ("LOCAL_METRES", "LOCAL_METERS", "LOCAL", "METRIC", "METRES", "METERS")
#: Smallest field area accepted. [m²]
MIN_AREA_M2 = 1.0
#: Relative area change beyond which buffer(0) is considered to mis-measure a field. [-]
REPAIR_AREA_RTOL = 1e-3

#: Largest latitude of a farm read as WGS84 without a crs member. [deg]
MAX_ABS_LAT_DEG = 80.0
#: Largest extent (longitude or latitude) of a farm read as WGS84 without a crs member. [deg]
MAX_FARM_SPAN_DEG = 0.5
#: Largest extent of a farm in metres, whatever its frame. [m]
MAX_FARM_EXTENT_M = 25_000.0
#: Largest field file read. [bytes]
MAX_FILE_BYTES = 64_000_000
#: Conversion-method words of equal-area projections (kept as they are).
_EQUAL_AREA_METHODS = (
    "equal area",
    "sinusoidal",
    "mollweide",
    "equal earth",
    "eckert iv",
    "eckert vi",
    "goode",
)
_BOMS = (
    (b"\xef\xbb\xbf", "utf-8"),
    (b"\xff\xfe\x00\x00", "utf-32-le"),
    (b"\x00\x00\xfe\xff", "utf-32-be"),
    (b"\xff\xfe", "utf-16-le"),
    (b"\xfe\xff", "utf-16-be"),
)

CrsLike = str | int | CRS | None


def _ring_coords(field_id: str, ring: Any, which: str) -> NDArray[np.float64]:
    """A ring as an (n, 2) float array, closed, with its defects reported or repaired."""
    try:
        xy = np.asarray(ring, dtype=float)
    except (TypeError, ValueError):
        raise DataFileError(f"{field_id}: {which} ring has non-numeric coordinates") from None
    if xy.ndim != 2 or xy.shape[1] < 2:
        raise DataFileError(
            f"{field_id}: {which} ring must be a list of [x, y] positions, got shape {xy.shape}"
        )
    xy = xy[:, :2]
    if not np.isfinite(xy).all():
        raise DataFileError(f"{field_id}: {which} ring has non-finite coordinates")
    distinct = np.unique(xy, axis=0)
    if len(distinct) < 3:
        raise DataFileError(
            f"{field_id}: {which} ring has {len(distinct)} distinct point(s); at least 3 are needed"
        )
    if not np.array_equal(xy[0], xy[-1]):
        log.warning(
            "%s: %s ring was not closed; closed it (GeoJSON rings must be)", field_id, which
        )
        xy = np.vstack([xy, xy[:1]])
    return xy


def _polygon_from_rings(field_id: str, rings: Sequence[Any]) -> Polygon:
    if not isinstance(rings, list | tuple):
        raise DataFileError(f"{field_id}: polygon coordinates must be a list of rings")
    if not rings:
        raise DataFileError(f"{field_id}: polygon has no rings")
    shell = _ring_coords(field_id, rings[0], "outer")
    holes = [_ring_coords(field_id, r, f"hole {i + 1}") for i, r in enumerate(rings[1:])]
    return Polygon(shell, holes)


def _geometry(field_id: str, geom: Any) -> Polygon | MultiPolygon:
    if not isinstance(geom, dict) or "type" not in geom:
        raise DataFileError(f"{field_id}: feature has no geometry")
    kind = geom["type"]
    coords = geom.get("coordinates")
    if kind == "Polygon":
        return _polygon_from_rings(field_id, coords or [])
    if kind == "MultiPolygon":
        if not isinstance(coords, list | tuple):
            raise DataFileError(f"{field_id}: MultiPolygon coordinates must be a list of polygons")
        if not coords:
            raise DataFileError(f"{field_id}: MultiPolygon has no parts")
        return MultiPolygon([_polygon_from_rings(field_id, part) for part in coords])
    raise DataFileError(
        f"{field_id}: geometry type {kind!r} is not a field outline; "
        "allowed are Polygon and MultiPolygon"
    )


def _intended_region(geom: Polygon | MultiPolygon) -> Any:
    """Region the rings describe: each outline (made valid) minus its obstacles."""
    parts = []
    for poly in getattr(geom, "geoms", [geom]):
        shell = shapely.make_valid(Polygon(poly.exterior))
        holes = [shapely.make_valid(Polygon(h)) for h in poly.interiors]
        parts.append(shell.difference(shapely.union_all(holes)) if holes else shell)
    return shapely.union_all(parts)


def _polygonal(geom: Any) -> Polygon | MultiPolygon:
    """Keep only the polygonal parts of a geometry (make_valid may add slivers of lines)."""
    polys = [g for g in shapely.get_parts(geom) if g.geom_type == "Polygon" and g.area > 0]
    if not polys:
        return Polygon()
    return polys[0] if len(polys) == 1 else MultiPolygon(polys)


def repair_polygon(
    field_id: str,
    geom: Polygon | MultiPolygon,
    repair: Literal["auto", "error"] = "auto",
    records: list[dict[str, Any]] | None = None,
) -> Polygon | MultiPolygon:
    """Return a valid version of ``geom``, or raise if it cannot be measured safely.

    Parameters
    ----------
    field_id : str
        Name used in messages.
    geom : Polygon or MultiPolygon
        Outline in metres.
    repair : {"auto", "error"}
        ``"auto"`` repairs invalid polygons (``buffer(0)``, or ``make_valid`` when
        ``buffer(0)`` would lose part of the field) with a logged warning; ``"error"``
        rejects any invalid polygon.
    records : list, optional
        Each repair appends a dict (``id``, ``reason``, ``method``, ``area_before_m2``,
        ``area_after_m2``) here, besides the logged warning.

    Raises
    ------
    DataFileError
        Invalid polygon with ``repair="error"``, or zero area (after repair).
    """
    if repair not in ("auto", "error"):
        raise DataFileError(f"repair: got {repair!r}; allowed are 'auto' and 'error'")
    if not geom.is_valid:
        reason = shapely.is_valid_reason(geom)
        if repair == "error":
            raise DataFileError(f"{field_id}: invalid polygon ({reason}); fix the outline")
        fixed = _polygonal(geom.buffer(0))
        intended = _polygonal(_intended_region(geom))
        lost_m2 = fixed.symmetric_difference(intended).area
        if lost_m2 > REPAIR_AREA_RTOL * max(intended.area, MIN_AREA_M2):
            log.warning(
                "%s: invalid polygon (%s); buffer(0) would keep %.1f m² of %.1f m², "
                "kept all %d part(s) with make_valid instead",
                field_id,
                reason,
                fixed.area,
                intended.area,
                len(shapely.get_parts(intended)),
            )
            fixed, method = intended, "make_valid"
        else:
            method = "buffer(0)"
            log.warning(
                "%s: invalid polygon (%s); repaired with buffer(0), area %.1f m²",
                field_id,
                reason,
                fixed.area,
            )
        if records is not None:
            records.append(
                {
                    "id": field_id,
                    "reason": reason.split("[")[0],
                    "method": method,
                    "rings_area_m2": _shoelace_area_m2(geom),
                    "area_after_m2": fixed.area,
                }
            )
        geom = fixed
    if geom.is_empty or geom.area < MIN_AREA_M2:
        raise DataFileError(
            f"{field_id}: polygon area {geom.area:.3g} m² is below the minimum "
            f"{MIN_AREA_M2:g} m² (zero-area or collapsed outline)"
        )
    return geom


def _shoelace_area_m2(geom: Polygon | MultiPolygon) -> float:
    """Outline area minus obstacle areas, each ring measured alone (as the file states it)."""
    total = 0.0
    for poly in getattr(geom, "geoms", [geom]):
        total += Polygon(poly.exterior).area - sum(Polygon(h).area for h in poly.interiors)
    return total


def _source_crs(collection: dict, crs: CrsLike, source: str) -> CRS | Literal["guess"] | None:
    """CRS of the file (None = local metres), from the argument or the ``crs`` member.

    Returns ``"guess"`` when neither is given: the caller then accepts WGS84 only if every
    coordinate is a plausible longitude/latitude over one farm (:func:`_check_lonlat`).
    """
    if crs is None:
        member = collection.get("crs")
        if member is None:
            return "guess"
        name = (member.get("properties") or {}).get("name") if isinstance(member, dict) else None
        if not name or not isinstance(name, str):
            raise DataFileError(
                f"{source}: crs member {member!r} has no properties.name; write it as "
                '"crs": {"type": "name", "properties": {"name": "EPSG:32636"}}'
            )
        crs = name
    if isinstance(crs, str) and crs.strip().upper() in LOCAL_CRS_NAMES:
        return None
    try:
        return CRS.from_user_input(crs)
    except Exception as exc:  # pyproj raises its own CRSError
        raise DataFileError(
            f"{source}: crs {crs!r} is not a coordinate reference system pyproj understands "
            f"({str(exc).splitlines()[0]}); use an EPSG code or one of {LOCAL_CRS_NAMES} for "
            "local metres"
        ) from None


def _declare_hint() -> str:
    return (
        'declare the frame with a GeoJSON crs member, e.g. "crs": {"type": "name", '
        '"properties": {"name": "EPSG:32636"}} (or "LOCAL_METRES" for plain local metres), '
        "or pass --crs to ctlib layout (crs= to read_fields)"
    )


def _check_lonlat(xy: NDArray[np.float64], source: str) -> None:
    """Refuse a file without ``crs`` unless it is plausibly lon/lat of one farm [deg]."""
    lon, lat = xy[:, 0], xy[:, 1]
    span_lon = float(np.ptp(lon)) if len(lon) else 0.0
    span_lat = float(np.ptp(lat)) if len(lat) else 0.0
    inside = (np.abs(lon) <= 180).all() and (np.abs(lat) <= MAX_ABS_LAT_DEG).all()
    if not inside or max(span_lon, span_lat) > MAX_FARM_SPAN_DEG:
        raise DataFileError(
            f"{source}: no crs member, and the coordinates (x {lon.min():.6g} to {lon.max():.6g}, "
            f"y {lat.min():.6g} to {lat.max():.6g}) are not the longitude/latitude of one farm "
            f"(|lat| <= {MAX_ABS_LAT_DEG:g}°, extent <= {MAX_FARM_SPAN_DEG:g}°); " + _declare_hint()
        )


def _preserves_area(src: CRS) -> bool:
    """Whether a projected CRS is an equal-area projection (by its conversion method)."""
    op = src.coordinate_operation
    method = (op.method_name if op is not None else "").lower()
    return any(key in method for key in _EQUAL_AREA_METHODS)


def local_frame(lon_deg: float, lat_deg: float) -> CRS:
    """Lambert azimuthal equal-area frame in metres centred on (lon, lat) [deg]."""
    return CRS.from_proj4(
        f"+proj=laea +lat_0={lat_deg:.8f} +lon_0={lon_deg:.8f} +x_0=0 +y_0=0 "
        "+ellps=WGS84 +units=m +no_defs"
    )


def _to_metres(
    geoms: NDArray[np.object_], src: CRS | Literal["guess"] | None, source: str = "GeoJSON"
) -> tuple[NDArray[np.object_], str]:
    """Geometries in metres and a description of the frame used.

    Local metres and equal-area projected metres are kept as they are; geographic
    coordinates and every other projected CRS (conformal ones such as UTM or Web Mercator
    scale areas by k², up to ×4 at 60° for Web Mercator) are re-projected to a Lambert
    azimuthal equal-area frame centred on the farm.
    """
    xy = shapely.get_coordinates(geoms)
    if isinstance(src, str) and src == "guess":  # a pyproj CRS would parse "guess" (0.3 s)
        _check_lonlat(xy, source)
        src = CRS.from_epsg(4326)
        label = "WGS84 longitude/latitude (no crs member)"
    elif src is None:
        return geoms, "local metres"
    else:
        label = src.name
    if (
        src.is_projected
        and all(a.unit_name in ("metre", "meter") for a in src.axis_info[:2])
        and _preserves_area(src)
    ):
        return geoms, f"{src.name} (equal-area metres)"
    if src.is_geographic:
        lon, lat = xy[:, 0], xy[:, 1]
        if (np.abs(lon) > 360).any() or (np.abs(lat) > 90).any():
            raise DataFileError(
                f"{source}: crs {src.name} is geographic but coordinates (x {lon.min():.6g} to "
                f"{lon.max():.6g}, y {lat.min():.6g} to {lat.max():.6g}) are outside "
                "[-180, 180] x [-90, 90]; if they are metres, " + _declare_hint()
            )
    to_lonlat = Transformer.from_crs(src, CRS.from_epsg(4326), always_xy=True)
    lon, lat = to_lonlat.transform(xy[:, 0], xy[:, 1])
    if not (np.isfinite(lon).all() and np.isfinite(lat).all()):
        raise DataFileError(
            f"{source}: some coordinates are outside the domain of crs {src.name}; "
            + _declare_hint()
        )
    frame = local_frame(0.5 * (np.min(lon) + np.max(lon)), 0.5 * (np.min(lat) + np.max(lat)))
    forward = Transformer.from_crs(src, frame, always_xy=True)

    def project(coords: NDArray[np.float64]) -> NDArray[np.float64]:
        x, y = forward.transform(coords[:, 0], coords[:, 1])
        return np.column_stack([x, y])

    return shapely.transform(geoms, project), f"local equal-area frame from {label}"


def _check_extent(geoms: Sequence[Any], source: str, frame: str) -> None:
    """Refuse a farm wider than :data:`MAX_FARM_EXTENT_M` (a wrong crs, or several farms)."""
    bounds = shapely.total_bounds(np.asarray(geoms, dtype=object))
    extent_m = float(max(bounds[2] - bounds[0], bounds[3] - bounds[1]))
    if not np.isfinite(extent_m) or extent_m > MAX_FARM_EXTENT_M:
        raise DataFileError(
            f"{source}: the fields span {extent_m / 1e3:.6g} km in the {frame}, more than one "
            f"farm ({MAX_FARM_EXTENT_M / 1e3:g} km); the coordinate frame is probably wrong: "
            + _declare_hint()
        )


def _field_id(i: int, feat: dict, props: dict, source: str) -> str | int:
    """The field's id as the file gives it (properties.id, Feature.id, name), else a number."""
    for value in (props.pop("id", None), feat.get("id"), props.get("name")):
        if value is None:
            continue
        if isinstance(value, bool) or not isinstance(value, str | int | float):
            raise DataFileError(
                f"{source}: feature {i + 1}: id {value!r} must be a string or a number"
            )
        if isinstance(value, float) and not np.isfinite(value):
            raise DataFileError(f"{source}: feature {i + 1}: id {value!r} is not finite")
        return value
    return f"field_{i + 1:03d}"


def fields_from_geojson(
    collection: Any,
    *,
    crs: CrsLike = None,
    repair: Literal["auto", "error"] = "auto",
    source: str = "GeoJSON",
) -> pd.DataFrame:
    """Fields of a parsed GeoJSON FeatureCollection, in metres, validated.

    Parameters
    ----------
    collection : dict
        Parsed GeoJSON (FeatureCollection, or a single Feature).
    crs : str, int, pyproj.CRS or None
        Coordinate system of the file; ``None`` reads the ``crs`` member. Without one the
        file is read as WGS84 longitude/latitude (RFC 7946) only if every coordinate is a
        plausible longitude/latitude and the farm spans at most
        :data:`MAX_FARM_SPAN_DEG`; otherwise it is refused. ``"LOCAL_METRES"`` means planar
        metres. A projected CRS that is not equal-area (UTM, Web Mercator, ...) is
        re-projected to a local equal-area frame.
    repair : {"auto", "error"}
        See :func:`repair_polygon`.
    source : str
        Name used in messages (the file name).

    Returns
    -------
    DataFrame
        Indexed by field ``id`` (as given in the file: ``properties.id``, the Feature's
        ``id``, ``properties.name``, else ``field_NNN``); columns ``shape_class``,
        ``area_m2`` [m²], ``area_ha`` [ha], ``geometry`` (shapely, metres) and the features'
        other scalar properties. The frame's ``attrs`` hold ``frame`` (text), ``repairs``
        (one record per repaired field, see :func:`repair_polygon`), ``skipped`` (features
        that are not polygons, with their geometry type) and the collection's foreign
        members.

    Raises
    ------
    DataFileError
        Naming the file, the feature and what is wrong.
    """
    if not isinstance(collection, dict):
        raise DataFileError(
            f"{source}: expected a GeoJSON FeatureCollection object, got a JSON "
            f"{type(collection).__name__}"
        )
    if collection.get("type") == "Feature":
        collection = {"type": "FeatureCollection", "features": [collection]}
    if collection.get("type") != "FeatureCollection":
        raise DataFileError(
            f"{source}: expected a GeoJSON FeatureCollection, got type {collection.get('type')!r}"
        )
    features = collection.get("features")
    if features is None or (isinstance(features, list) and not features):
        raise DataFileError(f"{source}: the FeatureCollection has no features")
    if not isinstance(features, list):
        raise DataFileError(
            f"{source}: 'features' must be a list of Feature objects, got {type(features).__name__}"
        )
    ids: list[str | int] = []
    labels, rows, geoms, skipped = [], [], [], []
    for i, feat in enumerate(features):
        if not isinstance(feat, dict) or feat.get("type", "Feature") != "Feature":
            raise DataFileError(
                f"{source}: feature {i + 1}: expected a GeoJSON Feature object, got {feat!r:.60}"
            )
        props = feat.get("properties") or {}
        if not isinstance(props, dict):
            raise DataFileError(f"{source}: feature {i + 1}: 'properties' must be an object")
        props = dict(props)
        field_id = _field_id(i, feat, props, source)
        label = f"{source}: feature {i + 1} (id {field_id!r})"
        geom = feat.get("geometry")
        kind = geom.get("type") if isinstance(geom, dict) else None
        if geom is not None and not isinstance(geom, dict):
            raise DataFileError(f"{label}: geometry must be an object, got {geom!r:.60}")
        if kind not in ("Polygon", "MultiPolygon"):
            log.warning(
                "%s: geometry %s is not a field outline; skipped (fields are Polygon or "
                "MultiPolygon)",
                label,
                kind or "null",
            )
            skipped.append({"id": field_id, "geometry": kind})
            continue
        if field_id in ids:
            raise DataFileError(f"{label}: duplicated field id {field_id!r}")
        ids.append(field_id)
        labels.append(label)
        geoms.append(_geometry(label, geom))
        props.setdefault("shape_class", "user")
        rows.append({k: v for k, v in props.items() if np.isscalar(v) or v is None})
    if not geoms:
        raise DataFileError(
            f"{source}: no Polygon or MultiPolygon feature among {len(features)} feature(s)"
        )
    src = _source_crs(collection, crs, source)
    metric, frame = _to_metres(np.asarray(geoms, dtype=object), src, source)
    _check_extent(metric, source, frame)
    repairs: list[dict[str, Any]] = []
    valid = [
        repair_polygon(label, g, repair, repairs) for label, g in zip(labels, metric, strict=True)
    ]
    by_label = dict(zip(labels, ids, strict=True))
    for rec in repairs:
        rec["id"] = by_label[rec["id"]]
    out = pd.DataFrame(rows, index=pd.Index(ids, name="id"))
    out["area_m2"] = shapely.area(np.asarray(valid, dtype=object))
    out["area_ha"] = out["area_m2"] / 1e4
    out["geometry"] = valid
    out.attrs = {
        "frame": frame,
        "repairs": repairs,
        "skipped": skipped,
        **{k: v for k, v in collection.items() if k not in ("type", "features", "crs")},
    }
    return out


def _decode(raw: bytes, source: str) -> str:
    """Text of a GeoJSON file: UTF-8 (with or without BOM), UTF-16/32 with BOM, else Latin-1."""
    for bom, codec in _BOMS:
        if raw.startswith(bom):
            try:
                return raw[len(bom) :].decode(codec)
            except UnicodeDecodeError as exc:
                raise DataFileError(
                    f"{source}: starts with a {codec} byte-order mark but is not {codec} "
                    f"(byte {exc.start})"
                ) from None
    controls = sum(raw.count(bytes([b])) for b in range(32) if b not in (9, 10, 13))
    if b"\x00" in raw or controls > 0.01 * max(len(raw), 1):
        raise DataFileError(f"{source}: a binary file, not GeoJSON text")
    try:
        return raw.decode("utf-8")
    except UnicodeDecodeError:
        log.warning("%s: not UTF-8 (RFC 7946 asks for it); read as Latin-1", source)
        return raw.decode("latin-1")


def read_fields(
    path: str | Path, *, crs: CrsLike = None, repair: Literal["auto", "error"] = "auto"
) -> pd.DataFrame:
    """Read a GeoJSON file of field outlines (see :func:`fields_from_geojson`).

    Raises
    ------
    DataFileError
        Missing, oversized, binary or unparsable file, or any invalid field (the message
        names the file and the feature).
    """
    path = Path(path)
    if not path.is_file():
        raise DataFileError(f"field file {path} does not exist (or is not a file)")
    size = path.stat().st_size
    if size > MAX_FILE_BYTES:
        raise DataFileError(
            f"{path}: {size / 1e6:.0f} MB is larger than a farm's outlines can be "
            f"({MAX_FILE_BYTES / 1e6:.0f} MB)"
        )
    try:
        text = _decode(path.read_bytes(), str(path))
        collection = json.loads(text)
    except json.JSONDecodeError as exc:
        raise DataFileError(f"{path}: not valid JSON ({exc})") from None
    except RecursionError:
        raise DataFileError(f"{path}: JSON nested too deeply") from None
    except OSError as exc:
        raise DataFileError(f"{path}: cannot be read ({exc.strerror})") from None
    return fields_from_geojson(collection, crs=crs, repair=repair, source=str(path))


@cache
def _cached(name: str, mtime: float) -> pd.DataFrame:
    return read_fields(data_path(name))


def corpus() -> pd.DataFrame:
    """The bundled 50-field corpus (``data/fields/fields.geojson``), repaired, in metres."""
    path = data_path(CORPUS_FILE)
    return _cached(CORPUS_FILE, path.stat().st_mtime).copy()


def farm() -> pd.DataFrame:
    """The bundled five-field farm of the time budget (``data/fields/farm_5field.geojson``)."""
    path = data_path(FARM_FILE)
    out = _cached(FARM_FILE, path.stat().st_mtime)
    copy = out.copy()
    copy.attrs = dict(out.attrs)
    return copy


def to_geojson(
    fields: pd.DataFrame, extra: dict[str, Any] | None = None, properties: Iterable[str] = ()
) -> dict:
    """A FeatureCollection (local metres) of a fields frame, e.g. to save a derived farm."""
    feats = []
    for fid, row in fields.iterrows():
        geom = shapely.geometry.mapping(row["geometry"])
        props = {"id": fid, "shape_class": row["shape_class"]}
        props.update({k: row[k] for k in properties})
        feats.append({"type": "Feature", "properties": props, "geometry": geom})
    return {
        "type": "FeatureCollection",
        "crs": {"type": "name", "properties": {"name": "LOCAL_METRES"}},
        **(extra or {}),
        "features": feats,
    }
