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
# # Fig. D.3 — full and reduced models at $W_{ob}$ = 220 kN, 60 rpm
#
# Appendix D checks the modal reduction used for the maps and the Monte Carlo runs: the
# reduced model keeps the first 500 modes (lateral in both planes, torsional, and the
# torsional rigid-body mode) of the simplified model and is integrated with a 40 times
# larger time step (1e-2 s instead of 2.5e-4 s). It is compared with the *complete*
# full model (every DOF, geometric nonlinear forces included), both with Rayleigh
# damping. For this condition, $\Omega$ = 60 rpm = 1 Hz, the dissertation sees the runs
# separate after the string hits the wall (as the complete and simplified models do in
# Fig. 5.7), while both still show the same phenomena.
#
# Panel (a) shows the radial displacement $r = \sqrt{v^2 + w^2}$ at the observation
# node (middle of the last BHA section) with a zoom, panel (b) the bit speed, both over
# the time span the two runs share.
#
# Input: `full/c220_60_complete.npz`, `full/c220_60_simplified.npz` and
# `time_histories_reduced.npz`.
#
# Reading the runs, the differences and the drawing are shared with the other two
# figures of appendix D in `drillstring.plots.timehistory`.

# %%
from drillstring import figures
from drillstring.plots import timehistory

figures.style()
ctx = figures.context("fig_d_3_full_vs_reduced_220kN_60rpm")
CASE = "c220_60"
DISSERTATION_ZOOM_S = None  # the text gives no zoom window for this figure

runs = {"complete": timehistory.read_full(ctx, CASE, "complete"),
        "simplified": timehistory.read_full(ctx, CASE, "simplified"),
        "reduced": timehistory.read_reduced(ctx).run(CASE, "rayleigh")}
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
#   second with the `quick` profile). The zoom is centred on the largest difference.
# - *Agreement.* The text expects agreement until the impact and a quantitative
#   divergence after it. Ours: the printed onset time at which the radial displacements
#   first differ by more than 1 % of the clearance, and the maximum differences over the
#   span. If the full run ends before any node touches the wall (no first contact
#   printed for the complete model), the comparison covers only the phase before the
#   impact.
#   The reduced-vs-simplified line isolates the truncation to 500 modes and the larger
#   time step; the complete-vs-simplified line is the effect of the geometric forces
#   (Fig. 5.7 notebook).
# - *Start-up.* The bit torque acts from $t = 0$ on a bit that turns at the top speed,
#   so the bit speed drops sharply in the first hundredths of a second; the reduced model
#   resolves that drop with its 40 times larger step less well. A largest bit-speed
#   difference printed at the first output samples is this start-up offset, not a
#   drift.
# - *Phenomena.* The qualitative check of the text — impact, severe torsional vibration
#   and backward whirl in both models — needs a full run that reaches the impact: compare
#   the printed contact flags and whirl frequencies of the two runs, which cover the last
#   20 % of each run's own length.
