"""Physics of the nonlinear time-domain model (Secs. 3.3, 3.4, 5; App. D).

Each test compares the integrator against something it does not compute itself:
the closed-form response of a linear system, a static closed form from the section
data, a conservation law, a limiting case, or a second, independent integration.
Meshes are the smallest of Table 5.2 (``n``, 500 DOF) or a coarser custom mesh, and
durations are seconds.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from drillstring import load_model
from drillstring.fem import DOF_PER_NODE, PHI, V, W
from drillstring.integrator import simulate
from drillstring.regimes import identify
from drillstring.timedomain import DivergenceError, StabilityError, TimeDomainModel

WOB = 220.0e3  # N, Sec. 5.1


pytestmark = pytest.mark.usefixtures("one_blas_thread")


# ------------------------------------------------------------------ parameter helpers
def with_values(params, **changes):
    """Validated copy with several quantities changed (keys use '__' for '.')."""
    for key, value in changes.items():
        params = params.replace_value(key.replace("__", "."), value)
    return params


def no_eccentricity(params):
    for k in range(len(params.sections)):
        params = params.replace_value(f"sections.{k}.eccentricity_ratio", 0.0)
    return params


def no_contact(params, hole=100.0):
    """A borehole so wide that no node ever reaches the wall."""
    return params.replace_value("borehole.diameter", hole)


def constant_bit_torque(params, torque):
    """T_bit = W_ob a0 (tanh(a1 w) + 0) with tanh saturated: a constant torque while w > 0.02 rad/s."""
    return with_values(params, bit_rock__a0=torque / WOB, bit_rock__a1=1.0e3, bit_rock__a2=0.0)


def polar_moment(s):
    return math.pi / 32.0 * (s.outer_diameter**4 - s.inner_diameter**4)


def bit_phi_position(ds, family_dof):
    """Position of the bit's torsion DOF inside a family's DOF list, from the mesh numbering."""
    glob = ds.free[family_dof]
    return int(np.flatnonzero(glob == DOF_PER_NODE * (ds.mesh.n_nodes - 1) + PHI)[0])


def relative_twist_from_speed(result, omega, s_start):
    """Bit angle relative to the rigid rotation, from the recorded centred bit speed (output_dt = dt).

    sum_n dt (s_{n+1} - s_{n-1}) / (2 dt) telescopes to (s_{N+1} + s_N - s_0 - s_{-1}) / 2 with s_0 = 0,
    so the start-up value ``s_start`` = s_{-1} is added back.
    """
    dw = result.bit_speed[0] - omega
    return result.dt * np.cumsum(dw) + 0.5 * s_start


def start_value_at_bit(ds, params, torque, omega, dt):
    """s_{-1} = dt^2/2 (M_ff^-1 F_0)_bit of a start from rigid rotation (the model's documented start).

    F_0 = -T e_bit - (C 1)_f Omega with C 1 = b1 M 1 (K 1 = 0), from the string's all-DOF mass matrix.
    """
    tors = DOF_PER_NODE * np.arange(ds.mesh.n_nodes) + PHI
    M = ds.mass_all[tors][:, tors].toarray()
    Mff = M[1:, 1:]
    F0 = -params.damping["torsional_b1"] * omega * (M @ np.ones(tors.size))[1:]
    F0[-1] -= torque
    return 0.5 * dt**2 * np.linalg.solve(Mff, F0)[-1]


@pytest.fixture(scope="module")
def params():
    """The model with the former start (rigid rotation at Omega): the closed forms of this module
    (step responses, static twist, start values) are written for it.  The default start from rest
    is verified in tests/test_lateral_response.py."""
    return load_model().replace_value("analysis.initial_state", "rigid_rotation")


@pytest.fixture(scope="module")
def quiet_params(params):
    """No eccentricity, no wall contact: torsion decouples from the lateral families."""
    return no_contact(no_eccentricity(params))


@pytest.fixture(scope="module")
def quiet_modal(quiet_params):
    """Modes of mesh n without eccentricity (damping, bit and hole do not change M or K)."""
    return TimeDomainModel(quiet_params, "n", WOB, kind="reduced", n_modes=10).modal


@pytest.fixture(scope="module")
def default_modal(params):
    return TimeDomainModel(params, "n", WOB, kind="reduced", n_modes=10).modal


# ------------------------------------------------------------------ 1. undamped step response
def test_undamped_step_torque_is_modal_free_vibration(quiet_params, quiet_modal):
    """b1 = b2 = 0, lateral modal damping 0, no contact, no eccentricity, constant bit torque T.

    Each kept torsional mode obeys y'' + w^2 y = f, f = -T phi_bit, from rest: y = f/w^2 (1 - cos w t)
    (the central-difference recurrence has the same solution with w -> (2/dt) asin(w dt/2)), so the
    bit speed is Omega + sum_i phi_bi f_i / w_i sin(w_i t).  The modal energies
    (kinetic + strain about the static twist) are conserved and equal (f_i / w_i)^2 / 2.
    """
    T = 2000.0  # N m
    p = constant_bit_torque(with_values(quiet_params, damping__torsional_b1=0.0, damping__torsional_b2=0.0), T)
    model = TimeDomainModel(p, "n", WOB, kind="reduced", n_modes=400, modal=quiet_modal)
    n_lat = model.families["y"].n
    assert model.families["z"].n == n_lat
    rpm, dt, duration = 120.0, 0.01, 20.0
    Omega = rpm * 2 * np.pi / 60
    res = simulate(model, [rpm], duration=duration, dt=dt, output_dt=dt,
                   lateral_modal_damping=np.zeros((1, n_lat, n_lat)))
    t, w = res.t, res.bit_speed[0]

    fam = quiet_modal.families["torsion"]
    k = int(np.sum(model.modal.combined(400)[1] == "torsion"))
    assert k >= 20
    om = fam.omega[:k]
    phib = fam.shapes[bit_phi_position(model.string, fam.dof), :k]
    f = -T * phib
    om_d = (2 / dt) * np.arcsin(om * dt / 2)
    exact_discrete = Omega + np.sin(np.outer(t, om_d)) @ (phib * f / om**2 * np.sin(om_d * dt) / dt)
    exact = Omega + np.sin(np.outer(t, om)) @ (phib * f / om)

    amp = np.ptp(exact)
    assert amp > 0.2 * Omega and w.min() > 0.1  # a real vibration; the bit never stops (T stays constant)
    np.testing.assert_allclose(w, exact_discrete, rtol=0, atol=1e-9 * amp)
    # steady-window extremes are taken at every step: they match the closed form there too
    late = t >= res.steady_start
    assert res.steady_bit_speed_max[0] == pytest.approx(exact_discrete[late].max(), abs=1e-9 * amp)
    assert res.steady_bit_speed_min[0] == pytest.approx(exact_discrete[late].min(), abs=1e-9 * amp)
    # nothing excites the lateral families
    assert np.all(res.v_obs == 0) and np.all(res.w_obs == 0) and not res.contact_any[0]

    # energy: fit the modal velocity amplitudes on the first and the last quarter of the run
    def modal_energy(sel):
        basis = np.hstack([np.sin(np.outer(t[sel], om_d)), np.cos(np.outer(t[sel], om_d)), np.ones((sel.sum(), 1))])
        coef, *_ = np.linalg.lstsq(basis, w[sel], rcond=None)
        a = np.hypot(coef[:k], coef[k:2 * k])  # bit-speed amplitude of each mode
        y_amp = a * dt / np.sin(om_d * dt) / np.abs(phib)  # displacement amplitude about the static twist
        return 0.5 * om**2 * y_amp**2, coef[-1]

    quarter = t.size // 4
    e_early, mean_early = modal_energy(np.arange(t.size) < quarter)
    e_late, mean_late = modal_energy(np.arange(t.size) >= t.size - quarter)
    e_exact = 0.5 * (f / om) ** 2
    np.testing.assert_allclose(e_late, e_early, rtol=1e-6, atol=1e-9 * e_exact.sum())
    np.testing.assert_allclose(e_early, e_exact, rtol=1e-6, atol=1e-9 * e_exact.sum())
    assert mean_early == pytest.approx(Omega, rel=1e-9) and mean_late == pytest.approx(Omega, rel=1e-9)
    # the total energy is T^2/2 times the (truncated) static flexibility at the bit, ~ sum L/(G J)
    flex = sum(s.length / (p.shear_modulus * polar_moment(s)) for s in p.sections)
    assert e_early.sum() == pytest.approx(0.5 * T**2 * flex, rel=2e-3)


def test_undamped_step_torque_matches_continuous_solution(quiet_params, quiet_modal):
    """Same free vibration, 3 torsional modes and a fine step: the continuous modal sum
    Omega + sum_i phi_bi f_i / w_i sin(w_i t) is reproduced to the O((w dt)^2) dispersion."""
    T = 2000.0
    p = constant_bit_torque(with_values(quiet_params, damping__torsional_b1=0.0, damping__torsional_b2=0.0), T)
    model = TimeDomainModel(p, "n", WOB, kind="reduced", n_modes=113, modal=quiet_modal)
    n_lat = model.families["y"].n
    assert model.families["z"].n == n_lat and model.families["torsion"].n == 3
    rpm, dt = 120.0, 0.002
    Omega = rpm * 2 * np.pi / 60
    res = simulate(model, [rpm], duration=7.0, dt=dt, output_dt=dt, lateral_modal_damping=np.zeros((1, n_lat, n_lat)))
    fam = quiet_modal.families["torsion"]
    om = fam.omega[:3]
    phib = fam.shapes[bit_phi_position(model.string, fam.dof), :3]
    exact = Omega + np.sin(np.outer(res.t, om)) @ (-T * phib**2 / om)
    amp = np.ptp(exact)
    assert amp > 0.2 * Omega
    np.testing.assert_allclose(res.bit_speed[0], exact, rtol=0, atol=2e-4 * amp)
    # sensitivity: a 1 % error in the torque would be detected
    wrong = Omega + np.sin(np.outer(res.t, om)) @ (-1.01 * T * phib**2 / om)
    assert np.abs(res.bit_speed[0] - wrong).max() > 2e-3 * amp


# ------------------------------------------------------------------ 2. static twist
@pytest.fixture(scope="module")
def coarse_params(quiet_params):
    """Mesh n with fewer elements (8, 4, 2, 2, 1): linear torsion elements are exact for static loads."""
    p = quiet_params
    for k, n in enumerate((8, 4, 2, 2, 1)):
        p = p.replace_value(f"sections.{k}.elements", n)
    return p


@pytest.mark.parametrize("b1,b2", [(0.0, 2.0), (1.5, 0.5)])
def test_static_twist_under_constant_bit_torque(coarse_params, b1, b2):
    """After the transient the bit lags the top by T sum L_k/(G J_k) (springs in series, top driven).

    With mass-proportional damping b1 the rotating string also carries the drag b1 Omega (rho J) per
    unit length (Eq. 3.49 with C = b1 M + b2 K acting on the absolute speed), adding
    b1 Omega sum_k [rho J_k L_k^2 / 2 + I_below,k L_k] / (G J_k).
    """
    T = 2000.0
    p = constant_bit_torque(with_values(coarse_params, damping__torsional_b1=b1, damping__torsional_b2=b2), T)
    full_dof = 5 * (8 + 4 + 2 + 2 + 1 + 1) - 5
    model = TimeDomainModel(p, "n", WOB, kind="reduced", n_modes=full_dof)  # every mode kept: exact statics
    assert model.string.n_dof == full_dof
    rpm = 60.0
    Omega = rpm * 2 * np.pi / 60
    dt = min(0.01, 0.8 * model.stability_limit())
    res = simulate(model, [rpm], duration=30.0, dt=dt, output_dt=dt)
    assert res.bit_speed[0].min() > 0.1  # the torque stayed constant

    G, rho = p.shear_modulus, p.density
    secs = p.sections
    J = [polar_moment(s) for s in secs]
    twist = 0.0
    for i, s in enumerate(secs):
        inertia_below = sum(rho * J[j] * secs[j].length for j in range(i + 1, len(secs)))
        twist += (T * s.length + b1 * Omega * (rho * J[i] * s.length**2 / 2 + inertia_below * s.length)) / (G * J[i])
    phi_bit = relative_twist_from_speed(res, Omega, start_value_at_bit(model.string, p, T, Omega, dt))
    assert -phi_bit[-1] == pytest.approx(twist, rel=1e-7)
    assert np.abs(res.bit_speed[0, -200:] - Omega).max() < 1e-4 * Omega  # settled
    springs = T * sum(s.length / (G * j) for s, j in zip(secs, J))  # the torque alone, springs in series
    if b1 == 0:
        assert -phi_bit[-1] == pytest.approx(springs, rel=1e-7)
    else:  # the drag of the mass-proportional damping twists the string further
        assert -phi_bit[-1] > springs * (1 + 1e-6)


# ------------------------------------------------------------------ 4. unbalance
def _rigid_rotation_unbalance(model, Omega, theta, absolute_speed):
    """Generalised unbalance forces for a string in rigid rotation (phi_dot = Omega, phi_ddot = 0)."""
    B = 1
    q = np.zeros((B, model.n_all))
    qd = np.zeros((B, model.n_all))
    if absolute_speed:  # _unbalance works on the absolute torsion state
        q[:, PHI::DOF_PER_NODE] = 0.0
        qd[:, PHI::DOF_PER_NODE] = Omega
        out = np.zeros((B, model.n_all))
        model.eccentric.add_forces(q, qd, np.zeros_like(q), np.array([theta]), out)
        return out[0]
    # nonlinear_forces takes the state relative to the rigid rotation: zero, with theta, Omega
    return model.nonlinear_forces(q, qd, np.zeros_like(q), np.array([theta]), np.array([Omega]))[0]


def _expected_unbalance(params, model, theta, Omega):
    """Sum over the BHA sections of rho A L e Omega^2 (cos, sin)(theta + alpha_0) (centrifugal force)."""
    rho = params.density
    fy = fz = 0.0
    per_section = []
    for s in params.sections:
        area = math.pi / 4 * (s.outer_diameter**2 - s.inner_diameter**2)
        e = s.eccentricity_ratio * s.outer_diameter
        m_e = rho * area * s.length * e * Omega**2
        per_section.append((m_e * math.cos(theta + s.eccentricity_phase), m_e * math.sin(theta + s.eccentricity_phase)))
        fy += per_section[-1][0]
        fz += per_section[-1][1]
    return np.array(per_section), fy, fz


@pytest.fixture(scope="module")
def unbalance_model(params, default_modal):
    # contact far away so only the unbalance acts
    return TimeDomainModel(no_contact(params), "n", WOB, kind="reduced", n_modes=10, modal=default_modal)


@pytest.mark.parametrize("theta", [0.0, 0.7])
def test_unbalance_of_rigid_rotation_element_formula(params, unbalance_model, theta):
    """_unbalance with phi_dot = Omega uniform: each BHA section feels m e Omega^2 along its mass offset.

    The Hermite functions sum to one on the translations, so summing the generalised forces on the
    v (w) DOF of a section's nodes gives the resultant force on that section.
    """
    model = unbalance_model
    Omega = 100 * 2 * np.pi / 60
    f = _rigid_rotation_unbalance(model, Omega, theta, absolute_speed=True)
    per_section, fy, fz = _expected_unbalance(params, model, theta, Omega)
    mesh = model.string.mesh
    scale = np.abs(per_section).max()
    for k, s in enumerate(params.sections):
        els = np.flatnonzero(mesh.section_of_element == k)
        # forces of this section's elements only: re-run with the other sections' eccentricity removed
        p_k = params
        for j in range(len(params.sections)):
            if j != k:
                p_k = p_k.replace_value(f"sections.{j}.eccentricity_ratio", 0.0)
        m_k = TimeDomainModel(no_contact(p_k), "n", WOB, kind="reduced", n_modes=10,
                              modal=model.modal) if s.eccentricity_ratio > 0 else None
        if m_k is None:  # no mass offset: no unbalance force on the nodes this section holds alone
            assert els.size and per_section[k].tolist() == [0.0, 0.0]
            others = [mesh.section_nodes(j) for j in range(len(params.sections)) if j != k]
            own = np.setdiff1d(mesh.section_nodes(k), np.concatenate(others))
            assert own.size
            assert np.all(f[DOF_PER_NODE * own + V] == 0.0) and np.all(f[DOF_PER_NODE * own + W] == 0.0)
            continue
        f_k = _rigid_rotation_unbalance(m_k, Omega, theta, absolute_speed=True)
        assert f_k[V::DOF_PER_NODE].sum() == pytest.approx(per_section[k][0], abs=1e-9 * scale)
        assert f_k[W::DOF_PER_NODE].sum() == pytest.approx(per_section[k][1], abs=1e-9 * scale)
        # no torque in steady rigid rotation (no lateral acceleration)
        assert np.abs(f_k[PHI::DOF_PER_NODE]).max() == 0.0
    assert f[V::DOF_PER_NODE].sum() == pytest.approx(fy, abs=1e-9 * scale)
    assert f[W::DOF_PER_NODE].sum() == pytest.approx(fz, abs=1e-9 * scale)


def test_unbalance_in_relative_coordinates(params, unbalance_model):
    """nonlinear_forces(q_rel = 0, qd_rel = 0, theta, Omega) is a rigid rotation at Omega: it must carry
    the same m e Omega^2 unbalance as the absolute state (the integrator only ever calls this path)."""
    model = unbalance_model
    Omega, theta = 100 * 2 * np.pi / 60, 0.7
    _, fy, fz = _expected_unbalance(params, model, theta, Omega)
    f = _rigid_rotation_unbalance(model, Omega, theta, absolute_speed=False)
    assert f[V::DOF_PER_NODE].sum() == pytest.approx(fy, rel=1e-9), (
        "nonlinear_forces passes the relative torsion speed to _unbalance: the centrifugal force "
        "rho A e phi_dot^2 is computed with phi_dot - Omega instead of phi_dot")
    assert f[W::DOF_PER_NODE].sum() == pytest.approx(fz, rel=1e-9)


@pytest.mark.parametrize("eccentric", [False, True])
def test_contact_is_applied_with_the_absolute_speed_and_current_lever_arm(params, default_modal, eccentric):
    """One node of BHA 4 pressed 2 mm into the wall, string in rigid rotation (relative state at rest).

    Expected from Eqs. 3.55-3.63 by hand: normal k_s * 2 mm inward, friction mu N against the surface
    speed R_o Omega > 0 (along -t), torque (b x f)_x with b = R_o n - e (cos psi, sin psi), psi = theta + alpha_0.
    """
    p = params if eccentric else no_eccentricity(params)
    model = TimeDomainModel(p, "n", WOB, kind="reduced", n_modes=10, modal=default_modal)
    node = model.obs_node
    sec = p.sections[-1]
    R_o = sec.outer_diameter / 2
    r_c = (p.borehole_diameter - sec.outer_diameter) / 2
    Omega, theta, alpha = 2 * np.pi, 0.4, 1.1  # alpha: direction of the displacement
    delta = 2e-3
    q = np.zeros((1, model.n_all))
    q[0, DOF_PER_NODE * node + V] = (r_c + delta) * np.cos(alpha)
    q[0, DOF_PER_NODE * node + W] = (r_c + delta) * np.sin(alpha)
    f = model.nonlinear_forces(q, np.zeros_like(q), np.zeros_like(q), np.array([theta]), np.array([Omega]))[0]
    k_s, mu = p.contact_stiffness, p.friction_coefficient
    N = k_s * delta
    n = np.array([np.cos(alpha), np.sin(alpha)])
    t = np.array([-np.sin(alpha), np.cos(alpha)])
    force = -N * n - mu * N * t  # tanh(V_r R_o Omega) = 1
    e = sec.eccentricity_ratio * sec.outer_diameter
    psi = theta + sec.eccentricity_phase
    b = R_o * n - e * np.array([np.cos(psi), np.sin(psi)])
    torque = b[0] * force[1] - b[1] * force[0]
    assert f[DOF_PER_NODE * node + PHI] == pytest.approx(torque, rel=1e-12)
    assert torque < 0  # the wall brakes the string
    if not eccentric:  # (with eccentricity the unbalance adds to the nodal forces)
        assert f[DOF_PER_NODE * node + V] == pytest.approx(force[0], rel=1e-12)
        assert f[DOF_PER_NODE * node + W] == pytest.approx(force[1], rel=1e-12)
        others = np.delete(f, [DOF_PER_NODE * node + V, DOF_PER_NODE * node + W, DOF_PER_NODE * node + PHI])
        assert np.all(others == 0)
    else:
        assert abs(torque - R_o * (-mu * N)) > 1e-3 * abs(torque)  # the lever arm e matters here


# ------------------------------------------------------------------ 5. reduced (all modes) == full
def test_reduced_with_every_mode_equals_full_model(params, default_modal):
    """Same equations in modal and in nodal coordinates: contact, friction, bit torque and unbalance.

    A narrower hole (0.30 m) brings the string to the wall within 0.6 s.  The friction regularisation
    is 1e3 s/m here: with the Table value 1e4 s/m the explicit friction amplifies round-off by ~1e8
    within 0.2 s of contact at this dt (see test_friction_does_not_amplify_round_off).
    """
    p = with_values(params, borehole__diameter=0.30, contact__friction_regularisation=1.0e3)
    red = TimeDomainModel(p, "n", WOB, kind="reduced", n_modes=500, modal=default_modal)
    full = TimeDomainModel(p, "n", WOB, kind="full", modal=default_modal)
    assert red.n_modes == full.string.n_dof == 500
    kw = dict(duration=1.5, dt=1.0e-3, output_dt=1.0e-3)
    a = simulate(red, [60.0], "rayleigh", **kw)
    b = simulate(full, [60.0], "rayleigh", **kw)
    assert np.mean(b.radial_ratio_max[0] > 1) > 0.2  # a good part of the run is in wall contact
    assert np.abs(b.v_obs).max() > 1e-3  # a real lateral motion
    Omega = 2 * np.pi
    np.testing.assert_allclose(a.bit_speed, b.bit_speed, rtol=0, atol=1e-6 * Omega)
    for x, y in ((a.v_obs, b.v_obs), (a.w_obs, b.w_obs), (a.radial_ratio_max, b.radial_ratio_max)):
        np.testing.assert_allclose(x, y, rtol=0, atol=1e-6 * np.abs(y).max())
    assert np.ptp(b.bit_speed) > 0.5 * Omega  # the bit torque really decelerates the bit


def test_simulate_leaves_the_model_as_it_found_it(params, default_modal):
    """A model is shared by every batch of a shard: an integration with one damping model and time
    step must not leave its operators on it (a second run with another dt and damping would otherwise
    depend on the first). Run B alone, then A, then B again: the two B runs are bitwise equal, and the
    families carry no integration state."""
    model = TimeDomainModel(params, "n", WOB, kind="reduced", n_modes=40, modal=default_modal)
    def state():  # every attribute of every family, with the identity of its value
        return {f: {k: id(v) for k, v in vars(fam).items()} for f, fam in model.families.items()}

    before = state()
    kw = dict(duration=0.5, output_dt=1.0e-2)
    first = simulate(model, [80.0], "polynomial", dt=2.0e-3, **kw)
    simulate(model, [60.0, 100.0], "rayleigh", dt=1.0e-3, **kw)
    again = simulate(model, [80.0], "polynomial", dt=2.0e-3, **kw)
    assert state() == before
    np.testing.assert_array_equal(first.bit_speed, again.bit_speed)
    np.testing.assert_array_equal(first.v_obs, again.v_obs)


@pytest.mark.parametrize("regularisation, dt", [(1.0e3, 1.0e-3), (1.0e4, 5.0e-5)])
def test_friction_does_not_amplify_round_off(params, default_modal, regularisation, dt):
    """Two top speeds 1e-12 apart must stay close over a run that includes wall contact (0.26 m hole).

    A smooth, dissipative friction law cannot separate trajectories by orders of magnitude within
    tenths of a second.  The friction is evaluated explicitly at the backward velocity, so its
    tangential "damping" mu k_s (r - r_c) V_r must stay below the explicit limit 2 m / dt when the
    slip passes through zero: V_r = 1e3 s/m is fine at dt = 1e-3 s, the Table value V_r = 1e4 s/m
    needs dt ~ 5e-5 s.  At the production steps (1e-2 s reduced, 2.5e-4 s full) V_r = 1e4 s/m
    chatters through zero slip (a known limitation, stated in the README): this test pins that
    the separation is a step-size effect of the scheme and not of the model.
    """
    p = with_values(params, borehole__diameter=0.26, contact__friction_regularisation=regularisation)
    red = TimeDomainModel(p, "n", WOB, kind="reduced", n_modes=500, modal=default_modal)
    res = simulate(red, [60.0, 60.0 * (1 + 1e-12)], "rayleigh", duration=1.0, dt=dt, output_dt=1e-3)
    assert res.contact_any.all()
    assert np.abs(res.bit_speed[0] - res.bit_speed[1]).max() < 1e-6 * 2 * np.pi


# ------------------------------------------------------------------ 6. no bit torque, no contact
def test_no_bit_torque_no_contact_settles_without_torsional_vibration(quiet_params, quiet_modal, params,
                                                                      default_modal):
    """a0 = 0 and no wall: only the start-up drag transient excites torsion, and it dies out.

    (Eccentricity is removed too: the unbalance torque of the lateral start-up transients, whose
    damping ratios are ~0.3 %, can keep S ~ 1e-2 after 60 s.)
    """
    p = with_values(quiet_params, bit_rock__a0=0.0)
    model = TimeDomainModel(p, "n", WOB, kind="reduced", n_modes=100, modal=quiet_modal)
    res = simulate(model, [60.0], "rayleigh", duration=60.0, dt=0.05)
    reg = identify(res, 0.8, model.R_o[model.obs_node])
    assert not res.contact_any[0]
    assert 0 <= reg.severity_index[0] < 1e-3
    late = res.t >= res.steady_start
    assert res.bit_speed[0, late].mean() == pytest.approx(2 * np.pi, rel=1e-4)
    # control: the Table 5.1 bit-rock law at 40 rpm on the same string gives a torsional vibration
    res_bit = simulate(TimeDomainModel(no_contact(params), "n", WOB, kind="reduced", n_modes=100,
                                       modal=default_modal), [40.0], "rayleigh", duration=60.0, dt=0.05)
    assert identify(res_bit, 0.8).severity_index[0] > 0.05


# ------------------------------------------------------------------ 7. stability and divergence
@pytest.fixture(scope="module")
def red100(params, default_modal):
    return TimeDomainModel(params, "n", WOB, kind="reduced", n_modes=100, modal=default_modal)


def _independent_limit(model):
    """2/omega_max with the wall stiffness on every translational DOF, from the nodal K and M."""
    ds = model.string
    ks = model.params.contact_stiffness
    lam = []
    for fam_name, comp in (("y", V), ("z", W)):
        idx = ds.families[fam_name]
        Kf, Mf = ds.block(ds.K, fam_name), ds.block(ds.M, fam_name)
        Kf[np.diag_indices_from(Kf)] += ks * (ds.free[idx] % DOF_PER_NODE == comp)
        if model.kind == "reduced":
            P = model.modal.families[fam_name].shapes[:, : model.families[fam_name].n]
            Kf, Mf = P.T @ Kf @ P, P.T @ Mf @ P
        lam.append(np.max(np.linalg.eigvals(np.linalg.solve(Mf, Kf)).real))
    idx = ds.families["torsion"]
    Kt, Mt = ds.block(ds.K, "torsion"), ds.block(ds.M, "torsion")
    if model.kind == "reduced":
        P = model.modal.families["torsion"].shapes[:, : model.families["torsion"].n]
        Kt, Mt = P.T @ Kt @ P, P.T @ Mt @ P
    lam.append(np.max(np.linalg.eigvals(np.linalg.solve(Mt, Kt)).real))
    return 2.0 / math.sqrt(max(lam))


def test_unstable_time_step_raises_with_the_limit(red100):
    limit = _independent_limit(red100)
    assert red100.stability_limit() == pytest.approx(limit, rel=1e-8)
    with pytest.raises(StabilityError) as exc:
        simulate(red100, [60.0], "rayleigh", duration=0.5, dt=1.01 * limit)
    msg = str(exc.value)
    assert "unstable" in msg and f"{limit:.4g}" in msg and "reduced" in msg
    # just below the limit the integration goes on and stays bounded
    res = simulate(red100, [60.0], "rayleigh", duration=2.0, dt=0.99 * limit)
    assert np.all(np.isfinite(res.bit_speed)) and not res.diverged[0]


def test_full_model_stability_limit(params, default_modal):
    full = TimeDomainModel(params, "n", WOB, kind="full", modal=default_modal)
    limit = _independent_limit(full)
    assert full.stability_limit() == pytest.approx(limit, rel=1e-8)
    with pytest.raises(StabilityError, match="unstable"):
        simulate(full, [60.0], duration=0.01, dt=1.001 * limit)


@pytest.mark.filterwarnings("ignore:overflow encountered:RuntimeWarning",
                            "ignore:invalid value encountered:RuntimeWarning")
def test_divergence_raise_and_flag(params, default_modal):
    """A negative-definite lateral modal damping makes one member grow without bound."""
    model = TimeDomainModel(no_contact(params), "n", WOB, kind="reduced", n_modes=100, modal=default_modal)
    m = model.families["y"].n
    good = np.diag(model.lateral_modal_damping("rayleigh"))
    bad = -10.0 * np.eye(m)  # negative damping: every excited lateral mode grows
    rpm = [60.0, 60.0, 90.0]
    kw = dict(duration=4.0, dt=0.01, check_every=5)  # unbalance feedback makes the growth explosive
    with pytest.raises(DivergenceError) as exc:
        simulate(model, rpm, "rayleigh", lateral_modal_damping=np.stack([good, bad, good]), **kw)
    msg = str(exc.value)
    assert "case 1" in msg and "60 rpm" in msg and "t = " in msg
    t_div = float(msg.split("t = ")[1].split()[0])
    assert 0 < t_div < kw["duration"]

    flagged = simulate(model, rpm, "rayleigh", lateral_modal_damping=np.stack([good, bad, good]),
                       on_divergence="flag", **kw)
    assert flagged.diverged.tolist() == [False, True, False]
    assert flagged.diverged_time[1] == pytest.approx(t_div) and np.isnan(flagged.diverged_time[[0, 2]]).all()
    assert np.isnan(flagged.bit_speed[1]).all() and np.isnan(flagged.steady_bit_speed_max[1])
    ref = simulate(model, [60.0, 90.0], "rayleigh", lateral_modal_damping=np.stack([good, good]), **kw)
    for name in ("bit_speed", "v_obs", "w_obs", "radial_ratio_max", "steady_bit_speed_max", "steady_bit_speed_min"):
        got, want = getattr(flagged, name)[[0, 2]], getattr(ref, name)
        np.testing.assert_allclose(got, want, rtol=0, atol=1e-10 * np.nanmax(np.abs(want)), err_msg=name)
    # the full modal damping matrix equal to the diagonal law gives the diagonal run
    diag = simulate(model, [60.0, 90.0], "rayleigh", **kw)
    np.testing.assert_allclose(ref.bit_speed, diag.bit_speed, rtol=0, atol=1e-9)
    assert np.abs(ref.v_obs).max() > 1e-4  # the lateral families were excited


def test_reduced_model_keeps_whole_yz_pairs(params, default_modal):
    """n_modes = 50 would cut a degenerate y/z pair (25 y, 24 z): the model keeps the partner too
    (51 modes), so y and z have the same modes and a shared random damping works."""
    model = TimeDomainModel(params, "n", WOB, kind="reduced", n_modes=50, modal=default_modal)
    fy, fz = model.families["y"], model.families["z"]
    assert fy.n == fz.n and model.n_modes == 51
    np.testing.assert_allclose(fy.omega, fz.omega, rtol=1e-10)
    res = simulate(model, [60.0], "rayleigh", duration=0.2, dt=0.01)
    assert np.all(np.isfinite(res.bit_speed))


# ------------------------------------------------------------------ 7b. the ensemble's lateral start
def test_the_ensemble_start_is_the_first_lateral_mode_at_the_amplitude_in_each_direction():
    """The perturbation is the first lateral mode, its largest nodal translation the amplitude, turned by
    the member's direction (the directions themselves: tests/test_regimes.py)."""
    from drillstring.config import ConfigError
    from drillstring.regimes import ensemble_directions

    model = TimeDomainModel(load_model(), "n", 220e3, kind="reduced", n_modes=20)  # the default start
    alpha = ensemble_directions(8, 7)
    start = model.lateral_perturbation(alpha, 1e-9)
    for f, comp, trig in (("y", V, np.cos), ("z", W, np.sin)):
        fam = model.families[f]
        phys = fam.to_physical(start[f])  # (B, family DOF)
        translation = phys[:, model.family_all[f] % DOF_PER_NODE == comp]
        np.testing.assert_allclose(np.abs(translation).max(axis=1), 1e-9 * np.abs(trig(alpha)), rtol=1e-12)
        assert np.count_nonzero(start[f][:, 1:]) == 0  # only the first mode
    with pytest.raises(ConfigError, match="perturbation amplitude"):
        model.lateral_perturbation(alpha, 0.0)


# ------------------------------------------------------------------ 8. batch == one by one
def _compare_batch_to_singles(model, rel_signal, rel_index):
    rpm = [40.0, 80.0, 120.0]
    names = ["rayleigh", "adapted", "polynomial"]
    kw = dict(duration=5.0, dt=0.01)
    batch = simulate(model, rpm, names, **kw)
    assert batch.bit_speed.shape[0] == 3 and batch.damping == names
    for i, (r, d) in enumerate(zip(rpm, names)):
        one = simulate(model, [r], d, **kw)
        for name in ("bit_speed", "v_obs", "w_obs", "radial_ratio_max"):
            want = getattr(one, name)[0]
            np.testing.assert_allclose(getattr(batch, name)[i], want, rtol=0,
                                       atol=rel_signal * np.abs(want).max(), err_msg=f"{name} case {i}")
        for name in ("steady_bit_speed_max", "steady_bit_speed_min", "steady_radial_ratio_max"):
            assert getattr(batch, name)[i] == pytest.approx(getattr(one, name)[0], rel=rel_index), name
        assert batch.contact_any[i] == one.contact_any[0]
    # the members differ: the comparison is not trivially satisfied
    assert np.abs(batch.bit_speed[0] - batch.bit_speed[2]).max() > 1.0
    return batch


def test_batched_call_equals_single_runs_without_contact(params, default_modal):
    """Batch [40, 80, 120] rpm x [rayleigh, adapted, polynomial] == three single runs.

    Not bitwise: the batch's (3 x n) @ (n x m) products round differently from the single run's
    (1 x n) ones (1 ulp from the first steps), and the stick-slip of the bit amplifies that a little.
    """
    model = TimeDomainModel(no_contact(params), "n", WOB, kind="reduced", n_modes=100, modal=default_modal)
    batch = _compare_batch_to_singles(model, rel_signal=1e-11, rel_index=1e-11)
    assert not batch.contact_any.any()


def test_batched_call_equals_single_runs_with_contact(params, default_modal):
    """Same with wall contact (0.30 m hole, deep penetrations).  Contact amplifies the 1-ulp differences
    (to ~1e-7 here with V_r = 1e2 s/m; with the Table's 1e4 s/m at dt = 0.01 s they reach 1e-2), so the
    tolerance only separates round-off from a member mixing up another member's data."""
    p = with_values(params, borehole__diameter=0.30, contact__friction_regularisation=1.0e2)
    model = TimeDomainModel(p, "n", WOB, kind="reduced", n_modes=100, modal=default_modal)
    batch = _compare_batch_to_singles(model, rel_signal=1e-5, rel_index=1e-5)
    assert batch.contact_any.all()


# ------------------------------------------------------------------ 9. top-drive formulation
def test_relative_and_absolute_topdrive_formulations_agree(quiet_params, quiet_modal):
    """Integrate Eq. 3.49 in absolute angles with phi_top = Omega t prescribed, independently.

    M_ff phi'' + C_ff phi' + K_ff phi = -K_f0 Omega t - C_f0 Omega - e_bit T_bit(phi_bit'),
    C = b1 M + b2 K from the string's all-DOF matrices, central differences with centred damping and
    the bit torque at the centred speed (scalar Newton with the analytic slope).
    """
    p = quiet_params  # default damping and bit-rock law: the bit decelerates strongly
    model = TimeDomainModel(p, "n", WOB, kind="full", modal=quiet_modal)
    rpm, dt, duration = 60.0, 1.0e-3, 2.5
    Omega = rpm * 2 * np.pi / 60
    res = simulate(model, [rpm], duration=duration, dt=dt, output_dt=dt)

    ds = model.string
    tors = DOF_PER_NODE * np.arange(ds.mesh.n_nodes) + PHI
    M = ds.mass_all[tors][:, tors].toarray()
    K = ds.stiffness_all[tors][:, tors].toarray()
    b1, b2 = p.damping["torsional_b1"], p.damping["torsional_b2"]
    C = b1 * M + b2 * K
    f, top = slice(1, None), 0
    Mff, Kff, Cff = M[f, f], K[f, f], C[f, f]
    Kf0, Cf0 = K[f, top], C[f, top]
    nf = Mff.shape[0]
    bit = nf - 1
    A = Mff + 0.5 * dt * Cff
    Ainv = np.linalg.inv(A)
    Bm = Mff - 0.5 * dt * Cff
    g = Ainv[:, bit]
    gamma = g[bit]
    br = p.bit_rock
    W_a0 = WOB * br["a0"]

    def T(wb):
        return W_a0 * (np.tanh(br["a1"] * wb) + br["a2"] * wb / (1 + br["a3"] * wb**2))

    def dT(wb):
        return W_a0 * (br["a1"] / np.cosh(br["a1"] * wb) ** 2 + br["a2"] * (1 - br["a3"] * wb**2) / (1 + br["a3"] * wb**2) ** 2)

    e_bit = np.zeros(nf)
    e_bit[bit] = 1.0
    n_steps = int(round(duration / dt))
    phi = np.zeros(nf)  # rigid rotation at t = 0: phi = 0, phi' = Omega
    acc0 = np.linalg.solve(Mff, -Cff @ np.full(nf, Omega) - Cf0 * Omega - e_bit * T(Omega))
    phi_prev = phi - dt * Omega + 0.5 * dt**2 * acc0
    speeds = np.empty(n_steps + 1)
    for n in range(n_steps + 1):
        tn = n * dt
        rhs = dt**2 * (-Kff @ phi - Kf0 * Omega * tn - Cf0 * Omega) + 2 * Mff @ phi - Bm @ phi_prev
        star = Ainv @ rhs
        s_star, s_prev = star[bit], phi_prev[bit]
        s = s_star
        for _ in range(50):
            wb = (s - s_prev) / (2 * dt)
            res_s = s - s_star + dt**2 * gamma * T(wb)
            step = res_s / (1 + dt * gamma * dT(wb) / 2)
            s -= step
            if abs(step) < 1e-15 * max(1.0, abs(s)):
                break
        wb = (s - s_prev) / (2 * dt)
        speeds[n] = wb
        phi_new = star - dt**2 * T(wb) * g
        phi_prev, phi = phi, phi_new

    assert speeds.min() < 0.5 * Omega  # a strong torsional transient (near stick)
    np.testing.assert_allclose(res.bit_speed[0], speeds, rtol=0, atol=1e-7 * Omega)
    assert np.all(res.v_obs == 0)


def test_model3_overdamped_modes_add_no_step_error(params):
    """Damping model 3 gives xi > 1 to about 40 % of the reduced model's lateral modes (xi ~ 25 at the
    last, w* = 180).  Centred damping keeps them stable, but their fast root turns into a slowly
    decaying alternating one at dt = 1e-2 s.  Second computation at dt / 4: the change of the radial
    indicators with the step is no larger for model 3 than for Rayleigh damping (no mode above
    xi = 0.05), i.e. the over-damped modes add nothing to the step's own error (100 kN, 80 rpm, 30 s;
    benchmarks/overdamped_step.py runs every case for 100 s)."""
    from drillstring.damping import damping_model

    p = load_model()  # the default start (at rest)
    model = TimeDomainModel(p, "4n", 100e3, kind="reduced")
    xi = damping_model(p, "polynomial", model.omega_1).ratio(model.families["y"].omega)
    assert np.mean(xi > 1) > 0.3 and xi.max() > 10
    dt = p.analysis["time_step_reduced"]
    regimes = [model.regime(simulate(model, [80.0, 80.0], ["rayleigh", "polynomial"], duration=30.0, dt=step,
                                     output_dt=dt)) for step in (dt, dt / 4)]
    for key in ("max_radial_over_clearance_observation", "mean_radial_over_clearance_observation"):
        coarse, fine = (getattr(r, key) for r in regimes)
        change = np.abs(coarse / fine - 1.0)
        assert change[1] <= 1.25 * change[0] + 0.005, (key, change)


def test_the_first_lateral_decay_rate_is_half_the_first_modal_damping(params):
    """The settled window's rate xi_1 omega_1 of each member's law is half the first diagonal term 2 xi_1 omega_1 of
    the law's modal damping (the other route to the same ratio); a member of random damping has none."""
    model = TimeDomainModel(params, "n", WOB, kind="reduced", n_modes=10)
    rate = model.first_lateral_decay_rate(["rayleigh", "polynomial", "custom", "rayleigh"])
    for i, law in ((0, "rayleigh"), (1, "polynomial")):
        assert rate[i] == pytest.approx(model.lateral_modal_damping(law)[0] / 2, rel=1e-12)
    assert np.isnan(rate[2]) and rate[3] == rate[0] and rate[0] != rate[1]
