"""Regime identification (Sec. 5.3): severity index, whirl direction, contact.

All indicators use the steady state, the last 20 % of a run (docs/model_notes.md §2), except the settled
low-frequency share, which starts once the slowest lateral transient has decayed (:func:`settled_start`).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np

from .config import ConfigError

if TYPE_CHECKING:  # annotations only: the integrator imports the model, which reads its regimes here
    from .integrator import SimulationResult

__all__ = ["severity_index", "whirl_spectrum", "whirl_extent", "radial_low_frequency_share",
           "whirl_spectrum_windowed", "whirl_extent_windowed", "whirl_extent_of_spectrum",
           "settled_start", "radial_low_frequency_share_settled",
           "rolling_whirl_frequency", "contact_share", "severity_before_contact", "first_contact_s", "Regime",
           "identify"]


def first_contact_s(t: np.ndarray, radial_ratio_max: np.ndarray) -> float | None:
    """First instant (s) of the recorded ``t`` at which any node has :math:`r > r_c` (``radial_ratio_max``, the
    largest r / r_c over the nodes at each instant), or ``None`` within the run."""
    touching = np.flatnonzero(np.asarray(radial_ratio_max) > 1.0)
    return float(t[touching[0]]) if touching.size else None


def severity_index(bit_speed_max, bit_speed_min, omega):
    """Torsional severity index S = (max - min) / (2 Omega) of the bit speed (Eq. 5.2)."""
    return (np.asarray(bit_speed_max) - np.asarray(bit_speed_min)) / (2.0 * np.asarray(omega))


def whirl_spectrum(v, w, dt: float):
    """Two-sided amplitude spectrum of ``z = v + j w`` (Eq. 5.3), mean removed.

    Returns ``(frequency_hz, amplitude)`` sorted by frequency; ``v`` and ``w`` may
    carry a leading batch axis.  A positive frequency is a forward whirl (the
    centre turns with the string), a negative one a backward whirl.
    """
    z = np.asarray(v) + 1j * np.asarray(w)
    z = z - z.mean(axis=-1, keepdims=True)
    n = z.shape[-1]
    amp = np.abs(np.fft.fft(z, axis=-1)) / n
    f = np.fft.fftfreq(n, dt)
    order = np.argsort(f)
    return f[order], amp[..., order]


def _peak_frequency(f, amp):
    """The frequency of the largest amplitude of a spectrum ``(f, amp)`` of :func:`whirl_spectrum`."""
    return f[np.argmax(amp, axis=-1)]


def rolling_whirl_frequency(omega, outer_radius, clearance):
    """Backward whirl of pure rolling, theta_dot = -Omega R_o / r_c (Eq. 5.4), same units as omega."""
    return -np.asarray(omega) * outer_radius / clearance


def contact_share(v, w, clearance):
    """Share of the recorded samples in which the section at ``(v, w)`` (m, shape (B, n)) touches the wall:
    ``r > r_c``, the contact condition of :func:`drillstring.forces.wall_contact`."""
    r = np.hypot(np.asarray(v), np.asarray(w))
    return np.mean(r > clearance, axis=-1)


def severity_before_contact(t, bit_speed, omega, first_contact_s):
    """Severity index (Eq. 5.2) of the recorded bit speed between the end of the start-up and the first
    wall contact.

    The start-up of a string at rest ends when the bit first reaches the top speed ``omega``; the
    window is ``[t_omega, t_c)`` for a first contact at ``t_c``.  NaN for a member that never touches,
    whose bit never reaches the top speed before the contact, or whose window holds fewer than
    :data:`MIN_STEADY_SAMPLES` samples: it has no regime before the impact to judge.
    """
    t, bit_speed = np.asarray(t), np.asarray(bit_speed)
    omega = np.broadcast_to(np.asarray(omega, float), (bit_speed.shape[0],))
    out = np.full(bit_speed.shape[0], np.nan)
    for i, tc in enumerate(np.asarray(first_contact_s, float)):
        reached = np.flatnonzero(bit_speed[i] >= omega[i])
        if not np.isfinite(tc) or reached.size == 0:
            continue
        window = (t >= t[reached[0]]) & (t < tc)
        if np.count_nonzero(window) >= MIN_STEADY_SAMPLES:
            s = bit_speed[i, window]
            out[i] = severity_index(s.max(), s.min(), omega[i])
    return out


@dataclass
class Regime:
    """Regime indicators of each member of a batch."""

    severity_index: np.ndarray
    severe: np.ndarray
    whirl_frequency_hz: np.ndarray
    backward_whirl: np.ndarray
    contact: np.ndarray
    max_radial_over_clearance: np.ndarray
    diverged: np.ndarray
    rolling_whirl_hz: np.ndarray
    first_contact_s: np.ndarray  # first time any node touches the wall; NaN: never
    contact_observation: np.ndarray  # the observation node touches in the steady window
    max_radial_over_clearance_observation: np.ndarray  # steady window, observation node (what Fig. 5.9 reads)
    contact_positions_m: list  # per member: positions x (m) of the nodes touching in the steady window
    contact_share_observation: np.ndarray  # share of the steady window's samples with the observation node touching
    severity_before_contact: np.ndarray  # S of the bit speed from the end of the start-up to the first contact
    steady_start_s: float  # start of the steady window (s)
    # the damping models' comparison (Sec. 5.3.2): read at the observation node in the steady window
    whirl_extent_hz: np.ndarray | None = None  # largest |f| of the whirl spectrum reaching 1 % of its peak
    radial_low_frequency_share: np.ndarray | None = None  # share of r's variance below half the top speed
    mean_radial_over_clearance_observation: np.ndarray | None = None  # mean r / r_c
    # the same read above the leakage floor of a Hann-windowed spectrum (whirl_extent_windowed) and after the
    # start-up transient of the first lateral mode has decayed (radial_low_frequency_share_settled, from settled_start_s)
    whirl_extent_windowed_hz: np.ndarray | None = None
    radial_low_frequency_share_settled: np.ndarray | None = None
    settled_start_s: np.ndarray | None = None

    def member(self, i: int) -> dict:
        first = float(self.first_contact_s[i])
        return {
            "severity_index": float(self.severity_index[i]),
            "severe": bool(self.severe[i]),
            "whirl_frequency_hz": float(self.whirl_frequency_hz[i]),
            "backward_whirl": bool(self.backward_whirl[i]),
            "contact": bool(self.contact[i]),
            "max_radial_over_clearance": float(self.max_radial_over_clearance[i]),
            "diverged": bool(self.diverged[i]),
            "rolling_whirl_hz": float(self.rolling_whirl_hz[i]),
            "first_contact_s": None if np.isnan(first) else first,
            "contact_positions_m": [float(x) for x in self.contact_positions_m[i]],
            "contact_observation": bool(self.contact_observation[i]),
            "max_radial_over_clearance_observation": float(self.max_radial_over_clearance_observation[i]),
            "contact_share_observation": _none_if_nan(self.contact_share_observation[i]),
            "severity_before_contact": _none_if_nan(self.severity_before_contact[i]),
            "steady_start_s": float(self.steady_start_s),
            **{k: _none_if_nan(getattr(self, k)[i]) for k in COMPARISON_FIELDS if getattr(self, k) is not None},
        }


def _none_if_nan(x) -> float | None:
    return None if np.isnan(x) else float(x)


COMPARISON_FIELDS = ("whirl_extent_hz", "radial_low_frequency_share", "mean_radial_over_clearance_observation",
                     "whirl_extent_windowed_hz", "radial_low_frequency_share_settled", "settled_start_s")
# The level of the whirl spectrum's extent, relative to its own largest peak: the spectrum has no window, so
# leakage sets a floor not far below 1 % of the peak (a lower level would measure the floor).
WHIRL_EXTENT_LEVEL = 0.01


def whirl_extent(v, w, dt: float, level: float = WHIRL_EXTENT_LEVEL):
    """Largest |f| (Hz) at which the whirl spectrum (:func:`whirl_spectrum`) reaches ``level`` times its peak."""
    return _extent(*whirl_spectrum(v, w, dt), level)


def _extent(f, amp, level: float = WHIRL_EXTENT_LEVEL):
    """The largest |f| of a spectrum ``(f, amp)`` whose amplitude reaches ``level`` times its peak."""
    amp = np.atleast_2d(amp)
    reach = amp >= level * amp.max(axis=-1, keepdims=True)
    return np.where(reach, np.abs(f), 0.0).max(axis=-1)


def radial_low_frequency_share(v, w, dt: float, omega):
    """Share of the variance of the radial displacement ``r = |v + j w|`` at frequencies below half the top
    speed (``omega`` in rad/s): the slow modulation of the orbit ("a secondary low frequency", Sec. 5.3.2).
    NaN for a constant ``r``."""
    r = np.hypot(np.atleast_2d(v), np.atleast_2d(w))
    mean = r.mean(axis=-1, keepdims=True)
    r = r - mean
    power = np.abs(np.fft.rfft(r, axis=-1)) ** 2
    f = np.fft.rfftfreq(r.shape[-1], dt)
    low = f[None, :] < 0.5 * np.asarray(omega, float).reshape(-1, 1) / (2 * np.pi)
    total = power[:, 1:].sum(axis=-1)
    constant = r.std(axis=-1) <= 1e-9 * np.abs(mean[:, 0])  # round-off of a circular orbit
    with np.errstate(invalid="ignore", divide="ignore"):
        return np.where(constant | ~(total > 0), np.nan, (power * low)[:, 1:].sum(axis=-1) / total)


# The windowed extent: the level of the extent is the larger of WHIRL_EXTENT_LEVEL times the peak and
# WHIRL_FLOOR_FACTOR times the spectrum's floor, its median amplitude over all bins (the level that leakage and
# broadband content leave everywhere), so the extent never reads the floor.
WHIRL_FLOOR_FACTOR = 10.0


def whirl_spectrum_windowed(v, w, dt: float):
    """Two-sided amplitude spectrum of ``z = v + j w`` (Eq. 5.3) through a Hann window, mean removed.

    As :func:`whirl_spectrum`, scaled by the window's sum so that a line keeps its amplitude.  The window's
    side lobes fall as the cube of the distance in bins (the rectangular window's as the distance), so a
    line's leakage reaches 1 % of it within about three bins instead of about thirty.
    """
    z = np.asarray(v) + 1j * np.asarray(w)
    z = z - z.mean(axis=-1, keepdims=True)
    n = z.shape[-1]
    window = 0.5 - 0.5 * np.cos(2 * np.pi * np.arange(n) / n)  # periodic Hann
    amp = np.abs(np.fft.fft(z * window, axis=-1)) / window.sum()
    f = np.fft.fftfreq(n, dt)
    order = np.argsort(f)
    return f[order], amp[..., order]


def whirl_extent_windowed(v, w, dt: float, level: float = WHIRL_EXTENT_LEVEL, floor_factor: float = WHIRL_FLOOR_FACTOR):
    """Largest |f| (Hz) at which the Hann-windowed whirl spectrum (:func:`whirl_spectrum_windowed`) reaches the
    larger of ``level`` times its peak and ``floor_factor`` times its median amplitude (the floor).

    The bound "the spectrum lies within |theta_dot| < f" of Sec. 5.3.2 (Fig. 5.13) is read on it.  NaN where no
    bin stands ``floor_factor`` above the floor (a flat spectrum has no extent).
    """
    f, amp = whirl_spectrum_windowed(v, w, dt)
    return whirl_extent_of_spectrum(f, amp, level, floor_factor)


def whirl_extent_of_spectrum(f, amp, level: float = WHIRL_EXTENT_LEVEL, floor_factor: float = WHIRL_FLOOR_FACTOR):
    """The extent rule of :func:`whirl_extent_windowed` on a spectrum already computed: ``f`` (Hz, signed) and
    ``amp`` of shape (n,) or (B, n); one extent (Hz) per member, NaN where no bin clears the floor."""
    amp = np.atleast_2d(amp)
    peak = amp.max(axis=-1, keepdims=True)
    threshold = np.maximum(level * peak, floor_factor * np.median(amp, axis=-1, keepdims=True))
    reach = (amp >= threshold) & (peak > 0)
    return np.where(reach.any(axis=-1), np.where(reach, np.abs(f), 0.0).max(axis=-1), np.nan)


# The start-up transient of a string started from rest decays as exp(-xi_1 omega_1 t) in its slowest lateral mode;
# after SETTLING_TIME_CONSTANTS time constants its amplitude is below exp(-3), 5 % of the start.
SETTLING_TIME_CONSTANTS = 3.0


def settled_start(steady_start: float, decay_rate, time_constants: float = SETTLING_TIME_CONSTANTS) -> np.ndarray:
    """Start (s) of the settled window: the later of the steady window's start and ``time_constants`` times
    ``1 / decay_rate`` after t = 0, with ``decay_rate = xi_1 omega_1`` (1/s) of the first lateral mode under
    each member's damping law (NaN: unknown, no settled window)."""
    rate = np.asarray(decay_rate, float)
    with np.errstate(divide="ignore", invalid="ignore"):
        return np.where(rate > 0, np.maximum(float(steady_start), time_constants / rate), np.nan)


def radial_low_frequency_share_settled(t, v, w, omega, start):
    """:func:`radial_low_frequency_share` of each member over the recorded samples from ``start[i]`` (s,
    :func:`settled_start`) to the end; ``v``, ``w`` of shape (B, n) at the times ``t``, ``omega`` (rad/s).

    NaN where the window holds fewer than :data:`MIN_STEADY_SAMPLES` samples or lasts less than two periods
    of the cut-off (half the top speed): a share below a frequency the window cannot resolve says nothing.
    """
    t, v, w = np.asarray(t, float), np.atleast_2d(v), np.atleast_2d(w)
    B = v.shape[0]
    omega = np.broadcast_to(np.asarray(omega, float), (B,))
    start = np.broadcast_to(np.asarray(start, float), (B,))
    dt = float(t[1] - t[0])
    out = np.full(B, np.nan)
    for i in range(B):
        if not np.isfinite(start[i]):
            continue
        window = t >= start[i] - 1e-12
        cutoff_hz = 0.5 * omega[i] / (2 * np.pi)
        if np.count_nonzero(window) >= MIN_STEADY_SAMPLES and np.count_nonzero(window) * dt >= 2.0 / cutoff_hz:
            out[i] = radial_low_frequency_share(v[i, window], w[i, window], dt, omega[i])[0]
    return out


# Fewest recorded samples in the steady window from which a whirl frequency is read: with two, the
# spectrum's only non-zero bin is the Nyquist frequency, a "backward whirl" of -1/(2 output_dt).
MIN_STEADY_SAMPLES = 8


def identify(result: SimulationResult, severity_threshold: float, outer_radius: float | None = None,
             first_lateral_decay_rate=None) -> Regime:
    """Severity, whirl and contact of every member of a simulated batch, severe where ``S`` exceeds
    ``severity_threshold`` (the model's ``analysis.severity_threshold``: call it through
    :meth:`drillstring.timedomain.TimeDomainModel.regime`).

    ``first_lateral_decay_rate`` (1/s, one value or one per member): ``xi_1 omega_1`` of the first lateral
    mode under the member's damping law, which places the settled window (:func:`settled_start`); None: the
    settled fields are NaN.

    The whirl is read at the observation node on the recorded signal of the steady
    window; contact and the radial maximum cover every node in that window.
    """
    S = severity_index(result.steady_bit_speed_max, result.steady_bit_speed_min, result.omega)
    steady = result.t >= result.steady_start - 1e-12
    dt_out = float(result.t[1] - result.t[0]) if result.t.size > 1 else result.dt
    n_steady = int(np.count_nonzero(steady))
    if n_steady < MIN_STEADY_SAMPLES:
        duration = float(result.t[-1]) if result.t.size else 0.0
        fraction = 1.0 - float(result.steady_start) / duration if duration > 0 else float("nan")
        need = result.minimum_duration_s  # the integrator's count (drillstring.integrator.minimum_steps)
        raise ConfigError(
            f"duration = {duration:g} s: its steady window (the last {fraction:.0%}) holds {n_steady} recorded "
            f"sample(s) at {dt_out:g} s; the whirl frequency needs >= {MIN_STEADY_SAMPLES}, so the duration "
            f"must be >= {need:.6g} s"
        )
    v, w = result.v_obs[:, steady], result.w_obs[:, steady]
    v0, w0 = np.nan_to_num(v), np.nan_to_num(w)
    spectrum = whirl_spectrum(v0, w0, dt_out)  # one spectrum for the dominant whirl and its extent
    whirl = np.where(result.diverged, np.nan, _peak_frequency(*spectrum))
    gone = lambda x: np.where(result.diverged, np.nan, x)  # noqa: E731
    r_o = outer_radius if outer_radius is not None else np.nan
    decay = np.full(result.rpm.size, np.nan) if first_lateral_decay_rate is None else first_lateral_decay_rate
    start = np.broadcast_to(settled_start(result.steady_start, decay), (result.rpm.size,)).copy()
    rolling = rolling_whirl_frequency(result.omega, r_o, result.observation_clearance) / (2 * np.pi)
    return Regime(
        severity_index=S,
        severe=np.asarray(S > severity_threshold),
        whirl_frequency_hz=whirl,
        backward_whirl=np.asarray(whirl < 0),
        contact=result.contact_steady.copy(),
        max_radial_over_clearance=result.steady_radial_ratio_max.copy(),
        diverged=result.diverged.copy(),
        rolling_whirl_hz=rolling,
        steady_start_s=float(result.steady_start),
        contact_share_observation=np.where(result.diverged, np.nan,
                                           contact_share(v, w, result.observation_clearance)),
        whirl_extent_hz=gone(_extent(*spectrum)),
        radial_low_frequency_share=gone(radial_low_frequency_share(v0, w0, dt_out, result.omega)),
        mean_radial_over_clearance_observation=gone(np.hypot(v0, w0).mean(axis=-1) / result.observation_clearance),
        whirl_extent_windowed_hz=gone(whirl_extent_windowed(v0, w0, dt_out)),
        radial_low_frequency_share_settled=gone(radial_low_frequency_share_settled(
            result.t, np.nan_to_num(result.v_obs), np.nan_to_num(result.w_obs), result.omega, start)),
        settled_start_s=start,
        **_contact_diagnostics(result),
    )


def _contact_diagnostics(result: SimulationResult) -> dict:
    """Where and when the wall is touched; NaN / empty for a result that did not record it."""
    B = result.rpm.size
    if result.contact_nodes_steady is None:
        return {"first_contact_s": np.full(B, np.nan), "contact_observation": np.zeros(B, bool),
                "max_radial_over_clearance_observation": np.full(B, np.nan),
                "contact_positions_m": [np.zeros(0)] * B, "severity_before_contact": np.full(B, np.nan)}
    before = severity_before_contact(result.t, result.bit_speed, result.omega, result.first_contact_time)
    return {
        "severity_before_contact": np.where(result.diverged, np.nan, before),
        "first_contact_s": result.first_contact_time.copy(),
        "contact_observation": result.contact_observation & ~result.diverged,
        "max_radial_over_clearance_observation": result.steady_radial_ratio_obs.copy(),
        "contact_positions_m": [result.node_x[row] for row in result.contact_nodes_steady],
    }
