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

# Words the text uses in several claims, defined once; a part's bound "definitions.<name>" reads them.
definitions:
  # "visible", "visibly": a relative change (a gap, a widening) of more than 10 % of the quantity it changes.
  # Our reading: about the smallest difference a reader sees between two curves on the text's linear axes.
  visible: 0.1

# The date of the paper run whose verdicts the README, the manuscript and the site quote; the changes
# dated after it are the ones the next paper run judges for the first time (the report lists them with
# the verdicts of the old and the new rule).
paper_run_of_record: "2026-12-23"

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
    discriminates: {value: true, reason: "a wrong torsional stiffness, inertia or BHA mass moves the first torsional frequency off the shaft estimate"}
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
    discriminates: {value: false, reason: "the open 5 Hz threshold was chosen from this very sentence (docs/model_notes.md), so the count holds by construction"}
    statement: More than a hundred and fifty lateral natural frequencies per direction lie below the 5 Hz threshold.
    text: "more than 150"
    value: {quantity: lateral_modes_below_threshold, text: 150, above: 150, unit: modes}

  mac_mesh_3n:
    figures: [fig_5_4_mac]
    section: Sec. 5.1
    provenance: dissertation
    discriminates: {value: true, reason: "a mesh that converged faster or slower than the text's would move the mode where the subspace MAC drops"}
    statement: >-
      Against mesh 5n, mesh 3n starts to diverge close to the 140th lateral mode. Diverge is read as
      the first mode whose MAC falls below the text's 0.99 (analysis.mac_converged, Sec. 5.1), with each
      group of near-degenerate modes (frequencies within drillstring.modal.DEGENERATE_TOLERANCE) compared
      as one subspace: a rotation of the two shapes inside their common span is no divergence.
    text: "close to mode 140"
    mesh: 3n
    value: {quantity: mac_subspace_first_divergent_mode, text: 140, rel: 0.15, unit: mode}

  mac_mesh_4n:
    figures: [fig_5_4_mac]
    section: Sec. 5.1
    provenance: dissertation
    discriminates: {value: true, reason: "as for mesh 3n"}
    statement: >-
      Against mesh 5n, the first signs of divergence of mesh 4n are close to the 200th mode (read as for
      mesh 3n: the subspace MAC at the text's 0.99). A mesh that never diverges among the compared modes
      counts as diverging just after the last of them.
    text: "close to mode 200"
    mesh: 4n
    value: {quantity: mac_subspace_first_divergent_mode, text: 200, rel: 0.15, unit: mode}

  polynomial_interpolates:
    figures: [fig_4_1_damping_fits]
    section: Sec. 4.1
    provenance: dissertation
    discriminates: {value: true, reason: "a wrong form of Eq. 4.12 (exponents, the factor of the series) still passes through the kept points but not near the left-out ones"}
    root_cause: table_4_1_rounding
    statement: >-
      Leaving points 2 and 3 of Table 4.1 out of the third model's fit (Eq. 4.12, k = 3) "did not present
      discrepancies": the curve through the four kept points passes close to the two dropped ones.
      Judged at the dropped points (the largest relative error of the fit against the table): no visible
      discrepancy in kind (at most 10 %, about a marker's size on the log axes of Fig. 4.1), and in value
      within the rounding of Table 4.1 (two significant digits: half a unit of the last digit of 0.20 %,
      2.5 %).
    text: "no discrepancy at the dropped points 2 and 3 (0.20 %, 0.27 %)"
    kind:
      - {part: no visible discrepancy at the dropped points, quantity: polynomial_dropped_point_error, at_most: 0.1}
    value: {quantity: polynomial_dropped_point_error, text: 0.0, within: [0.0, 0.025], unit: "-"}

  c100_80:
    figures: [fig_5_8_bit_speed_cases, fig_5_9_whirl_cases]
    section: Sec. 5.3.1
    provenance: dissertation
    discriminates: {value: true, reason: "a wrong bit-rock or contact model could put this point in stick-slip or contact"}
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
    discriminates: {value: true, reason: "the value of S at a severe point depends on the bit-rock law and the torsional model"}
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
    discriminates: {value: true, reason: "backward whirl in permanent contact is not generic: most points of the map have neither"}
    root_cause: contact_drains_torsion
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
    discriminates: {value: true, reason: "the order stick-slip, impact, backward whirl can fail in each of its three steps"}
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
    discriminates: {value: true, reason: "the onset of stick-slip could be flat or rise with speed for another bit-rock law"}
    root_cause: contact_drains_torsion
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
    discriminates: {value: true, reason: "contact could sit off the resonances (stick-slip-driven) or everywhere, as the former start-up gave"}
    root_cause: stick_slip_drives_contact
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
    discriminates: {value: false, reason: "tests only the random germ: |G_ii - 1| is the same for every law, so no damping model can fail it"}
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
    discriminates: {value: false, reason: "as for delta = 0.1: a property of the random germ alone"}
    delta: 0.3
    statement: With delta = 0.3 the maximum relative error lies roughly between 5 and 10 % (as above).
    text: "5-10 %"
    value: {quantity: dispersion_median_error_range, text: "5-10 %", within: [0.05, 0.10], unit: "-"}

  dispersion_error_0.5:
    figures: [fig_5_17_dispersion_error]
    section: Sec. 5.4.1
    provenance: dissertation
    discriminates: {value: false, reason: "as for delta = 0.1: a property of the random germ alone"}
    delta: 0.5
    statement: With delta = 0.5 the maximum relative error lies between 10 and 20 % (as above).
    text: "10-20 %"
    value: {quantity: dispersion_median_error_range, text: "10-20 %", within: [0.10, 0.20], unit: "-"}

  time_step_full:
    figures: [fig_5_5_complete_vs_simplified_220kN_40rpm, fig_5_6_complete_vs_simplified_100kN_80rpm,
              fig_5_7_complete_vs_simplified_220kN_60rpm]
    section: Sec. 5, App. D
    provenance: project
    discriminates: {value: false, reason: "the integrator refuses a step above the stability limit, so a run that exists passes; stability is not the convergence the text claims"}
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
    discriminates: {value: false, reason: "as for the full model: the integrator enforces it"}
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
    discriminates: {value: true, reason: "the ordering of the laws' amplitudes and low-frequency content can come out either way"}
    at: c100_80
    statement: >-
      At 100 kN and 80 rpm the bit converges to the top speed with every law; model 3 has the lowest
      radial amplitude and a secondary low frequency. Judged on the seeded ensembles of the case, one per
      law (medians): the amplitude is the largest radial displacement of the observation node over the
      clearance in the steady window, the low frequency the share of the radial displacement's variance
      below half the top speed over the settled window, from three decay times 1 / (xi_1 omega_1) of the
      slowest lateral mode on (drillstring.regimes.radial_low_frequency_share_settled; not computed where
      the run is shorter).
    text: "converges for all; model 3 lowest amplitude, secondary low frequency"
    kind:
      - {part: every law converges to the top speed, quantity: ensemble_share, field: severe, is: false, above: 0.5}
      - {part: model 3 has the lowest radial amplitude, quantity: ensemble_median, field: max_radial_over_clearance_observation, lowest: polynomial}
      - {part: model 3 has the most low-frequency content, quantity: ensemble_median, field: radial_low_frequency_share_settled, highest: polynomial}

  models_c220_40:
    figures: [fig_5_12_damping_models_220kN_40rpm]
    section: Sec. 5.3.2
    provenance: dissertation
    discriminates: {value: true, reason: "a law could end the stick-slip or remove the low-frequency content"}
    at: c220_40
    statement: >-
      At 220 kN and 40 rpm the stick-slip is severe with every law, and model 3 shows low-frequency lateral
      vibration (as for Fig. 5.11, on the ensembles of the case, over the settled window).
    text: "severe for all three; model 3 low-frequency vibration"
    kind:
      - {part: severe with every law, quantity: ensemble_share, field: severe, is: true, above: 0.5}
      - {part: model 3 has the most low-frequency content, quantity: ensemble_median, field: radial_low_frequency_share_settled, highest: polynomial}

  models_c220_60:
    figures: [fig_5_13_damping_models_220kN_60rpm]
    section: Sec. 5.3.2
    provenance: dissertation
    discriminates: {value: true, reason: "each part compares the laws, which can order either way"}
    root_cause: contact_drains_torsion
    at: c220_60
    statement: >-
      At 220 kN and 60 rpm the radial responses of the three laws are alike in the steady state while the
      torsional speeds differ strongly; the whirl spectrum is narrowest with model 3 and widest with model 2;
      model 3 penetrates the wall slightly more. On the ensembles of the case (medians): alike is a spread
      of the mean radial displacement (largest minus smallest law, over their mean) below 10 %, differ
      strongly a spread of S above 30 %; the spectrum's extent is read on the windowed spectrum above its
      leakage floor (drillstring.regimes.whirl_extent_windowed, as for whirl_extent_model1); the penetration is
      the largest radial displacement over the clearance.
    text: "radial alike, torsion very different; |theta_dot| 3 < 1 < 2; model 3 penetrates more"
    kind:
      - {part: radial responses alike, quantity: ensemble_relative_spread, field: mean_radial_over_clearance_observation, below: 0.1}
      - {part: torsional speeds differ strongly, quantity: ensemble_relative_spread, field: severity_index, above: 0.3}
      - {part: whirl spectrum widens from model 3 to 1 to 2, quantity: ensemble_median, field: whirl_extent_windowed_hz, increasing: [polynomial, rayleigh, adapted]}
      - {part: model 3 penetrates the wall most, quantity: ensemble_median, field: max_radial_over_clearance_observation, highest: polynomial}

  whirl_extent_model1:
    figures: [fig_5_13_damping_models_220kN_60rpm]
    section: Sec. 5.3.2
    provenance: dissertation
    discriminates: {value: true, reason: "the extent of a windowed spectrum above its own floor depends on how the law damps the high frequencies"}
    statement: >-
      At 220 kN and 60 rpm the whirl spectrum of model 1 lies within |theta_dot| < 4.5. The text gives no
      unit; we read Hz (in rad/s model 3's bound of 2 would exclude the backward whirl near the rolling
      frequency, about -1.4 Hz). The extent is read on a Hann-windowed spectrum of the steady window, at a
      level above that spectrum's own leakage floor (drillstring.regimes.windowed_whirl_extent); the bound
      is one-sided, as the text's "contained within": the ensemble median of the extent at or below it.
    text: "|theta_dot| < 4.5 (Hz)"
    value: {quantity: ensemble_median, at: c220_60, field: whirl_extent_windowed_hz, model: rayleigh, text: 4.5, within: [0.0, 4.5], unit: Hz}

  whirl_extent_model2:
    figures: [fig_5_13_damping_models_220kN_60rpm]
    section: Sec. 5.3.2
    provenance: dissertation
    discriminates: {value: true, reason: "as for model 1"}
    statement: At 220 kN and 60 rpm the whirl spectrum of model 2 lies within |theta_dot| < 7.5 (as for model 1, one-sided).
    text: "|theta_dot| < 7.5 (Hz)"
    value: {quantity: ensemble_median, at: c220_60, field: whirl_extent_windowed_hz, model: adapted, text: 7.5, within: [0.0, 7.5], unit: Hz}

  whirl_extent_model3:
    figures: [fig_5_13_damping_models_220kN_60rpm]
    section: Sec. 5.3.2
    provenance: dissertation
    discriminates: {value: true, reason: "as for model 1; model 3's bound is the tightest"}
    root_cause: torsional_sideband_sets_extent
    statement: At 220 kN and 60 rpm the whirl spectrum of model 3 lies within |theta_dot| < 2 (as for model 1, one-sided).
    text: "|theta_dot| < 2 (Hz)"
    value: {quantity: ensemble_median, at: c220_60, field: whirl_extent_windowed_hz, model: polynomial, text: 2.0, within: [0.0, 2.0], unit: Hz}

  map_model2_high_speed:
    figures: [fig_5_15_map_adapted]
    section: Sec. 5.3.3
    provenance: dissertation
    discriminates: {value: true, reason: "the two laws' maps can order either way at high speed"}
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
    discriminates: {value: true, reason: "model 3's severe points and impact-induced torsion can lie anywhere on its map"}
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
    discriminates: {value: true, reason: "the share of backward whirl can order either way across the laws"}
    root_cause: stick_slip_drives_contact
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
    discriminates: {value: true, reason: "read at the resolved resonances, where damping sets the peak, a law that amplifies the dispersion there fails"}
    statement: >-
      With models 1 and 2 no dispersion changes the frequency response much: even at delta = 0.5 the mean
      relative width of the non-proportional band (max / min - 1) at the natural frequencies stays below
      25 %. Read at the resonances, where the damping sets the response, on the adaptive grid that puts at
      least five points across every half-power band (drillstring.stochastic.frf_frequency_grid).
    text: "barely affected by delta"
    kind:
      - {part: narrow band at the resonances at delta 0.5, quantity: frf_band_width_at_resonances, models: [rayleigh, adapted], delta: 0.5, response: nonprop, reduce: mean, below: 0.25}

  frf_gap_near_2hz:
    figures: [fig_5_19_frf_rayleigh]
    section: Sec. 5.4.2
    provenance: dissertation
    discriminates: {value: true, reason: "the gap could appear at another dispersion or frequency"}
    root_cause: germ_dispersion_small
    statement: >-
      With model 1 a small gap between the proportional and the non-proportional bands appears only at
      delta = 0.5, near 2 Hz. A gap is visible where the non-prop edges lie farther from the prop ones than
      definitions.visible (drillstring.frf_analysis.FrfBands.gap); near 2 Hz is 1.5-2.5 Hz.
    text: "small gap only at delta = 0.5 near 2 Hz"
    kind:
      - {part: no visible gap at delta 0.1, quantity: frf_band_measure, model: rayleigh, delta: 0.1, measure: gap, reduce: max, at_most: definitions.visible}
      - {part: no visible gap at delta 0.3, quantity: frf_band_measure, model: rayleigh, delta: 0.3, measure: gap, reduce: max, at_most: definitions.visible}
      - {part: a visible gap near 2 Hz at delta 0.5, quantity: frf_band_measure, model: rayleigh, delta: 0.5, measure: gap, reduce: max, window: [1.5, 2.5], above: definitions.visible}
      - {part: no visible gap elsewhere at delta 0.5, quantity: frf_band_measure, model: rayleigh, delta: 0.5, measure: gap, reduce: max, window: [1.5, 2.5], outside: true, at_most: definitions.visible}

  frf_model3_end_of_interval:
    figures: [fig_5_21_frf_polynomial]
    section: Sec. 5.4.2
    provenance: dissertation
    discriminates: {value: true, reason: "the widening could be absent, or as large for model 1"}
    root_cause: germ_dispersion_small
    statement: >-
      With model 3 the end of the interval (2.6-3 Hz) is sensitive to the uncertainties, and there the
      off-diagonal terms visibly widen the band: at delta = 0.5 its non-prop band there is wider than model
      1's and than its own below 1.8 Hz, at least 1.5 times as wide as its prop band, and visibly wide (a mean
      relative width above definitions.visible, the one meaning of "visible" of the registry).
    text: "sensitive region near the end; off-diagonal terms widen the band"
    kind:
      - {part: wider than model 1 at the end, quantity: frf_band_measure, models: [rayleigh, polynomial], delta: 0.5, measure: width_nonprop, window: [2.6, 3.01], highest: polynomial}
      - {part: off-diagonal terms widen the band, quantity: frf_width_ratio, model: polynomial, delta: 0.5, window: [2.6, 3.01], at_least: 1.5}
      - {part: wider at the end than below 1.8 Hz, quantity: frf_width_end_over_start, model: polynomial, delta: 0.5, window: [2.6, 3.01], start: [0.0, 1.8], above: 1.0}
      - {part: visibly wide at the end, quantity: frf_band_measure, model: polynomial, delta: 0.5, measure: width_nonprop, window: [2.6, 3.01], reduce: mean, above: definitions.visible}

  pmap_two_zones:
    figures: [fig_5_22_probability_rayleigh]
    section: Sec. 5.4.3
    provenance: dissertation
    discriminates: {value: true, reason: "random damping could blur the zones into mixed points"}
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
    discriminates: {value: true, reason: "no point on a resonance need have a small non-zero P(severe)"}
    root_cause: contact_drains_torsion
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
    discriminates: {value: true, reason: "impact can raise or lower P(severe) in either band"}
    root_cause: contact_drains_torsion
    statement: >-
      On the model-1 probability map the impact causes severe torsion at low speed, more there than at high
      speed, and lowers the chance of it at high W_ob. What the contact does is read at the same point: at
      each point where some samples touch the wall and others do not (the random damping decides which),
      P(severe | contact) - P(severe | no contact), averaged over such points of a stratum: 40-70 rpm (above
      zero), 40-70 against 110-140 rpm (larger), and 180-220 kN (below zero).
    text: "impact-driven P(severe) larger at low speed; reduced by impact at high W_ob"
    kind:
      - {part: contact raises P(severe) at low speed, quantity: pmap_contact_raise, model: rayleigh, band: [40, 70], above: 0}
      - {part: it raises it more at low than at high speed, quantity: pmap_contact_raise, model: rayleigh, band: [40, 70], minus: {band: [110, 140]}, above: 0}
      - {part: impact lowers P(severe) at high W_ob, quantity: pmap_contact_raise, model: rayleigh, wob_band: [180, 220], below: 0}

  pmap_backward_resonance:
    figures: [fig_5_22_probability_rayleigh]
    section: Sec. 5.4.3
    provenance: dissertation
    discriminates: {value: true, reason: "P(backward) can be higher off the resonances or at low speed, as our maps show"}
    root_cause: stick_slip_drives_contact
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
    discriminates: {value: true, reason: "each part compares two laws, which can order either way"}
    root_cause: germ_dispersion_small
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
    discriminates: {value: true, reason: "each part compares two laws or bounds a probability"}
    root_cause: stick_slip_drives_contact
    statement: >-
      Model 3 has little contact-induced severe torsion despite a high chance of backward whirl, and less
      backward whirl at high speed: against model 1, a lower mean P(severe and contact); some point with
      P(backward) >= 0.5; a lower mean P(backward) at 110-140 rpm.
    text: "little contact-induced severe torsion despite high P(backward); less backward whirl at high speed"
    kind:
      - {part: less contact-induced severe torsion, quantity: pmap_stat, models: [polynomial, rayleigh], field: p_severe_contact, reduce: mean, increasing: [polynomial, rayleigh]}
      - {part: a high chance of backward whirl somewhere, quantity: pmap_stat, model: polynomial, field: p_backward, reduce: max, at_least: 0.5}
      - {part: less backward whirl at 110-140 rpm, quantity: pmap_stat, models: [polynomial, rayleigh], field: p_backward, band: [110, 140], reduce: mean, increasing: [polynomial, rayleigh]}

  # ------------------------------------------------------------ second round (issue 37): the claims that had no entry
  # Pair claims compare two stored runs of one drilling case (quantity pair_measure): complete_simplified
  # is Sec. 5.2 (the full-DOF model with and without the geometric forces of Eqs. 3.42-3.44),
  # reduced_complete is App. D (the 500-mode model of the simplified string, Rayleigh damping, against the
  # complete full-DOF model).  Two runs part at the first instant their bit speeds differ by more than 10 %
  # of the top speed, or their radial displacements by more than 10 % of the larger peak
  # (drillstring.claim_quantities.parting_time; our definition).  "Alike" is a difference of S below 10 %
  # (of the larger S, at least 0.1) and of the steady mean r / r_c below 10 % (our definition), with the same
  # regime flags.
  complete_simplified_c220_40:
    figures: [fig_5_5_complete_vs_simplified_220kN_40rpm]
    section: Sec. 5.2
    provenance: dissertation
    discriminates: {value: true, reason: "the geometric forces of the unbalance could change the stick-slip or the whirl"}
    at: c220_40
    pair: complete_simplified
    statement: >-
      At 220 kN and 40 rpm (severe stick-slip, forward whirl) the geometric forces make no sensible difference:
      the complete and the simplified model have the same regime, alike S and alike radial amplitude.
    text: "no sensible impact of the nonlinear forces"
    kind:
      - {part: same regime, quantity: pair_measure, measure: same_regime, fields: [severe, backward_whirl, contact], equals: true}
      - {part: alike torsion, quantity: pair_measure, measure: severity_difference, below: 0.1}
      - {part: alike radial amplitude, quantity: pair_measure, measure: mean_radial_difference, below: 0.1}

  complete_simplified_c100_80:
    figures: [fig_5_6_complete_vs_simplified_100kN_80rpm]
    section: Sec. 5.2
    provenance: dissertation
    discriminates: {value: true, reason: "as at 220 kN / 40 rpm, for a point without stick-slip"}
    at: c100_80
    pair: complete_simplified
    statement: >-
      At 100 kN and 80 rpm (no severe torsion, forward whirl) the nonlinear forces have no major effect
      (the same three parts as at 220 kN and 40 rpm).
    text: "no major effect of the nonlinearities"
    kind:
      - {part: same regime, quantity: pair_measure, measure: same_regime, fields: [severe, backward_whirl, contact], equals: true}
      - {part: alike torsion, quantity: pair_measure, measure: severity_difference, below: 0.1}
      - {part: alike radial amplitude, quantity: pair_measure, measure: mean_radial_difference, below: 0.1}

  complete_simplified_c220_60:
    figures: [fig_5_7_complete_vs_simplified_220kN_60rpm]
    section: Sec. 5.2
    provenance: dissertation
    discriminates: {value: true, reason: "the runs could part before any impact, or never, or end in different regimes"}
    at: c220_60
    pair: complete_simplified
    statement: >-
      At 220 kN and 60 rpm the two models part after a few seconds, because the string hits the wall, yet the
      simplified model finds the same impact, the severe stick-slip before it and the whirl regime: the runs
      part, not before the earlier first contact; the first contacts lie within 1 s of each other; and the
      flags severe-before-contact, backward whirl and contact agree.
    text: "diverge after the impact; same impact, stick-slip and whirl regime"
    kind:
      - {part: the runs part, quantity: pair_measure, measure: parted, equals: true}
      - {part: they part after the first impact, quantity: pair_measure, measure: parting_after_contact_s, at_least: 0.0}
      - {part: the same first impact, quantity: pair_measure, measure: first_contact_difference_s, at_most: 1.0}
      - {part: same regime, quantity: pair_measure, measure: same_regime, fields: [severe_before_contact, backward_whirl, contact], equals: true}

  reduced_complete_c100_80:
    figures: [fig_d_1_full_vs_reduced_100kN_80rpm]
    section: App. D
    provenance: dissertation
    discriminates: {value: true, reason: "a basis of 500 modes can miss the dynamics (a missing mode, a wrong torsional basis)"}
    at: c100_80
    pair: reduced_complete
    statement: >-
      At 100 kN and 80 rpm the reduced model gives results coherent with the complete model (alike, as in
      Sec. 5.2).
    text: "coherent results"
    kind:
      - {part: same regime, quantity: pair_measure, measure: same_regime, fields: [severe, backward_whirl, contact], equals: true}
      - {part: alike torsion, quantity: pair_measure, measure: severity_difference, below: 0.1}
      - {part: alike radial amplitude, quantity: pair_measure, measure: mean_radial_difference, below: 0.1}

  reduced_complete_c220_40:
    figures: [fig_d_2_full_vs_reduced_220kN_40rpm]
    section: App. D
    provenance: dissertation
    discriminates: {value: true, reason: "the reduced stick-slip could differ in period or drift by whole cycles"}
    root_cause: marginal_contact_220_40
    at: c220_40
    pair: reduced_complete
    statement: >-
      At 220 kN and 40 rpm the reduced and the complete model behave alike overall, with a small phase lag
      that grows with time: the same regime; stick-slip periods within 10 %; the lag of the bit speed over the
      steady window at most a quarter of a cycle, and larger, by more than 0.02 cycles (above the output
      sampling's resolution of the lag), than over the window of the same length after the start-up (from a
      fifth of the run on).
    text: "similar overall; a small phase angle after some time"
    kind:
      - {part: same regime, quantity: pair_measure, measure: same_regime, fields: [severe, backward_whirl, contact], equals: true}
      - {part: alike stick-slip period, quantity: pair_measure, measure: period_difference, below: 0.1}
      - {part: a small lag, quantity: pair_measure, measure: phase_lag_late_cycles, within: [-0.25, 0.25]}
      - {part: the lag grows, quantity: pair_measure, measure: phase_lag_growth_cycles, above: 0.02}

  reduced_complete_c220_60:
    figures: [fig_d_3_full_vs_reduced_220kN_60rpm]
    section: App. D
    provenance: dissertation
    discriminates: {value: true, reason: "as for the complete and simplified models at this point"}
    root_cause: reduced_stick_slip_drift
    at: c220_60
    pair: reduced_complete
    statement: >-
      At 220 kN and 60 rpm the reduced and the complete model part after the impact but stay qualitatively
      equivalent (the parts of the Sec. 5.2 claim at this point).
    text: "diverge after the impact; qualitatively equivalent"
    kind:
      - {part: the runs part, quantity: pair_measure, measure: parted, equals: true}
      - {part: they part after the first impact, quantity: pair_measure, measure: parting_after_contact_s, at_least: 0.0}
      - {part: the same first impact, quantity: pair_measure, measure: first_contact_difference_s, at_most: 1.0}
      - {part: same regime, quantity: pair_measure, measure: same_regime, fields: [severe_before_contact, backward_whirl, contact], equals: true}

  # Fig. 4.1: the laws against each other.  The high band runs from the fourth point of Table 4.1 (w* = 15.7)
  # to the frequency threshold; the low band from the first to the second point (w* 1-3.97).
  fig41_model2_lower_high:
    figures: [fig_4_1_damping_fits]
    section: Sec. 4.1
    provenance: dissertation
    discriminates: {value: true, reason: "a wrong design matrix of Eqs. 4.9-4.10 could put model 2 above model 1"}
    root_cause: damping_fits_cross
    statement: >-
      Model 2 gives smaller damping ratios than model 1 (Rayleigh) at the higher frequencies: below it over the
      whole high band.
    text: "model 2 smaller at higher frequencies"
    kind:
      - {part: model 2 below model 1 at high frequency, quantity: damping_ratio_relative_gap, first: adapted, second: rayleigh, wstar: [15.7, threshold], reduce: max, below: 0.0}

  fig41_model2_higher_low:
    figures: [fig_4_1_damping_fits]
    section: Sec. 4.1
    provenance: dissertation
    discriminates: {value: true, reason: "as for the high band"}
    root_cause: damping_fits_cross
    statement: >-
      Model 2 gives slightly greater damping ratios than model 1 at the lower frequencies: above it over the
      whole low band, by at most a quarter ("slightly", our reading).
    text: "model 2 slightly greater at lower frequencies"
    kind:
      - {part: model 2 above model 1 at low frequency, quantity: damping_ratio_relative_gap, first: adapted, second: rayleigh, wstar: [1.0, 3.97], reduce: min, above: 0.0}
      - {part: only slightly, quantity: damping_ratio_relative_gap, first: adapted, second: rayleigh, wstar: [1.0, 3.97], reduce: max, at_most: 0.25}

  # Sec. 5.1: a family has converged on a mesh when every natural frequency of the finest mesh below the
  # threshold is matched within 1 % (our level; the text reads convergence off Fig. 5.2).
  torsional_converged_mesh_n:
    figures: [fig_5_2_natural_frequencies]
    section: Sec. 5.1
    provenance: dissertation
    discriminates: {value: true, reason: "a too coarse first mesh would leave the torsional frequencies off by more than 1 %"}
    statement: The torsional natural frequencies below the threshold have converged with the first mesh (n).
    text: "torsional frequencies converge with mesh n"
    kind:
      - {part: mesh n within 1 %, quantity: mesh_frequency_difference, family: torsional, mesh: n, below: 0.01}

  lateral_converged_mesh_2n:
    figures: [fig_5_2_natural_frequencies]
    section: Sec. 5.1
    provenance: dissertation
    discriminates: {value: true, reason: "the lateral frequencies could converge already on mesh n, or only later"}
    statement: >-
      The lateral natural frequencies converge only from the second mesh on (2n): mesh n misses some by more
      than 1 %, mesh 2n none.
    text: "lateral frequencies converge only with mesh 2n"
    kind:
      - {part: mesh n not converged, quantity: mesh_frequency_difference, family: lateral, mesh: n, at_least: 0.01}
      - {part: mesh 2n converged, quantity: mesh_frequency_difference, family: lateral, mesh: 2n, below: 0.01}

  few_torsional_below_threshold:
    figures: [fig_5_2_natural_frequencies]
    section: Sec. 5.1
    provenance: dissertation
    discriminates: {value: true, reason: "the threshold was chosen from the lateral count, not the torsional one, which the string's torsional stiffness sets"}
    statement: >-
      Only some torsional natural frequencies lie below the threshold, against more than 150 lateral ones: at
      most a tenth as many ("some", our reading).
    text: "only some torsional frequencies below the threshold"
    kind:
      - {part: a tenth of the lateral count at most, quantity: torsional_over_lateral_below_threshold, at_most: 0.1}
      - {part: some, quantity: torsional_over_lateral_below_threshold, above: 0.0}

  mac_meshes_n_2n_diverge:
    figures: [fig_5_4_mac]
    section: Sec. 5.1
    provenance: dissertation
    discriminates: {value: true, reason: "the coarse meshes could match the reference's modes throughout"}
    statement: Against the reference mesh, the coarse meshes n and 2n diverge among the compared lateral modes (MAC below the text's 0.99).
    text: "meshes n and 2n diverge"
    kind:
      - {part: mesh n diverges, quantity: mac_diverges, mesh: n, equals: true}
      - {part: mesh 2n diverges, quantity: mac_diverges, mesh: 2n, equals: true}

  # Eq. 5.4 and the whirl direction: on the seeded ensembles of the cases (a part holds in more than the quorum).
  rolling_whirl_frequency:
    figures: [fig_5_9_whirl_cases]
    section: Sec. 5.3.3, Eq. 5.4
    provenance: dissertation
    discriminates: {value: true, reason: "a contact that slides instead of rolling whirls at another frequency"}
    root_cause: contact_slides
    case: c160_105
    statement: >-
      Where the string rolls on the wall, the backward whirl frequency follows the geometric relation of
      Eq. 5.4, -Omega R_o / r_c: at 160 kN and 105 rpm (permanent contact) the dominant whirl frequency lies
      within 10 % of it.
    text: "pure rolling: whirl at -Omega R_o / r_c (Eq. 5.4)"
    kind:
      - {part: whirl at the rolling frequency, quantity: whirl_over_rolling, within: [0.9, 1.1]}

  forward_whirl_synchronous:
    figures: [fig_5_9_whirl_cases]
    section: Sec. 5.3.1
    provenance: dissertation
    discriminates: {value: true, reason: "the unbalance response could whirl at another frequency than the rotation"}
    case: c100_80
    statement: >-
      Forward whirl is synchronous: at 100 kN and 80 rpm the dominant whirl frequency lies within 5 % of the
      top speed in Hz.
    text: "forward whirl at the rotation speed"
    kind:
      - {part: whirl at the top speed, quantity: whirl_over_top_speed, within: [0.95, 1.05]}

  forward_whirl_law_matters_little:
    figures: [fig_5_11_damping_models_100kN_80rpm]
    section: Sec. 5.3.2
    provenance: dissertation
    discriminates: {value: true, reason: "the laws' damping of the synchronous mode could differ enough to move the orbit"}
    at: c100_80
    statement: >-
      With forward whirl the lateral law changes the response only a little ("an overall behaviour is
      maintained, minor effects"): at 100 kN and 80 rpm the laws' mean radial displacements differ by less than
      10 % of their mean (ensemble medians) and none is severe.
    text: "overall behaviour maintained, minor effects"
    kind:
      - {part: alike radial response, quantity: ensemble_relative_spread, field: mean_radial_over_clearance_observation, below: 0.1}
      - {part: no law severe, quantity: ensemble_share, field: severe, is: false, above: 0.5}

  map_impact_torsion_exists:
    figures: [mechanisms]
    section: Sec. 5.3.3
    provenance: dissertation
    discriminates: {value: true, reason: "torsion the wall causes is not generic: stick-slip that touches the wall does not count"}
    root_cause: contact_drains_torsion
    statement: >-
      Some points of the model-1 map show torsional vibration, severe or not, caused by the lateral impact:
      at some point the map's run has S >= 0.4 while the same point without the wall (drillstring.mechanisms)
      stays below 0.4.
    text: "some points present torsional vibrations due to lateral impact"
    kind:
      - {part: impact-induced torsion somewhere, quantity: impact_torsion_share, torsion_level: 0.4, above: 0.0}

  map_resonance_lines_slope:
    figures: [fig_5_14_map_rayleigh]
    section: Sec. 5.3.3
    provenance: dissertation
    discriminates: {value: true, reason: "without the axial prestress of the W_ob the lateral frequencies, and the lines, would not move"}
    root_cause: resonance_centroid_dilutes_slope
    statement: >-
      The resonance lines slope slightly with W_ob, as the static load shifts the lateral frequencies: the mean
      speed of the points whose linear orbit reaches the clearance moves by at least one speed step of the
      grid across the W_ob range, and by at most a quarter of the speed range ("slight").
    text: "the resonance lines show a slight slope"
    kind:
      - {part: the lines slope, quantity: map_resonance_shift, damping: rayleigh, measure: steps, at_least: 1.0}
      - {part: slightly, quantity: map_resonance_shift, damping: rayleigh, measure: range_share, at_most: 0.25}

  map_backward_frequencies:
    figures: [fig_5_14_map_rayleigh]
    section: Sec. 5.3.3
    provenance: dissertation
    discriminates: {value: true, reason: "backward whirl in pure rolling at one speed has one frequency; several need impact or sliding"}
    statement: >-
      Several backward whirl frequencies appear at one top speed on the model-1 map: some speed has at least two
      backward-whirl points whose frequencies differ by more than 10 %.
    text: "different backward whirl frequencies at the same rotation"
    kind:
      - {part: several backward frequencies at one speed, quantity: map_backward_frequencies_at_one_speed, damping: rayleigh, at_least: 2}

  map_model2_both_maps:
    figures: [fig_5_15_map_adapted]
    section: Sec. 5.3.3
    provenance: dissertation
    discriminates: {value: true, reason: "the two laws' maps can order either way"}
    root_cause: stick_slip_drives_contact
    statement: >-
      The lower damping of model 2 shows in both of its maps: against model 1, more impact-induced torsion
      (contact with S >= 0.4) on the severity map and more backward whirl on the whirl map.
    text: "the effects of a lower damping can be seen in both dynamic maps"
    kind:
      - {part: more impact-induced torsion, quantity: map_band_share, flag: impact_torsion, torsion_level: 0.4, increasing: [rayleigh, adapted]}
      - {part: more backward whirl, quantity: map_band_share, flag: backward_whirl, increasing: [rayleigh, adapted]}

  dispersion_keeps_trend:
    figures: [fig_5_18_dispersion_ratios]
    section: Sec. 5.4.1
    provenance: dissertation
    discriminates: {value: false, reason: "the germ has mean identity, so the mean random ratio follows the deterministic one for any law"}
    delta: 0.5
    statement: >-
      Dispersion does not disrupt the trend of the damping ratios with frequency: even at delta = 0.5 the rank
      correlation of each mode's mean random ratio with its deterministic ratio is above 0.9 for every law.
    text: "without disrupting the tendency"
    kind:
      - {part: trend kept, quantity: dispersion_trend_correlation, above: 0.9}

  eq_4_25_example:
    figures: [fig_5_17_dispersion_error]
    section: Sec. 4.2, Eqs. 4.21-4.25
    provenance: dissertation
    discriminates: {value: true, reason: "recomputes the text's worked example with our C = L^T G L; a transposed product or a lost factor 2 fails"}
    root_cause: text_eq_4_25_arithmetic
    statement: >-
      The worked example: with the G of Eq. 4.23, C = L^T G L (Eq. 4.24) gives the coefficients printed in Eq.
      4.25. The example's G is symmetric positive definite, and the coefficients agree to within one unit of
      their last printed decimal (0.001).
    text: "Eq. 4.25: 2.190, 0.032, 0.091, 1.978, -0.004, 2.036"
    kind:
      - {part: the example's G lies in the ensemble's support, quantity: eq_4_25_example, measure: positive_definite, equals: true}
    value: {quantity: eq_4_25_example, measure: max_error, text: 0.0, abs: 0.001, unit: "-"}

  pmap_model3_severe_with_backward:
    figures: [fig_5_24_probability_polynomial]
    section: Sec. 5.4.3
    provenance: dissertation
    discriminates: {value: true, reason: "backward whirl could sit away from the severe zone, as for models 1 and 2 in the text"}
    root_cause: contact_drains_torsion
    statement: >-
      Model 3's high-probability zone of severe torsion goes with backward whirl: mean P(backward) is higher on
      the points with P(severe) >= 0.5 than on the others.
    text: "severe zone closely related with backward whirl"
    kind:
      - {part: backward whirl in the severe zone, quantity: pmap_backward_severe_minus_calm, model: polynomial, above: 0.0}

  pmap_model3_backward_low_speed:
    figures: [fig_5_24_probability_polynomial]
    section: Sec. 5.4.3
    provenance: dissertation
    discriminates: {value: true, reason: "the two laws' P(backward) at low speed can order either way"}
    statement: >-
      Model 3's P(backward) seems slightly higher at the low speeds: at 40-70 rpm its mean is above model 1's.
    text: "P(backward) slightly higher at lower frequencies"
    kind:
      - {part: more backward whirl at 40-70 rpm than model 1, quantity: pmap_stat, models: [rayleigh, polynomial], field: p_backward, band: [40, 70], reduce: mean, increasing: [rayleigh, polynomial]}

# ------------------------------------------------------------ the log of rule changes
# One entry per change of a claim's rule, written before the paper run that first judges it (never after
# seeing it).  old_rule holds the former parts in the registry's own form, so the report can show what the old
# rule says of the same run next to the new rule's verdict.
changes:
  - date: "2026-12-24"
    claim: polynomial_interpolates
    old: "the fit's largest residual at the four kept points of Table 4.1 within 1e-10"
    new: "the fit's relative error at the dropped points 2 and 3: kind at most 10 %, value within the table's rounding (2.5 %)"
    reason: >-
      The residual at the kept points of an interpolant is zero by construction; the text's claim is about
      the dropped points ("did not present discrepancies").
    old_rule:
      value: {quantity: polynomial_max_residual, text: 0.0, abs: 1.0e-10, unit: "-"}
  - date: "2026-12-24"
    claim: whirl_extent_model1
    old: "largest |f| of an unwindowed 20 s spectrum reaching 1 % of its peak, within 25 % of 4.5 Hz (two-sided)"
    new: "extent of a Hann-windowed spectrum of the steady window above its own leakage floor, at most 4.5 Hz (one-sided)"
    reason: >-
      1 % of the peak of an unwindowed spectrum sits near its leakage floor: the three laws gave 3.57 / 3.55 /
      3.60 Hz, and model 1 agreed only because that common value fell inside its window, at the registry's one
      25 % tolerance. The text's "contained within" is a one-sided bound.
    old_rule:
      value: {quantity: ensemble_median, at: c220_60, field: whirl_extent_hz, model: rayleigh, text: 4.5, rel: 0.25, unit: Hz}
  - date: "2026-12-24"
    claim: whirl_extent_model2
    old: "as for model 1: within 25 % of 7.5 Hz"
    new: "as for model 1: windowed extent at most 7.5 Hz"
    reason: As for model 1.
    old_rule:
      value: {quantity: ensemble_median, at: c220_60, field: whirl_extent_hz, model: adapted, text: 7.5, rel: 0.25, unit: Hz}
  - date: "2026-12-24"
    claim: whirl_extent_model3
    old: "as for model 1: within 25 % of 2 Hz"
    new: "as for model 1: windowed extent at most 2 Hz"
    reason: As for model 1.
    old_rule:
      value: {quantity: ensemble_median, at: c220_60, field: whirl_extent_hz, model: polynomial, text: 2.0, rel: 0.25, unit: Hz}
  - date: "2026-12-24"
    claim: pmap_impact_severe
    old: >-
      mean P(severe and contact) at 40-70 rpm minus that at 110-140 rpm above 0; P(severe | contact) -
      P(severe | no contact) pooled over the samples of 180-220 kN below 0
    new: >-
      P(severe | contact) - P(severe | no contact) at the same point, averaged over the points with both kinds of
      samples: above 0 at 40-70 rpm, larger there than at 110-140 rpm, below 0 at 180-220 kN
    reason: >-
      P(severe and contact) counts stick-slip samples that happen to touch, not severity the impact causes;
      the pooled difference mixed speeds and points (it flipped sign between two runs and agreed on 1/44 of
      a band). Comparing samples of one point with and without contact holds the drilling condition fixed.
    old_rule:
      kind:
        - {part: impact-driven severe torsion likelier at low speed, quantity: pmap_mean_difference, model: rayleigh, field: p_severe_contact, first: {band: [40, 70]}, second: {band: [110, 140]}, above: 0}
        - {part: impact lowers P(severe) at high W_ob, quantity: pmap_severe_given_contact_minus_without, model: rayleigh, wob_band: [180, 220], below: 0}
  - date: "2026-12-24"
    claim: mac_mesh_3n
    old: "first mode whose MAC falls below 0.99, mode by mode"
    new: "first mode whose MAC falls below 0.99 with near-degenerate pairs compared as one subspace"
    reason: >-
      Meshes 3n and 4n both tripped on the near-degenerate pair 142/143 (4.4975 / 4.4997 Hz), whose shapes
      rotate inside their common span from mesh to mesh; that is no divergence. The 0.99 level is the text's
      (Sec. 5.1), not ours as the registry said.
    old_rule:
      value: {quantity: mac_first_divergent_mode, text: 140, rel: 0.15, unit: mode}
  - date: "2026-12-24"
    claim: mac_mesh_4n
    old: "as for mesh 3n: mode by mode"
    new: "as for mesh 3n: near-degenerate pairs as one subspace"
    reason: As for mesh 3n.
    old_rule:
      value: {quantity: mac_first_divergent_mode, text: 200, rel: 0.15, unit: mode}
  - date: "2026-12-24"
    claim: models_c100_80
    old: "model 3 has the largest low-frequency share of r's variance over the steady window (the last 20 %)"
    new: "the same share over the settled window: from three decay times of the slowest lateral mode on"
    reason: >-
      Over the last 20 % of a 100 s run the start-up transient of the slowest lateral mode has not decayed,
      and the laws' shares (0.88 / 0.86 / 0.84) were not separated from it.
    old_rule:
      kind:
        - {part: every law converges to the top speed, quantity: ensemble_share, field: severe, is: false, above: 0.5}
        - {part: model 3 has the lowest radial amplitude, quantity: ensemble_median, field: max_radial_over_clearance_observation, lowest: polynomial}
        - {part: model 3 has the most low-frequency content, quantity: ensemble_median, field: radial_low_frequency_share, highest: polynomial}
  - date: "2026-12-24"
    claim: models_c220_40
    old: "as models_c100_80: the share over the steady window"
    new: "as models_c100_80: the share over the settled window"
    reason: As for models_c100_80.
    old_rule:
      kind:
        - {part: severe with every law, quantity: ensemble_share, field: severe, is: true, above: 0.5}
        - {part: model 3 has the most low-frequency content, quantity: ensemble_median, field: radial_low_frequency_share, highest: polynomial}
  - date: "2026-12-24"
    claim: models_c220_60
    old: "the whirl extents (1 % of the peak of the unwindowed spectrum) increase 3 < 1 < 2"
    new: "the windowed extents above the leakage floor increase 3 < 1 < 2"
    reason: As for whirl_extent_model1.
    old_rule:
      kind:
        - {part: radial responses alike, quantity: ensemble_relative_spread, field: mean_radial_over_clearance_observation, below: 0.1}
        - {part: torsional speeds differ strongly, quantity: ensemble_relative_spread, field: severity_index, above: 0.3}
        - {part: whirl spectrum widens from model 3 to 1 to 2, quantity: ensemble_median, field: whirl_extent_hz, increasing: [polynomial, rayleigh, adapted]}
        - {part: model 3 penetrates the wall most, quantity: ensemble_median, field: max_radial_over_clearance_observation, highest: polynomial}
  - date: "2026-12-24"
    claim: frf_models_1_2_insensitive
    old: "mean relative width of the non-prop band over the whole 0.01 Hz grid below 25 %"
    new: "mean relative width of the non-prop band at the natural frequencies, on a grid resolving every half-power band, below 25 %"
    reason: >-
      The 0.01 Hz grid missed every resonance below about 1 Hz (half-power widths under 1 mHz), so the mean
      over the grid did not see the peaks, where the damping and its dispersion matter.
    old_rule:
      kind:
        - {part: narrow band at delta 0.5, quantity: frf_band_measure, models: [rayleigh, adapted], delta: 0.5, measure: width_nonprop, reduce: mean, below: 0.25}
  - date: "2026-12-24"
    claim: frf_gap_near_2hz
    old: "a gap is visible above 10 % (a number typed in the claim)"
    new: "a gap is visible above definitions.visible (the same 10 %, one definition for every claim)"
    reason: >-
      "Visible" had two meanings in the registry: frf_model3_end_of_interval passed with a 3.8 % band while
      this claim called only more than 10 % visible. The number is unchanged; it now has one home.
  - date: "2026-12-24"
    claim: frf_model3_end_of_interval
    old: "wider than model 1 at the end, 1.5 times its prop band, wider than below 1.8 Hz"
    new: "the same three parts, and visibly wide: mean non-prop relative width above definitions.visible"
    reason: >-
      The text says the off-diagonal terms "visibly" widen the band; the old rule passed with a band of 3.8 %,
      which the registry's own gap claim would call invisible.
    old_rule:
      kind:
        - {part: wider than model 1 at the end, quantity: frf_band_measure, models: [rayleigh, polynomial], delta: 0.5, measure: width_nonprop, window: [2.6, 3.01], highest: polynomial}
        - {part: off-diagonal terms widen the band, quantity: frf_width_ratio, model: polynomial, delta: 0.5, window: [2.6, 3.01], at_least: 1.5}
        - {part: wider at the end than below 1.8 Hz, quantity: frf_width_end_over_start, model: polynomial, delta: 0.5, window: [2.6, 3.01], start: [0.0, 1.8], above: 1.0}

# ------------------------------------------------------------ why claims differ
# Each root cause is a finding with the computation that shows it; a claim that differs, or agrees only in
# kind, names its root_cause.  The report and the manuscript show the tree (cause -> the claims it explains)
# and list the claims that differ without one.
root_causes:
  text_eq_4_25_arithmetic:
    finding: >-
      Eq. 4.25 does not follow from Eq. 4.23 by Eq. 4.24: the (1,1) coefficient should be 2 x 1.0983 = 2.197,
      not 2.190, and the (1,3) coefficient has the sign of G_13 flipped.
    evidence:
      computation: drillstring.claim_quantities.eq_4_25_example (L^T G L with the text's G)
      shows: the largest difference from the printed coefficients, and where it lies
  table_4_1_rounding:
    finding: >-
      The cubic through points 1, 4, 5 and 6 of Table 4.1 passes the dropped points 2 and 3 within what Fig. 4.1
      can show, but outside the table's printed precision.
    evidence:
      computation: drillstring.claim_quantities.polynomial_dropped_point_error
      shows: the relative error of the fit at the dropped points against the table's rounding
  damping_fits_cross:
    finding: >-
      Fitted to Table 4.1, models 1 and 2 cross twice inside the lateral range: model 2 lies above model 1 in
      the middle of the range, by much more than "slightly", and below it at the lowest and the highest
      frequencies, so the text's ordering holds only for bands read around the crossings.
    evidence:
      computation: drillstring.claim_quantities.damping_ratio_relative_gap (both laws fitted by drillstring.damping.fit_damping)
      shows: the sign and size of (xi_2 - xi_1) / xi_1 over each band of the claims
  contact_drains_torsion:
    finding: >-
      A lasting wall contact ends the stick-slip: after the first impact the contact's friction and its
      eccentric arm drain the torsion through the whirl as fast as the structural damping, the bit-rock
      torque stops feeding it, and S falls window after window; the regularised friction is not the
      term (the contacts slide), and with mu = 0 the unbalance drains it in its place. On the maps the severe
      points are therefore those the wall did not reach: severe torsion and backward whirl exclude each other
      rather than go together, and the holes the contact cuts into the severe zone break its recession with speed.
    evidence:
      computation: drillstring.torque_budget.energy_balance (drillstring energy --wob 220 --rpm 60), windows before and after the first impact; drillstring.mechanisms (impact_severity, S with the wall minus S without it, at every map point with contact); drillstring.mechanisms.severe_zone_without_wall (the map's severe zone with the runs without the wall put back, notebook mechanisms)
      shows: the work of each torque on the torsion per window, closing on the discrete torsional energy to round-off; the sign of what the wall does to S across the map; whether the severe zone's onset recedes with the speed once the contact's holes are filled
  stick_slip_drives_contact:
    finding: >-
      The contact and backward whirl of the model-1 map at low speed are driven by the stick-slip, not by a
      lateral resonance: with the torsion locked and the string started on its linear orbit they vanish at
      nearly every such point, and the linear orbit reaches the clearance at few of them.
    evidence:
      computation: drillstring.mechanisms.classify (rule mechanisms, figure mechanisms; the report's mechanisms section)
      shows: the share of stick-slip-driven, resonance-driven and other points per speed band
  contact_slides:
    finding: >-
      The permanent contact at 160 kN and 105 rpm slides rather than rolls: the backward whirl runs below the
      pure-rolling frequency of Eq. 5.4, and almost none of the touching node-steps lie in the friction law's
      rolling zone.
    evidence:
      computation: drillstring.torque_budget.energy_balance (its friction statistics, drillstring energy --wob 160 --rpm 105) and the ensemble's whirl_frequency_hz over rolling_whirl_hz
      shows: the share of rolling contact steps, and how far the whirl lies from the rolling frequency
  marginal_contact_220_40:
    finding: >-
      At 220 kN and 40 rpm the string's largest excursion lies within a few per cent of the clearance, so a
      few per cent of amplitude decide whether a run touches late in the run: the full-DOF models touch, the
      reduced model does not.
    evidence:
      computation: the regime records' max_radial_over_clearance of the reduced and full-DOF runs (time_histories_reduced.npz, full/c220_40_*.npz)
      shows: the largest r / r_c of each run against 1
  reduced_stick_slip_drift:
    finding: >-
      The reduced model's stick-slip cycle is a little off the complete model's, so the two runs drift apart in
      phase from the start (App. D's own small phase angle at 220 kN and 40 rpm); at 220 kN and 60 rpm that
      drift parts the bit speeds before the first impact, not after it.
    evidence:
      computation: drillstring.claim_quantities.pair_measure (period_difference, phase_lag_late_cycles, parting_after_contact_s)
      shows: the periods, the growing lag and the parting time against the first contact
  resonance_centroid_dilutes_slope:
    finding: >-
      The lateral frequencies in the band of the map's speeds fall by several per cent to over a tenth from the
      lightest to the heaviest W_ob, so each resonance line does slope; the row-mean speed of the points on a
      resonance, the declared measure, mixes lines that enter and leave the grid and moves by less than a
      speed step. The verdict follows the measure; a line-by-line measure is for the next round.
    evidence:
      computation: drillstring.modal (the lateral natural frequencies of modes/4n_20kN.npz and modes/4n_220kN.npz between 0.6 and 2.4 Hz) and drillstring.claim_quantities.map_resonance_shift
      shows: the relative shift of each lateral frequency with W_ob, against the centroid's shift
  torsional_sideband_sets_extent:
    finding: >-
      At 220 kN and 60 rpm every law whirls backward near the rolling frequency of Eq. 5.4 in permanent contact
      while the bit speed oscillates near the fourth torsional mode; the contact couples the two, and the whirl
      line f_w carries a torsional side line at f_w - f_t, beyond the rolling whirl. Its level over the peak
      straddles the extent's 1 %: below it for model 1, above it for models 2 and 3, highest for model 3. So it
      sets the extent of models 2 and 3 and not that of model 1. Model 3, whose over-damping of the high
      lateral modes should narrow its spectrum, carries the strongest side line, because the line is forced by
      the torsion, not a lateral mode's free response; at no level from 0.2 % to 20 % of the peak do the three
      extents order as the text's model 3 < model 1 < model 2.
    evidence:
      computation: drillstring.history_analysis.whirl_extent_line (the outermost line, the bit speed's line and whether the first is a side line of the whirl at the second) and drillstring.regimes.whirl_extent_windowed at levels from 0.2 % to 20 %, on the stored runs of c220_60 (notebook damping_models, Fig. 5.13)
      shows: which line sets each law's extent and its level, and the extents of the three laws at each level against the text's order
  germ_dispersion_small:
    finding: >-
      Even at delta = 0.5 the random modal damping ratios scatter by a few per cent of their mean (the
      coefficient of variation of the germ for the model's number of modes), so the FRF bands stay narrow: no
      gap or widening reaches the registry's "visible". In the Monte Carlo maps the runs of one point differ in
      S by a few thousandths at the median, so nearly every point is always or never severe whatever the law:
      no law gains mixed points, and the severe points, set by the torsion that all laws share, are the same.
    evidence:
      computation: drillstring.stochastic.ratio_dispersion (dispersion.npz summary, predicted_cv against observed_cv), the FRF bands' relative widths, and the spread of sample_severity_index over the runs of each point of the probability maps with drillstring.probability_analysis.probability_classes
      shows: the scatter of the damping ratios that sets the width of every band; how far the runs of one map point spread in S, and how many points are mixed, for each law
