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
# # Fig. 5.21 — stochastic frequency response with the polynomial lateral damping ($C_{L_3}$)
#
# Sec. 5.4.2 looks at the random damping in the frequency domain. One lateral plane of
# the reduced model is excited by the unbalance of the BHA at a constant rotation (no
# torsion, no wall contact, so the problem is linear), and the amplitude $|v|$ at the
# observation node (middle of the last BHA section) is computed from 0.05 to 3 Hz for
# every random damping matrix $\hat{\mathbf C} = \mathbf L^T \mathbf G \mathbf L$
# (Eq. 4.20) built on $C_{L_3}$. Each panel is one dispersion $\delta$ and shows the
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
# The reading, the statistics and the drawing are shared with Figs. 5.19 and 5.20 and live
# in `drillstring.plots.frf`; this notebook keeps what is said about them.

# %%
from drillstring import figures
from drillstring.plots import frf

figures.style()
ctx = figures.context("fig_5_21_frf_polynomial")
DAMPING = "polynomial"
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
# - *The dissertation's reading.* With the third law the response near the end of the
#   interval becomes sensitive to the uncertainty: the Prop band already widens there, and
#   the off-diagonal terms widen it visibly more, which the text relates to the size of
#   the damping terms. (The caption of Fig. 5.21 in the text names the second model; the
#   text and the figure order show it is the third.)
# - *Ours: not reproduced.* Between 2.6 and 3 Hz our bands are a fraction of a per cent
#   wide and the gap stays below about 0.5 % for every $\delta$ (printed), no more than with
#   $C_{L_1}$; the largest gap is again the anti-resonance near 0.64 Hz (quick profile
#   about 0.3, 0.8 and 3.9 % for $\delta$ = 0.1, 0.3, 0.5). The cause is visible in the
#   damping itself: over 0.05-3 Hz our $C_{L_3}$ gives 0.96-0.97 times the Rayleigh ratios
#   (printed), so Fig. 5.21 is nearly a copy of Fig. 5.19. The dissertation built
#   $C_{L_3}$ with explicit powers of $\mathbf M^{-1}\mathbf K$ (Eq. 4.14, printed with a
#   spurious $\mathbf M^{-1}$, docs/model_notes.md row 5) and itself warns that these powers lose
#   accuracy; we build it spectrally, which is exact. Large or inaccurate high-frequency
#   terms of its matrix would make the end of the interval sensitive, as it reports. This
#   is an explanation we cannot check without its matrices, not a finding.
# - *Bellos-Inman* stays within 0.4 % of the exact response (printed).
# - *Caveats* as in Fig. 5.19: $N$ = 8 samples in the quick profile (50 in the
#   dissertation); the grid is too coarse for the narrow low-frequency resonances (printed
#   one-mode estimate of how much of the highest peak is seen). Near 3 Hz the half-power
#   bandwidths (several tens of mHz) exceed the grid step, so the end of the interval is
#   resolved, and the absence of a sensitive region there is not a sampling artefact.
