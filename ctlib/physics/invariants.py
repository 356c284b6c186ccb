"""Analytic invariants of the physics sub-models, shipped as runnable checks.

The paper verifies its cable and drivetrain models against 22 analytic invariants (sag
monotonicity, Hooke's law, energy conservation on the regen leg, ...). Each invariant here
is a function that evaluates the ctlib models on a grid of inputs and returns whether the
invariant holds; ``tests/physics/test_invariants.py`` runs them all and the audit counts
them. The spec's list (models §25) is covered except the Hetényi beam-on-elastic-foundation
limit, which belongs to the nonlinear p–y anchor model of sec:v-s7; a few invariants are
added (catenary shape, arc-length quadrature, inverse solver, kinetic energy).
"""

from __future__ import annotations

from collections.abc import Callable

import numpy as np
import pandas as pd

from ctlib.errors import ParameterError
from ctlib.physics import anchor, catenary, drivetrain, motor, regen, tension
from ctlib.physics.cables import DESIGN_CABLE, cable

__all__ = ["INVARIANTS", "check_invariants"]

# Grids shared by the checks: tensions 50 N - 50 kN, spans 5 - 200 m, the three rope weights.
_T = np.geomspace(50.0, 5.0e4, 61)[:, None]
_L = np.array([5.0, 25.0, 50.0, 75.0, 100.0, 200.0])[None, :]
_W = cable(DESIGN_CABLE).weight_n_per_m
_GRADES = np.linspace(-15.0, 30.0, 181)


def _sag_monotone_tension() -> bool:
    s = catenary.sag_exact_m(_T, _W, _L)
    return bool(np.all(np.diff(s, axis=0) < 0))


def _sag_monotone_span() -> bool:
    s = catenary.sag_exact_m(_T, _W, _L)
    return bool(np.all(np.diff(s, axis=1) > 0))


def _parabolic_limit() -> bool:
    u = np.linspace(1e-4, 0.3, 300)
    t = 1000.0
    span = 2 * t * u / _W
    ratio = catenary.sag_exact_m(t, _W, span) / catenary.sag_parabolic_m(t, _W, span)
    # below 1 % and following the series 1 + u^2/12 to fourth order
    return bool(np.all(ratio - 1 < 0.01) and np.allclose(ratio, 1 + u**2 / 12, atol=u**4 / 100))


def _weightless_cable() -> bool:
    t, span = np.array([10.0, 1e3, 1e5]), 50.0
    return bool(
        np.all(catenary.sag_exact_m(t, 0.0, span) == 0)
        and np.all(catenary.arc_length_m(t, 0.0, span) == span)
        and np.all(catenary.end_tension_n(t, 0.0, span) == t)
    )


def _exact_not_below_parabolic() -> bool:
    return bool(np.all(catenary.sag_exact_m(_T, _W, _L) >= catenary.sag_parabolic_m(_T, _W, _L)))


def _arc_exceeds_span() -> bool:
    return bool(np.all(catenary.arc_length_m(_T, _W, _L) > _L))


def _end_tension() -> bool:
    # T_end = T_h cosh(u) >= T_h and equals T_h + w s (tension grows with height by w per metre)
    t_end = catenary.end_tension_n(_T, _W, _L)
    sag = catenary.sag_exact_m(_T, _W, _L)
    return bool(np.all(t_end >= _T) and np.allclose(t_end, _T + _W * sag, rtol=1e-10))


def _invalid_inputs_raise() -> bool:
    bad_calls: list[Callable[[], object]] = [
        lambda: catenary.sag_exact_m(0.0, _W, 50.0),
        lambda: catenary.sag_exact_m(-5.0, _W, 50.0),
        lambda: catenary.sag_exact_m(1000.0, -0.1, 50.0),
        lambda: catenary.sag_exact_m(1000.0, _W, 0.0),
        lambda: catenary.sag_parabolic_m(1000.0, _W, np.nan),
        lambda: drivetrain.chain_efficiency([0.9, 1.2]),
        lambda: drivetrain.chain_efficiency([0.9, 0.0]),
        lambda: motor.motor_power_w(1800.0, 1.5, 1.01),
        lambda: tension.tension_balance(-1.0, _W, 50.0),
        lambda: anchor.augers_required(1800.0, 0.0),
        lambda: regen.regen_energy_j(0.1, -1.0),
    ]
    for call in bad_calls:
        try:
            call()
        except ParameterError:
            continue
        return False
    return True


def _hooke() -> bool:
    ea = cable(DESIGN_CABLE).axial_stiffness_n
    t = np.linspace(0.0, 12e3, 25)[:, None]
    length = np.array([10.0, 50.0, 100.0])[None, :]
    d = catenary.elastic_stretch_m(t, length, ea)
    return bool(
        np.allclose(d, t * length / ea, rtol=1e-12)
        and np.allclose(catenary.elastic_stretch_m(2 * t, length, ea), 2 * d)
        and np.allclose(catenary.elastic_stretch_m(t, 2 * length, ea), 2 * d)
    )


def _chain_products() -> bool:
    return bool(
        abs(drivetrain.one_way_efficiency("baseline") - 0.5014209024) < 1e-12
        and abs(drivetrain.one_way_efficiency("premium") - 0.742500468) < 1e-12
        and drivetrain.one_way_efficiency("baseline", printed=True) == 0.50
        and drivetrain.one_way_efficiency("premium", printed=True) == 0.74
    )


def _effective_above_one_way() -> bool:
    eta = np.linspace(0.3, 0.95, 14)
    return bool(np.all(drivetrain.effective_efficiency(eta) > eta))


def _motor_linear() -> bool:
    f = np.linspace(0.0, 8000.0, 9)[:, None]
    v = np.array([0.5, 1.5, 2.5])[None, :]
    p = motor.motor_power_w(f, v, 0.5)
    return bool(
        np.allclose(motor.motor_power_w(3 * f, v, 0.5), 3 * p)
        and np.allclose(motor.motor_power_w(f, 3 * v, 0.5), 3 * p)
    )


def _lossless_motor() -> bool:
    f, v = np.array([143.0, 1800.0, 3000.0]), 1.5
    return bool(np.allclose(motor.motor_power_w(f, v, 1.0), f * v / 3.6, rtol=1e-14))


def _regen_nonnegative() -> bool:
    theta = regen.grade_to_slope_rad(_GRADES)
    mu = np.array([0.0, 0.03, 0.06, 0.2])[:, None]
    return bool(np.all(regen.regen_energy_j(theta, 50.0, rolling_resistance=mu) >= 0))


def _regen_flat_zero() -> bool:
    return bool(regen.regen_energy_j(0.0, np.array([1.0, 50.0, 500.0])).max() == 0.0)


def _regen_threshold() -> bool:
    theta = regen.grade_to_slope_rad(_GRADES)
    e = regen.regen_energy_j(theta, 50.0)
    above = np.tan(theta) > regen.ROLLING_RESISTANCE + 1e-12
    below = np.tan(theta) < regen.ROLLING_RESISTANCE - 1e-12
    return bool(np.all(e[above] > 0) and np.all(e[below] == 0))


def _regen_linear_distance() -> bool:
    theta = regen.grade_to_slope_rad(np.array([8.0, 12.0, 20.0]))
    e = regen.regen_energy_j(theta, 50.0)
    return bool(np.allclose(regen.regen_energy_j(theta, 150.0), 3 * e))


def _regen_energy_conservation() -> bool:
    theta = regen.grade_to_slope_rad(_GRADES)
    b = regen.return_leg_balance(theta, 50.0)
    spent = b["rolling_j"] + b["recovered_j"] + b["conversion_loss_j"] - b["deficit_j"]
    return bool(np.allclose(b["potential_j"], spent, rtol=1e-12, atol=1e-9))


def _regime_switch() -> bool:
    threshold = tension.sag_bound_threshold_n(_W, 50.0)
    drafts = threshold * np.array([0.5, 1 - 1e-6, 1 + 1e-6, 2.0])
    tb = tension.tension_balance(drafts, _W, 50.0)
    jump = abs(tb.tension_anchor_n[2] - tb.tension_anchor_n[1]) / threshold
    return bool(np.array_equal(tb.sag_bound, [True, True, False, False]) and jump < 1e-5)


def _sag_bound_clearance() -> bool:
    tb = tension.tension_balance(np.linspace(0.0, 900.0, 10), _W, 50.0)
    return bool(np.all(tb.sag_bound) and np.allclose(tb.clearance_m, tension.MIN_CLEARANCE_M))


def _anchor_tension_above_horizontal() -> bool:
    tb = tension.tension_balance(np.linspace(0.0, 16000.0, 81), _W, np.array([[50.0], [100.0]]))
    return bool(np.all(tb.tension_anchor_n >= tb.tension_h_anchor_n))


def _auger_count() -> bool:
    load = np.linspace(0.0, 20000.0, 4001)
    n = anchor.augers_required(load, 400.0)
    expected = np.maximum(1, np.ceil(np.round(1.15 * load / 400.0, 9)))
    return bool(np.all(np.diff(n) >= 0) and np.all(np.diff(n) <= 1) and np.array_equal(n, expected))


def _taut_string() -> bool:
    rope = cable(DESIGN_CABLE)
    t = np.array([500.0, 2000.0, 8000.0])
    f1 = catenary.taut_string_frequency_hz(t, rope.mass_kg_per_m, 50.0)
    return bool(
        np.allclose(f1, np.sqrt(t / rope.mass_kg_per_m) / 100.0)
        and np.allclose(catenary.taut_string_frequency_hz(4 * t, rope.mass_kg_per_m, 50.0), 2 * f1)
        and np.allclose(catenary.taut_string_frequency_hz(t, rope.mass_kg_per_m, 50.0, 3), 3 * f1)
    )


def _shape_meets_sag() -> bool:
    return bool(
        np.allclose(catenary.catenary_height_m(_L / 2, _T, _W), catenary.sag_exact_m(_T, _W, _L))
    )


def _arc_length_quadrature() -> bool:
    t, span = 300.0, 100.0
    x = np.linspace(-span / 2, span / 2, 20001)
    y = catenary.catenary_height_m(x, t, _W)
    numeric = np.sum(np.hypot(np.diff(x), np.diff(y)))
    return bool(abs(numeric / catenary.arc_length_m(t, _W, span) - 1) < 1e-8)


def _inverse_solver() -> bool:
    sag = np.array([0.02, 0.5, 1.4, 10.0, 80.0])[:, None]
    t = catenary.tension_for_sag_n(sag, _W, _L)
    return bool(np.allclose(catenary.sag_exact_m(t, _W, _L), sag, rtol=1e-9))


def _kinetic_energy() -> bool:
    v = np.array([1.0, 2.0, 4.0])
    e = regen.kinetic_energy_j(250.0, v)
    return bool(np.allclose(e, 0.5 * 250.0 * (v / 3.6) ** 2) and np.allclose(e[1:], 4 * e[:-1]))


#: name -> (statement, check). The first 21 are the spec's list (models §25) without Hetényi.
INVARIANTS: dict[str, tuple[str, Callable[[], bool]]] = {
    "sag_monotone_tension": (
        "sag decreases as the horizontal tension rises",
        _sag_monotone_tension,
    ),
    "parabolic_limit": ("exact/parabolic sag < 1.01 and ~ 1 + u²/12 for u < 0.3", _parabolic_limit),
    "weightless_cable": ("w = 0 gives zero sag, arc = L, end tension = T_h", _weightless_cable),
    "exact_not_below_parabolic": ("exact sag >= parabolic sag", _exact_not_below_parabolic),
    "arc_exceeds_span": ("a sagging cable is longer than its span", _arc_exceeds_span),
    "end_tension": ("end tension >= T_h and = T_h + w s", _end_tension),
    "invalid_inputs_raise": ("non-physical inputs raise ParameterError", _invalid_inputs_raise),
    "hooke": ("stretch linear in tension and in length (Hooke)", _hooke),
    "chain_products": ("chain products 0.5014 / 0.7425 (printed 0.50 / 0.74)", _chain_products),
    "effective_above_one_way": ("the regen credit raises the efficiency", _effective_above_one_way),
    "motor_linear": ("motor power linear in force and speed", _motor_linear),
    "lossless_motor": ("P(eta = 1) = F v", _lossless_motor),
    "regen_nonnegative": ("regenerated energy is never negative", _regen_nonnegative),
    "regen_flat_zero": ("no regeneration on flat ground", _regen_flat_zero),
    "regen_threshold": ("regen positive only where tan(theta) > mu_r", _regen_threshold),
    "regen_linear_distance": ("regen linear in the return-leg length", _regen_linear_distance),
    "regime_switch": (
        "regime switches at T_sag(budget), anchor tension continuous",
        _regime_switch,
    ),
    "sag_bound_clearance": ("sag-bound clearance equals c_min", _sag_bound_clearance),
    "anchor_tension_above_horizontal": ("T_anchor >= T_h,anchor", _anchor_tension_above_horizontal),
    "auger_count": ("auger count = ceil(1.15 T / c), monotone, unit steps", _auger_count),
    "taut_string": ("taut-string frequency n/(2L) sqrt(T/mu)", _taut_string),
    "sag_monotone_span": ("sag increases with the span", _sag_monotone_span),
    "regen_energy_conservation": (
        "return leg: potential = rolling + recovered + conversion loss",
        _regen_energy_conservation,
    ),
    "shape_meets_sag": ("eq:catenary at x = L/2 equals eq:sag-exact", _shape_meets_sag),
    "arc_length_quadrature": (
        "closed-form arc length = quadrature of the shape",
        _arc_length_quadrature,
    ),
    "inverse_solver": ("tension_for_sag inverts the exact sag", _inverse_solver),
    "kinetic_energy": ("carriage kinetic energy m v²/2", _kinetic_energy),
}


def check_invariants() -> pd.DataFrame:
    """Run every invariant; one row each with its statement and whether it holds."""
    rows = [
        {"invariant": name, "statement": text, "holds": bool(check())}
        for name, (text, check) in INVARIANTS.items()
    ]
    return pd.DataFrame(rows).set_index("invariant")
