# Numbers the dissertation prints, which the prose (notebooks/index.yaml, README.md,
# docs/model_notes.md) may type as they are: tests/test_prose_numbers.py allows these, the claims'
# `text` of config/claims.yaml and the values of config/ (model, profiles, studies).  Every other
# number of a run is quoted through a placeholder (docs/prose.md).  Each group names where in the
# dissertation (L. P. Volpi, M.Sc., COPPE/UFRJ; CITATION.cff) its values are printed.
table_4_1:
  source: "Table 4.1: damping ratio xi (%), frequency (Hz) and dimensionless frequency of the six measured points"
  values: [0.40, 6.78, 1.00, 0.20, 26.93, 3.97, 0.27, 60.46, 8.92, 0.38, 106.59, 15.72, 0.40, 166.46, 24.55, 0.44, 242.49, 35.77]
table_5_1:
  source: "Table 5.1: the drill-string properties (E in GPa, lengths and diameters in m, b_1, b_2, k_s, mu, g, a_0-a_3)"
  values: [210, 0.30, 7800, 0.35, 0.06, 1.0e+6, 0.30, 9.81, 0.024, 1.910, 8.500, 5.470, 2000, 0.1492,
           0.1281, 273.11, 0.1692, 0.1016, 115.55, 0.2023, 0.0768, 163.63, 0.2413, 0.0768, 29.30, 0.2420,
           0.0759, 0.416]
table_5_2:
  source: "Table 5.2: elements per region and total d.o.f. of the meshes n to 5n"
  values: [48, 96, 144, 192, 240, 24, 72, 120, 12, 36, 60, 4, 8, 16, 20, 500, 1000, 1500, 2500]
top_speeds_hz:
  source: "Secs. 5.2-5.3 and App. D, and the captions of Figs. 5.5-5.13 and D.1-D.3: the top speeds in Hz of the drilling cases (0.67 Hz = 40 rpm, 1.33 Hz = 80 rpm; the caption of Fig. 5.6 prints 1.67 Hz for 80 rpm)"
  values: [0.67, 1.33, 1.67]
# Not printed, but fixed by the printed values through a closed form (no run can change them), each
# checked by the test named: the model notes quote them.
derived_shear_modulus:
  source: "G = E/(2(1+nu)) in GPa from Table 5.1 (docs/model_notes.md row 9; tests/test_config.py)"
  values: [80.77]
derived_mesh_4n:
  source: "Table 5.2: mesh 4n has 400 elements and 401 nodes, 5 x 401 - 5 = 2000 DOF (docs/model_notes.md §1; tests/test_fem.py)"
  values: [400, 401]
derived_polynomial_law:
  source: "Sec. 4.1 with Table 4.1: the exact interpolant of Eq. 4.12 (k = 3) through points 1, 4, 5 and 6, its coefficients c*, its minimum (0.21 % near w* = 3.6) and its ratios in % at w* = 50, 70, 100 (tests/test_damping.py)"
  values: [3.704e-3, 2.959e-4, -3.140e-7, 1.381e-10, 0.21, 3.6, 1.9, 14.5, 110]
