"""The map indicators: one definition for figures, manuscript and identification."""

import numpy as np
import pytest

from drillstring.indicators import fraction, map_statistics, onset_trend, severe_onset, stick_slip_corner


def test_stick_slip_corner_is_the_heavy_slow_quarter():
    corner = stick_slip_corner([20, 120, 220], [40, 90, 140])
    assert corner.tolist() == [[False, False, False], [True, True, False], [True, True, False]]


def test_map_statistics_counted_by_hand():
    # 3 x 3 grid, one diverged point (flags -1) inside the corner
    wob, rpm = [20, 120, 220], [40, 90, 140]
    severe = np.array([[0, 0, 0], [1, -1, 0], [1, 0, 1]])
    backward = np.array([[0, 1, 0], [0, -1, 0], [1, 0, 0]])
    contact = np.array([[0, 0, 0], [0, -1, 0], [1, 0, 0]])
    diverged = np.array([[0, 0, 0], [0, 1, 0], [0, 0, 0]])
    s = map_statistics(wob, rpm, severe, backward, contact, diverged)
    assert s["points"] == 9 and s["diverged"] == 1
    assert s["severe_fraction"] == pytest.approx(3 / 8)  # the diverged point has no severity
    assert s["backward_whirl_fraction"] == pytest.approx(2 / 8)
    assert s["contact_fraction"] == pytest.approx(1 / 8)
    assert s["diverged_fraction"] == pytest.approx(1 / 9)
    # corner = (1,0), (1,1), (2,0), (2,1); (1,1) diverged: severe at 2 of the 3 valid corner points
    assert s["severe_fraction_in_corner"] == pytest.approx(2 / 3)
    assert s["severe_fraction_outside_corner"] == pytest.approx(1 / 5)
    assert s["share_of_severe_points_in_corner"] == pytest.approx(2 / 3)


def test_fraction_of_an_empty_set_is_nan():
    assert np.isnan(fraction(np.zeros(3, bool), np.zeros(3, bool)))
    assert fraction(np.array([True, False])) == 0.5


def test_severe_onset_and_its_trend_read_by_hand():
    """Columns are top speeds: the onset is the lightest W_ob flagged 1 (a diverged -1 is not severe)."""
    wob, rpm = [100, 160, 220], [40, 70, 100]
    severe = np.array([[0, 0, 0], [1, -1, 0], [1, 1, 0]])
    onset = severe_onset(wob, rpm, severe)
    assert onset == {40.0: 160.0, 70.0: 220.0, 100.0: None}
    assert onset_trend(onset) == {"rising": True, "first": (40.0, 160.0), "last": (70.0, 220.0)}
    assert onset_trend({40.0: 220.0, 70.0: 160.0, 100.0: 190.0})["rising"] is False
    assert onset_trend({40.0: 160.0, 70.0: None}) is None  # one speed with an onset: no trend


def test_the_severe_zone_recedes_only_when_its_onset_rises():
    from drillstring.indicators import severe_zone_recedes

    assert severe_zone_recedes({40.0: 100.0, 70.0: 160.0, 100.0: None}) is True
    assert severe_zone_recedes({40.0: 100.0, 70.0: 100.0}) is False  # flat: severe at every speed alike
    assert severe_zone_recedes({40.0: None, 70.0: None, 100.0: 120.0}) is False  # severe only when fast
    assert severe_zone_recedes({40.0: 160.0, 70.0: 100.0}) is False
    assert severe_zone_recedes({100.0: None, 40.0: 100.0}) is True  # read in the order of speed
    assert severe_zone_recedes({40.0: None, 70.0: None}) is None
