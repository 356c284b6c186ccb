"""The HTML's "PDF edition" entry appears only when the PDF is next to the pages.

Checked in headless Chromium (skipped where it is not installed), from file:// and over http,
on a minimal page with the theme's download menu and ``book/_static/pdf_download.js``.
"""

from __future__ import annotations

import functools
import http.server
import shutil
import subprocess
import threading
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
SCRIPT = ROOT / "book" / "_static" / "pdf_download.js"
CHROMIUM = shutil.which("chromium") or shutil.which("chromium-browser")
MARKER = 'window.cabletractPdf = "cabletract.pdf";\n'

PAGE = """<!DOCTYPE html>
<html data-content_root="../"><head><meta charset="utf-8">
<script src="../_static/pdf_download.js"></script></head>
<body><div class="dropdown-download-buttons"><ul><li>.ipynb</li></ul></div></body></html>
"""

pytestmark = pytest.mark.skipif(CHROMIUM is None, reason="headless Chromium not installed")


def _site(tmp_path: Path, *, pdf: bool, marker: bool) -> Path:
    (tmp_path / "_static").mkdir()
    shutil.copy(SCRIPT, tmp_path / "_static" / SCRIPT.name)
    (tmp_path / "notebooks").mkdir()
    (tmp_path / "notebooks" / "page.html").write_text(PAGE, encoding="utf-8")
    if pdf:
        (tmp_path / "cabletract.pdf").write_bytes(b"%PDF-1.5\n%%EOF\n")
    if marker:
        (tmp_path / "cabletract-pdf.js").write_text(MARKER, encoding="utf-8")
    return tmp_path / "notebooks" / "page.html"


def _dom(url: str) -> str:
    result = subprocess.run(
        [
            CHROMIUM,
            "--headless",
            "--no-sandbox",
            "--disable-gpu",
            "--virtual-time-budget=3000",
            "--dump-dom",
            url,
        ],
        capture_output=True,
        text=True,
        timeout=60,
        check=True,
    )
    return result.stdout


@pytest.mark.parametrize(
    ("pdf", "marker", "shown"),
    [(True, True, True), (False, False, False), (True, False, False)],
    ids=["pdf-and-marker", "nothing", "pdf-without-marker"],
)
def test_entry_from_file_url(tmp_path, pdf, marker, shown):
    page = _site(tmp_path, pdf=pdf, marker=marker)
    dom = _dom(page.as_uri())
    assert ("PDF edition" in dom) is shown
    if shown:
        assert 'href="../cabletract.pdf"' in dom


@pytest.mark.parametrize(
    ("pdf", "shown"), [(True, True), (False, False)], ids=["pdf", "stale-marker"]
)
def test_entry_over_http_needs_the_pdf_itself(tmp_path, pdf, shown):
    _site(tmp_path, pdf=pdf, marker=True)
    handler = functools.partial(http.server.SimpleHTTPRequestHandler, directory=str(tmp_path))
    handler.log_message = lambda *args: None  # type: ignore[method-assign]
    server = http.server.ThreadingHTTPServer(("127.0.0.1", 0), handler)
    thread = threading.Thread(target=server.serve_forever, daemon=True)
    thread.start()
    try:
        dom = _dom(f"http://127.0.0.1:{server.server_address[1]}/notebooks/page.html")
    finally:
        server.shutdown()
        server.server_close()
        thread.join(timeout=5)
    assert ("PDF edition" in dom) is shown


def test_the_pdf_target_writes_the_marker_the_script_reads():
    makefile = (ROOT / "Makefile").read_text(encoding="utf-8")
    assert "cabletract-pdf.js" in makefile and "window.cabletractPdf" in makefile
    assert "cabletract-pdf.js" in SCRIPT.read_text(encoding="utf-8")
