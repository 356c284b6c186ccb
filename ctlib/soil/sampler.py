"""Seeded Monte Carlo of the D497.7 draft over speed, depth and moisture.

Paper sec:soil-monte-carlo, tab:codesigned-library, fig:f4; spec M8 §7.2–7.3, decision D-07.

Three named samplers are bundled (:data:`SAMPLERS`):

``"library"``
    The run behind tab:codesigned-library: co-designed tools at v ~ U[1, 2.5] km/h and
    T ~ U[max(T*−3, 1), T*+3] cm, their conventional partners at v ~ U[5, 9] km/h and
    T ~ U[max(T*−5, 1), T*+5] cm, θ ~ U[0.12, 0.28] for both. One Generator is shared and each
    co-designed tool is drawn just before its partner; within an implement the order is v,
    then T (only for depth-dependent tools), then θ. This order makes the P50s bit-exact.
``"violin"``
    The fig:f4 run: co-designed tools only, v ~ U[1, 2.5], T ~ U[max(T*−5, 1), T*+5].
``"stated"``
    The ranges the paper's text states (v ~ U[1, 4], T*±5), co-designed tools only. Shown
    in a remark; it does not reproduce the table.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass
from functools import cache

import numpy as np
import pandas as pd
from numpy.typing import NDArray

from ctlib.errors import ParameterError
from ctlib.rng import generator
from ctlib.soil.draft import MAX_SPEED_KMH, d497_draft_n, moisture_factor
from ctlib.soil.library import LIBRARIES, codesigned, implement, pairs, texture_factor
from ctlib.validation import check_in_range

__all__ = [
    "DEFAULT_SAMPLES",
    "DRAFT_SEED",
    "SAMPLERS",
    "DraftSamples",
    "SamplingRange",
    "draft_percentiles",
    "library_summary",
    "library_table",
    "sample_drafts",
]

#: Seed of the D497 library and violin runs (spec models §0): 0xCAB1E = 830238.
DRAFT_SEED = 0xCAB1E
#: Samples per implement (paper sec:soil-monte-carlo).
DEFAULT_SAMPLES = 5000
#: Minimum sampled working depth (the depth range is floored here). [cm]
MIN_DEPTH_CM = 1.0


@dataclass(frozen=True)
class SamplingRange:
    """Uniform sampling box of one library's operating point.

    Attributes
    ----------
    speed_kmh : tuple of float
        (lower, upper) field speed. [km/h]
    depth_halfwidth_cm : float
        T is drawn from U[max(T* − h, 1), T* + h] for depth-dependent tools. [cm]
    theta : tuple of float
        (lower, upper) volumetric soil moisture. [-]
    """

    speed_kmh: tuple[float, float]
    depth_halfwidth_cm: float
    theta: tuple[float, float] = (0.12, 0.28)

    def __post_init__(self) -> None:
        """Validate the fields (ParameterError naming the field, the value and the range)."""
        for name, (lo, hi), bounds in (
            ("speed_kmh", self.speed_kmh, (0.0, MAX_SPEED_KMH)),
            ("theta", self.theta, (0.0, 1.0)),
        ):
            check_in_range(name, [lo, hi], *bounds)
            if not hi > lo:
                raise ParameterError(f"{name}: upper bound {hi:g} must exceed lower bound {lo:g}")
        check_in_range("depth_halfwidth_cm", self.depth_halfwidth_cm, 0.0, 50.0, unit="cm")


#: Named samplers: library name -> sampling box, in the order drawn for each co-designed tool.
SAMPLERS: dict[str, dict[str, SamplingRange]] = {
    "library": {
        "codesigned": SamplingRange((1.0, 2.5), 3.0),
        "conventional": SamplingRange((5.0, 9.0), 5.0),
    },
    "violin": {"codesigned": SamplingRange((1.0, 2.5), 5.0)},
    "stated": {"codesigned": SamplingRange((1.0, 4.0), 5.0)},
}


@dataclass(frozen=True)
class DraftSamples:
    """Monte Carlo operating points and drafts, one row per sampled implement.

    Attributes
    ----------
    implement : tuple of str
        Implement ids, in the order drawn.
    library : tuple of str
        ``"codesigned"`` or ``"conventional"`` for each row.
    speed_kmh, depth_cm, theta, draft_n : numpy.ndarray
        Arrays of shape (implements, samples): field speed [km/h], working depth [cm] (NaN
        for tools whose draft does not depend on depth: none is sampled), moisture [-] and
        draft [N]. Read-only.
    """

    implement: tuple[str, ...]
    library: tuple[str, ...]
    speed_kmh: NDArray[np.float64]
    depth_cm: NDArray[np.float64]
    theta: NDArray[np.float64]
    draft_n: NDArray[np.float64]

    @property
    def n_samples(self) -> int:
        """Samples per implement."""
        return int(self.draft_n.shape[1])

    def rows(self, library: str | None = None) -> list[int]:
        """Row positions of one library (or all rows)."""
        if library is None:
            return list(range(len(self.implement)))
        if library not in LIBRARIES:
            raise ParameterError(f"library: got {library!r}; allowed are {list(LIBRARIES)}")
        return [i for i, lib in enumerate(self.library) if lib == library]

    def draft(self, implement_id: str) -> NDArray[np.float64]:
        """Draft samples of one implement [N]."""
        if implement_id not in self.implement:
            raise ParameterError(
                f"implement: {implement_id!r} was not sampled; sampled are {list(self.implement)}"
            )
        return self.draft_n[self.implement.index(implement_id)]

    def percentiles(
        self, library: str | None = None, q: tuple[float, ...] = (10, 50, 90)
    ) -> pd.DataFrame:
        """Percentiles of draft per implement (``numpy.percentile``, linear interpolation).

        Returns
        -------
        DataFrame
            Indexed by implement id, columns ``p10_n``, ``p50_n``, ``p90_n`` (for the default
            ``q``). [N]
        """
        idx = self.rows(library)
        values = np.percentile(self.draft_n[idx], q, axis=1).T
        return pd.DataFrame(
            values,
            index=pd.Index([self.implement[i] for i in idx], name="implement"),
            columns=[f"p{x:g}_n" for x in q],
        )


def _resolve(sampler: str | Mapping[str, SamplingRange]) -> dict[str, SamplingRange]:
    if isinstance(sampler, str):
        if sampler not in SAMPLERS:
            raise ParameterError(f"sampler: got {sampler!r}; allowed are {sorted(SAMPLERS)}")
        return SAMPLERS[sampler]
    plan = dict(sampler)
    unknown = sorted(set(plan) - set(LIBRARIES))
    if unknown or not plan:
        raise ParameterError(
            f"sampler: keys must be among {list(LIBRARIES)} (got {sorted(plan) or 'none'})"
        )
    for key, value in plan.items():
        if not isinstance(value, SamplingRange):
            raise ParameterError(f"sampler[{key!r}]: expected a SamplingRange, got {value!r}")
    return plan


def sample_drafts(
    sampler: str | Mapping[str, SamplingRange] = "library",
    *,
    seed: int | np.random.Generator = DRAFT_SEED,
    n: int = DEFAULT_SAMPLES,
    texture: str = "medium",
    texture_mode: str = "category",
    moisture_model: str = "quadratic",
) -> DraftSamples:
    """Draw operating points and evaluate the D497.7 draft for the co-designed library.

    If the sampler has a conventional box, also for each tool's conventional partner.

    Implements the sampler of sec:soil-monte-carlo with the settings of decision D-07.

    Parameters
    ----------
    sampler : str or mapping
        A name of :data:`SAMPLERS` (``"library"``, ``"violin"``, ``"stated"``) or a mapping
        ``{"codesigned": SamplingRange, "conventional": SamplingRange}`` (either key optional);
        libraries are drawn in the mapping's order for each co-designed tool.
    seed : int or numpy.random.Generator
        Seed of the one Generator shared by all implements (default 0xCAB1E).
    n : int
        Samples per implement, at least 2.
    texture, texture_mode, moisture_model : str
        As in :func:`ctlib.soil.draft.draft_n`.

    Returns
    -------
    DraftSamples
        Operating points and drafts, one row per implement in the order drawn.
    """
    plan = _resolve(sampler)
    if isinstance(n, bool) or not isinstance(n, int | np.integer) or n < 2:
        raise ParameterError(f"n: expected an integer number of samples >= 2, got {n!r}")
    n = int(n)
    rng = generator(seed)
    partner = pairs()["partner"]
    ids: list[str] = []
    libs: list[str] = []
    for cod_id in codesigned().index:
        for lib in plan:
            ids.append(cod_id if lib == "codesigned" else partner[cod_id])
            libs.append(lib)
    k = len(ids)
    speed = np.empty((k, n))
    depth = np.full((k, n), np.nan)
    theta = np.empty((k, n))
    rows = [implement(i) for i in ids]
    # The draws must follow the recipe's order (v, T if depth-dependent, θ per implement,
    # implements in turn), so this loop runs over the 10-20 implements, never over samples.
    for j, (row, lib) in enumerate(zip(rows, libs, strict=True)):
        box = plan[lib]
        speed[j] = rng.uniform(*box.speed_kmh, n)
        if row["depth_dependent"]:
            t_star = float(row["typical_depth_cm"])
            lo = max(t_star - box.depth_halfwidth_cm, MIN_DEPTH_CM)
            depth[j] = rng.uniform(lo, t_star + box.depth_halfwidth_cm, n)
        theta[j] = rng.uniform(*box.theta, n)
    coef = np.array([[r["a"], r["b"], r["c"], r["width_count"]] for r in rows])
    f_i = np.array([texture_factor(i, texture, texture_mode) for i in ids])
    dep = np.array([bool(r["depth_dependent"]) for r in rows])
    draft = d497_draft_n(
        coef[:, 0:1],
        coef[:, 1:2],
        coef[:, 2:3],
        coef[:, 3:4],
        speed,
        np.where(dep[:, None], depth, 1.0),
        f_i[:, None],
        moisture_factor(theta, moisture_model),
    )
    for arr in (speed, depth, theta, draft):
        arr.setflags(write=False)
    return DraftSamples(tuple(ids), tuple(libs), speed, depth, theta, draft)


@cache
def _cached(sampler: str, seed: int, n: int, texture: str, mode: str, moisture: str):
    return sample_drafts(
        sampler, seed=seed, n=n, texture=texture, texture_mode=mode, moisture_model=moisture
    )


def _samples(sampler, seed, n, texture, texture_mode, moisture_model) -> DraftSamples:
    # Named samplers with an integer seed are deterministic, so their runs are cached.
    if (
        isinstance(sampler, str)
        and isinstance(seed, int | np.integer)
        and not isinstance(seed, bool)
    ):
        if isinstance(n, int | np.integer) and not isinstance(n, bool):
            _resolve(sampler)
            return _cached(sampler, int(seed), int(n), texture, texture_mode, moisture_model)
    return sample_drafts(
        sampler,
        seed=seed,
        n=n,
        texture=texture,
        texture_mode=texture_mode,
        moisture_model=moisture_model,
    )


def draft_percentiles(
    sampler: str | Mapping[str, SamplingRange] = "violin",
    seed: int | np.random.Generator = DRAFT_SEED,
    *,
    n: int = DEFAULT_SAMPLES,
    texture: str = "medium",
    texture_mode: str = "category",
    moisture_model: str = "quadratic",
) -> pd.DataFrame:
    """P10/P50/P90 draft of the 10 co-designed implements.

    Parameters
    ----------
    sampler : str or mapping
        ``"violin"`` (fig:f4 and the motor sizing of fig:f3, default), ``"library"``
        (tab:codesigned-library) or ``"stated"``; see :func:`sample_drafts`.
    seed : int or numpy.random.Generator
        Default 0xCAB1E (the spec's seed; a fresh Generator per run).
    n, texture, texture_mode, moisture_model
        As in :func:`sample_drafts`.

    Returns
    -------
    DataFrame
        Indexed by co-designed implement id (visiting order), columns ``p10_n``, ``p50_n``,
        ``p90_n``. [N]
    """
    s = _samples(sampler, seed, n, texture, texture_mode, moisture_model)
    return s.percentiles("codesigned")


def library_table(
    seed: int | np.random.Generator = DRAFT_SEED,
    *,
    n: int = DEFAULT_SAMPLES,
    texture: str = "medium",
    texture_mode: str = "category",
    moisture_model: str = "quadratic",
) -> pd.DataFrame:
    """Paper tab:codesigned-library: P50 draft of each co-designed tool and its partner.

    Uses the ``"library"`` sampler (decision D-07).

    Returns
    -------
    DataFrame
        Indexed by co-designed id, columns ``operation``, ``conventional`` (label),
        ``conventional_id``, ``conventional_p50_n`` [N], ``codesigned`` (label), ``p10_n``,
        ``p50_n``, ``p90_n`` [N] (co-designed) and ``ratio`` = P50_cod / P50_conv [-].
    """
    s = _samples("library", seed, n, texture, texture_mode, moisture_model)
    cod = s.percentiles("codesigned")
    conv = s.percentiles("conventional")
    pair = pairs()
    out = pd.DataFrame(
        {
            "operation": pair["operation"],
            "conventional": pair["conventional_label"],
            "conventional_id": pair["partner"],
            "conventional_p50_n": conv.loc[pair["partner"], "p50_n"].to_numpy(),
            "codesigned": pair["codesigned_label"],
        },
        index=pair.index,
    )
    out = out.join(cod)
    out["ratio"] = out["p50_n"] / out["conventional_p50_n"]
    out.index.name = "implement"
    return out


def library_summary(table: pd.DataFrame | None = None) -> dict[str, float]:
    """Library-level statistics of tab:codesigned-library (sec:codesign, sec:r-c2).

    Parameters
    ----------
    table : DataFrame, optional
        Output of :func:`library_table` (default: the reference run).

    Returns
    -------
    dict
        ``median_ratio`` [-], ``median_reduction_pct`` (= 100 (1 − median ratio)) [%],
        ``median_codesigned_p50_n`` and ``median_conventional_p50_n`` [N], ``median_factor``
        (conventional / co-designed median P50) [-].
    """
    t = library_table() if table is None else table
    ratio = float(np.median(t["ratio"]))
    cod = float(np.median(t["p50_n"]))
    conv = float(np.median(t["conventional_p50_n"]))
    return {
        "median_ratio": ratio,
        "median_reduction_pct": 100.0 * (1.0 - ratio),
        "median_codesigned_p50_n": cod,
        "median_conventional_p50_n": conv,
        "median_factor": conv / cod,
    }
