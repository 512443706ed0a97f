"""Dynamic maps and probability maps over weight on bit x top speed (Figs. 5.14-5.16, 5.22-5.24).

The two family notebooks (``notebooks/map.py``, ``notebooks/probability_map.py``; one
member per lateral damping law) read the same kind of gathered map (netCDF from
:mod:`drillstring.maps`), reduce it to the same statistics and draw the same panels;
only the law and the prose differ.  The readers take the file the figure's job declares
(``ctx.input(...)``).  This module
holds that shared part:

* :func:`read_dynamic_map` gives a :class:`DynamicMap` (Sec. 5.3.3, Figs. 5.14-5.16):
  severity index ``S`` (Eq. 5.2) and dominant whirl frequency (Eq. 5.3) per point,
  the statistics the dissertation reads from them, and :func:`draw_dynamic_map`;
* :func:`lateral_modes_in_band` places the lateral natural frequencies in the band
  of the top speeds and compares the three damping laws there;
* :func:`read_probability_map` gives a :class:`ProbabilityMap` (Sec. 5.4.3,
  Figs. 5.22-5.24): shares of severe and backward-whirl runs over the random
  damping samples, with their Wilson intervals, and :func:`draw_probability_map`.

The ``describe*`` methods return the lines a notebook prints, so that the numbers
it shows stay next to the prose that explains them.  Frequencies are in Hz, weights
on bit in kN, top speeds in rpm.
"""

from __future__ import annotations

import json
import warnings
from dataclasses import dataclass
from functools import cached_property
from pathlib import Path
from typing import Any

import matplotlib.pyplot as plt
import numpy as np
import xarray as xr
from matplotlib.cm import ScalarMappable
from matplotlib.colors import Normalize
from matplotlib.lines import Line2D

from .. import figures
from ..damping import MODELS, damping_model
from ..fem import DrillString
from ..indicators import fraction, map_statistics, stick_slip_corner
from ..stochastic import wilson_interval

__all__ = ["DAMPING_LABELS", "FLAGS", "COMPARED_KEYS", "fraction", "percent", "listed", "no_nan",
           "stick_slip_corner", "corner_grid", "synchronous_hz", "load_map", "GridMap", "DynamicMap", "read_dynamic_map",
           "LateralModes", "lateral_modes_in_band", "compare_maps", "describe_comparison", "draw_dynamic_map",
           "dynamic_map_data", "ProbabilityMap", "read_probability_map", "draw_probability_map"]

# How the figures name the three lateral damping laws of chapter 4.
from . import DAMPING_LABELS  # noqa: E402  (one naming for every figure)
# The 0/1 flags of a dynamic map (-1 where the run diverged and the flag is unknown).
FLAGS = ("severe", "backward_whirl", "contact", "diverged")
# The statistics set side by side when one dynamic map is compared with another.
COMPARED_KEYS = ("severe_fraction", "backward_whirl_fraction", "contact_fraction", "diverged_fraction",
                 "severe_fraction_in_corner", "severe_fraction_outside_corner", "rolling_share_of_backward_whirl",
                 "mean_abs_backward_whirl_hz", "max_abs_whirl_hz")
_Z95 = 1.959963984540054  # the normal quantile of a 95 % interval (wilson_interval's default)


# --- small helpers shared by both kinds of map ---------------------------------------------------

def percent(share: float, digits: int = 1) -> str:
    """A share as ``"12.3 %"``, or ``"n/a"`` when it is undefined (NaN)."""
    return "n/a" if not np.isfinite(share) else f"{100 * share:.{digits}f} %"


def listed(a) -> list[list[float | None]]:
    """2-D array as nested lists, NaN as None (valid JSON)."""
    return [[None if not np.isfinite(v) else float(v) for v in row] for row in np.asarray(a, dtype=float)]


def no_nan(node):
    """The same summary with NaN (an empty selection) written as None, at any depth of dicts."""
    if isinstance(node, dict):
        return {k: no_nan(v) for k, v in node.items()}
    return None if isinstance(node, float) and not np.isfinite(node) else node


def corner_grid(wob: np.ndarray, rpm: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The grid ``W, R`` (shape ``(wob.size, rpm.size)``) and its stick-slip corner
    (:func:`drillstring.indicators.stick_slip_corner`)."""
    W, R = np.meshgrid(wob, rpm, indexing="ij")
    return W, R, stick_slip_corner(wob, rpm)


def synchronous_hz(top_rpm) -> np.ndarray:
    """Frequency (Hz) of a forward whirl that follows the top drive, ``Omega / 2 pi``."""
    return np.asarray(top_rpm, dtype=float) / 60.0


def _cell_edges(x, default_step: float) -> np.ndarray:
    """Cell edges around the grid values (works for one value too)."""
    x = np.asarray(x, dtype=float)
    if x.size == 1:
        return np.array([x[0] - default_step / 2, x[0] + default_step / 2])
    mid = 0.5 * (x[1:] + x[:-1])
    return np.concatenate([[x[0] - (mid[0] - x[0])], mid, [x[-1] + (x[-1] - mid[-1])]])


def _masked(a) -> np.ma.MaskedArray:
    """A NaN-aware copy for plotting."""
    return np.ma.masked_invalid(np.asarray(a, dtype=float))


# --- dynamic maps (Sec. 5.3.3, Figs. 5.14-5.16) --------------------------------------------------

def load_map(ctx: figures.FigureContext, damping: str, path: Path) -> xr.Dataset:
    """The gathered dynamic map of one damping law, ``maps/map_<damping>.nc``, with its provenance.

    Warns when the file was made with other parameters or another ``maps`` section of the
    profile (other sections may change freely), and prints where it comes from.

    Parameters
    ----------
    ctx : FigureContext
        The figure's context (results folder, parameters, profile).
    damping : str
        ``"rayleigh"``, ``"adapted"`` or ``"polynomial"``.
    path : Path
        The gathered map, as the figure's job declares it (``ctx.input(...)``).

    Returns
    -------
    xarray.Dataset
        2-D variables over ``(wob, rpm)`` (:data:`drillstring.maps.VARIABLES`), loaded into memory.
    """
    with xr.open_dataset(path, engine="h5netcdf") as ds:
        ds = ds.sel(damping=damping).load()
    rerun = f"rerun `drillstring map --damping {damping} --profile {ctx.profile_name}`"
    if ds.attrs.get("parameter_hash") != ctx.params.hash:
        warnings.warn(f"{path} was made with parameter_hash {ds.attrs.get('parameter_hash')}, the current one is "
                      f"{ctx.params.hash}; {rerun}")
    if json.loads(ds.attrs["profile_document"])["maps"] != ctx.profile.document["maps"]:
        warnings.warn(f"{path} was made with another maps section of profile {ctx.profile_name}; {rerun}")
    print(f"{path.name}: code {ds.attrs.get('code_version')}, created {ds.attrs.get('created')}, "
          f"parameters {ds.attrs.get('parameter_hash')}")
    return ds


@dataclass
class GridMap:
    """What a dynamic map and a probability map share: one damping law over the W_ob x Omega grid.

    Attributes
    ----------
    damping : str
        The lateral damping law.
    dataset : xarray.Dataset
        The gathered map, variables over ``(wob, rpm)`` (and ``sample`` for the per-run arrays).
    threshold : float
        Severity threshold on ``S`` (0.8).
    profile_name : str
        The workflow profile, for the figure title.
    """

    damping: str
    dataset: xr.Dataset
    threshold: float
    profile_name: str

    @property
    def label(self) -> str:
        """The law as the figures name it (:data:`DAMPING_LABELS`)."""
        return DAMPING_LABELS[self.damping]

    @property
    def wob(self) -> np.ndarray:
        """Weights on bit of the grid (kN)."""
        return self.dataset["wob"].values

    @property
    def rpm(self) -> np.ndarray:
        """Top speeds of the grid (rpm)."""
        return self.dataset["rpm"].values

    @property
    def duration(self) -> float:
        """Simulated time per run (s)."""
        return float(self.dataset.attrs["duration_s"])


@dataclass
class DynamicMap(GridMap):
    """One dynamic map (a lateral damping law over the W_ob x Omega grid) and what is read from it.

    Besides the attributes of :class:`GridMap`:

    Attributes
    ----------
    sections : list
        The BHA sections of Table 5.1 (:class:`drillstring.config.Section`), whose rolling
        whirl lines the map is compared with.
    hole : float
        Borehole diameter (m).
    steady_fraction : float
        Share of each run taken as its steady window (0.2).
    """

    sections: list
    hole: float
    steady_fraction: float

    @property
    def bin_hz(self) -> float:
        """Bin of the whirl spectrum (Hz): one over the length of the recorded steady window."""
        output_dt = json.loads(self.dataset.attrs["profile_document"])["maps"]["output_interval"]["value"]
        n_steady = int(round(self.steady_fraction * self.duration / output_dt)) + 1
        return 1.0 / (n_steady * output_dt)

    @cached_property
    def rolling_ratio(self) -> dict[str, float]:
        """``R_o / r_c`` of each BHA section: outer radius over radial clearance (Eq. 5.4)."""
        return {s.name: (s.outer_diameter / 2) / ((self.hole - s.outer_diameter) / 2) for s in self.sections}

    def rolling_hz(self, top_rpm, section: str) -> np.ndarray:
        """Frequency (Hz) of the backward whirl of ``section`` rolling without slip, ``-Omega R_o / (2 pi r_c)``."""
        return -np.asarray(top_rpm, dtype=float) / 60.0 * self.rolling_ratio[section]

    def describe_grid(self) -> str:
        """One line: the grid, the run length and the whirl bin of this profile."""
        wob, rpm, duration = self.wob, self.rpm, self.duration
        return (f"profile {self.profile_name}: {wob.size} W_ob x {rpm.size} top speeds = {wob.size * rpm.size} points, "
                f"W_ob {wob.min():g}-{wob.max():g} kN, {rpm.min():g}-{rpm.max():g} rpm; {duration:g} s per point "
                f"(the dissertation: 100 s), steady window {self.steady_fraction * duration:g} s, "
                f"whirl bin {self.bin_hz:.3f} Hz")

    def describe_whirl_lines(self) -> str:
        """The reference whirl frequencies at the slowest and fastest top speed: rolling per section, synchronous."""
        rpm, hole = self.rpm, self.hole
        lines = []
        for s in self.sections:
            ratio = self.rolling_ratio[s.name]
            lines.append(f"{s.name}: D_o = {1e3 * s.outer_diameter:.1f} mm, R_o = {1e3 * s.outer_diameter / 2:.1f} mm, "
                         f"r_c = {1e3 * (hole - s.outer_diameter) / 2:.1f} mm, R_o/r_c = {ratio:.3f}; "
                         f"rolling whirl at {rpm.min():g} / {rpm.max():g} rpm: "
                         f"{-rpm.min() / 60 * ratio:+.3f} / {-rpm.max() / 60 * ratio:+.3f} Hz")
        lines.append(f"synchronous forward whirl: {rpm.min() / 60:.3f} / {rpm.max() / 60:.3f} Hz")
        return "\n".join(lines)

    @cached_property
    def _indicators(self) -> tuple[dict[str, Any], dict[str, np.ndarray]]:
        ds, wob, rpm, bin_hz = self.dataset, self.wob, self.rpm, self.bin_hz
        S = ds["severity_index"].values
        f = ds["whirl_frequency_hz"].values
        flag = {k: ds[k].values.astype(int) for k in FLAGS}
        W, R, corner = corner_grid(wob, rpm)
        severe, contact = flag["severe"] == 1, flag["contact"] == 1
        valid = flag["diverged"] == 0
        forward, backward = valid & (f > 0), valid & (f < 0)
        sections = list(self.rolling_ratio)
        distance = np.stack([np.abs(f - self.rolling_hz(R, s)) for s in sections])  # (section, W_ob, rpm)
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
            "mean_abs_backward_whirl_hz": float(np.mean(np.abs(f[backward]))) if backward.any() else float("nan"),
            "max_abs_whirl_hz": float(np.nanmax(np.abs(f))) if np.isfinite(f).any() else float("nan"),
            # distinct backward frequencies (in bins) at the same top speed, largest over the speeds
            "max_distinct_backward_frequencies_per_speed": int(max(
                (np.unique(np.round(f[backward[:, j], j] / bin_hz)).size for j in range(rpm.size)), default=0)),
        }
        fields = {"S": S, "f": f, **flag, "corner": corner, "synchronous": synchronous, "rolling": rolling}
        return summary, fields

    @property
    def summary(self) -> dict[str, Any]:
        """Fractions of the flags (over the points where they are known) and the whirl classification.

        *Severe* is ``S > 0.8``; the *corner* is :func:`stick_slip_corner`; a forward whirl is
        *synchronous*, and a backward whirl *rolling*, when it lies within one spectral bin of
        that line.  NaN where a selection is empty.
        """
        return self._indicators[0]

    @property
    def fields(self) -> dict[str, np.ndarray]:
        """2-D arrays over (W_ob, rpm): ``S``, ``f`` (Hz), the integer flags, and the masks
        ``corner``, ``synchronous``, ``rolling``."""
        return self._indicators[1]

    def describe_statistics(self) -> str:
        """The map statistics of :attr:`summary`, as printed lines."""
        s = self.summary
        return "\n".join([
            f"{self.label}: {s['points']} points",
            f"  severe (S > {self.threshold:g}) {percent(s['severe_fraction'], 1)}, "
            f"backward whirl {percent(s['backward_whirl_fraction'], 1)}, "
            f"contact {percent(s['contact_fraction'], 1)}, diverged {percent(s['diverged_fraction'], 1)}",
            f"  severe in the stick-slip corner {percent(s['severe_fraction_in_corner'], 1)} of its points, "
            f"outside it {percent(s['severe_fraction_outside_corner'], 1)}; "
            f"{percent(s['share_of_severe_points_in_corner'], 0)} of the severe points lie in the corner",
            f"  outside the corner, mean S with contact {s['mean_severity_outside_corner_with_contact']:.3f}, "
            f"without {s['mean_severity_outside_corner_without_contact']:.3f}",
            f"  forward whirl within one bin of synchronous: {percent(s['synchronous_share_of_forward_whirl'], 0)}; "
            f"backward whirl within one bin of a rolling line: {percent(s['rolling_share_of_backward_whirl'], 0)} "
            f"(nearest section: {s['rolling_section_counts']}); backward whirl with contact "
            f"{percent(s['backward_whirl_with_contact_share'], 0)}; severe points with backward whirl "
            f"{percent(s['backward_share_of_severe_points'], 0)}",
            f"  mean |f| of backward whirl {s['mean_abs_backward_whirl_hz']:.3f} Hz, "
            f"largest |f| {s['max_abs_whirl_hz']:.3f} Hz; up to "
            f"{s['max_distinct_backward_frequencies_per_speed']} distinct backward frequencies at one top speed",
        ])

    @cached_property
    def severe_onset(self) -> dict[float, float | None]:
        """For each top speed (rpm), the lightest weight on bit (kN) with a severe point, None if there is none."""
        onset = {}
        for j, r in enumerate(self.rpm):
            rows = np.flatnonzero(self.fields["severe"][:, j] == 1)
            onset[float(r)] = float(self.wob[rows[0]]) if rows.size else None
        return onset

    def describe_onset(self) -> str:
        """The onset W_ob per top speed, and whether it rises with the top speed."""
        onset = self.severe_onset
        lines = ["lightest severe W_ob (kN) per top speed: "
                 + ", ".join(f"{r:g} rpm: {'-' if w is None else f'{w:g}'}" for r, w in onset.items())]
        found = [(r, w) for r, w in onset.items() if w is not None]
        if len(found) >= 2:
            rising = all(b[1] >= a[1] for a, b in zip(found, found[1:]))
            lines.append(f"the onset {'rises' if rising else 'does not rise monotonically'} with the top speed "
                         f"({found[0][1]:g} kN at {found[0][0]:g} rpm, {found[-1][1]:g} kN at {found[-1][0]:g} rpm)")
        return "\n".join(lines)

    def character(self, i: int, j: int) -> str:
        """The point (W_ob index i, rpm index j) as one character: ``x`` diverged, ``S`` severe,
        ``B``/``b`` backward whirl with/without wall contact, ``C``/``.`` forward whirl with/without."""
        fields = self.fields
        if fields["diverged"][i, j] == 1:
            return "x"
        if fields["severe"][i, j] == 1:
            return "S"
        backward, contact = fields["backward_whirl"][i, j] == 1, fields["contact"][i, j] == 1
        return ("B" if contact else "b") if backward else ("C" if contact else ".")

    @cached_property
    def text_map(self) -> list[str]:
        """One string of :meth:`character` per weight on bit, lightest first."""
        return ["".join(self.character(i, j) for j in range(self.rpm.size)) for i in range(self.wob.size)]

    def describe_text_map(self) -> str:
        """:attr:`text_map` with the heaviest weight on bit on top, like the figure."""
        wob, rpm = self.wob, self.rpm
        lines = ["W_ob (kN) | top speed " + f"{rpm.min():g} ... {rpm.max():g} rpm"]
        for i in range(wob.size - 1, -1, -1):
            lines.append(f"{wob[i]:9g} | " + " ".join(self.text_map[i]))
        return "\n".join(lines)


def read_dynamic_map(ctx: figures.FigureContext, damping: str, path: Path) -> DynamicMap:
    """Load the dynamic map of ``damping`` (:func:`load_map`) with what is needed to read it.

    Parameters
    ----------
    ctx : FigureContext
        The figure's context.
    damping : str
        ``"rayleigh"``, ``"adapted"`` or ``"polynomial"``.
    path : Path
        ``maps/map_<damping>.nc``, as the figure's job declares it (``ctx.input(...)``).

    Returns
    -------
    DynamicMap
    """
    return DynamicMap(damping=damping, dataset=load_map(ctx, damping, path),
                      sections=list(ctx.params.sections[1:]),  # Table 5.1: the first is the drill pipe
                      hole=ctx.params.borehole_diameter, threshold=ctx.params.analysis["severity_threshold"],
                      steady_fraction=ctx.params.analysis["steady_state_fraction"], profile_name=ctx.profile_name)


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

    def describe(self) -> str:
        """How many modes lie in the band, how far they move with W_ob, and each law's damping there."""
        light, heavy, in_band, shift = self.light, self.heavy, self.in_band, self.shift
        lines = [f"lateral modes (one plane) between {self.band_hz[0]:.2f} and {self.band_hz[1]:.2f} Hz: "
                 f"{int(in_band[light].sum())} at {light:g} kN, {int(in_band[heavy].sum())} at {heavy:g} kN; "
                 f"the same mode numbers move by {100 * np.median(shift):+.1f} % (median; {100 * shift.min():+.1f} "
                 f"to {100 * shift.max():+.1f} %) from {light:g} to {heavy:g} kN"]
        for m, d in self.damping_in_band.items():
            lines.append(f"{m:10s} at {heavy:g} kN: xi = {d['xi_min_percent']:.3f}..{d['xi_max_percent']:.3f} % "
                         f"in the band, {d['relative_to_rayleigh_min']:.3f}..{d['relative_to_rayleigh_max']:.3f} x Rayleigh")
        return "\n".join(lines)


def lateral_modes_in_band(ctx: figures.FigureContext, the_map: DynamicMap) -> LateralModes:
    """Modal analysis (lateral family ``y``) at the lightest and heaviest W_ob of ``the_map``.

    The static axial load changes the geometric stiffness, so the lateral natural frequencies
    move with W_ob and tilt the resonance lines of the map.  The damping ratios of every law
    are taken at the in-band modes of the heaviest W_ob, made dimensional with its first
    lateral frequency (Eqs. 4.5, 4.9, 4.13).

    Parameters
    ----------
    ctx : FigureContext
        The figure's context (parameters, simulation mesh of the profile).
    the_map : DynamicMap

    Returns
    -------
    LateralModes
    """
    wob, rpm = the_map.wob, the_map.rpm
    band_hz = (rpm.min() / 60.0, max(rpm.max() / 60.0, max(the_map.rolling_ratio.values()) * rpm.max() / 60.0))
    lateral = {}
    for w in sorted({float(wob.min()), float(wob.max())}):
        lateral[w] = ctx.modal(DrillString(ctx.params, ctx.profile["mesh.simulation"], w * 1e3)).families["y"].omega
    light, heavy = min(lateral), max(lateral)
    in_band = {w: (om / (2 * np.pi) >= band_hz[0]) & (om / (2 * np.pi) <= band_hz[1]) for w, om in lateral.items()}
    shift = lateral[heavy][in_band[light]] / lateral[light][in_band[light]] - 1.0
    omega_1 = lateral[heavy][0]
    om_band = lateral[heavy][in_band[heavy]]
    xi = {m: damping_model(ctx.params, m, float(omega_1)).ratio(om_band) for m in MODELS}
    damping_in_band = {}
    for m in MODELS:
        rel = xi[m] / xi["rayleigh"]
        damping_in_band[m] = {"xi_min_percent": 100 * float(xi[m].min()), "xi_max_percent": 100 * float(xi[m].max()),
                              "relative_to_rayleigh_min": float(rel.min()), "relative_to_rayleigh_max": float(rel.max())}
    return LateralModes(band_hz=band_hz, omega=lateral, in_band=in_band, shift=shift, damping_in_band=damping_in_band)


def compare_maps(the_map: DynamicMap, reference: DynamicMap) -> dict[str, Any]:
    """Where the flags of ``the_map`` differ from those of ``reference`` (same grid), and by how much ``S`` moves.

    Only the points where neither run diverged are compared.

    Returns
    -------
    dict
        Counts of changed ``severe``, ``backward_whirl`` and ``contact`` flags, of points that
        became or are no longer severe / backward, the number of points compared, and the median
        and largest ``|S - S_reference|`` (NaN when no point is compared).
    """
    fields, ref = the_map.fields, reference.fields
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


def describe_comparison(the_map: DynamicMap, reference: DynamicMap, changes: dict[str, Any]) -> str:
    """The statistics of :data:`COMPARED_KEYS` side by side, and the changed flags of :func:`compare_maps`."""
    lines = [f"{'':42s} {the_map.damping:>11s} {reference.damping:>11s}"]
    for k in COMPARED_KEYS:
        lines.append(f"{k:42s} {the_map.summary[k]:11.3f} {reference.summary[k]:11.3f}")
    lines.append(f"of {changes['points_compared']} points run by both: severe flag changes at {changes['severe']} "
                 f"(+{changes['became_severe']} / -{changes['no_longer_severe']}), backward whirl at "
                 f"{changes['backward_whirl']} (+{changes['became_backward']} / -{changes['no_longer_backward']}), "
                 f"contact at {changes['contact']}; |S - S_{reference.damping}| median "
                 f"{changes['median_abs_severity_difference']:.3f}, max {changes['max_abs_severity_difference']:.3f}")
    return "\n".join(lines)


def draw_dynamic_map(the_map: DynamicMap):
    """The three panels of Figs. 5.14-5.16.

    (a) Severity index ``S`` with the ``S`` = 0.8 contour (and the severe points marked on a
    coarse grid); (b) dominant whirl frequency, red forward and blue backward, dots where a node
    touches the wall; diverged points grey with a cross in both; (c) the whirl frequencies against
    the top speed, one colour per W_ob row (shifted sideways a little), with the synchronous line
    and the rolling lines of the BHA sections (Eq. 5.4).

    Returns
    -------
    matplotlib.figure.Figure
        15.5 x 6 in.
    """
    wob, rpm, threshold, bin_hz = the_map.wob, the_map.rpm, the_map.threshold, the_map.bin_hz
    fields = the_map.fields
    S, f_whirl = fields["S"], fields["f"]
    fig = plt.figure(figsize=(15.5, 6.0))
    grid_spec = fig.add_gridspec(1, 3, width_ratios=[1.0, 1.0, 0.95])
    ax_s, ax_f, ax_c = (fig.add_subplot(grid_spec[0, k]) for k in range(3))
    diverged = fields["diverged"] == 1
    Wg, Rg = np.meshgrid(wob, rpm, indexing="ij")

    # (a) severity index
    cmap_s = plt.get_cmap("viridis").copy()
    cmap_s.set_bad("0.8")
    s_top = max(1.0, float(np.nanmax(S))) if np.isfinite(S).any() else 1.0
    mesh_s = ax_s.pcolormesh(rpm, wob, _masked(S), shading="nearest", cmap=cmap_s, vmin=0.0, vmax=s_top)
    bar_s = fig.colorbar(mesh_s, ax=ax_s, pad=0.02)
    bar_s.set_label("severity index $S$ (-)")
    bar_s.ax.axhline(threshold, color="#d62728", lw=1.5, ls="--")
    handles_s = []
    finite = np.isfinite(S)
    if wob.size >= 2 and rpm.size >= 2 and finite.any() and np.nanmin(S) < threshold < np.nanmax(S):
        ax_s.contour(rpm, wob, _masked(S), levels=[threshold], colors="#d62728", linewidths=1.8, linestyles="--")
        handles_s.append(Line2D([], [], color="#d62728", ls="--", lw=1.8, label=f"$S$ = {threshold:g}"))
    if (fields["severe"] == 1).any() and (min(wob.size, rpm.size) < 6 or not handles_s):
        # a contour on a coarse grid can shrink to nothing: mark the severe points as well
        ax_s.plot(Rg[fields["severe"] == 1], Wg[fields["severe"] == 1], "+", color="#d62728", ms=10, mew=1.8)
        handles_s.append(Line2D([], [], color="#d62728", marker="+", ls="none", ms=10, mew=1.8,
                                label=f"$S$ > {threshold:g}"))
    if not handles_s:
        handles_s.append(Line2D([], [], ls="none", label=f"no point with $S$ > {threshold:g}"))

    # (b) dominant whirl frequency, diverging colours centred on zero
    cmap_f = plt.get_cmap("RdBu_r").copy()
    cmap_f.set_bad("0.8")
    f_lim = float(np.nanmax(np.abs(f_whirl))) if np.isfinite(f_whirl).any() else bin_hz
    f_lim = max(f_lim, bin_hz)
    mesh_f = ax_f.pcolormesh(rpm, wob, _masked(f_whirl), shading="nearest", cmap=cmap_f, vmin=-f_lim, vmax=f_lim)
    bar_f = fig.colorbar(mesh_f, ax=ax_f, pad=0.02)
    bar_f.set_label("dominant whirl frequency (Hz)\n< 0 backward, > 0 forward")
    touching = fields["contact"] == 1
    ax_f.plot(Rg[touching], Wg[touching], "k.", ms=3)
    handles_f = [Line2D([], [], color="k", marker=".", ls="none", ms=4, label="wall contact")]

    for ax, handles in ((ax_s, handles_s), (ax_f, handles_f)):
        if diverged.any():
            ax.plot(Rg[diverged], Wg[diverged], "kx", ms=7, mew=1.5)
            handles.append(Line2D([], [], color="k", marker="x", ls="none", ms=7, label="diverged"))
        ax.set_xlabel(r"top speed $\Omega$ (rpm)")
        ax.set_ylabel("weight on bit $W_{ob}$ (kN)")
        ax.grid(False)
        if handles:
            ax.legend(handles=handles, loc="upper center", bbox_to_anchor=(0.5, -0.14), ncols=len(handles),
                      fontsize=8)
    ax_s.set_title("torsional severity index")
    ax_f.set_title("whirl frequency at the observation node")

    # (c) whirl frequency against the top speed, one colour per W_ob row, with the reference lines
    step = float(np.min(np.diff(rpm))) if rpm.size > 1 else 10.0
    offsets = (np.arange(wob.size) - (wob.size - 1) / 2) * (0.5 * step / max(wob.size, 1))
    norm = Normalize(vmin=wob.min(), vmax=wob.max() if wob.max() > wob.min() else wob.min() + 1.0)
    cmap_w = plt.get_cmap("cividis")
    for i in range(wob.size):
        colour = cmap_w(norm(wob[i]))
        ok = np.isfinite(f_whirl[i])
        for contact, face in ((True, colour), (False, "none")):
            pick = ok & (touching[i] == contact)
            ax_c.scatter(rpm[pick] + offsets[i], f_whirl[i, pick], s=18, facecolors=face, edgecolors=[colour],
                         linewidths=1.0, zorder=3)
    line_rpm = np.linspace(rpm.min() - 0.5 * step, rpm.max() + 0.5 * step, 50)
    ax_c.plot(line_rpm, synchronous_hz(line_rpm), color="C1", lw=1.4, label=r"synchronous $\Omega/2\pi$")
    for k, s in enumerate(the_map.rolling_ratio):
        ax_c.plot(line_rpm, the_map.rolling_hz(line_rpm, s), color=plt.get_cmap("Greys")(0.45 + 0.15 * k), ls="--",
                  lw=1.1, label=rf"rolling {s} ($R_o/r_c$ = {the_map.rolling_ratio[s]:.2f})")
    ax_c.axhline(0.0, color="0.5", lw=0.6)
    ax_c.set_xlim(line_rpm[0], line_rpm[-1])
    ax_c.set_xlabel(r"top speed $\Omega$ (rpm)")
    ax_c.set_ylabel("dominant whirl frequency (Hz)")
    ax_c.set_title(f"whirl against top speed (bin {bin_hz:.2f} Hz)")
    marker_handles = [Line2D([], [], marker="o", ls="none", color="0.4", ms=5, label="with wall contact"),
                      Line2D([], [], marker="o", ls="none", color="0.4", mfc="none", ms=5, label="without contact")]
    ax_c.legend(handles=ax_c.get_legend_handles_labels()[0] + marker_handles, loc="upper center",
                bbox_to_anchor=(0.5, -0.14), ncols=2, fontsize=7.5)
    bar_w = fig.colorbar(ScalarMappable(norm=norm, cmap=cmap_w), ax=ax_c, pad=0.02)
    bar_w.set_label("weight on bit $W_{ob}$ (kN)")
    figures.label_panels([ax_s, ax_f, ax_c])
    fig.suptitle(f"Dynamic maps, {the_map.label} lateral damping: reduced model, "
                 f"{the_map.dataset.attrs.get('n_modes')} modes, {the_map.duration:g} s per point "
                 f"({the_map.profile_name} profile)", fontsize=10)
    fig.tight_layout()
    return fig


def dynamic_map_data(the_map: DynamicMap, lateral: LateralModes, reference: DynamicMap | None = None,
                     changes: dict[str, Any] | None = None) -> dict[str, Any]:
    """The numbers behind a dynamic-map figure, for ``ctx.save``.

    Parameters
    ----------
    the_map : DynamicMap
    lateral : LateralModes
        From :func:`lateral_modes_in_band`.
    reference, changes : optional
        The map compared with and :func:`compare_maps`'s result; stored under ``"reference"``.

    Returns
    -------
    dict
        Grid, stored variables (NaN as None), flags, :attr:`DynamicMap.summary`, onset, text map
        and the lateral modes in the band.
    """
    ds, lat = the_map.dataset, lateral
    data = {
        "damping": the_map.damping, "wob_kN": the_map.wob, "rpm": the_map.rpm, "duration_s": the_map.duration,
        "whirl_bin_hz": the_map.bin_hz, "severity_threshold": the_map.threshold, "rolling_ratio": the_map.rolling_ratio,
        **{k: listed(ds[k].values) for k in ("severity_index", "whirl_frequency_hz", "max_radial_over_clearance")},
        **{k: ds[k].values.astype(int).tolist() for k in FLAGS},
        "summary": no_nan(the_map.summary), "severe_onset_wob_kN": {f"{r:g}": w for r, w in the_map.severe_onset.items()},
        "text_map": the_map.text_map,
        "lateral_band_hz": list(lat.band_hz), "lateral_mode_shift_median": float(np.median(lat.shift)),
        "lateral_modes_in_band": {f"{w:g}": int(lat.in_band[w].sum()) for w in lat.omega},
        "damping_in_band": lat.damping_in_band,
    }
    if reference is not None:
        data["reference"] = {"damping": reference.damping, "summary": no_nan(reference.summary),
                             "changes": no_nan(changes)}
    return data


# --- probability maps (Sec. 5.4.3, Figs. 5.22-5.24) ----------------------------------------------

@dataclass
class ProbabilityMap(GridMap):
    """One probability map: at every point of the W_ob x Omega grid, N runs with random lateral damping.

    ``dataset`` is ``probability/pmap_<damping>.nc``: counts, shares, Wilson bounds and the
    per-run arrays ``sample_*`` over ``(wob, rpm, sample)``; ``damping`` is the law the random
    matrices are built on (Eq. 4.20).
    """

    @property
    def samples(self) -> int:
        """Runs per point, N."""
        return int(self.dataset.attrs["samples"])

    @property
    def dispersion(self) -> float:
        """Dispersion delta of the random damping."""
        return float(self.dataset.attrs["dispersion"])

    @property
    def valid(self) -> np.ndarray:
        """Runs per point that did not diverge."""
        return self.dataset["valid_count"].values

    @property
    def diverged(self) -> np.ndarray:
        """Runs per point that diverged."""
        return self.dataset["diverged_count"].values

    @property
    def p_severe(self) -> np.ndarray:
        """Share of the valid runs with ``S`` > 0.8 (NaN where no run is valid)."""
        return self.dataset["p_severe"].values

    @property
    def p_backward(self) -> np.ndarray:
        """Share of the valid runs with backward whirl (NaN where no run is valid)."""
        return self.dataset["p_backward"].values

    @property
    def p_contact(self) -> np.ndarray:
        """Share of the valid runs with wall contact (NaN where no run is valid)."""
        valid = self.valid
        return np.where(valid > 0, self.dataset["contact_count"].values / np.maximum(valid, 1), np.nan)

    @cached_property
    def half_width(self) -> dict[str, np.ndarray]:
        """Half-width of the stored 95 % Wilson interval of P(severe) and P(backward), keys ``severe``, ``backward``."""
        return {q: 0.5 * (self.dataset[f"p_{q}_high"].values - self.dataset[f"p_{q}_low"].values)
                for q in ("severe", "backward")}

    def describe(self) -> str:
        """One line: law, dispersion, grid, N, run length and diverged runs."""
        wob, rpm, N = self.wob, self.rpm, self.samples
        return (f"profile {self.profile_name}: {self.label}, delta = {self.dispersion:g}, {wob.size} W_ob x "
                f"{rpm.size} top speeds ({wob.min():g}-{wob.max():g} kN, {rpm.min():g}-{rpm.max():g} rpm), "
                f"N = {N} samples per point (docs/model_notes.md: 50), {self.duration:g} s per run (the dissertation: 100 s); "
                f"{int(self.diverged.sum())} of {int(N * wob.size * rpm.size)} runs diverged")

    def describe_interval_checks(self) -> str:
        """Whether the stored shares equal count / valid runs and the stored bounds those of
        :func:`drillstring.stochastic.wilson_interval`; the range of the half-widths; and the
        intervals that N runs allow at all."""
        ds, valid, N = self.dataset, self.valid, self.samples
        lines = []
        for q in ("severe", "backward"):
            k = ds[f"{q}_count"].values
            p = ds[f"p_{q}"].values
            lo, hi = wilson_interval(k, valid)
            same = np.allclose(np.nan_to_num(p, nan=-1),
                               np.nan_to_num(np.where(valid > 0, k / np.maximum(valid, 1), np.nan), nan=-1))
            stored = np.nan_to_num(ds[f"p_{q}_low"].values, nan=-1), np.nan_to_num(ds[f"p_{q}_high"].values, nan=-1)
            same_bounds = (np.allclose(stored[0], np.nan_to_num(lo, nan=-1))
                           and np.allclose(stored[1], np.nan_to_num(hi, nan=-1)))
            half = self.half_width[q]
            lines.append(f"P({q}): shares consistent with the counts: {same}; Wilson bounds reproduced: {same_bounds}; "
                         f"half-width {np.nanmin(half):.3f}-{np.nanmax(half):.3f}")
        z = _Z95
        lines.append(f"with N = {N}: a share of 0 or 1 has the interval [0, {z**2 / (N + z**2):.3f}] or "
                     f"[{N / (N + z**2):.3f}, 1]; a share of 0.5 has half-width "
                     f"{0.5 * np.diff(wilson_interval(N / 2, N))[0]:.3f} "
                     f"(50 samples would give {0.5 * np.diff(wilson_interval(25, 50))[0]:.3f})")
        return "\n".join(lines)

    @cached_property
    def summary(self) -> dict[str, Any]:
        """Map statistics: never / always / mixed points, the stick-slip corner, per-run conditional
        shares, and the spread of the indices over the runs of one point (NaN where undefined)."""
        ds, wob, rpm, N = self.dataset, self.wob, self.rpm, self.samples
        p_severe, p_backward, p_contact = self.p_severe, self.p_backward, self.p_contact
        W, R, corner = corner_grid(wob, rpm)
        known = self.valid > 0

        def classes(p):
            return {"never": int(np.sum(known & (p == 0))), "always": int(np.sum(known & (p == 1))),
                    "mixed": int(np.sum(known & (p > 0) & (p < 1))), "unknown": int(np.sum(~known))}

        def mean_over(a, where):
            return float(np.nanmean(a[where])) if np.any(where & np.isfinite(a)) else float("nan")

        S_runs = ds["sample_severity_index"].values  # (wob, rpm, sample), NaN where diverged
        rms_runs = ds["sample_radial_rms"].values
        severe_runs = ds["sample_severe"].values == 1
        backward_runs = ds["sample_backward_whirl"].values == 1
        contact_runs = ds["sample_contact"].values == 1
        ok_runs = ds["sample_diverged"].values == 0
        with warnings.catch_warnings():
            warnings.simplefilter("ignore", RuntimeWarning)
            S_spread = np.nanmax(S_runs, axis=-1) - np.nanmin(S_runs, axis=-1)
            rms_cv = (np.nanstd(rms_runs, axis=-1, ddof=1) / np.nanmean(rms_runs, axis=-1) if N > 1
                      else np.full(W.shape, np.nan))
        outside = ~corner[..., None]
        return {
            "points": int(W.size), "samples": N, "duration_s": self.duration, "dispersion": self.dispersion,
            "severe": classes(p_severe), "backward": classes(p_backward),
            "mean_p_severe_in_corner": mean_over(p_severe, corner & known),
            "mean_p_severe_outside_corner": mean_over(p_severe, ~corner & known),
            "share_of_always_severe_points_in_corner": fraction(corner, known & (p_severe == 1)),
            "mean_p_backward_with_contact": mean_over(p_backward, known & (p_contact > 0)),
            "mean_p_backward_without_contact": mean_over(p_backward, known & (p_contact == 0)),
            "p_backward_given_severe_run": fraction(backward_runs, ok_runs & severe_runs),
            "p_backward_given_not_severe_run": fraction(backward_runs, ok_runs & ~severe_runs),
            "p_severe_given_contact_run_outside_corner": fraction(severe_runs, ok_runs & contact_runs & outside),
            "p_severe_given_no_contact_run_outside_corner": fraction(severe_runs, ok_runs & ~contact_runs & outside),
            "median_spread_of_S_over_runs": float(np.nanmedian(S_spread)) if np.isfinite(S_spread).any()
            else float("nan"),
            "largest_spread_of_S_over_runs": float(np.nanmax(S_spread)) if np.isfinite(S_spread).any()
            else float("nan"),
            "median_cv_of_radial_rms": float(np.nanmedian(rms_cv)) if np.isfinite(rms_cv).any() else float("nan"),
            "largest_wilson_half_width": float(np.nanmax([np.nanmax(self.half_width["severe"]),
                                                          np.nanmax(self.half_width["backward"])])),
        }

    def describe_statistics(self) -> str:
        """The statistics of :attr:`summary`, as printed lines."""
        s = self.summary
        lines = []
        for q in ("severe", "backward"):
            c = s[q]
            lines.append(f"P({q}): never at {c['never']}, always at {c['always']}, mixed at {c['mixed']} of "
                         f"{s['points']} points ({c['unknown']} without a valid run)")
        lines += [
            f"mean P(severe) in the stick-slip corner {s['mean_p_severe_in_corner']:.2f}, outside "
            f"{s['mean_p_severe_outside_corner']:.2f}; share of always-severe points in the corner "
            f"{s['share_of_always_severe_points_in_corner']:.2f}",
            f"mean P(backward) where some run touches the wall {s['mean_p_backward_with_contact']:.2f}, "
            f"where none does {s['mean_p_backward_without_contact']:.2f}",
            f"per run: P(backward | severe) {s['p_backward_given_severe_run']:.2f}, "
            f"P(backward | not severe) {s['p_backward_given_not_severe_run']:.2f}; outside the corner "
            f"P(severe | contact) {s['p_severe_given_contact_run_outside_corner']:.2f}, "
            f"P(severe | no contact) {s['p_severe_given_no_contact_run_outside_corner']:.2f}",
            f"spread of S over the runs of a point: median {s['median_spread_of_S_over_runs']:.3g}, "
            f"largest {s['largest_spread_of_S_over_runs']:.3g}; coefficient of variation of the steady radial RMS: "
            f"median {100 * s['median_cv_of_radial_rms']:.2f} %",
        ]
        return "\n".join(lines)

    @cached_property
    def text_map(self) -> list[str]:
        """Per W_ob (lightest first) the points as ``P(severe)P(backward)`` in tenths (``0``-``9``,
        ``X`` for 1, ``-`` where no run is valid)."""
        def tenth(p):
            return "-" if not np.isfinite(p) else ("X" if p >= 1 else str(int(np.floor(10 * p))))

        p_severe, p_backward = self.p_severe, self.p_backward
        return [" ".join(f"{tenth(p_severe[i, j])}{tenth(p_backward[i, j])}" for j in range(self.rpm.size))
                for i in range(self.wob.size)]

    def describe_text_map(self) -> str:
        """:attr:`text_map` with the heaviest weight on bit on top, like the figure."""
        wob = self.wob
        lines = ["W_ob (kN) | top speed " + " ".join(f"{r:g}" for r in self.rpm) + " rpm"]
        for i in range(wob.size - 1, -1, -1):
            lines.append(f"{wob[i]:9g} | {self.text_map[i]}")
        return "\n".join(lines)

    def figure_data(self) -> dict[str, Any]:
        """The numbers behind the figure, for ``ctx.save`` (NaN as None)."""
        half = self.half_width
        return {
            "damping": self.damping, "wob_kN": self.wob, "rpm": self.rpm, "samples": self.samples,
            "dispersion": self.dispersion, "duration_s": self.duration,
            "p_severe": listed(self.p_severe), "p_backward": listed(self.p_backward),
            "p_contact": listed(self.p_contact),
            "valid_count": self.valid.astype(int).tolist(), "diverged_count": self.diverged.astype(int).tolist(),
            "wilson_half_width_severe": listed(half["severe"]), "wilson_half_width_backward": listed(half["backward"]),
            "summary": no_nan(self.summary),
            "text_map": self.text_map,
        }


def read_probability_map(ctx: figures.FigureContext, damping: str, path: Path) -> ProbabilityMap:
    """Load ``probability/pmap_<damping>.nc`` and print where it comes from.

    Warns when the file was made with other parameters or another ``probability_maps``
    section of the profile.

    Parameters
    ----------
    ctx : FigureContext
    damping : str
        ``"rayleigh"``, ``"adapted"`` or ``"polynomial"``.
    path : Path
        ``probability/pmap_<damping>.nc``, as the figure's job declares it (``ctx.input(...)``).

    Returns
    -------
    ProbabilityMap
    """
    with xr.open_dataset(path, engine="h5netcdf") as ds:
        pmap = ds.sel(damping=damping).load()
    if pmap.attrs.get("parameter_hash") != ctx.params.hash:
        warnings.warn(f"{path} was made with parameter_hash {pmap.attrs.get('parameter_hash')}, the current one is "
                      f"{ctx.params.hash}; rerun the probability shards of profile {ctx.profile_name}")
    if json.loads(pmap.attrs["profile_document"])["probability_maps"] != ctx.profile.document["probability_maps"]:
        warnings.warn(f"{path} was made with another probability_maps section of profile {ctx.profile_name}")
    print(f"{path.name}: code {pmap.attrs.get('code_version')}, created {pmap.attrs.get('created')}")
    return ProbabilityMap(damping=damping, dataset=pmap, threshold=ctx.params.analysis["severity_threshold"],
                          profile_name=ctx.profile_name)


def draw_probability_map(pmap: ProbabilityMap):
    """The four panels of Figs. 5.22-5.24.

    (a) P(``S`` > 0.8) and (b) P(backward whirl) per point, with the share and the number of
    valid runs written in the cells on grids up to about 12 x 12; (c), (d) the half-width of
    their 95 % Wilson score intervals.

    Returns
    -------
    matplotlib.figure.Figure
        14.5 x 5.4 in.
    """
    wob, rpm, valid, threshold = pmap.wob, pmap.rpm, pmap.valid, pmap.threshold
    half = pmap.half_width
    rpm_edges, wob_edges = _cell_edges(rpm, 20.0), _cell_edges(wob, 40.0)
    annotate = wob.size * rpm.size <= 144  # writing N in every cell stays readable up to about 12 x 12
    cmap = plt.get_cmap("magma_r").copy()
    cmap.set_bad("0.8")
    cmap_h = plt.get_cmap("Greys").copy()
    cmap_h.set_bad("0.8")

    fig = plt.figure(figsize=(14.5, 5.4))
    gs = fig.add_gridspec(2, 3, width_ratios=[1.0, 1.0, 0.55])
    ax_s, ax_b = fig.add_subplot(gs[:, 0]), fig.add_subplot(gs[:, 1])
    ax_hs, ax_hb = fig.add_subplot(gs[0, 2]), fig.add_subplot(gs[1, 2])
    for ax, p, title in ((ax_s, pmap.p_severe, rf"P($S$ > {threshold:g})"), (ax_b, pmap.p_backward, "P(backward whirl)")):
        mesh = ax.pcolormesh(rpm_edges, wob_edges, np.ma.masked_invalid(p), cmap=cmap, vmin=0.0, vmax=1.0)
        bar = fig.colorbar(mesh, ax=ax, pad=0.02)
        bar.set_label(f"{title} (-)")
        if annotate:
            for i in range(wob.size):
                for j in range(rpm.size):
                    dark = np.isfinite(p[i, j]) and p[i, j] > 0.55
                    ax.text(rpm[j], wob[i],
                            f"{p[i, j]:.2f}\nN={valid[i, j]}" if np.isfinite(p[i, j]) else f"N={valid[i, j]}",
                            ha="center", va="center", fontsize=8 if wob.size * rpm.size <= 36 else 6,
                            color="w" if dark else "k")
        ax.set_xticks(rpm)
        ax.set_yticks(wob)
        ax.set_xlabel(r"top speed $\Omega$ (rpm)")
        ax.set_ylabel("weight on bit $W_{ob}$ (kN)")
        ax.set_title(title)
        ax.grid(False)
    for ax, h, title in ((ax_hs, half["severe"], rf"P($S$ > {threshold:g})"), (ax_hb, half["backward"], "P(backward)")):
        mesh = ax.pcolormesh(rpm_edges, wob_edges, np.ma.masked_invalid(h), cmap=cmap_h, vmin=0.0, vmax=0.5)
        fig.colorbar(mesh, ax=ax, pad=0.03).set_label("half-width (-)", fontsize=8)
        if wob.size * rpm.size <= 16:  # the small panels have room for numbers only on tiny grids
            for i in range(wob.size):
                for j in range(rpm.size):
                    if np.isfinite(h[i, j]):
                        ax.text(rpm[j], wob[i], f"±{h[i, j]:.2f}", ha="center", va="center", fontsize=7,
                                color="w" if h[i, j] > 0.3 else "k")
        ax.set_title(f"Wilson 95 % half-width of {title}", fontsize=8)
        ax.set_xticks(rpm)
        ax.set_yticks(wob)
        ax.tick_params(labelsize=7)
        ax.set_ylabel("$W_{ob}$ (kN)", fontsize=8)
        ax.grid(False)
    ax_hb.set_xlabel(r"$\Omega$ (rpm)", fontsize=8)
    figures.label_panels([ax_s, ax_b, ax_hs, ax_hb])
    fig.suptitle(f"Probability maps, random {pmap.label} damping ($\\delta$ = {pmap.dispersion:g}): "
                 f"N = {pmap.samples} runs per point ({int(valid.min())}-{int(valid.max())} valid), "
                 f"{pmap.duration:g} s each ({pmap.profile_name} profile)", fontsize=10)
    fig.tight_layout()
    return fig
