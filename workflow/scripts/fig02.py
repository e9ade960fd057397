#!/usr/bin/env python3
"""Fig 2: probability that a particle survives a time t_c without a collision, run B, from the
histogram of per-particle free times. Paper (claims.yaml mft_B, few_short_B): few free times below 1e-3 s.

Inputs: B/run.h5"""
import numpy as np

from granular_workflow import claims, figure_style, stage_files


def plot(ax, f):
    edges, counts = stage_files.free_times(f)
    total = counts.sum()
    surv = stage_files.survival(counts)  # at the bin edges
    mft = stage_files.mean_free_time(f)
    keep = surv > 0
    ax.semilogx(edges[keep], surv[keep], "k-", lw=1.2, label="run B, every collision")
    # Without the repeat collisions (the pair met among a grain's last four collisions: a grain
    # rattling in its cage): a burst of them as one long free time.
    if stage_files.repeat_free_times(f) is not None:
        others = counts - stage_files.repeat_free_times(f)
        s_others = stage_files.survival(others)
        k2 = s_others > 0
        ax.semilogx(edges[k2], s_others[k2], "-", color="tab:green", lw=1.0,
                    label=f"without repeats (they are {100 * (1 - others.sum() / total):.0f} % of free times)")
        mft_bursts = mft * total / others.sum()
        ax.axvline(mft_bursts, color="tab:green", ls="--", lw=0.8, label=f"a burst as one: {mft_bursts:.3g} s")
    ax.axvline(mft, color="tab:blue", ls="--", lw=0.8, label=f"mean free time {mft:.3g} s")
    ax.axvline(claims.value("mft_B"), color="tab:orange", ls=":", lw=0.8,
               label=f"paper mean free time {claims.value('mft_B'):g} s")
    ax.axvline(1e-3, color="0.5", ls="-.", lw=0.7)
    below = float(np.interp(np.log10(1e-3), np.log10(edges), 1 - surv))
    ax.text(1.1e-3, 0.05, f"{100 * below:.1f} % of free times < 1e-3 s", fontsize=8, color="0.3")
    ax.set_xlabel("t_c (s)")
    ax.set_ylabel("survival probability P(free time > t_c)")
    ax.set_ylim(0, 1.02)
    # from where the first 0.1 % of free times have gone to where the last survive
    lo = edges[np.argmax(surv < 0.999)]
    ax.set_xlim(max(lo / 10, edges[0]), edges[keep][-1] * 2)
    ax.set_title(figure_style.run_label(f))
    ax.legend(loc="upper right", framealpha=0.9)
    since = stage_files.scene(f)["run"].get("free_times", True)  # true, or an interval: {"t_star": 50}, {"time": 2}
    if since is True:
        start = "the start"
    elif "t_star" in since:
        start = f"t* {since['t_star']:g}"
    else:
        start = f"{since['time']:g} s"
    return f"{int(total)} free times of every grain, every collision from {start} on"


if __name__ == "__main__":
    figure_style.main(__doc__, plot, 1)
