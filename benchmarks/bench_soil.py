"""Benchmark of the D497.7 Monte Carlo: ``soil.sample_drafts`` for the two-library run.

Run with ``.venv/bin/python benchmarks/bench_soil.py``. One run draws 5 000 operating points
for each of the 10 co-designed implements and their 10 conventional partners (100 000 draft
evaluations) from a fresh seeded Generator; the rate printed is draft samples per second,
sampling, evaluation and percentiles included.
"""

from __future__ import annotations

import time

from ctlib import soil


def main(n: int = soil.DEFAULT_SAMPLES, repeats: int = 5) -> dict[str, float]:
    timings = []
    for r in range(repeats):
        t0 = time.perf_counter()
        s = soil.sample_drafts("library", seed=r, n=n)
        s.percentiles()
        timings.append(time.perf_counter() - t0)
    best = min(timings)
    total = float(s.draft_n.size)
    out = {"samples": total, "best_s": best, "samples_per_s": total / best}
    print(
        f"soil.sample_drafts('library'): {len(s.implement)} implements x {n:,} samples in "
        f"{best * 1e3:.1f} ms (best of {repeats}) -> {out['samples_per_s']:,.0f} samples/s"
    )
    return out


if __name__ == "__main__":
    main()
