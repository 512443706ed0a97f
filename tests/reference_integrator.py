"""The oracle of the central-difference integrator: the plain loop over the full DOF vector.

:func:`simulate_reference` integrates like :func:`drillstring.integrator.simulate` (same scheme, same
initial state, same implicit bit torque, same divergence handling) but in the most direct form: every
step projects the state onto every DOF, evaluates :meth:`TimeDomainModel.nonlinear_forces` there and
applies dense ``A^-1``.  The tests of ``tests/test_kernel.py`` compare the library's kernels with it.
"""

from __future__ import annotations

import time
from dataclasses import dataclass

import numpy as np

from drillstring.config import ConfigError
from drillstring.fem import DOF_PER_NODE, V, W
from drillstring.forces import bit_torque
from drillstring.integrator import SimulationResult, run_settings
from drillstring.timedomain import BatchOperator, DivergenceError, TimeDomainModel


@dataclass
class _Operators:
    """One family's ``M``, ``K``, ``(M + dt/2 C)^-1`` and the dense ``M`` of a full model."""

    M: BatchOperator
    K: BatchOperator
    Ainv: BatchOperator = None
    M_dense: np.ndarray | None = None


def simulate_reference(model: TimeDomainModel, rpm, damping="rayleigh", duration: float = 100.0, dt: float | None = None,
                       output_dt: float = 0.01, steady_fraction: float | None = None, lateral_modal_damping=None,
                       on_divergence: str = "raise", progress=None, check_every: int = 100,
                       initial_state: str | None = None, initial_displacement: dict | None = None,
                       initial_velocity: dict | None = None) -> SimulationResult:
    """The plain central-difference loop, the oracle of :class:`drillstring.integrator.CentralDifference`.

    Every step builds the full physical state vectors (all ``n_all`` DOF) and evaluates the
    forces of :meth:`TimeDomainModel.nonlinear_forces` on them, with the dense ("spectral") damping
    operators and the bit torque's Newton iteration in numpy.  Same arguments as
    :func:`drillstring.integrator.simulate` (without ``kernel`` and ``damping_form``).
    """
    t_wall = time.perf_counter()
    cfg = run_settings(model, rpm, duration, dt, output_dt, steady_fraction, initial_state)
    p = model.params
    rpm, B, Omega, dt, initial_state = cfg.rpm, cfg.B, cfg.Omega, cfg.dt, cfg.initial_state
    n_steps, every, steady_start_step = cfg.n_steps, cfg.every, cfg.steady_start_step
    names, Cops = model.damping_operators(damping, B, lateral_modal_damping, "spectral")  # dense operators

    fams = model.families
    if model.kind == "reduced":
        ops = {f: _Operators(BatchOperator("identity", None), BatchOperator("diag", fam.omega**2)) for f, fam in fams.items()}
    else:
        ds = model.string
        ops = {f: _Operators(BatchOperator("sparse", ds.M[fam.dof][:, fam.dof]), BatchOperator("sparse", ds.K[fam.dof][:, fam.dof]),
                                 M_dense=ds.block(ds.M, f))
               for f, fam in fams.items()}
    # A = M + dt/2 C and its inverse (one per distinct C)
    shared = {}
    for f, fam in fams.items():
        C = Cops[f]
        if model.kind == "reduced" and id(C) in shared:  # same C (and M = I) as another family
            ops[f].Ainv = shared[id(C)]
        elif model.kind == "reduced" and C.kind == "diag":
            A = 1.0 + 0.5 * dt * C.data
            ops[f].Ainv = BatchOperator("diag", 1.0 / A)
        else:
            Mmat = np.eye(fam.n) if model.kind == "reduced" else ops[f].M_dense
            if C.kind in ("dense_batch",):
                A = Mmat[None] + 0.5 * dt * C.data
                ops[f].Ainv = BatchOperator("dense_batch", np.linalg.inv(A))
            else:
                Cm = np.diag(C.data) if C.kind == "diag" else C.data
                A = Mmat + 0.5 * dt * Cm
                ops[f].Ainv = BatchOperator("dense", np.linalg.inv(A))
        shared[id(C)] = ops[f].Ainv

    # rank-one data for the implicit bit torque: e = P_t[bit_row]; g = A^-1 e; gamma = e.g
    tors = fams["torsion"]
    e_bit = tors.P[model.bit_row].copy() if tors.P is not None else np.eye(tors.n)[model.bit_row]
    g_bit = ops["torsion"].Ainv(np.broadcast_to(e_bit, (B, tors.n)).copy())
    gamma = g_bit @ e_bit
    br = p.bit_rock
    f_top = tors.to_generalised(model.topdrive_force(Omega))

    # state
    x = {f: np.zeros((B, fam.n)) for f, fam in fams.items()}
    x_prev = {f: np.zeros((B, fam.n)) for f, fam in fams.items()}
    a_prev_all = np.zeros((B, model.n_all))
    # initial velocity in relative coordinates: zero (rigid rotation at Omega), or -Omega on every free
    # torsion DOF (absolute rest).  Generalised: xd_0 = P^T M ud_0 (mass-normalised modes) or ud_0.
    xd0 = {f: np.zeros((B, fam.n)) for f, fam in fams.items()}
    if initial_state == "rest":
        ud_t = -np.outer(Omega, np.ones(tors.dof.size))
        if model.kind == "reduced":
            ds = model.string
            xd0["torsion"] = (ud_t @ ds.block(ds.M, "torsion")) @ tors.P
        else:
            xd0["torsion"] = ud_t
    # x_{-1} = x_0 - dt xd_0 + dt^2/2 a_0, a_0 = M^-1 (F_0 - C xd_0 - K x_0)
    for given, target in ((initial_displacement, x), (initial_velocity, xd0)):
        for f, value in (given or {}).items():
            if f not in fams:
                raise ConfigError(f"initial state: unknown family {f!r}; allowed are {list(fams)}")
            value = np.broadcast_to(np.asarray(value, dtype=float), (B, fams[f].n))
            target[f] = target[f] + value
    q_all0 = np.zeros((B, model.n_all))
    qd_all0 = np.zeros((B, model.n_all))
    for f, fam in fams.items():
        q_all0[:, model.family_all[f]] = fam.to_physical(x[f])
        qd_all0[:, model.family_all[f]] = fam.to_physical(xd0[f])
    F0 = model.nonlinear_forces(q_all0, qd_all0, np.zeros_like(q_all0), np.zeros(B), Omega, include_bit=True)
    for f, fam in fams.items():
        G = fam.to_generalised(F0[:, model.family_all[f]]) - Cops[f](xd0[f]) - ops[f].K(x[f])
        if f == "torsion":
            G = G + f_top
        a0 = G if model.kind == "reduced" else np.linalg.solve(ops[f].M_dense, G.T).T
        x_prev[f] = x[f] - dt * xd0[f] + 0.5 * dt**2 * a0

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
    contact_nodes = np.zeros((B, model.string.mesh.n_nodes), bool)
    r_obs_steady = np.zeros(B)
    diverged = np.zeros(B, bool)
    diverged_t = np.full(B, np.nan)
    rc = model.r_c
    obs = model.obs_node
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

    def physical(xs):
        q = np.zeros((B, model.n_all))
        for f, fam in fams.items():
            q[:, model.family_all[f]] = fam.to_physical(xs[f])
        return q

    q_all = physical(x)
    q_prev_all = physical(x_prev)
    for n in range(n_steps + 1):
        tn = n * dt
        theta = Omega * tn
        qd_all = (q_all - q_prev_all) / dt
        F = model.nonlinear_forces(q_all, qd_all, a_prev_all, theta, Omega)
        x_new = {}
        for f, fam in fams.items():
            G = fam.to_generalised(F[:, model.family_all[f]])
            if f == "torsion":
                G = G + f_top
            # (M + dt/2 C) x_{n+1} = dt^2 (F - K x_n) + 2 M x_n - (M - dt/2 C) x_{n-1}, rewritten with
            # M - dt/2 C = 2 M - A so that one product with A^-1 (and none with C) is needed:
            x_new[f] = x_prev[f] + ops[f].Ainv(dt**2 * (G - ops[f].K(x[f])) + 2.0 * ops[f].M(x[f] - x_prev[f]))
        # implicit bit torque at the centred bit speed: s = s* - dt^2 gamma T((s - s_prev)/(2 dt) + Omega)
        xt = x_new["torsion"]
        s_star = xt @ e_bit
        s_prev = x_prev["torsion"] @ e_bit
        s = s_star.copy()
        for _ in range(6):
            wbit = (s - s_prev) / (2 * dt) + Omega
            T = bit_torque(model.wob, wbit, br["a0"], br["a1"], br["a2"], br["a3"])
            h = 1e-6 * np.maximum(1.0, np.abs(wbit))
            dT = (bit_torque(model.wob, wbit + h, br["a0"], br["a1"], br["a2"], br["a3"]) - T) / h
            res = s - s_star + dt**2 * gamma * T
            s = s - res / (1.0 + dt**2 * gamma * dT / (2 * dt))
        wbit = (s - s_prev) / (2 * dt) + Omega
        T = bit_torque(model.wob, wbit, br["a0"], br["a1"], br["a2"], br["a3"])
        x_new["torsion"] = xt - (dt**2 * T)[:, None] * g_bit

        # record (centred bit speed is known now)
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
        x_prev, x = x, x_new
        q_prev_all, q_all = q_all, q_new_all
        if n % check_every == 0:
            mark_diverged(blown_up(q_all), f"at t = {tn:.4g} s", tn)
            if diverged.any():
                # freeze diverged members at zero so they cannot poison the batch
                for f in fams:
                    x[f][diverged] = 0.0
                    x_prev[f][diverged] = 0.0
                q_all[diverged] = 0.0
                q_prev_all[diverged] = 0.0
                a_prev_all[diverged] = 0.0
        if progress is not None and n % 1000 == 0:
            progress(n, n_steps)

    # a member that blew up after the last periodic check, or whose indicators are not finite
    mark_diverged(blown_up(q_all) | ~np.isfinite(s_max) | ~np.isfinite(s_min) | ~np.isfinite(r_steady),
                  f"by t = {duration:.4g} s", duration)
    for arr in (rec_bit, rec_v, rec_w, rec_r):
        arr[diverged] = np.nan
    r_steady[diverged] = np.nan
    r_obs_steady[diverged] = np.nan
    first_contact[diverged] = np.nan
    s_max[diverged] = np.nan
    s_min[diverged] = np.nan
    return SimulationResult(
        t=rec_t, bit_speed=rec_bit, v_obs=rec_v, w_obs=rec_w, radial_ratio_max=rec_r, rpm=rpm, wob=model.wob,
        damping=names, kind=model.kind, geometric=model.geometric_enabled, dt=dt,
        steady_bit_speed_max=s_max, steady_bit_speed_min=s_min, steady_radial_ratio_max=r_steady,
        contact_any=contact_any, contact_steady=contact_steady, diverged=diverged, diverged_time=diverged_t,
        wall_time_s=time.perf_counter() - t_wall, steady_start=steady_start_step * dt,
        observation_clearance=float(rc[obs]),
        first_contact_time=first_contact, contact_nodes_steady=contact_nodes,
        contact_observation=contact_nodes[:, obs].copy(), steady_radial_ratio_obs=r_obs_steady,
        node_x=model.string.mesh.nodes.copy(), initial_state=initial_state,
    )
