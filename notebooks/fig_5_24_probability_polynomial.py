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
# # Fig. 5.24 — probability maps with the random polynomial lateral damping ($C_{L_3}$)
#
# Sec. 5.4.3 turns the dynamic maps of Sec. 5.3.3 into probability maps. At every point
# of a grid of weights on bit $W_{ob}$ and top-drive speeds $\Omega$ the reduced model
# (500 modes) is run $N$ times from the same initial state, each time with its own random
# lateral damping $\hat{\mathbf C} = \mathbf L^T \mathbf G \mathbf L$ (Eq. 4.20, dispersion
# $\delta$ = 0.3) built on $C_{L_3}$, and each run is classified from its steady window (last
# 20 %): severe torsional vibration when $S > 0.8$ (Eq. 5.2), backward whirl when the
# dominant whirl frequency at the observation node is negative (Eq. 5.3). Panel (a) is the
# share of severe runs, panel (b) the share of backward-whirl runs; runs that diverged
# are left out of $N$. The numbers in the cells are $N$. With a few tens of runs a share is
# itself uncertain, so the small panels (c) and (d) give the half-width of its 95 % Wilson
# score interval.
#
# Input: `probability/pmap_polynomial.nc` (`drillstring.maps.run_probability_shard` and the
# workflow's gather).

# %%
import json
import warnings

import numpy as np
import matplotlib.pyplot as plt
import xarray as xr

from drillstring import figures
from drillstring.stochastic import wilson_interval

figures.style()
ctx = figures.context("fig_5_24_probability_polynomial")
DAMPING = "polynomial"
LABELS = {"rayleigh": r"$C_{L_1}$ Rayleigh", "adapted": r"$C_{L_2}$ adapted Rayleigh",
          "polynomial": r"$C_{L_3}$ polynomial"}
threshold = ctx.params.analysis["severity_threshold"]

path = ctx.result(f"probability/pmap_{DAMPING}.nc")
with xr.open_dataset(path, engine="h5netcdf") as ds:
    pmap = ds.sel(damping=DAMPING).load()
if pmap.attrs.get("parameter_hash") != ctx.params.hash:
    warnings.warn(f"{path} was made with parameter_hash {pmap.attrs.get('parameter_hash')}, the current one is "
                  f"{ctx.params.hash}; rerun the probability shards of profile {ctx.profile_name}")
if json.loads(pmap.attrs["profile_document"])["probability_maps"] != ctx.profile.document["probability_maps"]:
    warnings.warn(f"{path} was made with another probability_maps section of profile {ctx.profile_name}")
wob = pmap["wob"].values  # kN
rpm = pmap["rpm"].values  # rpm
N = int(pmap.attrs["samples"])
duration = float(pmap.attrs["duration_s"])
delta = float(pmap.attrs["dispersion"])
valid = pmap["valid_count"].values
diverged = pmap["diverged_count"].values
p_severe = pmap["p_severe"].values
p_backward = pmap["p_backward"].values
p_contact = np.where(valid > 0, pmap["contact_count"].values / np.maximum(valid, 1), np.nan)
print(f"{path.name}: code {pmap.attrs.get('code_version')}, created {pmap.attrs.get('created')}")
print(f"profile {ctx.profile_name}: {LABELS[DAMPING]}, delta = {delta:g}, {wob.size} W_ob x {rpm.size} top speeds "
      f"({wob.min():g}-{wob.max():g} kN, {rpm.min():g}-{rpm.max():g} rpm), N = {N} samples per point "
      f"(MODEL_NOTES: 50), {duration:g} s per run (the dissertation: 100 s); "
      f"{int(diverged.sum())} of {int(N * wob.size * rpm.size)} runs diverged")

# %% [markdown]
# ## Checks of the stored shares and intervals
#
# The shares must equal count / valid runs, and the Wilson bounds must be those of
# `drillstring.stochastic.wilson_interval`; the half-width of the interval is what a
# reader should keep in mind when comparing two cells.

# %%
half = {}
for q in ("severe", "backward"):
    k = pmap[f"{q}_count"].values
    p = pmap[f"p_{q}"].values
    lo, hi = wilson_interval(k, valid)
    same = np.allclose(np.nan_to_num(p, nan=-1), np.nan_to_num(np.where(valid > 0, k / np.maximum(valid, 1), np.nan),
                                                                nan=-1))
    stored = np.nan_to_num(pmap[f"p_{q}_low"].values, nan=-1), np.nan_to_num(pmap[f"p_{q}_high"].values, nan=-1)
    same_bounds = np.allclose(stored[0], np.nan_to_num(lo, nan=-1)) and np.allclose(stored[1], np.nan_to_num(hi, nan=-1))
    half[q] = 0.5 * (pmap[f"p_{q}_high"].values - pmap[f"p_{q}_low"].values)
    print(f"P({q}): shares consistent with the counts: {same}; Wilson bounds reproduced: {same_bounds}; "
          f"half-width {np.nanmin(half[q]):.3f}-{np.nanmax(half[q]):.3f}")
z = 1.959963984540054
print(f"with N = {N}: a share of 0 or 1 has the interval [0, {z**2 / (N + z**2):.3f}] or [{N / (N + z**2):.3f}, 1]; "
      f"a share of 0.5 has half-width {0.5 * np.diff(wilson_interval(N / 2, N))[0]:.3f} "
      f"(50 samples would give {0.5 * np.diff(wilson_interval(25, 50))[0]:.3f})")

# %% [markdown]
# ## Map statistics
#
# *Never* / *always* / *mixed*: points where no run, every run, or only some runs show the
# phenomenon; the mixed points are where the random damping decides. The *stick-slip
# corner* is, as in the notebooks of Figs. 5.14-5.16, the quarter of the grid with the
# heavier weights on bit and the slower speeds ($W_{ob}$ at or above the grid median,
# $\Omega$ at or below it). The per-run arrays also tell how much the random damping moves
# the indices at one point (spread of $S$ and of the steady radial RMS over the runs) and
# whether severe runs and backward-whirl runs go together.

# %%
W, R = np.meshgrid(wob, rpm, indexing="ij")
corner = (W >= np.median(wob)) & (R <= np.median(rpm))
known = valid > 0


def classes(p):
    return {"never": int(np.sum(known & (p == 0))), "always": int(np.sum(known & (p == 1))),
            "mixed": int(np.sum(known & (p > 0) & (p < 1))), "unknown": int(np.sum(~known))}


def mean_over(a, where):
    return float(np.nanmean(a[where])) if np.any(where & np.isfinite(a)) else float("nan")


S_runs = pmap["sample_severity_index"].values  # (wob, rpm, sample), NaN where diverged
rms_runs = pmap["sample_radial_rms"].values
severe_runs = pmap["sample_severe"].values == 1
backward_runs = pmap["sample_backward_whirl"].values == 1
contact_runs = pmap["sample_contact"].values == 1
ok_runs = pmap["sample_diverged"].values == 0
with warnings.catch_warnings():
    warnings.simplefilter("ignore", RuntimeWarning)
    S_spread = np.nanmax(S_runs, axis=-1) - np.nanmin(S_runs, axis=-1)
    rms_cv = np.nanstd(rms_runs, axis=-1, ddof=1) / np.nanmean(rms_runs, axis=-1) if N > 1 else np.full(W.shape, np.nan)


def share(mask, where):
    return float(mask[where].mean()) if where.any() else float("nan")


summary = {
    "points": int(W.size), "samples": N, "duration_s": duration, "dispersion": delta,
    "severe": classes(p_severe), "backward": classes(p_backward),
    "mean_p_severe_in_corner": mean_over(p_severe, corner & known),
    "mean_p_severe_outside_corner": mean_over(p_severe, ~corner & known),
    "share_of_always_severe_points_in_corner": share(corner, known & (p_severe == 1)),
    "mean_p_backward_with_contact": mean_over(p_backward, known & (p_contact > 0)),
    "mean_p_backward_without_contact": mean_over(p_backward, known & (p_contact == 0)),
    "p_backward_given_severe_run": share(backward_runs, ok_runs & severe_runs),
    "p_backward_given_not_severe_run": share(backward_runs, ok_runs & ~severe_runs),
    "p_severe_given_contact_run_outside_corner": share(severe_runs, ok_runs & contact_runs & ~corner[..., None]),
    "p_severe_given_no_contact_run_outside_corner": share(severe_runs, ok_runs & ~contact_runs & ~corner[..., None]),
    "median_spread_of_S_over_runs": float(np.nanmedian(S_spread)) if np.isfinite(S_spread).any() else float("nan"),
    "largest_spread_of_S_over_runs": float(np.nanmax(S_spread)) if np.isfinite(S_spread).any() else float("nan"),
    "median_cv_of_radial_rms": float(np.nanmedian(rms_cv)) if np.isfinite(rms_cv).any() else float("nan"),
    "largest_wilson_half_width": float(np.nanmax([np.nanmax(half["severe"]), np.nanmax(half["backward"])])),
}
for q in ("severe", "backward"):
    c = summary[q]
    print(f"P({q}): never at {c['never']}, always at {c['always']}, mixed at {c['mixed']} of {W.size} points "
          f"({c['unknown']} without a valid run)")
print(f"mean P(severe) in the stick-slip corner {summary['mean_p_severe_in_corner']:.2f}, outside "
      f"{summary['mean_p_severe_outside_corner']:.2f}; share of always-severe points in the corner "
      f"{summary['share_of_always_severe_points_in_corner']:.2f}")
print(f"mean P(backward) where some run touches the wall {summary['mean_p_backward_with_contact']:.2f}, "
      f"where none does {summary['mean_p_backward_without_contact']:.2f}")
print(f"per run: P(backward | severe) {summary['p_backward_given_severe_run']:.2f}, "
      f"P(backward | not severe) {summary['p_backward_given_not_severe_run']:.2f}; outside the corner "
      f"P(severe | contact) {summary['p_severe_given_contact_run_outside_corner']:.2f}, "
      f"P(severe | no contact) {summary['p_severe_given_no_contact_run_outside_corner']:.2f}")
print(f"spread of S over the runs of a point: median {summary['median_spread_of_S_over_runs']:.3g}, "
      f"largest {summary['largest_spread_of_S_over_runs']:.3g}; coefficient of variation of the steady radial RMS: "
      f"median {100 * summary['median_cv_of_radial_rms']:.2f} %")

# %% [markdown]
# The map as characters, heaviest $W_{ob}$ on top like the figure: per point
# `P(severe)/P(backward)` in tenths (`0`-`9`, `X` for 1), `--` where no run is valid.

# %%
def tenth(p):
    return "-" if not np.isfinite(p) else ("X" if p >= 1 else str(int(np.floor(10 * p))))


text_map = [" ".join(f"{tenth(p_severe[i, j])}{tenth(p_backward[i, j])}" for j in range(rpm.size))
            for i in range(wob.size)]
print("W_ob (kN) | top speed " + " ".join(f"{r:g}" for r in rpm) + " rpm")
for i in range(wob.size - 1, -1, -1):
    print(f"{wob[i]:9g} | {text_map[i]}")

# %% [markdown]
# ## The figure

# %%
def edges(x, default_step):
    """Cell edges around the grid values (works for one value too)."""
    x = np.asarray(x, dtype=float)
    if x.size == 1:
        return np.array([x[0] - default_step / 2, x[0] + default_step / 2])
    mid = 0.5 * (x[1:] + x[:-1])
    return np.concatenate([[x[0] - (mid[0] - x[0])], mid, [x[-1] + (x[-1] - mid[-1])]])


rpm_edges, wob_edges = edges(rpm, 20.0), edges(wob, 40.0)
annotate = wob.size * rpm.size <= 144  # writing N in every cell stays readable up to about 12 x 12
cmap = plt.get_cmap("magma_r").copy()
cmap.set_bad("0.8")
cmap_h = plt.get_cmap("Greys").copy()
cmap_h.set_bad("0.8")

fig = plt.figure(figsize=(14.5, 5.4))
gs = fig.add_gridspec(2, 3, width_ratios=[1.0, 1.0, 0.55])
ax_s, ax_b = fig.add_subplot(gs[:, 0]), fig.add_subplot(gs[:, 1])
ax_hs, ax_hb = fig.add_subplot(gs[0, 2]), fig.add_subplot(gs[1, 2])
for ax, p, title in ((ax_s, p_severe, rf"P($S$ > {threshold:g})"), (ax_b, p_backward, "P(backward whirl)")):
    mesh = ax.pcolormesh(rpm_edges, wob_edges, np.ma.masked_invalid(p), cmap=cmap, vmin=0.0, vmax=1.0)
    bar = fig.colorbar(mesh, ax=ax, pad=0.02)
    bar.set_label(f"{title} (-)")
    if annotate:
        for i in range(wob.size):
            for j in range(rpm.size):
                dark = np.isfinite(p[i, j]) and p[i, j] > 0.55
                ax.text(rpm[j], wob[i], f"{p[i, j]:.2f}\nN={valid[i, j]}" if np.isfinite(p[i, j]) else f"N={valid[i, j]}",
                        ha="center", va="center", fontsize=8 if wob.size * rpm.size <= 36 else 6,
                        color="w" if dark else "k")
    ax.set_xticks(rpm)
    ax.set_yticks(wob)
    ax.set_xlabel(r"top speed $\Omega$ (rpm)")
    ax.set_ylabel("weight on bit $W_{ob}$ (kN)")
    ax.set_title(title)
    ax.grid(False)
for ax, h, title in ((ax_hs, half["severe"], rf"P($S$ > {threshold:g})"), (ax_hb, half["backward"], "P(backward)")):
    mesh = ax.pcolormesh(rpm_edges, wob_edges, np.ma.masked_invalid(h), cmap=cmap_h, vmin=0.0, vmax=0.5)
    fig.colorbar(mesh, ax=ax, pad=0.03).set_label("half-width (-)", fontsize=8)
    if wob.size * rpm.size <= 16:  # the small panels have room for numbers only on tiny grids
        for i in range(wob.size):
            for j in range(rpm.size):
                if np.isfinite(h[i, j]):
                    ax.text(rpm[j], wob[i], f"±{h[i, j]:.2f}", ha="center", va="center", fontsize=7,
                            color="w" if h[i, j] > 0.3 else "k")
    ax.set_title(f"Wilson 95 % half-width of {title}", fontsize=8)
    ax.set_xticks(rpm)
    ax.set_yticks(wob)
    ax.tick_params(labelsize=7)
    ax.set_ylabel("$W_{ob}$ (kN)", fontsize=8)
    ax.grid(False)
ax_hb.set_xlabel(r"$\Omega$ (rpm)", fontsize=8)
figures.label_panels([ax_s, ax_b, ax_hs, ax_hb])
fig.suptitle(f"Probability maps, random {LABELS[DAMPING]} damping ($\\delta$ = {delta:g}): N = {N} runs per point "
             f"({int(valid.min())}-{int(valid.max())} valid), {duration:g} s each ({ctx.profile_name} profile)",
             fontsize=10)
fig.tight_layout()

# %%
def listed(a):
    """2-D array as nested lists, NaN as None (valid JSON)."""
    return [[None if not np.isfinite(v) else float(v) for v in row] for row in np.asarray(a, dtype=float)]


ctx.save(fig, {
    "damping": DAMPING, "wob_kN": wob, "rpm": rpm, "samples": N, "dispersion": delta, "duration_s": duration,
    "p_severe": listed(p_severe), "p_backward": listed(p_backward), "p_contact": listed(p_contact),
    "valid_count": valid.astype(int).tolist(), "diverged_count": diverged.astype(int).tolist(),
    "wilson_half_width_severe": listed(half["severe"]), "wilson_half_width_backward": listed(half["backward"]),
    "summary": {k: None if isinstance(v, float) and not np.isfinite(v) else v for k, v in summary.items()},
    "text_map": text_map,
})

# %% [markdown]
# ## Comparison with the dissertation
#
# The dissertation reads three features from Fig. 5.24:
#
# - *A high-probability zone of severe torsional vibration that goes with backward
#   whirl.* Tested by the never/always/mixed counts, the mean P(severe) in the stick-slip
#   corner, and by P(backward | severe) against P(backward | not severe).
# - *Little impact-driven severity, despite frequent backward whirl*, unlike Figs. 5.22
#   and 5.23: outside the corner P(severe | contact) should be close to
#   P(severe | no contact) here, while it is larger in the other two maps.
# - *Backward whirl less frequent at high speeds, as in the deterministic map (Fig. 5.16),
#   slightly more frequent at low speeds.* Read from panel (b) and the text map along the
#   rows.
#
# Two remarks on our model. First, our $C_{L_3}$ is within about 4 % of the Rayleigh law over
# the whole frequency range that matters (see the notebooks of Figs. 5.18 and 5.21), so we
# expect this map to be close to Fig. 5.22, not a distinct picture; the dissertation's
# $C_{L_3}$, built with explicit matrix powers (Eq. 4.14, MODEL_NOTES row 5), damped its
# high modes more, which is how the text explains the rarer backward whirl at high speeds.
# Second, the random damping perturbs each law by the same relative amount (the diagonal
# moves by $G_{ii}$, Fig. 5.17), so differences between Figs. 5.22-5.24 come from the
# deterministic laws, not from the randomness.
#
# *What the quick profile shows.* The same as for Figs. 5.22 and 5.23: no severe run in
# 5 s runs (1 s steady window, shorter than a torsional period), backward whirl in every
# run at 220 kN and 80 rpm and in none elsewhere, and a spread of $S$ of order $10^{-4}$
# between the runs of one point. With 4 runs per point every share carries a Wilson
# half-width of about 0.25; the `paper` profile is needed for the comparison.
