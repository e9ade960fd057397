#!/usr/bin/env python3
"""The grains' centres projected on the (y, z) plane, one frame a snapshot of run.h5 (`run.snapshots`,
then the final state), the time in seconds and in t* on each frame: on the left coloured by the crystal
classification of order.h5 (ten Wolde-Frenkel, as in Fig 9; grey in a snapshot outside
`analysis.order.window`, which measure-order does not classify), on the right by the x-velocity (v_x / U,
the walls moving at -U and +U).

    movie.py --run run.h5 --order order.h5 --out movie.mp4 --poster movie-poster.png

The poster is the first frame as a PNG (the report's <video> shows it until the movie plays). A frame
a second for up to ten snapshots, then as many a second as keep the movie at ten seconds, at most 25.
H.264 through Debian's ffmpeg (matplotlib's FFMpegWriter), which browsers play; the same run gives the
same bytes. A run with fewer than 2 snapshots gets one line and exit 2, and no file; so does an
order.h5 of another run. Both outputs are written under temporary names and renamed when complete.
"""

import argparse
import os
import sys

import numpy as np

# figure_style: the figures' look, matplotlib on Agg
from granular_workflow import figure_style, stage_files  # noqa: F401
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.animation import FFMpegWriter  # noqa: E402

FFMPEG = "/usr/bin/ffmpeg"
DPI = 100
WIDTH = 11.2  # inches: 1120 pixels
PANEL = 4.2  # inches: a panel's width; the height follows the cell's Lz / Ly
BELOW, ABOVE = 0.95, 0.65  # inches under the panels (axis label, legend) and over them (titles)
# The same bytes for the same run: no encoder version or creation time in the file.
FFMPEG_ARGS = ["-pix_fmt", "yuv420p", "-fflags", "+bitexact", "-flags:v", "+bitexact", "-map_metadata", "-1"]


class Refusal(ValueError):
    """Input a movie cannot be made of: one line, exit 2."""


def frames_per_second(snapshots):
    return int(min(25, max(1, round(snapshots / 10))))


def snapshots(run):
    """(t*, position dataset, velocity dataset, frame indices): one index a distinct time (shear writes
    the final state as a last snapshot even when run.snapshots ends at the same time)."""
    t, position = stage_files.frames(run, "position")
    _, velocity = stage_files.frames(run, "velocity")
    _, first = np.unique(t, return_index=True)
    return t, position, velocity, np.sort(first)


def classification(order, grains):
    """{t*: crystalline (bool per grain)} of every snapshot measure-order analysed."""
    t = stage_files.need(order, "/order/time")[()]
    crystalline = stage_files.need(order, "/order/crystalline")
    if crystalline.shape[1:] != (grains,):
        raise Refusal(f"{order.filename}: /order/crystalline: {crystalline.shape[1]} grains; expected {grains}, "
                      "those of the run (an order.h5 of another run)")
    return {float(ti): crystalline[k].astype(bool) for k, ti in enumerate(t)}


def crystal_at(classes, t):
    """The classification of the snapshot at t*, or None where measure-order did not analyse it."""
    for ti, c in classes.items():
        if abs(ti - t) <= 1e-9 * max(1.0, abs(t)):
            return c
    return None


class Movie:
    """The figure: two (y, z) views of the cell, the left drawn anew for each snapshot, the right's
    dots replaced under a colour bar that stays."""

    def __init__(self, scene, diameter):
        self.name = scene["name"]
        _, self.Ly, self.Lz = scene["geometry"]["box"]
        self.U = scene["geometry"]["walls"]["speed"] if stage_files.is_couette(scene) else None
        self.seconds_per_t = stage_files.seconds_per_time_unit(scene)
        # Even pixel counts, as yuv420p needs.
        height = 2 * round((BELOW + ABOVE + PANEL * self.Lz / self.Ly) * DPI / 2) / DPI
        self.fig, (self.left, self.right) = plt.subplots(1, 2, figsize=(WIDTH, height), dpi=DPI)
        self.fig.subplots_adjust(left=0.06, right=0.9, bottom=BELOW / height, top=1 - ABOVE / height, wspace=0.25)
        # Centres as dots, Fig 9's size in the ci cell (sigma / Ly 0.102), scaled with a grain's size on screen.
        self.size = 5 * (diameter / self.Ly / 0.102) ** 2
        self._frame(self.right, "x-velocity (walls at -U and +U)" if self.U else "x-velocity")
        self.dots = None
        self.scale = self.U  # v_x / U between walls; otherwise the first snapshot's largest |v_x|

    def _frame(self, ax, title):
        ax.set_xlim(0, self.Ly)
        ax.set_ylim(0, self.Lz)
        ax.set_aspect("equal")
        ax.set_xlabel("y")
        ax.set_ylabel("z")
        ax.set_title(title, fontsize=10)

    def draw(self, t, x, v, crystalline, index, count):
        self.left.clear()
        self._frame(self.left, "crystal classification (ten Wolde-Frenkel)")
        if crystalline is None:
            self.left.scatter(x[:, 1], x[:, 2], s=self.size, c="0.75", lw=0,
                              label=f"not analysed ({len(x)}): outside analysis.order.window")
        else:
            fluid = ~crystalline
            self.left.scatter(x[fluid, 1], x[fluid, 2], s=self.size, c="0.6", lw=0,
                              label=f"non-crystalline ({fluid.sum()})")
            self.left.scatter(x[crystalline, 1], x[crystalline, 2], s=self.size * 1.3, c="tab:red", lw=0,
                              label=f"crystalline ({crystalline.sum()})")
        under = -0.45 / (PANEL * self.Lz / self.Ly)  # 0.45 inches under the panel, below its axis label
        self.left.legend(loc="upper center", bbox_to_anchor=(0.5, under), ncol=2, frameon=False, fontsize=8)
        if self.scale is None:
            self.scale = max(float(np.abs(v[:, 0]).max()), 1e-300)
        if self.dots is not None:
            self.dots.remove()
        order = np.argsort(x[:, 0])  # the front grains (large x) drawn last
        self.dots = self.right.scatter(x[order, 1], x[order, 2], s=self.size, c=v[order, 0] / self.scale,
                                       cmap="coolwarm", vmin=-1, vmax=1, lw=0)
        if index == 0:  # beside the panel as drawn (equal aspect), not taken from its width
            bar = self.fig.colorbar(self.dots, cax=self.right.inset_axes([1.04, 0, 0.035, 1]))
            bar.set_label("v_x / U" if self.U else "v_x / the first snapshot's largest |v_x|")
        self.fig.suptitle(f"run {self.name}: t = {t * self.seconds_per_t:.4g} s, t* = {t:.4g}"
                          f"   (snapshot {index + 1} of {count})", fontsize=12)


def make(run_path, order_path, out, poster):
    run, order = stage_files.open_h5(run_path), stage_files.open_h5(order_path)
    t, position, velocity, kept = snapshots(run)
    if len(kept) < 2:
        raise Refusal(f"{run_path}: /particles/grains/position: {len(kept)} snapshot(s); expected at least 2 "
                      "for a movie (more times in the scene's run.snapshots)")
    grains = position.shape[1]
    classes = classification(order, grains)
    movie = Movie(stage_files.scene(run), stage_files.diameter(run))
    pid = os.getpid()
    tmp_out, tmp_poster = f"{out}.tmp-{pid}.mp4", f"{poster}.tmp-{pid}.png"
    try:
        writer = FFMpegWriter(fps=frames_per_second(len(kept)), codec="libx264", extra_args=FFMPEG_ARGS)
        with writer.saving(movie.fig, tmp_out, DPI):
            for i, k in enumerate(kept):
                movie.draw(t[k], position[k], velocity[k], crystal_at(classes, t[k]), i, len(kept))
                if i == 0:
                    movie.fig.savefig(tmp_poster, dpi=DPI)
                writer.grab_frame()
        os.replace(tmp_poster, poster)
        os.replace(tmp_out, out)
    finally:
        for p in (tmp_out, tmp_poster):
            if os.path.exists(p):
                os.remove(p)
    return len(kept)


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--run", required=True, help="run.h5")
    ap.add_argument("--order", required=True, help="order.h5 of the same run")
    ap.add_argument("--out", required=True, help="movie.mp4")
    ap.add_argument("--poster", required=True, help="the first frame, PNG")
    a = ap.parse_args(argv)
    import matplotlib
    matplotlib.rcParams["animation.ffmpeg_path"] = FFMPEG
    try:
        n = make(a.run, a.order, a.out, a.poster)
    except (Refusal, KeyError) as e:
        print(f"movie: {e.args[0] if e.args else e}", file=sys.stderr)
        return 2
    print(f"movie: {n} snapshots of {a.run} -> {a.out}, {a.poster}", file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main())
