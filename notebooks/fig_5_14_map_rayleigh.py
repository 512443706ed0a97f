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
# # Fig. 5.14 — dynamic maps with the Rayleigh lateral damping ($C_{L_1}$)
#
# Sec. 5.3.3 sweeps the reduced model (first 500 modes) over a grid of weights on bit
# $W_{ob}$ and top-drive speeds $\Omega$, starting every point from the same state, and
# reduces each run to two numbers taken from its steady window (the last 20 %): the
# torsional severity index $S$ of Eq. 5.2, and the signed frequency of the highest peak of
# the whirl spectrum at the observation node (Eq. 5.3; negative is backward whirl). This
# notebook draws the map for the first lateral damping law, $C_{L_1}$ (Rayleigh), and
# tests the features the dissertation reads from it; Figs. 5.15 and 5.16 repeat it for the
# other two laws.
#
# How to read the statistics printed below: *severe* means $S > 0.8$; a point is
# *backward* when the dominant whirl frequency is negative; *contact* means that some node
# passed the clearance in the steady window; *diverged* points have no indicators.
#
# Input: `maps/map_rayleigh.nc` (`drillstring map --damping rayleigh`, or the workflow's
# shards and gather).
#
# The reading, the statistics and the drawing are shared with Figs. 5.15 and 5.16 and live
# in `drillstring.plots.maps`; this notebook keeps what is said about them.

# %%
from drillstring import figures
from drillstring.plots import maps

figures.style()
ctx = figures.context("fig_5_14_map_rayleigh")
DAMPING = "rayleigh"
the_map = maps.read_dynamic_map(ctx, DAMPING)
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
ctx.save(fig, maps.dynamic_map_data(the_map, lateral))

# %% [markdown]
# ## Comparison with the dissertation
#
# - *Stick-slip zone.* The dissertation's severe zone grows toward heavy weights on bit
#   and slow top speeds, the usual picture in the literature, and the index is mostly
#   small elsewhere. The printed share of severe points that lie in the stick-slip
#   corner, the severe fractions inside and outside it, and the lightest severe $W_{ob}$
#   per top speed (it should rise with $\Omega$) test this; panel (a) shows the zone
#   bounded by the $S$ = 0.8 contour.
# - *Torsional vibration caused by impacts.* Outside the stick-slip zone the text finds
#   scattered points with torsional vibration, some of them severe, and blames the wall
#   impacts whose torque reaches the bit. If that holds here, the printed mean $S$
#   outside the corner is larger with contact than without.
# - *Resonance lines.* The text ties most impact regions to lateral resonances, and sees
#   them as lines that lean slightly with $W_{ob}$ because the static axial load moves the
#   lateral natural frequencies. The modal analysis above gives the size of that move
#   across the grid: a shift of a few per cent moves a resonance at 100 rpm by a few rpm,
#   about one column of the `paper` grid (5 rpm) from the lightest to the heaviest
#   $W_{ob}$ — a slight lean, as described. In the character map it appears as `B`/`C`
#   runs that drift by a column or so over the rows. There are dozens of lateral modes
#   (one plane) in the band, so not every mode makes a line.
# - *Backward whirl.* The text's backward-whirl regions follow stick-slip and impact, and
#   at one top speed several backward frequencies occur because the section that rolls
#   on the wall differs, each at $-\Omega R_o / r_c$ (Eq. 5.4). The printed share of
#   backward points within one bin of a rolling line, the sections they are nearest to,
#   the number of distinct backward frequencies at one speed, and panel (c) test this.
#   Forward whirl should sit on the synchronous line (printed share).
#
# - *What the `quick` profile can show.* It runs 2 weights on bit x 3 top speeds for 10 s
#   each. The steady window is then 2 s, shorter than one stick-slip cycle (the first
#   torsional mode is near 0.16 Hz), and the whirl bin is 0.5 Hz, about as wide as the
#   spacing of the lines in panel (c); the "corner" holds two points. The statements
#   above can only be tested with the `paper` profile (21 x 21 points, 100 s, 0.05 Hz
#   bin). Note also that the rolling lines of `bha_3` and `bha_4` nearly coincide
#   ($R_o/r_c$ = 1.38 and 1.39): they cannot be told apart at any resolution of the map.
