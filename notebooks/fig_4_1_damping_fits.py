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
# # Fig. 4.1 — three damping-ratio laws fitted to the beam data of Table 4.1
#
# The lateral damping of the string is not measured; chapter 4 borrows six damping ratios
# measured on a simply supported beam (Table 4.1) and fits three laws to them in the
# dimensionless frequency $\omega^* = \omega/\omega_1$ (Eq. 4.3):
#
# 1. Rayleigh, $\xi = \tfrac12(b_1^*/\omega^* + b_2^*\omega^*)$ (Eq. 4.4);
# 2. adapted Rayleigh, $\xi = \tfrac12(\beta_1^*/\omega^* + \beta_2^*\sqrt{\omega^*})$ (Eq. 4.8);
# 3. polynomial, $\xi = \sum_{n=0}^{3} c_n^*\,\omega^{*\,2n-1}$ (Eq. 4.12), fitted without
#    the second and third points.
#
# All coefficients are required to be non-negative, so that $\xi > 0$ at every frequency
# (Sec. 4.1); the library fits them by non-negative least squares. This notebook draws
# the three curves over the data, as Fig. 4.1 does, and checks the coefficients against
# the `linear_model` result of the workflow.

# %%
import json

import numpy as np
import matplotlib.pyplot as plt

from drillstring import figures
from drillstring.damping import MODELS, fit_all, reference_points

figures.style()
ctx = figures.context("fig_4_1_damping_fits")
linear_model = json.loads(ctx.input("linear_model", "linear_model.json").read_text())
wstar, xi = reference_points(ctx.params)  # Table 4.1: w* and xi as a fraction
fits = fit_all(ctx.params)
print("Table 4.1 w*:", np.round(wstar, 2))
print("Table 4.1 xi (%):", np.round(100 * xi, 2))

# %% [markdown]
# ## Coefficients: library fit against the workflow result

# %%
for model in MODELS:
    stored = linear_model["damping"][model]["dimensionless"]
    fitted = dict(zip(fits[model].names, fits[model].coefficients))
    difference = max(abs(fitted[k] - stored[k]) for k in fitted)
    print(f"{model:10s} " + "  ".join(f"{k} = {v:.4e}" for k, v in fitted.items())
          + f"   | max difference to linear_model.json {difference:.1e}")

# %% [markdown]
# ## Quality of each fit
#
# Residuals $\xi_{fit} - \xi$ at the six points, in percentage points of damping ratio.

# %%
residuals = {m: 100 * (fits[m].ratio(wstar) - xi) for m in MODELS}
for m in MODELS:
    used = fits[m].used_points + 1
    print(f"{m:10s} residuals (%): {np.array2string(residuals[m], precision=3)}   points used: {used.tolist()}")

# %% [markdown]
# The polynomial law has four coefficients for the four points it keeps, so without the
# sign constraint it would pass through them exactly. For comparison we solve that
# square system too; the library does not use this curve.

# %%
polynomial = fits["polynomial"]
kept = polynomial.used_points
interpolant = np.linalg.solve(wstar[kept, None] ** polynomial.exponents, xi[kept])
scientific = {"float_kind": lambda v: f"{v:.4e}"}
print("exact interpolant c_n* =", np.array2string(interpolant, formatter=scientific))
print("negative coefficients:", [polynomial.names[i] for i in np.flatnonzero(interpolant < 0)])
print("non-negative fit c_n* =", np.array2string(polynomial.coefficients, formatter=scientific))

# %%
curve_wstar = np.linspace(0.8, 40.0, 400)
curves = {m: fits[m].ratio(curve_wstar) for m in MODELS}
interpolant_curve = np.sum(interpolant * curve_wstar[:, None] ** polynomial.exponents, axis=1)
labels = {"rayleigh": "1: Rayleigh (Eq. 4.4)", "adapted": "2: adapted Rayleigh (Eq. 4.8)",
          "polynomial": "3: polynomial, non-negative (Eq. 4.12)"}
styles = {"rayleigh": "-", "adapted": "--", "polynomial": "-."}
dropped = np.setdiff1d(np.arange(wstar.size), kept)

fig, ax = plt.subplots(figsize=(6.5, 5.0))
for m in MODELS:
    ax.plot(curve_wstar, 100 * curves[m], ls=styles[m], label=labels[m])
ax.plot(curve_wstar, 100 * interpolant_curve, color="0.55", ls=":", lw=1.2,
        label="exact interpolant of points 1, 4, 5, 6 (not used)")
ax.plot(wstar[kept], 100 * xi[kept], "ko", ms=5, label="Table 4.1")
ax.plot(wstar[dropped], 100 * xi[dropped], "o", ms=5, mfc="white", mec="k",
        label="Table 4.1, not used by law 3")
ax.set_xlabel(r"dimensionless frequency $\omega^* = \omega/\omega_1$ (-)")
ax.set_ylabel(r"damping ratio $\xi$ (%)")
ax.set_title("Damping laws fitted to Table 4.1")
ax.set_ylim(0.0, None)
ax.legend(loc="upper center", bbox_to_anchor=(0.5, -0.15), ncol=2, fontsize=8)
fig.tight_layout()

# %% [markdown]
# ## Where the adapted law lies above the Rayleigh law

# %%
above = curves["adapted"] > curves["rayleigh"]
crossings = curve_wstar[np.flatnonzero(np.diff(above.astype(int)))]
print("adapted law above the Rayleigh law between w* =", np.array2string(crossings, precision=2))
for w in (1.0, wstar[-1]):
    print(f"at w* = {w:.2f}: " + ", ".join(f"{m} {100 * fits[m].ratio(w):.3f} %" for m in MODELS))

# %% [markdown]
# ## The registry's verdicts
#
# The claims of `config/claims.yaml` that name this figure, judged by the rules declared there
# before the run: the text, our value and the verdict, as the report shows them.

# %%
verdicts = ctx.claims(linear_model=ctx.input("linear_model", "linear_model.json"))

# %%
ctx.save(fig, {
    "reference_wstar": wstar,
    "reference_xi": xi,
    "polynomial_used_points": (kept + 1).tolist(),
    "curve_wstar": curve_wstar[::4],
    **{f"xi_{m}": curves[m][::4] for m in MODELS},
    "coefficients": {m: dict(zip(fits[m].names, fits[m].coefficients)) for m in MODELS},
    "exact_interpolant_coefficients": interpolant,
    "residuals_percent": residuals,
})

# %% [markdown]
# ## Comparison with the dissertation
#
# - *The second law damps less at high frequency and slightly more at low frequency than
#   the first.* Ours does so above the upper crossing printed above and between the two
#   crossings; very close to $\omega^* = 1$, though, the adapted law lies a little
#   *below* the Rayleigh law, as the values printed at $\omega^* = 1$ show.
# - *Dropping the second and third points does not spoil the polynomial fit.* This is
#   where we differ. The exact interpolant of the four kept points has a negative
#   coefficient (printed above), so the non-negative fit cannot reach it: it sets the
#   higher coefficients to zero and law 3 reduces to a two-term, Rayleigh-like law
#   ($c_0^*/\omega^* + c_1^*\omega^*$) that misses even the kept points by the residuals
#   printed above. Chapter 5 describes law 3 as exact at the known points and as
#   over-damping high frequencies; that matches the signed interpolant (dotted grey),
#   whose $\omega^{*5}$ term makes it grow fast beyond the data, not the non-negative
#   fit. The text therefore seems to have used signed coefficients, contrary to its own
#   statement that $c_n \in \mathbb{R}_+$. Which of the two the reproduction should use
#   is a modelling decision for `config/model.yaml`, not for this figure.
