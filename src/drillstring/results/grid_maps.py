"""The two kinds of gathered map over the W_ob x Omega grid, each read from (and written to) its file.

* :class:`DynamicMap`: ``maps/map_<damping>.nc`` (Sec. 5.3.3; Figs. 5.14-5.16), one run per point;
* :class:`ProbabilityMap`: ``probability/pmap_<damping>.nc`` (Sec. 5.4.3; Figs. 5.22-5.24), N runs with
  random lateral damping per point.

Each class reads its file once (:meth:`GridMap.read`: the content checksum verified, the profile section
that made it compared) and carries what its readers take from it: the figure's summary and numbers
(:attr:`DynamicMap.summary`, :meth:`DynamicMap.figure_data`; the array functions of
:mod:`drillstring.map_analysis` and :mod:`drillstring.probability_analysis`), the report's summary
(:meth:`DynamicMap.report_summary`, :meth:`ProbabilityMap.report_summary`) and the arrays the claims read
(:meth:`DynamicMap.claim_fields`, :meth:`ProbabilityMap.claim_fields`).  :meth:`GridMap.write` writes the
map back as the gather step wrote it (same variables, attributes and content checksum).
Weights on bit in kN, top speeds in rpm.
"""

from __future__ import annotations

import json
import warnings
from dataclasses import dataclass
from functools import cached_property
from pathlib import Path
from typing import Any, ClassVar, Mapping

import numpy as np
import xarray as xr

from ..claim_quantities import MapFields, ProbabilityFields
from ..indicators import map_statistics
from ..map_analysis import (FLAGS, SPEED_BANDS, MapIndicators, LateralModes, dynamic_map_indicators,
                            dynamic_text_map, rolling_ratios, severe_onset, whirl_bin_hz)
from ..probability_analysis import (interval_checks, probability_classes, probability_map_statistics,
                                    probability_text_map, wilson_half_width)
from .files import read_dataset, write_dataset
from ..results_io import listed, no_nan

__all__ = ["GridMap", "DynamicMap", "ProbabilityMap", "read_dynamic_map", "read_probability_map",
           "map_band_shares", "probability_band_means"]


@dataclass
class GridMap:
    """What a dynamic map and a probability map share: one damping law over the W_ob x Omega grid.

    Attributes
    ----------
    damping : str
        The lateral damping law.
    dataset : xarray.Dataset
        The gathered map of that law, variables over ``(wob, rpm)`` (and ``sample`` for the per-run arrays).
    threshold : float
        Severity threshold on ``S`` (0.8).
    profile_name : str
        The workflow profile, for the figure title.
    """

    damping: str
    dataset: xr.Dataset
    threshold: float
    profile_name: str

    SECTION: ClassVar[str] = ""  # the profile section that made the map

    @classmethod
    def load(cls, path: str | Path, damping: str | None = None, profile=None, profile_name: str | None = None,
             advice: str = "") -> xr.Dataset:
        """The law ``damping`` (default the file's only one) of the gathered map ``path``, loaded into memory
        with its checksum verified (:func:`drillstring.results.files.read_dataset`).

        Warns when the file was made with another :attr:`SECTION` of ``profile`` (a
        :class:`~drillstring.config.Profile`; the other sections may change freely), the warning naming
        ``profile_name`` and ending with ``advice``."""
        ds = read_dataset(path)
        ds = ds.sel(damping=damping if damping is not None else str(ds["damping"].values[0]))
        if profile is not None and json.loads(ds.attrs["profile_document"])[cls.SECTION] != profile.document[cls.SECTION]:
            warnings.warn(f"{path} was made with another {cls.SECTION} section of profile "
                          f"{profile_name or profile.name}{advice}")
        return ds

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

    @property
    def grid_text(self) -> str:
        """The grid in words, ``"21 W_ob x 21 top speeds (20-220 kN, 40-140 rpm)"``."""
        wob, rpm = self.wob, self.rpm
        return (f"{wob.size} W_ob x {rpm.size} top speeds ({wob.min():g}-{wob.max():g} kN, "
                f"{rpm.min():g}-{rpm.max():g} rpm)")

    def write(self, path: str | Path) -> Path:
        """Write the map as the gather step does (:func:`drillstring.maps.gather`): the law as the leading
        ``damping`` dimension, the attributes as read, atomically with a fresh content checksum."""
        ds = self.dataset.expand_dims("damping")
        ds = ds.transpose(*[d for d in ("damping", "wob", "rpm", "x", "sample") if d in ds.dims])
        for name in ds.data_vars:
            if "damping" not in ds[name].dims:
                ds[name] = ds[name].expand_dims("damping")
        return write_dataset(ds, path)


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

    SECTION: ClassVar[str] = "maps"

    @classmethod
    def read(cls, path: str | Path, params, damping: str | None = None, profile=None,
             profile_name: str | None = None) -> DynamicMap:
        """The dynamic map of ``path`` (:meth:`GridMap.load`) with what the model ``params`` says to read it."""
        advice = f"; rerun `drillstring map --damping {damping} --profile {profile_name}`" if profile_name else ""
        ds = cls.load(path, damping, profile, profile_name, advice)
        return cls(damping=str(ds["damping"].values), dataset=ds,
                   sections=list(params.sections[1:]),  # Table 5.1: the first is the drill pipe
                   hole=params.borehole_diameter, threshold=params.analysis["severity_threshold"],
                   steady_fraction=params.analysis["steady_state_fraction"],
                   profile_name=profile_name or (profile.name if profile is not None else ""))

    @property
    def bin_hz(self) -> float:
        """:func:`~drillstring.map_analysis.whirl_bin_hz` of the map's runs."""
        output_dt = json.loads(self.dataset.attrs["profile_document"])["maps"]["output_interval"]["value"]
        return whirl_bin_hz(self.duration, self.steady_fraction, output_dt)

    @cached_property
    def rolling_ratio(self) -> dict[str, float]:
        """:func:`~drillstring.map_analysis.rolling_ratios` of the BHA sections."""
        return rolling_ratios(self.sections, self.hole)

    @cached_property
    def indicators(self) -> MapIndicators:
        """:func:`~drillstring.map_analysis.dynamic_map_indicators` of the stored arrays."""
        ds = self.dataset
        return dynamic_map_indicators(self.wob, self.rpm, ds["severity_index"].values, ds["whirl_frequency_hz"].values,
                                      {k: ds[k].values for k in FLAGS}, self.rolling_ratio, self.bin_hz)

    @property
    def summary(self) -> dict[str, Any]:
        """:attr:`~drillstring.map_analysis.MapIndicators.summary`."""
        return self.indicators.summary

    @property
    def fields(self) -> dict[str, np.ndarray]:
        """:attr:`~drillstring.map_analysis.MapIndicators.fields`."""
        return self.indicators.fields

    @cached_property
    def severe_onset(self) -> dict[float, float | None]:
        """:func:`~drillstring.map_analysis.severe_onset` of the map."""
        return severe_onset(self.wob, self.rpm, self.fields["severe"])

    @cached_property
    def text_map(self) -> list[str]:
        """:func:`~drillstring.map_analysis.dynamic_text_map` of the map."""
        return dynamic_text_map(self.fields)

    def report_summary(self) -> dict:
        """The map's shares for the report, by :func:`drillstring.indicators.map_statistics` (the figures'
        definition), NaN written as None."""
        ds = self.dataset
        return no_nan(map_statistics(self.wob, self.rpm, **{k: ds[k].values.astype(int) for k in FLAGS}))

    def claim_fields(self) -> MapFields:
        """The arrays the claims read (:class:`drillstring.claim_quantities.MapFields`): the flags, the linear
        orbit's r / r_c (None in a map without it), ``S`` and ``f`` with NaN where the run diverged."""
        ds = self.dataset
        gone = ds["diverged"].values == 1
        lin = ds["linear_radial_over_clearance"].values if "linear_radial_over_clearance" in ds else None
        return MapFields(self.wob, self.rpm, *(ds[k].values.astype(int) for k in ("severe", "backward_whirl", "contact")),
                         lin, np.where(gone, np.nan, ds["severity_index"].values),
                         np.where(gone, np.nan, ds["whirl_frequency_hz"].values))

    def figure_data(self, lateral: LateralModes, reference: DynamicMap | None = None,
                    changes: dict[str, Any] | None = None) -> dict[str, Any]:
        """The numbers behind a dynamic-map figure, for ``ctx.save``.

        Parameters
        ----------
        lateral : LateralModes
            From :func:`drillstring.map_analysis.lateral_modes`.
        reference, changes : optional
            The map compared with and :func:`~drillstring.map_analysis.compare_maps`'s result; stored under
            ``"reference"``.

        Returns
        -------
        dict
            Grid, stored variables (NaN as None), flags, :attr:`summary`, onset, text map and the lateral
            modes in the band.
        """
        ds, lat = self.dataset, lateral
        data = {
            "damping": self.damping, "wob_kN": self.wob, "rpm": self.rpm, "duration_s": self.duration,
            "whirl_bin_hz": self.bin_hz, "severity_threshold": self.threshold, "rolling_ratio": self.rolling_ratio,
            **{k: listed(ds[k].values) for k in ("severity_index", "whirl_frequency_hz", "max_radial_over_clearance")},
            **{k: ds[k].values.astype(int).tolist() for k in FLAGS},
            "summary": no_nan(self.summary), "severe_onset_wob_kN": {f"{r:g}": w for r, w in self.severe_onset.items()},
            "text_map": self.text_map,
            "lateral_band_hz": list(lat.band_hz), "lateral_mode_shift_median": float(np.median(lat.shift)),
            "lateral_modes_in_band": {f"{w:g}": int(lat.in_band[w].sum()) for w in lat.omega},
            "damping_in_band": lat.damping_in_band,
        }
        if reference is not None:
            data["reference"] = {"damping": reference.damping, "summary": no_nan(reference.summary),
                                 "changes": no_nan(changes)}
        return data


@dataclass
class ProbabilityMap(GridMap):
    """One probability map: at every point of the W_ob x Omega grid, N runs with random lateral damping.

    ``dataset`` is ``probability/pmap_<damping>.nc``: counts, shares, Wilson bounds and the
    per-run arrays ``sample_*`` over ``(wob, rpm, sample)``; ``damping`` is the law the random
    matrices are built on (Eq. 4.20).
    """

    SECTION: ClassVar[str] = "probability_maps"

    @classmethod
    def read(cls, path: str | Path, params, damping: str | None = None, profile=None,
             profile_name: str | None = None) -> ProbabilityMap:
        """The probability map of ``path`` (:meth:`GridMap.load`)."""
        ds = cls.load(path, damping, profile, profile_name)
        return cls(damping=str(ds["damping"].values), dataset=ds, threshold=params.analysis["severity_threshold"],
                   profile_name=profile_name or (profile.name if profile is not None else ""))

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
        """:func:`~drillstring.probability_analysis.wilson_half_width` of the stored 95 % intervals of
        P(severe) and P(backward), keys ``severe``, ``backward``."""
        return {q: wilson_half_width(self.dataset[f"p_{q}_low"].values, self.dataset[f"p_{q}_high"].values)
                for q in ("severe", "backward")}

    def interval_checks(self) -> dict[str, dict[str, Any]]:
        """:func:`~drillstring.probability_analysis.interval_checks` of P(severe) and P(backward)."""
        ds = self.dataset
        return {q: interval_checks(ds[f"{q}_count"].values, self.valid, ds[f"p_{q}"].values,
                                   ds[f"p_{q}_low"].values, ds[f"p_{q}_high"].values) for q in ("severe", "backward")}

    @cached_property
    def summary(self) -> dict[str, Any]:
        """:func:`~drillstring.probability_analysis.probability_map_statistics` of the map, with N, the run
        length and the dispersion."""
        ds = self.dataset
        runs = {k: ds[f"sample_{k}"].values for k in ("severity_index", "radial_rms", *FLAGS)}
        stats = probability_map_statistics(self.wob, self.rpm, self.valid, self.p_severe, self.p_backward,
                                           self.p_contact, runs, self.half_width)
        points = stats.pop("points")
        return {"points": points, "samples": self.samples, "duration_s": self.duration, "dispersion": self.dispersion,
                **stats}

    @cached_property
    def text_map(self) -> list[str]:
        """:func:`~drillstring.probability_analysis.probability_text_map` of the map."""
        return probability_text_map(self.p_severe, self.p_backward)

    def report_summary(self) -> dict:
        """The report's classes and intervals of the map (the figures' definitions): the share of points never
        and always severe, the mean P(backward) and the largest Wilson half-width of P(severe)."""
        ps, pb, n = self.p_severe, self.p_backward, self.valid
        severe = probability_classes(ps, n > 0)
        return {
            "points": int(ps.size),
            "samples": int(np.max(n)),
            "always_severe_fraction": severe["always"] / ps.size,
            "never_severe_fraction": severe["never"] / ps.size,
            "mean_p_backward": float(np.nanmean(pb)),
            "max_wilson_half_width": float(np.nanmax(wilson_half_width(self.dataset["p_severe_low"].values,
                                                                       self.dataset["p_severe_high"].values))),
        }

    def claim_fields(self) -> ProbabilityFields:
        """The arrays the claims read (:class:`drillstring.claim_quantities.ProbabilityFields`): the shares and
        the per-run flags, NaN where the run diverged."""
        ds = self.dataset
        gone = ds["sample_diverged"].values == 1
        flag = lambda k: np.where(gone, np.nan, ds[k].values.astype(float))  # noqa: E731
        return ProbabilityFields(self.wob, self.rpm, self.p_severe, self.p_backward,
                                 flag("sample_severe"), flag("sample_backward_whirl"), flag("sample_contact"))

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


def read_dynamic_map(ctx, damping: str, path: Path) -> DynamicMap:
    """The dynamic map of ``damping`` for a figure (:meth:`DynamicMap.read` with the figure's model and profile),
    and where it comes from, printed.  Its parameters were checked when ``ctx.input`` recorded it.

    Parameters
    ----------
    ctx : drillstring.figures.FigureContext
        The figure's context.
    damping : str
        ``"rayleigh"``, ``"adapted"`` or ``"polynomial"``.
    path : Path
        ``maps/map_<damping>.nc``, as the figure's job declares it (``ctx.input(...)``).
    """
    the_map = DynamicMap.read(path, ctx.params, damping, ctx.profile, ctx.profile_name)
    ds = the_map.dataset
    print(f"{Path(path).name}: code {ds.attrs.get('code_version')}, created {ds.attrs.get('created')}, "
          f"parameters {ds.attrs.get('parameter_hash')}")
    return the_map


def read_probability_map(ctx, damping: str, path: Path) -> ProbabilityMap:
    """The probability map of ``damping`` for a figure (:meth:`ProbabilityMap.read`), and where it comes from,
    printed.  Its parameters were checked when ``ctx.input`` recorded it."""
    pmap = ProbabilityMap.read(path, ctx.params, damping, ctx.profile, ctx.profile_name)
    print(f"{Path(path).name}: code {pmap.dataset.attrs.get('code_version')}, created {pmap.dataset.attrs.get('created')}")
    return pmap


# ---------------------------------------------------------------- the laws compared per speed band

def map_band_shares(files: Mapping[str, Path], params, laws, bands=SPEED_BANDS) -> dict[str, dict[str, list]]:
    """Per flag (severe, backward_whirl, contact, impact_torsion, and ``resonance``: the linear steady unbalance
    orbit reaching the clearance) and law, the share of the dynamic map's points in each speed band, read with
    the registry's quantity (:func:`drillstring.claim_quantities.map_band_share`); ``files`` maps ``map_<law>`` to paths
    (or is a :class:`~drillstring.results.ResultFiles` that has read them)."""
    from ..claims import QUANTITIES
    from .sources import ResultFiles

    src = files if isinstance(files, ResultFiles) else ResultFiles(params, files)
    q = QUANTITIES["map_band_share"]
    return {flag: {law: [q(src, {"flag": flag, "band": list(b), "model": law, "torsion_level": 0.4}) for b in bands]
                   for law in laws}
            for flag in ("severe", "backward_whirl", "contact", "impact_torsion", "resonance")}


def probability_band_means(files: Mapping[str, Path], params, laws, bands=SPEED_BANDS) -> dict[str, dict[str, list]]:
    """Per probability (``p_severe``, ``p_backward``, ``p_severe_contact``) and law, its mean over the probability
    map's points in each speed band (:func:`drillstring.claim_quantities.pmap_stat`); ``files`` maps ``pmap_<law>`` to paths
    (or is a :class:`~drillstring.results.ResultFiles` that has read them)."""
    from ..claims import QUANTITIES
    from .sources import ResultFiles

    src = files if isinstance(files, ResultFiles) else ResultFiles(params, files)
    q = QUANTITIES["pmap_stat"]
    return {field: {law: [q(src, {"field": field, "band": list(b), "model": law, "reduce": "mean"}) for b in bands]
                    for law in laws} for field in ("p_severe", "p_backward", "p_severe_contact")}
