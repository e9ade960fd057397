#!/usr/bin/env python3
"""Collect the speed-against-accuracy sweep into tradeoff.h5 (issue 6).

    tradeoff_collect.py --manifest results/<profile>/tradeoff/manifest.json --out results/<profile>/tradeoff.h5

For every point of every swept run and for each of its seeds: the cost (CPU s
of shear and of its packing from the Snakemake benchmark files, collisions
from run.h5) and the measured quantities (mean P* and its block-averaged
standard error, skewness, the P* samples for Kolmogorov-Smirnov distances,
the two spectral slopes of the spectra stage, the mean free time, the crystal
fraction). Then each point against the reference (the first point):

    error of X  = root mean square over seeds of (X_seed - X_ref)   (relative for P* and the free time)
    bias, spread = mean and standard deviation over seeds of the same differences

so the error is what one run of that point can be expected to miss by, and
the spread is measured from seeds, not guessed. Layout: docs/FORMAT.md.
"""

import argparse
import csv
import json
import math
import os
import sys

import h5py
import numpy as np
from scipy import stats

from granular_workflow import stage_files

NAN = float("nan")


def fail(msg):
    print(f"tradeoff_collect: {msg}", file=sys.stderr)
    sys.exit(2)


def benchmark_cpu(path):
    """CPU seconds (user + system) of a Snakemake benchmark file, its last row."""
    with open(path) as f:
        rows = list(csv.DictReader(f, delimiter="\t"))
    if not rows:
        fail(f"{path}: empty benchmark file")
    v = rows[-1].get("cpu_time", "")
    try:
        return float(v)
    except ValueError:
        return NAN


def stage_cpu(path):
    """User + system CPU s of a stage, as bash's `time` wrote it ("%U %S")."""
    try:
        u, s = open(path).read().split()[-2:]
        return float(u) + float(s)
    except (OSError, ValueError):
        fail(f"{path}: expected 'user system' CPU seconds")


def one_seed(files):
    """Everything one seed of a point measures."""
    with stage_files.open_h5(files["run"]) as run, stage_files.open_h5(files["spectra"]) as sp:
        pdf = stage_files.attrs(sp["/pdf"])
        t, p = stage_files.stress(run, pdf.get("wall", "top"))
        lo, hi = pdf["window_t_star"]
        x = p[(t >= lo) & (t <= hi)]
        fit = stage_files.attrs(sp["/fit"])
        col = stage_files.collisions(run)
        mft = stage_files.mean_free_time(run)
        cpu_loop = float(stage_files.parameters(run).get("cpu_seconds", NAN))
        grains = int(stage_files.scene(run)["grains"]["count"])
    crystal = NAN
    if "order" in files:
        with stage_files.open_h5(files["order"]) as o:
            c = o["/order/frames/crystalline_fraction"][()]
            c = c[np.isfinite(c)]
            crystal = float(c.mean()) if len(c) else NAN
    return {
        "seed": files["seed"],
        "grains": grains,
        # shear's own clock (every CPU second, resumes included); the
        # benchmark file's cpu_time is sampled and misses up to 30 s.
        "cpu_shear": max(cpu_loop, benchmark_cpu(files["shear_benchmark"])),
        "cpu_shear_benchmark": benchmark_cpu(files["shear_benchmark"]),
        "cpu_init": stage_cpu(files["init_cpu"]),
        "cpu_init_benchmark": benchmark_cpu(files["init_benchmark"]),
        "collisions": float(col["total"]),
        "samples": x,
        "mean_P": float(x.mean()),
        "std_P": float(x.std()),
        "block_se": stage_files.block_error(x),
        "skewness": stage_files.skewness(x),
        "slope_low": float(fit.get("low_slope", NAN)),
        "slope_high": float(fit.get("high_slope", NAN)),
        "mft": mft,
        "crystal": crystal,
    }


def standardised(x):
    s = x.std()
    return (x - x.mean()) / s if s > 0 else x - x.mean()


def ks(a, b):
    return float(stats.ks_2samp(a, b).statistic) if len(a) and len(b) else NAN


def differences(seeds, ref, key, relative):
    r = ref[key]
    d = np.array([s[key] - r for s in seeds], dtype=float)
    if relative:
        d = d / abs(r) if r != 0 else d * NAN
    return d


def summary(d):
    """(rms, bias, spread) of per-seed differences; NaN where nothing was measured."""
    d = d[np.isfinite(d)]
    if not len(d):
        return NAN, NAN, NAN
    spread = float(d.std(ddof=1)) if len(d) > 1 else NAN
    return float(np.sqrt(np.mean(d**2))), float(d.mean()), spread


QUANTITIES = [  # name, key, relative, what
    ("mean_P", "mean_P", True, "relative error of the mean P*"),
    ("skewness", "skewness", False, "error of the PDF skewness"),
    ("slope_low", "slope_low", False, "error of the low-frequency slope"),
    ("slope_high", "slope_high", False, "error of the high-frequency slope"),
    ("mft", "mft", True, "relative error of the mean free time"),
    ("crystal", "crystal", False, "error of the crystalline fraction"),
]


def pooled(seeds, key):
    v = np.array([s[key] for s in seeds], dtype=float)
    v = v[np.isfinite(v)]
    return float(v.mean()) if len(v) else NAN


def reference_values(seeds):
    ref = {k: pooled(seeds, k) for _, k, _, _ in QUANTITIES}
    ref["std_P"] = pooled(seeds, "std_P")
    ref["samples"] = np.concatenate([s["samples"] for s in seeds])
    ref["standardised"] = np.concatenate([standardised(s["samples"]) for s in seeds])
    # The reference's own uncertainty: seeds when there are several, else its block error.
    m = np.array([s["mean_P"] for s in seeds])
    ref["mean_P_error"] = (float(m.std(ddof=1) / math.sqrt(len(m))) if len(m) > 1
                           else seeds[0]["block_se"])
    return ref


def write(out, sweeps):
    tmp = out + ".tmp"
    with h5py.File(tmp, "w") as f:
        f.attrs["description"] = ("Speed against accuracy (issue 6): cost and error of each point of the sweep "
                                  "against its reference (the first point); see docs/FORMAT.md")
        for run, (points, ref, rows, fs) in sweeps.items():
            g = f.create_group(run)
            pg = g.create_group("points")
            for k in points[0]:
                v = [p[k] for p in points]
                if isinstance(v[0], str):
                    pg.create_dataset(k, data=np.array(v, dtype=h5py.string_dtype()))
                else:
                    pg.create_dataset(k, data=np.array(v, dtype=float))
            sg = g.create_group("seeds")
            for k in rows[0]:
                sg.create_dataset(k, data=np.array([r[k] for r in rows], dtype=float))
            rg = g.create_group("reference")
            for k, v in ref.items():
                if not isinstance(v, np.ndarray):
                    rg.attrs[k] = v
            rg.create_dataset("P_star", data=ref["samples"])
            fg = g.create_group("finite_size")
            for k, v in fs.items():
                fg.attrs[k] = v
    os.replace(tmp, out)


def finite_size(points, per_point, ref_seeds):
    """The largest size against the paper's (or the next largest) at the same t*, transient and sample."""
    ref = points[0]
    same = [i for i, p in enumerate(points) if i > 0 and p["axis"] == "grid" and p["t_star"] == ref["t_star"]
            and p["transient"] == ref["transient"] and p["sample"] == ref["sample"] and p["size"] < ref["size"]]
    if not same:
        return {"available": 0}
    # The paper's cross-section when the sweep has it, else the largest below the reference.
    sizes = sorted({points[i]["size"] for i in same})
    size = 1.0 if 1.0 in sizes else sizes[-1]
    i = [j for j in same if points[j]["size"] == size][0]
    small = per_point[i]
    big = ref_seeds

    def mean_err(seeds, key):
        v = np.array([s[key] for s in seeds], dtype=float)
        v = v[np.isfinite(v)]
        if not len(v):
            return NAN, NAN
        e = float(v.std(ddof=1) / math.sqrt(len(v))) if len(v) > 1 else NAN
        return float(v.mean()), e

    out = {"available": 1, "small_size": size, "large_size": ref["size"],
           "small_grains": small[0]["grains"], "large_grains": big[0]["grains"], "small_seeds": len(small),
           "large_seeds": len(big)}
    for key in ("mean_P", "std_P", "skewness", "crystal", "mft"):
        for tag, seeds in (("small", small), ("large", big)):
            m, e = mean_err(seeds, key)
            out[f"{tag}_{key}"], out[f"{tag}_{key}_error"] = m, e
    # Block errors stand in where one seed gives no spread.
    if not np.isfinite(out["large_mean_P_error"]):
        out["large_mean_P_error"] = big[0]["block_se"]
    if not np.isfinite(out["small_mean_P_error"]):
        out["small_mean_P_error"] = small[0]["block_se"]
    a = np.concatenate([standardised(s["samples"]) for s in small])
    b = np.concatenate([standardised(s["samples"]) for s in big])
    out["ks_shape"] = ks(a, b)
    # The noise floor of that distance: the same statistic between seeds of the small size.
    floor = [ks(standardised(small[j]["samples"]), standardised(small[k]["samples"]))
             for j in range(len(small)) for k in range(j + 1, len(small))]
    out["ks_shape_between_seeds"] = float(np.mean(floor)) if floor else NAN
    # Fluctuations of a wall average fall as 1/sqrt(area) when patches are independent.
    out["std_ratio"] = out["small_std_P"] / out["large_std_P"]
    out["std_ratio_independent_patches"] = ref["size"] / size
    return out


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--manifest", required=True)
    ap.add_argument("--out", required=True)
    a = ap.parse_args()
    try:
        manifest = json.load(open(a.manifest))
    except (OSError, json.JSONDecodeError) as e:
        fail(f"{a.manifest}: {e}")
    sweeps = {}
    for run, entries in manifest.items():
        if not entries or entries[0]["axis"] != "reference":
            fail(f"{a.manifest}: /{run}: expected the reference as the first point")
        per_point = [[one_seed(files) for files in e["files"]] for e in entries]
        ref = reference_values(per_point[0])
        points, rows = [], []
        for k, (e, seeds) in enumerate(zip(entries, per_point)):
            p = {"axis": e["axis"], "size": e["size"], "t_star": e["t_star"], "transient": e["transient"],
                 "sample": e["sample"], "tc": NAN if e["tc"] is None else e["tc"],
                 "grains": float(seeds[0]["grains"]), "seeds": float(len(seeds)),
                 "is_reference": float(k == 0)}
            # Cost of one run of this point: its packing and its shear.
            p["cpu"] = float(np.mean([s["cpu_init"] + s["cpu_shear"] for s in seeds]))
            p["cpu_shear"] = float(np.mean([s["cpu_shear"] for s in seeds]))
            p["collisions"] = float(np.mean([s["collisions"] for s in seeds]))
            p["mean_P"] = pooled(seeds, "mean_P")
            p["block_se"] = float(np.mean([s["block_se"] / abs(s["mean_P"]) for s in seeds]))
            for name, key, rel, _ in QUANTITIES:
                p[f"err_{name}"], p[f"bias_{name}"], p[f"spread_{name}"] = summary(differences(seeds, ref, key, rel))
            p["ks"] = float(np.mean([ks(s["samples"], ref["samples"]) for s in seeds]))
            p["ks_shape"] = float(np.mean([ks(standardised(s["samples"]), ref["standardised"]) for s in seeds]))
            p["mft"] = pooled(seeds, "mft")
            p["crystal"] = pooled(seeds, "crystal")
            points.append(p)
            for s in seeds:
                rows.append({"point": float(k), **{kk: vv for kk, vv in s.items() if kk != "samples"}})
        fs = finite_size(points, per_point, per_point[0])
        sweeps[run] = (points, ref, rows, fs)
        print(f"tradeoff {run}: {len(points)} points, {len(rows)} runs; reference mean P* {ref['mean_P']:.4g}",
              file=sys.stderr)
    write(a.out, sweeps)


if __name__ == "__main__":
    main()
