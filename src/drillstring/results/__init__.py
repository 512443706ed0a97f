"""The result files of a run, owned in one place (docs/architecture.md, "Repository layout").

* :mod:`~drillstring.results.layout`: the role -> path table (:data:`PATHS`), the rule that makes each
  role's file (:data:`RULES`) and the folders of a run (:class:`Layout`), which the Snakefile, the report,
  the figures and the site read; no other module spells a path of ``results/``;
* :mod:`~drillstring.results.files`: how each kind of result file is written and read, its content
  checksum and the refusal of a damaged one (:class:`ResultFileError`, naming the rule that rebuilds it);
* :mod:`~drillstring.results.records`: the layout of the array files, the time histories
  (:class:`TimeHistoryFile`) and the FRF bands (:class:`FrfBandFile`), which the workflow writes and every reader
  reads through;
* :mod:`~drillstring.results.grid_maps`: one class per kind of gathered map (:class:`DynamicMap`,
  :class:`ProbabilityMap`) that reads and writes its file and carries what the figures, the report and the
  claims take from it;
* :mod:`~drillstring.results.stamps`: the provenance stamp of any result file and the check of its parameters;
* :mod:`~drillstring.results.sources`: :class:`ResultFiles`, the claims' source of one size's result files;
  :class:`ClaimsSource`, the protocol every source derives from, is :class:`drillstring.claims.ClaimsSource`.

``layout``, ``files`` and ``records`` sit with the io layer: the simulation and study modules that write result files
import them (``from drillstring.results.files import write_dataset``).  The rest reads the analyses above
them, so this package's names are loaded on first use (PEP 562), and importing ``files`` loads no analysis.
The analysis of the arrays is below this package, in :mod:`drillstring.map_analysis` and
:mod:`drillstring.probability_analysis`.
"""

from __future__ import annotations

import importlib
from typing import TYPE_CHECKING

# name -> the module of this package that defines it
_HOME = {
    **dict.fromkeys(("PATHS", "RULES", "REPORT_ROLES", "STEPS", "Layout", "checked_roles", "filename", "resolve",
                     "result_files", "role_of", "role_of_path", "rule_of_path", "step_of"), "layout"),
    **dict.fromkeys(("CHECKSUM_ATTR", "ResultFileError", "rebuilt_by", "write_json", "read_json", "json_digest",
                     "write_npz", "read_npz", "write_dataset", "read_dataset", "dataset_digest"), "files"),
    **dict.fromkeys(("SIGNALS", "TimeHistoryFile", "FrfBandFile"), "records"),
    **dict.fromkeys(("GridMap", "DynamicMap", "ProbabilityMap", "read_dynamic_map", "read_probability_map",
                     "map_band_shares", "probability_band_means"), "grid_maps"),
    "ResultFiles": "sources",
    **dict.fromkeys(("result_stamp", "check_parameter_hash"), "stamps"),
}
# the protocol of the claims' sources, defined beside the claims (a layer below): loading it loads no reader
_ELSEWHERE = {"ClaimsSource": "drillstring.claims"}
_SUBMODULES = ("layout", "files", "records", "grid_maps", "sources", "stamps")
__all__ = [*_HOME, *_ELSEWHERE]


def __getattr__(name: str):
    """A name of :data:`__all__`, loaded from its module on first use, or a submodule (``results.grid_maps``)."""
    if name in _SUBMODULES:
        return importlib.import_module(f".{name}", __name__)
    if name in _HOME:
        value = getattr(importlib.import_module(f".{_HOME[name]}", __name__), name)
    elif name in _ELSEWHERE:
        value = getattr(importlib.import_module(_ELSEWHERE[name]), name)
    else:
        raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
    globals()[name] = value
    return value


def __dir__():
    return sorted(set(globals()) | set(__all__) | set(_SUBMODULES))


if TYPE_CHECKING:  # the names for type checkers and editors; at run time __getattr__ loads them
    from .files import (CHECKSUM_ATTR, ResultFileError, dataset_digest, json_digest, read_dataset, read_json,
                        read_npz, rebuilt_by, write_dataset, write_json, write_npz)
    from .grid_maps import (DynamicMap, GridMap, ProbabilityMap, map_band_shares, probability_band_means,
                            read_dynamic_map, read_probability_map)
    from .layout import (PATHS, REPORT_ROLES, RULES, STEPS, Layout, checked_roles, filename, resolve, result_files,
                         role_of, role_of_path, rule_of_path, step_of)
    from ..claims import ClaimsSource
    from .records import SIGNALS, FrfBandFile, TimeHistoryFile
    from .sources import ResultFiles
    from .stamps import check_parameter_hash, result_stamp
