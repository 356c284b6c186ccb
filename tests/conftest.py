"""Shared test configuration."""

from __future__ import annotations

import matplotlib

matplotlib.use("Agg")  # tests never open a window
