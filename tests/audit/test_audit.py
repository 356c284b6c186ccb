"""Claim-by-claim audit: every chapter's checks against the paper's ledger.

Each module in ``ctlib/audit/`` owns ledger rows (by prefix or explicit id). Here we assert
that every owned row has exactly one check, that ``reproduced`` claims lie within their
tolerance, and that ``diverges`` claims really lie outside it (and match the expected model
value when one is given), so that no status can go stale silently.
"""

from __future__ import annotations

import ast
import dataclasses
import inspect
import re
from pathlib import Path

import pandas as pd
import pytest

from ctlib import audit, cache, params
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
    with pytest.raises(ValueError, match="basis"):
        ClaimCheck("x", 1.0, 2.0, rel_tol=0.1, status="diverges", note="a documented reason")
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
    gap = audit.diverges(
        "c", 2.0, 1.0, rel_tol=0.01, reason="documented divergence", basis="simpler_model"
    )
    given = ClaimCheck("d", 5.0, 1.0, rel_tol=0.0, status="input", note="an input")
    audit.assert_reproduced([good, gap, given])
    with pytest.raises(AssertionError, match=r"\['b'\]"):
        audit.assert_reproduced([good, bad, gap])


# --- statuses that mean one thing each (issue 17) ------------------------------------------------

LEDGER = audit.ledger()
COMPOUND_KINDS = ("range", "bound", "set", "ordering")
#: a number or a comparison word in a claim's wording means it may be checkable
CHECKABLE_WORDS = re.compile(
    r"\d|<|>|≤|≥|\b(higher|lower|more|less|exceed\w*|below|above|most|all|none|rises|"
    r"increases|within)\b",
    re.IGNORECASE,
)


@pytest.mark.parametrize(
    "check", [c for _, c in CHECKS if c.status == "input"], ids=lambda c: c.claim_id
)
def test_inputs_still_equal_the_papers(check):
    """An input is not a confirmation, but our data must still be the paper's value."""
    if check.paper is not None or check.parts:
        assert check.within_tolerance, (
            f"{check.claim_id}: our input {check.ours} no longer equals the paper's "
            f"{check.paper} ({check.parts_text})"
        )


def test_check_paper_values_are_the_ledgers():
    """No check retypes a paper value: each equals the ledger's machine-readable columns."""
    wrong = []
    for _, c in CHECKS:
        row = LEDGER.loc[c.claim_id]
        paper = None if pd.isna(row["paper_value"]) else float(row["paper_value"])
        if c.status == "not_checkable":
            continue
        if paper != c.paper:
            wrong.append((c.claim_id, "paper", c.paper, paper))
        rel = None if pd.isna(row["rel_tol"]) else float(row["rel_tol"])
        abs_ = None if pd.isna(row["abs_tol"]) else float(row["abs_tol"])
        if c.paper is not None and c.status != "input" and (c.rel_tol, c.abs_tol) != (rel, abs_):
            wrong.append((c.claim_id, "tolerance", (c.rel_tol, c.abs_tol), (rel, abs_)))
    assert not wrong, f"checks whose paper value or tolerance is not the ledger's: {wrong}"


def test_audit_modules_type_no_paper_values():
    """The paper's value is read from the ledger: no check call passes a numeric literal."""
    found = []
    for path in sorted((Path(audit.__file__).parent).glob("*.py")):
        tree = ast.parse(path.read_text())
        for node in ast.walk(tree):
            if (
                isinstance(node, ast.Call)
                and isinstance(node.func, ast.Name)
                and node.func.id in ("reproduced", "diverges", "input_value")
            ):
                literal = [
                    a for a in node.args[2:] if isinstance(a, (ast.Constant, ast.UnaryOp))
                ] + [
                    k
                    for k in node.keywords
                    if k.arg in ("rel_tol", "abs_tol") and isinstance(k.value, ast.Constant)
                ]
                if literal:
                    found.append(f"{path.name}:{node.lineno}")
            if (
                isinstance(node, ast.Call)
                and isinstance(node.func, ast.Name)
                and node.func.id == "part"
                and any(
                    k.arg in ("paper", "rel_tol")
                    and isinstance(k.value, (ast.Constant, ast.UnaryOp))
                    for k in node.keywords
                )
            ):
                found.append(f"{path.name}:{node.lineno} (part)")
    assert not found, f"paper values or tolerances typed in the audit: {found}"


def test_ledger_kinds_match_statuses():
    bad = []
    for _, c in CHECKS:
        kind = LEDGER.loc[c.claim_id, "kind"]
        if (c.status == "input") != (kind == "input"):
            bad.append((c.claim_id, c.status, kind))
        if (c.status == "not_checkable") != (kind == "text"):
            bad.append((c.claim_id, c.status, kind))
    assert not bad, f"ledger kind and check status disagree: {bad}"


@pytest.mark.parametrize(
    "check", [c for _, c in CHECKS if c.status == "not_checkable"], ids=lambda c: c.claim_id
)
def test_not_checkable_says_why(check):
    """A claim whose wording holds a number or a comparison needs a one-line justification."""
    text = str(LEDGER.loc[check.claim_id, "value"])
    if CHECKABLE_WORDS.search(text):
        assert len(check.note.split()) >= 6 and "\n" not in check.note, (
            f"{check.claim_id}: '{text}' looks checkable and the note gives no reason"
        )


def test_not_checkable_rejects_a_bare_reason():
    # the same rule on a planted row: a number in the wording and a two-word note
    assert CHECKABLE_WORDS.search("1.5-4 kN at 0.8 m")
    assert CHECKABLE_WORDS.search("narrow tool higher")
    assert not CHECKABLE_WORDS.search("possible (dampers needed)")


def _input_objects(p) -> dict[int, str]:
    return {id(getattr(p, f.name)): f.name for f in dataclasses.fields(p)}


def _checks_with_one_reference(monkeypatch):
    """Every check recomputed while ``params.reference()`` returns one fixed instance."""
    # recomputed, not read from the disk cache: an unpickled result never shares an object
    monkeypatch.setenv(cache.NO_CACHE_ENV, "1")
    fixed = params.reference()
    original = params.reference
    monkeypatch.setattr(params, "reference", lambda **kw: original(**kw) if kw else fixed)
    for module in MODULES.values():
        for value in vars(module).values():
            if hasattr(value, "cache_clear") and "params.reference" in inspect.getsource(value):
                value.cache_clear()
    return fixed, [c for m in MODULES.values() for c in m.claim_checks()]


def test_reproduced_is_never_an_input_object(monkeypatch):
    """A reproduced claim's "ours" must be computed, not a parameter passed through."""
    fixed, checks = _checks_with_one_reference(monkeypatch)
    inputs = _input_objects(fixed)
    assert any(id(c.ours) in inputs for c in checks if c.status == "input")  # detection works
    same = [
        (c.claim_id, inputs[id(c.ours)])
        for c in checks
        if c.status == "reproduced" and c.ours is not None and id(c.ours) in inputs
    ]
    assert not same, f"reproduced claims whose value is an input parameter: {same}"


def test_compound_claims_have_every_part_asserted():
    """A range, bound, named set or ordering is judged by parts; reproduced only if all hold."""
    compound = [c for _, c in CHECKS if LEDGER.loc[c.claim_id, "kind"] in COMPOUND_KINDS]
    assert len(compound) >= 25
    partless = [c.claim_id for c in compound if not c.parts and c.status != "not_checkable"]
    assert not partless, f"compound claims checked on one part only: {partless}"
    failing = [
        (c.claim_id, [p.text for p in c.failed_parts])
        for c in compound
        if c.status == "reproduced" and c.failed_parts
    ]
    assert not failing, f"claims reported reproduced with a failing part: {failing}"


def test_a_failing_part_fails_the_claim():
    good = audit.part("upper end", 0.86, paper=0.9, rel_tol=0.2)
    bad = audit.part("lower end", 0.53, paper=0.4, rel_tol=0.2)
    claim = audit.reproduced("s2_galloping", None, parts=[good, bad])
    assert good.holds and not bad.holds
    assert not claim.within_tolerance
    with pytest.raises(AssertionError, match="s2_galloping"):
        audit.assert_reproduced([claim])
    assert audit.part("no one exceeds", 0.266, high=0.25).holds is False


@pytest.mark.parametrize(
    "check", [c for _, c in CHECKS if c.status == "diverges"], ids=lambda c: c.claim_id
)
def test_divergence_says_its_basis(check):
    assert check.basis in audit.BASES


def test_named_dodges_are_classified_honestly():
    status = {c.claim_id: c.status for _, c in CHECKS}
    for cid in ("p3_fix_konya", "s3_draft_per_area", "dis_ghi_thresholds", "res_c3_sites_classes"):
        assert status[cid] == "diverges", cid
    assert status["s2_galloping"] == "diverges"
    assert status["uq_sobol_max_ST"] == "diverges"
    assert status["cf_payback_r0_limit"] == "not_checkable"
    assert status["risk_setup_decomp"] == "input"
    particles = next(c for _, c in CHECKS if c.claim_id == "s3_particles")
    # The 3-D bed is the spec's (models.md §24): its count is checked against the spec's design
    # count of spheres, not called a scope cut any more.
    assert particles.basis == "spec_decision" and particles.expected is not None
    assert "spec" in particles.note


def test_ledger_value_columns_are_numbers():
    for col in audit.VALUE_COLUMNS:
        vals = LEDGER[col].dropna()
        assert pd.api.types.is_numeric_dtype(vals), col
    assert set(LEDGER["kind"]) <= set(audit.KINDS)


def test_models_never_import_the_audit():
    """Layering: no ctlib module below the audit imports it (no cycles).

    The book layer and the CLI sit above the audit (shape of issue 12, scripts/check_layers.py)
    and may import it: ``ctlib.book.cache`` computes the audit once per build.
    """
    root = Path(audit.__file__).parent.parent
    offenders = []
    for path in sorted(root.rglob("*.py")):
        parts = path.relative_to(root).parts
        if "audit" in parts or parts[0] in ("book", "cli"):
            continue
        for node in ast.walk(ast.parse(path.read_text())):
            names = []
            if isinstance(node, ast.ImportFrom) and node.module:
                names = [node.module] + (
                    [f"ctlib.{a.name}" for a in node.names] if node.module == "ctlib" else []
                )
            elif isinstance(node, ast.Import):
                names = [a.name for a in node.names]
            if any(n == "ctlib.audit" or n.startswith("ctlib.audit.") for n in names):
                offenders.append(str(path.relative_to(root)))
    assert not offenders, f"model modules importing the audit: {sorted(set(offenders))}"


#: Machine-readable numbers that are not printed in the row's text, and why.
DERIVED_LEDGER_NUMBERS = {
    "arch_bom_halving": "reading of 'roughly halved' (50 ± 10 %)",
    "anc_light_feasible_set": "count of the six named tools",
    "drf_moldboard_check": "a bound written as 0 ± the bound",
    "site_ludhiana_synth_ghi": "0.90 x 1894, as the tolerance text says (≈1705)",
    "p3_beauce_never_offgrid": "'none' as a count",
    "p3_fix_konya": "the paper's off-grid bound (< 100 grid h, p3_saopaulo_grid)",
    "lay_fixed_orientation_loss": "middle of the 5-10 range",
    "uq_mc_convergence": "a bound written as 0 ± the bound",
    "tor_tractor_30k": "≈-3.6k written out",
    "tor_tractor_45k": "≈+17.9k written out",
    "tor_top_driver": "rank 1 of the named driver",
    "env_payback_2yr": "reading of 'most' (more than half)",
    "env_sites_energy_positive": "'all six' as a count",
    "s7_hetenyi": "a bound written as 0 ± the bound",
    "s1_energy_check": "a bound written as 0 ± the bound",
    "s1_all_within_tol": "'yes' as 1",
    "s1_liftoff_duration": "a bound written as 0 ± the bound",
    "s2_fatigue_life": "~1e4 compared in log10",
    "s2_cable_co2": "reading of 'a few' (1-10 kg/yr)",
    "s3_draft_per_area": "'higher' as a ratio above 1",
    "dis_small_fields": "middle of the 30-50 range",
    "dis_degraded_npv": "'stays positive' as 1",
}


def test_ledger_numbers_are_the_papers_text():
    """Each machine-readable number is printed in the row's value or tolerance text, or is a
    documented reading of its words (DERIVED_LEDGER_NUMBERS)."""
    unexplained = []
    for cid, row in LEDGER.iterrows():
        printed = audit.text_numbers(f"{row['value']} {row['tolerance']}")
        for col in ("paper_value", "paper_low", "paper_high"):
            v = row[col]
            if pd.isna(v) or any(abs(abs(v) - abs(n)) <= 1e-9 * max(1.0, abs(n)) for n in printed):
                continue
            if cid not in DERIVED_LEDGER_NUMBERS:
                unexplained.append((cid, col, v))
    assert not unexplained, f"ledger numbers not in the paper's text: {unexplained}"


def test_s3_claims_frame_lists_every_s3_claim_with_its_status():
    from ctlib.audit import dem

    frame = dem.claims_frame()
    status = {c.claim_id: c.status for c in dem.claim_checks()}
    assert sorted(frame.index) == sorted(audit.owned_ids(dem))
    for cid, row in frame.iterrows():
        assert row["Status"].startswith(status[cid])
        assert row["Paper"] == LEDGER.loc[cid, "value"]
