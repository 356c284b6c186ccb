"""Audit of the soil-tool DEM chapter (S3, sec:v-s3): ledger rows ``s3_*``."""

from __future__ import annotations

from ctlib.audit import (
    ClaimCheck,
    diverges,
    ledger_value,
    part,
    reproduced,
)
from ctlib.verification.s3_soil_tool import lab2d

PREFIXES = ("s3_",)

#: The D-39 gates the trend claim asserts (the tilth gate belongs to s3_disturbance_ratio).
TREND_GATES = (
    "rises_with_depth",
    "rises_with_width",
    "rises_with_friction",
    "above_cohesionless_wedge",
)


def claim_checks() -> list[ClaimCheck]:
    """Our value of each claim owned by this chapter, from the chapter's study summary.

    Takes :func:`ctlib.verification.s3_soil_tool.lab2d.run` at its defaults (five seeded DEM
    passes, ~6 s the first time in a process; the DEM caches its passes, the audit nothing).
    """
    result = lab2d.run()
    s = result.summary()
    gates = result.gates()
    failed = [k for k, ok in gates.items() if not ok]
    return [
        diverges(
            "s3_particles",
            s["n_particles"],
            reason=f"scope cut: a {s['n_particles']}-disk 2-D plane-strain slice stands in for the "
            "specified ~8 300-sphere 3-D bed (pending the S3 issue); the trends, not the "
            "particle count, are what the chapter reproduces",
            basis="simpler_model",
        ),
        reproduced(
            "s3_bulk_density",
            s["bulk_density_kg_per_m3"],
            note="grain density set from the nominal 2-D solid fraction 0.80; packing measured",
        ),
        reproduced(
            "s3_wedge_40cm",
            s["wedge_40_kn"],
            note=f"field cohesion {s['cohesion_kpa']:.2f} kPa chosen to give it (D-39); "
            f"{s['field_width_cm']:.0f}-cm tine",
        ),
        diverges(
            "s3_disturbance_ratio",
            s["dem_area_ratio"],
            reason=f"D-39: geometrically similar tools (x3) give ~9x by geometry (wedge "
            f"{s['wedge_area_ratio']:.1f}x); our DEM disturbs below the shallow tip, "
            "which lowers the ratio",
            basis="spec_decision",
        ),
        diverges(
            "s3_draft_ratio",
            s["dem_draft_ratio"],
            reason=f"D-39: draft grows ~ size^3 for similar tools (wedge "
            f"{s['wedge_draft_ratio']:.3f}); half the draft is not reachable",
            basis="spec_decision",
        ),
        reproduced(
            "s3_trends",
            None,
            note="the lab sweep of the chapter (D-39); the D497 bracket is not modelled"
            + ("" if not failed else f"; failing: {', '.join(failed)}"),
            parts=[
                part(name.replace("_", " "), float(gates[name]), low=1.0) for name in TREND_GATES
            ],
        ),
        diverges(
            "s3_draft_per_area",
            s["dem_per_area_ratio"],
            reason=f"D-39: the narrow tool needs less draft per disturbed area, "
            f"ratio narrow / wide {s['dem_per_area_ratio']:.2f} (DEM) and "
            f"{s['wedge_per_area_ratio']:.2f} (wedge), not more",
            basis="spec_decision",
            parts=[
                part(
                    "narrow tool higher (ratio narrow / wide above 1)",
                    s["dem_per_area_ratio"],
                    low=ledger_value("s3_draft_per_area", "paper_low"),
                )
            ],
        ),
    ]
