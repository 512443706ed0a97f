"""The analysis of the stored FRF bands (drillstring.frf_analysis) on bands written by hand."""

import numpy as np
import pytest

from drillstring import frf_analysis as fa
from drillstring.config import load_model
from drillstring.damping import damping_model

F = np.array([1.0, 1.5, 2.0, 2.5, 2.8])


def _bands(prop, nonprop, bellos_inman, deterministic):
    band = {(0.3, "prop"): prop, (0.3, "nonprop"): nonprop, (0.3, "nonprop_bellos_inman"): bellos_inman}
    meta = {"wob_kN": 100.0, "summary": {"rayleigh/0.3": {"bellos_inman_max_relative_error": 0.01,
                                                          "nonprop_vs_prop_max_band_gap": 0.5}}}
    return fa.FrfBands(damping="rayleigh", frequency_hz=F, dispersions=[0.3], samples=2, modes=3,
                       deterministic=np.asarray(deterministic, float), band=band, meta=meta, profile_name="test")


def test_gap_and_band_summary():
    ones = np.ones(5)
    prop = (ones, 2 * ones)
    nonprop = (np.array([1.0, 0.9, 1.0, 1.0, 1.0]), np.array([2.0, 2.0, 3.0, 2.0, 2.2]))
    bands = _bands(prop, nonprop, (nonprop[0], 1.1 * nonprop[1]), [1, 3, 1, 4, 2])
    np.testing.assert_allclose(bands.gap(0.3), [0.0, 0.1, 0.5, 0.0, 0.1])
    s = fa.band_summary(bands)["0.3"]
    assert s["nonprop_vs_prop_max_band_gap"] == 0.5  # the workflow's stored summary is kept
    assert s["bellos_inman_envelope_max_relative_error"] == pytest.approx(0.1)
    assert s["max_gap_either_edge"] == pytest.approx(0.5) and s["max_gap_at_hz"] == 2.0
    w = s["by_window"]
    assert w["below 1.8 Hz"]["max_gap"] == pytest.approx(0.1) and w["below 1.8 Hz"]["at_hz"] == 1.5
    assert w["1.8-2.2 Hz"]["mean_width_nonprop"] == pytest.approx(2.0)  # 3 / 1 - 1
    assert w["2.6-3 Hz"]["mean_width_prop"] == pytest.approx(1.0)


def test_peaks_and_dips():
    peaks, dips = fa.peaks_and_dips(np.array([0.0, 2.0, 1.0, 3.0, 0.0]))
    assert peaks.tolist() == [1, 3] and dips.tolist() == [2]


def _modes(f_hz, xi):
    omega = 2 * np.pi * np.asarray(f_hz, float)
    return fa.ModesInBand(omega=omega, in_band=np.ones(omega.size, bool), xi=np.asarray(xi, float),
                          relative_to_rayleigh=np.ones(omega.size))


def test_grid_resolution_and_close_pairs():
    # modes at 1.5 and 2.6 Hz with xi = 0.01: half-power bandwidths 0.03 and 0.052 Hz
    modes = _modes([1.5, 2.6], [0.01, 0.01])
    ones = np.ones(5)
    bands = _bands((ones, ones), (ones, ones), (ones, ones), [1, 5, 1, 4, 2])
    r = fa.grid_resolution(bands, modes)
    assert r["modes_in_band"] == 2 and r["half_power_bandwidth_hz_min"] == pytest.approx(0.03)
    assert r["modes_with_a_grid_point_within_half_bandwidth"] == 1  # 1.5 on the grid; 2.6 is 0.1 Hz off
    assert r["highest_sampled_peak_hz"] == 1.5 and r["its_distance_in_half_bandwidths"] == pytest.approx(0.0)
    assert r["single_mode_estimate_of_sampled_over_true_peak"] == pytest.approx(1.0)
    # half-power bands [1.485, 1.515] and [2.574, 2.626] Hz: one grid point (1.5) and none
    assert r["points_per_half_power_band_min"] == 0 and r["points_per_half_power_band_median"] == 0.5
    assert r["modes_with_fewer_than_5_points_per_half_power_band"] == 2
    # spacing 1.1 Hz over the mean bandwidth 0.041 Hz: far apart; 1.5 Hz splits the pair to "above"
    np.testing.assert_allclose(modes.overlap, [1.1 / 0.041])
    assert fa.close_mode_pairs(modes) == {"below": {"close": 0, "pairs": 0}, "above": {"close": 0, "pairs": 1}}
    close = _modes([1.0, 1.01, 1.02], [0.01, 0.01, 0.01])  # spacing 0.01 Hz, bandwidths 0.02 Hz
    assert fa.close_mode_pairs(close) == {"below": {"close": 2, "pairs": 2}, "above": {"close": 0, "pairs": 0}}


def test_gap_location_on_peaks_and_dips():
    ones = np.ones(5)
    nonprop = (ones, np.array([1.0, 1.1, 1.5, 1.2, 1.0]))
    bands = _bands((ones, ones), nonprop, nonprop, [1, 5, 1, 4, 2])  # peaks at 1.5, 2.5 Hz; dip at 2.0 Hz
    where = fa.gap_location(bands, _modes([1.5, 2.6], [0.01, 0.01]))["0.3"]
    assert where["max_gap_on_peaks"] == pytest.approx(0.2) and where["at_peak_hz"] == 2.5
    assert where["max_gap_on_dips"] == pytest.approx(0.5) and where["largest_gap_point_is_a_dip"]
    assert where["largest_gap_point_response_m"] == 1.0
    # 2.0 Hz lies 0.5 Hz from the mode at 1.5 Hz (half bandwidth 0.015 Hz)
    assert where["largest_gap_point_distance_to_nearest_mode_in_half_bandwidths"] == pytest.approx(0.5 / 0.015)


def test_modes_in_band_of_the_adapted_law_relative_to_rayleigh():
    params = load_model()
    omega = 2 * np.pi * np.array([0.2, 0.6, 1.2, 3.5])
    modes = fa.modes_in_band(params, "adapted", omega, np.array([0.5, 3.0]))
    assert modes.in_band.tolist() == [False, True, True, False]
    w_in = omega[1:3]
    expected = (damping_model(params, "adapted", omega[0]).ratio(w_in)
                / damping_model(params, "rayleigh", omega[0]).ratio(w_in))
    np.testing.assert_allclose(modes.relative_to_rayleigh, expected, rtol=1e-12)
    # the same ratio from the dimensional laws (Eqs. 4.5, 4.9): xi = (b_L1/w + b_L2 w)/2, (beta_1/w + beta_2 sqrt(w))/2
    ray = damping_model(params, "rayleigh", omega[0]).dimensional_coefficients
    ada = damping_model(params, "adapted", omega[0]).dimensional_coefficients
    xi_ray = 0.5 * (ray["b_L1"] / w_in + ray["b_L2"] * w_in)
    xi_ada = 0.5 * (ada["beta_1"] / w_in + ada["beta_2"] * np.sqrt(w_in))
    np.testing.assert_allclose(modes.xi, xi_ada, rtol=1e-10)
    np.testing.assert_allclose(modes.relative_to_rayleigh, xi_ada / xi_ray, rtol=1e-10)
    assert not np.allclose(modes.relative_to_rayleigh, 1.0)  # the two laws differ between the reference points
    # halfway between the two in-band modes (0.6 and 1.2 Hz): the mean of their ratios
    assert modes.relative_to_rayleigh_at(0.9) == pytest.approx(0.5 * (expected[0] + expected[1]))
