"""Shared test configuration."""

from __future__ import annotations

import logging

import matplotlib
import pytest
from hypothesis import settings

matplotlib.use("Agg")  # tests never open a window

# Property tests: no wall-clock deadline (CI machines are shared and noisy), a derandomised
# search so every run explores the same examples, and no example database on disk.
settings.register_profile("ctlib", deadline=None, derandomize=True, database=None)
settings.load_profile("ctlib")


def local_cluster(n_workers: int):
    """A Dask LocalCluster of ``n_workers`` single-thread worker processes, localhost only."""
    import distributed

    return distributed.LocalCluster(
        n_workers=n_workers,
        threads_per_worker=1,
        processes=True,
        host="127.0.0.1",
        dashboard_address="127.0.0.1:0",
        silence_logs=logging.ERROR,
    )


@pytest.fixture(scope="session")
def make_cluster():
    """:func:`local_cluster`, for the test modules (a conftest is not imported by name)."""
    return local_cluster


@pytest.fixture(scope="session")
def one_worker_scheduler():
    """Address of a Dask scheduler with one single-thread worker process, for this session.

    The tests of what a run writes, keeps or refuses do not depend on the cluster; sharing one
    spares each run the start of an embedded cluster and its worker's imports. The embedded
    path has tests of its own (``test_run_studies_collects_glue...``, the signal tests, and
    ``test_studies_dask.py``).
    """
    with local_cluster(1) as cluster:
        yield cluster.scheduler_address
