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
# # Fig. 5.18 — damping ratios read from the diagonal of random damping matrices
#
# The companion of Fig. 5.17: instead of the largest error, every sampled ratio
# $\xi_{rnd,ik} = \hat C_{k,ii} / (2\omega_i)$ (Eq. 5.5) is drawn over the natural
# frequency of its mode, on top of the deterministic law $\xi(\omega)$, for the three
# dispersions $\delta$ = 0.1, 0.3, 0.5 and one column per lateral damping law, at
# $W_{ob}$ = 220 kN. The upper row is the figure of the dissertation; the lower row divides
# by the deterministic ratio, which makes the three dispersions easy to tell apart
# ($\xi_{rnd}/\xi_{det} = G_{ii}$ exactly, see the notebook of Fig. 5.17).
#
# Input: `dispersion.npz` of the workflow (step `dispersion`).

# %%
import numpy as np
import matplotlib.pyplot as plt

from drillstring import figures
from drillstring.damping import MODELS
from drillstring.plots import DAMPING_LABELS
from drillstring.results.files import read_npz

figures.style()
ctx = figures.context("fig_5_18_dispersion_ratios")
arrays, meta = read_npz(ctx.input("dispersion", "dispersion"))
omega = arrays["omega"]
f_n = omega / (2 * np.pi)
m, N, deltas = int(meta["m"]), int(meta["samples"]), [float(d) for d in meta["dispersions"]]
xi_det = {d: arrays[f"{d}/xi_det"] for d in MODELS}
xi_rnd = {(d, s): arrays[f"{d}/{s:g}/xi_samples"] for d in MODELS for s in deltas}  # (N, m)
print(f"profile {ctx.profile_name}: W_ob = {meta['wob_kN']:g} kN, m = {m} lateral modes "
      f"({f_n[0]:.3f}-{f_n[-1]:.2f} Hz), N = {N} samples per delta (the dissertation: 50)")

# %% [markdown]
# ## Does the sampled cloud keep the shape of the law?
#
# For each law: the range of the deterministic ratio, the frequency of its minimum, and,
# per dispersion, the spread of the sampled ratios and whether the ordering of the modes
# by damping survives (Spearman rank correlation between $\xi_{det}$ and each sample).

# %%
def rank(a):
    return np.argsort(np.argsort(a, axis=-1), axis=-1).astype(float)


trend = {}
for d in MODELS:
    x = xi_det[d]
    i_min = int(np.argmin(x))
    print(f"{d:10s}: xi_det {100 * x.min():.3f}-{100 * x.max():.3f} %, minimum at {f_n[i_min]:.2f} Hz (mode {i_min + 1})")
    for s in deltas:
        r = xi_rnd[d, s] / x
        rd, rs = rank(x), rank(xi_rnd[d, s])
        rho = np.array([np.corrcoef(rd, rs[k])[0, 1] for k in range(N)])
        lo, hi = np.percentile(r, [2.5, 97.5])
        trend[f"{d}/{s:g}"] = {"ratio_2_5_percent": float(lo), "ratio_97_5_percent": float(hi),
                               "ratio_min": float(r.min()), "ratio_max": float(r.max()),
                               "spearman_min": float(rho.min())}
        print(f"    delta {s:g}: xi_rnd/xi_det 95 % of the draws in {lo:.3f}-{hi:.3f} "
              f"(all in {r.min():.3f}-{r.max():.3f}); smallest rank correlation with xi_det {rho.min():.4f}")

# %% [markdown]
# ## The figure
#
# Each dot is one mode of one sample; the black line is the deterministic law at the
# natural frequencies. The largest dispersion is drawn first, so the smaller ones stay
# visible on top of it.

# %%
colours = {s: c for s, c in zip(deltas, ["C0", "C1", "C2", "C3", "C4"])}
fig, axes = plt.subplots(2, 3, figsize=(13.5, 7.0), sharex=True, gridspec_kw={"height_ratios": [1.6, 1.0]})
for j, d in enumerate(MODELS):
    ax, ax_r = axes[0, j], axes[1, j]
    for s in sorted(deltas, reverse=True):
        x_all = np.broadcast_to(f_n, xi_rnd[d, s].shape).ravel()
        ax.plot(x_all, 100 * xi_rnd[d, s].ravel(), ".", ms=1.6, color=colours[s], alpha=0.6, rasterized=True)
        ax_r.plot(x_all, (xi_rnd[d, s] / xi_det[d]).ravel(), ".", ms=1.6, color=colours[s], alpha=0.6,
                  rasterized=True)
    ax.plot(f_n, 100 * xi_det[d], "k-", lw=1.2)
    ax_r.axhline(1.0, color="k", lw=1.0)
    ax.set_title(DAMPING_LABELS[d])
    ax.set_ylim(0, None)
    ax_r.set_xlabel("natural frequency (Hz)")
    ax_r.set_xlim(0, f_n[-1] * 1.02)
axes[0, 0].set_ylabel(r"damping ratio $\xi$ (%)")
axes[1, 0].set_ylabel(r"$\xi_{rnd}/\xi_{det}$ (-)")
r_lim = max(abs(v - 1) for t in trend.values() for v in (t["ratio_min"], t["ratio_max"])) * 1.05
for ax_r in axes[1]:
    ax_r.set_ylim(1 - r_lim, 1 + r_lim)
handles = [plt.Line2D([], [], color="k", lw=1.2, label=r"deterministic $\xi(\omega_i)$")]
handles += [plt.Line2D([], [], ls="none", marker="o", ms=4, color=colours[s], label=rf"$\delta$ = {s:g}")
            for s in deltas]
axes[0, 0].legend(handles=handles, loc="upper left")
figures.label_panels(axes[0])
fig.suptitle(f"W$_{{ob}}$ = {meta['wob_kN']:g} kN, m = {m} modes, N = {N} samples per $\\delta$ "
             f"({ctx.profile_name} profile)", fontsize=10)
fig.tight_layout()

# %%
ctx.save(fig, {
    "wob_kN": meta["wob_kN"], "m": m, "samples": N, "dispersions": deltas,
    "natural_frequency_hz": f_n,
    **{f"xi_det_percent/{d}": 100 * xi_det[d] for d in MODELS},
    # one curve of m points per sample
    **{f"xi_rnd_percent/{d}/{s:g}": 100 * xi_rnd[d, s] for d in MODELS for s in deltas},
    "trend": trend,
})

# %% [markdown]
# ## Comparison with the dissertation
#
# - *The trend of each law survives the randomness.* The dissertation sees the sampled
#   ratios follow each law without breaking its shape, even at $\delta$ = 0.5. Here this
#   is a direct consequence of $\xi_{rnd}/\xi_{det} = G_{ii}$ with a per-mode coefficient
#   of variation $\delta\sqrt{2/(m+1)}$ (under 5 % for $m$ = 243): even for $\delta$ = 0.5
#   the printed 95 % range of the ratio is within about ±9 %, while each law varies by a
#   factor of about 4 (adapted) to 17 (Rayleigh, polynomial) over the modes. The printed
#   rank correlations show that the ordering of the modes by damping is barely disturbed.
# - *Fig. 5.17 versus Fig. 5.18.* The lower row is the same information as Fig. 5.17
#   before the maximum over the samples is taken: the cloud of the ratio has the same
#   width at every frequency and for every law. The upper row hides this, because the
#   same relative spread looks larger where the ratio itself is large (the high modes of
#   $C_{L_1}$ and $C_{L_3}$).
# - *What is not in this figure.* The diagonal carries only a small part of the
#   randomness: most of $\mathrm E\|\mathbf G - \mathbf I\|_F^2 = m\delta^2$ lies in the
#   off-diagonal terms, which couple the modes and which Figs. 5.19-5.21 examine.
