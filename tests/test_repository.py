"""The repository stands on its own: no pointer to files a clone does not have, no machine paths."""

from __future__ import annotations

import re
import shutil
import subprocess
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
# Spelled in pieces so that this file does not match itself.
FORBIDDEN = [
    re.escape("../" + "shared"),
    "MODEL" + "_NOTES",
    r"(?<![\w.])/" + "work/",
    r"(?<![\w.])/" + "root/",
    r"(?<![\w.])/" + r"home/\w",
]


def _tracked() -> list[Path]:
    if shutil.which("git") is None or not (ROOT / ".git").exists():
        pytest.skip("not a git checkout")
    out = subprocess.run(["git", "-C", str(ROOT), "ls-files"], capture_output=True, text=True, check=True).stdout
    return [ROOT / line for line in out.splitlines() if line]


def test_no_tracked_file_points_outside_the_repository():
    hits = []
    pattern = re.compile("|".join(FORBIDDEN))
    for path in _tracked():
        if not path.is_file() or path.suffix in {".png", ".pdf", ".npz", ".nc", ".whl"}:
            continue
        try:
            text = path.read_text(encoding="utf-8")
        except UnicodeDecodeError:
            continue
        for i, line in enumerate(text.splitlines(), 1):
            if pattern.search(line):
                hits.append(f"{path.relative_to(ROOT)}:{i}: {line.strip()[:100]}")
    assert not hits, "\n".join(hits)


def test_license_citation_and_model_notes_exist():
    import yaml

    assert "MIT License" in (ROOT / "LICENSE").read_text()
    cff = yaml.safe_load((ROOT / "CITATION.cff").read_text())
    assert cff["cff-version"].startswith("1.2")
    thesis = cff["preferred-citation"]
    assert thesis["type"] == "thesis" and thesis["authors"][0]["family-names"] == "Volpi"
    assert "Ritto" in thesis.get("notes", "") and "UFRJ" in thesis["institution"]["name"]
    notes = (ROOT / "docs" / "model_notes.md").read_text()
    for section in ("## 1.", "## 2.", "## 3.", "## 4."):
        assert section in notes
    # every row the code cites ("docs/model_notes.md row N") exists in the corrections table
    for n in range(1, 11):
        assert re.search(rf"^\| {n} \|", notes, re.M), f"row {n}"


def test_readme_figures_exist():
    readme = (ROOT / "README.md").read_text()
    images = re.findall(r"!\[[^\]]*\]\(([^)]+)\)", readme)
    assert len(images) >= 6
    for rel in images:
        assert (ROOT / rel).is_file(), rel


def test_readme_is_a_front_door_whose_commands_and_links_hold():
    """The README stays short (the reference lives in docs/), keeps the two Quickstart commands that CI runs
    (.ci/run), and every relative link of it and of docs/ points to a file of the repository."""
    readme = (ROOT / "README.md").read_text()
    assert len(readme.splitlines()) <= 200
    venv = "python3 -m venv .venv && .venv/bin/pip install -r envs/requirements.txt -e . && "
    assert venv + ".venv/bin/snakemake --cores 2\n" in readme
    assert venv + ".venv/bin/python -m pytest\n" in readme
    for page in [ROOT / "README.md", *sorted((ROOT / "docs").glob("*.md")), ROOT / "benchmarks" / "results" / "README.md"]:
        for target in re.findall(r"\]\(([^)#]+)\)", page.read_text()):
            if "://" not in target:
                assert (page.parent / target).exists(), f"{page.relative_to(ROOT)}: {target}"
        for named in re.findall(r"(?<![\w/])docs/[\w.]+\.md", page.read_text()):
            assert (ROOT / named).is_file(), f"{page.relative_to(ROOT)} names {named}"
