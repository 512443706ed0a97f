"""What the claims read from a run: the :class:`ClaimsSource` protocol, and :class:`ResultFiles`, the source of
one workflow size's result files.

:func:`drillstring.claims.evaluate` judges every claim on a *source*; the quantities of
:mod:`drillstring.claim_quantities` call its methods, each of which returns None for a result the source does
not hold (the claim is then "not computed").  Three sources implement :class:`ClaimsSource`:

* :class:`ResultFiles` here: the result files of a workflow size, by role (:data:`~drillstring.results.layout.PATHS`),
  each map read through its kind (:class:`~drillstring.results.grid_maps.DynamicMap`,
  :class:`~drillstring.results.grid_maps.ProbabilityMap`); what the report, the manuscript and the notebooks judge;
* :class:`drillstring.claims.ResultFiles`, which it extends (the claims' own reader of the same files);
* :class:`drillstring.claims.CandidateRun`: one candidate of the stabilizer study, which holds only ensembles and a
  coarse Rayleigh map and answers None for the rest.

``tests/test_results_package.py`` checks that every method the quantities call is a member of the protocol and
that the three sources implement it.
"""

from __future__ import annotations

from collections.abc import Mapping
from pathlib import Path
from typing import Any, Protocol, runtime_checkable

from .. import claims
from .grid_maps import DynamicMap, ProbabilityMap

__all__ = ["ClaimsSource", "ResultFiles"]


@runtime_checkable
class ClaimsSource(Protocol):
    """The results a claim is judged on (:func:`drillstring.claims.evaluate`); every reader returns None (an empty
    list for :meth:`full_runs`) for a result the source does not hold."""

    params: Any  # the model (drillstring.config.ModelParameters): bounds named after parameters

    def members(self, case: str) -> list[dict] | None:
        """The regime records of the seeded ensemble of drilling case ``case``."""

    def quantity(self, name: str, claim: Mapping) -> Any:
        """The named quantity (:data:`drillstring.claims.QUANTITIES`) for the part ``claim``."""

    def linear_model(self) -> dict | None:
        """The linear model's summary (``linear_model.json``)."""

    def modal_convergence(self) -> dict | None:
        """Meshes, MAC and natural frequencies of the convergence study."""

    def reduced(self) -> dict | None:
        """The metadata of the reduced-model time histories."""

    def reduced_run(self, case: str, damping: str):
        """One reduced-model run (:class:`drillstring.claims.RunSignals`)."""

    def full_runs(self) -> list[dict]:
        """The metadata of every full-DOF run."""

    def full_run(self, case: str, model: str):
        """One full-DOF run (:class:`drillstring.claims.RunSignals`)."""

    def dispersion(self) -> dict | None:
        """The dispersion study's summary."""

    def dispersion_arrays(self) -> dict | None:
        """The dispersion study's arrays."""

    def frf(self) -> dict | None:
        """The FRF bands of every law."""

    def map_fields(self, damping: str):
        """The dynamic map of ``damping`` (:class:`drillstring.claim_quantities.MapFields`)."""

    def pmap_fields(self, damping: str):
        """The probability map of ``damping`` (:class:`drillstring.claim_quantities.ProbabilityFields`)."""

    def mechanisms(self) -> dict | None:
        """The locked-torsion classification of the Rayleigh map."""


class ResultFiles(claims.ResultFiles):
    """The results of one workflow size, read from the files named in ``files`` (role -> path), each file read
    once; the maps through their kinds (:class:`DynamicMap`, :class:`ProbabilityMap`), the other files as
    :class:`drillstring.claims.ResultFiles` reads them.  A role not given reads as missing ("not computed")."""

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

    def map_fields(self, damping: str):
        """The claims' arrays of the dynamic map of ``damping`` (:meth:`DynamicMap.claim_fields`)."""
        return self._read(f"map_{damping}", lambda _: self.dynamic_map(damping).claim_fields())

    def pmap_fields(self, damping: str):
        """The claims' arrays of the probability map of ``damping`` (:meth:`ProbabilityMap.claim_fields`)."""
        return self._read(f"pmap_{damping}", lambda _: self.probability_map(damping).claim_fields())
