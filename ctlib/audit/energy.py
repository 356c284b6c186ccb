"""Audit of the energy chapter: sites, synthesiser, PV/wind/battery and the phase-3 findings.

Owns the ledger rows ``p3_*``, the six synthesised-GHI rows ``site_*_synth_ghi`` and the
hourly-model rows of sec:pvwindbat (``site_alpha_fit`` belongs to the envelope chapter and
the three screening ``pvw_`` rows to the reference chapter, so ids are listed explicitly).
"""

from __future__ import annotations

import pandas as pd

from ctlib import params
from ctlib.audit import (
    ClaimCheck,
    diverges,
    input_value,
    ledger,
    ledger_value,
    part,
    reproduced,
)
from ctlib.energy import chapter, sites

PREFIXES = ("p3_",)
SHORT = {
    "Konya_TR": "konya",
    "Palencia_ES": "palencia",
    "Beauce_FR": "beauce",
    "DesMoines_US": "desmoines",
    "Ludhiana_IN": "ludhiana",
    "SaoPaulo_BR": "saopaulo",
}
IDS = (
    *(f"site_{s}_synth_ghi" for s in SHORT.values()),
    "pvw_vawt_rated_speed",
    "pvw_flat_specific",
    "pvw_daily_energy",
)
#: tab:phase3-pcts of the paper: site -> (P10, P50, P90) [dec/day].
PAPER_PCTS = {
    sid: tuple(ledger_value(f"p3_{short}_{q}") for q in ("p10", "p50", "p90"))
    for sid, short in SHORT.items()
}
#: Area of one extra PV module for the "one extra panel module" readout. [m²]
MODULE_AREA_M2 = chapter.EXTRA_MODULE_AREA_M2


def paper_values() -> dict[str, float]:
    """The paper's numbers the chapter quotes beside ours (from the ledger).

    Returns
    -------
    dict
        ``paper_min_palencia_h``, ``paper_min_beauce_h`` (the sweep's fewest grid hours),
        ``paper_star_saopaulo_h``, ``paper_star_konya_h`` (at the reference hardware) [h] and
        ``paper_alpha_ratio`` (the harvest coefficient α) [-].
    """
    return {
        "paper_min_palencia_h": ledger_value("p3_palencia_min_grid"),
        "paper_min_beauce_h": ledger_value("p3_beauce_min_grid"),
        "paper_star_saopaulo_h": ledger_value("p3_saopaulo_grid"),
        "paper_star_konya_h": ledger_value("p3_konya_grid"),
        "paper_alpha_ratio": float(ledger().loc["site_alpha_fit", "value"]),
    }


def percentiles_table(r: chapter.EnergyRun) -> pd.DataFrame:
    """P10/P50/P90 decares a day of each site beside the paper's tab:phase3-pcts (text)."""
    frame = pd.DataFrame(
        {
            "P10": [f"{r.pcts[s][0]:.1f}" for s in r.ids],
            "P50": [f"{r.pcts[s][1]:.1f}" for s in r.ids],
            "P90": [f"{r.pcts[s][2]:.1f}" for s in r.ids],
            "paper P10/P50/P90": ["{:.1f} / {:.1f} / {:.1f}".format(*PAPER_PCTS[s]) for s in r.ids],
        },
        index=r.rows.rename("site [decares/day]"),
    )
    return frame


def claim_checks() -> list[ClaimCheck]:
    """Our value of each claim owned by this chapter."""
    v = chapter.summary()
    checks: list[ClaimCheck] = []
    for sid, short in SHORT.items():
        published = sites.load_site(sid).published_ghi_kwh_m2
        cid = f"site_{short}_synth_ghi"
        if sid == "Ludhiana_IN":
            checks.append(
                reproduced(
                    cid,
                    v[f"ghi_{sid}_kwh_m2"],
                    note="the claim is −10 % ± 3 pp of the published 1894, i.e. 0.90 × 1894",
                )
            )
        else:
            checks.append(
                reproduced(cid, v[f"ghi_{sid}_kwh_m2"], note=f"published {published:g} kWh/m²/yr")
            )
    checks.append(reproduced("pvw_vawt_rated_speed", v["rated_speed_m_s"]))
    p = params.reference()
    checks.append(
        input_value(
            "pvw_flat_specific",
            p.pv_specific_w_m2,
            note=f"inputs of the screening model ({p.pv_specific_w_m2:g} W/m² PV, "
            f"{p.wind_power_w:g} W wind, data/reference_params.csv); the hourly model does not "
            "use them",
        )
    )
    checks.append(
        reproduced(
            "pvw_daily_energy",
            v["daily_load_active_kwh"],
            note="2 kW × 6 h; with the 50 W idle draw the day totals 12.9 kWh",
            arithmetic=True,
        )
    )
    for sid, short in SHORT.items():
        for q in ("p10", "p50", "p90"):
            checks.append(reproduced(f"p3_{short}_{q}", v[f"{q}_{sid}_decares_per_day"]))
    checks.append(
        reproduced(
            "p3_bestweek_zero_grid",
            v["week_grid_total_h"],
            note="grid hours summed over the six brightest weeks; SoC stays in 10–95 %",
        )
    )
    d15 = (
        "D-15: the every-day 12.9 kWh duty exceeds the mean 15 m² harvest, so the paper's "
        "own model gives ≈900–1100 grid h/yr at the reference hardware"
    )
    checks.append(
        diverges(
            "p3_saopaulo_grid",
            v["star_saopaulo_h"],
            reason=d15 + " (São Paulo 919 h, not < 100)",
            basis="paper_inconsistent",
            expected=919,
        )
    )
    checks.append(
        diverges(
            "p3_konya_grid",
            v["star_konya_h"],
            reason=d15 + " (Konya 1052 h, not ≈ 400)",
            basis="paper_inconsistent",
            expected=1052,
        )
    )
    checks.append(reproduced("p3_palencia_min_grid", v["min_palencia_h"]))
    checks.append(reproduced("p3_beauce_min_grid", v["min_beauce_h"]))
    checks.append(
        reproduced(
            "p3_beauce_never_offgrid",
            v["n_beauce_cells_below_100h"],
            note="number of swept (area, battery) cells with < 100 grid h/yr at Beauce",
        )
    )
    checks.append(
        diverges(
            "p3_fix_konya",
            v["konya_plus_h"],
            reason=f"D-15, D-26: one extra {MODULE_AREA_M2:g} m² module takes Konya from "
            f"{v['star_konya_h']} to {v['konya_plus_h']} grid h/yr, not off-grid; the "
            f"sweep's fewest is {v['min_konya_h']} h",
            basis="spec_decision",
            parts=[
                part(
                    "Konya off-grid with one more module (grid h/yr below the off-grid bound)",
                    v["konya_plus_h"],
                    high=ledger_value("p3_fix_konya", "paper_high"),
                )
            ],
        )
    )
    return checks
