"""No number of a run is typed in the prose (docs/prose.md): the notebooks' prose (notebooks/index.yaml),
the README, the model notes and docs/identification.md quote a run's numbers only through placeholders filled when the page is
rendered.  A typed number must be one the dissertation prints (config/dissertation_numbers.yaml, the
claims' ``text``), a value of the model or of a profile (config/), or the number of a figure, section,
equation, table, row, model or mesh, read from the words before it."""

from __future__ import annotations

import math
import re
from pathlib import Path

import pytest
import yaml

from drillstring import prose

ROOT = Path(__file__).resolve().parents[1]

NUMBER = re.compile(r"(?<![\w.\\^{/#-])(?<!\d,)[-−]?\d+(?:,\d{3})*(?:\.\d+)?(?:e[-+]?\d+)?(?![\w/])")
# a reference: Fig. 5.14, Figs. 5.22-5.24, Sec. 4.1, Eqs. 3.48-3.49, Table 5.1, App. D, rows 6-7, §2,
# model 3, models 1 and 2, mesh 4n, BHA 3-4, point 2, issue 11
_ID = r"[A-D]?\d+(?:\.\d+)*[a-z]?"
REFERENCE = re.compile(
    r"(?:Figs?\.|Figures?|Secs?\.|Sections?|Eqs?\.|Equations?|Tables?|Tabs?\.|App\.|Appendix|[Cc]hapters?|§|"
    r"rows?|[Mm]odels?|BHA|Python|points?|items?|issues?|[Ll]aws?|modes?|[Cc]olumns?|panels?|sections?|steps?)"
    rf"\s*{_ID}(?:\s*(?:[-–,]|and|or|to)\s*(?:{_ID}))*")
# Markdown that is not prose: fenced code, code spans, link and image targets, HTML comments, the number
# of a table's row (its first cell)
_NOT_PROSE = re.compile(r"```.*?```|`[^`\n]*`|\]\([^)]*\)|<!--.*?-->|^\|\s*\d+\s*\|", re.S | re.M)


def _numbers_of(value) -> set[float]:
    """Every number in a YAML value (nested lists and mappings, and the numbers inside strings)."""
    out: set[float] = set()
    if isinstance(value, bool):
        return out
    if isinstance(value, (int, float)):
        out.add(float(value))
    elif isinstance(value, str):
        out |= {_float(m[0]) for m in NUMBER.finditer(value)}
    elif isinstance(value, dict):
        for v in value.values():
            out |= _numbers_of(v)
    elif isinstance(value, list):
        for v in value:
            out |= _numbers_of(v)
    return out


def _float(token: str) -> float:
    return float(token.replace("−", "-").replace(",", ""))


def allowed_numbers() -> set[float]:
    """The numbers prose may type: the dissertation's (its tables and the values the prose quotes), the
    claims' ``text``, and the values of the model, the profiles and the studies of config/."""
    doc = yaml.safe_load((ROOT / "config" / "dissertation_numbers.yaml").read_text())
    allowed = _numbers_of([group["values"] for group in doc.values()])
    claims = yaml.safe_load((ROOT / "config" / "claims.yaml").read_text())["claims"]
    for claim in claims.values():  # the text's values and the rules' declared thresholds, not the statements
        allowed |= _numbers_of({k: v for k, v in claim.items() if k not in ("statement", "section", "figures")})
    for path in [ROOT / "config" / "model.yaml", *sorted((ROOT / "config" / "profiles").glob("*.yaml")),
                 ROOT / "config" / "identification.yaml", ROOT / "config" / "sensitivity.yaml"]:
        doc = yaml.safe_load(path.read_text())
        allowed |= {v for v in _numbers_of(_values_only(doc))}
    index = yaml.safe_load((ROOT / "notebooks" / "index.yaml").read_text())  # the members' declared values
    allowed |= _numbers_of([e.get("member", {}) for e in index.values() if isinstance(e, dict)])
    return {abs(a) for a in allowed}  # a typed number is compared by its magnitude


def _values_only(doc):
    """A config document without its ``source`` strings (their numbers are references, not values)."""
    if isinstance(doc, dict):
        return {k: _values_only(v) for k, v in doc.items() if k not in ("source", "description", "reason")}
    if isinstance(doc, list):
        return [_values_only(v) for v in doc]
    return doc


def _matches(x: float, allowed: set[float]) -> bool:
    """``x`` is an allowed number, in the same unit or a thousand times or a hundredth (kN and N, mm and m,
    per cent) of it."""
    return any(math.isclose(a * scale, x, rel_tol=1e-9, abs_tol=1e-15)
               for a in allowed for scale in (1.0, 1e-3, 1e3, 1e2))


def typed_numbers(text: str, allowed: set[float]) -> list[str]:
    """The numbers typed in ``text`` that are none of the allowed ones, each with its context."""
    spans = prose.generated_spans(text)
    for start, end in reversed(spans):
        text = text[:start] + " " * (end - start) + text[end:]
    text = prose.PLACEHOLDER.sub(" ", text)
    text = _NOT_PROSE.sub(" ", text)
    text = REFERENCE.sub(" ", text)
    found = []
    for m in NUMBER.finditer(text):
        x = abs(_float(m[0]))
        if x in (0.0, 1.0) or _matches(x, allowed):
            continue
        context = " ".join(text[max(0, m.start() - 50):m.end() + 20].split())
        found.append(f"{m[0]!r} in '...{context}...'")
    return found


def prose_texts() -> dict[str, str]:
    """Every piece of prose the rule covers: source -> text."""
    out = {}
    index = yaml.safe_load((ROOT / "notebooks" / "index.yaml").read_text())
    for name, entry in index.items():
        if isinstance(entry, dict):
            for key, text in (entry.get("text") or {}).items():
                out[f"notebooks/index.yaml, {name}, text {key!r}"] = str(text)
    for rel in ("README.md", "docs/model_notes.md", "docs/identification.md"):
        out[rel] = (ROOT / rel).read_text()
    return out


@pytest.fixture(scope="module")
def allowed():
    return allowed_numbers()


@pytest.mark.parametrize("source", sorted(prose_texts()))
def test_no_typed_run_number_in_prose(source, allowed):
    found = typed_numbers(prose_texts()[source], allowed)
    assert not found, f"{source}: typed numbers that are no placeholder and no number of the dissertation:\n  " + \
        "\n  ".join(found)


def test_a_planted_run_number_is_found_and_a_placeholder_is_not(allowed):
    """The check can fail: a run's number typed in the prose is reported; the same number as a placeholder,
    a dissertation number and a figure reference are not."""
    planted = "In the paper run 114 points are never severe (Fig. 5.22, Sec. 5.4), with S = 0.634 in the text."
    found = typed_numbers(planted, allowed)
    assert len(found) == 1 and "'114'" in found[0]
    assert typed_numbers(planted.replace("114", "{{ figure.summary.severe.never | d }}"), allowed) == []
    assert typed_numbers("the share is 0.0017 here", allowed) and not typed_numbers("models 1 and 2, Eq. 3.60", allowed)


def test_the_dissertation_numbers_file_names_a_source_for_each_group():
    doc = yaml.safe_load((ROOT / "config" / "dissertation_numbers.yaml").read_text())
    for group, entry in doc.items():
        assert entry.get("source") and entry.get("values"), group


def _longest(name: str, keys) -> str | None:
    """The longest of ``keys`` that ``name`` starts with, as a whole dotted segment."""
    hits = [k for k in keys if name == k or name.startswith(k + ".")]
    return max(hits, key=len) if hits else None


def test_every_placeholder_of_the_notebook_prose_names_what_its_notebook_computes():
    """A claim quoted in a figure's prose is one the registry has, that names that figure (so the notebook's
    ctx.claims judges it), and a part of it named in the path is one of the claim's parts; the other
    placeholders read the figure's numbers.  So a claim or a part renamed in config/claims.yaml fails here,
    before a notebook stops on it."""
    registry = yaml.safe_load((ROOT / "config" / "claims.yaml").read_text())["claims"]
    index = yaml.safe_load((ROOT / "notebooks" / "index.yaml").read_text())
    bad, seen = [], 0
    for name, entry in index.items():
        if not isinstance(entry, dict):
            continue
        for key, text in (entry.get("text") or {}).items():
            for m in prose.PLACEHOLDER.finditer(str(text)):
                seen += 1
                path, where = m["path"], f"{name}, text {key!r}: {m[0]}"
                top, _, rest = path.partition(".")
                if top == "figure":
                    continue
                claim = _longest(rest, registry) if top in ("claims", "verdicts") else None
                if claim is None:
                    bad.append(f"{where}: no claim of config/claims.yaml (or not claims./verdicts./figure.)")
                    continue
                if name not in registry[claim]["figures"]:
                    bad.append(f"{where}: claim {claim} does not name {name} in its figures")
                part = rest[len(claim) + 1:]
                parts = [p["part"] for p in registry[claim].get("kind", [])]
                if top == "claims" and part and parts and _longest(part, parts) is None:
                    bad.append(f"{where}: {claim} has no part {part!r} (its parts: {parts})")
    assert seen > 50 and not bad, "\n".join(bad)
