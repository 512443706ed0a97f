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
# Reading the runs and the differences are functions of `drillstring.history_analysis`, the
# drawing is `drillstring.plots.timehistory`;
# what the dissertation says about each case is the member's text in `notebooks/index.yaml`.

# %%
from IPython.display import display

from drillstring import figures, history_analysis
from drillstring.plots import timehistory

figures.style()
ctx = figures.context(family="full_vs_reduced", default="fig_d_1_full_vs_reduced_100kN_80rpm")
CASE = ctx.member["case"]
# the dissertation's zoom window, used when the common span reaches it; None: centred on the largest difference
DISSERTATION_ZOOM_S = tuple(ctx.member["zoom_s"]) if ctx.member.get("zoom_s") else None
print(ctx.describe())
display(ctx.markdown("title", heading=2), ctx.markdown("intro"))

# %%
runs = {model: history_analysis.read_full(ctx, CASE, model, ctx.input(model, f"full/{CASE}_{model}"))
        for model in ("complete", "simplified")}
runs["reduced"] = history_analysis.read_reduced(ctx, ctx.input("reduced", "reduced")).run(CASE, "rayleigh")
wob_kN, rpm, omega = runs["complete"].wob_kN, runs["complete"].rpm, runs["complete"].omega  # omega in rad/s
for name, run in runs.items():
    size = (f", {run.meta['n_modes']} modes" if "n_modes" in run.meta else
            f", {run.meta['dof']} DOF, wall {run.meta['wall_time_s']:.1f} s")
    print(f"{name:10s} {run.t[-1]:6.2f} s simulated, dt = {run.meta['dt']:g} s, output every "
          f"{run.t[1] - run.t[0]:g} s" + size)
print(f"W_ob = {wob_kN:g} kN, {rpm:g} rpm; the dissertation runs both models for "
      f"{history_analysis.DISSERTATION_DURATION_S:g} s")

# %%
point = history_analysis.observation_point(ctx, wob_kN)
print(point)

# %% [markdown]
# ## The common time span and the differences over it
#
# With the `quick` profile the full run is the shorter one. Both store samples on the same output grid;
# the reduced signals are taken at the full run's output instants. Besides the
# comparison of the figure (reduced vs complete, as in the dissertation), the reduced
# model is also compared with the simplified full model, the model it is built from, to
# separate the error of the reduction from the effect of the geometric forces.

# %%
span, t = history_analysis.common_span(runs["complete"], runs["reduced"])
common = {name: run.resampled(t) for name, run in runs.items()}
print(f"common span: 0-{span:g} s ({t.size} samples)")

comparisons = {f"{a}_vs_{b}": history_analysis.model_differences(t, common[a], common[b], point.clearance, omega,
                                                            detail=True)
               for a, b in (("reduced", "complete"), ("reduced", "simplified"), ("complete", "simplified"))}
for name, d in comparisons.items():
    onset = "never" if d["radial_onset_s"] is None else f"{d['radial_onset_s']:.2f} s"
    print(f"{name:24s} max |dr| = {d['max_radial_difference_mm']:.3g} mm "
          f"({100 * d['max_radial_difference_over_clearance']:.3g} % of r_c), "
          f"rms {d['rms_radial_difference_mm']:.3g} mm; "
          f"max |d bit speed| = {d['max_bit_speed_difference_rad_s']:.3g} rad/s "
          f"({100 * d['max_bit_speed_difference_over_omega']:.3g} % of Omega) "
          f"at t = {d['max_bit_speed_difference_at_s']:.2f} s; "
          f"|dr| > 1 % r_c from {onset}")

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
indicators = history_analysis.reduction_indicators({name: runs[name] for name in COMPARED}, common, t, span, omega,
                                                  ctx.params.analysis["steady_state_fraction"])
for name, ind in indicators.items():
    first = ind["first_contact_any_node_s"]
    print(f"{name:10s} S = {ind['severity_index']:.3f} (own window), "
          f"{ind['severity_index_common_window']:.3f} (last 20 % of the common "
          f"span); whirl {ind['whirl_frequency_hz']:+.3f} Hz; contact {ind['contact']}; "
          f"max r/r_c (any node) {ind['max_radial_over_clearance']:.3f}; first contact of any node "
          f"{'none within the run' if first is None else f'at t = {first:.2f} s'}")

# %% [markdown]
# ## The figure

# %%
curves = {name: common[name] for name in COMPARED}
zoom = history_analysis.zoom_window(t, curves["reduced"], curves["complete"], span, preferred=DISSERTATION_ZOOM_S)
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
    **history_analysis.curve_data(t, curves), "comparisons": comparisons, "indicators": indicators,
})

# %% [markdown]
# ## Comparison with the dissertation
#
# - *Span.* The text gives no run length; we compare over the common span printed
#   above: 100 s with the `paper` and `full` profiles, a fraction of a second with the
#   `quick` profile. The zoom shows the dissertation's window where the
#   member gives one (`zoom_s`; Fig. D.1: 50–60 s) and the span reaches it; otherwise it is
#   centred on the largest difference.
# - *Start-up.* The bit torque acts from $t = 0$ on a bit that turns at the top speed,
#   so the bit speed drops sharply in the first hundredths of a second; the reduced model
#   resolves that drop with its 40 times larger step less well. A largest bit-speed
#   difference printed at the first output samples is this start-up offset, not a
#   drift.

# %%
display(ctx.markdown("claims"))
