"""S4: co-design robustness, the reference draft swept to the conventional level.

``run(config=None, params=None, seed=...) -> Result`` pushes the sweep through screening,
tension balance, auger counts and NPV; ``Config()`` holds the spec's sweep (end point, marked
shortfall, steps, plough band); ``Result.summary()`` is every number the chapter quotes and
``Result.frame()`` the sweep table. The chain is in ``model``.
"""

from ctlib.verification.s4_codesign import model
from ctlib.verification.s4_codesign.study import DEFAULT_SEED, Config, Result, run

__all__ = ["DEFAULT_SEED", "Config", "Result", "model", "run"]
