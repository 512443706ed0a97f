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
# # Fig. 3.4 — the bit-rock torque law
#
# The torque the rock exerts on the bit depends only on the bit speed
# $\dot\phi_n$ and on the weight on bit. This notebook draws that law at
# $W_{ob} = 220$ kN, as Fig. 3.4 of the dissertation does, for bit speeds on both
# sides of zero.
#
# We use Eq. 3.52 with the correction of docs/model_notes.md row 1: the denominator of the
# second term is $1 + a_3\dot\phi_n^2$, not $1 + a_3\dot\phi_n$,
#
# $$T_{bit} = W_{ob}\,a_0\left(\tanh(a_1\dot\phi_n) + \frac{a_2\dot\phi_n}{1 + a_3\dot\phi_n^2}\right).$$
#
# With the square the law is odd in $\dot\phi_n$, which is the symmetry about the origin
# that the text reports for Fig. 3.4, and $a_3$ has the unit s² listed in Table 5.1.
# The constants $a_0 \dots a_3$ come from `config/model.yaml`.

# %%
import numpy as np
import matplotlib.pyplot as plt

from drillstring import figures
from drillstring.forces import bit_torque

figures.style()
ctx = figures.context("fig_3_4_bit_torque")
coefficients = ctx.params.bit_rock
wob = 220e3  # N, the weight on bit of Fig. 3.4
print("bit-rock constants:", coefficients)

# %% [markdown]
# ## The curve
#
# Evaluate the library's `bit_torque` on a fine grid of bit speeds from −10 to 10 rad/s.

# %%
bit_speed = np.linspace(-10.0, 10.0, 4001)  # rad/s
torque = bit_torque(wob, bit_speed, **coefficients)  # N m

# %% [markdown]
# For comparison only: the law as printed in the text, with $1 + a_3\dot\phi_n$ in the
# denominator. It is singular at $\dot\phi_n = -1/a_3$, so we show it for positive
# speeds only.

# %%
a0, a1, a2, a3 = (coefficients[k] for k in ("a0", "a1", "a2", "a3"))
positive = bit_speed >= 0.0
w = bit_speed[positive]
torque_as_printed = wob * a0 * (np.tanh(a1 * w) + a2 * w / (1.0 + a3 * w))
print(f"printed form is singular at bit speed -1/a3 = {-1.0 / a3:.3f} rad/s")

# %%
fig, ax = plt.subplots(figsize=figures.SINGLE)
ax.plot(bit_speed, torque / 1e3, color="C0", label=r"Eq. 3.52 corrected ($1 + a_3\dot\phi^2$)")
ax.plot(bit_speed[positive], torque_as_printed / 1e3, color="0.5", ls=":",
        label=r"as printed ($1 + a_3\dot\phi$), $\dot\phi \geq 0$ only")
ax.axhline(0.0, color="k", lw=0.6)
ax.axvline(0.0, color="k", lw=0.6)
ax.set_xlabel(r"bit speed $\dot\phi_n$ (rad/s)")
ax.set_ylabel(r"bit torque $T_{bit}$ (kN m)")
ax.set_title(r"Bit-rock torque, $W_{ob}$ = 220 kN")
ax.legend(loc="lower right")
fig.tight_layout()

# %% [markdown]
# ## Numbers behind the shape
#
# The torque peaks at low speed, where the second term is largest, and then decays
# towards $W_{ob}a_0$: the falling branch is what feeds stick-slip. The peak of the
# rational term lies at $\dot\phi = 1/\sqrt{a_3}$.

# %%
peak = np.argmax(torque)
odd_error = np.max(np.abs(torque + bit_torque(wob, -bit_speed, **coefficients)))
print(f"peak torque {torque[peak] / 1e3:.2f} kN m at bit speed {bit_speed[peak]:.3f} rad/s "
      f"(1/sqrt(a3) = {1 / np.sqrt(a3):.3f} rad/s)")
print(f"torque at 10 rad/s {torque[-1] / 1e3:.2f} kN m; limit W_ob a0 = {wob * a0 / 1e3:.2f} kN m")
print(f"printed form at 10 rad/s {torque_as_printed[-1] / 1e3:.2f} kN m; "
      f"its limit W_ob a0 (1 + a2/a3) = {wob * a0 * (1 + a2 / a3) / 1e3:.2f} kN m")
print(f"odd symmetry: max |T(w) + T(-w)| = {odd_error:.2e} N m")

# %%
ctx.save(fig, {
    "wob_N": wob,
    "bit_speed_rad_s": bit_speed[::20],
    "bit_torque_N_m": torque[::20],
    "peak_torque_N_m": torque[peak],
    "peak_bit_speed_rad_s": bit_speed[peak],
})

# %% [markdown]
# ## Comparison with the dissertation
#
# The text says only that the curve of Fig. 3.4 is symmetric about the origin and that
# negative bit speeds are not expected in operation. The corrected law reproduces the
# symmetry exactly (the printed odd-symmetry error is at round-off level). The law as
# printed would not: it has a pole at the negative speed printed above and, at high
# speed, tends to the larger limit printed above instead of $W_{ob}a_0$. That is why
# we follow docs/model_notes.md row 1 (it also matches the `vphi.^2` of the authors' code).
# The dissertation gives no numbers read off Fig. 3.4, so the peak torque and its
# speed printed above cannot be checked against it.
