"""The unbalance of the eccentric BHA sections (drillstring.unbalance, Sec. 3.4): the element forces
against the centrifugal force of each section in rigid rotation, and the model's relative coordinates
carrying the same force."""

from __future__ import annotations

import math

import numpy as np
import pytest

from drillstring.fem import DOF_PER_NODE, PHI, V, W
from drillstring.timedomain import TimeDomainModel
from time_domain_setup import WOB, default_modal, no_contact, params  # noqa: F401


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


def test_eccentric_elements_forces_and_load_on_every_dof_against_the_element_integrals(params):
    """EccentricElements at a state with a uniform lateral acceleration, a uniform torsion speed and
    acceleration and no deflection: psi = theta + alpha_0 is constant on each element, so the force densities
    (the module's Eqs. 3.40-3.41, 3.44) are constants and their work on the cubic Hermite (v, w) and linear
    (phi) shape functions is in closed form: h/2 on each node's translation and angle, +-h^2/12 on the
    slopes (theta_z = v', theta_y = -w').  The element data come from the section table, not the model's
    element properties; the linear load (per Omega^2, a rigid rotation) is the same integral with complex
    amplitudes.  The phases are set to 0.3, 1.1, 2.0, 4.0 rad (the model's 0 and pi could not tell e^(j alpha_0)
    from its conjugate)."""
    from drillstring.fem import THETA_Y, THETA_Z, DrillString
    from drillstring.unbalance import EccentricElements

    for k, phase in enumerate((0.0, 0.3, 1.1, 2.0, 4.0)):
        params = params.replace_value(f"sections.{k}.eccentricity_phase", phase)
    ds = DrillString(params, "n", WOB)
    ecc = EccentricElements.of_string(ds, params.density)
    n_all = DOF_PER_NODE * ds.mesh.n_nodes
    theta, Omega, beta, a_v, a_w = 0.9, 7.0, 0.6, 0.3, -0.2
    q = np.zeros((1, n_all))
    qd, qdd = np.zeros_like(q), np.zeros_like(q)
    qd[0, PHI::DOF_PER_NODE] = Omega  # absolute torsion speed
    qdd[0, PHI::DOF_PER_NODE] = beta
    qdd[0, V::DOF_PER_NODE], qdd[0, W::DOF_PER_NODE] = a_v, a_w
    got = np.zeros_like(q)
    ecc.add_forces(q, qd, qdd, np.array([theta]), got)

    expected = np.zeros(n_all)
    load = {"y": np.zeros(n_all, complex), "z": np.zeros(n_all, complex)}
    eccentric = []
    for el, (h, k) in enumerate(zip(ds.mesh.length, ds.mesh.section_of_element)):
        s = params.sections[k]
        rho_A_e = params.density * math.pi / 4 * (s.outer_diameter**2 - s.inner_diameter**2) \
            * s.eccentricity_ratio * s.outer_diameter
        if rho_A_e == 0:
            continue
        eccentric.append(el)
        c, sn = math.cos(theta + s.eccentricity_phase), math.sin(theta + s.eccentricity_phase)
        f_v = rho_A_e * (Omega**2 * c + beta * sn)
        f_w = rho_A_e * (Omega**2 * sn - beta * c)
        f_phi = -rho_A_e * (a_w * c - a_v * sn)
        amp = rho_A_e * complex(math.cos(s.eccentricity_phase), math.sin(s.eccentricity_phase))
        for node, slope_sign in ((el, 1.0), (el + 1, -1.0)):  # int N_2 = h^2/12, int N_4 = -h^2/12
            d = DOF_PER_NODE * node
            expected[d + V] += f_v * h / 2
            expected[d + THETA_Z] += slope_sign * f_v * h**2 / 12
            expected[d + W] += f_w * h / 2
            expected[d + THETA_Y] -= slope_sign * f_w * h**2 / 12
            expected[d + PHI] += f_phi * h / 2
            load["y"][d + V] += amp * h / 2
            load["y"][d + THETA_Z] += slope_sign * amp * h**2 / 12
            load["z"][d + W] += -1j * amp * h / 2
            load["z"][d + THETA_Y] -= slope_sign * (-1j * amp) * h**2 / 12
    assert ecc.elements.tolist() == eccentric and ecc.size > 0
    scale = np.abs(expected).max()
    np.testing.assert_allclose(got[0], expected, rtol=0, atol=1e-12 * scale)
    for f in ("y", "z"):
        np.testing.assert_allclose(ecc.load(n_all)[f], load[f], rtol=0, atol=1e-12 * np.abs(load[f]).max())
