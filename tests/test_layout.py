"""Coverage planner: strip decomposition invariants, the corpus statistics, the farm budget."""

from __future__ import annotations

import importlib.util
import logging
from pathlib import Path

import numpy as np
import pytest
import shapely
from hypothesis import given, settings
from hypothesis import strategies as st
from shapely.geometry import Polygon, box

from ctlib import fields_io, layout, params
from ctlib.audit import ledger
from ctlib.errors import ParameterError

ROOT = Path(__file__).resolve().parents[1]


@pytest.fixture(scope="module")
def corpus():
    logging.disable(logging.WARNING)
    try:
        return fields_io.corpus()
    finally:
        logging.disable(logging.NOTSET)


@pytest.fixture(scope="module")
def best(corpus):
    return layout.best_orientation(corpus, span_m=50.0)


@pytest.fixture(scope="module")
def stats(corpus, best):
    return layout.class_statistics(best.eta, corpus["shape_class"])


def _tol(claim_id: str) -> float:
    """Absolute tolerance of a lay_eta_* ledger row ("±0.03 abs ...", or "exact")."""
    text = ledger().loc[claim_id, "tolerance"]
    return 1e-9 if text.startswith("exact") else float(text.split()[0].lstrip("±"))


# --- generator -----------------------------------------------------------------------------


def _load_script():
    spec = importlib.util.spec_from_file_location("make_corpus", ROOT / "scripts/make_corpus.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def test_regenerated_corpus_is_identical():
    script = _load_script()
    assert (ROOT / "data/fields/fields.geojson").read_text() == script.render()
    assert (ROOT / "data/fields/farm_5field.geojson").read_text() == script.render_farm()


def test_generator_depends_on_seed():
    script = _load_script()
    assert script.render(seed=1) != script.render()


def test_corpus_counts_and_areas(corpus):
    """lay_corpus_n, lay_corpus_classes; data.md §10.3."""
    assert len(corpus) == 50
    counts = corpus["shape_class"].value_counts().to_dict()
    assert counts == {
        "rectangle": 10,
        "L_shape": 10,
        "irregular_convex": 10,
        "irregular_concave": 15,
        "real_shape": 5,
    }
    assert corpus.index[0] == "field_001" and corpus.index[-1] == "field_050"
    nominal = corpus["nominal_area_ha"].sum()
    assert nominal == pytest.approx(74.9, rel=0.005)  # ledger lay_corpus_n ±0.5 %
    assert nominal / 50 == pytest.approx(1.5, abs=0.005)
    assert corpus["area_ha"].sum() == pytest.approx(75.06, abs=0.005)
    concave = corpus[corpus["shape_class"] == "irregular_concave"]
    holes = sum(len(g.interiors) for g in concave["geometry"])
    assert holes == 8  # of 15 drawn, after buffer(0)
    assert sorted(r["id"] for r in corpus.attrs["repairs"]) == [
        "field_039",
        "field_041",
        "field_042",
        "field_043",
        "field_045",
    ]


# --- decomposition invariants ---------------------------------------------------------------


def test_rectangles_exactly_one(corpus, best):
    rect = (corpus["shape_class"] == "rectangle").to_numpy()
    assert np.all(best.eta[rect] == 1.0)
    assert np.all(best.angle_deg[rect] == 0.0)


def test_square_analytic_pieces_and_eta():
    grid = layout.eta_grid([box(0, 0, 100, 100)], [0.0, 45.0], [50.0, 30.0, 100.0])
    # θ = 0: 2 bands at L = 50, 4 bands at 30 (last 10 m high: η = 100²/(4·30·100)), 1 at 100
    assert grid.pieces[0, 0].tolist() == [2, 4, 1]
    assert grid.eta[0, 0] == pytest.approx([1.0, 10000 / 12000, 1.0])
    # θ = 45°: a diamond of diagonal 141.4 m in 3 bands of 50 m; the billed extent of each
    # band is the diamond's width at the band's row nearest the waist
    d = 100 * np.sqrt(2)
    assert grid.pieces[0, 1, 0] == 3
    expected = _diamond_extents(d, 50)
    assert expected == pytest.approx([100, d, 2 * (d - 100)])
    assert grid.billed_length_m[0, 1, 0] == pytest.approx(sum(expected), rel=1e-9)
    assert grid.eta[0, 1, 0] == pytest.approx(1e4 / (50 * sum(expected)), rel=1e-9)


def _diamond_extents(d: float, span: float) -> list[float]:
    """x-extent of each 50-m band of a diamond of diagonal d (widest point of the band)."""
    n = int(np.ceil(d / span - 1e-9))
    out = []
    for i in range(n):
        lo, hi = i * span, min((i + 1) * span, d)
        y = min(max(d / 2, lo), hi)  # the band's row closest to the diamond's waist
        out.append(d - 2 * abs(y - d / 2))
    return out


def test_obstacle_splits_band_into_two_pieces():
    field = box(0, 0, 200, 50).difference(box(90, -1, 110, 51))  # a lane across the field
    grid = layout.eta_grid([field], [0.0], [50.0])
    assert grid.pieces[0, 0, 0] == 2
    assert grid.billed_length_m[0, 0, 0] == pytest.approx(180.0)
    assert grid.eta[0, 0, 0] == pytest.approx(1.0)


def test_exact_multiple_height_adds_no_empty_band():
    grid = layout.eta_grid([box(0, 0, 30, 150.0000000001)], [0.0], [50.0])
    assert grid.pieces[0, 0, 0] == 3


@settings(max_examples=40, deadline=None)
@given(
    w=st.floats(5, 400),
    h=st.floats(5, 400),
    angle=st.sampled_from(layout.ANGLES_DEG.tolist()),
    span=st.floats(10, 120),
    dx=st.floats(-1e4, 1e4),
)
def test_eta_bounded_translation_invariant(w, h, angle, span, dx):
    poly = box(0, 0, w, h)
    moved = shapely.affinity.translate(poly, dx, -dx)
    g = layout.eta_grid([poly, moved], [angle], [span])
    assert np.all((g.eta > 0) & (g.eta <= 1))
    assert g.eta[0] == pytest.approx(g.eta[1], rel=1e-6)
    # the billed area never undercuts the field
    assert span * g.billed_length_m[0, 0, 0] >= poly.area * (1 - 1e-9)


@settings(max_examples=25, deadline=None)
@given(w=st.floats(10, 300), k=st.integers(1, 6), span=st.floats(10, 100))
def test_rectangle_with_height_multiple_of_span_is_lossless(w, k, span):
    g = layout.eta_grid([box(0, 0, w, k * span)], [0.0], [span])
    assert g.eta[0, 0, 0] == pytest.approx(1.0, abs=1e-9)
    assert g.pieces[0, 0, 0] == k


def test_plan_matches_grid_and_rounds(corpus):
    geom = corpus.loc["field_031", "geometry"]
    g = layout.eta_grid([geom], layout.ANGLES_DEG, [50.0])
    for k in (0, 5):
        pl = layout.plan(geom, layout.ANGLES_DEG[k], 50.0, 1.5)
        assert pl.n_pieces == g.pieces[0, k, 0]
        assert pl.eta == pytest.approx(g.eta[0, k, 0], rel=1e-12)
        assert np.all(pl.rounds == np.ceil(pl.x_extent_m / 1.5 - 1e-9))
        # the pieces tile the field
        assert shapely.union_all(pl.pieces).area == pytest.approx(geom.area, rel=1e-9)
        assert len(pl.cable_lay.geoms) == pl.n_pieces


# --- corpus statistics (tab:eta-classes) ---------------------------------------------------

PAPER = {
    "rectangle": ("rect", 1.000, 1.000, 1.000),
    "L_shape": ("L", 0.905, 0.847, 1.000),
    "real_shape": ("real", 0.800, 0.776, 0.862),
    "irregular_convex": ("convex", 0.702, 0.624, 0.769),
    "irregular_concave": ("concave", 0.684, 0.543, 0.759),
}


@pytest.mark.parametrize("cls", list(PAPER))
def test_class_statistics_match_paper(stats, cls):
    short, med, p10, p90 = PAPER[cls]
    row = stats.loc[cls]
    for stat, paper in (("median", med), ("p10", p10), ("p90", p90)):
        claim = f"lay_eta_{short}_{stat}"
        assert row[stat] == pytest.approx(paper, abs=_tol(claim)), claim
    # the stricter bar: class medians within ±0.01 of tab:eta-classes
    assert row["median"] == pytest.approx(med, abs=0.01)
    assert row["n"] == {"rect": 10, "L": 10, "real": 5, "convex": 10, "concave": 15}[short]


def test_corpus_median_and_span_sweep(corpus):
    """lay_eta_corpus_median; models.md §14: 0.833 / 0.772 / 0.706 / 0.692."""
    g = layout.eta_grid(corpus, layout.ANGLES_DEG, [30.0, 50.0, 75.0, 100.0])
    med = np.median(g.best("eta"), axis=0)
    assert med[1] == pytest.approx(0.77, abs=0.02)
    assert med == pytest.approx([0.833, 0.772, 0.706, 0.692], abs=5e-4)


def test_fixed_orientation_loss(corpus, best, stats):
    """lay_fixed_orientation_loss: 4.9 / 9.8 / 7.5 points (paper 5-10)."""
    fixed = layout.class_statistics(best.eta_fixed, corpus["shape_class"])
    loss = 100 * (stats["median"] - fixed["median"])
    assert loss["irregular_convex"] == pytest.approx(4.9, abs=0.05)
    assert loss["irregular_concave"] == pytest.approx(9.8, abs=0.05)
    assert loss["real_shape"] == pytest.approx(7.5, abs=0.05)
    assert np.all(best.eta >= best.eta_fixed)


def test_best_orientation_first_maximum():
    # a square is equally good at 0 and 90 degrees: the first (0) is kept
    b = layout.best_orientation([box(0, 0, 100, 100)])
    assert b.angle_deg[0] == 0.0


# --- farm and time budget (fig:f11) ---------------------------------------------------------


def test_farm_time_budget_paper_accounting():
    per_field, budget = layout.farm_summary(fields_io.farm())
    assert per_field.index.tolist() == [
        "field_010",
        "field_020",
        "field_019",
        "field_009",
        "field_044",
    ]
    assert per_field["area_ha"].sum() == pytest.approx(21.19, abs=0.005)
    assert per_field["pieces"].tolist() == [8, 5, 5, 4, 5]
    assert per_field["best_angle_deg"].tolist() == [0, 90, 90, 0, 15]
    assert per_field["eta"].to_numpy() == pytest.approx([1.0, 0.962, 0.858, 1.0, 0.815], abs=5e-4)
    paper = budget.loc["paper"]
    assert paper["operating_h"] == pytest.approx(37.6, rel=0.10)  # lay_tb_operating
    assert paper["operating_h"] == pytest.approx(37.57, abs=0.005)
    assert paper["setup_h"] == pytest.approx(3.85, rel=1e-9)  # lay_tb_setup
    assert paper["travel_h"] == pytest.approx(0.22, rel=1e-9)  # lay_tb_travel (D-13 legs)
    assert 100 * paper["setup_share"] == pytest.approx(9.2, abs=0.05)
    assert paper["operating_to_setup"] == pytest.approx(9.8, abs=0.05)
    assert paper["operating_to_travel"] == pytest.approx(171, abs=0.5)


def test_per_round_budget_from_screening_parameters():
    per_field, budget = layout.farm_summary(fields_io.farm())
    p = params.reference()
    rounds = per_field["rounds"].sum()
    row = budget.loc["per_round"]
    assert row["operating_h"] == pytest.approx(rounds * 50 / 1500 / 0.8)
    assert row["setup_h"] == pytest.approx(rounds * p.setup_time_s / 3600)
    assert 100 * row["setup_share"] == pytest.approx(29, abs=1)  # D-12
    # a faster carriage shortens only the operating time
    _, fast = layout.farm_summary(fields_io.farm(), params=p.replace(speed_ref_kmh=3.0))
    assert fast.loc["per_round", "operating_h"] == pytest.approx(row["operating_h"] / 2)
    assert fast.loc["per_round", "setup_h"] == pytest.approx(row["setup_h"])


def test_nearest_neighbour_tour_without_legs():
    fields = [box(0, 0, 10, 10), box(1000, 0, 1010, 10), box(100, 0, 110, 10)]
    order, legs = layout.farm_tour(fields)
    assert order.tolist() == [0, 2, 1]
    assert legs == pytest.approx([0, 100, 900, 1000])


def test_time_budget_rejects_bad_input():
    with pytest.raises(ParameterError, match="eta"):
        layout.time_budget([1e4], [1.5], [1], [10], 100.0)
    with pytest.raises(ParameterError, match="mode"):
        layout.time_budget([1e4], [0.9], [1], [10], 100.0, mode="daily")
    with pytest.raises(ParameterError, match="unknown time-budget constant"):
        layout.time_budget([1e4], [0.9], [1], [10], 100.0, swath=2.0)
    with pytest.raises(ParameterError, match="legs_m"):
        layout.farm_tour([box(0, 0, 1, 1)], legs_m=[1.0, 2.0, 3.0])


def test_planner_rejects_bad_geometry():
    bowtie = Polygon([(0, 0), (10, 10), (10, 0), (0, 10)])
    with pytest.raises(ParameterError, match="invalid polygon"):
        layout.eta_grid([bowtie])
    with pytest.raises(ParameterError, match="spans_m"):
        layout.eta_grid([box(0, 0, 1, 1)], spans_m=0.0)
    with pytest.raises(ParameterError, match="Polygon"):
        layout.eta_grid([shapely.Point(0, 0)])


# --- command line ---------------------------------------------------------------------------


def test_cli_prints_fields_and_budget(capsys):
    from ctlib.cli import main

    assert main(["layout", str(ROOT / "data/fields/farm_5field.geojson")]) == 0
    out = capsys.readouterr().out
    assert "field_044" in out and "per_round" in out
    assert "37.57" in out and "3.85" in out and "0.22" in out
    assert "closed tour 1320 m" in out


def test_cli_wgs84_and_errors(tmp_path, capsys):
    from ctlib.cli.layout import main

    path = tmp_path / "farm.geojson"
    ring = [[30.0, 38.0], [30.002, 38.0], [30.002, 38.001], [30.0, 38.001], [30.0, 38.0]]
    path.write_text(
        '{"type": "FeatureCollection", "features": [{"type": "Feature", "properties": '
        '{"name": "north"}, "geometry": {"type": "Polygon", "coordinates": [' + str(ring) + "]}}]}"
    )
    csv = tmp_path / "out.csv"
    assert main([str(path), "--csv", str(csv), "--span", "75"]) == 0
    out = capsys.readouterr().out
    assert "equal-area" in out and "north" in out
    assert csv.exists()
    bad = tmp_path / "bad.geojson"
    bad.write_text('{"type": "FeatureCollection", "features": []}')
    assert main([str(bad)]) == 1
    assert "no features" in capsys.readouterr().err


# ------------------------------------------------------------------ the chapter's summary and tables


def test_summary_equals_direct_calls():
    s = layout.summary()
    fields = fields_io.corpus()
    best = layout.best_orientation(fields, span_m=50.0)
    stats = layout.class_statistics(best.eta, fields["shape_class"])
    assert s["n_fields"] == len(fields) == 50
    assert s["median_eta_frac"] == pytest.approx(float(np.median(best.eta)), rel=1e-12)
    assert s["median_L_eta_frac"] == pytest.approx(stats.loc["L_shape", "median"], rel=1e-12)
    assert s["median_rect_eta_frac"] == 1.0
    assert s["median_L50_eta_frac"] == pytest.approx(s["median_eta_frac"], rel=1e-12)
    per_field, budget = layout.farm_summary(fields_io.farm(), params=params.reference())
    assert s["op_h"] == pytest.approx(budget.loc["paper", "operating_h"], rel=1e-12)
    assert s["round_setup_h"] == pytest.approx(budget.loc["per_round", "setup_h"], rel=1e-12)
    assert s["n_farm_rounds"] == int(per_field["rounds"].sum())
    # the two accountings stay apart (decision D-12)
    assert s["round_total_h"] > 4 * s["total_h"]
    assert s["round_setup_share_pct"] > s["setup_share_pct"]
    assert s["setup_share_pct"] == pytest.approx(100 * s["setup_share_frac"])
    assert s["tp_median_dec_per_day"] < s["tp_default_dec_per_day"] < s["tp_one_dec_per_day"]


def test_summary_follows_an_override_and_rejects_bad_input():
    base = layout.summary()
    slow = layout.summary(params.reference(setup_time_s=120.0))
    assert slow["round_setup_h"] == pytest.approx(2 * base["round_setup_h"])
    assert slow["setup_h"] == base["setup_h"]  # the paper accounting ignores the setup time
    short = layout.summary(params.reference(span_m=30.0))
    assert short["median_eta_frac"] == pytest.approx(base["median_L30_eta_frac"])
    with pytest.raises(ParameterError):
        layout.summary({"span_m": 50.0})  # type: ignore[arg-type]
    with pytest.raises(ParameterError, match="scalar"):
        layout.summary(params.reference(span_m=np.array([30.0, 50.0])))
    with pytest.raises(ParameterError, match="span_m"):
        layout.corpus_analysis(-5.0)


def test_chapter_tables():
    assert list(layout.corpus_table().index) == list(layout.SHAPE_CLASSES)
    assert layout.corpus_table()["n"].sum() == 50
    assert len(layout.repairs_table()) == layout.summary()["n_repaired"]
    eta = layout.eta_class_table()
    assert (eta["median at θ = 0"] <= eta["median"] + 1e-12).all()
    assert len(layout.farm_table()) == 5
    inputs, outputs = layout.off_reference_cases()
    assert list(inputs["span_m"]) == list(layout.OFF_REFERENCE_SPANS_M)
    assert (outputs["eta_min"] <= outputs["eta_median"]).all()
    # longer spans waste more on irregular fields
    assert outputs["eta_median"].is_monotonic_decreasing


def test_headline_keys_are_summary_keys():
    assert set(layout.HEADLINE_KEYS.values()) <= set(layout.summary())


# --- extent tolerance of the band and round counts (lon/lat fields) -----------------------


def _lonlat_rectangle(w_m: float, h_m: float, lon0: float = 32.5, lat0: float = 37.9) -> dict:
    """A w x h m rectangle, axis-aligned in the local equal-area frame, written in lon/lat."""
    from pyproj import CRS, Transformer

    to_lonlat = Transformer.from_crs(
        fields_io.local_frame(lon0, lat0), CRS.from_epsg(4326), always_xy=True
    )
    xs = np.array([-w_m, w_m, w_m, -w_m, -w_m]) / 2
    ys = np.array([-h_m, -h_m, h_m, h_m, -h_m]) / 2
    lon, lat = to_lonlat.transform(xs, ys)
    ring = [[float(a), float(b)] for a, b in zip(lon, lat, strict=True)]
    feature = {"type": "Feature", "properties": {"id": "k_strips"}}
    feature["geometry"] = {"type": "Polygon", "coordinates": [ring]}
    return {"type": "FeatureCollection", "features": [feature]}


@pytest.mark.parametrize(("k_strips", "k_bands"), [(40, 1), (100, 2), (30, 4)])
def test_lonlat_field_of_whole_strips_and_bands_counts_no_extra(k_strips, k_bands):
    """A field read in lon/lat that is exactly k strips wide and k spans deep: the projection
    leaves ~1e-8 m of noise in its extent, which the old relative guard (1e-9) counted as an
    extra round per band and an extra band (an empty sliver piece)."""
    span, width = 50.0, 1.5
    fields = fields_io.fields_from_geojson(_lonlat_rectangle(k_strips * width, k_bands * span))
    field = fields["geometry"].iloc[0]
    minx, miny, maxx, maxy = field.bounds
    assert maxx - minx == pytest.approx(k_strips * width, abs=1e-6)  # metres came back
    assert maxx - minx != k_strips * width or maxy - miny != k_bands * span  # with noise
    p = layout.plan(field, 0.0, span, width)
    assert p.n_pieces == k_bands
    assert p.n_rounds == k_strips * k_bands
    grid = layout.eta_grid([field], [0.0], [span])
    assert grid.pieces[0, 0, 0] == k_bands
    assert grid.eta[0, 0, 0] == pytest.approx(1.0)


def test_extent_tolerance_is_absolute_and_the_last_band_absorbs_it():
    tol = layout.EXTENT_TOLERANCE_M
    within = box(0, 0, 30.0, 100.0 + 0.5 * tol)
    p = layout.plan(within, 0.0, 50.0, 1.5)
    assert p.n_pieces == 2
    # the last band reaches the field's top: no part of the field is left out of the pieces
    assert sum(g.area for g in p.pieces) == pytest.approx(within.area, rel=1e-12)
    beyond = box(0, 0, 30.0, 100.0 + 2 * tol)
    assert layout.eta_grid([beyond], [0.0], [50.0]).pieces[0, 0, 0] == 3
    # rounds: 60 m + half the tolerance is 40 rounds of 1.5 m; + twice the tolerance is 41
    assert layout.plan(box(0, 0, 60.0 + 0.5 * tol, 50), 0.0, 50.0, 1.5).n_rounds == 40
    assert layout.plan(box(0, 0, 60.0 + 2 * tol, 50), 0.0, 50.0, 1.5).n_rounds == 41
    # a piece narrower than the tolerance still takes one round
    assert layout.plan(box(0, 0, 0.5 * tol, 50), 0.0, 50.0, 1.5).n_rounds == 1


# --- boundary validation (issue 13: the fuzz gaps of eta_grid and best_orientation) -------


def test_empty_angles_or_spans_refused():
    field = [box(0, 0, 100, 60)]
    with pytest.raises(ParameterError, match="angles_deg: got an empty array"):
        layout.best_orientation(field, angles_deg=np.array([]))
    with pytest.raises(ParameterError, match="spans_m: got an empty array"):
        layout.eta_grid(field, spans_m=np.array([]))
    with pytest.raises(ParameterError, match="angles_deg: got an empty array"):
        layout.eta_grid(field, angles_deg=[])


def test_best_orientation_names_its_own_span_argument():
    field = [box(0, 0, 100, 60)]
    for bad in (float("nan"), 0.0, np.array([]), np.ones((2, 3)), "abc"):
        with pytest.raises(ParameterError, match=r"span_m\b"):
            layout.best_orientation(field, span_m=bad)
    with pytest.raises(ParameterError, match=r"span_m: value 0\.001 m would cut"):
        layout.best_orientation(field, span_m=1e-3)
