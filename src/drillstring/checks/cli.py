"""The command line of the figure checks: check a figures folder, explain the policy, update the baselines.

``python -m drillstring.checks --profile quick`` compares every figure of ``figures/<profile>/`` with
``tests/baselines/<profile>/`` (:func:`check`); ``--explain`` prints the policy and the rule of every
quantity; ``--update`` rewrites the baselines from the current figures (:func:`update_baselines`).
"""

from __future__ import annotations

import argparse
import json
import os
import sys
from pathlib import Path

from ..provenance import atomic_path
from . import checkout_root, root
from .kinds import compare, kind_lines, leaves
from .policy import Rule, UnmatchedQuantity, describe, policy_for, table, tolerance, tolerances_text

#: numbers files of a figures folder that are not a figure's (the tables notebook's CSV index)
NOT_FIGURE_DATA = ("tables.json",)


def _figure_data(figures_dir: Path) -> list[Path]:
    """The numbers files of the figures: every ``*.json`` of the folder (``fig_*``, the identification study's,
    the torque budget's) but :data:`NOT_FIGURE_DATA`."""
    return sorted(p for p in figures_dir.glob("*.json") if p.name not in NOT_FIGURE_DATA)


def check(profile: str, figures_dir: Path | None = None, baselines_dir: Path | None = None, *,
          policy: list[Rule] | None = None) -> list[str]:
    """Problems of a figures folder against its baselines: figures without a baseline, missing or broken
    files, image sizes, and every quantity (:func:`compare`); raises :class:`UnmatchedQuantity` for a
    quantity no rule matches."""
    figures_dir = Path(figures_dir or root() / "figures" / profile)
    baselines_dir = Path(baselines_dir or root() / "tests" / "baselines" / profile)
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
        baseline, why = _json_document(bpath, ("figure", "data"))
        if why:
            problems.append(f"{name}: baseline {_shown(bpath)} {why}; regenerate it with --update")
            continue
        png, data_path = figures_dir / f"{name}.png", figures_dir / f"{name}.json"
        if not png.exists() or not data_path.exists():
            problems.append(f"{name}: figure or its data is missing in {figures_dir}")
            continue
        try:
            size = image_size(png)
        except (OSError, SyntaxError, ValueError) as exc:  # Pillow's errors for a file that is not a readable PNG
            problems.append(f"{name}: image {png} does not open ({exc})")
            continue
        if size != baseline.get("image_size"):
            problems.append(f"{name}: image size {size} px, baseline {baseline.get('image_size')}")
        data, why = _json_document(data_path, ())
        if why:
            problems.append(f"{name}: figure data {_shown(data_path)} {why}; rerun its figure")
            continue
        problems += compare(name, data, baseline, policy=policy)
    return problems


def _json_document(path: Path, keys: tuple[str, ...]) -> tuple[dict | None, str | None]:
    """A JSON object read from ``path`` with the given top-level keys, or ``(None, why not)``."""
    try:
        doc = json.loads(path.read_text(encoding="utf-8"))
    except UnicodeDecodeError:
        return None, "is not text (a JSON file is expected)"
    except json.JSONDecodeError as exc:
        return None, f"is not valid JSON (line {exc.lineno}, column {exc.colno}: {exc.msg})"
    except OSError as exc:
        return None, f"cannot be read ({exc.strerror})"
    if not isinstance(doc, dict):
        return None, f"holds a JSON {type(doc).__name__}, not an object"
    missing = [k for k in keys if k not in doc]
    if missing:
        return None, f"lacks the key(s) {missing}"
    if "data" in keys and not isinstance(doc["data"], dict):
        return None, "has a 'data' that is not an object"
    return doc, None


def image_size(path: Path) -> list[int]:
    import matplotlib.image

    img = matplotlib.image.imread(path)
    return [int(img.shape[1]), int(img.shape[0])]


def explain(profile: str, baselines_dir: Path | None = None, *, policy: list[Rule] | None = None) -> list[str]:
    """One line per quantity of the baselines: figure, quantity, kind and the reason of its rule (``NO RULE``
    and why for a quantity no rule matches).  Raises :class:`UnreadableFile` for a baseline that is not a
    JSON object with ``data``."""
    baselines_dir = Path(baselines_dir or root() / "tests" / "baselines" / profile)
    lines = []
    for bpath in sorted(baselines_dir.glob("*.json")):
        baseline, why = _json_document(bpath, ("data",))
        if why:
            raise UnreadableFile(f"baseline {_shown(bpath)} {why}; regenerate it with --update")
        for key, _ in leaves(baseline["data"]):
            try:
                rule = policy_for(bpath.stem, key, policy)
            except UnmatchedQuantity as exc:
                lines.append(f"{bpath.stem}\t{key}\tNO RULE\t{exc}")
                continue
            lines.append(f"{bpath.stem}\t{key}\t{describe(rule)}\t{rule.reason}")
    return lines


def explain_policy(policy: list[Rule] | None = None) -> list[str]:
    """The whole policy as text: the tolerances, the kinds of comparison, the figure groups and every rule."""
    return ["Figure-check policy (drillstring.checks.policy)", "", *tolerances_text(), "",
            "Kinds of comparison:", *kind_lines(), "", *table(policy)]


class UnreadableFile(RuntimeError):
    """A baseline or figure file that ``--explain`` or ``--update`` cannot use, or a baseline it cannot write:
    one line naming the file."""


class NothingToUpdate(UnreadableFile):
    """``--update`` found no figure data to make baselines from."""


def update_baselines(profile: str, figures_dir: Path | None = None,
                     baselines_dir: Path | None = None) -> list[tuple[Path, str]]:
    """Rewrite the baselines from the current figures; (path, 'new' | 'changed' | 'unchanged') per baseline.

    Every figure's data and image are read before any baseline is written: a truncated data file, a missing
    or unreadable image raises :class:`UnreadableFile` and leaves the baselines as they were."""
    figures_dir = Path(figures_dir or root() / "figures" / profile)
    out_dir = Path(baselines_dir or root() / "tests" / "baselines" / profile)
    produced = _figure_data(figures_dir) if figures_dir.is_dir() else []
    if not produced:
        raise NothingToUpdate(f"nothing to update: no figure data (fig_*.json, identification.json, ...) in {figures_dir}; "
                              f"run the workflow for profile {profile!r} first")
    documents = []
    for data_path in produced:
        data, why = _json_document(data_path, ())
        if why:
            raise UnreadableFile(f"figure data {_shown(data_path)} {why}; rerun its figure")
        png = data_path.with_suffix(".png")
        try:
            size = image_size(png)
        except (OSError, SyntaxError, ValueError) as exc:  # missing, or not a readable PNG (Pillow's errors)
            why = exc.strerror if isinstance(exc, OSError) and exc.strerror else exc
            raise UnreadableFile(f"image {_shown(png)} does not open ({why}); rerun its figure") from None
        data.pop("metadata", None)
        documents.append((data_path, {"figure": data_path.stem, "image_size": size,
                                      "tolerance": tolerance(data_path.stem), "data": data}))
    written = []
    try:
        out_dir.mkdir(parents=True, exist_ok=True)
        for data_path, doc in documents:
            out = out_dir / data_path.name
            text = json.dumps(doc, indent=1) + "\n"
            status = "new" if not out.exists() else ("unchanged" if out.read_text() == text else "changed")
            if status != "unchanged":
                with atomic_path(out) as tmp:  # an interrupted update leaves every baseline whole
                    tmp.write_text(text)
            written.append((out, status))
    except OSError as exc:
        where = exc.filename or out_dir
        raise UnreadableFile(f"cannot write the baselines in {_shown(out_dir)} ({where}: {exc.strerror or exc}); "
                             f"{len(written)} of {len(documents)} written") from None
    return written


def update(profile: str, figures_dir: Path | None = None, baselines_dir: Path | None = None) -> list[Path]:
    return [p for p, _ in update_baselines(profile, figures_dir, baselines_dir)]


def _shown(path: Path) -> str:
    try:
        return str(path.resolve().relative_to(root()))
    except ValueError:
        return os.fspath(path)


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(prog="python -m drillstring.checks",
                                 description="Compare the numbers behind each figure with the committed baselines.")
    ap.add_argument("--profile", default="quick")
    ap.add_argument("--update", action="store_true", help="rewrite the baselines from the current figures")
    ap.add_argument("--explain", action="store_true",
                    help="print the policy (every rule) and the rule of every quantity of the baselines")
    ap.add_argument("--figures-dir", type=Path, default=None, help="default: figures/<profile>")
    ap.add_argument("--baselines-dir", type=Path, default=None, help="default: tests/baselines/<profile>")
    args = ap.parse_args(argv)
    if args.explain and not args.update:
        return _print_explanation(args.profile, args.baselines_dir or root() / "tests" / "baselines" / args.profile)
    if checkout_root() is None and args.baselines_dir is None:
        print(f"drillstring.checks: the baselines live in a checkout of the repository (tests/baselines/"
              f"{args.profile}/), and this drillstring is installed from a package "
              f"({Path(__file__).resolve().parents[1]}) run outside one: run it from the checkout's root, or pass "
              f"--baselines-dir <checkout>/tests/baselines/{args.profile} (and --figures-dir "
              f"<checkout>/figures/{args.profile})", file=sys.stderr)
        return 2
    figures_dir = args.figures_dir or root() / "figures" / args.profile
    baselines_dir = args.baselines_dir or root() / "tests" / "baselines" / args.profile
    if args.update:
        try:
            written = update_baselines(args.profile, figures_dir, baselines_dir)
        except UnreadableFile as exc:
            print(f"drillstring.checks: {exc}", file=sys.stderr)
            return 2
        for p, status in written:
            print(f"baseline {_shown(p)}: {status}")
        counts = {s: sum(1 for _, t in written if t == s) for s in ("changed", "new", "unchanged")}
        stale = sorted({p.stem for p in baselines_dir.glob("*.json")} - {p.stem for p, _ in written})
        print(f"{counts['changed']} changed, {counts['new']} new, {counts['unchanged']} unchanged"
              + (f"; baselines without a figure (kept): {', '.join(stale)}" if stale else ""))
        return 0
    try:
        problems = check(args.profile, figures_dir, baselines_dir)
    except UnmatchedQuantity as exc:
        print(f"drillstring.checks: {exc}", file=sys.stderr)
        return 2
    if problems:
        print(f"FIGURE CHECKS FAILED ({len(problems)} problem(s)):", file=sys.stderr)
        for p in problems:
            print("  " + p, file=sys.stderr)
        return 1
    n = len(list(baselines_dir.glob("*.json")))
    print(f"figure checks passed: {n} figures match their baselines")
    return 0


def _print_explanation(profile: str, baselines_dir: Path) -> int:
    try:
        quantities = explain(profile, baselines_dir)
    except UnreadableFile as exc:
        print(f"drillstring.checks: {exc}", file=sys.stderr)
        return 2
    for line in explain_policy():
        print(line)
    print()
    if not any(baselines_dir.glob("*.json")):
        print(f"(no baselines in {baselines_dir}: pass --baselines-dir to see the rule of every quantity)")
        return 0
    print(f"Quantities of the baselines in {_shown(baselines_dir)} (figure, quantity, kind, reason):")
    for line in quantities:
        print(line)
    return 0
