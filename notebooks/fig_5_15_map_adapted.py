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
# # Fig. 5.15 — dynamic maps with the adapted Rayleigh lateral damping ($C_{L_2}$)
#
# The second lateral damping law of chapter 4, $C_{L_2}$, keeps the mass-proportional
# term of the Rayleigh law but lets the other term grow only with the square root of the
# frequency (Eq. 4.8). Fitted to the same measured ratios (Table 4.1), it damps the
# higher modes less than $C_{L_1}$. Sec. 5.3.3 draws the same two maps as in Fig. 5.14
# with this law: the severity index $S$ (Eq. 5.2) and the dominant whirl frequency at the
# observation node (Eq. 5.3), both from the steady window (last 20 %) of each run of the
# reduced model (500 modes), every run from the same initial state.
#
# How to read the statistics printed below: *severe* means $S > 0.8$; a point is
# *backward* when the dominant whirl frequency is negative; *contact* means that some node
# passed the clearance in the steady window; *diverged* points have no indicators.
#
# Inputs: `maps/map_adapted.nc`, and `maps/map_rayleigh.nc` for the comparison with
# Fig. 5.14.
#
# The reading, the statistics and the drawing are shared with Figs. 5.14 and 5.16 and live
# in `drillstring.plots.maps`; this notebook keeps what is said about them.

# %%
from drillstring import figures
from drillstring.plots import maps

figures.style()
ctx = figures.context("fig_5_15_map_adapted")
DAMPING = "adapted"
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
# - *Effect of the law.* With less damping at the higher lateral modes, the text finds
#   more severe lateral vibration toward the high top speeds, and says that the weaker
#   damping shows in both maps, because torsional and lateral vibrations feed each
#   other. The printed damping ratios in the band of the top speeds and rolling whirls
#   say how much lighter $C_{L_2}$ is there than $C_{L_1}$ in this model. The comparison
#   table gives the answer of the maps: more contact and backward whirl than for
#   Rayleigh, and flags that change mainly at the high top speeds, would match the text.
# - *What stays.* The stick-slip zone is set by the bit-rock law and the torsional
#   damping, which all three laws share, so its corner should look as in Fig. 5.14
#   (printed corner fractions and onset $W_{ob}$). The synchronous and rolling whirl lines
#   of panel (c) are geometry and do not depend on the damping; the law only changes
#   which points fall on them.
# - *Resonance lines and impact-driven torsion.* As for Fig. 5.14: the lean of the
#   contact lines with $W_{ob}$ follows the shift of the lateral frequencies printed above,
#   and the mean $S$ outside the corner with and without contact measures the torsional
#   vibration that impacts cause.
#
# - *What the `quick` profile can show.* It runs 2 weights on bit x 3 top speeds for 10 s
#   each. The steady window is then 2 s, shorter than one stick-slip cycle (the first
#   torsional mode is near 0.16 Hz), and the whirl bin is 0.5 Hz, about as wide as the
#   spacing of the lines in panel (c); the "corner" holds two points. The statements
#   above can only be tested with the `paper` profile (21 x 21 points, 100 s, 0.05 Hz
#   bin). Note also that the rolling lines of `bha_3` and `bha_4` nearly coincide
#   ($R_o/r_c$ = 1.38 and 1.39): they cannot be told apart at any resolution of the map.
