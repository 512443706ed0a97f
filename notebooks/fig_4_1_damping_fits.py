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
# Laws 1 and 2 are least-squares fits to all six points with positive constants (Sec. 4.1);
# the library solves them as non-negative least squares, and on these data the bound is not
# active. Law 3 is *interpolated* through the four points it keeps (Sec. 4.1): four
# coefficients for four points, signed, which the text admits on a finite range of frequencies
# (`damping.polynomial_fit: interpolate`). This notebook draws the three curves over the data,
# as Fig. 4.1 does, checks the coefficients against the `linear_model` result of the workflow,
# and shows the former non-negative fit of law 3 (the variant `polynomial_nonnegative`) for
# comparison.

# %%
import json

import numpy as np
import matplotlib.pyplot as plt

from drillstring import figures
from drillstring.config import config_dir, load_model
from drillstring.damping import MODELS, fit_all, fit_damping, law, reference_points

figures.style()
ctx = figures.context("fig_4_1_damping_fits")
linear_model = json.loads(ctx.input("linear_model", "linear_model").read_text())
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
# ## Law 3: the interpolant, its sign and the former non-negative fit
#
# Law 3 passes through the four kept points (residuals above). One of its coefficients is
# negative; the law is still positive for every frequency, because $\xi = c_0^*/\omega^* +
# \omega^*(c_1^* + c_2^*\omega^{*2} + c_3^*\omega^{*4})$ and the bracket, a quadratic in
# $\omega^{*2}$, has no real root when $c_2^{*2} < 4 c_1^* c_3^*$. The non-negative
# least-squares fit, the former default, sets $c_2^* = c_3^* = 0$.

# %%
polynomial = fits["polynomial"]
kept = polynomial.used_points
c = polynomial.coefficients
scientific = {"float_kind": lambda v: f"{v:.4e}"}
print("interpolant c_n* =", np.array2string(c, formatter=scientific),
      "| negative:", [polynomial.names[i] for i in np.flatnonzero(c < 0)])
print(f"c2*^2 = {c[2] ** 2:.3e} < 4 c1* c3* = {4 * c[1] * c[3]:.3e}: positive for every w* > 0 -> "
      f"{c[2] ** 2 < 4 * c[1] * c[3]}")
dense = np.geomspace(0.1, 1000.0, 100001)
print(f"smallest ratio {100 * polynomial.ratio(dense).min():.3f} % at w* = {dense[np.argmin(polynomial.ratio(dense))]:.2f}; "
      + ", ".join(f"{100 * polynomial.ratio(w):.3g} % at w* = {w:g}" for w in (50, 70, 100, 180)))
nonnegative = fit_damping(load_model(config_dir() / "variants" / "polynomial_nonnegative.yaml"), "polynomial")
print("non-negative fit (variant polynomial_nonnegative) c_n* =",
      np.array2string(nonnegative.coefficients, formatter=scientific),
      f"| its largest residual at the kept points {100 * nonnegative.max_abs_residual(wstar[kept], xi[kept]):.3f} %")

# %%
curve_wstar = np.linspace(0.8, 40.0, 400)
curves = {m: fits[m].ratio(curve_wstar) for m in MODELS}
nonnegative_curve = nonnegative.ratio(curve_wstar)
def label(m):
    """Its number, name, fit (a law with its own settings: interpolated or not) and equation."""
    d = law(m)
    fit = f", {'interpolated' if ctx.params.damping[f'{d.settings}_fit'] == 'interpolate' else 'non-negative'}" \
        if d.settings else ""
    return f"{d.number}: {d.title}{fit} ({d.equation})"


dropped = np.setdiff1d(np.arange(wstar.size), kept)

fig, ax = plt.subplots(figsize=(6.5, 5.0))
for m in MODELS:
    ax.plot(curve_wstar, 100 * curves[m], ls=law(m).line, label=label(m))
ax.plot(curve_wstar, 100 * nonnegative_curve, color="0.55", ls=":", lw=1.2,
        label="3, non-negative fit (variant, not used)")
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
verdicts = ctx.claims(linear_model=ctx.input("linear_model", "linear_model"))

# %%
ctx.save(fig, {
    "reference_wstar": wstar,
    "reference_xi": xi,
    "polynomial_used_points": (kept + 1).tolist(),
    "curve_wstar": curve_wstar[::4],
    **{f"xi_{m}": curves[m][::4] for m in MODELS},
    "coefficients": {m: dict(zip(fits[m].names, fits[m].coefficients)) for m in MODELS},
    "nonnegative_fit_coefficients": nonnegative.coefficients,
    "residuals_percent": residuals,
})

# %% [markdown]
# ## Comparison with the dissertation
#
# - *The second law damps less at high frequency and slightly more at low frequency than
#   the first.* Ours does so above the upper crossing printed above and between the two
#   crossings; very close to $\omega^* = 1$, though, the adapted law lies a little
#   *below* the Rayleigh law, as the values printed at $\omega^* = 1$ show.
# - *Dropping the second and third points does not spoil the polynomial fit.* Law 3 is exact
#   at the four points it keeps (residuals printed above, zero to round-off) and misses the two
#   dropped ones by the residuals printed for points 2 and 3; on the plotted range the curve
#   stays close to the data, as the text says. Beyond the data the $\omega^{*5}$ term takes
#   over: the ratio grows to the values printed above, the over-damping of the high frequencies
#   that Sec. 5.3.3 invokes for Fig. 5.16. The text also states $c_n \in \mathbb{R}_+$ as the
#   safe choice; the interpolant needs a negative $c_2^*$, which it allows "assuming a finite
#   range of damped frequencies". Our interpolant is in fact positive at every frequency (the
#   discriminant check above), and every model checks it on the modes it keeps.
