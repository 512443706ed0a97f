"""Nonlinear time-domain model: full and reduced systems, their damping, stability limit and forces (Secs. 3.3, 3.4, 5).

Coordinates
-----------
The torsion angle is integrated *relative to the rigid rotation* of the top drive:
``phi_abs(x, t) = Omega t + phi(x, t)`` with ``phi(0, t) = 0``.  Because a rigid
rotation stores no strain energy (``K 1_phi = 0``), the top-drive forcing of
Eqs. 3.48-3.49 reduces to the constant generalised force ``-C (Omega 1_phi)``:
only the mass-proportional part ``b1 M_T`` of the torsional damping survives.
This avoids the growing ``Omega t`` terms; ``tests/test_timedomain.py`` checks
that both forms give the same response.

Systems
-------
The linear DOF split into three uncoupled families (lateral y, lateral z, torsion;
see :mod:`drillstring.modal`).  Each family has generalised coordinates ``x_f``
and a map ``u_f = P_f x_f`` to its physical DOF:

* ``kind='full'``: ``P_f = I``, the consistent M, K and the damping matrices of
  chapter 4 (every DOF of the mesh);
* ``kind='reduced'``: ``P_f`` holds the family's share of the first ``n_modes``
  mass-normalised modes (Sec. 3.4, App. D), ``M_f = I``, ``K_f = diag(omega^2)``,
  ``C_f = diag(2 xi omega)`` (or a full modal damping matrix per batch member).

Nonlinear forces (bit torque, wall contact, unbalance and, for the complete
model, the geometric terms) are evaluated in physical coordinates and projected
back with ``P_f^T`` (App. D).  The unbalance of the eccentric elements is
:class:`drillstring.unbalance.EccentricElements`.  The forces are local, so the integrator of a
reduced model without geometric terms projects only the rows they need
(:class:`drillstring.projected_forces.RestrictedForces`).

Integrator
----------
:mod:`drillstring.integrator` (:class:`~drillstring.integrator.CentralDifference`,
:func:`~drillstring.integrator.simulate`): central differences, with the damping centred in time,
``(M + dt/2 C) x_{n+1} = dt^2 (F_n - K x_n) + 2 M x_n - (M - dt/2 C) x_{n-1}``,
evaluated as ``x_{n+1} = x_{n-1} + A^-1 [dt^2 (F_n - K x_n) + 2 M (x_n - x_{n-1})]`` with
``A = M + dt/2 C`` (one product with ``A^-1`` per step and family, none with C).
The centred damping does not shorten the stability limit ``dt < 2/omega_max``;
the limit is computed with the contact stiffness of every node added (the
stiffest the system can become).  The bit torque is applied implicitly at the
centred bit speed (a scalar Newton solve per batch member, a rank-one update of
the step), so its steep slope near zero speed does not limit ``dt`` either.
Contact, friction and unbalance use the backward velocity ``(x_n - x_{n-1})/dt``
and, for the eccentric inertia coupling, the previous step's acceleration.

Every array carries a leading batch axis: one call integrates many top speeds
and damping matrices for the same mesh and weight on bit.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import scipy.linalg

from .config import ConfigError, ModelParameters
from .damping import (MODELS, damping_model, lateral_damping_matrix, rayleigh_damping_matrix, torsional_damping_matrix,
                      torsional_modal_damping)
from .fem import DOF_PER_NODE, PHI, V, W, DrillString
from .forces import bit_torque, wall_contact
from .modal import ModalResult, ModeStore, modal_analysis
from .unbalance import EccentricElements

__all__ = ["DAMPING_FORMS", "BatchOperator", "StabilityError", "DivergenceError", "TimeDomainModel", "lower_band",
           "rpm_to_rad_s"]

FAMILIES = ("y", "z", "torsion")
INITIAL_STATES = ("rest", "rigid_rotation")
DAMPING_FORMS = ("auto", "spectral")  # the forms of the full model's damping (TimeDomainModel.damping_operators)


class StabilityError(ConfigError):
    """The time step exceeds the central-difference stability limit."""


class DivergenceError(RuntimeError):
    """The state became non-finite during integration."""


def rpm_to_rad_s(rpm):
    return np.asarray(rpm, dtype=float) * 2.0 * np.pi / 60.0

# ------------------------------------------------------------------ linear operators over a batch
class BatchOperator:
    """A linear map applied to a batch of vectors X of shape (B, n)."""

    def __init__(self, kind: str, data):
        self.kind, self.data = kind, data

    def __call__(self, X):
        k, A = self.kind, self.data
        if k == "identity":
            return X
        if k == "diag":
            return X * A
        if k == "dense":
            return X @ A.T
        if k == "dense_batch":  # one matrix per member, or per group of B // S consecutive members
            S, B = A.shape[0], X.shape[0]
            if S == B:
                return np.matmul(A, X[..., None])[..., 0]
            return np.matmul(X.reshape(S, B // S, -1), A.transpose(0, 2, 1)).reshape(X.shape)
        if k == "sparse":
            return np.asarray((A @ X.T).T)
        if k == "banded_solve":  # A: the lower Cholesky band of a symmetric positive definite matrix
            return scipy.linalg.cho_solve_banded((A, True), X.T, check_finite=False).T
        raise AssertionError(k)


def lower_band(A) -> np.ndarray:
    """LAPACK's lower band storage ``ab[k, j] = A[j + k, j]`` (``k = 0..p``, ``p`` the half-bandwidth) of a
    sparse symmetric matrix; raises if ``A`` is not symmetric."""
    import scipy.sparse as sps

    A = sps.csr_matrix(A)
    A.sum_duplicates()
    scale = abs(A).max() if A.nnz else 1.0
    if A.shape[0] != A.shape[1] or (A.nnz and abs(A - A.T).max() > 1e-13 * scale):
        raise AssertionError("lower_band needs a symmetric matrix")
    L = sps.tril(A).tocoo()
    p = int((L.row - L.col).max()) if L.nnz else 0
    ab = np.zeros((p + 1, A.shape[0]))
    np.add.at(ab, (L.row - L.col, L.col), L.data)
    return ab


@dataclass
class _Family:
    name: str
    dof: np.ndarray  # positions in the free-DOF vector
    P: np.ndarray | None  # physical <- generalised (None: identity)
    omega: np.ndarray  # natural frequencies of the kept coordinates (reduced) or of the family (full)

    @property
    def n(self) -> int:
        return self.P.shape[1] if self.P is not None else self.dof.size

    def __post_init__(self):
        if self.P is not None:
            # contiguous copies: matmul on a strided view of the mode matrix misses BLAS
            self.P = np.ascontiguousarray(self.P)
            self.PT = np.ascontiguousarray(self.P.T)

    def to_physical(self, X):
        return X if self.P is None else X @ self.PT

    def to_generalised(self, G):
        return G if self.P is None else G @ self.P


class TimeDomainModel:
    """The drill string for one mesh and one weight on bit, ready to integrate.

    Parameters
    ----------
    params : ModelParameters
    mesh : str
        Table 5.2 mesh (default ``'4n'``).
    wob : float
        Weight on bit (N).
    kind : {'reduced', 'full'}
        Modal reduction with the first ``n_modes`` modes, or every DOF.
    n_modes : int, optional
        Modes kept by the reduced model (default ``analysis.reduced_modes``, 500).
    geometric : bool
        Add the geometric nonlinear forces f_K, f_G, f_M ("complete model", Sec. 5.2).
        Without them this is the "simplified model"; unbalance is always kept.
    modal : ModalResult or ModeStore, optional
        The string's modes, or a store of the workflow's modes files to take them from (checked
        against this string); solved here when omitted.
    """

    def __init__(self, params: ModelParameters, mesh: str = "4n", wob: float = 220e3, kind: str = "reduced",
                 n_modes: int | None = None, geometric: bool = False, modal: ModalResult | ModeStore | None = None):
        if kind not in ("reduced", "full"):
            raise ConfigError(f"model kind = {kind!r}: allowed are 'reduced' and 'full'")
        self.params = params
        self.kind = kind
        self.geometric_enabled = bool(geometric)
        self.string = DrillString(params, mesh, wob)
        self.wob = float(wob)
        if isinstance(modal, ModeStore):  # the workflow's modes files
            modal = modal.modal(self.string)
        self.modal = modal if modal is not None else modal_analysis(self.string)
        self.omega_1 = float(self.modal.families["y"].omega[0])
        ds = self.string
        n_total = ds.n_dof
        if n_modes is None:
            n_modes = int(params.analysis["reduced_modes"])
        if kind == "reduced" and not (1 <= n_modes <= n_total):
            raise ConfigError(f"n_modes = {n_modes!r}: must be between 1 and the model's {n_total} DOF")
        self.n_modes_requested = n_modes if kind == "reduced" else n_total  # before completing y/z pairs
        self.n_modes = n_modes if kind == "reduced" else n_total
        _, labels, _ = self.modal.combined(self.n_modes)
        if kind == "reduced" and np.sum(labels == "y") != np.sum(labels == "z"):
            # keep whole y/z pairs (equal frequencies): the symmetric string has the same lateral
            # modes in both planes, and a random damping shared by y and z (Sec. 4.2) needs them
            self.n_modes += 1
            _, labels, _ = self.modal.combined(self.n_modes)
        self.families: dict[str, _Family] = {}
        for fam in FAMILIES:
            fm = self.modal.families[fam]
            if kind == "reduced":
                k = int(np.sum(labels == fam))
                self.families[fam] = _Family(fam, fm.dof, fm.shapes[:, :k], fm.omega[:k])
            else:
                self.families[fam] = _Family(fam, fm.dof, None, fm.omega)
        self._index_maps()
        #: the unbalance of the eccentric elements (their Gauss-point data and forces)
        self.eccentric = EccentricElements.of_string(ds, params.density)
        #: the geometric nonlinear forces f_K, f_G, f_M of the complete model (None: simplified model)
        self.geometric = None
        if self.geometric_enabled:
            from .geometric import GeometricNonlinearity

            self.geometric = GeometricNonlinearity(ds)

    # ------------------------------------------------------------------ index bookkeeping
    def _index_maps(self):
        ds = self.string
        n_all = DOF_PER_NODE * ds.mesh.n_nodes
        self.n_all = n_all
        self.free_all = ds.free  # free position -> all-DOF index
        self.family_all = {f: ds.free[fam.dof] for f, fam in self.families.items()}
        self.bit_node = ds.mesh.n_nodes - 1
        self.obs_node = ds.observation_node()
        # bit torsion DOF inside the torsion family's physical vector
        tors_all = self.family_all["torsion"]
        self.bit_row = int(np.flatnonzero(tors_all == DOF_PER_NODE * self.bit_node + PHI)[0])
        self.r_c = ds.clearance
        self.R_o = ds.node_outer_diameter / 2.0
        ep = ds.element_properties
        # eccentricity at a node: that of the element below it (the bit node: the last element)
        el_of_node = np.minimum(np.arange(ds.mesh.n_nodes), ds.mesh.n_elements - 1)
        self.node_e = ep["e"][el_of_node]
        self.node_phase = ep["phase"][el_of_node]

    # ------------------------------------------------------------------ damping
    def lateral_modal_damping(self, name: str, family: str = "y") -> np.ndarray:
        """Diagonal modal damping 2 xi omega of the kept lateral modes of ``family`` (reduced model)."""
        dm = damping_model(self.params, name, self.omega_1)
        fam = self.families[family]
        return dm.modal_damping(fam.omega, f"the {self.kind} model's {family} family ({fam.n} modes)")

    def damping_operators(self, damping, B: int, lateral_modal=None, form: str = "auto"):
        """Per-family damping operators for the batch: ``(names, {family: BatchOperator})``, the damping law of each
        member and the linear map ``C_f`` of each family (one object shared by y and z where they share it).

        ``form`` (full model): ``'auto'`` builds the banded ``b1 M + b2 K`` of Eqs. 4.2 and 4.6 where the
        law allows it (torsion always; lateral: Rayleigh for the whole batch) and the dense spectral
        ``M Phi diag(2 xi w) Phi^T M`` for the other laws; ``'spectral'`` builds every family dense (torsion
        ``b1 M + b2 K`` as a dense matrix, lateral spectral), for comparison.
        """
        if form not in DAMPING_FORMS:
            raise ConfigError(f"damping form = {form!r}: allowed are {list(DAMPING_FORMS)}")
        p = self.params
        names = [damping] * B if isinstance(damping, str) else list(damping)
        if len(names) != B:
            raise ConfigError(f"damping: got {len(names)} entries for a batch of {B}")
        for nm in names:
            if nm not in MODELS and nm != "custom":  # "custom": a label for members given lateral_modal_damping
                raise ConfigError(f"damping = {nm!r}: unknown; allowed models are {list(MODELS)}")
        ops = {}
        if self.kind == "reduced":
            om_t = self.families["torsion"].omega
            ops["torsion"] = BatchOperator("diag", torsional_modal_damping(om_t, p))
            if lateral_modal is not None:
                lm = np.asarray(lateral_modal, dtype=float)
                n_l = self.families["y"].n
                if self.families["z"].n != n_l:
                    raise ConfigError(
                        f"n_modes = {self.n_modes}: keeps {n_l} y and {self.families['z'].n} z modes; a random "
                        f"lateral damping shared by y and z (Sec. 4.2) needs whole y/z pairs (use an even split)")
                if lm.ndim != 3 or lm.shape[1:] != (n_l, n_l) or lm.shape[0] < 1 or B % lm.shape[0]:
                    raise ConfigError(f"lateral_modal_damping: shape {lm.shape}, expected (S, {n_l}, {n_l}) with S = {B} "
                                      f"(one matrix per member) or S a divisor of the batch of {B} (one matrix per "
                                      f"group of {B} // S consecutive members)")
                ops["y"] = ops["z"] = BatchOperator("dense_batch", lm)  # one object: y and z share A^-1
            else:
                for f in ("y", "z"):
                    uniq = {nm: self.lateral_modal_damping(nm, f) for nm in set(names)}
                    if len(uniq) == 1:
                        ops[f] = BatchOperator("diag", next(iter(uniq.values())))
                    else:
                        ops[f] = BatchOperator("diag", np.stack([uniq[nm] for nm in names]))
        else:
            ds = self.string
            banded = form == "auto"
            Mt, Kt = (ds.family_matrix(A, "torsion") for A in (ds.M, ds.K))
            Ct = torsional_damping_matrix(Mt, Kt, p)
            ops["torsion"] = BatchOperator("sparse", Ct.tocsr()) if banded else BatchOperator("dense", Ct.toarray())
            for f in ("y", "z"):
                fm = self.modal.families[f]
                if banded and set(names) == {"rayleigh"}:
                    Mf, Kf = (ds.family_matrix(A, f) for A in (ds.M, ds.K))
                    ops[f] = BatchOperator("sparse", rayleigh_damping_matrix(Mf, Kf, damping_model(p, "rayleigh", self.omega_1)).tocsr())
                    continue
                Mf = ds.block(ds.M, f)
                mats = {nm: lateral_damping_matrix(Mf, fm.shapes, fm.omega, damping_model(p, nm, self.omega_1))
                        for nm in set(names)}
                if len(mats) == 1:
                    ops[f] = BatchOperator("dense", next(iter(mats.values())))
                else:
                    ops[f] = BatchOperator("dense_batch", np.stack([mats[nm] for nm in names]))
        return names, ops

    # ------------------------------------------------------------------ stability
    def stability_limit(self) -> float:
        """Largest stable central-difference step (s): ``2 / omega_eff``.

        ``omega_eff`` is the highest natural frequency of the kept coordinates with
        the wall stiffness k_s added at every node (every node in contact at once is
        the stiffest configuration the system can reach).  Centred viscous damping
        and the implicit bit torque do not shorten the limit.
        """
        ks = self.params.contact_stiffness
        ds = self.string
        om2 = 0.0
        for f in ("y", "z"):
            fam = self.families[f]
            comp = V if f == "y" else W
            rows = np.flatnonzero(self.family_all[f] % DOF_PER_NODE == comp)
            if fam.n == 0:  # a reduced model that keeps no mode of this family
                continue
            if self.kind == "reduced":
                P = fam.P[rows]
                Kc = np.diag(fam.omega**2) + ks * (P.T @ P)
                lam = scipy.linalg.eigvalsh(Kc, subset_by_index=[fam.n - 1, fam.n - 1])[0]
            else:
                Kf = ds.block(ds.K, f)
                Kf[rows, rows] += ks
                lam = scipy.linalg.eigvalsh(Kf, ds.block(ds.M, f), subset_by_index=[fam.n - 1, fam.n - 1])[0]
            om2 = max(om2, lam)
        if self.families["torsion"].n:
            om2 = max(om2, float(self.families["torsion"].omega.max()) ** 2)
        if not om2 > 0:
            raise ConfigError(f"n_modes = {self.n_modes_requested!r}: the model keeps no mode with a frequency, so it has "
                              f"no stability limit; keep more modes")
        return 2.0 / np.sqrt(om2)

    # ------------------------------------------------------------------ nonlinear forces
    def nonlinear_forces(self, q_all, qd_all, qdd_all, theta, Omega, include_bit=False):
        """All nonlinear generalised forces on every DOF, shape (B, n_all).

        ``q_all`` holds the relative torsion angle; ``theta = Omega t`` is added for
        the absolute angle, ``Omega`` for the absolute speed.  The bit torque is
        applied implicitly by the integrator unless ``include_bit``.
        """
        p = self.params
        f = np.zeros_like(q_all)
        v, w = q_all[:, V::DOF_PER_NODE], q_all[:, W::DOF_PER_NODE]
        vd, wd = qd_all[:, V::DOF_PER_NODE], qd_all[:, W::DOF_PER_NODE]
        phi_abs = q_all[:, PHI::DOF_PER_NODE] + theta[:, None]
        phid_abs = qd_all[:, PHI::DOF_PER_NODE] + Omega[:, None]
        ey, ez = self.contact_eccentricity(phi_abs)
        fy, fz, tq = wall_contact(v, w, vd, wd, phid_abs, self.r_c, self.R_o, p.contact_stiffness,
                                  p.friction_coefficient, p.friction_regularisation, ey, ez)
        f[:, V::DOF_PER_NODE] += fy
        f[:, W::DOF_PER_NODE] += fz
        f[:, PHI::DOF_PER_NODE] += tq
        # the unbalance needs the absolute speed (centrifugal force rho A e phi_dot_abs^2)
        qd_abs = qd_all.copy()
        qd_abs[:, PHI::DOF_PER_NODE] = phid_abs
        self.eccentric.add_forces(q_all, qd_abs, qdd_all, theta, f)
        if include_bit:
            br = p.bit_rock
            f[:, DOF_PER_NODE * self.bit_node + PHI] -= bit_torque(self.wob, phid_abs[:, -1], br["a0"], br["a1"],
                                                                    br["a2"], br["a3"])
        if self.geometric is not None:
            f += self.geometric_forces(q_all, qd_all, qdd_all, theta, Omega)
        return f

    def contact_eccentricity(self, phi_abs):
        """The eccentricity vector ``e`` of the contact torque's lever arm ``b = R_0 - e`` at the nodes,
        ``(e_y, e_z)`` like ``phi_abs`` (absolute torsion angles, (..., n_nodes)): the mass centre's
        (Eq. 3.61) by default, zero with ``contact.lever_arm: geometric_centre`` (b = R_0)."""
        if self.params.contact_lever_arm == "mass_centre":
            psi = phi_abs + self.node_phase
            return self.node_e * np.cos(psi), self.node_e * np.sin(psi)
        zero = np.zeros_like(phi_abs)
        return zero, zero

    def geometric_forces(self, q_all, qd_all, qdd_all, theta, Omega):
        """f_K + f_G + f_M of the complete model (B, n_all) from the relative state: the absolute angle
        ``phi + theta`` and speed ``phi_dot + Omega`` are what the energies of Eqs. 3.14-3.24 take."""
        qa = q_all.copy()
        qa[:, PHI::DOF_PER_NODE] += theta[:, None]
        qd_abs = qd_all.copy()
        qd_abs[:, PHI::DOF_PER_NODE] += Omega[:, None]
        return self.geometric.total(qa, qd_abs, qdd_all)

    def unbalance_load(self) -> dict[str, np.ndarray]:
        """Complex amplitude of the linear unbalance load per unit ``Omega^2`` on every DOF,
        ``{"y": f_v, "z": f_w}`` (:meth:`drillstring.unbalance.EccentricElements.load`)."""
        return self.eccentric.load(self.n_all)

    def steady_unbalance_orbit(self, rpm, damping: str = "rayleigh"):
        """Linear steady orbit of the unbalance at constant rotation, without wall contact or bit torque.

        Mode by mode, ``eta_i = Omega^2 phi_i^T f / (omega_i^2 - Omega^2 + j Omega c_i)`` with ``f`` the
        unbalance load per unit Omega^2 (``rho A e exp(j alpha_0)`` in the y plane, ``-j`` times it in
        the z plane) and ``c_i = 2 xi_i omega_i`` of the damping model; the kept modes of a reduced
        model, every mode of a full one.  Returns the complex amplitudes ``(V, W)`` of v and w at every
        node, shape (B, n_nodes) each; the orbit of a node is ``Re((V, W) exp(j Omega t))``.
        """
        n_nodes = self.string.mesh.n_nodes
        modal = self._steady_unbalance_modal(rpm, damping)
        out = {}
        for f, comp in (("y", V), ("z", W)):
            eta, P = modal[f]
            phys = eta @ P.T  # (B, n_family_dof)
            nodal = np.zeros((eta.shape[0], n_nodes), complex)
            rows = np.flatnonzero(self.family_all[f] % DOF_PER_NODE == comp)
            nodal[:, self.family_all[f][rows] // DOF_PER_NODE] = phys[:, rows]
            out[f] = nodal
        return out["y"], out["z"]

    def _steady_unbalance_modal(self, rpm, damping: str) -> dict:
        """``{family: (eta, P)}`` of :meth:`steady_unbalance_orbit`: the complex modal amplitudes (B, m) of the
        lateral families and their mode matrices."""
        Omega = rpm_to_rad_s(np.atleast_1d(rpm))
        loads = self.unbalance_load()
        out = {}
        for f in ("y", "z"):
            fam = self.families[f]
            P = fam.P if fam.P is not None else self.modal.families[f].shapes
            om = fam.omega
            c = damping_model(self.params, damping, self.omega_1).modal_damping(om, f"the {f} family")
            modal_f = P.T @ loads[f][self.family_all[f]]
            out[f] = (Omega[:, None] ** 2 * modal_f / (om**2 - Omega[:, None] ** 2 + 1j * Omega[:, None] * c), P)
        return out

    def steady_unbalance_state(self, rpm, damping: str = "rayleigh") -> tuple[dict, dict]:
        """The state at t = 0 on the linear steady unbalance orbit (:meth:`steady_unbalance_orbit`) of a reduced
        model: ``(initial_displacement, initial_velocity)`` of :func:`drillstring.integrator.simulate`,
        generalised coordinates ``{"y": (B, n_y), "z": (B, n_z)}`` (``Re eta``, ``Re(j Omega eta)``)."""
        if self.kind != "reduced":
            raise ConfigError(f"steady_unbalance_state needs a reduced model (kind = {self.kind!r})")
        Omega = rpm_to_rad_s(np.atleast_1d(rpm))
        modal = self._steady_unbalance_modal(rpm, damping)
        return ({f: eta.real for f, (eta, _) in modal.items()},
                {f: (1j * Omega[:, None] * eta).real for f, (eta, _) in modal.items()})

    def steady_unbalance_radius(self, rpm, damping: str = "rayleigh"):
        """Largest radial excursion of each node on the linear steady orbit, (B, n_nodes) in m.

        The orbit ``Re((V, W) e^{j Omega t})`` is an ellipse whose semi-major axis is
        ``sqrt((|V|^2 + |W|^2 + |V^2 + W^2|) / 2)``.
        """
        Vn, Wn = self.steady_unbalance_orbit(rpm, damping)
        return np.sqrt(0.5 * (np.abs(Vn) ** 2 + np.abs(Wn) ** 2 + np.abs(Vn**2 + Wn**2)))

    def regime(self, result):
        """The regime indicators of a batch this model simulated (:func:`drillstring.regimes.identify` with
        the model's severity threshold and the outer radius at the observation node); ``result`` a
        :class:`drillstring.integrator.SimulationResult`."""
        from .regimes import identify

        return identify(result, self.params.analysis["severity_threshold"], self.R_o[self.obs_node],
                        first_lateral_decay_rate=self.first_lateral_decay_rate(result.damping))

    def first_lateral_decay_rate(self, damping) -> np.ndarray:
        """``xi_1 omega_1`` (1/s) of the first lateral mode under each law of ``damping`` (a list of names, as a
        :class:`~drillstring.integrator.SimulationResult` carries them): the decay rate of the slowest start-up
        transient.  NaN for a member of random modal damping (``'custom'``)."""
        rate = {nm: float(damping_model(self.params, nm, self.omega_1).ratio(self.omega_1)) * self.omega_1
                for nm in dict.fromkeys(damping) if nm in MODELS}
        return np.array([rate.get(nm, np.nan) for nm in damping])

    def lateral_perturbation(self, directions, amplitude: float) -> dict:
        """Initial lateral displacements along the first lateral mode, one member per direction.

        The mode's largest nodal translation is ``amplitude`` (m); member ``k`` displaces it in the
        direction ``directions[k]`` (rad) of the cross-section plane (``cos`` into y, ``sin`` into z).
        Returns the ``initial_displacement`` of :func:`drillstring.integrator.simulate` for a reduced model: generalised
        coordinates ``{"y": (B, n_y), "z": (B, n_z)}``.
        """
        if self.kind != "reduced":
            raise ConfigError(f"lateral_perturbation needs a reduced model (kind = {self.kind!r})")
        if not (np.isfinite(amplitude) and amplitude > 0):
            raise ConfigError(f"perturbation amplitude = {amplitude!r}: must be a finite length > 0 m")
        directions = np.atleast_1d(np.asarray(directions, float))
        out = {}
        for f, comp, trig in (("y", V, np.cos), ("z", W, np.sin)):
            fam = self.families[f]
            shape = fam.to_physical(np.eye(fam.n)[:1])[0]  # first mode, physical DOF of the family
            translation = self.family_all[f] % DOF_PER_NODE == comp
            scale = amplitude / np.max(np.abs(shape[translation]))
            out[f] = np.outer(trig(directions) * scale, np.eye(fam.n)[0])
        return out

    def topdrive_force(self, Omega) -> np.ndarray:
        """Constant generalised force of the top drive in relative coordinates, (B, n_torsion_phys).

        ``-(C_T 1) Omega`` restricted to the free torsional DOF (Eq. 3.49 with the rigid
        rotation removed; only ``b1 M_T`` contributes because ``K_T 1 = 0``).
        """
        ds = self.string
        p = self.params
        tors = DOF_PER_NODE * np.arange(ds.mesh.n_nodes) + PHI
        Mt = ds.mass_all[tors][:, tors]
        Kt = ds.stiffness_all[tors][:, tors]
        ones = np.ones(tors.size)
        Ct1 = np.asarray(torsional_damping_matrix(Mt @ ones, Kt @ ones, p)).ravel()  # C_T 1 = b1 M_T 1 + b2 K_T 1
        # free torsional DOF are nodes 1..N in order
        return -np.outer(Omega, Ct1[1:])

