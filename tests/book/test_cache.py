"""The build's on-disk results (ctlib.book.cache): keyed on code, data and config, never stale."""

from __future__ import annotations

import importlib.util
import json
from dataclasses import dataclass
from pathlib import Path

import pandas as pd
import pytest

from ctlib import audit
from ctlib import cache as core_cache
from ctlib.book import cache
from ctlib.errors import DataFileError

ROOT = Path(__file__).resolve().parents[2]
#: two quick chapters of the audit (the whole audit takes ~15 s; its checks are tested elsewhere)
QUICK = ("reference", "economics")


def _quick_modules():
    return {k: v for k, v in audit.chapter_modules().items() if k in QUICK}


def _fake_checkout(tmp_path: Path) -> Path:
    (tmp_path / "ctlib").mkdir()
    (tmp_path / "data").mkdir()
    (tmp_path / "pyproject.toml").write_text("[project]\n")
    (tmp_path / "constraints.txt").write_text("numpy==2.0\n")
    (tmp_path / "ctlib" / "model.py").write_text("X = 1\n")
    (tmp_path / "data" / "table.csv").write_text("a\n1\n")
    return tmp_path


def test_source_key_follows_library_data_and_environment(tmp_path):
    root = _fake_checkout(tmp_path)
    first = cache.source_key(root)
    assert cache.source_key(root) == first  # deterministic
    (root / "ctlib" / "__pycache__").mkdir()
    (root / "ctlib" / "__pycache__" / "model.pyc").write_bytes(b"\0")
    assert cache.source_key(root) == first  # byte-code is not source
    for edit in ("ctlib/model.py", "data/table.csv", "constraints.txt"):
        path = root / edit
        old = path.read_text()
        path.write_text(old + "# edited\n")
        assert cache.source_key(root) != first, edit
        path.write_text(old)
        assert cache.source_key(root) == first
    (root / "ctlib" / "new.py").write_text("")
    assert cache.source_key(root) != first  # a new module changes it too


def _cache_key_script():
    spec = importlib.util.spec_from_file_location("cache_key", ROOT / "scripts" / "cache_key.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def test_source_key_is_the_key_of_the_execution_cache():
    module = _cache_key_script()
    assert module.key() == cache.source_key(ROOT) == cache.source_key()


def test_cache_key_clears_only_results_of_other_code(tmp_path, monkeypatch):
    """A new build folder keeps the keyed results already in it; a changed key clears them."""
    module = _cache_key_script()
    keys = iter(["one", "one", "two"])
    monkeypatch.setattr(module, "key", lambda: next(keys))
    stored = tmp_path / "cache" / "study-abc.pkl"
    stored.parent.mkdir()
    stored.write_bytes(b"x")  # a test stored it before the first build (no stamp yet)
    assert module.main([str(tmp_path)]) == 0
    assert stored.exists()
    assert module.main([str(tmp_path)]) == 0  # same key: kept
    assert stored.exists()
    assert module.main([str(tmp_path)]) == 0  # the library changed: cleared
    assert not stored.exists()
    assert (tmp_path / ".execution-key").read_text().strip() == "two"


def test_atlas_stamp_lives_beside_the_pages_not_in_the_build_folder():
    module = _cache_key_script()
    assert module.ATLAS_STAMP.parent == module.ATLAS_PAGES.parent
    assert "_build" not in module.ATLAS_STAMP.parts


def test_audit_frame_is_computed_once_and_read_back_equal(tmp_path, monkeypatch):
    monkeypatch.setenv("CTLIB_BUILD_DIR", str(tmp_path))
    calls = []
    real = audit.audit_records
    fresh = audit.audit_frame(_quick_modules())

    def records(modules=None):
        calls.append(1)
        return real(_quick_modules())

    monkeypatch.setattr(audit, "audit_records", records)
    computed = cache.audit_frame()
    stored = tmp_path / cache.AUDIT_FILE
    assert stored.is_file() and len(calls) == 1
    assert json.loads(stored.read_text())["key"] == cache.source_key()
    read = cache.audit_frame()
    assert len(calls) == 1  # read from the file, not computed again
    pd.testing.assert_frame_equal(computed, fresh)
    pd.testing.assert_frame_equal(read, fresh)  # exact: dtypes, NaN, floats to the last bit
    # another library, data or environment: the stored audit is not used
    monkeypatch.setattr(cache, "source_key", lambda root=None: "another key")
    pd.testing.assert_frame_equal(cache.audit_frame(), fresh)
    assert len(calls) == 2
    # a damaged file is recomputed, never trusted
    stored.write_text("{not json")
    cache.audit_frame()
    assert len(calls) == 3


def test_audit_records_are_plain_values():
    for record in audit.audit_records(_quick_modules()):
        for value in record.values():
            assert value is None or type(value) in (str, float, int, bool), (record, value)


def test_cached_keys_on_config_and_source(tmp_path, monkeypatch):
    monkeypatch.setenv("CTLIB_BUILD_DIR", str(tmp_path))
    calls = []

    def compute(value):
        calls.append(value)
        return {"value": value}

    assert cache.cached("study", lambda: compute(1), config=("a", 1)) == {"value": 1}
    assert cache.cached("study", lambda: compute(2), config=("a", 1)) == {"value": 1}
    assert calls == [1]  # the second call was served from disk
    assert cache.cached("study", lambda: compute(3), config=("a", 2)) == {"value": 3}
    monkeypatch.setattr(core_cache, "source_key", lambda root=None: "edited library")
    assert cache.cached("study", lambda: compute(4), config=("a", 1)) == {"value": 4}
    assert calls == [1, 3, 4]
    assert len(list((tmp_path / "cache").glob("study-*.pkl"))) == 3
    monkeypatch.setenv(core_cache.NO_CACHE_ENV, "1")  # computed afresh, nothing stored
    assert cache.cached("study", lambda: compute(5), config=("a", 1)) == {"value": 5}
    assert calls == [1, 3, 4, 5]
    assert len(list((tmp_path / "cache").glob("study-*.pkl"))) == 3


def test_the_audit_and_the_chapters_share_the_reference_studies(tmp_path, monkeypatch):
    """The audit keys its S1 and 2-D slice runs exactly as chapters 14 and 16 do at the
    reference, so one build computes each once; and the stored result equals a direct run."""
    from ctlib import params
    from ctlib.audit import dem, depth_control
    from ctlib.verification import s1_depth
    from ctlib.verification.s3_soil_tool import lab2d

    monkeypatch.setenv("CTLIB_BUILD_DIR", str(tmp_path))
    calls = []
    monkeypatch.setattr(core_cache, "source_key", lambda root=None: "fixed")

    def fake_run(config=None, params=None, seed=None):
        calls.append((config, params, seed))
        return ("result", len(calls))

    fake_run.__module__, fake_run.__qualname__ = s1_depth.run.__module__, "run"
    # what chapter 14 passes at its reference (papermill's defaults) and what the audit passes
    chapter = core_cache.study(
        fake_run, s1_depth.Config(reserve_n=1600.0, bandwidth_hz=2.0), params.reference(**{})
    )
    assert core_cache.study(fake_run, s1_depth.Config(), params.reference()) == chapter
    assert len(calls) == 1
    fake_run.__module__ = lab2d.run.__module__
    slice_chapter = core_cache.study(fake_run, lab2d.Config.with_dem(), seed=lab2d.DEFAULT_SEED)
    monkeypatch.setattr(lab2d, "run", fake_run)
    assert dem.reference_slice() == slice_chapter
    assert len(calls) == 2
    assert depth_control.cache is core_cache


def test_cached_refuses_an_unsafe_name(tmp_path, monkeypatch):
    monkeypatch.setenv("CTLIB_BUILD_DIR", str(tmp_path))
    with pytest.raises(DataFileError, match="cache name"):
        cache.cached("../escape", lambda: 1)


def test_cached_sees_every_element_of_an_array(tmp_path, monkeypatch):
    import numpy as np

    monkeypatch.setenv("CTLIB_BUILD_DIR", str(tmp_path))
    a, b = np.zeros(5000), np.zeros(5000)
    b[2500] = 1.0  # the two print alike (numpy abbreviates), but are different configurations
    assert repr(a) == repr(b)
    assert cache.cached("arr", lambda: 1, config=a) == 1
    assert cache.cached("arr", lambda: 2, config=b) == 2


@dataclass(frozen=True)
class Config:
    n: int = 1


def test_study_runs_a_study_once_per_key(tmp_path, monkeypatch):
    monkeypatch.setenv("CTLIB_BUILD_DIR", str(tmp_path))
    calls = []

    def run(config=None, params=None, seed=7):
        calls.append((config, params, seed))
        return (config, seed)

    assert cache.study(run, Config(2), seed=3) == (Config(2), 3)
    assert cache.study(run, Config(2), seed=3) == (Config(2), 3)
    assert cache.study(run, Config(2), seed=4) == (Config(2), 4)
    assert cache.study(run, Config(3), seed=3) == (Config(3), 3)
    assert calls == [(Config(2), None, 3), (Config(2), None, 4), (Config(3), None, 3)]
