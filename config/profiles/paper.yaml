# Workflow sizes of the default profile: the meshes of Table 5.2 and the grids of the authors' code (the text states no grid) except the probability maps' grid (11 x 11 of 21 x 21).
profile: paper
mesh:
  simulation: {value: 4n, unit: "-", source: "Sec. 5.1: mesh 4n is the converged choice"}
  convergence: {value: [n, 2n, 3n, 4n, 5n], unit: "-", source: "Table 5.2"}
  mac_reference: {value: 5n, unit: "-", source: "Sec. 5.1 / Fig. 5.4"}
  mac_modes: {value: 200, unit: "-", source: "Fig. 5.4: first 200 lateral modes"}
wob_reference: {value: 220.0, unit: kN, source: "Sec. 5.1: convergence shown for W_ob = 220 kN"}
time_histories:
  reduced_duration: {value: 100.0, unit: s, source: "identified by config/duration_study.yaml (candidates 30-100 s scored on the six identification claims; 60, 80 and 100 s tie, the declared tie-break, the longest, picks 100 s); indices over the last 20 %"}
  full_duration: {value: 100.0, unit: s, source: "project default: as the reduced runs (the text gives no duration; the compiled kernel left room for it within 2 h on 2 cores)"}
  output_interval: {value: 0.01, unit: s, source: "project default: 100 samples/s resolve whirl up to 50 Hz"}
  ensemble_size: {value: 8, unit: "-", source: "project default: runs per single-point claim, each started from a lateral displacement of the first mode in a seeded random direction (a chaotic indicator is judged on their range, not on one run)"}
  ensemble_amplitude: {value: 1.0e-9, unit: m, source: "project default: a perturbation of the order of round-off in the lateral displacement, far below the clearance"}
  ensemble_seed: {value: 20261219, unit: "-", source: "project default: the seed of the ensemble's directions (the same directions for every case and candidate)"}
maps:
  wob: {value: [20, 30, 40, 50, 60, 70, 80, 90, 100, 110, 120, 130, 140, 150, 160, 170, 180, 190, 200, 210, 220], unit: kN, source: "the range and step of the authors' regime-map code (the text states no grid; docs/model_notes.md §2)"}
  rpm: {value: [40, 45, 50, 55, 60, 65, 70, 75, 80, 85, 90, 95, 100, 105, 110, 115, 120, 125, 130, 135, 140], unit: rpm, source: "the range and step of the authors' regime-map code (the text states no grid; docs/model_notes.md §2)"}
  duration: {value: 100.0, unit: s, source: "as the time histories: identified by config/duration_study.yaml"}
  output_interval: {value: 0.01, unit: s, source: "project default: resolves whirl up to 50 Hz"}
  wob_per_shard: {value: 3, unit: "-", source: "project default: 7 shards per damping model, ~2-3 min each on one core"}
  damping_models: {value: [rayleigh, adapted, polynomial], unit: "-", source: "Figs. 5.14-5.16"}
stochastic:
  dispersion_samples: {value: 50, unit: "-", source: "Sec. 5.4.1: the 50 Monte Carlo simulations of Fig. 5.18"}
  frf_samples: {value: 50, unit: "-", source: "project default: as the 50 simulations of Fig. 5.18 (the text gives no number for the FRF bands)"}
  frf_frequencies: {value: 296, unit: "-", source: "project default: 0.01 Hz spacing over 0.05-3 Hz"}
probability_maps:
  wob: {value: [20, 40, 60, 80, 100, 120, 140, 160, 180, 200, 220], unit: kN, source: "project default: every other W_ob of the authors' regime-map grid (step 20 kN; the text states no grid), nested in the maps' 21 x 21; the full profile has the whole grid"}
  rpm: {value: [40, 50, 60, 70, 80, 90, 100, 110, 120, 130, 140], unit: rpm, source: "project default: every other speed of the authors' regime-map grid (step 10 rpm; the text states no grid), nested in the maps' 21 x 21; the full profile has the whole grid"}
  duration: {value: 100.0, unit: s, source: "as the time histories (config/duration_study.yaml identified 100 s on the reduced runs and the dynamic maps; the probability maps follow them, not scored themselves)"}
  output_interval: {value: 0.01, unit: s, source: "project default"}
  samples: {value: 50, unit: "-", source: "the authors' regime-map code: 50 samples per point (the text gives no number; the compiled Monte Carlo kernel left room for them within 2 h on 2 cores)"}
  batch_size: {value: 55, unit: "-", source: "project default: members per batched call, 5 samples x 11 speeds (fixed, so results do not depend on sharding)"}
  germs: {value: shared, unit: "-", source: "project default (the text does not say): sample k keeps its random germ at every point of the map (common random numbers; README, Deviations)"}
  wob_per_shard: {value: 1, unit: "-", source: "project default: one W_ob row per job"}
  damping_models: {value: [rayleigh, adapted, polynomial], unit: "-", source: "Figs. 5.22-5.24"}
  convergence_points: {value: [[220, 40], [160, 100], [100, 80]], unit: "kN, rpm", source: "project default: a stick-slip, an impact and a quiet point for the convergence figure"}
identification:
  candidates: {value: all, unit: "-", source: "every candidate of config/identification.yaml"}
  duration: {value: 100.0, unit: s, source: "as the time histories: identified by config/duration_study.yaml"}
  output_interval: {value: 0.01, unit: s, source: "project default"}
  map_wob: {value: [60, 140, 220], unit: kN, source: "project default: a coarse 3 x 4 Rayleigh map spanning the grid of Fig. 5.14"}
  map_rpm: {value: [40, 70, 100, 130], unit: rpm, source: "project default: a coarse 3 x 4 Rayleigh map spanning the grid of Fig. 5.14"}
