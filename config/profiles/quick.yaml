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
  ensemble_size: {value: 8, unit: "-", source: "project default: runs per single-point claim, each started from a lateral displacement of the first mode in a seeded random direction (a chaotic indicator is judged on their range, not on one run)"}
  ensemble_amplitude: {value: 1.0e-9, unit: m, source: "project default: a perturbation of the order of round-off in the lateral displacement, far below the clearance"}
  ensemble_seed: {value: 20261219, unit: "-", source: "project default: the seed of the ensemble's directions (the same directions for every case and candidate)"}
maps:
  wob: {value: [100, 220], unit: kN, source: "project default: CI"}
  rpm: {value: [40, 80, 120], unit: rpm, source: "project default: CI"}
  duration: {value: 10.0, unit: s, source: "project default: CI"}
  output_interval: {value: 0.01, unit: s, source: "project default"}
  wob_per_shard: {value: 1, unit: "-", source: "project default: two shards exercise the gather"}
  damping_models: {value: [rayleigh, adapted, polynomial], unit: "-", source: "Figs. 5.14-5.16"}
stochastic:
  dispersion_samples: {value: 20, unit: "-", source: "project default: CI"}
  frf_samples: {value: 8, unit: "-", source: "project default: CI"}
  frf_frequencies: {value: 120, unit: "-", source: "project default: CI"}
probability_maps:
  wob: {value: [100, 220], unit: kN, source: "project default: CI"}
  rpm: {value: [40, 80], unit: rpm, source: "project default: CI"}
  duration: {value: 5.0, unit: s, source: "project default: CI"}
  output_interval: {value: 0.01, unit: s, source: "project default"}
  samples: {value: 4, unit: "-", source: "project default: CI"}
  batch_size: {value: 8, unit: "-", source: "project default: CI"}
  germs: {value: shared, unit: "-", source: "project default: as the paper profile"}
  wob_per_shard: {value: 1, unit: "-", source: "project default: CI"}
  damping_models: {value: [rayleigh, adapted, polynomial], unit: "-", source: "Figs. 5.22-5.24"}
  convergence_points: {value: [[220, 40], [100, 80]], unit: "kN, rpm", source: "project default: CI"}
identification:
  candidates: {value: [junctions-k6, bha34-k8], unit: "-", source: "CI: two of the study's candidates"}
  duration: {value: 10.0, unit: s, source: "CI: short runs"}
  output_interval: {value: 0.01, unit: s, source: "project default"}
  map_wob: {value: [100, 220], unit: kN, source: "CI: a 2 x 2 coarse map"}
  map_rpm: {value: [40, 100], unit: rpm, source: "CI: a 2 x 2 coarse map"}
