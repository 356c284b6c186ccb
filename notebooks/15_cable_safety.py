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

# %% tags=["parameters"]
# Study knobs (papermill): parameter overrides; paper checks run only without them.
overrides = {}
check_reference = True

# %% tags=["hide-input"]
import numpy as np
import pandas as pd

from ctlib import audit, economics, params, plotting
from ctlib.audit import cable_safety as audit_cable_safety
from ctlib.book import report
from ctlib.physics import cables, catenary
from ctlib.verification.s2_cable import model as cs

plotting.apply_style()
pd.set_option("display.max_colwidth", None)
p = params.reference(**overrides)
check_reference = check_reference and not p.overrides()
span_m = float(p.span_m)
design = cables.cable(cables.DESIGN_CABLE)
steel_id = "steel_6x19_iwrc_8mm"
steel = cables.cable(steel_id)
ropes = cables.cable_table()
# rope id -> colour key of the book (the physics chapter uses the same three)
rope_colors = {
    "steel_6x19_iwrc_8mm": plotting.COLORS["steel"],
    "dyneema_sk78_8mm_12strand": plotting.COLORS["dyneema"],
    "uhmwpe_spectra_8mm": plotting.COLORS["spectra"],
}

snap = cs.snap_back_table(span_m)
wave = cs.wave_check(float(p.draft_n))
bends = cs.bends_per_year(p)
repl = cs.replacement_table(p=p)
npv_dy = cs.npv_with_cable_line("dyneema")
npv_st = cs.npv_with_cable_line("steel")
npv_ref = float(economics.npv_replacement_eur(p))
gal_lo, gal_hi = cs.galloping_band()
paper_gal_lo = audit.ledger_number("s2_galloping")  # paper sec:v-s2, lower end of its band [m/s]
winds = cs.site_month_winds()
viv = np.asarray(cs.viv_modes(winds["wind_m_s"].to_numpy(), float(p.draft_n), span_m=span_m))
f1_hz = float(catenary.taut_string_frequency_hz(float(p.draft_n), design.mass_kg_per_m, span_m))
life_dy = float(repl.loc[design.id, "fatigue_life_yr"])
life_st = float(repl.loc[steel_id, "fatigue_life_yr"])
report.glue_many(
    {
        "span_m": span_m,
        "v_dy": snap.loc[design.id, "velocity_m_s"],
        "v_st": snap.loc[steel_id, "velocity_m_s"],
        "v_sp": snap.loc["uhmwpe_spectra_8mm", "velocity_m_s"],
        "wl_dy_kn": snap.loc[design.id, "working_load_n"] / 1e3,
        "wl_st_kn": snap.loc[steel_id, "working_load_n"] / 1e3,
        "e_dy": snap.loc[design.id, "energy_j"],
        "e_st": snap.loc[steel_id, "energy_j"],
        "r_dy": snap.loc[design.id, "radius_m"],
        "r_st": snap.loc[steel_id, "radius_m"],
        "c_axial_dy": snap.loc[design.id, "wave_speed_m_s"],
        "injury_j": cs.INJURY_THRESHOLD_J,
        "injury_t_dy_kn": snap.loc[design.id, "injury_tension_n"] / 1e3,
        "draft_n": p.draft_n,
        "wave_c": wave.analytic_m_s,
        "wave_meas": wave.measured_m_s,
        "wave_err": wave.error_pct,
        "wave_cells": wave.n_cells,
        "wave_steps": wave.n_steps,
        "bends_per_yr": bends,
        "rounds_per_yr": bends / cs.BENDS_PER_ROUND,
        "bends_per_round": cs.BENDS_PER_ROUND,
        "fat_load_kn": cs.FATIGUE_LOAD_N / 1e3,
        "fat_load_pct": 100 * cs.FATIGUE_LOAD_N / design.mbl_n,
        "draft_pct": 100 * float(p.draft_n) / design.mbl_n,
        "life_dy": life_dy,
        "life_st": life_st,
        "uv_yr": repl.loc[design.id, "uv_interval_yr"],
        "cost_dy": repl.loc[design.id, "eur_per_yr"],
        "cost_st": repl.loc[steel_id, "eur_per_yr"],
        "eur_m_dy": repl.loc[design.id, "eur_per_m"],
        "eur_m_st": repl.loc[steel_id, "eur_per_m"],
        "set_m": cs.REPLACEMENT_SET_LENGTH_M,
        "co2_dy": repl.loc[design.id, "kg_co2e_per_yr"],
        "co2_st": repl.loc[steel_id, "kg_co2e_per_yr"],
        "npv_dy": npv_dy["npv_eur"],
        "npv_ref": npv_ref,
        "npv_drop_dy_pct": 100 * (1 - npv_dy["npv_eur"] / npv_ref),
        "ratio_fatigue_dy": cs.sheave_ratio_for_life(
            repl.loc[design.id, "uv_interval_yr"], cs.FATIGUE_LOAD_N, design.mbl_n, bends
        ),
        "ratio_fatigue_st": cs.sheave_ratio_for_life(
            repl.loc[steel_id, "uv_interval_yr"], cs.FATIGUE_LOAD_N, steel.mbl_n, bends
        ),
        "npv_st": npv_st["npv_eur"],
        "pb_dy": npv_dy["payback_yr"],
        "pb_st": npv_st["payback_yr"],
        "gal_lo": gal_lo,
        "gal_hi": gal_hi,
        "ice_mm": cs.ICE_THICKNESS_M * 1e3,
        "iced_mass": cs.iced_mass_kg_per_m(),
        "zeta": cs.STRUCTURAL_DAMPING,
        "wind_min": winds["wind_m_s"].min(),
        "wind_max": winds["wind_m_s"].max(),
        "n_site_months": len(winds),
        "f1_hz": f1_hz,
        "viv_lo": viv.min(),
        "viv_hi": viv.max(),
        "strouhal": cs.STROUHAL,
        "wl_frac_pct": 100 * design.rated_working_load_n / design.mbl_n,
        "den_hartog": cs.DEN_HARTOG_COEFF,
        "wave_dist": wave.distance_m,
        "cells_per_width": wave.pulse_width_m / wave.dx_m,
        "design_ratio": cs.FATIGUE_DESIGN_RATIO,
        "horizon_yr": p.horizon_yr,
        "gal_t_lo": cs.GALLOPING_TENSIONS_N[0] / 1e3,
        "gal_t_hi": cs.GALLOPING_TENSIONS_N[1] / 1e3,
        "paper_gal_lo": paper_gal_lo,
        "paper_wave_err": audit.ledger_number("s2_wave_check"),
        # U_c grows as sqrt(T): the tension at which our band would reach the paper's bound
        "t_paper_lo_kn": cs.GALLOPING_TENSIONS_N[0] * (paper_gal_lo / gal_lo) ** 2 / 1e3,
    }
)

# %% [markdown]
# ## Three small models
#
# **Snap-back.** When a tensioned rope parts, an unloading wave runs from the break at the
# axial wave speed $c_a = \sqrt{EA/m'}$ (for Dyneema {glue:text}`c_axial_dy:,.0f` m/s). It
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
# **Bending fatigue.** Each round bends the rope {glue:text}`bends_per_round` times over the
# drum and the sheave. A Feyrer-type power law gives the bending cycles to failure,
#
# $$N_b = N^\ast \left(\frac{D/d}{25}\right)^{2.5} \left(\frac{S^\ast}{S}\right)^{3}, \qquad
# S^\ast = 0.05\,\text{MBL},\; N^\ast = 10^9 ,$$
#
# with constants chosen to the right order of magnitude (D-41). At the reference throughput
# the rope sees {glue:text}`rounds_per_yr:,.0f` rounds, i.e. {glue:text}`bends_per_yr:,.0f`
# bends a year.
#
# **Wind.** A cylinder of diameter $d$ sheds vortices at $f_s = \mathrm{St}\,U/d$
# (St = {glue:text}`strouhal:.1f`); a taut rope has modes at every multiple of
# $f_1 = \sqrt{T/m'}/(2L)$. Ice can turn the round section into one that gallops; Den Hartog's
# criterion puts the onset at
#
# $$U_c = \frac{4\,m_i\,\omega_1\,\zeta}{\rho\,D_i\,|H|}, \qquad H = \frac{dC_L}{d\alpha} + C_D < 0,$$
#
# for {glue:text}`ice_mm:.0f` mm of radial ice ($m_i$ = {glue:text}`iced_mass:.3f` kg/m),
# damping ratio $\zeta$ = {glue:text}`zeta:.4f` and $H$ = {glue:text}`den_hartog:.1f`.

# %% [markdown]
# ## Results
#
# At their working loads the synthetic ropes recoil at {glue:text}`v_dy:.1f` m/s (Dyneema)
# and {glue:text}`v_sp:.1f` m/s (Spectra), the steel rope at {glue:text}`v_st:.2f` m/s.
# Dyneema at {glue:text}`wl_dy_kn:.1f` kN stores {glue:text}`e_dy:,.0f` J over the span,
# steel at {glue:text}`wl_st_kn:.2f` kN {glue:text}`e_st:,.0f` J. Both exceed the
# {glue:text}`injury_j:.0f` J we take as an injury threshold, which the design rope already
# reaches at {glue:text}`injury_t_dy_kn:.1f` kN. The thrown end of a synthetic rope can reach
# the whole {glue:text}`r_dy:.0f` m span; the heavy steel rope's end only
# {glue:text}`r_st:.1f` m. A higher breaking load does not make the fibre rope safer to stand
# next to: people must stay out of the whole span while the cable is under tension.

# %% tags=["hide-input"]
report.format_table(
    snap.rename(index=ropes["label"]),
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
        "injury_tension_n": f"T at {cs.INJURY_THRESHOLD_J:.0f} J [N]",
    }
)

# %% [markdown]
# The transverse wave equation behind the modal estimates is checked numerically: an explicit
# central-difference solver on {glue:text}`wave_cells:,.0f` cells times a Gaussian pulse over
# {glue:text}`wave_dist:.0f` m at the reference draft of {glue:text}`draft_n:,.0f` N. It measures
# {glue:text}`wave_meas:.2f` m/s against $\sqrt{T/\mu}$ = {glue:text}`wave_c:.2f` m/s, an
# error of {glue:text}`wave_err:.3f` %, the scheme's dispersion (it vanishes at Courant number
# one and falls fourfold when the grid is halved).
#
# Bending fatigue is no concern. At {glue:text}`fat_load_kn:.0f` kN, the top of the operating
# band and {glue:text}`fat_load_pct:.0f` % of the Dyneema breaking load, and the design
# sheave ratio $D/d$ = {glue:text}`design_ratio:.0f`, the law gives {glue:text}`life_dy:,.0f` years for Dyneema and
# {glue:text}`life_st:,.0f` for the weaker steel rope. Sunlight and abrasion end the rope's
# life first, after about {glue:text}`uv_yr:.0f` years. Fatigue would take over only on a
# sheave below $D/d$ = {glue:text}`ratio_fatigue_dy:.1f` (Dyneema) or
# {glue:text}`ratio_fatigue_st:.1f` (steel), far smaller than any practical one.

# %% tags=["hide-input"] mystnb={"figure": {"caption": "Cable safety and durability (S2). (a) Recoil velocity (solid, left axis) and exclusion radius (dashed, right axis) against tension for the three ropes; stars mark each rope at its rated working load and ticks on the x axis the tension at which the span stores 80 J. (b) Bending-fatigue life against sheave ratio at 3 kN on a log scale; the grey line is the 8-year UV/abrasion replacement, so everything above it is limited by the sun, not by bending. (c) Galloping onset band of the iced design rope over 1.5-4 kN (shaded) against the monthly mean wind of every bundled site: every month of every site is above the band.", "name": "fig-cable-safety-f25"}}
tension_n = np.linspace(500.0, 15000.0, 120)
curves = cs.snap_back_curves(tension_n, span_m)
fig, (ax_a, ax_b, ax_c) = plotting.figure("row", 1, 3)
ax_r = ax_a.twinx()
for rid, g in curves.groupby("cable_id", sort=False):
    col = rope_colors[rid]
    lab = ropes.loc[rid, "label"]
    ax_a.plot(g["tension_n"] / 1e3, g["velocity_m_s"], color=col, label=lab)
    ax_r.plot(g["tension_n"] / 1e3, g["radius_m"], color=col, ls="--", lw=1.1)
    ax_a.plot(
        snap.loc[rid, "working_load_n"] / 1e3,
        snap.loc[rid, "velocity_m_s"],
        marker="*",
        ms=12,
        color=col,
        mec="white",
        ls="none",
    )
    ax_a.axvline(snap.loc[rid, "injury_tension_n"] / 1e3, ymax=0.08, color=col, lw=2.2)
ax_r.set_ylabel("Exclusion radius R [m] (dashed)")
ax_r.set_ylim(0, 1.1 * span_m)
ax_r.grid(False)
plotting.label(ax_a, "Tension T [kN]", "Recoil velocity v [m/s] (solid)", "(a) snap-back")
ax_a.set_ylim(bottom=0)
ax_a.legend(loc="upper left")

ratio = np.linspace(10.0, 40.0, 121)
life_grid = cs.fatigue_life_yr(
    ratio[None, :], cs.FATIGUE_LOAD_N, ropes["mbl_n"].to_numpy()[:, None], bends
)
for rid, life in zip(ropes.index, life_grid, strict=True):
    ax_b.semilogy(ratio, life, color=rope_colors[rid], label=ropes.loc[rid, "label"])
ax_b.axhline(float(repl.loc[design.id, "uv_interval_yr"]), color=plotting.COLORS["limit"], lw=1.4)
ax_b.annotate("UV/abrasion replacement", (10.5, 10.5), fontsize=8.5, color=plotting.COLORS["limit"])
plotting.mark_reference(ax_b, cs.FATIGUE_DESIGN_RATIO, life_dy, "design D/d")
plotting.label(ax_b, "Sheave ratio D/d [-]", "Bending-fatigue life [yr]", "(b) fatigue at 3 kN")
ax_b.legend(loc="center right")

ax_c.axhspan(gal_lo, gal_hi, color=plotting.COLORS["limit"], alpha=0.3, lw=0)
ax_c.annotate("iced galloping onset", (1.2, gal_hi + 0.08), fontsize=8.5)
for sid, g in winds.groupby("site_id", sort=False):
    ax_c.plot(
        g["month"],
        g["wind_m_s"],
        marker="o",
        ms=3.5,
        color=plotting.SITE_COLORS.get(sid, "k"),
        label=sid,
    )
ax_c.set_xticks(range(1, 13))
ax_c.set_ylim(0, 7.0)
plotting.label(ax_c, "Month", "Mean wind speed [m/s]", "(c) galloping vs site winds")
_ = ax_c.legend(fontsize=7.5, ncol=3, loc="upper center")

# %% [markdown]
# ## What replacing the rope costs
#
# The replacement line is the economics chapter's: {glue:text}`cost_dy:.0f` EUR a year for
# Dyneema and {glue:text}`cost_st:.0f` EUR for steel, every {glue:text}`uv_yr:.0f` years, which
# amounts to {glue:text}`eur_m_dy:.0f` and {glue:text}`eur_m_st:.0f` EUR per metre of a
# {glue:text}`set_m:.0f` m rope. Added to the reference cash flow it lowers the
# {glue:text}`horizon_yr:.0f`-year NPV from {glue:text}`npv_ref:,.0f` EUR to
# {glue:text}`npv_dy:,.0f` EUR with the design rope (payback {glue:text}`pb_dy:.2f` yr) and
# {glue:text}`npv_st:,.0f` EUR with steel ({glue:text}`pb_st:.2f` yr). Manufacturing the
# replacement ropes emits {glue:text}`co2_dy:.2f` kg CO2e a year for Dyneema and {glue:text}`co2_st:.1f` kg for
# steel, a small item next to the rest of the machine's footprint.

# %% tags=["hide-input"]
report.format_table(
    repl.rename(index=ropes["label"])[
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
# The iced rope starts to gallop between {glue:text}`gal_lo:.2f` and {glue:text}`gal_hi:.2f`
# m/s over {glue:text}`gal_t_lo:.1f`-{glue:text}`gal_t_hi:.0f` kN of tension, while the {glue:text}`n_site_months` monthly mean winds of the
# site library run from {glue:text}`wind_min:.1f` to {glue:text}`wind_max:.1f` m/s. An iced
# cable would gallop at every site in every month, so it must be slackened when ice forms;
# the machine works the growing season, when that rarely happens. Vortex shedding at the same
# winds lands on modes {glue:text}`viv_lo:.0f` to {glue:text}`viv_hi:.0f` of a spectrum spaced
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
# capital back after {glue:text}`pb_dy:.2f` years.
#
# ## Comparison with the paper
#
# Every claim of the paper's S2 section is checked below (and in the
# {ref}`audit <ch-audit>`). The recoil
# velocities come out at the rated working loads of decision D-41. Our galloping band is
# narrower than the paper's at its lower end because we evaluate it over
# {glue:text}`gal_t_lo:.1f`-{glue:text}`gal_t_hi:.0f` kN; the paper's lower bound of
# {glue:text}`paper_gal_lo:.1f` m/s corresponds to a slacker rope, about
# {glue:text}`t_paper_lo_kn:.2f` kN with our constants. Our finite-difference error depends on
# the pulse width, which the paper does not give; with {glue:text}`cells_per_width:.0f` grid
# cells per width it lands near their {glue:text}`paper_wave_err:.2f` %.

# %% tags=["hide-input"]
claims = audit_cable_safety.claim_checks()
pd.DataFrame(
    {
        "ours": ["" if c.ours is None else f"{c.ours:.4g}" for c in claims],
        "paper": ["" if c.paper is None else f"{c.paper:.4g}" for c in claims],
        "status": [c.status for c in claims],
        "note": [c.note for c in claims],
    },
    index=pd.Index([c.claim_id for c in claims], name="claim"),
)

# %% tags=["hide-input"]
report.headline(
    {
        "snap_back_dyneema_m_s": snap.loc[design.id, "velocity_m_s"],
        "snap_back_steel_m_s": snap.loc[steel_id, "velocity_m_s"],
        "exclusion_radius_dyneema_m": snap.loc[design.id, "radius_m"],
        "exclusion_radius_steel_m": snap.loc[steel_id, "radius_m"],
        "stored_energy_dyneema_j": snap.loc[design.id, "energy_j"],
        "wave_error_pct": wave.error_pct,
        "fatigue_life_dyneema_yr": life_dy,
        "bends_per_yr": bends,
        "npv_with_dyneema_line_eur": npv_dy["npv_eur"],
        "cable_co2_steel_kg_per_yr": repl.loc[steel_id, "kg_co2e_per_yr"],
        "galloping_onset_low_m_s": gal_lo,
        "galloping_onset_high_m_s": gal_hi,
    }
)

# %% tags=["remove-cell"]
# Reference-value checks against the paper (skipped when a study overrides parameters).
if check_reference:
    from ctlib.audit import assert_reproduced

    assert_reproduced(claims)
