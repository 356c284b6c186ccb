"""Benchmark of the chunked large studies (ctlib.large_study): wall time and memory.

Run with ``.venv/bin/python benchmarks/bench_large_study.py [--sobol-n 2**20] [--mc-n 10**7]
[--workers N | --scheduler ADDRESS] [--chunk 65536]`` under ``/usr/bin/time -v`` for the peak
resident memory of the whole process (``Maximum resident set size``; with ``--workers`` the
workers are separate processes: their peak is each chunk's, see the printed ceiling). Prints
the wall time of each run, the model evaluations per second and the stated memory ceiling of
one chunk (``large_study.memory_ceiling_bytes``).
"""

from __future__ import annotations

import argparse
import time

from ctlib import large_study


def _count(text: str) -> int:
    """An integer written as ``1000000``, ``10**7`` or ``2**20``."""
    base, _, power = text.partition("**")
    return int(base) ** int(power) if power else int(text)


def main() -> None:
    parser = argparse.ArgumentParser()
    parser.add_argument("--sobol-n", type=_count, default=2**20)
    parser.add_argument("--mc-n", type=_count, default=0)
    parser.add_argument("--chunk", type=int, default=large_study.CHUNK_ROWS)
    parser.add_argument("--workers", type=int, default=None)
    parser.add_argument("--scheduler", default=None)
    args = parser.parse_args()
    where = dict(workers=args.workers, scheduler=args.scheduler)
    ceiling = large_study.memory_ceiling_bytes(args.chunk)
    print(f"chunk {args.chunk} rows: stated ceiling {ceiling / 1e6:.1f} MB per worker")
    if args.sobol_n:
        t0 = time.perf_counter()
        res = large_study.sobol_large(n_base=args.sobol_n, chunk_rows=args.chunk, **where)
        wall = time.perf_counter() - t0
        print(
            f"sobol n_base {args.sobol_n}: {res.n_evaluations} evaluations in {wall:.1f} s "
            f"({res.n_evaluations / wall:.3g} /s) on {res.engine['kind']} "
            f"({res.engine['n_workers']} workers)"
        )
        print(res.ranked("throughput").head(5).round(4).to_string())
    if args.mc_n:
        t0 = time.perf_counter()
        mc = large_study.monte_carlo_large(n=args.mc_n, chunk_rows=args.chunk, **where)
        wall = time.perf_counter() - t0
        print(f"monte carlo n {args.mc_n}: {wall:.1f} s ({args.mc_n / wall:.3g} /s)")
        print(mc.stats.round(3).to_string())


if __name__ == "__main__":
    main()
