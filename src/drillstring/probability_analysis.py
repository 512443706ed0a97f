"""What is read from a probability map (Sec. 5.4.3; Figs. 5.22-5.24): N runs with random lateral damping
at every point of the W_ob x Omega grid.

The analysis behind the probability-map figures, as functions of the stored arrays; the family
notebook ``notebooks/probability_map.py`` calls them step by step and prints what they return,
:mod:`drillstring.plots.maps` draws, and :mod:`drillstring.report` takes the manuscript's numbers
from the same functions.  The grid, its stick-slip corner and the flags are those of a dynamic map
(:mod:`drillstring.map_analysis`).

* :func:`wilson_half_width`, :func:`interval_checks`, :func:`wilson_limits`: the 95 % Wilson
  intervals, whether the stored ones are reproduced, and what N runs allow at all;
* :func:`probability_classes` (on :func:`drillstring.indicators.probability_class_masks`): the points where no run, every run
  or some runs show a phenomenon (never / always / mixed);
* :func:`probability_map_statistics`: the classes, the stick-slip corner, per-run conditional
  shares, spread over the runs;
* :func:`probability_text_map`.

These are functions of arrays; no file is read here.  The gathered file is read into a
:class:`drillstring.results.ProbabilityMap`, whose ``summary`` is these functions' result, and the laws'
mean probabilities per speed band are :func:`drillstring.results.probability_band_means`.  Weights on bit
in kN, top speeds in rpm.
"""

from __future__ import annotations

import warnings
from typing import Any, Mapping

import numpy as np

from .indicators import fraction, probability_class_masks
from .map_analysis import corner_grid
from .stochastic import Z95, wilson_interval

__all__ = ["wilson_half_width", "interval_checks", "wilson_limits", "probability_classes",
           "probability_map_statistics", "probability_text_map"]


def wilson_half_width(low, high) -> np.ndarray:
    """Half-width of an interval from its bounds (NaN stays NaN)."""
    return 0.5 * (np.asarray(high, dtype=float) - np.asarray(low, dtype=float))


def interval_checks(count, valid, p, low, high) -> dict[str, Any]:
    """Whether the stored share ``p`` equals ``count / valid`` and the stored bounds ``low``, ``high``
    are those of :func:`drillstring.stochastic.wilson_interval`; and the range of the half-widths.

    NaN (no valid run) must stand at the same points in the stored and the recomputed arrays.
    """
    valid = np.asarray(valid)
    lo, hi = wilson_interval(count, valid)
    consistent = np.allclose(np.nan_to_num(p, nan=-1),
                             np.nan_to_num(np.where(valid > 0, count / np.maximum(valid, 1), np.nan), nan=-1))
    stored = np.nan_to_num(low, nan=-1), np.nan_to_num(high, nan=-1)
    reproduced = (np.allclose(stored[0], np.nan_to_num(lo, nan=-1))
                  and np.allclose(stored[1], np.nan_to_num(hi, nan=-1)))
    half = wilson_half_width(low, high)
    return {"shares_consistent": bool(consistent), "bounds_reproduced": bool(reproduced),
            "half_width_min": float(np.nanmin(half)), "half_width_max": float(np.nanmax(half))}


def wilson_limits(n: int) -> dict[str, float]:
    """What ``n`` runs allow at all: the upper bound of the interval of a share 0 (and by symmetry the
    lower bound of a share 1), and the half-width at a share 0.5, for ``n`` and for 50 runs."""
    z = Z95
    return {"upper_bound_at_share_0": z**2 / (n + z**2), "lower_bound_at_share_1": n / (n + z**2),
            "half_width_at_share_half": 0.5 * float(np.diff(wilson_interval(n / 2, n))[0]),
            "half_width_at_share_half_of_50_runs": 0.5 * float(np.diff(wilson_interval(25, 50))[0])}


def probability_classes(p, known) -> dict[str, int]:
    """The number of points of each :func:`probability_class_masks` class among the ``known`` points (at
    least one valid run); ``unknown`` the others."""
    known = np.asarray(known, bool)
    masks = probability_class_masks(p)
    return {**{c: int(np.sum(known & masks[c])) for c in ("never", "always", "mixed")}, "unknown": int(np.sum(~known))}


def _nan_or(reduce, a) -> float:
    return float(reduce(a)) if np.isfinite(a).any() else float("nan")


def probability_map_statistics(wob, rpm, valid, p_severe, p_backward, p_contact, runs: Mapping[str, np.ndarray],
                               half_width: Mapping[str, np.ndarray]) -> dict[str, Any]:
    """The statistics of a probability map (NaN where a selection is empty).

    Parameters
    ----------
    wob, rpm : 1-D arrays
        The grid (kN, rpm).
    valid : 2-D array
        Valid (not diverged) runs per point.
    p_severe, p_backward, p_contact : 2-D arrays
        Shares of the valid runs, NaN where no run is valid.
    runs : mapping
        The per-run arrays ``(wob, rpm, sample)``: ``severity_index`` and ``radial_rms`` (NaN where
        diverged), and the integer flags ``severe``, ``backward_whirl``, ``contact``, ``diverged``.
    half_width : mapping
        ``severe``, ``backward`` -> half-widths of the 95 % Wilson intervals (:func:`wilson_half_width`).

    Returns
    -------
    dict
        ``points``; ``severe`` and ``backward``, the :func:`probability_classes`; the mean P(severe)
        in and outside the stick-slip corner and the share of always-severe points in it; the mean
        P(backward) where some run touches the wall and where none does; per run, P(backward |
        severe or not) and, outside the corner, P(severe | contact or not); the median and largest
        spread (max - min) of ``S`` over the runs of a point; the median coefficient of variation of
        the steady radial RMS over them; and the largest Wilson half-width of either share.
    """
    W, R, corner = corner_grid(wob, rpm)
    known = np.asarray(valid) > 0

    def mean_over(a, where):
        return float(np.nanmean(a[where])) if np.any(where & np.isfinite(a)) else float("nan")

    S_runs, rms_runs = runs["severity_index"], runs["radial_rms"]
    severe_runs, backward_runs = runs["severe"] == 1, runs["backward_whirl"] == 1
    contact_runs, ok_runs = runs["contact"] == 1, runs["diverged"] == 0
    n_runs = np.shape(S_runs)[-1]
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", RuntimeWarning)
        S_spread = np.nanmax(S_runs, axis=-1) - np.nanmin(S_runs, axis=-1)
        rms_cv = (np.nanstd(rms_runs, axis=-1, ddof=1) / np.nanmean(rms_runs, axis=-1) if n_runs > 1
                  else np.full(W.shape, np.nan))
    outside = ~corner[..., None]
    with np.errstate(invalid="ignore"):
        return {
            "points": int(W.size),
            "severe": probability_classes(p_severe, known), "backward": probability_classes(p_backward, known),
            "mean_p_severe_in_corner": mean_over(p_severe, corner & known),
            "mean_p_severe_outside_corner": mean_over(p_severe, ~corner & known),
            "share_of_always_severe_points_in_corner": fraction(corner, known & (p_severe == 1)),
            "mean_p_backward_with_contact": mean_over(p_backward, known & (p_contact > 0)),
            "mean_p_backward_without_contact": mean_over(p_backward, known & (p_contact == 0)),
            "p_backward_given_severe_run": fraction(backward_runs, ok_runs & severe_runs),
            "p_backward_given_not_severe_run": fraction(backward_runs, ok_runs & ~severe_runs),
            "p_severe_given_contact_run_outside_corner": fraction(severe_runs, ok_runs & contact_runs & outside),
            "p_severe_given_no_contact_run_outside_corner": fraction(severe_runs, ok_runs & ~contact_runs & outside),
            "median_spread_of_S_over_runs": _nan_or(np.nanmedian, S_spread),
            "largest_spread_of_S_over_runs": _nan_or(np.nanmax, S_spread),
            "median_cv_of_radial_rms": _nan_or(np.nanmedian, rms_cv),
            "largest_wilson_half_width": float(np.nanmax([np.nanmax(half_width["severe"]),
                                                          np.nanmax(half_width["backward"])])),
        }


def probability_text_map(p_severe, p_backward) -> list[str]:
    """Per W_ob (lightest first) the points as ``P(severe)P(backward)`` in tenths (``0``-``9``,
    ``X`` for 1, ``-`` where no run is valid)."""
    def tenth(p):
        return "-" if not np.isfinite(p) else ("X" if p >= 1 else str(int(np.floor(10 * p))))

    p_severe, p_backward = np.asarray(p_severe, dtype=float), np.asarray(p_backward, dtype=float)
    return [" ".join(f"{tenth(p_severe[i, j])}{tenth(p_backward[i, j])}" for j in range(p_severe.shape[1]))
            for i in range(p_severe.shape[0])]
