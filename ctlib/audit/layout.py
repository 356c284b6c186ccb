"""Audit of the field-geometry chapter: corpus, shape efficiency by class, farm time budget.

Owns the ledger rows ``lay_*`` (paper sec:layout). The corpus is regenerated from the original
study's recipe (decision D-45), so the class statistics are compared at the ledger's
tolerances; the time budget uses the paper's accounting (D-12) and the chosen road layout of
the five-field farm (D-13).
"""

from __future__ import annotations

import pandas as pd

from ctlib import layout
from ctlib.audit import (
    ClaimCheck,
    input_value,
    ledger_number,
    ledger_value,
    part,
    reproduced,
)
from ctlib.layout import CLASS_SHORT_NAMES as _CLASS_SHORT
from ctlib.layout import SCREENING_DEFAULT_ETA

PREFIXES = ("lay_",)

#: tab:eta-class of the paper (read from the ledger): class -> (short, median, P10, P90).
PAPER_ETA = {
    cls: (short, *(ledger_value(f"lay_eta_{short}_{s}") for s in ("median", "p10", "p90")))
    for cls, short in _CLASS_SHORT.items()
}
__all__ = [
    "PAPER_ETA",
    "SCREENING_DEFAULT_ETA",
    "claim_checks",
    "eta_class_table",
    "paper_numbers",
]


def paper_numbers() -> dict[str, float]:
    """The paper's values the chapter quotes beside ours, read from the ledger (units in keys)."""
    return {
        "paper_median_eta_frac": ledger_number("lay_eta_corpus_median"),
        "paper_fixed_loss_lo_pts": abs(ledger_number("lay_fixed_orientation_loss")),
        "paper_fixed_loss_hi_pts": abs(ledger_number("lay_fixed_orientation_loss", index=1)),
        "paper_tp_loss_pct": ledger_number("lay_eta_gap", index=1),
        "paper_op_h": ledger_number("lay_tb_operating"),
        "paper_setup_h": ledger_number("lay_tb_setup"),
        "paper_travel_h": ledger_number("lay_tb_travel"),
    }


def eta_class_table(params: object = None) -> pd.DataFrame:
    """:func:`ctlib.layout.eta_class_table` with the paper's median / P10 / P90 beside ours."""
    table = layout.eta_class_table(params)  # type: ignore[arg-type]
    paper = ["{:.3f} / {:.3f} / {:.3f}".format(*PAPER_ETA[c][1:]) for c in table.index]
    table.insert(4, "paper median / P10 / P90", paper)
    return table


def claim_checks() -> list[ClaimCheck]:
    """Our value of each claim owned by this chapter."""
    s = layout.summary()
    checks = [
        reproduced(
            "lay_corpus_n",
            s["nominal_ha"],
            note=f"total of the nominal ring areas [ha]; after repairing five fields the valid "
            f"area is {s['valid_ha']:.2f} ha (D-45)",
            parts=[
                part("fields", s["n_fields"], paper=ledger_number("lay_corpus_n"), abs_tol=0),
                part(
                    "mean size [ha]",
                    s["mean_ha"],
                    paper=ledger_number("lay_corpus_n", 2),
                    rel_tol=ledger_value("lay_corpus_n", "rel_tol"),
                ),
            ],
        ),
        input_value(
            "lay_corpus_classes",
            None,
            note="the class counts are the corpus recipe's (data.md §10); the bundled corpus "
            "is counted against them",
            parts=[
                part(
                    cls,
                    float(s[f"n_{_CLASS_SHORT[cls]}_fields"]),
                    paper=ledger_number("lay_corpus_classes", i),
                    abs_tol=0,
                )
                for i, cls in enumerate(
                    ("rectangle", "L_shape", "irregular_convex", "irregular_concave", "real_shape")
                )
            ],
        ),
        input_value("lay_orientations", s["n_angles"], note="input"),
    ]
    for short in _CLASS_SHORT.values():
        for stat in ("median", "p10", "p90"):
            checks.append(reproduced(f"lay_eta_{short}_{stat}", s[f"{stat}_{short}_eta_frac"]))
    losses = {
        c: s[f"loss_{_CLASS_SHORT[c]}_pts"]
        for c in ("irregular_convex", "irregular_concave", "real_shape")
    }
    tp_default, tp_median = s["tp_default_dec_per_day"], s["tp_median_dec_per_day"]
    checks += [
        reproduced(
            "lay_eta_corpus_median",
            s["median_eta_frac"],
            note="medians at L = 30/75/100 m are shown in the chapter",
        ),
        reproduced(
            "lay_eta_gap",
            s["eta_gap_frac"],
            note=f"screening throughput {tp_default:.2f} dec/day at 0.85 vs {tp_median:.2f} at "
            f"the corpus median: {100 * (tp_median / tp_default - 1):.1f} %, "
            f"{tp_median - tp_default:.2f} dec/day (paper ≈10 %, ≈1 dec/day; D-54)",
        ),
        reproduced(
            "lay_L_penalty",
            s["rect_L_penalty_pts"],
        ),
        reproduced(
            "lay_concave_vs_convex",
            s["convex_concave_pts"],
        ),
        reproduced(
            "lay_fixed_orientation_loss",
            s["fixed_loss_mean_pts"],
            note="mean over the irregular classes against the middle of the paper's 5-10; "
            + ", ".join(f"{c} {v:.1f}" for c, v in losses.items()),
            parts=[
                part(
                    "lower end (smallest class loss) [pts]",
                    min(losses.values()),
                    paper=ledger_value("lay_fixed_orientation_loss", "paper_low"),
                    abs_tol=ledger_value("lay_fixed_orientation_loss", "abs_tol"),
                ),
                part(
                    "upper end (largest class loss) [pts]",
                    max(losses.values()),
                    paper=ledger_value("lay_fixed_orientation_loss", "paper_high"),
                    abs_tol=ledger_value("lay_fixed_orientation_loss", "abs_tol"),
                ),
            ],
        ),
        reproduced(
            "lay_tb_operating",
            s["op_h"],
            note="paper accounting: 2.0 m swath at 3 km/h (D-12); per round "
            f"{s['round_op_h']:.1f} h",
        ),
        reproduced(
            "lay_tb_setup",
            s["setup_h"],
            note="0.5 h per field + 3 min per Anchor placement (D-12); per round at 60 s "
            f"{s['round_setup_h']:.1f} h",
        ),
        reproduced(
            "lay_tb_travel",
            s["travel_h"],
            note="1320 m chosen road tour at 6 km/h (D-13); the farm layout is not in the paper",
        ),
        reproduced(
            "lay_tb_ratios",
            s["op_to_setup_ratio"],
            note=f"operating/travel {s['op_to_travel_ratio']:.0f}× (paper > 150×)",
        ),
        reproduced(
            "lay_tb_setup_share",
            s["setup_share_pct"],
            note=f"per-round accounting {s['round_setup_share_pct']:.1f} %",
        ),
        reproduced(
            "lay_zero_setup_gain",
            s["zero_setup_gain_pct"],
            note="same farm in the time freed by a zero setup time (paper accounting)",
        ),
    ]
    return checks
