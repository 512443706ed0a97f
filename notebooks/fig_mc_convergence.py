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
# # Monte Carlo convergence of the probability maps (Sec. 5.4)
#
# Sec. 5.4 states that every stochastic analysis was run with the Monte Carlo method and
# a quadratic-mean convergence criterion on the radial displacement, but shows no figure
# of it. This notebook draws that criterion for a few points of the probability maps
# (Figs. 5.22-5.24). For run $k$ at one point, let $r_k(t) = \sqrt{v^2 + w^2}$ be the
# radial displacement at the observation node and $\rho_k$ its RMS over the steady window
# (last 20 % of the run). The quadratic mean after $n$ runs is
#
# $$Q_n = \Big(\frac{1}{n}\sum_{k=1}^{n} \rho_k^2\Big)^{1/2}
#       = \Big(\frac{1}{n}\sum_{k=1}^{n} \frac{1}{T}\int_{\rm steady} r_k^2\,dt\Big)^{1/2},$$
#
# the root of the mean square of the radial displacement over time and runs; the Monte
# Carlo estimate has converged when $Q_n$ stops changing, so the lower panels show the
# relative change $|Q_n - Q_{n-1}| / Q_n$. One line per lateral damping law.
#
# Inputs: `pmap_<law>`, the `probability/pmap_<law>.nc` of each law of the profile (per-run `sample_radial_rms`);
# the points are the profile's `probability_maps.convergence_points`, each moved to the
# nearest point of the map grid.

# %%
import numpy as np
import matplotlib.pyplot as plt
import xarray as xr

from drillstring import figures
from drillstring.damping import MODELS
from drillstring.plots import DAMPING_LABELS

figures.style()
ctx = figures.context("fig_mc_convergence")
laws = [d for d in MODELS if d in ctx.profile["probability_maps"]["damping_models"]]
maps = {}
for d in laws:
    with xr.open_dataset(ctx.input(f"pmap_{d}", f"pmap_{d}"), engine="h5netcdf") as ds:
        maps[d] = ds.sel(damping=d).load()
first = maps[laws[0]]
wob, rpm = first["wob"].values, first["rpm"].values
N = int(first.attrs["samples"])
requested = [tuple(float(v) for v in p) for p in ctx.profile["probability_maps"]["convergence_points"]]
points = []
for w_req, r_req in requested:
    i, j = int(np.argmin(np.abs(wob - w_req))), int(np.argmin(np.abs(rpm - r_req)))
    if (i, j) not in points:
        points.append((i, j))
    if wob[i] != w_req or rpm[j] != r_req:
        print(f"requested ({w_req:g} kN, {r_req:g} rpm) is not on the grid; using ({wob[i]:g} kN, {rpm[j]:g} rpm)")
print(f"profile {ctx.profile_name}: N = {N} runs per point, {float(first.attrs['duration_s']):g} s each, "
      f"delta = {float(first.attrs['dispersion']):g}; points " + ", ".join(f"({wob[i]:g} kN, {rpm[j]:g} rpm)"
                                                                      for i, j in points))

# %% [markdown]
# ## The running quadratic mean
#
# Diverged runs have no RMS (NaN) and are skipped, so $n$ counts valid runs. With the
# per-run RMS values we also give their coefficient of variation: the relative change of
# $Q_n$ behaves like $\mathrm{CV}(\rho^2)/(2n)$, so a small spread of the runs means a
# fast convergence.

# %%
REFERENCE_CHANGE = 1e-2  # a display reference only: the workflow runs a fixed N per point, no stop rule


def running_quadratic_mean(rms):
    """Q_n over the valid runs, in run order, and the relative change |Q_n - Q_{n-1}| / Q_n (NaN for n = 1)."""
    rms = np.asarray(rms, dtype=float)
    rms = rms[np.isfinite(rms)]
    if rms.size == 0:
        return rms, rms
    q = np.sqrt(np.cumsum(rms**2) / np.arange(1, rms.size + 1))
    change = np.full(q.size, np.nan)
    change[1:] = np.abs(np.diff(q)) / q[1:]
    return q, change


curves = {}
for i, j in points:
    key = f"{wob[i]:g}kN_{rpm[j]:g}rpm"
    curves[key] = {}
    for d in laws:
        rms = maps[d]["sample_radial_rms"].values[i, j]
        q, change = running_quadratic_mean(rms)
        finite = rms[np.isfinite(rms)]
        below = np.flatnonzero(~(change[1:] < REFERENCE_CHANGE)) if change.size > 1 else np.array([0])
        settled = int(below[-1] + 3) if below.size else 2  # first n after which the change stays below the reference
        curves[key][d] = {
            "n": np.arange(1, q.size + 1), "quadratic_mean_mm": 1e3 * q, "relative_change": change,
            "run_rms_mm": 1e3 * finite, "valid_runs": int(finite.size),
            "cv_of_run_rms": float(np.std(finite, ddof=1) / np.mean(finite)) if finite.size > 1 else float("nan"),
            "final_relative_change": float(change[-1]) if change.size > 1 else float("nan"),
            "n_settled_below_reference": settled if settled <= q.size else None,
            "p_severe": float(maps[d]["p_severe"].values[i, j]), "p_backward": float(maps[d]["p_backward"].values[i, j]),
        }
        c = curves[key][d]
        print(f"({wob[i]:g} kN, {rpm[j]:g} rpm) {d:10s}: {c['valid_runs']} valid runs, Q_N = "
              f"{c['quadratic_mean_mm'][-1] if q.size else float('nan'):.3f} mm, run RMS CV {100 * c['cv_of_run_rms']:.2f} %, "
              f"last relative change {c['final_relative_change']:.2e}; stays below {REFERENCE_CHANGE:g} from n = "
              f"{c['n_settled_below_reference']}; P(severe) {c['p_severe']:.2f}, P(backward) {c['p_backward']:.2f}")

# %% [markdown]
# ## The figure
#
# Upper row: $Q_n$ (lines) and the RMS of each run (dots) for each point; lower row: the
# relative change of $Q_n$, with the 1 % reference line.

# %%
colours = {d: c for d, c in zip(MODELS, ["C0", "C1", "C2"])}
fig, axes = plt.subplots(2, len(points), figsize=(max(4.6 * len(points), 6.0), 6.4), sharex=True, squeeze=False,
                         gridspec_kw={"height_ratios": [1.3, 1.0]})
for col, (i, j) in enumerate(points):
    key = f"{wob[i]:g}kN_{rpm[j]:g}rpm"
    ax, ax_c = axes[0, col], axes[1, col]
    for d in laws:
        c = curves[key][d]
        ax.plot(c["n"], c["quadratic_mean_mm"], "-", color=colours[d], label=DAMPING_LABELS[d])
        ax.plot(c["n"], c["run_rms_mm"], ".", color=colours[d], alpha=0.5, ms=5)
        ok = np.isfinite(c["relative_change"]) & (c["relative_change"] > 0)
        ax_c.semilogy(c["n"][ok], c["relative_change"][ok], "o-", color=colours[d], ms=3, lw=1.0)
    ax_c.axhline(REFERENCE_CHANGE, color="k", ls="--", lw=0.9, label=f"{100 * REFERENCE_CHANGE:g} % reference")
    ax.set_title(f"W$_{{ob}}$ = {wob[i]:g} kN, $\\Omega$ = {rpm[j]:g} rpm")
    ax.set_ylabel("radial RMS at the observation node (mm)")
    ax_c.set_ylabel(r"$|Q_n - Q_{n-1}| / Q_n$ (-)")
    ax_c.set_xlabel("number of runs $n$ (-)")
    ax_c.set_xlim(0.5, N + 0.5)
    ax_c.xaxis.set_major_locator(plt.MaxNLocator(integer=True))
axes[0, 0].legend(loc="best", fontsize=8)
axes[1, 0].legend(loc="upper right", fontsize=8)
figures.label_panels(axes[0])
fig.suptitle(f"Quadratic-mean convergence of the steady radial displacement: N = {N} runs per point, "
             f"$\\delta$ = {float(first.attrs['dispersion']):g} ({ctx.profile_name} profile)", fontsize=10)
fig.tight_layout()

# %%
def thin(a, n=2000):
    a = np.asarray(a, dtype=float)
    return a if a.size <= n else a[np.linspace(0, a.size - 1, n).astype(int)]


data = {"samples": N, "reference_relative_change": REFERENCE_CHANGE,
        "points": [[float(wob[i]), float(rpm[j])] for i, j in points], "requested_points": [list(p) for p in requested]}
for key, per_law in curves.items():
    for d, c in per_law.items():
        for k in ("quadratic_mean_mm", "relative_change", "run_rms_mm"):
            data[f"{key}/{d}/{k}"] = [None if not np.isfinite(v) else float(v) for v in thin(c[k])]
        data[f"{key}/{d}/summary"] = {k: c[k] for k in ("valid_runs", "cv_of_run_rms", "final_relative_change",
                                                       "n_settled_below_reference", "p_severe", "p_backward")}
ctx.save(fig, data)

# %% [markdown]
# ## Discussion
#
# - *What the dissertation says.* Only that the quadratic-mean criterion on the radial
#   displacement was used; it gives neither a tolerance nor the number of runs it led to.
#   docs/model_notes.md §2 sets 50 runs per point, which the `paper` and `full` profiles use, and
#   the workflow runs a fixed number of runs per point rather than stopping on the
#   criterion. The 1 % line is therefore a reference for the eye, not a rule applied.
# - *What the curves show.* The runs at one point differ only through the random lateral
#   damping, so their steady radial RMS values are close to each other (printed CV of the
#   run RMS) and $Q_n$ settles after very few runs wherever the regime does not change from
#   run to run. This criterion converges much faster than the probabilities themselves: a
#   share estimated from $N$ runs keeps a 95 % Wilson half-width of order $1/\sqrt{N}$
#   (printed in the notebooks of Figs. 5.22-5.24), whatever $Q_n$ does. A converged
#   quadratic mean is necessary, not sufficient, for a converged probability map. Points
#   where the runs split between regimes (a mixed cell of the maps) have the widest
#   spread of the RMS and converge last.
# - *The quick profile* has 4 runs of 5 s per point; its steady window (1 s) is shorter
#   than one torsional period (about 6 s), so these curves check the machinery, not the
#   physics.
