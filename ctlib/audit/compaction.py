"""Audit of the compaction chapter: running gear, compacted area, contact-energy index.

Owns the ledger rows ``cmp_*`` (paper sec:compaction) and the C1 claim thresholds of
sec:rqs. The compacted areas follow the band-mid-line accounting with a 0.5 tractor coverage
fraction (decision D-11).
"""

from __future__ import annotations

from functools import cache

import pandas as pd

from ctlib import compaction, fields_io
from ctlib.audit import ClaimCheck, not_numeric, reproduced

PREFIXES = ("cmp_",)
IDS = ("C1_thresholds",)
EXAMPLE_FIELDS = ("field_001", "field_011", "field_031")
#: tab:compaction: field -> (tractor %, carriage %, area reduction %).
PAPER_FIELDS = {
    "field_001": (50, 0.8, 98),
    "field_011": (50, 0.9, 98),
    "field_031": (50, 1.4, 97),
}


@cache
def results() -> dict[str, pd.DataFrame | compaction.RunningGear]:
    """Running gear of both vehicles and the compaction of the whole corpus (cached)."""
    return {
        "tractor": compaction.running_gear("tractor"),
        "carriage": compaction.running_gear("carriage"),
        "corpus": compaction.field_compaction(fields_io.corpus()),
    }


def claim_checks() -> list[ClaimCheck]:
    """Our value of each claim owned by this chapter."""
    r = results()
    tractor, carriage, corpus = r["tractor"], r["carriage"], r["corpus"]
    checks = [
        reproduced(
            "cmp_tractor_mean_p",
            tractor.mean_pressure_kpa,
            143,
            abs_tol=0.5,
            note=f"max {tractor.max_pressure_kpa:.0f} kPa; {tractor.mass_kg:,.0f} kg on 4 wheels "
            "(input of data.md §9, checked at the printed precision)",
        ),
        reproduced(
            "cmp_carriage_p",
            carriage.mean_pressure_kpa,
            31,
            abs_tol=0.5,
            note=f"max {carriage.max_pressure_kpa:.2f} kPa; {carriage.mass_kg:.0f} kg on 2 rollers",
        ),
        reproduced(
            "cmp_pressure_ratio",
            tractor.mean_pressure_kpa / carriage.mean_pressure_kpa,
            4.6,
            rel_tol=0.01,
        ),
        reproduced(
            "cmp_pressure_sq",
            (tractor.mean_pressure_kpa / carriage.mean_pressure_kpa) ** 2,
            21,
            rel_tol=0.02,
        ),
        reproduced(
            "cmp_area_ratio",
            tractor.contact_area_m2 / carriage.contact_area_m2,
            3.5,
            rel_tol=0.03,
        ),
        reproduced(
            "cmp_index_ratio",
            float(corpus["index_ratio"].iloc[0]),
            73,
            rel_tol=0.02,
            note="identical on every field: a property of the running gear",
        ),
        reproduced(
            "cmp_passes", compaction.PASSES_PER_SEASON, 4, rel_tol=0.0, note="input (default)"
        ),
    ]
    for fid, (tractor_pct, carriage_pct, reduction_pct) in PAPER_FIELDS.items():
        row = corpus.loc[fid]
        checks += [
            reproduced(
                f"cmp_{fid.replace('_', '')}_tractor", row["tractor_pct"], tractor_pct, abs_tol=1
            ),
            reproduced(
                f"cmp_{fid.replace('_', '')}_carriage",
                row["carriage_pct"],
                carriage_pct,
                abs_tol=0.3,
                note="one carriage mid-line per 50 m planner band × 0.4 m rollers (D-11)",
            ),
            reproduced(
                f"cmp_{fid.replace('_', '')}_reduction",
                row["area_reduction_pct"],
                reduction_pct,
                abs_tol=1,
            ),
        ]
    checks.append(
        not_numeric(
            "C1_thresholds",
            f"thresholds, both hold: smallest area reduction over the 50 fields "
            f"{corpus['area_reduction_pct'].min():.1f} % (≥ 90 %), index reduction "
            f"{corpus['index_ratio'].min():.1f}× (≥ 20×); asserted in tests/test_compaction.py",
        )
    )
    return checks
