"""Audit of the reference-design chapter: parameter set, pass model, time budget, screening.

Owns the ledger rows ``ref_*``, ``pass_*``, ``time_*`` and three screening rows of
sec:pvwindbat.
"""

from __future__ import annotations

from ctlib import params, screening
from ctlib.audit import (
    ClaimCheck,
    input_value,
    ledger_number,
    reproduced,
)

PREFIXES = ("ref_", "pass_", "time_")
IDS = ("pvw_det_offgrid_tp", "pvw_energy_limited_area", "pvw_duty_limited_area")


def paper_values() -> dict[str, float]:
    """The paper's own values the reference-design chapter quotes, from the claims ledger.

    ``paper_reposition_kj`` (the repositioning work of one round, pass_FsW) [kJ] and the three
    off-grid throughputs the paper prints, ``paper_decares_per_day_table``
    (tab:variants-numbers), ``_text`` (sec:pvwindbat) and ``_figure`` (fig:f15) [dec/day].
    """
    return {
        "paper_reposition_kj": ledger_number("pass_FsW"),
        "paper_decares_per_day_table": ledger_number("var_base_throughput"),
        "paper_decares_per_day_text": ledger_number("pvw_det_offgrid_tp"),
        "paper_decares_per_day_figure": ledger_number("uq_mc_star", -1),
    }


def claim_checks() -> list[ClaimCheck]:
    """Our value of each claim owned by this chapter, from :func:`ctlib.screening.summary`."""
    s = screening.summary()
    op_time_ratio = params.reference().op_time_ratio
    return [
        input_value("ref_draft_load", s["draft_n"], note="input of the parameter set"),
        input_value(
            "ref_reposition_force",
            s["reposition_force_n"],
            note="input; the implied rolling coefficient is not used",
        ),
        input_value(
            "ref_eta_eff",
            s["eta_effective_frac"],
            note="energy-budget efficiency used literally (decision D-03)",
        ),
        reproduced(
            "pass_FdL",
            s["work_draft_kj"],
            note=f"share {s['share_draft_pct']:.1f} % (paper 72 %)",
            arithmetic=True,
        ),
        reproduced(
            "pass_FiL",
            s["work_transport_kj"],
            note=f"share {s['share_transport_pct']:.1f} % (paper 24 %)",
            arithmetic=True,
        ),
        reproduced(
            "pass_FsW",
            s["work_reposition_kj"],
            note="2200 N over a 2.0 m headland travel (decision D-04); "
            f"share {s['share_reposition_pct']:.1f} % (paper 4 %)",
            arithmetic=True,
        ),
        reproduced("pass_infield_share", s["share_infield_pct"], arithmetic=True),
        reproduced("pass_round_total", s["work_round_kj"], arithmetic=True),
        input_value("time_r_o", op_time_ratio, note="input of eq:time"),
        reproduced(
            "pvw_det_offgrid_tp",
            s["decares_per_day_offgrid"],
            note="the paper also prints 11.6 (tab:variants-numbers) and 11.5 (fig:f15); "
            "we report one number everywhere (decision D-21)",
        ),
        reproduced(
            "pvw_energy_limited_area",
            s["decares_per_day_energy"],
            note="screening energy-limited area, harvest 14.7 kWh/day over 889 Wh/dec "
            "(decision D-21)",
        ),
        reproduced(
            "pvw_duty_limited_area",
            s["decares_per_day_offgrid"],
            note="the duty-limited figure is the off-grid area (decision D-21)",
        ),
    ]
