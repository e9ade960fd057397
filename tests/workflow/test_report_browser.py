"""The ci report in a real browser (report_browser.py: headless chromium at a
1280-pixel viewport, from a file URL): every image decodes, run E's movie
loads with a finite duration and its poster, the console is quiet, nothing
forces a horizontal scroll, and the sections stand in the order the
report's contents promise, the claims table and the fidelity figures among
them. The first screen and the whole page are saved beside
the report (results/ci/report-first-screen.png, report-whole-page.png).
A page with each fault shows that every check can fail.
"""

import os

import pytest

import report_browser

PIXEL = ("iVBORw0KGgoAAAANSUhEUgAAAAEAAAABCAYAAAAfFcSJAAAADUlEQVR42mNkYPhfDwAChwGA60e6kgAAAABJRU5ErkJggg==")


def _in_promised_order(found):
    """The contents' targets, each present, in the page in the contents' order."""
    where = [found["sections"].index(s) for s in found["contents"] if s in found["sections"]]
    return len(where) == len(found["contents"]) and where == sorted(where)


@pytest.fixture(scope="module")
def shown(ci_run):
    assert ci_run.proc.returncode == 0, ci_run.proc.stderr[-3000:]
    return report_browser.inspect(ci_run.profile_dir / "report.html", ci_run.profile_dir)


def test_every_image_decodes(shown):
    assert shown["images"] > 0
    assert shown["broken"] == []


def test_the_movie_loads_with_a_duration(shown):
    assert [v["label"] for v in shown["videos"]] == ["run E movie"], shown["videos"]
    for v in shown["videos"]:
        assert v["error"] is None, v
        assert isinstance(v["duration"], (int, float)) and 0 < v["duration"] < 1e6, v
        assert v["width"] > 0 and v["poster"] == "data:image/png;base64,", v


def test_console_shows_no_errors(shown):
    assert shown["console_errors"] == []


def test_nothing_scrolls_sideways_at_1280_pixels(shown):
    assert shown["viewport"] == report_browser.WIDTH
    assert shown["wide"] == [] and shown["scroll_width"] <= shown["viewport"], shown["wide"]


def test_sections_in_the_order_the_contents_promise(shown):
    from granular_workflow import fidelity_report

    assert {"claims", "fidelity"} <= set(shown["contents"]), shown["contents"]
    assert _in_promised_order(shown), (shown["contents"], shown["sections"])
    # the fidelity figures stand in their section, before the next one the contents name
    after = shown["contents"][shown["contents"].index("fidelity") + 1:]
    end = shown["sections"].index(after[0]) if after else len(shown["sections"])
    section = shown["sections"][shown["sections"].index("fidelity"):end]
    assert all(name in section for name in fidelity_report.CAPTIONS), section


def test_screenshots_of_the_first_screen_and_the_whole_page(shown, ci_run):
    first = ci_run.profile_dir / report_browser.FIRST_SCREEN
    whole = ci_run.profile_dir / report_browser.WHOLE_PAGE
    from PIL import Image

    with Image.open(first) as a, Image.open(whole) as b:
        assert a.size[0] == report_browser.WIDTH and b.size[0] == report_browser.WIDTH
        assert b.size[1] > 2 * a.size[1]  # the whole page, not one screen again
    print(f"\nreport screenshots: {first} {whole}")


def test_each_check_can_fail(tmp_path):
    page = tmp_path / "faulty.html"
    page.write_text(f"""<!DOCTYPE html><html><head><meta charset="utf-8"><title>faulty</title></head><body>
<nav id="contents"><a href="#claims">claims</a><a href="#fidelity">fidelity</a></nav>
<h2 id="fidelity">fidelity</h2><table id="claims"><tr><td>x</td></tr></table>
<img alt="good" src="data:image/png;base64,{PIXEL}"><img alt="broken" src="data:image/png;base64,AAAA">
<video aria-label="broken movie" preload="metadata" src="data:video/mp4;base64,AAAA"></video>
<pre style="width: 2000px">a wide line</pre>
<script>console.error("a fault");</script></body></html>""")
    found = report_browser.inspect(page, tmp_path)
    assert found["broken"] == ["broken"]
    assert [(v["label"], v["duration"]) for v in found["videos"]] == [("broken movie", "NaN")]
    assert found["videos"][0]["error"] is not None
    assert any("a fault" in e for e in found["console_errors"])
    assert found["scroll_width"] > found["viewport"] and found["wide"][0].startswith("pre")
    assert found["contents"] == ["claims", "fidelity"] and not _in_promised_order(found)
    assert os.path.getsize(tmp_path / report_browser.WHOLE_PAGE) > 0
