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
# # Where the torsional vibration comes from: the torque budget of two contact cases
#
# Two regimes of the dissertation tie the torsional vibration to the wall contact, and ours reproduce
# them in kind but not in size:
#
# - at 160 kN and 105 rpm (Secs. 5.3.1-5.3.2, Figs. 5.8-5.9) the text has backward whirl in permanent
#   contact and a torsional vibration *induced by the contact*, with the $S$ of the registry's claim
#   `c160_105` (the target printed below); our run has the whirl and the contact with a much smaller $S$;
# - at 220 kN and 60 rpm (Figs. 5.7, 5.13) the text has a severe stick-slip before the impact and a
#   dynamics that changes after it (and elsewhere: impacts "may cause severe torsional vibrations");
#   our contact ends the stick-slip.
#
# This notebook measures how much torque the contact actually puts on the string, and whether the
# string's torsional response to that torque explains the bit speed we get. The workflow step
# `torque_budget` runs each case (reduced model, Rayleigh damping, the paper profile's duration),
# keeps the state at every step of the last half of the run and evaluates there, with the model's
# own force functions:
#
# - the contact torque summed over the nodes, split into Coulomb friction $-\mu N R_0\,\mathrm{sign}(u)$,
#   the tanh regularisation of Eq. 3.60 (what $\tanh(V_r u)$ takes away from the sign) and the
#   eccentric part of the lever arm $b = R_0 - e$ of Eq. 3.61;
# - the bit-rock torque and the unbalance torque of the eccentric BHA (Eq. 3.44).
#
# The **linear check** is a second, independent computation: the torsional string (its kept modes,
# damping $b_1 + b_2\omega^2$, the top drive held at its speed) with the bit-rock law linearised about
# the mean bit speed, driven by the measured contact and unbalance torques in the frequency domain.
# Rule, fixed before the run: the check *agrees* where its bit-speed fluctuation in the driven band
# (above twice the first torsional frequency) is within 20 % of the simulated one. Since the linear
# response scales with the torque, the contact-torque fluctuation that the text's $S$ would need
# follows from the ratio of the two severities (a linear estimate: near $S \approx 1$ the bit
# sticks and the response is no longer linear).
#
# Input: `torque_budget.json` of the workflow step `torque_budget`.

# %%
import json

import numpy as np
import matplotlib.pyplot as plt

from drillstring import figures

figures.style()
ctx = figures.context("torque_budget")
data = json.loads(ctx.input("torque_budget", "torque_budget").read_text())
study = json.loads(ctx.input("sensitivity", "sensitivity").read_text())["table"]
cases = data["cases"]
TERMS = ("contact", "coulomb", "regularisation", "eccentric_arm", "unbalance", "bit")
BANDS = ("first_torsional_mode", "driven", "step_scale")
AGREE = 0.2  # the linear check's rule (relative, driven band), declared above

for case, c in cases.items():
    print(f"{case}: {c['wob_kN']:g} kN, {c['rpm']:g} rpm; window {c['window_s']:.1f} s ({c['steps']} steps); "
          f"touching in {100 * c['touching_share']:.0f} % of the steps")
    print("  bands (Hz): " + ", ".join(f"{b} {lo:.2f}-{hi:.2f}" for b, (lo, hi) in c["bands_hz"].items()))

# %% [markdown]
# ## The budget, term by term
#
# Mean torque and the RMS of its fluctuation, in all and per band (N m). The bit-rock torque is the
# torque on the bit (negative: it brakes the rotation).

# %%
for case, c in cases.items():
    print(f"\n{case}")
    print(f"  {'term':>15} {'mean':>10} {'rms':>10} " + " ".join(f"{b:>21}" for b in BANDS) + "   peak (Hz)")
    for k in TERMS:
        t = c["terms"][k]
        print(f"  {k:>15} {t['mean_Nm']:10.1f} {t['rms_fluctuation_Nm']:10.1f} "
              + " ".join(f"{t['band_rms_Nm'][b]:21.1f}" for b in BANDS) + f"   {t['peak_frequency_hz']:.2f}")

# %% [markdown]
# ## The linear check and what the text's severity would need

# %%
verdicts = {}
for case, c in cases.items():
    sim = c["bit_speed"]
    print(f"\n{case}: simulated bit speed: mean {sim['mean_rad_s']:.3f} rad/s, rms {sim['rms_fluctuation_rad_s']:.4f}, "
          f"S (last half) = {sim['S']:.3f}; dT_bit/dw at the mean = {c['bit_torque_slope_Nms']:.1f} N m s")
    print(f"  {'driven by':>22} " + " ".join(f"{b:>21}" for b in BANDS) + "      S")
    print(f"  {'simulation':>22} " + " ".join(f"{sim['band_rms_rad_s'][b]:21.4f}" for b in BANDS) + f"  {sim['S']:.3f}")
    for k, v in c["linear"].items():
        print(f"  {k:>22} " + " ".join(f"{v['band_rms_rad_s'][b]:21.4f}" for b in BANDS) + f"  {v['S']:.3f}"
              + "   (ratio to the simulation: " + ", ".join(f"{v['band_rms_over_simulated'][b]:.2f}" for b in BANDS) + ")")
    ratio = c["linear"]["contact_and_unbalance"]["band_rms_over_simulated"]["driven"]
    verdicts[case] = "agrees" if abs(ratio - 1.0) <= AGREE else "differs"
    need = c["needed"]
    print(f"  linear check (driven band, contact + unbalance): ratio {ratio:.2f} -> {verdicts[case]}")
    if need["scale_of_contact_torque"] is None:
        print(f"  no contact in the window: nothing to scale towards S = {need['target_S']:g}")
    else:
        print(f"  S = {need['target_S']:g} would need {need['scale_of_contact_torque']:.1f} times the contact torque's "
              f"fluctuation: rms {need['contact_rms_fluctuation_Nm'] / 1e3:.0f} kN m, "
              f"{need['contact_band_rms_Nm']['first_torsional_mode'] / 1e3:.1f} kN m near the first torsional mode "
              f"(today {c['terms']['contact']['band_rms_Nm']['first_torsional_mode'] / 1e3:.2f} kN m)")

# %% [markdown]
# ## Sensitivity to the values the text leaves open
#
# `config/sensitivity.yaml` fixes, before any run, a few candidates that change only what the text
# leaves open: the friction regularisation $V_r$ (softer, sharper, and the printed argument
# $D_o\dot\phi + 2r\dot\theta = 2u$ of Eq. 3.60, i.e. twice the default $V_r$ on $u$) and the lever
# arm of the contact torque. The wall stiffness and the bit's pinned lateral support are given by the
# text and are not varied. Each candidate runs the identification study's points (the claimed cases
# as their seeded ensembles and the coarse map) and is scored with the registry's claims; the table
# gives the range of $S$ over each ensemble, so a change inside the chaotic spread reads as no change.
# Rule, fixed before the run: a candidate *reproduces the text* when the claim `c160_105` (and, where
# the text has it, `c220_60`) agrees in kind and value and no fewer claims agree than with the default.

# %%
default_row = next(r for r in study if r["candidate"] == "default")
print(f"{'candidate':>28} {'agree':>5} {'kind':>5}   " + "   ".join(f"S {c} (ensemble)" for c in default_row["S_ensemble"])
      + "   contact near mode 1 (N m)")
reproduces = {}
for r in study:
    ranges = "   ".join(
        f"{v['ensemble_min']:.3f}-{v['ensemble_max']:.3f}" if v["members"] else "   n/a    " for v in r["S_ensemble"].values())
    low = "  ".join(f"{b['contact_band_rms_Nm']['first_torsional_mode']:7.0f}" for b in r["budgets"].values())
    print(f"{r['candidate']:>28} {r['agrees']:5d} {r['in_kind']:5d}   {ranges}   {low}")
    v = r["verdicts"]
    reproduces[r["candidate"]] = (v.get("c160_105") == "agrees" and v.get("c220_60", "agrees") == "agrees"
                                  and r["agrees"] >= default_row["agrees"])
print("\nverdicts per claim:")
for r in study:
    print(f"  {r['candidate']:>28}: " + ", ".join(f"{c} {v}" for c, v in r["verdicts"].items()))
print("\nreproduces the text:", {c: ("yes" if ok else "no") for c, ok in reproduces.items()})

# %% [markdown]
# ## Figure
#
# (a) Fluctuation of each torque per band; (b) the bit-speed fluctuation per band, simulated and
# predicted by the linear check from the contact torque, the unbalance torque and both.

# %%
fig, axes = plt.subplots(2, len(cases), figsize=(6.2 * len(cases), 7.0), squeeze=False)
x = np.arange(len(BANDS))
for j, (case, c) in enumerate(cases.items()):
    ax = axes[0, j]
    width = 0.8 / len(TERMS)
    for i, k in enumerate(TERMS):
        vals = [max(c["terms"][k]["band_rms_Nm"][b], 1e-3) for b in BANDS]
        ax.bar(x + (i - len(TERMS) / 2 + 0.5) * width, vals, width, label=k.replace("_", " "))
    ax.set_yscale("log")
    ax.set_xticks(x, [b.replace("_", " ") for b in BANDS])
    ax.set_ylabel("torque fluctuation, RMS (N m)")
    ax.set_title(f"(a) {c['wob_kN']:g} kN, {c['rpm']:g} rpm: torques")
    ax = axes[1, j]
    series = {"simulation": c["bit_speed"]["band_rms_rad_s"],
              **{f"linear: {k.replace('_', ' ')}": v["band_rms_rad_s"] for k, v in c["linear"].items()}}
    width = 0.8 / len(series)
    for i, (k, v) in enumerate(series.items()):
        ax.bar(x + (i - len(series) / 2 + 0.5) * width, [max(v[b], 1e-6) for b in BANDS], width, label=k)
    ax.set_yscale("log")
    ax.set_xticks(x, [b.replace("_", " ") for b in BANDS])
    ax.set_ylabel("bit-speed fluctuation, RMS (rad/s)")
    ax.set_title(f"(b) {c['wob_kN']:g} kN, {c['rpm']:g} rpm: bit speed (S = {c['bit_speed']['S']:.3f})")
axes[0, 0].legend(fontsize=7, ncol=2)
axes[1, 0].legend(fontsize=7)
fig.tight_layout()

ctx.save(fig, {
    "verdicts": verdicts,
    **{f"{case}_{k}_band_rms_Nm": [c["terms"][k]["band_rms_Nm"][b] for b in BANDS] for case, c in cases.items() for k in TERMS},
    **{f"{case}_{k}_mean_Nm": c["terms"][k]["mean_Nm"] for case, c in cases.items() for k in TERMS},
    **{f"{case}_bit_speed_band_rms": [c["bit_speed"]["band_rms_rad_s"][b] for b in BANDS] for case, c in cases.items()},
    **{f"{case}_linear_band_ratio": [c["linear"]["contact_and_unbalance"]["band_rms_over_simulated"][b] for b in BANDS]
       for case, c in cases.items()},
    **{f"{case}_S": c["bit_speed"]["S"] for case, c in cases.items()},
    **{f"{case}_needed_scale": c["needed"]["scale_of_contact_torque"] for case, c in cases.items()},
    "sensitivity_agrees": {r["candidate"]: r["agrees"] for r in study},
    "sensitivity_in_kind": {r["candidate"]: r["in_kind"] for r in study},
    "sensitivity_reproduces": reproduces,
})

# %% [markdown]
# ## Reading
#
# What the numbers of this run say, computed from them (the manuscript quotes the paper run's):

# %%
for case, c in cases.items():
    T = c["terms"]
    share_nyq = T["contact"]["band_rms_Nm"]["step_scale"] / max(T["contact"]["rms_fluctuation_Nm"], 1e-30)
    low = T["contact"]["band_rms_Nm"]["first_torsional_mode"]
    lin = c["linear"]
    print(f"{case}: the contact torque's fluctuation is {100 * share_nyq:.0f} % (by RMS) at the step's scale "
          f"({c['bands_hz']['step_scale'][0]:.0f}-{c['bands_hz']['step_scale'][1]:.0f} Hz), {low:.0f} N m near the first "
          f"torsional mode; its mean {T['contact']['mean_Nm']:.0f} N m is {abs(T['contact']['mean_Nm'] / T['bit']['mean_Nm']):.2f} "
          f"of the bit torque's. In the driven band the contact alone gives "
          f"{lin['contact']['band_rms_over_simulated']['driven']:.2f}, the unbalance alone "
          f"{lin['unbalance']['band_rms_over_simulated']['driven']:.2f} and both "
          f"{lin['contact_and_unbalance']['band_rms_over_simulated']['driven']:.2f} of the simulated fluctuation "
          f"({verdicts[case]}); near the first torsional mode both give "
          f"{lin['contact_and_unbalance']['band_rms_over_simulated']['first_torsional_mode']:.2f}.")

# %% [markdown]
# Where the driven band agrees, the string's torsional response to the measured torques is
# understood, and the gap to the text lies in the size of the excitation near the first torsional
# mode, not in the response to it. Near that mode the linearised bit-rock law (a negative dashpot on
# its falling branch) and the few periods in the window make the linear estimate rough; the ratio
# printed there is not part of the rule.
