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
# (ch-cable-safety)=
# # Cable safety and durability
#
# The cable is the one part of CableTract that stores a lot of energy in the open field: a
# rope pulled tight across the whole strip. Three questions follow. If it parts, how fast does
# it whip back and how far must people stay away? How long does it last when it bends over the
# drum and the sheave several times a round, and what does replacing it cost the farm each
# year? And can wind set it into vibration? This chapter answers each with a short model
# (`ctlib.verification.s2_cable.model`) applied to the three ropes the physics chapter compares, all of the
# same nominal diameter.

# %% tags=["parameters", "remove-cell"]
# Study knobs (papermill): parameter overrides; paper checks run only without them.
overrides = {}
check_reference = True

# %% tags=["hide-input"]
import pandas as pd

from ctlib import params, plotting
from ctlib.audit import cable_safety as audit_cable_safety
from ctlib.book import report
from ctlib.figures import cable_safety as figures_cs
from ctlib.physics import cables
from ctlib.verification import s2_cable

plotting.apply_style()
pd.set_option("display.max_colwidth", None)
p = params.reference(**overrides)
check_reference = check_reference and not p.overrides()
ropes = cables.cable_table()
result = s2_cable.run(params=p)
report.glue_many(result.summary())
report.glue_many(audit_cable_safety.paper_values(result))

# %% [markdown]
# ## Three small models
#
# **Snap-back.** When a tensioned rope parts, an unloading wave runs from the break at the
# axial wave speed $c_a = \sqrt{EA/m'}$ (for Dyneema {glue:text}`c_axial_dy_m_s:,.0f` m/s). It
# removes the strain $T/EA$, so every piece of rope it passes starts moving at
#
# $$v = c_a\,\frac{T}{EA} = \frac{T}{\sqrt{EA\,m'}} .$$
#
# This is an energy statement too: the strain energy of the span, $T^2L/(2EA)$, equals the
# kinetic energy $\tfrac12 m' L v^2$ of the span moving at $v$ (a test checks it). A rope of
# small mass per metre therefore recoils *faster* at the same stored energy. For the danger
# zone we take the farthest a free end can be thrown, $v^2/g$, but never more than the rope's
# own length: $R = \min(L, v^2/g)$. Velocities are evaluated at each rope's rated working
# load, {glue:text}`wl_frac_pct:.0f` % of its breaking load (decision D-41).
#
# **Bending fatigue.** Each round bends the rope {glue:text}`n_bends_per_round` times over the
# drum and the sheave. A Feyrer-type power law {cite:p}`feyrer2015wireropes` gives the bending cycles to failure,
#
# $$
# \begin{aligned}
# N_b &= N^\ast \left(\frac{D/d}{25}\right)^{2.5} \left(\frac{S^\ast}{S}\right)^{3},\\
# S^\ast &= 0.05\,\text{MBL},\qquad N^\ast = 10^9 ,
# \end{aligned}
# $$
#
# with constants chosen to the right order of magnitude (D-41). At the reference throughput
# the rope sees {glue:text}`rounds_per_yr:,.0f` rounds, i.e. {glue:text}`bends_per_yr:,.0f`
# bends a year.
#
# **Wind.** A cylinder of diameter $d$ sheds vortices at $f_s = \mathrm{St}\,U/d$
# (St = {glue:text}`strouhal_ratio:.1f`); a taut rope has modes at every multiple of
# $f_1 = \sqrt{T/m'}/(2L)$. Ice can turn the round section into one that gallops; Den Hartog's
# criterion puts the onset at
#
# $$U_c = \frac{4\,m_i\,\omega_1\,\zeta}{\rho\,D_i\,|H|}, \qquad H = \frac{dC_L}{d\alpha} + C_D < 0,$$
#
# for {glue:text}`ice_mm:.0f` mm of radial ice ($m_i$ = {glue:text}`iced_mass_kg_per_m:.3f` kg/m),
# damping ratio $\zeta$ = {glue:text}`damping_ratio:.4f` and $H$ = {glue:text}`den_hartog_ratio:.1f`.

# %% [markdown]
# ## Results
#
# At their working loads the synthetic ropes recoil at {glue:text}`v_dy_m_s:.1f` m/s (Dyneema)
# and {glue:text}`v_sp_m_s:.1f` m/s (Spectra), the steel rope at {glue:text}`v_st_m_s:.2f` m/s.
# Dyneema at {glue:text}`wl_dy_kn:.1f` kN stores {glue:text}`e_dy_j:,.0f` J over the span,
# steel at {glue:text}`wl_st_kn:.2f` kN {glue:text}`e_st_j:,.0f` J. Both exceed the
# {glue:text}`injury_j:.0f` J we take as an injury threshold, which the design rope already
# reaches at {glue:text}`injury_t_dy_kn:.1f` kN. The thrown end of a synthetic rope can reach
# the whole {glue:text}`r_dy_m:.0f` m span; the heavy steel rope's end only
# {glue:text}`r_st_m:.1f` m. A higher breaking load does not make the fibre rope safer to stand
# next to: people must stay out of the whole span while the cable is under tension.

# %% tags=["hide-input"]
report.format_table(
    result.frame().rename(index=ropes["label"]),
    {
        "working_load_n": "{:,.0f}",
        "velocity_m_s": "{:.2f}",
        "energy_j": "{:,.0f}",
        "radius_m": "{:.1f}",
        "wave_speed_m_s": "{:,.0f}",
        "injury_tension_n": "{:,.0f}",
    },
).rename(
    columns={
        "working_load_n": "working load [N]",
        "velocity_m_s": "recoil v [m/s]",
        "energy_j": "stored energy [J]",
        "radius_m": "exclusion R [m]",
        "wave_speed_m_s": "axial wave speed [m/s]",
        "injury_tension_n": f"T at {s2_cable.model.INJURY_THRESHOLD_J:.0f} J [N]",
    }
)

# %% [markdown]
# The transverse wave equation behind the modal estimates is checked numerically: an explicit
# central-difference solver on {glue:text}`n_wave_cells:,.0f` cells times a Gaussian pulse over
# {glue:text}`wave_dist_m:.0f` m at the reference draft of {glue:text}`draft_n:,.0f` N. It measures
# {glue:text}`wave_meas_m_s:.2f` m/s against $\sqrt{T/\mu}$ = {glue:text}`wave_c_m_s:.2f` m/s, an
# error of {glue:text}`wave_err_pct:.3f` %, the scheme's dispersion (it vanishes at Courant number
# one and falls fourfold when the grid is halved).
#
# Bending fatigue is no concern. At {glue:text}`fat_load_kn:.0f` kN, the top of the operating
# band and {glue:text}`fat_load_pct:.0f` % of the Dyneema breaking load, and the design
# sheave ratio $D/d$ = {glue:text}`design_sheave_ratio:.0f`, the law gives {glue:text}`life_dy_yr:,.0f` years for Dyneema and
# {glue:text}`life_st_yr:,.0f` for the weaker steel rope. Sunlight and abrasion end the rope's
# life first, after about {glue:text}`uv_yr:.0f` years. Fatigue would take over only on a
# sheave below $D/d$ = {glue:text}`fatigue_ratio_dy:.1f` (Dyneema) or
# {glue:text}`fatigue_ratio_st:.1f` (steel), far smaller than any practical one.

# %% tags=["hide-input"] mystnb={"figure": {"caption": "Cable safety and durability (S2). (a) Recoil velocity (solid, left axis) and exclusion radius (dashed, right axis) against tension for the three ropes; stars mark each rope at its rated working load and ticks on the x axis the tension at which the span stores 80 J. (b) Bending-fatigue life against sheave ratio at 3 kN on a log scale; the grey line is the 8-year UV/abrasion replacement, so everything above it is limited by the sun, not by bending. (c) Galloping onset band of the iced design rope over 1.5-4 kN (shaded) against the monthly mean wind of every bundled site: every month of every site is above the band.", "name": "fig-cable-safety-f25"}}
fig = figures_cs.safety_panels(result)

# %% [markdown]
# ## What replacing the rope costs
#
# The replacement line is the economics chapter's: {glue:text}`cost_dy_eur_per_yr:.0f` EUR a year for
# Dyneema and {glue:text}`cost_st_eur_per_yr:.0f` EUR for steel, every {glue:text}`uv_yr:.0f` years, which
# amounts to {glue:text}`eur_per_m_dy:.0f` and {glue:text}`eur_per_m_st:.0f` EUR per metre of a
# {glue:text}`set_m:.0f` m rope. Added to the reference cash flow it lowers the
# {glue:text}`horizon_yr:.0f`-year NPV from {glue:text}`npv_ref_eur:,.0f` EUR to
# {glue:text}`npv_dy_eur:,.0f` EUR with the design rope (payback {glue:text}`pb_dy_yr:.2f` yr) and
# {glue:text}`npv_st_eur:,.0f` EUR with steel ({glue:text}`pb_st_yr:.2f` yr). Manufacturing the
# replacement ropes emits {glue:text}`co2_dy_kg_per_yr:.2f` kg CO2e a year for Dyneema and {glue:text}`co2_st_kg_per_yr:.1f` kg for
# steel, a small item next to the rest of the machine's footprint.

# %% tags=["hide-input"]
report.format_table(
    result.replacement.rename(index=ropes["label"])[
        [
            "eur_per_yr",
            "uv_interval_yr",
            "fatigue_life_yr",
            "governing",
            "eur_per_m",
            "kg_co2e_per_yr",
        ]
    ],
    {
        "eur_per_yr": "{:.0f}",
        "uv_interval_yr": "{:.0f}",
        "fatigue_life_yr": "{:,.0f}",
        "eur_per_m": "{:.0f}",
        "kg_co2e_per_yr": "{:.2f}",
    },
).rename(
    columns={
        "eur_per_yr": "cost [EUR/yr]",
        "uv_interval_yr": "UV/abrasion [yr]",
        "fatigue_life_yr": "fatigue life [yr]",
        "governing": "governs",
        "eur_per_m": "implied price [EUR/m]",
        "kg_co2e_per_yr": "CO2e [kg/yr]",
    }
)

# %% [markdown]
# ## Wind
#
# The iced rope starts to gallop between {glue:text}`gal_lo_m_s:.2f` and {glue:text}`gal_hi_m_s:.2f`
# m/s over {glue:text}`gal_t_lo_kn:.1f`-{glue:text}`gal_t_hi_kn:.0f` kN of tension, while the {glue:text}`n_site_months` monthly mean winds of the
# site library run from {glue:text}`wind_min_m_s:.1f` to {glue:text}`wind_max_m_s:.1f` m/s. An iced
# cable would gallop at every site in every month, so it must be slackened when ice forms;
# the machine works the growing season, when that rarely happens. Vortex shedding at the same
# winds lands on modes {glue:text}`viv_lo_ratio:.0f` to {glue:text}`viv_hi_ratio:.0f` of a spectrum spaced
# {glue:text}`f1_hz:.2f` Hz apart, so some mode can always lock in: a deployed cable needs
# vibration dampers.
#
# ## What it means
#
# The rope is a safety item, not a wear item. Fatigue and wind are handled by ordinary
# measures (a sheave of at least the design ratio, dampers, slack cable in icing weather); the snap-back
# hazard is not, and asks for an exclusion zone over the full span whenever the cable is
# tensioned. The replacement line is not negligible for the farm: the design rope takes
# {glue:text}`npv_drop_dy_pct:.0f` % off the NPV, which nevertheless stays positive, with the
# capital back after {glue:text}`pb_dy_yr:.2f` years.
#
# ## Comparison with the paper
#
# Every claim of the paper's S2 section is checked below (and in the
# {ref}`audit <ch-audit>`). The recoil
# velocities come out at the rated working loads of decision D-41. Our galloping band is
# narrower than the paper's at its lower end because we evaluate it over
# {glue:text}`gal_t_lo_kn:.1f`-{glue:text}`gal_t_hi_kn:.0f` kN; the paper's lower bound of
# {glue:text}`paper_gal_lo_m_s:.1f` m/s corresponds to a slacker rope, about
# {glue:text}`t_paper_lo_kn:.2f` kN with our constants. Our finite-difference error depends on
# the pulse width, which the paper does not give; with {glue:text}`n_cells_per_width:.0f` grid
# cells per width it lands near their {glue:text}`paper_wave_err_pct:.2f` %.

# %% tags=["hide-input"]
claims = audit_cable_safety.claim_checks(result)
audit_cable_safety.claim_table(claims)

# %% tags=["remove-cell"]
report.headline(result.headline())

# %% tags=["remove-cell"]
# Reference-value checks against the paper (skipped when a study overrides parameters).
if check_reference:
    from ctlib.audit import assert_reproduced

    assert_reproduced(claims)
