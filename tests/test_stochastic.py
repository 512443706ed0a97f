"""Random non-proportional damping (Sec. 4.2, 5.4): sampler, random damping, FRFs, probability maps."""

import copy

import numpy as np
import pytest
import scipy.stats

from drillstring.config import ConfigError, load_model, load_profile
from drillstring.stochastic import (FRF_KINDS, admissible_dispersion, frf_bellos_inman, frf_envelopes, frf_exact,
                                    frf_frequency_grid, germ, random_modal_damping, sample_rng, wilson_interval)


def germs(m: int, delta: float, seed: int, keys) -> np.ndarray:
    """The germs of the stream keys ``keys``, shape (len(keys), m, m)."""
    return np.stack([germ(m, delta, sample_rng(seed, *k)) for k in keys])


@pytest.mark.parametrize("m", [20, 200])
@pytest.mark.parametrize("delta", [0.1, 0.5])
def test_germ_mean_is_identity_and_dispersion_is_delta(m, delta):
    """E[G] = I and sqrt(E||G - I||_F^2 / m) = delta (docs/model_notes.md rows 6-7), within sampling error."""
    n = 400
    G = germs(m, delta, 11, [(9, k) for k in range(n)])
    # each entry's mean within 5 standard errors of the identity
    se = G.std(axis=0, ddof=1) / np.sqrt(n)
    assert np.all(np.abs(G.mean(axis=0) - np.eye(m)) < 5 * se + 1e-12)
    # the estimated dispersion within 5 standard errors of delta (delta method on the squared norm)
    sq = np.linalg.norm(G - np.eye(m), axis=(1, 2)) ** 2 / m
    est = np.sqrt(sq.mean())
    err = 0.5 / est * sq.std(ddof=1) / np.sqrt(n)
    assert abs(est - delta) < 5 * err


def test_germ_diagonal_follows_the_scaled_chi_square_law():
    """G_jj = sigma^2 (2 V_j + sum_{i<j} N_ij^2 / sigma^2) is sigma^2 chi^2 with (m+1)/delta^2 degrees of freedom
    for every j when the Gamma shape is 1-based; the 0-based off-by-one biases the last modes."""
    m, delta, n = 30, 0.4, 3000
    G = germs(m, delta, 5, [(8, k) for k in range(n)])
    sigma2 = delta**2 / (m + 1)
    dof = (m + 1) / delta**2
    for j in (0, m // 2, m - 1):
        stat = scipy.stats.kstest(G[:, j, j] / sigma2, scipy.stats.chi2(dof).cdf)
        assert stat.pvalue > 1e-3, (j, stat)


def test_germ_diagonal_mean_is_exactly_one():
    """The 0-based Gamma shape (1 - i)/2, i = 0..m-1, adds sigma^2 to every E[G_jj]; at delta = 0.7 and
    3000 samples that bias is ~25 standard errors of the diagonal mean, so this test catches it."""
    m, delta, n = 30, 0.7, 3000
    G = germs(m, delta, 6, [(8, k) for k in range(n)])
    d = np.einsum("kjj->kj", G).mean(axis=1)  # mean diagonal entry of each sample
    se = d.std(ddof=1) / np.sqrt(n)
    assert abs(d.mean() - 1.0) < 4 * se
    assert delta**2 / (m + 1) > 15 * se  # the off-by-one bias would be detected


def test_germ_symmetric_positive_definite():
    G = germ(50, 0.6, sample_rng(1, 2, 3))
    np.testing.assert_allclose(G, G.T, rtol=0, atol=1e-14)
    assert np.linalg.eigvalsh(G).min() > 0


@pytest.mark.parametrize("delta", [0.0, -0.1, 0.96, 2.0])
def test_dispersion_outside_admissible_range_is_refused(delta):
    m = 20
    assert admissible_dispersion(m) == pytest.approx(np.sqrt(21 / 25))
    with pytest.raises(ConfigError) as exc:
        germ(m, delta, np.random.default_rng(0))
    msg = str(exc.value)
    assert "delta" in msg and repr(delta) in msg and "sqrt((m+1)/(m+5))" in msg


def test_streams_do_not_depend_on_order_or_batch():
    """A sample's germ depends only on its key, not on which other samples are drawn with it."""
    keys = [(3, 0, 1, 2, k) for k in range(6)]
    all_at_once = germs(15, 0.3, 42, keys)
    one = germs(15, 0.3, 42, [keys[4]])[0]
    np.testing.assert_array_equal(all_at_once[4], one)
    reversed_ = germs(15, 0.3, 42, keys[::-1])
    np.testing.assert_array_equal(reversed_[::-1], all_at_once)
    assert not np.array_equal(all_at_once[0], all_at_once[1])


def test_random_damping_spd_and_deterministic_limit():
    rng = np.random.default_rng(0)
    c = rng.uniform(0.01, 2.0, size=40)
    C = random_modal_damping(c, germ(40, 0.3, rng))
    np.testing.assert_allclose(C, C.T, rtol=0, atol=1e-14)
    assert np.linalg.eigvalsh(C).min() > 0
    # the diagonal scales with G_ii: xi_rnd / xi_det = G_ii exactly
    G = germ(40, 0.3, sample_rng(0, 1))
    np.testing.assert_allclose(np.diag(random_modal_damping(c, G)) / c, np.diag(G), rtol=1e-13)
    # delta -> 0
    C0 = random_modal_damping(c, germ(40, 1e-8, rng))
    np.testing.assert_allclose(C0, np.diag(c), rtol=0, atol=1e-6 * c.max())
    with pytest.raises(ConfigError):
        random_modal_damping(np.r_[c[:-1], 0.0], G)


def test_ratio_dispersion_is_the_germ_diagonal_with_the_predicted_spread():
    """xi_rnd = xi_det G_jj (Eq. 5.5 with C_hat = L^T G L), sample k's germ drawn from its stream
    (seed, dispersion, law, dispersion index, k); every G_jj is sigma^2 chi^2 with (m+1)/delta^2 degrees of
    freedom, variance 2 delta^2 / (m + 1): the observed coefficient of variation is delta sqrt(2 / (m + 1))."""
    from drillstring.stochastic import DAMPING_ID, PURPOSE, ratio_dispersion

    m, delta, n, seed = 30, 0.4, 1000, 17
    om = np.linspace(1.0, 30.0, m)
    c = 2 * 0.01 * om + 0.05
    xi, err, s = ratio_dispersion(c, om, delta, n, seed, "adapted", 2)
    xi_det = c / (2 * om)
    assert xi.shape == (n, m) and err.shape == (m,)
    for k in (0, 5, n - 1):
        G = germ(m, delta, sample_rng(seed, PURPOSE["dispersion"], DAMPING_ID["adapted"], 2, k))
        np.testing.assert_allclose(xi[k], xi_det * np.diag(G), rtol=1e-13)
    cv = delta * np.sqrt(2 / (m + 1))  # 0.1016; the sampling error of the pooled estimate is ~0.4 %
    assert s["observed_cv"] == pytest.approx(cv, rel=0.03)
    assert s["predicted_cv"] == pytest.approx(cv, rel=1e-12)
    assert s["max_error_over_modes"] == err.max() > 2 * cv  # a thousand samples reach past two sigma


def test_reordering_the_laws_changes_no_random_stream(monkeypatch):
    """A law's streams key on the id it declares, not on its place in damping.LAWS: with the laws declared in
    the reverse order (and a new one first), drillstring.stochastic built anew draws every law's germs bit
    for bit as before."""
    import dataclasses
    import importlib

    import drillstring.damping as damping
    import drillstring.stochastic as stochastic

    om = np.linspace(1.0, 30.0, 12)
    c = 2 * 0.01 * om + 0.05
    before = {law: stochastic.ratio_dispersion(c, om, 0.3, 6, 11, law, 1)[0] for law in damping.MODELS}
    new = dataclasses.replace(damping.LAWS[0], name="stiffness", stream_id=3, number=4)
    reordered = (new, *damping.LAWS[::-1])
    monkeypatch.setattr(damping, "LAWS", reordered)
    monkeypatch.setattr(damping, "MODELS", tuple(d.name for d in reordered))
    try:
        rebuilt = importlib.reload(stochastic)
        for law, xi in before.items():
            np.testing.assert_array_equal(rebuilt.ratio_dispersion(c, om, 0.3, 6, 11, law, 1)[0], xi, err_msg=law)
    finally:
        monkeypatch.undo()
        importlib.reload(stochastic)


@pytest.fixture(scope="module")
def small_string():
    from drillstring.fem import DrillString
    from drillstring.modal import modal_analysis

    ds = DrillString(load_model(), "n", 220e3)
    return ds, modal_analysis(ds)


def test_exact_modal_frf_equals_direct_physical_solve(small_string):
    """The modal FRF with a full random C_hat equals (K - w^2 M + j w C) q = F solved in nodal coordinates,
    with C = M Phi C_hat Phi^T M (all modes of the y family, mesh n)."""
    ds, res = small_string
    fm = res.families["y"]
    M, K = ds.block(ds.M, "y"), ds.block(ds.K, "y")
    Phi, om = fm.shapes, fm.omega
    m = om.size
    c = 2 * 0.01 * om + 0.05
    C_hat = random_modal_damping(c, germ(m, 0.4, sample_rng(7, 1)))
    C = M @ Phi @ C_hat @ Phi.T @ M
    rng = np.random.default_rng(3)
    F = rng.normal(size=m) + 1j * rng.normal(size=m)
    w = 2 * np.pi * np.array([0.07, 0.5, 1.3, 2.9])
    eta = frf_exact(om, C_hat, np.broadcast_to(Phi.T @ F, (w.size, m)), w)
    for i, wi in enumerate(w):
        q = np.linalg.solve(K - wi**2 * M + 1j * wi * C, F)
        np.testing.assert_allclose(Phi @ eta[i], q, rtol=1e-8, atol=1e-10 * np.abs(q).max())


def _frf_one_stack(omega_n, C, F, w):
    """The former frf_exact: the whole (samples, frequencies, m, m) system assembled before one solve."""
    m = omega_n.size
    ww = w[:, None, None]
    A = (np.diag(omega_n**2)[None] - ww**2 * np.eye(m)[None]) + 1j * ww * C[..., None, :, :]
    return np.linalg.solve(A, F[..., None])[..., 0]


def test_chunked_frf_equals_one_stack_solve():
    """Samples solved one by one and frequencies in chunks give the stacked solve's result."""
    rng = np.random.default_rng(11)
    m, n_f = 40, 37
    om = np.sort(rng.uniform(0.2, 20.0, m))
    c = 2 * 0.01 * om
    C = random_modal_damping(c, germs(m, 0.3, 5, [(1, k) for k in range(3)]))
    F = rng.normal(size=(n_f, m)) + 1j * rng.normal(size=(n_f, m))
    w = np.linspace(0.1, 21.0, n_f)
    ref = _frf_one_stack(om, C, F, w)
    for chunk in (16 * m * m, 7 * 16 * m * m, 2**30):  # one frequency, 7, and all at a time
        got = frf_exact(om, C, F, w, chunk_bytes=chunk)
        assert got.shape == (3, n_f, m)
        np.testing.assert_allclose(got, ref, rtol=1e-10, atol=1e-12 * np.abs(ref).max())
    np.testing.assert_allclose(frf_exact(om, C[1], F, w), ref[1], rtol=1e-10, atol=1e-12 * np.abs(ref).max())


_FRF_PEAK = """
import sys, tracemalloc
import numpy as np
sys.path.insert(0, {src!r})
from drillstring.stochastic import frf_exact
import tests.test_stochastic as t
m, samples, n_f, old = 243, int(sys.argv[1]), int(sys.argv[2]), sys.argv[3] == "old"
rng = np.random.default_rng(0)
om = np.sort(rng.uniform(0.3, 19.0, m))
C = np.broadcast_to(np.diag(2 * 0.005 * om), (samples, m, m)).copy()
F = rng.normal(size=(n_f, m)) + 0j
w = np.linspace(0.3, 19.0, n_f)
tracemalloc.start()
(t._frf_one_stack if old else frf_exact)(om, C, F, w)
print(tracemalloc.get_traced_memory()[1])
"""


def _frf_peak_bytes(samples, n_f, old=False):
    import subprocess
    import sys
    from pathlib import Path

    root = Path(__file__).resolve().parents[1]
    code = _FRF_PEAK.format(src=str(root / "src"))
    out = subprocess.run([sys.executable, "-c", code, str(samples), str(n_f), "old" if old else "new"],
                         cwd=root, capture_output=True, text=True, check=True)
    return int(out.stdout.split()[-1])


def test_frf_memory_does_not_grow_with_samples_times_frequencies():
    """At the paper's m = 243, 16x more (sample, frequency) pairs leave the peak allocation bounded.

    The stacked solve held samples x frequencies x m^2 complex numbers (21 GB at the paper sizes);
    at 8 samples x 80 frequencies that is already 0.6 GB, which this bound refuses (next test).
    """
    small = _frf_peak_bytes(2, 40)  # 40 frequencies fill one chunk
    large = _frf_peak_bytes(8, 160)
    out_bytes = 8 * 160 * 243 * 16  # the returned amplitudes themselves
    bound = 40 * 2**20 + out_bytes  # one chunk of systems (32 MiB) plus solver temporaries
    assert large < bound, f"peak {large / 2**20:.0f} MiB > {bound / 2**20:.0f} MiB"
    assert large - small < out_bytes + 4 * 2**20


def test_frf_memory_bound_refuses_the_stacked_solve():
    """The bound of the test above fails on the former stacked solve (the test can fail)."""
    large = _frf_peak_bytes(8, 80, old=True)
    assert large > 40 * 2**20 + 8 * 80 * 243 * 16


def test_bellos_inman_equals_exact_for_diagonal_damping(small_string):
    _, res = small_string
    om = res.families["y"].omega[:60]
    c = 2 * 0.02 * om
    F = np.random.default_rng(1).normal(size=(30, 60)) + 0j
    w = np.linspace(0.1, 20, 30)
    exact = frf_exact(om, np.diag(c), F, w)
    approx = frf_bellos_inman(om, np.diag(c), F, w)
    np.testing.assert_allclose(approx, exact, rtol=1e-10)
    # with off-diagonal terms it is an approximation: close for weak coupling, not exact
    C = random_modal_damping(c, germ(60, 0.3, sample_rng(2, 2)))
    ex, ap = frf_exact(om, C, F, w), frf_bellos_inman(om, C, F, w)
    rel = np.abs(ap - ex) / np.abs(ex)
    assert 0 < np.median(rel) < 0.1


def test_frf_frequency_grid_adds_the_natural_frequencies_inside_the_range():
    omega = 2 * np.pi * np.array([0.5, 1.25, 4.0])
    np.testing.assert_allclose(frf_frequency_grid(omega, (1.0, 2.0), 3), [1.0, 1.25, 1.5, 2.0])


def test_frf_envelopes_of_one_mode_are_the_single_dof_response():
    """With one mode the random damping is a scalar: the three responses coincide, Bellos-Inman is
    exact, and the deterministic response is the closed form w^2 u phi / |omega^2 - w^2 + j w c|."""
    om, c, u, phi = 3.0, 0.12, 2.0, 0.5
    f = np.array([0.2, om / (2 * np.pi), 0.8])
    env = frf_envelopes(np.array([om]), {"rayleigh": np.array([c])}, np.array([u]), np.array([phi]), f,
                        dispersions=[0.3], samples=4, seed=5)
    w = 2 * np.pi * f
    np.testing.assert_allclose(env.deterministic["rayleigh"], w**2 * u * phi / np.abs(om**2 - w**2 + 1j * w * c),
                               rtol=1e-12)
    lo, hi = env.band["rayleigh", 0.3, "prop"]
    for kind in FRF_KINDS[1:]:
        np.testing.assert_allclose(env.band["rayleigh", 0.3, kind], (lo, hi), rtol=1e-12)
    assert np.all(lo < hi)  # four samples of a random damping
    s = env.summary["rayleigh/0.3"]
    assert s["bellos_inman_max_relative_error"] < 1e-12 and s["nonprop_vs_prop_max_band_gap"] < 1e-12
    assert list(env.arrays()) == ["frequency_hz", "rayleigh/deterministic",
                                  *(f"rayleigh/0.3/{k}/{e}" for k in FRF_KINDS for e in ("min", "max"))]


def test_frf_envelope_of_more_samples_contains_that_of_fewer():
    om = np.array([2.0, 2.3, 5.0])
    c, u, phi = 2 * 0.02 * om, np.array([1.0, -0.5, 0.3]), np.array([0.7, 0.4, -0.2])
    f = np.linspace(0.2, 1.0, 9)
    few, more = (frf_envelopes(om, {"adapted": c}, u, phi, f, [0.3], n, seed=3) for n in (2, 5))
    for kind in FRF_KINDS:
        (lo2, hi2), (lo5, hi5) = few.band["adapted", 0.3, kind], more.band["adapted", 0.3, kind]
        assert np.all(lo5 <= lo2) and np.all(hi5 >= hi2)
    assert more.summary["adapted/0.3"]["bellos_inman_max_relative_error"] >= \
        few.summary["adapted/0.3"]["bellos_inman_max_relative_error"]


def test_wilson_interval_matches_closed_form():
    lo, hi = wilson_interval(np.array([0, 5, 20]), np.array([20, 20, 20]))
    # k = 0: the lower bound is 0 and the upper bound z^2 / (n + z^2)
    z = 1.959963984540054
    assert lo[0] == pytest.approx(0.0, abs=1e-15) and hi[0] == pytest.approx(z**2 / (20 + z**2))
    assert lo[2] == pytest.approx(1 - hi[0]) and hi[2] == pytest.approx(1.0)
    assert lo[1] < 0.25 < hi[1]


def _tiny_profile(wob_per_shard, germs="shared", rpm=(60,)):
    doc = copy.deepcopy(load_profile("quick").document)
    pm = doc["probability_maps"]
    pm["wob"]["value"] = [100, 220]
    pm["rpm"]["value"] = list(rpm)
    pm["duration"]["value"] = 1.0
    pm["samples"]["value"] = 3
    pm["batch_size"]["value"] = 2
    pm["germs"]["value"] = germs
    pm["wob_per_shard"]["value"] = wob_per_shard
    return load_profile(doc)


@pytest.mark.parametrize("germs", ["shared", "per_point"])
def test_probability_counts_identical_for_one_and_several_shards(tmp_path, germs):
    from drillstring.maps import gather, run_probability_shard

    params = load_model()
    one = run_probability_shard(params, _tiny_profile(2, germs), "rayleigh", 0, progress=False)
    files = [run_probability_shard(params, _tiny_profile(1, germs), "rayleigh", i, out=tmp_path / f"s{i}.nc",
                                   progress=False) for i in range(2)]
    many = gather([tmp_path / "s0.nc", tmp_path / "s1.nc"])
    # shard i holds the i-th W_ob of the grid, and the one-shard run holds both
    assert [f.wob.values.tolist() for f in files] == [[100.0], [220.0]] and one.wob.values.tolist() == [100.0, 220.0]
    for k in ("severe_count", "backward_count", "valid_count", "diverged_count", "sample_radial_rms",
              "sample_severity_index"):
        a, b = one[k].values, many[k].values
        assert np.array_equal(a, b, equal_nan=True), k
    assert int(many.valid_count.sum()) == 2 * 1 * 3
    # the samples differ from each other (different germs)
    rms = many.sample_radial_rms.values[0, 0, 0]
    assert np.unique(rms).size == rms.size


@pytest.mark.parametrize("germs", ["shared", "per_point"])
def test_probability_samples_use_their_documented_germ(germs):
    """Each member of a shard equals one run of that member alone, with the matrix built here from the
    stream its mode documents: ``(probability_map, damping, k)`` for every point of the map when shared,
    ``(probability_map, damping, W_ob index, Omega index, k)`` per point otherwise.  Shared: a sample's
    matrix is the same at both speeds, so the blocks group by sample (2 speeds, batch 2: one sample a block)."""
    from drillstring.integrator import simulate
    from drillstring.maps import run_probability_shard
    from drillstring.stochastic import DAMPING_ID, PURPOSE, germ, random_modal_damping, sample_rng
    from drillstring.timedomain import TimeDomainModel

    params = load_model()
    profile = _tiny_profile(1, germs, rpm=(60, 100))
    ds = run_probability_shard(params, profile, "adapted", 1, progress=False)  # W_ob index 1: 220 kN
    model = TimeDomainModel(params, profile["mesh.simulation"], 220e3, kind="reduced")
    c = model.lateral_modal_damping("adapted")
    delta = float(params.document["stochastic"]["map_dispersion"]["value"])
    seed = int(params.document["stochastic"]["seed"]["value"])
    for ir, rpm in enumerate((60.0, 100.0)):
        for k in range(3):
            key = (k,) if germs == "shared" else (1, ir, k)
            G = germ(c.size, delta, sample_rng(seed, PURPOSE["probability_map"], DAMPING_ID["adapted"], *key))
            alone = simulate(model, [rpm], "adapted", duration=1.0, lateral_modal_damping=random_modal_damping(c, G[None]),
                             on_divergence="flag")
            rms_alone = np.sqrt(np.mean(alone.v_obs[0, alone.t >= alone.steady_start - 1e-12] ** 2
                                        + alone.w_obs[0, alone.t >= alone.steady_start - 1e-12] ** 2))
            assert ds.sample_radial_rms.values[0, 0, ir, k] == pytest.approx(rms_alone, rel=1e-9), (ir, k)
    assert ds.attrs["germs"] == germs
    # another stream would give another sample: the keys are what distinguishes the two modes
    other = run_probability_shard(params, _tiny_profile(1, "per_point" if germs == "shared" else "shared", rpm=(60, 100)),
                                  "adapted", 1, progress=False)
    assert not np.allclose(other.sample_radial_rms.values, ds.sample_radial_rms.values, rtol=1e-6)


def test_unknown_germ_sharing_is_refused():
    from drillstring.config import ConfigError

    doc = copy.deepcopy(load_profile("quick").document)
    doc["probability_maps"]["germs"]["value"] = "per_speed"
    with pytest.raises(ConfigError, match="germs"):
        load_profile(doc)


def test_germ_sharing_modes_of_the_schema_are_those_of_the_code():
    """The profile schema and ``run_probability_shard`` name the same germ-sharing modes."""
    import json

    from drillstring.config import config_dir
    from drillstring.stochastic import GERM_SHARING

    schema = json.loads((config_dir() / "schema" / "profile.schema.json").read_text())
    enum = schema["properties"]["probability_maps"]["properties"]["germs"]["properties"]["value"]["enum"]
    assert tuple(enum) == GERM_SHARING


def test_the_adaptive_frf_grid_puts_five_points_across_every_half_power_band():
    """Modes at 0.1-2.95 Hz with xi from 1e-3 to 5e-3 (half-power widths 2 xi f from 0.2 to 29 mHz, far below the
    0.1 Hz step of the even grid): every mode in the interval gets at least 5 points in [f (1 - xi), f (1 + xi)],
    the even grid is kept, and a mode outside the interval adds nothing."""
    from drillstring.frf_analysis import points_per_half_power_band

    f_n = np.array([0.1, 0.37, 0.81, 1.3, 2.2, 2.95, 3.5])
    xi = np.array([1e-3, 1.5e-3, 2e-3, 3e-3, 4e-3, 5e-3, 1e-3])
    even = frf_frequency_grid(2 * np.pi * f_n, (0.05, 3.0), 30)
    grid = frf_frequency_grid(2 * np.pi * f_n, (0.05, 3.0), 30, xi=xi)
    assert np.all(np.isin(even, grid)) and np.all(np.diff(grid) > 0)
    assert np.all(points_per_half_power_band(grid, f_n[:-1], xi[:-1]) >= 5)
    assert np.all(points_per_half_power_band(even, f_n[:-1], xi[:-1]) == 1)  # the even grid: the mode alone
    assert grid.size == even.size + 6 * 4  # four new points a mode inside, none for 3.5 Hz


def test_the_adaptive_grid_recovers_the_single_dof_peak_and_its_half_power_width():
    """A single mode under unbalance, X(r) = r^2 / |1 - r^2 + 2 j xi r|: the largest X on the grid approaches the
    closed-form peak 1 / (2 xi sqrt(1 - xi^2)) to O(xi^2), and the width where the sampled X falls to peak / sqrt(2)
    (linear interpolation on each flank) is 2 xi f_n within 10 %; on the even grid with the natural frequency
    added the flanks are read 0.1 Hz apart, tens of widths off."""
    f_n, xi = 0.4, 1e-3

    def width_and_peak(grid):
        r = grid / f_n
        x = r**2 / np.abs(1 - r**2 + 2j * xi * r)
        top = int(np.argmax(x))
        half = x[top] / np.sqrt(2)
        left = np.interp(half, x[: top + 1], grid[: top + 1])  # rising flank
        right = np.interp(half, x[top:][::-1], grid[top:][::-1])  # falling flank
        return right - left, x.max()

    peak = 1 / (2 * xi * np.sqrt(1 - xi**2))
    width, top = width_and_peak(frf_frequency_grid(np.array([2 * np.pi * f_n]), (0.05, 3.0), 30, xi=[xi]))
    assert top == pytest.approx(peak, rel=2 * xi**2) and width == pytest.approx(2 * xi * f_n, rel=0.1)
    width_even, _ = width_and_peak(frf_frequency_grid(np.array([2 * np.pi * f_n]), (0.05, 3.0), 30))
    assert width_even > 10 * 2 * xi * f_n
