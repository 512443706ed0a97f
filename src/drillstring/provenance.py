"""Provenance stamps and atomic output files.

Every result file carries the parameters' hash, the profile, the code version
(git commit, with ``+dirty`` when the work tree has uncommitted changes) and the
date.  Files are written to a temporary name in the same folder and renamed, so
an interrupted run never leaves a half-written output behind.
"""

from __future__ import annotations

import ast
import datetime as _dt
import hashlib
import json
import os
import re
import subprocess
import tempfile
from pathlib import Path
from typing import Any, Mapping

import numpy as np

from . import __version__
from .config import ConfigError

__all__ = ["code_files", "code_version", "stamp", "atomic_path", "write_json", "write_npz", "read_npz", "save_figure",
           "ResultFileError", "rebuilt_by", "write_dataset", "read_dataset", "dataset_digest", "CHECKSUM_ATTR",
           "read_json", "json_digest"]


_PACKAGE_DIR = Path(__file__).resolve().parent
# The repository the package runs from (the folder above src/ of a checkout; the workflow's ROOT).
ROOT = _PACKAGE_DIR.parents[1]


def _imported(tree, package: str, toplevel_only: bool) -> set[str]:
    """Modules of ``drillstring`` named by the import statements of a parsed file."""
    nodes = tree.body if toplevel_only else list(ast.walk(tree))
    found = set()
    for node in nodes:
        if isinstance(node, ast.Import):
            found |= {a.name for a in node.names if a.name.split(".")[0] == "drillstring"}
        elif isinstance(node, ast.ImportFrom):
            if node.level:  # relative: from .x import y / from . import y
                base = package.rsplit(".", node.level - 1)[0] if node.level > 1 else package
                mod = f"{base}.{node.module}" if node.module else base
            elif node.module and node.module.split(".")[0] == "drillstring":
                mod = node.module
            else:
                continue
            found.add(mod)
            found |= {f"{mod}.{a.name}" for a in node.names}  # names that are submodules
    return found


def _module_file(name: str) -> Path | None:
    rel = Path(*name.split(".")[1:])
    if not name.split(".")[1:]:
        return _PACKAGE_DIR / "__init__.py"
    for candidate in (_PACKAGE_DIR / rel.with_suffix(".py"), _PACKAGE_DIR / rel / "__init__.py"):
        if candidate.is_file():
            return candidate
    return None


def code_files(*modules: str, scripts=(), toplevel_only=()) -> list[str]:
    """Source files of the package that ``modules`` and ``scripts`` import, transitively.

    The workflow makes them inputs of the rules, so editing the integrator reruns the simulations
    and editing a plot helper reruns exactly the figures whose notebooks import it.  Every import
    statement counts (also those inside functions), except in the modules of ``toplevel_only``
    (the workflow's dispatcher, whose steps import what they need and are listed per rule).
    Paths are relative to the repository when the package runs from one.
    """
    pending = [("drillstring", m) for m in modules]
    for script in scripts:
        tree = ast.parse(Path(script).read_text())
        pending += [("drillstring", m) for m in sorted(_imported(tree, "drillstring", False))]
    seen: dict[str, Path] = {}
    while pending:
        _, name = pending.pop()
        if name in seen:
            continue
        path = _module_file(name)
        if path is None:
            continue
        seen[name] = path
        parts = name.split(".")
        package = name if path.name == "__init__.py" else ".".join(parts[:-1])
        for parent in range(2, len(parts)):  # importing a.b.c runs a.b's __init__
            pending.append(("drillstring", ".".join(parts[:parent])))
        tree = ast.parse(path.read_text())
        pending += [("drillstring", m) for m in sorted(_imported(tree, package, name in toplevel_only))]
    out = []
    for path in seen.values():
        out.append(str(path.relative_to(ROOT)) if path.is_relative_to(ROOT) else str(path))
    return sorted(set(out))


def code_version() -> str:
    """Git commit of the repository the package runs from (``+dirty`` if modified)."""
    env = os.environ.get("DRILLSTRING_CODE_VERSION")
    if env:
        return env
    try:
        commit = subprocess.run(["git", "-C", str(ROOT), "rev-parse", "--short=12", "HEAD"], capture_output=True,
                                text=True, timeout=10, check=True).stdout.strip()
        dirty = subprocess.run(["git", "-C", str(ROOT), "status", "--porcelain", "--", "src", "notebooks", "Snakefile",
                                "rules"], capture_output=True, text=True, timeout=10).stdout.strip()
        return commit + ("+dirty" if dirty else "")
    except (OSError, subprocess.SubprocessError):  # no git, or not a git checkout (an installed package)
        return f"drillstring-{__version__}"


def _display_path(origin: str) -> str:
    """A parameter file's path as a stamp shows it: relative to the repository when inside it."""
    path = Path(origin)
    if not path.is_absolute():
        return origin
    return str(path.relative_to(ROOT)) if path.is_relative_to(ROOT) else origin


def _file_hashes(origin: str) -> dict:
    """SHA-256 of the file(s) the parameters were read from (a variant and the file it extends)."""
    from .config import ConfigError, model_files

    path = Path(origin)
    if not path.is_file():
        return {}
    try:
        files = model_files(path)
    except ConfigError:
        files = [path]
    return {_display_path(str(f.resolve())): hashlib.sha256(f.read_bytes()).hexdigest() for f in files}


def stamp(params=None, profile=None, **extra) -> dict:
    """Metadata for a result file: code version, parameter hash, profile and date."""
    out: dict[str, Any] = {
        "code_version": code_version(),
        "package_version": __version__,
        "created": _dt.datetime.now(_dt.timezone.utc).isoformat(timespec="seconds"),
    }
    if params is not None:
        out["parameter_hash"] = params.hash
        out["parameter_file"] = _display_path(params.origin)
        out["parameter_files_sha256"] = _file_hashes(params.origin)
    if profile is not None:
        out["profile"] = profile.name
        out["profile_hash"] = profile.hash
    out.update(extra)
    return out


class atomic_path:
    """Context manager yielding a temporary path that replaces ``path`` on success."""

    def __init__(self, path: str | Path, suffix: str | None = None):
        self.path = Path(path)
        self.suffix = suffix if suffix is not None else self.path.suffix

    def __enter__(self) -> Path:
        self.path.parent.mkdir(parents=True, exist_ok=True)
        fd, tmp = tempfile.mkstemp(prefix=f".{self.path.name}.", suffix=self.suffix, dir=self.path.parent)
        os.close(fd)
        self.tmp = Path(tmp)
        return self.tmp

    def __exit__(self, exc_type, exc, tb):
        if exc_type is None:
            os.chmod(self.tmp, 0o644)  # mkstemp creates 0600; results are meant to be shared
            os.replace(self.tmp, self.path)
        else:
            self.tmp.unlink(missing_ok=True)
        return False


def _jsonable(obj):
    if isinstance(obj, np.ndarray):
        return obj.tolist()
    if isinstance(obj, (np.floating, np.integer, np.bool_)):
        return obj.item()
    if isinstance(obj, Mapping):
        return {str(k): _jsonable(v) for k, v in obj.items()}
    if isinstance(obj, (list, tuple)):
        return [_jsonable(v) for v in obj]
    return obj


def write_json(path: str | Path, data: Mapping, metadata: Mapping | None = None) -> Path:
    """Write ``{"metadata": ..., **data}`` atomically as indented JSON, the :func:`json_digest` of the data in
    the metadata's :data:`CHECKSUM_ATTR` (:func:`read_json` verifies it)."""
    body = _jsonable(data)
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
        np.savez_compressed(tmp, metadata=np.array(json.dumps(_jsonable(metadata or {}))), **arrays)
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


# ---------------------------------------------------------------------------- reading result files
class ResultFileError(ConfigError):
    """A result file that cannot be read or fails its checksum: one line with the path and the rule that
    rebuilds it (:func:`rebuilt_by`)."""

    def __init__(self, path, reason: str):
        self.path, self.reason = Path(path), reason
        super().__init__(f"{path}: not a readable result file ({reason}); {rebuilt_by(path)}")


# Which workflow rule makes a result file, by its path under results/<size>/ (rules/*.smk)
_RULE_OF_PATH = (
    (r"(^|/)modes/[^/]+\.npz$", "modes"),
    (r"(^|/)maps/[^/]+/shard_\d+\.nc$", "map_shard"),
    (r"(^|/)maps/map_[^/]+\.nc$", "map_gather"),
    (r"(^|/)probability/[^/]+/shard_\d+\.nc$", "probability_shard"),
    (r"(^|/)probability/pmap_[^/]+\.nc$", "probability_gather"),
)


def rebuilt_by(path) -> str:
    """Advice that ends a :class:`ResultFileError`: the rule that makes ``path`` and how to rebuild it.

    Snakemake cannot tell a damaged file from a good one by its date, so the file is named as a target
    to ``--forcerun``; the outputs that depend on it are rebuilt after it (and a gathered map, whose
    output is flagged ``update``, is kept until its inputs are sound).
    """
    text = Path(path).as_posix()
    rule = next((r for pattern, r in _RULE_OF_PATH if re.search(pattern, text)), None)
    if rule is None:
        return "rebuild it with the step that made it"
    return f"rule {rule} rebuilds it: snakemake --forcerun {text} (with the run's --config)"


def _reason(exc: BaseException) -> str:
    text = str(exc).splitlines()[0] if str(exc).strip() else ""
    return f"{type(exc).__name__}: {text}" if text else type(exc).__name__


#: the global attribute of a netCDF result file holding its content checksum (:func:`dataset_digest`)
CHECKSUM_ATTR = "content_sha256"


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


def save_figure(fig, path: str | Path, metadata: Mapping | None = None, dpi: int = 150) -> Path:
    """Save a matplotlib figure atomically with provenance in the PNG text chunks."""
    meta = {"Software": f"drillstring {__version__}"}
    for k, v in (metadata or {}).items():
        meta[str(k)] = v if isinstance(v, str) else json.dumps(_jsonable(v))
    with atomic_path(path, suffix=Path(path).suffix) as tmp:
        fig.savefig(tmp, dpi=dpi, metadata=meta, format=Path(path).suffix.lstrip("."))
    return Path(path)
