"""S1, closed-loop tilling-depth control of the light carriage (paper sec:v-s1, models §22).

``run(config, params) -> Result`` (:mod:`.study`) is the chapter's study; the plant, the
controllers and the envelope are in :mod:`.model`, the cable in
:mod:`ctlib.verification.cable_model` (shared with S2).
"""

from ctlib.verification.s1_depth import model
from ctlib.verification.s1_depth.study import DEFAULT_SEED, Config, Result, run

__all__ = ["DEFAULT_SEED", "Config", "Result", "model", "run"]
