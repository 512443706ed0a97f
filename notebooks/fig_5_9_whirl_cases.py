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
# # Fig. 5.9 — whirl direction and wall contact in two drilling conditions
#
# The whirl criterion of Sec. 5.3: write the lateral motion of a node as the complex
# number $z = v + j w$ (Eq. 5.3), take its two-sided spectrum over the steady window
# (the last 20 % of a run) and read the sign of the frequency with the largest
# amplitude — positive is forward whirl, negative backward whirl. Fig. 5.9 applies it at
# the observation node (middle of the last BHA section) to
#
# | case | $W_{ob}$ | top speed | dissertation |
# |---|---|---|---|
# | 1 | 100 kN | 80 rpm (1.33 Hz) | forward whirl, far from the wall |
# | 2 | 160 kN | 105 rpm (1.75 Hz) | backward whirl, permanent contact with slight wall penetration |
#
# Panel (a) is the whirl spectrum, panel (b) the radial displacement with the clearance.
# Two reference frequencies are marked: the synchronous forward whirl $+\Omega/2\pi$
# (unbalance) and the backward whirl of pure rolling, $\dot\theta_{bw} = -\Omega R_o/r_c$
# (Eq. 5.4, converted to Hz).
#
# Input: `time_histories_reduced.npz` (reduced model, 500 modes, Rayleigh damping).

# %%
import numpy as np
import matplotlib.pyplot as plt

from drillstring import figures, history_analysis
from drillstring.damping import damping_model
from drillstring.fem import DrillString
from drillstring.regimes import whirl_spectrum

figures.style()
ctx = figures.context("fig_5_9_whirl_cases")
reduced = history_analysis.read_reduced(ctx, ctx.input("reduced", "reduced"))
meta = reduced.meta
CASES = {"c100_80": "forward", "c160_105": "backward"}  # case -> whirl direction in the dissertation
DAMPING = "rayleigh"
duration = meta["duration"]
steady_fraction = ctx.params.analysis["steady_state_fraction"]
print(f"profile {ctx.profile_name}: {duration:g} s simulated (the text gives no duration; the paper profile runs 100 s), "
      f"steady window = last {100 * steady_fraction:g} % = {steady_fraction * duration:g} s")

# %% [markdown]
# The observation node, its clearance $r_c$ and its outer radius $R_o$ come from the
# finite-element model (they do not depend on $W_{ob}$).

# %%
point = history_analysis.observation_point(ctx, 220.0)
clearance, outer_radius = point.clearance, point.outer_radius  # m
print(f"observation node {point.node} at x = {point.position:.2f} m: R_o = {1e3 * outer_radius:.1f} mm, "
      f"r_c = {1e3 * clearance:.1f} mm, R_o / r_c = {outer_radius / clearance:.3f}")

runs = {}
for case in CASES:
    run = reduced.run(case, DAMPING)
    steady = history_analysis.steady_window(run.t, duration, steady_fraction)
    f, amp = whirl_spectrum(run.v[steady], run.w[steady], run.t[1] - run.t[0])
    runs[case] = {"t": run.t, "v": run.v, "w": run.w, "radial": run.radial, "steady": steady, "omega": run.omega,
                  "f": f, "amp": amp, "info": run.regime, "rolling_hz": point.rolling_whirl_hz(run.omega)}

# %% [markdown]
# ## The whirl criterion, and what stands behind the largest peak
#
# Besides the largest peak (the criterion), look at the synchronous forward peak (the
# bin nearest $+\Omega/2\pi$), the largest peak of each sign, and the mirror bin of the
# largest peak: a free lateral vibration of an axisymmetric string traces a line or an
# ellipse, which appears as a pair of peaks at $\pm f$; a true whirl leaves one side
# much weaker than the other.

# %%
def bin_near(f, target):
    return int(np.argmin(np.abs(f - target)))


summary = {}
for case, dissertation in CASES.items():
    run = runs[case]
    f, amp, omega, info = run["f"], run["amp"], run["omega"], run["info"]
    i_max = int(np.argmax(amp))
    i_sync = bin_near(f, omega / (2 * np.pi))
    i_mirror = bin_near(f, -f[i_max])
    forward, backward = f > 0, f < 0
    i_fwd = np.flatnonzero(forward)[np.argmax(amp[forward])]
    i_bwd = np.flatnonzero(backward)[np.argmax(amp[backward])]
    r_steady = run["radial"][run["steady"]]
    summary[case] = {
        "wob_kN": info["wob_kN"], "rpm": info["rpm"],
        "dissertation_whirl": dissertation,
        "whirl_frequency_hz": float(f[i_max]), "whirl_frequency_hz_stored": info["whirl_frequency_hz"],
        "peak_amplitude_mm": 1e3 * float(amp[i_max]),
        "mirror_amplitude_mm": 1e3 * float(amp[i_mirror]),
        "synchronous_frequency_hz": float(f[i_sync]), "synchronous_amplitude_mm": 1e3 * float(amp[i_sync]),
        "largest_forward_hz": float(f[i_fwd]), "largest_forward_mm": 1e3 * float(amp[i_fwd]),
        "largest_backward_hz": float(f[i_bwd]), "largest_backward_mm": 1e3 * float(amp[i_bwd]),
        "rolling_whirl_hz": run["rolling_hz"], "rolling_whirl_hz_stored": info["rolling_whirl_hz"],
        "frequency_resolution_hz": float(f[1] - f[0]),
        "steady_radial_mean_over_clearance": float(r_steady.mean()) / clearance,
        "steady_radial_max_over_clearance": float(r_steady.max()) / clearance,
        "steady_fraction_in_contact": float(np.mean(r_steady > clearance)),
        "contact_any_node": info["contact"],
        "max_radial_over_clearance_any_node": info["max_radial_over_clearance"],
    }
    s = summary[case]
    ours = "backward" if s["whirl_frequency_hz"] < 0 else "forward"
    print(f"{case}: W_ob = {s['wob_kN']:g} kN, {s['rpm']:g} rpm (Omega/2pi = {omega / (2 * np.pi):.3f} Hz), "
          f"resolution {s['frequency_resolution_hz']:.3f} Hz")
    print(f"  largest peak {s['whirl_frequency_hz']:+.3f} Hz ({s['peak_amplitude_mm']:.2f} mm) -> {ours} whirl "
          f"[stored {s['whirl_frequency_hz_stored']:+.3f} Hz]; dissertation: {dissertation} "
          f"-> {'agrees' if ours == dissertation else 'DISAGREES'}")
    print(f"  mirror bin {-s['whirl_frequency_hz']:+.3f} Hz: {s['mirror_amplitude_mm']:.2f} mm; "
          f"synchronous {s['synchronous_frequency_hz']:+.3f} Hz: {s['synchronous_amplitude_mm']:.2f} mm "
          f"({s['synchronous_amplitude_mm'] / s['peak_amplitude_mm']:.2f} of the largest peak)")
    print(f"  largest forward peak {s['largest_forward_hz']:+.3f} Hz ({s['largest_forward_mm']:.2f} mm), "
          f"largest backward peak {s['largest_backward_hz']:+.3f} Hz ({s['largest_backward_mm']:.2f} mm); "
          f"rolling whirl {s['rolling_whirl_hz']:+.3f} Hz [stored {s['rolling_whirl_hz_stored']:+.3f}]")
    print(f"  observation node, steady window: mean r/r_c = {s['steady_radial_mean_over_clearance']:.3f}, "
          f"max r/r_c = {s['steady_radial_max_over_clearance']:.3f}, in contact "
          f"{100 * s['steady_fraction_in_contact']:.0f} % of the time; any node touches: {s['contact_any_node']} "
          f"(max r/r_c over nodes {s['max_radial_over_clearance_any_node']:.3f})")

# %% [markdown]
# ## Is the steady window steady?
#
# The lateral modes of the string are very lightly damped, so the vibration excited at
# the start (the string starts straight while the unbalance and the bit torque act at
# once) may still be there at the end of the run. Two checks:
#
# 1. the same spectrum over consecutive windows of the steady window's length: if the
#    largest peak and its amplitude hardly change from window to window there is no
#    sign of a decay;
# 2. the decay time $\tau = 1/(\xi\omega)$ of the lateral mode nearest the largest peak,
#    from a modal analysis of the string at the case's $W_{ob}$ and the Rayleigh law of
#    the simulation (contact stiffness and friction are not in it, so this is an
#    estimate for the free string).

# %%
window_s = steady_fraction * duration
for case in CASES:
    run = runs[case]
    t = run["t"]
    rows = []
    for start in np.arange(0.0, duration - window_s + 1e-9, window_s):
        last = start + window_s >= duration - 1e-9  # the last window keeps the final sample
        sel = (t >= start - 1e-9) & ((t < start + window_s - 1e-9) | last)
        f, amp = whirl_spectrum(run["v"][sel], run["w"][sel], t[1] - t[0])
        i = int(np.argmax(amp))
        i_sync = bin_near(f, run["omega"] / (2 * np.pi))
        rows.append((float(start), float(f[i]), 1e3 * float(amp[i]), 1e3 * float(amp[i_sync])))
    summary[case]["windows"] = [{"start_s": a, "largest_hz": b, "largest_mm": c, "synchronous_mm": d}
                                for a, b, c, d in rows]
    print(case)
    for a, b, c, d in rows:
        print(f"  window {a:6.1f}-{a + window_s:6.1f} s: largest peak {b:+.3f} Hz, {c:6.2f} mm;"
              f" synchronous {d:6.2f} mm")

# %%
for case in CASES:
    s = summary[case]
    modes = ctx.modal(DrillString(ctx.params, ctx.profile["mesh.simulation"], s["wob_kN"] * 1e3))
    omega_lat = modes.families["y"].omega
    law = damping_model(ctx.params, DAMPING, float(omega_lat[0]))
    j = int(np.argmin(np.abs(omega_lat / (2 * np.pi) - abs(s["whirl_frequency_hz"]))))
    xi = float(law.ratio(omega_lat[j]))
    tau = 1.0 / (xi * omega_lat[j])
    s.update({"nearest_lateral_mode": j + 1, "nearest_lateral_hz": float(omega_lat[j] / (2 * np.pi)),
              "nearest_damping_ratio": xi, "nearest_decay_time_s": tau})
    print(f"{case}: lateral mode {j + 1} at {omega_lat[j] / (2 * np.pi):.3f} Hz is nearest the largest peak; "
          f"xi = {100 * xi:.3f} %, decay time tau = {tau:.0f} s; after {duration:g} s a free vibration keeps "
          f"{100 * np.exp(-duration / tau):.0f} % of its initial amplitude")

# %% [markdown]
# ## The figure

# %%
F_MAX = 5.0  # Hz, the range of panel (a)
titles = {"c100_80": "case 1", "c160_105": "case 2"}
fig, axes = plt.subplots(2, 2, figsize=(11.0, 7.5))
for col, case in enumerate(CASES):
    run, s = runs[case], summary[case]
    ax_f, ax_r = axes[0, col], axes[1, col]
    band = np.abs(run["f"]) <= F_MAX
    ax_f.plot(run["f"][band], 1e3 * run["amp"][band], color="C0", lw=1.0, label="$|Z(f)|$, steady window")
    ax_f.axvline(run["omega"] / (2 * np.pi), color="C2", ls="--", lw=1.0, label=r"synchronous $+\Omega/2\pi$")
    ax_f.axvline(s["rolling_whirl_hz"], color="C1", ls="-.", lw=1.0,
                 label=rf"rolling $-\Omega R_o/r_c$ = {s['rolling_whirl_hz']:+.2f} Hz")
    ax_f.plot(s["whirl_frequency_hz"], s["peak_amplitude_mm"], "v", color="k", ms=6,
              label=f"largest peak {s['whirl_frequency_hz']:+.2f} Hz")
    ax_f.set_xlim(-F_MAX, F_MAX)
    ax_f.set_ylim(0.0, 1.25 * s["peak_amplitude_mm"])
    ax_f.set_xlabel("whirl frequency (Hz)   [< 0: backward, > 0: forward]")
    ax_f.set_ylabel("amplitude (mm)")
    ax_f.set_title(f"{titles[case]}: {s['wob_kN']:g} kN, {s['rpm']:g} rpm — "
                   f"dissertation: {s['dissertation_whirl']} whirl", fontsize=10)
    ax_f.legend(loc="upper right", fontsize=8, frameon=True, framealpha=0.9, edgecolor="none")

    ax_r.axvspan((1.0 - steady_fraction) * duration, duration, color="0.9", zorder=0, label="steady window")
    ax_r.plot(run["t"], 1e3 * run["radial"], color="C0", lw=0.8, label="radial displacement $r$")
    ax_r.axhline(1e3 * clearance, color="k", ls=":", lw=1.2, label=f"clearance $r_c$ = {1e3 * clearance:.0f} mm")
    ax_r.set_xlim(0.0, duration)
    ax_r.set_ylim(0.0, 1.3 * max(1e3 * clearance, 1e3 * np.nanmax(run["radial"])))
    ax_r.set_xlabel("time $t$ (s)")
    ax_r.set_ylabel("radial displacement $r$ (mm)")
    ax_r.set_title(f"{titles[case]}: observation node", fontsize=10)
    ax_r.legend(loc="upper left", fontsize=8, ncols=3)
figures.label_panels([axes[0, 0], axes[1, 0]])
fig.tight_layout()

# %% [markdown]
# ## The registry's verdicts
#
# The claims of `config/claims.yaml` that name this figure, judged by the rules declared there
# before the run: the text, our value and the verdict, as the report shows them.

# %%
verdicts = ctx.claims(reduced=ctx.input("reduced", "reduced"))

# %%
k = history_analysis.stride(runs["c100_80"]["t"].size)
data = {"duration_s": duration, "steady_fraction": steady_fraction, "clearance_m": clearance,
        "outer_radius_m": outer_radius, "t_s": runs["c100_80"]["t"][::k], "summary": summary}
for case in CASES:
    run = runs[case]
    f, amp = history_analysis.spectrum_band(run["f"], run["amp"], F_MAX)
    data[f"spectrum_hz/{case}"] = f
    data[f"spectrum_mm/{case}"] = 1e3 * amp
    data[f"radial_mm/{case}"] = 1e3 * run["radial"][::k]
ctx.save(fig, data)

# %% [markdown]
# ## Comparison with the dissertation
#
# - *Case 2 (160 kN, 105 rpm).* The text finds backward whirl and permanent contact, the
#   node slightly penetrating the wall. The printed sign of the largest peak, the mean
#   $r/r_c$ and the fraction of the steady window in contact at the observation node
#   are the corresponding numbers of our run. The backward peak need not sit at the
#   rolling frequency of Eq. 5.4: that relation assumes rolling without slip at this
#   node, while the contact law has Coulomb friction ($\mu$ = 0.3) that lets the
#   string slide, and the wall may be touched elsewhere along the BHA.
# - *Case 1 (100 kN, 80 rpm).* The text finds forward whirl, the node far from the
#   wall. The criterion reads only the sign of the single largest bin, so the verdict
#   printed above can flip between runs when a pair of peaks at $\pm f$ has similar
#   heights. Look at the numbers behind it before comparing: the synchronous forward
#   peak at $+\Omega/2\pi$ (the forced response to the unbalance, the whirl the
#   dissertation means) against the largest peak, and the window-by-window table. If
#   the largest peak sits near a lateral natural frequency rather than at $+\Omega/2\pi$,
#   has a strong mirror peak, and keeps its amplitude from window to window while the
#   printed decay time of that mode is comparable to or longer than the whole run, then
#   the steady window still holds the lightly damped start-up vibration, and the sign of
#   its largest bin says more about the initial conditions than about a whirl regime.
#   In that situation a "backward" verdict for this case is not a contradiction of the
#   dissertation's physics but a limit of the criterion on an unsettled run; only a run
#   long compared with the printed decay time (or a start closer to the limit cycle)
#   would settle it. The dissertation's statement that the node stays far from the wall
#   can be checked directly in panel (b) and the printed mean $r/r_c$; note that another
#   node (the drill pipe or a BHA section) may touch the wall while the observation node
#   does not — see the "any node touches" flag.
