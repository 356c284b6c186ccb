"""The claim-by-claim audit of the paper's numbers.

The paper's quantitative claims are listed, with the tolerance they are checked at, in
``data/paper_claims.csv`` (a copy of the specification's ledger). Each chapter has a module in
this package (``ctlib/audit/<chapter>.py``) that declares the claim-id prefixes it owns and a
``claim_checks()`` function computing our value of each claim with ctlib. Modules are
discovered automatically, so adding a chapter never edits a shared list.

Every claim ends in one of three states:

``reproduced``
    Our value lies within the stated tolerance of the paper's value (asserted in the tests).
``diverges``
    Our value does not reproduce the paper's and the reason is documented (a decision of the
    spec, an inconsistency of the paper). The tests assert the divergence is real, so a fix
    that makes it reproduce forces the status to be updated.
``not_numeric``
    The claim is an input, a literature band or a qualitative statement; the reason says why
    and where it is used.

The book's audit chapter renders :func:`audit_frame`; ``tests/test_audit.py`` asserts every
check and that each chapter covers every ledger row of its prefixes.
"""

from __future__ import annotations

import importlib
import pkgutil
from collections.abc import Iterable
from dataclasses import dataclass
from functools import cache
from types import ModuleType

import numpy as np
import pandas as pd

from ctlib.data import read_table

__all__ = [
    "STATUSES",
    "ClaimCheck",
    "assert_reproduced",
    "audit_frame",
    "chapter_modules",
    "diverges",
    "ledger",
    "ledger_number",
    "not_numeric",
    "reproduced",
]

STATUSES = ("reproduced", "diverges", "not_numeric")
LEDGER_FILE = "paper_claims.csv"


@dataclass(frozen=True)
class ClaimCheck:
    """Our value of one claim of the paper, and how it compares.

    Attributes
    ----------
    claim_id : str
        Row id in ``data/paper_claims.csv``.
    ours, paper : float or None
        Our computed value and the paper's value (None for ``not_numeric``).
    rel_tol, abs_tol : float or None
        Tolerance of the comparison (relative to ``paper``, or absolute); the ledger's.
    status : {"reproduced", "diverges", "not_numeric"}
    note : str
        For ``diverges`` and ``not_numeric`` the reason; otherwise an optional comment.
    expected : float or None
        For ``diverges``: the value the model is expected to give (e.g. the spec's), checked
        at ``expected_rel_tol``.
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

    def __post_init__(self) -> None:
        if self.status not in STATUSES:
            raise ValueError(f"{self.claim_id}: status {self.status!r} not in {STATUSES}")
        if self.status != "reproduced" and not self.note.strip():
            raise ValueError(f"{self.claim_id}: a {self.status} claim needs a reason in note")
        if self.status != "not_numeric":
            if self.ours is None or self.paper is None:
                raise ValueError(f"{self.claim_id}: numeric claim needs ours and paper values")
            if self.rel_tol is None and self.abs_tol is None:
                raise ValueError(f"{self.claim_id}: numeric claim needs rel_tol or abs_tol")
            if not np.isfinite(self.ours):
                raise ValueError(f"{self.claim_id}: our value is not finite ({self.ours})")

    @property
    def deviation(self) -> float | None:
        """Relative deviation (ours - paper) / abs(paper), or the absolute one if paper is 0."""
        if self.ours is None or self.paper is None:
            return None
        if self.paper == 0:
            return float(self.ours)
        return float((self.ours - self.paper) / abs(self.paper))

    @property
    def within_tolerance(self) -> bool:
        """Whether ``ours`` lies within the stated tolerance of ``paper``."""
        if self.ours is None or self.paper is None:
            return False
        bound = 0.0
        if self.rel_tol is not None:
            bound = max(bound, self.rel_tol * abs(self.paper))
        if self.abs_tol is not None:
            bound = max(bound, self.abs_tol)
        return bool(abs(self.ours - self.paper) <= bound * (1 + 1e-12))

    @property
    def tolerance_text(self) -> str:
        parts = []
        if self.rel_tol is not None:
            parts.append(f"±{self.rel_tol * 100:g} %")
        if self.abs_tol is not None:
            parts.append(f"±{self.abs_tol:g}")
        return " / ".join(parts)


def reproduced(
    claim_id: str,
    ours: float,
    paper: float,
    *,
    rel_tol: float | None = None,
    abs_tol: float | None = None,
    note: str = "",
) -> ClaimCheck:
    """A claim our model reproduces within the ledger's tolerance."""
    return ClaimCheck(claim_id, float(ours), float(paper), rel_tol, abs_tol, "reproduced", note)


def diverges(
    claim_id: str,
    ours: float,
    paper: float,
    *,
    reason: str,
    rel_tol: float | None = None,
    abs_tol: float | None = None,
    expected: float | None = None,
    expected_rel_tol: float = 1e-3,
) -> ClaimCheck:
    """A claim we do not reproduce, with the documented reason (e.g. ``"D-08: ..."``)."""
    return ClaimCheck(
        claim_id,
        float(ours),
        float(paper),
        rel_tol,
        abs_tol,
        "diverges",
        reason,
        None if expected is None else float(expected),
        expected_rel_tol,
    )


def not_numeric(claim_id: str, reason: str, ours: float | None = None) -> ClaimCheck:
    """An input, literature band or qualitative claim; ``reason`` says how it is handled."""
    return ClaimCheck(claim_id, ours, None, status="not_numeric", note=reason)


@cache
def _ledger() -> pd.DataFrame:
    return read_table(
        LEDGER_FILE,
        required_columns=("id", "section", "quantity", "value", "tolerance", "inputs", "source"),
    )


def ledger() -> pd.DataFrame:
    """The paper's claims ledger (``data/paper_claims.csv``) indexed by claim id."""
    return _ledger().set_index("id").copy()


def chapter_modules() -> dict[str, ModuleType]:
    """Audit modules of all chapters, keyed by module name (discovered in this package)."""
    out = {}
    for info in sorted(pkgutil.iter_modules(__path__), key=lambda i: i.name):
        if info.name.startswith("_"):
            continue
        out[info.name] = importlib.import_module(f"{__name__}.{info.name}")
    return out


def assert_reproduced(checks: Iterable[ClaimCheck]) -> None:
    """Raise ``AssertionError`` naming every ``reproduced`` claim no longer within tolerance.

    The last (hidden) cell of each chapter calls this on its own checks when it runs at the
    reference, so a chapter cannot build while it contradicts one of its audited claims.
    """
    failed = [c.claim_id for c in checks if c.status == "reproduced" and not c.within_tolerance]
    if failed:
        raise AssertionError(f"claims no longer reproduced: {failed}")


def ledger_number(claim_id: str, index: int = 0) -> float:
    """The ``index``-th number printed in the ledger's value text of a claim.

    The ledger keeps the paper's wording (``"4.4 (4%)"``, ``"(1800, 11.5)"``); prose that quotes
    the paper's own number glues it from here rather than typing it. ``index=-1`` is the last.
    """
    import re

    text = str(ledger().loc[claim_id, "value"])
    # a sign only where it cannot be a range dash ("1.2-1.9" holds 1.2 and 1.9)
    numbers = re.findall(r"(?<![\d.])[-+]?\d[\d,]*(?:\.\d+)?", text)
    if not numbers:
        raise ValueError(f"{claim_id}: the ledger value {text!r} holds no number")
    return float(numbers[index].replace(",", ""))


def owned_ids(module: ModuleType) -> list[str]:
    """Ledger ids a chapter module owns: its ``PREFIXES`` plus its explicit ``IDS``."""
    ids = ledger().index
    prefixes = tuple(getattr(module, "PREFIXES", ()))
    extra = set(getattr(module, "IDS", ()))
    return [i for i in ids if (prefixes and i.startswith(prefixes)) or i in extra]


def audit_frame(modules: dict[str, ModuleType] | None = None) -> pd.DataFrame:
    """All claim checks of all chapters joined with the ledger's text, one row per claim."""
    modules = chapter_modules() if modules is None else modules
    led = ledger()
    rows = []
    for name, module in modules.items():
        for c in module.claim_checks():
            row = led.loc[c.claim_id] if c.claim_id in led.index else None
            rows.append(
                {
                    "chapter": name,
                    "claim_id": c.claim_id,
                    "quantity": None if row is None else row["quantity"],
                    "paper_text": None if row is None else row["value"],
                    "paper": c.paper,
                    "ours": c.ours,
                    "deviation_pct": None
                    if c.deviation is None or c.paper == 0
                    else 100 * c.deviation,
                    "tolerance": c.tolerance_text,
                    "status": c.status,
                    "note": c.note,
                }
            )
    return pd.DataFrame(rows)
