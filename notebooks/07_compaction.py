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

# %% tags=["parameters"]
# papermill overrides these; the paper's values are checked only when nothing is overridden.
overrides = {}
check_reference = True
passes = 4
carriage_path_mode = "band_midline"

# %% tags=["hide-input"]
import logging

import pandas as pd

from ctlib import compaction, fields_io, params, plotting
from ctlib.audit import compaction as audit_compaction
from ctlib.audit import ledger_number
from ctlib.book import report

# the five corpus repairs are reported in the layout chapter, not as log lines here
logging.getLogger("ctlib.fields_io").addHandler(logging.NullHandler())
logging.getLogger("ctlib.fields_io").propagate = False

plotting.apply_style()
p = params.reference(**overrides)
check_reference = (
    check_reference
    and not p.overrides()
    and passes == compaction.PASSES_PER_SEASON
    and carriage_path_mode == "band_midline"
)
fields = fields_io.corpus()
tractor = compaction.running_gear("tractor")
carriage = compaction.running_gear("carriage")
options = {"passes": passes, "span_m": float(p.span_m), "strip_width_m": float(p.strip_width_m)}
season = compaction.field_compaction(fields, carriage_path_mode=carriage_path_mode, **options)
per_strip = compaction.field_compaction(fields, carriage_path_mode="per_strip", **options)
structural = compaction.field_compaction(
    fields,
    carriage_path_mode=carriage_path_mode,
    carriage_mass_kg=float(p.carriage_mass_kg),
    **options,
)
carriage_250 = compaction.running_gear("carriage", float(p.carriage_mass_kg))
examples = ["field_001", "field_011", "field_031"]
ex = season.loc[examples]
pressure_ratio = tractor.mean_pressure_kpa / carriage.mean_pressure_kpa
report.glue_many(
    {
        "tractor_mass_t": tractor.mass_kg / 1e3,
        "tractor_mean_kpa": tractor.mean_pressure_kpa,
        "tractor_max_kpa": tractor.max_pressure_kpa,
        "tractor_area_m2": tractor.contact_area_m2,
        "tractor_track_m": tractor.path_width_m,
        "tractor_gauge_m": tractor.gauge_m,
        "tractor_coverage": tractor.coverage_fraction,
        "carriage_mass_kg": carriage.mass_kg,
        "carriage_mean_kpa": carriage.mean_pressure_kpa,
        "carriage_area_m2": carriage.contact_area_m2,
        "roller_width_m": carriage.path_width_m,
        "passes": passes,
        "pressure_ratio": pressure_ratio,
        "pressure_ratio_sq": pressure_ratio**2,
        "area_ratio": tractor.contact_area_m2 / carriage.contact_area_m2,
        "tractor_index": tractor.index(passes),
        "carriage_index": carriage.index(passes),
        "index_ratio": tractor.index(passes) / carriage.index(passes),
        "red_min_ex": ex["area_reduction_pct"].min(),
        "red_max_ex": ex["area_reduction_pct"].max(),
        "carr_min_ex": ex["carriage_pct"].min(),
        "carr_max_ex": ex["carriage_pct"].max(),
        "red_min_corpus": season["area_reduction_pct"].min(),
        "red_median_corpus": season["area_reduction_pct"].median(),
        "red_min_field": season["area_reduction_pct"].idxmin(),
        "red_min_class": fields.loc[season["area_reduction_pct"].idxmin(), "shape_class"].replace(
            "_", " "
        ),
        "red_min_ha": season.loc[season["area_reduction_pct"].idxmin(), "area_m2"] / 1e4,
        "strip_carriage_pct": per_strip["carriage_pct"].iloc[0],
        "strip_red_pct": per_strip["area_reduction_pct"].iloc[0],
        "strip_width_m": p.strip_width_m,
        "span_m": p.span_m,
        "param_carriage_kg": p.carriage_mass_kg,
        "carriage_250_kpa": carriage_250.mean_pressure_kpa,
        "index_ratio_250": structural["index_ratio"].iloc[0],
        "tractor_pct_ex": ex["tractor_pct"].max(),
        "n_fields": len(fields),
        "paper_pressure_ratio": ledger_number("cmp_pressure_ratio"),
        "paper_pressure_sq": ledger_number("cmp_pressure_sq"),
        "paper_area_ratio": ledger_number("cmp_area_ratio"),
        "paper_index_ratio": ledger_number("cmp_index_ratio"),
        "paper_tractor_pct": ledger_number("cmp_field001_tractor"),
        "c1_area_pct": ledger_number("C1_thresholds", 0),
        "c1_index_x": ledger_number("C1_thresholds", 1),
    }
)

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
gear = pd.DataFrame(
    {
        "wheels": [f"{tractor.n_wheels} (front + rear)", f"{carriage.n_wheels} wide rollers"],
        "mass [kg]": [tractor.mass_kg, carriage.mass_kg],
        "contact area [m²]": [tractor.contact_area_m2, carriage.contact_area_m2],
        "mean p [kPa]": [tractor.mean_pressure_kpa, carriage.mean_pressure_kpa],
        "max p [kPa]": [tractor.max_pressure_kpa, carriage.max_pressure_kpa],
        "paper mean / max [kPa]": ["143 / 150", "31 / 31"],
    },
    index=pd.Index(["80 hp 4WD tractor", "CableTract carriage"], name="vehicle"),
)
report.format_table(
    gear,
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
# For each vehicle on each field, over a season of {glue:text}`passes` passes:
#
# * **compacted area.** The tractor runs over a share $f_t$ of the field on every pass. Its
#   two wheel tracks are {glue:text}`tractor_track_m:.1f` m wide together, and at a
#   {glue:text}`tractor_gauge_m:.1f` m spacing between passes $f_t$ =
#   {glue:text}`tractor_coverage:.1f`. The carriage runs along its path with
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
# {glue:text}`carr_min_ex:.2f` – {glue:text}`carr_max_ex:.2f` % of the soil against the
# tractor's {glue:text}`tractor_pct_ex:.0f` %: a reduction of compacted area of **{glue:text}`red_min_ex:.1f` –
# {glue:text}`red_max_ex:.1f` %**. Over the whole corpus the smallest reduction is
# {glue:text}`red_min_corpus:.1f` %, on {glue:text}`red_min_field`, a
# {glue:text}`red_min_ha:.2f` ha {glue:text}`red_min_class` field: on small irregular fields
# the bands overhang the outline and the carriage path is long for the area. The contact-energy index falls from {glue:text}`tractor_index:,.0f` to
# {glue:text}`carriage_index:,.1f` kPa² m², **{glue:text}`index_ratio:.1f` times less** on
# every field: the {glue:text}`pressure_ratio:.2f` times lower mean pressure, squared
# ({glue:text}`pressure_ratio_sq:.1f`), times the {glue:text}`area_ratio:.1f` times smaller
# contact area. The two reductions are different quantities and must not be multiplied.

# %% tags=["hide-input"]
paper_tab = audit_compaction.PAPER_FIELDS
comp = pd.DataFrame(
    {
        "class": fields.loc[examples, "shape_class"],
        "tractor compacted [%]": ex["tractor_pct"],
        "carriage compacted [%]": ex["carriage_pct"],
        "area reduction [%]": ex["area_reduction_pct"],
        "index reduction [×]": ex["index_ratio"],
        "paper (tractor / carriage / reduction / index)": [
            f"{paper_tab[f][0]} / {paper_tab[f][1]} / {paper_tab[f][2]} / 73" for f in examples
        ],
    }
)
report.format_table(
    comp,
    {
        "tractor compacted [%]": "{:.1f}",
        "carriage compacted [%]": "{:.3f}",
        "area reduction [%]": "{:.2f}",
        "index reduction [×]": "{:.1f}",
    },
)

# %% tags=["hide-input"] mystnb={"figure": {"caption": "Where each vehicle runs on the three example fields: the tractor's passes at its 1.8 m gauge (red) against the carriage's path along each piece of the 50 m planner bands at θ = 0 (green). The titles give the season's compacted fraction of each.", "name": "fig-compaction-maps"}}
fig, axes = plotting.figure("row", 1, 3)
for ax, fid in zip(axes, examples, strict=True):
    geom = fields.loc[fid, "geometry"]
    route = compaction.tractor_paths(geom, tractor.gauge_m).intersection(geom)
    for part in getattr(route, "geoms", [route]):
        ax.plot(*part.xy, color=plotting.COLORS["tractor"], lw=0.45, alpha=0.8)
    for line in compaction.carriage_paths(geom, float(p.span_m)).geoms:
        ax.plot(*line.xy, color=plotting.COLORS["carriage"], lw=2.6)
    for poly in getattr(geom, "geoms", [geom]):
        for ring in [poly.exterior, *poly.interiors]:
            ax.plot(*ring.xy, color=plotting.COLORS["reference"], lw=1.0)
    ax.set_aspect("equal")
    row = season.loc[fid]
    plotting.label(
        ax,
        "x [m]",
        "y [m]",
        f"{fid}: tractor {row['tractor_pct']:.0f} %, carriage {row['carriage_pct']:.2f} %",
    )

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
alt = pd.DataFrame(
    {
        "carriage compacted [%]": [
            season.loc["field_001", "carriage_pct"],
            per_strip.loc["field_001", "carriage_pct"],
            structural.loc["field_001", "carriage_pct"],
        ],
        "area reduction [%]": [
            season.loc["field_001", "area_reduction_pct"],
            per_strip.loc["field_001", "area_reduction_pct"],
            structural.loc["field_001", "area_reduction_pct"],
        ],
        "index reduction [×]": [
            season.loc["field_001", "index_ratio"],
            per_strip.loc["field_001", "index_ratio"],
            structural.loc["field_001", "index_ratio"],
        ],
    },
    index=pd.Index(
        [
            "band mid-lines, wheel-table load (paper)",
            f"every {p.strip_width_m:g} m strip crossed",
            f"band mid-lines, {p.carriage_mass_kg:g} kg structural mass",
        ],
        name="field_001, accounting",
    ),
)
report.format_table(
    alt,
    {
        "carriage compacted [%]": "{:.2f}",
        "area reduction [%]": "{:.1f}",
        "index reduction [×]": "{:.1f}",
    },
)

# %% [markdown]
# ## What it means, and the comparison with the paper
#
# Every number of tab:vehicle-pressures and tab:compaction is reproduced: the pressures
# ({glue:text}`tractor_mean_kpa:.1f` / {glue:text}`tractor_max_kpa:.0f` and
# {glue:text}`carriage_mean_kpa:.2f` kPa), the pressure ratio {glue:text}`pressure_ratio:.2f`
# (paper {glue:text}`paper_pressure_ratio:.1f`), its square {glue:text}`pressure_ratio_sq:.1f`
# (≈{glue:text}`paper_pressure_sq:.0f`), the contact-area ratio {glue:text}`area_ratio:.1f`
# (≈{glue:text}`paper_area_ratio:.1f`), the index reduction {glue:text}`index_ratio:.1f`
# (≈{glue:text}`paper_index_ratio:.0f`)
# and the compacted fractions and reductions of the three fields. The paper's
# {glue:text}`paper_tractor_pct:.0f` % for the tractor is a coverage fraction of
# {glue:text}`tractor_coverage:.1f` per pass (two wheel tracks over the gauge), not the
# "whole field every pass" of its figure caption; with full coverage the tractor's fraction
# doubles and the reduction rises further. Both C1 thresholds of the paper (at least {glue:text}`c1_area_pct:.0f` % less
# compacted area and {glue:text}`c1_index_x:.0f` times less contact energy) hold on all
# {glue:text}`n_fields` fields, under the paper's
# accounting. Under the per-strip accounting the area claim falls short of the {glue:text}`c1_area_pct:.0f` %
# threshold, while the pressure claim does not depend on it. A depth-resolved stress model
# (Söhne's kernel) would refine the index but is not needed for any number of the paper.
# All claims are listed in the {ref}`audit <ch-audit>`.

# %% [markdown]
# ## Away from the reference
#
# The field-compaction model with spans, strip widths and pass counts other than the reference's. These rows exist for the regression baseline: a formula error that vanishes at the
# reference point still changes them.

# %% tags=["hide-input"]
off_in = pd.DataFrame(
    {"span_m": [30.0, 80.0, 120.0], "strip_width_m": [1.0, 2.0, 3.0], "passes": [2.0, 4.0, 6.0]}
)
off_rows = [
    compaction.field_compaction(fields, span_m=s, strip_width_m=w, passes=n)
    .select_dtypes("number")
    .mean()
    for s, w, n in off_in.itertuples(index=False)
]
report.off_reference_table(off_in, pd.DataFrame(off_rows).iloc[:, :4])

# %% tags=["hide-input"]
report.headline(
    {
        "tractor_mean_pressure_kpa": tractor.mean_pressure_kpa,
        "carriage_mean_pressure_kpa": carriage.mean_pressure_kpa,
        "pressure_ratio": pressure_ratio,
        "contact_area_ratio": tractor.contact_area_m2 / carriage.contact_area_m2,
        "index_ratio": tractor.index(passes) / carriage.index(passes),
        "field_001_carriage_pct": season.loc["field_001", "carriage_pct"],
        "field_011_carriage_pct": season.loc["field_011", "carriage_pct"],
        "field_031_carriage_pct": season.loc["field_031", "carriage_pct"],
        "field_001_area_reduction_pct": season.loc["field_001", "area_reduction_pct"],
        "field_031_area_reduction_pct": season.loc["field_031", "area_reduction_pct"],
        "corpus_min_area_reduction_pct": season["area_reduction_pct"].min(),
        "per_strip_carriage_pct": per_strip.loc["field_001", "carriage_pct"],
    }
)

# %% tags=["remove-cell"]
# Reference-value checks against the paper (skipped when a study overrides parameters).
if check_reference:
    from ctlib.audit import assert_reproduced

    assert_reproduced(audit_compaction.claim_checks())
