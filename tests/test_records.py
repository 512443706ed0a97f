"""The array result files' layouts (drillstring.results.records): what the workflow writes and every reader reads.

The reference is the layout spelled out here key by key, as the files of the paper run hold it (a reduced file's
``<case>/<damping>/t``, ``.../bit_speed``, ``.../v_obs``, ``.../w_obs``, ``.../radial_ratio_max`` and the regime's
entries; the FRF file's ``frequency_hz``, ``<law>/deterministic`` and ``<law>/<delta>/<kind>/min|max``), so a
change of the layout on the writer's side alone, or on a reader's side alone, fails here.
"""

import numpy as np
import pytest

from drillstring import results
from drillstring.results.files import write_npz
from drillstring.results.records import SIGNALS, FrfBandFile, TimeHistoryFile


def _literal_reduced(path, rng):
    """A reduced file written with the layout's keys typed out, two runs of one case."""
    arrays, cases = {}, {}
    for law in ("rayleigh", "adapted"):
        key = f"c220_40/{law}"
        for name in ("t", "bit_speed", "v_obs", "w_obs", "radial_ratio_max"):
            arrays[f"{key}/{name}"] = rng.random(5)
        arrays[f"{key}/severity_index"] = np.array(0.7)
        arrays[f"{key}/first_contact_s"] = np.array(np.nan)
        cases[key] = {"wob_kN": 220.0, "rpm": 40.0, "damping": law, "severity_index": 0.7, "first_contact_s": None}
    arrays["modes/220"] = np.array([8, 8, 4])
    write_npz(path, metadata={"cases": cases, "duration": 5.0}, **arrays)
    return arrays, cases


def test_a_reduced_file_of_the_typed_layout_reads_back_run_by_run(tmp_path):
    arrays, cases = _literal_reduced(tmp_path / "reduced.npz", np.random.default_rng(2))
    file = TimeHistoryFile.read(tmp_path / "reduced.npz")
    assert file.keys == ["c220_40/rayleigh", "c220_40/adapted"]
    sig = file.signals("c220_40/adapted")
    assert list(sig) == list(SIGNALS)
    for name in SIGNALS:
        np.testing.assert_array_equal(sig[name], arrays[f"c220_40/adapted/{name}"])
    assert file.record("c220_40/adapted") == cases["c220_40/adapted"]
    assert file.condition("c220_40/adapted") == (220.0, 40.0)
    assert file.signals("c100_80/rayleigh") is None and file.record("c100_80/rayleigh") is None


def test_the_writer_spells_the_typed_layout():
    rng = np.random.default_rng(4)
    signals = {name: rng.random(3) for name in SIGNALS}
    out = TimeHistoryFile.run_arrays("c160_105/complete", signals, {"severity_index": 0.2, "first_contact_s": None,
                                                                     "contact_nodes": [3, 4]})
    assert sorted(out) == sorted([f"c160_105/complete/{n}" for n in ("t", "bit_speed", "v_obs", "w_obs",
                                                                      "radial_ratio_max", "severity_index",
                                                                      "first_contact_s", "contact_nodes")])
    assert np.isnan(out["c160_105/complete/first_contact_s"]) and out["c160_105/complete/contact_nodes"].dtype == float
    with pytest.raises(ValueError, match=r"no signal\(s\) \['w_obs'\]"):
        TimeHistoryFile.run_arrays("k", {n: signals[n] for n in SIGNALS if n != "w_obs"}, {})


def test_a_full_run_file_gives_its_record_and_condition(tmp_path):
    rng = np.random.default_rng(6)
    arrays = TimeHistoryFile.run_arrays("c220_40/simplified", {n: rng.random(4) for n in SIGNALS}, {"severity_index": 1.1})
    meta = {"wob_kN": 220.0, "rpm": 40.0, "regime": {"severity_index": 1.1}, "model": "simplified"}
    path = TimeHistoryFile(arrays, meta).write(tmp_path / "results" / "quick" / "full" / "c220_40_simplified.npz")
    file = TimeHistoryFile.read(path)
    assert file.keys == ["c220_40/simplified"] and file.record("c220_40/simplified") == {"severity_index": 1.1}
    assert file.condition("c220_40/simplified") == (220.0, 40.0)
    path.write_bytes(path.read_bytes()[:200])
    with pytest.raises(results.ResultFileError, match="rule time_history_full rebuilds it"):
        TimeHistoryFile.read(path)


def test_the_frf_file_of_the_typed_layout_reads_back(tmp_path):
    rng = np.random.default_rng(8)
    f = np.linspace(0.1, 5.0, 7)
    arrays = {"frequency_hz": f}
    for law in ("rayleigh", "polynomial"):
        arrays[f"{law}/deterministic"] = rng.random(7)
        for delta in (0.1, 0.3):
            for kind in ("prop", "nonprop"):
                arrays[f"{law}/{delta:g}/{kind}/min"] = rng.random(7)
                arrays[f"{law}/{delta:g}/{kind}/max"] = rng.random(7) + 1
    write_npz(tmp_path / "frf_bands.npz", metadata={"dispersions": [0.1, 0.3]}, **arrays)
    file = FrfBandFile.read(tmp_path / "frf_bands.npz")
    assert file.laws(("adapted", "polynomial", "rayleigh")) == ["polynomial", "rayleigh"]
    lo, hi = file.band("polynomial", 0.3, "nonprop")
    np.testing.assert_array_equal(lo, arrays["polynomial/0.3/nonprop/min"])
    np.testing.assert_array_equal(hi, arrays["polynomial/0.3/nonprop/max"])
    assert sorted(file.bands()) == sorted(k[:-4] for k in arrays if k.endswith("/min"))
    # written from the envelopes, the same arrays in the same order
    again = FrfBandFile.from_bands(f, {law: arrays[f"{law}/deterministic"] for law in ("rayleigh", "polynomial")},
                                   {(law, d, k): file.band(law, d, k) for law in ("rayleigh", "polynomial")
                                    for d in (0.1, 0.3) for k in ("prop", "nonprop")}, {})
    assert list(again.arrays) == list(arrays)
    for k in arrays:
        np.testing.assert_array_equal(again.arrays[k], arrays[k])


def test_the_workflow_hands_each_signal_of_a_batch_member_to_its_key():
    """workflow._signals: the batch's member ``m``, each signal under its own name (v and w not swapped), in the
    layout's order, then the member's regime record."""
    from types import SimpleNamespace

    from drillstring import workflow

    rng = np.random.default_rng(10)
    result = SimpleNamespace(t=np.arange(4.0), **{n: rng.random((3, 4)) for n in SIGNALS[1:]})
    regime = SimpleNamespace(member=lambda m: {"severity_index": 0.1 * m, "first_contact_s": None})
    out = workflow._signals(result, regime, 2, "c220_40/rayleigh")
    assert list(out) == ["c220_40/rayleigh/t", "c220_40/rayleigh/bit_speed", "c220_40/rayleigh/v_obs",
                         "c220_40/rayleigh/w_obs", "c220_40/rayleigh/radial_ratio_max",
                         "c220_40/rayleigh/severity_index", "c220_40/rayleigh/first_contact_s"]
    np.testing.assert_array_equal(out["c220_40/rayleigh/t"], result.t)
    for name in SIGNALS[1:]:
        np.testing.assert_array_equal(out[f"c220_40/rayleigh/{name}"], getattr(result, name)[2])
    assert float(out["c220_40/rayleigh/severity_index"]) == pytest.approx(0.2)


def test_the_frf_envelopes_are_stored_in_the_typed_layout():
    """stochastic.FrfEnvelopes.arrays, the writer of frf_bands.npz: per law its deterministic response, then its
    bands by dispersion and kind, each edge under ``<law>/<delta>/<kind>/min|max``."""
    from drillstring.stochastic import FrfEnvelopes

    f = np.linspace(0.1, 2.0, 3)
    det = {"rayleigh": f + 1, "adapted": f + 2}
    band = {(law, d, k): (f * 0 + i, f * 0 + i + 0.5)
            for i, (law, d, k) in enumerate((law, d, k) for law in ("rayleigh", "adapted") for d in (0.05, 0.2)
                                            for k in ("prop", "nonprop"))}
    env = FrfEnvelopes(frequency_hz=f, deterministic=det, band=band, summary={})
    out = env.arrays()
    assert list(out) == ["frequency_hz",
                         "rayleigh/deterministic", "rayleigh/0.05/prop/min", "rayleigh/0.05/prop/max",
                         "rayleigh/0.05/nonprop/min", "rayleigh/0.05/nonprop/max", "rayleigh/0.2/prop/min",
                         "rayleigh/0.2/prop/max", "rayleigh/0.2/nonprop/min", "rayleigh/0.2/nonprop/max",
                         "adapted/deterministic", "adapted/0.05/prop/min", "adapted/0.05/prop/max",
                         "adapted/0.05/nonprop/min", "adapted/0.05/nonprop/max", "adapted/0.2/prop/min",
                         "adapted/0.2/prop/max", "adapted/0.2/nonprop/min", "adapted/0.2/nonprop/max"]
    np.testing.assert_array_equal(out["adapted/0.2/nonprop/max"], band[("adapted", 0.2, "nonprop")][1])
    np.testing.assert_array_equal(out["rayleigh/deterministic"], det["rayleigh"])


def test_a_full_run_file_without_its_run_is_refused(tmp_path):
    """The role full/<case>_<model> names its one run: a file holding another run is refused in one line, not
    read as a missing run (which would make its claims "not computed" without a word)."""
    from drillstring.config import load_model

    rng = np.random.default_rng(12)
    arrays = TimeHistoryFile.run_arrays("c100_80/simplified", {n: rng.random(4) for n in SIGNALS}, {})
    path = TimeHistoryFile(arrays, {"wob_kN": 100.0, "rpm": 80.0, "regime": {}}).write(
        tmp_path / "results" / "quick" / "full" / "c220_40_simplified.npz")
    src = results.ResultFiles(load_model(), {"full/c220_40_simplified": path})
    with pytest.raises(results.ResultFileError, match=r"holds no run c220_40/simplified.*rule time_history_full"):
        src.full_run("c220_40", "simplified")
    assert src.full_run("c160_105", "complete") is None  # a run not given is not computed
