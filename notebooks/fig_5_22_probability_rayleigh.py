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
# # Fig. 5.22 — probability maps with the random Rayleigh lateral damping ($C_{L_1}$)
#
# Sec. 5.4.3 turns the dynamic maps of Sec. 5.3.3 into probability maps. At every point
# of a grid of weights on bit $W_{ob}$ and top-drive speeds $\Omega$ the reduced model
# (500 modes) is run $N$ times from the same initial state, each time with its own random
# lateral damping $\hat{\mathbf C} = \mathbf L^T \mathbf G \mathbf L$ (Eq. 4.20, dispersion
# $\delta$ = 0.3) built on $C_{L_1}$, and each run is classified from its steady window (last
# 20 %): severe torsional vibration when $S > 0.8$ (Eq. 5.2), backward whirl when the
# dominant whirl frequency at the observation node is negative (Eq. 5.3). Panel (a) is the
# share of severe runs, panel (b) the share of backward-whirl runs; runs that diverged
# are left out of $N$. The numbers in the cells are $N$. With a few tens of runs a share is
# itself uncertain, so the small panels (c) and (d) give the half-width of its 95 % Wilson
# score interval.
#
# Input: `probability/pmap_rayleigh.nc` (`drillstring.maps.run_probability_shard` and the
# workflow's gather).
#
# The reading, the statistics and the drawing are shared with Figs. 5.23 and 5.24 and live
# in `drillstring.plots.maps`; this notebook keeps what is said about them.

# %%
from drillstring import figures
from drillstring.plots import maps

figures.style()
ctx = figures.context("fig_5_22_probability_rayleigh")
DAMPING = "rayleigh"
pmap = maps.read_probability_map(ctx, DAMPING)
print(pmap.describe())

# %% [markdown]
# ## Checks of the stored shares and intervals
#
# The shares must equal count / valid runs, and the Wilson bounds must be those of
# `drillstring.stochastic.wilson_interval`; the half-width of the interval is what a
# reader should keep in mind when comparing two cells.

# %%
print(pmap.describe_interval_checks())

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
print(pmap.describe_statistics())

# %% [markdown]
# The map as characters, heaviest $W_{ob}$ on top like the figure: per point
# `P(severe)/P(backward)` in tenths (`0`-`9`, `X` for 1), `--` where no run is valid.

# %%
print(pmap.describe_text_map())

# %% [markdown]
# ## The figure

# %%
fig = maps.draw_probability_map(pmap)

# %%
ctx.save(fig, pmap.figure_data())

# %% [markdown]
# ## Comparison with the dissertation
#
# The dissertation reads four features from Fig. 5.22; the printed statistics test each
# of them on whatever grid the profile runs.
#
# - *Two well-defined zones, one always and one never severe.* Expected: many points
#   with P(severe) = 0 or 1 and few mixed ones, the always-severe points in the
#   stick-slip corner (heavy $W_{ob}$, slow $\Omega$). See the never/always/mixed counts,
#   the mean P(severe) inside and outside the corner, and the share of always-severe points
#   that lie in it.
# - *Impact-driven torsional vibration near lateral resonances.* Outside the stick-slip
#   zone the text sees small probabilities of severe vibration at points close to lateral
#   natural frequencies, larger at slower speeds, and lower again at heavy $W_{ob}$. The
#   per-run P(severe | contact) against P(severe | no contact) outside the corner tests the
#   link to wall contact.
# - *Backward whirl near resonances, fading towards the stick-slip zone.* See the mean
#   P(backward) with and without wall contact, and P(backward | severe) against
#   P(backward | not severe): the text implies the first is the smaller.
# - *How much the random damping moves a run.* The printed spread of $S$ over the runs of
#   one point and the CV of the radial RMS say whether a mixed cell can occur at all: with
#   $\delta$ = 0.3 the diagonal of the modal damping moves by only about 3 % per mode
#   (Fig. 5.17), so points far from a regime boundary stay at 0 or 1.
#
# *What the quick profile shows.* Its 2 x 2 grid, 4 runs per point and 5 s per run
# cannot test these statements: the steady window (1 s) is shorter than one torsional
# period (about 6 s), so no run is severe, not even at 220 kN and 40 rpm (the 10 s
# deterministic map of the same profile reaches $S \approx$ 0.80 there). Every point is
# either never or always backward (only 220 kN, 80 rpm, with wall contact in every
# run), and the spread of $S$ between the runs of a point is of order $10^{-4}$ to
# $10^{-3}$: in such short runs the random lateral damping does not change the regime.
# With 4 runs, a share of 0 or 1 still has a 95 % interval about 0.49 wide (printed), so
# no cell can be told from 0.5 with confidence. The `paper` profile (6 x 6 points, 20 runs
# of 100 s) is needed for a comparison; even there the half-widths (up to about 0.2 at
# mixed points) are as large as most of the differences the text describes.
