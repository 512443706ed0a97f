# Helpers of the workflow, included first by the Snakefile (this file defines no jobs; Snakemake's
# lint wants functions and rules in separate files).  _stop and _rel serve the Snakefile's
# configuration, which comes after the include; the others read the Snakefile's globals (ROOT, RUN,
# FIG, SIZE, NOTEBOOK_MODEL, NOTEBOOK_PROFILE, NOTEBOOK_INDEX, MAP_GRID, P_GRID) when called.

import json
import shlex
import sys
from functools import lru_cache
from pathlib import Path

from drillstring.modal import modes_name
from drillstring.provenance import code_files


def _stop(message):
    """A configuration error of the run: one line on stderr, exit status 2, nothing scheduled."""
    print(f"snakemake: error: {message}", file=sys.stderr)
    sys.exit(2)


def _rel(path):
    """``path`` relative to the repository when it lies inside it, else absolute."""
    path = Path(path).resolve()
    return str(path.relative_to(ROOT)) if path.is_relative_to(ROOT) else str(path)


def code(*modules):
    """Library files of a simulation step: the dispatcher drillstring.workflow and the step's modules."""
    return code_files("drillstring.workflow", *modules, toplevel_only=("drillstring.workflow",))


def in_this_size(entry):
    """A family figure of a damping law is drawn when the size's grid runs that law (and its reference)."""
    laws = {"map": MAP_GRID.damping, "probability_map": P_GRID.damping}.get(entry["family"])
    member = entry["member"]
    return laws is None or all(member[k] in laws for k in ("damping", "reference") if member.get(k))


def notebook_of(fig):
    """The notebook that draws ``fig``: its family notebook, else notebooks/<fig>.py."""
    family = NOTEBOOK_INDEX.get(fig, {}).get("family")
    return f"notebooks/{family}.py" if family else f"notebooks/{fig}.py"


@lru_cache(maxsize=None)
def notebook_code_files(notebook):
    """Library files the notebook imports (code_files follows them): restyling one family reruns its figures."""
    return code_files(scripts=[notebook])


def notebook_job(figure, inputs, outputs):
    """The job of one notebook run, shell-quoted JSON: figure, member and prose, size, profile, model, inputs, outputs."""
    entry = NOTEBOOK_INDEX.get(figure, {})
    job = {"figure": figure, "size": SIZE, "profile": NOTEBOOK_PROFILE, "model": NOTEBOOK_MODEL,
           "inputs": dict(inputs), "outputs": dict(outputs)}
    if entry.get("family"):
        job.update(family=entry["family"], member=entry["member"], text=entry.get("text", {}))
    return shlex.quote(json.dumps(job, ensure_ascii=False, sort_keys=True))


def figure_caption(wildcards):
    """Caption of the report entry (report/figure.rst): number, caption, notebook and member."""
    entry = NOTEBOOK_INDEX[wildcards.fig]
    member = ", ".join(f"{k} = {v}" for k, v in entry.get("member", {}).items())
    where = f"notebook ``{notebook_of(wildcards.fig)}``" + (f", member {member}" if member else "")
    return f"**{entry['number']}** {entry['caption']} ({where})"


def results_of(*roles):
    """Role -> result file of this size (drillstring.results.PATHS) for each of ``roles``, in order."""
    return {role: RUN.path(role) for role in roles}


def modes_files(mesh, wobs_kN):
    """The modes files (rule modes) of ``mesh`` at each weight on bit (kN), each once, in order."""
    return [RUN.path(f"modes/{modes_name(mesh, w * 1e3)}") for w in dict.fromkeys(float(w) for w in wobs_kN)]


def modes_roles(files):
    """A figure's modes inputs by role ``modes/<mesh>_<W>kN`` (drillstring.figures.FigureContext.modal)."""
    return {f"modes/{Path(f).stem}": f for f in files}
