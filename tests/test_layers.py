"""The import layers of ctlib (scripts/check_layers.py): the real package, and planted faults."""

from __future__ import annotations

import importlib.util
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
_spec = importlib.util.spec_from_file_location("check_layers", ROOT / "scripts" / "check_layers.py")
check_layers = importlib.util.module_from_spec(_spec)
sys.modules["check_layers"] = check_layers
_spec.loader.exec_module(check_layers)


def _tree(tmp_path: Path, files: dict[str, str]) -> Path:
    for rel, text in files.items():
        path = tmp_path / rel
        path.parent.mkdir(parents=True, exist_ok=True)
        path.write_text(text, encoding="utf-8")
    return tmp_path


def test_ctlib_respects_its_layers_and_has_no_cycle():
    assert check_layers.check(ROOT) == []


@pytest.mark.parametrize(
    ("module", "source"),
    [
        ("ctlib/economics.py", "from ctlib.audit import ledger\n"),
        ("ctlib/economics.py", "def f():\n    from ctlib.book import report\n"),  # lazy import
        ("ctlib/params.py", "import ctlib.economics\n"),
        ("ctlib/audit/__init__.py", "from ctlib.cli import main\n"),
        ("ctlib/verification/s1_depth/model.py", "from ctlib.figures import depth\n"),
    ],
)
def test_a_planted_upward_import_is_reported(tmp_path, module, source):
    files = {
        "ctlib/__init__.py": "",
        "ctlib/params.py": "",
        "ctlib/economics.py": "",
        "ctlib/audit/__init__.py": "",
        "ctlib/book/__init__.py": "",
        "ctlib/book/report.py": "",
        "ctlib/cli/__init__.py": "",
        "ctlib/figures/__init__.py": "",
        "ctlib/figures/depth.py": "",
        "ctlib/verification/__init__.py": "",
        "ctlib/verification/s1_depth/__init__.py": "",
        "ctlib/verification/s1_depth/model.py": "",
        "ctlib/audit/ledger.py": "",
    }
    files[module] = source
    problems = check_layers.check(_tree(tmp_path, files))
    importer = module.removesuffix(".py").removesuffix("/__init__").replace("/", ".")
    assert problems and all(line.startswith(f"{importer} (") for line in problems), problems


def test_a_planted_cycle_is_reported(tmp_path):
    root = _tree(
        tmp_path,
        {
            "ctlib/__init__.py": "",
            "ctlib/lca.py": "from ctlib import economics\n",
            "ctlib/economics.py": "def f():\n    from ctlib.lca import x\n",
        },
    )
    assert check_layers.check(root) == ["import cycle: ctlib.economics -> ctlib.lca"]


def test_relative_imports_are_resolved():
    deps = check_layers.imports_of("from ..audit import ledger\n", "ctlib.book.report")
    assert "ctlib.audit.ledger" in deps and "ctlib.audit" in deps


def test_a_new_top_level_module_is_a_model_and_may_not_import_upward(tmp_path):
    root = _tree(
        tmp_path,
        {"ctlib/__init__.py": "", "ctlib/newthing.py": "from ctlib.book import report\n",
         "ctlib/book/__init__.py": "", "ctlib/book/report.py": ""},
    )  # fmt: skip
    assert check_layers.layer_of("ctlib.newthing") == "models"
    assert check_layers.check(root) == [
        "ctlib.newthing (models) imports ctlib.book (book)",
        "ctlib.newthing (models) imports ctlib.book.report (book)",
    ]
