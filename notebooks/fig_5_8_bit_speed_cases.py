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
# # Fig. 5.8 — bit speed in three drilling conditions
#
# Sec. 5.3.1 introduces the torsional severity index of Eq. 5.2,
# $S = (\dot\phi^{st}_{max} - \dot\phi^{st}_{min}) / (2\Omega)$, taken over the steady
# window (the last 20 % of a run); a run is *severe* when $S > 0.8$. Fig. 5.8 shows the
# bit speed of three conditions that span the possibilities:
#
# | case | $W_{ob}$ | top speed | dissertation (claim of `config/claims.yaml`) |
# |---|---|---|---|
# | 1 | 100 kN | 80 rpm (1.33 Hz) | `c100_80`: $S \approx 0$, forward whirl (the caption prints $S > 0.008$) |
# | 2 | 220 kN | 40 rpm (0.67 Hz) | `c220_40`: severe stick-slip from the bit–rock torque |
# | 3 | 160 kN | 105 rpm (1.75 Hz) | `c160_105`: moderate, caused by permanent wall contact |
#
# The printed indices are the registry's; the verdicts below come from its declared rules.
# All three are runs of the reduced model (500 modes, Rayleigh damping), the model the
# dissertation uses from Sec. 5.3 on. Each case also runs as a seeded ensemble: the same
# condition started from lateral displacements of about a nanometre in random directions,
# whose range shows how far round-off moves a chaotic indicator.
#
# Input: `time_histories_reduced.npz` of the workflow step `time_histories_reduced`.

# %%
import numpy as np
import matplotlib.pyplot as plt

from drillstring import claims, figures, history_analysis
from drillstring.regimes import severity_index

figures.style()
ctx = figures.context("fig_5_8_bit_speed_cases")
reduced = history_analysis.read_reduced(ctx, ctx.input("reduced", "reduced"))
meta = reduced.meta
# case -> the dissertation's severity index (the registry's value of the case's claim)
CASES = {case: claims.text_value(case) for case in ("c100_80", "c220_40", "c160_105")}
DAMPING = "rayleigh"
duration = meta["duration"]
steady_fraction = ctx.params.analysis["steady_state_fraction"]
threshold = ctx.params.analysis["severity_threshold"]
print(f"profile {ctx.profile_name}: reduced model, {meta['n_modes']} modes, dt = {meta['dt']:g} s, "
      f"{duration:g} s simulated (the text gives no duration; the paper profile runs 100 s), steady window = last {100 * steady_fraction:g} %")

runs = {case: reduced.run(case, DAMPING) for case in CASES}

# %% [markdown]
# ## Severity indices
#
# The workflow computes $S$ from the bit speed at every time step of the steady window;
# here the stored value is checked against the recorded signal. The index is only
# meaningful if the window holds whole torsional cycles, so the period of the torsional
# oscillation (mean spacing of the instants at which the bit speed, smoothed over 0.5 s,
# rises through $\Omega$) is printed too, with $S$ over the last half of the run for comparison.

# %%
def period_s(t, speed, omega, smoothing_s=0.5):
    # a short moving average keeps the contact ripple from adding spurious crossings
    n = max(1, int(round(smoothing_s / (t[1] - t[0]))))
    smooth = np.convolve(speed, np.ones(n) / n, mode="valid")
    t_smooth = t[n // 2: n // 2 + smooth.size]
    rising = np.flatnonzero((smooth[:-1] < omega) & (smooth[1:] >= omega))
    return float(np.mean(np.diff(t_smooth[rising]))) if rising.size >= 2 else float("nan")


summary = {}
for case, dissertation_S in CASES.items():
    run = runs[case]
    t, speed, omega = run.t, run.bit_speed, run.omega
    steady = history_analysis.steady_window(t, duration, steady_fraction)
    late = t >= 0.5 * duration - 1e-9
    S_record = float(severity_index(speed[steady].max(), speed[steady].min(), omega))
    S_half = float(severity_index(speed[late].max(), speed[late].min(), omega))
    info = run.regime
    summary[case] = {
        "wob_kN": info["wob_kN"], "rpm": info["rpm"],
        "severity_index": info["severity_index"], "severe": info["severe"],
        "severity_index_last_half": S_half,
        "dissertation_severity_index": dissertation_S,
        "torsional_period_s": period_s(t, speed, omega),
        "steady_bit_speed_min_rad_s": float(speed[steady].min()),
        "steady_bit_speed_max_rad_s": float(speed[steady].max()),
        "contact": info["contact"],
    }
    s = summary[case]
    print(f"{case:9s} W_ob = {info['wob_kN']:5g} kN, {info['rpm']:5g} rpm: S = {info['severity_index']:.3f} "
          f"(record: {S_record:.3f}; last half: {S_half:.3f}) -> {'severe' if info['severe'] else 'not severe'}; "
          f"dissertation S = {dissertation_S:g}")
    print(f"{'':9s} steady bit speed {s['steady_bit_speed_min_rad_s']:.2f}..{s['steady_bit_speed_max_rad_s']:.2f} "
          f"rad/s (Omega = {omega:.2f}), torsional period ~ {s['torsional_period_s']:.2f} s, "
          f"contact in the steady window: {info['contact']}")

# %% [markdown]
# ## The claims, judged on the ensembles
#
# Each claim of the registry for this figure, as the report shows it: the text's statement,
# our value (for a case: the median and range of its ensemble) and the verdict of the rule
# written in `config/claims.yaml` before the run.

# %%
verdicts = ctx.claims(reduced=ctx.input("reduced"))

# %%
titles = {"c100_80": "case 1", "c220_40": "case 2", "c160_105": "case 3"}
fig, axes = plt.subplots(3, 1, figsize=(10.0, 8.0), sharex=True)
for ax, (case, dissertation_S) in zip(axes, CASES.items()):
    run, s = runs[case], summary[case]
    ax.axvspan((1.0 - steady_fraction) * duration, duration, color="0.9", zorder=0, label="steady window")
    ax.plot(run.t, run.bit_speed, color="C0", lw=1.0, label="bit speed")
    ax.axhline(run.omega, color="k", ls=":", lw=1.0, label=rf"top speed $\Omega$ = {run.omega:.2f} rad/s")
    ax.set_ylabel(r"$\dot\phi_{bit}$ (rad/s)")
    ax.set_ylim(min(0.0, np.nanmin(run.bit_speed)), 1.12 * np.nanmax(run.bit_speed))
    dissertation = r"$\approx$ 0" if dissertation_S == 0.0 else f"= {dissertation_S:.3f}"
    ax.set_title(f"{titles[case]}: $W_{{ob}}$ = {s['wob_kN']:g} kN, {s['rpm']:g} rpm — "
                 f"ours S = {s['severity_index']:.3f}, dissertation S {dissertation}", fontsize=10)
    ax.legend(loc="upper right", fontsize=8, ncols=3)
axes[-1].set_xlabel("time $t$ (s)")
axes[-1].set_xlim(0.0, duration)
figures.label_panels(axes)
fig.tight_layout()

# %%
k = history_analysis.stride(runs["c100_80"].t.size)
ctx.save(fig, {
    "duration_s": duration,
    "steady_fraction": steady_fraction,
    "severity_threshold": threshold,
    "t_s": runs["c100_80"].t[::k],
    **{f"bit_speed_rad_s/{case}": runs[case].bit_speed[::k] for case in CASES},
    **{f"omega_rad_s/{case}": runs[case].omega for case in CASES},
    "summary": summary,
})

# %% [markdown]
# ## Comparison with the dissertation
#
# - *Which runs are severe.* The dissertation finds case 2 severe and cases 1 and 3 not;
#   the printed classification of each run is ours. With the threshold $S > 0.8$ the
#   verdict depends on the window: the steady window of a run must hold at least one
#   full torsional cycle. When the printed torsional period is longer than the window
#   (e.g. a short run of the `quick` profile), the window catches only part of a
#   stick-slip cycle and $S$ underestimates the oscillation; the index over the last
#   half of the run shows how much.
# - *Values.* The text's indices of cases 2 and 3 are printed above with our ensembles. A stick
#   phase — the bit speed resting near zero, as in case 2 — pins the minimum at zero, so
#   $S$ of a stick-slip cycle is set by the peak speed: $S \approx \dot\phi_{max} / (2\Omega)$.
#   Case 3 owes its torsional oscillation to wall contact (the printed contact flag),
#   and its value depends on the whole lateral history, so a quantitative match is not
#   expected there.
# - *Case 1.* The caption prints $S > 0.008$ where the text says "close to zero"; we
#   read it as a small value. Our case 1 shows a slowly decaying torsional oscillation
#   from the start: compare the steady-window index with the last-half index above.
