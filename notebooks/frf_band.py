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
# # Stochastic frequency responses (family notebook of Figs. 5.19–5.21)
#
# One notebook for the three FRF-band figures of Sec. 5.4.2, one per lateral damping law of
# chapter 4, around which the damping is made random. The member of the family is the law
# (`damping`: `rayleigh` for Fig. 5.19, `adapted` for Fig. 5.20, `polynomial` for Fig. 5.21).
# The workflow passes the member, the file to read and the member's prose
# (`notebooks/index.yaml`) in the job (`DRILLSTRING_JOB`); opened without a job, the notebook
# draws its default member, **Fig. 5.19 (Rayleigh)**, from the default result paths (set
# `DRILLSTRING_FIGURE=fig_5_20_frf_adapted` for another member).
#
# Sec. 5.4.2 looks at the random damping in the frequency domain. One lateral plane of
# the reduced model is excited by the unbalance of the BHA at a constant rotation (no
# torsion, no wall contact, so the problem is linear), and the amplitude $|v|$ at the
# observation node (middle of the last BHA section) is computed from 0.05 to 3 Hz for
# every random damping matrix $\hat{\mathbf C} = \mathbf L^T \mathbf G \mathbf L$
# (Eq. 4.20) built on the member's law. Each panel is one dispersion $\delta$ and shows the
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
# Input: `frf_bands`, the `frf_bands.npz` of the workflow (step `frf_bands`), which holds the
# bands of every law; the modal analysis below only serves to place the natural frequencies
# and their half-power bandwidths.
#
# The bands are computed by `drillstring.stochastic.unbalance_frf_bands` (the workflow step);
# the reading and the statistics below are functions of `drillstring.frf_analysis`, the drawing
# is `drillstring.plots.frf`; what the dissertation says about each law's figure is the
# member's text in `notebooks/index.yaml`.

# %%
import numpy as np
from IPython.display import display

from drillstring import figures, frf_analysis
from drillstring.fem import DrillString
from drillstring.plots import DAMPING_LABELS, frf

figures.style()
ctx = figures.context(family="frf_band", default="fig_5_19_frf_rayleigh")
DAMPING = ctx.member["damping"]
print(ctx.describe())
display(ctx.markdown("title", heading=2))

# %%
bands = frf_analysis.read_frf_bands(ctx, DAMPING, ctx.input("frf_bands", "frf_bands"))
f, det = bands.frequency_hz, bands.deterministic
print(f"profile {ctx.profile_name}: {DAMPING_LABELS[DAMPING]}, W_ob = {bands.wob_kN:g} kN, m = {bands.modes} modes "
      f"(one plane), N = {bands.samples} samples per delta (the dissertation: 50), {f.size} frequencies "
      f"{f[0]:g}-{f[-1]:g} Hz (step {bands.step_hz:.4f} Hz), observation node {bands.meta['observation_node']}")
print(f"deterministic |v|: {det.min():.3g}-{det.max():.3g} m, largest at {f[np.argmax(det)]:.3f} Hz")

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
summary = frf_analysis.band_summary(bands)
for delta, v in summary.items():
    print(f"delta {delta}: Bellos-Inman vs exact, largest relative error "
          f"{100 * v['bellos_inman_max_relative_error']:.3f} % (per sample), "
          f"{100 * v['bellos_inman_envelope_max_relative_error']:.3f} % (envelope); gap of the upper edges "
          f"{100 * v['nonprop_vs_prop_max_band_gap']:.2f} %, of either edge "
          f"{100 * v['max_gap_either_edge']:.2f} % at {v['max_gap_at_hz']:.2f} Hz")
    for window, w in v["by_window"].items():
        print(f"    {window:12s}: largest gap {100 * w['max_gap']:.2f} % at {w['at_hz']:.2f} Hz; "
              f"mean band width prop {100 * w['mean_width_prop']:.2f} %, "
              f"non-prop {100 * w['mean_width_nonprop']:.2f} %")

# %% [markdown]
# ## Does the frequency grid resolve the resonances?
#
# At a resonance the response is inversely proportional to the damping, so that is where
# random damping matters most. The half-power bandwidth of mode $i$ is
# $2\xi_i f_i$, a few thousandths of a hertz for these laws in this band. We compare it
# with the distance from each natural frequency to the nearest point of the grid.

# %%
omega_y = ctx.modal(DrillString(ctx.params, ctx.profile["mesh.simulation"], bands.wob_kN * 1e3)).families["y"].omega
modes = frf_analysis.modes_in_band(ctx.params, bands.damping, omega_y, bands.frequency_hz)
resolution = frf_analysis.grid_resolution(bands, modes)
r = resolution  # a short name for the lines below
print(f"highest sampled peak {r['highest_sampled_peak_hz']:.4f} Hz, {r['its_distance_in_half_bandwidths']:.1f} "
      f"half-bandwidths from the mode at {r['its_mode_hz']:.4f} Hz: by a one-mode estimate the grid shows about "
      f"{100 * r['single_mode_estimate_of_sampled_over_true_peak']:.0f} % of the true resonant amplitude")
print(f"{r['modes_in_band']} lateral modes between {f[0]:g} and {f[-1]:g} Hz; half-power bandwidths "
      f"{1e3 * r['half_power_bandwidth_hz_min']:.2f}-{1e3 * r['half_power_bandwidth_hz_max']:.2f} mHz against a "
      f"grid step of {1e3 * r['grid_step_hz']:.1f} mHz; {r['modes_with_a_grid_point_within_half_bandwidth']} modes "
      f"have a grid point within half a bandwidth, median distance "
      f"{r['median_distance_in_half_bandwidths']:.1f} half-bandwidths")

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
where = frf_analysis.gap_location(bands, modes)
peaks, dips = frf_analysis.peaks_and_dips(det)
for delta, w in where.items():
    print(f"delta {delta}: largest gap on the {peaks.size} peaks {100 * w['max_gap_on_peaks']:.2f} % "
          f"(at {w['at_peak_hz']:.2f} Hz), on the {dips.size} dips {100 * w['max_gap_on_dips']:.2f} % "
          f"(at {w['at_dip_hz']:.2f} Hz); the overall largest is "
          f"{'a dip' if w['largest_gap_point_is_a_dip'] else 'not a dip'} "
          f"(|v_det| = {w['largest_gap_point_response_m']:.2g} m, "
          f"{w['largest_gap_point_distance_to_nearest_mode_in_half_bandwidths']:.0f} half-bandwidths "
          f"from the nearest mode)")
close = frf_analysis.close_mode_pairs(modes, split_hz=1.5, limit=1.5)
print(f"neighbouring modes closer than 1.5 bandwidths: {close['below']['close']} of {close['below']['pairs']} "
      f"pairs below 1.5 Hz, {close['above']['close']} of {close['above']['pairs']} above")
if DAMPING != "rayleigh":
    rel = modes.relative_to_rayleigh
    print(f"xi of {DAMPING} / xi of rayleigh over the band: {rel.min():.3f}-{rel.max():.3f}; "
          + ", ".join(f"at {x:g} Hz {modes.relative_to_rayleigh_at(x):.3f}" for x in (0.65, 2.0, 2.8)))

# %% [markdown]
# ## The figure
#
# Upper row: the envelopes of $|v|$ at the observation node on a logarithmic scale, with
# the natural frequencies as ticks along the bottom edge. The bands are narrow on this
# scale, so the lower row draws the same envelopes relative to the deterministic
# response, $|v|/|v_{det}| - 1$.

# %%
fig = frf.draw_frf_bands(bands, modes, summary)

# %% [markdown]
# ## The registry's verdicts
#
# The claims of `config/claims.yaml` that name this figure, judged by the rules declared there
# before the run: the text, our value and the verdict, as the report shows them.

# %%
verdicts = ctx.claims(frf_bands=ctx.input("frf_bands", "frf_bands"))

# %%
ctx.save(fig, frf_analysis.frf_band_data(bands, modes, summary, resolution, where))

# %% [markdown]
# ## Comparison with the dissertation

# %%
display(ctx.markdown("claims"))
