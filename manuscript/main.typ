// Reproduction report.  Built by Snakemake (rule `manuscript`) with the Typst
// compiler from PyPI (python -m drillstring.manuscript), which passes the paths
// of the numbers file and of the figures folder.  Every number comes from the
// numbers file or the CSV tables written by the workflow; nothing is typed by hand.
#let profile = sys.inputs.at("profile", default: "paper")
#let figures = sys.inputs.at("figures", default: "/figures/" + profile)
#let n = json(sys.inputs.at("numbers", default: "/manuscript/build/" + profile + "/numbers.json"))
#let fig(name, caption, width: 100%) = figure(
  image(figures + "/" + name + ".png", width: width),
  caption: caption,
)
#let fmt(x, d: 4) = if x == none { "–" } else { str(calc.round(x, digits: d)) }
#let csvtable(name) = {
  let rows = csv(figures + "/" + name + ".csv")
  table(columns: rows.at(0).len(), stroke: 0.4pt, inset: 3pt,
    ..rows.at(0).map(h => text(weight: "bold", size: 7.5pt, h)),
    ..rows.slice(1).flatten().map(c => text(size: 7.5pt, c)))
}

#set document(title: "Drill-string lateral-torsional vibrations with stochastic damping: a reproduction")
#set page(paper: "a4", margin: 2cm, numbering: "1")
#set text(size: 10pt)
#set heading(numbering: "1.1")
#set figure(gap: 0.6em)
#show figure.caption: set text(size: 8.5pt)

#align(center)[
  #text(size: 16pt, weight: "bold")[Drill-string model for coupled lateral-torsional vibrations with stochastic non-proportional damping]
  #v(0.3em)
  #text(size: 12pt)[A computational reproduction]
  #v(0.3em)
  #text(size: 8.5pt)[Profile #raw(profile) · code #raw(n.metadata.code_version) · parameters #raw(n.metadata.parameter_hash) · built #n.metadata.created]
]

*Summary.* We rebuilt the dissertation's finite-element drill-string model from its equations, with the
corrections listed below, and regenerated its figures from versioned parameters with one Snakemake
workflow. This report shows every regenerated figure and sets each quantitative claim of the
dissertation beside our number (#ref(<comparison>)). Where the two differ we say so; we did not tune
parameters to match.

= Model <model>

The string (2000 m of drill pipe and four BHA sections, Table 5.1) is a Rayleigh beam with torsion:
five DOF per node $(v, w, phi, theta_z = v', theta_y = -w')$, cubic Hermite lateral and linear torsional
shape functions (App. B). Element matrices are derived with sympy from the linear energies,
$ T_L = 1/2 integral [rho A (dot(v)^2 + dot(w)^2) + rho I (dot(theta)_y^2 + dot(theta)_z^2)
   + (rho I_p + rho A e^2) dot(phi)^2] dif x, quad
  U_L = 1/2 integral [E I (v''^2 + w''^2) + f_a (x) (v'^2 + w'^2) + G I_p phi'^2] dif x, $
with the axial force $f_a(x)$ = weight below $x$ minus $W_"ob"$ (tension positive). The ends are pinned
laterally, the top is driven at constant speed $Omega$ and the stabilizers are lateral springs whose
positions and stiffness the dissertation leaves open; we identified them (#ref(<identification>)).
Every time-domain run starts from rest (zero initial conditions of Eqs. 3.48–3.49) with the top drive
turning at $Omega$ from $t = 0$. The time-domain model adds the bit-rock torque
$T = W_"ob" a_0 (tanh(a_1 omega) + a_2 omega \/ (1 + a_3 omega^2))$, wall impact with regularised
Coulomb friction and contact torque at every node, the BHA unbalance, and (complete model only) the
geometric nonlinear forces derived with sympy from $U_"NL"$ and the gyroscopic kinetic energy. The
reduced model keeps the lowest 500 of the #n.linear_model.dof modes (whole y/z pairs); both are integrated with
central differences.

*Corrections to the printed equations* (project notes, rows 1–10, and our own findings):
#table(columns: (auto, 1fr), stroke: 0.4pt, inset: 3pt,
  [Eq. 3.52], [bit torque denominator $1 + a_3 omega^2$ (odd law, $a_3$ in s²)],
  [Eq. 3.39], [torsional stiffness uses $N_phi'$],
  [Eq. 3.24], [unbalance cross terms $2 dot(v) dot(e)_y + 2 dot(w) dot(e)_z$, factor 1/2],
  [Eqs. 3.42–3.44, 3.64], [not transcribed: derived symbolically; contact torque $bold(b) times bold(f)$, $bold(b) = bold(R)_0 - bold(e)$],
  [Eq. 4.14], [$C = 2 M sum c_n (M^(-1) K)^n$, built spectrally $C = M Phi "diag"(2 xi_i omega_i) Phi^T M$],
  [Sec. 4.2, Eq. 4.16], [SG#super[+] germ with $sigma = delta \/ sqrt(m+1)$, 1-based Gamma shape, $delta = sqrt(E norm(G - I)_F^2 \/ m)$],
  [App. A], [axial force carries $g$; tension positive],
  [Table 5.1], [$nu = 0.30$; 0.416 m is the hole diameter],
  [Eq. 3.60], [slip velocity $R_o dot(phi) + r dot(theta)$],
  [Eq. B.4], [$N_4 = L(eta^3 - eta^2)$ (the printed form is not a Hermite function)],
  [Eq. 5.1], [standard squared MAC],
  [Eq. 3.18], [mass centre $bold(e) = e (cos psi, sin psi)$ turns with the section],
  [Eq. 5.12], [Bellos–Inman ratio of uncoupled responses $h_j F_j \/ (h_i F_i)$],
)

= Parameters
#figure(csvtable("table_5_1"), caption: [Drill-string properties (Table 5.1), from `config/model.yaml`.])
#figure(csvtable("table_5_2"), caption: [Element distribution and DOF (Table 5.2), DOF counted by the library.])
#figure(csvtable("table_4_1"), caption: [Damping data of Table 4.1.])

= Linear model
The first six natural frequencies at $W_"ob" = 220$ kN, mesh 4n (#n.linear_model.dof DOF):
#table(columns: 7, stroke: 0.4pt, inset: 3pt,
  [Hz], ..range(6).map(i => [#(i + 1)]),
  [torsional], ..n.linear_model.torsional_hz.map(x => [#fmt(x)]),
  [lateral], ..n.linear_model.lateral_hz.map(x => [#fmt(x)]),
)
Fitted damping laws (dimensionless, then with $omega_1$ = #fmt(n.linear_model.omega_1_rad_s) rad/s):
#table(columns: 3, stroke: 0.4pt, inset: 3pt,
  [model], [dimensionless], [dimensional],
  ..("rayleigh", "adapted", "polynomial").map(m => (
    [#m],
    [#n.damping.at(m).dimensionless.pairs().map(p => p.at(0) + " = " + str(calc.round(p.at(1), digits: 7))).join(", ")],
    [#n.damping.at(m).dimensional.pairs().map(p => p.at(0) + " = " + str(calc.round(p.at(1), digits: 7))).join(", ")],
  )).flatten(),
)

#fig("fig_3_4_bit_torque", [Bit torque at $W_"ob"$ = 220 kN (Fig. 3.4).], width: 70%)
#fig("fig_3_5_friction", [Regularised sign of the slip velocity (Fig. 3.5).], width: 70%)
#fig("fig_5_1_eccentricity", [Eccentricity profile of the BHA (Fig. 5.1).], width: 70%)
#fig("fig_a_2_axial_force", [Axial force at 220 kN (Fig. A.2).], width: 60%)
#fig("fig_4_1_damping_fits", [Fitted damping laws and Table 4.1 (Fig. 4.1).], width: 75%)
#fig("fig_5_10_damping_ratios", [Damping ratios inside the 5 Hz threshold (Fig. 5.10).], width: 75%)
#fig("fig_5_2_natural_frequencies", [Natural frequencies for the meshes (Fig. 5.2).])
#fig("fig_5_4_mac", [MAC of each mesh against the finest (Fig. 5.4).], width: 75%)

= Identified values <identification>
The dissertation gives neither the positions nor the wall stiffness $k_"bw"$ of its stabilizers. A fixed
set of #n.identification.candidates candidates (three layouts: the four section junctions; the junctions plus
stabilizers at most 30 m apart in BHA 3–4; the same along the whole BHA; each with $k_"bw"$ = $10^6$ to
$10^9$ N/m) was run through the drilling conditions the dissertation documents, each as a seeded ensemble,
and a coarse Rayleigh map (reduced model, start from rest), and judged on the #n.identification.claims claims
of the registry marked "used to identify" (@comparison). The best candidates agree with
#n.identification.best_agrees of them in kind and value and with #n.identification.best_in_kind in kind.
#{
  let tied = n.identification.tied
  if tied.len() > 1 [The claims cannot tell #tied.len() candidates apart: #tied.map(c => raw(c)).join(", ").
    The rule fixed before the run (#raw(n.identification.tie_break)) picks #raw(n.identification.best); the
    data support the layout and stiffness of the tied set, not one value.]
  else [One candidate, #raw(n.identification.best), is ahead of all others.]
}
#if n.identification.not_agreeing_by_best.len() > 0 [Claims that #raw(n.identification.best) does not fully reproduce: #n.identification.not_agreeing_by_best.map(c => raw(c)).join(", ").]
(#n.identification.best_positions_m.len() stabilizers of #n.identification.best_stiffness N/m).
#{
  let held = n.identification.model_default
  if held == n.identification.best [It is the default of `config/model.yaml` and the stabilizers of every result in this report.]
  else if held == none [*The model file of this report holds stabilizers that are not a candidate of this run of the study* (the `quick` profile runs only two candidates).]
  else [*The model file of this report holds candidate #raw(held), not the one the rule picks.*]
}
#fig("identification", [Claims passed by each stabilizer candidate (green), best on top, and the severity index at the two conditions whose values the dissertation prints.])

= Time histories
Reduced-model runs last #n.time_histories_duration_s s; indices use the last 20 %.
#for name in ("fig_5_5_complete_vs_simplified_220kN_40rpm", "fig_5_6_complete_vs_simplified_100kN_80rpm",
  "fig_5_7_complete_vs_simplified_220kN_60rpm", "fig_5_8_bit_speed_cases", "fig_5_9_whirl_cases",
  "fig_5_11_damping_models_100kN_80rpm", "fig_5_12_damping_models_220kN_40rpm",
  "fig_5_13_damping_models_220kN_60rpm", "fig_d_1_full_vs_reduced_100kN_80rpm",
  "fig_d_2_full_vs_reduced_220kN_40rpm", "fig_d_3_full_vs_reduced_220kN_60rpm") {
  fig(name, [Figure #raw(name) (dissertation figure #name.split("_").slice(1, 3).join(".")).])
}

== Contact-induced torsion <torque-budget>
Two regimes of the text tie the torsion to the wall contact: at 160 kN and 105 rpm a torsional vibration
"induced by the contact" ($S$ = #n.torque_budget.c160_105.target_S), and at 220 kN and 60 rpm a severe stick-slip that the impact changes.
Ours have the contact but a small $S$. The rule `torque_budget` evaluates, at every step of the last
#calc.round(n.torque_budget.c160_105.window_s) s of each run, the torques on the string with the model's own force functions,
and drives a linear model of the torsional string (its modes, its damping, the bit-rock law linearised about the
mean bit speed) with the contact and unbalance torques measured there.
#for (case, c) in n.torque_budget [
  - #raw(case) (#c.wob_kN kN, #c.rpm rpm; touching in #calc.round(100 * c.touching_share) % of the steps, $S$ =
    #fmt(c.S, d: 3)): mean contact torque #calc.round(c.means_Nm.contact) N m against the bit's
    #calc.round(c.means_Nm.bit) N m; its fluctuation is #calc.round(c.contact_band_rms_Nm.step_scale) N m (RMS) at the scale
    of the time step, where friction on a rolling contact changes sign from step to step, and
    #calc.round(c.contact_band_rms_Nm.first_torsional_mode) N m near the first torsional mode, where a stick-slip lives
    (unbalance: #calc.round(c.unbalance_band_rms_Nm.first_torsional_mode) N m). In the driven band the linear model gives
    #fmt(c.linear_driven_ratio.contact_and_unbalance, d: 2) of the simulated bit-speed fluctuation (contact alone
    #fmt(c.linear_driven_ratio.contact, d: 2), unbalance alone #fmt(c.linear_driven_ratio.unbalance, d: 2)).
    #if c.needed_scale != none [The text's $S$ = #c.target_S would need #fmt(c.needed_scale, d: 1) times today's contact
    torque, #calc.round(c.needed_first_mode_Nm) N m near the first torsional mode (a linear estimate).]
]
Where the linear model reproduces the driven band, the string's response to the contact torque is understood: the gap
to the text lies in the size of the excitation near the first torsional mode. The values the text leaves open were
varied by the candidates of `config/sensitivity.yaml`, fixed before the run (the wall stiffness and the pinned bit
are given by the text): each is scored with the registry's claims on the seeded ensembles, and the range of $S$ over
each ensemble shows whether a change exceeds the chaotic spread.
#table(columns: 6, stroke: 0.4pt, inset: 3pt,
  ..([candidate], [claims agreeing (kind)], [$S$ at 160 kN, 105 rpm], [$S$ at 220 kN, 60 rpm],
     [contact torque near mode 1 (N m), 160 kN], [same, 220 kN]).map(h => text(size: 7.5pt, weight: "bold", h)),
  ..n.sensitivity.map(r => (raw(r.candidate), [#r.agrees (#r.in_kind)],
     [#fmt(r.S_c160_105.at(0), d: 3)–#fmt(r.S_c160_105.at(1), d: 3)], [#fmt(r.S_c220_60.at(0), d: 3)–#fmt(r.S_c220_60.at(1), d: 3)],
     [#fmt(r.at("contact_mode1_Nm_c160_105", default: none), d: 0)],
     [#fmt(r.at("contact_mode1_Nm_c220_60", default: none), d: 0)])).flatten().map(c => text(size: 7.5pt, c)))
#fig("torque_budget", [Torque budget and linear check of the two contact cases (not in the dissertation).])

= Dynamic maps
#for (name, m) in (("fig_5_14_map_rayleigh", "rayleigh"), ("fig_5_15_map_adapted", "adapted"), ("fig_5_16_map_polynomial", "polynomial")) {
  let s = n.maps.at(m, default: none)
  fig(name, [Dynamic map, #m damping (dissertation figure #name.split("_").slice(1, 3).join(".")).
    #if s != none [Severe at #fmt(100 * s.severe_fraction, d: 1) % of #s.points points, backward whirl at #fmt(100 * s.backward_whirl_fraction, d: 1) %, contact at #fmt(100 * s.contact_fraction, d: 1) %, #s.diverged diverged.]])
}

The three laws side by side, per speed band (share of each law's map points; the claims that compare the
laws are in @comparison):
#{
  let lb = n.at("laws_by_speed_band", default: none)
  if lb != none and lb.map_shares.len() > 0 {
    let bands = lb.bands_rpm.map(b => str(b.at(0)) + "–" + str(b.at(1)) + " rpm")
    table(columns: 2 + bands.len(), stroke: 0.4pt, inset: 3pt,
      [*share of points*], [*law*], ..bands.map(b => [*#b*]),
      ..("severe", "backward_whirl", "contact", "impact_torsion", "resonance").map(flag =>
        lb.map_shares.at(flag).pairs().map(p => ([#flag.replace("_", " ")], [#p.at(0)],
          ..p.at(1).map(v => [#fmt(v, d: 3)])))).flatten())
  }
}
Impact torsion: contact with $S >= 0.4$; resonance: the law's linear steady unbalance orbit reaches the
clearance somewhere along the string.

= Stochastic damping
#for name in ("fig_5_17_dispersion_error", "fig_5_18_dispersion_ratios", "fig_5_19_frf_rayleigh",
  "fig_5_20_frf_adapted", "fig_5_21_frf_polynomial", "fig_5_22_probability_rayleigh",
  "fig_5_23_probability_adapted", "fig_5_24_probability_polynomial", "fig_mc_convergence") {
  fig(name, [Figure #raw(name).])
}

The text does not say whether the runs of different map points share their random damping. Ours do:
run $k$ draws its germ $bold(G)_k$ once and keeps it at every point, so it is one drill string with an
uncertain damping driven at every $(W_"ob", Omega)$ (common random numbers). Its matrix
$hat(bold(C))_k = bold(L)^T bold(G)_k bold(L)$ still follows $W_"ob"$ through the modes. Each point's runs stay
independent draws of the ensemble, so every probability and its Wilson interval keep their
distribution; the sampling errors of neighbouring points are correlated.

Never / always / mixed points of the probability maps (0 < P < 1 is mixed):
#{
  let lb = n.at("laws_by_speed_band", default: none)
  if lb != none and lb.probability_classes.len() > 0 {
    table(columns: 7, stroke: 0.4pt, inset: 3pt,
      [*law*], [*severe never*], [*always*], [*mixed*], [*backward never*], [*always*], [*mixed*],
      ..lb.probability_classes.pairs().map(p => ([#p.at(0)],
        ..("severe", "backward").map(q => ("never", "always", "mixed").map(c => [#p.at(1).at(q + "_" + c)])).flatten())).flatten())
  }
}

= Comparison with the dissertation <comparison>
Every claim comes from the registry `config/claims.yaml`, with the rule that judges it, written before
the run; single-point claims of a drilling case are judged on a seeded ensemble of
#{if "ensemble" in n and n.ensemble != none [#n.ensemble.size]} runs (median and range shown).
Each claim is counted in one class. *Independent* claims are the text's, were not used to choose an
open value, and could fail for a wrong model; *non-discriminating* claims are the text's but hold by
construction, were used to choose the value they test, or test the random generator alone (the registry
gives the reason of each); *used to identify* claims scored the stabilizer study; *project* claims are
checks of ours. Of the #n.counts.independent independent claims, #n.counts.independent_agree agree in
kind and value and #n.counts.independent_agree_in_kind at least in kind.
#{
  let bc = n.counts.at("by_class", default: none)
  if bc != none {
    table(columns: 6, stroke: 0.4pt, inset: 3pt,
      [*class*], [*claims*], [*agree*], [*in kind only*], [*differ*], [*not computed*],
      ..bc.pairs().map(p => ([#p.at(0)], [#p.at(1).claims], [#p.at(1).agrees],
        [#p.at(1).at("agrees in kind, differs in value")], [#p.at(1).differs], [#p.at(1).at("not computed")])).flatten())
  }
}
#table(columns: (1.9fr, 1.3fr, 2fr, 1.3fr, 0.8fr), stroke: 0.4pt, inset: 3pt,
  [*claim*], [*dissertation*], [*ours*], [*verdict*], [*class*],
  ..n.rows.map(r => ([#text(size: 8pt, r.claim.replace("_", "_\u{200b}")) (#r.where)], [#r.dissertation], [#r.ours],
    [#r.verdict \ #text(size: 7pt, r.reason)], [#text(size: 7pt, r.at("class", default: ""))])).flatten(),
)

Rules changed since the paper run of record, each logged in the registry's `changes:` before the run that
first judges it, with the verdict the old and the new rule give on these results:
#{
  let rc = n.at("rule_changes", default: ())
  if rc.len() > 0 {
    table(columns: (1.3fr, 2fr, 2fr, 1fr, 1fr), stroke: 0.4pt, inset: 3pt,
      [*claim*], [*old rule*], [*new rule*], [*old verdict*], [*new verdict*],
      ..rc.map(c => ([#text(size: 8pt, c.claim.replace("_", "_\u{200b}")) (#c.date)], [#text(size: 7pt, c.old)],
        [#text(size: 7pt, c.new)], [#if c.verdict_old_rule == none [no old rule] else [#c.verdict_old_rule]],
        [#c.verdict_new_rule])).flatten())
  } else [none.]
}

Why claims differ. Each root cause is a finding of ours with the computation that shows it; under it, the
claims it explains, with their verdicts. A claim that differs or agrees only in kind without a root cause
is listed after the tree.
#{
  let rt = n.at("root_causes", default: none)
  if rt != none {
    for (id, rc) in rt.causes.pairs() [
      - *#id.replace("_", "_\u{200b}")*: #rc.finding (evidence: #raw(rc.evidence.computation); #rc.evidence.shows)
        #for c in rc.claims [
          - #text(size: 8pt, c.claim.replace("_", "_\u{200b}")): #c.verdict
        ]
    ]
    if rt.unexplained.len() > 0 [
      Differing without a root cause yet: #rt.unexplained.map(c => c.replace("_", "_\u{200b}")).join(", ").
    ] else [Every claim that differs names its root cause.]
  }
}

The claims in full, as the registry states them (the rule of each is in `config/claims.yaml`):
#for r in n.rows [
  - #text(size: 8pt, r.claim.replace("_", "_\u{200b}")) (#r.provenance): #r.statement
]

Other numbers of the reproduction (not claims of the text):
#table(columns: (2.5fr, 2.5fr, 1fr), stroke: 0.4pt, inset: 3pt,
  [*topic*], [*ours*], [*where*],
  ..n.notes.map(r => ([#r.topic], [#r.ours], [#r.where])).flatten(),
)
