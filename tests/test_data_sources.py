"""Every bundled data file names its source in data/SOURCES.md."""

from __future__ import annotations

from ctlib.data import data_dir


def test_every_data_file_has_a_source_row():
    root = data_dir()
    sources = (root / "SOURCES.md").read_text()
    files = [
        p.relative_to(root).as_posix()
        for p in root.rglob("*")
        if p.is_file() and p.name != "SOURCES.md" and "sources" not in p.parts
    ]
    assert files
    missing = [f for f in files if f"`{f}`" not in sources]
    assert not missing, f"data files without a source in data/SOURCES.md: {missing}"
