"""Build the reproduction report: numbers from the results, then Typst to PDF.

``python -m drillstring.manuscript --profile paper --inputs ROLE=PATH ... --numbers
manuscript/build/paper/numbers.json --figures figures/paper --out manuscript/build/paper/reproduction.pdf``

The workflow (rule ``manuscript``) passes every file; the Typst source reads the numbers and the
figures from the paths it is given (``sys.inputs``), relative to the Typst root, the deepest folder that
holds the source, the numbers and the figures.
"""

from __future__ import annotations

import os
import sys
from pathlib import Path

from .config import ConfigError, OneLineParser
from .provenance import atomic_path
from .results.files import write_json
from .report import add_input_arguments, collect_from_arguments

SOURCE = Path("manuscript") / "main.typ"


def build(data: dict, numbers: Path, figures: Path, out: Path, source: Path = SOURCE) -> Path:
    """Write the report's numbers ``data`` (:func:`drillstring.report.collect`) to ``numbers`` and compile
    ``source`` into the PDF ``out`` with the figures of ``figures``."""
    import typst

    source, numbers, figures = Path(source).resolve(), Path(numbers).resolve(), Path(figures).resolve()
    if not source.is_file():
        raise ConfigError(f"--source: no such Typst file: {source}")
    if not figures.is_dir():
        raise ConfigError(f"--figures: no such folder: {figures}")
    meta = data.pop("metadata")
    write_json(numbers, data, meta)  # the stamp is its "metadata" entry, which the title block reads
    root = Path(os.path.commonpath([source.parent, numbers.parent, figures]))

    def in_root(path: Path) -> str:
        return "/" + path.relative_to(root).as_posix()

    with atomic_path(out, suffix=".pdf") as tmp:
        typst.compile(str(source), output=str(tmp), root=str(root),
                      sys_inputs={"profile": data["profile"], "numbers": in_root(numbers),
                                  "figures": in_root(figures)})
    return Path(out)


def main(argv=None) -> int:
    ap = OneLineParser(prog="drillstring.manuscript", description=__doc__.splitlines()[0])
    add_input_arguments(ap)
    ap.add_argument("--numbers", required=True, help="the numbers file to write (JSON), which the report reads")
    ap.add_argument("--figures", required=True, help="the folder of the run's figures (figures/<size>)")
    ap.add_argument("--source", default=str(SOURCE), help="the Typst source (default manuscript/main.typ)")
    ap.add_argument("--out", required=True, help="the PDF to write")
    args = ap.parse_args(argv)
    try:
        print(build(collect_from_arguments(args), Path(args.numbers), Path(args.figures), Path(args.out),
                    Path(args.source)))
    except ConfigError as exc:
        print(f"drillstring.manuscript: error: {exc}", file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
