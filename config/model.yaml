# Physical model of the drill string.
#
# Every leaf is a quantity with `value`, `unit` and a one-line `source`:
#   "Table 5.1" / "Eq. 3.52" ...  : taken from the dissertation (L. P. Volpi, M.Sc., COPPE/UFRJ; CITATION.cff),
#   "docs/model_notes.md §2: ..." : project default for a value the text leaves open,
#   "project default: ..."        : our own choice, with the reason.
# The file is validated against config/schema/model.schema.json when it is loaded
# (by the library and by the Snakefile).  Lengths are measured from the top drive.
schema_version: 1

material:
  youngs_modulus: {value: 210.0e+9, unit: Pa, source: "Table 5.1"}
  poisson_ratio: {value: 0.30, unit: "-", source: "Table 5.1 (printed as 'G'; docs/model_notes.md row 9), G = E/(2(1+nu))"}
  density: {value: 7800.0, unit: kg/m^3, source: "Table 5.1"}

gravity: {value: 9.81, unit: m/s^2, source: "Table 5.1"}

# Sections from the top drive down to the bit (Table 5.1).  `elements` is the mesh
# `n` of Table 5.2; mesh `kn` uses k times as many elements in every section.
# Eccentricity e = ratio * D_o with phase alpha_0 (Sec. 5, Fig. 5.1; docs/model_notes.md §2).
sections:
  - name: drill_pipe
    length: {value: 2000.0, unit: m, source: "Table 5.1, L_p"}
    outer_diameter: {value: 0.1492, unit: m, source: "Table 5.1, D_po"}
    inner_diameter: {value: 0.1281, unit: m, source: "Table 5.1, D_pi"}
    elements: {value: 48, unit: "-", source: "Table 5.2, mesh n"}
    eccentricity_ratio: {value: 0.0, unit: "-", source: "docs/model_notes.md §2: eccentricity in the BHA only"}
    eccentricity_phase: {value: 0.0, unit: rad, source: "docs/model_notes.md §2"}
  - name: bha_1
    length: {value: 273.11, unit: m, source: "Table 5.1, L_BHA1"}
    outer_diameter: {value: 0.1692, unit: m, source: "Table 5.1, D_BHA1_o"}
    inner_diameter: {value: 0.1016, unit: m, source: "Table 5.1, D_BHA1_i"}
    elements: {value: 24, unit: "-", source: "Table 5.2, mesh n"}
    eccentricity_ratio: {value: 0.05, unit: "-", source: "Sec. 5: e = 0.05 D_o"}
    eccentricity_phase: {value: 0.0, unit: rad, source: "docs/model_notes.md §2: phases 0, pi, 0, pi"}
  - name: bha_2
    length: {value: 115.55, unit: m, source: "Table 5.1, L_BHA2"}
    outer_diameter: {value: 0.2023, unit: m, source: "Table 5.1, D_BHA2_o"}
    inner_diameter: {value: 0.0768, unit: m, source: "Table 5.1, D_BHA2_i"}
    elements: {value: 12, unit: "-", source: "Table 5.2, mesh n"}
    eccentricity_ratio: {value: 0.05, unit: "-", source: "Sec. 5: e = 0.05 D_o"}
    eccentricity_phase: {value: 3.141592653589793, unit: rad, source: "docs/model_notes.md §2: phases 0, pi, 0, pi"}
  - name: bha_3
    length: {value: 163.63, unit: m, source: "Table 5.1, L_BHA3"}
    outer_diameter: {value: 0.2413, unit: m, source: "Table 5.1, D_BHA3_o"}
    inner_diameter: {value: 0.0768, unit: m, source: "Table 5.1, D_BHA3_i"}
    elements: {value: 12, unit: "-", source: "Table 5.2, mesh n"}
    eccentricity_ratio: {value: 0.05, unit: "-", source: "Sec. 5: e = 0.05 D_o"}
    eccentricity_phase: {value: 0.0, unit: rad, source: "docs/model_notes.md §2: phases 0, pi, 0, pi"}
  - name: bha_4
    length: {value: 29.30, unit: m, source: "Table 5.1, L_BHA4"}
    outer_diameter: {value: 0.2420, unit: m, source: "Table 5.1, D_BHA4_o"}
    inner_diameter: {value: 0.0759, unit: m, source: "Table 5.1, D_BHA4_i"}
    elements: {value: 4, unit: "-", source: "Table 5.2, mesh n"}
    eccentricity_ratio: {value: 0.05, unit: "-", source: "Sec. 5: e = 0.05 D_o"}
    eccentricity_phase: {value: 3.141592653589793, unit: rad, source: "docs/model_notes.md §2: phases 0, pi, 0, pi"}

borehole:
  diameter: {value: 0.416, unit: m, source: "Table 5.1 ('D_bit', the hole diameter; docs/model_notes.md row 9)"}

stabilizers:
  # Not given by the dissertation: identified by the study of notebooks/identification.py
  # (config/identification.yaml): candidate junctions-k7, the one its tie-break rule picks among the
  # candidates that the claims of config/claims.yaml cannot tell apart (the report names them).
  positions: {value: [2000.00, 2273.11, 2388.66, 2552.29], unit: m, source: "identification study (notebooks/identification.py): the four section junctions, candidate junctions-k7"}
  stiffness: {value: 1.0e+7, unit: N/m, source: "identification study (notebooks/identification.py): k_bw of candidate junctions-k7 (the softest of the tied candidates), both lateral directions"}

contact:
  stiffness: {value: 1.0e+6, unit: N/m, source: "Table 5.1, k_s (Eq. 3.55)"}
  friction_coefficient: {value: 0.30, unit: "-", source: "Table 5.1, mu (Eq. 3.60)"}
  friction_regularisation: {value: 1.0e+4, unit: s/m, source: "docs/model_notes.md §2: V_r of the authors' lumped code"}
  # mass_centre: b = R_0 - e as printed in Eq. 3.61 (the reproduction's default);
  # geometric_centre: b = R_0, the torque of the contact force about the section's axis of rotation.
  lever_arm: {value: mass_centre, unit: "-", source: "Eq. 3.61 (b = R_0 - e); geometric_centre is the consistent alternative, see README, Deviations"}

bit_rock:
  a0: {value: 0.024, unit: m, source: "Table 5.1 (Eq. 3.52, corrected: docs/model_notes.md row 1)"}
  a1: {value: 1.910, unit: s, source: "Table 5.1"}
  a2: {value: 8.500, unit: s, source: "Table 5.1"}
  a3: {value: 5.470, unit: s^2, source: "Table 5.1"}

damping:
  torsional_b1: {value: 0.35, unit: 1/s, source: "Table 5.1 (Eq. 4.2, mass-proportional)"}
  torsional_b2: {value: 0.06, unit: s, source: "Table 5.1 (Eq. 4.2, stiffness-proportional)"}
  # Table 4.1: measured damping ratios of a simply supported beam (ref. [16] of the text).
  reference_damping_ratio: {value: [0.40, 0.20, 0.27, 0.38, 0.40, 0.44], unit: "%", source: "Table 4.1, xi"}
  reference_frequency: {value: [6.78, 26.93, 60.46, 106.59, 166.46, 242.49], unit: Hz, source: "Table 4.1, omega"}
  polynomial_order: {value: 3, unit: "-", source: "Sec. 4.1 model 3 (Eq. 4.12): k = 3 gives 4 coefficients for the 4 points kept"}
  polynomial_dropped_points: {value: [2, 3], unit: "1-based index", source: "Sec. 4.1: model 3 does not use the second and third points"}
  # interpolate: the exact interpolation of the kept points (Sec. 4.1, "interpolated"; signed coefficients, c_n in R
  # "assuming a finite range of damped frequencies"); nonnegative: a least-squares fit with c_n >= 0, the former
  # project default (config/variants/polynomial_nonnegative.yaml).
  polynomial_fit: {value: interpolate, unit: "-", source: "Sec. 4.1 model 3: the curve is interpolated through the kept points (docs/model_notes.md section 4)"}

analysis:
  frequency_threshold: {value: 5.0, unit: Hz, source: "docs/model_notes.md §2 (Sec. 5.1)"}
  mac_converged: {value: 0.99, unit: "-", source: "Sec. 5.1: a mesh has converged when every mode below the threshold correlates with the denser mesh at MAC > 0.99"}
  severity_threshold: {value: 0.8, unit: "-", source: "Sec. 5.3, Eq. 5.2: severe when S > 0.8"}
  steady_state_fraction: {value: 0.2, unit: "-", source: "docs/model_notes.md §2: indices over the last 20 %"}
  reduced_modes: {value: 500, unit: "-", source: "docs/model_notes.md §2 (Sec. 5.3.3, App. D)"}
  time_step_full: {value: 2.5e-4, unit: s, source: "Sec. 5 / docs/model_notes.md §2"}
  time_step_reduced: {value: 1.0e-2, unit: s, source: "Sec. 5 / docs/model_notes.md §2"}
  # rest: every DOF at rest in the absolute formulation (Eqs. 3.48-3.49), the top drive at Omega from t = 0;
  # rigid_rotation: the former start, the string turning rigidly at Omega with the geometric centres at rest.
  initial_state: {value: rest, unit: "-", source: "zero initial conditions of Eqs. 3.48-3.49 (Sec. 5.3.3: 'same initial conditions'); see README, Deviations"}

stochastic:
  seed: {value: 20240517, unit: "-", source: "project default: root of every SeedSequence stream (keyed by purpose, damping model, grid point, sample)"}
  dispersions: {value: [0.1, 0.3, 0.5], unit: "-", source: "Sec. 5.4.1: delta = 0.1, 0.3, 0.5"}
  map_dispersion: {value: 0.3, unit: "-", source: "Sec. 5.4.3 / docs/model_notes.md §2"}
  frf_frequency_range: {value: [0.05, 3.0], unit: Hz, source: "docs/model_notes.md §2 (Sec. 5.4.2)"}
