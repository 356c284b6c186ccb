"""Benchmark of the nonlinear p–y pile solver (ctlib.verification.s7_pile.model, chapter 13).

Run with ``.venv/bin/python benchmarks/bench_pile.py``. Prints the wall time of one
serviceability capacity (displacement-controlled Newton, N = 100 and N = 400), the rate of a
batched pushover (head deflections per second, one Newton system for the whole batch), one
load-controlled solve, the linear Hetényi check at N = 1200, and the whole study
(:func:`ctlib.verification.s7_pile.run` and its summary, as chapter 13 calls it).
"""

from __future__ import annotations

import time

import numpy as np

from ctlib.verification import s7_pile
from ctlib.verification.s7_pile import model as pile


def _best(func, repeats: int = 5) -> float:
    best = np.inf
    for _ in range(repeats):
        t0 = time.perf_counter()
        func()
        best = min(best, time.perf_counter() - t0)
    return best


def main(repeats: int = 5) -> dict[str, float]:
    y0 = np.linspace(0.5e-3, 0.05, 200)
    out = {
        "capacity_n100_ms": 1e3 * _best(lambda: pile.head_capacity_n("loose"), repeats),
        "capacity_n400_ms": 1e3
        * _best(lambda: pile.head_capacity_n("loose", n_elements=400), repeats),
        "pushover_200_ms": 1e3
        * _best(lambda: pile.pushover(y0, "medium_dense", fixed_head=True), repeats),
        "load_solve_ms": 1e3 * _best(lambda: pile.solve_head_load(4000.0, "loose"), repeats),
        "hetenyi_n1200_ms": 1e3 * _best(pile.hetenyi_check, repeats),
        "study_ms": 1e3 * _best(lambda: s7_pile.run().summary(), min(repeats, 3)),
    }
    out["pushover_points_per_s"] = 200 / (out["pushover_200_ms"] / 1e3)
    return out


if __name__ == "__main__":
    for name, value in main().items():
        print(f"{name:>24}: {value:,.1f}")
