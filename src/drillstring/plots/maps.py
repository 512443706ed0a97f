"""Drawing of the dynamic maps and the probability maps over weight on bit x top speed (Figs. 5.14-5.16, 5.22-5.24).

The family notebooks (``notebooks/map.py``, ``notebooks/probability_map.py``; one member per
lateral damping law) read a map with :mod:`drillstring.results`, analyse it with :mod:`drillstring.map_analysis` (dynamic) or
:mod:`drillstring.probability_analysis` and draw it
here: :func:`draw_dynamic_map` (Sec. 5.3.3) and :func:`draw_probability_map` (Sec. 5.4.3).
Frequencies are in Hz, weights on bit in kN, top speeds in rpm.
"""

from __future__ import annotations

import matplotlib.pyplot as plt
import numpy as np
from matplotlib.cm import ScalarMappable
from matplotlib.colors import Normalize
from matplotlib.lines import Line2D

from .. import figures
from ..map_analysis import rolling_hz, synchronous_hz
from ..results import DynamicMap, ProbabilityMap
from . import DAMPING_LABELS

__all__ = ["draw_dynamic_map", "draw_probability_map"]


def _cell_edges(x, default_step: float) -> np.ndarray:
    """Cell edges around the grid values (works for one value too)."""
    x = np.asarray(x, dtype=float)
    if x.size == 1:
        return np.array([x[0] - default_step / 2, x[0] + default_step / 2])
    mid = 0.5 * (x[1:] + x[:-1])
    return np.concatenate([[x[0] - (mid[0] - x[0])], mid, [x[-1] + (x[-1] - mid[-1])]])


def _masked(a) -> np.ma.MaskedArray:
    """A NaN-aware copy for plotting."""
    return np.ma.masked_invalid(np.asarray(a, dtype=float))


def draw_dynamic_map(the_map: DynamicMap):
    """The three panels of Figs. 5.14-5.16.

    (a) Severity index ``S`` with the ``S`` = 0.8 contour (and the severe points marked on a
    coarse grid); (b) dominant whirl frequency, red forward and blue backward, dots where a node
    touches the wall; diverged points grey with a cross in both; (c) the whirl frequencies against
    the top speed, one colour per W_ob row (shifted sideways a little), with the synchronous line
    and the rolling lines of the BHA sections (Eq. 5.4).

    Returns
    -------
    matplotlib.figure.Figure
        15.5 x 6 in.
    """
    wob, rpm, threshold, bin_hz = the_map.wob, the_map.rpm, the_map.threshold, the_map.bin_hz
    fields = the_map.fields
    S, f_whirl = fields["S"], fields["f"]
    fig = plt.figure(figsize=(15.5, 6.0))
    grid_spec = fig.add_gridspec(1, 3, width_ratios=[1.0, 1.0, 0.95])
    ax_s, ax_f, ax_c = (fig.add_subplot(grid_spec[0, k]) for k in range(3))
    diverged = fields["diverged"] == 1
    Wg, Rg = np.meshgrid(wob, rpm, indexing="ij")

    # (a) severity index
    cmap_s = plt.get_cmap("viridis").copy()
    cmap_s.set_bad("0.8")
    s_top = max(1.0, float(np.nanmax(S))) if np.isfinite(S).any() else 1.0
    mesh_s = ax_s.pcolormesh(rpm, wob, _masked(S), shading="nearest", cmap=cmap_s, vmin=0.0, vmax=s_top)
    bar_s = fig.colorbar(mesh_s, ax=ax_s, pad=0.02)
    bar_s.set_label("severity index $S$ (-)")
    bar_s.ax.axhline(threshold, color="#d62728", lw=1.5, ls="--")
    handles_s = []
    finite = np.isfinite(S)
    if wob.size >= 2 and rpm.size >= 2 and finite.any() and np.nanmin(S) < threshold < np.nanmax(S):
        ax_s.contour(rpm, wob, _masked(S), levels=[threshold], colors="#d62728", linewidths=1.8, linestyles="--")
        handles_s.append(Line2D([], [], color="#d62728", ls="--", lw=1.8, label=f"$S$ = {threshold:g}"))
    if (fields["severe"] == 1).any() and (min(wob.size, rpm.size) < 6 or not handles_s):
        # a contour on a coarse grid can shrink to nothing: mark the severe points as well
        ax_s.plot(Rg[fields["severe"] == 1], Wg[fields["severe"] == 1], "+", color="#d62728", ms=10, mew=1.8)
        handles_s.append(Line2D([], [], color="#d62728", marker="+", ls="none", ms=10, mew=1.8,
                                label=f"$S$ > {threshold:g}"))
    if not handles_s:
        handles_s.append(Line2D([], [], ls="none", label=f"no point with $S$ > {threshold:g}"))

    # (b) dominant whirl frequency, diverging colours centred on zero
    cmap_f = plt.get_cmap("RdBu_r").copy()
    cmap_f.set_bad("0.8")
    f_lim = float(np.nanmax(np.abs(f_whirl))) if np.isfinite(f_whirl).any() else bin_hz
    f_lim = max(f_lim, bin_hz)
    mesh_f = ax_f.pcolormesh(rpm, wob, _masked(f_whirl), shading="nearest", cmap=cmap_f, vmin=-f_lim, vmax=f_lim)
    bar_f = fig.colorbar(mesh_f, ax=ax_f, pad=0.02)
    bar_f.set_label("dominant whirl frequency (Hz)\n< 0 backward, > 0 forward")
    touching = fields["contact"] == 1
    ax_f.plot(Rg[touching], Wg[touching], "k.", ms=3)
    handles_f = [Line2D([], [], color="k", marker=".", ls="none", ms=4, label="wall contact")]

    for ax, handles in ((ax_s, handles_s), (ax_f, handles_f)):
        if diverged.any():
            ax.plot(Rg[diverged], Wg[diverged], "kx", ms=7, mew=1.5)
            handles.append(Line2D([], [], color="k", marker="x", ls="none", ms=7, label="diverged"))
        ax.set_xlabel(r"top speed $\Omega$ (rpm)")
        ax.set_ylabel("weight on bit $W_{ob}$ (kN)")
        ax.grid(False)
        if handles:
            ax.legend(handles=handles, loc="upper center", bbox_to_anchor=(0.5, -0.14), ncols=len(handles),
                      fontsize=8)
    ax_s.set_title("torsional severity index")
    ax_f.set_title("whirl frequency at the observation node")

    # (c) whirl frequency against the top speed, one colour per W_ob row, with the reference lines
    step = float(np.min(np.diff(rpm))) if rpm.size > 1 else 10.0
    offsets = (np.arange(wob.size) - (wob.size - 1) / 2) * (0.5 * step / max(wob.size, 1))
    norm = Normalize(vmin=wob.min(), vmax=wob.max() if wob.max() > wob.min() else wob.min() + 1.0)
    cmap_w = plt.get_cmap("cividis")
    for i in range(wob.size):
        colour = cmap_w(norm(wob[i]))
        ok = np.isfinite(f_whirl[i])
        for contact, face in ((True, colour), (False, "none")):
            pick = ok & (touching[i] == contact)
            ax_c.scatter(rpm[pick] + offsets[i], f_whirl[i, pick], s=18, facecolors=face, edgecolors=[colour],
                         linewidths=1.0, zorder=3)
    line_rpm = np.linspace(rpm.min() - 0.5 * step, rpm.max() + 0.5 * step, 50)
    ax_c.plot(line_rpm, synchronous_hz(line_rpm), color="C1", lw=1.4, label=r"synchronous $\Omega/2\pi$")
    for k, s in enumerate(the_map.rolling_ratio):
        ax_c.plot(line_rpm, rolling_hz(line_rpm, the_map.rolling_ratio[s]), color=plt.get_cmap("Greys")(0.45 + 0.15 * k), ls="--",
                  lw=1.1, label=rf"rolling {s} ($R_o/r_c$ = {the_map.rolling_ratio[s]:.2f})")
    ax_c.axhline(0.0, color="0.5", lw=0.6)
    ax_c.set_xlim(line_rpm[0], line_rpm[-1])
    ax_c.set_xlabel(r"top speed $\Omega$ (rpm)")
    ax_c.set_ylabel("dominant whirl frequency (Hz)")
    ax_c.set_title(f"whirl against top speed (bin {bin_hz:.2f} Hz)")
    marker_handles = [Line2D([], [], marker="o", ls="none", color="0.4", ms=5, label="with wall contact"),
                      Line2D([], [], marker="o", ls="none", color="0.4", mfc="none", ms=5, label="without contact")]
    ax_c.legend(handles=ax_c.get_legend_handles_labels()[0] + marker_handles, loc="upper center",
                bbox_to_anchor=(0.5, -0.14), ncols=2, fontsize=7.5)
    bar_w = fig.colorbar(ScalarMappable(norm=norm, cmap=cmap_w), ax=ax_c, pad=0.02)
    bar_w.set_label("weight on bit $W_{ob}$ (kN)")
    figures.label_panels([ax_s, ax_f, ax_c])
    fig.suptitle(f"Dynamic maps, {DAMPING_LABELS[the_map.damping]} lateral damping: reduced model, "
                 f"{the_map.dataset.attrs.get('n_modes')} modes, {the_map.duration:g} s per point "
                 f"({the_map.profile_name} profile)", fontsize=10)
    fig.tight_layout()
    return fig



def draw_probability_map(pmap: ProbabilityMap):
    """The four panels of Figs. 5.22-5.24.

    (a) P(``S`` > 0.8) and (b) P(backward whirl) per point, with the share and the number of
    valid runs written in the cells on grids up to about 12 x 12; (c), (d) the half-width of
    their 95 % Wilson score intervals.

    Returns
    -------
    matplotlib.figure.Figure
        14.5 x 5.4 in.
    """
    wob, rpm, valid, threshold = pmap.wob, pmap.rpm, pmap.valid, pmap.threshold
    half = pmap.half_width
    rpm_edges, wob_edges = _cell_edges(rpm, 20.0), _cell_edges(wob, 40.0)
    annotate = wob.size * rpm.size <= 144  # writing N in every cell stays readable up to about 12 x 12
    cmap = plt.get_cmap("magma_r").copy()
    cmap.set_bad("0.8")
    cmap_h = plt.get_cmap("Greys").copy()
    cmap_h.set_bad("0.8")

    fig = plt.figure(figsize=(14.5, 5.4))
    gs = fig.add_gridspec(2, 3, width_ratios=[1.0, 1.0, 0.55])
    ax_s, ax_b = fig.add_subplot(gs[:, 0]), fig.add_subplot(gs[:, 1])
    ax_hs, ax_hb = fig.add_subplot(gs[0, 2]), fig.add_subplot(gs[1, 2])
    for ax, p, title in ((ax_s, pmap.p_severe, rf"P($S$ > {threshold:g})"), (ax_b, pmap.p_backward, "P(backward whirl)")):
        mesh = ax.pcolormesh(rpm_edges, wob_edges, np.ma.masked_invalid(p), cmap=cmap, vmin=0.0, vmax=1.0)
        bar = fig.colorbar(mesh, ax=ax, pad=0.02)
        bar.set_label(f"{title} (-)")
        if annotate:
            for i in range(wob.size):
                for j in range(rpm.size):
                    dark = np.isfinite(p[i, j]) and p[i, j] > 0.55
                    ax.text(rpm[j], wob[i],
                            f"{p[i, j]:.2f}\nN={valid[i, j]}" if np.isfinite(p[i, j]) else f"N={valid[i, j]}",
                            ha="center", va="center", fontsize=8 if wob.size * rpm.size <= 36 else 6,
                            color="w" if dark else "k")
        ax.set_xticks(rpm)
        ax.set_yticks(wob)
        ax.set_xlabel(r"top speed $\Omega$ (rpm)")
        ax.set_ylabel("weight on bit $W_{ob}$ (kN)")
        ax.set_title(title)
        ax.grid(False)
    for ax, h, title in ((ax_hs, half["severe"], rf"P($S$ > {threshold:g})"), (ax_hb, half["backward"], "P(backward)")):
        mesh = ax.pcolormesh(rpm_edges, wob_edges, np.ma.masked_invalid(h), cmap=cmap_h, vmin=0.0, vmax=0.5)
        fig.colorbar(mesh, ax=ax, pad=0.03).set_label("half-width (-)", fontsize=8)
        if wob.size * rpm.size <= 16:  # the small panels have room for numbers only on tiny grids
            for i in range(wob.size):
                for j in range(rpm.size):
                    if np.isfinite(h[i, j]):
                        ax.text(rpm[j], wob[i], f"±{h[i, j]:.2f}", ha="center", va="center", fontsize=7,
                                color="w" if h[i, j] > 0.3 else "k")
        ax.set_title(f"Wilson 95 % half-width of {title}", fontsize=8)
        for values, set_ticks, set_labels in ((rpm, ax.set_xticks, ax.set_xticklabels), (wob, ax.set_yticks, ax.set_yticklabels)):
            every = -(-values.size // 6)  # the small panels label at most 6 ticks an axis (every tick is drawn)
            set_ticks(values)
            set_labels([f"{v:g}" if k % every == 0 else "" for k, v in enumerate(values)])
        ax.tick_params(labelsize=7)
        ax.set_ylabel("$W_{ob}$ (kN)", fontsize=8)
        ax.grid(False)
    ax_hb.set_xlabel(r"$\Omega$ (rpm)", fontsize=8)
    figures.label_panels([ax_s, ax_b, ax_hs, ax_hb])
    fig.suptitle(f"Probability maps, random {DAMPING_LABELS[pmap.damping]} damping ($\\delta$ = {pmap.dispersion:g}): "
                 f"N = {pmap.samples} runs per point ({int(valid.min())}-{int(valid.max())} valid), "
                 f"{pmap.duration:g} s each ({pmap.profile_name} profile)", fontsize=10)
    fig.tight_layout()
    return fig
