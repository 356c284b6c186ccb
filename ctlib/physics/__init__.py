"""Cable mechanics, drivetrain, anchor, motor and regeneration (paper sec:physics)."""

from __future__ import annotations

from ctlib.physics.anchor import AUGER_SAFETY_FACTOR, augers_required

__all__ = ["AUGER_SAFETY_FACTOR", "augers_required"]
