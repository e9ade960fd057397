#!/usr/bin/env python3
"""Export every snapshot of an init.h5 or run.h5 to GSD (HOOMD schema; OVITO opens it).

Types: 0 = grain, 1 = wall (the hemispheres of both walls, moved to each
frame's time: the top wall at +U, the bottom at -U). GSD boxes are centred on
the origin, so positions are shifted by -L/2. Time is stored in the log as
log/time (the file's time unit: t* for Couette scenes).

    export_gsd.py run.h5 run.gsd
"""

import argparse
import sys

import numpy as np
import gsd.hoomd

from granular_workflow import stage_files


def wall_positions(f, sc, t):
    if stage_files.element("position", "walls") not in f:
        return None
    g = f[stage_files.element("position", "walls")]
    w = g["value"][-1].astype(float)
    t_w = float(g["time"][-1])
    if stage_files.is_couette(sc):
        Lx, _, Lz = sc["geometry"]["box"]
        U = sc["geometry"]["walls"]["speed"]
        # displacement in length units: U * dt(seconds) = U * dt* Lz / U = dt* Lz
        shift = (t - t_w) * stage_files.seconds_per_time_unit(sc) * U
        sign = np.where(w[:, 2] > 0.5 * Lz, 1.0, -1.0)
        w[:, 0] = np.mod(w[:, 0] + sign * shift, Lx)
    return w


def export(src, dst):
    f = stage_files.open_h5(src)
    sc = stage_files.scene(f)
    L = stage_files.box(f).astype(float)
    sigma = stage_files.diameter(f)
    times, pos = stage_files.frames(f, "position")
    vel = f[stage_files.element("velocity") + "/value"] if stage_files.element("velocity") in f else None
    img = f[stage_files.element("image") + "/value"] if stage_files.element("image") in f else None
    steps = f[stage_files.element("position") + "/step"][()]
    with gsd.hoomd.open(dst, "wb") as traj:
        for i, t in enumerate(times):
            x = pos[i].astype(float)
            n = len(x)
            w = wall_positions(f, sc, float(t))
            nw = 0 if w is None else len(w)
            s = gsd.hoomd.Snapshot()
            s.configuration.step = int(steps[i])
            s.configuration.box = [L[0], L[1], L[2], 0, 0, 0]
            s.configuration.dimensions = 3
            s.particles.N = n + nw
            s.particles.types = ["grain", "wall"]
            s.particles.typeid = np.concatenate([np.zeros(n, np.uint32), np.ones(nw, np.uint32)])
            allx = x if w is None else np.vstack([x, w])
            s.particles.position = (allx - 0.5 * L).astype(np.float32)
            s.particles.diameter = np.full(n + nw, sigma, np.float32)
            if vel is not None:
                v = np.zeros((n + nw, 3), np.float32)
                v[:n] = vel[i]
                if w is not None and stage_files.is_couette(sc):
                    U = sc["geometry"]["walls"]["speed"]
                    v[n:, 0] = np.where(w[:, 2] > 0.5 * L[2], U, -U)
                s.particles.velocity = v
            if img is not None:
                im = np.zeros((n + nw, 3), np.int32)
                im[:n] = img[i]
                s.particles.image = im
            s.log["time"] = np.array([t], dtype=np.float64)
            traj.append(s)
    return len(times)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("src", help="init.h5 or run.h5")
    ap.add_argument("dst", help="output .gsd")
    a = ap.parse_args()
    n = export(a.src, a.dst)
    print(f"export_gsd: {n} frames of {a.src} -> {a.dst}", file=sys.stderr)


if __name__ == "__main__":
    main()
