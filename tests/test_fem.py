"""Finite-element model against closed forms, conservation and limiting cases."""

from __future__ import annotations

import math
import re

import numpy as np
import pytest
import scipy.linalg
import scipy.optimize
import scipy.sparse as sps

from conftest import (
    E_TABLE,
    ECC_RATIO_TABLE,
    ELEMENTS_MESH_N,
    G_ACC_TABLE,
    RHO_TABLE,
    SECTIONS_TABLE,
    TOTAL_DOF_TABLE,
    WOB_REFERENCE,
    shear_modulus_table,
    tube_area,
    tube_polar_moment,
    tube_second_moment,
)
from drillstring import BucklingError, DrillString
from drillstring.fem import DOF_PER_NODE, PHI, THETA_Y, THETA_Z, V, W
from drillstring.modal import modal_analysis

# ------------------------------------------------------------------ a test beam
BEAM_L, BEAM_DO, BEAM_DI = 10.0, 0.10, 0.05
BEAM_EI = E_TABLE * tube_second_moment(BEAM_DO, BEAM_DI)
BEAM_RHOA = RHO_TABLE * tube_area(BEAM_DO, BEAM_DI)
BEAM_RHOI = RHO_TABLE * tube_second_moment(BEAM_DO, BEAM_DI)
EULER_LOAD = BEAM_EI * (math.pi / BEAM_L) ** 2  # first buckling load, pinned-pinned


def pinned_beam_omega(n, P):
    """Rayleigh beam, pinned-pinned, constant axial force P (tension > 0), docs/model_notes.md §3."""
    k = np.asarray(n) * np.pi / BEAM_L
    return np.sqrt((BEAM_EI * k**4 + P * k**2) / (BEAM_RHOA + BEAM_RHOI * k**2))


@pytest.fixture(scope="module")
def beam(custom_params):
    # 2 elements at mesh 'n': mesh k gives 2k elements
    return custom_params([("beam", BEAM_L, BEAM_DO, BEAM_DI, 2)])


# tension 200 kN (W_ob = -200 kN) dominates the bending stiffness of mode 1;
# compression at half the Euler load
AXIAL_FORCES = [pytest.param(2.0e5, id="tension"), pytest.param(-0.5 * EULER_LOAD, id="compression")]


@pytest.mark.parametrize("P", AXIAL_FORCES)
def test_pinned_beam_under_axial_force_closed_form(beam, P):
    model = DrillString(beam, 32, -P, stabilizers=False, check=True)  # f_a = -W_ob = P
    np.testing.assert_allclose(model.nodal_axial_force, P, rtol=1e-14)
    for fam in ("y", "z"):
        omega = modal_analysis(model, families=(fam,)).families[fam].omega
        exact = pinned_beam_omega(np.arange(1, 5), P)
        np.testing.assert_allclose(omega[:4], exact, rtol=2e-6)
    # the axial force matters: the closed form without it is far off for mode 1
    assert abs(pinned_beam_omega(1, 0.0) / pinned_beam_omega(1, P) - 1) > 0.1


@pytest.mark.parametrize("P", AXIAL_FORCES)
def test_pinned_beam_converges_as_h4(beam, P):
    mode = 3
    exact = pinned_beam_omega(mode, P)
    errors = []
    for mesh in (2, 4, 8, 16):  # 4, 8, 16, 32 elements
        model = DrillString(beam, mesh, -P, stabilizers=False, check=False)
        omega = modal_analysis(model, families=("y",)).families["y"].omega[mode - 1]
        errors.append(omega - exact)
    errors = np.array(errors)
    assert np.all(errors > 0), "consistent-mass Ritz frequencies must lie above the exact ones"
    orders = np.log2(errors[:-1] / errors[1:])
    assert np.all((orders > 3.5) & (orders < 4.5)), orders


def test_pinned_beam_buckles_at_the_euler_load(beam):
    DrillString(beam, 16, 0.98 * EULER_LOAD, stabilizers=False, check=True)
    model = DrillString(beam, 16, 1.02 * EULER_LOAD, stabilizers=False, check=False)
    lam, fam = model.lowest_stiffness_eigenvalue()
    assert lam < 0 and fam in ("y", "z")
    with pytest.raises(BucklingError, match="not positive definite"):
        DrillString(beam, 16, 1.02 * EULER_LOAD, stabilizers=False, check=True)


# ------------------------------------------------------------------ torsion
SHAFT_L = 100.0


def torsion_wave_speed():
    return math.sqrt(shear_modulus_table() / RHO_TABLE)


def torsion_omegas(params, n=4):
    """Lowest torsional frequencies (rad/s); the mesh is the element count of the document."""
    model = DrillString(params, 1, 0.0, stabilizers=False, check=False)
    return modal_analysis(model, families=("torsion",)).families["torsion"].omega[:n]


def test_torsion_fixed_free_without_end_inertia(custom_params):
    """phi = 0 at the top, free at the bit: omega_n = (2n-1) pi / (2L) sqrt(G/rho)."""
    exact = (2 * np.arange(1, 5) - 1) * np.pi / (2 * SHAFT_L) * torsion_wave_speed()
    errs = []
    for elements in (100, 200, 400):
        p = custom_params([("shaft", SHAFT_L, BEAM_DO, BEAM_DI, elements)])
        w = torsion_omegas(p)
        errs.append(w - exact)
        np.testing.assert_allclose(w, exact, rtol=3e-3 * (100 / elements) ** 2)
    errs = np.array(errs)
    # linear elements with consistent mass: error > 0 and O(h^2)
    assert np.all(errs > 0)
    orders = np.log2(errs[:-1] / errs[1:])
    assert np.all((orders > 1.9) & (orders < 2.1)), orders


def transcendental_roots(mu, count):
    """Roots of b tan b = mu, one in each ((n) pi, n pi + pi/2)."""
    f = lambda b: b * math.tan(b) - mu  # noqa: E731
    eps = 1e-12
    return np.array([scipy.optimize.brentq(f, n * math.pi + eps, n * math.pi + math.pi / 2 - eps) for n in range(count)])


@pytest.mark.parametrize("mu", [0.5, 2.0])
def test_torsion_with_end_inertia_transcendental(custom_params, mu):
    """Shaft of length L plus a short, thick end section whose polar inertia is I_t.

    beta L tan(beta L) = rho J L / I_t with beta = omega / sqrt(G/rho).  The end
    section keeps rho I_p l = I_t fixed (diameters adjusted; density is global)
    while l/L -> 0, so it tends to a rigid point inertia.
    """
    c = torsion_wave_speed()
    j_shaft = tube_polar_moment(BEAM_DO, BEAM_DI)
    inertia_tip = RHO_TABLE * j_shaft * SHAFT_L / mu
    exact = transcendental_roots(mu, 4) / SHAFT_L * c
    # the equation is not the no-inertia limit: the first root differs strongly
    assert exact[0] < 0.75 * (math.pi / (2 * SHAFT_L) * c)

    di_tip = 0.05
    errors = []
    for frac in (1e-1, 1e-2, 1e-3):
        ell = frac * SHAFT_L
        j_tip = inertia_tip / (RHO_TABLE * ell)
        do_tip = (32.0 / math.pi * j_tip + di_tip**4) ** 0.25
        p = custom_params(
            [("shaft", SHAFT_L, BEAM_DO, BEAM_DI, 400), ("tip", ell, do_tip, di_tip, 1)],
            hole=2.0 * do_tip,
        )
        # independent check of the end section's inertia, from its diameters
        tip = p.sections[1]
        assert RHO_TABLE * tip.polar_moment * tip.length == pytest.approx(inertia_tip, rel=1e-12)
        w = torsion_omegas(p)
        errors.append(np.abs(w - exact) / exact)
    errors = np.array(errors)
    # first mode: the shaft mesh error is negligible and the end-section error falls ~ l^2
    assert errors[1, 0] < errors[0, 0] / 30 and errors[2, 0] < errors[1, 0] / 30, errors[:, 0]
    # all four roots, at l/L = 1e-3, within the h^2 error of the 400-element shaft
    assert np.all(errors[2] < 5e-5), errors[2]


# ------------------------------------------------------------------ mass and inertia
@pytest.mark.parametrize("mesh", ["n", "4n"])
def test_total_mass_is_sum_of_rho_a_l(params, mesh):
    model = DrillString(params, mesh, WOB_REFERENCE, check=False)
    mass = sum(RHO_TABLE * tube_area(do, di) * length for _, length, do, di in SECTIONS_TABLE)
    u = np.zeros(DOF_PER_NODE * model.mesh.n_nodes)
    u[V::DOF_PER_NODE] = 1.0  # a rigid translation along y: u^T M u is the mass it moves
    assert u @ (model.mass_all @ u) == pytest.approx(mass, rel=1e-12)
    assert 1.8e5 < mass < 2.0e5  # about 189 t


def _field(model, comp, values):
    """Full-DOF vector with ``values`` (one per node) on component ``comp``."""
    u = np.zeros(DOF_PER_NODE * model.mesh.n_nodes)
    u[comp::DOF_PER_NODE] = values
    return u


def test_rigid_rotation_kinetic_energy_is_polar_inertia(model_4n):
    """phi = 1 everywhere: u^T M u = sum (rho I_p + rho A e^2) L (Eq. 3.25)."""
    u = _field(model_4n, PHI, 1.0)
    inertia = sum(
        RHO_TABLE * (tube_polar_moment(do, di) + tube_area(do, di) * (ecc * do) ** 2) * length
        for (_, length, do, di), ecc in zip(SECTIONS_TABLE, ECC_RATIO_TABLE)
    )
    assert u @ (model_4n.mass_all @ u) == pytest.approx(inertia, rel=1e-12)


@pytest.mark.parametrize("plane", ["y", "z"])
def test_rigid_tilt_kinetic_energy(model_4n, plane):
    """v = x (or w = x): u^T M u = sum rho A int x^2 dx + sum rho I_xx L (rotary inertia)."""
    x = model_4n.mesh.nodes
    if plane == "y":
        u = _field(model_4n, V, x) + _field(model_4n, THETA_Z, 1.0)
    else:
        u = _field(model_4n, W, x) + _field(model_4n, THETA_Y, -1.0)  # theta_y = -w'
    expected, x0 = 0.0, 0.0
    for _, length, do, di in SECTIONS_TABLE:
        x1 = x0 + length
        expected += RHO_TABLE * tube_area(do, di) * (x1**3 - x0**3) / 3 + RHO_TABLE * tube_second_moment(do, di) * length
        x0 = x1
    assert u @ (model_4n.mass_all @ u) == pytest.approx(expected, rel=1e-12)


@pytest.mark.parametrize("plane", ["y", "z"])
def test_rigid_body_motions_are_strain_free(model_4n, plane):
    x = model_4n.mesh.nodes
    comp, slope, sign = (V, THETA_Z, 1.0) if plane == "y" else (W, THETA_Y, -1.0)
    translation = _field(model_4n, comp, 1.0)
    tilt = _field(model_4n, comp, x) + _field(model_4n, slope, sign)
    Ke = model_4n.elastic_stiffness_all
    scale = abs(Ke).max()
    for u in (translation, tilt):
        assert np.abs(Ke @ u).max() < 1e-9 * scale * max(1.0, np.abs(u).max())
    twist = _field(model_4n, PHI, 1.0)
    assert np.abs(Ke @ twist).max() < 1e-9 * scale


def _integral_of_axial_force(wob):
    """int_0^L f_a dx with f_a = weight below x - W_ob, section by section (analytic)."""
    weights = [RHO_TABLE * G_ACC_TABLE * tube_area(do, di) * length for _, length, do, di in SECTIONS_TABLE]
    below_end = 0.0  # weight below the lower end of the current section
    out = 0.0
    for i in reversed(range(len(SECTIONS_TABLE))):
        length = SECTIONS_TABLE[i][1]
        # the weight below x falls linearly across the section
        out += weights[i] * length / 2.0 + below_end * length
        below_end += weights[i]
    return out - wob * sum(s[1] for s in SECTIONS_TABLE), below_end


@pytest.mark.parametrize("plane", ["y", "z"])
def test_geometric_stiffness_energy_of_a_tilt(model_4n, plane):
    """v = x: u^T K_g u = int f_a (v')^2 dx = int f_a dx (App. A, tension positive)."""
    x = model_4n.mesh.nodes
    comp, slope, sign = (V, THETA_Z, 1.0) if plane == "y" else (W, THETA_Y, -1.0)
    u = _field(model_4n, comp, x) + _field(model_4n, slope, sign)
    expected, _ = _integral_of_axial_force(WOB_REFERENCE)
    assert u @ (model_4n.geometric_stiffness_all @ u) == pytest.approx(expected, rel=1e-10)
    translation = _field(model_4n, comp, 1.0)
    assert abs(translation @ (model_4n.geometric_stiffness_all @ translation)) < 1e-9 * abs(expected)


def test_axial_force_hook_load_and_bit(model_4n):
    _, weight = _integral_of_axial_force(WOB_REFERENCE)
    fa = model_4n.nodal_axial_force
    assert fa[0] == pytest.approx(weight - WOB_REFERENCE, rel=1e-12)  # hook load
    assert fa[-1] == pytest.approx(-WOB_REFERENCE, rel=1e-12)  # compression W_ob at the bit
    # at the pipe/BHA junction: weight of the BHA below minus W_ob
    bha = sum(RHO_TABLE * G_ACC_TABLE * tube_area(do, di) * length for _, length, do, di in SECTIONS_TABLE[1:])
    junction = int(np.argmin(np.abs(model_4n.mesh.nodes - 2000.0)))
    assert fa[junction] == pytest.approx(bha - WOB_REFERENCE, rel=1e-12)
    # the neutral point (f_a = 0) lies in the BHA
    assert np.all(np.diff(fa) <= 0)
    x0 = model_4n.mesh.nodes[np.flatnonzero(fa <= 0)[0]]
    assert 2000.0 < x0 < 2581.59


@pytest.mark.parametrize("positions", [None, [1234.567, 2300.001]], ids=["junctions", "inside-elements"])
@pytest.mark.parametrize("plane", ["y", "z"])
def test_stabilizer_spring_energy(params, positions, plane):
    """Springs k at x_s: v = 1 gives k * n_s, v = x gives k * sum x_s^2 (Eq. 3.53)."""
    k = 3.0e6  # a test value, set explicitly (the default k_bw is an identified value)
    params = params.replace_value("stabilizers.stiffness", k)
    if positions is not None:
        params = params.replace_value("stabilizers.positions", positions)
    model = DrillString(params, "n", WOB_REFERENCE, check=False)
    xs = np.array(params.stabilizer_positions)
    comp, slope, sign = (V, THETA_Z, 1.0) if plane == "y" else (W, THETA_Y, -1.0)
    x = model.mesh.nodes
    Ks = model.stabilizer_stiffness_all
    one = _field(model, comp, 1.0)
    tilt = _field(model, comp, x) + _field(model, slope, sign)
    assert one @ (Ks @ one) == pytest.approx(k * xs.size, rel=1e-12)
    assert tilt @ (Ks @ tilt) == pytest.approx(k * np.sum(xs**2), rel=1e-12)
    # a spring does not act on torsion nor on the other plane
    other = _field(model, W if plane == "y" else V, 1.0)
    assert abs(other @ (Ks @ one)) == 0.0
    assert abs(Ks @ _field(model, PHI, 1.0)).max() == 0.0


def test_no_stabilizer_stiffness_without_stabilizers(params):
    model = DrillString(params, "n", 0.0, stabilizers=False)
    assert model.stabilizer_stiffness_all.nnz == 0 or abs(model.stabilizer_stiffness_all).max() == 0


# ------------------------------------------------------------------ matrix properties
def _sym_error(A):
    return abs(A - A.T).max() / abs(A).max()


def test_mass_and_stiffness_are_symmetric(model_4n):
    assert _sym_error(model_4n.M) < 1e-14
    assert _sym_error(model_4n.K) < 1e-14
    assert model_4n.M.shape == model_4n.K.shape == (2000, 2000)


def test_mass_is_positive_definite(model_4n):
    scipy.linalg.cholesky(model_4n.M.toarray())  # raises LinAlgError if not


def test_stiffness_positive_definite_with_stabilizers(model_4n):
    """Default stabilizers at W_ob = 220 kN: K is positive definite (independent Cholesky)."""
    scipy.linalg.cholesky(model_4n.K.toarray())
    lam, _ = model_4n.lowest_stiffness_eigenvalue()
    assert lam > 0


def test_families_are_uncoupled(model_4n):
    fam = model_4n.families
    assert sum(len(v) for v in fam.values()) == model_4n.n_dof
    label = np.empty(model_4n.n_dof, dtype=object)
    for name, idx in fam.items():
        label[idx] = name
    for A in (model_4n.M, model_4n.K):
        C = sps.coo_matrix(A)
        nonzero = C.data != 0
        assert np.all(label[C.row[nonzero]] == label[C.col[nonzero]])


@pytest.fixture(scope="module")
def unstabilized_4n(params):
    return DrillString(params, "4n", WOB_REFERENCE, stabilizers=False, check=False)


@pytest.fixture(scope="module")
def unstabilized_lowest_eigenvalue(unstabilized_4n):
    """Independent second computation: lowest eigenvalue of the whole K (all families at once)."""
    return scipy.linalg.eigvalsh(unstabilized_4n.K.toarray(), subset_by_index=[0, 0])[0]


def test_stiffness_indefinite_without_stabilizers(unstabilized_4n, unstabilized_lowest_eigenvalue):
    lam, fam = unstabilized_4n.lowest_stiffness_eigenvalue()
    assert lam < 0 and fam in ("y", "z")
    assert unstabilized_lowest_eigenvalue == pytest.approx(lam, rel=1e-8)
    with pytest.raises(np.linalg.LinAlgError):
        scipy.linalg.cholesky(unstabilized_4n.K.toarray())


def test_buckling_error_names_wob_and_eigenvalue(params, unstabilized_lowest_eigenvalue):
    with pytest.raises(BucklingError) as info:
        DrillString(params, "4n", WOB_REFERENCE, stabilizers=False, check=True)
    msg = str(info.value)
    assert "wob = 220 kN" in msg
    assert "not positive definite" in msg
    m = re.search(r"lowest eigenvalue (\S+)", msg)
    assert m, msg
    reported = float(m.group(1))
    assert reported == pytest.approx(unstabilized_lowest_eigenvalue, rel=1e-3)  # printed with 4 significant digits


def test_low_wob_does_not_buckle_without_stabilizers(params):
    DrillString(params, "n", 20e3, stabilizers=False, check=True)


# ------------------------------------------------------------------ Table 5.2
@pytest.mark.parametrize("k", [1, 2, 3, 4, 5])
def test_dof_counts_of_table_5_2(params, k):
    name = "n" if k == 1 else f"{k}n"
    model = DrillString(params, name, WOB_REFERENCE, check=False)
    # elements per region of Table 5.2
    counts = [int(np.sum(model.mesh.section_of_element == i)) for i in range(len(SECTIONS_TABLE))]
    assert counts == [k * e for e in ELEMENTS_MESH_N]
    # 5 DOF per node, minus v, w at both ends and phi at the top
    n_nodes = k * sum(ELEMENTS_MESH_N) + 1
    assert 5 * n_nodes - 5 == TOTAL_DOF_TABLE[name]
    assert model.n_dof == TOTAL_DOF_TABLE[name]
    assert model.M.shape == (TOTAL_DOF_TABLE[name],) * 2
    assert model.mesh.nodes[-1] == pytest.approx(2581.59, abs=1e-9)
    assert np.all(np.diff(model.mesh.nodes) > 0)


def test_boundary_conditions(model_4n):
    n = model_4n.mesh.n_nodes
    last = DOF_PER_NODE * (n - 1)
    assert set(model_4n.constrained.tolist()) == {V, W, PHI, last + V, last + W}
    # the bit rotates freely and keeps its slopes; the top keeps its slopes
    for dof in (last + PHI, last + THETA_Z, last + THETA_Y, THETA_Z, THETA_Y):
        assert dof in model_4n.free


def test_hermite_interpolation_is_exact_for_cubics(model_n):
    """App. B: cubic Hermite interpolation reproduces any cubic u(x) between the nodes."""
    from drillstring.fem import hermite_displacement

    x_nodes = model_n.mesh.nodes
    c = np.array([0.3, -1.2e-3, 4.0e-7, -1.1e-10])  # u = c0 + c1 x + c2 x^2 + c3 x^3
    u = np.polynomial.polynomial.polyval(x_nodes, c)
    du = np.polynomial.polynomial.polyval(x_nodes, np.polynomial.polynomial.polyder(c))
    x = np.random.default_rng(0).uniform(0.0, x_nodes[-1], 500)
    exact = np.polynomial.polynomial.polyval(x, c)
    np.testing.assert_allclose(hermite_displacement(model_n.mesh, u, du, x), exact, rtol=1e-10, atol=1e-12)
    # several fields at once (trailing axes)
    both = hermite_displacement(model_n.mesh, np.stack([u, 2 * u], -1), np.stack([du, 2 * du], -1), x)
    np.testing.assert_allclose(both[:, 1], 2 * exact, rtol=1e-10, atol=1e-12)
