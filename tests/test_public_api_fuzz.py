"""Boundary-validation harness: every public function of ctlib against bad input (issue 13).

The harness enumerates the public functions (``__all__``) of every ctlib module, except the
file readers and run tooling owned elsewhere (``EXCLUDED``) and the claims audit. For each
function it first finds a *valid call* from a registry of sensible values by argument name
(``_valid_values``, with a few per-function entries in ``_valid_for`` where one name means
another type elsewhere); a function whose required arguments are not in the registry, or whose valid call
fails or takes too long, is counted as not covered. Then each numeric argument in turn gets each
bad value of ``BAD`` (NaN, +-inf, negative, zero, huge, wrong type, empty, mis-shaped, None),
the others keeping their valid value (``tiny``, 1e-3, is legal for most arguments: it checks the
work limits, e.g. a 1 mm span in the layout). A case fails on

* a **hang**: the call does not return within ``CASE_TIMEOUT_S`` (SIGALRM), or blows the
  memory limit of the worker process;
* a **dependency traceback**: an exception that is not a ctlib error type and whose message
  does not name the argument (what a user cannot act on);
* a **silent NaN**: the call returns an output holding NaN where the valid call had none.

A ctlib error (``ParameterError``/``DataFileError``) that does not name the argument is
counted as *unhelpful* but is not a failure. The run happens in a worker process with an
address-space limit, so a memory blow-up cannot take the test session down with it.

``python tests/test_public_api_fuzz.py`` prints the counts per class and every failing case;
``--record`` stores the covered functions and the remaining gaps in ``fuzz_baseline.json``.
"""

from __future__ import annotations

import importlib
import inspect
import json
import math
import pkgutil
import signal
import subprocess
import sys
import time
from collections.abc import Callable
from pathlib import Path
from typing import Any

import numpy as np
import pytest

EXCLUDED = (
    "ctlib.fields_io",
    "ctlib.energy.tmy",
    "ctlib.book.studies",
    "ctlib.book.atlas",
    "ctlib.cli.layout",
    "ctlib.__main__",
)
CASE_TIMEOUT_S = 10
VALID_TIMEOUT_S = 3
MEMORY_LIMIT_BYTES = 3 * 1024**3
#: Covered functions and the remaining known gaps of the last full run (``--record``). The
#: tests run the harness on the recorded functions (so that a slower machine does not change
#: what is covered) and assert: no hang at all, and no dependency traceback or silent NaN
#: outside the recorded gaps (a ratchet: fixing a gap means re-recording it away).
BASELINE_FILE = Path(__file__).with_name("fuzz_baseline.json")


def _valid_values() -> dict[str, Any]:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from shapely.geometry import box

    from ctlib import params

    p = params.reference()
    _, ax = plt.subplots()
    return {
        "params": p,
        "p": p,
        "span_m": 50.0,
        "weight_n_per_m": 0.45,
        "load_n": 1800.0,
        "tension_n": 1800.0,
        "tension_h_n": 1800.0,
        "depth_m": 0.1,
        "rate": 0.08,
        "axial_stiffness_n": 5.0e6,
        "capacity_n": 2000.0,
        "speed_kmh": 1.5,
        "implement_id": "codesign_planter_4row",
        "mbl_n": 60000.0,
        "mass_kg_per_m": 0.046,
        "wind_m_s": 5.0,
        "horizon_yr": 15,
        "day_of_year": 180,
        "distance_m": 50.0,
        "head_load_n": 1800.0,
        "width_m": 1.5,
        "sheave_ratio": 20.0,
        "velocity_m_s": 0.5,
        "bends_per_yr": 1000.0,
        "diameter_m": 0.1,
        "energy_j": 1000.0,
        "draft_n": 1800.0,
        "contact_area_m2": 0.05,
        "capacity_wh": 9000.0,
        "hour": 12.0,
        "temp_air_c": 20.0,
        "area_m2": 15.0,
        "cos_z": 0.8,
        "eta": 0.5,
        "n_augers": 9,
        "length_m": 50.0,
        "eta_one_way": 0.5,
        "eta_effective": 0.518,
        "slope_rad": 0.05,
        "modulus_n_m2": 1.0e7,
        "life_yr": 10.0,
        "fraction": 0.6,
        "pressure_kpa": 100.0,
        "speed_m_per_s": 0.5,
        "t_s": 1.0,
        "payback_yr": 3.0,
        "investment_eur": 10000.0,
        "annual_saving_eur": 2000.0,
        "amount_eur": 1000.0,
        "year": 5,
        "battery_wh": 9000.0,
        "ghi_w_m2": 500.0,
        "lat_deg": 40.0,
        "area_ha_per_yr": 25.0,
        "energy_kwh_per_ha": 8.9,
        "ghi_kwh_m2": 1500.0,
        "pv_area_m2": 15.0,
        "x_m": 10.0,
        "sag_m": 0.5,
        "force_n": 1000.0,
        "efficiency": 0.9,
        "work_j": 1000.0,
        "grade_pct": 5.0,
        "mass_kg": 250.0,
        "cable_borne_weight_n": 200.0,
        "friction_angle_deg": 30.0,
        "bending_stiffness_n_m2": 1.0e6,
        "head_deflection_m": 0.0254,
        "deflection_m": 0.0254,
        "single_pile_n": 1000.0,
        "variant_capex_eur": 40000.0,
        "min_bandwidth_hz": 1.0,
        "efficiencies": np.array([0.9, 0.9, 0.8]),
        "drafts": np.array([1800.0, 2500.0]),
        "loads_n": np.array([1800.0, 2500.0]),
        "net_w": np.array([100.0, -50.0]),
        "flows_eur": np.array([-1000.0, 300.0, 300.0, 300.0, 300.0]),
        "theta": 0.2,
        "polygons": [box(0.0, 0.0, 100.0, 60.0)],
        "polygon": box(0.0, 0.0, 100.0, 60.0),
        "ax": ax,
        "x": 1.0,
        "y": 2.0,
        "text": "label",
        "tractor_fraction_pct": 47.0,
        "carriage_fraction_pct": 1.3,
        "soil_id": "loose",
        "row_multipliers": np.array([0.8, 0.4, 0.3]),
    }


def _valid_for() -> dict[str, dict[str, Any]]:
    """Valid values of single functions whose argument name means another type elsewhere."""
    import pandas as pd

    drafts = pd.DataFrame({"p50_n": [1800.0, 2500.0], "p90_n": [3000.0, 4000.0]}, index=["a", "b"])
    return {
        "ctlib.schematics.operating_round": {"speed_kmh": np.array([1.0, 2.5])},
        "ctlib.physics.motor.implement_motor_power": {"drafts": drafts},
        "ctlib.physics.anchor.auger_table": {"loads_n": pd.Series({"a": 1800.0, "b": 2500.0})},
    }


#: Bad values, by class. Each is fed to one numeric argument at a time.
BAD: dict[str, Callable[[], Any]] = {
    "nan": lambda: float("nan"),
    "+inf": lambda: float("inf"),
    "-inf": lambda: float("-inf"),
    "negative": lambda: -1.0,
    "zero": lambda: 0.0,
    "tiny": lambda: 1e-3,
    "huge": lambda: 1e300,
    "wrong_type": lambda: "abc",
    "empty": lambda: np.array([]),
    "mis_shaped": lambda: np.ones((2, 3, 4)),
    "none": lambda: None,
}


class _Timeout(Exception):
    pass


def _alarm(signum: int, frame: object) -> None:
    raise _Timeout


def public_functions() -> list[tuple[str, Callable[..., Any]]]:
    """(qualified name, function) of every function in a ctlib module's ``__all__``."""
    import ctlib

    out = []
    for info in pkgutil.walk_packages(ctlib.__path__, "ctlib."):
        name = info.name
        if name in EXCLUDED or name.startswith("ctlib.audit"):
            continue
        module = importlib.import_module(name)
        for attr in getattr(module, "__all__", ()):
            obj = getattr(module, attr, None)
            if inspect.isfunction(obj) and obj.__module__ == name:
                out.append((f"{name}.{attr}", obj))
    return out


def _has_nan(value: Any, depth: int = 0) -> bool:
    import dataclasses

    import pandas as pd

    if depth > 4:
        return False
    if isinstance(value, float):
        return math.isnan(value)
    if isinstance(value, np.ndarray | np.generic):
        return value.dtype.kind == "f" and bool(np.isnan(value).any())
    if isinstance(value, pd.DataFrame | pd.Series):
        numeric = value.select_dtypes("number") if isinstance(value, pd.DataFrame) else value
        if isinstance(numeric, pd.Series) and numeric.dtype.kind not in "fiu":
            return False
        return bool(np.isnan(np.asarray(numeric, dtype=float)).any())
    if dataclasses.is_dataclass(value) and not isinstance(value, type):
        return any(_has_nan(getattr(value, f.name), depth + 1) for f in dataclasses.fields(value))
    if isinstance(value, dict):
        return any(_has_nan(v, depth + 1) for v in value.values())
    if isinstance(value, list | tuple):
        return any(_has_nan(v, depth + 1) for v in value[:50])
    return False


def _call(func: Callable[..., Any], kwargs: dict[str, Any], timeout_s: int) -> tuple[str, Any]:
    signal.signal(signal.SIGALRM, _alarm)
    signal.alarm(timeout_s)
    try:
        return "ok", func(**kwargs)
    except _Timeout:
        return "timeout", None
    except MemoryError:
        return "memory", None
    except Exception as exc:  # classifying every exception is the point
        return "raised", exc
    finally:
        signal.alarm(0)


def run(verbose: bool = False, only: set[str] | None = None) -> dict[str, Any]:
    """Run the harness (on ``only`` when given); return counts, covered names, failures."""
    import warnings

    from ctlib.errors import DataFileError, ParameterError

    warnings.simplefilter("ignore")
    valid = _valid_values()
    valid_for = _valid_for()
    counts = dict.fromkeys(
        ("functions", "covered", "cases", "hang", "dependency", "silent_nan", "unhelpful"), 0
    )
    failures: list[dict[str, str]] = []
    covered: list[str] = []
    for qualname, func in public_functions():
        counts["functions"] += 1
        if only is not None and qualname not in only:
            continue
        sig = inspect.signature(func)
        kwargs: dict[str, Any] = {}
        fuzzable = []
        skip = False
        own = valid_for.get(qualname, {})
        for par in sig.parameters.values():
            if par.kind in (par.VAR_POSITIONAL, par.VAR_KEYWORD):
                continue
            if par.name in own:
                kwargs[par.name] = own[par.name]
            elif par.name in valid:
                kwargs[par.name] = valid[par.name]
            elif par.default is not inspect.Parameter.empty:
                kwargs[par.name] = par.default
            else:
                skip = True
                break
            value = kwargs[par.name]
            if isinstance(value, int | float | np.ndarray) and not isinstance(value, bool):
                fuzzable.append(par.name)
        if skip or not fuzzable:
            continue
        status, base = _call(func, dict(kwargs), VALID_TIMEOUT_S if only is None else 60)
        if status != "ok":
            continue
        base_nan = _has_nan(base)
        counts["covered"] += 1
        covered.append(qualname)
        for arg in fuzzable:
            for label, make in BAD.items():
                counts["cases"] += 1
                case = dict(kwargs)
                case[arg] = make()
                t0 = time.perf_counter()
                status, out = _call(func, case, CASE_TIMEOUT_S)
                where = {"function": qualname, "argument": arg, "input": label}
                if status in ("timeout", "memory"):
                    counts["hang"] += 1
                    failures.append({**where, "class": "hang", "detail": status})
                elif status == "raised":
                    message = str(out)
                    names_arg = arg in message
                    if isinstance(out, ParameterError | DataFileError):
                        if not names_arg:
                            counts["unhelpful"] += 1
                    elif not names_arg:
                        counts["dependency"] += 1
                        failures.append(
                            {
                                **where,
                                "class": "dependency",
                                "detail": f"{type(out).__name__}: {message[:120]}",
                            }
                        )
                elif label not in ("zero", "tiny") and _has_nan(out) and not base_nan:
                    counts["silent_nan"] += 1
                    failures.append({**where, "class": "silent_nan", "detail": "NaN in output"})
                elif _has_nan(out) and not base_nan:
                    counts["silent_nan"] += 1
                    failures.append({**where, "class": "silent_nan", "detail": f"NaN at {label}"})
                if verbose and time.perf_counter() - t0 > 2:
                    print(f"slow case {where}", file=sys.stderr)
    return {"counts": counts, "covered": covered, "failures": failures}


def _key(f: dict[str, str]) -> str:
    return f"{f['class']} {f['function']}({f['argument']}={f['input']})"


def _worker_main() -> None:
    import resource

    resource.setrlimit(resource.RLIMIT_AS, (MEMORY_LIMIT_BYTES, MEMORY_LIMIT_BYTES))
    recorded = json.loads(BASELINE_FILE.read_text())
    print(json.dumps(run(only=set(recorded["covered"]))))


class _NotStored(Exception):
    """A report whose verdict depends on the machine's load: used once, never stored."""

    def __init__(self, report: dict[str, Any]) -> None:
        super().__init__("report with a timeout")
        self.report = report


def _worker_report() -> dict[str, Any]:
    proc = subprocess.run(
        [sys.executable, __file__, "--worker"],
        capture_output=True,
        text=True,
        timeout=3000,
        cwd=Path(__file__).resolve().parent.parent,
        check=False,
    )
    assert proc.returncode == 0, proc.stderr[-2000:]
    report = json.loads(proc.stdout.strip().splitlines()[-1])
    recorded = json.loads(BASELINE_FILE.read_text())["covered"]
    if report["counts"]["hang"] or sorted(report["covered"]) != sorted(recorded):
        raise _NotStored(report)  # a case or a valid call ran out of time: not deterministic
    return report


@pytest.fixture(scope="module")
def fuzz_report() -> dict[str, Any]:
    """The harness's report on the recorded functions, from a worker process.

    Read through the disk cache (:func:`ctlib.cache.cached`): its key covers the library, the
    data and the environment, and here this file (the harness) and the baseline too, so a rerun
    of unchanged code reads the report the last run computed. A report in which a timeout
    decided something (a hang, a valid call too slow to count as covered) is not stored.
    """
    from ctlib import cache

    config = {"harness": Path(__file__).read_bytes(), "baseline": BASELINE_FILE.read_bytes()}
    try:
        return cache.cached("tests.public_api_fuzz.report", _worker_report, config=config)
    except _NotStored as exc:
        return exc.report


def _failing(report: dict[str, Any], cls: str) -> list[str]:
    gaps = set(json.loads(BASELINE_FILE.read_text())["gaps"])
    return [
        f"{_key(f)}: {f['detail']}"
        for f in report["failures"]
        if f["class"] == cls and (cls == "hang" or _key(f) not in gaps)
    ]


@pytest.mark.slow
def test_harness_covers_most_public_functions(fuzz_report):
    counts = fuzz_report["counts"]
    recorded = json.loads(BASELINE_FILE.read_text())
    assert counts["functions"] > 200
    assert counts["covered"] == len(recorded["covered"]) > 80, counts
    assert counts["cases"] > 1500, counts


@pytest.mark.slow
def test_no_hang(fuzz_report):
    assert _failing(fuzz_report, "hang") == []


@pytest.mark.slow
def test_no_new_dependency_traceback(fuzz_report):
    assert _failing(fuzz_report, "dependency") == []


@pytest.mark.slow
def test_no_new_silent_nan(fuzz_report):
    assert _failing(fuzz_report, "silent_nan") == []


if __name__ == "__main__":
    if "--worker" in sys.argv:
        _worker_main()
    else:
        import resource

        resource.setrlimit(resource.RLIMIT_AS, (MEMORY_LIMIT_BYTES, MEMORY_LIMIT_BYTES))
        result = run(verbose=True)
        print(json.dumps(result["counts"], indent=1))
        if "--record" in sys.argv:
            gaps = sorted(_key(f) for f in result["failures"] if f["class"] != "hang")
            BASELINE_FILE.write_text(
                json.dumps({"covered": result["covered"], "gaps": gaps}, indent=1) + "\n"
            )
        for f in result["failures"]:
            print(f"{f['class']:11s} {f['function']}({f['argument']}={f['input']}): {f['detail']}")


# --- the cases named in issue 13, asserted directly (fast) --------------------------------


def test_nan_pid_gains_refused():
    from ctlib.errors import ParameterError
    from ctlib.verification.s1_depth import model as depth_control

    with pytest.raises(ParameterError, match="kp_n_per_m: got NaN"):
        depth_control.PIDGains(kp_n_per_m=float("nan"))
    with pytest.raises(ParameterError, match="kd_ns_per_m"):
        depth_control.PIDGains(kd_ns_per_m=-1.0)


def test_negative_rated_wind_power_refused():
    from ctlib.energy import wind
    from ctlib.errors import ParameterError

    with pytest.raises(ParameterError, match="rated_power_w"):
        wind.wind_power_w(8.0, rated_power_w=-600.0)
    with pytest.raises(ParameterError, match="rated_power_w"):
        wind.rated_speed_m_s(rated_power_w=-600.0)


def test_hand_built_site_is_validated():
    import dataclasses

    from ctlib.energy import sites
    from ctlib.errors import ParameterError

    site = sites.load_site("Konya_TR")
    with pytest.raises(ParameterError, match="lat_deg: got NaN"):
        dataclasses.replace(site, lat_deg=float("nan"))
    with pytest.raises(ParameterError, match=r"kt: value 1.5 .*\[0, 1\]"):
        dataclasses.replace(site, kt=(1.5,) * 12)


def test_tiny_span_refused_before_work():
    from shapely.geometry import box

    from ctlib import layout
    from ctlib.errors import ParameterError

    t0 = time.perf_counter()
    with pytest.raises(ParameterError, match=r"spans_m: value 0\.001 m would cut"):
        layout.eta_grid([box(0, 0, 100, 100)], spans_m=1e-3)
    assert time.perf_counter() - t0 < 5.0


def test_non_parameter_set_refused_by_models():
    from ctlib import economics, screening, variants
    from ctlib.errors import ParameterError

    for call in (
        lambda: screening.evaluate({"span_m": 50}),
        lambda: economics.npv_replacement_eur({"span_m": 50}),
        lambda: economics.discounted_payback_yr(None),
        lambda: variants.compare(p="reference"),
    ):
        with pytest.raises(ParameterError, match=r"expected a ctlib\.params\.ReferenceParams"):
            call()
