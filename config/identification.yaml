# Identification of the stabilizers, the open values of the model (README, "Identified values").
#
# The dissertation models stabilizers as lateral springs with a "wall stiffness" k_bw but gives
# neither their positions nor k_bw.  The study runs every candidate below (layout x stiffness)
# through the drilling conditions whose regimes the dissertation documents, and on a coarse
# Rayleigh map, and scores each claim; the best candidate is the default of config/model.yaml.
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
# The regimes the dissertation documents (Secs. 5.2, 5.3.1, 5.3.3), scored for every candidate.
claims:
  c100_80: {wob: 100.0, rpm: 80.0, source: "Sec. 5.3.1, Figs. 5.8-5.9: S close to 0, forward whirl, the observation node far from the wall"}
  c220_40: {wob: 220.0, rpm: 40.0, severity: 1.328, source: "Sec. 5.3.1, Fig. 5.8: S = 1.328 (severe stick-slip), forward whirl"}
  c160_105: {wob: 160.0, rpm: 105.0, severity: 0.634, source: "Sec. 5.3.1, Figs. 5.8-5.9: S = 0.634, backward whirl, permanent contact"}
  c220_60: {wob: 220.0, rpm: 60.0, source: "Sec. 5.2, Figs. 5.7, 5.13: stick-slip, then impact and backward whirl"}
  map: {source: "Sec. 5.3.3, Fig. 5.14: a severe zone at heavy W_ob and slow speed, low vibration elsewhere, impact along a few resonance lines"}
