"""Benchmark of the cable-safety models: snap-back and galloping on 10^6 points, the FD wave check.

Run with ``.venv/bin/python benchmarks/bench_cable_safety.py``. Prints points per second of the
vectorised snap-back velocity + exclusion radius and of the galloping onset over 10^6 tensions
(validation included), and the wall time of the finite-difference wave check at the chapter's
grid (dx = 0.05 m) and at a grid twice as fine (the cache is bypassed).
"""

from __future__ import annotations

import time

import numpy as np

from ctlib.physics.cables import DESIGN_CABLE, cable
from ctlib.verification import cable_model
from ctlib.verification.s2_cable import model as cs

N_POINTS = 1_000_000


def main(n: int = N_POINTS, repeats: int = 3) -> dict[str, float]:
    rope = cable(DESIGN_CABLE)
    tension = np.linspace(100.0, 20_000.0, n)
    best = {"snap_back": np.inf, "galloping": np.inf}
    for _ in range(repeats):
        t0 = time.perf_counter()
        v = cs.snap_back_velocity_m_s(tension, rope.axial_stiffness_n, rope.mass_kg_per_m)
        cs.exclusion_radius_m(v, 50.0)
        t1 = time.perf_counter()
        cs.galloping_onset_m_s(tension)
        t2 = time.perf_counter()
        best["snap_back"] = min(best["snap_back"], t1 - t0)
        best["galloping"] = min(best["galloping"], t2 - t1)
    out = {f"{k}_points_per_s": n / s for k, s in best.items()}
    for k, s in best.items():
        print(f"{k:>10}: {s:.3f} s for {n:,} points -> {n / s:,.0f} points/s (best of {repeats})")
    for dx in (0.05, 0.025):
        cable_model._wave_check.cache_clear()
        t0 = time.perf_counter()
        check = cable_model.wave_check(dx_m=dx)
        wall = time.perf_counter() - t0
        out[f"wave_check_dx_{dx}_s"] = wall
        print(
            f"wave check dx={dx} m: {check.n_cells} cells x {check.n_steps} steps in "
            f"{1e3 * wall:.1f} ms, error {check.error_pct:.4f} %"
        )
    return out


if __name__ == "__main__":
    main()
