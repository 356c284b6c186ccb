# ---
# jupyter:
#   jupytext:
#     formats: py:percent
#     text_representation:
#       extension: .py
#       format_name: percent
#   kernelspec:
#     display_name: Python 3 (ctlib)
#     language: python
#     name: python3
# ---

# %% [markdown]
# (ch-discussion)=
# # Where the concept fits, and where it does not
#
# The results say how the reference design performs. A farm adviser wants the converse: for
# which operations, farm sizes, climates and fields does the machine make sense? The paper
# answers with round thresholds; several of them are not what its own model gives
# (decisions D-34 and D-46). This page states each boundary with the value the models
# compute, and says where that differs from the paper's wording.

# %% tags=["parameters", "remove-cell"]
# Study knobs (papermill): parameter overrides; paper checks run only without them.
overrides = {}
check_reference = True

# %% tags=["hide-input", "remove-stderr"]
import pandas as pd

from ctlib import audit, narrative, params
from ctlib.audit import narrative as audit_narrative
from ctlib.book import report

pd.set_option("display.max_colwidth", None)
p = params.reference(**overrides)
check_reference = check_reference and not p.overrides()
s = narrative.summary(p)
report.glue_many(s)
ledger = audit.ledger()["value"]
report.glue_many(
    {
        "paper_farm_min": audit.ledger_value("dis_farm_min"),
        "paper_small_payback": audit.ledger_value("dis_small_farm_payback"),
        "paper_ghi_lines": ledger["dis_ghi_thresholds"],
        "paper_loose": ledger["dis_loose_heavy"].split(" ")[0],
    }
)

# %% [markdown]
# ## Where it fits
#
# **Operations.** The co-designed library was sized for medium loads. Of its
# {glue:text}`n_tools:d` tools, {glue:text}`n_loose_ok:d` stay inside the
# {glue:text}`n_anchor_augers:d`-auger Anchor at their P50 draft even on the pessimistic
# loose-sand capacity; the lightest primary-tillage tool, the narrow ripper, pulls
# {glue:text}`ripper_p50_kn:.1f` kN at P50. On the medium-dense reference every tool fits, with
# a margin ({glue:text}`n_anchor_augers:d` augers over the number needed at P90) between {glue:text}`margin_min_ratio:.2f`× and
# {glue:text}`margin_max_ratio:.0f`×.
#
# **Farm size.** The replacement-frame NPV is positive from {glue:text}`farm_min_ha_per_yr:.0f` to
# {glue:text}`farm_max_ha_per_yr:.0f` ha a year. The payback is
# {glue:text}`payback_ref_yr:.2f` years at {glue:text}`farm_area_ha_per_yr:.0f` ha and falls under one
# year only from {glue:text}`payback_1yr_area_ha:.0f` ha/yr, not from
# {glue:text}`paper_farm_min:.0f` ha as the paper's discussion puts it. At
# {glue:text}`farm_small_ha_per_yr:.0f` ha and below it takes {glue:text}`payback_10ha_yr:.1f` to
# {glue:text}`payback_1ha_yr:.1f` years, slower than the paper's range (up to
# {glue:text}`paper_small_payback:.1f` years), though still
# short for a machine of this price.
#
# **Climate.** The paper draws lines of annual GHI ({glue:text}`paper_ghi_lines` kWh/m²); the model
# has no such lines. At {glue:text}`farm_area_ha_per_yr:.0f` ha the envelope's harvest covers the annual
# demand above {glue:text}`ghi_energy_positive_kwh_m2:.0f` kWh/m², far below the dullest site
# ({glue:text}`lowest_ghi_kwh_m2:.0f` kWh/m²), while year-round hourly autonomy at the reference PV
# and battery is reached nowhere (at least {glue:text}`star_min_h:.0f` grid hours a year). Where
# the grid is needed is therefore a question of storage and winter sun, not of the annual sum;
# the {ref}`energy chapter <ch-energy>` has the per-site sweep.
#
# **Fields.** Rectangles and L-shapes lose little to their outline. The
# median shape efficiency is {glue:text}`eta_rect_frac:.2f` on rectangles,
# {glue:text}`eta_l_frac:.2f` on L-shapes and {glue:text}`eta_concave_frac:.2f` on the irregular
# concave class ({ref}`layout chapter <ch-layout>`).

# %% tags=["hide-input"]
report.format_table(narrative.anchor_zone_table(), narrative.TABLE_FORMATS["anchor_zones"])

# %% [markdown]
# ## Where it does not
#
# * **Heavy tillage on loose sand.** The narrow sweep, chisel, disk and the drill need
#   {glue:text}`n_loose_min_augers:d`–{glue:text}`n_loose_max_augers:d` augers at P50 on the loose-sand bound, more
#   than the Anchor has (the paper's discussion says {glue:text}`paper_loose`; its own anchor
#   section and our
#   count agree on the lower range). On such soils the machine is limited to the lighter half
#   of the library.
# * **Off-grid in a cloudy winter.** Beauce needs at least {glue:text}`beauce_min_h:.0f` grid
#   hours a year over the whole swept range of PV and battery; there the machine is a grid-tied
#   replacement for diesel, which the economics still support.
# * **Small fragmented fields.** On the corpus fields under {glue:text}`small_field_ha:.1f` ha
#   the median throughput loss from shape, 1 − η, is {glue:text}`small_loss_pct:.0f` %.
# * **Many operations against one.** A machine built for one task could be sized for it and
#   outwork the reference at that task; the reference gives that up to carry the whole
#   library.
#
# ## How much rests on the co-designed tools
#
# Replace the co-designed library by the conventional implements and three things change:
#
# 1. the motor: pulling conventional peak drafts at tractor-like speed takes
#    {glue:text}`motor_need_kw:.1f` kW against the {glue:text}`motor_kw:.0f` kW machine
#    ({ref}`physics chapter <ch-physics>`);
# 2. the energy: the library's median draft is {glue:text}`draft_factor_ratio:.1f` times higher, and
#    at the end of the co-design-shortfall sweep (the S4 verification study) the energy per
#    decare is {glue:text}`energy_penalty_ratio:.2f` times the reference — the paper's "about twice"
#    understates it (decision D-46), and the PV and battery would have to grow with it;
# 3. the Anchor: a conventional chisel plow ({glue:text}`conv_chisel_kn:.1f` kN) or sweep plow
#    ({glue:text}`conv_sweep_kn:.1f` kN) needs {glue:text}`n_khand_chisel:d` and
#    {glue:text}`n_khand_sweep:d` augers on the loose-sand bound, though only
#    {glue:text}`n_magnum_sweep:d` on the medium-dense one.
#
# The first two hold in any soil, which is why the co-design is the assumption everything
# else depends on, not an optional refinement.
#
# ## What is not claimed
#
# No prototype exists, and none of these numbers has been measured on a machine. Cable
# traction in farming is old (the patent cited in the {ref}`concept chapter <ch-concept>`,
# and the steam ploughs of the 19th century). The machine does not beat every competitor:
# a spraying robot is more efficient at spraying, a weeding robot is cheaper. Off-grid work
# depends on climate and, at hourly resolution, is not reached at the reference hardware.
# And the {glue:text}`index_ratio:.0f`-fold lower contact-energy index says nothing by itself
# about yield, which depends on crop, soil, weather and rotation.

# %% tags=["hide-input"]
report.headline(narrative.headline("discussion", s))

# %% tags=["remove-cell"]
# Reference-value checks against the paper (skipped when a study overrides parameters).
if check_reference:
    from ctlib.audit import assert_reproduced

    assert_reproduced(audit_narrative.claim_checks(s))
