"""Generated element matrices against the textbook Euler-Bernoulli/Rayleigh beam and shaft.

Per node the DOF are ``[v, w, phi, theta_z, theta_y]`` with ``theta_z = v'`` and
``theta_y = -w'``; the textbook matrices use ``[u, u']`` per node, so the z plane
picks up the sign ``diag(1, -1, 1, -1)``.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

import drillstring
from drillstring import _generated_elements as gen
from drillstring import symbolic

Y_PLANE = [0, 3, 5, 8]  # v1, theta_z1, v2, theta_z2
Z_PLANE = [1, 4, 6, 9]  # w1, theta_y1, w2, theta_y2
TORSION = [2, 7]
Z_SIGN = np.diag([1.0, -1.0, 1.0, -1.0])

L = 3.7  # element length (m), not 1 so that powers of L are checked


def textbook_mass(rho_a, ell):
    """Consistent mass of an Euler-Bernoulli beam, rhoA L / 420 [...]."""
    return rho_a * ell / 420.0 * np.array(
        [
            [156, 22 * ell, 54, -13 * ell],
            [22 * ell, 4 * ell**2, 13 * ell, -3 * ell**2],
            [54, 13 * ell, 156, -22 * ell],
            [-13 * ell, -3 * ell**2, -22 * ell, 4 * ell**2],
        ]
    )


def textbook_rotary_mass(rho_i, ell):
    """Rotary inertia of a Rayleigh beam, rhoI / (30 L) [...] (Przemieniecki)."""
    return rho_i / (30.0 * ell) * np.array(
        [
            [36, 3 * ell, -36, 3 * ell],
            [3 * ell, 4 * ell**2, -3 * ell, -(ell**2)],
            [-36, -3 * ell, 36, -3 * ell],
            [3 * ell, -(ell**2), -3 * ell, 4 * ell**2],
        ]
    )


def textbook_stiffness(ei, ell):
    return ei / ell**3 * np.array(
        [
            [12, 6 * ell, -12, 6 * ell],
            [6 * ell, 4 * ell**2, -6 * ell, 2 * ell**2],
            [-12, -6 * ell, 12, -6 * ell],
            [6 * ell, 2 * ell**2, -6 * ell, 4 * ell**2],
        ]
    )


def textbook_geometric(p, ell):
    """Geometric stiffness for a constant axial force P (tension > 0), P/(30 L) [...]."""
    return textbook_rotary_mass(p, ell)  # same pattern: P/(30L)[36, 3L, -36, 3L; ...]


def blocks(m):
    return m[np.ix_(Y_PLANE, Y_PLANE)], m[np.ix_(Z_PLANE, Z_PLANE)], m[np.ix_(TORSION, TORSION)]


def assert_decoupled(m):
    fam = np.zeros(10, dtype=int)
    fam[Z_PLANE] = 1
    fam[TORSION] = 2
    mask = fam[:, None] != fam[None, :]
    assert np.all(m[mask] == 0.0)


# ------------------------------------------------------------------ regeneration
def test_committed_generated_code_is_the_derivation():
    committed = Path(drillstring.__file__).with_name("_generated_elements.py").read_text()
    assert symbolic.generated_source() == committed


# ------------------------------------------------------------------ textbook comparison
def test_mass_without_rotary_inertia_is_the_textbook_matrix():
    rho_a, rho_j = 61.3, 0.47
    m = gen.mass(L, rho_a, 0.0, rho_j)
    my, mz, mt = blocks(m)
    np.testing.assert_allclose(my, textbook_mass(rho_a, L), rtol=1e-13)
    np.testing.assert_allclose(mz, Z_SIGN @ textbook_mass(rho_a, L) @ Z_SIGN, rtol=1e-13)
    np.testing.assert_allclose(mt, rho_j * L / 6 * np.array([[2, 1], [1, 2]]), rtol=1e-13)
    assert_decoupled(m)


def test_rotary_inertia_is_the_rayleigh_beam_term():
    rho_a, rho_i = 61.3, 0.021
    m = gen.mass(L, rho_a, rho_i, 0.0)
    my, mz, _ = blocks(m)
    expected = textbook_mass(rho_a, L) + textbook_rotary_mass(rho_i, L)
    np.testing.assert_allclose(my, expected, rtol=1e-13)
    np.testing.assert_allclose(mz, Z_SIGN @ expected @ Z_SIGN, rtol=1e-13)


def test_elastic_stiffness_is_the_textbook_matrix():
    ei, gj = 9.7e5, 7.5e5
    k = gen.elastic_stiffness(L, ei, gj)
    ky, kz, kt = blocks(k)
    np.testing.assert_allclose(ky, textbook_stiffness(ei, L), rtol=1e-13)
    np.testing.assert_allclose(kz, Z_SIGN @ textbook_stiffness(ei, L) @ Z_SIGN, rtol=1e-13)
    # torsion with phi' (docs/model_notes.md row 2), not phi
    np.testing.assert_allclose(kt, gj / L * np.array([[1, -1], [-1, 1]]), rtol=1e-13)
    assert_decoupled(k)


@pytest.mark.parametrize("P", [2.5e5, -1.3e5])
def test_geometric_stiffness_for_constant_force(P):
    kg = gen.geometric_stiffness(L, P, P)
    ky, kz, kt = blocks(kg)
    np.testing.assert_allclose(ky, textbook_geometric(P, L), rtol=1e-13)
    np.testing.assert_allclose(kz, Z_SIGN @ textbook_geometric(P, L) @ Z_SIGN, rtol=1e-13)
    assert np.all(kt == 0.0)
    assert_decoupled(kg)


def _hermite(t, ell):
    """Cubic Hermite shape functions and x-derivatives on [0, 1] (independent of the library)."""
    n = np.stack([1 - 3 * t**2 + 2 * t**3, ell * (t - 2 * t**2 + t**3), 3 * t**2 - 2 * t**3, ell * (t**3 - t**2)])
    d1 = np.stack([-6 * t + 6 * t**2, ell * (1 - 4 * t + 3 * t**2), 6 * t - 6 * t**2, ell * (3 * t**2 - 2 * t)]) / ell
    return n, d1


def test_geometric_stiffness_for_linear_force_by_quadrature():
    """f_a varying linearly f1 -> f2: int f_a N'^T N' dx by 5-point Gauss-Legendre."""
    f1, f2 = 3.1e5, -0.7e5
    xg, wg = np.polynomial.legendre.leggauss(5)
    t = 0.5 * (xg + 1)
    _, d1 = _hermite(t, L)
    fa = f1 * (1 - t) + f2 * t
    expected = np.einsum("g,ig,jg->ij", 0.5 * wg * fa * L, d1, d1)
    kg = gen.geometric_stiffness(L, f1, f2)
    ky, kz, _ = blocks(kg)
    np.testing.assert_allclose(ky, expected, rtol=1e-12, atol=1e-9 * abs(expected).max())
    np.testing.assert_allclose(kz, Z_SIGN @ expected @ Z_SIGN, rtol=1e-12, atol=1e-9 * abs(expected).max())
    # linear in the nodal forces
    np.testing.assert_allclose(
        kg, gen.geometric_stiffness(L, f1, 0.0) + gen.geometric_stiffness(L, 0.0, f2), rtol=1e-13, atol=1e-6
    )


def test_element_matrices_are_symmetric_and_vectorised():
    ell = np.array([0.5, 2.0, 7.0])
    for m in (
        gen.mass(ell, np.array([1.0, 2.0, 3.0]), np.array([0.1, 0.2, 0.3]), np.array([0.4, 0.5, 0.6])),
        gen.elastic_stiffness(ell, np.array([1e5, 2e5, 3e5]), np.array([4e5, 5e5, 6e5])),
        gen.geometric_stiffness(ell, np.array([1e3, -2e3, 3e3]), np.array([4e3, 5e3, -6e3])),
    ):
        assert m.shape == (3, 10, 10)
        np.testing.assert_allclose(m, np.swapaxes(m, -1, -2), rtol=1e-14, atol=0)
    # element by element the same as scalar calls
    np.testing.assert_allclose(gen.mass(ell, 1.0, 0.1, 0.4)[1], gen.mass(2.0, 1.0, 0.1, 0.4), rtol=1e-15)


def test_rigid_body_modes_have_no_strain_energy():
    k = gen.elastic_stiffness(L, 9.7e5, 7.5e5)
    translate_v = np.zeros(10)
    translate_v[[0, 5]] = 1.0
    tilt_w = np.zeros(10)  # w = x: w1 = 0, w2 = L, theta_y = -1
    tilt_w[[6]] = L
    tilt_w[[4, 9]] = -1.0
    twist = np.zeros(10)
    twist[TORSION] = 1.0
    for u in (translate_v, tilt_w, twist):
        np.testing.assert_allclose(k @ u, 0.0, atol=1e-9 * abs(k).max())
    # and the tilt carries kinetic energy rhoA int x^2 dx + rhoI L
    m = gen.mass(L, 61.3, 0.021, 0.0)
    assert tilt_w @ m @ tilt_w == pytest.approx(61.3 * L**3 / 3 + 0.021 * L, rel=1e-13)
