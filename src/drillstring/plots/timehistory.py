"""Time histories at the observation node: two models, or three damping laws, side by side.

Three family notebooks (``notebooks/complete_vs_simplified.py``,
``notebooks/full_vs_reduced.py``, ``notebooks/damping_models.py``; one member per drilling
case) show the radial displacement
:math:`r = \\sqrt{v^2 + w^2}` of the observation node (the middle node of the last BHA
section) and the bit speed of a few runs of one drilling condition:

* Figs. 5.5-5.7 (Sec. 5.2): the *complete* and the *simplified* full model, with and
  without the geometric nonlinear forces of Eqs. 3.42-3.44;
* Figs. D.1-D.3 (appendix D): the complete full model and the *reduced* model (500
  modes, a 40 times larger time step);
* Figs. 5.11-5.13 (Sec. 5.3.2): the reduced model with the three lateral damping laws
  of chapter 4.

This module holds what they share: reading the stored runs (:func:`read_full`,
:func:`read_reduced`, from the files the figure's job declares), the observation node and its clearance
(:func:`observation_point`), the differences and regime indicators they print, and
the two figure layouts (:func:`comparison_figure`, :func:`damping_figure`).
The ``describe*`` functions return the lines a notebook prints, so the numbers it
shows stay next to the prose that explains them.

Units: time in s, displacements in m (mm in figures and printed lines), speeds in
rad/s, frequencies in Hz, weight on bit in kN, top speed in rpm.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import cached_property
from pathlib import Path
from typing import Any, Mapping, NamedTuple

import matplotlib.pyplot as plt
import numpy as np

from .. import figures
from ..damping import MODELS, damping_model
from ..fem import DrillString
from ..provenance import read_npz
from ..regimes import rolling_whirl_frequency, severity_index

__all__ = ["DISSERTATION_DURATION_S", "DAMPING_LABELS", "DAMPING_STYLES", "stride", "spectrum_band", "steady_window",
           "shown_samples", "Signals", "Run", "read_full", "ReducedRuns", "read_reduced", "ObservationPoint",
           "observation_point", "first_contact_s", "model_differences", "zoom_window", "common_span",
           "comparison_figure", "curve_data",
           "describe_full_run", "describe_complete_vs_simplified", "complete_vs_simplified_indicators",
           "describe_complete_vs_simplified_indicators",
           "describe_runs", "describe_comparisons", "reduction_indicators", "describe_reduction_indicators",
           "describe_reduced_run", "lateral_damping_ratios", "describe_damping_ratios", "damping_summary",
           "describe_damping_summary", "bit_speed_settled_s", "describe_settling", "draw_whirl_spectra",
           "damping_figure"]

DISSERTATION_DURATION_S = 100.0  # Sec. 5.3: every time history of the text runs 100 s

# How the figures name and draw the three lateral damping laws of chapter 4.
from . import DAMPING_LABELS  # noqa: E402  (one naming for every figure)
DAMPING_STYLES = {"rayleigh": dict(color="C0", ls="-", lw=1.2), "adapted": dict(color="C1", ls="--", lw=1.1),
                  "polynomial": dict(color="k", ls=":", lw=1.4)}
# The first run of a two-run comparison is drawn solid, the second dashed on top of it.
_PAIR_STYLES = (dict(color="C0", ls="-", lw=1.4), dict(color="C1", ls="--", lw=1.2))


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


def _run(arrays: Mapping[str, np.ndarray], key: str, regime: dict, meta: dict, wob_kN: float, rpm: float) -> Run:
    return Run(t=arrays[f"{key}/t"], v=arrays[f"{key}/v_obs"], w=arrays[f"{key}/w_obs"],
               bit_speed=arrays[f"{key}/bit_speed"], radial_ratio_max=arrays[f"{key}/radial_ratio_max"],
               regime=regime, meta=meta, wob_kN=wob_kN, rpm=rpm)


def read_full(ctx: figures.FigureContext, case: str, model: str, path: Path) -> Run:
    """The full-model run ``full/<case>_<model>.npz`` of the workflow step ``time_history_full``.

    Parameters
    ----------
    ctx : FigureContext
        The figure's context (which profile's results to read).
    case : str
        Drilling condition, e.g. ``"c220_40"`` (220 kN, 40 rpm).
    model : str
        ``"complete"`` (with the geometric forces) or ``"simplified"`` (without).
    path : Path
        The file, as the figure's job declares it (``ctx.input(...)``).
    """
    arrays, meta = read_npz(path)
    return _run(arrays, f"{case}/{model}", meta["regime"], meta, meta["wob_kN"], meta["rpm"])


@dataclass
class ReducedRuns:
    """The reduced-model runs of ``time_histories_reduced.npz``, read once.

    ``meta`` holds the file's metadata (``n_modes``, ``dt``, ``duration``) and, under
    ``cases``, the regime indicators of every ``<case>/<damping>`` run.
    """

    arrays: dict
    meta: dict

    def run(self, case: str, damping: str) -> Run:
        """The run of drilling condition ``case`` with the lateral damping law ``damping``."""
        key = f"{case}/{damping}"
        info = self.meta["cases"][key]
        return _run(self.arrays, key, info, self.meta, info["wob_kN"], info["rpm"])


def read_reduced(ctx: figures.FigureContext, path: Path) -> ReducedRuns:
    """All reduced-model runs of the workflow step ``time_histories_reduced``, from ``path`` (``ctx.input(...)``)."""
    arrays, meta = read_npz(path)
    return ReducedRuns(arrays, meta)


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


def observation_point(ctx: figures.FigureContext, wob_kN: float) -> ObservationPoint:
    """The observation node of this profile's simulation mesh at the weight on bit ``wob_kN`` (kN).

    It comes from the finite-element model, not from the result file.
    """
    string = DrillString(ctx.params, ctx.profile["mesh.simulation"], wob_kN * 1e3)
    node = string.observation_node()
    return ObservationPoint(string, node, float(string.clearance[node]))


def first_contact_s(t: np.ndarray, radial_ratio_max: np.ndarray) -> float | None:
    """First instant (s) at which any node has :math:`r > r_c`, or ``None`` within the run."""
    touching = np.flatnonzero(radial_ratio_max > 1.0)
    return float(t[touching[0]]) if touching.size else None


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


def curve_data(t: np.ndarray, runs: Mapping[str, Any]) -> dict:
    """The curves of a time-history figure for its JSON file, thinned to about 2000 samples.

    Returns ``t_s`` (s), ``radial_mm/<name>`` (mm) and ``bit_speed_rad_s/<name>`` (rad/s).
    """
    k = stride(t.size)
    return {"t_s": t[::k],
            **{f"radial_mm/{name}": 1e3 * run.radial[::k] for name, run in runs.items()},
            **{f"bit_speed_rad_s/{name}": run.bit_speed[::k] for name, run in runs.items()}}


# ------------------------------------------- complete vs simplified (Figs. 5.5-5.7)
def describe_full_run(ctx: figures.FigureContext, run: Run) -> str:
    """Drilling condition, model size, time step and simulated time of a full-model run."""
    return (f"profile {ctx.profile_name}: W_ob = {run.wob_kN:g} kN, {run.rpm:g} rpm (Omega = {run.omega:.3f} rad/s = "
            f"{run.rpm / 60:.2f} Hz), {run.meta['dof']} DOF, dt = {run.meta['dt']:g} s\n"
            f"simulated time: {run.duration:g} s (the dissertation integrates {DISSERTATION_DURATION_S:g} s)")


def describe_complete_vs_simplified(differences: dict) -> str:
    """The lines printed for :func:`model_differences` of the complete and the simplified model."""
    d, onset = differences, differences["radial_onset_s"]
    return "\n".join([
        f"max |r_complete - r_simplified| = {d['max_radial_difference_mm']:.3g} mm "
        f"= {100 * d['max_radial_difference_over_clearance']:.3g} % of r_c",
        f"max |bit speed difference|      = {d['max_bit_speed_difference_rad_s']:.3g} rad/s "
        f"= {100 * d['max_bit_speed_difference_over_omega']:.3g} % of Omega",
        "radial displacements differ by more than 1 % of r_c from t = "
        + (f"{onset:g} s" if onset is not None else "never (within this run)"),
    ])


def complete_vs_simplified_indicators(runs: Mapping[str, Run]) -> dict:
    """Regime indicators of each full-model run (Sec. 5.3) and its first contact with the wall."""
    keys = ("severity_index", "severe", "whirl_frequency_hz", "backward_whirl", "contact",
            "max_radial_over_clearance", "diverged")
    indicators = {}
    for model, run in runs.items():
        indicators[model] = {k: run.regime[k] for k in keys}
        indicators[model]["first_contact_any_node_s"] = first_contact_s(run.t, run.radial_ratio_max)
    return indicators


def describe_complete_vs_simplified_indicators(runs: Mapping[str, Run], indicators: dict) -> str:
    """Two lines per run of :func:`complete_vs_simplified_indicators`, then the wall-time ratio."""
    lines = []
    for model, ind in indicators.items():
        first = ind["first_contact_any_node_s"]
        lines += [f"{model:10s} S = {ind['severity_index']:.4f} ({'severe' if ind['severe'] else 'not severe'}), "
                  f"whirl {ind['whirl_frequency_hz']:+.3f} Hz, contact {ind['contact']}, "
                  f"max r/r_c (all nodes) {ind['max_radial_over_clearance']:.3f}, "
                  f"wall time {runs[model].meta['wall_time_s']:.1f} s",
                  f"{'':10s} first contact of any node with the wall: "
                  f"{'none within the run' if first is None else f't = {first:.2f} s'}"]
    lines.append(f"complete / simplified wall time: "
                 f"{runs['complete'].meta['wall_time_s'] / runs['simplified'].meta['wall_time_s']:.2f}")
    return "\n".join(lines)


# ---------------------------------------------------- full vs reduced (Figs. D.1-D.3)
def describe_runs(runs: Mapping[str, Run]) -> str:
    """One line per run: simulated time, time step, output step and model size."""
    lines = []
    for name, run in runs.items():
        size = (f", {run.meta['n_modes']} modes" if "n_modes" in run.meta else
                f", {run.meta['dof']} DOF, wall {run.meta['wall_time_s']:.1f} s")
        lines.append(f"{name:10s} {run.t[-1]:6.2f} s simulated, dt = {run.meta['dt']:g} s, output every "
                     f"{run.t[1] - run.t[0]:g} s" + size)
    return "\n".join(lines)


def describe_comparisons(comparisons: Mapping[str, dict]) -> str:
    """One line per pair of runs compared with ``model_differences(..., detail=True)``."""
    lines = []
    for name, d in comparisons.items():
        onset = "never" if d["radial_onset_s"] is None else f"{d['radial_onset_s']:.2f} s"
        lines.append(f"{name:24s} max |dr| = {d['max_radial_difference_mm']:.3g} mm "
                     f"({100 * d['max_radial_difference_over_clearance']:.3g} % of r_c), "
                     f"rms {d['rms_radial_difference_mm']:.3g} mm; "
                     f"max |d bit speed| = {d['max_bit_speed_difference_rad_s']:.3g} rad/s "
                     f"({100 * d['max_bit_speed_difference_over_omega']:.3g} % of Omega) "
                     f"at t = {d['max_bit_speed_difference_at_s']:.2f} s; "
                     f"|dr| > 1 % r_c from {onset}")
    return "\n".join(lines)


def reduction_indicators(runs: Mapping[str, Run], common: Mapping[str, Signals], t: np.ndarray,
                         span: float, omega: float) -> dict:
    """Regime indicators of each run, with the severity index over a window they share.

    The stored indicators cover the last 20 % of each run's own length; the severity
    index (Eq. 5.2) is also computed from the bit speeds ``common`` at the instants
    ``t`` over the last 20 % of the common ``span`` (s).  ``omega`` is the top speed
    (rad/s).
    """
    late = t >= 0.8 * span - 1e-9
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


def describe_reduction_indicators(indicators: Mapping[str, dict]) -> str:
    """One line per run of :func:`reduction_indicators`."""
    lines = []
    for name, ind in indicators.items():
        first = ind["first_contact_any_node_s"]
        lines.append(f"{name:10s} S = {ind['severity_index']:.3f} (own window), "
                     f"{ind['severity_index_common_window']:.3f} (last 20 % of the common "
                     f"span); whirl {ind['whirl_frequency_hz']:+.3f} Hz; contact {ind['contact']}; "
                     f"max r/r_c (any node) {ind['max_radial_over_clearance']:.3f}; first contact of any node "
                     f"{'none within the run' if first is None else f'at t = {first:.2f} s'}")
    return "\n".join(lines)


# --------------------------------------------------- damping models (Figs. 5.11-5.13)
def describe_reduced_run(ctx: figures.FigureContext, run: Run) -> str:
    """Drilling condition, number of modes and simulated time of a reduced-model run."""
    return (f"profile {ctx.profile_name}: W_ob = {run.wob_kN:g} kN, {run.rpm:g} rpm (Omega = {run.omega:.3f} rad/s), "
            f"{run.meta['n_modes']} modes, {run.duration:g} s simulated "
            f"(the dissertation: {DISSERTATION_DURATION_S:g} s)")


def lateral_damping_ratios(ctx: figures.FigureContext, string: DrillString) -> dict[str, np.ndarray]:
    """Damping ratio (-) of each lateral law at the string's lateral modes below the threshold.

    The modes are those of ``string`` (one lateral plane) below
    ``analysis.frequency_threshold`` (5 Hz); each law is scaled with the string's first
    lateral frequency :math:`\\omega_1`, as in the simulation (Eqs. 4.5, 4.9, 4.13).
    """
    threshold_hz = ctx.params.analysis["frequency_threshold"]
    omega_lat = ctx.modal(string).families["y"].omega
    inside = omega_lat[omega_lat / (2 * np.pi) <= threshold_hz]
    return {m: damping_model(ctx.params, m, float(omega_lat[0])).ratio(inside) for m in MODELS}


def describe_damping_ratios(ratios: Mapping[str, np.ndarray], threshold_hz: float) -> str:
    """One line per law of :func:`lateral_damping_ratios`: range, and range relative to Rayleigh."""
    lines = []
    for m, xi in ratios.items():
        rel = xi / ratios["rayleigh"]
        lines.append(f"{m:10s} xi = {100 * xi.min():.3f}..{100 * xi.max():.3f} % over {xi.size} modes "
                     f"below {threshold_hz:g} Hz; relative to Rayleigh {rel.min():.3f}..{rel.max():.3f}")
    return "\n".join(lines)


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


def describe_damping_summary(summary: Mapping[str, dict]) -> str:
    """Two or three lines per law of :func:`damping_summary`, then the law with the smallest motion."""
    lines = []
    for m, s in summary.items():
        lines += [f"{m:10s} S = {s['severity_index']:.3f} ({'severe' if s['severe'] else 'not severe'}), "
                  f"whirl {s['whirl_frequency_hz']:+.3f} Hz, contact (any node) {s['contact_any_node']}, "
                  f"max r/r_c (any node) {s['max_radial_over_clearance_any_node']:.3f}",
                  f"{'':10s} observation node, steady window: r mean {s['steady_radial_mean_mm']:.1f} mm, "
                  f"max {s['steady_radial_max_mm']:.1f} mm, std {s['steady_radial_std_mm']:.1f} mm; "
                  f"mean bit speed {s['steady_bit_speed_mean_rad_s']:.3f} rad/s"]
        if m != "rayleigh":
            lines.append(f"{'':10s} largest difference to Rayleigh: r {s['max_radial_difference_to_rayleigh_mm']:.1f} "
                         f"mm, bit speed {s['max_bit_speed_difference_to_rayleigh_rad_s']:.3f} rad/s")
    smallest = min(summary, key=lambda m: summary[m]["steady_radial_mean_mm"])
    lines.append(f"smallest mean radial displacement in the steady window: {smallest}")
    return "\n".join(lines)


def bit_speed_settled_s(t: np.ndarray, bit_speed: np.ndarray, omega: float, tolerance: float = 0.05) -> float | None:
    """Time (s) after which the bit speed stays within ``tolerance`` x :math:`\\Omega` of :math:`\\Omega`.

    0 when it never leaves that band, ``None`` when it is still outside at the end of the run.
    """
    outside = np.flatnonzero(np.abs(bit_speed - omega) > tolerance * omega)
    if not outside.size:
        return 0.0
    return float(t[outside[-1] + 1]) if outside[-1] + 1 < t.size else None


def describe_settling(summary: Mapping[str, dict]) -> str:
    """One line per law: when its bit speed settles (``bit_speed_settled_s`` of the summary)."""
    lines = []
    for m, s in summary.items():
        settled = s["bit_speed_settled_s"]
        lines.append(f"{m:10s} bit speed within 5 % of Omega from t = "
                     f"{'never (within the run)' if settled is None else f'{settled:.2f} s'}")
    return "\n".join(lines)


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
