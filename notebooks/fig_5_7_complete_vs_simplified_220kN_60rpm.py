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
# # Fig. 5.7 — complete and simplified models at $W_{ob}$ = 220 kN, 60 rpm
#
# Sec. 5.2 asks whether the geometric nonlinear forces $\mathbf f_K$, $\mathbf f_M$ and
# $\mathbf f_G$ (the terms of Eqs. 3.42–3.44 beyond the unbalance) change the response.
# The *complete* model keeps them, the *simplified* model drops them; both keep the
# unbalance, the wall contact and the bit–rock torque. Both are integrated here with
# every degree of freedom of the simulation mesh (2000 DOF for mesh `4n`), Rayleigh
# damping and the time step of the full model.
#
# This is the third case of Sec. 5.2: a heavy weight on bit at $\Omega$ = 60 rpm = 1 Hz,
# where the dissertation reports severe stick-slip followed, after a few seconds, by an
# impact of the string on the borehole wall and backward whirl. After the impact the
# two models diverge quantitatively, but the text finds them qualitatively alike: both
# show the impact, the severe torsional vibration and the whirl regime.
#
# Panel (a) shows the radial displacement $r = \sqrt{v^2 + w^2}$ of the geometric centre
# at the observation node (the middle node of the last BHA section), with a zoom on a
# short interval; panel (b) the bit speed.
#
# Input: `full/c220_60_simplified.npz` and `full/c220_60_complete.npz` of the workflow
# step `time_history_full`.
#
# Reading the runs, the differences and the drawing are shared with the other two
# figures of Sec. 5.2 in `drillstring.plots.timehistory`.

# %%
import numpy as np

from drillstring import figures
from drillstring.plots import timehistory

figures.style()
ctx = figures.context("fig_5_7_complete_vs_simplified_220kN_60rpm")
CASE = "c220_60"
MODELS = ("simplified", "complete")
runs = {model: timehistory.read_full(ctx, CASE, model) for model in MODELS}
complete = runs["complete"]
wob_kN, rpm, duration, omega = complete.wob_kN, complete.rpm, complete.duration, complete.omega  # omega in rad/s
print(timehistory.describe_full_run(ctx, complete))

# %% [markdown]
# The observation node and its radial clearance $r_c = (D_{hole} - D_o)/2$ come from the
# finite-element model of this profile, not from the result file.

# %%
point = timehistory.observation_point(ctx, wob_kN)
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
differences = timehistory.model_differences(t, complete, runs["simplified"], point.clearance, omega)
print(timehistory.describe_complete_vs_simplified(differences))

# %% [markdown]
# ## Regime indicators of the two runs
#
# The indicators are those of the workflow (Sec. 5.3): severity index $S$ (Eq. 5.2),
# dominant whirl frequency and contact, over the last 20 % of the run; the first
# contact of any node with the wall is read from the recorded maximum of $r/r_c$.

# %%
indicators = timehistory.complete_vs_simplified_indicators(runs)
print(timehistory.describe_complete_vs_simplified_indicators(runs, indicators))

# %% [markdown]
# ## The figure
#
# The zoom is centred on the instant of the largest radial difference. Curves are
# drawn from every stored sample; the JSON file keeps at most about 2000 points per
# curve.

# %%
zoom = timehistory.zoom_window(t, complete, runs["simplified"], duration)
fig = timehistory.comparison_figure(
    t, runs, {m: f"{m} model" for m in MODELS}, clearance=point.clearance, omega=omega, zoom=zoom,
    time_range=(t[0], t[-1]),
    title=f"Complete vs simplified full model, $W_{{ob}}$ = {wob_kN:g} kN, {rpm:g} rpm ({duration:g} s simulated)")

# %%
ctx.save(fig, {
    "case": CASE, "wob_kN": wob_kN, "rpm": rpm, "duration_s": duration,
    "dissertation_duration_s": timehistory.DISSERTATION_DURATION_S, "clearance_m": point.clearance,
    **timehistory.curve_data(t, runs), "zoom_s": list(zoom), **differences, "indicators": indicators,
    "wall_time_s": {m: runs[m].meta["wall_time_s"] for m in MODELS},
})

# %% [markdown]
# ## Comparison with the dissertation
#
# - *Run length.* The dissertation integrates 100 s. A full-DOF run is expensive (the
#   wall times are printed above), so this repository's `paper` profile integrates the
#   full model for a shorter time and the `quick` profile for a fraction of a second; the
#   simulated time is printed at the top and in the figure title. The "last 20 %" of a
#   shorter run is not the dissertation's steady state, so the severity indices above
#   describe the start-up, not the limit cycle. The text classifies the torsional
#   vibration of this case as severe before the impact.
# - *Effect of the geometric forces.* The text expects the runs to agree until the
#   impact and to separate after it. Ours: the printed onset time is the instant at
#   which the radial displacements first differ by more than 1 % of the clearance, and
#   the printed maximum differences cover the whole run. If the run ends before any
#   node touches the wall (no first contact printed), it cannot show the divergence the
#   text describes, only the agreement before it. The reduced-model
#   runs of the Fig. 5.13 notebook are longer and report whether, and when, this case
#   reaches the wall.
# - *Cost.* The text adopts the simplified model because the geometric forces are
#   expensive; the printed wall-time ratio quantifies that for our implementation
#   (it is the wall time recorded by each run, so other jobs sharing the machine at the
#   time distort it).
