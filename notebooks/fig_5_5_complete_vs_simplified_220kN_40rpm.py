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
# # Fig. 5.5 — complete and simplified models at $W_{ob}$ = 220 kN, 40 rpm
#
# Sec. 5.2 asks whether the geometric nonlinear forces $\mathbf f_K$, $\mathbf f_M$ and
# $\mathbf f_G$ (the terms of Eqs. 3.42–3.44 beyond the unbalance) change the response.
# The *complete* model keeps them, the *simplified* model drops them; both keep the
# unbalance, the wall contact and the bit–rock torque. Both are integrated here with
# every degree of freedom of the simulation mesh (2000 DOF for mesh `4n`), Rayleigh
# damping and the time step of the full model.
#
# This is the first of the three cases of Sec. 5.2: a heavy weight on bit at a low top
# speed, $\Omega$ = 40 rpm = 0.67 Hz, where the dissertation reports severe stick-slip
# with forward whirl and no noticeable effect of the geometric forces.
#
# Panel (a) shows the radial displacement $r = \sqrt{v^2 + w^2}$ of the geometric centre
# at the observation node (the middle node of the last BHA section), with a zoom on a
# short interval; panel (b) the bit speed.
#
# Input: `full/c220_40_simplified.npz` and `full/c220_40_complete.npz` of the workflow
# step `time_history_full`.
#
# Reading the runs, the differences and the drawing are shared with the other two
# figures of Sec. 5.2 in `drillstring.plots.timehistory`.

# %%
import numpy as np

from drillstring import figures
from drillstring.plots import timehistory

figures.style()
ctx = figures.context("fig_5_5_complete_vs_simplified_220kN_40rpm")
CASE = "c220_40"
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
#   describe the start-up, not the limit cycle: the text classifies this case as severe
#   ($S > 0.8$); a run too short to complete a stick-slip cycle cannot reach that value.
# - *Effect of the geometric forces.* The text finds no sensible difference between the
#   two models for this case. Ours is measured by the printed maximum differences of the
#   radial displacement (relative to the clearance) and of the bit speed (relative to
#   $\Omega$): as long as no impact occurs they stay small and the curves of panel (a)
#   lie on top of each other, which is the dissertation's conclusion. An onset time
#   printed above marks where the two runs separate.
# - *Cost.* The text adopts the simplified model because the geometric forces are
#   expensive; the printed wall-time ratio quantifies that for our implementation
#   (it is the wall time recorded by each run, so other jobs sharing the machine at the
#   time distort it).
