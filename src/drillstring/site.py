"""A static, offline HTML view of one run: every figure, its caption, verdict, notebook and data.

``python -m drillstring.site --size paper --out site/paper`` reads

* ``notebooks/index.yaml`` — the dissertation's number, a caption and the chapter of each notebook;
* ``rendered/<size>/<notebook>.ipynb`` — the executed notebooks (converted to HTML pages);
* ``figures/<size>/<figure>.png`` and ``.json`` — the figures and the numbers drawn;
* ``manuscript/build/<size>/numbers.json`` — the claims and verdicts of the reproduction report
  (``drillstring.report.collect``), so the site and the manuscript show one verdict per claim;

and writes ``index.html``, ``notebooks/*.html``, ``figures/*`` and ``data/*`` into a fresh folder that
replaces ``--out`` only when complete.  No page loads anything from the network: notebook pages use
nbconvert's ``basic`` template (no scripts; images are embedded in the outputs) inside our own page.
"""

from __future__ import annotations

import argparse
import html
import json
import shutil
import sys
import tempfile
from pathlib import Path

import yaml

__all__ = ["build", "thumbnail", "verdicts_by_figure"]

STYLE = """
body{font-family:system-ui,-apple-system,"Segoe UI",sans-serif;margin:2rem auto;max-width:72rem;padding:0 1rem;color:#222}
h1{font-size:1.5rem} h2{font-size:1.15rem;margin-top:2rem;border-bottom:1px solid #ddd}
.grid{display:grid;grid-template-columns:repeat(auto-fill,minmax(20rem,1fr));gap:1rem}
.card{border:1px solid #ddd;border-radius:6px;padding:.6rem}
.card img{width:100%;height:auto;border:1px solid #eee}
.num{font-weight:600} .cap{font-size:.92rem;margin:.3rem 0}
.verdict{font-size:.85rem;margin:.2rem 0;padding:.15rem .35rem;border-radius:3px;background:#f3f3f3}
.agrees{background:#e6f4e6} .kind{background:#fdf5dc} .differs{background:#fbeaea}
.links a{font-size:.85rem;margin-right:.8rem}
pre{white-space:pre-wrap} .jp-InputPrompt,.jp-OutputPrompt{display:none}
"""


def verdicts_by_figure(rows, index: dict) -> dict[str, list[dict]]:
    """The claim rows (:func:`drillstring.report.claim_table`) of each figure of ``index``: those that name
    it among their ``figures``, and every claim the stabilizer study used for its ``identification`` card."""
    out: dict[str, list[dict]] = {}
    for row in rows:
        names = {name for name in row.get("figures", ()) if name in index}
        if row.get("used_for") == "identification" and "identification" in index:
            names.add("identification")
        for name in sorted(names):
            out.setdefault(name, []).append(row)
    return out


def _page(title: str, body: str) -> str:
    return (f"<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>{html.escape(title)}</title>"
            f"<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\"><style>{STYLE}</style></head>"
            f"<body>\n{body}\n</body></html>\n")


def _notebook_html(path: Path, title: str) -> str:
    import nbformat
    from nbconvert import HTMLExporter

    exporter = HTMLExporter(template_name="basic")
    exporter.exclude_input_prompt = True
    exporter.exclude_output_prompt = True
    body, _ = exporter.from_notebook_node(nbformat.read(path, as_version=4))
    return _page(title, f"<p><a href=\"../index.html\">&larr; all figures</a></p>\n{body}")


def _verdict_class(verdict: str) -> str:
    from .claims import AGREES, DIFFERS, KIND_ONLY

    return {AGREES: "agrees", KIND_ONLY: "kind", DIFFERS: "differs"}.get(verdict, "")


def build(size: str, out: Path, root: Path | None = None) -> Path:
    """Write the site of the run ``size`` to ``out`` (replaced atomically when complete)."""
    root = Path(root) if root is not None else Path.cwd()
    index = yaml.safe_load((root / "notebooks" / "index.yaml").read_text())
    index.pop("readme", None)
    rendered, figures = root / "rendered" / size, root / "figures" / size
    numbers_path = root / "manuscript" / "build" / size / "numbers.json"
    numbers = json.loads(numbers_path.read_text()) if numbers_path.exists() else {"rows": []}
    verdicts = verdicts_by_figure(numbers.get("rows", []), index)
    meta = numbers.get("metadata", {})

    out = Path(out)
    out.parent.mkdir(parents=True, exist_ok=True)
    tmp = Path(tempfile.mkdtemp(prefix=f".{out.name}.", dir=out.parent))
    try:
        for sub in ("notebooks", "figures", "data"):
            (tmp / sub).mkdir()
        chapters: dict[str, list[str]] = {}
        for name, entry in index.items():
            notebook = rendered / f"{name}.ipynb"
            if not notebook.exists():
                raise FileNotFoundError(f"{notebook}: the executed notebook of {name} is missing (run the workflow)")
            title = f"{entry['number']} — {entry['caption']}"
            (tmp / "notebooks" / f"{name}.html").write_text(_notebook_html(notebook, title))
            links = [f"<a href=\"notebooks/{name}.html\">notebook</a>"]
            png = figures / f"{name}.png"
            img = ""
            if png.exists():
                shutil.copy2(png, tmp / "figures" / png.name)
                img = (f"<a href=\"figures/{png.name}\"><img src=\"figures/{png.name}\" loading=\"lazy\" "
                       f"alt=\"{html.escape(entry['number'])}\"></a>")
            data_files = sorted(figures.glob(f"{name}.json")) + sorted(figures.glob(f"{name}_*.csv"))
            if name == "tables":
                data_files = sorted(figures.glob("table_*.csv")) + sorted(figures.glob("tables.json"))
            for f in data_files:
                shutil.copy2(f, tmp / "data" / f.name)
                links.append(f"<a href=\"data/{f.name}\">{f.name}</a>")
            rows = "".join(
                f"<p class=\"verdict {_verdict_class(r['verdict'])}\">{html.escape(r['claim'])}: "
                f"<b>{html.escape(r['verdict'])}</b> (dissertation {html.escape(str(r['dissertation']))}; "
                f"ours {html.escape(str(r['ours']))}; {html.escape(str(r.get('reason', '')))})</p>"
                for r in verdicts.get(name, []))
            card = (f"<div class=\"card\" id=\"{name}\">{img}<p class=\"num\">{html.escape(entry['number'])}</p>"
                    f"<p class=\"cap\">{html.escape(entry['caption'])}</p>{rows}"
                    f"<p class=\"links\">{' '.join(links)}</p></div>")
            chapters.setdefault(entry.get("chapter", "Other"), []).append(card)
        pdf = root / "manuscript" / "build" / size / "reproduction.pdf"
        report_link = ""
        if pdf.exists():
            shutil.copy2(pdf, tmp / "reproduction.pdf")
            report_link = "<p><a href=\"reproduction.pdf\">The reproduction report (PDF)</a></p>"
        stamp = " · ".join(f"{k} {html.escape(str(meta[k]))}" for k in ("code_version", "parameter_hash",
                                                                           "parameter_file", "created") if k in meta)
        body = [f"<h1>Drill-string reproduction — figures of the {html.escape(size)} run</h1>",
                f"<p>{stamp}</p>" if stamp else "", report_link]
        for chapter, cards in chapters.items():
            body.append(f"<h2>{html.escape(chapter)}</h2><div class=\"grid\">{''.join(cards)}</div>")
        (tmp / "index.html").write_text(_page(f"Drill-string reproduction ({size})", "\n".join(body)))
        if out.exists():
            shutil.rmtree(out)
        tmp.rename(out)
    except BaseException:
        shutil.rmtree(tmp, ignore_errors=True)
        raise
    return out


def thumbnail(src: Path, dst: Path, width: int = 640) -> Path:
    """A small copy of a figure for the README (``width`` px wide, PNG), written atomically."""
    from PIL import Image

    from .provenance import atomic_path

    with Image.open(src) as img:
        img = img.convert("RGB")
        height = round(img.height * width / img.width)
        small = img.resize((width, height), Image.LANCZOS)
        with atomic_path(dst, suffix=".png") as tmp:
            small.save(tmp, format="PNG", optimize=True)
    return Path(dst)


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--size", default="paper", help="the workflow size whose run the site shows (default paper)")
    ap.add_argument("--out", default=None, help="output folder (default site/<size>)")
    ap.add_argument("--thumbnails", nargs="+", metavar="SRC:DST", default=None,
                    help="instead of the site, write small copies SRC -> DST of figures (the README's)")
    args = ap.parse_args(argv)
    if args.thumbnails:
        for pair in args.thumbnails:
            src, dst = pair.split(":", 1)
            print(thumbnail(Path(src), Path(dst)))
        return 0
    try:
        print(build(args.size, Path(args.out) if args.out else Path("site") / args.size))
    except FileNotFoundError as exc:
        print(f"drillstring.site: error: {exc}", file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
