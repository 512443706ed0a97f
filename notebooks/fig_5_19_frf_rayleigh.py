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
# # Fig. 5.19 — stochastic frequency response with the Rayleigh lateral damping ($C_{L_1}$)
#
# Sec. 5.4.2 looks at the random damping in the frequency domain. One lateral plane of
# the reduced model is excited by the unbalance of the BHA at a constant rotation (no
# torsion, no wall contact, so the problem is linear), and the amplitude $|v|$ at the
# observation node (middle of the last BHA section) is computed from 0.05 to 3 Hz for
# every random damping matrix $\hat{\mathbf C} = \mathbf L^T \mathbf G \mathbf L$
# (Eq. 4.20) built on $C_{L_1}$. Each panel is one dispersion $\delta$ and shows the
# envelope (minimum and maximum over the samples) of two responses:
#
# - *Prop*: only the diagonal of $\hat{\mathbf C}$ is kept, so the modal equations
#   decouple (a random but proportional damping);
# - *Non-prop*: the full $\hat{\mathbf C}$, solved exactly (one dense solve per frequency
#   and sample);
#
# and, dashed, the non-prop envelope again with the decoupling approximation of Bellos and
# Inman (Eqs. 5.7-5.12), which keeps each modal equation on its own and moves the
# coupling $\sum_{j\ne i}\hat C_{ij}\tilde\eta_j$ into it with the ratio
# $\tilde\eta_j/\tilde\eta_i$ of the uncoupled responses. (Eq. 5.12 prints this ratio as
# $h_i/h_j$; `drillstring.stochastic.frf_bellos_inman` uses the ratio of the uncoupled
# responses, forces included, which is what the hypothesis means.)
#
# Input: `frf_bands.npz` of the workflow (step `frf_bands`); the modal analysis below
# only serves to place the natural frequencies and their half-power bandwidths.

# %%
import numpy as np
import matplotlib.pyplot as plt
from threadpoolctl import threadpool_limits

from drillstring import figures
from drillstring.damping import damping_model
from drillstring.fem import DrillString
from drillstring.modal import modal_analysis
from drillstring.provenance import read_npz

figures.style()
ctx = figures.context("fig_5_19_frf_rayleigh")
DAMPING = "rayleigh"
LABELS = {"rayleigh": r"$C_{L_1}$ Rayleigh", "adapted": r"$C_{L_2}$ adapted Rayleigh",
          "polynomial": r"$C_{L_3}$ polynomial"}
arrays, meta = read_npz(ctx.result("frf_bands.npz"))
f = arrays["frequency_hz"]
deltas = [float(d) for d in meta["dispersions"]]
N, m = int(meta["samples"]), int(meta["m"])
deterministic = arrays[f"{DAMPING}/deterministic"]
KINDS = ("prop", "nonprop", "nonprop_bellos_inman")
band = {(s, k): (arrays[f"{DAMPING}/{s:g}/{k}/min"], arrays[f"{DAMPING}/{s:g}/{k}/max"]) for s in deltas for k in KINDS}
step_hz = float(np.mean(np.diff(f)))
print(f"profile {ctx.profile_name}: {LABELS[DAMPING]}, W_ob = {meta['wob_kN']:g} kN, m = {m} modes (one plane), "
      f"N = {N} samples per delta (the dissertation: 50), {f.size} frequencies {f[0]:g}-{f[-1]:g} Hz "
      f"(step {step_hz:.4f} Hz), observation node {meta['observation_node']}")
print(f"deterministic |v|: {deterministic.min():.3g}-{deterministic.max():.3g} m, largest at {f[np.argmax(deterministic)]:.3f} Hz")

# %% [markdown]
# ## Accuracy of the decoupling approximation and the gap between the bands
#
# The workflow stores two summaries per dispersion: the largest relative error of the
# Bellos-Inman response against the exact one over all samples and frequencies, and
# the largest relative distance between the upper edges of the non-prop and the prop
# bands. We add the error of the approximated envelope, the relative width of each band
# ($\max/\min - 1$), and where along the frequency axis the gap is largest, in three
# windows: below 1.8 Hz, near 2 Hz (1.8-2.2 Hz) and at the end of the interval (2.6-3 Hz).

# %%
WINDOWS = {"below 1.8 Hz": (0.0, 1.8), "1.8-2.2 Hz": (1.8, 2.2), "2.6-3 Hz": (2.6, 3.0 + 1e-9)}


def gap(s):
    """Relative distance of the non-prop band edges from the prop ones, the larger of the two edges."""
    (p_lo, p_hi), (n_lo, n_hi) = band[s, "prop"], band[s, "nonprop"]
    return np.maximum(np.abs(n_hi - p_hi) / p_hi, np.abs(n_lo - p_lo) / p_lo)


summary = {}
for s in deltas:
    stored = meta["summary"][f"{DAMPING}/{s:g}"]
    (n_lo, n_hi), (b_lo, b_hi) = band[s, "nonprop"], band[s, "nonprop_bellos_inman"]
    envelope_error = float(max(np.max(np.abs(b_lo - n_lo) / n_lo), np.max(np.abs(b_hi - n_hi) / n_hi)))
    g = gap(s)
    width = {k: band[s, k][1] / band[s, k][0] - 1.0 for k in ("prop", "nonprop")}
    by_window = {}
    for w_name, (a, b) in WINDOWS.items():
        inside = (f >= a) & (f < b)
        by_window[w_name] = {"max_gap": float(g[inside].max()),
                             "at_hz": float(f[inside][np.argmax(g[inside])]),
                             "mean_width_prop": float(width["prop"][inside].mean()),
                             "mean_width_nonprop": float(width["nonprop"][inside].mean())}
    summary[f"{s:g}"] = {**stored, "bellos_inman_envelope_max_relative_error": envelope_error,
                         "max_gap_either_edge": float(g.max()), "max_gap_at_hz": float(f[np.argmax(g)]),
                         "by_window": by_window}
    print(f"delta {s:g}: Bellos-Inman vs exact, largest relative error {100 * stored['bellos_inman_max_relative_error']:.3f} % "
          f"(per sample), {100 * envelope_error:.3f} % (envelope); gap of the upper edges "
          f"{100 * stored['nonprop_vs_prop_max_band_gap']:.2f} %, of either edge {100 * g.max():.2f} % at {f[np.argmax(g)]:.2f} Hz")
    for w_name, v in by_window.items():
        print(f"    {w_name:12s}: largest gap {100 * v['max_gap']:.2f} % at {v['at_hz']:.2f} Hz; mean band width "
              f"prop {100 * v['mean_width_prop']:.2f} %, non-prop {100 * v['mean_width_nonprop']:.2f} %")

# %% [markdown]
# ## Does the frequency grid resolve the resonances?
#
# At a resonance the response is inversely proportional to the damping, so that is where
# random damping matters most. The half-power bandwidth of mode $i$ is
# $2\xi_i f_i$, a few thousandths of a hertz for these laws in this band. We compare it
# with the distance from each natural frequency to the nearest point of the grid.

# %%
with threadpool_limits(limits=1, user_api="blas"):  # dense eigh is far slower with threads on a busy machine
    omega = modal_analysis(DrillString(ctx.params, ctx.profile["mesh.simulation"], meta["wob_kN"] * 1e3),
                           families=("y",)).families["y"].omega
f_n = omega / (2 * np.pi)
in_band = (f_n >= f[0]) & (f_n <= f[-1])
xi = damping_model(ctx.params, DAMPING, float(omega[0])).ratio(omega[in_band])
half_power = 2 * xi * f_n[in_band]
miss = np.min(np.abs(f_n[in_band][:, None] - f[None, :]), axis=1) / (0.5 * half_power)
resolution = {"modes_in_band": int(in_band.sum()), "half_power_bandwidth_hz_min": float(half_power.min()),
              "half_power_bandwidth_hz_max": float(half_power.max()), "grid_step_hz": step_hz,
              "modes_with_a_grid_point_within_half_bandwidth": int(np.sum(miss <= 1.0)),
              "median_distance_in_half_bandwidths": float(np.median(miss))}
# the highest sampled peak: how far from its natural frequency, and how much of the true peak it shows
top = int(np.argmax(deterministic))
k_top = int(np.argmin(np.abs(f_n[in_band] - f[top])))
offset = abs(f[top] - f_n[in_band][k_top]) / (0.5 * half_power[k_top])
resolution.update({"highest_sampled_peak_hz": float(f[top]), "its_mode_hz": float(f_n[in_band][k_top]),
                   "its_distance_in_half_bandwidths": float(offset),
                   "single_mode_estimate_of_sampled_over_true_peak": float(1 / np.sqrt(1 + offset**2))})
print(f"highest sampled peak {f[top]:.4f} Hz, {offset:.1f} half-bandwidths from the mode at {f_n[in_band][k_top]:.4f} Hz: "
      f"by a one-mode estimate the grid shows about {100 / np.sqrt(1 + offset**2):.0f} % of the true resonant amplitude")
print(f"{resolution['modes_in_band']} lateral modes between {f[0]:g} and {f[-1]:g} Hz; half-power bandwidths "
      f"{1e3 * half_power.min():.2f}-{1e3 * half_power.max():.2f} mHz against a grid step of {1e3 * step_hz:.1f} mHz; "
      f"{resolution['modes_with_a_grid_point_within_half_bandwidth']} modes have a grid point within half a bandwidth, "
      f"median distance {np.median(miss):.1f} half-bandwidths")

# %% [markdown]
# ## Where the gap comes from: resonances, anti-resonances, modal overlap
#
# A relative gap is large where the response is small: at an anti-resonance the
# contributions of neighbouring modes cancel, and a small change of any of them changes
# the remainder by a large fraction. We therefore split the grid points into local maxima
# (peaks) and local minima (dips) of the deterministic response and give the largest gap
# on each. The spacing of neighbouring modes in units of their mean half-power bandwidth
# (the *modal overlap*; below about 1 two peaks merge) tells where off-diagonal damping can
# couple resonances at all. Last, how far this law's ratio is from the Rayleigh law,
# $C_{L_1}$, in the band.

# %%
f_band = f_n[in_band]
overlap = np.diff(f_band) / (0.5 * (half_power[1:] + half_power[:-1]))
inner = np.arange(1, f.size - 1)
peaks = inner[(deterministic[inner] > deterministic[inner - 1]) & (deterministic[inner] > deterministic[inner + 1])]
dips = inner[(deterministic[inner] < deterministic[inner - 1]) & (deterministic[inner] < deterministic[inner + 1])]
where = {}
for s in deltas:
    g = gap(s)
    at = int(np.argmax(g))
    nearest = int(np.argmin(np.abs(f_band - f[at])))
    where[f"{s:g}"] = {"max_gap_on_peaks": float(g[peaks].max()), "at_peak_hz": float(f[peaks][np.argmax(g[peaks])]),
                       "max_gap_on_dips": float(g[dips].max()), "at_dip_hz": float(f[dips][np.argmax(g[dips])]),
                       "largest_gap_point_is_a_dip": bool(at in dips),
                       "largest_gap_point_response_m": float(deterministic[at]),
                       "largest_gap_point_distance_to_nearest_mode_in_half_bandwidths":
                           float(abs(f_band[nearest] - f[at]) / (0.5 * half_power[nearest]))}
    w = where[f"{s:g}"]
    print(f"delta {s:g}: largest gap on the {peaks.size} peaks {100 * w['max_gap_on_peaks']:.2f} % "
          f"(at {w['at_peak_hz']:.2f} Hz), on the {dips.size} dips {100 * w['max_gap_on_dips']:.2f} % "
          f"(at {w['at_dip_hz']:.2f} Hz); the overall largest is {'a dip' if w['largest_gap_point_is_a_dip'] else 'not a dip'} "
          f"(|v_det| = {w['largest_gap_point_response_m']:.2g} m, "
          f"{w['largest_gap_point_distance_to_nearest_mode_in_half_bandwidths']:.0f} half-bandwidths from the nearest mode)")
low = f_band[1:] < 1.5
print(f"neighbouring modes closer than 1.5 bandwidths: {int(np.sum(overlap[low] < 1.5))} of {int(low.sum())} pairs "
      f"below 1.5 Hz, {int(np.sum(overlap[~low] < 1.5))} of {int((~low).sum())} above")
xi_rayleigh = damping_model(ctx.params, "rayleigh", float(omega[0])).ratio(omega[in_band])
relative_to_rayleigh = xi / xi_rayleigh
if DAMPING != "rayleigh":
    print(f"xi of {DAMPING} / xi of rayleigh over the band: {relative_to_rayleigh.min():.3f}-"
          f"{relative_to_rayleigh.max():.3f}; "
          + ", ".join(f"at {x:g} Hz {np.interp(x, f_band, relative_to_rayleigh):.3f}" for x in (0.65, 2.0, 2.8)))

# %% [markdown]
# ## The figure
#
# Upper row: the envelopes of $|v|$ at the observation node on a logarithmic scale, with
# the natural frequencies as ticks along the bottom edge. The bands are narrow on this
# scale, so the lower row draws the same envelopes relative to the deterministic
# response, $|v|/|v_{det}| - 1$.

# %%
COLOURS = {"prop": "k", "nonprop": "C0", "nonprop_bellos_inman": "C4"}
fig, axes = plt.subplots(2, len(deltas), figsize=(4.6 * len(deltas), 7.0), sharex=True, sharey="row",
                         gridspec_kw={"height_ratios": [1.5, 1.0]})
axes = np.atleast_2d(axes.T).T if len(deltas) == 1 else axes
rel_max = 0.0
for j, s in enumerate(deltas):
    ax, ax_r = axes[0, j], axes[1, j]
    lo, hi = band[s, "prop"]
    ax.fill_between(f, lo, hi, color="0.75", lw=0)
    ax.plot(f, lo, color=COLOURS["prop"], lw=0.7)
    ax.plot(f, hi, color=COLOURS["prop"], lw=0.7, label="Prop (diagonal of $\\hat{C}$)")
    lo, hi = band[s, "nonprop"]
    ax.fill_between(f, lo, hi, color=COLOURS["nonprop"], alpha=0.3, lw=0)
    ax.plot(f, lo, color=COLOURS["nonprop"], lw=0.9)
    ax.plot(f, hi, color=COLOURS["nonprop"], lw=0.9, label="Non-prop (full $\\hat{C}$, exact)")
    lo, hi = band[s, "nonprop_bellos_inman"]
    ax.plot(f, lo, color=COLOURS["nonprop_bellos_inman"], ls=(0, (3, 2)), lw=0.9)
    ax.plot(f, hi, color=COLOURS["nonprop_bellos_inman"], ls=(0, (3, 2)), lw=0.9, label="Non-prop, Bellos-Inman")
    ax.plot(f_n[in_band], np.full(in_band.sum(), 0.0), "|", color="0.4", ms=4, mew=0.6,
            transform=ax.get_xaxis_transform(), clip_on=False)
    ax.set_yscale("log")
    ax.set_title(rf"$\delta$ = {s:g}: largest gap Non-prop/Prop {100 * summary[f'{s:g}']['max_gap_either_edge']:.1f} %,"
                 "\n"
                 rf"largest Bellos-Inman error {100 * summary[f'{s:g}']['bellos_inman_max_relative_error']:.2f} %")
    for k in KINDS:
        lo, hi = band[s, k]
        r_lo, r_hi = 100 * (lo / deterministic - 1), 100 * (hi / deterministic - 1)
        rel_max = max(rel_max, float(np.max(np.abs(r_lo))), float(np.max(np.abs(r_hi))))
        if k == "prop":  # on top of the non-prop band, so the blue shows where Non-prop is wider
            ax_r.fill_between(f, r_lo, r_hi, color="0.6", alpha=0.6, lw=0, zorder=3)
            ax_r.plot(f, r_lo, color="k", lw=0.7, zorder=3)
            ax_r.plot(f, r_hi, color="k", lw=0.7, zorder=3)
        elif k == "nonprop":
            ax_r.fill_between(f, r_lo, r_hi, color=COLOURS[k], alpha=0.45, lw=0, zorder=2)
            ax_r.plot(f, r_lo, color=COLOURS[k], lw=1.0, zorder=2)
            ax_r.plot(f, r_hi, color=COLOURS[k], lw=1.0, zorder=2)
        else:
            ax_r.plot(f, r_lo, color=COLOURS[k], ls=(0, (3, 2)), lw=0.9, zorder=4)
            ax_r.plot(f, r_hi, color=COLOURS[k], ls=(0, (3, 2)), lw=0.9, zorder=4)
    ax_r.axhline(0.0, color="0.3", lw=0.6)
    ax_r.set_xlabel("excitation frequency (Hz)")
    ax_r.set_xlim(f[0], f[-1])
axes[0, 0].set_ylabel("$|v|$ at the observation node (m)")
axes[1, 0].set_ylabel(r"$|v| / |v_{det}| - 1$ (%)")
axes[1, 0].set_ylim(-1.05 * rel_max, 1.05 * rel_max)
axes[0, 0].legend(loc="lower right", fontsize=8)
figures.label_panels(axes[0])
fig.suptitle(f"{LABELS[DAMPING]}: envelopes over N = {N} samples, W$_{{ob}}$ = {meta['wob_kN']:g} kN, "
             f"{f.size} frequencies ({ctx.profile_name} profile); ticks at the bottom: natural frequencies", fontsize=10)
fig.tight_layout()

# %%
def thin(a, n=2000):
    """At most n points of a curve (the grid here is far smaller; kept for larger profiles)."""
    a = np.asarray(a)
    return a if a.size <= n else a[np.linspace(0, a.size - 1, n).astype(int)]


ctx.save(fig, {
    "damping": DAMPING, "wob_kN": meta["wob_kN"], "samples": N, "m": m, "dispersions": deltas,
    "frequency_hz": thin(f), "deterministic_m": thin(deterministic),
    **{f"{k}/{s:g}/{edge}_m": thin(band[s, k][i]) for s in deltas for k in KINDS for i, edge in enumerate(("min", "max"))},
    "natural_frequencies_in_band_hz": f_n[in_band], "summary": summary, "resolution": resolution,
    "gap_location": where, "xi_relative_to_rayleigh": relative_to_rayleigh,
})

# %% [markdown]
# ## Comparison with the dissertation
#
# - *Size of the effect.* The dissertation finds that none of the three dispersions
#   changes the response much, although the diagonal errors at $\delta$ = 0.5 are large
#   (Fig. 5.17). We agree: on the logarithmic scale of the upper row the Prop, Non-prop and
#   Bellos-Inman envelopes lie on top of each other, and relative to the deterministic
#   response the bands are at most a few per cent wide (lower row). The exact Non-prop band
#   is wider than the Prop one and the gap grows with $\delta$ (printed; quick profile
#   about 0.8, 2.0 and 3.2 % for $\delta$ = 0.1, 0.3, 0.5).
# - *Where the gap is.* The text sees a small gap only at the largest dispersion near
#   2 Hz. We do not find it there: between 1.8 and 2.2 Hz the gap stays below 1 % for every
#   $\delta$ (printed), because above about 1.5 Hz neighbouring modes overlap (spacing of
#   about one half-power bandwidth or less, printed counts) and the unbalance response at the
#   BHA flattens to a mass line near 0.018 m that hardly depends on damping. Our largest
#   relative gap lies at an anti-resonance near 0.64 Hz, where $|v|$ is small and a
#   cancellation of modal contributions magnifies any change; on the sampled peaks the gap
#   stays below 0.5 %. The positions of the modes depend on open inputs (stabiliser
#   positions and stiffness, MODEL_NOTES §2), so a gap "near 2 Hz" in the dissertation may
#   be an anti-resonance of its own model that ours places elsewhere.
# - *Bellos-Inman.* Its largest error against the exact solution is below 0.5 % for every
#   $\delta$ (printed), far smaller than the gap it is meant to capture. The decoupling
#   works because the off-diagonal terms are small: their standard deviation is
#   $\sigma = \delta/\sqrt{m+1}$ times the geometric mean of the two diagonal terms, about
#   2 % for $\delta$ = 0.3 and $m$ = 243.
# - *Caveats.* The envelopes are over $N$ samples (8 in the quick profile, 50 in the
#   dissertation) and widen with $N$. The frequency grid does not resolve the resonances
#   below about 1 Hz, whose half-power bandwidths ($2\xi_i f_i$, well under 1 mHz at
#   0.1-0.3 Hz) are far narrower than the grid step: the highest sampled peak shows only a
#   fraction of the resonant amplitude (printed one-mode estimate), and the band width at
#   the true peaks, where $|v| \propto 1/\xi$ and the damping matters most, is not seen.
#   The `paper` profile's 0.01 Hz step improves but does not remove this.
