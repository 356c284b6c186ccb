"""Narrative helpers: setup decomposition, glossary, values borrowed from model chapters."""

from __future__ import annotations

import pytest

from ctlib import narrative, params, variants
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
    assert narrative.computed("pass_round_total") == pytest.approx(124.4, rel=1e-3)


@pytest.mark.parametrize("claim_id", ["no_such_claim", "C2_energy_regen", "lay_corpus_classes"])
def test_computed_rejects_unknown_own_or_non_numeric_ids(claim_id):
    with pytest.raises(ParameterError, match=claim_id):
        narrative.computed(claim_id)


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
