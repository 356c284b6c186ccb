"""Audit of the architectural-variants chapter (paper sec:ml, tab:variants-numbers, tab:variants).

Owns the ledger rows ``var_*`` and the circular-pulley angle of tab:variants.
"""

from __future__ import annotations

import math

import pandas as pd

from ctlib import params, variants
from ctlib.audit import (
    ClaimCheck,
    diverges,
    input_value,
    ledger_number,
    reproduced,
)

PREFIXES = ("var_",)
IDS = ("risk_pulley_angle",)

#: Ledger prefix of tab:variants-numbers -> row of variants.compare().
_ROWS = {"base": "baseline", "plus": "plus", "uni": "unidirectional"}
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
    for prefix, row_name in _ROWS.items():
        row = table.loc[row_name]
        for column in _SUFFIX:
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
                    note=note,
                )
            )
    s = variants.summary(p)
    checks += [
        input_value(
            "var_plus_params",
            None,
            note=f"inputs of variants.cabletract_plus: load split {variants.PLUS_LOAD_SPLIT}, setup "
            f"reduction {variants.PLUS_SETUP_REDUCTION}, width x{variants.PLUS_WIDTH_MULTIPLIER}, "
            f"capex multiplier {variants.PLUS_CAPEX_MULTIPLIER}",
        ),
        reproduced(
            "var_plus_capex_items",
            s["plus_capex_items_eur"],
            note="itemised 4 Main Units + battery + PV + wind + install; the table uses "
            "round(2.28 x 35 870) = 81 784 (D-22)",
        ),
        diverges(
            "var_plus_tension_relief",
            variants.tension_relief_pct(),
            reason=f"the paper's own 1/√2 load split gives a relief of "
            f"{variants.tension_relief_pct():.1f} %, which it prints as 30 % at an exact tolerance",
            basis="paper_inconsistent",
            expected=100 * (1 - 1 / math.sqrt(2)),
        ),
        reproduced(
            "var_uni_energy_increase",
            s["uni_energy_pct"],
        ),
        reproduced(
            "var_uni_capex_saving",
            s["uni_capex_saving_eur"],
        ),
        reproduced(
            "var_plus_delta_capex_replacement",
            s["plus_delta_capex_eur"],
            arithmetic=True,
        ),
        diverges(
            "var_base_simple_payback_alt",
            float(s["base_payback_months"]),
            reason="D-05: the table's 121.3 months follows from a 33 % sales margin; 103.7 "
            "matches no consistent formula (it needs a 13.7 % margin)",
            basis="paper_inconsistent",
            expected=121.29,
        ),
        reproduced(
            "var_single_unit_area",
            s["single_unit_area_ha_per_yr"],
            note="off-grid throughput over the operating days, in ha/yr",
        ),
        input_value(
            "risk_pulley_angle",
            None,
            note=f"input of the excluded circular-pulley variant (variants.PULLEY_MAX_ANGLE_DEG = "
            f"{variants.PULLEY_MAX_ANGLE_DEG:g} deg); the transform acts on setup time only",
        ),
    ]
    return checks


def paper_values() -> dict[str, float]:
    """The paper's numbers the chapter quotes beside ours, read from the ledger.

    ``paper_plus_tp_ratio`` (CableTract+ throughput over the baseline's) [-], the two baseline
    paybacks ``paper_payback_alt_months`` (reconciliation paragraph) and
    ``paper_base_payback_months`` (table) [months], ``paper_plus_energy_wh_per_decare``.
    """
    return {
        "paper_plus_tp_ratio": ledger_number("var_plus_throughput", 1),
        "paper_payback_alt_months": ledger_number("var_base_simple_payback_alt"),
        "paper_base_payback_months": ledger_number("var_base_payback"),
        "paper_plus_energy_wh_per_decare": ledger_number("var_plus_energy"),
    }


def comparison_table(p: params.ReferenceParams | None = None) -> pd.DataFrame:
    """tab:variants-numbers as the paper prints it beside ours, one row per measure.

    Each cell is text: baseline / CableTract+ / unidirectional.
    """
    table = variants.compare(p=p)
    return pd.DataFrame(
        {
            "paper": [
                "11.6 / 30.2 / 11.5",
                "889 / 467 / 921",
                "35 870 / 81 784 / 35 570",
                "121.3 / 145.3 / 124.6",
                "249 / 884 / 291",
            ],
            "ours": [
                " / ".join(f"{v:.2f}" for v in table["throughput_dec_per_day"]),
                " / ".join(f"{v:.1f}" for v in table["energy_wh_per_decare"]),
                " / ".join(f"{v:,.0f}" for v in table["capex_eur"]),
                " / ".join(f"{v:.2f}" for v in table["simple_payback_months"]),
                " / ".join(f"{v:.1f}" for v in table["surplus_w"]),
            ],
        },
        index=pd.Index(
            [
                "throughput [dec/day]",
                "energy [Wh/dec]",
                "capex [EUR]",
                "simple payback [months]",
                "surplus [W]",
            ],
            name="baseline / CableTract+ / unidirectional",
        ),
    )
