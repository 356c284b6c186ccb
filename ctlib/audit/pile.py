"""Audit of the anchor p–y chapter (S7): single-pile capacities, group, working nominal.

Owns the ledger rows ``s7_*`` (paper sec:v-s7). Values come from :mod:`ctlib.verification.s7_pile.model`.
"""

from __future__ import annotations

from ctlib.audit import (
    ClaimCheck,
    input_value,
    ledger_value,
    part,
    reproduced,
)
from ctlib.physics.anchor import ANCHOR_AUGERS
from ctlib.physics.motor import REFERENCE_P90_DRAFT_N
from ctlib.verification.s7_pile import model as pile

PREFIXES = ("s7_",)


def claim_checks() -> list[ClaimCheck]:
    """Our value of each claim owned by this chapter."""
    table = pile.capacity_table()
    loose_free = float(table.loc[("loose", "free"), "single_n"])
    md_fixed = float(table.loc[("medium_dense", "fixed"), "single_n"])
    nominal_loose = pile.derived_auger_capacity_n("loose")
    nominal_md = pile.derived_auger_capacity_n("medium_dense")
    hetenyi = max(pile.hetenyi_check(fixed_head=f)["error_pct"] for f in (False, True))
    augers = int(pile.auger_counts(REFERENCE_P90_DRAFT_N)["derived"])
    return [
        input_value(
            "s7_shaft",
            None,
            note="inputs: 73.0 mm shaft (5.51 mm wall), 2.0 m embedment, 25.4 mm IBC 2021 limit "
            "(ctlib.verification.s7_pile.model.REFERENCE_PILE, DEFLECTION_LIMIT_M)",
        ),
        reproduced(
            "s7_single_loose_free",
            loose_free / 1e3,
            note="chosen submerged loose sand (D-20)",
        ),
        reproduced(
            "s7_single_md_fixed",
            md_fixed / 1e3,
            note="chosen submerged medium-dense sand (D-20)",
        ),
        reproduced(
            "s7_group_eff",
            pile.group_efficiency(),
            note="mean row p-multiplier 0.8/0.4/0.3; the capacity-based nonlinear efficiency "
            f"is {float(table['nonlinear_efficiency'].min()):.2f}"
            f"–{float(table['nonlinear_efficiency'].max()):.2f} (diagnostic)",
        ),
        reproduced(
            "s7_working_nominal",
            nominal_loose / 1e3,
            note="loose-sand end of the band; both ends from free-head capacities x 0.5 / 1.5 "
            "(D-20)",
            parts=[
                part(
                    "medium-dense end [kN]",
                    nominal_md / 1e3,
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
            note=f"ceil(1.15 x 3000 N / {nominal_loose:.0f} N)",
        ),
        reproduced(
            "s7_margin",
            ANCHOR_AUGERS / augers,
            note="9 installed augers / derived requirement",
        ),
    ]
