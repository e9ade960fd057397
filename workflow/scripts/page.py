"""The report's page, rendered from data: the one home of escaping, number formatting, tables and
embedded figures (report.py gathers the data; tradeoff_report.py renders its section with these).

    page.render(head, claims=rows, figures=[Figure(...)], ...) -> one self-contained HTML page
"""

import base64
import html
import json
import math
import os
from dataclasses import dataclass, field


class Raw(str):
    """A table cell that is HTML already (a <code>, a <b>): table() does not escape it."""


def esc(x):
    """Text as HTML: &, <, >, and both quotes."""
    return html.escape(str(x))


def fmt(v, digits=3):
    """A number in `digits` significant digits: '-' where there is none (None), 'n/a' where it is not
    finite, exponent form below 1e-3 and from 1e4 on; text as it is."""
    if v is None:
        return "-"
    if isinstance(v, str):
        return v
    if not math.isfinite(v):
        return "n/a"
    if v != 0 and (abs(v) < 1e-3 or abs(v) >= 1e4):
        return f"{v:.{digits - 1}e}"
    return f"{v:.{digits}g}"


def _cell(x):
    return x if isinstance(x, Raw) else esc(x)


def table(head, rows, attrs="", head_row=True):
    """<table> with a header row of `head` and a row per item of `rows` (cells escaped unless Raw).
    A row may be (attrs, cells) to give the <tr> attributes."""
    out = []
    for r in rows:
        tr_attrs, cells = r if isinstance(r, tuple) else ("", r)
        out.append(f"<tr{tr_attrs}>" + "".join(f"<td>{_cell(c)}</td>" for c in cells) + "</tr>")
    top = "".join(f"<th>{_cell(h)}</th>" for h in head)
    return f"<table{attrs}><tr>{top}</tr>{''.join(out)}</table>"


@dataclass
class Figure:
    name: str
    caption: str
    path: str  # a PNG; a figure whose file is missing is left out


def embed(f):
    """<figure id=name> with the PNG inline (base64), "" where the file is missing."""
    if not os.path.exists(f.path):
        return ""
    with open(f.path, "rb") as fh:
        b64 = base64.b64encode(fh.read()).decode()
    return (f'<figure id="{esc(f.name)}"><img alt="{esc(f.name)}" src="data:image/png;base64,{b64}">'
            f"<figcaption><b>{esc(f.name)}</b>: {_cell(f.caption)}</figcaption></figure>")


def figures(figs):
    return "\n".join(x for x in (embed(f) for f in figs) if x)


CSS = """
body{font-family:sans-serif;max-width:1100px;margin:2em auto;padding:0 1em;color:#222}
table{border-collapse:collapse;margin:1em 0;font-size:0.85em}
td,th{border:1px solid #bbb;padding:3px 6px;text-align:left;vertical-align:top}
th{background:#eee} figure{margin:1.5em 0} img{max-width:100%}
figcaption{font-size:0.9em;color:#333} .agrees{background:#dfd} .differs{background:#fdd}
.na{background:#eee} .qualitative{background:#ffd} .inconclusive{background:#fec} code{font-size:0.9em}
"""

VERDICTS = ("agrees", "differs", "inconclusive", "seed-dependent", "qualitative", "n/a")
# A verdict's row class (CSS above); a seed-dependent claim is coloured as inconclusive.
ROW_CLASS = {"agrees": "agrees", "differs": "differs", "qualitative": "qualitative",
             "inconclusive": "inconclusive", "seed-dependent": "inconclusive"}


@dataclass
class Head:
    profile: str
    generated: str  # ISO time
    host: str
    runs: list
    description: str = ""  # the profile's, from config.yaml
    why: tuple = None  # the fidelity study's two sentences, for the top


@dataclass
class Fidelity:
    sentences: tuple
    figures: list
    tables: list  # (title, head, rows)


@dataclass
class Cost:
    run: str
    stage: str
    wall: float
    cpu: float
    rss: float
    collisions: int = None  # the shear stage's
    rate: float = None  # collisions per CPU second


@dataclass
class Provenance:
    file: str
    stage: str
    version: str = ""
    input_sha256: str = ""
    sha256: str = ""


@dataclass
class Page:
    head: Head
    claims: list = field(default_factory=list)  # claims.across_seeds rows
    fidelity: Fidelity = None
    wl: list = None  # the W_l table's CSV rows (header first); None: no table
    figures: list = field(default_factory=list)
    costs: list = field(default_factory=list)
    tradeoff: str = ""  # tradeoff_report.section
    scenes: list = field(default_factory=list)  # (run, scene dict)
    provenance: list = field(default_factory=list)


def counts(rows):
    return {w: sum(r["verdict"] == w for r in rows) for w in VERDICTS}


def claims_html(rows):
    trs = []
    for r in rows:
        seeds = ("one seed" if r["seeds"] <= 1 else
                 f"{r['seeds']} seeds: {fmt(r['spread'][0])} to {fmt(r['spread'][1])}")
        cells = [r["figure"], r["run"], r["claim"], fmt(r.get("paper")), fmt(r["ours"]), fmt(r["error"], 2), seeds,
                 Raw(f"<b>{esc(r['verdict'])}</b>: {esc(r['how'])}"), r["note"]]
        trs.append((f' class="{ROW_CLASS.get(r["verdict"], "na")}" data-claim="{esc(r["id"])}"', cells))
    head = ["figure", "run", "paper's claim", "paper", "ours (first seed)", "std. error", "seeds", "verdict",
            "how measured"]
    return table(head, trs, ' id="claims"')


def why_html(sentences):
    first, second = sentences
    return f'<p id="why"><b>Why our numbers differ from the paper\'s.</b> {esc(first)} {esc(second)}</p>'


def fidelity_html(f):
    first, second = f.sentences
    tables = []
    for title, head, rows in f.tables:
        tables += [f"<h3>{esc(title)}</h3>", table(head, rows)]
    return f"""<h2 id="fidelity">Why our numbers differ from the paper's (docs/FIDELITY.md)</h2>
<p>{esc(first)} {esc(second)}</p>
{figures(f.figures)}
{chr(10).join(tables)}
"""


def wl_html(rows):
    if rows is None:
        return "<p>No W_l table (run E has no order.h5).</p>"
    return table(rows[0], rows[1:])


def costs_html(costs):
    rows = []
    for c in costs:
        coll = "" if c.collisions is None else f"{c.collisions:.4g}"
        rate = "" if c.collisions is None else fmt(c.rate)
        rows.append([c.run, c.stage, fmt(c.wall), fmt(c.cpu), fmt(c.rss), coll, rate])
    head = ["run", "stage", "wall s", "CPU s", "max RSS MB", "collisions", "collisions / CPU s"]
    total = sum(c.wall for c in costs)
    return f"{table(head, rows)}<p>Sum of stage wall times: {total:.1f} s.</p>"


def scenes_html(scenes):
    rows = []
    for run, s in scenes:
        c, g = s.get("collision", {}), s["grains"]
        rows.append([run, g["count"], g["solid_fraction"], s["geometry"]["box"], c.get("restitution"),
                     c.get("friction"), c.get("beta0"), c.get("V0"), c.get("tc"),
                     s["geometry"].get("walls", {}).get("speed"), json.dumps(s["run"].get("end")),
                     json.dumps(s["run"].get("sample")), s.get("seed")])
    head = ["run", "grains", "phi", "box", "e", "mu", "beta0", "V0", "tc", "U", "end", "sample", "seed"]
    return table(head, rows)


def provenance_html(items):
    rows = [[p.file, p.stage, p.version, Raw(f"<code>{esc(p.input_sha256[:16])}</code>") if p.stage != "scene" else "",
             Raw(f"<code>{esc(p.sha256[:16])}</code>")] for p in items]
    return table(["file", "stage", "version", "input sha256", "file sha256"], rows)


def render(p):
    h, n = p.head, counts(p.claims)
    note = f"<p><b>{esc(h.profile)} profile</b>: {esc(h.description)}</p>" if h.description else ""
    return f"""<!DOCTYPE html>
<html lang="en"><head><meta charset="utf-8"><title>granular-shear report: {esc(h.profile)}</title>
<style>{CSS}</style></head><body>
<h1>Stress fluctuations in continuously sheared dense granular materials: reproduction ({esc(h.profile)} profile)</h1>
<p>Zamankhan et al., Phys. Rev. E 60, 7149 (1999). Generated {esc(h.generated)} on {esc(h.host)}
by <code>workflow/scripts/report.py</code>. Runs: {esc(' '.join(h.runs))}.
Claims: {n['agrees']} agree, {n['differs']} differ, {n['inconclusive']} inconclusive
(outside the tolerance but within 2 standard errors), {n['seed-dependent']} seed-dependent (the seeds'
verdicts differ: no verdict), {n['qualitative']} qualitative, {n['n/a']} not measured.
A verdict stands only where every seed of the run gives it.</p>
{note}
{why_html(h.why) if h.why else ""}
<h2>The paper's numbers beside ours</h2>
<p>Errors: block averages (10 blocks) for time series, standard errors over frames for structure, fit
errors for slopes. Verdict rules are in <code>workflow/claims.yaml</code>.</p>
{claims_html(p.claims)}
{fidelity_html(p.fidelity) if p.fidelity else ""}
<h2>W_l-hat of the crystal region (run E)</h2>
{wl_html(p.wl)}
<h2>Figures</h2>
{figures(p.figures)}
<h2>Cost of each run</h2>
{costs_html(p.costs)}
{p.tradeoff}
<h2>Scene parameters</h2>
{scenes_html(p.scenes)}
<h2>Provenance</h2>
{provenance_html(p.provenance)}
</body></html>
"""
