"""The report's page, rendered from data: the one home of escaping, number formatting, tables and
embedded figures and movies (report.py gathers the data; tradeoff_report.py renders the tradeoff page with these).

    page.render(head, claims=rows, figures=[Figure(...)], ...) -> one self-contained HTML page
"""

import base64
import json
import math
import os
from dataclasses import dataclass, field

from .formatting import esc, fmt


class Raw(str):
    """A table cell that is HTML already (a <code>, a <b>): table() does not escape it."""


class Classed:
    """A table cell with a class (its colour): Classed(text or Raw, "agrees")."""

    def __init__(self, content, cls):
        self.content, self.cls = content, cls


def _cell(x):
    return x if isinstance(x, Raw) else esc(x)


def _td(x):
    if isinstance(x, Classed):
        return f'<td class="{esc(x.cls)}">{_cell(x.content)}</td>'
    return f"<td>{_cell(x)}</td>"


def table(head, rows, attrs="", head_row=True):
    """<table> with a header row of `head` and a row per item of `rows` (cells escaped unless Raw).
    A row may be (attrs, cells) to give the <tr> attributes."""
    out = []
    for r in rows:
        tr_attrs, cells = r if isinstance(r, tuple) else ("", r)
        out.append(f"<tr{tr_attrs}>" + "".join(_td(c) for c in cells) + "</tr>")
    top = "".join(f"<th>{_cell(h)}</th>" for h in head)
    return f"<table{attrs}><tr>{top}</tr>{''.join(out)}</table>"


@dataclass
class Figure:
    name: str
    caption: str
    path: str  # a PNG; a figure whose file is missing is left out
    twin_path: str = None  # the calibrated twin's PNG, drawn beside it


def _img(path, alt):
    with open(path, "rb") as fh:
        b64 = base64.b64encode(fh.read()).decode()
    return f'<img alt="{esc(alt)}" src="data:image/png;base64,{b64}">'


def embed(f):
    """<figure id=name> with the PNG inline (base64), "" where the file is missing; with a twin's PNG,
    the two side by side, as stated on the left, calibrated on the right."""
    if not os.path.exists(f.path):
        return ""
    if f.twin_path and os.path.exists(f.twin_path):
        pair = (f'<div class="pair"><div><p class="side">as stated</p>{_img(f.path, f.name)}</div>'
                f'<div><p class="side">calibrated</p>{_img(f.twin_path, f.name + " calibrated")}</div></div>')
        return (f'<figure id="{esc(f.name)}">{pair}'
                f"<figcaption><b>{esc(f.name)}</b>: {_cell(f.caption)}</figcaption></figure>")
    return (f'<figure id="{esc(f.name)}">{_img(f.path, f.name)}'
            f"<figcaption><b>{esc(f.name)}</b>: {_cell(f.caption)}</figcaption></figure>")


def figures(figs, after=None):
    """Every figure, in order; `after` maps a figure's name to HTML placed after it (at the end if that
    figure is missing)."""
    after = dict(after or {})
    out = []
    for f in figs:
        shown = embed(f)
        if shown:
            out += [shown, after.pop(f.name, "")]
    return "\n".join(x for x in out + list(after.values()) if x)


@dataclass
class Movie:
    run: str
    caption: str
    path: str  # movie.mp4; a movie whose file is missing is left out
    poster: str  # its first frame, PNG
    href: str  # the movie relative to the page, for a movie too large to embed
    twin_path: str = None  # the calibrated twin's, drawn beside it
    twin_poster: str = None
    twin_href: str = None


# Movies up to this size are embedded (base64, as the figures), so the page stays one file: ci run E's
# is 136 kB, a snapshot a frame keeps them small. A larger one is linked by its path relative to the
# page (which then needs results/ beside it): base64 adds a third, and the browser holds the whole
# page before the movie plays.
EMBED_VIDEO_BYTES = 8_000_000


def _video(path, poster, href, label):
    if os.path.getsize(path) <= EMBED_VIDEO_BYTES:
        with open(path, "rb") as fh:
            src = "data:video/mp4;base64," + base64.b64encode(fh.read()).decode()
    else:
        src = href
    with open(poster, "rb") as fh:
        still = "data:image/png;base64," + base64.b64encode(fh.read()).decode()
    return (f'<video controls loop muted preload="metadata" aria-label="{esc(label)}" poster="{still}" '
            f'src="{esc(src)}"></video>')


def movie_html(m):
    """<figure id="movie"> with the movie (and the twin's beside it, as embed() pairs figures); "" where
    the file is missing."""
    if m is None or not os.path.exists(m.path):
        return ""
    label = f"run {m.run} movie"
    shown = _video(m.path, m.poster, m.href, label)
    if m.twin_path and os.path.exists(m.twin_path):
        shown = (f'<div class="pair"><div><p class="side">as stated</p>{shown}</div>'
                 f'<div><p class="side">calibrated</p>'
                 f'{_video(m.twin_path, m.twin_poster, m.twin_href, label + " calibrated")}</div></div>')
    return (f'<figure id="movie">{shown}<figcaption><b>movie</b>, run {esc(m.run)}: {_cell(m.caption)}</figcaption>'
            "</figure>")


NAN = float("nan")

CSS = """
body{font-family:sans-serif;max-width:1100px;margin:2em auto;padding:0 1em;color:#222}
table{border-collapse:collapse;margin:1em 0;font-size:0.85em}
td,th{border:1px solid #bbb;padding:3px 6px;text-align:left;vertical-align:top}
th{background:#eee} figure{margin:1.5em 0} img,video{max-width:100%}
figcaption{font-size:0.9em;color:#333} .agrees{background:#dfd} .differs{background:#fdd}
.na{background:#eee} .qualitative{background:#ffd} .inconclusive{background:#fec} code{font-size:0.9em}
.fitted{background:#e8e8ff} .pair{display:grid;grid-template-columns:1fr 1fr;gap:0.5em}
.side{margin:0;font-size:0.85em;font-weight:bold}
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
class Calibrated:
    rows: list  # claims.across_seeds rows of the calibrated twin
    calibration: dict  # calibration.json
    fitted: list  # claim ids the calibration was fitted to: no evidence there


FITTED = "fitted"


@dataclass
class Page:
    head: Head
    claims: list = field(default_factory=list)  # claims.across_seeds rows
    fidelity: Fidelity = None
    wl: list = None  # the W_l table's CSV rows (header first); None: no table
    figures: list = field(default_factory=list)
    costs: list = field(default_factory=list)
    tradeoff: "Tradeoff" = None  # tradeoff_findings.study
    scenes: list = field(default_factory=list)  # (run, scene dict)
    provenance: list = field(default_factory=list)
    calibrated: Calibrated = None
    wl_twin: list = None  # the twin's W_l table
    movie: Movie = None  # run E's, after Fig 9


def counts(rows):
    return {w: sum(r["verdict"] == w for r in rows) for w in VERDICTS}


def judged(rows, fitted=()):
    """The rows that count as evidence: a claim the calibration was fitted to does not."""
    return [r for r in rows if r["id"] not in fitted]


def _value_cell(r):
    if r["seeds"] == 0:
        return "not measured"
    if r["seeds"] == 1:
        return f"{fmt(r['ours'])} (one seed)"
    return f"{fmt(r['ours'])} ({r['seeds']} seeds: {fmt(r['spread'][0])} to {fmt(r['spread'][1])})"


def _verdict_cell(r, fitted=False):
    word = _verdict_text(r, fitted)
    how = "the calibration was fitted to it: not evidence" if fitted else r["how"]
    return Raw(f"<b>{esc(word)}</b>: {esc(how)}")


def _verdict_class(r, fitted=False):
    return "fitted" if fitted else ROW_CLASS.get(r["verdict"], "na")


def claims_pair_html(rows, cal):
    """paper | as stated | calibrated, each with its seeds' spread and verdict."""
    trs = []
    for r, c in zip(rows, cal.rows):
        fitted = r["id"] in cal.fitted
        cells = [r["figure"], r["run"], r["claim"], fmt(r.get("paper")), _value_cell(r),
                 Classed(_verdict_cell(r), _verdict_class(r)), _value_cell(c),
                 Classed(_verdict_cell(c, fitted), _verdict_class(c, fitted)), r["note"]]
        trs.append((f' class="claim" data-claim="{esc(r["id"])}"', cells))  # each verdict cell has its colour
    head = ["figure", "run", "paper's claim", "paper", "as stated: ours", "as stated: verdict", "calibrated: ours",
            "calibrated: verdict", "how measured (as stated)"]
    return table(head, trs, ' id="claims"')


def _short(claim):
    """A claim's name in the lists: its figure and its `short` (claims.yaml)."""
    return f"{claim['figure']}: {claim.get('short', claim['claim'])}"


PHENOMENA = ("at the calibrated states and as stated", "only at the calibrated states", "only as stated",
             "at neither", "not judged (qualitative, not measured or seed-dependent)")


def phenomena(rows, cal):
    """{group: [claims]}: which of the paper's phenomena the model shows where; fitted claims left out."""
    groups = {k: [] for k in PHENOMENA}
    for r, c in zip(rows, cal.rows):
        if r["id"] in cal.fitted:
            continue
        a, b = r["verdict"] == "agrees", c["verdict"] == "agrees"
        if a or b:
            key = PHENOMENA[0] if a and b else PHENOMENA[1] if b else PHENOMENA[2]
        elif {r["verdict"], c["verdict"]} & {"differs", "inconclusive"}:
            key = PHENOMENA[3]
        else:
            key = PHENOMENA[4]
        groups[key].append(_short(r))
    return groups


def _fitted_text(cal):
    return (f"Each run also ran at the solid fraction at which it gives the paper's number (the calibration; "
            f"fitted to {', '.join(cal.fitted)}, which are therefore no evidence). The model shows the paper's "
            f"phenomena:")


def phenomena_markdown(rows, cal):
    """The report's opening paragraph on the calibrated states, as Markdown."""
    items = [f"- **{k}** ({len(v)}): {'; '.join(v) if v else 'none'}." for k, v in phenomena(rows, cal).items()]
    return _fitted_text(cal) + "\n\n" + "\n".join(items)


def phenomena_html(rows, cal):
    items = "".join(f"<li><b>{esc(k)}</b> ({len(v)}): {esc('; '.join(v)) if v else 'none'}.</li>"
                    for k, v in phenomena(rows, cal).items())
    return (f'<div id="phenomena"><p><b>Where the paper\'s phenomena appear.</b> {esc(_fitted_text(cal))}</p>'
            f"<ul>{items}</ul></div>")


def _verdict_text(r, fitted=False):
    return FITTED if fitted else r["verdict"]


def claims_pair_table(rows, cal):
    """(head, rows of text): each claim as stated and calibrated, for Markdown."""
    out = []
    for r, c in zip(rows, cal.rows):
        out.append([r["figure"], r["run"], r.get("short", r["claim"]),
                    fmt(r.get("paper")), _value_cell(r), r["verdict"], _value_cell(c),
                    _verdict_text(c, r["id"] in cal.fitted)])
    return ["figure", "run", "claim", "paper", "as stated", "verdict", "calibrated", "verdict"], out


def calibration_table(calibration):
    """(head, rows of text) of a calibration.json."""
    rows = []
    for run, r in calibration["runs"].items():
        checks = "; ".join(f"{k} {fmt(v['value'])}" for k, v in r.get("check", {}).items())
        rows.append([run, fmt(r["phi"], 4), f"{fmt(r['interval'][0], 4)} to {fmt(r['interval'][1], 4)}", r["from"],
                     ", ".join(r["fitted_to"]), "" if r["from"] != run else ("yes" if r.get("reached") else "no"),
                     checks, "; ".join(r.get("notes", []))])
    return ["run", "phi", "interval", "from", "fitted to", "reached", "checks (not fitted)", "notes"], rows


def calibration_html(cal):
    n = cal.calibration
    text = (f"<p>Each fitted run between its walls at this profile's size, {len(n['seeds'])} seeds a point, "
            f"{n['length']['t_star']:g} t* with the first {n['length']['transient']:g} left out (run A: its own "
            f"length); the phi where the seeds' mean first reaches the paper's number, and the stretch where the "
            f"seeds' spread overlaps the claim's tolerance (<code>calibration.json</code>). A check is measured "
            f"at the chosen phi, never fitted.</p>")
    return f'<h2 id="calibration">The calibration</h2>{text}{table(*calibration_table(n))}'


def markdown_table(head, rows):
    return "\n".join(["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
                     + ["| " + " | ".join(str(c).replace("|", "/") for c in r) + " |" for r in rows])


def calibrated_markdown(profile, rows, cal):
    """calibrated.md: the opening paragraph and the claims as stated and calibrated (fidelity_doc.py)."""
    return (f"### The {profile} profile's claims, as stated and calibrated\n\n{phenomena_markdown(rows, cal)}\n\n"
            f"{markdown_table(*claims_pair_table(rows, cal))}\n")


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


# ---------------------------------------------------------------- speed against accuracy

def knobs(p, i):
    """What a sweep point is: its grains, size, length, transient, sample, tc."""
    tc = p["tc"][i]
    return (f"N = {int(p['grains'][i])} (Lx = Ly = {p['size'][i]:g}), t* = {p['t_star'][i]:g}, "
            f"transient {p['transient'][i]:g}, sample {p['sample'][i]:g}"
            + ("" if not math.isfinite(tc) else f", tc {tc:g} s"))


def _mean_p_table(d):
    """The cheapest point of the sweep that gets the mean P* within X % (tradeoff_findings.cheapest)."""
    p, ref, c = d["points"], d["reference"], d["cheapest"]
    floor = c["floor"]
    rows = []
    for x, i in c["rows"]:
        note = " (not resolved: under twice the reference's error)" if x < 2 * floor else ""
        rows.append(f"<tr><td>{x} %{esc(note)}</td><td>N = {int(p['grains'][i])}</td><td>t* = {p['t_star'][i]:g} "
                    f"(transient {p['transient'][i]:g}, sample {p['sample'][i]:g})</td>"
                    f"<td>{fmt(p['cpu'][i])} CPU s</td>"
                    f"<td>{100 * p['err_mean_P'][i]:.2g} % (over {int(p['seeds'][i])} seeds; "
                    f"block error claims {100 * p['block_se'][i]:.2g} %)</td></tr>")
    if c["missed"] and c["best"] is not None:
        best, missed = c["best"], c["missed"]
        rows.insert(0, f"<tr><td>{', '.join(map(str, missed))} %</td><td colspan=4>no point of the sweep: the best is "
                       f"{100 * p['err_mean_P'][best]:.2g} % at {esc(knobs(p, best))}</td></tr>")
    head = ("<tr><th>mean P* within</th><th>grains</th><th>run length</th><th>cost of one run</th>"
            "<th>measured error</th></tr>")
    return (f"<p>Reference mean P* = {fmt(ref['mean_P'])} &plusmn; {fmt(ref['mean_P_error'])} "
            f"({floor:.2g} %): errors below about twice that are not resolved by this sweep.</p>"
            f"<table class=\"tradeoff-table\">{head}{''.join(rows)}</table>")


def _points_table(d):
    p = d["points"]
    cols = [("axis", None), ("grains", 0), ("t_star", None), ("transient", None), ("sample", None), ("tc", None),
            ("seeds", 0), ("cpu", None), ("collisions", None), ("mean_P", None), ("err_mean_P", 100),
            ("block_se", 100), ("ks", None), ("ks_shape", None), ("err_skewness", None), ("err_slope_low", None),
            ("err_slope_high", None), ("mft", None), ("err_mft", 100), ("crystal", None)]
    names = {"t_star": "t*", "cpu": "CPU s", "err_mean_P": "mean P* err %", "block_se": "block s.e. %",
             "ks": "KS", "ks_shape": "KS shape", "err_skewness": "skew err", "err_slope_low": "low slope err",
             "err_slope_high": "high slope err", "mft": "mean free time s", "err_mft": "mft err %",
             "mean_P": "mean P*", "crystal": "crystal fraction", "tc": "tc s"}
    body = []
    for i in range(len(p["axis"])):
        cells = []
        for c, scale in cols:
            v = p[c][i]
            if c == "axis":
                cells.append(v)
            elif scale == 0:
                cells.append(str(int(v)))
            else:
                cells.append(fmt(v * scale) if scale else fmt(v))
        body.append(cells)
    return table([names.get(c, c) for c, _ in cols], body, ' class="tradeoff-points"')


def _finite_size(run, fs):
    if not fs.get("available"):
        return f"<p>Run {run}: no point at the reference's length below its size: no finite-size comparison.</p>"
    ns, nl = int(fs["small_grains"]), int(fs["large_grains"])
    dm = fs["large_mean_P"] - fs["small_mean_P"]
    se = math.hypot(fs["small_mean_P_error"], fs["large_mean_P_error"])
    nsig = abs(dm) / se if se > 0 else NAN
    shape = fs["ks_shape"]
    floor = fs["ks_shape_between_seeds"]
    if math.isfinite(floor):
        shape_word = ("differs beyond the seed-to-seed noise" if shape > 2 * floor
                      else "is within the seed-to-seed noise")
        shape_txt = (f"KS distance of the standardised PDFs {shape:.3g} against {floor:.3g} between seeds "
                     f"at N = {ns}: the shape {shape_word}")
    else:
        shape_txt = f"KS distance of the standardised PDFs {shape:.3g} (one seed: no noise floor)"
    crys = ""
    if math.isfinite(fs.get("large_crystal", NAN)):
        crys = (f" Crystalline fraction {fs['small_crystal']:.3g} at N = {ns}, {fs['large_crystal']:.3g} at "
                f"N = {nl}.")
    return (f"<p><b>Finite size, run {run}</b> (N = {ns}, {int(fs['small_seeds'])} seeds, against N = {nl}, "
            f"{int(fs['large_seeds'])} seed, same t*, transient and sampling): mean P* {fmt(fs['small_mean_P'])} "
            f"&plusmn; {fmt(fs['small_mean_P_error'])} against {fmt(fs['large_mean_P'])} &plusmn; "
            f"{fmt(fs['large_mean_P_error'])} "
            f"(the larger by {100 * dm / fs['small_mean_P']:+.2g} %, {nsig:.1f} sigma). "
            f"The standard deviation of P* at N = {ns} is {fs['std_ratio']:.3g} times that at N = {nl} "
            f"(independent wall patches would give {fs['std_ratio_independent_patches']:.3g}, the ratio of the "
            f"sides): the width of a PDF of P* depends on the wall's area, so compare shapes. "
            f"Skewness {fmt(fs['small_skewness'])} "
            f"against {fmt(fs['large_skewness'])}; {esc(shape_txt)}.{crys}</p>")


def _ci(runs, profile):
    """What each ci run misses by, where the sweep has it as a point (tradeoff_findings.ci_index)."""
    out = []
    for run, d in runs.items():
        p, i = d["points"], d["ci"]
        if i is not None:
            out.append(f"<li>Run {run}: the ci run ({knobs(p, i)}) misses the mean P* of this sweep's reference "
                       f"by {100 * p['err_mean_P'][i]:.2g} %, the skewness by {fmt(p['err_skewness'][i])}, the PDF "
                       f"by a KS distance of {fmt(p['ks'][i])}, the spectral slopes by "
                       f"{fmt(p['err_slope_low'][i])} (low) and {fmt(p['err_slope_high'][i])} (high), "
                       f"the mean free time by {100 * p['err_mft'][i]:.2g} %.</li>")
        else:
            lo = d["with_low_slope"]
            out.append(f"<li>Run {run}: the ci run itself is not a point of the {esc(profile)} sweep; "
                       f"{lo} of {len(p['axis'])} points have a low-frequency slope at all "
                       f"(a window shorter than 1/0.5 Hz has no frequencies in the fit band).</li>")
    return "<ul>" + "".join(out) + "</ul>"


CI_TEXT = """<p><b>What the ci profile's reduced runs are good for.</b> They run every stage, every rule and
every figure in a couple of minutes, on the paper's solid fractions, gap, walls and collision laws, and they catch
any change of the bits (same seed, same result) and of the contract between stages. They are not results: their
runs are a few t* (B) or a few hundredths of a t* (E) long, mostly start-up transient (at phi 0.565 most of the
collisions of the first t* are spent relaxing the packing; at phi 0.6 the grains are still heating up), so the
mean P*, the PDF and the free times are those of the start-up, and their windows are too short for the
low-frequency slope (no frequency below 2 Hz in a window under 0.5 s) or for any STFT band. Numbers from them
should be read as smoke tests; the sweep below says by how much they differ from a larger, longer run.</p>"""


TRADEOFF_INTRO = ("<p>Each point of the sweep (<code>config/config.yaml: tradeoff</code>) turns one knob of the "
                  "{profile} profile's scene (size and run length as a grid; transient, stress sample interval, "
                  "tc one at a time) and runs with several seeds; its error is the root mean square over seeds of "
                  "its difference from the reference, the largest and longest run, so it is what one run of that "
                  "point can be expected to miss by. Cost: CPU seconds of one run, its packing (bash's "
                  "<code>time</code> around initialise) and its shear (shear's own clock, "
                  "<code>/parameters@cpu_seconds</code>); the Snakemake benchmark files' <code>cpu_time</code> is "
                  "kept beside it in tradeoff.h5, but it samples the process every 0.5 s, then every 30 s, and "
                  "misses the tail of each job.</p>")


@dataclass
class Tradeoff:
    profile: str
    runs: dict  # run -> tradeoff_findings.read's record with its "cheapest", "ci" and "with_low_slope"
    figures: list


def tradeoff_html(t):
    """The speed-against-accuracy section (tradeoff_findings.study)."""
    parts = ["<h2 id=\"tradeoff\">Speed against accuracy</h2>", TRADEOFF_INTRO.format(profile=esc(t.profile)),
             CI_TEXT, _ci(t.runs, t.profile)]
    for run, d in t.runs.items():
        parts.append(f"<h3>Run {run}: to get the mean P* within X %</h3>")
        parts.append(_mean_p_table(d))
        parts.append(_finite_size(run, d["finite_size"]))
        parts.append(f"<details><summary>Every point of run {run}</summary>{_points_table(d)}</details>")
    parts.append(figures(t.figures))
    return "\n".join(parts)


def tradeoff_page(t):
    """The section alone, as tradeoff.html."""
    return (f"<!DOCTYPE html><html lang=\"en\"><head><meta charset=\"utf-8\"><title>granular-shear: speed against "
            f"accuracy ({esc(t.profile)})</title><style>body{{font-family:sans-serif;max-width:1100px;margin:2em auto}}"
            f"table{{border-collapse:collapse;font-size:0.8em}}td,th{{border:1px solid #bbb;padding:2px 5px}}"
            f"img{{max-width:100%}}</style></head><body>{tradeoff_html(t)}</body></html>\n")


def contents_html(p):
    """The page's sections, linked in their order (a section the page leaves out is not listed)."""
    items = [("claims", "The paper's numbers beside ours"),
             ("calibration", "The calibration") if p.calibrated else None,
             ("fidelity", "Why our numbers differ") if p.fidelity else None,
             ("wl", "W_l-hat"), ("figures", "Figures"), ("costs", "Cost of each run"),
             ("tradeoff", "Speed against accuracy") if p.tradeoff else None,
             ("scenes", "Scene parameters"), ("provenance", "Provenance")]
    links = " | ".join(f'<a href="#{i}">{esc(text)}</a>' for i, text in filter(None, items))
    return f'<nav id="contents">Contents: {links}</nav>'


def verdicts_html(p):
    n = counts(p.claims)
    out = (f'<p id="verdicts"><b>The paper\'s {len(p.claims)} claims, judged.</b> As stated: {n["agrees"]} agree, '
           f"{n['differs']} differ, {n['inconclusive']} inconclusive (outside the tolerance but within 2 standard "
           f"errors), {n['seed-dependent']} seed-dependent (the seeds' verdicts differ: no verdict), "
           f"{n['qualitative']} qualitative, {n['n/a']} not measured.")
    if p.calibrated:
        rows = judged(p.calibrated.rows, p.calibrated.fitted)
        c = counts(rows)
        out += (f" Calibrated, {len(rows)} claims ({len(p.calibrated.fitted)} fitted, left out): {c['agrees']} agree, "
                f"{c['differs']} differ, {c['inconclusive']} inconclusive, {c['seed-dependent']} seed-dependent, "
                f"{c['qualitative']} qualitative, {c['n/a']} not measured.")
    return out + " A verdict stands only where every seed of the run gives it.</p>"


def render(p):
    h = p.head
    note = f"<p><b>{esc(h.profile)} profile</b>: {esc(h.description)}</p>" if h.description else ""
    cal = p.calibrated
    wl = wl_html(p.wl) + (f"<p>Calibrated:</p>{wl_html(p.wl_twin)}" if cal else "")
    return f"""<!DOCTYPE html>
<html lang="en"><head><meta charset="utf-8"><title>granular-shear report: {esc(h.profile)}</title>
<style>{CSS}</style></head><body>
<h1>Stress fluctuations in continuously sheared dense granular materials: reproduction ({esc(h.profile)} profile)</h1>
<p>Zamankhan et al., Phys. Rev. E 60, 7149 (1999), rerun by granular-shear.</p>
{phenomena_html(p.claims, cal) if cal else ""}
{why_html(h.why) if h.why else ""}
{verdicts_html(p)}
{note}
{contents_html(p)}
<h2>The paper's numbers beside ours</h2>
<p>Errors: block averages (10 blocks) for time series, standard errors over frames for structure, fit
errors for slopes. Verdict rules are in <code>workflow/claims.yaml</code>.</p>
{claims_pair_html(p.claims, cal) if cal else claims_html(p.claims)}
{calibration_html(cal) if cal else ""}
{fidelity_html(p.fidelity) if p.fidelity else ""}
<h2 id="wl">W_l-hat of the crystal region (run E)</h2>
{wl}
<h2 id="figures">Figures</h2>
{figures(p.figures, {"fig09": movie_html(p.movie)})}
<h2 id="costs">Cost of each run</h2>
{costs_html(p.costs)}
{tradeoff_html(p.tradeoff) if p.tradeoff else ""}
<h2 id="scenes">Scene parameters</h2>
{scenes_html(p.scenes)}
<h2 id="provenance">Provenance</h2>
<p>Generated {esc(h.generated)} on {esc(h.host)} by <code>workflow/scripts/report.py</code>.
Runs: {esc(' '.join(h.runs))}.</p>
{provenance_html(p.provenance)}
</body></html>
"""
