"""S3 at the study's scale: a 3-D soft-sphere DEM of the co-designed tine (models.md §24).

``run(config, seed) -> Result`` packs the bed and runs every pass; ``Config()`` holds the
spec's values and ``Config.reduced()`` a CI-sized bed. The numba kernel is in ``engine``;
``python -m ctlib.verification.s3_soil_tool.sweep`` writes the sweep as an artefact.

Chapter 16 shows the 2-D study with the same face, :mod:`.lab2d` (``lab2d.run(config,
params, seed) -> lab2d.Result`` with ``summary()`` and ``frame()``), over the plane-strain DEM
:mod:`.dem2d` and the analytic wedge :mod:`.wedge`.
"""

from ctlib.verification.s3_soil_tool.study import (
    DEFAULT_SEED,
    Bed,
    Config,
    CutResult,
    Result,
    cases,
    cut,
    pack_bed,
    run,
    tilth_comparison,
    trends,
)

__all__ = [
    "DEFAULT_SEED",
    "Bed",
    "Config",
    "CutResult",
    "Result",
    "cases",
    "cut",
    "pack_bed",
    "run",
    "tilth_comparison",
    "trends",
]
