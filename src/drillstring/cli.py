"""Command line: ``drillstring modal|...``.

Every command reads the parameters from ``config/`` (or ``--config``), validates
them, and prints either a short human summary or, with ``--json``, one JSON object.
"""

from __future__ import annotations

import argparse
import json
import stat
import sys
import time
import warnings

import numpy as np

from .config import ConfigError, OneLineParser, load_model, one_line_warning
from .damping import MODELS
from .integrator import TORSION_MODES


def _modal(args) -> int:
    from .fem import DrillString
    from .modal import modal_analysis

    params = load_model(args.config)
    t0 = time.perf_counter()
    model = DrillString(params, args.mesh, args.wob * 1e3, stabilizers=not args.no_stabilizers)
    res = modal_analysis(model)
    n = args.modes
    out = {
        "mesh": model.mesh.name,
        "wob_kN": args.wob,
        "dof": int(model.n_dof),
        "torsional_hz": res.torsional_hz[:n].tolist(),
        "lateral_hz": res.lateral_hz[:n].tolist(),
        "modes_below_threshold": res.modes_below(params.analysis["frequency_threshold"]),
        "parameter_hash": params.hash,
        "wall_time_s": time.perf_counter() - t0,
    }
    if args.json:
        print(json.dumps(out))
    else:
        print(f"mesh {out['mesh']}, W_ob = {args.wob:g} kN, {out['dof']} DOF")
        print("torsional (Hz):", np.array2string(res.torsional_hz[: min(n, 10)], precision=4))
        print("lateral   (Hz):", np.array2string(res.lateral_hz[: min(n, 10)], precision=4))
    return 0


class Progress:
    """Progress of a long run on stderr: simulated time, its rate and the time left, one line at most every
    ``interval`` s once the run has taken ``after`` s (a short run prints nothing).

    Called by :func:`drillstring.integrator.simulate` as ``progress(step, n_steps)``."""

    def __init__(self, duration: float, after: float = 5.0, interval: float = 30.0, stream=None):
        self.duration, self.after, self.interval = float(duration), after, interval
        self.stream = stream
        self.t0 = time.perf_counter()
        self.last = None

    def __call__(self, n: int, total: int) -> None:
        now = time.perf_counter()
        wall = now - self.t0
        if n <= 0 or wall < self.after or (self.last is not None and now - self.last < self.interval):
            return
        self.last = now
        simulated = self.duration * n / max(total, 1)
        rate = simulated / wall  # simulated s per s of wall
        left = (self.duration - simulated) / rate
        print(f"simulate: {simulated:.6g} of {self.duration:g} s simulated ({100 * n / max(total, 1):.0f} %), "
              f"{rate:.3g} s per s of wall, about {_clock(left)} left", file=self.stream or sys.stderr, flush=True)


def _clock(seconds: float) -> str:
    """A duration as ``3 h 05 min``, ``4 min 10 s`` or ``12 s``."""
    s = int(round(seconds))
    if s >= 3600:
        return f"{s // 3600} h {s % 3600 // 60:02d} min"
    return f"{s // 60} min {s % 60:02d} s" if s >= 60 else f"{s} s"


MODEL_KINDS = {"reduced": ("reduced", False), "simplified": ("full", False), "complete": ("full", True)}


def _simulate(args) -> int:

    from .integrator import simulate
    from .timedomain import TimeDomainModel

    params = load_model(args.config)
    kind, geometric = MODEL_KINDS[args.model]
    if args.modes is not None and kind == "full":
        raise ConfigError(f"--modes = {args.modes}: applies to --model reduced only; the {args.model} model keeps "
                          f"every DOF (drop --modes, or use --model reduced)")
    t0 = time.perf_counter()
    model = TimeDomainModel(params, args.mesh, args.wob * 1e3, kind=kind, n_modes=args.modes, geometric=geometric)
    res = simulate(model, [args.rpm], args.damping, duration=args.duration, dt=args.dt, initial_state=args.start,
                   torsion=args.torsion, progress=Progress(args.duration))
    reg = model.regime(res)
    out = {
        "wob_kN": args.wob,
        "rpm": args.rpm,
        "damping": args.damping,
        "model": args.model,
        "dt": res.dt,
        "duration": args.duration,
        "initial_state": res.initial_state,
        "torsion": res.torsion,
        "lever_arm": params.contact_lever_arm,
        **reg.member(0),
        "wall_time_s": time.perf_counter() - t0,
        "parameter_hash": params.hash,
    }
    if args.json:
        print(json.dumps(out))
    else:
        for k, v in out.items():
            print(f"{k:>28}: {v}")
    return 0


#: where ``drillstring map`` writes without ``--out``: never the workflow's results/ (its files are the workflow's)
CLI_OUTPUT_DIR = "drillstring-out"


def _map(args) -> int:
    import shutil
    from pathlib import Path

    from .config import load_profile
    from .maps import gather, grid, run_shard

    params = load_model(args.config)
    profile = load_profile(args.profile)
    g = grid(profile)
    default = Path(CLI_OUTPUT_DIR) / profile.name / f"map_{args.damping}.nc"
    if args.out is not None and not args.out.strip():
        raise ConfigError(f"--out = '': empty; give a file name, or leave --out out for {default}")
    out = Path(args.out) if args.out is not None else default
    _check_writable(out, "--out")
    # the shards of this map only, beside it: two runs with different --out never share them
    shard_dir = out.with_name(out.name + ".shards")
    _check_writable(shard_dir / "shard_000.nc", "--out (its scratch folder)")
    try:
        files = []
        for i in range(g.n_shards):
            f = shard_dir / f"shard_{i:03d}.nc"
            run_shard(params, profile, args.damping, i, out=f, progress=not args.quiet, torsion=args.torsion)
            files.append(f)
        gather(files, out=out)
    finally:  # scratch only: a failed run (a full disk) leaves no shard behind either
        shutil.rmtree(shard_dir, ignore_errors=True)
    print(out)
    return 0


def _energy(args) -> int:
    from .regimes import severity_index
    from .timedomain import TimeDomainModel
    from .torque_budget import energy_balance, energy_windows, record_window

    params = load_model(args.config)
    model = TimeDomainModel(params, args.mesh, args.wob * 1e3, kind="reduced", n_modes=args.modes)
    win = record_window(model, args.rpm, args.damping, duration=args.duration, steady_fraction=1.0)
    balance = energy_balance(model, win)
    windows = energy_windows(balance, args.bin)
    for w in windows:  # the severity index of each window, from the centred bit speed
        speed = win.bit_speed[(win.t >= w["t0"] - 1e-9) & (win.t < w["t1"] - 1e-9)]
        w["severity_index"] = float(severity_index(speed.max(), speed.min(), win.Omega))
    out = {"wob_kN": args.wob, "rpm": args.rpm, "damping": args.damping, "duration": args.duration,
           "first_contact_s": balance["first_contact_s"], "windows": windows, "parameter_hash": params.hash}
    if args.json:
        print(json.dumps(out))
    else:
        print(f"first contact: {out['first_contact_s']:g} s; work per window (J)")
        for w in windows:
            terms = " ".join(f"{k} {v:.4g}" for k, v in w["work_J"].items())
            print(f"{w['t0']:7.2f}-{w['t1']:7.2f} s  S {w['severity_index']:.3f}  {terms}  "
                  f"(residual {w['residual_J']:.2g})")
    return 0


def _mechanisms(args) -> int:
    from pathlib import Path

    from .config import load_profile
    from .mechanisms import classify, free_runs_from_map
    from .provenance import stamp
    from .results.files import write_json

    params = load_model(args.config)
    profile = load_profile(args.profile)
    maps = profile["maps"]
    grid, duration, free = maps, args.duration if args.duration is not None else float(maps["duration"]), None
    if args.map is not None:  # the map's grid and duration
        if args.duration is not None:
            raise ConfigError(f"--duration = {args.duration:g}: the runs take the map's duration with --map; drop one")
        grid = free_runs_from_map(args.map, params, args.damping)
        free, duration = grid["rows"], grid["duration_s"]
    wob = args.wob if args.wob is not None else list(grid["wob"])
    rpm = args.rpm if args.rpm is not None else list(grid["rpm"])
    out = Path(args.out) if args.out is not None else (Path(CLI_OUTPUT_DIR) / profile.name
                                                        / f"mechanisms_{args.damping}.json")
    _check_writable(out, "--out")
    log = None if args.quiet else (lambda line: print(line, file=sys.stderr, flush=True))
    result = classify(params, wob, rpm, duration, mesh=profile["mesh.simulation"], damping=args.damping,
                      output_dt=maps["output_interval"], free=free, no_wall=not args.no_wall_skip, log=log)
    write_json(out, result, stamp(params, profile, damping=args.damping, map=args.map))
    print(out)
    return 0


def _file_kind(mode: int) -> str:
    """What a file that is not a regular file is, in words (``os.stat`` mode)."""
    kinds = ((stat.S_ISDIR, "a directory"), (stat.S_ISCHR, "a character device"), (stat.S_ISBLK, "a block device"),
             (stat.S_ISFIFO, "a fifo"), (stat.S_ISSOCK, "a socket"))
    return next((name for test, name in kinds if test(mode)), "not a regular file")


def _check_writable(path, option: str) -> None:
    """Refuse an output path that cannot be written before any computing starts.

    An existing output must be a regular file: the result replaces it by a rename, which would replace a
    device node, a fifo or a socket as well (root may create files in /dev).  A symbolic link is followed.
    """
    import tempfile
    from pathlib import Path

    path = Path(path)
    try:
        mode = path.stat().st_mode
    except (FileNotFoundError, NotADirectoryError):  # a new file, or one under a file (said below)
        mode = None
    except OSError as exc:
        raise ConfigError(f"{option} = {str(path)!r}: cannot be read ({exc.strerror or exc})") from None
    if mode is not None and not stat.S_ISREG(mode):
        raise ConfigError(f"{option} = {str(path)!r}: is {_file_kind(mode)}, not a regular file; give a file name")
    blocking = next((a for a in path.parents if a.exists() and not a.is_dir()), None)
    if blocking is not None:
        raise ConfigError(f"{option} = {str(path)!r}: {str(blocking)!r} is a file, not a folder")
    try:  # create the folder and a scratch file: os.access cannot tell for root or special file systems
        path.parent.mkdir(parents=True, exist_ok=True)
        with tempfile.TemporaryFile(dir=path.parent):
            pass
    except OSError as exc:
        raise ConfigError(f"{option} = {str(path)!r}: cannot be written ({exc.strerror or exc})") from None


def _positive(kind, name):
    """argparse type: a finite number > 0 (``kind`` float or int)."""

    def parse(text):
        try:
            value = kind(text)
        except ValueError:
            raise argparse.ArgumentTypeError(f"{name} = {text!r}: must be a {kind.__name__} > 0") from None
        if not (np.isfinite(value) and value > 0):
            raise argparse.ArgumentTypeError(f"{name} = {text!r}: must be a finite {kind.__name__} > 0")
        return value

    return parse


def _non_negative(name):
    def parse(text):
        try:
            value = float(text)
        except ValueError:
            raise argparse.ArgumentTypeError(f"{name} = {text!r}: must be a number >= 0") from None
        if not (np.isfinite(value) and value >= 0):
            raise argparse.ArgumentTypeError(f"{name} = {text!r}: must be a finite number >= 0")
        return value

    return parse


def build_parser() -> argparse.ArgumentParser:
    p = OneLineParser(prog="drillstring", description=__doc__.splitlines()[0])
    sub = p.add_subparsers(dest="command", required=True, parser_class=OneLineParser)

    m = sub.add_parser("modal", help="natural frequencies of the linear model",
                       description="Natural frequencies of the linear undamped model (Sec. 5.1).")
    m.add_argument("--mesh", default="4n", help="Table 5.2 mesh: n, 2n, 3n, 4n, 5n (default 4n)")
    m.add_argument("--wob", type=_non_negative("--wob"), default=220.0, help="weight on bit W_ob in kN (default 220)")
    m.add_argument("--modes", type=_positive(int, "--modes"), default=50, help="how many frequencies of each family to list (default 50)")
    m.add_argument("--no-stabilizers", action="store_true", help="remove the stabilizer springs")
    m.add_argument("--config", default=None, help="model parameter file (default config/model.yaml)")
    m.add_argument("--json", action="store_true",
                   help="print one JSON object with dof, torsional_hz, lateral_hz (ascending; each lateral y/z pair once)")
    m.set_defaults(func=_modal)

    s = sub.add_parser("simulate", help="time history of one drilling condition",
                       description="Integrate one drilling condition and identify its regime (Sec. 5.3).")
    s.add_argument("--wob", type=_non_negative("--wob"), default=220.0, help="weight on bit W_ob in kN (default 220)")
    s.add_argument("--rpm", type=_positive(float, "--rpm"), default=40.0, help="top-drive speed in rpm (default 40)")
    s.add_argument("--damping", choices=list(MODELS), default="rayleigh",
                   help="lateral damping model of chapter 4 (default rayleigh)")
    s.add_argument("--model", choices=list(MODEL_KINDS), default="reduced",
                   help="reduced: modal reduction of the simplified model; simplified: every DOF, without the "
                        "geometric nonlinear forces; complete: every DOF with them (default reduced)")
    s.add_argument("--duration", type=_positive(float, "--duration"), default=100.0, help="simulated time in s (default 100)")
    s.add_argument("--dt", type=_positive(float, "--dt"), default=None,
                   help="time step in s (default: analysis.time_step_reduced or time_step_full of config/model.yaml)")
    s.add_argument("--modes", type=_positive(int, "--modes"), default=None, help="modes of the reduced model (default analysis.reduced_modes)")
    s.add_argument("--mesh", default="4n", help="Table 5.2 mesh (default 4n)")
    s.add_argument("--start", choices=["rest", "rigid_rotation"], default=None,
                   help="initial state: rest (every DOF at rest, the top drive at Omega from t = 0) or "
                        "rigid_rotation (the former start: the string turning rigidly at Omega); "
                        "default analysis.initial_state of the model file")
    s.add_argument("--torsion", choices=list(TORSION_MODES), default="free",
                   help="free: the torsion is integrated (the model); locked: every torsion DOF held at the top "
                        "drive's rotation Omega t (no stick-slip, S = 0; the mechanism runs); default free")
    s.add_argument("--config", default=None, help="model parameter file (default config/model.yaml)")
    s.add_argument("--json", action="store_true",
                   help="print one JSON object: severity_index, severe, whirl_frequency_hz, backward_whirl, contact, "
                        "max_radial_over_clearance, first_contact_s, contact_positions_m, contact_observation, "
                        "max_radial_over_clearance_observation, contact_share_observation, "
                        "severity_before_contact, steady_start_s, wall_time_s")
    s.set_defaults(func=_simulate)

    mp = sub.add_parser("map", help="dynamic map over W_ob x top speed",
                        description="Severity and whirl maps of the reduced model over the profile's grid (Sec. 5.3.3).")
    mp.add_argument("--damping", choices=list(MODELS), default="rayleigh",
                    help="lateral damping model (default rayleigh)")
    mp.add_argument("--profile", default="paper", help="workflow profile with the grid: quick, paper (default paper)")
    mp.add_argument("--out", default=None,
                    help="map file (default drillstring-out/<profile>/map_<damping>.nc, never the workflow's "
                         "result folders); its shards are computed in <out>.shards/, removed when the map is written")
    mp.add_argument("--torsion", choices=list(TORSION_MODES), default="free",
                    help="free (default) or locked: every torsion DOF held at Omega t (see simulate --torsion)")
    mp.add_argument("--config", default=None, help="model parameter file (default config/model.yaml)")
    mp.add_argument("--quiet", action="store_true", help="no progress bar")
    mp.set_defaults(func=_map)

    en = sub.add_parser("energy", help="torsional energy balance of one run, by window from the first contact",
                        description="The power of every torque on the torsion DOF of one reduced-model run, summed "
                                    "over windows before and after the first contact (drillstring.torque_budget."
                                    "energy_balance; issue 38).")
    en.add_argument("--wob", type=_non_negative("--wob"), default=220.0, help="weight on bit W_ob in kN (default 220)")
    en.add_argument("--rpm", type=_positive(float, "--rpm"), default=60.0, help="top-drive speed in rpm (default 60)")
    en.add_argument("--damping", choices=list(MODELS), default="rayleigh", help="lateral damping model (default rayleigh)")
    en.add_argument("--duration", type=_positive(float, "--duration"), default=100.0, help="simulated time in s (default 100)")
    en.add_argument("--bin", type=_positive(float, "--bin"), default=10.0,
                    help="length of the windows after the first contact in s (default 10)")
    en.add_argument("--modes", type=_positive(int, "--modes"), default=None, help="modes of the reduced model (default analysis.reduced_modes)")
    en.add_argument("--mesh", default="4n", help="Table 5.2 mesh (default 4n)")
    en.add_argument("--config", default=None, help="model parameter file (default config/model.yaml)")
    en.add_argument("--json", action="store_true", help="print one JSON object: first_contact_s and the windows")
    en.set_defaults(func=_energy)

    mc = sub.add_parser("mechanisms", help="classify the map's contact and backward whirl by locking the torsion",
                        description="Re-run every point of a dynamic map that touches the wall or whirls backward with "
                                    "the torsion locked, and classify it: stick-slip-driven, resonance-driven or other "
                                    "(issue 38; drillstring.mechanisms).")
    mc.add_argument("--damping", choices=list(MODELS), default="rayleigh", help="lateral damping model (default rayleigh)")
    mc.add_argument("--profile", default="quick", help="workflow profile with the map's grid and duration (default quick)")
    mc.add_argument("--map", default=None, help="the map file of the free runs (drillstring map); run here when left out")
    mc.add_argument("--wob", type=_positive(float, "--wob"), nargs="+", default=None,
                    help="weights on bit in kN (default: the profile's maps.wob)")
    mc.add_argument("--rpm", type=_positive(float, "--rpm"), nargs="+", default=None,
                    help="top-drive speeds in rpm (default: the profile's maps.rpm)")
    mc.add_argument("--duration", type=_positive(float, "--duration"), default=None,
                    help="simulated time in s (default: the profile's maps.duration)")
    mc.add_argument("--no-wall-skip", action="store_true", help="skip the runs without the wall (no impact_severity)")
    mc.add_argument("--out", default=None, help="result file (default drillstring-out/<profile>/mechanisms_<damping>.json)")
    mc.add_argument("--config", default=None, help="model parameter file (default config/model.yaml)")
    mc.add_argument("--quiet", action="store_true", help="no progress lines")
    mc.set_defaults(func=_mechanisms)
    return p


def main(argv=None) -> int:
    warnings.formatwarning = one_line_warning
    args = build_parser().parse_args(argv)
    if sys.stdout is None:  # started with standard output closed (``drillstring modal >&-``)
        print("drillstring: error: cannot write the output: standard output is closed (redirect it to a file, "
              "or to /dev/null to discard it)", file=sys.stderr)
        return 4
    try:
        rc = args.func(args)
        sys.stdout.flush()  # a full disk shows here, not at exit as an ignored exception
        return rc
    except BrokenPipeError:
        # the reader went away (``drillstring modal | head``): stop quietly, as the Python docs advise
        import os

        devnull = os.open(os.devnull, os.O_WRONLY)
        os.dup2(devnull, sys.stdout.fileno())
        return 1
    except ConfigError as exc:
        print(f"drillstring: error: {exc}", file=sys.stderr)
        return 2
    except OSError as exc:  # e.g. standard output on a full disk (> /dev/full)
        where = f" ({exc.filename})" if getattr(exc, "filename", None) else ""
        print(f"drillstring: error: cannot write the output{where}: {exc.strerror or exc}", file=sys.stderr)
        return 4
    except (ValueError, RuntimeError) as exc:  # StabilityError, DivergenceError
        print(f"drillstring: error: {exc}", file=sys.stderr)
        return 3


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
