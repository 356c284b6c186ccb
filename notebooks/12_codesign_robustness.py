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
# (ch-codesign-robustness)=
# # Co-design robustness: what if the draft reduction falls short?
#
# Everything the screening model says about CableTract is computed at one reference draft,
# the median pull of the co-designed implement library. That library is itself a model
# result: the implements have not been built, and the paper's claim that they pull far less
# than conventional tools is untested in the field. This chapter asks the obvious
# follow-up question. If the real implements pull more than planned, which conclusions of the
# study still hold, and which ones move?
#
# The check is done by brute force rather than by argument: the reference draft is raised step
# by step up to the conventional level and every step is fed to the same functions that produce
# the headline numbers (verification study S4 of the paper).

# %% tags=["parameters"]
# Study knobs (papermill): parameter overrides; paper checks run only without them.
overrides = {}
check_reference = True

# %% tags=["hide-input"]
import numpy as np
import pandas as pd

from ctlib import economics, plotting
from ctlib import params as params_mod
from ctlib.audit import codesign_robustness as audit_s4
from ctlib.audit import ledger_number
from ctlib.book import report
from ctlib.physics import anchor, drafts
from ctlib.verification.s4_codesign import model as cr

plotting.apply_style()
pd.set_option("display.max_colwidth", None)
p = params_mod.reference(**overrides)
check_reference = check_reference and not p.overrides()

sweep = cr.run_sweep(params=p)
mark_draft_n = float(cr.shortfall_draft_n(cr.SHORTFALL_FRACTION, p.draft_n, cr.DRAFT_MAX_N))
ref = sweep.at(sweep.draft_ref_n)
mark = sweep.at(mark_draft_n)
end = sweep.at(sweep.draft_max_n)
conv_median_n, conv_origin = drafts.conventional_median_p50_n()
conv = cr.run_sweep([p.draft_n, conv_median_n], p).at(conv_median_n)
alt_draft_n = cr.SHORTFALL_FRACTION * cr.DRAFT_MAX_N  # the other reading of "0.60x" (D-06)
alt = cr.run_sweep([alt_draft_n], p).at(alt_draft_n)
# the conventional chisel/sweep band of sec:codesign-sensitivity, far outside the sweep
plough_lo_n, plough_hi_n = 14e3, 15e3
plough = cr.run_sweep([p.draft_n, plough_lo_n, plough_hi_n], p)
khand_cap_n = sweep.capacities_n[anchor.WORST_CASE]
# largest lateral load the installed 3 x 3 group holds on each capacity reference
khand_limit_n = float(anchor.allowable_load_n(anchor.ANCHOR_AUGERS, khand_cap_n))
khand_limit_f = float(cr.delivered_fraction(khand_limit_n, p.draft_n, cr.DRAFT_MAX_N))
s7_limit_n = float(anchor.allowable_load_n(anchor.ANCHOR_AUGERS, sweep.capacities_n["s7_loose"]))
af = float(economics.annuity_factor(p.discount_rate, p.horizon_yr))
energy_ratio_end = cr.energy_penalty_ratio(sweep)
farm_decares = p.farm_area_ha_per_yr * cr.DECARES_PER_HA

report.glue_many(
    {
        "draft_ref_n": sweep.draft_ref_n,
        "draft_max_n": sweep.draft_max_n,
        "draft_ref_kn": sweep.draft_ref_n / 1e3,
        "draft_max_kn": sweep.draft_max_n / 1e3,
        "n_drafts": sweep.draft_n.size,
        "n_sweep": cr.N_SWEEP,
        "f_mark": cr.SHORTFALL_FRACTION,
        "f_mark_pct": 100 * cr.SHORTFALL_FRACTION,
        "mark_draft_n": mark_draft_n,
        "alt_draft_n": alt_draft_n,
        "conv_median_n": conv_median_n,
        "conv_median_kn": conv_median_n / 1e3,
        "e_ref": ref["energy_wh_per_decare"],
        "e_mark": mark["energy_wh_per_decare"],
        "e_end": end["energy_wh_per_decare"],
        "e_conv": conv["energy_wh_per_decare"],
        "e_ratio_mark": mark["energy_wh_per_decare"] / ref["energy_wh_per_decare"],
        "e_ratio_end": energy_ratio_end,
        "e_ratio_conv": conv["energy_wh_per_decare"] / ref["energy_wh_per_decare"],
        "draft_ratio_end": sweep.draft_max_n / sweep.draft_ref_n,
        "t_ref": ref["decares_per_day_offgrid"],
        "t_mark": mark["decares_per_day_offgrid"],
        "t_end": end["decares_per_day_offgrid"],
        "t_conv": conv["decares_per_day_offgrid"],
        "t_loss_mark_pct": 100 * (1 - mark["decares_per_day_offgrid"] / ref["decares_per_day_offgrid"]),
        "t_loss_end_pct": 100 * (1 - end["decares_per_day_offgrid"] / ref["decares_per_day_offgrid"]),
        "t_naive_mark": ref["decares_per_day_offgrid"] * ref["energy_wh_per_decare"] / mark["energy_wh_per_decare"],
        "cap_end_ha": end["annual_capacity_ha"],
        "cap_conv_ha": conv["annual_capacity_ha"],
        "farm_ha": p.farm_area_ha_per_yr,
        "farm_decares": farm_decares,
        "op_days": p.op_days_per_year,
        "pull_ref_w": ref["pulling_power_w"],
        "pull_end_w": end["pulling_power_w"],
        "grid_ref_kwh": ref["grid_wh_per_day"] / 1e3,
        "grid_end_kwh": end["grid_wh_per_day"] / 1e3,
        "e_alt": alt["energy_wh_per_decare"],
        "khand_14": plough.at(plough_lo_n)["augers_khand_2024"],
        "khand_15": plough.at(plough_hi_n)["augers_khand_2024"],
        "magnum_15": plough.at(plough_hi_n)["augers_magnum_2024"],
        "t_15": plough.at(plough_hi_n)["decares_per_day_offgrid"],
        "npv_grid_15": plough.at(plough_hi_n)["npv_grid_backed_eur"],
        "plough_lo_kn": plough_lo_n / 1e3,
        "plough_hi_kn": plough_hi_n / 1e3,
        "paper_e_mark": ledger_number("s4_energy_at_060"),
        "paper_t_mark": ledger_number("s4_throughput_at_060"),
        "paper_khand_lo": ledger_number("dis_conv_khand", index=0),
        "paper_khand_hi": abs(ledger_number("dis_conv_khand", index=1)),  # "41-45": drop the dash
        "paper_magnum": ledger_number("dis_conv_khand", index=2),
        "paper_e_factor": ledger_number("dis_conv_energy"),
        "motor_cont_w": p.motor_continuous_w,
        "sf": anchor.AUGER_SAFETY_FACTOR,
        "n_installed": anchor.ANCHOR_AUGERS,
        "khand_cap_n": khand_cap_n,
        "magnum_cap_n": sweep.capacities_n[anchor.NOMINAL],
        "s7_loose_n": sweep.capacities_n["s7_loose"],
        "s7_dense_n": sweep.capacities_n["s7_medium_dense"],
        "khand_ref": ref["augers_khand_2024"],
        "khand_mark": mark["augers_khand_2024"],
        "khand_end": end["augers_khand_2024"],
        "khand_conv": conv["augers_khand_2024"],
        "magnum_end": end["augers_magnum_2024"],
        "s7_end": end["augers_s7_loose"],
        "s7_mark": mark["augers_s7_loose"],
        "khand_limit_n": khand_limit_n,
        "khand_limit_f_pct": 100 * khand_limit_f,
        "s7_limit_kn": s7_limit_n / 1e3,
        "npv_off": ref["npv_offgrid_eur"],
        "npv_grid_end": end["npv_grid_backed_eur"],
        "npv_grid_conv": conv["npv_grid_backed_eur"],
        "npv_loss_end": end["npv_offgrid_eur"] - end["npv_grid_backed_eur"],
        "npv_loss_pct": 100 * (end["npv_offgrid_eur"] - end["npv_grid_backed_eur"]) / end["npv_offgrid_eur"],
        "extra_kwh_end": end["extra_grid_kwh_per_yr"],
        "grid_price": p.grid_price_eur_kwh,
        "grid_eur_end": end["extra_grid_kwh_per_yr"] * p.grid_price_eur_kwh,
        "af": af,
        "rate_pct": 100 * p.discount_rate,
        "horizon": p.horizon_yr,
    }
)  # fmt: skip

# %% [markdown]
# ## The sweep
#
# Call the co-designed reference draft $D_\text{ref}$ = {glue:text}`draft_ref_n:.0f` N and the
# draft of conventional implements $D_\text{max}$ = {glue:text}`draft_max_n:.0f` N, the value
# the paper's S4 section uses for the conventional library. (The library tables of the soil
# chapter put the conventional median somewhat higher, at {glue:text}`conv_median_n:.0f` N;
# following the spec's decision D-06 the sweep ends at the section's own number and the higher
# median is reported as an extra point.) A co-design that delivers a fraction $f$ of the
# promised reduction leaves the carriage pulling
#
# $$D(f) = D_\text{max} - f\,\left(D_\text{max} - D_\text{ref}\right),$$
#
# so $f = 1$ is the design as claimed and $f = 0$ is no co-design at all. The paper marks
# a "{glue:text}`f_mark:.2f`×" case without defining it; reading it as {glue:text}`f_mark_pct:.0f` % of the
# reduction delivered gives $D$ = {glue:text}`mark_draft_n:.0f` N, the only reading that
# reproduces the paper's numbers (the other one, {glue:text}`f_mark:.2f` × $D_\text{max}$ =
# {glue:text}`alt_draft_n:.0f` N, gives {glue:text}`e_alt:.0f` Wh/dec and misses them).
#
# The draft is swept over {glue:text}`n_sweep` even steps plus the marked point,
# {glue:text}`n_drafts` designs in all. Each is the reference parameter set with only
# `draft_n` replaced, and all of them go through one call of the screening model, which
# gives the energy per decare of eq:pass and the off-grid daily area. The same drafts then go
# through three more links of the chain:
#
# * **Anchor load.** The tension balance of the physics chapter decides whether the draft or
#   the sag sets the cable tension. Over this whole range the pull is large enough that the
#   cable is draft-bound, so the Anchor sees the draft itself.
# * **Augers.** The count needed on a given soil is $n = \max(1, \lceil s\,T/c \rceil)$ with
#   safety factor $s$ = {glue:text}`sf:.2f`, anchor load $T$ and per-auger working capacity
#   $c$: {glue:text}`khand_cap_n:.0f` N for loose sand (Khand, the worst case),
#   {glue:text}`magnum_cap_n:.0f` N for medium-dense sand (Magnum, the nominal case), and the
#   working capacities derived from the nonlinear p–y pile model of verification study S7,
#   {glue:text}`s7_loose_n:.0f` N (loose) and {glue:text}`s7_dense_n:.0f` N (medium-dense).
#   The Anchor as designed carries {glue:text}`n_installed` augers.
# * **Money.** The replacement-frame NPV of the economics chapter at the reference farm of
#   {glue:text}`farm_ha:.0f` ha a year. Off grid, the extra draft costs nothing that the cash
#   flow sees. To put a price on it anyway, a *grid-backed* variant buys the energy the higher
#   draft needs beyond the reference, $\left(E_\text{ha}(D) - E_\text{ha}(D_\text{ref})\right)
#   A$ kWh a year, at {glue:text}`grid_price:.2f` EUR/kWh.

# %% tags=["hide-input"] mystnb={"figure": {"caption": "Co-design shortfall sweep (S4). As the achieved draft rises from the co-designed reference (star) to the conventional draft, (a) energy per decare rises linearly and (b) the off-grid daily area falls, (c) the auger count climbs in steps on every soil reference and the loose-sand count exceeds the installed augers (dashed) just before the marked shortfall point (dotted line), while (d) the off-grid replacement-frame NPV does not move and even the grid-backed variant (dashed) loses only a few hundred euros.", "name": "fig-s4-sweep"}}
# a dense copy of the sweep draws the step lines of the auger counts at their true switch points
dense = cr.run_sweep(np.linspace(p.draft_n, cr.DRAFT_MAX_N, 691), p)
fig, axes = plotting.figure("grid", 2, 2, sharex=True)
x_kn = dense.draft_n / 1e3
mark_kn = mark_draft_n / 1e3
ax_e, ax_t, ax_n, ax_v = axes.ravel()

ax_e.plot(x_kn, dense.energy_wh_per_decare, color=plotting.COLORS["cabletract"])
plotting.label(ax_e, "", "Energy per decare [Wh/dec]", "(a) Energy intensity")
ax_t.plot(x_kn, dense.decares_per_day_offgrid, color=plotting.COLORS["cabletract"])
plotting.label(ax_t, "", "Off-grid throughput [dec/day]", "(b) Off-grid daily area")
for name, counts in dense.augers.items():
    ax_n.step(
        x_kn,
        counts,
        where="post",
        color=cr.CAPACITY_COLORS[name],
        ls=":" if name == "s7_medium_dense" else "-",
        label=f"{cr.CAPACITY_LABELS[name]}, {dense.capacities_n[name]:.0f} N",
    )
ax_n.axhline(anchor.ANCHOR_AUGERS, color=plotting.COLORS["limit"], ls="--", lw=1.0)
ax_n.annotate(
    f"{anchor.ANCHOR_AUGERS} augers installed",
    (x_kn[0], anchor.ANCHOR_AUGERS),
    xytext=(2, 3),
    textcoords="offset points",
    fontsize=8.5,
    color=plotting.COLORS["limit"],
)
plotting.label(ax_n, "Achieved reference draft [kN]", "Required augers [-]", "(c) Anchor augers")
ax_n.legend(loc="upper left", bbox_to_anchor=(0.0, 0.93), fontsize=8)
ax_v.plot(
    x_kn,
    dense.npv_offgrid_eur,
    color=plotting.COLORS["cabletract"],
    label="off-grid (no grid energy)",
)
ax_v.plot(
    x_kn,
    dense.npv_grid_backed_eur,
    color=plotting.COLORS["grid"],
    ls="--",
    label="grid-backed: extra energy bought",
)
ax_v.set_ylim(0, 1.2 * dense.npv_offgrid_eur.max())
plotting.label(
    ax_v,
    "Achieved reference draft [kN]",
    "Replacement-frame NPV [EUR]",
    f"(d) NPV at {p.farm_area_ha_per_yr:.0f} ha/yr",
)
ax_v.legend(loc="lower left")
series = {
    ax_e: "energy_wh_per_decare",
    ax_t: "decares_per_day_offgrid",
    ax_n: "augers_khand_2024",
    ax_v: "npv_offgrid_eur",
}
for ax, key in series.items():
    ax.axvline(mark_kn, color=plotting.COLORS["reference"], ls=":", lw=0.9)
    ax.plot([mark_kn], [mark[key]], "o", color=plotting.COLORS["reference"], ms=5)
    plotting.mark_reference(ax, x_kn[0], ref[key], "" if ax is ax_n else "reference")
_ = ax_e.annotate(
    f"{cr.SHORTFALL_FRACTION:.2f}x point",
    (mark_kn, mark["energy_wh_per_decare"]),
    xytext=(6, -14),
    textcoords="offset points",
    fontsize=8.5,
)

# %% [markdown]
# ## What the sweep shows
#
# **Energy rises linearly, but by less than the draft.** Energy per decare is a
# straight line in the draft, because the draft enters eq:pass linearly while the transport
# and repositioning terms stay fixed. At the marked point it rises from
# {glue:text}`e_ref:.1f` to {glue:text}`e_mark:.1f` Wh/dec (×{glue:text}`e_ratio_mark:.2f`), and
# with no co-design at all it reaches {glue:text}`e_end:.1f` Wh/dec,
# ×{glue:text}`e_ratio_end:.2f` the reference. That factor is smaller than the draft ratio
# (×{glue:text}`draft_ratio_end:.2f`) because part of every round's energy moves the carriage
# and the modules and does not depend on the implement.
#
# **Off-grid throughput falls, but less than proportionally.** The daily area drops from
# {glue:text}`t_ref:.2f` to {glue:text}`t_mark:.2f` decares at the marked point
# ({glue:text}`t_loss_mark_pct:.0f` % less) and to {glue:text}`t_end:.2f` at the endpoint
# ({glue:text}`t_loss_end_pct:.0f` % less). Scaling the reference throughput by the energy
# ratio alone would predict {glue:text}`t_naive_mark:.2f` decares at the marked point; the
# model gives more because the battery-and-grid correction of the screening model depends on
# the pulling power, not only on the energy per decare. A heavier implement makes the
# energy-limited carriage go slower, so the electrical draw while pulling even drops slightly
# (from {glue:text}`pull_ref_w:.0f` to {glue:text}`pull_end_w:.0f` W); more of the harvest is
# left over to refill the battery while the sun shines, and the daily battery shortfall that
# the off-grid area is cut by shrinks from {glue:text}`grid_ref_kwh:.2f` to
# {glue:text}`grid_end_kwh:.2f` kWh. The slower carriage also keeps the motor near its
# {glue:text}`motor_cont_w:.0f` W continuous rating instead of asking for more power.
#
# **The Anchor is the first thing that breaks, and only on loose sand.** On the worst-case
# loose-sand capacity the {glue:text}`n_installed` installed augers hold at most
# {glue:text}`khand_limit_n:.0f` N, which corresponds to {glue:text}`khand_limit_f_pct:.0f` % of
# the promised reduction: the marked point already needs {glue:text}`khand_mark` augers there
# and the endpoint {glue:text}`khand_end`. On the medium-dense reference the count stays small
# ({glue:text}`magnum_end` at the endpoint), and on the S7-derived loose-sand capacity it is
# {glue:text}`s7_mark` at the marked point and {glue:text}`s7_end` at the endpoint: with the
# p–y capacity the installed group holds up to {glue:text}`s7_limit_kn:.1f` kN, far beyond
# the sweep. Whether the Anchor is a constraint therefore depends more on which capacity
# figure one believes than on the co-design.
#
# **The money does not care.** In the replacement frame the cash flow consists of the diesel
# and tractor maintenance the farm no longer pays, minus CableTract's own maintenance; the draft
# appears nowhere in it, so the NPV is {glue:text}`npv_off:,.1f` EUR at every step. This holds
# as long as the machine can still cover the farm: at the endpoint the off-grid capacity is
# {glue:text}`cap_end_ha:.0f` ha over {glue:text}`op_days:.0f` operating days, well above the
# {glue:text}`farm_ha:.0f` ha farm. Buying the extra energy from the grid instead costs
# {glue:text}`extra_kwh_end:.0f` kWh, {glue:text}`grid_eur_end:.1f` EUR a year at the endpoint,
# which over {glue:text}`horizon:.0f` years at {glue:text}`rate_pct:.0f` % (annuity factor
# {glue:text}`af:.2f`) removes {glue:text}`npv_loss_end:.0f` EUR of NPV
# ({glue:text}`npv_loss_pct:.0f` %), leaving {glue:text}`npv_grid_end:,.0f` EUR.
#
# At the soil chapter's conventional median of {glue:text}`conv_median_kn:.2f` kN the same
# picture continues: {glue:text}`e_conv:.0f` Wh/dec (×{glue:text}`e_ratio_conv:.2f`),
# {glue:text}`t_conv:.2f` decares a day, {glue:text}`cap_conv_ha:.0f` ha a year of
# capacity, {glue:text}`khand_conv` loose-sand augers, and a grid-backed NPV of
# {glue:text}`npv_grid_conv:,.0f` EUR.

# %% tags=["hide-input"]
rows = pd.DataFrame(
    [
        dict(ref, case="co-designed reference"),
        dict(mark, case=f"{cr.SHORTFALL_FRACTION:.2f}x shortfall"),
        dict(end, case="no co-design (S4 endpoint)"),
        dict(conv, case="conventional library median"),
    ]
).set_index("case")
rows["draft_kn"] = rows["draft_n"] / 1e3
table = rows[
    [
        "draft_kn",
        "delivered_fraction",
        "energy_wh_per_decare",
        "decares_per_day_offgrid",
        "annual_capacity_ha",
        "augers_khand_2024",
        "augers_magnum_2024",
        "augers_s7_loose",
        "augers_s7_medium_dense",
        "npv_offgrid_eur",
        "npv_grid_backed_eur",
    ]
].rename(
    columns={
        "draft_kn": "draft [kN]",
        "delivered_fraction": "f [-]",
        "energy_wh_per_decare": "energy [Wh/dec]",
        "decares_per_day_offgrid": "off-grid [dec/day]",
        "annual_capacity_ha": "capacity [ha/yr]",
        "augers_khand_2024": "augers Khand",
        "augers_magnum_2024": "augers Magnum",
        "augers_s7_loose": "augers S7 loose",
        "augers_s7_medium_dense": "augers S7 dense",
        "npv_offgrid_eur": "NPV off-grid [EUR]",
        "npv_grid_backed_eur": "NPV grid-backed [EUR]",
    }
)
report.format_table(
    table,
    {
        "draft [kN]": "{:.2f}",
        "f [-]": "{:.2f}",
        "energy [Wh/dec]": "{:.1f}",
        "off-grid [dec/day]": "{:.2f}",
        "capacity [ha/yr]": "{:.0f}",
        "NPV off-grid [EUR]": "{:,.0f}",
        "NPV grid-backed [EUR]": "{:,.0f}",
    },
    default="{:d}",
)

# %% [markdown]
# ## What it means
#
# The economic conclusion of the study is robust to a co-design that under-delivers: in the
# replacement frame, and with a machine that still covers the farm, the NPV is set by the
# tractor it replaces, not by how hard its implements pull. What the co-design buys is
# everything physical: the energy bill per decare, the daily area an off-grid unit can work,
# and the number of augers the Anchor needs on weak soil. Those degrade smoothly, with no
# cliff inside the sweep, so a partial shortfall costs throughput rather than feasibility;
# the one hard edge is the loose-sand Anchor, which on the conservative Khand capacity runs
# out of augers at about {glue:text}`khand_limit_f_pct:.0f` % of the promised reduction.
# A prototype programme should therefore measure implement draft early: the business case
# survives a miss, the off-grid and worst-soil claims do not survive it unchanged.

# %% [markdown]
# ## Comparison with the paper
#
# The paper reports the S4 sweep only in words and one four-panel figure. Our values beside
# its numbers:

# %% tags=["hide-input"]
checks = audit_s4.claim_checks()
report.format_table(
    pd.DataFrame(
        {
            "claim": [c.claim_id for c in checks],
            "paper": [c.paper for c in checks],
            "ours": [c.ours for c in checks],
            "status": [c.status for c in checks],
        }
    ).set_index("claim"),
    {"paper": "{:g}", "ours": "{:.4g}"},
)

# %% [markdown]
# * **Energy and throughput at the {glue:text}`f_mark:.2f`× point** ({glue:text}`e_mark:.1f` Wh/dec and
#   {glue:text}`t_mark:.2f` dec/day against the paper's ≈{glue:text}`paper_e_mark:.0f` and ≈{glue:text}`paper_t_mark:.1f`) agree once the
#   shortfall is read as the fraction of the reduction delivered (spec decision D-06); the
#   paper does not say so, and the other reading gives a draft of {glue:text}`alt_draft_n:.0f`
#   N instead of {glue:text}`mark_draft_n:.0f` N.
# * **NPV invariance** is exact in our model, not merely approximate, because nothing in the
#   replacement-frame cash flow depends on the draft. The paper's "essentially invariant"
#   suggests a small residual; the grid-backed variant, which the paper draws dashed, is our
#   reconstruction of where such a residual would come from.
# * **Auger counts**: {glue:text}`khand_end` loose-sand augers at the endpoint, as in the
#   paper's panel. For the conventional chisel and sweep ploughs of its discussion ({glue:text}`plough_lo_kn:.0f`–{glue:text}`plough_hi_kn:.0f` kN,
#   {glue:text}`paper_khand_lo:.0f`–{glue:text}`paper_khand_hi:.0f` augers on loose sand, {glue:text}`paper_magnum:.0f` on medium-dense) the same formula gives
#   {glue:text}`khand_14`–{glue:text}`khand_15` and {glue:text}`magnum_15`; at {glue:text}`plough_hi_kn:.0f` kN the
#   off-grid area is down to {glue:text}`t_15:.2f` decares a day, while the grid-backed NPV is
#   still {glue:text}`npv_grid_15:,.0f` EUR.
# * **"About {glue:text}`paper_e_factor:.0f`× more energy" without co-design** (sec:codesign-sensitivity): the computed
#   factor at the S4 endpoint is ×{glue:text}`e_ratio_end:.2f` and at the library median
#   ×{glue:text}`e_ratio_conv:.2f` (spec decision D-46); the book quotes these rather than the
#   rounded {glue:text}`paper_e_factor:.0f`×.
# * **NPV stays positive in the degraded scenario**: yes, even when the extra energy is paid
#   for, {glue:text}`npv_grid_end:,.0f` EUR at the endpoint.
#
# The S7-derived per-auger capacities are computed by the p–y pile model of the S7 chapter
# (`ctlib.verification.s7_pile.model.derived_auger_capacity_n`), not copied from the spec. Every claim of this
# chapter is checked in the {ref}`audit <ch-audit>`.

# %% tags=["hide-input"]
report.headline(
    {
        "energy_wh_per_decare_ref": ref["energy_wh_per_decare"],
        "energy_wh_per_decare_060": mark["energy_wh_per_decare"],
        "energy_wh_per_decare_end": end["energy_wh_per_decare"],
        "decares_per_day_offgrid_ref": ref["decares_per_day_offgrid"],
        "decares_per_day_offgrid_060": mark["decares_per_day_offgrid"],
        "decares_per_day_offgrid_end": end["decares_per_day_offgrid"],
        "augers_khand_060": mark["augers_khand_2024"],
        "augers_khand_end": end["augers_khand_2024"],
        "npv_offgrid_eur": ref["npv_offgrid_eur"],
        "npv_grid_backed_eur_end": end["npv_grid_backed_eur"],
        "energy_ratio_end": energy_ratio_end,
    }
)

# %% tags=["remove-cell"]
# Reference-value checks against the paper (skipped when a study overrides parameters).
if check_reference:
    from ctlib.audit import assert_reproduced

    assert_reproduced(audit_s4.claim_checks())
