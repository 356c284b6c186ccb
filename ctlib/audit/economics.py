"""Audit of the economics chapter: capex, cash flow, tornado, NPV vs farm size, life-cycle CO₂.

Owns the ledger rows ``eco_*``, ``cf_*``, ``npv_*``, ``tor_*`` and ``lca_*``.
"""

from __future__ import annotations

import pandas as pd

from ctlib import economics
from ctlib.audit import (
    ClaimCheck,
    diverges,
    input_value,
    ledger,
    ledger_number,
    ledger_value,
    not_checkable,
    part,
    reproduced,
)
from ctlib.formatting import number_text

PREFIXES = ("eco_", "cf_", "npv_", "tor_", "lca_")

# tab:npv-farmsize as printed (read from the ledger): farm size -> (NPV 5 %, 8 %, 12 %, payback).
PAPER_NPV_FARMSIZE: dict[int, tuple[float, ...]] = {
    area: tuple(ledger_value(f"npv_{area}ha_{k}") for k in ("r5", "r8", "r12", "payback"))
    for area in (1, 5, 10, 25, 50, 100)
}

#: The claims the chapter sets beside the paper's (its comparison table), in table order.
COMPARED_CLAIMS: tuple[str, ...] = (
    "cf_net_saving",
    "cf_battery_pv",
    "cf_npv",
    "cf_payback",
    "cf_additive",
    "cf_npv_with_cable",
    "npv_1ha_r8",
    "npv_100ha_r8",
    "npv_100ha_payback",
    "tor_tractor_30k",
    "tor_tractor_45k",
    "tor_n_drivers",
    "lca_ct_total",
    "lca_diesel_total",
    "lca_ev_total",
    "lca_ratio_ev",
)


def paper_numbers() -> dict[str, float]:
    """The paper's values the chapter quotes beside ours, read from the ledger (units in keys)."""
    return {
        "paper_n_economic": ledger_number("eco_econ_param_count"),
        "paper_n_economic_printed": ledger_number("eco_econ_param_count", index=1),
        "paper_install_pct": ledger_number("eco_capex_install", index=1),
        "paper_ev_grid_kg_per_ha_yr": ledger_number("lca_ev_grid"),
        "paper_dyneema_npv_eur": ledger_number("cf_npv_with_cable"),
        "paper_breakeven_add_ha": ledger_number("C4_additive_breakeven"),
        "paper_payback_1yr_ha": ledger_number("dis_farm_min", index=2),
        "paper_small_payback_lo_yr": abs(ledger_number("dis_small_farm_payback")),
        "paper_small_payback_hi_yr": abs(ledger_number("dis_small_farm_payback", index=1)),
    }


def comparison_table(claims: tuple[str, ...] = COMPARED_CLAIMS) -> pd.DataFrame:
    """Ours beside the paper's for ``claims``: quantity, paper, ours, tolerance and status."""
    checks = {c.claim_id: c for c in claim_checks()}
    quantity = ledger()["quantity"]
    return pd.DataFrame(
        {
            "quantity": [quantity[i] for i in claims],
            "paper": [number_text(checks[i].paper, 6) for i in claims],
            "ours": [number_text(checks[i].ours, 6) for i in claims],
            "tolerance": [checks[i].tolerance_text for i in claims],
            "status": [checks[i].status for i in claims],
        },
        index=pd.Index(list(claims), name="claim"),
    )


def _farm_checks(s: dict[str, float | int]) -> list[ClaimCheck]:
    out = []
    for area in PAPER_NPV_FARMSIZE:
        for rate in ("5", "8", "12"):
            out.append(
                reproduced(
                    f"npv_{area}ha_r{rate}",
                    s[f"npv_{area}ha_{rate}pct_eur"],
                    note="closed form; the paper prints whole euros",
                )
            )
        out.append(reproduced(f"npv_{area}ha_payback", s[f"payback_{area}ha_yr"]))
    return out


def claim_checks() -> list[ClaimCheck]:
    """Our value of each claim owned by this chapter, from :func:`ctlib.economics.summary`."""
    s = economics.summary()
    flips = economics.tornado().query("crosses_zero").index.tolist()
    checks = [
        reproduced(
            "eco_capex_total", s["capex_items_eur"], note="sum of the items", arithmetic=True
        ),
        input_value("eco_capex_mu", s["main_unit_eur"], note="input"),
        input_value(
            "eco_capex_anchor",
            s["anchor_eur"],
            note=f"input; {s['anchor_share_pct']:.1f} % of the Main Unit",
        ),
        reproduced("eco_capex_battery", s["battery_pack_eur"], note="9 x 380", arithmetic=True),
        reproduced("eco_capex_pv", s["pv_capex_eur"], note="15 x 110", arithmetic=True),
        input_value("eco_capex_wind", s["wind_turbine_eur"], note="input"),
        input_value(
            "eco_capex_install",
            s["install_eur"],
            note=f"input; {s['install_share_pct']:.1f} % of the hardware (paper: 12 %)",
        ),
        reproduced("eco_parity", s["delta_eur"], arithmetic=True),
        diverges(
            "eco_econ_param_count",
            float(s["n_economic"]),
            reason="D-35: the paper says 23 entries but lists 15; the book's economic parameter "
            f"group lists every economic input actually used ({s['n_economic']} entries)",
            basis="paper_inconsistent",
        ),
        reproduced("cf_fuel_avoided", s["fuel_eur"], arithmetic=True),
        reproduced("cf_diesel_maint", s["diesel_maint_eur"], arithmetic=True),
        reproduced("cf_ct_maint", -s["ct_maint_eur"], arithmetic=True),
        reproduced("cf_grid", s["grid_eur"], note="off-grid reference"),
        reproduced("cf_net_saving", s["saving_eur"], arithmetic=True),
        reproduced("cf_capex_diff", -s["delta_eur"], arithmetic=True),
        reproduced("cf_battery_pv", -s["battery_pv_eur"], note="3420 / 1.08^8", arithmetic=True),
        reproduced("cf_npv", s["npv_rep_eur"]),
        reproduced("cf_payback", s["payback_yr"]),
        reproduced(
            "cf_additive",
            s["npv_add_eur"],
            note="keeps the 1750 EUR/yr diesel-maintenance saving (decision D-23); without it "
            f"{s['npv_add_consistent_eur']:,.0f} EUR",
        ),
        not_checkable(
            "cf_payback_r0_limit",
            "the paper states a formula, not a number: the r -> 0 limit of our payback is an "
            "analytic property of economics.payback_yr, asserted in tests/test_economics.py",
        ),
        input_value(
            "cf_cable_cost",
            None,
            note="input from the cable study (sec:v-s2): data/cable_replacement_lines.csv holds "
            f"{ {k: s[f'{k}_eur'] for k in ('steel', 'dyneema')} }",
        ),
        reproduced("cf_net_with_cable", s["dyneema_saving_eur"], arithmetic=True),
        reproduced(
            "cf_npv_with_cable",
            s["dyneema_npv_eur"],
            note="the paper's approximate +2000; closed form 2034.5",
        ),
        reproduced("cf_payback_with_cable", s["dyneema_payback_yr"]),
        reproduced("lca_ct_embodied", s["ct_embodied_kg_per_ha_yr"]),
        reproduced("lca_ct_oper", s["ct_oper_kg_per_ha_yr"]),
        reproduced("lca_ct_total", s["ct_co2_kg_per_ha_yr"]),
        reproduced("lca_diesel_embodied", s["dt_embodied_kg_per_ha_yr"]),
        reproduced("lca_diesel_fuel", s["dt_fuel_kg_per_ha_yr"], arithmetic=True),
        reproduced("lca_diesel_total", s["dt_co2_kg_per_ha_yr"]),
        reproduced("lca_ev_embodied", s["ev_embodied_kg_per_ha_yr"]),
        reproduced(
            "lca_ev_grid",
            s["ev_grid_kg_per_ha_yr"],
            note="22 kWh/ha (decision D-29); the manufacturer's 52 kWh/ha would give 14.3",
        ),
        reproduced("lca_ev_total", s["ev_co2_kg_per_ha_yr"]),
        reproduced("lca_ratio_ev", s["ev_co2_ratio"]),
        reproduced("lca_ev_halfpack", s["ev_halfpack_cut_kg_per_ha_yr"]),
        reproduced(
            "lca_diesel_g_per_kg",
            s["diesel_tractor_g_per_kg"],
            arithmetic=True,
        ),
        input_value(
            "lca_intensities",
            None,
            note="inputs (data/lca_factors.csv, data/lca_inventory.csv): diesel "
            f"{s['diesel_kg_per_l']:g} kg/L, Li-ion {s['li_ion_kg_per_kwh']:g}"
            f" kg/kWh, PV {s['pv_kg_per_m2']:g} kg/m2, grid "
            f"{s['grid_kg_per_kwh']:g} kg/kWh",
        ),
        reproduced("tor_baseline", s["tor_baseline_eur"]),
        reproduced(
            "tor_tractor_30k",
            s["tor_tractor_lo_eur"],
            note="paper ≈ -3.6 kEUR; the tractor price moves the capex difference and the "
            "5 % maintenance",
        ),
        reproduced("tor_tractor_45k", s["tor_tractor_hi_eur"]),
        reproduced(
            "tor_farm_10",
            s["tor_farm_lo_eur"],
            note="paper text ≈ +1.4 kEUR; 1418 in tab:npv-farmsize",
        ),
        reproduced(
            "tor_farm_100",
            s["tor_farm_hi_eur"],
            note="paper text ≈ +14.4 kEUR; 14 360 in tab:npv-farmsize",
        ),
        reproduced(
            "tor_diesel_price",
            s["tor_dprice_adverse_eur"],
            note="NPV at the adverse end of the driver",
            parts=[
                part(
                    "stays positive at the adverse end [EUR]",
                    s["tor_dprice_adverse_eur"],
                    low=0.0,
                ),
                part(
                    "favourable end (1.8 EUR/L) [EUR]",
                    s["tor_dprice_favourable_eur"],
                    paper=ledger_number("tor_diesel_price", 1),
                    rel_tol=ledger_value("tor_diesel_price", "rel_tol"),
                ),
            ],
        ),
        reproduced(
            "tor_diesel_litres",
            s["tor_dvol_adverse_eur"],
            note="NPV at the adverse end of the driver",
            parts=[
                part(
                    "stays positive at the adverse end [EUR]",
                    s["tor_dvol_adverse_eur"],
                    low=0.0,
                ),
                part(
                    "favourable end (20 L/ha) [EUR]",
                    s["tor_dvol_favourable_eur"],
                    paper=ledger_number("tor_diesel_litres", 1),
                    rel_tol=ledger_value("tor_diesel_litres", "rel_tol"),
                ),
            ],
        ),
        reproduced(
            "tor_n_drivers",
            s["n_flips"],
            note="drivers that can turn the NPV negative (decision D-27): " + ", ".join(flips),
            parts=[
                part(
                    "drivers in the tornado",
                    s["n_drivers"],
                    paper=ledger_number("tor_n_drivers"),
                    abs_tol=ledger_value("tor_n_drivers", "abs_tol"),
                ),
                part("the tractor price among them", float("tractor_price" in flips), low=1),
            ],
        ),
        reproduced(
            "tor_top_driver",
            s["n_tractor_price_rank"],
            note="rank of the used-tractor price when the drivers are sorted by swing",
        ),
        reproduced(
            "npv_all_positive",
            s["n_positive"],
            note="positive cells of the 6 x 3 farm-size x rate table",
        ),
    ]
    return checks + _farm_checks(s)
