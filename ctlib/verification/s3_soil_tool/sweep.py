"""Run the S3 sweep and write it as a versioned artefact.

    python -m ctlib.verification.s3_soil_tool.sweep --out data/dem3d/ [--reduced] [--force]
        [--jobs N]

Writes, atomically (temporary file then rename), into ``--out``:

* ``runs.csv`` - one row per blade pass (width, depth, friction, draft, its standard
  deviation, disturbed area, the wedge's values for the same tool, particles, steps, wall time);
* ``bed.csv`` - bed statistics (particles, bulk density, solid fraction, core solid fraction,
  time step, packing wall time);
* ``manifest.json`` - engine and version, config and its hash, seed, wall time, the runs it
  holds and ``complete`` (false while the sweep is still running: the files are rewritten
  after every pass, so an interrupted sweep leaves an honest partial artefact).

Refuses to write into a folder that already holds an artefact unless ``--force``.
A tqdm progress bar goes to stderr. ``--jobs N`` runs the passes in ``N`` worker processes
(the passes of one bed are independent: each worker is handed the packed bed and computes
its passes exactly as the serial sweep does); the passes are gathered in their original
order, so the artefact is the same for any ``N`` except the wall times.
"""

from __future__ import annotations

import argparse
import concurrent.futures
import dataclasses
import json
import multiprocessing
import os
import platform
import sys
import tempfile
import time
from collections.abc import Iterator
from pathlib import Path

import numpy as np
import pandas as pd
from tqdm import tqdm

from ctlib.errors import ParameterError
from ctlib.rng import check_seed
from ctlib.verification.s3_soil_tool import engine, study

FILES = ("runs.csv", "bed.csv", "manifest.json")


def _atomic_write(path: Path, text: str) -> None:
    fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.", suffix=".tmp")
    try:
        with os.fdopen(fd, "w", encoding="utf-8", newline="") as fh:
            fh.write(text)
        os.chmod(tmp, 0o644)  # mkstemp makes the file private; the artefact is for everyone
        os.replace(tmp, path)
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise


def _write(
    out: Path,
    cfg: study.Config,
    seed: int,
    bed: study.Bed,
    runs: list,
    n_cases: int,
    wall_s: float,
    jobs: int = 1,
    core_solid_fraction: float | None = None,
) -> None:
    """Write the artefact of ``runs`` (of ``n_cases`` planned) into ``out``, atomically.

    ``core_solid_fraction`` is the bed's
    :meth:`~ctlib.verification.s3_soil_tool.study.Bed.core_solid_fraction` when the caller
    has it (:func:`main` computes it once for its many writes); None computes it here.
    """
    if core_solid_fraction is None:
        core_solid_fraction = bed.core_solid_fraction()
    res = study.Result(cfg, seed, bed, tuple(runs), wall_s)
    frame = res.frame()
    _atomic_write(out / "runs.csv", frame.to_csv(index=False, float_format="%.6g"))
    bed_row = pd.DataFrame(
        [
            {
                "n_particles": bed.n_particles,
                "bulk_density_kg_per_m3": bed.bulk_density_kg_per_m3,
                "solid_fraction": bed.solid_fraction,
                "core_solid_fraction": core_solid_fraction,
                "time_step_s": cfg.time_step_s(),
                "pack_wall_time_s": bed.wall_time_s,
            }
        ]
    )
    _atomic_write(out / "bed.csv", bed_row.to_csv(index=False, float_format="%.6g"))
    manifest = {
        "artefact": "S3 3-D soft-sphere DEM sweep (models.md section 24)",
        "complete": len(runs) == n_cases,
        "runs_done": len(runs),
        "runs_planned": n_cases,
        "engine": "ctlib.verification.s3_soil_tool.engine (numba soft-sphere kernel)",
        "engine_version": f"numba {engine.numba_version()}",
        "python": platform.python_version(),
        "machine": platform.machine(),
        "config_sha256_16": cfg.digest(),
        "config": dataclasses.asdict(cfg),
        "seed": seed,
        "wall_time_s": round(wall_s, 1),
        "jobs": jobs,
        "written_utc": time.strftime("%Y-%m-%dT%H:%M:%SZ", time.gmtime()),
        "command": "python -m ctlib.verification.s3_soil_tool.sweep " + " ".join(sys.argv[1:]),
    }
    if len(runs) == n_cases:
        summary = res.summary()
        manifest["summary"] = {
            k: (v if not isinstance(v, float) else round(v, 6)) for k, v in summary.items()
        }
    _atomic_write(out / "manifest.json", json.dumps(manifest, indent=2, default=str) + "\n")


def _passes(
    bed: study.Bed, todo: list[tuple[float, float, float]], jobs: int
) -> Iterator[tuple[int, study.CutResult]]:
    """Yield ``(index, pass)`` for every case of ``todo``, serially or in a process pool.

    With ``jobs > 1`` the passes come in the order they finish; the caller orders them.
    """
    cfg, seed = bed.config, bed.seed
    if jobs == 1:
        for k, (w, d, mu) in enumerate(todo):
            yield k, study.cut(w, d, mu, cfg, seed)
        return
    # spawn: fresh interpreters that load the compiled kernel from numba's cache (no fork of
    # a process that holds compiled code and threads)
    ctx = multiprocessing.get_context("spawn")
    with concurrent.futures.ProcessPoolExecutor(max_workers=jobs, mp_context=ctx) as pool:
        futures = {
            pool.submit(study.cut_bed, bed, w, d, mu): k for k, (w, d, mu) in enumerate(todo)
        }
        try:
            for fut in concurrent.futures.as_completed(futures):
                yield futures[fut], fut.result()
        except BaseException:
            for fut in futures:
                fut.cancel()
            raise


def main(argv: list[str] | None = None, *, config: study.Config | None = None) -> int:
    """Command-line entry point; returns the exit status.

    Parameters
    ----------
    argv : list of str, optional
        The command-line arguments (default ``sys.argv[1:]``).
    config : Config, optional
        For a caller in Python: sweep this configuration instead of the spec's (or, with
        ``--reduced``, the CI bed's); the manifest records it as it records any other. A
        tiny bed lets a test check what does not depend on the bed's size.

    Raises
    ------
    ctlib.errors.ParameterError
        For a ``config`` that is not a :class:`~ctlib.verification.s3_soil_tool.study.Config`.
    """
    if config is not None and not isinstance(config, study.Config):
        raise ParameterError(f"config: got {type(config).__name__}; a Config is required")
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", required=True, type=Path, help="output folder")
    ap.add_argument("--reduced", action="store_true", help="the CI bed (Config.reduced())")
    ap.add_argument("--seed", type=int, default=study.DEFAULT_SEED)
    ap.add_argument("--force", action="store_true", help="overwrite an existing artefact")
    ap.add_argument(
        "--jobs", type=int, default=1, help="worker processes for the passes (default 1)"
    )
    args = ap.parse_args(argv)
    out: Path = args.out
    max_jobs = os.cpu_count() or 1
    if not 1 <= args.jobs <= max_jobs:
        print(f"--jobs: got {args.jobs}; allowed 1 to {max_jobs} (the CPUs)", file=sys.stderr)
        return 2
    existing = [f for f in FILES if (out / f).exists()]
    if existing and not args.force:
        print(
            f"{out}: already holds {', '.join(existing)}; pass --force to overwrite",
            file=sys.stderr,
        )
        return 2
    if config is not None:
        cfg = config
    else:
        cfg = study.Config.reduced() if args.reduced else study.Config()
    try:
        seed = check_seed(args.seed)
    except ParameterError as exc:
        print(exc, file=sys.stderr)
        return 2
    out.mkdir(parents=True, exist_ok=True)
    todo = study.cases(cfg)
    jobs = min(args.jobs, len(todo))
    t0 = time.perf_counter()
    bar = tqdm(total=len(todo) + 1, desc="S3 DEM", unit="pass", file=sys.stderr)
    bar.set_postfix_str("packing the bed")
    bed = study.pack_bed(cfg, seed)
    bar.update(1)
    core = bed.core_solid_fraction()  # once: the bed is the same in every write below
    done: dict[int, study.CutResult] = {}
    _write(out, cfg, seed, bed, [], len(todo), time.perf_counter() - t0, args.jobs, core)
    bar.set_postfix_str(f"{len(todo)} passes on {jobs} process(es)")
    for k, res in _passes(bed, todo, jobs):
        done[k] = res
        runs = [done[i] for i in sorted(done)]  # the original order (a partial artefact too)
        _write(out, cfg, seed, bed, runs, len(todo), time.perf_counter() - t0, args.jobs, core)
        w, d, mu = todo[k]
        bar.set_postfix_str(f"done w {100 * w:.1f} cm, d {100 * d:.0f} cm, mu {mu:.1f}")
        bar.update(1)
    bar.close()
    print(
        f"wrote {out} ({len(done)} passes, {np.round(time.perf_counter() - t0)} s)", file=sys.stderr
    )
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
