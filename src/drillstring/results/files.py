"""The result files' integrity: how each kind is written and read, its checksum, and the refusal of a bad one.

Every result file carries a content checksum that its reader verifies: a JSON file (:func:`write_json`) the
SHA-256 of its canonical text in its metadata's :data:`CHECKSUM_ATTR`, a netCDF map (:func:`write_dataset`) that
of its variables and attributes in the same global attribute, an ``.npz`` archive (:func:`write_npz`) the ZIP
format's CRC-32 of each member.  A file that cannot be read or fails its checksum is refused with a
:class:`ResultFileError`: one line naming the file and the workflow rule that rebuilds it (:func:`rebuilt_by`,
from the role -> rule table of :mod:`drillstring.results.layout`).  Every file is written atomically
(:class:`drillstring.provenance.atomic_path`), so an interrupted run leaves no half-written file.

This module sits with the io layer (``tests/test_layers.py``): every layer that writes or reads a result file
imports it, and it imports only the model layer, :mod:`drillstring.provenance` and the layout.
"""

from __future__ import annotations

import hashlib
import json
import os
from pathlib import Path
from typing import Mapping

import numpy as np

from ..config import ConfigError
from ..provenance import atomic_path, jsonable
from .layout import rule_of_path

__all__ = ["CHECKSUM_ATTR", "ResultFileError", "rebuilt_by", "write_json", "read_json", "json_digest", "write_npz",
           "read_npz", "write_dataset", "read_dataset", "dataset_digest"]

#: the metadata entry of a JSON result file, and the global attribute of a netCDF one, holding its content checksum
CHECKSUM_ATTR = "content_sha256"


def write_json(path: str | Path, data: Mapping, metadata: Mapping | None = None) -> Path:
    """Write ``{"metadata": ..., **data}`` atomically as indented JSON, the :func:`json_digest` of the data in
    the metadata's :data:`CHECKSUM_ATTR` (:func:`read_json` verifies it)."""
    body = jsonable(data)
    doc = {"metadata": {**dict(metadata or {}), CHECKSUM_ATTR: json_digest(body)}}
    doc.update(body)
    with atomic_path(path) as tmp:
        tmp.write_text(json.dumps(doc, indent=1, allow_nan=True) + "\n")
    return Path(path)


def json_digest(data: Mapping) -> str:
    """SHA-256 of a JSON document's canonical text (sorted keys, no spaces): what :func:`write_json` stamps."""
    canonical = json.dumps(data, sort_keys=True, separators=(",", ":"), allow_nan=True)
    return hashlib.sha256(canonical.encode()).hexdigest()


def read_json(path: str | Path) -> dict:
    """A result file of :func:`write_json`, its content checksum verified when its metadata carries one.

    Raises :class:`ResultFileError` for a file that is not a JSON object (truncated, binary) or whose data
    differ from the checksum; ``FileNotFoundError`` for a missing one."""
    path = Path(path)
    try:
        doc = json.loads(path.read_text(encoding="utf-8"))
    except FileNotFoundError:
        raise
    except (UnicodeDecodeError, json.JSONDecodeError, OSError) as exc:
        raise ResultFileError(path, _reason(exc)) from None
    if not isinstance(doc, dict) or not isinstance(doc.get("metadata", {}), dict):
        raise ResultFileError(path, "not a JSON object with a metadata object")
    recorded = doc.get("metadata", {}).get(CHECKSUM_ATTR)
    if recorded is not None and recorded != json_digest({k: v for k, v in doc.items() if k != "metadata"}):
        raise ResultFileError(path, f"its content differs from its checksum {CHECKSUM_ATTR}")
    return doc


def write_npz(path: str | Path, metadata: Mapping | None = None, **arrays) -> Path:
    """Write arrays to ``.npz`` atomically; metadata goes into the ``metadata`` entry as JSON."""
    with atomic_path(path, suffix=".npz") as tmp:
        np.savez_compressed(tmp, metadata=np.array(json.dumps(jsonable(metadata or {}))), **arrays)
    return Path(path)


def read_npz(path: str | Path) -> tuple[dict[str, np.ndarray], dict]:
    """The arrays and the metadata of a file of :func:`write_npz`.

    Each member of the archive carries the ZIP format's CRC-32 of its content, which :mod:`zipfile`
    checks as it reads the member whole; a truncated, garbled or foreign file raises
    :class:`ResultFileError` (one line: the path and the rule that rebuilds it).
    """
    import zipfile
    import zlib

    try:
        z = np.load(path, allow_pickle=False)
        if not isinstance(z, np.lib.npyio.NpzFile):  # a bare .npy array, not an archive of write_npz
            raise ValueError("a single array, not an archive of arrays")
        with z:
            arrays = {k: z[k] for k in z.files if k != "metadata"}
            meta = json.loads(str(z["metadata"])) if "metadata" in z.files else {}
    except FileNotFoundError:
        raise
    except (zipfile.BadZipFile, zlib.error, EOFError, OSError, ValueError, KeyError) as exc:
        # ValueError also covers numpy's "Object arrays cannot be loaded when allow_pickle=False"
        raise ResultFileError(path, _reason(exc)) from None
    if not isinstance(meta, dict):
        raise ResultFileError(path, f"its metadata is a {type(meta).__name__}, not a mapping")
    return arrays, meta


class ResultFileError(ConfigError):
    """A result file that cannot be read or fails its checksum: one line with the path and the rule that
    rebuilds it (:func:`rebuilt_by`)."""

    def __init__(self, path, reason: str):
        self.path, self.reason = Path(path), reason
        super().__init__(f"{path}: not a readable result file ({reason}); {rebuilt_by(path)}")

    def __reduce__(self):
        # The message is rebuilt from the two arguments, so an error raised in a worker process crosses back.
        return type(self), (self.path, self.reason)


def rebuilt_by(path) -> str:
    """Advice that ends a :class:`ResultFileError`: the rule that makes ``path`` and how to rebuild it.

    The rule is that of the file's role (:func:`drillstring.results.layout.rule_of_path`, from the one
    role -> path table).  Snakemake cannot tell a damaged file from a good one by its date, so the file is
    named as a target to ``--forcerun``; the outputs that depend on it are rebuilt after it (and a gathered
    map, whose output is flagged ``update``, is kept until its inputs are sound).
    """
    text = Path(path).as_posix()
    rule = rule_of_path(text)
    if rule is None:
        return "rebuild it with the step that made it"
    return f"rule {rule} rebuilds it: snakemake --forcerun {text} (with the run's --config)"


def _reason(exc: BaseException) -> str:
    text = str(exc).splitlines()[0] if str(exc).strip() else ""
    return f"{type(exc).__name__}: {text}" if text else type(exc).__name__


def _canonical(value):
    """An attribute value as JSON can hold it: numpy scalars and arrays as Python numbers and lists."""
    if isinstance(value, np.ndarray):
        return value.tolist()
    if isinstance(value, (np.generic,)):
        return value.item()
    if isinstance(value, bytes):
        return value.decode("utf-8", "replace")
    return value


def dataset_digest(ds) -> str:
    """SHA-256 of an xarray Dataset's content: every variable's name, dims, dtype, values and attributes,
    and the global attributes but :data:`CHECKSUM_ATTR`, in a form that survives a netCDF round trip."""
    h = hashlib.sha256()
    for name in sorted(map(str, ds.variables)):
        var = ds.variables[name]
        values = np.asarray(var.values)
        attrs = {str(k): _canonical(v) for k, v in var.attrs.items()}
        kind = "text" if values.dtype.kind in "OUS" else values.dtype.str
        h.update(json.dumps([name, list(var.dims), list(values.shape), kind, attrs], sort_keys=True,
                            default=str).encode())
        if kind == "text":
            h.update("\x1f".join(str(_canonical(x)) for x in values.ravel()).encode())
        else:
            h.update(np.ascontiguousarray(values).tobytes())
    attrs = {str(k): _canonical(v) for k, v in ds.attrs.items() if k != CHECKSUM_ATTR}
    h.update(json.dumps(attrs, sort_keys=True, default=str).encode())
    return h.hexdigest()


def write_dataset(ds, path: str | Path) -> Path:
    """Write an xarray Dataset as netCDF (h5netcdf) atomically, its :func:`dataset_digest` in the global
    attribute :data:`CHECKSUM_ATTR` (:func:`read_dataset` verifies it).

    The file is encoded in memory and written with plain file I/O, so a full disk is an ``OSError`` and
    no HDF5 file is left open behind it (one open at exit crashed the interpreter on a full disk)."""
    ds = ds.copy()
    ds.attrs[CHECKSUM_ATTR] = dataset_digest(ds)
    data = bytes(ds.to_netcdf(engine="h5netcdf"))
    try:
        with atomic_path(path, suffix=".nc") as tmp:
            with open(tmp, "wb") as f:
                f.write(data)
                f.flush()
                os.fsync(f.fileno())
    except OSError as exc:
        if exc.filename is not None:
            raise
        raise OSError(exc.errno, exc.strerror, str(path)) from None  # name the file a full disk refused
    return Path(path)


class _QuietHalfOpenedFiles:
    """Within it, an h5netcdf file that failed half-way through opening (a damaged file) is closed silently:
    its destructor would print a traceback (its ``close`` needs an attribute set only once open), and the
    damage is reported in one line already.  Every other unraisable exception goes to the usual hook."""

    def __enter__(self):
        import sys

        self.hook = sys.unraisablehook

        def hook(unraisable):
            if not (isinstance(unraisable.exc_value, AttributeError) and "_writable" in str(unraisable.exc_value)):
                self.hook(unraisable)

        sys.unraisablehook = hook
        return self

    def __exit__(self, *exc):
        import gc
        import sys

        gc.collect()
        sys.unraisablehook = self.hook
        return False


def read_dataset(path: str | Path):
    """A netCDF result file loaded into memory, its content checksum verified when it carries one.

    Raises :class:`ResultFileError` for a file that HDF5 cannot read (truncated, garbled, not netCDF) or
    whose content differs from its checksum; ``FileNotFoundError`` for a missing one.
    """
    import io

    import xarray as xr

    path = Path(path)
    try:
        data = path.read_bytes()
    except FileNotFoundError:
        raise
    except OSError as exc:  # a folder, a fifo...
        raise ResultFileError(path, _reason(exc)) from None
    failure = None
    with _QuietHalfOpenedFiles():
        try:  # from memory: a damaged file left open by a failed read cannot stand in for the next read of its path
            with xr.open_dataset(io.BytesIO(data), engine="h5netcdf") as d:
                ds = d.load()
        except Exception as exc:  # h5py, h5netcdf and xarray raise OSError, ValueError, KeyError... for damaged files
            failure = _reason(exc)
    if failure is not None:
        raise ResultFileError(path, failure)
    recorded = ds.attrs.get(CHECKSUM_ATTR)
    if recorded is not None and str(recorded) != dataset_digest(ds):
        raise ResultFileError(path, f"its content differs from its checksum {CHECKSUM_ATTR}")
    return ds


