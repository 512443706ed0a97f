"""Nonlinear time-domain model: full and reduced systems, central-difference integration (Secs. 3.3, 3.4, 5).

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
back with ``P_f^T`` (App. D).  The forces are local, so the kernel of a reduced
model without geometric terms (:class:`_RestrictedForces`) projects only the rows
they need: v and w at the nodes, the DOF of the eccentric elements, and the contact
quantities at the nodes that touch; its elementwise work is compiled (numba,
:mod:`drillstring._kernels`).  The complete and the full models evaluate
them on the full DOF vector (:class:`_FullVectorForces`); ``simulate(kernel=
'reference')`` is the former kernel, which always does.

Integrator
----------
Central differences, with the damping centred in time,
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

import time
from dataclasses import dataclass, field

import numpy as np
import scipy.linalg

from .config import ConfigError, ModelParameters
from .damping import MODELS, damping_model, lateral_damping_matrix, rayleigh_damping_matrix, torsional_damping_matrix
from .fem import DOF_PER_NODE, PHI, THETA_Y, THETA_Z, V, W, DrillString
from .forces import bit_torque, wall_contact
from .modal import ModalResult, ModeStore, modal_analysis
from .shape import element_rows

__all__ = ["StabilityError", "DivergenceError", "TimeDomainModel", "SimulationResult", "CentralDifference", "simulate",
           "rpm_to_rad_s"]

FAMILIES = ("y", "z", "torsion")
INITIAL_STATES = ("rest", "rigid_rotation")



class StabilityError(ConfigError):
    """The time step exceeds the central-difference stability limit."""


class DivergenceError(RuntimeError):
    """The state became non-finite during integration."""


def rpm_to_rad_s(rpm):
    return np.asarray(rpm, dtype=float) * 2.0 * np.pi / 60.0


# ------------------------------------------------------------------ linear operators over a batch
class _Op:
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
        if k == "dense_batch":
            return np.matmul(A, X[..., None])[..., 0]
        if k == "sparse":
            return np.asarray((A @ X.T).T)
        if k == "banded_solve":  # A: the lower Cholesky band of a symmetric positive definite matrix
            return scipy.linalg.cho_solve_banded((A, True), X.T, check_finite=False).T
        raise AssertionError(k)


def _op_from_matrix(A, batch: bool = False) -> _Op:
    import scipy.sparse as sps

    if sps.issparse(A):
        return _Op("sparse", A.tocsr())
    A = np.asarray(A)
    if A.ndim == 1 or (batch and A.ndim == 2):
        return _Op("diag", A)
    return _Op("dense_batch" if batch else "dense", A)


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


@dataclass
class _StepOperators:
    """One family's operators for one integration: ``M``, ``K``, ``(M + dt/2 C)^-1`` and the dense ``M``
    of a full model. Built per call of :func:`simulate`, never stored on the (shared) model."""

    M: _Op
    K: _Op
    Ainv: _Op = None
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

    @property
    def omega(self):
        return rpm_to_rad_s(self.rpm)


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
        self._geometric = None
        if self.geometric_enabled:
            from .geometric import GeometricNonlinearity

            self._geometric = GeometricNonlinearity(ds)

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
        # unbalance: elements with eccentricity, Gauss-Legendre quadrature (exact for the
        # cubic x linear products when phi is constant; 4 points resolve the trigonometric
        # variation of phi across a BHA element, which is tiny)
        self.ecc_elements = np.flatnonzero(ep["e"] > 0)
        gp, gw = np.polynomial.legendre.leggauss(4)
        t = 0.5 * (gp + 1.0)
        self._gw = 0.5 * gw
        h = ds.mesh.length[self.ecc_elements][:, None]
        # (n_el, n_g, 10) rows of N_v, N_w, N_phi (App. B)
        t_el = np.broadcast_to(t, (h.shape[0], t.size))
        self._Nv, self._Nw, self._Nphi = (np.stack(np.broadcast_arrays(*row), axis=-1)
                                          for row in element_rows(t_el, h, zero=np.zeros_like(t_el)))
        self._ecc_dofs = DOF_PER_NODE * self.ecc_elements[:, None] + np.arange(10)[None, :]
        rho = self.params.density
        self._rhoAe = (rho * ep["A"] * ep["e"])[self.ecc_elements]
        self._ecc_phase = ep["phase"][self.ecc_elements]
        self._ecc_len = ds.mesh.length[self.ecc_elements]
        # Sparse interpolation (Gauss-point field <- all DOF): one sparse product per field
        # replaces the gather/einsum/scatter-add of the element loop (App. D: forces are local).
        import scipy.sparse as sps

        n_el, n_g = self._Nv.shape[:2]
        rows = np.repeat(np.arange(n_el * n_g), 10)
        cols = np.repeat(self._ecc_dofs, n_g, axis=0).ravel()
        shape = (n_el * n_g, n_all)
        self._S = {k: sps.csr_matrix((N.reshape(-1), (rows, cols)), shape=shape)
                   for k, N in (("v", self._Nv), ("w", self._Nw), ("phi", self._Nphi))}
        for k in list(self._S):
            self._S[k].eliminate_zeros()
            self._S[k + "T"] = self._S[k].T.tocsr()
        self._gauss_phase = np.repeat(self._ecc_phase, n_g)
        self._gauss_scale = np.repeat(self._rhoAe * self._ecc_len, n_g) * np.tile(self._gw, n_el)

    # ------------------------------------------------------------------ damping
    def lateral_modal_damping(self, name: str, family: str = "y") -> np.ndarray:
        """Diagonal modal damping 2 xi omega of the kept lateral modes of ``family`` (reduced model)."""
        dm = damping_model(self.params, name, self.omega_1)
        fam = self.families[family]
        return dm.modal_damping(fam.omega, f"the {self.kind} model's {family} family ({fam.n} modes)")

    def _damping_ops(self, damping, B: int, lateral_modal=None, form: str = "auto"):
        """Per-family damping operators for the batch.

        ``form`` (full model): ``'auto'`` builds the banded ``b1 M + b2 K`` of Eqs. 4.2 and 4.6 where the
        law allows it (torsion always; lateral: Rayleigh for the whole batch) and the dense spectral
        ``M Phi diag(2 xi w) Phi^T M`` for the other laws; ``'spectral'`` builds every family dense (torsion
        ``b1 M + b2 K`` as a dense matrix, lateral spectral): the former operators, kept for comparison.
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
            ops["torsion"] = _Op("diag", p.damping["torsional_b1"] + p.damping["torsional_b2"] * om_t**2)
            if lateral_modal is not None:
                lm = np.asarray(lateral_modal, dtype=float)
                n_l = self.families["y"].n
                if self.families["z"].n != n_l:
                    raise ConfigError(
                        f"n_modes = {self.n_modes}: keeps {n_l} y and {self.families['z'].n} z modes; a random "
                        f"lateral damping shared by y and z (Sec. 4.2) needs whole y/z pairs (use an even split)")
                if lm.shape != (B, n_l, n_l):
                    raise ConfigError(f"lateral_modal_damping: shape {lm.shape}, expected {(B, n_l, n_l)}")
                ops["y"] = ops["z"] = _Op("dense_batch", lm)  # one object: y and z share A^-1
            else:
                for f in ("y", "z"):
                    uniq = {nm: self.lateral_modal_damping(nm, f) for nm in set(names)}
                    if len(uniq) == 1:
                        ops[f] = _Op("diag", next(iter(uniq.values())))
                    else:
                        ops[f] = _Op("diag", np.stack([uniq[nm] for nm in names]))
        else:
            ds = self.string
            banded = form == "auto"
            Mt, Kt = (ds.family_matrix(A, "torsion") for A in (ds.M, ds.K))
            Ct = torsional_damping_matrix(Mt, Kt, p)
            ops["torsion"] = _Op("sparse", Ct.tocsr()) if banded else _Op("dense", Ct.toarray())
            for f in ("y", "z"):
                fm = self.modal.families[f]
                if banded and set(names) == {"rayleigh"}:
                    Mf, Kf = (ds.family_matrix(A, f) for A in (ds.M, ds.K))
                    ops[f] = _Op("sparse", rayleigh_damping_matrix(Mf, Kf, damping_model(p, "rayleigh", self.omega_1)).tocsr())
                    continue
                Mf = ds.block(ds.M, f)
                mats = {nm: lateral_damping_matrix(Mf, fm.shapes, fm.omega, damping_model(p, nm, self.omega_1))
                        for nm in set(names)}
                if len(mats) == 1:
                    ops[f] = _Op("dense", next(iter(mats.values())))
                else:
                    ops[f] = _Op("dense_batch", np.stack([mats[nm] for nm in names]))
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
    def _unbalance(self, q_all, qd_all, qdd_all, theta, out):
        """Unbalance forces of the eccentric BHA elements (Eqs. 3.40-3.41, 3.44; docs/model_notes.md row 3).

        From the kinetic energy with the mass centre at ``(v, w) + e (cos psi, sin psi)``,
        ``psi = phi_abs + alpha_0``: per unit length
        ``f_v = rho A e (phi_t^2 cos psi + phi_tt sin psi)``,
        ``f_w = rho A e (phi_t^2 sin psi - phi_tt cos psi)``,
        ``f_phi = -rho A e (w_tt cos psi - v_tt sin psi)``.
        """
        if self.ecc_elements.size == 0:
            return
        S = self._S
        qT, qdT, qddT = q_all.T, qd_all.T, qdd_all.T  # (n_all, B): sparse @ dense on the DOF axis
        psi = S["phi"] @ qT + (theta[None, :] + self._gauss_phase[:, None])
        phid = S["phi"] @ qdT
        phidd = S["phi"] @ qddT
        vdd = S["v"] @ qddT
        wdd = S["w"] @ qddT
        fv, fw, fp = self._unbalance_at_gauss_points(psi, phid, phidd, vdd, wdd)
        out += (S["vT"] @ fv + S["wT"] @ fw + S["phiT"] @ fp).T

    def _unbalance_at_gauss_points(self, psi, phid, phidd, vdd, wdd):
        """The unbalance force densities times the quadrature weights at the Gauss points of the eccentric
        elements, ``(f_v, f_w, f_phi)``, each (n_gauss, B) like the inputs (one formula for every kernel)."""
        c, s = np.cos(psi), np.sin(psi)
        scale = self._gauss_scale[:, None]
        centrifugal = phid * phid
        centrifugal *= scale  # rho A e phi_t^2 (times the weights)
        tangential = phidd * scale  # rho A e phi_tt
        fv = centrifugal * c
        fv += tangential * s
        fw = centrifugal * s
        fw -= tangential * c
        fp = vdd * s
        fp -= wdd * c
        fp *= scale
        return fv, fw, fp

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
        self._unbalance(q_all, qd_abs, qdd_all, theta, f)
        if include_bit:
            br = p.bit_rock
            f[:, DOF_PER_NODE * self.bit_node + PHI] -= bit_torque(self.wob, phid_abs[:, -1], br["a0"], br["a1"],
                                                                    br["a2"], br["a3"])
        if self._geometric is not None:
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
        return self._geometric.total(qa, qd_abs, qdd_all)

    def unbalance_load(self) -> dict[str, np.ndarray]:
        """Complex amplitude of the linear unbalance load per unit ``Omega^2`` on every DOF.

        ``{"y": f_v, "z": f_w}``, each of length ``n_all``: the Gauss quadrature of
        ``rho A e exp(j alpha_0)`` against ``N_v`` (y plane) and of ``-j`` times it against ``N_w``
        (z plane), the load of a string turning rigidly at constant speed ``Omega`` (the real part
        of ``Omega^2 f exp(j Omega t)``). Zero for a model without eccentric elements.
        """
        if self.ecc_elements.size == 0:
            return {"y": np.zeros(self.n_all, complex), "z": np.zeros(self.n_all, complex)}
        amp = self._gauss_scale * np.exp(1j * self._gauss_phase)
        return {"y": self._S["vT"] @ amp, "z": self._S["wT"] @ (-1j * amp)}

    def steady_unbalance_orbit(self, rpm, damping: str = "rayleigh"):
        """Linear steady orbit of the unbalance at constant rotation, without wall contact or bit torque.

        Mode by mode, ``eta_i = Omega^2 phi_i^T f / (omega_i^2 - Omega^2 + j Omega c_i)`` with ``f`` the
        unbalance load per unit Omega^2 (``rho A e exp(j alpha_0)`` in the y plane, ``-j`` times it in
        the z plane) and ``c_i = 2 xi_i omega_i`` of the damping model; the kept modes of a reduced
        model, every mode of a full one.  Returns the complex amplitudes ``(V, W)`` of v and w at every
        node, shape (B, n_nodes) each; the orbit of a node is ``Re((V, W) exp(j Omega t))``.
        """
        Omega = rpm_to_rad_s(np.atleast_1d(rpm))
        loads = self.unbalance_load()
        n_nodes = self.string.mesh.n_nodes
        out = {}
        for f, comp in (("y", V), ("z", W)):
            fam = self.families[f]
            P = fam.P if fam.P is not None else self.modal.families[f].shapes
            om = fam.omega
            c = damping_model(self.params, damping, self.omega_1).modal_damping(om, f"the {f} family")
            modal_f = P.T @ loads[f][self.family_all[f]]
            eta = Omega[:, None] ** 2 * modal_f / (om**2 - Omega[:, None] ** 2 + 1j * Omega[:, None] * c)
            phys = eta @ P.T  # (B, n_family_dof)
            nodal = np.zeros((Omega.size, n_nodes), complex)
            rows = np.flatnonzero(self.family_all[f] % DOF_PER_NODE == comp)
            nodal[:, self.family_all[f][rows] // DOF_PER_NODE] = phys[:, rows]
            out[f] = nodal
        return out["y"], out["z"]

    def steady_unbalance_radius(self, rpm, damping: str = "rayleigh"):
        """Largest radial excursion of each node on the linear steady orbit, (B, n_nodes) in m.

        The orbit ``Re((V, W) e^{j Omega t})`` is an ellipse whose semi-major axis is
        ``sqrt((|V|^2 + |W|^2 + |V^2 + W^2|) / 2)``.
        """
        Vn, Wn = self.steady_unbalance_orbit(rpm, damping)
        return np.sqrt(0.5 * (np.abs(Vn) ** 2 + np.abs(Wn) ** 2 + np.abs(Vn**2 + Wn**2)))

    def regime(self, result: "SimulationResult"):
        """The regime indicators of a batch this model simulated (:func:`drillstring.regimes.identify` with
        the model's severity threshold and the outer radius at the observation node)."""
        from .regimes import identify

        return identify(result, self.params.analysis["severity_threshold"], self.R_o[self.obs_node])

    def lateral_perturbation(self, directions, amplitude: float) -> dict:
        """Initial lateral displacements along the first lateral mode, one member per direction.

        The mode's largest nodal translation is ``amplitude`` (m); member ``k`` displaces it in the
        direction ``directions[k]`` (rad) of the cross-section plane (``cos`` into y, ``sin`` into z).
        Returns the ``initial_displacement`` of :func:`simulate` for a reduced model: generalised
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
        Ct1 = np.asarray(p.damping["torsional_b1"] * (Mt @ np.ones(tors.size)) + p.damping["torsional_b2"] * (Kt @ np.ones(tors.size))).ravel()
        # free torsional DOF are nodes 1..N in order
        return -np.outer(Omega, Ct1[1:])


KERNELS = ("auto", "restricted", "general", "reference")
RECORDED_SIGNALS = 4  # bit speed, v and w at the observation node, r / r_c (float64 each, per sample and run)
MAX_RECORDED_BYTES = 4 * 2**30  # the recorded signals of one call (the bound every rule keeps); maps: 20 MB
MAX_STEPS = 10**8  # steps of one run: 1e8 steps of the full model take days (dt = 2.5e-4 s: 25,000 s simulated)
DAMPING_FORMS = ("auto", "spectral")
BANDED_MAX_HALF_BANDWIDTH = 16  # a family's M, K couple the DOF of neighbouring nodes only (half-bandwidth 3 or 1)


def simulate(model: TimeDomainModel, rpm, damping="rayleigh", *args, blas_threads: int | None = 1,
             kernel: str = "auto", **kwargs) -> SimulationResult:
    """Integrate a batch of drilling conditions with central differences (see :func:`_simulate`).

    ``blas_threads`` caps the BLAS threads during the run (default 1): the step's
    matrix products are small, and threads only contend with the other jobs of a
    workflow (measured: a (32 x 800) x (800 x 243) product takes 0.3 ms on one
    thread and 8-30 ms on two busy cores).  ``None`` leaves BLAS alone.

    ``kernel`` picks the implementation: ``'auto'`` (default) is :class:`CentralDifference` with the
    restricted projections for a reduced model without geometric terms (``'restricted'``) and the
    full state vectors otherwise (``'general'``); ``'reference'`` is the kernel before issue 11
    (:func:`_simulate_reference`), kept for comparison.
    """
    if kernel not in KERNELS:
        raise ConfigError(f"kernel = {kernel!r}: allowed are {list(KERNELS)}")
    if kernel == "reference":
        def run():
            return _simulate_reference(model, rpm, damping, *args, **kwargs)
    else:
        def run():
            return _simulate(model, rpm, damping, *args, kernel=kernel, **kwargs)
    if blas_threads is None:
        return run()
    from threadpoolctl import threadpool_limits

    with threadpool_limits(limits=blas_threads, user_api="blas"):
        return run()


@dataclass
class _RunSettings:
    """Checked run parameters shared by the kernels."""

    rpm: np.ndarray
    Omega: np.ndarray
    B: int
    dt: float
    n_steps: int
    every: int
    steady_start_step: int
    initial_state: str
    duration: float


def _run_settings(model: TimeDomainModel, rpm, duration, dt, output_dt, steady_fraction, initial_state) -> _RunSettings:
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
    n_out = n_steps // every + 1
    recorded = RECORDED_SIGNALS * 8 * B * n_out
    if recorded > MAX_RECORDED_BYTES:
        raise ConfigError(
            f"duration = {duration:g} s: {B} run(s) recording every {every * dt:g} s (output_dt) would keep "
            f"{n_out:,} samples of {RECORDED_SIGNALS} signals, {recorded / 2**30:.3g} GiB; at most "
            f"{MAX_RECORDED_BYTES / 2**30:g} GiB are allowed: shorten the run, record less often or run fewer at once")
    steady_start_step = int(np.floor((1.0 - steady_fraction) * n_steps))
    return _RunSettings(rpm, Omega, B, float(dt), n_steps, every, steady_start_step, initial_state, float(duration))


# ------------------------------------------------------------------ the integrator (issues 11 and 13)
class _FullVectorForces:
    """Nonlinear forces from the full physical state (every DOF): any model, geometric terms included.

    The state is projected onto all ``n_all`` DOF each step and :meth:`TimeDomainModel.nonlinear_forces`
    evaluated there, as the reference kernel does.
    """

    def __init__(self, model: TimeDomainModel, Omega, dt: float):
        self.model, self.Omega, self.dt = model, Omega, dt
        self.nodes = np.arange(model.string.mesh.n_nodes)

    def _physical(self, xs):
        m = self.model
        q = np.zeros((self.Omega.size, m.n_all))
        for f, fam in m.families.items():
            q[:, m.family_all[f]] = fam.to_physical(xs[f])
        return q

    def start(self, x, x_prev):
        self.q, self.q_prev = self._physical(x), self._physical(x_prev)
        self.a_prev = np.zeros_like(self.q)

    def evaluate(self, n: int, x, x_prev, theta):
        m, q = self.model, self.q
        F = m.nonlinear_forces(q, (q - self.q_prev) / self.dt, self.a_prev, theta, self.Omega)
        G = {f: fam.to_generalised(F[:, m.family_all[f]]) for f, fam in m.families.items()}
        r = np.hypot(q[:, V::DOF_PER_NODE], q[:, W::DOF_PER_NODE])
        obs = m.obs_node
        self.ratio = np.max(r / m.r_c, axis=1)
        self.r_obs = r[:, obs] / m.r_c[obs]
        self.touch_nodes, self.touch = self.nodes, r > m.r_c
        self.v_obs = q[:, DOF_PER_NODE * obs + V]
        self.w_obs = q[:, DOF_PER_NODE * obs + W]
        return G

    def advance(self, x_new):
        q_new = self._physical(x_new)
        self.a_prev = (q_new - 2 * self.q + self.q_prev) / self.dt**2
        self.q_prev, self.q = self.q, q_new

    def freeze(self, mask):
        for a in (self.q, self.q_prev, self.a_prev):
            a[mask] = 0.0


class _RestrictedForces:
    """Nonlinear forces of a reduced model without geometric terms from the rows of the modes they need.

    * wall contact: ``v`` and ``w`` at the nodes (the family's v (w) rows of ``P``, not the slopes);
      the forces only at the nodes where some member touches (``r > r_c``); none touching, no contact
      work at all;
    * unbalance: the slope rows (``theta_z`` of y, ``theta_y`` of z) of the eccentric elements' nodes
      besides their v (w) rows, the previous step's acceleration from the last three projections of
      those rows (kept as three buffers, so no increments are stored); the torsion angle at the nodes
      (the torsion family is small).

    One GEMM forward, ``U_f = P_f[rows] @ x_f^T`` (rows: v (w) at every node, then the slopes of the
    eccentric nodes), one back, ``G_f = F_f^T @ P_f[rows]`` over the rows that carry a force (the
    eccentric nodes' rows; a second product for touching nodes above them).  Where the rows of z are
    those of y up to sign (``stacked``, the mode shapes of a round string) y and z share the two
    products with 2B rows, z carried with the signs of y's rows.  A full model (``P`` the identity)
    gathers the rows and scatters the forces instead (``gather``).  The elementwise work of a
    step is compiled (:mod:`drillstring._kernels`): one pass over the nodes (radial ratio, who may
    touch), one over the Gauss points of the eccentric elements (unbalance), one over the touching
    nodes (contact).  The formulas are those of :meth:`TimeDomainModel._unbalance_at_gauss_points` and
    :func:`drillstring.forces.wall_contact`, with the shape-function rows ``_Nv, _Nw, _Nphi`` of the
    model.  Nodal arrays are (rows, B).
    """

    THRESHOLD = 1.0 - 1e-9  # gather nodes with (r / r_c)^2 above this: a superset of r > r_c
    STACK = True  # y and z in one product each way where their rows allow it (False: one product per family)

    def __init__(self, model: TimeDomainModel, Omega, dt: float):
        self.model, self.Omega, self.dt = model, np.ascontiguousarray(Omega, dtype=float), dt
        p = model.params
        fams, fa = model.families, model.family_all
        B = Omega.size
        self.mass_centre = p.contact_lever_arm == "mass_centre"
        self.contact_args = (float(p.contact_stiffness), float(p.friction_coefficient),
                             float(p.friction_regularisation))
        inv = {}
        for f in fams:
            inv[f] = np.full(model.n_all, -1)
            inv[f][fa[f]] = np.arange(fa[f].size)
        yv = np.flatnonzero(fa["y"] % DOF_PER_NODE == V)
        zw = np.flatnonzero(fa["z"] % DOF_PER_NODE == W)
        nodes = fa["y"][yv] // DOF_PER_NODE
        if not np.array_equal(nodes, fa["z"][zw] // DOF_PER_NODE):
            raise AssertionError("the restricted kernel needs v and w free at the same nodes")
        self.nodes = nodes
        nl = self.n_lat = nodes.size
        self.rc, self.Ro = (np.ascontiguousarray(a, dtype=float) for a in (model.r_c[nodes], model.R_o[nodes]))
        self.inv_rc2 = 1.0 / self.rc**2
        self.node_e = np.ascontiguousarray(model.node_e[nodes], dtype=float)
        self.node_phase = np.ascontiguousarray(model.node_phase[nodes], dtype=float)
        pos = np.flatnonzero(nodes == model.obs_node)
        self.obs = int(pos[0]) if pos.size else None
        # a full model (every DOF its own coordinate): the rows are gathered and the forces scattered
        # instead of multiplied by rows of the identity
        self.gather = model.kind == "full"
        P = None if self.gather else {f: fams[f].P for f in fams}
        n_nodes = self.n_nodes = model.string.mesh.n_nodes
        tpos = inv["torsion"][DOF_PER_NODE * np.arange(n_nodes) + PHI]
        if self.gather:
            self.t_nodes, self.t_cols = np.flatnonzero(tpos >= 0), tpos[tpos >= 0]  # phi at the free nodes
        else:
            self.Pphi = np.zeros((n_nodes, fams["torsion"].n))  # phi at every node (zero rows: constrained)
            self.Pphi[tpos >= 0] = P["torsion"][tpos[tpos >= 0]]
        rows = {"y": yv, "z": zw}
        self.ecc = model.ecc_elements.size > 0
        self.lo = nl  # first row that carries an unbalance force
        if self.ecc:
            ecc = model.ecc_elements
            Nphi = model._Nphi
            used = np.flatnonzero(np.any(Nphi != 0, axis=(0, 1)))
            if not np.array_equal(used, [PHI, DOF_PER_NODE + PHI]):
                raise AssertionError("the restricted kernel needs the torsion angle interpolated from the two nodes")
            self.na, self.nb = (np.ascontiguousarray(Nphi[:, :, c]) for c in used)
            if np.abs(self.na + self.nb - 1.0).max() > 1e-12:  # psi_g = psi_a + N_b (phi_b - phi_a)
                raise AssertionError("the restricted kernel needs a linear torsion interpolation")
            self.el_a, self.el_b = ecc, ecc + 1  # rows of the nodal torsion angle
            self.cont = np.concatenate([[False], ecc[1:] == ecc[:-1] + 1])
            n_el, n_g = Nphi.shape[:2]
            self.scale = np.ascontiguousarray(model._gauss_scale.reshape(n_el, n_g))
            self.cph, self.sph = np.cos(model._ecc_phase), np.sin(model._ecc_phase)
            self.lat_idx, self.lat_coef = {}, {}
            for f, N in (("y", model._Nv), ("z", model._Nw)):
                used = np.flatnonzero(np.any(N != 0, axis=(0, 1)))  # local DOF of the element's v (w) field
                frow = inv[f][model._ecc_dofs[:, used]]  # family rows (-1: constrained or not of this family)
                extra = np.setdiff1d(np.unique(frow[frow >= 0]), rows[f])
                rows[f] = np.concatenate([rows[f], extra])
                col_of = np.full(fa[f].size, -1)
                col_of[rows[f]] = np.arange(rows[f].size)
                idx = np.where(frow >= 0, col_of[np.maximum(frow, 0)], rows[f].size)  # constrained: the zero row
                self.lat_idx[f] = np.ascontiguousarray(idx)
                self.lat_coef[f] = np.ascontiguousarray(N[:, :, used])
                self.lo = min(self.lo, int(idx[idx < rows[f].size].min()))
        if rows["y"].size != rows["z"].size:
            raise AssertionError("the restricted kernel needs the same rows in y and z")
        nr = self.n_rows = rows["y"].size
        self.rows = rows
        if self.gather:
            self.stacked = False
            self._init_state(B, nr, n_nodes, stacked=False)
            # the complete model's geometric forces need every DOF: the full state of the last three steps
            self.geometric = model._geometric
            if self.geometric is not None:
                self.Q, self.Q1, self.Q2 = (np.zeros((B, model.n_all)) for _ in range(3))
            return
        self.geometric = None
        self.PF = {f: np.ascontiguousarray(P[f][rows[f]]) for f in ("y", "z")}
        # y and z in one GEMM each way where their rows differ by sign only (v = w at the nodes, the slopes
        # theta_z = v' and theta_y = -w' opposite): z is then carried as S P_y x_z with S = diag(+-1), and the
        # coefficients of its shape-function rows take the same signs, so every product is the same up to
        # exact sign flips.  One (2B, n) x (n, rows) product is faster than two of B rows (issue 11)
        sign = np.where(np.all(self.PF["z"] == self.PF["y"], axis=1), 1.0, -1.0)
        self.stacked = self.STACK and bool(np.array_equal(self.PF["z"], sign[:, None] * self.PF["y"]))
        if self.stacked and self.ecc:
            self.lat_coef["z"] = np.ascontiguousarray(self.lat_coef["z"] * np.append(sign, 1.0)[self.lat_idx["z"]][:, None, :])
        fwd = ("y",) if self.stacked else ("y", "z")
        self.PFT = {f: np.ascontiguousarray(self.PF[f].T) for f in fwd}
        self.PB = {f: np.ascontiguousarray(self.PF[f][self.lo:]) for f in fwd}  # the rows that carry a force
        self._init_state(B, nr, n_nodes, self.stacked)

    def _init_state(self, B: int, nr: int, n_nodes: int, stacked: bool):
        fams = self.model.families
        n_b = 2 * B if stacked else B
        self.UB = np.zeros((n_b, nr))
        # the stacked operands of the two products (the separate path multiplies the families' own arrays)
        self.XB, self.FB = (np.zeros((n_b, fams["y"].n)), np.zeros((n_b, nr - self.lo))) if stacked else (None, None)
        # state of the projections: (rows + 1, B), the last row a zero row for constrained DOF
        z = lambda n: np.zeros((n + 1, B))  # noqa: E731
        self.U, self.U1, self.U2, self.A = ({f: z(nr) for f in ("y", "z")} for _ in range(4))
        self.Ph, self.Ph1, self.dPh, self.dPh1 = (z(n_nodes) for _ in range(4))
        self.F = {"y": z(nr), "z": z(nr), "torsion": z(n_nodes)}
        self.GB = np.zeros((n_b, fams["y"].n))
        lat = (self.GB[:B], self.GB[B:]) if stacked else (self.GB, np.zeros((B, fams["z"].n)))
        self.G = {"y": lat[0], "z": lat[1], "torsion": np.zeros((B, fams["torsion"].n))}
        self.m2 = np.zeros(B)
        self.near = np.zeros(self.n_lat, bool)
        n_g = self.model._Nphi.shape[1] if self.ecc else 1
        self.scratch = (*(np.zeros(B) for _ in range(3)), np.zeros(B, bool), np.zeros((4, B)), *(np.zeros((n_g, B)) for _ in range(3)))

    def _project(self, x, U, Ph):
        # (B, rows) = x @ P^T is the faster GEMM shape (measured: 0.38 ms against 0.66 ms for P @ x^T at
        # B = 63); the transposed copies to (rows, B) cost a tenth of that
        nr, XB, UB = self.n_rows, self.XB, self.UB
        if self.gather:
            for f in ("y", "z"):
                U[f][:nr] = x[f][:, self.rows[f]].T
            Ph[self.t_nodes] = x["torsion"][:, self.t_cols].T
            return
        if self.stacked:
            B = x["y"].shape[0]
            XB[:B], XB[B:] = x["y"], x["z"]
            np.matmul(XB, self.PFT["y"], out=UB)
            U["y"][:nr], U["z"][:nr] = UB[:B].T, UB[B:].T
        else:
            for f in ("y", "z"):
                np.matmul(x[f], self.PFT[f], out=UB)
                U[f][:nr] = UB.T
        np.matmul(self.Pphi, x["torsion"].T, out=Ph[:self.n_nodes])

    def start(self, x, x_prev):
        self._project(x_prev, self.U1, self.Ph1)
        if self.geometric is not None:
            self._fill(x_prev, self.Q1)
        self.first = True

    def _fill(self, x, Q):
        for f, cols in self.model.family_all.items():
            Q[:, cols] = x[f]

    def _add_geometric(self, x, theta, G):
        """f_K + f_G + f_M (complete model) from the full state: absolute angle and speed, the backward
        velocity and the previous step's acceleration, as :class:`_FullVectorForces` gives them."""
        m, dt, Q, Q1 = self.model, self.dt, self.Q, self.Q1
        self._fill(x, Q)
        qdd = np.zeros_like(Q) if self.first else (Q - 2.0 * Q1 + self.Q2) / dt**2
        F = m.geometric_forces(Q, (Q - Q1) / dt, qdd, theta, self.Omega)
        for f, cols in m.family_all.items():
            G[f] += F[:, cols]

    def evaluate(self, n: int, x, x_prev, theta):
        from . import _kernels as K

        dt, Omega, nl, nr = self.dt, self.Omega, self.n_lat, self.n_rows
        U, U1, Ph, Ph1, F = self.U, self.U1, self.Ph, self.Ph1, self.F
        self._project(x, U, Ph)
        any_near = K.scan_nodes(U["y"], U["z"], nl, self.inv_rc2, self.THRESHOLD, self.m2, self.near)
        self.ratio = np.sqrt(self.m2)
        if self.obs is not None:
            o = self.obs
            self.v_obs, self.w_obs = U["y"][o].copy(), U["z"][o].copy()
            self.r_obs = np.sqrt((self.v_obs * self.v_obs + self.w_obs * self.w_obs) * self.inv_rc2[o])
        else:
            self.r_obs = self.v_obs = self.w_obs = np.zeros(Omega.size)
        theta = np.ascontiguousarray(theta, dtype=float)
        lo = self.lo
        if self.ecc:
            U2 = self.U2
            K.unbalance(self.first, dt, theta, Omega, lo, U["y"], U1["y"], U2["y"], self.A["y"],
                        U["z"], U1["z"], U2["z"], self.A["z"],
                        Ph, Ph1, self.dPh1, self.dPh, self.el_a, self.el_b, self.cont, self.na, self.nb,
                        self.lat_idx["y"], self.lat_coef["y"], self.lat_idx["z"], self.lat_coef["z"],
                        self.scale, self.cph, self.sph, F["y"], F["z"], F["torsion"], *self.scratch)
        else:
            for a in F.values():
                a.fill(0.0)
        # wall contact at the nodes where some member may touch
        self.touch_nodes = self.touch = None
        if any_near:
            cols = np.flatnonzero(self.near)
            touch = np.empty((Omega.size, cols.size), bool)
            low = cols[cols < lo]  # touching nodes above the eccentric rows
            for f in ("y", "z"):
                F[f][low] = 0.0
            K.contact(cols, self.nodes[cols], U["y"], U1["y"], U["z"], U1["z"], Ph, Ph1, dt, theta, Omega, self.rc, self.Ro,
                      self.node_e, self.node_phase, self.mass_centre, *self.contact_args,
                      F["y"], F["z"], F["torsion"], touch)
            self.touch_nodes, self.touch = self.nodes[cols], touch
        G = self.G
        if self.gather:  # scatter: every force row is its own coordinate
            for f in ("y", "z"):
                G[f].fill(0.0)
                G[f][:, self.rows[f][lo:nr]] = F[f][lo:nr].T
                if any_near and low.size:
                    G[f][:, self.rows[f][low]] += F[f][low].T
            G["torsion"][:, self.t_cols] = F["torsion"][self.t_nodes].T
            if self.geometric is not None:
                self._add_geometric(x, theta, G)
            return G
        # the GEMM over the eccentric rows has a fixed shape and the rows above it are added by a second
        # one (exact zeros for a member that does not touch): no member's numbers depend on another's
        if lo == nr:
            for f in ("y", "z"):
                G[f].fill(0.0)
        elif self.stacked:
            B, FB, GB = Omega.size, self.FB, self.GB
            FB[:B], FB[B:] = F["y"][lo:nr].T, F["z"][lo:nr].T
            np.matmul(FB, self.PB["y"], out=GB)
        else:
            for f in ("y", "z"):
                np.matmul(F[f][lo:nr].T, self.PB[f], out=G[f])
        if any_near and low.size:
            for f in ("y", "z"):
                G[f] += F[f][low].T @ self.PF[f][low]
        np.matmul(F["torsion"][:self.n_nodes].T, self.Pphi, out=G["torsion"])
        return G

    def advance(self, x_new):
        self.U2, self.U1, self.U = self.U1, self.U, self.U2
        self.Ph1, self.Ph = self.Ph, self.Ph1
        self.dPh1, self.dPh = self.dPh, self.dPh1
        if self.geometric is not None:
            self.Q2, self.Q1, self.Q = self.Q1, self.Q, self.Q2
        self.first = False

    def freeze(self, mask):
        """Diverged members restart from zero: zero previous projections and increments (zero velocity and
        acceleration at the next step, as the reference's zeroed q, q_prev and a_prev)."""
        for a in (*self.U1.values(), *self.U2.values(), self.Ph1, self.dPh1):
            a[:, mask] = 0.0
        if self.geometric is not None:
            self.Q1[mask] = 0.0
            self.Q2[mask] = 0.0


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
    """Central-difference integration of one batch: ``setup`` / ``step`` / ``record`` (issue 13).

    The integrator holds its own operators (:class:`_StepOperators`), state and indicators and never
    mutates the model.  The scheme is the module's (see its docstring): centred damping with one
    product with ``A^-1 = (M + dt/2 C)^-1`` per family and step, the bit torque implicit at the
    centred bit speed.  Where y and z share one per-member ``A^-1`` (random modal damping, Monte
    Carlo) both families are advanced in one batched product, so each member's matrix is read
    once per step.

    ``forces``: ``'restricted'`` (:class:`_RestrictedForces`, a full model or a reduced model without
    geometric terms), ``'general'`` (:class:`_FullVectorForces`, any model) or ``'auto'``.

    A full model whose damping is ``b1 M + b2 K`` in every family (Rayleigh, Eqs. 4.2 and 4.6) factorises
    the banded ``A`` once (LAPACK's banded Cholesky) and steps in one compiled pass per family
    (:func:`drillstring._kernels.update_banded`); the other laws keep a dense ``A^-1``.
    """

    #: per-member dense A^-1 (Monte Carlo) applied from its packed upper triangle (False: a GEMM per member)
    PACKED_AINV = True

    def __init__(self, model: TimeDomainModel, settings: _RunSettings, damping="rayleigh",
                 lateral_modal_damping=None, forces: str = "auto", initial_displacement: dict | None = None,
                 initial_velocity: dict | None = None, damping_form: str = "auto"):
        fast_ok = model._geometric is None or model.kind == "full"  # a full model gathers every DOF it needs
        if forces == "auto":
            forces = "restricted" if fast_ok else "general"
        if forces == "restricted" and not fast_ok:
            raise ConfigError("kernel = 'restricted' needs a full model or a reduced model without geometric terms")
        if forces not in ("restricted", "general"):
            raise ConfigError(f"forces = {forces!r}: allowed are 'auto', 'restricted' and 'general'")
        self.model, self.cfg, self.forces_kind = model, settings, forces
        self.names, self.Cops = model._damping_ops(damping, settings.B, lateral_modal_damping, damping_form)
        self.initial_displacement, self.initial_velocity = initial_displacement, initial_velocity

    # ------------------------------------------------------------------ setup
    def setup(self):
        """Operators, the rank-one data of the implicit bit torque, the initial state and the forces."""
        model, cfg = self.model, self.cfg
        B, dt, Omega = cfg.B, cfg.dt, cfg.Omega
        fams, Cops = model.families, self.Cops
        if model.kind == "reduced":
            ops = {f: _StepOperators(_Op("identity", None), _Op("diag", fam.omega**2)) for f, fam in fams.items()}
        else:
            ds = model.string
            ops = {f: _StepOperators(_Op("sparse", ds.M[fam.dof][:, fam.dof]), _Op("sparse", ds.K[fam.dof][:, fam.dof]),
                                     M_dense=ds.block(ds.M, f))
                   for f, fam in fams.items()}
        shared = {}
        for f, fam in fams.items():
            C = Cops[f]
            if model.kind == "reduced" and id(C) in shared:  # same C (and M = I) as another family
                ops[f].Ainv = shared[id(C)]
            elif model.kind == "reduced" and C.kind == "diag":
                ops[f].Ainv = _Op("diag", 1.0 / (1.0 + 0.5 * dt * C.data))
            elif C.kind == "sparse":  # full model, b1 M + b2 K: A is banded, factorised once
                band = lower_band(ops[f].M.data + 0.5 * dt * C.data)
                if band.shape[0] - 1 > BANDED_MAX_HALF_BANDWIDTH:
                    raise AssertionError(f"{f}: half-bandwidth {band.shape[0] - 1} of M + dt/2 C; the families are "
                                         f"banded by node")
                ops[f].Ainv = _Op("banded_solve", scipy.linalg.cholesky_banded(band, lower=True))
                ops[f].bands = (lower_band(ops[f].K.data), lower_band(ops[f].M.data))
            else:
                Mmat = np.eye(fam.n) if model.kind == "reduced" else ops[f].M_dense
                if C.kind == "dense_batch":
                    ops[f].Ainv = _Op("dense_batch", np.linalg.inv(Mmat[None] + 0.5 * dt * C.data))
                else:
                    Cm = np.diag(C.data) if C.kind == "diag" else C.data
                    ops[f].Ainv = _Op("dense", np.linalg.inv(Mmat + 0.5 * dt * Cm))
            shared[id(C)] = ops[f].Ainv
        self.ops = ops
        # y and z advanced in one product with a shared per-member A^-1 (each matrix read once a step)
        self.stack_lateral = ops["y"].Ainv is ops["z"].Ainv and ops["y"].Ainv.kind == "dense_batch"

        tors = fams["torsion"]
        self.e_bit = tors.P[model.bit_row].copy() if tors.P is not None else np.eye(tors.n)[model.bit_row]
        self.g_bit = ops["torsion"].Ainv(np.broadcast_to(self.e_bit, (B, tors.n)).copy())
        self.gamma = self.g_bit @ self.e_bit
        self.f_top = tors.to_generalised(model.topdrive_force(Omega))

        # initial state (as the reference kernel): x_{-1} = x_0 - dt xd_0 + dt^2/2 a_0
        x = {f: np.zeros((B, fam.n)) for f, fam in fams.items()}
        xd0 = {f: np.zeros((B, fam.n)) for f, fam in fams.items()}
        if cfg.initial_state == "rest":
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
        self.x, self.x_prev, self.x_new = x, x_prev, None
        self.forces = (_RestrictedForces if self.forces_kind == "restricted" else _FullVectorForces)(model, Omega, dt)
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
            if self.PACKED_AINV:
                iu = np.triu_indices(fams["y"].n)
                plan["Ap"] = np.ascontiguousarray(0.5 * (Ainv + Ainv.transpose(0, 2, 1))[:, iu[0], iu[1]])
            else:
                plan["AinvT"] = Ainv.transpose(0, 2, 1)
            plan["R"], plan["D"] = (np.empty((B, 2, fams["y"].n)) for _ in range(2))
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
        """Forces at ``t_n``, then ``x_{n+1}``; returns the centred bit speed at ``t_n`` (B,)."""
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
        if self.stack_lateral:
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
        """Members whose physical state is non-finite or beyond 1 km (every DOF, as the reference)."""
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
              output_dt: float = 0.01, steady_fraction: float | None = None, lateral_modal_damping=None,
              on_divergence: str = "raise", progress=None, check_every: int = 100,
              initial_state: str | None = None, initial_displacement: dict | None = None,
              initial_velocity: dict | None = None, kernel: str = "auto", damping_form: str = "auto") -> SimulationResult:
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
    output_dt : float
        Interval of the recorded signals (s); rounded to a multiple of ``dt``.
    steady_fraction : float, optional
        Last fraction of the run used for the indices (default 0.2).
    lateral_modal_damping : array (B, m, m), optional
        Full modal damping matrices of the kept lateral modes (reduced model), the
        same for y and z (Sec. 4.2); overrides ``damping``.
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
        :meth:`TimeDomainModel._damping_ops`.
    """
    t_wall = time.perf_counter()
    cfg = _run_settings(model, rpm, duration, dt, output_dt, steady_fraction, initial_state)
    rpm, B, dt, n_steps = cfg.rpm, cfg.B, cfg.dt, cfg.n_steps
    integ = CentralDifference(model, cfg, damping, lateral_modal_damping, forces=kernel,
                              initial_displacement=initial_displacement, initial_velocity=initial_velocity,
                              damping_form=damping_form).setup()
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
        metadata={"kernel": integ.forces_kind},
    )

def _simulate_reference(model: TimeDomainModel, rpm, damping="rayleigh", duration: float = 100.0, dt: float | None = None,
                        output_dt: float = 0.01, steady_fraction: float | None = None, lateral_modal_damping=None,
                        on_divergence: str = "raise", progress=None, check_every: int = 100,
                        initial_state: str | None = None, initial_displacement: dict | None = None,
                        initial_velocity: dict | None = None) -> SimulationResult:
    """The kernel as it was before issue 11, kept as the reference of the fast kernel (``kernel='reference'``).

    Every step builds the full physical state vectors (all ``n_all`` DOF) and evaluates the
    forces of :meth:`TimeDomainModel.nonlinear_forces` on them.  Same arguments as :func:`simulate`.
    """
    t_wall = time.perf_counter()
    cfg = _run_settings(model, rpm, duration, dt, output_dt, steady_fraction, initial_state)
    p = model.params
    rpm, B, Omega, dt, initial_state = cfg.rpm, cfg.B, cfg.Omega, cfg.dt, cfg.initial_state
    n_steps, every, steady_start_step = cfg.n_steps, cfg.every, cfg.steady_start_step
    names, Cops = model._damping_ops(damping, B, lateral_modal_damping, "spectral")  # the dense operators it had

    fams = model.families
    if model.kind == "reduced":
        ops = {f: _StepOperators(_Op("identity", None), _Op("diag", fam.omega**2)) for f, fam in fams.items()}
    else:
        ds = model.string
        ops = {f: _StepOperators(_Op("sparse", ds.M[fam.dof][:, fam.dof]), _Op("sparse", ds.K[fam.dof][:, fam.dof]),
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
            ops[f].Ainv = _Op("diag", 1.0 / A)
        else:
            Mmat = np.eye(fam.n) if model.kind == "reduced" else ops[f].M_dense
            if C.kind in ("dense_batch",):
                A = Mmat[None] + 0.5 * dt * C.data
                ops[f].Ainv = _Op("dense_batch", np.linalg.inv(A))
            else:
                Cm = np.diag(C.data) if C.kind == "diag" else C.data
                A = Mmat + 0.5 * dt * Cm
                ops[f].Ainv = _Op("dense", np.linalg.inv(A))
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
    bit_phi_all = DOF_PER_NODE * model.bit_node + PHI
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
