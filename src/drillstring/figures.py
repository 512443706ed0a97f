"""The small context every figure notebook shares: what to read, where to write, one style.

A notebook starts with::

    from drillstring import figures
    figures.style()
    ctx = figures.context("fig_5_2_natural_frequencies")

reads each result file through ``ctx.input(role)`` and ends with ``ctx.save(fig, data)``,
which writes the figure's PNG and JSON atomically, both stamped with the parameters' hash,
the profile, the code version and the result files read (:func:`drillstring.provenance.stamp`).
The JSON holds the numbers drawn in the figure, so CI can compare them with a baseline
without looking at pixels.

A *family notebook* draws several figures of the dissertation that differ only in one
member value (a damping law, a drilling case); it starts with::

    ctx = figures.context(family="map", default="fig_5_14_map_rayleigh")

and reads its member from ``ctx.member`` and the member's prose from ``ctx.text``
(:meth:`FigureContext.markdown`).  The families, their members and their prose are listed in
``notebooks/index.yaml`` (fields ``family``, ``member`` and ``text`` of a figure).

The job: the workflow owns every path
-------------------------------------
The workflow passes each notebook its job in one environment variable, ``DRILLSTRING_JOB``,
a JSON object made by the Snakefile (``rules/figures.smk``)::

    {"figure": "fig_5_15_map_adapted", "family": "map",
     "member": {"damping": "adapted", "reference": "rayleigh"}, "text": {...},
     "size": "quick", "profile": "/path/to/checkout/config/profiles/quick.yaml",
     "model": "/path/to/checkout/config/model.yaml",
     "inputs": {"map": "results/quick/maps/map_adapted.nc",
                "reference": "results/quick/maps/map_rayleigh.nc"},
     "outputs": {"png": "figures/quick/fig_5_15_map_adapted.png",
                 "data": "figures/quick/fig_5_15_map_adapted.json"}}

Relative paths are relative to the working directory of the job (the repository; the rule
executes the notebook with ``--run-path .``).  ``profile`` is the profile file of the
workflow's own checkout and ``model`` the model file, both absolute resolved paths, so a model
file outside the repository works too; without ``profile`` the profile is looked up by
``size``.  With a job, ``ctx.input(role)`` returns exactly the declared path and refuses a role
the job does not declare, and :meth:`FigureContext.save` refuses to write a figure that did not
read every declared input: each figure declares exactly the files it reads.

Without ``DRILLSTRING_JOB`` (a notebook opened in Jupyter), the context falls back to the
notebook's documented default member (``default=``, or the figure named by
``DRILLSTRING_FIGURE``, which must belong to the family), the member and prose of that
figure in ``notebooks/index.yaml`` and the default result paths, from these optional
variables:

``DRILLSTRING_PROFILE``
    workflow size, a name (``paper``, the default, or ``quick``) or the path of its profile file;
``DRILLSTRING_MODEL``
    the model file of the run (default ``config/model.yaml``);
``DRILLSTRING_RESULTS``
    folder with the simulation results (default ``<repo>/results/<profile>``);
``DRILLSTRING_FIGURES``
    folder the figures go to (default ``<repo>/figures/<profile>``).
"""

from __future__ import annotations

import csv
import json
import os
import sys
import warnings
from dataclasses import dataclass, field
from functools import cached_property
from pathlib import Path
from typing import Any, Iterable, Mapping, Sequence

from .config import ModelParameters, Profile, load_model, load_profile
from .provenance import ROOT, atomic_path, save_figure, stamp
from .results.files import write_json
from .results import Layout, ResultFiles, check_parameter_hash, filename, resolve, result_stamp, step_of

__all__ = ["SINGLE", "DOUBLE", "TALL", "DPI", "JOB_VARIABLE", "JobError", "FigureContext", "context",
           "read_index", "family_members", "read_job", "style", "label_panels"]


# Figure sizes in inches: one panel, two panels side by side, one tall panel (depth plots).
SINGLE = (6.0, 4.0)
DOUBLE = (11.0, 4.2)
TALL = (5.0, 6.0)
DPI = 150

# Provenance of an input result file copied into the figure's stamp.
_TRACED = ("code_version", "created", "parameter_hash", "profile_hash")
# What a warning about a result made with other parameters or another profile advises.
_RERUN = "the figure may not match the parameters (rerun the workflow step)"



JOB_VARIABLE = "DRILLSTRING_JOB"
INDEX = ROOT / "notebooks" / "index.yaml"
_JOB_KEYS = {"figure", "family", "member", "text", "size", "profile", "model", "inputs", "outputs"}


class JobError(ValueError):
    """A notebook's job (``DRILLSTRING_JOB``) does not fit the notebook, or the notebook not its job."""


@dataclass
class FigureContext:
    """Paths, parameters, profile and member for one figure called ``name``.

    ``declared`` holds the job's ``inputs`` (role -> path) and ``outputs``; both are ``None``
    when the notebook runs without a job (then :meth:`input` and :meth:`output` use their
    defaults under ``results`` and ``figures``).
    """

    name: str
    profile_name: str
    results: Path
    figures: Path
    model_file: str | None = None
    profile_file: str | None = None
    family: str | None = None
    member: dict = field(default_factory=dict)
    text: dict = field(default_factory=dict)
    declared: dict | None = None
    outputs: dict | None = None
    _inputs: dict = field(default_factory=dict, repr=False)
    # what the prose's placeholders may quote (drillstring.prose): the claims judged and the figure's numbers
    _values: dict = field(default_factory=lambda: {"claims": {}, "verdicts": {}}, repr=False)

    @cached_property
    def params(self) -> ModelParameters:
        """The physical model of the run (``model_file``, default ``config/model.yaml``)."""
        return load_model(self.model_file)

    @cached_property
    def profile(self) -> Profile:
        return load_profile(self.profile_file or self.profile_name)

    @property
    def from_job(self) -> bool:
        """True when the workflow passed the job (``DRILLSTRING_JOB``)."""
        return self.declared is not None

    def input(self, role: str, default: str | None = None) -> Path:
        """The result file the figure reads as ``role``, with its provenance recorded and its parameters
        checked (:func:`drillstring.results.check_parameter_hash`): a file made with another model is
        refused, since the figure is stamped with this one.

        With a job: exactly the path the rule declared for ``role`` (``default`` is ignored); a
        role the job does not declare is an error, so a notebook cannot read an undeclared
        file.  Without one: ``<results>/<default>``, ``default`` a path inside the results folder or a role of
        the path table (``map_rayleigh``, :func:`drillstring.results.resolve`).  Says how to make a missing file.
        """
        default = resolve(default) if default is not None else None
        if self.declared is not None:
            if role not in self.declared:
                raise JobError(f"{self.name}: the job declares no input {role!r} (it declares "
                               f"{sorted(self.declared) or 'none'}); declare it in the figure's rule")
            path = Path(self.declared[role])
        elif default is None:
            raise JobError(f"{self.name}: no job and no default path for input {role!r}")
        else:
            path = self.results / default
        return self._record(role, path, default or path.name)

    def modal(self, string):
        """The modes of ``string`` (a :class:`~drillstring.fem.DrillString`), from the workflow's modes file.

        With a job: the declared input ``modes/<mesh>_<W_ob>kN`` (rule ``modes``), checked against the
        string (:func:`drillstring.modal.load_modes`). Without one: ``<results>/modes/<...>.npz`` when it
        exists, else the modes are solved here.
        """
        from .modal import load_modes, modal_analysis, modes_name

        name = modes_name(string.mesh.name, string.wob)
        if self.declared is None and not (self.results / filename(f"modes/{name}")).exists():
            return modal_analysis(string)
        return load_modes(self.input(f"modes/{name}", filename(f"modes/{name}")), string)

    def result(self, filename: str) -> Path:
        """Path of the result file ``filename`` (relative to the results folder), provenance recorded.

        Kept for scripts that run without a job; inside a job use :meth:`input`, which reads the
        paths the workflow declared.  Inside a job, ``filename`` must be one of the declared inputs.
        """
        if self.declared is not None:
            for role, declared in self.declared.items():
                if Path(declared).as_posix() == filename or Path(declared).as_posix().endswith("/" + filename):
                    return self.input(role)
            raise JobError(f"{self.name}: {filename} is not an input of the job; declared: {self.declared}")
        return self._record(filename, self.results / filename, filename)

    def _record(self, role: str, path: Path, filename: str) -> Path:
        if not path.exists():
            step = step_of(filename)  # the workflow step that writes it (drillstring.results.STEPS)
            rel = path.relative_to(ROOT) if path.is_absolute() and path.is_relative_to(ROOT) else path
            raise FileNotFoundError(
                f"{path} does not exist; make it with\n"
                f"  python -m drillstring.workflow {step} --profile {self.profile_name} --out {rel}"
            )
        meta = result_stamp(path)
        self._inputs[role] = {"path": str(path), **{k: meta.get(k) for k in _TRACED}}
        check_parameter_hash(path, self.params, meta, advice=_RERUN, stacklevel=3, refuse=True)
        # A gathered map carries its profile document: its reader compares the one section that made it
        # (drillstring.results.GridMap.load), since the other sections of the profile may change freely.
        if "profile_document" not in meta and meta.get("profile_hash") not in (None, self.profile.hash):
            warnings.warn(f"{path} was made with profile_hash {meta['profile_hash']}, the current one is "
                          f"{self.profile.hash}; {_RERUN}", stacklevel=3)
        return path

    def roles(self, prefix: str, default: str | None = None) -> list[str]:
        """The laws ``d`` whose role ``<prefix><d>`` this figure reads: those its job declares; without a job, the
        laws whose default file exists under the results: ``default.format(d)``, else the file of the role
        ``<prefix><d>`` in the path table (every law when the role is none of the table's)."""
        from .config import ConfigError
        from .damping import MODELS

        if self.declared is not None:
            return [d for d in MODELS if f"{prefix}{d}" in self.declared]

        def exists(d):
            try:
                return (self.results / (default.format(d) if default is not None else filename(f"{prefix}{d}"))).exists()
            except ConfigError:  # not a role of the table
                return True
        return [d for d in MODELS if exists(d)]

    def claims(self, **files) -> dict:
        """Judge and print the registry's claims that name this figure (:func:`drillstring.claims.evaluate`).

        ``files`` maps the claims' result roles (``reduced``, ``linear_model``, ``map_rayleigh``, ...;
        see :class:`drillstring.results.ResultFiles`) to the paths this notebook declared.  Returns
        claim id -> verdict, the same verdicts the report shows.
        """
        from . import claims

        ids = [c for c, d in claims.registry()["claims"].items() if self.name in d["figures"]]
        verdicts = claims.evaluate(ResultFiles(self.params, files), ids=ids, params=self.params)
        claims.print_verdicts(verdicts)
        for claim, verdict in verdicts.items():
            self._values["claims"][claim] = verdict.row()["value"]
            self._values["verdicts"][claim] = verdict.verdict
        return verdicts

    def output(self, role: str, default: str | None = None) -> Path:
        """Where the output ``role`` goes: the job's path, else ``<figures>/<default>``."""
        if self.outputs is not None:
            if role not in self.outputs:
                raise JobError(f"{self.name}: the job declares no output {role!r} (it declares {sorted(self.outputs)})")
            return Path(self.outputs[role])
        return self.figures / (default or role)

    def markdown(self, key: str, heading: int | None = None):
        """The member's prose ``text[key]`` of ``notebooks/index.yaml``, as IPython Markdown.

        ``heading`` makes it a Markdown heading of that level (the title).  Its placeholders
        (:mod:`drillstring.prose`) are filled from what this run computed so far: ``claims.<id>`` and
        ``verdicts.<id>`` of the claims judged by :meth:`claims`, ``figure.<key>`` of the numbers saved
        by :meth:`save`; one that names nothing of these is an error.
        """
        from IPython.display import Markdown

        from .prose import fill

        if key not in self.text:
            raise KeyError(f"{self.name}: notebooks/index.yaml gives no text {key!r} (it gives {sorted(self.text)})")
        text = fill(str(self.text[key]).strip(), self._values, f"notebooks/index.yaml, {self.name}, text {key!r}")
        return Markdown(f"{'#' * heading} {text}" if heading else text)

    def describe(self) -> str:
        """Which figure this run draws, for which member, and from where it reads."""
        member = ", ".join(f"{k}={v}" for k, v in self.member.items())
        head = f"figure {self.name}" + (f" (family {self.family}: {member})" if self.family else "")
        if self.declared is None:
            return f"{head}; no {JOB_VARIABLE}: default paths under {self.results}, profile {self.profile_name}"
        inputs = "".join(f"\n  {role}: {path}" for role, path in self.declared.items()) or " none"
        return f"{head}; the workflow's job, size {self.profile_name}; inputs:{inputs}"

    def stamp(self, **extra) -> dict:
        """Provenance of this figure: code, parameters, profile, member and the result files read."""
        if self.family is not None:
            extra = {"family": self.family, "member": dict(self.member), **extra}
        return stamp(self.params, self.profile, figure=self.name, inputs=dict(self._inputs), **extra)

    def check_inputs_read(self) -> None:
        """With a job: every declared input was read (a declared input nobody reads is a wrong declaration)."""
        if self.declared is not None:
            unread = sorted(set(self.declared) - set(self._inputs))
            if unread:
                raise JobError(f"{self.name}: the job declares inputs {unread} that the notebook did not read; "
                               f"declare exactly the files the figure reads")

    def save(self, fig, data: Mapping[str, Any]) -> None:
        """Write the figure's PNG and JSON (the numbers drawn): ``<figures>/<name>.png`` and ``.json``.

        ``data`` maps names (with units) to numbers or arrays; arrays are stored as lists.
        """
        self.check_inputs_read()
        self._values["figure"] = data
        meta = self.stamp()
        png = save_figure(fig, self.output("png", f"{self.name}.png"), metadata=meta, dpi=DPI)
        js = write_json(self.output("data", f"{self.name}.json"), data, meta)
        print(f"wrote {png}\nwrote {js}")

    def save_table(self, name: str, header: Sequence[str], rows: Iterable[Sequence[Any]]) -> None:
        """Write ``<figures>/<name>.csv`` atomically (header line, then one line per row)."""
        path = self.output(name, f"{name}.csv")
        with atomic_path(path) as tmp:
            with tmp.open("w", newline="") as fh:
                writer = csv.writer(fh)
                writer.writerow(header)
                writer.writerows(rows)
        print(f"wrote {path}")


def read_index(path: Path | None = None) -> dict[str, dict]:
    """The figure entries of ``notebooks/index.yaml`` (number, chapter, caption; family, member, text)."""
    import yaml

    index = yaml.safe_load(Path(path or INDEX).read_text())
    index.pop("readme", None)
    return index


def family_members(family: str, index: Mapping[str, dict] | None = None) -> dict[str, dict]:
    """The figures of ``family`` in ``notebooks/index.yaml``, in the order of the index."""
    index = read_index() if index is None else index
    return {name: entry for name, entry in index.items() if entry.get("family") == family}


def read_job(value: str) -> dict:
    """Parse and check a ``DRILLSTRING_JOB`` value."""
    try:
        job = json.loads(value)
    except json.JSONDecodeError as e:
        raise JobError(f"{JOB_VARIABLE} is not JSON: {e}") from None
    if not isinstance(job, dict) or "figure" not in job:
        raise JobError(f"{JOB_VARIABLE} must be a JSON object with at least a 'figure'")
    unknown = set(job) - _JOB_KEYS
    if unknown:
        raise JobError(f"{JOB_VARIABLE}: unknown keys {sorted(unknown)} (known: {sorted(_JOB_KEYS)})")
    return job


def context(name: str | None = None, *, family: str | None = None, default: str | None = None) -> FigureContext:
    """The figure context of a notebook: a single-figure notebook ``name``, or a ``family`` notebook.

    A family notebook gives its ``default`` member figure, which it draws when it runs without
    a job (``DRILLSTRING_FIGURE`` picks another figure of the family).  See the module docstring
    for the job.
    """
    if (name is None) == (family is None):
        raise TypeError("give a figure name or a family (with its default figure)")
    if family is not None and default is None:
        raise TypeError(f"family {family!r}: give the default figure drawn without a job")
    raw = os.environ.get(JOB_VARIABLE)
    if raw:
        job = read_job(raw)
        figure = job["figure"]
        if name is not None and figure != name:
            raise JobError(f"{JOB_VARIABLE} is for figure {figure!r}, but this notebook draws {name!r}")
        if job.get("family") != family:
            raise JobError(f"{JOB_VARIABLE} is for family {job.get('family')!r}, but this notebook is "
                           f"{'family ' + repr(family) if family else 'the single figure ' + repr(name)}")
        size = str(job.get("size", "paper"))
        outputs = dict(job.get("outputs", {}))
        run = Layout(size, ROOT)
        figures_dir = Path(outputs["png"]).parent if "png" in outputs else run.figures
        ctx = FigureContext(name=figure, profile_name=size, results=run.results,
                            figures=figures_dir, model_file=job.get("model") or None,
                            profile_file=job.get("profile") or None, family=family,
                            member=dict(job.get("member", {})), text=dict(job.get("text", {})),
                            declared={k: str(v) for k, v in job.get("inputs", {}).items()}, outputs=outputs)
    else:
        given = os.environ.get("DRILLSTRING_PROFILE", "paper")
        profile_file = given if Path(given).suffix in (".yaml", ".yml") else None
        profile = Path(given).stem if profile_file else given
        figure, member, text = name, {}, {}
        if family is not None:
            members = family_members(family)
            figure = os.environ.get("DRILLSTRING_FIGURE") or default
            if figure not in members:
                raise JobError(f"{figure!r} is not a figure of family {family!r} in notebooks/index.yaml "
                               f"(its figures: {sorted(members)})")
            member, text = dict(members[figure].get("member", {})), dict(members[figure].get("text", {}))
        ctx = FigureContext(name=figure, profile_name=profile,
                            results=Path(os.environ.get("DRILLSTRING_RESULTS", Layout(profile, ROOT).results)),
                            figures=Path(os.environ.get("DRILLSTRING_FIGURES", Layout(profile, ROOT).figures)),
                            model_file=os.environ.get("DRILLSTRING_MODEL") or None, profile_file=profile_file,
                            family=family, member=member, text=text)
    ctx.profile  # fail early on an unknown profile name, before any computing
    return ctx


def _interactive() -> bool:
    """True inside Jupyter/IPython kernels or when a display is available."""
    if "ipykernel" in sys.modules:
        return True
    return bool(os.environ.get("DISPLAY") or os.environ.get("WAYLAND_DISPLAY")) or sys.platform in ("darwin", "win32")


def style() -> None:
    """One clean style for every figure: sizes, fonts, grid, 150 dpi; Agg when there is no display."""
    import matplotlib

    if not _interactive() and "MPLBACKEND" not in os.environ:
        matplotlib.use("Agg")
    matplotlib.rcParams.update({
        "figure.figsize": SINGLE,
        "figure.dpi": 100,
        "savefig.dpi": DPI,
        "savefig.bbox": "standard",  # fixed pixel size, figsize x dpi; layout by tight_layout
        "font.size": 10,
        "axes.titlesize": 10,
        "axes.labelsize": 10,
        "legend.fontsize": 9,
        "legend.frameon": False,
        "xtick.labelsize": 9,
        "ytick.labelsize": 9,
        "axes.grid": True,
        "grid.alpha": 0.3,
        "grid.linewidth": 0.6,
        "axes.spines.top": False,
        "axes.spines.right": False,
        "lines.linewidth": 1.5,
        "lines.markersize": 4,
        "axes.prop_cycle": matplotlib.cycler(color=["#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e",
                                                     "#8c564b", "#17becf"]),
    })


def label_panels(axes, letters: str = "abcdefgh") -> None:
    """Write (a), (b), ... in the top-left corner of each panel, as in the dissertation's subfigures."""
    for ax, letter in zip(list(axes), letters):
        ax.text(-0.02, 1.04, f"({letter})", transform=ax.transAxes, ha="right", va="bottom",
                fontsize=11, fontweight="bold")
