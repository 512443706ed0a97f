"""Parameter files: loading, schema validation and the typed parameter objects.

The physical model lives in ``config/model.yaml`` and the workflow sizes in
``config/profiles/<name>.yaml``.  Every leaf is a quantity ``{value, unit, source}``;
the loaders validate the files against the JSON schemas in ``config/schema/`` and
then check what a schema cannot express (inner diameter below outer diameter,
stabilizers inside the string).  Every problem is reported with the key, the value
and what is allowed, e.g.::

    config/model.yaml: sections[1].length.value = -5.0: must be > 0

A quantity given in another unit than the schema declares is converted first, and a value outside
its plausible range is warned about (:mod:`drillstring.units`).
"""

from __future__ import annotations

import argparse
import copy
import hashlib
import importlib.resources
import json
import math
import warnings
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Mapping

import jsonschema
import yaml

from .errors import ConfigError
from .units import ImplausibleValueWarning, convert_units, implausible_values, one_line_warning
from .units import key_path as _path  # the key path every message names

__all__ = [
    "ConfigError",
    "ImplausibleValueWarning",
    "OneLineParser",
    "Section",
    "ModelParameters",
    "Profile",
    "config_dir",
    "load_model",
    "model_files",
    "load_profile",
    "one_line_warning",
    "parameter_hash",
]


class OneLineParser(argparse.ArgumentParser):
    """argparse that reports a bad option in one line (no usage block), exit status 2."""

    def error(self, message):
        self.exit(2, f"{self.prog}: error: {message}\n")


def config_dir() -> Path:
    """The default parameter files: ``model.yaml``, ``profiles/``, ``schema/``, ``identification.yaml``.

    They are the ``config/`` folder of the checkout whose ``src/drillstring`` this code is, when it
    runs from a source tree (so code and parameters always come from one checkout, the one the
    Snakefile lives in), and otherwise the copy shipped as the package data ``drillstring.defaults``
    (pyproject.toml), for a regular install.  Nothing else (no environment variable) chooses them:
    another model is always passed explicitly (``load_model(path)``, ``--config``,
    ``snakemake --config model=...``).
    """
    here = Path(__file__).resolve().parent
    checkout = here.parents[1]
    if here == checkout / "src" / "drillstring" and (checkout / "config" / "schema" / "model.schema.json").is_file():
        return checkout / "config"
    return Path(str(importlib.resources.files("drillstring.defaults")))


def load_cases(path: str | Path | None = None) -> dict[str, tuple[float, float]]:
    """The drilling conditions of Secs. 5.2-5.3 and App. D: case id -> (W_ob kN, top speed rpm).

    Read from the ``cases`` block of the claims registry (default ``config/claims.yaml``), the one
    place the text's conditions are written; the simulations need only this block, not the claims.
    """
    path = Path(path) if path is not None else config_dir() / "claims.yaml"
    doc, _ = _read(path)
    try:
        return {str(k): (float(v["wob"]), float(v["rpm"])) for k, v in doc["cases"].items()}
    except (KeyError, TypeError, ValueError, AttributeError) as exc:
        raise ConfigError(f"{path}: cannot read the drilling cases (cases: {{id: {{wob, rpm}}}}): "
                          f"{str(exc).splitlines()[0] if str(exc) else type(exc).__name__}") from None


def load_case_groups(path: str | Path | None = None) -> dict[str, list[str]]:
    """Which cases each computation of the workflow runs: group -> case ids, from the ``case_groups``
    block of the claims registry (default ``config/claims.yaml``), each id one of its ``cases``."""
    path = Path(path) if path is not None else config_dir() / "claims.yaml"
    doc, _ = _read(path)
    groups = doc.get("case_groups") if isinstance(doc, dict) else None
    if not isinstance(groups, dict) or not all(isinstance(v, list) for v in groups.values()):
        raise ConfigError(f"{path}: needs a mapping 'case_groups' (group -> list of case ids)")
    known = load_cases(path)
    for group, ids in groups.items():
        unknown = [c for c in ids if c not in known]
        if unknown:
            raise ConfigError(f"{path}: case_groups.{group}: cases {unknown} unknown; the cases are {list(known)}")
    return {str(g): [str(c) for c in ids] for g, ids in groups.items()}


def _problems(lines: list[str]) -> ConfigError:
    """One line per problem: a single problem is the whole message, several follow a count."""
    if len(lines) == 1:
        return ConfigError(lines[0])
    return ConfigError(f"{len(lines)} invalid parameters:\n  " + "\n  ".join(lines))


def _non_finite(node, where=()) -> list[tuple[tuple, float]]:
    """Every NaN or infinite number in a document, with its key path (JSON Schema lets them through)."""
    if isinstance(node, bool):
        return []
    if isinstance(node, float):
        return [] if math.isfinite(node) else [(where, node)]
    if isinstance(node, Mapping):
        return [hit for k, v in node.items() for hit in _non_finite(v, where + (k,))]
    if isinstance(node, (list, tuple)):
        return [hit for i, v in enumerate(node) for hit in _non_finite(v, where + (i,))]
    return []


def _refuse_non_finite(document, origin: str, note: str = "") -> None:
    """Refuse every NaN or infinite number of the document, one line each (``note`` says at which stage)."""
    bad = _non_finite(document)
    if bad:
        raise _problems([f"{origin}: {_path(where)} = {value!r}: must be a finite number{note}"
                         for where, value in bad])


def _describe(error: jsonschema.ValidationError) -> str:
    """Turn a jsonschema error into 'what is allowed', in words."""
    why = error.schema.get("x-why") if isinstance(error.schema, Mapping) else None
    text = _describe_rule(error)
    return f"{text} ({why})" if why else text


def _describe_rule(error: jsonschema.ValidationError) -> str:
    v = error.validator
    if v == "exclusiveMinimum":
        return f"must be > {error.validator_value}"
    if v == "minimum":
        return f"must be >= {error.validator_value}"
    if v == "exclusiveMaximum":
        return f"must be < {error.validator_value}"
    if v == "maximum":
        return f"must be <= {error.validator_value}"
    if v == "additionalProperties":
        allowed = sorted(error.schema.get("properties", {}))
        extra = sorted(set(error.instance) - set(allowed))
        return f"unknown key(s) {extra}; allowed keys are {allowed}"
    if v == "required":
        return error.message.replace("is a required property", "is missing (required)")
    if v == "type":
        hint = ""
        if isinstance(error.instance, str) and "number" in str(error.validator_value):
            try:
                float(error.instance)
                hint = (f" (YAML reads {error.instance} as text: write the mantissa with a point and the exponent "
                        f"with a sign, e.g. 210.0e+9)")
            except ValueError:
                pass
        return f"must be of type {error.validator_value}{hint}"
    if v == "pattern":
        return f"must match the pattern {error.validator_value!r}"
    if v == "minItems":
        return f"must have at least {error.validator_value} item(s)"
    return error.message


def _declared_enum(name: str) -> list[str]:
    """The values of a schema's ``"x-enum": name``: a list the library declares once, not the schema."""
    if name == "damping_laws":  # the lateral damping laws' names
        from .damping import LAWS

        return [law.name for law in LAWS]
    raise AssertionError(f"x-enum = {name!r}: no such declared list")


def _resolve_enums(node) -> None:
    """Give every schema node with ``"x-enum"`` its ``"enum"`` (in place)."""
    if isinstance(node, dict):
        if "x-enum" in node:
            node["enum"] = _declared_enum(node["x-enum"])
        for value in node.values():
            _resolve_enums(value)
    elif isinstance(node, list):
        for value in node:
            _resolve_enums(value)


def _validate(document: Any, schema_name: str, origin: str) -> list[str]:
    """Convert the units, validate; the lines of the values outside their plausible range (also warned)."""
    if not isinstance(document, Mapping):
        raise ConfigError(f"{origin}: must be a mapping of parameters (YAML keys), got {type(document).__name__} "
                          f"{str(document)[:60]!r}")
    _refuse_non_finite(document, origin)
    schema = json.loads((config_dir() / "schema" / schema_name).read_text())
    _resolve_enums(schema)
    problems = convert_units(document, schema, origin)
    if problems:
        raise _problems(problems)
    _refuse_non_finite(document, origin, " (after converting its unit to the declared one)")  # 1e300 GPa overflows
    validator = jsonschema.Draft202012Validator(schema)
    errors = sorted(validator.iter_errors(document), key=lambda e: list(e.absolute_path))
    if errors:
        lines = []
        for e in errors:
            where = _path(e.absolute_path)
            if e.validator in ("additionalProperties", "required"):
                lines.append(f"{origin}: {where}: {_describe(e)}")
            else:
                lines.append(f"{origin}: {where} = {e.instance!r}: {_describe(e)}")
        raise _problems(lines)
    lines = implausible_values(document, schema, origin)
    for line in lines:
        warnings.warn(line, ImplausibleValueWarning, stacklevel=3)
    return lines


class _StrictLoader(yaml.SafeLoader):
    """PyYAML's safe loader, refusing a key given twice in one mapping (PyYAML keeps the last one silently)."""


def _mapping_without_duplicates(loader: _StrictLoader, node, deep: bool = False):
    first = {}
    for key_node, _ in node.value:
        key = loader.construct_object(key_node, deep=True)
        try:
            seen = first.get(key)
        except TypeError:  # an unhashable key: PyYAML's own constructor reports it
            break
        if seen is not None:
            raise yaml.constructor.ConstructorError(
                None, None, f"key {key!r} is given twice (first at line {seen}); give each key once",
                key_node.start_mark)
        first[key] = key_node.start_mark.line + 1
    return loader.construct_mapping(node, deep=deep)


_StrictLoader.add_constructor(yaml.resolver.BaseResolver.DEFAULT_MAPPING_TAG, _mapping_without_duplicates)


def load_yaml(text: str):
    """Parse YAML as ``yaml.safe_load`` does, but refuse a key given twice in a mapping
    (``yaml.constructor.ConstructorError``, a ``yaml.YAMLError`` with the line of the second key)."""
    return yaml.load(text, Loader=_StrictLoader)  # noqa: S506 - a SafeLoader subclass


def _read(source: str | Path | Mapping) -> tuple[dict, str]:
    if isinstance(source, Mapping):
        return copy.deepcopy(dict(source)), "<mapping>"
    if not str(source).strip():
        raise ConfigError("parameter file '': empty; give the path of a YAML file")
    path = Path(source)
    if not path.exists():
        raise ConfigError(f"parameter file {path} does not exist")
    if not path.is_file():
        raise ConfigError(f"parameter file {path}: is not a file (a YAML file is expected)")
    try:
        text = path.read_text(encoding="utf-8")
        data = load_yaml(text)
    except UnicodeDecodeError:
        raise ConfigError(f"parameter file {path}: is not text (a UTF-8 YAML file is expected)") from None
    except yaml.YAMLError as exc:
        mark = getattr(exc, "problem_mark", None)
        at = f" at line {mark.line + 1}, column {mark.column + 1}" if mark is not None else ""
        problem = getattr(exc, "problem", None) or str(exc).splitlines()[0]
        raise ConfigError(f"parameter file {path}: invalid YAML{at}: {problem}") from None
    return data, str(path)


def _value(node: Mapping) -> Any:
    return node["value"]


def _values(node, number=None):
    """The document with every quantity ``{value, unit, source}`` replaced by its value; ``number``, when
    given, maps every number (not a bool), e.g. ``float`` for the hash's canonical form."""
    if isinstance(node, Mapping):
        if set(node) >= {"value", "unit", "source"}:
            return _values(node["value"], number)
        return {k: _values(v, number) for k, v in node.items()}
    if isinstance(node, list):
        return [_values(v, number) for v in node]
    if number is not None and isinstance(node, (int, float)) and not isinstance(node, bool):
        return number(node)
    return node


def parameter_hash(document: Mapping) -> str:
    """Short SHA-256 of the canonical JSON of a parameter document: the values only, in the declared units
    (the loader has converted them), every number as a float, so ``100`` and ``100.0`` kN are one value."""
    canonical = json.dumps(_values(document, number=float), sort_keys=True, separators=(",", ":"))
    return hashlib.sha256(canonical.encode()).hexdigest()[:16]


@dataclass(frozen=True)
class Section:
    """One pipe or BHA section (Table 5.1).  Lengths and diameters in m."""

    name: str
    length: float
    outer_diameter: float
    inner_diameter: float
    elements: int
    eccentricity_ratio: float
    eccentricity_phase: float

    @property
    def area(self) -> float:
        """Cross-section area A (m^2)."""
        import math

        return math.pi / 4.0 * (self.outer_diameter**2 - self.inner_diameter**2)

    @property
    def second_moment(self) -> float:
        """Area moment I_xx = int y^2 dA (m^4) of the tube (Eq. 3.12)."""
        import math

        return math.pi / 64.0 * (self.outer_diameter**4 - self.inner_diameter**4)

    @property
    def polar_moment(self) -> float:
        """Polar moment I_p = 2 I_xx (m^4)."""
        return 2.0 * self.second_moment

    @property
    def eccentricity(self) -> float:
        """Mass eccentricity e = ratio * D_o (m)."""
        return self.eccentricity_ratio * self.outer_diameter


@dataclass(frozen=True)
class ModelParameters:
    """All physical parameters of ``config/model.yaml`` as plain SI numbers."""

    youngs_modulus: float
    poisson_ratio: float
    density: float
    gravity: float
    sections: tuple[Section, ...]
    borehole_diameter: float
    stabilizer_positions: tuple[float, ...]
    stabilizer_stiffness: float
    contact_stiffness: float
    friction_coefficient: float
    friction_regularisation: float
    bit_rock: dict
    damping: dict
    analysis: dict
    contact_lever_arm: str  # 'mass_centre' (b = R_0 - e, Eq. 3.61) or 'geometric_centre' (b = R_0)
    document: dict = field(repr=False, compare=False)
    origin: str = field(default="<mapping>", compare=False)
    #: one line per value outside the plausible range its schema leaf states (``x-plausible``; a warning)
    implausible: tuple[str, ...] = field(default=(), compare=False)

    @property
    def shear_modulus(self) -> float:
        """G = E / (2 (1 + nu)) (docs/model_notes.md row 9)."""
        return self.youngs_modulus / (2.0 * (1.0 + self.poisson_ratio))

    @property
    def total_length(self) -> float:
        return float(sum(s.length for s in self.sections))

    @property
    def total_weight(self) -> float:
        """Weight of the whole string in air (N)."""
        return float(sum(self.density * s.area * s.length for s in self.sections)) * self.gravity

    @property
    def hash(self) -> str:
        return parameter_hash(self.document)

    def replace_value(self, dotted_key: str, value) -> "ModelParameters":
        """A copy with one quantity changed, e.g. ``replace_value('stabilizers.stiffness', 0)``.

        The copy is validated exactly like a file.
        """
        doc = copy.deepcopy(self.document)
        node = doc
        parts = dotted_key.split(".")
        for depth, p in enumerate(parts):
            try:
                node = node[int(p)] if isinstance(node, list) else node[p]
            except (KeyError, IndexError, ValueError, TypeError):
                where = ".".join(parts[:depth]) or "the model file"
                have = (f"keys {sorted(node)}" if isinstance(node, dict) else
                        f"indices 0..{len(node) - 1}" if isinstance(node, list) else "no entries")
                raise ConfigError(f"{dotted_key} = {value!r}: no entry {p!r} in {where} (it has {have})") from None
        if not (isinstance(node, dict) and "value" in node):
            raise ConfigError(f"{dotted_key} = {value!r}: not a quantity ({{value, unit, source}}) of the model file")
        node["value"] = value
        return load_model(doc)


def _extend(doc: Mapping, folder: Path, origin: str) -> dict:
    """A variant file: ``extends: <model file>`` plus ``overrides: {dotted.key: {value, unit, source}}``.

    The result is the base document with each named quantity replaced, validated like any model file,
    so a variant states only what it changes.
    """
    unknown = sorted(set(doc) - {"extends", "overrides"})
    if unknown:
        raise ConfigError(f"{origin}: a variant file has only 'extends' and 'overrides' (got {unknown})")
    if doc.get("extends") is None or not str(doc["extends"]).strip():
        raise ConfigError(f"{origin}: extends is empty; name the model file this variant changes, "
                          f"e.g. extends: ../model.yaml")
    overrides = doc.get("overrides") or {}
    if not isinstance(overrides, Mapping):
        raise ConfigError(f"{origin}: overrides = {type(overrides).__name__}: must be a mapping "
                          f"dotted.key: {{value, unit, source}}")
    base_path = (folder / str(doc["extends"])).resolve()
    base, _ = _read(base_path)
    if isinstance(base, Mapping) and "extends" in base:
        raise ConfigError(f"{origin}: extends {base_path}, itself a variant; extend a complete model file")
    # a NaN is named in the file that holds it: the variant's overrides, or the file it extends
    _refuse_non_finite({"overrides": overrides}, origin)
    if isinstance(base, Mapping):
        _refuse_non_finite(base, str(base_path))
    for key, quantity in overrides.items():
        node = base
        parts = str(key).split(".")
        try:
            for part in parts[:-1]:
                node = node[int(part)] if isinstance(node, list) else node[part]
            if (int(parts[-1]) if isinstance(node, list) else parts[-1]) not in (range(len(node)) if isinstance(node, list) else node):
                raise KeyError(parts[-1])
        except (KeyError, IndexError, ValueError, TypeError):
            raise ConfigError(f"{origin}: overrides.{key}: no such quantity in {base_path}") from None
        if isinstance(node, list):
            node[int(parts[-1])] = quantity
        else:
            node[parts[-1]] = quantity
    return base


def model_files(path: str | Path) -> list[Path]:
    """The files a model file is read from: itself and, for a variant, the file it extends."""
    path = Path(path)
    doc, origin = _read(path)
    files = [path]
    if isinstance(doc, Mapping) and "extends" in doc:
        files.append((path.parent / str(doc["extends"])).resolve())
    return files


def load_model(source: str | Path | Mapping | None = None) -> ModelParameters:
    """Load and validate the physical model.

    The default is ``config/model.yaml`` (:func:`config_dir`); the workflow passes its model file
    (``snakemake --config model=...``) explicitly to every job, notebook and the report.
    """
    if source is None:
        source = config_dir() / "model.yaml"
    doc, origin = _read(source)
    if isinstance(source, (str, Path)):
        origin = str(source)
    if isinstance(doc, Mapping) and "extends" in doc:
        doc = _extend(doc, Path(origin).parent if isinstance(source, (str, Path)) else Path.cwd(), origin)
    elif isinstance(doc, Mapping) and "overrides" in doc:
        raise ConfigError(f"{origin}: has 'overrides' but no 'extends': a variant names the model file it changes "
                          f"(extends: ../model.yaml); a complete model file has no 'overrides'")
    implausible = _validate(doc, "model.schema.json", origin)

    sections = []
    problems = []
    for i, s in enumerate(doc["sections"]):
        sec = Section(
            name=s["name"],
            length=float(_value(s["length"])),
            outer_diameter=float(_value(s["outer_diameter"])),
            inner_diameter=float(_value(s["inner_diameter"])),
            elements=int(_value(s["elements"])),
            eccentricity_ratio=float(_value(s["eccentricity_ratio"])),
            eccentricity_phase=float(_value(s["eccentricity_phase"])),
        )
        if sec.inner_diameter >= sec.outer_diameter:
            problems.append(
                f"{origin}: sections[{i}].inner_diameter.value = {sec.inner_diameter!r}: "
                f"must be < outer_diameter ({sec.outer_diameter!r} m) of section {sec.name!r}"
            )
        sections.append(sec)
    names = [s.name for s in sections]
    if len(set(names)) != len(names):
        problems.append(f"{origin}: sections: names must be unique (got {names})")

    length = math.fsum(s.length for s in sections)
    tol = 1e-9 * length  # a stabilizer "at" the bit must not slip through by round-off
    positions = tuple(float(p) for p in _value(doc["stabilizers"]["positions"]))
    for j, p in enumerate(positions):
        if not (tol < p < length - tol):
            problems.append(
                f"{origin}: stabilizers.positions.value[{j}] = {p!r}: must lie inside the string, "
                f"0 < x < {length:.2f} m (the ends are pinned)"
            )
    if len(set(positions)) != len(positions):
        dup = sorted({p for p in positions if positions.count(p) > 1})
        problems.append(f"{origin}: stabilizers.positions.value = {list(positions)!r}: must be distinct "
                        f"(repeated: {dup}); two springs at one node would double its stiffness silently")
    hole = float(_value(doc["borehole"]["diameter"]))
    for i, s in enumerate(sections):
        if s.outer_diameter >= hole:
            problems.append(
                f"{origin}: borehole.diameter.value = {hole!r}: must exceed the outer diameter "
                f"of section {s.name!r} ({s.outer_diameter!r} m)"
            )
    d = doc["damping"]
    n_ref = len(_value(d["reference_damping_ratio"]))
    if len(_value(d["reference_frequency"])) != n_ref:
        problems.append(
            f"{origin}: damping.reference_frequency: must have as many entries as "
            f"reference_damping_ratio ({n_ref})"
        )
    ref_f = [float(f) for f in _value(d["reference_frequency"])]
    if len(set(ref_f)) != len(ref_f):
        dup = sorted({f for f in ref_f if ref_f.count(f) > 1})
        problems.append(f"{origin}: damping.reference_frequency.value = {ref_f!r}: must be distinct (repeated: "
                        f"{dup}); each point of Table 4.1 is one frequency, and the fits divide by their differences")
    for j in _value(d["polynomial_dropped_points"]):
        if j > n_ref:
            problems.append(
                f"{origin}: damping.polynomial_dropped_points: {j} is not a point of Table 4.1 (1..{n_ref})"
            )
    dropped = set(_value(d["polynomial_dropped_points"]))
    kept = n_ref - len(dropped & set(range(1, n_ref + 1)))
    order = int(_value(d["polynomial_order"]))
    if order + 1 > kept:
        problems.append(
            f"{origin}: damping.polynomial_order.value = {order}: must be <= {kept - 1} (the {kept} points of "
            f"Table 4.1 kept determine at most {kept} coefficients, order + 1)"
        )
    lo, hi = (float(f) for f in _value(doc["stochastic"]["frf_frequency_range"]))
    if not lo < hi:
        problems.append(f"{origin}: stochastic.frf_frequency_range.value = {[lo, hi]!r}: must be increasing "
                        f"[f_min, f_max] with f_min < f_max")
    if problems:
        raise _problems(problems)

    def values(node):
        return {k: _value(v) for k, v in node.items()}

    return ModelParameters(
        youngs_modulus=float(_value(doc["material"]["youngs_modulus"])),
        poisson_ratio=float(_value(doc["material"]["poisson_ratio"])),
        density=float(_value(doc["material"]["density"])),
        gravity=float(_value(doc["gravity"])),
        sections=tuple(sections),
        borehole_diameter=hole,
        stabilizer_positions=positions,
        stabilizer_stiffness=float(_value(doc["stabilizers"]["stiffness"])),
        contact_stiffness=float(_value(doc["contact"]["stiffness"])),
        friction_coefficient=float(_value(doc["contact"]["friction_coefficient"])),
        friction_regularisation=float(_value(doc["contact"]["friction_regularisation"])),
        bit_rock=values(doc["bit_rock"]),
        damping=values(doc["damping"]),
        analysis=values(doc["analysis"]),
        contact_lever_arm=str(_value(doc["contact"]["lever_arm"])),
        document=doc,
        origin=origin,
        implausible=tuple(implausible),
    )


#: the declared units of the profile values that name files (a modes file ``4n_220kN.npz``) and the step
#: they are rounded to: a value converted from another unit (49458.0 lbf = 220.000145 kN) names and
#: computes the same model
NAMING_UNITS = {"kN": 3}  # whole newtons


def _round_named_values(document: dict) -> None:
    """Round, in place, every quantity of a validated profile whose declared unit is in :data:`NAMING_UNITS`."""
    if isinstance(document, Mapping):
        if set(document) >= {"value", "unit", "source"}:
            digits = NAMING_UNITS.get(document["unit"])
            if digits is not None:
                def rounded(x):  # a value already on the grid is kept as written (an int stays an int)
                    r = round(float(x), digits)
                    return x if r == x else r

                v = document["value"]
                document["value"] = [rounded(x) for x in v] if isinstance(v, list) else rounded(v)
            return
        for v in document.values():
            _round_named_values(v)


@dataclass(frozen=True)
class Profile:
    """Workflow sizes (meshes, grids, durations, samples) of one profile."""

    name: str
    values: dict
    document: dict = field(repr=False, compare=False)

    def __getitem__(self, dotted_key: str):
        node: Any = self.values
        for p in dotted_key.split("."):
            node = node[p]
        return node

    @property
    def hash(self) -> str:
        return parameter_hash(self.document)


def load_profile(name_or_path: str | Path | Mapping = "paper") -> Profile:
    """Load and validate a workflow profile by name (``quick``, ``paper``) or path."""
    if isinstance(name_or_path, Mapping):
        doc, origin = _read(name_or_path)
    else:
        p = Path(name_or_path)
        if p.suffix not in (".yaml", ".yml"):
            p = config_dir() / "profiles" / f"{name_or_path}.yaml"
            if not p.exists():
                available = sorted(q.stem for q in (config_dir() / "profiles").glob("*.yaml"))
                raise ConfigError(f"profile = {str(name_or_path)!r}: unknown; available profiles are {available}")
        doc, origin = _read(p)
        origin = str(p)
    _validate(doc, "profile.schema.json", origin)
    _round_named_values(doc)
    values = _values(doc)
    if not isinstance(name_or_path, Mapping) and values["profile"] != Path(origin).stem:
        raise ConfigError(f"{origin}: profile = {values['profile']!r}: must equal the file name "
                          f"{Path(origin).stem!r} (results and figures land in folders named after it)")
    return Profile(name=values["profile"], values=values, document=doc)
