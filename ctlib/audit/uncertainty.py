"""Audit of the uncertainty chapter: the 20-parameter problem, the Monte Carlo and the Sobol study.

Owns the ledger rows ``uq_*`` (paper sec:uq, sec:mc, sec:sobol).
"""

from __future__ import annotations

import math

import pandas as pd

from ctlib import uncertainty
from ctlib.audit import (
    ClaimCheck,
    diverges,
    input_value,
    ledger_number,
    ledger_value,
    part,
    reproduced,
)

PREFIXES = ("uq_",)

#: The paper's five largest throughput contributors (sec:sobol).
PAPER_TOP_FIVE = ("solar_hours_h", "draft_n", "pv_area_m2", "strip_width_m", "pv_specific_w_m2")


def _bounds_text(name: str, scale: float = 1.0) -> str:
    t = uncertainty.problem("A").table.set_index("name")
    return f"[{t.loc[name, 'lower'] / scale:g}, {t.loc[name, 'upper'] / scale:g}]"


def claim_checks() -> list[ClaimCheck]:
    """Our value of each claim owned by this chapter."""
    s = uncertainty.summary()
    conv = {q: s[f"shift_{q.lower()}_pct"] for q in ("P10", "P50", "P90")}
    top5 = s["top5_params"].split(",")
    return [
        input_value(
            "uq_n_params",
            s["n_params"],
            note=f"problem B (six drivetrain components) also has {s['n_params_b']}",
        ),
        input_value("uq_mc_n", s["n_mc"], note="input"),
        reproduced(
            "uq_mc_convergence",
            max(abs(conv["P10"]), abs(conv["P90"])),
            note=f"largest P10/P90 shift [%] from n = 1000 to 2000 (P10 {conv['P10']:+.2f} %, "
            f"P90 {conv['P90']:+.2f} %)",
            parts=[
                part(
                    "P50 shift below 1 % [%]",
                    abs(conv["P50"]),
                    high=ledger_number("uq_mc_convergence"),
                )
            ],
        ),
        reproduced(
            "uq_mc_star",
            s["ref_tp_dec_per_day"],
            note="the star is the deterministic reference, 11.60 dec/day (decision D-21)",
        ),
        reproduced(
            "uq_mc_p50_at_ref",
            s["p50_at_ref_dec_per_day"],
            note="P50 line between the 1500-1800 N and 1800-2100 N bins read at 1800 N (D-49)",
        ),
        reproduced("uq_sobol_evals", s["n_sobol"], arithmetic=True),
        input_value(
            "uq_sobol_targets",
            s["n_sobol_targets"],
            note="throughput, energy per decare, simple payback, surplus power",
        ),
        diverges(
            "uq_sobol_max_ST",
            float(s["top_st"]),
            reason=f"spec §16.4 (SALib, seeded, problem A): the largest throughput ST is "
            f"{s['top_param']} at {s['top_st']:.3f}, within ±0.05 of 0.25 but above "
            "it, so 'no parameter exceeds it' fails",
            basis="spec_decision",
            parts=[
                part(
                    "no parameter exceeds 0.25 (largest ST)",
                    float(s["top_st"]),
                    high=ledger_value("uq_sobol_max_ST", "paper_high"),
                )
            ],
        ),
        reproduced(
            "uq_sobol_top5_band",
            float(s["top5_st_min"]),
            note="smallest ST of the top five; same five parameters as the paper's",
            parts=[
                part(
                    "upper end (largest of the top five)",
                    float(s["top5_st_max"]),
                    paper=ledger_value("uq_sobol_top5_band", "paper_high"),
                    abs_tol=ledger_value("uq_sobol_top5_band", "abs_tol"),
                ),
                part(
                    "the paper's top five parameters",
                    float(len(set(top5) & set(PAPER_TOP_FIVE))),
                    low=5.0,
                ),
            ],
        ),
        reproduced(
            "uq_sobol_top5_share",
            s["top5_share_pct"],
            note="sum of the top-five S1 over the sum of all S1",
        ),
        input_value(
            "uq_setup_range",
            None,
            note=f"input: setup_time_s sampled in {_bounds_text('setup_time_s')} s "
            "(data/uncertainty_problem_a.csv)",
        ),
        input_value(
            "uq_range_drivetrain",
            None,
            note=f"input: eta_effective sampled in {_bounds_text('eta_effective')} in problem A; "
            "problem B samples its six components instead (decision D-32)",
        ),
        input_value(
            "uq_range_draft", None, note=f"input: draft_n sampled in {_bounds_text('draft_n')} N"
        ),
        input_value(
            "uq_range_shape",
            None,
            note=f"input: shape_efficiency sampled in {_bounds_text('shape_efficiency')}",
        ),
        input_value(
            "uq_range_pv_batt",
            None,
            note=f"input: pv_area_m2 in {_bounds_text('pv_area_m2')} m2, battery in "
            f"{_bounds_text('battery_wh', 1000)} kWh",
        ),
    ]


def paper_values() -> dict[str, float | str]:
    """The paper's numbers the chapter quotes beside ours, read from the ledger.

    The convergence bounds ``paper_shift_p50_pct``/``paper_shift_outer_pct`` [%], the
    reference point as printed here and elsewhere ``paper_ref_tp_dec_per_day``/
    ``paper_ref_tp_other_dec_per_day``, the top-five share ``paper_top5_share_pct`` [%] and the
    evaluation count as text ``paper_sobol_evals``.
    """
    return {
        "paper_shift_p50_pct": ledger_number("uq_mc_convergence", 0),
        "paper_shift_outer_pct": ledger_number("uq_mc_convergence", 1),
        "paper_ref_tp_dec_per_day": ledger_number("uq_mc_star", 1),
        "paper_ref_tp_other_dec_per_day": ledger_number("var_base_throughput"),
        "paper_top5_share_pct": ledger_number("uq_sobol_top5_share"),
        "paper_sobol_evals": f"{ledger_number('uq_sobol_evals'):,.0f}".replace(",", " "),
    }


def comparison_table(s: dict) -> pd.DataFrame:
    """The chapter's "comparison with the paper" table.

    Built from the chapter's summary (:func:`ctlib.uncertainty.summary`): quantity, the
    paper's statement, ours.
    """
    shifts = (
        "–"
        if math.isnan(s["shift_p50_pct"])
        else f"{s['shift_p50_pct']:+.2f} % / {s['shift_p10_pct']:+.2f} %, "
        f"{s['shift_p90_pct']:+.2f} %"
    )
    rows = [
        ("MC sample size", "1000", f"{s['n_mc']}"),
        ("shift of P50 / P10, P90 at n = 2000", "< 1 % / < 3 %", shifts),
        ("reference point [dec/day]", "11.5", f"{s['ref_tp_dec_per_day']:.2f}"),
        ("MC P50 at 1800 N [dec/day]", "≈13.7", f"{s['p50_at_ref_dec_per_day']:.2f}"),
        ("Sobol evaluations", "10 752", f"{s['n_sobol']:,}".replace(",", " ")),
        ("largest throughput ST", "≈0.25", f"{s['top_st']:.3f} ({s['top_name']})"),
        ("ST of the top five", "0.13–0.25", f"{s['top5_st_min']:.3f}–{s['top5_st_max']:.3f}"),
        ("variance share of the top five", "≈80 %", f"{s['top5_share_pct']:.0f} %"),
    ]
    return pd.DataFrame(rows, columns=["quantity", "paper", "ours"]).set_index("quantity")
