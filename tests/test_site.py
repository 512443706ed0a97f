"""The browsable site: every link and image of the index resolves, nothing loads from the network."""

from __future__ import annotations

import base64
import json
import shutil
import subprocess
from html.parser import HTMLParser
from pathlib import Path

import numpy as np
import pytest
import yaml

from drillstring.site import build, thumbnail, verdicts_by_figure

ROOT = Path(__file__).resolve().parents[1]
MARK = (255, 0, 255)  # the axes colour of the fake figures


class _Links(HTMLParser):
    def __init__(self):
        super().__init__()
        self.links: list[str] = []

    def handle_starttag(self, tag, attrs):
        for key, value in attrs:
            if key in ("href", "src") and value:
                self.links.append(value)


def _links(path: Path) -> list[str]:
    p = _Links()
    p.feed(path.read_text())
    return p.links


@pytest.fixture(scope="module")
def fake_run(tmp_path_factory):
    """A run of size 'demo' with every notebook of the index executed (tiny notebooks, real PNGs)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import nbformat

    root = tmp_path_factory.mktemp("run")
    (root / "notebooks").mkdir()
    shutil.copy2(ROOT / "notebooks" / "index.yaml", root / "notebooks" / "index.yaml")
    index = yaml.safe_load((ROOT / "notebooks" / "index.yaml").read_text())
    index.pop("readme")
    rendered, figures = root / "rendered" / "demo", root / "figures" / "demo"
    rendered.mkdir(parents=True)
    figures.mkdir(parents=True)
    for name in index:
        nb = nbformat.v4.new_notebook()
        nb.cells = [nbformat.v4.new_markdown_cell(f"# {name}"), nbformat.v4.new_code_cell("1 + 1")]
        nb.cells[1].outputs = [nbformat.v4.new_output("execute_result", {"text/plain": "2"}, execution_count=1)]
        if name != "tables":
            # the axes in a colour no page element has (MARK), so a browser test can find the figures
            fig, ax = plt.subplots(figsize=(4, 3))
            ax.set_facecolor(np.array(MARK) / 255)
            ax.plot([0, 1], [0, 1])
            fig.savefig(figures / f"{name}.png")
            plt.close(fig)
            (figures / f"{name}.json").write_text("{}")
            png = base64.b64encode((figures / f"{name}.png").read_bytes()).decode()
            nb.cells[1].outputs.append(nbformat.v4.new_output("display_data", {"image/png": png}))
        nbformat.write(nb, rendered / f"{name}.ipynb")
    (figures / "table_4_1.csv").write_text("a,b\n1,2\n")
    build_dir = root / "manuscript" / "build" / "demo"
    build_dir.mkdir(parents=True)
    rows = [{"claim": "c220_40", "dissertation": "S = 1.328 (severe), forward whirl", "ours": "1.33",
             "verdict": "agrees", "reason": "every part holds", "where": "Sec. 5.3.1",
             "figures": ["fig_5_8_bit_speed_cases"], "used_for": "identification"},
            {"claim": "c220_60", "dissertation": "stick-slip, then impact", "ours": "not severe",
             "verdict": "differs", "reason": "fails: severe before the first impact", "where": "Secs. 5.2, 5.3.2",
             "figures": ["fig_5_7_complete_vs_simplified_220kN_60rpm", "fig_5_13_damping_models_220kN_60rpm"],
             "used_for": None},
            {"claim": "c160_105", "dissertation": "S = 0.634", "ours": "0.06", "verdict": "agrees in kind, differs in value",
             "reason": "value outside [0.5072, 0.7608]", "where": "Sec. 5.3.1",
             "figures": ["fig_5_8_bit_speed_cases"], "used_for": None}]
    (build_dir / "numbers.json").write_text(json.dumps({"metadata": {"code_version": "abc"}, "rows": rows}))
    (build_dir / "reproduction.pdf").write_bytes(b"%PDF-1.4\n")
    return root, index


def test_every_link_and_image_of_the_site_resolves(fake_run):
    root, index = fake_run
    out = build("demo", root / "site" / "demo", root=root)
    pages = [out / "index.html", *sorted((out / "notebooks").glob("*.html"))]
    assert len(pages) == len(index) + 1
    for page in pages:
        for link in _links(page):
            assert not link.startswith(("http:", "https:", "//")), (page.name, link)  # offline
            if link.startswith(("#", "data:")):
                continue
            assert (page.parent / link).resolve().is_file(), (page.name, link)
    html = (out / "index.html").read_text()
    for name, entry in index.items():
        assert f'id="{name}"' in html and entry["caption"].split()[0] in html
    assert html.count('class="card"') == len(index)


def test_verdicts_come_from_the_report_rows(fake_run):
    root, index = fake_run
    html = (build("demo", root / "site" / "v", root=root) / "index.html").read_text()
    card_58 = html.split('id="fig_5_8_bit_speed_cases"')[1].split('class="card"')[0]
    assert '<p class="verdict agrees">c220_40: <b>agrees</b>' in card_58
    assert '<p class="verdict kind">c160_105: <b>agrees in kind, differs in value</b>' in card_58
    assert "value outside [0.5072, 0.7608]" in card_58  # the reason of the verdict
    for name in ("fig_5_7_complete_vs_simplified_220kN_60rpm", "fig_5_13_damping_models_220kN_60rpm"):
        card = html.split(f'id="{name}"')[1].split('class="card"')[0]
        assert "<b>differs</b>" in card and "fails: severe before the first impact" in card
    assert "identification" in index  # the claims used to choose the stabilizers show on the study's card
    card = html.split('id="identification"')[1].split('class="card"')[0]
    assert "c220_40: <b>agrees</b>" in card and "c160_105" not in card
    card_54 = html.split('id="fig_5_4_mac"')[1].split('class="card"')[0]
    assert "verdict" not in card_54


def test_the_verdicts_of_a_figure_are_the_rows_naming_it():
    rows = [{"where": "Sec. 5.1", "claim": "c", "verdict": "v", "figures": ["fig_5_4_mac", "fig_not_built"]},
            {"where": "Sec. 5.3.1", "claim": "d", "verdict": "v", "figures": [], "used_for": "identification"}]
    index = {"fig_5_4_mac": {"number": "Fig. 5.4"}, "fig_mc_convergence": {"number": "Sec. 5.4"}}
    assert verdicts_by_figure(rows, index) == {"fig_5_4_mac": [rows[0]]}
    index["identification"] = {"number": "identification"}
    assert verdicts_by_figure(rows, index)["identification"] == [rows[1]]


def test_missing_notebook_leaves_no_half_written_site(fake_run, tmp_path):
    root, index = fake_run
    broken = tmp_path / "r"
    shutil.copytree(root, broken)
    shutil.rmtree(broken / "site", ignore_errors=True)
    (broken / "rendered" / "demo" / "fig_5_4_mac.ipynb").unlink()
    with pytest.raises(FileNotFoundError, match="fig_5_4_mac"):
        build("demo", broken / "site" / "demo", root=broken)
    assert not (broken / "site" / "demo").exists() and not list((broken / "site").glob(".demo.*"))  # nothing left


def test_thumbnail_is_small_and_keeps_the_aspect(fake_run, tmp_path):
    from PIL import Image

    root, _ = fake_run
    src = root / "figures" / "demo" / "fig_5_2_natural_frequencies.png"
    out = thumbnail(src, tmp_path / "t.png", width=200)
    with Image.open(src) as a, Image.open(out) as b:
        assert b.width == 200 and abs(b.height / b.width - a.height / a.width) < 0.01


BROWSERS = ("chromium-headless-shell", "chromium", "chromium-browser")  # Debian's packages, headless first


def _browser() -> str | None:
    return next((shutil.which(c) for c in BROWSERS if shutil.which(c)), None)


def _screenshot(exe: str, url: str, shot: Path) -> np.ndarray:
    proc = subprocess.run([exe, "--headless", "--no-sandbox", "--disable-gpu", "--hide-scrollbars",
                           f"--screenshot={shot}", "--window-size=1200,900", url],
                          capture_output=True, text=True, timeout=120)
    assert shot.is_file(), f"{exe} wrote no screenshot (exit {proc.returncode}): {proc.stderr[-1500:]}"
    from PIL import Image

    with Image.open(shot) as img:
        return np.asarray(img.convert("RGB")).astype(int)


def _figure_regions(pixels: np.ndarray) -> list[tuple[int, int]]:
    """(width, height) in pixels of every connected region drawn in the fake figures' axes colour."""
    import scipy.ndimage

    r, g, b = (pixels[..., k] for k in range(3))
    marked = (abs(r - MARK[0]) < 40) & (abs(g - MARK[1]) < 40) & (abs(b - MARK[2]) < 40)
    labels, n = scipy.ndimage.label(marked)
    boxes = scipy.ndimage.find_objects(labels)
    return [(box[1].stop - box[1].start, box[0].stop - box[0].start) for box in boxes]


@pytest.mark.skipif(_browser() is None,
                    reason="no headless Chromium: install Debian's chromium-headless-shell (.ci/run does, as root)")
def test_index_and_a_notebook_page_render_with_their_figures_in_headless_chromium(fake_run, tmp_path):
    root, index = fake_run
    out = build("demo", root / "site" / "shot", root=root)
    exe = _browser()
    pages = {"index": out / "index.html", "notebook": out / "notebooks" / f"{next(n for n in index if n != 'tables')}.html"}
    for what, page in pages.items():
        pixels = _screenshot(exe, page.as_uri(), tmp_path / f"{what}.png")
        grey = pixels.mean(axis=2)
        assert grey.std() > 5 and len(np.unique(grey)) > 10, f"{what}: a blank page"  # text and figures drawn
        figures = [(w, h) for w, h in _figure_regions(pixels) if w >= 100 and h >= 60]
        # a loaded figure shows its axes as a region of at least 100 x 60 px (a broken image shows none)
        assert figures, f"{what}: no figure-sized region in the screenshot (regions: {_figure_regions(pixels)[:10]})"
        if what == "index":
            assert len(figures) >= 2, f"index: {len(figures)} figure(s) visible, the first row has more"
