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
# # Complete and simplified models (family notebook of Figs. 5.5–5.7)
#
# One notebook for the three figures of Sec. 5.2, one per drilling case. The member of the
# family is the case (`case`: `c220_40` for Fig. 5.5, `c100_80` for Fig. 5.6, `c220_60` for
# Fig. 5.7; `c<W_ob in kN>_<top speed in rpm>`). The workflow passes the member, the two runs
# to read and the member's prose (`notebooks/index.yaml`) in the job (`DRILLSTRING_JOB`);
# opened without a job, the notebook draws its default member, **Fig. 5.5 (220 kN, 40 rpm)**,
# from the default result paths (set
# `DRILLSTRING_FIGURE=fig_5_6_complete_vs_simplified_100kN_80rpm` for another member).
#
# Sec. 5.2 asks whether the geometric nonlinear forces $\mathbf f_K$, $\mathbf f_M$ and
# $\mathbf f_G$ (the terms of Eqs. 3.42–3.44 beyond the unbalance) change the response.
# The *complete* model keeps them, the *simplified* model drops them; both keep the
# unbalance, the wall contact and the bit–rock torque. Both are integrated here with
# every degree of freedom of the simulation mesh (2000 DOF for mesh `4n`), Rayleigh
# damping and the time step of the full model.
#
# Panel (a) shows the radial displacement $r = \sqrt{v^2 + w^2}$ of the geometric centre
# at the observation node (the middle node of the last BHA section), with a zoom on a
# short interval; panel (b) the bit speed.
#
# Inputs: `simplified` and `complete`, the case's two runs `full/<case>_simplified.npz` and
# `full/<case>_complete.npz` of the workflow step `time_history_full` (only these two: each
# figure reads one case).
#
# Reading the runs and the differences are functions of `drillstring.history_analysis`, the
# drawing is `drillstring.plots.timehistory`;
# what the dissertation says about each case is the member's text in `notebooks/index.yaml`.

# %%
import numpy as np
from IPython.display import display

from drillstring import figures, history_analysis
from drillstring.plots import timehistory

figures.style()
ctx = figures.context(family="complete_vs_simplified", default="fig_5_5_complete_vs_simplified_220kN_40rpm")
CASE = ctx.member["case"]
print(ctx.describe())
display(ctx.markdown("title", heading=2), ctx.markdown("intro"))

# %%
MODELS = ("simplified", "complete")
runs = {model: history_analysis.read_full(ctx, CASE, model, ctx.input(model, f"full/{CASE}_{model}"))
        for model in MODELS}
complete = runs["complete"]
wob_kN, rpm, duration, omega = complete.wob_kN, complete.rpm, complete.duration, complete.omega  # omega in rad/s
print(f"profile {ctx.profile_name}: W_ob = {wob_kN:g} kN, {rpm:g} rpm (Omega = {omega:.3f} rad/s = "
      f"{rpm / 60:.2f} Hz), {complete.meta['dof']} DOF, dt = {complete.meta['dt']:g} s")
print(f"simulated time: {duration:g} s (the dissertation integrates {history_analysis.DISSERTATION_DURATION_S:g} s)")

# %% [markdown]
# The observation node and its radial clearance $r_c = (D_{hole} - D_o)/2$ come from the
# finite-element model of this profile, not from the result file.

# %%
point = history_analysis.observation_point(ctx, wob_kN)
print(point)

# %% [markdown]
# ## How far apart are the two models?
#
# Both runs share the output grid, so the differences are taken sample by sample over
# the whole run. The onset time is the first instant at which the radial displacements
# differ by more than 1 % of the clearance.

# %%
t = complete.t
assert np.array_equal(t, runs["simplified"].t), "the two runs must share the output grid"
differences = history_analysis.model_differences(t, complete, runs["simplified"], point.clearance, omega)
d, onset = differences, differences["radial_onset_s"]
print(f"max |r_complete - r_simplified| = {d['max_radial_difference_mm']:.3g} mm "
      f"= {100 * d['max_radial_difference_over_clearance']:.3g} % of r_c")
print(f"max |bit speed difference|      = {d['max_bit_speed_difference_rad_s']:.3g} rad/s "
      f"= {100 * d['max_bit_speed_difference_over_omega']:.3g} % of Omega")
print("radial displacements differ by more than 1 % of r_c from t = "
      + (f"{onset:g} s" if onset is not None else "never (within this run)"))

# %% [markdown]
# ## Regime indicators of the two runs
#
# The indicators are those of the workflow (Sec. 5.3): severity index $S$ (Eq. 5.2),
# dominant whirl frequency and contact, over the last 20 % of the run; the first
# contact of any node with the wall is read from the recorded maximum of $r/r_c$.

# %%
indicators = history_analysis.complete_vs_simplified_indicators(runs)
for model, ind in indicators.items():
    first = ind["first_contact_any_node_s"]
    print(f"{model:10s} S = {ind['severity_index']:.4f} ({'severe' if ind['severe'] else 'not severe'}), "
          f"whirl {ind['whirl_frequency_hz']:+.3f} Hz, contact {ind['contact']}, "
          f"max r/r_c (all nodes) {ind['max_radial_over_clearance']:.3f}, "
          f"wall time {runs[model].meta['wall_time_s']:.1f} s")
    print(f"{'':10s} first contact of any node with the wall: "
          f"{'none within the run' if first is None else f't = {first:.2f} s'}")
print(f"complete / simplified wall time: "
      f"{runs['complete'].meta['wall_time_s'] / runs['simplified'].meta['wall_time_s']:.2f}")

# %% [markdown]
# ## The figure
#
# The zoom is centred on the instant of the largest radial difference. Curves are
# drawn from every stored sample; the JSON file keeps at most about 2000 points per
# curve.

# %%
zoom = history_analysis.zoom_window(t, complete, runs["simplified"], duration)
fig = timehistory.comparison_figure(
    t, runs, {m: f"{m} model" for m in MODELS}, clearance=point.clearance, omega=omega, zoom=zoom,
    time_range=(t[0], t[-1]),
    title=f"Complete vs simplified full model, $W_{{ob}}$ = {wob_kN:g} kN, {rpm:g} rpm ({duration:g} s simulated)")

# %% [markdown]
# ## The registry's verdicts
#
# The claims of `config/claims.yaml` that name this figure, judged by the rules declared there
# before the run: the text, our value and the verdict, as the report shows them.

# %%
verdicts = ctx.claims(**{f"full/{CASE}_{m}": ctx.input(m, f"full/{CASE}_{m}") for m in runs})

# %%
ctx.save(fig, {
    "case": CASE, "wob_kN": wob_kN, "rpm": rpm, "duration_s": duration,
    "dissertation_duration_s": history_analysis.DISSERTATION_DURATION_S, "clearance_m": point.clearance,
    **history_analysis.curve_data(t, runs), "zoom_s": list(zoom), **differences, "indicators": indicators,
    "wall_time_s": {m: runs[m].meta["wall_time_s"] for m in MODELS},
})

# %% [markdown]
# ## Comparison with the dissertation
#
# - *Run length.* The text gives no run length; the `paper` and `full` profiles integrate
#   100 s, the `quick` profile (CI) a fraction of a second. The simulated
#   time is printed at the top and in the figure title. When it is shorter than 100 s, the
#   "last 20 %" is not the dissertation's steady state and the severity indices above
#   describe the start-up, not the limit cycle.

# %%
display(ctx.markdown("claims"))

# %% [markdown]
# - *Cost.* The text adopts the simplified model because the geometric forces are
#   expensive; the printed wall-time ratio quantifies that for our implementation
#   (it is the wall time recorded by each run, so other jobs sharing the machine at the
#   time distort it).
