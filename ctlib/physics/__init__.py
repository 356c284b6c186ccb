"""Cable mechanics, drivetrain, anchor, motor and regeneration (paper sec:physics).

Sub-modules, one per sub-model:

``cables``
    The three 8 mm ropes of ``data/cable_properties.csv`` (:func:`~ctlib.physics.cables.cable`).
``catenary``
    Exact and parabolic sag, arc length, end tension, stretch, sag-floor tension (sec:catenary).
``tension``
    Draft-bound vs sag-bound tension balance (sec:tension-balance).
``anchor``
    Capacity references and helical-auger counts (sec:anchor).
``drivetrain``
    Six-component one-way chain, presets and the regen-credited effective efficiency.
``motor``
    Continuous and peak motor power (sec:motor).
``regen``
    Return-leg regeneration and carriage kinetic energy (sec:regen).
``invariants``
    Analytic invariants of all of the above, runnable as checks.
``work``
    Mechanical work of one round (eq:pass).
``drafts``
    Per-implement drafts from the soil chapter, with the paper's loads as fallback.
``chapter``
    The physics chapter's numbers (:func:`~ctlib.physics.chapter.summary`, units in the keys) and tables.

The most used functions are re-exported here.
"""

from __future__ import annotations

from ctlib.physics.anchor import (
    ANCHOR_AUGERS,
    AUGER_SAFETY_FACTOR,
    allowable_load_n,
    anchor_zone,
    auger_capacity_n,
    auger_table,
    augers_required,
    nominal_capacity_n,
)
from ctlib.physics.cables import DESIGN_CABLE, GRAVITY_M_S2, Cable, cable, cable_ids, cable_table
from ctlib.physics.catenary import (
    arc_length_m,
    elastic_stretch_m,
    end_tension_n,
    sag_exact_m,
    sag_floor_tension_n,
    sag_parabolic_m,
    tension_for_sag_n,
)
from ctlib.physics.chapter import summary
from ctlib.physics.drivetrain import (
    chain_efficiency,
    component_efficiencies,
    decomposition_table,
    effective_efficiency,
    one_way_efficiency,
)
from ctlib.physics.motor import implement_motor_power, motor_power_w, motor_table
from ctlib.physics.regen import kinetic_energy_j, regen_energy_j, return_leg_balance
from ctlib.physics.tension import TensionBalance, sag_bound_threshold_n, tension_balance

__all__ = [
    "ANCHOR_AUGERS",
    "AUGER_SAFETY_FACTOR",
    "DESIGN_CABLE",
    "GRAVITY_M_S2",
    "Cable",
    "TensionBalance",
    "allowable_load_n",
    "anchor_zone",
    "arc_length_m",
    "auger_capacity_n",
    "auger_table",
    "augers_required",
    "cable",
    "cable_ids",
    "cable_table",
    "chain_efficiency",
    "component_efficiencies",
    "decomposition_table",
    "effective_efficiency",
    "elastic_stretch_m",
    "end_tension_n",
    "implement_motor_power",
    "kinetic_energy_j",
    "motor_power_w",
    "motor_table",
    "nominal_capacity_n",
    "one_way_efficiency",
    "regen_energy_j",
    "return_leg_balance",
    "sag_bound_threshold_n",
    "sag_exact_m",
    "sag_floor_tension_n",
    "sag_parabolic_m",
    "summary",
    "tension_balance",
    "tension_for_sag_n",
]
