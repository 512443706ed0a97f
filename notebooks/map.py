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
# # Dynamic maps (family notebook of Figs. 5.14–5.16)
#
# One notebook for the three dynamic maps of Sec. 5.3.3, one per lateral damping law of
# chapter 4. The member of the family is the law (`damping`: `rayleigh` for Fig. 5.14,
# `adapted` for Fig. 5.15, `polynomial` for Fig. 5.16); Figs. 5.15 and 5.16 also compare with
# the Rayleigh map (`reference`). The workflow passes the member, the files to read and the
# member's prose (`notebooks/index.yaml`) in the job (`DRILLSTRING_JOB`); opened without a
# job, the notebook draws its default member, **Fig. 5.14 (Rayleigh)**, from the default
# result paths (set `DRILLSTRING_FIGURE=fig_5_15_map_adapted` for another member).
#
# Sec. 5.3.3 sweeps the reduced model (first 500 modes) over a grid of weights on bit
# $W_{ob}$ and top-drive speeds $\Omega$, starting every point from the same state, and
# reduces each run to two numbers taken from its steady window (the last 20 %): the
# torsional severity index $S$ of Eq. 5.2, and the signed frequency of the highest peak of
# the whirl spectrum at the observation node (Eq. 5.3; negative is backward whirl).
#
# How to read the statistics printed below: *severe* means $S > 0.8$; a point is
# *backward* when the dominant whirl frequency is negative; *contact* means that some node
# passed the clearance in the steady window; *diverged* points have no indicators.
#
# Inputs: `map`, the gathered map of the member's law (`maps/map_<damping>.nc`, from the
# workflow's shards and gather or `drillstring map --damping <damping>`), and, for a member
# with a reference, `reference` (`maps/map_rayleigh.nc`).
#
# The reading, the statistics and the drawing live in `drillstring.plots.maps`; what the
# dissertation says about each map is the member's text in `notebooks/index.yaml`.

# %%
from IPython.display import display

from drillstring import figures
from drillstring.plots import maps

figures.style()
ctx = figures.context(family="map", default="fig_5_14_map_rayleigh")
DAMPING = ctx.member["damping"]
REFERENCE = ctx.member.get("reference")  # the map this one is compared with, if any
print(ctx.describe())
display(ctx.markdown("title", heading=2), ctx.markdown("intro"))

# %%
the_map = maps.read_dynamic_map(ctx, DAMPING, ctx.input("map", f"maps/map_{DAMPING}.nc"))
print(the_map.describe_grid())

# %% [markdown]
# ## Reference whirl frequencies
#
# A whirl that follows the top drive turns at $f = \Omega / 2\pi$ (synchronous forward
# whirl). A section that rolls on the wall without slip turns backwards at
# $f = -\Omega R_o / (2\pi r_c)$ (Eq. 5.4), with the section's outer radius $R_o$ and its
# radial clearance $r_c = (D_{hole} - D_o)/2$. Each BHA section of Table 5.1 has its own
# ratio $R_o / r_c$, so a backward whirl started by an impact in one section or another
# shows up at a different frequency for the same top speed. The whirl of the map is read
# at the observation node, in the middle of the last BHA section.

# %%
print(the_map.describe_whirl_lines())

# %% [markdown]
# ## Map statistics
#
# The flags are stored as 1, 0, or -1 where the run diverged (unknown); fractions of the
# flags are taken over the points where they are known. The *stick-slip corner* is the
# quarter of the grid with the heavier weights on bit and the slower top speeds ($W_{ob}$
# at or above the median of the grid, $\Omega$ at or below it): the dissertation places its
# severe zone there. A whirl counts as synchronous, or as the rolling whirl of a BHA
# section, when it lies within one spectral bin of that line.

# %%
print(the_map.describe_statistics())

# %% [markdown]
# Where is the stick-slip onset? For each top speed, the lightest weight on bit from
# which the map is severe.

# %%
print(the_map.describe_onset())

# %% [markdown]
# The whole map as characters, heaviest $W_{ob}$ on top like the figure: `S` severe,
# `B` backward whirl with wall contact, `b` backward whirl without, `C` forward whirl with
# contact, `.` forward whirl without contact, `x` diverged. Rows of `B`/`C` that drift
# sideways from one $W_{ob}$ to the next are the sloped resonance lines of the text.

# %%
print(the_map.describe_text_map())

# %% [markdown]
# ## Lateral modes in the speed range and the damping laws there
#
# Wall contact clusters near lateral resonances. The static coupling makes the lateral
# natural frequencies depend on $W_{ob}$ (the axial load changes the geometric
# stiffness), which tilts the resonance lines of the map. The modal analysis at the
# lightest and the heaviest $W_{ob}$ of the grid says how many lateral modes fall in the
# band of the top speeds and how far they move; the damping ratio of each law at those
# modes says how strongly each law damps them (relative to Rayleigh, $C_{L_1}$).

# %%
lateral = maps.lateral_modes_in_band(ctx, the_map)
print(lateral.describe())

# %% [markdown]
# ## Against the reference map
#
# Only for a member with a `reference` (Figs. 5.15 and 5.16, against the Rayleigh map of
# Fig. 5.14): the same statistics for the reference map, and the points where a flag
# changes. Fig. 5.14 is the reference itself and skips this section.

# %%
reference = changes = None
if REFERENCE is not None:
    reference = maps.read_dynamic_map(ctx, REFERENCE, ctx.input("reference", f"maps/map_{REFERENCE}.nc"))
    changes = maps.compare_maps(the_map, reference)
    print(maps.describe_comparison(the_map, reference, changes))
else:
    print(f"{DAMPING}: no reference map")

# %% [markdown]
# ## The figure
#
# Panel (a): the severity index with the $S$ = 0.8 contour. Panel (b): the dominant
# whirl frequency, red forward and blue backward, dots where a node touches the wall.
# Diverged points are grey with a cross in both. Panel (c): the same whirl frequencies
# against the top speed, one colour per $W_{ob}$ row (shifted sideways a little so the
# rows do not hide each other), with the synchronous line and the rolling lines of the
# four BHA sections.

# %%
fig = maps.draw_dynamic_map(the_map)

# %%
ctx.save(fig, maps.dynamic_map_data(the_map, lateral, reference, changes))

# %% [markdown]
# ## Comparison with the dissertation

# %%
display(ctx.markdown("claims"))

# %% [markdown]
# - *What the `quick` profile can show.* It runs 2 weights on bit x 3 top speeds for 10 s
#   each. The steady window is then 2 s, shorter than one stick-slip cycle (the first
#   torsional mode is near 0.16 Hz), and the whirl bin is 0.5 Hz, about as wide as the
#   spacing of the lines in panel (c); the "corner" holds two points. The statements
#   above can only be tested with the `paper` profile (21 x 21 points, 100 s, 0.05 Hz
#   bin). Note also that the rolling lines of `bha_3` and `bha_4` nearly coincide
#   ($R_o/r_c$ = 1.38 and 1.39): they cannot be told apart at any resolution of the map.
