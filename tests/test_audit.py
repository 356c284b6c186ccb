"""Claim-by-claim audit: every chapter's checks against the paper's ledger.

Each module in ``ctlib/audit/`` owns ledger rows (by prefix or explicit id). Here we assert
that every owned row has exactly one check, that ``reproduced`` claims lie within their
tolerance, and that ``diverges`` claims really lie outside it (and match the expected model
value when one is given), so that no status can go stale silently.
"""

from __future__ import annotations

import pytest

from ctlib import audit
from ctlib.audit import ClaimCheck

MODULES = audit.chapter_modules()
CHECKS: list[tuple[str, ClaimCheck]] = [
    (name, check) for name, module in MODULES.items() for check in module.claim_checks()
]


def test_modules_discovered():
    assert "reference" in MODULES


@pytest.mark.parametrize("name", sorted(MODULES))
def test_every_owned_claim_checked_once(name):
    module = MODULES[name]
    owned = audit.owned_ids(module)
    assert owned, f"{name} owns no ledger rows"
    ids = [c.claim_id for c in module.claim_checks()]
    duplicated = sorted({i for i in ids if ids.count(i) > 1})
    assert not duplicated, f"{name}: claims checked twice: {duplicated}"
    missing = sorted(set(owned) - set(ids))
    assert not missing, f"{name}: ledger rows without a check: {missing}"


def test_no_claim_owned_by_two_chapters():
    owners: dict[str, list[str]] = {}
    for name, module in MODULES.items():
        for claim_id in audit.owned_ids(module):
            owners.setdefault(claim_id, []).append(name)
    shared = {k: v for k, v in owners.items() if len(v) > 1}
    assert not shared, f"claims owned by several chapters: {shared}"


def test_checked_ids_exist_in_ledger():
    ledger_ids = set(audit.ledger().index)
    unknown = sorted(c.claim_id for _, c in CHECKS if c.claim_id not in ledger_ids)
    assert not unknown, f"checks of ids not in the ledger: {unknown}"


@pytest.mark.parametrize(
    "check", [c for _, c in CHECKS if c.status == "reproduced"], ids=lambda c: c.claim_id
)
def test_reproduced_within_tolerance(check):
    assert check.within_tolerance, (
        f"{check.claim_id}: ours {check.ours:.6g} vs paper {check.paper:.6g} "
        f"(tolerance {check.tolerance_text})"
    )


@pytest.mark.parametrize(
    "check", [c for _, c in CHECKS if c.status == "diverges"], ids=lambda c: c.claim_id
)
def test_diverges_is_real_and_documented(check):
    assert not check.within_tolerance, (
        f"{check.claim_id} now reproduces the paper ({check.ours:.6g} vs {check.paper:.6g}); "
        "mark it reproduced"
    )
    assert len(check.note) > 20
    if check.expected is not None:
        assert check.ours == pytest.approx(check.expected, rel=check.expected_rel_tol)


def test_claim_check_rejects_undocumented_divergence():
    with pytest.raises(ValueError, match="needs a reason"):
        ClaimCheck("x", 1.0, 2.0, rel_tol=0.1, status="diverges")
    with pytest.raises(ValueError, match="rel_tol or abs_tol"):
        ClaimCheck("x", 1.0, 2.0)


def test_tolerance_logic():
    assert audit.reproduced("x", 1.02, 1.0, rel_tol=0.03).within_tolerance
    assert not audit.reproduced("x", 1.04, 1.0, rel_tol=0.03).within_tolerance
    assert audit.reproduced("x", 96.4, 96, abs_tol=1).within_tolerance
    assert not audit.reproduced("x", 97.5, 96, abs_tol=1).within_tolerance


def test_audit_frame_has_one_row_per_check():
    frame = audit.audit_frame()
    assert len(frame) == len(CHECKS)
    assert set(frame["status"]) <= set(audit.STATUSES)


def test_ledger_number_reads_the_papers_wording():
    assert audit.ledger_number("pass_FsW") == 4.4
    assert audit.ledger_number("uq_mc_star", -1) == 11.5
    assert audit.ledger_number("var_plus_capex") == 81784
    assert audit.ledger_number("dis_small_farm_payback", 1) == 1.9  # "1.2-1.9": a range


def test_assert_reproduced_names_the_failing_claims():
    good = audit.reproduced("a", 1.0, 1.0, rel_tol=0.01)
    bad = audit.reproduced("b", 2.0, 1.0, rel_tol=0.01)
    gap = audit.diverges("c", 2.0, 1.0, rel_tol=0.01, reason="documented divergence for the test")
    audit.assert_reproduced([good, gap])
    with pytest.raises(AssertionError, match=r"\['b'\]"):
        audit.assert_reproduced([good, bad, gap])
