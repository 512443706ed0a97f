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
# # Fig. 5.4 — modal assurance criterion of each mesh against the reference mesh
#
# The second half of the mesh study of Sec. 5.1. Frequencies can agree while mode shapes
# do not, so the lateral mode shapes of every mesh are compared with those of the finest
# mesh through the modal assurance criterion
#
# $$\mathrm{MAC}_{ii} = \frac{(\Phi_i^T\Phi^{ref}_i)^2}{(\Phi_i^T\Phi_i)(\Phi^{ref\,T}_i\Phi^{ref}_i)}$$
#
# (Eq. 5.1, with the usual square in the numerator; see `drillstring.modal.mac`). The shapes
# of each mesh are interpolated with their Hermite shape functions at the nodes of the
# reference mesh, so the vectors have the same length. A mode counts as converged when
# $\mathrm{MAC}_{ii} > 0.99$.
#
# Input: `modal_convergence.npz` of the workflow. To understand isolated drops of the MAC
# we also recompute the mode shapes with the library (a few seconds).

# %%
import numpy as np
import matplotlib.pyplot as plt

from drillstring import figures
from drillstring.fem import DrillString, mesh_multiplier
from drillstring.modal import lateral_shapes_at, mac
from drillstring.results.files import read_npz

figures.style()
ctx = figures.context("fig_5_4_mac")
arrays, meta = read_npz(ctx.input("modal_convergence", "modal_convergence"))
reference = meta["mac_reference"]
n_modes = int(meta["mac_modes"])
threshold_hz = meta["frequency_threshold_hz"]
converged = ctx.params.analysis["mac_converged"]
meshes = [m for m in meta["meshes"] if m != reference]
diagonal = {m: arrays[f"mac/{m}"] for m in meshes}
if f"lateral_hz/{reference}" in arrays:
    reference_hz = arrays[f"lateral_hz/{reference}"]
else:  # the workflow stores frequencies only for the meshes of mesh.convergence
    reference_hz = ctx.modal(DrillString(ctx.params, reference, meta["wob_N"])).lateral_hz
modes_below_threshold = int(np.sum(reference_hz < threshold_hz))
print(f"profile {ctx.profile_name}: reference mesh {reference}, MAC of the first {n_modes} lateral modes; "
      f"the reference mesh has {modes_below_threshold} lateral modes below {threshold_hz:g} Hz; "
      f"converged when MAC > {converged}")

# %% [markdown]
# ## First mode below 0.99

# %%
first_below = {}
for m in meshes:
    low = np.flatnonzero(diagonal[m] < converged)
    first_below[m] = int(low[0]) + 1 if low.size else None
    print(f"mesh {m:>2s}: first mode with MAC < {converged}: {first_below[m]}; "
          f"{low.size} of {n_modes} modes below; smallest MAC {diagonal[m].min():.3f}")

# %% [markdown]
# ## Isolated drops: swapped modes or mixed pairs?
#
# Several meshes fall below 0.99 at one or two modes and recover right after. Two
# explanations come to mind when two reference modes have almost the same frequency:
#
# - a **swap**: the mesh orders the two modes the other way round, so mode $i$ of the mesh
#   matches mode $i \pm 1$ of the reference best;
# - a **mixed pair**: the mesh still matches mode $i$ best, but its two modes are a rotated
#   combination of the two reference shapes. The discretisation error of the frequencies
#   is then comparable with their small gap, and any combination of two nearly degenerate
#   modes is almost as good an eigenvector.
#
# To tell them apart we need the whole MAC matrix, not only its diagonal, so we recompute
# the shapes exactly as the workflow does. For every drop we record the best-matching
# reference mode, the relative frequency gap to the closest neighbour of reference mode
# $i$, and the fraction of the mesh mode that lies in the plane of those two reference
# modes (1 means the mesh mode is a pure combination of the pair).

# %%
wob = meta["wob_N"]
reference_result = ctx.modal(DrillString(ctx.params, reference, wob))
nodes = reference_result.model.mesh.nodes
reference_shapes = lateral_shapes_at(reference_result, nodes, n_modes)
shapes = {}
for m in meshes:
    shapes[m] = lateral_shapes_at(ctx.modal(DrillString(ctx.params, m, wob)), nodes, n_modes)
    check = np.max(np.abs(np.diag(mac(shapes[m], reference_shapes)) - diagonal[m]))
    print(f"mesh {m:>2s}: recomputed MAC diagonal differs from the stored one by {check:.1e}")


# %%
def in_plane(vector, basis):
    """Fraction of |vector|^2 captured by its least-squares projection onto the columns of basis."""
    coefficients, *_ = np.linalg.lstsq(basis, vector, rcond=None)
    projection = basis @ coefficients
    return float(projection @ projection / (vector @ vector))


def classify_drops(mesh):
    full = mac(shapes[mesh], reference_shapes)
    drops = []
    for i in np.flatnonzero(np.diag(full) < converged):
        neighbours = [j for j in (i - 1, i + 1) if 0 <= j < n_modes]
        partner = min(neighbours, key=lambda j: abs(reference_hz[j] - reference_hz[i]))
        best = int(np.argmax(full[i]))
        captured = in_plane(shapes[mesh][:, i], reference_shapes[:, sorted((i, partner))])
        kind = "swap" if best != i else ("mixed pair" if captured >= converged else "diverged")
        drops.append({"mode": i + 1, "partner": partner + 1, "mac": float(full[i, i]), "best_match": best + 1,
                      "gap_percent": 100 * abs(reference_hz[partner] / reference_hz[i] - 1),
                      "in_plane": captured, "kind": kind})
    return drops


drops = {m: classify_drops(m) for m in meshes}
first_diverged = {}
for m in meshes:
    kinds = [d["kind"] for d in drops[m]]
    diverged = [d["mode"] for d in drops[m] if d["kind"] == "diverged"]
    first_diverged[m] = diverged[0] if diverged else None
    print(f"mesh {m:>2s}: {kinds.count('swap')} swaps, {kinds.count('mixed pair')} mixed-pair drops, "
          f"{kinds.count('diverged')} other drops; first mode not explained by a close pair: "
          f"{first_diverged[m] or f'none in the first {n_modes}'}")

# %% [markdown]
# The drops before the first unexplained one, mode by mode:

# %%
for m in meshes:
    for d in drops[m]:
        if first_diverged[m] is not None and d["mode"] >= first_diverged[m]:
            break
        print(f"mesh {m:>2s} mode {d['mode']:3d}: MAC {d['mac']:.3f}, best match {d['best_match']:3d}, "
              f"gap to reference mode {d['partner']:3d} {d['gap_percent']:.3f} %, "
              f"in the plane of the pair {d['in_plane']:.4f} -> {d['kind']}")

# %%
# %% [markdown]
# Panel (a) shows every mesh on the full scale; panel (b) zooms on the two finest meshes
# (besides the reference) and circles the drops that come from mixed close pairs.

# %%
mode_number = np.arange(1, n_modes + 1)
zoomed = sorted(meshes, key=mesh_multiplier)[-2:]
fig, (ax_full, ax_zoom) = plt.subplots(1, 2, figsize=figures.DOUBLE)
for i, m in enumerate(meshes):
    ax_full.plot(mode_number, diagonal[m], color=f"C{i}", lw=1.0, label=f"{m} vs {reference}")
    if m in zoomed:
        ax_zoom.plot(mode_number, diagonal[m], color=f"C{i}", lw=1.0, label=f"{m} vs {reference}")
        mixed = np.array([d["mode"] for d in drops[m] if d["kind"] == "mixed pair"], dtype=int)
        ax_zoom.plot(mixed, diagonal[m][mixed - 1], "o", color=f"C{i}", mfc="none", ms=5)
ax_zoom.plot([], [], "o", color="0.3", mfc="none", ms=5, label="drop from a mixed close pair")
for ax in (ax_full, ax_zoom):
    ax.axhline(converged, color="k", ls="--", lw=0.9, label=f"MAC = {converged}")
    if modes_below_threshold < n_modes:
        ax.axvline(modes_below_threshold + 0.5, color="0.4", ls=":", lw=1.0,
                   label=f"last mode below {threshold_hz:g} Hz")
    ax.set_xlabel("lateral mode number (-)")
    ax.set_ylabel(r"MAC$_{ii}$ (-)")
    ax.set_xlim(0, n_modes + 1)
ax_full.set_ylim(0.0, 1.02)
ax_zoom.set_ylim(0.95, 1.003)
ax_full.set_title(f"all values, reference mesh {reference}")
ax_zoom.set_title(f"zoom near 1, meshes {' and '.join(zoomed)}")
ax_full.legend(loc="lower left")
ax_zoom.legend(loc="lower left", fontsize=8, frameon=True, framealpha=0.9, edgecolor="none")
figures.label_panels([ax_full, ax_zoom])
fig.tight_layout()

# %% [markdown]
# ## The registry's verdicts
#
# The claims of `config/claims.yaml` that name this figure, judged by the rules declared there
# before the run: the text, our value and the verdict, as the report shows them.

# %%
verdicts = ctx.claims(modal_convergence=ctx.input("modal_convergence", "modal_convergence"))

# %%
ctx.save(fig, {
    "reference_mesh": reference,
    "mode_number": mode_number,
    **{f"mac/{m}": diagonal[m] for m in meshes},
    "first_below_0_99": first_below,
    "first_not_explained_by_close_pair": first_diverged,
    "drops": drops,
})

# %% [markdown]
# ## Comparison with the dissertation
#
# The dissertation (reference mesh `5n`, first 200 modes) says the first mesh clearly
# diverges, the second diverges too, mesh `3n` "starts to diverge close to the 140th
# mode" and mesh `4n` shows the first signs of divergence near mode 200. The cell below
# sets our numbers next to those statements (only for the `paper` profile, whose
# reference mesh is the same).

# %%
dissertation = {"3n": 140, "4n": 200}
if reference == "5n":
    for m, mode in dissertation.items():
        if m not in meshes:
            continue
        print(f"mesh {m}: dissertation ~{mode}; ours: first MAC < {converged} at mode {first_below[m]}, "
              f"first drop not explained by a close pair: {first_diverged[m] or f'none in the first {n_modes}'}")
        if first_diverged[m]:
            side = "above" if first_diverged[m] > modes_below_threshold else "below"
            print(f"   that drop lies {side} the threshold (mode {modes_below_threshold})")
        nearest = min(drops[m], key=lambda d: abs(d["mode"] - mode))
        print(f"   drop nearest to mode {mode}: mode {nearest['mode']}, MAC {nearest['mac']:.3f}, {nearest['kind']}")
else:
    print(f"reference mesh {reference} differs from the dissertation's 5n: no direct comparison")

# %% [markdown]
# Read with the printed numbers of the `paper` profile (with `quick` the reference is `3n`
# and only `n` and `2n` are compared): the coarse meshes `n` and `2n` leave the 0.99 band early
# and for good, as in the dissertation. For the finer meshes the raw first index below
# 0.99 comes earlier than the dissertation's "near 140" and "near 200". Every one of
# these early drops, however, is a mixed pair and not a swap: the mesh mode still
# matches its own reference mode best, the two reference modes are a fraction of a per
# cent apart, and the mesh mode lies almost entirely in their plane. Such a drop says
# little about the mesh: a mesh that does not reproduce a near degeneracy exactly mixes
# the pair, however fine it is.
#
# The drops nearest to the dissertation's modes 140 and 200 (printed above) are of this
# kind too, so the "first signs of divergence" the dissertation reads off its figure are
# most likely the same mixed pairs. Setting them aside, the first unexplained drop of
# `3n` lies on the side of the threshold printed above, and `4n` has none in the modes
# compared, consistent with the text's choice of `4n` as the safe mesh.
