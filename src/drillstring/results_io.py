"""Reading result files for the figures: their provenance stamps, the gathered maps, and the JSON form of
the numbers behind a figure.

* :func:`result_stamp` reads the stamp a result file carries, whatever its kind (``.json``, ``.npz``,
  ``.nc``), and :func:`check_parameter_hash` warns when the file was made with other parameters than the
  current ones: :meth:`drillstring.figures.FigureContext.input` runs it on every file a figure reads;
* :func:`read_gathered` loads one damping law of a gathered netCDF map (dynamic or probability map) and
  compares the profile section that made it;
* :func:`percent`, :func:`listed`, :func:`no_nan`: shares as text, arrays and summaries as valid JSON
  (NaN, an empty selection or a diverged run, written as None).
"""

from __future__ import annotations

import json
import warnings
from pathlib import Path

import numpy as np

from .provenance import read_dataset, read_json, read_npz

__all__ = ["percent", "listed", "no_nan", "result_stamp", "check_parameter_hash", "read_gathered"]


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


def result_stamp(path: str | Path) -> dict:
    """The provenance stamp stored in a result file (:func:`drillstring.provenance.stamp`), or {} if it has none.

    The ``metadata`` of a ``.json`` file or of a ``.npz`` archive, the global attributes of a
    ``.nc`` file (a gathered map); a file of another kind carries no stamp.
    """
    path = Path(path)
    if path.suffix == ".json":
        return dict(read_json(path).get("metadata", {}))
    if path.suffix == ".npz":
        return read_npz(path)[1]
    if path.suffix == ".nc":
        return dict(read_dataset(path).attrs)
    return {}


def check_parameter_hash(path: str | Path, params, stamp: dict | None = None,
                         advice: str = "rerun the workflow step that makes it", stacklevel: int = 2,
                         refuse: bool = False) -> dict:
    """Warn, or with ``refuse`` stop with a :class:`~drillstring.config.ConfigError`, when the result file
    ``path`` was made with other parameters than ``params`` (its stamp's ``parameter_hash`` is not
    ``params.hash``); a stamp without a parameter hash is not checked.

    ``stamp`` is the file's :func:`result_stamp` when it was read already; ``advice`` ends the
    message; ``stacklevel`` is that of :func:`warnings.warn`, counted from the caller.  Returns the stamp.
    """
    stamp = result_stamp(path) if stamp is None else stamp
    made = stamp.get("parameter_hash")
    if made not in (None, params.hash):
        message = f"{path} was made with parameter_hash {made}, the current one is {params.hash}; {advice}"
        if refuse:
            from .config import ConfigError

            raise ConfigError(f"{message} (a figure is never drawn from a result of another model)")
        warnings.warn(message, stacklevel=stacklevel + 1)
    return stamp


def read_gathered(ctx, damping: str, path: Path, section: str, advice: str = ""):
    """One damping law of a gathered netCDF map, loaded into memory.

    Warns when the file was made with another ``section`` of the profile (``maps`` or
    ``probability_maps``; the other sections may change freely), the warning ending with
    ``advice``.  The parameters were checked when ``ctx.input`` recorded the file
    (:func:`check_parameter_hash`).

    Parameters
    ----------
    ctx : drillstring.figures.FigureContext
        The figure's context (its profile).
    damping : str
        ``"rayleigh"``, ``"adapted"`` or ``"polynomial"``.
    path : Path
        The gathered file, as the figure's job declares it (``ctx.input(...)``).
    section : str
        The profile section the file was made with.

    Returns
    -------
    xarray.Dataset
    """
    ds = read_dataset(path).sel(damping=damping)
    if json.loads(ds.attrs["profile_document"])[section] != ctx.profile.document[section]:
        warnings.warn(f"{path} was made with another {section} section of profile {ctx.profile_name}{advice}")
    return ds
