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
# # Identification of the stabilizers
#
# The stabilizers enter the model as linear lateral springs of stiffness $k_{bw}$ (the "wall
# stiffness" of Sec. 3), but the dissertation states neither where they sit nor how stiff they
# are. These two open values decide which BHA spans can reach the wall under the unbalance, and
# so where the resonance lines of the dynamic maps fall. We do not tune them point by point.
# Instead a fixed set of candidates, written down in `config/identification.yaml` before any run,
# is integrated through the drilling conditions whose regimes the dissertation describes, and
# every candidate is scored claim by claim:
#
# | claim | condition | what the dissertation reports |
# |---|---|---|
# | `c100_80` | 100 kN, 80 rpm | $S \approx 0$, forward whirl, the observation node away from the wall |
# | `c220_40` | 220 kN, 40 rpm | severe stick-slip, $S = 1.328$ (we accept 20 %) |
# | `c220_40_forward` | 220 kN, 40 rpm | forward whirl |
# | `c160_105` | 160 kN, 105 rpm | $S = 0.634$ (moderate), backward whirl, permanent contact |
# | `c220_60` | 220 kN, 60 rpm | stick-slip with impact and backward whirl |
# | `map_contact` | coarse Rayleigh map | contact at a minority of points (we accept up to 40 %) |
# | `map_severe_zone` | coarse Rayleigh map | severe points only in the heavy-$W_{ob}$ / slow-speed quarter |
#
# Every run is the reduced model (500 modes, Rayleigh damping) started from rest, the start the
# rest of the workflow uses. The candidate that passes most claims wins; a tie goes to the
# smaller summed relative error of the two severity indices the text prints.
#
# Input: `identification.json` of the workflow step `identification`.

# %%
import json

import matplotlib.pyplot as plt
import numpy as np

from drillstring import figures
from drillstring.identification import CLAIMS

figures.style()
ctx = figures.context("identification")
study = json.loads(ctx.input("identification", "identification.json").read_text())
runs = {r["candidate"]: r for r in study["runs"]}
ranking = study["ranking"]
duration = next(iter(runs.values()))["duration_s"]
print(f"profile {ctx.profile_name}: {len(runs)} candidates, runs of {duration:g} s "
      f"(the dissertation: 100 s); coarse map {runs[ranking[0]['candidate']]['map_wob']} kN x "
      f"{runs[ranking[0]['candidate']]['map_rpm']} rpm")

# %% [markdown]
# ## The candidates
#
# A layout is the four section junctions, optionally with stabilizers at most 30 m apart inside
# some BHA sections; each layout is combined with four stiffnesses, from the contact stiffness
# $k_s$ of Table 5.1 to the borehole-wall stiffness of the authors' lumped code. A near-bit
# stabilizer is not a candidate: the bit is pinned laterally in this model, so a spring next to
# it changes nothing.

# %%
for c, r in runs.items():
    print(f"{c:>14}: {len(r['positions']):2d} stabilizers, k = {r['stiffness']:.0e} N/m, status {r['status']}")

# %% [markdown]
# ## Scores
#
# One row per candidate, best first: which claims pass, and the numbers behind them.

# %%
def fmt(v):
    return "yes" if v is True else "no" if v is False else f"{v:.3g}" if isinstance(v, float) else str(v)


for row in ranking:
    cl = row["claims"]
    print(f"{row['candidate']:>14}  passed {row['passed']}/{len(CLAIMS)}  "
          f"S(220,40) = {fmt(cl['c220_40'].get('S'))}  S(160,105) = {fmt(cl['c160_105'].get('S'))}  "
          f"S(100,80) = {fmt(cl['c100_80'].get('S'))}  S(220,60) = {fmt(cl['c220_60'].get('S'))}  "
          f"map contact {fmt(cl['map_contact'].get('contact_fraction'))}")
    for name in CLAIMS:
        c = cl[name]
        detail = ", ".join(f"{k} = {fmt(v)}" for k, v in c.items() if k != "pass")
        print(f"{'':>16}{name:<17} {'pass' if c['pass'] else 'fail'}   {detail}")

# %% [markdown]
# ## A linear check of the contact
#
# For every point the study also records the steady orbit of the linear model under the unbalance
# alone (no wall, no bit torque, no start-up). Where the simulation touches the wall but this orbit
# stays inside the clearance, the wall was reached through the start-up transient or the stick-slip,
# and the contact then persisted through friction-driven backward whirl.

# %%
for c, r in runs.items():
    pts = r["points"].values()
    if not pts or "linear_max_radial_over_clearance" not in next(iter(pts)):
        continue
    sim = np.array([p["contact"] for p in pts], bool)
    lin = np.array([p["linear_max_radial_over_clearance"] > 1 for p in pts], bool)
    print(f"{c:>14}: contact in {sim.sum():2d}/{sim.size} runs; the linear steady orbit reaches the wall at "
          f"{lin.sum():2d}; contact without a linear reason at {int((sim & ~lin).sum()):2d}")

# %%
names = [r["candidate"] for r in ranking]
grid = np.array([[r["claims"][c]["pass"] for c in CLAIMS] for r in ranking], dtype=float)
S_4 = np.array([r["claims"]["c220_40"].get("S", np.nan) for r in ranking], dtype=float)
S_3 = np.array([r["claims"]["c160_105"].get("S", np.nan) for r in ranking], dtype=float)

fig, (ax, bx) = plt.subplots(1, 2, figsize=(11.0, 0.35 * len(names) + 2.2), gridspec_kw={"width_ratios": [1.4, 1]})
ax.imshow(grid, cmap="RdYlGn", vmin=0, vmax=1, aspect="auto")
ax.set_xticks(range(len(CLAIMS)), CLAIMS, rotation=35, ha="right")
ax.set_yticks(range(len(names)), [f"{n} ({int(g.sum())})" for n, g in zip(names, grid)])
ax.grid(False)
ax.set_title("claims passed (green), best candidate on top")
y = np.arange(len(names))
bx.axvline(1.328, color="C0", ls="--", lw=1)
bx.axvline(0.634, color="C1", ls="--", lw=1)
bx.axvline(0.8, color="k", lw=0.8, alpha=0.5)
bx.plot(S_4, y, "o", color="C0", label="220 kN, 40 rpm (text: 1.328)")
bx.plot(S_3, y, "s", color="C1", label="160 kN, 105 rpm (text: 0.634)")
bx.set_yticks(y, [""] * len(y))
bx.set_ylim(len(y) - 0.5, -0.5)
bx.set_xlabel("severity index S")
bx.legend(loc="lower right")
figures.label_panels([ax, bx])
fig.tight_layout()

# %% [markdown]
# ## The choice
#
# The best candidate of this study is the default of `config/model.yaml` (its source note names
# this study); the former default, the four junctions at $k_{bw}$ = 1e6 N/m, stays runnable as
# `config/variants/stabilizers_k1e6.yaml`. The cell below says whether the model file still
# holds the winner, so a change of the study or of the model that moves the winner is visible.

# %%
best = study["best"]
print(f"best candidate: {best} ({ranking[0]['passed']}/{len(CLAIMS)} claims)")
print(f"config/model.yaml holds: {study['model_default'] or 'no candidate of this study'}")
if study["model_default"] != best:
    print("NOTE: the model file's stabilizers are not the best candidate of this run of the study")
failed = [c for c in CLAIMS if not ranking[0]["claims"][c]["pass"]]
print("claims the best candidate does not reproduce:", ", ".join(failed) if failed else "none")

# %% [markdown]
# ## Lever arm of the contact torque
#
# Eq. 3.61 takes the lever arm of the wall force from the mass centre, $\mathbf b = \mathbf R_0 - \mathbf e$.
# With $v, w$ the coordinates of the geometric centre and $\phi$ the rotation about it, the torque
# that does work on $\phi$ is $\mathbf R_0 \times \mathbf f$; the extra $-\mathbf e \times \mathbf f$ is of
# order $e N$, a third of $\mu N R_o$ for the BHA. The reproduction keeps Eq. 3.61
# (`contact.lever_arm: mass_centre`); the same cases and coarse map with the consistent arm
# (`geometric_centre`), run with the stabilizers of the model file, show what the choice changes.

# %%
arms = json.loads(ctx.input("lever_arm", "lever_arm.json").read_text())
lever = {}
for key in next(iter(arms["runs"].values()))["points"]:
    a, b = (arms["runs"][arm]["points"][key] for arm in ("mass_centre", "geometric_centre"))
    lever[key] = (a["severity_index"], b["severity_index"], a["backward_whirl"], b["backward_whirl"],
                  a["contact"], b["contact"])
    print(f"{key:>9} kN/rpm: S {a['severity_index']:.3f} -> {b['severity_index']:.3f}; backward whirl "
          f"{a['backward_whirl']} -> {b['backward_whirl']}; contact {a['contact']} -> {b['contact']}")
for arm, sc in arms["scores"].items():
    print(f"{arm}: {sc['passed']}/{len(CLAIMS)} claims")
changed = sum(1 for v in lever.values() if (v[2] != v[3]) or (v[4] != v[5]) or ((v[0] > 0.8) != (v[1] > 0.8)))
print(f"points whose regime (severe, whirl direction or contact) changes with the lever arm: {changed} of {len(lever)}")

# %%
ctx.save(fig, {
    "candidates": names,
    "claims": list(CLAIMS),
    "passed": grid.sum(axis=1).tolist(),
    "pass_matrix": grid.tolist(),
    "severity_220kN_40rpm": S_4.tolist(),
    "severity_160kN_105rpm": S_3.tolist(),
    "best": best,
    "model_default": study["model_default"],
    "lever_arm_passed": {arm: sc["passed"] for arm, sc in arms["scores"].items()},
    "lever_arm_regime_changes": changed,
})
