"""Frequency-response bands under random lateral damping (Sec. 5.4.2, Figs. 5.19-5.21).

One lateral plane of the reduced model is excited by the unbalance of the BHA at a
constant rotation; the workflow step ``frf_bands`` stores, per damping law and
dispersion delta, the envelope (minimum and maximum over N samples of the random
damping of Eq. 4.20) of the amplitude ``|v|`` at the observation node for three
responses (:data:`KINDS`):

* ``prop``: only the diagonal of the random modal damping (decoupled modal equations);
* ``nonprop``: the full random matrix, solved exactly;
* ``nonprop_bellos_inman``: the full matrix with the decoupling approximation of
  Bellos and Inman (Eqs. 5.7-5.12, :func:`drillstring.stochastic.frf_bellos_inman`).

The family notebook ``notebooks/frf_band.py`` (one member per law) reads the bands (:func:`read_frf_bands`), summarise the gap
between them (:func:`band_summary`), place the lateral modes and check that the grid
resolves them (:func:`modes_in_band`, :func:`grid_resolution`), find where the gap lies
(:func:`gap_location`) and draw the figure (:func:`draw_frf_bands`).  The ``describe_*``
functions return the lines a notebook prints.  Frequencies are in Hz, amplitudes in m.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import Any

import matplotlib.pyplot as plt
import numpy as np

from .. import figures
from ..damping import damping_model
from ..fem import DrillString
from ..provenance import read_npz
from .maps import DAMPING_LABELS

__all__ = ["KINDS", "WINDOWS", "COLOURS", "FrfBands", "read_frf_bands", "band_summary", "describe_band_summary",
           "ModesInBand", "modes_in_band", "grid_resolution", "describe_resolution", "peaks_and_dips",
           "gap_location", "describe_gap_location", "draw_frf_bands", "frf_band_data"]

KINDS = ("prop", "nonprop", "nonprop_bellos_inman")
# Frequency windows (Hz) of the gap summary: the dissertation sees a gap near 2 Hz, and its third
# law a sensitive end of the interval.
WINDOWS = {"below 1.8 Hz": (0.0, 1.8), "1.8-2.2 Hz": (1.8, 2.2), "2.6-3 Hz": (2.6, 3.0 + 1e-9)}
COLOURS = {"prop": "k", "nonprop": "C0", "nonprop_bellos_inman": "C4"}


@dataclass
class FrfBands:
    """The stored envelopes of one damping law.

    Attributes
    ----------
    damping : str
        The lateral damping law.
    frequency_hz : ndarray
        Excitation frequencies (Hz).
    dispersions : list of float
        The dispersions delta, one panel each.
    samples : int
        Samples per dispersion, N.
    modes : int
        Modes of the reduced model in one plane, m.
    deterministic : ndarray
        ``|v|`` (m) with the deterministic damping.
    band : dict
        ``(delta, kind)`` -> (minimum, maximum) of ``|v|`` (m) over the samples.
    meta : dict
        The metadata of ``frf_bands.npz`` (W_ob, observation node, stored summaries).
    profile_name : str
        The workflow profile.
    """

    damping: str
    frequency_hz: np.ndarray
    dispersions: list[float]
    samples: int
    modes: int
    deterministic: np.ndarray
    band: dict[tuple[float, str], tuple[np.ndarray, np.ndarray]]
    meta: dict[str, Any]
    profile_name: str

    @property
    def label(self) -> str:
        return DAMPING_LABELS[self.damping]

    @property
    def wob_kN(self) -> float:
        """Weight on bit of the linear problem (kN)."""
        return self.meta["wob_kN"]

    @property
    def step_hz(self) -> float:
        """Mean step of the frequency grid (Hz)."""
        return float(np.mean(np.diff(self.frequency_hz)))

    def gap(self, delta: float) -> np.ndarray:
        """Relative distance of the non-prop band edges from the prop ones, the larger of the two edges."""
        (p_lo, p_hi), (n_lo, n_hi) = self.band[delta, "prop"], self.band[delta, "nonprop"]
        return np.maximum(np.abs(n_hi - p_hi) / p_hi, np.abs(n_lo - p_lo) / p_lo)

    def describe(self) -> str:
        """Two lines: the problem (law, W_ob, m, N, grid, node) and the range of the deterministic response."""
        f, det = self.frequency_hz, self.deterministic
        return "\n".join([
            f"profile {self.profile_name}: {self.label}, W_ob = {self.wob_kN:g} kN, m = {self.modes} modes (one plane), "
            f"N = {self.samples} samples per delta (the dissertation: 50), {f.size} frequencies {f[0]:g}-{f[-1]:g} Hz "
            f"(step {self.step_hz:.4f} Hz), observation node {self.meta['observation_node']}",
            f"deterministic |v|: {det.min():.3g}-{det.max():.3g} m, largest at {f[np.argmax(det)]:.3f} Hz",
        ])


def read_frf_bands(ctx: figures.FigureContext, damping: str, path: Path) -> FrfBands:
    """The envelopes of ``damping`` from the workflow's ``frf_bands.npz``.

    Parameters
    ----------
    ctx : FigureContext
    damping : str
        ``"rayleigh"``, ``"adapted"`` or ``"polynomial"``.
    path : Path
        ``frf_bands.npz``, as the figure's job declares it (``ctx.input(...)``).

    Returns
    -------
    FrfBands
    """
    arrays, meta = read_npz(path)
    deltas = [float(d) for d in meta["dispersions"]]
    band = {(s, k): (arrays[f"{damping}/{s:g}/{k}/min"], arrays[f"{damping}/{s:g}/{k}/max"])
            for s in deltas for k in KINDS}
    return FrfBands(damping=damping, frequency_hz=arrays["frequency_hz"], dispersions=deltas,
                    samples=int(meta["samples"]), modes=int(meta["m"]), deterministic=arrays[f"{damping}/deterministic"],
                    band=band, meta=meta, profile_name=ctx.profile_name)


def band_summary(bands: FrfBands) -> dict[str, dict[str, Any]]:
    """Accuracy of Bellos-Inman and the gap between the non-prop and prop bands, per dispersion.

    Returns
    -------
    dict
        ``"<delta>"`` -> the two summaries stored by the workflow (largest relative error of
        Bellos-Inman per sample, largest gap of the upper edges), the relative error of the
        Bellos-Inman envelope, the largest gap of either edge and where it is (Hz), and per
        window of :data:`WINDOWS` the largest gap, where, and the mean relative band widths
        (``max / min - 1``) of prop and non-prop.
    """
    f, band = bands.frequency_hz, bands.band
    summary = {}
    for s in bands.dispersions:
        stored = bands.meta["summary"][f"{bands.damping}/{s:g}"]
        (n_lo, n_hi), (b_lo, b_hi) = band[s, "nonprop"], band[s, "nonprop_bellos_inman"]
        envelope_error = float(max(np.max(np.abs(b_lo - n_lo) / n_lo), np.max(np.abs(b_hi - n_hi) / n_hi)))
        g = bands.gap(s)
        width = {k: band[s, k][1] / band[s, k][0] - 1.0 for k in ("prop", "nonprop")}
        by_window = {}
        for w_name, (a, b) in WINDOWS.items():
            inside = (f >= a) & (f < b)
            by_window[w_name] = {"max_gap": float(g[inside].max()),
                                 "at_hz": float(f[inside][np.argmax(g[inside])]),
                                 "mean_width_prop": float(width["prop"][inside].mean()),
                                 "mean_width_nonprop": float(width["nonprop"][inside].mean())}
        summary[f"{s:g}"] = {**stored, "bellos_inman_envelope_max_relative_error": envelope_error,
                             "max_gap_either_edge": float(g.max()), "max_gap_at_hz": float(f[np.argmax(g)]),
                             "by_window": by_window}
    return summary


def describe_band_summary(summary: dict[str, dict[str, Any]]) -> str:
    """:func:`band_summary` as printed lines, one block per dispersion."""
    lines = []
    for s, v in summary.items():
        lines.append(f"delta {s}: Bellos-Inman vs exact, largest relative error "
                     f"{100 * v['bellos_inman_max_relative_error']:.3f} % (per sample), "
                     f"{100 * v['bellos_inman_envelope_max_relative_error']:.3f} % (envelope); gap of the upper edges "
                     f"{100 * v['nonprop_vs_prop_max_band_gap']:.2f} %, of either edge "
                     f"{100 * v['max_gap_either_edge']:.2f} % at {v['max_gap_at_hz']:.2f} Hz")
        for w_name, w in v["by_window"].items():
            lines.append(f"    {w_name:12s}: largest gap {100 * w['max_gap']:.2f} % at {w['at_hz']:.2f} Hz; "
                         f"mean band width prop {100 * w['mean_width_prop']:.2f} %, "
                         f"non-prop {100 * w['mean_width_nonprop']:.2f} %")
    return "\n".join(lines)


@dataclass
class ModesInBand:
    """The lateral modes (one plane) of the linear problem inside the frequency interval.

    Attributes
    ----------
    omega : ndarray
        All lateral natural frequencies (rad/s) of the model at the problem's W_ob.
    in_band : ndarray of bool
        The modes between the first and the last excitation frequency.
    xi : ndarray
        Damping ratio of the in-band modes under the figure's law.
    relative_to_rayleigh : ndarray
        ``xi`` over the Rayleigh law's ratio at the same modes.
    """

    omega: np.ndarray
    in_band: np.ndarray
    xi: np.ndarray
    relative_to_rayleigh: np.ndarray

    @property
    def f_n(self) -> np.ndarray:
        """All lateral natural frequencies (Hz)."""
        return self.omega / (2 * np.pi)

    @property
    def f_band(self) -> np.ndarray:
        """The in-band natural frequencies (Hz)."""
        return self.f_n[self.in_band]

    @property
    def half_power(self) -> np.ndarray:
        """Half-power bandwidth ``2 xi_i f_i`` of the in-band modes (Hz)."""
        return 2 * self.xi * self.f_n[self.in_band]

    @property
    def overlap(self) -> np.ndarray:
        """Spacing of neighbouring in-band modes in units of their mean half-power bandwidth
        (the modal overlap; below about 1 two peaks merge)."""
        half_power = self.half_power
        return np.diff(self.f_band) / (0.5 * (half_power[1:] + half_power[:-1]))


def modes_in_band(ctx: figures.FigureContext, bands: FrfBands) -> ModesInBand:
    """Modal analysis (lateral family ``y``) at the W_ob of the bands, and the damping ratios there.

    The ratios are made dimensional with the first lateral natural frequency (Eqs. 4.5, 4.9, 4.13).

    Parameters
    ----------
    ctx : FigureContext
        The figure's context (parameters, simulation mesh of the profile).
    bands : FrfBands

    Returns
    -------
    ModesInBand
    """
    f = bands.frequency_hz
    omega = ctx.modal(DrillString(ctx.params, ctx.profile["mesh.simulation"], bands.wob_kN * 1e3)).families["y"].omega
    f_n = omega / (2 * np.pi)
    in_band = (f_n >= f[0]) & (f_n <= f[-1])
    xi = damping_model(ctx.params, bands.damping, float(omega[0])).ratio(omega[in_band])
    xi_rayleigh = damping_model(ctx.params, "rayleigh", float(omega[0])).ratio(omega[in_band])
    return ModesInBand(omega=omega, in_band=in_band, xi=xi, relative_to_rayleigh=xi / xi_rayleigh)


def grid_resolution(bands: FrfBands, modes: ModesInBand) -> dict[str, Any]:
    """Whether the frequency grid resolves the resonances: half-power bandwidths against the grid.

    Returns
    -------
    dict
        Number of in-band modes, the range of their half-power bandwidths (Hz), the grid step
        (Hz), how many modes have a grid point within half a bandwidth, the median distance from a
        mode to the nearest grid point in half-bandwidths; and for the highest sampled peak its
        frequency, its mode's frequency, their distance in half-bandwidths and the one-mode
        estimate of the share of the true resonant amplitude that the grid shows,
        ``1 / sqrt(1 + d^2)``.
    """
    f, det = bands.frequency_hz, bands.deterministic
    f_band, half_power = modes.f_band, modes.half_power
    miss = np.min(np.abs(f_band[:, None] - f[None, :]), axis=1) / (0.5 * half_power)
    resolution = {"modes_in_band": int(modes.in_band.sum()), "half_power_bandwidth_hz_min": float(half_power.min()),
                  "half_power_bandwidth_hz_max": float(half_power.max()), "grid_step_hz": bands.step_hz,
                  "modes_with_a_grid_point_within_half_bandwidth": int(np.sum(miss <= 1.0)),
                  "median_distance_in_half_bandwidths": float(np.median(miss))}
    top = int(np.argmax(det))
    k_top = int(np.argmin(np.abs(f_band - f[top])))
    offset = abs(f[top] - f_band[k_top]) / (0.5 * half_power[k_top])
    resolution.update({"highest_sampled_peak_hz": float(f[top]), "its_mode_hz": float(f_band[k_top]),
                       "its_distance_in_half_bandwidths": float(offset),
                       "single_mode_estimate_of_sampled_over_true_peak": float(1 / np.sqrt(1 + offset**2))})
    return resolution


def describe_resolution(bands: FrfBands, resolution: dict[str, Any]) -> str:
    """:func:`grid_resolution` as two printed lines."""
    f, r = bands.frequency_hz, resolution
    offset = r["its_distance_in_half_bandwidths"]
    return "\n".join([
        f"highest sampled peak {r['highest_sampled_peak_hz']:.4f} Hz, {offset:.1f} half-bandwidths from the mode at "
        f"{r['its_mode_hz']:.4f} Hz: by a one-mode estimate the grid shows about "
        f"{100 / np.sqrt(1 + offset**2):.0f} % of the true resonant amplitude",
        f"{r['modes_in_band']} lateral modes between {f[0]:g} and {f[-1]:g} Hz; half-power bandwidths "
        f"{1e3 * r['half_power_bandwidth_hz_min']:.2f}-{1e3 * r['half_power_bandwidth_hz_max']:.2f} mHz against a "
        f"grid step of {1e3 * r['grid_step_hz']:.1f} mHz; {r['modes_with_a_grid_point_within_half_bandwidth']} modes "
        f"have a grid point within half a bandwidth, median distance "
        f"{r['median_distance_in_half_bandwidths']:.1f} half-bandwidths",
    ])


def peaks_and_dips(response: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Indices of the interior local maxima (peaks) and local minima (dips) of a sampled response."""
    inner = np.arange(1, response.size - 1)
    peaks = inner[(response[inner] > response[inner - 1]) & (response[inner] > response[inner + 1])]
    dips = inner[(response[inner] < response[inner - 1]) & (response[inner] < response[inner + 1])]
    return peaks, dips


def gap_location(bands: FrfBands, modes: ModesInBand) -> dict[str, dict[str, Any]]:
    """Where the non-prop/prop gap lies: on the peaks or the dips of the deterministic response.

    A relative gap is large where the response is small: at an anti-resonance a small change of
    the cancelling modal contributions changes the remainder by a large fraction.

    Returns
    -------
    dict
        ``"<delta>"`` -> the largest gap on the peaks and on the dips and where they are (Hz),
        whether the overall largest gap is on a dip, the deterministic ``|v|`` there (m), and its
        distance to the nearest mode in half-power bandwidths.
    """
    f, det = bands.frequency_hz, bands.deterministic
    f_band, half_power = modes.f_band, modes.half_power
    peaks, dips = peaks_and_dips(det)
    where = {}
    for s in bands.dispersions:
        g = bands.gap(s)
        at = int(np.argmax(g))
        nearest = int(np.argmin(np.abs(f_band - f[at])))
        where[f"{s:g}"] = {"max_gap_on_peaks": float(g[peaks].max()), "at_peak_hz": float(f[peaks][np.argmax(g[peaks])]),
                           "max_gap_on_dips": float(g[dips].max()), "at_dip_hz": float(f[dips][np.argmax(g[dips])]),
                           "largest_gap_point_is_a_dip": bool(at in dips),
                           "largest_gap_point_response_m": float(det[at]),
                           "largest_gap_point_distance_to_nearest_mode_in_half_bandwidths":
                               float(abs(f_band[nearest] - f[at]) / (0.5 * half_power[nearest]))}
    return where


def describe_gap_location(bands: FrfBands, modes: ModesInBand, where: dict[str, dict[str, Any]]) -> str:
    """:func:`gap_location` as printed lines, the modal overlap below and above 1.5 Hz, and (for a
    law other than Rayleigh) its damping ratio relative to Rayleigh's."""
    peaks, dips = peaks_and_dips(bands.deterministic)
    lines = []
    for s, w in where.items():
        lines.append(f"delta {s}: largest gap on the {peaks.size} peaks {100 * w['max_gap_on_peaks']:.2f} % "
                     f"(at {w['at_peak_hz']:.2f} Hz), on the {dips.size} dips {100 * w['max_gap_on_dips']:.2f} % "
                     f"(at {w['at_dip_hz']:.2f} Hz); the overall largest is "
                     f"{'a dip' if w['largest_gap_point_is_a_dip'] else 'not a dip'} "
                     f"(|v_det| = {w['largest_gap_point_response_m']:.2g} m, "
                     f"{w['largest_gap_point_distance_to_nearest_mode_in_half_bandwidths']:.0f} half-bandwidths "
                     f"from the nearest mode)")
    f_band, overlap = modes.f_band, modes.overlap
    low = f_band[1:] < 1.5
    lines.append(f"neighbouring modes closer than 1.5 bandwidths: {int(np.sum(overlap[low] < 1.5))} of "
                 f"{int(low.sum())} pairs below 1.5 Hz, {int(np.sum(overlap[~low] < 1.5))} of {int((~low).sum())} above")
    if bands.damping != "rayleigh":
        rel = modes.relative_to_rayleigh
        lines.append(f"xi of {bands.damping} / xi of rayleigh over the band: {rel.min():.3f}-{rel.max():.3f}; "
                     + ", ".join(f"at {x:g} Hz {np.interp(x, f_band, rel):.3f}" for x in (0.65, 2.0, 2.8)))
    return "\n".join(lines)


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
    fig.suptitle(f"{bands.label}: envelopes over N = {bands.samples} samples, W$_{{ob}}$ = {bands.wob_kN:g} kN, "
                 f"{f.size} frequencies ({bands.profile_name} profile); ticks at the bottom: natural frequencies",
                 fontsize=10)
    fig.tight_layout()
    return fig


def _thin(a, n: int = 2000) -> np.ndarray:
    """At most n points of a curve (the grids of the profiles are far smaller; kept for larger ones)."""
    a = np.asarray(a)
    return a if a.size <= n else a[np.linspace(0, a.size - 1, n).astype(int)]


def frf_band_data(bands: FrfBands, modes: ModesInBand, summary: dict, resolution: dict, where: dict) -> dict[str, Any]:
    """The numbers behind an FRF-band figure, for ``ctx.save``: curves (at most 2000 points each),
    in-band natural frequencies and the results of :func:`band_summary`, :func:`grid_resolution`
    and :func:`gap_location`."""
    deltas = bands.dispersions
    return {
        "damping": bands.damping, "wob_kN": bands.wob_kN, "samples": bands.samples, "m": bands.modes,
        "dispersions": deltas, "frequency_hz": _thin(bands.frequency_hz), "deterministic_m": _thin(bands.deterministic),
        **{f"{k}/{s:g}/{edge}_m": _thin(bands.band[s, k][i])
           for s in deltas for k in KINDS for i, edge in enumerate(("min", "max"))},
        "natural_frequencies_in_band_hz": modes.f_band, "summary": summary, "resolution": resolution,
        "gap_location": where, "xi_relative_to_rayleigh": modes.relative_to_rayleigh,
    }
