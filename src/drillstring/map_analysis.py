"""What is read from a dynamic map (Sec. 5.3.3; Figs. 5.14-5.16): one run per point of the W_ob x Omega grid.

The analysis behind the dynamic-map figures, as functions of the stored arrays; the family notebook
``notebooks/map.py`` calls them step by step and prints what they return, :mod:`drillstring.plots.maps`
draws, and :mod:`drillstring.report` takes the manuscript's map numbers from the same functions.
What a probability map adds (N runs with random damping per point) is in
:mod:`drillstring.probability_analysis`, the reading of the result files in :mod:`drillstring.results`.

* :func:`whirl_bin_hz`, :func:`rolling_ratios`, :func:`rolling_hz`, :func:`synchronous_hz`: the
  spectral bin of the steady window and the reference whirl lines (Eq. 5.4);
* :func:`dynamic_map_indicators`: the shares of :func:`drillstring.indicators.map_statistics` and
  the whirl classification (synchronous forward, rolling backward) as a :class:`MapIndicators`;
* :func:`severe_onset`, :func:`onset_trend` (from :mod:`drillstring.indicators`): the lightest severe W_ob per top speed;
* :func:`dynamic_text_map`: the map as characters;
* :func:`compare_maps`: where the flags of two maps differ;
* :func:`lateral_modes`: the lateral modes in the band of the map and the damping laws there;
* :func:`corner_grid`: the grid and its stick-slip corner, which a dynamic and a probability map share.

These are functions of arrays; no file is read here.  The gathered file is read into a
:class:`drillstring.results.DynamicMap`, whose ``summary`` and ``fields`` are these functions' results, and
the laws' shares per speed band (:data:`SPEED_BANDS`) are :func:`drillstring.results.map_band_shares`.
Frequencies in Hz, weights on bit in kN, top speeds in rpm.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any, Mapping

import numpy as np

from .damping import MODELS, damping_model
from .indicators import fraction, map_statistics, stick_slip_corner, onset_trend, severe_onset

__all__ = ["FLAGS", "COMPARED_KEYS", "corner_grid", "synchronous_hz", "whirl_bin_hz", "rolling_ratios", "rolling_hz",
           "MapIndicators", "dynamic_map_indicators", "severe_onset", "onset_trend", "point_character",
           "dynamic_text_map", "compare_maps", "LateralModes", "lateral_band_hz", "lateral_modes", "SPEED_BANDS"]

# The 0/1 flags of a dynamic map (-1 where the run diverged and the flag is unknown).
FLAGS = ("severe", "backward_whirl", "contact", "diverged")
# The statistics set side by side when one dynamic map is compared with another.
COMPARED_KEYS = ("severe_fraction", "backward_whirl_fraction", "contact_fraction", "diverged_fraction",
                 "severe_fraction_in_corner", "severe_fraction_outside_corner", "rolling_share_of_backward_whirl",
                 "mean_abs_backward_whirl_hz", "max_abs_whirl_hz")
SPEED_BANDS = ((40, 70), (75, 105), (110, 140))  # rpm: the bands of the damping models' claims


# --- the grid both kinds of map share ------------------------------------------------------------

def corner_grid(wob: np.ndarray, rpm: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The grid ``W, R`` (shape ``(wob.size, rpm.size)``) and its stick-slip corner
    (:func:`drillstring.indicators.stick_slip_corner`)."""
    W, R = np.meshgrid(wob, rpm, indexing="ij")
    return W, R, stick_slip_corner(wob, rpm)


def _mean_or_nan(a: np.ndarray) -> float:
    return float(np.mean(a)) if a.size else float("nan")


# --- dynamic maps: reference whirl lines ---------------------------------------------------------

def synchronous_hz(top_rpm) -> np.ndarray:
    """Frequency (Hz) of a forward whirl that follows the top drive, ``Omega / 2 pi``."""
    return np.asarray(top_rpm, dtype=float) / 60.0


def whirl_bin_hz(duration: float, steady_fraction: float, output_dt: float) -> float:
    """Bin of the whirl spectrum (Hz): one over the length of the recorded steady window.

    The window of a run of ``duration`` s is its last ``steady_fraction``, recorded every
    ``output_dt`` s, both ends included.
    """
    n_steady = int(round(steady_fraction * duration / output_dt)) + 1
    return 1.0 / (n_steady * output_dt)


def rolling_ratios(sections, hole: float) -> dict[str, float]:
    """``R_o / r_c`` of each BHA section: outer radius over radial clearance ``(D_hole - D_o) / 2`` (Eq. 5.4)."""
    return {s.name: (s.outer_diameter / 2) / ((hole - s.outer_diameter) / 2) for s in sections}


def rolling_hz(top_rpm, ratio: float) -> np.ndarray:
    """Frequency (Hz) of a backward whirl rolling without slip, ``-Omega R_o / (2 pi r_c)``, ``ratio = R_o / r_c``."""
    return -np.asarray(top_rpm, dtype=float) / 60.0 * ratio


# --- dynamic maps: indicators --------------------------------------------------------------------

@dataclass(frozen=True)
class MapIndicators:
    """What :func:`dynamic_map_indicators` reads from a dynamic map.

    Attributes
    ----------
    summary : dict
        Shares and means over the map (NaN where a selection is empty), see :func:`dynamic_map_indicators`.
    fields : dict
        2-D arrays over (W_ob, rpm): ``S``, ``f`` (Hz), the integer flags of :data:`FLAGS`, and the
        masks ``corner``, ``synchronous``, ``rolling``.
    """

    summary: dict[str, Any]
    fields: dict[str, np.ndarray]


def dynamic_map_indicators(wob, rpm, severity_index, whirl_hz, flags: Mapping[str, np.ndarray],
                           rolling_ratio: Mapping[str, float], bin_hz: float) -> MapIndicators:
    """The statistics of a dynamic map and its whirl classification.

    *Severe*, *backward whirl*, *contact* and *diverged* are the integer flags (1 yes, 0 no, -1
    unknown); the shares of :func:`drillstring.indicators.map_statistics` come first.  A forward
    whirl (``f > 0``) is *synchronous* when it lies within one bin of ``Omega / 2 pi``; a backward
    whirl (``f < 0``) is *rolling* when it lies within one bin of the rolling line of some section
    (``rolling_ratio``, section -> ``R_o / r_c``), and is counted for the section whose line is
    nearest.  Diverged points are left out of every whirl share.

    Parameters
    ----------
    wob, rpm : 1-D arrays
        The grid (kN, rpm).
    severity_index, whirl_hz : 2-D arrays ``(wob, rpm)``
        ``S`` (Eq. 5.2) and the signed dominant whirl frequency (Hz, Eq. 5.3), NaN where diverged.
    flags : mapping
        :data:`FLAGS` -> 2-D integer arrays.
    rolling_ratio : mapping
        Section -> ``R_o / r_c`` (:func:`rolling_ratios`).
    bin_hz : float
        The spectral bin (:func:`whirl_bin_hz`).

    Returns
    -------
    MapIndicators
    """
    S, f = np.asarray(severity_index, dtype=float), np.asarray(whirl_hz, dtype=float)
    flag = {k: np.asarray(flags[k]).astype(int) for k in FLAGS}
    W, R, corner = corner_grid(wob, rpm)
    severe, contact = flag["severe"] == 1, flag["contact"] == 1
    valid = flag["diverged"] == 0
    forward, backward = valid & (f > 0), valid & (f < 0)
    sections = list(rolling_ratio)
    distance = np.stack([np.abs(f - rolling_hz(R, rolling_ratio[s])) for s in sections])  # (section, W_ob, rpm)
    nearest = np.array(sections)[np.argmin(np.nan_to_num(distance, nan=np.inf), axis=0)]
    rolling = backward & (np.nanmin(np.where(np.isfinite(distance), distance, np.inf), axis=0) <= bin_hz)
    synchronous = forward & (np.abs(f - synchronous_hz(R)) <= bin_hz)
    common = map_statistics(wob, rpm, flag["severe"], flag["backward_whirl"], flag["contact"], flag["diverged"])
    common.pop("diverged")  # the count: the figures report the fraction
    summary = {
        **common,
        "mean_severity_outside_corner_with_contact": float(np.nanmean(S[~corner & valid & contact]))
        if (~corner & valid & contact).any() else float("nan"),
        "mean_severity_outside_corner_without_contact": float(np.nanmean(S[~corner & valid & ~contact]))
        if (~corner & valid & ~contact).any() else float("nan"),
        "synchronous_share_of_forward_whirl": fraction(synchronous, forward),
        "rolling_share_of_backward_whirl": fraction(rolling, backward),
        "rolling_section_counts": {s: int(np.sum(rolling & (nearest == s))) for s in sections},
        "backward_whirl_with_contact_share": fraction(contact, backward),
        "backward_share_of_severe_points": fraction(backward, severe),
        "mean_abs_backward_whirl_hz": _mean_or_nan(np.abs(f[backward])),
        "max_abs_whirl_hz": float(np.nanmax(np.abs(f))) if np.isfinite(f).any() else float("nan"),
        # distinct backward frequencies (in bins) at the same top speed, largest over the speeds
        "max_distinct_backward_frequencies_per_speed": int(max(
            (np.unique(np.round(f[backward[:, j], j] / bin_hz)).size for j in range(np.size(rpm))), default=0)),
    }
    fields = {"S": S, "f": f, **flag, "corner": corner, "synchronous": synchronous, "rolling": rolling}
    return MapIndicators(summary=summary, fields=fields)


def point_character(diverged: int, severe: int, backward_whirl: int, contact: int) -> str:
    """One map point as a character: ``x`` diverged, ``S`` severe, ``B``/``b`` backward whirl
    with/without wall contact, ``C``/``.`` forward whirl with/without."""
    if diverged == 1:
        return "x"
    if severe == 1:
        return "S"
    backward, touching = backward_whirl == 1, contact == 1
    return ("B" if touching else "b") if backward else ("C" if touching else ".")


def dynamic_text_map(fields: Mapping[str, np.ndarray]) -> list[str]:
    """One string of :func:`point_character` per weight on bit, lightest first."""
    n_wob, n_rpm = np.shape(fields["severe"])
    return ["".join(point_character(*(fields[k][i, j] for k in ("diverged", "severe", "backward_whirl", "contact")))
                    for j in range(n_rpm)) for i in range(n_wob)]


def compare_maps(fields: Mapping[str, np.ndarray], reference: Mapping[str, np.ndarray]) -> dict[str, Any]:
    """Where the flags of one dynamic map differ from those of ``reference`` (same grid), and by how much ``S`` moves.

    ``fields`` and ``reference`` are :attr:`MapIndicators.fields`.  Only the points where neither
    run diverged are compared.

    Returns
    -------
    dict
        Counts of changed ``severe``, ``backward_whirl`` and ``contact`` flags, of points that
        became or are no longer severe / backward, the number of points compared, and the median
        and largest ``|S - S_reference|`` (NaN when no point is compared).
    """
    ref = reference
    both = (fields["diverged"] == 0) & (ref["diverged"] == 0)
    changes = {k: int(np.sum(both & (fields[k] != ref[k]))) for k in ("severe", "backward_whirl", "contact")}
    dS = np.abs(fields["S"] - ref["S"])[both]
    changes["max_abs_severity_difference"] = float(dS.max()) if dS.size else float("nan")
    changes["median_abs_severity_difference"] = float(np.median(dS)) if dS.size else float("nan")
    changes["points_compared"] = int(both.sum())
    changes["became_severe"] = int(np.sum(both & (fields["severe"] == 1) & (ref["severe"] == 0)))
    changes["no_longer_severe"] = int(np.sum(both & (fields["severe"] == 0) & (ref["severe"] == 1)))
    changes["became_backward"] = int(np.sum(both & (fields["backward_whirl"] == 1) & (ref["backward_whirl"] == 0)))
    changes["no_longer_backward"] = int(np.sum(both & (fields["backward_whirl"] == 0) & (ref["backward_whirl"] == 1)))
    return changes


# --- dynamic maps: lateral modes in the band -----------------------------------------------------

@dataclass
class LateralModes:
    """Lateral natural frequencies (one plane) at the lightest and heaviest W_ob of a map, and the
    damping laws in the band of its top speeds and rolling whirls.

    Attributes
    ----------
    band_hz : tuple of float
        From the slowest synchronous whirl to the fastest whirl of the map, synchronous or rolling (Hz).
    omega : dict
        W_ob (kN) -> lateral natural frequencies (rad/s).
    in_band : dict
        W_ob (kN) -> mask of the modes inside ``band_hz``.
    shift : ndarray
        Relative change of the in-band modes (numbered at the lightest W_ob) from the lightest to the
        heaviest W_ob.
    damping_in_band : dict
        Per damping law, its smallest and largest damping ratio (%) over the in-band modes at the
        heaviest W_ob, and their ratio to the Rayleigh law.
    """

    band_hz: tuple[float, float]
    omega: dict[float, np.ndarray]
    in_band: dict[float, np.ndarray]
    shift: np.ndarray
    damping_in_band: dict[str, dict[str, float]]

    @property
    def light(self) -> float:
        return min(self.omega)

    @property
    def heavy(self) -> float:
        return max(self.omega)


def lateral_band_hz(rpm, rolling_ratio: Mapping[str, float]) -> tuple[float, float]:
    """From the slowest synchronous whirl to the fastest whirl of the grid, synchronous or rolling (Hz)."""
    rpm = np.asarray(rpm, dtype=float)
    return (rpm.min() / 60.0, max(rpm.max() / 60.0, max(rolling_ratio.values()) * rpm.max() / 60.0))


def lateral_modes(params, lateral: Mapping[float, np.ndarray], band_hz: tuple[float, float]) -> LateralModes:
    """The lateral modes of ``lateral`` (W_ob in kN -> natural frequencies in rad/s) inside ``band_hz``.

    The static axial load changes the geometric stiffness, so the lateral natural frequencies
    move with W_ob and tilt the resonance lines of the map.  The damping ratios of every law
    are taken at the in-band modes of the heaviest W_ob, made dimensional with its first
    lateral frequency (Eqs. 4.5, 4.9, 4.13).
    """
    lateral = dict(lateral)
    light, heavy = min(lateral), max(lateral)
    in_band = {w: (om / (2 * np.pi) >= band_hz[0]) & (om / (2 * np.pi) <= band_hz[1]) for w, om in lateral.items()}
    shift = lateral[heavy][in_band[light]] / lateral[light][in_band[light]] - 1.0
    omega_1 = lateral[heavy][0]
    om_band = lateral[heavy][in_band[heavy]]
    xi = {m: damping_model(params, m, float(omega_1)).ratio(om_band) for m in MODELS}
    damping_in_band = {}
    for m in MODELS:
        rel = xi[m] / xi["rayleigh"]
        damping_in_band[m] = {"xi_min_percent": 100 * float(xi[m].min()), "xi_max_percent": 100 * float(xi[m].max()),
                              "relative_to_rayleigh_min": float(rel.min()), "relative_to_rayleigh_max": float(rel.max())}
    return LateralModes(band_hz=band_hz, omega=lateral, in_band=in_band, shift=shift, damping_in_band=damping_in_band)
