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

from .results.layout import Layout

__all__ = ["PAGES", "build", "readme_verdicts", "refresh_pages", "thumbnail", "verdicts_by_figure"]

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


def _claims_section(numbers: dict) -> str:
    """The verdicts by class and the root-cause tree (cause -> the claims it explains) of the report."""
    from .claims import VOCABULARY

    by_class = numbers.get("counts", {}).get("by_class")
    if not by_class:
        return ""
    head = "".join(f"<th>{html.escape(h)}</th>" for h in ("class", "claims", *VOCABULARY))
    body = "".join("<tr><td>" + html.escape(cls) + "</td>" + "".join(f"<td>{c.get(k, 0)}</td>" for k in
                   ("claims", *VOCABULARY)) + "</tr>" for cls, c in by_class.items())
    out = [f"<h2>Claims by class</h2><table><tr>{head}</tr>{body}</table>"]
    tree = numbers.get("root_causes") or {}
    items = []
    for rid, rc in tree.get("causes", {}).items():
        claims_ = "".join(f"<li class=\"{_verdict_class(c['verdict'])}\">{html.escape(c['claim'])}: "
                          f"{html.escape(c['verdict'])}</li>" for c in rc["claims"])
        items.append(f"<li><b>{html.escape(rid)}</b>: {html.escape(rc['finding'])} <i>(evidence: "
                     f"{html.escape(rc['evidence']['computation'])})</i><ul>{claims_}</ul></li>")
    if items:
        out.append(f"<h2>Why claims differ</h2><ul class=\"causes\">{''.join(items)}</ul>")
    if tree.get("unexplained"):
        out.append("<p>Differing without a root cause yet: " + html.escape(", ".join(tree["unexplained"])) + "</p>")
    return "".join(out)


def build(size: str, out: Path, root: Path | None = None) -> Path:
    """Write the site of the run ``size`` to ``out`` (replaced atomically when complete)."""
    root = Path(root) if root is not None else Path.cwd()
    index = yaml.safe_load((root / "notebooks" / "index.yaml").read_text())
    index.pop("readme", None)
    run = Layout(size, root)  # the run's folders (drillstring.results.Layout)
    rendered, figures = run.rendered, run.figures
    numbers_path = run.manuscript / "numbers.json"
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
        pdf = run.manuscript / "reproduction.pdf"
        report_link = ""
        if pdf.exists():
            shutil.copy2(pdf, tmp / "reproduction.pdf")
            report_link = "<p><a href=\"reproduction.pdf\">The reproduction report (PDF)</a></p>"
        stamp = " · ".join(f"{k} {html.escape(str(meta[k]))}" for k in ("code_version", "parameter_hash",
                                                                           "parameter_file", "created") if k in meta)
        body = [f"<h1>Drill-string reproduction — figures of the {html.escape(size)} run</h1>",
                f"<p>{stamp}</p>" if stamp else "", report_link, _claims_section(numbers)]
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


#: the README's label of each class of :func:`drillstring.claims.claim_class`, in the order it counts them
_CLASS_LABELS = {"independent": "independent, discriminating claims of the dissertation",
                 "non-discriminating": "claims of the dissertation that cannot discriminate",
                 "identification": "claims used to identify an open value",
                 "project": "checks of ours (`provenance: project`)"}


def readme_verdicts(numbers: dict) -> str:
    """The README's verdict summary, from the report's ``numbers.json``: how many claims of each class
    (:func:`drillstring.claims.claim_class`, the report's ``class`` of a row) agree, agree in kind only,
    differ or were not computed, and which run it counts."""
    from .claims import CLASSES, VOCABULARY

    rows, meta = numbers["rows"], numbers.get("metadata", {})
    lines = [f"The `{numbers.get('profile', '?')}` run of {str(meta.get('created', '?'))[:10]} (code "
             f"{meta.get('code_version', '?')}) judges {len(rows)} claims (`config/claims.yaml`):", "",
             "| claims | " + " | ".join(VOCABULARY) + " |", "|---|" + "---|" * len(VOCABULARY)]
    for cls in CLASSES:
        chosen = [r for r in rows if r["class"] == cls]
        lines.append(f"| {_CLASS_LABELS[cls]} ({len(chosen)}) | " + " | ".join(str(sum(r["verdict"] == v for r in chosen))
                                                                        for v in VOCABULARY) + " |")
    differ = sorted(r["claim"] for r in rows if r["class"] == "independent" and r["verdict"] != VOCABULARY[0])
    if differ:
        lines += ["", "Independent claims that do not agree: " + ", ".join(f"`{c}`" for c in differ) + "."]
    return "\n".join(lines)


def _range(pair) -> str:
    lo, hi = pair
    return f"{lo:.3f}" if abs(hi - lo) < 5e-4 else f"{lo:.3f}–{hi:.3f}"


def _run_line(numbers: dict) -> str:
    meta = numbers.get("metadata", {})
    return (f"The `{numbers.get('profile', '?')}` run of {str(meta.get('created', '?'))[:10]} "
            f"(code {meta.get('code_version', '?')}):")


def identification_table(numbers: dict) -> str:
    """docs/identification.md: the candidates of the stabilizer study, their counts and verdicts."""
    ident = numbers["identification"]
    claims = [k for k in ident["table"][0] if k not in ("candidate", "agrees", "in_kind")]
    lines = [f"{_run_line(numbers)} the best of the {ident['candidates']} candidates "
             f"({', '.join(f'`{c}`' for c in ident['tied'])}) agree with {ident['best_agrees']} of the "
             f"{ident['claims']} claims in kind and value and with {ident['best_in_kind']} in kind; the rule "
             f"`{ident['tie_break']}` picks `{ident['best']}`.", "",
             "| candidate | agree | in kind | " + " | ".join(f"`{c}`" for c in claims) + " |",
             "|---|---|---|" + "---|" * len(claims)]
    for row in ident["table"]:
        lines.append(f"| `{row['candidate']}` | {row['agrees']} | {row['in_kind']} | "
                     + " | ".join(str(row[c]) for c in claims) + " |")
    return "\n".join(lines)


def torque_budget_table(numbers: dict) -> str:
    """docs/identification.md: the torques of the two contact cases and the linear check."""
    budget = numbers["torque_budget"]
    cases = list(budget)
    head = " | ".join(f"({budget[c]['wob_kN']:g} kN, {budget[c]['rpm']:g} rpm)" for c in cases)

    def cells(fmt) -> str:
        return " | ".join(fmt(budget[c]) for c in cases)

    def needed(b) -> str:
        if b["needed_scale"] is None:
            return f"n/a, for S = {b['target_S']:g}"
        return (f"{b['needed_scale']:.1f} × today's ({b['needed_first_mode_Nm'] / 1e3:.2f} kN m near the first "
                f"mode), for S = {b['target_S']:g}")

    m, r, lin = "means_Nm", "contact_band_rms_Nm", "linear_driven_ratio"
    return "\n".join([
        f"{_run_line(numbers)} the last {budget[cases[0]]['window_s']:.0f} s of each run.", "",
        f"| | {head} |", "|---|" + "---|" * len(cases),
        "| mean torque: contact / bit / unbalance (N m) | "
        + cells(lambda b: f"{b[m]['contact']:,.0f} / {b[m]['bit']:,.0f} / {b[m]['unbalance']:,.0f}") + " |",
        "| contact torque fluctuation (RMS, N m): near the first torsional mode / driven band / step scale | "
        + cells(lambda b: f"{b[r]['first_torsional_mode']:,.0f} / {b[r]['driven']:,.0f} / {b[r]['step_scale']:,.0f}")
        + " |",
        "| linear check, driven band: contact + unbalance / contact / unbalance, against the simulated bit speed | "
        + cells(lambda b: f"{b[lin]['contact_and_unbalance']:.2f} / {b[lin]['contact']:.2f} / {b[lin]['unbalance']:.2f}")
        + " |",
        "| linear check, first-mode band (not part of the rule) | " + cells(lambda b: f"{b['linear_first_mode_ratio']:.2f}")
        + " |",
        "| S over the window | " + cells(lambda b: f"{b['S']:.3f}") + " |",
        "| contact torque the text's S would need (linear estimate) | " + cells(needed) + " |",
    ])


def sensitivity_table(numbers: dict) -> str:
    """docs/identification.md: the candidates of the sensitivity study, their counts, S and contact torque."""
    lines = [_run_line(numbers), "",
             "| candidate | claims agreeing (in kind) | S at (160 kN, 105 rpm), ensemble range | S at (220 kN, 60 rpm) | "
             "contact torque near mode 1 (N m), 160 / 220 kN |", "|---|---|---|---|---|"]
    for row in numbers["sensitivity"]:
        lines.append(f"| `{row['candidate']}` | {row['agrees']} ({row['in_kind']}) | {_range(row['S_c160_105'])} | "
                     f"{_range(row['S_c220_60'])} | {row['contact_mode1_Nm_c160_105']:.0f} / "
                     f"{row['contact_mode1_Nm_c220_60']:.0f} |")
    return "\n".join(lines)


def rest_map_line(numbers: dict) -> str:
    """docs/identification.md: the Rayleigh map of a run that starts from rest."""
    rmap = numbers["maps"]["rayleigh"]
    corner = rmap.get("share_of_severe_points_in_corner")
    return (f"{_run_line(numbers)} the Rayleigh map is severe at {100 * rmap['severe_fraction']:.1f} % of its "
            f"{rmap['points']} points ({'n/a' if corner is None else f'{100 * corner:.0f} %'} of them in the "
            f"stick-slip corner) and touches the wall at {100 * rmap['contact_fraction']:.1f} %.")


#: the generated blocks the paper run refreshes, by page (relative to the checkout)
PAGES = {"README.md": {"verdicts": readme_verdicts},
         "docs/identification.md": {"rest": rest_map_line, "identification": identification_table,
                                    "torque-budget": torque_budget_table, "sensitivity": sensitivity_table}}


def refresh_pages(root: Path, numbers: dict, source: str = "numbers.json") -> list[str]:
    """Refresh every page of :data:`PAGES` under ``root`` from ``numbers`` (read from ``source``); the pages
    that changed.  A key the numbers lack is an error naming the page, the block, the key and ``source``."""
    from .prose import ProseError, write_filled

    def generator(page: str, name: str, make):
        def run() -> str:
            try:
                return make(numbers)
            except KeyError as exc:
                raise ProseError(f"{page}, generated block {name!r}: {source} has no key {exc}") from None
        return run

    return [page for page, blocks in PAGES.items()
            if write_filled(root / page, {name: generator(page, name, f) for name, f in blocks.items()})]


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--size", default="paper", help="the workflow size whose run the site shows (default paper)")
    ap.add_argument("--out", default=None, help="output folder (default site/<size>)")
    ap.add_argument("--thumbnails", nargs="+", metavar="SRC:DST", default=None,
                    help="instead of the site, write small copies SRC -> DST of figures (the README's)")
    ap.add_argument("--pages", type=Path, default=None, metavar="CHECKOUT",
                    help="with --numbers: refresh the generated blocks of the README and docs/identification.md "
                         "of this checkout (the run's verdicts and study tables)")
    ap.add_argument("--numbers", type=Path, default=None, help="the report's numbers.json that --pages reads")
    args = ap.parse_args(argv)
    if (args.pages is None) != (args.numbers is None):
        ap.error("--pages and --numbers go together")
    if args.pages is not None:
        from .prose import ProseError

        try:
            changed = refresh_pages(args.pages, json.loads(args.numbers.read_text()), str(args.numbers))
        except (OSError, ValueError, ProseError) as exc:
            print(f"drillstring.site: error: {exc}", file=sys.stderr)
            return 2
        print(f"refreshed from {args.numbers}: {', '.join(changed) or 'nothing changed'}")
    if args.thumbnails:
        for pair in args.thumbnails:
            src, dst = pair.split(":", 1)
            print(thumbnail(Path(src), Path(dst)))
    if args.thumbnails or args.pages is not None:
        return 0
    try:
        print(build(args.size, Path(args.out) if args.out else Path("site") / args.size))
    except FileNotFoundError as exc:
        print(f"drillstring.site: error: {exc}", file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
