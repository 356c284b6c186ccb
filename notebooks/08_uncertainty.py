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

# %% tags=["parameters", "remove-cell"]
# papermill overrides these; the paper's values are checked only when nothing is overridden.
overrides = {}
check_reference = True
sobol_problem = "A"  # "A": lumped drivetrain efficiency; "B": its six components (D-32)

# %% tags=["hide-input"]
from ctlib import params, plotting, uncertainty
from ctlib.audit import uncertainty as audit_uq
from ctlib.book import report
from ctlib.figures import interactive
from ctlib.figures import uncertainty as uq_figures

plotting.apply_style()
p = params.reference(**overrides)
check_reference = check_reference and not p.overrides() and sobol_problem == "A"
st = uncertainty.study(p, sobol_problem)
s = st.summary()
report.glue_many(s | audit_uq.paper_values())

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
report.format_table(uncertainty.problem_table(p, sobol_problem), uncertainty.PROBLEM_TABLE_FORMATS)

# %% [markdown]
# ## Monte Carlo
#
# {glue:text}`n_mc` parameter sets are drawn with the seed {glue:text}`mc_seed`, one column
# after another in the table's order, and evaluated as one array-valued parameter set. The
# daily off-grid area then has P10 / P50 / P90 of {glue:text}`mc_p10_dec_per_day:.2f` /
# {glue:text}`mc_p50_dec_per_day:.2f` / {glue:text}`mc_p90_dec_per_day:.2f` decares a day. Doubling the sample to
# {glue:text}`n_mc_large`
# (same seed) gives {glue:text}`mc_p10_2000_dec_per_day:.2f` / {glue:text}`mc_p50_2000_dec_per_day:.2f` /
# {glue:text}`mc_p90_2000_dec_per_day:.2f`: the median moves by {glue:text}`shift_p50_pct:+.2f` %, the
# outer percentiles by {glue:text}`shift_p10_pct:+.2f` % and {glue:text}`shift_p90_pct:+.2f` %,
# inside the paper's {glue:text}`paper_shift_p50_pct:.0f` % and
# {glue:text}`paper_shift_outer_pct:.0f` % — a thousand samples are enough for these three numbers.
#
# The figure sorts the samples by draft. Within each {glue:text}`draft_bin_n:.0f` N bin the band spans P10 to P90 and
# the line is the median.

# %% tags=["hide-input"] mystnb={"figure": {"caption": "Monte Carlo of the daily off-grid area against the implement draft (1000 samples of the 20-parameter problem, grey dots). The shaded band is the P10–P90 range within each 300 N draft bin, the line its median; the star is the co-designed reference, which lies below the median line at its own draft but well inside the band.", "name": "fig-uq-mc-envelope"}}
fig = uq_figures.mc_envelope(st)

# %% [markdown]
# At the reference draft of {glue:text}`ref_draft_n:.0f` N the median line reads
# {glue:text}`p50_at_ref_dec_per_day:.1f` decares a day (between the medians of the two bins on either
# side, {glue:text}`bin1_p50_dec_per_day:.2f` and {glue:text}`bin2_p50_dec_per_day:.2f`), while the reference design
# itself gives {glue:text}`ref_tp_dec_per_day:.2f`, about {glue:text}`ref_below_p50_pct:.0f` % lower. The
# paper explains this with "pessimistic-leaning defaults"; the table above shows the concrete
# reason: the reference sits in the lower part of several bands that raise throughput — the strip
# width at {glue:text}`pos_width_pct:.0f` % of its band, the PV area at
# {glue:text}`pos_pv_area_pct:.0f` %, the irradiance intensity at
# {glue:text}`pos_irradiance_pct:.0f` % — so a random design with the same draft is on average
# wider and better harvested (the shape efficiency, at {glue:text}`pos_shape_pct:.0f` % of its
# band, pulls the other way). With every input at the middle of its band the model gives
# {glue:text}`centre_tp_dec_per_day:.1f` decares a day, and {glue:text}`centre_tp_ref_draft_dec_per_day:.1f` with the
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
# its own {cite:p}`sobol2001indices`; the total-order index $S_T$ adds every interaction it takes part in, so
# $S_T \geq S_1$ and $1 - \sum S_1$ measures how much of the variance comes from interactions.
# They are estimated with SALib {cite:p}`herman2017salib,iwanaga2022salib` from a scrambled
# Sobol design {cite:p}`saltelli2008primer` of base size
# {glue:text}`n_base` with second-order terms on, {glue:text}`n_base` × (2 × {glue:text}`n_params` + 2) =
# {glue:text}`n_sobol` evaluations (seed {glue:text}`sobol_seed`), again one screening call.
# The whiskers are bootstrap {glue:text}`sobol_conf_pct:.0f` % confidence intervals
# ({glue:text}`sobol_resamples` resamples). Four outputs are
# analysed: off-grid throughput, energy per decare, simple payback and surplus power.

# %% tags=["hide-input"] mystnb={"figure": {"caption": "First-order (S1) and total-order (ST) Sobol indices of the twelve inputs with the largest total-order index over the four outputs, with bootstrap 95 % confidence intervals. The dashed line marks ST = 0.25: on throughput no input goes far beyond it. Energy per decare depends on only a few inputs; the surplus power is dominated by interactions (ST far above S1). In the HTML edition, hover over a bar to read the index and its confidence interval.", "name": "fig-uq-sobol"}}
interactive.sobol_indices(st)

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
fig = uq_figures.sobol_problem_b(st)

# %% [markdown]
# ## What it means
#
# Over bands that are wider than the engineering uncertainty of a built machine, the daily
# off-grid area ranges from about {glue:text}`mc_p10_dec_per_day:.0f` to {glue:text}`mc_p90_dec_per_day:.0f` decares a
# day, and the reference is neither an optimistic outlier nor balanced on one input. The
# inputs that matter most are the harvest and the draft; a buyer who wants a narrower
# forecast should first pin down the site's solar resource and the implement, not the motor
# or the gearbox. Two limits of the exercise: the marginals are uniform and independent (a
# sunny site has both more solar hours and more irradiance, which this ignores), and the
# screening model's flat harvest stands in for the hourly model of the energy chapter.
#
# ## Comparison with the paper

# %% tags=["hide-input"]
audit_uq.comparison_table(s)

# %% [markdown]
# Every number the paper gives is reproduced within its stated band. Three remarks. The paper
# prints the reference point as {glue:text}`paper_ref_tp_dec_per_day:.1f` decares a day here and
# {glue:text}`paper_ref_tp_other_dec_per_day:.1f` elsewhere; the model has one
# value, {glue:text}`ref_tp_dec_per_day:.2f` (decision D-21). The "top five explain ≈{glue:text}`paper_top5_share_pct:.0f` %" is read here as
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
report.off_reference_table(*uncertainty.off_reference())

# %% tags=["remove-cell"]
report.headline({name: s[key] for name, key in uncertainty.HEADLINE.items()})

# %% tags=["remove-cell"]
# Reference-value checks against the paper (skipped when a study overrides parameters).
if check_reference:
    from ctlib.audit import assert_reproduced

    assert_reproduced(audit_uq.claim_checks())
