"""Audit of the cable safety and durability chapter (S2, paper sec:v-s2).

Owns the ledger rows ``s2_*``.
"""

from __future__ import annotations

import numpy as np

from ctlib import cable_safety as cs
from ctlib.audit import ClaimCheck, not_numeric, reproduced
from ctlib.physics.cables import DESIGN_CABLE, cable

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
            25,
            rel_tol=0.15,
            note="at the rated working load 12 kN (20 % MBL; decision D-41)",
        ),
        reproduced(
            "s2_snap_steel",
            float(snap.loc[_STEEL, "velocity_m_s"]),
            5.5,
            rel_tol=0.15,
            note="at the rated working load 6.48 kN (20 % MBL; decision D-41)",
        ),
        reproduced(
            "s2_wave_check",
            wave.error_pct,
            0.03,
            abs_tol=0.02,
            note=(
                f"leapfrog, Courant 0.5, dx 0.05 m, Gaussian width 1 m, 20 m at 1800 N: "
                f"{wave.measured_m_s:.2f} vs {wave.analytic_m_s:.2f} m/s"
            ),
        ),
        reproduced(
            "s2_fatigue_life",
            float(np.log10(life)),
            4.0,
            abs_tol=0.5,
            note=(
                f"compared in log10 (order of magnitude = half a decade): {life:,.0f} yr at "
                "D/d = 25 and 3 kN on Dyneema, Feyrer-type law normalised to 1e9 cycles (D-41)"
            ),
        ),
        reproduced(
            "s2_working_fraction",
            100 * cs.FATIGUE_LOAD_N / design.mbl_n,
            5,
            abs_tol=1,
            note="3 kN, top of the 1.8-3 kN operating band; the reference draft 1.8 kN is 3 %",
        ),
        reproduced(
            "s2_replacement",
            float(repl.loc[DESIGN_CABLE, "interval_yr"]),
            8,
            rel_tol=0.0,
            note=(
                "input (UV/abrasion interval); governing mechanism computed: "
                f"{repl.loc[DESIGN_CABLE, 'governing']} (fatigue life {life:,.0f} yr)"
            ),
        ),
        reproduced(
            "s2_cost",
            float(repl.loc[DESIGN_CABLE, "eur_per_yr"]),
            180,
            rel_tol=0.0,
            note=(
                f"input of the economics chapter; Dyneema shown, steel "
                f"{repl.loc[_STEEL, 'eur_per_yr']:.0f} EUR/yr (paper 60)"
            ),
        ),
        not_numeric(
            "s2_cable_co2",
            (
                f"'a few kg' is a verbal band: 60 m rope x 1.9 kg CO2e/kg every 8 yr gives "
                f"{repl.loc[_STEEL, 'kg_co2e_per_yr']:.1f} (steel) and "
                f"{repl.loc[DESIGN_CABLE, 'kg_co2e_per_yr']:.2f} (Dyneema) kg/yr"
            ),
            ours=float(repl.loc[_STEEL, "kg_co2e_per_yr"]),
        ),
        reproduced(
            "s2_galloping",
            hi,
            0.9,
            rel_tol=0.2,
            note=(
                f"upper end of the band at 4 kN; 1.5 kN gives {lo:.2f} m/s (paper 0.4); all "
                f"72 site-month winds ({winds.min():.1f}-{winds.max():.1f} m/s) lie above it"
            ),
        ),
        not_numeric(
            "s2_viv",
            (
                f"qualitative: the shedding frequency at the site winds matches taut-string "
                f"modes {modes.min():.0f}-{modes.max():.0f} at 1.8 kN, inside a dense spectrum, "
                "so lock-in is possible and dampers are needed"
            ),
        ),
    ]
