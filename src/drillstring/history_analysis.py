"""What is read from the stored time histories at the observation node (Secs. 5.2, 5.3; App. D).

Three family notebooks (``notebooks/complete_vs_simplified.py``, ``notebooks/full_vs_reduced.py``,
``notebooks/damping_models.py``; one member per drilling case) and the figures of the documented
cases (``fig_5_8_bit_speed_cases.py``, ``fig_5_9_whirl_cases.py``) compare the radial
displacement :math:`r = \\sqrt{v^2 + w^2}` of the observation node (the middle node of the last BHA
section) and the bit speed of a few runs of one drilling condition.  This module holds what they
read and compute, as functions of the stored runs:

* reading (:func:`read_full`, :func:`read_reduced`, from the files the figure's job declares), the
  observation node and its clearance (:func:`observation_point`), the steady window
  (:func:`steady_window`) and the thinning of curves for a JSON file (:func:`stride`,
  :func:`spectrum_band`, :func:`curve_data`);
* the differences of two runs (:func:`model_differences`, :func:`common_span`,
  :func:`zoom_window`) and the regime indicators of each (:func:`first_contact_s`,
  :func:`complete_vs_simplified_indicators`, :func:`reduction_indicators`,
  :func:`damping_summary`, :func:`bit_speed_settled_s`);
* the damping laws at the lateral modes (:func:`lateral_damping_ratios`);
* what sets the extent of a whirl spectrum: the outermost line and whether it is a torsional sideband of the
  dominant whirl (:func:`whirl_extent_line`).

:mod:`drillstring.plots.timehistory` draws.  Units: time in s, displacements in m (mm in figures
and printed lines), speeds in rad/s, frequencies in Hz, weight on bit in kN, top speed in rpm.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import cached_property
from pathlib import Path
from typing import Any, Mapping, NamedTuple

import numpy as np

from .damping import MODELS, damping_model
from .fem import DrillString
from .results.records import TimeHistoryFile
from .regimes import (WHIRL_EXTENT_LEVEL, WHIRL_FLOOR_FACTOR, first_contact_s, rolling_whirl_frequency, severity_index,
                      whirl_extent_of_spectrum, whirl_spectrum_windowed)

__all__ = ["DISSERTATION_DURATION_S", "stride", "spectrum_band", "steady_window", "shown_samples", "Signals", "Run",
           "read_full", "ReducedRuns", "read_reduced", "ObservationPoint", "observation_point", "first_contact_s",
           "model_differences", "zoom_window", "common_span", "curve_data", "complete_vs_simplified_indicators",
           "reduction_indicators", "lateral_damping_ratios", "damping_summary", "bit_speed_settled_s",
           "whirl_extent_line"]

DISSERTATION_DURATION_S = 100.0  # Sec. 5.3: every time history of the text runs 100 s


# ------------------------------------------------------------------------ basics
def stride(n: int, limit: int = 2000) -> int:
    """Step that leaves at most ``limit`` samples of ``n``.

    The JSON file behind a figure keeps every ``stride``-th sample of a curve, so it
    stays small while the figure itself is drawn from every stored sample.
    """
    return max(1, -(-n // limit))


def spectrum_band(f: np.ndarray, amp: np.ndarray, f_max: float) -> tuple[np.ndarray, np.ndarray]:
    """The part :math:`|f| \\le f_{max}` of a whirl spectrum (Hz, m), thinned like :func:`stride` for a JSON file."""
    band = np.abs(f) <= f_max
    step = stride(int(band.sum()))
    return f[band][::step], amp[band][::step]


def steady_window(t: np.ndarray, duration: float, fraction: float) -> np.ndarray:
    """Mask of the steady window: the last ``fraction`` of a run of ``duration`` s (Sec. 5.3).

    Parameters
    ----------
    t : ndarray
        Output instants (s).
    duration : float
        Simulated time of the run (s).
    fraction : float
        Share of the run that counts as steady state (``analysis.steady_state_fraction``, 0.2).
    """
    return t >= (1.0 - fraction) * duration - 1e-9


def shown_samples(t: np.ndarray, duration: float, show_s: float | None = None) -> np.ndarray:
    """Mask of the samples a figure draws: the last ``show_s`` seconds, or all of them when ``None``."""
    return np.ones_like(t, bool) if show_s is None else t >= duration - show_s - 1e-9


class Signals(NamedTuple):
    """What the time-history figures draw of one run: radial displacement (m) and bit speed (rad/s)."""

    radial: np.ndarray
    bit_speed: np.ndarray


@dataclass
class Run:
    """One stored time history: the observation node and the bit at the output instants.

    Attributes
    ----------
    t : ndarray
        Output instants (s).
    v, w : ndarray
        Lateral displacements of the observation node (m).
    bit_speed : ndarray
        Bit speed :math:`\\dot\\phi_{bit}` (rad/s).
    radial_ratio_max : ndarray
        Largest :math:`r/r_c` over all nodes at each output instant (-).
    regime : dict
        The workflow's regime indicators of the run over its steady window (Sec. 5.3).
    meta : dict
        Metadata of the result file (``dt``, ``duration``, ``dof`` or ``n_modes``, ...).
    wob_kN, rpm : float
        Weight on bit (kN) and top speed (rpm) of the drilling condition.
    """

    t: np.ndarray
    v: np.ndarray
    w: np.ndarray
    bit_speed: np.ndarray
    radial_ratio_max: np.ndarray
    regime: dict
    meta: dict
    wob_kN: float
    rpm: float

    @cached_property
    def radial(self) -> np.ndarray:
        """Radial displacement :math:`r = \\sqrt{v^2 + w^2}` of the observation node (m)."""
        return np.hypot(self.v, self.w)

    @property
    def omega(self) -> float:
        """Top speed :math:`\\Omega` (rad/s)."""
        return 2 * np.pi * self.rpm / 60.0

    @property
    def duration(self) -> float:
        """Simulated time of the run (s)."""
        return self.meta["duration"]

    def resampled(self, t: np.ndarray) -> Signals:
        """Radial displacement and bit speed linearly interpolated at the instants ``t`` (s)."""
        return Signals(np.interp(t, self.t, self.radial), np.interp(t, self.t, self.bit_speed))


def _run(file: TimeHistoryFile, key: str) -> Run:
    """Run ``key`` of a time-history file (:class:`drillstring.results.records.TimeHistoryFile`)."""
    sig = file.signals(key)
    if sig is None:
        raise KeyError(f"run {key!r}: not in the time-history file (it holds {file.keys})")
    wob_kN, rpm = file.condition(key)
    return Run(t=sig["t"], v=sig["v_obs"], w=sig["w_obs"], bit_speed=sig["bit_speed"],
               radial_ratio_max=sig["radial_ratio_max"], regime=file.record(key), meta=file.meta, wob_kN=wob_kN,
               rpm=rpm)


def read_full(ctx, case: str, model: str, path: Path) -> Run:
    """The full-model run ``full/<case>_<model>.npz`` of the workflow step ``time_history_full``.

    Parameters
    ----------
    ctx : drillstring.figures.FigureContext
        The figure's context (which profile's results to read).
    case : str
        Drilling condition, e.g. ``"c220_40"`` (220 kN, 40 rpm).
    model : str
        ``"complete"`` (with the geometric forces) or ``"simplified"`` (without).
    path : Path
        The file, as the figure's job declares it (``ctx.input(...)``).
    """
    return _run(TimeHistoryFile.read(path), f"{case}/{model}")


@dataclass
class ReducedRuns:
    """The reduced-model runs of ``time_histories_reduced.npz``, read once.

    ``meta`` holds the file's metadata (``n_modes``, ``dt``, ``duration``) and, under
    ``cases``, the regime indicators of every ``<case>/<damping>`` run.
    """

    file: TimeHistoryFile

    @property
    def arrays(self) -> dict:
        return self.file.arrays

    @property
    def meta(self) -> dict:
        return self.file.meta

    def run(self, case: str, damping: str) -> Run:
        """The run of drilling condition ``case`` with the lateral damping law ``damping``."""
        return _run(self.file, f"{case}/{damping}")


def read_reduced(ctx, path: Path) -> ReducedRuns:
    """All reduced-model runs of the workflow step ``time_histories_reduced``, from ``path`` (``ctx.input(...)``)."""
    return ReducedRuns(TimeHistoryFile.read(path))


@dataclass(frozen=True)
class ObservationPoint:
    """The observation node of the finite-element model and its radial clearance.

    Attributes
    ----------
    string : DrillString
        The model of the simulation mesh at the case's weight on bit.
    node : int
        Index of the observation node (middle node of the last BHA section).
    clearance : float
        Radial clearance :math:`r_c = (D_{hole} - D_o)/2` at that node (m).
    """

    string: DrillString
    node: int
    clearance: float

    @property
    def position(self) -> float:
        """Coordinate x of the node, measured from the top drive (m)."""
        return self.string.mesh.nodes[self.node]

    @property
    def outer_radius(self) -> float:
        """Outer radius :math:`R_o` of the string at the node (m)."""
        return float(self.string.node_outer_diameter[self.node] / 2)

    def rolling_whirl_hz(self, omega: float) -> float:
        """Backward whirl of pure rolling at this node, :math:`-\\Omega R_o / r_c` (Eq. 5.4), in Hz."""
        return float(rolling_whirl_frequency(omega, self.outer_radius, self.clearance)) / (2 * np.pi)

    def __str__(self) -> str:
        return (f"observation node {self.node} at x = {self.position:.2f} m, "
                f"clearance r_c = {1e3 * self.clearance:.1f} mm")


def observation_point(ctx, wob_kN: float) -> ObservationPoint:
    """The observation node of this profile's simulation mesh at the weight on bit ``wob_kN`` (kN).

    It comes from the finite-element model, not from the result file.
    """
    string = DrillString(ctx.params, ctx.profile["mesh.simulation"], wob_kN * 1e3)
    node = string.observation_node()
    return ObservationPoint(string, node, float(string.clearance[node]))


# ------------------------------------------------------ two runs of one condition
def model_differences(t: np.ndarray, a, b, clearance: float, omega: float, detail: bool = False) -> dict:
    """How far apart two runs on the same output instants are.

    Parameters
    ----------
    t : ndarray
        The output instants both runs are given at (s).
    a, b : Run or Signals
        The two runs (anything with ``radial`` in m and ``bit_speed`` in rad/s on ``t``).
    clearance : float
        Radial clearance :math:`r_c` of the observation node (m).
    omega : float
        Top speed :math:`\\Omega` (rad/s).
    detail : bool
        Add the rms radial difference and the instant of the largest bit-speed difference.

    Returns
    -------
    dict
        Largest radial difference (mm and relative to :math:`r_c`), largest bit-speed
        difference (rad/s and relative to :math:`\\Omega`) and ``radial_onset_s``, the
        first instant at which the radial displacements differ by more than 1 % of
        :math:`r_c` (``None`` if never).
    """
    d_r = np.abs(a.radial - b.radial)
    d_b = np.abs(a.bit_speed - b.bit_speed)
    apart = np.flatnonzero(d_r > 0.01 * clearance)
    out = {"max_radial_difference_mm": 1e3 * float(np.nanmax(d_r)),
           "max_radial_difference_over_clearance": float(np.nanmax(d_r)) / clearance}
    if detail:
        out["rms_radial_difference_mm"] = 1e3 * float(np.sqrt(np.nanmean(d_r**2)))
    out["max_bit_speed_difference_rad_s"] = float(np.nanmax(d_b))
    out["max_bit_speed_difference_over_omega"] = float(np.nanmax(d_b)) / omega
    if detail:
        out["max_bit_speed_difference_at_s"] = float(t[int(np.nanargmax(d_b))])
    out["radial_onset_s"] = float(t[apart[0]]) if apart.size else None
    return out


def zoom_window(t: np.ndarray, a, b, length: float, preferred: tuple[float, float] | None = None):
    """The interval (s) of the zoom panel of :func:`comparison_figure`.

    ``preferred`` (the dissertation's window) when given and the run is ``length`` s or
    longer; otherwise a tenth of ``length`` (at least 20 output steps), centred on the
    largest radial difference of the runs ``a`` and ``b`` and kept inside ``t``.
    """
    if preferred is not None and length >= preferred[1]:
        return preferred
    width = max(0.1 * length, 20 * (t[1] - t[0]))
    centre = float(t[int(np.nanargmax(np.abs(a.radial - b.radial)))])
    start = max(t[0], min(centre - width / 2, t[-1] - width))
    return (start, start + width)


def common_span(reference: Run, other: Run) -> tuple[float, np.ndarray]:
    """The time span two runs share and the reference run's output instants in it (s)."""
    span = min(reference.t[-1], other.t[-1])
    return span, reference.t[reference.t <= span + 1e-9]


def curve_data(t: np.ndarray, runs: Mapping[str, Any]) -> dict:
    """The curves of a time-history figure for its JSON file, thinned to about 2000 samples.

    Returns ``t_s`` (s), ``radial_mm/<name>`` (mm) and ``bit_speed_rad_s/<name>`` (rad/s).
    """
    k = stride(t.size)
    return {"t_s": t[::k],
            **{f"radial_mm/{name}": 1e3 * run.radial[::k] for name, run in runs.items()},
            **{f"bit_speed_rad_s/{name}": run.bit_speed[::k] for name, run in runs.items()}}


# ------------------------------------------------------------ indicators of the runs
def complete_vs_simplified_indicators(runs: Mapping[str, Run]) -> dict:
    """Regime indicators of each full-model run (Sec. 5.3) and its first contact with the wall."""
    keys = ("severity_index", "severe", "whirl_frequency_hz", "backward_whirl", "contact",
            "max_radial_over_clearance", "diverged")
    indicators = {}
    for model, run in runs.items():
        indicators[model] = {k: run.regime[k] for k in keys}
        indicators[model]["first_contact_any_node_s"] = first_contact_s(run.t, run.radial_ratio_max)
    return indicators


def reduction_indicators(runs: Mapping[str, Run], common: Mapping[str, Signals], t: np.ndarray,
                         span: float, omega: float, steady_fraction: float) -> dict:
    """Regime indicators of each run, with the severity index over a window they share.

    The stored indicators cover the steady window of each run's own length, its last
    ``steady_fraction`` (``analysis.steady_state_fraction``, 0.2); the severity index
    (Eq. 5.2) is also computed from the bit speeds ``common`` at the instants ``t`` over
    the steady window of the common ``span`` (s, :func:`steady_window`).  ``omega`` is the
    top speed (rad/s).
    """
    late = steady_window(t, span, steady_fraction)
    indicators = {}
    for name, run in runs.items():
        reg = run.regime
        speed = common[name].bit_speed[late]
        indicators[name] = {"severity_index": reg["severity_index"],
                            "severity_index_common_window": float(severity_index(speed.max(), speed.min(), omega)),
                            "whirl_frequency_hz": reg["whirl_frequency_hz"], "contact": reg["contact"],
                            "max_radial_over_clearance": reg["max_radial_over_clearance"],
                            "first_contact_any_node_s": first_contact_s(run.t, run.radial_ratio_max)}
    return indicators


def lateral_damping_ratios(params, omega_lat: np.ndarray, threshold_hz: float) -> dict[str, np.ndarray]:
    """Damping ratio (-) of each lateral law at the lateral modes ``omega_lat`` (rad/s) below ``threshold_hz``.

    Each law is scaled with the first lateral frequency :math:`\\omega_1 =` ``omega_lat[0]``, as in
    the simulation (Eqs. 4.5, 4.9, 4.13).
    """
    inside = omega_lat[omega_lat / (2 * np.pi) <= threshold_hz]
    return {m: damping_model(params, m, float(omega_lat[0])).ratio(inside) for m in MODELS}


def damping_summary(runs: Mapping[str, Run], steady: np.ndarray) -> dict:
    """Per law: the stored regime indicators, the observation node in the steady window, and
    the largest differences to the Rayleigh run over the whole run (mm, rad/s)."""
    reference = runs["rayleigh"]
    summary = {}
    for m, run in runs.items():
        inf, r = run.regime, run.radial
        summary[m] = {
            "severity_index": inf["severity_index"], "severe": inf["severe"],
            "whirl_frequency_hz": inf["whirl_frequency_hz"], "backward_whirl": inf["backward_whirl"],
            "contact_any_node": inf["contact"], "max_radial_over_clearance_any_node": inf["max_radial_over_clearance"],
            "diverged": inf["diverged"],
            "steady_radial_mean_mm": 1e3 * float(np.nanmean(r[steady])),
            "steady_radial_max_mm": 1e3 * float(np.nanmax(r[steady])),
            "steady_radial_std_mm": 1e3 * float(np.nanstd(r[steady])),
            "max_radial_difference_to_rayleigh_mm": 1e3 * float(np.nanmax(np.abs(r - reference.radial))),
            "max_bit_speed_difference_to_rayleigh_rad_s":
                float(np.nanmax(np.abs(run.bit_speed - reference.bit_speed))),
            "steady_bit_speed_mean_rad_s": float(np.nanmean(run.bit_speed[steady])),
        }
    return summary


def bit_speed_settled_s(t: np.ndarray, bit_speed: np.ndarray, omega: float, tolerance: float = 0.05) -> float | None:
    """Time (s) after which the bit speed stays within ``tolerance`` x :math:`\\Omega` of :math:`\\Omega`.

    0 when it never leaves that band, ``None`` when it is still outside at the end of the run.
    """
    outside = np.flatnonzero(np.abs(bit_speed - omega) > tolerance * omega)
    if not outside.size:
        return 0.0
    return float(t[outside[-1] + 1]) if outside[-1] + 1 < t.size else None


def whirl_extent_line(t, v, w, bit_speed, start: float, level: float = WHIRL_EXTENT_LEVEL,
                      floor_factor: float = WHIRL_FLOOR_FACTOR) -> dict[str, Any] | None:
    """What sets the extent of the whirl spectrum of one run over ``t >= start``: its outermost line.

    The extent is that of :func:`drillstring.regimes.whirl_extent_windowed` (its rule, read with the same
    ``level`` and ``floor_factor`` on the one spectrum computed here): the largest |f| whose Hann-windowed whirl
    amplitude reaches the larger of ``level`` x the peak and ``floor_factor`` x the median.  This returns that
    outermost bin (``extent_hz``, signed ``extent_line_hz``, its amplitude over the peak ``extent_line_level``),
    the dominant whirl line (``whirl_hz``), the largest line of the bit speed's own Hann spectrum
    (``torsional_hz``, the mean removed) and whether the outermost line is a sideband of the whirl at that
    torsional frequency: the nearer of ``whirl_hz -+ torsional_hz`` (``sideband_hz``) within 1.5 frequency bins
    of ``extent_line_hz`` (``torsional_sideband``).  A torsional vibration of the bit modulates the whirl at the
    observation node (the contact couples them), and a modulated line at f_w carries side lines at f_w -+ f_t
    whose level over the carrier is J1(beta) / J0(beta) for a phase modulation of index beta.  None where no bin
    clears the floor.
    """
    t = np.asarray(t, float)
    keep = t >= start - 1e-12
    if keep.sum() < 16:
        return None
    dt = float(t[1] - t[0])
    v, w = np.asarray(v)[keep], np.asarray(w)[keep]
    f, amp = whirl_spectrum_windowed(v, w, dt)
    extent = float(whirl_extent_of_spectrum(f, amp, level=level, floor_factor=floor_factor)[0])
    if not np.isfinite(extent):
        return None
    peak = float(amp.max())
    at_extent = np.flatnonzero(np.isclose(np.abs(f), extent))  # the bins at -extent and +extent
    outer = at_extent[np.argmax(amp[at_extent])]  # the one that reached the level
    whirl = float(f[np.argmax(amp)])
    b = np.asarray(bit_speed, float)[keep]
    n = b.size
    window = 0.5 - 0.5 * np.cos(2 * np.pi * np.arange(n) / n)
    fb = np.fft.rfftfreq(n, dt)
    ab = np.abs(np.fft.rfft((b - b.mean()) * window))
    ab[0] = 0.0
    torsional = float(fb[np.argmax(ab)])
    bin_hz = 1.0 / (n * dt)
    sides = (whirl - torsional, whirl + torsional)
    sideband = min(sides, key=lambda s: abs(f[outer] - s))
    return {"extent_hz": float(abs(f[outer])), "extent_line_hz": float(f[outer]),
            "extent_line_level": float(amp[outer] / peak), "whirl_hz": whirl, "torsional_hz": torsional,
            "sideband_hz": float(sideband), "torsional_sideband": bool(abs(f[outer] - sideband) <= 1.5 * bin_hz),
            "level": float(level), "bin_hz": float(bin_hz)}
