# The claims registry: every quantitative claim of the dissertation that this repository judges,
# each with the quantity we compute for it and the rule that turns our value into a verdict.
#
# The rules below were written before the paper run they judge and are not changed after it
# (README, "Claims and verdicts", explains the format).  drillstring.claims evaluates them; the report, the
# manuscript, the site, the notebooks and the identification study take their verdicts from it.
#
# Verdicts: see `vocabulary`.  A claim has `kind` parts (what happens: whirl direction, contact,
# severity, a trend) and at most one `value` part (the number the text prints).  All kind parts
# hold and the value agrees -> "agrees"; the kind parts hold and the value differs -> "agrees in
# kind, differs in value"; a kind part fails -> "differs" (whatever else is missing); otherwise a
# quantity missing from the results -> "not computed".
#
# Tests of a part (kind or value):  equals, at_least, at_most, above, below (a number, or the
# dotted name of a model parameter such as analysis.severity_threshold), exists (true: the
# quantity is not null), within [low, high], and for a value part rel / abs (the text's value
# with a relative or absolute tolerance).
#
# Single-point claims of a chaotic regime (`case:`) are judged on the seeded ensemble of that
# case (time_histories.ensemble_* of the profile): a kind part holds when it holds in more than
# `ensemble.quorum` of the members that did not diverge (a member whose value is unknown does not
# hold); with `sequence: true` the kind parts must hold together in the same member; a value part
# agrees when the interval of the text's value with its tolerance meets the ensemble's range.
#
# provenance: dissertation (the text states it) or project (a check or an estimate of ours; not
# counted as a reproduced claim).  used_for: identification marks the claims that the stabilizer study
# (config/identification.yaml) scored to choose the open values; the report counts the others
# as the independent ones.
vocabulary: [agrees, "agrees in kind, differs in value", differs, "not computed"]
ensemble:
  quorum: 0.5

# The drilling conditions of Secs. 5.2-5.3 and App. D (the text's W_ob in kN and top speed in rpm).
cases:
  c220_40: {wob: 220.0, rpm: 40.0, figures: "Figs. 5.5, 5.8, 5.12, D.2"}
  c100_80: {wob: 100.0, rpm: 80.0, figures: "Figs. 5.6, 5.8, 5.9, 5.11, D.1"}
  c220_60: {wob: 220.0, rpm: 60.0, figures: "Figs. 5.7, 5.13, D.3"}
  c160_105: {wob: 160.0, rpm: 105.0, figures: "Figs. 5.8, 5.9"}

# Which of the cases each computation of the workflow runs (drillstring.config.load_case_groups).
case_groups:
  damping_models: [c100_80, c220_40, c220_60]  # Figs. 5.11-5.13: the three lateral laws side by side
  whirl_spectra: [c100_80, c160_105]  # Fig. 5.9: the whirl spectra at the observation node
  torque_budget: [c160_105, c220_60]  # the cases whose torsion the text ties to the wall contact

claims:
  torsional_frequency_4n:
    figures: [fig_5_2_natural_frequencies]
    section: Sec. 5.1
    provenance: project
    statement: >-
      The first torsional natural frequency of mesh 4n. The text plots it (Fig. 5.2a) but prints no
      value; 0.156 Hz is the project's estimate of a shaft fixed at the top carrying the BHA as a rigid
      end inertia (docs/model_notes.md section 3), which the finite-element value should approach.
    text: "about 0.156 Hz (project estimate)"
    value: {quantity: first_torsional_hz, text: 0.156, rel: 0.03, unit: Hz}

  lateral_modes_below_threshold:
    figures: [fig_5_2_natural_frequencies]
    section: Sec. 5.1
    provenance: dissertation
    statement: More than a hundred and fifty lateral natural frequencies per direction lie below the 5 Hz threshold.
    text: "more than 150"
    value: {quantity: lateral_modes_below_threshold, text: 150, above: 150, unit: modes}

  mac_mesh_3n:
    figures: [fig_5_4_mac]
    section: Sec. 5.1
    provenance: dissertation
    statement: >-
      Against mesh 5n, mesh 3n starts to diverge close to the 140th lateral mode. Diverge is read as
      the first mode whose MAC falls below analysis.mac_converged (our definition; the text gives no
      level).
    text: "close to mode 140"
    mesh: 3n
    value: {quantity: mac_first_divergent_mode, text: 140, rel: 0.15, unit: mode}

  mac_mesh_4n:
    figures: [fig_5_4_mac]
    section: Sec. 5.1
    provenance: dissertation
    statement: >-
      Against mesh 5n, the first signs of divergence of mesh 4n are close to the 200th mode. A mesh
      that never diverges among the compared modes counts as diverging just after the last of them.
    text: "close to mode 200"
    mesh: 4n
    value: {quantity: mac_first_divergent_mode, text: 200, rel: 0.15, unit: mode}

  polynomial_interpolates:
    figures: [fig_4_1_damping_fits]
    section: Sec. 4.1
    provenance: dissertation
    statement: >-
      The third damping model (Eq. 4.12, k = 3) interpolates the four kept points of Table 4.1:
      its damping ratio is exact at each of them.
    text: "exact at the known points"
    value: {quantity: polynomial_max_residual, text: 0.0, abs: 1.0e-10, unit: "-"}

  c100_80:
    figures: [fig_5_8_bit_speed_cases, fig_5_9_whirl_cases]
    section: Sec. 5.3.1
    provenance: dissertation
    used_for: identification
    case: c100_80
    statement: >-
      At 100 kN and 80 rpm the bit turns smoothly (S close to zero), the string whirls forward and the
      observation node stays clear of the wall.
    text: "S about 0, forward whirl, no contact"
    kind:
      - {part: forward whirl, quantity: backward_whirl, equals: false}
      - {part: no contact at the observation node, quantity: contact_observation, equals: false}
      - {part: not severe, quantity: severe, equals: false}
    value: {quantity: severity_index, text: 0.0, abs: 0.1, unit: "-"}

  c220_40:
    figures: [fig_5_8_bit_speed_cases]
    section: Sec. 5.3.1
    provenance: dissertation
    used_for: identification
    case: c220_40
    statement: At 220 kN and 40 rpm the bit-rock torque drives a severe stick-slip, S = 1.328, with forward whirl.
    text: "S = 1.328 (severe), forward whirl"
    kind:
      - {part: severe, quantity: severe, equals: true}
      - {part: forward whirl, quantity: backward_whirl, equals: false}
    value: {quantity: severity_index, text: 1.328, rel: 0.2, unit: "-"}

  c160_105:
    figures: [fig_5_8_bit_speed_cases, fig_5_9_whirl_cases]
    section: Secs. 5.3.1-5.3.2
    provenance: dissertation
    used_for: identification
    case: c160_105
    statement: >-
      At 160 kN and 105 rpm the string whirls backward in permanent contact with the wall, and the
      contact induces a moderate torsional vibration, S = 0.634. Permanent is read as the observation
      node touching in at least 90 % of the steady window's samples.
    text: "S = 0.634, backward whirl, permanent contact"
    kind:
      - {part: backward whirl, quantity: backward_whirl, equals: true}
      - {part: permanent contact, quantity: contact_share_observation, at_least: 0.9}
      - {part: not severe, quantity: severe, equals: false}
    value: {quantity: severity_index, text: 0.634, rel: 0.2, unit: "-"}

  c220_60:
    figures: [fig_5_13_damping_models_220kN_60rpm]
    section: Secs. 5.2, 5.3.2
    provenance: dissertation
    used_for: identification
    case: c220_60
    statement: >-
      At 220 kN and 60 rpm a severe stick-slip comes first; then the string hits the wall and the
      dynamics change, with backward whirl. Judged as three checks that must hold in the same run:
      severe before the first impact (S of the bit speed from the end of the start-up, when the bit
      first reaches the top speed, to the first contact), the impact before the steady window, and
      backward whirl in the steady window after it.
    text: "stick-slip, then impact and backward whirl"
    sequence: true
    kind:
      - {part: severe before the first impact, quantity: severity_before_contact, above: analysis.severity_threshold}
      - {part: impact before the steady window, quantity: impact_before_steady_window, equals: true}
      - {part: backward whirl after the impact, quantity: backward_whirl, equals: true}

  map_severe_zone:
    figures: [fig_5_14_map_rayleigh]
    section: Sec. 5.3.3
    provenance: dissertation
    used_for: identification
    damping: rayleigh
    statement: >-
      On the model-1 map the severe zone grows with the weight on bit and shrinks with the speed: the
      lightest W_ob with a severe point (the onset; above the grid at a speed without one) never falls
      as the speed rises and rises at least once (drillstring.indicators.severe_zone_recedes).
    text: "severe zone grows with W_ob, falls with speed"
    kind:
      - {part: severe zone recedes with speed, quantity: map_severe_zone_recedes, equals: true}

  map_resonance_lines:
    figures: [fig_5_14_map_rayleigh]
    section: Sec. 5.3.3
    provenance: dissertation
    used_for: identification
    damping: rayleigh
    statement: >-
      On the model-1 map most impact regions lie near a lateral resonance ("resonance lines"), and
      backward whirl and impact stay a minority of the points. Near a resonance is read as the linear
      steady unbalance orbit (no wall, no bit torque) reaching the clearance somewhere along the string.
    text: "backward whirl and impact along a few resonance lines"
    kind:
      - {part: contact at some points, quantity: map_contact_fraction, above: 0.0}
      - {part: contact at a minority of points, quantity: map_contact_fraction, below: 0.5}
      - {part: backward whirl at a minority of points, quantity: map_backward_fraction, below: 0.5}
      - {part: most contact points on a resonance, quantity: map_contact_on_resonance_share, above: 0.5}
      - {part: contact likelier on a resonance than off it, quantity: map_contact_rate_on_minus_off, above: 0.0}

  dispersion_error_0.1:
    figures: [fig_5_17_dispersion_error]
    section: Sec. 5.4.1
    provenance: dissertation
    delta: 0.1
    statement: >-
      With dispersion delta = 0.1 the maximum relative error of the damping ratios stays below 5 %.
      Judged on the median over the used modes of each damping model; every model must fall in the band.
    text: "below 5 %"
    value: {quantity: dispersion_median_error_range, text: "0-5 %", within: [0.0, 0.05], unit: "-"}

  dispersion_error_0.3:
    figures: [fig_5_17_dispersion_error]
    section: Sec. 5.4.1
    provenance: dissertation
    delta: 0.3
    statement: With delta = 0.3 the maximum relative error lies roughly between 5 and 10 % (as above).
    text: "5-10 %"
    value: {quantity: dispersion_median_error_range, text: "5-10 %", within: [0.05, 0.10], unit: "-"}

  dispersion_error_0.5:
    figures: [fig_5_17_dispersion_error]
    section: Sec. 5.4.1
    provenance: dissertation
    delta: 0.5
    statement: With delta = 0.5 the maximum relative error lies between 10 and 20 % (as above).
    text: "10-20 %"
    value: {quantity: dispersion_median_error_range, text: "10-20 %", within: [0.10, 0.20], unit: "-"}

  time_step_full:
    figures: [fig_5_5_complete_vs_simplified_220kN_40rpm, fig_5_6_complete_vs_simplified_100kN_80rpm,
              fig_5_7_complete_vs_simplified_220kN_60rpm]
    section: Sec. 5, App. D
    provenance: project
    statement: >-
      The full model is integrated with the text's dt = 2.5e-4 s; the step lies below the
      central-difference stability limit of the run's model. A consistency check of ours, not a claim
      of the text: the integrator refuses a step above the limit, so a run that exists passes it.
    text: "dt = 2.5e-4 s (converged)"
    value: {quantity: stability_limit_full_s, text: 2.5e-4, above: analysis.time_step_full, unit: s}

  time_step_reduced:
    figures: [fig_5_8_bit_speed_cases]
    section: Sec. 5, App. D
    provenance: project
    statement: >-
      The reduced model (500 modes) is integrated with the text's dt = 1e-2 s, below its stability
      limit (the margin is printed). A consistency check of ours, as for the full model.
    text: "dt = 1e-2 s (converged)"
    value: {quantity: stability_limit_reduced_s, text: 1.0e-2, above: analysis.time_step_reduced, unit: s}

  # ------------------------------------------------------------ the damping models compared (Secs. 5.3.2-5.4.3)
  # Tests across the laws: lowest / highest (the named law's value strictly below / above the others'),
  # increasing (strictly, in the listed order).  A part's keys select what its quantity reads: `at` (the
  # case whose seeded ensembles are read, one per law), `field` (a regime record), `models` or `model`,
  # `band` / `wob_band` (rpm / kN, inclusive), `flag`, `delta`, `window` (Hz).  The speed bands of the
  # maps are 40-70, 75-105 and 110-140 rpm.  Impact-induced torsion at a map point: contact with
  # S >= 0.4 (half the severity threshold; the text calls S = 0.634 at 160 kN / 105 rpm a moderate
  # torsional vibration induced by the contact).
  models_c100_80:
    figures: [fig_5_11_damping_models_100kN_80rpm]
    section: Sec. 5.3.2
    provenance: dissertation
    at: c100_80
    statement: >-
      At 100 kN and 80 rpm the bit converges to the top speed with every law; model 3 has the lowest
      radial amplitude and a secondary low frequency. Judged on the seeded ensembles of the case, one per
      law (medians): the amplitude is the largest radial displacement of the observation node over the
      clearance in the steady window, the low frequency the share of the radial displacement's variance
      below half the top speed (drillstring.regimes.radial_low_frequency_share).
    text: "converges for all; model 3 lowest amplitude, secondary low frequency"
    kind:
      - {part: every law converges to the top speed, quantity: ensemble_share, field: severe, is: false, above: 0.5}
      - {part: model 3 has the lowest radial amplitude, quantity: ensemble_median, field: max_radial_over_clearance_observation, lowest: polynomial}
      - {part: model 3 has the most low-frequency content, quantity: ensemble_median, field: radial_low_frequency_share, highest: polynomial}

  models_c220_40:
    figures: [fig_5_12_damping_models_220kN_40rpm]
    section: Sec. 5.3.2
    provenance: dissertation
    at: c220_40
    statement: >-
      At 220 kN and 40 rpm the stick-slip is severe with every law, and model 3 shows low-frequency lateral
      vibration (as for Fig. 5.11, on the ensembles of the case).
    text: "severe for all three; model 3 low-frequency vibration"
    kind:
      - {part: severe with every law, quantity: ensemble_share, field: severe, is: true, above: 0.5}
      - {part: model 3 has the most low-frequency content, quantity: ensemble_median, field: radial_low_frequency_share, highest: polynomial}

  models_c220_60:
    figures: [fig_5_13_damping_models_220kN_60rpm]
    section: Sec. 5.3.2
    provenance: dissertation
    at: c220_60
    statement: >-
      At 220 kN and 60 rpm the radial responses of the three laws are alike in the steady state while the
      torsional speeds differ strongly; the whirl spectrum is narrowest with model 3 and widest with model 2;
      model 3 penetrates the wall slightly more. On the ensembles of the case (medians): alike is a spread
      of the mean radial displacement (largest minus smallest law, over their mean) below 10 %, differ
      strongly a spread of S above 30 %; the spectrum's extent is the largest |f| reaching 1 % of its peak
      (drillstring.regimes.whirl_extent); the penetration is the largest radial displacement over the clearance.
    text: "radial alike, torsion very different; |theta_dot| 3 < 1 < 2; model 3 penetrates more"
    kind:
      - {part: radial responses alike, quantity: ensemble_relative_spread, field: mean_radial_over_clearance_observation, below: 0.1}
      - {part: torsional speeds differ strongly, quantity: ensemble_relative_spread, field: severity_index, above: 0.3}
      - {part: whirl spectrum widens from model 3 to 1 to 2, quantity: ensemble_median, field: whirl_extent_hz, increasing: [polynomial, rayleigh, adapted]}
      - {part: model 3 penetrates the wall most, quantity: ensemble_median, field: max_radial_over_clearance_observation, highest: polynomial}

  whirl_extent_model1:
    figures: [fig_5_13_damping_models_220kN_60rpm]
    section: Sec. 5.3.2
    provenance: dissertation
    statement: >-
      At 220 kN and 60 rpm the whirl spectrum of model 1 lies within |theta_dot| < 4.5. The text gives no
      unit; we read Hz (in rad/s model 3's bound of 2 would exclude the backward whirl near the rolling
      frequency, about -1.4 Hz). Judged on the ensemble median of the extent, within 25 % of the bound.
    text: "|theta_dot| < 4.5 (Hz)"
    value: {quantity: ensemble_median, at: c220_60, field: whirl_extent_hz, model: rayleigh, text: 4.5, rel: 0.25, unit: Hz}

  whirl_extent_model2:
    figures: [fig_5_13_damping_models_220kN_60rpm]
    section: Sec. 5.3.2
    provenance: dissertation
    statement: At 220 kN and 60 rpm the whirl spectrum of model 2 lies within |theta_dot| < 7.5 (as for model 1).
    text: "|theta_dot| < 7.5 (Hz)"
    value: {quantity: ensemble_median, at: c220_60, field: whirl_extent_hz, model: adapted, text: 7.5, rel: 0.25, unit: Hz}

  whirl_extent_model3:
    figures: [fig_5_13_damping_models_220kN_60rpm]
    section: Sec. 5.3.2
    provenance: dissertation
    statement: At 220 kN and 60 rpm the whirl spectrum of model 3 lies within |theta_dot| < 2 (as for model 1).
    text: "|theta_dot| < 2 (Hz)"
    value: {quantity: ensemble_median, at: c220_60, field: whirl_extent_hz, model: polynomial, text: 2.0, rel: 0.25, unit: Hz}

  map_model2_high_speed:
    figures: [fig_5_15_map_adapted]
    section: Sec. 5.3.3
    provenance: dissertation
    statement: >-
      Against model 1, model 2 (less damping at high frequency) shows more severe lateral vibration at high
      speeds: a larger share of contact and of backward whirl among the points at 110-140 rpm.
    text: "more severe lateral vibration at high speed"
    kind:
      - {part: more contact at 110-140 rpm, quantity: map_band_share, flag: contact, band: [110, 140], increasing: [rayleigh, adapted]}
      - {part: more backward whirl at 110-140 rpm, quantity: map_band_share, flag: backward_whirl, band: [110, 140], increasing: [rayleigh, adapted]}

  map_model3_low_speed:
    figures: [fig_5_16_map_polynomial]
    section: Sec. 5.3.3
    provenance: dissertation
    statement: >-
      Model 3 (over-damping of the high frequencies) confines the severe vibration to low speeds and has
      fewer regions of torsional vibration induced by impact than model 1: at least 90 % of its severe
      points lie at 40-70 rpm, and a smaller share of its points has contact with S >= 0.4.
    text: "severe only at low speed; few impact-induced torsion regions"
    kind:
      - {part: severe points at 40-70 rpm, quantity: map_flag_share_in_band, model: polynomial, flag: severe, band: [40, 70], at_least: 0.9}
      - {part: fewer impact-induced torsion points than model 1, quantity: map_band_share, flag: impact_torsion, torsion_level: 0.4, increasing: [polynomial, rayleigh]}

  map_model3_backward:
    figures: [fig_5_16_map_polynomial]
    section: Sec. 5.3.3
    provenance: dissertation
    statement: >-
      Model 3 reduces the region of backward whirl significantly, above all at high speed: the share of
      backward-whirl points orders 3 < 1 < 2, model 3's is at most three quarters of model 1's, and at
      110-140 rpm it is below model 1's.
    text: "backward whirl reduced significantly (3 < 1 < 2)"
    kind:
      - {part: backward whirl orders 3 < 1 < 2, quantity: map_band_share, flag: backward_whirl, increasing: [polynomial, rayleigh, adapted]}
      - {part: model 3 at most 3/4 of model 1, quantity: map_band_share_ratio, flag: backward_whirl, numerator: polynomial, denominator: rayleigh, at_most: 0.75}
      - {part: less backward whirl at 110-140 rpm than model 1, quantity: map_band_share, flag: backward_whirl, band: [110, 140], increasing: [polynomial, rayleigh]}

  frf_models_1_2_insensitive:
    figures: [fig_5_19_frf_rayleigh, fig_5_20_frf_adapted]
    section: Sec. 5.4.2
    provenance: dissertation
    statement: >-
      With models 1 and 2 no dispersion changes the frequency response much: even at delta = 0.5 the mean
      relative width of the non-proportional band (max / min - 1) stays below 25 %.
    text: "barely affected by delta"
    kind:
      - {part: narrow band at delta 0.5, quantity: frf_band_measure, models: [rayleigh, adapted], delta: 0.5, measure: width_nonprop, reduce: mean, below: 0.25}

  frf_gap_near_2hz:
    figures: [fig_5_19_frf_rayleigh]
    section: Sec. 5.4.2
    provenance: dissertation
    statement: >-
      With model 1 a small gap between the proportional and the non-proportional bands appears only at
      delta = 0.5, near 2 Hz. A gap is visible where the non-prop edges lie more than 10 % from the prop ones
      (drillstring.frf_analysis.FrfBands.gap); near 2 Hz is 1.5-2.5 Hz.
    text: "small gap only at delta = 0.5 near 2 Hz"
    kind:
      - {part: no visible gap at delta 0.1, quantity: frf_band_measure, model: rayleigh, delta: 0.1, measure: gap, reduce: max, at_most: 0.1}
      - {part: no visible gap at delta 0.3, quantity: frf_band_measure, model: rayleigh, delta: 0.3, measure: gap, reduce: max, at_most: 0.1}
      - {part: a visible gap near 2 Hz at delta 0.5, quantity: frf_band_measure, model: rayleigh, delta: 0.5, measure: gap, reduce: max, window: [1.5, 2.5], above: 0.1}
      - {part: no visible gap elsewhere at delta 0.5, quantity: frf_band_measure, model: rayleigh, delta: 0.5, measure: gap, reduce: max, window: [1.5, 2.5], outside: true, at_most: 0.1}

  frf_model3_end_of_interval:
    figures: [fig_5_21_frf_polynomial]
    section: Sec. 5.4.2
    provenance: dissertation
    statement: >-
      With model 3 the end of the interval (2.6-3 Hz) is sensitive to the uncertainties, and there the
      off-diagonal terms visibly widen the band: at delta = 0.5 its non-prop band there is wider than model
      1's and than its own below 1.8 Hz, and at least 1.5 times as wide as its prop band.
    text: "sensitive region near the end; off-diagonal terms widen the band"
    kind:
      - {part: wider than model 1 at the end, quantity: frf_band_measure, models: [rayleigh, polynomial], delta: 0.5, measure: width_nonprop, window: [2.6, 3.01], highest: polynomial}
      - {part: off-diagonal terms widen the band, quantity: frf_width_ratio, model: polynomial, delta: 0.5, window: [2.6, 3.01], at_least: 1.5}
      - {part: wider at the end than below 1.8 Hz, quantity: frf_width_end_over_start, model: polynomial, delta: 0.5, window: [2.6, 3.01], start: [0.0, 1.8], above: 1.0}

  pmap_two_zones:
    figures: [fig_5_22_probability_rayleigh]
    section: Sec. 5.4.3
    provenance: dissertation
    statement: >-
      The model-1 probability map of severe torsion has two well-defined zones, one always and one never
      severe: both exist and at most a quarter of the points are mixed (0 < P < 1).
    text: "two well-defined zones (always / never severe)"
    kind:
      - {part: an always-severe zone, quantity: pmap_stat, model: rayleigh, field: p_severe, reduce: always, above: 0}
      - {part: a never-severe zone, quantity: pmap_stat, model: rayleigh, field: p_severe, reduce: never, above: 0}
      - {part: few mixed points, quantity: pmap_stat, model: rayleigh, field: p_severe, reduce: mixed_share, at_most: 0.25}

  pmap_severe_near_resonance:
    figures: [fig_5_22_probability_rayleigh]
    section: Sec. 5.4.3
    provenance: dissertation
    statement: >-
      Near the lateral natural frequencies the random damping gives a small chance of severe torsion: some
      point on a resonance (the linear steady unbalance orbit of the model-1 map reaching the clearance)
      has 0 < P(severe) <= 0.5.
    text: "small chance of severe torsion near the lateral natural frequencies"
    kind:
      - {part: small P(severe) on a resonance, quantity: pmap_stat, model: rayleigh, field: p_severe, resonance: true, reduce: small, above: 0}

  pmap_impact_severe:
    figures: [fig_5_22_probability_rayleigh]
    section: Sec. 5.4.3
    provenance: dissertation
    statement: >-
      On the model-1 probability map the severe torsion caused by impact (severe and in contact in the same
      sample) is likelier at low speed (40-70 rpm) than at high speed (110-140 rpm), and at high W_ob
      (180-220 kN) the impact lowers the chance of severe torsion (P(severe | contact) < P(severe | no contact)).
    text: "impact-driven P(severe) larger at low speed; reduced by impact at high W_ob"
    kind:
      - {part: impact-driven severe torsion likelier at low speed, quantity: pmap_mean_difference, model: rayleigh, field: p_severe_contact, first: {band: [40, 70]}, second: {band: [110, 140]}, above: 0}
      - {part: impact lowers P(severe) at high W_ob, quantity: pmap_severe_given_contact_minus_without, model: rayleigh, wob_band: [180, 220], below: 0}

  pmap_backward_resonance:
    figures: [fig_5_22_probability_rayleigh]
    section: Sec. 5.4.3
    provenance: dissertation
    statement: >-
      On the model-1 probability map backward whirl appears near the resonances and becomes less likely
      towards the stick-slip zone: mean P(backward) is higher on the resonance points than off them, and
      lower at 40-70 rpm than at 75-140 rpm.
    text: "P(backward) near resonance, falling towards the stick-slip zone"
    kind:
      - {part: backward whirl on the resonances, quantity: pmap_mean_difference, model: rayleigh, field: p_backward, first: {resonance: true}, second: {resonance: false}, above: 0}
      - {part: less backward whirl at low speed, quantity: pmap_mean_difference, model: rayleigh, field: p_backward, first: {band: [40, 70]}, second: {band: [75, 140]}, below: 0}

  pmap_model2_larger:
    figures: [fig_5_23_probability_adapted]
    section: Sec. 5.4.3
    provenance: dissertation
    statement: >-
      Model 2 shows the effects of model 1 on a larger scale, with more contact-driven severe torsion at low
      speed: against model 1, a higher mean P(backward), more mixed points of P(severe), and a higher mean
      P(severe and contact) at 40-70 rpm.
    text: "every effect of model 1 on a larger scale; more contact-driven severe torsion at low speed"
    kind:
      - {part: more backward whirl, quantity: pmap_stat, models: [rayleigh, adapted], field: p_backward, reduce: mean, increasing: [rayleigh, adapted]}
      - {part: more mixed points, quantity: pmap_stat, models: [rayleigh, adapted], field: p_severe, reduce: mixed, increasing: [rayleigh, adapted]}
      - {part: more contact-driven severe torsion at low speed, quantity: pmap_stat, models: [rayleigh, adapted], field: p_severe_contact, band: [40, 70], reduce: mean, increasing: [rayleigh, adapted]}

  pmap_model3:
    figures: [fig_5_24_probability_polynomial]
    section: Sec. 5.4.3
    provenance: dissertation
    statement: >-
      Model 3 has little contact-induced severe torsion despite a high chance of backward whirl, and less
      backward whirl at high speed: against model 1, a lower mean P(severe and contact); some point with
      P(backward) >= 0.5; a lower mean P(backward) at 110-140 rpm.
    text: "little contact-induced severe torsion despite high P(backward); less backward whirl at high speed"
    kind:
      - {part: less contact-induced severe torsion, quantity: pmap_stat, models: [polynomial, rayleigh], field: p_severe_contact, reduce: mean, increasing: [polynomial, rayleigh]}
      - {part: a high chance of backward whirl somewhere, quantity: pmap_stat, model: polynomial, field: p_backward, reduce: max, at_least: 0.5}
      - {part: less backward whirl at 110-140 rpm, quantity: pmap_stat, models: [polynomial, rayleigh], field: p_backward, band: [110, 140], reduce: mean, increasing: [polynomial, rayleigh]}
