"""Benchmark of the S1 depth-control models (ctlib.verification.s1_depth.model).

Run with ``.venv/bin/python benchmarks/bench_depth_control.py``. Times the fig:f24 envelope
(9 × 8 cells, 2 s of stone strike at dt = 1e-4 s) in one vectorised time loop against one
simulation per cell, a fine 40 × 40 envelope, one MPC run and the 5 s velocity-Verlet energy
check of the lumped cable. Rates are cell-steps per second.
"""

from __future__ import annotations

import time

import numpy as np

from ctlib.verification import cable_model
from ctlib.verification.s1_depth import model as dc


def _timed(func) -> tuple[float, object]:
    t0 = time.perf_counter()
    out = func()
    return time.perf_counter() - t0, out


def main() -> dict[str, float]:
    n0, bw = dc.ENVELOPE_RESERVE_N, dc.ENVELOPE_BANDWIDTH_HZ
    steps = 20_000
    t_vec, env = _timed(lambda: dc.envelope(n0, bw))

    def per_cell() -> np.ndarray:
        return np.array(
            [
                [
                    float(dc.simulate(dc.carriage_plant(a, b), "stone", "pid").peak_error_m)
                    for b in bw
                ]
                for a in n0
            ]
        )

    t_cell, peaks = _timed(per_cell)
    assert np.allclose(peaks, env.peak_error_m, rtol=1e-12, atol=0)
    fine_n0 = np.linspace(1000.0, 3000.0, 40)
    fine_bw = np.geomspace(0.5, 20.0, 40)
    t_fine, _ = _timed(lambda: dc.envelope(fine_n0, fine_bw))
    t_mpc, _ = _timed(lambda: dc.simulate(dc.carriage_plant(), "stone", "mpc", duration_s=3.0))
    cable_model.cable_energy_check.cache_clear()
    t_energy, _ = _timed(cable_model.cable_energy_check)
    out = {
        "envelope_9x8_vectorised_s": t_vec,
        "envelope_9x8_per_cell_s": t_cell,
        "vectorised_speedup": t_cell / t_vec,
        "envelope_40x40_s": t_fine,
        "envelope_40x40_cell_steps_per_s": 1600 * steps / t_fine,
        "mpc_stone_3s_s": t_mpc,
        "cable_energy_check_5s_s": t_energy,
    }
    for key, value in out.items():
        print(f"{key:36s} {value:12.4g}")
    return out


if __name__ == "__main__":
    main()
