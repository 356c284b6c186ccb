"""Audit of the uncertainty chapter: the 20-parameter problem, the Monte Carlo and the Sobol study.

Owns the ledger rows ``uq_*`` (paper sec:uq, sec:mc, sec:sobol).
"""

from __future__ import annotations

from functools import cache

import numpy as np

from ctlib import params, screening, uncertainty
from ctlib.audit import ClaimCheck, not_numeric, reproduced

PREFIXES = ("uq_",)

#: The paper's five largest throughput contributors (sec:sobol).
PAPER_TOP_FIVE = ("solar_hours_h", "draft_n", "pv_area_m2", "strip_width_m", "pv_specific_w_m2")


@cache
def _runs() -> dict:
    """The chapter's heavy runs, once per process (about 2 s)."""
    mc = uncertainty.monte_carlo()
    conv = uncertainty.convergence()
    sobol = uncertainty.sobol_analysis()
    env = mc.envelope()
    ref = screening.evaluate(params.reference())
    return {"mc": mc, "conv": conv, "sobol": sobol, "env": env, "ref": ref}


def p50_at_reference_draft() -> float:
    """MC P50 line of fig:f15 read at the reference draft (between the two bin centres). [dec/day]"""
    env = _runs()["env"]
    return float(np.interp(params.reference().draft_n, env["center"], env["p50"]))


def _bounds_text(name: str, scale: float = 1.0) -> str:
    t = uncertainty.problem("A").table.set_index("name")
    return f"[{t.loc[name, 'lower'] / scale:g}, {t.loc[name, 'upper'] / scale:g}]"


def claim_checks() -> list[ClaimCheck]:
    """Our value of each claim owned by this chapter."""
    runs = _runs()
    conv = runs["conv"]["shift_pct"]
    sobol = runs["sobol"]
    ranked = sobol.ranked("throughput")
    top5 = ranked.iloc[:5]
    prob_a = uncertainty.problem("A")
    return [
        reproduced(
            "uq_n_params",
            prob_a.num_vars,
            20,
            rel_tol=0.0,
            note=f"problem B (six drivetrain components) also has {uncertainty.problem('B').num_vars}",
        ),
        reproduced("uq_mc_n", runs["mc"].n, 1000, rel_tol=0.0),
        reproduced(
            "uq_mc_convergence",
            max(abs(conv["P10"]), abs(conv["P90"])),
            0.0,
            abs_tol=3.0,
            note=f"largest P10/P90 shift [%] from n = 1000 to 2000 (P10 {conv['P10']:+.2f} %, "
            f"P90 {conv['P90']:+.2f} %); P50 shifts {conv['P50']:+.2f} % (< 1 %, asserted in tests)",
        ),
        reproduced(
            "uq_mc_star",
            float(runs["ref"].decares_per_day),
            11.5,
            rel_tol=0.03,
            note="the star is the deterministic reference, 11.60 dec/day (decision D-21)",
        ),
        reproduced(
            "uq_mc_p50_at_ref",
            p50_at_reference_draft(),
            13.7,
            rel_tol=0.05,
            note="P50 line between the 1500-1800 N and 1800-2100 N bins read at 1800 N (D-49)",
        ),
        reproduced("uq_sobol_evals", sobol.n_evaluations, 10752, rel_tol=0.0),
        reproduced(
            "uq_sobol_targets",
            len(sobol.indices),
            4,
            rel_tol=0.0,
            note="throughput, energy per decare, simple payback, surplus power",
        ),
        reproduced(
            "uq_sobol_max_ST",
            float(ranked["ST"].iloc[0]),
            0.25,
            abs_tol=0.05,
            note=f"largest throughput ST is {ranked.index[0]} (problem A, lumped drivetrain)",
        ),
        reproduced(
            "uq_sobol_top5_band",
            float(top5["ST"].min()),
            0.13,
            abs_tol=0.05,
            note=f"smallest ST of the top five, {top5['ST'].min():.3f}; the largest "
            f"{top5['ST'].max():.3f} is checked by uq_sobol_max_ST; same five parameters as "
            "the paper's (asserted in tests)",
        ),
        reproduced(
            "uq_sobol_top5_share",
            100 * sobol.top_share("throughput", 5),
            80,
            abs_tol=10,
            note="sum of the top-five S1 over the sum of all S1",
        ),
        not_numeric(
            "uq_setup_range",
            f"input: setup_time_s sampled in {_bounds_text('setup_time_s')} s "
            "(data/uncertainty_problem_a.csv)",
        ),
        not_numeric(
            "uq_range_drivetrain",
            f"input: eta_effective sampled in {_bounds_text('eta_effective')} in problem A; "
            "problem B samples its six components instead (decision D-32)",
        ),
        not_numeric("uq_range_draft", f"input: draft_n sampled in {_bounds_text('draft_n')} N"),
        not_numeric(
            "uq_range_shape",
            f"input: shape_efficiency sampled in {_bounds_text('shape_efficiency')}",
        ),
        not_numeric(
            "uq_range_pv_batt",
            f"input: pv_area_m2 in {_bounds_text('pv_area_m2')} m2, battery in "
            f"{_bounds_text('battery_wh', 1000)} kWh",
        ),
    ]
