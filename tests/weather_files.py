"""Writers of typical-year files (EPW, PVGIS JSON and CSV) from a Weather, for the tests.

Shared by the tests of ``ctlib.energy.tmy``, the pvlib chain and the site atlas.
"""

from __future__ import annotations

import json

import numpy as np

from ctlib.energy import weather


def write_epw(
    path,
    w: weather.Weather,
    tz: float = 2.0,
    drop_row: int | None = None,
    missing_ghi_row: int | None = None,
) -> None:
    """A minimal EPW file: 8 header lines and 8 760 data lines of 35 fields."""
    header = [
        f"LOCATION,Test,-,TR,synthetic,000000,37.87,32.49,{tz},1016.0",
        "DESIGN CONDITIONS,0",
        "TYPICAL/EXTREME PERIODS,0",
        "GROUND TEMPERATURES,0",
        "HOLIDAYS/DAYLIGHT SAVINGS,No,0,0,0",
        "COMMENTS 1,written by the test suite",
        "COMMENTS 2,",
        "DATA PERIODS,1,1,Data,Sunday, 1/ 1,12/31",
    ]
    months = np.repeat(np.arange(1, 13), np.array(weather.DAYS_PER_MONTH))
    dom = np.concatenate([np.arange(1, n + 1) for n in weather.DAYS_PER_MONTH])
    lines = []
    for i in range(8760):
        if i == drop_row:
            continue
        d = i // 24
        ghi = 9999 if i == missing_ghi_row else w.ghi_w_m2[i]
        fields = [
            2005,
            months[d],
            dom[d],
            i % 24 + 1,
            60,
            "?9?9?9?9E0?9?9?9*9*9?9*9*9?9*9*9?9*9*9",
            f"{w.temp_air_c[i]:.6f}",
            0.0,
            50,
            101325,
            0,
            0,
            0,
            f"{ghi:.6f}",
            f"{w.dni_w_m2[i]:.6f}",
            f"{w.dhi_w_m2[i]:.6f}",
            0,
            0,
            0,
            0,
            180,
            f"{w.wind_m_s[i]:.6f}",
            0,
            0,
            10,
            77777,
            9,
            999999999,
            0,
            0.1,
            0,
            88,
            0.2,
            0,
            0,
        ]
        lines.append(",".join(str(f) for f in fields))
    path.write_text("\n".join(header + lines) + "\n")


def pvgis_records(w: weather.Weather, lon: float) -> list[dict]:
    """PVGIS rows in UTC: local solar hour h is UTC hour h - round(lon / 15)."""
    shift = round(lon / 15)
    rows = []
    months = np.repeat(np.arange(1, 13), np.array(weather.DAYS_PER_MONTH))
    dom = np.concatenate([np.arange(1, n + 1) for n in weather.DAYS_PER_MONTH])
    for j in range(8760):  # j indexes the UTC hour of the year
        i = (j + shift) % 8760  # the local hour that UTC hour j is
        d = j // 24
        rows.append(
            {
                "time(UTC)": f"2010{months[d]:02d}{dom[d]:02d}:{j % 24:02d}00",
                "T2m": round(float(w.temp_air_c[i]), 6),
                "RH": 50.0,
                "G(h)": round(float(w.ghi_w_m2[i]), 6),
                "Gb(n)": round(float(w.dni_w_m2[i]), 6),
                "Gd(h)": round(float(w.dhi_w_m2[i]), 6),
                "IR(h)": 300.0,
                "WS10m": round(float(w.wind_m_s[i]), 6),
                "WD10m": 180.0,
                "SP": 90000.0,
            }
        )
    return rows


def write_pvgis_json(path, w: weather.Weather, lon: float = 32.49, rows=None) -> None:
    rows = pvgis_records(w, lon) if rows is None else rows
    doc = {
        "inputs": {"location": {"latitude": 37.87, "longitude": lon, "elevation": 1016.0}},
        "outputs": {
            "months_selected": [{"month": m, "year": 2010} for m in range(1, 13)],
            "tmy_hourly": rows,
        },
        "meta": {"inputs": {}, "outputs": {}},
    }
    path.write_text(json.dumps(doc))


def write_pvgis_csv(path, w: weather.Weather, lon: float = 32.49) -> None:
    rows = pvgis_records(w, lon)
    out = [
        "Latitude (decimal degrees): 37.870",
        f"Longitude (decimal degrees): {lon:.3f}",
        "Elevation (m): 1016.0",
        "month,year",
        *[f"{m},2010" for m in range(1, 13)],
        "time(UTC),T2m,RH,G(h),Gb(n),Gd(h),IR(h),WS10m,WD10m,SP",
    ]
    cols = ("time(UTC)", "T2m", "RH", "G(h)", "Gb(n)", "Gd(h)", "IR(h)", "WS10m", "WD10m", "SP")
    out += [",".join(str(r[c]) for c in cols) for r in rows]
    out += ["T2m: 2-m air temperature (degree Celsius)", "G(h): Global irradiance (W/m2)"]
    path.write_bytes(("\r\n".join(out) + "\r\n").encode())
