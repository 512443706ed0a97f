"""The time-domain model (drillstring.timedomain, Secs. 3.3-3.4): its nonlinear forces at a state worked out
by hand, the families a reduced model keeps and the ensemble's lateral start.  The integrator's physics is in
tests/test_integrator.py, the unbalance in tests/test_unbalance.py.
"""

from __future__ import annotations

import numpy as np
import pytest

from drillstring import load_model
from drillstring.fem import DOF_PER_NODE, PHI, V, W
from drillstring.integrator import simulate
from drillstring.timedomain import TimeDomainModel
from time_domain_setup import WOB, default_modal, no_eccentricity, params  # noqa: F401

pytestmark = pytest.mark.usefixtures("one_blas_thread")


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
    from drillstring.ensembles import ensemble_directions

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


def test_the_first_lateral_decay_rate_is_half_the_first_modal_damping(params):
    """The settled window's rate xi_1 omega_1 of each member's law is half the first diagonal term 2 xi_1 omega_1 of
    the law's modal damping (the other route to the same ratio); a member of random damping has none."""
    model = TimeDomainModel(params, "n", WOB, kind="reduced", n_modes=10)
    rate = model.first_lateral_decay_rate(["rayleigh", "polynomial", "custom", "rayleigh"])
    for i, law in ((0, "rayleigh"), (1, "polynomial")):
        assert rate[i] == pytest.approx(model.lateral_modal_damping(law)[0] / 2, rel=1e-12)
    assert np.isnan(rate[2]) and rate[3] == rate[0] and rate[0] != rate[1]
