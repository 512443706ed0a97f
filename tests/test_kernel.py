"""The central-difference integrator's kernels against the plain loop of ``tests/reference_integrator.py``.

:class:`drillstring.integrator.CentralDifference` evaluates the forces of a reduced model without
geometric terms from the rows of the mode matrices they need ('restricted'), and any model from
the full state vectors ('general').  :func:`reference_integrator.simulate_reference` is the oracle
(full physical vectors every step).  The two compute the same sums in a different order, so:

* without wall contact, the signals agree to round-off: 1e-10 of the signal maximum;
* with wall contact, the impact stiffness amplifies round-off along the trajectory, so the contact
  flags and first-contact times must be identical and the signals agree to 1e-6 of their maximum.
"""

from __future__ import annotations

import numpy as np
import pytest

from drillstring import load_model
from drillstring.integrator import CentralDifference, run_settings, simulate
from drillstring.timedomain import TimeDomainModel
from reference_integrator import simulate_reference

WOB = 160.0e3
SIGNALS = ("bit_speed", "v_obs", "w_obs", "radial_ratio_max")
INDICES = ("steady_bit_speed_max", "steady_bit_speed_min", "steady_radial_ratio_max", "steady_radial_ratio_obs")
FLAGS = ("contact_any", "contact_steady", "contact_nodes_steady", "contact_observation", "diverged")

pytestmark = pytest.mark.usefixtures("one_blas_thread")


@pytest.fixture(scope="module")
def params():
    return load_model()


def _random_lateral_damping(model, B, seed=0):
    """Dense per-member modal damping as in the Monte Carlo (Sec. 4.2): sqrt(c) G sqrt(c), G SPD near I."""
    from drillstring.stochastic import germ, random_modal_damping

    c = model.lateral_modal_damping("rayleigh")
    rng = np.random.default_rng(seed)
    return random_modal_damping(c, np.stack([germ(c.size, 0.3, rng) for _ in range(B)]))


def assert_same(new, ref, rel, flags=True):
    """Signals and indicators within ``rel`` of their largest value (a bit speed: at least the top speed, the
    scale of its round-off, so that a bit still at rest is compared at that scale), flags identical."""
    for name in SIGNALS + INDICES:
        a, b = getattr(new, name), getattr(ref, name)
        scale = np.nanmax(np.abs(b))
        if "bit_speed" in name:
            scale = max(scale, float(np.max(ref.omega)))
        np.testing.assert_allclose(a, b, rtol=0, atol=rel * scale, err_msg=name)
    if flags:
        for name in FLAGS:
            np.testing.assert_array_equal(getattr(new, name), getattr(ref, name), err_msg=name)
        np.testing.assert_array_equal(new.first_contact_time, ref.first_contact_time)


@pytest.mark.parametrize("mesh", ["n", "4n"])
def test_restricted_kernel_equals_reference_without_contact(params, mesh):
    """Wide hole: the restricted projections give the reference signals to 1e-10 (diagonal damping models
    mixed in one batch, and the dense per-member damping of the Monte Carlo with y and z advanced together)."""
    p = params.replace_value("borehole.diameter", 100.0)
    model = TimeDomainModel(p, mesh, WOB, kind="reduced", n_modes=40)
    rpm = np.array([40.0, 80.0, 120.0, 60.0])
    damping = ["rayleigh", "adapted", "polynomial", "rayleigh"]
    kw = dict(duration=3.0, output_dt=0.01)
    for extra in ({}, {"lateral_modal_damping": _random_lateral_damping(model, rpm.size)}):
        new = simulate(model, rpm, damping, kernel="auto", **kw, **extra)
        ref = simulate_reference(model, rpm, damping, **kw, **extra)
        assert new.metadata["kernel"] == "restricted"
        assert np.abs(ref.v_obs).max() > 0 and not ref.contact_any.any()
        assert_same(new, ref, 1e-10)


@pytest.mark.parametrize("stack", [True, False])
def test_stacked_and_separate_lateral_products_equal_reference(params, monkeypatch, stack):
    """y and z in one product each way (z carried with the signs of y's rows, the default where the rows
    allow it) and one product per family give the reference signals to 1e-10, with the unbalance (the slope
    rows, whose signs differ between y and z) and the dense Monte Carlo damping."""
    from drillstring.projected_forces import RestrictedForces

    monkeypatch.setattr(RestrictedForces, "STACK", stack)
    p = params.replace_value("borehole.diameter", 100.0)
    model = TimeDomainModel(p, "n", WOB, kind="reduced", n_modes=40)
    forces = RestrictedForces(model, np.array([60.0]), 1e-3)
    assert forces.stacked is stack and forces.ecc and forces.n_rows > forces.n_lat  # slope rows present
    rpm = np.array([40.0, 90.0, 130.0])
    kw = dict(duration=2.0, output_dt=0.01)
    for extra in ({}, {"lateral_modal_damping": _random_lateral_damping(model, rpm.size, seed=3)}):
        new = simulate(model, rpm, "adapted", kernel="auto", **kw, **extra)
        ref = simulate_reference(model, rpm, "adapted", **kw, **extra)
        assert np.abs(ref.v_obs).max() > 0 and np.abs(ref.w_obs).max() > 0 and not ref.contact_any.any()
        assert_same(new, ref, 1e-10)


def test_restricted_kernel_from_rigid_rotation(params):
    """The other initial state, with a given initial displacement (the code path of a steady-orbit start)."""
    p = params.replace_value("borehole.diameter", 100.0)
    model = TimeDomainModel(p, "n", WOB, kind="reduced", n_modes=40)
    x0 = {"y": 1e-4 * np.ones(model.families["y"].n)}
    kw = dict(duration=2.0, initial_state="rigid_rotation", initial_displacement=x0)
    new = simulate(model, [50.0, 100.0], "adapted", **kw)
    ref = simulate_reference(model, [50.0, 100.0], "adapted", **kw)
    assert_same(new, ref, 1e-10)


def test_restricted_kernel_with_contact(params):
    """Narrow hole (0.30 m): every member hits the wall; same flags and first contact, signals to 1e-6."""
    p = params.replace_value("borehole.diameter", 0.30)
    model = TimeDomainModel(p, "n", WOB, kind="reduced", n_modes=60)
    rpm = np.array([40.0, 80.0, 105.0, 140.0])
    damping = ["rayleigh", "adapted", "polynomial", "rayleigh"]
    new = simulate(model, rpm, damping, duration=5.0)
    ref = simulate_reference(model, rpm, damping, duration=5.0)
    assert ref.contact_any.all() and ref.contact_steady.any()
    assert_same(new, ref, 1e-6)


@pytest.mark.parametrize("case", ["geometric", "full"])
def test_general_kernel_equals_reference(params, case):
    """The general path (full state vectors) of CentralDifference: the complete reduced model and a full model."""
    p = params.replace_value("borehole.diameter", 0.30)
    if case == "geometric":
        model = TimeDomainModel(p, "n", WOB, kind="reduced", n_modes=40, geometric=True)
        kw = dict(duration=2.0)
    else:  # from rigid rotation: in 0.05 s from rest neither the bit nor the observation node would move yet
        model = TimeDomainModel(p, "n", WOB, kind="full")
        kw = dict(duration=0.05, output_dt=2.5e-4, initial_state="rigid_rotation")
    rpm = [60.0, 120.0]
    form = {"damping_form": "spectral"} if case == "full" else {}  # the reference's dense operators
    new = simulate(model, rpm, ["rayleigh", "polynomial"], kernel="general", **form, **kw)
    ref = simulate_reference(model, rpm, ["rayleigh", "polynomial"], **kw)
    assert new.metadata["kernel"] == "general"
    assert np.abs(ref.v_obs).max() > 1e-8 and np.ptp(ref.bit_speed) > 1e-3  # real motions (m, rad/s)
    assert_same(new, ref, 1e-10)


def test_restricted_equals_general_kernel_with_contact(params):
    """The two force paths of CentralDifference share the integrator: same flags, signals to 1e-6 with contact."""
    p = params.replace_value("borehole.diameter", 0.30)
    model = TimeDomainModel(p, "n", WOB, kind="reduced", n_modes=40)
    kw = dict(duration=4.0, lateral_modal_damping=_random_lateral_damping(model, 2))
    a = simulate(model, [60.0, 120.0], "rayleigh", kernel="restricted", **kw)
    b = simulate(model, [60.0, 120.0], "rayleigh", kernel="general", **kw)
    assert b.contact_any.all()
    assert_same(a, b, 1e-6)


def test_integrator_does_not_mutate_the_model(params):
    """setup / step / record / advance by hand: the model's arrays are untouched; simulate's loop is this one."""
    model = TimeDomainModel(params.replace_value("borehole.diameter", 0.30), "n", WOB, kind="reduced", n_modes=40)
    before = {f: fam.P.copy() for f, fam in model.families.items()}
    S_before = {k: S.copy() for k, S in model.eccentric.interpolation.items()}
    cfg = run_settings(model, [80.0], 0.5, None, 0.01, None, None)
    integ = CentralDifference(model, cfg, "rayleigh").setup()
    speeds = []
    for n in range(cfg.n_steps + 1):
        w = integ.step(n)
        integ.record(n, w)
        speeds.append(w[0])
        if n < cfg.n_steps:
            integ.advance()
    np.testing.assert_array_equal(integ.indicators.bit[0], np.array(speeds))
    np.testing.assert_array_equal(simulate(model, [80.0], duration=0.5).bit_speed[0], np.array(speeds))
    for f, P in before.items():
        np.testing.assert_array_equal(model.families[f].P, P)
    for k, S in S_before.items():
        assert (model.eccentric.interpolation[k] != S).nnz == 0


def test_unknown_kernel(params):
    from drillstring.config import ConfigError

    model = TimeDomainModel(params, "n", WOB, kind="reduced", n_modes=40)
    with pytest.raises(ConfigError, match="kernel"):
        simulate(model, [60.0], duration=0.1, kernel="fast")
    with pytest.raises(ConfigError, match="kernel"):  # the oracle lives in the tests, not the library
        simulate(model, [60.0], duration=0.1, kernel="reference")
    complete = TimeDomainModel(params, "n", WOB, kind="reduced", n_modes=40, geometric=True)
    with pytest.raises(ConfigError, match="restricted"):
        simulate(complete, [60.0], duration=0.05, kernel="restricted")
    with pytest.raises(ConfigError, match="damping form"):
        simulate(model, [60.0], duration=0.1, damping_form="banded")


def test_small_angle_polynomials_are_sin_and_cos_to_round_off():
    """The Gauss-point cos/sin are carried by rotation with the kernel's small-angle polynomials:
    over |y| <= SMALL_ANGLE they must equal libm's sin and cos to a couple of ulp."""
    from drillstring import _kernels

    y = np.linspace(-_kernels.SMALL_ANGLE, _kernels.SMALL_ANGLE, 20001)
    s = np.array([_kernels._sin_small(v) for v in y])
    c = np.array([_kernels._cos_small(v) for v in y])
    assert np.max(np.abs(s - np.sin(y))) <= 2 * np.spacing(np.sin(_kernels.SMALL_ANGLE))
    assert np.max(np.abs(c - np.cos(y))) <= 2 * np.spacing(1.0)


# ------------------------------------------------------------------ full model: banded operators
@pytest.mark.parametrize("mesh", ["n", "4n"])
def test_rayleigh_banded_damping_equals_spectral(params, mesh):
    """Eq. 4.6, ``b_L1 M + b_L2 K``, is the spectral ``M Phi diag(2 xi w) Phi^T M`` of the Rayleigh law with
    every mode kept (Phi^T M Phi = I, Phi^T K Phi = diag(w^2)): equal to 1e-10 of the largest entry."""
    model = TimeDomainModel(params, mesh, 220e3, kind="full")
    _, banded = model.damping_operators("rayleigh", 1)
    _, spectral = model.damping_operators("rayleigh", 1, form="spectral")
    for f in ("y", "z", "torsion"):
        assert banded[f].kind == "sparse" and spectral[f].kind == "dense"
        C = spectral[f].data
        err = np.abs(banded[f].data.toarray() - C).max() / np.abs(C).max()
        assert err < 1e-10, (f, err)
    # the other laws are not b1 M + b2 K: they stay spectral (dense)
    _, poly = model.damping_operators("polynomial", 1)
    assert poly["y"].kind == "dense" and poly["torsion"].kind == "sparse"


def test_banded_update_equals_dense_solve():
    """The compiled banded step (right-hand side and the two triangular solves) against numpy's dense solve."""
    import scipy.linalg
    import scipy.sparse as sps

    from drillstring import _kernels
    from drillstring.timedomain import lower_band

    rng = np.random.default_rng(4)
    n, p, B, dt = 41, 3, 3, 2.5e-4

    def banded_spd(shift):
        R = sps.diags([rng.standard_normal(n - abs(k)) for k in range(-p, p + 1)], list(range(-p, p + 1)))
        return (R @ R.T + shift * sps.eye(n)).tocsr()  # half-bandwidth 2p... trimmed below

    Kd, Md = banded_spd(5.0), banded_spd(1.0)
    Kd = sps.csr_matrix(np.triu(np.tril(Kd.toarray(), p), -p))  # symmetric, half-bandwidth p
    Md = sps.csr_matrix(np.triu(np.tril(Md.toarray(), p), -p) + 2 * p * np.eye(n))
    A = (Md + 0.5 * dt * (0.3 * Md + 1e-3 * Kd)).toarray()
    L = scipy.linalg.cholesky_banded(lower_band(sps.csr_matrix(A)), lower=True)
    x, xp, G = (rng.standard_normal((B, n)) for _ in range(3))
    out = np.empty((B, n))
    _kernels.update_banded(x, xp, G, lower_band(Kd), lower_band(Md), L, dt, np.empty(n), out)
    rhs = dt**2 * (G - x @ Kd.toarray()) + 2.0 * (x - xp) @ Md.toarray()
    expected = xp + np.linalg.solve(A, rhs.T).T
    np.testing.assert_allclose(out, expected, rtol=0, atol=1e-12 * np.abs(expected).max())


def test_full_model_banded_equals_spectral_without_contact(params):
    """A full-DOF Rayleigh run with the banded operators and compiled step gives the history of the dense
    spectral operators (and the general force path) to round-off: wide hole, no contact, mesh 4n."""
    p = params.replace_value("borehole.diameter", 100.0)
    model = TimeDomainModel(p, "4n", 220e3, kind="full")
    kw = dict(duration=0.25, output_dt=2.5e-3, initial_state="rigid_rotation")  # the unbalance loads at once
    new = simulate(model, [40.0, 120.0], "rayleigh", **kw)
    old = simulate(model, [40.0, 120.0], "rayleigh", kernel="general", damping_form="spectral", **kw)
    assert new.metadata["kernel"] == "restricted" and old.metadata["kernel"] == "general"
    assert not old.contact_any.any() and np.abs(old.v_obs).max() > 1e-5  # a real lateral motion (m)
    # the bit speed is Omega plus a relative speed near -Omega this early: round-off of Omega's size
    Omega = 120.0 * np.pi / 30.0
    for name in ("bit_speed", "steady_bit_speed_max", "steady_bit_speed_min"):
        np.testing.assert_allclose(getattr(new, name), getattr(old, name), rtol=0, atol=1e-12 * Omega, err_msg=name)
    for name in ("v_obs", "w_obs", "radial_ratio_max", "steady_radial_ratio_max", "steady_radial_ratio_obs"):
        b = getattr(old, name)
        np.testing.assert_allclose(getattr(new, name), b, rtol=0, atol=1e-10 * np.abs(b).max(), err_msg=name)


@pytest.mark.parametrize("geometric", [False, True])
def test_full_model_restricted_equals_general_with_contact(params, geometric):
    """The gathered rows of a full model (P the identity; the complete model adds the compiled geometric
    forces on the full state) against the full-vector forces, on the banded step: narrow hole, every
    member hits the wall; same flags and first contact, signals to 1e-6."""
    p = params.replace_value("borehole.diameter", 0.30)
    model = TimeDomainModel(p, "n", WOB, kind="full", geometric=geometric)
    kw = dict(duration=1.0, output_dt=1e-3, initial_state="rigid_rotation")
    a = simulate(model, [60.0, 120.0], "rayleigh", kernel="restricted", **kw)
    b = simulate(model, [60.0, 120.0], "rayleigh", kernel="general", **kw)
    assert b.contact_any.all()
    assert_same(a, b, 1e-6)


def test_packed_symmetric_product_equals_gemm():
    """The Monte Carlo's A^-1 product from packed upper triangles against numpy's batched product."""
    from drillstring import _kernels

    rng = np.random.default_rng(2)
    B, n = 3, 37
    X = rng.standard_normal((B, n, n))
    A = X @ X.transpose(0, 2, 1) / n + np.eye(n)
    iu = np.triu_indices(n)
    R = rng.standard_normal((B, 2, n))
    D = np.empty_like(R)
    _kernels.sym_pair_product(np.ascontiguousarray(A[:, iu[0], iu[1]]), R, D)
    expected = np.matmul(R, A.transpose(0, 2, 1))
    np.testing.assert_allclose(D, expected, rtol=0, atol=1e-13 * np.abs(expected).max())


def test_packed_and_gemm_monte_carlo_steps_agree(params, monkeypatch):
    """The two ways of applying each member's dense A^-1 give the same history to 1e-10 (no contact)."""
    p = params.replace_value("borehole.diameter", 100.0)
    model = TimeDomainModel(p, "n", WOB, kind="reduced", n_modes=40)
    C = _random_lateral_damping(model, 3, seed=5)
    kw = dict(duration=3.0, lateral_modal_damping=C)
    packed = simulate(model, [50.0, 90.0, 130.0], "rayleigh", **kw)
    monkeypatch.setattr(CentralDifference, "PACKED_AINV", False)
    gemm = simulate(model, [50.0, 90.0, 130.0], "rayleigh", **kw)
    assert not gemm.contact_any.any() and np.abs(gemm.v_obs).max() > 0
    assert_same(packed, gemm, 1e-10)


@pytest.mark.parametrize("kernel", ["restricted", "general"])
def test_damping_shared_by_groups_equals_one_matrix_per_member(params, kernel):
    """Two random dampings, each given once for three consecutive members (shared germs across speeds), give
    the reference's history of the same matrices given once per member, to 1e-10 (no contact): the grouped
    product (S, 2P, n) @ A_s^T of the compiled step and the grouped operator of the general one."""
    p = params.replace_value("borehole.diameter", 100.0)
    model = TimeDomainModel(p, "n", WOB, kind="reduced", n_modes=40)
    C = _random_lateral_damping(model, 2, seed=7)
    rpm = np.array([50.0, 90.0, 130.0, 50.0, 90.0, 130.0])
    grouped = simulate(model, rpm, "rayleigh", duration=3.0, lateral_modal_damping=C, kernel=kernel)
    ref = simulate_reference(model, rpm, "rayleigh", duration=3.0, lateral_modal_damping=np.repeat(C, 3, axis=0))
    assert not ref.contact_any.any() and np.abs(ref.v_obs).max() > 0
    # the two groups' matrices differ, so members 0 and 3 (same speed) do not share a history
    assert np.abs(ref.v_obs[0] - ref.v_obs[3]).max() > 1e-6 * np.abs(ref.v_obs).max()
    assert_same(grouped, ref, 1e-10)


def test_grouped_dense_operator_applies_each_matrix_to_its_members():
    from drillstring.timedomain import BatchOperator

    rng = np.random.default_rng(3)
    A, X = rng.standard_normal((2, 4, 4)), rng.standard_normal((6, 4))
    expected = np.stack([A[b // 3] @ X[b] for b in range(6)])
    np.testing.assert_allclose(BatchOperator("dense_batch", A)(X), expected, rtol=1e-14, atol=1e-14)


def test_lateral_damping_count_must_divide_the_batch(params):
    from drillstring.config import ConfigError

    model = TimeDomainModel(params, "n", WOB, kind="reduced", n_modes=40)
    C = _random_lateral_damping(model, 4)
    with pytest.raises(ConfigError, match=r"lateral_modal_damping: shape \(4, 20, 20\).*divisor of the batch of 6"):
        simulate(model, np.full(6, 60.0), "rayleigh", duration=0.1, lateral_modal_damping=C)
