"""Identification of the stabilizers: the open values of the model, scored against the dissertation.

The dissertation's stabilizers are lateral springs of a "wall stiffness" ``k_bw`` whose positions and
stiffness it does not give.  :func:`candidates` expands ``config/identification.yaml`` into a fixed set
of layouts x stiffnesses; :func:`run_candidate` integrates, for one candidate, the drilling conditions
of the claims marked ``used_for: identification`` in the claims registry (``config/claims.yaml``),
each as its seeded ensemble, plus a coarse Rayleigh map (reduced model, start from rest, the profile's
duration), and :func:`score` judges those claims with the registry's own rules
(:func:`drillstring.claims.evaluate` on a :class:`drillstring.claims.CandidateRun`).

:func:`rank` orders the candidates by the claims that agree (kind and value), then by those that
agree in kind.  Candidates with the same two counts cannot be told apart by the claims: the verdicts
already compare the text's values with the ensembles' ranges, so a difference inside the spread of
the chaotic indicators moves no count.  Among tied candidates the study file's ``tie_break`` rule,
written before any run, chooses; the others stay listed as tied.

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

from . import claims
from .config import ConfigError, ModelParameters, Profile, config_dir, load_yaml

log = logging.getLogger("drillstring.identification")

__all__ = ["candidates", "layout_positions", "run_points", "run_candidate", "run_lever_arms", "score", "rank",
           "rank_scores", "identification_claims", "TIE_BREAKS"]

TIE_BREAKS = ("least_stiff",)


def identification_claims(path=None) -> list[str]:
    """Ids of the registry's claims that the study scores (``used_for: identification``)."""
    return [cid for cid, c in claims.registry(path)["claims"].items() if c.get("used_for") == "identification"]


def _study(path: str | Path | None = None) -> dict:
    """The identification study file (default ``config/identification.yaml``), checked."""
    from .config import _non_finite, _path

    path = Path(path) if path is not None else config_dir() / "identification.yaml"
    try:
        doc = load_yaml(path.read_text())
    except (OSError, UnicodeDecodeError, yaml.YAMLError) as exc:
        raise ConfigError(f"{path}: cannot read the identification study: {str(exc).splitlines()[0]}") from None
    for key in ("layouts", "stiffness", "tie_break"):
        if not isinstance(doc, dict) or key not in doc:
            raise ConfigError(f"{path}: missing key {key!r} (needs layouts, stiffness, tie_break)")
    if doc["tie_break"].get("value") not in TIE_BREAKS:
        raise ConfigError(f"{path}: tie_break = {doc['tie_break'].get('value')!r}: allowed are {list(TIE_BREAKS)}")
    bad = _non_finite(doc)
    if bad:
        where, value = bad[0]
        raise ConfigError(f"{path}: {_path(where)} = {value!r}: must be a finite number")
    # the candidate ids carry the values (k6: 1e6 N/m), so the study is written in its declared units only
    declared = [(("stiffness",), doc["stiffness"], "N/m")]
    declared += [(("layouts", name, "spacing"), lay.get("spacing"), "m") for name, lay in (doc["layouts"] or {}).items()
                 if isinstance(lay, dict)]
    for where, leaf, unit in declared:
        if isinstance(leaf, dict) and leaf.get("unit") != unit:
            raise ConfigError(f"{path}: {_path(where)}.unit = {leaf.get('unit')!r}: the study is written in {unit} "
                              f"(its candidate ids name the values, k6 = 1e6 N/m); give the values in {unit}")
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


def _claimed_cases() -> dict[str, tuple[float, float]]:
    """Case id -> (W_ob kN, rpm) of the cases whose claims the study scores."""
    reg = claims.registry()
    used = {reg["claims"][c]["case"] for c in identification_claims() if "case" in reg["claims"][c]}
    return {k: v for k, v in claims.cases().items() if k in used}


def _points(profile: Profile) -> dict[float, list[float]]:
    """W_ob (kN) -> sorted top speeds (rpm) to run: the claimed cases and the coarse map."""
    pts: dict[float, set] = {}
    for wob, rpm in _claimed_cases().values():
        pts.setdefault(wob, set()).add(rpm)
    for w in profile["identification.map_wob"]:
        for r in profile["identification.map_rpm"]:
            pts.setdefault(float(w), set()).add(float(r))
    return {w: sorted(r) for w, r in sorted(pts.items())}


def run_points(p: ModelParameters, profile: Profile, label: str = "", torsion: str = "free") -> dict:
    """Regimes of the model ``p`` at every claimed case (and its seeded ensemble) and on the coarse map
    (reduced model, Rayleigh); ``torsion`` ``'locked'`` holds every torsion DOF at Omega t
    (:data:`drillstring.integrator.TORSION_MODES`)."""
    from .fem import BucklingError
    from .ensembles import ensemble_settings, run_ensemble
    from .integrator import simulate
    from .timedomain import TimeDomainModel

    duration = float(profile["identification.duration"])
    out_dt = profile["identification.output_interval"]
    mesh = profile["mesh.simulation"]
    claimed = _claimed_cases()
    points, ensembles = {}, {}
    t0 = time.perf_counter()
    status = "ok"
    for wob, rpms in _points(profile).items():
        try:
            model = TimeDomainModel(p, mesh, wob * 1e3, kind="reduced")
        except BucklingError as exc:
            status = f"buckles at {wob:g} kN: {exc}"
            log.warning("%s: %s", label, status)
            break
        res = simulate(model, rpms, "rayleigh", duration=duration, output_dt=out_dt, on_divergence="flag",
                       torsion=torsion)
        reg = model.regime(res)
        # the linear check: the steady unbalance orbit without wall, bit torque or start-up transient
        linear = model.steady_unbalance_radius(rpms) / model.r_c[None, :]
        for i, rpm in enumerate(rpms):
            m = reg.member(i)
            m.pop("contact_positions_m")
            m["linear_max_radial_over_clearance"] = float(linear[i].max())
            m["linear_radial_over_clearance_observation"] = float(linear[i, model.obs_node])
            points[f"{wob:g}/{rpm:g}"] = m
        names = [name for name, (w, _) in claimed.items() if w == wob]
        if names:
            runs = run_ensemble(model, [claimed[n][1] for n in names], "rayleigh", **ensemble_settings(profile),
                                duration=duration, output_dt=out_dt, on_divergence="flag", torsion=torsion)
            ensembles.update(zip(names, runs))
        log.info("%s: W_ob %g kN, %d speeds, %.0f s wall", label, wob, len(rpms), time.perf_counter() - t0)
    return {"status": status, "duration_s": duration, "torsion": torsion, "points": points, "ensembles": ensembles,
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
    return {"candidate": candidate, **cand, **run_points(p, profile, candidate)}


def run_lever_arms(params: ModelParameters, profile: Profile) -> dict:
    """:func:`run_points` with both lever arms of the contact torque (the model file's stabilizers)."""
    out = {}
    for arm in ("mass_centre", "geometric_centre"):
        out[arm] = run_points(params.replace_value("contact.lever_arm", arm), profile, f"lever arm {arm}")
    return out


def score(run: dict, params: ModelParameters) -> dict:
    """The verdicts of the study's claims on one candidate's run, and how many agree.

    Returns ``agrees`` (claims that agree in kind and value), ``in_kind`` (claims that agree at
    least in kind) and ``claims``: claim id -> the verdict row of :class:`drillstring.claims.Verdict`.
    A run that could not be made (a string that buckles) agrees with nothing.
    """
    ids = identification_claims()
    if run["status"] != "ok":
        rows = {c: {"claim": c, "verdict": claims.NOT_COMPUTED, "reason": run["status"]} for c in ids}
        return {"agrees": 0, "in_kind": 0, "claims": rows}
    verdicts = claims.evaluate(claims.CandidateRun(params, run), ids=ids, params=params)
    rows = {c: v.row() for c, v in verdicts.items()}
    agrees = sum(v.verdict == claims.AGREES for v in verdicts.values())
    in_kind = agrees + sum(v.verdict == claims.KIND_ONLY for v in verdicts.values())
    return {"agrees": int(agrees), "in_kind": int(in_kind), "claims": rows}


def rank(runs: list[dict], params: ModelParameters, study=None) -> dict:
    """Candidates best first by (claims that agree, claims that agree in kind), with the tie at the top.

    Returns ``ranking`` ([(candidate, score)], best first; runs that could not be made, such as a
    string that buckles, last), ``tied`` (the runs that share the best counts, in the study's order)
    and ``best`` (the one of them the study's ``tie_break`` picks: ``least_stiff``, the smallest k_bw,
    then the first layout in the study file).  A failed run is never tied or picked.
    """
    rule = _study(study)["tie_break"]["value"]
    order = list(candidates(params, path=study))
    unknown = sorted({r["candidate"] for r in runs} - set(order))
    if unknown:
        raise ConfigError(f"rank: candidates {unknown} are not in the study file; candidates are {order}")
    ranking, tied = rank_scores(runs, params, order)
    stiffness = {r["candidate"]: r["stiffness"] for r in runs}
    if rule == "least_stiff":
        best = min(tied, key=lambda c: (stiffness[c], order.index(c)))
    return {"ranking": ranking, "tied": tied, "best": best, "tie_break": rule}


def rank_scores(runs: list[dict], params: ModelParameters, order: list[str]) -> tuple[list, list[str]]:
    """The ranking that every study of open values shares: each run scored (:func:`score`), best first by
    (claims that agree, claims that agree in kind), then by ``order`` (the study file's), the runs that
    could not be made last.  Returns ``(ranking, tied)``: ``[(candidate, score)]`` and the candidates that
    share the best counts, in ``order``; the study's own tie-break rule picks among them."""
    ok = [r for r in runs if r["status"] == "ok"]
    if not ok:
        raise ConfigError(f"rank: no candidate run could be made ({', '.join(r['candidate'] for r in runs) or 'none'})")
    scored = [(r["candidate"], score(r, params)) for r in ok]
    scored.sort(key=lambda cs: (-cs[1]["agrees"], -cs[1]["in_kind"], order.index(cs[0])))
    top = (scored[0][1]["agrees"], scored[0][1]["in_kind"])
    tied = [c for c, s in scored if (s["agrees"], s["in_kind"]) == top]
    failed = [(r["candidate"], score(r, params)) for r in runs if r["status"] != "ok"]
    return scored + failed, tied
