"""The analysis of the dynamic maps (drillstring.map_analysis), on grids small enough to count by hand."""

from types import SimpleNamespace

import numpy as np
import pytest

from drillstring import map_analysis as ma
from drillstring.config import load_model
from drillstring.damping import damping_model

WOB, RPM = [100.0, 220.0], [60.0, 120.0, 180.0]  # corner: W_ob 220 (row 1), speeds 60, 120 (columns 0, 1)


def _flags(severe, backward, contact, diverged):
    return {"severe": np.array(severe), "backward_whirl": np.array(backward), "contact": np.array(contact),
            "diverged": np.array(diverged)}


def test_whirl_bin_is_one_over_the_recorded_window():
    # 10 s, last 20 %: 2 s recorded every 0.5 s with both ends = 5 samples = 2.5 s
    assert ma.whirl_bin_hz(10.0, 0.2, 0.5) == pytest.approx(0.4)


def test_rolling_and_synchronous_lines():
    sections = [SimpleNamespace(name="a", outer_diameter=0.2), SimpleNamespace(name="b", outer_diameter=0.1)]
    ratio = ma.rolling_ratios(sections, hole=0.3)
    assert ratio == pytest.approx({"a": 0.1 / 0.05, "b": 0.05 / 0.1})
    assert ma.rolling_hz(120.0, ratio["a"]) == pytest.approx(-4.0)  # 2 Hz top speed x R_o / r_c = 2
    assert ma.synchronous_hz([60.0, 90.0]) == pytest.approx([1.0, 1.5])


def test_dynamic_map_indicators_counted_by_hand():
    # rolling lines (R_o / r_c = 1 and 2) at 60/120/180 rpm: -1/-2/-3 Hz and -2/-4/-6 Hz; synchronous 1/2/3 Hz
    f = np.array([[1.05, -2.0, 2.5],     # synchronous forward; rolling of both (nearest: a, first); forward, 0.5 off
                  [-1.95, np.nan, -5.0]])  # rolling b (-2 Hz); diverged; backward, 1 Hz from b's line: not rolling
    S = np.array([[0.1, 0.9, 0.2], [1.2, np.nan, 0.5]])
    flags = _flags([[0, 1, 0], [1, -1, 0]], [[0, 1, 0], [1, -1, 1]], [[0, 1, 1], [0, -1, 1]], [[0, 0, 0], [0, 1, 0]])
    ind = ma.dynamic_map_indicators(WOB, RPM, S, f, flags, {"a": 1.0, "b": 2.0}, bin_hz=0.1)
    s = ind.summary
    assert s["points"] == 6 and s["severe_fraction"] == pytest.approx(2 / 5)
    assert s["synchronous_share_of_forward_whirl"] == pytest.approx(1 / 2)  # of (0,0), (0,2)
    assert s["rolling_share_of_backward_whirl"] == pytest.approx(2 / 3)  # of (0,1), (1,0), (1,2)
    assert s["rolling_section_counts"] == {"a": 1, "b": 1}
    assert s["backward_whirl_with_contact_share"] == pytest.approx(2 / 3)
    assert s["backward_share_of_severe_points"] == pytest.approx(1.0)
    assert s["mean_abs_backward_whirl_hz"] == pytest.approx((2.0 + 1.95 + 5.0) / 3)
    assert s["max_abs_whirl_hz"] == pytest.approx(5.0)
    # outside the corner (row 0 and (1,2)): contact at (0,1), (0,2), (1,2); none at (0,0)
    assert s["mean_severity_outside_corner_with_contact"] == pytest.approx((0.9 + 0.2 + 0.5) / 3)
    assert s["mean_severity_outside_corner_without_contact"] == pytest.approx(0.1)
    assert s["max_distinct_backward_frequencies_per_speed"] == 1
    assert ind.fields["rolling"].tolist() == [[False, True, False], [True, False, False]]
    assert ind.fields["synchronous"].tolist() == [[True, False, False], [False, False, False]]


def test_text_map_and_comparison():
    # severe_onset / onset_trend are drillstring.indicators' (re-exported here): test_indicators.py reads them
    fields = _flags([[0, 1, -1], [0, 0, 0]], [[1, 0, -1], [1, 0, 0]], [[1, 0, -1], [0, 1, 0]], [[0, 0, 1], [0, 0, 0]])
    assert ma.dynamic_text_map(fields) == ["BSx", "bC."]
    other = {**fields, "severe": np.array([[1, 0, -1], [0, 0, 0]])}
    fields["S"], other["S"] = np.array([[0.5, 1.0, np.nan], [0.1, 0.2, 0.3]]), np.array([[0.9, 0.7, np.nan],
                                                                                        [0.1, 0.2, 0.3]])
    changes = ma.compare_maps(other, fields)
    assert changes["points_compared"] == 5 and changes["severe"] == 2
    assert changes["became_severe"] == 1 and changes["no_longer_severe"] == 1 and changes["backward_whirl"] == 0
    assert changes["max_abs_severity_difference"] == pytest.approx(0.4)
    assert changes["median_abs_severity_difference"] == pytest.approx(0.0)


def test_lateral_modes_in_the_band():
    params = load_model()
    two_pi = 2 * np.pi
    lateral = {100.0: two_pi * np.array([0.5, 1.0, 2.0, 4.0]), 220.0: two_pi * np.array([0.5, 1.1, 2.2, 4.0])}
    band = ma.lateral_band_hz(RPM, {"a": 1.2})  # 1 Hz to 1.2 x 3 Hz
    assert band == pytest.approx((1.0, 3.6))
    lat = ma.lateral_modes(params, lateral, band)
    assert lat.in_band[100.0].tolist() == [False, True, True, False] and lat.heavy == 220.0
    np.testing.assert_allclose(lat.shift, [0.1, 0.1])
    # the laws at the in-band modes of the heavy W_ob (1.1 and 2.2 Hz), made dimensional with its first mode
    om_band, omega_1 = two_pi * np.array([1.1, 2.2]), two_pi * 0.5
    xi_rayleigh = damping_model(params, "rayleigh", omega_1).ratio(om_band)
    for law in ("adapted", "polynomial"):
        rel = damping_model(params, law, omega_1).ratio(om_band) / xi_rayleigh
        d = lat.damping_in_band[law]
        assert d["relative_to_rayleigh_min"] == pytest.approx(rel.min(), rel=1e-12)
        assert d["relative_to_rayleigh_max"] == pytest.approx(rel.max(), rel=1e-12)
        assert d["relative_to_rayleigh_min"] < d["relative_to_rayleigh_max"]  # two distinct modes, two ratios
    # the Rayleigh law in closed form, 2 xi w = b_L1 + b_L2 w^2 (Eq. 4.5)
    c = damping_model(params, "rayleigh", omega_1).dimensional_coefficients
    xi = (c["b_L1"] + c["b_L2"] * om_band**2) / (2 * om_band)
    ray = lat.damping_in_band["rayleigh"]
    assert ray["xi_min_percent"] == pytest.approx(100 * xi.min())
    assert ray["xi_max_percent"] == pytest.approx(100 * xi.max())
