"""What is read from the stored FRF bands (Sec. 5.4.2, Figs. 5.19-5.21).

The workflow step ``frf_bands`` stores, per damping law and dispersion delta, the envelopes
(:func:`drillstring.stochastic.unbalance_frf_bands`) of the amplitude ``|v|`` at the observation
node for the three responses of :data:`drillstring.stochastic.FRF_KINDS`.  The family notebook
``notebooks/frf_band.py`` reads them (:func:`read_frf_bands`), summarises the gap between the
bands (:func:`band_summary`), places the lateral modes (:func:`modes_in_band`) and checks that the
grid resolves them (:func:`grid_resolution`), finds where the gap lies (:func:`gap_location`,
:func:`close_mode_pairs`) and gathers the figure's numbers (:func:`frf_band_data`);
:mod:`drillstring.plots.frf` draws.  Frequencies are in Hz, amplitudes in m.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from .damping import damping_model
from .results.records import FrfBandFile
from .stochastic import FRF_KINDS as KINDS
from .stochastic import HALF_POWER_POINTS

__all__ = ["KINDS", "WINDOWS", "FrfBands", "read_frf_bands", "band_summary", "ModesInBand", "modes_in_band",
           "grid_resolution", "points_per_half_power_band", "peaks_and_dips", "gap_location", "close_mode_pairs", "frf_band_data"]

# Frequency windows (Hz) of the gap summary: the dissertation sees a gap near 2 Hz, and its third
# law a sensitive end of the interval.
WINDOWS = {"below 1.8 Hz": (0.0, 1.8), "1.8-2.2 Hz": (1.8, 2.2), "2.6-3 Hz": (2.6, 3.0 + 1e-9)}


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


def read_frf_bands(ctx, damping: str, path: Path) -> FrfBands:
    """The envelopes of ``damping`` from the workflow's ``frf_bands.npz``.

    Parameters
    ----------
    ctx : drillstring.figures.FigureContext
        The figure's context (the profile's name).
    damping : str
        ``"rayleigh"``, ``"adapted"`` or ``"polynomial"``.
    path : Path
        ``frf_bands.npz``, as the figure's job declares it (``ctx.input(...)``).

    Returns
    -------
    FrfBands
    """
    file = FrfBandFile.read(path)
    meta = file.meta
    deltas = [float(d) for d in meta["dispersions"]]
    band = {(s, k): file.band(damping, s, k) for s in deltas for k in KINDS}
    return FrfBands(damping=damping, frequency_hz=file.frequency_hz, dispersions=deltas,
                    samples=int(meta["samples"]), modes=int(meta["m"]), deterministic=file.deterministic(damping),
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

    def relative_to_rayleigh_at(self, f_hz) -> np.ndarray:
        """:attr:`relative_to_rayleigh` interpolated linearly at ``f_hz`` (Hz) between the in-band modes."""
        return np.interp(f_hz, self.f_band, self.relative_to_rayleigh)


def modes_in_band(params, damping: str, omega: np.ndarray, frequency_hz: np.ndarray) -> ModesInBand:
    """The lateral modes ``omega`` (rad/s, one plane, the model at the bands' W_ob) inside the
    frequency interval, with the damping ratios of ``damping`` and of the Rayleigh law there.

    The ratios are made dimensional with the first lateral natural frequency (Eqs. 4.5, 4.9, 4.13).
    """
    f = frequency_hz
    f_n = omega / (2 * np.pi)
    in_band = (f_n >= f[0]) & (f_n <= f[-1])
    xi = damping_model(params, damping, float(omega[0])).ratio(omega[in_band])
    xi_rayleigh = damping_model(params, "rayleigh", float(omega[0])).ratio(omega[in_band])
    return ModesInBand(omega=omega, in_band=in_band, xi=xi, relative_to_rayleigh=xi / xi_rayleigh)


def grid_resolution(bands: FrfBands, modes: ModesInBand) -> dict[str, Any]:
    """Whether the frequency grid resolves the resonances: half-power bandwidths against the grid.

    Returns
    -------
    dict
        Number of in-band modes, the range of their half-power bandwidths (Hz), the grid step
        (Hz), how many modes have a grid point within half a bandwidth, the median distance from a
        mode to the nearest grid point in half-bandwidths, the fewest and the median number of grid points
        inside a mode's half-power band ``[f_i (1 - xi_i), f_i (1 + xi_i)]`` and how many modes have fewer than
        :data:`drillstring.stochastic.HALF_POWER_POINTS`; and for the highest sampled peak its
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
    per_band = points_per_half_power_band(f, f_band, modes.xi)
    resolution.update({"points_per_half_power_band_min": int(per_band.min()),
                       "points_per_half_power_band_median": float(np.median(per_band)),
                       f"modes_with_fewer_than_{HALF_POWER_POINTS}_points_per_half_power_band":
                           int(np.sum(per_band < HALF_POWER_POINTS))})
    top = int(np.argmax(det))
    k_top = int(np.argmin(np.abs(f_band - f[top])))
    offset = abs(f[top] - f_band[k_top]) / (0.5 * half_power[k_top])
    resolution.update({"highest_sampled_peak_hz": float(f[top]), "its_mode_hz": float(f_band[k_top]),
                       "its_distance_in_half_bandwidths": float(offset),
                       "single_mode_estimate_of_sampled_over_true_peak": float(1 / np.sqrt(1 + offset**2))})
    return resolution


def points_per_half_power_band(frequency_hz, f_n, xi) -> np.ndarray:
    """Grid points ``frequency_hz`` inside each mode's half-power band ``[f_n (1 - xi), f_n (1 + xi)]`` (edges
    included, to a relative 1e-9 for the round-off of the grid's arithmetic)."""
    f = np.sort(np.asarray(frequency_hz, float))
    f_n, xi = np.asarray(f_n, float), np.asarray(xi, float)
    lo, hi = f_n * (1 - xi) * (1 - 1e-9), f_n * (1 + xi) * (1 + 1e-9)
    return np.searchsorted(f, hi, side="right") - np.searchsorted(f, lo, side="left")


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


def close_mode_pairs(modes: ModesInBand, split_hz: float = 1.5, limit: float = 1.5) -> dict[str, dict[str, int]]:
    """Neighbouring in-band modes closer than ``limit`` half-power bandwidths (:attr:`ModesInBand.overlap`),
    below and above ``split_hz`` (a pair counts by its upper mode): ``{"below": {"close", "pairs"}, "above": ...}``."""
    low = modes.f_band[1:] < split_hz
    overlap = modes.overlap
    return {"below": {"close": int(np.sum(overlap[low] < limit)), "pairs": int(low.sum())},
            "above": {"close": int(np.sum(overlap[~low] < limit)), "pairs": int((~low).sum())}}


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
