# Identification of the run duration, an open value of the workflow (issue 38, item 3; README, "Identified values").
#
# The dissertation gives no duration.  It says only that the interval "was chosen to capture any possible impact
# and its aftermath" (Sec. 5.3); the authors' lumped regime-map code runs tf = 30 s and its parameter comment gives
# 50 s; the zoom of Fig. D.1 on t = 50-60 s shows runs of at least 60 s.  The study runs every candidate below
# through the identification study's points (drillstring.identification.run_points: the seeded ensembles at the
# claimed cases and the coarse Rayleigh map of the profile's `identification` section), with the candidate's
# duration in every profile key of `applies_to`, and scores the claims of `claims`.
# Nothing is tuned point by point: the candidates, the claims and the tie-break are fixed here before any run.
candidates:
  value: [30.0, 40.0, 50.0, 60.0, 80.0, 100.0]
  unit: s
  source: "from the authors' tf = 30 s through their 50 s example and the >= 60 s of Fig. D.1 to the former project default of 100 s"
# The profile keys that take the candidate's duration: the reduced time histories, the dynamic maps and the
# identification runs (the steady window stays the last 20 % of each run, analysis.steady_state_fraction of
# config/model.yaml).
applies_to:
  value: [time_histories.reduced_duration, maps.duration, identification.duration]
  unit: "-"
  source: "the reduced-model runs whose regimes the claims read (issue 38: 'for the reduced runs and the maps')"
# The claims that score the duration: the six the stabilizer study already scores (config/claims.yaml,
# `used_for: identification`).  They already leave the independent count, so every claim the report counts as
# independent stays independent of this study too.  The loader refuses a list that differs from the registry's
# identification claims, so a claim can neither be added to nor dropped from the score after the run.
claims:
  value: [c100_80, c220_40, c160_105, c220_60, map_severe_zone, map_resonance_lines]
  unit: "-"
  source: "the claims of config/claims.yaml marked used_for: identification (the stabilizer study's)"
# Candidates are ranked by the claims that agree, then by those that agree in kind.  Candidates with the same
# two counts cannot be told apart by the claims; among them this rule picks the identified duration, and the
# others are reported as tied.
tie_break:
  value: longest
  source: "project rule: the longest tied duration, because the text's interval 'was chosen to capture any possible impact and its aftermath' (Sec. 5.3)"
