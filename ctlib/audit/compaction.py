"""Audit of the compaction chapter: running gear, compacted area, contact-energy index.

Owns the ledger rows ``cmp_*`` (paper sec:compaction) and the C1 claim thresholds of
sec:rqs. The compacted areas follow the band-mid-line accounting with a 0.5 tractor coverage
fraction (decision D-11).
"""

from __future__ import annotations

import pandas as pd

from ctlib import compaction
from ctlib.audit import (
    ClaimCheck,
    input_value,
    ledger,
    ledger_number,
    ledger_value,
    part,
    reproduced,
)

PREFIXES = ("cmp_",)
IDS = ("C1_thresholds",)
EXAMPLE_FIELDS = compaction.EXAMPLE_FIELDS


def _as_printed(value: float) -> float | int:
    # the paper prints whole percentages without decimals ("50", "98")
    return int(value) if float(value).is_integer() else value


#: tab:compaction (read from the ledger): field -> (tractor %, carriage %, area reduction %).
PAPER_FIELDS = {
    fid: tuple(
        _as_printed(ledger_value(f"cmp_{fid.replace('_', '')}_{k}"))
        for k in ("tractor", "carriage", "reduction")
    )
    for fid in EXAMPLE_FIELDS
}


def paper_numbers() -> dict[str, float]:
    """The paper's values the chapter quotes beside ours, read from the ledger (units in keys)."""
    return {
        "paper_pressure_ratio": ledger_number("cmp_pressure_ratio"),
        "paper_pressure_sq_ratio": ledger_number("cmp_pressure_sq"),
        "paper_area_ratio": ledger_number("cmp_area_ratio"),
        "paper_index_ratio": ledger_number("cmp_index_ratio"),
        "paper_tractor_pct": ledger_number("cmp_field001_tractor"),
        "c1_area_pct": ledger_number("C1_thresholds", 0),
        "c1_index_ratio": ledger_number("C1_thresholds", 1),
    }


def gear_table() -> pd.DataFrame:
    """:func:`ctlib.compaction.gear_table` with the paper's mean / max pressures beside ours."""
    table = compaction.gear_table()
    printed = ledger()["value"]
    table["paper mean / max [kPa]"] = [printed["cmp_tractor_mean_p"], printed["cmp_carriage_p"]]
    return table


def example_fields_table(**kwargs: object) -> pd.DataFrame:
    """:func:`ctlib.compaction.example_fields_table` with the paper's row beside ours.

    Keyword arguments are passed on; the paper's row is that of tab:compaction.
    """
    table = compaction.example_fields_table(**kwargs)  # type: ignore[arg-type]
    index_ratio = _as_printed(ledger_value("cmp_index_ratio"))
    table["paper (tractor / carriage / reduction / index)"] = [
        " / ".join(str(v) for v in (*PAPER_FIELDS[f], index_ratio)) for f in table.index
    ]
    return table


def claim_checks() -> list[ClaimCheck]:
    """Our value of each claim owned by this chapter."""
    s = compaction.summary()
    checks = [
        reproduced(
            "cmp_tractor_mean_p",
            s["tractor_mean_kpa"],
            note=f"{s['tractor_mass_kg']:,.0f} kg on 4 wheels (data.md §9, at the printed precision)",
            parts=[
                part(
                    "maximum pressure [kPa]",
                    s["tractor_max_kpa"],
                    paper=ledger_number("cmp_tractor_mean_p", 1),
                    abs_tol=ledger_value("cmp_tractor_mean_p", "abs_tol"),
                )
            ],
            arithmetic=True,
        ),
        reproduced(
            "cmp_carriage_p",
            s["carriage_mean_kpa"],
            note=f"{s['carriage_mass_kg']:.0f} kg on 2 rollers",
            parts=[
                part(
                    "maximum pressure [kPa]",
                    s["carriage_max_kpa"],
                    paper=ledger_number("cmp_carriage_p", 1),
                    abs_tol=ledger_value("cmp_carriage_p", "abs_tol"),
                )
            ],
            arithmetic=True,
        ),
        reproduced(
            "cmp_pressure_ratio",
            s["pressure_ratio"],
            arithmetic=True,
        ),
        reproduced(
            "cmp_pressure_sq",
            s["pressure_sq_ratio"],
            arithmetic=True,
        ),
        reproduced(
            "cmp_area_ratio",
            s["area_ratio"],
            arithmetic=True,
        ),
        reproduced(
            "cmp_index_ratio",
            s["corpus_index_ratio"],
            note="identical on every field: a property of the running gear",
        ),
        input_value("cmp_passes", compaction.PASSES_PER_SEASON, note="input (default)"),
    ]
    for fid in EXAMPLE_FIELDS:
        checks += [
            reproduced(f"cmp_{fid.replace('_', '')}_tractor", s[f"{fid}_tractor_pct"]),
            reproduced(
                f"cmp_{fid.replace('_', '')}_carriage",
                s[f"{fid}_carriage_pct"],
                note="one carriage mid-line per 50 m planner band × 0.4 m rollers (D-11)",
            ),
            reproduced(
                f"cmp_{fid.replace('_', '')}_reduction",
                s[f"{fid}_area_reduction_pct"],
            ),
        ]
    checks.append(
        reproduced(
            "C1_thresholds",
            None,
            note="over the 50 fields of the corpus",
            parts=[
                part(
                    "smallest area reduction [%]",
                    s["red_min_corpus_pct"],
                    low=ledger_value("C1_thresholds", "paper_low"),
                ),
                part(
                    "smallest contact-index reduction [×]",
                    s["corpus_min_index_ratio"],
                    low=ledger_number("C1_thresholds", 1),
                ),
            ],
        )
    )
    return checks
