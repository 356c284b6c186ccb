"""Benchmark of the 2-D DEM step: the numba kernel against the numpy reference.

Run with ``.venv/bin/python benchmarks/bench_dem_kernel.py [repeats]``. On the chapter's bed
(default :class:`~ctlib.verification.s3_soil_tool.dem2d.DemConfig`, seed 20260413) it times
the 4 cm blade pass (``dem2d._cut`` uncached) with the kernel off and on, ``repeats`` times
each (default 5, alternating), and prints min/median/max grain-steps per wall-clock second of
both paths, the median per CPU second of the process (steadier on a shared machine), the
speed-up of the medians and whether the two passes are bit-identical. The compile (or
the load from numba's cache) is done before the timing.
"""

from __future__ import annotations

import statistics
import sys
import time
from dataclasses import fields

import numpy as np

from ctlib.verification.s3_soil_tool import dem2d as dem

DEPTH_M = 0.04


def _pass(kernel_on: bool) -> tuple[float, float, dem.CutResult]:
    """One uncached 4 cm pass on the chapter's bed; (wall s, CPU s, result)."""
    compiled = dem._step_compiled
    if not kernel_on:
        dem._step_compiled = lambda: None
    try:
        cfg = dem.DemConfig()
        t0, c0 = time.perf_counter(), time.process_time()
        res = dem._cut.__wrapped__(cfg, dem.DEFAULT_SEED, DEPTH_M, cfg.friction)
        return time.perf_counter() - t0, time.process_time() - c0, res
    finally:
        dem._step_compiled = compiled


def _identical(a: dem.CutResult, b: dem.CutResult) -> bool:
    return all(
        np.array_equal(getattr(a, f.name), getattr(b, f.name)) for f in fields(dem.CutResult)
    )


def main(repeats: int = 5) -> dict[str, float]:
    bed = dem.pack_bed()  # packed with the kernel (the bed is the same either way)
    dem._step_compiled()
    _pass(True)  # compile, or load from numba's cache
    times: dict[str, list[float]] = {"numpy": [], "numba": []}
    cpu: dict[str, list[float]] = {"numpy": [], "numba": []}
    results: dict[str, dem.CutResult] = {}
    for _ in range(repeats):
        for label, on in (("numpy", False), ("numba", True)):
            t, c, res = _pass(on)
            times[label].append(t)
            cpu[label].append(c)
            results[label] = res
    n_steps = results["numpy"].n_steps
    grain_steps = bed.n_particles * n_steps
    out: dict[str, float] = {}
    print(f"chapter bed: {bed.n_particles} grains, {DEPTH_M * 100:.0f} cm pass of {n_steps} steps")
    for label, ts in times.items():
        rates = sorted(grain_steps / t for t in ts)
        med = statistics.median(rates)
        per_cpu = grain_steps / statistics.median(cpu[label])
        out[f"{label}_grain_steps_per_s"] = med
        out[f"{label}_grain_steps_per_cpu_s"] = per_cpu
        print(
            f"  {label}: grain-steps/s min {rates[0]:,.0f} median {med:,.0f} max "
            f"{rates[-1]:,.0f} ({1e6 * statistics.median(ts) / n_steps:.1f} us/step, "
            f"{repeats} runs); per CPU second {per_cpu:,.0f}"
        )
    out["speed_up"] = out["numba_grain_steps_per_s"] / out["numpy_grain_steps_per_s"]
    same = _identical(results["numpy"], results["numba"])
    print(f"  speed-up {out['speed_up']:.1f}x; bit-identical passes: {same}")
    return out


if __name__ == "__main__":
    main(int(sys.argv[1]) if len(sys.argv) > 1 else 5)
