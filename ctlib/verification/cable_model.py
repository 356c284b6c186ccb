"""The one cable model of the verification studies S1 (depth control) and S2 (cable safety).

Both studies look at the same rope: the design cable of ``ctlib.physics.cables`` (8 mm
Dyneema SK78, its EA and linear mass from ``data/cable_properties.csv``) over the reference
50 m span at the reference draft. This module holds everything the two studies compute about
it, so that neither carries a cable solver of its own:

* the wave speeds of the rope, transverse ``c = sqrt(T / mu)`` and axial ``c_a = sqrt(EA / mu)``
  (:func:`transverse_wave_speed_m_s`, :func:`axial_wave_speed_m_s`);
* the **lumped-mass chain** (``N`` axial Hookean segments that carry tension only, the mass
  lumped at the nodes, gravity): its static equilibrium (:func:`cable_equilibrium`), its
  tangent stiffness and modes, and its free vibration under velocity Verlet. It is checked
  against the exact catenary sag (:func:`cable_sag_check`), the taut-string first frequency
  (:func:`cable_frequency_check`), energy conservation (:func:`cable_energy_check`) and the
  midspan point stiffness ``4T/L`` (:func:`cable_point_stiffness`), which S1 feeds to its plant;
* the **transverse wave check** (:func:`wave_check`): the small-amplitude limit of the same
  chain. For a taut chain of node spacing ``dx`` (node mass ``mu dx``, geometric stiffness
  ``T / dx`` across each segment) the transverse equations are ``mu u_tt = T (u_{i+1} - 2 u_i +
  u_{i-1}) / dx²``, the central-difference wave equation; integrated with the same explicit
  central (leapfrog / Störmer-Verlet) step it times a pulse between two probes (S2).

Spec models §22 (D-40) and §23 (D-41).
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import cache

import numpy as np
import scipy.linalg
from numpy.typing import ArrayLike, NDArray

from ctlib.constants import GRAVITY_M_S2
from ctlib.errors import ParameterError
from ctlib.physics.cables import DESIGN_CABLE, cable
from ctlib.physics.catenary import sag_exact_m, taut_string_frequency_hz
from ctlib.validation import as_scalar, check_in_range, check_positive

__all__ = [
    "CABLE_EA_N",
    "CABLE_MASS_KG_PER_M",
    "CABLE_SEGMENTS",
    "CABLE_SPAN_M",
    "CABLE_TENSION_N",
    "CableEquilibrium",
    "WaveCheck",
    "axial_wave_speed_m_s",
    "cable_energy_check",
    "cable_equilibrium",
    "cable_frequency_check",
    "cable_point_stiffness",
    "cable_sag_check",
    "transverse_wave_speed_m_s",
    "wave_check",
]

_DESIGN = cable(DESIGN_CABLE)

#: The cable of both studies: reference span [m], segments of the lumped chain [-], axial
#: stiffness EA [N] and linear mass [kg/m] of the design rope (data/cable_properties.csv),
#: reference tension (the draft) [N] (models §22, §23).
CABLE_SPAN_M = 50.0
CABLE_SEGMENTS = 50
CABLE_EA_N = _DESIGN.axial_stiffness_n
CABLE_MASS_KG_PER_M = _DESIGN.mass_kg_per_m
CABLE_TENSION_N = 1800.0
#: Largest segment strain of the lumped-mass model: it is for taut, slightly elastic ropes. [-]
_MAX_STRAIN = 0.5
#: Largest midspan point load of the cable model (a work and physical-range limit). [N]
_MAX_POINT_LOAD_N = 1e7


def _out(x: NDArray[np.float64]) -> NDArray[np.float64] | float:
    return float(x) if np.ndim(x) == 0 else x


def transverse_wave_speed_m_s(
    tension_n: ArrayLike, mass_kg_per_m: ArrayLike
) -> NDArray[np.float64] | float:
    """Speed of transverse waves on a taut rope, c = sqrt(T / mu) [m/s].

    Parameters
    ----------
    tension_n : array_like
        Tension T, > 0. [N]
    mass_kg_per_m : array_like
        Linear mass mu, > 0. [kg/m]
    """
    t = check_positive("tension_n", tension_n, unit="N")
    mu = check_positive("mass_kg_per_m", mass_kg_per_m, unit="kg/m")
    return _out(np.sqrt(t / mu))


def axial_wave_speed_m_s(
    axial_stiffness_n: ArrayLike, mass_kg_per_m: ArrayLike
) -> NDArray[np.float64] | float:
    """Speed of axial (unloading) waves along a rope, c_a = sqrt(EA / mu) [m/s].

    It sets the snap-back of a parted rope (S2) and the explicit stability limit
    ``l0 / c_a`` of the lumped chain (S1).

    Parameters
    ----------
    axial_stiffness_n : array_like
        EA, > 0. [N]
    mass_kg_per_m : array_like
        Linear mass mu, > 0. [kg/m]
    """
    ea = check_positive("axial_stiffness_n", axial_stiffness_n, unit="N")
    mu = check_positive("mass_kg_per_m", mass_kg_per_m, unit="kg/m")
    return _out(np.sqrt(ea / mu))


# ---------------------------------------------------------------------------------------------
# Lumped-mass cable
# ---------------------------------------------------------------------------------------------


@dataclass(frozen=True)
class CableEquilibrium:
    """Static equilibrium of the lumped-mass cable.

    Attributes
    ----------
    x_m, y_m : numpy.ndarray
        Node coordinates, ``N + 1`` nodes, ends fixed at (0, 0) and (L, 0); y up. [m]
    rest_length_m : float
        Unstretched length of one segment. [m]
    tension_h_n : float
        Horizontal tension (the same in every segment at equilibrium). [N]
    node_mass_kg : float
        Mass lumped at each interior node, mu L / N. [kg]
    ea_n : float
        Axial stiffness EA. [N]
    gravity_m_per_s2 : float
        Gravity used (0 for the taut check). [m/s²]
    """

    x_m: NDArray[np.float64]
    y_m: NDArray[np.float64]
    rest_length_m: float
    tension_h_n: float
    node_mass_kg: float
    ea_n: float
    gravity_m_per_s2: float

    @property
    def midspan_sag_m(self) -> float:
        """Sag of the midspan node below the chord (N even) [m]."""
        return float(-self.y_m[len(self.y_m) // 2])


def _segment_forces(
    x: NDArray[np.float64], y: NDArray[np.float64], rest_m: float, ea_n: float
) -> tuple[NDArray[np.float64], ...]:
    dx, dy = np.diff(x), np.diff(y)
    length = np.hypot(dx, dy)
    # a cable carries no compression: a segment shorter than its rest length goes slack
    tension = np.maximum(ea_n * (length / rest_m - 1.0), 0.0)
    return dx, dy, length, tension


def _tangent_stiffness(
    x: NDArray[np.float64], y: NDArray[np.float64], rest_m: float, ea_n: float
) -> NDArray[np.float64]:
    """Global tangent stiffness (2(N+1) square) of the segment chain.

    Material EA/l0 along each segment plus the geometric term t/l across it.
    """
    dx, dy, length, tension = _segment_forces(x, y, rest_m, ea_n)
    nx, ny = dx / length, dy / length
    k_axial = np.where(length > rest_m, ea_n / rest_m, 0.0)
    k_geo = tension / length
    # 2 x 2 block per segment: k_axial n n^T + k_geo (I - n n^T)
    blocks = np.empty((len(dx), 2, 2))
    blocks[:, 0, 0] = k_axial * nx * nx + k_geo * (1 - nx * nx)
    blocks[:, 1, 1] = k_axial * ny * ny + k_geo * (1 - ny * ny)
    blocks[:, 0, 1] = blocks[:, 1, 0] = (k_axial - k_geo) * nx * ny
    n_dof = 2 * (len(dx) + 1)
    stiffness = np.zeros((n_dof, n_dof))
    seg = np.arange(len(dx))
    for a_off, b_off, sign in ((0, 0, 1.0), (1, 1, 1.0), (0, 1, -1.0), (1, 0, -1.0)):
        rows = 2 * (seg + a_off)
        cols = 2 * (seg + b_off)
        for i in range(2):
            for j in range(2):
                np.add.at(stiffness, (rows + i, cols + j), sign * blocks[:, i, j])
    return stiffness


def _solve_nodes(
    rest_m: float,
    n_segments: int,
    span_m: float,
    ea_n: float,
    node_load_n: NDArray[np.float64],
    y_guess: NDArray[np.float64],
    x_guess: NDArray[np.float64] | None = None,
) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """Newton on nodal equilibrium for a given segment rest length.

    ``node_load_n`` is the external (x, y) load of every node, shape (N + 1, 2).
    """
    x = np.linspace(0.0, span_m, n_segments + 1) if x_guess is None else x_guess.copy()
    y = y_guess.copy()
    interior = np.arange(2, 2 * n_segments)  # dof of nodes 1..N-1
    for _ in range(50):
        dx, dy, length, tension = _segment_forces(x, y, rest_m, ea_n)
        fx, fy = tension * dx / length, tension * dy / length
        residual = node_load_n.copy()
        residual[:-1, 0] += fx  # each segment pulls its first node towards the second
        residual[:-1, 1] += fy
        residual[1:, 0] -= fx
        residual[1:, 1] -= fy
        r = residual.reshape(-1)[interior]
        k = _tangent_stiffness(x, y, rest_m, ea_n)[np.ix_(interior, interior)]
        step = np.linalg.solve(k, r)
        x[1:-1] += step[0::2]
        y[1:-1] += step[1::2]
        if np.max(np.abs(step)) < 1e-13 * span_m:
            break
    return x, y


def cable_equilibrium(
    tension_h_n: float = CABLE_TENSION_N,
    *,
    span_m: float = CABLE_SPAN_M,
    n_segments: int = CABLE_SEGMENTS,
    ea_n: float = CABLE_EA_N,
    mass_kg_per_m: float = CABLE_MASS_KG_PER_M,
    gravity: bool = True,
    midspan_load_n: float = 0.0,
) -> CableEquilibrium:
    """Static shape of the lumped-mass cable hung at a given horizontal tension.

    Newton on the nodal equilibrium (residual = segment forces + node weight + load) for a
    trial segment rest length, and a secant iteration on that rest length until the
    horizontal tension equals ``tension_h_n``. The mass ``mu`` is per metre of hung cable, so
    each interior node carries ``mu L / N`` (the catenary's load per unit length).

    Parameters
    ----------
    tension_h_n : float
        Target horizontal tension T_h, > 0. [N]
    span_m : float
        Support spacing L, > 0. [m]
    n_segments : int
        Number of segments N, even, >= 2. [-]
    ea_n : float
        Axial stiffness EA, > 0. [N]
    mass_kg_per_m : float
        Linear mass mu, > 0. [kg/m]
    gravity : bool
        Include the self-weight (False: the gravity-free taut cable).
    midspan_load_n : float
        Extra downward point load at the midspan node, >= 0. [N]
    """

    # work limits (a span or mass of 1e300 once ran for ever in the Newton iteration)
    def lim(
        name: str, value: float, upper: float, unit: str, lower_inclusive: bool = False
    ) -> float:
        checked = check_in_range(
            name, value, 0.0, upper, lower_inclusive=lower_inclusive, unit=unit
        )
        return as_scalar(name, checked)

    t_h = lim("tension_h_n", tension_h_n, 1e8, "N")
    span = lim("span_m", span_m, 1e4, "m")
    ea = lim("ea_n", ea_n, 1e12, "N")
    mu = lim("mass_kg_per_m", mass_kg_per_m, 1e3, "kg/m")
    load = lim("midspan_load_n", midspan_load_n, _MAX_POINT_LOAD_N, "N", lower_inclusive=True)
    if gravity and mu * GRAVITY_M_S2 * span / (2.0 * t_h) > 20.0:
        raise ParameterError(
            f"tension_h_n: {t_h:g} N is too low for a {span:g} m rope of {mu:g} kg/m (the "
            "catenary parameter is below a fortieth of the span: the rope lies on the ground)"
        )
    if t_h / ea > _MAX_STRAIN:
        raise ParameterError(
            f"tension_h_n: {t_h:g} N stretches the rope by more than 50 % (ea_n = {ea:g} N); "
            "the lumped-mass model is for taut, slightly elastic ropes"
        )
    if not isinstance(n_segments, int | np.integer) or n_segments < 2 or n_segments % 2:
        raise ParameterError(f"n_segments: got {n_segments!r}; an even integer >= 2 is required")
    n = int(n_segments)
    g = GRAVITY_M_S2 if gravity else 0.0
    node_mass = mu * span / n
    node_load = np.zeros((n + 1, 2))
    node_load[1:-1, 1] = -node_mass * g
    node_load[n // 2, 1] -= load
    # First guess of the shape: nodes at equal arc length along the exact catenary of the
    # self-weight at T_h (the chain's segments all have one rest length), plus the triangular
    # deflection of the point load. With nodes equally spaced in x instead, the flat middle
    # segments of a low-tension rope started slack and the stiffness was singular (below about
    # 470 N on the 50 m design rope; fig. f1 starts at 282 N).
    w_self = mu * g
    if w_self > 0.0:
        a = t_h / w_self
        half_arc = a * np.sinh(span / (2 * a))
        s = np.linspace(-half_arc, half_arc, n + 1)
        x0 = span / 2 + a * np.arcsinh(s / a)
        x0[0], x0[-1] = 0.0, span
        y_guess = a * (np.cosh((x0 - span / 2) / a) - np.cosh(span / (2 * a)))
    else:
        x0 = np.linspace(0.0, span, n + 1)
        y_guess = np.zeros_like(x0)
    y_guess = y_guess - load * np.minimum(x0, span - x0) / (2 * t_h)

    def horizontal_tension(rest: float) -> tuple[float, NDArray[np.float64], NDArray[np.float64]]:
        x, y = _solve_nodes(rest, n, span, ea, node_load, y_guess, x0)
        dx, _, length, tension = _segment_forces(x, y, rest, ea)
        return float(np.mean(tension * dx / length)), x, y

    # secant on the rest length; H(l0) is smooth and decreasing. Start from the rest length
    # that leaves the guess's segments at T = T_h / cos(theta) each.
    seg = np.hypot(np.diff(x0), np.diff(y_guess))
    r0 = float(np.mean(seg / (1 + t_h * seg / np.diff(x0) / ea)))
    r1 = r0 * (1 - 1e-5)
    h0, x, y = horizontal_tension(r0)
    h1, x, y = horizontal_tension(r1)
    for _ in range(30):
        if abs(h1 - t_h) < 1e-9 * t_h or h1 == h0:
            break
        r0, r1 = r1, r1 - (h1 - t_h) * (r1 - r0) / (h1 - h0)
        h0 = h1
        h1, x, y = horizontal_tension(r1)
    return CableEquilibrium(x, y, float(r1), h1, node_mass, ea, g)


def cable_sag_check(**kwargs: float) -> dict[str, float]:
    """Midspan sag of the lumped-mass cable vs the exact catenary.

    At the same horizontal tension (eq:sag-exact, ``ctlib.physics.catenary.sag_exact_m``).

    Returns ``sag_lumped_m``, ``sag_catenary_m`` [m] and ``error_pct`` [%] (signed).
    Keyword arguments go to :func:`cable_equilibrium`.
    """
    eq = cable_equilibrium(**kwargs)
    span = eq.x_m[-1]
    weight = eq.node_mass_kg * len(eq.x_m[1:]) / span * eq.gravity_m_per_s2
    cat = float(sag_exact_m(eq.tension_h_n, weight, span))
    return {
        "sag_lumped_m": eq.midspan_sag_m,
        "sag_catenary_m": cat,
        "error_pct": 100 * (eq.midspan_sag_m / cat - 1),
    }


def _modes(eq: CableEquilibrium) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """Natural frequencies [Hz] and mass-normalised mode shapes of the interior dof."""
    n = len(eq.x_m) - 1
    interior = np.arange(2, 2 * n)
    k = _tangent_stiffness(eq.x_m, eq.y_m, eq.rest_length_m, eq.ea_n)[np.ix_(interior, interior)]
    omega2, shapes = scipy.linalg.eigh(k / eq.node_mass_kg)
    return np.sqrt(omega2) / (2 * np.pi), shapes


def cable_frequency_check(
    tension_h_n: float = CABLE_TENSION_N,
    *,
    span_m: float = CABLE_SPAN_M,
    n_segments: int = CABLE_SEGMENTS,
    ea_n: float = CABLE_EA_N,
    mass_kg_per_m: float = CABLE_MASS_KG_PER_M,
) -> dict[str, float]:
    """First natural frequency of the lumped-mass cable vs the taut string.

    The gated check uses the gravity-free taut cable, whose first (transverse) mode is
    ``(N/pi) sin(pi/2N) f1``, i.e. -0.016 % for N = 50. Under gravity the in-plane symmetric
    mode is raised by the Irvine effect, ``lambda² = (wL/H)² L EA / (H L)``; that frequency
    and ``lambda²`` are reported, not gated (decision D-40).

    Returns ``f_lumped_hz``, ``f_string_hz``, ``error_pct``, ``f_sagged_hz``, ``irvine_lambda2``.
    """
    common = dict(span_m=span_m, n_segments=n_segments, ea_n=ea_n, mass_kg_per_m=mass_kg_per_m)
    taut = cable_equilibrium(tension_h_n, gravity=False, **common)
    sagged = cable_equilibrium(tension_h_n, gravity=True, **common)
    f_taut = float(_modes(taut)[0][0])
    f_sag = float(_modes(sagged)[0][0])
    f1 = float(taut_string_frequency_hz(tension_h_n, mass_kg_per_m, span_m))
    w = mass_kg_per_m * GRAVITY_M_S2
    lam2 = (w * span_m / tension_h_n) ** 2 * ea_n / tension_h_n
    return {
        "f_lumped_hz": f_taut,
        "f_string_hz": f1,
        "error_pct": 100 * (f_taut / f1 - 1),
        "f_sagged_hz": f_sag,
        "irvine_lambda2": lam2,
    }


def _cable_energy(
    z: NDArray[np.complex128], v: NDArray[np.complex128], eq: CableEquilibrium
) -> float:
    d = np.diff(z)
    stretch = np.maximum(np.abs(d) - eq.rest_length_m, 0.0)
    strain = 0.5 * eq.ea_n / eq.rest_length_m * np.sum(stretch**2)
    kinetic = 0.5 * eq.node_mass_kg * np.sum(np.abs(v) ** 2)
    potential = eq.node_mass_kg * eq.gravity_m_per_s2 * np.sum(z.imag[1:-1])
    return float(strain + kinetic + potential)


@cache
def cable_energy_check(
    amplitude_m: float = 0.01, dt_s: float = 2e-5, duration_s: float = 5.0, sample_every: int = 25
) -> dict[str, float]:
    """Energy drift of undamped free vibration of the reference cable (velocity Verlet).

    The gravity-loaded equilibrium is displaced by its first mode scaled to ``amplitude_m``
    at the largest node and released from rest. The drift is the spread (max - min) of the
    total energy (strain + kinetic + gravity) over the run, relative to the vibration energy
    (initial total minus static total), sampled every ``sample_every`` steps. Cached.

    Returns ``drift_pct`` [%], ``vibration_energy_j`` [J], ``axial_cfl_s`` (the explicit
    stability limit l0 / sqrt(EA/mu) of the axial wave) [s] and ``dt_s``.
    """
    amp = as_scalar("amplitude_m", check_positive("amplitude_m", amplitude_m, unit="m"))
    dt = as_scalar("dt_s", check_in_range("dt_s", dt_s, 0.0, 1e-3, lower_inclusive=False, unit="s"))
    dur = as_scalar("duration_s", check_positive("duration_s", duration_s, unit="s"))
    eq = cable_equilibrium()
    n = len(eq.x_m) - 1
    _, shapes = _modes(eq)
    mode = shapes[:, 0].reshape(-1, 2)
    mode = mode / np.max(np.hypot(mode[:, 0], mode[:, 1])) * amp
    z0 = eq.x_m + 1j * eq.y_m
    z = z0.copy()
    z[1:-1] += mode[:, 0] + 1j * mode[:, 1]
    v = np.zeros_like(z)
    e_static = _cable_energy(z0, v, eq)
    e_start = _cable_energy(z, v, eq)
    m, ea, rest, g = eq.node_mass_kg, eq.ea_n, eq.rest_length_m, eq.gravity_m_per_s2

    def accel(pos: NDArray[np.complex128]) -> NDArray[np.complex128]:
        d = pos[1:] - pos[:-1]
        length = np.abs(d)
        pull = np.maximum(ea * (length / rest - 1.0), 0.0) / length * d
        return (pull[1:] - pull[:-1]) / m - 1j * g

    n_steps = round(dur / dt)
    a = accel(z)
    energies = [e_start]
    for step in range(1, n_steps + 1):
        v[1:-1] += 0.5 * dt * a
        z[1:-1] += dt * v[1:-1]
        a = accel(z)
        v[1:-1] += 0.5 * dt * a
        if step % sample_every == 0:
            energies.append(_cable_energy(z, v, eq))
    e = np.asarray(energies)
    e_vib = e_start - e_static
    return {
        "drift_pct": float(100 * (e.max() - e.min()) / e_vib),
        "vibration_energy_j": float(e_vib),
        "axial_cfl_s": float(rest / axial_wave_speed_m_s(ea, CABLE_MASS_KG_PER_M)),
        "dt_s": dt,
        "n_segments": float(n),
    }


def cable_point_stiffness(load_n: float = 1.0, **kwargs: float) -> dict[str, float]:
    """Vertical point stiffness of the hung cable at midspan, from a small extra load.

    ``k = P / (y(0) - y(P))`` at fixed horizontal end positions, so the tension may change as
    the elastic cable stretches. Compared with the taut-string value ``4 T / L``.

    Returns ``stiffness_n_per_m``, ``string_n_per_m`` [N/m] and ``error_pct`` [%].

    Parameters
    ----------
    load_n : float
        Extra midspan point load, in (0, 1e7] N (the range of ``midspan_load_n`` of
        :func:`cable_equilibrium`). [N]
    **kwargs
        Passed to :func:`cable_equilibrium` (the unloaded cable).

    Raises
    ------
    ctlib.errors.ParameterError
        ``load_n`` outside its range, or so large that the loaded rope stretches by more than
        50 % (the lumped-mass model is for taut, slightly elastic ropes).
    """
    p = as_scalar(
        "load_n",
        check_in_range("load_n", load_n, 0.0, _MAX_POINT_LOAD_N, lower_inclusive=False, unit="N"),
    )
    base = cable_equilibrium(**kwargs)
    n = len(base.x_m) - 1
    # same rest length, i.e. the same cable, now with the point load
    node_load = np.zeros((n + 1, 2))
    node_load[1:-1, 1] = -base.node_mass_kg * base.gravity_m_per_s2
    node_load[n // 2, 1] -= p
    x, y = _solve_nodes(base.rest_length_m, n, base.x_m[-1], base.ea_n, node_load, base.y_m)
    strain = float(np.max(_segment_forces(x, y, base.rest_length_m, base.ea_n)[3])) / base.ea_n
    if strain > _MAX_STRAIN:
        raise ParameterError(
            f"load_n: value {p:g} N stretches the rope by {100 * strain:.0f} % (ea_n = "
            f"{base.ea_n:g} N; the lumped-mass model allows at most {100 * _MAX_STRAIN:.0f} %)"
        )
    k = p / (base.y_m[n // 2] - y[n // 2])
    k_string = 4 * base.tension_h_n / base.x_m[-1]
    return {
        "stiffness_n_per_m": float(k),
        "string_n_per_m": k_string,
        "error_pct": 100 * (k / k_string - 1),
    }


# ----------------------------------------------------------------------------------------------
# Finite-difference transverse wave
# ----------------------------------------------------------------------------------------------


@dataclass(frozen=True)
class WaveCheck:
    """Result of :func:`wave_check`.

    Attributes
    ----------
    analytic_m_s : float
        c = sqrt(T / mu). [m/s]
    measured_m_s : float
        Distance between the probes over the difference of the pulse-peak arrival times. [m/s]
    error_pct : float
        abs(measured / analytic - 1) x 100. [%]
    n_cells, n_steps : int
        Grid cells and time steps of the run.
    distance_m, dx_m, pulse_width_m : float
        Probe separation, grid spacing and pulse width used. [m]
    """

    analytic_m_s: float
    measured_m_s: float
    error_pct: float
    n_cells: int
    n_steps: int
    distance_m: float
    dx_m: float
    pulse_width_m: float


def _peak_time_s(series: NDArray[np.float64], dt_s: float) -> float:
    """Time of the maximum of a sampled pulse, refined by a parabola through three samples."""
    k = int(np.argmax(series))
    k = min(max(k, 1), series.size - 2)
    y0, y1, y2 = series[k - 1 : k + 2]
    denom = y0 - 2 * y1 + y2
    shift = 0.5 * (y0 - y2) / denom if denom != 0 else 0.0
    return (k + shift) * dt_s


@cache
def _wave_check(
    tension_n: float,
    mass_kg_per_m: float,
    dx_m: float,
    courant: float,
    distance_m: float,
    pulse_width_m: float,
) -> WaveCheck:
    c = float(transverse_wave_speed_m_s(tension_n, mass_kg_per_m))
    dt = courant * dx_m / c
    # Domain: the pulse starts 6 widths from the left end, the first probe 4 widths after it,
    # and the right end lies far enough beyond the second probe that no reflection reaches it.
    x_start = 6 * pulse_width_m
    x_probe_a = x_start + 4 * pulse_width_m
    x_probe_b = x_probe_a + distance_m
    length = x_probe_b + 12 * pulse_width_m
    n_cells = round(length / dx_m)
    x = np.arange(n_cells + 1) * dx_m
    ia, ib = round(x_probe_a / dx_m), round(x_probe_b / dx_m)
    if ib <= ia:  # wave_check keeps distance_m >= dx_m; this guards the rounding
        raise ParameterError(
            f"distance_m: value {distance_m:g} m puts both probes on one grid node "
            f"(dx_m = {dx_m:g} m)"
        )

    def pulse(t_s: float) -> NDArray[np.float64]:
        return np.exp(-0.5 * ((x - x_start - c * t_s) / pulse_width_m) ** 2)

    # Two exact levels of a right-running pulse start the leapfrog scheme.
    u_prev, u = pulse(0.0), pulse(dt)
    u_prev[[0, -1]] = 0.0
    u[[0, -1]] = 0.0
    n_steps = int(np.ceil((x_probe_b + 6 * pulse_width_m - x_start) / (c * dt)))
    probe = np.empty((n_steps + 2, 2))
    probe[0] = u_prev[[ia, ib]]
    probe[1] = u[[ia, ib]]
    c2 = courant**2
    for step in range(n_steps):  # time marching is sequential; space is vectorised
        u_next = np.empty_like(u)
        u_next[1:-1] = 2 * u[1:-1] - u_prev[1:-1] + c2 * (u[2:] - 2 * u[1:-1] + u[:-2])
        u_next[[0, -1]] = 0.0  # fixed rope ends
        u_prev, u = u, u_next
        probe[step + 2] = u[[ia, ib]]
    t_a = _peak_time_s(probe[:, 0], dt)
    t_b = _peak_time_s(probe[:, 1], dt)
    measured = (x[ib] - x[ia]) / (t_b - t_a)
    return WaveCheck(
        analytic_m_s=c,
        measured_m_s=float(measured),
        error_pct=float(100 * abs(measured / c - 1)),
        n_cells=n_cells,
        n_steps=n_steps,
        distance_m=distance_m,
        dx_m=dx_m,
        pulse_width_m=pulse_width_m,
    )


def wave_check(
    tension_n: float = 1800.0,
    mass_kg_per_m: float | None = None,
    *,
    dx_m: float = 0.05,
    courant: float = 0.5,
    distance_m: float = 20.0,
    pulse_width_m: float = 1.0,
) -> WaveCheck:
    """Finite-difference check of the transverse wave speed c = sqrt(T / mu) (spec §23).

    Solves u_tt = (T / mu) u_xx with the explicit central (leapfrog) scheme on a rope with
    fixed ends, launches a right-running Gaussian pulse and times its peak between two probes
    ``distance_m`` apart.

    Parameters
    ----------
    tension_n : float
        Tension, > 0; default the reference draft 1800 N. [N]
    mass_kg_per_m : float, optional
        Linear mass, > 0; default the design rope (Dyneema, 0.046 kg/m). [kg/m]
    dx_m : float
        Grid spacing, > 0. [m]
    courant : float
        Courant number c dt / dx in (0, 1] (stability of the explicit scheme). [-]
    distance_m : float
        Probe separation, at least one grid cell ``dx_m``. [m]
    pulse_width_m : float
        Standard deviation of the Gaussian pulse, at least 4 dx; default 1 m [chosen: 20 cells
        per width keep the scheme's dispersion, which falls as (dx / width)^2, near 0.02 %]. [m]

    Returns
    -------
    WaveCheck

    Raises
    ------
    ctlib.errors.ParameterError
        An argument outside its range (``distance_m`` below one grid cell included), or a
        grid whose cells or time steps exceed the work limits.
    """
    mass = CABLE_MASS_KG_PER_M if mass_kg_per_m is None else mass_kg_per_m
    t = as_scalar("tension_n", check_positive("tension_n", tension_n, unit="N"))
    m = as_scalar("mass_kg_per_m", check_positive("mass_kg_per_m", mass, unit="kg/m"))
    dx = as_scalar("dx_m", check_positive("dx_m", dx_m, unit="m"))
    cfl = as_scalar("courant", check_in_range("courant", courant, 0.0, 1.0, lower_inclusive=False))
    width = as_scalar("pulse_width_m", check_positive("pulse_width_m", pulse_width_m, unit="m"))
    if width < 4 * dx:
        raise ParameterError(
            f"pulse_width_m: value {width:g} m is below 4 dx_m = {4 * dx:g} m (the pulse needs "
            "at least 4 grid cells per width); widen the pulse or refine dx_m"
        )
    # the probes must sit on different grid nodes, or the pulse has no distance to travel
    dist = as_scalar("distance_m", check_in_range("distance_m", distance_m, dx, None, unit="m"))
    if (dist + 22 * width) / dx > 2e5:
        raise ParameterError(
            f"dx_m: {dx:g} m gives more than 200 000 cells over distance_m + 22 pulse_width_m "
            f"= {dist + 22 * width:.3g} m; use a coarser grid, a shorter distance_m or a "
            "narrower pulse_width_m"
        )
    cells = (dist + 22 * width) / dx
    if cells / cfl > 2e5 or cells * cells / cfl > 2e9:  # work limit: time steps, cell updates
        raise ParameterError(
            f"courant: {cfl:g} with dx_m = {dx:g} m needs about {cells / cfl:.2g} time steps "
            f"and {cells * cells / cfl:.2g} cell updates (limits 2e5 and 2e9); raise courant or "
            "coarsen dx_m"
        )
    return _wave_check(t, m, dx, cfl, dist, width)
