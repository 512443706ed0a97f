"""Modal analysis: MAC properties, orthogonality, and the checks of docs/model_notes.md §3."""

from __future__ import annotations

import math

import numpy as np
import pytest
import scipy.optimize

from conftest import (
    G_ACC_TABLE,
    RHO_TABLE,
    SECTIONS_TABLE,
    WOB_REFERENCE,
    shear_modulus_table,
    tube_area,
    tube_polar_moment,
)
from drillstring import DrillString
from drillstring.fem import DOF_PER_NODE, W
from drillstring.modal import lateral_shapes_at, mac, mac_diagonal, modal_analysis

# ------------------------------------------------------------------ MAC
def test_mac_is_one_for_a_mode_with_itself_bounded_and_transposes(modes_n):
    phi = modes_n.families["y"].shapes
    m = mac(phi, phi)
    np.testing.assert_allclose(np.diag(m), 1.0, rtol=0, atol=1e-13)
    # Cauchy-Schwarz: 0 <= MAC <= 1, and MAC(a, b) = MAC(b, a)^T for two different sets
    other = phi[:, 5:45] + 0.1 * np.roll(phi[:, :40], 3, axis=0)
    ab, ba = mac(phi[:, :30], other), mac(other, phi[:, :30])
    assert ab.shape == (30, 40) and np.all(ab >= 0) and np.all(ab <= 1 + 1e-13) and ab.max() > 0.01
    np.testing.assert_allclose(ab, ba.T, rtol=1e-12, atol=1e-15)


def test_mac_of_euclidean_orthonormal_vectors_is_identity(modes_n):
    # Euclidean-orthonormal basis spanning the first 40 modes
    q, _ = np.linalg.qr(modes_n.families["y"].shapes[:, :40])
    np.testing.assert_allclose(mac(q, q), np.eye(40), atol=1e-13)
    # the M-orthogonal modes are NOT Euclidean orthogonal (M is not a multiple of I)
    phi = modes_n.families["y"].shapes[:, :40]
    off = mac(phi, phi) - np.eye(40)
    assert np.abs(off).max() > 1e-3


def test_mac_invariant_to_scaling_and_sign(modes_n):
    rng = np.random.default_rng(1)
    phi = modes_n.families["z"].shapes[:, :30]
    scale = rng.uniform(0.1, 10, 30) * rng.choice([-1.0, 1.0], 30)
    np.testing.assert_allclose(mac(phi * scale, phi), mac(phi, phi), rtol=1e-12, atol=1e-15)
    np.testing.assert_allclose(mac_diagonal(phi * scale, -phi), 1.0, rtol=1e-12)


def test_mac_of_known_vectors():
    a = np.array([[1.0, 0.0], [0.0, 1.0]])
    b = np.array([[1.0], [1.0]])
    # angle of 45 degrees: cos^2 = 1/2
    np.testing.assert_allclose(mac(a, b), [[0.5], [0.5]], rtol=1e-15)


def test_mac_diagonal_matches_full_mac(modes_n):
    a = modes_n.families["y"].shapes[:, :25]
    b = a + 1e-3 * np.roll(a, 1, axis=1)
    np.testing.assert_allclose(mac_diagonal(a, b), np.diag(mac(a, b)), rtol=1e-12)


# ------------------------------------------------------------------ eigenproblem
@pytest.mark.parametrize("family", ["y", "z", "torsion"])
def test_modes_are_mass_normalised_and_stiffness_orthogonal(model_4n, modes_4n, family):
    fm = modes_4n.families[family]
    Mf = model_4n.block(model_4n.M, family)
    Kf = model_4n.block(model_4n.K, family)
    np.testing.assert_allclose(fm.shapes.T @ Mf @ fm.shapes, np.eye(fm.omega.size), atol=1e-9)
    kk = fm.shapes.T @ Kf @ fm.shapes
    np.testing.assert_allclose(np.diag(kk), fm.omega**2, rtol=1e-8)
    assert np.abs(kk - np.diag(np.diag(kk))).max() < 1e-8 * fm.omega[-1] ** 2
    # each mode satisfies K phi = omega^2 M phi (residual relative to |K phi|)
    r = Kf @ fm.shapes[:, :50] - (Mf @ fm.shapes[:, :50]) * fm.omega[:50] ** 2
    assert np.abs(r).max() < 1e-8 * np.abs(Kf @ fm.shapes[:, :50]).max()
    assert np.all(np.diff(fm.omega) >= 0)


def test_combined_modes_are_sorted_and_mass_normalised(model_4n, modes_4n):
    omega, labels, phi = modes_4n.combined(300)
    assert np.all(np.diff(omega) >= 0)
    np.testing.assert_allclose(phi.T @ (model_4n.M @ phi), np.eye(300), atol=1e-9)
    for fam, idx in model_4n.families.items():
        other = np.setdiff1d(np.arange(model_4n.n_dof), idx)
        assert np.all(phi[np.ix_(other, np.flatnonzero(labels == fam))] == 0.0)
    # degenerate y/z pairs listed y first
    first_lateral = np.flatnonzero(labels != "torsion")[:2]
    assert list(labels[first_lateral]) == ["y", "z"]


def test_frequencies_decrease_under_nested_refinement(params, modes_n, modes_4n):
    """Meshes n, 2n, 4n are nested Ritz spaces: each frequency can only go down (minimax)."""
    res = [modes_n, modal_analysis(DrillString(params, "2n", WOB_REFERENCE)), modes_4n]
    for fam in ("y", "torsion"):
        for coarse, fine in zip(res[:-1], res[1:]):
            wc = coarse.families[fam].omega
            wf = fine.families[fam].omega[: wc.size]
            assert np.all(wf <= wc * (1 + 1e-10)), fam


def test_lateral_modes_correlate_between_meshes_4n_and_5n(params, modes_4n):
    """Sec. 5.1: the 4n mesh is converged, MAC > 0.99 with 5n for the low modes."""
    fine = modal_analysis(DrillString(params, "5n", WOB_REFERENCE), families=("y",))
    x = np.linspace(0.0, params.total_length, 4001)
    d = mac_diagonal(lateral_shapes_at(modes_4n, x, 50), lateral_shapes_at(fine, x, 50))
    assert d.min() > 0.99


def test_interpolated_shapes_match_nodal_values(model_4n, modes_4n):
    x = model_4n.mesh.nodes
    shapes = lateral_shapes_at(modes_4n, x, 5, family="z")
    # pinned ends
    np.testing.assert_allclose(shapes[[0, -1]], 0.0, atol=1e-14)
    # nodal w of mode 1 from the free-DOF vector
    pos = np.searchsorted(model_4n.free, DOF_PER_NODE * np.arange(1, model_4n.mesh.n_nodes - 1) + W)  # all free
    col = np.searchsorted(modes_4n.families["z"].dof, pos)
    np.testing.assert_allclose(shapes[1:-1, 0], modes_4n.families["z"].shapes[col, 0], rtol=1e-12, atol=1e-15)


# ------------------------------------------------------------------ docs/model_notes.md §3
def test_first_torsional_frequency_about_0156_hz(modes_4n):
    f1 = modes_4n.torsional_hz[0]
    assert f1 == pytest.approx(0.156, rel=0.03)


def test_first_torsional_frequency_vs_pipe_with_rigid_bha(modes_4n):
    """Independent estimate: drill pipe fixed at the top, BHA a rigid end inertia.

    beta L tan(beta L) = rho J_p L_p / I_BHA.  The BHA is 10x stiffer than the pipe,
    so the estimate is close (a few %) and slightly above the FE result.
    """
    _, lp, do, di = SECTIONS_TABLE[0]
    j_pipe = RHO_TABLE * tube_polar_moment(do, di) * lp
    j_bha = sum(RHO_TABLE * tube_polar_moment(o, i) * ell for _, ell, o, i in SECTIONS_TABLE[1:])
    mu = j_pipe / j_bha
    bl = scipy.optimize.brentq(lambda b: b * math.tan(b) - mu, 1e-9, math.pi / 2 - 1e-9)
    f_est = bl / lp * math.sqrt(shear_modulus_table() / RHO_TABLE) / (2 * math.pi)
    f1 = modes_4n.torsional_hz[0]
    assert f1 == pytest.approx(f_est, rel=0.05)
    assert f1 < f_est  # a flexible BHA is softer than a rigid one


def test_lowest_lateral_frequency_is_the_tensioned_pipe(modes_4n):
    """f ~ (1/2L) sqrt(T/(rho A)) with the mean pipe tension (stabilizer at 2000 m ~ a pin)."""
    _, lp, do, di = SECTIONS_TABLE[0]
    a_pipe = tube_area(do, di)
    w_pipe = RHO_TABLE * G_ACC_TABLE * a_pipe * lp
    w_bha = sum(RHO_TABLE * G_ACC_TABLE * tube_area(o, i) * ell for _, ell, o, i in SECTIONS_TABLE[1:])
    t_top = w_pipe + w_bha - WOB_REFERENCE
    t_bottom = w_bha - WOB_REFERENCE
    t_mean = 0.5 * (t_top + t_bottom)
    f_est = 1.0 / (2 * lp) * math.sqrt(t_mean / (RHO_TABLE * a_pipe))
    assert f_est == pytest.approx(0.05, rel=0.1)
    assert modes_4n.lateral_hz[0] == pytest.approx(f_est, rel=0.3)


def test_more_than_150_lateral_modes_below_5_hz(params, modes_4n):
    threshold = 5.0
    assert params.analysis["frequency_threshold"] == threshold
    for fam in ("y", "z"):
        count = int(np.sum(modes_4n.families[fam].frequency_hz < threshold))
        assert count > 150
        assert modes_4n.modes_below(threshold)[fam] == count
    # "only some torsional natural frequencies" lie below it
    assert 1 <= np.sum(modes_4n.torsional_hz < threshold) < 20


def test_y_and_z_families_have_identical_frequencies(modes_4n):
    y = modes_4n.families["y"].omega
    z = modes_4n.families["z"].omega
    np.testing.assert_allclose(y, z, rtol=1e-10)


def _orthonormal(n_dof: int, n_modes: int, seed: int) -> np.ndarray:
    return np.linalg.qr(np.random.default_rng(seed).standard_normal((n_dof, n_modes)))[0]


def test_a_rotation_inside_a_near_degenerate_pair_keeps_the_subspace_mac_at_one():
    """Ten modes, 3 and 4 (0-based 2, 3) of nearly equal frequency (5e-4 apart, inside the 1e-3 tolerance), rotated
    by 45 degrees inside their span in the second set: the per-mode MAC of the pair is cos^2(45 deg) = 0.5, the
    subspace MAC 1; a real divergence of mode 8 (its shape half replaced) shows in both."""
    from drillstring.modal import mac_subspace_diagonal, near_degenerate_groups

    a = _orthonormal(40, 10, 1)
    b = a.copy()
    c, s = np.cos(np.pi / 4), np.sin(np.pi / 4)
    b[:, 2], b[:, 3] = c * a[:, 2] + s * a[:, 3], -s * a[:, 2] + c * a[:, 3]
    b[:, 7] = (a[:, 7] + _orthonormal(40, 11, 2)[:, 10]) / np.sqrt(2)  # MAC about 0.5 against a's mode 8
    f = np.array([1.0, 1.5, 2.0, 2.001, 2.6, 3.0, 3.3, 3.9, 4.4, 5.0])
    assert [g.tolist() for g in near_degenerate_groups(f, f)][2] == [2, 3]
    per_mode, subspace = mac_diagonal(a, b), mac_subspace_diagonal(a, b, f, f)
    np.testing.assert_allclose(per_mode[2:4], 0.5, atol=1e-12)
    np.testing.assert_allclose(subspace[[0, 1, 2, 3, 4, 5, 6, 8, 9]], 1.0, atol=1e-12)
    assert subspace[7] == pytest.approx(per_mode[7], abs=1e-12) and subspace[7] < 0.9
    # a pair farther apart than the tolerance (1e-2) is two modes again
    f_apart = f.copy()
    f_apart[3] = 2.02
    np.testing.assert_allclose(mac_subspace_diagonal(a, b, f_apart, f_apart)[2:4], 0.5, atol=1e-12)


def test_the_sustained_drop_skips_an_isolated_dip():
    """MAC below 0.99 at mode 5 alone and from mode 12 on at three of every five modes: the first divergent mode is
    5, the first sustained drop (3 of the 5 modes from it below) is 12."""
    from drillstring.modal import first_sustained_drop

    mac = np.ones(20)
    mac[4] = 0.5
    mac[[11, 13, 15, 16, 18]] = 0.9
    assert first_sustained_drop(mac, 0.99, below=3, of=5) == 12
    assert first_sustained_drop(mac, 0.99, below=1, of=5) == 5
    assert first_sustained_drop(np.ones(20), 0.99, below=3, of=5) is None
