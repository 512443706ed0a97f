"""Numbers of a run in prose: placeholders filled when the page is rendered, never typed by hand.

The prose of the notebooks (``notebooks/index.yaml``), the README and the model notes quote the numbers
of a run through placeholders, so that a rerun cannot leave a stale number behind::

    {{ claims.models_c100_80.model 3 has the lowest radial amplitude.polynomial | .2f }}

A placeholder is ``{{ PATH }}`` or ``{{ PATH | SPEC }}``.  ``PATH`` walks a mapping of values with
``.`` between the keys; a key may itself hold dots or spaces (the longest key that matches is taken),
and an integer selects an element of a list; below a ``None`` (a quantity the run did not compute)
every path is ``None`` too.  ``SPEC`` is a Python format specification (``.2f``,
``.3g``, ``d``); one that ends in ``%`` prints the value times 100 followed by `` %`` (``.1%`` turns
0.082 into ``8.2 %``).  A value that is ``None`` (a quantity the run did not compute) prints as
``n/a``.  A path that does not resolve is an error naming the placeholder, the key that is missing,
the keys that exist there and the file the prose comes from.

The values come from one of two places (docs/prose.md):

* in a notebook, :meth:`drillstring.figures.FigureContext.markdown` fills ``claims.<id>`` (the value of
  each claim the notebook judged, as :func:`drillstring.claims.evaluate` returns it), ``verdicts.<id>``
  and ``figure.<key>`` (the numbers the notebook saved with its figure);
* for the README and the docs, :func:`numbers_values` makes the same ``claims`` and ``verdicts`` names
  from the report's ``numbers.json`` and adds every other key of that file (``counts.independent``...).

Generated blocks (:func:`fill_blocks`) are whole paragraphs or tables written between two markers, for
Markdown that is read unrendered (the README on a forge): ``<!-- generated: NAME -->`` ...
``<!-- end generated: NAME -->``.
"""

from __future__ import annotations

import math
import re
from collections.abc import Callable, Mapping
from pathlib import Path
from typing import Any

__all__ = ["PLACEHOLDER", "ProseError", "fill", "fill_blocks", "format_value", "generated_spans", "numbers_values",
           "resolve", "write_filled"]

#: ``{{ path }}`` or ``{{ path | spec }}``
PLACEHOLDER = re.compile(r"\{\{\s*(?P<path>[^{}|]+?)\s*(?:\|\s*(?P<spec>[^{}]*?)\s*)?\}\}")
_BLOCK = re.compile(r"(?P<head><!-- generated: (?P<name>[\w-]+)(?P<note>[^>]*?)-->\n)(?P<body>.*?)"
                    r"(?P<tail><!-- end generated: (?P=name) -->)", re.S)


class ProseError(KeyError):
    """A placeholder names a value that the page's values do not hold, or cannot be formatted."""

    def __str__(self) -> str:  # KeyError would quote the message
        return str(self.args[0])


def resolve(values: Mapping[str, Any], path: str) -> Any:
    """The value at ``path`` (keys joined by ``.``, the longest matching key first) in ``values``."""
    parts = path.split(".")
    node: Any = values
    i = 0
    while i < len(parts):
        if node is None:  # a quantity the run did not compute: so is every part of it
            return None
        if isinstance(node, Mapping):
            keys = {str(k): k for k in node}  # a number as key (a dispersion, a speed) is named as written
            for j in range(len(parts), i, -1):
                key = ".".join(parts[i:j])
                if key in keys:
                    node, i = node[keys[key]], j
                    break
            else:
                known = ", ".join(sorted(keys)[:12]) or "none"
                raise ProseError(f"no key {'.'.join(parts[i:])!r} after {'.'.join(parts[:i]) or 'the top'!r} "
                                 f"(keys there: {known})")
        elif _is_sequence(node) and parts[i].lstrip("-").isdigit():
            k = int(parts[i])
            if not -len(node) <= k < len(node):
                raise ProseError(f"index {k} out of range at {'.'.join(parts[:i])!r} ({len(node)} elements)")
            node, i = node[k], i + 1
        else:
            raise ProseError(f"{'.'.join(parts[:i])!r} is a {type(node).__name__}, it has no {parts[i]!r}")
    return node


def _is_sequence(node: Any) -> bool:
    """A list, tuple or array (NumPy's included), not a string."""
    return hasattr(node, "__len__") and hasattr(node, "__getitem__") and not isinstance(node, (str, bytes, Mapping))


def format_value(value: Any, spec: str | None) -> str:
    """``value`` as prose: ``spec`` a format specification (a trailing ``%``: times 100, then `` %``)."""
    if getattr(value, "ndim", None) == 0:  # a NumPy scalar
        value = value.item()
    if value is None:
        return "n/a"
    if isinstance(value, bool):
        return "yes" if value else "no"
    if not spec:
        if isinstance(value, float):
            return f"{value:.4g}" if value == 0 or 1e-3 <= abs(value) < 1e5 else f"{value:.3g}"
        return str(value)
    if isinstance(value, Mapping) or _is_sequence(value):
        raise ProseError(f"a {type(value).__name__} cannot take the format {spec!r}; name one element")
    try:
        if spec.endswith("%"):
            inner = spec[:-1]
            return f"{100 * float(value):{inner + 'f' if inner[-1:].isdigit() else inner or 'g'}} %"
        if spec.endswith("d") and isinstance(value, float) and math.isfinite(value) and value.is_integer():
            value = int(value)
        return f"{value:{spec}}"
    except (TypeError, ValueError) as exc:
        raise ProseError(f"cannot format {value!r} with {spec!r}: {exc}") from None


def fill(text: str, values: Mapping[str, Any], where: str) -> str:
    """``text`` with every placeholder replaced by its value; ``where`` (file and entry) names the source
    in the error of a placeholder that does not resolve."""

    def one(match: re.Match) -> str:
        try:
            return format_value(resolve(values, match["path"]), match["spec"])
        except ProseError as exc:
            raise ProseError(f"{where}: placeholder {match[0]}: {exc}") from None

    return PLACEHOLDER.sub(one, text)


def numbers_values(numbers: Mapping[str, Any]) -> dict[str, Any]:
    """The values a page filled from the report's ``numbers.json`` sees: every key of the file, plus
    ``claims.<id>`` (the claim's value, the ``value`` of its row) and ``verdicts.<id>``."""
    rows = numbers.get("rows", [])
    return {**numbers, "claims": {r["claim"]: r.get("value") for r in rows},
            "verdicts": {r["claim"]: r["verdict"] for r in rows}}


def fill_blocks(text: str, generators: Mapping[str, Callable[[], str]], where: str) -> str:
    """``text`` with the body of each generated block named in ``generators`` replaced by
    ``generators[name]()``; the blocks another tool fills are left as they are.

    A generator whose block is missing is an error, so a renamed marker cannot leave a block
    unrefreshed."""
    found: set[str] = set()

    def one(match: re.Match) -> str:
        name = match["name"]
        if name not in generators:
            return match[0]
        found.add(name)
        body = generators[name]().rstrip("\n") + "\n"
        return match["head"] + body + match["tail"]

    out = _BLOCK.sub(one, text)
    missing = sorted(set(generators) - found)
    if missing:
        raise ProseError(f"{where}: no generated block for {missing} (mark it with <!-- generated: NAME --> "
                         f"... <!-- end generated: NAME -->)")
    return out


def generated_spans(text: str) -> list[tuple[int, int]]:
    """The character ranges of the generated blocks' bodies in ``text`` (what the generators write)."""
    return [(m.start("body"), m.end("body")) for m in _BLOCK.finditer(text)]


def write_filled(path: Path, generators: Mapping[str, Callable[[], str]]) -> bool:
    """Refresh the generated blocks of the file ``path`` in place (atomically); True when it changed."""
    from .provenance import atomic_path

    old = Path(path).read_text()
    new = fill_blocks(old, generators, str(path))
    if new == old:
        return False
    with atomic_path(Path(path)) as tmp:
        tmp.write_text(new)
    return True
