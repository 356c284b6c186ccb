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
# (ch-reference)=
# # The reference design and the screening model
#
# Every headline number of the study is computed for one parameter set, the *co-designed
# reference*. This chapter lays that set out, then follows one round of work (a loaded pull
# of the carriage along the cable, the return, and the step of both modules to the next strip)
# through the screening model that turns it into energy per decare, daily area and payback.
# The same function, `ctlib.screening.evaluate`, is what the variants, the Monte Carlo,
# the Sobol study and the envelope call later on, with arrays instead of scalars.

# %% tags=["parameters"]
# Study knobs (papermill): parameter overrides; paper checks run only without them.
overrides = {}
check_reference = True

# %% tags=["hide-input"]
import matplotlib as mpl
import numpy as np
import pandas as pd
from matplotlib.lines import Line2D

from ctlib import audit, params, plotting, screening, variants
from ctlib.audit import reference as audit_reference
from ctlib.book import report

plotting.apply_style()
pd.set_option("display.max_colwidth", None)
p = params.reference(**overrides)
check_reference = check_reference and not p.overrides()
result = screening.evaluate(p)
r = result.scalar()
uni = screening.evaluate(variants.unidirectional(p)).scalar()
split = screening.work_split(p)
work_total_j = float(split["total_j"])
report.glue_many(
    {
        "span_m": p.span_m,
        "strip_width_m": p.strip_width_m,
        "round_area_m2": p.span_m * p.strip_width_m,
        "rounds_per_decare": r["rounds_per_decare"],
        "draft_n": p.draft_n,
        "transport_load_n": p.transport_load_n,
        "reposition_force_n": p.reposition_force_n,
        "lateral_travel_m": p.lateral_travel_m,
        "work_draft_kj": r["work_draft_j"] / 1e3,
        "work_transport_kj": r["work_transport_j"] / 1e3,
        "work_reposition_kj": r["work_reposition_j"] / 1e3,
        "work_round_kj": work_total_j / 1e3,
        "share_draft_pct": 100 * r["work_draft_j"] / work_total_j,
        "share_transport_pct": 100 * r["work_transport_j"] / work_total_j,
        "share_reposition_pct": 100 * r["work_reposition_j"] / work_total_j,
        "share_infield_pct": 100 * (r["work_draft_j"] + r["work_transport_j"]) / work_total_j,
        "eta_effective": p.eta_effective,
        "eta_one_way": p.eta_one_way,
        "energy_wh_per_decare": r["energy_wh_per_decare"],
        "energy_uni_wh_per_decare": uni["energy_wh_per_decare"],
        "regen_saving_pct": 100 * (uni["energy_wh_per_decare"] / r["energy_wh_per_decare"] - 1),
        "harvest_kwh_per_day": r["harvest_wh_per_day"] / 1e3,
        "dec_energy": r["decares_per_day_energy"],
        "dec_offgrid": r["decares_per_day_offgrid"],
        "dec_time": r["decares_per_day_time"],
        "dec_power": r["decares_per_day_power"],
        "speed_ref_kmh": p.speed_ref_kmh,
        "speed_max_kmh": p.speed_max_kmh,
        "loaded_speed_kmh": r["loaded_speed_kmh"],
        "pulling_power_w": r["pulling_power_w"],
        "harvest_power_w": r["harvest_power_w"],
        "surplus_w": r["surplus_power_w"],
        "battery_need_kwh": r["battery_need_wh_per_day"] / 1e3,
        "battery_charge_kwh": r["battery_charge_wh_per_day"] / 1e3,
        "grid_kwh": r["grid_wh_per_day"] / 1e3,
        "payback_months": r["simple_payback_months"],
        "fuel_savings_eur": r["fuel_savings_eur_per_year"],
        "capex_eur": p.capex_eur,
        "regen_drive_eur": p.regen_drive_eur,
        "uni_dec_offgrid": uni["decares_per_day_offgrid"],
        "uni_payback_months": uni["simple_payback_months"],
        "uni_surplus_w": uni["surplus_power_w"],
        "binding": r["binding_constraint"],
        "n_flags": r["n_flags"],
        "flags": ", ".join(result.flag_reasons()) or "none",
        **{f"flag_{k}": r[f"flag_{k}"] for k in screening.FLAGS},
        "n_params": len(params.specs()),
        "sales_margin_pct": p.sales_margin_pct,
        # the paper's own values, from the claims ledger (data/paper_claims.csv)
        "paper_reposition_kj": audit.ledger_number("pass_FsW"),
        "paper_tp_table": audit.ledger_number("var_base_throughput"),
        "paper_tp_text": audit.ledger_number("pvw_det_offgrid_tp"),
        "paper_tp_figure": audit.ledger_number("uq_mc_star", -1),
    }
)

# %% [markdown]
# ## The parameter set
#
# The {glue:text}`n_params` entries below are read from `data/reference_params.csv`, where each
# carries its unit, the range a user may set it to, a provenance tag and its source. The tag
# says whether the paper states the value (`paper`), whether it is a constant of the original
# study's implementation that the paper's numbers need (`orig`), or whether we chose it
# (`chosen`, with the reason in the source column). Any entry can be overridden by keyword,
# `params.reference(span_m=75)`, and any entry may be a numpy array.


# %% tags=["hide-input"]
def parameter_table(group: str) -> pd.DataFrame:
    frame = p.to_frame(group)
    return pd.DataFrame(
        {
            "value": [
                f"{v:g} {u}" if np.ndim(v) == 0 else f"array {np.shape(v)}"
                for v, u in zip(frame["value"], frame["unit"], strict=True)
            ],
            "allowed": frame["range"],
            "tag": frame["tag"],
            "meaning": frame["description"],
        },
        index=frame.index,
    )


parameter_table("technical")

# %% [markdown]
# The economic entries (the paper's tab:econparams) sit in the same set; the capex of
# {glue:text}`capex_eur:,.0f` EUR is the sum of the itemised bill below.
#
# Two entries are not free inputs but follow from others (column `role`): the capex is
# recomputed from its bill, and the effective efficiency from the one-way efficiency and the
# recovery credit, whenever an input changes. A user who sets `battery_wh=20000` therefore pays
# for the larger pack, and one who sets `eta_one_way=0.74` gets the lower energy per decare.
# Setting a derived entry directly is refused unless it is pinned on purpose
# (`params.reference(capex_eur=..., pin=("capex_eur",))`), which is what the variant with a
# capex multiplier and the Sobol study, which samples the capex as one uncertain quantity, do.

# %% tags=["hide-input"]
parameter_table("economic")

# %% [markdown]
# ## One round of work
#
# A round pulls the carriage once along the {glue:text}`span_m:.0f` m span over a
# {glue:text}`strip_width_m:.1f` m strip, so a decare needs {glue:text}`rounds_per_decare:.2f`
# rounds. The mechanical work of a round has three parts (eq:pass of the paper):
#
# $$E_\text{round} = (F_d + F_i)\,L + F_s\,W .$$
#
# The draft term pays for cutting the soil, {glue:text}`work_draft_kj:.1f` kJ
# ({glue:text}`share_draft_pct:.1f` %); the transport term charges the carriage and cable drag
# of {glue:text}`transport_load_n:.0f` N over the whole span, {glue:text}`work_transport_kj:.1f` kJ
# ({glue:text}`share_transport_pct:.1f` %); stepping the two stationary modules along the
# headland costs {glue:text}`work_reposition_kj:.1f` kJ ({glue:text}`share_reposition_pct:.1f` %).
# The heavy modules thus take only {glue:text}`share_reposition_pct:.1f` % of the work; the
# {glue:text}`share_infield_pct:.1f` % spent in the field goes into the soil and the light
# carriage. The repositioning term uses a {glue:text}`lateral_travel_m:.1f` m headland travel
# per round, not the {glue:text}`strip_width_m:.1f` m strip width: only that reading reproduces the
# paper's {glue:text}`paper_reposition_kj:.1f` kJ and its
# energy figures (spec decision D-04).
#
# Dividing by the drivetrain efficiency turns work into battery energy. The energy budget uses
# an effective {glue:text}`eta_effective:.3f`, the one-way chain of
# {glue:text}`eta_one_way:.2f` plus a small credit for four-quadrant recovery on the return
# leg, which gives **{glue:text}`energy_wh_per_decare:.1f` Wh per decare**; without the credit
# the same round costs {glue:text}`energy_uni_wh_per_decare:.1f` Wh per decare
# ({glue:text}`regen_saving_pct:.1f` % more). The credit is an assumption of the paper, not a
# derived figure: on flat ground the return leg recovers almost nothing (see the physics
# chapter).

# %% tags=["hide-input"] mystnb={"figure": {"caption": "Where the battery energy of one round goes at the reference. Most of it is either dissipated in the soil (draft) or lost in the drivetrain; stepping the heavy modules along the headland is a thin slice.", "name": "fig-round-energy"}}
energy_j = work_total_j / p.eta_effective
parts = {
    "draft $F_dL$": (float(split["draft_j"]), plotting.COLORS["draft"]),
    "transport $F_iL$": (float(split["transport_j"]), plotting.COLORS["transport"]),
    "repositioning $F_sW$": (float(split["reposition_j"]), plotting.COLORS["reposition"]),
    "drivetrain losses": (energy_j - work_total_j, plotting.COLORS["losses"]),
}
fig, ax = plotting.figure("wide", figsize=(9.0, 2.6))
left = 0.0
for name, (value_j, color) in parts.items():
    ax.barh(0, value_j / 1e3, left=left, color=color, edgecolor="white", label=name)
    if value_j / energy_j > 0.05:
        ax.text(
            left + value_j / 2e3,
            0,
            f"{value_j / 1e3:.1f} kJ\n{100 * value_j / energy_j:.0f} %",
            ha="center",
            va="center",
            color="white",
            fontsize=9,
        )
    left += value_j / 1e3
ax.set_yticks([])
ax.set_xlim(0, left)
plotting.label(
    ax,
    "Battery energy per round [kJ]",
    "",
    f"One round: {energy_j / 3600:.1f} Wh "
    f"drawn from the battery at $\\eta_{{eff}}$ = {p.eta_effective:.3f}",
)
ax.legend(loc="upper center", bbox_to_anchor=(0.5, -0.35), ncol=4)
ax.grid(axis="y", visible=False)

# %% [markdown]
# ## From energy to daily area
#
# The screening model represents the harvest by flat powers: PV at an effective
# {glue:text}`harvest_power_w:.0f` W (PV and wind together) for the solar hours plus wind for
# the rest of the day, {glue:text}`harvest_kwh_per_day:.1f` kWh a day. Spent entirely on
# pulling, that would work {glue:text}`dec_energy:.1f` decares (the energy-limited area). But
# the work window is longer than the solar hours: the hours outside them run from the battery,
# and the battery is only recharged by what is left of the harvest while the carriage pulls,
# here a {glue:text}`surplus_w:.0f` W surplus over a {glue:text}`pulling_power_w:.0f` W draw.
# The battery must deliver {glue:text}`battery_need_kwh:.2f` kWh but can only be refilled with
# {glue:text}`battery_charge_kwh:.2f` kWh, so {glue:text}`grid_kwh:.2f` kWh would have to come
# from the grid. Removing that share leaves **{glue:text}`dec_offgrid:.2f` decares a day off
# grid**, the throughput the paper reports.
#
# The paper defines daily area as the smallest of a time-, an energy- and a power-limited
# area (its eq:time). The screening model reproduces the paper's numbers only with the energy
# limit (spec decision D-02), so the two other limits are computed and shown beside it rather
# than applied: at the nominal {glue:text}`speed_ref_kmh:.1f` km/h the time budget allows
# {glue:text}`dec_time:.1f` decares, the motor's peak power {glue:text}`dec_power:.1f`. At the
# reference the binding constraint is therefore **{glue:text}`binding`**. Filling the window
# with the energy-limited rounds implies a loaded speed of {glue:text}`loaded_speed_kmh:.2f`
# km/h, inside the cable robot's speed window.

# %% tags=["hide-input"] mystnb={"figure": {"caption": "The three daily-area limits of eq:time as the draft varies, all other parameters at the reference. The off-grid energy limit (solid) is the lowest over the whole co-designed draft range, so it sets the throughput; the star is the reference design.", "name": "fig-area-limits"}}
draft_n = np.linspace(200, 6000, 300)
sweep = screening.evaluate(p.replace(draft_n=draft_n))
fig, ax = plotting.figure()
ax.plot(
    draft_n,
    sweep.decares_per_day_offgrid,
    color=plotting.COLORS["cabletract"],
    label="energy-limited, off-grid",
)
ax.plot(
    draft_n,
    sweep.decares_per_day_energy,
    color=plotting.COLORS["pv"],
    ls="--",
    label="energy-limited, grid-backed",
)
ax.plot(
    draft_n,
    sweep.decares_per_day_time,
    color=plotting.COLORS["limit"],
    ls=":",
    label=f"time-limited at {p.speed_ref_kmh:g} km/h",
)
ax.plot(
    draft_n,
    sweep.decares_per_day_power,
    color=plotting.COLORS["tractor"],
    ls="-.",
    label="power-limited (motor peak)",
)
plotting.mark_reference(ax, p.draft_n, r["decares_per_day_offgrid"], "reference")
ax.set_ylim(0, 40)
plotting.label(ax, "Implement draft $F_d$ [N]", "Daily area [decares/day]")
_ = ax.legend(loc="upper right")
# %% [markdown]
# ## What the machine can do: feasibility flags
#
# The screening model always returns numbers, even for a design the machine could not carry
# out: a short span with many rounds implies a carriage racing along the rope, a small battery
# leaves the hours after sunset unpowered. Every evaluation therefore also carries feasibility
# flags, each with its reason: loaded speed above the {glue:text}`speed_max_kmh:.1f` km/h
# speed window, return speed above the carriage's travel limit, pulling power above the motor's
# peak rating, winch-side rope tension above the design rope's rated working load, a rope that
# the draft alone would let sag below the clearance, a work window used up by setup, a battery
# below the overnight need. The reference raises {glue:text}`n_flags` of them
# ({glue:text}`flags`).
#
# The map below evaluates the same model over spans and drafts around the reference, every
# other parameter unchanged, and shows how many flags each design raises and where each flag's
# region begins.

# %% tags=["hide-input"] mystnb={"figure": {"caption": "Feasibility flags over span and draft, all other parameters at the reference. Shading counts the raised flags; each coloured line is the boundary of the region where one flag is raised. Short spans fail on speed, motor power and the time budget; light drafts are sag-bound; the reference (star) raises none.", "name": "fig-flag-map"}}
span_grid_m = np.linspace(10.0, 200.0, 96)
draft_grid_n = np.linspace(200.0, 6000.0, 88)
grid = screening.evaluate(p.replace(span_m=span_grid_m[None, :], draft_n=draft_grid_n[:, None]))
fig, ax = plotting.figure()
n_max = len(screening.FLAGS)
mesh = ax.pcolormesh(
    span_grid_m,
    draft_grid_n,
    grid.n_flags,
    cmap=mpl.colormaps["Greys"].resampled(n_max + 1),
    vmin=-0.5,
    vmax=n_max + 0.5,
    shading="nearest",
    alpha=0.6,
)
fig.colorbar(mesh, ax=ax, ticks=range(n_max + 1), label="raised flags [-]")
flag_colors = {
    "loaded_speed": plotting.COLORS["tractor"],
    "travel_speed": plotting.COLORS["pv"],
    "motor_power": plotting.COLORS["main_unit"],
    "rope_tension": plotting.COLORS["khand"],
    "sag": plotting.COLORS["anchor"],
    "time_budget": plotting.COLORS["reposition"],
    "battery": plotting.COLORS["cabletract"],
}
handles = []
for name in screening.FLAGS:
    raised = getattr(grid, f"flag_{name}").astype(float)
    if raised.min() == raised.max():
        continue  # raised nowhere (or everywhere) on this map: no boundary to draw
    ax.contour(span_grid_m, draft_grid_n, raised, levels=[0.5], colors=[flag_colors[name]])
    handles.append(Line2D([], [], color=flag_colors[name], label=name.replace("_", " ")))
plotting.mark_reference(ax, p.span_m, p.draft_n, "reference")
plotting.label(ax, "Span $L$ [m]", "Implement draft $F_d$ [N]")
_ = ax.legend(handles=handles, loc="upper right", title="flag boundary")

# %% tags=["hide-input"]
flag_share = pd.DataFrame(
    {
        "share of the map [%]": [
            100.0 * float(np.mean(getattr(grid, f"flag_{k}"))) for k in screening.FLAGS
        ],
        "meaning": list(screening.FLAGS.values()),
    },
    index=pd.Index(list(screening.FLAGS), name="flag"),
)
report.format_table(flag_share, {"share of the map [%]": "{:.1f}"})

# %% [markdown]
# ## The reference and the unidirectional rows
#
# The table below is the first two rows of the paper's variant comparison
# (tab:variants-numbers), evaluated here by the same call. The unidirectional design drops the
# {glue:text}`regen_drive_eur:,.0f` EUR four-quadrant drive and runs at the one-way efficiency. The
# simple payback divides the capex with a {glue:text}`sales_margin_pct:.0f` % sales margin by the diesel the reference tractor
# would burn on the energy-limited area: {glue:text}`payback_months:.1f` months for the
# reference against {glue:text}`uni_payback_months:.1f` without regeneration. It is a
# deliberately harsh frame (no maintenance saving, no discounting, the whole capex at risk);
# the economics chapter gives the discounted payback of a buyer who replaces a tractor.

# %% tags=["hide-input"]
rows = pd.DataFrame(
    {
        "throughput [dec/day]": [r["decares_per_day_offgrid"], uni["decares_per_day_offgrid"]],
        "energy [Wh/dec]": [r["energy_wh_per_decare"], uni["energy_wh_per_decare"]],
        "capex [EUR]": [p.capex_eur, variants.unidirectional(p).capex_eur],
        "simple payback [months]": [r["simple_payback_months"], uni["simple_payback_months"]],
        "surplus [W]": [r["surplus_power_w"], uni["surplus_power_w"]],
    },
    index=pd.Index(["co-designed baseline (regen)", "unidirectional (no regen)"], name="variant"),
)
report.format_table(
    rows,
    {
        "throughput [dec/day]": "{:.2f}",
        "energy [Wh/dec]": "{:.1f}",
        "capex [EUR]": "{:,.0f}",
        "simple payback [months]": "{:.1f}",
        "surplus [W]": "{:.0f}",
    },
)

# %% [markdown]
# The unidirectional surplus is *higher* ({glue:text}`uni_surplus_w:.0f` W against
# {glue:text}`surplus_w:.0f` W) although it converts harvest into area less well. The surplus
# is the harvest power minus the pulling draw at the implied speed; with fewer energy-limited
# rounds to fit in the same window, the implied speed and hence the draw fall.
#
# ## Comparison with the paper
#
# The paper prints the off-grid throughput in three places with three values ({glue:text}`paper_tp_table:.1f`,
# {glue:text}`paper_tp_text:.1f` and {glue:text}`paper_tp_figure:.1f` decares a day). Being one function, the model gives one value,
# {glue:text}`dec_offgrid:.2f`, and the book uses it everywhere. Every claim of this chapter is
# checked in the {ref}`audit <ch-audit>`.

# %% [markdown]
# ## Away from the reference
#
# The table evaluates the model at a few fixed designs away from the reference. It is
# there for the regression baseline: a formula error that happens to vanish at the reference
# point (an efficiency that only matters once the motor limit binds, a term that is zero at the
# reference's inputs) changes these rows.

# %% tags=["hide-input"]
off_reference = report.OFF_REFERENCE_SCREENING
off = screening.evaluate(
    p.replace(**{k: np.array([row[k] for row in off_reference]) for k in off_reference[0]})
).to_frame()
report.off_reference_table(
    pd.DataFrame(off_reference),
    off[
        [
            "energy_wh_per_decare",
            "decares_per_day_offgrid",
            "decares_per_day_time",
            "decares_per_day_power",
            "simple_payback_months",
            "n_flags",
        ]
    ],
)

# %% tags=["hide-input"]
report.headline(
    {
        "energy_wh_per_decare": r["energy_wh_per_decare"],
        "decares_per_day_offgrid": r["decares_per_day_offgrid"],
        "decares_per_day_energy": r["decares_per_day_energy"],
        "decares_per_day_time": r["decares_per_day_time"],
        "surplus_power_w": r["surplus_power_w"],
        "simple_payback_months": r["simple_payback_months"],
        "uni_energy_wh_per_decare": uni["energy_wh_per_decare"],
        "uni_decares_per_day_offgrid": uni["decares_per_day_offgrid"],
        "uni_simple_payback_months": uni["simple_payback_months"],
        "uni_surplus_power_w": uni["surplus_power_w"],
    }
)

# %% tags=["remove-cell"]
# Reference-value checks against the paper (skipped when a study overrides parameters).
if check_reference:
    from ctlib.audit import assert_reproduced

    assert_reproduced(audit_reference.claim_checks())
