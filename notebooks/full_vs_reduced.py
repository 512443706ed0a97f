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
# # Full and reduced models (family notebook of Figs. D.1–D.3)
#
# One notebook for the three figures of appendix D, one per drilling case. The member of the
# family is the case (`case`: `c100_80` for Fig. D.1, `c220_40` for Fig. D.2, `c220_60` for
# Fig. D.3) and the dissertation's zoom window where it gives one (`zoom_s`, Fig. D.1 only).
# The workflow passes the member, the three runs to read and the member's prose
# (`notebooks/index.yaml`) in the job (`DRILLSTRING_JOB`); opened without a job, the notebook
# draws its default member, **Fig. D.1 (100 kN, 80 rpm)**, from the default result paths (set
# `DRILLSTRING_FIGURE=fig_d_2_full_vs_reduced_220kN_40rpm` for another member).
#
# Appendix D checks the modal reduction used for the maps and the Monte Carlo runs: the
# reduced model keeps the first 500 modes (lateral in both planes, torsional, and the
# torsional rigid-body mode) of the simplified model and is integrated with a 40 times
# larger time step (1e-2 s instead of 2.5e-4 s). It is compared with the *complete*
# full model (every DOF, geometric nonlinear forces included), both with Rayleigh
# damping.
#
# Panel (a) shows the radial displacement $r = \sqrt{v^2 + w^2}$ at the observation
# node (middle of the last BHA section) with a zoom, panel (b) the bit speed, both over
# the time span the two runs share.
#
# Inputs: `complete` and `simplified`, the case's full runs `full/<case>_complete.npz` and
# `full/<case>_simplified.npz`, and `reduced`, `time_histories_reduced.npz` (only these three:
# each figure reads one case).
#
# Reading the runs, the differences and the drawing live in `drillstring.plots.timehistory`;
# what the dissertation says about each case is the member's text in `notebooks/index.yaml`.

# %%
from IPython.display import display

from drillstring import figures
from drillstring.plots import timehistory

figures.style()
ctx = figures.context(family="full_vs_reduced", default="fig_d_1_full_vs_reduced_100kN_80rpm")
CASE = ctx.member["case"]
# the dissertation's zoom window, used when the common span reaches it; None: centred on the largest difference
DISSERTATION_ZOOM_S = tuple(ctx.member["zoom_s"]) if ctx.member.get("zoom_s") else None
print(ctx.describe())
display(ctx.markdown("title", heading=2), ctx.markdown("intro"))

# %%
runs = {model: timehistory.read_full(ctx, CASE, model, ctx.input(model, f"full/{CASE}_{model}.npz"))
        for model in ("complete", "simplified")}
runs["reduced"] = timehistory.read_reduced(ctx, ctx.input("reduced", "time_histories_reduced.npz")).run(CASE, "rayleigh")
wob_kN, rpm, omega = runs["complete"].wob_kN, runs["complete"].rpm, runs["complete"].omega  # omega in rad/s
print(timehistory.describe_runs(runs))
print(f"W_ob = {wob_kN:g} kN, {rpm:g} rpm; the dissertation runs both models for "
      f"{timehistory.DISSERTATION_DURATION_S:g} s")

# %%
point = timehistory.observation_point(ctx, wob_kN)
print(point)

# %% [markdown]
# ## The common time span and the differences over it
#
# The full run is usually the shorter one. Both store samples on the same output grid;
# the reduced signals are taken at the full run's output instants. Besides the
# comparison of the figure (reduced vs complete, as in the dissertation), the reduced
# model is also compared with the simplified full model, the model it is built from, to
# separate the error of the reduction from the effect of the geometric forces.

# %%
span, t = timehistory.common_span(runs["complete"], runs["reduced"])
common = {name: run.resampled(t) for name, run in runs.items()}
print(f"common span: 0-{span:g} s ({t.size} samples)")

comparisons = {f"{a}_vs_{b}": timehistory.model_differences(t, common[a], common[b], point.clearance, omega,
                                                            detail=True)
               for a, b in (("reduced", "complete"), ("reduced", "simplified"), ("complete", "simplified"))}
print(timehistory.describe_comparisons(comparisons))

# %% [markdown]
# ## Regime indicators
#
# The stored indicators cover the last 20 % of each run, which are different windows
# when the runs have different lengths. For a like-for-like value, the severity index
# is also computed from the recorded bit speeds over the last 20 % of the common span
# (from the output samples, so slightly below the value from every time step). The first
# contact of any node with the wall is read from the recorded maximum of $r/r_c$.

# %%
COMPARED = ("complete", "reduced")  # the two runs of the figure
indicators = timehistory.reduction_indicators({name: runs[name] for name in COMPARED}, common, t, span, omega)
print(timehistory.describe_reduction_indicators(indicators))

# %% [markdown]
# ## The figure

# %%
curves = {name: common[name] for name in COMPARED}
zoom = timehistory.zoom_window(t, curves["reduced"], curves["complete"], span, preferred=DISSERTATION_ZOOM_S)
labels = {"complete": "complete full model (2000 DOF)",
          "reduced": f"reduced model ({runs['reduced'].meta['n_modes']} modes)"}
fig = timehistory.comparison_figure(
    t, curves, labels, clearance=point.clearance, omega=omega, zoom=zoom, time_range=(0.0, span),
    title=f"Complete full model vs reduced model, $W_{{ob}}$ = {wob_kN:g} kN, {rpm:g} rpm (common span {span:g} s)",
    zoom_slack_s=1e-9)

# %%
ctx.save(fig, {
    "case": CASE, "wob_kN": wob_kN, "rpm": rpm, "common_span_s": span,
    "full_duration_s": runs["complete"].duration, "reduced_duration_s": runs["reduced"].duration,
    "clearance_m": point.clearance, "zoom_s": list(zoom),
    **timehistory.curve_data(t, curves), "comparisons": comparisons, "indicators": indicators,
})

# %% [markdown]
# ## Comparison with the dissertation
#
# - *Span.* The dissertation compares 100 s; we compare over the common span printed
#   above, which is the full run's length (shorter than 100 s for cost; a fraction of a
#   second with the `quick` profile). The zoom shows the dissertation's window where the
#   member gives one (`zoom_s`; Fig. D.1: 50–60 s) and the span reaches it; otherwise it is
#   centred on the largest difference.
# - *Start-up.* The bit torque acts from $t = 0$ on a bit that turns at the top speed,
#   so the bit speed drops sharply in the first hundredths of a second; the reduced model
#   resolves that drop with its 40 times larger step less well. A largest bit-speed
#   difference printed at the first output samples is this start-up offset, not a
#   drift.

# %%
display(ctx.markdown("claims"))
