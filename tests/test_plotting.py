"""Tests of ctlib.plotting: the figure grid and the point markers refuse bad input by name."""

from __future__ import annotations

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt
import numpy as np
import pytest

from ctlib import plotting
from ctlib.errors import ParameterError


@pytest.fixture(autouse=True)
def _close():
    yield
    plt.close("all")


def test_figure_grid_and_style():
    fig, axes = plotting.figure("row", 1, 3)
    assert axes.shape == (3,)
    assert tuple(fig.get_size_inches()) == pytest.approx(plotting.SIZES["row"])
    _, ax = plotting.figure(nrows=np.int64(1), ncols=np.array(1))  # numpy integers pass
    assert ax.get_xlabel() == ""


@pytest.mark.parametrize("arg", ["nrows", "ncols"])
@pytest.mark.parametrize(
    ("value", "match"),
    [
        (0, r"value 0 is outside the allowed range \[1, 12\]"),
        (-1, r"value -1 is outside the allowed range \[1, 12\]"),
        (10**6, r"value 1000000 is outside the allowed range \[1, 12\]"),
        (1.0, r"expected an integer in \[1, 12\], got 1.0"),
        (float("nan"), r"expected an integer in \[1, 12\], got nan"),
        ("abc", r"expected an integer in \[1, 12\], got 'abc'"),
        (None, r"expected an integer in \[1, 12\], got None"),
        (np.ones((2, 3)), r"got an array of shape \(2, 3\)"),
        (True, r"got True"),
    ],
)
def test_figure_grid_size_refused_by_name(arg, value, match):
    with pytest.raises(ParameterError, match=rf"^{arg}: .*{match}"):
        plotting.figure(**{arg: value})


def test_unknown_kind_is_a_parameter_error():
    with pytest.raises(ParameterError, match=r"kind: got 'huge'; allowed are"):
        plotting.figure("huge")


def test_markers_draw_at_the_point():
    _, ax = plotting.figure()
    plotting.mark_reference(ax, np.float64(1800.0), 11.6, "reference")
    plotting.annotate_value(ax, 3.0, np.array([4.0]), "label")
    (line,) = ax.lines
    assert line.get_xdata()[0] == 1800.0 and line.get_ydata()[0] == 11.6
    assert [t.xy for t in ax.texts] == [(1800.0, 11.6), (3.0, 4.0)]


@pytest.mark.parametrize("func", [plotting.mark_reference, plotting.annotate_value])
@pytest.mark.parametrize(
    ("kwargs", "match"),
    [
        ({"x": float("nan")}, r"x: got NaN"),
        ({"y": float("inf")}, r"y: got inf with infinite entries"),
        ({"x": "abc"}, r"x: expected a number"),
        ({"y": None}, r"y: expected a number"),
        ({"x": np.ones((2, 3))}, r"x: expected a single number, got an array of shape \(2, 3\)"),
        ({"y": np.array([])}, r"y: expected a single number, got an array of shape \(0,\)"),
    ],
)
def test_markers_refuse_bad_positions_by_name(func, kwargs, match):
    _, ax = plotting.figure()
    with pytest.raises(ParameterError, match=match):
        func(ax, **({"x": 1.0, "y": 2.0, "text": "t"} | kwargs))
    assert len(ax.lines) == 0 and len(ax.texts) == 0  # refused before drawing


def test_markers_take_one_element_pandas_values():
    import pandas as pd

    _, ax = plotting.figure()
    plotting.mark_reference(ax, pd.Series([50.0]), pd.DataFrame({"v": [0.9]}), "")
    assert ax.lines[0].get_xdata()[0] == 50.0 and ax.lines[0].get_ydata()[0] == 0.9
    with pytest.raises(ParameterError, match=r"x: expected a single number, got an array"):
        plotting.mark_reference(ax, pd.Series([50.0, 60.0]), 1.0)
