"""Trace pages: ``render --trace`` and ``explore --html`` write a self-contained HTML page
that steps through a trace; the page is opened in headless Chromium, "next" pressed
twice, and the third step's label must be on the screen."""

from __future__ import annotations

import io
import json
import re
import shutil
import xml.etree.ElementTree as ET

import pytest

from checker.cli.main import main

APP = "paper_examples/ex3_5_app2_social2.bas"


def page_parts(html: str) -> tuple[list[dict], list[str]]:
    """The steps the page carries (label, diff) and its pictures (each well-formed SVG)."""
    steps = json.loads(re.search(r"const steps = (.*);\n", html).group(1).replace("<\\/", "</"))
    pictures = re.findall(r'<template id="picture-\d+">(.*?)</template>', html, re.S)
    for picture in pictures:
        ET.fromstring(picture)
    return steps, pictures


@pytest.fixture
def run_trace(tmp_path):
    trace = tmp_path / "ex35.jsonl"
    main(["run", APP, "--seed", "6", "--schedule", "fcfs", "--trace-out", str(trace)], stdout=io.StringIO())
    labels = [line.split(". ", 1)[1] for line in _run_labels()]
    return trace, labels


def _run_labels() -> list[str]:
    out = io.StringIO()
    main(["run", APP, "--seed", "6", "--schedule", "fcfs"], stdout=out)
    return [line for line in out.getvalue().splitlines() if line[:1].isdigit()]


def test_render_trace_writes_a_page_with_every_step_and_picture(tmp_path, run_trace):
    trace, labels = run_trace
    page = tmp_path / "ex35.html"
    out = io.StringIO()
    assert main(["render", APP, "--trace", str(trace), "-o", str(page)], stdout=out) == 0
    assert out.getvalue() == f"wrote {page} (15 steps)\n"
    steps, pictures = page_parts(page.read_text())
    assert [s["label"] for s in steps] == labels and len(pictures) == 16
    assert "B: moved sp into street1 (was in street2)" in steps[1]["diff"]
    assert ">app2<" in pictures[0] and ">social2<" in pictures[0]


def test_a_rejected_trace_is_drawn_up_to_its_first_unexplained_event(tmp_path, run_trace):
    trace, labels = run_trace
    bad = tmp_path / "bad.jsonl"
    bad.write_text("".join(line + "\n" for line in trace.read_text().splitlines() if '"CONNECT' not in line))
    page = tmp_path / "bad.html"
    assert main(["render", APP, "--trace", str(bad), "-o", str(page)], stdout=io.StringIO()) == 1
    html = page.read_text()
    steps, _ = page_parts(html)
    assert len(steps) == 9 and "The trace is rejected at line 11" in html and "sp and srv share no link" in html


def test_explore_html_draws_the_counterexample(tmp_path):
    page = tmp_path / "cx.html"
    out = io.StringIO()
    assert main(["explore", "paper_examples/ex3_10_grabber.bas", "--html", str(page)], stdout=out) == 1
    steps, pictures = page_parts(page.read_text())
    shown = [line.split(". ", 1)[1] for line in out.getvalue().splitlines() if re.match(r"    \d+\. ", line)]
    assert [s["label"] for s in steps] == shown and len(pictures) == len(shown) + 1
    assert "The shortest counterexample to progress" in page.read_text()


def test_the_page_steps_forward_in_a_browser(tmp_path, run_trace):
    chromium = shutil.which("chromium")
    if chromium is None:
        pytest.skip("Debian's chromium is not installed (apt-get install chromium): the page is not opened")
    from playwright.sync_api import sync_playwright  # a test dependency: always there

    trace, labels = run_trace
    page_file = tmp_path / "ex35.html"
    main(["render", APP, "--trace", str(trace), "-o", str(page_file)], stdout=io.StringIO())
    with sync_playwright() as p:
        browser = p.chromium.launch(executable_path=chromium, args=["--headless", "--no-sandbox"])
        page = browser.new_page(viewport={"width": 1400, "height": 900})
        page.goto(page_file.as_uri())
        assert page.inner_text("#label") == f"1. {labels[0]}"
        page.click("#next")
        page.click("#next")
        shot = tmp_path / "step3.png"
        page.screenshot(path=str(shot))
        assert page.inner_text("#label") == f"3. {labels[2]}"
        assert page.inner_text("#position") == "step 3 of 15"
        page.keyboard.press("ArrowLeft")
        assert page.inner_text("#label") == f"2. {labels[1]}"
        assert page.locator("#after svg").count() == 1
        browser.close()
    assert shot.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
