"""Uncertainty quantification of the screening model: Monte Carlo and Sobol indices.

Implements the paper's sec:uq (spec models.md §16). The uncertainty *problem* is data: a table
of independent uniform parameters with their bounds (``data/uncertainty_problem_a.csv`` and
``data/uncertainty_problem_b.csv``), read into an :class:`UncertainProblem`. Two problems are
bundled (decision D-32):

``"A"`` (default)
    20 parameters of the reference set, the drivetrain as one lumped efficiency in
    [0.35, 0.65]; the bounds of the original study.
``"B"``
    the lumped efficiency replaced by its six components (motor, inverter, gearbox, drum,
    sheave, cable); ``eta_effective = prod(eta_i) * regen_credit_factor`` (spec models §3), and
    five low-influence parameters held at the reference so that D stays 20.

Every sample set, Monte Carlo or Saltelli design, is turned into *one* parameter set whose
fields are arrays and evaluated by a single :func:`ctlib.screening.evaluate` call: a 10 752-row
Sobol design costs a few milliseconds.

>>> from ctlib import uncertainty
>>> mc = uncertainty.monte_carlo()                 # n = 1000, seed 20260407, problem A
>>> mc.percentiles("throughput").round(2).tolist()
[5.09, 10.18, 20.66]
"""

from __future__ import annotations

from collections.abc import Iterable, Sequence
from dataclasses import dataclass, field
from functools import cache
from typing import Any, Literal

import numpy as np
import pandas as pd
from numpy.typing import NDArray

from ctlib import params, screening
from ctlib.data import read_table
from ctlib.errors import DataFileError, ParameterError
from ctlib.params import ReferenceParams
from ctlib.rng import generator
from ctlib.screening import ScreeningResult
from ctlib.validation import guard_params

__all__ = [
    "DRAFT_BIN_EDGES_N",
    "HEADLINE",
    "MC_SAMPLES",
    "MC_SAMPLES_LARGE",
    "MC_SEED",
    "PROBLEM_FILES",
    "PROBLEM_TABLE_FORMATS",
    "SOBOL_BASE_SAMPLES",
    "SOBOL_CONF_LEVEL",
    "SOBOL_RESAMPLES",
    "SOBOL_SEED",
    "TARGETS",
    "MonteCarloResult",
    "SobolResult",
    "Target",
    "UncertainProblem",
    "UncertaintyStudy",
    "binned_percentiles",
    "check_conf_level",
    "convergence",
    "monte_carlo",
    "off_reference",
    "percentiles",
    "problem",
    "problem_table",
    "sobol_analysis",
    "study",
    "summary",
]

Seed = int | np.random.Generator
Array = NDArray[np.float64]

#: Seed of the Monte Carlo of fig:f15 (spec models.md §0).
MC_SEED = 20260407
#: Seed of the Saltelli sample and of the bootstrap of the Sobol analysis (spec models.md §0).
SOBOL_SEED = 20260407
#: Monte Carlo sample size of the paper (sec:mc).
MC_SAMPLES = 1000
#: The doubled sample of the convergence check (same seed). [-]
MC_SAMPLES_LARGE = 2 * MC_SAMPLES
#: Confidence level of the bootstrap intervals of the Sobol indices. [-]
SOBOL_CONF_LEVEL = 0.95
#: Bootstrap resamples of the Sobol confidence intervals.
SOBOL_RESAMPLES = 100
#: Saltelli base sample N; with second order on a pass costs N (2 D + 2) evaluations.
SOBOL_BASE_SAMPLES = 256
#: Draft bins of fig:f15: ten equal bins over the sampled draft range. [N]
DRAFT_BIN_EDGES_N = np.linspace(1500.0, 4500.0, 11)

#: Bundled problem tables by key.
PROBLEM_FILES = {"A": "uncertainty_problem_a.csv", "B": "uncertainty_problem_b.csv"}
_COLUMNS = (
    "name",
    "label",
    "lower",
    "upper",
    "unit",
    "kind",
    "paper_named",
    "description",
    "source",
)
_KINDS = ("parameter", "drivetrain_component")


@dataclass(frozen=True)
class Target:
    """One output analysed by the Monte Carlo and the Sobol study.

    Attributes
    ----------
    key : str
        Short name (``"throughput"``).
    field : str
        Field of :class:`~ctlib.screening.ScreeningResult`.
    label : str
        Axis label with unit, for figures.
    """

    key: str
    field: str
    label: str


#: The four targets of sec:sobol, in the paper's order.
TARGETS: dict[str, Target] = {
    t.key: t
    for t in (
        Target("throughput", "decares_per_day", "Off-grid throughput [dec/day]"),
        Target("energy", "energy_wh_per_decare", "Energy per decare [Wh/dec]"),
        Target("payback", "simple_payback_months", "Simple payback [months]"),
        Target("surplus", "surplus_power_w", "Surplus power [W]"),
    )
}


def _target(key: str) -> Target:
    if key not in TARGETS:
        raise ParameterError(f"target: got {key!r}; allowed values are {sorted(TARGETS)}")
    return TARGETS[key]


def check_conf_level(conf_level: Any) -> float:
    """``conf_level`` as a float in (0, 1), or :class:`ParameterError` naming it.

    Refuses bools, strings, ``None``, arrays (even of one element) and values outside (0, 1).
    """
    if (
        isinstance(conf_level, bool)
        or not isinstance(conf_level, int | float | np.floating | np.integer)
        or not 0 < float(conf_level) < 1
    ):
        raise ParameterError(
            f"conf_level: got {conf_level!r}; a confidence level in (0, 1) is required"
        )
    return float(conf_level)


def _check_count(name: str, n: Any, minimum: int = 2) -> int:
    if isinstance(n, bool) or not isinstance(n, int | np.integer) or n < minimum:
        raise ParameterError(f"{name}: got {n!r}; expected an integer >= {minimum}")
    return int(n)


@dataclass(frozen=True, eq=False)
class UncertainProblem:
    """Independent uniform parameters of an uncertainty study (SALib's problem, plus units).

    Build it with :func:`problem` rather than directly. ``table`` holds one row per parameter
    in sampling order with columns ``name, label, lower, upper, unit, kind, paper_named,
    description, source``. Parameters of kind ``drivetrain_component`` are not fields of the
    reference set; :meth:`to_params` multiplies them into ``eta_effective``.
    """

    key: str
    table: pd.DataFrame = field(repr=False)

    @property
    def names(self) -> list[str]:
        """Parameter names in sampling order."""
        return list(self.table["name"])

    @property
    def labels(self) -> dict[str, str]:
        """Short readable label of each parameter (for figures), keyed by name."""
        return dict(zip(self.table["name"], self.table["label"], strict=True))

    @property
    def num_vars(self) -> int:
        """Number of uncertain parameters D."""
        return len(self.table)

    @property
    def lower(self) -> Array:
        """Lower bounds in sampling order."""
        return self.table["lower"].to_numpy(float)

    @property
    def upper(self) -> Array:
        """Upper bounds in sampling order."""
        return self.table["upper"].to_numpy(float)

    @property
    def components(self) -> list[str]:
        """Drivetrain components sampled separately (empty for a lumped problem)."""
        return list(self.table.loc[self.table["kind"] == "drivetrain_component", "name"])

    def salib(self) -> dict[str, Any]:
        """The problem as the dict SALib expects (``num_vars``, ``names``, ``bounds``)."""
        return {
            "num_vars": self.num_vars,
            "names": self.names,
            "bounds": [
                [float(lo), float(hi)] for lo, hi in zip(self.lower, self.upper, strict=True)
            ],
        }

    def check_samples(self, samples: Any) -> Array:
        """Validate an ``(n, D)`` sample matrix against the bounds; return it as floats."""
        x = np.asarray(samples, dtype=float)
        if x.ndim != 2 or x.shape[1] != self.num_vars:
            raise ParameterError(
                f"samples: expected an array of shape (n, {self.num_vars}) for problem "
                f"{self.key}, got shape {x.shape}"
            )
        if np.isnan(x).any():
            raise ParameterError("samples: got NaN; every sample must be a finite number")
        # A small slack for the floating-point edge of a Sobol point at a bound.
        span = self.upper - self.lower
        bad = (x < self.lower - 1e-9 * span) | (x > self.upper + 1e-9 * span)
        if bad.any():
            i, j = np.argwhere(bad)[0]
            raise ParameterError(
                f"samples: {self.names[j]} = {x[i, j]:g} (row {i}) is outside the problem "
                f"bounds [{self.lower[j]:g}, {self.upper[j]:g}]"
            )
        return x

    def to_params(self, samples: Any, base: ReferenceParams | None = None) -> ReferenceParams:
        """Parameter set whose sampled fields are the columns of ``samples`` (shape ``(n,)``).

        Unsampled fields keep the value of ``base`` (default: the reference). For the
        decomposed problem, ``eta_effective = prod(components) * base.regen_credit_factor``.
        """
        x = self.check_samples(samples)
        base = params.reference() if base is None else base
        overrides: dict[str, Array] = {}
        eta_product = np.ones(x.shape[0])
        for j, (name, kind) in enumerate(zip(self.table["name"], self.table["kind"], strict=True)):
            if kind == "drivetrain_component":
                eta_product = eta_product * x[:, j]
            else:
                overrides[name] = x[:, j]
        if self.components:
            overrides["eta_effective"] = eta_product * base.regen_credit_factor
        # A sampled derived entry (the lumped capex or efficiency of the paper's problems) is an
        # uncertain quantity of its own: pinned, so its items do not move it.
        pin = tuple(name for name in overrides if name in params.DERIVED)
        return base.replace(pin=pin, **overrides)

    def evaluate(
        self,
        samples: Any,
        base: ReferenceParams | None = None,
        throughput_mode: Literal["energy", "min"] = "energy",
    ) -> ScreeningResult:
        """Screening model on every sample row, in one vectorised call."""
        return screening.evaluate(self.to_params(samples, base), throughput_mode=throughput_mode)

    def sample_uniform(self, n: int, seed: Seed = MC_SEED) -> Array:
        """Plain Monte Carlo sample, shape ``(n, D)``.

        Column ``j`` is ``rng.uniform(lower_j, upper_j, n)``, drawn column after column in the
        table's order (the spec's draw order, so the sample is bit-reproducible).
        """
        n = _check_count("n", n)
        rng = generator(seed)
        # D columns, each one vectorised draw of n values (the order fixes the stream).
        return np.column_stack(
            [rng.uniform(lo, hi, n) for lo, hi in zip(self.lower, self.upper, strict=True)]
        )


@cache
def _problem_table(key: str) -> pd.DataFrame:
    name = PROBLEM_FILES[key]
    table = read_table(name, required_columns=_COLUMNS)
    specs = params.specs()
    if table["name"].duplicated().any():
        raise DataFileError(
            f"{name}: duplicated parameter(s) {list(table['name'][table['name'].duplicated()])}"
        )
    for row in table.itertuples(index=False):
        if row.kind not in _KINDS:
            raise DataFileError(
                f"{name}: {row.name}: kind must be one of {_KINDS}, got {row.kind!r}"
            )
        if not float(row.lower) < float(row.upper):
            raise DataFileError(
                f"{name}: {row.name}: lower bound {row.lower:g} must be below upper {row.upper:g}"
            )
        if row.kind == "parameter":
            if row.name not in specs:
                raise DataFileError(f"{name}: {row.name!r} is not a reference parameter")
            s = specs[row.name]
            if row.lower < s.lower or row.upper > s.upper:
                raise DataFileError(
                    f"{name}: {row.name}: bounds [{row.lower:g}, {row.upper:g}] leave the "
                    f"parameter's allowed range [{s.lower:g}, {s.upper:g}]"
                )
        elif not (0 < row.lower and row.upper <= 1):
            raise DataFileError(f"{name}: {row.name}: an efficiency must lie in (0, 1]")
    if "eta_effective" in set(table["name"]) and (table["kind"] == "drivetrain_component").any():
        raise DataFileError(f"{name}: the lumped eta_effective and its components are exclusive")
    return table


def problem(key: Literal["A", "B"] = "A") -> UncertainProblem:
    """The bundled uncertainty problem ``"A"`` (lumped drivetrain) or ``"B"`` (six components).

    Raises
    ------
    ParameterError
        For an unknown key.
    """
    if key not in PROBLEM_FILES:
        raise ParameterError(f"problem: got {key!r}; allowed values are {sorted(PROBLEM_FILES)}")
    return UncertainProblem(key, _problem_table(key).copy())


def _as_problem(prob: UncertainProblem | str) -> UncertainProblem:
    return prob if isinstance(prob, UncertainProblem) else problem(prob)  # type: ignore[arg-type]


def percentiles(values: Any, q: Sequence[float] = (10, 50, 90)) -> Array:
    """Linear-interpolation percentiles ``q`` [%] of ``values`` (NaN-free input required)."""
    y = np.asarray(values, dtype=float)
    if y.size == 0 or np.isnan(y).any():
        raise ParameterError("values: need a non-empty array without NaN")
    return np.percentile(y, q)


def binned_percentiles(
    x: Any,
    y: Any,
    edges: Any = DRAFT_BIN_EDGES_N,
    q: Sequence[float] = (10, 50, 90),
    min_count: int = 5,
) -> pd.DataFrame:
    """Percentiles of ``y`` within bins of ``x`` (the envelope of fig:f15).

    Bins are right-closed with the lowest edge included, ``(e_k, e_k+1]``; bins holding fewer
    than ``min_count`` samples are dropped.

    Returns
    -------
    DataFrame
        One row per kept bin: ``lower``, ``upper``, ``center``, ``count`` and ``p10``, ``p50``,
        ``p90`` (one column per entry of ``q``).
    """
    x = np.asarray(x, dtype=float)
    y = np.asarray(y, dtype=float)
    e = np.asarray(edges, dtype=float)
    if x.shape != y.shape or x.ndim != 1:
        raise ParameterError(f"x, y: need 1-d arrays of one shape, got {x.shape} and {y.shape}")
    if e.ndim != 1 or e.size < 2 or np.any(np.diff(e) <= 0):
        raise ParameterError("edges: need at least two strictly increasing bin edges")
    # searchsorted(side="left") gives right-closed bins; the lowest edge joins the first bin.
    idx = np.searchsorted(e, x, side="left") - 1
    idx[x == e[0]] = 0
    inside = (idx >= 0) & (idx < e.size - 1)
    frame = pd.DataFrame({"bin": idx[inside], "y": y[inside]})
    groups = frame.groupby("bin")["y"]
    stats = pd.DataFrame({f"p{g:g}": groups.quantile(g / 100.0, interpolation="linear") for g in q})
    stats.insert(0, "count", groups.size())
    stats = stats[stats["count"] >= min_count]
    b = stats.index.to_numpy()
    stats.insert(0, "center", 0.5 * (e[b] + e[b + 1]))
    stats.insert(0, "upper", e[b + 1])
    stats.insert(0, "lower", e[b])
    return stats.reset_index(drop=True)


@dataclass(frozen=True, eq=False)
class MonteCarloResult:
    """A seeded Monte Carlo run: the sample, the parameter set and the screening outputs."""

    problem: UncertainProblem
    samples: Array
    """Sample matrix ``(n, D)`` in the problem's column order."""
    result: ScreeningResult
    """Screening outputs, arrays of shape ``(n,)``."""
    seed: Seed
    params: ReferenceParams
    """The evaluated parameter set (sampled fields of shape ``(n,)``)."""

    @property
    def n(self) -> int:
        """Number of samples."""
        return int(self.samples.shape[0])

    def column(self, name: str) -> Array:
        """Sampled values of one parameter."""
        if name not in self.problem.names:
            raise ParameterError(f"column: {name!r} is not sampled in problem {self.problem.key}")
        return self.samples[:, self.problem.names.index(name)]

    def target(self, key: str) -> Array:
        """Values of one target (``throughput``, ``energy``, ``payback``, ``surplus``)."""
        return np.asarray(getattr(self.result, _target(key).field), dtype=float)

    def percentiles(self, key: str = "throughput", q: Sequence[float] = (10, 50, 90)) -> Array:
        """P10/P50/P90 (or ``q``) of a target."""
        return percentiles(self.target(key), q)

    def envelope(
        self, key: str = "throughput", by: str = "draft_n", edges: Any = DRAFT_BIN_EDGES_N
    ) -> pd.DataFrame:
        """Per-bin P10/P50/P90 of a target against a sampled parameter (fig:f15)."""
        return binned_percentiles(self.column(by), self.target(key), edges)

    def speed_exceeded_fraction(self) -> float:
        """Share of samples whose implied loaded speed exceeds ``speed_max_kmh`` (D-02)."""
        return float(np.mean(self.result.loaded_speed_kmh > self.params.speed_max_kmh))

    def window_exhausted_fraction(self) -> float:
        """Share of samples whose setup time alone uses up the work window (D-02)."""
        # usable_time_s is floored at 1 s exactly when setup exhausts the window.
        return float(np.mean(self.result.usable_time_s <= 1.0))

    def infeasible_fraction(self) -> float:
        """Share of samples flagged not time-feasible by the screening model."""
        return float(np.mean(~self.result.time_feasible))


def monte_carlo(
    prob: UncertainProblem | Literal["A", "B"] = "A",
    n: int = MC_SAMPLES,
    seed: Seed = MC_SEED,
    *,
    base: ReferenceParams | None = None,
    throughput_mode: Literal["energy", "min"] = "energy",
) -> MonteCarloResult:
    """Seeded Monte Carlo of the screening model over an uncertainty problem (sec:mc).

    Parameters
    ----------
    prob : UncertainProblem or {"A", "B"}
        The problem (default: A, lumped drivetrain).
    n : int
        Number of samples (paper: 1000).
    seed : int or numpy.random.Generator
        Seed of the column-by-column uniform draw (default 20260407).
    base : ReferenceParams, optional
        Values of the unsampled parameters (default: the reference).
    throughput_mode : {"energy", "min"}
        Passed to :func:`ctlib.screening.evaluate` (decision D-02).
    """
    pr = _as_problem(prob)
    x = pr.sample_uniform(n, seed)
    p = pr.to_params(x, base)
    return MonteCarloResult(pr, x, screening.evaluate(p, throughput_mode=throughput_mode), seed, p)


def convergence(
    prob: UncertainProblem | Literal["A", "B"] = "A",
    n: int = MC_SAMPLES,
    n_large: int = MC_SAMPLES_LARGE,
    seed: int = MC_SEED,
    key: str = "throughput",
    q: Sequence[float] = (10, 50, 90),
) -> pd.DataFrame:
    """Percentiles of a target with ``n`` and ``n_large`` samples (same seed) and the shift.

    Returns
    -------
    DataFrame
        Index ``P10, P50, P90``; columns ``n`` (value with n samples), ``n_large`` and
        ``shift_pct`` = 100 (n_large / n - 1).
    """
    if isinstance(seed, np.random.Generator):
        raise ParameterError("seed: convergence needs an int seed to redraw the same stream")
    small = monte_carlo(prob, n, seed).percentiles(key, q)
    large = monte_carlo(prob, n_large, seed).percentiles(key, q)
    return pd.DataFrame(
        {"n": small, "n_large": large, "shift_pct": 100.0 * (large / small - 1.0)},
        index=pd.Index([f"P{g:g}" for g in q], name="percentile"),
    )


@dataclass(frozen=True, eq=False)
class SobolResult:
    """Sobol first- and total-order indices of several targets on one Saltelli design."""

    problem: UncertainProblem
    samples: Array
    """Saltelli design, shape ``(N (2 D + 2), D)``."""
    result: ScreeningResult
    indices: dict[str, pd.DataFrame]
    """Per target: index = parameter names; columns ``S1, S1_conf, ST, ST_conf``."""
    n_base: int
    seed: Seed

    @property
    def n_evaluations(self) -> int:
        """Screening evaluations of the pass, N (2 D + 2) with second order on."""
        return int(self.samples.shape[0])

    def ranked(self, key: str = "throughput") -> pd.DataFrame:
        """Indices of one target sorted by decreasing total order."""
        return self.indices[_target(key).key].sort_values("ST", ascending=False)

    def top_parameters(self, k: int = 12, keys: Iterable[str] | None = None) -> list[str]:
        """The ``k`` parameters with the largest total-order index over the targets (fig:f13)."""
        keys = list(self.indices) if keys is None else [_target(t).key for t in keys]
        st_max = pd.concat([self.indices[t]["ST"] for t in keys], axis=1).max(axis=1)
        return list(st_max.sort_values(ascending=False).index[:k])

    def top_share(self, key: str = "throughput", k: int = 5) -> float:
        """Share of the first-order variance carried by the ``k`` largest-ST parameters.

        ``sum(S1 of the top k by ST) / sum(S1 of all)`` — the paper's "top five explain
        ≈80 % of the variance".
        """
        ranked = self.ranked(key)
        return float(ranked["S1"].iloc[:k].sum() / ranked["S1"].sum())

    def frame(self) -> pd.DataFrame:
        """All indices in one long table: target, parameter, S1, S1_conf, ST, ST_conf."""
        parts = [df.assign(target=t) for t, df in self.indices.items()]
        out = pd.concat(parts).rename_axis("parameter").reset_index()
        return out[["target", "parameter", "S1", "S1_conf", "ST", "ST_conf"]]


def sobol_analysis(
    prob: UncertainProblem | Literal["A", "B"] = "A",
    n_base: int = SOBOL_BASE_SAMPLES,
    seed: Seed = SOBOL_SEED,
    *,
    targets: Iterable[str] = tuple(TARGETS),
    num_resamples: int = SOBOL_RESAMPLES,
    conf_level: float = SOBOL_CONF_LEVEL,
    base: ReferenceParams | None = None,
    throughput_mode: Literal["energy", "min"] = "energy",
) -> SobolResult:
    """Sobol S1 and ST indices with bootstrap confidence intervals (sec:sobol).

    Draws the scrambled Saltelli design of SALib with second order on (``N (2 D + 2)`` rows,
    10 752 for N = 256 and D = 20), evaluates it in one screening call and analyses each
    target with ``SALib.analyze.sobol.analyze``.

    Parameters
    ----------
    prob : UncertainProblem or {"A", "B"}
        The problem (decision D-32).
    n_base : int
        Saltelli base sample N, a power of two.
    seed : int or numpy.random.Generator
        Seed of the design and of every target's bootstrap; an int gives each target a fresh
        Generator with that seed (as SALib's ``seed=`` does).
    targets : iterable of str
        Keys of :data:`TARGETS`.
    num_resamples, conf_level
        Bootstrap settings of the confidence intervals.
    base : ReferenceParams, optional
        Values of the unsampled parameters.
    throughput_mode : {"energy", "min"}
        Passed to the screening model.
    """
    from SALib.analyze import sobol as sobol_analyze
    from SALib.sample import sobol as sobol_sample

    pr = _as_problem(prob)
    n_base = _check_count("n_base", n_base)
    if n_base & (n_base - 1):
        raise ParameterError(f"n_base: got {n_base}; the Sobol sequence needs a power of two")
    num_resamples = _check_count("num_resamples", num_resamples)
    conf_level = check_conf_level(conf_level)
    keys = [_target(t).key for t in targets]
    if not keys:
        raise ParameterError("targets: need at least one target")
    generator(seed)  # validates the seed
    x = sobol_sample.sample(pr.salib(), n_base, calc_second_order=True, scramble=True, seed=seed)
    res = pr.evaluate(x, base, throughput_mode)
    indices = {}
    for key in keys:
        y = np.asarray(getattr(res, TARGETS[key].field), dtype=float)
        # A fresh Generator per target for an int seed; SALib would fall back to the global
        # unseeded state for seed=0, which a Generator avoids.
        analysed = sobol_analyze.analyze(
            pr.salib(),
            y,
            calc_second_order=True,
            num_resamples=num_resamples,
            conf_level=conf_level,
            seed=generator(seed) if not isinstance(seed, np.random.Generator) else seed,
        )
        indices[key] = pd.DataFrame(
            {
                "S1": analysed["S1"],
                "S1_conf": analysed["S1_conf"],
                "ST": analysed["ST"],
                "ST_conf": analysed["ST_conf"],
            },
            index=pd.Index(pr.names, name="parameter"),
        )
    return SobolResult(pr, x, res, indices, n_base, seed)


def _position(p: ReferenceParams, pr: UncertainProblem) -> dict[str, float]:
    """Where each sampled field of ``p`` lies in its band, 0 = lower, 1 = upper bound."""
    return {
        n: (getattr(p, n) - lo) / (hi - lo)
        for n, lo, hi in zip(pr.names, pr.lower, pr.upper, strict=True)
        if hasattr(p, n)
    }


@dataclass(frozen=True, eq=False)
class UncertaintyStudy:
    """The runs of the uncertainty chapter for one base design (build it with :func:`study`).

    ``mc`` and ``sobol`` are on the chosen problem, ``sobol_b`` on problem B (throughput and
    energy only); ``conv`` is the n = 1000 / 2000 convergence table, None when the base design
    is not the reference (the convergence check is run at the reference only).
    """

    params: ReferenceParams
    problem: UncertainProblem
    problem_b: UncertainProblem
    mc: MonteCarloResult
    conv: pd.DataFrame | None
    sobol: SobolResult
    sobol_b: SobolResult

    @property
    def labels(self) -> dict[str, str]:
        """Readable label of every parameter of both problems, keyed by name."""
        return self.problem.labels | self.problem_b.labels

    @property
    def envelope(self) -> pd.DataFrame:
        """Per-bin P10/P50/P90 of the throughput against the draft (fig:f15)."""
        return self.mc.envelope()

    @property
    def reference_decares_per_day(self) -> float:
        """Throughput of the deterministic base design, the star of fig:f15 [dec/day]."""
        return float(screening.evaluate(self.params).decares_per_day)

    def position(self) -> dict[str, float]:
        """Where the base design sits inside each sampled band, 0 = lower and 1 = upper bound."""
        return _position(self.params, self.problem)

    def summary(self) -> dict[str, float | int | str]:
        """Every number the uncertainty chapter quotes, units in the keys.

        Returns
        -------
        dict
            *The problems*: ``n_params``, ``n_params_b``, the range ``b_eta_lo``/``b_eta_hi``
            of the product of problem B's six components [-], ``regen_credit_factor`` [-].
            *Monte Carlo*: ``n_mc``, ``mc_seed``, ``n_mc_large``; percentiles
            ``mc_p10_dec_per_day``/``mc_p50_dec_per_day``/``mc_p90_dec_per_day`` and at the
            doubled sample ``mc_p10_2000_dec_per_day`` ... with their shifts
            ``shift_p10_pct``/``shift_p50_pct``/``shift_p90_pct`` [%] (NaN off the reference);
            the bin width ``draft_bin_n`` [N], the medians of the first two bins
            ``bin1_p50_dec_per_day``/``bin2_p50_dec_per_day``, the P50 line at the base draft
            ``p50_at_ref_dec_per_day``, the base design's ``ref_draft_n`` [N] and
            ``ref_tp_dec_per_day`` and how far it lies below that line ``ref_below_p50_pct``;
            every input at mid-band ``centre_tp_dec_per_day`` and with the base draft
            ``centre_tp_ref_draft_dec_per_day``; the base design's position in four bands
            ``pos_width_pct``, ``pos_pv_area_pct``, ``pos_irradiance_pct``, ``pos_shape_pct``
            [%]; the samples above the speed limit ``speed_exceeded_pct`` (with
            ``speed_max_kmh``) and with the window exhausted ``window_exhausted_pct`` [%].
            *Sobol*: ``n_base``, ``n_sobol`` (evaluations), ``n_sobol_targets``, ``sobol_seed``,
            ``sobol_conf_pct`` [%], ``sobol_resamples``; on throughput the leading parameter
            ``top_param`` (name) and ``top_name`` (label) with its ``top_st`` [-], the top five
            ``top5_params`` (names, comma-separated) and ``top5_names`` (labels), their ST range
            ``top5_st_min``/``top5_st_max``, their share of the summed S1 ``top5_share_pct`` and
            of the variance ``top5_s1_total_pct`` [%], ``sum_s1``; the other targets'
            ``energy_top4``, ``payback_top`` with ``payback_top_st``, ``surplus_top2``,
            ``surplus_sum_s1``; problem B's ``b_top5_names`` and the largest component index
            ``b_comp_st_tp_max``/``b_comp_st_energy_max`` [-].
        """
        p, pr, pr_b, mc, conv = self.params, self.problem, self.problem_b, self.mc, self.conv
        sobol, sobol_b, labels = self.sobol, self.sobol_b, self.labels
        env = self.envelope
        ref_tp = self.reference_decares_per_day
        q10, q50, q90 = mc.percentiles("throughput")
        p50_at_ref = float(np.interp(p.draft_n, env["center"], env["p50"]))
        ranked = sobol.ranked("throughput")
        top5 = ranked.iloc[:5]
        comp = pr_b.components
        position = self.position()
        mid = 0.5 * (pr.lower + pr.upper)
        mid_at_ref_draft = mid.copy()
        if "draft_n" in pr.names:
            mid_at_ref_draft[pr.names.index("draft_n")] = p.draft_n
        centre = pr.evaluate(np.vstack([mid, mid_at_ref_draft]), base=p)
        table_b = pr_b.table.set_index("name")

        def conv_at(row: str, column: str) -> float:
            return np.nan if conv is None else conv.loc[row, column]

        return {
            "n_params": pr.num_vars,
            "n_params_b": pr_b.num_vars,
            "n_mc": mc.n,
            "mc_seed": MC_SEED,
            "mc_p10_dec_per_day": q10,
            "mc_p50_dec_per_day": q50,
            "mc_p90_dec_per_day": q90,
            "mc_p10_2000_dec_per_day": conv_at("P10", "n_large"),
            "mc_p50_2000_dec_per_day": conv_at("P50", "n_large"),
            "mc_p90_2000_dec_per_day": conv_at("P90", "n_large"),
            "shift_p10_pct": conv_at("P10", "shift_pct"),
            "shift_p50_pct": conv_at("P50", "shift_pct"),
            "shift_p90_pct": conv_at("P90", "shift_pct"),
            "bin1_p50_dec_per_day": env.loc[0, "p50"],
            "bin2_p50_dec_per_day": env.loc[1, "p50"],
            "p50_at_ref_dec_per_day": p50_at_ref,
            "ref_draft_n": p.draft_n,
            "ref_tp_dec_per_day": ref_tp,
            "ref_below_p50_pct": 100 * (1 - ref_tp / p50_at_ref),
            "centre_tp_dec_per_day": centre.decares_per_day[0],
            "centre_tp_ref_draft_dec_per_day": centre.decares_per_day[1],
            "pos_width_pct": 100 * position.get("strip_width_m", np.nan),
            "pos_pv_area_pct": 100 * position.get("pv_area_m2", np.nan),
            "pos_irradiance_pct": 100 * position.get("pv_specific_w_m2", np.nan),
            "pos_shape_pct": 100 * position.get("shape_efficiency", np.nan),
            "speed_exceeded_pct": 100 * mc.speed_exceeded_fraction(),
            "window_exhausted_pct": 100 * mc.window_exhausted_fraction(),
            "speed_max_kmh": p.speed_max_kmh,
            "n_base": sobol.n_base,
            "n_sobol": sobol.n_evaluations,
            "n_sobol_targets": len(sobol.indices),
            "sobol_seed": SOBOL_SEED,
            "top_param": ranked.index[0],
            "top_name": labels[ranked.index[0]],
            "top_st": ranked["ST"].iloc[0],
            "top5_params": ",".join(top5.index),
            "top5_st_min": top5["ST"].min(),
            "top5_st_max": top5["ST"].max(),
            "top5_share_pct": 100 * sobol.top_share("throughput", 5),
            "sum_s1": ranked["S1"].sum(),
            "top5_s1_total_pct": 100 * top5["S1"].sum(),
            "top5_names": ", ".join(labels[n] for n in top5.index),
            "energy_top4": ", ".join(labels[n] for n in sobol.ranked("energy").index[:4]),
            "payback_top": labels[sobol.ranked("payback").index[0]],
            "payback_top_st": sobol.ranked("payback")["ST"].iloc[0],
            "surplus_top2": " and ".join(labels[n] for n in sobol.ranked("surplus").index[:2]),
            "surplus_sum_s1": sobol.indices["surplus"]["S1"].sum(),
            "b_top5_names": ", ".join(labels[n] for n in sobol_b.ranked("throughput").index[:5]),
            "b_comp_st_tp_max": sobol_b.indices["throughput"].loc[comp, "ST"].max(),
            "b_comp_st_energy_max": sobol_b.indices["energy"].loc[comp, "ST"].max(),
            "b_eta_lo": float(np.prod(table_b.loc[comp, "lower"])),
            "b_eta_hi": float(np.prod(table_b.loc[comp, "upper"])),
            "regen_credit_factor": p.regen_credit_factor,
            "n_mc_large": MC_SAMPLES_LARGE,
            "draft_bin_n": float(np.diff(DRAFT_BIN_EDGES_N)[0]),
            "sobol_conf_pct": 100 * SOBOL_CONF_LEVEL,
            "sobol_resamples": SOBOL_RESAMPLES,
        }


def study(
    p: ReferenceParams | None = None, sobol_problem: Literal["A", "B"] = "A"
) -> UncertaintyStudy:
    """Run the uncertainty chapter: Monte Carlo, convergence, Sobol on a problem and on B.

    Parameters
    ----------
    p : ReferenceParams, optional
        Base design: the values of the unsampled parameters (default: the reference).
    sobol_problem : {"A", "B"}
        The problem of the Monte Carlo and of the main Sobol pass (decision D-32).

    Returns
    -------
    UncertaintyStudy
        The runs at the spec's sample sizes and seeds (about 10 s on the reference machine).
    """
    p = params.reference() if p is None else p
    pr = problem(sobol_problem)
    pr_b = problem("B")
    return UncertaintyStudy(
        params=p,
        problem=pr,
        problem_b=pr_b,
        mc=monte_carlo(pr, base=p),
        conv=convergence(pr) if not p.overrides() else None,
        sobol=sobol_analysis(pr, base=p),
        sobol_b=sobol_analysis(pr_b, base=p, targets=("throughput", "energy")),
    )


@cache
def _reference_summary(sobol_problem: str) -> dict[str, float | int | str]:
    return study(None, sobol_problem).summary()  # type: ignore[arg-type]


def summary(
    p: ReferenceParams | None = None, sobol_problem: Literal["A", "B"] = "A"
) -> dict[str, float | int | str]:
    """Every number the uncertainty chapter quotes (:meth:`UncertaintyStudy.summary`).

    The reference's summary (``p`` None) is computed once per process: its Sobol passes take
    about 10 s.

    Parameters
    ----------
    p : ReferenceParams, optional
        Base design (default: the reference).
    sobol_problem : {"A", "B"}
        The problem of the Monte Carlo and of the main Sobol pass.

    Returns
    -------
    dict
        Keys with units, see :meth:`UncertaintyStudy.summary`.
    """
    if sobol_problem not in PROBLEM_FILES:
        raise ParameterError(
            f"sobol_problem: got {sobol_problem!r}; allowed values are {sorted(PROBLEM_FILES)}"
        )
    if p is None:
        return dict(_reference_summary(sobol_problem))
    return study(p, sobol_problem).summary()


#: Headline table of the chapter (the nbval baseline pins it): row name -> summary key.
HEADLINE = {
    "mc_p10_dec_per_day": "mc_p10_dec_per_day",
    "mc_p50_dec_per_day": "mc_p50_dec_per_day",
    "mc_p90_dec_per_day": "mc_p90_dec_per_day",
    "mc_p50_at_ref_draft": "p50_at_ref_dec_per_day",
    "speed_exceeded_pct": "speed_exceeded_pct",
    "sobol_evaluations": "n_sobol",
    "throughput_max_st": "top_st",
    "throughput_top5_share_pct": "top5_share_pct",
    "problem_b_max_component_st": "b_comp_st_tp_max",
}

#: Display format of the numeric columns of :func:`problem_table`.
PROBLEM_TABLE_FORMATS = {"lower": "{:g}", "upper": "{:g}", "reference": "{:g}"}


def problem_table(p: ReferenceParams | None = None, key: Literal["A", "B"] = "A") -> pd.DataFrame:
    """The uncertainty problem as the chapter shows it, with the base design's place in it.

    Returns
    -------
    DataFrame
        Index: parameter name; columns ``label``, ``lower``, ``upper``, ``unit``,
        ``reference`` (the base design's value, NaN for a drivetrain component) and
        ``reference at`` (its position in the band as text, 0 % = lower bound).
    """
    p = params.reference() if p is None else p
    pr = problem(key)
    position = _position(p, pr)
    table = pr.table[["name", "label", "lower", "upper", "unit", "source"]].copy()
    table["reference"] = [getattr(p, n) if hasattr(p, n) else np.nan for n in table["name"]]
    table["reference at"] = [
        f"{100 * position[n]:.0f} %" if n in position else "–" for n in table["name"]
    ]
    return table.set_index("name")[["label", "lower", "upper", "unit", "reference", "reference at"]]


def off_reference() -> tuple[pd.DataFrame, pd.DataFrame]:
    """The screening model at the corners and the centre of problem A's box.

    Returns
    -------
    (DataFrame, DataFrame)
        Inputs (``corner``: lower, upper, mid) and outputs (``energy_wh_per_decare``,
        ``decares_per_day_offgrid``, ``simple_payback_months``), one row per corner.
    """
    pr = problem("A")
    x = np.vstack([pr.lower, pr.upper, 0.5 * (pr.lower + pr.upper)])
    out = pr.evaluate(x).to_frame()
    columns = ["energy_wh_per_decare", "decares_per_day_offgrid", "simple_payback_months"]
    return pd.DataFrame({"corner": ["lower", "upper", "mid"]}), out[columns]


guard_params(globals())
