"""The map indicators (one definition for figures, manuscript and identification) and the element's
shape functions (one definition for the symbolic derivation and the numeric code)."""

import numpy as np
import pytest
import sympy as sp

from drillstring import shape
from drillstring.indicators import fraction, map_statistics, stick_slip_corner


def test_stick_slip_corner_is_the_heavy_slow_quarter():
    corner = stick_slip_corner([20, 120, 220], [40, 90, 140])
    assert corner.tolist() == [[False, False, False], [True, True, False], [True, True, False]]


def test_map_statistics_counted_by_hand():
    # 3 x 3 grid, one diverged point (flags -1) inside the corner
    wob, rpm = [20, 120, 220], [40, 90, 140]
    severe = np.array([[0, 0, 0], [1, -1, 0], [1, 0, 1]])
    backward = np.array([[0, 1, 0], [0, -1, 0], [1, 0, 0]])
    contact = np.array([[0, 0, 0], [0, -1, 0], [1, 0, 0]])
    diverged = np.array([[0, 0, 0], [0, 1, 0], [0, 0, 0]])
    s = map_statistics(wob, rpm, severe, backward, contact, diverged)
    assert s["points"] == 9 and s["diverged"] == 1
    assert s["severe_fraction"] == pytest.approx(3 / 8)  # the diverged point has no severity
    assert s["backward_whirl_fraction"] == pytest.approx(2 / 8)
    assert s["contact_fraction"] == pytest.approx(1 / 8)
    assert s["diverged_fraction"] == pytest.approx(1 / 9)
    # corner = (1,0), (1,1), (2,0), (2,1); (1,1) diverged: severe at 2 of the 3 valid corner points
    assert s["severe_fraction_in_corner"] == pytest.approx(2 / 3)
    assert s["severe_fraction_outside_corner"] == pytest.approx(1 / 5)
    assert s["share_of_severe_points_in_corner"] == pytest.approx(2 / 3)


def test_fraction_of_an_empty_set_is_nan():
    assert np.isnan(fraction(np.zeros(3, bool), np.zeros(3, bool)))
    assert fraction(np.array([True, False])) == 0.5


def test_hermite_functions_interpolate_value_and_slope():
    """N1..N4 are the cubic Hermite basis on an element of length L: at each end one of them has
    value 1 (N1, N3) or slope 1 (N2, N4) and the other three vanish in value and slope."""
    eta, L = sp.symbols("eta L", positive=True)
    N = shape.hermite(eta, L)
    conditions = []
    for Ni in N:
        conditions.append([sp.simplify(Ni.subs(eta, 0)), sp.simplify((sp.diff(Ni, eta) / L).subs(eta, 0)),
                           sp.simplify(Ni.subs(eta, 1)), sp.simplify((sp.diff(Ni, eta) / L).subs(eta, 1))])
    assert conditions == [[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]
    # (slopes are d/dx = (1/L) d/deta)
    # the numeric evaluation is the same definition
    t, h = np.linspace(0, 1, 7), 2.5
    for Ni, ni in zip(N, shape.hermite(t, h)):
        f = sp.lambdify(eta, Ni.subs(L, h))
        np.testing.assert_allclose(np.broadcast_to(f(t), t.shape), ni, atol=1e-15)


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
