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
# # Fig. 5.16 — dynamic maps with the polynomial lateral damping ($C_{L_3}$)
#
# The third lateral damping law, $C_{L_3}$, is a polynomial in the frequency (Eq. 4.12,
# the generalised Rayleigh form of Adhikari) fitted to four of the six measured ratios of
# Table 4.1. The dissertation's fit matches those points exactly but rises steeply beyond
# them, so it over-damps the higher modes. Sec. 5.3.3 draws the same two maps as in
# Fig. 5.14 with this law: the severity index $S$ (Eq. 5.2) and the dominant whirl
# frequency at the observation node (Eq. 5.3), from the steady window (last 20 %) of each
# run of the reduced model (500 modes), every run from the same initial state.
#
# How to read the statistics printed below: *severe* means $S > 0.8$; a point is
# *backward* when the dominant whirl frequency is negative; *contact* means that some node
# passed the clearance in the steady window; *diverged* points have no indicators.
#
# Inputs: `maps/map_polynomial.nc`, and `maps/map_rayleigh.nc` for the comparison with
# Fig. 5.14.
#
# The reading, the statistics and the drawing are shared with Figs. 5.14 and 5.15 and live
# in `drillstring.plots.maps`; this notebook keeps what is said about them.

# %%
from drillstring import figures
from drillstring.plots import maps

figures.style()
ctx = figures.context("fig_5_16_map_polynomial")
DAMPING = "polynomial"
REFERENCE = "rayleigh"  # the map this one is compared with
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
# ## Against the Rayleigh map (Fig. 5.14)
#
# The same statistics for the Rayleigh map, and the points where a flag changes.

# %%
reference = maps.read_dynamic_map(ctx, REFERENCE)
changes = maps.compare_maps(the_map, reference)
print(maps.describe_comparison(the_map, reference, changes))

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
#
# - *Effect of the law in the text.* With the higher modes over-damped, the text keeps a
#   clear stick-slip zone but finds severe vibration only in a low-frequency range and few
#   points where impacts cause torsional vibration; its closing remark is that strong
#   damping at high frequency shrinks the backward-whirl region a lot.
# - *This repository's fit.* The printed damping ratios in the band of the top speeds and
#   rolling whirls are the test: this project's polynomial fit (non-negative
#   coefficients, see the Fig. 4.1 and 5.10 notebooks) stays close to the Rayleigh law
#   there instead of rising above it. Where the ratio to Rayleigh is close to one, the
#   map should stay close to Fig. 5.14, and the comparison table and the count of changed
#   flags measure how close. A smaller backward-whirl fraction and fewer impact-driven
#   severe points than for Rayleigh would reproduce the text; equal ones would say that
#   the text's difference comes from its steeper fit, not from the map procedure.
# - *What stays.* The stick-slip corner (shared bit-rock law and torsional damping) and
#   the reference lines of panel (c) (geometry) do not depend on the lateral law. The
#   lean of the resonance lines follows the printed shift of the lateral frequencies with
#   $W_{ob}$, as for Fig. 5.14.
#
# - *What the `quick` profile can show.* It runs 2 weights on bit x 3 top speeds for 10 s
#   each. The steady window is then 2 s, shorter than one stick-slip cycle (the first
#   torsional mode is near 0.16 Hz), and the whirl bin is 0.5 Hz, about as wide as the
#   spacing of the lines in panel (c); the "corner" holds two points. The statements
#   above can only be tested with the `paper` profile (21 x 21 points, 100 s, 0.05 Hz
#   bin). Note also that the rolling lines of `bha_3` and `bha_4` nearly coincide
#   ($R_o/r_c$ = 1.38 and 1.39): they cannot be told apart at any resolution of the map.
