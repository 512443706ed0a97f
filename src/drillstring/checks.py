"""Figure checks: the numbers behind every figure against committed baselines.

For each figure ``figures/<profile>/<name>.png`` the workflow also writes
``<name>.json`` with the data plotted.  This module compares every numeric value
of that data with ``tests/baselines/<profile>/<name>.json`` within a stated
tolerance, and checks that the image exists, opens and has the baseline's pixel
size.  It fails loudly, naming the figure and the quantity that moved::

    python -m drillstring.checks --profile quick            # check
    python -m drillstring.checks --profile quick --update   # regenerate the baselines

Tolerances: relative ``rtol`` and absolute ``atol`` per figure (``TOLERANCES``);
the default is tight (1e-6 relative) because the computations are deterministic
on one platform; time histories of chaotic stick-slip and impact runs get wider
tolerances as they are listed.
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[2]
DEFAULT = {"rtol": 1e-6, "atol": 1e-9}
# name prefix -> tolerance (first match wins)
TOLERANCES: dict[str, dict] = {}

SKIP_KEYS = {"metadata"}
# quantities that change from run to run without the results changing
VOLATILE = ("wall_time", "created", "code_version", "parameter_file", "elapsed")


def _leaves(node, prefix=""):
    """Yield (dotted key, value) for every leaf of a JSON document."""
    if isinstance(node, dict):
        for k, v in node.items():
            if (prefix == "" and k in SKIP_KEYS) or any(tag in str(k) for tag in VOLATILE):
                continue
            yield from _leaves(v, f"{prefix}.{k}" if prefix else str(k))
    elif isinstance(node, list) and node and all(isinstance(x, (int, float)) or x is None for x in node):
        yield prefix, np.array([np.nan if x is None else x for x in node], dtype=float)
    elif isinstance(node, list):
        for i, v in enumerate(node):
            yield from _leaves(v, f"{prefix}[{i}]")
    else:
        yield prefix, node


def _figure_data(figures_dir: Path) -> list[Path]:
    """The numbers files of the figures: every ``fig_*.json`` and the identification study's."""
    return sorted(list(figures_dir.glob("fig_*.json")) + list(figures_dir.glob("identification.json")))


def tolerance(name: str) -> dict:
    for prefix, tol in TOLERANCES.items():
        if name.startswith(prefix):
            return tol
    return DEFAULT


def image_size(path: Path) -> list[int]:
    import matplotlib.image

    img = matplotlib.image.imread(path)
    return [int(img.shape[1]), int(img.shape[0])]


def compare(name: str, data: dict, baseline: dict) -> list[str]:
    tol = tolerance(name)
    problems = []
    base = dict(_leaves(baseline.get("data", {})))
    new = dict(_leaves(data))
    for key in sorted(set(base) | set(new)):
        if key not in new:
            problems.append(f"{name}: quantity {key!r} is in the baseline but missing from the figure data")
            continue
        if key not in base:
            problems.append(f"{name}: quantity {key!r} is new (not in the baseline); regenerate the baselines")
            continue
        a, b = new[key], base[key]
        if isinstance(b, np.ndarray) or isinstance(b, (int, float)) and not isinstance(b, bool):
            a_arr, b_arr = np.atleast_1d(np.asarray(a, dtype=float)), np.atleast_1d(np.asarray(b, dtype=float))
            if a_arr.shape != b_arr.shape:
                problems.append(f"{name}: {key!r} has shape {a_arr.shape}, baseline {b_arr.shape}")
                continue
            ok = np.isclose(a_arr, b_arr, rtol=tol["rtol"], atol=tol["atol"], equal_nan=True)
            if not ok.all():
                i = int(np.flatnonzero(~ok)[0])
                problems.append(
                    f"{name}: {key!r} moved at index {i}: {a_arr[i]!r} vs baseline {b_arr[i]!r} "
                    f"({int((~ok).sum())} of {ok.size} values outside rtol={tol['rtol']}, atol={tol['atol']})"
                )
        elif a != b:
            problems.append(f"{name}: {key!r} = {a!r}, baseline {b!r}")
    return problems


def check(profile: str, figures_dir: Path | None = None, baselines_dir: Path | None = None) -> list[str]:
    figures_dir = figures_dir or ROOT / "figures" / profile
    baselines_dir = baselines_dir or ROOT / "tests" / "baselines" / profile
    problems = []
    baselines = sorted(baselines_dir.glob("*.json"))
    if not baselines:
        return [f"no baselines in {baselines_dir}; create them with python -m drillstring.checks --profile {profile} --update"]
    names = {p.stem for p in baselines}
    for produced in _figure_data(figures_dir):
        if produced.stem not in names:
            problems.append(f"{produced.stem}: figure has no baseline in {baselines_dir}")
    for bpath in baselines:
        name = bpath.stem
        baseline = json.loads(bpath.read_text())
        png, data_path = figures_dir / f"{name}.png", figures_dir / f"{name}.json"
        if not png.exists() or not data_path.exists():
            problems.append(f"{name}: figure or its data is missing in {figures_dir}")
            continue
        try:
            size = image_size(png)
        except Exception as exc:  # a broken PNG
            problems.append(f"{name}: image {png} does not open ({exc})")
            continue
        if size != baseline.get("image_size"):
            problems.append(f"{name}: image size {size} px, baseline {baseline.get('image_size')}")
        data = json.loads(data_path.read_text())
        problems += compare(name, data, baseline)
    return problems


def update(profile: str) -> list[Path]:
    figures_dir = ROOT / "figures" / profile
    out_dir = ROOT / "tests" / "baselines" / profile
    out_dir.mkdir(parents=True, exist_ok=True)
    written = []
    for data_path in _figure_data(figures_dir):
        png = data_path.with_suffix(".png")
        data = json.loads(data_path.read_text())
        data.pop("metadata", None)
        doc = {"figure": data_path.stem, "image_size": image_size(png), "tolerance": tolerance(data_path.stem),
               "data": data}
        out = out_dir / data_path.name
        out.write_text(json.dumps(doc, indent=1) + "\n")
        written.append(out)
    return written


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description="Compare the numbers behind each figure with the committed baselines.")
    ap.add_argument("--profile", default="quick")
    ap.add_argument("--update", action="store_true", help="rewrite the baselines from the current figures")
    args = ap.parse_args(argv)
    if args.update:
        for p in update(args.profile):
            print("baseline", p.relative_to(ROOT))
        return 0
    problems = check(args.profile)
    if problems:
        print(f"FIGURE CHECKS FAILED ({len(problems)} problem(s)):", file=sys.stderr)
        for p in problems:
            print("  " + p, file=sys.stderr)
        return 1
    n = len(list((ROOT / "tests" / "baselines" / args.profile).glob("*.json")))
    print(f"figure checks passed: {n} figures match their baselines")
    return 0


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
