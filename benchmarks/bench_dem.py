"""Benchmark of the 2-D soil-tool DEM (S3): packing, the chapter's sweep and the spec's pass.

Run with ``.venv/bin/python benchmarks/bench_dem.py``. Prints the bed size, the integration
rate (grain-steps per second) of one blade pass, the chapter's five-pass sweep (0.4 m/s over
12 cm) and, for the full spec setting (0.30 m bin, 0.1 m/s over 15 cm), the draft and
tilth ratios next to the chapter's, so the effect of the shortened pass can be judged.
"""

from __future__ import annotations

import time
from dataclasses import replace

from ctlib.verification.s3_soil_tool import dem2d as dem


def _sweep(cfg: dem.DemConfig, label: str) -> dict[str, float]:
    t0 = time.perf_counter()
    bed = dem.pack_bed(cfg)
    t_pack = time.perf_counter() - t0
    t0 = time.perf_counter()
    sweep = dem.lab_sweep(cfg)
    t_sweep = time.perf_counter() - t0
    run = dem.cut(0.04, None, cfg)
    rate = bed.n_particles * run.n_steps * 5 / t_sweep
    tilth = dem.tilth_comparison(sweep)
    gates = dem.trends(sweep)
    print(
        f"{label}: {bed.n_particles} grains (bulk {bed.bulk_density_kg_per_m3:,.0f} kg/m3), "
        f"pack {t_pack:.1f} s, 5 passes x {run.n_steps:,} steps in {t_sweep:.1f} s "
        f"-> {rate:,.0f} grain-steps/s"
    )
    print(
        f"    3x4 cm draft {float(run.draft_n(0.03)):.1f} N; area ratio "
        f"{tilth['dem_area_ratio']:.2f} (paper 13), draft ratio {tilth['dem_draft_ratio']:.3f} "
        f"(paper 0.5), per-area ratio {tilth['dem_per_area_ratio']:.2f}; gates "
        f"{sum(gates.values())}/{len(gates)}"
    )
    return {"grain_steps_per_s": rate, **tilth}


def main() -> dict[str, dict[str, float]]:
    chapter = dem.DemConfig()
    spec = replace(chapter, bin_length_m=0.30, tool_speed_m_per_s=0.1, travel_m=0.15)
    return {"chapter": _sweep(chapter, "chapter"), "spec": _sweep(spec, "spec pass")}


if __name__ == "__main__":
    main()
