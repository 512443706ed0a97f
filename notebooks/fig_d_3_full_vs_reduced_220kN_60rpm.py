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
# # Fig. D.3 — full and reduced models at $W_{ob}$ = 220 kN, 60 rpm
#
# Appendix D checks the modal reduction used for the maps and the Monte Carlo runs: the
# reduced model keeps the first 500 modes (lateral in both planes, torsional, and the
# torsional rigid-body mode) of the simplified model and is integrated with a 40 times
# larger time step (1e-2 s instead of 2.5e-4 s). It is compared with the *complete*
# full model (every DOF, geometric nonlinear forces included), both with Rayleigh
# damping. For this condition, $\Omega$ = 60 rpm = 1 Hz, the dissertation sees the runs
# separate after the string hits the wall (as the complete and simplified models do in
# Fig. 5.7), while both still show the same phenomena.
#
# Panel (a) shows the radial displacement $r = \sqrt{v^2 + w^2}$ at the observation
# node (middle of the last BHA section) with a zoom, panel (b) the bit speed, both over
# the time span the two runs share.
#
# Input: `full/c220_60_complete.npz`, `full/c220_60_simplified.npz` and
# `time_histories_reduced.npz`.

# %%
import numpy as np
import matplotlib.pyplot as plt

from drillstring import figures
from drillstring.fem import DrillString
from drillstring.provenance import read_npz
from drillstring.regimes import severity_index

figures.style()
ctx = figures.context("fig_d_3_full_vs_reduced_220kN_60rpm")
CASE = "c220_60"
DISSERTATION_ZOOM_S = None  # the text gives no zoom window for this figure
DISSERTATION_DURATION_S = 100.0


def load_full(model):
    arrays, meta = read_npz(ctx.result(f"full/{CASE}_{model}.npz"))
    key = f"{CASE}/{model}"
    return {"t": arrays[f"{key}/t"], "v": arrays[f"{key}/v_obs"], "w": arrays[f"{key}/w_obs"],
            "bit_speed": arrays[f"{key}/bit_speed"], "radial_ratio_max": arrays[f"{key}/radial_ratio_max"],
            "regime": meta["regime"], "meta": meta}


runs = {"complete": load_full("complete"), "simplified": load_full("simplified")}
arrays, meta = read_npz(ctx.result("time_histories_reduced.npz"))
key = f"{CASE}/rayleigh"
runs["reduced"] = {"t": arrays[f"{key}/t"], "v": arrays[f"{key}/v_obs"], "w": arrays[f"{key}/w_obs"],
                   "bit_speed": arrays[f"{key}/bit_speed"], "radial_ratio_max": arrays[f"{key}/radial_ratio_max"],
                   "regime": meta["cases"][key], "meta": meta}
wob_kN, rpm = runs["complete"]["meta"]["wob_kN"], runs["complete"]["meta"]["rpm"]
omega = 2 * np.pi * rpm / 60.0
for name, run in runs.items():
    print(f"{name:10s} {run['t'][-1]:6.2f} s simulated, dt = {run['meta']['dt']:g} s, output every "
          f"{run['t'][1] - run['t'][0]:g} s" + (f", {run['meta']['n_modes']} modes" if name == "reduced" else
                                               f", {run['meta']['dof']} DOF, wall {run['meta']['wall_time_s']:.1f} s"))
print(f"W_ob = {wob_kN:g} kN, {rpm:g} rpm; the dissertation runs both models for {DISSERTATION_DURATION_S:g} s")

# %%
string = DrillString(ctx.params, ctx.profile["mesh.simulation"], wob_kN * 1e3)
obs = string.observation_node()
clearance = float(string.clearance[obs])  # m
print(f"observation node {obs} at x = {string.mesh.nodes[obs]:.2f} m, clearance r_c = {1e3 * clearance:.1f} mm")

# %% [markdown]
# ## The common time span and the differences over it
#
# The full run is usually the shorter one. Both store samples on the same output grid;
# the reduced signals are taken at the full run's output instants. Besides the
# comparison of the figure (reduced vs complete, as in the dissertation), the reduced
# model is also compared with the simplified full model, the model it is built from, to
# separate the error of the reduction from the effect of the geometric forces.

# %%
span = min(runs["complete"]["t"][-1], runs["reduced"]["t"][-1])
t = runs["complete"]["t"][runs["complete"]["t"] <= span + 1e-9]
common = {}
for name, run in runs.items():
    common[name] = {
        "radial": np.interp(t, run["t"], np.hypot(run["v"], run["w"])),
        "bit_speed": np.interp(t, run["t"], run["bit_speed"]),
    }
print(f"common span: 0-{span:g} s ({t.size} samples)")


def differences(a, b):
    d_r = np.abs(common[a]["radial"] - common[b]["radial"])
    d_b = np.abs(common[a]["bit_speed"] - common[b]["bit_speed"])
    apart = np.flatnonzero(d_r > 0.01 * clearance)
    return {"max_radial_difference_mm": 1e3 * float(np.nanmax(d_r)),
            "max_radial_difference_over_clearance": float(np.nanmax(d_r)) / clearance,
            "rms_radial_difference_mm": 1e3 * float(np.sqrt(np.nanmean(d_r**2))),
            "max_bit_speed_difference_rad_s": float(np.nanmax(d_b)),
            "max_bit_speed_difference_over_omega": float(np.nanmax(d_b)) / omega,
            "max_bit_speed_difference_at_s": float(t[int(np.nanargmax(d_b))]),
            "radial_onset_s": float(t[apart[0]]) if apart.size else None}


comparisons = {f"{a}_vs_{b}": differences(a, b) for a, b in
               (("reduced", "complete"), ("reduced", "simplified"), ("complete", "simplified"))}
for name, d in comparisons.items():
    onset = "never" if d["radial_onset_s"] is None else f"{d['radial_onset_s']:.2f} s"
    print(f"{name:24s} max |dr| = {d['max_radial_difference_mm']:.3g} mm "
          f"({100 * d['max_radial_difference_over_clearance']:.3g} % of r_c), "
          f"rms {d['rms_radial_difference_mm']:.3g} mm; "
          f"max |d bit speed| = {d['max_bit_speed_difference_rad_s']:.3g} rad/s "
          f"({100 * d['max_bit_speed_difference_over_omega']:.3g} % of Omega) "
          f"at t = {d['max_bit_speed_difference_at_s']:.2f} s; "
          f"|dr| > 1 % r_c from {onset}")

# %% [markdown]
# ## Regime indicators
#
# The stored indicators cover the last 20 % of each run, which are different windows
# when the runs have different lengths. For a like-for-like value, the severity index
# is also computed from the recorded bit speeds over the last 20 % of the common span
# (from the output samples, so slightly below the value from every time step). The first
# contact of any node with the wall is read from the recorded maximum of $r/r_c$.

# %%
late = t >= 0.8 * span - 1e-9
indicators = {}
for name in ("complete", "reduced"):
    reg = runs[name]["regime"]
    speed = common[name]["bit_speed"][late]
    same_window = float(severity_index(speed.max(), speed.min(), omega))
    touching = np.flatnonzero(runs[name]["radial_ratio_max"] > 1.0)
    first = float(runs[name]["t"][touching[0]]) if touching.size else None
    indicators[name] = {"severity_index": reg["severity_index"], "severity_index_common_window": same_window,
                        "whirl_frequency_hz": reg["whirl_frequency_hz"], "contact": reg["contact"],
                        "max_radial_over_clearance": reg["max_radial_over_clearance"],
                        "first_contact_any_node_s": first}
    print(f"{name:10s} S = {reg['severity_index']:.3f} (own window), {same_window:.3f} (last 20 % of the common "
          f"span); whirl {reg['whirl_frequency_hz']:+.3f} Hz; contact {reg['contact']}; "
          f"max r/r_c (any node) {reg['max_radial_over_clearance']:.3f}; first contact of any node "
          f"{'none within the run' if first is None else f'at t = {first:.2f} s'}")

# %% [markdown]
# ## The figure

# %%
def stride(n, limit=2000):
    """Step that leaves at most ``limit`` samples of ``n``."""
    return max(1, -(-n // limit))


d_r = np.abs(common["reduced"]["radial"] - common["complete"]["radial"])
if DISSERTATION_ZOOM_S is not None and span >= DISSERTATION_ZOOM_S[1]:
    zoom = DISSERTATION_ZOOM_S
else:  # centre the zoom on the largest difference
    width = max(0.1 * span, 20 * (t[1] - t[0]))
    start = max(t[0], min(float(t[int(np.nanargmax(d_r))]) - width / 2, t[-1] - width))
    zoom = (start, start + width)
in_zoom = (t >= zoom[0] - 1e-9) & (t <= zoom[1] + 1e-9)

labels = {"complete": "complete full model (2000 DOF)",
          "reduced": f"reduced model ({runs['reduced']['meta']['n_modes']} modes)"}
styles = {"complete": dict(color="C0", ls="-", lw=1.4), "reduced": dict(color="C1", ls="--", lw=1.2)}
fig = plt.figure(figsize=(11.0, 7.0))
grid = fig.add_gridspec(2, 3)
ax_r = fig.add_subplot(grid[0, :2])
ax_z = fig.add_subplot(grid[0, 2])
ax_b = fig.add_subplot(grid[1, :])
for name in ("complete", "reduced"):
    ax_r.plot(t, 1e3 * common[name]["radial"], label=labels[name], **styles[name])
    ax_z.plot(t[in_zoom], 1e3 * common[name]["radial"][in_zoom], **styles[name])
    ax_b.plot(t, common[name]["bit_speed"], label=labels[name], **styles[name])
r_top = 1e3 * max(np.nanmax(common[n]["radial"]) for n in ("complete", "reduced"))
if r_top > 0.5e3 * clearance:
    ax_r.axhline(1e3 * clearance, color="k", ls=":", lw=1.0, label=f"clearance $r_c$ = {1e3 * clearance:.0f} mm")
else:
    ax_r.set_title(f"clearance $r_c$ = {1e3 * clearance:.0f} mm lies above the plotted range", fontsize=9)
ax_r.axvspan(*zoom, color="0.85", zorder=0, label="zoomed interval")
ax_b.axhline(omega, color="k", ls=":", lw=1.0, label=rf"top speed $\Omega$ = {omega:.2f} rad/s")
ax_r.set_ylabel("radial displacement $r$ (mm)")
ax_z.set_ylabel("$r$ (mm)")
ax_z.set_title(f"(a) zoom, t = {zoom[0]:.3g}–{zoom[1]:.3g} s", fontsize=9)
ax_b.set_ylabel(r"bit speed $\dot\phi_{bit}$ (rad/s)")
for ax in (ax_r, ax_z, ax_b):
    ax.set_xlabel("time $t$ (s)")
ax_r.set_xlim(0.0, span)
ax_b.set_xlim(0.0, span)
ax_r.set_ylim(0.0, None)
bit = np.concatenate([common[n]["bit_speed"] for n in ("complete", "reduced")])
ax_b.set_ylim(min(0.0, np.nanmin(bit)), 1.15 * max(omega, np.nanmax(bit)))
ax_r.legend(loc="upper left", fontsize=8)
ax_b.legend(loc="upper right", fontsize=8, ncols=3)
figures.label_panels([ax_r, ax_b])
fig.suptitle(f"Complete full model vs reduced model, $W_{{ob}}$ = {wob_kN:g} kN, {rpm:g} rpm "
             f"(common span {span:g} s)", fontsize=10)
fig.tight_layout()

# %%
k = stride(t.size)
ctx.save(fig, {
    "case": CASE, "wob_kN": wob_kN, "rpm": rpm, "common_span_s": span,
    "full_duration_s": runs["complete"]["meta"]["duration"], "reduced_duration_s": meta["duration"],
    "clearance_m": clearance, "zoom_s": list(zoom),
    "t_s": t[::k],
    **{f"radial_mm/{n}": 1e3 * common[n]["radial"][::k] for n in ("complete", "reduced")},
    **{f"bit_speed_rad_s/{n}": common[n]["bit_speed"][::k] for n in ("complete", "reduced")},
    "comparisons": comparisons,
    "indicators": indicators,
})

# %% [markdown]
# ## Comparison with the dissertation
#
# - *Span.* The dissertation compares 100 s; we compare over the common span printed
#   above, which is the full run's length (shorter than 100 s for cost; a fraction of a
#   second with the `quick` profile). The zoom is centred on the largest difference.
# - *Agreement.* The text expects agreement until the impact and a quantitative
#   divergence after it. Ours: the printed onset time at which the radial displacements
#   first differ by more than 1 % of the clearance, and the maximum differences over the
#   span. If the full run ends before any node touches the wall (no first contact
#   printed for the complete model), the comparison covers only the phase before the
#   impact.
#   The reduced-vs-simplified line isolates the truncation to 500 modes and the larger
#   time step; the complete-vs-simplified line is the effect of the geometric forces
#   (Fig. 5.7 notebook).
# - *Start-up.* The bit torque acts from $t = 0$ on a bit that turns at the top speed,
#   so the bit speed drops sharply in the first hundredths of a second; the reduced model
#   resolves that drop with its 40 times larger step less well. A largest bit-speed
#   difference printed at the first output samples is this start-up offset, not a
#   drift.
# - *Phenomena.* The qualitative check of the text — impact, severe torsional vibration
#   and backward whirl in both models — needs a full run that reaches the impact: compare
#   the printed contact flags and whirl frequencies of the two runs, which cover the last
#   20 % of each run's own length.
