"""Benchmark of the S4 co-design sweep: the full chain on 10^6 achieved drafts.

Run with ``.venv/bin/python benchmarks/bench_codesign_robustness.py``. One
:func:`ctlib.verification.s4_codesign.model.run_sweep` call over a million evenly spaced drafts from the
reference to the conventional draft (screening model, tension balance, four auger counts and
two NPVs); the S7 capacities are solved once beforehand (cached) and excluded. The rate printed
is drafts per second, best of the repeats; the whole study (:func:`ctlib.verification.s4_codesign.run`
and its summary, as chapter 12 calls it) is timed beside it.
"""

from __future__ import annotations

import time

import numpy as np

from ctlib.verification import s4_codesign
from ctlib.verification.s4_codesign import model as cr

N_DRAFTS = 1_000_000


def main(n: int = N_DRAFTS, repeats: int = 3) -> dict[str, float]:
    cr.default_capacities_n()  # solve and cache the S7 p-y capacities outside the timing
    drafts_n = np.linspace(1800.0, cr.DRAFT_MAX_N, n)
    best = np.inf
    for _ in range(repeats):
        t0 = time.perf_counter()
        sweep = cr.run_sweep(drafts_n)
        best = min(best, time.perf_counter() - t0)
    assert sweep.draft_n.size == n
    rate = n / best
    print(f"run_sweep: {n:,} drafts in {best:.3f} s -> {rate:,.0f} drafts/s")
    study = np.inf
    for _ in range(repeats):
        t0 = time.perf_counter()
        s4_codesign.run().summary()
        study = min(study, time.perf_counter() - t0)
    print(f"s4_codesign.run().summary(): {1e3 * study:.1f} ms")
    return {"run_sweep_drafts_per_s": rate, "study_ms": 1e3 * study}


if __name__ == "__main__":
    main()
