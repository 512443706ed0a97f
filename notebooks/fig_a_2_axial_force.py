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
# # Fig. A.2 — axial force along the string at $W_{ob}$ = 220 kN
#
# The string hangs from the hook and presses on the rock with the weight on bit. Since
# axial dynamics are left out, the axial force at depth $x$ is static: the weight of the
# string below $x$ minus $W_{ob}$ (App. A, Eq. A.2, with tension positive and the weight
# $\rho g A L$ as in docs/model_notes.md row 8). It is linear inside each section and enters the
# lateral stiffness through the geometric stiffness matrix (Eq. 3.39).
#
# As in Fig. A.2 of the dissertation, depth runs downwards on the vertical axis, the
# section boundaries are dashed horizontal lines and a vertical line at zero separates
# tension from compression. We also locate the neutral point (zero axial force) and the
# hook load $f_h = f_a(0)$.

# %%
import numpy as np
import matplotlib.pyplot as plt

from drillstring import figures
from drillstring.fem import axial_force

figures.style()
ctx = figures.context("fig_a_2_axial_force")
params = ctx.params
wob = 220e3  # N

# %%
depth = np.linspace(0.0, params.total_length, 2001)  # m
force = axial_force(params, depth, wob)  # N, tension > 0
boundaries = np.concatenate([[0.0], np.cumsum([s.length for s in params.sections])])
force_at_boundaries = axial_force(params, boundaries, wob)

# %% [markdown]
# ## Neutral point and hook load
#
# The force is linear between section boundaries and decreases with depth, so the zero
# crossing follows exactly from linear interpolation between the boundary values.

# %%
neutral_depth = float(np.interp(0.0, -force_at_boundaries, boundaries))
neutral_section = params.sections[int(np.searchsorted(boundaries, neutral_depth) - 1)].name
hook_load = float(force[0])
print(f"total weight of the string: {params.total_weight / 1e3:.1f} kN")
print(f"hook load f_a(0) = {hook_load / 1e3:.1f} kN (total weight - W_ob = {(params.total_weight - wob) / 1e3:.1f} kN)")
print(f"axial force at the bit: {force[-1] / 1e3:.1f} kN (= -W_ob)")
print(f"neutral point at x = {neutral_depth:.1f} m, in section {neutral_section}; "
      f"the lowest {params.total_length - neutral_depth:.1f} m are in compression")
for s, x0, f0 in zip(params.sections, boundaries[:-1], force_at_boundaries[:-1]):
    print(f"  top of {s.name:10s} x = {x0:8.2f} m   f_a = {f0 / 1e3:8.1f} kN")

# %% [markdown]
# The BHA occupies only the last few hundred metres, so panel (b) repeats the curve for
# the BHA alone, where the sign changes.

# %%
def draw(ax, top):
    """Axial force from depth ``top`` down to the bit, with the section boundaries."""
    shown = depth >= top
    ax.plot(force[shown] / 1e3, depth[shown], color="C0")
    ax.axvline(0.0, color="k", ls="--", lw=0.9)
    for b in boundaries[1:-1]:
        if b > top:
            ax.axhline(b, color="0.4", ls="--", lw=0.8)
    for s, x0, x1 in zip(params.sections, boundaries[:-1], boundaries[1:]):
        if x1 > top:
            ax.text(1.01, 0.5 * (max(x0, top) + x1), s.name.replace("_", " "),
                    transform=ax.get_yaxis_transform(), va="center", fontsize=8)
    ax.plot([0.0], [neutral_depth], "o", color="C1", label=f"neutral point, x = {neutral_depth:.0f} m")
    ax.set_ylim(params.total_length, top)
    label_depth = top + 0.04 * (params.total_length - top)
    for text, offset, align in (("compression", -4, "right"), ("tension", 4, "left")):
        ax.annotate(text, (0.0, label_depth), xytext=(offset, 0), textcoords="offset points",
                    ha=align, va="center", fontsize=8, color="0.3")
    ax.set_xlabel(r"axial force $f_a$ (kN)")
    ax.set_ylabel("depth $x$ below the top drive (m)")


fig, (ax_all, ax_bha) = plt.subplots(1, 2, figsize=(10.0, 5.5))
draw(ax_all, 0.0)
draw(ax_bha, boundaries[1] - 50.0)
ax_all.set_title(r"whole string, $W_{ob}$ = 220 kN")
ax_bha.set_title("BHA")
ax_bha.legend(loc="lower right", bbox_to_anchor=(1.0, 0.15))
figures.label_panels([ax_all, ax_bha])
fig.tight_layout()

# %%
ctx.save(fig, {
    "wob_N": wob,
    "depth_m": depth[::10],
    "axial_force_N": force[::10],
    "section_boundaries_m": boundaries,
    "axial_force_at_boundaries_N": force_at_boundaries,
    "neutral_point_m": neutral_depth,
    "hook_load_N": hook_load,
})

# %% [markdown]
# ## Comparison with the dissertation
#
# The dissertation reports the shape, not numbers: the whole drill pipe is in tension,
# which stiffens it laterally, and the sign changes in the last BHA sections. Our
# profile agrees: the neutral point printed above lies in the BHA, below the first two
# BHA sections, and only the bottom tens of metres are in compression, reaching $-W_{ob}$
# at the bit. Two remarks on App. A: its formula for the hook load sums $\rho A_k L_k$,
# a mass, and has to be multiplied by $g$ to be a force (docs/model_notes.md row 8); and Eqs.
# 3.50–3.51 write the force with the opposite sign convention (compression positive).
# Neither changes the figure, only how it is labelled: here tension is positive and the
# hook load equals the total weight minus $W_{ob}$, as printed.
