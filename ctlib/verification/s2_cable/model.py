"""Cable safety and durability: snap-back, bending fatigue, replacement, aeroelastic checks (S2).

Implements the verification study of paper sec:v-s2 as specified in spec models §23 and
decision D-41. Four sub-models, all on the three 8 mm ropes of ``ctlib.physics.cables``:

* **Snap-back.** A tensioned rope that parts releases an unloading wave travelling at
  ``c = sqrt(EA / m')``; behind it the rope moves at ``v = T / sqrt(EA m')`` (paper), which
  turns all stored strain energy ``T^2 L / (2 EA)`` into kinetic energy ``m' L v^2 / 2``.
  The exclusion radius is the ballistic range of the free end, ``R = min(L, v^2 / g)``
  [chosen, D-41]. The transverse wave equation used for the modal estimates
  (``c = sqrt(T / mu)``) is checked by the one cable model of S1 and S2
  (:func:`ctlib.verification.cable_model.wave_check`).
* **Bending fatigue** over the drum and the sheave, Feyrer-type power law [chosen, D-41]:
  ``N_b = N* ((D/d) / 25)^b_D (S* / S)^b_S`` with ``S* = 5 % MBL``, ``N* = 1e9`` cycles.
* **Replacement.** UV and abrasion retire the rope every 8 yr (paper); the annualised cost
  line is the economics chapter's (``ctlib.economics.cable_replacement_lines``), not a copy.
* **Aeroelastic.** Vortex shedding ``f_s = St U / d`` against the taut-string modes, and the
  Den Hartog galloping onset of an iced rope
  ``U_c = 4 m_i omega_1 zeta / (rho D_i |H|)`` against the 72 site-month mean winds.

All model functions broadcast over numpy arrays.
"""

from __future__ import annotations

from functools import cache

import numpy as np
import pandas as pd
from numpy.typing import ArrayLike, NDArray

from ctlib import economics, lca, params, screening
from ctlib.data import read_table
from ctlib.energy.sites import load_site, site_ids
from ctlib.energy.wind import AIR_DENSITY_KG_M3
from ctlib.errors import DataFileError, ParameterError
from ctlib.physics.cables import DESIGN_CABLE, GRAVITY_M_S2, cable, cable_table
from ctlib.physics.catenary import taut_string_frequency_hz
from ctlib.validation import as_scalar, check_in_range, check_nonnegative, check_positive
from ctlib.verification.cable_model import axial_wave_speed_m_s

__all__ = [
    "BENDS_PER_ROUND",
    "DEN_HARTOG_COEFF",
    "FATIGUE_DESIGN_RATIO",
    "FATIGUE_EXP_LOAD",
    "FATIGUE_EXP_RATIO",
    "FATIGUE_LOAD_N",
    "FATIGUE_REF_CYCLES",
    "FATIGUE_REF_LOAD_FRACTION",
    "GALLOPING_TENSIONS_N",
    "ICE_DENSITY_KG_M3",
    "ICE_THICKNESS_M",
    "INJURY_THRESHOLD_J",
    "MAX_ICE_THICKNESS_M",
    "REPLACEMENT_SET_LENGTH_M",
    "STROUHAL",
    "STRUCTURAL_DAMPING",
    "bending_cycles_to_failure",
    "bends_per_year",
    "exclusion_radius_m",
    "fatigue_life_yr",
    "galloping_band",
    "galloping_onset_m_s",
    "iced_diameter_m",
    "iced_mass_kg_per_m",
    "line_key",
    "npv_with_cable_line",
    "recoil_kinetic_energy_j",
    "replacement_table",
    "sheave_ratio_for_life",
    "shedding_frequency_hz",
    "site_month_winds",
    "snap_back_curves",
    "snap_back_table",
    "snap_back_velocity_m_s",
    "stored_energy_j",
    "tension_for_energy_n",
    "viv_modes",
]

#: Kinetic energy above which a projectile is taken to injure a person (spec §23). [J]
INJURY_THRESHOLD_J = 80.0

#: Feyrer-type law [chosen, D-41]: design sheave ratio of the normalisation. [-]
FATIGUE_DESIGN_RATIO = 25.0
#: Bending cycles to failure at D/d = 25 and S = S* [chosen, D-41; order-of-magnitude input]. [-]
FATIGUE_REF_CYCLES = 1e9
#: Reference load S* as a fraction of the MBL [chosen, D-41]. [-]
FATIGUE_REF_LOAD_FRACTION = 0.05
#: Exponent of the sheave ratio. [-]
FATIGUE_EXP_RATIO = 2.5
#: Exponent of the load ratio. [-]
FATIGUE_EXP_LOAD = 3.0
#: Rope load of the fatigue check: top of the 1.8-3 kN operating band, 5 % of the Dyneema MBL
#: (spec data §5, models §23). [N]
FATIGUE_LOAD_N = 3000.0
#: Bends per round: drum half-cycle plus the sheave out and back (spec §23). [-]
BENDS_PER_ROUND = 3

#: Length of one replacement rope: 50 m span plus 10 m on drum and terminations [chosen, data §5]. [m]
REPLACEMENT_SET_LENGTH_M = 60.0
#: Bill-of-materials item whose CO2 intensity prices the replacement rope (lca inventory).
_LCA_CABLE_ITEM = "cable (HMPE/steel)"

#: Strouhal number of a circular cylinder in the subcritical range [chosen, spec §23]. [-]
STROUHAL = 0.2
#: Radial ice thickness of the galloping check [chosen, D-41]. [m]
ICE_THICKNESS_M = 0.010
#: Largest radial ice of the galloping check [m]: 0.1 m is beyond the heaviest design glaze
#: (tens of mm radial); the iced-section model of a thin rope means nothing past it.
MAX_ICE_THICKNESS_M = 0.1
#: Density of accreted glaze ice [chosen; gives the 0.555 kg/m iced mass of D-41]. [kg/m3]
ICE_DENSITY_KG_M3 = 900.0
#: Structural damping ratio of the rope [chosen, D-41]. [-]
STRUCTURAL_DAMPING = 0.0025
#: Den Hartog coefficient dC_L/dalpha + C_D of the iced section [chosen, D-41]; < 0 gallops. [-]
DEN_HARTOG_COEFF = -1.0
#: Operating-tension range over which the galloping band is evaluated (spec §23). [N]
GALLOPING_TENSIONS_N = (1500.0, 4000.0)

_LINES_FILE = economics.CABLE_FILE


def _out(x: NDArray[np.float64]) -> NDArray[np.float64] | float:
    return float(x) if np.ndim(x) == 0 else x


# ----------------------------------------------------------------------------------------------
# Snap-back
# ----------------------------------------------------------------------------------------------


def snap_back_velocity_m_s(
    tension_n: ArrayLike, axial_stiffness_n: ArrayLike, mass_kg_per_m: ArrayLike
) -> NDArray[np.float64] | float:
    """Particle velocity behind the unloading wave of a parted rope, v = T / sqrt(EA m').

    Implements the snap-back formula of paper sec:v-s2. The wave runs at c = sqrt(EA / m')
    and removes the strain T / EA, so the rope behind it moves at c T / EA.

    Parameters
    ----------
    tension_n : array_like
        Tension at release, >= 0. [N]
    axial_stiffness_n : array_like
        Axial stiffness EA, > 0. [N]
    mass_kg_per_m : array_like
        Linear mass m', > 0. [kg/m]

    Returns
    -------
    float or numpy.ndarray
        Recoil velocity. [m/s]

    Raises
    ------
    ctlib.errors.ParameterError
        Negative tension or non-positive EA or m'.
    """
    t = check_nonnegative("tension_n", tension_n, unit="N")
    ea = check_positive("axial_stiffness_n", axial_stiffness_n, unit="N")
    m = check_positive("mass_kg_per_m", mass_kg_per_m, unit="kg/m")
    return _out(t / np.sqrt(ea * m))


def stored_energy_j(
    tension_n: ArrayLike, axial_stiffness_n: ArrayLike, span_m: ArrayLike
) -> NDArray[np.float64] | float:
    """Elastic strain energy of a uniformly tensioned rope, T^2 L / (2 EA) [J].

    Parameters
    ----------
    tension_n : array_like
        Tension, >= 0. [N]
    axial_stiffness_n : array_like
        EA, > 0. [N]
    span_m : array_like
        Tensioned length, > 0. [m]
    """
    t = check_nonnegative("tension_n", tension_n, unit="N")
    ea = check_positive("axial_stiffness_n", axial_stiffness_n, unit="N")
    span = check_positive("span_m", span_m, unit="m")
    return _out(t**2 * span / (2 * ea))


def recoil_kinetic_energy_j(
    velocity_m_s: ArrayLike, mass_kg_per_m: ArrayLike, span_m: ArrayLike
) -> NDArray[np.float64] | float:
    """Kinetic energy of the whole span moving at the recoil velocity, m' L v^2 / 2 [J].

    Equal to :func:`stored_energy_j` at ``v = snap_back_velocity_m_s(T, EA, m')``: the
    unloading wave converts all strain energy into motion (the energy balance of the model).

    Parameters
    ----------
    velocity_m_s : array_like
        Recoil velocity, >= 0. [m/s]
    mass_kg_per_m : array_like
        m', > 0. [kg/m]
    span_m : array_like
        Length in motion, > 0. [m]
    """
    v = check_nonnegative("velocity_m_s", velocity_m_s, unit="m/s")
    m = check_positive("mass_kg_per_m", mass_kg_per_m, unit="kg/m")
    span = check_positive("span_m", span_m, unit="m")
    return _out(0.5 * m * span * v**2)


def tension_for_energy_n(
    energy_j: ArrayLike, axial_stiffness_n: ArrayLike, span_m: ArrayLike
) -> NDArray[np.float64] | float:
    """Tension at which the rope stores ``energy_j``, sqrt(2 EA E / L) [N].

    The inverse of :func:`stored_energy_j`.
    """
    e = check_nonnegative("energy_j", energy_j, unit="J")
    ea = check_positive("axial_stiffness_n", axial_stiffness_n, unit="N")
    span = check_positive("span_m", span_m, unit="m")
    return _out(np.sqrt(2 * ea * e / span))


def exclusion_radius_m(velocity_m_s: ArrayLike, span_m: ArrayLike) -> NDArray[np.float64] | float:
    """Exclusion radius around a rope end, R = min(L, v^2 / g) [chosen, D-41] [m].

    v^2 / g is the longest ballistic throw of a free end leaving at v; the rope cannot carry
    its end farther than its own length.

    Parameters
    ----------
    velocity_m_s : array_like
        Recoil velocity, >= 0. [m/s]
    span_m : array_like
        Span (free length), > 0. [m]
    """
    v = check_nonnegative("velocity_m_s", velocity_m_s, unit="m/s")
    span = check_positive("span_m", span_m, unit="m")
    return _out(np.minimum(span, v**2 / GRAVITY_M_S2))


def _span(span_m: float | None) -> float:
    """The span argument as one positive number (``None``: the reference span) [m]."""
    if span_m is None:
        return float(params.reference().span_m)
    return as_scalar("span_m", check_positive("span_m", span_m, unit="m"))


def snap_back_curves(tension_n: ArrayLike, span_m: float | None = None) -> pd.DataFrame:
    """Recoil velocity, exclusion radius and stored energy of every rope over a tension sweep.

    Parameters
    ----------
    tension_n : array_like
        1-D tension grid, >= 0 (fig:f25a uses 0.5-15 kN). [N]
    span_m : float, optional
        Span; default the reference 50 m. [m]

    Returns
    -------
    pandas.DataFrame
        Long form: ``cable_id, tension_n, velocity_m_s, radius_m, energy_j``.
    """
    t = np.atleast_1d(check_nonnegative("tension_n", tension_n, unit="N"))
    if t.ndim != 1:
        raise ParameterError(f"tension_n: expected a 1-D grid, got shape {t.shape}")
    span = _span(span_m)
    ropes = cable_table()
    ea = ropes["axial_stiffness_n"].to_numpy()[:, None]
    m = ropes["mass_kg_per_m"].to_numpy()[:, None]
    v = snap_back_velocity_m_s(t[None, :], ea, m)
    return pd.DataFrame(
        {
            "cable_id": np.repeat(ropes.index.to_numpy(), t.size),
            "tension_n": np.tile(t, len(ropes)),
            "velocity_m_s": np.ravel(v),
            "radius_m": np.ravel(exclusion_radius_m(v, span)),
            "energy_j": np.ravel(stored_energy_j(t[None, :], ea, span)),
        }
    )


def snap_back_table(span_m: float | None = None) -> pd.DataFrame:
    """Snap-back of each rope at its rated working load (20 % MBL; D-41), indexed by rope id.

    Columns: ``working_load_n, velocity_m_s, energy_j, radius_m, wave_speed_m_s,
    injury_tension_n`` (tension at which the stored energy reaches
    :data:`INJURY_THRESHOLD_J`).
    """
    span = _span(span_m)
    ropes = cable_table()
    t = ropes["rated_working_load_n"].to_numpy()
    ea = ropes["axial_stiffness_n"].to_numpy()
    m = ropes["mass_kg_per_m"].to_numpy()
    v = snap_back_velocity_m_s(t, ea, m)
    return pd.DataFrame(
        {
            "working_load_n": t,
            "velocity_m_s": v,
            "energy_j": stored_energy_j(t, ea, span),
            "radius_m": exclusion_radius_m(v, span),
            "wave_speed_m_s": axial_wave_speed_m_s(ea, m),
            "injury_tension_n": tension_for_energy_n(INJURY_THRESHOLD_J, ea, span),
        },
        index=ropes.index,
    )


# ----------------------------------------------------------------------------------------------
# Bending fatigue and replacement
# ----------------------------------------------------------------------------------------------


def bending_cycles_to_failure(
    sheave_ratio: ArrayLike, load_n: ArrayLike, mbl_n: ArrayLike
) -> NDArray[np.float64] | float:
    """Bending cycles to failure, Feyrer-type power law [chosen, D-41].

    N_b = N* ((D/d) / 25)^b_D (S* / S)^b_S with S* = 0.05 MBL, N* = 1e9, b_D = 2.5,
    b_S = 3.0 (after the form of Feyrer 2015; the constants are an order-of-magnitude input).

    Parameters
    ----------
    sheave_ratio : array_like
        Sheave-to-rope diameter ratio D/d, > 0. [-]
    load_n : array_like
        Rope load while bending, > 0. [N]
    mbl_n : array_like
        Minimum breaking load, > 0. [N]

    Returns
    -------
    float or numpy.ndarray
        Cycles to failure. [-]
    """
    ratio = check_positive("sheave_ratio", sheave_ratio)
    s = check_positive("load_n", load_n, unit="N")
    mbl = check_positive("mbl_n", mbl_n, unit="N")
    s_ref = FATIGUE_REF_LOAD_FRACTION * mbl
    return _out(
        FATIGUE_REF_CYCLES
        * (ratio / FATIGUE_DESIGN_RATIO) ** FATIGUE_EXP_RATIO
        * (s_ref / s) ** FATIGUE_EXP_LOAD
    )


def bends_per_year(p: params.ReferenceParams | None = None) -> NDArray[np.float64] | float:
    """Bending cycles per year: 3 bends per round x rounds per year of the screening model.

    Rounds per year = off-grid decares per day x rounds per decare x operating days
    (11.6 x 13.33 x 170 = 26 300 at the reference). [1/yr]
    """
    p = params.reference() if p is None else p
    r = screening.evaluate(p)
    rounds = r.decares_per_day * r.rounds_per_decare * np.asarray(p.op_days_per_year, dtype=float)
    return _out(BENDS_PER_ROUND * np.asarray(rounds, dtype=float))


def fatigue_life_yr(
    sheave_ratio: ArrayLike,
    load_n: ArrayLike,
    mbl_n: ArrayLike,
    bends_per_yr: ArrayLike,
) -> NDArray[np.float64] | float:
    """Bending-fatigue life in years, N_b / (bends per year) [yr].

    Parameters
    ----------
    sheave_ratio, load_n, mbl_n : array_like
        As in :func:`bending_cycles_to_failure`.
    bends_per_yr : array_like
        Bending cycles per year, > 0 (:func:`bends_per_year`). [1/yr]
    """
    n = check_positive("bends_per_yr", bends_per_yr, unit="1/yr")
    return _out(np.asarray(bending_cycles_to_failure(sheave_ratio, load_n, mbl_n)) / n)


def sheave_ratio_for_life(
    life_yr: ArrayLike,
    load_n: ArrayLike,
    mbl_n: ArrayLike,
    bends_per_yr: ArrayLike,
) -> NDArray[np.float64] | float:
    """Sheave ratio D/d at which the bending-fatigue life equals ``life_yr`` [-].

    The inverse of :func:`fatigue_life_yr`; below it, fatigue rather than UV/abrasion ends the rope.

    Parameters
    ----------
    life_yr : array_like
        Target life, > 0. [yr]
    load_n, mbl_n : array_like
        Rope load and breaking load, > 0. [N]
    bends_per_yr : array_like
        Bending cycles per year, > 0. [1/yr]
    """
    life = check_positive("life_yr", life_yr, unit="yr")
    n = check_positive("bends_per_yr", bends_per_yr, unit="1/yr")
    at_design = np.asarray(bending_cycles_to_failure(FATIGUE_DESIGN_RATIO, load_n, mbl_n))
    return _out(FATIGUE_DESIGN_RATIO * (life * n / at_design) ** (1 / FATIGUE_EXP_RATIO))


def line_key(cable_id: str) -> str:
    """Key of ``economics.cable_replacement_lines()`` for a rope.

    Its material family, the first word of the rope id (``steel``, ``dyneema``, ``uhmwpe``).
    """
    cable(cable_id)  # validates the id
    return cable_id.split("_")[0]


@cache
def _intervals() -> dict[str, float]:
    table = read_table(_LINES_FILE, required_columns=("cable", "replacement_interval_yr"))
    values = pd.to_numeric(table["replacement_interval_yr"], errors="coerce")
    if (~np.isfinite(values) | (values <= 0)).any():
        raise DataFileError(f"{_LINES_FILE}: replacement_interval_yr must be positive numbers")
    return {str(k): float(v) for k, v in zip(table["cable"], values, strict=True)}


def _cable_intensity_kg_co2e_per_kg() -> float:
    inv = lca.inventory()
    row = inv[inv["item"] == _LCA_CABLE_ITEM]
    if row.empty:
        raise DataFileError(f"{lca.INVENTORY_FILE}: item {_LCA_CABLE_ITEM!r} is missing")
    return float(row["kg_co2e_per_unit"].iloc[0])


def replacement_table(
    sheave_ratio: float = FATIGUE_DESIGN_RATIO,
    load_n: float = FATIGUE_LOAD_N,
    p: params.ReferenceParams | None = None,
) -> pd.DataFrame:
    """Replacement of each rope that has a cost line in the economics chapter.

    The UV/abrasion interval and the annual cost are read from the economics chapter's data
    (``economics.cable_replacement_lines()``); the bending-fatigue life at ``sheave_ratio``
    and ``load_n`` decides whether fatigue or UV/abrasion governs. The CO2 line prices a
    60 m replacement rope at the lca inventory's cable intensity (1.9 kg CO2e/kg).
    ``p`` (default the reference) sets the bends per year (:func:`bends_per_year`).

    Returns
    -------
    pandas.DataFrame
        Indexed by rope id: ``line, eur_per_yr, uv_interval_yr, fatigue_life_yr,
        interval_yr, governing, eur_per_replacement, eur_per_m, rope_mass_kg,
        kg_co2e_per_yr``.

    Raises
    ------
    ctlib.errors.ParameterError
        ``sheave_ratio`` or ``load_n`` not one positive finite number.
    """
    sheave_ratio = as_scalar("sheave_ratio", check_positive("sheave_ratio", sheave_ratio))
    load_n = as_scalar("load_n", check_positive("load_n", load_n, unit="N"))
    lines = economics.cable_replacement_lines()
    intervals = _intervals()
    ropes = cable_table()
    keys = [line_key(i) for i in ropes.index]
    keep = [k in lines for k in keys]
    ropes = ropes[keep]
    keys = [k for k, kept in zip(keys, keep, strict=True) if kept]
    cost = np.array([lines[k] for k in keys])
    uv = np.array([intervals[k] for k in keys])
    life = np.asarray(
        fatigue_life_yr(sheave_ratio, load_n, ropes["mbl_n"].to_numpy(), bends_per_year(p))
    )
    interval = np.minimum(uv, life)
    mass = ropes["mass_kg_per_m"].to_numpy() * REPLACEMENT_SET_LENGTH_M
    return pd.DataFrame(
        {
            "line": keys,
            "eur_per_yr": cost,
            "uv_interval_yr": uv,
            "fatigue_life_yr": life,
            "interval_yr": interval,
            "governing": np.where(life > uv, "UV/abrasion", "bending fatigue"),
            "eur_per_replacement": cost * uv,
            "eur_per_m": cost * uv / REPLACEMENT_SET_LENGTH_M,
            "rope_mass_kg": mass,
            "kg_co2e_per_yr": mass * _cable_intensity_kg_co2e_per_kg() / interval,
        },
        index=ropes.index,
    )


def npv_with_cable_line(key: str) -> dict[str, float]:
    """Replacement-frame NPV [EUR] and discounted payback [yr] with a cable line added.

    The reference with the economics chapter's cable line ``key`` (``steel`` or ``dyneema``) added.
    """
    lines = economics.cable_replacement_lines()
    if key not in lines:
        raise ParameterError(f"key: unknown cable line {key!r}; known lines are {sorted(lines)}")
    p = params.reference(cable_replacement_eur_per_yr=lines[key])
    return {
        "eur_per_yr": lines[key],
        "npv_eur": float(economics.npv_replacement_eur(p)),
        "payback_yr": float(economics.discounted_payback_yr(p)),
    }


# ----------------------------------------------------------------------------------------------
# Aeroelastic checks
# ----------------------------------------------------------------------------------------------


def shedding_frequency_hz(
    wind_m_s: ArrayLike, diameter_m: ArrayLike, strouhal: float = STROUHAL
) -> NDArray[np.float64] | float:
    """Vortex-shedding frequency f_s = St U / d [Hz].

    Parameters
    ----------
    wind_m_s : array_like
        Wind speed, >= 0. [m/s]
    diameter_m : array_like
        Rope diameter, > 0. [m]
    strouhal : float
        Strouhal number, > 0. [-]
    """
    u = check_nonnegative("wind_m_s", wind_m_s, unit="m/s")
    d = check_positive("diameter_m", diameter_m, unit="m")
    st = check_positive("strouhal", strouhal)
    return _out(st * u / d)


def viv_modes(
    wind_m_s: ArrayLike,
    tension_n: ArrayLike = 1800.0,
    cable_id: str = DESIGN_CABLE,
    span_m: float | None = None,
) -> NDArray[np.float64] | float:
    """Mode number whose taut-string frequency matches the shedding frequency, f_s / f_1 [-].

    A mode number well above 1 means the shedding frequency falls inside the dense modal
    spectrum (spacing f_1), so some mode can lock in whatever the wind.
    """
    rope = cable(cable_id)
    f_s = np.asarray(shedding_frequency_hz(wind_m_s, rope.diameter_mm / 1e3))
    f_1 = np.asarray(taut_string_frequency_hz(tension_n, rope.mass_kg_per_m, _span(span_m)))
    return _out(f_s / f_1)


def iced_diameter_m(
    diameter_m: ArrayLike, ice_thickness_m: ArrayLike = ICE_THICKNESS_M
) -> NDArray[np.float64] | float:
    """Outer diameter of a rope with uniform radial ice, d + 2 t [m]."""
    d = check_positive("diameter_m", diameter_m, unit="m")
    t = check_nonnegative("ice_thickness_m", ice_thickness_m, unit="m")
    return _out(d + 2 * t)


def iced_mass_kg_per_m(
    cable_id: str = DESIGN_CABLE, ice_thickness_m: ArrayLike = ICE_THICKNESS_M
) -> NDArray[np.float64] | float:
    """Linear mass of a rope with radial ice, m' + rho_ice pi (D_i^2 - d^2) / 4 [kg/m]."""
    rope = cable(cable_id)
    d = rope.diameter_mm / 1e3
    d_i = np.asarray(iced_diameter_m(d, ice_thickness_m))
    return _out(rope.mass_kg_per_m + ICE_DENSITY_KG_M3 * np.pi / 4 * (d_i**2 - d**2))


def galloping_onset_m_s(
    tension_n: ArrayLike,
    cable_id: str = DESIGN_CABLE,
    *,
    span_m: float | None = None,
    ice_thickness_m: float = ICE_THICKNESS_M,
    damping_ratio: float = STRUCTURAL_DAMPING,
    den_hartog_coeff: float = DEN_HARTOG_COEFF,
    air_density_kg_m3: float = AIR_DENSITY_KG_M3,
) -> NDArray[np.float64] | float:
    """Den Hartog galloping onset speed of the iced rope, U_c = 4 m_i omega_1 zeta / (rho D_i abs(H)).

    Implements the Den Hartog criterion of paper sec:v-s2 with the constants of D-41;
    omega_1 = 2 pi f_1 is the fundamental of the taut iced rope (T / m_i). Winds above U_c
    can drive the first mode into galloping.

    Parameters
    ----------
    tension_n : array_like
        Rope tension, > 0. [N]
    cable_id : str
        Rope of ``data/cable_properties.csv``; default the design rope.
    span_m : float, optional
        Span; default the reference 50 m. [m]
    ice_thickness_m : float
        Radial ice, in (0, :data:`MAX_ICE_THICKNESS_M`]. [m]
    damping_ratio : float
        Structural damping ratio zeta, > 0. [-]
    den_hartog_coeff : float
        H = dC_L/dalpha + C_D; must be negative (a section with H >= 0 cannot gallop). [-]
    air_density_kg_m3 : float
        Air density, > 0. [kg/m3]

    Returns
    -------
    float or numpy.ndarray
        Onset wind speed. [m/s]

    Raises
    ------
    ctlib.errors.ParameterError
        Non-positive tension, ice, damping or density, or H >= 0.
    """
    zeta = check_positive("damping_ratio", damping_ratio)
    rho = check_positive("air_density_kg_m3", air_density_kg_m3, unit="kg/m3")
    ice = check_in_range(
        "ice_thickness_m",
        ice_thickness_m,
        0.0,
        MAX_ICE_THICKNESS_M,
        lower_inclusive=False,
        unit="m",
    )
    h = check_in_range(
        "den_hartog_coeff", den_hartog_coeff, None, 0.0, upper_inclusive=False
    )  # H >= 0 is stable: no onset speed exists
    rope = cable(cable_id)
    m_i = np.asarray(iced_mass_kg_per_m(cable_id, ice))
    d_i = np.asarray(iced_diameter_m(rope.diameter_mm / 1e3, ice))
    omega_1 = 2 * np.pi * np.asarray(taut_string_frequency_hz(tension_n, m_i, _span(span_m)))
    return _out(4 * m_i * omega_1 * zeta / (rho * d_i * np.abs(h)))


def galloping_band(cable_id: str = DESIGN_CABLE) -> tuple[float, float]:
    """Galloping onset speeds at the ends of the 1.5-4 kN operating-tension range [m/s]."""
    lo, hi = galloping_onset_m_s(np.array(GALLOPING_TENSIONS_N), cable_id)
    return float(lo), float(hi)


def site_month_winds() -> pd.DataFrame:
    """The monthly mean winds of every bundled site (6 x 12 = 72 rows).

    Columns ``site_id, month, wind_m_s``.
    """
    ids = site_ids()
    winds = np.array([load_site(s).wind_m_s for s in ids])
    return pd.DataFrame(
        {
            "site_id": np.repeat(ids, 12),
            "month": np.tile(np.arange(1, 13), len(ids)),
            "wind_m_s": winds.ravel(),
        }
    )
