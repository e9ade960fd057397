"""What the scan found (scan.json, scan.py), for the pages: per claim, where along the solid fraction
it holds and the run's mean P* there beside the paper's."""

import json
import math

from . import claims
from .formatting import fmt

CAPTIONS = {
    "scan_map": "each claim along the scan (results/<profile>/scan.csv): its verdict across the seeds at each "
                "point of its run's grid, from below the calibrated solid fraction (open diamond) up to the stated "
                "one (triangle); a map of the model, not a verdict.",
    "states": "the state c(z) shows at each point of the scan (fluid; a crystal at one wall, at both, across the "
              "gap), each point's mean P* over the seeds in its cell.",
}
PAPER_PSTAR = {c["run"]: c["paper"] for c in claims.all_claims() if c["measure"] == "mean_pstar"}


def read(path):
    with open(path) as f:
        return json.load(f)


def _where(holds):
    if not holds:
        return None
    return ", ".join(f"{lo:g}" if lo == hi else f"{lo:g} to {hi:g}" for lo, hi in holds)


def lines(windows):
    """One record a claim: its words, run, where it holds (None: nowhere on the grid), the least and
    greatest mean P* of its run at the points where it holds, the paper's P* of that run (None where
    it states none), and the stated and calibrated phi."""
    out = []
    for cid, w in windows.items():
        inside = [p for p in w["P_star"] if any(lo - 1e-9 <= float(p) <= hi + 1e-9 for lo, hi in w["holds"])]
        values = [w["P_star"][p] for p in inside if w["P_star"][p] is not None and math.isfinite(w["P_star"][p])]
        out.append({"claim": cid, "short": w["short"], "run": w["run"], "where": _where(w["holds"]),
                    "P_star": (min(values), max(values)) if values else None,
                    "paper_P_star": PAPER_PSTAR.get(w["run"]), "stated": w["stated"], "calibrated": w["calibrated"],
                    "kind": w["kind"]})
    return out


def opening(windows):
    """What the report's opening shows: a line for each claim that holds somewhere on the grid, then
    the claims that hold nowhere and those judged on the figures, by name."""
    rows = lines(windows)
    name = [f"{r['short']} ({r['run']})" for r in rows]
    return {"holds": [sentence(r) for r in rows if r["where"] and r["kind"] != "qualitative"],
            "nowhere": [n for n, r in zip(name, rows) if not r["where"] and r["kind"] != "qualitative"],
            "qualitative": [n for n, r in zip(name, rows) if r["kind"] == "qualitative"]}


def sentence(r):
    """The line for a claim that holds somewhere on the grid."""
    paper = f"the paper's {fmt(r['paper_P_star'])}" if r["paper_P_star"] is not None else "the paper gives none"
    lo, hi = r["P_star"] if r["P_star"] else (None, None)
    pstar = fmt(lo) if lo == hi else f"{fmt(lo)} to {fmt(hi)}"
    return f"{r['short']} ({r['run']}): holds at phi {r['where']}; mean P* there {pstar} ({paper})."
