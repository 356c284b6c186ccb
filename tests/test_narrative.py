"""Narrative helpers: setup decomposition, glossary, values borrowed from model chapters."""

from __future__ import annotations

import ast
from pathlib import Path

import numpy as np
import pytest

from ctlib import audit, narrative, params, variants
from ctlib.errors import ParameterError
from ctlib.physics import anchor


def test_setup_decomposition_sums_to_fifty_with_ten_seconds_margin():
    # risk_setup_decomp: 30 + 5 + 5 + 5 + 5 = 50 s inside the 60 s budget.
    table = narrative.setup_decomposition()
    steps = table["duration_s"].iloc[:-2]
    assert len(steps) == 5
    assert steps.sum() == table["duration_s"].iloc[-2] == 50
    assert table["duration_s"].iloc[-1] == params.reference().setup_time_s - 50 == 10


def test_setup_margin_follows_the_budget():
    assert narrative.setup_decomposition(45.0)["duration_s"].iloc[-1] == -5.0


def test_acronyms_leave_out_the_unused_entries():
    names = set(narrative.acronym_table()["acronym"])
    for unused in ("GBR", "GBT", "NSGA-II", "RMSE", "R²"):
        assert unused not in names
    assert {"MU", "NPV", "GHI", "PMSM"} <= names
    assert len(names) == len(narrative.ACRONYMS)


def test_computed_reads_the_owning_chapter():
    assert audit.computed("pass_round_total") == pytest.approx(124.4, rel=1e-3)


@pytest.mark.parametrize("claim_id", ["no_such_claim", "C2_energy_regen", "lay_corpus_classes"])
def test_computed_rejects_unknown_own_or_non_numeric_ids(claim_id):
    with pytest.raises(ParameterError, match=claim_id):
        audit.computed(claim_id)


def test_key_numbers_agree_with_the_audited_values():
    # key_numbers reads the models directly; the audit checks the same quantities
    k = narrative.key_numbers()
    assert k["tractor_pressure_kpa"] == audit.computed("cmp_tractor_mean_p")
    assert k["index_ratio"] == audit.computed("cmp_index_ratio")
    assert k["area_reduction_min_pct"] == min(
        audit.computed(f"cmp_field{f}_reduction") for f in ("001", "011", "031")
    )
    assert k["offgrid_p50_max"] == max(
        audit.computed(f"p3_{s}_p50") for s in ("konya", "palencia", "beauce")
    )
    assert all(np.isfinite(v) for v in k.values())


def test_narrative_never_imports_the_audit():
    """The audit consumes the narrative helpers, never the reverse (no import cycle)."""
    tree = ast.parse(Path(narrative.__file__).read_text())
    imported = (
        [n.module for n in ast.walk(tree) if isinstance(n, ast.ImportFrom) and n.module]
        + [a.name for n in ast.walk(tree) if isinstance(n, ast.Import) for a in n.names]
        + [
            a.name
            for n in ast.walk(tree)
            if isinstance(n, ast.ImportFrom) and n.module == "ctlib"
            for a in n.names
        ]
    )
    assert not [m for m in imported if m.startswith("ctlib.audit") or m == "audit"]


def test_heavy_tools_exceed_the_anchor_on_loose_sand():
    augers = narrative.loose_sand_heavy_augers()
    assert list(augers.index) == list(narrative.HEAVY_CODESIGNED)
    assert (augers > anchor.ANCHOR_AUGERS).all()


def test_magnum_margins_are_at_least_one_and_at_most_the_auger_count():
    margins = narrative.magnum_margins()
    assert len(margins) == 10
    assert (margins >= 1).all() and (margins <= anchor.ANCHOR_AUGERS).all()


def test_variant_table_follows_the_catalogue():
    table = narrative.variant_table()
    assert list(table["variant"]) == [v.name for v in variants.catalogue().values()]


def test_payback_one_year_area_between_25_and_50_ha():
    # D-34: the payback is 1.30 yr at 25 ha and 0.81 yr at 50 ha.
    assert 25 < narrative.payback_one_year_area_ha_per_yr() < 50


# The pages' summary, headlines and tables.


@pytest.fixture(scope="module")
def summary():
    return narrative.summary()


def test_summary_holds_the_key_numbers_and_equals_direct_calls(summary):
    from ctlib import compaction, envelope, soil

    assert {k: summary[k] for k in narrative.key_numbers()} == narrative.key_numbers()
    p = params.reference()
    assert summary["battery_kwh"] == p.battery_wh / 1000
    assert summary["n_anchor_augers"] == anchor.ANCHOR_AUGERS
    lib = soil.library_summary()
    assert summary["median_ratio"] == lib["median_ratio"]
    assert summary["median_conv_kn"] == lib["median_conventional_p50_n"] / 1000
    tractor, carriage = compaction.running_gear("tractor"), compaction.running_gear("carriage")
    assert summary["pressure_ratio"] == tractor.mean_pressure_kpa / carriage.mean_pressure_kpa
    assert summary["ghi_energy_positive_kwh_m2"] == envelope.energy_positive_ghi_kwh_m2(25.0)
    assert summary["setup_total_s"] == 50 and summary["setup_margin_s"] == 10
    assert summary["n_loose_max_augers"] == narrative.loose_sand_heavy_augers().max()
    assert summary["margin_min_ratio"] == narrative.magnum_margins().min()


def test_summary_energy_counts_match_the_per_site_results(summary):
    e = narrative.energy_results()
    assert summary["n_sites"] == len(e["ids"]) == 6
    assert summary["star_min_h"] == min(e["star_grid_h"].values())
    assert summary["beauce_min_h"] == e["min_grid_h"]["Beauce_FR"]
    # more hardware never needs more grid hours than the reference hardware
    assert all(e["min_grid_h"][s] <= e["star_grid_h"][s] for s in e["ids"])


def test_summary_follows_a_parameter_override(summary):
    other = narrative.summary(params.reference(pv_area_m2=20.0, farm_area_ha_per_yr=40.0))
    assert other["pv_area_m2"] == 20.0 and other["farm_area_ha_per_yr"] == 40.0
    assert other["ghi_energy_positive_kwh_m2"] != summary["ghi_energy_positive_kwh_m2"]
    assert other["energy_wh_dec"] == summary["energy_wh_dec"]  # the headline is the reference's


def test_headlines_read_the_summary(summary):
    for page, names in narrative.HEADLINES.items():
        head = narrative.headline(page, summary)
        assert list(head) == list(names)
        assert all(head[n] == float(summary[k]) for n, k in names.items())
    with pytest.raises(ParameterError, match="no_such_page"):
        narrative.headline("no_such_page", summary)


@pytest.mark.parametrize(
    ("table", "key"),
    [
        ("draft_library_table", "draft_library"),
        ("compaction_table", "compaction"),
        ("farm_size_table", "farm_size"),
        ("life_cycle_table", "life_cycle"),
        ("variant_comparison_table", "variants"),
        ("anchor_zone_table", "anchor_zones"),
    ],
)
def test_tables_carry_the_formatted_columns_with_units(table, key):
    frame = getattr(narrative, table)()
    assert set(narrative.TABLE_FORMATS[key]) <= set(frame.columns)
    assert all("[" in c for c in narrative.TABLE_FORMATS[key])


def test_site_table_has_every_site():
    table = narrative.site_table()
    assert list(table.index) == narrative.energy_results()["ids"]
    assert set(table["energy-positive"]) <= {"yes", "no"}


def test_research_questions_are_seven():
    rq = narrative.research_questions()
    assert list(rq.index) == [f"RQ{i}" for i in range(1, 8)]
