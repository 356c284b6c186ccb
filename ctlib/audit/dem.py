"""Audit of the soil-tool DEM chapter (S3, sec:v-s3): ledger rows ``s3_*``."""

from __future__ import annotations

import functools

from ctlib import dem, wedge
from ctlib.audit import ClaimCheck, diverges, not_numeric, reproduced

PREFIXES = ("s3_",)


@functools.cache
def _results() -> tuple[dem.Bed, dict[str, float], dict[str, bool]]:
    sweep = dem.lab_sweep()
    return dem.pack_bed(), dem.tilth_comparison(sweep), dem.trends(sweep)


def claim_checks() -> list[ClaimCheck]:
    """Our value of each claim owned by this chapter (five seeded DEM passes, ~6 s once)."""
    bed, tilth, gates = _results()
    field_40_n = float(
        wedge.draft_n(0.40, wedge.FIELD_TINE_WIDTH_M, cohesion_pa=wedge.FIELD_COHESION_PA)
    )
    failed = [k for k, ok in gates.items() if not ok]
    return [
        diverges(
            "s3_particles",
            bed.n_particles,
            8000,
            rel_tol=0.0,
            reason="toolchain: our own 2-D plane-strain disk bed (no Python 3-D DEM library); "
            "a few hundred disks give the same trends at a notebook's cost",
        ),
        reproduced(
            "s3_bulk_density",
            bed.bulk_density_kg_per_m3,
            1625,
            rel_tol=0.03,
            note="grain density set from the nominal 2-D solid fraction 0.80; packing measured",
        ),
        reproduced(
            "s3_wedge_40cm",
            field_40_n / 1e3,
            2.3,
            rel_tol=0.20,
            note="field cohesion 2.11 kPa chosen to give it (D-39); 5-cm tine",
        ),
        diverges(
            "s3_disturbance_ratio",
            tilth["dem_area_ratio"],
            13,
            rel_tol=0.25,
            reason=f"D-39: geometrically similar tools (x3) give ~9x by geometry (wedge "
            f"{tilth['wedge_area_ratio']:.1f}x); our DEM disturbs below the shallow tip, "
            "which lowers the ratio",
        ),
        diverges(
            "s3_draft_ratio",
            tilth["dem_draft_ratio"],
            0.5,
            rel_tol=0.25,
            reason=f"D-39: draft grows ~ size^3 for similar tools (wedge "
            f"{tilth['wedge_draft_ratio']:.3f}); half the draft is not reachable",
        ),
        not_numeric(
            "s3_trends",
            "gated by D-39 (chapter sweep in the notebook check, tiny bed in tests/test_dem.py): "
            "draft rises with depth, width and friction and lies above the cohesionless wedge"
            + ("" if not failed else f"; FAILED here: {', '.join(failed)}"),
        ),
        not_numeric(
            "s3_draft_per_area",
            f"diverges (D-39): the narrow tool needs less draft per disturbed area, "
            f"ratio {tilth['dem_per_area_ratio']:.2f} (DEM) and "
            f"{tilth['wedge_per_area_ratio']:.2f} (wedge), not more",
            ours=tilth["dem_per_area_ratio"],
        ),
    ]
