"""S2, cable safety and durability (paper sec:v-s2, models §23).

``run(config, params) -> Result`` (:mod:`.study`) is the chapter's study; the sub-models are in
:mod:`.model`, the wave check and the wave speeds in :mod:`ctlib.verification.cable_model`
(shared with S1).
"""

from ctlib.verification.s2_cable import model
from ctlib.verification.s2_cable.study import DEFAULT_SEED, Config, Result, run

__all__ = ["DEFAULT_SEED", "Config", "Result", "model", "run"]
