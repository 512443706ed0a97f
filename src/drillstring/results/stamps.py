"""The provenance stamp a result file carries, whatever its kind, and the one check of its parameter hash.

:func:`result_stamp` reads the stamp of a ``.json``, ``.npz`` or ``.nc`` result file and
:func:`check_parameter_hash` warns (or refuses) when the file was made with other parameters than the current
ones: :meth:`drillstring.figures.FigureContext.input` runs it on every file a figure reads.
"""

from __future__ import annotations

import warnings
from pathlib import Path

from .files import read_dataset, read_json, read_npz

__all__ = ["result_stamp", "check_parameter_hash"]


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
            from ..config import ConfigError

            raise ConfigError(f"{message} (a figure is never drawn from a result of another model)")
        warnings.warn(message, stacklevel=stacklevel + 1)
    return stamp
