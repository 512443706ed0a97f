"""The analysis of the stored time histories (drillstring.history_analysis) on signals written by hand."""

import dataclasses

import numpy as np
import pytest

from drillstring import history_analysis as ha
from drillstring.config import load_model
from drillstring.damping import damping_model

T = np.arange(11) * 0.1  # 0 .. 1 s


def _run(radial, bit_speed, radial_ratio_max=None, regime=None, duration=1.0):
    radial = np.asarray(radial, float)
    return ha.Run(t=T, v=radial, w=np.zeros_like(radial), bit_speed=np.asarray(bit_speed, float),
                  radial_ratio_max=np.zeros_like(radial) if radial_ratio_max is None else np.asarray(radial_ratio_max),
                  regime=regime or {}, meta={"duration": duration}, wob_kN=100.0, rpm=60.0)


def test_windows_and_thinning():
    assert ha.steady_window(T, 1.0, 0.2).tolist() == [False] * 8 + [True] * 3  # t >= 0.8
    assert ha.shown_samples(T, 1.0, 0.3).sum() == 4 and ha.shown_samples(T, 1.0).all()
    assert ha.stride(2000) == 1 and ha.stride(2001) == 2 and ha.stride(10_000, limit=1000) == 10
    f, amp = ha.spectrum_band(np.array([-3.0, -1.0, 0.0, 1.0, 3.0]), np.arange(5.0), 1.5)
    assert f.tolist() == [-1.0, 0.0, 1.0] and amp.tolist() == [1.0, 2.0, 3.0]


def test_first_contact_and_settling():
    ratio = np.array([0.2, 0.5, 0.9, 1.0, 1.2, 0.8, 1.5, 0, 0, 0, 0])
    assert ha.first_contact_s(T, ratio) == pytest.approx(0.4)  # r > r_c first at t = 0.4 s (1.0 is not > 1)
    assert ha.first_contact_s(T, np.zeros(11)) is None
    omega = 10.0
    speed = np.full(11, omega)
    assert ha.bit_speed_settled_s(T, speed, omega) == 0.0
    speed[:4] = [0.0, 5.0, 12.0, 10.6]  # last sample outside +-5 % at t = 0.3 s
    assert ha.bit_speed_settled_s(T, speed, omega) == pytest.approx(0.4)
    speed[-1] = 11.0
    assert ha.bit_speed_settled_s(T, speed, omega) is None


def test_model_differences_of_two_hand_made_runs():
    a = _run(np.full(11, 0.01), np.full(11, 6.0))
    radial_b = np.full(11, 0.01)
    radial_b[6:] = [0.01005, 0.012, 0.011, 0.01, 0.01]  # 1 % of r_c = 0.1 mm is passed at t = 0.7 s
    bit_b = np.full(11, 6.0)
    bit_b[2] = 4.5
    b = _run(radial_b, bit_b)
    d = ha.model_differences(T, a, b, clearance=0.01, omega=6.0, detail=True)
    assert d["max_radial_difference_mm"] == pytest.approx(2.0)
    assert d["max_radial_difference_over_clearance"] == pytest.approx(0.2)
    assert d["rms_radial_difference_mm"] == pytest.approx(np.sqrt((0.05**2 + 2**2 + 1**2) / 11))
    assert d["max_bit_speed_difference_rad_s"] == pytest.approx(1.5)
    assert d["max_bit_speed_difference_over_omega"] == pytest.approx(0.25)
    assert d["max_bit_speed_difference_at_s"] == pytest.approx(0.2)
    assert d["radial_onset_s"] == pytest.approx(0.7)
    # the zoom: the dissertation's window where the run reaches it, else centred on the largest difference
    assert ha.zoom_window(T, a, b, 1.0, preferred=(0.2, 0.4)) == (0.2, 0.4)
    start, end = ha.zoom_window(T, a, b, 1.0)
    assert end - start == pytest.approx(2.0) and start == 0.0  # 20 output steps, kept inside the run
    short = dataclasses.replace(a, t=T[:6])
    span, t = ha.common_span(a, short)
    assert span == pytest.approx(0.5) and t.size == 6


def test_reduction_indicators_on_the_common_window():
    speed = np.linspace(4.0, 8.0, 11)  # over the last 20 % of 1 s: 7.2 .. 8.0 rad/s
    run = _run(np.zeros(11), speed, regime={"severity_index": 0.3, "whirl_frequency_hz": -1.0, "contact": False,
                                            "max_radial_over_clearance": 0.5})
    common = {"r": ha.Signals(run.radial, run.bit_speed)}
    fraction = load_model().analysis["steady_state_fraction"]
    assert fraction == 0.2  # the model file's steady window, the one the stored indicators cover
    ind = ha.reduction_indicators({"r": run}, common, T, 1.0, omega=6.0, steady_fraction=fraction)["r"]
    assert ind["severity_index"] == 0.3
    assert ind["severity_index_common_window"] == pytest.approx((8.0 - 7.2) / (2 * 6.0))
    assert ind["first_contact_any_node_s"] is None
    # the window follows the fraction: the last half of the span, 6.0 .. 8.0 rad/s
    half = ha.reduction_indicators({"r": run}, common, T, 1.0, omega=6.0, steady_fraction=0.5)["r"]
    assert half["severity_index_common_window"] == pytest.approx((8.0 - 6.0) / (2 * 6.0))


def test_lateral_damping_ratios_below_the_threshold():
    omega = 2 * np.pi * np.array([0.5, 2.0, 4.9, 6.0])
    params = load_model()
    ratios = ha.lateral_damping_ratios(params, omega, threshold_hz=5.0)
    assert set(ratios) == {"rayleigh", "adapted", "polynomial"}
    below = omega[:3]  # 0.5, 2.0 and 4.9 Hz; 6 Hz is above the threshold
    for law, xi in ratios.items():  # each law scaled with the first lateral frequency
        np.testing.assert_allclose(xi, damping_model(params, law, omega[0]).ratio(below), rtol=1e-12)
    # the Rayleigh law in closed form, 2 xi w = b_L1 + b_L2 w^2 (Eq. 4.5)
    c = damping_model(params, "rayleigh", omega[0]).dimensional_coefficients
    np.testing.assert_allclose(ratios["rayleigh"], (c["b_L1"] + c["b_L2"] * below**2) / (2 * below), rtol=1e-10)


def test_damping_summary_against_the_rayleigh_run():
    regime = {"severity_index": 0.1, "severe": False, "whirl_frequency_hz": 1.0, "backward_whirl": False,
              "contact": False, "max_radial_over_clearance": 0.3, "diverged": False}
    runs = {"rayleigh": _run(np.full(11, 0.002), np.full(11, 6.0), regime=regime),
            "adapted": _run(np.linspace(0.0, 0.01, 11), np.full(11, 5.0), regime=regime)}
    s = ha.damping_summary(runs, ha.steady_window(T, 1.0, 0.2))
    assert s["adapted"]["steady_radial_mean_mm"] == pytest.approx(9.0)  # 8, 9, 10 mm
    assert s["adapted"]["steady_radial_max_mm"] == pytest.approx(10.0)
    assert s["adapted"]["max_radial_difference_to_rayleigh_mm"] == pytest.approx(8.0)
    assert s["adapted"]["max_bit_speed_difference_to_rayleigh_rad_s"] == pytest.approx(1.0)


# ----------------------------------------------------------------- what sets a whirl spectrum's extent
def _modulated_whirl(f_w=-1.3, f_t=2.3, beta=0.05, duration=20.0, dt=0.01, extra=None):
    """A whirl line at f_w (Hz) whose phase the torsion modulates at f_t with index beta, and the bit speed."""
    t = np.arange(0.0, duration, dt)
    z = 1e-3 * np.exp(1j * (2 * np.pi * f_w * t + beta * np.sin(2 * np.pi * f_t * t)))
    if extra is not None:  # an independent line (f, amplitude relative to the carrier)
        z = z + 1e-3 * extra[1] * np.exp(2j * np.pi * extra[0] * t)
    bit_speed = 6.28 + 0.3 * np.sin(2 * np.pi * f_t * t)
    return t, z.real, z.imag, bit_speed


def test_whirl_extent_line_finds_the_torsional_side_line_at_the_bessel_level():
    from scipy.special import jv

    # J1/J0 = 1.5 %: above the 1 % level, and the Hann neighbours of the side line (half of it) below; the second
    # side lines (J2/J0 = 0.01 %) stay below too
    beta = 0.03
    t, v, w, bit = _modulated_whirl(beta=beta)
    line = ha.whirl_extent_line(t, v, w, bit, start=0.0)
    assert line["whirl_hz"] == pytest.approx(-1.3, abs=1e-9)
    assert line["torsional_hz"] == pytest.approx(2.3, abs=1e-9)
    # the outer side line f_w - f_t = -3.6 Hz sets the extent, not the inner one at +1.0 Hz
    assert line["extent_line_hz"] == pytest.approx(-3.6, abs=1e-9)
    assert line["torsional_sideband"] is True
    # on bin-centred lines the Hann window keeps each line's amplitude: the level is J1(beta) / J0(beta)
    assert line["extent_line_level"] == pytest.approx(jv(1, beta) / jv(0, beta), rel=1e-6)
    # the extent is the regimes' rule, read once: the same number as the regime record's extent
    from drillstring.regimes import whirl_extent_windowed

    assert line["extent_hz"] == float(whirl_extent_windowed(v, w, float(t[1] - t[0]))[0])


def test_whirl_extent_line_tells_an_independent_line_from_a_side_line():
    # no modulation, an unrelated line at -3.0 Hz at 1.5 % of the carrier: it sets the extent, and is no side line
    t, v, w, bit = _modulated_whirl(beta=0.0, extra=(-3.0, 0.015))
    line = ha.whirl_extent_line(t, v, w, bit, start=0.0)
    assert line["extent_line_hz"] == pytest.approx(-3.0, abs=1e-9)
    assert line["extent_line_level"] == pytest.approx(0.015, rel=1e-6)
    assert line["torsional_sideband"] is False
    # a side line below the level does not set the extent: beta = 0.01 gives J1/J0 = 0.5 % < 1 %, and the outermost
    # bin is the carrier's Hann neighbour (half the carrier) at -1.35 Hz
    t, v, w, bit = _modulated_whirl(beta=0.01)
    line = ha.whirl_extent_line(t, v, w, bit, start=0.0)
    assert line["extent_line_hz"] == pytest.approx(-1.35, abs=1e-9)
    assert line["extent_line_level"] == pytest.approx(0.5, rel=1e-3)
    assert line["torsional_sideband"] is False
