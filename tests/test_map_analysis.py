"""The analysis of the dynamic and the probability maps (drillstring.map_analysis), on grids small
enough to count by hand."""

from types import SimpleNamespace

import numpy as np
import pytest

from drillstring import map_analysis as ma
from drillstring.config import load_model
from drillstring.stochastic import wilson_interval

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


def test_onset_text_map_and_comparison():
    severe = np.array([[0, 0, 0], [1, 1, 0], [1, 1, 1]])
    onset = ma.severe_onset([20.0, 120.0, 220.0], RPM, severe)
    assert onset == {60.0: 120.0, 120.0: 120.0, 180.0: 220.0}
    assert ma.onset_trend(onset) == {"rising": True, "first": (60.0, 120.0), "last": (180.0, 220.0)}
    assert ma.onset_trend({60.0: None, 120.0: 100.0}) is None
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


def test_probability_classes_and_text_map():
    p = np.array([[0.0, 0.3, 1.0], [np.nan, 1.0, 0.95]])
    known = np.isfinite(p)
    assert ma.probability_classes(p, known) == {"never": 1, "always": 2, "mixed": 2, "unknown": 1}
    assert ma.probability_text_map(p, np.zeros_like(p)) == ["00 30 X0", "-0 X0 90"]


def test_probability_map_statistics_counted_by_hand():
    # two runs per point; S and the flags per run, (wob, rpm, sample)
    severe = np.array([[[0, 0], [0, 1], [0, 0]], [[1, 1], [1, 0], [0, 0]]])
    backward = np.array([[[0, 0], [1, 1], [0, 1]], [[1, 0], [0, 0], [0, 0]]])
    contact = np.array([[[0, 0], [1, 1], [0, 0]], [[0, 0], [0, 1], [0, 0]]])
    diverged = np.zeros_like(severe)
    S = np.array([[[0.1, 0.2], [0.5, 0.9], [0.1, 0.1]], [[1.0, 1.4], [0.9, 0.3], [0.2, 0.4]]])
    rms = np.ones_like(S)
    valid = np.full((2, 3), 2)
    p_s, p_b, p_c = severe.mean(-1), backward.mean(-1), contact.mean(-1)
    half = {"severe": np.full((2, 3), 0.2), "backward": np.full((2, 3), 0.3)}
    runs = {"severity_index": S, "radial_rms": rms, "severe": severe, "backward_whirl": backward, "contact": contact,
            "diverged": diverged}
    s = ma.probability_map_statistics(WOB, RPM, valid, p_s, p_b, p_c, runs, half)
    assert s["severe"] == {"never": 3, "always": 1, "mixed": 2, "unknown": 0}
    assert s["mean_p_severe_in_corner"] == pytest.approx((1.0 + 0.5) / 2)
    assert s["mean_p_severe_outside_corner"] == pytest.approx((0 + 0.5 + 0) / 4)
    assert s["share_of_always_severe_points_in_corner"] == pytest.approx(1.0)
    assert s["mean_p_backward_with_contact"] == pytest.approx((1.0 + 0.0) / 2)  # points (0,1) and (1,1)
    assert s["p_backward_given_severe_run"] == pytest.approx(2 / 4)  # severe runs: (0,1,1), (1,0,0), (1,0,1), (1,1,0)
    assert s["p_backward_given_not_severe_run"] == pytest.approx(2 / 8)
    # outside the corner: (0, *), (1, 2); runs with contact (0,1,0), (0,1,1): one severe
    assert s["p_severe_given_contact_run_outside_corner"] == pytest.approx(1 / 2)
    assert s["p_severe_given_no_contact_run_outside_corner"] == pytest.approx(0.0)
    assert s["median_spread_of_S_over_runs"] == pytest.approx(np.median([0.1, 0.4, 0.0, 0.4, 0.6, 0.2]))
    assert s["largest_spread_of_S_over_runs"] == pytest.approx(0.6)
    assert s["median_cv_of_radial_rms"] == 0.0 and s["largest_wilson_half_width"] == 0.3


def test_wilson_limits_and_interval_checks():
    z = ma.Z95
    lim = ma.wilson_limits(10)
    assert lim["upper_bound_at_share_0"] == pytest.approx(z**2 / (10 + z**2))
    assert lim["lower_bound_at_share_1"] == pytest.approx(10 / (10 + z**2))
    # at p = 1/2 the Wilson half-width is z sqrt(1/(4n) + z^2/(4 n^2)) / (1 + z^2/n)
    assert lim["half_width_at_share_half"] == pytest.approx(z * np.sqrt(1 / 40 + z**2 / 400) / (1 + z**2 / 10))
    count, valid = np.array([0, 3, 5]), np.array([5, 5, 0])
    p = np.array([0.0, 0.6, np.nan])
    lo, hi = wilson_interval(count, valid)
    good = ma.interval_checks(count, valid, p, lo, hi)
    assert good["shares_consistent"] and good["bounds_reproduced"]
    assert good["half_width_max"] == pytest.approx(np.nanmax((hi - lo) / 2))
    bad = ma.interval_checks(count, valid, np.array([0.0, 0.5, np.nan]), lo, hi + 0.01)
    assert not bad["shares_consistent"] and not bad["bounds_reproduced"]


def test_lateral_modes_in_the_band():
    params = load_model()
    two_pi = 2 * np.pi
    lateral = {100.0: two_pi * np.array([0.5, 1.0, 2.0, 4.0]), 220.0: two_pi * np.array([0.5, 1.1, 2.2, 4.0])}
    band = ma.lateral_band_hz(RPM, {"a": 1.2})  # 1 Hz to 1.2 x 3 Hz
    assert band == pytest.approx((1.0, 3.6))
    lat = ma.lateral_modes(params, lateral, band)
    assert lat.in_band[100.0].tolist() == [False, True, True, False] and lat.heavy == 220.0
    np.testing.assert_allclose(lat.shift, [0.1, 0.1])
    ray = lat.damping_in_band["rayleigh"]
    assert ray["relative_to_rayleigh_min"] == ray["relative_to_rayleigh_max"] == 1.0
