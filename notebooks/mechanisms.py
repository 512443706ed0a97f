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
# # What drives the contact of the model-1 map: the torsion locked
#
# The text says both mechanisms exist on its maps: "torsional vibrations may lead to impact and
# backward whirl", and "most of the impact regions are associated with some resonance frequency". Our
# map's contact and backward whirl sit mostly at 40-70 rpm, next to the stick-slip zone, not on the
# resonance lines. This notebook separates the two mechanisms with a second computation at every point
# of the Rayleigh map (Fig. 5.14) that has contact or backward whirl: the same point re-run with every
# torsion DOF held at the top drive's rotation (no stick-slip, S = 0), and once more without the wall
# (`drillstring.mechanisms`, workflow step `mechanisms`). The rule, fixed before the run:
#
# - **stick-slip-driven**: neither the contact nor the backward whirl survives the lock;
# - **resonance-driven**: one survives and the linear steady unbalance orbit reaches the clearance;
# - **other**: one survives and the linear orbit stays inside.
#
# The locked run starts two ways. From rest, as the map's runs do, the whole string turns at the top
# speed from the first step: that start is violent (the free runs ramp up through the stick phase), so we
# also start it on the linear steady orbit, where only a resonance can bring it to the wall. Both
# classifications are drawn; the second separates the mechanisms, the first measures how much the
# start-up decides.
#
# Inputs: `mechanisms/mechanisms_rayleigh.json` and the map `maps/map_rayleigh.nc` it re-runs.

# %%
import json

import matplotlib.pyplot as plt
import numpy as np

from drillstring import figures, mechanisms
from drillstring.results import read_dynamic_map

figures.style()
ctx = figures.context("mechanisms")
data = json.loads(ctx.input("mechanisms", "mechanisms").read_text())
the_map = ctx.input("map_rayleigh", "map_rayleigh")  # the map whose points were re-run (checked for its model)
points, classes = data["points"], data["classes"]
print(f"{data['counts']['flagged']} of {data['counts']['points']} points with contact or backward whirl "
      f"({data['counts']['diverged']} diverged); runs of {data['duration_s']:g} s, {data['damping']} damping")

# %% [markdown]
# The claim of Sec. 5.3.3 that the wall itself causes torsion at some points is judged here, on the runs
# without the wall: torsion caused by the impact, not stick-slip that happens to touch.

# %%
verdicts = ctx.claims(mechanisms=ctx.input("mechanisms", "mechanisms"), map_rayleigh=the_map)

# %% [markdown]
# ## Shares per speed band

# %%
RULES = {"bands": "locked from rest", "bands_from_orbit": "locked from the linear orbit"}
for key, label in RULES.items():
    print(label)
    for band, b in data[key].items():
        print(f"  {band} rpm: {b['flagged']} points; " + ", ".join(
            f"{c.replace('_', ' ')} {b[c]['count']} ({100 * b[c]['share']:.0f} %)" for c in classes)
            + f"; stick-slip without the wall {b['no_wall_severe']['count']}")

impact = {band: [p["impact_severity"] for p in points if p["band"] == band and p["impact_severity"] is not None]
          for band in data["bands"]}
for band, v in impact.items():
    if v:
        print(f"S with the wall minus S without it, {band} rpm: mean {np.mean(v):+.3f} (range {min(v):+.3f} to {max(v):+.3f})")

# %% [markdown]
# ## The severe zone without the wall
#
# The runs without the wall, put back into the map at the points they re-ran: the severe zone as it would be
# without the contact, and whether its onset (the lightest severe W_ob at each speed) recedes as the speed
# rises, the wedge of Sec. 5.3.3 that the claim `map_severe_zone` tests (`drillstring.mechanisms.severe_zone_without_wall`).
# Root cause `contact_drains_torsion` of the registry.

# %%
rayleigh_map = read_dynamic_map(ctx, data["damping"], the_map)
zone = mechanisms.severe_zone_without_wall(rayleigh_map.wob, rayleigh_map.rpm,
                                           rayleigh_map.dataset["severity_index"].values, points,
                                           threshold=rayleigh_map.threshold)
for name in ("with_wall", "without_wall"):
    z = zone[name]
    onset = ", ".join(f"{r} rpm {w:g}" for r, w in z["onset_kN"].items() if w is not None)
    print(f"{name.replace('_', ' ')}: {z['severe_points']} severe points; onset (kN) {onset}; "
          f"recedes with the speed: {z['recedes']}")
print(f"the wall takes {len(zone['taken_by_wall'])} points out of the severe zone and puts {len(zone['added_by_wall'])} in")

# %%
COLOURS = {"stick_slip_driven": "tab:red", "resonance_driven": "tab:blue", "other": "tab:grey"}
fig, axes = plt.subplots(1, 3, figsize=(14, 4.2))
for ax, field, title in ((axes[0], "mechanism", "(a) locked from rest"),
                         (axes[1], "mechanism_from_orbit", "(b) locked from the linear orbit")):
    for c in classes:
        sel = [p for p in points if p[field] == c]
        ax.scatter([p["rpm"] for p in sel], [p["wob_kN"] for p in sel], c=COLOURS[c], s=30,
                   label=c.replace("_", " "))
    ax.set_xlabel("top speed (rpm)")
    ax.set_ylabel("weight on bit (kN)")
    ax.set_xlim(35, 145)
    ax.set_title(title)
axes[0].legend(fontsize=7)
bands = list(data["bands"])
x = np.arange(len(bands))
width = 0.13
for i, (key, label) in enumerate(RULES.items()):
    for j, c in enumerate(classes):
        share = [data[key][b][c]["share"] if data[key][b]["flagged"] else 0.0 for b in bands]
        axes[2].bar(x + (3 * i + j - 2.5) * width, share, width, color=COLOURS[c], alpha=1.0 if i else 0.45,
                    label=f"{c.replace('_', ' ')} ({label})")
axes[2].set_xticks(x, [f"{b} rpm" for b in bands])
axes[2].set_ylabel("share of the flagged points")
axes[2].set_title("(c) shares per speed band")
axes[2].legend(fontsize=6)
fig.tight_layout()

summary = {key: {band: {c: b[c]["share"] for c in (*classes, "self_sustained", "no_wall_severe")} | {"flagged": b["flagged"]}
                 for band, b in data[key].items()} for key in RULES}
ctx.save(fig, {
    "flagged": data["counts"]["flagged"], "points": data["counts"]["points"],
    "shares_from_rest": summary["bands"], "shares_from_orbit": summary["bands_from_orbit"],
    "impact_severity_mean": {band: (float(np.mean(v)) if v else None) for band, v in impact.items()},
    "rpm": [p["rpm"] for p in points], "wob_kN": [p["wob_kN"] for p in points],
})  # each point's class is in the result file (mechanisms_rayleigh.json); the figure keeps the shares
