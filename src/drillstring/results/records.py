"""The array result files: how a time-history file and the FRF bands file lay out their arrays, in one place.

A time-history file (role ``reduced``, every reduced-model run of the cases; role ``full/<case>_<model>``, one
full-DOF run) holds, per run key ``<case>/<damping>`` or ``<case>/<model>``, the signals of :data:`SIGNALS` at
the output instants and the run's regime record as numeric arrays; its metadata holds the records too (under
``cases`` for the reduced runs, ``regime`` for a full run).  The FRF bands file (role ``frf_bands``) holds the
excitation frequencies, per law the deterministic response and per law, dispersion and kind the band's two edges.

:class:`TimeHistoryFile` and :class:`FrfBandFile` are the one spelling of these layouts: the workflow writes
through them, and every reader (the claims' source, the figures' readings, the report) reads through them,
each file read once with its checksum (:func:`~drillstring.results.files.read_npz`).  This module sits with the
io layer beside :mod:`~drillstring.results.files`: the readings below the results layer read it.
"""

from __future__ import annotations

from collections.abc import Mapping
from pathlib import Path

import numpy as np

from .files import read_npz, write_npz

__all__ = ["SIGNALS", "TimeHistoryFile", "FrfBandFile"]

#: the signals a time-history file stores per run: output instants (s), bit speed (rad/s), the observation
#: node's lateral displacements (m) and the largest r / r_c over the nodes (-)
SIGNALS = ("t", "bit_speed", "v_obs", "w_obs", "radial_ratio_max")


class _NpzFile:
    """The arrays and the metadata of one ``.npz`` result file."""

    def __init__(self, arrays: Mapping[str, np.ndarray], meta: Mapping):
        self.arrays, self.meta = dict(arrays), dict(meta)

    @classmethod
    def read(cls, path: str | Path):
        """The file at ``path``, its checksum verified (:func:`read_npz`)."""
        arrays, meta = read_npz(path)
        return cls(arrays, meta)

    def write(self, path: str | Path) -> Path:
        """Write the file atomically (:func:`write_npz`)."""
        return write_npz(path, metadata=self.meta, **self.arrays)


class TimeHistoryFile(_NpzFile):
    """A time-history file: the runs' signals by run key, and their regime records."""

    @staticmethod
    def run_arrays(key: str, signals: Mapping[str, np.ndarray], record: Mapping) -> dict[str, np.ndarray]:
        """The arrays of run ``key``: each signal of :data:`SIGNALS` and each entry of its regime ``record`` (a
        missing value, None, as NaN: the file holds numeric arrays only, no pickles)."""
        missing = [s for s in SIGNALS if s not in signals]
        if missing:
            raise ValueError(f"run {key!r}: no signal(s) {missing}; a time-history run stores {list(SIGNALS)}")
        out = {f"{key}/{s}": np.asarray(signals[s]) for s in SIGNALS}
        out.update({f"{key}/{k}": np.array(np.nan if v is None else v,
                                           dtype=float if v is None or isinstance(v, list) else None)
                    for k, v in record.items()})
        return out

    def signals(self, key: str) -> dict[str, np.ndarray] | None:
        """The signals of :data:`SIGNALS` of run ``key``; None for a run the file does not hold."""
        if f"{key}/t" not in self.arrays:
            return None
        return {s: self.arrays[f"{key}/{s}"] for s in SIGNALS}

    def record(self, key: str) -> dict | None:
        """The regime record of run ``key`` as the metadata holds it (a reduced run's also names its ``wob_kN``,
        ``rpm`` and ``damping``); None for a run the file does not hold."""
        if f"{key}/t" not in self.arrays:
            return None
        return self.meta["cases"][key] if "cases" in self.meta else self.meta["regime"]

    def condition(self, key: str) -> tuple[float, float]:
        """The weight on bit (kN) and top speed (rpm) of run ``key``."""
        where = self.meta["cases"][key] if "cases" in self.meta else self.meta
        return where["wob_kN"], where["rpm"]

    @property
    def keys(self) -> list[str]:
        """The run keys the file holds, in its order."""
        return [k[: -len("/t")] for k in self.arrays if k.endswith("/t")]


class FrfBandFile(_NpzFile):
    """The FRF bands file: ``frequency_hz``, ``<law>/deterministic`` and ``<law>/<delta>/<kind>/min|max``."""

    @staticmethod
    def band_key(law: str, delta: float, kind: str, edge: str) -> str:
        """The array of one edge (``min`` or ``max``) of the band of ``law`` at dispersion ``delta`` and ``kind``."""
        return f"{law}/{delta:g}/{kind}/{edge}"

    @classmethod
    def from_bands(cls, frequency_hz, deterministic: Mapping[str, np.ndarray],
                   band: Mapping[tuple[str, float, str], tuple[np.ndarray, np.ndarray]], meta: Mapping):
        """The file of the envelopes ``deterministic`` (law -> response) and ``band`` ((law, delta, kind) ->
        (min, max))."""
        arrays = {"frequency_hz": np.asarray(frequency_hz)}
        for law, det in deterministic.items():  # per law: its deterministic response, then its bands
            arrays[f"{law}/deterministic"] = np.asarray(det)
            for (name, delta, kind), (lo, hi) in band.items():
                if name == law:
                    arrays[cls.band_key(law, delta, kind, "min")] = np.asarray(lo)
                    arrays[cls.band_key(law, delta, kind, "max")] = np.asarray(hi)
        return cls(arrays, meta)

    @property
    def frequency_hz(self) -> np.ndarray:
        return self.arrays["frequency_hz"]

    def laws(self, order=None) -> list[str]:
        """The laws the file holds (those of ``order`` first, in its order, when given)."""
        held = [k[: -len("/deterministic")] for k in self.arrays if k.endswith("/deterministic")]
        return [m for m in order if m in held] if order is not None else held

    def deterministic(self, law: str) -> np.ndarray:
        return self.arrays[f"{law}/deterministic"]

    def band(self, law: str, delta: float, kind: str) -> tuple[np.ndarray, np.ndarray]:
        """(min, max) of the band of ``law`` at dispersion ``delta`` and ``kind``."""
        return (self.arrays[self.band_key(law, delta, kind, "min")], self.arrays[self.band_key(law, delta, kind, "max")])

    def bands(self) -> dict[str, tuple[np.ndarray, np.ndarray]]:
        """Every band by its prefix ``<law>/<delta>/<kind>``: (min, max)."""
        return {k[: -len("/min")]: (a, self.arrays[k[: -len("/min")] + "/max"])
                for k, a in self.arrays.items() if k.endswith("/min")}
