# Workflow sizes for CI: the same figures on smaller problems.
profile: quick
mesh:
  simulation: {value: 4n, unit: "-", source: "Sec. 5.1: mesh 4n (its modal analysis takes seconds)"}
  convergence: {value: [n, 2n, 3n], unit: "-", source: "project default: three meshes keep CI short"}
  mac_reference: {value: 3n, unit: "-", source: "project default: finest mesh of this profile"}
  mac_modes: {value: 100, unit: "-", source: "project default: fewer modes for CI"}
wob_reference: {value: 220.0, unit: kN, source: "Sec. 5.1"}
time_histories:
  reduced_duration: {value: 20.0, unit: s, source: "project default: CI"}
  full_duration: {value: 0.5, unit: s, source: "project default: CI (exercises the full and complete models)"}
  output_interval: {value: 0.01, unit: s, source: "project default"}
