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
# # Probability maps (family notebook of Figs. 5.22–5.24)
#
# One notebook for the three probability maps of Sec. 5.4.3, one per lateral damping law of
# chapter 4, around which the damping is made random. The member of the family is the law
# (`damping`: `rayleigh` for Fig. 5.22, `adapted` for Fig. 5.23, `polynomial` for Fig. 5.24).
# The workflow passes the member, the file to read and the member's prose
# (`notebooks/index.yaml`) in the job (`DRILLSTRING_JOB`); opened without a job, the notebook
# draws its default member, **Fig. 5.22 (Rayleigh)**, from the default result paths (set
# `DRILLSTRING_FIGURE=fig_5_23_probability_adapted` for another member).
#
# Sec. 5.4.3 turns the dynamic maps of Sec. 5.3.3 into probability maps. At every point
# of a grid of weights on bit $W_{ob}$ and top-drive speeds $\Omega$ the reduced model
# (500 modes) is run $N$ times from the same initial state, each time with its own random
# lateral damping $\hat{\mathbf C} = \mathbf L^T \mathbf G \mathbf L$ (Eq. 4.20, dispersion
# $\delta$ = 0.3) built on the member's law, and each run is classified from its steady window (last
# 20 %): severe torsional vibration when $S > 0.8$ (Eq. 5.2), backward whirl when the
# dominant whirl frequency at the observation node is negative (Eq. 5.3). Panel (a) is the
# share of severe runs, panel (b) the share of backward-whirl runs; runs that diverged
# are left out of $N$.
#
# Which random damping each run gets is a choice the text leaves open. The workflow's default
# (`probability_maps.germs: shared`) gives run $k$ the same germ $\mathbf G_k$ at every point of
# the map: run $k$ is one drill string with an uncertain damping, driven at every $(W_{ob}, \Omega)$.
# Its matrix still changes with $W_{ob}$, through the modes of the prestressed string, but not
# with the speed. Each point's $N$ runs remain $N$ independent draws of the ensemble, so each
# share keeps its distribution and its Wilson interval. What changes is that neighbouring
# points share their runs: their differences come from the dynamics and not from new draws
# (common random numbers), and a map's sampling errors are correlated along its rows and
# columns. `germs: per_point` draws a fresh germ for every point and run, as before. The numbers in the cells are $N$. With a few tens of runs a share is
# itself uncertain, so the small panels (c) and (d) give the half-width of its 95 % Wilson
# score interval.
#
# Input: `pmap`, the probability map of the member's law, `probability/pmap_<damping>.nc`
# (`drillstring.maps.run_probability_shard` and the workflow's gather).
#
# The map is read by `drillstring.results.ProbabilityMap`, the statistics are functions of
# `drillstring.probability_analysis` (the manuscript
# takes its probability-map numbers from the same functions), the drawing is
# `drillstring.plots.maps`; what the dissertation says about each law's map is the member's
# text in `notebooks/index.yaml`.

# %%
from IPython.display import display

from drillstring import figures, probability_analysis, results
from drillstring.map_analysis import SPEED_BANDS
from drillstring.plots import DAMPING_LABELS, maps

figures.style()
ctx = figures.context(family="probability_map", default="fig_5_22_probability_rayleigh")
DAMPING = ctx.member["damping"]
print(ctx.describe())
display(ctx.markdown("title", heading=2))

# %%
pmap = results.read_probability_map(ctx, DAMPING, ctx.input("pmap", f"pmap_{DAMPING}"))
wob, rpm, N = pmap.wob, pmap.rpm, pmap.samples
print(f"profile {ctx.profile_name}: {DAMPING_LABELS[DAMPING]}, delta = {pmap.dispersion:g}, {pmap.grid_text}, "
      f"N = {N} samples per point (the paper profile: 50, the number of the authors' code), {pmap.duration:g} s per run (the text gives no duration; the paper profile runs 100 s); "
      f"{int(pmap.diverged.sum())} of {int(N * wob.size * rpm.size)} runs diverged")

# %% [markdown]
# ## Checks of the stored shares and intervals
#
# The shares must equal count / valid runs, and the Wilson bounds must be those of
# `drillstring.stochastic.wilson_interval`; the half-width of the interval is what a
# reader should keep in mind when comparing two cells.

# %%
for q, c in pmap.interval_checks().items():  # probability_analysis.interval_checks of P(severe), P(backward)
    print(f"P({q}): shares consistent with the counts: {c['shares_consistent']}; Wilson bounds reproduced: "
          f"{c['bounds_reproduced']}; half-width {c['half_width_min']:.3f}-{c['half_width_max']:.3f}")
limits = probability_analysis.wilson_limits(N)
print(f"with N = {N}: a share of 0 or 1 has the interval [0, {limits['upper_bound_at_share_0']:.3f}] or "
      f"[{limits['lower_bound_at_share_1']:.3f}, 1]; a share of 0.5 has half-width "
      f"{limits['half_width_at_share_half']:.3f} "
      f"(50 samples would give {limits['half_width_at_share_half_of_50_runs']:.3f})")

# %% [markdown]
# ## Map statistics
#
# *Never* / *always* / *mixed*: points where no run, every run, or only some runs show the
# phenomenon; the mixed points are where the random damping decides. The *stick-slip
# corner* is, as in the dynamic maps (Figs. 5.14-5.16, `map.py`), the quarter of the grid with the
# heavier weights on bit and the slower speeds ($W_{ob}$ at or above the grid median,
# $\Omega$ at or below it). The per-run arrays also tell how much the random damping moves
# the indices at one point (spread of $S$ and of the steady radial RMS over the runs) and
# whether severe runs and backward-whirl runs go together.

# %%
s = pmap.summary  # probability_analysis.probability_map_statistics of the shares and the per-run arrays
for q in ("severe", "backward"):
    c = s[q]
    print(f"P({q}): never at {c['never']}, always at {c['always']}, mixed at {c['mixed']} of "
          f"{s['points']} points ({c['unknown']} without a valid run)")
print("\n".join([
    f"mean P(severe) in the stick-slip corner {s['mean_p_severe_in_corner']:.2f}, outside "
    f"{s['mean_p_severe_outside_corner']:.2f}; share of always-severe points in the corner "
    f"{s['share_of_always_severe_points_in_corner']:.2f}",
    f"mean P(backward) where some run touches the wall {s['mean_p_backward_with_contact']:.2f}, "
    f"where none does {s['mean_p_backward_without_contact']:.2f}",
    f"per run: P(backward | severe) {s['p_backward_given_severe_run']:.2f}, "
    f"P(backward | not severe) {s['p_backward_given_not_severe_run']:.2f}; outside the corner "
    f"P(severe | contact) {s['p_severe_given_contact_run_outside_corner']:.2f}, "
    f"P(severe | no contact) {s['p_severe_given_no_contact_run_outside_corner']:.2f}",
    f"spread of S over the runs of a point: median {s['median_spread_of_S_over_runs']:.3g}, "
    f"largest {s['largest_spread_of_S_over_runs']:.3g}; coefficient of variation of the steady radial RMS: "
    f"median {100 * s['median_cv_of_radial_rms']:.2f} %",
]))

# %% [markdown]
# The map as characters, heaviest $W_{ob}$ on top like the figure: per point
# `P(severe)/P(backward)` in tenths (`0`-`9`, `X` for 1), `--` where no run is valid.

# %%
print("W_ob (kN) | top speed " + " ".join(f"{r:g}" for r in rpm) + " rpm")
for i in range(wob.size - 1, -1, -1):  # probability_analysis.probability_text_map, heaviest W_ob first
    print(f"{wob[i]:9g} | {pmap.text_map[i]}")

# %% [markdown]
# ## Against the Rayleigh map (Figs. 5.23 and 5.24)
#
# For a member with a `reference` (the Rayleigh map of Fig. 5.22): the never / always / mixed
# counts of both laws, and the mean probabilities per speed band (40-70, 75-105 and 110-140 rpm) of
# severe torsion, of backward whirl and of severe torsion *with* wall contact in the same run (the
# impact-driven severe torsion the text describes), as the registry's claims read them
# (`pmap_stat` of `drillstring.claim_quantities`). Fig. 5.22 is the reference itself and skips this section.

# %%
REFERENCE = ctx.member.get("reference")
BANDS = SPEED_BANDS  # rpm: the bands of the damping laws' claims
LAWS = [d for d in (DAMPING, REFERENCE) if d]
claim_files = {**{f"pmap_{d}": ctx.input(f"pmap_{d}", f"pmap_{d}") for d in ctx.roles("pmap_")},
               **{f"map_{d}": ctx.input(f"map_{d}", f"map_{d}") for d in ctx.roles("map_")}}
comparison = {}
if REFERENCE is not None:
    reference = results.read_probability_map(ctx, REFERENCE, ctx.input("reference", f"pmap_{REFERENCE}"))
    for q in ("severe", "backward"):
        print(f"P({q}): " + "; ".join(f"{law} never {m.summary[q]['never']}, always {m.summary[q]['always']}, "
                                       f"mixed {m.summary[q]['mixed']}" for law, m in ((DAMPING, pmap),
                                                                                       (REFERENCE, reference))))
    comparison = results.probability_band_means(claim_files, ctx.params, LAWS, BANDS)
    for field, rows in comparison.items():
        print(f"mean {field} per speed band: " + "; ".join(
            f"{law} " + ", ".join("n/a" if v is None else f"{v:.3f}" for v in rows[law]) for law in LAWS))
else:
    print(f"{DAMPING}: the reference map itself")

# %% [markdown]
# ## The figure

# %%
fig = maps.draw_probability_map(pmap)

# %% [markdown]
# ## The registry's verdicts
#
# The claims of `config/claims.yaml` that name this figure, judged by the rules declared there
# before the run: the text, our value and the verdict, as the report shows them.

# %%
verdicts = ctx.claims(**claim_files)

# %%
ctx.save(fig, {**pmap.figure_data(), "band_means": comparison})

# %% [markdown]
# ## Comparison with the dissertation

# %%
display(ctx.markdown("claims"))
