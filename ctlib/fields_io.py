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


def _source_crs(collection: dict, crs: CrsLike) -> CRS | None:
    """CRS of the file (None = local metres), from the argument or the ``crs`` member."""
    if crs is None:
        member = collection.get("crs")
        if member is None:
            return CRS.from_epsg(4326)  # RFC 7946 default; checked against the extent below
        name = (member.get("properties") or {}).get("name") if isinstance(member, dict) else None
        if not name:
            raise DataFileError(f"crs member {member!r} has no properties.name")
        crs = name
    if isinstance(crs, str) and crs.strip().upper() in LOCAL_CRS_NAMES:
        return None
    try:
        return CRS.from_user_input(crs)
    except Exception as exc:  # pyproj raises its own CRSError
        raise DataFileError(
            f"crs: {crs!r} is not a coordinate reference system pyproj understands ({exc}); "
            f"use an EPSG code or one of {LOCAL_CRS_NAMES} for local metres"
        ) from None


def local_frame(lon_deg: float, lat_deg: float) -> CRS:
    """Lambert azimuthal equal-area frame in metres centred on (lon, lat) [deg]."""
    return CRS.from_proj4(
        f"+proj=laea +lat_0={lat_deg:.8f} +lon_0={lon_deg:.8f} +x_0=0 +y_0=0 "
        "+ellps=WGS84 +units=m +no_defs"
    )


def _to_metres(geoms: NDArray[np.object_], src: CRS | None) -> tuple[NDArray[np.object_], str]:
    """Geometries in metres and a description of the frame used."""
    if src is None:
        return geoms, "local metres"
    if src.is_projected and all(a.unit_name in ("metre", "meter") for a in src.axis_info[:2]):
        return geoms, f"{src.name} (metres)"
    xy = shapely.get_coordinates(geoms)
    if src.is_geographic:
        lon, lat = xy[:, 0], xy[:, 1]
        if (np.abs(lon) > 180).any() or (np.abs(lat) > 90).any():
            raise DataFileError(
                "coordinates outside the longitude/latitude range [-180, 180] x [-90, 90] in a "
                "file without a projected crs; if they are metres, declare them with "
                "crs='LOCAL_METRES' (command line: --crs LOCAL_METRES) or an EPSG code"
            )
    to_lonlat = Transformer.from_crs(src, CRS.from_epsg(4326), always_xy=True)
    lon, lat = to_lonlat.transform(xy[:, 0], xy[:, 1])
    frame = local_frame(0.5 * (np.min(lon) + np.max(lon)), 0.5 * (np.min(lat) + np.max(lat)))
    forward = Transformer.from_crs(src, frame, always_xy=True)

    def project(coords: NDArray[np.float64]) -> NDArray[np.float64]:
        x, y = forward.transform(coords[:, 0], coords[:, 1])
        return np.column_stack([x, y])

    return shapely.transform(geoms, project), f"local equal-area frame from {src.name}"


def fields_from_geojson(
    collection: dict,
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
        Coordinate system of the file; ``None`` reads the ``crs`` member or assumes WGS84
        (RFC 7946). ``"LOCAL_METRES"`` means planar metres.
    repair : {"auto", "error"}
        See :func:`repair_polygon`.
    source : str
        Name used in messages.

    Returns
    -------
    DataFrame
        Indexed by field ``id``; columns ``shape_class``, ``area_m2`` [m²], ``area_ha`` [ha],
        ``geometry`` (shapely, metres) and the features' other scalar properties. The frame's
        ``attrs`` hold ``frame`` (text), ``repairs`` (one record per repaired field, see
        :func:`repair_polygon`) and the collection's foreign members.
    """
    if collection.get("type") == "Feature":
        collection = {"type": "FeatureCollection", "features": [collection]}
    if collection.get("type") != "FeatureCollection":
        raise DataFileError(f"{source}: expected a GeoJSON FeatureCollection")
    features = collection.get("features") or []
    if not features:
        raise DataFileError(f"{source}: the FeatureCollection has no features")
    ids, rows, geoms = [], [], []
    for i, feat in enumerate(features):
        props = dict(feat.get("properties") or {})
        field_id = str(
            props.pop("id", None) or feat.get("id") or props.get("name") or f"field_{i + 1:03d}"
        )
        if field_id in ids:
            raise DataFileError(f"{source}: duplicated field id {field_id!r}")
        ids.append(field_id)
        geoms.append(_geometry(field_id, feat.get("geometry")))
        props.setdefault("shape_class", "user")
        rows.append({k: v for k, v in props.items() if np.isscalar(v) or v is None})
    src = _source_crs(collection, crs)
    metric, frame = _to_metres(np.asarray(geoms, dtype=object), src)
    repairs: list[dict[str, Any]] = []
    valid = [repair_polygon(fid, g, repair, repairs) for fid, g in zip(ids, metric, strict=True)]
    out = pd.DataFrame(rows, index=pd.Index(ids, name="id"))
    out["area_m2"] = shapely.area(np.asarray(valid, dtype=object))
    out["area_ha"] = out["area_m2"] / 1e4
    out["geometry"] = valid
    out.attrs = {
        "frame": frame,
        "repairs": repairs,
        **{k: v for k, v in collection.items() if k not in ("type", "features", "crs")},
    }
    return out


def read_fields(
    path: str | Path, *, crs: CrsLike = None, repair: Literal["auto", "error"] = "auto"
) -> pd.DataFrame:
    """Read a GeoJSON file of field outlines (see :func:`fields_from_geojson`).

    Raises
    ------
    DataFileError
        Missing or unparsable file, or any invalid field (the message names it).
    """
    path = Path(path)
    if not path.exists():
        raise DataFileError(f"field file {path} does not exist")
    try:
        collection = json.loads(path.read_text())
    except json.JSONDecodeError as exc:
        raise DataFileError(f"{path}: not valid JSON ({exc})") from None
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
