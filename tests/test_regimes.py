"""Regime indicators of a simulated batch (:mod:`drillstring.regimes`) on synthetic signals."""

from __future__ import annotations

import numpy as np
import pytest

from drillstring.integrator import SimulationResult
from drillstring.regimes import identify, severity_index

WOB = 220.0e3  # N, Sec. 5.1


def _synthetic_result(t, bit, v, w, rpm):
    n = t.size
    steady_start = 0.8 * t[-1]
    late = t >= steady_start
    return SimulationResult(
        t=t, bit_speed=bit[None], v_obs=v[None], w_obs=w[None], radial_ratio_max=np.zeros((1, n)),
        rpm=np.array([rpm]), wob=WOB, damping=["rayleigh"], kind="reduced", geometric=False, dt=t[1] - t[0],
        steady_bit_speed_max=np.array([bit[late].max()]), steady_bit_speed_min=np.array([bit[late].min()]),
        steady_radial_ratio_max=np.array([0.5]), contact_any=np.array([False]), contact_steady=np.array([False]),
        diverged=np.array([False]), diverged_time=np.array([np.nan]), wall_time_s=0.0, steady_start=steady_start,
        observation_clearance=0.087)


@pytest.mark.parametrize("direction", [+1, -1])
def test_identify_whirl_direction_and_severity(direction):
    rpm = 60.0
    Omega = 2 * np.pi
    t = np.arange(0, 100, 0.01)
    f_whirl = 0.7  # Hz, on the FFT grid of the 20 s steady window
    v = 1e-3 * np.cos(2 * np.pi * f_whirl * t)
    w = direction * 1e-3 * np.sin(2 * np.pi * f_whirl * t)  # z = v + j w turns with +f (forward) or -f
    bit = Omega * (1 + 0.5 * np.sin(2 * np.pi * 0.15 * t))
    reg = identify(_synthetic_result(t, bit, v, w, rpm), 0.8, 0.121)
    assert reg.whirl_frequency_hz[0] == pytest.approx(direction * f_whirl, abs=0.05)
    assert bool(reg.backward_whirl[0]) is (direction < 0)
    late = t >= 80
    S = (bit[late].max() - bit[late].min()) / (2 * Omega)
    assert reg.severity_index[0] == pytest.approx(S, rel=1e-12) and S == pytest.approx(0.5, rel=1e-3)
    assert severity_index(bit.max(), bit.min(), Omega) == pytest.approx(0.5, rel=1e-6)
    assert not reg.severe[0]
    assert reg.rolling_whirl_hz[0] == pytest.approx(-Omega * 0.121 / 0.087 / (2 * np.pi), rel=1e-12)


def test_severity_before_contact_starts_when_the_bit_reaches_the_top_speed():
    """A bit at rest winds up to Omega in 5 s (S of that ramp would be 0.5), then oscillates by +-0.3 Omega
    until the contact at 20 s: S before the contact is 0.3, measured after the start-up only."""
    from drillstring.regimes import contact_share, severity_before_contact

    t = np.arange(0.0, 30.0, 0.01)
    omega = 2.0
    speed = np.where(t < 5.0, omega * t / 5.0, omega * (1.0 + 0.3 * np.sin(2 * np.pi * (t - 5.0) / 3.0)))
    got = severity_before_contact(t, np.vstack([speed, speed, speed]), omega, [20.0, np.nan, 4.0])
    assert got[0] == pytest.approx(0.3, rel=1e-3)
    assert np.isnan(got[1]) and np.isnan(got[2])  # no contact; contact during the start-up
    v, w = np.array([[0.0, 0.5, 1.2, 0.9]]), np.array([[0.0, 0.0, 0.0, 0.5]])
    assert contact_share(v, w, 1.0).tolist() == [0.5]  # r = 1.2 and 1.03 touch, 0 and 0.5 do not


def test_whirl_extent_and_radial_low_frequency_share_of_a_known_orbit():
    """Closed forms: an orbit whose whirl spectrum has lines at +1.0 Hz (amplitude 1) and -3.5 Hz (0.05, above
    the 1 % level) and -6 Hz (0.005, below it) reaches |f| = 3.5 Hz; a radius r = 1 + a cos(2 pi 0.2 t) +
    b cos(2 pi 2 t) with a top speed of 1 Hz has the share a^2 / (a^2 + b^2) below half the top speed."""
    from drillstring.regimes import radial_low_frequency_share, whirl_extent

    dt, n = 0.01, 4000  # 40 s: every line falls on a bin
    t = np.arange(n) * dt
    z = np.exp(2j * np.pi * 1.0 * t) + 0.05 * np.exp(-2j * np.pi * 3.5 * t) + 0.005 * np.exp(-2j * np.pi * 6 * t)
    assert whirl_extent(z.real, z.imag, dt)[0] == pytest.approx(3.5)
    assert whirl_extent(z.real, z.imag, dt, level=0.001)[0] == pytest.approx(6.0)
    a, b = 0.03, 0.04
    r = 1 + a * np.cos(2 * np.pi * 0.2 * t) + b * np.cos(2 * np.pi * 2.0 * t)
    theta = 2 * np.pi * 1.0 * t
    share = radial_low_frequency_share(r * np.cos(theta), r * np.sin(theta), dt, 2 * np.pi * 1.0)
    assert share[0] == pytest.approx(a**2 / (a**2 + b**2), rel=1e-9)
    # a circular orbit has no radial variance: no share
    assert np.isnan(radial_low_frequency_share(np.cos(theta), np.sin(theta), dt, 2 * np.pi)[0])


def _two_tone_whirl(duration: float, dt: float = 0.01):
    """A whirl of two lines off the bins: forward 3.0137 Hz (amplitude 1, the highest |f|) and backward
    -1.4291 Hz (0.3)."""
    t = np.arange(int(round(duration / dt))) * dt
    z = np.exp(2j * np.pi * 3.0137 * t) + 0.3 * np.exp(-2j * np.pi * 1.4291 * t)
    return z.real, z.imag, dt


@pytest.mark.parametrize("duration", [20.0, 30.0, 50.0])
def test_the_windowed_extent_is_the_highest_line_whatever_the_record_length(duration):
    """Closed form: the extent of a two-line whirl is its highest |f|, 3.0137 Hz. Through the Hann window it lies
    within four bins (4 / T: the main lobe and the first side lobe, -31.5 dB, above 1 %) of that line at every
    record length; the unwindowed extent at 1 % of the
    peak lies about 1 / (pi 0.01) = 32 bins out (the rectangular side lobes fall as 1 / (pi k)), so it drifts
    towards the line only as the record grows."""
    from drillstring.regimes import whirl_extent, whirl_extent_windowed

    v, w, dt = _two_tone_whirl(duration)
    windowed = whirl_extent_windowed(v, w, dt)[0]
    assert abs(windowed - 3.0137) <= 4.0 / duration
    leakage = whirl_extent(v, w, dt)[0] - 3.0137
    assert 10.0 / duration < leakage < 60.0 / duration  # the old extent reads the side lobes, 10-60 bins out


def test_the_windowed_extent_stands_above_a_broadband_floor():
    """A line at 2 Hz over complex white noise at 3 % of its amplitude (a floor above 1 % of the peak): the
    extent at 1 % of the peak alone reads the noise up to the Nyquist frequency, the floor's level reads the line;
    pure noise (no line ten times its median) has no extent."""
    from drillstring.regimes import whirl_extent_windowed

    rng = np.random.default_rng(3)
    dt, n = 0.01, 4000
    t = np.arange(n) * dt
    noise = np.fft.ifft(0.03 * n * np.exp(2j * np.pi * rng.uniform(size=n)))  # 0.03 in every bin, random phases
    sig = np.exp(2j * np.pi * 2.0137 * t) + noise
    assert whirl_extent_windowed(sig.real, sig.imag, dt, floor_factor=0.0)[0] > 45.0  # 1 % of the peak: the noise
    assert abs(whirl_extent_windowed(sig.real, sig.imag, dt)[0] - 2.0137) <= 4.0 / (n * dt)
    assert np.isnan(whirl_extent_windowed(noise.real, noise.imag, dt)[0])


def test_the_settled_share_ignores_the_decaying_start_up_transient():
    """A radius r = 1 + a exp(-lambda t) cos(2 pi 0.1 t) + b cos(2 pi 2 t) at a top speed of 1 Hz: over the whole
    record the decaying 0.1 Hz transient holds most of the variance below 0.5 Hz; from 3 / lambda on (the settled
    window, exp(-3) of the transient left) the share is that of the steady 2 Hz line, about zero."""
    from drillstring.regimes import radial_low_frequency_share, radial_low_frequency_share_settled, settled_start

    dt, lam, a, b = 0.01, 0.05, 0.3, 0.04
    t = np.arange(20000) * dt  # 200 s
    r = 1 + a * np.exp(-lam * t) * np.cos(2 * np.pi * 0.1 * t) + b * np.cos(2 * np.pi * 2.0 * t)
    theta = 2 * np.pi * 1.0 * t
    v, w = (r * np.cos(theta))[None], (r * np.sin(theta))[None]
    start = settled_start(0.0, [lam])
    assert start[0] == pytest.approx(60.0)
    assert settled_start(100.0, [lam])[0] == 100.0  # never before the steady window
    assert radial_low_frequency_share(v, w, dt, 2 * np.pi)[0] > 0.5
    assert radial_low_frequency_share_settled(t, v, w, 2 * np.pi, start)[0] < 0.05
    # a window that cannot resolve the cut-off (shorter than two of its periods), or an unknown rate: none
    assert np.isnan(radial_low_frequency_share_settled(t, v, w, 2 * np.pi, [197.0])[0])
    assert np.isnan(radial_low_frequency_share_settled(t, v, w, 2 * np.pi, settled_start(0.0, [np.nan]))[0])


def test_identify_records_the_windowed_extent_and_the_settled_window():
    """identify() reads the windowed extent on the steady window and places the settled window at
    3 / (xi_1 omega_1) of each member; without a decay rate the settled fields are unknown."""
    dt, n = 0.01, 20000
    t = np.arange(n) * dt
    v, w, _ = _two_tone_whirl(n * dt)
    bit = np.full(n, 2 * np.pi)
    reg = identify(_synthetic_result(t, bit, v, w, 60.0), 0.8, 0.121, first_lateral_decay_rate=[0.05])
    assert abs(reg.whirl_extent_windowed_hz[0] - 3.0137) <= 4.0 / (0.2 * n * dt)
    assert reg.settled_start_s[0] == pytest.approx(0.8 * t[-1])  # 3 / 0.05 = 60 s, before the steady window (160 s)
    member = identify(_synthetic_result(t, bit, v, w, 60.0), 0.8, 0.121).member(0)
    assert member["settled_start_s"] is None and member["radial_low_frequency_share_settled"] is None
