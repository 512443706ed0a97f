"""What the claims read from a run: the :class:`ClaimsSource` protocol (defined beside the claims, in
:mod:`drillstring.claims`, and named here), and :class:`ResultFiles`, the source of one workflow size's result files.

:func:`drillstring.claims.evaluate` judges every claim on a *source*; the quantities of
:mod:`drillstring.claim_quantities` call its methods, each of which returns None for a result the source does
not hold (the claim is then "not computed").  Three sources implement :class:`ClaimsSource`:

* :class:`ResultFiles` here: the result files of a workflow size, by role (:data:`~drillstring.results.layout.PATHS`),
  each map read through its kind (:class:`~drillstring.results.grid_maps.DynamicMap`,
  :class:`~drillstring.results.grid_maps.ProbabilityMap`); what the report, the manuscript and the notebooks judge;
* :class:`drillstring.claims.ResultFiles`, which it extends (the claims' own reader of the same files);
* :class:`drillstring.claims.CandidateRun`: one candidate of the stabilizer study, which holds only ensembles and a
  coarse Rayleigh map; it derives from the protocol and takes its None for the rest.

``tests/test_results_package.py`` checks that every method the quantities call is a member of the protocol, and
that the two result-file sources define every reader themselves (deriving from the protocol, a reader they lost
would answer None silently).
"""

from __future__ import annotations

from .. import claims
from ..claims import ClaimsSource
from .files import read_json
from .grid_maps import DynamicMap, ProbabilityMap

__all__ = ["ClaimsSource", "ResultFiles"]


class ResultFiles(claims.ResultFiles):
    """The results of one workflow size, read from the files named in ``files`` (role -> path), each file read
    once and its checksum verified; the maps through their kinds (:class:`DynamicMap`, :class:`ProbabilityMap`),
    the JSON files through :func:`read_json`, the ``.npz`` files as :class:`drillstring.claims.ResultFiles` reads
    them (:func:`~drillstring.results.files.read_npz`).  A role not given reads as missing ("not computed")."""

    def dynamic_map(self, damping: str) -> DynamicMap | None:
        """The :class:`DynamicMap` of role ``map_<damping>``, read once; None without it."""
        return self._kind(f"map_{damping}", DynamicMap)

    def probability_map(self, damping: str) -> ProbabilityMap | None:
        """The :class:`ProbabilityMap` of role ``pmap_<damping>``, read once; None without it."""
        return self._kind(f"pmap_{damping}", ProbabilityMap)

    def _kind(self, role: str, kind):
        key = f"kind/{role}"
        if key not in self._cache:
            path = self.files.get(role)
            self._cache[key] = None if path is None else kind.read(path, self.params)
        return self._cache[key]

    def linear_model(self):
        """The linear model's summary (role ``linear_model``), its checksum verified (:func:`read_json`)."""
        return self._read("linear_model", read_json)

    def mechanisms(self):
        """The locked-torsion classification of the Rayleigh map (role ``mechanisms``), its checksum verified."""
        return self._read("mechanisms", read_json)

    def map_fields(self, damping: str):
        """The claims' arrays of the dynamic map of ``damping`` (:meth:`DynamicMap.claim_fields`)."""
        return self._read(f"map_{damping}", lambda _: self.dynamic_map(damping).claim_fields())

    def pmap_fields(self, damping: str):
        """The claims' arrays of the probability map of ``damping`` (:meth:`ProbabilityMap.claim_fields`)."""
        return self._read(f"pmap_{damping}", lambda _: self.probability_map(damping).claim_fields())
