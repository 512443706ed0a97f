"""Unbalance of the eccentric BHA elements (Eqs. 3.40-3.41, 3.44; App. B, D; docs/model_notes.md row 3).

:class:`EccentricElements` holds the Gauss-point data of the elements with an eccentricity (the shape-function
rows, the element DOF, ``rho A e`` and the phase ``alpha_0``), the sparse interpolation between those Gauss
points and every DOF, and evaluates the unbalance forces and the linear unbalance load from them.  The
time-domain model (:class:`drillstring.timedomain.TimeDomainModel`) holds one; the restricted force
evaluation of the integrator (:mod:`drillstring.projected_forces`) reads its public fields.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import scipy.sparse as sps

from .fem import DOF_PER_NODE
from .shape import element_rows, gauss_legendre_unit

__all__ = ["GAUSS_POINTS", "EccentricElements"]

#: Gauss-Legendre points per eccentric element: exact for the cubic x linear products when phi is constant;
#: 4 points resolve the trigonometric variation of phi across a BHA element, which is tiny
GAUSS_POINTS = 4


@dataclass
class EccentricElements:
    """The eccentric elements of a string and their quadrature (``n_el`` elements, ``n_g`` Gauss points each).

    Fields
    ------
    elements : (n_el,) indices of the elements with ``e > 0``
    gauss_weights : (n_g,) Gauss-Legendre weights on the unit element ``[0, 1]``
    N_v, N_w, N_phi : (n_el, n_g, 10) rows of the shape functions of v, w and phi at the Gauss points (App. B)
    dofs : (n_el, 10) all-DOF indices of each element's two nodes
    rho_A_e : (n_el,) ``rho A e`` of each element
    phase : (n_el,) the phase ``alpha_0`` of the eccentricity
    length : (n_el,) element lengths ``h``
    interpolation : sparse maps Gauss-point field <- every DOF, ``"v"``, ``"w"``, ``"phi"`` (one row per
        Gauss point), and their transposes ``"vT"``, ``"wT"``, ``"phiT"`` (App. D: the forces are local)
    gauss_phase : (n_el n_g,) ``alpha_0`` at every Gauss point
    gauss_scale : (n_el n_g,) ``rho A e h w_g`` at every Gauss point (the quadrature weight of a force density)
    """

    elements: np.ndarray
    gauss_weights: np.ndarray
    N_v: np.ndarray
    N_w: np.ndarray
    N_phi: np.ndarray
    dofs: np.ndarray
    rho_A_e: np.ndarray
    phase: np.ndarray
    length: np.ndarray
    interpolation: dict
    gauss_phase: np.ndarray
    gauss_scale: np.ndarray

    @classmethod
    def of_string(cls, ds, density: float) -> "EccentricElements":
        """The eccentric elements of the :class:`drillstring.fem.DrillString` ``ds`` (steel density ``density``)."""
        n_all = DOF_PER_NODE * ds.mesh.n_nodes
        ep = ds.element_properties
        elements = np.flatnonzero(ep["e"] > 0)
        t, gauss_weights = gauss_legendre_unit(GAUSS_POINTS)
        h = ds.mesh.length[elements][:, None]
        # (n_el, n_g, 10) rows of N_v, N_w, N_phi (App. B)
        t_el = np.broadcast_to(t, (h.shape[0], t.size))
        N_v, N_w, N_phi = (np.stack(np.broadcast_arrays(*row), axis=-1)
                           for row in element_rows(t_el, h, zero=np.zeros_like(t_el)))
        dofs = DOF_PER_NODE * elements[:, None] + np.arange(10)[None, :]
        rho_A_e = (density * ep["A"] * ep["e"])[elements]
        phase = ep["phase"][elements]
        length = ds.mesh.length[elements]
        # Sparse interpolation (Gauss-point field <- all DOF): one sparse product per field
        # replaces the gather/einsum/scatter-add of the element loop (App. D: forces are local).
        n_el, n_g = N_v.shape[:2]
        rows = np.repeat(np.arange(n_el * n_g), 10)
        cols = np.repeat(dofs, n_g, axis=0).ravel()
        shape = (n_el * n_g, n_all)
        S = {k: sps.csr_matrix((N.reshape(-1), (rows, cols)), shape=shape)
             for k, N in (("v", N_v), ("w", N_w), ("phi", N_phi))}
        for k in list(S):
            S[k].eliminate_zeros()
            S[k + "T"] = S[k].T.tocsr()
        gauss_phase = np.repeat(phase, n_g)
        gauss_scale = np.repeat(rho_A_e * length, n_g) * np.tile(gauss_weights, n_el)
        return cls(elements, gauss_weights, N_v, N_w, N_phi, dofs, rho_A_e, phase, length, S, gauss_phase,
                   gauss_scale)

    @property
    def size(self) -> int:
        """Number of eccentric elements."""
        return self.elements.size

    def add_forces(self, q_all, qd_all, qdd_all, theta, out):
        """Add the unbalance forces (B, n_all) to ``out`` (Eqs. 3.40-3.41, 3.44).

        From the kinetic energy with the mass centre at ``(v, w) + e (cos psi, sin psi)``,
        ``psi = phi_abs + alpha_0``: per unit length
        ``f_v = rho A e (phi_t^2 cos psi + phi_tt sin psi)``,
        ``f_w = rho A e (phi_t^2 sin psi - phi_tt cos psi)``,
        ``f_phi = -rho A e (w_tt cos psi - v_tt sin psi)``.
        ``qd_all`` carries the absolute torsion speed (the centrifugal force takes it).
        """
        if self.elements.size == 0:
            return
        S = self.interpolation
        qT, qdT, qddT = q_all.T, qd_all.T, qdd_all.T  # (n_all, B): sparse @ dense on the DOF axis
        psi = S["phi"] @ qT + (theta[None, :] + self.gauss_phase[:, None])
        phid = S["phi"] @ qdT
        phidd = S["phi"] @ qddT
        vdd = S["v"] @ qddT
        wdd = S["w"] @ qddT
        fv, fw, fp = self.at_gauss_points(psi, phid, phidd, vdd, wdd)
        out += (S["vT"] @ fv + S["wT"] @ fw + S["phiT"] @ fp).T

    def at_gauss_points(self, psi, phid, phidd, vdd, wdd):
        """The unbalance force densities times the quadrature weights at the Gauss points of the eccentric
        elements, ``(f_v, f_w, f_phi)``, each (n_gauss, B) like the inputs (one formula for every kernel)."""
        c, s = np.cos(psi), np.sin(psi)
        scale = self.gauss_scale[:, None]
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

    def load(self, n_all: int) -> dict[str, np.ndarray]:
        """Complex amplitude of the linear unbalance load per unit ``Omega^2`` on every DOF.

        ``{"y": f_v, "z": f_w}``, each of length ``n_all``: the Gauss quadrature of
        ``rho A e exp(j alpha_0)`` against ``N_v`` (y plane) and of ``-j`` times it against ``N_w``
        (z plane), the load of a string turning rigidly at constant speed ``Omega`` (the real part
        of ``Omega^2 f exp(j Omega t)``). Zero for a string without eccentric elements.
        """
        if self.elements.size == 0:
            return {"y": np.zeros(n_all, complex), "z": np.zeros(n_all, complex)}
        amp = self.gauss_scale * np.exp(1j * self.gauss_phase)
        return {"y": self.interpolation["vT"] @ amp, "z": self.interpolation["wT"] @ (-1j * amp)}
