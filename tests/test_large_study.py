"""Chunked Monte Carlo and streaming Sobol (ctlib.large_study) against SALib and analytic values."""

from __future__ import annotations

import tracemalloc

import numpy as np
import pandas as pd
import pytest
from SALib.analyze import sobol as salib_analyze
from SALib.sample import sobol as salib_sample

from ctlib import large_study as ls
from ctlib import uncertainty
from ctlib.errors import ParameterError


@pytest.fixture(scope="module")
def model_a():
    return ls.screening_model("A")


def test_mc_rows_are_the_rows_of_the_in_memory_sample():
    pr = uncertainty.problem("A")
    bounds = ls.Bounds.of(pr)
    full = pr.sample_uniform(5000, 11)
    for i0, i1 in [(0, 5000), (0, 1), (1234, 2345), (4999, 5000)]:
        assert np.array_equal(ls._mc_rows(bounds, 5000, 11, i0, i1), full[i0:i1])


def test_monte_carlo_matches_the_in_memory_run(model_a):
    n = 50_000
    mc = ls.monte_carlo_large(n=n, chunk_rows=2**12)
    model, _ = model_a
    out = model(uncertainty.problem("A").sample_uniform(n, uncertainty.MC_SEED))
    # the throughput equals the chapter's Monte Carlo on the same draw
    ref = uncertainty.monte_carlo("A", n=n)
    assert np.array_equal(out["throughput"], ref.target("throughput"))
    for key, y in out.items():
        row = mc.stats.loc[key]
        assert row["min"] == y.min() and row["max"] == y.max()
        assert row["mean"] == pytest.approx(y.mean(), rel=1e-12, abs=1e-9)
        assert row["std"] == pytest.approx(y.std(ddof=1), rel=1e-10)
        exact = np.percentile(y, [10, 50, 90])
        got = row[["p10", "p50", "p90"]].to_numpy(float)
        assert np.all(np.abs(got - exact) <= row["resolution"]), key
    assert mc.percentile("throughput", 50) == pytest.approx(mc.stats.loc["throughput", "p50"])


def test_monte_carlo_does_not_depend_on_chunking_or_the_cluster():
    one = ls.monte_carlo_large(n=20_000, chunk_rows=2**14)
    other = ls.monte_carlo_large(n=20_000, chunk_rows=2**10)
    pd.testing.assert_frame_equal(one.stats, other.stats, rtol=1e-12)
    for key in one.histograms:  # integer counts: exactly equal
        assert np.array_equal(one.histograms[key][1], other.histograms[key][1])


def test_sobol_equals_salib_on_the_same_samples(model_a):
    model, _ = model_a
    pr = uncertainty.problem("A")
    n_base = 2**14
    res = ls.sobol_large(n_base=n_base, seed=20260407, chunk_rows=2**11, n_batches=8)
    x = salib_sample.sample(
        pr.salib(), n_base, calc_second_order=False, scramble=True, seed=20260407
    )
    assert res.n_evaluations == x.shape[0] == n_base * 22
    out = model(x)
    for key in ("throughput", "npv"):
        ref = salib_analyze.analyze(pr.salib(), out[key], calc_second_order=False, seed=20260407)
        got = res.indices[key]
        # the same estimator on the same samples: equal to rounding, far inside the CI
        assert np.allclose(got["S1"], ref["S1"], rtol=0, atol=1e-10), key
        assert np.allclose(got["ST"], ref["ST"], rtol=0, atol=1e-10), key
        assert np.all(np.abs(got["ST"] - ref["ST"]) <= np.maximum(ref["ST_conf"], 1e-12))
        # batch-means intervals: finite, and never much wider than SALib's bootstrap (which
        # treats the Sobol points as independent, so it overstates a smooth target's error)
        for col in ("S1_conf", "ST_conf"):
            assert np.all(np.isfinite(got[col]) & (got[col] >= 0)), key
            assert np.all(got[col] <= 5 * ref[col] + 1e-12), (key, col)


def test_sobol_of_ishigami_matches_the_analytic_indices():
    res = ls.sobol_large(
        ls.ishigami_model, n_base=2**15, seed=1, problem=ls.ISHIGAMI_PROBLEM, chunk_rows=2**12
    )
    got, exact = res.indices["y"], ls.ISHIGAMI_INDICES
    for col in ("S1", "ST"):
        err = np.abs(got[col] - exact[col])
        assert np.all(err <= 2 * got[f"{col}_conf"] + 2e-3), (col, err)
    assert ls.ISHIGAMI_INDICES["ST"].round(3).tolist() == [0.558, 0.442, 0.244]


def test_sobol_does_not_depend_on_chunking():
    kw = dict(problem=ls.ISHIGAMI_PROBLEM, n_base=2**12, seed=5)
    one = ls.sobol_large(ls.ishigami_model, chunk_rows=2**7, **kw).indices["y"]
    other = ls.sobol_large(ls.ishigami_model, chunk_rows=2**5, **kw).indices["y"]
    pd.testing.assert_frame_equal(one, other, rtol=1e-10)


def test_sobol_on_an_embedded_cluster_is_identical_to_the_loop():
    kw = dict(problem=ls.ISHIGAMI_PROBLEM, n_base=2**12, seed=5, chunk_rows=2**8)
    loop = ls.sobol_large(ls.ishigami_model, **kw)
    dask = ls.sobol_large(ls.ishigami_model, workers=2, **kw)
    pd.testing.assert_frame_equal(loop.indices["y"], dask.indices["y"], check_exact=True)
    assert loop.engine["kind"] == "local-loop"
    assert dask.engine["kind"] == "embedded" and dask.engine["n_workers"] == 2


def _peak_bytes(fn) -> int:
    tracemalloc.start()
    try:
        fn()
        return tracemalloc.get_traced_memory()[1]
    finally:
        tracemalloc.stop()


def test_one_chunk_stays_under_the_stated_ceiling(model_a):
    model, bounds = model_a
    c = 2**12
    shifts = dict.fromkeys(ls.LARGE_TARGETS, 0.0)
    peak = _peak_bytes(lambda: ls._sobol_chunk(model, bounds, 7, 0, c, shifts))
    ceiling = ls.memory_ceiling_bytes(c, bounds.num_vars, len(ls.LARGE_TARGETS))
    assert peak <= ceiling, (peak, ceiling)


def test_memory_does_not_grow_with_the_sample():
    def run(n_base):
        return lambda: ls.sobol_large(
            ls.ishigami_model, n_base=n_base, seed=2, problem=ls.ISHIGAMI_PROBLEM, chunk_rows=2**9
        )

    small, large = _peak_bytes(run(2**13)), _peak_bytes(run(2**16))
    assert large < 1.5 * small, (small, large)  # 8 times the sample, the same memory


def test_salib_memory_formula():
    mem = ls.salib_memory_bytes(10**7, 20)
    assert mem["outputs"] == 8 * 10**7 * 42  # 3.36 GB per target
    assert mem["samples"] == 8 * 10**7 * 42 * 20


@pytest.mark.parametrize(
    ("kwargs", "match"),
    [
        ({"n_base": 1000}, "n_base"),
        ({"n_base": 2**10, "chunk_rows": 3}, "chunk_rows"),
        ({"n_base": 2**10, "n_batches": 2}, "n_batches"),
        ({"n_base": 2**10, "conf_level": 1.5}, "conf_level"),
        ({"n_base": 2**10, "seed": -1}, "seed"),
        ({"n_base": 2**10, "problem": ls.ISHIGAMI_PROBLEM}, "problem"),
        ({"model": 3, "problem": ls.ISHIGAMI_PROBLEM}, "model"),
        ({"model": ls.ishigami_model}, "problem"),
        ({"n_base": 2**10, "workers": 0}, "workers"),
    ],
)
def test_sobol_bad_input(kwargs, match):
    with pytest.raises(ParameterError, match=match):
        ls.sobol_large(**kwargs)


def test_bad_targets_and_bounds():
    with pytest.raises(ParameterError, match="targets"):
        ls.screening_model("A", targets=("nope",))
    with pytest.raises(ParameterError, match="targets"):
        ls.screening_model("A", targets=())
    with pytest.raises(ParameterError, match="base"):
        ls.screening_model("A", base={"span_m": 3})
    with pytest.raises(ParameterError, match="bounds"):
        ls.Bounds(("a",), (1.0,), (0.0,))
    with pytest.raises(ParameterError, match="n:"):
        ls.monte_carlo_large(n=1)


@pytest.mark.parametrize("bad", ["abc", np.array([]), np.ones((2, 3)), None, True, 0.0, 1.0])
def test_sobol_analysis_refuses_a_bad_conf_level(bad):
    with pytest.raises(ParameterError, match="conf_level"):
        uncertainty.sobol_analysis("A", n_base=8, conf_level=bad)


@pytest.mark.parametrize("name", ["chunk_rows", "num_vars", "n_targets", "model_bytes_per_row"])
@pytest.mark.parametrize("bad", [float("nan"), None, [1, 2], "x", -1])
def test_memory_ceiling_refuses_bad_sizes(name, bad):
    with pytest.raises(ParameterError, match=name):
        ls.memory_ceiling_bytes(**{name: bad})
