"""Drawing of the frequency-response bands under random lateral damping (Sec. 5.4.2, Figs. 5.19-5.21).

The family notebook ``notebooks/frf_band.py`` (one member per law) reads and analyses the stored
bands with :mod:`drillstring.frf_analysis` and draws them here (:func:`draw_frf_bands`).
Frequencies are in Hz, amplitudes in m.
"""

from __future__ import annotations

from typing import Any

import matplotlib.pyplot as plt
import numpy as np

from .. import figures
from ..frf_analysis import KINDS, FrfBands, ModesInBand
from . import DAMPING_LABELS

__all__ = ["COLOURS", "draw_frf_bands"]

COLOURS = {"prop": "k", "nonprop": "C0", "nonprop_bellos_inman": "C4"}


def draw_frf_bands(bands: FrfBands, modes: ModesInBand, summary: dict[str, dict[str, Any]]):
    """The panels of Figs. 5.19-5.21, one column per dispersion.

    Upper row: the prop, non-prop and Bellos-Inman envelopes of ``|v|`` on a logarithmic scale,
    with the natural frequencies as ticks along the bottom edge; lower row: the same envelopes
    relative to the deterministic response, ``|v| / |v_det| - 1`` (%).

    Returns
    -------
    matplotlib.figure.Figure
        4.6 in per dispersion x 7 in.
    """
    f, deterministic, deltas = bands.frequency_hz, bands.deterministic, bands.dispersions
    band, f_n, in_band = bands.band, modes.f_n, modes.in_band
    fig, axes = plt.subplots(2, len(deltas), figsize=(4.6 * len(deltas), 7.0), sharex=True, sharey="row",
                             gridspec_kw={"height_ratios": [1.5, 1.0]})
    axes = np.atleast_2d(axes.T).T if len(deltas) == 1 else axes
    rel_max = 0.0
    for j, s in enumerate(deltas):
        ax, ax_r = axes[0, j], axes[1, j]
        lo, hi = band[s, "prop"]
        ax.fill_between(f, lo, hi, color="0.75", lw=0)
        ax.plot(f, lo, color=COLOURS["prop"], lw=0.7)
        ax.plot(f, hi, color=COLOURS["prop"], lw=0.7, label="Prop (diagonal of $\\hat{C}$)")
        lo, hi = band[s, "nonprop"]
        ax.fill_between(f, lo, hi, color=COLOURS["nonprop"], alpha=0.3, lw=0)
        ax.plot(f, lo, color=COLOURS["nonprop"], lw=0.9)
        ax.plot(f, hi, color=COLOURS["nonprop"], lw=0.9, label="Non-prop (full $\\hat{C}$, exact)")
        lo, hi = band[s, "nonprop_bellos_inman"]
        ax.plot(f, lo, color=COLOURS["nonprop_bellos_inman"], ls=(0, (3, 2)), lw=0.9)
        ax.plot(f, hi, color=COLOURS["nonprop_bellos_inman"], ls=(0, (3, 2)), lw=0.9, label="Non-prop, Bellos-Inman")
        ax.plot(f_n[in_band], np.full(in_band.sum(), 0.0), "|", color="0.4", ms=4, mew=0.6,
                transform=ax.get_xaxis_transform(), clip_on=False)
        ax.set_yscale("log")
        ax.set_title(rf"$\delta$ = {s:g}: largest gap Non-prop/Prop {100 * summary[f'{s:g}']['max_gap_either_edge']:.1f} %,"
                     "\n"
                     rf"largest Bellos-Inman error {100 * summary[f'{s:g}']['bellos_inman_max_relative_error']:.2f} %")
        for k in KINDS:
            lo, hi = band[s, k]
            r_lo, r_hi = 100 * (lo / deterministic - 1), 100 * (hi / deterministic - 1)
            rel_max = max(rel_max, float(np.max(np.abs(r_lo))), float(np.max(np.abs(r_hi))))
            if k == "prop":  # on top of the non-prop band, so the blue shows where Non-prop is wider
                ax_r.fill_between(f, r_lo, r_hi, color="0.6", alpha=0.6, lw=0, zorder=3)
                ax_r.plot(f, r_lo, color="k", lw=0.7, zorder=3)
                ax_r.plot(f, r_hi, color="k", lw=0.7, zorder=3)
            elif k == "nonprop":
                ax_r.fill_between(f, r_lo, r_hi, color=COLOURS[k], alpha=0.45, lw=0, zorder=2)
                ax_r.plot(f, r_lo, color=COLOURS[k], lw=1.0, zorder=2)
                ax_r.plot(f, r_hi, color=COLOURS[k], lw=1.0, zorder=2)
            else:
                ax_r.plot(f, r_lo, color=COLOURS[k], ls=(0, (3, 2)), lw=0.9, zorder=4)
                ax_r.plot(f, r_hi, color=COLOURS[k], ls=(0, (3, 2)), lw=0.9, zorder=4)
        ax_r.axhline(0.0, color="0.3", lw=0.6)
        ax_r.set_xlabel("excitation frequency (Hz)")
        ax_r.set_xlim(f[0], f[-1])
    axes[0, 0].set_ylabel("$|v|$ at the observation node (m)")
    axes[1, 0].set_ylabel(r"$|v| / |v_{det}| - 1$ (%)")
    axes[1, 0].set_ylim(-1.05 * rel_max, 1.05 * rel_max)
    axes[0, 0].legend(loc="lower right", fontsize=8)
    figures.label_panels(axes[0])
    fig.suptitle(f"{DAMPING_LABELS[bands.damping]}: envelopes over N = {bands.samples} samples, W$_{{ob}}$ = {bands.wob_kN:g} kN, "
                 f"{f.size} frequencies ({bands.profile_name} profile); ticks at the bottom: natural frequencies",
                 fontsize=10)
    fig.tight_layout()
    return fig
