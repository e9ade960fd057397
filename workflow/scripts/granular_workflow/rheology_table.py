"""rheology.csv: its columns, a row from a run or a study point, writing and reading it."""

import csv
import json
import os

from . import gap_profile, stage_files

COLUMNS = ("run", "phi", "seed", "mu", "I", "phi_bulk", "kind", "source", "law", "I_nominal", "P_star",
           "bulk_shear_rate", "slip_bottom", "slip_top", "point")


def law(sc):
    """The collision law in a few words: 'smooth, e 0.93', 'rough mu 0.5, e 0.84', 'smooth, e(Vn)'."""
    c = sc.get("collision", {})
    e = "e(Vn)" if c.get("V0") else f"e {c.get('restitution', 1.0):g}"
    mu = c.get("friction", 0.0) or 0.0
    return f"rough mu {mu:g}, {e}" if mu else f"smooth, {e}"


def run_row(path, source):
    with stage_files.open_h5(path) as f:
        sc = stage_files.scene(f)
        prof = gap_profile.profile(f)
        r = gap_profile.couette_rheology(f, prof)
        slip = gap_profile.wall_slip(prof, sc, stage_files.diameter(f))
    return {"run": sc["name"], "phi": sc["grains"]["solid_fraction"], "seed": sc.get("seed", 1), **r,
            "kind": "couette", "source": source, "law": law(sc), "slip_bottom": slip[0], "slip_top": slip[1],
            "point": ""}


def summary_row(path):
    """A study point: its folder names it and its study (results/<profile>/<study>/<point>/summary.json)."""
    with open(path) as f:
        s = json.load(f)
    point = os.path.basename(os.path.dirname(path))
    study = os.path.basename(os.path.dirname(os.path.dirname(path)))
    family = point.split("-", 1)[0]
    run = point.split("-")[1] if family != "theory" else "theory"
    slip = s.get("wall_slip") or {}
    return {"run": run, "phi": s["solid_fraction"], "seed": s["seed"], **(s.get("rheology") or {}),
            "kind": s["kind"], "source": study if study.startswith(family) else f"{study} {family}",
            "law": law({"collision": s["collision"]}),
            "slip_bottom": slip.get("bottom"), "slip_top": slip.get("top"), "point": point}


def write(rows, path):
    """The rows as CSV, through a temporary file (no partial file is left)."""
    tmp = f"{path}.tmp-{os.getpid()}"
    with open(tmp, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=COLUMNS, extrasaction="ignore")
        w.writeheader()
        for r in rows:
            w.writerow({k: _cell(r.get(k)) for k in COLUMNS})
    os.replace(tmp, path)


def _cell(v):
    if v is None:
        return ""
    if isinstance(v, float):
        return f"{v:.6g}"
    return v


def read(path):
    """rheology.csv's rows, numbers as floats (NaN where empty)."""
    with open(path) as f:
        rows = list(csv.DictReader(f))
    for r in rows:
        for k in ("phi", "mu", "I", "phi_bulk", "I_nominal", "P_star", "bulk_shear_rate", "slip_bottom", "slip_top"):
            r[k] = float(r[k]) if r[k] not in ("", "nan") else float("nan")
    return rows
