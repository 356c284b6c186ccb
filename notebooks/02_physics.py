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

# %% tags=["parameters", "remove-cell"]
# papermill overrides these; the paper's values are checked only when nothing is overridden.
overrides = {}
check_reference = True
cable_id = "dyneema_sk78_8mm_12strand"
motor_speed_kmh = 1.5

# %% tags=["hide-input"]
from ctlib import audit, params, physics, plotting
from ctlib.audit import physics as audit_physics
from ctlib.book import report
from ctlib.figures import physics as figures
from ctlib.formatting import number_text
from ctlib.physics import cables, chapter, motor

plotting.apply_style()
p = params.reference(**overrides)
check_reference = (
    check_reference
    and not p.overrides()
    and cable_id == cables.DESIGN_CABLE
    and motor_speed_kmh == motor.MOTOR_SPEED_KMH
)
s = physics.summary(p, cable_id=cable_id, motor_speed_kmh=motor_speed_kmh)
report.glue_many(s)
# the paper's own values, from the claims ledger (data/paper_claims.csv)
report.glue_many(audit_physics.paper_values())

# %% [markdown]
# ## The drivetrain as a chain of six losses
#
# Electrical energy leaves the battery and reaches the cable through six stages in series:
# the permanent-magnet motor, its inverter, a two-stage planetary gearbox, the winch drum
# (capstan friction and rope bending), the redirect sheave and the rope's own cyclic loss.
# Their efficiencies multiply:
#
# $$
# \begin{aligned}
# \eta_\text{drivetrain} &= \eta_\text{motor}\,\eta_\text{ctrl}\,\eta_\text{gearbox}\\
#   &\quad\times \eta_\text{drum}\,\eta_\text{pulley}\,\eta_\text{cable}.
# \end{aligned}
# $$ (eq-eta-chain)
#
# Two presets are bundled in `data/drivetrain_presets.csv`. The low-cost one multiplies out to
# {glue:text}`eta_base_frac:.4f`, which is the lumped "about one half" that agricultural
# electrification studies often assume; the best-of-class one reaches
# {glue:text}`eta_prem_frac:.4f`. Writing the chain out matters less for these two numbers than for
# the uncertainty study, where each stage can then be varied on its own instead of one
# undefended factor.

# %% tags=["hide-input"]
report.format_table(
    chapter.drivetrain_frame(),
    {"baseline (low-cost)": "{:.4g}", "premium (best-of-class)": "{:.4g}"},
)

# %% [markdown]
# The one-way product sizes the motor. The energy budget of the book uses a slightly better
# effective value, {glue:text}`eta_eff_frac:.3f`, which credits the four-quadrant drive with a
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
# supports $L$ apart, hangs as a catenary (first line of {eq}`eq-catenary-sag`); its midspan
# sag $s$ follows exactly, and the shallow-cable approximation is a parabola (second line):
#
# $$
# \begin{aligned}
# y(x) &= a\left(\cosh\frac{x}{a}-1\right), \qquad a=\frac{T_h}{w},\\
# s &= a\left(\cosh\frac{L}{2a}-1\right) \approx \frac{wL^2}{8T_h}.
# \end{aligned}
# $$ (eq-catenary-sag)
#
# The two agree to within $u^2/12$ in relative terms, where $u = wL/(2T_h)$; at the reference
# pull $u$ is only {glue:text}`u_ref_ratio:.4f`, so the parabola is as good as exact throughout the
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
fig = figures.sag(p, cable_id)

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
# safety factor of {glue:text}`safety_factor_ratio:.2f` the count for a load $T$ on capacity $c$ is
#
# $$n = \max\left(1, \left\lceil 1.15\,T/c \right\rceil\right).$$
#
# The reference P50 then needs {glue:text}`n_khand_p50` augers in loose sand and
# {glue:text}`n_magnum_p50` in medium-dense sand; the P90 needs {glue:text}`n_khand_p90` and
# {glue:text}`n_magnum_p90`. The worst case at P90 is what fixes the Anchor at
# **{glue:text}`n_installed` augers**, which on the nominal capacity is
# {glue:text}`overprovision_ratio:.1f` times what the reference needs. The nine-auger lines drawn in
# the figures are nominal, {glue:text}`line_khand_kn:.1f` kN and {glue:text}`line_magnum_kn:.0f`
# kN; after the safety factor the loads nine augers may carry are
# {glue:text}`allow_khand_kn:.2f` kN and {glue:text}`allow_magnum_kn:.2f` kN (spec decision
# D-10).

# %% tags=["hide-input"] mystnb={"figure": {"caption": "Left: cable tension at the Anchor against the implement draft for the design rope and span with the inputs of the study's anchor figure. In the shaded range the operation is sag-bound and the Anchor sees the sag floor. Horizontal lines are the nominal capacity of n augers, dashed red on the loose-sand capacity (the installed nine-auger line bold) and solid blue on the medium-dense one (its nine-auger line lies far above the scale). Right: augers required with the working safety factor on both capacities. Dotted verticals mark the reference P50 and P90.", "name": "fig-physics-anchor"}}
fig = figures.anchor_load(p, cable_id)

# %% [markdown]
# Across the co-designed implement library the same rule sorts the operations into soil
# regimes. The P50 and P90 drafts below come from {glue:text}`draft_source`. Counts use
# the draft as the Anchor load, as the study does; the last column recounts the loose-sand case
# on the Anchor tension of the solver, which raises the count of the light, sag-bound tools
# but keeps them well inside the installed Anchor.

# %% tags=["hide-input"]
report.format_table(
    chapter.anchor_frame(p, cable_id=cable_id), {"P50 [kN]": "{:.2f}", "P90 [kN]": "{:.2f}"}
)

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
# {glue:text}`eta_base_frac:.4f` the baseline peak is {glue:text}`p_peak_base_exact_kw:.3f` kW.)

# %% tags=["hide-input"]
report.format_table(
    chapter.motor_frame(p, motor_speed_kmh=motor_speed_kmh),
    {"Continuous [kW]": "{:.2f}", "Peak [kW]": "{:.2f}"},
)

# %% tags=["hide-input"] mystnb={"figure": {"caption": "Continuous (P50 draft, solid bars) and peak (P90 draft, hatched bars) motor power of each co-designed implement at the nominal speed, for the baseline and premium drivetrains; the shaded first group is the codesigned reference of the motor table. Grey lines: the continuous (solid) and peak (dashed) ratings of the selected motor. The heavy primary-tillage tools and the drill exceed them on the baseline chain; the light half of the library needs a fraction of them.", "name": "fig-physics-motor"}}
fig = figures.motor_power(p, motor_speed_kmh)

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
# {glue:text}`conv_over_motor_ratio:.1f` times the selected continuous rating.
#
# ## What the return leg can give back
#
# On the way back the carriage pulls nothing. If the field slopes down toward the Anchor, a
# four-quadrant drive can recover the carriage's potential energy less the rolling losses:
#
# $$E_\text{regen} = \eta_\text{regen}\left(m g \sin\theta - \mu_r\, m g \cos\theta\right) d,$$ (eq-regen)
#
# with $\eta_\text{regen}$ = {glue:text}`eta_regen_frac:.2f`, $\mu_r$ = {glue:text}`mu_r_ratio:.2f`, the
# {glue:text}`carriage_kg:.0f` kg carriage and $d$ the span, clipped at zero because a drive
# cannot recover what it has to spend. The expression turns positive only where
# $\tan\theta > \mu_r$, above exactly {glue:text}`threshold_grade_pct:.0f` % grade. On a
# {glue:text}`example_grade_pct:.0f` % downhill return it recovers {glue:text}`regen_10pct_kj:.1f` kJ per round,
# {glue:text}`regen_10pct_share_pct:.1f` % of the round's battery energy. Matching the
# {glue:text}`credit_kj:.1f` kJ the energy budget credits would need a
# {glue:text}`credit_grade_pct:.0f` % downhill on every return leg, and the loaded pull would then
# climb the same slope. On the gently undulating fields the study has in mind, the credit is
# therefore an optimistic allowance, which is why the unidirectional variant of the book is
# evaluated alongside.

# %% tags=["hide-input"] mystnb={"figure": {"caption": "Energy recovered on one return leg of the carriage over the reference span against the downhill grade (the regeneration balance of this chapter, clipped at zero). Nothing comes back below the grade at which the slope force beats rolling resistance; the dashed line is what the energy budget's efficiency credit is worth per round, out of reach on this range.", "name": "fig-physics-regen"}}
fig = figures.regen_energy(p, s["credit_kj"])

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
# slopes steeper than {glue:text}`threshold_grade_pct:.0f` %, so the small regeneration credit of the energy budget is an assumption to keep in mind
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
# {glue:text}`n_khand_cultivator_p50:.0f` augers in loose sand, not the paper's {glue:text}`paper_n_khand_cultivator_p50:.0f`:
# the paper counted on a draft rounded up to the next tenth of a kilonewton (decision D-09).
# The narrow ripper's P90 of {glue:text}`rip90_load_n:.0f` N gives a ratio of
# {glue:text}`rip90_ratio:.2f` and so {glue:text}`n_khand_ripper_p90:.0f` augers, where the paper,
# counting on the draft rounded to a tenth of a kilonewton, finds
# {glue:text}`paper_n_khand_ripper_p90:.0f`. Neither changes a conclusion: both tools keep their zone. The
# sag-floor pretension the paper quotes as about {glue:text}`paper_t50_kn:.1f` kN is our {glue:text}`t50_n:.0f` N,
# rounded to one digit.

# %% tags=["hide-input"]
report.format_table(audit_physics.comparison_frame(), {"paper": number_text, "ours": number_text})

# %% [markdown]
# ## Away from the reference
#
# The tension balance and the Anchor's auger count at a few spans and drafts other than the design's. These rows exist for the regression baseline: a formula error that vanishes at the
# reference point still changes them.

# %% tags=["hide-input"]
report.off_reference_table(chapter.OFF_REFERENCE_DESIGNS, chapter.off_reference_frame())

# %% tags=["remove-cell"]
report.headline(chapter.headline(s))

# %% tags=["remove-cell"]
# Reference-value checks against the paper (skipped when a study overrides parameters).
if check_reference:
    audit.assert_reproduced(audit_physics.claim_checks())
    assert s["n_invariants_hold"] == s["n_invariants"], "an analytic invariant fails"
