"""The cost tables of the README and of docs/performance.md, written from benchmarks/results/ (never typed).

Each table is a generated block of its page (``<!-- generated: NAME -->`` ... ``<!-- end generated: NAME -->``,
:func:`drillstring.prose.fill_blocks`).  After a new measurement lands in benchmarks/results/ (and its entry
in benchmarks/results/README.md), refresh the pages with::

    python benchmarks/tables.py            # rewrite the blocks in place
    python benchmarks/tables.py --check    # exit 1 when a page is not what the results give

``tests/test_benchmarks.py`` runs the check, so a page cannot drift from the files that back it.
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

from drillstring.config import load_profile
from drillstring.prose import fill_blocks, write_filled

ROOT = Path(__file__).resolve().parents[1]
RESULTS = ROOT / "benchmarks" / "results"
#: the measured run of README command 1 (machine C, 2026-12-24) and the rates of one core (machine B)
COMMAND_1 = "workflow_paper_zen5.json"
RATES = "kernel_zen3.json"
SIMULATIONS = ("map_shard", "probability_shard", "time_history_full")


def _load(name: str) -> dict:
    return json.loads((RESULTS / name).read_text())


def _hm(seconds: float) -> str:
    minutes = round(seconds / 60)
    return f"{minutes // 60} h {minutes % 60:02d} min" if minutes >= 60 else f"{minutes} min"


def _work(name: str) -> dict:
    """What a profile runs, counted from its file."""
    p = load_profile(name)
    m, pm, th = p["maps"], p["probability_maps"], p["time_histories"]
    return {"maps": f"{len(m['damping_models'])} × {len(m['wob'])} × {len(m['rpm'])} map points of {m['duration']:g} s",
            "mc_runs": len(pm["damping_models"]) * len(pm["wob"]) * len(pm["rpm"]) * pm["samples"],
            "mc": f"{len(pm['damping_models'])} × {len(pm['wob'])} × {len(pm['rpm'])} × {pm['samples']} Monte Carlo runs "
                  f"of {pm['duration']:g} s",
            "full": f"6 full-DOF runs of {th['full_duration']:g} s",
            "mc_seconds": pm["duration"]}


def profiles_table() -> str:
    """The README's three profiles: what each runs and what command 1 cost in the run of ``COMMAND_1`` (measured for
    ``paper``; ``full`` projected from the same run's rate per Monte Carlo sample)."""
    run = _load(COMMAND_1)
    fam, info = run["families"], run["run"]
    paper, full = _work("paper"), _work("full")
    shards = fam["probability_shard"]["wall_s_total"]
    per_sample = shards / paper["mc_runs"]  # core seconds per Monte Carlo run of this length
    rest = run["job_wall_s_total"] - shards
    full_core = full["mc_runs"] * per_sample * full["mc_seconds"] / paper["mc_seconds"] + rest
    machine, cpu = (part.strip() for part in info["machine"].split(",")[0].split(":", 1))
    rows = [
        "| profile | what it runs | cost |",
        "|---|---|---|",
        f"| `quick` (CI) | {_work('quick')['maps']}; {_work('quick')['mc']}; {_work('quick')['full']} | minutes |",
        f"| `paper` (default) | {paper['maps']}; {paper['mc']}; {paper['full']} | command 1 took "
        f"{_hm(info['wall_s'])} on 2 cores of an {cpu} (machine {machine}, {info['date']}, code {info['code']}; "
        f"{run['job_wall_s_total'] / 3600:.2f} core-hours"
        + ("" if info.get("idle", True) else "; CI ran beside it, so an upper bound") + ") |",
        f"| `full` | {full['maps']}; {full['mc']}; {full['full']} | about {full_core / 3600:.1f} core-hours "
        f"({full_core / 7200:.1f} h on 2 cores) at that run's {per_sample:.2f} s per Monte Carlo run |",
    ]
    return "\n".join(rows)


def rates_table() -> str:
    """Machine B's rates of one core (bench_kernel.py): the compiled kernel against the former NumPy one."""
    k = _load(RATES)
    meta = k["metadata"]
    rate = "simulated_s_per_wall_s_per_core"
    full = k["full_dof"]
    rows = [
        f"Machine B, {meta['created'][:10]}, code {meta['code_version']} (`benchmarks/results/{RATES}`), one core, "
        f"one BLAS thread, runs of {k['duration_s']:g} s:",
        "",
        "| work item | now | former |",
        "|---|---|---|",
        f"| deterministic map batch ({k['batch_63']['batch']} members), simulated s per wall s | "
        f"{k['batch_63'][rate]['new']:.0f} | {k['batch_63'][rate]['reference']:.0f} |",
        f"| Monte Carlo block, a germ per member ({k['monte_carlo_60']['batch']} members) | "
        f"{k['monte_carlo_60'][rate]['new']:.0f} | {k['monte_carlo_60'][rate]['reference']:.0f} |",
        f"| Monte Carlo block, shared germs ({k['monte_carlo_shared_55']['batch']} members) | "
        f"{k['monte_carlo_shared_55'][rate]['new']:.0f} | {k['monte_carlo_shared_55'][rate]['reference']:.0f} |",
        f"| full-DOF simplified model ({full['simplified']['dof']} DOF), wall s per simulated s | "
        f"{full['simplified']['wall_s_per_simulated_s']['new']:.2f} | "
        f"{full['simplified']['wall_s_per_simulated_s']['former']:.2f} |",
        f"| full-DOF complete model | {full['complete']['wall_s_per_simulated_s']['new']:.2f} | "
        f"{full['complete']['wall_s_per_simulated_s']['former']:.2f} |",
    ]
    return "\n".join(rows)


def command_1_table() -> str:
    """README command 1 in the run of ``COMMAND_1``: the run, then time and memory per rule family."""
    run = _load(COMMAND_1)
    info, fam = run["run"], run["families"]
    busy = info["proc_stat"]["busy_core_s"] / (info["proc_stat"]["busy_core_s"] + info["proc_stat"]["idle_core_s"])
    sims = sum(fam[f]["wall_s_total"] for f in SIMULATIONS)
    rows = [
        f"{info['what']}: machine {info['machine']}, {info['date']}, code {info['code']} "
        f"(`benchmarks/results/{COMMAND_1}`). {info['jobs']} jobs, exit status {info['exit_status']}, "
        f"{_hm(info['wall_s'])} ({info['wall_s']} s, of which {info['install_s']} s installation); the jobs' times add "
        f"up to {run['job_wall_s_total']:.0f} s ({sims:.0f} s of simulations)"
        + (f", their CPU times to {run['job_cpu_s_total']:.0f} s" if "job_cpu_s_total" in run else "")
        + f", the cores were busy {100 * busy:.1f} % "
        f"of the time, and Snakemake itself used {max(info['snakemake_process_cpu_s']['at_elapsed_s'].values())} s "
        "of CPU.",
        "",
        "| rule family | jobs | peak RSS (MB) | declared mem_mb | longest job (s) | sum of job times (s) |",
        "|---|---|---|---|---|---|",
    ]
    for name, f in sorted(fam.items()):
        rows.append(f"| `{name}` | {f['jobs']} | {f['peak_rss_mb']:.0f} | {f['declared_mem_mb']:.0f} | "
                    f"{f['wall_s_max']:.0f} | {f['wall_s_total']:.0f} |")
    return "\n".join(rows)


PAGES = {
    ROOT / "README.md": {"profiles": profiles_table},
    ROOT / "docs" / "performance.md": {"rates": rates_table, "command-1": command_1_table},
}


def stale_pages() -> list[str]:
    """The pages whose generated blocks differ from what the results give."""
    return [str(page.relative_to(ROOT)) for page, gens in PAGES.items()
            if fill_blocks(page.read_text(), gens, str(page)) != page.read_text()]


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--check", action="store_true", help="exit 1 when a page differs from what the results give")
    args = ap.parse_args(argv)
    if args.check:
        stale = stale_pages()
        for page in stale:
            print(f"{page}: its cost tables differ from benchmarks/results/; run python benchmarks/tables.py",
                  file=sys.stderr)
        return 1 if stale else 0
    for page, gens in PAGES.items():
        if write_filled(page, gens):
            print(f"rewrote {page.relative_to(ROOT)}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
