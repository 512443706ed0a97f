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
# # Tables 4.1, 5.1 and 5.2 from the parameter files
#
# The dissertation's three input tables are not typed in anywhere in this repository;
# they are regenerated from `config/model.yaml`, so the manuscript always shows the values
# the computations used:
#
# - Table 4.1, the damping ratios measured on a beam that the damping laws are fitted to;
# - Table 5.1, the properties of the drill string, each with the source note of the
#   parameter file;
# - Table 5.2, the number of elements per region for the meshes `n` to `5n`, with the
#   total number of degrees of freedom counted by the finite-element model itself.
#
# Each table is written as `<figures>/<table>.csv`; `tables.json` holds all three with
# the provenance stamp.

# %%
import numpy as np

from drillstring import figures
from drillstring.damping import reference_points
from drillstring.fem import DrillString, mesh_multiplier
from drillstring.results.files import write_json

ctx = figures.context("tables")
params = ctx.params
document = params.document

# %% [markdown]
# ## Table 4.1 — reference damping ratios
#
# The dimensionless frequency is $\omega^* = \omega/\omega_1$ with the first measured
# frequency (Eq. 4.3). We also mark the two points the polynomial law leaves out.

# %%
wstar, xi = reference_points(params)
frequency = np.asarray(params.damping["reference_frequency"])
dropped = set(params.damping["polynomial_dropped_points"])
table_4_1 = {
    "header": ["point", "damping_ratio_percent", "frequency_hz", "wstar", "used_by_polynomial_law"],
    "rows": [[k + 1, round(float(100 * xi[k]), 4), float(frequency[k]), round(float(wstar[k]), 4),
              (k + 1) not in dropped] for k in range(wstar.size)],
}
printed_wstar = [1.00, 3.97, 8.92, 15.72, 24.55, 35.77]  # the w* column as printed in Table 4.1
print("largest difference to the printed w* column:", f"{np.max(np.abs(np.round(wstar, 2) - printed_wstar)):.2f}")
for row in table_4_1["rows"]:
    print(row)

# %% [markdown]
# ## Table 5.1 — drill-string properties
#
# One row per entry of the dissertation's table, in its order, with the value, unit and
# source note exactly as they stand in the parameter file.

# %%
def quantity(node):
    return node["value"], node["unit"], node["source"]


sections = {s["name"]: s for s in document["sections"]}
rows_5_1 = [
    ("Young's modulus", "E", *quantity(document["material"]["youngs_modulus"])),
    ("Poisson ratio", "nu", *quantity(document["material"]["poisson_ratio"])),
    ("Density", "rho", *quantity(document["material"]["density"])),
    ("Torsional proportional damping coefficient", "b_1", *quantity(document["damping"]["torsional_b1"])),
    ("Torsional proportional damping coefficient", "b_2", *quantity(document["damping"]["torsional_b2"])),
    ("Contact stiffness", "k_s", *quantity(document["contact"]["stiffness"])),
    ("Wall friction coefficient", "mu", *quantity(document["contact"]["friction_coefficient"])),
    ("Gravity", "g", *quantity(document["gravity"])),
    *[("T_bit model constant", name, *quantity(document["bit_rock"][name])) for name in ("a0", "a1", "a2", "a3")],
    ("Length of drill pipe", "L_p", *quantity(sections["drill_pipe"]["length"])),
    ("Outer diameter of drill pipe", "D_po", *quantity(sections["drill_pipe"]["outer_diameter"])),
    ("Inner diameter of drill pipe", "D_pi", *quantity(sections["drill_pipe"]["inner_diameter"])),
]
for k in range(1, 5):
    s = sections[f"bha_{k}"]
    rows_5_1 += [
        (f"Length of BHA section {k}", f"L_BHA{k}", *quantity(s["length"])),
        (f"Outer diameter of BHA section {k}", f"D_BHA{k}_o", *quantity(s["outer_diameter"])),
        (f"Inner diameter of BHA section {k}", f"D_BHA{k}_i", *quantity(s["inner_diameter"])),
    ]
rows_5_1.append(("Borehole wall diameter", "D_bit", *quantity(document["borehole"]["diameter"])))
table_5_1 = {"header": ["parameter", "symbol", "value", "unit", "source"], "rows": [list(r) for r in rows_5_1]}
print(f"{len(rows_5_1)} rows")
for row in rows_5_1:
    print(f"  {row[1]:9s} {row[2]!s:>10s} {row[3]:7s} {row[0]}")

# %% [markdown]
# ## Table 5.2 — elements per region and degrees of freedom
#
# Mesh `kn` uses $k$ times the elements of mesh `n` in every region. The total is not
# computed by formula here but read from the assembled model: five DOF per node minus the
# five constrained ones (docs/model_notes.md, under the corrections table).

# %%
meshes = ["n", "2n", "3n", "4n", "5n"]
region_names = {"drill_pipe": "Drill-pipes", "bha_1": "BHA 1", "bha_2": "BHA 2", "bha_3": "BHA 3", "bha_4": "BHA 4"}
rows_5_2 = [[region_names.get(s.name, s.name)] + [mesh_multiplier(m) * s.elements for m in meshes]
            for s in params.sections]
total_dof = [DrillString(params, m, 220e3).n_dof for m in meshes]
rows_5_2.append(["Total d.o.f."] + total_dof)
table_5_2 = {"header": ["region"] + meshes, "rows": rows_5_2}
for row in rows_5_2:
    print("  ".join(f"{v!s:>12s}" for v in row))
printed_dof = [500, 1000, 1500, 2000, 2500]  # last row of Table 5.2 as printed
print("total DOF equal to the printed Table 5.2:", total_dof == printed_dof)

# %% [markdown]
# ## Write the tables

# %%
tables = {"table_4_1": table_4_1, "table_5_1": table_5_1, "table_5_2": table_5_2}
for name, table in tables.items():
    ctx.save_table(name, table["header"], table["rows"])
write_json(ctx.output("data", "tables.json"), tables, ctx.stamp())
print(f"wrote {ctx.output('data', 'tables.json')}")

# %% [markdown]
# ## Comparison with the dissertation
#
# Table 4.1: the dimensionless frequencies recomputed from the measured ones agree with
# the printed column to its two decimals (difference printed above). Table 5.1: the
# values are those of the dissertation, with two corrections recorded in the source
# column, namely the Poisson ratio printed with the symbol $G$ and the "borehole wall
# diameter" $D_{bit}$, which is the hole diameter (docs/model_notes.md row 9). Young's modulus is
# stored in Pa, not GPa. Table 5.2: the element counts follow the mesh-`n` counts of the
# parameter file, and the degrees of freedom counted by the model match the printed row
# (see the printed check).
