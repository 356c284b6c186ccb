"""Tests of ctlib.validation.check_integer (counts, grid sizes and axes at public boundaries)."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from ctlib.errors import ParameterError
from ctlib.validation import check_integer


@given(st.integers(-50, 50))
def test_integers_in_range_pass_as_python_ints(n):
    for value in (n, np.int64(n), np.array(n, dtype=np.int32)):
        out = check_integer("n", value, -50, 50)
        assert out == n and type(out) is int


@pytest.mark.parametrize(
    ("value", "match"),
    [
        (2.0, r"^n: expected an integer in \[1, 10\], got 2.0$"),
        (float("nan"), r"^n: expected an integer in \[1, 10\], got nan$"),
        (True, r"^n: expected an integer in \[1, 10\], got True$"),
        ("3", r"^n: expected an integer in \[1, 10\], got '3'$"),
        (None, r"^n: expected an integer in \[1, 10\], got None$"),
        ([3], r"^n: expected an integer in \[1, 10\], got list$"),
        (np.array([3]), r"^n: expected an integer in \[1, 10\], got an array of shape \(1,\)$"),
        (0, r"^n: value 0 is outside the allowed range \[1, 10\]$"),
        (11, r"^n: value 11 is outside the allowed range \[1, 10\]$"),
        (10**400, r"^n: value about 2\^1328 is outside the allowed range \[1, 10\]$"),
    ],
)
def test_refused_with_name_value_and_range(value, match):
    with pytest.raises(ParameterError, match=match):
        check_integer("n", value, 1, 10)


def test_open_bounds():
    assert check_integer("n", -(10**30)) == -(10**30)
    with pytest.raises(
        ParameterError, match=r"n: value -1 is outside the allowed range \[0, inf\]"
    ):
        check_integer("n", -1, 0)
    with pytest.raises(ParameterError, match=r"expected an integer in \[-inf, 3\]"):
        check_integer("n", 1.5, upper=3)
