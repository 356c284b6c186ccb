"""Audit of the depth-control chapter (S1, paper sec:v-s1): cable checks and closed-loop plant.

Owns the ledger rows ``s1_*``. A pure consumer: our values are the keys of
``ctlib.verification.s1_depth.run().summary()`` (the numbers the chapter glues), the paper's
come from the ledger.
"""

from __future__ import annotations

from ctlib import cache, params
from ctlib.audit import (
    ClaimCheck,
    input_value,
    ledger_number,
    reproduced,
)
from ctlib.verification import s1_depth

PREFIXES = ("s1_",)


def paper_values() -> dict[str, float]:
    """The paper's numbers the chapter quotes, from the ledger (units in the keys)."""
    return {
        "paper_liftoff_s": ledger_number("s1_liftoff_duration"),
        "paper_n0_kn": ledger_number("s1_reserve_spec", index=0),
        "paper_bw_hz": ledger_number("s1_reserve_spec", index=-1),
    }


def claim_checks(result: s1_depth.Result | None = None) -> list[ClaimCheck]:
    """Our value of each claim owned by this chapter, from the S1 study at the reference.

    Parameters
    ----------
    result : ctlib.verification.s1_depth.Result, optional
        A reference run of the study (the chapter passes its own); default: the reference
        run, computed once per library version and read from the build's disk cache
        (:func:`ctlib.cache.study`) after that.
    """
    if result is None:  # the chapter's reference run, shared through the build's disk cache
        result = cache.study(s1_depth.run, s1_depth.Config(), params.reference())
    s = result.summary()
    return [
        reproduced(
            "s1_sag_check",
            abs(s["sag_err_pct"]),
            note=f"Newton on {s['n_segments']} lumped nodes vs the exact catenary at "
            f"{s['tension_n']:.0f} N: {s['sag_mm']:.2f} vs {s['sag_catenary_mm']:.2f} mm",
        ),
        reproduced(
            "s1_freq_check",
            abs(s["f_err_pct"]),
            note=f"gravity-free taut cable (D-40), signed {s['f_err_pct']:+.4f} % = "
            f"(N/π) sin(π/2N) - 1; under gravity {s['f_sag_hz']:.3f} Hz "
            f"(Irvine λ² = {s['irvine_lambda2_ratio']:.2f}, not gated)",
        ),
        reproduced(
            "s1_energy_check",
            s["drift_pct"],
            note="velocity Verlet, dt 2e-5 s, 5 s from a 1 cm first-mode shape; drift relative "
            "to the vibration energy; paper 0.008 %, gate ≤ 0.01 %",
        ),
        reproduced(
            "s1_cable_stiffness",
            s["k_cable_n_per_m"],
            note=f"{s['load_n']:.0f} N at midspan of the taut cable; with its sag the elastic "
            f"cable gives {s['k_cable_sag_n_per_m']:.1f} N/m (Irvine stiffening)",
        ),
        input_value(
            "s1_gauge_stiffness",
            s["gauge_stiffness_n_per_m"],
            note="input of the plant (k_g = 3e5 N/m, paper); "
            f"{s['k_ratio']:.0f} times the cable's point stiffness",
        ),
        reproduced(
            "s1_all_within_tol",
            s["within_tol_frac"],
            note=f"share of the {s['n_runs']} (controller, disturbance) runs with |z| ≤ "
            f"{s['tol_mm']:.0f} mm; worst {s['worst_mm']:.2f} mm",
        ),
        reproduced(
            "s1_tractor_peak_err",
            s["tr_peak_mm"],
            note=f"stone strike, no controller; lift-off {s['tr_lift_s']:.3f} s",
        ),
        reproduced(
            "s1_tractor_contact",
            s["tr_nmin_kn"],
            note=f"lowest contact force in the stone strike; range "
            f"{s['tr_nmin_kn']:.2f}-{s['tr_nmax_kn']:.2f} kN",
        ),
        reproduced(
            "s1_pid_peak_err",
            s["pid_peak_mm"],
            note=f"N0 = {s['reserve_kn']:.1f} kN, {s['bw_hz']:.0f} Hz actuator (D-40)",
        ),
        reproduced(
            "s1_liftoff_duration",
            s["pid_lift_s"],
            note="carriage PID, stone strike; paper ≤ 0.15 s (a bound), ours > 0: the wheel "
            "does unload",
        ),
        reproduced(
            "s1_reserve_spec",
            s["n0_5hz_kn"],
            note=f"smallest grid N0 without lift-off at every bandwidth ≥ {s['fast_hz']:.0f} Hz; "
            f"at ≥ {s['mid_hz']:.0f} Hz {s['n0_3hz_kn']:.3f} kN",
        ),
    ]
