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
# The reading, the statistics and the drawing live in `drillstring.plots.frf`; what the
# dissertation says about each law's figure is the member's text in `notebooks/index.yaml`.

# %%
from IPython.display import display

from drillstring import figures
from drillstring.plots import frf

figures.style()
ctx = figures.context(family="frf_band", default="fig_5_19_frf_rayleigh")
DAMPING = ctx.member["damping"]
print(ctx.describe())
display(ctx.markdown("title", heading=2))

# %%
bands = frf.read_frf_bands(ctx, DAMPING, ctx.input("frf_bands", "frf_bands.npz"))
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

# %%
display(ctx.markdown("claims"))
