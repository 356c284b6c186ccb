"""ctlib assess end to end: the report, its numbers against the library, no network resource.

The report is made by ``main(argv)`` in this process; the other commands run there too
(:func:`_ctlib_here`), but for one success and one failure of a real ``python -m ctlib``
process (:func:`_ctlib`).
"""

from __future__ import annotations

import json
import re
import subprocess
import sys
from pathlib import Path

import pandas as pd
import pytest
from cli_runner import ctlib_here as _ctlib_here

from ctlib import economics, farm, fields_io, layout, params
from ctlib.book import assess as runner
from ctlib.cli import main
from ctlib.errors import DataFileError

ROOT = Path(__file__).resolve().parents[2]
WEATHER = ROOT / "data/examples/723170TYA.CSV"
FARM = ROOT / "data/fields/farm_5field.geojson"
# any attribute that loads or links a resource: src, href, srcset, poster, data, action, ...
_ATTR_URL = re.compile(
    r"""\b(?:src|href|srcset|poster|data|action|xlink:href)\s*=\s*["']?\s*([^"'\s>]*)""", re.I
)


def _ctlib(*args: str) -> subprocess.CompletedProcess:
    return subprocess.run(
        [sys.executable, "-m", "ctlib", *args], capture_output=True, text=True, timeout=300
    )


@pytest.fixture(scope="module")
def report(tmp_path_factory):
    out = tmp_path_factory.mktemp("assess") / "report"
    status = main(
        [
            "assess",
            "--weather",
            str(WEATHER),
            "--fields",
            str(FARM),
            "--out",
            str(out),
            "--set",
            "pv_area_m2=18",
            "--season-days",
            "150",
            "--no-progress",
        ]
    )
    assert status == 0
    return out


def test_report_files(report):
    names = sorted(p.name for p in report.iterdir())
    assert names == ["report.html", "report.ipynb", "run.json", "summary.csv", "summary.json"]
    manifest = json.loads((report / "run.json").read_text())
    assert manifest["tool"] == runner.TOOL and manifest["complete"]
    assert manifest["parameters"]["overrides"] == {"pv_area_m2": 18.0}
    csv = pd.read_csv(report / "summary.csv")
    summary = json.loads((report / "summary.json").read_text())
    assert list(csv["name"]) == list(summary)


def test_summary_equals_direct_library_calls(report):
    summary = json.loads((report / "summary.json").read_text())
    direct = farm.assess(WEATHER, FARM, overrides={"pv_area_m2": 18.0}, season_days=150).summary()
    assert set(direct) <= set(summary)
    for key, value in direct.items():
        if isinstance(value, float):
            assert summary[key] == pytest.approx(value, rel=1e-9), key
        else:
            assert summary[key] == value, key
    # and a few straight from the models, without ctlib.farm
    p = params.reference(pv_area_m2=18.0, op_days_per_year=150)
    per_field, budget = layout.farm_summary(fields_io.read_fields(FARM), params=p)
    assert summary["needed_h"] == pytest.approx(budget.loc["per_round", "total_h"], rel=1e-9)
    assert summary["available_h"] == 1500.0
    pf = p.replace(farm_area_ha_per_yr=float(per_field["area_ha"].sum()))
    assert summary["npv_additive_eur"] == pytest.approx(
        float(economics.npv_additive_eur(pf)), rel=1e-9
    )
    assert summary["pv_area_m2"] == 18.0


def test_html_is_self_contained(report):
    page = (report / "report.html").read_text()
    urls = _ATTR_URL.findall(page)
    assert urls, "the page has its figures"
    remote = [u for u in urls if not (u.startswith("data:") or u.startswith("#"))]
    assert not remote, remote[:3]
    assert not re.search(r"""(?:src|href)\s*=\s*["']?\s*(?:https?:)?//""", page, re.I)
    assert "<script" not in page.lower() and "@import" not in page
    assert "url(" not in page  # no stylesheet resource either
    assert "{glue" not in page  # every glued number substituted
    assert page.count('src="data:image/png;base64,') >= 6
    summary = json.loads((report / "summary.json").read_text())
    assert summary["site_name"] in page
    assert f"{summary['needed_h']:,.1f} h" in page


def test_rerun_into_its_own_folder_and_refusal_of_a_foreign_one(report, tmp_path):
    foreign = tmp_path / "mine"
    foreign.mkdir()
    (foreign / "notes.txt").write_text("keep me")
    run = _ctlib("assess", "--weather", str(WEATHER), "--fields", str(FARM), "--out", str(foreign))
    assert run.returncode == 1 and run.stderr.count("\n") == 1
    assert "not written by ctlib assess" in run.stderr
    assert sorted(p.name for p in foreign.iterdir()) == ["notes.txt"]
    assert runner.check_out_dir(report) is not None  # its own folder: no --force needed


@pytest.mark.parametrize(
    ("which", "content", "match"),
    [
        ("weather", "LOCATION,x\nnot an epw\n", "not a readable epw file"),
        ("weather", "hello\n", "not a weather file ctlib recognises"),
        ("fields", '{"type": "FeatureCollection", "features": []}', "has no features"),
    ],
)
def test_bad_files_fail_with_one_line(tmp_path, capsys, which, content, match):
    bad = tmp_path / ("w.epw" if which == "weather" else "f.geojson")
    bad.write_text(content)
    weather, fields = (bad, FARM) if which == "weather" else (WEATHER, bad)
    out = str(tmp_path / "out")
    run = _ctlib_here(
        capsys, "assess", "--weather", str(weather), "--fields", str(fields), "--out", out
    )
    assert run.returncode == 1
    assert run.stderr.count("\n") == 1 and match in run.stderr, run.stderr
    assert "Traceback" not in run.stderr
    assert not (tmp_path / "out").exists()


def test_bad_setting_is_a_usage_error(tmp_path, capsys):
    run = _ctlib_here(
        capsys,
        "assess",
        "--weather",
        str(WEATHER),
        "--fields",
        str(FARM),
        "--set",
        "span_m=-3",
        "--out",
        str(tmp_path / "o"),
    )
    assert run.returncode == 2 and "span_m" in run.stderr and "Traceback" not in run.stderr


def test_substitute_glue_formats_and_refuses_unknown_names():
    values = {"a": 1234.5678, "ok": True, "name": "Konya"}
    text = "{glue:text}`a:,.1f` and {glue:text}`ok` at {glue:text}`name`; {glue:}`a:.0f`"
    assert runner.substitute_glue(text, values) == "1,234.6 and yes at Konya; 1235"
    with pytest.raises(DataFileError, match="'b', which was not glued"):
        runner.substitute_glue("{glue:text}`b`", values)
    with pytest.raises(DataFileError, match="format"):
        runner.substitute_glue("{glue:text}`name:.1f`", values)


def test_layout_prints_accounting_and_season_verdict(capsys):
    run = _ctlib("layout", str(FARM))
    assert run.returncode == 0
    assert "accounting: per_round (default)" in run.stdout
    assert re.search(
        r"season: 176\.2 h needed of 1700 h available \(170 days x 10 h\): fits", run.stdout
    )
    short = _ctlib_here(
        capsys,
        "layout",
        str(FARM),
        "--season-days",
        "10",
        "--hours-per-day",
        "4",
        "--accounting",
        "paper",
    )
    assert "accounting: paper" in short.stdout and "does NOT fit" in short.stdout


def test_evaluate_takes_the_harvest_from_a_weather_file(capsys):
    run = _ctlib_here(capsys, "evaluate", "--weather", str(WEATHER))
    assert run.returncode == 0, run.stderr
    weather, _ = farm.read_site(WEATHER)
    p = params.reference()
    harvest = farm.screening_harvest(weather, farm.season_window(weather, 170, 10.0), p)
    assert f"solar_hours_h = {harvest['solar_hours_h']:.4g} h/day" in run.stdout
    assert "GREENSBORO" in run.stdout
    clash = _ctlib_here(capsys, "evaluate", "--weather", str(WEATHER), "wind_power_w=50")
    assert clash.returncode == 2 and "set from --weather" in clash.stderr
