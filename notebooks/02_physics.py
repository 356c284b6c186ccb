# ---
# jupyter:
#   jupytext:
#     formats: ipynb,py:percent
#     text_representation:
#       extension: .py
#       format_name: percent
#   kernelspec:
#     display_name: Python 3 (ctlib)
#     language: python
#     name: python3
# ---

# %% [markdown]
# (ch-physics)=
# # Cable mechanics, drivetrain and anchor
#
# Before energy or money enter the picture, four mechanical questions decide whether a
# cable-pulled carriage can work at all. How much tension keeps the cable off the crop? Does
# that tension, or the implement's draft, set the load on the Anchor? How many helical augers
# hold that load in poor and in ordinary soil? And how large a motor, through how lossy a
# drivetrain, pulls it? This chapter answers them with closed-form models from
# `ctlib.physics`, each checked against analytic limits in the test suite, and ends with what
# the return leg can give back by regeneration.

# %% tags=["parameters"]
# papermill overrides these; the paper's values are checked only when nothing is overridden.
overrides = {}
check_reference = True
cable_id = "dyneema_sk78_8mm_12strand"
motor_speed_kmh = 1.5

# %% tags=["hide-input"]
import numpy as np
import pandas as pd

from ctlib import audit, params, plotting, screening
from ctlib.audit import physics as audit_physics
from ctlib.book import report
from ctlib.physics import (
    anchor,
    cables,
    catenary,
    drafts,
    drivetrain,
    invariants,
    motor,
    regen,
    tension,
)

plotting.apply_style()
p = params.reference(**overrides)
check_reference = (
    check_reference
    and not p.overrides()
    and cable_id == cables.DESIGN_CABLE
    and motor_speed_kmh == motor.MOTOR_SPEED_KMH
)
rope = cables.cable(cable_id)
steel = cables.cable("steel_6x19_iwrc_8mm")
w_n_per_m = rope.weight_n_per_m

# drivetrain
eta_base = drivetrain.one_way_efficiency("baseline")
eta_prem = drivetrain.one_way_efficiency("premium")
eta_eff = drivetrain.effective_efficiency(p.eta_one_way, p.regen_credit_factor)
work_round_j = float(screening.work_split(p)["total_j"])
credit_j = regen.credit_energy_j(work_round_j, p.eta_one_way, eta_eff)
ke_speed_kmh = 2.0
ke_j = regen.kinetic_energy_j(p.carriage_mass_kg, ke_speed_kmh)

# catenary and sag floor (fig:f1 budget: 0.8 m support - 0.3 m clearance)
sag_limit_m = catenary.FIG_F1_SAG_LIMIT_M
spans_m = np.array([50.0, 75.0, 100.0])
t_floor = cables.cable_table()["weight_n_per_m"].to_numpy()[:, None]
t_floor = catenary.sag_floor_tension_n(t_floor, spans_m[None, :], sag_limit_m)
t50 = catenary.sag_floor_tension_n(w_n_per_m, p.span_m, sag_limit_m)
LONG_SPAN_M = 100.0  # the paper's long span (fig:f1)
t100 = catenary.sag_floor_tension_n(w_n_per_m, LONG_SPAN_M, sag_limit_m)
t50_exact = catenary.sag_floor_tension_n(w_n_per_m, p.span_m, sag_limit_m, exact=True)
tight_sag_m = 0.02
t2cm = catenary.sag_floor_tension_n(w_n_per_m, p.span_m, tight_sag_m)
steel_ratio = catenary.sag_floor_tension_n(steel.weight_n_per_m, p.span_m) / t50
stretch_ref_mm = 1e3 * catenary.elastic_stretch_m(p.draft_n, p.span_m, rope.axial_stiffness_n)
u_ref = catenary.load_parameter(p.draft_n, w_n_per_m, p.span_m)

# tension balance (fig:f2 inputs, decision D-24) and the fig:f1 threshold (D-25)
thr_f2 = tension.sag_bound_threshold_n(w_n_per_m, p.span_m)
thr_f1 = tension.sag_bound_threshold_n(
    w_n_per_m, p.span_m, catenary.FIG_F1_SUPPORT_HEIGHT_M, catenary.FIG_F1_CLEARANCE_M, 0.0
)
tb_ref = tension.tension_balance(
    np.array([p.draft_n, motor.REFERENCE_P90_DRAFT_N]), w_n_per_m, p.span_m
)
above = np.linspace(thr_f2 * (1 + 1e-9), 16_000.0, 400)
tb_above = tension.tension_balance(above, w_n_per_m, p.span_m)
excess_above_pct = 100 * float(np.max(tb_above.tension_anchor_n / above - 1))

# implement drafts: the soil chapter's violin sampler if installed, else the reference
soil_frame = drafts.soil_drafts("violin")
have_soil = soil_frame is not None
draft_table = soil_frame if have_soil else drafts.reference_drafts()
if have_soil:
    from ctlib import soil

    labels = soil.codesigned()["label"].reindex(draft_table.index)
    labels = labels.fillna(pd.Series(draft_table.index, index=draft_table.index))
else:
    labels = pd.Series(draft_table.index, index=draft_table.index)
draft_source = (
    "the soil chapter's violin sampler"
    if have_soil
    else "the codesigned reference alone (the soil chapter is not available)"
)


def name_list(index: pd.Index, none: str) -> str:
    """Readable list of implement labels for the prose."""
    names = [str(labels[i]).replace("codesigned ", "") for i in index]
    if not names:
        return none
    return names[0] if len(names) == 1 else ", ".join(names[:-1]) + " and " + names[-1]


sag_bound_tools = name_list(
    draft_table.index[draft_table["p50_n"] < thr_f2], "none of the tabulated implements"
)

# anchor
khand_n = anchor.auger_capacity_n(anchor.WORST_CASE)
magnum_n = anchor.auger_capacity_n(anchor.NOMINAL)
ref_counts = anchor.auger_table(
    pd.Series({"P50": p.draft_n, "P90": motor.REFERENCE_P90_DRAFT_N}, name="load_n")
)

# motor
tab_motor = motor.motor_table(p.draft_n, motor.REFERENCE_P90_DRAFT_N, motor_speed_kmh)
tab_motor_exact = motor.motor_table(
    p.draft_n, motor.REFERENCE_P90_DRAFT_N, motor_speed_kmh, printed=False
)
imp_power = motor.implement_motor_power(draft_table, motor_speed_kmh)
base_power = imp_power[imp_power["preset"] == "baseline"].set_index("implement")
over_cont = base_power.index[base_power["continuous_kw"] > p.motor_continuous_w / 1e3]
over_peak = base_power.index[base_power["peak_kw"] > p.motor_peak_w / 1e3]
conv_median_n, conv_origin = drafts.conventional_median_p50_n()
conv_kw = motor.motor_power_w(conv_median_n, motor_speed_kmh, p.eta_one_way) / 1e3
light_motor_tools = name_list(
    base_power.index[base_power["peak_kw"] < 0.5 * p.motor_peak_w / 1e3], "no implement"
)
premium_cut_pct = 100 * (1 - tab_motor.loc["baseline", "eta"] / tab_motor.loc["premium", "eta"])

# regen
threshold_grade = regen.regen_threshold_grade_pct()
example_grade_pct = 10.0
regen_10pct_j = regen.regen_energy_j(
    regen.grade_to_slope_rad(example_grade_pct), p.span_m, p.carriage_mass_kg
)
credit_grade = 100 * np.tan(regen.slope_for_regen_rad(credit_j, p.span_m, p.carriage_mass_kg))
inv_table = invariants.check_invariants()
checks = {c.claim_id: c for c in audit_physics.claim_checks()}
loads_used, _ = audit_physics.implement_loads()

report.glue_many(
    {
        "eta_base": eta_base,
        "eta_prem": eta_prem,
        "eta_one_way": p.eta_one_way,
        "eta_eff": eta_eff,
        "credit_pct": 100 * (eta_eff / p.eta_one_way - 1),
        "credit_kj": credit_j / 1e3,
        "work_round_kj": work_round_j / 1e3,
        "ke_j": ke_j,
        "ke_speed_kmh": ke_speed_kmh,
        "tight_sag_cm": 100 * tight_sag_m,
        "ke_share_pct": 100 * ke_j / work_round_j,
        "rope_label": rope.label,
        "rope_mass_kg_m": rope.mass_kg_per_m,
        "steel_mass_kg_m": steel.mass_kg_per_m,
        "sag_limit_m": sag_limit_m,
        "support_f1_m": catenary.FIG_F1_SUPPORT_HEIGHT_M,
        "clearance_f1_m": catenary.FIG_F1_CLEARANCE_M,
        "span_m": p.span_m,
        "t50_n": t50,
        "t50_exact_n": t50_exact,
        "t100_n": t100,
        "long_span_m": LONG_SPAN_M,
        "paper_t50_kn": audit.ledger_number("cat_T_50m"),
        "t2cm_kn": t2cm / 1e3,
        "steel_ratio": steel_ratio,
        "stretch_ref_mm": stretch_ref_mm,
        "u_ref": u_ref,
        "draft_ref_n": p.draft_n,
        "p90_ref_n": motor.REFERENCE_P90_DRAFT_N,
        "support_f2_m": tension.SUPPORT_HEIGHT_M,
        "min_clearance_m": tension.MIN_CLEARANCE_M,
        "carried_n": tension.CABLE_BORNE_WEIGHT_N,
        "thr_f2_n": thr_f2,
        "thr_f1_n": thr_f1,
        "excess_above_pct": excess_above_pct,
        "sag_bound_tools": sag_bound_tools,
        "draft_source": draft_source,
        "t_anchor_p50_n": tb_ref.tension_anchor_n[0],
        "t_anchor_p90_n": tb_ref.tension_anchor_n[1],
        "clearance_p50_m": tb_ref.clearance_m[0],
        "angle_p50_deg": tb_ref.end_angle_deg[0],
        "khand_n": khand_n,
        "magnum_kn": magnum_n / 1e3,
        "sf": anchor.AUGER_SAFETY_FACTOR,
        "n_installed": anchor.ANCHOR_AUGERS,
        "line_khand_kn": float(anchor.nominal_capacity_n(anchor.ANCHOR_AUGERS, khand_n)) / 1e3,
        "line_magnum_kn": float(anchor.nominal_capacity_n(anchor.ANCHOR_AUGERS, magnum_n)) / 1e3,
        "allow_khand_kn": float(anchor.allowable_load_n(anchor.ANCHOR_AUGERS, khand_n)) / 1e3,
        "allow_magnum_kn": float(anchor.allowable_load_n(anchor.ANCHOR_AUGERS, magnum_n)) / 1e3,
        "n_khand_p50": ref_counts.loc["P50", "augers_khand_2024"],
        "n_khand_p90": ref_counts.loc["P90", "augers_khand_2024"],
        "n_magnum_p50": ref_counts.loc["P50", "augers_magnum_2024"],
        "n_magnum_p90": ref_counts.loc["P90", "augers_magnum_2024"],
        "overprovision": anchor.ANCHOR_AUGERS / ref_counts["augers_magnum_2024"].max(),
        "motor_speed_kmh": motor_speed_kmh,
        "p_cont_base_kw": tab_motor.loc["baseline", "continuous_kw"],
        "p_peak_base_kw": tab_motor.loc["baseline", "peak_kw"],
        "p_cont_prem_kw": tab_motor.loc["premium", "continuous_kw"],
        "p_peak_prem_kw": tab_motor.loc["premium", "peak_kw"],
        "p_peak_base_exact_kw": tab_motor_exact.loc["baseline", "peak_kw"],
        "motor_cont_kw": p.motor_continuous_w / 1e3,
        "motor_peak_kw": p.motor_peak_w / 1e3,
        "n_over_cont": len(over_cont),
        "n_over_peak": len(over_peak),
        "n_implements": len(base_power),
        "max_peak_kw": base_power["peak_kw"].max(),
        "max_peak_label": labels[base_power["peak_kw"].idxmax()],
        "conv_median_kn": conv_median_n / 1e3,
        "conv_kw": conv_kw,
        "conv_origin": conv_origin,
        "conv_over_motor": conv_kw / (p.motor_continuous_w / 1e3),
        "light_motor_tools": light_motor_tools,
        "premium_cut_pct": premium_cut_pct,
        "threshold_grade": threshold_grade,
        "example_grade_pct": example_grade_pct,
        "regen_10pct_kj": regen_10pct_j / 1e3,
        "regen_10pct_share": 100 * regen_10pct_j / (work_round_j / p.eta_one_way),
        "credit_grade": credit_grade,
        "carriage_kg": p.carriage_mass_kg,
        "eta_regen": regen.REGEN_EFFICIENCY,
        "mu_r": regen.ROLLING_RESISTANCE,
        "n_invariants": len(inv_table),
        "cult_ours": checks["anc_khand_cultivator"].ours,
        "cult_paper": checks["anc_khand_cultivator"].paper,
        "cult_load_n": loads_used["cultivator_p50"],
        "rip90_ours": checks["anc_ripper_p90"].ours,
        "rip90_paper": checks["anc_ripper_p90"].paper,
        "rip90_load_n": loads_used["ripper_p90"],
        "rip90_ratio": anchor.AUGER_SAFETY_FACTOR * loads_used["ripper_p90"] / khand_n,
    }
)

# %% [markdown]
# ## The drivetrain as a chain of six losses
#
# Electrical energy leaves the battery and reaches the cable through six stages in series:
# the permanent-magnet motor, its inverter, a two-stage planetary gearbox, the winch drum
# (capstan friction and rope bending), the redirect sheave and the rope's own cyclic loss.
# Their efficiencies multiply (eq:eta-chain):
#
# $$\eta_\text{drivetrain} = \eta_\text{motor}\,\eta_\text{ctrl}\,\eta_\text{gearbox}\,
#   \eta_\text{drum}\,\eta_\text{pulley}\,\eta_\text{cable}.$$
#
# Two presets are bundled in `data/drivetrain_presets.csv`. The low-cost one multiplies out to
# {glue:text}`eta_base:.4f`, which is the lumped "about one half" that agricultural
# electrification studies often assume; the best-of-class one reaches
# {glue:text}`eta_prem:.4f`. Writing the chain out matters less for these two numbers than for
# the uncertainty study, where each stage can then be varied on its own instead of one
# undefended factor.

# %% tags=["hide-input"]
eta_tab = drivetrain.decomposition_table()
eta_tab.columns = ["baseline (low-cost)", "premium (best-of-class)", "source"]
report.format_table(eta_tab, {"baseline (low-cost)": "{:.4g}", "premium (best-of-class)": "{:.4g}"})

# %% [markdown]
# The one-way product sizes the motor. The energy budget of the book uses a slightly better
# effective value, {glue:text}`eta_eff:.3f`, which credits the four-quadrant drive with a
# {glue:text}`credit_pct:.1f` % recovery on the unloaded return leg. That credit is an
# assumption carried over from the study, not a result of any model here (spec decision D-03):
# the draft work is dissipated in the soil and cannot come back, the carriage carries only
# {glue:text}`ke_j:.1f` J of kinetic energy at {glue:text}`ke_speed_kmh:.0f` km/h ({glue:text}`ke_share_pct:.2f` % of the
# {glue:text}`work_round_kj:.1f` kJ round), and on level ground the slope term below is zero.
# Per round the credit is worth {glue:text}`credit_kj:.1f` kJ of battery energy; the last
# section shows what slope that would take.
#
# ## How taut must the cable be?
#
# A flexible rope of weight $w$ per metre, held at horizontal tension $T_h$ between two
# supports $L$ apart, hangs as a catenary (eq:catenary, eq:sag-exact) and its shallow-cable
# approximation is a parabola (eq:sag-parabolic):
#
# $$y(x) = a\left(\cosh\frac{x}{a}-1\right),\quad a=\frac{T_h}{w},\qquad
#   s = a\left(\cosh\frac{L}{2a}-1\right) \approx \frac{wL^2}{8T_h}.$$
#
# The two agree to within $u^2/12$ in relative terms, where $u = wL/(2T_h)$; at the reference
# pull $u$ is only {glue:text}`u_ref:.4f`, so the parabola is as good as exact throughout the
# design range. The cable is not what sets the tilling depth (the carriage's depth wheel
# does); it only has to stay clear of the crop. With supports {glue:text}`support_f1_m:.1f` m
# high and {glue:text}`clearance_f1_m:.1f` m of clearance kept free, the sag may reach
# {glue:text}`sag_limit_m:.1f` m, and inverting the parabola gives the least tension that
# respects it, $T_\text{min} = wL^2/(8 s_\text{max})$.
#
# For the {glue:text}`rope_mass_kg_m:.3f` kg/m {glue:text}`rope_label` rope that floor is
# only **{glue:text}`t50_n:.0f` N at the {glue:text}`span_m:.0f` m span** (the exact catenary
# asks for {glue:text}`t50_exact_n:.1f` N) and {glue:text}`t100_n:.0f` N at
# {glue:text}`long_span_m:.0f` m, far below the draft of any tillage tool. Steel wire of the
# same diameter weighs {glue:text}`steel_mass_kg_m:.3f` kg/m and needs {glue:text}`steel_ratio:.2f` times the
# tension for the same clearance, the ratio of the self-weights, which is the case for
# synthetic rope. Holding the cable to ±{glue:text}`tight_sag_cm:.0f` cm instead would take {glue:text}`t2cm_kn:.2f` kN,
# a tolerance the depth wheel, not the cable, has to deliver. Under the reference pull the
# rope stretches {glue:text}`stretch_ref_mm:.0f` mm over the span (Hooke's law,
# $\Delta L = TL/EA$).

# %% tags=["hide-input"] mystnb={"figure": {"caption": "Midspan sag against horizontal tension for the three ropes (colour) at three spans (line style); the exact catenary is drawn solid and the parabolic approximation dotted on top of it, and the two cannot be told apart. The grey line is the sag limit; stars mark the least tension the design rope needs at the shortest and longest span. Steel needs several times more tension than either fibre rope for the same sag.", "name": "fig-physics-sag"}}
t_h = np.geomspace(200.0, 25_000.0, 80)
rope_colors = {
    "steel_6x19_iwrc_8mm": plotting.COLORS["steel"],
    "dyneema_sk78_8mm_12strand": plotting.COLORS["dyneema"],
    "uhmwpe_spectra_8mm": plotting.COLORS["spectra"],
}
table = cables.cable_table()
sag_exact = catenary.sag_exact_m(
    t_h[None, None, :],
    table["weight_n_per_m"].to_numpy()[:, None, None],
    spans_m[None, :, None],
)
sag_par = catenary.sag_parabolic_m(
    t_h[None, None, :],
    table["weight_n_per_m"].to_numpy()[:, None, None],
    spans_m[None, :, None],
)
fig, ax = plotting.figure()
# the design rope is drawn last and thicker: Spectra's curves would otherwise hide it
draw_order = sorted(range(len(table)), key=lambda k: table.index[k] == cable_id)
for i in draw_order:
    rid, row = table.index[i], table.iloc[i]
    for j, span in enumerate(spans_m):
        ax.plot(
            t_h / 1e3,
            sag_exact[i, j],
            color=rope_colors.get(rid, plotting.COLORS["reference"]),
            ls=plotting.LINESTYLES[f"span_{span:.0f}"],
            lw=2.4 if rid == cable_id else 1.3,
            label=f"{row['label']}, {span:.0f} m",
        )
        ax.plot(t_h / 1e3, sag_par[i, j], color=plotting.COLORS["reference"], ls=":", lw=0.7)
ax.axhline(sag_limit_m, color=plotting.COLORS["limit"], lw=1.2)
ax.annotate(
    f"sag limit {sag_limit_m:.1f} m",
    (6, sag_limit_m),
    xytext=(0, 4),
    textcoords="offset points",
    color=plotting.COLORS["limit"],
    fontsize=9,
)
plotting.mark_reference(ax, t50 / 1e3, sag_limit_m, f"{t50:.0f} N at {p.span_m:.0f} m")
plotting.mark_reference(ax, t100 / 1e3, sag_limit_m, f"{t100:.0f} N at 100 m")
ax.set_xscale("log")
ax.set_yscale("log")
ax.set_ylim(1e-3, 50)
plotting.label(ax, "Horizontal cable tension $T_h$ [kN]", "Midspan sag $s$ [m]")
_ = ax.legend(ncol=3, fontsize=7.5, loc="lower left")
# %% [markdown]
# ## Draft-bound or sag-bound?
#
# The tension in the cable is whichever is larger: the draft the implement demands, or the
# sag floor. When the draft alone keeps the sag within the budget (*draft-bound*), both ends
# of the cable see about the draft. When it does not (*sag-bound*), the Main Unit winds the
# cable tighter until the sag fits, and the Anchor sees that floor instead. The solver
# (`tension.tension_balance`) checks each operating point against the exact catenary and
# reports both end tensions, the cable angle and the remaining ground clearance.
#
# The anchor figure of the study uses a taller support, {glue:text}`support_f2_m:.1f` m, keeps
# {glue:text}`min_clearance_m:.2f` m clear, and lets the cable carry
# {glue:text}`carried_n:.0f` N of the carriage's weight, smeared along the span (spec
# decision D-24). The extra weight moves the regime boundary to
# **{glue:text}`thr_f2_n:.0f` N of draft**, so {glue:text}`sag_bound_tools` operate
# sag-bound there, while with the bare rope and the {glue:text}`sag_limit_m:.1f` m budget of the
# sag figure only drafts
# below {glue:text}`thr_f1_n:.0f` N would (decision D-25 keeps both readings). At the reference
# P50 of {glue:text}`draft_ref_n:.0f` N the Anchor sees {glue:text}`t_anchor_p50_n:.1f` N,
# the cable leaves it {glue:text}`angle_p50_deg:.1f`° below horizontal, and
# {glue:text}`clearance_p50_m:.2f` m remain under midspan; at the P90 of
# {glue:text}`p90_ref_n:.0f` N it sees {glue:text}`t_anchor_p90_n:.1f` N. Once the operation is
# draft-bound, the Anchor load exceeds the draft by at most
# {glue:text}`excess_above_pct:.1f` %, the vertical share of the cable and carriage weight.
#
# ## How many augers hold the Anchor?
#
# The Anchor is screwed into the ground with helical piles instead of being made heavy. Their
# lateral capacity varies by almost two orders of magnitude with soil density, head fixity and
# the deflection one accepts, so the study brackets it with two references
# (`data/anchor_capacity.csv`): a pessimistic {glue:text}`khand_n:.0f` N per auger read from
# model-scale tests in loose sand with free heads (Khand et al., 2024), and a nominal
# {glue:text}`magnum_kn:.0f` kN per auger, a seven- to tenfold cut of the fixed-head allowables
# that pile makers tabulate for medium-dense sand (Magnum Piering, 2024). With a working
# safety factor of {glue:text}`sf:.2f` the count for a load $T$ on capacity $c$ is
#
# $$n = \max\left(1, \left\lceil 1.15\,T/c \right\rceil\right).$$
#
# The reference P50 then needs {glue:text}`n_khand_p50` augers in loose sand and
# {glue:text}`n_magnum_p50` in medium-dense sand; the P90 needs {glue:text}`n_khand_p90` and
# {glue:text}`n_magnum_p90`. The worst case at P90 is what fixes the Anchor at
# **{glue:text}`n_installed` augers**, which on the nominal capacity is
# {glue:text}`overprovision:.1f` times what the reference needs. The nine-auger lines drawn in
# the figures are nominal, {glue:text}`line_khand_kn:.1f` kN and {glue:text}`line_magnum_kn:.0f`
# kN; after the safety factor the loads nine augers may carry are
# {glue:text}`allow_khand_kn:.2f` kN and {glue:text}`allow_magnum_kn:.2f` kN (spec decision
# D-10).

# %% tags=["hide-input"] mystnb={"figure": {"caption": "Left: cable tension at the Anchor against the implement draft for the design rope and span with the inputs of the study's anchor figure. In the shaded range the operation is sag-bound and the Anchor sees the sag floor. Horizontal lines are the nominal capacity of n augers, dashed red on the loose-sand capacity (the installed nine-auger line bold) and solid blue on the medium-dense one (its nine-auger line lies far above the scale). Right: augers required with the working safety factor on both capacities. Dotted verticals mark the reference P50 and P90.", "name": "fig-physics-anchor"}}
draft_sweep = np.arange(200.0, 4001.0, 200.0)
draft_fine = np.linspace(0.0, 4000.0, 801)
tb = tension.tension_balance(draft_fine, w_n_per_m, p.span_m)
fig, (ax, ax2) = plotting.figure("row", 1, 2)
ax.axvspan(0, thr_f2, color=plotting.COLORS["limit"], alpha=0.15, lw=0)
ax.annotate(
    "sag-bound", (thr_f2 / 2, 4150), ha="center", fontsize=9, color=plotting.COLORS["limit"]
)
for n in range(1, anchor.ANCHOR_AUGERS + 2):
    ax.axhline(
        n * khand_n,
        color=plotting.COLORS["khand"],
        ls="--",
        lw=1.6 if n == anchor.ANCHOR_AUGERS else 0.6,
        alpha=1.0 if n == anchor.ANCHOR_AUGERS else 0.6,
    )
for n in (1, 2):
    ax.axhline(n * magnum_n, color=plotting.COLORS["magnum"], lw=0.9)
allow_9 = float(anchor.allowable_load_n(anchor.ANCHOR_AUGERS, khand_n))
ax.axhline(allow_9, color=plotting.COLORS["khand"], ls=":", lw=1.4)
ax.annotate(
    f"{anchor.ANCHOR_AUGERS} × {khand_n:.0f} N = {anchor.ANCHOR_AUGERS * khand_n / 1e3:.1f} kN"
    f" (allowable {allow_9 / 1e3:.2f} kN dotted)",
    (1100, anchor.ANCHOR_AUGERS * khand_n),
    xytext=(0, 3),
    textcoords="offset points",
    ha="left",
    fontsize=8.5,
    color=plotting.COLORS["khand"],
)
ax.plot(draft_fine, tb.tension_anchor_n, color=plotting.COLORS["anchor"], lw=2.2, label="Anchor")
ax.plot(
    draft_sweep,
    tension.tension_balance(draft_sweep, w_n_per_m, p.span_m).tension_anchor_n,
    "o",
    ms=3.5,
    color=plotting.COLORS["anchor"],
)
for load in (p.draft_n, motor.REFERENCE_P90_DRAFT_N):
    ax.axvline(load, color=plotting.COLORS["reference"], ls=":", lw=1)
plotting.mark_reference(ax, p.draft_n, tb_ref.tension_anchor_n[0], "P50")
plotting.mark_reference(ax, motor.REFERENCE_P90_DRAFT_N, tb_ref.tension_anchor_n[1], "P90")
ax.set_xlim(0, 4000)
ax.set_ylim(0, 4400)
plotting.label(ax, "Implement draft $F_d$ [N]", "Cable tension at the Anchor [N]")
ax.plot([], [], color=plotting.COLORS["khand"], ls="--", lw=0.8, label="n × 400 N")
ax.plot([], [], color=plotting.COLORS["magnum"], lw=0.9, label="n × 2 kN")
ax.legend(loc="lower right")
n_khand = anchor.augers_required(tb.tension_anchor_n, khand_n)
n_magnum = anchor.augers_required(tb.tension_anchor_n, magnum_n)
ax2.step(draft_fine, n_khand, where="post", color=plotting.COLORS["khand"], ls="--", label="400 N")
ax2.step(draft_fine, n_magnum, where="post", color=plotting.COLORS["magnum"], label="2 kN")
ax2.axhline(anchor.ANCHOR_AUGERS, color=plotting.COLORS["limit"], lw=1.2)
ax2.annotate(
    "installed", (200, anchor.ANCHOR_AUGERS), xytext=(0, 3), textcoords="offset points", fontsize=9
)
for load in (p.draft_n, motor.REFERENCE_P90_DRAFT_N):
    ax2.axvline(load, color=plotting.COLORS["reference"], ls=":", lw=1)
ax2.set_xlim(0, 4000)
ax2.set_ylim(0, 13)
plotting.label(ax2, "Implement draft $F_d$ [N]", "Augers required [-]")
_ = ax2.legend(title="per-auger capacity", loc="upper left")
# %% [markdown]
# Across the co-designed implement library the same rule sorts the operations into soil
# regimes. The P50 and P90 drafts below come from {glue:text}`draft_source`. Counts use
# the draft as the Anchor load, as the study does; the last column recounts the loose-sand case
# on the Anchor tension of the solver, which raises the count of the light, sag-bound tools
# but keeps them well inside the installed Anchor.

# %% tags=["hide-input"]
loads_p50 = draft_table["p50_n"].rename("load_n")
loads_p90 = draft_table["p90_n"].rename("load_n")
c50 = anchor.auger_table(loads_p50)
c90 = anchor.auger_table(loads_p90)
t_anchor_p50 = tension.tension_balance(loads_p50.to_numpy(), w_n_per_m, p.span_m)
anchor_tab = pd.DataFrame(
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
anchor_tab.index = pd.Index(labels.to_numpy(), name="implement")
report.format_table(anchor_tab, {"P50 [kN]": "{:.2f}", "P90 [kN]": "{:.2f}"})

# %% [markdown]
# ## How large a motor?
#
# Energy budgets run on day-averaged power, but a motor, its inverter and its cooling must be
# sized for the hardest pull. Eq:power separates the two ratings,
#
# $$P_\text{cont} = \frac{F_\text{P50}\,v}{\eta_\text{drivetrain}},\qquad
#   P_\text{peak} = \frac{F_\text{P90}\,v}{\eta_\text{drivetrain}},$$
#
# both at the nominal {glue:text}`motor_speed_kmh:.1f` km/h (decision D-50) and with the chain
# products rounded to two decimals as the study prints them. For the reference this gives
# {glue:text}`p_cont_base_kw:.2f` kW continuous and {glue:text}`p_peak_base_kw:.2f` kW peak
# on the baseline chain and {glue:text}`p_cont_prem_kw:.2f` / {glue:text}`p_peak_prem_kw:.2f`
# kW on the premium one, which the selected {glue:text}`motor_cont_kw:.1f` kW continuous /
# {glue:text}`motor_peak_kw:.1f` kW peak motor covers. (With the unrounded
# {glue:text}`eta_base:.4f` the baseline peak is {glue:text}`p_peak_base_exact_kw:.3f` kW.)

# %% tags=["hide-input"]
motor_tab = tab_motor.rename(
    index={
        "baseline": f"Baseline (η = {tab_motor.loc['baseline', 'eta']:.2f})",
        "premium": f"Premium (η = {tab_motor.loc['premium', 'eta']:.2f})",
    },
    columns={"continuous_kw": "Continuous [kW]", "peak_kw": "Peak [kW]"},
)[["Continuous [kW]", "Peak [kW]"]]
motor_tab.index.name = "drivetrain"
report.format_table(motor_tab, {"Continuous [kW]": "{:.2f}", "Peak [kW]": "{:.2f}"})

# %% tags=["hide-input"] mystnb={"figure": {"caption": "Continuous (P50 draft, solid bars) and peak (P90 draft, hatched bars) motor power of each co-designed implement at the nominal speed, for the baseline and premium drivetrains; the shaded first group is the codesigned reference of the motor table. Grey lines: the continuous (solid) and peak (dashed) ratings of the selected motor. The heavy primary-tillage tools and the drill exceed them on the baseline chain; the light half of the library needs a fraction of them.", "name": "fig-physics-motor"}}
plot_drafts = pd.concat([drafts.reference_drafts(), draft_table]) if have_soil else draft_table
plot_power = motor.implement_motor_power(plot_drafts, motor_speed_kmh)
plot_labels = pd.concat([pd.Series({"codesigned reference": "reference (P50/P90)"}), labels])
order = list(plot_drafts.index)
x = np.arange(len(order))
width = 0.2
fig, ax = plotting.figure("wide")
for k, preset in enumerate(drivetrain.PRESETS):
    rows = plot_power[plot_power["preset"] == preset].set_index("implement").loc[order]
    color = plotting.COLORS[preset]
    eta_k = rows["eta"].iloc[0]
    ax.bar(
        x + (2 * k - 1.5) * width,
        rows["continuous_kw"],
        width,
        color=color,
        label=f"{preset}, continuous (η {eta_k:.2f})",
    )
    ax.bar(
        x + (2 * k - 0.5) * width,
        rows["peak_kw"],
        width,
        color="white",
        edgecolor=color,
        hatch="///",
        label=f"{preset}, peak (η {eta_k:.2f})",
    )
ax.axhline(p.motor_continuous_w / 1e3, color=plotting.COLORS["limit"], lw=1.2)
ax.axhline(p.motor_peak_w / 1e3, color=plotting.COLORS["limit"], lw=1.2, ls="--")
ax.annotate(
    f"{p.motor_continuous_w / 1e3:.1f} kW continuous",
    (len(order) - 0.5, p.motor_continuous_w / 1e3),
    xytext=(0, 3),
    textcoords="offset points",
    ha="right",
    fontsize=8.5,
)
ax.annotate(
    f"{p.motor_peak_w / 1e3:.1f} kW peak",
    (len(order) - 0.5, p.motor_peak_w / 1e3),
    xytext=(0, 3),
    textcoords="offset points",
    ha="right",
    fontsize=8.5,
)
ax.set_xticks(x)
ax.set_xticklabels(
    [str(plot_labels[i]).replace("codesigned ", "").replace(" (", "\n(") for i in order],
    rotation=35,
    ha="right",
    fontsize=8,
)
ax.grid(axis="x", visible=False)
ax.axvspan(-0.5, 0.5, color=plotting.COLORS["limit"], alpha=0.12, lw=0)
plotting.label(ax, "", "Motor power [kW]")
_ = ax.legend(ncol=2, fontsize=8, loc="upper right")
# %% [markdown]
# Implement by implement the picture splits in two. The {glue:text}`max_peak_label` needs the
# most, {glue:text}`max_peak_kw:.1f` kW at its P90 on the baseline chain; on that chain
# {glue:text}`n_over_cont` of the {glue:text}`n_implements` implements exceed the continuous
# rating at their P50 and {glue:text}`n_over_peak` exceed the peak rating at their P90, while
# the {glue:text}`light_motor_tools` peak below half of the peak rating. The premium chain
# shrinks every bar by {glue:text}`premium_cut_pct:.0f` %. The selected motor is therefore sized for the reference draft,
# not for the heaviest co-designed tools; at the nominal speed those would need a slower pull,
# the premium chain or a larger motor. With
# conventional implements (median P50 {glue:text}`conv_median_kn:.2f` kN,
# {glue:text}`conv_origin`) the same rule asks for {glue:text}`conv_kw:.1f` kW continuous,
# {glue:text}`conv_over_motor:.1f` times the selected continuous rating.
#
# ## What the return leg can give back
#
# On the way back the carriage pulls nothing. If the field slopes down toward the Anchor, a
# four-quadrant drive can recover the carriage's potential energy less the rolling losses
# (eq:regen):
#
# $$E_\text{regen} = \eta_\text{regen}\left(m g \sin\theta - \mu_r\, m g \cos\theta\right) d,$$
#
# with $\eta_\text{regen}$ = {glue:text}`eta_regen:.2f`, $\mu_r$ = {glue:text}`mu_r:.2f`, the
# {glue:text}`carriage_kg:.0f` kg carriage and $d$ the span, clipped at zero because a drive
# cannot recover what it has to spend. The expression turns positive only where
# $\tan\theta > \mu_r$, above exactly {glue:text}`threshold_grade:.0f` % grade. On a
# {glue:text}`example_grade_pct:.0f` % downhill return it recovers {glue:text}`regen_10pct_kj:.1f` kJ per round,
# {glue:text}`regen_10pct_share:.1f` % of the round's battery energy. Matching the
# {glue:text}`credit_kj:.1f` kJ the energy budget credits would need a
# {glue:text}`credit_grade:.0f` % downhill on every return leg, and the loaded pull would then
# climb the same slope. On the gently undulating fields the study has in mind, the credit is
# therefore an optimistic allowance, which is why the unidirectional variant of the book is
# evaluated alongside.

# %% tags=["hide-input"] mystnb={"figure": {"caption": "Energy recovered on one return leg of the carriage over the reference span against the downhill grade (eq:regen, clipped at zero). Nothing comes back below the grade at which the slope force beats rolling resistance; the dashed line is what the energy budget's efficiency credit is worth per round, out of reach on this range.", "name": "fig-physics-regen"}}
grade = np.linspace(0.0, 15.0, 301)
e_regen = regen.regen_energy_j(regen.grade_to_slope_rad(grade), p.span_m, p.carriage_mass_kg)
fig, ax = plotting.figure()
ax.plot(grade, e_regen / 1e3, color=plotting.COLORS["cabletract"], label="eq:regen")
ax.axvline(threshold_grade, color=plotting.COLORS["limit"], ls=":", lw=1)
ax.annotate(
    f"tan θ = μ_r ({threshold_grade:.0f} %)",
    (threshold_grade, 0.2),
    xytext=(4, 0),
    textcoords="offset points",
    fontsize=9,
)
ax.axhline(credit_j / 1e3, color=plotting.COLORS["reference"], ls="--", lw=1.2)
ax.annotate(
    f"budget credit {credit_j / 1e3:.1f} kJ per round",
    (0.3, credit_j / 1e3),
    xytext=(0, -12),
    textcoords="offset points",
    fontsize=9,
)
plotting.mark_reference(ax, 0.0, 0.0, "flat field: 0 J")
ax.set_xlim(-0.3, 15)
ax.set_ylim(-0.3, 10)
plotting.label(ax, "Downhill grade of the return leg [%]", "Recovered energy per round [kJ]")
_ = ax.legend(loc="upper left")
# %% [markdown]
# ## What it means
#
# None of the four mechanical questions stops the design. A synthetic rope needs a few hundred
# newtons to clear the crop, so the implement's draft, not the cable, loads the Anchor over
# almost the whole library. The nine-auger Anchor carries the reference and the light half of
# the library even on the pessimistic loose-sand capacity, and everything in medium-dense
# soil; the heavy tillage tools are the ones that depend on the soil being better than the
# worst case. The {glue:text}`motor_cont_kw:.1f` kW motor fits the reference with margin but not the
# heaviest co-designed tools at the nominal speed. Recovery on the return leg is real only on
# slopes steeper than {glue:text}`threshold_grade:.0f` %, so the small regeneration credit of the energy budget is an assumption to keep in mind
# rather than a derived gain.
#
# The models behind these statements are checked against {glue:text}`n_invariants` analytic
# invariants (`ctlib.physics.invariants`): monotone sag, the parabolic and weightless limits,
# Hooke's law, the regime switch, the auger-count steps, energy conservation on the return leg
# and more.
#
# ## Comparison with the paper
#
# The table lists our value beside the paper's for the numeric claims of this chapter that are
# not plain inputs; all of them, inputs included, are in the {ref}`audit <ch-audit>`. Two
# auger counts differ. The cultivator, at a P50 of {glue:text}`cult_load_n:.0f` N, needs
# {glue:text}`cult_ours:.0f` augers in loose sand, not the paper's {glue:text}`cult_paper:.0f`:
# the paper counted on a draft rounded up to the next tenth of a kilonewton (decision D-09).
# The narrow ripper's P90 of {glue:text}`rip90_load_n:.0f` N gives a ratio of
# {glue:text}`rip90_ratio:.2f` and so {glue:text}`rip90_ours:.0f` augers, where the paper,
# counting on the draft rounded to a tenth of a kilonewton, finds
# {glue:text}`rip90_paper:.0f`. Neither changes a conclusion: both tools keep their zone. The
# sag-floor pretension the paper quotes as about {glue:text}`paper_t50_kn:.1f` kN is our {glue:text}`t50_n:.0f` N,
# rounded to one digit.

# %% tags=["hide-input"]
frame = audit.audit_frame({"physics": audit_physics})
numeric = frame[(frame["status"] != "not_numeric") & ~frame["note"].str.startswith("input")]
cmp_tab = numeric.set_index("claim_id")[["quantity", "paper", "ours", "tolerance", "status"]]
report.format_table(cmp_tab, {"paper": "{:.4g}", "ours": "{:.4g}"})

# %% [markdown]
# ## Away from the reference
#
# The tension balance and the Anchor's auger count at a few spans and drafts other than the design's. These rows exist for the regression baseline: a formula error that vanishes at the
# reference point still changes them.

# %% tags=["hide-input"]
off_in = pd.DataFrame(
    {"span_m": [30.0, 80.0, 120.0, 50.0], "draft_n": [400.0, 2500.0, 5000.0, 3477.0]}
)
off_tb = tension.tension_balance(
    off_in["draft_n"].to_numpy(), cables.cable().weight_n_per_m, off_in["span_m"].to_numpy()
)
report.off_reference_table(
    off_in,
    pd.DataFrame(
        {
            "tension_anchor_n": off_tb.tension_anchor_n,
            "tension_winch_n": off_tb.tension_winch_n,
            "sag_m": off_tb.sag_m,
            "sag_bound": off_tb.sag_bound,
            "augers_khand": anchor.augers_required(
                off_tb.tension_anchor_n, anchor.auger_capacity_n(anchor.WORST_CASE)
            ),
            "regen_j_5pct": regen.regen_energy_j(
                regen.grade_to_slope_rad(5.0), off_in["span_m"].to_numpy()
            ),
        }
    ),
)

# %% tags=["hide-input"]
report.headline(
    {
        "eta_baseline": eta_base,
        "eta_premium": eta_prem,
        "eta_effective": eta_eff,
        "sag_floor_50m_n": t50,
        "sag_floor_100m_n": t100,
        "sag_floor_2cm_50m_kn": t2cm / 1e3,
        "steel_over_dyneema": steel_ratio,
        "sag_bound_threshold_f2_n": thr_f2,
        "sag_bound_threshold_f1_n": thr_f1,
        "anchor_tension_p50_n": tb_ref.tension_anchor_n[0],
        "augers_khand_p50": ref_counts.loc["P50", "augers_khand_2024"],
        "augers_khand_p90": ref_counts.loc["P90", "augers_khand_2024"],
        "augers_magnum_p90": ref_counts.loc["P90", "augers_magnum_2024"],
        "motor_cont_baseline_kw": tab_motor.loc["baseline", "continuous_kw"],
        "motor_peak_baseline_kw": tab_motor.loc["baseline", "peak_kw"],
        "motor_cont_premium_kw": tab_motor.loc["premium", "continuous_kw"],
        "motor_peak_premium_kw": tab_motor.loc["premium", "peak_kw"],
        "max_implement_peak_kw": base_power["peak_kw"].max(),
        "regen_10pct_kj": regen_10pct_j / 1e3,
        "credit_grade_pct": credit_grade,
    }
)

# %% tags=["remove-cell"]
# Reference-value checks against the paper (skipped when a study overrides parameters).
if check_reference:
    from ctlib.audit import assert_reproduced

    assert_reproduced(audit_physics.claim_checks())
    assert inv_table["holds"].all(), inv_table[~inv_table["holds"]]
