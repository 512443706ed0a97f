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
# # Fig. 5.2 — natural frequencies for the meshes of Table 5.2
#
# The first half of the mesh study of Sec. 5.1: solve the undamped eigenproblem of the
# linear model at $W_{ob}$ = 220 kN for each mesh of Table 5.2 and see whether the
# natural frequencies below the 5 Hz threshold stop changing as the mesh is refined.
# Panel (a) shows the torsional frequencies, panel (b) the lateral ones in one
# direction (each lateral frequency appears twice, once per plane; we list it once, as
# the dissertation does). The dashed line is the threshold.
#
# Input: `modal_convergence.npz` of the workflow; the meshes are those of the profile.

# %%
import numpy as np
import matplotlib.pyplot as plt

from drillstring import figures
from drillstring.fem import mesh_multiplier
from drillstring.results.files import read_npz

figures.style()
ctx = figures.context("fig_5_2_natural_frequencies")
arrays, meta = read_npz(ctx.input("modal_convergence", "modal_convergence"))
meshes = list(meta["meshes"])
threshold_hz = meta["frequency_threshold_hz"]
finest = max(meshes, key=mesh_multiplier)
torsional = {m: arrays[f"torsional_hz/{m}"] for m in meshes}
lateral = {m: arrays[f"lateral_hz/{m}"] for m in meshes}
dof = {m: int(arrays[f"dof/{m}"]) for m in meshes}
print(f"profile {ctx.profile_name}: meshes {meshes}, finest {finest}, W_ob = {meta['wob_N'] / 1e3:g} kN, "
      f"threshold {threshold_hz:g} Hz")

# %% [markdown]
# ## How many modes lie below the threshold, and how far each mesh is from the finest
#
# For each family, compare mode $i$ of a mesh with mode $i$ of the finest mesh for every
# mode the finest mesh places below the threshold.

# %%
def below(frequencies):
    return int(np.sum(frequencies < threshold_hz))


def largest_relative_difference(frequencies, reference):
    n = below(reference)
    rel = np.abs(frequencies[:n] / reference[:n] - 1.0)
    return float(rel.max()), int(np.argmax(rel)) + 1


summary = {}
for m in meshes:
    t_diff, t_mode = largest_relative_difference(torsional[m], torsional[finest])
    l_diff, l_mode = largest_relative_difference(lateral[m], lateral[finest])
    summary[m] = {"dof": dof[m], "torsional_below": below(torsional[m]), "lateral_below": below(lateral[m]),
                  "torsional_max_rel_diff": t_diff, "lateral_max_rel_diff": l_diff}
    print(f"mesh {m:>2s} ({dof[m]:4d} DOF): below {threshold_hz:g} Hz {below(torsional[m]):2d} torsional, "
          f"{below(lateral[m]):3d} lateral;  largest difference to {finest}: "
          f"torsional {100 * t_diff:.3f} % (mode {t_mode}), lateral {100 * l_diff:.3f} % (mode {l_mode})")

# %%
print("first torsional frequency (Hz):", {m: round(float(torsional[m][0]), 4) for m in meshes})
print("first lateral frequency (Hz):  ", {m: round(float(lateral[m][0]), 4) for m in meshes})

# %%
n_torsional = 2 * below(torsional[finest])
n_lateral = int(1.25 * below(lateral[finest]))
markers = ["o", "s", "^", "D", "v", "P", "X"]

fig, (ax_t, ax_l) = plt.subplots(1, 2, figsize=figures.DOUBLE)
for i, m in enumerate(meshes):
    k = np.arange(1, n_torsional + 1)
    ax_t.plot(k, torsional[m][:n_torsional], markers[i % 7], ls="-", lw=0.6, mfc="none",
              label=f"{m} ({dof[m]} DOF)")
    k = np.arange(1, n_lateral + 1)
    ax_l.plot(k, lateral[m][:n_lateral], lw=1.0, label=f"{m} ({dof[m]} DOF)")
for ax in (ax_t, ax_l):
    ax.axhline(threshold_hz, color="k", ls="--", lw=0.9, label=f"threshold {threshold_hz:g} Hz")
    ax.set_xlabel("mode number (-)")
    ax.set_ylabel("natural frequency (Hz)")
    ax.set_ylim(0.0, None)
ax_l.set_ylim(0.0, 1.6 * threshold_hz)  # the coarse mesh's highest modes would squash the rest
ax_t.set_title("torsional")
ax_l.set_title("lateral (one direction)")
ax_t.legend(loc="upper left")
ax_l.legend(loc="upper left")
figures.label_panels([ax_t, ax_l])
fig.tight_layout()

# %% [markdown]
# The coarse mesh separates from the others only in the upper part of panel (b) (its
# highest modes, far above the threshold, are cut off). A zoom on the last lateral modes
# below the threshold makes the differences visible.

# %%
zoom = ax_l.inset_axes([0.60, 0.08, 0.38, 0.30])
first = max(1, below(lateral[finest]) - 20)
k = np.arange(first, below(lateral[finest]) + 1)
for m in meshes:
    zoom.plot(k, lateral[m][k - 1], lw=1.0)
zoom.axhline(threshold_hz, color="k", ls="--", lw=0.9)
zoom.set_title(f"lateral modes {k[0]}-{k[-1]}", fontsize=8)
zoom.tick_params(labelsize=7)
fig

# %% [markdown]
# ## The registry's verdicts
#
# The claims of `config/claims.yaml` that name this figure, judged by the rules declared there
# before the run: the text, our value and the verdict, as the report shows them.

# %%
verdicts = ctx.claims(linear_model=ctx.input("linear_model", "linear_model"))

# %%
ctx.save(fig, {
    "meshes": meshes,
    "threshold_hz": threshold_hz,
    **{f"torsional_hz/{m}": torsional[m][:n_torsional] for m in meshes},
    **{f"lateral_hz/{m}": lateral[m][:n_lateral] for m in meshes},
    "summary": summary,
})

# %% [markdown]
# ## Comparison with the dissertation
#
# Sec. 5.1 makes three statements about Fig. 5.2.
#
# - *Torsional frequencies converge already with the first mesh.* The largest torsional
#   differences printed above are small for every mesh, and all meshes agree on how many
#   torsional modes lie below the threshold.
# - *Lateral frequencies converge only from the second mesh on.* The coarse mesh `n`
#   misses lateral modes below the threshold and, near the threshold, its frequencies
#   are tens of per cent off, as printed. From `2n` on the differences drop to about a
#   per cent and below, and shrink quickly with each refinement.
# - *More than 150 lateral frequencies lie below the threshold, but only some torsional
#   ones.* The printed counts of the refined meshes agree with this for the `paper`
#   profile.
#
# The first torsional frequency can also be checked against the project's estimate of
# docs/model_notes.md §3 (a shaft fixed at the top carrying the BHA as a rigid end inertia; the
# text prints no value): the registry's claim `torsional_frequency_4n` below compares them. With the `quick` profile the finest mesh is
# `3n`, so the "largest difference to the finest mesh" is measured against a coarser
# reference than in the dissertation.
