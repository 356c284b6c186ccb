"""Audit of the depth-control chapter (S1, paper sec:v-s1): cable checks and closed-loop plant.

Owns the ledger rows ``s1_*``. Constants are the spec's (models §22, decision D-40).
"""

from __future__ import annotations

from functools import cache

import numpy as np

from ctlib.audit import (
    ClaimCheck,
    input_value,
    reproduced,
)
from ctlib.verification.s1_depth import model as dc

PREFIXES = ("s1_",)

#: (controller label, plant factory, controller) of the closed-loop comparison.
CASES = (("carriage PID", "pid"), ("carriage MPC", "mpc"), ("heavy tractor", "none"))
#: Simulated time per disturbance: the ramp needs its 5 s rise. [s]
DURATION_S = {"stone": 3.0, "hardpan": 3.0, "ramp": 6.0}


@cache
def runs() -> dict[tuple[str, str], dc.DepthResult]:
    """Every (controller, disturbance) run of the chapter, cached (about 3 s)."""
    out = {}
    for label, controller in CASES:
        plant = dc.tractor_plant() if controller == "none" else dc.carriage_plant()
        for kind in dc.DISTURBANCES:
            out[label, kind] = dc.simulate(plant, kind, controller, duration_s=DURATION_S[kind])
    return out


@cache
def reference_envelope() -> dc.Envelope:
    """fig:f24 grid of models §22 (9 reserves × 8 bandwidths, one vectorised loop)."""
    return dc.envelope()


def claim_checks() -> list[ClaimCheck]:
    """Our value of each claim owned by this chapter (about 6 s once, then cached)."""
    sag = dc.cable_sag_check()
    freq = dc.cable_frequency_check()
    energy = dc.cable_energy_check()
    stiff = dc.cable_point_stiffness(gravity=False)
    stiff_sagged = dc.cable_point_stiffness()
    r = runs()
    peaks_m = np.array([float(res.peak_error_m) for res in r.values()])
    within = float(np.mean(peaks_m <= dc.DEPTH_TOLERANCE_M))
    tractor = r["heavy tractor", "stone"]
    pid = r["carriage PID", "stone"]
    env = reference_envelope()
    n0_5hz = dc.minimum_reserve_n(env, 5.0)
    n0_3hz = dc.minimum_reserve_n(env, 3.0)
    return [
        reproduced(
            "s1_sag_check",
            abs(sag["error_pct"]),
            note=f"Newton on 50 lumped nodes vs the exact catenary at 1800 N: "
            f"{1e3 * sag['sag_lumped_m']:.2f} vs {1e3 * sag['sag_catenary_m']:.2f} mm",
        ),
        reproduced(
            "s1_freq_check",
            abs(freq["error_pct"]),
            note=f"gravity-free taut cable (D-40), signed {freq['error_pct']:+.4f} % = "
            f"(N/π) sin(π/2N) - 1; under gravity {freq['f_sagged_hz']:.3f} Hz "
            f"(Irvine λ² = {freq['irvine_lambda2']:.2f}, not gated)",
        ),
        reproduced(
            "s1_energy_check",
            energy["drift_pct"],
            note="velocity Verlet, dt 2e-5 s, 5 s from a 1 cm first-mode shape; drift relative "
            "to the vibration energy; paper 0.008 %, gate ≤ 0.01 %",
        ),
        reproduced(
            "s1_cable_stiffness",
            stiff["stiffness_n_per_m"],
            note=f"1 N at midspan of the taut cable; with its sag the elastic cable gives "
            f"{stiff_sagged['stiffness_n_per_m']:.1f} N/m (Irvine stiffening)",
        ),
        input_value(
            "s1_gauge_stiffness",
            3e5,
            note="input of the plant (k_g = 3e5 N/m, paper); "
            f"{3e5 / stiff['stiffness_n_per_m']:.0f} times the cable's point stiffness",
        ),
        reproduced(
            "s1_all_within_tol",
            within,
            note=f"share of the 9 (controller, disturbance) runs with |z| ≤ 20 mm; worst "
            f"{1e3 * peaks_m.max():.2f} mm",
        ),
        reproduced(
            "s1_tractor_peak_err",
            1e3 * float(tractor.peak_error_m),
            note=f"stone strike, no controller; lift-off {float(tractor.liftoff_s):.3f} s",
        ),
        reproduced(
            "s1_tractor_contact",
            float(tractor.min_contact_n) / 1e3,
            note=f"lowest contact force in the stone strike; range "
            f"{float(tractor.min_contact_n) / 1e3:.2f}-{float(tractor.max_contact_n) / 1e3:.2f} kN",
        ),
        reproduced(
            "s1_pid_peak_err",
            1e3 * float(pid.peak_error_m),
            note="N0 = 1.6 kN, 2 Hz actuator (D-40)",
        ),
        reproduced(
            "s1_liftoff_duration",
            float(pid.liftoff_s),
            note="carriage PID, stone strike; paper ≤ 0.15 s (a bound), ours > 0: the wheel "
            "does unload",
        ),
        reproduced(
            "s1_reserve_spec",
            n0_5hz / 1e3,
            note=f"smallest grid N0 without lift-off at every bandwidth ≥ 5 Hz; at ≥ 3 Hz "
            f"{n0_3hz / 1e3:.3f} kN",
        ),
    ]
