"""Benchmark of the screening model: ``screening.evaluate`` on 10^6 parameter sets.

Run with ``make bench`` (or ``.venv/bin/python benchmarks/bench_evaluate.py``). A million
designs drawn from the 20-parameter uncertainty problem A are one parameter set of array
fields and one vectorised call; the rate printed is designs per second (validation of the
parameter set included, sampling excluded).
"""

from __future__ import annotations

import time

import numpy as np

from ctlib import screening, uncertainty

N_DESIGNS = 1_000_000


def main(n: int = N_DESIGNS, repeats: int = 3) -> dict[str, float]:
    problem = uncertainty.problem("A")
    samples = problem.sample_uniform(n, seed=uncertainty.MC_SEED)
    timings_eval, timings_total = [], []
    for _ in range(repeats):
        t0 = time.perf_counter()
        p = problem.to_params(samples)
        t1 = time.perf_counter()
        result = screening.evaluate(p)
        t2 = time.perf_counter()
        timings_eval.append(t2 - t1)
        timings_total.append(t2 - t0)
    best_eval, best_total = min(timings_eval), min(timings_total)
    out = {
        "designs": float(n),
        "evaluate_best_s": best_eval,
        "total_best_s": best_total,
        "designs_per_s": n / best_total,
        "evaluate_designs_per_s": n / best_eval,
        "median_throughput_dec_per_day": float(np.median(result.decares_per_day)),
    }
    print(
        f"screening.evaluate on {n:,} designs: evaluate {best_eval:.3f} s, with parameter "
        f"validation {best_total:.3f} s (best of {repeats}) -> {out['designs_per_s']:,.0f} "
        f"designs/s ({out['evaluate_designs_per_s']:,.0f}/s for the model alone)"
    )
    return out


if __name__ == "__main__":
    main()
