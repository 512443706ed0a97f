"""Drawing of the time histories at the observation node: two models, or three damping laws, side by side.

The family notebooks (``notebooks/complete_vs_simplified.py``, Figs. 5.5-5.7;
``notebooks/full_vs_reduced.py``, Figs. D.1-D.3; ``notebooks/damping_models.py``, Figs. 5.11-5.13)
read and compare the runs with :mod:`drillstring.history_analysis` and draw them here:
:func:`comparison_figure` (two runs of one condition) and :func:`damping_figure` (the three
lateral damping laws, with :func:`draw_whirl_spectra`).

Units: time in s, displacements in m (mm in figures), speeds in rad/s, frequencies in Hz.
"""

from __future__ import annotations

from typing import Any, Mapping

import matplotlib.pyplot as plt
import numpy as np

from .. import figures
from ..damping import LAWS
from ..history_analysis import Run

__all__ = ["DAMPING_LABELS", "DAMPING_STYLES", "comparison_figure", "draw_whirl_spectra",
           "damping_figure"]

# How the figures name and draw the lateral damping laws of chapter 4 (as each law declares it).
from . import DAMPING_LABELS  # noqa: E402  (one naming for every figure)
DAMPING_STYLES = {law.name: dict(law.style) for law in LAWS}
# The first run of a two-run comparison is drawn solid, the second dashed on top of it.
_PAIR_STYLES = (dict(color="C0", ls="-", lw=1.4), dict(color="C1", ls="--", lw=1.2))


def comparison_figure(t: np.ndarray, runs: Mapping[str, Any], labels: Mapping[str, str], *, clearance: float,
                      omega: float, zoom: tuple[float, float], time_range: tuple[float, float], title: str,
                      zoom_slack_s: float = 0.0):
    """Two runs of one drilling condition: (a) radial displacement with a zoom, (b) bit speed.

    Parameters
    ----------
    t : ndarray
        Output instants both runs are given at (s).
    runs : mapping
        Two runs by name (anything with ``radial`` in m and ``bit_speed`` in rad/s on
        ``t``); the first is drawn solid, the second dashed on top of it.
    labels : mapping
        Legend entry of each run.
    clearance : float
        Radial clearance :math:`r_c` (m), drawn when it lies within the plotted range.
    omega : float
        Top speed :math:`\\Omega` (rad/s), drawn in panel (b).
    zoom : (float, float)
        Interval of the zoom panel (s), see :func:`zoom_window`.
    time_range : (float, float)
        Horizontal range of panels (a) and (b) (s).
    title : str
        Figure title.
    zoom_slack_s : float
        Samples this close outside ``zoom`` are still drawn in the zoom panel (s).

    Returns
    -------
    matplotlib.figure.Figure
    """
    styles = dict(zip(runs, _PAIR_STYLES))
    in_zoom = (t >= zoom[0] - zoom_slack_s) & (t <= zoom[1] + zoom_slack_s)
    fig = plt.figure(figsize=(11.0, 7.0))
    grid = fig.add_gridspec(2, 3)
    ax_r = fig.add_subplot(grid[0, :2])
    ax_z = fig.add_subplot(grid[0, 2])
    ax_b = fig.add_subplot(grid[1, :])
    for name, run in runs.items():
        ax_r.plot(t, 1e3 * run.radial, label=labels[name], **styles[name])
        ax_z.plot(t[in_zoom], 1e3 * run.radial[in_zoom], **styles[name])
        ax_b.plot(t, run.bit_speed, label=labels[name], **styles[name])
    r_top = 1e3 * max(np.nanmax(run.radial) for run in runs.values())
    if r_top > 0.5e3 * clearance:
        ax_r.axhline(1e3 * clearance, color="k", ls=":", lw=1.0,
                     label=f"clearance $r_c$ = {1e3 * clearance:.0f} mm")
    else:
        ax_r.set_title(f"clearance $r_c$ = {1e3 * clearance:.0f} mm lies above the plotted range", fontsize=9)
    ax_r.axvspan(*zoom, color="0.85", zorder=0, label="zoomed interval")
    ax_b.axhline(omega, color="k", ls=":", lw=1.0, label=rf"top speed $\Omega$ = {omega:.2f} rad/s")
    ax_r.set_ylabel("radial displacement $r$ (mm)")
    ax_z.set_title(f"(a) zoom, t = {zoom[0]:.3g}–{zoom[1]:.3g} s", fontsize=9)
    ax_z.set_ylabel("$r$ (mm)")
    ax_b.set_ylabel(r"bit speed $\dot\phi_{bit}$ (rad/s)")
    for ax in (ax_r, ax_z, ax_b):
        ax.set_xlabel("time $t$ (s)")
    ax_r.set_xlim(*time_range)
    ax_b.set_xlim(*time_range)
    ax_r.set_ylim(0.0, None)
    bit = np.concatenate([run.bit_speed for run in runs.values()])
    ax_b.set_ylim(min(0.0, np.nanmin(bit)), 1.15 * max(omega, np.nanmax(bit)))
    ax_r.legend(loc="upper left", fontsize=8)
    ax_b.legend(loc="upper right", fontsize=8, ncols=3)
    figures.label_panels([ax_r, ax_b])
    fig.suptitle(title, fontsize=10)
    fig.tight_layout()
    return fig

def draw_whirl_spectra(ax, spectra: Mapping[str, tuple], summary: Mapping[str, dict], *, omega: float,
                       rolling_hz: float, f_max: float) -> None:
    """Whirl spectra of the three laws on a log scale, with the extent at 1 % of each peak.

    Parameters
    ----------
    ax : matplotlib Axes
    spectra : mapping
        Per law, ``(frequency_hz, amplitude_m)`` of the two-sided whirl spectrum (Eq. 5.3).
    summary : mapping
        Per law, ``spectrum_peak_mm`` and ``extent_1pct_hz`` (the largest :math:`|f|` at
        which the amplitude reaches 1 % of the peak, Hz).
    omega : float
        Top speed (rad/s); the synchronous forward whirl :math:`+\\Omega/2\\pi` is marked.
    rolling_hz : float
        Backward whirl of pure rolling (Eq. 5.4, Hz), marked.
    f_max : float
        The panel shows :math:`|f| \\le f_{max}` (Hz).
    """
    for m, (f, amp) in spectra.items():
        band = (np.abs(f) <= f_max) & (f != 0.0)  # the mean is removed: the f = 0 bin is empty
        ax.semilogy(f[band], 1e3 * amp[band], label=DAMPING_LABELS[m], **DAMPING_STYLES[m])
        level = 1e-2 * summary[m]["spectrum_peak_mm"]
        ax.plot([-summary[m]["extent_1pct_hz"], summary[m]["extent_1pct_hz"]], [level, level], "|",
                color=DAMPING_STYLES[m]["color"], ms=12, mew=2)
    ax.axvline(rolling_hz, color="C2", ls="-.", lw=1.0, label=rf"rolling $-\Omega R_o/r_c$ = {rolling_hz:+.2f} Hz")
    ax.axvline(omega / (2 * np.pi), color="C4", ls="--", lw=1.0, label=r"synchronous $+\Omega/2\pi$")
    ax.set_xlim(-f_max, f_max)
    peak_mm = max(summary[m]["spectrum_peak_mm"] for m in spectra)
    ax.set_ylim(1e-4 * peak_mm, 3.0 * peak_mm)
    ax.set_xlabel("whirl frequency (Hz)   [< 0: backward, > 0: forward]")
    ax.set_ylabel("whirl amplitude (mm)")
    ax.set_title("whirl spectrum at the observation node, steady window (bars: extent at 1 % of each peak)",
                 fontsize=9)
    ax.legend(loc="lower center", fontsize=8, ncols=3, frameon=True, framealpha=0.9, edgecolor="none")


def damping_figure(t: np.ndarray, runs: Mapping[str, Run], *, shown: np.ndarray, clearance: float, omega: float,
                   steady_span: tuple[float, float], title: str, spectra: Mapping[str, tuple] | None = None,
                   summary: Mapping[str, dict] | None = None, rolling_hz: float | None = None,
                   f_max: float | None = None):
    """The three damping laws in one condition: (a) radial displacement, (b) bit speed.

    Parameters
    ----------
    t : ndarray
        Output instants of the runs (s).
    runs : mapping
        The run of each lateral damping law (reduced model).
    shown : ndarray of bool
        The samples drawn, see :func:`shown_samples`.
    clearance : float
        Radial clearance :math:`r_c` (m), drawn when it lies within the plotted range.
    omega : float
        Top speed :math:`\\Omega` (rad/s), drawn in panel (b).
    steady_span : (float, float)
        The steady window (s), shaded in panel (a).
    title : str
        Figure title.
    spectra, summary, rolling_hz, f_max
        When ``spectra`` is given, a panel (c) with the whirl spectra, see
        :func:`draw_whirl_spectra`.

    Returns
    -------
    matplotlib.figure.Figure
    """
    if spectra is None:
        fig, (ax_r, ax_b) = plt.subplots(2, 1, figsize=(10.0, 7.0), sharex=True)
    else:  # panel (a) keeps its tick labels and its own time axis label
        fig = plt.figure(figsize=(10.0, 10.5))
        grid = fig.add_gridspec(3, 1)
        ax_r = fig.add_subplot(grid[0])
        ax_b = fig.add_subplot(grid[1], sharex=ax_r)
        ax_s = fig.add_subplot(grid[2])
    for m, run in runs.items():
        ax_r.plot(t[shown], 1e3 * run.radial[shown], label=DAMPING_LABELS[m], **DAMPING_STYLES[m])
        ax_b.plot(t[shown], run.bit_speed[shown], label=DAMPING_LABELS[m], **DAMPING_STYLES[m])
    r_top = 1e3 * max(np.nanmax(run.radial[shown]) for run in runs.values())
    if r_top > 0.5e3 * clearance:
        ax_r.axhline(1e3 * clearance, color="0.3", ls="-.", lw=1.0,
                     label=f"clearance $r_c$ = {1e3 * clearance:.0f} mm")
        ax_r.set_ylim(0.0, 1.4 * max(r_top, 1e3 * clearance))
    else:
        ax_r.set_ylim(0.0, 1.4 * r_top)
        ax_r.set_title(f"observation node; clearance $r_c$ = {1e3 * clearance:.0f} mm lies above the plotted range",
                       fontsize=9)
    ax_b.axhline(omega, color="0.3", ls="-.", lw=1.0, label=rf"top speed $\Omega$ = {omega:.2f} rad/s")
    ax_r.axvspan(*steady_span, color="0.92", zorder=0, label="steady window")
    ax_r.set_ylabel("radial displacement $r$ (mm)")
    ax_b.set_ylabel(r"bit speed $\dot\phi_{bit}$ (rad/s)")
    ax_b.set_xlabel("time $t$ (s)")
    if spectra is not None:
        ax_r.set_xlabel("time $t$ (s)")
    ax_b.set_xlim(t[shown][0], t[shown][-1])
    bit_top = max(np.nanmax(run.bit_speed[shown]) for run in runs.values())
    bit_bottom = min(np.nanmin(run.bit_speed[shown]) for run in runs.values())
    ax_b.set_ylim(min(0.0, bit_bottom), 1.2 * max(bit_top, omega))
    ax_r.legend(loc="upper right", fontsize=8, ncols=3)
    ax_b.legend(loc="upper right", fontsize=8, ncols=4)
    axes = [ax_r, ax_b]
    if spectra is not None:
        draw_whirl_spectra(ax_s, spectra, summary, omega=omega, rolling_hz=rolling_hz, f_max=f_max)
        axes.append(ax_s)
    figures.label_panels(axes)
    fig.suptitle(title, fontsize=10)
    fig.tight_layout()
    return fig
