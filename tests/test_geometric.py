"""Checks of the geometric nonlinear forces f_K, f_G, f_M (drillstring.geometric).

Each check compares with something computed another way: finite differences of
the energies, an independent quadrature of the energy formulas typed out here,
rigid-body mechanics (Euler's law for the gyroscopic moment), or scaling laws.
"""

import numpy as np
import pytest
from scipy.integrate import quad

from drillstring import geometric
from drillstring.config import load_model
from drillstring.fem import DOF_PER_NODE, PHI, THETA_Y, THETA_Z, V, W, DrillString
from drillstring.geometric import GeometricNonlinearity

COMPONENTS = {"v": V, "w": W, "phi": PHI, "theta_z": THETA_Z, "theta_y": THETA_Y}
LATERAL = (V, W, THETA_Z, THETA_Y)


@pytest.fixture(scope="module")
def model():
    # Mesh 'n' (101 nodes, 505 DOF) keeps the finite-difference gradients cheap.
    return DrillString(load_model(), "n", 220e3)


@pytest.fixture(scope="module")
def gnl(model):
    return GeometricNonlinearity(model)


def component_mask(n_all, comp):
    mask = np.zeros(n_all, dtype=bool)
    mask[comp::DOF_PER_NODE] = True
    return mask


def random_state(model, rng, lateral=1e-3, slope=1e-4, angle=4.0, twist=0.05):
    """A small, fully populated state: lateral in m, slopes in rad, absolute phi in rad."""
    n = model.mesh.n_nodes
    q = np.zeros((n, DOF_PER_NODE))
    q[:, V] = lateral * rng.standard_normal(n)
    q[:, W] = lateral * rng.standard_normal(n)
    q[:, THETA_Z] = slope * rng.standard_normal(n)
    q[:, THETA_Y] = slope * rng.standard_normal(n)
    q[:, PHI] = angle + np.cumsum(twist * rng.standard_normal(n))  # absolute angle, twisted
    return q.ravel()


def scales(model, lateral, slope, angle):
    s = np.empty((model.mesh.n_nodes, DOF_PER_NODE))
    s[:, [V, W]] = lateral
    s[:, [THETA_Z, THETA_Y]] = slope
    s[:, PHI] = angle
    return s.ravel()


def central_gradient(fun, x0, step):
    """Central differences of a batched scalar function, all directions in one batch."""
    plus = x0[None, :] + np.diag(step)
    minus = x0[None, :] - np.diag(step)
    return (fun(plus) - fun(minus)) / (2.0 * step)


def assert_close_by_component(actual, expected, rtol):
    """Relative error per DOF family (the families carry different units)."""
    n_all = actual.size
    for name, comp in COMPONENTS.items():
        mask = component_mask(n_all, comp)
        ref = np.linalg.norm(expected[mask])
        err = np.linalg.norm(actual[mask] - expected[mask])
        if ref == 0.0:
            assert err == 0.0, name
        else:
            assert err / ref < rtol, f"{name}: relative error {err / ref:.3g}"


# --------------------------------------------------------------------------- energies vs forces
def test_stiffness_force_is_minus_gradient_of_strain_energy(model, gnl):
    rng = np.random.default_rng(1)
    q0 = random_state(model, rng)
    step = 1e-4 * scales(model, 1e-3, 1e-4, 1.0)
    expected = -central_gradient(gnl.strain_energy, q0, step)
    f_K, _, _ = gnl.forces(q0, np.zeros_like(q0), np.zeros_like(q0))
    assert np.linalg.norm(f_K) > 0.0
    assert_close_by_component(f_K, expected, 1e-6)


def lagrange_by_differences(gnl, q0, qd0, qdd0, h_q, h_qd, tau):
    """-(d/dt dT/dqd - dT/dq) from kinetic_energy alone, by finite differences.

    d/dt is the derivative along the trajectory q(t) = q0 + qd0 t + qdd0 t^2 / 2.
    Along it dT/dqd is a cubic in t, so the five-point stencil below is exact up to
    round-off; dT/dqd and dT/dq themselves are linear in qd and q (T_NL is linear in
    the velocities and in w'), so their central differences are exact too.
    """

    def momentum(t):
        q = q0 + qd0 * t + 0.5 * qdd0 * t * t
        qd = qd0 + qdd0 * t
        return central_gradient(lambda x: gnl.kinetic_energy(np.broadcast_to(q, x.shape), x), qd, h_qd)

    dp_dt = (momentum(-2 * tau) - 8 * momentum(-tau) + 8 * momentum(tau) - momentum(2 * tau)) / (12.0 * tau)
    dT_dq = central_gradient(lambda x: gnl.kinetic_energy(x, np.broadcast_to(qd0, x.shape)), q0, h_q)
    return -(dp_dt - dT_dq)


@pytest.fixture(scope="module")
def dynamic_state(model):
    rng = np.random.default_rng(2)
    q0 = random_state(model, rng)
    qd0 = random_state(model, rng, lateral=1e-2, slope=1e-3, angle=0.0, twist=0.0)
    qd0[PHI::DOF_PER_NODE] = 10.0 + rng.standard_normal(model.mesh.n_nodes)  # spinning, rad/s
    qdd0 = random_state(model, rng, lateral=1e-1, slope=1e-2, angle=0.0, twist=0.0)
    qdd0[PHI::DOF_PER_NODE] = 5.0 * rng.standard_normal(model.mesh.n_nodes)
    h_q = 1e-4 * scales(model, 1e-3, 1e-4, 1.0)
    h_qd = 1e-3 * scales(model, 1e-2, 1e-3, 10.0)
    return q0, qd0, qdd0, h_q, h_qd, 1e-3


def test_inertial_forces_follow_lagrange(gnl, dynamic_state):
    q0, qd0, qdd0, h_q, h_qd, tau = dynamic_state
    _, f_G, f_M = gnl.forces(q0, qd0, qdd0)
    expected = lagrange_by_differences(gnl, q0, qd0, qdd0, h_q, h_qd, tau)
    assert_close_by_component(f_G + f_M, expected, 1e-6)


def test_mass_part_is_the_acceleration_part(gnl, dynamic_state):
    # With zero velocity only the q''-terms survive; with zero acceleration only f_G.
    q0, qd0, qdd0, h_q, h_qd, tau = dynamic_state
    zero = np.zeros_like(q0)
    _, f_G, f_M = gnl.forces(q0, zero, qdd0)
    assert not np.any(f_G)
    assert_close_by_component(f_M, lagrange_by_differences(gnl, q0, zero, qdd0, h_q, h_qd, tau), 1e-6)
    _, f_G, f_M = gnl.forces(q0, qd0, zero)
    assert not np.any(f_M)
    assert_close_by_component(f_G, lagrange_by_differences(gnl, q0, qd0, zero, h_q, h_qd, tau), 1e-6)


# --------------------------------------------------------------------------- independent energies
def cubic_state(model, p, dp, r, dr, phi):
    """Nodal DOF that the Hermite/linear shape functions interpolate exactly.

    v = p(x), w = r(x) cubic, phi linear; theta_z = v', theta_y = -w' (fem DOF layout).
    """
    x = model.mesh.nodes
    q = np.zeros((x.size, DOF_PER_NODE))
    q[:, V], q[:, THETA_Z] = p(x), dp(x)
    q[:, W], q[:, THETA_Y] = r(x), -dr(x)
    q[:, PHI] = phi(x)
    return q.ravel()


def section_integral(model, density):
    """int_0^L density(x, section) dx, section by section (piecewise-constant properties)."""
    total, x0 = 0.0, 0.0
    for s in model.params.sections:
        total += quad(lambda x: density(x, s), x0, x0 + s.length, epsabs=0.0, epsrel=1e-12, limit=200)[0]
        x0 += s.length
    return total


def test_energies_match_independent_quadrature(model, gnl):
    length = model.mesh.nodes[-1]
    P = np.polynomial.Polynomial
    # cubic lateral fields (m) in the scaled coordinate, and an absolute, twisted phi
    p = P([1e-3, -2e-3, 5e-3, -3e-3]).convert(domain=[0, length], window=[0, 1])  # v(x)
    r = P([-2e-3, 4e-3, 1e-3, -2e-3]).convert(domain=[0, length], window=[0, 1])  # w(x)
    a, b = 5.0, 2e-3  # phi = a + b x (rad): 5 rad of twist over the string
    q = cubic_state(model, p, p.deriv(), r, r.deriv(), lambda x: a + b * x)
    E, G, rho = model.params.youngs_modulus, model.params.shear_modulus, model.params.density
    dp, ddp, dr, ddr = p.deriv(), p.deriv(2), r.deriv(), r.deriv(2)

    def u(x, s):  # the energy density as written in the brief (Eqs. 3.14-3.16, B.11-B.12)
        vx, vxx, wx, wxx, ph = dp(x), ddp(x), dr(x), ddr(x), a + b * x
        phiy, phiz, phiy_x, phiz_x = wx, vx, wxx, vxx
        Ixx = s.second_moment
        return (E * Ixx * b * ((vxx * wx - wxx * vx) * np.cos(ph) - (vxx * vx + wxx * wx) * np.sin(ph))
                + G * Ixx * b * (phiz * phiy_x - phiy * phiz_x))

    expected_u = section_integral(model, u)
    assert abs(expected_u) > 0.0
    assert gnl.strain_energy(q) == pytest.approx(expected_u, rel=1e-6)

    # velocities: v_t = p_t(x) cubic, phi_t = c + d x
    pt = P([0.0, 1e-2, -3e-2, 2e-2]).convert(domain=[0, length], window=[0, 1])
    c, d = 10.0, 1e-3
    qd = cubic_state(model, pt, pt.deriv(), lambda x: 0 * x, lambda x: 0 * x, lambda x: c + d * x)

    def t_density(x, s):  # 1/2 rho I_p (2 phi_t phiz_t phiy), Eq. 3.24 with Eq. 3.8's 1/2
        return 0.5 * rho * 2 * s.second_moment * (2 * (c + d * x) * pt.deriv()(x) * dr(x))

    expected_t = section_integral(model, t_density)
    assert gnl.kinetic_energy(q, qd) == pytest.approx(expected_t, rel=1e-9)


# --------------------------------------------------------------------------- physics
@pytest.mark.parametrize("spin_up", [0.0, 2.0])
def test_no_coupling_for_straight_string_in_rigid_rotation(model, gnl, spin_up):
    n = model.mesh.n_nodes
    omega, t = 10.0, 3.7
    q, qd, qdd = (np.zeros((n, DOF_PER_NODE)) for _ in range(3))
    q[:, PHI] = omega * t + 0.5 * spin_up * t**2  # uniform absolute angle, no twist
    qd[:, PHI] = omega + spin_up * t
    qdd[:, PHI] = spin_up
    forces = gnl.forces(q.ravel(), qd.ravel(), qdd.ravel())
    for f in forces:
        assert np.all(f == 0.0)
    assert gnl.strain_energy(q.ravel()) == 0.0
    assert gnl.kinetic_energy(q.ravel(), qd.ravel()) == 0.0


def test_straight_twisted_string_has_no_coupling(model, gnl):
    rng = np.random.default_rng(3)
    q = random_state(model, rng, lateral=0.0, slope=0.0)
    qd = random_state(model, rng, lateral=0.0, slope=0.0, angle=10.0, twist=0.1)
    qdd = random_state(model, rng, lateral=0.0, slope=0.0, angle=1.0, twist=0.1)
    assert all(np.all(f == 0.0) for f in gnl.forces(q, qd, qdd))


def test_forces_are_quadratic_in_lateral_amplitude(model, gnl):
    rng = np.random.default_rng(4)
    q = random_state(model, rng)
    qd = random_state(model, rng, lateral=1e-2, slope=1e-3, angle=10.0, twist=0.1)
    lateral = np.zeros(q.size, dtype=bool)
    for comp in LATERAL:
        lateral |= component_mask(q.size, comp)
    torsion = component_mask(q.size, PHI)

    def scaled(s):
        qs, qds = q.copy(), qd.copy()
        qs[lateral] *= s
        qds[lateral] *= s
        return gnl.forces(qs, qds, np.zeros_like(q))

    f1, f2 = scaled(1.0), scaled(2.0)
    for f_a, f_b in ((f1[0], f2[0]), (f1[1], f2[1])):  # f_K and f_G
        ratio = np.linalg.norm(f_b[torsion]) / np.linalg.norm(f_a[torsion])
        assert ratio == pytest.approx(4.0, rel=1e-10)  # s^2, not s
        # on the lateral DOF the coupling is linear in the lateral amplitude (times twist or spin)
        np.testing.assert_allclose(f_b[lateral], 2.0 * f_a[lateral], rtol=1e-10, atol=1e-12 * abs(f_a).max())


def test_gyroscopic_moment_obeys_euler_law(model, gnl):
    """Spin Omega and a uniform tilt rate: the gyroscopic moment is dH/dt of H = I_p Omega e_x'.

    The section axis is e_x' = (1, theta_z, -theta_y) (theta_z = v', theta_y = -w'), so
    dH/dt = rho I_p Omega (0, theta_z_t, -theta_y_t) per unit length.  In
    ``M q'' + K q = f_G + f_ext`` a tilt at constant rate needs f_ext = -f_G, so the
    virtual work of f_G in a unit rigid tilt about y (resp. z) is -(dH/dt)_y (resp. _z).
    """
    x = model.mesh.nodes
    n = x.size
    rhoJ = gnl.parameters["rhoJ"].ravel()
    omega, rate = 12.0, 0.3
    integral = omega * rate * np.sum(rhoJ * model.mesh.length)  # int rho I_p Omega rate dx
    zero = np.zeros(n * DOF_PER_NODE)

    def unit_tilt(comp):
        dq = np.zeros((n, DOF_PER_NODE))
        if comp == THETA_Z:  # rotation about z: v = x, v' = 1
            dq[:, V], dq[:, THETA_Z] = x, 1.0
        else:  # rotation about y: w = -x, theta_y = -w' = 1
            dq[:, W], dq[:, THETA_Y] = -x, 1.0
        return dq.ravel()

    # theta_y increasing at `rate`: (dH/dt)_z = -rho I_p Omega rate
    qd = np.zeros((n, DOF_PER_NODE))
    qd[:, PHI] = omega
    qd[:, W], qd[:, THETA_Y] = -rate * x, rate
    f_G = gnl.forces(zero, qd.ravel(), zero)[1]
    assert f_G @ unit_tilt(THETA_Z) == pytest.approx(+integral, rel=1e-10)
    assert f_G @ unit_tilt(THETA_Y) == pytest.approx(0.0, abs=1e-10 * integral)

    # theta_z increasing at `rate`: (dH/dt)_y = +rho I_p Omega rate
    qd = np.zeros((n, DOF_PER_NODE))
    qd[:, PHI] = omega
    qd[:, V], qd[:, THETA_Z] = rate * x, rate
    f_G = gnl.forces(zero, qd.ravel(), zero)[1]
    assert f_G @ unit_tilt(THETA_Y) == pytest.approx(-integral, rel=1e-10)
    assert f_G @ unit_tilt(THETA_Z) == pytest.approx(0.0, abs=1e-10 * integral)


# --------------------------------------------------------------------------- API
def test_batch_and_single_state_agree(model, gnl):
    rng = np.random.default_rng(5)
    q = np.stack([random_state(model, rng) for _ in range(3)])
    qd = np.stack([random_state(model, rng, 1e-2, 1e-3, 10.0, 0.1) for _ in range(3)])
    qdd = np.stack([random_state(model, rng, 1e-1, 1e-2, 1.0, 0.1) for _ in range(3)])
    batch = gnl.forces(q, qd, qdd)
    assert all(f.shape == q.shape for f in batch)
    for i in range(3):
        single = gnl.forces(q[i], qd[i], qdd[i])
        assert all(s.shape == (gnl.n_all,) for s in single)
        for s, b in zip(single, batch):
            np.testing.assert_allclose(s, b[i], rtol=0.0, atol=1e-12 * abs(b[i]).max())
    # total(): the compiled element loop (densities summed per field first), the same sums to round-off;
    # each member alone gives its row of the batch exactly (no member's numbers depend on another's)
    total = gnl.total(q, qd, qdd)
    summed = batch[0] + batch[1] + batch[2]
    np.testing.assert_allclose(total, summed, rtol=0.0, atol=1e-13 * abs(summed).max())
    for i in range(3):
        np.testing.assert_array_equal(gnl.total(q[i], qd[i], qdd[i]), total[i])
    assert gnl.strain_energy(q).shape == (3,)
    assert gnl.kinetic_energy(q, qd).shape == (3,)
    assert np.ndim(gnl.strain_energy(q[0])) == 0


def test_wrong_state_size_is_rejected(gnl):
    with pytest.raises(ValueError, match="5 DOF"):
        gnl.strain_energy(np.zeros(gnl.n_all - 5))


def test_generated_file_is_up_to_date():
    assert geometric.GENERATED.read_text() == geometric.generated_source()
