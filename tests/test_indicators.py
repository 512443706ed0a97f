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


def test_whirl_extent_and_radial_low_frequency_share_of_a_known_orbit():
    """Closed forms: an orbit whose whirl spectrum has lines at +1.0 Hz (amplitude 1) and -3.5 Hz (0.05, above
    the 1 % level) and -6 Hz (0.005, below it) reaches |f| = 3.5 Hz; a radius r = 1 + a cos(2 pi 0.2 t) +
    b cos(2 pi 2 t) with a top speed of 1 Hz has the share a^2 / (a^2 + b^2) below half the top speed."""
    from drillstring.regimes import radial_low_frequency_share, whirl_extent

    dt, n = 0.01, 4000  # 40 s: every line falls on a bin
    t = np.arange(n) * dt
    z = np.exp(2j * np.pi * 1.0 * t) + 0.05 * np.exp(-2j * np.pi * 3.5 * t) + 0.005 * np.exp(-2j * np.pi * 6 * t)
    assert whirl_extent(z.real, z.imag, dt)[0] == pytest.approx(3.5)
    assert whirl_extent(z.real, z.imag, dt, level=0.001)[0] == pytest.approx(6.0)
    a, b = 0.03, 0.04
    r = 1 + a * np.cos(2 * np.pi * 0.2 * t) + b * np.cos(2 * np.pi * 2.0 * t)
    theta = 2 * np.pi * 1.0 * t
    share = radial_low_frequency_share(r * np.cos(theta), r * np.sin(theta), dt, 2 * np.pi * 1.0)
    assert share[0] == pytest.approx(a**2 / (a**2 + b**2), rel=1e-9)
    # a circular orbit has no radial variance: no share
    assert np.isnan(radial_low_frequency_share(np.cos(theta), np.sin(theta), dt, 2 * np.pi)[0])
