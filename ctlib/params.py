"""The co-designed reference parameter set (paper tab:codesigned-params and tab:econparams).

One immutable object holds every scalar input of the screening and economic models. Values,
units, allowed ranges, provenance tags and sources live in ``data/reference_params.csv``; this
module loads them, validates them and lets a caller override any of them by keyword:

>>> from ctlib import params
>>> p = params.reference()
>>> float(p.span_m)
50.0
>>> wide = p.replace(strip_width_m=2.0)       # a new object; ``p`` is unchanged
>>> import numpy as np
>>> sweep = params.reference(draft_n=np.linspace(1500, 4500, 7))   # arrays broadcast

Every parameter may be a numpy array; the screening model broadcasts over all of them, so a
Monte Carlo, a Sobol design or a sweep is a single call.

Inputs and derived entries. Most rows of the table are *inputs*. Two are *derived* (column
``role``): ``capex_eur`` is the sum of its itemised bill and ``eta_effective`` the one-way
efficiency times the regeneration credit (see :data:`DERIVED`). Derived entries are recomputed
from their inputs on every :func:`reference` and :meth:`ReferenceParams.replace`, so a change of
``battery_wh`` reaches the capex and a change of ``eta_one_way`` reaches the energy budget.
Overriding a derived entry directly is refused with a message naming its inputs, unless the
caller pins it:

>>> params.reference(battery_wh=20000).capex_eur
40050.0
>>> params.reference(capex_eur=30000.0, pin=("capex_eur",)).capex_eur
30000.0

A pinned entry keeps its value through later replacements (``p.pinned`` lists the pins;
``replace(unpin=...)`` returns it to its formula). Validation rejects unknown names,
non-numeric values, NaN, out-of-range values and array shapes that do not broadcast, with a
:class:`~ctlib.errors.ParameterError` naming the parameter, the value and the allowed range.
"""

from __future__ import annotations

from collections.abc import Iterable
from dataclasses import dataclass, fields
from functools import cache
from typing import Any

import numpy as np
import pandas as pd
from numpy.typing import NDArray

from ctlib.constants import WH_PER_KWH
from ctlib.data import read_table
from ctlib.errors import DataFileError, ParameterError
from ctlib.validation import ParameterSet, broadcast_shapes_named, check_in_range

__all__ = [
    "DERIVED",
    "DerivedSpec",
    "ParamSpec",
    "ReferenceParams",
    "derived_names",
    "diesel_fuel_eur_per_decare",
    "reference",
    "spec_table",
    "specs",
]

FloatLike = float | NDArray[np.float64]
IntLike = int | NDArray[np.float64]

PARAMS_FILE = "reference_params.csv"
_COLUMNS = (
    "name",
    "value",
    "unit",
    "lower",
    "upper",
    "kind",
    "role",
    "group",
    "tag",
    "symbol",
    "description",
    "source",
)


def _capex_from_bill(v: dict[str, Any]) -> FloatLike:
    # Summed in the order of the paper's bill so the reference value is exactly 35 870 EUR.
    return (
        v["main_unit_eur"]
        + v["anchor_eur"]
        + v["battery_eur_per_kwh"] * v["battery_wh"] / WH_PER_KWH
        + v["pv_eur_per_m2"] * v["pv_area_m2"]
        + v["wind_turbine_eur"]
        + v["install_eur"]
        - (1 - v["regen_drive_fitted"]) * v["regen_drive_eur"]
    )


def _eta_effective(v: dict[str, Any]) -> FloatLike:
    fitted = np.asarray(v["regen_drive_fitted"]) == 1
    credit = np.where(fitted, v["regen_credit_factor"], 1.0)
    out = v["eta_one_way"] * credit
    return float(out) if np.ndim(out) == 0 else out


@dataclass(frozen=True)
class DerivedSpec:
    """How a derived entry follows from its inputs.

    Attributes
    ----------
    inputs : tuple of str
        Names of the input entries it is computed from.
    formula : str
        The formula, for messages and the book.
    compute : callable
        ``compute(values) -> value`` on a mapping of (validated) values.
    """

    inputs: tuple[str, ...]
    formula: str
    compute: Any


#: The derived entries of the table and their formulas (audit of every row: all the others are
#: inputs; see the ``role`` column of ``data/reference_params.csv``).
DERIVED: dict[str, DerivedSpec] = {
    "eta_effective": DerivedSpec(
        inputs=("eta_one_way", "regen_credit_factor", "regen_drive_fitted"),
        formula="eta_effective = eta_one_way x regen_credit_factor (x 1 when regen_drive_fitted=0)",
        compute=_eta_effective,
    ),
    "capex_eur": DerivedSpec(
        inputs=(
            "main_unit_eur",
            "anchor_eur",
            "battery_eur_per_kwh",
            "battery_wh",
            "pv_eur_per_m2",
            "pv_area_m2",
            "wind_turbine_eur",
            "install_eur",
            "regen_drive_fitted",
            "regen_drive_eur",
        ),
        formula="capex_eur = main_unit_eur + anchor_eur + battery_eur_per_kwh x battery_wh / 1000 "
        "+ pv_eur_per_m2 x pv_area_m2 + wind_turbine_eur + install_eur "
        "- (1 - regen_drive_fitted) x regen_drive_eur",
        compute=_capex_from_bill,
    ),
}


def derived_names() -> tuple[str, ...]:
    """Names of the derived entries (recomputed from their inputs on every override)."""
    return tuple(DERIVED)


def _derived_refusal(name: str) -> ParameterError:
    d = DERIVED[name]
    return ParameterError(
        f"{name} is derived ({d.formula}) and cannot be overridden on its own: change one of its "
        f"inputs ({', '.join(d.inputs)}), or pin it explicitly, e.g. "
        f"reference({name}=..., pin=({name!r},))"
    )


@dataclass(frozen=True)
class ParamSpec:
    """Metadata of one reference parameter, as read from ``data/reference_params.csv``.

    Attributes
    ----------
    name : str
        Code name (units in the suffix, e.g. ``span_m``).
    value : float
        Reference value.
    unit : str
        Unit of the value.
    lower, upper : float
        Inclusive allowed range.
    kind : {"float", "int"}
        ``"int"`` parameters must take integral values (years, counts).
    role : {"input", "derived"}
        ``"derived"`` entries are computed from inputs (:data:`DERIVED`); the others are inputs.
    group : {"technical", "economic"}
        Which table of the paper the parameter belongs to.
    tag : {"paper", "orig", "chosen"}
        Provenance: stated in the paper, taken from the original study's implementation, or
        chosen here with a justification (see the spec's decisions).
    symbol : str
        Symbol used in the equations of the book.
    description, source : str
        Meaning of the parameter and where its value comes from.
    """

    name: str
    value: float
    unit: str
    lower: float
    upper: float
    kind: str
    role: str
    group: str
    tag: str
    symbol: str
    description: str
    source: str

    def validate(self, value: Any) -> FloatLike:
        """Check ``value`` against this parameter's type and range; return it normalised.

        Scalars come back as ``float``, arrays as ``float64`` arrays.
        """
        owned = isinstance(value, np.ndarray) and value.dtype.kind in "iuf" and value.ndim > 0
        if owned:
            # Own contiguous copy first: the caller's array stays writable, and the checks
            # below run on contiguous memory (a column of a sample matrix is strided).
            value = np.array(value, dtype=np.float64, order="C")
        arr = check_in_range(self.name, value, self.lower, self.upper, unit=self.unit)
        if self.kind == "int" and not np.all(arr == np.round(arr)):
            bad = float(arr[arr != np.round(arr)].flat[0]) if arr.ndim else float(arr)
            raise ParameterError(
                f"{self.name}: expected an integer number of {self.unit}, got {bad:g}"
            )
        if arr.ndim == 0:
            return int(arr) if self.kind == "int" else float(arr)
        return arr if owned else np.array(arr, dtype=np.float64)


@cache
def _load_specs() -> dict[str, ParamSpec]:
    table = read_table(PARAMS_FILE, required_columns=_COLUMNS)
    if table["name"].duplicated().any():
        dup = table.loc[table["name"].duplicated(), "name"].tolist()
        raise DataFileError(f"{PARAMS_FILE}: duplicated parameter name(s) {dup}")
    out: dict[str, ParamSpec] = {}
    for row in table.itertuples(index=False):
        spec = ParamSpec(
            name=str(row.name),
            value=float(row.value),
            unit=str(row.unit),
            lower=float(row.lower),
            upper=float(row.upper),
            kind=str(row.kind),
            role=str(row.role),
            group=str(row.group),
            tag=str(row.tag),
            symbol=str(row.symbol),
            description=str(row.description),
            source=str(row.source),
        )
        if spec.kind not in ("float", "int"):
            raise DataFileError(
                f"{PARAMS_FILE}: {spec.name}: kind must be float or int, got {spec.kind!r}"
            )
        if spec.role not in ("input", "derived"):
            raise DataFileError(
                f"{PARAMS_FILE}: {spec.name}: role must be input or derived, got {spec.role!r}"
            )
        if (spec.role == "derived") != (spec.name in DERIVED):
            raise DataFileError(
                f"{PARAMS_FILE}: {spec.name}: role {spec.role!r} disagrees with ctlib.params.DERIVED"
            )
        if not spec.lower <= spec.value <= spec.upper:
            raise DataFileError(
                f"{PARAMS_FILE}: {spec.name}: reference value {spec.value:g} outside its own range "
                f"[{spec.lower:g}, {spec.upper:g}]"
            )
        out[spec.name] = spec
    return out


def specs() -> dict[str, ParamSpec]:
    """All parameter specifications, keyed by name, in file order."""
    return dict(_load_specs())


@dataclass(frozen=True, eq=False)
class ReferenceParams(ParameterSet):
    """Immutable parameter set of the screening and economic models.

    Build it with :func:`reference` (values from ``data/``) rather than directly. Every field
    is a float or a float array; arrays broadcast against each other. Use :meth:`replace` to
    derive a modified set, :meth:`to_frame` for a table with units and sources.
    """

    span_m: FloatLike
    """Anchor-to-Main-Unit cable span. [m]"""
    strip_width_m: FloatLike
    """Width of one worked strip (one round). [m]"""
    shape_efficiency: FloatLike
    """Field-shape efficiency applied by the screening model (corpus median reported separately). [-]"""
    draft_n: FloatLike
    """Implement draft on the loaded leg (representative P50 of the medium-load calendar). [N]"""
    transport_load_n: FloatLike
    """Carriage tool plus cable drag charged over the full span. [N]"""
    reposition_force_n: FloatLike
    """Rolling-resistance force to step Main Unit and Anchor along the headland. [N]"""
    lateral_travel_m: FloatLike
    """Headland travel per round (strip step plus alignment) so that F_s W = 4.4 kJ. [m]"""
    eta_effective: FloatLike
    """Derived: drivetrain efficiency of the energy budget, eta_one_way x regen_credit_factor. [-]"""
    eta_one_way: FloatLike
    """One-way drivetrain efficiency (motor sizing and the no-regen variant). [-]"""
    regen_credit_factor: FloatLike
    """Multiplier from the one-way chain product to the effective efficiency (0.518/0.50). [-]"""
    regen_drive_fitted: IntLike
    """1 when the four-quadrant drive is fitted, 0 for the unidirectional variant. [-]"""
    pv_specific_w_m2: FloatLike
    """Flat effective PV specific power of the screening model. [W/m2]"""
    pv_area_m2: FloatLike
    """Deployable mono-Si PV area on the Main Unit. [m2]"""
    solar_hours_h: FloatLike
    """Daily hours of flat PV harvest in the screening model. [h/day]"""
    wind_power_w: FloatLike
    """Flat harvested wind power of the screening model. [W]"""
    wind_hours_h: FloatLike
    """Daily hours of flat wind harvest in the screening model. [h/day]"""
    setup_time_s: FloatLike
    """Setup time per round (anchor placement + cable spool + carriage hookup). [s]"""
    op_time_ratio: FloatLike
    """Share of usable time spent pulling under load. [-]"""
    battery_wh: FloatLike
    """Li-ion battery capacity. [Wh]"""
    op_window_h: FloatLike
    """Daily total work window. [h/day]"""
    op_days_per_year: FloatLike
    """Operating days per year. [d/yr]"""
    speed_ref_kmh: FloatLike
    """Nominal loaded carriage speed (time-limited area and motor sizing). [km/h]"""
    speed_max_kmh: FloatLike
    """Upper end of the cable-robot speed window (time-feasibility flag). [km/h]"""
    travel_speed_max_kmh: FloatLike
    """Fastest unloaded return-and-step speed of the carriage (feasibility flag). [km/h]"""
    motor_continuous_w: FloatLike
    """Selected PMSM continuous rating. [W]"""
    motor_peak_w: FloatLike
    """Selected PMSM peak rating (power-limited area). [W]"""
    carriage_mass_kg: FloatLike
    """Structural mass of the carriage. [kg]"""
    diesel_l_per_decare: FloatLike
    """Diesel use of the reference tractor (12 L/ha). [L/dec]"""
    diesel_price_eur_l: FloatLike
    """EU 2024 agricultural diesel price. [EUR/L]"""
    capex_eur: FloatLike
    """Derived: CableTract capital cost, the sum of the itemised bill below. [EUR]"""
    sales_margin_pct: FloatLike
    """Sales margin on capex used by the simple payback. [%]"""
    main_unit_eur: FloatLike
    """Main Unit (2 kW PMSM + drum + frame; includes the 300 EUR four-quadrant drive). [EUR]"""
    anchor_eur: FloatLike
    """Anchor (helical-pile drive + sensors). [EUR]"""
    battery_eur_per_kwh: FloatLike
    """Li-ion pack price. [EUR/kWh]"""
    pv_eur_per_m2: FloatLike
    """Mono-Si PV with balance of system. [EUR/m2]"""
    wind_turbine_eur: FloatLike
    """600 W small wind turbine. [EUR]"""
    install_eur: FloatLike
    """Crating + transport + commissioning. [EUR]"""
    regen_drive_eur: FloatLike
    """Four-quadrant drive premium removed by the unidirectional variant. [EUR]"""
    diesel_tractor_eur: FloatLike
    """Used 80 hp 4WD diesel reference tractor. [EUR]"""
    electric_tractor_eur: FloatLike
    """Monarch/Solectrac-class electric tractor (not used in any NPV). [EUR]"""
    cabletract_maintenance_frac: FloatLike
    """CableTract maintenance as a share of capex per year. [1/yr]"""
    diesel_maintenance_frac: FloatLike
    """Diesel-tractor maintenance as a share of its price per year. [1/yr]"""
    ev_maintenance_frac: FloatLike
    """Electric-tractor maintenance share (unused in the NPV). [1/yr]"""
    grid_price_eur_kwh: FloatLike
    """EU 2024 farm electricity contract. [EUR/kWh]"""
    battery_replacement_year: IntLike
    """Year of the single battery-pack replacement. [yr]"""
    cable_replacement_eur_per_yr: FloatLike
    """Optional cable-replacement line (180 Dyneema or 60 steel; 0 = not in the reference NPV). [EUR/yr]"""
    farm_area_ha_per_yr: FloatLike
    """Annual worked area of the reference farm. [ha/yr]"""
    horizon_yr: IntLike
    """Project horizon. [yr]"""
    discount_rate: FloatLike
    """Real discount rate (EU farm equipment loan rate). [1/yr]"""

    def __post_init__(self) -> None:
        """Check every field against its row of ``data/reference_params.csv``."""
        table = _load_specs()
        names = {f.name for f in fields(self)}
        if names != set(table):
            raise DataFileError(
                f"{PARAMS_FILE} and ReferenceParams disagree: only in file "
                f"{sorted(set(table) - names)}, only in code {sorted(names - set(table))}"
            )
        arrays = {}
        for name in names:
            value = table[name].validate(getattr(self, name))
            object.__setattr__(self, name, value)
            if isinstance(value, np.ndarray):
                value.setflags(write=False)  # keep the set immutable even through its arrays
                arrays[name] = value
        object.__setattr__(self, "_shape", broadcast_shapes_named(arrays) if arrays else ())
        pinned = frozenset(getattr(self, "_pinned", frozenset()))
        object.__setattr__(self, "_pinned", pinned)
        values = self.to_dict()
        for name, d in DERIVED.items():
            if name in pinned:
                continue
            expected = d.compute(values)
            if not np.allclose(values[name], expected, rtol=1e-12, atol=0.0):
                raise _derived_refusal(name)

    @property
    def shape(self) -> tuple[int, ...]:
        """Broadcast shape of all array-valued parameters (``()`` when all are scalars)."""
        return self._shape  # type: ignore[attr-defined]

    @property
    def pinned(self) -> frozenset[str]:
        """Derived entries pinned to a value of their own (not recomputed from their inputs)."""
        return self._pinned  # type: ignore[attr-defined]

    def replace(
        self,
        *,
        pin: Iterable[str] = (),
        unpin: Iterable[str] = (),
        **overrides: Any,
    ) -> ReferenceParams:
        """Return a copy with some parameters changed (validated like the originals).

        Derived entries that are not pinned are recomputed from the new inputs. ``pin`` fixes
        derived entries (at the value given in ``overrides``, else at their current value);
        ``unpin`` returns pinned entries to their formula.
        """
        pinned = (self.pinned | _check_pin(pin)) - _check_pin(unpin)
        return _build(self.to_dict(), overrides, pinned)

    def to_dict(self) -> dict[str, FloatLike]:
        """Parameter values keyed by name."""
        return {f.name: getattr(self, f.name) for f in fields(self)}

    def is_reference(self) -> bool:
        """True when every value equals the bundled reference value (scalars only)."""
        table = _load_specs()
        return all(
            not isinstance(v, np.ndarray) and v == table[k].value for k, v in self.to_dict().items()
        )

    def overrides(self) -> dict[str, FloatLike]:
        """The parameters whose value differs from the bundled reference."""
        table = _load_specs()
        return {
            k: v
            for k, v in self.to_dict().items()
            if isinstance(v, np.ndarray) or v != table[k].value
        }

    def to_frame(self, group: str | None = None) -> pd.DataFrame:
        """Table of the parameters with unit, range, provenance tag and source.

        Parameters
        ----------
        group : {"technical", "economic"}, optional
            Restrict to one group.
        """
        rows = []
        for name, spec in _load_specs().items():
            if group is not None and spec.group != group:
                continue
            value = getattr(self, name)
            rows.append(
                {
                    "name": name,
                    "symbol": spec.symbol,
                    "value": value,
                    "unit": spec.unit,
                    "role": spec.role,
                    "range": f"[{spec.lower:g}, {spec.upper:g}]",
                    "tag": spec.tag,
                    "description": spec.description,
                    "source": spec.source,
                }
            )
        return pd.DataFrame(rows).set_index("name")

    def __repr__(self) -> str:
        """The overridden fields only (the rest is the bundled reference)."""
        changed = self.overrides()
        if not changed:
            return "ReferenceParams(<reference>)"
        inner = ", ".join(
            f"{k}=array{np.shape(v)}" if isinstance(v, np.ndarray) else f"{k}={v:g}"
            for k, v in changed.items()
        )
        return f"ReferenceParams(<reference> with {inner})"


def _check_names(overrides: dict[str, Any]) -> None:
    table = _load_specs()
    unknown = [k for k in overrides if k not in table]
    if unknown:
        import difflib

        hints = []
        for k in unknown:
            close = difflib.get_close_matches(k, table, n=1)
            hints.append(f"{k!r}" + (f" (did you mean {close[0]!r}?)" if close else ""))
        raise ParameterError(
            f"unknown parameter(s) {', '.join(hints)}; known parameters are listed in "
            f"data/{PARAMS_FILE}"
        )


def _check_pin(pin: Iterable[str]) -> frozenset[str]:
    if isinstance(pin, str):
        pin = (pin,)
    names = frozenset(pin)
    bad = sorted(n for n in names if n not in DERIVED)
    if bad:
        raise ParameterError(
            f"pin: {', '.join(map(repr, bad))} not derived; only the derived entries "
            f"{', '.join(DERIVED)} can be pinned (inputs are overridden directly)"
        )
    return names


def _build(
    base: dict[str, Any], overrides: dict[str, Any], pinned: frozenset[str]
) -> ReferenceParams:
    """Base values with overrides, derived entries recomputed unless pinned, validated."""
    _check_names(overrides)
    for name in overrides:
        if name in DERIVED and name not in pinned:
            raise _derived_refusal(name)
    table = _load_specs()
    values = dict(base)
    values.update(overrides)
    for name, d in DERIVED.items():
        if name in pinned:
            continue
        checked = {k: table[k].validate(values[k]) for k in d.inputs}
        broadcast_shapes_named({k: v for k, v in checked.items() if isinstance(v, np.ndarray)})
        value = d.compute({**values, **checked})
        spec = table[name]
        arr = np.asarray(value, dtype=float)
        if np.any((arr < spec.lower) | (arr > spec.upper)):
            bad = (
                float(arr[(arr < spec.lower) | (arr > spec.upper)].flat[0])
                if arr.ndim
                else float(arr)
            )
            raise ParameterError(
                f"{name}: derived value {bad:g} {spec.unit} is outside the allowed range "
                f"[{spec.lower:g}, {spec.upper:g}] {spec.unit} ({d.formula}); change its inputs "
                f"({', '.join(d.inputs)})"
            )
        values[name] = value
    obj = object.__new__(ReferenceParams)
    object.__setattr__(obj, "_pinned", pinned)
    obj.__init__(**values)  # type: ignore[misc]
    return obj


def reference(*, pin: Iterable[str] = (), **overrides: Any) -> ReferenceParams:
    """The co-designed reference parameter set, optionally with keyword overrides.

    Parameters
    ----------
    pin : iterable of str
        Derived entries to pin at the value given in ``overrides`` (or at their reference value)
        instead of recomputing them from their inputs.
    **overrides
        Any input by name; scalars or numpy arrays (arrays must broadcast together). A derived
        entry only together with ``pin``.

    Returns
    -------
    ReferenceParams

    Raises
    ------
    ParameterError
        Unknown name, non-numeric value, NaN, out-of-range value, incompatible shapes, or a
        derived entry overridden without being pinned.
    """
    values: dict[str, Any] = {k: s.value for k, s in _load_specs().items()}
    return _build(values, overrides, _check_pin(pin))


def diesel_fuel_eur_per_decare(p: ReferenceParams) -> FloatLike:
    r"""Fuel cost of the diesel tractor per decare worked, the one definition of it.

    .. math:: c_f = q_d \, p_d

    with :math:`q_d` = ``diesel_l_per_decare`` [L/dec] and :math:`p_d` = ``diesel_price_eur_l``
    [EUR/L]. Returns EUR/dec (arrays broadcast). The screening saving, the cash flow, the
    break-even area and the conventional cost per hectare all start from it.
    """
    return p.diesel_l_per_decare * p.diesel_price_eur_l


def spec_table(group: str | None = None) -> pd.DataFrame:
    """Reference parameter table (values at the reference) for the book."""
    return reference().to_frame(group=group)
