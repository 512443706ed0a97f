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
# # Probability maps (family notebook of Figs. 5.22–5.24)
#
# One notebook for the three probability maps of Sec. 5.4.3, one per lateral damping law of
# chapter 4, around which the damping is made random. The member of the family is the law
# (`damping`: `rayleigh` for Fig. 5.22, `adapted` for Fig. 5.23, `polynomial` for Fig. 5.24).
# The workflow passes the member, the file to read and the member's prose
# (`notebooks/index.yaml`) in the job (`DRILLSTRING_JOB`); opened without a job, the notebook
# draws its default member, **Fig. 5.22 (Rayleigh)**, from the default result paths (set
# `DRILLSTRING_FIGURE=fig_5_23_probability_adapted` for another member).
#
# Sec. 5.4.3 turns the dynamic maps of Sec. 5.3.3 into probability maps. At every point
# of a grid of weights on bit $W_{ob}$ and top-drive speeds $\Omega$ the reduced model
# (500 modes) is run $N$ times from the same initial state, each time with its own random
# lateral damping $\hat{\mathbf C} = \mathbf L^T \mathbf G \mathbf L$ (Eq. 4.20, dispersion
# $\delta$ = 0.3) built on the member's law, and each run is classified from its steady window (last
# 20 %): severe torsional vibration when $S > 0.8$ (Eq. 5.2), backward whirl when the
# dominant whirl frequency at the observation node is negative (Eq. 5.3). Panel (a) is the
# share of severe runs, panel (b) the share of backward-whirl runs; runs that diverged
# are left out of $N$. The numbers in the cells are $N$. With a few tens of runs a share is
# itself uncertain, so the small panels (c) and (d) give the half-width of its 95 % Wilson
# score interval.
#
# Input: `pmap`, the probability map of the member's law, `probability/pmap_<damping>.nc`
# (`drillstring.maps.run_probability_shard` and the workflow's gather).
#
# The reading, the statistics and the drawing live in `drillstring.plots.maps`; what the
# dissertation says about each law's map is the member's text in `notebooks/index.yaml`.

# %%
from IPython.display import display

from drillstring import figures
from drillstring.plots import maps

figures.style()
ctx = figures.context(family="probability_map", default="fig_5_22_probability_rayleigh")
DAMPING = ctx.member["damping"]
print(ctx.describe())
display(ctx.markdown("title", heading=2))

# %%
pmap = maps.read_probability_map(ctx, DAMPING, ctx.input("pmap", f"probability/pmap_{DAMPING}.nc"))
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
# corner* is, as in the dynamic maps (Figs. 5.14-5.16, `map.py`), the quarter of the grid with the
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

# %%
display(ctx.markdown("claims"))
