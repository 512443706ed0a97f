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
