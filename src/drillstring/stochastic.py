"""Stochastic non-proportional damping (Sec. 4.2, 5.4): random germs, random modal damping, FRFs.

Random germ (Soize's ensemble SG+, docs/model_notes.md rows 6-7)
---------------------------------------------------------
``G = L^T L`` with ``L`` upper triangular (m x m), ``sigma = delta / sqrt(m + 1)``:

* ``L_jk ~ N(0, sigma^2)`` for ``j < k``;
* ``L_jj = sigma sqrt(2 V_j)``, ``V_j ~ Gamma(shape = (m+1)/(2 delta^2) + (1-j)/2, scale = 1)``
  with the **1-based** index ``j = 1..m``.

Then ``E[G] = I`` and ``delta^2 = E||G - I||_F^2 / m``; the ensemble exists for
``0 < delta < sqrt((m+1)/(m+5))``.

Random damping (Eq. 4.20)
-------------------------
``C_hat = L_C^T G L_C`` with ``L_C^T L_C`` the deterministic modal damping of the
kept lateral modes (diagonal ``2 xi_i omega_i`` for the proportional models, so
``L_C = diag(sqrt(2 xi_i omega_i))``).  The same ``G`` is used for the y and z
directions (the symmetry of the string is kept); the torsional damping stays
deterministic.

Random streams
--------------
Every sample's generator is ``numpy.random.default_rng(SeedSequence(seed,
spawn_key=key))`` with ``key = (purpose, damping model, grid indices..., sample)``,
so a sample is the same whichever job, shard or batch computes it.
"""

from __future__ import annotations

import numpy as np

from .config import ConfigError

__all__ = ["admissible_dispersion", "germ", "germs", "sample_rng", "random_modal_damping", "damping_ratio_from_diagonal",
           "frf_exact", "frf_bellos_inman", "wilson_interval", "PURPOSE", "DAMPING_ID"]

PURPOSE = {"dispersion": 1, "frf": 2, "probability_map": 3, "convergence": 4}
DAMPING_ID = {"rayleigh": 0, "adapted": 1, "polynomial": 2}


def admissible_dispersion(m: int) -> float:
    """Upper bound of delta for an m x m germ, sqrt((m+1)/(m+5))."""
    return float(np.sqrt((m + 1.0) / (m + 5.0)))


def _check(m: int, delta: float) -> None:
    if int(m) != m or m < 1:
        raise ConfigError(f"m = {m!r}: the germ size must be a positive integer")
    bound = admissible_dispersion(m)
    if not (0.0 < delta < bound):
        raise ConfigError(f"delta = {delta!r}: the dispersion of an m = {m} germ must satisfy "
                          f"0 < delta < sqrt((m+1)/(m+5)) = {bound:.6f}")


def sample_rng(seed: int, *key: int) -> np.random.Generator:
    """Generator of one sample: ``SeedSequence(seed, spawn_key=key)``."""
    return np.random.default_rng(np.random.SeedSequence(int(seed), spawn_key=tuple(int(k) for k in key)))


def germ(m: int, delta: float, rng: np.random.Generator) -> np.ndarray:
    """One SG+ germ ``G = L^T L`` (docs/model_notes.md row 6), symmetric positive definite, E[G] = I."""
    _check(m, delta)
    sigma = delta / np.sqrt(m + 1.0)
    L = np.triu(rng.normal(0.0, sigma, size=(m, m)), k=1)
    j = np.arange(1, m + 1)  # 1-based: a 0-based (1 - j)/2 biases E[G]
    shape = (m + 1.0) / (2.0 * delta**2) + (1.0 - j) / 2.0
    V = rng.gamma(shape, 1.0)
    L[np.arange(m), np.arange(m)] = sigma * np.sqrt(2.0 * V)
    return L.T @ L


def germs(m: int, delta: float, seed: int, keys) -> np.ndarray:
    """Germs for a list of stream keys (tuples), shape (len(keys), m, m)."""
    return np.stack([germ(m, delta, sample_rng(seed, *k)) for k in keys])


def random_modal_damping(modal_damping_diag: np.ndarray, G: np.ndarray) -> np.ndarray:
    """``C_hat = L^T G L`` with ``L = diag(sqrt(c))`` for a diagonal deterministic modal damping ``c``.

    ``G`` may carry a leading batch axis.  The result is symmetric positive definite
    whenever ``G`` is and ``c > 0``, and equals ``diag(c)`` for ``G = I``.
    """
    c = np.asarray(modal_damping_diag, dtype=float)
    if np.any(c <= 0):
        raise ConfigError("modal damping must be > 0 for the Cholesky factor of Eq. 4.20")
    s = np.sqrt(c)
    return s[..., :, None] * G * s[..., None, :]


def damping_ratio_from_diagonal(C_hat: np.ndarray, omega: np.ndarray) -> np.ndarray:
    """Damping ratios read from the diagonal, xi_i = C_ii / (2 omega_i) (Eq. 5.5)."""
    return np.diagonal(C_hat, axis1=-2, axis2=-1) / (2.0 * omega)


#: Bytes of complex system matrices one batched solve of :func:`frf_exact` may hold.
FRF_CHUNK_BYTES = 32 * 2**20


def frf_exact(omega_n: np.ndarray, C: np.ndarray, modal_force: np.ndarray, freqs_rad: np.ndarray,
              chunk_bytes: int = FRF_CHUNK_BYTES) -> np.ndarray:
    """Exact modal response ``(Lambda - w^2 I + j w C) eta = F(w)`` for every frequency.

    Parameters
    ----------
    omega_n : (m,) natural frequencies (rad/s).
    C : (..., m, m) modal damping (full).
    modal_force : (n_f, m) complex modal force at each frequency.
    freqs_rad : (n_f,) excitation frequencies (rad/s).
    chunk_bytes : int
        Memory bound of the system matrices assembled at once.  The samples of the
        leading axes are solved one after another and their frequencies in chunks of
        ``chunk_bytes / (16 m^2)``, so the working memory is independent of the
        numbers of samples and frequencies (LAPACK ``gesv`` on each matrix, the
        same arithmetic as one solve over the whole stack).

    Returns
    -------
    eta : (..., n_f, m) complex modal amplitudes (one dense solve per frequency and sample).
    """
    C = np.asarray(C)
    omega_n = np.asarray(omega_n, dtype=float)
    m = omega_n.size
    if C.shape[-2:] != (m, m):
        raise ValueError(f"C: shape {C.shape}, expected (..., {m}, {m}) for {m} modes")
    w = np.asarray(freqs_rad, dtype=float)
    F = np.asarray(modal_force)
    n_f = w.size
    if F.shape != (n_f, m):
        raise ValueError(f"modal_force: shape {F.shape}, expected ({n_f}, {m})")
    lead = C.shape[:-2]
    Cs = C.reshape((-1, m, m))
    out = np.empty((Cs.shape[0], n_f, m), dtype=complex)
    step = max(1, int(chunk_bytes // (16 * m * m)))
    lam = omega_n**2
    diag = np.arange(m)
    for k, Ck in enumerate(Cs):
        for i0 in range(0, n_f, step):
            wc = w[i0:i0 + step]
            A = (1j * wc)[:, None, None] * Ck[None]
            A[:, diag, diag] += lam[None, :] - wc[:, None] ** 2
            out[k, i0:i0 + step] = np.linalg.solve(A, F[i0:i0 + step, :, None])[..., 0]
            del A  # before the next chunk is assembled: one chunk alive at a time
    return out.reshape(lead + (n_f, m))


def frf_bellos_inman(omega_n: np.ndarray, C: np.ndarray, modal_force: np.ndarray, freqs_rad: np.ndarray) -> np.ndarray:
    """Approximate decoupling of Bellos and Inman (Eqs. 5.7-5.12).

    Each modal equation keeps its own damping ``C_ii`` and replaces the coupling
    ``sum_{j != i} C_ij eta_j`` by ``sum_{j != i} C_ij (eta_j / eta_i) eta_i`` with the
    ratio taken from the uncoupled responses, ``eta_j / eta_i ~ (h_j F_j) / (h_i F_i)``,
    ``h_i = 1 / (omega_i^2 - w^2 + j w C_ii)``.  (Eq. 5.12 prints the ratio as
    ``h_i / h_j``; the uncoupled response ratio, with the forces, is what the
    decoupling hypothesis states.)  Exact when C is diagonal.
    """
    C = np.asarray(C)
    w = np.asarray(freqs_rad)[:, None]
    Cd = np.diagonal(C, axis1=-2, axis2=-1)[..., None, :]  # (..., 1, m)
    h = 1.0 / (omega_n**2 - w**2 + 1j * w * Cd)  # (..., n_f, m)
    eta0 = h * modal_force  # uncoupled responses
    off = C - np.einsum("...ii->...i", C)[..., :, None] * np.eye(C.shape[-1])
    coupling = np.einsum("...ij,...fj->...fi", off, eta0)  # sum_j C_ij eta0_j
    with np.errstate(divide="ignore", invalid="ignore"):
        ratio_term = np.where(eta0 != 0, coupling / eta0, 0.0)
    return modal_force / (omega_n**2 - w**2 + 1j * w * (Cd + ratio_term))


def wilson_interval(k, n, z: float = 1.959963984540054):
    """95 % Wilson score interval of a binomial proportion k / n (arrays allowed)."""
    k = np.asarray(k, dtype=float)
    n = np.asarray(n, dtype=float)
    with np.errstate(invalid="ignore", divide="ignore"):
        p = k / n
        den = 1.0 + z**2 / n
        centre = (p + z**2 / (2 * n)) / den
        half = z * np.sqrt(p * (1 - p) / n + z**2 / (4 * n**2)) / den
    return centre - half, centre + half
