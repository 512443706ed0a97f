"""Finite-element model of the drill string: mesh, axial force, assembly, boundary conditions.

Nodes are numbered from the top drive (x = 0) to the bit (x = L).  Every node has
five DOF ``[v, w, phi, theta_z, theta_y]`` (lateral displacements, torsion angle,
bending angles ``theta_z = v'`` and ``theta_y = -w'``), App. B.  The boundary
conditions of Sec. 3.3 remove five DOF: v and w at the top and at the bit are
pinned, phi at the top is driven by the top drive (it is not an unknown).  With
the meshes of Table 5.2 this gives 500, 1000, ..., 2500 DOF.

The linear equations of motion are ``M q'' + C q' + K q = f`` with
``K = K_elastic + K_geometric(f_a) + K_stabilizers`` (Eqs. 3.38, 3.39, 3.54).
"""

from __future__ import annotations

import math
import re
from dataclasses import dataclass
from functools import cached_property

import numpy as np
import scipy.linalg
import scipy.sparse as sps

from . import _generated_elements as gen
from .config import ConfigError, ModelParameters
from .shape import element_rows, hermite

__all__ = [
    "DOF_PER_NODE",
    "V",
    "W",
    "PHI",
    "THETA_Z",
    "THETA_Y",
    "BucklingError",
    "Mesh",
    "DrillString",
    "mesh_multiplier",
    "build_mesh",
    "axial_force",
    "hermite_displacement",
]

DOF_PER_NODE = 5
V, W, PHI, THETA_Z, THETA_Y = range(5)


class BucklingError(ConfigError):
    """The axial load makes the stiffness matrix indefinite (the string buckles)."""


def mesh_multiplier(mesh: str | int) -> int:
    """Integer k of a Table 5.2 mesh name ``'n'``, ``'2n'``, ... ``'5n'`` (or an int)."""
    if isinstance(mesh, (int, np.integer)):
        k = int(mesh)
    else:
        m = re.fullmatch(r"([1-9][0-9]*)?n", str(mesh).strip())
        if not m:
            raise ConfigError(f"mesh = {mesh!r}: must be 'n', '2n', '3n', ... (Table 5.2)")
        k = int(m.group(1) or 1)
    if k < 1:
        raise ConfigError(f"mesh = {mesh!r}: the multiplier must be >= 1")
    return k


@dataclass(frozen=True)
class Mesh:
    """Nodes and elements of the string.  All arrays are per element unless noted."""

    name: str
    nodes: np.ndarray  # node coordinates x (m), shape (n_nodes,)
    section_of_element: np.ndarray  # index into parameters.sections
    length: np.ndarray  # element length (m)

    @property
    def n_nodes(self) -> int:
        return self.nodes.size

    @property
    def n_elements(self) -> int:
        return self.length.size

    def section_nodes(self, index: int) -> np.ndarray:
        """Node indices belonging to section ``index`` (both end nodes included)."""
        els = np.flatnonzero(self.section_of_element == index)
        return np.arange(els[0], els[-1] + 2)


# The modal analysis is dense (LAPACK eigh on each family): refuse meshes whose matrices would not
# fit the memory a workflow job may take (README, "Profiles and their cost").
DENSE_MODAL_LIMIT_BYTES = 4 * 2**30


def dense_modal_bytes(n_elements: int) -> int:
    """Working set of the dense modal analysis of one lateral family: K, M, eigenvectors, workspace."""
    n_family = 2 * (n_elements + 1)  # displacement and slope at every node
    return 4 * 8 * n_family**2


def build_mesh(params: ModelParameters, mesh: str | int = "4n") -> Mesh:
    """Uniform elements inside each section, ``k * elements`` per section (Table 5.2)."""
    k = mesh_multiplier(mesh)
    n_base = sum(s.elements for s in params.sections)
    need = dense_modal_bytes(k * n_base)
    if need > DENSE_MODAL_LIMIT_BYTES:
        fitting = [k_ for k_ in range(1, k) if dense_modal_bytes(k_ * n_base) <= DENSE_MODAL_LIMIT_BYTES]
        what = f"mesh = {mesh!r}: {k * n_base} elements"
        limit = f"more than the {DENSE_MODAL_LIMIT_BYTES / 2**30:.0f} GiB allowed"
        if fitting:
            raise ConfigError(f"{what}; the dense modal analysis would need {need / 2**30:.3g} GiB, {limit}; "
                              f"allowed meshes are n ... {fitting[-1]}n")
        n_max = int(math.isqrt(DENSE_MODAL_LIMIT_BYTES // 32) // 2 - 1)  # the largest count that fits, mesh n
        raise ConfigError(f"{what} (sections.*.elements of {params.origin} sum to {n_base}); the dense modal analysis "
                          f"would need {need / 2**30:.3g} GiB, {limit} even for mesh n; allowed are at most "
                          f"{n_max} elements in all (sum of sections.*.elements x the mesh multiplier)")
    xs = [np.zeros(1)]
    sec_of_el, lengths = [], []
    x0 = 0.0
    for i, s in enumerate(params.sections):
        n = k * s.elements
        edges = x0 + s.length * np.arange(1, n + 1) / n
        xs.append(edges)
        sec_of_el.append(np.full(n, i))
        lengths.append(np.full(n, s.length / n))
        x0 += s.length
    name = mesh if isinstance(mesh, str) else f"{k}n"
    return Mesh(
        name=name if name != "1n" else "n",
        nodes=np.concatenate(xs),
        section_of_element=np.concatenate(sec_of_el),
        length=np.concatenate(lengths),
    )


def axial_force(params: ModelParameters, x, wob: float) -> np.ndarray:
    """Axial force f_a(x) (N), tension positive: weight of the string below x minus W_ob.

    App. A with docs/model_notes.md row 8 (the weight carries g).  ``wob`` in N.
    """
    x = np.asarray(x, dtype=float)
    g, rho = params.gravity, params.density
    below = np.zeros_like(x)
    x0 = 0.0
    for s in params.sections:
        x1 = x0 + s.length
        # part of this section that lies below x
        seg = np.clip(x1 - np.maximum(x, x0), 0.0, s.length)
        below += rho * g * s.area * seg
        x0 = x1
    return below - wob


def hermite_displacement(mesh: Mesh, nodal_u: np.ndarray, nodal_slope: np.ndarray, x: np.ndarray) -> np.ndarray:
    """Interpolate a lateral field at points ``x`` from nodal values and slopes (App. B).

    ``nodal_u`` and ``nodal_slope`` have shape (n_nodes, ...) and the result (len(x), ...).
    The slope is du/dx.
    """
    x = np.asarray(x, dtype=float)
    e = np.clip(np.searchsorted(mesh.nodes, x, side="right") - 1, 0, mesh.n_elements - 1)
    h = mesh.length[e]
    t = (x - mesh.nodes[e]) / h
    n1, n2, n3, n4 = hermite(t, h)
    shape = (-1,) + (1,) * (nodal_u.ndim - 1)
    return (
        n1.reshape(shape) * nodal_u[e]
        + n2.reshape(shape) * nodal_slope[e]
        + n3.reshape(shape) * nodal_u[e + 1]
        + n4.reshape(shape) * nodal_slope[e + 1]
    )


def _assemble(mesh: Mesh, element: np.ndarray) -> sps.csr_matrix:
    """Sum element matrices (n_el, 10, 10) into the global (5 n_nodes)^2 matrix."""
    n = DOF_PER_NODE * mesh.n_nodes
    first = DOF_PER_NODE * np.arange(mesh.n_elements)
    dofs = first[:, None] + np.arange(2 * DOF_PER_NODE)[None, :]
    rows = np.repeat(dofs, 2 * DOF_PER_NODE, axis=1).ravel()
    cols = np.tile(dofs, (1, 2 * DOF_PER_NODE)).ravel()
    return sps.csr_matrix((element.ravel(), (rows, cols)), shape=(n, n))


class DrillString:
    """The linear finite-element drill string for one mesh and one weight on bit.

    Parameters
    ----------
    params : ModelParameters
        Physical parameters (``config/model.yaml``).
    mesh : str
        Table 5.2 mesh name, ``'n'`` ... ``'5n'``.
    wob : float
        Weight on bit W_ob in N (compressive force at the bit).
    stabilizers : bool
        Include the stabilizer springs (Eq. 3.53).  Without them the BHA buckles
        at the default W_ob.
    check : bool
        Raise :class:`BucklingError` when the stiffness matrix is not positive definite.
    """

    def __init__(self, params: ModelParameters, mesh: str | int = "4n", wob: float = 220e3,
                 stabilizers: bool = True, check: bool = True):
        if not np.isfinite(wob):
            raise ConfigError(f"wob = {wob!r}: must be a finite force in N")
        self.params = params
        self.mesh = build_mesh(params, mesh)
        self.wob = float(wob)
        self.with_stabilizers = stabilizers
        n = DOF_PER_NODE * self.mesh.n_nodes
        constrained = [V, W, PHI, n - DOF_PER_NODE + V, n - DOF_PER_NODE + W]
        self.constrained = np.array(constrained)
        self.free = np.setdiff1d(np.arange(n), self.constrained)
        if check:
            self.check_positive_definite()

    # ------------------------------------------------------------------ elements
    @cached_property
    def element_properties(self) -> dict[str, np.ndarray]:
        """Per-element section properties (SI)."""
        p = self.params
        secs = [p.sections[i] for i in self.mesh.section_of_element]
        A = np.array([s.area for s in secs])
        Ixx = np.array([s.second_moment for s in secs])
        e = np.array([s.eccentricity for s in secs])
        return {
            "A": A,
            "Ixx": Ixx,
            "Ip": 2 * Ixx,
            "e": e,
            "phase": np.array([s.eccentricity_phase for s in secs]),
            "Do": np.array([s.outer_diameter for s in secs]),
        }

    @cached_property
    def nodal_axial_force(self) -> np.ndarray:
        """f_a at the nodes (N), tension positive (App. A)."""
        return axial_force(self.params, self.mesh.nodes, self.wob)

    # ------------------------------------------------------------------ matrices (all DOF)
    @cached_property
    def mass_all(self) -> sps.csr_matrix:
        p, ep, L = self.params, self.element_properties, self.mesh.length
        rho = p.density
        me = gen.mass(L, rho * ep["A"], rho * ep["Ixx"], rho * ep["Ip"] + rho * ep["A"] * ep["e"] ** 2)
        return _assemble(self.mesh, me)

    @cached_property
    def elastic_stiffness_all(self) -> sps.csr_matrix:
        p, ep, L = self.params, self.element_properties, self.mesh.length
        ke = gen.elastic_stiffness(L, p.youngs_modulus * ep["Ixx"], p.shear_modulus * ep["Ip"])
        return _assemble(self.mesh, ke)

    @cached_property
    def geometric_stiffness_all(self) -> sps.csr_matrix:
        fa = self.nodal_axial_force
        kg = gen.geometric_stiffness(self.mesh.length, fa[:-1], fa[1:])
        return _assemble(self.mesh, kg)

    @cached_property
    def stabilizer_stiffness_all(self) -> sps.csr_matrix:
        """Springs k to the wall in v and w at the stabilizer positions (Eq. 3.53).

        A position inside an element is distributed with the Hermite shape functions.
        """
        n = DOF_PER_NODE * self.mesh.n_nodes
        K = sps.lil_matrix((n, n))
        if not self.with_stabilizers:
            return K.tocsr()
        k = self.params.stabilizer_stiffness
        nodes, length = self.mesh.nodes, self.mesh.length
        for x in self.params.stabilizer_positions:
            e = int(np.clip(np.searchsorted(nodes, x, side="right") - 1, 0, self.mesh.n_elements - 1))
            t = (x - nodes[e]) / length[e]
            h = length[e]
            Nv, Nw, _ = element_rows(t, h)  # theta_z = v', theta_y = -w': the signs are the rows'
            base = DOF_PER_NODE * e
            for comp, slope, row in ((V, THETA_Z, Nv), (W, THETA_Y, Nw)):
                local = (comp, slope, DOF_PER_NODE + comp, DOF_PER_NODE + slope)
                d = np.array([base + k for k in local])
                nvec = np.array([float(row[k]) for k in local])
                K[np.ix_(d, d)] = K[np.ix_(d, d)].toarray() + k * np.outer(nvec, nvec)
        return K.tocsr()

    @cached_property
    def stiffness_all(self) -> sps.csr_matrix:
        return (self.elastic_stiffness_all + self.geometric_stiffness_all + self.stabilizer_stiffness_all).tocsr()

    # ------------------------------------------------------------------ matrices (free DOF)
    def _free(self, A: sps.csr_matrix) -> sps.csr_matrix:
        return A[self.free][:, self.free].tocsr()

    @cached_property
    def M(self) -> sps.csr_matrix:
        """Global mass matrix on the free DOF (kg, kg m, kg m^2)."""
        return self._free(self.mass_all)

    @cached_property
    def K(self) -> sps.csr_matrix:
        """Global stiffness matrix on the free DOF, K_eq of Eq. 3.54."""
        return self._free(self.stiffness_all)

    @property
    def n_dof(self) -> int:
        return self.free.size

    # ------------------------------------------------------------------ DOF families
    @cached_property
    def families(self) -> dict[str, np.ndarray]:
        """Free-DOF positions of the three uncoupled linear families.

        ``'y'``: (v, theta_z), ``'z'``: (w, theta_y), ``'torsion'``: phi.  The linear
        M and K do not couple them, so the modes are found family by family.
        """
        comp = self.free % DOF_PER_NODE
        return {
            "y": np.flatnonzero((comp == V) | (comp == THETA_Z)),
            "z": np.flatnonzero((comp == W) | (comp == THETA_Y)),
            "torsion": np.flatnonzero(comp == PHI),
        }

    def family_matrix(self, A: sps.spmatrix, family: str) -> sps.csr_matrix:
        """The sparse block of ``A`` (free DOF) on one family's DOF, in the family's (nodal) order."""
        idx = self.families[family]
        return sps.csr_matrix(A[idx][:, idx])

    def block(self, A: sps.spmatrix, family: str) -> np.ndarray:
        return self.family_matrix(A, family).toarray()

    # ------------------------------------------------------------------ checks
    def lowest_stiffness_eigenvalue(self) -> tuple[float, str]:
        """Smallest eigenvalue of K over the families, and the family where it occurs."""
        best = (np.inf, "")
        for fam in ("y", "z", "torsion"):
            lam = scipy.linalg.eigvalsh(self.block(self.K, fam), subset_by_index=[0, 0])[0]
            if lam < best[0]:
                best = (float(lam), fam)
        return best

    def check_positive_definite(self) -> None:
        """Raise :class:`BucklingError` when K is not positive definite."""
        lam, fam = self.lowest_stiffness_eigenvalue()
        scale = abs(self.block(self.K, fam)).max()
        if abs(lam) <= 1e-12 * scale:  # of either sign, yet within round-off of the largest entry
            raise BucklingError(
                f"the stiffness matrix is numerically singular (mesh {self.mesh.name}, wob = {self.wob / 1e3:g} kN): "
                f"its lowest eigenvalue {lam:.4g} (lateral family {fam!r}) is within 1e-12 x its largest entry "
                f"{scale:.4g} of zero, where round-off decides its sign: W_ob is at the first buckling load, "
                f"or the stiffnesses span more than 12 decades "
                f"(check youngs_modulus and the stabilizer stiffness; the loader warns about implausible values)")
        if lam < 0.0:  # negative beyond round-off: the axial load overcomes the bending stiffness
            stab = "with" if self.with_stabilizers else "without"
            raise BucklingError(
                f"wob = {self.wob / 1e3:g} kN buckles the string ({stab} stabilizers, mesh {self.mesh.name}): "
                f"the stiffness matrix is not positive definite, lowest eigenvalue {lam:.4g} "
                f"(lateral family {fam!r}); allowed: a weight on bit below the first buckling load "
                f"(lower wob, or add or stiffen stabilizers)"
            )

    # ------------------------------------------------------------------ helpers
    @cached_property
    def node_outer_diameter(self) -> np.ndarray:
        """Outer diameter at each node (m): the larger of the two adjacent elements."""
        do = self.element_properties["Do"]
        out = np.empty(self.mesh.n_nodes)
        out[:-1] = do
        out[-1] = do[-1]
        out[1:-1] = np.maximum(do[:-1], do[1:])
        return out

    @cached_property
    def clearance(self) -> np.ndarray:
        """Radial clearance r_c at each node (Eq. 3.58), m."""
        return (self.params.borehole_diameter - self.node_outer_diameter) / 2.0

    def observation_node(self) -> int:
        """Middle node of the last BHA section (docs/model_notes.md §2)."""
        nodes = self.mesh.section_nodes(len(self.params.sections) - 1)
        return int(nodes[len(nodes) // 2])
