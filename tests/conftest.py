"""Shared test configuration."""

from __future__ import annotations

import matplotlib
from hypothesis import settings

matplotlib.use("Agg")  # tests never open a window

# Property tests: no wall-clock deadline (CI machines are shared and noisy), a derandomised
# search so every run explores the same examples, and no example database on disk.
settings.register_profile("ctlib", deadline=None, derandomize=True, database=None)
settings.load_profile("ctlib")
