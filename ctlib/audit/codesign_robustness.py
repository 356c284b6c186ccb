"""Audit of the co-design robustness chapter (verification study S4).

Owns the ledger rows ``s4_*`` (sec:v-s4) and the two degraded-scenario claims of
sec:codesign-sensitivity (``dis_conv_energy``, ``dis_degraded_npv``).
"""

from __future__ import annotations

from functools import cache

import numpy as np

from ctlib.audit import (
    ClaimCheck,
    input_value,
    reproduced,
)
from ctlib.physics import anchor, drafts
from ctlib.verification.s4_codesign import model as cr

PREFIXES = ("s4_",)
IDS = ("dis_conv_energy", "dis_degraded_npv")


@cache
def _sweep() -> cr.CodesignSweep:
    return cr.run_sweep([*cr.sweep_drafts_n(), 3000.0])


def claim_checks() -> list[ClaimCheck]:
    """Our value of each claim owned by this chapter."""
    s = _sweep()
    mark = s.at(float(cr.shortfall_draft_n(cr.SHORTFALL_FRACTION)))
    ref = s.at(s.draft_ref_n)
    end = s.at(s.draft_max_n)
    khand = s.augers[anchor.WORST_CASE]
    khand_3kn = s.at(3000.0)["augers_khand_2024"]
    npv_ratio = end["npv_offgrid_eur"] / ref["npv_offgrid_eur"]
    worst_npv = float(np.min(s.npv_grid_backed_eur))
    return [
        input_value(
            "s4_sweep_range",
            s.draft_max_n / 1e3,
            note=f"input: {s.draft_n.size} drafts from {s.draft_ref_n / 1e3:.2f} to "
            f"{s.draft_max_n / 1e3:.2f} kN as the section states (D-06; the library median "
            f"{drafts.conventional_median_p50_n()[0] / 1e3:.2f} kN is reported as an extra point)",
        ),
        reproduced(
            "s4_energy_at_060",
            mark["energy_wh_per_decare"],
            note="0.60x = 60 % of the claimed reduction delivered, D = 3180 N (D-06)",
        ),
        reproduced(
            "s4_throughput_at_060",
            mark["decares_per_day_offgrid"],
            note=f"from {ref['decares_per_day_offgrid']:.2f} dec/day at 1800 N",
        ),
        reproduced(
            "s4_npv_invariant",
            npv_ratio,
            note="off-grid NPV at 5.25 kN over NPV at 1.8 kN; the grid-backed variant is "
            f"{ref['npv_offgrid_eur'] - end['npv_grid_backed_eur']:.0f} EUR lower at 5.25 kN",
        ),
        reproduced(
            "s4_auger_trend",
            end["augers_khand_2024"],
            note=f"Khand count at 5.25 kN; {khand_3kn} at 3.0 kN (paper 9), "
            f"non-decreasing over the sweep: {bool(np.all(np.diff(khand) >= 0))}",
        ),
        reproduced(
            "dis_conv_energy",
            cr.energy_penalty_ratio(s),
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
