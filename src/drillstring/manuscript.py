"""Build the reproduction report: numbers from the results, then Typst to PDF.

``python -m drillstring.manuscript --profile paper --out manuscript/build/paper/reproduction.pdf``
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from .config import ConfigError
from .provenance import atomic_path, write_json
from .report import ROOT, collect


def build(profile: str, out: Path, model=None) -> Path:
    import typst

    data = collect(profile, model)
    profile = data["profile"]  # the size name, also when a profile file was given
    meta = data.pop("metadata")
    numbers = ROOT / "manuscript" / "build" / profile / "numbers.json"
    write_json(numbers, data, meta)  # the stamp is its "metadata" entry, which the title block reads
    with atomic_path(out, suffix=".pdf") as tmp:
        typst.compile(str(ROOT / "manuscript" / "main.typ"), output=str(tmp), root=str(ROOT),
                      sys_inputs={"profile": profile})
    return out


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--profile", default="paper", help="workflow size whose results the report shows")
    ap.add_argument("--config", default=None, help="model parameter file of the run (default config/model.yaml)")
    ap.add_argument("--out", default=None)
    args = ap.parse_args(argv)
    name = Path(args.profile).stem if Path(args.profile).suffix in (".yaml", ".yml") else args.profile
    out = Path(args.out) if args.out else ROOT / "manuscript" / "build" / name / "reproduction.pdf"
    try:
        print(build(args.profile, out, args.config))
    except ConfigError as exc:
        print(f"drillstring.manuscript: error: {exc}", file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
