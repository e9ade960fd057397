"""The pages' Jinja2 templates and their filters. The templates are workflow/report/: report.html,
tradeoff.html (the speed-against-accuracy section alone), calibrated.md (the claims as stated and
calibrated, for docs/FIDELITY.md), study.html.j2 (a study file's page), page.css (the one
stylesheet), and the parts they share: _parts.html (a table, an embedded figure, the movie),
_tradeoff.html (the section in both pages) and _claims.txt (the sentences the report and
calibrated.md share). HTML is escaped as it is written (.html, .html.j2), Markdown is not (.md,
.txt); a field a template names and the data lacks stops the rendering (StrictUndefined). The data
is the data side's (claims, tradeoff, fidelity_report, report.py); templates and filters only
spell it:

    fmt                    a number as formatting.fmt spells it ('-' for None, 'n/a' not finite)
    spell                  a study file's value: null for None, a number as fmt, text as it is
    png                    a PNG file as a data: URI (the figures, the movie's poster)
    video(href)            a movie.mp4 as its src: a data: URI up to EMBED_VIDEO_BYTES, else href
    json                   a value as JSON
    markdown_cell          text as a Markdown table's cell (a | spelled /)
    verdict_class          a verdict's class (its colour, page.css)
    is existing, is finite tests: a file that is there, a finite number

    render("report.html", page=page) -> the page as text
"""

import base64
import functools
import json
import math
import os

import jinja2

from . import markdown
from .formatting import fmt

TEMPLATES = os.path.normpath(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "report"))

# Movies up to this size are embedded (base64, as the figures), so the page stays one file: ci run E's
# is 136 kB, a snapshot a frame keeps them small. A larger one is linked by its path relative to the
# page (which then needs results/ beside it): base64 adds a third, and the browser holds the whole
# page before the movie plays.
EMBED_VIDEO_BYTES = 8_000_000

# A verdict's class (page.css); a seed-dependent claim is coloured as inconclusive, any other as n/a.
VERDICT_CLASS = {"agrees": "agrees", "differs": "differs", "qualitative": "qualitative",
                 "inconclusive": "inconclusive", "seed-dependent": "inconclusive"}


def _data_uri(path, kind):
    with open(path, "rb") as fh:
        return f"data:{kind};base64," + base64.b64encode(fh.read()).decode()


def png(path):
    return _data_uri(path, "image/png")


def video(path, href):
    return _data_uri(path, "video/mp4") if os.path.getsize(path) <= EMBED_VIDEO_BYTES else href


def spell(v):
    return "null" if v is None else fmt(v) if isinstance(v, (int, float)) else v


def existing(path):
    return bool(path) and os.path.exists(path)


def finite(x):
    return x is not None and math.isfinite(x)


def calibration_table(calibration):
    """(head, rows of text) of a calibration.json: the report's table and docs/FIDELITY.md's."""
    rows = []
    for run, r in calibration["runs"].items():
        checks = "; ".join(f"{k} {fmt(v['value'])}" for k, v in r.get("check", {}).items())
        rows.append([run, fmt(r["phi"], 4), f"{fmt(r['interval'][0], 4)} to {fmt(r['interval'][1], 4)}", r["from"],
                     ", ".join(r["fitted_to"]), "" if r["from"] != run else ("yes" if r.get("reached") else "no"),
                     checks, "; ".join(r.get("notes", []))])
    return ["run", "phi", "interval", "from", "fitted to", "reached", "checks (not fitted)", "notes"], rows


@functools.lru_cache(maxsize=None)
def environment(folder=TEMPLATES):
    env = jinja2.Environment(loader=jinja2.FileSystemLoader(folder),
                             autoescape=jinja2.select_autoescape(enabled_extensions=("html", "html.j2"), default=False),
                             keep_trailing_newline=True, trim_blocks=True, lstrip_blocks=True,
                             undefined=jinja2.StrictUndefined)
    env.filters.update(fmt=fmt, spell=spell, png=png, video=video, json=json.dumps,
                       markdown_cell=markdown.cell,
                       verdict_class=lambda word: VERDICT_CLASS.get(word, "na"))
    env.tests.update(existing=existing, finite=finite)
    env.globals.update(calibration_table=calibration_table)
    return env


def render(name, **context):
    """The template workflow/report/<name> rendered with `context`."""
    return environment().get_template(name).render(**context)


def macro(name, template="_parts.html"):
    """A macro of a template, as a function (the tests render one part alone): macro("movie")(m)."""
    return getattr(environment().get_template(template).module, name)
