"""The torque budget of a run and the linear check of the torsional response.

* the budget's contact torque is the torque the integrator applied: a second evaluation of every
  nonlinear force on the stored state (:meth:`TimeDomainModel.nonlinear_forces`, the general path)
  gives the same torsional forces as contact + unbalance, and its three contact terms are the closed
  forms of Coulomb friction, its regularisation and the eccentric lever arm on that state;
* the linear check is a frequency-domain computation independent of the time integration: in the
  band the torques drive (above the first torsional mode), it must reproduce the simulated bit-speed
  fluctuation of a run with permanent contact;
* the band RMS is Parseval's split of the RMS (a sinusoid's A / sqrt(2) falls in its band).
"""

from __future__ import annotations

import numpy as np
import pytest

from drillstring import load_model
from drillstring.fem import DOF_PER_NODE, PHI, V, W
from drillstring.timedomain import TimeDomainModel
from drillstring.torque_budget import (_physical, band_rms, budget_summary, record_window, torque_budget)

pytestmark = pytest.mark.usefixtures("one_blas_thread")


@pytest.fixture(scope="module")
def contact_run():
    """Narrow hole (0.30 m): permanent contact at (160 kN, 105 rpm), mesh n, 60 modes, 30 s."""
    p = load_model().replace_value("borehole.diameter", 0.30)
    model = TimeDomainModel(p, "n", 160e3, kind="reduced", n_modes=60)
    return model, record_window(model, 105.0, "rayleigh", duration=30.0, steady_fraction=0.5)


def test_budget_torques_are_the_applied_ones(contact_run):
    model, win = contact_run
    b = torque_budget(model, win)
    s, dt = win.start, win.dt
    q = _physical(model, win.x)
    n = s + 7  # a step of the window proper
    qd = (q[n] - q[n - 1]) / dt
    qdd = (q[n] - 2 * q[n - 1] + q[n - 2]) / dt**2
    f = model.nonlinear_forces(q[n][None], qd[None], qdd[None], np.array([win.Omega * win.t[n]]), np.array([win.Omega]))
    applied = f[0, PHI::DOF_PER_NODE]
    budget = b["contact_nodes"][n - s] + b["unbalance_nodes"][n - s]
    np.testing.assert_allclose(budget, applied, rtol=0, atol=1e-9 * np.abs(applied).max())
    assert np.abs(b["contact_nodes"][n - s]).max() > 0  # contact at that step


def test_budget_contact_terms_are_their_closed_forms(contact_run):
    """At a few steps of the window, from the stored state: N = k_s (r - r_c) on the touching nodes, the slip
    u = R_o phi_dot + (v w_dot - w v_dot) / r, the friction force -mu N tanh(V_r u) along t = (-n_z, n_y);
    Coulomb -mu N R_o sign(u), regularisation -mu N R_o (tanh(V_r u) - sign(u)) and the eccentric arm
    -(e x f)_x with the mass centre's e = e_node (cos psi, sin psi), summed over the nodes.

    The run's V_r = 1e4 s/m saturates tanh at its slip speeds (the regularisation term is nil), so the
    same states are also evaluated with V_r = 1 s/m, where the regularisation is a sizeable share."""
    model, win = contact_run
    soft = TimeDomainModel(model.params.replace_value("contact.friction_regularisation", 1.0), "n", 160e3,
                           kind="reduced", n_modes=60, modal=model.modal)
    _check_contact_terms(model, win, torque_budget(model, win))
    soft_terms = _check_contact_terms(soft, win, torque_budget(soft, win))
    assert all(abs(reg) > 0.01 * scale for reg, scale in soft_terms), soft_terms  # not nil with the soft law


def _check_contact_terms(model, win, b):
    p = model.params
    k, mu, vr = p.contact_stiffness, p.friction_coefficient, p.friction_regularisation
    s, dt = win.start, win.dt
    q = _physical(model, win.x)
    ro, rc = model.R_o, model.r_c
    checked = []  # (regularisation term, its scale) at each step
    for n in (s + 7, (s + win.t.size) // 2, win.t.size - 1):
        qd = (q[n] - q[n - 1]) / dt
        v, w = q[n, V::DOF_PER_NODE], q[n, W::DOF_PER_NODE]
        vd, wd = qd[V::DOF_PER_NODE], qd[W::DOF_PER_NODE]
        phi_abs = q[n, PHI::DOF_PER_NODE] + win.Omega * win.t[n]
        phid_abs = qd[PHI::DOF_PER_NODE] + win.Omega
        r = np.hypot(v, w)
        on = r > rc
        assert on.any(), n
        ny, nz = v[on] / r[on], w[on] / r[on]
        N = k * (r[on] - rc[on])
        u = ro[on] * phid_abs[on] + (v[on] * wd[on] - w[on] * vd[on]) / r[on]
        friction = -mu * N * np.tanh(vr * u)  # along t
        fy, fz = -N * ny - friction * nz, -N * nz + friction * ny
        psi = phi_abs[on] + model.node_phase[on]
        ey, ez = model.node_e[on] * np.cos(psi), model.node_e[on] * np.sin(psi)
        scale = np.sum(mu * N * ro[on])
        assert b["coulomb"][n - s] == pytest.approx(np.sum(-mu * N * ro[on] * np.sign(u)), rel=1e-9)
        assert b["regularisation"][n - s] == pytest.approx(
            np.sum(-mu * N * ro[on] * (np.tanh(vr * u) - np.sign(u))), abs=1e-9 * scale)
        assert b["eccentric_arm"][n - s] == pytest.approx(np.sum(-(ey * fz - ez * fy)), abs=1e-9 * scale)
        assert abs(b["eccentric_arm"][n - s]) > 1e-6 * scale  # the mass-centre lever arm is in use
        checked.append((b["regularisation"][n - s], scale))
    return checked


def test_linear_check_reproduces_the_driven_band(contact_run):
    """Measured on this run: 0.98 of the simulated RMS in the driven band (contact and unbalance)."""
    model, win = contact_run
    out = budget_summary(model, win)
    assert out["touching_share"] == 1.0
    ratio = out["linear"]["contact_and_unbalance"]["band_rms_over_simulated"]["driven"]
    assert abs(ratio - 1.0) < 0.1, ratio
    assert out["bit_speed"]["band_rms_rad_s"]["driven"] > 0.1  # a real driven fluctuation (rad/s)


def test_band_rms_is_parseval():
    dt, n = 0.01, 4000
    t = np.arange(n) * dt
    a = 3.0 * np.sin(2 * np.pi * 2.5 * t) + 0.5 * np.sin(2 * np.pi * 20.0 * t) + 7.0
    bands = {"low": (0.0, 1.0), "mid": (1.0, 10.0), "high": (10.0, 50.0)}
    r = band_rms(a, dt, bands)
    assert r["low"] < 1e-12
    assert r["mid"] == pytest.approx(3.0 / np.sqrt(2), rel=1e-12)
    assert r["high"] == pytest.approx(0.5 / np.sqrt(2), rel=1e-12)
    assert np.sqrt(sum(v**2 for v in r.values())) == pytest.approx(np.std(a), rel=1e-12)


@pytest.mark.parametrize("regularisation", [1.0e4, 1.0])
def test_energy_balance_closes_to_round_off(regularisation):
    """Every step of a run with contact (narrow hole, the first contact after 2 s): the powers of the bit,
    the friction's Coulomb and regularisation parts, the eccentric arm, the unbalance, the damping and the
    top drive add up to the rate of the scheme's discrete energy (kinetic at n +- 1/2 plus
    1/2 x_n K x_{n+1}) to round-off, and the terms other than the constant load's to the rate of the
    oscillation energy about the static twist.  The identity is the central-difference step itself, so a
    force missing from the budget, a term evaluated at another state or a speed other than the centred
    one breaks it.  V_r = 1 s/m makes the regularisation part a sizeable term."""
    from drillstring.torque_budget import POWER_TERMS, STATIC_TERMS, energy_balance, energy_windows

    p = load_model().replace_value("borehole.diameter", 0.30).replace_value("contact.friction_regularisation",
                                                                            regularisation)
    model = TimeDomainModel(p, "n", 160e3, kind="reduced", n_modes=60)
    win = record_window(model, 105.0, "rayleigh", duration=15.0, steady_fraction=1.0)
    eb = energy_balance(model, win)
    P = eb["power"]
    scale = sum(np.abs(P[k]) for k in POWER_TERMS)
    total = (eb["kinetic_after"] + eb["strain_after"] - eb["kinetic_before"] - eb["strain_before"]) / eb["dt"]
    np.testing.assert_array_less(np.abs(total - sum(P[k] for k in POWER_TERMS)), 1e-9 * scale + 1e-9)
    osc = (eb["kinetic_after"] + eb["oscillation_strain_after"] - eb["kinetic_before"]
           - eb["oscillation_strain_before"]) / eb["dt"]
    np.testing.assert_array_less(np.abs(osc - sum(P[k] for k in POWER_TERMS if k not in STATIC_TERMS)),
                                 1e-9 * scale + 1e-9)
    assert 1.0 < eb["first_contact_s"] < 10.0
    windows = energy_windows(eb, bin_s=5.0)
    assert windows[0]["t1"] == pytest.approx(eb["first_contact_s"]) and windows[0]["work_J"]["coulomb"] == 0.0
    after = windows[1:]
    for k in ("bit", "coulomb", "eccentric_arm", "unbalance", "damping"):
        assert max(abs(w["work_J"][k]) for w in after) > 1e-3 * after[0]["work_scale_J"], k  # every term acts
    assert all(w["work_J"]["damping"] < 0 for w in windows)  # structural damping only dissipates
    assert all(w["slip_dissipation_W"] >= 0 for w in windows)  # friction only dissipates in the slip
    reg = max(abs(w["work_J"]["regularisation"]) for w in after) / max(abs(w["work_J"]["coulomb"]) for w in after)
    assert (reg > 0.05) if regularisation == 1.0 else (reg < 0.01), reg
    for w in windows:
        assert abs(w["residual_J"]) < 1e-9 * w["work_scale_J"] and abs(w["oscillation_residual_J"]) < 1e-9 * w["work_scale_J"]
