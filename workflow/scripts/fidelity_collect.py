"""Every run of the fidelity study beside what it is compared with (docs/FIDELITY.md).

    fidelity_collect.py --claims claims.yaml --peer dynamo.json --out fidelity.json SUMMARY.json...

fidelity.json: `points` (the summaries), `theory` (kinetic theory at every
Lees-Edwards point of smooth spheres, both theories), `peer` (a peer code's
measurements, when its file exists) and `paper` (the paper's numbers the scan
is drawn against, from the claims file: the one place that holds them).
"""

import argparse
import json
import os

import yaml

from granular_workflow import kinetic_theory as kt

# The paper's numbers the scan needs, by claim id of claims.yaml.
PAPER_CLAIMS = {"B": {"P_star": "meanP_B", "mean_free_time": "mft_B"}, "E": {"P_star": "meanP_E"},
                "F": {"P_star": "meanP_F"}, "A": {"mean_free_time": "mft_A"}}


def paper_values(claims_path):
    with open(claims_path) as f:
        claims = {c["id"]: c for c in yaml.safe_load(f)}
    return {run: {q: claims[cid]["paper"] for q, cid in qs.items()} for run, qs in PAPER_CLAIMS.items()}


def theory_at(point):
    c = point["collision"]
    if point["kind"] != "lees-edwards" or c.get("friction", 0) > 0 or c.get("V0") is not None:
        return None
    out = {}
    for name in ("lsjc", "garzo-dufty"):
        r = kt.simple_shear(point["solid_fraction"], c["restitution"], theory=name)
        out[name] = {k: float(r[k]) for k in ("T_star", "p_star", "P_xz_star", "stress_ratio", "gamma_tau",
                                              "dissipation_star", "g0")}
    return out


def main():
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--claims", required=True)
    ap.add_argument("--peer")
    ap.add_argument("--out", required=True)
    ap.add_argument("summaries", nargs="+")
    a = ap.parse_args()
    points = []
    for p in a.summaries:
        with open(p) as f:
            s = json.load(f)
        s["theory"] = theory_at(s)
        if s["kind"] != "couette" and s.get("p"):
            g0, T = kt.contact_value_from_pressure_and_free_time(
                s["p"]["mean"], s["gamma_tau"], s["solid_fraction"], s["collision"]["restitution"])
            s["enskog_contact_value"] = float(g0)
        points.append(s)
    peer = []
    if a.peer and os.path.exists(a.peer):
        with open(a.peer) as f:
            peer = json.load(f)
    with open(a.out, "w") as f:
        json.dump({"points": points, "peer": peer, "paper": paper_values(a.claims)}, f, indent=1)


if __name__ == "__main__":
    main()
