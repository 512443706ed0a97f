"""The result files of a run, owned in one place (docs/architecture.md, "Repository layout").

* :mod:`~drillstring.results.layout`: the role -> path table (:data:`PATHS`) and the folders of a run
  (:class:`Layout`), which the Snakefile, the report, the figures and the site read; no other module spells a
  path of ``results/``;
* :mod:`~drillstring.results.grid_maps`: one class per kind of gathered map (:class:`DynamicMap`,
  :class:`ProbabilityMap`) that reads and writes its file and carries what the figures, the report and the
  claims take from it;
* :mod:`~drillstring.results.stamps`: the provenance stamp of any result file and the check of its parameters;
* :mod:`~drillstring.results.sources`: the :class:`ClaimsSource` protocol of the claims' sources and
  :class:`ResultFiles`, the source of one size's result files.

The analysis of the arrays is below this package, in :mod:`drillstring.map_analysis` and
:mod:`drillstring.probability_analysis`.
"""

from .grid_maps import (DynamicMap, GridMap, ProbabilityMap, map_band_shares, probability_band_means,
                        read_dynamic_map, read_probability_map)
from .layout import (PATHS, REPORT_ROLES, STEPS, Layout, checked_roles, filename, resolve, result_files, role_of,
                     step_of)
from .sources import ClaimsSource, ResultFiles
from .stamps import check_parameter_hash, result_stamp

__all__ = ["PATHS", "REPORT_ROLES", "STEPS", "Layout", "checked_roles", "filename", "resolve", "result_files",
           "role_of", "step_of",
           "GridMap", "DynamicMap", "ProbabilityMap", "read_dynamic_map", "read_probability_map", "map_band_shares",
           "probability_band_means", "ClaimsSource", "ResultFiles", "result_stamp", "check_parameter_hash"]
