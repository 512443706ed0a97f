"""Shape functions of the two-node drill-string element (App. B), written once.

Every place that interpolates inside an element uses these: the symbolic derivation of the
element matrices (:mod:`drillstring.symbolic`, with sympy symbols), the stabilizer springs and the
mode-shape interpolation (:mod:`drillstring.fem`) and the Gauss-point unbalance load
(:mod:`drillstring.unbalance`, with numpy arrays). The functions use only arithmetic, so the same
definition serves sympy expressions and numpy arrays.  :func:`gauss_legendre_unit` is the one
quadrature rule of the element integrals (the unbalance and the geometric forces).

The element DOF vector is ``[v, w, phi, theta_z, theta_y]`` at node 1 then at node 2, with
``theta_z = v'`` and ``theta_y = -w'``; ``eta = (x - x_1) / L`` runs over ``[0, 1]``.
"""

from __future__ import annotations

__all__ = ["hermite", "linear", "element_rows", "gauss_legendre_unit"]


def hermite(eta, L):
    """Cubic Hermite functions ``N1 .. N4`` (Eqs. B.1-B.4): value and slope at node 1, then node 2.

    ``N4 = L (eta^3 - eta^2)``; the dissertation prints ``L (-2 eta^2 + eta^3)`` (Eq. B.4), which
    is not a Hermite function (``N4(1) != 0``); see the README's list of corrections.
    """
    return (1 - 3 * eta**2 + 2 * eta**3,
            L * (eta - 2 * eta**2 + eta**3),
            3 * eta**2 - 2 * eta**3,
            L * (-(eta**2) + eta**3))


def linear(eta):
    """Linear functions ``N5, N6`` of the torsion angle (Eqs. B.5-B.6)."""
    return 1 - eta, eta


def element_rows(eta, L, zero=0):
    """Rows ``N_v, N_w, N_phi`` (Eqs. B.8-B.10) as three lists of the 10 element-DOF entries.

    ``zero`` is what an absent entry holds (``0``, or an array of zeros to broadcast against).
    """
    n1, n2, n3, n4 = hermite(eta, L)
    n5, n6 = linear(eta)
    z = zero
    Nv = [n1, z, z, n2, z, n3, z, z, n4, z]
    Nw = [z, n1, z, z, -n2, z, n3, z, z, -n4]
    Nphi = [z, z, n5, z, z, z, z, n6, z, z]
    return Nv, Nw, Nphi


def gauss_legendre_unit(n: int):
    """The ``n``-point Gauss-Legendre rule on the unit element: points ``eta`` in ``[0, 1]`` and weights
    ``w`` with ``int_0^1 f(eta) d eta ~ sum_g w_g f(eta_g)`` (an element of length ``L`` takes ``L w_g``)."""
    import numpy as np

    x, w = np.polynomial.legendre.leggauss(n)
    return 0.5 * (x + 1.0), 0.5 * w
