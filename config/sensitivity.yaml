# Sensitivity of the contact-induced torsion to the values the text leaves open (README, "Contact-induced
# torsion"; notebooks/torque_budget.py).  Fixed before any run: each candidate changes only what it names
# in `overrides` (dotted keys of config/model.yaml) and is scored with the claims of config/claims.yaml
# marked `used_for: identification`, on the seeded ensembles and the coarse map of the identification study
# (drillstring.identification.run_points), plus the torque budget of the two contact cases.
#
# Not varied, because the text states them: the wall contact stiffness k_s (Table 5.1, 1e6 N/m; the model
# has no contact damping, nor does the text) and the bit's lateral boundary condition (pinned, Sec. 3.3:
# "the same behavior is assumed for the drill bit in the lower end").
candidates:
  default:
    overrides: {}
    source: "the model file: V_r = 1e4 s/m with the argument R_0 phi_dot + r theta_dot (docs/model_notes.md row 10), lever arm b = R_0 - e (Eq. 3.61)"
  vr_1e3:
    overrides: {contact.friction_regularisation: 1.0e+3}
    source: "a ten times softer regularisation of the friction sign (Eq. 3.60); V_r is not in the text"
  vr_1e5:
    overrides: {contact.friction_regularisation: 1.0e+5}
    source: "a ten times sharper regularisation (Eq. 3.60)"
  vr_printed_argument:
    overrides: {contact.friction_regularisation: 2.0e+4}
    source: "Eq. 3.60 as printed, tanh[V_r (D_o phi_dot + 2 r theta_dot)] = tanh(2 V_r u): the default V_r with the printed argument, i.e. V_r = 2e4 s/m on u"
  lever_arm_geometric_centre:
    overrides: {contact.lever_arm: geometric_centre}
    source: "the consistent lever arm b = R_0 of the contact torque about the section's axis (README, Deviations)"
# The cases whose ensemble ranges of S the study table shows, and the torque budget it repeats per candidate.
cases: [c160_105, c220_60]
