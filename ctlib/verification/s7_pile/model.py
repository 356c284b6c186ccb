"""Lateral capacity of one helical auger from a nonlinear p–y model (paper sec:v-s7, fig:f28).

The Anchor's helical augers resist the horizontal cable pull as short laterally loaded piles.
This module solves the Euler–Bernoulli beam on nonlinear Winkler springs,

    EI y'''' + p(y, z) = 0,   z down from the pile head, y lateral,

with the API RP 2A / Reese sand p–y curves p = A p_u tanh(k z y / (A p_u)), by finite
differences and Newton's method, for a free or a fixed head (spec models.md §21). From it:

* :func:`head_capacity_n` — the head load at the IBC 2021 serviceability deflection of
  25.4 mm (1 inch), the *single-pile capacity*;
* :func:`pushover` — the head load-deflection curve;
* :func:`group_efficiency` — the 3 x 3 cluster efficiency from row p-multipliers;
* :func:`derived_auger_capacity_n` — **the derived per-auger working capacity** [N] for
  ``"loose"`` or ``"medium_dense"`` sand: free-head single-pile capacity x group efficiency /
  safety factor 1.5 (decision D-20; 1626 N and 2262 N). Other chapters (the S4 co-design
  sweep) take their "S7 nominal" auger capacity from here;
* :func:`auger_counts` — augers needed versus anchor load for the Khand, Magnum and derived
  capacities, through :func:`ctlib.physics.anchor.augers_required`.

Capacities are found by displacement control (the head deflection is prescribed and the head
load is an unknown of the Newton system), which gives the same H(25.4 mm) as the spec's
bisection on H but cannot fail on the softening branch. Soil constants are in
``data/pile_soils.csv``; the pile is a 73.0 mm x 5.51 mm steel shaft embedded 2.0 m.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import cache

import numpy as np
import pandas as pd
from numpy.typing import ArrayLike, NDArray
from scipy.linalg import solve_banded

from ctlib.data import read_table
from ctlib.errors import DataFileError, ParameterError
from ctlib.physics import anchor
from ctlib.validation import (
    as_scalar,
    broadcast_shapes_named,
    check_in_range,
    check_integer,
    check_nonnegative,
    check_positive,
)

__all__ = [
    "DEFLECTION_LIMIT_M",
    "GROUP_ROW_MULTIPLIERS",
    "N_ELEMENTS",
    "REFERENCE_PILE",
    "SOILS",
    "SOIL_COLORS",
    "WORKING_SAFETY_FACTOR",
    "ConvergenceError",
    "Pile",
    "PileSolution",
    "SandSoil",
    "api_sand_coefficients",
    "auger_counts",
    "capacity_table",
    "derived_auger_capacity_n",
    "group_efficiency",
    "head_capacity_n",
    "hetenyi_check",
    "hetenyi_head_deflection_m",
    "nonlinear_group_efficiency",
    "pushover",
    "py_curve_n_per_m",
    "soil",
    "soil_table",
    "solve_head_load",
    "solve_linear_head_load",
    "ultimate_resistance_n_per_m",
    "working_capacity_n",
]

#: IBC 2021 serviceability limit on the pile-head deflection, 1 inch. [m]
DEFLECTION_LIMIT_M = 0.0254
#: Row p-multipliers of a 3 x 3 group at 3 D spacing, leading / middle / trailing row
#: (Mokwa 1999; Reese & Van Impe 2011; AASHTO). [-]
GROUP_ROW_MULTIPLIERS = (0.8, 0.4, 0.3)
#: Safety factor from the group capacity to the per-auger working value (paper sec:v-s7). [-]
WORKING_SAFETY_FACTOR = 1.5
#: Finite-difference elements along the embedment (h = 0.02 m at 2 m). [-]
N_ELEMENTS = 100
#: At-rest earth-pressure coefficient of the Reese wedge (API RP 2A). [-]
K0 = 0.4
#: Soil ids of ``data/pile_soils.csv``.
SOILS = ("loose", "medium_dense")
#: Figure colours of the two sands (the book's palette has no soil-density key).
SOIL_COLORS = {"loose": "#E69F00", "medium_dense": "#0072B2"}

SOIL_FILE = "pile_soils.csv"
_SOIL_COLUMNS = (
    "id",
    "name",
    "friction_angle_deg",
    "unit_weight_eff_kn_m3",
    "subgrade_modulus_mn_m3",
    "source",
)
_NEWTON_TOL_M = 1e-10
_NEWTON_MAX_ITER = 60


class ConvergenceError(RuntimeError):
    """Newton's method did not converge (typically: the load exceeds what the soil can carry)."""


@dataclass(frozen=True)
class Pile:
    """A tubular steel pile shaft.

    Attributes
    ----------
    diameter_m : float
        Outer diameter D. [m]
    wall_m : float
        Wall thickness. [m]
    youngs_modulus_pa : float
        Young's modulus of the steel. [Pa]
    embedment_m : float
        Embedded length L below the head (the head is at the ground surface). [m]
    """

    diameter_m: float = 0.0730
    wall_m: float = 0.00551
    youngs_modulus_pa: float = 200e9
    embedment_m: float = 2.0

    def __post_init__(self) -> None:
        """Validate the fields (ParameterError naming the field, the value and the range)."""
        check_in_range("diameter_m", self.diameter_m, 0.01, 2.0, unit="m")
        check_in_range(
            "wall_m", self.wall_m, 0.0, self.diameter_m / 2, lower_inclusive=False, unit="m"
        )
        check_in_range("youngs_modulus_pa", self.youngs_modulus_pa, 1e9, 1e12, unit="Pa")
        check_in_range("embedment_m", self.embedment_m, 0.1, 100.0, unit="m")

    @property
    def second_moment_m4(self) -> float:
        """Second moment of area of the tube, pi (D^4 - d^4) / 64 [m^4]."""
        inner = self.diameter_m - 2 * self.wall_m
        return float(np.pi * (self.diameter_m**4 - inner**4) / 64)

    @property
    def section_modulus_m3(self) -> float:
        """Elastic section modulus I / (D / 2); bending stress = M / this [m^3]."""
        return 2 * self.second_moment_m4 / self.diameter_m

    @property
    def bending_stiffness_n_m2(self) -> float:
        """Bending stiffness EI [N m^2]."""
        return self.youngs_modulus_pa * self.second_moment_m4


#: 2-7/8 inch x 0.217 inch helical shaft (73.0 mm x 5.51 mm) embedded 2.0 m [paper + chosen].
REFERENCE_PILE = Pile()


@dataclass(frozen=True)
class SandSoil:
    """Constants of a sand for the API p–y curves.

    Attributes
    ----------
    id, name : str
    friction_angle_deg : float
        Effective friction angle phi'. [deg]
    unit_weight_eff_n_m3 : float
        Effective (submerged) unit weight gamma'. [N/m^3]
    subgrade_modulus_n_m3 : float
        Initial modulus of subgrade reaction k (E_py = k z). [N/m^3]
    """

    id: str
    name: str
    friction_angle_deg: float
    unit_weight_eff_n_m3: float
    subgrade_modulus_n_m3: float


@cache
def _soils() -> dict[str, SandSoil]:
    table = read_table(SOIL_FILE, required_columns=_SOIL_COLUMNS)
    out = {}
    checks = {
        "friction_angle_deg": (20.0, 45.0),
        "unit_weight_eff_kn_m3": (4.0, 22.0),
        "subgrade_modulus_mn_m3": (0.5, 100.0),
    }
    for _, row in table.iterrows():
        for col, (lo, hi) in checks.items():
            value = pd.to_numeric(row[col], errors="coerce")
            if not np.isfinite(value) or not lo <= value <= hi:
                raise DataFileError(
                    f"{SOIL_FILE}: {row['id']}: {col} = {row[col]}; expected a number in [{lo:g}, {hi:g}]"
                )
        out[str(row["id"])] = SandSoil(
            id=str(row["id"]),
            name=str(row["name"]),
            friction_angle_deg=float(row["friction_angle_deg"]),
            unit_weight_eff_n_m3=1e3 * float(row["unit_weight_eff_kn_m3"]),
            subgrade_modulus_n_m3=1e6 * float(row["subgrade_modulus_mn_m3"]),
        )
    missing = set(SOILS) - set(out)
    if missing:
        raise DataFileError(f"{SOIL_FILE}: missing soil(s) {sorted(missing)}")
    return out


def soil(soil_id: str | SandSoil) -> SandSoil:
    """The sand ``"loose"`` or ``"medium_dense"`` of ``data/pile_soils.csv`` (a SandSoil passes)."""
    if isinstance(soil_id, SandSoil):
        return soil_id
    soils = _soils()
    if not isinstance(soil_id, str) or soil_id not in soils:
        got = repr(soil_id) if isinstance(soil_id, str | int | float) else type(soil_id).__name__
        raise ParameterError(f"soil_id: unknown soil {got}; known are {sorted(soils)}")
    return soils[soil_id]


def soil_table() -> pd.DataFrame:
    """The bundled sand constants with their basis and source, indexed by soil id."""
    return read_table(SOIL_FILE, required_columns=_SOIL_COLUMNS).set_index("id")


# --- API RP 2A / Reese sand p–y curves ---------------------------------------------------------


def api_sand_coefficients(
    friction_angle_deg: ArrayLike,
) -> tuple[NDArray[np.float64], NDArray[np.float64], NDArray[np.float64]]:
    """Coefficients C1, C2, C3 of the API sand ultimate resistance (Reese wedge and flow).

    With alpha = phi/2, beta = 45 deg + phi/2, K0 = 0.4 and Ka = tan^2(45 deg - phi/2):
    C1 = K0 tan(phi) sin(beta) / (tan(beta - phi) cos(alpha)) + tan^2(beta) tan(alpha) /
    tan(beta - phi) + K0 tan(beta) (tan(phi) sin(beta) - tan(alpha)),
    C2 = tan(beta) / tan(beta - phi) - Ka, C3 = Ka (tan^8(beta) - 1) + K0 tan(phi) tan^4(beta).

    Parameters
    ----------
    friction_angle_deg : array_like
        Effective friction angle phi', 20–45. [deg]

    Returns
    -------
    tuple of numpy.ndarray
        C1, C2, C3. [-]
    """
    phi = np.radians(check_in_range("friction_angle_deg", friction_angle_deg, 20.0, 45.0))
    alpha = phi / 2
    beta = np.pi / 4 + phi / 2
    ka = np.tan(np.pi / 4 - phi / 2) ** 2
    tbp = np.tan(beta - phi)
    c1 = (
        K0 * np.tan(phi) * np.sin(beta) / (tbp * np.cos(alpha))
        + np.tan(beta) ** 2 * np.tan(alpha) / tbp
        + K0 * np.tan(beta) * (np.tan(phi) * np.sin(beta) - np.tan(alpha))
    )
    c2 = np.tan(beta) / tbp - ka
    c3 = ka * (np.tan(beta) ** 8 - 1) + K0 * np.tan(phi) * np.tan(beta) ** 4
    return c1, c2, c3


def ultimate_resistance_n_per_m(
    depth_m: ArrayLike, soil_id: str | SandSoil, diameter_m: float = REFERENCE_PILE.diameter_m
) -> NDArray[np.float64]:
    """Ultimate lateral soil resistance per unit length, p_u = min((C1 z + C2 D) g z, C3 D g z).

    Parameters
    ----------
    depth_m : array_like
        Depth z below the ground surface, >= 0. [m]
    soil_id : str or SandSoil
        ``"loose"`` or ``"medium_dense"``.
    diameter_m : float
        Pile diameter D. [m]

    Returns
    -------
    numpy.ndarray
        p_u. [N/m]
    """
    z = check_nonnegative("depth_m", depth_m, unit="m")
    d = as_scalar("diameter_m", check_positive("diameter_m", diameter_m, unit="m"))
    s = soil(soil_id)
    c1, c2, c3 = api_sand_coefficients(s.friction_angle_deg)
    g = s.unit_weight_eff_n_m3
    return np.minimum((c1 * z + c2 * d) * g * z, c3 * d * g * z)


def _spring_constants(
    depth_m: NDArray[np.float64], s: SandSoil, diameter_m: float
) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """Initial stiffness k z [N/m^2] and asymptote A p_u [N/m] of the p–y springs (static A)."""
    a = np.maximum(3.0 - 0.8 * depth_m / diameter_m, 0.9)
    return s.subgrade_modulus_n_m3 * depth_m, a * ultimate_resistance_n_per_m(
        depth_m, s, diameter_m
    )


def _spring(
    y: NDArray[np.float64], kz: NDArray[np.float64], apu: NDArray[np.float64]
) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """Soil reaction p = A p_u tanh(k z y / A p_u) and its tangent k z sech^2(.).

    Linear where A p_u is infinite (the Hetényi check) or zero (the head, where k z = 0 as well).
    """
    finite = np.isfinite(apu) & (apu > 0)
    safe = np.where(finite, apu, 1.0)
    arg = kz * y / safe
    th = np.tanh(arg)
    p = np.where(finite, safe * th, kz * y)
    dp = np.where(finite, kz * (1.0 - th**2), kz)
    return p, dp


def py_curve_n_per_m(
    deflection_m: ArrayLike,
    depth_m: ArrayLike,
    soil_id: str | SandSoil,
    diameter_m: float = REFERENCE_PILE.diameter_m,
) -> NDArray[np.float64]:
    """API RP 2A / Reese static sand p–y curve, p = A p_u tanh(k z y / (A p_u)).

    A = max(3 - 0.8 z / D, 0.9). Inputs broadcast.

    Parameters
    ----------
    deflection_m : array_like
        Lateral deflection y (signed). [m]
    depth_m : array_like
        Depth z, >= 0. [m]
    soil_id : str or SandSoil
        ``"loose"`` or ``"medium_dense"``.
    diameter_m : float
        Pile diameter D. [m]

    Returns
    -------
    numpy.ndarray
        Soil reaction per unit pile length, same sign as y. [N/m]
    """
    y = check_in_range("deflection_m", deflection_m, -10.0, 10.0, unit="m")
    z = check_nonnegative("depth_m", depth_m, unit="m")
    d = as_scalar("diameter_m", check_positive("diameter_m", diameter_m, unit="m"))
    kz, apu = _spring_constants(z, soil(soil_id), d)
    return _spring(*np.broadcast_arrays(y, kz, apu))[0]


# --- finite-difference beam on springs -----------------------------------------------------


@dataclass(frozen=True)
class PileSolution:
    """Deflected shape of a laterally loaded pile.

    Attributes
    ----------
    depth_m : numpy.ndarray
        Node depths 0..L. [m]
    deflection_m : numpy.ndarray
        Lateral deflection y at the nodes. [m]
    soil_reaction_n_per_m : numpy.ndarray
        Spring reaction p at the nodes. [N/m]
    moment_n_m : numpy.ndarray
        Bending moment EI y''. [N m]
    head_load_n : float
        Horizontal head load H. [N]
    head_deflection_m : float
        y at the head. [m]
    iterations : int
        Newton iterations used.
    """

    depth_m: NDArray[np.float64]
    deflection_m: NDArray[np.float64]
    soil_reaction_n_per_m: NDArray[np.float64]
    moment_n_m: NDArray[np.float64]
    head_load_n: float
    head_deflection_m: float
    iterations: int


def _system_matrix(n: int, fixed_head: bool) -> NDArray[np.float64]:
    """Dimensionless FD operator on y at nodes -2..n+2 (index i + 2).

    Rows 0..n: h^4 y''''; row n+1: head rotation or curvature; row n+2: 2 h^3 y''' at the
    head; rows n+3, n+4: toe curvature and shear (both zero).
    """
    m = n + 5
    k = np.zeros((m, m))
    rows = np.arange(n + 1)
    for off, c in enumerate((1.0, -4.0, 6.0, -4.0, 1.0)):
        k[rows, rows + off] = c
    if fixed_head:
        k[n + 1, [1, 3]] = (-1.0, 1.0)  # y'(0) = 0
    else:
        k[n + 1, [1, 2, 3]] = (1.0, -2.0, 1.0)  # y''(0) = 0
    k[n + 2, [0, 1, 3, 4]] = (-1.0, 2.0, -2.0, 1.0)  # 2 h^3 y'''(0)
    k[n + 3, [n + 1, n + 2, n + 3]] = (1.0, -2.0, 1.0)  # y''(L) = 0
    k[n + 4, [n, n + 1, n + 3, n + 4]] = (-1.0, 2.0, -2.0, 1.0)  # y'''(L) = 0
    return k


#: Lower and upper bandwidth of the FD operator once the head rows are put first.
_BANDS = (4, 3)


def _banded(k: NDArray[np.float64]) -> NDArray[np.float64]:
    """LAPACK band storage ``ab[u + i - j, j] = k[i, j]`` of a banded square matrix."""
    lower, upper = _BANDS
    m = k.shape[0]
    ab = np.zeros((lower + upper + 1, m))
    for d in range(-lower, upper + 1):  # d = j - i
        i = np.arange(max(0, -d), min(m, m - d))
        ab[upper - d, i + d] = k[i, i + d]
    return ab


def _newton(
    kz: NDArray[np.float64],
    apu: NDArray[np.float64],
    ei: float,
    length_m: float,
    fixed_head: bool,
    *,
    head_load_n: NDArray[np.float64] | None = None,
    head_deflection_m: NDArray[np.float64] | None = None,
) -> tuple[NDArray[np.float64], NDArray[np.float64], int, bool]:
    """Newton solve for a batch of cases; load control (H given) or displacement control.

    kz, apu have shape (b, n+1); returns y at all nodes (b, n+5), H (b,), iterations, converged.
    With the two head rows moved to the top the Jacobian is banded (4 below, 3 above the
    diagonal) and the spring tangents sit on its diagonal, so each step is a banded LU
    (scipy.linalg.solve_banded). Under displacement control the unknown H borders the system;
    it is eliminated with a second right-hand side, J x2 = -d(residual)/dH.
    """
    b, n1 = kz.shape
    n = n1 - 1
    h = length_m / n
    scale = h**4 / ei  # spring terms in the h^4-scaled node equations
    shear = 2 * h**3 / ei  # head-shear row: 2 h^3 y''' = 2 h^3 H / EI
    k = _system_matrix(n, fixed_head)
    m = n + 5
    nodes = np.arange(2, n + 3)
    perm = np.r_[n + 1, n + 2, np.arange(n + 1), n + 3, n + 4]  # head rows first
    ab0 = _banded(k[perm])
    diag = _BANDS[1]  # row of the main diagonal in band storage
    disp = head_deflection_m is not None
    e_shear = np.zeros(m)
    e_shear[1] = shear  # -d(residual)/dH, in the permuted head-shear row
    u = np.zeros((b, m))
    if disp:
        head = np.zeros(b)
    else:
        head = np.broadcast_to(np.asarray(head_load_n, dtype=float), (b,)).copy()
    converged = False
    it = 0
    while it < _NEWTON_MAX_ITER:
        it += 1
        p, dp = _spring(u[:, nodes], kz, apu)
        res = u @ k.T
        res[:, nodes - 2] += scale * p
        res[:, n + 2] -= shear * head
        res = res[:, perm]
        step = np.empty((b, m))
        d_head = np.zeros(b)
        try:
            for j in range(b):
                ab = ab0.copy()
                ab[diag, nodes] += scale * dp[j]
                if disp:
                    x = solve_banded(_BANDS, ab, np.stack([-res[j], e_shear], axis=1))
                    d_head[j] = (head_deflection_m[j] - u[j, 2] - x[2, 0]) / x[2, 1]
                    step[j] = x[:, 0] + d_head[j] * x[:, 1]
                else:
                    step[j] = solve_banded(_BANDS, ab, -res[j])
        except (np.linalg.LinAlgError, ValueError):
            break
        if not np.all(np.isfinite(step)):
            break
        u += step
        head += d_head
        if np.max(np.abs(step)) < _NEWTON_TOL_M:
            converged = True
            break
        if np.max(np.abs(u)) > 1e3:  # runaway: no equilibrium at this load
            break
    return u, head, it, converged


def _check_elements(n_elements: int) -> int:
    return check_integer("n_elements", n_elements, 10, 5000)


def _profiles(
    s: SandSoil, pile: Pile, n_elements: int, p_multiplier: NDArray[np.float64]
) -> tuple[NDArray[np.float64], NDArray[np.float64], NDArray[np.float64]]:
    """Node depths and (b, n+1) spring constants for a column of p-multipliers."""
    _check_elements(n_elements)
    z = np.linspace(0.0, pile.embedment_m, n_elements + 1)
    kz, apu = _spring_constants(z, s, pile.diameter_m)
    pm = p_multiplier[:, None]
    # A p-multiplier scales the whole curve: stiffness and asymptote alike.
    return z, pm * kz[None, :], pm * apu[None, :]


def _solution(
    z: NDArray[np.float64],
    y_all: NDArray[np.float64],
    kz: NDArray[np.float64],
    apu: NDArray[np.float64],
    ei: float,
    head_n: float,
    iterations: int,
) -> PileSolution:
    h = z[1] - z[0]
    y = y_all[2:-2]
    p = _spring(y, kz, apu)[0]
    moment = ei * (y_all[1:-3] - 2 * y + y_all[3:-1]) / h**2
    return PileSolution(z, y, p, moment, float(head_n), float(y[0]), iterations)


def solve_head_load(
    head_load_n: float,
    soil_id: str | SandSoil,
    *,
    fixed_head: bool = False,
    pile: Pile = REFERENCE_PILE,
    p_multiplier: float = 1.0,
    n_elements: int = N_ELEMENTS,
) -> PileSolution:
    """Deflected pile under a horizontal head load (load control, Newton on the p–y springs).

    Solves EI y'''' + f_m p(y, z) = 0 with EI y'''(0) = H, y''(0) = 0 (free head) or
    y'(0) = 0 (fixed head), and y'' = y''' = 0 at the toe; 5-point central differences with
    two fictitious nodes at each end; Newton with the analytic tangent until max|dy| < 1e-10 m.

    Parameters
    ----------
    head_load_n : float
        Horizontal head load H at the ground surface, >= 0. [N]
    soil_id : str or SandSoil
        ``"loose"`` or ``"medium_dense"``.
    fixed_head : bool
        Head rotation restrained (True) or free (False).
    pile : Pile
        Shaft and embedment; default the 73 mm shaft embedded 2 m.
    p_multiplier : float
        Group p-multiplier f_m in (0, 1]. [-]
    n_elements : int
        Finite-difference elements (10–5000).

    Raises
    ------
    ConvergenceError
        If Newton does not converge (the load exceeds what the soil can carry).
    """
    load = as_scalar("head_load_n", check_in_range("head_load_n", head_load_n, 0.0, 1e7, unit="N"))
    pm = as_scalar(
        "p_multiplier",
        check_in_range("p_multiplier", p_multiplier, 0.0, 1.0, lower_inclusive=False),
    )
    s = soil(soil_id)
    z, kz, apu = _profiles(s, pile, n_elements, np.array([pm]))
    ei = pile.bending_stiffness_n_m2
    y_all, _, it, ok = _newton(
        kz, apu, ei, pile.embedment_m, bool(fixed_head), head_load_n=np.array([load])
    )
    if not ok:
        raise ConvergenceError(
            f"head_load_n: no equilibrium found for H = {load:g} N in {s.id} sand "
            f"({'fixed' if fixed_head else 'free'} head, p_multiplier = {pm:g}); the load "
            "likely exceeds the soil's capacity"
        )
    return _solution(z, y_all[0], kz[0], apu[0], ei, load, it)


def pushover(
    head_deflection_m: ArrayLike,
    soil_id: str | SandSoil,
    *,
    fixed_head: bool = False,
    pile: Pile = REFERENCE_PILE,
    p_multiplier: ArrayLike = 1.0,
    n_elements: int = N_ELEMENTS,
) -> NDArray[np.float64]:
    """Head load needed for prescribed head deflections (displacement-controlled pushover).

    The head deflection is imposed and H is solved for with the beam (one batched Newton
    system for all deflections and p-multipliers, which broadcast).

    Parameters
    ----------
    head_deflection_m : array_like
        Head deflections y0, in (0, 1] m. [m]
    soil_id, fixed_head, pile, n_elements
        As in :func:`solve_head_load`.
    p_multiplier : array_like
        Group p-multiplier(s) in (0, 1]; broadcast with the deflections. [-]

    Returns
    -------
    numpy.ndarray
        Head load H(y0), shape of the broadcast inputs. [N]
    """
    y0 = check_in_range("head_deflection_m", head_deflection_m, 0.0, 1.0, lower_inclusive=False)
    pm = check_in_range("p_multiplier", p_multiplier, 0.0, 1.0, lower_inclusive=False)
    for name, value in (("head_deflection_m", y0), ("p_multiplier", pm)):
        if value.size == 0:
            raise ParameterError(f"{name}: got an empty array; at least one value is required")
    broadcast_shapes_named({"head_deflection_m": y0, "p_multiplier": pm})
    y0, pm = np.broadcast_arrays(y0, pm)
    shape = y0.shape
    s = soil(soil_id)
    _, kz, apu = _profiles(s, pile, n_elements, pm.ravel())
    _, head, _, ok = _newton(
        kz,
        apu,
        pile.bending_stiffness_n_m2,
        pile.embedment_m,
        bool(fixed_head),
        head_deflection_m=y0.ravel(),
    )
    if not ok:
        raise ConvergenceError(
            f"head_deflection_m: Newton did not converge in {s.id} sand for head deflections "
            f"up to {float(np.max(y0)):g} m (p_multiplier down to {float(np.min(pm)):g})"
        )
    return head.reshape(shape)


def head_capacity_n(
    soil_id: str | SandSoil,
    *,
    fixed_head: bool = False,
    deflection_limit_m: float = DEFLECTION_LIMIT_M,
    pile: Pile = REFERENCE_PILE,
    p_multiplier: ArrayLike = 1.0,
    n_elements: int = N_ELEMENTS,
) -> float | NDArray[np.float64]:
    """Serviceability lateral capacity: the head load at which the head moves 25.4 mm [N].

    Parameters as in :func:`pushover`; ``deflection_limit_m`` (a single number in (0, 1] m) is
    the IBC 2021 1-inch limit by default. A scalar p-multiplier gives a float.
    """
    limit = as_scalar(
        "deflection_limit_m",
        check_in_range(
            "deflection_limit_m", deflection_limit_m, 0.0, 1.0, lower_inclusive=False, unit="m"
        ),
    )
    out = pushover(
        limit,
        soil_id,
        fixed_head=fixed_head,
        pile=pile,
        p_multiplier=p_multiplier,
        n_elements=n_elements,
    )
    return float(out) if out.ndim == 0 else out


# --- analytic limit: Hetényi beam on a linear elastic foundation ---------------------------------


def hetenyi_head_deflection_m(
    head_load_n: ArrayLike,
    modulus_n_m2: ArrayLike,
    bending_stiffness_n_m2: ArrayLike,
    fixed_head: bool = False,
) -> NDArray[np.float64]:
    """Head deflection of a long beam on a linear Winkler foundation (Hetényi 1946).

    y0 = 2 H beta / k_h = H / (2 beta^3 EI) (free head) or H beta / k_h (fixed head),
    beta = (k_h / (4 EI))^(1/4).

    Parameters
    ----------
    head_load_n : array_like
        Head load H. [N]
    modulus_n_m2 : array_like
        Foundation modulus k_h (force per length per deflection). [N/m^2]
    bending_stiffness_n_m2 : array_like
        EI. [N m^2]
    fixed_head : bool
        Rotation restrained at the head.

    Returns
    -------
    numpy.ndarray
        y0. [m]
    """
    h = check_nonnegative("head_load_n", head_load_n, unit="N")
    kh = check_positive("modulus_n_m2", modulus_n_m2, unit="N/m^2")
    ei = check_positive("bending_stiffness_n_m2", bending_stiffness_n_m2, unit="N m^2")
    beta = (kh / (4 * ei)) ** 0.25
    return (1.0 if fixed_head else 2.0) * h * beta / kh


def solve_linear_head_load(
    head_load_n: float,
    modulus_n_m2: float,
    length_m: float,
    *,
    fixed_head: bool = False,
    bending_stiffness_n_m2: float = REFERENCE_PILE.bending_stiffness_n_m2,
    n_elements: int = N_ELEMENTS,
) -> PileSolution:
    """The same finite-difference beam on *linear* springs p = k_h y (constant k_h).

    Parameters
    ----------
    head_load_n : float
        Head load H. [N]
    modulus_n_m2 : float
        Constant foundation modulus k_h. [N/m^2]
    length_m : float
        Pile length. [m]
    fixed_head, bending_stiffness_n_m2, n_elements
        As in :func:`solve_head_load`.
    """
    load = as_scalar("head_load_n", check_in_range("head_load_n", head_load_n, 0.0, 1e7, unit="N"))
    kh = as_scalar("modulus_n_m2", check_positive("modulus_n_m2", modulus_n_m2, unit="N/m^2"))
    length = as_scalar("length_m", check_in_range("length_m", length_m, 0.1, 1000.0, unit="m"))
    ei = as_scalar(
        "bending_stiffness_n_m2",
        check_positive("bending_stiffness_n_m2", bending_stiffness_n_m2, unit="N m^2"),
    )
    _check_elements(n_elements)
    z = np.linspace(0.0, length, n_elements + 1)
    kz = np.full((1, n_elements + 1), kh)
    apu = np.full((1, n_elements + 1), np.inf)
    y_all, _, it, ok = _newton(kz, apu, ei, length, bool(fixed_head), head_load_n=np.array([load]))
    if not ok:  # a linear system converges in one step unless it is ill-conditioned
        raise ConvergenceError(
            f"no equilibrium found for head_load_n = {load:g} N with modulus_n_m2 = {kh:g} "
            f"N/m^2, bending_stiffness_n_m2 = {ei:g} N m^2 and length_m = {length:g} m: the "
            "deflection runs away (a foundation or a pile too soft for the load)"
        )
    return _solution(z, y_all[0], kz[0], apu[0], ei, load, it)


def hetenyi_check(
    *,
    head_load_n: float = 1000.0,
    modulus_n_m2: float = 5.4e6,
    fixed_head: bool = False,
    n_elements: int = 1200,
) -> dict[str, float]:
    """Finite-difference head deflection on linear springs against the Hetényi closed form.

    The pile is 12 / beta long (effectively infinite) and has the reference shaft's EI;
    ``head_load_n`` in (0, 1e7] N, ``modulus_n_m2`` > 0 N/m^2, ``n_elements`` in [10, 5000].

    Returns
    -------
    dict
        ``fd_m``, ``closed_form_m`` [m], ``error_pct`` (relative, in %), ``beta_per_m``,
        ``length_m``.
    """
    # the relative error divides by the closed form: a zero load has none
    head_load_n = as_scalar(
        "head_load_n",
        check_in_range("head_load_n", head_load_n, 0.0, 1e7, lower_inclusive=False, unit="N"),
    )
    modulus_n_m2 = as_scalar(
        "modulus_n_m2", check_positive("modulus_n_m2", modulus_n_m2, unit="N/m^2")
    )
    ei = REFERENCE_PILE.bending_stiffness_n_m2
    beta = (modulus_n_m2 / (4 * ei)) ** 0.25
    length = 12.0 / beta
    fd = solve_linear_head_load(
        head_load_n,
        modulus_n_m2,
        length,
        fixed_head=fixed_head,
        bending_stiffness_n_m2=ei,
        n_elements=n_elements,
    ).head_deflection_m
    exact = float(hetenyi_head_deflection_m(head_load_n, modulus_n_m2, ei, fixed_head))
    return {
        "fd_m": fd,
        "closed_form_m": exact,
        "error_pct": 100 * abs(fd - exact) / exact,
        "beta_per_m": float(beta),
        "length_m": float(length),
    }


# --- group, working nominal, auger counts ---------------------------------------------------


def group_efficiency(row_multipliers: ArrayLike = GROUP_ROW_MULTIPLIERS) -> float:
    """Group efficiency of a square cluster, the mean row p-multiplier (0.8/0.4/0.3 -> 0.50) [-]."""
    fm = check_in_range("row_multipliers", row_multipliers, 0.0, 1.0, lower_inclusive=False)
    if fm.ndim != 1 or fm.size == 0:
        raise ParameterError(
            f"row_multipliers: expected a non-empty 1-D sequence, got shape {fm.shape}"
        )
    return float(fm.mean())


def nonlinear_group_efficiency(
    soil_id: str | SandSoil,
    *,
    fixed_head: bool = False,
    row_multipliers: ArrayLike = GROUP_ROW_MULTIPLIERS,
    pile: Pile = REFERENCE_PILE,
) -> float:
    """Capacity-based group efficiency: mean over rows of H(25.4 mm, f_m) / H(25.4 mm, 1) [-].

    A diagnostic beside :func:`group_efficiency`: the nonlinear pile sheds load to depth, so
    scaling the springs by f_m lowers its capacity by less than f_m.
    """
    fm = check_in_range("row_multipliers", row_multipliers, 0.0, 1.0, lower_inclusive=False)
    if fm.ndim != 1 or fm.size == 0:
        raise ParameterError(
            f"row_multipliers: expected a non-empty 1-D sequence, got shape {fm.shape}"
        )
    caps = head_capacity_n(
        soil_id, fixed_head=fixed_head, pile=pile, p_multiplier=np.append(fm, 1.0)
    )
    return float(np.mean(caps[:-1]) / caps[-1])


def working_capacity_n(
    single_pile_n: ArrayLike,
    efficiency: ArrayLike = 0.5,
    safety_factor: ArrayLike = WORKING_SAFETY_FACTOR,
) -> NDArray[np.float64]:
    """Per-auger working capacity, H_single x eta_g / SF [N]."""
    h = check_positive("single_pile_n", single_pile_n, unit="N")
    eff = check_in_range("efficiency", efficiency, 0.0, 1.0, lower_inclusive=False)
    sf = check_in_range("safety_factor", safety_factor, 1.0, None)
    return h * eff / sf


@cache
def _single_capacities() -> dict[tuple[str, bool], float]:
    return {(s, f): head_capacity_n(s, fixed_head=f) for s in SOILS for f in (False, True)}


def derived_auger_capacity_n(soil: str = "loose") -> float:
    """Derived per-auger working lateral capacity of the Anchor's augers [N].

    Free-head single-pile capacity at 25.4 mm x group efficiency 0.50 / SF 1.5 (decision
    D-20): about 1626 N in loose and 2262 N in medium-dense sand. The loose-sand value is the
    "S7 nominal" of the S4 sweep.

    Parameters
    ----------
    soil : {"loose", "medium_dense"}
        Sand of ``data/pile_soils.csv``.

    Examples
    --------
    >>> from ctlib.verification.s7_pile import model as pile
    >>> round(pile.derived_auger_capacity_n("loose")), round(pile.derived_auger_capacity_n("medium_dense"))
    (1626, 2262)
    """
    if soil not in SOILS:
        raise ParameterError(f"soil: unknown soil {soil!r}; known are {list(SOILS)}")
    single = _single_capacities()[(soil, False)]
    return float(working_capacity_n(single, group_efficiency()))


def capacity_table() -> pd.DataFrame:
    """Single-pile capacity of each soil and head fixity, with the group and working values.

    Returns
    -------
    pandas.DataFrame
        Indexed by (soil, head); columns ``single_n``, ``group_efficiency``,
        ``nonlinear_efficiency``, ``working_n`` [N]. The working value of the fixed-head rows
        is reported for comparison only; D-20 bases the nominal on the free head.
    """
    eta = group_efficiency()
    rows = []
    for s in SOILS:
        for fixed in (False, True):
            single = _single_capacities()[(s, fixed)]
            rows.append(
                {
                    "soil": s,
                    "head": "fixed" if fixed else "free",
                    "single_n": single,
                    "group_efficiency": eta,
                    "nonlinear_efficiency": _nonlinear_eff(s, fixed),
                    "working_n": float(working_capacity_n(single, eta)),
                }
            )
    return pd.DataFrame(rows).set_index(["soil", "head"])


@cache
def _nonlinear_eff(soil_id: str, fixed_head: bool) -> float:
    return nonlinear_group_efficiency(soil_id, fixed_head=fixed_head)


def auger_counts(
    load_n: ArrayLike,
    safety_factor: float = anchor.AUGER_SAFETY_FACTOR,
    derived_n: float | None = None,
) -> dict[str, NDArray[np.int64]]:
    """Augers needed for an anchor load on the three per-auger capacities (fig:f28 d).

    n = max(1, ceil(1.15 T / c)) (:func:`ctlib.physics.anchor.augers_required`) with c =
    Khand 400 N, Magnum 2000 N and the derived loose-sand nominal.

    Parameters
    ----------
    load_n : array_like
        Anchor load T. [N]
    safety_factor : float
        Working safety factor of the counts, default 1.15.
    derived_n : float, optional
        Derived per-auger capacity; default :func:`derived_auger_capacity_n` of loose sand. [N]

    Returns
    -------
    dict
        ``"khand"``, ``"magnum"``, ``"derived"`` -> auger counts broadcast over ``load_n``.
    """
    caps = {
        "khand": anchor.auger_capacity_n(anchor.WORST_CASE),
        "magnum": anchor.auger_capacity_n(anchor.NOMINAL),
        "derived": derived_auger_capacity_n("loose") if derived_n is None else derived_n,
    }
    return {k: anchor.augers_required(load_n, c, safety_factor) for k, c in caps.items()}
