"""Benchmark of the coverage planner: η of 50 fields x 12 orientations x 4 spans.

Run with ``.venv/bin/python benchmarks/bench_layout.py``. The whole grid (2400 strip
decompositions) is one vectorised shapely pass; the target is well under 2 s.
"""

from __future__ import annotations

import logging
import time

import numpy as np

from ctlib import fields_io, layout

SPANS_M = (30.0, 50.0, 75.0, 100.0)


def main(repeats: int = 5) -> dict[str, float]:
    logging.disable(logging.WARNING)  # the five corpus repairs are expected
    fields = fields_io.corpus()
    timings = []
    for _ in range(repeats):
        t0 = time.perf_counter()
        grid = layout.eta_grid(fields, layout.ANGLES_DEG, SPANS_M)
        timings.append(time.perf_counter() - t0)
    n = grid.eta.size
    best_s = min(timings)
    result = {
        "decompositions": n,
        "best_s": best_s,
        "median_s": float(np.median(timings)),
        "decompositions_per_s": n / best_s,
        "pieces": int(grid.pieces.sum()),
    }
    print(
        f"eta grid {grid.eta.shape} = {n} decompositions ({result['pieces']} pieces): "
        f"best {best_s:.3f} s, median {result['median_s']:.3f} s over {repeats} runs, "
        f"{result['decompositions_per_s']:,.0f} decompositions/s"
    )
    return result


if __name__ == "__main__":
    main()
