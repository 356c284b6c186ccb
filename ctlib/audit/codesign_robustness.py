"""Audit of the co-design robustness chapter (verification study S4).

Owns the ledger rows ``s4_*`` (sec:v-s4) and the two degraded-scenario claims of
sec:codesign-sensitivity (``dis_conv_energy``, ``dis_degraded_npv``). A pure consumer: our
numbers are the keys of :meth:`ctlib.verification.s4_codesign.study.Result.summary`, the paper's
are read from the ledger.
"""

from __future__ import annotations

from collections.abc import Mapping

import numpy as np
import pandas as pd

from ctlib.audit import (
    ClaimCheck,
    input_value,
    ledger_number,
    reproduced,
)
from ctlib.verification import s4_codesign

PREFIXES = ("s4_",)
IDS = ("dis_conv_energy", "dis_degraded_npv")


def _summary(summary: Mapping[str, float] | None) -> Mapping[str, float]:
    return s4_codesign.run().summary() if summary is None else summary


def claim_checks(summary: Mapping[str, float] | None = None) -> list[ClaimCheck]:
    """Our value of each claim owned by this chapter.

    Parameters
    ----------
    summary : mapping, optional
        :meth:`ctlib.verification.s4_codesign.study.Result.summary` at the reference design
        (default: a fresh ``s4_codesign.run()``).
    """
    s = _summary(summary)
    worst_npv = s["npv_grid_min_eur"]
    return [
        input_value(
            "s4_sweep_range",
            s["draft_max_kn"],
            note=f"input: {s['n_drafts']} drafts from {s['draft_ref_kn']:.2f} to "
            f"{s['draft_max_kn']:.2f} kN as the section states (D-06; the library median "
            f"{s['conv_median_kn']:.2f} kN is reported as an extra point)",
        ),
        reproduced(
            "s4_energy_at_060",
            s["e_mark_wh_per_decare"],
            note="0.60x = 60 % of the claimed reduction delivered, D = 3180 N (D-06)",
        ),
        reproduced(
            "s4_throughput_at_060",
            s["t_mark_decares_per_day"],
            note=f"from {s['t_ref_decares_per_day']:.2f} dec/day at 1800 N",
        ),
        reproduced(
            "s4_npv_invariant",
            s["npv_end_over_ref_ratio"],
            note="off-grid NPV at 5.25 kN over NPV at 1.8 kN; the grid-backed variant is "
            f"{s['npv_off_eur'] - s['npv_grid_end_eur']:.0f} EUR lower at 5.25 kN",
        ),
        reproduced(
            "s4_auger_trend",
            s["n_khand_end"],
            note=f"Khand count at 5.25 kN; {s['n_khand_3kn']} at 3.0 kN (paper 9), "
            f"non-decreasing over the sweep: {bool(s['khand_non_decreasing'])}",
        ),
        reproduced(
            "dis_conv_energy",
            s["e_ratio_end"],
            note="energy per decare at 5.25 kN over 1.8 kN (D-46: the book quotes the "
            "computed factor)",
        ),
        reproduced(
            "dis_degraded_npv",
            float(np.sign(worst_npv)),
            note=f"sign of the lowest replacement-frame NPV over the sweep, {worst_npv:.0f} "
            "EUR (grid-backed variant at 5.25 kN, 25 ha/yr)",
        ),
    ]


def paper_numbers() -> dict[str, float]:
    """The paper's numbers the chapter quotes, from the ledger (units in the keys).

    ``paper_e_mark_wh_per_decare`` and ``paper_t_mark_decares_per_day`` at the 0.60x point,
    the Khand/Magnum auger counts of the conventional plough ``n_*_paper`` and the rounded
    energy factor without co-design ``paper_e_factor_ratio``.
    """
    return {
        "paper_e_mark_wh_per_decare": ledger_number("s4_energy_at_060"),
        "paper_t_mark_decares_per_day": ledger_number("s4_throughput_at_060"),
        "n_khand_lo_paper": ledger_number("dis_conv_khand", index=0),
        # "41-45": the dash is a range, not a sign
        "n_khand_hi_paper": abs(ledger_number("dis_conv_khand", index=1)),
        "n_magnum_paper": ledger_number("dis_conv_khand", index=2),
        "paper_e_factor_ratio": ledger_number("dis_conv_energy"),
    }


def claim_frame(summary: Mapping[str, float] | None = None) -> pd.DataFrame:
    """The chapter's comparison table: claim id, paper value, ours and status per check."""
    checks = claim_checks(summary)
    return pd.DataFrame(
        {
            "claim": [c.claim_id for c in checks],
            "paper": [c.paper for c in checks],
            "ours": [c.ours for c in checks],
            "status": [c.status for c in checks],
        }
    ).set_index("claim")
