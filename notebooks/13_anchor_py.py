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
# (ch-anchor-py)=
# # Anchor lateral capacity from a nonlinear p–y model
#
# The physics chapter sized the Anchor with two per-auger capacities taken from the
# literature, a pessimistic {glue:text}`khand_n:.0f` N and a nominal {glue:text}`magnum_kn:.0f` kN, and left open which one a real field
# would deliver. This chapter asks the question directly: what horizontal load can one of the
# Anchor's helical augers carry before its head moves one inch, and what working value per
# auger follows for a {glue:text}`n_group_rows` × {glue:text}`n_group_cols` cluster? We answer it with a laterally loaded pile model of the
# kind geotechnical designers use — a steel shaft on nonlinear soil springs — and compare the
# result with the paper's verification study S7.

# %% tags=["parameters", "remove-cell"]
# Study knobs (papermill): set-up overrides (fields of ctlib.verification.s7_pile.Config, e.g.
# {"embedment_m": 2.5}); the paper checks run only without them.
overrides = {}
check_reference = True

# %% tags=["hide-input"]
import pandas as pd

from ctlib import plotting
from ctlib.audit import pile as audit_pile
from ctlib.book import report
from ctlib.figures import pile as pile_figures
from ctlib.verification import s7_pile

plotting.apply_style()
pd.set_option("display.max_colwidth", None)
result = s7_pile.run(s7_pile.Config(**overrides))
summary = result.summary()
check_reference = check_reference and not overrides
report.glue_many({**summary, **audit_pile.paper_numbers(summary)})

# %% [markdown]
# ## The model
#
# One auger is treated as a slender steel tube, {glue:text}`diameter_mm:.1f` mm across with a
# {glue:text}`wall_mm:.2f` mm wall (bending stiffness $EI$ = {glue:text}`ei_kn_m2:.1f` kN m²),
# pushed {glue:text}`embedment_m:.1f` m into the ground and loaded horizontally at the surface
# by its share of the cable pull $H$. The soil is a row of independent springs along the
# shaft (a Winkler foundation), so the deflection $y(z)$ at depth $z$ obeys the beam equation
#
# $$EI\,\frac{d^4y}{dz^4} + p(y, z) = 0 ,$$
#
# where $p$ is the soil reaction per metre of shaft. The springs follow the static sand
# curves of API RP 2A (after Reese and co-workers, with Murchison and O'Neill's hyperbolic
# tangent form):
#
# $$
# \begin{aligned}
# p &= A\,p_u \tanh\!\left(\frac{k\,z\,y}{A\,p_u}\right),\\
# A &= \max\!\left(3 - 0.8\,\frac{z}{D},\ 0.9\right),\\
# p_u &= \min\big[(C_1 z + C_2 D)\,\gamma' z,\; C_3 D\,\gamma' z\big].
# \end{aligned}
# $$
#
# Near the surface a wedge of sand is pushed up and out ($C_1$, $C_2$); deeper down the sand
# flows round the shaft ($C_3$, which is {glue:text}`c3_loose_ratio:.0f` at {glue:text}`phi_loose_deg:.0f`° and
# {glue:text}`c3_md_ratio:.0f` at {glue:text}`phi_md_deg:.0f`°). The initial slope $kz$ grows linearly with depth, the
# asymptote $A p_u$ caps what the sand can give, and the tanh joins the two smoothly.
#
# At the head the bending moment is zero (*free head*, the auger may rotate) or the rotation
# is zero (*fixed head*, as if the Anchor frame clamped it), and the shear equals $H$; at the toe
# moment and shear vanish. The equation is discretised with central differences on
# {glue:text}`n_elements` elements ({glue:text}`h_mm:.0f` mm apart, two fictitious nodes at each
# end for the boundary conditions) and solved by Newton's method with the exact spring tangent
# $kz\,\mathrm{sech}^2(\cdot)$. Rather than searching for the load that produces a given head
# deflection, the solver prescribes the deflection and treats $H$ as one more unknown, which
# returns the serviceability capacity — the load at the IBC 2021 limit of
# {glue:text}`limit_mm:.1f` mm (one inch) — in one solve.
#
# A {glue:text}`n_group_rows` × {glue:text}`n_group_cols` cluster does not carry nine times one pile: the trailing rows stand in soil already
# loaded by the leading ones. The usual design allowance scales the springs of each row by a
# p-multiplier, here {glue:text}`fm_lead_ratio:.1f`, {glue:text}`fm_mid_ratio:.1f` and {glue:text}`trailing_fm_ratio:.1f` for the leading, middle and trailing rows at three
# diameters spacing. Their mean, {glue:text}`eta_g_frac:.2f`, is the group efficiency, and the
# working capacity per auger is
#
# $$c = \frac{\eta_g\,H_{25.4}}{SF}, \qquad SF = 1.5 .$$
#
# The sand constants are ours (the paper does not give them): two sands below the water
# table, the wet-season case an Anchor left in the field all season must survive. The
# friction angles sit at the loose and medium-dense ends of the API sand range and the moduli
# $k$ are the API values below the water table for those angles; `data/pile_soils.csv`
# records the basis of each number.

# %% tags=["hide-input"]
report.format_table(
    s7_pile.soil_frame(),
    {"φ′ [°]": "{:.0f}", "γ′ [kN/m³]": "{:.1f}", "k [MN/m³]": "{:.1f}"},
)

# %% [markdown]
# ## Checking the solver against a closed form
#
# With linear springs of constant modulus $k_h$ the same equation has Hetényi's solution for a
# long beam: $y_0 = 2H\beta/k_h = H/(2\beta^3 EI)$ for a free head and $H\beta/k_h$ for a
# fixed one, with $\beta = (k_h/4EI)^{1/4}$. Running the finite-difference solver with linear
# springs ($k_h$ = {glue:text}`het_kh_mn_per_m2:.1f` MN/m², $\beta$ = {glue:text}`het_beta_per_m:.2f` m⁻¹) on a pile
# {glue:text}`het_length_m:.1f` m long (12/$\beta$, long enough to count as infinite) reproduces
# the closed form to {glue:text}`het_free_err_pct:.4f` % (free head) and
# {glue:text}`het_fixed_err_pct:.4f` % (fixed head). On the real {glue:text}`embedment_m:.0f` m auger, refining the mesh
# fourfold changes the loose-sand capacity by {glue:text}`mesh_change_pct:.3f` %.

# %% tags=["hide-input"]
report.format_table(
    result.hetenyi_frame(),
    {"finite differences [mm]": "{:.5f}", "Hetényi [mm]": "{:.5f}", "error [%]": "{:.4f}"},
)

# %% [markdown]
# ## Results
#
# The figure collects the study. Panel (a) shows the springs: in the loose sand they are
# softer and saturate sooner. Panel (b) pushes the auger head sideways; where each curve
# crosses the one-inch line is its serviceability capacity. A free head in loose sand holds
# **{glue:text}`h_loose_free_kn:.2f` kN**, in medium-dense sand
# {glue:text}`h_md_free_kn:.2f` kN; clamping the head raises these to
# {glue:text}`h_loose_fixed_kn:.1f` and **{glue:text}`h_md_fixed_kn:.1f` kN**
# ({glue:text}`fixed_gain_loose_ratio:.1f` and {glue:text}`fixed_gain_md_ratio:.1f` times). Panel (c)
# turns the free-head capacities into the working value per auger, and panel (d) counts
# augers.

# %% tags=["hide-input"] mystnb={"figure": {"caption": "The auger as a pile on nonlinear sand springs. (a) API sand p–y curves at three depths in loose (orange) and medium-dense (blue) sand. (b) Head load against head deflection for both sands, free head (solid) and fixed head (dashed); dots mark the capacity at the 25.4 mm limit. (c) The derived working capacity per auger (free head, group efficiency 0.5, safety factor 1.5) against the two literature references of the physics chapter; it lies between them, close to the 2 kN nominal. (d) Augers needed against the load the Anchor must hold, for the three per-auger capacities; the star is the co-designed P90 draft, the grey line the nine installed augers.", "name": "fig-anchor-py-f28"}}
fig = pile_figures.capacity_panels(result)

# %% [markdown]
# The table gives all four single-pile capacities with the two group efficiencies. The mean
# p-multiplier {glue:text}`eta_g_frac:.2f` is what the working value uses. Solving each row of the
# cluster with its multiplier instead gives {glue:text}`eta_nl_min_frac:.2f`–{glue:text}`eta_nl_max_frac:.2f`:
# a trailing-row auger with springs scaled by {glue:text}`trailing_fm_ratio:.1f` still keeps
# {glue:text}`trailing_keep_pct:.0f` % of the single-pile capacity, because a weakened pile
# deflects further and mobilises deeper soil. We keep the simple mean; it is the more
# cautious of the two.

# %% tags=["hide-input"]
report.format_table(
    result.frame(),
    {
        "H at 25.4 mm [kN]": "{:.2f}",
        "η_g (rows)": "{:.2f}",
        "η_g (nonlinear)": "{:.2f}",
        "working per auger [kN]": "{:.2f}",
        "peak bending stress [MPa]": "{:.0f}",
    },
)

# %% [markdown]
# ## What it means
#
# The working value we carry forward uses the **free head**: the Anchor frame ties the auger
# tops together but cannot be counted on to stop them rotating, so the fixed-head numbers are
# an upper figure, not a design basis (spec decision D-20). That gives
# **{glue:text}`derived_loose_kn:.2f` kN per auger in loose sand and
# {glue:text}`derived_md_kn:.2f` kN in medium-dense sand**. The fixed-head figures,
# {glue:text}`fixed_working_loose_kn:.1f` and {glue:text}`fixed_working_md_kn:.1f` kN, would
# also ask a lot of the shaft: the elastic model does not check its strength, and at the
# fixed-head capacity the clamped head carries a bending stress of
# {glue:text}`stress_fixed_loose_mpa:.0f`–{glue:text}`stress_fixed_md_mpa:.0f` MPa, against
# {glue:text}`stress_free_loose_mpa:.0f`–{glue:text}`stress_free_md_mpa:.0f` MPa for the free
# head, whose largest moment lies {glue:text}`free_moment_depth_m:.1f` m down (loose sand).
#
# The derived range sits close to the {glue:text}`magnum_kn:.0f` kN the physics chapter took as nominal and
# {glue:text}`derived_over_khand_ratio:.1f` times above the {glue:text}`khand_n:.0f` N worst case, which now reads as what
# it is: a pessimistic floor from small-scale tests, not an equal alternative. At the
# co-designed P90 draft of {glue:text}`p90_kn:.1f` kN the loose-sand value asks for
# {glue:text}`n_augers_p90_derived` augers (the Khand floor asks for {glue:text}`n_augers_p90_khand`,
# the Magnum value for {glue:text}`n_augers_p90_magnum`). The installed
# {glue:text}`n_installed` augers are therefore a {glue:text}`margin_ratio:.0f`-fold margin rather than a
# minimum, which buys redundancy against one auger set in a soft pocket or loosening over a
# season. The extra augers cost steel and a little setup time but no throughput, since they
# are driven once per strip while the carriage is idle.
#
# The model's limits point both ways. Sand below the water table is the weak case; a dry or
# cohesive soil would carry more, and the helix plates, which are not modelled, add some
# resistance. Against that, the cable loads the augers back and forth all season and driving
# them disturbs the sand around the shaft, neither of which the static curves include; and
# the soil constants are chosen, not measured. The working value is a design estimate, to be
# replaced by a field load test of one auger.
#
# ## Comparison with the paper
#
# The paper's pile study (S7) reports {glue:text}`paper_loose_free_kn:.1f` kN for the loose free-head pile and
# {glue:text}`paper_md_fixed_kn:.1f` kN for the
# medium-dense fixed-head pile; ours are {glue:text}`h_loose_free_kn:.2f` and
# {glue:text}`h_md_fixed_kn:.2f` kN ({glue:text}`dev_loose_pct:+.1f` % and
# {glue:text}`dev_md_fixed_pct:+.1f` %). The paper does not give its soil constants;
# ours were chosen within the API ranges so that these two cases land near its values, so
# the agreement confirms a consistent method rather than an independent prediction. Its
# working nominal of {glue:text}`paper_nominal_lo_kn:.1f`–{glue:text}`paper_nominal_hi_kn:.1f` kN we reproduce as {glue:text}`derived_loose_kn:.2f`–{glue:text}`derived_md_kn:.2f` kN,
# but only by taking the *free-head* capacity in both sands: applying the same {glue:text}`eta_g_frac:.1f`/{glue:text}`sf_ratio:.1f` to the
# paper's own {glue:text}`paper_md_fixed_kn:.1f` kN would give {glue:text}`paper_fixed_working_kn:.1f` kN,
# not {glue:text}`paper_nominal_hi_kn:.1f` kN, so the upper end of its band cannot come
# from the fixed-head case it quotes (spec decision D-20). The Hetényi check (paper: within
# {glue:text}`paper_hetenyi_pct:.2f` %) gives {glue:text}`het_free_err_pct:.4f` %, and the auger count at the P90 draft is the
# paper's ≈{glue:text}`n_augers_p90_paper:.0f`. Every claim is listed in the {ref}`audit <ch-audit>`.

# %% tags=["hide-input"]
audit_pile.comparison_frame(summary)

# %% tags=["remove-cell"]
report.headline(result.headline())

# %% tags=["remove-cell"]
# Reference-value checks against the paper (skipped when a study overrides the set-up).
if check_reference:
    from ctlib.audit import assert_reproduced

    assert_reproduced(audit_pile.claim_checks(summary))
