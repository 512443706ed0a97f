"""Where every result file of a run lies: one role -> path table.

A *role* names one result file of a run, e.g. ``linear_model`` or ``map_rayleigh``; :data:`PATHS` gives
each role's path inside the run's results folder ``results/<size>/``.  A role with a wildcard in braces
(``map_{damping}``, ``full/{case}_{model}``) stands for one file per value; :meth:`Layout.path` fills it in,
:meth:`Layout.pattern` leaves it for Snakemake (a rule's output).  The Snakefile (what each figure reads, the
rules' outputs), the report (its roles), the figures (their default inputs, the step that makes a missing
file) and the site (the run's folders) read this table; no other module spells a path of ``results/``.

:class:`Layout` also names the other folders of a run: ``figures/<size>/``, ``rendered/<size>/``,
``manuscript/build/<size>/`` and ``logs/<size>/``.
"""

from __future__ import annotations

import re
import string
from collections.abc import Mapping
from dataclasses import dataclass
from pathlib import Path

from ..config import ConfigError
from ..damping import MODELS

__all__ = ["PATHS", "RULES", "STEPS", "rule_of_path", "role_of_path", "REPORT_ROLES", "SUFFIXES", "Layout", "role_of", "filename", "resolve", "step_of",
           "result_files", "checked_roles"]

# Role -> path inside results/<size>/.  {damping} is a lateral damping law (drillstring.damping.MODELS);
# {shard} a shard number as Snakemake's wildcard (the files are shard_000.nc, ...); {mesh} and {wob} the
# mesh and the weight on bit (kN) of a modes file (drillstring.modal.modes_name); {case} a drilling case
# (c220_40), {model} ``complete`` or ``simplified``; {candidate} a candidate of a study.
PATHS = {
    "modes/{mesh}_{wob}kN": "modes/{mesh}_{wob}kN.npz",
    "modal_convergence": "modal_convergence.npz",
    "linear_model": "linear_model.json",
    "reduced": "time_histories_reduced.npz",
    "torque_budget": "torque_budget.json",
    "full/{case}_{model}": "full/{case}_{model}.npz",
    "map_shard/{damping}/{shard}": "maps/{damping}/shard_{shard}.nc",
    "map_{damping}": "maps/map_{damping}.nc",
    "dispersion": "dispersion.npz",
    "frf_bands": "frf_bands.npz",
    "pmap_shard/{damping}/{shard}": "probability/{damping}/shard_{shard}.nc",
    "pmap_{damping}": "probability/pmap_{damping}.nc",
    "identification/{candidate}": "identification/{candidate}.json",
    "identification": "identification.json",
    "lever_arm": "lever_arm.json",
    "sensitivity/{candidate}": "sensitivity/{candidate}.json",
    "sensitivity": "sensitivity.json",
    "duration/{candidate}": "duration/{candidate}.json",
    "duration_study": "duration_study.json",
    "mechanisms": "mechanisms/mechanisms_rayleigh.json",
}

# Role -> the workflow step (``python -m drillstring.workflow <step> --out <file>``) that makes its file, for the
# message about a missing one (drillstring.figures); another file is named by its stem.
STEPS = {"modal_convergence": "modal_convergence", "linear_model": "linear_model", "reduced": "time_histories_reduced",
         "dispersion": "dispersion", "frf_bands": "frf_bands"}

# Role -> the workflow rule (rules/*.smk) whose output it is: the rule a refused file names
# (drillstring.results.files.rebuilt_by); tests/test_results_package.py checks it against the rules' outputs.
RULES = {
    "modes/{mesh}_{wob}kN": "modes", "modal_convergence": "modal_convergence", "linear_model": "linear_model",
    "reduced": "time_histories_reduced", "torque_budget": "torque_budget", "full/{case}_{model}": "time_history_full",
    "map_shard/{damping}/{shard}": "map_shard", "map_{damping}": "map_gather", "dispersion": "dispersion",
    "frf_bands": "frf_bands", "pmap_shard/{damping}/{shard}": "probability_shard",
    "pmap_{damping}": "probability_gather", "identification/{candidate}": "identification_candidate",
    "identification": "identification", "lever_arm": "lever_arm_comparison",
    "sensitivity/{candidate}": "sensitivity_candidate", "sensitivity": "sensitivity",
    "duration/{candidate}": "duration_candidate", "duration_study": "duration_study", "mechanisms": "mechanisms",
}

# The roles the report reads (drillstring.report): every result a claim or a section of the report reads;
# ``full/<case>_<model>`` for the full-DOF runs.
REPORT_ROLES = ("linear_model", "modal_convergence", "reduced", "dispersion", "frf_bands",
                *(f"map_{d}" for d in MODELS), *(f"pmap_{d}" for d in MODELS),
                "identification", "lever_arm", "torque_budget", "sensitivity", "mechanisms")


def _fields(pattern: str) -> list[str]:
    return [name for _, name, _, _ in string.Formatter().parse(pattern) if name]


def _regex(pattern: str) -> re.Pattern:
    """``pattern`` as a regular expression whose groups are its wildcards."""
    out, pos = "", 0
    for m in re.finditer(r"\{(\w+)\}", pattern):
        out += re.escape(pattern[pos:m.start()]) + f"(?P<{m.group(1)}>[^/]+?)"
        pos = m.end()
    return re.compile(out + re.escape(pattern[pos:]) + "$")


def role_of(role: str) -> tuple[str, dict[str, str]]:
    """The entry of :data:`PATHS` that ``role`` is (``map_rayleigh`` -> ``("map_{damping}", {"damping":
    "rayleigh"})``); a role that is none is a :class:`~drillstring.config.ConfigError`."""
    if role in PATHS:
        return role, {}
    for key in PATHS:
        if "{" in key and (m := _regex(key).match(role)):
            return key, m.groupdict()
    raise ConfigError(f"result role {role!r}: unknown; the roles are {sorted(PATHS)}")


def filename(role: str, **wildcards) -> str:
    """The file of ``role`` inside a results folder (``"maps/map_rayleigh.nc"``), its wildcards from the role
    itself (``map_rayleigh``) or given (``"map_{damping}", damping="rayleigh"``)."""
    key, found = role_of(role)
    values = {**found, **wildcards}
    missing = [f for f in _fields(key) if f not in values]
    if missing:
        raise ConfigError(f"result role {role!r}: give its wildcard(s) {missing}")
    return PATHS[key].format(**values)


SUFFIXES = (".json", ".npz", ".nc")  # the kinds of result file


def resolve(default: str) -> str:
    """A file inside a results folder, given as a path (ending in one of :data:`SUFFIXES`) or as a role
    (:func:`filename`)."""
    return default if Path(default).suffix in SUFFIXES else filename(default)


def role_of_path(path: str | Path) -> str | None:
    """The role whose file ``path`` is: a path ending in ``results/<size>/`` and a role's file
    (``results/paper/full/c220_40_complete.npz`` -> ``full/c220_40_complete``); ``None`` for any other file, such
    as a figure's numbers (``figures/quick/identification.json``) or the command line's output."""
    text = Path(path).as_posix()
    for key, pattern in PATHS.items():
        m = re.search(r"(^|/)results/[^/]+/" + _regex(pattern).pattern, text)
        if m:
            return key.format(**{f: m.group(f) for f in _fields(key)})
    return None


def rule_of_path(path: str | Path) -> str | None:
    """The workflow rule (:data:`RULES`) that makes the result file ``path`` (:func:`role_of_path`;
    ``results/paper/maps/rayleigh/shard_003.nc`` -> ``map_shard``); ``None`` for a file of no role."""
    role = role_of_path(path)
    return None if role is None else RULES[role_of(role)[0]]


def step_of(filename: str | Path) -> str:
    """The workflow step that makes the result file ``filename`` (a path inside a results folder, or its name):
    that of :data:`STEPS`, else the file's stem."""
    name = Path(filename).name
    return next((step for role, step in STEPS.items() if Path(PATHS[role]).name == name), Path(filename).stem)


@dataclass(frozen=True)
class Layout:
    """The folders and result files of the run of one workflow size, under ``root``.

    With the default ``root`` (``.``, the repository as the workflow's working directory) the paths are the
    relative strings the Snakefile writes, e.g. ``results/quick/maps/map_rayleigh.nc``.
    """

    size: str
    root: Path = Path(".")

    def _under(self, *parts: str) -> Path:
        return self.root.joinpath(*parts) if self.root != Path(".") else Path(*parts)

    @property
    def results(self) -> Path:
        """``results/<size>/``: the stamped result files of the simulation rules."""
        return self._under("results", self.size)

    @property
    def figures(self) -> Path:
        """``figures/<size>/``: each figure's PNG and the JSON of its numbers, the tables."""
        return self._under("figures", self.size)

    @property
    def rendered(self) -> Path:
        """``rendered/<size>/``: the executed notebooks."""
        return self._under("rendered", self.size)

    @property
    def manuscript(self) -> Path:
        """``manuscript/build/<size>/``: the report's numbers and the PDF."""
        return self._under("manuscript", "build", self.size)

    @property
    def logs(self) -> Path:
        """``logs/<size>/``: the jobs' logs and benchmarks."""
        return self._under("logs", self.size)

    def path(self, role: str, **wildcards) -> str:
        """The result file of ``role`` as a string (``"results/quick/maps/map_rayleigh.nc"``): a concrete role
        (``map_rayleigh``), or an entry of :data:`PATHS` with its wildcards given (``"map_{damping}",
        damping="rayleigh"``); a wildcard left out is a :class:`~drillstring.config.ConfigError`."""
        return str(self.results / filename(role, **wildcards))

    def pattern(self, role: str) -> str:
        """The file of an entry of :data:`PATHS` with its wildcards left in braces, as a Snakemake rule's output
        (``"results/quick/maps/map_{damping}.nc"``)."""
        if role not in PATHS:
            raise ConfigError(f"result role {role!r}: not an entry of the path table; the entries are {sorted(PATHS)}")
        return str(self.results / PATHS[role])


def result_files(folder: str | Path, roles=REPORT_ROLES) -> dict[str, Path]:
    """Role -> path of the result files of one results folder that exist: ``roles`` (default the report's) and
    every full-DOF run in ``full/``: the report's inputs for a run by hand (``--results``)."""
    folder = Path(folder)
    files = {role: folder / filename(role) for role in roles}
    files.update({f"full/{p.stem}": p for p in sorted((folder / "full").glob("*.npz"))})
    return {k: v for k, v in files.items() if v.exists()}


def checked_roles(files: Mapping[str, str | Path], roles=REPORT_ROLES, reader: str = "report inputs") -> dict[str, Path]:
    """``files`` (role -> path), each a role of ``roles`` or ``full/<case>_<model>`` naming a file that exists."""
    unknown = sorted(r for r in files if r not in roles and not r.startswith("full/"))
    if unknown:
        raise ConfigError(f"{reader}: unknown role(s) {unknown}; the roles are {sorted(roles)} "
                          "and full/<case>_<model>")
    missing = sorted(f"{r}={p}" for r, p in files.items() if not Path(p).is_file())
    if missing:
        raise ConfigError(f"{reader}: no such file: {', '.join(missing)}")
    return {r: Path(p) for r, p in files.items()}
