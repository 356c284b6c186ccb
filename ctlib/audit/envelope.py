"""Audit of the operating-envelope chapter (paper sec:envelope, fig:f21, eq:harvest).

Owns the ledger rows ``env_*`` and the harvest fit ``site_alpha_fit``.
"""

from __future__ import annotations

import re

import pandas as pd

from ctlib import envelope
from ctlib.audit import (
    ClaimCheck,
    ledger,
    ledger_tolerance,
    ledger_value,
    part,
    reproduced,
)

PREFIXES = ("env_",)
IDS = ("site_alpha_fit",)


def claim_checks() -> list[ClaimCheck]:
    """Our value of each claim owned by this chapter."""
    s = envelope.summary()
    lowest, highest = s["lowest_surplus_site"], s["highest_surplus_site"]
    named = re.search(
        r"lowest surplus (\w+), highest (\w+)",
        str(ledger().loc["env_sites_energy_positive", "value"]),
    ).groups()
    return [
        reproduced(
            "env_grid",
            s["n_cells"],
            note="60 linear GHI values 800-2300 kWh/m2/yr x 60 log areas 1-1000 ha/yr",
            arithmetic=True,
        ),
        reproduced("env_npv_positive_rep", s["npv_pos_rep_pct"]),
        reproduced(
            "env_payback_max",
            s["payback_max_yr"],
            note="the 1 ha/yr column, as in tab:npv-farmsize",
        ),
        reproduced("env_payback_median", s["payback_median_yr"]),
        reproduced(
            "env_payback_2yr",
            None,
            note="'most' read as more than half of the cells; 'only the smallest farms exceed' "
            "as the largest farm whose payback exceeds 2 years being below the reconstructed "
            "≈10 ha/yr",
            parts=[
                part(
                    "cells within 2 years [%]",
                    s["payback_2yr_pct"],
                    low=ledger_value("env_payback_2yr", "paper_low"),
                ),
                part(
                    "largest farm beyond 2 years [ha/yr]",
                    s["slow_area_max_ha_per_yr"],
                    high=ledger_value("env_payback_2yr", "paper_high"),
                ),
            ],
        ),
        reproduced(
            "env_npv_positive_add",
            s["npv_pos_add_pct"],
            note="additive frame keeps the diesel-maintenance saving (D-23)",
        ),
        reproduced(
            "env_energy_positive",
            s["energy_pos_pct"],
            note="PV-only harvest, 438 kWh/yr idle load (D-33)",
        ),
        reproduced(
            "env_worst_cell_npv",
            s["worst_npv_eur"],
            note="1 ha/yr; the NPV does not depend on GHI while harvest covers demand",
        ),
        reproduced(
            "env_sites_energy_positive",
            float(s["n_sites_positive"]),
            note=f"energy-positive sites at 25 ha/yr (published GHI); lowest surplus "
            f"{lowest} ({s['lowest_site_surplus_kwh']:+,.0f} kWh), highest {highest} "
            f"({s['highest_site_surplus_kwh']:+,.0f} kWh)",
            parts=[
                part(
                    "lowest surplus at the site the paper names", float(named[0] in lowest), low=1
                ),
                part(
                    "highest surplus at the site the paper names", float(named[1] in highest), low=1
                ),
            ],
        ),
        reproduced(
            "site_alpha_fit",
            s["alpha_fit"],
            note="median over the six sites of the hourly PV model (ctlib.energy.harvest_alpha, "
            f"D-44); the envelope uses alpha = {envelope.ALPHA}",
        ),
    ]


def paper_values() -> dict[str, float]:
    """The ledger's numbers the chapter quotes.

    ``alpha_tol``: the tolerance within which the envelope's harvest coefficient must match
    the energy chapter's fit (D-44) [-].
    """
    return {"alpha_tol": ledger_tolerance("site_alpha_fit")[1]}


def comparison_table(s: dict) -> pd.DataFrame:
    """The chapter's "comparison with the paper" table.

    Built from the chapter's summary (:func:`ctlib.envelope.summary`): quantity, the paper's
    statement, ours.
    """
    rows = [
        ("cells", "3600", f"{s['n_cells']:.0f}"),
        ("NPV > 0, replacement frame", "100 %", f"{s['npv_pos_rep_pct']:.0f} %"),
        ("maximum payback", "3.06 yr", f"{s['payback_max_yr']:.3f} yr"),
        ("median payback", "1.12 yr", f"{s['payback_median_yr']:.3f} yr"),
        ("cells within 2 yr", "most", f"{s['payback_2yr_pct']:.1f} %"),
        ("NPV > 0, additive frame", "≈22 %", f"{s['npv_pos_add_pct']:.2f} %"),
        ("annually energy-positive cells", "≈85 %", f"{s['energy_pos_pct']:.2f} %"),
        ("worst-cell NPV", "positive", f"{s['worst_npv_eur']:+,.1f} EUR"),
        ("sites energy-positive at 25 ha", "all six", f"{s['n_sites_positive']} of 6"),
        ("harvest coefficient α", "0.169", f"{s['alpha_fit']:.4f} (fit), {s['alpha']} (used)"),
    ]
    return pd.DataFrame(rows, columns=["quantity", "paper", "ours"]).set_index("quantity")
