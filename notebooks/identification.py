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
# every candidate is judged on the claims of the registry `config/claims.yaml` marked
# `used_for: identification`, with the registry's own rules: the four drilling cases of
# Secs. 5.2-5.3.1 (each as a seeded ensemble, so that a chaotic index is judged on its range) and
# the two claims of the model-1 map (Sec. 5.3.3) on a coarse Rayleigh map.
#
# Every run is the reduced model (500 modes, Rayleigh damping) started from rest, the start the
# rest of the workflow uses. Candidates are ranked by the claims that agree in kind and value,
# then by those that agree in kind. Candidates with equal counts are *tied*: the claims cannot tell
# them apart. The rule `tie_break` of the study file, fixed before the run, picks the model default
# among them; the report names the whole tied set.
#
# Because these claims chose the stabilizers, the report does not count them as independent
# agreement.
#
# Input: `identification.json` of the workflow step `identification`, and `lever_arm.json`.

# %%
import json

import matplotlib.pyplot as plt
import numpy as np

from drillstring import claims, figures
from drillstring.identification import identification_claims

CLAIMS = identification_claims()

figures.style()
ctx = figures.context("identification")
study = json.loads(ctx.input("identification", "identification").read_text())
runs = {r["candidate"]: r for r in study["runs"]}
ranking = study["ranking"]
duration = next(iter(runs.values()))["duration_s"]
print(f"profile {ctx.profile_name}: {len(runs)} candidates, runs of {duration:g} s "
      f"(the text gives no duration; the paper profile runs 100 s); coarse map {runs[ranking[0]['candidate']]['map_wob']} kN x "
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
# ## Verdicts
#
# One block per candidate, best first: the verdict of every claim the study uses, with the
# reason and our value (for a case: the median and range of its ensemble).

# %%
for row in ranking:
    print(f"{row['candidate']:>14}  agrees {row['agrees']}/{len(CLAIMS)}, in kind {row['in_kind']}/{len(CLAIMS)}"
          f"{'  (tied at the top)' if row['candidate'] in study['tied'] else ''}")
    for name in CLAIMS:
        c = row["claims"][name]
        print(f"{'':>16}{name:<20} {c['verdict']:<34} {c.get('ours', '')}  [{c['reason']}]")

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
SCORE = {claims.AGREES: 1.0, claims.KIND_ONLY: 0.5, claims.DIFFERS: 0.0, claims.NOT_COMPUTED: np.nan}
names = [r["candidate"] for r in ranking]
grid = np.array([[SCORE[r["claims"][c]["verdict"]] for c in CLAIMS] for r in ranking], dtype=float)


def ensemble_range(row, case):
    """[min, median, max] of S over the candidate's ensemble at ``case`` (NaN when not run)."""
    value = row["claims"][case].get("value") or {}
    return [value.get(k, np.nan) for k in ("min", "median", "max")]


S = {case: np.array([ensemble_range(r, case) for r in ranking], dtype=float) for case in ("c220_40", "c160_105")}

fig, (ax, bx) = plt.subplots(1, 2, figsize=(11.0, 0.35 * len(names) + 2.2), gridspec_kw={"width_ratios": [1.4, 1]})
ax.imshow(grid, cmap="RdYlGn", vmin=0, vmax=1, aspect="auto")
ax.set_xticks(range(len(CLAIMS)), CLAIMS, rotation=35, ha="right")
ax.set_yticks(range(len(names)), [f"{n} ({r['agrees']}/{r['in_kind']}){' =' if n in study['tied'] else ''}"
                                  for n, r in zip(names, ranking)])
ax.grid(False)
ax.set_title("green: agrees; yellow: in kind only; red: differs\n(agree / in kind); '=' tied at the top")
y = np.arange(len(names))
bx.axvline(ctx.params.analysis["severity_threshold"], color="k", lw=0.8, alpha=0.5)
for k, (case, marker) in enumerate((("c220_40", "o"), ("c160_105", "s"))):
    text = claims.text_value(case)
    lo, med, hi = S[case].T
    bx.axvline(text, color=f"C{k}", ls="--", lw=1)
    bx.errorbar(med, y + 0.15 * (k - 0.5), xerr=[med - lo, hi - med], fmt=marker, color=f"C{k}", capsize=2,
                label=f"{case}: ensemble median and range (text: {text:g})")
bx.set_yticks(y, [""] * len(y))
bx.set_ylim(len(y) - 0.5, -0.5)
bx.set_xlabel("severity index S")
bx.legend(loc="lower center", bbox_to_anchor=(0.5, 1.01), fontsize=8)
figures.label_panels([ax, bx])
fig.tight_layout()

# %% [markdown]
# ## The choice
#
# The candidate the rule picks is the default of `config/model.yaml` (its source note names this
# study); the other tied candidates are equally supported by the claims, and the former default,
# the four junctions at $k_{bw}$ = 1e6 N/m, stays runnable as `config/variants/stabilizers_k1e6.yaml`.
# The cell below says whether the model file still holds the chosen candidate, so a change of the
# study or of the model that moves the choice is visible.

# %%
best = study["best"]
top = next(r for r in ranking if r["candidate"] == best)
print(f"tied at the top ({top['agrees']} agree, {top['in_kind']} in kind of {len(CLAIMS)}): "
      f"{', '.join(study['tied'])}")
print(f"rule {study['tie_break']} picks: {best}")
print(f"config/model.yaml holds: {study['model_default'] or 'no candidate of this study'}")
if study["model_default"] != best:
    print("NOTE: the model file's stabilizers are not the candidate the rule picks in this run of the study")
failed = [c for c in CLAIMS if top["claims"][c]["verdict"] != claims.AGREES]
print("claims the chosen candidate does not fully reproduce:", ", ".join(failed) if failed else "none")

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
arms = json.loads(ctx.input("lever_arm", "lever_arm").read_text())
lever = {}
for key in next(iter(arms["runs"].values()))["points"]:
    a, b = (arms["runs"][arm]["points"][key] for arm in ("mass_centre", "geometric_centre"))
    lever[key] = (a["severity_index"], b["severity_index"], a["backward_whirl"], b["backward_whirl"],
                  a["contact"], b["contact"])
    print(f"{key:>9} kN/rpm: S {a['severity_index']:.3f} -> {b['severity_index']:.3f}; backward whirl "
          f"{a['backward_whirl']} -> {b['backward_whirl']}; contact {a['contact']} -> {b['contact']}")
for arm, sc in arms["scores"].items():
    print(f"{arm}: {sc['agrees']}/{len(CLAIMS)} claims agree, {sc['in_kind']} in kind")
threshold = ctx.params.analysis["severity_threshold"]
changed = sum(1 for v in lever.values()
              if (v[2] != v[3]) or (v[4] != v[5]) or ((v[0] > threshold) != (v[1] > threshold)))
print(f"points whose regime (severe, whirl direction or contact) changes with the lever arm: {changed} of {len(lever)}")

# %%
ctx.save(fig, {
    "candidates": names,
    "claims": list(CLAIMS),
    "agrees": [r["agrees"] for r in ranking],
    "in_kind": [r["in_kind"] for r in ranking],
    "verdict_matrix": grid.tolist(),
    "severity_220kN_40rpm_min_median_max": S["c220_40"].tolist(),
    "severity_160kN_105rpm_min_median_max": S["c160_105"].tolist(),
    "tied": study["tied"],
    "best": best,
    "model_default": study["model_default"],
    "lever_arm_agrees": {arm: sc["agrees"] for arm, sc in arms["scores"].items()},
    "lever_arm_regime_changes": changed,
})
