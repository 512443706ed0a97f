"""What the claims read from a run: :class:`ResultFiles`, the source of one workflow size's result files, and the
:class:`ClaimsSource` protocol every source derives from (defined beside the claims, in :mod:`drillstring.claims`).

:func:`drillstring.claims.evaluate` judges every claim on a *source*; the quantities of
:mod:`drillstring.claim_quantities` call its methods, each of which returns None for a result the source does
not hold (the claim is then "not computed").  Two sources implement :class:`ClaimsSource`:

* :class:`ResultFiles` here: the result files of a workflow size, by role (:data:`~drillstring.results.layout.PATHS`),
  each read once with its checksum verified, the maps through their kinds
  (:class:`~drillstring.results.grid_maps.DynamicMap`, :class:`~drillstring.results.grid_maps.ProbabilityMap`);
  what the report, the manuscript and the notebooks judge;
* :class:`drillstring.claims.CandidateRun`: one candidate of the stabilizer study, which holds only ensembles and a
  coarse Rayleigh map; it takes the protocol's None for the rest.

``tests/test_results_package.py`` checks that every method the quantities call is a member of the protocol, and
that :class:`ResultFiles` defines every reader itself (deriving from the protocol, a reader it lost would answer
None silently).
"""

from __future__ import annotations

from collections.abc import Mapping
from pathlib import Path
from typing import Any

import numpy as np

from ..claims import ClaimsSource, RunSignals
from ..damping import MODELS as DAMPING_MODELS
from .files import ResultFileError, read_json, read_npz
from .records import FrfBandFile, TimeHistoryFile
from .grid_maps import DynamicMap, ProbabilityMap

__all__ = ["ClaimsSource", "ResultFiles"]


def _signals(file: TimeHistoryFile, key: str) -> RunSignals | None:
    """Run ``key`` of a time-history file as the claims read it: the radial displacement of the observation node."""
    sig = file.signals(key)
    if sig is None:
        return None
    return RunSignals(sig["t"], np.hypot(sig["v_obs"], sig["w_obs"]), sig["bit_speed"], sig["radial_ratio_max"],
                      dict(file.record(key)), dict(file.meta))


class ResultFiles(ClaimsSource):
    """The results of one workflow size, read from the files named in ``files`` (role -> path), each file read
    once and its checksum verified: the maps through their kinds (:class:`DynamicMap`, :class:`ProbabilityMap`),
    the JSON files through :func:`read_json`, the time histories and the FRF bands through their layouts
    (:class:`TimeHistoryFile`, :class:`FrfBandFile`), the other ``.npz`` files through :func:`read_npz`.  A role not given
    reads as missing ("not computed").

    Roles: ``linear_model``, ``modal_convergence``, ``reduced`` (time histories with their ensembles),
    ``full/<case>_<model>`` (full-DOF runs), ``dispersion``, ``map_<damping>``, ``pmap_<damping>`` (probability
    maps), ``frf_bands``, ``mechanisms``.
    """

    def __init__(self, params, files: Mapping[str, str | Path]):
        self.params = params
        self.files = {k: Path(v) for k, v in files.items()}
        self._cache: dict[str, Any] = {}

    def _read(self, role, reader):
        if role not in self._cache:
            path = self.files.get(role)
            self._cache[role] = reader(path) if path is not None else None
        return self._cache[role]

    def _npz(self, role):
        """(arrays, metadata) of the ``.npz`` file of ``role``, read once for every reader of it; None without it."""
        key = f"npz/{role}"
        if key not in self._cache:
            path = self.files.get(role)
            self._cache[key] = read_npz(path) if path is not None else None
        return self._cache[key]

    def modal_convergence(self):
        """The meshes, the MAC (per mode and per subspace) and the natural frequencies (``hz``,
        ``<family>/<mesh>``) of the convergence study."""
        def read(_):
            a, meta = self._npz("modal_convergence")
            meshes = meta["meshes"]
            return {"meshes": meshes, "mac": {m: a[f"mac/{m}"] for m in meshes},
                    "mac_subspace": {m: a[f"mac_subspace/{m}"] for m in meshes if f"mac_subspace/{m}" in a},
                    "hz": {k.replace("_hz/", "/"): a[k] for k in a if "_hz/" in k}}
        return self._read("modal_convergence", read)

    def reduced(self):
        return self._read("reduced", lambda _: self._file("reduced", TimeHistoryFile).meta)

    def members(self, case: str):
        meta = self.reduced()
        if meta is None:
            return None
        return meta.get("ensemble", {}).get("members", {}).get(case)

    def dispersion(self):
        return self._read("dispersion", lambda _: self._npz("dispersion")[1]["summary"])

    def dispersion_arrays(self):
        """The dispersion study's arrays (``<law>/xi_det``, ``<law>/<delta>/xi_samples``, ...); None without it."""
        npz = self._npz("dispersion")
        return None if npz is None else npz[0]

    def _file(self, role, kind):
        """The array file of ``role`` read once as ``kind`` (:mod:`drillstring.results.records`); None without it."""
        key = f"file/{role}"
        if key not in self._cache:
            path = self.files.get(role)
            self._cache[key] = kind.read(path) if path is not None else None
        return self._cache[key]

    def full_runs(self) -> list[dict]:
        """Metadata of every full-DOF run given (roles ``full/<case>_<model>``)."""
        return [self._file(role, TimeHistoryFile).meta for role in sorted(self.files) if role.startswith("full/")]

    def full_run(self, case: str, model: str) -> RunSignals | None:
        """The full-DOF run ``full/<case>_<model>`` (model ``complete`` or ``simplified``) at the observation node."""
        role = f"full/{case}_{model}"
        file = self._file(role, TimeHistoryFile)
        if file is None:
            return None
        run = _signals(file, f"{case}/{model}")
        if run is None:  # the role names its one run: a file without it is not that role's file
            raise ResultFileError(self.files[role], f"holds no run {case}/{model}, only {file.keys}")
        return run

    def reduced_run(self, case: str, damping: str) -> RunSignals | None:
        """The reduced-model run of ``case`` with the lateral law ``damping`` (the case's unperturbed run)."""
        file = self._file("reduced", TimeHistoryFile)
        return None if file is None else _signals(file, f"{case}/{damping}")

    def frf(self):
        """The FRF bands of every law (role ``frf_bands``): frequencies, laws and (min, max) per law, delta, kind."""
        def read(_):
            file = self._file("frf_bands", FrfBandFile)
            return {"frequency_hz": file.frequency_hz, "models": file.laws(DAMPING_MODELS), "bands": file.bands(),
                    "meta": file.meta}
        return self._read("frf_bands", read)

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
