"""Audit of the cable safety and durability chapter (S2, paper sec:v-s2).

Owns the ledger rows ``s2_*``.
"""

from __future__ import annotations

import numpy as np

from ctlib.audit import (
    ClaimCheck,
    diverges,
    input_value,
    ledger_value,
    not_checkable,
    part,
    reproduced,
)
from ctlib.physics.cables import DESIGN_CABLE, cable
from ctlib.verification.s2_cable import model as cs

PREFIXES = ("s2_",)

_STEEL = "steel_6x19_iwrc_8mm"


def claim_checks() -> list[ClaimCheck]:
    """Our value of each claim owned by this chapter."""
    snap = cs.snap_back_table()
    wave = cs.wave_check()
    design = cable(DESIGN_CABLE)
    repl = cs.replacement_table()
    life = float(repl.loc[DESIGN_CABLE, "fatigue_life_yr"])
    lo, hi = cs.galloping_band()
    winds = cs.site_month_winds()["wind_m_s"]
    modes = np.asarray(cs.viv_modes(winds.to_numpy()))
    return [
        reproduced(
            "s2_snap_dyneema",
            float(snap.loc[DESIGN_CABLE, "velocity_m_s"]),
            note="at the rated working load 12 kN (20 % MBL; decision D-41)",
        ),
        reproduced(
            "s2_snap_steel",
            float(snap.loc[_STEEL, "velocity_m_s"]),
            note="at the rated working load 6.48 kN (20 % MBL; decision D-41)",
        ),
        reproduced(
            "s2_wave_check",
            wave.error_pct,
            note=(
                f"leapfrog, Courant 0.5, dx 0.05 m, Gaussian width 1 m, 20 m at 1800 N: "
                f"{wave.measured_m_s:.2f} vs {wave.analytic_m_s:.2f} m/s"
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
            100 * cs.FATIGUE_LOAD_N / design.mbl_n,
            note="3 kN, top of the 1.8-3 kN operating band; the reference draft 1.8 kN is 3 %",
            arithmetic=True,
        ),
        input_value(
            "s2_replacement",
            float(repl.loc[DESIGN_CABLE, "interval_yr"]),
            note=(
                "input (UV/abrasion interval); governing mechanism computed: "
                f"{repl.loc[DESIGN_CABLE, 'governing']} (fatigue life {life:,.0f} yr)"
            ),
        ),
        input_value(
            "s2_cost",
            float(repl.loc[DESIGN_CABLE, "eur_per_yr"]),
            note=(
                f"input of the economics chapter; Dyneema shown, steel "
                f"{repl.loc[_STEEL, 'eur_per_yr']:.0f} EUR/yr (paper 60)"
            ),
        ),
        reproduced(
            "s2_cable_co2",
            None,
            note=(
                "'a few kg' read as at most 10 kg/yr for either rope and at least 1 kg/yr for "
                f"the heavier: 60 m rope every 8 yr gives {repl.loc[_STEEL, 'kg_co2e_per_yr']:.1f}"
                f" (steel) and {repl.loc[DESIGN_CABLE, 'kg_co2e_per_yr']:.2f} (Dyneema) kg/yr"
            ),
            parts=[
                part(
                    "steel rope",
                    float(repl.loc[_STEEL, "kg_co2e_per_yr"]),
                    low=ledger_value("s2_cable_co2", "paper_low"),
                    high=ledger_value("s2_cable_co2", "paper_high"),
                ),
                part(
                    "Dyneema rope (no more than a few)",
                    float(repl.loc[DESIGN_CABLE, "kg_co2e_per_yr"]),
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
                    f"below all {winds.size} site-month mean winds (slowest, m/s)",
                    float(winds.min()),
                    low=hi,
                ),
            ],
        ),
        not_checkable(
            "s2_viv",
            (
                f"qualitative: the shedding frequency at the site winds matches taut-string "
                f"modes {modes.min():.0f}-{modes.max():.0f} at 1.8 kN, inside a dense spectrum, "
                "so lock-in is possible and dampers are needed"
            ),
        ),
    ]
