"""Schematics of the concept chapter: each builds, carries its labels and prints its inputs."""

from __future__ import annotations

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt
import numpy as np
import pytest
from matplotlib.figure import Figure

from ctlib import schematics
from ctlib.errors import ParameterError


def _texts(fig: Figure) -> str:
    parts = []
    for ax in fig.axes:
        parts.append(ax.get_title())
        parts.extend(t.get_text() for t in ax.texts)
    return " | ".join(parts)


@pytest.fixture(autouse=True)
def _close():
    yield
    plt.close("all")


def test_concept_scene_labels_and_numbers():
    fig = schematics.concept_scene(span_m=80, carriage_mass_kg=310, strip_width_m=2.5)
    assert isinstance(fig, Figure)
    assert len(fig.axes) == 2
    text = _texts(fig)
    for label in ("Main Unit", "Anchor", "tensioned cable", "headland", "side view", "plan view"):
        assert label in text
    assert "span 80 m" in text
    assert "carriage, 310 kg" in text
    assert "(2.5 m)" in text


def test_concept_scene_carriage_moves_with_position():
    def carriage_x(pos: float) -> float:
        fig = schematics.concept_scene(carriage_position=pos)
        (t,) = [t for t in fig.axes[0].texts if t.get_text().startswith("carriage")]
        return t.get_position()[0]

    assert carriage_x(0.2) < carriage_x(0.5) < carriage_x(0.8)


def test_module_diagram_labels_and_numbers():
    fig = schematics.module_diagram(
        mu_mass_kg=1600, anchor_mass_kg=700, pv_area_m2=20, wind_power_w=800, battery_kwh=12
    )
    text = _texts(fig)
    for label in ("Main Unit", "Anchor", "Winch", "PMSM", "sheave", "F_cable", "GNSS"):
        assert label in text
    assert "PV 20 m²" in text
    assert "VAWT 800 W" in text
    assert "12 kWh" in text
    assert "≈1.6 t" in text
    assert "≈700 kg" in text
    assert "3×3 cluster" in text


def test_module_diagram_non_square_cluster():
    text = _texts(schematics.module_diagram(anchor_augers=6))
    assert "6 parallel auger drives (cluster)" in text


def test_operating_round_two_panels_and_numbers():
    fig = schematics.operating_round(span_m=60, strip_width_m=2.0, speed_kmh=(1.2, 2.0))
    assert len(fig.axes) == 2
    text = _texts(fig)
    assert "forward leg" in text and "return leg" in text
    assert "span L = 60 m" in text
    assert "1.2–2 km/h" in text
    assert "w = 2 m" in text
    assert "tension T" in text


def test_coverage_comparison_prints_the_fractions_it_is_given():
    fig = schematics.coverage_comparison(47.0, 1.3, carriage_mass_kg=250)
    titles = [ax.get_title() for ax in fig.axes]
    assert "47 %" in titles[0] and "tractor" in titles[0]
    assert "1.3 %" in titles[1] and "CableTract" in titles[1]
    assert "250 kg" in _texts(fig)


def test_coverage_comparison_draws_one_line_per_strip():
    few = schematics.coverage_comparison(50, 1, n_strips=4)
    many = schematics.coverage_comparison(50, 1, n_strips=10)
    assert len(many.axes[1].lines) - len(few.axes[1].lines) == 6


@pytest.mark.parametrize(
    ("call", "field"),
    [
        (lambda: schematics.coverage_comparison(120, 1), "tractor_fraction_pct"),
        (lambda: schematics.coverage_comparison(50, -1), "carriage_fraction_pct"),
        (lambda: schematics.concept_scene(span_m=0), "span_m"),
        (lambda: schematics.concept_scene(carriage_position=1.5), "carriage_position"),
        (lambda: schematics.module_diagram(battery_kwh=-9), "battery_kwh"),
        (lambda: schematics.operating_round(strip_width_m=0), "strip_width_m"),
    ],
)
def test_bad_input_names_the_field(call, field):
    with pytest.raises(ParameterError, match=field):
        call()


def test_operating_round_rejects_reversed_speeds():
    with pytest.raises(ParameterError, match="speed_kmh"):
        schematics.operating_round(speed_kmh=(2.5, 1.0))


@pytest.mark.parametrize(
    ("kwargs", "match"),
    [
        (
            {"mu_augers": 10**300},
            r"mu_augers: value about 2\^996 is outside the allowed range \[1, 100\]",
        ),
        ({"mu_augers": 4.5}, r"mu_augers: expected an integer in \[1, 100\], got 4.5"),
        ({"anchor_augers": 0}, r"anchor_augers: value 0 is outside the allowed range \[1, 100\]"),
        ({"anchor_augers": np.array([])}, r"anchor_augers: expected an integer .* shape \(0,\)"),
        ({"mu_mass_kg": np.array([])}, r"mu_mass_kg: expected a single number, got an array"),
        ({"battery_kwh": np.ones((2, 3))}, r"battery_kwh: expected a single number"),
        ({"pv_area_m2": float("nan")}, r"pv_area_m2: got NaN"),
        ({"wind_power_w": "abc"}, r"wind_power_w: expected a number"),
        ({"anchor_mass_kg": -1.0}, r"anchor_mass_kg: value -1 kg is outside the allowed range"),
    ],
)
def test_module_diagram_refuses_bad_input_by_name(kwargs, match):
    with pytest.raises(ParameterError, match=match):
        schematics.module_diagram(**kwargs)


def test_module_diagram_accepts_numpy_counts():
    text = _texts(schematics.module_diagram(mu_augers=np.int64(4), anchor_augers=np.int64(9)))
    assert "4 parallel auger drives" in text and "3×3 cluster" in text


@pytest.mark.parametrize(
    ("speed_kmh", "match"),
    [
        (1.5, r"speed_kmh: expected a pair \(low, high\) .* got shape \(\)"),
        (np.ones((2, 3)), r"speed_kmh: expected a pair .* got shape \(2, 3\)"),
        ((1.0, float("nan")), r"speed_kmh: got NaN"),
        (("a", "b"), r"speed_kmh: expected numeric values"),
        ((1.0, -2.0), r"speed_kmh: value -2 km/h .* outside the allowed range"),
    ],
)
def test_operating_round_refuses_bad_speeds_by_name(speed_kmh, match):
    with pytest.raises(ParameterError, match=match):
        schematics.operating_round(speed_kmh=speed_kmh)


def test_operating_round_takes_an_array_pair():
    text = _texts(schematics.operating_round(speed_kmh=np.array([1.0, 2.5])))
    assert "1–2.5 km/h" in text


@pytest.mark.parametrize(
    ("n_strips", "match"),
    [
        (8.0, r"n_strips: expected an integer in \[2, 40\], got 8.0"),
        (1, r"n_strips: value 1 is outside the allowed range \[2, 40\]"),
        (None, r"n_strips: expected an integer in \[2, 40\], got None"),
    ],
)
def test_coverage_comparison_refuses_bad_strip_counts(n_strips, match):
    with pytest.raises(ParameterError, match=match):
        schematics.coverage_comparison(47.0, 1.3, n_strips=n_strips)
