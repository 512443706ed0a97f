"""Placeholders in prose (drillstring.prose): filled from the run's values, a missing value an error that
names the key and the file, and generated blocks refreshed in place."""

from __future__ import annotations

import json

import numpy as np
import pytest

from drillstring import figures, prose

VALUES = {
    "claims": {"models_c100_80": {"model 3 has the lowest radial amplitude": {"rayleigh": 0.5812, "polynomial": 0.4871}},
               "whirl_extent_model1": 3.5712, "pmap_impact_severe": None},
    "verdicts": {"models_c100_80": "agrees"},
    "figure": {"summary": {0.5: {"max_gap_at_hz": 0.6412}, "severe": {"never": 114.0}}, "rpm": [40.0, 80.0]},
}


def test_a_placeholder_takes_the_value_at_its_path_in_the_format_it_names():
    text = ("model 3: {{ claims.models_c100_80.model 3 has the lowest radial amplitude.polynomial | .2f }} "
            "({{ verdicts.models_c100_80 }}); {{ figure.summary.severe.never | d }} never; "
            "{{ claims.whirl_extent_model1 | .3g }} Hz; gap at {{ figure.summary.0.5.max_gap_at_hz|.2f }} Hz; "
            "{{ figure.rpm.1 | .0f }} rpm; "
            "share {{ claims.models_c100_80.model 3 has the lowest radial amplitude.rayleigh | .1% }}")
    assert prose.fill(text, VALUES, "here") == ("model 3: 0.49 (agrees); 114 never; 3.57 Hz; gap at 0.64 Hz; 80 rpm; "
                                                "share 58.1 %")


def test_a_quantity_the_run_did_not_compute_prints_as_not_available():
    assert prose.fill("{{ claims.pmap_impact_severe.some part | .3f }}", VALUES, "here") == "n/a"


def test_a_missing_key_names_the_placeholder_the_key_and_the_file():
    with pytest.raises(prose.ProseError) as err:
        prose.fill("x {{ claims.models_c100_80.model 3 has the lowest radial amplitude.adapted | .2f }}", VALUES,
                   "notebooks/index.yaml, fig_5_11, text 'claims'")
    message = str(err.value)
    assert message.startswith("notebooks/index.yaml, fig_5_11, text 'claims': placeholder {{ claims.models_c100_80")
    assert "no key 'adapted'" in message and "keys there: polynomial, rayleigh" in message
    with pytest.raises(prose.ProseError, match="index 5 out of range"):
        prose.fill("{{ figure.rpm.5 }}", VALUES, "f")
    with pytest.raises(prose.ProseError, match="name one element"):
        prose.fill("{{ figure.rpm | .2f }}", VALUES, "f")


def test_numbers_json_gives_the_same_claim_names_as_a_notebook():
    numbers = {"counts": {"claims": 34}, "rows": [{"claim": "c100_80", "verdict": "agrees", "value": [0.1, 0.2, 0.3]}]}
    values = prose.numbers_values(numbers)
    assert prose.fill("{{ counts.claims | d }}: {{ claims.c100_80.1 }} {{ verdicts.c100_80 }}", values, "f") == \
        "34: 0.2 agrees"


def test_generated_blocks_are_refreshed_and_a_missing_block_is_an_error():
    text = "intro\n<!-- generated: verdicts (from numbers.json) -->\nold\n<!-- end generated: verdicts -->\nend\n"
    out = prose.fill_blocks(text, {"verdicts": lambda: "| a | b |"}, "README.md")
    assert out == "intro\n<!-- generated: verdicts (from numbers.json) -->\n| a | b |\n<!-- end generated: verdicts -->\nend\n"
    assert prose.fill_blocks(out, {"verdicts": lambda: "| a | b |"}, "README.md") == out
    with pytest.raises(prose.ProseError, match="README.md: no generated block for \\['costs'\\]"):
        prose.fill_blocks(text, {"verdicts": lambda: "", "costs": lambda: ""}, "README.md")
    assert prose.fill_blocks(text, {}, "README.md") == text  # a block another tool fills is left alone
    start, end = prose.generated_spans(out)[0]
    assert out[start:end] == "| a | b |\n"


def test_a_notebook_fills_its_prose_from_its_claims_and_its_figure_numbers(monkeypatch, tmp_path):
    """FigureContext.markdown fills the placeholders of index.yaml from what the notebook saved and judged, and
    a placeholder that names nothing the notebook computed stops it with the figure and the text key."""
    job = {"figure": "fig_5_22_probability_rayleigh", "family": "probability_map", "member": {"damping": "rayleigh"},
           "text": {"claims": "never severe: {{ figure.summary.severe.never | d }}", "title": "{{ figure.nothing }}"},
           "size": "quick", "inputs": {}, "outputs": {"png": str(tmp_path / "f.png"), "data": str(tmp_path / "f.json")}}
    monkeypatch.setenv(figures.JOB_VARIABLE, json.dumps(job))
    ctx = figures.context(family="probability_map", default="fig_5_22_probability_rayleigh")
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, _ = plt.subplots()
    ctx.save(fig, {"summary": {"severe": {"never": np.int64(114)}}})
    assert ctx.markdown("claims").data == "never severe: 114"
    with pytest.raises(prose.ProseError, match=r"notebooks/index.yaml, fig_5_22_probability_rayleigh, text 'title'"
                                               r": placeholder \{\{ figure.nothing \}\}: no key 'nothing'"):
        ctx.markdown("title")


def _row(claim, verdict, provenance="dissertation", used_for=None, cls=None):
    cls = cls or ("project" if provenance == "project" else "identification" if used_for else "independent")
    return {"claim": claim, "verdict": verdict, "provenance": provenance, "used_for": used_for, "value": None,
            "class": cls}


def test_the_paper_runs_pages_are_written_from_numbers_json(tmp_path):
    """The rule readme_figures fills the generated blocks of the README and docs/identification.md from
    numbers.json: the verdict counts of each class are those of the rows (counted here by hand), the
    independent claims that do not agree are named, the study tables carry the file's values, and a page
    without its block is refused with the block's name."""
    from drillstring import site

    rows = [_row("a", "agrees"), _row("b", "differs"), _row("c", "agrees in kind, differs in value"),
            _row("d", "agrees", used_for="identification"), _row("e", "differs", used_for="identification"),
            _row("f", "agrees", provenance="project"), _row("g", "not computed"),
            _row("h", "agrees", cls="non-discriminating")]
    budget = {"wob_kN": 160.0, "rpm": 105.0, "window_s": 50.0, "S": 0.141, "target_S": 0.634, "needed_scale": 4.04,
              "needed_first_mode_Nm": 1170.0, "linear_first_mode_ratio": 1.22,
              "means_Nm": {"contact": -652.0, "bit": -4379.0, "unbalance": -124.0},
              "contact_band_rms_Nm": {"first_torsional_mode": 294.0, "driven": 1886.0, "step_scale": 26438.0},
              "linear_driven_ratio": {"contact_and_unbalance": 0.97, "contact": 0.40, "unbalance": 0.98}}
    doc = {"profile": "paper", "metadata": {"created": "2026-12-24T08:00:00+00:00", "code_version": "abc1234"},
           "rows": rows, "maps": {"rayleigh": {"severe_fraction": 0.059, "points": 441, "contact_fraction": 0.317,
                                               "share_of_severe_points_in_corner": 0.92}},
           "identification": {"tied": ["junctions-k7", "junctions-k8"], "candidates": 12, "best_agrees": 4, "claims": 6,
                              "best_in_kind": 5, "tie_break": "least_stiff", "best": "junctions-k7",
                              "table": [{"candidate": "junctions-k7", "agrees": 4, "in_kind": 5, "c100_80": "agrees"}]},
           "torque_budget": {"c160_105": budget},
           "sensitivity": [{"candidate": "default", "agrees": 4, "in_kind": 5, "S_c160_105": [0.061, 0.081],
                            "S_c220_60": [0.084, 0.084], "contact_mode1_Nm_c160_105": 294.0,
                            "contact_mode1_Nm_c220_60": 320.0}]}
    numbers = tmp_path / "numbers.json"
    numbers.write_text(json.dumps(doc))
    (tmp_path / "docs").mkdir()
    blocks = {"README.md": ["verdicts"], "docs/identification.md": ["rest", "identification", "torque-budget",
                                                                     "sensitivity"]}
    for page, names in blocks.items():
        (tmp_path / page).write_text("".join(f"<!-- generated: {n} (x) -->\nold\n<!-- end generated: {n} -->\n"
                                             for n in names))
    assert site.main(["--pages", str(tmp_path), "--numbers", str(numbers)]) == 0
    text = (tmp_path / "README.md").read_text()
    assert "The `paper` run of 2026-12-24 (code abc1234) judges 8 claims" in text
    assert "| independent, discriminating claims of the dissertation (4) | 1 | 1 | 1 | 1 |" in text
    assert "| claims of the dissertation that cannot discriminate (1) | 1 | 0 | 0 | 0 |" in text
    assert "| claims used to identify an open value (2) | 1 | 0 | 1 | 0 |" in text
    assert "| checks of ours (`provenance: project`) (1) | 1 | 0 | 0 | 0 |" in text
    assert "do not agree: `b`, `c`, `g`." in text and "old" not in text
    ident = (tmp_path / "docs" / "identification.md").read_text()
    assert "severe at 5.9 % of its 441 points (92 % of them in the stick-slip corner) and touches the wall at 31.7 %" in ident
    assert "(`junctions-k7`, `junctions-k8`) agree with 4 of the 6 claims" in ident
    assert "| `junctions-k7` | 4 | 5 | agrees |" in ident
    assert "| mean torque: contact / bit / unbalance (N m) | -652 / -4,379 / -124 |" in ident
    assert "4.0 × today's (1.17 kN m near the first mode), for S = 0.634" in ident
    assert "| `default` | 4 (5) | 0.061–0.081 | 0.084 | 294 / 320 |" in ident
    (tmp_path / "README.md").write_text("# no block\n")
    assert site.main(["--pages", str(tmp_path), "--numbers", str(numbers)]) == 2
    (tmp_path / "README.md").write_text("<!-- generated: verdicts (x) -->\n<!-- end generated: verdicts -->\n")
    del doc["torque_budget"]
    with pytest.raises(prose.ProseError, match=r"docs/identification.md, generated block 'torque-budget': .*numbers.json "
                                               r"has no key 'torque_budget'"):
        site.refresh_pages(tmp_path, doc, str(numbers))
