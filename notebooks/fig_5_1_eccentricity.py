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
# # Fig. 5.1 — the mass-eccentricity profile of the BHA
#
# The mass centre of a section does not sit exactly on its geometric axis. Following
# Eq. 3.18, the offset has the components
# $e_y = e\sin(\phi + \alpha_0)$ and $e_z = e\cos(\phi + \alpha_0)$, where $e$ is its
# length and $\alpha_0$ its initial angle. All simulations of chapter 5 share one
# profile: no eccentricity in the drill pipe, $e = 0.05\,D_o$ in each of the four BHA
# sections, and initial angles $0, \pi, 0, \pi$, so that neighbouring BHA sections are
# unbalanced in opposite directions (Sec. 5, Fig. 5.1, docs/model_notes.md §2).
#
# This notebook draws the two components along the BHA at the initial instant
# ($\phi = 0$), from the section data in `config/model.yaml`, and checks that the
# finite-element model sees the same values element by element.

# %%
import numpy as np
import matplotlib.pyplot as plt

from drillstring import figures
from drillstring.fem import DrillString

figures.style()
ctx = figures.context("fig_5_1_eccentricity")
sections = ctx.params.sections

# %% [markdown]
# ## The profile from the parameter file
#
# Each section contributes a constant offset between its top and bottom depth.

# %%
tops = np.concatenate([[0.0], np.cumsum([s.length for s in sections])[:-1]])
bottoms = tops + np.array([s.length for s in sections])
e_y = np.array([s.eccentricity * np.sin(s.eccentricity_phase) for s in sections])  # m
e_z = np.array([s.eccentricity * np.cos(s.eccentricity_phase) for s in sections])  # m
for s, top, bottom, ey, ez in zip(sections, tops, bottoms, e_y, e_z):
    print(f"{s.name:10s} {top:8.2f}-{bottom:8.2f} m  e/D_o = {s.eccentricity_ratio:.2f}  "
          f"alpha_0 = {s.eccentricity_phase / np.pi:.0f} pi  e_y = {ey * 1e3:+7.3f} mm  e_z = {ez * 1e3:+7.3f} mm")

# %% [markdown]
# ## The same profile as the finite-element model sees it
#
# The model stores the offset and its angle per element; evaluate them at the element
# mid-points of the simulation mesh of this profile.

# %%
model = DrillString(ctx.params, ctx.profile["mesh.simulation"], ctx.profile["wob_reference"] * 1e3)
elements = model.element_properties
middles = 0.5 * (model.mesh.nodes[:-1] + model.mesh.nodes[1:])
element_e_y = elements["e"] * np.sin(elements["phase"])
element_e_z = elements["e"] * np.cos(elements["phase"])
section_index = model.mesh.section_of_element
mismatch = max(np.max(np.abs(element_e_y - e_y[section_index])), np.max(np.abs(element_e_z - e_z[section_index])))
print(f"mesh {model.mesh.name}: largest difference between model and parameter file {mismatch:.1e} m")

# %%
bha_top = tops[1]
depth_window = (bha_top - 60.0, bottoms[-1])
in_window = middles >= depth_window[0]

fig, ax = plt.subplots(figsize=figures.TALL)
step_depth = np.repeat(np.concatenate([tops, bottoms[-1:]]), 2)[1:-1]
ax.plot(np.repeat(e_z, 2) * 1e3, step_depth, color="C0", label=r"$e_z$")
ax.plot(np.repeat(e_y, 2) * 1e3, step_depth, color="C1", ls="--", label=r"$e_y$")
ax.plot(element_e_z[in_window] * 1e3, middles[in_window], "o", ms=1.8, color="k",
        label=f"$e_z$ of the elements (mesh {model.mesh.name})")
for boundary in bottoms[:-1]:
    ax.axhline(boundary, color="0.4", ls=":", lw=0.8)
for s, top, bottom in zip(sections, tops, bottoms):
    if bottom > depth_window[0]:
        ax.text(1.02, 0.5 * (max(top, depth_window[0]) + bottom), s.name.replace("_", " "),
                transform=ax.get_yaxis_transform(), va="center", fontsize=8)
ax.set_ylim(depth_window[1], depth_window[0])
ax.set_xlabel(r"eccentricity at $\phi = 0$ (mm)")
ax.set_ylabel("depth $x$ below the top drive (m)")
ax.set_title(r"Eccentricity profile, $e = 0.05\,D_o$, $\alpha_0 = 0, \pi, 0, \pi$")
ax.legend(loc="upper left", bbox_to_anchor=(0.0, 0.87), fontsize=8)
fig.tight_layout()

# %%
ctx.save(fig, {
    "section": [s.name for s in sections],
    "top_m": tops,
    "bottom_m": bottoms,
    "e_y_m": e_y,
    "e_z_m": e_z,
    "model_mismatch_m": mismatch,
})

# %% [markdown]
# ## Comparison with the dissertation
#
# Fig. 5.1 of the dissertation is a sketch, without numbers; the text states the rule
# ($e = 0.05\,D_o$, angle changing by $\pi$ from one BHA section to the next). The table
# printed above follows that rule: at the initial instant the whole offset lies along $z$
# and alternates in sign, while $e_y$ is zero up to round-off. Because the outer diameter
# grows down the BHA, the offset grows too, from the first to the last BHA section. The
# finite-element model carries exactly these values (the printed mismatch is zero or at
# round-off). The text does not say where the sequence of angles starts; starting with
# $\alpha_0 = 0$ in BHA 1 is the project default of docs/model_notes.md §2.
