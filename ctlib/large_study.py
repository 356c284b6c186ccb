"""Large uncertainty studies in bounded memory: Monte Carlo and Sobol indices at 10^7 samples.

:mod:`ctlib.uncertainty` holds the whole sample and every output in memory (SALib's
``sobol.analyze`` needs the full output vector). That stops well before 10^7 samples: with
second order on, SALib's Saltelli design of N = 10^7 base rows and D = 20 parameters has
``N (2 D + 2)`` = 4.2e8 rows, so the output vector alone is 3.4 GB per target, the sample
matrix 67 GB, and the bootstrap draws another ``N x num_resamples`` index array (8 GB). This
module evaluates the same models chunk by chunk and keeps only running sums:

* **Monte Carlo** (:func:`monte_carlo_large`): the sample is exactly the rows of
  :meth:`ctlib.uncertainty.UncertainProblem.sample_uniform` (same seed, same stream: each
  chunk jumps the PCG64 stream to its rows with ``advance``), so any chunking draws the same
  numbers. Per target the chunks accumulate the count, shifted sums of ``y`` and ``y^2``,
  the extremes and a histogram of :data:`MC_BINS` bins over a range fixed by a pilot of the
  first :data:`PILOT_ROWS` rows; percentiles are read from the histogram (resolution: one bin).
* **Sobol** (:func:`sobol_large`): first and total-order indices with the estimators of
  SALib's ``sobol.analyze`` (Saltelli et al. 2010): on the base matrices A, B and the matrices
  AB_j (A with column j from B), for outputs normalised by their mean m over all rows,

  ``S1_j = mean(B (AB_j - A)) / V``, ``ST_j = mean((A - AB_j)^2) / (2 V)``,
  ``V = var([A; B])``, ``mean(B (AB_j - A))`` taken with ``B - m``;

  every term is a sum over the base rows, so chunks add up. The design is SALib's scrambled
  Sobol sequence with second order off (``N (D + 2)`` evaluations): each chunk regenerates its
  base rows with :class:`scipy.stats.qmc.Sobol` and ``fast_forward``, so at a size SALib can
  hold the indices equal SALib's on the same samples. Confidence intervals come from
  :data:`SOBOL_BATCHES` batches of consecutive base rows (batch means: ``z s / sqrt(K)``), not
  from SALib's bootstrap, which needs every output.

Memory: a chunk of ``c`` rows (``c`` base rows for Sobol) needs at most
:func:`memory_ceiling_bytes` on the worker, whatever the sample size; the submitting process
keeps ``K`` batch sums per target. The chunks run one after another in this process, or on
Dask (``workers=N`` for an embedded cluster, ``scheduler=ADDRESS`` or ``client=`` for an
existing one: see :mod:`ctlib.engine`). The results do not depend on where they ran: the
chunks are fixed by the sample size and ``chunk_rows``, and their sums are combined in
chunk order.

>>> res = sobol_large(ishigami_model, n_base=2**12, seed=1,
...                   problem=ISHIGAMI_PROBLEM, chunk_rows=2**10)
>>> res.indices["y"]["ST"].round(1).tolist()
[0.6, 0.4, 0.2]
"""

from __future__ import annotations

import contextlib
import functools
from collections.abc import Callable, Iterable, Iterator
from dataclasses import dataclass, field
from typing import Any, Literal

import numpy as np
import pandas as pd
from numpy.typing import NDArray

from ctlib import economics, engine, screening
from ctlib.errors import ParameterError
from ctlib.params import ReferenceParams
from ctlib.rng import check_seed
from ctlib.uncertainty import (
    MC_SEED,
    SOBOL_CONF_LEVEL,
    SOBOL_SEED,
    TARGETS,
    UncertainProblem,
    check_conf_level,
    problem,
)
from ctlib.validation import check_integer, check_params

__all__ = [
    "CHUNK_ROWS",
    "ISHIGAMI_INDICES",
    "ISHIGAMI_PROBLEM",
    "LARGE_TARGETS",
    "MC_BINS",
    "MODEL_BYTES_PER_ROW",
    "PILOT_ROWS",
    "SOBOL_BATCHES",
    "Bounds",
    "LargeMonteCarloResult",
    "LargeSobolResult",
    "ishigami_model",
    "memory_ceiling_bytes",
    "monte_carlo_large",
    "salib_memory_bytes",
    "screening_model",
    "sobol_large",
]

Array = NDArray[np.float64]

#: Rows evaluated by one call of the model (a chunk). [-]
CHUNK_ROWS = 2**16
#: Rows of the pilot that fixes each target's shift and histogram range. [-]
PILOT_ROWS = 4096
#: Histogram bins of a Monte Carlo target (over three times the pilot's range). [-]
MC_BINS = 8192
#: Batches of consecutive base rows behind the Sobol confidence intervals. [-]
SOBOL_BATCHES = 32
#: Working memory of one screening + economics evaluation per row, measured with tracemalloc
#: (ctlib 0.1.0, 65 536 rows: 40 MB, i.e. about 610 B a row, plus margin). [B]
MODEL_BYTES_PER_ROW = 800


@dataclass(frozen=True)
class LargeTarget:
    """An output of the large studies: a key, a label with unit, and how it is computed."""

    key: str
    label: str
    field: str | None
    """Field of :class:`~ctlib.screening.ScreeningResult`, or None for an economics function."""


#: Targets of the large studies: the four of :data:`ctlib.uncertainty.TARGETS` and two of the
#: economic model (replacement-frame NPV and levelised cost, :mod:`ctlib.economics`).
LARGE_TARGETS: dict[str, LargeTarget] = {
    t.key: t
    for t in (
        *(LargeTarget(s.key, s.label, s.field) for s in TARGETS.values()),
        LargeTarget("npv", "NPV against the diesel tractor [EUR]", None),
        LargeTarget("lcoe", "Levelised cost of work [EUR/ha]", None),
    )
}

#: Model outputs: target key -> values, one per sample row.
Outputs = dict[str, Array]
Model = Callable[[Array], Outputs]


@dataclass(frozen=True)
class Bounds:
    """Independent uniform inputs of a model: names and bounds (a minimal problem)."""

    names: tuple[str, ...]
    lower: tuple[float, ...]
    upper: tuple[float, ...]

    def __post_init__(self) -> None:
        """Check one name and finite bounds ``lower < upper`` per input."""
        if not (len(self.names) == len(self.lower) == len(self.upper)) or not self.names:
            raise ParameterError("problem: names, lower and upper need one entry per input")
        for n, lo, hi in zip(self.names, self.lower, self.upper, strict=True):
            if not (np.isfinite(lo) and np.isfinite(hi) and lo < hi):
                raise ParameterError(f"problem: {n}: bounds [{lo}, {hi}] need lower < upper")

    @property
    def num_vars(self) -> int:
        """Number of inputs D."""
        return len(self.names)

    @classmethod
    def of(cls, pr: UncertainProblem) -> Bounds:
        """The bounds of an :class:`~ctlib.uncertainty.UncertainProblem`."""
        return cls(tuple(pr.names), tuple(map(float, pr.lower)), tuple(map(float, pr.upper)))


#: The Ishigami test function's inputs: three uniforms on [-pi, pi].
ISHIGAMI_PROBLEM = Bounds(("x1", "x2", "x3"), (-np.pi,) * 3, (np.pi,) * 3)


def _ishigami_indices(a: float = 7.0, b: float = 0.1) -> pd.DataFrame:
    """Analytic S1 and ST of ``sin x1 + a sin^2 x2 + b x3^4 sin x1`` (Sobol & Levitan 1999)."""
    v1 = 0.5 * (1 + b * np.pi**4 / 5) ** 2
    v2 = a**2 / 8
    v13 = b**2 * np.pi**8 * (1 / 18 - 1 / 50)
    v = v1 + v2 + v13
    return pd.DataFrame(
        {"S1": [v1 / v, v2 / v, 0.0], "ST": [(v1 + v13) / v, v2 / v, v13 / v]},
        index=pd.Index(["x1", "x2", "x3"], name="parameter"),
    )


#: Analytic indices of the Ishigami function (a = 7, b = 0.1): S1 = 0.314, 0.442, 0;
#: ST = 0.558, 0.442, 0.244.
ISHIGAMI_INDICES = _ishigami_indices()


def ishigami_model(x: Array) -> Outputs:
    """The Ishigami function ``sin x1 + 7 sin^2 x2 + 0.1 x3^4 sin x1`` as target ``y``.

    A test model with known Sobol indices (:data:`ISHIGAMI_INDICES`).
    """
    x = np.asarray(x, dtype=float)
    return {
        "y": np.sin(x[:, 0]) + 7.0 * np.sin(x[:, 1]) ** 2 + 0.1 * x[:, 2] ** 4 * np.sin(x[:, 0])
    }


def _screening_outputs(
    pr: UncertainProblem,
    keys: tuple[str, ...],
    base: ReferenceParams | None,
    throughput_mode: str,
    x: Array,
) -> Outputs:
    p = pr.to_params(x, base)
    res = screening.evaluate(p, throughput_mode=throughput_mode)  # type: ignore[arg-type]
    out: Outputs = {}
    for key in keys:
        t = LARGE_TARGETS[key]
        if t.field is not None:
            y = getattr(res, t.field)
        elif key == "npv":
            y = economics.npv_replacement_eur(p)
        else:
            y = economics.lcoe_eur_per_ha(p)
        out[key] = np.asarray(y, dtype=float).reshape(-1)
    return out


def screening_model(
    prob: UncertainProblem | Literal["A", "B"] = "A",
    targets: Iterable[str] = tuple(LARGE_TARGETS),
    *,
    base: ReferenceParams | None = None,
    throughput_mode: Literal["energy", "min"] = "energy",
) -> tuple[Model, Bounds]:
    """The screening and economic models over an uncertainty problem, as a chunk model.

    Returns
    -------
    (callable, Bounds)
        ``model(x) -> {target: values}`` (picklable, so Dask workers can run it) and the
        problem's bounds.

    Raises
    ------
    ParameterError
        Unknown problem or target, an empty target list, or a bad ``base``.
    """
    pr = prob if isinstance(prob, UncertainProblem) else problem(prob)
    keys = tuple(dict.fromkeys(targets))
    if not keys:
        raise ParameterError("targets: need at least one target")
    for key in keys:
        if key not in LARGE_TARGETS:
            raise ParameterError(
                f"targets: got {key!r}; allowed values are {sorted(LARGE_TARGETS)}"
            )
    if base is not None:
        check_params("base", base)
    if throughput_mode not in ("energy", "min"):
        raise ParameterError(f"throughput_mode: got {throughput_mode!r}; allowed: energy, min")
    model = functools.partial(_screening_outputs, pr, keys, base, throughput_mode)
    return model, Bounds.of(pr)


def memory_ceiling_bytes(
    chunk_rows: int = CHUNK_ROWS,
    num_vars: int = 20,
    n_targets: int = len(LARGE_TARGETS),
    model_bytes_per_row: int = MODEL_BYTES_PER_ROW,
) -> int:
    """Upper bound of the memory one chunk needs on a worker, independent of the sample size.

    ``c (8 (2 D + 2 D + D) + 8 * 3 T + M)`` bytes for ``c`` rows: the base Sobol points
    (``2 D`` columns), the scaled A and B, one AB_j block, the outputs of A, B and AB_j for
    ``T`` targets, and the model's working memory ``M`` per row
    (:data:`MODEL_BYTES_PER_ROW`). A Monte Carlo chunk needs less (one ``D``-column block).
    [B]
    """
    c = check_integer("chunk_rows", chunk_rows, 1, 2**40)
    d = check_integer("num_vars", num_vars, 1, 10_000)
    t = check_integer("n_targets", n_targets, 1, 10_000)
    m = check_integer("model_bytes_per_row", model_bytes_per_row, 0, 2**40)
    return c * (8 * 5 * d + 8 * 3 * t + m)


def salib_memory_bytes(n_base: int, num_vars: int = 20, second_order: bool = True) -> dict:
    """Memory SALib's in-memory route needs for one target at ``n_base`` [B].

    Keys ``samples`` (the Saltelli matrix, ``N (2 D + 2) D`` float64), ``outputs`` (``N (2 D
    + 2)`` float64) and ``bootstrap_index`` (``N x 100`` int64 resample indices).
    """
    rows = n_base * ((2 if second_order else 1) * num_vars + 2)
    return {
        "samples": 8 * rows * num_vars,
        "outputs": 8 * rows,
        "bootstrap_index": 8 * n_base * 100,
    }


def _check_power_of_two(name: str, n: Any, minimum: int = 2) -> int:
    if isinstance(n, bool) or not isinstance(n, int | np.integer) or n < minimum or n & (n - 1):
        raise ParameterError(f"{name}: got {n!r}; expected a power of two >= {minimum}")
    return int(n)


@contextlib.contextmanager
def _engine(
    client: Any, scheduler: str | None, workers: int | None
) -> Iterator[tuple[Any, engine.EngineInfo]]:
    """The client to run on: the given one, a new one, or None (the in-process loop)."""
    if client is not None:
        if scheduler is not None or workers is not None:
            raise ParameterError("client: give a client, or scheduler/workers, not both")
        found = client.scheduler_info(n_workers=-1).get("workers", {})
        threads = sum(int(w.get("nthreads", 1)) for w in found.values())
        yield client, engine.EngineInfo("client", client.scheduler.address, len(found), threads)
    elif scheduler is None and workers is None:
        yield None, engine.LOCAL_LOOP
    else:
        if scheduler is None:  # the library uses a cluster only when asked (no environment)
            engine.check_workers(workers)
        with engine.dask_client(scheduler or None, workers, use_env=False) as (c, info):
            yield c, info


# ------------------------------------------------------------------------------ Monte Carlo


def _mc_rows(bounds: Bounds, n: int, seed: int, i0: int, i1: int) -> Array:
    """Rows ``i0:i1`` of ``UncertainProblem.sample_uniform(n, seed)``, drawn without the rest.

    Column ``j`` of that sample is the stream positions ``j n .. j n + n - 1`` of
    ``default_rng(seed)`` (one 64-bit draw a uniform); PCG64 jumps there with ``advance``.
    """
    x = np.empty((i1 - i0, bounds.num_vars))
    for j, (lo, hi) in enumerate(zip(bounds.lower, bounds.upper, strict=True)):
        bits = np.random.PCG64(seed)
        bits.advance(j * n + i0)
        x[:, j] = np.random.Generator(bits).uniform(lo, hi, i1 - i0)
    return x


def _mc_chunk(
    model: Model,
    bounds: Bounds,
    n: int,
    seed: int,
    i0: int,
    i1: int,
    shifts: dict[str, float],
    edges: dict[str, Array],
) -> dict[str, dict[str, Any]]:
    """Running sums of one Monte Carlo chunk (rows ``i0:i1``), per target."""
    out = model(_mc_rows(bounds, n, seed, i0, i1))
    sums = {}
    for key, y in out.items():
        _check_finite(key, y)
        e = edges[key]
        yc = y - shifts[key]
        hist, _ = np.histogram(y, bins=e)
        sums[key] = {
            "n": y.size,
            "sum": float(yc.sum()),
            "sumsq": float((yc * yc).sum()),
            "min": float(y.min()),
            "max": float(y.max()),
            "hist": hist.astype(np.int64),
            "under": int((y < e[0]).sum()),
            "over": int((y > e[-1]).sum()),
        }
    return sums


def _check_finite(key: str, y: Array) -> None:
    if not np.all(np.isfinite(y)):
        raise ParameterError(f"model: target {key!r} is not finite for some sample rows")


def _add(total: dict | None, part: dict) -> dict:
    if total is None:
        return {k: (v.copy() if isinstance(v, np.ndarray) else v) for k, v in part.items()}
    for k, v in part.items():
        if k == "min":
            total[k] = min(total[k], v)
        elif k == "max":
            total[k] = max(total[k], v)
        else:
            total[k] = total[k] + v
    return total


def _hist_percentile(s: dict, edges: Array, q: float) -> float:
    """The ``q`` percentile from a histogram (linear within the bin holding the rank)."""
    n = s["n"]
    rank = q / 100.0 * (n - 1)  # numpy's linear percentile sits at this order statistic
    counts = np.concatenate([[s["under"]], s["hist"], [s["over"]]]).astype(float)
    lefts = np.concatenate([[s["min"]], edges[:-1], [edges[-1]]])
    rights = np.concatenate([[edges[0]], edges[1:], [s["max"]]])
    cum = np.cumsum(counts)
    k = int(np.searchsorted(cum, rank + 0.5))  # the bin holding order statistic `rank`
    k = min(k, counts.size - 1)
    before = cum[k] - counts[k]
    frac = (rank + 0.5 - before) / counts[k] if counts[k] else 0.5
    return float(lefts[k] + frac * (rights[k] - lefts[k]))


@dataclass(frozen=True, eq=False)
class LargeMonteCarloResult:
    """A chunked Monte Carlo run: per-target moments, extremes and percentiles."""

    n: int
    seed: int
    chunk_rows: int
    engine: dict[str, Any]
    """What ran it (:class:`ctlib.engine.EngineInfo` as a dict)."""
    stats: pd.DataFrame
    """Index target; columns ``mean``, ``std``, ``min``, ``max``, ``p10``, ``p50``, ``p90``
    and ``resolution`` (the histogram's bin width: the percentiles' accuracy)."""
    histograms: dict[str, tuple[Array, Array]] = field(repr=False)
    """Per target ``(edges, counts)`` of the in-range values."""

    def percentile(self, key: str, q: float) -> float:
        """Any percentile ``q`` [%] of a target (to within ``resolution``)."""
        edges, counts = self.histograms[key]
        row = self.stats.loc[key]
        s = {
            "n": self.n,
            "hist": counts,
            "under": int(self._outside[key][0]),
            "over": int(self._outside[key][1]),
            "min": row["min"],
            "max": row["max"],
        }
        return _hist_percentile(s, edges, q)

    @property
    def _outside(self) -> dict[str, tuple[int, int]]:
        return self.stats.attrs["outside"]


def monte_carlo_large(
    model: Model | None = None,
    n: int = 10**7,
    seed: int = MC_SEED,
    *,
    problem: Bounds | None = None,
    chunk_rows: int = CHUNK_ROWS,
    client: Any = None,
    scheduler: str | None = None,
    workers: int | None = None,
) -> LargeMonteCarloResult:
    """Monte Carlo of a chunk model at ``n`` samples in bounded memory.

    The sample is, row for row, :meth:`~ctlib.uncertainty.UncertainProblem.sample_uniform`
    ``(n, seed)`` of the problem, whatever ``chunk_rows`` and the engine.

    Parameters
    ----------
    model : callable, optional
        ``model(x) -> {target: values}``; default: :func:`screening_model` on problem A
        (with ``problem`` its bounds).
    n : int
        Samples (>= 2).
    seed : int
        Seed of the uniform draw.
    problem : Bounds, optional
        Input bounds (required with a custom ``model``).
    chunk_rows : int
        Rows a chunk evaluates (memory: :func:`memory_ceiling_bytes`).
    client, scheduler, workers
        Where the chunks run (default: one after another in this process; see
        :mod:`ctlib.engine`).

    Returns
    -------
    LargeMonteCarloResult
    """
    model, bounds = _model_and_bounds(model, problem)
    if isinstance(n, bool) or not isinstance(n, int | np.integer) or n < 2:
        raise ParameterError(f"n: got {n!r}; expected an integer >= 2")
    n, seed = int(n), check_seed(seed)
    chunk_rows = _check_power_of_two("chunk_rows", chunk_rows)
    pilot = model(_mc_rows(bounds, n, seed, 0, min(n, PILOT_ROWS)))
    shifts, edges = {}, {}
    for key, y in pilot.items():
        _check_finite(key, y)
        lo, hi = float(y.min()), float(y.max())
        span = hi - lo if hi > lo else max(abs(lo), 1.0) * 1e-6
        shifts[key] = float(y.mean())
        edges[key] = np.linspace(lo - span, hi + span, MC_BINS + 1)
    tasks = [
        (model, bounds, n, seed, i0, min(i0 + chunk_rows, n), shifts, edges)
        for i0 in range(0, n, chunk_rows)
    ]
    totals: dict[str, dict | None] = dict.fromkeys(pilot)
    with _engine(client, scheduler, workers) as (c, info):
        for part in engine.map_ordered(_mc_chunk, tasks, c, key_prefix="ctlib-mc"):
            for key, s in part.items():
                totals[key] = _add(totals[key], s)
    rows, hists, outside = {}, {}, {}
    for key, s in totals.items():
        assert s is not None
        mean_c = s["sum"] / n
        var = max(s["sumsq"] / n - mean_c**2, 0.0) * n / (n - 1)
        rows[key] = {
            "mean": shifts[key] + mean_c,
            "std": float(np.sqrt(var)),
            "min": s["min"],
            "max": s["max"],
            **{f"p{q}": _hist_percentile(s, edges[key], q) for q in (10, 50, 90)},
            "resolution": float(edges[key][1] - edges[key][0]),
        }
        hists[key] = (edges[key], s["hist"])
        outside[key] = (s["under"], s["over"])
    stats = pd.DataFrame.from_dict(rows, orient="index").rename_axis("target")
    stats.attrs["outside"] = outside
    return LargeMonteCarloResult(n, seed, chunk_rows, info.as_dict(), stats, hists)


def _model_and_bounds(model: Model | None, problem: Bounds | None) -> tuple[Model, Bounds]:
    if model is None:
        if problem is not None:
            raise ParameterError("problem: give it with a custom model (default: problem A)")
        return screening_model("A")
    if not callable(model):
        raise ParameterError(f"model: expected a callable x -> {{target: values}}, got {model!r}")
    if not isinstance(problem, Bounds):
        raise ParameterError(f"problem: expected ctlib.large_study.Bounds, got {problem!r}")
    return model, problem


# ------------------------------------------------------------------------------------ Sobol

_SOBOL_KEYS = ("n", "sa", "sb", "saa", "sbb", "sall", "u", "d", "t")


def _sobol_base(bounds: Bounds, seed: int, i0: int, i1: int) -> tuple[Array, Array]:
    """Scaled A and B of base rows ``i0:i1`` of SALib's scrambled Sobol design (same seed)."""
    from scipy.stats import qmc

    d = bounds.num_vars
    sobol = qmc.Sobol(d=2 * d, scramble=True, seed=seed)  # as SALib.sample.sobol.sample
    if i0:
        sobol.fast_forward(i0)
    base = sobol.random(i1 - i0)
    lo, hi = np.asarray(bounds.lower), np.asarray(bounds.upper)
    return base[:, :d] * (hi - lo) + lo, base[:, d:] * (hi - lo) + lo


def _sobol_chunk(
    model: Model, bounds: Bounds, seed: int, i0: int, i1: int, shifts: dict[str, float]
) -> tuple[int, dict[str, dict[str, Any]]]:
    """Running sums of the Sobol estimators over base rows ``i0:i1``, per target."""
    a_x, b_x = _sobol_base(bounds, seed, i0, i1)
    ya, yb = model(a_x), model(b_x)
    sums: dict[str, dict[str, Any]] = {}
    for key in ya:
        a, b = ya[key] - shifts[key], yb[key] - shifts[key]
        _check_finite(key, a)
        _check_finite(key, b)
        sums[key] = {
            "n": a.size,
            "sa": float(a.sum()),
            "sb": float(b.sum()),
            "saa": float(a @ a),
            "sbb": float(b @ b),
            "sall": float(a.sum() + b.sum()),
            "u": np.empty(bounds.num_vars),
            "d": np.empty(bounds.num_vars),
            "t": np.empty(bounds.num_vars),
        }
    for j in range(bounds.num_vars):
        ab_x = a_x.copy()
        ab_x[:, j] = b_x[:, j]
        yab = model(ab_x)
        for key, s in sums.items():
            a, b = ya[key] - shifts[key], yb[key] - shifts[key]
            ab = yab[key] - shifts[key]
            _check_finite(key, ab)
            diff = ab - a
            s["u"][j] = float(b @ diff)
            s["d"][j] = float(diff.sum())
            s["t"][j] = float(diff @ diff)
            s["sall"] += float(ab.sum())
    return i0, sums


def _indices(s: dict[str, Any], num_vars: int) -> tuple[Array, Array]:
    """S1 and ST from summed estimator terms (SALib's normalisation by the overall mean)."""
    n = s["n"]
    m = s["sall"] / (n * (num_vars + 2))  # mean of every output row, shifted
    var = (s["saa"] + s["sbb"]) / (2 * n) - ((s["sa"] + s["sb"]) / (2 * n)) ** 2
    if not var > 0:
        raise ParameterError("model: a target is constant over the problem; no Sobol index")
    s1 = (s["u"] - m * s["d"]) / n / var
    st = 0.5 * s["t"] / n / var
    return s1, st


@dataclass(frozen=True, eq=False)
class LargeSobolResult:
    """Chunked Sobol indices of several targets on one design (second order off)."""

    names: tuple[str, ...]
    n_base: int
    seed: int
    chunk_rows: int
    conf_level: float
    engine: dict[str, Any]
    """What ran it (:class:`ctlib.engine.EngineInfo` as a dict)."""
    indices: dict[str, pd.DataFrame]
    """Per target: index = parameter names; columns ``S1, S1_conf, ST, ST_conf``."""

    @property
    def n_evaluations(self) -> int:
        """Model evaluations, ``N (D + 2)``."""
        return self.n_base * (len(self.names) + 2)

    def ranked(self, key: str) -> pd.DataFrame:
        """Indices of one target sorted by decreasing total order."""
        if key not in self.indices:
            raise ParameterError(f"key: got {key!r}; allowed values are {sorted(self.indices)}")
        return self.indices[key].sort_values("ST", ascending=False)


def sobol_large(
    model: Model | None = None,
    n_base: int = 2**20,
    seed: int = SOBOL_SEED,
    *,
    problem: Bounds | None = None,
    chunk_rows: int = CHUNK_ROWS,
    n_batches: int = SOBOL_BATCHES,
    conf_level: float = SOBOL_CONF_LEVEL,
    client: Any = None,
    scheduler: str | None = None,
    workers: int | None = None,
) -> LargeSobolResult:
    """Sobol S1 and ST of a chunk model at ``n_base`` base samples in bounded memory.

    Parameters
    ----------
    model : callable, optional
        ``model(x) -> {target: values}``; default: :func:`screening_model` on problem A (all
        :data:`LARGE_TARGETS`).
    n_base : int
        Base sample N, a power of two (2^23 = 8.4e6, 2^24 = 1.7e7 around 10^7); the model
        runs ``N (D + 2)`` times.
    seed : int
        Seed of the scrambled Sobol sequence (SALib's ``seed``).
    problem : Bounds, optional
        Input bounds (required with a custom ``model``).
    chunk_rows : int
        Base rows a chunk evaluates, a power of two (capped at ``n_base / n_batches``).
    n_batches : int
        Batches of consecutive base rows for the confidence intervals, a power of two >= 4.
    conf_level : float
        Confidence level of the intervals, in (0, 1).
    client, scheduler, workers
        Where the chunks run (default: in this process; see :mod:`ctlib.engine`).

    Returns
    -------
    LargeSobolResult
    """
    from scipy.stats import norm

    model, bounds = _model_and_bounds(model, problem)
    n_base = _check_power_of_two("n_base", n_base, 8)
    seed = check_seed(seed)
    chunk_rows = _check_power_of_two("chunk_rows", chunk_rows)
    n_batches = _check_power_of_two("n_batches", n_batches, 4)
    if n_batches > n_base:
        raise ParameterError(f"n_batches: got {n_batches}; at most n_base = {n_base}")
    conf_level = check_conf_level(conf_level)
    batch_rows = n_base // n_batches
    chunk_rows = min(chunk_rows, batch_rows)
    pilot_a, _ = _sobol_base(bounds, seed, 0, min(n_base, PILOT_ROWS))
    pilot = model(pilot_a)
    shifts = {key: float(np.mean(y)) for key, y in pilot.items()}
    tasks = [
        (model, bounds, seed, i0, i0 + chunk_rows, shifts) for i0 in range(0, n_base, chunk_rows)
    ]
    batches: list[dict[str, dict | None]] = [dict.fromkeys(pilot) for _ in range(n_batches)]
    with _engine(client, scheduler, workers) as (c, info):
        for i0, part in engine.map_ordered(_sobol_chunk, tasks, c, key_prefix="ctlib-sobol"):
            batch = batches[i0 // batch_rows]
            for key, s in part.items():
                batch[key] = _add(batch[key], s)
    z = float(norm.ppf(0.5 + conf_level / 2))
    indices = {}
    d = bounds.num_vars
    for key in pilot:
        total: dict | None = None
        per_batch_s1, per_batch_st = [], []
        for batch in batches:
            s = batch[key]
            assert s is not None
            total = _add(total, s)
            s1_k, st_k = _indices(s, d)
            per_batch_s1.append(s1_k)
            per_batch_st.append(st_k)
        assert total is not None
        s1, st = _indices(total, d)
        sd = np.sqrt(n_batches)
        indices[key] = pd.DataFrame(
            {
                "S1": s1,
                "S1_conf": z * np.std(per_batch_s1, axis=0, ddof=1) / sd,
                "ST": st,
                "ST_conf": z * np.std(per_batch_st, axis=0, ddof=1) / sd,
            },
            index=pd.Index(list(bounds.names), name="parameter"),
        )
    return LargeSobolResult(
        bounds.names, n_base, seed, chunk_rows, float(conf_level), info.as_dict(), indices
    )
