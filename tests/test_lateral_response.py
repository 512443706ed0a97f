"""Verification of the start from rest, the lateral unbalance response and the contact torque.

* With the wall out of reach, the steady unbalance orbit of the reduced and the full model
  equals the modal frequency-domain solution ``eta_i = phi_i^T F / (omega_i^2 - Omega^2 + j Omega c_i)``
  at three top speeds, with the force ``F`` integrated here from the element data
  (consistent load of a uniform line load on a cubic Hermite element).
* From rest (zero initial conditions of Eqs. 3.48-3.49), the linear torsional response of the
  full model equals the analytic modal transient of a string whose top is driven at Omega.
* The torque of a section pressed on the wall equals the closed form for both lever arms.
"""

from __future__ import annotations

import numpy as np
import pytest

from drillstring import load_model
from drillstring.fem import DOF_PER_NODE, PHI, V, W
from drillstring.integrator import simulate
from drillstring.timedomain import TimeDomainModel, rpm_to_rad_s

WOB = 100.0e3  # N


pytestmark = pytest.mark.usefixtures("one_blas_thread")


@pytest.fixture(scope="module")
def params():
    return load_model()


def _wide_hole_no_bit(params):
    """No wall within reach, no bit torque: the lateral response to the unbalance is linear."""
    return params.replace_value("borehole.diameter", 100.0).replace_value("bit_rock.a0", 0.0)


def _unbalance_load(ds, plane: str) -> np.ndarray:
    """Complex amplitude per unit Omega^2 of the unbalance load on the free DOF of one plane.

    The line load ``rho A e Omega^2 (cos(Omega t + alpha), sin(Omega t + alpha))`` of an
    eccentric element of length h has the consistent nodal loads (q h/2, q h^2/12, q h/2, -q h^2/12)
    on (v, theta, v, theta) of its Hermite interpolation; in the w plane the rotations carry the
    opposite sign (N_w uses -N_2, -N_4) and the load lags by a quarter turn (sin = Re(-j e^{j.})).
    """
    p = ds.params
    ep = ds.element_properties
    f = np.zeros(DOF_PER_NODE * ds.mesh.n_nodes, complex)
    for el in np.flatnonzero(ep["e"] > 0):
        h = ds.mesh.length[el]
        q = p.density * ep["A"][el] * ep["e"][el] * np.exp(1j * ep["phase"][el])
        if plane == "z":
            q = -1j * q
        base = DOF_PER_NODE * el
        comp, rot, sign = (V, 3, 1.0) if plane == "y" else (W, 4, -1.0)
        f[base + comp] += q * h / 2
        f[base + rot] += sign * q * h**2 / 12
        f[base + DOF_PER_NODE + comp] += q * h / 2
        f[base + DOF_PER_NODE + rot] -= sign * q * h**2 / 12
    return f


def _steady_orbit(model, Omega):
    """Modal steady state of each lateral family: complex amplitudes eta (B, m) per family."""
    ds = model.string
    out = {}
    for fam_name in ("y", "z"):
        fam = model.families[fam_name]
        phys = _unbalance_load(ds, fam_name)[model.family_all[fam_name]]
        P = fam.P if fam.P is not None else model.modal.families[fam_name].shapes
        om = fam.omega
        c = model.lateral_modal_damping("rayleigh", fam_name) if model.kind == "reduced" else None
        if c is None:
            from drillstring.damping import damping_model

            c = 2.0 * damping_model(model.params, "rayleigh", model.omega_1).ratio(om) * om
        modal_f = P.T @ phys
        eta = (Omega[:, None] ** 2 * modal_f[None]) / (om**2 - Omega[:, None] ** 2 + 1j * Omega[:, None] * c)
        out[fam_name] = (eta, P)
    return out


def _synchronous_amplitude(t, x, Omega):
    """Least-squares complex amplitude X of x(t) ~ Re(X exp(j Omega t)) (one member)."""
    A = np.stack([np.cos(Omega * t), -np.sin(Omega * t)], axis=1)
    (a, b), *_ = np.linalg.lstsq(A, x, rcond=None)
    return a + 1j * b


@pytest.mark.parametrize("kind", ["reduced", "full"])
def test_steady_unbalance_orbit_equals_modal_solution(params, kind):
    """Started on the modal steady orbit, the integrated orbit keeps its amplitude (to 1 %) at three speeds.

    The amplitudes |V|, |W| of the synchronous orbit at the observation node and the relative phase of
    w to v are compared.  The absolute phase is not: the torsion carries a static twist (from the
    mass-proportional damping b1 M_T against the rotation, of order b1 rho Omega L^2 / (2 G), and from the
    torque of the lagging eccentric masses), nearly uniform over the stiff BHA, which turns the whole
    unbalance load by the same angle.
    """
    # ten times the damping ratios of Table 4.1: the start-up of the twist launches a small lateral
    # transient, which then decays within the run instead of over hundreds of seconds
    xi = [10 * x for x in params.document["damping"]["reference_damping_ratio"]["value"]]
    p = (_wide_hole_no_bit(params).replace_value("analysis.initial_state", "rigid_rotation")
         .replace_value("damping.reference_damping_ratio", xi))
    # 60 s: the twist settles and the small transient it launches decays; the amplitude is read
    # from the last 20 s
    mesh, duration = ("4n", 60.0) if kind == "reduced" else ("n", 60.0)
    model = TimeDomainModel(p, mesh, WOB, kind=kind)
    rpm = np.array([50.0, 80.0, 120.0])
    Omega = rpm_to_rad_s(rpm)
    orbit = _steady_orbit(model, Omega)
    if kind == "reduced":
        x0 = {f: eta.real for f, (eta, P) in orbit.items()}
        v0 = {f: (1j * Omega[:, None] * eta).real for f, (eta, P) in orbit.items()}
    else:  # physical coordinates
        x0 = {f: (eta @ P.T).real for f, (eta, P) in orbit.items()}
        v0 = {f: (1j * Omega[:, None] * eta @ P.T).real for f, (eta, P) in orbit.items()}
    dt = None if kind == "reduced" else 0.8 * model.stability_limit()
    res = simulate(model, rpm, "rayleigh", duration=duration, dt=dt, output_dt=dt or 0.01,
                   initial_displacement=x0, initial_velocity=v0)
    assert not res.contact_any.any()
    obs_v = np.flatnonzero(model.family_all["y"] == DOF_PER_NODE * model.obs_node + V)[0]
    obs_w = np.flatnonzero(model.family_all["z"] == DOF_PER_NODE * model.obs_node + W)[0]
    V_ref = orbit["y"][0] @ orbit["y"][1][obs_v]
    W_ref = orbit["z"][0] @ orbit["z"][1][obs_w]
    late = res.t >= res.t[-1] - 20.0
    for b in range(rpm.size):
        Vs = _synchronous_amplitude(res.t[late], res.v_obs[b, late], Omega[b])
        Ws = _synchronous_amplitude(res.t[late], res.w_obs[b, late], Omega[b])
        assert abs(V_ref[b]) > 1e-4  # a response worth comparing (m)
        assert abs(abs(Vs) - abs(V_ref[b])) < 0.01 * abs(V_ref[b]), (rpm[b], abs(Vs), abs(V_ref[b]))
        assert abs(abs(Ws) - abs(W_ref[b])) < 0.01 * abs(W_ref[b]), (rpm[b], abs(Ws), abs(W_ref[b]))
        assert abs(Ws / Vs - W_ref[b] / V_ref[b]) < 0.01 * abs(W_ref[b] / V_ref[b])


def test_rest_start_equals_analytic_torsional_transient(params):
    """From rest with the top driven at Omega, the bit speed of the linear full model (no eccentricity,
    no wall, no bit torque) follows the modal closed form of the damped torsional string.

    Relative coordinates phi = phi_abs - Omega t: phi(0) = 0, phi_dot(0) = -Omega on every free node,
    M phi'' + C phi' + K phi = -(C_T 1)_f Omega with C = b1 M + b2 K; mode i (Phi^T M Phi = I):
    eta'' + c_i eta' + w_i^2 eta = g_i, eta(0) = 0, eta'(0) = v_i.
    """
    p = _wide_hole_no_bit(params)
    for k in range(len(p.sections)):
        p = p.replace_value(f"sections.{k}.eccentricity_ratio", 0.0)
    assert p.analysis["initial_state"] == "rest"
    model = TimeDomainModel(p, "n", WOB, kind="full")
    ds = model.string
    Omega = rpm_to_rad_s(60.0)
    dt = 0.25 * model.stability_limit()
    res = simulate(model, [60.0], "rayleigh", duration=8.0, dt=dt, output_dt=dt)
    # closed form from the all-DOF torsional matrices (the top node driven, the rest free)
    tors = DOF_PER_NODE * np.arange(ds.mesh.n_nodes) + PHI
    M = ds.mass_all[tors][:, tors].toarray()
    K = ds.stiffness_all[tors][:, tors].toarray()
    b1, b2 = p.damping["torsional_b1"], p.damping["torsional_b2"]
    Mff, Kff = M[1:, 1:], K[1:, 1:]
    g_phys = -(b1 * M + b2 * K)[1:] @ np.ones(tors.size) * Omega
    import scipy.linalg

    w2, Phi = scipy.linalg.eigh(Kff, Mff)
    wn = np.sqrt(w2)
    c = b1 + b2 * w2
    g = Phi.T @ g_phys
    v = Phi.T @ Mff @ (-Omega * np.ones(tors.size - 1))
    # eta = g/w^2 + C1 exp(s1 t) + C2 exp(s2 t), s = -c/2 +- sqrt(c^2/4 - w^2) (under- or overdamped)
    root = np.sqrt(c.astype(complex) ** 2 / 4 - w2)
    s1, s2 = -c / 2 + root, -c / 2 - root
    C2 = (v + s1 * g / w2) / (s2 - s1)
    C1 = -g / w2 - C2
    t = res.t[:, None]
    eta_d = s1 * C1 * np.exp(s1 * t) + s2 * C2 * np.exp(s2 * t)
    bit_speed = Omega + (eta_d.real @ Phi[-1])
    assert abs(res.bit_speed[0, 0]) < 0.02 * Omega  # the bit starts at rest
    err = np.max(np.abs(res.bit_speed[0] - bit_speed))
    assert err < 5e-3 * Omega, err
    assert np.max(np.abs(res.v_obs)) == 0.0  # nothing excites the lateral families


@pytest.mark.parametrize("lever_arm", ["mass_centre", "geometric_centre"])
def test_contact_torque_of_a_section_pressed_on_the_wall(params, lever_arm):
    """tau = -mu N R_o (+ e N sin(beta - psi) + e mu N cos(beta - psi) with b = R_0 - e), N = k_s delta."""
    p = params.replace_value("contact.lever_arm", lever_arm)
    model = TimeDomainModel(p, "n", WOB, kind="reduced", n_modes=10)
    node = int(np.flatnonzero(model.node_e > 0)[3])
    rc, Ro, e = model.r_c[node], model.R_o[node], model.node_e[node]
    beta, delta, Omega = 0.7, 2e-3, np.array([rpm_to_rad_s(80.0)])
    q = np.zeros((1, model.n_all))
    q[0, DOF_PER_NODE * node + V] = (rc + delta) * np.cos(beta)
    q[0, DOF_PER_NODE * node + W] = (rc + delta) * np.sin(beta)
    theta = np.array([0.3])
    F = model.nonlinear_forces(q, np.zeros_like(q), np.zeros_like(q), theta, Omega)
    N, mu = p.contact_stiffness * delta, p.friction_coefficient
    psi = theta[0] + q[0, DOF_PER_NODE * node + PHI] + model.node_phase[node]
    expected = -mu * N * Ro
    if lever_arm == "mass_centre":
        expected += e * N * np.sin(beta - psi) + e * mu * N * np.cos(beta - psi)
    assert F[0, DOF_PER_NODE * node + PHI] == pytest.approx(expected, rel=1e-9)


def test_rest_and_rigid_rotation_starts_differ_only_in_the_transient(params):
    """Both named starts run; from rest the bit starts at 0, from rigid rotation at Omega."""
    model = TimeDomainModel(params, "n", WOB, kind="reduced", n_modes=200)
    rest = simulate(model, [80.0], duration=2.0)
    rigid = simulate(model, [80.0], duration=2.0, initial_state="rigid_rotation")
    Omega = rpm_to_rad_s(80.0)
    assert rest.initial_state == "rest" and rigid.initial_state == "rigid_rotation"
    assert abs(rest.bit_speed[0, 0]) < 0.05 * Omega
    assert abs(rigid.bit_speed[0, 0] - Omega) < 0.05 * Omega
    with pytest.raises(ValueError, match="initial_state = 'spinning'"):
        simulate(model, [80.0], duration=0.1, initial_state="spinning")


@pytest.mark.parametrize("kind", ["reduced", "full"])
def test_library_steady_orbit_equals_independent_closed_form(params, kind):
    """TimeDomainModel.steady_unbalance_orbit (used by the identification study for its linear check)
    equals the closed form of this module with the load integrated from the element data."""
    model = TimeDomainModel(params, "n", WOB, kind=kind, n_modes=200 if kind == "reduced" else None)
    rpm = np.array([45.0, 95.0, 135.0])
    Vn, Wn = model.steady_unbalance_orbit(rpm)
    orbit = _steady_orbit(model, rpm_to_rad_s(rpm))
    for fam, nodal, comp in (("y", Vn, V), ("z", Wn, W)):
        eta, P = orbit[fam]
        rows = np.flatnonzero(model.family_all[fam] % DOF_PER_NODE == comp)
        ref = np.zeros_like(nodal)
        ref[:, model.family_all[fam][rows] // DOF_PER_NODE] = (eta @ P.T)[:, rows]
        np.testing.assert_allclose(nodal, ref, rtol=1e-8, atol=1e-12 * np.abs(ref).max())
    if kind == "reduced":  # the state on that orbit at t = 0, in generalised coordinates
        x0, v0 = model.steady_unbalance_state(rpm)
        for fam in ("y", "z"):
            eta = orbit[fam][0]
            np.testing.assert_allclose(x0[fam], eta.real, rtol=1e-8, atol=1e-12 * np.abs(eta).max())
            np.testing.assert_allclose(v0[fam], (1j * rpm_to_rad_s(rpm)[:, None] * eta).real, rtol=1e-8,
                                       atol=1e-12 * np.abs(eta).max() * rpm_to_rad_s(rpm).max())
    # a symmetric string whirls on circles: W = -j V, so the radius is |V|
    r = model.steady_unbalance_radius(rpm)
    np.testing.assert_allclose(r, np.abs(Vn), rtol=1e-6, atol=1e-12)


def test_locked_torsion_turns_every_section_at_omega_and_has_no_severity(params):
    """torsion = 'locked': every torsion DOF at Omega t at every step (relative angle exactly 0), the
    bit at Omega, S = 0 exactly, while the wall is touched (a narrow hole) and the bit torque is on."""
    from drillstring.torque_budget import record_window

    p = params.replace_value("borehole.diameter", 0.30)
    model = TimeDomainModel(p, "n", 160e3, kind="reduced", n_modes=60)
    res = simulate(model, [105.0], duration=20.0, torsion="locked")
    assert res.torsion == "locked" and res.contact_steady[0]
    assert res.steady_bit_speed_max[0] == res.steady_bit_speed_min[0] == rpm_to_rad_s(105.0)
    assert model.regime(res).member(0)["severity_index"] == 0.0
    win = record_window(model, 105.0, duration=5.0, steady_fraction=1.0, torsion="locked")
    assert np.all(win.x["torsion"] == 0.0) and np.all(win.bit_speed == win.Omega)
    assert np.ptp(win.x["y"][:, 0]) > 0  # the lateral families move
    free = simulate(model, [105.0], duration=20.0)
    assert free.steady_bit_speed_max[0] - free.steady_bit_speed_min[0] > 0.01  # free: the bit speed varies
    with pytest.raises(ValueError, match="torsion = 'clamped'"):
        simulate(model, [105.0], duration=0.1, torsion="clamped")


@pytest.mark.parametrize("rpm", [50.0, 105.0])
def test_locked_torsion_lateral_response_is_the_linear_steady_orbit(params, rpm):
    """Wall out of reach, torsion locked: the unbalance load is exactly rho A e Omega^2 e^{j(Omega t + alpha)}
    (no twist, no torsional speed fluctuation), so the lateral response started on the modal steady orbit
    of this module stays on it, phase included, at every node; the difference is the central
    difference's own error, second order in dt (quartered when dt is halved)."""
    p = _wide_hole_no_bit(params)
    model = TimeDomainModel(p, "n", WOB, kind="reduced", n_modes=60)
    Omega = rpm_to_rad_s(np.array([rpm]))
    orbit = _steady_orbit(model, Omega)
    x0 = {f: eta.real for f, (eta, P) in orbit.items()}
    v0 = {f: (1j * Omega[:, None] * eta).real for f, (eta, P) in orbit.items()}
    obs_v = np.flatnonzero(model.family_all["y"] == DOF_PER_NODE * model.obs_node + V)[0]
    obs_w = np.flatnonzero(model.family_all["z"] == DOF_PER_NODE * model.obs_node + W)[0]
    V_ref = (orbit["y"][0] @ orbit["y"][1][obs_v])[0]
    W_ref = (orbit["z"][0] @ orbit["z"][1][obs_w])[0]
    errors = []
    for dt in (0.01, 0.005):
        res = simulate(model, [rpm], duration=20.0, dt=dt, output_dt=dt, torsion="locked",
                       initial_displacement=x0, initial_velocity=v0)
        assert not res.contact_any.any()
        ref = np.exp(1j * Omega[0] * res.t)
        err = np.hypot(res.v_obs[0] - (V_ref * ref).real, res.w_obs[0] - (W_ref * ref).real).max()
        errors.append(err / abs(V_ref))
    assert errors[0] < 0.01, errors
    assert errors[1] < 0.35 * errors[0], errors  # second order: the scheme's error, not a model difference
