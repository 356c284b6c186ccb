"""Audit of the cable safety and durability chapter (S2, paper sec:v-s2).

Owns the ledger rows ``s2_*``. A pure consumer: our values are the keys of
``ctlib.verification.s2_cable.run().summary()`` (the numbers the chapter glues), the paper's
come from the ledger.
"""

from __future__ import annotations

import numpy as np
import pandas as pd

from ctlib.audit import (
    ClaimCheck,
    diverges,
    input_value,
    ledger_number,
    ledger_value,
    not_checkable,
    part,
    reproduced,
)
from ctlib.formatting import number_text
from ctlib.verification import s2_cable

PREFIXES = ("s2_",)


def paper_values(result: s2_cable.Result) -> dict[str, float]:
    """The paper's numbers the chapter quotes, from the ledger (units in the keys).

    Also the tension at which our galloping band would reach the paper's lower bound.
    """
    gal_lo = ledger_number("s2_galloping")  # paper sec:v-s2, lower end of its band [m/s]
    return {
        "paper_gal_lo_m_s": gal_lo,
        "paper_wave_err_pct": ledger_number("s2_wave_check"),
        "t_paper_lo_kn": result.galloping_tension_n(gal_lo) / 1e3,
    }


def claim_table(claims: list[ClaimCheck]) -> pd.DataFrame:
    """The chapter's table of its claims: ours, the paper's, status and note."""
    return pd.DataFrame(
        {
            "ours": [number_text(c.ours) for c in claims],
            "paper": [number_text(c.paper) for c in claims],
            "status": [c.status for c in claims],
            "note": [c.note for c in claims],
        },
        index=pd.Index([c.claim_id for c in claims], name="claim"),
    )


def claim_checks(result: s2_cable.Result | None = None) -> list[ClaimCheck]:
    """Our value of each claim owned by this chapter, from the S2 study at the reference.

    Parameters
    ----------
    result : ctlib.verification.s2_cable.Result, optional
        A reference run of the study (the chapter passes its own); default: run it.
    """
    s = (s2_cable.run() if result is None else result).summary()
    life = s["life_dy_yr"]
    lo, hi = s["gal_lo_m_s"], s["gal_hi_m_s"]
    return [
        reproduced(
            "s2_snap_dyneema",
            s["v_dy_m_s"],
            note="at the rated working load 12 kN (20 % MBL; decision D-41)",
        ),
        reproduced(
            "s2_snap_steel",
            s["v_st_m_s"],
            note="at the rated working load 6.48 kN (20 % MBL; decision D-41)",
        ),
        reproduced(
            "s2_wave_check",
            s["wave_err_pct"],
            note=(
                f"leapfrog, Courant 0.5, dx 0.05 m, Gaussian width 1 m, 20 m at 1800 N: "
                f"{s['wave_meas_m_s']:.2f} vs {s['wave_c_m_s']:.2f} m/s"
            ),
        ),
        reproduced(
            "s2_fatigue_life",
            float(np.log10(life)),
            note=(
                f"compared in log10 (order of magnitude = half a decade): {life:,.0f} yr at "
                "D/d = 25 and 3 kN on Dyneema, Feyrer-type law normalised to 1e9 cycles (D-41)"
            ),
        ),
        reproduced(
            "s2_working_fraction",
            s["fat_load_pct"],
            note="3 kN, top of the 1.8-3 kN operating band; the reference draft 1.8 kN is 3 %",
            arithmetic=True,
        ),
        input_value(
            "s2_replacement",
            s["interval_dy_yr"],
            note=(
                "input (UV/abrasion interval); governing mechanism computed: "
                f"{s['governing_dy']} (fatigue life {life:,.0f} yr)"
            ),
        ),
        input_value(
            "s2_cost",
            s["cost_dy_eur_per_yr"],
            note=(
                f"input of the economics chapter; Dyneema shown, steel "
                f"{s['cost_st_eur_per_yr']:.0f} EUR/yr (paper 60)"
            ),
        ),
        reproduced(
            "s2_cable_co2",
            None,
            note=(
                "'a few kg' read as at most 10 kg/yr for either rope and at least 1 kg/yr for "
                f"the heavier: 60 m rope every 8 yr gives {s['co2_st_kg_per_yr']:.1f}"
                f" (steel) and {s['co2_dy_kg_per_yr']:.2f} (Dyneema) kg/yr"
            ),
            parts=[
                part(
                    "steel rope",
                    s["co2_st_kg_per_yr"],
                    low=ledger_value("s2_cable_co2", "paper_low"),
                    high=ledger_value("s2_cable_co2", "paper_high"),
                ),
                part(
                    "Dyneema rope (no more than a few)",
                    s["co2_dy_kg_per_yr"],
                    high=ledger_value("s2_cable_co2", "paper_high"),
                ),
            ],
        ),
        diverges(
            "s2_galloping",
            None,
            reason=(
                f"D-41: the spec's section (10 mm radial ice, ζ = 0.0025, Den Hartog −1.0) gives "
                f"{lo:.2f}-{hi:.2f} m/s over 1.5-4 kN; the lower end lies above the paper's 0.4 "
                "by more than the 20 % tolerance"
            ),
            basis="spec_decision",
            parts=[
                part(
                    "lower end (1.5 kN)",
                    lo,
                    paper=ledger_value("s2_galloping", "paper_low"),
                    rel_tol=ledger_value("s2_galloping", "rel_tol"),
                ),
                part(
                    "upper end (4 kN)",
                    hi,
                    paper=ledger_value("s2_galloping", "paper_high"),
                    rel_tol=ledger_value("s2_galloping", "rel_tol"),
                ),
                part(
                    f"below all {s['n_site_months']} site-month mean winds (slowest, m/s)",
                    s["wind_min_m_s"],
                    low=hi,
                ),
            ],
        ),
        not_checkable(
            "s2_viv",
            (
                f"qualitative: the shedding frequency at the site winds matches taut-string "
                f"modes {s['viv_lo_ratio']:.0f}-{s['viv_hi_ratio']:.0f} at 1.8 kN, inside a dense spectrum, "
                "so lock-in is possible and dampers are needed"
            ),
        ),
    ]
