"""Peak memory and wall time of every rule family of a finished workflow run.

Every rule of the Snakefile writes a Snakemake ``benchmark:`` file (``max_rss`` in MB, wall
seconds ``s``) under ``logs/<profile>/benchmarks/``.  This script gathers them per rule family,
compares each peak with the ``mem_mb`` the rule declares (``MEM_MB`` in the Snakefile) and writes
``benchmarks/results/workflow_<profile>.json``::

    python benchmarks/workflow_memory.py --profile paper

It exits with status 1 when a job peaked above its declaration or above 4 GB.
"""

from __future__ import annotations

import argparse
import ast
import csv
import json
import re
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
LIMIT_MB = 4000.0


def _declared_keys() -> dict[str, str]:
    """Rule name -> the MEM_MB key its ``resources: mem_mb=MEM_MB["..."]`` names (rules/*.smk):
    a rule may share another's entry (``readme_figures`` declares ``MEM_MB["site"]``)."""
    keys = {}
    for path in [ROOT / "Snakefile", *sorted((ROOT / "rules").glob("*.smk"))]:
        for block in re.split(r"^rule ", path.read_text(), flags=re.M)[1:]:
            name = block.split(":", 1)[0].strip()
            m = re.search(r'mem_mb=MEM_MB\["(\w+)"\]', block)
            if m:
                keys[name] = m.group(1)
    return keys


def declared_memory(snakefile: Path = ROOT / "Snakefile") -> dict[str, float]:
    """The ``MEM_MB`` table of the Snakefile (a plain dict literal; the Snakefile itself is not Python)."""
    m = re.search(r"^MEM_MB = (\{.*?^\})", snakefile.read_text(), flags=re.S | re.M)
    if not m:
        raise SystemExit(f"{snakefile}: no MEM_MB table")
    return {k: float(v) for k, v in ast.literal_eval(m.group(1)).items()}


def family(path: Path, root: Path) -> str:
    """Rule family of a benchmark file: its folder, or its stem for the single-job rules."""
    rel = path.relative_to(root)
    return rel.parts[0] if len(rel.parts) > 1 else rel.stem


def collect(profile: str) -> dict:
    root = ROOT / "logs" / profile / "benchmarks"
    files = sorted(root.rglob("*.tsv"))
    if not files:
        raise SystemExit(f"no benchmark files under {root}: run the workflow first")
    declared = declared_memory()
    fam: dict[str, dict] = {}
    for f in files:
        with f.open() as fh:
            row = next(csv.DictReader(fh, delimiter="\t"))
        name = family(f, root)
        rss = float(row["max_rss"]) if row["max_rss"] not in ("", "NA", "-") else float("nan")
        wall = float(row["s"])
        d = fam.setdefault(name, {"jobs": 0, "peak_rss_mb": 0.0, "peak_job": None, "wall_s_total": 0.0,
                                  "wall_s_max": 0.0})
        d["jobs"] += 1
        d["wall_s_total"] += wall
        d["wall_s_max"] = max(d["wall_s_max"], wall)
        if rss > d["peak_rss_mb"]:
            d["peak_rss_mb"], d["peak_job"] = rss, str(f.relative_to(ROOT))
    key = _declared_keys()
    problems = []
    for name, d in fam.items():
        decl = declared.get(key.get(name, name))
        d["declared_mem_mb"] = decl
        if decl is None:
            problems.append(f"{name}: no mem_mb declared")
        elif d["peak_rss_mb"] > decl:
            problems.append(f"{name}: peak {d['peak_rss_mb']:.0f} MB > declared {decl:.0f} MB ({d['peak_job']})")
        if d["peak_rss_mb"] > LIMIT_MB:
            problems.append(f"{name}: peak {d['peak_rss_mb']:.0f} MB above the {LIMIT_MB:.0f} MB bound")
    return {"profile": profile, "families": dict(sorted(fam.items())), "problems": problems,
            "jobs": sum(d["jobs"] for d in fam.values()),
            "job_wall_s_total": sum(d["wall_s_total"] for d in fam.values())}


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--profile", default="paper")
    ap.add_argument("--out", default=None, help="JSON file (default benchmarks/results/workflow_<profile>.json)")
    args = ap.parse_args(argv)
    data = collect(args.profile)
    out = Path(args.out) if args.out else ROOT / "benchmarks" / "results" / f"workflow_{args.profile}.json"
    out.parent.mkdir(parents=True, exist_ok=True)
    tmp = out.with_suffix(".json.tmp")
    tmp.write_text(json.dumps(data, indent=1) + "\n")
    tmp.replace(out)
    print(f"{'rule family':<26}{'jobs':>5}{'peak MB':>9}{'declared':>9}{'max job s':>10}{'sum s':>8}")
    for name, d in data["families"].items():
        print(f"{name:<26}{d['jobs']:>5}{d['peak_rss_mb']:>9.0f}{d['declared_mem_mb'] or 0:>9.0f}"
              f"{d['wall_s_max']:>10.0f}{d['wall_s_total']:>8.0f}")
    for p in data["problems"]:
        print("PROBLEM:", p, file=sys.stderr)
    print(f"wrote {out}")
    return 1 if data["problems"] else 0


if __name__ == "__main__":
    sys.exit(main())
