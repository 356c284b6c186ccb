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
# (ch-compaction)=
# # Compaction
#
# The heavy parts of a CableTract, the Main Unit and the Anchor, stay on the headland; inside
# the field only the carriage rolls, on two wide rollers. A tractor of the same job class
# weighs about four tonnes and drives over the field on every operation. This chapter asks how
# much less soil the carriage compacts and how much less hard it presses on it, with static
# contact pressures from the literature and the strip plans of the
# {ref}`coverage planner <ch-layout>`.

# %% tags=["parameters", "remove-cell"]
# papermill overrides these; the paper's values are checked only when nothing is overridden.
overrides = {}
check_reference = True
passes = 4
carriage_path_mode = "band_midline"

# %% tags=["hide-input"]
import logging

from ctlib import compaction, params
from ctlib.audit import compaction as audit_compaction
from ctlib.book import report
from ctlib.figures import compaction as figures

# the five corpus repairs are reported in the layout chapter, not as log lines here
logging.getLogger("ctlib.fields_io").addHandler(logging.NullHandler())
logging.getLogger("ctlib.fields_io").propagate = False

p = params.reference(**overrides)
check_reference = (
    check_reference
    and not p.overrides()
    and passes == compaction.PASSES_PER_SEASON
    and carriage_path_mode == "band_midline"
)
options = {"passes": passes, "carriage_path_mode": carriage_path_mode}
s = compaction.summary(p, **options)
report.glue_many({**s, **audit_compaction.paper_numbers()})

# %% [markdown]
# ## Two running gears
#
# The reference tractor is an 80 hp four-wheel-drive machine with {glue:text}`tractor_mass_t:.1f` t
# on four tyres (front and rear loads and contact areas in `data/vehicles_compaction.csv`).
# Its mean contact pressure, weighted by the load each wheel carries, is
# {glue:text}`tractor_mean_kpa:.0f` kPa, in the range that field measurements report for
# tractors of this size. The carriage puts {glue:text}`carriage_mass_kg:.0f` kg on two rollers
# and presses with {glue:text}`carriage_mean_kpa:.2f` kPa, below the roughly 50 kPa at which
# clay soils begin to compact.

# %% tags=["hide-input"]
report.format_table(
    audit_compaction.gear_table(),
    {
        "mass [kg]": "{:,.0f}",
        "contact area [m²]": "{:.2f}",
        "mean p [kPa]": "{:.2f}",
        "max p [kPa]": "{:.2f}",
    },
)

# %% [markdown]
# ## Four metrics per vehicle and field
#
# For each vehicle on each field, over a season of {glue:text}`n_passes` passes:
#
# * **compacted area.** The tractor runs over a share $f_t$ of the field on every pass. Its
#   two wheel tracks are {glue:text}`tractor_track_m:.1f` m wide together, and at a
#   {glue:text}`tractor_gauge_m:.1f` m spacing between passes $f_t$ =
#   {glue:text}`tractor_coverage_frac:.1f`. The carriage runs along its path with
#   {glue:text}`roller_width_m:.1f` m of roller on the ground, so
#
#   $$A_\text{tractor} = A\,f_t\,k, \qquad A_\text{carriage} = \ell_\text{path}\,b_r\,k,$$
#
#   with $k$ passes, roller width $b_r$ and, as in the paper, a path of one line along the
#   middle of each piece of the planner's {glue:text}`span_m:.0f` m bands at θ = 0
#   ($\ell_\text{path} = \sum_i \ell_i$, spec decision D-11). Both are capped at $A\,k$;
# * **compacted fraction**, the compacted area over $A\,k$;
# * **mean pressure**, the load-weighted mean of the wheel pressures $p_j = W_j / A_j$;
# * **contact-energy index**
#
#   $$I = k \sum_j p_j^2 A_j \quad [\mathrm{kPa^2\,m^2}],$$
#
#   squared in pressure because the stress a wheel sends into the soil grows roughly with the
#   square of its surface load. It depends on the running gear only, not on the field.
#
# ## Compaction of three fields
#
# On the three example fields of the planner chapter the carriage traffics
# {glue:text}`carr_min_ex_pct:.2f` – {glue:text}`carr_max_ex_pct:.2f` % of the soil against the
# tractor's {glue:text}`tractor_pct_ex:.0f` %: a reduction of compacted area of **{glue:text}`red_min_ex_pct:.1f` –
# {glue:text}`red_max_ex_pct:.1f` %**. Over the whole corpus the smallest reduction is
# {glue:text}`red_min_corpus_pct:.1f` %, on {glue:text}`red_min_field`, a
# {glue:text}`red_min_ha:.2f` ha {glue:text}`red_min_class` field: on small irregular fields
# the bands overhang the outline and the carriage path is long for the area. The contact-energy index falls from {glue:text}`tractor_index_kpa2_m2:,.0f` to
# {glue:text}`carriage_index_kpa2_m2:,.1f` kPa² m², **{glue:text}`index_ratio:.1f` times less** on
# every field: the {glue:text}`pressure_ratio:.2f` times lower mean pressure, squared
# ({glue:text}`pressure_sq_ratio:.1f`), times the {glue:text}`area_ratio:.1f` times smaller
# contact area. The two reductions are different quantities and must not be multiplied.

# %% tags=["hide-input"]
report.format_table(
    audit_compaction.example_fields_table(params=p, **options),
    {
        "tractor compacted [%]": "{:.1f}",
        "carriage compacted [%]": "{:.3f}",
        "area reduction [%]": "{:.2f}",
        "index reduction [×]": "{:.1f}",
    },
)

# %% tags=["hide-input"] mystnb={"figure": {"caption": "Where each vehicle runs on the three example fields: the tractor's passes at its 1.8 m gauge (red) against the carriage's path along each piece of the 50 m planner bands at θ = 0 (green). The titles give the season's compacted fraction of each.", "name": "fig-compaction-maps"}}
fig = figures.traffic_maps(p, **options)

# %% [markdown]
# ## How much the accounting matters
#
# The carriage path of the paper, one line per {glue:text}`span_m:.0f` m band, is the most favourable reading. In
# the reference design the carriage works one {glue:text}`strip_width_m:.1f` m strip per round
# and therefore crosses the field once per strip. Charged that way, the carriage traffics
# {glue:text}`strip_carriage_pct:.1f` % of the soil, and the reduction of compacted area on
# field_001 falls to {glue:text}`strip_red_pct:.0f` % (set `carriage_path_mode="per_strip"`). The
# pressure-based index is untouched by this choice. The carriage load is also a choice: the
# wheel table carries {glue:text}`carriage_mass_kg:.0f` kg, while the parameter set gives the
# carriage's structural mass as {glue:text}`param_carriage_kg:.0f` kg; with that mass the roller
# pressure is {glue:text}`carriage_250_kpa:.1f` kPa and the index reduction
# {glue:text}`index_ratio_250:.1f` times. Neither number includes the vertical pull of the
# tensioned cable or the implement's downforce, which would load the rollers more.

# %% tags=["hide-input"]
report.format_table(
    compaction.accounting_table(p, passes=passes),
    {
        "carriage compacted [%]": "{:.2f}",
        "area reduction [%]": "{:.1f}",
        "index reduction [×]": "{:.1f}",
    },
)

# %% [markdown]
# ## What it means, and the comparison with the paper
#
# Every number of the paper's vehicle-pressure and compaction tables is reproduced: the pressures
# ({glue:text}`tractor_mean_kpa:.1f` / {glue:text}`tractor_max_kpa:.0f` and
# {glue:text}`carriage_mean_kpa:.2f` kPa), the pressure ratio {glue:text}`pressure_ratio:.2f`
# (paper {glue:text}`paper_pressure_ratio:.1f`), its square {glue:text}`pressure_sq_ratio:.1f`
# (≈{glue:text}`paper_pressure_sq_ratio:.0f`), the contact-area ratio {glue:text}`area_ratio:.1f`
# (≈{glue:text}`paper_area_ratio:.1f`), the index reduction {glue:text}`index_ratio:.1f`
# (≈{glue:text}`paper_index_ratio:.0f`)
# and the compacted fractions and reductions of the three fields. The paper's
# {glue:text}`paper_tractor_pct:.0f` % for the tractor is a coverage fraction of
# {glue:text}`tractor_coverage_frac:.1f` per pass (two wheel tracks over the gauge), not the
# "whole field every pass" of its figure caption; with full coverage the tractor's fraction
# doubles and the reduction rises further. Both C1 thresholds of the paper (at least {glue:text}`c1_area_pct:.0f` % less
# compacted area and {glue:text}`c1_index_ratio:.0f` times less contact energy) hold on all
# {glue:text}`n_fields` fields, under the paper's
# accounting. Under the per-strip accounting the area claim falls short of the {glue:text}`c1_area_pct:.0f` %
# threshold, while the pressure claim does not depend on it. A depth-resolved stress model
# (Söhne's kernel, {cite:p}`sohne1953druck`) would refine the index but is not needed for any number of the paper.
# All claims are listed in the {ref}`audit <ch-audit>`.

# %% [markdown]
# ## Away from the reference
#
# The field-compaction model with spans, strip widths and pass counts other than the reference's. These rows exist for the regression baseline: a formula error that vanishes at the
# reference point still changes them.

# %% tags=["hide-input"]
report.off_reference_table(*compaction.off_reference_cases())

# %% tags=["remove-cell"]
report.headline({name: s[key] for name, key in compaction.HEADLINE_KEYS.items()})

# %% tags=["remove-cell"]
# Reference-value checks against the paper (skipped when a study overrides parameters).
if check_reference:
    from ctlib.audit import assert_reproduced

    assert_reproduced(audit_compaction.claim_checks())
