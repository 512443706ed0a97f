"""Modal analysis: mass-normalised modes by family, modal assurance criterion (Sec. 3.4, 5.1).

The linear mass and stiffness matrices do not couple the lateral-y (v, theta_z),
lateral-z (w, theta_y) and torsional (phi) DOF, so each family is an independent
generalised symmetric eigenproblem ``K phi = omega^2 M phi``.  Solving them one
by one classifies every mode exactly and keeps each y/z pair of equal
frequencies apart (no arbitrary mixing of degenerate modes).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
import scipy.linalg

from .config import ConfigError
from .fem import DOF_PER_NODE, THETA_Y, THETA_Z, V, W, DrillString, hermite_displacement

__all__ = ["FamilyModes", "ModalResult", "modal_analysis", "mac", "mac_diagonal", "near_degenerate_groups",
           "mac_subspace_diagonal", "first_sustained_drop", "DEGENERATE_TOLERANCE", "lateral_shapes_at",
           "modes_name", "save_modes", "load_modes", "ModeStore"]

FAMILIES = ("y", "z", "torsion")


@dataclass
class FamilyModes:
    """Modes of one family: ``omega`` (rad/s, ascending) and ``shapes`` (family DOF x modes).

    ``shapes`` is mass normalised: ``shapes.T @ M_family @ shapes = I``.
    """

    family: str
    omega: np.ndarray
    shapes: np.ndarray
    dof: np.ndarray  # positions of the family's DOF in the free-DOF vector

    @property
    def frequency_hz(self) -> np.ndarray:
        return self.omega / (2 * np.pi)


@dataclass
class ModalResult:
    """Modes of a :class:`~drillstring.fem.DrillString`, family by family."""

    model: DrillString
    families: dict[str, FamilyModes] = field(default_factory=dict)

    @property
    def torsional_hz(self) -> np.ndarray:
        return self.families["torsion"].frequency_hz

    @property
    def lateral_hz(self) -> np.ndarray:
        """Lateral frequencies, each y/z pair listed once (the y family)."""
        return self.families["y"].frequency_hz

    def combined(self, n_modes: int | None = None):
        """All modes sorted by frequency: ``(omega, family_label, Phi)``.

        ``Phi`` has shape (n_free_dof, n_modes), mass normalised on the full M.
        Ties between y and z partners keep the order y, z.
        """
        omegas, labels, cols = [], [], []
        for fam in FAMILIES:
            fm = self.families[fam]
            omegas.append(fm.omega)
            labels += [fam] * fm.omega.size
            cols.append((fam, fm))
        omega = np.concatenate(omegas)
        labels = np.array(labels)
        order = np.lexsort((np.array([FAMILIES.index(x) for x in labels]), np.round(omega, 9)))
        if n_modes is not None:
            order = order[:n_modes]
        Phi = np.zeros((self.model.n_dof, order.size))
        offsets = {}
        start = 0
        for fam, fm in cols:
            offsets[fam] = start
            start += fm.omega.size
        for j, k in enumerate(order):
            fam = labels[k]
            fm = self.families[fam]
            Phi[fm.dof, j] = fm.shapes[:, k - offsets[fam]]
        return omega[order], labels[order], Phi

    def modes_below(self, frequency_hz: float) -> dict[str, int]:
        """Modes of each family strictly below ``frequency_hz`` (the threshold rule of Sec. 5.1)."""
        return {f: int(np.sum(m.frequency_hz < frequency_hz)) for f, m in self.families.items()}

    def omega_below(self, family: str, frequency_hz: float) -> np.ndarray:
        """Natural frequencies (rad/s) of ``family`` strictly below ``frequency_hz``: the modes
        :meth:`modes_below` counts."""
        fm = self.families[family]
        return fm.omega[fm.frequency_hz < frequency_hz]


def modal_analysis(model: DrillString, families=FAMILIES) -> ModalResult:
    """Solve the undamped eigenproblem of each family (dense LAPACK ``eigh``).

    Returns mass-normalised modes (Eq. 3.65).
    """
    from threadpoolctl import threadpool_limits

    res = ModalResult(model=model)
    with threadpool_limits(limits=1, user_api="blas"):  # one thread a job: two jobs run at once on two cores, and contending BLAS threads stall each other
        _solve_families(model, families, res)
    return res


def _solve_families(model, families, res):
    for fam in families:
        Kf = model.block(model.K, fam)
        Mf = model.block(model.M, fam)
        lam, vec = scipy.linalg.eigh(Kf, Mf)
        omega = np.sqrt(np.clip(lam, 0.0, None))
        # deterministic sign: largest translational component positive
        idx = np.argmax(np.abs(vec), axis=0)
        vec *= np.sign(vec[idx, np.arange(vec.shape[1])])
        res.families[fam] = FamilyModes(fam, omega, vec, model.families[fam])


# ------------------------------------------------------------------ the modes as a workflow output
def modes_name(mesh: str, wob_N: float) -> str:
    """File stem of the modes of one (mesh, W_ob): ``'4n_220kN'``.

    W_ob in kN to whole newtons, every digit written (``:g`` keeps six, so 1234.567 kN would name the
    file of 1234.57 kN): the profiles round the values that name files to whole newtons
    (:data:`drillstring.config.NAMING_UNITS`), so the name parses back to the W_ob of the model."""
    return f"{mesh}_{round(wob_N) / 1e3:.12g}kN"


def _identity(string: DrillString) -> dict:
    """What the modes of ``string`` depend on: the parameters, the mesh, W_ob and the stabilizers."""
    return {"parameter_hash": string.params.hash, "mesh": string.mesh.name, "wob_N": float(string.wob),
            "stabilizers": bool(string.with_stabilizers), "n_dof": int(string.n_dof)}


def save_modes(result: ModalResult, path: str | Path) -> Path:
    """Write every family's frequencies, mass-normalised shapes and DOF to ``path`` (``.npz``, atomic),
    stamped with the parameters, mesh, W_ob and stabilizers they belong to (:func:`load_modes` checks them)."""
    from .provenance import stamp
    from .results.files import write_npz

    arrays = {}
    for f, fm in result.families.items():
        arrays[f"{f}/omega"], arrays[f"{f}/shapes"], arrays[f"{f}/dof"] = fm.omega, fm.shapes, fm.dof
    return write_npz(path, metadata=stamp(result.model.params, **_identity(result.model),
                                          families=list(result.families)), **arrays)


def load_modes(path: str | Path, string: DrillString) -> ModalResult:
    """The modes of ``string`` read from a file of :func:`save_modes`.

    Raises :class:`~drillstring.config.ConfigError` when the file was written for other parameters,
    another mesh, W_ob or stabilizer setting, so stale modes are never used silently.
    """
    from .results.files import read_npz

    arrays, meta = read_npz(path)
    need = _identity(string)
    found = {k: meta.get(k) for k in need}
    if found != need:
        diff = ", ".join(f"{k} = {found[k]!r} (this model: {need[k]!r})" for k in need if found[k] != need[k])
        raise ConfigError(f"modes file {path}: written for another model: {diff}; "
                          f"rebuild it (the workflow's rule 'modes') or leave it out")
    res = ModalResult(model=string)
    for f in meta["families"]:
        dof = arrays[f"{f}/dof"]
        if not np.array_equal(dof, string.families[f]):
            raise ConfigError(f"modes file {path}: the DOF of family {f!r} differ from this model's")
        res.families[f] = FamilyModes(f, arrays[f"{f}/omega"], arrays[f"{f}/shapes"], dof)
    return res


class ModeStore:
    """The modes of each (mesh, W_ob), read from the workflow's modes files.

    ``files`` are paths written by :func:`save_modes`, named by :func:`modes_name`. ``modal(string)``
    returns the stored modes of that string (checked by :func:`load_modes`); a string that no file
    covers is solved here, unless ``required``, when that is an error (a workflow job must have been
    given every modes file it reads). Results are kept, so each file is read once.
    """

    def __init__(self, files=(), required: bool = False):
        self.files = {Path(f).name.removesuffix(".npz"): Path(f) for f in files}
        self.required = required
        self._cache: dict[str, ModalResult] = {}

    def modal(self, string: DrillString) -> ModalResult:
        key = modes_name(string.mesh.name, string.wob)
        cached = self._cache.get(key)
        if cached is not None and _identity(cached.model) == _identity(string):
            return cached
        if key in self.files:
            res = load_modes(self.files[key], string)
        elif self.required:
            raise ConfigError(f"modes of mesh {string.mesh.name}, W_ob {string.wob / 1e3:g} kN: no modes file "
                              f"{key}.npz among the {len(self.files)} given ({sorted(self.files)})")
        else:
            res = modal_analysis(string)
        self._cache[key] = res
        return res


def mac(phi_a: np.ndarray, phi_b: np.ndarray) -> np.ndarray:
    """Modal assurance criterion matrix between the columns of two mode sets.

    ``MAC_ij = |phi_a_i^T phi_b_j|^2 / ((phi_a_i^T phi_a_i)(phi_b_j^T phi_b_j))``.
    Eq. 5.1 prints the numerator without the square; the squared form is the
    standard MAC (bounded by 1 and independent of the mode scaling).
    """
    num = np.abs(phi_a.T @ phi_b) ** 2
    den = np.outer(np.sum(phi_a * phi_a, axis=0), np.sum(phi_b * phi_b, axis=0))
    return num / den


def mac_diagonal(phi_a: np.ndarray, phi_b: np.ndarray) -> np.ndarray:
    """Diagonal ``MAC_ii`` of corresponding modes (same number of columns)."""
    n = min(phi_a.shape[1], phi_b.shape[1])
    a, b = phi_a[:, :n], phi_b[:, :n]
    return np.sum(a * b, axis=0) ** 2 / (np.sum(a * a, axis=0) * np.sum(b * b, axis=0))


# Modes whose natural frequencies lie within this relative distance of each other are one near-degenerate group:
# a mesh may mix them arbitrarily (any rotation inside their span is as good a pair of modes), so the MAC
# compares the spans.  The closest such pair of Fig. 5.4 (4.4975 / 4.4997 Hz) lies 4.9e-4 apart.
DEGENERATE_TOLERANCE = 1.0e-3


def near_degenerate_groups(freq_a, freq_b, tolerance: float = DEGENERATE_TOLERANCE) -> list[np.ndarray]:
    """The first ``n = min(len)`` modes of two sets split into runs of consecutive indices: modes ``i`` and
    ``i + 1`` share a run where their frequencies lie within ``tolerance`` (relative) in either set."""
    n = min(len(freq_a), len(freq_b))
    fa, fb = np.asarray(freq_a, float)[:n], np.asarray(freq_b, float)[:n]
    close = lambda f: np.abs(np.diff(f)) <= tolerance * np.abs(f[:-1])  # noqa: E731
    breaks = np.flatnonzero(~(close(fa) | close(fb))) + 1
    return np.split(np.arange(n), breaks)


def mac_subspace_diagonal(phi_a: np.ndarray, phi_b: np.ndarray, freq_a, freq_b,
                          tolerance: float = DEGENERATE_TOLERANCE) -> np.ndarray:
    """MAC of corresponding modes with each near-degenerate group (:func:`near_degenerate_groups`) taken as one
    subspace: every mode of a group gets ``cos^2`` of the largest principal angle between the group's spans in
    the two sets (``scipy.linalg.subspace_angles``).  For a group of one mode this is :func:`mac_diagonal`;
    for a pair rotated inside its span it is 1 where the per-mode MAC falls towards 0.5."""
    out = np.empty(min(phi_a.shape[1], phi_b.shape[1], len(freq_a), len(freq_b)))
    for g in near_degenerate_groups(freq_a, freq_b, tolerance)[: out.size]:
        g = g[g < out.size]
        if g.size:
            out[g] = np.cos(np.max(scipy.linalg.subspace_angles(phi_a[:, g], phi_b[:, g]))) ** 2
    return out


def first_sustained_drop(mac_values, level: float, below: int, of: int) -> int | None:
    """First mode (1-based) whose MAC falls below ``level`` and after which it stays there: at least ``below``
    of the ``of`` modes from it on (fewer at the end of the set: all that remain, at least ``below``) lie
    below ``level``.  None where no mode does."""
    low = np.asarray(mac_values, float) < level
    for j in np.flatnonzero(low):
        if np.count_nonzero(low[j:j + of]) >= below:
            return int(j) + 1
    return None


def lateral_shapes_at(result: ModalResult, x: np.ndarray, n_modes: int, family: str = "y") -> np.ndarray:
    """Lateral displacement of the first ``n_modes`` modes of ``family`` at points ``x``.

    The Hermite interpolation of App. B makes mode shapes of different meshes
    comparable point by point (for the MAC between meshes).  Shape (len(x), n_modes).
    """
    model = result.model
    fm = result.families[family]
    n_all = DOF_PER_NODE * model.mesh.n_nodes
    full = np.zeros((n_all, min(n_modes, fm.omega.size)))
    full[model.free[fm.dof]] = fm.shapes[:, : full.shape[1]]
    comp, slope, sign = (V, THETA_Z, 1.0) if family == "y" else (W, THETA_Y, -1.0)
    u = full[comp::DOF_PER_NODE]
    du = sign * full[slope::DOF_PER_NODE]
    return hermite_displacement(model.mesh, u, du, x)
