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
# # Fig. 5.11 — the three damping models at $W_{ob}$ = 100 kN, 80 rpm
#
# Sec. 5.3.2 runs the same drilling condition with the three deterministic lateral
# damping laws of chapter 4 (Fig. 5.10): $C_{L_1}$ Rayleigh, $C_{L_2}$ adapted Rayleigh
# and $C_{L_3}$ polynomial. Torsional damping is the same in all three. This first
# condition, $\Omega$ = 80 rpm = 1.33 Hz, has no severe torsional vibration. The
# dissertation sees the bit speed settle quickly at the top speed, only minor
# differences between the laws in the radial displacement, and, for the polynomial
# law, an additional low-frequency component and the smallest amplitude.
#
# Panel (a) shows the radial displacement $r = \sqrt{v^2 + w^2}$ at the observation
# node (middle of the last BHA section), panel (b) the bit speed.
#
# Input: `time_histories_reduced.npz` (reduced model, 500 modes).
#
# Reading the runs, the indicators and the drawing are shared with the other two
# figures of Sec. 5.3.2 in `drillstring.plots.timehistory`.

# %%
from drillstring import figures
from drillstring.damping import MODELS
from drillstring.plots import timehistory

figures.style()
ctx = figures.context("fig_5_11_damping_models_100kN_80rpm")
CASE = "c100_80"
SHOW_S = None  # plot the whole run
reduced = timehistory.read_reduced(ctx)
runs = {law: reduced.run(CASE, law) for law in MODELS}
t, duration = runs["rayleigh"].t, runs["rayleigh"].duration
wob_kN, rpm, omega = runs["rayleigh"].wob_kN, runs["rayleigh"].rpm, runs["rayleigh"].omega  # omega in rad/s
steady_fraction = ctx.params.analysis["steady_state_fraction"]
steady = timehistory.steady_window(t, duration, steady_fraction)
print(timehistory.describe_reduced_run(ctx, runs["rayleigh"]))

# %%
point = timehistory.observation_point(ctx, wob_kN)
print(point)

# %% [markdown]
# ## How the three laws differ at this string's modes
#
# The laws are evaluated at the lateral natural frequencies of the string at this
# $W_{ob}$ below the 5 Hz threshold, each scaled with the string's first lateral
# frequency $\omega_1$ as in the simulation.

# %%
ratios = timehistory.lateral_damping_ratios(ctx, point.string)
print(timehistory.describe_damping_ratios(ratios, ctx.params.analysis["frequency_threshold"]))

# %% [markdown]
# ## Indicators and differences
#
# Per law: the workflow's regime indicators over the steady window (last 20 %), the
# radial displacement at the observation node in that window, and the largest
# difference to the Rayleigh run over the whole run.

# %%
summary = timehistory.damping_summary(runs, steady)
print(timehistory.describe_damping_summary(summary))

# %% [markdown]
# How fast does the bit settle? The time after which the bit speed stays within 5 % of
# $\Omega$ (none if it never does within the run).

# %%
for law, run in runs.items():
    summary[law]["bit_speed_settled_s"] = timehistory.bit_speed_settled_s(t, run.bit_speed, omega)
print(timehistory.describe_settling(summary))

# %% [markdown]
# ## The figure

# %%
shown = timehistory.shown_samples(t, duration, SHOW_S)
fig = timehistory.damping_figure(
    t, runs, shown=shown, clearance=point.clearance, omega=omega,
    steady_span=((1.0 - steady_fraction) * duration, duration),
    title=f"Damping models, $W_{{ob}}$ = {wob_kN:g} kN, {rpm:g} rpm (reduced model, {reduced.meta['n_modes']} modes)")

# %%
ctx.save(fig, {
    "case": CASE, "wob_kN": wob_kN, "rpm": rpm, "duration_s": duration, "clearance_m": point.clearance,
    **timehistory.curve_data(t[shown], {law: timehistory.Signals(run.radial[shown], run.bit_speed[shown])
                                        for law, run in runs.items()}),
    **{f"damping_ratio_range/{m}": [float(ratios[m].min()), float(ratios[m].max())] for m in MODELS},
    "summary": summary,
})

# %% [markdown]
# ## Comparison with the dissertation
#
# - *Bit speed.* The text sees the bit settle quickly at the top speed, without severe
#   vibration. The printed $S$ and settling times are ours; the torsional damping is the
#   same for the three laws, so any difference in panel (b) comes through the lateral
#   motion (contact torque, unbalance coupling).
# - *Radial displacement.* The text finds the overall behaviour kept and only minor
#   differences. Compare the printed steady-window means and the largest differences to
#   the Rayleigh run with the clearance.
# - *The polynomial law.* The text attributes a secondary low-frequency component and the
#   smallest amplitude to model 3, and elsewhere explains model 3 by its over-damping of
#   the high frequencies. That law is not what this repository's polynomial fit gives:
#   with non-negative coefficients (Fig. 4.1 and Fig. 5.10 notebooks) it stays close to,
#   and slightly below, the Rayleigh law at every mode below the threshold — see the
#   printed ratios relative to Rayleigh. Our model 3 should therefore behave almost like
#   model 1, and whether it has the smallest amplitude is printed above rather than
#   expected.
# - *Whirl.* The printed whirl frequencies use the same criterion as Fig. 5.9; see that
#   notebook for why the sign of the largest peak of this case may not be meaningful
#   while the start-up lateral vibration has not died out.
