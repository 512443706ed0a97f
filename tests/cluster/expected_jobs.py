"""The SLURM jobs a target should submit: its dry run's job counts minus the Snakefile's localrules.

    python expected_jobs.py <Snakefile> <dry-run log>      # prints "rule count" per line

The cluster test compares the jobs SLURM really ran with these, so the expectation follows the
workflow (a new rule upstream of the map is expected without editing the test).
"""

from __future__ import annotations

import re
import sys
from pathlib import Path


def local_rules(snakefile: str) -> set[str]:
    """The names listed by every ``localrules:`` directive (one line or an indented block)."""
    names: set[str] = set()
    for match in re.finditer(r"^localrules:[ \t]*(.*(?:\n[ \t]+.*)*)", snakefile, flags=re.M):
        block = re.sub(r"#.*", "", match.group(1))
        names.update(n for n in re.split(r"[\s,]+", block) if n)
    return names


def job_counts(log: str) -> dict[str, int]:
    """The ``Job stats`` table of a dry run: rule -> number of jobs (the total row left out)."""
    lines = log.splitlines()
    try:
        start = next(i for i, line in enumerate(lines) if line.strip() == "Job stats:")
    except StopIteration:
        raise SystemExit("expected_jobs: no 'Job stats:' table in the dry-run log") from None
    counts: dict[str, int] = {}
    for line in lines[start + 3:]:  # header and its rule of dashes
        parts = line.split()
        if len(parts) != 2 or not parts[1].isdigit():
            break
        if parts[0] != "total":
            counts[parts[0]] = int(parts[1])
    return counts


def main(argv: list[str]) -> int:
    snakefile, log = (Path(a).read_text() for a in argv)
    local = local_rules(snakefile)
    for rule, n in sorted(job_counts(log).items()):
        if rule not in local:
            print(f"{rule} {n}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
