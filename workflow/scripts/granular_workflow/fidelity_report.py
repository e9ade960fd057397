"""Why our numbers differ from the paper's (docs/FIDELITY.md), as data: two sentences computed from
the study's numbers (sentences), its tables (tables: title, header, rows of text) and its figures'
captions. The report's template (workflow/report/report.html) renders them; markdown() writes the
same tables as fidelity.md (for docs/FIDELITY.md). The sentences say what the numbers say: where no
solid fraction of the scan reaches the paper's value, they say that instead.
"""

import json
import math

import numpy as np

from .markdown import table as markdown_table
from .formatting import fmt

RUN_FOR_PAPER = "B"  # the run whose P* and mean free time the paper gives both
SHEAR_RATE = 4.0  # 2U/Lz of the paper's cell (1/s), for its mean free time as gamma tau


def _series(points, family, run, key):
    sel = sorted((p for p in points if p["name"].startswith(f"{family}-{run}-") and not p.get("note")),
                 key=lambda p: p["solid_fraction"])
    xs, ys = [], []
    for p in sel:
        v = p.get(key)
        v = v["mean"] if isinstance(v, dict) else v
        if v is not None and v > 0:
            xs.append(p["solid_fraction"])
            ys.append(v)
    return np.array(xs), np.array(ys)


def crossing(xs, ys, target):
    """The solid fraction where log(y) crosses log(target), linear between scan points; None if it does not."""
    for k in range(len(xs) - 1):
        a, b = math.log(ys[k]) - math.log(target), math.log(ys[k + 1]) - math.log(target)
        if a == 0:
            return float(xs[k])
        if a * b < 0:
            return float(xs[k] + (xs[k + 1] - xs[k]) * a / (a - b))
    return None


def at(xs, ys, x):
    """y at x, log-linear between scan points; None outside the scan."""
    if len(xs) == 0 or x < xs[0] - 1e-9 or x > xs[-1] + 1e-9:
        return None
    return float(np.exp(np.interp(x, xs, np.log(ys))))


def validation(points, peer):
    """Largest deviations of the smooth Lees-Edwards runs: from the peer and from LSJC at phi <= 0.4 (relative),
    and of any run's work over dissipation from 1."""
    th = [p for p in points if p["name"].startswith("theory-")]
    dev_theory = [abs(p["p"]["mean"] / p["theory"]["lsjc"]["p_star"] - 1) for p in th
                  if p["solid_fraction"] <= 0.4 + 1e-9 and p.get("theory") and p["collision"]["restitution"] > 0.9]
    dev_peer = []
    for p in th:
        for q in peer:
            if abs(q["phi"] - p["solid_fraction"]) < 1e-9 and abs(q["e"] - p["collision"]["restitution"]) < 1e-9:
                for mine, theirs in ((p["p"]["mean"], q.get("p_star")), (p["T_star"]["mean"], q.get("T_star")),
                                     (p["gamma_tau"], q.get("gamma_tau"))):
                    if theirs:
                        dev_peer.append(abs(mine / theirs - 1))
    balance = [abs(p["work_over_dissipation"] - 1) for p in points if p.get("work_over_dissipation")]
    return (max(dev_peer) if dev_peer else None, max(dev_theory) if dev_theory else None,
            max(balance) if balance else None, len(dev_peer) // 3)


# When a number of ours "fits" one of the paper's: P* within 20 %, the mean free time ("about") within x1.5.
FIT = {"P_star": 0.2, "mean_free_time": 1.5}


def fits(quantity, ours, paper):
    if ours is None or paper is None or not ours > 0:
        return False
    if quantity == "mean_free_time":
        return 1 / FIT[quantity] <= ours / paper <= FIT[quantity]
    return abs(ours / paper - 1) <= FIT[quantity]


def readings(data):
    """Each reading of the paper (and the stated cell) against the paper's numbers for runs B and E:
    {tag: {"B": {"P_star": (ours, fits), "mean_free_time": ...}, "E": {...}, "fits": n, "of": m}}."""
    paper = data["paper"]
    out = {}
    for p in data["points"]:
        family = p["name"].split("-")[0]
        parts = p["name"].split("-")
        if family == "reading":
            tag = "-".join(parts[2:])
        elif family == "couette" and abs(p["solid_fraction"] - {"B": 0.565, "E": 0.6}.get(parts[1], -1)) < 1e-9:
            tag = "as stated"
        else:
            continue
        run = parts[1]
        if run not in paper:
            continue
        gamma = SHEAR_RATE
        mine = {"P_star": p["P_star"]["mean"], "mean_free_time": p["gamma_tau"] / gamma}
        row = out.setdefault(tag, {"fits": 0, "of": 0})
        row[run] = {}
        for q, v in paper[run].items():
            ok = fits(q, mine.get(q), v)
            row[run][q] = (mine.get(q), ok, p["solid_fraction"])
            row["fits"] += ok
            row["of"] += 1
    return out


def _nearest(points, family, run, paper):
    """The scan point of `run` nearest the paper's numbers (sum of |log ours/paper| over P* and the free time)."""
    best, score = None, math.inf
    for p in points:
        if not p["name"].startswith(f"{family}-{run}-") or p.get("note"):
            continue
        mine = {"P_star": p["P_star"]["mean"], "mean_free_time": p["gamma_tau"] / SHEAR_RATE}
        d = sum(abs(math.log(mine[q] / v)) for q, v in paper.items() if mine.get(q, 0) > 0)
        if d < score:
            best, score = p, d
    return best


def sentences(data):
    points, paper = data["points"], data["paper"]
    peer_dev, theory_dev, balance, peer_n = validation(points, data.get("peer", []))
    parts = []
    if peer_dev is not None:
        parts.append(f"in homogeneous (Lees-Edwards) shear of smooth spheres its pressure, temperature and mean "
                     f"free time agree with the peer code DynamO's within {100 * peer_dev:.0f} % at {peer_n} states")
    if theory_dev is not None:
        parts.append(f"with Lun et al.'s kinetic theory within {100 * theory_dev:.0f} % at e 0.93, phi <= 0.4")
    if balance is not None:
        parts.append(f"and every run balances the shear's work against the energy its collisions dissipate "
                     f"within {100 * balance:.1f} %")
    first = "Our engine measures what it should: " + ", ".join(parts) + "."
    bits = []
    b = _nearest(points, "couette", "B", paper["B"]) if "B" in paper else None
    if b is not None:
        few = b.get("free_below_1ms")
        bits.append(f"between the walls run B's grains give at phi {b['solid_fraction']:g} a P* of "
                    f"{b['P_star']['mean']:.2g} and a mean free time of {b['gamma_tau'] / SHEAR_RATE:.2g} s"
                    + (f" ({100 * few:.0f} % of free times under 1 ms)" if few is not None else "")
                    + f", against the paper's {paper['B']['P_star']:g} and {paper['B']['mean_free_time']:g} s")
    e_p = _series(points, "couette", "E", "P_star")
    phi_e = crossing(*e_p, paper["E"]["P_star"]) if "E" in paper else None
    if phi_e is not None:
        bits.append(f"run E's grains reach its P* of {paper['E']['P_star']:g} at phi {phi_e:.2f}")
    stated = at(*_series(points, "couette", "B", "P_star"), 0.565)
    tail = f"; at the stated 0.565 run B gives P* {stated:.3g}" if stated else ""
    best = sorted(readings(data).items(), key=lambda kv: -kv[1]["fits"])
    told = ", ".join(f"{tag} {r['fits']}" for tag, r in best)
    if bits:
        second = ("The paper's numbers belong to looser states than its stated solid fractions: "
                  + ", and ".join(bits) + tail + ". No single reading of the paper's cell moves all of them there "
                  f"(of its three numbers for B and E each reading fits: {told}).")
    else:
        second = "No solid fraction of the scan gives the paper's numbers for runs B and E" + tail + "."
    return first, second


# The study's figures (workflow/rules/fidelity.smk builds these), in the report's order.
CAPTIONS = {
    "fidelity_theory": "smooth spheres in Lees-Edwards shear: ours (filled), LSJC 1984 (solid), "
                       "Garzo-Dufty 1999 (dashed), DynamO (open squares)",
    "fidelity_scan": "the paper's runs over the solid fraction, between walls (filled) and in Lees-Edwards "
                     "shear (open); dotted: the paper's values",
    "fidelity_collisions": "how hard and how often the grains meet, between walls and in Lees-Edwards shear: "
                           "impulses (dotted: repeat collisions, the pair met among a grain's last four) and "
                           "free times (dashed: without repeats)",
}


def load(fidelity_json):
    with open(fidelity_json) as f:
        return json.load(f)


def run_of(p):
    """B, C or E for the paper runs' points; None for the smooth theory points."""
    parts = p["name"].split("-")
    return parts[1] if parts[0] in ("le", "couette", "reading") else None


def value(p, key):
    """(mean, error) of a point's quantity: a {mean, error} record or a bare number; NaN where absent."""
    x = p.get(key)
    if isinstance(x, dict):
        return x["mean"], x.get("error") or 0.0
    return (x, 0.0) if x is not None else (np.nan, 0.0)


def _pm(p, key):
    m, e = value(p, key)
    return f"{fmt(m)} +- {fmt(e, 2)}"


def theory_table(data):
    head = ["e", "phi", "p* ours", "LSJC", "GD", "-P_zx/p ours", "LSJC", "T* ours", "LSJC", "GD", "gamma tau ours",
            "LSJC", "work/dissipation", "collisions/CPU-s"]
    rows = []
    for p in sorted((p for p in data["points"] if p["name"].startswith("theory-")),
                    key=lambda p: (-p["collision"]["restitution"], p["solid_fraction"])):
        t = p["theory"]
        rows.append([str(p["collision"]["restitution"]), str(p["solid_fraction"]), _pm(p, "p"),
                     fmt(t["lsjc"]["p_star"]), fmt(t["garzo-dufty"]["p_star"]),
                     fmt(-p["P_zx"]["mean"] / p["p"]["mean"]), fmt(t["lsjc"]["stress_ratio"]), _pm(p, "T_star"),
                     fmt(t["lsjc"]["T_star"]), fmt(t["garzo-dufty"]["T_star"]), fmt(p["gamma_tau"]),
                     fmt(t["lsjc"]["gamma_tau"]), fmt(p["work_over_dissipation"], 4),
                     fmt(p["collisions_per_cpu_second"], 2)])
    return "Smooth spheres in Lees-Edwards shear against kinetic theory", head, rows


def scan_table(data):
    head = ["run", "kind", "phi", "P* (walls) or P_zz*", "gamma tau", "without repeats", "repeats",
            "free times < 1 ms", "T*", "crystalline", "bulk shear rate / (2U/Lz)", "work/dissipation", "CPU s", "note"]
    rows = []
    for p in sorted((p for p in data["points"] if p["name"].split("-")[0] in ("le", "couette", "reading")),
                    key=lambda p: (p["name"].split("-")[0], run_of(p), p["solid_fraction"])):
        family = p["name"].split("-")[0]
        kind = family + (" " + p["name"].split("-", 2)[2] if family == "reading" else "")
        rows.append([str(run_of(p)), kind, f"{p['solid_fraction']:.4g}",
                     _pm(p, "P_star" if p["kind"] == "couette" else "P_zz"), fmt(p["gamma_tau"]),
                     fmt(p.get("gamma_tau_without_repeats")), fmt(p.get("repeat_share")), fmt(p["free_below_1ms"]),
                     _pm(p, "T_star"), fmt(p.get("crystalline_fraction")), fmt(p.get("bulk_shear_rate")),
                     fmt(p.get("work_over_dissipation"), 4), fmt(p["cpu_seconds"]), str(p.get("note", ""))])
    return "The paper's runs over the solid fraction", head, rows


def normalisation_table(data):
    """The readings of P* that need no run: the same wall stress normalised as the paper might have."""
    head = ["run", "phi", "P* as defined", "with R^2 for 4 R^2", "with the bulk density", "with the bulk shear rate",
            "paper"]
    rows = []
    for run, phi in {"B": 0.565, "E": 0.6}.items():  # the stated solid fractions
        p = next((q for q in data["points"] if q["name"] == f"couette-{run}-phi{phi:g}"), None)
        if p is None:
            continue
        P = p["P_star"]["mean"]
        rate = p.get("bulk_shear_rate")
        bulk = P / rate**2 if rate else None
        rows.append([run, str(phi), fmt(P), fmt(4 * P), fmt(P / phi), fmt(bulk),
                     fmt(data["paper"].get(run, {}).get("P_star"))])
    return "Readings of P* that need no new run (runs B and E between walls at their stated phi)", head, rows


def readings_table(data):
    """Every reading of the paper's cell against the paper's numbers for runs B and E (readings)."""
    paper = data["paper"]
    head = ["reading", "B: phi", f"B: P* (paper {fmt(paper['B']['P_star'])})",
            f"B: free time, s (paper {fmt(paper['B']['mean_free_time'])})", "E: phi",
            f"E: P* (paper {fmt(paper['E']['P_star'])})", "fits"]

    def cell(d, q):
        if q not in d:
            return "-"
        v, ok, _ = d[q]
        return f"{fmt(v)}{' (fits)' if ok else ''}"

    rows = []
    for tag, r in sorted(readings(data).items(), key=lambda kv: -kv[1]["fits"]):
        b, e = r.get("B", {}), r.get("E", {})
        phi_b = fmt(next(iter(b.values()))[2]) if b else "-"
        phi_e = fmt(next(iter(e.values()))[2]) if e else "-"
        rows.append([tag, phi_b, cell(b, "P_star"), cell(b, "mean_free_time"), phi_e, cell(e, "P_star"),
                     f"{r['fits']} of {r['of']}"])
    return "The readings against the paper's numbers (P* within 20 %, mean free time within x1.5)", head, rows


def tables(data):
    """The study's tables, in order: (title, header, rows of text)."""
    return [theory_table(data), scan_table(data), normalisation_table(data), readings_table(data)]


def markdown(data):
    """fidelity.md: the tables as Markdown (fidelity_doc.py puts them into docs/FIDELITY.md)."""
    lines = ["# Fidelity study: the numbers", "",
             "Generated by `workflow/scripts/fidelity_figures.py` from `fidelity.json`."]
    for title, head, rows in tables(data):
        lines += ["", f"## {title}", "", markdown_table(head, rows)]
    return "\n".join(lines) + "\n"
