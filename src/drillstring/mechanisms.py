"""Which mechanism puts a point of the dynamic map in contact or backward whirl (issue 38).

The text names two: "torsional vibrations may lead to impact and backward whirl", and "most of the impact
regions are associated with some resonance" (Sec. 5.3.3).  Each point of a dynamic map (Rayleigh by default)
that touches the wall or whirls backward in its steady window is run again with the torsion locked
(every torsion DOF held at the top drive's rotation Omega t, :data:`drillstring.integrator.TORSION_MODES`:
no stick-slip, S = 0), from the same start as the map's runs (rest: the lateral families at rest while
the string turns at Omega from t = 0), and classified, by a rule fixed before any run:

* ``stick_slip_driven``: none of its flags (contact, backward whirl) survives the lock;
* ``resonance_driven``: one survives, and the linear steady unbalance orbit reaches the clearance
  (``linear_radial_over_clearance >= 1``, :meth:`drillstring.timedomain.TimeDomainModel.steady_unbalance_radius`);
* ``other``: one survives, and the linear orbit stays inside the clearance.

The locked run is repeated from the linear steady orbit (:meth:`~drillstring.timedomain.TimeDomainModel.steady_unbalance_state`),
which has no start-up transient: a contact or backward whirl that the locked run from rest keeps and this
one does not was started by the transient and then sustains itself (``self_sustained``); the rule applied
to this run gives ``mechanism_from_orbit``.

Each such point is also run without the wall (the borehole widened to :data:`NO_WALL_HOLE`, nothing else
changed), so that ``impact_severity = S(wall) - S(no wall)``, the severity the impacts add or take, can
be read beside the class.  Shares are given per speed band of :data:`drillstring.map_analysis.SPEED_BANDS`.
:func:`severe_zone_without_wall` puts those runs back into the map: the severe zone as it would be without the
wall, and whether its onset recedes with the speed (the text's wedge, Sec. 5.3.3) with and without it.
"""

from __future__ import annotations

import time
import warnings
from pathlib import Path

import numpy as np

from .config import ConfigError, ModelParameters
from .indicators import severe_onset, severe_zone_recedes
from .map_analysis import SPEED_BANDS
from .units import ImplausibleValueWarning

__all__ = ["CLASSES", "NO_WALL_HOLE", "POINT_FIELDS", "classify", "classify_point", "free_runs_from_map", "band_shares",
           "severe_zone_without_wall"]

CLASSES = ("stick_slip_driven", "resonance_driven", "other")
#: borehole diameter (m) of the runs "without the wall": beyond the reach of any orbit of the string
NO_WALL_HOLE = 100.0
#: the fields of each classified point (:func:`classify`), in the order they are written
POINT_FIELDS = {
    "wob_kN": "weight on bit (kN)",
    "rpm": "top-drive speed (rpm)",
    "band": "speed band of SPEED_BANDS holding rpm, as 'lo-hi' (None: between bands)",
    "severity_index": "S of the free run (the map's point)",
    "contact": "the free run touches the wall in its steady window",
    "backward_whirl": "the free run's dominant whirl is backward",
    "locked_contact": "the torsion-locked run touches the wall in its steady window",
    "locked_backward_whirl": "the torsion-locked run's dominant whirl is backward",
    "locked_severity_index": "S of the torsion-locked run (0 by construction)",
    "first_contact_s": "first contact of the free run (s)",
    "locked_first_contact_s": "first contact of the torsion-locked run (s; NaN: none)",
    "orbit_contact": "the torsion-locked run started on the linear steady orbit touches the wall in its steady window",
    "orbit_backward_whirl": "the torsion-locked run started on the linear steady orbit whirls backward",
    "self_sustained": "a flag that the locked run from rest keeps and the one from the orbit loses",
    "linear_radial_over_clearance": "largest r / r_c of the linear steady unbalance orbit",
    "no_wall_severity_index": "S of the same point without the wall",
    "no_wall_backward_whirl": "the run without the wall whirls backward",
    "no_wall_severe": "S of the run without the wall exceeds analysis.severity_threshold: stick-slip without impacts",
    "impact_severity": "severity_index - no_wall_severity_index: the severity the impacts add",
    "mechanism": "stick_slip_driven, resonance_driven or other (module docstring)",
    "mechanism_from_orbit": "the same rule with the locked run started on the linear steady orbit",
}


def classify_point(contact: bool, backward: bool, locked_contact: bool, locked_backward: bool,
                   linear_ratio: float) -> str:
    """The class of one flagged point (the rule of the module docstring)."""
    survives = (contact and locked_contact) or (backward and locked_backward)
    if not survives:
        return "stick_slip_driven"
    return "resonance_driven" if linear_ratio >= 1.0 else "other"


def _band(rpm: float, bands) -> str | None:
    for lo, hi in bands:
        if lo <= rpm <= hi:
            return f"{lo:g}-{hi:g}"
    return None


def _regimes(model, rpm, damping: str, duration: float, output_dt: float, torsion: str, **start):
    from .integrator import simulate

    res = simulate(model, rpm, damping, duration=duration, output_dt=output_dt, on_divergence="flag", torsion=torsion,
                   **start)
    return model.regime(res)


def free_runs_from_map(path: str | Path, params: ModelParameters, damping: str = "rayleigh") -> dict:
    """The free runs of a dynamic map file (``drillstring map``): ``rows``, ``{wob_kN: {rpm: (S, contact,
    backward, linear ratio, diverged, first contact)}}``, with its ``duration_s``, ``profile`` and grid (``wob``, ``rpm``);
    refuses a missing file, a damaged one (its checksum, :func:`drillstring.results.files.read_dataset`), a map of
    other parameters or a torsion-locked map."""
    from .results.files import read_dataset

    if not Path(path).is_file():
        raise ConfigError(f"map = {str(path)!r}: no such file; make it with drillstring map, or leave --map out")
    ds = read_dataset(path)
    if ds.attrs.get("parameter_hash") != params.hash:
        raise ConfigError(f"map = {str(path)!r}: made with parameters {ds.attrs.get('parameter_hash')!r}, not the "
                          f"model's {params.hash!r}; rerun the map or give the model file it was made with")
    if str(ds.attrs.get("torsion", "free")) != "free":
        raise ConfigError(f"map = {str(path)!r}: a torsion-{ds.attrs['torsion']} map; the classification starts from a free one")
    if damping not in list(ds["damping"].values):
        raise ConfigError(f"damping = {damping!r}: not in the map {str(path)!r} (it has {list(ds['damping'].values)})")
    d = ds.sel(damping=damping)
    out = {}
    for wob in d["wob"].values:
        row = {}
        for rpm in d["rpm"].values:
            p = d.sel(wob=wob, rpm=rpm)
            row[float(rpm)] = (float(p["severity_index"]), int(p["contact"]) == 1, int(p["backward_whirl"]) == 1,
                               float(p["linear_radial_over_clearance"]), int(p["diverged"]) == 1,
                               float(p["first_contact_s"]))
        out[float(wob)] = row
    profile = ds.attrs.get("profile")
    return {"rows": out, "duration_s": float(ds.attrs["duration_s"]), "profile": profile,
            "wob": [float(w) for w in d["wob"].values], "rpm": [float(r) for r in d["rpm"].values]}


def classify(params: ModelParameters, wob_kN, rpm, duration: float, mesh: str = "4n", damping: str = "rayleigh",
             output_dt: float = 0.01, free: dict | None = None, no_wall: bool = True, n_modes: int | None = None,
             log=None) -> dict:
    """Classify every flagged point of the grid ``wob_kN x rpm`` (module docstring).

    ``n_modes``: modes of the reduced model (default ``analysis.reduced_modes``, as the maps).
    ``free``: the free runs of the grid from a map (:func:`free_runs_from_map`'s ``rows``), or None to run
    them here (the same batched call as the map's, so the same numbers).  Each W_ob row takes one batched
    call per variant: free (unless given), locked from rest, locked from the linear orbit and, with
    ``no_wall``, without the wall, the last three for the flagged speeds only.  Returns ``points`` (a list of :data:`POINT_FIELDS` records, the flagged
    points only), ``counts`` (points run, flagged, diverged) and the band shares (:func:`band_shares`) of
    ``mechanism`` (``bands``) and of ``mechanism_from_orbit`` (``bands_from_orbit``).
    """
    from .timedomain import TimeDomainModel

    rpm = np.atleast_1d(np.asarray(rpm, float))
    wide = None
    if no_wall:
        with warnings.catch_warnings():  # the hole is meant to be implausible: no wall within reach
            warnings.simplefilter("ignore", ImplausibleValueWarning)
            wide = params.replace_value("borehole.diameter", NO_WALL_HOLE)
    points, counts = [], {"points": 0, "flagged": 0, "diverged": 0}
    t0 = time.perf_counter()
    for wob in np.atleast_1d(np.asarray(wob_kN, float)):
        model = TimeDomainModel(params, mesh, wob * 1e3, kind="reduced", n_modes=n_modes)
        linear = (model.steady_unbalance_radius(rpm, damping) / model.r_c[None, :]).max(axis=1)
        if free is None:
            reg = _regimes(model, rpm, damping, duration, output_dt, "free")
            rows = [(float(reg.severity_index[i]), bool(reg.contact[i]), bool(reg.backward_whirl[i]),
                     float(linear[i]), bool(reg.diverged[i]), float(reg.first_contact_s[i])) for i in range(rpm.size)]
        else:
            if float(wob) not in free or any(float(r) not in free[float(wob)] for r in rpm):
                raise ConfigError(f"map: has no point at W_ob = {wob:g} kN for every speed of {rpm.tolist()} rpm")
            rows = [free[float(wob)][float(r)] for r in rpm]
        counts["points"] += rpm.size
        counts["diverged"] += sum(r[4] for r in rows)
        flagged = [i for i, r in enumerate(rows) if not r[4] and (r[1] or r[2])]
        counts["flagged"] += len(flagged)
        if not flagged:
            continue
        sub = rpm[flagged]
        locked = _regimes(model, sub, damping, duration, output_dt, "locked")
        x0, v0 = model.steady_unbalance_state(sub, damping)
        orbit = _regimes(model, sub, damping, duration, output_dt, "locked", initial_displacement=x0,
                         initial_velocity=v0)
        open_hole = None
        if wide is not None:
            open_hole = _regimes(TimeDomainModel(wide, mesh, wob * 1e3, kind="reduced", n_modes=n_modes, modal=model.modal), sub,
                                 damping, duration, output_dt, "free")
        for j, i in enumerate(flagged):
            S, contact, backward, _, _, first = rows[i]
            lc, lb = bool(locked.contact[j]), bool(locked.backward_whirl[j])
            oc, ob = bool(orbit.contact[j]), bool(orbit.backward_whirl[j])
            rec = {"wob_kN": float(wob), "rpm": float(rpm[i]), "band": _band(float(rpm[i]), SPEED_BANDS),
                   "severity_index": S, "contact": contact, "backward_whirl": backward,
                   "locked_contact": lc, "locked_backward_whirl": lb,
                   "locked_severity_index": float(locked.severity_index[j]), "first_contact_s": first,
                   "locked_first_contact_s": float(locked.first_contact_s[j]),
                   "orbit_contact": oc, "orbit_backward_whirl": ob,
                   "self_sustained": bool((contact and lc and not oc) or (backward and lb and not ob)),
                   "linear_radial_over_clearance": float(linear[i]),
                   "no_wall_severity_index": float(open_hole.severity_index[j]) if open_hole else float("nan"),
                   "no_wall_backward_whirl": bool(open_hole.backward_whirl[j]) if open_hole else None,
                   "no_wall_severe": bool(open_hole.severe[j]) if open_hole else None}
            rec["impact_severity"] = S - rec["no_wall_severity_index"]
            rec["mechanism"] = classify_point(contact, backward, lc, lb, float(linear[i]))
            rec["mechanism_from_orbit"] = classify_point(contact, backward, oc, ob, float(linear[i]))
            points.append(rec)
        if log is not None:
            log(f"W_ob {wob:g} kN: {len(flagged)} of {rpm.size} points flagged, {time.perf_counter() - t0:.0f} s")
    return {"points": points, "counts": counts, "bands": band_shares(points),
            "bands_from_orbit": band_shares(points, key="mechanism_from_orbit"), "duration_s": float(duration),
            "damping": damping, "mesh": mesh, "fields": POINT_FIELDS, "classes": list(CLASSES),
            "wall_time_s": time.perf_counter() - t0}


def band_shares(points: list[dict], bands=SPEED_BANDS, key: str = "mechanism") -> dict:
    """Per speed band ``'lo-hi'``: the flagged points, and each class's count and share of them (the class in
    ``key``: ``mechanism`` or ``mechanism_from_orbit``), the self-sustained ones and those in stick-slip
    without the wall (``no_wall_severe``)."""
    out = {}
    for lo, hi in bands:
        name = f"{lo:g}-{hi:g}"
        mine = [p for p in points if p["band"] == name]
        n = len(mine)

        def entry(hits):
            return {"count": hits, "share": hits / n if n else float("nan")}

        out[name] = {"flagged": n, **{c: entry(sum(p[key] == c for p in mine)) for c in CLASSES},
                     "self_sustained": entry(sum(p["self_sustained"] for p in mine)),
                     "no_wall_severe": entry(sum(bool(p["no_wall_severe"]) for p in mine))}
    return out


def severe_zone_without_wall(wob, rpm, severity_index, points: list[dict], threshold: float) -> dict:
    """The map's severe zone with the wall and as it is without it, from the runs of :func:`classify`.

    ``severity_index`` (W_ob x rpm) is the map's S; at every classified point (contact or backward whirl) the S of
    the run without the wall (``no_wall_severity_index``) replaces it; the other points never touch in their steady
    window, and keep theirs.  For both fields: the onset of :func:`drillstring.indicators.severe_onset` (the lightest
    W_ob with S > ``threshold`` at each speed), whether it recedes with the speed
    (:func:`~drillstring.indicators.severe_zone_recedes`) and the count of severe points; and the points that the
    wall takes out of the zone (severe without it, not with it) and puts into it.
    """
    wob, rpm = np.asarray(wob, float), np.asarray(rpm, float)
    with_wall = np.asarray(severity_index, float)
    if with_wall.shape != (wob.size, rpm.size):
        raise ConfigError(f"severity_index: shape {with_wall.shape}; expected (W_ob, rpm) = ({wob.size}, {rpm.size})")
    without = with_wall.copy()
    for p in points:
        i = np.flatnonzero(np.isclose(wob, p["wob_kN"]))
        j = np.flatnonzero(np.isclose(rpm, p["rpm"]))
        if not (i.size and j.size):
            raise ConfigError(f"point (W_ob {p['wob_kN']} kN, {p['rpm']} rpm): not on the map's grid")
        s = p.get("no_wall_severity_index")
        without[i[0], j[0]] = np.nan if s is None else float(s)
    out = {}
    for name, field in (("with_wall", with_wall), ("without_wall", without)):
        with np.errstate(invalid="ignore"):
            severe = (field > threshold).astype(int)
        onset = severe_onset(wob, rpm, severe)
        out[name] = {"onset_kN": {f"{r:g}": w for r, w in onset.items()}, "recedes": severe_zone_recedes(onset),
                     "severe_points": int(severe.sum())}
    with np.errstate(invalid="ignore"):
        taken = (without > threshold) & ~(with_wall > threshold)
        added = (with_wall > threshold) & ~(without > threshold)
    out["taken_by_wall"] = [[float(wob[i]), float(rpm[j])] for i, j in zip(*np.nonzero(taken))]
    out["added_by_wall"] = [[float(wob[i]), float(rpm[j])] for i, j in zip(*np.nonzero(added))]
    out["threshold"] = float(threshold)
    return out
