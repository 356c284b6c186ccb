"""S7: the lateral capacity of one helical auger from a nonlinear p–y pile model.

``run(config=None, params=None, seed=...) -> Result`` solves every case; ``Config()`` holds the
spec's set-up (shaft, deflection limit, mesh, group, safety factors); ``Result.summary()`` is
every number the chapter quotes and ``Result.frame()`` the capacity table. The solver is in
``model``.
"""

from ctlib.verification.s7_pile import model
from ctlib.verification.s7_pile.study import DEFAULT_SEED, Config, Result, run, soil_frame

__all__ = ["DEFAULT_SEED", "Config", "Result", "model", "run", "soil_frame"]
