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
#
# The reading, the statistics and the drawing are shared with Figs. 5.20 and 5.21 and live
# in `drillstring.plots.frf`; this notebook keeps what is said about them.

# %%
from drillstring import figures
from drillstring.plots import frf

figures.style()
ctx = figures.context("fig_5_19_frf_rayleigh")
DAMPING = "rayleigh"
bands = frf.read_frf_bands(ctx, DAMPING)
print(bands.describe())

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
summary = frf.band_summary(bands)
print(frf.describe_band_summary(summary))

# %% [markdown]
# ## Does the frequency grid resolve the resonances?
#
# At a resonance the response is inversely proportional to the damping, so that is where
# random damping matters most. The half-power bandwidth of mode $i$ is
# $2\xi_i f_i$, a few thousandths of a hertz for these laws in this band. We compare it
# with the distance from each natural frequency to the nearest point of the grid.

# %%
modes = frf.modes_in_band(ctx, bands)
resolution = frf.grid_resolution(bands, modes)
print(frf.describe_resolution(bands, resolution))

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
where = frf.gap_location(bands, modes)
print(frf.describe_gap_location(bands, modes, where))

# %% [markdown]
# ## The figure
#
# Upper row: the envelopes of $|v|$ at the observation node on a logarithmic scale, with
# the natural frequencies as ticks along the bottom edge. The bands are narrow on this
# scale, so the lower row draws the same envelopes relative to the deterministic
# response, $|v|/|v_{det}| - 1$.

# %%
fig = frf.draw_frf_bands(bands, modes, summary)

# %%
ctx.save(fig, frf.frf_band_data(bands, modes, summary, resolution, where))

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
#   positions and stiffness, docs/model_notes.md §2), so a gap "near 2 Hz" in the dissertation may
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
