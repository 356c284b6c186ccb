"""Packaging: what the project installs resolves on any machine, and the wheel is self-sufficient.

The static checks run in ``make unit``. The wheel smoke test (marker ``wheel``, ``make
wheel-check``) builds the wheel from a copy of the package sources, installs it into a
throwaway virtual environment in a temporary folder and runs the command line and the models
from there, with the checkout invisible (no ``PYTHONPATH``, no ``CTLIB_DATA``, another working
directory).
"""

from __future__ import annotations

import os
import re
import shutil
import subprocess
import sys
import tomllib
import venv
import zipfile
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]

# A constraint is a plain registry pin: name==version, optionally with hashes or a marker.
_PIN = re.compile(r"^[A-Za-z0-9][A-Za-z0-9._-]*(\[[A-Za-z0-9,._-]+\])?==[A-Za-z0-9.+!_-]+")
# Anything that points at one machine or bypasses the registries.
_FORBIDDEN = (
    (re.compile(r"\s@\s|^[^#]*@\s*\S+:"), "a direct reference (name @ URL)"),
    (re.compile(r"[a-z][a-z0-9+.-]*://", re.I), "a URL"),
    (re.compile(r"\b(git|hg|svn|bzr)\+", re.I), "a VCS URL"),
    (re.compile(r"(^|[\s=\"'])(/|~/|[A-Za-z]:\\)"), "an absolute path"),
    (
        re.compile(r"^\s*(-e|--editable|-f|--find-links|-i|--index-url|--extra-index-url)\b"),
        "a pip option",
    ),
)


def requirement_problems(lines: list[str]) -> list[str]:
    """Each line of a constraints file that is not a plain registry pin, with why."""
    problems = []
    for number, raw in enumerate(lines, start=1):
        line = raw.split("#", 1)[0].strip() if not raw.lstrip().startswith("#") else ""
        if not line:
            continue
        why = [label for pattern, label in _FORBIDDEN if pattern.search(line)]
        if not _PIN.match(line):
            why.append("not a name==version pin")
        if why:
            problems.append(f"line {number}: {raw.strip()!r}: {', '.join(why)}")
    return problems


def dependency_problems(requirements: list[str]) -> list[str]:
    """Each pyproject dependency that points at a URL, a VCS or a path."""
    problems = []
    for req in requirements:
        why = [label for pattern, label in _FORBIDDEN[:4] if pattern.search(req)]
        if why:
            problems.append(f"{req!r}: {', '.join(why)}")
    return problems


def _pyproject() -> dict:
    return tomllib.loads((ROOT / "pyproject.toml").read_text())


# ---------------------------------------------------------------- static checks (make unit)


def test_constraints_are_plain_registry_pins():
    lines = (ROOT / "constraints.txt").read_text().splitlines()
    assert requirement_problems(lines) == []
    names = [re.split(r"[=\[]", line)[0].lower() for line in lines if _PIN.match(line)]
    assert len(names) == len(set(names)), "a package is pinned twice"
    assert "ctlib" not in names, "the project itself must not be pinned"


@pytest.mark.parametrize(
    "planted",
    [
        "django-static-mathjax @ file:///tmp/mj/django_static_mathjax-3.2.2.1-py3-none-any.whl",
        "numpy @ https://example.org/numpy-2.4.6.whl",
        "ctlib @ git+https://example.org/cabletract.git",
        "/tmp/wheels/numpy-2.4.6-cp311-cp311-linux_x86_64.whl",
        "-e .",
        "--find-links /opt/wheels",
        "numpy>=2",
        "./vendor/pkg.tar.gz",
    ],
)
def test_a_planted_bad_constraint_is_caught(planted):
    lines = [*(ROOT / "constraints.txt").read_text().splitlines(), planted]
    problems = requirement_problems(lines)
    assert len(problems) == 1 and repr(planted) in problems[0]


def test_pyproject_dependencies_point_at_the_registries():
    project = _pyproject()["project"]
    requirements = list(project["dependencies"])
    for extra in project.get("optional-dependencies", {}).values():
        requirements += extra
    requirements += _pyproject()["build-system"]["requires"]
    assert dependency_problems(requirements) == []
    assert dependency_problems(["x @ file:///tmp/x.whl"]), "the checker itself must catch a URL"


def test_pyproject_uses_an_spdx_license():
    project = _pyproject()["project"]
    assert isinstance(project["license"], str), "PEP 639: license is an SPDX expression string"
    for name in project.get("license-files", []):
        assert (ROOT / name).is_file()


def test_every_ctlib_package_is_listed():
    """setuptools' explicit package list names every package under ctlib/ (a forgotten one
    would be missing from the wheel) and every data sub-folder."""
    listed = set(_pyproject()["tool"]["setuptools"]["packages"])
    found = {
        ".".join(p.parent.relative_to(ROOT).parts)
        for p in (ROOT / "ctlib").rglob("__init__.py")
        if "__pycache__" not in p.parts
    }
    data = ROOT / "data"
    found |= {"ctlib._bundled"} | {
        "ctlib._bundled." + ".".join(d.relative_to(data).parts)
        for d in data.rglob("*")
        if d.is_dir() and d.name != "__pycache__"
    }
    assert listed == found
    assert _pyproject()["tool"]["setuptools"]["package-dir"] == {"ctlib._bundled": "data"}


def test_the_checkout_guard_refuses_a_foreign_ctlib(tmp_path):
    """With CTLIB_CHECKOUT naming another folder, importing ctlib fails loudly."""
    env = {**os.environ, "CTLIB_CHECKOUT": str(tmp_path), "PYTHONPATH": str(ROOT)}
    run = subprocess.run(
        [sys.executable, "-c", "import ctlib"], env=env, capture_output=True, text=True
    )
    assert run.returncode != 0
    assert "outside the checkout being built" in run.stderr
    env["CTLIB_CHECKOUT"] = str(ROOT)
    ok = subprocess.run([sys.executable, "-c", "import ctlib"], env=env, capture_output=True)
    assert ok.returncode == 0


# ------------------------------------------------------------ wheel smoke test (make wheel-check)

_SNIPPET = """
import ctlib, ctlib.data
from pathlib import Path
from ctlib import params, screening
from ctlib.energy import analysis, weather
here = Path(ctlib.__file__).resolve()
assert here.is_relative_to(Path({venv!r}).resolve()), here
assert ctlib.data.data_dir().resolve().is_relative_to(Path({venv!r}).resolve()), ctlib.data.data_dir()
result = screening.evaluate(params.reference(span_m=75))
print("decares_per_day", float(result.decares_per_day_offgrid))
year = analysis.simulate_year(weather.site_weather("Konya_TR"))
print("grid_hours", float(year.grid_hours))
print("farm", ctlib.data.data_path("fields/farm_5field.geojson"))
"""


def _build_wheel(tmp_path: Path) -> Path:
    """Build the wheel from a copy of what the package needs, so the checkout gets no build/."""
    src = tmp_path / "src"
    src.mkdir()
    for name in ("pyproject.toml", "README.md", "LICENSE"):
        shutil.copy2(ROOT / name, src / name)
    ignore = shutil.ignore_patterns("__pycache__", "*.pyc")
    shutil.copytree(ROOT / "ctlib", src / "ctlib", ignore=ignore)
    shutil.copytree(ROOT / "data", src / "data", ignore=ignore)
    dist = tmp_path / "dist"
    subprocess.run(
        [sys.executable, "-m", "pip", "wheel", "-q", "--no-deps", "--no-build-isolation",
         "--no-index", "-w", str(dist), str(src)],
        check=True, cwd=tmp_path, env=_clean_env(),
    )  # fmt: skip
    (wheel,) = dist.glob("ctlib-*.whl")
    return wheel


def _clean_env() -> dict[str, str]:
    drop = {"PYTHONPATH", "CTLIB_DATA", "CTLIB_CHECKOUT", "VIRTUAL_ENV", "PIP_CONSTRAINT"}
    return {k: v for k, v in os.environ.items() if k not in drop}


@pytest.mark.wheel
def test_wheel_runs_outside_the_checkout(tmp_path):
    wheel = _build_wheel(tmp_path)
    names = set(zipfile.ZipFile(wheel).namelist())
    data_files = sorted(
        p.relative_to(ROOT / "data").as_posix() for p in (ROOT / "data").rglob("*") if p.is_file()
    )
    shipped = sorted(
        n.removeprefix("ctlib/_bundled/") for n in names if n.startswith("ctlib/_bundled/")
    )
    print(f"wheel {wheel.name}: {len(names)} files, {len(shipped)} data files")
    for name in shipped:
        print("  ctlib/_bundled/" + name)
    assert shipped == data_files, "the wheel must carry every file of data/, once"

    # A throwaway environment: the wheel's ctlib, the dependencies borrowed from this
    # environment through a .pth line (a plain path entry: its editable-install hooks do not run).
    # This environment's pip installs into it (pip --python): a pip of its own (ensurepip)
    # would cost more than the rest of the test.
    env_dir = tmp_path / "venv"
    venv.create(env_dir, with_pip=False)
    python = env_dir / "bin" / "python"
    work = tmp_path / "elsewhere"
    work.mkdir()
    env = _clean_env()
    subprocess.run(
        [sys.executable, "-m", "pip", "--python", str(python), "install", "-q", "--no-deps",
         "--no-index", str(wheel)],
        check=True, cwd=work, env=env,
    )  # fmt: skip
    site = subprocess.check_output(
        [str(python), "-c", "import sysconfig; print(sysconfig.get_paths()['purelib'])"], text=True
    ).strip()
    deps = next(p for p in sys.path if p.endswith("site-packages") and Path(p).is_dir())
    Path(site, "ctlib_smoke_deps.pth").write_text(deps + "\n")

    def run(*args: str) -> str:
        done = subprocess.run(args, cwd=work, env=env, capture_output=True, text=True, timeout=300)
        assert done.returncode == 0, f"{args}: {done.stderr[-2000:]}"
        return done.stdout

    out = run(str(env_dir / "bin" / "ctlib"), "evaluate", "span_m=75")
    assert "decares" in out
    snippet = run(str(python), "-c", _SNIPPET.format(venv=str(env_dir)))
    values = dict(line.split(" ", 1) for line in snippet.splitlines())
    assert float(values["decares_per_day"]) > 0
    assert float(values["grid_hours"]) >= 0
    farm = values["farm"].strip()
    assert Path(farm).resolve().is_relative_to(env_dir.resolve())
    layout = run(str(env_dir / "bin" / "ctlib"), "layout", farm)
    assert "field" in layout.lower()
