"""Audit of the narrative chapters: introduction, concept, results, discussion, limits.

Owns, by explicit id, the headline rows of sec:intro and sec:rqs (``intro_*``, ``C1_*`` to
``C4_*``), the architecture rows of sec:concept (``arch_*``), the results, discussion, risk
and conclusion rows (``res_*``, ``dis_*``, ``risk_*``, ``concl_*``) except those owned by the
compaction, variants and S4 chapters. The checks take the narrative pages' own numbers,
:func:`ctlib.narrative.summary` (and its per-site :func:`ctlib.narrative.energy_results`), as
their input; one part reads the physics chapter's audited value
(:func:`ctlib.audit.computed`). Nothing is modelled here.
"""

from __future__ import annotations

from ctlib import narrative
from ctlib.audit import (
    ClaimCheck,
    Part,
    computed,
    diverges,
    input_value,
    ledger,
    ledger_number,
    ledger_value,
    not_checkable,
    part,
    reproduced,
    text_numbers,
)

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

#: Fields smaller than this count as "small fragmented" in sec:loses (the model's). [m²]
SMALL_FIELD_M2 = narrative.SMALL_FIELD_M2


#: Sites as the paper names them in its prose (the named-set claims of sec:r-c3).
SITE_NAMES = {
    "Konya_TR": "Konya",
    "Palencia_ES": "Palencia",
    "Beauce_FR": "Beauce",
    "DesMoines_US": "Des Moines",
    "Ludhiana_IN": "Ludhiana",
    "SaoPaulo_BR": "São Paulo",
}


def paper_site_classes() -> dict[str, str]:
    """The paper's off-grid class of each site (res_c3_sites_classes), read from the ledger.

    Returns ``{site_id: "achievable" | "conditional" | "not achievable"}``.
    """
    text = str(ledger().loc["res_c3_sites_classes", "value"])
    heads = ("achievable:", "conditional:", "not achievable:")
    spans = [text.index(h) for h in heads]
    out = {}
    for sid, name in SITE_NAMES.items():
        at = text.index(name)
        head = max((s, h) for s, h in zip(spans, heads, strict=True) if s < at)[1]
        out[sid] = head.rstrip(":")
    return out


def _site_class_parts(min_grid: dict[str, float], offgrid: float) -> list[Part]:
    """res_c3_sites_classes: each named site in its class, and the classes in order."""
    heads = ("achievable", "conditional", "not achievable")
    classes: dict[str, list[str]] = {h: [] for h in heads}
    for sid, head in paper_site_classes().items():
        classes[head].append(sid)
    parts = [
        part(f"{SITE_NAMES[s]} reaches off-grid [grid h/yr]", min_grid[s], high=offgrid)
        for s in classes["achievable"]
    ]
    parts += [
        part(f"{SITE_NAMES[s]} never off-grid [grid h/yr]", min_grid[s], low=offgrid)
        for s in classes["not achievable"]
    ]
    worst = {h: max(min_grid[s] for s in v) for h, v in classes.items()}
    best = {h: min(min_grid[s] for s in v) for h, v in classes.items()}
    parts += [
        part(
            "achievable before conditional (fewest grid h)",
            worst["achievable"],
            high=best["conditional"],
        ),
        part(
            "conditional before not achievable (fewest grid h)",
            worst["conditional"],
            high=best["not achievable"],
        ),
    ]
    return parts


def _ghi_threshold_parts(
    min_grid: dict[str, float], ghi: dict[str, float], offgrid: float
) -> list[Part]:
    """dis_ghi_thresholds: sites above the upper GHI bound off-grid, below the lower grid-tied."""
    upper = ledger_value("dis_ghi_thresholds", "paper_high")
    lower = ledger_value("dis_ghi_thresholds", "paper_low")
    parts = [
        part(f"{SITE_NAMES[s]} (GHI {ghi[s]:.0f}) off-grid [grid h/yr]", min_grid[s], high=offgrid)
        for s in min_grid
        if ghi[s] > upper
    ]
    parts += [
        part(f"{SITE_NAMES[s]} (GHI {ghi[s]:.0f}) grid-tied [grid h/yr]", min_grid[s], low=offgrid)
        for s in min_grid
        if ghi[s] < lower
    ]
    return parts


def claim_checks(summary: dict | None = None) -> list[ClaimCheck]:
    """Our value of each claim owned by the narrative chapters.

    Parameters
    ----------
    summary : dict, optional
        :func:`ctlib.narrative.summary` at the reference (computed if not given; a page
        passes the one it glued).
    """
    k = narrative.summary() if summary is None else summary
    energy = narrative.energy_results()
    min_grid = energy["min_grid_h"]
    ghi = energy["published_ghi_kwh_m2"]
    offgrid = ledger_value("p3_saopaulo_grid")  # the paper's off-grid bound, < 100 grid h/yr
    tool_kg = text_numbers(str(ledger().loc["intro_mass_ratio", "inputs"]))[1:3]
    ratio_lo, ratio_hi = k["tractor_mass_kg"] / max(tool_kg), k["tractor_mass_kg"] / min(tool_kg)
    return [
        reproduced(
            "intro_tractor_contact_band",
            k["tractor_pressure_kpa"],
            note="the reference tractor's mean contact pressure lies inside the literature band",
            parts=[
                part(
                    "mean pressure inside the band [kPa]",
                    k["tractor_pressure_kpa"],
                    low=ledger_value("intro_tractor_contact_band", "paper_low"),
                    high=ledger_value("intro_tractor_contact_band", "paper_high"),
                )
            ],
            arithmetic=True,
        ),
        reproduced("intro_diesel_15yr_litres", k["diesel_15yr_l"], arithmetic=True),
        reproduced("intro_diesel_15yr_co2", k["diesel_15yr_t_co2"], arithmetic=True),
        diverges(
            "intro_mass_ratio",
            None,
            reason=f"the paper's own 4 t over 200-500 kg gives {ratio_lo:.1f}-{ratio_hi:.1f}×, "
            "not 10-20× (our tractor mass, the ledger's implement band)",
            basis="paper_inconsistent",
            parts=[
                part(
                    "lower end (heaviest tool)",
                    ratio_lo,
                    paper=ledger_value("intro_mass_ratio", "paper_low"),
                    rel_tol=ledger_value("intro_mass_ratio", "rel_tol"),
                ),
                part(
                    "upper end (lightest tool)",
                    ratio_hi,
                    paper=ledger_value("intro_mass_ratio", "paper_high"),
                    rel_tol=ledger_value("intro_mass_ratio", "rel_tol"),
                ),
            ],
        ),
        not_checkable(
            "intro_runtime",
            "statement about the original pipeline; the book's build time is measured by "
            "make book, not by a model",
        ),
        not_checkable("intro_phase_scripts", "D-38: the notebooks replace the phase scripts"),
        reproduced(
            "C1_area_reduction_headline",
            k["area_reduction_median_pct"],
            note="median over fields 001/011/031 (band mid-line accounting, D-11)",
            parts=[
                part(
                    "lower end",
                    k["area_reduction_min_pct"],
                    paper=ledger_number("C1_area_reduction_headline", 1),
                    abs_tol=ledger_value("C1_area_reduction_headline", "abs_tol"),
                ),
                part(
                    "upper end",
                    k["area_reduction_max_pct"],
                    paper=ledger_number("C1_area_reduction_headline", 2),
                    abs_tol=ledger_value("C1_area_reduction_headline", "abs_tol"),
                ),
            ],
        ),
        reproduced("C1_contact_index_headline", k["index_ratio"]),
        reproduced("C2_energy_regen", k["energy_wh_dec"]),
        reproduced(
            "C2_energy_noregen",
            k["energy_noregen_wh_dec"],
            note="unidirectional variant, η = 0.50 (D-03)",
        ),
        reproduced("C2_useful_work_ratio", k["useful_ratio"]),
        reproduced("C2_primary_fuel_ratio", k["primary_ratio"]),
        reproduced("C2_diesel_primary_energy", k["diesel_fuel_kwh_ha"]),
        reproduced(
            "C3_offgrid_median_range",
            k["offgrid_p50_min"],
            note="lowest site median against the table's 10.3, highest against its 14.5; the "
            "headline '10-14' rounds them (D-47)",
            parts=[
                part(
                    "highest site median",
                    k["offgrid_p50_max"],
                    paper=ledger_number("C3_offgrid_median_range", 3),
                    rel_tol=ledger_value("C3_offgrid_median_range", "rel_tol"),
                ),
            ],
        ),
        reproduced(
            "C3_climate_conditional",
            None,
            note="D-26: over the PV/battery sweep some sites reach off-grid (< 100 grid h/yr) "
            "and others never do",
            parts=[
                part(
                    "sites off-grid somewhere in the sweep",
                    sum(v < offgrid for v in min_grid.values()),
                    low=1,
                ),
                part("sites never off-grid", sum(v >= offgrid for v in min_grid.values()), low=1),
            ],
        ),
        reproduced("C4_npv_ref_headline", k["npv_ref_eur"]),
        reproduced("C4_payback_ref_headline", k["payback_ref_yr"]),
        reproduced(
            "C4_payback_below1_50ha",
            k["payback_50ha_yr"],
            note=f"payback falls below one year from {k['payback_1yr_area_ha']:.1f} ha/yr "
            "(D-34); 0.81 is printed to two decimals",
        ),
        reproduced("C4_additive_npv_25ha", k["npv_additive_eur"]),
        reproduced(
            "C4_additive_breakeven",
            k["additive_breakeven_ha"],
            note="keeps the diesel-maintenance saving (D-23)",
        ),
        reproduced("C4_lca_improvement", k["lca_ratio"]),
        input_value("arch_mu_mass", None, note="descriptive input (≈1.4 t); no model uses it"),
        input_value("arch_anchor_mass", None, note="descriptive input (≈600 kg); no model uses it"),
        input_value(
            "arch_carriage_mass",
            k["carriage_mass_kg"],
            note="input of the compaction model",
        ),
        input_value(
            "arch_augers",
            k["n_anchor_augers"],
            note=f"Anchor 3×3; Main Unit {k['n_mu_augers']}",
        ),
        input_value(
            "arch_transport_dims", None, note="descriptive input (1.5 × 1 m); no model uses it"
        ),
        reproduced("arch_round_area", k["round_area_m2"], arithmetic=True),
        input_value(
            "arch_speed_window",
            k["speed_ref_kmh"],
            note=f"window up to {k['speed_max_kmh']:g} km/h",
        ),
        reproduced(
            "arch_bom_halving",
            k["anchor_to_mu_cost_pct"],
            note="Anchor cost over Main Unit cost [%]; 'roughly halved' read as 50 ± 10 % "
            "(D-47: the book does not repeat the phrase)",
            arithmetic=True,
        ),
        diverges(
            "arch_rolled_fraction_f0d",
            k["tractor_fraction_pct"],
            reason="D-11: the schematic's ~100 vs ~2-3 % conflicts with the paper's own "
            f"tab:compaction; the book labels it with the computed {k['tractor_fraction_pct']:.0f}"
            f" % vs {k['carriage_fraction_min_pct']:.1f}-{k['carriage_fraction_max_pct']:.1f} %",
            basis="paper_inconsistent",
            parts=[
                part(
                    "largest carriage fraction inside ~2-3 % [%]",
                    k["carriage_fraction_max_pct"],
                    low=ledger_number("arch_rolled_fraction_f0d", 1),
                    high=ledger_number("arch_rolled_fraction_f0d", 2),
                ),
            ],
        ),
        diverges(
            "res_c3_sites_classes",
            None,
            reason="D-26: by the fewest grid hours of the sweep the ordering of the classes "
            f"holds, but Konya ({min_grid['Konya_TR']:.0f} h/yr) never reaches off-grid",
            basis="spec_decision",
            parts=_site_class_parts(min_grid, offgrid),
        ),
        reproduced(
            "res_c2_ice_factor",
            k["ice_factor"],
            note="the inverse of the 30 % drawbar share",
        ),
        reproduced(
            "dis_light_primary",
            k["ripper_p50_kn"],
            note="narrow ripper P50; the ledger gives no tolerance, ±5 % covers '≈3'",
        ),
        diverges(
            "dis_farm_min",
            k["payback_1yr_area_ha"],
            reason="D-34: payback is 1.30 yr at 25 ha; it drops below one year from "
            f"{k['payback_1yr_area_ha']:.1f} ha/yr",
            basis="paper_inconsistent",
        ),
        diverges(
            "dis_small_farm_payback",
            k["payback_10ha_yr"],
            reason="D-34: the farm-size table gives "
            f"{k['payback_10ha_yr']:.2f}-{k['payback_1ha_yr']:.2f} yr at 10-1 ha, not 1.2-1.9",
            basis="paper_inconsistent",
        ),
        diverges(
            "dis_ghi_thresholds",
            None,
            reason="D-26: the sites above 1500 kWh/m²/yr should be fully off-grid and those "
            f"below 1200 grid-tied; Konya ({ghi['Konya_TR']:.0f}) is not off-grid anywhere in "
            "the sweep (the 25 ha farm is annual-energy-positive above "
            f"{k['ghi_energy_positive_kwh_m2']:.0f} kWh/m²/yr)",
            basis="spec_decision",
            parts=_ghi_threshold_parts(min_grid, ghi, offgrid),
        ),
        reproduced(
            "dis_field_size",
            k["eta_concave_frac"],
            note="concave-class median η; tolerance of the layout ledger row",
        ),
        diverges(
            "dis_loose_heavy",
            float(k["n_loose_max_augers"]),
            reason=f"the four heavy tools need {k['n_loose_min_augers']}-{k['n_loose_max_augers']} augers on the Khand "
            "bound, as sec:anchor says (10-15), not 12-18",
            expected=15,
            basis="paper_inconsistent",
        ),
        reproduced(
            "dis_magnum_margin",
            None,
            note=f"9 / augers at P90 over the library spans {k['margin_min_ratio']:.2f}-"
            f"{k['margin_max_ratio']:.0f}×, inside the paper's 2×-10× (D-47)",
            parts=[
                part(
                    "smallest margin",
                    k["margin_min_ratio"],
                    low=ledger_value("dis_magnum_margin", "paper_low"),
                ),
                part(
                    "largest margin",
                    k["margin_max_ratio"],
                    high=ledger_value("dis_magnum_margin", "paper_high"),
                ),
            ],
        ),
        reproduced(
            "dis_small_fields",
            k["small_loss_pct"],
            note=f"median loss 1 − η over the {k['n_small_fields']} corpus fields under 0.5 ha; "
            "claim 30-50 % taken as 40 ± 10",
        ),
        reproduced(
            "dis_conv_khand",
            float(k["n_khand_chisel"]),
            note="conventional chisel plow P50",
            parts=[
                part(
                    "sweep plow P50",
                    computed("anc_conv_khand"),
                    paper=ledger_number("dis_conv_khand", 1),
                    abs_tol=ledger_value("dis_conv_khand", "abs_tol"),
                ),
            ],
        ),
        input_value(
            "risk_setup_decomp",
            k["setup_total_s"],
            note="the five step durations are the paper's (narrative.SETUP_STEPS_S); their sum "
            f"and the {k['setup_margin_s']:.0f} s margin in the {k['setup_time_s']:.0f} s "
            "budget are arithmetic on them",
        ),
        input_value(
            "risk_cable_pretension", None, note="input band of the cable-safety study (S2)"
        ),
        not_checkable("risk_bench_rig", "proposal for a test rig; no model"),
        not_checkable(
            "risk_margin_drift",
            "a risk scenario (margins eroding in poorer soil), not a result to compare; the "
            f"computed Magnum margins today are {k['margin_min_ratio']:.2f}-{k['margin_max_ratio']:.0f}× at P90",
        ),
        not_checkable("concl_prototype", "recommendation; the narrative glues its numbers"),
    ]
