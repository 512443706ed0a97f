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
# The map is read by `drillstring.results.DynamicMap`, the statistics are functions of
# `drillstring.map_analysis` (the manuscript takes its map numbers from the same functions),
# the drawing is `drillstring.plots.maps`;
# what the dissertation says about each map is the member's text in `notebooks/index.yaml`.

# %%
import numpy as np
from IPython.display import display

from drillstring import figures, map_analysis, results
from drillstring.fem import DrillString
from drillstring.results_io import percent
from drillstring.plots import DAMPING_LABELS, maps

figures.style()
ctx = figures.context(family="map", default="fig_5_14_map_rayleigh")
DAMPING = ctx.member["damping"]
REFERENCE = ctx.member.get("reference")  # the map this one is compared with, if any
print(ctx.describe())
display(ctx.markdown("title", heading=2), ctx.markdown("intro"))

# %%
the_map = results.read_dynamic_map(ctx, DAMPING, ctx.input("map", f"map_{DAMPING}"))
wob, rpm, duration = the_map.wob, the_map.rpm, the_map.duration
print(f"profile {ctx.profile_name}: {the_map.grid_text} = {wob.size * rpm.size} points; {duration:g} s per point "
      f"(the text gives no duration; the paper profile runs 100 s), steady window {the_map.steady_fraction * duration:g} s, "
      f"whirl bin {the_map.bin_hz:.3f} Hz")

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
for s in the_map.sections:
    ratio = the_map.rolling_ratio[s.name]  # map_analysis.rolling_ratios
    print(f"{s.name}: D_o = {1e3 * s.outer_diameter:.1f} mm, R_o = {1e3 * s.outer_diameter / 2:.1f} mm, "
          f"r_c = {1e3 * (the_map.hole - s.outer_diameter) / 2:.1f} mm, R_o/r_c = {ratio:.3f}; "
          f"rolling whirl at {rpm.min():g} / {rpm.max():g} rpm: "
          f"{map_analysis.rolling_hz(rpm.min(), ratio):+.3f} / {map_analysis.rolling_hz(rpm.max(), ratio):+.3f} Hz")
print(f"synchronous forward whirl: {map_analysis.synchronous_hz(rpm.min()):.3f} / "
      f"{map_analysis.synchronous_hz(rpm.max()):.3f} Hz")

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
indicators = the_map.indicators  # map_analysis.dynamic_map_indicators of the stored S, f and flags
s = indicators.summary
print("\n".join([
    f"{DAMPING_LABELS[DAMPING]}: {s['points']} points",
    f"  severe (S > {the_map.threshold:g}) {percent(s['severe_fraction'], 1)}, "
    f"backward whirl {percent(s['backward_whirl_fraction'], 1)}, "
    f"contact {percent(s['contact_fraction'], 1)}, diverged {percent(s['diverged_fraction'], 1)}",
    f"  severe in the stick-slip corner {percent(s['severe_fraction_in_corner'], 1)} of its points, "
    f"outside it {percent(s['severe_fraction_outside_corner'], 1)}; "
    f"{percent(s['share_of_severe_points_in_corner'], 0)} of the severe points lie in the corner",
    f"  outside the corner, mean S with contact {s['mean_severity_outside_corner_with_contact']:.3f}, "
    f"without {s['mean_severity_outside_corner_without_contact']:.3f}",
    f"  forward whirl within one bin of synchronous: {percent(s['synchronous_share_of_forward_whirl'], 0)}; "
    f"backward whirl within one bin of a rolling line: {percent(s['rolling_share_of_backward_whirl'], 0)} "
    f"(nearest section: {s['rolling_section_counts']}); backward whirl with contact "
    f"{percent(s['backward_whirl_with_contact_share'], 0)}; severe points with backward whirl "
    f"{percent(s['backward_share_of_severe_points'], 0)}",
    f"  mean |f| of backward whirl {s['mean_abs_backward_whirl_hz']:.3f} Hz, "
    f"largest |f| {s['max_abs_whirl_hz']:.3f} Hz; up to "
    f"{s['max_distinct_backward_frequencies_per_speed']} distinct backward frequencies at one top speed",
]))

# %% [markdown]
# Where is the stick-slip onset? For each top speed, the lightest weight on bit from
# which the map is severe.

# %%
onset = the_map.severe_onset  # map_analysis.severe_onset
print("lightest severe W_ob (kN) per top speed: "
      + ", ".join(f"{r:g} rpm: {'-' if w is None else f'{w:g}'}" for r, w in onset.items()))
trend = map_analysis.onset_trend(onset)
if trend is not None:
    (r0, w0), (r1, w1) = trend["first"], trend["last"]
    print(f"the onset {'rises' if trend['rising'] else 'does not rise monotonically'} with the top speed "
          f"({w0:g} kN at {r0:g} rpm, {w1:g} kN at {r1:g} rpm)")

# %% [markdown]
# The whole map as characters, heaviest $W_{ob}$ on top like the figure: `S` severe,
# `B` backward whirl with wall contact, `b` backward whirl without, `C` forward whirl with
# contact, `.` forward whirl without contact, `x` diverged. Rows of `B`/`C` that drift
# sideways from one $W_{ob}$ to the next are the sloped resonance lines of the text.

# %%
print("W_ob (kN) | top speed " + f"{rpm.min():g} ... {rpm.max():g} rpm")
for i in range(wob.size - 1, -1, -1):  # map_analysis.dynamic_text_map, heaviest W_ob first
    print(f"{wob[i]:9g} | " + " ".join(the_map.text_map[i]))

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
mesh = ctx.profile["mesh.simulation"]
omega_y = {w: ctx.modal(DrillString(ctx.params, mesh, w * 1e3)).families["y"].omega  # the workflow's modes files
           for w in sorted({float(the_map.wob.min()), float(the_map.wob.max())})}
lateral = map_analysis.lateral_modes(ctx.params, omega_y, map_analysis.lateral_band_hz(the_map.rpm, the_map.rolling_ratio))
light, heavy, in_band, shift = lateral.light, lateral.heavy, lateral.in_band, lateral.shift
print(f"lateral modes (one plane) between {lateral.band_hz[0]:.2f} and {lateral.band_hz[1]:.2f} Hz: "
      f"{int(in_band[light].sum())} at {light:g} kN, {int(in_band[heavy].sum())} at {heavy:g} kN; "
      f"the same mode numbers move by {100 * np.median(shift):+.1f} % (median; {100 * shift.min():+.1f} "
      f"to {100 * shift.max():+.1f} %) from {light:g} to {heavy:g} kN")
for law, d in lateral.damping_in_band.items():
    print(f"{law:10s} at {heavy:g} kN: xi = {d['xi_min_percent']:.3f}..{d['xi_max_percent']:.3f} % "
          f"in the band, {d['relative_to_rayleigh_min']:.3f}..{d['relative_to_rayleigh_max']:.3f} x Rayleigh")

# %% [markdown]
# ## Against the reference map
#
# Only for a member with a `reference` (Figs. 5.15 and 5.16, against the Rayleigh map of
# Fig. 5.14): the same statistics for the reference map, and the points where a flag
# changes. Fig. 5.14 is the reference itself and skips this section.

# %%
reference = changes = None
if REFERENCE is not None:
    reference = results.read_dynamic_map(ctx, REFERENCE, ctx.input("reference", f"map_{REFERENCE}"))
    changes = map_analysis.compare_maps(the_map.fields, reference.fields)
    print(f"{'':42s} {DAMPING:>11s} {REFERENCE:>11s}")
    for k in map_analysis.COMPARED_KEYS:
        print(f"{k:42s} {the_map.summary[k]:11.3f} {reference.summary[k]:11.3f}")
    print(f"of {changes['points_compared']} points run by both: severe flag changes at {changes['severe']} "
          f"(+{changes['became_severe']} / -{changes['no_longer_severe']}), backward whirl at "
          f"{changes['backward_whirl']} (+{changes['became_backward']} / -{changes['no_longer_backward']}), "
          f"contact at {changes['contact']}; |S - S_{REFERENCE}| median "
          f"{changes['median_abs_severity_difference']:.3f}, max {changes['max_abs_severity_difference']:.3f}")
else:
    print(f"{DAMPING}: no reference map")

# %% [markdown]
# ## The laws per speed band
#
# The shares of the points of each law's map, per speed band (40-70, 75-105, 110-140 rpm), that are
# severe, whirl backward, touch the wall, show impact-induced torsion (contact with $S \ge 0.4$) or lie
# on a linear resonance (the linear steady unbalance orbit of that law reaches the clearance). The
# last row is the mechanism check of the comparison claims: if a law's over-damping of the high
# frequencies were to remove contact, its linear orbit would reach the clearance at fewer points.

# %%
claim_files = {f"map_{d}": ctx.input(f"map_{d}", f"map_{d}") for d in ctx.roles("map_")}
band_shares = results.map_band_shares(claim_files, ctx.params, [d.removeprefix("map_") for d in claim_files])
print(f"{'share of points':24s} " + " ".join(f"{a:g}-{b:g} rpm".rjust(12) for a, b in map_analysis.SPEED_BANDS))
for flag, rows in band_shares.items():
    for law, vals in rows.items():
        print(f"{flag + ' ' + law:24s} " + " ".join("n/a".rjust(12) if v is None else f"{v:12.3f}" for v in vals))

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

# %% [markdown]
# ## The registry's verdicts
#
# The claims of `config/claims.yaml` that name this figure, judged by the rules declared there
# before the run: the text, our value and the verdict, as the report shows them.

# %%
verdicts = ctx.claims(**claim_files)

# %%
ctx.save(fig, {**the_map.figure_data(lateral, reference, changes), "band_shares": band_shares})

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
