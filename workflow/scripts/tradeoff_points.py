"""Write the derived scene of one sweep run, or the sweep's manifest (granular_workflow/tradeoff.py;
workflow/rules/tradeoff.smk calls this)."""

import argparse
import json
import sys

from granular_workflow.tradeoff import Sim, SweepError, derived_scene, packing_sim, write_if_changed


def main():
    ap = argparse.ArgumentParser(description="Write the derived scene of one sweep run, or the sweep's manifest "
                                 "(workflow rules call this).")
    ap.add_argument("--manifest", help="the sweep's manifest as JSON: written to --out (only if it changed)")
    ap.add_argument("--base", help="the profile's scene of the run (B.json, E.json)")
    ap.add_argument("--sim", help="run id: L<size>_T<t*>_dt<sample>_tc<tc|none>-s<seed>")
    ap.add_argument("--transient", type=float, default=None, help="discarded start, t* (default: a quarter of the run)")
    ap.add_argument("--packing", action="store_true", help="the scene of the packing only (init.h5)")
    ap.add_argument("--out", required=True)
    a = ap.parse_args()
    if a.manifest is not None:
        write_if_changed(a.out, json.loads(a.manifest))
        return
    if not (a.base and a.sim):
        ap.error("--base and --sim are needed for a scene")
    try:
        base = json.load(open(a.base))
        sim = Sim.from_id(base.get("name", "?"), a.sim)
        if a.packing:
            sim = packing_sim(sim)
        transient = 0.25 * sim.t_star if a.transient is None else a.transient
        write_if_changed(a.out, derived_scene(base, sim, transient))
    except (OSError, json.JSONDecodeError, SweepError, KeyError) as e:
        print(f"tradeoff_points: {a.base}: {e}", file=sys.stderr)
        sys.exit(2)


if __name__ == "__main__":
    main()
