"""Audit of the competitor chapter (paper sec:competitor, tab:competitor).

Owns the ledger rows ``comp_*``. The CableTract row is computed; the six other rows are the
bundled data of ``data/competitors.csv``, checked here against the paper's printed capex (every
field of every row is asserted in ``tests/test_competitors.py``).
"""

from __future__ import annotations

from ctlib import competitors
from ctlib.audit import (
    ClaimCheck,
    input_value,
    ledger_number,
    reproduced,
)

PREFIXES = ("comp_",)

#: Ledger id -> vehicle row of data/competitors.csv (the paper's capex is the ledger's).
_STATIC = {
    "comp_monarch": "Monarch MK-V",
    "comp_farmdroid": "Farmdroid FD-20",
    "comp_kubota": "Kubota LXe-261",
    "comp_ecorobotix": "EcoRobotix ARA",
    "comp_naio": "Naio Oz / Orio",
    "comp_diesel": competitors.DIESEL,
}


def claim_checks() -> list[ClaimCheck]:
    """Our value of each claim owned by this chapter."""
    t = competitors.table()
    ct = competitors.cabletract_row()
    checks = [
        reproduced(
            "comp_cabletract",
            ct["energy_kwh_per_ha"],
            note=f"computed row: energy {ct['energy_kwh_per_ha']:.2f} kWh/ha, capex "
            f"{ct['capex_eur']:,.0f} EUR, replacement-frame payback {ct['payback_yr']:.2f} yr "
            f"at 25 ha/yr, {ct['kw']:.1f} kW battery limit (D-31; motor "
            f"{ct['motor_continuous_kw']:.1f}/{ct['motor_peak_kw']:.1f} kW)",
        )
    ]
    for claim_id, vehicle in _STATIC.items():
        row = t.loc[vehicle]
        checks.append(
            input_value(
                claim_id,
                float(row["capex_eur"]),
                note=f"input, the paper's price in data/competitors.csv: {row['form_factor']}; {row['powertrain']}; {row['kw']:g} kW; "
                f"{row['energy_kwh_per_ha']:g} kWh/ha; payback {row['payback_yr']}; "
                f"off-grid {row['off_grid']}",
            )
        )
    checks.append(
        reproduced(
            "comp_diesel_useful",
            competitors.diesel_useful_kwh_per_ha(),
            note=f"{competitors.diesel_fuel_kwh_per_ha():.0f} kWh/ha of fuel x "
            f"{competitors.DIESEL_DRAWBAR_SHARE:.0%} at the drawbar",
        )
    )
    return checks


def paper_values() -> dict[str, float | str]:
    """The paper's numbers the chapter quotes beside ours, read from the ledger.

    ``paper_ct_energy_kwh_per_ha`` [kWh/ha], ``paper_ct_capex_eur`` (text, thin-space thousands) [EUR],
    ``paper_ct_payback_yr`` [yr] of the CableTract row, ``paper_diesel_useful_kwh_per_ha`` [kWh/ha].
    """
    return {
        "paper_ct_energy_kwh_per_ha": ledger_number("comp_cabletract", index=2),
        "paper_ct_capex_eur": f"{ledger_number('comp_cabletract', index=3):,.0f}".replace(",", " "),
        "paper_ct_payback_yr": ledger_number("comp_cabletract", index=4),
        "paper_diesel_useful_kwh_per_ha": ledger_number("comp_diesel_useful"),
    }
