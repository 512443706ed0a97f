"""Units and plausible ranges of the parameter files' quantities ``{value, unit, source}``.

Every quantity leaf of a schema declares the unit the code computes in (``"x-unit"`` on its
``unit`` property; SI for the model, kN / rpm / s for the profiles).  A file may give another unit
of the same dimension: :func:`convert_units` converts it before validation, the cross-checks and
the hash read the value, so 210 GPa and 210.0e+9 Pa are one model with one parameter hash.  pint
parses and converts the units (README, Dependencies); it is imported only when a file uses a unit
other than the declared one, so loading the shipped files does not pay for it.

A leaf may also state the range its value is physically plausible in (``"x-plausible"`` on its
``value`` property, with the source of the range): :func:`implausible_values` names every value
outside it, which the loaders (:mod:`drillstring.config`) warn about and run on.
"""

from __future__ import annotations

import warnings
from decimal import Decimal
from typing import Mapping

__all__ = ["ImplausibleValueWarning", "convert_units", "implausible_values", "key_path", "one_line_warning",
           "quantity_leaves"]


def key_path(parts) -> str:
    """A key path of a document as the messages write it: ``sections[1].length``."""
    out = ""
    for p in parts:
        out += f"[{p}]" if isinstance(p, int) else (f".{p}" if out else str(p))
    return out or "<root>"


_DIMENSIONLESS = {"-", "", "1", "dimensionless"}


class ImplausibleValueWarning(UserWarning):
    """A parameter lies outside the range the schema states as physically plausible (a warning, not a refusal)."""


def one_line_warning(message, category, filename, lineno, line=None, _default=warnings.formatwarning):
    """``warnings.formatwarning`` for the command line and the Snakefile: an implausible parameter in one line
    (``drillstring: warning: ...``), every other warning as Python shows it."""
    if issubclass(category, ImplausibleValueWarning):
        return f"drillstring: warning: {message}\n"
    return _default(message, category, filename, lineno, line)


_UNITS = None


def _unit_registry():
    global _UNITS
    if _UNITS is None:
        import pint

        # Decimal arithmetic: a factor defined by decimals is exact (1 ft is 0.3048 m, not 0.30479999999999996)
        _UNITS = pint.UnitRegistry(non_int_type=Decimal)
    return _UNITS


def _parse_unit(text: str):
    """A pint quantity of 1 in the unit ``text``; ``-`` (and '', '1') is dimensionless."""
    ureg = _unit_registry()
    return ureg.Quantity(Decimal(1)) if text.strip() in _DIMENSIONLESS else ureg.Quantity(Decimal(1), text)


def _angle_power(q) -> Decimal:
    """The power of the angle in a unit (rpm: 1, Hz: 0).  pint counts the radian as 1, so rpm and Hz would
    convert into each other with a factor 2 pi off; a conversion must keep the angle's power."""
    return Decimal(dict(q.to_root_units().unit_items()).get("radian", 0))


def _unit_factor(given: str, declared: str) -> Decimal:
    """The exact factor from ``given`` to ``declared``; raises ValueError with the reason in words."""
    try:
        qd = _parse_unit(declared)
    except Exception:  # noqa: BLE001 - pint raises many kinds; a label such as '1-based index'
        raise ValueError(f"the only unit allowed is {declared!r}") from None
    try:
        qg = _parse_unit(given)
        same_dimension = qg.dimensionality == qd.dimensionality
    except Exception:  # noqa: BLE001 - pint's parser raises KeyError, AttributeError, ... for odd strings
        raise ValueError(f"is not a unit pint knows; give {declared!r} or another unit of "
                         f"{'no dimension' if qd.dimensionless else qd.dimensionality}") from None
    if not same_dimension:
        dim = "dimensionless" if qd.dimensionless else str(qd.dimensionality)
        got = "dimensionless" if qg.dimensionless else str(qg.dimensionality)
        raise ValueError(f"has dimension {got}; expected {dim}, the dimension of {declared!r}")
    pg, pd = _angle_power(qg), _angle_power(qd)
    if pg != pd:
        def angle(u, p):
            return f"{u!r} has {'no angle' if p == 0 else f'an angle to the power {p}'}"
        raise ValueError(f"{angle(given, pg)} and the declared {angle(declared, pd)}; pint takes the radian as 1, so "
                         f"they would convert with a factor 2 pi off (1 rpm is 1/60 Hz): give {declared!r} or a unit "
                         f"with the same angle")
    try:
        factor = qg.to(qd.units).magnitude
        offset = qg.units != qd.units and _unit_registry().Quantity(Decimal(0), qg.units).to(qd.units).magnitude != 0
    except Exception as exc:  # noqa: BLE001
        raise ValueError(f"does not convert to {declared!r} ({type(exc).__name__})") from None
    if offset:
        raise ValueError(f"has an offset from {declared!r} (like degC and K); give {declared!r}")
    return Decimal(factor)


def _scaled(value, factors):
    """``value`` times the factor (numbers, nested lists); several factors apply to the last axis."""
    if isinstance(value, bool) or value is None or isinstance(value, str):
        return value
    if isinstance(value, (int, float)):
        # the decimal of the value times the exact factor, rounded once: 149.2 mm is 0.1492 m (not
        # 0.14920000000000003) and 180 deg is the float of pi, so a converted file has the hash of its SI twin
        scaled = float(Decimal(repr(float(value))) * factors[0])
        return int(scaled) if isinstance(value, int) and scaled.is_integer() else scaled  # 100000 N: 100 kN
    if isinstance(value, list):
        if len(factors) > 1 and value and not any(isinstance(v, list) for v in value):
            if len(value) != len(factors):
                return value  # the schema reports the shape
            return [_scaled(v, [f]) for v, f in zip(value, factors)]
        return [_scaled(v, factors) for v in value]
    return value


def quantity_leaves(schema, document, where=()):
    """(key path, leaf of the document, its schema) for every quantity ``{value, unit, source}``."""
    if isinstance(document, Mapping) and isinstance(schema, Mapping):
        props = schema.get("properties", {})
        if {"value", "unit", "source"} <= set(props):
            yield where, document, props
            return
        for key, sub in document.items():
            if key in props:
                yield from quantity_leaves(props[key], sub, where + (key,))
    elif isinstance(document, list) and isinstance(schema, Mapping) and "items" in schema:
        for i, sub in enumerate(document):
            yield from quantity_leaves(schema["items"], sub, where + (i,))


def convert_units(document: dict, schema: Mapping, origin: str) -> list[str]:
    """Convert every quantity given in another unit than its declared one, in place; returns one line per
    unit that does not convert (wrong dimension, unknown to pint, an offset, a column count off)."""
    problems = []
    for where, leaf, props in quantity_leaves(schema, document):
        declared = props["unit"].get("x-unit")
        if declared is None:
            raise AssertionError(f"schema: {key_path(where)} declares no unit (x-unit)")
        given = leaf.get("unit")
        if not isinstance(given, str) or "value" not in leaf or given == declared:
            continue  # the same unit (the fast path), or a shape the validation reports
        if given.strip() in _DIMENSIONLESS and declared.strip() in _DIMENSIONLESS:
            leaf["unit"] = declared
            continue
        parts_given = [p.strip() for p in given.split(",")]
        parts_declared = [p.strip() for p in declared.split(",")]
        if len(parts_given) != len(parts_declared):
            problems.append(f"{origin}: {key_path(where)}.unit = {given!r}: must have {len(parts_declared)} "
                            f"comma-separated unit(s), one per column, like {declared!r}")
            continue
        try:
            factors = [_unit_factor(g, d) for g, d in zip(parts_given, parts_declared)]
        except ValueError as exc:
            problems.append(f"{origin}: {key_path(where)}.unit = {given!r}: {exc}")
            continue
        leaf["value"] = _scaled(leaf["value"], factors)
        leaf["unit"] = declared
    return problems


def implausible_values(document: dict, schema: Mapping, origin: str) -> list[str]:
    """A warning line for every number outside its leaf's stated plausible range (``x-plausible``)."""
    lines = []
    for where, leaf, props in quantity_leaves(schema, document):
        rule = props["value"].get("x-plausible")
        if rule is None:
            continue
        lo, hi = rule["range"]
        values = leaf["value"] if isinstance(leaf["value"], list) else [leaf["value"]]
        for v in values:
            if isinstance(v, (int, float)) and not isinstance(v, bool) and not lo <= v <= hi:
                lines.append(f"{origin}: {key_path(where)}.value = {v!r} {leaf['unit']}: outside the plausible range "
                             f"[{lo:g}, {hi:g}] {leaf['unit']} ({rule['source']}); the run goes on")
                break
    return lines
