"""Hourly weather for one year: the synthesiser of the paper (sec:synth; spec models §8).

From twelve monthly values per site the synthesiser builds a deterministic 8 760-hour year
on a non-leap calendar: Cooper's declination and the hour angle give the solar zenith, the
monthly clearness index scales the extraterrestrial horizontal irradiance, a
``2·Beta(4, 4)`` cloud factor perturbs each hour and the Haurwitz clear-sky irradiance caps
it; wind speed is Weibull (k = 2) with the monthly mean; air temperature is the monthly mean
plus a 5 K sinusoid peaking at 14:00. Real typical-year files give the same
``Weather`` object (see ``ctlib.energy.tmy``).
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import cache

import numpy as np
from numpy.typing import ArrayLike, NDArray
from scipy.special import gamma

from ctlib.energy.sites import Site, load_site
from ctlib.errors import ParameterError
from ctlib.rng import generator
from ctlib.validation import check_in_range

__all__ = [
    "DAYS_PER_MONTH",
    "HOURS_PER_YEAR",
    "SOLAR_CONSTANT_W_M2",
    "Weather",
    "calendar",
    "cos_zenith",
    "declination_deg",
    "extraterrestrial_horizontal_w_m2",
    "haurwitz_ghi_w_m2",
    "site_weather",
    "synthesise",
]

HOURS_PER_YEAR = 8760
DAYS_PER_MONTH = (31, 28, 31, 30, 31, 30, 31, 31, 30, 31, 30, 31)
#: Solar constant of the original study [W/m²] (decision D-18).
SOLAR_CONSTANT_W_M2 = 1361.0
#: Diurnal temperature amplitude [K] and hour of the maximum (D-18).
DIURNAL_AMPLITUDE_K = 5.0
DIURNAL_PEAK_HOUR = 14.0


@dataclass(frozen=True)
class Weather:
    """One year of hourly weather, 8 760 rows (row ``24(n-1) + h`` is day n, clock hour h).

    Attributes
    ----------
    site_id : str
        Site label.
    ghi_w_m2, dhi_w_m2, dni_w_m2 : ndarray
        Global horizontal, diffuse horizontal and direct normal irradiance [W/m²], hour means.
    wind_m_s : ndarray
        Wind speed at turbine height [m/s].
    temp_air_c : ndarray
        Air temperature [°C].
    day_of_year, hour, month : ndarray of int
        Calendar of each row: day 1…365, clock hour 0…23, month 1…12.
    source : str
        ``"synthetic"`` or the path of the typical-year file.
    """

    site_id: str
    ghi_w_m2: NDArray[np.float64]
    dhi_w_m2: NDArray[np.float64]
    dni_w_m2: NDArray[np.float64]
    wind_m_s: NDArray[np.float64]
    temp_air_c: NDArray[np.float64]
    day_of_year: NDArray[np.int64]
    hour: NDArray[np.int64]
    month: NDArray[np.int64]
    source: str = "synthetic"

    @property
    def annual_ghi_kwh_m2(self) -> float:
        """Annual global horizontal irradiation [kWh/m²/yr] (hourly means × 1 h)."""
        return float(self.ghi_w_m2.sum() / 1e3)

    @property
    def daily_ghi_wh_m2(self) -> NDArray[np.float64]:
        """Daily global horizontal irradiation [Wh/m²/day], 365 values."""
        return self.ghi_w_m2.reshape(365, 24).sum(axis=1)


def calendar() -> tuple[NDArray[np.int64], NDArray[np.int64], NDArray[np.int64]]:
    """Day of year (1…365), clock hour (0…23) and month (1…12) of the 8 760 rows."""
    day = np.repeat(np.arange(1, 366), 24)
    hour = np.tile(np.arange(24), 365)
    month = np.repeat(np.arange(1, 13), np.array(DAYS_PER_MONTH) * 24)
    return day, hour, month


def declination_deg(day_of_year: ArrayLike) -> NDArray[np.float64]:
    """Solar declination [deg], Cooper (1969): ``23.45 sin(2π(284 + n)/365)``."""
    n = check_in_range("day_of_year", day_of_year, 1.0, 366.0)
    return 23.45 * np.sin(2 * np.pi * (284 + n) / 365)


def cos_zenith(lat_deg: ArrayLike, day_of_year: ArrayLike, hour: ArrayLike) -> NDArray[np.float64]:
    """Cosine of the solar zenith angle at the middle of each clock hour [-].

    Local solar time, hour angle ``ω = 15°(h + 0.5 − 12)``; no equation of time and no
    longitude correction (the original study's convention, D-18). Negative when the sun is
    below the horizon.
    """
    lat = np.radians(check_in_range("lat_deg", lat_deg, -90.0, 90.0, unit="deg"))
    dec = np.radians(declination_deg(day_of_year))
    omega = np.radians(15.0 * (check_in_range("hour", hour, 0.0, 24.0, unit="h") + 0.5 - 12.0))
    return np.sin(lat) * np.sin(dec) + np.cos(lat) * np.cos(dec) * np.cos(omega)


def extraterrestrial_horizontal_w_m2(
    day_of_year: ArrayLike, cos_z: ArrayLike
) -> NDArray[np.float64]:
    """Top-of-atmosphere irradiance on a horizontal plane [W/m²], 0 with the sun down.

    ``G_ET = 1361 (1 + 0.033 cos(2πn/365)) cos z``.
    """
    n = check_in_range("day_of_year", day_of_year, 1.0, 366.0)
    cz = check_in_range("cos_z", cos_z, -1.0, 1.0)
    g = SOLAR_CONSTANT_W_M2 * (1 + 0.033 * np.cos(2 * np.pi * n / 365)) * cz
    return np.where(cz > 0, g, 0.0)


def haurwitz_ghi_w_m2(cos_z: ArrayLike) -> NDArray[np.float64]:
    """Haurwitz (1945) clear-sky global horizontal irradiance [W/m²], 0 with the sun down.

    ``G_cs = 1098 cos z exp(−0.057 / cos z)``, the constant of the original study (spec
    models §8); ``pvlib.clearsky.haurwitz`` uses 0.059, which is 0.2 % lower with the
    sun overhead (a test checks the two agree up to that factor).

    Raises
    ------
    ctlib.errors.ParameterError
        ``cos_z`` not numeric, NaN or outside [-1, 1].
    """
    cz = check_in_range("cos_z", cos_z, -1.0, 1.0)
    safe = np.where(cz > 0, cz, 1.0)  # avoid dividing by zero where the result is masked
    return np.where(cz > 0, 1098.0 * safe * np.exp(-0.057 / safe), 0.0)


def synthesise(site: Site, seed: int | np.random.Generator | None = None) -> Weather:
    """Synthesise the hourly year of ``site`` (paper sec:synth; spec models §8).

    Parameters
    ----------
    site : Site
        Site with monthly clearness index, wind and temperature.
    seed : int or numpy.random.Generator, optional
        Random source; default the site's own seed ``crc32(site_id)`` (models §0).

    Returns
    -------
    Weather
        The 8 760-hour year. Draw order: the whole-year cloud vector first, then the wind
        vector (D-18), so a given seed gives bit-identical series.
    """
    rng = generator(site.seed if seed is None else seed)
    day, hour, month = calendar()
    cz = cos_zenith(site.lat_deg, day, hour)
    cloud = 2.0 * rng.beta(4.0, 4.0, size=HOURS_PER_YEAR)
    k_w = rng.weibull(2.0, size=HOURS_PER_YEAR)
    kt = np.asarray(site.kt)[month - 1]
    ghi = np.clip(kt * extraterrestrial_horizontal_w_m2(day, cz) * cloud, 0.0, None)
    ghi = np.minimum(ghi, haurwitz_ghi_w_m2(cz))
    # Weibull k = 2 with mean v̄: scale = v̄ / Γ(1 + 1/k) (Justus 1978)
    wind = k_w * np.asarray(site.wind_m_s)[month - 1] / gamma(1.5)
    temp = np.asarray(site.temp_c)[month - 1] + DIURNAL_AMPLITUDE_K * np.sin(
        2 * np.pi * (hour - (DIURNAL_PEAK_HOUR - 6.0)) / 24
    )
    dhi = 0.3 * ghi
    dni = np.where(cz > 0, (ghi - dhi) / np.maximum(cz, 0.05), 0.0)
    return Weather(site.site_id, ghi, dhi, dni, wind, temp, day, hour, month)


@cache
def _bundled_weather(site_id: str) -> Weather:
    return synthesise(load_site(site_id))


def site_weather(site_id: str) -> Weather:
    """Synthetic year of a bundled site with its default seed (cached per process)."""
    return _bundled_weather(site_id)


def check_weather(weather: Weather) -> Weather:
    """Check a ``Weather`` (length 8 760, finite, physical ranges); return it."""
    for name in ("ghi_w_m2", "wind_m_s", "temp_air_c"):
        values = getattr(weather, name)
        if np.shape(values) != (HOURS_PER_YEAR,):
            raise ParameterError(
                f"weather.{name}: expected {HOURS_PER_YEAR} hourly values, got shape "
                f"{np.shape(values)}"
            )
    check_in_range("weather.ghi_w_m2", weather.ghi_w_m2, 0.0, 1500.0)
    check_in_range("weather.wind_m_s", weather.wind_m_s, 0.0, 80.0)
    check_in_range("weather.temp_air_c", weather.temp_air_c, -80.0, 70.0)
    return weather


def clear_sky_clipping_share(site: Site, seed: int | np.random.Generator | None = None) -> float:
    """Share of the clearness-scaled irradiance that the Haurwitz cap removes [-].

    ``1 − Σ GHI / Σ Kt·G_ET·cloud`` for the same draws as ``synthesise``: the cap cuts the
    upper tail of the cloud factor, most where the clearness index is high, which is why the
    synthesised year falls below ``Σ Kt·G_ET`` at clear sites.
    """
    rng = generator(site.seed if seed is None else seed)
    day, hour, month = calendar()
    cz = cos_zenith(site.lat_deg, day, hour)
    cloud = 2.0 * rng.beta(4.0, 4.0, size=HOURS_PER_YEAR)
    raw = np.asarray(site.kt)[month - 1] * extraterrestrial_horizontal_w_m2(day, cz) * cloud
    capped = np.minimum(raw, haurwitz_ghi_w_m2(cz))
    return float(1.0 - capped.sum() / raw.sum())


def clearness_scaled_annual_kwh_m2(site: Site) -> float:
    """Annual ``Σ K_t · G_ET`` [kWh/m²/yr].

    The year the monthly clearness indices imply before the cloud factor and the clear-sky cap (the
    cloud factor has mean 1).
    """
    day, hour, month = calendar()
    cz = cos_zenith(site.lat_deg, day, hour)
    g_et = extraterrestrial_horizontal_w_m2(day, cz)
    return float((np.asarray(site.kt)[month - 1] * g_et).sum() / 1e3)
