"""Audit of the soil-tool DEM chapter (S3, sec:v-s3): ledger rows ``s3_*``.

Our values are the stored 3-D sweep's (:func:`ctlib.verification.s3_soil_tool.artefact.load`,
the study the spec specifies); each reason also quotes the 2-D slice
(:func:`ctlib.verification.s3_soil_tool.lab2d.run`), the chapter's secondary comparison, and
the wedge. The field wedge at 40 cm does not depend on the DEM (lab2d's summary).
"""

from __future__ import annotations

import pandas as pd

from ctlib import cache
from ctlib.audit import (
    ClaimCheck,
    diverges,
    ledger,
    ledger_value,
    part,
    reproduced,
)
from ctlib.verification.s3_soil_tool import artefact, lab2d

PREFIXES = ("s3_",)

#: The D-39 gates the trend claim asserts (the tilth gate belongs to s3_disturbance_ratio).
TREND_GATES = (
    "rises_with_depth",
    "rises_with_width",
    "rises_with_friction",
    "above_cohesionless_wedge",
)
#: Tolerance of our sphere count on the spec's design count (that of its bulk density, ±3 %).
PARTICLES_EXPECTED_REL_TOL = 0.03


def reference_slice() -> lab2d.Result:
    """The 2-D slice at the chapter's defaults, computed once per library version.

    Keyed as chapter 16 runs it at its reference (``Config.with_dem()``, the default seed), so
    the audit and the chapter of one build share one run (:func:`ctlib.cache.study`).
    """
    return cache.study(lab2d.run, lab2d.Config.with_dem(), seed=lab2d.DEFAULT_SEED)


def claim_checks() -> list[ClaimCheck]:
    """Our value of each claim owned by this chapter.

    Reads the stored 3-D sweep ``data/dem3d/`` (no pass is recomputed) and the 2-D slice
    at its defaults (:func:`reference_slice`: five seeded passes, ~6 s the first time).
    """
    art = artefact.load()
    s = art.summary()
    gates = art.gates()
    s2 = reference_slice().summary()
    failed = [k for k, ok in gates.items() if not ok]
    three = f"3-D {s['n_particles']:,} spheres"
    return [
        diverges(
            "s3_particles",
            s["n_particles"],
            reason=f"spec decision (models.md §24): the spec's bin, {s['bin_length_cm']:.0f} x "
            f"{s['bin_width_cm']:.0f} x {s['bed_depth_cm']:.0f} cm packed to solid fraction "
            f"{s['solid_frac_target']:.3f} with radii {s['r_min_mm']:.1f}-{s['r_max_mm']:.1f} mm, "
            f"holds {s['n_particles_target']:,.0f} spheres, not the paper's ~8000; the gravity-"
            f"deposited bed has {s['n_particles']:,} (the 2-D slice {s2['n_particles']} disks)",
            basis="spec_decision",
            expected=s["n_particles_target"],
            expected_rel_tol=PARTICLES_EXPECTED_REL_TOL,
        ),
        reproduced(
            "s3_bulk_density",
            s["bulk_density_kg_per_m3"],
            note=f"{three}, solid fraction {s['solid_frac']:.3f} (core "
            f"{s['core_solid_frac']:.3f}); 2-D slice {s2['bulk_density_kg_per_m3']:.0f} kg/m³",
        ),
        reproduced(
            "s3_wedge_40cm",
            s2["wedge_40_kn"],
            note=f"field cohesion {s2['cohesion_kpa']:.2f} kPa chosen to give it (D-39); "
            f"{s2['field_width_cm']:.0f}-cm tine",
        ),
        diverges(
            "s3_disturbance_ratio",
            s["dem_area_ratio"],
            reason=f"D-39: tools x{s['scale_ratio']:.0f} apart in every dimension give "
            f"~{s['scale_sq_ratio']:.0f}x by geometry (wedge {s['wedge_area_ratio']:.1f}x); the "
            f"{three} give {s['dem_area_ratio']:.2f}x: the shallow-narrow blade disturbs "
            f"{s['area_sn_cm2']:.1f} cm² (wedge {s['wedge_area_sn_cm2']:.1f}), the deep-wide "
            f"{s['area_dw_cm2']:.1f} cm² (wedge {s['wedge_area_dw_cm2']:.1f}), i.e. "
            f"{s['area_over_section_sn_ratio']:.1f}x and {s['area_over_section_dw_ratio']:.1f}x "
            "their own sections: the small tool loosens relatively more, not less; "
            f"2-D slice {s2['dem_area_ratio']:.2f}x",
            basis="spec_decision",
        ),
        diverges(
            "s3_draft_ratio",
            s["dem_draft_ratio"],
            reason=f"D-39: draft grows ~ size^3 for similar tools (wedge "
            f"{s['wedge_draft_ratio']:.3f}); half the draft is not reachable ({three} "
            f"{s['dem_draft_ratio']:.3f}, 2-D slice {s2['dem_draft_ratio']:.3f})",
            basis="spec_decision",
        ),
        reproduced(
            "s3_trends",
            None,
            note=f"the {three} sweep (D-39; the 2-D slice holds {s2['n_gates_ok']} of "
            f"{s2['n_gates']} gates); the D497 bracket is not modelled"
            + ("" if not failed else f"; failing: {', '.join(failed)}"),
            parts=[
                part(name.replace("_", " "), float(gates[name]), low=1.0) for name in TREND_GATES
            ],
        ),
        diverges(
            "s3_draft_per_area",
            s["dem_per_area_ratio"],
            reason=f"D-39: the narrow tool needs less draft per disturbed area, "
            f"ratio narrow / wide {s['dem_per_area_ratio']:.2f} ({three}), "
            f"{s2['dem_per_area_ratio']:.2f} (2-D slice) and "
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


def claims_frame() -> pd.DataFrame:
    """The S3 claims: the paper's wording, the 3-D sweep, the 2-D slice, the wedge, the status.

    Returns
    -------
    pandas.DataFrame
        Indexed by claim id; columns ``Quantity`` and ``Paper`` (the ledger's text), ``3-D DEM``,
        ``2-D slice`` and ``Wedge`` (formatted; ``–`` where a model has no such number) and
        ``Status`` (of :func:`claim_checks`, with the basis of a divergence).
    """
    s = artefact.load().summary()
    s2 = reference_slice().summary()
    checks = {c.claim_id: c for c in claim_checks()}
    dash = "–"
    gates = f"{s['n_gates_ok']} of {s['n_gates']} gates"
    gates2 = f"{s2['n_gates_ok']} of {s2['n_gates']} gates"
    values = {
        "s3_particles": (f"{s['n_particles']:,} spheres", f"{s2['n_particles']} disks", dash),
        "s3_bulk_density": (
            f"{s['bulk_density_kg_per_m3']:,.0f}",
            f"{s2['bulk_density_kg_per_m3']:,.0f}",
            "input",
        ),
        "s3_wedge_40cm": (dash, dash, f"{s2['wedge_40_kn']:.2f}"),
        "s3_disturbance_ratio": (
            f"{s['dem_area_ratio']:.2f}",
            f"{s2['dem_area_ratio']:.2f}",
            f"{s['wedge_area_ratio']:.1f}",
        ),
        "s3_draft_ratio": (
            f"{s['dem_draft_ratio']:.3f}",
            f"{s2['dem_draft_ratio']:.3f}",
            f"{s['wedge_draft_ratio']:.3f}",
        ),
        "s3_trends": (gates, gates2, dash),
        "s3_draft_per_area": (
            f"{s['dem_per_area_ratio']:.2f}",
            f"{s2['dem_per_area_ratio']:.2f}",
            f"{s['wedge_per_area_ratio']:.2f}",
        ),
    }
    rows = ledger().loc[list(values)]
    status = [
        checks[c].status + (f" ({checks[c].basis.replace('_', ' ')})" if checks[c].basis else "")
        for c in values
    ]
    return pd.DataFrame(
        {
            "Quantity": rows["quantity"].to_list(),
            "Paper": rows["value"].to_list(),
            "3-D DEM": [v[0] for v in values.values()],
            "2-D slice": [v[1] for v in values.values()],
            "Wedge": [v[2] for v in values.values()],
            "Status": status,
        },
        index=pd.Index(list(values), name="Claim"),
    )
