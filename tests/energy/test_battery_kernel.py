"""The compiled battery dispatch is bit-identical to the numpy reference loop."""

from __future__ import annotations

import numpy as np
import pytest

from ctlib.energy import battery

pytest.importorskip("numba")

FIELDS = ("grid_hours", "grid_wh", "curtailed_wh", "soc_low_wh", "soc_high_wh")
SERIES = ("soc_wh", "grid_import_wh", "charge_wh", "discharge_wh", "curtail_wh")


def _both(net, cap, record, **kw):
    args = (
        battery.check_finite("net_w", net),
        np.asarray(cap, dtype=float),
    )
    cells = np.broadcast_shapes(args[0].shape[1:], args[1].shape)
    limits = (
        kw.get("eta_charge", 0.96),
        kw.get("eta_discharge", 0.96),
        kw.get("max_charge_w", 5000.0),
        kw.get("max_discharge_w", 5000.0),
    )
    fracs = (kw.get("soc_start", 0.5), kw.get("soc_min", 0.1), kw.get("soc_max", 0.95))
    ref = battery._dispatch_loop_numpy(*args, cells, *fracs, limits, record)
    fast = battery._dispatch_compiled()(*args, cells, *fracs, limits, record)
    return ref, fast


@pytest.mark.parametrize("seed", range(6))
@pytest.mark.parametrize("record", [False, True])
def test_random_cases_are_bit_identical(seed, record):
    rng = np.random.default_rng(seed)
    hours = int(rng.integers(1, 400))
    cells = tuple(int(n) for n in rng.integers(1, 5, size=int(rng.integers(0, 3))))
    net = rng.normal(0.0, 3000.0, size=(hours, *cells))
    net[rng.random(net.shape) < 0.1] = 0.0  # exact zeros take the surplus branch
    cap = rng.uniform(0.0, 20000.0, size=cells)
    ref, fast = _both(
        net,
        cap,
        record,
        eta_charge=float(rng.uniform(0.5, 1.0)),
        eta_discharge=float(rng.uniform(0.5, 1.0)),
        max_charge_w=float(rng.uniform(0.0, 6000.0)),
        max_discharge_w=float(rng.uniform(0.0, 6000.0)),
    )
    for name in FIELDS + (SERIES if record else ()):
        a, b = getattr(ref, name), getattr(fast, name)
        assert a.dtype == b.dtype and a.shape == b.shape, name
        np.testing.assert_array_equal(a, b, err_msg=name)


def test_public_dispatch_uses_the_compiled_kernel_and_matches_the_reference():
    rng = np.random.default_rng(20260413)
    net = rng.normal(-200.0, 2500.0, size=(8760, 3, 4))
    cap = np.array([0.0, 5000.0, 10000.0, 40000.0])
    out = battery.dispatch(net, cap)
    ref, _ = _both(net, cap, False)
    for name in FIELDS:
        np.testing.assert_array_equal(getattr(out, name), getattr(ref, name), err_msg=name)
    assert battery._dispatch_compiled() is not None


@pytest.mark.parametrize(
    ("net_shape", "cap_shape"),
    [((5,), (0,)), ((5,), (2, 3, 4)), ((5, 4), (3, 1)), ((5, 1, 4), (2, 1))],
)
def test_scenario_axes_align_as_in_the_reference(net_shape, cap_shape):
    rng = np.random.default_rng(7)
    net = rng.normal(0.0, 2000.0, size=net_shape)
    cap = rng.uniform(1000.0, 9000.0, size=cap_shape)
    ref, fast = _both(net, cap, True)
    for name in FIELDS + SERIES:
        np.testing.assert_array_equal(getattr(ref, name), getattr(fast, name), err_msg=name)
