#!/usr/bin/env python3
"""Write an XDMF 3 sidecar for the snapshots of an init.h5 or run.h5 (ParaView opens it).

The sidecar points into the HDF5 file by its relative name (keep the two
side by side): a temporal collection of the snapshots, each a spatial
collection of the grains (positions; velocities and periodic images as
attributes) and, when the file has them, the wall hemispheres (their last
recorded frame, with the walls' velocity), one vertex cell a point. ParaView
reads it with either of its readers, "XDMF Reader" (libXdmf 2) and "Xdmf3
Reader".

Each frame is addressed as raw bytes of the HDF5 file (Format="Binary" with
the Seek of the frame's chunk) rather than as a HyperSlab of the dataset:
ParaView's Xdmf3 readers skip HyperSlab items, and its XDMF Reader does not
know Xdmf3's own hyperslab syntax. This holds for the stages' layout (one
unfiltered chunk a frame, or a contiguous dataset) and is refused otherwise.

    xdmf.py run.h5 run.xdmf
"""

import argparse
import os
import sys
from xml.sax.saxutils import quoteattr

from granular_workflow import stage_files

ENDIAN = {"<": "Little", ">": "Big", "|": "Native"}  # numpy dtype.str's first character


def _seek(ds, i):
    """The byte offset of frame i of ds (frames x N x C) in its file."""
    if ds.chunks is None:
        at = ds.id.get_offset()
        if at is not None:
            return at + i * ds.dtype.itemsize * ds.shape[1] * ds.shape[2]
    elif ds.chunks == (1,) + ds.shape[1:] and ds.id.get_create_plist().get_nfilters() == 0:
        return ds.id.get_chunk_info_by_coord((i,) + (0,) * (ds.ndim - 1)).byte_offset
    raise ValueError(
        f"{ds.file.filename}: {ds.name}: frame {i} is not one unfiltered run of bytes; "
        "expected the stages' layout (one chunk a frame, or contiguous, no filters)"
    )


def _frame(fname, ds, i, ind):
    _, N, C = ds.shape
    kind = "Float" if ds.dtype.kind == "f" else "Int"
    return (
        f'{ind}<DataItem Dimensions="{N} {C}" NumberType="{kind}" Precision="{ds.dtype.itemsize}" '
        f'Format="Binary" Endian="{ENDIAN[ds.dtype.str[0]]}" Seek="{_seek(ds, i)}">{fname}</DataItem>'
    )


def _include(at):
    # Elements written once at the Domain's head (element at+1 of it), included whole where used:
    # the Xdmf3 readers drop an included DataItem but take an included Topology or Attribute.
    return f'<xi:include xpointer="element(/1/1/{at + 1})"/>'


def _grid(name, fname, ds, i, shared, ind, attributes=(), included=()):
    out = [f"{ind}<Grid Name={quoteattr(name)} GridType=\"Uniform\">", ind + "  " + _include(shared[ds.shape[1]])]
    out += [f'{ind}  <Geometry GeometryType="XYZ">', _frame(fname, ds, i, ind + "    "), f"{ind}  </Geometry>"]
    for a, values in attributes:
        out.append(f'{ind}  <Attribute Name="{a}" AttributeType="Vector" Center="Node">')
        out += [_frame(fname, values, i, ind + "    "), f"{ind}  </Attribute>"]
    out += [ind + "  " + _include(shared[key]) for key in included]
    return out + [f"{ind}</Grid>"]


def _head(n_points, walls, sc):
    """The shared elements: a Topology of one vertex cell a point (both readers then draw the points)
    for each point count, and the walls' velocity (+U on the top wall, -U on the bottom one): ParaView
    colours no block of a collection by an array one block lacks."""
    out, at = [], {}
    for n in sorted(set(n_points)):
        at[n] = len(at)
        ids = " ".join(map(str, range(n)))
        out += [
            f'    <Topology TopologyType="Polyvertex" NumberOfElements="{n}" NodesPerElement="1">',
            f'      <DataItem Dimensions="{n}" NumberType="Int" Format="XML">{ids}</DataItem>',
            "    </Topology>",
        ]
    if walls is not None and stage_files.is_couette(sc):
        at["walls velocity"] = len(at)
        U, Lz = sc["geometry"]["walls"]["speed"], sc["geometry"]["box"][2]
        v = " ".join(f"{U if z > 0.5 * Lz else -U:.17g} 0 0" for z in walls[-1][:, 2])
        out += [
            '    <Attribute Name="velocity" AttributeType="Vector" Center="Node">',
            f'      <DataItem Dimensions="{walls.shape[1]} 3" NumberType="Float" Precision="8" Format="XML">',
            f"        {v}",
            "      </DataItem>",
            "    </Attribute>",
        ]
    return out, at


def sidecar(src, dst):
    f = stage_files.open_h5(src)
    fname = os.path.relpath(os.path.abspath(src), os.path.dirname(os.path.abspath(dst)))
    times, pos = stage_files.frames(f, "position")
    wp = stage_files.element("position", "walls") + "/value"
    walls = f[wp] if wp in f else None
    attributes = []
    for name in ("velocity", "image"):
        p = stage_files.element(name) + "/value"
        if p in f and f[p].shape[0] == pos.shape[0]:
            attributes.append((name, f[p]))
    head, shared = _head([pos.shape[1]] + ([walls.shape[1]] if walls is not None else []), walls, stage_files.scene(f))
    out = ['<?xml version="1.0" ?>', '<Xdmf Version="3.0" xmlns:xi="http://www.w3.org/2001/XInclude">', "  <Domain>"]
    out += head
    # Each frame a spatial collection of grains and walls: the Xdmf3 readers take only the
    # Domain's temporal grid, so the walls (their last recorded frame) go into every frame.
    out.append('    <Grid Name="run" GridType="Collection" CollectionType="Temporal">')
    for i, t in enumerate(times):
        out.append(f'      <Grid Name={quoteattr(f"frame {i}")} GridType="Collection" CollectionType="Spatial">')
        out.append(f'        <Time Value="{float(t):.9g}"/>')
        out += _grid("grains", fname, pos, i, shared, "        ", attributes)
        if walls is not None:
            extra = ["walls velocity"] if "walls velocity" in shared else []
            out += _grid("walls", fname, walls, walls.shape[0] - 1, shared, "        ", included=extra)
        out.append("      </Grid>")
    out += ["    </Grid>", "  </Domain>", "</Xdmf>", ""]
    with open(dst, "w") as g:
        g.write("\n".join(out))
    return len(times)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("src")
    ap.add_argument("dst")
    a = ap.parse_args()
    try:
        n = sidecar(a.src, a.dst)
    except ValueError as e:  # a layout the sidecar cannot address: one line, exit 2
        print(f"xdmf: {e}", file=sys.stderr)
        sys.exit(2)
    print(f"xdmf: {n} frames of {a.src} -> {a.dst}", file=sys.stderr)


if __name__ == "__main__":
    main()
