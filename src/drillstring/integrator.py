"""Central-difference integration of a :class:`drillstring.timedomain.TimeDomainModel` (Secs. 3.3, 3.4, 5).

Central differences, with the damping centred in time,
``(M + dt/2 C) x_{n+1} = dt^2 (F_n - K x_n) + 2 M x_n - (M - dt/2 C) x_{n-1}``,
evaluated as ``x_{n+1} = x_{n-1} + A^-1 [dt^2 (F_n - K x_n) + 2 M (x_n - x_{n-1})]`` with
``A = M + dt/2 C`` (one product with ``A^-1`` per step and family, none with C); the bit torque is
applied implicitly at the centred bit speed (see :mod:`drillstring.timedomain` for the coordinates and
the stability limit).

* :func:`simulate`: one batch of drilling conditions, recorded as a :class:`SimulationResult`;
* :func:`run_settings`: the checked run parameters (:class:`RunSettings`), the stability limit included;
* :class:`CentralDifference`: ``setup`` / ``step`` / ``record`` / ``advance`` of one batch, with its own
  operators, state and indicators (it never mutates the model); the nonlinear forces of a step come from
  :mod:`drillstring.projected_forces`, the compiled per-step passes from :mod:`drillstring._kernels`.

Every array carries a leading batch axis: one call integrates many top speeds and damping matrices for
the same mesh and weight on bit.

The module is a little above 600 lines: :class:`CentralDifference` keeps its three forms of one step
(numpy, compiled diagonal, compiled banded) side by side, so that they can be read against each other.
"""

from __future__ import annotations

import time
from dataclasses import dataclass, field

import numpy as np
import scipy.linalg

from .config import ConfigError
from .forces import bit_torque
from .projected_forces import FullVectorForces, RestrictedForces
from .regimes import MIN_STEADY_SAMPLES
from .timedomain import (INITIAL_STATES, BatchOperator, DivergenceError, StabilityError, TimeDomainModel, lower_band,
                         rpm_to_rad_s)

__all__ = ["KERNELS", "TORSION_MODES", "CentralDifference", "RunSettings", "SimulationResult", "run_settings", "simulate"]

KERNELS = ("auto", "restricted", "general")
#: ``free``: the torsion DOF are integrated (the model); ``locked``: every torsion DOF is held at the top
#: drive's rotation Omega t (the torsion-locked mechanism runs: no stick-slip, S = 0, the lateral
#: response to a string that turns rigidly at Omega, its contact included)
TORSION_MODES = ("free", "locked")
RECORDED_SIGNALS = 4  # bit speed, v and w at the observation node, r / r_c (float64 each, per sample and run)
MAX_RECORDED_BYTES = 4 * 2**30  # the recorded signals of one call (the bound every rule keeps); maps: 20 MB
MAX_STEPS = 10**8  # steps of one run (1e8 steps of the full model at dt = 2.5e-4 s: 25,000 s simulated)
BANDED_MAX_HALF_BANDWIDTH = 16  # a family's M, K couple the DOF of neighbouring nodes only (half-bandwidth 3 or 1)


@dataclass
class _StepOperators:
    """One family's operators for one integration: ``M``, ``K``, ``(M + dt/2 C)^-1`` and the dense ``M``
    of a full model. Built per call of :func:`simulate`, never stored on the (shared) model."""

    M: BatchOperator
    K: BatchOperator
    Ainv: BatchOperator = None
    M_dense: np.ndarray | None = None
    bands: tuple | None = None  # (K, M) in lower band storage where A^-1 is a banded solve


@dataclass
class SimulationResult:
    """Recorded signals and regime indicators of a batch of simulations.

    Time series have shape (B, n_out).  Speeds in rad/s, displacements in m.
    """

    t: np.ndarray
    bit_speed: np.ndarray
    v_obs: np.ndarray
    w_obs: np.ndarray
    radial_ratio_max: np.ndarray  # max over nodes of r / r_c at each output time
    rpm: np.ndarray
    wob: float
    damping: list
    kind: str
    geometric: bool
    dt: float
    steady_bit_speed_max: np.ndarray
    steady_bit_speed_min: np.ndarray
    steady_radial_ratio_max: np.ndarray
    contact_any: np.ndarray
    contact_steady: np.ndarray
    diverged: np.ndarray
    diverged_time: np.ndarray
    wall_time_s: float
    steady_start: float
    observation_clearance: float
    first_contact_time: np.ndarray = None  # (B,) first time any node touches the wall (s); NaN: never
    contact_nodes_steady: np.ndarray = None  # (B, n_nodes) nodes touching the wall in the steady window
    contact_observation: np.ndarray = None  # (B,) the observation node touches in the steady window
    steady_radial_ratio_obs: np.ndarray = None  # (B,) max of r / r_c at the observation node, steady window
    node_x: np.ndarray = None  # (n_nodes,) node positions (m)
    initial_state: str = "rest"
    metadata: dict = field(default_factory=dict)
    torsion: str = "free"  # TORSION_MODES
    every: int = 1  # steps between recorded samples
    steady_fraction: float = 0.2  # the steady window: the last steady_fraction of the run
    minimum_duration_s: float = float("nan")  # the shortest run whose steady window holds the regimes' samples

    @property
    def omega(self):
        return rpm_to_rad_s(self.rpm)


def simulate(model: TimeDomainModel, rpm, damping="rayleigh", *args, blas_threads: int | None = 1,
             kernel: str = "auto", **kwargs) -> SimulationResult:
    """Integrate a batch of drilling conditions with central differences (see :func:`_simulate`).

    ``blas_threads`` caps the BLAS threads during the run (default 1): the step's
    matrix products are small, and threads only contend with the other jobs of a
    workflow.  ``None`` leaves BLAS alone.

    ``kernel`` picks the forces of :class:`CentralDifference`: ``'auto'`` (default) takes the
    restricted projections (``'restricted'``, :class:`drillstring.projected_forces.RestrictedForces`)
    for a full model or a reduced model without geometric terms and the full state vectors
    (``'general'``, :class:`drillstring.projected_forces.FullVectorForces`) otherwise.
    """
    if kernel not in KERNELS:
        raise ConfigError(f"kernel = {kernel!r}: allowed are {list(KERNELS)}")

    def run():
        return _simulate(model, rpm, damping, *args, kernel=kernel, **kwargs)
    if blas_threads is None:
        return run()
    from threadpoolctl import threadpool_limits

    with threadpool_limits(limits=blas_threads, user_api="blas"):
        return run()


#: the recording interval of a run that names none (s), rounded to whole steps
DEFAULT_OUTPUT_DT = 0.01


@dataclass
class RunSettings:
    """Checked run parameters of one integration (:func:`run_settings`)."""

    rpm: np.ndarray
    Omega: np.ndarray
    B: int
    dt: float
    n_steps: int
    every: int
    steady_start_step: int
    initial_state: str
    duration: float
    steady_fraction: float


def run_settings(model: TimeDomainModel, rpm, duration, dt, output_dt, steady_fraction, initial_state) -> RunSettings:
    """Validate the run parameters of :func:`simulate` (the stability limit included)."""
    p = model.params
    rpm = np.atleast_1d(np.asarray(rpm, dtype=float))
    if np.any(~np.isfinite(rpm)) or np.any(rpm <= 0):
        raise ConfigError(f"rpm = {rpm.tolist()}: top speeds must be finite and > 0 rpm")
    if not (np.isfinite(duration) and duration > 0):
        raise ConfigError(f"duration = {duration!r}: must be a finite number > 0 s")
    if model.families["torsion"].omega.size == 0:
        _, all_labels, _ = model.modal.combined(model.string.n_dof)
        first = int(np.flatnonzero(all_labels == "torsion")[0]) + 1
        raise ConfigError(
            f"n_modes = {model.n_modes_requested!r} (--modes, or analysis.reduced_modes): keeps no torsional mode "
            f"(the first {model.n_modes} modes, y/z pairs completed, are lateral); "
            f"a time history needs the bit speed, so n_modes must be >= {first}"
        )
    B = rpm.size
    Omega = rpm_to_rad_s(rpm)
    if dt is None:
        dt = p.analysis["time_step_reduced" if model.kind == "reduced" else "time_step_full"]
    if not (np.isfinite(dt) and dt > 0):
        raise ConfigError(f"dt = {dt!r}: the time step must be a finite number > 0 s")
    if output_dt is None:  # the default: 0.01 s in whole steps (every step where dt is longer)
        output_dt = max(1, int(round(DEFAULT_OUTPUT_DT / dt))) * dt
    if not (np.isfinite(output_dt) and output_dt > 0):
        raise ConfigError(f"output_dt = {output_dt!r}: the output interval must be a finite number > 0 s")
    limit = model.stability_limit()
    if not dt < limit:
        raise StabilityError(
            f"dt = {dt:g} s is unstable for the {model.kind} model (mesh {model.string.mesh.name}, "
            f"{model.n_modes} coordinates): central differences need dt < 2/omega_max = {limit:.4g} s "
            f"(omega_max = {2 / limit:.4g} rad/s with the wall stiffness at every node)"
        )
    steady_fraction = p.analysis["steady_state_fraction"] if steady_fraction is None else steady_fraction
    initial_state = p.analysis["initial_state"] if initial_state is None else initial_state
    if initial_state not in INITIAL_STATES:
        raise ConfigError(f"initial_state = {initial_state!r}: allowed are {list(INITIAL_STATES)}")
    n_steps = int(round(duration / dt))
    if n_steps < 1:
        raise ConfigError(f"duration = {duration!r} s: shorter than one time step (dt = {dt:g} s); a run needs at "
                          f"least one step")
    if n_steps > MAX_STEPS:
        raise ConfigError(f"dt = {dt:g} s, duration = {duration:g} s: {n_steps:.3g} steps; at most {MAX_STEPS:.0e} "
                          f"steps a run are allowed: a larger dt or a shorter run")
    every = max(1, int(round(output_dt / dt)))
    if output_dt > dt and abs(output_dt - every * dt) > 1e-9 * output_dt:
        raise ConfigError(
            f"output_dt = {output_dt:g} s (a profile's output_interval): not a whole multiple of dt = {dt:g} s; the "
            f"signals are recorded every k steps, so allowed are k x dt, e.g. {every * dt:g} s "
            f"or {(every + 1) * dt:g} s")
    n_out = n_steps // every + 1
    recorded = RECORDED_SIGNALS * 8 * B * n_out
    if recorded > MAX_RECORDED_BYTES:
        raise ConfigError(
            f"duration = {duration:g} s: {B} run(s) recording every {every * dt:g} s (output_dt) would keep "
            f"{n_out:,} samples of {RECORDED_SIGNALS} signals, {recorded / 2**30:.3g} GiB; at most "
            f"{MAX_RECORDED_BYTES / 2**30:g} GiB are allowed: shorten the run, record less often or run fewer at once")
    steady_start_step = _steady_start_step(n_steps, steady_fraction)
    return RunSettings(rpm, Omega, B, float(dt), n_steps, every, steady_start_step, initial_state, float(duration),
                       float(steady_fraction))


def _steady_start_step(n_steps: int, steady_fraction: float) -> int:
    """First step of the steady window: the last ``steady_fraction`` of ``n_steps``."""
    return int(np.floor((1.0 - steady_fraction) * n_steps))


def steady_samples(n_steps: int, every: int, steady_fraction: float) -> int:
    """Recorded samples (one every ``every`` steps, from step 0) inside the steady window of a run of ``n_steps``."""
    first = _steady_start_step(n_steps, steady_fraction)
    return n_steps // every - -(-first // every) + 1


def minimum_steps(every: int, steady_fraction: float, samples: int) -> int:
    """The fewest steps from which on every run's steady window holds at least ``samples`` recorded samples.

    The count grows with the run by whole samples, not always monotonically (the window starts at a whole
    step), so the answer is one more than the longest run that falls short, found below a bound past which
    none can: ``steady_samples >= steady_fraction n / every - 2``."""
    bound = int(np.ceil((samples + 2) * every / steady_fraction)) + every
    short = next((n for n in range(bound, 0, -1) if steady_samples(n, every, steady_fraction) < samples), 0)
    return short + 1



class _Indicators:
    """The recorded signals and regime indicators of a batch (filled step by step)."""

    def __init__(self, B: int, n_out: int, n_nodes: int, steady_start_step: int, every: int):
        self.steady_start_step, self.every, self.n_out, self.ir = steady_start_step, every, n_out, 0
        self.bit, self.v, self.w, self.r = (np.full((B, n_out), np.nan) for _ in range(4))
        self.s_max = np.full(B, -np.inf)
        self.s_min = np.full(B, np.inf)
        self.r_steady = np.zeros(B)
        self.contact_any = np.zeros(B, bool)
        self.contact_steady = np.zeros(B, bool)
        self.first_contact = np.full(B, np.nan)
        self.contact_nodes = np.zeros((B, n_nodes), bool)
        self.r_obs_steady = np.zeros(B)

    def record(self, n: int, tn: float, wbit, forces):
        """Indicators at step ``n`` from the centred bit speed and the state the forces were evaluated on."""
        touch = forces.touch
        touching = None
        if touch is not None:
            touching = np.any(touch, axis=1)
            self.first_contact[touching & np.isnan(self.first_contact)] = tn
            self.contact_any |= touching
        if n >= self.steady_start_step:
            np.maximum(self.s_max, wbit, out=self.s_max)
            np.minimum(self.s_min, wbit, out=self.s_min)
            np.maximum(self.r_steady, forces.ratio, out=self.r_steady)
            if touching is not None:
                self.contact_steady |= touching
                self.contact_nodes[:, forces.touch_nodes] |= touch
            np.maximum(self.r_obs_steady, forces.r_obs, out=self.r_obs_steady)
        if n % self.every == 0 and self.ir < self.n_out:
            ir = self.ir
            self.bit[:, ir] = wbit
            self.v[:, ir] = forces.v_obs
            self.w[:, ir] = forces.w_obs
            self.r[:, ir] = forces.ratio
            self.ir += 1



class CentralDifference:
    """Central-difference integration of one batch: ``setup`` / ``step`` / ``record``.

    The integrator holds its own operators (:class:`_StepOperators`), state and indicators and never
    mutates the model.  The scheme is the module's (see its docstring): centred damping with one
    product with ``A^-1 = (M + dt/2 C)^-1`` per family and step, the bit torque implicit at the
    centred bit speed.  Where y and z share one per-member ``A^-1`` (random modal damping, Monte
    Carlo) both families are advanced in one batched product, so each member's matrix is read
    once per step.

    ``forces``: ``'restricted'`` (:class:`drillstring.projected_forces.RestrictedForces`, a full model or a
    reduced model without geometric terms), ``'general'`` (:class:`drillstring.projected_forces.FullVectorForces`,
    any model) or ``'auto'``.

    A full model whose damping is ``b1 M + b2 K`` in every family (Rayleigh, Eqs. 4.2 and 4.6) factorises
    the banded ``A`` once (LAPACK's banded Cholesky) and steps in one compiled pass per family
    (:func:`drillstring._kernels.update_banded`); the other laws keep a dense ``A^-1``.
    """

    #: per-member dense A^-1 (Monte Carlo) applied from its packed upper triangle (False: a GEMM per member)
    PACKED_AINV = True

    def __init__(self, model: TimeDomainModel, settings: RunSettings, damping="rayleigh",
                 lateral_modal_damping=None, forces: str = "auto", initial_displacement: dict | None = None,
                 initial_velocity: dict | None = None, damping_form: str = "auto", torsion: str = "free"):
        if torsion not in TORSION_MODES:
            raise ConfigError(f"torsion = {torsion!r}: allowed are {list(TORSION_MODES)}")
        self.locked = torsion == "locked"
        if self.locked and any("torsion" in (given or {}) for given in (initial_displacement, initial_velocity)):
            raise ConfigError("torsion = 'locked': holds every torsion DOF at Omega t, so an initial torsion "
                              "displacement or velocity cannot be given")
        fast_ok = model.geometric is None or model.kind == "full"  # a full model gathers every DOF it needs
        if forces == "auto":
            forces = "restricted" if fast_ok else "general"
        if forces == "restricted" and not fast_ok:
            raise ConfigError("kernel = 'restricted' needs a full model or a reduced model without geometric terms")
        if forces not in ("restricted", "general"):
            raise ConfigError(f"forces = {forces!r}: allowed are 'auto', 'restricted' and 'general'")
        self.model, self.cfg, self.forces_kind = model, settings, forces
        self.names, self.Cops = model.damping_operators(damping, settings.B, lateral_modal_damping, damping_form)
        self.initial_displacement, self.initial_velocity = initial_displacement, initial_velocity

    # ------------------------------------------------------------------ setup
    def setup(self):
        """Operators, the rank-one data of the implicit bit torque, the initial state and the forces."""
        model, cfg = self.model, self.cfg
        B, dt, Omega = cfg.B, cfg.dt, cfg.Omega
        fams, Cops = model.families, self.Cops
        if model.kind == "reduced":
            ops = {f: _StepOperators(BatchOperator("identity", None), BatchOperator("diag", fam.omega**2)) for f, fam in fams.items()}
        else:
            ds = model.string
            ops = {f: _StepOperators(BatchOperator("sparse", ds.M[fam.dof][:, fam.dof]), BatchOperator("sparse", ds.K[fam.dof][:, fam.dof]),
                                     M_dense=ds.block(ds.M, f))
                   for f, fam in fams.items()}
        shared = {}
        for f, fam in fams.items():
            C = Cops[f]
            if model.kind == "reduced" and id(C) in shared:  # same C (and M = I) as another family
                ops[f].Ainv = shared[id(C)]
            elif model.kind == "reduced" and C.kind == "diag":
                ops[f].Ainv = BatchOperator("diag", 1.0 / (1.0 + 0.5 * dt * C.data))
            elif C.kind == "sparse":  # full model, b1 M + b2 K: A is banded, factorised once
                band = lower_band(ops[f].M.data + 0.5 * dt * C.data)
                if band.shape[0] - 1 > BANDED_MAX_HALF_BANDWIDTH:
                    raise AssertionError(f"{f}: half-bandwidth {band.shape[0] - 1} of M + dt/2 C; the families are "
                                         f"banded by node")
                ops[f].Ainv = BatchOperator("banded_solve", scipy.linalg.cholesky_banded(band, lower=True))
                ops[f].bands = (lower_band(ops[f].K.data), lower_band(ops[f].M.data))
            else:
                Mmat = np.eye(fam.n) if model.kind == "reduced" else ops[f].M_dense
                if C.kind == "dense_batch":
                    ops[f].Ainv = BatchOperator("dense_batch", np.linalg.inv(Mmat[None] + 0.5 * dt * C.data))
                else:
                    Cm = np.diag(C.data) if C.kind == "diag" else C.data
                    ops[f].Ainv = BatchOperator("dense", np.linalg.inv(Mmat + 0.5 * dt * Cm))
            shared[id(C)] = ops[f].Ainv
        self.ops = ops
        # y and z advanced in one product with a shared per-member A^-1 (each matrix read once a step)
        self.stack_lateral = ops["y"].Ainv is ops["z"].Ainv and ops["y"].Ainv.kind == "dense_batch"

        tors = fams["torsion"]
        self.e_bit = tors.P[model.bit_row].copy() if tors.P is not None else np.eye(tors.n)[model.bit_row]
        self.g_bit = ops["torsion"].Ainv(np.broadcast_to(self.e_bit, (B, tors.n)).copy())
        self.gamma = self.g_bit @ self.e_bit
        self.f_top = tors.to_generalised(model.topdrive_force(Omega))

        # initial velocity in relative coordinates: zero (rigid rotation at Omega), or -Omega on every free
        # torsion DOF (absolute rest).  Generalised: xd_0 = P^T M ud_0 (mass-normalised modes) or ud_0.
        # x_{-1} = x_0 - dt xd_0 + dt^2/2 a_0, a_0 = M^-1 (F_0 - C xd_0 - K x_0)
        x = {f: np.zeros((B, fam.n)) for f, fam in fams.items()}
        xd0 = {f: np.zeros((B, fam.n)) for f, fam in fams.items()}
        if cfg.initial_state == "rest" and not self.locked:
            ud_t = -np.outer(Omega, np.ones(tors.dof.size))
            if model.kind == "reduced":
                ds = model.string
                xd0["torsion"] = (ud_t @ ds.block(ds.M, "torsion")) @ tors.P
            else:
                xd0["torsion"] = ud_t
        for given, target in ((self.initial_displacement, x), (self.initial_velocity, xd0)):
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
        x_prev = {}
        for f, fam in fams.items():
            G = fam.to_generalised(F0[:, model.family_all[f]]) - Cops[f](xd0[f]) - ops[f].K(x[f])
            if f == "torsion":
                G = G + self.f_top
            a0 = G if model.kind == "reduced" else np.linalg.solve(ops[f].M_dense, G.T).T
            x_prev[f] = x[f] - dt * xd0[f] + 0.5 * dt**2 * a0
        if self.locked:  # held at Omega t: zero relative angle and speed, at the step before the start too
            x_prev["torsion"] = np.zeros_like(x["torsion"])
        self.x, self.x_prev, self.x_new = x, x_prev, None
        self.forces = (RestrictedForces if self.forces_kind == "restricted" else FullVectorForces)(model, Omega, dt)
        if model.kind == "full":
            self.compiled = self._banded_plan()
        else:
            self.compiled = self._compiled_plan() if self.forces_kind == "restricted" else None
        self.forces.start(x, x_prev)
        self.indicators = _Indicators(B, cfg.n_steps // cfg.every + 1, model.string.mesh.n_nodes,
                                      cfg.steady_start_step, cfg.every)
        return self

    def _compiled_plan(self):
        """The operands of the compiled update (:mod:`drillstring._kernels`) of a reduced model (M = I,
        diagonal K): ``A^-1`` diagonal per family, or one per-member dense ``A^-1`` shared by y and z."""
        B, ops, fams = self.cfg.B, self.ops, self.model.families
        if ops["torsion"].Ainv.kind != "diag" or not (self.stack_lateral or ops["y"].Ainv.kind == ops["z"].Ainv.kind == "diag"):
            return None
        plan = {"om2": {f: np.ascontiguousarray(fam.omega**2) for f, fam in fams.items()}, "ainv": {}}
        for f in fams:
            if ops[f].Ainv.kind == "diag":
                plan["ainv"][f] = np.ascontiguousarray(np.broadcast_to(ops[f].Ainv.data, (B, fams[f].n)))
        if self.stack_lateral:
            if not np.array_equal(plan["om2"]["y"], plan["om2"]["z"]):
                return None
            # two right-hand sides (y, z) per member, each member's matrix read once a step: by default
            # from its packed upper triangle (half the memory traffic, sym_pair_product), else one GEMM
            # per member with the full matrix ((B, 2, n) @ A^-T)
            Ainv = ops["y"].Ainv.data
            n = fams["y"].n
            plan["R"], plan["D"] = (np.empty((B, 2, n)) for _ in range(2))
            S = Ainv.shape[0]
            if S < B or self.PACKED_AINV:
                sym = 0.5 * (Ainv + Ainv.transpose(0, 2, 1))  # A^-1 is symmetric up to round-off
            if S < B:
                # one matrix per group of P = B // S consecutive members (shared germs): its 2 P right-hand
                # sides in one GEMM, (S, 2P, n) @ A_s^T, the matrix read once a step for all of them
                plan["AinvT"] = np.ascontiguousarray(sym)
                plan["R_groups"] = plan["R"].reshape(S, 2 * (B // S), n)
                plan["D_groups"] = plan["D"].reshape(S, 2 * (B // S), n)
            elif self.PACKED_AINV:
                iu = np.triu_indices(n)
                plan["Ap"] = np.ascontiguousarray(sym[:, iu[0], iu[1]])
            else:
                plan["AinvT"] = Ainv.transpose(0, 2, 1)
        plan.update(self._bit_plan())
        return plan

    def _bit_plan(self) -> dict:
        """The operands of the compiled implicit bit torque (:func:`drillstring._kernels.bit_newton`)."""
        br = self.model.params.bit_rock
        return {"law": (float(self.model.wob * br["a0"]), float(br["a1"]), float(br["a2"]), float(br["a3"])),
                "g_bit": np.ascontiguousarray(self.g_bit), "gamma": np.ascontiguousarray(self.gamma, dtype=float)}

    def _banded_plan(self):
        """The operands of the compiled update of a full model whose every family has a banded ``A``
        (:func:`drillstring._kernels.update_banded`); None where a family is dense."""
        if any(op.bands is None for op in self.ops.values()):
            return None
        return {"banded": True, "r": {f: np.empty(fam.n) for f, fam in self.model.families.items()}, **self._bit_plan()}

    def _step_banded(self, n: int):
        """:meth:`step` of a full model with banded operators: one compiled pass per family."""
        from . import _kernels as K

        cfg, plan, ops = self.cfg, self.compiled, self.ops
        dt, Omega = cfg.dt, cfg.Omega
        x, x_prev = self.x, self.x_prev
        G = self.forces.evaluate(n, x, x_prev, Omega * (n * dt))
        G["torsion"] = G["torsion"] + self.f_top
        x_new = {}
        for f in x:
            x_new[f] = np.empty_like(x[f])
            Kb, Mb = ops[f].bands
            K.update_banded(x[f], x_prev[f], np.ascontiguousarray(G[f]), Kb, Mb, ops[f].Ainv.data, dt, plan["r"][f], x_new[f])
        wbit = np.empty(cfg.B)
        K.bit_newton(x_new["torsion"], x_prev["torsion"], self.e_bit, plan["g_bit"], plan["gamma"], Omega, dt,
                     *plan["law"], wbit)
        self.x_new = x_new
        return wbit

    def _step_compiled(self, n: int):
        """:meth:`step` with the compiled update: the same operations, fused per family."""
        from . import _kernels as K

        cfg, plan = self.cfg, self.compiled
        dt, Omega, B = cfg.dt, cfg.Omega, cfg.B
        x, x_prev = self.x, self.x_prev
        G = self.forces.evaluate(n, x, x_prev, Omega * (n * dt))
        G["torsion"] += self.f_top
        om2, ainv = plan["om2"], plan["ainv"]
        x_new = {}
        if self.stack_lateral:
            x_new["y"], x_new["z"] = np.empty_like(x["y"]), np.empty_like(x["z"])
            K.pair_rhs(x["y"], x_prev["y"], G["y"], x["z"], x_prev["z"], G["z"], om2["y"], dt, plan["R"])
            if "Ap" in plan:
                K.sym_pair_product(plan["Ap"], plan["R"], plan["D"])
            elif "R_groups" in plan:
                np.matmul(plan["R_groups"], plan["AinvT"], out=plan["D_groups"])
            else:
                np.matmul(plan["R"], plan["AinvT"], out=plan["D"])
            K.pair_finish(x_prev["y"], x_prev["z"], plan["D"], x_new["y"], x_new["z"])
        for f in ainv:
            x_new[f] = np.empty_like(x[f])
            K.update_diag(x[f], x_prev[f], G[f], om2[f], ainv[f], dt, x_new[f])
        wbit = np.empty(B)
        K.bit_newton(x_new["torsion"], x_prev["torsion"], self.e_bit, plan["g_bit"], plan["gamma"], Omega, dt,
                     *plan["law"], wbit)
        self.x_new = x_new
        return wbit

    # ------------------------------------------------------------------ one step
    def step(self, n: int):
        """Forces at ``t_n``, then ``x_{n+1}``; returns the centred bit speed at ``t_n`` (B,).

        With the torsion locked the torsion coordinates of ``x_{n+1}`` are set back to zero (the angle
        Omega t) after the step, and the bit turns at Omega: the torques on the torsion DOF are then the
        reactions of the constraint, and only the lateral update of the step stands."""
        wbit = self._step(n)
        if self.locked:
            self.x_new["torsion"].fill(0.0)
            wbit = self.cfg.Omega.copy()
        return wbit

    def _step(self, n: int):
        if self.compiled is not None:
            return self._step_banded(n) if "banded" in self.compiled else self._step_compiled(n)
        cfg, ops, model = self.cfg, self.ops, self.model
        dt, Omega = cfg.dt, cfg.Omega
        x, x_prev = self.x, self.x_prev
        G = self.forces.evaluate(n, x, x_prev, Omega * (n * dt))
        G["torsion"] = G["torsion"] + self.f_top
        # (M + dt/2 C) x_{n+1} = dt^2 (F - K x_n) + 2 M x_n - (M - dt/2 C) x_{n-1}, with M - dt/2 C = 2 M - A
        rhs = {f: dt**2 * (G[f] - ops[f].K(x[f])) + 2.0 * ops[f].M(x[f] - x_prev[f]) for f in G}
        x_new = {}
        if self.stack_lateral and ops["y"].Ainv.data.shape[0] == cfg.B:
            both = np.matmul(ops["y"].Ainv.data, np.stack((rhs["y"], rhs["z"]), axis=-1))
            x_new["y"] = x_prev["y"] + both[..., 0]
            x_new["z"] = x_prev["z"] + both[..., 1]
            x_new["torsion"] = x_prev["torsion"] + ops["torsion"].Ainv(rhs["torsion"])
        else:
            for f in rhs:
                x_new[f] = x_prev[f] + ops[f].Ainv(rhs[f])
        # implicit bit torque at the centred bit speed: s = s* - dt^2 gamma T((s - s_prev)/(2 dt) + Omega)
        br = model.params.bit_rock
        law = (br["a0"], br["a1"], br["a2"], br["a3"])
        xt = x_new["torsion"]
        s_star = xt @ self.e_bit
        s_prev = x_prev["torsion"] @ self.e_bit
        dt2g = dt**2 * self.gamma
        B = s_star.size
        s = s_star.copy()
        for _ in range(6):
            wbit = (s - s_prev) / (2 * dt) + Omega
            h = 1e-6 * np.maximum(1.0, np.abs(wbit))
            TT = bit_torque(model.wob, np.concatenate((wbit, wbit + h)), *law)  # T and T(w + h) in one call
            T = TT[:B]
            dT = (TT[B:] - T) / h
            res = s - s_star + dt2g * T
            update = res / (1.0 + dt2g * dT / (2 * dt))
            s = s - update
            if not update.any():  # converged exactly: the remaining iterations would repeat this one
                break
        wbit = (s - s_prev) / (2 * dt) + Omega
        T = bit_torque(model.wob, wbit, *law)
        x_new["torsion"] = xt - (dt**2 * T)[:, None] * self.g_bit
        self.x_new = x_new
        return wbit

    def record(self, n: int, wbit):
        """Indicators at step ``n`` (the state of :meth:`step` ``n`` and its centred bit speed)."""
        self.indicators.record(n, n * self.cfg.dt, wbit, self.forces)

    def advance(self):
        """Make ``x_{n+1}`` the current state."""
        self.forces.advance(self.x_new)
        self.x_prev, self.x, self.x_new = self.x, self.x_new, None

    def blown_up(self):
        """Members whose physical state is non-finite or beyond 1 km (every DOF)."""
        bad = np.zeros(self.cfg.B, bool)
        for f, fam in self.model.families.items():
            q = fam.to_physical(self.x[f])
            bad |= ~np.isfinite(q).all(axis=1) | (np.abs(q).max(axis=1, initial=0.0) > 1e3)
        return bad

    def freeze(self, mask):
        """Hold diverged members at zero so they cannot poison the batch."""
        for f in self.x:
            self.x[f][mask] = 0.0
            self.x_prev[f][mask] = 0.0
        self.forces.freeze(mask)



def _simulate(model: TimeDomainModel, rpm, damping="rayleigh", duration: float = 100.0, dt: float | None = None,
              output_dt: float | None = None, steady_fraction: float | None = None, lateral_modal_damping=None,
              on_divergence: str = "raise", progress=None, check_every: int = 100,
              initial_state: str | None = None, initial_displacement: dict | None = None,
              initial_velocity: dict | None = None, kernel: str = "auto", damping_form: str = "auto",
              torsion: str = "free") -> SimulationResult:
    """Integrate a batch of drilling conditions with central differences.

    Parameters
    ----------
    model : TimeDomainModel
        Mesh, weight on bit and reduction.
    rpm : array_like (B,)
        Top-drive speeds Omega in rpm.
    damping : str or list of str
        Lateral damping model per member (``'rayleigh'``, ``'adapted'``, ``'polynomial'``).
    duration : float
        Simulated time (s).
    dt : float, optional
        Time step (s); default ``analysis.time_step_reduced`` or ``time_step_full``.
    output_dt : float, optional
        Interval of the recorded signals (s): a whole multiple of ``dt`` (refused otherwise), or below ``dt``
        to record every step; default :data:`DEFAULT_OUTPUT_DT` in whole steps of ``dt``.
    steady_fraction : float, optional
        Last fraction of the run used for the indices (default 0.2).
    lateral_modal_damping : array (S, m, m), optional
        Full modal damping matrices of the kept lateral modes (reduced model), the
        same for y and z (Sec. 4.2); overrides ``damping``.  ``S = B``: one matrix per
        member; ``S`` a divisor of ``B``: matrix ``s`` serves the ``B // S`` consecutive
        members ``s B/S ... (s + 1) B/S - 1`` (one random damping at several speeds), and
        the step applies each ``A_s^-1`` to all of them in one product.
    on_divergence : {'raise', 'flag'}
        Raise :class:`DivergenceError`, or freeze the diverged member, mark it and go on.
    initial_state : {'rest', 'rigid_rotation'}, optional
        Default ``analysis.initial_state``.  ``'rest'``: every DOF at rest in the absolute
        formulation (zero initial conditions of Eqs. 3.48-3.49) while the top drive turns at
        Omega from t = 0, i.e. ``phi = 0`` and ``phi_dot = -Omega`` in the relative torsion
        coordinates.  ``'rigid_rotation'``: the string turning rigidly at Omega, geometric
        centres at rest (every eccentric mass centre then starts at ``e Omega``).
    initial_displacement, initial_velocity : dict, optional
        Generalised coordinates ``{family: (B, n_f)}`` added to the named initial state,
        e.g. to start on a known steady orbit (relative torsion coordinates).
    kernel : {'auto', 'restricted', 'general'}
        Forces of :class:`CentralDifference` (see :func:`simulate`).
    damping_form : {'auto', 'spectral'}
        Full model: the banded ``b1 M + b2 K`` where the law allows it and a banded solve of the step
        (``'auto'``), or every family's damping and ``A^-1`` dense (``'spectral'``, for comparison); see
        :meth:`drillstring.timedomain.TimeDomainModel.damping_operators`.
    torsion : {'free', 'locked'}
        ``'locked'`` holds every torsion DOF at the top drive's rotation Omega t from t = 0 (the torsional
        part of ``initial_state`` is then void): no stick-slip, the bit speed is Omega and S = 0; the
        lateral response, its unbalance (with phi_dot = Omega, phi_ddot = 0) and wall contact (with
        friction at phi_dot = Omega) are those of a string turning rigidly (:data:`TORSION_MODES`).  From
        rest the lateral families then start at rest under the full unbalance load of Omega, a start-up
        transient that the free start (the string spun up by its torsion) does not have; at most points of
        the maps it touches the wall within about 1 s (:mod:`drillstring.mechanisms` also starts a locked
        run on the linear steady orbit, which has none).
    """
    t_wall = time.perf_counter()
    cfg = run_settings(model, rpm, duration, dt, output_dt, steady_fraction, initial_state)
    rpm, B, dt, n_steps = cfg.rpm, cfg.B, cfg.dt, cfg.n_steps
    integ = CentralDifference(model, cfg, damping, lateral_modal_damping, forces=kernel,
                              initial_displacement=initial_displacement, initial_velocity=initial_velocity,
                              damping_form=damping_form, torsion=torsion).setup()
    names = integ.names
    diverged = np.zeros(B, bool)
    diverged_t = np.full(B, np.nan)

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

    for n in range(n_steps + 1):
        wbit = integ.step(n)
        integ.record(n, wbit)
        if n == n_steps:
            break
        integ.advance()
        if n % check_every == 0:
            tn = n * dt
            mark_diverged(integ.blown_up(), f"at t = {tn:.4g} s", tn)
            if diverged.any():
                integ.freeze(diverged)
        if progress is not None and n % 1000 == 0:
            progress(n, n_steps)

    ind = integ.indicators
    # a member that blew up after the last periodic check, or whose indicators are not finite
    mark_diverged(integ.blown_up() | ~np.isfinite(ind.s_max) | ~np.isfinite(ind.s_min) | ~np.isfinite(ind.r_steady),
                  f"by t = {duration:.4g} s", duration)
    for arr in (ind.bit, ind.v, ind.w, ind.r):
        arr[diverged] = np.nan
    for arr in (ind.r_steady, ind.r_obs_steady, ind.first_contact, ind.s_max, ind.s_min):
        arr[diverged] = np.nan
    obs = model.obs_node
    return SimulationResult(
        t=np.arange(ind.n_out) * cfg.every * dt, bit_speed=ind.bit, v_obs=ind.v, w_obs=ind.w, radial_ratio_max=ind.r,
        rpm=rpm, wob=model.wob, damping=names, kind=model.kind, geometric=model.geometric_enabled, dt=dt,
        steady_bit_speed_max=ind.s_max, steady_bit_speed_min=ind.s_min, steady_radial_ratio_max=ind.r_steady,
        contact_any=ind.contact_any, contact_steady=ind.contact_steady, diverged=diverged, diverged_time=diverged_t,
        wall_time_s=time.perf_counter() - t_wall, steady_start=cfg.steady_start_step * dt,
        observation_clearance=float(model.r_c[obs]),
        first_contact_time=ind.first_contact, contact_nodes_steady=ind.contact_nodes,
        contact_observation=ind.contact_nodes[:, obs].copy(), steady_radial_ratio_obs=ind.r_obs_steady,
        node_x=model.string.mesh.nodes.copy(), initial_state=cfg.initial_state,
        metadata={"kernel": integ.forces_kind}, torsion=torsion, every=cfg.every,
        steady_fraction=cfg.steady_fraction,
        minimum_duration_s=minimum_steps(cfg.every, cfg.steady_fraction, MIN_STEADY_SAMPLES) * cfg.dt,
    )
