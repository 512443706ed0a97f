"""The library's layers (docs/architecture.md, "Repository layout"): a module imports only from its own layer, the
layers below it, and the io layer. Read from the import statements, so a new upward import fails here."""

import ast
from pathlib import Path

PACKAGE = Path(__file__).resolve().parents[1] / "src" / "drillstring"

LAYERS = [
    ("model", {"config", "units", "fem", "shape", "symbolic", "_generated_elements", "_generated_geometric",
               "geometric", "_geometric_kernel", "_numba",
               "forces", "unbalance"}),
    ("analysis", {"modal", "damping", "stochastic", "indicators"}),
    ("simulation", {"timedomain", "integrator", "projected_forces", "_kernels", "regimes"}),
    ("studies", {"claims", "claim_quantities", "maps", "identification", "torque_budget", "sensitivity"}),
    ("results", {"map_analysis", "probability_analysis", "results_io", "frf_analysis", "history_analysis",
                 "figures"}),
    ("drawing", {"plots"}),
    ("outputs", {"report", "manuscript", "site", "checks", "workflow", "cli", "__init__", "__main__"}),
]
IO = {"provenance", "prose"}  # stamps, atomic writes, code files; the prose's placeholders: used by every layer
RANK = {m: i for i, (_, mods) in enumerate(LAYERS) for m in mods}
# packages inside the library (plots/, checks/): each is one module of its layer, whatever its files
SUBPACKAGES = {p.parent.name for p in PACKAGE.glob("*/__init__.py")}


def _imports(path: Path, module: str):
    """The package modules ``path`` imports (relative imports, at any depth of the file)."""
    for node in ast.walk(ast.parse(path.read_text())):
        if isinstance(node, ast.ImportFrom) and node.level:
            if module in SUBPACKAGES and node.level == 1:
                continue  # a package (plots/, checks/) importing its own modules
            target = (node.module or "").split(".")[0]
            yield from ([target] if target else [a.name for a in node.names])


def test_every_module_has_a_layer():
    modules = {p.stem for p in PACKAGE.glob("*.py")} | SUBPACKAGES
    assert modules <= set(RANK) | IO, sorted(modules - set(RANK) - IO)


def upward_imports(package: Path = PACKAGE, subpackages=SUBPACKAGES) -> list[str]:
    """Every import of a module of ``package`` from a layer above its own."""
    upward = []
    for path in [*package.glob("*.py"), *(p for sub in sorted(subpackages) for p in package.glob(f"{sub}/*.py"))]:
        module = path.parent.name if path.parent != package else path.stem
        for target in _imports(path, module):
            if target in IO or target not in RANK or module in IO:
                continue
            if RANK[target] > RANK[module]:
                upward.append(f"{path.relative_to(package)} ({LAYERS[RANK[module]][0]}) imports {target} "
                              f"({LAYERS[RANK[target]][0]})")
    return upward


def test_no_module_imports_from_a_layer_above_it():
    upward = upward_imports()
    assert not upward, upward


def test_an_upward_import_is_flagged(tmp_path):
    """A package written here: the model layer importing the report (at the top and inside a function) and
    the drawing package reaching the site are flagged; imports downward, of the io layer and of a
    package's own files are not."""
    (tmp_path / "plots").mkdir()
    (tmp_path / "fem.py").write_text("from .report import build\n\ndef f():\n    from . import report\n")
    (tmp_path / "modal.py").write_text("from .fem import f\nfrom .provenance import stamp\nfrom . import config\n")
    (tmp_path / "plots" / "__init__.py").write_text("from .axes import draw\n")
    (tmp_path / "plots" / "axes.py").write_text("from ..site import build\nfrom ..damping import damping_model\n")
    assert sorted(upward_imports(tmp_path, {"plots"})) == [
        "fem.py (model) imports report (outputs)", "fem.py (model) imports report (outputs)",
        "plots/axes.py (drawing) imports site (outputs)"]


def test_the_io_layer_imports_only_the_model_layer():
    for name in IO:
        for target in _imports(PACKAGE / f"{name}.py", name):
            assert target in IO or RANK.get(target, 0) == 0 or target == "__init__", (name, target)
