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
# # Fig. 3.5 — smoothing the sign of the slip velocity
#
# Coulomb friction at the borehole wall switches direction with the sign of the slip
# velocity $u$ of the contact point. A discontinuous sign is awkward for an explicit time
# integrator, so the model replaces it by $\tanh(V_r u)$ (Eq. 3.60; the slip velocity is
# $u = R_o\dot\phi + r\dot\theta$, docs/model_notes.md row 10). The larger the constant $V_r$, the
# closer the smooth curve is to $\mathrm{sign}(u)$.
#
# Fig. 3.5 of the dissertation shows this for two values of $V_r$. We draw the value the
# project uses, $V_r = 10^4$ s/m from `config/model.yaml` (the value of the authors'
# lumped-model code, docs/model_notes.md §2), and one ten times smaller.

# %%
import numpy as np
import matplotlib.pyplot as plt

from drillstring import figures
from drillstring.forces import regularised_sign

figures.style()
ctx = figures.context("fig_3_5_friction")
configured = ctx.params.friction_regularisation  # s/m
regularisations = [configured, configured / 10.0]
print("V_r values (s/m):", regularisations)

# %% [markdown]
# A slip-velocity window of ±3 mm/s shows both transitions completely.

# %%
slip = np.linspace(-3e-3, 3e-3, 3001)  # m/s
smooth = {vr: regularised_sign(slip, vr) for vr in regularisations}

# %%
fig, ax = plt.subplots(figsize=figures.SINGLE)
ax.plot(slip * 1e3, np.sign(slip), color="k", lw=1.0, ls="--", label=r"sign$(u)$")
for vr, style in zip(regularisations, ("-", "-.")):
    ax.plot(slip * 1e3, smooth[vr], ls=style, label=rf"$\tanh(V_r u)$, $V_r = 10^{{{np.log10(vr):.0f}}}$ s/m")
ax.set_xlabel(r"slip velocity $u$ (mm/s)")
ax.set_ylabel("friction direction (-)")
ax.set_title("Regularised Coulomb friction")
ax.legend(loc="lower right")
fig.tight_layout()

# %% [markdown]
# ## How sharp is sharp enough?
#
# $\tanh(V_r u)$ reaches 99 % of the full friction force at $u_{99} = \operatorname{artanh}(0.99)/V_r$.
# Compare that with the slip speed of a pipe that rotates against the wall without
# whirling, $R_o\Omega$, at the lowest top speed of the regime maps (40 rpm) and for the
# smallest outer radius of the string.

# %%
u99 = {vr: np.arctanh(0.99) / vr for vr in regularisations}
smallest_radius = min(s.outer_diameter for s in ctx.params.sections) / 2.0
rolling_slip = smallest_radius * 40.0 * 2.0 * np.pi / 60.0  # m/s at 40 rpm
for vr in regularisations:
    print(f"V_r = {vr:.0e} s/m: 99 % of the friction force at |u| = {u99[vr] * 1e3:.3f} mm/s")
print(f"R_o * Omega at 40 rpm, R_o = {smallest_radius:.4f} m: {rolling_slip:.3f} m/s "
      f"= {rolling_slip / u99[configured]:.0f} x u_99 of the configured V_r")

# %%
ctx.save(fig, {
    "slip_velocity_m_s": slip[::10],
    **{f"tanh_Vr_{vr:.0e}": smooth[vr][::10] for vr in regularisations},
    "u99_m_s": {f"{vr:.0e}": u99[vr] for vr in regularisations},
})

# %% [markdown]
# ## Comparison with the dissertation
#
# The text makes a qualitative statement only: the curve approaches the sign function as
# $V_r$ grows. The figure shows it, and the printed $u_{99}$ values quantify it: ten times
# larger $V_r$ gives a transition ten times narrower. The dissertation does not say which
# two values of $V_r$ it plotted, so ours (the configured value and a tenth of it) are a
# choice, not a reproduction of its exact curves. With the configured $V_r$ the transition
# is narrower than a millimetre per second, orders of magnitude below the slip speed of a
# rotating pipe printed above, so in the simulations friction acts as a Coulomb law except
# at the instants when the contact point almost rolls.
