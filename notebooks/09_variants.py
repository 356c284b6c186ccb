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
# (ch-variants)=
# # Architectural variants
#
# Is the two-module design — one Main Unit, one Anchor, one cable, a drive that recovers a
# little energy on the return leg — the only reasonable layout, or would a different topology
# change the verdict? The paper compares three configurations: the co-designed baseline,
# *CableTract+* with a Main Unit in each corner of the field, and a cheaper drive without
# recovery. Each variant here is a function that rewrites a few entries of the reference
# parameter set (`ctlib.variants`); all of them are then evaluated together, as one array, by
# the same screening function as everything else. No variant has code of its own, so the rows
# can only differ where the transformation says they do.

# %% tags=["parameters"]
# papermill overrides these; the paper's values are checked only when nothing is overridden.
overrides = {}
check_reference = True

# %% tags=["hide-input"]
import matplotlib.patches as mpatches
import numpy as np
import pandas as pd

from ctlib import economics, params, plotting, variants
from ctlib.audit import ledger_number
from ctlib.audit import variants as audit_variants
from ctlib.book import report

plotting.apply_style()
p = params.reference(**overrides)
check_reference = check_reference and not p.overrides()

table = variants.compare(p=p)
table_min = variants.compare(p=p, throughput_mode="min")
catalogue = variants.catalogue()
modelled = [k for k, v in catalogue.items() if v.transform is not None]
table_all = variants.compare(modelled, p=p)
front = variants.non_dominated(table)
base, plus, uni = (table.loc[k] for k in variants.COMPARED)
p_plus = variants.cabletract_plus(p)
npv_base = float(economics.npv_replacement_eur(p))
npv_plus = float(economics.npv_replacement_eur(p_plus))
payback_base = float(economics.discounted_payback_yr(p))

report.glue_many(
    {
        "load_split": variants.PLUS_LOAD_SPLIT,
        "tension_relief_pct": variants.tension_relief_pct(),
        "setup_reduction_pct": 100 * variants.PLUS_SETUP_REDUCTION,
        "width_multiplier": variants.PLUS_WIDTH_MULTIPLIER,
        "capex_multiplier": variants.PLUS_CAPEX_MULTIPLIER,
        "plus_draft_n": p_plus.draft_n,
        "plus_setup_s": p_plus.setup_time_s,
        "plus_width_m": p_plus.strip_width_m,
        "base_setup_s": p.setup_time_s,
        "base_width_m": p.strip_width_m,
        "draft_n": p.draft_n,
        "plus_capex": plus["capex_eur"],
        "plus_capex_items": variants.plus_itemised_capex_eur(p),
        "main_unit_eur": p.main_unit_eur,
        "eta_effective": p.eta_effective,
        "eta_one_way": p.eta_one_way,
        "regen_drive_eur": p.regen_drive_eur,
        "base_tp": base["throughput_dec_per_day"],
        "plus_tp": plus["throughput_dec_per_day"],
        "uni_tp": uni["throughput_dec_per_day"],
        "plus_tp_ratio": plus["throughput_dec_per_day_ratio"],
        "plus_energy_ratio": plus["energy_wh_per_decare_ratio"],
        "plus_capex_ratio": plus["capex_eur_ratio"],
        "plus_payback_ratio": plus["simple_payback_months_ratio"],
        "base_energy": base["energy_wh_per_decare"],
        "plus_energy": plus["energy_wh_per_decare"],
        "uni_energy": uni["energy_wh_per_decare"],
        "uni_energy_pct": 100 * (uni["energy_wh_per_decare_ratio"] - 1),
        "base_payback": base["simple_payback_months"],
        "plus_payback": plus["simple_payback_months"],
        "uni_payback": uni["simple_payback_months"],
        "base_surplus": base["surplus_w"],
        "plus_surplus": plus["surplus_w"],
        "uni_surplus": uni["surplus_w"],
        "base_speed": base["loaded_speed_kmh"],
        "uni_speed": uni["loaded_speed_kmh"],
        "plus_speed": plus["loaded_speed_kmh"],
        "speed_ref_kmh": p.speed_ref_kmh,
        "speed_max_kmh": p.speed_max_kmh,
        "plus_tp_min": table_min.loc["plus", "throughput_dec_per_day"],
        "plus_tp_min_ratio": table_min.loc["plus", "throughput_dec_per_day_ratio"],
        "n_front": int(front.sum()),
        "plus_delta_capex": variants.replacement_capex_delta_eur(plus["capex_eur"], p),
        "base_delta_capex": variants.replacement_capex_delta_eur(base["capex_eur"], p),
        "npv_base": npv_base,
        "npv_plus": npv_plus,
        "payback_base_yr": payback_base,
        "farm_area": p.farm_area_ha_per_yr,
        "pulley_tp_pct": 100
        * (table_all.loc["circular_pulley", "throughput_dec_per_day_ratio"] - 1),
        "drone_tp_pct": 100
        * (table_all.loc["drone_alignment", "throughput_dec_per_day_ratio"] - 1),
        "pulley_angle": variants.PULLEY_MAX_ANGLE_DEG,
        "sales_margin_pct": p.sales_margin_pct,
        "n_rows": len(table),
        "pulley_setup_factor": variants.PULLEY_SETUP_FACTOR,
        "pulley_extra_eur": variants.PULLEY_EXTRA_EUR,
        "drone_saving_s": variants.DRONE_SETUP_SAVING_S,
        "drone_extra_eur": variants.DRONE_EXTRA_EUR,
        "paper_plus_tp_ratio": ledger_number("var_plus_throughput", 1),
        "paper_payback_alt": ledger_number("var_base_simple_payback_alt"),
        "paper_base_payback": ledger_number("var_base_payback"),
        "paper_plus_energy": ledger_number("var_plus_energy"),
    }
)

# %% [markdown]
# ## The three configurations as parameter changes
#
# **Baseline.** The reference set unchanged, with the four-quadrant drive and its effective
# efficiency {glue:text}`eta_effective:.3f`.
#
# **CableTract+.** Four Main Units sit at the corners of a rectangular field and two of them
# pull the carriage at any moment, so the carriage can be steered over the whole plane and no
# Anchor has to be moved between strips. Three parameters change:
#
# $$F_d \to 0.707\,F_d,\qquad t_s \to (1 - 0.6)\,t_s,\qquad w \to 1.5\,w .$$
#
# Two cables at right angles share the draft, so each carries {glue:text}`load_split:.3f` of
# it ({glue:text}`plus_draft_n:.0f` N instead of {glue:text}`draft_n:.0f` N, a relief of
# {glue:text}`tension_relief_pct:.1f` % per cable). Without the Anchor reset the setup per round
# falls by {glue:text}`setup_reduction_pct:.0f` % ({glue:text}`base_setup_s:.0f` s →
# {glue:text}`plus_setup_s:.0f` s), and servoing in two axes allows a strip of
# {glue:text}`plus_width_m:.2f` m instead of {glue:text}`base_width_m:.1f` m. The capex is
# {glue:text}`capex_multiplier:.2f` times the baseline's, {glue:text}`plus_capex:,.0f` EUR
# (spec decision D-22). Itemised — four Main Units at {glue:text}`main_unit_eur:,.0f` EUR and
# one battery, PV array, wind turbine and installation shared by all — the bill comes to
# {glue:text}`plus_capex_items:,.0f` EUR; the multiplier is used because the paper's payback
# needs it, and the two differ by less than 0.1 %.
#
# **Unidirectional.** The four-quadrant drive is replaced by a one-way drive: the energy budget
# uses the one-way efficiency {glue:text}`eta_one_way:.2f` and the capex drops by the
# {glue:text}`regen_drive_eur:.0f` EUR of the drive premium.

# %% [markdown]
# ## The comparison
#
# All three rows come from one call of the screening model with array-valued parameters. The
# simple payback is the capex with a {glue:text}`sales_margin_pct:.0f` % sales margin divided
# by the diesel the reference tractor would burn on the energy-limited area, without
# discounting or maintenance — a harsher test than the economics chapter's discounted payback,
# applied to all rows alike.


# %% tags=["hide-input"]
def _with_ratio(column: str, fmt: str) -> list[str]:
    return [
        fmt.format(v) if k == "baseline" else f"{fmt.format(v)} ({r:.2f}×)"
        for k, v, r in zip(table.index, table[column], table[f"{column}_ratio"], strict=True)
    ]


shown = pd.DataFrame(
    {
        "throughput [dec/day]": _with_ratio("throughput_dec_per_day", "{:.1f}"),
        "energy [Wh/dec]": _with_ratio("energy_wh_per_decare", "{:.0f}"),
        "capex [EUR]": _with_ratio("capex_eur", "{:,.0f}"),
        "simple payback [months]": _with_ratio("simple_payback_months", "{:.1f}"),
        "surplus [W]": [f"{v:.0f}" for v in table["surplus_w"]],
    },
    index=pd.Index(table["name"], name="variant"),
)
shown

# %% tags=["hide-input"] mystnb={"figure": {"caption": "The three configurations on five measures (ratios to the baseline above the bars; the baseline is outlined in black). CableTract+ multiplies the daily area and halves the energy per decare, but at more than twice the capex its simple payback is longer; dropping the recovery drive changes little.", "name": "fig-variants-bars"}}
metrics = {
    "throughput_dec_per_day": "Throughput\n[dec/day]",
    "energy_wh_per_decare": "Energy per decare\n[Wh/dec]",
    "capex_eur": "Capex\n[kEUR]",
    "simple_payback_months": "Simple payback\n[months]",
    "surplus_w": "Surplus power\n[W]",
}
colors = [plotting.COLORS["baseline"], plotting.COLORS["cabletract"], plotting.COLORS["limit"]]
short = ["baseline", "CableTract+", "unidirect."]
fig, axes = plotting.figure("row", 1, len(metrics))
for ax, (column, title) in zip(axes, metrics.items(), strict=True):
    values = table[column] / (1000.0 if column == "capex_eur" else 1.0)
    bars = ax.bar(range(3), values, color=colors, width=0.7)
    bars[0].set_edgecolor(plotting.COLORS["reference"])
    bars[0].set_linewidth(1.8)
    ratio_col = f"{column}_ratio"
    for i, bar in enumerate(bars[1:], start=1):
        ax.annotate(
            f"{table[ratio_col].iloc[i]:.2f}×",
            (bar.get_x() + bar.get_width() / 2, bar.get_height()),
            xytext=(0, 3),
            textcoords="offset points",
            ha="center",
            fontsize=8.5,
        )
    ax.set_xticks(range(3), short, rotation=30, ha="right")
    ax.set_ylim(0, 1.15 * values.max())
    ax.grid(axis="x", visible=False)
    plotting.label(ax, "", "", title)

# %% [markdown]
# **CableTract+ buys area, not money.** It works {glue:text}`plus_tp:.1f` decares a day,
# {glue:text}`plus_tp_ratio:.2f` times the baseline, at {glue:text}`plus_energy_ratio:.2f`
# times the energy per decare: a lighter pull per cable and a wider strip both cut the work
# per decare. But the capex grows {glue:text}`plus_capex_ratio:.2f`× while the fuel saving
# grows only with the area, so the simple payback lengthens from
# {glue:text}`base_payback:.1f` to {glue:text}`plus_payback:.1f` months
# ({glue:text}`plus_payback_ratio:.2f`×). Against a diesel tractor bought anyway (the
# economics chapter's replacement frame) the contrast is sharper: the capital at risk is
# {glue:text}`plus_delta_capex:,.0f` EUR instead of {glue:text}`base_delta_capex:,.0f` EUR, and
# on the same {glue:text}`farm_area:.0f` ha/yr farm the NPV turns from
# {glue:text}`npv_base:+,.0f` EUR to {glue:text}`npv_plus:+,.0f` EUR. The variant makes sense
# only where calendar time is the constraint — a large rectangular field and a short working
# window — and it is impossible where four corner stations cannot be placed.
#
# **Regeneration is a small lever on flat ground.** Without it the energy per decare rises
# from {glue:text}`base_energy:.1f` to {glue:text}`uni_energy:.1f` Wh
# ({glue:text}`uni_energy_pct:.1f` %), the daily area drops from {glue:text}`base_tp:.2f` to
# {glue:text}`uni_tp:.2f` decares and the simple payback grows to
# {glue:text}`uni_payback:.1f` months — even though the drive is {glue:text}`regen_drive_eur:.0f`
# EUR cheaper. Since the credit of the four-quadrant drive is itself an assumption (see the
# {ref}`reference chapter <ch-reference>`), the case for it rests on smooth torque control and
# on slopes rather than on this table.
#
# **Why the surplus moves the "wrong" way.** The surplus column is the harvest power minus the
# power drawn while pulling at the loaded speed that fills the work window (spec decision
# D-19). The unidirectional design works fewer rounds in the same window, so its implied speed
# is lower ({glue:text}`uni_speed:.2f` against {glue:text}`base_speed:.2f` km/h) and so is its
# draw: its surplus, {glue:text}`uni_surplus:.0f` W, is *higher* than the baseline's
# {glue:text}`base_surplus:.0f` W although it converts the harvest less well. CableTract+ pulls
# a lighter load and shows {glue:text}`plus_surplus:.0f` W. A larger surplus here is not a
# better design; it is unused harvest.
#
# **The time limit is not applied.** As everywhere in the book the throughput is the
# energy-limited off-grid area (spec decision D-02). CableTract+ reaches it at an implied
# {glue:text}`plus_speed:.2f` km/h, inside the {glue:text}`speed_max_kmh:.1f` km/h window, but
# at the nominal {glue:text}`speed_ref_kmh:.1f` km/h the time budget of eq:time would allow
# only {glue:text}`plus_tp_min:.1f` decares a day ({glue:text}`plus_tp_min_ratio:.2f`×). The
# {glue:text}`paper_plus_tp_ratio:.2f`× of the paper therefore assumes that the robot pulls faster than nominal all day.
#
# **None of the three dominates another.** On throughput, energy per decare, capex and simple
# payback, {glue:text}`n_front` of {glue:text}`n_rows` rows are Pareto non-dominated: CableTract+ wins the first
# two and loses the last two, the unidirectional drive is cheaper but worse on the rest. This
# is the whole answer the study gives to its question about Pareto-optimal designs (spec
# decision D-36); no surrogate model or multi-objective search is run.

# %% tags=["hide-input"] mystnb={"figure": {"caption": "CableTract+ in plan view (schematic): a Main Unit at each corner of a rectangular field, two cables pulling the carriage (green), the other two holding it at standby (grey, dashed). Each active cable carries about 0.707 of the draft; the carriage is steered in two axes and no Anchor is needed.", "name": "fig-variants-plus-plan"}}
fig, ax = plotting.figure("single")
field_w, field_h = 10.0, 6.0
ax.add_patch(
    mpatches.Rectangle(
        (0, 0), field_w, field_h, color=plotting.COLORS["pv"], alpha=0.15, lw=0, zorder=0
    )
)
corners = {"NW": (0.0, field_h), "NE": (field_w, field_h), "SW": (0.0, 0.0), "SE": (field_w, 0.0)}
carriage = np.array([5.8, 3.2])
for name, (x, y) in corners.items():
    active = name in ("NW", "SW")
    ax.plot(
        [x, carriage[0]],
        [y, carriage[1]],
        color=plotting.COLORS["cabletract"] if active else plotting.COLORS["limit"],
        lw=2.4 if active else 1.4,
        ls="-" if active else "--",
        zorder=1,
    )
    ax.add_patch(
        mpatches.FancyBboxPatch(
            (x - 0.45, y - 0.35),
            0.9,
            0.7,
            boxstyle="round,pad=0.05",
            color=plotting.COLORS["main_unit"],
            zorder=3,
        )
    )
    ax.text(x, y, "MU", color="white", ha="center", va="center", fontsize=8, zorder=4)
ax.add_patch(
    mpatches.Rectangle(
        carriage - [0.2, 0.45], 0.4, 0.9, color=plotting.COLORS["carriage"], zorder=3
    )
)
ax.annotate(
    "",
    carriage + np.array([1.2, 0]),
    carriage + np.array([0.25, 0]),
    arrowprops={"arrowstyle": "-|>", "color": plotting.COLORS["tractor"], "lw": 1.6},
)
ax.text(*(carriage + np.array([1.3, 0])), "$F_d$", color=plotting.COLORS["tractor"], va="center")
ax.text(
    2.2,
    4.9,
    f"$T \\approx F_d/\\sqrt{{2}}$ = {p_plus.draft_n:.0f} N",
    rotation=-22,
    color=plotting.COLORS["cabletract"],
    fontsize=9,
)
ax.annotate(
    "2-D sweep",
    carriage + np.array([-0.3, -0.5]),
    xytext=(2.4, 1.0),
    arrowprops={"arrowstyle": "->", "ls": ":", "color": plotting.COLORS["reference"]},
    fontsize=9,
    style="italic",
)
ax.text(field_w / 2, -0.9, "rectangular field, no Anchor", ha="center", fontsize=9)
ax.legend(
    handles=[
        mpatches.Patch(color=plotting.COLORS["cabletract"], label="pulling cable"),
        mpatches.Patch(color=plotting.COLORS["limit"], label="standby cable"),
        mpatches.Patch(color=plotting.COLORS["main_unit"], label="Main Unit"),
        mpatches.Patch(color=plotting.COLORS["carriage"], label="carriage"),
    ],
    loc="upper center",
    bbox_to_anchor=(0.5, -0.08),
    ncol=4,
)
ax.set_xlim(-1.0, field_w + 1.0)
ax.set_ylim(-1.3, field_h + 0.8)
ax.set_aspect("equal")
_ = ax.axis("off")

# %% [markdown]
# ## Variants considered (tab:variants)
#
# The paper names seven members of the family. Two setup-side variants are implemented as
# transformations but kept out of the comparison, because setup is a small part of the daily
# time budget (see the layout chapter): a swivelling output pulley (the cable may leave the
# drum at up to ±{glue:text}`pulley_angle:.0f`°, setup ×
# {glue:text}`pulley_setup_factor:.2f`, +{glue:text}`pulley_extra_eur:.0f` EUR) and drone-placed
# alignment markers (setup − {glue:text}`drone_saving_s:.1f` s,
# +{glue:text}`drone_extra_eur:.0f` EUR), both constants of the original study. For
# completeness their screening results are in the last column: they raise the off-grid area by
# {glue:text}`pulley_tp_pct:.1f` % and {glue:text}`drone_tp_pct:.1f` % — through the time
# budget, a shorter setup lowers the implied speed and the pulling draw, leaving more of the
# harvest for the battery. That is more than the paper's argument allows (setup is a tenth of
# the day, so at most about 9 %): in the screening model the setup time acts on the energy
# balance through the implied speed, not only on the clock. The exclusion is kept, as in the
# paper, but it rests on the time budget rather than on these numbers. Two further ideas are
# deferred without a model.

# %% tags=["hide-input"]
status = pd.DataFrame(
    {
        "description": [v.description for v in catalogue.values()],
        "status": [v.status for v in catalogue.values()],
        "screening [dec/day]": [
            f"{table_all.loc[k, 'throughput_dec_per_day']:.2f}" if k in table_all.index else "–"
            for k in catalogue
        ],
    },
    index=pd.Index([v.name for v in catalogue.values()], name="variant"),
)
status

# %% [markdown]
# ## Comparison with the paper
#
# Every cell of tab:variants-numbers is reproduced within half a percent, with the ratios to
# their printed precision. Two inconsistencies of the paper are resolved rather than copied.
# Its reconciliation paragraph quotes a {glue:text}`paper_payback_alt:.1f`-month baseline payback against the
# table's {glue:text}`paper_base_payback:.1f`; only the table's value follows from one formula for all three rows (a {glue:text}`sales_margin_pct:.0f` % sales
# margin), and {glue:text}`paper_payback_alt:.1f` would need a 13.7 % margin (spec decision D-05). It also says that
# CableTract+ "roughly doubles" the area per pass while the model multiplies the width by {glue:text}`width_multiplier:.1f`,
# which is what the {glue:text}`paper_plus_energy:.0f` Wh per decare requires (D-22). And the paper's remark that the
# unidirectional throughput "barely moves because it is bound by the soil-draft envelope" does
# not describe the model: the throughput moves little because it is energy-limited and the
# energy per decare changes by only {glue:text}`uni_energy_pct:.1f` %. Every claim of the
# chapter is checked in the {ref}`audit <ch-audit>`.

# %% tags=["hide-input"]
paper = pd.DataFrame(
    {
        "paper": [
            "11.6 / 30.2 / 11.5",
            "889 / 467 / 921",
            "35 870 / 81 784 / 35 570",
            "121.3 / 145.3 / 124.6",
            "249 / 884 / 291",
        ],
        "ours": [
            " / ".join(f"{v:.2f}" for v in table["throughput_dec_per_day"]),
            " / ".join(f"{v:.1f}" for v in table["energy_wh_per_decare"]),
            " / ".join(f"{v:,.0f}" for v in table["capex_eur"]),
            " / ".join(f"{v:.2f}" for v in table["simple_payback_months"]),
            " / ".join(f"{v:.1f}" for v in table["surplus_w"]),
        ],
    },
    index=pd.Index(
        [
            "throughput [dec/day]",
            "energy [Wh/dec]",
            "capex [EUR]",
            "simple payback [months]",
            "surplus [W]",
        ],
        name="baseline / CableTract+ / unidirectional",
    ),
)
paper

# %% [markdown]
# ## Away from the reference
#
# The variant comparison for a base design with another span and draft. These rows exist for the regression baseline: a formula error that vanishes at the
# reference point still changes them.

# %% tags=["hide-input"]
off_p = params.reference(span_m=80.0, draft_n=2500.0, eta_one_way=0.6)
off_t = variants.compare(["baseline", "plus", "unidirectional"], off_p)
report.off_reference_table(
    pd.DataFrame({"variant": list(off_t.index)}),
    off_t[["throughput_dec_per_day", "energy_wh_per_decare", "capex_eur", "simple_payback_months"]],
)

# %% tags=["hide-input"]
report.headline(
    {
        "base_throughput_dec_per_day": base["throughput_dec_per_day"],
        "plus_throughput_dec_per_day": plus["throughput_dec_per_day"],
        "uni_throughput_dec_per_day": uni["throughput_dec_per_day"],
        "plus_energy_wh_per_decare": plus["energy_wh_per_decare"],
        "uni_energy_wh_per_decare": uni["energy_wh_per_decare"],
        "plus_simple_payback_months": plus["simple_payback_months"],
        "uni_simple_payback_months": uni["simple_payback_months"],
        "plus_surplus_w": plus["surplus_w"],
        "uni_surplus_w": uni["surplus_w"],
        "plus_npv_replacement_eur": npv_plus,
    }
)

# %% tags=["remove-cell"]
# Reference-value checks against the paper (skipped when a study overrides parameters).
if check_reference:
    from ctlib.audit import assert_reproduced

    assert_reproduced(audit_variants.claim_checks())
