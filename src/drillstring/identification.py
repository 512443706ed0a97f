"""Identification of the stabilizers: the open values of the model, scored against the dissertation.

The dissertation's stabilizers are lateral springs of a "wall stiffness" ``k_bw`` whose positions and
stiffness it does not give.  :func:`candidates` expands ``config/identification.yaml`` into a fixed set
of layouts x stiffnesses; :func:`run_candidate` integrates, for one candidate, the drilling conditions
whose regimes the dissertation documents plus a coarse Rayleigh map (reduced model, start from rest,
the profile's duration) and :func:`score` checks every documented claim:

========  ==============================================================================
claim      passes when
========  ==============================================================================
c100_80    S < 0.1, forward whirl, the observation node does not touch the wall
c220_40    severe (S > 0.8) with S within 20 % of 1.328; forward whirl is scored apart
c160_105   backward whirl, the observation node touches the wall, S < 0.8
c220_60    severe, wall contact, backward whirl
map        contact at no more than 40 % of the coarse map; every severe point in the heavy-W_ob /
           slow-speed quarter (:func:`drillstring.indicators.stick_slip_corner`) and at least one there
========  ==============================================================================

The candidate that passes most claims is best; ties go to the smaller summed relative error of the
two severity indices the dissertation prints (1.328 and 0.634).

Every point also records the linear check of :meth:`TimeDomainModel.steady_unbalance_radius`: the
largest r / r_c of the steady unbalance orbit without wall, bit torque or start-up.  A point in wall
contact whose linear orbit stays inside the clearance was brought to the wall by the transient (or the
stick-slip), not by the steady unbalance.
"""

from __future__ import annotations

import logging
import math
import time
from pathlib import Path

import numpy as np
import yaml

from .config import ConfigError, ModelParameters, Profile, config_dir
from .indicators import stick_slip_corner

log = logging.getLogger("drillstring.identification")

__all__ = ["candidates", "layout_positions", "run_points", "run_candidate", "run_lever_arms", "score", "rank", "CLAIMS"]

CLAIMS = ("c100_80", "c220_40", "c220_40_forward", "c160_105", "c220_60", "map_contact", "map_severe_zone")


def _study(path: str | Path | None = None) -> dict:
    """The identification study file (default ``config/identification.yaml``), checked."""
    from .config import _non_finite, _path

    path = Path(path) if path is not None else config_dir() / "identification.yaml"
    try:
        doc = yaml.safe_load(path.read_text())
    except (OSError, UnicodeDecodeError, yaml.YAMLError) as exc:
        raise ConfigError(f"{path}: cannot read the identification study: {str(exc).splitlines()[0]}") from None
    for key in ("layouts", "stiffness", "claims"):
        if not isinstance(doc, dict) or key not in doc:
            raise ConfigError(f"{path}: missing key {key!r} (needs layouts, stiffness, claims)")
    bad = _non_finite(doc)
    if bad:
        where, value = bad[0]
        raise ConfigError(f"{path}: {_path(where)} = {value!r}: must be a finite number")
    return doc


def layout_positions(params: ModelParameters, spacing: float | None, sections) -> list[float]:
    """Stabilizer positions (m): every section junction, plus points at most ``spacing`` apart inside
    the named sections (evenly spread, none at a junction or the bit)."""
    ends = np.cumsum([s.length for s in params.sections])
    tops = np.concatenate([[0.0], ends[:-1]])
    names = [s.name for s in params.sections]
    pos = list(ends[:-1])  # the junctions
    for name in sections:
        if name not in names:
            raise ConfigError(f"identification layout: section {name!r} unknown; sections are {names}")
        k = names.index(name)
        n_inner = int(math.ceil(params.sections[k].length / float(spacing))) - 1
        step = params.sections[k].length / (n_inner + 1)
        pos += [tops[k] + step * j for j in range(1, n_inner + 1)]
    return sorted(round(float(p), 4) for p in pos)


def candidates(params: ModelParameters, profile: Profile | None = None, path=None) -> dict[str, dict]:
    """Candidate id -> {layout, stiffness, positions}, in a fixed order (layouts x stiffnesses).

    The profile's ``identification.candidates`` (``all`` or a list of ids) selects a subset.
    """
    study = _study(path)
    out = {}
    for name, lay in study["layouts"].items():
        spacing = lay["spacing"]["value"]
        positions = layout_positions(params, spacing, lay["sections"]["value"])
        for k in study["stiffness"]["value"]:
            k = float(k)
            if not (k > 0 and math.isfinite(k)):
                raise ConfigError(f"identification stiffness = {k!r}: must be finite and > 0 N/m")
            out[f"{name}-k{int(round(math.log10(k)))}"] = {"layout": name, "stiffness": k, "positions": positions}
    if profile is not None:
        wanted = profile["identification.candidates"]
        if wanted != "all":
            unknown = sorted(set(wanted) - set(out))
            if unknown:
                raise ConfigError(f"identification.candidates: {unknown} unknown; candidates are {list(out)}")
            out = {c: out[c] for c in wanted}
    return out


def _points(profile: Profile, claims: dict) -> dict[float, list[float]]:
    """W_ob (kN) -> sorted top speeds (rpm) to run: the claimed cases and the coarse map."""
    pts: dict[float, set] = {}
    for name, c in claims.items():
        if name != "map":
            pts.setdefault(float(c["wob"]), set()).add(float(c["rpm"]))
    for w in profile["identification.map_wob"]:
        for r in profile["identification.map_rpm"]:
            pts.setdefault(float(w), set()).add(float(r))
    return {w: sorted(r) for w, r in sorted(pts.items())}


def run_points(p: ModelParameters, profile: Profile, label: str = "", study=None) -> dict:
    """Regimes of the model ``p`` at every claimed case and on the coarse map (reduced model, Rayleigh)."""
    from .fem import BucklingError
    from .regimes import identify
    from .timedomain import TimeDomainModel, simulate

    study = _study(study)
    duration = float(profile["identification.duration"])
    mesh = profile["mesh.simulation"]
    points = {}
    t0 = time.perf_counter()
    status = "ok"
    for wob, rpms in _points(profile, study["claims"]).items():
        try:
            model = TimeDomainModel(p, mesh, wob * 1e3, kind="reduced")
        except BucklingError as exc:
            status = f"buckles at {wob:g} kN: {exc}"
            log.warning("%s: %s", label, status)
            break
        res = simulate(model, rpms, "rayleigh", duration=duration, output_dt=profile["identification.output_interval"],
                       on_divergence="flag")
        reg = identify(res, p.analysis["severity_threshold"], model.R_o[model.obs_node])
        # the linear check: the steady unbalance orbit without wall, bit torque or start-up transient
        linear = model.steady_unbalance_radius(rpms) / model.r_c[None, :]
        for i, rpm in enumerate(rpms):
            m = reg.member(i)
            m.pop("contact_positions_m")
            m["linear_max_radial_over_clearance"] = float(linear[i].max())
            m["linear_radial_over_clearance_observation"] = float(linear[i, model.obs_node])
            points[f"{wob:g}/{rpm:g}"] = m
        log.info("%s: W_ob %g kN, %d speeds, %.0f s wall", label, wob, len(rpms), time.perf_counter() - t0)
    return {"status": status, "duration_s": duration, "points": points,
            "map_wob": list(profile["identification.map_wob"]), "map_rpm": list(profile["identification.map_rpm"]),
            "wall_time_s": time.perf_counter() - t0}


def run_candidate(params: ModelParameters, profile: Profile, candidate: str, study=None) -> dict:
    """:func:`run_points` with the stabilizers of one candidate of the study file ``study``."""
    known = candidates(params, path=study)
    if candidate not in known:
        raise ConfigError(f"candidate = {candidate!r}: unknown; candidates are {list(known)}")
    cand = known[candidate]
    p = params.replace_value("stabilizers.positions", cand["positions"]).replace_value(
        "stabilizers.stiffness", cand["stiffness"])
    return {"candidate": candidate, **cand, **run_points(p, profile, candidate, study)}


def run_lever_arms(params: ModelParameters, profile: Profile, study=None) -> dict:
    """:func:`run_points` with both lever arms of the contact torque (the model file's stabilizers)."""
    out = {}
    for arm in ("mass_centre", "geometric_centre"):
        out[arm] = run_points(params.replace_value("contact.lever_arm", arm), profile, f"lever arm {arm}", study)
    return out


def score(run: dict, claims: dict | None = None, study=None) -> dict:
    """Pass/fail and the numbers of every claim of :data:`CLAIMS` for one candidate's run."""
    claims = claims if claims is not None else _study(study)["claims"]
    if run["status"] != "ok":
        return {"passed": 0, "claims": {c: {"pass": False, "why": run["status"]} for c in CLAIMS},
                "severity_error": math.inf}

    def pt(name):
        c = claims[name]
        return run["points"][f"{float(c['wob']):g}/{float(c['rpm']):g}"]

    out = {}
    a = pt("c100_80")
    out["c100_80"] = {"pass": a["severity_index"] < 0.1 and not a["backward_whirl"] and not a["contact_observation"],
                      "S": a["severity_index"], "whirl_hz": a["whirl_frequency_hz"],
                      "contact_observation": a["contact_observation"]}
    b = pt("c220_40")
    s_ref = float(claims["c220_40"]["severity"])
    out["c220_40"] = {"pass": b["severe"] and abs(b["severity_index"] - s_ref) <= 0.2 * s_ref,
                      "S": b["severity_index"], "S_dissertation": s_ref}
    out["c220_40_forward"] = {"pass": not b["backward_whirl"], "whirl_hz": b["whirl_frequency_hz"]}
    c = pt("c160_105")
    out["c160_105"] = {"pass": c["backward_whirl"] and c["contact_observation"] and c["severity_index"] < 0.8,
                       "S": c["severity_index"], "S_dissertation": float(claims["c160_105"]["severity"]),
                       "whirl_hz": c["whirl_frequency_hz"], "contact_observation": c["contact_observation"]}
    d = pt("c220_60")
    out["c220_60"] = {"pass": d["severe"] and d["contact"] and d["backward_whirl"], "S": d["severity_index"],
                      "whirl_hz": d["whirl_frequency_hz"], "contact": d["contact"]}
    wob, rpm = np.asarray(run["map_wob"], float), np.asarray(run["map_rpm"], float)
    S = np.array([[run["points"][f"{w:g}/{r:g}"]["severity_index"] for r in rpm] for w in wob])
    contact = np.array([[run["points"][f"{w:g}/{r:g}"]["contact"] for r in rpm] for w in wob])
    quarter = stick_slip_corner(wob, rpm)
    severe = S > 0.8
    out["map_contact"] = {"pass": bool(contact.mean() <= 0.4), "contact_fraction": float(contact.mean())}
    out["map_severe_zone"] = {"pass": bool(severe[quarter].any() and not severe[~quarter].any()),
                              "severe_in_quarter": int(severe[quarter].sum()),
                              "severe_elsewhere": int(severe[~quarter].sum())}
    for v in out.values():
        v["pass"] = bool(v["pass"])
    err = abs(b["severity_index"] - s_ref) / s_ref + abs(c["severity_index"] - out["c160_105"]["S_dissertation"]) \
        / out["c160_105"]["S_dissertation"]
    return {"passed": int(sum(v["pass"] for v in out.values())), "claims": out, "severity_error": float(err)}


def rank(runs: list[dict], study=None) -> list[tuple[str, dict]]:
    """(candidate, score) best first: most claims passed, then the smaller severity error."""
    claims = _study(study)["claims"]
    scored = [(r["candidate"], score(r, claims)) for r in runs]
    return sorted(scored, key=lambda cs: (-cs[1]["passed"], cs[1]["severity_error"]))
