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
# # Fig. 5.13 — the three damping models at $W_{ob}$ = 220 kN, 60 rpm
#
# The third condition of Sec. 5.3.2 runs the three lateral damping laws of chapter 4
# (Fig. 5.10: $C_{L_1}$ Rayleigh, $C_{L_2}$ adapted Rayleigh, $C_{L_3}$ polynomial; the
# torsional damping is common) at $\Omega$ = 60 rpm = 1 Hz. In the dissertation the
# bit–rock interaction first drives a severe stick-slip, the string then hits the
# wall, and the motion turns into backward whirl. The radial displacements of the three
# laws end up alike, the bit speeds very different, and model 3 penetrates the wall a
# little more. The whirl spectrum (panel c) confirms the backward whirl; its extent
# depends on the law: $|\dot\theta| < 4.5$ for model 1, $< 7.5$ for model 2 and $< 2$ for
# model 3.
#
# Panel (a) shows the radial displacement $r = \sqrt{v^2 + w^2}$ at the observation
# node (middle of the last BHA section), panel (b) the bit speed and panel (c) the
# two-sided whirl spectrum of $z = v + jw$ over the steady window (last 20 %). The
# caption of Fig. 5.13 lists the panels in another order than its text; we follow the
# text.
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
from drillstring.regimes import rolling_whirl_frequency, whirl_spectrum

figures.style()
ctx = figures.context("fig_5_13_damping_models_220kN_60rpm")
CASE = "c220_60"
SHOW_S = None  # plot the whole run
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
# ## When does the string reach the wall?
#
# First instant at which the observation node, or any node, has $r > r_c$, and the
# severity index of the bit speed before that instant (from 1 s on, to skip the first
# drop of the bit speed from the initial rigid rotation).

# %%
for m in MODELS:
    at_obs = np.flatnonzero(runs[m]["radial"] > clearance)
    any_node = np.flatnonzero(arrays[f"{CASE}/{m}/radial_ratio_max"] > 1.0)
    first_obs = float(t[at_obs[0]]) if at_obs.size else None
    first_any = float(t[any_node[0]]) if any_node.size else None
    before = (t >= 1.0) & (t < (first_any if first_any is not None else duration))
    speed = runs[m]["bit_speed"][before]
    # undefined when the wall is reached within the first second, before any stick-slip cycle
    S_before = float((speed.max() - speed.min()) / (2 * omega)) if speed.size > 1 else float("nan")
    r_steady = runs[m]["radial"][steady]
    summary[m].update({"first_contact_observation_node_s": first_obs, "first_contact_any_node_s": first_any,
                       "severity_before_contact": S_before,
                       "steady_radial_mean_over_clearance": float(np.nanmean(r_steady)) / clearance,
                       "steady_fraction_in_contact": float(np.mean(r_steady > clearance))})
    print(f"{m:10s} first contact: any node "
          f"{'never' if first_any is None else f't = {first_any:.2f} s'}, observation node "
          f"{'never' if first_obs is None else f't = {first_obs:.2f} s'}; S before contact = "
          f"{'undefined (contact within the first second)' if np.isnan(S_before) else f'{S_before:.3f}'}; "
          f"steady window: mean r/r_c = {summary[m]['steady_radial_mean_over_clearance']:.3f}, "
          f"in contact {100 * summary[m]['steady_fraction_in_contact']:.0f} % of the time")

# %% [markdown]
# ## Whirl spectra and their extent
#
# The text's $\dot\theta$ ranges carry no unit. We read them as Hz, the unit of its
# whirl-frequency maps: in rad/s, model 3's range $|\dot\theta| < 2$ rad/s = 0.32 Hz could
# not even contain the backward whirl the text reports, which lies near the rolling
# frequency of Eq. 5.4 (printed below, about $-1.4$ Hz here). As "extent" we take the
# largest $|f|$ at which the amplitude still reaches 1 % (and, for comparison, 10 %) of
# the law's own largest peak, and, so that a law with a lower peak is not credited with
# a wider spectrum, the largest $|f|$ above one common level (1 % of the highest of the
# three peaks). The spectrum has no window, so leakage sets a floor not far below 1 %
# of the peak; a lower threshold would measure that floor rather than the dynamics.

# %%
outer_radius = float(string.node_outer_diameter[obs] / 2)
rolling_hz = float(rolling_whirl_frequency(omega, outer_radius, clearance)) / (2 * np.pi)
DISSERTATION_EXTENT_HZ = {"rayleigh": 4.5, "adapted": 7.5, "polynomial": 2.0}
spectra = {}
for m in MODELS:
    v, w = arrays[f"{CASE}/{m}/v_obs"][steady], arrays[f"{CASE}/{m}/w_obs"][steady]
    f, amp = whirl_spectrum(v, w, t[1] - t[0])
    spectra[m] = (f, amp)
    peak = amp.max()
    extent = {frac: float(np.abs(f[amp >= frac * peak]).max()) for frac in (0.10, 0.01)}
    summary[m].update({"spectrum_peak_hz": float(f[np.argmax(amp)]), "spectrum_peak_mm": 1e3 * float(peak),
                       "extent_10pct_hz": extent[0.10], "extent_1pct_hz": extent[0.01],
                       "dissertation_extent_hz": DISSERTATION_EXTENT_HZ[m]})
    print(f"{m:10s} largest peak {f[np.argmax(amp)]:+.3f} Hz ({1e3 * peak:.1f} mm); extent |f| at 10 %: "
          f"{extent[0.10]:.2f} Hz, at 1 %: {extent[0.01]:.2f} Hz; dissertation |theta_dot| < "
          f"{DISSERTATION_EXTENT_HZ[m]:g} (Hz)")
print(f"rolling backward whirl -Omega R_o / r_c = {rolling_hz:+.3f} Hz; resolution {f[1] - f[0]:.3f} Hz")
# the same absolute level for the three laws (1 % of the highest of their peaks), so a
# law with a lower peak is not credited with a wider spectrum
common_level = 1e-2 * max(spectra[m][1].max() for m in MODELS)
for m in MODELS:
    f, amp = spectra[m]
    summary[m]["extent_common_level_hz"] = float(np.abs(f[amp >= common_level]).max())
    print(f"{m:10s} extent at the common level {1e3 * common_level:.2f} mm: "
          f"{summary[m]['extent_common_level_hz']:.2f} Hz")
for measure in ("extent_1pct_hz", "extent_common_level_hz"):
    order = sorted(MODELS, key=lambda m: summary[m][measure])
    print(f"ordering by {measure} (narrowest first):", ", ".join(order),
          "| dissertation: polynomial, rayleigh, adapted")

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
fig = plt.figure(figsize=(10.0, 10.5))
grid = fig.add_gridspec(3, 1)
ax_r = fig.add_subplot(grid[0])
ax_b = fig.add_subplot(grid[1], sharex=ax_r)
ax_s = fig.add_subplot(grid[2])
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
ax_r.set_xlabel("time $t$ (s)")
ax_b.set_xlim(t[shown][0], t[shown][-1])
bit_top = max(np.nanmax(runs[m]["bit_speed"][shown]) for m in MODELS)
ax_b.set_ylim(min(0.0, min(np.nanmin(runs[m]["bit_speed"][shown]) for m in MODELS)), 1.2 * max(bit_top, omega))
ax_r.legend(loc="upper right", fontsize=8, ncols=3)
ax_b.legend(loc="upper right", fontsize=8, ncols=4)
F_MAX = 15.0  # Hz, the range of panel (c)
for m in MODELS:
    f, amp = spectra[m]
    band = (np.abs(f) <= F_MAX) & (f != 0.0)  # the mean is removed: the f = 0 bin is empty
    ax_s.semilogy(f[band], 1e3 * amp[band], label=labels[m], **styles[m])
    level = 1e-2 * summary[m]["spectrum_peak_mm"]  # mark the 1 % extent of each law
    ax_s.plot([-summary[m]["extent_1pct_hz"], summary[m]["extent_1pct_hz"]], [level, level], "|",
              color=styles[m]["color"], ms=12, mew=2)
ax_s.axvline(rolling_hz, color="C2", ls="-.", lw=1.0, label=rf"rolling $-\Omega R_o/r_c$ = {rolling_hz:+.2f} Hz")
ax_s.axvline(omega / (2 * np.pi), color="C4", ls="--", lw=1.0, label=r"synchronous $+\Omega/2\pi$")
ax_s.set_xlim(-F_MAX, F_MAX)
peak_mm = max(summary[m]["spectrum_peak_mm"] for m in MODELS)
ax_s.set_ylim(1e-4 * peak_mm, 3.0 * peak_mm)
ax_s.set_xlabel("whirl frequency (Hz)   [< 0: backward, > 0: forward]")
ax_s.set_ylabel("whirl amplitude (mm)")
ax_s.set_title("whirl spectrum at the observation node, steady window (bars: extent at 1 % of each peak)",
              fontsize=9)
ax_s.legend(loc="lower center", fontsize=8, ncols=3, frameon=True, framealpha=0.9, edgecolor="none")
figures.label_panels([ax_r, ax_b, ax_s])
fig.suptitle(f"Damping models, $W_{{ob}}$ = {wob_kN:g} kN, {rpm:g} rpm (reduced model, {meta['n_modes']} modes)",
             fontsize=10)
fig.tight_layout()

# %%
def f_band(m):
    """Spectrum of law ``m`` inside panel (c), thinned to at most ~2000 points."""
    f, amp = spectra[m]
    band = np.abs(f) <= F_MAX
    step = stride(int(band.sum()))
    return f[band][::step], amp[band][::step]


k = stride(int(shown.sum()))
ctx.save(fig, {
    "case": CASE, "wob_kN": wob_kN, "rpm": rpm, "duration_s": duration, "clearance_m": clearance,
    "t_s": t[shown][::k],
    **{f"radial_mm/{m}": 1e3 * runs[m]["radial"][shown][::k] for m in MODELS},
    **{f"bit_speed_rad_s/{m}": runs[m]["bit_speed"][shown][::k] for m in MODELS},
    **{f"damping_ratio_range/{m}": [float(ratios[m].min()), float(ratios[m].max())] for m in MODELS},
    **{f"spectrum_hz/{m}": f_band(m)[0] for m in MODELS},
    **{f"spectrum_mm/{m}": 1e3 * f_band(m)[1] for m in MODELS},
    "rolling_whirl_hz": rolling_hz,
    "summary": summary,
})

# %% [markdown]
# ## Comparison with the dissertation
#
# - *Sequence of events.* The text describes stick-slip first, then impact, then backward
#   whirl. Ours: the printed first-contact times, the severity index before contact,
#   and the sign of the largest whirl peak of each law. A first contact within the first
#   second or two is not caused by stick-slip: the string starts straight (MODEL_NOTES
#   §2), the unbalance and the weight on bit act at once, and the lateral overshoot of
#   the start-up reaches the wall. The text does not state its initial conditions, so
#   this part of the sequence depends on a choice the dissertation leaves open.
# - *Radial displacement alike, bit speed very different.* Compare the printed
#   steady-window mean $r/r_c$ of the three laws (alike when they agree to a few per
#   cent) with the printed largest bit-speed differences to the Rayleigh run.
# - *Model 3 penetrates more.* The text sees a slightly deeper penetration with the
#   polynomial law, which it attributes to that law's over-damping of high frequencies.
#   Our polynomial fit does not over-damp (printed ratios to Rayleigh, a few per cent
#   below one at every mode), so the printed mean $r/r_c$ decides this point without an
#   expectation from the law.
# - *Spectral extent.* The text orders the laws by the width of their whirl spectrum:
#   model 3 narrowest ($|\dot\theta| < 2$), model 1 in between ($< 4.5$), model 2
#   widest ($< 7.5$), read here as Hz. The adapted law damps the high modes least
#   (printed ratios: down to about half the Rayleigh value), so a wider spectrum for
#   model 2 is what the laws predict, and our printed ordering can be checked against
#   it. The narrow band of model 3 follows from an over-damped high band that our
#   polynomial fit does not have, so we do not expect to reproduce it: our models 1 and
#   3 should have similar extents. The extents depend on the threshold chosen (1 % and
#   10 % printed); the text does not say how it read them off its plot, so only the
#   ordering and the rough size are comparable.
