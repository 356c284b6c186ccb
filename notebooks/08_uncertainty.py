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
# (ch-uncertainty)=
# # Uncertainty and sensitivity
#
# The reference design is one point. Almost none of its inputs is known exactly: the draft
# depends on soil and implement, the harvest on climate and hardware, the setup time on a
# prototype nobody has built yet. This chapter asks two questions. If twenty inputs are each
# allowed to move over a wide but defensible band, how wide is the resulting spread of the
# daily off-grid area, and where does the reference sit inside it? And which inputs cause
# that spread — is there one assumption on which everything hangs? The first question is
# answered by a seeded Monte Carlo, the second by Sobol variance decomposition, both built on
# the single screening function `ctlib.screening.evaluate`, called once on all samples.

# %% tags=["parameters"]
# papermill overrides these; the paper's values are checked only when nothing is overridden.
overrides = {}
check_reference = True
sobol_problem = "A"  # "A": lumped drivetrain efficiency; "B": its six components (D-32)

# %% tags=["hide-input"]
import inspect

import numpy as np
import pandas as pd

from ctlib import params, plotting, screening, uncertainty
from ctlib.audit import ledger_number
from ctlib.audit import uncertainty as audit_uq
from ctlib.book import report

plotting.apply_style()
p = params.reference(**overrides)
check_reference = check_reference and not p.overrides() and sobol_problem == "A"

problem = uncertainty.problem(sobol_problem)
problem_b = uncertainty.problem("B")
mc = uncertainty.monte_carlo(problem, base=p)
conv = uncertainty.convergence(problem) if not p.overrides() else None
env = mc.envelope()
sobol = uncertainty.sobol_analysis(problem, base=p)
sobol_b = uncertainty.sobol_analysis(problem_b, base=p, targets=("throughput", "energy"))
ref = screening.evaluate(p).scalar()

q10, q50, q90 = mc.percentiles("throughput")
p50_at_ref = float(np.interp(p.draft_n, env["center"], env["p50"]))
ranked = sobol.ranked("throughput")
top5 = ranked.iloc[:5]
labels = problem.labels | problem_b.labels
comp = problem_b.components
ranked_b = sobol_b.ranked("throughput")

# Where the reference sits inside each sampled band (0 = lower bound, 1 = upper bound).
position = {
    n: (getattr(p, n) - lo) / (hi - lo)
    for n, lo, hi in zip(problem.names, problem.lower, problem.upper, strict=True)
    if hasattr(p, n)
}
mid = 0.5 * (problem.lower + problem.upper)
mid_at_ref_draft = mid.copy()
if "draft_n" in problem.names:
    mid_at_ref_draft[problem.names.index("draft_n")] = p.draft_n
centre = problem.evaluate(np.vstack([mid, mid_at_ref_draft]), base=p)

report.glue_many(
    {
        "n_params": problem.num_vars,
        "n_params_b": problem_b.num_vars,
        "n_mc": mc.n,
        "mc_seed": uncertainty.MC_SEED,
        "mc_p10": q10,
        "mc_p50": q50,
        "mc_p90": q90,
        "mc_p10_2000": np.nan if conv is None else conv.loc["P10", "n_large"],
        "mc_p50_2000": np.nan if conv is None else conv.loc["P50", "n_large"],
        "mc_p90_2000": np.nan if conv is None else conv.loc["P90", "n_large"],
        "shift_p10_pct": np.nan if conv is None else conv.loc["P10", "shift_pct"],
        "shift_p50_pct": np.nan if conv is None else conv.loc["P50", "shift_pct"],
        "shift_p90_pct": np.nan if conv is None else conv.loc["P90", "shift_pct"],
        "bin1_p50": env.loc[0, "p50"],
        "bin2_p50": env.loc[1, "p50"],
        "p50_at_ref": p50_at_ref,
        "ref_draft_n": p.draft_n,
        "ref_tp": ref["decares_per_day"],
        "ref_below_p50_pct": 100 * (1 - ref["decares_per_day"] / p50_at_ref),
        "centre_tp": centre.decares_per_day[0],
        "centre_tp_ref_draft": centre.decares_per_day[1],
        "pos_width_pct": 100 * position.get("strip_width_m", np.nan),
        "pos_pv_area_pct": 100 * position.get("pv_area_m2", np.nan),
        "pos_irradiance_pct": 100 * position.get("pv_specific_w_m2", np.nan),
        "pos_shape_pct": 100 * position.get("shape_efficiency", np.nan),
        "speed_exceeded_pct": 100 * mc.speed_exceeded_fraction(),
        "window_exhausted_pct": 100 * mc.window_exhausted_fraction(),
        "speed_max_kmh": p.speed_max_kmh,
        "n_base": sobol.n_base,
        "n_sobol": sobol.n_evaluations,
        "sobol_seed": uncertainty.SOBOL_SEED,
        "top_name": labels[ranked.index[0]],
        "top_st": ranked["ST"].iloc[0],
        "top5_st_min": top5["ST"].min(),
        "top5_st_max": top5["ST"].max(),
        "top5_share_pct": 100 * sobol.top_share("throughput", 5),
        "sum_s1": ranked["S1"].sum(),
        "top5_s1_total_pct": 100 * top5["S1"].sum(),
        "top5_names": ", ".join(labels[n] for n in top5.index),
        "energy_top4": ", ".join(labels[n] for n in sobol.ranked("energy").index[:4]),
        "payback_top": labels[sobol.ranked("payback").index[0]],
        "payback_top_st": sobol.ranked("payback")["ST"].iloc[0],
        "surplus_top2": " and ".join(labels[n] for n in sobol.ranked("surplus").index[:2]),
        "surplus_sum_s1": sobol.indices["surplus"]["S1"].sum(),
        "b_top5_names": ", ".join(labels[n] for n in ranked_b.index[:5]),
        "b_comp_st_tp_max": sobol_b.indices["throughput"].loc[comp, "ST"].max(),
        "b_comp_st_energy_max": sobol_b.indices["energy"].loc[comp, "ST"].max(),
        "b_eta_lo": float(np.prod(problem_b.table.set_index("name").loc[comp, "lower"])),
        "b_eta_hi": float(np.prod(problem_b.table.set_index("name").loc[comp, "upper"])),
        "regen_credit_factor": p.regen_credit_factor,
        "n_mc_large": inspect.signature(uncertainty.convergence).parameters["n_large"].default,
        "paper_shift_p50_pct": ledger_number("uq_mc_convergence", 0),
        "paper_shift_outer_pct": ledger_number("uq_mc_convergence", 1),
        "draft_bin_n": float(np.diff(uncertainty.DRAFT_BIN_EDGES_N)[0]),
        "sobol_conf_pct": 100
        * inspect.signature(uncertainty.sobol_analysis).parameters["conf_level"].default,
        "sobol_resamples": inspect.signature(uncertainty.sobol_analysis)
        .parameters["num_resamples"]
        .default,
        "paper_ref_tp": ledger_number("uq_mc_star", 1),
        "paper_ref_tp_other": ledger_number("var_base_throughput"),
        "paper_top5_share_pct": ledger_number("uq_sobol_top5_share"),
        "paper_sobol_evals": f"{ledger_number('uq_sobol_evals'):,.0f}".replace(",", " "),
    }
)

# %% [markdown]
# ## The uncertainty problem
#
# Each of the {glue:text}`n_params` inputs below is drawn independently and uniformly between
# its bounds. The bands are wide on purpose: the draft covers the P10–P90 range of the
# co-designed implement library, the shape efficiency the whole field corpus, PV area and
# battery the design space of the hourly energy study, and the lumped drivetrain efficiency
# everything from a poor to a premium component chain. Bounds the paper states are used as
# stated; the others are those of the original study's implementation (the `source` column,
# file `data/uncertainty_problem_a.csv`). The column "reference at" says where the
# co-designed value lies inside each band (0 % = lower bound).
#
# The paper also says that the drivetrain is sampled as its six separate components. A lumped
# efficiency and its six factors cannot both be in a {glue:text}`n_params`-parameter problem, so the book carries
# a second problem, *B*, in which the six component efficiencies replace the lumped one
# (their product, times the regeneration credit {glue:text}`regen_credit_factor:.3f`, is the
# effective efficiency; it spans {glue:text}`b_eta_lo:.3f`–{glue:text}`b_eta_hi:.3f` before
# the credit) and five low-influence inputs are held at the reference, so that it also has
# {glue:text}`n_params_b` entries (spec decision D-32). Problem A is the default of this
# chapter; B is used to show that splitting the drivetrain changes nothing of substance.

# %% tags=["hide-input"]
table = problem.table[["name", "label", "lower", "upper", "unit", "source"]].copy()
table["reference"] = [getattr(p, n) if hasattr(p, n) else np.nan for n in table["name"]]
table["reference at"] = [
    f"{100 * position[n]:.0f} %" if n in position else "–" for n in table["name"]
]
report.format_table(
    table.set_index("name")[["label", "lower", "upper", "unit", "reference", "reference at"]],
    {"lower": "{:g}", "upper": "{:g}", "reference": "{:g}"},
)

# %% [markdown]
# ## Monte Carlo
#
# {glue:text}`n_mc` parameter sets are drawn with the seed {glue:text}`mc_seed`, one column
# after another in the table's order, and evaluated as one array-valued parameter set. The
# daily off-grid area then has P10 / P50 / P90 of {glue:text}`mc_p10:.2f` /
# {glue:text}`mc_p50:.2f` / {glue:text}`mc_p90:.2f` decares a day. Doubling the sample to
# {glue:text}`n_mc_large`
# (same seed) gives {glue:text}`mc_p10_2000:.2f` / {glue:text}`mc_p50_2000:.2f` /
# {glue:text}`mc_p90_2000:.2f`: the median moves by {glue:text}`shift_p50_pct:+.2f` %, the
# outer percentiles by {glue:text}`shift_p10_pct:+.2f` % and {glue:text}`shift_p90_pct:+.2f` %,
# inside the paper's {glue:text}`paper_shift_p50_pct:.0f` % and
# {glue:text}`paper_shift_outer_pct:.0f` % — a thousand samples are enough for these three numbers.
#
# The figure sorts the samples by draft. Within each {glue:text}`draft_bin_n:.0f` N bin the band spans P10 to P90 and
# the line is the median.

# %% tags=["hide-input"] mystnb={"figure": {"caption": "Monte Carlo of the daily off-grid area against the implement draft (1000 samples of the 20-parameter problem, grey dots). The shaded band is the P10–P90 range within each 300 N draft bin, the line its median; the star is the co-designed reference, which lies below the median line at its own draft but well inside the band.", "name": "fig-uq-mc-envelope"}}
fig, ax = plotting.figure()
ax.scatter(
    mc.column("draft_n"),
    mc.target("throughput"),
    s=6,
    color=plotting.COLORS["limit"],
    alpha=0.4,
    lw=0,
    label="samples",
)
ax.fill_between(
    env["center"],
    env["p10"],
    env["p90"],
    color=plotting.COLORS["cabletract"],
    alpha=0.25,
    lw=0,
    label="P10–P90 per bin",
)
ax.plot(env["center"], env["p50"], color=plotting.COLORS["cabletract"], label="P50 per bin")
plotting.mark_reference(
    ax, p.draft_n, ref["decares_per_day"], "", color=plotting.COLORS["cabletract"], ms=16
)
plotting.annotate_value(
    ax,
    p.draft_n,
    ref["decares_per_day"],
    f"reference\n({p.draft_n:.0f} N, {ref['decares_per_day']:.2f} dec/day)",
    xytext=(10, -24),
    color=plotting.COLORS["reference"],
)
ax.set_ylim(0, np.percentile(mc.target("throughput"), 99))
ax.set_xlim(1500, 4500)
plotting.label(ax, "Implement draft $F_d$ [N]", "Off-grid throughput [decares/day]")
_ = ax.legend(loc="upper right")
# %% [markdown]
# At the reference draft of {glue:text}`ref_draft_n:.0f` N the median line reads
# {glue:text}`p50_at_ref:.1f` decares a day (between the medians of the two bins on either
# side, {glue:text}`bin1_p50:.2f` and {glue:text}`bin2_p50:.2f`), while the reference design
# itself gives {glue:text}`ref_tp:.2f`, about {glue:text}`ref_below_p50_pct:.0f` % lower. The
# paper explains this with "pessimistic-leaning defaults"; the table above shows the concrete
# reason: the reference sits in the lower part of several bands that raise throughput — the strip
# width at {glue:text}`pos_width_pct:.0f` % of its band, the PV area at
# {glue:text}`pos_pv_area_pct:.0f` %, the irradiance intensity at
# {glue:text}`pos_irradiance_pct:.0f` % — so a random design with the same draft is on average
# wider and better harvested (the shape efficiency, at {glue:text}`pos_shape_pct:.0f` % of its
# band, pulls the other way). With every input at the middle of its band the model gives
# {glue:text}`centre_tp:.1f` decares a day, and {glue:text}`centre_tp_ref_draft:.1f` with the
# draft set to the reference value.
#
# One caveat belongs to the model rather than to the inputs. The throughput is the
# energy-limited area (spec decision D-02), and the loaded speed is whatever fills the work
# window with that area. In {glue:text}`speed_exceeded_pct:.1f` % of the samples that speed is
# above the {glue:text}`speed_max_kmh:.1f` km/h limit of the cable robot, and in
# {glue:text}`window_exhausted_pct:.1f` % the setup time of all rounds alone is longer than the
# window. Those samples are kept, as in the paper, but they are optimistic: a time limit would
# cut the upper part of the band.

# %% [markdown]
# ## Sobol indices
#
# The first-order index $S_1$ of an input is the share of the output variance it causes on
# its own; the total-order index $S_T$ adds every interaction it takes part in, so
# $S_T \geq S_1$ and $1 - \sum S_1$ measures how much of the variance comes from interactions.
# They are estimated with SALib from a scrambled Sobol design of base size
# {glue:text}`n_base` with second-order terms on, {glue:text}`n_base` × (2 × {glue:text}`n_params` + 2) =
# {glue:text}`n_sobol` evaluations (seed {glue:text}`sobol_seed`), again one screening call.
# The whiskers are bootstrap {glue:text}`sobol_conf_pct:.0f` % confidence intervals
# ({glue:text}`sobol_resamples` resamples). Four outputs are
# analysed: off-grid throughput, energy per decare, simple payback and surplus power.

# %% tags=["hide-input"] mystnb={"figure": {"caption": "First-order (S1) and total-order (ST) Sobol indices of the twelve inputs with the largest total-order index over the four outputs, with bootstrap 95 % confidence intervals. The dashed line marks ST = 0.25: on throughput no input goes far beyond it. Energy per decare depends on only a few inputs; the surplus power is dominated by interactions (ST far above S1).", "name": "fig-uq-sobol"}}
top12 = sobol.top_parameters(12)
y = np.arange(len(top12))
fig, axes = plotting.figure("grid", 2, 2, sharey=True)
for ax, (key, target) in zip(axes.flat, uncertainty.TARGETS.items(), strict=True):
    idx = sobol.indices[key].loc[top12]
    ax.barh(
        y - 0.2,
        idx["S1"],
        0.4,
        xerr=idx["S1_conf"],
        color=plotting.COLORS["baseline"],
        error_kw={"lw": 0.8},
        label="$S_1$",
    )
    ax.barh(
        y + 0.2,
        idx["ST"],
        0.4,
        xerr=idx["ST_conf"],
        color=plotting.COLORS["pv"],
        error_kw={"lw": 0.8},
        label="$S_T$",
    )
    ax.axvline(0.25, color=plotting.COLORS["reference"], ls="--", lw=1)
    ax.axvline(0.0, color=plotting.COLORS["reference"], lw=0.6)
    ax.set_yticks(y, [labels[n] for n in top12])
    plotting.label(ax, "Sobol index [-]", "", target.label.split(" [")[0])
axes[0, 0].invert_yaxis()  # the axes share y: invert once, largest index on top
_ = axes[0, 0].legend(loc="lower right")
# %% [markdown]
# **Throughput.** The five largest contributors are {glue:text}`top5_names`; their
# total-order indices lie between {glue:text}`top5_st_min:.3f` and
# {glue:text}`top5_st_max:.3f`, the largest being {glue:text}`top_name`. They carry
# {glue:text}`top5_share_pct:.0f` % of the summed first-order variance, and the first-order
# indices add up to {glue:text}`sum_s1:.2f`, so interactions are modest. This is the paper's
# picture: no single input dominates, and the ranking is the one the physics predicts — the
# harvest (solar hours, PV area, irradiance) over the energy per decare (draft, width).
#
# **The other outputs.** Energy per decare is a short formula of {glue:text}`energy_top4`
# and the transport load; the harvest, battery and money inputs have indices of exactly zero,
# a check that the estimator behaves. The simple payback is led by the {glue:text}`payback_top`
# of the reference tractor ($S_T$ = {glue:text}`payback_top_st:.2f`), because fuel savings
# scale with it. The surplus power is the odd one: its first-order indices add up to only
# {glue:text}`surplus_sum_s1:.2f` and the {glue:text}`surplus_top2` lead through interactions.
# The surplus is harvest minus the pulling power at the *implied* speed, a ratio of several
# inputs with a heavy tail, so no input explains it alone.
#
# **Problem B.** With the drivetrain split into its six components, the top five on
# throughput are {glue:text}`b_top5_names` — the same five inputs as in problem A. No single
# component reaches an index above {glue:text}`b_comp_st_tp_max:.3f` on throughput or
# {glue:text}`b_comp_st_energy_max:.3f` on energy per decare: the spread of one stage is
# diluted by the five others.

# %% tags=["hide-input"] mystnb={"figure": {"caption": "Total-order Sobol indices of problem B, in which the lumped drivetrain efficiency is replaced by its six components (orange). Each component is negligible on its own, for throughput and for energy per decare; the leading inputs are those of problem A.", "name": "fig-uq-sobol-b"}}
fig, axes = plotting.figure("wide", 1, 2)
for ax, key in zip(axes, ("throughput", "energy"), strict=True):
    idx = sobol_b.ranked(key)
    colors = [
        plotting.COLORS["pv"] if n in comp else plotting.COLORS["baseline"] for n in idx.index
    ]
    yy = np.arange(len(idx))
    ax.barh(yy, idx["ST"], xerr=idx["ST_conf"], color=colors, error_kw={"lw": 0.8})
    ax.set_yticks(yy, [labels[n] for n in idx.index], fontsize=8)
    ax.invert_yaxis()
    plotting.label(ax, "Total-order index $S_T$ [-]", "", uncertainty.TARGETS[key].label)
_ = axes[0].axvline(0.25, color=plotting.COLORS["reference"], ls="--", lw=1)
# %% [markdown]
# ## What it means
#
# Over bands that are wider than the engineering uncertainty of a built machine, the daily
# off-grid area ranges from about {glue:text}`mc_p10:.0f` to {glue:text}`mc_p90:.0f` decares a
# day, and the reference is neither an optimistic outlier nor balanced on one input. The
# inputs that matter most are the harvest and the draft; a buyer who wants a narrower
# forecast should first pin down the site's solar resource and the implement, not the motor
# or the gearbox. Two limits of the exercise: the marginals are uniform and independent (a
# sunny site has both more solar hours and more irradiance, which this ignores), and the
# screening model's flat harvest stands in for the hourly model of the energy chapter.
#
# ## Comparison with the paper

# %% tags=["hide-input"]
checks = {c.claim_id: c for c in audit_uq.claim_checks()} if check_reference else {}
rows = [
    ("MC sample size", "1000", f"{mc.n}"),
    (
        "shift of P50 / P10, P90 at n = 2000",
        "< 1 % / < 3 %",
        "–"
        if conv is None
        else f"{conv.loc['P50', 'shift_pct']:+.2f} % / {conv.loc['P10', 'shift_pct']:+.2f} %, "
        f"{conv.loc['P90', 'shift_pct']:+.2f} %",
    ),
    ("reference point [dec/day]", "11.5", f"{ref['decares_per_day']:.2f}"),
    ("MC P50 at 1800 N [dec/day]", "≈13.7", f"{p50_at_ref:.2f}"),
    ("Sobol evaluations", "10 752", f"{sobol.n_evaluations:,}".replace(",", " ")),
    ("largest throughput ST", "≈0.25", f"{ranked['ST'].iloc[0]:.3f} ({labels[ranked.index[0]]})"),
    (
        "ST of the top five",
        "0.13–0.25",
        f"{top5['ST'].min():.3f}–{top5['ST'].max():.3f}",
    ),
    ("variance share of the top five", "≈80 %", f"{100 * sobol.top_share('throughput'):.0f} %"),
]
pd.DataFrame(rows, columns=["quantity", "paper", "ours"]).set_index("quantity")

# %% [markdown]
# Every number the paper gives is reproduced within its stated band. Three remarks. The paper
# prints the reference point as {glue:text}`paper_ref_tp:.1f` decares a day here and
# {glue:text}`paper_ref_tp_other:.1f` elsewhere; the model has one
# value, {glue:text}`ref_tp:.2f` (decision D-21). The "top five explain ≈{glue:text}`paper_top5_share_pct:.0f` %" is read here as
# the first-order indices of the top five over the sum of all first-order indices
# ({glue:text}`top5_share_pct:.0f` %); measured against the whole variance instead, the five
# alone explain {glue:text}`top5_s1_total_pct:.0f` %, the other inputs and the interactions
# sharing the rest, so the paper's figure holds in the first reading only. The
# paper's own implementation computed first-order indices only, unseeded; this book runs the
# full second-order design with a fixed seed, which is what {glue:text}`paper_sobol_evals` evaluations
# imply. Every
# claim is checked in the {ref}`audit <ch-audit>`.

# %% [markdown]
# ## Away from the reference
#
# The screening model at the corners and the centre of problem A's box (all inputs at their lower bounds, at their upper bounds, at the midpoints). These rows exist for the regression baseline: a formula error that vanishes at the
# reference point still changes them.

# %% tags=["hide-input"]
off_problem = uncertainty.problem("A")
off_x = np.vstack(
    [off_problem.lower, off_problem.upper, 0.5 * (off_problem.lower + off_problem.upper)]
)
off_out = off_problem.evaluate(off_x).to_frame()
report.off_reference_table(
    pd.DataFrame({"corner": ["lower", "upper", "mid"]}),
    off_out[["energy_wh_per_decare", "decares_per_day_offgrid", "simple_payback_months"]],
)

# %% tags=["hide-input"]
report.headline(
    {
        "mc_p10_dec_per_day": q10,
        "mc_p50_dec_per_day": q50,
        "mc_p90_dec_per_day": q90,
        "mc_p50_at_ref_draft": p50_at_ref,
        "speed_exceeded_pct": 100 * mc.speed_exceeded_fraction(),
        "sobol_evaluations": sobol.n_evaluations,
        "throughput_max_st": ranked["ST"].iloc[0],
        "throughput_top5_share_pct": 100 * sobol.top_share("throughput"),
        "problem_b_max_component_st": sobol_b.indices["throughput"].loc[comp, "ST"].max(),
    }
)

# %% tags=["remove-cell"]
# Reference-value checks against the paper (skipped when a study overrides parameters).
if check_reference:
    from ctlib.audit import assert_reproduced

    assert_reproduced(checks.values())
