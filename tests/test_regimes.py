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
