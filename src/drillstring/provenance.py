"""Provenance stamps and atomic output files.

Every result file carries the parameters' hash, the profile, the code version
(git commit, with ``+dirty`` when the work tree has uncommitted changes) and the
date (:func:`stamp`).  Files are written to a temporary name in the same folder and
renamed (:class:`atomic_path`), so an interrupted run never leaves a half-written
output behind.  How each kind of result file is written, checksummed and refused
when damaged is :mod:`drillstring.results.files`.
"""

from __future__ import annotations

import ast
import datetime as _dt
import hashlib
import json
import os
import subprocess
import tempfile
from pathlib import Path
from typing import Any, Mapping

import numpy as np

from . import __version__

__all__ = ["code_files", "code_version", "stamp", "atomic_path", "jsonable", "save_figure"]


_PACKAGE_DIR = Path(__file__).resolve().parent
# The repository the package runs from (the folder above src/ of a checkout; the workflow's ROOT).
ROOT = _PACKAGE_DIR.parents[1]


def _type_checking_nodes(tree) -> set[int]:
    """The ids of the nodes under ``if TYPE_CHECKING:`` (imports for annotations, never run)."""
    return {id(n) for node in ast.walk(tree) if isinstance(node, ast.If) and _is_type_checking(node.test)
            for stmt in node.body for n in ast.walk(stmt)}


def _is_type_checking(test) -> bool:
    """``TYPE_CHECKING`` or ``typing.TYPE_CHECKING`` itself (not ``not TYPE_CHECKING``, whose body runs)."""
    return (isinstance(test, ast.Name) and test.id == "TYPE_CHECKING") or (
        isinstance(test, ast.Attribute) and test.attr == "TYPE_CHECKING")


def _imported(tree, package: str, toplevel_only: bool, run_time_only: bool = False) -> set[str]:
    """Modules of ``drillstring`` named by the import statements of a parsed file; ``run_time_only`` leaves out
    those under ``if TYPE_CHECKING:``."""
    nodes = tree.body if toplevel_only else list(ast.walk(tree))
    skip = _type_checking_nodes(tree) if run_time_only else set()
    found = set()
    for node in nodes:
        if id(node) in skip:
            continue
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
    # (the module, whether it is reached only as the package above an imported module): a package's
    # __init__ reached that way runs only its run-time imports, and one imported from (``from .results
    # import Layout``) all, its ``TYPE_CHECKING`` ones too, which name the modules its lazy names come from
    pending = [(m, False) for m in modules]
    for script in scripts:
        tree = ast.parse(Path(script).read_text())
        pending += [(m, False) for m in sorted(_imported(tree, "drillstring", False))]
    seen: dict[str, Path] = {}
    whole: set[str] = set()  # the modules whose every import is followed
    while pending:
        name, as_parent = pending.pop()
        if name in whole or (as_parent and name in seen):
            continue
        path = _module_file(name)
        if path is None:
            continue
        seen[name] = path
        if not as_parent:
            whole.add(name)
        parts = name.split(".")
        package = name if path.name == "__init__.py" else ".".join(parts[:-1])
        for parent in range(2, len(parts)):  # importing a.b.c runs a.b's __init__
            pending.append((".".join(parts[:parent]), True))
        tree = ast.parse(path.read_text())
        pending += [(m, False) for m in sorted(_imported(tree, package, name in toplevel_only, run_time_only=as_parent))]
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


def jsonable(obj):
    """``obj`` with numpy arrays and scalars as Python lists and numbers, mappings' keys as strings: what JSON holds."""
    if isinstance(obj, np.ndarray):
        return obj.tolist()
    if isinstance(obj, (np.floating, np.integer, np.bool_)):
        return obj.item()
    if isinstance(obj, Mapping):
        return {str(k): jsonable(v) for k, v in obj.items()}
    if isinstance(obj, (list, tuple)):
        return [jsonable(v) for v in obj]
    return obj


def save_figure(fig, path: str | Path, metadata: Mapping | None = None, dpi: int = 150) -> Path:
    """Save a matplotlib figure atomically with provenance in the PNG text chunks."""
    meta = {"Software": f"drillstring {__version__}"}
    for k, v in (metadata or {}).items():
        meta[str(k)] = v if isinstance(v, str) else json.dumps(jsonable(v))
    with atomic_path(path, suffix=Path(path).suffix) as tmp:
        fig.savefig(tmp, dpi=dpi, metadata=meta, format=Path(path).suffix.lstrip("."))
    return Path(path)
