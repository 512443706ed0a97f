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
so a sample is the same whichever job, shard or batch computes it.  The probability maps
either key a germ by the sample alone (``GERM_SHARING`` ``'shared'``: sample k is one drill
string of uncertain damping at every point of the map, common random numbers) or by the
point and the sample (``'per_point'``); see :func:`drillstring.maps.run_probability_shard`.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .config import ConfigError
from .damping import LAWS

__all__ = ["admissible_dispersion", "germ", "sample_rng", "random_modal_damping", "damping_ratio_from_diagonal",
           "frf_exact", "frf_bellos_inman", "frf_frequency_grid", "HALF_POWER_POINTS", "FRF_KINDS", "FrfEnvelopes",
           "frf_envelopes",
           "unbalance_frf_bands", "wilson_interval", "PURPOSE", "DAMPING_ID", "GERM_SHARING"]

PURPOSE = {"dispersion": 1, "frf": 2, "probability_map": 3, "convergence": 4}
#: each lateral law's key in the streams: the id it declares (damping.LAWS), not its place among the laws, so a
#: law added anywhere changes no other law's stream (rayleigh 0, adapted 1, polynomial 2)
DAMPING_ID = {law.name: law.stream_id for law in LAWS}
#: which members of a probability map share a germ: one per sample for the whole map, or one per member
GERM_SHARING = ("shared", "per_point")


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


def ratio_dispersion(modal_damping_diag: np.ndarray, omega: np.ndarray, delta: float, samples: int, seed: int,
                     law: str, dispersion_index: int) -> tuple[np.ndarray, np.ndarray, dict]:
    """The damping ratios of ``samples`` random modal damping matrices of one law and dispersion (Sec. 5.4.1).

    Sample ``k`` draws its germ from the stream ``(seed, dispersion, law, dispersion_index, k)``.  Returns
    the ratios ``xi_rnd`` (samples x modes, Eq. 5.5), each mode's largest relative error over the samples
    against the deterministic ratio ``c / (2 omega)``, and a summary: the largest and the median of those
    errors, and the coefficient of variation of ``xi_rnd / xi`` observed (root mean of the modes'
    variances) beside the one the germ's law predicts, ``delta sqrt(2 / (m + 1))``.
    """
    c, om = np.asarray(modal_damping_diag, dtype=float), np.asarray(omega, dtype=float)
    m = om.size
    xi_det = c / (2 * om)
    G = np.stack([germ(m, delta, sample_rng(seed, PURPOSE["dispersion"], DAMPING_ID[law], dispersion_index, k))
                  for k in range(samples)])
    xi = damping_ratio_from_diagonal(random_modal_damping(c, G), om)
    err = np.max(np.abs(xi_det - xi) / xi_det, axis=0)
    summary = {
        "max_error_over_modes": float(err.max()),
        "median_max_error": float(np.median(err)),
        "predicted_cv": delta * np.sqrt(2.0 / (m + 1)),
        "observed_cv": float(np.sqrt(np.mean(np.var(xi / xi_det, axis=0, ddof=1)))),
    }
    return xi, err, summary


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


#: The three responses of an FRF band (Sec. 5.4.2): the diagonal of the random modal damping
#: (decoupled modal equations), the full matrix solved exactly, and the full matrix with the
#: decoupling of Bellos and Inman.
FRF_KINDS = ("prop", "nonprop", "nonprop_bellos_inman")


#: Points of the adaptive FRF grid across each mode's half-power band ``[f_i (1 - xi_i), f_i (1 + xi_i)]``,
#: its edges and its centre included (:func:`frf_frequency_grid`).
HALF_POWER_POINTS = 5


def frf_frequency_grid(omega_n: np.ndarray, f_range: tuple[float, float], n: int, xi=None,
                       points_per_band: int = HALF_POWER_POINTS) -> np.ndarray:
    """An even grid of ``n`` frequencies over ``f_range`` (Hz) plus every natural frequency inside it and, with the
    damping ratios ``xi`` of the modes, ``points_per_band`` points evenly across each one's half-power band.

    The lightly damped peaks (half-power widths 2 xi f down to 0.4 mHz) would otherwise fall between the grid
    points, or show as one point each: the band's shape, where the damping sets the response, needs points
    across it.  ``omega_n`` in rad/s; returns sorted unique frequencies in Hz.
    """
    f0, f1 = f_range
    fn = np.asarray(omega_n) / (2 * np.pi)
    inside = (fn >= f0) & (fn <= f1)
    grid = np.union1d(np.linspace(f0, f1, int(n)), fn[inside])
    if xi is None:
        return grid
    xi = np.broadcast_to(np.asarray(xi, float), fn.shape)[inside]
    across = (fn[inside, None] * (1.0 + xi[:, None] * np.linspace(-1.0, 1.0, int(points_per_band))[None, :])).ravel()
    return np.union1d(grid, across[(across >= f0) & (across <= f1)])


@dataclass
class FrfEnvelopes:
    """Envelopes of the response amplitude over the samples of the random damping (Figs. 5.19-5.21).

    Attributes
    ----------
    frequency_hz : ndarray
        Excitation frequencies (Hz).
    deterministic : dict
        Law -> ``|v|`` with the deterministic modal damping.
    band : dict
        ``(law, delta, kind)`` -> (minimum, maximum) of ``|v|`` over the samples, ``kind`` in
        :data:`FRF_KINDS`.
    summary : dict
        ``"<law>/<delta>"`` -> ``bellos_inman_max_relative_error`` (largest relative error of the
        Bellos-Inman response against the exact one, over samples and frequencies) and
        ``nonprop_vs_prop_max_band_gap`` (largest relative distance of the upper edges).
    natural_frequency_hz : ndarray or None
        The natural frequencies inside the interval, each a point of the grid (None: not given).
    """

    frequency_hz: np.ndarray
    deterministic: dict[str, np.ndarray]
    band: dict[tuple[str, float, str], tuple[np.ndarray, np.ndarray]]
    summary: dict[str, dict[str, float]]
    natural_frequency_hz: np.ndarray | None = None

    def arrays(self) -> dict[str, np.ndarray]:
        """The arrays as ``frf_bands.npz`` stores them (:class:`drillstring.results.records.FrfBandFile`):
        ``frequency_hz``, ``<law>/deterministic`` and ``<law>/<delta>/<kind>/min|max``."""
        from .results.records import FrfBandFile

        return FrfBandFile.from_bands(self.frequency_hz, self.deterministic, self.band, {}).arrays


def frf_envelopes(omega_n: np.ndarray, modal_damping: dict[str, np.ndarray], unit_force: np.ndarray,
                  phi_obs: np.ndarray, frequency_hz: np.ndarray, dispersions, samples: int, seed: int) -> FrfEnvelopes:
    """Min-max envelopes of ``|phi_obs . eta(w)|`` over random modal damping (Eq. 4.20), per law and dispersion.

    Parameters
    ----------
    omega_n : (m,) natural frequencies (rad/s).
    modal_damping : dict
        Law -> deterministic modal damping, its diagonal ``(m,)`` ``2 xi_i omega_i``.
    unit_force : (m,)
        Modal force per unit ``w^2`` (the unbalance force grows with the square of the speed).
    phi_obs : (m,)
        The modes at the observed DOF.
    frequency_hz : (n_f,) excitation frequencies (Hz).
    dispersions : sequence of float
        The dispersions delta.
    samples : int
        Samples N per law and dispersion; sample ``k`` of dispersion number ``i`` of law ``law`` uses
        ``sample_rng(seed, PURPOSE["frf"], DAMPING_ID[law], i, k)``.
    seed : int

    Returns
    -------
    FrfEnvelopes
    """
    om = np.asarray(omega_n)
    m = om.size
    w = 2 * np.pi * np.asarray(frequency_hz)
    F = (w[:, None] ** 2) * np.asarray(unit_force)[None, :]  # (n_f, m) modal force
    deterministic, band, summary = {}, {}, {}
    for name, c in modal_damping.items():
        det = frf_exact(om, np.diag(c), F, w)
        deterministic[name] = np.abs(det @ phi_obs)
        for idelta, delta in enumerate(dispersions):
            # one sample at a time: the working memory is that of one sample's (n_f, m) responses,
            # whatever the numbers of samples and frequencies
            env = {k: (np.full(w.size, np.inf), np.full(w.size, -np.inf)) for k in FRF_KINDS}
            bi_err = 0.0
            for k in range(samples):
                C = random_modal_damping(c, germ(m, delta, sample_rng(seed, PURPOSE["frf"], DAMPING_ID[name], idelta, k)))
                Cd = np.diagonal(C)[None, :]  # diagonal only: the modal equations decouple
                resp = {
                    "prop": np.abs((F / (om**2 - w[:, None] ** 2 + 1j * w[:, None] * Cd)) @ phi_obs),
                    "nonprop": np.abs(frf_exact(om, C, F, w) @ phi_obs),
                    "nonprop_bellos_inman": np.abs(frf_bellos_inman(om, C, F, w) @ phi_obs),
                }
                for key, v in resp.items():
                    lo, hi = env[key]
                    np.minimum(lo, v, out=lo)
                    np.maximum(hi, v, out=hi)
                err = np.abs(resp["nonprop_bellos_inman"] - resp["nonprop"]) / np.maximum(resp["nonprop"], 1e-30)
                bi_err = max(bi_err, float(err.max()))
            for key, edges in env.items():
                band[name, delta, key] = edges
            summary[f"{name}/{delta:g}"] = {
                "bellos_inman_max_relative_error": bi_err,
                "nonprop_vs_prop_max_band_gap": float(np.max(np.abs(env["nonprop"][1] - env["prop"][1]) / env["prop"][1])),
            }
    return FrfEnvelopes(frequency_hz=np.asarray(frequency_hz), deterministic=deterministic, band=band, summary=summary)


def unbalance_frf_bands(model, laws, dispersions, samples: int, seed: int, frequency_range: tuple[float, float],
                        frequencies: int) -> FrfEnvelopes:
    """The FRF bands of Sec. 5.4.2: one lateral plane of ``model`` under the unbalance of the BHA.

    One plane (v, theta_z) of the reduced model, no torsion, no impact; excitation = the BHA
    unbalance at speed w, ``F(w) = w^2 int N_v^T rho A e exp(j alpha_0) dx``; response at the
    observation node.  ``model`` is a reduced :class:`drillstring.timedomain.TimeDomainModel`;
    the frequencies are :func:`frf_frequency_grid` of its ``y`` modes with the smallest damping ratio of the
    laws at each mode (the narrowest half-power band, which lies inside the others: every law gets
    :data:`HALF_POWER_POINTS` across each band), and the envelopes :func:`frf_envelopes` of each law's modal
    damping.
    """
    from .fem import DOF_PER_NODE

    fam = model.families["y"]
    damping = {name: model.lateral_modal_damping(name) for name in laws}
    xi = np.min([c / (2 * fam.omega) for c in damping.values()], axis=0)
    freqs = frf_frequency_grid(fam.omega, frequency_range, frequencies, xi=xi)
    f_y = model.unbalance_load()["y"][model.family_all["y"]]  # y-plane unbalance force per unit w^2
    obs_row = int(np.flatnonzero(model.family_all["y"] == DOF_PER_NODE * model.obs_node)[0])
    env = frf_envelopes(fam.omega, damping, f_y @ fam.P, fam.P[obs_row], freqs, dispersions, samples, seed)
    f_n = fam.omega / (2 * np.pi)
    env.natural_frequency_hz = f_n[(f_n >= frequency_range[0]) & (f_n <= frequency_range[1])]
    return env


Z95 = 1.959963984540054  # the normal quantile of a two-sided 95 % interval


def wilson_interval(k, n, z: float = Z95):
    """95 % Wilson score interval of a binomial proportion k / n (arrays allowed)."""
    k = np.asarray(k, dtype=float)
    n = np.asarray(n, dtype=float)
    with np.errstate(invalid="ignore", divide="ignore"):
        p = k / n
        den = 1.0 + z**2 / n
        centre = (p + z**2 / (2 * n)) / den
        half = z * np.sqrt(p * (1 - p) / n + z**2 / (4 * n**2)) / den
    return centre - half, centre + half
