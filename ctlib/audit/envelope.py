"""Audit of the operating-envelope chapter (paper sec:envelope, fig:f21, eq:harvest).

Owns the ledger rows ``env_*`` and the harvest fit ``site_alpha_fit``.
"""

from __future__ import annotations

from functools import cache

from ctlib import energy, envelope
from ctlib.audit import ClaimCheck, not_numeric, reproduced

PREFIXES = ("env_",)
IDS = ("site_alpha_fit",)


@cache
def _runs() -> dict:
    return {
        "summary": envelope.sweep().summary(),
        "sites": envelope.site_points(),
        "alpha": energy.harvest_alpha(),
    }


def claim_checks() -> list[ClaimCheck]:
    """Our value of each claim owned by this chapter."""
    runs = _runs()
    s = runs["summary"]
    sites = runs["sites"]
    fit = runs["alpha"]
    lowest, highest = sites["surplus_kwh"].idxmin(), sites["surplus_kwh"].idxmax()
    return [
        reproduced(
            "env_grid",
            s["cells"],
            3600,
            rel_tol=0.0,
            note="60 linear GHI values 800-2300 kWh/m2/yr x 60 log areas 1-1000 ha/yr",
        ),
        reproduced("env_npv_positive_rep", s["npv_positive_replacement_pct"], 100, rel_tol=0.0),
        reproduced(
            "env_payback_max",
            s["payback_max_yr"],
            3.06,
            abs_tol=0.01,
            note="the 1 ha/yr column, as in tab:npv-farmsize",
        ),
        reproduced("env_payback_median", s["payback_median_yr"], 1.12, abs_tol=0.02),
        not_numeric(
            "env_payback_2yr",
            f"qualitative ('most cells'): {s['payback_within_threshold_pct']:.1f} % of the cells "
            "pay back within 2 years; the others are the smallest farms",
            ours=s["payback_within_threshold_pct"],
        ),
        reproduced(
            "env_npv_positive_add",
            s["npv_positive_additive_pct"],
            22,
            abs_tol=2,
            note="additive frame keeps the diesel-maintenance saving (D-23)",
        ),
        reproduced(
            "env_energy_positive",
            s["energy_positive_pct"],
            85,
            abs_tol=3,
            note="PV-only harvest, 438 kWh/yr idle load (D-33)",
        ),
        reproduced(
            "env_worst_cell_npv",
            s["worst_npv_replacement_eur"],
            124,
            rel_tol=0.05,
            note="1 ha/yr; the NPV does not depend on GHI while harvest covers demand",
        ),
        reproduced(
            "env_sites_energy_positive",
            float(sites["energy_positive"].sum()),
            6,
            rel_tol=0.0,
            note=f"energy-positive sites at 25 ha/yr (published GHI); lowest surplus "
            f"{lowest} ({sites.loc[lowest, 'surplus_kwh']:+,.0f} kWh), highest {highest} "
            f"({sites.loc[highest, 'surplus_kwh']:+,.0f} kWh) as in the paper",
        ),
        reproduced(
            "site_alpha_fit",
            fit.alpha,
            0.169,
            abs_tol=0.005,
            note="median over the six sites of the hourly PV model (ctlib.energy.harvest_alpha, "
            f"D-44); the envelope uses alpha = {envelope.ALPHA}",
        ),
    ]
