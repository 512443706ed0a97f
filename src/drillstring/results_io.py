"""The JSON form of the numbers behind a figure or the report: :func:`percent`, :func:`listed`, :func:`no_nan`
write shares as text, arrays and summaries as valid JSON (NaN, an empty selection or a diverged run, written as
None).  The result files themselves are read in :mod:`drillstring.results` (their stamps:
:mod:`drillstring.results.stamps`).
"""

from __future__ import annotations

import numpy as np

__all__ = ["percent", "listed", "no_nan"]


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
