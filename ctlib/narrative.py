"""Numbers and small tables of the narrative chapters (concept, results, discussion, appendix).

The narrative pages compute nothing of their own: every number comes from a model chapter's
public API. This module gathers the headline numbers (:func:`key_numbers`), every number the
pages quote (:func:`summary`, which the audit of the narrative chapters takes as its input),
the tables they show (:func:`example_compaction`, :func:`site_table`, ...), plus the two small
tables the paper gives only in prose: the notional split of the per-round setup time
(sec:open-risks) and the acronym glossary (sec:acronyms, without the entries the book does not
use, decision D-36). It never imports the audit (the audit reads from it, not the reverse).
"""

from __future__ import annotations

from functools import cache

import numpy as np
import pandas as pd

from ctlib import (
    compaction,
    competitors,
    economics,
    envelope,
    fields_io,
    layout,
    lca,
    params,
    screening,
    soil,
    uncertainty,
    variants,
)
from ctlib.energy import analysis, battery, sites, weather, wind
from ctlib.errors import ParameterError
from ctlib.params import ReferenceParams
from ctlib.physics import anchor, drafts, motor
from ctlib.verification.s4_codesign import model as s4

__all__ = [
    "ACRONYMS",
    "EXAMPLE_FIELDS",
    "HEADLINES",
    "HEAVY_CODESIGNED",
    "SETUP_STEPS_S",
    "SMALL_FIELD_M2",
    "TABLE_FORMATS",
    "acronym_table",
    "anchor_zone_table",
    "compaction_table",
    "draft_library_table",
    "energy_results",
    "example_compaction",
    "farm_size_table",
    "headline",
    "key_numbers",
    "life_cycle_table",
    "loose_sand_heavy_augers",
    "magnum_margins",
    "payback_one_year_area_ha_per_yr",
    "research_questions",
    "setup_decomposition",
    "site_table",
    "summary",
    "variant_comparison_table",
    "variant_table",
]

#: Notional split of the 60 s setup budget of one round (paper sec:open-risks). [s]
SETUP_STEPS_S: tuple[tuple[str, float], ...] = (
    ("Nine Anchor augers in and out, all drives in parallel", 30.0),
    ("Anchor steps one strip width on its wheels", 5.0),
    ("Cable slack taken up", 5.0),
    ("New strip line re-surveyed by GNSS", 5.0),
    ("Cable re-tensioned", 5.0),
)

#: Acronyms used in the book (paper sec:acronyms less GBR/GBT, NSGA-II, RMSE, R², D-36).
ACRONYMS: tuple[tuple[str, str], ...] = (
    ("4WD", "four-wheel drive"),
    ("ASABE", "American Society of Agricultural and Biological Engineers"),
    ("BLDC", "brushless DC motor"),
    ("BMS", "battery management system"),
    ("BoM", "bill of materials"),
    ("CAPEX", "capital expenditure"),
    ("C1–C4", "the four claims: compaction, energy, off-grid, economics and CO2"),
    ("DEM", "discrete element method"),
    ("EV", "electric vehicle"),
    ("FEM", "finite element method"),
    ("GHI", "global horizontal irradiance"),
    ("GNSS", "global navigation satellite system"),
    ("GPS", "global positioning system"),
    ("ICE", "internal combustion engine"),
    ("LCA", "life-cycle assessment"),
    ("LCOE", "levelised cost (here per hectare of work)"),
    ("MU", "Main Unit (winch, motor, battery, harvester)"),
    ("NPV", "net present value"),
    ("OPEX", "operating expenditure"),
    ("P10, P50, P90", "10th, 50th and 90th percentile of a sample"),
    ("PMSM", "permanent-magnet synchronous motor"),
    ("PV", "photovoltaic"),
    ("PVGIS", "EU JRC Photovoltaic Geographical Information System"),
    ("RQ", "research question"),
    ("S1, ST", "Sobol first-order and total-order index"),
    ("SALib", "Sensitivity Analysis Library (Python)"),
    ("SoC", "state of charge"),
    ("TMY", "typical meteorological year"),
    ("VAWT", "vertical-axis wind turbine"),
)

#: The heavy co-designed tools that leave the loose-sand envelope (paper sec:loses).
HEAVY_CODESIGNED = (
    "narrow_sweep_1p5m",
    "narrow_chisel_4tool",
    "narrow_disk_1p5m",
    "codesign_drill_12row",
)


#: The three example fields of tab:compaction (rectangle, L-shape, real shape).
EXAMPLE_FIELDS = ("field_001", "field_011", "field_031")

#: Fields smaller than this count as "small fragmented" in sec:loses. [m²]
SMALL_FIELD_M2 = 5000.0

#: The speed-dependent co-designed tools (B > 0 or C > 0) of the speed lever.
SPEED_TOOLS = (
    "narrow_ripper_1shank",
    "narrow_chisel_4tool",
    "narrow_disk_1p5m",
    "narrow_cultivator_6tool",
    "narrow_sweep_1p5m",
)

#: Farm size of the small-farm payback the discussion quotes. [ha/yr]
SMALL_FARM_HA_PER_YR = 10.0


@cache
def _example_compaction() -> pd.DataFrame:
    return compaction.field_compaction(fields_io.corpus().loc[list(EXAMPLE_FIELDS)])


@cache
def _site_medians() -> dict[str, float]:
    # P50 of the daily off-grid decares of each bundled site (hourly model, tab:phase3-pcts)
    return {
        s: float(analysis.percentiles(analysis.daily_decares(weather.site_weather(s)))[1])
        for s in sites.site_ids()
    }


def key_numbers() -> dict[str, float]:
    """The headline numbers of the narrative chapters, each from a model chapter's API.

    Returns
    -------
    dict of str to float
        Energy per decare with and without regeneration [Wh/dec], the diesel and useful energy
        per hectare [kWh/ha] and their ratios to CableTract's [-], the 15-year diesel [L] and
        its CO₂ [t], contact pressures [kPa], the compaction of the three example fields [%],
        the site medians of the hourly model [dec/day], NPV [EUR], paybacks [yr], the
        life-cycle CO₂ [kg/(ha yr)], the round area [m²] and the Anchor's cost share of the Main
        Unit [%]; units in the keys.
    """
    p = params.reference()
    r = screening.evaluate(p)
    e_dec = float(r.energy_wh_per_decare)
    noregen = float(screening.evaluate(variants.unidirectional(p)).energy_wh_per_decare)
    fuel_kwh_ha = competitors.diesel_fuel_kwh_per_ha(p)
    useful_kwh_ha = competitors.diesel_useful_kwh_per_ha(p)
    ct_kwh_ha = e_dec / 100.0  # 1 Wh/dec = 10 Wh/ha
    diesel_l = p.diesel_l_per_decare * 10.0 * p.farm_area_ha_per_yr * p.horizon_yr
    co2 = lca.life_cycle_co2(p)
    fields = _example_compaction()
    reductions = fields["area_reduction_pct"].to_numpy(dtype=float)
    carriage = fields["carriage_pct"].to_numpy(dtype=float)
    p50 = list(_site_medians().values())
    return {
        "energy_wh_dec": e_dec,
        "energy_noregen_wh_dec": noregen,
        "noregen_increase_pct": 100 * (noregen / e_dec - 1),
        "diesel_fuel_kwh_ha": fuel_kwh_ha,
        "diesel_useful_kwh_ha": useful_kwh_ha,
        "useful_ratio": useful_kwh_ha / ct_kwh_ha,
        "primary_ratio": fuel_kwh_ha / ct_kwh_ha,
        "ice_factor": fuel_kwh_ha / useful_kwh_ha,
        "diesel_15yr_l": diesel_l,
        "diesel_15yr_t_co2": diesel_l * lca.factors()["diesel_kg_co2e_per_l"] / 1000.0,
        "tractor_pressure_kpa": float(compaction.running_gear("tractor").mean_pressure_kpa),
        "carriage_pressure_kpa": float(compaction.running_gear("carriage").mean_pressure_kpa),
        "index_ratio": float(fields["index_ratio"].iloc[0]),
        "area_reduction_min_pct": float(min(reductions)),
        "area_reduction_max_pct": float(max(reductions)),
        "area_reduction_median_pct": float(np.median(reductions)),
        "tractor_fraction_pct": float(fields.loc[EXAMPLE_FIELDS[0], "tractor_pct"]),
        "carriage_fraction_min_pct": float(min(carriage)),
        "carriage_fraction_max_pct": float(max(carriage)),
        "offgrid_p50_min": min(p50),
        "offgrid_p50_max": max(p50),
        "npv_ref_eur": float(economics.npv_eur(p)),
        "payback_ref_yr": float(economics.discounted_payback_yr(p)),
        "payback_50ha_yr": float(
            economics.discounted_payback_yr(p.replace(farm_area_ha_per_yr=50.0))
        ),
        "payback_10ha_yr": float(
            economics.discounted_payback_yr(p.replace(farm_area_ha_per_yr=10.0))
        ),
        "payback_1ha_yr": float(
            economics.discounted_payback_yr(p.replace(farm_area_ha_per_yr=1.0))
        ),
        "payback_1yr_area_ha": payback_one_year_area_ha_per_yr(),
        "npv_additive_eur": float(economics.npv_eur(p, frame="additive")),
        "additive_breakeven_ha": float(economics.breakeven_farm_area_ha_per_yr(p)),
        "lca_ct": float(co2["cabletract"].total_kg_per_ha_yr),
        "lca_diesel": float(co2["diesel_tractor"].total_kg_per_ha_yr),
        "lca_ev": float(co2["electric_tractor"].total_kg_per_ha_yr),
        "lca_ratio": float(
            co2["diesel_tractor"].total_kg_per_ha_yr / co2["cabletract"].total_kg_per_ha_yr
        ),
        "round_area_m2": p.span_m * p.strip_width_m,
        "anchor_to_mu_cost_pct": 100 * p.anchor_eur / p.main_unit_eur,
    }


def setup_decomposition(setup_time_s: float | None = None) -> pd.DataFrame:
    """The per-round setup steps, their total and the margin left in the budget.

    Parameters
    ----------
    setup_time_s : float, optional
        Setup budget of one round [s]; the reference ``setup_time_s`` (60 s) by default.

    Returns
    -------
    pandas.DataFrame
        Columns ``step`` and ``duration_s``; the last two rows are the total and the margin
        (budget − total).
    """
    budget = params.reference().setup_time_s if setup_time_s is None else setup_time_s
    steps = pd.DataFrame(SETUP_STEPS_S, columns=["step", "duration_s"])
    total = float(steps["duration_s"].sum())
    tail = pd.DataFrame(
        {
            "step": ["Total of the steps", "Margin in the budget"],
            "duration_s": [total, budget - total],
        }
    )
    return pd.concat([steps, tail], ignore_index=True)


def acronym_table() -> pd.DataFrame:
    """The acronym glossary as a frame (columns ``acronym``, ``meaning``), sorted."""
    frame = pd.DataFrame(ACRONYMS, columns=["acronym", "meaning"])
    return frame.sort_values("acronym", key=lambda s: s.str.lower(), ignore_index=True)


@cache
def _drafts() -> pd.DataFrame:
    # tab:codesigned-library (seeded), the P50/P90 the paper's discussion quotes.
    return soil.library_table()


def loose_sand_heavy_augers() -> pd.Series:
    """Augers the heavy co-designed tools need at their P50 draft on the loose-sand bound.

    Uses the Khand (2024) per-auger capacity and the working safety factor of
    :func:`ctlib.physics.anchor.augers_required`. Indexed by implement id.
    """
    p50 = _drafts().loc[list(HEAVY_CODESIGNED), "p50_n"]
    cap = anchor.auger_capacity_n("khand_2024")
    return pd.Series(anchor.augers_required(p50.to_numpy(), cap), index=p50.index, name="augers")


def magnum_margins() -> pd.Series:
    """Margin of the 9-auger Anchor on the medium-dense reference, 9 / augers needed at P90.

    One value per co-designed implement; the paper phrases the spread as 2×–10× (D-47).
    """
    p90 = _drafts()["p90_n"]
    need = anchor.augers_required(p90.to_numpy(), anchor.auger_capacity_n("magnum_2024"))
    return pd.Series(anchor.ANCHOR_AUGERS / np.maximum(need, 1), index=p90.index, name="margin")


def variant_table() -> pd.DataFrame:
    """The variant catalogue (paper tab:variants) as a frame: name, status, description."""
    rows = [
        {"variant": v.name, "status": v.status, "description": v.description}
        for v in variants.catalogue().values()
    ]
    return pd.DataFrame(rows)


def payback_one_year_area_ha_per_yr() -> float:
    """Annual area from which the replacement-frame discounted payback is under a year."""
    return float(economics.farm_area_for_payback_ha_per_yr(params.reference(), 1.0))


def example_compaction() -> pd.DataFrame:
    """Compaction of the three example fields of tab:compaction (:data:`EXAMPLE_FIELDS`).

    The rows of :func:`ctlib.compaction.field_compaction` (percentages in ``*_pct``, the
    contact-index ratio in ``index_ratio``).
    """
    return _example_compaction().copy()


@cache
def _energy_results() -> dict:
    ids = sites.site_ids()
    ws = [weather.site_weather(s) for s in ids]
    week = {}
    for s, w in zip(ids, ws, strict=True):
        r, _ = analysis.simulate_window(w, analysis.brightest_window(w))
        week[s] = int(r.grid_hours)
    sweep = analysis.grid_hours_sweep(ws)
    star = analysis.grid_hours_sweep(
        ws, [analysis.REFERENCE_PV_AREA_M2], [analysis.REFERENCE_BATTERY_WH]
    )[:, 0, 0]
    return {
        "ids": ids,
        "published_ghi_kwh_m2": {s: sites.load_site(s).published_ghi_kwh_m2 for s in ids},
        "p50_dec_per_day": _site_medians(),
        "week_grid_h": week,
        "min_grid_h": dict(zip(ids, sweep.min(axis=(1, 2)).tolist(), strict=True)),
        "star_grid_h": dict(zip(ids, star.tolist(), strict=True)),
    }


def energy_results() -> dict:
    """Per-site numbers of the energy chapter's hourly model the narrative pages quote.

    Returns
    -------
    dict
        ``ids`` (site ids), and per site: ``published_ghi_kwh_m2`` (the site's published
        annual GHI [kWh/m²/yr]), ``p50_dec_per_day`` (median daily off-grid decares),
        ``week_grid_h`` (grid hours of the brightest week, half-charged start), ``star_grid_h``
        (grid hours a year at the reference PV and battery) and ``min_grid_h`` (fewest grid
        hours a year over the PV/battery sweep) [h].
    """
    return {k: (v.copy() if isinstance(v, dict) else list(v)) for k, v in _energy_results().items()}


def site_table(p: ReferenceParams | None = None) -> pd.DataFrame:
    """The off-grid evidence per site (sec:r-c3): GHI, median day, energy balance, grid hours.

    Indexed by site name; units in the column names.
    """
    e = _energy_results()
    placed = envelope.site_points(p)
    ids = e["ids"]
    return pd.DataFrame(
        {
            "site": [sites.load_site(s).name for s in ids],
            "GHI [kWh/m²/yr]": [sites.load_site(s).published_ghi_kwh_m2 for s in ids],
            "P50 [dec/day]": [e["p50_dec_per_day"][s] for s in ids],
            "energy-positive": ["yes" if placed.loc[s, "energy_positive"] else "no" for s in ids],
            "best-week grid [h]": [e["week_grid_h"][s] for s in ids],
            "grid at reference [h/yr]": [e["star_grid_h"][s] for s in ids],
            "fewest grid [h/yr]": [e["min_grid_h"][s] for s in ids],
        },
        index=pd.Index(ids, name="site_id"),
    )


@cache
def _layout_results() -> dict[str, float]:
    fields = fields_io.corpus()
    best = layout.best_orientation(fields, span_m=50.0)
    stats = layout.class_statistics(best.eta, fields["shape_class"])
    small = fields["area_m2"].to_numpy() < SMALL_FIELD_M2
    budget = layout.farm_summary(fields_io.farm())[1].loc["paper"]
    return {
        "eta_rect_frac": float(stats.loc["rectangle", "median"]),
        "eta_l_frac": float(stats.loc["L_shape", "median"]),
        "eta_concave_frac": float(stats.loc["irregular_concave", "median"]),
        "small_loss_pct": 100 * (1 - float(np.median(best.eta[small]))),
        "n_small_fields": int(small.sum()),
        "tb_ratio": float(budget["operating_to_setup"]),
        "setup_share_pct": 100 * float(budget["setup_share"]),
    }


def summary(p: ReferenceParams | None = None) -> dict[str, float | int | str]:
    """Every number the narrative pages quote, from the model chapters' APIs (units in keys).

    Parameters
    ----------
    p : ReferenceParams, optional
        Parameter set of the design-level numbers (default the reference). The headline
        numbers of :func:`key_numbers`, the energy-chapter site numbers and the layout
        corpus statistics are those of the reference.

    Returns
    -------
    dict
        :func:`key_numbers`, plus: the design (``span_m``, ``pv_area_m2``, ``battery_kwh``,
        ``motor_kw``, ``farm_area_ha_per_yr``, ``discount_pct`` ...); the draft library
        (median drafts [kN], the three levers [%], ``planter_factor_ratio``, anchor counts
        ``n_*``, conventional drafts [kN] and their auger counts); the compaction of field 001
        [%] and the running-gear ratios; the energy-chapter site counts and grid hours [h]; the
        envelope summary (``env_*``); the variant comparison; the layout corpus medians
        (``eta_*``), small-field loss [%] and time budget; the setup decomposition [s] and the
        S4 energy penalty (``energy_penalty_ratio``).
    """
    p = params.reference() if p is None else p
    k = key_numbers()
    library = _drafts()
    lib = soil.library_summary(library)
    feasible = soil.anchor_feasibility(library[["p10_n", "p50_n", "p90_n"]])
    loose = loose_sand_heavy_augers()
    margins = magnum_margins()
    tractor, carriage = compaction.running_gear("tractor"), compaction.running_gear("carriage")
    field = _example_compaction().loc[EXAMPLE_FIELDS[0]]
    e = _energy_results()
    placed = envelope.site_points(p)
    env = envelope.sweep().summary()
    compare = variants.compare(p=p)
    ripper = "narrow_ripper_1shank"
    depth_ratio = float(soil.draft_n(ripper, 2.0, 0.85 * 15.0) / soil.draft_n(ripper, 2.0, 15.0))
    planter = library.loc["codesign_planter_4row"]
    conv_chisel = float(library.loc["narrow_chisel_4tool", "conventional_p50_n"])
    conv_sweep = float(library.loc["narrow_sweep_1p5m", "conventional_p50_n"])
    khand_n, magnum_n = (
        anchor.auger_capacity_n("khand_2024"),
        anchor.auger_capacity_n("magnum_2024"),
    )
    conv_median_n = drafts.conventional_median_p50_n()[0]
    setup = setup_decomposition(p.setup_time_s)["duration_s"]
    problem = uncertainty.problem("A").table.set_index("name")
    load_w = battery.duty_load_w(np.arange(24))
    ghi = e["published_ghi_kwh_m2"]
    return {
        **k,
        # the design
        "span_m": p.span_m,
        "strip_width_m": p.strip_width_m,
        "carriage_mass_kg": p.carriage_mass_kg,
        "speed_ref_kmh": p.speed_ref_kmh,
        "speed_max_kmh": p.speed_max_kmh,
        "setup_time_s": p.setup_time_s,
        "pv_area_m2": p.pv_area_m2,
        "battery_kwh": p.battery_wh / 1000,
        "motor_kw": p.motor_continuous_w / 1000,
        "vawt_w": wind.RATED_POWER_W,
        "n_anchor_augers": anchor.ANCHOR_AUGERS,
        "n_mu_augers": anchor.MAIN_UNIT_AUGERS,
        "anchor_cost_pct": 100 * p.anchor_eur / p.main_unit_eur,
        "anchor_eur": p.anchor_eur,
        "main_unit_eur": p.main_unit_eur,
        "farm_area_ha_per_yr": p.farm_area_ha_per_yr,
        "discount_pct": 100 * p.discount_rate,
        "capex_eur": p.capex_eur,
        "tractor_eur": p.diesel_tractor_eur,
        "increment_eur": p.capex_eur - p.diesel_tractor_eur,
        "regen_saving_eur": p.regen_drive_eur,
        "diesel_l_ha": p.diesel_l_per_decare * 10,
        "duty_h": int((load_w > load_w.min()).sum()),
        "farm_min_ha_per_yr": min(economics.FARM_SIZES_HA_PER_YR),
        "farm_max_ha_per_yr": max(economics.FARM_SIZES_HA_PER_YR),
        "farm_small_ha_per_yr": SMALL_FARM_HA_PER_YR,
        "rates": ", ".join(f"{100 * r:.0f} %" for r in economics.RATES),
        # the draft library and the anchor
        "n_tools": len(library),
        "median_ratio": lib["median_ratio"],
        "median_reduction_pct": lib["median_reduction_pct"],
        "median_conventional_p50_n": lib["median_conventional_p50_n"],
        "median_codesigned_p50_n": lib["median_codesigned_p50_n"],
        "median_conv_kn": lib["median_conventional_p50_n"] / 1000,
        "median_codes_kn": lib["median_codesigned_p50_n"] / 1000,
        "draft_factor_ratio": lib["median_factor"],
        "speed_lever_pct": 100.0
        * float(np.median([soil.speed_term_reduction(i) for i in SPEED_TOOLS])),
        "depth_lever_pct": 100.0 * (1.0 - depth_ratio),
        "planter_factor_ratio": planter["conventional_p50_n"] / planter["p50_n"],
        "ripper_p50_kn": float(library.loc[ripper, "p50_n"]) / 1000,
        "n_loose_ok": int((feasible["zone"] == "loose-sand feasible").sum()),
        "n_loose_min_augers": int(loose.min()),
        "n_loose_max_augers": int(loose.max()),
        "loose_worst_margin_ratio": anchor.ANCHOR_AUGERS / float(loose.max()),
        "margin_min_ratio": float(margins.min()),
        "margin_max_ratio": float(margins.max()),
        "conv_chisel_kn": conv_chisel / 1000,
        "conv_sweep_kn": conv_sweep / 1000,
        "n_khand_chisel": int(anchor.augers_required(conv_chisel, khand_n)),
        "n_khand_sweep": int(anchor.augers_required(conv_sweep, khand_n)),
        "n_magnum_sweep": int(anchor.augers_required(conv_sweep, magnum_n)),
        "motor_need_kw": float(motor.motor_power_w(conv_median_n, p.speed_ref_kmh, p.eta_one_way))
        / 1e3,
        "energy_penalty_ratio": s4.energy_penalty_ratio(
            s4.run_sweep([*s4.sweep_drafts_n(), 3000.0])
        ),
        # compaction
        "tractor_mass_kg": float(tractor.mass_kg),
        "tractor_pct": float(field["tractor_pct"]),
        "carriage_pct": float(field["carriage_pct"]),
        "pressure_ratio": tractor.mean_pressure_kpa / carriage.mean_pressure_kpa,
        "area_ratio": tractor.contact_area_m2 / carriage.contact_area_m2,
        # energy, per site
        "n_sites": len(e["ids"]),
        "n_week_free": sum(v == 0 for v in e["week_grid_h"].values()),
        "n_energy_positive": int(placed["energy_positive"].sum()),
        "star_min_h": min(e["star_grid_h"].values()),
        "star_max_h": max(e["star_grid_h"].values()),
        "n_star_free": sum(v == 0 for v in e["star_grid_h"].values()),
        "n_sweep_free": sum(v == 0 for v in e["min_grid_h"].values()),
        "beauce_min_h": e["min_grid_h"]["Beauce_FR"],
        "palencia_min_h": e["min_grid_h"]["Palencia_ES"],
        "konya_grid_h": e["star_grid_h"]["Konya_TR"],
        "palencia_grid_h": e["star_grid_h"]["Palencia_ES"],
        "konya_ghi_kwh_m2": ghi["Konya_TR"],
        "palencia_ghi_kwh_m2": ghi["Palencia_ES"],
        "lowest_ghi_kwh_m2": min(ghi.values()),
        "ghi_energy_positive_kwh_m2": envelope.energy_positive_ghi_kwh_m2(p.farm_area_ha_per_yr),
        # the envelope
        "alpha_ratio": envelope.ALPHA,
        "n_env_cells": env["cells"],
        "env_npv_pct": env["npv_positive_replacement_pct"],
        "env_add_pct": env["npv_positive_additive_pct"],
        "env_energy_pct": env["energy_positive_pct"],
        "env_payback_max_yr": env["payback_max_yr"],
        "env_payback_median_yr": env["payback_median_yr"],
        # the variants
        "n_variants": len(variants.catalogue()),
        "plus_tp_ratio": compare.loc["plus", "throughput_dec_per_day_ratio"],
        "plus_capex_ratio": compare.loc["plus", "capex_eur_ratio"],
        "base_payback_mo": compare.loc["baseline", "simple_payback_months"],
        "plus_payback_mo": compare.loc["plus", "simple_payback_months"],
        "uni_payback_mo": compare.loc["unidirectional", "simple_payback_months"],
        # layout
        **_layout_results(),
        "small_field_ha": SMALL_FIELD_M2 / 1e4,
        "n_fields": len(fields_io.corpus()),
        "n_competitors": len(competitors.static_rows()),
        # setup of a round
        "setup_total_s": float(setup.iloc[-2]),
        "setup_margin_s": float(setup.iloc[-1]),
        "auger_s": float(setup.iloc[0]),
        "margin_pct": 100 * float(setup.iloc[-1]) / p.setup_time_s,
        "setup_lo_s": problem.loc["setup_time_s", "lower"],
        "setup_hi_s": problem.loc["setup_time_s", "upper"],
        # the appendix
        "n_acronyms": len(ACRONYMS),
    }


#: Headline table of each narrative page: page -> {headline name: :func:`summary` key}.
HEADLINES: dict[str, dict[str, str]] = {
    "concept": {
        "round_area_m2": "round_area_m2",
        "tractor_pct": "tractor_pct",
        "carriage_pct": "carriage_pct",
        "median_ratio": "median_ratio",
        "median_conventional_p50_n": "median_conventional_p50_n",
        "median_codesigned_p50_n": "median_codesigned_p50_n",
    },
    "research_questions": {
        "area_reduction_pct": "area_reduction_median_pct",
        "index_ratio": "index_ratio",
        "energy_wh_per_decare": "energy_wh_dec",
        "npv_ref_eur": "npv_ref_eur",
        "lca_ratio": "lca_ratio",
    },
    "results": {
        "area_reduction_median_pct": "area_reduction_median_pct",
        "index_ratio": "index_ratio",
        "energy_wh_per_decare": "energy_wh_dec",
        "useful_ratio": "useful_ratio",
        "primary_ratio": "primary_ratio",
        "offgrid_p50_min": "offgrid_p50_min",
        "offgrid_p50_max": "offgrid_p50_max",
        "npv_ref_eur": "npv_ref_eur",
        "payback_ref_yr": "payback_ref_yr",
        "npv_additive_eur": "npv_additive_eur",
        "lca_ratio": "lca_ratio",
    },
    "discussion": {
        "payback_1yr_area_ha": "payback_1yr_area_ha",
        "payback_10ha_yr": "payback_10ha_yr",
        "payback_1ha_yr": "payback_1ha_yr",
        "ghi_energy_positive": "ghi_energy_positive_kwh_m2",
        "loose_heavy_max_augers": "n_loose_max_augers",
        "magnum_margin_min": "margin_min_ratio",
        "small_field_loss_pct": "small_loss_pct",
        "energy_penalty": "energy_penalty_ratio",
    },
    "limitations": {
        "setup_total_s": "setup_total_s",
        "setup_margin_s": "setup_margin_s",
        "setup_budget_s": "setup_time_s",
        "operation_to_setup_ratio": "tb_ratio",
        "loose_worst_margin": "loose_worst_margin_ratio",
    },
    "conclusion": {
        "energy_wh_per_decare": "energy_wh_dec",
        "npv_ref_eur": "npv_ref_eur",
        "payback_ref_yr": "payback_ref_yr",
        "lca_ratio": "lca_ratio",
        "konya_grid_h": "konya_grid_h",
        "palencia_grid_h": "palencia_grid_h",
    },
    "appendix": {"n_variants": "n_variants", "n_acronyms": "n_acronyms"},
}


def headline(page: str, numbers: dict[str, float | int | str]) -> dict[str, float]:
    """The headline numbers of one narrative page, taken from its :func:`summary`.

    Parameters
    ----------
    page : str
        A key of :data:`HEADLINES` (``"concept"``, ``"results"``, ...).
    numbers : dict
        The page's :func:`summary`.

    Raises
    ------
    ParameterError
        For an unknown page.
    """
    if page not in HEADLINES:
        raise ParameterError(f"page={page!r}: not one of {sorted(HEADLINES)}")
    return {name: float(numbers[key]) for name, key in HEADLINES[page].items()}


#: Cell formats of the narrative tables (column -> format), for ``report.format_table``.
TABLE_FORMATS: dict[str, dict[str, str]] = {
    "draft_library": {
        "conv. P50 [N]": "{:,.0f}",
        "co-designed P50 [N]": "{:,.0f}",
        "ratio [-]": "{:.2f}",
    },
    "compaction": {
        "field area [m²]": "{:,.0f}",
        "tractor [%]": "{:.0f}",
        "carriage [%]": "{:.2f}",
        "reduction [%]": "{:.1f}",
        "index ratio [-]": "{:.1f}",
    },
    "sites": {
        "GHI [kWh/m²/yr]": "{:,.0f}",
        "P50 [dec/day]": "{:.1f}",
        "best-week grid [h]": "{:d}",
        "grid at reference [h/yr]": "{:,.0f}",
        "fewest grid [h/yr]": "{:,.0f}",
    },
    "farm_size": {
        "NPV 5 % [EUR]": "{:,.0f}",
        "NPV 8 % [EUR]": "{:,.0f}",
        "NPV 12 % [EUR]": "{:,.0f}",
        "payback [yr]": "{:.2f}",
    },
    "life_cycle": {
        "embodied [kg/ha·yr]": "{:.1f}",
        "operation [kg/ha·yr]": "{:.1f}",
        "total [kg/ha·yr]": "{:.1f}",
    },
    "variants": {
        "throughput [dec/day]": "{:.1f}",
        "energy [Wh/dec]": "{:.0f}",
        "capex [EUR]": "{:,.0f}",
        "payback [months]": "{:.1f}",
    },
    "anchor_zones": {"P50 draft [N]": "{:,.0f}"},
}


def draft_library_table() -> pd.DataFrame:
    """Conventional and co-designed P50 drafts of each operation (tab:codesigned-library)."""
    table = _drafts().set_index("operation")
    return table[["conventional", "conventional_p50_n", "codesigned", "p50_n", "ratio"]].rename(
        columns={
            "conventional_p50_n": "conv. P50 [N]",
            "p50_n": "co-designed P50 [N]",
            "ratio": "ratio [-]",
        }
    )


def compaction_table() -> pd.DataFrame:
    """Compaction of the three example fields (area [m²], trafficked shares and reduction [%])."""
    cols = {
        "area_m2": "field area [m²]",
        "tractor_pct": "tractor [%]",
        "carriage_pct": "carriage [%]",
        "area_reduction_pct": "reduction [%]",
        "index_ratio": "index ratio [-]",
    }
    return _example_compaction()[list(cols)].rename(columns=cols)


def farm_size_table(p: ReferenceParams | None = None) -> pd.DataFrame:
    """NPV at three discount rates and payback per farm size (tab:npv-farmsize) [EUR, yr]."""
    farm = economics.farm_size_table(params.reference() if p is None else p)
    farm.index.name = "farm size [ha/yr]"
    cols = {
        "npv_5pct_eur": "NPV 5 % [EUR]",
        "npv_8pct_eur": "NPV 8 % [EUR]",
        "npv_12pct_eur": "NPV 12 % [EUR]",
        "payback_yr": "payback [yr]",
    }
    return farm[list(cols)].rename(columns=cols)


def life_cycle_table(p: ReferenceParams | None = None) -> pd.DataFrame:
    """Embodied, operational and total life-cycle CO₂ of the three machines [kg/(ha yr)]."""
    co2 = lca.life_cycle_table(params.reference() if p is None else p)
    cols = {
        "embodied_kg_per_ha_yr": "embodied [kg/ha·yr]",
        "operational_kg_per_ha_yr": "operation [kg/ha·yr]",
        "total_kg_per_ha_yr": "total [kg/ha·yr]",
    }
    return co2[list(cols)].rename(columns=cols)


def variant_comparison_table(p: ReferenceParams | None = None) -> pd.DataFrame:
    """The three variants on the four objectives and whether each is non-dominated."""
    compare = variants.compare(p=params.reference() if p is None else p)
    cols = {
        "throughput_dec_per_day": "throughput [dec/day]",
        "energy_wh_per_decare": "energy [Wh/dec]",
        "capex_eur": "capex [EUR]",
        "simple_payback_months": "payback [months]",
    }
    shown = compare[["name", *cols]].copy()
    shown["non-dominated"] = np.where(variants.non_dominated(compare), "yes", "no")
    return shown.set_index("name").rename(columns=cols)


def anchor_zone_table() -> pd.DataFrame:
    """Augers each co-designed tool needs on the two soil references, and its anchor zone."""
    library = _drafts()
    feasible = soil.anchor_feasibility(library[["p10_n", "p50_n", "p90_n"]])
    zones = feasible.join(library[["codesigned", "p50_n"]])[
        ["codesigned", "p50_n", "augers_khand_p50", "augers_magnum_p90", "zone"]
    ]
    return zones.set_index("codesigned").rename(
        columns={
            "p50_n": "P50 draft [N]",
            "augers_khand_p50": "augers, loose sand, P50",
            "augers_magnum_p90": "augers, medium-dense, P90",
            "zone": "anchor zone",
        }
    )


#: The study's research questions (sec:rqs): (question, what it asks, claims, chapter).
RESEARCH_QUESTIONS: tuple[tuple[str, str, str, str], ...] = (
    (
        "RQ1",
        "Compacted area and contact energy on rectangular, L-shaped and concave fields",
        "C1",
        "Compaction",
    ),
    (
        "RQ2",
        "Energy per decare and its split into draft, transport, repositioning and losses",
        "C2",
        "Reference design; physics",
    ),
    ("RQ3", "Which GHI, PV area and battery make the system off-grid capable", "C3", "Energy"),
    (
        "RQ4",
        "Which operations suit the machine; where the pile anchor binds",
        "C2, C4",
        "Draft; physics",
    ),
    ("RQ5", "How field shape and size erode throughput", "C2", "Layout"),
    ("RQ6", "Whether the reference is Pareto-optimal against its variants", "all", "Variants"),
    (
        "RQ7",
        "Where in GHI × farm size the NPV is positive and the energy balance binds",
        "C3, C4",
        "Envelope",
    ),
)


def research_questions() -> pd.DataFrame:
    """The research questions as a frame indexed by question (asks, claims, answered in)."""
    frame = pd.DataFrame(RESEARCH_QUESTIONS, columns=["question", "asks", "claims", "answered in"])
    return frame.set_index("question")
