"""Writes a derived scene: the per-seed, study and calibrated scenes of the workflow.

    scene_edit.py OUT (--base SCENE.json | --scene JSON) [--set KEY=JSON ...] [--take KEY=FILE:PATH ...]

KEY and PATH are dotted paths (grains.solid_fraction, runs.E.phi). --set gives the new value as
JSON; --take reads it from another JSON file (the phi of calibration.json). A shell job, not a
Snakemake `run:` block: Snakemake 7 spends about 1.5 s on each `run:` job, this 0.04 s.
"""

import argparse
import json


def _get(d, key):
    for k in key.split("."):
        d = d[k]
    return d


def _put(d, key, value):
    path, _, last = key.rpartition(".")
    (_get(d, path) if path else d)[last] = value


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("out")
    src = ap.add_mutually_exclusive_group(required=True)
    src.add_argument("--base")
    src.add_argument("--scene")
    ap.add_argument("--set", action="append", default=[])
    ap.add_argument("--take", action="append", default=[])
    a = ap.parse_args()
    if a.base:
        with open(a.base) as f:
            scene = json.load(f)
    else:
        scene = json.loads(a.scene)
    for item in a.set:
        key, value = item.split("=", 1)
        _put(scene, key, json.loads(value))
    for item in a.take:
        key, where = item.split("=", 1)
        path, source = where.rsplit(":", 1)
        with open(path) as f:
            _put(scene, key, _get(json.load(f), source))
    with open(a.out, "w") as f:
        json.dump(scene, f, indent=1)


if __name__ == "__main__":
    main()
