"""Audit of the narrative chapters: introduction, concept, results, discussion, limits.

Owns, by explicit id, the headline rows of sec:intro and sec:rqs (``intro_*``, ``C1_*`` to
``C4_*``), the architecture rows of sec:concept (``arch_*``), the results, discussion, risk
and conclusion rows (``res_*``, ``dis_*``, ``risk_*``, ``concl_*``) except those owned by the
compaction, variants and S4 chapters. The numbers come from the model chapters' APIs or from
their audit values (:func:`ctlib.narrative.computed`); nothing is recomputed here.
"""

from __future__ import annotations

import numpy as np

from ctlib import competitors, economics, lca, narrative, params, screening, variants
from ctlib.audit import ClaimCheck, diverges, not_numeric, reproduced
from ctlib.audit import energy as energy_audit
from ctlib.audit import layout as layout_audit
from ctlib.envelope import ALPHA, annual_demand_kwh, energy_kwh_per_ha
from ctlib.physics import anchor

IDS = (
    "intro_tractor_contact_band",
    "intro_diesel_15yr_litres",
    "intro_diesel_15yr_co2",
    "intro_mass_ratio",
    "intro_runtime",
    "intro_phase_scripts",
    "C1_area_reduction_headline",
    "C1_contact_index_headline",
    "C2_energy_regen",
    "C2_energy_noregen",
    "C2_useful_work_ratio",
    "C2_primary_fuel_ratio",
    "C2_diesel_primary_energy",
    "C3_offgrid_median_range",
    "C3_climate_conditional",
    "C4_npv_ref_headline",
    "C4_payback_ref_headline",
    "C4_payback_below1_50ha",
    "C4_additive_npv_25ha",
    "C4_additive_breakeven",
    "C4_lca_improvement",
    "arch_mu_mass",
    "arch_anchor_mass",
    "arch_carriage_mass",
    "arch_augers",
    "arch_transport_dims",
    "arch_round_area",
    "arch_speed_window",
    "arch_bom_halving",
    "arch_rolled_fraction_f0d",
    "res_c3_sites_classes",
    "res_c2_ice_factor",
    "dis_light_primary",
    "dis_farm_min",
    "dis_small_farm_payback",
    "dis_ghi_thresholds",
    "dis_field_size",
    "dis_loose_heavy",
    "dis_magnum_margin",
    "dis_small_fields",
    "dis_conv_khand",
    "risk_setup_decomp",
    "risk_cable_pretension",
    "risk_bench_rig",
    "risk_margin_drift",
    "concl_prototype",
)

#: Fields smaller than this count as "small fragmented" in sec:loses. [m²]
SMALL_FIELD_M2 = 5000.0


def key_numbers() -> dict[str, float]:
    """The headline numbers of the narrative chapters, each from a model chapter."""
    p = params.reference()
    r = screening.evaluate(p)
    e_dec = float(r.energy_wh_per_decare)
    noregen = float(screening.evaluate(variants.unidirectional(p)).energy_wh_per_decare)
    fuel_kwh_ha = competitors.diesel_fuel_kwh_per_ha(p)
    useful_kwh_ha = competitors.diesel_useful_kwh_per_ha(p)
    ct_kwh_ha = e_dec / 100.0  # 1 Wh/dec = 10 Wh/ha
    diesel_l = p.diesel_l_per_decare * 10.0 * p.farm_area_ha_per_yr * p.horizon_yr
    co2 = lca.life_cycle_co2(p)
    reductions = [narrative.computed(f"cmp_field{f}_reduction") for f in ("001", "011", "031")]
    carriage = [narrative.computed(f"cmp_field{f}_carriage") for f in ("001", "011", "031")]
    p50 = [narrative.computed(f"p3_{s}_p50") for s in energy_audit.SHORT.values()]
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
        "tractor_pressure_kpa": narrative.computed("cmp_tractor_mean_p"),
        "carriage_pressure_kpa": narrative.computed("cmp_carriage_p"),
        "index_ratio": narrative.computed("cmp_index_ratio"),
        "area_reduction_min_pct": min(reductions),
        "area_reduction_max_pct": max(reductions),
        "area_reduction_median_pct": float(np.median(reductions)),
        "tractor_fraction_pct": narrative.computed("cmp_field001_tractor"),
        "carriage_fraction_min_pct": min(carriage),
        "carriage_fraction_max_pct": max(carriage),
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
        "payback_1yr_area_ha": narrative.payback_one_year_area_ha_per_yr(),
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


def energy_positive_ghi_kwh_m2(area_ha_per_yr: float = 25.0) -> float:
    """Annual GHI above which the envelope's linear harvest covers the annual demand.

    Inverts the envelope's harvest ``α A_PV GHI`` against its demand at one farm size. [kWh/m²/yr]
    """
    p = params.reference()
    demand = float(annual_demand_kwh(area_ha_per_yr, energy_kwh_per_ha(p)))
    return demand / (ALPHA * p.pv_area_m2)


def claim_checks() -> list[ClaimCheck]:
    """Our value of each claim owned by the narrative chapters."""
    k = key_numbers()
    p = params.reference()
    loose = narrative.loose_sand_heavy_augers()
    margins = narrative.magnum_margins()
    lay = layout_audit.results()
    small = lay["fields"]["area_m2"].to_numpy() < SMALL_FIELD_M2
    small_loss_pct = 100 * (1 - float(np.median(lay["best"].eta[small])))
    setup = narrative.setup_decomposition()
    conv_chisel = narrative.computed("lib_chisel_conv_p50")
    min_grid = energy_audit.results()["min_grid"]
    return [
        not_numeric(
            "intro_tractor_contact_band",
            "literature band; the reference tractor's computed mean pressure "
            f"{k['tractor_pressure_kpa']:.0f} kPa lies inside it",
            ours=k["tractor_pressure_kpa"],
        ),
        reproduced("intro_diesel_15yr_litres", k["diesel_15yr_l"], 4500, rel_tol=0.01),
        reproduced("intro_diesel_15yr_co2", k["diesel_15yr_t_co2"], 12, rel_tol=0.02),
        not_numeric(
            "intro_mass_ratio",
            "qualitative: a 4 t body over a 200-500 kg tool is 8-20×; no model uses it",
        ),
        not_numeric(
            "intro_runtime",
            "statement about the original pipeline; the book's build time is measured by "
            "make book, not by a model",
        ),
        not_numeric("intro_phase_scripts", "D-38: the notebooks replace the phase scripts"),
        reproduced(
            "C1_area_reduction_headline",
            k["area_reduction_median_pct"],
            98,
            abs_tol=1.0,
            note=f"range {k['area_reduction_min_pct']:.1f}-{k['area_reduction_max_pct']:.1f} % "
            "over fields 001/011/031 (band mid-line accounting, D-11)",
        ),
        reproduced("C1_contact_index_headline", k["index_ratio"], 73, rel_tol=0.03),
        reproduced("C2_energy_regen", k["energy_wh_dec"], 889, rel_tol=0.01),
        reproduced(
            "C2_energy_noregen",
            k["energy_noregen_wh_dec"],
            921,
            rel_tol=0.01,
            note="unidirectional variant, η = 0.50 (D-03)",
        ),
        reproduced("C2_useful_work_ratio", k["useful_ratio"], 4, rel_tol=0.10),
        reproduced("C2_primary_fuel_ratio", k["primary_ratio"], 13, rel_tol=0.05),
        reproduced("C2_diesel_primary_energy", k["diesel_fuel_kwh_ha"], 120, rel_tol=0.01),
        reproduced(
            "C3_offgrid_median_range",
            k["offgrid_p50_min"],
            10.3,
            rel_tol=0.10,
            note=f"lowest site median (table 10.3); highest {k['offgrid_p50_max']:.1f} "
            "against the table's 14.5 — the headline '10-14' understates it (D-47)",
        ),
        not_numeric(
            "C3_climate_conditional",
            "D-26: three distinct claims — annual energy balance (all six sites), "
            "brightest-week autonomy (all six), hourly annual autonomy at the reference "
            f"hardware (none; fewest grid hours {min(min_grid.values()):.0f} h/yr over the sweep)",
        ),
        reproduced("C4_npv_ref_headline", k["npv_ref_eur"], 3575, rel_tol=0.005),
        reproduced("C4_payback_ref_headline", k["payback_ref_yr"], 1.30, abs_tol=0.02),
        reproduced(
            "C4_payback_below1_50ha",
            k["payback_50ha_yr"],
            0.81,
            abs_tol=0.005,
            note=f"payback falls below one year from {k['payback_1yr_area_ha']:.1f} ha/yr "
            "(D-34); 0.81 is printed to two decimals",
        ),
        reproduced("C4_additive_npv_25ha", k["npv_additive_eur"], -31425, rel_tol=0.005),
        reproduced(
            "C4_additive_breakeven",
            k["additive_breakeven_ha"],
            240,
            rel_tol=0.03,
            note="keeps the diesel-maintenance saving (D-23)",
        ),
        reproduced("C4_lca_improvement", k["lca_ratio"], 2.2, rel_tol=0.03),
        not_numeric("arch_mu_mass", "descriptive input (≈1.4 t); no model uses it"),
        not_numeric("arch_anchor_mass", "descriptive input (≈600 kg); no model uses it"),
        reproduced(
            "arch_carriage_mass",
            p.carriage_mass_kg,
            250,
            rel_tol=0.0,
            note="input of the compaction model",
        ),
        reproduced(
            "arch_augers",
            anchor.ANCHOR_AUGERS,
            9,
            rel_tol=0.0,
            note=f"Anchor 3×3; Main Unit {anchor.MAIN_UNIT_AUGERS}",
        ),
        not_numeric("arch_transport_dims", "descriptive input (1.5 × 1 m); no model uses it"),
        reproduced("arch_round_area", k["round_area_m2"], 75, rel_tol=0.0),
        reproduced(
            "arch_speed_window",
            p.speed_ref_kmh,
            1.5,
            rel_tol=0.0,
            note=f"window up to {p.speed_max_kmh:g} km/h",
        ),
        not_numeric(
            "arch_bom_halving",
            f"qualitative; the Anchor costs {k['anchor_to_mu_cost_pct']:.0f} % of the Main Unit "
            "(D-47: 'roughly halves' is not used)",
            ours=k["anchor_to_mu_cost_pct"],
        ),
        not_numeric(
            "arch_rolled_fraction_f0d",
            "D-11: the schematic is labelled with the computed fractions "
            f"({k['tractor_fraction_pct']:.0f} % vs {k['carriage_fraction_min_pct']:.1f}-"
            f"{k['carriage_fraction_max_pct']:.1f} %)",
        ),
        not_numeric(
            "res_c3_sites_classes",
            "D-26: the paper's classes are quoted as the paper's, with the computed grid "
            "hours and energy balance beside them",
        ),
        reproduced(
            "res_c2_ice_factor",
            k["ice_factor"],
            3,
            rel_tol=0.15,
            note="the inverse of the 30 % drawbar share",
        ),
        reproduced(
            "dis_light_primary",
            narrative.computed("lib_subsoiler_codes_p50") / 1000,
            3.0,
            rel_tol=0.05,
            note="narrow ripper P50; the ledger gives no tolerance, ±5 % covers '≈3'",
        ),
        diverges(
            "dis_farm_min",
            k["payback_1yr_area_ha"],
            25,
            rel_tol=0.05,
            reason="D-34: payback is 1.30 yr at 25 ha; it drops below one year from "
            f"{k['payback_1yr_area_ha']:.1f} ha/yr",
        ),
        diverges(
            "dis_small_farm_payback",
            k["payback_10ha_yr"],
            1.9,
            rel_tol=0.05,
            reason="D-34: the farm-size table gives "
            f"{k['payback_10ha_yr']:.2f}-{k['payback_1ha_yr']:.2f} yr at 10-1 ha, not 1.2-1.9",
        ),
        not_numeric(
            "dis_ghi_thresholds",
            "the model gives no such thresholds: the 25 ha farm is annual-energy-positive above "
            f"{energy_positive_ghi_kwh_m2():.0f} kWh/m²/yr and hourly autonomous at no site "
            "(D-26)",
            ours=energy_positive_ghi_kwh_m2(),
        ),
        reproduced(
            "dis_field_size",
            narrative.computed("lay_eta_concave_median"),
            0.68,
            abs_tol=0.03,
            note="concave-class median η; tolerance of the layout ledger row",
        ),
        diverges(
            "dis_loose_heavy",
            float(loose.max()),
            18,
            abs_tol=0.0,
            reason=f"the four heavy tools need {loose.min()}-{loose.max()} augers on the Khand "
            "bound, as sec:anchor says (10-15), not 12-18",
            expected=15,
        ),
        not_numeric(
            "dis_magnum_margin",
            f"range phrase (D-47): 9 / augers at P90 spans {margins.min():.2f}-"
            f"{margins.max():.0f}× over the library",
            ours=float(margins.min()),
        ),
        reproduced(
            "dis_small_fields",
            small_loss_pct,
            40,
            abs_tol=10,
            note=f"median loss 1 − η over the {small.sum()} corpus fields under 0.5 ha; "
            "claim 30-50 % taken as 40 ± 10",
        ),
        reproduced(
            "dis_conv_khand",
            float(anchor.augers_required(conv_chisel, anchor.auger_capacity_n("khand_2024"))),
            41,
            abs_tol=0,
            note="conventional chisel plow P50; the sweep plow's 45 is anc_conv_khand",
        ),
        reproduced(
            "risk_setup_decomp",
            float(setup["duration_s"].iloc[-2]),
            50,
            rel_tol=0.0,
            note=f"margin {setup['duration_s'].iloc[-1]:.0f} s in the {p.setup_time_s:.0f} s budget",
        ),
        not_numeric("risk_cable_pretension", "input band of the cable-safety study (S2)"),
        not_numeric("risk_bench_rig", "proposal for a test rig; no model"),
        not_numeric(
            "risk_margin_drift",
            "qualitative risk; the computed Magnum margins are "
            f"{margins.min():.2f}-{margins.max():.0f}× at P90",
        ),
        not_numeric("concl_prototype", "recommendation; the narrative glues its numbers"),
    ]
