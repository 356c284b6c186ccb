"""GeoJSON reading: frames (metres, WGS84, EPSG), and every polygon defect repaired or rejected."""

from __future__ import annotations

import json
import logging

import numpy as np
import pytest
from pyproj import Transformer
from shapely.geometry import box, mapping

from ctlib import fields_io, layout
from ctlib.errors import DataFileError

METRIC = {"type": "name", "properties": {"name": "LOCAL_METRES"}}


def _fc(*rings_list, crs=METRIC, kind="Polygon"):
    feats = [
        {
            "type": "Feature",
            "properties": {"id": f"f{i}", "shape_class": "user"},
            "geometry": {"type": kind, "coordinates": rings},
        }
        for i, rings in enumerate(rings_list)
    ]
    out = {"type": "FeatureCollection", "features": feats}
    if crs is not None:
        out["crs"] = crs
    return out


def _write(tmp_path, collection, name="farm.geojson"):
    path = tmp_path / name
    path.write_text(json.dumps(collection))
    return path


SQUARE = [[[0, 0], [100, 0], [100, 100], [0, 100], [0, 0]]]


def test_metric_file_read_as_is(tmp_path):
    fields = fields_io.read_fields(_write(tmp_path, _fc(SQUARE)))
    assert fields.loc["f0", "area_m2"] == pytest.approx(1e4)
    assert fields.attrs["frame"] == "local metres"
    assert fields.attrs["repairs"] == []


def test_wgs84_projected_to_local_metres(tmp_path):
    """A 200 m x 90 m UTM field near Konya given in lon/lat comes back with its metric area."""
    utm = Transformer.from_crs("EPSG:32636", "EPSG:4326", always_xy=True)
    x0, y0 = 500000.0, 4200000.0
    ring = [(x0, y0), (x0 + 200, y0), (x0 + 200, y0 + 90), (x0, y0 + 90), (x0, y0)]
    lonlat = [list(utm.transform(x, y)) for x, y in ring]
    fields = fields_io.read_fields(_write(tmp_path, _fc([lonlat], crs=None)))
    assert fields.loc["f0", "area_m2"] == pytest.approx(
        1.8e4 / 0.9996**2, rel=1e-4
    )  # UTM scale factor
    assert "equal-area" in fields.attrs["frame"]
    grid = layout.eta_grid(fields, [0.0], [50.0])
    assert grid.pieces[0, 0, 0] == 2
    # the same file declared as EPSG:4326 explicitly gives the same answer
    again = fields_io.read_fields(_write(tmp_path, _fc([lonlat], crs=None)), crs="EPSG:4326")
    assert again.loc["f0", "area_m2"] == pytest.approx(fields.loc["f0", "area_m2"])


def test_projected_crs_member_kept(tmp_path):
    ring = [[500000 + x, 4200000 + y] for x, y in SQUARE[0]]
    crs = {"type": "name", "properties": {"name": "urn:ogc:def:crs:EPSG::32636"}}
    fields = fields_io.read_fields(_write(tmp_path, _fc([ring], crs=crs)))
    assert fields.loc["f0", "area_m2"] == pytest.approx(1e4)
    assert "metres" in fields.attrs["frame"]


def test_metres_without_crs_rejected(tmp_path):
    ring = [[x * 5, y * 5] for x, y in SQUARE[0]]  # 500 m: outside the longitude range
    with pytest.raises(DataFileError, match="LOCAL_METRES"):
        fields_io.read_fields(_write(tmp_path, _fc([ring], crs=None)))
    ok = fields_io.read_fields(_write(tmp_path, _fc([ring], crs=None)), crs="LOCAL_METRES")
    assert ok.loc["f0", "area_m2"] == pytest.approx(25e4)


def test_unknown_crs_rejected(tmp_path):
    with pytest.raises(DataFileError, match="not a coordinate reference system"):
        fields_io.read_fields(_write(tmp_path, _fc(SQUARE)), crs="EPSG:999999")


def test_unclosed_ring_closed_with_warning(tmp_path, caplog):
    ring = [SQUARE[0][:-1]]
    with caplog.at_level(logging.WARNING, logger="ctlib.fields_io"):
        fields = fields_io.read_fields(_write(tmp_path, _fc(ring)))
    assert "not closed" in caplog.text and "f0" in caplog.text
    assert fields.loc["f0", "area_m2"] == pytest.approx(1e4)


def test_self_intersection_bowtie_keeps_both_lobes(tmp_path, caplog):
    """buffer(0) would keep one lobe of a figure-eight; the reader keeps both and says so."""
    bowtie = [[[0, 0], [100, 100], [100, 0], [0, 100], [0, 0]]]
    with caplog.at_level(logging.WARNING, logger="ctlib.fields_io"):
        fields = fields_io.read_fields(_write(tmp_path, _fc(bowtie)))
    assert "make_valid" in caplog.text and "Self-intersection" in caplog.text
    geom = fields.loc["f0", "geometry"]
    assert geom.is_valid and geom.area == pytest.approx(5000.0)
    assert fields.attrs["repairs"][0]["method"] == "make_valid"


def test_hole_crossing_outline_repaired_with_buffer0(tmp_path, caplog):
    """As for the five corpus fields of D-45: the region is the outline minus the obstacle."""
    hole = [[90, 40], [110, 40], [110, 60], [90, 60], [90, 40]]
    with caplog.at_level(logging.WARNING, logger="ctlib.fields_io"):
        fields = fields_io.read_fields(_write(tmp_path, _fc([SQUARE[0], hole])))
    assert "buffer(0)" in caplog.text
    assert fields.loc["f0", "area_m2"] == pytest.approx(1e4 - 200)
    rec = fields.attrs["repairs"][0]
    assert rec["method"] == "buffer(0)" and rec["rings_area_m2"] == pytest.approx(1e4 - 400)


def test_strict_mode_rejects_invalid(tmp_path):
    bowtie = [[[0, 0], [100, 100], [100, 0], [0, 100], [0, 0]]]
    with pytest.raises(DataFileError, match=r"f0: invalid polygon \(Self-intersection"):
        fields_io.read_fields(_write(tmp_path, _fc(bowtie)), repair="error")


@pytest.mark.parametrize(
    ("rings", "match"),
    [
        ([[[0, 0], [10, 0], [20, 0], [0, 0]]], "area 0 m² is below the minimum"),  # collinear
        ([[[0, 0], [10, 0], [0, 0]]], "2 distinct point"),
        ([[[0, 0], [10, 0], [10, float("nan")], [0, 0]]], "non-finite"),
        ([], "no rings"),
    ],
)
def test_degenerate_polygons_rejected(tmp_path, rings, match):
    with pytest.raises(DataFileError, match=match):
        fields_io.fields_from_geojson(_fc(rings))


def test_bad_collections_rejected(tmp_path):
    with pytest.raises(DataFileError, match="does not exist"):
        fields_io.read_fields(tmp_path / "missing.geojson")
    (tmp_path / "bad.geojson").write_text("{not json")
    with pytest.raises(DataFileError, match="not valid JSON"):
        fields_io.read_fields(tmp_path / "bad.geojson")
    with pytest.raises(DataFileError, match="no features"):
        fields_io.fields_from_geojson({"type": "FeatureCollection", "features": []})
    point = _fc([0, 0], kind="Point")
    with pytest.raises(DataFileError, match="'Point' is not a field outline"):
        fields_io.fields_from_geojson(point)
    dup = _fc(SQUARE, SQUARE)
    dup["features"][1]["properties"]["id"] = "f0"
    with pytest.raises(DataFileError, match="duplicated field id 'f0'"):
        fields_io.fields_from_geojson(dup)


def test_multipolygon_field_counts_parts_as_pieces():
    two = {
        "type": "FeatureCollection",
        "crs": METRIC,
        "features": [
            {
                "type": "Feature",
                "properties": {"id": "split"},
                "geometry": mapping(box(0, 0, 100, 50).union(box(200, 0, 300, 50))),
            }
        ],
    }
    fields = fields_io.fields_from_geojson(two)
    grid = layout.eta_grid(fields, [0.0], [50.0])
    assert grid.pieces[0, 0, 0] == 2
    assert grid.eta[0, 0, 0] == pytest.approx(1.0)


def test_roundtrip_to_geojson(tmp_path):
    farm = fields_io.farm()
    again = fields_io.fields_from_geojson(fields_io.to_geojson(farm))
    assert np.allclose(again["area_m2"], farm["area_m2"])
    assert farm.attrs["road_legs_m"] == [200, 220, 200, 240, 220, 240]
