"""The oracle of the central-difference integrator: the textbook scheme over the full DOF vector.

:func:`simulate_reference` integrates the equations the library integrates (same scheme, same initial state,
same implicit bit torque, same divergence handling) in a form written independently of
:mod:`drillstring.integrator`: it builds ``M``, ``C`` and ``K`` of each family as dense matrices from the
string's nodal matrices and the damping laws (a reduced model's in the modal form of its kept modes),
advances the central difference in
its velocity form

    (M + dt/2 C) v_{n+1/2} = (M - dt/2 C) v_{n-1/2} + dt (F_n - K x_n),    x_{n+1} = x_n + dt v_{n+1/2},

(the same scheme as ``M (x_{n+1} - 2 x_n + x_{n-1}) / dt^2 + C (x_{n+1} - x_{n-1}) / (2 dt) + K x_n = F_n``)
with a Cholesky solve per step, and solves the bit torque at the centred bit speed
``(v_{n+1/2} + v_{n-1/2}) / 2`` by Newton's method with the law's analytic slope, to convergence.  Every step
projects the state onto every DOF and evaluates :meth:`TimeDomainModel.nonlinear_forces` there.  It shares no
set-up with the integrator (no run settings, damping operators or step operators of the library); the tests
of ``tests/test_kernel.py`` compare the library's kernels with it.
"""

from __future__ import annotations

import math
import time

import numpy as np
import scipy.linalg

from drillstring.config import ConfigError
from drillstring.damping import damping_model, lateral_damping_matrix, law
from drillstring.fem import DOF_PER_NODE, PHI, V, W
from drillstring.forces import bit_torque
from drillstring.integrator import SimulationResult
from drillstring.timedomain import DivergenceError, TimeDomainModel


def _bit_torque_slope(wob, w, a0, a1, a2, a3):
    """d T_bit / d w of ``T_bit = W_ob a0 (tanh(a1 w) + a2 w / (1 + a3 w^2))`` (Eq. 3.52)."""
    return wob * a0 * (a1 / np.cosh(a1 * w) ** 2 + a2 * (1.0 - a3 * w * w) / (1.0 + a3 * w * w) ** 2)


def _family_matrices(model: TimeDomainModel, names, lateral_modal_damping):
    """Dense ``M``, ``K`` of each family and ``C`` of each member, in the model's coordinates.

    Full model: the nodal family blocks, ``C_T = b1 M_T + b2 K_T`` (Eq. 4.2), lateral ``b_L1 M + b_L2 K`` for
    the Rayleigh law (Eq. 4.6) and ``M Phi diag(2 xi w) Phi^T M`` over every mode of the family for the others
    (chapter 4).  Reduced model: ``P^T M P`` on the kept modes, ``K`` and ``C`` in their modal form,
    ``diag(w^2)``, ``diag(b1 + b2 w^2)`` and ``diag(2 xi(w) w)`` (projecting the nodal ``K``, or a lateral law
    that grows like ``w^5`` over every mode, would carry round-off of their largest entries: 1e-8 of the
    lowest mode's on mesh 4n), or the given modal damping matrices (one per member, or per group of
    consecutive members).  Returns ``{family: (M, K, [C of member i])}``.
    """
    p, ds = model.params, model.string
    b1, b2 = p.damping["torsional_b1"], p.damping["torsional_b2"]
    out = {}
    for f, fam in model.families.items():
        Mf, Kf = ds.block(ds.M, f), ds.block(ds.K, f)
        laws = {name: damping_model(p, name, model.omega_1) for name in set(names)}
        if fam.P is None:  # full model
            M, K = Mf, Kf
            if f == "torsion":
                Cs = {name: b1 * Mf + b2 * Kf for name in laws}
            else:
                modes = model.modal.families[f]
                Cs = {name: (dm.dimensional_coefficients["b_L1"] * Mf + dm.dimensional_coefficients["b_L2"] * Kf
                             if name == "rayleigh" else lateral_damping_matrix(Mf, modes.shapes, modes.omega, dm))
                      for name, dm in laws.items()}
        else:
            w = fam.omega
            M, K = fam.P.T @ Mf @ fam.P, np.diag(w**2)
            if f == "torsion":
                Cs = {name: np.diag(b1 + b2 * w**2) for name in laws}
            else:
                Cs = {name: np.diag(2.0 * dm.ratio(w) * w) for name, dm in laws.items()}
        if f != "torsion" and lateral_modal_damping is not None:
            lm = np.asarray(lateral_modal_damping, dtype=float)
            per = len(names) // lm.shape[0]
            C = [lm[i // per] for i in range(len(names))]
        else:
            C = [Cs[name] for name in names]
        out[f] = (0.5 * (M + M.T), K, C)
    return out


def simulate_reference(model: TimeDomainModel, rpm, damping="rayleigh", duration: float = 100.0, dt: float | None = None,
                       output_dt: float = 0.01, steady_fraction: float | None = None, lateral_modal_damping=None,
                       on_divergence: str = "raise", progress=None, check_every: int = 100,
                       initial_state: str | None = None, initial_displacement: dict | None = None,
                       initial_velocity: dict | None = None) -> SimulationResult:
    """The textbook central-difference loop, the oracle of :class:`drillstring.integrator.CentralDifference`.

    Same arguments as :func:`drillstring.integrator.simulate` (without ``kernel`` and ``damping_form``); the
    run settings are read here from their definitions: ``dt`` (default ``analysis.time_step_*``), ``round(duration
    / dt)`` steps, a sample every ``round(output_dt / dt)`` steps, the steady window the last
    ``steady_fraction`` (default ``analysis.steady_state_fraction``) of the steps.
    """
    t_wall = time.perf_counter()
    p, ds = model.params, model.string
    rpm = np.atleast_1d(np.asarray(rpm, dtype=float))
    B = rpm.size
    Omega = rpm * (2.0 * math.pi / 60.0)
    dt = p.analysis["time_step_reduced" if model.kind == "reduced" else "time_step_full"] if dt is None else dt
    steady_fraction = p.analysis["steady_state_fraction"] if steady_fraction is None else steady_fraction
    initial_state = p.analysis["initial_state"] if initial_state is None else initial_state
    if initial_state not in ("rest", "rigid_rotation"):
        raise ConfigError(f"initial_state = {initial_state!r}: allowed are ['rest', 'rigid_rotation']")
    n_steps = int(round(duration / dt))
    every = max(1, int(round(output_dt / dt)))
    steady_start_step = int(math.floor((1.0 - steady_fraction) * n_steps))
    names = [damping] * B if isinstance(damping, str) else list(damping)
    for name in names:
        law(name)
    fams = model.families
    mats = _family_matrices(model, names, lateral_modal_damping)

    # (M + dt/2 C) factorised once per distinct C, (M - dt/2 C) beside it: the members sharing a C in one group
    groups = {}
    for f, (M, K, C) in mats.items():
        by_matrix = {}
        for i, Ci in enumerate(C):
            by_matrix.setdefault(id(Ci), (Ci, []))[1].append(i)
        groups[f] = [(scipy.linalg.cho_factor(M + 0.5 * dt * Ci), M - 0.5 * dt * Ci, np.array(members))
                     for Ci, members in by_matrix.values()]

    def lhs_solve(f, R):
        """Row i of the result: (M + dt/2 C_i)^-1 R_i."""
        out = np.empty_like(R)
        for factor, _, members in groups[f]:
            out[members] = scipy.linalg.cho_solve(factor, R[members].T).T
        return out

    def rhs_product(f, X):
        """Row i: (M - dt/2 C_i) X_i."""
        out = np.empty_like(X)
        for _, explicit, members in groups[f]:
            out[members] = X[members] @ explicit.T
        return out

    # the bit torque: on the bit's torsion coordinate e (the bit row of the torsion modes, or the bit DOF)
    tors = fams["torsion"]
    e_bit = np.zeros(model.family_all["torsion"].size)
    e_bit[np.flatnonzero(model.family_all["torsion"] == DOF_PER_NODE * (ds.mesh.n_nodes - 1) + PHI)[0]] = 1.0
    e_bit = e_bit if tors.P is None else tors.P.T @ e_bit
    g_bit = lhs_solve("torsion", np.broadcast_to(e_bit, (B, e_bit.size)).copy())  # (M + dt/2 C)^-1 e
    gamma = g_bit @ e_bit
    br = p.bit_rock
    law_args = (br["a0"], br["a1"], br["a2"], br["a3"])
    # the top drive at Omega, the rigid rotation taken out (Eq. 3.49): -(C_T 1) Omega on the free torsion DOF
    all_tors = DOF_PER_NODE * np.arange(ds.mesh.n_nodes) + PHI
    CT_all = (p.damping["torsional_b1"] * ds.mass_all[all_tors][:, all_tors]
              + p.damping["torsional_b2"] * ds.stiffness_all[all_tors][:, all_tors])
    CT1 = np.asarray(CT_all @ np.ones(all_tors.size)).ravel()
    f_top = tors.to_generalised(-np.outer(Omega, CT1[model.family_all["torsion"] // DOF_PER_NODE]))

    # initial state: x_0, xd_0 (relative coordinates), a_0 = M^-1 (F_0 - C xd_0 - K x_0), v_{-1/2} = xd_0 - dt/2 a_0
    x = {f: np.zeros((B, fam.n)) for f, fam in fams.items()}
    xd0 = {f: np.zeros((B, fam.n)) for f, fam in fams.items()}
    if initial_state == "rest":  # every free torsion DOF at -Omega relative to the rigid rotation
        ud = -np.outer(Omega, np.ones(model.family_all["torsion"].size))
        Mt_nodal = ds.block(ds.M, "torsion")
        xd0["torsion"] = ud if tors.P is None else np.linalg.solve(mats["torsion"][0], (ud @ Mt_nodal @ tors.P).T).T
    for given, target in ((initial_displacement, x), (initial_velocity, xd0)):
        for f, value in (given or {}).items():
            if f not in fams:
                raise ConfigError(f"initial state: unknown family {f!r}; allowed are {list(fams)}")
            target[f] = target[f] + np.broadcast_to(np.asarray(value, dtype=float), (B, fams[f].n))

    def physical(xs):
        q = np.zeros((B, model.n_all))
        for f, fam in fams.items():
            q[:, model.family_all[f]] = fam.to_physical(xs[f])
        return q

    F0 = model.nonlinear_forces(physical(x), physical(xd0), np.zeros((B, model.n_all)), np.zeros(B), Omega,
                                include_bit=True)
    v_half = {}
    for f, fam in fams.items():
        M, K, C = mats[f]
        G = fam.to_generalised(F0[:, model.family_all[f]]) - np.stack([C[i] @ xd0[f][i] for i in range(B)]) - x[f] @ K
        if f == "torsion":
            G = G + f_top
        v_half[f] = xd0[f] - 0.5 * dt * np.linalg.solve(M, G.T).T

    n_out = n_steps // every + 1
    rec_t = np.arange(n_out) * every * dt
    rec_bit = np.full((B, n_out), np.nan)
    rec_v = np.full((B, n_out), np.nan)
    rec_w = np.full((B, n_out), np.nan)
    rec_r = np.full((B, n_out), np.nan)
    s_max = np.full(B, -np.inf)
    s_min = np.full(B, np.inf)
    r_steady = np.zeros(B)
    contact_any = np.zeros(B, bool)
    contact_steady = np.zeros(B, bool)
    first_contact = np.full(B, np.nan)
    contact_nodes = np.zeros((B, ds.mesh.n_nodes), bool)
    r_obs_steady = np.zeros(B)
    diverged = np.zeros(B, bool)
    diverged_t = np.full(B, np.nan)
    rc = ds.clearance
    obs = ds.observation_node()
    ir = 0

    def blown_up(q):
        return ~np.isfinite(q).all(axis=1) | (np.abs(q).max(axis=1) > 1e3)

    def mark_diverged(bad, when: str, t_mark: float):
        """Raise for the first newly diverged member, or flag the new ones (on_divergence='flag')."""
        new = bad & ~diverged
        if not new.any():
            return
        if on_divergence == "raise":
            i = int(np.flatnonzero(new)[0])
            raise DivergenceError(
                f"simulation diverged: case {i} (W_ob = {model.wob / 1e3:g} kN, {rpm[i]:g} rpm, damping "
                f"{names[i]!r}, {model.kind} model) became non-finite or exceeded 1 km {when} (dt = {dt:g} s)")
        diverged[new] = True
        diverged_t[new] = t_mark

    q_all = physical(x)
    q_prev_all = physical({f: x[f] - dt * v_half[f] for f in fams})  # x_{-1}
    a_prev_all = np.zeros((B, model.n_all))
    for n in range(n_steps + 1):
        tn = n * dt
        F = model.nonlinear_forces(q_all, (q_all - q_prev_all) / dt, a_prev_all, Omega * tn, Omega)
        v_new = {}
        for f, fam in fams.items():
            G = fam.to_generalised(F[:, model.family_all[f]])
            if f == "torsion":
                G = G + f_top
            v_new[f] = lhs_solve(f, rhs_product(f, v_half[f]) + dt * (G - x[f] @ mats[f][1]))
        # the bit torque at the centred bit speed w = (u + u_old) / 2 + Omega, u = e . v_{n+1/2}:
        # u = u* - dt gamma T(w), solved by Newton's method
        u_star, u_old = v_new["torsion"] @ e_bit, v_half["torsion"] @ e_bit
        u = u_star.copy()
        for _ in range(30):
            w = 0.5 * (u + u_old) + Omega
            step = (u - u_star + dt * gamma * bit_torque(model.wob, w, *law_args)) \
                / (1.0 + 0.5 * dt * gamma * _bit_torque_slope(model.wob, w, *law_args))
            u = u - step
            if np.all(np.abs(step) <= 1e-14 * (np.abs(u) + Omega)) or diverged.all():
                break
        else:
            if not np.all(diverged | ~np.isfinite(u) | (np.abs(step) <= 1e-14 * (np.abs(u) + Omega))):
                raise AssertionError(f"the bit torque's Newton iteration did not converge at step {n}")
        wbit = 0.5 * (u + u_old) + Omega
        v_new["torsion"] = v_new["torsion"] - (dt * bit_torque(model.wob, wbit, *law_args))[:, None] * g_bit
        x_new = {f: x[f] + dt * v_new[f] for f in fams}

        # record (the centred bit speed is known now)
        r_nodes = np.hypot(q_all[:, V::DOF_PER_NODE], q_all[:, W::DOF_PER_NODE])
        ratio = np.max(r_nodes / rc, axis=1)
        touch_nodes = r_nodes > rc
        touching = np.any(touch_nodes, axis=1)
        first_contact[touching & np.isnan(first_contact)] = tn
        contact_any |= touching
        if n >= steady_start_step:
            s_max = np.maximum(s_max, wbit)
            s_min = np.minimum(s_min, wbit)
            r_steady = np.maximum(r_steady, ratio)
            contact_steady |= touching
            contact_nodes |= touch_nodes
            r_obs_steady = np.maximum(r_obs_steady, r_nodes[:, obs] / rc[obs])
        if n % every == 0 and ir < n_out:
            rec_bit[:, ir] = wbit
            rec_v[:, ir] = q_all[:, DOF_PER_NODE * obs + V]
            rec_w[:, ir] = q_all[:, DOF_PER_NODE * obs + W]
            rec_r[:, ir] = ratio
            ir += 1
        if n == n_steps:
            break
        # advance
        q_new_all = physical(x_new)
        a_prev_all = (q_new_all - 2 * q_all + q_prev_all) / dt**2
        x, v_half = x_new, v_new
        q_prev_all, q_all = q_all, q_new_all
        if n % check_every == 0:
            mark_diverged(blown_up(q_all), f"at t = {tn:.4g} s", tn)
            if diverged.any():  # diverged members restart at rest so they cannot poison the batch
                for f in fams:
                    x[f][diverged] = 0.0
                    v_half[f][diverged] = 0.0
                for a in (q_all, q_prev_all, a_prev_all):
                    a[diverged] = 0.0
        if progress is not None and n % 1000 == 0:
            progress(n, n_steps)

    # a member that blew up after the last periodic check, or whose indicators are not finite
    mark_diverged(blown_up(q_all) | ~np.isfinite(s_max) | ~np.isfinite(s_min) | ~np.isfinite(r_steady),
                  f"by t = {duration:.4g} s", duration)
    for arr in (rec_bit, rec_v, rec_w, rec_r):
        arr[diverged] = np.nan
    for arr in (r_steady, r_obs_steady, first_contact, s_max, s_min):
        arr[diverged] = np.nan
    return SimulationResult(
        t=rec_t, bit_speed=rec_bit, v_obs=rec_v, w_obs=rec_w, radial_ratio_max=rec_r, rpm=rpm, wob=model.wob,
        damping=names, kind=model.kind, geometric=model.geometric_enabled, dt=dt,
        steady_bit_speed_max=s_max, steady_bit_speed_min=s_min, steady_radial_ratio_max=r_steady,
        contact_any=contact_any, contact_steady=contact_steady, diverged=diverged, diverged_time=diverged_t,
        wall_time_s=time.perf_counter() - t_wall, steady_start=steady_start_step * dt,
        observation_clearance=float(rc[obs]),
        first_contact_time=first_contact, contact_nodes_steady=contact_nodes,
        contact_observation=contact_nodes[:, obs].copy(), steady_radial_ratio_obs=r_obs_steady,
        node_x=ds.mesh.nodes.copy(), initial_state=initial_state,
    )
