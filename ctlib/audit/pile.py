"""Audit of the anchor p–y chapter (S7): single-pile capacities, group, working nominal.

Owns the ledger rows ``s7_*`` (paper sec:v-s7). A pure consumer: our numbers are the keys of
:meth:`ctlib.verification.s7_pile.study.Result.summary`, the paper's are read from the ledger.
"""

from __future__ import annotations

from collections.abc import Mapping

import pandas as pd

from ctlib.audit import (
    ClaimCheck,
    input_value,
    ledger,
    ledger_number,
    ledger_value,
    part,
    reproduced,
)
from ctlib.verification import s7_pile

PREFIXES = ("s7_",)

#: Ledger rows of the chapter's comparison table and the quantity each row names.
COMPARED = {
    "s7_single_loose_free": "single pile, loose, free head [kN]",
    "s7_single_md_fixed": "single pile, medium-dense, fixed head [kN]",
    "s7_group_eff": "group efficiency [-]",
    "s7_working_nominal": "working nominal per auger [kN]",
    "s7_hetenyi": "linear limit vs Hetényi [%]",
    "s7_augers_p90": "augers at P90 3.0 kN",
    "s7_margin": "margin of 9 installed augers",
}


def _summary(summary: Mapping[str, float] | None) -> Mapping[str, float]:
    return s7_pile.run().summary() if summary is None else summary


def claim_checks(summary: Mapping[str, float] | None = None) -> list[ClaimCheck]:
    """Our value of each claim owned by this chapter.

    Parameters
    ----------
    summary : mapping, optional
        :meth:`ctlib.verification.s7_pile.study.Result.summary` at the reference set-up (default: a
        fresh ``s7_pile.run()``).
    """
    s = _summary(summary)
    hetenyi = max(s["het_free_err_pct"], s["het_fixed_err_pct"])
    augers = int(s["n_augers_p90_derived"])
    return [
        input_value(
            "s7_shaft",
            None,
            note="inputs: 73.0 mm shaft (5.51 mm wall), 2.0 m embedment, 25.4 mm IBC 2021 limit "
            "(ctlib.verification.s7_pile.model.REFERENCE_PILE, DEFLECTION_LIMIT_M)",
        ),
        reproduced(
            "s7_single_loose_free",
            s["h_loose_free_kn"],
            note="chosen submerged loose sand (D-20)",
        ),
        reproduced(
            "s7_single_md_fixed",
            s["h_md_fixed_kn"],
            note="chosen submerged medium-dense sand (D-20)",
        ),
        reproduced(
            "s7_group_eff",
            s["eta_g_frac"],
            note="mean row p-multiplier 0.8/0.4/0.3; the capacity-based nonlinear efficiency "
            f"is {s['eta_nl_min_frac']:.2f}–{s['eta_nl_max_frac']:.2f} (diagnostic)",
        ),
        reproduced(
            "s7_working_nominal",
            s["derived_loose_kn"],
            note="loose-sand end of the band; both ends from free-head capacities x 0.5 / 1.5 "
            "(D-20)",
            parts=[
                part(
                    "medium-dense end [kN]",
                    s["derived_md_kn"],
                    paper=ledger_value("s7_working_nominal", "paper_high"),
                    rel_tol=ledger_value("s7_working_nominal", "rel_tol"),
                ),
            ],
        ),
        input_value(
            "s7_sf",
            None,
            note="input: working safety factor 1.5 (ctlib.verification.s7_pile.model.WORKING_SAFETY_FACTOR)",
        ),
        reproduced(
            "s7_hetenyi",
            hetenyi,
            note="FD on linear springs vs Hetényi, free and fixed head (worst of the two); "
            "paper ≤ 0.03 %",
        ),
        reproduced(
            "s7_augers_p90",
            augers,
            note=f"ceil(1.15 x 3000 N / {1e3 * s['derived_loose_kn']:.0f} N)",
        ),
        reproduced(
            "s7_margin",
            s["margin_ratio"],
            note="9 installed augers / derived requirement",
        ),
    ]


def paper_numbers(summary: Mapping[str, float] | None = None) -> dict[str, float]:
    """The paper's numbers the chapter quotes (from the ledger) and ours against them.

    Keys: ``paper_*`` (the paper's values, units in the keys), ``dev_*_pct`` (our single-pile
    capacity over the paper's, minus one, in %), ``paper_fixed_working_kn`` (the working
    value the paper's fixed-head capacity would give, eta_g H / SF) and
    ``n_augers_p90_paper``.
    """
    s = _summary(summary)
    loose_free_kn = ledger_number("s7_single_loose_free")
    md_fixed_kn = ledger_number("s7_single_md_fixed")
    return {
        "paper_loose_free_kn": loose_free_kn,
        "paper_md_fixed_kn": md_fixed_kn,
        "dev_loose_pct": 100 * (s["h_loose_free_kn"] / loose_free_kn - 1),
        "dev_md_fixed_pct": 100 * (s["h_md_fixed_kn"] / md_fixed_kn - 1),
        "paper_fixed_working_kn": md_fixed_kn * s["eta_g_frac"] / s["sf_ratio"],
        "paper_nominal_lo_kn": ledger_number("s7_working_nominal", index=0),
        "paper_nominal_hi_kn": abs(ledger_number("s7_working_nominal", index=-1)),
        "paper_hetenyi_pct": ledger_number("s7_hetenyi"),
        "n_augers_p90_paper": ledger_number("s7_augers_p90"),
    }


def _paper_text(claim_id: str) -> str:
    """The ledger's value text in the chapter's typography (en dash, spaced signs, ×)."""
    text = str(ledger().loc[claim_id, "value"])
    for old, new in (("-", "–"), ("≤", "≤ "), ("≈", "≈ "), ("x", "×")):
        text = text.replace(old, new)
    return text


def comparison_frame(summary: Mapping[str, float] | None = None) -> pd.DataFrame:
    """The chapter's paper-versus-ours table: the ledger's value text beside our number."""
    s = _summary(summary)
    ours = [
        f"{s['h_loose_free_kn']:.2f}",
        f"{s['h_md_fixed_kn']:.2f}",
        f"{s['eta_g_frac']:.2f}",
        f"{s['derived_loose_kn']:.2f}–{s['derived_md_kn']:.2f}",
        f"{s['het_free_err_pct']:.4f}",
        f"{int(s['n_augers_p90_derived'])}",
        f"{s['margin_ratio']:.0f}×",
    ]
    return pd.DataFrame(
        {"paper": [_paper_text(c) for c in COMPARED], "ours": ours},
        index=pd.Index(list(COMPARED.values()), name="quantity"),
    )
