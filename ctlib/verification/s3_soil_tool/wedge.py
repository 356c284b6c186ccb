"""Analytic soil-cutting wedge for a narrow tine (S3, sec:v-s3; models.md §24).

A tine of width ``w`` and rake angle ``alpha`` working at depth ``d`` pushes a soil wedge
that fails along a plane inclined at ``beta`` to the horizontal, with two side crescents
(Godwin & Spoor) spreading ``r sin(rho)`` to each side. The McKyes-type force balance gives
the total tool force

    P = w (gamma d^2 N_gamma + c d N_c + q d N_q + c_a d N_ca),

and the failure angle is the one that minimises ``P`` (the soil fails along the easiest
plane). The horizontal draft is ``H = P sin(alpha + delta) + c_a d w cot(alpha)``.

The chosen constants (phi = 30 deg, delta = 20 deg, alpha = 45 deg, rho = 45 deg,
gamma = 1625 g, q = c_a = 0) are those of the spec; the cohesionless case (c = 0) is a lower
bound, and the field cohesion ``FIELD_COHESION_PA`` (2.11 kPa) is set so the 5-cm field
tine needs 2.3 kN at 40 cm (decision D-39).
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike, NDArray

from ctlib import validation
from ctlib.constants import GRAVITY_M_S2

__all__ = [
    "BULK_DENSITY_KG_PER_M3",
    "FIELD_COHESION_PA",
    "FIELD_TINE_WIDTH_M",
    "G_M_PER_S2",
    "disturbed_area_m2",
    "draft_n",
    "failure_angle_rad",
]

G_M_PER_S2 = GRAVITY_M_S2  # one constant for the book (ctlib.constants)
#: Bulk density of the tilled bed [kg/m3] (the DEM bed packs to it as well).
BULK_DENSITY_KG_PER_M3 = 1625.0
#: Cohesion giving 2.3 kN for the 5-cm field tine at 40 cm [Pa] (D-39, chosen).
FIELD_COHESION_PA = 2110.0
#: Width of the field tine of fig:f26(b) [m].
FIELD_TINE_WIDTH_M = 0.05

_BETA_GRID_RAD = np.deg2rad(np.linspace(5.0, 85.0, 1601))


def _factors(
    d: NDArray[np.float64],
    w: NDArray[np.float64],
    alpha: NDArray[np.float64],
    beta: NDArray[np.float64],
    phi: NDArray[np.float64],
    delta: NDArray[np.float64],
    rho: NDArray[np.float64],
) -> tuple[NDArray[np.float64], ...]:
    """Dimensionless N-factors of the wedge (all arguments broadcast)."""
    cot_a = 1.0 / np.tan(alpha)
    cot_b = 1.0 / np.tan(beta)
    s = np.sin(alpha + delta + beta + phi)
    r = d * (cot_a + cot_b)  # forward reach of the failure plane at the surface
    n_gamma = (cot_a + cot_b) * np.sin(beta + phi) / (2 * s) * (1 + 2 * r / (3 * w) * np.sin(rho))
    n_c = np.cos(phi) / (np.sin(beta) * s) * (1 + r / w * np.sin(rho))
    n_q = (cot_a + cot_b) * np.sin(beta + phi) / s * (1 + r / w * np.sin(rho))
    n_ca = -np.cos(alpha + beta + phi) / (np.sin(alpha) * s)
    return n_gamma, n_c, n_q, n_ca


def _validated(
    depth_m: ArrayLike,
    width_m: ArrayLike,
    phi_deg: ArrayLike,
    cohesion_pa: ArrayLike,
    alpha_deg: ArrayLike,
    delta_deg: ArrayLike,
    rho_deg: ArrayLike,
    bulk_density_kg_per_m3: ArrayLike,
) -> tuple[NDArray[np.float64], ...]:
    d = validation.check_in_range("depth_m", depth_m, 0.0, 2.0, unit="m")
    w = validation.check_in_range("width_m", width_m, 0.0, 5.0, lower_inclusive=False, unit="m")
    phi = validation.check_in_range("phi_deg", phi_deg, 0.0, 60.0, unit="deg")
    c = validation.check_in_range("cohesion_pa", cohesion_pa, 0.0, 1e6, unit="Pa")
    alpha = validation.check_in_range("alpha_deg", alpha_deg, 5.0, 90.0, unit="deg")
    delta = validation.check_in_range("delta_deg", delta_deg, 0.0, 45.0, unit="deg")
    rho = validation.check_in_range("rho_deg", rho_deg, 0.0, 90.0, unit="deg")
    dens = validation.check_in_range(
        "bulk_density_kg_per_m3", bulk_density_kg_per_m3, 500.0, 3000.0, unit="kg/m3"
    )
    return d, w, np.deg2rad(phi), c, np.deg2rad(alpha), np.deg2rad(delta), np.deg2rad(rho), dens


def _force_on_grid(
    d: NDArray[np.float64],
    w: NDArray[np.float64],
    phi: NDArray[np.float64],
    c: NDArray[np.float64],
    alpha: NDArray[np.float64],
    delta: NDArray[np.float64],
    rho: NDArray[np.float64],
    dens: NDArray[np.float64],
) -> NDArray[np.float64]:
    """Total tool force P [N] for every failure angle of the grid (last axis)."""
    args = np.broadcast_arrays(d, w, phi, c, alpha, delta, rho, dens)
    d, w, phi, c, alpha, delta, rho, dens = (a[..., None] for a in args)
    n_gamma, n_c, _, _ = _factors(d, w, alpha, _BETA_GRID_RAD, phi, delta, rho)
    gamma = dens * G_M_PER_S2
    # q = c_a = 0 (no surcharge, no adhesion): those terms vanish.
    force = w * (gamma * d**2 * n_gamma + c * d * n_c)
    # Angles where the wedge cannot close (sin(...) <= 0) are not admissible failure planes.
    s = np.sin(alpha + delta + _BETA_GRID_RAD + phi)
    return np.where(s > 1e-9, force, np.inf)


def failure_angle_rad(
    depth_m: ArrayLike,
    width_m: ArrayLike,
    phi_deg: ArrayLike = 30.0,
    cohesion_pa: ArrayLike = 0.0,
    alpha_deg: ArrayLike = 45.0,
    delta_deg: ArrayLike = 20.0,
    rho_deg: ArrayLike = 45.0,
    bulk_density_kg_per_m3: ArrayLike = BULK_DENSITY_KG_PER_M3,
) -> NDArray[np.float64]:
    """Failure-plane angle beta [rad] minimising the wedge force (grid of 0.05 deg on [5, 85] deg).

    Arguments as :func:`draft_n`.
    """
    args = _validated(
        depth_m,
        width_m,
        phi_deg,
        cohesion_pa,
        alpha_deg,
        delta_deg,
        rho_deg,
        bulk_density_kg_per_m3,
    )
    force = _force_on_grid(*args)
    return _BETA_GRID_RAD[np.argmin(force, axis=-1)]


def draft_n(
    depth_m: ArrayLike,
    width_m: ArrayLike,
    phi_deg: ArrayLike = 30.0,
    cohesion_pa: ArrayLike = 0.0,
    alpha_deg: ArrayLike = 45.0,
    delta_deg: ArrayLike = 20.0,
    rho_deg: ArrayLike = 45.0,
    bulk_density_kg_per_m3: ArrayLike = BULK_DENSITY_KG_PER_M3,
) -> NDArray[np.float64]:
    """Horizontal draft of a narrow tine from the McKyes-type wedge [N] (models.md §24).

    ``P = w (gamma d^2 N_gamma + c d N_c)`` minimised over the failure angle
    beta in [5, 85] deg, then ``H = P sin(alpha + delta)`` (no surcharge, no adhesion).

    Parameters
    ----------
    depth_m : array_like
        Working depth d [m], in [0, 2]; zero depth gives zero draft.
    width_m : array_like
        Tine width w [m], in (0, 5].
    phi_deg : array_like
        Internal friction angle of the soil [deg], in [0, 60].
    cohesion_pa : array_like
        Soil cohesion c [Pa], >= 0 (0 = cohesionless lower bound).
    alpha_deg : array_like
        Rake angle of the tine from the horizontal [deg], in [5, 90].
    delta_deg : array_like
        Soil-metal friction angle [deg], in [0, 45].
    rho_deg : array_like
        Side-crescent angle [deg], in [0, 90].
    bulk_density_kg_per_m3 : array_like
        Bulk density of the soil [kg/m3] (unit weight gamma = density * g).

    Returns
    -------
    ndarray
        Draft H [N], broadcast over the arguments.

    Raises
    ------
    ctlib.errors.ParameterError
        If an argument is outside its range.
    """
    d, w, phi, c, alpha, delta, rho, dens = _validated(
        depth_m,
        width_m,
        phi_deg,
        cohesion_pa,
        alpha_deg,
        delta_deg,
        rho_deg,
        bulk_density_kg_per_m3,
    )
    force = _force_on_grid(d, w, phi, c, alpha, delta, rho, dens)
    p_n = force.min(axis=-1)
    return p_n * np.sin(np.broadcast_to(alpha + delta, p_n.shape))


def disturbed_area_m2(
    depth_m: ArrayLike,
    width_m: ArrayLike,
    phi_deg: ArrayLike = 30.0,
    cohesion_pa: ArrayLike = 0.0,
    alpha_deg: ArrayLike = 45.0,
    delta_deg: ArrayLike = 20.0,
    rho_deg: ArrayLike = 45.0,
    bulk_density_kg_per_m3: ArrayLike = BULK_DENSITY_KG_PER_M3,
) -> NDArray[np.float64]:
    """Transverse cross-section of soil the wedge disturbs [m2].

    The central block ``w d`` plus the two side crescents, each taken as a triangle of
    depth ``d`` and surface spread ``r sin(rho)``: ``A = w d + r d sin(rho)``, with
    ``r = d (cot(alpha) + cot(beta))`` at the critical failure angle. Arguments as
    :func:`draft_n`.
    """
    d, w, _, _, alpha, _, rho, _ = _validated(
        depth_m,
        width_m,
        phi_deg,
        cohesion_pa,
        alpha_deg,
        delta_deg,
        rho_deg,
        bulk_density_kg_per_m3,
    )
    beta = failure_angle_rad(
        depth_m,
        width_m,
        phi_deg,
        cohesion_pa,
        alpha_deg,
        delta_deg,
        rho_deg,
        bulk_density_kg_per_m3,
    )
    r = d * (1.0 / np.tan(alpha) + 1.0 / np.tan(beta))
    return w * d + r * d * np.sin(rho)
