"""The small context every figure notebook shares: where to read, where to write, one style.

A notebook starts with::

    from drillstring import figures
    figures.style()
    ctx = figures.context("fig_5_2_natural_frequencies")

and ends with ``ctx.save(fig, data)``, which writes ``<figures>/<name>.png`` and
``<figures>/<name>.json`` atomically, both stamped with the parameters' hash, the
profile and the code version (:func:`drillstring.provenance.stamp`).  The JSON holds
the numbers drawn in the figure, so CI can compare them with a baseline without
looking at pixels.

Environment variables (all optional):

``DRILLSTRING_PROFILE``
    workflow size, a name (``paper``, the default, or ``quick``) or the path of its profile file
    (the workflow passes the file of its own checkout);
``DRILLSTRING_MODEL``
    the model file of the run (default ``config/model.yaml``); the workflow sets it on the
    notebook's command line to its ``--config model=...``;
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
from .provenance import atomic_path, read_npz, save_figure, stamp, write_json

__all__ = ["REPOSITORY", "SINGLE", "DOUBLE", "TALL", "DPI", "FigureContext", "context", "style", "label_panels"]

REPOSITORY = Path(__file__).resolve().parents[2]

# Figure sizes in inches: one panel, two panels side by side, one tall panel (depth plots).
SINGLE = (6.0, 4.0)
DOUBLE = (11.0, 4.2)
TALL = (5.0, 6.0)
DPI = 150

# Provenance of an input result file copied into the figure's stamp.
_TRACED = ("code_version", "created", "parameter_hash", "profile_hash")

# Which workflow step writes each result file, for the error message of FigureContext.result.
_PRODUCERS = {
    "modal_convergence.npz": "modal_convergence",
    "linear_model.json": "linear_model",
    "time_histories_reduced.npz": "time_histories_reduced",
    "dispersion.npz": "dispersion",
    "frf_bands.npz": "frf_bands",
}


@dataclass
class FigureContext:
    """Paths, parameters and profile for one figure called ``name``."""

    name: str
    profile_name: str
    results: Path
    figures: Path
    model_file: str | None = None
    profile_file: str | None = None
    _inputs: dict = field(default_factory=dict, repr=False)

    @cached_property
    def params(self) -> ModelParameters:
        """The physical model of the run (``model_file``, default ``config/model.yaml``)."""
        return load_model(self.model_file)

    @cached_property
    def profile(self) -> Profile:
        return load_profile(self.profile_file or self.profile_name)

    def result(self, filename: str) -> Path:
        """Path of a result file of this profile; says how to make it when it is missing."""
        path = self.results / filename
        if not path.exists():
            step = _PRODUCERS.get(filename, Path(filename).stem)
            rel = path.relative_to(REPOSITORY) if path.is_relative_to(REPOSITORY) else path
            raise FileNotFoundError(
                f"{path} does not exist; make it with\n"
                f"  python -m drillstring.workflow {step} --profile {self.profile_name} --out {rel}"
            )
        meta = _result_metadata(path)
        self._inputs[filename] = {"path": str(path), **{k: meta.get(k) for k in _TRACED}}
        for key, current in (("parameter_hash", self.params.hash), ("profile_hash", self.profile.hash)):
            if meta.get(key) not in (None, current):
                warnings.warn(f"{path} was made with {key} {meta[key]}, the current one is {current}; "
                              f"the figure may not match the parameters (rerun the workflow step)", stacklevel=2)
        return path

    def stamp(self, **extra) -> dict:
        """Provenance of this figure: code, parameters, profile and the result files read."""
        return stamp(self.params, self.profile, figure=self.name, inputs=dict(self._inputs), **extra)

    def save(self, fig, data: Mapping[str, Any]) -> None:
        """Write ``<figures>/<name>.png`` and ``<figures>/<name>.json`` (the numbers drawn).

        ``data`` maps names (with units) to numbers or arrays; arrays are stored as lists.
        """
        meta = self.stamp()
        png = save_figure(fig, self.figures / f"{self.name}.png", metadata=meta, dpi=DPI)
        js = write_json(self.figures / f"{self.name}.json", data, meta)
        print(f"wrote {png}\nwrote {js}")

    def save_table(self, name: str, header: Sequence[str], rows: Iterable[Sequence[Any]]) -> None:
        """Write ``<figures>/<name>.csv`` atomically (header line, then one line per row)."""
        path = self.figures / f"{name}.csv"
        with atomic_path(path) as tmp:
            with tmp.open("w", newline="") as fh:
                writer = csv.writer(fh)
                writer.writerow(header)
                writer.writerows(rows)
        print(f"wrote {path}")


def _result_metadata(path: Path) -> dict:
    """The provenance stamp stored in a result file (``.json`` or ``.npz``), or {} if it has none."""
    if path.suffix == ".json":
        return dict(json.loads(path.read_text()).get("metadata", {}))
    if path.suffix == ".npz":
        return read_npz(path)[1]
    return {}


def context(name: str) -> FigureContext:
    """The figure context for the notebook ``name`` (its file stem)."""
    given = os.environ.get("DRILLSTRING_PROFILE", "paper")
    profile_file = given if Path(given).suffix in (".yaml", ".yml") else None
    profile = Path(given).stem if profile_file else given
    results = Path(os.environ.get("DRILLSTRING_RESULTS", REPOSITORY / "results" / profile))
    figures = Path(os.environ.get("DRILLSTRING_FIGURES", REPOSITORY / "figures" / profile))
    ctx = FigureContext(name=name, profile_name=profile, results=results, figures=figures,
                        model_file=os.environ.get("DRILLSTRING_MODEL") or None, profile_file=profile_file)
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
