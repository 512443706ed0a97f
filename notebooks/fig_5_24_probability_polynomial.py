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
#
# The reading, the statistics and the drawing are shared with Figs. 5.22 and 5.23 and live
# in `drillstring.plots.maps`; this notebook keeps what is said about them.

# %%
from drillstring import figures
from drillstring.plots import maps

figures.style()
ctx = figures.context("fig_5_24_probability_polynomial")
DAMPING = "polynomial"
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
# $C_{L_3}$, built with explicit matrix powers (Eq. 4.14, docs/model_notes.md row 5), damped its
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
