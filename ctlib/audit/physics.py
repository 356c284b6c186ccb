"""Audit of the physics chapter: drivetrain, catenary, tension balance, anchor, motor, regen.

Owns the ledger rows ``eta_*``, ``phys_*``, ``cat_*``, ``tb_*``, ``anc_*``, ``mot_*`` and
``reg_*``. A pure consumer: our values come from :func:`ctlib.physics.chapter.summary` (per-implement
loads from the soil chapter's violin sampler when it is installed, see
:func:`ctlib.physics.drafts.implement_loads`; otherwise the loads the paper prints, which the
notes then say), the paper's from the claims ledger.
"""

from __future__ import annotations

import sys

import pandas as pd

from ctlib import params, physics
from ctlib.audit import (
    ClaimCheck,
    Part,
    audit_frame,
    diverges,
    input_value,
    ledger,
    ledger_number,
    ledger_value,
    not_checkable,
    part,
    reproduced,
)
from ctlib.physics import drivetrain

PREFIXES = ("eta_", "phys_", "cat_", "tb_", "anc_", "mot_", "reg_")

#: How the paper names each co-designed tool in its prose (for the named-set claims).
_PAPER_NAME = {
    "ripper": "narrow ripper",
    "chisel": "narrow chisel",
    "disk": "disk",
    "cultivator": "cultivator",
    "sweep": "sweep",
    "planter": "planter",
    "drill": "drill",
    "hoe": "rotary hoe",
    "sprayer": "sprayer",
    "mower": "mower",
}


def _ledger_text(claim_id: str) -> str:
    return str(ledger().loc[claim_id, "value"])


def _count_check(
    claim_id: str,
    ours: int,
    note: str,
    reason: str,
    basis: str = "spec_decision",
    parts: tuple[Part, ...] = (),
) -> ClaimCheck:
    """An exact auger-count claim (the ledger's count, ±0).

    Reproduced when it and its parts hold, else diverges with ``reason``.
    """
    check = reproduced(claim_id, ours, note=note, parts=parts)
    if check.within_tolerance:
        return check
    return diverges(claim_id, ours, reason=f"{reason}; {note}", basis=basis, parts=parts)


def claim_checks() -> list[ClaimCheck]:
    """Our value of each claim owned by this chapter, from :func:`ctlib.physics.chapter.summary`."""
    p = params.reference()
    s = physics.summary(p)
    checks: list[ClaimCheck] = []

    # --- drivetrain (sec:drivetrain) --------------------------------------------------------
    for preset, suffix in (("baseline", "base"), ("premium", "prem")):
        comp = drivetrain.component_efficiencies(preset)
        for comp_id, value in comp.items():
            checks.append(
                input_value(
                    f"eta_{comp_id}_{suffix}", value, note="input, data/drivetrain_presets.csv"
                )
            )
    eta_base, eta_prem = s["eta_base_frac"], s["eta_prem_frac"]
    checks += [
        reproduced(
            "eta_product_base",
            eta_base,
            note=f"exact product {eta_base:.4f}; motor sizing uses the printed 0.50 (D-03)",
            arithmetic=True,
        ),
        reproduced(
            "eta_product_prem",
            eta_prem,
            note=f"exact product {eta_prem:.4f}; motor sizing uses the printed 0.74",
            arithmetic=True,
        ),
        reproduced(
            "eta_regen_credit",
            s["credit_pct"],
            note="credit factor 1.036 = 0.518 / 0.50, an assumption not derived from eq:regen (D-03)",
            arithmetic=True,
        ),
    ]
    checks += [
        reproduced(
            "eta_carriage_KE",
            s["ke_j"],
            note="1/2 x 250 kg x (2 km/h)^2 = 38.6 J, 0.03 % of the round's 124 kJ",
            arithmetic=True,
        ),
        input_value(
            "eta_regen_premium_cost",
            p.regen_drive_eur,
            note="input of the parameter set (regen_drive_eur)",
        ),
    ]

    # --- invariants (sec:physics) ------------------------------------------------------------
    checks.append(
        not_checkable(
            "phys_invariant_tests",
            f"a count of the original test file; ctlib.physics.invariants ships "
            f"{s['n_invariants']} analytic invariants ({s['n_invariants_hold']} hold), run by "
            "tests/physics/test_invariants.py: the spec's list of 22 without the Hetényi "
            "limit (it belongs to the p–y anchor model of sec:v-s7) plus six more",
            ours=float(s["n_invariants_hold"]),
        )
    )

    # --- catenary (sec:catenary, fig:f1) -----------------------------------------------------
    checks += [
        reproduced(
            "cat_parabolic_accuracy",
            s["parabolic_error_u03_pct"],
            note="exact/parabolic - 1 at u = 0.3 (series u²/12 + u⁴/360); below 1 % for all u < 0.3",
        ),
        input_value("cat_dyneema_weight", s["rope_mass_kg_m"], note="input"),
        reproduced(
            "cat_T_50m",
            s["t50_n"],
            note="w L²/(8 s), s = 0.5 m; the paper rounds 282 N to ≈0.3 kN; exact catenary "
            f"{s['t50_exact_n']:.1f} N",
        ),
        reproduced("cat_T_100m", s["t100_n"], note="same at L = 100 m (≈1.1 kN)"),
        reproduced("cat_T_2cm", s["t2cm_kn"], note="s = 0.02 m at 50 m"),
        reproduced(
            "cat_steel_ratio",
            s["steel_ratio"],
            note="equals the self-weight ratio 0.255 / 0.046",
            arithmetic=True,
        ),
        input_value("cat_sweep_range", None, note="sweep settings of fig:f1, used as given"),
    ]

    # --- tension balance (sec:tension-balance) ------------------------------------------------
    checks.append(
        reproduced(
            "tb_regime_sag_bound",
            s["thr_f1_n"],
            note=f"fig:f1 inputs (0.8 m support, 0.3 m clearance, bare rope); with fig:f2's inputs "
            f"(1.5 m, 0.10 m, 200 N carried) the threshold is {s['thr_f2_n']:.0f} N (D-25)",
        )
    )

    # --- anchor (sec:anchor, fig:f2) -----------------------------------------------------------
    checks += [
        input_value("anc_khand_cap", s["khand_n"], note="input, data/anchor_capacity.csv"),
        input_value("anc_magnum_cap", s["magnum_kn"], note="input"),
        input_value("anc_sf", s["safety_factor_ratio"], note="input"),
        reproduced(
            "anc_9auger_khand_line",
            s["line_khand_kn"],
            note=f"allowable at SF 1.15: {s['allow_khand_kn']:.2f} kN (D-10)",
            arithmetic=True,
        ),
        reproduced(
            "anc_9auger_magnum_line",
            s["line_magnum_kn"],
            note=f"allowable at SF 1.15: {s['allow_magnum_kn']:.2f} kN",
            arithmetic=True,
        ),
        reproduced(
            "anc_ref_p50_magnum",
            s["n_magnum_p50"],
            note="1.15 x 1800 / 2000 = 1.04",
            arithmetic=True,
        ),
        reproduced(
            "anc_ref_p90_magnum",
            s["n_magnum_p90"],
            note="1.15 x 3000 / 2000 = 1.73",
            arithmetic=True,
        ),
        reproduced(
            "anc_ref_p50_khand", s["n_khand_p50"], note="1.15 x 1800 / 400 = 5.18", arithmetic=True
        ),
        reproduced(
            "anc_ref_p90_khand", s["n_khand_p90"], note="1.15 x 3000 / 400 = 8.63", arithmetic=True
        ),
        reproduced(
            "anc_overprovision",
            s["overprovision_ratio"],
            note="9 installed augers over the 2 the reference needs on the 2 kN nominal",
            arithmetic=True,
        ),
    ]
    conv_sweep = s["load_conventional_sweep_p50_n"]
    checks += [
        reproduced(
            "anc_conv_khand",
            s["n_khand_conventional_sweep_p50"],
            note=f"upper end: sweep plough {conv_sweep:.0f} N; lower end: 8 kN",
            parts=(
                part(
                    "lower end (8 kN)",
                    s["n_khand_conventional_low"],
                    paper=ledger_value("anc_conv_khand", "paper_low"),
                    abs_tol=ledger_value("anc_conv_khand", "abs_tol"),
                ),
            ),
        ),
        reproduced(
            "anc_conv_magnum",
            s["n_magnum_conventional_sweep_p50"],
            note="upper end: sweep plough; lower end: 8 kN",
            parts=(
                part(
                    "lower end (8 kN)",
                    s["n_magnum_conventional_low"],
                    paper=ledger_value("anc_conv_magnum", "paper_low"),
                    abs_tol=ledger_value("anc_conv_magnum", "abs_tol"),
                ),
            ),
        ),
    ]
    src = f"loads: {s['loads_origin']}"
    cult = s["load_cultivator_p50_n"]
    checks.append(
        _count_check(
            "anc_khand_cultivator",
            s["n_khand_cultivator_p50"],
            note=f"P50 {cult:.0f} N, 1.15 x P50 / 400 = {1.15 * cult / 400:.2f}; {src}",
            reason="D-09: the paper counts on 1.4 kN; the model P50 gives 4 augers",
            basis="spec_decision",
        )
    )
    for short in ("planter", "hoe", "sprayer", "mower"):
        load = s[f"load_{short}_p50_n"]
        checks.append(
            _count_check(
                f"anc_khand_{short}",
                s[f"n_khand_{short}_p50"],
                note=f"P50 {load:.0f} N, ratio {1.15 * load / 400:.2f}; {src}",
                reason="count differs from the paper's",
            )
        )
    rip50, rip90 = s["load_ripper_p50_n"], s["load_ripper_p90_n"]
    checks += [
        _count_check(
            "anc_khand_ripper_p50",
            s["n_khand_ripper_p50"],
            note=f"ratio 1.15 x {rip50:.0f} / 400 = {1.15 * rip50 / 400:.3f} -> 9, at the "
            f"installed count; {src}",
            reason="count differs from the paper's",
        ),
        _count_check(
            "anc_ripper_p90",
            s["n_khand_ripper_p90"],
            note=f"P90 {rip90:.1f} N ({100 * (rip90 / 3800 - 1):+.1f} % vs the paper's 3.8 kN), "
            f"ratio {1.15 * rip90 / 400:.3f}; {src}",
            reason="the paper counts on the P90 rounded to 3.8 kN (ratio 10.93 -> 11); the "
            "unrounded P90 crosses 11.0 and needs 12; either way it exceeds the 9-auger Anchor",
            basis="paper_inconsistent",
        ),
    ]
    heavy = {k: s[f"n_khand_{k}_p50"] for k in ("disk", "chisel", "drill", "sweep")}
    heavy_text = ", ".join(f"{k} {v}" for k, v in heavy.items())
    checks.append(
        _count_check(
            "anc_khand_heavy4",
            max(heavy.values()),
            note=f"10-15 over the four: {heavy_text}; {src}",
            parts=(
                part(
                    "lower end (fewest augers of the four)",
                    min(heavy.values()),
                    paper=ledger_value("anc_khand_heavy4", "paper_low"),
                    abs_tol=ledger_value("anc_khand_heavy4", "abs_tol"),
                ),
            ),
            reason="count differs from the paper's",
        )
    )
    sweep90 = s["load_sweep_p90_n"]
    checks.append(
        _count_check(
            "anc_magnum_sweep_p90",
            s["n_magnum_sweep_p90"],
            note=f"P90 {sweep90:.0f} N, ratio {1.15 * sweep90 / 2000:.2f}; {src}",
            reason="count differs from the paper's",
        )
    )
    n_chisel = s["n_magnum_conventional_chisel_p50"]
    n_sweep = s["n_magnum_conventional_sweep_p50"]
    checks.append(
        _count_check(
            "anc_magnum_conv_heavy",
            n_chisel,
            note=f"chisel plough {n_chisel}, sweep plough {n_sweep}",
            parts=(
                part(
                    "sweep plough",
                    n_sweep,
                    paper=ledger_value("anc_magnum_conv_heavy"),
                    abs_tol=ledger_value("anc_magnum_conv_heavy", "abs_tol"),
                ),
            ),
            reason="count differs from the paper's",
        )
    )
    feasible = str(s["feasible_tools"]).split(", ") if s["feasible_tools"] else []
    checks.append(
        _count_check(
            "anc_light_feasible_set",
            s["n_feasible"],
            note=f"n_Khand(P50) <= 9 (D-10): {', '.join(feasible)}; {src}",
            parts=(
                part(
                    "every tool we find feasible is one the paper names",
                    sum(_PAPER_NAME[t] in _ledger_text("anc_light_feasible_set") for t in feasible),
                    low=len(feasible),
                ),
            ),
            reason="feasible set differs from the paper's",
        )
    )

    # --- motor (sec:motor, tab:motor) ---------------------------------------------------------
    checks += [
        input_value(
            "mot_choice",
            s["motor_cont_kw"],
            note=f"design choice (parameter set), peak {s['motor_peak_kw']:.1f} kW; covers "
            f"tab:motor's {s['p_cont_base_kw']:.2f} / {s['p_peak_base_kw']:.2f} kW",
        ),
        reproduced("mot_base_cont", s["p_cont_base_kw"]),
        reproduced("mot_base_peak", s["p_peak_base_kw"]),
        reproduced(
            "mot_prem_cont",
            s["p_cont_prem_kw"],
            note="printed eta 0.74; with the exact 0.7425 it is 1.010 kW",
        ),
        reproduced("mot_prem_peak", s["p_peak_prem_kw"]),
    ]
    checks.append(
        reproduced(
            "mot_conventional_need",
            s["conv_kw"],
            note=f"our reading (the paper does not derive it): median conventional P50 "
            f"{1e3 * s['conv_median_kn']:.0f} N ({s['conv_origin']}) at 1.5 km/h and eta 0.50",
        )
    )

    # --- regen (sec:regen) --------------------------------------------------------------------
    checks += [
        input_value(
            "reg_params",
            None,
            note="inputs of eq:regen (regen.REGEN_EFFICIENCY = 0.55, regen.ROLLING_RESISTANCE = 0.06)",
        ),
        reproduced(
            "reg_flat_zero",
            s["regen_flat_j"],
            note="eq:regen is negative on flat ground and clipped to zero",
        ),
        reproduced(
            "reg_grade_threshold",
            s["threshold_grade_pct"],
            note="exact condition tan(theta) > mu_r, i.e. grade > 100 mu_r (the paper writes sin)",
            arithmetic=True,
        ),
    ]
    return checks


def paper_values() -> dict[str, float]:
    """The paper's own values the physics chapter quotes, from the claims ledger.

    ``paper_t50_kn`` (the sag-floor pretension at 50 m, cat_T_50m) [kN] and the paper's
    loose-sand auger counts of the cultivator at P50 (``paper_n_khand_cultivator_p50``) and of
    the narrow ripper at P90 (``paper_n_khand_ripper_p90``) [-].
    """
    return {
        "paper_t50_kn": ledger_number("cat_T_50m"),
        "paper_n_khand_cultivator_p50": ledger_value("anc_khand_cultivator"),
        "paper_n_khand_ripper_p90": ledger_value("anc_ripper_p90"),
    }


def comparison_frame() -> pd.DataFrame:
    """Our value beside the paper's for the chapter's numeric claims that are not inputs.

    Columns ``quantity``, ``paper``, ``ours``, ``tolerance``, ``status``; indexed by claim id.
    """
    frame = audit_frame({"physics": sys.modules[__name__]})
    numeric = frame[(frame["status"] != "not_numeric") & ~frame["note"].str.startswith("input")]
    return numeric.set_index("claim_id")[["quantity", "paper", "ours", "tolerance", "status"]]
