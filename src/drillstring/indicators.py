"""Indicators of a dynamic map, defined once for every reader.

The figure notebooks (through :mod:`drillstring.map_analysis`), the manuscript's claim table
(:mod:`drillstring.report`) and the identification study (:mod:`drillstring.identification`) all
take their shares of severe, backward-whirl and contact points and their *stick-slip corner* from
here, so one claim has one number wherever it is reported.
"""

from __future__ import annotations

import math
from typing import Any, Mapping

import numpy as np

__all__ = ["stick_slip_corner", "fraction", "map_statistics", "severe_onset", "onset_trend", "severe_zone_recedes",
           "probability_class_masks"]


def stick_slip_corner(wob, rpm) -> np.ndarray:
    """Grid points at or above the median weight on bit and at or below the median top speed.

    The quarter of a (W_ob, top speed) map where the dissertation places the severe stick-slip zone
    (Sec. 5.3.3); shape ``(len(wob), len(rpm))``, indexing ``[W_ob, rpm]``.
    """
    wob, rpm = np.asarray(wob, dtype=float), np.asarray(rpm, dtype=float)
    W, R = np.meshgrid(wob, rpm, indexing="ij")
    return (W >= np.median(wob)) & (R <= np.median(rpm))


def fraction(mask: np.ndarray, where: np.ndarray | None = None) -> float:
    """Share of True in ``mask`` over ``where`` (all points when None; NaN when ``where`` is empty)."""
    mask = np.asarray(mask, bool)
    where = np.ones_like(mask, bool) if where is None else np.asarray(where, bool)
    return float(mask[where].mean()) if where.any() else float("nan")


def map_statistics(wob, rpm, severe, backward_whirl, contact, diverged) -> dict[str, float | int]:
    """Shares of a dynamic map's points, with diverged points left out of the corner shares.

    ``severe``, ``backward_whirl``, ``contact`` and ``diverged`` are the map's integer flags,
    ``(len(wob), len(rpm))``: 1 for yes, 0 for no, negative where the flag is undefined (a diverged
    run). A share is NaN where its reference set is empty.
    """
    severe, backward_whirl, contact, diverged = (np.asarray(a) for a in (severe, backward_whirl, contact, diverged))
    corner = stick_slip_corner(wob, rpm)
    is_severe = severe == 1
    valid = diverged == 0
    return {
        "points": int(severe.size),
        "severe_fraction": fraction(is_severe, severe >= 0),
        "backward_whirl_fraction": fraction(backward_whirl == 1, backward_whirl >= 0),
        "contact_fraction": fraction(contact == 1, contact >= 0),
        "diverged_fraction": fraction(diverged == 1),
        "diverged": int(np.sum(diverged == 1)),
        "severe_fraction_in_corner": fraction(is_severe, corner & valid),
        "severe_fraction_outside_corner": fraction(is_severe, ~corner & valid),
        "share_of_severe_points_in_corner": fraction(corner, is_severe),
    }


def severe_onset(wob, rpm, severe) -> dict[float, float | None]:
    """For each top speed (rpm), the lightest weight on bit (kN) with a severe point (flag 1), None if none."""
    wob, severe = np.asarray(wob), np.asarray(severe)
    onset = {}
    for j, r in enumerate(rpm):
        rows = np.flatnonzero(severe[:, j] == 1)
        onset[float(r)] = float(wob[rows[0]]) if rows.size else None
    return onset


def onset_trend(onset: Mapping[float, float | None]) -> dict[str, Any] | None:
    """Whether the onset W_ob of :func:`severe_onset` never falls as the top speed grows.

    Returns None with fewer than two speeds that have an onset; otherwise ``rising`` (bool) and
    the first and last ``(rpm, W_ob)`` with an onset.
    """
    found = [(r, w) for r, w in onset.items() if w is not None]
    if len(found) < 2:
        return None
    return {"rising": all(b[1] >= a[1] for a, b in zip(found, found[1:])), "first": found[0], "last": found[-1]}


def severe_zone_recedes(onset: Mapping[float, float | None]) -> bool | None:
    """Whether the severe zone shrinks as the top speed rises (Sec. 5.3.3), from :func:`severe_onset`.

    A speed without a severe point has its onset above the grid (+inf).  True when the onset, taken
    in the order of increasing speed, never falls and rises at least once; a zone that is severe at
    every speed from the same W_ob does not shrink.  None when no point of the map is severe.
    """
    values = [math.inf if w is None else float(w) for _, w in sorted(onset.items())]
    if not values or all(math.isinf(v) for v in values):
        return None
    steps = list(zip(values, values[1:]))
    return all(b >= a for a, b in steps) and any(b > a for a, b in steps)


def probability_class_masks(p) -> dict[str, np.ndarray]:
    """Where no run (``never``, P = 0), every run (``always``, P = 1) or some runs (``mixed``, 0 < P < 1)
    show the phenomenon; a point without a valid run (P NaN) is in none of the three."""
    p = np.asarray(p, dtype=float)
    with np.errstate(invalid="ignore"):
        return {"never": p == 0, "always": p == 1, "mixed": (p > 0) & (p < 1)}
