"""Boundary checks of ctlib.energy.battery: the duty load and the dispatch refuse bad settings.

The behaviour at valid input (energy balance, the hand example, the compiled kernel against the
numpy reference) is tested in ``test_energy.py`` and ``test_battery_kernel.py``.
"""

from __future__ import annotations

import numpy as np
import pytest

from ctlib.energy import battery
from ctlib.errors import ParameterError

NET_W = np.array([1000.0, 9000.0, -9000.0, -9000.0, 300.0, -200.0])

#: Bad values for an argument that is one number (the arrays fail inside numpy otherwise).
NOT_ONE_NUMBER = {
    "empty": np.array([]),
    "mis_shaped": np.ones((2, 3, 4)),
    "two_values": [0.5, 0.5],
    "none": None,
    "text": "abc",
    "nan": float("nan"),
    "inf": float("inf"),
}

DISPATCH_SETTINGS = (
    "soc_start_frac",
    "soc_min_frac",
    "soc_max_frac",
    "eta_charge",
    "eta_discharge",
    "max_charge_w",
    "max_discharge_w",
)


@pytest.mark.parametrize("label", NOT_ONE_NUMBER)
@pytest.mark.parametrize("arg", DISPATCH_SETTINGS)
def test_dispatch_settings_must_be_one_number(arg, label):
    with pytest.raises(ParameterError, match=rf"^{arg}: "):
        battery.dispatch(NET_W, 9000.0, **{arg: NOT_ONE_NUMBER[label]})


@pytest.mark.parametrize(
    ("arg", "value", "allowed"),
    [
        ("eta_charge", 0.0, r"\(0, 1\]"),
        ("eta_discharge", 1.2, r"\(0, 1\]"),
        ("max_charge_w", -1.0, r"\[0, inf\] W"),
        ("max_discharge_w", -5.0, r"\[0, inf\] W"),
        ("soc_min_frac", -0.1, r"\[0, 1\]"),
        ("soc_max_frac", 0.05, r"\[0.1, 1\]"),  # below soc_min_frac
        ("soc_start_frac", 0.99, r"\[0.1, 0.95\]"),  # outside the band
    ],
)
def test_dispatch_out_of_range_names_value_and_range(arg, value, allowed):
    with pytest.raises(ParameterError, match=rf"^{arg}: value {value:g}.*{allowed}"):
        battery.dispatch(NET_W, 9000.0, **{arg: value})


def test_dispatch_shape_message_names_the_allowed_range():
    with pytest.raises(ParameterError, match=r"^eta_charge: expected a single number.*\(0,\)"):
        battery.dispatch(NET_W, 9000.0, eta_charge=np.array([]))


def test_dispatch_validates_before_either_kernel(monkeypatch):
    def kernel(*args):
        raise AssertionError("a kernel ran on a bad setting")

    monkeypatch.setattr(battery, "_dispatch_compiled", lambda: kernel)
    with pytest.raises(ParameterError, match=r"^soc_min_frac"):
        battery.dispatch(NET_W, 9000.0, soc_min_frac=np.ones((2, 3, 4)))
    monkeypatch.setattr(battery, "_dispatch_compiled", lambda: None)
    monkeypatch.setattr(battery, "_dispatch_loop_numpy", kernel)
    with pytest.raises(ParameterError, match=r"^max_discharge_w"):
        battery.dispatch(NET_W, 9000.0, max_discharge_w=np.array([]))


@pytest.mark.parametrize(
    "as_given",
    [
        lambda x: x,
        np.float64,
        np.float32,
        lambda x: np.array(x),
        lambda x: np.array([x]),
    ],
    ids=["float", "float64", "float32", "0-d", "one-element"],
)
def test_dispatch_same_bits_for_any_form_of_one_number(as_given):
    """The settings reach both kernels as Python floats: results identical bit for bit."""
    settings = {
        "soc_start_frac": 0.5,
        "soc_min_frac": 0.125,
        "soc_max_frac": 0.875,
        "eta_charge": 0.75,
        "eta_discharge": 0.5,
        "max_charge_w": 4096.0,
        "max_discharge_w": 2048.0,
    }
    cap = np.array([[3000.0], [9000.0]])
    net = np.tile(NET_W[:, None], (1, 3)) * np.array([0.5, 1.0, 2.0])
    ref = battery.dispatch(net, cap, record=True, **settings)
    got = battery.dispatch(net, cap, record=True, **{k: as_given(v) for k, v in settings.items()})
    for field in ("grid_hours", "grid_wh", "curtailed_wh", "soc_low_wh", "soc_high_wh", "soc_wh"):
        np.testing.assert_array_equal(getattr(got, field), getattr(ref, field))
    numpy_ref = battery._dispatch_loop_numpy(
        net, cap, (2, 3), 0.5, 0.125, 0.875, (0.75, 0.5, 4096.0, 2048.0), True
    )
    np.testing.assert_array_equal(got.grid_wh, numpy_ref.grid_wh)
    np.testing.assert_array_equal(got.soc_wh, numpy_ref.soc_wh)


def test_dispatch_integer_settings_accepted():
    a = battery.dispatch(NET_W, 9000.0, max_charge_w=5000, max_discharge_w=5000, eta_charge=1)
    b = battery.dispatch(NET_W, 9000.0, max_charge_w=5000.0, max_discharge_w=5000.0, eta_charge=1.0)
    np.testing.assert_array_equal(a.grid_wh, b.grid_wh)


# --- duty load ---------------------------------------------------------------------------

HOURS = np.arange(24)


@pytest.mark.parametrize("label", NOT_ONE_NUMBER)
@pytest.mark.parametrize("arg", ["active_w", "idle_w"])
def test_duty_load_powers_must_be_one_number(arg, label):
    with pytest.raises(ParameterError, match=rf"^{arg}: "):
        battery.duty_load_w(HOURS, **{arg: NOT_ONE_NUMBER[label]})


@pytest.mark.parametrize("arg", ["active_w", "idle_w"])
def test_duty_load_negative_power_names_range(arg):
    with pytest.raises(ParameterError, match=rf"^{arg}: value -1 W is outside .*\[0, inf\] W"):
        battery.duty_load_w(HOURS, **{arg: -1.0})


@pytest.mark.parametrize(
    "value",
    [None, "abc", 9.5, 9.0, True, np.array([]), np.ones((2, 3, 4)), -1, 25],
    ids=["none", "text", "fraction", "float", "bool", "empty", "mis_shaped", "negative", "25"],
)
@pytest.mark.parametrize("arg", ["start_hour", "end_hour"])
def test_duty_load_hours_are_integers_in_the_day(arg, value):
    with pytest.raises(ParameterError, match=rf"^{arg}: .*\[0, 24\]"):
        battery.duty_load_w(HOURS, **{arg: value})


def test_duty_load_window_order_names_both_ends():
    with pytest.raises(ParameterError, match=r"^start_hour, end_hour: got 16, 15"):
        battery.duty_load_w(HOURS, start_hour=16)


def test_duty_load_same_values_for_numpy_scalars():
    ref = battery.duty_load_w(HOURS)
    got = battery.duty_load_w(
        HOURS,
        active_w=np.float64(2000.0),
        idle_w=np.array(50),
        start_hour=np.int64(9),
        end_hour=np.array(15),
    )
    np.testing.assert_array_equal(got, ref)
    assert ref.sum() == 2000.0 * 6 + 50.0 * 18


@pytest.mark.parametrize(
    ("kwargs", "match"),
    [
        ({"active_days": "abc", "day_of_year": 1}, r"^active_days: expected 365 flags"),
        ({"active_days": [1.5] * 365, "day_of_year": 1}, r"^active_days: .*0 and 1"),
        ({"active_days": np.ones(10, bool), "day_of_year": 1}, r"^active_days: .*shape \(10,\)"),
        ({"active_days": np.ones(365, bool)}, r"^day_of_year: required"),
        ({"active_days": np.ones(365, bool), "day_of_year": 1.5}, r"^day_of_year: value 1.5"),
        ({"active_days": np.ones(365, bool), "day_of_year": 366}, r"^day_of_year: value 366"),
        (
            {"active_days": np.ones(365, bool), "day_of_year": np.arange(1, 366)},
            r"hour \(24,\), day_of_year \(365,\)",
        ),
    ],
)
def test_duty_load_season_inputs_checked(kwargs, match):
    with pytest.raises(ParameterError, match=match):
        battery.duty_load_w(HOURS, **kwargs)


def test_duty_load_season_accepts_zero_one_numbers():
    flags = np.zeros(365)
    flags[100:200] = 1
    day = np.full(24, 150)
    np.testing.assert_array_equal(
        battery.duty_load_w(HOURS, day, active_days=flags),
        battery.duty_load_w(HOURS, day, active_days=flags.astype(bool)),
    )
    assert battery.duty_load_w(HOURS, np.full(24, 50), active_days=flags).sum() == 24 * 50.0


@pytest.mark.parametrize("record", ["abc", 1, None])
def test_dispatch_record_is_a_bool(record):
    with pytest.raises(ParameterError, match=r"^record: expected True or False"):
        battery.dispatch(NET_W, 9000.0, record=record)
