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
#
# Reading the runs, the indicators and the drawing are shared with the other two
# figures of Sec. 5.3.2 in `drillstring.plots.timehistory`.

# %%
from drillstring import figures
from drillstring.damping import MODELS
from drillstring.plots import timehistory

figures.style()
ctx = figures.context("fig_5_12_damping_models_220kN_40rpm")
CASE = "c220_40"
SHOW_S = 25.0  # s: like the dissertation, show only the end of the run (all of it when shorter)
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
