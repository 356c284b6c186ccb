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

# %% tags=["parameters"]
# Study knobs (papermill): parameter overrides; paper checks run only without them.
overrides = {}
check_reference = True

# %% tags=["hide-input"]
import logging

import pandas as pd

from ctlib import audit, economics, envelope, narrative, params, soil
from ctlib.audit import energy as audit_energy
from ctlib.audit import narrative as audit_narrative
from ctlib.book import report
from ctlib.energy import sites
from ctlib.physics import anchor

# The field corpus repairs a few invalid outlines with a logged note (see the layout chapter).
logging.getLogger("ctlib.fields_io").addHandler(logging.NullHandler())
logging.getLogger("ctlib.fields_io").propagate = False
pd.set_option("display.max_colwidth", None)
p = params.reference(**overrides)
check_reference = check_reference and not p.overrides()
k = narrative.key_numbers()
library = soil.library_table()
feasible = soil.anchor_feasibility(library[["p10_n", "p50_n", "p90_n"]])
loose = narrative.loose_sand_heavy_augers()
margins = narrative.magnum_margins()
energy = audit_energy.results()
checks = {c.claim_id: c for c in audit_narrative.claim_checks()}
ledger = audit.ledger()
conv = {
    "chisel": audit.computed("lib_chisel_conv_p50"),
    "sweep": audit.computed("lib_sweep_conv_p50"),
}
khand_n = anchor.auger_capacity_n("khand_2024")
magnum_n = anchor.auger_capacity_n("magnum_2024")
report.glue_many(
    {
        "ripper_p50_kn": audit.computed("lib_subsoiler_codes_p50") / 1000,
        "n_loose_ok": int((feasible["zone"] == "loose-sand feasible").sum()),
        "n_tools": len(feasible),
        "anchor_augers": anchor.ANCHOR_AUGERS,
        "loose_min": int(loose.min()),
        "loose_max": int(loose.max()),
        "margin_min": float(margins.min()),
        "margin_max": float(margins.max()),
        "payback_1yr_area_ha": k["payback_1yr_area_ha"],
        "payback_ref_yr": k["payback_ref_yr"],
        "payback_10ha_yr": k["payback_10ha_yr"],
        "payback_1ha_yr": k["payback_1ha_yr"],
        "farm_area": p.farm_area_ha_per_yr,
        "ghi_energy_positive": envelope.energy_positive_ghi_kwh_m2(p.farm_area_ha_per_yr),
        "lowest_ghi": min(sites.load_site(s).published_ghi_kwh_m2 for s in energy["ids"]),
        "star_min_h": min(energy["star"].values()),
        "beauce_min_h": energy["min_grid"]["Beauce_FR"],
        "eta_rect": audit.computed("lay_eta_rect_median"),
        "eta_l": audit.computed("lay_eta_L_median"),
        "eta_concave": audit.computed("lay_eta_concave_median"),
        "small_loss_pct": checks["dis_small_fields"].ours,
        "small_field_ha": audit_narrative.SMALL_FIELD_M2 / 1e4,
        "motor_need_kw": audit.computed("mot_conventional_need"),
        "motor_kw": p.motor_continuous_w / 1000,
        "draft_factor": audit.computed("lib_median_factor"),
        "energy_penalty": audit.computed("dis_conv_energy"),
        "conv_chisel_kn": conv["chisel"] / 1000,
        "conv_sweep_kn": conv["sweep"] / 1000,
        "khand_chisel": int(anchor.augers_required(conv["chisel"], khand_n)),
        "khand_sweep": int(anchor.augers_required(conv["sweep"], khand_n)),
        "magnum_sweep": int(anchor.augers_required(conv["sweep"], magnum_n)),
        "index_ratio": k["index_ratio"],
        "farm_min": min(economics.FARM_SIZES_HA_PER_YR),
        "farm_max": max(economics.FARM_SIZES_HA_PER_YR),
        "farm_small": 10.0,
        "paper_farm_min": checks["dis_farm_min"].paper,
        "paper_small_payback": checks["dis_small_farm_payback"].paper,
        "paper_ghi_lines": ledger.loc["dis_ghi_thresholds", "value"],
        "paper_loose": ledger.loc["dis_loose_heavy", "value"].split(" ")[0],
    }
)

# %% [markdown]
# ## Where it fits
#
# **Operations.** The co-designed library was sized for medium loads. Of its
# {glue:text}`n_tools:d` tools, {glue:text}`n_loose_ok:d` stay inside the
# {glue:text}`anchor_augers:d`-auger Anchor at their P50 draft even on the pessimistic
# loose-sand capacity; the lightest primary-tillage tool, the narrow ripper, pulls
# {glue:text}`ripper_p50_kn:.1f` kN at P50. On the medium-dense reference every tool fits, with
# a margin ({glue:text}`anchor_augers:d` augers over the number needed at P90) between {glue:text}`margin_min:.2f`× and
# {glue:text}`margin_max:.0f`×.
#
# **Farm size.** The replacement-frame NPV is positive from {glue:text}`farm_min:.0f` to
# {glue:text}`farm_max:.0f` ha a year. The payback is
# {glue:text}`payback_ref_yr:.2f` years at {glue:text}`farm_area:.0f` ha and falls under one
# year only from {glue:text}`payback_1yr_area_ha:.0f` ha/yr, not from
# {glue:text}`paper_farm_min:.0f` ha as the paper's discussion puts it. At
# {glue:text}`farm_small:.0f` ha and below it takes {glue:text}`payback_10ha_yr:.1f` to
# {glue:text}`payback_1ha_yr:.1f` years, slower than the paper's range (up to
# {glue:text}`paper_small_payback:.1f` years), though still
# short for a machine of this price.
#
# **Climate.** The paper draws lines of annual GHI ({glue:text}`paper_ghi_lines` kWh/m²); the model
# has no such lines. At {glue:text}`farm_area:.0f` ha the envelope's harvest covers the annual
# demand above {glue:text}`ghi_energy_positive:.0f` kWh/m², far below the dullest site
# ({glue:text}`lowest_ghi:.0f` kWh/m²), while year-round hourly autonomy at the reference PV
# and battery is reached nowhere (at least {glue:text}`star_min_h:.0f` grid hours a year). Where
# the grid is needed is therefore a question of storage and winter sun, not of the annual sum;
# the {ref}`energy chapter <ch-energy>` has the per-site sweep.
#
# **Fields.** Rectangles and L-shapes lose little to their outline. The
# median shape efficiency is {glue:text}`eta_rect:.2f` on rectangles,
# {glue:text}`eta_l:.2f` on L-shapes and {glue:text}`eta_concave:.2f` on the irregular
# concave class ({ref}`layout chapter <ch-layout>`).

# %% tags=["hide-input"]
zones = feasible.join(library[["codesigned", "p50_n"]])[
    ["codesigned", "p50_n", "augers_khand_p50", "augers_magnum_p90", "zone"]
]
report.format_table(
    zones.set_index("codesigned").rename(
        columns={
            "p50_n": "P50 draft [N]",
            "augers_khand_p50": "augers, loose sand, P50",
            "augers_magnum_p90": "augers, medium-dense, P90",
            "zone": "anchor zone",
        }
    ),
    {"P50 draft [N]": "{:,.0f}"},
)

# %% [markdown]
# ## Where it does not
#
# * **Heavy tillage on loose sand.** The narrow sweep, chisel, disk and the drill need
#   {glue:text}`loose_min:d`–{glue:text}`loose_max:d` augers at P50 on the loose-sand bound, more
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
# 2. the energy: the library's median draft is {glue:text}`draft_factor:.1f` times higher, and
#    at the end of the co-design-shortfall sweep (the S4 verification study) the energy per
#    decare is {glue:text}`energy_penalty:.2f` times the reference — the paper's "about twice"
#    understates it (decision D-46), and the PV and battery would have to grow with it;
# 3. the Anchor: a conventional chisel plow ({glue:text}`conv_chisel_kn:.1f` kN) or sweep plow
#    ({glue:text}`conv_sweep_kn:.1f` kN) needs {glue:text}`khand_chisel:d` and
#    {glue:text}`khand_sweep:d` augers on the loose-sand bound, though only
#    {glue:text}`magnum_sweep:d` on the medium-dense one.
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
report.headline(
    {
        "payback_1yr_area_ha": k["payback_1yr_area_ha"],
        "payback_10ha_yr": k["payback_10ha_yr"],
        "payback_1ha_yr": k["payback_1ha_yr"],
        "ghi_energy_positive": envelope.energy_positive_ghi_kwh_m2(),
        "loose_heavy_max_augers": float(loose.max()),
        "magnum_margin_min": float(margins.min()),
        "small_field_loss_pct": checks["dis_small_fields"].ours,
        "energy_penalty": audit.computed("dis_conv_energy"),
    }
)

# %% tags=["remove-cell"]
# Reference-value checks against the paper (skipped when a study overrides parameters).
if check_reference:
    from ctlib.audit import assert_reproduced

    assert_reproduced(audit_narrative.claim_checks())
