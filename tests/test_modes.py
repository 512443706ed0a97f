"""The modes as a workflow output: written once per (mesh, W_ob), read back exactly, never stale."""

import numpy as np
import pytest

from drillstring import modal
from drillstring.config import ConfigError
from drillstring.fem import DrillString
from drillstring.modal import ModeStore, load_modes, modal_analysis, modes_name, save_modes
from drillstring.timedomain import TimeDomainModel
from drillstring import workflow

pytestmark = pytest.mark.usefixtures("one_blas_thread")


@pytest.fixture(scope="module")
def string_n(params):
    return DrillString(params, "n", 220e3)


@pytest.fixture(scope="module")
def modes_file(tmp_path_factory, string_n):
    path = tmp_path_factory.mktemp("modes") / f"{modes_name('n', 220e3)}.npz"
    save_modes(modal_analysis(string_n), path)
    return path


def test_the_file_holds_exactly_the_modes_it_was_made_from(modes_file, string_n):
    solved = modal_analysis(string_n)
    read = load_modes(modes_file, string_n)
    assert read.model is string_n
    for f, fm in solved.families.items():
        np.testing.assert_array_equal(read.families[f].omega, fm.omega)
        np.testing.assert_array_equal(read.families[f].shapes, fm.shapes)
        np.testing.assert_array_equal(read.families[f].dof, fm.dof)
    # mass normalised as read: Phi^T M Phi = I on each family
    y = read.families["y"]
    M = string_n.block(string_n.M, "y")
    np.testing.assert_allclose(y.shapes.T @ (M @ y.shapes), np.eye(y.omega.size), atol=1e-9)


@pytest.mark.parametrize("change, named", [
    (dict(wob=100e3), "wob_N"),
    (dict(mesh="2n"), "mesh"),
    (dict(stabilizers=False), "stabilizers"),
    (dict(density=8100.0), "parameter_hash"),
])
def test_modes_of_another_model_are_refused_with_the_difference(modes_file, params, change, named):
    p = params.replace_value("material.density", change["density"]) if "density" in change else params
    string = DrillString(p, change.get("mesh", "n"), change.get("wob", 220e3),
                         **({"stabilizers": change["stabilizers"], "check": False} if "stabilizers" in change else {}))
    with pytest.raises(ConfigError, match=rf"modes file .*written for another model: .*{named}"):
        load_modes(modes_file, string)


def test_a_store_reads_its_file_and_solves_only_what_no_file_covers(modes_file, params, monkeypatch):
    store = ModeStore([modes_file])
    calls = []
    real = modal.modal_analysis
    monkeypatch.setattr(modal, "modal_analysis", lambda s, *a, **k: calls.append(s.mesh.name) or real(s, *a, **k))
    assert store.modal(DrillString(params, "n", 220e3)).families["y"].omega.size > 0
    assert calls == []  # read, not solved
    store.modal(DrillString(params, "n", 100e3))
    assert calls == ["n"]  # no file for 100 kN: solved
    with pytest.raises(ConfigError, match=r"no modes file n_100kN.npz among the 1 given"):
        ModeStore([modes_file], required=True).modal(DrillString(params, "n", 100e3))


def test_a_reduced_model_built_from_the_file_equals_one_built_from_the_solve(modes_file, params, monkeypatch):
    solved = TimeDomainModel(params, "n", 220e3, kind="reduced", n_modes=60)
    monkeypatch.setattr(modal, "modal_analysis", lambda *a, **k: pytest.fail("the modes were solved again"))
    read = TimeDomainModel(params, "n", 220e3, kind="reduced", n_modes=60, modal=ModeStore([modes_file], required=True))
    assert read.stability_limit() == solved.stability_limit()
    for f in ("y", "z", "torsion"):
        np.testing.assert_array_equal(read.families[f].P, solved.families[f].P)


def test_the_modes_step_writes_a_file_the_store_accepts(tmp_path, params):
    out = tmp_path / "n_220kN.npz"
    assert workflow.main(["modes", "--profile", "quick", "--mesh", "n", "--wob", "220", "--out", str(out)]) == 0
    read = ModeStore([out], required=True).modal(DrillString(params, "n", 220e3))
    np.testing.assert_array_equal(read.families["torsion"].omega,
                                  modal_analysis(DrillString(params, "n", 220e3)).families["torsion"].omega)


@pytest.mark.parametrize("argv, message", [
    (["modes", "--profile", "quick", "--out", "x.npz"], "--mesh and --wob are required"),
    (["linear_model", "--profile", "quick", "--mesh", "n", "--out", "x.json"], "--mesh and --wob apply to the modes step"),
    (["identification", "--profile", "quick", "--modes", "a.npz", "--out", "x.json"], "--modes does not apply"),
])
def test_modes_options_are_checked_with_one_line(argv, message, capsys, tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    assert workflow.main(argv) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and message in err[0], err
