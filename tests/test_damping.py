"""Damping laws fitted to Table 4.1 and their spectral matrices (chapter 4, docs/model_notes.md row 5)."""

from __future__ import annotations

import numpy as np
import pytest
import scipy.optimize
import scipy.sparse

from conftest import FREQ_HZ_TABLE, WSTAR_TABLE, XI_PERCENT_TABLE
from drillstring import ConfigError, load_model
from drillstring.damping import (
    MODELS,
    damping_model,
    fit_damping,
    lateral_damping_matrix,
    modal_damping,
    rayleigh_damping_matrix,
    reference_points,
    torsional_damping_matrix,
)

XI = XI_PERCENT_TABLE / 100.0
WSTAR = FREQ_HZ_TABLE / FREQ_HZ_TABLE[0]


def law(model, coefficients, w):
    """The laws typed from the text: Eqs. 4.4, 4.8, 4.12."""
    w = np.asarray(w, dtype=float)
    c = np.asarray(coefficients)
    if model == "rayleigh":
        return 0.5 * (c[0] / w + c[1] * w)
    if model == "adapted":
        return 0.5 * (c[0] / w + c[1] * np.sqrt(w))
    return sum(cn * w ** (2 * n - 1) for n, cn in enumerate(c))


def design(model, w, order=3):
    if model == "rayleigh":
        return 0.5 * np.column_stack([1 / w, w])
    if model == "adapted":
        return 0.5 * np.column_stack([1 / w, np.sqrt(w)])
    return np.column_stack([w ** (2 * n - 1) for n in range(order + 1)])


USED = {"rayleigh": [0, 1, 2, 3, 4, 5], "adapted": [0, 1, 2, 3, 4, 5], "polynomial": [0, 3, 4, 5]}


# ------------------------------------------------------------------ Table 4.1
def test_reference_points_are_table_4_1(params):
    wstar, xi = reference_points(params)
    np.testing.assert_allclose(xi, XI, rtol=1e-14)
    # the printed omega* column, to its two decimals
    np.testing.assert_allclose(wstar, WSTAR_TABLE, atol=0.005 + 1e-12)


@pytest.mark.parametrize("model", MODELS)
def test_fit_reproduces_table_within_its_residual(params, model):
    fit = fit_damping(params, model)
    used = USED[model]
    np.testing.assert_array_equal(fit.used_points, used)
    xi_fit = law(model, fit.coefficients, WSTAR[used])
    residual = np.linalg.norm(xi_fit - XI[used])
    assert fit.residual_norm == pytest.approx(residual, rel=1e-9, abs=1e-15)
    # the library's own evaluation agrees with the typed law
    np.testing.assert_allclose(fit.ratio(WSTAR[used]), xi_fit, rtol=1e-12)


def test_adapted_law_fits_better_than_rayleigh(params):
    """Sec. 4.1: the adapted law was proposed "to better adjust the damping ratio data"."""
    ray, ada = fit_damping(params, "rayleigh"), fit_damping(params, "adapted")
    assert ada.residual_norm < 0.5 * ray.residual_norm


def test_polynomial_interpolation_of_points_1_4_5_6_needs_a_negative_coefficient():
    """Four odd powers through four points interpolate exactly, but only with c2* < 0.

    So the non-negative fit (c_n >= 0, the variant polynomial_nonnegative) cannot pass through the kept points
    and its residual is > 0: any c1 w + c2 w^3 + c3 w^5 with c >= 0 grows at least
    linearly from the origin, while the data stay flat between w* = 15.7 and 35.8.
    """
    used = USED["polynomial"]
    c = np.linalg.solve(design("polynomial", WSTAR[used]), XI[used])
    assert c[2] < 0
    np.testing.assert_allclose(law("polynomial", c, WSTAR[used]), XI[used], rtol=1e-10)


@pytest.mark.parametrize("model", MODELS)
def test_fit_coefficients_non_negative_and_kkt(params, params_nonnegative, model):
    """NNLS optimality (KKT): c >= 0, gradient = 0 on free, >= 0 on active coefficients (model 3: its
    non-negative variant)."""
    fit = fit_damping(params_nonnegative if model == "polynomial" else params, model)
    c = fit.coefficients
    assert np.all(c >= 0)
    A = design(model, WSTAR[USED[model]])
    grad = A.T @ (A @ c - XI[USED[model]])
    scale = np.abs(A).max(axis=0) * np.linalg.norm(XI)
    free = c > 0
    assert np.all(np.abs(grad[free]) <= 1e-8 * scale[free])
    assert np.all(grad[~free] >= -1e-8 * scale[~free])
    # the fit is positive everywhere, as the text requires
    w = np.geomspace(0.1, 1000, 200)
    assert np.all(law(model, c, w) > 0)


@pytest.mark.parametrize("model", MODELS)
def test_fit_agrees_with_bounded_lsq(params, params_nonnegative, model):
    """Independent solver: scipy.optimize.lsq_linear with bounds (0, inf) (model 3: its non-negative variant)."""
    fit = fit_damping(params_nonnegative if model == "polynomial" else params, model)
    A = design(model, WSTAR[USED[model]])
    s = np.abs(A).max(axis=0)
    ref = scipy.optimize.lsq_linear(A / s, XI[USED[model]], bounds=(0, np.inf), method="bvls", tol=1e-14)
    coef = ref.x / s
    np.testing.assert_allclose(fit.coefficients, coef, rtol=1e-6, atol=1e-12 / s.max())
    assert fit.residual_norm == pytest.approx(np.linalg.norm(A @ coef - XI[USED[model]]), rel=1e-8)


def test_polynomial_fit_uses_points_1_4_5_6_only(params, document):
    fit = fit_damping(params, "polynomial")
    np.testing.assert_array_equal(fit.used_points, [0, 3, 4, 5])
    assert fit.names == ("c0*", "c1*", "c2*", "c3*")
    # changing a dropped point (2 or 3) must not change the fit; changing a used one must
    for j, changes in ((1, False), (2, False), (3, True)):
        doc = {**document}
        doc["damping"] = {k: dict(v) for k, v in document["damping"].items()}
        xi = list(document["damping"]["reference_damping_ratio"]["value"])
        xi[j] *= 3.0
        doc["damping"]["reference_damping_ratio"]["value"] = xi
        other = fit_damping(load_model(doc), "polynomial")
        assert (not np.allclose(other.coefficients, fit.coefficients, rtol=1e-9, atol=0)) == changes, j


def test_adapted_law_damps_less_at_high_frequency(params):
    """Sec. 4.1: the adapted law gives smaller ratios at high frequency than Rayleigh."""
    ray, ada = fit_damping(params, "rayleigh"), fit_damping(params, "adapted")
    for w in (35.77, 100.0, 1000.0):
        assert law("adapted", ada.coefficients, w) < law("rayleigh", ray.coefficients, w)


# ------------------------------------------------------------------ dimensional laws
@pytest.mark.parametrize("model", MODELS)
def test_dimensional_coefficients(params, model):
    omega_1 = 2 * np.pi * 0.05
    dm = damping_model(params, model, omega_1)
    c = dm.fit.coefficients
    d = dm.dimensional_coefficients
    w = np.geomspace(0.1, 100, 50)
    if model == "rayleigh":  # Eq. 4.5
        assert d["b_L1"] == pytest.approx(c[0] * omega_1) and d["b_L2"] == pytest.approx(c[1] / omega_1)
        xi = 0.5 * (d["b_L1"] / w + d["b_L2"] * w)
    elif model == "adapted":  # Eq. 4.9
        assert d["beta_1"] == pytest.approx(c[0] * omega_1)
        assert d["beta_2"] == pytest.approx(c[1] / np.sqrt(omega_1))
        xi = 0.5 * (d["beta_1"] / w + d["beta_2"] * np.sqrt(w))
    else:  # Eq. 4.13
        for n in range(c.size):
            assert d[f"c_{n}"] == pytest.approx(c[n] / omega_1 ** (2 * n - 1))
        xi = sum(d[f"c_{n}"] * w ** (2 * n - 1) for n in range(c.size))
    np.testing.assert_allclose(dm.ratio(w), xi, rtol=1e-12)
    # at the first frequency the dimensional law is the dimensionless one at w* = 1
    assert dm.ratio(omega_1) == pytest.approx(law(model, c, 1.0), rel=1e-12)


def test_damping_model_errors(params):
    with pytest.raises(ConfigError, match=r"damping = 'viscous': unknown; allowed models are \['rayleigh'"):
        damping_model(params, "viscous", 1.0)
    with pytest.raises(ConfigError, match=r"omega_1 = 0\.0: the first lateral frequency must be > 0"):
        damping_model(params, "rayleigh", 0.0)
    with pytest.raises(ConfigError, match="unknown"):
        fit_damping(params, "viscous")


# ------------------------------------------------------------------ spectral matrices
@pytest.fixture(scope="module")
def lateral_y(model_n, modes_n):
    fm = modes_n.families["y"]
    return model_n.block(model_n.M, "y"), model_n.block(model_n.K, "y"), fm.shapes, fm.omega


@pytest.mark.parametrize("model", MODELS)
def test_spectral_damping_reproduces_the_ratio_law(params, lateral_y, model):
    M, _, phi, omega = lateral_y
    dm = damping_model(params, model, omega[0])
    C = lateral_damping_matrix(M, phi, omega, dm)
    xi = law(model, dm.fit.coefficients, omega / omega[0])  # typed law, dimensionless frequency
    target = 2 * xi * omega
    modal = phi.T @ C @ phi
    np.testing.assert_allclose(np.diag(modal), target, rtol=1e-10)
    assert np.abs(modal - np.diag(np.diag(modal))).max() < 1e-10 * target.max()
    np.testing.assert_allclose(modal_damping(omega, xi), target, rtol=1e-15)
    # symmetric, positive semi-definite
    assert np.abs(C - C.T).max() <= 1e-13 * np.abs(C).max()
    lam = np.linalg.eigvalsh(0.5 * (C + C.T))
    assert lam.min() >= -1e-10 * lam.max()


def test_spectral_rayleigh_equals_bl1_m_plus_bl2_k(params, lateral_y):
    """Second computation of C_L1 = b_L1 M + b_L2 K (Eq. 4.6) with an independent fit."""
    M, K, phi, omega = lateral_y
    A = design("rayleigh", WSTAR)
    b1s, b2s = scipy.optimize.lsq_linear(A, XI, bounds=(0, np.inf), method="bvls", tol=1e-15).x
    b_l1, b_l2 = b1s * omega[0], b2s / omega[0]  # Eq. 4.5
    dm = damping_model(params, "rayleigh", omega[0])
    C = lateral_damping_matrix(M, phi, omega, dm)
    ref = b_l1 * M + b_l2 * K
    assert np.linalg.norm(C - ref) <= 1e-8 * np.linalg.norm(ref)
    # the banded matrix the full time-domain model uses is the same one
    banded = rayleigh_damping_matrix(scipy.sparse.csr_matrix(M), scipy.sparse.csr_matrix(K), dm).toarray()
    assert np.linalg.norm(banded - ref) <= 1e-8 * np.linalg.norm(ref)
    with pytest.raises(ConfigError, match="Rayleigh law's matrix only"):
        rayleigh_damping_matrix(M, K, damping_model(params, "adapted", omega[0]))


def test_spectral_damping_needs_all_modes_for_rayleigh(params, lateral_y):
    """With half the modes C is only a projection: it no longer equals b_L1 M + b_L2 K."""
    M, K, phi, omega = lateral_y
    dm = damping_model(params, "rayleigh", omega[0])
    n = omega.size // 2
    C = lateral_damping_matrix(M, phi[:, :n], omega[:n], dm)
    d = dm.dimensional_coefficients
    ref = d["b_L1"] * M + d["b_L2"] * K
    assert np.linalg.norm(C - ref) > 0.1 * np.linalg.norm(ref)


def test_torsional_rayleigh_damping(params, model_n, modes_n):
    MT = model_n.block(model_n.M, "torsion")
    KT = model_n.block(model_n.K, "torsion")
    C = torsional_damping_matrix(MT, KT, params)
    fm = modes_n.families["torsion"]
    modal = fm.shapes.T @ C @ fm.shapes
    # Eq. 4.2 with Table 5.1: b1 = 0.35 1/s, b2 = 0.06 s, 2 xi w = b1 + b2 w^2
    np.testing.assert_allclose(np.diag(modal), 0.35 + 0.06 * fm.omega**2, rtol=1e-8)
    assert np.abs(modal - np.diag(np.diag(modal))).max() < 1e-8 * np.abs(np.diag(modal)).max()


# ------------------------------------------------------------------ model 3 as printed: the interpolant
def exact_interpolant():
    """Eq. 4.12 through points 1, 4, 5, 6 of Table 4.1 solved in exact rational arithmetic (sympy)."""
    import sympy as sp

    f = [sp.Rational(str(x)) for x in FREQ_HZ_TABLE]
    xi = [sp.Rational(str(x)) / 100 for x in XI_PERCENT_TABLE]
    rows = [[(f[j] / f[0]) ** (2 * n - 1) for n in range(4)] for j in USED["polynomial"]]
    sol = sp.Matrix(rows).LUsolve(sp.Matrix([xi[j] for j in USED["polynomial"]]))
    return np.array([float(v) for v in sol])


def test_polynomial_is_the_exact_interpolant(params):
    """Sec. 4.1: model 3 is *interpolated* through the kept points: exact there (to 1e-10), signed
    coefficients equal to an exact rational solution, c* = [3.704e-3, 2.959e-4, -3.140e-7, 1.381e-10]."""
    fit = fit_damping(params, "polynomial")
    used = USED["polynomial"]
    assert np.max(np.abs(fit.ratio(WSTAR[used]) - XI[used])) < 1e-10
    assert np.max(np.abs(law("polynomial", fit.coefficients, WSTAR[used]) - XI[used])) < 1e-10
    np.testing.assert_allclose(fit.coefficients, exact_interpolant(), rtol=1e-9)
    np.testing.assert_allclose(fit.coefficients, [3.704e-3, 2.959e-4, -3.140e-7, 1.381e-10], rtol=1e-3)
    assert fit.residual_norm < 1e-12


def test_polynomial_interpolant_positive_for_every_frequency(params):
    """xi = c0/w + w (c1 + c2 w^2 + c3 w^4): with c0, c1, c3 > 0 and c2^2 < 4 c1 c3 the quadratic in w^2
    has no real root, so xi > 0 for every w* > 0 (not only on a sampled range).  Its minimum, 0.21 % near
    w* = 3.6, and the over-damping above the data (1.9 % at w* = 50, 14.5 % at 70, 110 % at 100)."""
    c = fit_damping(params, "polynomial").coefficients
    assert c[0] > 0 and c[1] > 0 and c[3] > 0
    assert c[2] ** 2 < 4 * c[1] * c[3]
    w = np.geomspace(0.01, 1e4, 200001)
    xi = law("polynomial", c, w)
    assert xi.min() > 0
    assert xi.min() == pytest.approx(0.00208, rel=0.01) and w[np.argmin(xi)] == pytest.approx(3.6, rel=0.01)
    for wstar, expected in ((50, 0.0188), (70, 0.145), (100, 1.096)):
        assert law("polynomial", c, wstar) == pytest.approx(expected, rel=0.01)


@pytest.fixture(scope="module")
def params_nonnegative():
    from drillstring.config import config_dir

    return load_model(config_dir() / "variants" / "polynomial_nonnegative.yaml")


def test_nonnegative_variant_is_the_former_rayleigh_like_fit(params_nonnegative):
    """The variant keeps the former default: c_n >= 0 drives c2* and c3* to zero (a Rayleigh law)."""
    fit = fit_damping(params_nonnegative, "polynomial")
    assert fit.coefficients[2] == 0 and fit.coefficients[3] == 0
    assert fit.residual_norm > 1e-4  # it cannot pass through the points


def test_interpolation_needs_as_many_points_as_coefficients(document):
    doc = {**document, "damping": {k: dict(v) for k, v in document["damping"].items()}}
    doc["damping"]["polynomial_dropped_points"]["value"] = [2]
    with pytest.raises(ConfigError, match=r"damping.polynomial_order = 3 with 5 kept points .* needs order \+ 1 = 4"):
        fit_damping(load_model(doc), "polynomial")


def test_models_1_and_2_are_the_unconstrained_least_squares_fits(params):
    """Sec. 4.1 fits models 1 and 2 by least squares to all six points with positive constants: on
    Table 4.1 the bound is not active, so the non-negative fit equals the plain least-squares one."""
    for model in ("rayleigh", "adapted"):
        A = design(model, WSTAR)
        ref, *_ = np.linalg.lstsq(A, XI, rcond=None)
        assert np.all(ref > 0)
        np.testing.assert_allclose(fit_damping(params, model).coefficients, ref, rtol=1e-8)


def test_a_law_that_turns_negative_is_refused_on_the_modes_it_would_damp(document, params):
    """A signed interpolant is admissible only on a finite range of frequencies (Sec. 4.1): a law negative
    on some kept modes raises an error naming the law and the frequency range; nothing is clipped."""
    doc = {**document, "damping": {k: dict(v) for k, v in document["damping"].items()}}
    xi = list(document["damping"]["reference_damping_ratio"]["value"])
    xi[5] = 0.05  # the last point low: c3* < 0 and the law falls below zero above the data
    doc["damping"]["reference_damping_ratio"]["value"] = xi
    bad = load_model(doc)
    assert fit_damping(bad, "polynomial").coefficients[3] < 0
    omega_1 = 2 * np.pi * 0.05
    dm = damping_model(bad, "polynomial", omega_1)
    omega = omega_1 * np.geomspace(1, 200, 60)
    assert np.any(dm.ratio(omega) <= 0)
    with pytest.raises(ConfigError, match=r"damping = 'polynomial': the damping ratio is not positive on \d+ of the "
                                          r"60 modes of the test, between [\d.]+ and [\d.]+ Hz"):
        dm.modal_damping(omega, "the test")
    # the same law on the modes below its root is accepted
    ok = omega[dm.ratio(omega) > 0][:5]
    np.testing.assert_allclose(dm.modal_damping(ok), 2 * dm.ratio(ok) * ok)
    # and the default law passes on the same modes
    damping_model(params, "polynomial", omega_1).modal_damping(omega)


# ------------------------------------------------------------------ the laws as declarations
def test_the_declared_laws_keep_the_names_order_and_stream_ids_of_the_published_results():
    """The ids are those the order of chapter 4 gave the three laws, so every seeded stream (dispersion, FRF
    bands, probability maps) is the one of the results already computed; names and ids are unique."""
    import drillstring.damping as damping
    from drillstring.stochastic import DAMPING_ID

    assert damping.MODELS == ("rayleigh", "adapted", "polynomial")
    assert {d.name: d.stream_id for d in damping.LAWS} == {"rayleigh": 0, "adapted": 1, "polynomial": 2} == DAMPING_ID
    assert len({d.name for d in damping.LAWS}) == len({d.stream_id for d in damping.LAWS}) == len(damping.LAWS)
    assert [d.label for d in damping.LAWS] == [r"$C_{L_1}$ Rayleigh", r"$C_{L_2}$ adapted Rayleigh",
                                               r"$C_{L_3}$ polynomial"]


def test_a_new_law_is_one_declaration(params, monkeypatch):
    """A stiffness-proportional law xi = b2* w* / 2 declared in damping.LAWS alone: it is fitted to Table 4.1
    (the non-negative least squares of one column, in closed form), made dimensional under its declared
    name, accepted by a profile's schema and named among the allowed laws when a profile names an unknown
    one."""
    import copy

    import drillstring.damping as damping
    from drillstring.config import load_profile

    new = damping.DampingLaw("stiffness", stream_id=3, number=4, title="stiffness-proportional", equation="-",
                             factor=0.5, exponents=(1.0,), coefficients=("b2*",), dimensional=("b_L2",))
    monkeypatch.setattr(damping, "LAWS", damping.LAWS + (new,))
    fit = fit_damping(params, "stiffness")
    a = 0.5 * WSTAR
    assert fit.names == ("b2*",) and fit.coefficients[0] == pytest.approx(a @ XI / (a @ a), rel=1e-12)
    assert list(damping_model(params, "stiffness", 2.0).dimensional_coefficients) == ["b_L2"]
    doc = copy.deepcopy(load_profile("quick").document)
    doc["maps"]["damping_models"]["value"] = ["rayleigh", "stiffness"]
    assert load_profile(doc)["maps.damping_models"] == ["rayleigh", "stiffness"]
    doc["maps"]["damping_models"]["value"] = ["viscous"]
    with pytest.raises(ConfigError, match=r"maps\.damping_models\.value\[0\] = 'viscous'.*'stiffness'"):
        load_profile(doc)
