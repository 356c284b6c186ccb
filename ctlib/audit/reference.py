"""Audit of the reference-design chapter: parameter set, pass model, time budget, screening.

Owns the ledger rows ``ref_*``, ``pass_*``, ``time_*`` and three screening rows of
sec:pvwindbat.
"""

from __future__ import annotations

from ctlib import params, screening
from ctlib.audit import ClaimCheck, reproduced

PREFIXES = ("ref_", "pass_", "time_")
IDS = ("pvw_det_offgrid_tp", "pvw_energy_limited_area", "pvw_duty_limited_area")


def claim_checks() -> list[ClaimCheck]:
    """Our value of each claim owned by this chapter."""
    p = params.reference()
    r = screening.evaluate(p)
    split = screening.work_split(p)
    total = float(split["total_j"])
    infield_pct = 100 * (float(split["draft_j"]) + float(split["transport_j"])) / total
    return [
        reproduced(
            "ref_draft_load", p.draft_n, 1800, rel_tol=0.0, note="input of the parameter set"
        ),
        reproduced(
            "ref_reposition_force",
            p.reposition_force_n,
            2200,
            rel_tol=0.0,
            note="input; the implied rolling coefficient is not used",
        ),
        reproduced(
            "ref_eta_eff",
            p.eta_effective,
            0.518,
            abs_tol=0.002,
            note="energy-budget efficiency used literally (decision D-03)",
        ),
        reproduced(
            "pass_FdL",
            float(split["draft_j"]) / 1e3,
            90,
            rel_tol=0.005,
            note=f"share {100 * float(split['draft_j']) / total:.1f} % (paper 72 %)",
        ),
        reproduced(
            "pass_FiL",
            float(split["transport_j"]) / 1e3,
            30,
            rel_tol=0.005,
            note=f"share {100 * float(split['transport_j']) / total:.1f} % (paper 24 %)",
        ),
        reproduced(
            "pass_FsW",
            float(split["reposition_j"]) / 1e3,
            4.4,
            rel_tol=0.01,
            note="2200 N over a 2.0 m headland travel (decision D-04); "
            f"share {100 * float(split['reposition_j']) / total:.1f} % (paper 4 %)",
        ),
        reproduced("pass_infield_share", infield_pct, 96, abs_tol=1.0),
        reproduced("pass_round_total", total / 1e3, 124.4, rel_tol=0.005),
        reproduced("time_r_o", p.op_time_ratio, 0.8, rel_tol=0.0, note="input of eq:time"),
        reproduced(
            "pvw_det_offgrid_tp",
            float(r.decares_per_day_offgrid),
            11.8,
            rel_tol=0.03,
            note="the paper also prints 11.6 (tab:variants-numbers) and 11.5 (fig:f15); "
            "we report one number everywhere (decision D-21)",
        ),
        reproduced(
            "pvw_energy_limited_area",
            float(r.decares_per_day_energy),
            16,
            rel_tol=0.15,
            note="screening energy-limited area, harvest 14.7 kWh/day over 889 Wh/dec "
            "(decision D-21)",
        ),
        reproduced(
            "pvw_duty_limited_area",
            float(r.decares_per_day_offgrid),
            12,
            rel_tol=0.10,
            note="the duty-limited figure is the off-grid area (decision D-21)",
        ),
    ]
