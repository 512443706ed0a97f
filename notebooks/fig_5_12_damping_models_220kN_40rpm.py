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
# # Fig. 5.12 — the three damping models at $W_{ob}$ = 220 kN, 40 rpm
#
# The second condition of Sec. 5.3.2 runs the three lateral damping laws of chapter 4
# (Fig. 5.10: $C_{L_1}$ Rayleigh, $C_{L_2}$ adapted Rayleigh, $C_{L_3}$ polynomial; the
# torsional damping is common) at a heavy weight on bit and a low top speed,
# $\Omega$ = 40 rpm = 0.67 Hz. The dissertation sees severe stick-slip — the bit nearly
# stops, then overshoots — and, through the torsional–lateral coupling, some
# differences between the laws in the radial displacement; as in Fig. 5.11 the
# polynomial law carries a low-frequency component. The text plots a shortened time
# interval for legibility; we plot the last 25 s of the run (all of it when the run is
# shorter).
#
# Panel (a) shows the radial displacement $r = \sqrt{v^2 + w^2}$ at the observation
# node (middle of the last BHA section), panel (b) the bit speed.
#
# Input: `time_histories_reduced.npz` (reduced model, 500 modes).

# %%
import numpy as np
import matplotlib.pyplot as plt

from drillstring import figures
from drillstring.damping import MODELS, damping_model
from drillstring.fem import DrillString
from drillstring.modal import modal_analysis
from drillstring.provenance import read_npz

figures.style()
ctx = figures.context("fig_5_12_damping_models_220kN_40rpm")
CASE = "c220_40"
SHOW_S = 25.0  # s: like the dissertation, show only the end of the run (all of it when shorter)
arrays, meta = read_npz(ctx.result("time_histories_reduced.npz"))
duration = meta["duration"]
steady_fraction = ctx.params.analysis["steady_state_fraction"]
runs = {}
for model in MODELS:
    key = f"{CASE}/{model}"
    runs[model] = {"t": arrays[f"{key}/t"],
                   "radial": np.hypot(arrays[f"{key}/v_obs"], arrays[f"{key}/w_obs"]),
                   "bit_speed": arrays[f"{key}/bit_speed"],
                   "info": meta["cases"][key]}
info = runs["rayleigh"]["info"]
wob_kN, rpm = info["wob_kN"], info["rpm"]
omega = 2 * np.pi * rpm / 60.0
t = runs["rayleigh"]["t"]
steady = t >= (1.0 - steady_fraction) * duration - 1e-9
print(f"profile {ctx.profile_name}: W_ob = {wob_kN:g} kN, {rpm:g} rpm (Omega = {omega:.3f} rad/s), "
      f"{meta['n_modes']} modes, {duration:g} s simulated (the dissertation: 100 s)")

# %%
string = DrillString(ctx.params, ctx.profile["mesh.simulation"], wob_kN * 1e3)
obs = string.observation_node()
clearance = float(string.clearance[obs])  # m
print(f"observation node {obs} at x = {string.mesh.nodes[obs]:.2f} m, clearance r_c = {1e3 * clearance:.1f} mm")

# %% [markdown]
# ## How the three laws differ at this string's modes
#
# The laws are evaluated at the lateral natural frequencies of the string at this
# $W_{ob}$ below the 5 Hz threshold, each scaled with the string's first lateral
# frequency $\omega_1$ as in the simulation.

# %%
threshold_hz = ctx.params.analysis["frequency_threshold"]
omega_lat = modal_analysis(string).families["y"].omega
inside = omega_lat[omega_lat / (2 * np.pi) <= threshold_hz]
ratios = {m: damping_model(ctx.params, m, float(omega_lat[0])).ratio(inside) for m in MODELS}
for m in MODELS:
    rel = ratios[m] / ratios["rayleigh"]
    print(f"{m:10s} xi = {100 * ratios[m].min():.3f}..{100 * ratios[m].max():.3f} % over {inside.size} modes "
          f"below {threshold_hz:g} Hz; relative to Rayleigh {rel.min():.3f}..{rel.max():.3f}")

# %% [markdown]
# ## Indicators and differences
#
# Per law: the workflow's regime indicators over the steady window (last 20 %), the
# radial displacement at the observation node in that window, and the largest
# difference to the Rayleigh run over the whole run.

# %%
summary = {}
for m in MODELS:
    run, inf = runs[m], runs[m]["info"]
    r = run["radial"]
    summary[m] = {
        "severity_index": inf["severity_index"], "severe": inf["severe"],
        "whirl_frequency_hz": inf["whirl_frequency_hz"], "backward_whirl": inf["backward_whirl"],
        "contact_any_node": inf["contact"], "max_radial_over_clearance_any_node": inf["max_radial_over_clearance"],
        "diverged": inf["diverged"],
        "steady_radial_mean_mm": 1e3 * float(np.nanmean(r[steady])),
        "steady_radial_max_mm": 1e3 * float(np.nanmax(r[steady])),
        "steady_radial_std_mm": 1e3 * float(np.nanstd(r[steady])),
        "max_radial_difference_to_rayleigh_mm": 1e3 * float(np.nanmax(np.abs(r - runs["rayleigh"]["radial"]))),
        "max_bit_speed_difference_to_rayleigh_rad_s":
            float(np.nanmax(np.abs(run["bit_speed"] - runs["rayleigh"]["bit_speed"]))),
        "steady_bit_speed_mean_rad_s": float(np.nanmean(run["bit_speed"][steady])),
    }
    s = summary[m]
    print(f"{m:10s} S = {s['severity_index']:.3f} ({'severe' if s['severe'] else 'not severe'}), "
          f"whirl {s['whirl_frequency_hz']:+.3f} Hz, contact (any node) {s['contact_any_node']}, "
          f"max r/r_c (any node) {s['max_radial_over_clearance_any_node']:.3f}")
    print(f"{'':10s} observation node, steady window: r mean {s['steady_radial_mean_mm']:.1f} mm, "
          f"max {s['steady_radial_max_mm']:.1f} mm, std {s['steady_radial_std_mm']:.1f} mm; "
          f"mean bit speed {s['steady_bit_speed_mean_rad_s']:.3f} rad/s")
    if m != "rayleigh":
        print(f"{'':10s} largest difference to Rayleigh: r {s['max_radial_difference_to_rayleigh_mm']:.1f} mm, "
              f"bit speed {s['max_bit_speed_difference_to_rayleigh_rad_s']:.3f} rad/s")
smallest = min(MODELS, key=lambda m: summary[m]["steady_radial_mean_mm"])
print(f"smallest mean radial displacement in the steady window: {smallest}")

# %% [markdown]
# How fast does the bit settle? The time after which the bit speed stays within 5 % of
# $\Omega$ (none if it never does within the run).

# %%
for m in MODELS:
    outside = np.flatnonzero(np.abs(runs[m]["bit_speed"] - omega) > 0.05 * omega)
    settled = float(t[outside[-1] + 1]) if outside.size and outside[-1] + 1 < t.size else (
        0.0 if not outside.size else None)
    summary[m]["bit_speed_settled_s"] = settled
    print(f"{m:10s} bit speed within 5 % of Omega from t = "
          f"{'never (within the run)' if settled is None else f'{settled:.2f} s'}")

# %% [markdown]
# ## The figure

# %%
def stride(n, limit=2000):
    """Step that leaves at most ``limit`` samples of ``n``."""
    return max(1, -(-n // limit))


labels = {"rayleigh": r"$C_{L_1}$ Rayleigh", "adapted": r"$C_{L_2}$ adapted Rayleigh",
          "polynomial": r"$C_{L_3}$ polynomial"}
styles = {"rayleigh": dict(color="C0", ls="-", lw=1.2), "adapted": dict(color="C1", ls="--", lw=1.1),
          "polynomial": dict(color="k", ls=":", lw=1.4)}
shown = np.ones_like(t, bool) if SHOW_S is None else t >= duration - SHOW_S - 1e-9
fig, (ax_r, ax_b) = plt.subplots(2, 1, figsize=(10.0, 7.0), sharex=True)
for m in MODELS:
    ax_r.plot(t[shown], 1e3 * runs[m]["radial"][shown], label=labels[m], **styles[m])
    ax_b.plot(t[shown], runs[m]["bit_speed"][shown], label=labels[m], **styles[m])
r_top = 1e3 * max(np.nanmax(runs[m]["radial"][shown]) for m in MODELS)
if r_top > 0.5e3 * clearance:
    ax_r.axhline(1e3 * clearance, color="0.3", ls="-.", lw=1.0, label=f"clearance $r_c$ = {1e3 * clearance:.0f} mm")
    ax_r.set_ylim(0.0, 1.4 * max(r_top, 1e3 * clearance))
else:
    ax_r.set_ylim(0.0, 1.4 * r_top)
    ax_r.set_title(f"observation node; clearance $r_c$ = {1e3 * clearance:.0f} mm lies above the plotted range",
                   fontsize=9)
ax_b.axhline(omega, color="0.3", ls="-.", lw=1.0, label=rf"top speed $\Omega$ = {omega:.2f} rad/s")
ax_r.axvspan((1.0 - steady_fraction) * duration, duration, color="0.92", zorder=0, label="steady window")
ax_r.set_ylabel("radial displacement $r$ (mm)")
ax_b.set_ylabel(r"bit speed $\dot\phi_{bit}$ (rad/s)")
ax_b.set_xlabel("time $t$ (s)")
ax_b.set_xlim(t[shown][0], t[shown][-1])
bit_top = max(np.nanmax(runs[m]["bit_speed"][shown]) for m in MODELS)
ax_b.set_ylim(min(0.0, min(np.nanmin(runs[m]["bit_speed"][shown]) for m in MODELS)), 1.2 * max(bit_top, omega))
ax_r.legend(loc="upper right", fontsize=8, ncols=3)
ax_b.legend(loc="upper right", fontsize=8, ncols=4)
figures.label_panels([ax_r, ax_b])
fig.suptitle(f"Damping models, $W_{{ob}}$ = {wob_kN:g} kN, {rpm:g} rpm (reduced model, {meta['n_modes']} modes)",
             fontsize=10)
fig.tight_layout()

# %%
k = stride(int(shown.sum()))
ctx.save(fig, {
    "case": CASE, "wob_kN": wob_kN, "rpm": rpm, "duration_s": duration, "clearance_m": clearance,
    "t_s": t[shown][::k],
    **{f"radial_mm/{m}": 1e3 * runs[m]["radial"][shown][::k] for m in MODELS},
    **{f"bit_speed_rad_s/{m}": runs[m]["bit_speed"][shown][::k] for m in MODELS},
    **{f"damping_ratio_range/{m}": [float(ratios[m].min()), float(ratios[m].max())] for m in MODELS},
    "summary": summary,
})

# %% [markdown]
# ## Comparison with the dissertation
#
# - *Stick-slip.* The text finds severe torsional vibration for all three laws. Ours:
#   the printed $S$ (severe when $S > 0.8$) and panel (b). The torsional damping is the
#   same for the three laws, so the bit speed differs only through the lateral motion;
#   the largest printed bit-speed differences to the Rayleigh run measure that. The
#   index needs a steady window that holds whole stick-slip cycles (see the Fig. 5.8
#   notebook for the cycle period); a short run underestimates it.
# - *Radial displacement.* The text reports visible differences between the laws at
#   this low top speed, explained by the coupling: during the slip phase the BHA spins
#   much faster than the top drive. Compare the printed steady-window statistics and
#   the largest differences to the Rayleigh run with the clearance, and note whether
#   any node reaches the wall (the contact flag): the text describes this case as
#   forward whirl without impact.
# - *The polynomial law.* The text's low-frequency component of model 3 comes with an
#   over-damped high band. This repository's polynomial fit (non-negative coefficients,
#   Fig. 4.1 and Fig. 5.10 notebooks) stays within a few per cent below the Rayleigh law
#   at every mode below the threshold (printed ratios). Its linear response is therefore
#   close to model 1's, and any larger difference printed above is not a property of
#   the law but the sensitivity of this response: each slip phase spins the BHA up and
#   kicks the lateral motion (the bursts of panel (a)), and a small change of damping
#   shifts the later bursts in phase and amplitude. Panel (b) shows that the torsional
#   cycle itself hardly depends on the lateral law.
