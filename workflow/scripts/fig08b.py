#!/usr/bin/env python3
"""Fig 8b: short-time Fourier transform of P* of run E over 50 < t* < 150, 4 < f < 30 Hz:
long-lived frequencies.

Inputs: E/spectra.h5"""
import numpy as np

from granular_workflow import figure_style, stage_files


def plot(ax, f):
    g = f["/stft"]
    t, fr, M = g["time_star"][()], g["frequency_hz"][()], g["magnitude"][()]
    if M.shape != (len(t), len(fr)):
        M = M.T
    at = stage_files.attrs(g)
    ax.set_xlabel("t* (segment centre)")
    ax.set_ylabel("f (Hz)")
    ax.set_title("run E: short-time Fourier transform of P*")
    if M.size == 0:
        # A run shorter than one segment, or segments too short to resolve the band.
        ax.text(0.5, 0.5, "no STFT: the run is too short for a segment that resolves the band\n"
                f"({len(t)} segments, {len(fr)} frequencies in the band)", ha="center", va="center",
                transform=ax.transAxes, fontsize=9)
        return f"Hamming segments of {at.get('segment_samples')} samples"
    # Colour scale: the 99th percentile past the window's first tenth. Run E's start-up transient
    # is 300 times the steady amplitude and fills more than 1 % of the segments, so a percentile
    # over all of them would still wash out the rest.
    steady = M[t >= t[0] + 0.1 * (t[-1] - t[0])]
    vmax = np.percentile(steady if steady.size else M, 99)
    pc = ax.pcolormesh(t, fr, M.T, shading="nearest", cmap="viridis", vmax=vmax)
    cb = ax.figure.colorbar(pc, ax=ax)
    cb.set_label("|STFT| of P* (amplitude)")
    return (f"Hamming segments of {at.get('segment_samples')} samples, hop {at.get('hop_samples')}; "
            f"{t[0]:.3g}-{t[-1]:.3g} t* (paper: 50-150), {fr[0]:.3g}-{fr[-1]:.3g} Hz")


if __name__ == "__main__":
    figure_style.main(__doc__, plot, 1)
