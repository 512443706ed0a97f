"""Shape functions of the two-node element (App. B, :mod:`drillstring.shape`): one definition for the
symbolic derivation (sympy symbols) and the numeric code (numpy arrays)."""

import numpy as np
import sympy as sp

from drillstring import shape


def test_hermite_functions_interpolate_value_and_slope():
    """N1..N4 are the cubic Hermite basis on an element of length L: at each end one of them has
    value 1 (N1, N3) or slope 1 (N2, N4) and the other three vanish in value and slope."""
    eta, L = sp.symbols("eta L", positive=True)
    N = shape.hermite(eta, L)
    conditions = []
    for Ni in N:  # slopes are d/dx = (1/L) d/deta
        conditions.append([sp.simplify(Ni.subs(eta, 0)), sp.simplify((sp.diff(Ni, eta) / L).subs(eta, 0)),
                           sp.simplify(Ni.subs(eta, 1)), sp.simplify((sp.diff(Ni, eta) / L).subs(eta, 1))])
    assert conditions == [[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]


def test_numeric_hermite_and_linear_functions_are_the_typed_equations():
    """On numpy arrays the functions are Eqs. B.1-B.6, typed here (B.4 with its correction
    N4 = L (eta^3 - eta^2)), to rounding."""
    t, h = np.linspace(0, 1, 7), 2.5
    typed = (1 - 3 * t**2 + 2 * t**3, h * (t - 2 * t**2 + t**3), 3 * t**2 - 2 * t**3, h * (t**3 - t**2))
    for ni, ref in zip(shape.hermite(t, h), typed, strict=True):
        np.testing.assert_allclose(ni, ref, rtol=1e-14, atol=1e-15)
    n5, n6 = shape.linear(t)
    np.testing.assert_allclose(n5, 1 - t, rtol=0, atol=1e-15)
    np.testing.assert_allclose(n6, t, rtol=0, atol=1e-15)


def test_element_rows_reproduce_a_cubic_exactly():
    """A cubic v(x) and a linear phi(x) given by their nodal values and slopes are interpolated
    exactly: v = N_v q, w = N_w q with theta_y = -w', phi = N_phi q."""
    Le = 3.0
    v = np.poly1d([0.2, -0.5, 1.0, 0.3])
    w = np.poly1d([-0.1, 0.4, 0.0, -0.7])
    phi = np.poly1d([0.8, 0.25])
    dv, dw = v.deriv(), w.deriv()
    q = np.array([v(0), w(0), phi(0), dv(0), -dw(0), v(Le), w(Le), phi(Le), dv(Le), -dw(Le)])
    t = np.linspace(0, 1, 11)
    Nv, Nw, Nphi = (np.stack(np.broadcast_arrays(*row), axis=-1) for row in shape.element_rows(t, Le, np.zeros_like(t)))
    np.testing.assert_allclose(Nv @ q, v(Le * t), atol=1e-12)
    np.testing.assert_allclose(Nw @ q, w(Le * t), atol=1e-12)
    np.testing.assert_allclose(Nphi @ q, phi(Le * t), atol=1e-12)
