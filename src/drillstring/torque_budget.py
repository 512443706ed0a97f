"""Torque budget of a run in its steady window, and a linear check of the torsional response to it.

Where does the bit's speed fluctuation come from?  A run is integrated as usual, its state is kept at
every step of the steady window (the last ``analysis.steady_state_fraction`` of the run), and from that
state the torques on the torsion DOF are evaluated with the model's own force functions:

* the wall contact (Eqs. 3.55-3.63), summed over the nodes, in three terms that add up to the torque
  the integrator applied: Coulomb friction ``-mu N R_0 sign(u)``, the regularisation
  ``-mu N R_0 (tanh(V_r u) - sign(u))`` of Eq. 3.60, and the eccentric part of the lever arm
  ``b = R_0 - e`` (Eq. 3.61; zero with ``contact.lever_arm: geometric_centre``).  Each term is
  :func:`drillstring.forces.wall_contact` evaluated with and without the part it measures, so no
  contact formula is written twice;
* the bit-rock torque (Eq. 3.52 corrected) at the centred bit speed the integrator used;
* the unbalance torque of the eccentric BHA (Eq. 3.44, ``-rho A e (w_tt cos psi - v_tt sin psi)``),
  summed over the torsion DOF.

The **linear check** predicts the bit-speed fluctuation from these torques through the string's
torsional transfer function: the torsion family of the model (its kept modes, modal damping
``b1 + b2 w^2``, the top drive held at its speed as in the runs), with the bit-rock law linearised
about the mean bit speed (a dashpot ``dT/dw`` at the bit, negative on the falling branch of the law).
Each torque's fluctuation over the window is transformed, multiplied by the transfer function from its
node to the bit speed, and summed; the result is compared with the simulated bit speed.

The **energy balance** (:func:`energy_balance`, :func:`energy_windows`) follows the same torques through
a whole run: the power each one puts into the torsion DOF, step by step, against the rate of the
torsional energy in the discrete form the central-difference step conserves exactly, so that the terms
add up to round-off; summed over windows before and after the first contact, it says which torque
drains the stick-slip when the contact starts (issue 38).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .config import ConfigError
from .damping import torsional_damping_matrix
from .fem import DOF_PER_NODE, PHI, V, W
from .forces import bit_torque, contact_kinematics, wall_contact
from .regimes import severity_index
from .integrator import CentralDifference, run_settings
from .timedomain import TimeDomainModel

__all__ = ["LINEAR_CHECK_FRACTION", "POWER_TERMS", "STATIC_TERMS", "SteadyWindow", "band_rms", "budget_summary", "energy_balance",
           "energy_windows", "frequency_bands", "linear_bit_response", "record_window", "torque_budget"]

#: share of the run the budget and the linear check use (its end): longer than the claims' steady 20 %
#: so that the first torsional mode (0.15 Hz, period 6.5 s) has some eight periods in the window of a 100 s run
LINEAR_CHECK_FRACTION = 0.5
COULOMB = 1e12  # V_r (s/m) standing in for sign(u): tanh(1e12 u) is sign(u) for |u| > 1e-10 m/s


@dataclass
class SteadyWindow:
    """The state of one run at every step of its steady window (and the two steps before it)."""

    t: np.ndarray  # (T,) s
    x: dict  # family -> (T, n_f) generalised coordinates
    bit_speed: np.ndarray  # (T,) centred bit speed of each step, rad/s
    dt: float
    Omega: float
    start: int  # index of the first step of the window proper (2: two steps of history before it)


def record_window(model: TimeDomainModel, rpm: float, damping: str = "rayleigh", duration: float = 100.0,
                  steady_fraction: float | None = None, **kwargs) -> SteadyWindow:
    """Integrate one run (the integrator of :func:`drillstring.integrator.simulate`) and keep its state at
    every step of the steady window.  ``kwargs``: ``initial_state``, ``initial_displacement``."""
    initial_state = kwargs.pop("initial_state", None)
    cfg = run_settings(model, [float(rpm)], duration, None, 0.01, steady_fraction, initial_state)
    integ = CentralDifference(model, cfg, damping, **kwargs).setup()
    first = max(cfg.steady_start_step - 2, 0)
    T = cfg.n_steps + 1 - first
    x = {f: np.empty((T, fam.n)) for f, fam in model.families.items()}
    wbit = np.empty(T)
    for n in range(cfg.n_steps + 1):
        w = integ.step(n)
        if n >= first:
            for f in x:
                x[f][n - first] = integ.x[f][0]
            wbit[n - first] = w[0]
        if n == cfg.n_steps:
            break
        integ.advance()
    t = (first + np.arange(T)) * cfg.dt
    return SteadyWindow(t, x, wbit, cfg.dt, float(cfg.Omega[0]), cfg.steady_start_step - first)


def _physical(model: TimeDomainModel, x: dict) -> np.ndarray:
    q = np.zeros((next(iter(x.values())).shape[0], model.n_all))
    for f, fam in model.families.items():
        q[:, model.family_all[f]] = fam.to_physical(x[f])
    return q


#: steps evaluated at once by :func:`torque_budget` (bounds its memory: a few (chunk, n_all) arrays)
CHUNK_STEPS = 500


def _nodal_torques(model: TimeDomainModel, win: SteadyWindow, a: int, b: int) -> dict:
    """The torques (N m) of every term on every node at steps ``a .. b - 1`` of the window (``a >= 2`` or the
    missing history taken as zero velocity and acceleration), (b - a, n_nodes) each: ``contact`` (the
    applied torque), ``friction`` (lever arm R_0 alone), ``coulomb``, ``unbalance``, with the normal force
    ``normal`` (N) and the slip velocity ``slip`` (m/s) the friction was evaluated at."""
    p, dt = model.params, win.dt
    lo = max(a - 2, 0)
    q_all = _physical(model, {f: x[lo:b] for f, x in win.x.items()})
    k = a - lo  # rows of history before step a
    q = q_all[k:]
    qd = np.zeros_like(q)
    if k >= 1:
        qd[:] = (q - q_all[k - 1:-1]) / dt
    qdd = np.zeros_like(q)  # at step n the kernel uses (q_n - 2 q_{n-1} + q_{n-2}) / dt^2
    if k >= 2:
        qdd[:] = (q - 2.0 * q_all[k - 1:-1] + q_all[k - 2:-2]) / dt**2
    theta = win.Omega * win.t[a:b]
    v, w = q[:, V::DOF_PER_NODE], q[:, W::DOF_PER_NODE]
    vd, wd = qd[:, V::DOF_PER_NODE], qd[:, W::DOF_PER_NODE]
    phi_abs = q[:, PHI::DOF_PER_NODE] + theta[:, None]
    phid_abs = qd[:, PHI::DOF_PER_NODE] + win.Omega
    ey, ez = model.contact_eccentricity(phi_abs)
    args = (v, w, vd, wd, phid_abs, model.r_c, model.R_o, p.contact_stiffness, p.friction_coefficient)
    out = {"contact": wall_contact(*args, p.friction_regularisation, ey, ez)[2],
           "friction": wall_contact(*args, p.friction_regularisation)[2],  # lever arm R_0 alone
           "coulomb": wall_contact(*args, COULOMB)[2]}
    out["normal"], _, _, out["slip"] = contact_kinematics(*args[:-1])
    unb = np.zeros_like(q)
    qd[:, PHI::DOF_PER_NODE] = phid_abs  # the unbalance needs the absolute speed
    model.eccentric.add_forces(q, qd, qdd, theta, unb)
    out["unbalance"] = unb[:, PHI::DOF_PER_NODE]
    return out


def torque_budget(model: TimeDomainModel, win: SteadyWindow, chunk: int = CHUNK_STEPS) -> dict:
    """Torques (N m) at every step of the window proper, summed over the nodes, by term (module docstring).

    Velocities are the backward differences and accelerations the lagged second differences of the
    stored states, as the integrator evaluates its forces.  Returns ``{term: (T',)}`` with the keys
    ``contact`` (total), ``coulomb``, ``regularisation``, ``eccentric_arm``, ``bit`` (the torque on the
    bit, ``-T_bit``), ``unbalance``, the per-node torques ``contact_nodes`` and ``unbalance_nodes``
    (T', n_nodes), and ``t``.  The steps are taken ``chunk`` at a time, so the memory does not grow
    with the window.
    """
    p, s = model.params, win.start
    T = win.t.size
    nodes = model.string.mesh.n_nodes
    contact = np.zeros((T - s, nodes))
    friction = np.zeros_like(contact)
    coulomb = np.zeros_like(contact)
    unbalance = np.zeros_like(contact)
    for a in range(s, T, chunk):
        b = min(a + chunk, T)
        nt = _nodal_torques(model, win, a, b)
        rows = slice(a - s, b - s)
        contact[rows], friction[rows], coulomb[rows], unbalance[rows] = (
            nt["contact"], nt["friction"], nt["coulomb"], nt["unbalance"])
    br = p.bit_rock
    return {
        "t": win.t[s:],
        "contact": contact.sum(axis=1),
        "coulomb": coulomb.sum(axis=1),
        "regularisation": (friction - coulomb).sum(axis=1),
        "eccentric_arm": (contact - friction).sum(axis=1),
        "bit": -bit_torque(model.wob, win.bit_speed[s:], br["a0"], br["a1"], br["a2"], br["a3"]),
        "unbalance": unbalance.sum(axis=1),
        "contact_nodes": contact,
        "unbalance_nodes": unbalance,
    }


def _torsion_operators(model: TimeDomainModel):
    """M, K, C of the torsion family in its own coordinates, the bit row and the physical-to-node map."""
    fam = model.families["torsion"]
    if fam.P is not None:  # reduced: mass-normalised modes
        n = fam.n
        M, K = np.eye(n), np.diag(fam.omega**2)
        P = fam.P
    else:
        ds = model.string
        M, K = ds.block(ds.M, "torsion"), ds.block(ds.K, "torsion")
        P = np.eye(fam.n)
    C = torsional_damping_matrix(M, K, model.params)
    nodes = model.family_all["torsion"] // DOF_PER_NODE  # node of each physical torsion row
    return M, K, C, P, P[model.bit_row], nodes


def bit_torque_slope(model: TimeDomainModel, bit_speed: float) -> float:
    """``dT_bit/dw`` (N m s) of the bit-rock law at ``bit_speed``: the dashpot of the linearised bit."""
    br = model.params.bit_rock
    h = 1e-6 * max(1.0, abs(bit_speed))
    T = bit_torque(model.wob, np.array([bit_speed - h, bit_speed + h]), br["a0"], br["a1"], br["a2"], br["a3"])
    return float((T[1] - T[0]) / (2 * h))


def linear_bit_response(model: TimeDomainModel, nodal_torques: np.ndarray, dt: float, mean_bit_speed: float) -> np.ndarray:
    """Bit-speed fluctuation (rad/s, (T,)) that the fluctuations of the nodal torques ``(T, n_nodes)`` drive
    through the linear torsional string (module docstring), periodic over the window."""
    M, K, C, P, p_bit, nodes = _torsion_operators(model)
    Cb = C + bit_torque_slope(model, mean_bit_speed) * np.outer(p_bit, p_bit)
    F = nodal_torques[:, nodes] - nodal_torques[:, nodes].mean(axis=0)
    Fk = np.fft.rfft(F, axis=0) @ P  # (n_freq, n_modes): generalised forces per frequency
    omega = 2 * np.pi * np.fft.rfftfreq(F.shape[0], dt)
    out = np.zeros(omega.size, complex)
    for k in range(1, omega.size):  # the mean (k = 0) is removed
        Z = K - omega[k] ** 2 * M + 1j * omega[k] * Cb
        out[k] = 1j * omega[k] * (p_bit @ np.linalg.solve(Z, Fk[k]))
    return np.fft.irfft(out, n=F.shape[0])


def _rms(a) -> float:
    a = np.asarray(a, dtype=float)
    return float(np.sqrt(np.mean((a - a.mean()) ** 2)))


def _peak_hz(a, dt: float) -> float:
    """Frequency (Hz) of the largest fluctuation component of a signal (mean removed)."""
    spec = np.abs(np.fft.rfft(np.asarray(a) - np.mean(a)))
    f = np.fft.rfftfreq(len(a), dt)
    return float(f[1 + np.argmax(spec[1:])]) if len(a) > 2 else float("nan")


def frequency_bands(model: TimeDomainModel, dt: float) -> dict[str, tuple[float, float]]:
    """The bands (Hz) the budget is reported in: around the first torsional mode (up to twice its
    frequency), the driven band up to 0.3 of the step's Nyquist frequency, and the step's own scale."""
    f1 = float(model.families["torsion"].omega[0] / (2 * np.pi))
    nyquist = 0.5 / dt
    return {"first_torsional_mode": (0.0, 2.0 * f1), "driven": (2.0 * f1, 0.3 * nyquist),
            "step_scale": (0.3 * nyquist, nyquist)}


def band_rms(a, dt: float, bands: dict) -> dict[str, float]:
    """RMS of the fluctuation of ``a`` in each band (Parseval over the one-sided spectrum; sums to the RMS)."""
    a = np.asarray(a, dtype=float) - np.mean(a)
    n = a.size
    spec = np.fft.rfft(a)
    power = np.abs(spec) ** 2 / n**2
    power[1:] *= 2.0
    if n % 2 == 0:
        power[-1] /= 2.0  # the Nyquist line appears once
    f = np.fft.rfftfreq(n, dt)
    return {name: float(np.sqrt(power[(f > lo) & (f <= hi)].sum())) for name, (lo, hi) in bands.items()}


def budget_summary(model: TimeDomainModel, win: SteadyWindow, target_severity: float | None = None) -> dict:
    """Means, fluctuations (RMS, in all and per band of :func:`frequency_bands`) and dominant frequencies
    of every term of :func:`torque_budget`, the linear check, and the contact-torque fluctuation that a
    target severity index would need.

    ``linear``: the bit-speed fluctuation predicted from the contact torque alone, from the unbalance
    torque alone and from both, against the simulated one (RMS per band and the severity index S of
    Eq. 5.2); ``needed``: the linear S scales with the contact torques' spectrum, so a target S needs
    ``S_target / S_contact`` times today's contact fluctuation (the linear estimate of the excitation a
    stick-slip that deep would need; the response itself is not linear there).
    """
    b = torque_budget(model, win)
    s, dt, Omega = win.start, win.dt, win.Omega
    bands = frequency_bands(model, dt)
    wbit = win.bit_speed[s:]
    terms = ("contact", "coulomb", "regularisation", "eccentric_arm", "bit", "unbalance")
    out = {"window_s": float(b["t"][-1] - b["t"][0] + dt), "steps": int(b["t"].size), "bands_hz": bands,
           "touching_share": float(np.mean(np.any(b["contact_nodes"] != 0, axis=1))),
           "terms": {k: {"mean_Nm": float(np.mean(b[k])), "rms_fluctuation_Nm": _rms(b[k]),
                         "band_rms_Nm": band_rms(b[k], dt, bands), "peak_frequency_hz": _peak_hz(b[k], dt)}
                     for k in terms}}
    mean_w = float(np.mean(wbit))
    lin = {name: linear_bit_response(model, nodal, dt, mean_w)
           for name, nodal in (("contact", b["contact_nodes"]), ("unbalance", b["unbalance_nodes"]),
                               ("contact_and_unbalance", b["contact_nodes"] + b["unbalance_nodes"]))}
    sim_bands = band_rms(wbit, dt, bands)
    out["bit_speed"] = {"mean_rad_s": mean_w, "rms_fluctuation_rad_s": _rms(wbit), "band_rms_rad_s": sim_bands,
                        "S": float(severity_index(wbit.max(), wbit.min(), Omega)), "peak_frequency_hz": _peak_hz(wbit, dt)}
    out["bit_torque_slope_Nms"] = bit_torque_slope(model, mean_w)
    out["linear"] = {}
    for k, v in lin.items():
        vb = band_rms(v, dt, bands)
        out["linear"][k] = {"rms_fluctuation_rad_s": _rms(v), "band_rms_rad_s": vb, "S": float(np.ptp(v) / (2 * Omega)),
                            "band_rms_over_simulated": {n: vb[n] / sim_bands[n] if sim_bands[n] > 0 else float("nan")
                                                        for n in bands}}
    if target_severity is not None:
        S_c = out["linear"]["contact"]["S"]
        if S_c > 0:
            k = target_severity / S_c
            out["needed"] = {"target_S": float(target_severity), "scale_of_contact_torque": k,
                             "contact_rms_fluctuation_Nm": k * out["terms"]["contact"]["rms_fluctuation_Nm"],
                             "contact_band_rms_Nm": {n: k * v for n, v in out["terms"]["contact"]["band_rms_Nm"].items()}}
        else:  # no contact in the window: no contact torque to scale
            out["needed"] = {"target_S": float(target_severity), "scale_of_contact_torque": None,
                             "contact_rms_fluctuation_Nm": None, "contact_band_rms_Nm": None}
    return out


# ------------------------------------------------------------------ torsional energy balance
#: the power terms of :func:`energy_balance`, in the order they are reported
POWER_TERMS = ("bit", "coulomb", "regularisation", "eccentric_arm", "unbalance", "damping", "bit_mean", "top_drive")
#: the terms of the constant load (the bit torque at Omega and the top drive's): their work is that of the
#: static twist, absorbed by the strain energy about it (:func:`energy_balance`)
STATIC_TERMS = ("bit_mean", "top_drive")


def energy_balance(model: TimeDomainModel, win: SteadyWindow, chunk: int = CHUNK_STEPS) -> dict:
    """The torsional energy balance of a run, step by step, in the discrete form the scheme conserves.

    Frame: the torsion coordinates of the integrator, relative to the top drive's rotation Omega t.  The
    top DOF is at rest in that frame, so the constraint that drives it does no work; the torques at the
    mean speed do none either, and what is left is the energy of the torsional motion about the rigid
    rotation, the one stick-slip stores.  With ``v_n = (x_{n+1} - x_{n-1}) / (2 dt)`` the centred
    generalised speed, the step ``M (x_{n+1} - 2 x_n + x_{n-1}) / dt^2 + C v_n + K x_n = F_n`` gives exactly

        ``E_{n+1/2} - E_{n-1/2} = dt v_n . (F_n - C v_n)``,
        ``E_{n+1/2} = 1/2 (x_{n+1} - x_n)^T M (x_{n+1} - x_n) / dt^2 + 1/2 x_n^T K x_{n+1}``

    (kinetic + strain), so the powers ``P_k = v_n . F_k`` of the terms of ``F_n`` and of the damping add up
    to the energy's rate to round-off.  The terms, each the generalised torque the integrator applied at
    step ``n`` (:func:`torque_budget`), times the centred nodal speed ``phi_dot`` (relative):

    * ``bit``: ``-(T_bit(w_n) - T_bit(Omega)) (w_n - Omega)``, the bit-rock law at the centred bit speed
      about its value at Omega (positive where the law's slope is negative: what feeds stick-slip), and
      ``bit_mean``: ``-T_bit(Omega) (w_n - Omega)``, the constant torque's;
    * ``coulomb``: ``-mu N R_0 sign(u)`` of every touching node, ``u`` the slip the integrator used;
    * ``regularisation``: ``-mu N R_0 (tanh(V_r u) - sign(u))``: the deviation of Eq. 3.60's smooth sign
      from Coulomb's; where a node rolls (``|V_r u| < 1``) it carries the viscous part of the friction and
      nearly cancels the Coulomb term, which then flips sign with ``u``;
    * ``eccentric_arm``: the torque of ``-e x f`` (Eq. 3.61's ``b = R_0 - e``; zero with
      ``contact.lever_arm: geometric_centre``);
    * ``unbalance``: Eq. 3.44's torque of the eccentric masses;
    * ``damping``: ``-v C v`` of the structural damping ``b1 M + b2 K`` (Eq. 4.2) on the relative speed;
    * ``top_drive``: ``v . f_top``, ``f_top = -b1 M 1 Omega`` the structural damping of the rigid rotation
      (:meth:`TimeDomainModel.topdrive_force`).

    The constant load ``F_s = f_top - T_bit(Omega) e_bit`` (:data:`STATIC_TERMS`) twists the string to
    ``x_s = K^-1 F_s``; its work is the change of ``x_s^T K x``, a boundary term.  The strain energy about
    that static twist, ``1/2 (x_n - x_s)^T K (x_{n+1} - x_s)``, with the kinetic energy gives the energy of
    the torsional oscillation, whose discrete rate is the sum of the other terms, exactly as well.

    The window must hold the whole run or start at least two steps in (``record_window`` with
    ``steady_fraction=1.0`` records every step); the balance covers steps ``max(start, 2) .. T - 2``.
    Returns ``t`` (s), ``power`` ``{term: (T'',)}`` (W), the ``kinetic``, ``strain`` and
    ``oscillation_strain`` (about ``x_s``) energies (J) at ``n - 1/2`` and ``n + 1/2`` of each step
    (``_before``, ``_after``), the friction's slip dissipation
    and its viscous estimates per step (:func:`_friction_statistics`), and ``first_contact_s``.
    """
    if model.geometric is not None:
        raise ConfigError("energy_balance: the complete model's geometric forces are not in the balance; use "
                          "the reduced or the simplified model")
    p, dt, Omega = model.params, win.dt, win.Omega
    M, K, C, P, p_bit, _ = _torsion_operators(model)
    tors = model.families["torsion"]
    X = win.x["torsion"]
    n0, T = max(win.start, 2), win.t.size
    steps = np.arange(n0, T - 1)
    v = (X[steps + 1] - X[steps - 1]) / (2 * dt)
    f_top = tors.to_generalised(model.topdrive_force(np.array([Omega])))[0]
    nodes = model.string.mesh.n_nodes
    phi_rows = model.family_all["torsion"] // DOF_PER_NODE  # node of each physical torsion row
    br = p.bit_rock
    wbit = win.bit_speed[steps]
    power = {k: np.zeros(steps.size) for k in POWER_TERMS}
    law = (br["a0"], br["a1"], br["a2"], br["a3"])
    T_mean = float(bit_torque(model.wob, Omega, *law))
    bit_speed = v @ p_bit
    power["bit"] = -(bit_torque(model.wob, wbit, *law) - T_mean) * bit_speed
    power["bit_mean"] = -T_mean * bit_speed
    power["damping"] = -np.einsum("ti,ij,tj->t", v, C, v)
    power["top_drive"] = v @ f_top
    fric = {k: np.zeros(steps.size) for k in FRICTION_STATISTICS}
    mu, vr = p.friction_coefficient, p.friction_regularisation
    for a in range(n0, T - 1, chunk):
        b = min(a + chunk, T - 1)
        rows = slice(a - n0, b - n0)
        nt = _nodal_torques(model, win, a, b)
        speed = np.zeros((b - a, nodes))  # centred relative speed of every node (the top's is 0)
        speed[:, phi_rows] = tors.to_physical(v[rows])
        power["coulomb"][rows] = np.sum(nt["coulomb"] * speed, axis=1)
        power["regularisation"][rows] = np.sum((nt["friction"] - nt["coulomb"]) * speed, axis=1)
        power["eccentric_arm"][rows] = np.sum((nt["contact"] - nt["friction"]) * speed, axis=1)
        power["unbalance"][rows] = np.sum(nt["unbalance"] * speed, axis=1)
        for k, value in _friction_statistics(nt["normal"], nt["slip"], speed, model.R_o, mu, vr).items():
            fric[k][rows] = value
    dX = np.diff(X[n0 - 1:T], axis=0)  # x_{n} - x_{n-1} for n = n0 .. T - 1
    kin = 0.5 * np.einsum("ti,ij,tj->t", dX, M, dX) / dt**2  # at n - 1/2, n = n0 .. T - 1
    strain = 0.5 * np.einsum("ti,ij,tj->t", X[n0 - 1:T - 1], K, X[n0:T])
    x_s = np.linalg.solve(K, f_top - T_mean * p_bit)  # the static twist of the constant load
    osc = 0.5 * np.einsum("ti,ij,tj->t", X[n0 - 1:T - 1] - x_s, K, X[n0:T] - x_s)
    touching = fric["touching_nodes"] > 0
    first = win.t[steps][touching][0] if touching.any() else float("nan")
    return {"t": win.t[steps], "dt": dt, "power": power,
            "kinetic_before": kin[:-1], "kinetic_after": kin[1:], "strain_before": strain[:-1], "strain_after": strain[1:],
            "oscillation_strain_before": osc[:-1], "oscillation_strain_after": osc[1:],
            "friction": fric, "first_contact_s": float(first)}


#: per-step sums over the touching nodes of :func:`_friction_statistics`
FRICTION_STATISTICS = ("touching_nodes", "slip_dissipation", "viscous_dissipation", "coupler", "coupler_slope",
                       "rolling_nodes", "speed_squared")


def _friction_statistics(normal, slip, speed, R_o, mu: float, vr: float) -> dict:
    """Sums over the touching nodes at each step, ``(steps, n_nodes)`` inputs: their count; the power the
    friction dissipates in the slip, ``mu N u tanh(V_r u)`` (W, >= 0: torsion and whirl together), and its
    viscous form ``mu N V_r u^2`` (equal where the node rolls, ``|V_r u| << 1``); the viscous coupler
    ``mu N V_r R_o^2`` (N m s, the slope of the friction torque in ``phi_dot`` at ``u = 0``) and the slope
    at the slip the node has, ``mu N V_r R_o^2 sech^2(V_r u)``; the rolling nodes ``|V_r u| < 1``; and
    ``phi_dot^2`` (relative, (rad/s)^2), the speed a damper on the node's rotation would act on."""
    on = normal > 0
    x = vr * slip
    coupler = mu * normal * vr * R_o**2
    decay = np.exp(-2.0 * np.abs(x))
    sech2 = 4.0 * decay / (1.0 + decay) ** 2  # 1 / cosh^2(V_r u) without overflow
    return {"touching_nodes": on.sum(axis=1), "slip_dissipation": np.sum(mu * normal * slip * np.tanh(x), axis=1),
            "viscous_dissipation": np.sum(mu * normal * vr * slip**2, axis=1), "coupler": coupler.sum(axis=1),
            "coupler_slope": np.sum(coupler * sech2, axis=1),
            "rolling_nodes": np.sum(on & (np.abs(x) < 1.0), axis=1), "speed_squared": np.sum(on * speed**2, axis=1)}


def energy_windows(balance: dict, bin_s: float = 10.0) -> list[dict]:
    """The balance of :func:`energy_balance` over windows: before the first contact, then consecutive
    windows of ``bin_s`` from it (from the start where nothing touches).  Each: ``t0``, ``t1`` (s), the work of every term (J, ``dt`` times the
    sum of its power), the change of the kinetic, strain and oscillation strain energy (J), the closures
    ``residual_J`` (change of the energy minus the total work) and ``oscillation_residual_J`` (change of the
    oscillation energy minus the work of the terms other than :data:`STATIC_TERMS`), their scale
    ``work_scale_J`` (the sum of the terms' absolute work), the mean power of every term (W) and the friction's statistics (:func:`_friction_statistics`),
    averaged over the steps: ``touching_share`` (steps with contact), ``mean_coupler_Nms`` (the coupler
    ``mu N V_r R_o^2`` per touching node), ``mean_coupler_slope_Nms`` (its slope at the actual slip),
    ``rolling_share`` (touching node-steps with ``|V_r u| < 1``), ``slip_dissipation_W`` and
    ``viscous_dissipation_W``, and ``friction_damping_Nms``: the torsional damping the friction acts as,
    minus its torsion power (Coulomb + regularisation) over ``sum phi_dot^2`` of the touching nodes."""
    t, dt = balance["t"], balance["dt"]
    tc = balance["first_contact_s"]
    edges = [t[0]] + ([tc] if np.isfinite(tc) and tc > t[0] else [])
    while edges[-1] + 1e-9 < t[-1] + dt:
        edges.append(edges[-1] + bin_s)
    edges[-1] = min(edges[-1], t[-1] + dt)
    out = []
    for t0, t1 in zip(edges[:-1], edges[1:]):
        sel = np.flatnonzero((t >= t0 - 1e-9) & (t < t1 - 1e-9))
        if sel.size == 0:
            continue
        first, last = sel[0], sel[-1]
        work = {k: float(dt * balance["power"][k][sel].sum()) for k in POWER_TERMS}
        d_kin = float(balance["kinetic_after"][last] - balance["kinetic_before"][first])
        d_strain = float(balance["strain_after"][last] - balance["strain_before"][first])
        d_osc = float(balance["oscillation_strain_after"][last] - balance["oscillation_strain_before"][first])
        fr = {k: balance["friction"][k][sel] for k in FRICTION_STATISTICS}
        node_steps = fr["touching_nodes"].sum()
        torsion_friction = balance["power"]["coulomb"][sel] + balance["power"]["regularisation"][sel]
        out.append({
            "t0": float(t[first]), "t1": float(t[last] + dt), "work_J": work,
            "kinetic_change_J": d_kin, "strain_change_J": d_strain, "oscillation_strain_change_J": d_osc,
            "residual_J": d_kin + d_strain - sum(work.values()),
            "oscillation_residual_J": d_kin + d_osc - sum(w for k, w in work.items() if k not in STATIC_TERMS), "work_scale_J": float(sum(abs(w) for w in work.values())),
            "mean_power_W": {k: w / (sel.size * dt) for k, w in work.items()},
            "touching_share": float(np.mean(fr["touching_nodes"] > 0)),
            "mean_touching_nodes": float(np.mean(fr["touching_nodes"])),
            "mean_coupler_Nms": float(fr["coupler"].sum() / node_steps) if node_steps else float("nan"),
            "mean_coupler_slope_Nms": float(fr["coupler_slope"].sum() / node_steps) if node_steps else float("nan"),
            "rolling_share": float(fr["rolling_nodes"].sum() / node_steps) if node_steps else float("nan"),
            "slip_dissipation_W": float(fr["slip_dissipation"].mean()),
            "viscous_dissipation_W": float(fr["viscous_dissipation"].mean()),
            "friction_damping_Nms": (float(-torsion_friction.sum() / fr["speed_squared"].sum())
                                     if fr["speed_squared"].sum() > 0 else float("nan")),
        })
    return out
