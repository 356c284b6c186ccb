"""Energy recoverable on the unloaded return leg (sec:regen) and the carriage's kinetic energy.

On the return leg the carriage lifts no implement, so a four-quadrant drive can recover
the potential energy of a downhill return, less rolling resistance and the conversion
losses (eq:regen). On flat ground the formula is negative and the recovery is zero; the
energy budget therefore does not use it (it uses the effective efficiency, decision D-03).
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike, NDArray

from ctlib.errors import ParameterError
from ctlib.physics.cables import GRAVITY_M_S2
from ctlib.physics.motor import KMH_PER_MS
from ctlib.validation import check_in_range, check_nonnegative, check_positive, check_unit_interval

__all__ = [
    "CARRIAGE_MASS_KG",
    "REGEN_EFFICIENCY",
    "ROLLING_RESISTANCE",
    "credit_energy_j",
    "grade_to_slope_rad",
    "kinetic_energy_j",
    "regen_energy_j",
    "regen_threshold_grade_pct",
    "return_leg_balance",
    "slope_for_regen_rad",
]

#: Conversion efficiency of the four-quadrant drive when regenerating (eq:regen). [-]
REGEN_EFFICIENCY = 0.55
#: Rolling-resistance coefficient of the carriage (eq:regen). [-]
ROLLING_RESISTANCE = 0.06
#: Carriage structural mass (paper tab:codesigned-params note). [kg]
CARRIAGE_MASS_KG = 250.0


def grade_to_slope_rad(grade_pct: ArrayLike) -> NDArray[np.float64] | float:
    """Slope angle of a grade in percent (rise over run x 100), theta = atan(grade / 100) [rad]."""
    g = check_in_range("grade_pct", grade_pct, -1000.0, 1000.0, unit="%")
    out = np.arctan(g / 100)
    return float(out) if np.ndim(out) == 0 else out


def _slope(slope_rad: ArrayLike) -> NDArray[np.float64]:
    return check_in_range(
        "slope_rad",
        slope_rad,
        -np.pi / 2,
        np.pi / 2,
        lower_inclusive=False,
        upper_inclusive=False,
        unit="rad",
    )


def return_leg_balance(
    slope_rad: ArrayLike,
    distance_m: ArrayLike,
    mass_kg: ArrayLike = CARRIAGE_MASS_KG,
    regen_efficiency: ArrayLike = REGEN_EFFICIENCY,
    rolling_resistance: ArrayLike = ROLLING_RESISTANCE,
) -> dict[str, NDArray[np.float64]]:
    """Energy book of a downhill return leg: where the released potential energy goes.

    ``potential_j = rolling_j + recovered_j + conversion_loss_j`` whenever the slope beats the
    rolling resistance; otherwise nothing is recovered and the drive supplies the shortfall
    (``deficit_j``), so ``potential_j + deficit_j = rolling_j`` holds there.

    Parameters
    ----------
    slope_rad : array_like
        Downhill slope of the return leg theta, in (-pi/2, pi/2) (negative = uphill). [rad]
    distance_m : array_like
        Length of the return leg d, >= 0. [m]
    mass_kg : array_like
        Carriage mass m, > 0. [kg]
    regen_efficiency : array_like
        Conversion efficiency eta_r, in (0, 1]. [-]
    rolling_resistance : array_like
        Rolling-resistance coefficient mu_r, >= 0. [-]

    Returns
    -------
    dict of numpy.ndarray
        ``potential_j`` (m g d sin theta), ``rolling_j`` (mu_r m g d cos theta),
        ``recovered_j`` (eq:regen, >= 0), ``conversion_loss_j``, ``deficit_j``. [J]
    """
    theta = _slope(slope_rad)
    d = check_nonnegative("distance_m", distance_m, unit="m")
    m = check_positive("mass_kg", mass_kg, unit="kg")
    eta = check_unit_interval("regen_efficiency", regen_efficiency)
    mu = check_nonnegative("rolling_resistance", rolling_resistance)
    potential = m * GRAVITY_M_S2 * np.sin(theta) * d
    rolling = mu * m * GRAVITY_M_S2 * np.cos(theta) * d
    net = potential - rolling
    surplus = np.maximum(net, 0.0)
    return {
        "potential_j": potential,
        "rolling_j": rolling,
        "recovered_j": eta * surplus,
        "conversion_loss_j": (1 - eta) * surplus,
        "deficit_j": np.maximum(-net, 0.0),
    }


def regen_energy_j(
    slope_rad: ArrayLike,
    distance_m: ArrayLike,
    mass_kg: ArrayLike = CARRIAGE_MASS_KG,
    regen_efficiency: ArrayLike = REGEN_EFFICIENCY,
    rolling_resistance: ArrayLike = ROLLING_RESISTANCE,
) -> NDArray[np.float64] | float:
    """Energy recovered on a return leg, E = max(0, eta_r (m g sin theta - mu_r m g cos theta) d).

    Implements eq:regen, clipped at zero: a drive cannot recover energy it has to spend.

    Parameters
    ----------
    slope_rad, distance_m, mass_kg, regen_efficiency, rolling_resistance : array_like
        As in :func:`return_leg_balance`; defaults 250 kg, 0.55 and 0.06.

    Returns
    -------
    float or numpy.ndarray
        E_regen, >= 0. [J]
    """
    out = return_leg_balance(slope_rad, distance_m, mass_kg, regen_efficiency, rolling_resistance)
    e = out["recovered_j"]
    return float(e) if np.ndim(e) == 0 else e


def regen_threshold_grade_pct(
    rolling_resistance: ArrayLike = ROLLING_RESISTANCE,
) -> NDArray[np.float64] | float:
    """Grade above which eq:regen is positive: tan theta > mu_r, i.e. grade = 100 mu_r [%].

    The paper writes the condition as sin theta > mu_r; the exact one is tan theta > mu_r,
    which puts the threshold at exactly 100 mu_r percent grade (6 % for mu_r = 0.06).
    """
    mu = check_nonnegative("rolling_resistance", rolling_resistance)
    out = 100 * mu
    return float(out) if np.ndim(out) == 0 else out


def kinetic_energy_j(mass_kg: ArrayLike, speed_kmh: ArrayLike) -> NDArray[np.float64] | float:
    """Kinetic energy of the moving carriage, m v**2 / 2 (sec:drivetrain's 'about 40 J').

    Parameters
    ----------
    mass_kg : array_like
        Mass, > 0. [kg]
    speed_kmh : array_like
        Speed, >= 0. [km/h]

    Returns
    -------
    float or numpy.ndarray
        Kinetic energy. [J]
    """
    m = check_positive("mass_kg", mass_kg, unit="kg")
    v = check_nonnegative("speed_kmh", speed_kmh, unit="km/h") / KMH_PER_MS
    out = 0.5 * m * v**2
    return float(out) if np.ndim(out) == 0 else out


def slope_for_regen_rad(
    energy_j: ArrayLike,
    distance_m: ArrayLike,
    mass_kg: ArrayLike = CARRIAGE_MASS_KG,
    regen_efficiency: ArrayLike = REGEN_EFFICIENCY,
    rolling_resistance: ArrayLike = ROLLING_RESISTANCE,
) -> NDArray[np.float64] | float:
    """Downhill slope at which eq:regen returns a given energy (its inverse for E > 0).

    With r = E / (eta_r m g d), sin theta - mu_r cos theta = r has the solution
    theta = atan(mu_r) + asin(r / sqrt(1 + mu_r**2)).

    Parameters
    ----------
    energy_j : array_like
        Energy to recover on the leg, >= 0. [J]
    distance_m : array_like
        Return-leg length, > 0. [m]
    mass_kg, regen_efficiency, rolling_resistance : array_like
        As in :func:`return_leg_balance`.

    Returns
    -------
    float or numpy.ndarray
        theta. [rad]

    Raises
    ------
    ctlib.errors.ParameterError
        If the energy exceeds what even a vertical drop could return.
    """
    e = check_nonnegative("energy_j", energy_j, unit="J")
    d = check_positive("distance_m", distance_m, unit="m")
    m = check_positive("mass_kg", mass_kg, unit="kg")
    eta = check_unit_interval("regen_efficiency", regen_efficiency)
    mu = check_nonnegative("rolling_resistance", rolling_resistance)
    r = e / (eta * m * GRAVITY_M_S2 * d) / np.sqrt(1 + mu**2)
    if np.any(r > 1):
        raise ParameterError(
            f"energy_j: {float(np.max(e)):g} J cannot be recovered over {float(np.min(d)):g} m; "
            "the allowed range is [0, eta_r m g d sqrt(1 + mu_r^2)]"
        )
    out = np.arctan(mu) + np.arcsin(r)
    return float(out) if np.ndim(out) == 0 else out


def credit_energy_j(
    work_j: ArrayLike, eta_one_way: ArrayLike, eta_effective: ArrayLike
) -> NDArray[np.float64] | float:
    """Battery energy the effective-efficiency credit saves on a given mechanical work.

    W / eta_one_way - W / eta_effective: what the four-quadrant credit of the energy budget
    (decision D-03) is worth per round, to compare with what eq:regen can deliver.

    Parameters
    ----------
    work_j : array_like
        Mechanical work, >= 0. [J]
    eta_one_way, eta_effective : array_like
        One-way and effective drivetrain efficiencies, in (0, 1]. [-]

    Returns
    -------
    float or numpy.ndarray
        Energy saved. [J]
    """
    w = check_nonnegative("work_j", work_j, unit="J")
    eta = check_unit_interval("eta_one_way", eta_one_way)
    eff = check_unit_interval("eta_effective", eta_effective)
    out = w / eta - w / eff
    return float(out) if np.ndim(out) == 0 else out
