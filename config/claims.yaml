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
