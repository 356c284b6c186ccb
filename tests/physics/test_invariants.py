"""The analytic invariants of ctlib.physics.invariants (the paper's "22 analytic invariants")."""

from __future__ import annotations

import pytest

from ctlib.physics import invariants


@pytest.mark.parametrize("name", list(invariants.INVARIANTS))
def test_invariant_holds(name):
    statement, check = invariants.INVARIANTS[name]
    assert check(), f"invariant {name!r} fails: {statement}"


def test_at_least_the_papers_count():
    # phys_invariant_tests: the paper verifies 22; we ship the spec's list without the
    # Hetényi limit (sec:v-s7's p–y model) plus extra ones
    assert len(invariants.INVARIANTS) >= 22
    table = invariants.check_invariants()
    assert table["holds"].all()
    assert list(table.columns) == ["statement", "holds"]
