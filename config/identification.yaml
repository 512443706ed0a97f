# Identification of the stabilizers, the open values of the model (README, "Identified values").
#
# The dissertation models stabilizers as lateral springs with a "wall stiffness" k_bw but gives
# neither their positions nor k_bw.  The study runs every candidate below (layout x stiffness)
# through the drilling conditions whose regimes the dissertation documents, and on a coarse
# Rayleigh map, and scores the claims of the registry; the chosen candidate is the default of config/model.yaml.
# Nothing is tuned point by point: the candidates are fixed here before any run.
layouts:
  # the four section junctions (top of BHA 1 to top of BHA 4): the former project default
  junctions:
    spacing: {value: null, unit: m, source: "stabilizers only where the section changes"}
    sections: {value: [], unit: "-", source: "no stabilizers inside a section"}
  # plus stabilizers at most 30 m apart inside the heavy lower BHA (sections 3 and 4)
  bha34:
    spacing: {value: 30.0, unit: m, source: "real BHAs carry stabilizers every 10-30 m"}
    sections: {value: [bha_3, bha_4], unit: "-", source: "the heaviest sections, nearest the bit"}
  # plus stabilizers at most 30 m apart along the whole BHA
  bha:
    spacing: {value: 30.0, unit: m, source: "real BHAs carry stabilizers every 10-30 m"}
    sections: {value: [bha_1, bha_2, bha_3, bha_4], unit: "-", source: "every BHA section"}
stiffness:
  value: [1.0e+6, 1.0e+7, 1.0e+8, 1.0e+9]
  unit: N/m
  source: "from the contact stiffness k_s of Table 5.1 (1e6) to the borehole-wall stiffness of the authors' lumped code (1e9)"
# The claims the study scores are those marked `used_for: identification` in config/claims.yaml, judged
# there by their declared rules on each candidate's seeded ensembles and coarse map.  Candidates are
# ranked by the claims that agree, then by those that agree in kind; candidates with the same two
# counts cannot be told apart by the claims (a difference inside the ensembles' spread moves no
# verdict).  Among them this rule, fixed before the run, picks the model default; the others are
# reported as tied.
tie_break:
  value: least_stiff
  source: "project rule: the softest tied k_bw (then the first layout above, the fewest stabilizers), the choice closest to the contact stiffness k_s of Table 5.1 that the data allow"
