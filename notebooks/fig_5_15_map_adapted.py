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

# %%
import json
import warnings

import numpy as np
import matplotlib.pyplot as plt
import xarray as xr
from matplotlib.cm import ScalarMappable
from matplotlib.colors import Normalize
from matplotlib.lines import Line2D
from threadpoolctl import threadpool_limits

from drillstring import figures
from drillstring.damping import MODELS, damping_model
from drillstring.fem import DrillString
from drillstring.modal import modal_analysis

figures.style()
ctx = figures.context("fig_5_15_map_adapted")
DAMPING = "adapted"
REFERENCE = "rayleigh"  # the map this one is compared with
LABELS = {"rayleigh": r"$C_{L_1}$ Rayleigh", "adapted": r"$C_{L_2}$ adapted Rayleigh",
          "polynomial": r"$C_{L_3}$ polynomial"}
threshold = ctx.params.analysis["severity_threshold"]
steady_fraction = ctx.params.analysis["steady_state_fraction"]


def load_map(damping):
    """The gathered map of one damping law as 2-D arrays over (W_ob, rpm), with its provenance."""
    path = ctx.result(f"maps/map_{damping}.nc")
    with xr.open_dataset(path, engine="h5netcdf") as ds:
        ds = ds.sel(damping=damping).load()
    rerun = f"rerun `drillstring map --damping {damping} --profile {ctx.profile_name}`"
    if ds.attrs.get("parameter_hash") != ctx.params.hash:
        warnings.warn(f"{path} was made with parameter_hash {ds.attrs.get('parameter_hash')}, the current one is "
                      f"{ctx.params.hash}; {rerun}")
    # only the map section of the profile matters here (other sections may change freely)
    if json.loads(ds.attrs["profile_document"])["maps"] != ctx.profile.document["maps"]:
        warnings.warn(f"{path} was made with another maps section of profile {ctx.profile_name}; {rerun}")
    print(f"{path.name}: code {ds.attrs.get('code_version')}, created {ds.attrs.get('created')}, "
          f"parameters {ds.attrs.get('parameter_hash')}")
    return ds


the_map = load_map(DAMPING)
wob = the_map["wob"].values  # kN
rpm = the_map["rpm"].values  # rpm
duration = float(the_map.attrs["duration_s"])
output_dt = json.loads(the_map.attrs["profile_document"])["maps"]["output_interval"]["value"]
# the whirl spectrum is taken over the recorded steady window: its bin is 1 / (window length)
n_steady = int(round(steady_fraction * duration / output_dt)) + 1
bin_hz = 1.0 / (n_steady * output_dt)
print(f"profile {ctx.profile_name}: {wob.size} W_ob x {rpm.size} top speeds = {wob.size * rpm.size} points, "
      f"W_ob {wob.min():g}-{wob.max():g} kN, {rpm.min():g}-{rpm.max():g} rpm; {duration:g} s per point "
      f"(the dissertation: 100 s), steady window {steady_fraction * duration:g} s, whirl bin {bin_hz:.3f} Hz")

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
hole = ctx.params.borehole_diameter
bha = ctx.params.sections[1:]  # Table 5.1: the first section is the drill pipe, the others form the BHA
rolling_ratio = {s.name: (s.outer_diameter / 2) / ((hole - s.outer_diameter) / 2) for s in bha}
for s in bha:
    print(f"{s.name}: D_o = {1e3 * s.outer_diameter:.1f} mm, R_o = {1e3 * s.outer_diameter / 2:.1f} mm, "
          f"r_c = {1e3 * (hole - s.outer_diameter) / 2:.1f} mm, R_o/r_c = {rolling_ratio[s.name]:.3f}; "
          f"rolling whirl at {rpm.min():g} / {rpm.max():g} rpm: "
          f"{-rpm.min() / 60 * rolling_ratio[s.name]:+.3f} / {-rpm.max() / 60 * rolling_ratio[s.name]:+.3f} Hz")
print(f"synchronous forward whirl: {rpm.min() / 60:.3f} / {rpm.max() / 60:.3f} Hz")


def synchronous_hz(top_rpm):
    return np.asarray(top_rpm, dtype=float) / 60.0


def rolling_hz(top_rpm, section):
    return -np.asarray(top_rpm, dtype=float) / 60.0 * rolling_ratio[section]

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
def fraction(mask, where=None):
    """Share of True in ``mask`` over ``where`` (NaN when ``where`` is empty)."""
    where = np.ones_like(mask, bool) if where is None else where
    return float(mask[where].mean()) if where.any() else float("nan")


def indicators(ds):
    """Fractions and whirl classification of one map (2-D arrays over W_ob x rpm)."""
    S = ds["severity_index"].values
    f = ds["whirl_frequency_hz"].values
    flag = {k: ds[k].values.astype(int) for k in ("severe", "backward_whirl", "contact", "diverged")}
    W, R = np.meshgrid(wob, rpm, indexing="ij")
    corner = (W >= np.median(wob)) & (R <= np.median(rpm))
    severe, contact = flag["severe"] == 1, flag["contact"] == 1
    valid = flag["diverged"] == 0
    forward, backward = valid & (f > 0), valid & (f < 0)
    distance = np.stack([np.abs(f - rolling_hz(R, s)) for s in rolling_ratio])  # (section, W_ob, rpm)
    nearest = np.array(list(rolling_ratio))[np.argmin(np.nan_to_num(distance, nan=np.inf), axis=0)]
    rolling = backward & (np.nanmin(np.where(np.isfinite(distance), distance, np.inf), axis=0) <= bin_hz)
    synchronous = forward & (np.abs(f - synchronous_hz(R)) <= bin_hz)
    out = {
        "points": int(S.size),
        "severe_fraction": fraction(severe, flag["severe"] >= 0),
        "backward_whirl_fraction": fraction(flag["backward_whirl"] == 1, flag["backward_whirl"] >= 0),
        "contact_fraction": fraction(contact, flag["contact"] >= 0),
        "diverged_fraction": fraction(flag["diverged"] == 1),
        "severe_fraction_in_corner": fraction(severe, corner & valid),
        "severe_fraction_outside_corner": fraction(severe, ~corner & valid),
        "share_of_severe_points_in_corner": fraction(corner, severe),
        "mean_severity_outside_corner_with_contact": float(np.nanmean(S[~corner & valid & contact]))
        if (~corner & valid & contact).any() else float("nan"),
        "mean_severity_outside_corner_without_contact": float(np.nanmean(S[~corner & valid & ~contact]))
        if (~corner & valid & ~contact).any() else float("nan"),
        "synchronous_share_of_forward_whirl": fraction(synchronous, forward),
        "rolling_share_of_backward_whirl": fraction(rolling, backward),
        "rolling_section_counts": {s: int(np.sum(rolling & (nearest == s))) for s in rolling_ratio},
        "backward_whirl_with_contact_share": fraction(contact, backward),
        "backward_share_of_severe_points": fraction(backward, severe),
        "mean_abs_backward_whirl_hz": float(np.mean(np.abs(f[backward]))) if backward.any() else float("nan"),
        "max_abs_whirl_hz": float(np.nanmax(np.abs(f))) if np.isfinite(f).any() else float("nan"),
        # distinct backward frequencies (in bins) at the same top speed, largest over the speeds
        "max_distinct_backward_frequencies_per_speed": int(max(
            (np.unique(np.round(f[backward[:, j], j] / bin_hz)).size for j in range(rpm.size)), default=0)),
    }
    return out, {"S": S, "f": f, **flag, "corner": corner, "synchronous": synchronous, "rolling": rolling}


def percent(share, digits=1):
    return "n/a" if not np.isfinite(share) else f"{100 * share:.{digits}f} %"


summary, fields = indicators(the_map)
S, f_whirl = fields["S"], fields["f"]
print(f"{LABELS[DAMPING]}: {summary['points']} points")
print(f"  severe (S > {threshold:g}) {percent(summary['severe_fraction'], 1)}, "
      f"backward whirl {percent(summary['backward_whirl_fraction'], 1)}, "
      f"contact {percent(summary['contact_fraction'], 1)}, diverged {percent(summary['diverged_fraction'], 1)}")
print(f"  severe in the stick-slip corner {percent(summary['severe_fraction_in_corner'], 1)} of its points, "
      f"outside it {percent(summary['severe_fraction_outside_corner'], 1)}; "
      f"{percent(summary['share_of_severe_points_in_corner'], 0)} of the severe points lie in the corner")
print(f"  outside the corner, mean S with contact {summary['mean_severity_outside_corner_with_contact']:.3f}, "
      f"without {summary['mean_severity_outside_corner_without_contact']:.3f}")
print(f"  forward whirl within one bin of synchronous: {percent(summary['synchronous_share_of_forward_whirl'], 0)}; "
      f"backward whirl within one bin of a rolling line: {percent(summary['rolling_share_of_backward_whirl'], 0)} "
      f"(nearest section: {summary['rolling_section_counts']}); backward whirl with contact "
      f"{percent(summary['backward_whirl_with_contact_share'], 0)}; severe points with backward whirl "
      f"{percent(summary['backward_share_of_severe_points'], 0)}")
print(f"  mean |f| of backward whirl {summary['mean_abs_backward_whirl_hz']:.3f} Hz, "
      f"largest |f| {summary['max_abs_whirl_hz']:.3f} Hz; up to "
      f"{summary['max_distinct_backward_frequencies_per_speed']} distinct backward frequencies at one top speed")

# %% [markdown]
# Where is the stick-slip onset? For each top speed, the lightest weight on bit from
# which the map is severe.

# %%
onset = {}
for j, r in enumerate(rpm):
    rows = np.flatnonzero(fields["severe"][:, j] == 1)
    onset[float(r)] = float(wob[rows[0]]) if rows.size else None
print("lightest severe W_ob (kN) per top speed:",
      ", ".join(f"{r:g} rpm: {'-' if w is None else f'{w:g}'}" for r, w in onset.items()))
found = [(r, w) for r, w in onset.items() if w is not None]
if len(found) >= 2:
    rising = all(b[1] >= a[1] for a, b in zip(found, found[1:]))
    print(f"the onset {'rises' if rising else 'does not rise monotonically'} with the top speed "
          f"({found[0][1]:g} kN at {found[0][0]:g} rpm, {found[-1][1]:g} kN at {found[-1][0]:g} rpm)")

# %% [markdown]
# The whole map as characters, heaviest $W_{ob}$ on top like the figure: `S` severe,
# `B` backward whirl with wall contact, `b` backward whirl without, `C` forward whirl with
# contact, `.` forward whirl without contact, `x` diverged. Rows of `B`/`C` that drift
# sideways from one $W_{ob}$ to the next are the sloped resonance lines of the text.

# %%
def character(i, j):
    if fields["diverged"][i, j] == 1:
        return "x"
    if fields["severe"][i, j] == 1:
        return "S"
    backward, contact = fields["backward_whirl"][i, j] == 1, fields["contact"][i, j] == 1
    return ("B" if contact else "b") if backward else ("C" if contact else ".")


text_map = ["".join(character(i, j) for j in range(rpm.size)) for i in range(wob.size)]
print("W_ob (kN) | top speed " + f"{rpm.min():g} ... {rpm.max():g} rpm")
for i in range(wob.size - 1, -1, -1):
    print(f"{wob[i]:9g} | " + " ".join(text_map[i]))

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
band_hz = (rpm.min() / 60.0, max(rpm.max() / 60.0, max(rolling_ratio.values()) * rpm.max() / 60.0))
lateral = {}
with threadpool_limits(limits=1, user_api="blas"):  # dense eigh is far slower with threads on a busy machine
    for w in sorted({float(wob.min()), float(wob.max())}):
        lateral[w] = modal_analysis(DrillString(ctx.params, ctx.profile["mesh.simulation"], w * 1e3),
                                    families=("y",)).families["y"].omega
light, heavy = min(lateral), max(lateral)
in_band = {w: (om / (2 * np.pi) >= band_hz[0]) & (om / (2 * np.pi) <= band_hz[1]) for w, om in lateral.items()}
shift = lateral[heavy][in_band[light]] / lateral[light][in_band[light]] - 1.0
print(f"lateral modes (one plane) between {band_hz[0]:.2f} and {band_hz[1]:.2f} Hz: {int(in_band[light].sum())} at "
      f"{light:g} kN, {int(in_band[heavy].sum())} at {heavy:g} kN; the same mode numbers move by "
      f"{100 * np.median(shift):+.1f} % (median; {100 * shift.min():+.1f} to {100 * shift.max():+.1f} %) "
      f"from {light:g} to {heavy:g} kN")
omega_1 = lateral[heavy][0]
om_band = lateral[heavy][in_band[heavy]]
xi = {m: damping_model(ctx.params, m, float(omega_1)).ratio(om_band) for m in MODELS}
damping_in_band = {}
for m in MODELS:
    rel = xi[m] / xi["rayleigh"]
    damping_in_band[m] = {"xi_min_percent": 100 * float(xi[m].min()), "xi_max_percent": 100 * float(xi[m].max()),
                          "relative_to_rayleigh_min": float(rel.min()), "relative_to_rayleigh_max": float(rel.max())}
    print(f"{m:10s} at {heavy:g} kN: xi = {100 * xi[m].min():.3f}..{100 * xi[m].max():.3f} % in the band, "
          f"{rel.min():.3f}..{rel.max():.3f} x Rayleigh")

# %% [markdown]
# ## Against the Rayleigh map (Fig. 5.14)
#
# The same statistics for the Rayleigh map, and the points where a flag changes.

# %%
reference_map = load_map(REFERENCE)
reference_summary, reference_fields = indicators(reference_map)
keys = ["severe_fraction", "backward_whirl_fraction", "contact_fraction", "diverged_fraction",
        "severe_fraction_in_corner", "severe_fraction_outside_corner", "rolling_share_of_backward_whirl",
        "mean_abs_backward_whirl_hz", "max_abs_whirl_hz"]
print(f"{'':42s} {DAMPING:>11s} {REFERENCE:>11s}")
for k in keys:
    print(f"{k:42s} {summary[k]:11.3f} {reference_summary[k]:11.3f}")
both = (fields["diverged"] == 0) & (reference_fields["diverged"] == 0)
changes = {k: int(np.sum(both & (fields[k] != reference_fields[k]))) for k in ("severe", "backward_whirl", "contact")}
dS = np.abs(S - reference_fields["S"])[both]
changes["max_abs_severity_difference"] = float(dS.max()) if dS.size else float("nan")
changes["median_abs_severity_difference"] = float(np.median(dS)) if dS.size else float("nan")
changes["points_compared"] = int(both.sum())
changes["became_severe"] = int(np.sum(both & (fields["severe"] == 1) & (reference_fields["severe"] == 0)))
changes["no_longer_severe"] = int(np.sum(both & (fields["severe"] == 0) & (reference_fields["severe"] == 1)))
changes["became_backward"] = int(np.sum(both & (fields["backward_whirl"] == 1)
                                        & (reference_fields["backward_whirl"] == 0)))
changes["no_longer_backward"] = int(np.sum(both & (fields["backward_whirl"] == 0)
                                           & (reference_fields["backward_whirl"] == 1)))
print(f"of {changes['points_compared']} points run by both: severe flag changes at {changes['severe']} "
      f"(+{changes['became_severe']} / -{changes['no_longer_severe']}), backward whirl at "
      f"{changes['backward_whirl']} (+{changes['became_backward']} / -{changes['no_longer_backward']}), "
      f"contact at {changes['contact']}; |S - S_rayleigh| median {changes['median_abs_severity_difference']:.3f}, "
      f"max {changes['max_abs_severity_difference']:.3f}")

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
def plain(a):
    """A NaN-aware copy for plotting."""
    return np.ma.masked_invalid(np.asarray(a, dtype=float))


fig = plt.figure(figsize=(15.5, 6.0))
grid_spec = fig.add_gridspec(1, 3, width_ratios=[1.0, 1.0, 0.95])
ax_s, ax_f, ax_c = (fig.add_subplot(grid_spec[0, k]) for k in range(3))
diverged = fields["diverged"] == 1
Wg, Rg = np.meshgrid(wob, rpm, indexing="ij")

# (a) severity index
cmap_s = plt.get_cmap("viridis").copy()
cmap_s.set_bad("0.8")
s_top = max(1.0, float(np.nanmax(S))) if np.isfinite(S).any() else 1.0
mesh_s = ax_s.pcolormesh(rpm, wob, plain(S), shading="nearest", cmap=cmap_s, vmin=0.0, vmax=s_top)
bar_s = fig.colorbar(mesh_s, ax=ax_s, pad=0.02)
bar_s.set_label("severity index $S$ (-)")
bar_s.ax.axhline(threshold, color="#d62728", lw=1.5, ls="--")
handles_s = []
finite = np.isfinite(S)
if wob.size >= 2 and rpm.size >= 2 and finite.any() and np.nanmin(S) < threshold < np.nanmax(S):
    ax_s.contour(rpm, wob, plain(S), levels=[threshold], colors="#d62728", linewidths=1.8, linestyles="--")
    handles_s.append(Line2D([], [], color="#d62728", ls="--", lw=1.8, label=f"$S$ = {threshold:g}"))
if (fields["severe"] == 1).any() and (min(wob.size, rpm.size) < 6 or not handles_s):
    # a contour on a coarse grid can shrink to nothing: mark the severe points as well
    ax_s.plot(Rg[fields["severe"] == 1], Wg[fields["severe"] == 1], "+", color="#d62728", ms=10, mew=1.8)
    handles_s.append(Line2D([], [], color="#d62728", marker="+", ls="none", ms=10, mew=1.8,
                            label=f"$S$ > {threshold:g}"))
if not handles_s:
    handles_s.append(Line2D([], [], ls="none", label=f"no point with $S$ > {threshold:g}"))

# (b) dominant whirl frequency, diverging colours centred on zero
cmap_f = plt.get_cmap("RdBu_r").copy()
cmap_f.set_bad("0.8")
f_lim = float(np.nanmax(np.abs(f_whirl))) if np.isfinite(f_whirl).any() else bin_hz
f_lim = max(f_lim, bin_hz)
mesh_f = ax_f.pcolormesh(rpm, wob, plain(f_whirl), shading="nearest", cmap=cmap_f, vmin=-f_lim, vmax=f_lim)
bar_f = fig.colorbar(mesh_f, ax=ax_f, pad=0.02)
bar_f.set_label("dominant whirl frequency (Hz)\n< 0 backward, > 0 forward")
touching = fields["contact"] == 1
ax_f.plot(Rg[touching], Wg[touching], "k.", ms=3)
handles_f = [Line2D([], [], color="k", marker=".", ls="none", ms=4, label="wall contact")]

for ax, handles in ((ax_s, handles_s), (ax_f, handles_f)):
    if diverged.any():
        ax.plot(Rg[diverged], Wg[diverged], "kx", ms=7, mew=1.5)
        handles.append(Line2D([], [], color="k", marker="x", ls="none", ms=7, label="diverged"))
    ax.set_xlabel(r"top speed $\Omega$ (rpm)")
    ax.set_ylabel("weight on bit $W_{ob}$ (kN)")
    ax.grid(False)
    if handles:
        ax.legend(handles=handles, loc="upper center", bbox_to_anchor=(0.5, -0.14), ncols=len(handles),
                  fontsize=8)
ax_s.set_title("torsional severity index")
ax_f.set_title("whirl frequency at the observation node")

# (c) whirl frequency against the top speed, one colour per W_ob row, with the reference lines
step = float(np.min(np.diff(rpm))) if rpm.size > 1 else 10.0
offsets = (np.arange(wob.size) - (wob.size - 1) / 2) * (0.5 * step / max(wob.size, 1))
norm = Normalize(vmin=wob.min(), vmax=wob.max() if wob.max() > wob.min() else wob.min() + 1.0)
cmap_w = plt.get_cmap("cividis")
for i in range(wob.size):
    colour = cmap_w(norm(wob[i]))
    ok = np.isfinite(f_whirl[i])
    for contact, face in ((True, colour), (False, "none")):
        pick = ok & (touching[i] == contact)
        ax_c.scatter(rpm[pick] + offsets[i], f_whirl[i, pick], s=18, facecolors=face, edgecolors=[colour],
                     linewidths=1.0, zorder=3)
line_rpm = np.linspace(rpm.min() - 0.5 * step, rpm.max() + 0.5 * step, 50)
ax_c.plot(line_rpm, synchronous_hz(line_rpm), color="C1", lw=1.4, label=r"synchronous $\Omega/2\pi$")
for k, s in enumerate(rolling_ratio):
    ax_c.plot(line_rpm, rolling_hz(line_rpm, s), color=plt.get_cmap("Greys")(0.45 + 0.15 * k), ls="--", lw=1.1,
              label=rf"rolling {s} ($R_o/r_c$ = {rolling_ratio[s]:.2f})")
ax_c.axhline(0.0, color="0.5", lw=0.6)
ax_c.set_xlim(line_rpm[0], line_rpm[-1])
ax_c.set_xlabel(r"top speed $\Omega$ (rpm)")
ax_c.set_ylabel("dominant whirl frequency (Hz)")
ax_c.set_title(f"whirl against top speed (bin {bin_hz:.2f} Hz)")
marker_handles = [Line2D([], [], marker="o", ls="none", color="0.4", ms=5, label="with wall contact"),
                  Line2D([], [], marker="o", ls="none", color="0.4", mfc="none", ms=5, label="without contact")]
ax_c.legend(handles=ax_c.get_legend_handles_labels()[0] + marker_handles, loc="upper center",
            bbox_to_anchor=(0.5, -0.14), ncols=2, fontsize=7.5)
bar_w = fig.colorbar(ScalarMappable(norm=norm, cmap=cmap_w), ax=ax_c, pad=0.02)
bar_w.set_label("weight on bit $W_{ob}$ (kN)")
figures.label_panels([ax_s, ax_f, ax_c])
fig.suptitle(f"Dynamic maps, {LABELS[DAMPING]} lateral damping: reduced model, "
             f"{the_map.attrs.get('n_modes')} modes, {duration:g} s per point ({ctx.profile_name} profile)",
             fontsize=10)
fig.tight_layout()

# %%
def listed(a):
    """2-D array as nested lists, NaN as None (valid JSON)."""
    return [[None if not np.isfinite(v) else float(v) for v in row] for row in np.asarray(a, dtype=float)]


def no_nan(node):
    """The same summary with NaN (an empty selection) written as None."""
    if isinstance(node, dict):
        return {k: no_nan(v) for k, v in node.items()}
    return None if isinstance(node, float) and not np.isfinite(node) else node


data = {
    "damping": DAMPING, "wob_kN": wob, "rpm": rpm, "duration_s": duration, "whirl_bin_hz": bin_hz,
    "severity_threshold": threshold, "rolling_ratio": rolling_ratio,
    **{k: listed(the_map[k].values) for k in ("severity_index", "whirl_frequency_hz", "max_radial_over_clearance")},
    **{k: the_map[k].values.astype(int).tolist() for k in ("severe", "backward_whirl", "contact", "diverged")},
    "summary": no_nan(summary), "severe_onset_wob_kN": {f"{r:g}": w for r, w in onset.items()}, "text_map": text_map,
    "lateral_band_hz": list(band_hz), "lateral_mode_shift_median": float(np.median(shift)),
    "lateral_modes_in_band": {f"{w:g}": int(in_band[w].sum()) for w in lateral},
    "damping_in_band": damping_in_band,
}
data["reference"] = {"damping": REFERENCE, "summary": no_nan(reference_summary), "changes": no_nan(changes)}
ctx.save(fig, data)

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
