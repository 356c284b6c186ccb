"""Every number, table and data set the physics chapter quotes (notebooks/02_physics.py).

:func:`summary` returns the chapter's numbers with units in the keys; :func:`chapter_drafts`
the per-implement drafts it uses, and the ``*_frame`` functions the tables it shows. The audit
of the chapter (:mod:`ctlib.audit.physics`) checks the paper's claims on :func:`summary`.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import pandas as pd

from ctlib.errors import ParameterError
from ctlib.params import ReferenceParams, reference
from ctlib.physics import anchor, cables, catenary, drafts, drivetrain, motor, regen, tension
from ctlib.physics.invariants import check_invariants
from ctlib.physics.work import work_split
from ctlib.validation import as_scalar, check_params, check_positive

__all__ = [
    "EXAMPLE_GRADE_PCT",
    "KE_SPEED_KMH",
    "LONG_SPAN_M",
    "OFF_REFERENCE_DESIGNS",
    "STEEL_CABLE",
    "TIGHT_SAG_M",
    "ChapterDrafts",
    "anchor_frame",
    "chapter_drafts",
    "drivetrain_frame",
    "headline",
    "motor_frame",
    "off_reference_frame",
    "summary",
]

#: The paper's long span (fig:f1). [m]
LONG_SPAN_M = 100.0
#: Tight sag tolerance the prose prices (±2 cm). [m]
TIGHT_SAG_M = 0.02
#: Carriage speed of the kinetic-energy comparison. [km/h]
KE_SPEED_KMH = 2.0
#: Downhill grade of the regeneration example. [%]
EXAMPLE_GRADE_PCT = 10.0
#: Steel wire compared with the design rope.
STEEL_CABLE = "steel_6x19_iwrc_8mm"
#: Load parameter u = wL/(2T) of the parabolic-accuracy claim (cat_parabolic_accuracy). [-]
_U_ACCURACY = 0.3
#: Designs of the chapter's off-reference regression table: span [m], draft [N].
OFF_REFERENCE_DESIGNS = pd.DataFrame(
    {"span_m": [30.0, 80.0, 120.0, 50.0], "draft_n": [400.0, 2500.0, 5000.0, 3477.0]}
)


@dataclass(frozen=True)
class ChapterDrafts:
    """Per-implement drafts of the chapter and where they come from.

    Attributes
    ----------
    table : pandas.DataFrame
        ``p50_n`` and ``p90_n`` per implement id. [N]
    labels : pandas.Series
        Readable label per implement id.
    from_soil : bool
        Whether the drafts come from the soil chapter's violin sampler.
    source : str
        The origin, as the prose says it.
    """

    table: pd.DataFrame
    labels: pd.Series
    from_soil: bool
    source: str


def chapter_drafts() -> ChapterDrafts:
    """The soil chapter's violin-sampler drafts if installed, else the codesigned reference."""
    frame = drafts.soil_drafts("violin")
    if frame is None:
        table = drafts.reference_drafts()
        labels = pd.Series(table.index, index=table.index)
        source = "the codesigned reference alone (the soil chapter is not available)"
        return ChapterDrafts(table, labels, False, source)
    labels = drafts.implement_labels(frame.index)
    return ChapterDrafts(frame, labels, True, "the soil chapter's violin sampler")


def _name_list(labels: pd.Series, index: pd.Index, none: str) -> str:
    names = [str(labels[i]).replace("codesigned ", "") for i in index]
    if not names:
        return none
    return names[0] if len(names) == 1 else ", ".join(names[:-1]) + " and " + names[-1]


def _check(
    p: ReferenceParams | None, cable_id: str, motor_speed_kmh: float
) -> tuple[ReferenceParams, float]:
    p = reference() if p is None else p
    check_params("p", p)
    if p.shape != ():
        raise ParameterError(
            f"p: the parameter set has array fields of shape {p.shape}; "
            "allowed: a scalar parameter set (shape ())"
        )
    if cable_id not in cables.cable_ids():
        raise ParameterError(
            f"cable_id: got {cable_id!r}; allowed values are {list(cables.cable_ids())}"
        )
    speed = as_scalar(
        "motor_speed_kmh", check_positive("motor_speed_kmh", motor_speed_kmh, unit="km/h")
    )
    return p, speed


def summary(
    p: ReferenceParams | None = None,
    *,
    cable_id: str = cables.DESIGN_CABLE,
    motor_speed_kmh: float = motor.MOTOR_SPEED_KMH,
) -> dict[str, float | int | str]:
    """Every number the physics chapter quotes, units in the keys.

    Parameters
    ----------
    p : ReferenceParams, optional
        Scalar parameter set (default: :func:`ctlib.params.reference`).
    cable_id : str
        Rope of the catenary and tension-balance numbers (default: the design rope).
    motor_speed_kmh : float
        Pulling speed of the motor sizing (eq:power). [km/h]

    Returns
    -------
    dict
        Drivetrain (eq:eta-chain): ``eta_base_frac``, ``eta_prem_frac``, ``eta_one_way_frac``,
        ``eta_eff_frac`` [-], the recovery credit ``credit_pct`` [%] and ``credit_kj`` [kJ] of
        the ``work_round_kj`` round, the carriage's kinetic energy ``ke_j`` at ``ke_speed_kmh``
        and its ``ke_share_pct`` of the round.
        Catenary (eq:sag-parabolic): rope ``rope_label``, ``rope_mass_kg_m``,
        ``steel_mass_kg_m``, the sag budget ``sag_limit_m`` of ``support_f1_m`` less
        ``clearance_f1_m``, the sag-floor tensions ``t50_n`` (parabola, at ``span_m``),
        ``t50_exact_n``, ``t100_n`` (at ``long_span_m``), ``t2cm_kn`` (±``tight_sag_cm``),
        ``steel_ratio`` (steel over design rope), ``stretch_ref_mm``, ``u_ref_ratio`` (load
        parameter wL/2T at the draft) and ``parabolic_error_u03_pct`` (exact over parabolic
        sag at u = 0.3).
        Tension balance (fig:f2, D-24/D-25): ``draft_ref_n``, ``p90_ref_n``, ``support_f2_m``,
        ``min_clearance_m``, ``carried_n``, the sag-bound thresholds ``thr_f2_n``,
        ``thr_f1_n``, ``excess_above_pct``, the Anchor tensions ``t_anchor_p50_n``,
        ``t_anchor_p90_n``, ``clearance_p50_m``, ``angle_p50_deg``, ``sag_bound_tools``,
        ``draft_source``.
        Anchor (D-10): capacities ``khand_n``, ``magnum_kn``, ``safety_factor_ratio``,
        ``n_installed``, nine-auger lines ``line_*_kn`` and allowables ``allow_*_kn``, the
        reference counts ``n_khand_p50`` ... ``n_magnum_p90``, ``overprovision_ratio``; for each
        load of the anchor findings (:func:`ctlib.physics.drafts.implement_loads`, origin
        ``loads_origin``) ``load_<name>_n`` and the counts ``n_khand_<name>`` and
        ``n_magnum_<name>``; ``feasible_tools`` (comma-separated short names with at most the
        installed count in loose sand) and ``n_feasible``; ``cult_load_n``, ``rip90_load_n``,
        ``rip90_ratio``.
        Motor (eq:power, D-50): ``motor_speed_kmh``, ``p_cont_base_kw``, ``p_peak_base_kw``,
        ``p_cont_prem_kw``, ``p_peak_prem_kw``, ``p_peak_base_exact_kw``, the ratings
        ``motor_cont_kw``, ``motor_peak_kw``, ``n_over_cont``, ``n_over_peak``,
        ``n_implements``, ``max_peak_kw``, ``max_peak_label``, ``light_motor_tools``,
        ``premium_cut_pct``, the conventional median ``conv_median_kn`` (``conv_origin``),
        ``conv_kw`` and ``conv_over_motor_ratio``.
        Regeneration (eq:regen): ``threshold_grade_pct``, ``example_grade_pct``,
        ``regen_10pct_kj``, ``regen_10pct_share_pct``, ``credit_grade_pct``, ``regen_flat_j``,
        ``carriage_kg``, ``eta_regen_frac``, ``mu_r_ratio``; ``n_invariants`` and
        ``n_invariants_hold``.
    """
    p, motor_speed_kmh = _check(p, cable_id, motor_speed_kmh)
    rope = cables.cable(cable_id)
    steel = cables.cable(STEEL_CABLE)
    w = rope.weight_n_per_m
    out: dict[str, float | int | str] = {}

    # drivetrain
    eta_eff = drivetrain.effective_efficiency(p.eta_one_way, p.regen_credit_factor)
    work_round_j = float(work_split(p)["total_j"])
    credit_j = regen.credit_energy_j(work_round_j, p.eta_one_way, eta_eff)
    ke_j = regen.kinetic_energy_j(p.carriage_mass_kg, KE_SPEED_KMH)
    out |= {
        "eta_base_frac": drivetrain.one_way_efficiency("baseline"),
        "eta_prem_frac": drivetrain.one_way_efficiency("premium"),
        "eta_one_way_frac": p.eta_one_way,
        "eta_eff_frac": eta_eff,
        "credit_pct": 100 * (eta_eff / p.eta_one_way - 1),
        "credit_kj": credit_j / 1e3,
        "work_round_kj": work_round_j / 1e3,
        "ke_j": ke_j,
        "ke_speed_kmh": KE_SPEED_KMH,
        "tight_sag_cm": 100 * TIGHT_SAG_M,
        "ke_share_pct": 100 * ke_j / work_round_j,
    }

    # catenary and sag floor (fig:f1 budget: 0.8 m support - 0.3 m clearance)
    sag_limit_m = catenary.FIG_F1_SAG_LIMIT_M
    t50 = catenary.sag_floor_tension_n(w, p.span_m, sag_limit_m)
    span_u = 2 * 1000.0 * _U_ACCURACY / w
    out |= {
        "rope_label": rope.label,
        "rope_mass_kg_m": rope.mass_kg_per_m,
        "steel_mass_kg_m": steel.mass_kg_per_m,
        "sag_limit_m": sag_limit_m,
        "support_f1_m": catenary.FIG_F1_SUPPORT_HEIGHT_M,
        "clearance_f1_m": catenary.FIG_F1_CLEARANCE_M,
        "span_m": p.span_m,
        "t50_n": t50,
        "t50_exact_n": catenary.sag_floor_tension_n(w, p.span_m, sag_limit_m, exact=True),
        "t100_n": catenary.sag_floor_tension_n(w, LONG_SPAN_M, sag_limit_m),
        "long_span_m": LONG_SPAN_M,
        "t2cm_kn": catenary.sag_floor_tension_n(w, p.span_m, TIGHT_SAG_M) / 1e3,
        "steel_ratio": catenary.sag_floor_tension_n(steel.weight_n_per_m, p.span_m) / t50,
        "stretch_ref_mm": 1e3
        * catenary.elastic_stretch_m(p.draft_n, p.span_m, rope.axial_stiffness_n),
        "u_ref_ratio": catenary.load_parameter(p.draft_n, w, p.span_m),
        "parabolic_error_u03_pct": 100
        * (
            catenary.sag_exact_m(1000.0, w, span_u) / catenary.sag_parabolic_m(1000.0, w, span_u)
            - 1
        ),
    }

    # tension balance (fig:f2 inputs, decision D-24) and the fig:f1 threshold (D-25)
    thr_f2 = tension.sag_bound_threshold_n(w, p.span_m)
    thr_f1 = tension.sag_bound_threshold_n(
        w, p.span_m, catenary.FIG_F1_SUPPORT_HEIGHT_M, catenary.FIG_F1_CLEARANCE_M, 0.0
    )
    tb_ref = tension.tension_balance(
        np.array([p.draft_n, motor.REFERENCE_P90_DRAFT_N]), w, p.span_m
    )
    above = np.linspace(thr_f2 * (1 + 1e-9), 16_000.0, 400)
    tb_above = tension.tension_balance(above, w, p.span_m)
    cd = chapter_drafts()
    out |= {
        "draft_ref_n": p.draft_n,
        "p90_ref_n": motor.REFERENCE_P90_DRAFT_N,
        "support_f2_m": tension.SUPPORT_HEIGHT_M,
        "min_clearance_m": tension.MIN_CLEARANCE_M,
        "carried_n": tension.CABLE_BORNE_WEIGHT_N,
        "thr_f2_n": thr_f2,
        "thr_f1_n": thr_f1,
        "excess_above_pct": 100 * float(np.max(tb_above.tension_anchor_n / above - 1)),
        "sag_bound_tools": _name_list(
            cd.labels,
            cd.table.index[cd.table["p50_n"] < thr_f2],
            "none of the tabulated implements",
        ),
        "draft_source": cd.source,
        "t_anchor_p50_n": tb_ref.tension_anchor_n[0],
        "t_anchor_p90_n": tb_ref.tension_anchor_n[1],
        "clearance_p50_m": tb_ref.clearance_m[0],
        "angle_p50_deg": tb_ref.end_angle_deg[0],
    }

    # anchor
    khand_n = anchor.auger_capacity_n(anchor.WORST_CASE)
    magnum_n = anchor.auger_capacity_n(anchor.NOMINAL)
    n9 = anchor.ANCHOR_AUGERS
    ref_counts = anchor.auger_table(
        pd.Series({"P50": p.draft_n, "P90": motor.REFERENCE_P90_DRAFT_N}, name="load_n")
    )
    out |= {
        "khand_n": khand_n,
        "magnum_kn": magnum_n / 1e3,
        "safety_factor_ratio": anchor.AUGER_SAFETY_FACTOR,
        "n_installed": n9,
        "line_khand_kn": float(anchor.nominal_capacity_n(n9, khand_n)) / 1e3,
        "line_magnum_kn": float(anchor.nominal_capacity_n(n9, magnum_n)) / 1e3,
        "allow_khand_kn": float(anchor.allowable_load_n(n9, khand_n)) / 1e3,
        "allow_magnum_kn": float(anchor.allowable_load_n(n9, magnum_n)) / 1e3,
        "n_khand_p50": ref_counts.loc["P50", "augers_khand_2024"],
        "n_khand_p90": ref_counts.loc["P90", "augers_khand_2024"],
        "n_magnum_p50": ref_counts.loc["P50", "augers_magnum_2024"],
        "n_magnum_p90": ref_counts.loc["P90", "augers_magnum_2024"],
        "overprovision_ratio": n9 / ref_counts["augers_magnum_2024"].max(),
    }
    loads, origin = drafts.implement_loads()
    out["loads_origin"] = origin
    for name, load_n in loads.items():
        out[f"load_{name}_n"] = load_n
        out[f"n_khand_{name}"] = int(anchor.augers_required(load_n, khand_n))
        out[f"n_magnum_{name}"] = int(anchor.augers_required(load_n, magnum_n))
    feasible = sorted(
        short for short in drafts.CODESIGNED.values() if out[f"n_khand_{short}_p50"] <= n9
    )
    out |= {
        "feasible_tools": ", ".join(feasible),
        "n_feasible": len(feasible),
        "cult_load_n": loads["cultivator_p50"],
        "rip90_load_n": loads["ripper_p90"],
        "rip90_ratio": anchor.AUGER_SAFETY_FACTOR * loads["ripper_p90"] / khand_n,
    }

    # motor
    tab = motor.motor_table(p.draft_n, motor.REFERENCE_P90_DRAFT_N, motor_speed_kmh)
    tab_exact = motor.motor_table(
        p.draft_n, motor.REFERENCE_P90_DRAFT_N, motor_speed_kmh, printed=False
    )
    power = motor.implement_motor_power(cd.table, motor_speed_kmh)
    base = power[power["preset"] == "baseline"].set_index("implement")
    cont_kw, peak_kw = p.motor_continuous_w / 1e3, p.motor_peak_w / 1e3
    conv_median_n, conv_origin = drafts.conventional_median_p50_n()
    conv_kw = motor.motor_power_w(conv_median_n, motor_speed_kmh, p.eta_one_way) / 1e3
    out |= {
        "motor_speed_kmh": motor_speed_kmh,
        "p_cont_base_kw": tab.loc["baseline", "continuous_kw"],
        "p_peak_base_kw": tab.loc["baseline", "peak_kw"],
        "p_cont_prem_kw": tab.loc["premium", "continuous_kw"],
        "p_peak_prem_kw": tab.loc["premium", "peak_kw"],
        "p_peak_base_exact_kw": tab_exact.loc["baseline", "peak_kw"],
        "motor_cont_kw": cont_kw,
        "motor_peak_kw": peak_kw,
        "n_over_cont": len(base.index[base["continuous_kw"] > cont_kw]),
        "n_over_peak": len(base.index[base["peak_kw"] > peak_kw]),
        "n_implements": len(base),
        "max_peak_kw": base["peak_kw"].max(),
        "max_peak_label": cd.labels[base["peak_kw"].idxmax()],
        "conv_median_kn": conv_median_n / 1e3,
        "conv_kw": conv_kw,
        "conv_origin": conv_origin,
        "conv_over_motor_ratio": conv_kw / cont_kw,
        "light_motor_tools": _name_list(
            cd.labels, base.index[base["peak_kw"] < 0.5 * peak_kw], "no implement"
        ),
        "premium_cut_pct": 100 * (1 - tab.loc["baseline", "eta"] / tab.loc["premium", "eta"]),
    }

    # regeneration
    regen_10pct_j = regen.regen_energy_j(
        regen.grade_to_slope_rad(EXAMPLE_GRADE_PCT), p.span_m, p.carriage_mass_kg
    )
    slope_rad = regen.slope_for_regen_rad(credit_j, p.span_m, p.carriage_mass_kg)
    inv = check_invariants()
    out |= {
        "threshold_grade_pct": regen.regen_threshold_grade_pct(),
        "example_grade_pct": EXAMPLE_GRADE_PCT,
        "regen_10pct_kj": regen_10pct_j / 1e3,
        "regen_10pct_share_pct": 100 * regen_10pct_j / (work_round_j / p.eta_one_way),
        "credit_grade_pct": 100 * np.tan(slope_rad),
        "regen_flat_j": float(regen.regen_energy_j(0.0, p.span_m, p.carriage_mass_kg)),
        "carriage_kg": p.carriage_mass_kg,
        "eta_regen_frac": regen.REGEN_EFFICIENCY,
        "mu_r_ratio": regen.ROLLING_RESISTANCE,
        "n_invariants": len(inv),
        "n_invariants_hold": int(inv["holds"].sum()),
    }
    return {k: v.item() if isinstance(v, np.generic) else v for k, v in out.items()}


def drivetrain_frame() -> pd.DataFrame:
    """tab:eta-decomposition as the chapter shows it.

    The efficiency [-] of each stage on the ``baseline (low-cost)`` and ``premium (best-of-class)``
    presets, its ``source``, and the product row.
    """
    table = drivetrain.decomposition_table()
    table.columns = ["baseline (low-cost)", "premium (best-of-class)", "source"]
    return table


def anchor_frame(
    p: ReferenceParams | None = None, *, cable_id: str = cables.DESIGN_CABLE
) -> pd.DataFrame:
    """Auger counts of each implement of :func:`chapter_drafts` (D-10).

    Columns: the drafts ``P50 [kN]`` and ``P90 [kN]``, the counts on the 400 N (loose sand)
    and 2 kN (medium-dense) capacities at P50 and P90 [-], the ``zone (D-10)`` and the
    loose-sand count on the solver's Anchor tension ``400 N on T_anchor`` [-]; indexed by
    implement label.
    """
    p, _ = _check(p, cable_id, motor.MOTOR_SPEED_KMH)
    cd = chapter_drafts()
    khand_n = anchor.auger_capacity_n(anchor.WORST_CASE)
    loads_p50 = cd.table["p50_n"].rename("load_n")
    loads_p90 = cd.table["p90_n"].rename("load_n")
    c50 = anchor.auger_table(loads_p50)
    c90 = anchor.auger_table(loads_p90)
    w = cables.cable(cable_id).weight_n_per_m
    t_anchor_p50 = tension.tension_balance(loads_p50.to_numpy(), w, p.span_m)
    frame = pd.DataFrame(
        {
            "P50 [kN]": loads_p50 / 1e3,
            "P90 [kN]": loads_p90 / 1e3,
            "400 N: P50": c50["augers_khand_2024"],
            "400 N: P90": c90["augers_khand_2024"],
            "2 kN: P50": c50["augers_magnum_2024"],
            "2 kN: P90": c90["augers_magnum_2024"],
            "zone (D-10)": c50["zone"],
            "400 N on T_anchor": anchor.augers_required(t_anchor_p50.tension_anchor_n, khand_n),
        }
    )
    frame.index = pd.Index(cd.labels.to_numpy(), name="implement")
    return frame


def motor_frame(
    p: ReferenceParams | None = None, *, motor_speed_kmh: float = motor.MOTOR_SPEED_KMH
) -> pd.DataFrame:
    """tab:motor as the chapter shows it.

    ``Continuous [kW]`` (P50 draft) and ``Peak [kW]`` (P90) per drivetrain, labelled with its
    printed efficiency.
    """
    p, motor_speed_kmh = _check(p, cables.DESIGN_CABLE, motor_speed_kmh)
    tab = motor.motor_table(p.draft_n, motor.REFERENCE_P90_DRAFT_N, motor_speed_kmh)
    frame = tab.rename(
        index={
            "baseline": f"Baseline (η = {tab.loc['baseline', 'eta']:.2f})",
            "premium": f"Premium (η = {tab.loc['premium', 'eta']:.2f})",
        },
        columns={"continuous_kw": "Continuous [kW]", "peak_kw": "Peak [kW]"},
    )[["Continuous [kW]", "Peak [kW]"]]
    frame.index.name = "drivetrain"
    return frame


def off_reference_frame(designs: pd.DataFrame = OFF_REFERENCE_DESIGNS) -> pd.DataFrame:
    """Tension balance, loose-sand auger count and 5 % regeneration at fixed designs.

    Parameters
    ----------
    designs : pandas.DataFrame
        Columns ``span_m`` [m] and ``draft_n`` [N], one row per design.

    Returns
    -------
    pandas.DataFrame
        ``tension_anchor_n``, ``tension_winch_n`` [N], ``sag_m`` [m], ``sag_bound``,
        ``augers_khand`` [-] and ``regen_j_5pct`` [J] per design (design rope).
    """
    if not isinstance(designs, pd.DataFrame) or not {"span_m", "draft_n"} <= set(designs):
        raise ParameterError(
            "designs: expected a DataFrame with columns span_m and draft_n; "
            f"got {type(designs).__name__}"
        )
    span_m = designs["span_m"].to_numpy(dtype=float)
    tb = tension.tension_balance(
        designs["draft_n"].to_numpy(dtype=float), cables.cable().weight_n_per_m, span_m
    )
    return pd.DataFrame(
        {
            "tension_anchor_n": tb.tension_anchor_n,
            "tension_winch_n": tb.tension_winch_n,
            "sag_m": tb.sag_m,
            "sag_bound": tb.sag_bound,
            "augers_khand": anchor.augers_required(
                tb.tension_anchor_n, anchor.auger_capacity_n(anchor.WORST_CASE)
            ),
            "regen_j_5pct": regen.regen_energy_j(regen.grade_to_slope_rad(5.0), span_m),
        }
    )


#: Headline quantity of the chapter -> key of :func:`summary`.
_HEADLINE = {
    "eta_baseline": "eta_base_frac",
    "eta_premium": "eta_prem_frac",
    "eta_effective": "eta_eff_frac",
    "sag_floor_50m_n": "t50_n",
    "sag_floor_100m_n": "t100_n",
    "sag_floor_2cm_50m_kn": "t2cm_kn",
    "steel_over_dyneema": "steel_ratio",
    "sag_bound_threshold_f2_n": "thr_f2_n",
    "sag_bound_threshold_f1_n": "thr_f1_n",
    "anchor_tension_p50_n": "t_anchor_p50_n",
    "augers_khand_p50": "n_khand_p50",
    "augers_khand_p90": "n_khand_p90",
    "augers_magnum_p90": "n_magnum_p90",
    "motor_cont_baseline_kw": "p_cont_base_kw",
    "motor_peak_baseline_kw": "p_peak_base_kw",
    "motor_cont_premium_kw": "p_cont_prem_kw",
    "motor_peak_premium_kw": "p_peak_prem_kw",
    "max_implement_peak_kw": "max_peak_kw",
    "regen_10pct_kj": "regen_10pct_kj",
    "credit_grade_pct": "credit_grade_pct",
}


def headline(values: dict[str, float | int | str]) -> dict[str, float]:
    """The chapter's headline numbers from a :func:`summary`, under their headline names.

    These are the chapter's last output, pinned by nbval.
    """
    missing = [k for k in _HEADLINE.values() if k not in values]
    if missing:
        raise ParameterError(f"values: not a physics summary, keys {missing} are missing")
    return {name: float(values[key]) for name, key in _HEADLINE.items()}
