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
# # Fig. 5.23 — probability maps with the random adapted Rayleigh lateral damping ($C_{L_2}$)
#
# Sec. 5.4.3 turns the dynamic maps of Sec. 5.3.3 into probability maps. At every point
# of a grid of weights on bit $W_{ob}$ and top-drive speeds $\Omega$ the reduced model
# (500 modes) is run $N$ times from the same initial state, each time with its own random
# lateral damping $\hat{\mathbf C} = \mathbf L^T \mathbf G \mathbf L$ (Eq. 4.20, dispersion
# $\delta$ = 0.3) built on $C_{L_2}$, and each run is classified from its steady window (last
# 20 %): severe torsional vibration when $S > 0.8$ (Eq. 5.2), backward whirl when the
# dominant whirl frequency at the observation node is negative (Eq. 5.3). Panel (a) is the
# share of severe runs, panel (b) the share of backward-whirl runs; runs that diverged
# are left out of $N$. The numbers in the cells are $N$. With a few tens of runs a share is
# itself uncertain, so the small panels (c) and (d) give the half-width of its 95 % Wilson
# score interval.
#
# Input: `probability/pmap_adapted.nc` (`drillstring.maps.run_probability_shard` and the
# workflow's gather).
#
# The reading, the statistics and the drawing are shared with Figs. 5.22 and 5.24 and live
# in `drillstring.plots.maps`; this notebook keeps what is said about them.

# %%
from drillstring import figures
from drillstring.plots import maps

figures.style()
ctx = figures.context("fig_5_23_probability_adapted")
DAMPING = "adapted"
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
# The dissertation reads Fig. 5.23 as Fig. 5.22 on a larger scale: the same zones, more
# points with impact-driven severe torsional vibration at the slower speeds, which it
# explains by the interplay of stick-slip and backward whirl (backward whirl brings high
# excitation frequencies into the lateral model), although this law damps the low modes
# slightly more and the high ones less than $C_{L_1}$.
#
# - *Zones.* Tested as for Fig. 5.22: never/always/mixed counts, mean P(severe) inside and
#   outside the stick-slip corner, share of the always-severe points in the corner.
# - *More impact-driven severity at slow speeds.* Outside the corner, compare
#   P(severe | contact) with P(severe | no contact), and with the same numbers printed by
#   the notebook of Fig. 5.22: "larger scale" means larger values here.
# - *Backward whirl and severity together.* P(backward | severe) against
#   P(backward | not severe): the text's explanation needs the first to be substantial.
# - A side-by-side comparison with the Rayleigh map would need `pmap_rayleigh.nc` as an
#   input of this figure, which the workflow does not declare; compare the printed
#   numbers of the two notebooks instead.
#
# *What the quick profile shows.* The same as for Fig. 5.22, to the digit of the text map:
# no severe run (the 1 s steady window is shorter than one torsional period), backward
# whirl in every run at 220 kN and 80 rpm and in none elsewhere, and a spread of $S$
# between the runs of a point of order $10^{-4}$. With 4 runs per point the Wilson
# half-width is about 0.25 everywhere, so nothing here can confirm or refute "a larger
# scale"; that needs the `paper` profile.
