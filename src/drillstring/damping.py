"""Deterministic damping models (chapter 4).

``C = C_T + C_L`` (Eq. 4.1).  The torsional part is Rayleigh damping
``C_T = b1 M_T + b2 K_T`` (Eq. 4.2, Table 5.1).  The lateral part follows one of
three damping-ratio laws fitted to Table 4.1 in dimensionless frequency
``w* = w / w_1`` (Eq. 4.3):

1. ``rayleigh``:   xi = (b1*/w* + b2* w*) / 2                 (Eq. 4.4)
2. ``adapted``:    xi = (beta1*/w* + beta2* sqrt(w*)) / 2     (Eq. 4.8)
3. ``polynomial``: xi = sum_{n=0}^{k} c_n* w*^(2n-1)          (Eq. 4.12), without the second and
   third points of Table 4.1 (Sec. 4.1).

Models 1 and 2 are least-squares fits to all six points with positive constants (Sec. 4.1:
b_L, beta in R+), solved as non-negative least squares; on Table 4.1 the constraint is not active,
so they equal the unconstrained fits.  Model 3 is *interpolated* through the kept points
(``damping.polynomial_fit: interpolate``, the default): k + 1 coefficients for k + 1 points, signed,
which the text allows "assuming a finite range of damped frequencies".  Because a signed law can
turn negative, every consumer that builds damping for a set of modes goes through
:meth:`DampingModel.modal_damping`, which refuses a law that is not positive on all of them.
``polynomial_fit: nonnegative`` keeps the former non-negative least-squares fit (c2* = c3* = 0 on
Table 4.1, a Rayleigh law; ``config/variants/polynomial_nonnegative.yaml``).

The laws are made dimensional with the first lateral natural frequency of this
model (Eqs. 4.5, 4.9, 4.13) and turned into matrices spectrally (docs/model_notes.md
row 5): with ``Phi^T M Phi = I``, ``C_L = M Phi diag(2 xi(w_i) w_i) Phi^T M``.
This is exact for any xi(w); in the modal base the damping is ``diag(2 xi_i w_i)``.

Each law is declared once, in :data:`LAWS` (:class:`DampingLaw`: name, stream id, exponents, coefficient
names, label, styles); a new law is one more declaration there plus its settings in the model file.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Mapping

import numpy as np

from .errors import ConfigError

if TYPE_CHECKING:  # annotations only: the parameter files' schemas read the laws' names from here
    from .config import ModelParameters

__all__ = ["LAWS", "MODELS", "POLYNOMIAL_FITS", "DampingLaw", "law", "DampingFit", "fit_damping", "fit_all",
           "DampingModel", "damping_model", "lateral_damping_matrix", "torsional_damping_matrix", "modal_damping"]


@dataclass(frozen=True)
class DampingLaw:
    """One lateral damping-ratio law, declared once in :data:`LAWS`: what fits it, names it, seeds its random
    streams and draws it reads it from here (the parameter files' schemas, the command line, the workflow's
    rules, the plots and the notebooks).

    The law is ``xi(w*) = factor * sum_k c_k* w*^e_k`` in ``w* = w / w_1`` (Eq. 4.3), its coefficients
    ``c_k*`` fitted to Table 4.1 (:func:`fit_damping`).
    """

    name: str  # in the parameter files, on the command line, in the result files
    stream_id: int  # its key in the random streams (drillstring.stochastic.sample_rng): for good, never reused
    number: int  # chapter 4's number: the law C_L<number>
    title: str  # its name in words
    equation: str  # the dimensionless law in the text
    factor: float
    exponents: tuple[float, ...] | None  # the e_k; None: the odd powers 2n - 1, n = 0..damping.<settings>_order
    coefficients: tuple[str, ...] | str  # names of the c_k*; a str is a pattern of n
    dimensional: tuple[str, ...] | str  # names of the dimensional constants (Eqs. 4.5, 4.9, 4.13); a str: of n
    # prefix of the damping.* settings that shape it (order, dropped points, fit); None: its exponents, all
    # points of Table 4.1 and a non-negative least-squares fit
    settings: str | None = None
    style: Mapping = field(default_factory=dict)  # its lines in the time-history figures (matplotlib keywords)
    line: str = "-"  # its curves in the figures of the laws (Figs. 4.1, 5.10)
    marker: str = "o"  # its values at the natural frequencies (Fig. 5.10)

    @property
    def label(self) -> str:
        """The legend of every figure, e.g. ``$C_{L_1}$ Rayleigh``."""
        return rf"$C_{{L_{self.number}}}$ {self.title}"

    def exponents_for(self, order: int) -> np.ndarray:
        """The e_k, with ``order`` the polynomial order where the law has no fixed exponents."""
        if self.exponents is not None:
            return np.array(self.exponents, dtype=float)
        return 2.0 * np.arange(order + 1) - 1.0

    def names(self, pattern: tuple[str, ...] | str, terms: int) -> list[str]:
        """``pattern`` (:attr:`coefficients` or :attr:`dimensional`) for ``terms`` terms."""
        return list(pattern) if not isinstance(pattern, str) else [pattern.format(n=n) for n in range(terms)]


#: The lateral laws of chapter 4, in its order.  A new law is one more entry here (with a new stream_id)
#: plus its settings in the model file; the declared ids keep every other law's random streams.
LAWS = (
    DampingLaw("rayleigh", stream_id=0, number=1, title="Rayleigh", equation="Eq. 4.4", factor=0.5,
               exponents=(-1.0, 1.0), coefficients=("b1*", "b2*"), dimensional=("b_L1", "b_L2"),
               style={"color": "C0", "ls": "-", "lw": 1.2}, line="-", marker="o"),
    DampingLaw("adapted", stream_id=1, number=2, title="adapted Rayleigh", equation="Eq. 4.8", factor=0.5,
               exponents=(-1.0, 0.5), coefficients=("beta1*", "beta2*"), dimensional=("beta_1", "beta_2"),
               style={"color": "C1", "ls": "--", "lw": 1.1}, line="--", marker="s"),
    DampingLaw("polynomial", stream_id=2, number=3, title="polynomial", equation="Eq. 4.12", factor=1.0,
               exponents=None, coefficients="c{n}*", dimensional="c_{n}", settings="polynomial",
               style={"color": "k", "ls": ":", "lw": 1.4}, line="-.", marker="^"),
)
MODELS = tuple(declared.name for declared in LAWS)  # the laws' names, in chapter 4's order


def law(name: str) -> DampingLaw:
    """The declared law called ``name``."""
    for declared in LAWS:
        if declared.name == name:
            return declared
    raise ConfigError(f"damping = {name!r}: unknown; allowed models are {[d.name for d in LAWS]}")


def _design(model: str, wstar: np.ndarray, order: int) -> tuple[np.ndarray, list[str], np.ndarray]:
    """Columns of the linear least-squares problem xi = A c, the coefficient names and exponents."""
    declared = law(model)
    exps = declared.exponents_for(order)
    A = declared.factor * wstar[:, None] ** exps
    return A, declared.names(declared.coefficients, exps.size), exps


@dataclass(frozen=True)
class DampingFit:
    """A damping-ratio law fitted in dimensionless frequency.

    ``coefficients`` multiply ``factor * w*^exponents`` (:attr:`DampingLaw.factor`: 1/2 for the two
    Rayleigh-type laws, 1 for the polynomial).
    """

    model: str
    names: tuple[str, ...]
    coefficients: np.ndarray
    exponents: np.ndarray
    factor: float
    used_points: np.ndarray  # 0-based indices of Table 4.1 used in the fit
    residual_norm: float  # ||A c - xi|| over the used points (damping ratio, not %)

    def ratio(self, wstar) -> np.ndarray:
        """Damping ratio xi(w*) (dimensionless)."""
        w = np.asarray(wstar, dtype=float)
        return self.factor * np.sum(self.coefficients * w[..., None] ** self.exponents, axis=-1)

    def max_abs_residual(self, wstar, xi) -> float:
        return float(np.max(np.abs(self.ratio(wstar) - xi)))


def reference_points(params: ModelParameters) -> tuple[np.ndarray, np.ndarray]:
    """Table 4.1 as (w*, xi) with xi as a fraction."""
    d = params.damping
    f = np.asarray(d["reference_frequency"], dtype=float)
    xi = np.asarray(d["reference_damping_ratio"], dtype=float) / 100.0
    return f / f[0], xi


POLYNOMIAL_FITS = ("interpolate", "nonnegative")


def fit_damping(params: ModelParameters, model: str) -> DampingFit:
    """Fit one law to Table 4.1 (dimensionless): see the module docstring for each model's rule."""
    import scipy.optimize

    declared = law(model)
    wstar, xi = reference_points(params)
    used = np.arange(wstar.size)
    method, order = "nonnegative", 0
    if declared.settings is not None:
        key = declared.settings
        order = int(params.damping[f"{key}_order"])
        dropped = np.asarray(params.damping[f"{key}_dropped_points"], dtype=int) - 1
        used = np.setdiff1d(used, dropped)
        method = params.damping[f"{key}_fit"]
        if method not in POLYNOMIAL_FITS:
            raise ConfigError(f"damping.{key}_fit = {method!r}: unknown; allowed are {list(POLYNOMIAL_FITS)}")
        if method == "interpolate" and used.size != order + 1:
            raise ConfigError(
                f"damping.{key}_order = {order} with {used.size} kept points of Table 4.1: an interpolation "
                f"needs order + 1 = {order + 1} points (drop points with damping.{key}_dropped_points, or use "
                f"damping.{key}_fit = 'nonnegative')")
    A, names, exps = _design(model, wstar[used], order)
    # Scale columns so the problem is well conditioned (w*^5 reaches 6e7).
    scale = np.max(np.abs(A), axis=0)
    if method == "interpolate":
        c = np.linalg.solve(A / scale, xi[used]) / scale
    else:
        c_scaled, _ = scipy.optimize.nnls(A / scale, xi[used])
        c = c_scaled / scale
    return DampingFit(model, tuple(names), c, exps, declared.factor, used, float(np.linalg.norm(A @ c - xi[used])))


def fit_all(params: ModelParameters) -> dict[str, DampingFit]:
    return {m: fit_damping(params, m) for m in MODELS}


@dataclass(frozen=True)
class DampingModel:
    """A lateral damping law made dimensional with the first lateral frequency ``omega_1``."""

    fit: DampingFit
    omega_1: float  # rad/s

    @property
    def name(self) -> str:
        return self.fit.model

    def ratio(self, omega) -> np.ndarray:
        """xi(omega) with omega in rad/s."""
        return self.fit.ratio(np.asarray(omega, dtype=float) / self.omega_1)

    def modal_damping(self, omega, where: str = "the model") -> np.ndarray:
        """``2 xi(w_i) w_i`` (1/s) of the modes ``omega`` (rad/s), refusing a law not positive on all of them.

        A signed law (model 3 interpolated) is only admissible on a finite range of frequencies
        (Sec. 4.1); this is the check that the range covers every mode a model keeps.  Nothing is clipped.
        """
        om = np.asarray(omega, dtype=float)
        xi = self.ratio(om)
        bad = ~(xi > 0)
        if np.any(bad):
            f = om[bad] / (2 * np.pi)
            raise ConfigError(
                f"damping = {self.name!r}: the damping ratio is not positive on {int(bad.sum())} of the {om.size} "
                f"modes of {where}, between {f.min():.4g} and {f.max():.4g} Hz (w* = {f.min() * 2 * np.pi / self.omega_1:.4g}"
                f" to {f.max() * 2 * np.pi / self.omega_1:.4g}; smallest xi = {xi[bad].min():.3g}); a law must be "
                f"positive on every mode it damps: change damping.polynomial_* or keep fewer modes")
        return modal_damping(om, xi)

    @property
    def dimensional_coefficients(self) -> dict[str, float]:
        """Eqs. 4.5, 4.9, 4.13: b_L1 (1/s), b_L2 (s); beta1 (1/s), beta2 (s^1/2); c_n (s^(2n-1))."""
        c, e, w1 = self.fit.coefficients, self.fit.exponents, self.omega_1
        # xi = factor * sum c* (w/w1)^e = factor * sum (c* w1^-e) w^e;  2 xi w = 2 factor sum c w^(e+1)
        dim = c * w1 ** (-e)
        declared = law(self.name)
        return dict(zip(declared.names(declared.dimensional, dim.size), (float(v) for v in dim)))


def damping_model(params: ModelParameters, model: str, omega_1: float) -> DampingModel:
    law(model)  # an unknown name stops here, before omega_1 is judged
    if not omega_1 > 0:
        raise ConfigError(f"omega_1 = {omega_1!r}: the first lateral frequency must be > 0 rad/s")
    return DampingModel(fit_damping(params, model), float(omega_1))


def modal_damping(omega: np.ndarray, ratio: np.ndarray) -> np.ndarray:
    """Diagonal of the modal damping matrix, ``2 xi_i omega_i`` (1/s)."""
    return 2.0 * np.asarray(ratio) * np.asarray(omega)


def lateral_damping_matrix(M: np.ndarray, shapes: np.ndarray, omega: np.ndarray, model: DampingModel) -> np.ndarray:
    """Spectral damping ``M Phi diag(2 xi w) Phi^T M`` of one lateral family (docs/model_notes.md row 5).

    ``shapes`` must hold all modes of the family, mass normalised on ``M``.
    """
    MPhi = M @ shapes
    return (MPhi * model.modal_damping(omega, "a lateral family of the full model")) @ MPhi.T


def rayleigh_damping_matrix(M, K, model: DampingModel):
    """``C_L = b_L1 M + b_L2 K`` (Eq. 4.6) of one lateral family, sparse when ``M`` and ``K`` are.

    With every mode of the family kept this is :func:`lateral_damping_matrix` for the Rayleigh law
    (``2 xi w = b_L1 + b_L2 w^2`` and ``Phi^T M Phi = I``), but banded instead of dense.
    """
    if model.name != "rayleigh":
        raise ConfigError(f"damping = {model.name!r}: b_L1 M + b_L2 K is the Rayleigh law's matrix only; "
                          f"the other laws are spectral (lateral_damping_matrix)")
    c = model.dimensional_coefficients
    return c["b_L1"] * M + c["b_L2"] * K


def torsional_damping_matrix(M_T, K_T, params: ModelParameters):
    """``C_T = b1 M_T + b2 K_T`` (Eq. 4.2)."""
    return params.damping["torsional_b1"] * M_T + params.damping["torsional_b2"] * K_T


def torsional_modal_damping(omega, params: ModelParameters) -> np.ndarray:
    """Diagonal ``b1 + b2 w^2`` (1/s) of ``Phi^T C_T Phi`` for mass-normalised torsional modes ``omega``
    (rad/s): :func:`torsional_damping_matrix` in modal coordinates."""
    return params.damping["torsional_b1"] + params.damping["torsional_b2"] * np.asarray(omega) ** 2


def fit_report(params: ModelParameters, omega_1: float, omega_modes) -> dict[str, dict]:
    """Every lateral law made dimensional with ``omega_1`` (rad/s), law by law: its dimensionless and
    dimensional coefficients, the points of Table 4.1 it uses (1-based), its residual norm, its largest
    residual on the used points, and its ratio at the natural frequencies ``omega_modes`` (rad/s)."""
    wstar, xi = reference_points(params)
    report = {}
    for name in MODELS:
        dm = damping_model(params, name, omega_1)
        used = dm.fit.used_points
        report[name] = {
            "dimensionless": dict(zip(dm.fit.names, dm.fit.coefficients.tolist())),
            "dimensional": dm.dimensional_coefficients,
            "used_points": (used + 1).tolist(),
            "residual_norm": dm.fit.residual_norm,
            "max_abs_residual_used": float(np.max(np.abs(dm.fit.ratio(wstar[used]) - xi[used]))),
            "ratio_at_modes": dm.ratio(omega_modes).tolist(),
        }
    return report
