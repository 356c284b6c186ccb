"""Benchmark of the uncertainty and envelope chapters.

Run with ``.venv/bin/python benchmarks/bench_uncertainty.py``. Times, best of a few runs:

* the full Saltelli design of problem A (N = 256, D = 20, second order on: 10 752 rows)
  turned into one parameter set and evaluated in one ``screening.evaluate`` call;
* the SALib analysis of the four targets (bootstrap of 100 resamples each);
* the 1000-sample Monte Carlo;
* the 60 x 60 = 3600-cell operating envelope (screening, harvest, demand, both NPV frames
  and the discounted payback). Targets: well under 1 s for the design and the envelope.
"""

from __future__ import annotations

import time
from collections.abc import Callable

from SALib.sample import sobol as sobol_sample

from ctlib import envelope, uncertainty


def _best(func: Callable[[], object], repeats: int) -> float:
    timings = []
    for _ in range(repeats):
        t0 = time.perf_counter()
        func()
        timings.append(time.perf_counter() - t0)
    return min(timings)


def main(repeats: int = 5) -> dict[str, float]:
    problem = uncertainty.problem("A")
    design = sobol_sample.sample(
        problem.salib(), 256, calc_second_order=True, scramble=True, seed=uncertainty.SOBOL_SEED
    )
    out = {
        "sobol_rows": float(design.shape[0]),
        "sobol_evaluate_s": _best(lambda: problem.evaluate(design), repeats),
        "sobol_full_analysis_s": _best(uncertainty.sobol_analysis, max(1, repeats // 2)),
        "monte_carlo_s": _best(uncertainty.monte_carlo, repeats),
        "envelope_s": _best(envelope.sweep, repeats),
    }
    print(
        f"Sobol design ({design.shape[0]:,} rows) evaluated in {out['sobol_evaluate_s'] * 1e3:.1f} ms; "
        f"full Sobol study (sample + 4 analyses) {out['sobol_full_analysis_s']:.2f} s; "
        f"Monte Carlo n = 1000 {out['monte_carlo_s'] * 1e3:.1f} ms; "
        f"envelope 3600 cells {out['envelope_s'] * 1e3:.1f} ms"
    )
    return out


if __name__ == "__main__":
    main()
