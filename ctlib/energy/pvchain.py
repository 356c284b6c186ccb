"""A physical PV chain built from pvlib, the alternative to the paper's one-line model.

The paper's array model (``ctlib.energy.pv.pv_power_w``) multiplies the global horizontal
irradiance by a cell efficiency whose cell runs a constant 25 K above the air, with no
angle-of-incidence loss and a flat inverter. This module keeps the paper's module (20 % at
25 °C, −0.4 %/K), its soiling factor and its nominal inverter efficiency, and replaces the
three simplifications with the standard pvlib pieces, each switchable back to the paper's
choice so that a study can attribute a difference to one cause:

1. **Plane of array.** Horizontal (the default, like the paper): beam
   ``G_b = max(GHI − DHI, 0)`` arriving at the angle of incidence θ = solar zenith, sky
   diffuse ``DHI``. Tilted: ``pvlib.irradiance.get_total_irradiance`` with the Hay–Davies sky
   model, ground albedo 0.2.
2. **Angle of incidence** (``aoi_model="physical"``): the glass-cover transmittance of
   ``pvlib.iam.physical`` (Fresnel + absorption, n = 1.526, K L = 0.008, the PVWatts
   defaults) on the beam, and its Marion integral (``pvlib.iam.marion_diffuse``) on the sky
   and ground diffuse; ``None`` is the paper (no loss).
3. **Cell temperature** (``temperature_model``): ``"sapm"`` (default) is the Sandia model
   ``T_c = T_a + G e^{a + b v} + (G/1000) ΔT`` for an open-rack glass/polymer module; it was
   fitted to wind measured at 10 m, which is the height of the typical-year files' wind, and
   the robot's roof-mounted array is cooled from both sides like an open rack.
   ``"faiman"`` (IEC 61853-2, ``T_c = T_a + G / (u0 + u1 v)``) is offered as a second
   opinion; its default coefficients assume wind at module height. ``"paper"`` is the
   paper's ``T_a + 25 K``. ``G`` is the plane-of-array irradiance before the cover loss.
4. **DC power** ``P_dc = s · G_eff · A η₂₅ [1 + γ (T_c − 25)]`` (``pvlib.pvsystem.pvwatts_dc``,
   γ = −0.004 /K, floored at zero), soiling ``s`` = 0.95 on the effective irradiance.
5. **Inverter** (``inverter_model="pvwatts"``): the PVWatts part-load efficiency curve
   ``pvlib.inverter.pvwatts`` with nominal efficiency 0.96 and an inverter sized at
   ``P_dc0 / 1.15`` (the PVWatts default DC/AC ratio), so it clips above that; ``"paper"``
   is the flat 0.96.

Every stage is linear in the array area once the inverter is sized with the array (a fixed
DC/AC ratio), so the chain is computed per square metre and scaled: a sweep over areas costs
one chain evaluation per weather year. With all three switches on ``"paper"`` and a
horizontal array the chain reproduces ``pv_power_w`` to rounding (a test checks it).
"""

from __future__ import annotations

import datetime as _dt
from dataclasses import dataclass
from functools import cache
from pathlib import Path

import numpy as np
from numpy.typing import ArrayLike, NDArray

from ctlib.energy.pv import (
    CELL_OFFSET_K,
    INVERTER_EFF,
    MODULE_EFF,
    SOILING_FACTOR,
    TEMP_COEFF_PER_K,
    check_pv_model,
    pv_power_w,
)
from ctlib.energy.weather import HOURS_PER_YEAR, Weather, check_weather, cos_zenith
from ctlib.errors import DataFileError, ParameterError
from ctlib.validation import as_scalar, check_in_range, check_nonnegative

__all__ = [
    "AOI_MODELS",
    "DC_AC_RATIO",
    "INVERTER_EFF_REF",
    "INVERTER_MODELS",
    "SAPM_MOUNT",
    "TEMPERATURE_MODELS",
    "ChainOutput",
    "SolarGeometry",
    "cell_temperature_c",
    "geometry_from_times",
    "pv_chain",
    "synthetic_geometry",
    "weather_geometry",
    "weather_pv_power_w",
    "weather_pv_w",
]

TEMPERATURE_MODELS = ("sapm", "faiman", "paper")
AOI_MODELS = ("physical", None)
INVERTER_MODELS = ("pvwatts", "paper")
#: SAPM mounting parameters used by default (pvlib TEMPERATURE_MODEL_PARAMETERS key).
SAPM_MOUNT = "open_rack_glass_polymer"
#: DC/AC ratio of the inverter [-] (PVWatts default) and its reference efficiency [-]
#: (pvlib's PVWatts inverter default).
DC_AC_RATIO = 1.15
INVERTER_EFF_REF = 0.9637
#: Ground albedo for a tilted array [-].
ALBEDO = 0.2
#: Reference irradiance [W/m²] at which the module efficiency is rated.
_G_REF_W_M2 = 1000.0


@dataclass(frozen=True)
class SolarGeometry:
    """Sun position of each hour of a weather year.

    Attributes
    ----------
    zenith_deg, azimuth_deg : ndarray
        Solar zenith and azimuth (clockwise from north) [deg] at mid-hour, 8 760 values.
    """

    zenith_deg: NDArray[np.float64]
    azimuth_deg: NDArray[np.float64]


@dataclass(frozen=True)
class ChainOutput:
    """Hourly stages of the chain for one square metre of array.

    Attributes
    ----------
    poa_w_m2 : ndarray
        Plane-of-array irradiance before the cover loss [W/m²].
    effective_w_m2 : ndarray
        Irradiance reaching the cells after cover loss and soiling [W/m²].
    temp_cell_c : ndarray
        Cell temperature [°C].
    dc_w_per_m2, ac_w_per_m2 : ndarray
        DC and AC power per square metre of array [W/m²].
    """

    poa_w_m2: NDArray[np.float64]
    effective_w_m2: NDArray[np.float64]
    temp_cell_c: NDArray[np.float64]
    dc_w_per_m2: NDArray[np.float64]
    ac_w_per_m2: NDArray[np.float64]


def _choice(name: str, value: object, allowed: tuple) -> None:
    if value not in allowed:
        raise ParameterError(f"{name}: got {value!r}; allowed {allowed}")


def synthetic_geometry(lat_deg: float, day_of_year: ArrayLike, hour: ArrayLike) -> SolarGeometry:
    """Sun position in the synthesiser's convention (local solar time, mid-hour, Cooper).

    Uses ``ctlib.energy.weather.cos_zenith`` so that the angle of incidence is the one the
    synthetic irradiance was built with (the sun is up exactly where the synthetic GHI is
    positive). Azimuth from ``cos A = (sin δ − sin φ cos z) / (cos φ sin z)``, east in the
    morning, west in the afternoon [deg clockwise from north].
    """
    from ctlib.energy.weather import declination_deg

    lat = as_scalar("lat_deg", check_in_range("lat_deg", lat_deg, -90.0, 90.0))
    cz = np.clip(cos_zenith(lat, day_of_year, hour), -1.0, 1.0)
    zen = np.degrees(np.arccos(cz))
    dec = np.radians(declination_deg(day_of_year))
    sz = np.maximum(np.sin(np.radians(zen)), 1e-9)
    cos_a = (np.sin(dec) - np.sin(np.radians(lat)) * cz) / (np.cos(np.radians(lat)) * sz)
    az = np.degrees(np.arccos(np.clip(cos_a, -1.0, 1.0)))
    afternoon = np.asarray(hour, dtype=float) + 0.5 > 12.0
    return SolarGeometry(zen, np.where(afternoon, 360.0 - az, az))


def geometry_from_times(
    mid_hour_times: object, lat_deg: float, lon_deg: float, altitude_m: float = 0.0
) -> SolarGeometry:
    """Sun position from pvlib's solar-position algorithm at the given (tz-aware) times.

    Parameters
    ----------
    mid_hour_times : pandas.DatetimeIndex
        Time-zone-aware middle of each hourly interval.
    lat_deg, lon_deg : float
        Site latitude and longitude [deg].
    altitude_m : float
        Site elevation [m].
    """
    import pandas as pd
    import pvlib

    check_in_range("lat_deg", lat_deg, -90.0, 90.0)
    check_in_range("lon_deg", lon_deg, -180.0, 180.0)
    times = pd.DatetimeIndex(mid_hour_times)
    if times.tz is None:
        raise ParameterError("mid_hour_times: need time-zone-aware timestamps")
    sp = pvlib.solarposition.get_solarposition(times, lat_deg, lon_deg, altitude=altitude_m)
    return SolarGeometry(
        sp["apparent_zenith"].to_numpy(dtype=float), sp["azimuth"].to_numpy(dtype=float)
    )


def _file_location(path: Path) -> tuple[float, float, float, float]:
    """Latitude, longitude, UTC offset of the rows' clock [h] and elevation of a file."""
    from pvlib import iotools

    suffix = path.suffix.lower()
    try:
        if suffix == ".epw":
            _, meta = iotools.read_epw(str(path))
            return (float(meta["latitude"]), float(meta["longitude"]), float(meta["TZ"]),
                    float(meta["altitude"]))  # fmt: skip
        fmt = "json" if suffix == ".json" else "csv"
        _, meta = iotools.read_pvgis_tmy(str(path), pvgis_format=fmt, map_variables=True)
        inputs = meta["inputs"]
        loc = inputs["location"] if fmt == "json" else inputs
        lon = float(loc["longitude"])
        return float(loc["latitude"]), lon, float(round(lon / 15.0)), float(loc["elevation"])
    except (ValueError, KeyError, IndexError, TypeError, OSError) as exc:
        raise DataFileError(f"{path}: cannot read the site location ({exc})") from exc


@cache
def _site_geometry(site_id: str) -> SolarGeometry:
    from ctlib.energy.sites import load_site
    from ctlib.energy.weather import calendar

    day, hour, _ = calendar()
    return synthetic_geometry(load_site(site_id).lat_deg, day, hour)


@cache
def _file_geometry(source: str) -> SolarGeometry:
    import pandas as pd

    lat, lon, tz_h, alt = _file_location(Path(source))
    tz = _dt.timezone(_dt.timedelta(hours=tz_h))
    times = pd.date_range("2001-01-01 00:30", periods=HOURS_PER_YEAR, freq="h", tz=tz)
    return geometry_from_times(times, lat, lon, alt)


def weather_geometry(weather: Weather) -> SolarGeometry:
    """Sun position of every hour of ``weather`` (cached per site or file).

    A synthetic year of a bundled site uses the synthesiser's own geometry
    (``synthetic_geometry`` at the site's latitude); a year read from a typical-year file by
    ``ctlib.energy.tmy.read_typical_year`` uses pvlib's solar position at the file's location,
    at mid-hour of the rows' local standard clock (the reader's convention).

    Raises
    ------
    ParameterError
        If the weather is synthetic but its site id is not in ``data/sites.csv``.
    DataFileError
        If the typical-year file is gone or holds no readable location.
    """
    if weather.source == "synthetic":
        from ctlib.energy.sites import site_ids

        if weather.site_id not in site_ids():
            raise ParameterError(
                f"weather.site_id: {weather.site_id!r} is not a bundled site, so its latitude "
                "is unknown; pass a SolarGeometry to pv_chain() directly"
            )
        return _site_geometry(weather.site_id)
    path = Path(weather.source)
    if not path.exists():
        raise DataFileError(f"weather.source: typical-year file {path} does not exist")
    return _file_geometry(str(path))


def cell_temperature_c(
    poa_w_m2: ArrayLike,
    temp_air_c: ArrayLike,
    wind_m_s: ArrayLike,
    model: str = "sapm",
    *,
    cell_offset_k: float = CELL_OFFSET_K,
) -> NDArray[np.float64]:
    """Cell temperature [°C] by the chosen model.

    ``"sapm"``: ``T_a + G e^{a + b v} + (G / 1000) ΔT`` (open rack, glass/polymer:
    a = −3.56, b = −0.075 s/m, ΔT = 3 K); ``"faiman"``: ``T_a + G / (25 + 6.84 v)``;
    ``"paper"``: ``T_a + cell_offset_k`` whatever the sun.

    Parameters
    ----------
    poa_w_m2 : array_like
        Plane-of-array irradiance [W/m²].
    temp_air_c : array_like
        Air temperature [°C].
    wind_m_s : array_like
        Wind speed [m/s] (10 m for SAPM).
    """
    import pvlib

    _choice("temperature_model", model, TEMPERATURE_MODELS)
    g = check_nonnegative("poa_w_m2", poa_w_m2, "W/m2")
    t = check_in_range("temp_air_c", temp_air_c, -80.0, 70.0)
    v = check_nonnegative("wind_m_s", wind_m_s, "m/s")
    if model == "paper":
        return t + float(cell_offset_k)
    if model == "sapm":
        par = pvlib.temperature.TEMPERATURE_MODEL_PARAMETERS["sapm"][SAPM_MOUNT]
        return np.asarray(pvlib.temperature.sapm_cell(g, t, v, **par), dtype=float)
    return np.asarray(pvlib.temperature.faiman(g, t, v), dtype=float)


@cache
def _diffuse_iam(tilt_deg: float) -> tuple[float, float]:
    """Marion's integral of the physical IAM over the sky and the ground [-].

    Cached: it is a numerical integration and depends on the tilt only.
    """
    import pvlib

    iam = pvlib.iam.marion_diffuse("physical", tilt_deg)
    return float(iam["sky"]), float(iam["ground"])


def _plane_of_array(
    ghi: NDArray, dhi: NDArray, dni: NDArray, geom: SolarGeometry, tilt: float, azimuth: float,
    day_of_year: NDArray,
) -> tuple[NDArray, NDArray, NDArray, NDArray]:  # fmt: skip
    """Beam, sky-diffuse and ground-diffuse irradiance on the array and the AOI [deg]."""
    import pvlib

    if tilt == 0.0:
        beam = np.maximum(ghi - dhi, 0.0)
        return beam, dhi, np.zeros_like(ghi), geom.zenith_deg
    aoi = np.asarray(pvlib.irradiance.aoi(tilt, azimuth, geom.zenith_deg, geom.azimuth_deg))
    dni_extra = np.asarray(pvlib.irradiance.get_extra_radiation(day_of_year), dtype=float)
    parts = pvlib.irradiance.get_total_irradiance(
        tilt, azimuth, geom.zenith_deg, geom.azimuth_deg, dni, ghi, dhi,
        dni_extra=dni_extra, model="haydavies", albedo=ALBEDO,
    )  # fmt: skip
    beam = np.nan_to_num(np.asarray(parts["poa_direct"], dtype=float))
    sky = np.nan_to_num(np.asarray(parts["poa_sky_diffuse"], dtype=float))
    ground = np.nan_to_num(np.asarray(parts["poa_ground_diffuse"], dtype=float))
    return np.maximum(beam, 0.0), np.maximum(sky, 0.0), np.maximum(ground, 0.0), aoi


def pv_chain(
    weather: Weather,
    geometry: SolarGeometry | None = None,
    *,
    tilt_deg: float = 0.0,
    surface_azimuth_deg: float = 180.0,
    temperature_model: str = "sapm",
    aoi_model: str | None = "physical",
    inverter_model: str = "pvwatts",
    module_eff: float = MODULE_EFF,
    temp_coeff_per_k: float = TEMP_COEFF_PER_K,
    soiling: float = SOILING_FACTOR,
    inverter_eff: float = INVERTER_EFF,
    dc_ac_ratio: float = DC_AC_RATIO,
) -> ChainOutput:
    """Run the physical chain on one weather year for one square metre of array.

    Implements ``P_ac = f_inv(s · G_eff η₂₅ [1 + γ (T_c − 25)])`` with
    ``G_eff = G_b · IAM(θ) + G_d · IAM_d``, the stages described in the module docstring.

    Parameters
    ----------
    weather : Weather
        Hourly year (GHI, DHI, DNI [W/m²], air temperature [°C], wind [m/s]).
    geometry : SolarGeometry, optional
        Sun position; default ``weather_geometry(weather)``.
    tilt_deg : float
        Array tilt from horizontal [deg], 0…90 (default 0, the paper's horizontal array).
    surface_azimuth_deg : float
        Direction the tilted array faces [deg clockwise from north], 0…360.
    temperature_model : {"sapm", "faiman", "paper"}
    aoi_model : {"physical", None}
    inverter_model : {"pvwatts", "paper"}
    module_eff : float
        Module efficiency at 25 °C and 1000 W/m² [-].
    temp_coeff_per_k : float
        Power loss per kelvin above 25 °C [1/K] (γ = −temp_coeff_per_k).
    soiling : float
        Soiling transmittance [-].
    inverter_eff : float
        Nominal inverter efficiency [-].
    dc_ac_ratio : float
        Array DC rating over inverter AC rating [-], 0.5…3 (``"pvwatts"`` inverter only).

    Returns
    -------
    ChainOutput
        Hourly stages per square metre of array.
    """
    import pvlib

    check_weather(weather)
    _choice("temperature_model", temperature_model, TEMPERATURE_MODELS)
    _choice("aoi_model", aoi_model, AOI_MODELS)
    _choice("inverter_model", inverter_model, INVERTER_MODELS)
    tilt = float(check_in_range("tilt_deg", tilt_deg, 0.0, 90.0))
    azimuth = float(check_in_range("surface_azimuth_deg", surface_azimuth_deg, 0.0, 360.0))
    check_in_range("module_eff", module_eff, 0.0, 1.0, lower_inclusive=False)
    check_in_range("temp_coeff_per_k", temp_coeff_per_k, 0.0, 0.02)
    check_in_range("soiling", soiling, 0.0, 1.0)
    check_in_range("inverter_eff", inverter_eff, 0.0, 1.0, lower_inclusive=False)
    check_in_range("dc_ac_ratio", dc_ac_ratio, 0.5, 3.0)
    geom = weather_geometry(weather) if geometry is None else geometry
    if np.shape(geom.zenith_deg) != (HOURS_PER_YEAR,):
        raise ParameterError(
            f"geometry.zenith_deg: expected {HOURS_PER_YEAR} values, got {np.shape(geom.zenith_deg)}"
        )
    ghi = weather.ghi_w_m2
    dhi = check_in_range("weather.dhi_w_m2", weather.dhi_w_m2, 0.0, 1500.0)
    dni = check_in_range("weather.dni_w_m2", weather.dni_w_m2, 0.0, 1500.0)
    beam, sky, ground, aoi = _plane_of_array(
        ghi, dhi, dni, geom, tilt, azimuth, weather.day_of_year
    )
    poa = beam + sky + ground
    if aoi_model == "physical":
        iam_beam = np.asarray(pvlib.iam.physical(aoi), dtype=float)  # 0 beyond 90°
        iam_sky, iam_ground = _diffuse_iam(tilt)
        effective = beam * iam_beam + sky * iam_sky + ground * iam_ground
    else:
        effective = poa
    effective = effective * soiling
    t_cell = cell_temperature_c(poa, weather.temp_air_c, weather.wind_m_s, temperature_model)
    pdc0 = _G_REF_W_M2 * module_eff  # DC rating of one square metre [W/m²]
    dc = np.maximum(
        np.asarray(
            pvlib.pvsystem.pvwatts_dc(effective, t_cell, pdc0, -temp_coeff_per_k), dtype=float
        ),
        0.0,
    )
    if inverter_model == "pvwatts":
        pdc0_inv = pdc0 / dc_ac_ratio / inverter_eff  # DC input at the AC nameplate
        ac = np.asarray(
            pvlib.inverter.pvwatts(dc, pdc0_inv, inverter_eff, INVERTER_EFF_REF), dtype=float
        )
        ac = np.maximum(ac, 0.0)
    else:
        ac = dc * inverter_eff
    return ChainOutput(poa, effective, t_cell, dc, ac)


def weather_pv_power_w(
    weather: Weather, area_m2: ArrayLike = 1.0, **chain: object
) -> NDArray[np.float64]:
    """AC power of the physical chain [W], shape ``(8760, *np.shape(area_m2))``.

    ``P(t, A) = A · p_ac(t)`` with ``p_ac`` the chain's AC power per square metre
    (``pv_chain``; ``chain`` passes its keyword options). Linear in A because the inverter is
    sized with the array.
    """
    area = check_nonnegative("area_m2", area_m2, "m2")
    per_m2 = pv_chain(weather, **chain).ac_w_per_m2  # type: ignore[arg-type]
    return per_m2.reshape((-1,) + (1,) * area.ndim) * area


def weather_pv_w(weather: object, area_m2: ArrayLike = 1.0, pv_model: str = "paper") -> NDArray:
    """Hourly AC power of the array on a weather year [W], shape ``(8760, *np.shape(area_m2))``.

    Parameters
    ----------
    weather : ctlib.energy.weather.Weather
        The hourly year.
    area_m2 : array_like
        Array area [m²].
    pv_model : {"paper", "pvlib"}
        ``"paper"``: ``pv_power_w(GHI, T_air, A)``, the paper's model, unchanged;
        ``"pvlib"``: ``ctlib.energy.pvchain.weather_pv_power_w`` with its defaults (horizontal,
        SAPM cell temperature, physical AOI loss, PVWatts inverter curve).
    """
    check_pv_model(pv_model)
    area = np.asarray(area_m2, dtype=float)
    if pv_model == "paper":
        per_m2 = pv_power_w(weather.ghi_w_m2, weather.temp_air_c, 1.0)  # type: ignore[attr-defined]
        return per_m2.reshape((-1,) + (1,) * area.ndim) * check_nonnegative("area_m2", area, "m2")
    return weather_pv_power_w(weather, area)  # type: ignore[arg-type]
