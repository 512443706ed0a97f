"""The kinds of comparison of the figure checks: how a quantity is compared with its baseline.

A rule of the policy (:mod:`.policy`) names one kind of :data:`KINDS` and its parameters; the
docstring of each kind's function says what it accepts (``--explain`` prints them).  Every problem
names the figure, the quantity, both values, the tolerance and the kind that rejected them.
"""

from __future__ import annotations

import inspect
import math
import re
import textwrap
from dataclasses import dataclass
from functools import lru_cache
from typing import Any, Callable, Mapping

import numpy as np

from ..config import load_model
from .policy import DEFAULT, MAX_FLIP_FRACTION, POLICY, SKIP_KEYS, VOLATILE, Rule, rule_for, tolerance


# ----------------------------------------------------------------------------- data access
def _is_number(x) -> bool:
    return x is None or (isinstance(x, (int, float)) and not isinstance(x, str))


def leaves(node, prefix=""):
    """Yield (dotted key, value) for every leaf of a JSON document.

    Lists of numbers become 1-D arrays, lists of equal-length lists of numbers 2-D
    arrays (maps), ``None`` in them NaN; other lists are walked with ``[i]`` keys.
    """
    if isinstance(node, dict):
        for k, v in node.items():
            if (prefix == "" and k in SKIP_KEYS) or any(tag in str(k) for tag in VOLATILE):
                continue
            yield from leaves(v, f"{prefix}.{k}" if prefix else str(k))
    elif isinstance(node, list) and node and all(_is_number(x) for x in node):
        yield prefix, np.array([np.nan if x is None else x for x in node], dtype=float)
    elif (isinstance(node, list) and node and all(isinstance(r, list) and r and all(_is_number(x) for x in r)
                                                  for r in node) and len({len(r) for r in node}) == 1):
        yield prefix, np.array([[np.nan if x is None else x for x in r] for r in node], dtype=float)
    elif isinstance(node, list):
        for i, v in enumerate(node):
            yield from leaves(v, f"{prefix}[{i}]")
    else:
        yield prefix, node


def _sibling(leaves: Mapping[str, Any], key: str, names: str):
    """The value of a quantity named ``names`` (``a|b``) next to ``key`` or in a parent of it."""
    parts = key.split(".")
    for i in range(len(parts) - 1, -1, -1):
        for sib in names.split("|"):
            cand = ".".join(parts[:i] + [sib])
            if cand in leaves:
                return leaves[cand]
    return None


def _numeric(x) -> np.ndarray | None:
    """A float array of a leaf (None -> NaN), or None for strings and other non-numbers."""
    if isinstance(x, np.ndarray):
        return x.astype(float)
    if _is_number(x):
        return np.atleast_1d(np.asarray(np.nan if x is None else x, dtype=float))
    return None


def _fmt(x) -> str:
    if isinstance(x, np.generic):
        x = x.item()
    if isinstance(x, float):
        return f"{float(x):.6g}"
    return repr(x)


def _at(arr: np.ndarray, flat: int):
    idx = np.unravel_index(flat, arr.shape)
    return idx[0] if arr.ndim == 1 else tuple(int(i) for i in idx)


# ----------------------------------------------------------------------------- comparisons
@dataclass
class _Ctx:
    name: str
    key: str
    rule: Rule
    match: re.Match
    new: Mapping[str, Any]
    base: Mapping[str, Any]

    def say(self, text: str, tol: str) -> str:
        return f"{self.name}: {self.key!r} {text} ({tol}; policy {self.rule.kind})"


def _cmp_tight(c: _Ctx, a, b, p) -> list[str]:
    rtol, atol = p.get("rtol", DEFAULT["rtol"]), p.get("atol", DEFAULT["atol"])
    if isinstance(b, np.ndarray) or (isinstance(b, (int, float)) and not isinstance(b, bool)):
        a_arr, b_arr = _numeric(a), _numeric(b)
        if a_arr is None:
            return [c.say(f"= {a!r}, baseline {_fmt(b)}", "a number expected")]
        if a_arr.shape != b_arr.shape:
            return [f"{c.name}: {c.key!r} has shape {a_arr.shape}, baseline {b_arr.shape}"]
        ok = np.isclose(a_arr, b_arr, rtol=rtol, atol=atol, equal_nan=True)
        if not ok.all():
            i = int(np.flatnonzero(~ok)[0])
            return [f"{c.name}: {c.key!r} moved at index {_at(a_arr, i)}: {float(a_arr.flat[i])!r} vs baseline "
                    f"{float(b_arr.flat[i])!r} ({int((~ok).sum())} of {ok.size} values outside rtol={rtol}, atol={atol}; "
                    f"policy {c.rule.kind})"]
        return []
    if a != b:
        return [c.say(f"= {a!r}, baseline {b!r}", "must be equal")]
    return []


def _equal(c: _Ctx, a, b, what: str) -> list[str]:
    a_arr, b_arr = _numeric(a), _numeric(b)
    if isinstance(a, np.ndarray) or isinstance(b, np.ndarray):
        if a_arr is None or b_arr is None or a_arr.shape != b_arr.shape:
            return [f"{c.name}: {c.key!r} has shape {np.shape(a)}, baseline {np.shape(b)}"]
        bad = ~((a_arr == b_arr) | (np.isnan(a_arr) & np.isnan(b_arr)))
        if bad.any():
            i = int(np.flatnonzero(bad)[0])
            return [c.say(f"{what} at index {_at(a_arr, i)}: {_fmt(a_arr.flat[i])} vs baseline {_fmt(b_arr.flat[i])} "
                          f"({int(bad.sum())} of {bad.size} differ)", "must be equal")]
        return []
    if type(a) is not type(b) and not (_is_number(a) and _is_number(b) and a is not None and b is not None):
        return [c.say(f"{what}: {a!r}, baseline {b!r}", "must be equal")]
    if a != b:
        return [c.say(f"{what}: {a!r}, baseline {b!r}", "must be equal")]
    return []


def _cmp_exact(c, a, b, p):
    """Labels and names: identical."""
    return _equal(c, a, b, "changed")


def _cmp_class(c, a, b, p):
    """Regime classes and pass/fail flags of single runs or claims (severe, backward whirl, contact,
    diverged, identification claims): equal."""
    return _equal(c, a, b, "changed class")


def _pair(c: _Ctx, a, b) -> tuple[np.ndarray, np.ndarray, list[str]]:
    """Both values as float arrays of one shape, or the problem why not (None-ness, type, shape)."""
    a_arr, b_arr = _numeric(a), _numeric(b)
    if a_arr is None or b_arr is None:
        return None, None, _equal(c, a, b, "changed")
    if (a is None) != (b is None):
        return None, None, [c.say(f"= {_fmt(a)}, baseline {_fmt(b)}", "None (no such event / no such cells) "
                                                                      "must stay None")]
    if a_arr.shape != b_arr.shape:
        return None, None, [f"{c.name}: {c.key!r} has shape {a_arr.shape}, baseline {b_arr.shape}"]
    return a_arr, b_arr, []


def _within(c: _Ctx, a, b, tol: np.ndarray | float, tol_text: str) -> list[str]:
    a_arr, b_arr, problems = _pair(c, a, b)
    if problems:
        return problems
    nan_a, nan_b = np.isnan(a_arr), np.isnan(b_arr)
    tol = np.broadcast_to(np.asarray(tol, dtype=float), b_arr.shape)
    bad = (nan_a != nan_b) | (~nan_a & ~nan_b & ~(np.abs(a_arr - b_arr) <= tol))
    if bad.any():
        i = int(np.flatnonzero(bad)[0])
        where = "" if a_arr.size == 1 else f" at index {_at(a_arr, i)}"
        more = "" if a_arr.size == 1 else f", {int(bad.sum())} of {bad.size} values outside"
        return [c.say(f"= {_fmt(a_arr.flat[i])}{where}, baseline {_fmt(b_arr.flat[i])}{more}",
                      f"allowed ±{float(tol.flat[i]):.3g}: {tol_text}")]
    return []


def _cmp_indicator(c, a, b, p):
    """Other nonlinear scalar indicators (amplitudes, steady-window statistics, differences between
    two chaotic runs, periods): ``|a - b| <= atol + rtol |b|`` with the rule's ``rtol`` and a floor ``atol``
    in the quantity's unit; ``None`` must stay ``None``."""
    rtol, atol = p.get("rtol", 0.0), p.get("atol", 0.0)
    b_arr = _numeric(b)
    tol = atol + rtol * np.abs(np.nan_to_num(b_arr)) if b_arr is not None else atol
    return _within(c, a, b, tol, f"atol {atol:g} + rtol {rtol:g} x |baseline|")


def _cmp_fraction(c, a, b, p):
    """Fractions and probabilities summarising a map or a Monte Carlo point: within the rule's
    absolute ``atol``."""
    return _within(c, a, b, p["atol"], f"absolute {p['atol']:g}")


def _threshold(c: _Ctx, p) -> float:
    """The severity threshold of S: the figure's ``severity_threshold``, else the rule's ``threshold``, else
    the model file's."""
    t = _sibling(c.base, c.key, "severity_threshold")
    if isinstance(t, (int, float)) and not isinstance(t, bool):
        return float(t)
    return p["threshold"] if "threshold" in p else model_severity_threshold()


@lru_cache(maxsize=None)
def model_analysis(key: str) -> float:
    """``analysis.<key>`` of the default model file (read once)."""
    return float(load_model().analysis[key])


def model_severity_threshold() -> float:
    """``analysis.severity_threshold`` of the default model file (Sec. 5.3: S above it is severe stick-slip),
    for a figure whose data does not store the threshold it used."""
    return model_analysis("severity_threshold")


def _cmp_severity(c, a, b, p):
    """Severity index S (Eq. 5.2): ``|dS| <= atol`` and the same side of the severity threshold (the
    figure's ``severity_threshold``, else ``analysis.severity_threshold`` of the model file): the class,
    the claim of the figure, must not change."""
    problems = _within(c, a, b, p["atol"], f"|dS| <= {p['atol']:g}")
    if problems:
        return problems
    a_arr, b_arr = _numeric(a), _numeric(b)
    thr = _threshold(c, p)
    ok = np.isnan(a_arr) | np.isnan(b_arr) | ((a_arr > thr) == (b_arr > thr))
    if not ok.all():
        i = int(np.flatnonzero(~ok)[0])
        return [c.say(f"= {_fmt(a_arr.flat[i])}, baseline {_fmt(b_arr.flat[i])}: crosses the severity threshold "
                      f"{thr:g}", "the class S > threshold must not change")]
    return []


def _bin(c: _Ctx, p) -> float:
    if "bin_key" in p:
        v = _sibling(c.base, c.key, p["bin_key"])
        if isinstance(v, (int, float)) and not isinstance(v, bool) and v > 0:
            return 1.01 * float(v)
    if "duration_key" in p:
        v = _sibling(c.base, c.key, p["duration_key"])
        if isinstance(v, (int, float)) and not isinstance(v, bool) and v > 0:
            return 1.05 / (model_analysis('steady_state_fraction') * float(v))
    return float(p.get("bin", 0.26))


def _cmp_whirl(c, a, b, p):
    """A whirl / spectral-peak frequency: within one frequency bin of the spectrum it is read from
    (from the figure's ``bin_key`` quantity, else ``1.05 / (f T)`` for a run of ``T`` s analysed
    over its last share ``f``, ``analysis.steady_state_fraction``,
    ``duration_key``).  A round-off change of the phase can move a peak by a bin; a change of direction
    (sign) or of the mode that whirls moves it by more."""
    width = _bin(c, p)
    return _within(c, a, b, width, "one frequency bin of the spectrum")


def _cmp_negligible(c, a, b, p):
    """Round-off residuals by construction (complete vs simplified model, identity errors): both
    values below the rule's ``atol``; if the baseline itself is not negligible, compared tightly."""
    atol = p["atol"]
    a_arr, b_arr, problems = _pair(c, a, b)
    if problems:
        return problems
    if not (np.abs(b_arr) <= atol).all():  # the baseline is not negligible: compare it as a number
        return _cmp_tight(c, a, b, tolerance(c.name))
    if not (np.abs(a_arr) <= atol).all():
        i = int(np.flatnonzero(~(np.abs(a_arr) <= atol))[0])
        return [c.say(f"= {_fmt(a_arr.flat[i])}, baseline {_fmt(b_arr.flat[i])}",
                      f"must stay below {atol:g} (round-off level)")]
    return []


def _cmp_event(c, a, b, p):
    """Instants of events (first contact, settling, onset of a difference, the onset W_ob of the severe
    zone): whether the event happens must agree; its value within ``atol`` (or one step of the grid
    ``step_of``)."""
    if "step_of" in p:
        grid = _sibling(c.base, c.key, p["step_of"])
        grid = _numeric(grid)
        atol = 1.01 * float(np.max(np.abs(np.diff(grid)))) if grid is not None and grid.size > 1 else 0.0
        text = f"one step of {p['step_of']}"
    else:
        atol, text = p["atol"], f"absolute {p['atol']:g}"
    if (a is None) != (b is None):
        return [c.say(f"= {_fmt(a)}, baseline {_fmt(b)}", "whether the event happens must agree")]
    if a is None:
        return []
    return _within(c, a, b, atol, text)


def _stats(x: np.ndarray) -> dict[str, float]:
    q05, q95 = np.quantile(x, [0.05, 0.95])
    return {"mean": float(np.mean(x)), "std": float(np.std(x)), "range": float(q95 - q05)}


def _cmp_series(c, a, b, p):
    """A raw time series (or whirl spectrum) of a nonlinear run, compared through statistics over the
    whole plotted window: the mean within ``mean_rtol`` of ``max(|mean|, std)`` of the baseline, the
    standard deviation and the 5-95 % quantile range within ``spread_rtol`` of the baseline's; same
    length and same number of non-finite samples.  Round-off moves the phase of a chaotic run, which
    changes samples by O(100 %) but these statistics by a few per cent; a changed amplitude moves the spread."""
    a_arr, b_arr, problems = _pair(c, a, b)
    if problems:
        return problems
    fa, fb = np.isfinite(a_arr), np.isfinite(b_arr)
    if fa.sum() != fb.sum():
        return [c.say(f"has {int((~fa).sum())} non-finite samples, baseline {int((~fb).sum())}",
                      "a diverged run is a change of class")]
    if not fb.any():
        return []
    sa, sb = _stats(a_arr[fa]), _stats(b_arr[fb])
    floor = p.get("atol", 1e-9)
    mr, sr = p["mean_rtol"], p["spread_rtol"]
    checks = [("mean", mr * max(abs(sb["mean"]), sb["std"]) + floor, f"{mr:.0%} of max(|mean|, std) of the baseline"),
              ("std", sr * sb["std"] + floor, f"{sr:.0%} of the baseline's"),
              ("range", sr * sb["range"] + floor, f"{sr:.0%} of the baseline's")]
    label = {"mean": "mean", "std": "standard deviation", "range": "5-95 % quantile range"}
    out = []
    for stat, tol, text in checks:
        if not abs(sa[stat] - sb[stat]) <= tol:
            out.append(c.say(f"{label[stat]} {_fmt(sa[stat])} vs baseline {_fmt(sb[stat])} over the {fb.sum()} samples",
                             f"allowed ±{tol:.3g}: {text}"))
    return out


def _allowed(n: int, p) -> int:
    return int(math.floor(p.get("max_fraction", MAX_FLIP_FRACTION) * n + 1e-9))


def _cmp_class_grid(c, a, b, p):
    """Class maps (severe, backward whirl, contact, diverged; the text renderings of the maps): at
    most ``max_fraction`` of the cells (rounded down) may change class; for ``severe`` a cell whose S
    (``severity_key``, baseline or new) lies within ``band`` of the severity threshold is exempt."""
    if isinstance(a, str) and isinstance(b, str):
        if len(a) != len(b):
            return [c.say(f"= {a!r}, baseline {b!r}", "the rendering must keep its size")]
        diff = np.array([x != y for x, y in zip(a, b)], dtype=bool)
        exempt = np.zeros_like(diff)
        a_arr, b_arr = np.array(list(a)), np.array(list(b))
    else:
        a_arr, b_arr, problems = _pair(c, a, b)
        if problems:
            return problems
        diff = ~((a_arr == b_arr) | (np.isnan(a_arr) & np.isnan(b_arr)))
        exempt = np.zeros_like(diff)
        if "severity_key" in p:
            thr = _threshold(c, p)
            for leaves in (c.base, c.new):
                s = _numeric(_sibling(leaves, c.key, p["severity_key"]))
                if s is not None and s.shape == diff.shape:
                    exempt |= np.abs(s - thr) <= p["band"]
    counted = diff & ~exempt
    allowed = _allowed(diff.size, p)
    if counted.sum() > allowed:
        i = int(np.flatnonzero(counted)[0])
        ex = f", {int((diff & exempt).sum())} more next to the threshold exempt" if (diff & exempt).any() else ""
        band = f", cells within {p['band']:g} of the severity threshold exempt" if "band" in p else ""
        return [c.say(f"{int(counted.sum())} of {diff.size} cells changed class (first at {_at(diff, i)}: "
                      f"{_fmt(a_arr.flat[i])} vs baseline {_fmt(b_arr.flat[i])}{ex})",
                      f"at most {allowed} may ({p.get('max_fraction', MAX_FLIP_FRACTION):.0%} of the cells{band})")]
    return []


def _prob_class(x: np.ndarray) -> np.ndarray:
    return np.where(np.isnan(x), -1, np.where(x <= 0.0, 0, np.where(x >= 1.0, 2, 1)))


def _cmp_map(c, a, b, p):
    """Numeric maps and per-point Monte Carlo arrays: the grid mean within ``mean_atol`` (or
    ``mean_rtol``), and per cell ``cell_atol + cell_rtol |b|`` (or one bin, ``cell_bin_key``) that at most
    ``max_fraction`` of the cells may exceed; with ``classes='probability'`` a cell must also keep its class
    (never / mixed / always) within the same allowance."""
    a_arr, b_arr, problems = _pair(c, a, b)
    if problems:
        return problems
    out = []
    fin = np.isfinite(a_arr) & np.isfinite(b_arr)
    if ("mean_atol" in p or "mean_rtol" in p) and fin.any():
        ma, mb = float(np.mean(a_arr[fin])), float(np.mean(b_arr[fin]))
        tol = p.get("mean_atol", 0.0) + p.get("mean_rtol", 0.0) * abs(mb)
        if not abs(ma - mb) <= tol:
            out.append(c.say(f"mean over the {int(fin.sum())} cells {_fmt(ma)} vs baseline {_fmt(mb)}",
                             f"allowed ±{tol:.3g}"))
    if "cell_bin_key" in p:
        cell_tol = _bin(c, {"bin_key": p["cell_bin_key"]}) + np.zeros_like(b_arr)
        text = "one frequency bin"
    else:
        cell_tol = p.get("cell_atol", 0.0) + p.get("cell_rtol", 0.0) * np.abs(np.nan_to_num(b_arr))
        text = f"atol {p.get('cell_atol', 0.0):g} + rtol {p.get('cell_rtol', 0.0):g} x |baseline|"
    bad = (np.isnan(a_arr) != np.isnan(b_arr)) | (fin & ~(np.abs(a_arr - b_arr) <= cell_tol))
    if p.get("classes") == "probability":
        bad |= _prob_class(a_arr) != _prob_class(b_arr)
        text += "; class never / mixed / always kept"
    allowed = _allowed(bad.size, p)
    if bad.sum() > allowed:
        i = int(np.flatnonzero(bad)[0])
        out.append(c.say(f"{int(bad.sum())} of {bad.size} cells outside (first at {_at(a_arr, i)}: "
                         f"{_fmt(a_arr.flat[i])} vs baseline {_fmt(b_arr.flat[i])})",
                         f"per cell {text}; at most {allowed} cells may be outside"))
    return out


def _cmp_count(c, a, b, p):
    """Counts of cells or runs in a class: within ``max_fraction`` (rounded down) of the number of
    cells or runs they count from (``total``, a number or the name of the quantity holding it)."""
    total = p["total"]
    if isinstance(total, str):
        t = _sibling(c.base, c.key, total)
        total = int(t) if isinstance(t, (int, float)) and not isinstance(t, bool) else 0
    allowed = _allowed(total, p)
    return _within(c, a, b, allowed, f"{p.get('max_fraction', MAX_FLIP_FRACTION):.0%} of {total} (rounded down)")


def _cmp_derived(c, a, b, p):
    """A deterministic function of the quantity ``follows`` (the damping of the mode nearest the
    whirl frequency; the Wilson half width of a probability): compared tightly while that quantity
    agrees tightly, otherwise left to that quantity's rule."""
    follows = c.match.expand(p["follows"])
    fa, fb = _sibling(c.new, c.key, follows), _sibling(c.base, c.key, follows)
    if fa is None and fb is None:
        return _cmp_tight(c, a, b, tolerance(c.name))
    if _cmp_tight(c, fa, fb, tolerance(c.name)):
        return []  # the quantity it follows moved: its own rule decides
    return _cmp_tight(c, a, b, tolerance(c.name))


def _cmp_display(c, a, b, p):
    """A zoom window placed on the data: the same shape and the same width (tight); where it is
    placed carries no claim."""
    a_arr, b_arr, problems = _pair(c, a, b)
    if problems:
        return problems
    wa, wb = float(a_arr[-1] - a_arr[0]), float(b_arr[-1] - b_arr[0])
    tol = tolerance(c.name)
    if not math.isclose(wa, wb, rel_tol=tol["rtol"], abs_tol=tol["atol"]):
        return [c.say(f"width {_fmt(wa)} vs baseline {_fmt(wb)}", f"rtol={tol['rtol']}, atol={tol['atol']}")]
    return []


def _cmp_none(c, a, b, p):
    """Not compared: carries no claim and is pure round-off (the instant of the largest round-off-level
    difference between the complete and simplified models)."""
    return []


def _cmp_tight_rule(c, a, b, p):
    """Linear and deterministic numbers: ``|a - b| <= atol + rtol |b|`` per value, the figure's tight
    tolerance (DEFAULT, or a TOLERANCES override) unless the rule states its own; non-numbers equal."""
    return _cmp_tight(c, a, b, {**tolerance(c.name), **p})


KINDS: dict[str, Callable[[_Ctx, Any, Any, Mapping], list[str]]] = {
    "tight": _cmp_tight_rule,
    "exact": _cmp_exact,
    "negligible": _cmp_negligible,
    "series_statistics": _cmp_series,
    "severity": _cmp_severity,
    "whirl_frequency": _cmp_whirl,
    "indicator": _cmp_indicator,
    "class": _cmp_class,
    "class_grid": _cmp_class_grid,
    "map_statistics": _cmp_map,
    "fraction": _cmp_fraction,
    "count": _cmp_count,
    "event": _cmp_event,
    "derived": _cmp_derived,
    "display": _cmp_display,
    "not_compared": _cmp_none,
}


def kind_lines() -> list[str]:
    """One paragraph per kind of :data:`KINDS`: its name and what it accepts (its function's docstring)."""
    return [textwrap.fill(" ".join(inspect.getdoc(fn).split()), width=110, initial_indent=f"  {kind}: ",
                          subsequent_indent="      ") for kind, fn in KINDS.items()]


def compare(name: str, data: dict, baseline: dict, *, policy: list[Rule] | None = None) -> list[str]:
    """Problems of figure ``name``'s data against its baseline document, each naming figure and quantity."""
    policy = POLICY if policy is None else policy
    problems = []
    base = dict(leaves(baseline.get("data", {})))
    new = dict(leaves(data))
    reshaped = set()  # an array on one side, walked as parts (key[i]...) on the other: its shape changed
    for key in sorted(set(base) ^ set(new)):
        this, other = (base, new) if key in base else (new, base)
        parts = [k for k in other if k.startswith(f"{key}[") and k not in this]
        if parts and isinstance(this[key], np.ndarray):
            side = "figure data" if this is base else "baseline"
            problems.append(f"{name}: quantity {key!r} changed shape: {'baseline' if this is base else 'figure data'} "
                            f"{this[key].shape}, the {side} holds {len(parts)} parts ({', '.join(parts[:2])}"
                            f"{', ...' if len(parts) > 2 else ''}) that are not one array of numbers; rerun its "
                            f"figure, or regenerate the baselines if the change is meant")
            reshaped |= {key, *parts}
    for key in sorted((set(base) | set(new)) - reshaped):
        if key not in new:
            problems.append(f"{name}: quantity {key!r} is in the baseline but missing from the figure data")
            continue
        if key not in base:
            problems.append(f"{name}: quantity {key!r} is new (not in the baseline); regenerate the baselines")
            continue
        rule, m = rule_for(name, key, policy)
        ctx = _Ctx(name, key, rule, m, new, base)
        problems += KINDS[rule.kind](ctx, new[key], base[key], rule.params)
    return problems
