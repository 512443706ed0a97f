"""The library's layers (docs/architecture.md, "Repository layout"): a module imports only from its own layer, the
layers below it, and the io layer, and no modules import each other in a circle (inside a layer, where the
layer order cannot see it). Read from the import statements, so a new upward import or circle fails here."""

import ast
from pathlib import Path

PACKAGE = Path(__file__).resolve().parents[1] / "src" / "drillstring"

LAYERS = [
    ("model", {"errors", "config", "units", "fem", "shape", "symbolic", "_generated_elements", "_generated_geometric",
               "geometric", "_geometric_kernel", "_numba",
               "forces", "unbalance", "damping"}),
    ("analysis", {"modal", "stochastic", "indicators"}),
    ("simulation", {"timedomain", "integrator", "projected_forces", "_kernels", "regimes", "ensembles"}),
    ("studies", {"claims", "claim_quantities", "maps", "identification", "torque_budget", "sensitivity"}),
    ("readings", {"map_analysis", "probability_analysis", "results_io", "frf_analysis", "history_analysis",
                  "mechanisms"}),
    ("results", {"results", "figures"}),
    ("drawing", {"plots"}),
    ("outputs", {"report", "manuscript", "site", "checks", "workflow", "cli", "__init__", "__main__",
                 "duration_study"}),
]
# stamps, atomic writes, code files; the prose's placeholders; the result files' table and their checked reading and
# writing (results/layout.py, results/files.py, results/records.py: modules of the results package addressed by their own name, since
# every layer writes or reads result files): used by every layer
IO = {"provenance", "prose", "results.layout", "results.files", "results.records"}
RANK = {m: i for i, (_, mods) in enumerate(LAYERS) for m in mods}
# packages inside the library (plots/, checks/): each is one module of its layer, whatever its files
SUBPACKAGES = {p.parent.name for p in PACKAGE.glob("*/__init__.py")}


def _type_checking_only(tree: ast.AST) -> set[int]:
    """The ids of the import nodes under ``if TYPE_CHECKING:``: annotations, never imported at run time."""
    guarded = set()
    for node in ast.walk(tree):
        # TYPE_CHECKING as a name or as any module's attribute (typing.TYPE_CHECKING, t.TYPE_CHECKING): the forms
        # provenance.code_files leaves out of a rule's code inputs too, so the two readings of a file agree
        test = node.test if isinstance(node, ast.If) else None
        if (isinstance(test, ast.Name) and test.id == "TYPE_CHECKING") or (
                isinstance(test, ast.Attribute) and test.attr == "TYPE_CHECKING"):
            guarded |= {id(n) for stmt in node.body for n in ast.walk(stmt)}
    return guarded


def _own_name(dotted: str) -> str:
    """The layer-table name of a module: ``results.files`` when the table names the package's module itself,
    else its top-level name (``plots.maps`` -> ``plots``, a package being one module)."""
    return dotted if dotted in RANK or dotted in IO else dotted.split(".")[0]


def _module_of(path: Path, package: Path) -> str:
    return path.stem if path.parent == package else _own_name(f"{path.parent.name}.{path.stem}")


def _imports(path: Path, module: str, run_time_only: bool = False):
    """The package modules ``path`` imports (relative imports, at any depth of the file: inside functions
    too); ``run_time_only`` leaves out the imports under ``if TYPE_CHECKING:``."""
    tree = ast.parse(path.read_text())
    skip = _type_checking_only(tree) if run_time_only else set()
    package = module.split(".")[0] if module.split(".")[0] in SUBPACKAGES else None
    for node in ast.walk(tree):
        if isinstance(node, ast.ImportFrom) and node.level and id(node) not in skip:
            if package and node.level == 1:  # a package's own module: itself, or one the table names (results.files)
                names = [node.module] if node.module else [a.name for a in node.names]
                yield from (_own_name(f"{package}.{n}") for n in names)
                continue
            target = _own_name(node.module or "")
            yield from ([target] if target else [a.name for a in node.names])


def test_every_module_has_a_layer():
    modules = {p.stem for p in PACKAGE.glob("*.py")} | SUBPACKAGES
    assert modules <= set(RANK) | IO, sorted(modules - set(RANK) - IO)


def upward_imports(package: Path = PACKAGE, subpackages=SUBPACKAGES) -> list[str]:
    """Every import of a module of ``package`` from a layer above its own."""
    upward = []
    for path in [*package.glob("*.py"), *(p for sub in sorted(subpackages) for p in package.glob(f"{sub}/*.py"))]:
        module = _module_of(path, package)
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


def import_graph(package: Path = PACKAGE, subpackages=SUBPACKAGES) -> dict[str, set[str]]:
    """Module -> the package modules it imports at run time (a package such as plots/ is one module)."""
    graph: dict[str, set[str]] = {}
    for path in [*package.glob("*.py"), *(p for sub in sorted(subpackages) for p in package.glob(f"{sub}/*.py"))]:
        module = _module_of(path, package)
        graph.setdefault(module, set()).update(t for t in _imports(path, module, run_time_only=True) if t != module)
    return graph


def import_circles(graph: dict[str, set[str]]) -> list[list[str]]:
    """One circle ``[a, b, ..., a]`` through each strongly connected group of modules (Tarjan's search)."""
    index, low, stack, on_stack, groups = {}, {}, [], set(), []

    def visit(v):
        index[v] = low[v] = len(index)
        stack.append(v)
        on_stack.add(v)
        for w in sorted(graph.get(v, ())):
            if w not in index:
                visit(w)
                low[v] = min(low[v], low[w])
            elif w in on_stack:
                low[v] = min(low[v], index[w])
        if low[v] == index[v]:
            group = set()
            while True:
                w = stack.pop()
                on_stack.discard(w)
                group.add(w)
                if w == v:
                    break
            if len(group) > 1 or v in graph.get(v, ()):
                groups.append(group)

    for v in sorted(graph):
        if v not in index:
            visit(v)
    return [_circle_in(graph, g) for g in groups]


def _circle_in(graph: dict[str, set[str]], group: set[str]) -> list[str]:
    """A shortest circle from the group's first module back to itself, inside the group (breadth first)."""
    start = min(group)
    paths = {start: [start]}
    queue = [start]
    while queue:
        v = queue.pop(0)
        for w in sorted(graph.get(v, ()) & group):
            if w == start:
                return paths[v] + [start]
            if w not in paths:
                paths[w] = paths[v] + [w]
                queue.append(w)
    raise AssertionError(f"{sorted(group)} is strongly connected but holds no circle through {start}")


def test_no_modules_import_each_other_in_a_circle():
    circles = import_circles(import_graph())
    assert not circles, [" -> ".join(c) for c in circles]


def test_a_circle_is_found_inside_a_layer_and_an_annotation_import_is_not_one(tmp_path):
    """A package written here with main's former circle (bfc693d): the integrator imports the projected
    forces at the top, they the model at the top, the model the regimes inside a method, and the regimes the
    integrator inside a function. The same circle closed only by an import under ``if TYPE_CHECKING:`` is
    no circle."""
    files = {
        "integrator.py": "from .projected_forces import FullVectorForces\nfrom .timedomain import TimeDomainModel\n",
        "projected_forces.py": "from .timedomain import TimeDomainModel\n",
        "timedomain.py": "class TimeDomainModel:\n    def regime(self, r):\n        from .regimes import identify\n",
        "regimes.py": "from .config import ConfigError\n\ndef run_ensemble():\n    from .integrator import simulate\n",
        "config.py": "",
    }
    for name, text in files.items():
        (tmp_path / name).write_text(text)
    assert import_circles(import_graph(tmp_path, set())) == [
        ["integrator", "timedomain", "regimes", "integrator"]]
    (tmp_path / "regimes.py").write_text("from typing import TYPE_CHECKING\n\nif TYPE_CHECKING:\n"
                                          "    from .integrator import SimulationResult\n")
    assert import_circles(import_graph(tmp_path, set())) == []
    (tmp_path / "config.py").write_text("def f():\n    from . import config\n")  # a module importing itself
    assert import_circles(import_graph(tmp_path, set())) == []


def test_the_io_layer_imports_only_the_model_layer():
    for name in IO:
        for target in _imports(PACKAGE / f"{name.replace('.', '/')}.py", name):
            assert target in IO or RANK.get(target, 0) == 0 or target == "__init__", (name, target)


def test_the_result_files_modules_are_io_and_the_rest_of_their_package_is_not(tmp_path):
    """A package written here: the model layer may read a result file through ``results.files`` (io), not a
    gathered map through ``results.grid_maps`` (the results layer); the results package's own modules import
    each other freely."""
    (tmp_path / "results").mkdir()
    (tmp_path / "results" / "__init__.py").write_text("")
    (tmp_path / "results" / "files.py").write_text("from .layout import PATHS\nfrom ..config import ConfigError\n")
    (tmp_path / "results" / "grid_maps.py").write_text("from .files import read_dataset\nfrom ..map_analysis import f\n")
    (tmp_path / "fem.py").write_text("from .results.files import read_npz\n\ndef g():\n    from .results.grid_maps import DynamicMap\n")
    assert upward_imports(tmp_path, {"results"}) == ["fem.py (model) imports results (results)"]
    # inside the package: grid_maps -> files is an edge to the io module, and files reaching back to a reader
    # closes a circle (and is an import of the results layer by the io layer)
    graph = import_graph(tmp_path, {"results"})
    assert graph["results"] >= {"results.files", "map_analysis"} and graph["results.files"] == {"results.layout", "config"}
    (tmp_path / "results" / "files.py").write_text("from .layout import PATHS\n\ndef f():\n    from .grid_maps import g\n")
    assert import_circles(import_graph(tmp_path, {"results"})) == [["results", "results.files", "results"]]
