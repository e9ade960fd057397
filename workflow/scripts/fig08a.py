#!/usr/bin/env python3
"""Fig 8a: power spectrum of the steady part of P* of run E about its mean (Hamming window),
with reference lines f^-0.6 (low f) and f^-2 (high f, f > 30 Hz).

Inputs: E/spectra.h5"""
import numpy as np

from granular_workflow import claims, figure_style, stage_files


def plot(ax, f):
    fr, P = f["/psd/frequency_hz"][()], f["/psd/power"][()]
    fit = stage_files.attrs(f["/fit"])
    pdf = stage_files.attrs(f["/pdf"])
    m = fr > 0
    ax.loglog(fr[m], P[m], color="0.55", lw=0.5, label="periodogram (Hamming)")
    if "/psd/welch/frequency_hz" in f:
        wf, wp = f["/psd/welch/frequency_hz"][()], f["/psd/welch/power"][()]
        ax.loglog(wf[wf > 0], wp[wf > 0], color="k", lw=1.0, label="Welch average")

    def ref(band, slope, color, label):
        lo, hi = [float(v) for v in band]
        sel = (fr >= lo) & (fr <= hi) & (P > 0)
        if sel.sum() < 2:
            return
        f0 = np.sqrt(lo * hi)
        p0 = 10 ** np.mean(np.log10(P[sel])) * 3  # anchored a little above the data
        x = np.array([lo, hi])
        ax.loglog(x, p0 * (x / f0) ** slope, color=color, lw=1.6, label=label)

    ref(fit["low_band_hz"], claims.value("slope_low_E"), "tab:blue",
        f"f^{claims.value('slope_low_E'):g} (ours {fit['low_slope']:.2f} +- {fit['low_slope_error']:.2f})")
    ref(fit["high_band_hz"], claims.value("slope_high_E"), "tab:red",
        f"f^{claims.value('slope_high_E'):g} (ours {fit['high_slope']:.2f} +- {fit['high_slope_error']:.2f})")
    band = claims.claim("peaks_E")["band"]
    for x in band:
        ax.axvline(x, color="0.8", ls=":", lw=0.7)
    ax.set_xlabel("f (Hz)")
    ax.set_ylabel("power of P* about its mean (P*^2 / Hz)")
    ax.set_title(f"run E, {pdf['window_t_star'][0]:g} < t* < {pdf['window_t_star'][1]:g}")
    ax.legend(loc="lower left", frameon=False, fontsize=8)
    return (f"fits: {fit['low_band_hz'][0]:g}-{fit['low_band_hz'][1]:g} Hz and "
            f"{fit['high_band_hz'][0]:g}-{fit['high_band_hz'][1]:g} Hz; "
            f"dotted: {band[0]:g} and {band[1]:g} Hz (the paper's band of harmonic peaks)")


if __name__ == "__main__":
    figure_style.main(__doc__, plot, 1)
