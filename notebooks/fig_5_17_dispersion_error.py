# ---
# jupyter:
#   jupytext:
#     formats: py:percent
#   kernelspec:
#     display_name: Python 3 (ipykernel)
#     language: python
#     name: python3
# ---

# %% [markdown]
# # Fig. 5.17 — largest relative error of the damping ratios read from random damping matrices
#
# Sec. 5.4.1 chooses the dispersion $\delta$ of the random damping (Sec. 4.2) by looking at
# what it does to the diagonal of the modal damping. For each Monte Carlo sample $k$ a
# germ $\mathbf G_k$ gives $\hat{\mathbf C}_k = \mathbf L^T \mathbf G_k \mathbf L$ (Eq. 4.20),
# the diagonal gives a damping ratio per mode, $\xi_{rnd,ik} = \hat C_{k,ii} / (2\omega_i)$
# (Eq. 5.5), and its relative distance to the deterministic ratio is
# $|\xi_{det,i} - \xi_{rnd,ik}| / \xi_{det,i}$ (Eq. 5.6). The figure shows, per mode, the
# largest of these errors over the samples, for $\delta$ = 0.1, 0.3 and 0.5 and one panel
# per lateral damping law, at $W_{ob}$ = 220 kN.
#
# Input: `dispersion.npz` of the workflow (step `dispersion`): the kept lateral modes of
# one plane of the reduced model, the deterministic ratios and all sampled ratios.

# %%
import numpy as np
import matplotlib.pyplot as plt
from scipy import stats

from drillstring import figures
from drillstring.damping import MODELS
from drillstring.plots import DAMPING_LABELS
from drillstring.results.files import read_npz
from drillstring.stochastic import DAMPING_ID, PURPOSE, germ, sample_rng

figures.style()
ctx = figures.context("fig_5_17_dispersion_error")
arrays, meta = read_npz(ctx.input("dispersion", "dispersion"))
omega = arrays["omega"]
m, N, deltas = int(meta["m"]), int(meta["samples"]), [float(d) for d in meta["dispersions"]]
xi_det = {d: arrays[f"{d}/xi_det"] for d in MODELS}
xi_rnd = {(d, s): arrays[f"{d}/{s:g}/xi_samples"] for d in MODELS for s in deltas}  # (N, m)
max_error = {(d, s): arrays[f"{d}/{s:g}/max_relative_error"] for d in MODELS for s in deltas}
print(f"profile {ctx.profile_name}: W_ob = {meta['wob_kN']:g} kN, m = {m} lateral modes (one plane, "
      f"{omega[0] / (2 * np.pi):.3f}-{omega[-1] / (2 * np.pi):.2f} Hz), N = {N} samples per delta "
      f"(the dissertation: 50), deltas {deltas}")

# %% [markdown]
# ## Why the damping law drops out
#
# The deterministic modal damping of all three laws is diagonal, $2\xi_i\omega_i$, so its
# Cholesky factor is $\mathbf L = \mathrm{diag}(\sqrt{2\xi_i\omega_i})$ and
# $\hat C_{ii} = L_{ii}^2 G_{ii} = 2\xi_i\omega_i\,G_{ii}$. Hence
# $\xi_{rnd,i} / \xi_{det,i} = G_{ii}$ *exactly*, and Eq. 5.6 is just $|G_{ii} - 1|$: the
# damping law, the natural frequency and the weight on bit do not enter. The three panels
# differ only because the workflow draws each law's germs from its own random stream.
#
# We regenerate the germs from the same streams (the seed and the keys of
# `drillstring.workflow.dispersion`) and compare their diagonals with the stored ratios.

# %%
seed = int(ctx.params.document["stochastic"]["seed"]["value"])
identity_error = {}
for d in MODELS:
    for i_delta, s in enumerate(deltas):
        G = np.stack([germ(m, s, sample_rng(seed, PURPOSE["dispersion"], DAMPING_ID[d], i_delta, k)) for k in range(N)])
        diagonal = np.diagonal(G, axis1=1, axis2=2)
        identity_error[f"{d}/{s:g}"] = float(np.max(np.abs(xi_rnd[d, s] / xi_det[d] - diagonal)))
print(f"largest |xi_rnd/xi_det - G_ii| over all laws, deltas, samples and modes: "
      f"{max(identity_error.values()):.2e}")

# %% [markdown]
# ## The distribution of $G_{ii}$ is known in closed form
#
# With the ensemble of docs/model_notes.md row 6, $G_{ii} = \sum_{j \le i} L_{ji}^2$ is the sum of
# $\sigma^2 \cdot 2V_i$, with $2V_i$ a chi-square variable with $(m+1)/\delta^2 + 1 - i$
# degrees of freedom, and of $i-1$ squared $N(0,\sigma^2)$ terms. The degrees of freedom add
# up to $(m+1)/\delta^2$ for every $i$, so
#
# $$G_{ii} \sim \frac{\delta^2}{m+1}\,\chi^2_{(m+1)/\delta^2}, \qquad
#   \mathrm E[G_{ii}] = 1, \qquad \mathrm{CV}(G_{ii}) = \delta\sqrt{\frac{2}{m+1}},$$
#
# the same for all modes. The per-mode coefficient of variation of the sampled ratios is
# therefore $\delta\sqrt{2/(m+1)}$, far below $\delta$ itself: $\delta$ measures the whole
# matrix (Eq. 4.16, with the correction of docs/model_notes.md row 7), and most of
# $\mathrm E\|\mathbf G - \mathbf I\|_F^2 = m\delta^2$ sits in the $m(m-1)$ off-diagonal terms.
# Below, the observed CV is the root of the mean over modes of the unbiased sample variance
# of $\xi_{rnd}/\xi_{det}$ (the workflow's summary averages the biased standard deviation,
# which is low by about $\sqrt{(N-1)/N}\,c_4(N)$, 4 % for $N$ = 20).

# %%
def gamma_of_diagonal(s):
    """Exact law of G_ii: Gamma(shape = (m+1)/(2 delta^2), scale = 2 delta^2/(m+1))."""
    return stats.gamma(a=(m + 1) / (2 * s**2), scale=2 * s**2 / (m + 1))


cv = {}
for s in deltas:
    predicted = s * np.sqrt(2.0 / (m + 1))
    for d in MODELS:
        ratio = xi_rnd[d, s] / xi_det[d]
        observed = float(np.sqrt(np.mean(np.var(ratio, axis=0, ddof=1))))
        mean = float(np.mean(ratio))
        cv[f"{d}/{s:g}"] = {"predicted": predicted, "observed": observed, "mean_ratio": mean,
                            "workflow_observed": meta["summary"][f"{d}/{s:g}"]["observed_cv"]}
        print(f"delta {s:g}  {d:10s}: CV predicted {100 * predicted:.3f} %, observed {100 * observed:.3f} % "
              f"(workflow summary {100 * cv[f'{d}/{s:g}']['workflow_observed']:.3f} %), mean ratio {mean:.4f}")

# %% [markdown]
# ## How large the maximum over $N$ samples should be
#
# The per-mode maximum of Eq. 5.6 over $N$ independent samples has the distribution
# function $F(x) = [P(|G_{ii} - 1| < x)]^N$, so its quantiles follow from the gamma law
# above. It grows with $N$ (more draws reach further into the tails) and shrinks like
# $1/\sqrt{m+1}$ with the size of the reduced basis. The largest value over all modes is
# the maximum over about $N m$ draws.

# %%
def max_error_quantile(s, q, n_draws):
    """q-quantile of max over n_draws independent |G_ii - 1|."""
    law = gamma_of_diagonal(s)
    target = q ** (1.0 / n_draws)
    lo, hi = 0.0, 1.0
    for _ in range(80):  # bisection on P(|G-1| < x) = target
        x = 0.5 * (lo + hi)
        lo, hi = (x, hi) if law.cdf(1 + x) - law.cdf(max(1 - x, 0.0)) < target else (lo, x)
    return 0.5 * (lo + hi)


N_PAPER = 50
quantiles = {}
for s in deltas:
    pred = {q: max_error_quantile(s, q, N) for q in (0.05, 0.5, 0.95)}
    paper = {q: max_error_quantile(s, q, N_PAPER) for q in (0.05, 0.5, 0.95)}
    over_modes = max_error_quantile(s, 0.5, N * m)
    over_modes_paper = max_error_quantile(s, 0.5, N_PAPER * m)
    quantiles[f"{s:g}"] = {"predicted_per_mode_5_50_95": [pred[q] for q in (0.05, 0.5, 0.95)],
                           "predicted_per_mode_5_50_95_N50": [paper[q] for q in (0.05, 0.5, 0.95)],
                           "predicted_median_max_over_modes": over_modes,
                           "predicted_median_max_over_modes_N50": over_modes_paper}
    print(f"delta {s:g}: per-mode max error over N = {N}: predicted 5/50/95 % quantiles "
          f"{100 * pred[0.05]:.2f} / {100 * pred[0.5]:.2f} / {100 * pred[0.95]:.2f} %; "
          f"largest over the {m} modes ~ {100 * over_modes:.2f} %")
    for d in MODELS:
        e = max_error[d, s]
        quantiles[f"{s:g}"][d] = {"observed_per_mode_5_50_95": np.percentile(e, [5, 50, 95]).tolist(),
                                  "observed_max_over_modes": float(e.max()), "observed_min_over_modes": float(e.min())}
        p5, p50, p95 = np.percentile(e, [5, 50, 95])
        print(f"    {d:10s}: observed 5/50/95 % {100 * p5:.2f} / {100 * p50:.2f} / {100 * p95:.2f} %, "
              f"range {100 * e.min():.2f}-{100 * e.max():.2f} %")
    print(f"    with the dissertation's N = {N_PAPER} and the same m: per-mode 5/50/95 % "
          f"{100 * paper[0.05]:.2f} / {100 * paper[0.5]:.2f} / {100 * paper[0.95]:.2f} %, "
          f"largest over the modes ~ {100 * over_modes_paper:.2f} %")

# %% [markdown]
# ## The figure
#
# One panel per damping law; per mode, the largest error over the $N$ samples for each
# $\delta$. The thin dashed lines are the predicted median of that maximum (gamma law
# above); the shaded strips right of the last mode mark the ranges the dissertation reads
# from its Fig. 5.17 (below 5 % for $\delta$ = 0.1, 5-10 % for 0.3, 10-20 % for 0.5).

# %%
DISSERTATION_BANDS = {0.1: (0.0, 5.0), 0.3: (5.0, 10.0), 0.5: (10.0, 20.0)}
colours = {s: c for s, c in zip(deltas, ["C0", "C1", "C2", "C3", "C4"])}
mode = np.arange(1, m + 1)
top = 100 * max(float(max(e.max() for e in max_error.values())) * 1.1, 0.21)
fig, axes = plt.subplots(1, 3, figsize=(13.5, 4.2), sharey=True)
for ax, d in zip(axes, MODELS):
    for s in deltas:
        ax.plot(mode, 100 * max_error[d, s], ".", ms=3, color=colours[s], label=rf"$\delta$ = {s:g}")
        ax.axhline(100 * quantiles[f"{s:g}"]["predicted_per_mode_5_50_95"][1], color=colours[s], ls="--", lw=0.9)
        if s in DISSERTATION_BANDS:
            lo, hi = DISSERTATION_BANDS[s]
            ax.fill_between([1.03 * m, 1.09 * m], lo, hi, color=colours[s], alpha=0.45, lw=0)
    ax.set_xlim(0, 1.1 * m)  # room right of the modes for the dissertation's strips
    ax.set_ylim(0, top)
    ax.set_xlabel("lateral mode number (-)")
    ax.set_title(DAMPING_LABELS[d])
axes[0].set_ylabel(r"max$_k$ $|\xi_{det,i} - \xi_{rnd,ik}| / \xi_{det,i}$ (%)")
axes[0].legend(loc="upper left", ncol=3, markerscale=3)
figures.label_panels(axes)
fig.suptitle(f"W$_{{ob}}$ = {meta['wob_kN']:g} kN, m = {m} modes, N = {N} samples per $\\delta$ "
             f"({ctx.profile_name} profile); dashed: predicted median of the per-mode maximum; "
             f"strips right of the modes: ranges read in the dissertation", fontsize=10)
fig.tight_layout()

# %% [markdown]
# ## The registry's verdicts
#
# The claims of `config/claims.yaml` that name this figure, judged by the rules declared there
# before the run: the text, our value and the verdict, as the report shows them.

# %%
verdicts = ctx.claims(dispersion=ctx.input("dispersion", "dispersion"))

# %%
ctx.save(fig, {
    "wob_kN": meta["wob_kN"], "m": m, "samples": N, "dispersions": deltas,
    "natural_frequency_hz": omega / (2 * np.pi),
    **{f"max_relative_error_percent/{d}/{s:g}": 100 * max_error[d, s] for d in MODELS for s in deltas},
    "identity_error": identity_error, "coefficient_of_variation": cv, "max_error_quantiles": quantiles,
    "dissertation_bands_percent": {f"{s:g}": list(b) for s, b in DISSERTATION_BANDS.items()},
})

# %% [markdown]
# ## Comparison with the dissertation
#
# - *The error does not depend on the damping law.* In the dissertation's Fig. 5.17 the
#   three panels look alike; here this is exact (printed identity error at round-off),
#   because all three deterministic modal dampings are diagonal. Only the random streams
#   differ between the panels, so the per-mode points scatter differently, with the same
#   statistics.
# - *Coefficient of variation.* The printed per-mode CV matches
#   $\delta\sqrt{2/(m+1)}$: with $m$ = 243 it is about 0.9 %, 2.7 % and 4.5 % for
#   $\delta$ = 0.1, 0.3, 0.5. The dissertation's garbled germ recipe (docs/model_notes.md rows 6-7)
#   cannot be checked against this directly, but its bands below are consistent with it.
# - *The bands.* The dissertation reads below 5 % for $\delta$ = 0.1, about 5-10 % for 0.3
#   and 10-20 % for 0.5. Our per-mode maxima (printed quantiles and the figure) sit in
#   the same strips: for 0.1 everything is below 5 % (at most about 3.5 %); for 0.3 the
#   median per-mode maximum is near 5.8 % and the largest near 10-11 %; for 0.5 the
#   median is near 9.6 %, just below the strip, and the largest about 15-16 %. With
#   $N$ = 20 the bulk of the modes therefore sits in the lower part of each strip, or just
#   under it. With the dissertation's $N$ = 50 and the same basis the predicted 5-95 %
#   range of the per-mode maxima becomes about 5.1-8.9 % for 0.3 and 8.6-15 % for 0.5
#   (printed), which is what the dissertation describes: its strips are what Soize's
#   ensemble gives for $N \approx 50$ and a basis of a few hundred modes. These numbers are statistics of a maximum: they rise with $N$ (about
#   like the $1-1/(2N)$ quantile of $|G_{ii}-1|$) and fall like $1/\sqrt{m+1}$ with the
#   size of the basis, so they are not a property of $\delta$ alone and would change with
#   another reduction.
