#!/usr/bin/env python3
"""The flow across the gap of one run, every seed: results/<profile>/<run>/profiles.h5 (docs/FORMAT.md).

    profiles.py --runs RUN.h5 ... [--orders ORDER.h5 ...] --out PROFILES.h5

Over each seed's steady window (gap_profile.steady_start: the spectra window's
start): by slab of z, the streaming velocity u_x / U, the solid fraction, the
granular temperature about u_x(z) in (sigma gamma)^2, the shear rate du_x/dz
over 2U/Lz and, where order.h5 is given, the crystalline fraction; each seed's
values, their mean and their spread (the standard deviation over seeds, 0 for
one). Attributes: the window, the wall slip of each seed, and the grains
phi(z) holds against the run's count.
"""

import argparse
import os
import sys
import warnings

import h5py
import numpy as np

from granular_workflow import gap_profile, stage_files

QUANTITIES = ("u_x", "phi", "T", "shear_rate", "c")


def one_seed(run_path, order_path):
    with stage_files.open_h5(run_path) as f:
        sc = stage_files.scene(f)
        prof = gap_profile.profile(f)
        sigma = stage_files.diameter(f)
        U = sc["geometry"]["walls"]["speed"]
        gamma = stage_files.shear_rate(sc)
        values = {
            "u_x": prof["u"][0] / U,
            "phi": prof["phi"],
            "T": prof["T"] / (sigma * gamma) ** 2,
            "shear_rate": gap_profile.shear_rate(prof, sc),
        }
        if order_path:
            with stage_files.open_h5(order_path) as o:
                c = gap_profile.crystal(f, o, prof["edges"], prof["window"][0])
            values["c"] = c if c is not None else np.full(len(prof["z"]), np.nan)
        rate, phi_bulk = gap_profile.bulk(prof, sc)
        return {
            "scene": sc, "prof": prof, "values": values, "sigma": sigma,
            "slip": gap_profile.wall_slip(prof, sc, sigma),
            "grains": gap_profile.grains_in(prof, sc), "count": sc["grains"]["count"],
            "bulk_shear_rate": rate, "phi_bulk": phi_bulk,
        }


def write(out, seeds):
    first = seeds[0]
    sc = first["scene"]
    tmp = f"{out}.tmp-{os.getpid()}"
    with h5py.File(tmp, "w") as h:
        h["z"] = first["prof"]["z"]
        h["z"].attrs["unit"] = "box units (the scene's lengths)"
        h["edges"] = first["prof"]["edges"]
        h["seed"] = np.array([s["scene"].get("seed", 1) for s in seeds])
        units = {"u_x": "U", "phi": "1", "T": "(sigma gamma)^2", "shear_rate": "2U/Lz", "c": "1"}
        for q in QUANTITIES:
            if q not in first["values"]:
                continue
            v = np.array([s["values"][q] for s in seeds])
            h[f"seeds/{q}"] = v
            with warnings.catch_warnings():  # a slab no seed's grain visited stays NaN
                warnings.simplefilter("ignore", RuntimeWarning)
                h[f"mean/{q}"] = np.nanmean(v, axis=0)
                h[f"spread/{q}"] = np.nanstd(v, axis=0)
            for g in ("seeds", "mean", "spread"):
                h[f"{g}/{q}"].attrs["unit"] = units[q]
        a = h.attrs
        a["run"] = sc["name"]
        a["Lz"] = sc["geometry"]["box"][2]
        a["sigma"] = first["sigma"]
        a["window_start"] = np.array([s["prof"]["window"][0] for s in seeds])
        a["window_end"] = np.array([s["prof"]["window"][1] for s in seeds])
        a["samples"] = np.array([s["prof"]["samples"] for s in seeds])
        a["slip_bottom"] = np.array([s["slip"][0] for s in seeds])
        a["slip_top"] = np.array([s["slip"][1] for s in seeds])
        a["grains_in_phi"] = np.array([s["grains"] for s in seeds])
        a["grains"] = first["count"]
        a["bulk_shear_rate"] = np.array([s["bulk_shear_rate"] for s in seeds])
        a["phi_bulk"] = np.array([s["phi_bulk"] for s in seeds])
    os.replace(tmp, out)


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--runs", nargs="+", required=True)
    ap.add_argument("--orders", nargs="*", default=[])
    ap.add_argument("--out", required=True)
    a = ap.parse_args(argv)
    if a.orders and len(a.orders) != len(a.runs):
        sys.exit(f"profiles.py: --orders: {len(a.orders)} files for {len(a.runs)} runs; expected one a run")
    orders = a.orders or [None] * len(a.runs)
    write(a.out, [one_seed(r, o) for r, o in zip(a.runs, orders)])


if __name__ == "__main__":
    main()
