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
# # Fig. 5.10 — lateral damping ratios of the three models inside the 5 Hz threshold
#
# The laws of Fig. 4.1 live in dimensionless frequency. To damp the drill string they
# are scaled with its own first lateral natural frequency $\omega_1$ (Eqs. 4.5, 4.9,
# 4.13), and each lateral mode $i$ then receives the ratio $\xi(\omega_i)$; the damping
# matrix is built from these ratios spectrally (docs/model_notes.md row 5). Fig. 5.10 of the
# dissertation shows the ratios the three models give to the modes below the frequency
# threshold of 5 Hz.
#
# Input: `linear_model.json` of the workflow (simulation mesh, $W_{ob}$ = 220 kN), which
# holds the lateral frequencies below the threshold and each model's ratio at them. The
# continuous curves are recomputed with the library from the same $\omega_1$.

# %%
import json

import numpy as np
import matplotlib.pyplot as plt

from drillstring import figures
from drillstring.damping import MODELS, damping_model, law, reference_points

figures.style()
ctx = figures.context("fig_5_10_damping_ratios")
linear_model = json.loads(ctx.input("linear_model", "linear_model").read_text())
threshold_hz = ctx.params.analysis["frequency_threshold"]
omega_1 = linear_model["omega_1_rad_s"]
mode_hz = np.array(linear_model["lateral_hz_inside_threshold"])
ratio_at_modes = {m: np.array(linear_model["damping"][m]["ratio_at_modes"]) for m in MODELS}
print(f"mesh {linear_model['mesh']} ({linear_model['dof']} DOF), W_ob = {linear_model['wob_N'] / 1e3:g} kN")
print(f"first lateral frequency: omega_1 = {omega_1:.4f} rad/s = {omega_1 / (2 * np.pi):.4f} Hz")
print(f"{mode_hz.size} lateral modes (one direction) at or below {threshold_hz:g} Hz")

# %% [markdown]
# ## The same ratios from the library
#
# Rebuild each model with `damping_model` and the stored $\omega_1$, and check that it
# reproduces the stored ratios.

# %%
models = {m: damping_model(ctx.params, m, omega_1) for m in MODELS}
for m in MODELS:
    recomputed = models[m].ratio(2 * np.pi * mode_hz)
    coefficients = ", ".join(f"{k} = {v:.3e}" for k, v in models[m].dimensional_coefficients.items())
    print(f"{m:10s} max |recomputed - stored| = {np.max(np.abs(recomputed - ratio_at_modes[m])):.1e}; "
          f"dimensional coefficients {coefficients}")

# %% [markdown]
# Table 4.1 only reaches $\omega^* \approx 36$. Scaled with this string's $\omega_1$ that
# is a small part of the band below the threshold; above it the laws are extrapolated.

# %%
wstar, _ = reference_points(ctx.params)
data_limit_hz = wstar[-1] * omega_1 / (2 * np.pi)
threshold_wstar = 2 * np.pi * threshold_hz / omega_1
print(f"Table 4.1 covers frequencies up to {data_limit_hz:.2f} Hz; the threshold is w* = {threshold_wstar:.0f}")
print(f"{np.sum(mode_hz > data_limit_hz)} of the {mode_hz.size} modes lie beyond the data")

# %%
curve_hz = np.linspace(0.5 * mode_hz[0], threshold_hz, 600)
curves = {m: models[m].ratio(2 * np.pi * curve_hz) for m in MODELS}
fig, ax = plt.subplots(figsize=figures.SINGLE)
ax.axvspan(0.0, data_limit_hz, color="0.92", zorder=0, label="range of Table 4.1")
for i, m in enumerate(MODELS):
    ax.plot(curve_hz, 100 * curves[m], ls=law(m).line, color=f"C{i}", lw=1.0)
    ax.plot(mode_hz, 100 * ratio_at_modes[m], law(m).marker, color=f"C{i}", ms=3, mfc="none", label=law(m).label)
ax.axvline(threshold_hz, color="k", ls="--", lw=0.9, label=f"threshold {threshold_hz:g} Hz")
ax.set_xlim(0.0, threshold_hz * 1.03)
ax.set_yscale("log")  # law 3 spans three decades over the band
ax.set_xlabel("lateral natural frequency (Hz)")
ax.set_ylabel(r"damping ratio $\xi$ (%)")
ax.set_title(f"Lateral damping ratios, mesh {linear_model['mesh']}, $W_{{ob}}$ = {linear_model['wob_N'] / 1e3:g} kN")
ax.legend(loc="lower right", bbox_to_anchor=(0.94, 0.0))
fig.tight_layout()

# %% [markdown]
# ## Numbers at the ends of the band

# %%
for m in MODELS:
    r = 100 * ratio_at_modes[m]
    print(f"{m:10s} xi at mode 1 = {r[0]:.3f} %, minimum {r.min():.3f} % at {mode_hz[np.argmin(r)]:.2f} Hz, "
          f"at the last mode ({mode_hz[-1]:.2f} Hz) = {r[-1]:.3f} %")
polynomial_to_rayleigh = ratio_at_modes["polynomial"] / ratio_at_modes["rayleigh"]
print(f"polynomial / Rayleigh over the band: {polynomial_to_rayleigh.min():.3f} .. {polynomial_to_rayleigh.max():.3f}")

# %% [markdown]
# For the discussion below: the ratio of each law at the last mode below the threshold and the
# number of modes below the threshold that law 3 over-damps ($\xi > 1$).

# %%
last_wstar = 2 * np.pi * mode_hz[-1] / omega_1
print(f"at the last mode below the threshold (w* = {last_wstar:.0f}): "
      + ", ".join(f"{m} {100 * models[m].fit.ratio(last_wstar):.3g} %" for m in MODELS))
xi_poly = ratio_at_modes["polynomial"]
print(f"law 3 over-damps (xi > 1) {int(np.sum(xi_poly > 1))} of the {mode_hz.size} lateral modes below the threshold"
      + (f", from {mode_hz[xi_poly > 1].min():.2f} Hz up" if np.any(xi_poly > 1) else ""))

# %%
ctx.save(fig, {
    "omega_1_rad_s": omega_1,
    "mode_hz": mode_hz,
    **{f"xi_at_modes_{m}": ratio_at_modes[m] for m in MODELS},
    "curve_hz": curve_hz[::5],
    **{f"xi_curve_{m}": curves[m][::5] for m in MODELS},
    "table_4_1_limit_hz": data_limit_hz,
})

# %% [markdown]
# ## Comparison with the dissertation
#
# The text shows Fig. 5.10 without commenting on values, but the rest of chapter 5 relies
# on two properties of it: the adapted law (2) damps the high modes less than the Rayleigh
# law (1), and the polynomial law (3) over-damps the high frequencies, which the text uses
# to explain why model 3 confines the response to low frequencies (Sec. 5.3.3, Figs. 5.13
# and 5.16).
#
# Both hold here. At the last mode below the threshold the adapted ratio is the smallest of the
# three and the polynomial one far above the others (values printed above): law 3, interpolated
# through the kept points of Table 4.1, grows with $\omega^{*5}$ beyond the data and over-damps the
# upper part of the band (10 % near 3 Hz, above 100 % from about 4.6 Hz); below it (the speeds of the drilling cases and the
# first lateral modes), the three laws stay within the printed band of ratios to the Rayleigh
# law. Every law is an extrapolation here: Table 4.1 covers only the shaded band, below the
# printed limit, and the remaining modes lie beyond it. Keep this in mind when the later maps
# (Figs. 5.14-5.16) are compared with the dissertation.
