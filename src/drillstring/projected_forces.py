"""The nonlinear forces of one central-difference step, projected onto the generalised coordinates (App. D).

:class:`drillstring.integrator.CentralDifference` takes its forces from one of two evaluators with the
same interface (``start`` / ``evaluate`` / ``advance`` / ``freeze``; after ``evaluate`` the radial ratio,
the observation node's signals and the touching nodes for the indicators):

* :class:`FullVectorForces`: the full physical state (every DOF) and
  :meth:`drillstring.timedomain.TimeDomainModel.nonlinear_forces`: any model, geometric terms included;
* :class:`RestrictedForces`: only the rows of the mode matrices the local forces need (wall contact at
  the nodes, unbalance of the eccentric elements), their elementwise work compiled in
  :mod:`drillstring._kernels` beside it.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np

from .fem import DOF_PER_NODE, PHI, V, W

if TYPE_CHECKING:  # annotations only: nothing of the model is imported at run time
    from .timedomain import TimeDomainModel

__all__ = ["FullVectorForces", "RestrictedForces"]


class FullVectorForces:
    """Nonlinear forces from the full physical state (every DOF): any model, geometric terms included.

    The state is projected onto all ``n_all`` DOF each step and :meth:`TimeDomainModel.nonlinear_forces`
    evaluated there.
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



class RestrictedForces:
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
    nodes (contact).  The formulas are those of :meth:`drillstring.unbalance.EccentricElements.at_gauss_points`
    and :func:`drillstring.forces.wall_contact`, with the shape-function rows ``N_v, N_w, N_phi`` of the
    model's :class:`drillstring.unbalance.EccentricElements`.  Nodal arrays are (rows, B).

    State (per family ``y``, ``z``: (rows + 1, B), the last row a zero row standing for constrained DOF):
    ``disp``, ``disp_prev``, ``disp_prev2`` the projections ``u_n``, ``u_{n-1}``, ``u_{n-2}`` of the rows;
    ``accel`` the previous step's acceleration ``((u_n - u_{n-1}) - (u_{n-1} - u_{n-2})) / dt^2``;
    ``twist``, ``twist_prev`` the torsion angle ``phi_n``, ``phi_{n-1}`` at every node (relative
    coordinates), ``twist_step``, ``twist_step_prev`` its increments ``phi_n - phi_{n-1}`` and the one
    before; ``nodal_force`` the forces ``F_f`` on the rows.  ``P_f`` (``PF``, ``PFT``, ``PB``, ``Pphi``)
    are rows of the family's mode matrix, ``G_f`` the generalised forces.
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
        n_lat = self.n_lat = nodes.size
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
        ecc = model.eccentric
        self.ecc = ecc.size > 0
        self.first_force_row = n_lat  # first row that carries an unbalance force
        if self.ecc:
            Nphi = ecc.N_phi
            used = np.flatnonzero(np.any(Nphi != 0, axis=(0, 1)))
            if not np.array_equal(used, [PHI, DOF_PER_NODE + PHI]):
                raise AssertionError("the restricted kernel needs the torsion angle interpolated from the two nodes")
            # the torsion weights N_a, N_b of the element's two nodes at the Gauss points
            self.N_a, self.N_b = (np.ascontiguousarray(Nphi[:, :, c]) for c in used)
            if np.abs(self.N_a + self.N_b - 1.0).max() > 1e-12:  # psi_g = psi_a + N_b (phi_b - phi_a)
                raise AssertionError("the restricted kernel needs a linear torsion interpolation")
            el = ecc.elements
            self.node_a, self.node_b = el, el + 1  # rows of the nodal torsion angle
            # element k starts where element k - 1 ends (a run of adjacent eccentric elements)
            self.continues_run = np.concatenate([[False], el[1:] == el[:-1] + 1])
            n_el, n_g = Nphi.shape[:2]
            self.gauss_scale = np.ascontiguousarray(ecc.gauss_scale.reshape(n_el, n_g))
            self.cos_phase, self.sin_phase = np.cos(ecc.phase), np.sin(ecc.phase)
            self.lat_idx, self.lat_coef = {}, {}
            for f, N in (("y", ecc.N_v), ("z", ecc.N_w)):
                used = np.flatnonzero(np.any(N != 0, axis=(0, 1)))  # local DOF of the element's v (w) field
                frow = inv[f][ecc.dofs[:, used]]  # family rows (-1: constrained or not of this family)
                extra = np.setdiff1d(np.unique(frow[frow >= 0]), rows[f])
                rows[f] = np.concatenate([rows[f], extra])
                col_of = np.full(fa[f].size, -1)
                col_of[rows[f]] = np.arange(rows[f].size)
                idx = np.where(frow >= 0, col_of[np.maximum(frow, 0)], rows[f].size)  # constrained: the zero row
                self.lat_idx[f] = np.ascontiguousarray(idx)
                self.lat_coef[f] = np.ascontiguousarray(N[:, :, used])
                self.first_force_row = min(self.first_force_row, int(idx[idx < rows[f].size].min()))
        if rows["y"].size != rows["z"].size:
            raise AssertionError("the restricted kernel needs the same rows in y and z")
        n_rows = self.n_rows = rows["y"].size
        self.rows = rows
        if self.gather:
            self.stacked = False
            self._init_state(B, n_rows, n_nodes, stacked=False)
            # the complete model's geometric forces need every DOF: the full state of the last three steps
            self.geometric = model.geometric
            if self.geometric is not None:
                self.q_full, self.q_full_prev, self.q_full_prev2 = (np.zeros((B, model.n_all)) for _ in range(3))
            return
        self.geometric = None
        self.PF = {f: np.ascontiguousarray(P[f][rows[f]]) for f in ("y", "z")}
        # y and z in one GEMM each way where their rows differ by sign only (v = w at the nodes, the slopes
        # theta_z = v' and theta_y = -w' opposite): z is then carried as S P_y x_z with S = diag(+-1), and the
        # coefficients of its shape-function rows take the same signs, so every product is the same up to
        # exact sign flips: one (2B, n) x (n, rows) product instead of two of B rows
        sign = np.where(np.all(self.PF["z"] == self.PF["y"], axis=1), 1.0, -1.0)
        self.stacked = self.STACK and bool(np.array_equal(self.PF["z"], sign[:, None] * self.PF["y"]))
        if self.stacked and self.ecc:
            self.lat_coef["z"] = np.ascontiguousarray(self.lat_coef["z"] * np.append(sign, 1.0)[self.lat_idx["z"]][:, None, :])
        fwd = ("y",) if self.stacked else ("y", "z")
        self.PFT = {f: np.ascontiguousarray(self.PF[f].T) for f in fwd}
        self.PB = {f: np.ascontiguousarray(self.PF[f][self.first_force_row:]) for f in fwd}  # the rows that carry a force
        self._init_state(B, n_rows, n_nodes, self.stacked)

    def _init_state(self, B: int, n_rows: int, n_nodes: int, stacked: bool):
        fams = self.model.families
        n_b = 2 * B if stacked else B
        # GEMM buffers, (B, .) or, stacked, (2B, .): UB the projections x @ P^T, XB the stacked coordinates,
        # FB the stacked forces of the rows that carry one, GB the generalised forces F^T P
        self.UB = np.zeros((n_b, n_rows))
        # the stacked operands of the two products (the separate path multiplies the families' own arrays)
        self.XB, self.FB = (np.zeros((n_b, fams["y"].n)), np.zeros((n_b, n_rows - self.first_force_row))) if stacked else (None, None)
        # state of the projections: (rows + 1, B), the last row a zero row for constrained DOF
        def with_zero_row(n):
            return np.zeros((n + 1, B))

        self.disp, self.disp_prev, self.disp_prev2, self.accel = (
            {f: with_zero_row(n_rows) for f in ("y", "z")} for _ in range(4))
        self.twist, self.twist_prev, self.twist_step, self.twist_step_prev = (with_zero_row(n_nodes) for _ in range(4))
        self.nodal_force = {"y": with_zero_row(n_rows), "z": with_zero_row(n_rows), "torsion": with_zero_row(n_nodes)}
        self.GB = np.zeros((n_b, fams["y"].n))
        lat = (self.GB[:B], self.GB[B:]) if stacked else (self.GB, np.zeros((B, fams["z"].n)))
        self.G = {"y": lat[0], "z": lat[1], "torsion": np.zeros((B, fams["torsion"].n))}
        self.radial_ratio2 = np.zeros(B)  # max over the nodes of (r / r_c)^2
        self.near_wall = np.zeros(self.n_lat, bool)  # some member has (r / r_c)^2 above THRESHOLD there
        n_g = self.model.eccentric.N_phi.shape[1] if self.ecc else 1
        self.scratch = (*(np.zeros(B) for _ in range(3)), np.zeros(B, bool), np.zeros((4, B)), *(np.zeros((n_g, B)) for _ in range(3)))
        # the static operands of the compiled unbalance pass (drillstring._kernels.unbalance), one tuple
        self.element_data = (self.node_a, self.node_b, self.continues_run, self.N_a, self.N_b, self.lat_idx["y"],
                             self.lat_coef["y"], self.lat_idx["z"], self.lat_coef["z"], self.gauss_scale,
                             self.cos_phase, self.sin_phase) if self.ecc else None

    def _project(self, x, U, Ph):
        # (B, rows) = x @ P^T is the faster GEMM shape; the transposed copies to (rows, B) cost little
        n_rows, XB, UB = self.n_rows, self.XB, self.UB
        if self.gather:
            for f in ("y", "z"):
                U[f][:n_rows] = x[f][:, self.rows[f]].T
            Ph[self.t_nodes] = x["torsion"][:, self.t_cols].T
            return
        if self.stacked:
            B = x["y"].shape[0]
            XB[:B], XB[B:] = x["y"], x["z"]
            np.matmul(XB, self.PFT["y"], out=UB)
            U["y"][:n_rows], U["z"][:n_rows] = UB[:B].T, UB[B:].T
        else:
            for f in ("y", "z"):
                np.matmul(x[f], self.PFT[f], out=UB)
                U[f][:n_rows] = UB.T
        np.matmul(self.Pphi, x["torsion"].T, out=Ph[:self.n_nodes])

    def start(self, x, x_prev):
        self._project(x_prev, self.disp_prev, self.twist_prev)
        if self.geometric is not None:
            self._fill(x_prev, self.q_full_prev)
        self.first = True

    def _fill(self, x, Q):
        for f, cols in self.model.family_all.items():
            Q[:, cols] = x[f]

    def _add_geometric(self, x, theta, G):
        """f_K + f_G + f_M (complete model) from the full state: absolute angle and speed, the backward
        velocity and the previous step's acceleration, as :class:`FullVectorForces` gives them."""
        m, dt, Q, Q1 = self.model, self.dt, self.q_full, self.q_full_prev
        self._fill(x, Q)
        qdd = np.zeros_like(Q) if self.first else (Q - 2.0 * Q1 + self.q_full_prev2) / dt**2
        F = m.geometric_forces(Q, (Q - Q1) / dt, qdd, theta, self.Omega)
        for f, cols in m.family_all.items():
            G[f] += F[:, cols]

    def evaluate(self, n: int, x, x_prev, theta):
        from . import _kernels as K

        dt, Omega, n_lat, n_rows = self.dt, self.Omega, self.n_lat, self.n_rows
        U, U1, Ph, Ph1 = self.disp, self.disp_prev, self.twist, self.twist_prev  # u_n, u_{n-1}, phi_n, phi_{n-1}
        F = self.nodal_force
        self._project(x, U, Ph)
        any_near = K.scan_nodes(U["y"], U["z"], n_lat, self.inv_rc2, self.THRESHOLD, self.radial_ratio2, self.near_wall)
        self.ratio = np.sqrt(self.radial_ratio2)
        if self.obs is not None:
            o = self.obs
            self.v_obs, self.w_obs = U["y"][o].copy(), U["z"][o].copy()
            self.r_obs = np.sqrt((self.v_obs * self.v_obs + self.w_obs * self.w_obs) * self.inv_rc2[o])
        else:
            self.r_obs = self.v_obs = self.w_obs = np.zeros(Omega.size)
        theta = np.ascontiguousarray(theta, dtype=float)
        lo = self.first_force_row  # rows lo on carry the unbalance forces
        if self.ecc:
            U2, A = self.disp_prev2, self.accel
            lateral = (U["y"], U1["y"], U2["y"], A["y"], U["z"], U1["z"], U2["z"], A["z"])
            twist = (Ph, Ph1, self.twist_step_prev, self.twist_step)
            K.unbalance(self.first, dt, theta, Omega, lo, lateral, twist, self.element_data,
                        (F["y"], F["z"], F["torsion"]), self.scratch)
        else:
            for a in F.values():
                a.fill(0.0)
        # wall contact at the nodes where some member may touch
        self.touch_nodes = self.touch = None
        if any_near:
            cols = np.flatnonzero(self.near_wall)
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
                G[f][:, self.rows[f][lo:n_rows]] = F[f][lo:n_rows].T
                if any_near and low.size:
                    G[f][:, self.rows[f][low]] += F[f][low].T
            G["torsion"][:, self.t_cols] = F["torsion"][self.t_nodes].T
            if self.geometric is not None:
                self._add_geometric(x, theta, G)
            return G
        # the GEMM over the eccentric rows has a fixed shape and the rows above it are added by a second
        # one (exact zeros for a member that does not touch): no member's numbers depend on another's
        if lo == n_rows:
            for f in ("y", "z"):
                G[f].fill(0.0)
        elif self.stacked:
            B, FB, GB = Omega.size, self.FB, self.GB
            FB[:B], FB[B:] = F["y"][lo:n_rows].T, F["z"][lo:n_rows].T
            np.matmul(FB, self.PB["y"], out=GB)
        else:
            for f in ("y", "z"):
                np.matmul(F[f][lo:n_rows].T, self.PB[f], out=G[f])
        if any_near and low.size:
            for f in ("y", "z"):
                G[f] += F[f][low].T @ self.PF[f][low]
        np.matmul(F["torsion"][:self.n_nodes].T, self.Pphi, out=G["torsion"])
        return G

    def advance(self, x_new):
        self.disp_prev2, self.disp_prev, self.disp = self.disp_prev, self.disp, self.disp_prev2
        self.twist_prev, self.twist = self.twist, self.twist_prev
        self.twist_step_prev, self.twist_step = self.twist_step, self.twist_step_prev
        if self.geometric is not None:
            self.q_full_prev2, self.q_full_prev, self.q_full = self.q_full_prev, self.q_full, self.q_full_prev2
        self.first = False

    def freeze(self, mask):
        """Diverged members restart from zero: zero previous projections and increments (zero velocity and
        acceleration at the next step, as zeroed q, q_prev and a_prev of the full state)."""
        for a in (*self.disp_prev.values(), *self.disp_prev2.values(), self.twist_prev, self.twist_step_prev):
            a[:, mask] = 0.0
        if self.geometric is not None:
            self.q_full_prev[mask] = 0.0
            self.q_full_prev2[mask] = 0.0
