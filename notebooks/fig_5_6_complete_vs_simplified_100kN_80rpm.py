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
# # Fig. 5.6 — complete and simplified models at $W_{ob}$ = 100 kN, 80 rpm
#
# Sec. 5.2 asks whether the geometric nonlinear forces $\mathbf f_K$, $\mathbf f_M$ and
# $\mathbf f_G$ (the terms of Eqs. 3.42–3.44 beyond the unbalance) change the response.
# The *complete* model keeps them, the *simplified* model drops them; both keep the
# unbalance, the wall contact and the bit–rock torque. Both are integrated here with
# every degree of freedom of the simulation mesh (2000 DOF for mesh `4n`), Rayleigh
# damping and the time step of the full model.
#
# This is the second of the three cases of Sec. 5.2: a moderate weight on bit at
# $\Omega$ = 80 rpm = 1.33 Hz (the caption of Fig. 5.6 prints 1.67 Hz, which is not
# 80 rpm; the text gives 1.33 Hz), where the dissertation reports no severe torsional
# vibration, forward whirl and again no major effect of the geometric forces.
#
# Panel (a) shows the radial displacement $r = \sqrt{v^2 + w^2}$ of the geometric centre
# at the observation node (the middle node of the last BHA section), with a zoom on a
# short interval; panel (b) the bit speed.
#
# Input: `full/c100_80_simplified.npz` and `full/c100_80_complete.npz` of the workflow
# step `time_history_full`.

# %%
import numpy as np
import matplotlib.pyplot as plt

from drillstring import figures
from drillstring.fem import DrillString
from drillstring.provenance import read_npz

figures.style()
ctx = figures.context("fig_5_6_complete_vs_simplified_100kN_80rpm")
CASE = "c100_80"
MODELS = ("simplified", "complete")
DISSERTATION_DURATION_S = 100.0  # Sec. 5.3: every time history of the text runs 100 s

runs = {}
for model in MODELS:
    arrays, meta = read_npz(ctx.result(f"full/{CASE}_{model}.npz"))
    key = f"{CASE}/{model}"
    runs[model] = {
        "t": arrays[f"{key}/t"],
        "radial": np.hypot(arrays[f"{key}/v_obs"], arrays[f"{key}/w_obs"]),
        "bit_speed": arrays[f"{key}/bit_speed"],
        "radial_ratio_max": arrays[f"{key}/radial_ratio_max"],  # max over all nodes of r / r_c
        "meta": meta,
    }
meta = runs["complete"]["meta"]
wob_kN, rpm, duration = meta["wob_kN"], meta["rpm"], meta["duration"]
omega = 2 * np.pi * rpm / 60.0  # rad/s
print(f"profile {ctx.profile_name}: W_ob = {wob_kN:g} kN, {rpm:g} rpm (Omega = {omega:.3f} rad/s = "
      f"{rpm / 60:.2f} Hz), {meta['dof']} DOF, dt = {meta['dt']:g} s")
print(f"simulated time: {duration:g} s (the dissertation integrates {DISSERTATION_DURATION_S:g} s)")

# %% [markdown]
# The observation node and its radial clearance $r_c = (D_{hole} - D_o)/2$ come from the
# finite-element model of this profile, not from the result file.

# %%
string = DrillString(ctx.params, ctx.profile["mesh.simulation"], wob_kN * 1e3)
obs = string.observation_node()
clearance = float(string.clearance[obs])  # m
print(f"observation node {obs} at x = {string.mesh.nodes[obs]:.2f} m, clearance r_c = {1e3 * clearance:.1f} mm")

# %% [markdown]
# ## How far apart are the two models?
#
# Both runs share the output grid, so the differences are taken sample by sample over
# the whole run. The onset time is the first instant at which the radial displacements
# differ by more than 1 % of the clearance.

# %%
t = runs["complete"]["t"]
assert np.array_equal(t, runs["simplified"]["t"]), "the two runs must share the output grid"
d_radial = np.abs(runs["complete"]["radial"] - runs["simplified"]["radial"])
d_bit = np.abs(runs["complete"]["bit_speed"] - runs["simplified"]["bit_speed"])
apart = np.flatnonzero(d_radial > 0.01 * clearance)
onset_s = float(t[apart[0]]) if apart.size else None
differences = {
    "max_radial_difference_mm": 1e3 * float(np.nanmax(d_radial)),
    "max_radial_difference_over_clearance": float(np.nanmax(d_radial)) / clearance,
    "max_bit_speed_difference_rad_s": float(np.nanmax(d_bit)),
    "max_bit_speed_difference_over_omega": float(np.nanmax(d_bit)) / omega,
    "radial_onset_s": onset_s,
}
print(f"max |r_complete - r_simplified| = {differences['max_radial_difference_mm']:.3g} mm "
      f"= {100 * differences['max_radial_difference_over_clearance']:.3g} % of r_c")
print(f"max |bit speed difference|      = {differences['max_bit_speed_difference_rad_s']:.3g} rad/s "
      f"= {100 * differences['max_bit_speed_difference_over_omega']:.3g} % of Omega")
print("radial displacements differ by more than 1 % of r_c from t =",
      f"{onset_s:g} s" if onset_s is not None else "never (within this run)")

# %% [markdown]
# ## Regime indicators of the two runs
#
# The indicators are those of the workflow (Sec. 5.3): severity index $S$ (Eq. 5.2),
# dominant whirl frequency and contact, over the last 20 % of the run; the first
# contact of any node with the wall is read from the recorded maximum of $r/r_c$.

# %%
indicators = {}
for model in MODELS:
    reg = runs[model]["meta"]["regime"]
    indicators[model] = {k: reg[k] for k in ("severity_index", "severe", "whirl_frequency_hz", "backward_whirl",
                                             "contact", "max_radial_over_clearance", "diverged")}
    touching = np.flatnonzero(runs[model]["radial_ratio_max"] > 1.0)
    indicators[model]["first_contact_any_node_s"] = float(t[touching[0]]) if touching.size else None
    print(f"{model:10s} S = {reg['severity_index']:.4f} ({'severe' if reg['severe'] else 'not severe'}), "
          f"whirl {reg['whirl_frequency_hz']:+.3f} Hz, contact {reg['contact']}, "
          f"max r/r_c (all nodes) {reg['max_radial_over_clearance']:.3f}, "
          f"wall time {runs[model]['meta']['wall_time_s']:.1f} s")
    first = indicators[model]["first_contact_any_node_s"]
    print(f"{'':10s} first contact of any node with the wall: "
          f"{'none within the run' if first is None else f't = {first:.2f} s'}")
print(f"complete / simplified wall time: "
      f"{runs['complete']['meta']['wall_time_s'] / runs['simplified']['meta']['wall_time_s']:.2f}")

# %% [markdown]
# ## The figure
#
# The zoom is centred on the instant of the largest radial difference. Curves are
# drawn from every stored sample; the JSON file keeps at most about 2000 points per
# curve.

# %%
def stride(n, limit=2000):
    """Step that leaves at most ``limit`` samples of ``n``."""
    return max(1, -(-n // limit))


width = max(0.1 * duration, 20 * (t[1] - t[0]))
centre = float(t[int(np.nanargmax(d_radial))])
start = max(t[0], min(centre - width / 2, t[-1] - width))
zoom = (start, start + width)
in_zoom = (t >= zoom[0]) & (t <= zoom[1])

styles = {"simplified": dict(color="C0", ls="-", lw=1.4), "complete": dict(color="C1", ls="--", lw=1.2)}
fig = plt.figure(figsize=(11.0, 7.0))
grid = fig.add_gridspec(2, 3)
ax_r = fig.add_subplot(grid[0, :2])
ax_z = fig.add_subplot(grid[0, 2])
ax_b = fig.add_subplot(grid[1, :])
for model in MODELS:
    run = runs[model]
    ax_r.plot(t, 1e3 * run["radial"], label=f"{model} model", **styles[model])
    ax_z.plot(t[in_zoom], 1e3 * run["radial"][in_zoom], **styles[model])
    ax_b.plot(t, run["bit_speed"], label=f"{model} model", **styles[model])
r_top = 1e3 * max(np.nanmax(runs[m]["radial"]) for m in MODELS)
if r_top > 0.5e3 * clearance:
    ax_r.axhline(1e3 * clearance, color="k", ls=":", lw=1.0, label=f"clearance $r_c$ = {1e3 * clearance:.0f} mm")
else:
    ax_r.set_title(f"clearance $r_c$ = {1e3 * clearance:.0f} mm lies above the plotted range", fontsize=9)
ax_r.axvspan(*zoom, color="0.85", zorder=0, label="zoomed interval")
ax_b.axhline(omega, color="k", ls=":", lw=1.0, label=rf"top speed $\Omega$ = {omega:.2f} rad/s")
ax_r.set_ylabel("radial displacement $r$ (mm)")
ax_z.set_title(f"(a) zoom, t = {zoom[0]:.3g}–{zoom[1]:.3g} s", fontsize=9)
ax_z.set_ylabel("$r$ (mm)")
ax_b.set_ylabel(r"bit speed $\dot\phi_{bit}$ (rad/s)")
for ax in (ax_r, ax_z, ax_b):
    ax.set_xlabel("time $t$ (s)")
ax_r.set_xlim(t[0], t[-1])
ax_b.set_xlim(t[0], t[-1])
ax_r.set_ylim(0.0, None)
bit_range = [np.nanmin([runs[m]["bit_speed"] for m in MODELS]), np.nanmax([runs[m]["bit_speed"] for m in MODELS])]
ax_b.set_ylim(min(0.0, bit_range[0]), 1.15 * max(omega, bit_range[1]))
ax_r.legend(loc="upper left", fontsize=8)
ax_b.legend(loc="upper right", fontsize=8, ncols=3)
figures.label_panels([ax_r, ax_b])
fig.suptitle(f"Complete vs simplified full model, $W_{{ob}}$ = {wob_kN:g} kN, {rpm:g} rpm "
             f"({duration:g} s simulated)", fontsize=10)
fig.tight_layout()

# %%
k = stride(t.size)
ctx.save(fig, {
    "case": CASE,
    "wob_kN": wob_kN,
    "rpm": rpm,
    "duration_s": duration,
    "dissertation_duration_s": DISSERTATION_DURATION_S,
    "clearance_m": clearance,
    "t_s": t[::k],
    **{f"radial_mm/{m}": 1e3 * runs[m]["radial"][::k] for m in MODELS},
    **{f"bit_speed_rad_s/{m}": runs[m]["bit_speed"][::k] for m in MODELS},
    "zoom_s": list(zoom),
    **differences,
    "indicators": indicators,
    "wall_time_s": {m: runs[m]["meta"]["wall_time_s"] for m in MODELS},
})

# %% [markdown]
# ## Comparison with the dissertation
#
# - *Run length.* The dissertation integrates 100 s. A full-DOF run is expensive (the
#   wall times are printed above), so this repository's `paper` profile integrates the
#   full model for a shorter time and the `quick` profile for a fraction of a second; the
#   simulated time is printed at the top and in the figure title. The "last 20 %" of a
#   shorter run is not the dissertation's steady state, so the severity indices above
#   describe the start-up, not the limit cycle. The text finds no severe torsional
#   vibration here ($S \approx 0$ in Fig. 5.8).
# - *Effect of the geometric forces.* The text draws the same conclusion as for Fig. 5.5:
#   the nonlinearities have no major effect. Ours is measured by the printed maximum
#   differences of the radial displacement (relative to the clearance) and of the bit
#   speed (relative to $\Omega$); an onset time printed above marks where the two runs
#   separate. The whirl direction of this case is discussed in the Fig. 5.9 notebook,
#   which also checks whether the lateral start-up transient has died out by the end
#   of a (longer) reduced-model run.
# - *Cost.* The text adopts the simplified model because the geometric forces are
#   expensive; the printed wall-time ratio quantifies that for our implementation
#   (it is the wall time recorded by each run, so other jobs sharing the machine at the
#   time distort it).
