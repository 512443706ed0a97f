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
# # The three damping models (family notebook of Figs. 5.11–5.13)
#
# One notebook for the three figures of Sec. 5.3.2, one per drilling case. The member of the
# family is the case (`case`: `c100_80` for Fig. 5.11, `c220_40` for Fig. 5.12, `c220_60` for
# Fig. 5.13), the part of the run drawn (`show_s`: the last 25 s for Fig. 5.12, the whole run
# otherwise) and, for Fig. 5.13 only (`impact_and_spectrum`), the sections on the first wall
# contact and on the whirl spectra, which also draw panel (c). The workflow passes the member,
# the file to read and the member's prose (`notebooks/index.yaml`) in the job
# (`DRILLSTRING_JOB`); opened without a job, the notebook draws its default member,
# **Fig. 5.11 (100 kN, 80 rpm)**, from the default result paths (set
# `DRILLSTRING_FIGURE=fig_5_13_damping_models_220kN_60rpm` for another member).
#
# Sec. 5.3.2 runs the same drilling condition with the three deterministic lateral
# damping laws of chapter 4 (Fig. 5.10): $C_{L_1}$ Rayleigh, $C_{L_2}$ adapted Rayleigh
# and $C_{L_3}$ polynomial. Torsional damping is the same in all three.
#
# Panel (a) shows the radial displacement $r = \sqrt{v^2 + w^2}$ at the observation
# node (middle of the last BHA section), panel (b) the bit speed; for Fig. 5.13, panel (c)
# the whirl spectrum.
#
# Input: `reduced`, `time_histories_reduced.npz` (reduced model, 500 modes).
#
# Reading the runs and the indicators are functions of `drillstring.history_analysis`, the
# drawing is `drillstring.plots.timehistory`;
# what the dissertation says about each case is the member's text in `notebooks/index.yaml`.

# %%
import numpy as np
from IPython.display import Markdown, display

from drillstring import figures, history_analysis, regimes
from drillstring.damping import MODELS, damping_model
from drillstring.plots import timehistory
from drillstring.regimes import whirl_spectrum

figures.style()
ctx = figures.context(family="damping_models", default="fig_5_11_damping_models_100kN_80rpm")
CASE = ctx.member["case"]
SHOW_S = ctx.member.get("show_s")  # s: show only the end of the run (all of it when shorter); None: the whole run
IMPACT_AND_SPECTRUM = bool(ctx.member.get("impact_and_spectrum"))  # Fig. 5.13: wall contact, spectra, panel (c)
print(ctx.describe())
display(ctx.markdown("title", heading=2), ctx.markdown("intro"))

# %%
reduced = history_analysis.read_reduced(ctx, ctx.input("reduced", "reduced"))
runs = {law: reduced.run(CASE, law) for law in MODELS}
t, duration = runs["rayleigh"].t, runs["rayleigh"].duration
wob_kN, rpm, omega = runs["rayleigh"].wob_kN, runs["rayleigh"].rpm, runs["rayleigh"].omega  # omega in rad/s
steady_fraction = ctx.params.analysis["steady_state_fraction"]
steady = history_analysis.steady_window(t, duration, steady_fraction)
print(f"profile {ctx.profile_name}: W_ob = {wob_kN:g} kN, {rpm:g} rpm (Omega = {omega:.3f} rad/s), "
      f"{runs['rayleigh'].meta['n_modes']} modes, {duration:g} s simulated "
      f"(the dissertation: {history_analysis.DISSERTATION_DURATION_S:g} s)")

# %%
point = history_analysis.observation_point(ctx, wob_kN)
print(point)

# %% [markdown]
# ## How the three laws differ at this string's modes
#
# The laws are evaluated at the lateral natural frequencies of the string at this
# $W_{ob}$ below the 5 Hz threshold, each scaled with the string's first lateral
# frequency $\omega_1$ as in the simulation.

# %%
threshold_hz = ctx.params.analysis["frequency_threshold"]
ratios = history_analysis.lateral_damping_ratios(ctx.params, ctx.modal(point.string).families["y"].omega, threshold_hz)
for law, xi in ratios.items():
    rel = xi / ratios["rayleigh"]
    print(f"{law:10s} xi = {100 * xi.min():.3f}..{100 * xi.max():.3f} % over {xi.size} modes "
          f"below {threshold_hz:g} Hz; relative to Rayleigh {rel.min():.3f}..{rel.max():.3f}")

# %% [markdown]
# The laws at the frequencies that drive this case, a linear check of how far they can differ
# here: the top speed (the unbalance drives a synchronous whirl), the rolling backward whirl of
# Eq. 5.4 at the observation node, and 2, 4.5 and 7.5 Hz (the whirl-spectrum extents the text
# gives for Fig. 5.13). Model 3 over-damps only above about 2 Hz; below, the three laws are alike.

# %%
omega_1 = float(ctx.modal(point.string).families["y"].omega[0])
drive_hz = {"top speed": omega / (2 * np.pi), "rolling backward whirl": abs(point.rolling_whirl_hz(omega)),
            "2 Hz": 2.0, "4.5 Hz": 4.5, "7.5 Hz": 7.5}
xi_at_drive = {law: {k: float(damping_model(ctx.params, law, omega_1).ratio(2 * np.pi * f)) for k, f in drive_hz.items()}
               for law in MODELS}
for law, row in xi_at_drive.items():
    print(f"{law:10s} " + ", ".join(f"xi({k}, {drive_hz[k]:.2f} Hz) = {100 * v:.3g} %" for k, v in row.items()))

# %% [markdown]
# ## Indicators and differences
#
# Per law: the workflow's regime indicators over the steady window (last 20 %), the
# radial displacement at the observation node in that window, and the largest
# difference to the Rayleigh run over the whole run.

# %%
summary = history_analysis.damping_summary(runs, steady)
for law, s in summary.items():
    print(f"{law:10s} S = {s['severity_index']:.3f} ({'severe' if s['severe'] else 'not severe'}), "
          f"whirl {s['whirl_frequency_hz']:+.3f} Hz, contact (any node) {s['contact_any_node']}, "
          f"max r/r_c (any node) {s['max_radial_over_clearance_any_node']:.3f}")
    print(f"{'':10s} observation node, steady window: r mean {s['steady_radial_mean_mm']:.1f} mm, "
          f"max {s['steady_radial_max_mm']:.1f} mm, std {s['steady_radial_std_mm']:.1f} mm; "
          f"mean bit speed {s['steady_bit_speed_mean_rad_s']:.3f} rad/s")
    if law != "rayleigh":
        print(f"{'':10s} largest difference to Rayleigh: r {s['max_radial_difference_to_rayleigh_mm']:.1f} "
              f"mm, bit speed {s['max_bit_speed_difference_to_rayleigh_rad_s']:.3f} rad/s")
print("smallest mean radial displacement in the steady window:",
      min(summary, key=lambda law: summary[law]["steady_radial_mean_mm"]))

# %% [markdown]
# How fast does the bit settle? The time after which the bit speed stays within 5 % of
# $\Omega$ (none if it never does within the run).

# %%
for law, run in runs.items():
    summary[law]["bit_speed_settled_s"] = history_analysis.bit_speed_settled_s(t, run.bit_speed, omega)
for law, s in summary.items():
    settled = s["bit_speed_settled_s"]
    print(f"{law:10s} bit speed within 5 % of Omega from t = "
          f"{'never (within the run)' if settled is None else f'{settled:.2f} s'}")

# %% [markdown]
# ## Wall contact and whirl spectra (Fig. 5.13 only)
#
# The next two sections run only for a member with `impact_and_spectrum` (Fig. 5.13, where
# the dissertation reports an impact followed by backward whirl); for the other members they
# print nothing and the figure has two panels.

# %%
if IMPACT_AND_SPECTRUM:
    display(Markdown(r"""## When does the string reach the wall?

First instant at which the observation node, or any node, has $r > r_c$, and the
severity index of the bit speed before that instant (from 1 s on, to skip the first
second of the start-up from rest, while the string winds up and the bit begins to turn)."""))
    clearance = point.clearance  # m
    for law, run in runs.items():
        at_obs = np.flatnonzero(run.radial > clearance)
        first_obs = float(t[at_obs[0]]) if at_obs.size else None
        first_any = history_analysis.first_contact_s(t, run.radial_ratio_max)
        before = (t >= 1.0) & (t < (first_any if first_any is not None else duration))
        speed = run.bit_speed[before]
        # undefined when the wall is reached within the first second, before any stick-slip cycle
        S_before = float((speed.max() - speed.min()) / (2 * omega)) if speed.size > 1 else float("nan")
        r_steady = run.radial[steady]
        summary[law].update({"first_contact_observation_node_s": first_obs, "first_contact_any_node_s": first_any,
                             "severity_before_contact": S_before,
                             "steady_radial_mean_over_clearance": float(np.nanmean(r_steady)) / clearance,
                             "steady_fraction_in_contact": float(np.mean(r_steady > clearance))})
        print(f"{law:10s} first contact: any node "
              f"{'never' if first_any is None else f't = {first_any:.2f} s'}, observation node "
              f"{'never' if first_obs is None else f't = {first_obs:.2f} s'}; S before contact = "
              f"{'undefined (contact within the first second)' if np.isnan(S_before) else f'{S_before:.3f}'}; "
              f"steady window: mean r/r_c = {summary[law]['steady_radial_mean_over_clearance']:.3f}, "
              f"in contact {100 * summary[law]['steady_fraction_in_contact']:.0f} % of the time")

# %%
rolling_hz = spectra = None
if IMPACT_AND_SPECTRUM:
    display(Markdown(r"""## Whirl spectra and their extent

The text's $\dot\theta$ ranges carry no unit. We read them as Hz, the unit of its
whirl-frequency maps: in rad/s, model 3's range $|\dot\theta| < 2$ rad/s = 0.32 Hz could
not even contain the backward whirl the text reports, which lies near the rolling
frequency of Eq. 5.4 (printed below, about $-1.4$ Hz here). As "extent" we take the
largest $|f|$ at which the amplitude still reaches 1 % (and, for comparison, 10 %) of
the law's own largest peak, and, so that a law with a lower peak is not credited with
a wider spectrum, the largest $|f|$ above one common level (1 % of the highest of the
three peaks). The spectrum has no window, so leakage sets a floor not far below 1 %
of the peak; a lower threshold would measure that floor rather than the dynamics."""))
    rolling_hz = point.rolling_whirl_hz(omega)
    DISSERTATION_EXTENT_HZ = ctx.member["dissertation_extent_hz"]  # the text's |theta_dot| bounds, read as Hz
    spectra = {}
    for law, run in runs.items():
        f, amp = whirl_spectrum(run.v[steady], run.w[steady], t[1] - t[0])
        spectra[law] = (f, amp)
        peak = amp.max()
        extent = {frac: float(np.abs(f[amp >= frac * peak]).max()) for frac in (0.10, 0.01)}
        summary[law].update({"spectrum_peak_hz": float(f[np.argmax(amp)]), "spectrum_peak_mm": 1e3 * float(peak),
                             "extent_10pct_hz": extent[0.10], "extent_1pct_hz": extent[0.01],
                             "dissertation_extent_hz": DISSERTATION_EXTENT_HZ[law]})
        print(f"{law:10s} largest peak {f[np.argmax(amp)]:+.3f} Hz ({1e3 * peak:.1f} mm); extent |f| at 10 %: "
              f"{extent[0.10]:.2f} Hz, at 1 %: {extent[0.01]:.2f} Hz; dissertation |theta_dot| < "
              f"{DISSERTATION_EXTENT_HZ[law]:g} (Hz)")
    print(f"rolling backward whirl -Omega R_o / r_c = {rolling_hz:+.3f} Hz; resolution {f[1] - f[0]:.3f} Hz")
    # the same absolute level for the three laws (1 % of the highest of their peaks), so a
    # law with a lower peak is not credited with a wider spectrum
    common_level = 1e-2 * max(amp.max() for f, amp in spectra.values())
    for law, (f, amp) in spectra.items():
        summary[law]["extent_common_level_hz"] = float(np.abs(f[amp >= common_level]).max())
        print(f"{law:10s} extent at the common level {1e3 * common_level:.2f} mm: "
              f"{summary[law]['extent_common_level_hz']:.2f} Hz")
    for measure in ("extent_1pct_hz", "extent_common_level_hz"):
        order = sorted(MODELS, key=lambda law: summary[law][measure])
        print(f"ordering by {measure} (narrowest first):", ", ".join(order),
              "| dissertation: polynomial, rayleigh, adapted")

# %%
if IMPACT_AND_SPECTRUM:
    display(Markdown(r"""## What sets the extent

The registry reads the extent on a Hann-windowed spectrum of the steady window, at 1 % of the
peak (`drillstring.regimes.whirl_extent_windowed`). Below, for each law, the outermost line that
clears that level, and whether it is a torsional side line of the dominant whirl: the bit speed
oscillates at $f_t$, the contact couples that oscillation into the whirl, and a whirl line at
$f_w$ modulated at $f_t$ carries side lines at $f_w \mp f_t$
(`drillstring.history_analysis.whirl_extent_line`). Then the extent of each law at levels from
0.2 % to 20 % of its peak, and whether any level orders the laws as the text does
(model 3 < model 1 < model 2). Root cause `torsional_sideband_sets_extent` of the registry."""))
    start = float(t[steady][0])
    for law, run in runs.items():
        line = history_analysis.whirl_extent_line(t, run.v, run.w, run.bit_speed, start)
        if line is None:
            print(f"{law:10s} no line clears the floor")
            continue
        print(f"{law:10s} outermost line {line['extent_line_hz']:+.2f} Hz at {100 * line['extent_line_level']:.2f} % "
              f"of the peak; whirl {line['whirl_hz']:+.2f} Hz, bit-speed line {line['torsional_hz']:.2f} Hz, "
              f"nearer side line {line['sideband_hz']:+.2f} Hz: "
              f"{'a torsional side line' if line['torsional_sideband'] else 'not a side line'}")
    for level in (0.002, 0.005, 0.01, 0.02, 0.05, 0.1, 0.2):
        extent = {law: float(regimes.whirl_extent_windowed(run.v[steady], run.w[steady], t[1] - t[0], level=level)[0])
                  for law, run in runs.items()}
        text_order = extent["polynomial"] < extent["rayleigh"] < extent["adapted"]
        print(f"level {100 * level:4.1f} %: " + ", ".join(f"{law} {e:.2f} Hz" for law, e in extent.items())
              + f"; the text's order: {'yes' if text_order else 'no'}")

# %% [markdown]
# ## The figure

# %%
F_MAX = 15.0  # Hz, the range of panel (c)
shown = history_analysis.shown_samples(t, duration, SHOW_S)
panel_c = dict(spectra=spectra, summary=summary, rolling_hz=rolling_hz, f_max=F_MAX) if IMPACT_AND_SPECTRUM else {}
fig = timehistory.damping_figure(
    t, runs, shown=shown, clearance=point.clearance, omega=omega,
    steady_span=((1.0 - steady_fraction) * duration, duration),
    title=f"Damping models, $W_{{ob}}$ = {wob_kN:g} kN, {rpm:g} rpm (reduced model, {reduced.meta['n_modes']} modes)",
    **panel_c)

# %% [markdown]
# ## The registry's verdicts
#
# The claims of `config/claims.yaml` that name this figure, judged by the rules declared there
# before the run: the text, our value and the verdict, as the report shows them.

# %%
verdicts = ctx.claims(reduced=ctx.input("reduced", "reduced"))

# %%
spectrum_data = {
    **{f"spectrum_hz/{m}": history_analysis.spectrum_band(*spectra[m], F_MAX)[0] for m in MODELS},
    **{f"spectrum_mm/{m}": 1e3 * history_analysis.spectrum_band(*spectra[m], F_MAX)[1] for m in MODELS},
    "rolling_whirl_hz": rolling_hz,
} if IMPACT_AND_SPECTRUM else {}
ctx.save(fig, {
    "case": CASE, "wob_kN": wob_kN, "rpm": rpm, "duration_s": duration, "clearance_m": point.clearance,
    **history_analysis.curve_data(t[shown], {law: history_analysis.Signals(run.radial[shown], run.bit_speed[shown])
                                        for law, run in runs.items()}),
    **{f"damping_ratio_range/{m}": [float(ratios[m].min()), float(ratios[m].max())] for m in MODELS},
    **spectrum_data,
    "summary": summary,
    "damping_ratio_at_drive": xi_at_drive,
})

# %% [markdown]
# ## Comparison with the dissertation

# %%
display(ctx.markdown("claims"))
