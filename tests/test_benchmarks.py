"""The benchmark scripts run as a user runs them, on durations too short to measure anything.

A smoke test, not a timing: no number it prints is judged here (performance lives in ``benchmarks/``
and its JSON).  What it catches is rot: ``bench_kernel.py`` once read an attribute of the restricted
forces after it was renamed, and nothing ran the script until its next measurement.  Each script must
finish, write its JSON with the fields docs/performance.md quotes, finite where they are ratios, and stamp the
parameter file by a relative path (no path of the machine in a result file).
"""

from __future__ import annotations

import json
import math
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]


def _run(script: str, *args: str, out: Path) -> dict:
    proc = subprocess.run([sys.executable, str(ROOT / "benchmarks" / script), *args, "--out", str(out)],
                          cwd=ROOT, capture_output=True, text=True, timeout=900)
    assert proc.returncode == 0, f"{script} failed:\n{proc.stderr[-3000:]}"
    doc = json.loads(out.read_text())
    parameter_file = doc["metadata"]["parameter_file"]
    assert not Path(parameter_file).is_absolute(), parameter_file
    return doc  # drillstring.results.files.write_json: the metadata beside the results, at the top level


def _positive(x) -> bool:
    return isinstance(x, (int, float)) and math.isfinite(x) and x > 0


@pytest.mark.slow
def test_bench_kernel_runs(tmp_path):
    res = _run("bench_kernel.py", "--duration", "0.03", "--full-duration", "0.0025", out=tmp_path / "kernel.json")
    for case in ("one_at_a_time", "batch_63", "monte_carlo_60", "monte_carlo_shared_55"):
        assert _positive(res[case]["loop_over_floor"]), (case, res[case])
        assert _positive(res[case]["speedup_new_vs_reference"]), case
    assert "ainv_products_grouped_gemm" in res["monte_carlo_shared_55"]["wall_s"]
    assert _positive(res["monte_carlo_shared_over_per_member_loop"])
    for kind in ("simplified", "complete"):
        assert _positive(res["full_dof"][kind]["speedup_new_vs_former"]), kind
    assert res["blas"]["blas"], "the BLAS library is named"


@pytest.mark.slow
def test_calibrate_runs(tmp_path):
    res = _run("calibrate.py", "--seconds", "0.05", "--cores", "2", "16", out=tmp_path / "calibration.json")
    for batch in ("map_batch_63", "monte_carlo_60", "monte_carlo_shared_55"):
        assert _positive(res["rates"][batch]["simulated_s_per_wall_s_per_core"]), batch
    paper = res["projection"]["paper"]
    assert set(paper["wall_h"]) == {"2", "16"}
    assert all(_positive(h) for h in paper["wall_h"].values())
    assert paper["wall_h"]["16"] <= paper["wall_h"]["2"]


def test_the_cost_tables_are_what_the_results_give(tmp_path, monkeypatch):
    """The README's profile table and docs/performance.md's tables are the generated blocks of
    benchmarks/tables.py: the committed pages equal what benchmarks/results/ gives, and a changed
    measurement makes the check fail until the pages are rewritten."""
    sys.path.insert(0, str(ROOT / "benchmarks"))
    try:
        import tables
    finally:
        sys.path.remove(str(ROOT / "benchmarks"))
    assert tables.stale_pages() == [], "run python benchmarks/tables.py"
    run = json.loads((tables.RESULTS / tables.COMMAND_1).read_text())
    run["run"]["wall_s"] += 3600  # a run an hour longer
    results = tmp_path / "results"
    results.mkdir()
    for f in tables.RESULTS.glob("*.json"):
        (results / f.name).write_text(json.dumps(run) if f.name == tables.COMMAND_1 else f.read_text())
    monkeypatch.setattr(tables, "RESULTS", results)
    assert tables.stale_pages() == ["README.md", "docs/performance.md"]
    assert tables._hm(run["run"]["wall_s"]) in tables.profiles_table()  # the longer run's time, in the table


def test_calibrate_prints_the_three_profiles_with_their_cost_here():
    """calibrate.py's table of the README's three profiles: core time is the sum of the families (the
    paper's other jobs added to paper and full, not to quick), wall time the core time over the cores but
    never below the longest job."""
    sys.path.insert(0, str(ROOT / "benchmarks"))
    try:
        import calibrate
    finally:
        sys.path.remove(str(ROOT / "benchmarks"))
    hour = 3600.0
    projection = {"quick": {"core_s": {"maps": 0.5 * hour, "other_jobs": None}, "longest_job_s": 9 * hour},
                  "paper": {"core_s": {"maps": 3 * hour, "other_jobs": 1 * hour}, "longest_job_s": 0.5 * hour},
                  "full": {"core_s": {"maps": 9 * hour, "other_jobs": None}, "longest_job_s": 0.5 * hour}}
    rows = calibrate.profiles_table(projection, [2, 16]).splitlines()
    assert rows[0] == "| profile | core-hours | on 2 cores | on 16 cores |"
    assert rows[2] == "| `quick` (simulations only) | 0.50 | 0.25 h | 0.03 h |"
    assert rows[3] == "| `paper` | 4.00 | 2.00 h | 0.50 h |"
    assert rows[4] == "| `full` (at least) | 10.00 | 5.00 h | 0.62 h |"
