"""The claim-by-claim audit of the paper's numbers.

The paper's quantitative claims are listed in ``data/paper_claims.csv`` (a copy of the
specification's ledger, with machine-readable columns added: ``paper_value``, ``paper_low``,
``paper_high``, ``rel_tol``, ``abs_tol`` and ``kind``, see ``data/SOURCES.md``). Each chapter
has a module in this package (``ctlib/audit/<chapter>.py``) that declares the claim-id
prefixes it owns and a ``claim_checks()`` function computing our value of each claim with
ctlib. The paper's value and the tolerance of a check are read from the ledger, never typed in
the module. Modules are discovered automatically, so adding a chapter never edits a shared
list.

Every claim ends in one of four states, each meaning one thing:

``reproduced``
    A result our model computes lies within the ledger's tolerance of the paper's value, and
    so does every part of a compound claim (both ends of a range, "no X exceeds", a named set,
    an ordering). One-line arithmetic on inputs is reproduced but flagged ``arithmetic`` and
    not counted as an independent reproduction.
``input``
    A value we take from the paper (a parameter, a price, a sampling range): shown beside the
    paper's, never counted as a confirmation. When it carries a number the tests assert that
    our data still equals the paper's.
``diverges``
    Computed, outside the tolerance (or a part fails). ``basis`` says why:
    ``paper_inconsistent`` (the paper's own numbers conflict), ``spec_decision`` (the
    specification decided a different model or value) or ``simpler_model`` (our model is a
    simpler or smaller one than the paper's). The tests assert the divergence is real.
``not_checkable``
    The claim carries nothing to compare (a recommendation, a statement about the original
    pipeline, data not bundled); the note says why in one line.

The book's audit page renders :func:`audit_frame`; ``tests/audit/test_audit.py`` asserts every check
and that each chapter covers every ledger row of its prefixes.
"""

from __future__ import annotations

import importlib
import math
import pkgutil
import re
from collections.abc import Iterable
from dataclasses import dataclass
from functools import cache
from types import ModuleType

import numpy as np
import pandas as pd

from ctlib.data import read_table
from ctlib.formatting import deviation_pct_text, number_text, tolerance_text

__all__ = [
    "BASES",
    "STATUSES",
    "ClaimCheck",
    "Part",
    "assert_reproduced",
    "audit_frame",
    "audit_records",
    "chapter_modules",
    "chapter_table",
    "claims_table",
    "computed",
    "computed_many",
    "diverges",
    "input_value",
    "key_results_table",
    "ledger",
    "ledger_number",
    "ledger_tolerance",
    "ledger_value",
    "not_checkable",
    "part",
    "reproduced",
    "status_counts",
]

STATUSES = ("reproduced", "input", "diverges", "not_checkable")
#: Why a claim diverges: the paper contradicts itself, the spec decided, our model is simpler.
BASES = ("paper_inconsistent", "spec_decision", "simpler_model")
LEDGER_FILE = "paper_claims.csv"
TEXT_COLUMNS = ("id", "section", "quantity", "value", "tolerance", "inputs", "source")
VALUE_COLUMNS = ("paper_value", "paper_low", "paper_high", "rel_tol", "abs_tol")
KINDS = ("value", "range", "bound", "set", "ordering", "count", "input", "text")

_MISSING = object()


def _tol_bound(paper: float, rel_tol: float | None, abs_tol: float | None) -> float:
    bound = 0.0
    if rel_tol is not None:
        bound = max(bound, rel_tol * abs(paper))
    if abs_tol is not None:
        bound = max(bound, abs_tol)
    return bound


@dataclass(frozen=True)
class Part:
    """One assertion of a compound claim: a value against the paper's, or inside bounds.

    Attributes
    ----------
    label : str
        What the part asserts, in words (e.g. ``"lower end at 1.5 kN"``).
    ours : float
        Our computed value.
    paper : float or None
        The paper's value, compared at ``rel_tol`` / ``abs_tol``; or None when only bounds apply.
    low, high : float or None
        Inclusive bounds ``low <= ours <= high`` (``"no X exceeds h"`` is ``high=h``).
    """

    label: str
    ours: float
    paper: float | None = None
    rel_tol: float | None = None
    abs_tol: float | None = None
    low: float | None = None
    high: float | None = None

    def __post_init__(self) -> None:
        """Check the paper value or bounds, the tolerance and our value (else ValueError)."""
        if self.paper is None and self.low is None and self.high is None:
            raise ValueError(f"part {self.label!r}: needs a paper value or a bound")
        if self.paper is not None and self.rel_tol is None and self.abs_tol is None:
            raise ValueError(f"part {self.label!r}: a paper value needs rel_tol or abs_tol")
        if not np.isfinite(self.ours):
            raise ValueError(f"part {self.label!r}: our value is not finite ({self.ours})")

    @property
    def holds(self) -> bool:
        """Whether the part's assertion is true."""
        ok = True
        if self.paper is not None:
            bound = _tol_bound(self.paper, self.rel_tol, self.abs_tol)
            ok = abs(self.ours - self.paper) <= bound * (1 + 1e-12) + 1e-15
        if self.low is not None:
            ok = ok and self.ours >= self.low - 1e-12 * max(1.0, abs(self.low))
        if self.high is not None:
            ok = ok and self.ours <= self.high + 1e-12 * max(1.0, abs(self.high))
        return bool(ok)

    @property
    def text(self) -> str:
        """The part in one line, e.g. ``"lower end: 0.53 vs 0.4 ±20 % - fails"``."""
        if self.paper is not None:
            what = f"{number_text(self.ours)} vs {number_text(self.paper)}"
        else:
            lo = "" if self.low is None else f"{number_text(self.low)} ≤ "
            hi = "" if self.high is None else f" ≤ {number_text(self.high)}"
            what = f"{lo}{number_text(self.ours)}{hi}"
        return f"{self.label}: {what} ({'holds' if self.holds else 'fails'})"


def part(
    label: str,
    ours: float,
    *,
    paper: float | None = None,
    rel_tol: float | None = None,
    abs_tol: float | None = None,
    low: float | None = None,
    high: float | None = None,
) -> Part:
    """One part of a compound claim (see :class:`Part`)."""
    return Part(label, float(ours), paper, rel_tol, abs_tol, low, high)


@dataclass(frozen=True)
class ClaimCheck:
    """Our value of one claim of the paper, and how it compares.

    Attributes
    ----------
    claim_id : str
        Row id in ``data/paper_claims.csv``.
    ours, paper : float or None
        Our value and the paper's (read from the ledger's ``paper_value``); None where the
        claim has no single number (a compound claim is judged by its ``parts``).
    rel_tol, abs_tol : float or None
        Tolerance of the comparison (relative to ``paper``, or absolute); the ledger's.
    status : {"reproduced", "input", "diverges", "not_checkable"}
    note : str
        The reason for ``input``, ``diverges`` and ``not_checkable``; else an optional comment.
    expected : float or None
        For ``diverges``: the value the model is expected to give (e.g. the spec's), checked
        at ``expected_rel_tol``.
    parts : tuple of Part
        The further assertions of a compound claim; the claim holds only if all of them do.
    basis : str
        For ``diverges``: one of :data:`BASES`.
    arithmetic : bool
        A ``reproduced`` value that is one line of arithmetic on inputs (``9 × 380``): true,
        but not an independent reproduction.
    """

    claim_id: str
    ours: float | None
    paper: float | None
    rel_tol: float | None = None
    abs_tol: float | None = None
    status: str = "reproduced"
    note: str = ""
    expected: float | None = None
    expected_rel_tol: float = 1e-3
    parts: tuple[Part, ...] = ()
    basis: str = ""
    arithmetic: bool = False

    def __post_init__(self) -> None:
        """Check status, note and basis of the claim (else ValueError naming the claim)."""
        cid = self.claim_id
        if self.status not in STATUSES:
            raise ValueError(f"{cid}: status {self.status!r} not in {STATUSES}")
        if self.status != "reproduced" and not self.note.strip():
            raise ValueError(f"{cid}: a {self.status} claim needs a reason in note")
        if self.status == "diverges" and self.basis not in BASES:
            raise ValueError(f"{cid}: a diverging claim needs basis in {BASES}, got {self.basis!r}")
        if self.status in ("reproduced", "diverges"):
            if self.paper is None and not self.parts:
                raise ValueError(f"{cid}: a computed claim needs a paper value or parts")
            if self.paper is not None:
                if self.ours is None:
                    raise ValueError(f"{cid}: numeric claim needs ours and paper values")
                if self.rel_tol is None and self.abs_tol is None:
                    raise ValueError(f"{cid}: numeric claim needs rel_tol or abs_tol")
        if self.status == "input" and self.paper is not None and self.ours is None:
            raise ValueError(f"{cid}: an input with a paper value needs our value")
        if self.ours is not None and not np.isfinite(self.ours):
            raise ValueError(f"{cid}: our value is not finite ({self.ours})")

    @property
    def deviation(self) -> float | None:
        """Relative deviation (ours - paper) / abs(paper), or the absolute one if paper is 0."""
        if self.ours is None or self.paper is None:
            return None
        if self.paper == 0:
            return float(self.ours)
        return float((self.ours - self.paper) / abs(self.paper))

    @property
    def headline_holds(self) -> bool:
        """Whether ``ours`` lies within the tolerance of ``paper`` (True if there is none)."""
        if self.paper is None:
            return True
        if self.ours is None:
            return False
        bound = _tol_bound(self.paper, self.rel_tol, self.abs_tol)
        return bool(abs(self.ours - self.paper) <= bound * (1 + 1e-12))

    @property
    def failed_parts(self) -> list[Part]:
        """The parts of a compound claim that do not hold."""
        return [p for p in self.parts if not p.holds]

    @property
    def within_tolerance(self) -> bool:
        """Whether the headline value and every part of the claim hold."""
        if self.paper is None and not self.parts:
            return False
        return self.headline_holds and not self.failed_parts

    @property
    def independent(self) -> bool:
        """A reproduced claim that is more than arithmetic on inputs."""
        return self.status == "reproduced" and not self.arithmetic

    @property
    def tolerance_text(self) -> str:
        """The tolerance as text: ``±5 %``, ``±0.1``, both, or ``rounding only``.

        See :func:`ctlib.formatting.tolerance_text`; empty when there is none.
        """
        return tolerance_text(self.rel_tol, self.abs_tol)

    @property
    def parts_text(self) -> str:
        """Every part in one line each, joined by ``"; "``."""
        return "; ".join(p.text for p in self.parts)


# The ledger is data: its CSV is read once per process (the only caches of this package are
# reads of data/paper_claims.csv and the ownership index built from it; no computed result
# is cached here).
@cache
def _ledger() -> pd.DataFrame:
    frame = read_table(LEDGER_FILE, required_columns=(*TEXT_COLUMNS, *VALUE_COLUMNS, "kind"))
    bad = sorted(set(frame["kind"].dropna()) - set(KINDS))
    if bad:
        from ctlib.errors import DataFileError

        raise DataFileError(f"{LEDGER_FILE}: kind {bad} not in {KINDS}")
    return frame


def ledger() -> pd.DataFrame:
    """The paper's claims ledger (``data/paper_claims.csv``) indexed by claim id."""
    return _ledger().set_index("id").copy()


@cache
def _ledger_rows() -> dict[str, dict]:
    return {str(r["id"]): r for r in _ledger().to_dict("records")}


def _cell(claim_id: str, column: str) -> float | None:
    rows = _ledger_rows()
    if claim_id not in rows:
        raise KeyError(f"{claim_id}: not a ledger id")
    v = rows[claim_id][column]
    if v is None or (isinstance(v, float) and math.isnan(v)) or v == "":
        return None
    return float(v)


def ledger_value(claim_id: str, column: str = "paper_value") -> float:
    """A machine-readable number of a ledger row (``paper_value``, ``paper_low``, ...).

    Raises
    ------
    ValueError
        If the row leaves that column empty.
    """
    if column not in VALUE_COLUMNS:
        raise ValueError(f"column={column!r} not in {VALUE_COLUMNS}")
    v = _cell(claim_id, column)
    if v is None:
        raise ValueError(f"{claim_id}: the ledger gives no {column}")
    return v


def ledger_tolerance(claim_id: str) -> tuple[float | None, float | None]:
    """The ledger's ``(rel_tol, abs_tol)`` of a claim (None where a column is empty)."""
    return _cell(claim_id, "rel_tol"), _cell(claim_id, "abs_tol")


def _paper_and_tol(claim_id, paper, rel_tol, abs_tol):  # type: ignore[no-untyped-def]
    if paper is _MISSING:
        paper = _cell(claim_id, "paper_value")
    if rel_tol is _MISSING and abs_tol is _MISSING:
        rel_tol, abs_tol = ledger_tolerance(claim_id)
    rel_tol = None if rel_tol is _MISSING else rel_tol
    abs_tol = None if abs_tol is _MISSING else abs_tol
    return (None if paper is None else float(paper)), rel_tol, abs_tol


def reproduced(
    claim_id: str,
    ours: float | None,
    paper: float | None = _MISSING,  # type: ignore[assignment]
    *,
    rel_tol: float | None = _MISSING,  # type: ignore[assignment]
    abs_tol: float | None = _MISSING,  # type: ignore[assignment]
    note: str = "",
    parts: Iterable[Part] = (),
    arithmetic: bool = False,
) -> ClaimCheck:
    """A claim our model reproduces; the paper's value and tolerance come from the ledger.

    ``paper``, ``rel_tol`` and ``abs_tol`` default to the ledger's ``paper_value``,
    ``rel_tol`` and ``abs_tol`` (the tests assert a check never differs from its ledger row).
    """
    paper, rel_tol, abs_tol = _paper_and_tol(claim_id, paper, rel_tol, abs_tol)
    return ClaimCheck(
        claim_id,
        None if ours is None else float(ours),
        paper,
        rel_tol,
        abs_tol,
        "reproduced",
        note,
        parts=tuple(parts),
        arithmetic=arithmetic,
    )


def diverges(
    claim_id: str,
    ours: float | None,
    paper: float | None = _MISSING,  # type: ignore[assignment]
    *,
    reason: str,
    basis: str,
    rel_tol: float | None = _MISSING,  # type: ignore[assignment]
    abs_tol: float | None = _MISSING,  # type: ignore[assignment]
    expected: float | None = None,
    expected_rel_tol: float = 1e-3,
    parts: Iterable[Part] = (),
) -> ClaimCheck:
    """A claim we compute but do not reproduce, with its reason and :data:`BASES` basis."""
    paper, rel_tol, abs_tol = _paper_and_tol(claim_id, paper, rel_tol, abs_tol)
    return ClaimCheck(
        claim_id,
        None if ours is None else float(ours),
        paper,
        rel_tol,
        abs_tol,
        "diverges",
        reason,
        None if expected is None else float(expected),
        expected_rel_tol,
        parts=tuple(parts),
        basis=basis,
    )


def input_value(
    claim_id: str, ours: float | None, *, note: str, parts: Iterable[Part] = ()
) -> ClaimCheck:
    """A value we take from the paper; the ledger's value is shown beside ours, not counted.

    When the ledger gives a ``paper_value`` the tests assert ``ours`` still equals it within
    the ledger's tolerance (the bundled data has not drifted from the paper).
    """
    paper, rel_tol, abs_tol = _paper_and_tol(claim_id, _MISSING, _MISSING, _MISSING)
    if paper is not None and rel_tol is None and abs_tol is None:
        rel_tol = 0.0
    return ClaimCheck(
        claim_id,
        None if ours is None else float(ours),
        paper,
        rel_tol,
        abs_tol,
        "input",
        note,
        parts=tuple(parts),
    )


def not_checkable(claim_id: str, reason: str, ours: float | None = None) -> ClaimCheck:
    """A claim that carries nothing to compare; ``reason`` says why in one line."""
    return ClaimCheck(claim_id, ours, None, status="not_checkable", note=reason)


def chapter_modules() -> dict[str, ModuleType]:
    """Audit modules of all chapters, keyed by module name (discovered in this package)."""
    out = {}
    for info in sorted(pkgutil.iter_modules(__path__), key=lambda i: i.name):
        if info.name.startswith("_"):
            continue
        out[info.name] = importlib.import_module(f"{__name__}.{info.name}")
    return out


#: Audit modules whose values :func:`computed` reads (model chapters and the S4 study); a
#: fixed list, so an unfinished module elsewhere in ``ctlib.audit`` cannot break the pages.
SOURCE_AUDITS = (
    "reference",
    "physics",
    "soil",
    "energy",
    "economics",
    "layout",
    "compaction",
    "uncertainty",
    "variants",
    "envelope",
    "competitors",
    "codesign_robustness",
)


@cache  # which module owns an id: an index of the ledger and the modules' IDS, not a result
def _owner(claim_id: str) -> str | None:
    for name in SOURCE_AUDITS:
        if claim_id in owned_ids(importlib.import_module(f"{__name__}.{name}")):
            return name
    return None


def _module_checks(name: str) -> dict[str, ClaimCheck]:
    module = importlib.import_module(f"{__name__}.{name}")
    return {c.claim_id: c for c in module.claim_checks()}


def computed_many(claim_ids: Iterable[str]) -> dict[str, float]:
    """Our values of several claims of the model chapters, each owning chapter evaluated once.

    Parameters
    ----------
    claim_ids : iterable of str
        Ledger ids owned by model chapters.

    Returns
    -------
    dict of str to float
        The ``ours`` value of each check, keyed by claim id. Nothing is cached: each call
        evaluates the owning chapters' checks afresh (the models cache their own inputs).

    Raises
    ------
    ParameterError
        If no model chapter owns an id or its check carries no number.
    """
    from ctlib.errors import ParameterError

    ids = list(claim_ids)
    owners = {cid: _owner(cid) for cid in ids}
    checks = {name: _module_checks(name) for name in set(owners.values()) if name is not None}
    out = {}
    for cid in ids:
        owner = owners[cid]
        check = None if owner is None else checks[owner].get(cid)
        if check is None or check.ours is None:
            raise ParameterError(
                f"claim_id={cid!r}: not a numeric claim of a model chapter "
                f"(owner: {owner or 'none'})"
            )
        out[cid] = float(check.ours)
    return out


def computed(claim_id: str) -> float:
    """Our value of a claim checked by a model chapter's audit module (for the book's pages).

    Only the owning chapter's checks are evaluated, afresh on every call (no results cache;
    :func:`computed_many` evaluates each owner once for several ids).

    Parameters
    ----------
    claim_id : str
        Ledger id owned by a model chapter (e.g. ``"cmp_index_ratio"``).

    Returns
    -------
    float
        The ``ours`` value of that chapter's check.

    Raises
    ------
    ParameterError
        If no model chapter owns ``claim_id`` or its check carries no number.
    """
    return computed_many([claim_id])[claim_id]


def assert_reproduced(checks: Iterable[ClaimCheck]) -> None:
    """Raise ``AssertionError`` naming every ``reproduced`` claim no longer within tolerance.

    A reproduced claim fails when its value or any part of it no longer holds; ``input``,
    ``diverges`` and ``not_checkable`` claims never fail here. The last (hidden) cell of each
    chapter calls this on its own checks when it runs at the reference, so a chapter cannot
    build while it contradicts one of its audited claims.
    """
    failed = [c.claim_id for c in checks if c.status == "reproduced" and not c.within_tolerance]
    if failed:
        raise AssertionError(f"claims no longer reproduced: {failed}")


def ledger_number(claim_id: str, index: int = 0) -> float:
    """The ``index``-th number printed in the ledger's value text of a claim.

    The ledger keeps the paper's wording (``"4.4 (4%)"``, ``"(1800, 11.5)"``); prose that quotes
    the paper's own number glues it from here rather than typing it. ``index=-1`` is the last.
    """
    text = str(_ledger_rows()[claim_id]["value"])
    # a sign only where it cannot be a range dash ("1.2-1.9" holds 1.2 and 1.9)
    numbers = re.findall(r"(?<![\d.])[-+]?\d[\d,]*(?:\.\d+)?", text)
    if not numbers:
        raise ValueError(f"{claim_id}: the ledger value {text!r} holds no number")
    return float(numbers[index].replace(",", ""))


def text_numbers(text: str) -> list[float]:
    """The numbers printed in a text, in order (``"1.2-1.9"`` holds 1.2 and 1.9)."""
    # a sign only where it cannot be a range dash
    found = re.findall(r"(?<![\d.])[-+−]?\d[\d,]*(?:\.\d+)?(?:e[-+]?\d+)?", text)
    return [float(n.replace(",", "").replace("−", "-")) for n in found]


def owned_ids(module: ModuleType) -> list[str]:
    """Ledger ids a chapter module owns: its ``PREFIXES`` plus its explicit ``IDS``."""
    ids = ledger().index
    prefixes = tuple(getattr(module, "PREFIXES", ()))
    extra = set(getattr(module, "IDS", ()))
    return [i for i in ids if (prefixes and i.startswith(prefixes)) or i in extra]


def _plain(value: object) -> object:
    """A numpy scalar as the Python scalar it holds (so a record is plain JSON)."""
    if isinstance(value, np.bool_):
        return bool(value)
    if isinstance(value, np.integer):
        return int(value)
    if isinstance(value, np.floating):
        return float(value)
    return value


def audit_records(modules: dict[str, ModuleType] | None = None) -> list[dict[str, object]]:
    """All claim checks of all chapters joined with the ledger's text, one dict per claim.

    The rows of :func:`audit_frame`, as plain Python values (str, float, int, bool or None),
    so that they can be stored as JSON and read back into an equal frame
    (``pandas.DataFrame(records)``); the book computes them once per build
    (:func:`ctlib.book.cache.audit_frame`).
    """
    modules = chapter_modules() if modules is None else modules
    led = ledger()
    rows = []
    for name, module in modules.items():
        for c in module.claim_checks():
            row = led.loc[c.claim_id] if c.claim_id in led.index else None
            record = {
                "chapter": name,
                "claim_id": c.claim_id,
                "quantity": None if row is None else row["quantity"],
                "paper_text": None if row is None else row["value"],
                "kind": None if row is None else row["kind"],
                "paper": c.paper,
                "ours": c.ours,
                "deviation_pct": None if c.deviation is None or c.paper == 0 else 100 * c.deviation,
                "tolerance": c.tolerance_text,
                "status": c.status,
                "basis": c.basis,
                "independent": c.independent,
                "parts": c.parts_text,
                "note": c.note,
            }
            rows.append({k: _plain(v) for k, v in record.items()})
    return rows


def audit_frame(modules: dict[str, ModuleType] | None = None) -> pd.DataFrame:
    """All claim checks of all chapters joined with the ledger's text, one row per claim.

    ``pandas.DataFrame(audit_records(modules))``; the book's pages read the one computed for
    the build (:func:`ctlib.book.cache.audit_frame`) instead of computing it each.
    """
    return pd.DataFrame(audit_records(modules))


def status_counts(frame: pd.DataFrame | None = None) -> dict[str, int]:
    """Counts of the audit for the book's pages.

    Parameters
    ----------
    frame : DataFrame, optional
        An :func:`audit_frame` (computed if not given).

    Returns
    -------
    dict of str to int
        ``n_ledger`` (rows of the ledger), ``n_checked`` (checks), ``n_reproduced``,
        ``n_independent``, ``n_arithmetic`` (reproduced but arithmetic on inputs),
        ``n_input``, ``n_diverges`` and ``n_not_checkable``.
    """
    frame = audit_frame() if frame is None else frame
    counts = frame["status"].value_counts()
    n_rep = int(counts.get("reproduced", 0))
    n_ind = int(frame["independent"].sum())
    return {
        "n_ledger": len(_ledger()),
        "n_checked": len(frame),
        "n_reproduced": n_rep,
        "n_independent": n_ind,
        "n_arithmetic": n_rep - n_ind,
        "n_input": int(counts.get("input", 0)),
        "n_diverges": int(counts.get("diverges", 0)),
        "n_not_checkable": int(counts.get("not_checkable", 0)),
    }


def chapter_table(frame: pd.DataFrame) -> pd.DataFrame:
    """Checks per chapter and status, the independent reproductions and a total row."""
    table = pd.crosstab(frame["chapter"], frame["status"]).reindex(
        columns=list(STATUSES), fill_value=0
    )
    table["independent"] = frame.groupby("chapter")["independent"].sum().astype(int)
    table.loc["total"] = table.sum(axis=0)
    return table


def claims_table(frame: pd.DataFrame, status: str, columns: list[str]) -> pd.DataFrame:
    """The checks of one status as the audit page shows them (numbers as text).

    Numbers follow :mod:`ctlib.formatting`: 4 significant digits, whole numbers with thousands
    separators from 1,000 up, never scientific notation; a deviation that is floating-point
    noise (below :data:`ctlib.formatting.NOISE_REL` of the values) is shown as 0.

    Parameters
    ----------
    frame : DataFrame
        An :func:`audit_frame`.
    status : str
        One of :data:`STATUSES`.
    columns : list of str
        Columns of the frame to show (``deviation_pct`` is shown as ``deviation [%]``).
    """
    if status not in STATUSES:
        raise ValueError(f"status={status!r} not in {STATUSES}")
    rows = frame[frame["status"] == status]
    out = rows.assign(
        paper=[number_text(v) for v in rows["paper"]],
        ours=[number_text(v) for v in rows["ours"]],
        deviation_pct=[
            deviation_pct_text(d, o, p)
            for d, o, p in zip(rows["deviation_pct"], rows["ours"], rows["paper"], strict=True)
        ],
    )
    return out.set_index("claim_id")[columns].rename(columns={"deviation_pct": "deviation [%]"})


#: The claims of the landing page's key-results table: id -> (result, unit, format).
KEY_RESULTS: dict[str, tuple[str, str, str]] = {
    "var_base_throughput": ("Off-grid throughput", "decares/day", "{:.1f}"),
    "var_base_energy": ("Battery energy per decare", "Wh", "{:.0f}"),
    "lib_median_ratio": ("Draft of co-designed vs conventional tools (median)", "-", "{:.2f}"),
    "p3_beauce_p50": ("Hourly model, median day, cloudiest site (Beauce)", "decares/day", "{:.1f}"),
    "p3_konya_p50": ("Hourly model, median day, sunniest site (Konya)", "decares/day", "{:.1f}"),
    "lay_eta_corpus_median": ("Field-shape efficiency, median of 50 fields", "-", "{:.2f}"),
    "cmp_field001_reduction": ("Compacted area avoided on a rectangle field", "%", "{:.1f}"),
    "cmp_index_ratio": ("Contact-energy index, tractor / carriage", "x", "{:.0f}"),
    "cf_npv": ("NPV replacing a used diesel tractor, 25 ha/yr, 8 %, 15 yr", "EUR", "{:,.0f}"),
    "cf_payback": ("Discounted payback of the 870 EUR capex difference", "yr", "{:.2f}"),
    "lca_ct_total": ("Life-cycle CO2, CableTract", "kg/(ha yr)", "{:.1f}"),
    "lca_diesel_total": ("Life-cycle CO2, diesel tractor", "kg/(ha yr)", "{:.1f}"),
    "lca_ev_total": ("Life-cycle CO2, electric tractor", "kg/(ha yr)", "{:.1f}"),
    "env_npv_positive_rep": ("Envelope cells with positive NPV (replacement frame)", "%", "{:.0f}"),
    "uq_mc_p50_at_ref": (
        "Monte Carlo median throughput at the reference draft",
        "decares/day",
        "{:.1f}",
    ),
}


def key_results_table(frame: pd.DataFrame) -> pd.DataFrame:
    """The landing page's key results: our value (formatted), the paper's text and the status.

    Rows are the :data:`KEY_RESULTS` claims present in ``frame`` (an :func:`audit_frame`).
    """
    frame = frame.set_index("claim_id")
    present = [k for k in KEY_RESULTS if k in frame.index]
    rows = pd.DataFrame(
        {
            "result": [KEY_RESULTS[k][0] for k in present],
            "unit": [KEY_RESULTS[k][1] for k in present],
            "ours": [KEY_RESULTS[k][2].format(frame.loc[k, "ours"]) for k in present],
            "paper": [frame.loc[k, "paper_text"] for k in present],
            "status": [frame.loc[k, "status"] for k in present],
        }
    )
    return rows.set_index("result")
