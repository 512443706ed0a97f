"""The quantities the claims compare: what we compute for a claim from a source of results.

A quantity is a function ``f(source, claim)`` registered by name in :data:`QUANTITIES`; a claim's
part names it (``quantity:`` in ``config/claims.yaml``) and its keys select what it reads (a mesh,
a damping model, a speed band, a dispersion).  The source (:class:`drillstring.results.ResultFiles`
or :class:`drillstring.claims.CandidateRun`) hands over the results: the linear model, the modal
convergence, the ensembles, the dynamic maps (:class:`MapFields`), the Monte Carlo probability maps
(:class:`ProbabilityFields`) and the FRF bands.  A quantity returns None where its results are not
there ("not computed"); :mod:`drillstring.claims` judges the values.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Callable, Mapping, NamedTuple

import numpy as np

from .damping import MODELS as DAMPING_MODELS  # the three lateral laws, in the order of chapter 4
from .indicators import probability_class_masks

__all__ = ["QUANTITIES", "MapFields", "ProbabilityFields", "accepted_interval", "quantity"]


QUANTITIES: dict[str, Callable] = {}


def quantity(fn):
    QUANTITIES[fn.__name__] = fn
    return fn


def accepted_interval(part: Mapping) -> tuple[float, float]:
    """The values a value part accepts: ``within``, or the text's value with its ``rel`` / ``abs`` tolerance."""
    if "within" in part:
        return float(part["within"][0]), float(part["within"][1])
    t = float(part["text"])
    tol = float(part["rel"]) * abs(t) if "rel" in part else float(part["abs"])
    return t - tol, t + tol


@dataclass
class MapFields:
    """A dynamic map's flags on its (W_ob, rpm) grid, shape ``(len(wob), len(rpm))``; 1 yes, 0 no, -1 unknown."""

    wob: np.ndarray
    rpm: np.ndarray
    severe: np.ndarray
    backward_whirl: np.ndarray
    contact: np.ndarray
    linear_ratio: np.ndarray | None  # largest r / r_c of the linear steady unbalance orbit; None: not stored
    severity_index: np.ndarray | None = None  # S per point (NaN unknown); None: not given
    whirl_frequency_hz: np.ndarray | None = None  # dominant whirl frequency per point (NaN unknown); None: not given

    def select(self, band=None, wob_band=None) -> np.ndarray:
        """Points of the grid inside the speed band and the W_ob band (each [low, high], inclusive; None: all)."""
        return _grid_select(self.wob, self.rpm, band, wob_band)


@dataclass
class ProbabilityFields:
    """A Monte Carlo probability map on its (W_ob, rpm) grid, shape ``(len(wob), len(rpm))`` (NaN unknown), and
    the per-sample flags behind it, shape ``(len(wob), len(rpm), samples)`` (1 yes, 0 no, NaN diverged)."""

    wob: np.ndarray
    rpm: np.ndarray
    p_severe: np.ndarray
    p_backward: np.ndarray
    severe: np.ndarray
    backward_whirl: np.ndarray
    contact: np.ndarray

    def probability(self, field: str) -> np.ndarray:
        """``p_severe``, ``p_backward``, ``p_contact`` or ``p_severe_contact`` (severe and in contact in the
        same sample: the impact-driven severe torsion) per point, over its valid samples."""
        if field in ("p_severe", "p_backward"):
            return getattr(self, field)
        flags = {"p_contact": self.contact, "p_severe_contact": self.severe * self.contact}[field]
        with np.errstate(invalid="ignore"):
            return np.nanmean(flags, axis=-1)

    def select(self, band=None, wob_band=None) -> np.ndarray:
        return _grid_select(self.wob, self.rpm, band, wob_band)


def _grid_select(wob, rpm, band, wob_band) -> np.ndarray:
    inside = lambda x, b: np.ones(x.size, bool) if b is None else (x >= b[0] - 1e-9) & (x <= b[1] + 1e-9)  # noqa: E731
    return inside(np.asarray(wob, float), wob_band)[:, None] & inside(np.asarray(rpm, float), band)[None, :]


@quantity
def first_torsional_hz(src, claim):
    lm = src.linear_model()
    return None if lm is None else lm["torsional_hz"][0]


@quantity
def lateral_modes_below_threshold(src, claim):
    lm = src.linear_model()
    return None if lm is None else int(lm["modes_below_threshold"]["y"])


@quantity
def mac_first_divergent_mode(src, claim):
    """First lateral mode (1-based) of ``claim['mesh']`` whose MAC falls below ``analysis.mac_converged``.

    When none of the compared modes does: one past the last of them if they reach beyond the
    interval the claim accepts (the mesh diverges later than the text says), else None (the
    compared modes cannot tell)."""
    mc = src.modal_convergence()
    if mc is None or claim["mesh"] not in mc["meshes"]:
        return None
    mac = mc["mac"][claim["mesh"]]
    bad = np.flatnonzero(mac < float(src.params.analysis["mac_converged"]))
    if bad.size:
        return int(bad[0]) + 1
    # none below among the compared modes: a verdict only where they reach past the accepted interval
    return int(mac.size) + 1 if mac.size > accepted_interval(claim["value"])[1] else None


@quantity
def polynomial_max_residual(src, claim):
    lm = src.linear_model()
    return None if lm is None else float(lm["damping"]["polynomial"]["max_abs_residual_used"])


@quantity
def stability_limit_full_s(src, claim):
    """Smallest stability limit of the full-DOF runs given (each run's own model, Sec. 5.2 / App. D)."""
    limits = [m["stability_limit_s"] for m in src.full_runs() if "stability_limit_s" in m]
    return min(limits) if limits else None


@quantity
def stability_limit_reduced_s(src, claim):
    """Smallest stability limit of the reduced models of the time histories (one per W_ob)."""
    meta = src.reduced()
    limits = list((meta or {}).get("stability_limit_s", {}).values())
    return min(limits) if limits else None


@quantity
def dispersion_median_error_range(src, claim):
    """Per damping model, the median over the used modes of the maximum relative error at ``claim['delta']``."""
    summary = src.dispersion()
    if summary is None:
        return None
    vals = [float(v["median_max_error"]) for k, v in sorted(summary.items()) if k.endswith(f"/{claim['delta']:g}")]
    return vals or None


def _map(src, claim) -> MapFields | None:
    return src.map_fields(claim.get("damping", "rayleigh"))


def _share(mask, where) -> float | None:
    where = np.asarray(where, bool)
    return float(np.asarray(mask, bool)[where].mean()) if where.any() else None


@quantity
def map_severe_zone_recedes(src, claim):
    """Whether the severe zone shrinks with speed (:func:`drillstring.indicators.severe_zone_recedes` of the
    map's :func:`~drillstring.indicators.severe_onset`); None without a severe point."""
    from .indicators import severe_onset, severe_zone_recedes

    m = _map(src, claim)
    return None if m is None else severe_zone_recedes(severe_onset(m.wob, m.rpm, m.severe))


@quantity
def map_contact_fraction(src, claim):
    m = _map(src, claim)
    return None if m is None else _share(m.contact == 1, m.contact >= 0)


@quantity
def map_backward_fraction(src, claim):
    m = _map(src, claim)
    return None if m is None else _share(m.backward_whirl == 1, m.backward_whirl >= 0)


class _Resonance(NamedTuple):
    contact: np.ndarray  # 1 where the point touches the wall (the map's contact flag)
    known: np.ndarray  # the points that did not diverge
    on: np.ndarray  # the points whose linear steady unbalance orbit reaches the clearance


def _resonance(src, claim) -> _Resonance | None:
    """The map's contact, known and on-resonance points; None without a map or without its linear orbit."""
    m = _map(src, claim)
    if m is None or m.linear_ratio is None:
        return None
    return _Resonance(m.contact, m.contact >= 0, m.linear_ratio >= 1.0)


@quantity
def map_contact_on_resonance_share(src, claim):
    """Share of the contact points whose linear steady unbalance orbit reaches the clearance."""
    r = _resonance(src, claim)
    return None if r is None else _share(r.on, r.known & (r.contact == 1))


@quantity
def map_contact_rate_on_minus_off(src, claim):
    """P(contact | linear orbit reaches the clearance) - P(contact | it does not); None where a set is empty."""
    r = _resonance(src, claim)
    if r is None:
        return None
    a, b = _share(r.contact == 1, r.known & r.on), _share(r.contact == 1, r.known & ~r.on)
    return None if a is None or b is None else a - b


# ---------------------------------------------------------------- comparisons of the damping models
# Every quantity below reads the keys of its part (merged over the claim's): ``models`` (default: the
# three laws) or one ``model`` / ``damping``; it returns one value per model (a dict, which the order
# tests compare) or, with ``model``, one number.


def _per_model(claim, fn):
    """``{model: fn(model)}`` over the claim's models, one value for ``model:``; None if any is unknown."""
    if "model" in claim:
        return fn(claim["model"])
    out = {m: fn(m) for m in claim.get("models", claim.get("increasing", DAMPING_MODELS))}
    return None if any(v is None for v in out.values()) else out


def _ensemble_values(src, claim, model) -> np.ndarray | None:
    from .ensembles import ensemble_key

    members = src.members(ensemble_key(claim["at"], model))
    if not members:
        return None
    vals = [m.get(claim["field"]) for m in members if not m.get("diverged")]
    vals = np.array([np.nan if v is None else float(v) for v in vals], float)
    return vals[np.isfinite(vals)] if np.isfinite(vals).any() else None


@quantity
def ensemble_median(src, claim):
    """Median over the seeded ensemble of case ``at`` of the regime record ``field`` (members that did not diverge)."""
    return _per_model(claim, lambda m: None if (v := _ensemble_values(src, claim, m)) is None else float(np.median(v)))


@quantity
def ensemble_share(src, claim):
    """Share of the ensemble's members (case ``at``) whose record ``field`` equals ``is``."""
    from .ensembles import ensemble_key

    def share(model):
        members = [m for m in (src.members(ensemble_key(claim["at"], model)) or []) if not m.get("diverged")]
        return float(np.mean([m.get(claim["field"]) == claim["is"] for m in members])) if members else None
    return _per_model(claim, share)


@quantity
def ensemble_relative_spread(src, claim):
    """(largest - smallest) / mean of the models' ensemble medians of ``field`` at case ``at``: how far the laws differ."""
    med = ensemble_median(src, {k: v for k, v in claim.items() if k != "model"})
    if med is None:
        return None
    vals = np.array(list(med.values()), float)
    return float((vals.max() - vals.min()) / abs(vals.mean())) if vals.mean() != 0 else None


def _map_flag(m: MapFields, flag: str, torsion_level: float | None):
    """(flag per point, known points) of a dynamic map: severe, backward_whirl, contact, or impact_torsion
    (contact with S >= ``torsion_level``, the torsional vibration an impact induces)."""
    if flag == "resonance":  # the linear steady unbalance orbit reaches the clearance
        if m.linear_ratio is None:
            return None, None
        return m.linear_ratio >= 1.0, np.isfinite(m.linear_ratio)
    if flag == "impact_torsion":
        if m.severity_index is None:
            return None, None
        with np.errstate(invalid="ignore"):
            return (m.contact == 1) & (m.severity_index >= float(torsion_level)), (m.contact >= 0) & np.isfinite(m.severity_index)
    a = getattr(m, flag)
    return a == 1, a >= 0


@quantity
def map_band_share(src, claim):
    """Share of a dynamic map's known points in the speed ``band`` (rpm, inclusive; default all) and ``wob_band``
    showing ``flag`` (severe, backward_whirl, contact, impact_torsion with ``torsion_level``)."""
    def share(model):
        m = src.map_fields(model)
        if m is None:
            return None
        flag, known = _map_flag(m, claim["flag"], claim.get("torsion_level"))
        return None if flag is None else _share(flag, known & m.select(claim.get("band"), claim.get("wob_band")))
    return _per_model(claim, share)


@quantity
def map_band_share_ratio(src, claim):
    """``map_band_share`` of model ``numerator`` over that of ``denominator`` (None where the denominator is 0)."""
    base = {k: v for k, v in claim.items() if k not in ("model", "models")}
    a = map_band_share(src, {**base, "model": claim["numerator"]})
    b = map_band_share(src, {**base, "model": claim["denominator"]})
    return None if a is None or not b else a / b


@quantity
def map_flag_share_in_band(src, claim):
    """Share of the points showing ``flag`` that lie in the speed ``band``: where on the map the flag sits."""
    def share(model):
        m = src.map_fields(model)
        if m is None:
            return None
        flag, known = _map_flag(m, claim["flag"], claim.get("torsion_level"))
        return None if flag is None else _share(m.select(claim.get("band"), claim.get("wob_band")), known & flag)
    return _per_model(claim, share)


def _frf_measure(src, claim, model):
    """One FRF band measure of ``model`` at dispersion ``delta`` over the frequencies of ``window`` (Hz, [low, high);
    ``outside: true`` for the frequencies outside it), reduced by ``reduce`` (mean or max):
    ``width_prop`` / ``width_nonprop`` (relative band width, max / min - 1), ``gap`` (the non-prop edges'
    relative distance from the prop ones, drillstring.frf_analysis.FrfBands.gap)."""
    frf = src.frf()
    if frf is None or model not in frf["models"]:
        return None
    f = frf["frequency_hz"]
    lo, hi = claim.get("window", [f.min(), f.max() + 1.0])
    sel = (f >= lo) & (f < hi)
    if claim.get("outside"):
        sel = ~sel
    key = f"{model}/{float(claim['delta']):g}"
    p_lo, p_hi = frf["bands"][f"{key}/prop"]
    n_lo, n_hi = frf["bands"][f"{key}/nonprop"]
    values = {"width_prop": p_hi / p_lo - 1.0, "width_nonprop": n_hi / n_lo - 1.0,
              "gap": np.maximum(np.abs(n_hi - p_hi) / p_hi, np.abs(n_lo - p_lo) / p_lo)}[claim["measure"]]
    if not sel.any():
        return 0.0 if claim.get("reduce", "mean") == "max" else None
    return float(getattr(np, claim.get("reduce", "mean"))(values[sel]))


@quantity
def frf_band_measure(src, claim):
    """A measure of the FRF bands (see :func:`_frf_measure`) per damping model."""
    return _per_model(claim, lambda m: _frf_measure(src, claim, m))


@quantity
def frf_width_ratio(src, claim):
    """Mean non-prop over mean prop relative band width of a model in ``window`` at ``delta``: how much the
    off-diagonal terms of the random damping widen the band."""
    def ratio(model):
        a = _frf_measure(src, {**claim, "measure": "width_nonprop", "reduce": "mean"}, model)
        b = _frf_measure(src, {**claim, "measure": "width_prop", "reduce": "mean"}, model)
        return None if a is None or not b else a / b
    return _per_model(claim, ratio)


@quantity
def frf_width_end_over_start(src, claim):
    """Mean non-prop relative band width in ``window`` over that in ``start`` (Hz) at ``delta``."""
    def ratio(model):
        a = _frf_measure(src, {**claim, "measure": "width_nonprop", "reduce": "mean"}, model)
        b = _frf_measure(src, {**claim, "measure": "width_nonprop", "reduce": "mean", "window": claim["start"]}, model)
        return None if a is None or not b else a / b
    return _per_model(claim, ratio)


def _pmap_points(src, claim, model):
    """(probability map, selected points) of ``model``: speed ``band``, ``wob_band`` and, with ``resonance``
    true / false, the points whose linear steady unbalance orbit of the same law's dynamic map reaches /
    does not reach the clearance (the probability grid must lie on the map's)."""
    pm = src.pmap_fields(model)
    if pm is None:
        return None, None
    sel = pm.select(claim.get("band"), claim.get("wob_band"))
    if "resonance" in claim:
        m = src.map_fields(model)
        if m is None or m.linear_ratio is None:
            return None, None
        iw = [np.flatnonzero(np.isclose(m.wob, w)) for w in pm.wob]
        ir = [np.flatnonzero(np.isclose(m.rpm, r)) for r in pm.rpm]
        if any(i.size == 0 for i in iw + ir):
            return None, None
        on = m.linear_ratio[np.ix_([i[0] for i in iw], [i[0] for i in ir])] >= 1.0
        sel = sel & (on if claim["resonance"] else ~on)
    return pm, sel


@quantity
def pmap_stat(src, claim):
    """A statistic of a probability map over the selected points (:func:`_pmap_points`) of ``field``
    (``p_severe``, ``p_backward``, ``p_contact``, ``p_severe_contact``): ``reduce`` = mean, max, mixed
    (count of points with 0 < P < 1), mixed_share, never, always, or small (count with 0 < P <= 0.5)."""
    def stat(model):
        pm, sel = _pmap_points(src, claim, model)
        if pm is None:
            return None
        p = pm.probability(claim["field"])[sel]
        p = p[np.isfinite(p)]
        how = claim.get("reduce", "mean")
        if how in ("mean", "max"):
            return float(getattr(np, how)(p)) if p.size else None
        counts = {**probability_class_masks(p), "small": (p > 0) & (p <= 0.5)}
        if how == "mixed_share":
            return float(np.mean(counts["mixed"])) if p.size else None
        return int(np.sum(counts[how]))
    return _per_model(claim, stat)


@quantity
def pmap_mean_difference(src, claim):
    """Mean of ``field`` over the points selected by ``first`` minus that over ``second`` (each a selection of
    :func:`_pmap_points`: band, wob_band, resonance)."""
    def diff(model):
        means = []
        for key in ("first", "second"):
            sub = {k: v for k, v in claim.items() if k not in ("first", "second", "band", "wob_band", "resonance")}
            means.append(pmap_stat(src, {**sub, **claim[key], "model": model, "reduce": "mean"}))
        return None if None in means else means[0] - means[1]
    return _per_model(claim, diff)


@quantity
def pmap_severe_given_contact_minus_without(src, claim):
    """P(severe | contact) - P(severe | no contact), pooled over the samples of the selected points: whether the
    impact raises (> 0) or lowers (< 0) the chance of severe torsion there."""
    def diff(model):
        pm, sel = _pmap_points(src, claim, model)
        if pm is None:
            return None
        sev, con = pm.severe[sel].ravel(), pm.contact[sel].ravel()
        ok = np.isfinite(sev) & np.isfinite(con)
        sev, con = sev[ok], con[ok] == 1
        if not con.any() or con.all():
            return None
        return float(sev[con].mean() - sev[~con].mean())
    return _per_model(claim, diff)


# ======================================================================== second round (issue 37)
# The quantities of the claims added or re-ruled in the second round: the damping fits of Sec. 4.1
# and Fig. 4.1, the mesh convergence of Sec. 5.1, the worked example of Eq. 4.25, two runs of one
# drilling condition compared (Sec. 5.2, App. D), the resonance lines and whirl frequencies of the
# maps (Sec. 5.3.3), the dispersion's trend (Fig. 5.18) and model 3's probability maps (Sec. 5.4.3).
PARTING_LEVEL = 0.1  # two runs part when the bit speeds differ by > 10 % of Omega, or r by > 10 % of its peak


@quantity
def polynomial_dropped_point_error(src, claim):
    """Largest |xi_fit - xi_table| / xi_table of model 3 at the points of Table 4.1 its fit leaves out
    (``damping.polynomial_dropped_points``): how far the interpolant passes from the points the text drops."""
    from .damping import fit_damping, reference_points

    if src.params is None:
        return None
    wstar, xi = reference_points(src.params)
    fit = fit_damping(src.params, "polynomial")
    dropped = np.setdiff1d(np.arange(wstar.size), fit.used_points)
    if dropped.size == 0:
        return None
    return float(np.max(np.abs(fit.ratio(wstar[dropped]) - xi[dropped]) / xi[dropped]))


@quantity
def damping_ratio_relative_gap(src, claim):
    """(xi_first - xi_second) / xi_second of two laws over the dimensionless band ``wstar`` ([low, high];
    ``high: threshold`` is the dimensionless frequency threshold ``analysis.frequency_threshold`` over
    omega_1 of the linear model), reduced by ``reduce`` (min or max) over a log-spaced grid of 200 points."""
    from .damping import fit_damping

    lm = src.linear_model()
    if lm is None or src.params is None or "omega_1_rad_s" not in lm:
        return None
    low, high = claim["wstar"]
    if high == "threshold":
        high = 2 * np.pi * float(src.params.analysis["frequency_threshold"]) / float(lm["omega_1_rad_s"])
    w = np.geomspace(float(low), float(high), 200)
    a, b = (fit_damping(src.params, claim[k]).ratio(w) for k in ("first", "second"))
    return float(getattr(np, claim["reduce"])((a - b) / b))


def _mesh_frequencies(src, family: str, mesh: str):
    """The ``family`` natural frequencies of ``mesh`` and of the finest mesh of the convergence study."""
    mc = src.modal_convergence()
    hz = (mc or {}).get("hz", {})
    key, ref = f"{family}/{mesh}", f"{family}/{mc['meshes'][-1]}" if mc else None
    return (hz[key], hz[ref]) if key in hz and ref in hz else (None, None)


@quantity
def mesh_frequency_difference(src, claim):
    """Largest relative difference between the ``family`` (torsional / lateral) natural frequencies of
    ``mesh`` and of the finest mesh of the convergence study, over the finest mesh's modes below the
    frequency threshold (``analysis.frequency_threshold``)."""
    f, ref = _mesh_frequencies(src, claim["family"], claim["mesh"])
    if f is None:
        return None
    below = ref[ref <= float(src.params.analysis["frequency_threshold"])]
    n = below.size
    if n == 0 or f.size < n:
        return None
    return float(np.max(np.abs(f[:n] - below) / below))


@quantity
def torsional_over_lateral_below_threshold(src, claim):
    """Torsional over lateral (one direction) natural frequencies below the threshold (the linear model)."""
    lm = src.linear_model()
    n = (lm or {}).get("modes_below_threshold", {})
    if "torsion" not in n or "y" not in n:
        return None
    return float(n["torsion"]) / float(n["y"]) if n["y"] else None


@quantity
def mac_diverges(src, claim):
    """Whether some compared lateral mode of ``mesh`` has a MAC against the reference mesh below
    ``analysis.mac_converged`` (the text's 0.99): the subspace MAC (near-degenerate pairs as one span) where
    the file stores it, else the MAC of each mode."""
    mc = src.modal_convergence()
    if mc is None or claim["mesh"] not in mc["meshes"]:
        return None
    mac = mc.get("mac_subspace", {}).get(claim["mesh"], mc["mac"][claim["mesh"]])
    return bool(np.any(mac < float(src.params.analysis["mac_converged"])))


EQ_4_23_G = np.array([[1.0983, 0.0164, -0.0453], [0.0164, 0.9889, -0.0022], [-0.0453, -0.0022, 1.0179]])
# Eq. 4.25 printed as C_ij / sqrt(xi_i w_i xi_j w_j): the diagonal carries 2 xi_i w_i, hence the factor 2.
EQ_4_25_PRINTED = np.array([[2.190, 0.032, 0.091], [0.032, 1.978, -0.004], [0.091, -0.004, 2.036]])


@quantity
def eq_4_25_example(src, claim):
    """The worked example of Eqs. 4.21-4.25 recomputed with :func:`drillstring.stochastic.random_modal_damping`:
    ``measure: max_error`` the largest |ours - printed| of the normalised coefficients, ``measure:
    positive_definite`` whether the example's G of Eq. 4.23 is symmetric positive definite (a member of the
    ensemble's support)."""
    from .stochastic import random_modal_damping

    if claim["measure"] == "positive_definite":
        return bool(np.allclose(EQ_4_23_G, EQ_4_23_G.T) and np.all(np.linalg.eigvalsh(EQ_4_23_G) > 0))
    xw = np.array([0.7, 1.9, 4.3])  # any positive xi_i w_i: the normalised coefficients do not depend on them
    C = random_modal_damping(2 * xw, EQ_4_23_G)
    ours = C / np.sqrt(np.outer(xw, xw))
    return float(np.max(np.abs(ours - EQ_4_25_PRINTED)))


# ---------------------------------------------------------- two runs of one drilling condition
def _pair(src, claim):
    """The two runs a pair claim compares at case ``at``: ``complete_simplified`` (Sec. 5.2, the full-DOF
    models with and without the geometric forces) or ``reduced_complete`` (App. D, the 500-mode model of the
    simplified string, Rayleigh damping, against the complete full-DOF model)."""
    case = claim["at"]
    if claim["pair"] == "complete_simplified":
        return src.full_run(case, "complete"), src.full_run(case, "simplified")
    if claim["pair"] == "reduced_complete":
        return src.reduced_run(case, "rayleigh"), src.full_run(case, "complete")
    raise KeyError(claim["pair"])


def _first_contact(run) -> float | None:
    from .regimes import first_contact_s

    return first_contact_s(run.t, run.radial_ratio_max)


def _common(a, b):
    """Both runs on the instants of ``a`` that ``b`` also covers."""
    t = a.t[a.t <= b.t[-1] + 1e-9]
    return (t, a.radial[: t.size], a.bit_speed[: t.size],
            np.interp(t, b.t, b.radial), np.interp(t, b.t, b.bit_speed))


def parting_time(t, r_a, s_a, r_b, s_b, omega: float, level: float = PARTING_LEVEL) -> float | None:
    """First instant (s) at which two runs part: the bit speeds differ by more than ``level`` * Omega, or the
    radial displacements by more than ``level`` times the larger peak radial displacement of the two runs;
    None if they never do."""
    scale = max(float(np.max(r_a)), float(np.max(r_b)))
    apart = np.flatnonzero((np.abs(s_a - s_b) > level * omega) | (np.abs(r_a - r_b) > level * scale))
    return float(t[apart[0]]) if apart.size else None


def _regime_flags(run, params) -> dict:
    reg = run.regime
    before = reg.get("severity_before_contact")
    thr = float(params.analysis["severity_threshold"])
    return {"severe": bool(reg["severe"]), "backward_whirl": bool(reg["backward_whirl"]),
            "contact": bool(reg["contact"]),
            "severe_before_contact": None if before is None or not np.isfinite(float(before)) else float(before) > thr}


def stick_slip_period(t, speed) -> float | None:
    """Period (s) of the dominant oscillation of the bit speed: the peak of the spectrum of the de-meaned,
    Hann-windowed signal, refined by a parabola through the peak and its neighbours."""
    x = (speed - speed.mean()) * np.hanning(speed.size)
    spec = np.abs(np.fft.rfft(x))
    dt = float(t[1] - t[0])
    k = int(np.argmax(spec[1:])) + 1
    if k + 1 >= spec.size:
        return None
    a, b, c = np.log(spec[k - 1: k + 2] + 1e-300)
    shift = 0.5 * (a - c) / (a - 2 * b + c) if (a - 2 * b + c) != 0 else 0.0
    return 1.0 / ((k + shift) / (speed.size * dt))


def phase_lag_cycles(t, s_a, s_b, period: float) -> float:
    """Lag of ``s_b`` behind ``s_a`` in cycles, in [-0.5, 0.5): the shift (within half a period either way)
    that maximises their cross-correlation, over the period."""
    dt = float(t[1] - t[0])
    n = int(round(0.5 * period / dt))
    a, b = s_a - s_a.mean(), s_b - s_b.mean()
    lags = np.arange(-n, n + 1)
    corr = [np.dot(a[max(0, -k): a.size - max(0, k)], b[max(0, k): b.size - max(0, -k)]) for k in lags]
    return float(lags[int(np.argmax(corr))] * dt / period)


@quantity
def pair_measure(src, claim):
    """A comparison of the two runs of a pair (:func:`_pair`) at case ``at`` (``measure``):

    * ``same_regime``: the regime flags listed in ``fields`` are the same in both runs (severe,
      backward_whirl, contact, severe_before_contact: S before the first impact above the threshold);
    * ``severity_difference``: |S_a - S_b| / max(S_a, S_b, 0.1) over each run's steady window;
    * ``mean_radial_difference``: |a - b| / max(a, b) of the mean r / r_c of the steady window;
    * ``parting_after_contact_s``: the parting time (:func:`parting_time`) minus the earlier first contact
      of the two runs (None when they never part or never touch);
    * ``parted``: whether the runs part at all;
    * ``first_contact_difference_s``: |first contact of a - that of b| (any node);
    * ``period_difference``: relative difference of the stick-slip periods over the steady window;
    * ``phase_lag_late_cycles`` / ``phase_lag_growth_cycles``: the lag of b behind a over the steady window
      (the last ``analysis.steady_state_fraction`` of the common span), in cycles of a's period, and its
      magnitude there minus its magnitude over the window of the same length that starts at a fifth of the
      span (after the start-up).
    """
    a, b = _pair(src, claim)
    if a is None or b is None:
        return None
    how = claim["measure"]
    omega = 2 * np.pi * float(claim["top_hz"])  # the case's top speed (drillstring.claims.judge)
    if how == "same_regime":
        fa, fb = _regime_flags(a, src.params), _regime_flags(b, src.params)
        pairs = [(fa[k], fb[k]) for k in claim["fields"]]
        return None if any(x is None or y is None for x, y in pairs) else all(x == y for x, y in pairs)
    if how == "severity_difference":
        sa, sb = float(a.regime["severity_index"]), float(b.regime["severity_index"])
        return abs(sa - sb) / max(sa, sb, 0.1)
    if how == "mean_radial_difference":
        ra, rb = (float(r.regime["mean_radial_over_clearance_observation"]) for r in (a, b))
        return abs(ra - rb) / max(ra, rb)
    t, r_a, s_a, r_b, s_b = _common(a, b)
    if how in ("parted", "parting_after_contact_s"):
        tp = parting_time(t, r_a, s_a, r_b, s_b, omega)
        if how == "parted":
            return tp is not None
        contacts = [c for c in (_first_contact(a), _first_contact(b)) if c is not None]
        return None if tp is None or not contacts else tp - min(contacts)
    if how == "first_contact_difference_s":
        ca, cb = _first_contact(a), _first_contact(b)
        return None if ca is None or cb is None else abs(ca - cb)
    fraction = float(src.params.analysis["steady_state_fraction"])
    late = t >= t[-1] - fraction * (t[-1] - t[0])
    pa, pb = stick_slip_period(t[late], s_a[late]), stick_slip_period(t[late], s_b[late])
    if pa is None or pb is None:
        return None
    if how == "period_difference":
        return abs(pa - pb) / pa
    lag_late = phase_lag_cycles(t[late], s_a[late], s_b[late], pa)
    if how == "phase_lag_late_cycles":
        return lag_late
    start = t[0] + 0.2 * (t[-1] - t[0])
    early = (t >= start) & (t < start + fraction * (t[-1] - t[0]))
    lag_early = phase_lag_cycles(t[early], s_a[early], s_b[early], pa)
    return abs(lag_late) - abs(lag_early)


# ---------------------------------------------------------- the maps' lines and frequencies
@quantity
def map_resonance_shift(src, claim):
    """How far the resonance lines of a dynamic map move across its W_ob range: the least-squares slope of
    the mean speed of the points whose linear steady unbalance orbit reaches the clearance, row by row
    (rows with such a point), times the W_ob range; ``measure: steps`` in rpm steps of the grid,
    ``measure: range_share`` over the grid's rpm range (absolute values)."""
    m = _map(src, claim)
    if m is None or m.linear_ratio is None:
        return None
    on = m.linear_ratio >= 1.0
    rows = [i for i in range(m.wob.size) if on[i].any()]
    if len(rows) < 2:
        return None
    w = m.wob[rows].astype(float)
    centre = np.array([m.rpm[on[i]].mean() for i in rows])
    slope = np.polyfit(w, centre, 1)[0]
    shift = abs(slope * (m.wob.max() - m.wob.min()))
    if claim["measure"] == "steps":
        return float(shift / np.min(np.diff(np.sort(m.rpm))))
    return float(shift / (m.rpm.max() - m.rpm.min()))


@quantity
def map_backward_frequencies_at_one_speed(src, claim):
    """The most distinct backward-whirl frequencies among the points of one speed (column) of a dynamic
    map; two frequencies are distinct when they differ by more than 10 % of the larger."""
    m = _map(src, claim)
    if m is None or m.whirl_frequency_hz is None:
        return None
    best = 0
    for j in range(m.rpm.size):
        f = np.sort(np.abs(m.whirl_frequency_hz[(m.backward_whirl[:, j] == 1), j]))
        f = f[np.isfinite(f)]
        distinct = []
        for x in f:
            if not distinct or x > 1.1 * distinct[-1]:
                distinct.append(x)
        best = max(best, len(distinct))
    return best


# ---------------------------------------------------------- the dispersion and model 3's probability maps
@quantity
def dispersion_trend_correlation(src, claim):
    """Smallest over the laws of Spearman's rank correlation between each mode's mean random damping ratio
    at ``delta`` and its deterministic ratio: whether the dispersion keeps xi(omega)'s trend (Fig. 5.18)."""
    from scipy.stats import spearmanr

    a = src.dispersion_arrays()
    if a is None:
        return None
    rho = [spearmanr(a[f"{law}/{claim['delta']:g}/xi_samples"].mean(axis=0), a[f"{law}/xi_det"]).statistic
           for law in DAMPING_MODELS if f"{law}/xi_det" in a]
    return float(min(rho)) if rho else None


@quantity
def pmap_backward_severe_minus_calm(src, claim):
    """Mean P(backward) over the points with P(severe) >= 0.5 minus that over the points with P(severe) < 0.5:
    whether the severe zone goes with backward whirl (None where either set is empty)."""
    def diff(model):
        pm, sel = _pmap_points(src, claim, model)
        if pm is None:
            return None
        ps, pb = pm.p_severe[sel], pm.p_backward[sel]
        ok = np.isfinite(ps) & np.isfinite(pb)
        hi, lo = ok & (ps >= 0.5), ok & (ps < 0.5)
        return None if not hi.any() or not lo.any() else float(pb[hi].mean() - pb[lo].mean())
    return _per_model(claim, diff)


def _contact_raise(pm: ProbabilityFields, sel: np.ndarray) -> float | None:
    """Mean over the selected points that have valid samples both in contact and clear of the wall of
    P(severe | contact) - P(severe | no contact) at that point: what the contact does to the torsion at the
    same drilling condition, the random damping deciding which samples touch (None without such points)."""
    raise_ = []
    for i, j in zip(*np.nonzero(sel)):
        sev, con = pm.severe[i, j], pm.contact[i, j]
        ok = np.isfinite(sev) & np.isfinite(con)
        sev, con = sev[ok], con[ok] == 1
        if con.any() and (~con).any():
            raise_.append(sev[con].mean() - sev[~con].mean())
    return float(np.mean(raise_)) if raise_ else None


@quantity
def pmap_contact_raise(src, claim):
    """:func:`_contact_raise` over the points of ``band`` / ``wob_band``; with ``minus: {band: ...}`` its value
    there minus that over the points of the ``minus`` selection (None where either is unknown)."""
    def value(model):
        pm, sel = _pmap_points(src, claim, model)
        if pm is None:
            return None
        here = _contact_raise(pm, sel)
        if "minus" not in claim or here is None:
            return here
        sub = {k: v for k, v in claim.items() if k not in ("band", "wob_band", "minus")}
        pm2, sel2 = _pmap_points(src, {**sub, **claim["minus"]}, model)
        there = _contact_raise(pm2, sel2)
        return None if there is None else here - there
    return _per_model(claim, value)


# ---------------------------------------------------------------- quantities read as the text's words say
# The MAC with each near-degenerate group of modes as one subspace (drillstring.modal.mac_subspace_diagonal, stored
# by the workflow as ``mac_subspace/<mesh>``), and the FRF bands read at the resonances.


def _mode_index_or_past(mac, mode: int | None, claim) -> int | None:
    """``mode`` (1-based) where one was found; else one past the last compared mode if the compared modes
    reach beyond the interval the claim's value part accepts (the mesh diverges later than the text says), else
    None (also for a claim without a value part: no mode among the compared ones)."""
    if mode is not None or "value" not in claim:
        return mode
    return int(mac.size) + 1 if mac.size > accepted_interval(claim["value"])[1] else None


def _mac_subspace(src, claim):
    mc = src.modal_convergence()
    return None if mc is None else mc.get("mac_subspace", {}).get(claim["mesh"])


def _mac_level(src) -> float:
    return float(src.params.analysis["mac_converged"])


@quantity
def mac_subspace_first_divergent_mode(src, claim):
    """First lateral mode (1-based) of ``claim['mesh']`` whose subspace MAC (near-degenerate pairs as one span)
    falls below ``analysis.mac_converged``; past the compared modes as :func:`mac_first_divergent_mode`."""
    mac = _mac_subspace(src, claim)
    if mac is None:
        return None
    bad = np.flatnonzero(mac < _mac_level(src))
    return _mode_index_or_past(mac, int(bad[0]) + 1 if bad.size else None, claim)


@quantity
def mac_subspace_sustained_drop_mode(src, claim):
    """First lateral mode (1-based) of ``claim['mesh']`` from which the subspace MAC stays below
    ``analysis.mac_converged``: at least ``drop_count`` of the ``drop_window`` modes from it on
    (:func:`drillstring.modal.first_sustained_drop`); past the compared modes as :func:`mac_first_divergent_mode`."""
    from .modal import first_sustained_drop

    mac = _mac_subspace(src, claim)
    if mac is None:
        return None
    mode = first_sustained_drop(mac, _mac_level(src), int(claim["drop_count"]), int(claim["drop_window"]))
    return _mode_index_or_past(mac, mode, claim)


@quantity
def frf_band_width_at_resonances(src, claim):
    """Relative width (max / min - 1) of a model's ``response`` band (``prop`` or ``nonprop``, default nonprop)
    at dispersion ``delta`` at its natural frequencies in ``window`` (Hz, [low, high); default the whole
    interval), reduced by ``reduce`` (mean or max): how much the random damping moves the resonant peaks, where
    the damping sets the response.  The natural frequencies are those the bands' grid holds (the file's
    ``natural_frequencies_hz``); None without them."""
    def width(model):
        frf = src.frf()
        if frf is None or model not in frf["models"] or "natural_frequencies_hz" not in frf["meta"]:
            return None
        f, f_n = frf["frequency_hz"], np.asarray(frf["meta"]["natural_frequencies_hz"], float)
        lo, hi = claim.get("window", [f.min(), f.max() + 1.0])
        f_n = f_n[(f_n >= lo) & (f_n < hi)]
        if not f_n.size:
            return None
        at = np.searchsorted(f, f_n).clip(0, f.size - 1)
        at = np.where(np.abs(f[at] - f_n) <= np.abs(f[at - 1] - f_n), at, at - 1)  # the grid point of each mode
        b_lo, b_hi = frf["bands"][f"{model}/{float(claim['delta']):g}/{claim.get('response', 'nonprop')}"]
        return float(getattr(np, claim.get("reduce", "mean"))(b_hi[at] / b_lo[at] - 1.0))
    return _per_model(claim, width)


@quantity
def impact_torsion_share(src, claim):
    """Share of the model-1 map's points at which the wall itself brings the torsion to ``torsion_level`` or
    above: S of the map's run at least the level, S of the same point without the wall below it
    (drillstring.mechanisms, the points with contact or backward whirl; the others have no contact to
    cause it).  Torsion caused by the impact, not stick-slip that happens to touch."""
    mech = src.mechanisms() if hasattr(src, "mechanisms") else None
    if mech is None:
        return None
    level = float(claim["torsion_level"])
    hits = [p for p in mech["points"] if p.get("no_wall_severity_index") is not None
            and p["severity_index"] >= level > p["no_wall_severity_index"]]
    return len(hits) / float(mech["counts"]["points"]) if mech["counts"]["points"] else None
