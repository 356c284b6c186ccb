"""Audit of the architectural-variants chapter (paper sec:ml, tab:variants-numbers, tab:variants).

Owns the ledger rows ``var_*`` and the circular-pulley angle of tab:variants.
"""

from __future__ import annotations

import math

from ctlib import params, variants
from ctlib.audit import ClaimCheck, diverges, not_numeric, reproduced

PREFIXES = ("var_",)
IDS = ("risk_pulley_angle",)

#: Ledger tolerances of tab:variants-numbers by column (relative).
_TOL = {
    "throughput_dec_per_day": 0.03,
    "energy_wh_per_decare": 0.01,
    "capex_eur": 0.001,
    "simple_payback_months": 0.02,
    "surplus_w": 0.10,
}
_PAPER = {
    "base": {"row": "baseline", "values": (11.6, 889, 35870, 121.3, 249)},
    "plus": {"row": "plus", "values": (30.2, 467, 81784, 145.3, 884)},
    "uni": {"row": "unidirectional", "values": (11.5, 921, 35570, 124.6, 291)},
}
_SUFFIX = {
    "throughput_dec_per_day": "throughput",
    "energy_wh_per_decare": "energy",
    "capex_eur": "capex",
    "simple_payback_months": "payback",
    "surplus_w": "surplus",
}


def claim_checks() -> list[ClaimCheck]:
    """Our value of each claim owned by this chapter."""
    p = params.reference()
    table = variants.compare()
    checks = []
    for prefix, spec in _PAPER.items():
        row = table.loc[spec["row"]]
        for column, paper in zip(_TOL, spec["values"], strict=True):
            note = ""
            if column == "simple_payback_months":
                note = "12 capex (1 + 33 %) / fuel savings on the energy-limited area (D-05)"
            elif column == "surplus_w":
                note = "harvest power minus pulling draw at the implied speed, no idle (D-19)"
            elif prefix != "base":
                note = f"ratio to the baseline {row[f'{column}_ratio']:.3f}"
            checks.append(
                reproduced(
                    f"var_{prefix}_{_SUFFIX[column]}",
                    float(row[column]),
                    paper,
                    rel_tol=_TOL[column],
                    note=note,
                )
            )
    base = table.loc["baseline"]
    plus = table.loc["plus"]
    uni = table.loc["unidirectional"]
    checks += [
        not_numeric(
            "var_plus_params",
            f"inputs of variants.cabletract_plus: load split {variants.PLUS_LOAD_SPLIT}, setup "
            f"reduction {variants.PLUS_SETUP_REDUCTION}, width x{variants.PLUS_WIDTH_MULTIPLIER}, "
            f"capex multiplier {variants.PLUS_CAPEX_MULTIPLIER}",
        ),
        reproduced(
            "var_plus_capex_items",
            variants.plus_itemised_capex_eur(p),
            81784,
            rel_tol=0.001,
            note="itemised 4 Main Units + battery + PV + wind + install; the table uses "
            "round(2.28 x 35 870) = 81 784 (D-22)",
        ),
        reproduced(
            "var_plus_tension_relief",
            variants.PLUS_LOAD_SPLIT,
            1 / math.sqrt(2),
            rel_tol=0.001,
            note=f"load split 0.707 = 1/sqrt 2, i.e. a relief of "
            f"{variants.tension_relief_pct():.1f} %, which the paper rounds to 30 %",
        ),
        reproduced(
            "var_uni_energy_increase",
            100 * (uni["energy_wh_per_decare"] / base["energy_wh_per_decare"] - 1),
            3.6,
            abs_tol=0.3,
        ),
        reproduced(
            "var_uni_capex_saving",
            base["capex_eur"] - uni["capex_eur"],
            300,
            rel_tol=0.0,
        ),
        reproduced(
            "var_plus_delta_capex_replacement",
            variants.replacement_capex_delta_eur(plus["capex_eur"], p),
            46784,
            rel_tol=0.0,
        ),
        diverges(
            "var_base_simple_payback_alt",
            float(base["simple_payback_months"]),
            103.7,
            rel_tol=0.02,
            reason="D-05: the table's 121.3 months follows from a 33 % sales margin; 103.7 "
            "matches no consistent formula (it needs a 13.7 % margin)",
            expected=121.29,
        ),
        reproduced(
            "var_single_unit_area",
            float(base["throughput_dec_per_day"]) * p.op_days_per_year / 10.0,
            200,
            rel_tol=0.02,
            note="off-grid throughput over the operating days, in ha/yr",
        ),
        not_numeric(
            "risk_pulley_angle",
            f"input of the excluded circular-pulley variant (variants.PULLEY_MAX_ANGLE_DEG = "
            f"{variants.PULLEY_MAX_ANGLE_DEG:g} deg); the transform acts on setup time only",
        ),
    ]
    return checks
