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
# (ch-limitations)=
# # Limitations and open risks
#
# Two kinds of limit apply to this study. Some are choices of the model: what it leaves out,
# and could include with more work. Others are engineering questions no model settles, which
# a prototype has to answer. This page lists both, the second in the order a follow-up team
# might take them on.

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
        "bench_rig": ledger["risk_bench_rig"].split(" ")[0],
        "pretension": ledger["risk_cable_pretension"],
    }
)

# %% [markdown]
# ## What the model leaves out
#
# 1. **No machine has been built.** Every number is computed. The inputs lean on calibrated
#    or measured sources where they exist: the ASABE D497.7 draft standard {cite:p}`asabe-d497`, the cautious end of
#    the helical-pile literature, measured tractor contact pressures, published LCA inventories;
#    the Sobol study brackets the rest.
# 2. **Control is reduced-order.** The verification studies add a lumped cable with depth
#    control, a nonlinear pile model and a recoil model, each single-axis and checked against
#    analytic limits; a coupled model of cable, anchor and depth control, validated on hardware,
#    is still missing.
# 3. **Compaction is static.** No dynamic loads, tyre deflection, repeated-pass deformation or
#    yield response, and the carriage load leaves out the downward share of cable tension and
#    tool force. A richer model would add compaction on both sides, so it need not favour the
#    cable machine.
# 4. **The field corpus is small.** {glue:text}`n_fields:d` generated fields, weighted toward
#    small awkward shapes; a deployment study would draw on a national parcel register.
# 5. **The envelope uses a linear harvest.** The hourly model drives the off-grid results, but
#    the GHI × farm-size plane uses a one-coefficient fit, α = {glue:text}`alpha_ratio:.3f`, the median
#    over the bundled climate sites.
# 6. **The co-designed tools exist on paper only.** Their drafts are predictions of the D497
#    equation, not measurements of built implements.
# 7. **Competitor numbers are manufacturers'.** The {glue:text}`n_competitors:d` comparison rows
#    are public claims that may not hold in the field; each row carries its source.
#
# ## Engineering risks a prototype must settle
#
# **Depth control under a draft spike.** Working depth depends on sag, cable stretch, carriage
# position, tool torque and soil force together. A tractor's hitch and mass damp a stone or a
# hard layer; a carriage on a cable has neither, only cable elasticity and the winch's torque
# bandwidth. The depth-control study bounds the problem analytically, but the first physical
# test is cheap: a reduced-scale rig on a {glue:text}`bench_rig` m span in a soil bin.
#
# **The setup time is a target, not a measurement.** The model charges
# {glue:text}`setup_time_s:.0f` s per round. That is plausible only because every auger has its
# own drive and all of them cycle at once. The paper splits the budget as follows:

# %% tags=["hide-input"]
setup = narrative.setup_decomposition(p.setup_time_s).set_index("step")
report.format_table(setup.rename(columns={"duration_s": "time [s]"}), {"time [s]": "{:.0f}"})

# %% [markdown]
# The steps add up to {glue:text}`setup_total_s:.0f` s, which leaves {glue:text}`setup_margin_s:.0f` s
# ({glue:text}`margin_pct:.0f` % of the budget) for anything unplanned — one tangled cable, a
# failed hookup or a stale GNSS fix uses it up on that round. The augers dominate: if one
# insert-and-retract cycle takes much longer than {glue:text}`auger_s:.0f` s in real soil, or
# grows non-linearly on stony or compacted ground, the whole budget moves. With the paper's
# time accounting, operation outweighs setup by {glue:text}`tb_ratio:.1f`× (setup
# {glue:text}`setup_share_pct:.1f` % of the season); the Sobol study lets setup range from
# {glue:text}`setup_lo_s:.0f` to {glue:text}`setup_hi_s:.0f` s, but not the case where parallel
# augering itself fails. CableTract+ removes the per-strip Anchor reset altogether, which makes
# it partly an insurance against this risk.
#
# **The Anchor loosens its own ground.** The pile capacities are treated as properties of the
# soil. But each Anchor station screws its augers in and out many times a season, and soil that
# starts medium-dense (margins {glue:text}`margin_min_ratio:.2f`–{glue:text}`margin_max_ratio:.0f`× at P90)
# may drift toward the loose-sand case, where the heaviest co-designed tool already has
# {glue:text}`loose_worst_margin_ratio:.2f` of the augers it would need. Measuring that drift needs a
# field campaign on one station or a model of repeated insertion.
#
# **Auger wear.** Helical piles are qualified for one installation. Here they cycle many times a
# day, a regime without published wear or fatigue data: the helix edge may blunt, the shaft may
# fatigue at the coupling, the helix may bend out of line. The cost model has no auger
# replacement line; a prototype should log wear from its first day.
#
# **The steam-plough precedent.** In the 19th century pairs of steam engines on opposite
# headlands pulled ploughs on a cable, and the method disappeared in the early 20th. The usual
# reasons — crew per station, moving the engines after each strip, handling the cable, no
# continuous turn at the headland — are only partly answered by automation; the study does not
# analyse them.
#
# **Cable safety.** A {glue:text}`span_m:.0f` m cable under a pretension of {glue:text}`pretension` in
# an open field needs condition monitoring, runaway detection, exclusion zones and
# certification. The cable-safety study estimates recoil speeds, fatigue and aeroelastic
# limits; none of that replaces the certification a deployment would need.

# %% tags=["hide-input"]
report.headline(narrative.headline("limitations", s))

# %% tags=["remove-cell"]
# Reference-value checks against the paper (skipped when a study overrides parameters).
if check_reference:
    from ctlib.audit import assert_reproduced

    assert_reproduced(audit_narrative.claim_checks(s))
