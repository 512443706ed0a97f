"""The analysis of the probability maps (drillstring.probability_analysis), on grids small enough to count
by hand."""

import numpy as np
import pytest

from drillstring import probability_analysis as pa
from drillstring.stochastic import Z95, wilson_interval

WOB, RPM = [100.0, 220.0], [60.0, 120.0, 180.0]  # corner: W_ob 220 (row 1), speeds 60, 120 (columns 0, 1)


def test_the_95_percent_quantile_is_that_of_the_normal_law():
    from statistics import NormalDist

    assert Z95 == pytest.approx(NormalDist().inv_cdf(0.975), abs=1e-12)


def test_probability_classes_and_text_map():
    p = np.array([[0.0, 0.3, 1.0], [np.nan, 1.0, 0.95]])
    known = np.isfinite(p)
    assert pa.probability_classes(p, known) == {"never": 1, "always": 2, "mixed": 2, "unknown": 1}
    masks = pa.probability_class_masks(p)  # a point without a valid run (NaN) is in no class
    assert masks["never"].tolist() == [[True, False, False], [False, False, False]]
    assert masks["always"].tolist() == [[False, False, True], [False, True, False]]
    assert masks["mixed"].tolist() == [[False, True, False], [False, False, True]]
    assert pa.probability_text_map(p, np.zeros_like(p)) == ["00 30 X0", "-0 X0 90"]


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
    s = pa.probability_map_statistics(WOB, RPM, valid, p_s, p_b, p_c, runs, half)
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
    z = Z95
    lim = pa.wilson_limits(10)
    assert lim["upper_bound_at_share_0"] == pytest.approx(z**2 / (10 + z**2))
    assert lim["lower_bound_at_share_1"] == pytest.approx(10 / (10 + z**2))
    # at p = 1/2 the Wilson half-width is z sqrt(1/(4n) + z^2/(4 n^2)) / (1 + z^2/n)
    assert lim["half_width_at_share_half"] == pytest.approx(z * np.sqrt(1 / 40 + z**2 / 400) / (1 + z**2 / 10))
    count, valid = np.array([0, 3, 5]), np.array([5, 5, 0])
    p = np.array([0.0, 0.6, np.nan])
    lo, hi = wilson_interval(count, valid)
    good = pa.interval_checks(count, valid, p, lo, hi)
    assert good["shares_consistent"] and good["bounds_reproduced"]
    assert good["half_width_max"] == pytest.approx(np.nanmax((hi - lo) / 2))
    bad = pa.interval_checks(count, valid, np.array([0.0, 0.5, np.nan]), lo, hi + 0.01)
    assert not bad["shares_consistent"] and not bad["bounds_reproduced"]
