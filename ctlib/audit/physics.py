"""Audit of the physics chapter: drivetrain, catenary, tension balance, anchor, motor, regen.

Owns the ledger rows ``eta_*``, ``phys_*``, ``cat_*``, ``tb_*``, ``anc_*``, ``mot_*`` and
``reg_*``. Per-implement loads come from the soil chapter's violin sampler when it is
installed (:mod:`ctlib.physics.drafts`); otherwise from the loads the paper prints, which the
notes then say.
"""

from __future__ import annotations

from functools import cache

from ctlib import params
from ctlib.audit import (
    ClaimCheck,
    Part,
    diverges,
    input_value,
    ledger,
    ledger_value,
    not_checkable,
    part,
    reproduced,
)
from ctlib.physics import anchor, catenary, drafts, drivetrain, motor, regen, tension
from ctlib.physics.cables import DESIGN_CABLE, cable
from ctlib.physics.invariants import check_invariants

PREFIXES = ("eta_", "phys_", "cat_", "tb_", "anc_", "mot_", "reg_")

# Soil-chapter implement ids (spec data.md §1.2) -> short names of the ledger rows.
CODESIGNED = {
    "narrow_ripper_1shank": "ripper",
    "narrow_chisel_4tool": "chisel",
    "narrow_disk_1p5m": "disk",
    "narrow_cultivator_6tool": "cultivator",
    "narrow_sweep_1p5m": "sweep",
    "codesign_planter_4row": "planter",
    "codesign_drill_12row": "drill",
    "codesign_rotary_hoe_2m": "hoe",
    "codesign_sprayer_1m": "sprayer",
    "codesign_mower_1p5m": "mower",
}


@cache
def implement_loads() -> tuple[dict[str, float], str]:
    """Loads of the anchor findings keyed like :data:`drafts.PAPER_LOADS_N`, and their origin.

    Codesigned P50/P90 come from ``ctlib.soil.draft_percentiles(sampler="violin")`` when it
    is available, the conventional chisel and sweep plough P50 from its library run; the 8 kN
    lower end of the paper's conventional band and every load missing from the soil tables
    fall back to the paper's printed values.
    """
    loads = dict(drafts.PAPER_LOADS_N)
    frame = drafts.soil_drafts("violin")
    conv = drafts.conventional_p50_n()
    if conv is not None:
        for imp_id, key in (
            ("chisel_plow_twisted", "conventional_chisel_p50"),
            ("sweep_plow", "conventional_sweep_p50"),
        ):
            if imp_id in conv.index:
                loads[key] = float(conv[imp_id])
    if frame is None:
        return loads, "paper-printed loads (soil chapter not available)"
    found = 0
    for imp_id, short in CODESIGNED.items():
        if imp_id in frame.index:
            loads[f"{short}_p50"] = float(frame.loc[imp_id, "p50_n"])
            found += 1
            if f"{short}_p90" in loads:
                loads[f"{short}_p90"] = float(frame.loc[imp_id, "p90_n"])
    if found == 0:
        return loads, "paper-printed loads (soil table without the codesigned ids)"
    return loads, "soil chapter violin sampler (spec §7.3)"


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


def _count(load_n: float, reference: str) -> int:
    return int(anchor.augers_required(load_n, anchor.auger_capacity_n(reference)))


def _khand(load_n: float) -> int:
    return _count(load_n, anchor.WORST_CASE)


def _magnum(load_n: float) -> int:
    return _count(load_n, anchor.NOMINAL)


def _count_check(
    claim_id: str,
    ours: int,
    note: str,
    reason: str,
    basis: str = "spec_decision",
    parts: tuple[Part, ...] = (),
) -> ClaimCheck:
    """An exact auger-count claim (the ledger's count, ±0): reproduced when it and its parts
    hold, else diverges with ``reason``."""
    check = reproduced(claim_id, ours, note=note, parts=parts)
    if check.within_tolerance:
        return check
    return diverges(claim_id, ours, reason=f"{reason}; {note}", basis=basis, parts=parts)


def claim_checks() -> list[ClaimCheck]:
    """Our value of each claim owned by this chapter."""
    p = params.reference()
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
    eta_base = drivetrain.one_way_efficiency("baseline")
    eta_prem = drivetrain.one_way_efficiency("premium")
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
            100
            * (
                float(drivetrain.effective_efficiency(p.eta_one_way, p.regen_credit_factor))
                / p.eta_one_way
                - 1
            ),
            note="credit factor 1.036 = 0.518 / 0.50, an assumption not derived from eq:regen (D-03)",
            arithmetic=True,
        ),
    ]
    ke_j = float(regen.kinetic_energy_j(p.carriage_mass_kg, 2.0))
    checks += [
        reproduced(
            "eta_carriage_KE",
            ke_j,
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
    inv = check_invariants()
    checks.append(
        not_checkable(
            "phys_invariant_tests",
            f"a count of the original test file; ctlib.physics.invariants ships "
            f"{len(inv)} analytic invariants ({int(inv['holds'].sum())} hold), run by "
            "tests/physics/test_invariants.py: the spec's list of 22 without the Hetényi "
            "limit (it belongs to the p–y anchor model of sec:v-s7) plus six more",
            ours=float(inv["holds"].sum()),
        )
    )

    # --- catenary (sec:catenary, fig:f1) -----------------------------------------------------
    rope = cable(DESIGN_CABLE)
    steel = cable("steel_6x19_iwrc_8mm")
    w = rope.weight_n_per_m
    u = 0.3
    span_u = 2 * 1000.0 * u / w
    err_pct = 100 * (
        catenary.sag_exact_m(1000.0, w, span_u) / catenary.sag_parabolic_m(1000.0, w, span_u) - 1
    )
    t50 = float(catenary.sag_floor_tension_n(w, 50.0))
    t100 = float(catenary.sag_floor_tension_n(w, 100.0))
    t2cm = float(catenary.sag_floor_tension_n(w, 50.0, 0.02))
    t50_steel = float(catenary.sag_floor_tension_n(steel.weight_n_per_m, 50.0))
    checks += [
        reproduced(
            "cat_parabolic_accuracy",
            err_pct,
            note="exact/parabolic - 1 at u = 0.3 (series u²/12 + u⁴/360); below 1 % for all u < 0.3",
        ),
        input_value("cat_dyneema_weight", rope.mass_kg_per_m, note="input"),
        reproduced(
            "cat_T_50m",
            t50,
            note="w L²/(8 s), s = 0.5 m; the paper rounds 282 N to ≈0.3 kN; exact catenary "
            f"{float(catenary.sag_floor_tension_n(w, 50.0, exact=True)):.1f} N",
        ),
        reproduced("cat_T_100m", t100, note="same at L = 100 m (≈1.1 kN)"),
        reproduced("cat_T_2cm", t2cm / 1e3, note="s = 0.02 m at 50 m"),
        reproduced(
            "cat_steel_ratio",
            t50_steel / t50,
            note="equals the self-weight ratio 0.255 / 0.046",
            arithmetic=True,
        ),
        input_value("cat_sweep_range", None, note="sweep settings of fig:f1, used as given"),
    ]

    # --- tension balance (sec:tension-balance) ------------------------------------------------
    thr_f1 = float(
        tension.sag_bound_threshold_n(
            w,
            50.0,
            catenary.FIG_F1_SUPPORT_HEIGHT_M,
            catenary.FIG_F1_CLEARANCE_M,
            cable_borne_weight_n=0.0,
        )
    )
    thr_f2 = float(tension.sag_bound_threshold_n(w, 50.0))
    checks.append(
        reproduced(
            "tb_regime_sag_bound",
            thr_f1,
            note=f"fig:f1 inputs (0.8 m support, 0.3 m clearance, bare rope); with fig:f2's inputs "
            f"(1.5 m, 0.10 m, 200 N carried) the threshold is {thr_f2:.0f} N (D-25)",
        )
    )

    # --- anchor (sec:anchor, fig:f2) -----------------------------------------------------------
    loads, origin = implement_loads()
    khand_c = anchor.auger_capacity_n(anchor.WORST_CASE)
    magnum_c = anchor.auger_capacity_n(anchor.NOMINAL)
    n9 = anchor.ANCHOR_AUGERS
    ref50, ref90 = motor.REFERENCE_P50_DRAFT_N, motor.REFERENCE_P90_DRAFT_N
    checks += [
        input_value("anc_khand_cap", khand_c, note="input, data/anchor_capacity.csv"),
        input_value("anc_magnum_cap", magnum_c / 1e3, note="input"),
        input_value("anc_sf", anchor.AUGER_SAFETY_FACTOR, note="input"),
        reproduced(
            "anc_9auger_khand_line",
            float(anchor.nominal_capacity_n(n9, khand_c)) / 1e3,
            note=f"allowable at SF 1.15: {float(anchor.allowable_load_n(n9, khand_c)) / 1e3:.2f} kN (D-10)",
            arithmetic=True,
        ),
        reproduced(
            "anc_9auger_magnum_line",
            float(anchor.nominal_capacity_n(n9, magnum_c)) / 1e3,
            note=f"allowable at SF 1.15: {float(anchor.allowable_load_n(n9, magnum_c)) / 1e3:.2f} kN",
            arithmetic=True,
        ),
        reproduced(
            "anc_ref_p50_magnum", _magnum(ref50), note="1.15 x 1800 / 2000 = 1.04", arithmetic=True
        ),
        reproduced(
            "anc_ref_p90_magnum", _magnum(ref90), note="1.15 x 3000 / 2000 = 1.73", arithmetic=True
        ),
        reproduced(
            "anc_ref_p50_khand", _khand(ref50), note="1.15 x 1800 / 400 = 5.18", arithmetic=True
        ),
        reproduced(
            "anc_ref_p90_khand", _khand(ref90), note="1.15 x 3000 / 400 = 8.63", arithmetic=True
        ),
        reproduced(
            "anc_overprovision",
            n9 / max(_magnum(ref50), _magnum(ref90)),
            note="9 installed augers over the 2 the reference needs on the 2 kN nominal",
            arithmetic=True,
        ),
    ]
    conv_lo, conv_sweep = loads["conventional_low"], loads["conventional_sweep_p50"]
    checks += [
        reproduced(
            "anc_conv_khand",
            _khand(conv_sweep),
            note=f"upper end: sweep plough {conv_sweep:.0f} N; lower end: 8 kN",
            parts=(
                part(
                    "lower end (8 kN)",
                    _khand(conv_lo),
                    paper=ledger_value("anc_conv_khand", "paper_low"),
                    abs_tol=ledger_value("anc_conv_khand", "abs_tol"),
                ),
            ),
        ),
        reproduced(
            "anc_conv_magnum",
            _magnum(conv_sweep),
            note="upper end: sweep plough; lower end: 8 kN",
            parts=(
                part(
                    "lower end (8 kN)",
                    _magnum(conv_lo),
                    paper=ledger_value("anc_conv_magnum", "paper_low"),
                    abs_tol=ledger_value("anc_conv_magnum", "abs_tol"),
                ),
            ),
        ),
    ]
    src = f"loads: {origin}"
    cult = loads["cultivator_p50"]
    checks.append(
        _count_check(
            "anc_khand_cultivator",
            _khand(cult),
            note=f"P50 {cult:.0f} N, 1.15 x P50 / 400 = {1.15 * cult / 400:.2f}; {src}",
            reason="D-09: the paper counts on 1.4 kN; the model P50 gives 4 augers",
            basis="spec_decision",
        )
    )
    for short in ("planter", "hoe", "sprayer", "mower"):
        load = loads[f"{short}_p50"]
        checks.append(
            _count_check(
                f"anc_khand_{short}",
                _khand(load),
                note=f"P50 {load:.0f} N, ratio {1.15 * load / 400:.2f}; {src}",
                reason="count differs from the paper's",
            )
        )
    rip50, rip90 = loads["ripper_p50"], loads["ripper_p90"]
    checks += [
        _count_check(
            "anc_khand_ripper_p50",
            _khand(rip50),
            note=f"ratio 1.15 x {rip50:.0f} / 400 = {1.15 * rip50 / 400:.3f} -> 9, at the "
            f"installed count; {src}",
            reason="count differs from the paper's",
        ),
        _count_check(
            "anc_ripper_p90",
            _khand(rip90),
            note=f"P90 {rip90:.1f} N ({100 * (rip90 / 3800 - 1):+.1f} % vs the paper's 3.8 kN), "
            f"ratio {1.15 * rip90 / 400:.3f}; {src}",
            reason="the paper counts on the P90 rounded to 3.8 kN (ratio 10.93 -> 11); the "
            "unrounded P90 crosses 11.0 and needs 12; either way it exceeds the 9-auger Anchor",
            basis="paper_inconsistent",
        ),
    ]
    heavy = {k: _khand(loads[f"{k}_p50"]) for k in ("disk", "chisel", "drill", "sweep")}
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
    sweep90 = loads["sweep_p90"]
    checks.append(
        _count_check(
            "anc_magnum_sweep_p90",
            _magnum(sweep90),
            note=f"P90 {sweep90:.0f} N, ratio {1.15 * sweep90 / 2000:.2f}; {src}",
            reason="count differs from the paper's",
        )
    )
    n_chisel = _magnum(loads["conventional_chisel_p50"])
    n_sweep = _magnum(conv_sweep)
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
    feasible = sorted(
        short
        for short in CODESIGNED.values()
        if _khand(loads[f"{short}_p50"]) <= anchor.ANCHOR_AUGERS
    )
    checks.append(
        _count_check(
            "anc_light_feasible_set",
            len(feasible),
            note=f"n_Khand(P50) <= 9 (D-10): {', '.join(feasible)}; {src}",
            parts=(
                part(
                    "every tool we find feasible is one the paper names",
                    sum(_PAPER_NAME[s] in _ledger_text("anc_light_feasible_set") for s in feasible),
                    low=len(feasible),
                ),
            ),
            reason="feasible set differs from the paper's",
        )
    )

    # --- motor (sec:motor, tab:motor) ---------------------------------------------------------
    tab = motor.motor_table(speed_kmh=p.speed_ref_kmh)
    checks += [
        input_value(
            "mot_choice",
            p.motor_continuous_w / 1e3,
            note=f"design choice (parameter set), peak {p.motor_peak_w / 1e3:.1f} kW; covers "
            f"tab:motor's {tab.loc['baseline', 'continuous_kw']:.2f} / "
            f"{tab.loc['baseline', 'peak_kw']:.2f} kW",
        ),
        reproduced("mot_base_cont", tab.loc["baseline", "continuous_kw"]),
        reproduced("mot_base_peak", tab.loc["baseline", "peak_kw"]),
        reproduced(
            "mot_prem_cont",
            tab.loc["premium", "continuous_kw"],
            note="printed eta 0.74; with the exact 0.7425 it is 1.010 kW",
        ),
        reproduced("mot_prem_peak", tab.loc["premium", "peak_kw"]),
    ]
    conv_median_n, conv_origin = drafts.conventional_median_p50_n()
    conv_kw = float(motor.motor_power_w(conv_median_n, p.speed_ref_kmh, p.eta_one_way)) / 1e3
    checks.append(
        reproduced(
            "mot_conventional_need",
            conv_kw,
            note=f"our reading (the paper does not derive it): median conventional P50 "
            f"{conv_median_n:.0f} N ({conv_origin}) at 1.5 km/h and eta 0.50",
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
            float(regen.regen_energy_j(0.0, p.span_m, p.carriage_mass_kg)),
            note="eq:regen is negative on flat ground and clipped to zero",
        ),
        reproduced(
            "reg_grade_threshold",
            float(regen.regen_threshold_grade_pct()),
            note="exact condition tan(theta) > mu_r, i.e. grade > 100 mu_r (the paper writes sin)",
            arithmetic=True,
        ),
    ]
    return checks
