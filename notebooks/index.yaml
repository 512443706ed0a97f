# What each notebook shows: the dissertation's number, a one-line caption in our words and the
# chapter it belongs to.  Read by the browsable site (drillstring.site), the README figures and
# the workflow (rules/figures.smk: the report's category and caption of each figure).
#
# Figure families.  A figure with a `family` is drawn by the family notebook notebooks/<family>.py
# (one notebook for figures that differ only in one member value); the others by
# notebooks/<figure>.py.  Per family figure:
#   family  the notebook: map (Figs. 5.14-5.16), frf_band (5.19-5.21), probability_map (5.22-5.24),
#           complete_vs_simplified (5.5-5.7), full_vs_reduced (D.1-D.3), damping_models (5.11-5.13);
#   member  the values the notebook draws the figure for (ctx.member):
#             damping  lateral damping law (map, frf_band, probability_map);
#             reference  the map compared with (map, probability_map; absent for the Rayleigh map itself);
#             case  drilling condition c<W_ob kN>_<rpm> (complete_vs_simplified, full_vs_reduced,
#                   damping_models);
#             zoom_s  the dissertation's zoom window in s, null where it gives none (full_vs_reduced);
#             show_s  plot only the last show_s seconds, null for the whole run (damping_models);
#             impact_and_spectrum  run the wall-contact and whirl-spectrum sections and draw
#                   panel (c) (damping_models, Fig. 5.13 only), with dissertation_extent_hz, the
#                   text's whirl-spectrum extents per law;
#   text    the member's prose, shown as Markdown (ctx.markdown): title, intro (what this member
#           is and what the dissertation reports for it), claims (the comparison with the
#           dissertation).  A number of the run is never typed: it is a placeholder
#           {{ claims.<id>... | spec }}, {{ verdicts.<id> }} or {{ figure.<key>... | spec }}, filled
#           from the claims the notebook judged and the numbers it saved (docs/prose.md;
#           tests/test_prose_numbers.py fails on a typed one).
# The workflow passes member and text to the notebook in its job (DRILLSTRING_JOB), so editing
# one figure's entry reruns that figure only; without a job the notebook reads them here.
fig_3_4_bit_torque: {number: "Fig. 3.4", chapter: "Chapter 3: drill-string model", caption: "Bit-rock torque against bit speed (Eq. 3.52 with the squared denominator)."}
fig_3_5_friction: {number: "Fig. 3.5", chapter: "Chapter 3: drill-string model", caption: "Regularised tanh friction law against the sign function it replaces."}
fig_5_1_eccentricity: {number: "Fig. 5.1", chapter: "Chapter 5: results", caption: "Mass eccentricity and its phase along the bottom-hole assembly."}
fig_a_2_axial_force: {number: "Fig. A.2", chapter: "Appendix A: axial force", caption: "Axial force along the string for the weights on bit used in the study."}
fig_4_1_damping_fits: {number: "Fig. 4.1", chapter: "Chapter 4: damping models", caption: "The three lateral damping laws fitted to the damping ratios of Table 4.1."}
fig_5_10_damping_ratios: {number: "Fig. 5.10", chapter: "Chapter 5: results", caption: "Modal damping ratios of the three lateral damping models over frequency."}
fig_5_2_natural_frequencies: {number: "Fig. 5.2a/b", chapter: "Chapter 5: results", caption: "Lateral and torsional natural frequencies of the meshes of Table 5.2."}
fig_5_4_mac: {number: "Fig. 5.4", chapter: "Chapter 5: results", caption: "Modal assurance criterion between a mesh and the finest one."}
fig_5_5_complete_vs_simplified_220kN_40rpm:
  number: "Fig. 5.5"
  chapter: "Chapter 5: results"
  caption: "Complete (geometric nonlinear) against simplified model, 220 kN and 40 rpm."
  family: complete_vs_simplified
  member: {case: c220_40}
  text:
    title: "Fig. 5.5 — complete and simplified models at $W_{ob}$ = 220 kN, 40 rpm"
    intro: |-
      This is the first of the three cases of Sec. 5.2: a heavy weight on bit at a low top
      speed, $\Omega$ = 40 rpm = 0.67 Hz, where the dissertation reports severe stick-slip
      with forward whirl and no noticeable effect of the geometric forces.
    claims: |-
      - *The regime in the text.* The text classifies this case as severe ($S > 0.8$); a run too
        short to complete a stick-slip cycle cannot reach that value.
      - *Effect of the geometric forces.* The text finds no sensible difference between the
        two models for this case. Ours is measured by the printed maximum differences of the
        radial displacement (relative to the clearance) and of the bit speed (relative to
        $\Omega$): as long as no impact occurs they stay small and the curves of panel (a)
        lie on top of each other, which is the dissertation's conclusion. An onset time
        printed above marks where the two runs separate.
fig_5_6_complete_vs_simplified_100kN_80rpm:
  number: "Fig. 5.6"
  chapter: "Chapter 5: results"
  caption: "Complete against simplified model, 100 kN and 80 rpm."
  family: complete_vs_simplified
  member: {case: c100_80}
  text:
    title: "Fig. 5.6 — complete and simplified models at $W_{ob}$ = 100 kN, 80 rpm"
    intro: |-
      This is the second of the three cases of Sec. 5.2: a moderate weight on bit at
      $\Omega$ = 80 rpm = 1.33 Hz (the caption of Fig. 5.6 prints 1.67 Hz, which is not
      80 rpm; the text gives 1.33 Hz), where the dissertation reports no severe torsional
      vibration, forward whirl and again no major effect of the geometric forces.
    claims: |-
      - *The regime in the text.* The text finds no severe torsional vibration here
        ($S \approx 0$ in Fig. 5.8).
      - *Effect of the geometric forces.* The text draws the same conclusion as for Fig. 5.5:
        the nonlinearities have no major effect. Ours is measured by the printed maximum
        differences of the radial displacement (relative to the clearance) and of the bit
        speed (relative to $\Omega$); an onset time printed above marks where the two runs
        separate. The whirl direction of this case is discussed in the Fig. 5.9 notebook,
        which also checks whether the lateral start-up transient has died out by the end
        of a (longer) reduced-model run.
fig_5_7_complete_vs_simplified_220kN_60rpm:
  number: "Fig. 5.7"
  chapter: "Chapter 5: results"
  caption: "Complete against simplified model, 220 kN and 60 rpm."
  family: complete_vs_simplified
  member: {case: c220_60}
  text:
    title: "Fig. 5.7 — complete and simplified models at $W_{ob}$ = 220 kN, 60 rpm"
    intro: |-
      This is the third case of Sec. 5.2: a heavy weight on bit at $\Omega$ = 60 rpm = 1 Hz,
      where the dissertation reports severe stick-slip followed, after a few seconds, by an
      impact of the string on the borehole wall and backward whirl. After the impact the
      two models diverge quantitatively, but the text finds them qualitatively alike: both
      show the impact, the severe torsional vibration and the whirl regime.
    claims: |-
      - *The regime in the text.* The text classifies the torsional vibration of this case as
        severe before the impact.
      - *Effect of the geometric forces.* The text expects the runs to agree until the
        impact and to separate after it. Ours: the printed onset time is the instant at
        which the radial displacements first differ by more than 1 % of the clearance, and
        the printed maximum differences cover the whole run. If the run ends before any
        node touches the wall (no first contact printed), it cannot show the divergence the
        text describes, only the agreement before it. The reduced-model
        runs of the Fig. 5.13 notebook are longer and report whether, and when, this case
        reaches the wall.
fig_5_8_bit_speed_cases: {number: "Fig. 5.8", chapter: "Chapter 5: results", caption: "Bit speed of the reduced model in the three drilling cases of Sec. 5.3.1."}
fig_5_9_whirl_cases: {number: "Fig. 5.9", chapter: "Chapter 5: results", caption: "Whirl spectrum and radial displacement at the observation node, three cases."}
fig_5_11_damping_models_100kN_80rpm:
  number: "Fig. 5.11"
  chapter: "Chapter 5: results"
  caption: "The three damping models at 100 kN and 80 rpm."
  family: damping_models
  member: {case: c100_80, show_s: null}
  text:
    title: "Fig. 5.11 — the three damping models at $W_{ob}$ = 100 kN, 80 rpm"
    intro: |-
      The first condition of Sec. 5.3.2, $\Omega$ = 80 rpm = 1.33 Hz, has no severe
      torsional vibration. The
      dissertation sees the bit speed settle quickly at the top speed, only minor
      differences between the laws in the radial displacement, and, for the polynomial
      law, an additional low-frequency component and the smallest amplitude.
    claims: |-
      - *Bit speed.* The text sees the bit settle quickly at the top speed, without severe
        vibration. The printed $S$ and settling times are ours; the torsional damping is the
        same for the three laws, so any difference in panel (b) comes through the lateral
        motion (contact torque, unbalance coupling).
      - *Radial displacement.* The text finds the overall behaviour kept and only minor
        differences. Compare the printed steady-window means and the largest differences to
        the Rayleigh run with the clearance.
      - *The polynomial law.* The text attributes a secondary low-frequency component and the
        smallest amplitude to model 3. Our model 3 is the interpolant of Sec. 4.1 (Fig. 4.1
        notebook), which over-damps the modes above about 2 Hz; at the frequencies that drive
        this case (printed: the top speed, 1.33 Hz, and the rolling whirl) the three laws damp
        alike (printed ratios). The registry's claim `models_c100_80` (verdict: {{ verdicts.models_c100_80 }})
        judges both points on the seeded ensembles of the three laws (medians): in this run the
        largest radial displacement is {{ claims.models_c100_80.model 3 has the lowest radial amplitude.polynomial | .2f }}
        of the clearance with model 3 against {{ claims.models_c100_80.model 3 has the lowest radial amplitude.rayleigh | .2f }}
        and {{ claims.models_c100_80.model 3 has the lowest radial amplitude.adapted | .2f }} with models 1 and 2, and the
        share of the radial variance below half the top speed is
        {{ claims.models_c100_80.model 3 has the most low-frequency content.polynomial | .2f }} against
        {{ claims.models_c100_80.model 3 has the most low-frequency content.rayleigh | .2f }} and
        {{ claims.models_c100_80.model 3 has the most low-frequency content.adapted | .2f }}.
      - *Whirl.* The printed whirl frequencies use the same criterion as Fig. 5.9; see that
        notebook for why the sign of the largest peak of this case may not be meaningful
        while the start-up lateral vibration has not died out.
fig_5_12_damping_models_220kN_40rpm:
  number: "Fig. 5.12"
  chapter: "Chapter 5: results"
  caption: "The three damping models at 220 kN and 40 rpm."
  family: damping_models
  member: {case: c220_40, show_s: 25.0}
  text:
    title: "Fig. 5.12 — the three damping models at $W_{ob}$ = 220 kN, 40 rpm"
    intro: |-
      The second condition of Sec. 5.3.2 is a heavy weight on bit and a low top speed,
      $\Omega$ = 40 rpm = 0.67 Hz. The dissertation sees severe stick-slip — the bit nearly
      stops, then overshoots — and, through the torsional–lateral coupling, some
      differences between the laws in the radial displacement; as in Fig. 5.11 the
      polynomial law carries a low-frequency component. The text plots a shortened time
      interval for legibility; we plot the last 25 s of the run (all of it when the run is
      shorter).
    claims: |-
      - *Stick-slip.* The text finds severe torsional vibration for all three laws. Ours:
        the printed $S$ (severe when $S > 0.8$) and panel (b). The torsional damping is the
        same for the three laws, so the bit speed differs only through the lateral motion;
        the largest printed bit-speed differences to the Rayleigh run measure that. The
        index needs a steady window that holds whole stick-slip cycles (see the Fig. 5.8
        notebook for the cycle period); a short run underestimates it.
      - *Radial displacement.* The text reports visible differences between the laws at
        this low top speed, explained by the coupling: during the slip phase the BHA spins
        much faster than the top drive. Compare the printed steady-window statistics and
        the largest differences to the Rayleigh run with the clearance, and note whether
        any node reaches the wall (the contact flag): the text describes this case as
        forward whirl without impact.
      - *The polynomial law.* The text sees low-frequency lateral vibration with model 3. Claim
        `models_c220_40` (verdict: {{ verdicts.models_c220_40 }}) reads the share of the radial variance
        below half the top speed: in this run it is
        {{ claims.models_c220_40.model 3 has the most low-frequency content.polynomial | .2f }} with model 3 against
        {{ claims.models_c220_40.model 3 has the most low-frequency content.rayleigh | .2f }} for model 1 and
        {{ claims.models_c220_40.model 3 has the most low-frequency content.adapted | .2f }} for model 2 (ensemble
        medians). The linear check says why the law cannot add low-frequency content: below 1 Hz
        the three laws damp alike (printed ratios at the drive frequencies, the top speed among
        them), and model 3's over-damping sets in only above about 2 Hz, where it removes
        high-frequency content rather than adding low.
        Each slip phase spins the BHA up and kicks the lateral motion (the bursts of panel (a));
        panel (b) shows that the torsional cycle itself hardly depends on the lateral law.
fig_5_13_damping_models_220kN_60rpm:
  number: "Fig. 5.13"
  chapter: "Chapter 5: results"
  caption: "The three damping models at 220 kN and 60 rpm."
  family: damping_models
  member: {case: c220_60, show_s: null, impact_and_spectrum: true, dissertation_extent_hz: {rayleigh: 4.5, adapted: 7.5, polynomial: 2.0}}
  text:
    title: "Fig. 5.13 — the three damping models at $W_{ob}$ = 220 kN, 60 rpm"
    intro: |-
      The third condition of Sec. 5.3.2 is $\Omega$ = 60 rpm = 1 Hz. In the dissertation the
      bit–rock interaction first drives a severe stick-slip, the string then hits the
      wall, and the motion turns into backward whirl. The radial displacements of the three
      laws end up alike, the bit speeds very different, and model 3 penetrates the wall a
      little more. The whirl spectrum (panel c) confirms the backward whirl; its extent
      depends on the law: $|\dot\theta| < 4.5$ for model 1, $< 7.5$ for model 2 and $< 2$ for
      model 3.

      Panel (c) is the two-sided whirl spectrum of $z = v + jw$ over the steady window (last 20 %).
      The caption of Fig. 5.13 lists the panels in another order than its text; we follow the
      text.
    claims: |-
      - *Sequence of events.* The text describes stick-slip first, then impact, then backward
        whirl. Ours: the printed first-contact times, the severity index before contact,
        and the sign of the largest whirl peak of each law. Every run starts from rest (the
        zero initial conditions of Eqs. 3.48-3.49; docs/identification.md, "Start from rest"): the bit starts at
        zero speed and the first stick phase comes before any lateral motion of note, so a
        first contact after the first stick-slip cycle follows the text's order. The text
        does not state its initial conditions; this part of the sequence rests on that choice.
      - *Radial displacement alike, bit speed very different.* Compare the printed
        steady-window mean $r/r_c$ of the three laws (alike when they agree to a few per
        cent) with the printed largest bit-speed differences to the Rayleigh run.
      - *Model 3 penetrates more.* The text sees a slightly deeper penetration with the
        polynomial law, which it attributes to that law's over-damping of high frequencies.
        Claim `models_c220_60` (verdict: {{ verdicts.models_c220_60 }}) judges it on the ensembles: in
        this run the largest radial displacement over the clearance is
        {{ claims.models_c220_60.model 3 penetrates the wall most.polynomial | .3f }} with model 3 against
        {{ claims.models_c220_60.model 3 penetrates the wall most.rayleigh | .3f }} and
        {{ claims.models_c220_60.model 3 penetrates the wall most.adapted | .3f }} with models 1 and 2.
      - *Spectral extent.* The text orders the laws by the width of their whirl spectrum:
        model 3 narrowest ($|\dot\theta| < 2$), model 1 in between ($< 4.5$), model 2
        widest ($< 7.5$), read here as Hz. Claims `whirl_extent_model1..3` judge each bound
        (verdicts: {{ verdicts.whirl_extent_model1 }}; {{ verdicts.whirl_extent_model2 }};
        {{ verdicts.whirl_extent_model3 }}) and `models_c220_60` the order: in this run the extents at
        1 % of the peak are {{ claims.whirl_extent_model1 | .2f }}, {{ claims.whirl_extent_model2 | .2f }} and
        {{ claims.whirl_extent_model3 | .2f }} Hz for models 1, 2 and 3 (ensemble medians). The mechanism
        is linear: the whirl is a backward rolling near the line of Eq. 5.4
        ({{ figure.rolling_whirl_hz | .2f }} Hz), where the three laws damp alike (printed ratios at
        the rolling frequency). The tail beyond 2 Hz is the response above the resonances, set by
        mass and stiffness, not by damping, so even the large ratios of model 3 there do not
        narrow it. For *torsional speeds differ strongly* the claim reads the relative
        difference of S between the laws, {{ claims.models_c220_60.torsional speeds differ strongly | .1% }}
        in this run (the torsional damping is the same for all three, and the lateral law
        reaches the bit only through the contact torque). The extents depend on the threshold
        (1 % and 10 % printed); the text does not say how it read them off its plot.
fig_d_1_full_vs_reduced_100kN_80rpm:
  number: "Fig. D.1"
  chapter: "Appendix D: modal reduction"
  caption: "Every-DOF model against the 500-mode reduced model, 100 kN and 80 rpm."
  family: full_vs_reduced
  member: {case: c100_80, zoom_s: [50.0, 60.0]}
  text:
    title: "Fig. D.1 — full and reduced models at $W_{ob}$ = 100 kN, 80 rpm"
    intro: |-
      For this condition, $\Omega$ = 80 rpm = 1.33 Hz, the dissertation finds the
      two consistent (its zoom covers $t$ = 50–60 s).
    claims: |-
      - *Agreement.* The text calls the reduced results coherent with the complete model
        for this case. Ours: the printed maximum and rms differences relative to the
        clearance and to $\Omega$. The reduced-vs-simplified line isolates the truncation to
        500 modes and the larger time step; the complete-vs-simplified line is the effect of
        the geometric forces (Fig. 5.6 notebook). If the first is much smaller than the
        reduced-vs-complete difference, the reduction is not what separates the curves.
      - *Whirl.* See the Fig. 5.9 notebook for the whirl direction of this case in the
        reduced model and for why the short-window whirl frequency of a short run is not a
        regime indicator.
fig_d_2_full_vs_reduced_220kN_40rpm:
  number: "Fig. D.2"
  chapter: "Appendix D: modal reduction"
  caption: "Every-DOF model against the reduced model, 220 kN and 40 rpm."
  family: full_vs_reduced
  member: {case: c220_40, zoom_s: null}
  text:
    title: "Fig. D.2 — full and reduced models at $W_{ob}$ = 220 kN, 40 rpm"
    intro: |-
      For this condition, $\Omega$ = 40 rpm = 0.67 Hz (severe stick-slip), the
      dissertation sees some differences in the dynamics but a similar overall behaviour,
      and after some time a small phase lag between the two.
    claims: |-
      - *Agreement.* The text finds the overall behaviour alike with some differences and a
        small phase lag that builds up with time. Ours: the printed maximum and rms
        differences relative to the clearance and to $\Omega$, and the onset time at which
        the radial displacements first differ by more than 1 % of the clearance. The
        reduced-vs-simplified line isolates the truncation to 500 modes and the larger time
        step; the complete-vs-simplified line is the effect of the geometric forces (Fig. 5.5
        notebook). In stick-slip a small difference in when the bit breaks free shifts all
        later cycles, which is the phase lag the text describes; the bit-speed difference
        then grows even if both runs have the same cycle shape.
      - *Indicators.* The printed severity indices of the two runs over the same window are
        the like-for-like comparison; their own-window values cover different parts of the
        history when the runs have different lengths (see the Fig. 5.8 notebook for the
        window length a stick-slip index needs).
fig_d_3_full_vs_reduced_220kN_60rpm:
  number: "Fig. D.3"
  chapter: "Appendix D: modal reduction"
  caption: "Every-DOF model against the reduced model, 220 kN and 60 rpm."
  family: full_vs_reduced
  member: {case: c220_60, zoom_s: null}
  text:
    title: "Fig. D.3 — full and reduced models at $W_{ob}$ = 220 kN, 60 rpm"
    intro: |-
      For this condition, $\Omega$ = 60 rpm = 1 Hz, the dissertation sees the runs
      separate after the string hits the wall (as the complete and simplified models do in
      Fig. 5.7), while both still show the same phenomena.
    claims: |-
      - *Agreement.* The text expects agreement until the impact and a quantitative
        divergence after it. Ours: the printed onset time at which the radial displacements
        first differ by more than 1 % of the clearance, and the maximum differences over the
        span. If the full run ends before any node touches the wall (no first contact
        printed for the complete model), the comparison covers only the phase before the
        impact.
        The reduced-vs-simplified line isolates the truncation to 500 modes and the larger
        time step; the complete-vs-simplified line is the effect of the geometric forces
        (Fig. 5.7 notebook).
      - *Phenomena.* The qualitative check of the text — impact, severe torsional vibration
        and backward whirl in both models — needs a full run that reaches the impact: compare
        the printed contact flags and whirl frequencies of the two runs, which cover the last
        20 % of each run's own length.
fig_5_14_map_rayleigh:
  number: "Fig. 5.14"
  chapter: "Chapter 5: results"
  caption: "Dynamic map (severity, whirl, contact) over weight on bit and top speed, Rayleigh damping."
  family: map
  member: {damping: rayleigh}
  text:
    title: "Fig. 5.14 — dynamic maps with the Rayleigh lateral damping ($C_{L_1}$)"
    intro: |-
      The map of the first lateral damping law, $C_{L_1}$ (Rayleigh), and the features the
      dissertation reads from it; Figs. 5.15 and 5.16 repeat it for the other two laws.
    claims: |-
      - *Stick-slip zone.* The dissertation's severe zone grows toward heavy weights on bit
        and slow top speeds, the usual picture in the literature, and the index is mostly
        small elsewhere. The printed share of severe points that lie in the stick-slip
        corner, the severe fractions inside and outside it, and the lightest severe $W_{ob}$
        per top speed (it should rise with $\Omega$) test this; panel (a) shows the zone
        bounded by the $S$ = 0.8 contour.
      - *Torsional vibration caused by impacts.* Outside the stick-slip zone the text finds
        scattered points with torsional vibration, some of them severe, and blames the wall
        impacts whose torque reaches the bit. If that holds here, the printed mean $S$
        outside the corner is larger with contact than without.
      - *Resonance lines.* The text ties most impact regions to lateral resonances, and sees
        them as lines that lean slightly with $W_{ob}$ because the static axial load moves the
        lateral natural frequencies. The modal analysis above gives the size of that move
        across the grid: a shift of a few per cent moves a resonance at 100 rpm by a few rpm,
        about one column of the `paper` grid (5 rpm) from the lightest to the heaviest
        $W_{ob}$ — a slight lean, as described. In the character map it appears as `B`/`C`
        runs that drift by a column or so over the rows. There are dozens of lateral modes
        (one plane) in the band, so not every mode makes a line.
      - *Backward whirl.* The text's backward-whirl regions follow stick-slip and impact, and
        at one top speed several backward frequencies occur because the section that rolls
        on the wall differs, each at $-\Omega R_o / r_c$ (Eq. 5.4). The printed share of
        backward points within one bin of a rolling line, the sections they are nearest to,
        the number of distinct backward frequencies at one speed, and panel (c) test this.
        Forward whirl should sit on the synchronous line (printed share).
fig_5_15_map_adapted:
  number: "Fig. 5.15"
  chapter: "Chapter 5: results"
  caption: "Dynamic map with the adapted Rayleigh damping."
  family: map
  member: {damping: adapted, reference: rayleigh}
  text:
    title: "Fig. 5.15 — dynamic maps with the adapted Rayleigh lateral damping ($C_{L_2}$)"
    intro: |-
      The second lateral damping law of chapter 4, $C_{L_2}$, keeps the mass-proportional
      term of the Rayleigh law but lets the other term grow only with the square root of the
      frequency (Eq. 4.8). Fitted to the same measured ratios (Table 4.1), it damps the
      higher modes less than $C_{L_1}$. Sec. 5.3.3 draws the same two maps as in Fig. 5.14
      with this law: the severity index $S$ (Eq. 5.2) and the dominant whirl frequency at the
      observation node (Eq. 5.3), both from the steady window (last 20 %) of each run of the
      reduced model (500 modes), every run from the same initial state.
    claims: |-
      - *Effect of the law.* With less damping at the higher lateral modes, the text finds
        more severe lateral vibration toward the high top speeds, and says that the weaker
        damping shows in both maps, because torsional and lateral vibrations feed each
        other. The printed damping ratios in the band of the top speeds and rolling whirls
        say how much lighter $C_{L_2}$ is there than $C_{L_1}$ in this model. The comparison
        table gives the answer of the maps: more contact and backward whirl than for
        Rayleigh, and flags that change mainly at the high top speeds, would match the text.
        Claim `map_model2_high_speed` (verdict: {{ verdicts.map_model2_high_speed }}) reads, in this run: at
        110-140 rpm {{ claims.map_model2_high_speed.more contact at 110-140 rpm.adapted | .1% }} of the points
        touch the wall and {{ claims.map_model2_high_speed.more backward whirl at 110-140 rpm.adapted | .1% }} whirl
        backward, against {{ claims.map_model2_high_speed.more contact at 110-140 rpm.rayleigh | .1% }} and
        {{ claims.map_model2_high_speed.more backward whirl at 110-140 rpm.rayleigh | .1% }} with $C_{L_1}$; at
        40-70 rpm they touch the wall at {{ figure.band_shares.contact.adapted.0 | .1% }} and
        {{ figure.band_shares.contact.rayleigh.0 | .1% }} of the points.
      - *What stays.* The stick-slip zone is set by the bit-rock law and the torsional
        damping, which all three laws share, so its corner should look as in Fig. 5.14
        (printed corner fractions and onset $W_{ob}$). The synchronous and rolling whirl lines
        of panel (c) are geometry and do not depend on the damping; the law only changes
        which points fall on them.
      - *Resonance lines and impact-driven torsion.* As for Fig. 5.14: the lean of the
        contact lines with $W_{ob}$ follows the shift of the lateral frequencies printed above,
        and the mean $S$ outside the corner with and without contact measures the torsional
        vibration that impacts cause.
fig_5_16_map_polynomial:
  number: "Fig. 5.16"
  chapter: "Chapter 5: results"
  caption: "Dynamic map with the polynomial damping."
  family: map
  member: {damping: polynomial, reference: rayleigh}
  text:
    title: "Fig. 5.16 — dynamic maps with the polynomial lateral damping ($C_{L_3}$)"
    intro: |-
      The third lateral damping law, $C_{L_3}$, is a polynomial in the frequency (Eq. 4.12,
      the generalised Rayleigh form of Adhikari) fitted to four of the six measured ratios of
      Table 4.1. The dissertation's fit matches those points exactly but rises steeply beyond
      them, so it over-damps the higher modes. Sec. 5.3.3 draws the same two maps as in
      Fig. 5.14 with this law: the severity index $S$ (Eq. 5.2) and the dominant whirl
      frequency at the observation node (Eq. 5.3), from the steady window (last 20 %) of each
      run of the reduced model (500 modes), every run from the same initial state.
    claims: |-
      - *Effect of the law in the text.* With the higher modes over-damped, the text keeps a
        clear stick-slip zone but finds severe vibration only in a low-frequency range and few
        points where impacts cause torsional vibration; its closing remark is that strong
        damping at high frequency shrinks the backward-whirl region a lot.
      - *Ours.* Claims `map_model3_low_speed` (verdict: {{ verdicts.map_model3_low_speed }}) and
        `map_model3_backward` (verdict: {{ verdicts.map_model3_backward }}); the shares per speed band
        are in the table "The laws per speed band". In this run the points of impact-induced
        torsion are {{ claims.map_model3_low_speed.fewer impact-induced torsion points than model 1.polynomial | .1% }}
        of the map with model 3 against
        {{ claims.map_model3_low_speed.fewer impact-induced torsion points than model 1.rayleigh | .1% }} with
        model 1. Backward whirl covers
        {{ claims.map_model3_backward.backward whirl orders 3 < 1 < 2.polynomial | .1% }},
        {{ claims.map_model3_backward.backward whirl orders 3 < 1 < 2.rayleigh | .1% }} and
        {{ claims.map_model3_backward.backward whirl orders 3 < 1 < 2.adapted | .1% }} of the points with models
        3, 1 and 2, and at 110-140 rpm
        {{ claims.map_model3_backward.less backward whirl at 110-140 rpm than model 1.polynomial | .1% }} with
        model 3 against {{ claims.map_model3_backward.less backward whirl at 110-140 rpm than model 1.rayleigh | .1% }}
        with model 1; "significantly" is read as at most three quarters of model 1 (the claim's
        rule). The linear check gives the mechanism: the interpolated law over-damps only above
        about 2 Hz (printed ratios in the band of the top speeds and rolling whirls), above the
        map's top speeds (40-140 rpm) and most of its backward whirls (the printed rolling lines).
        At those frequencies the three laws damp alike, and the linear steady unbalance orbit
        reaches the clearance at almost the same share of points for each law (the "resonance"
        rows of the table), so the maps can differ mainly at the high-speed end.
      - *What stays.* The stick-slip corner (shared bit-rock law and torsional damping) and
        the reference lines of panel (c) (geometry) do not depend on the lateral law. The
        lean of the resonance lines follows the printed shift of the lateral frequencies with
        $W_{ob}$, as for Fig. 5.14.
fig_5_17_dispersion_error: {number: "Fig. 5.17", chapter: "Chapter 5: results", caption: "Error of the diagonal (proportional) approximation of random damping ratios."}
fig_5_18_dispersion_ratios: {number: "Fig. 5.18", chapter: "Chapter 5: results", caption: "Samples of the random modal damping ratios for three dispersions."}
fig_5_19_frf_rayleigh:
  number: "Fig. 5.19"
  chapter: "Chapter 5: results"
  caption: "Band of lateral frequency responses under random non-proportional damping, Rayleigh mean."
  family: frf_band
  member: {damping: rayleigh}
  text:
    title: "Fig. 5.19 — stochastic frequency response with the Rayleigh lateral damping ($C_{L_1}$)"
    claims: |-
      - *Size of the effect.* The dissertation finds that none of the three dispersions
        changes the response much, although the diagonal errors at $\delta$ = 0.5 are large
        (Fig. 5.17). We agree: on the logarithmic scale of the upper row the Prop, Non-prop and
        Bellos-Inman envelopes lie on top of each other, and relative to the deterministic
        response the bands are at most a few per cent wide (lower row). The exact Non-prop band
        is wider than the Prop one and the gap grows with $\delta$: in this run
        {{ figure.summary.0.1.nonprop_vs_prop_max_band_gap | .1% }}, {{ figure.summary.0.3.nonprop_vs_prop_max_band_gap | .1% }}
        and {{ figure.summary.0.5.nonprop_vs_prop_max_band_gap | .1% }} for $\delta$ = 0.1, 0.3, 0.5.
      - *Where the gap is.* The text sees a small gap only at the largest dispersion near
        2 Hz. Claim `frf_gap_near_2hz` (verdict: {{ verdicts.frf_gap_near_2hz }}): at $\delta$ = 0.5 the gap
        between 1.5 and 2.5 Hz reaches {{ claims.frf_gap_near_2hz.a visible gap near 2 Hz at delta 0.5 | .1% }}
        in this run, against the 10 % the rule calls visible. Above about 1.5 Hz neighbouring modes
        overlap (spacing of about one half-power bandwidth or less, printed counts) and the
        unbalance response at the BHA flattens to a mass line that hardly depends on damping. Our
        largest relative gap lies at {{ figure.summary.0.5.max_gap_at_hz | .2f }} Hz; where that is an
        anti-resonance, $|v|$ is small and a cancellation of modal contributions magnifies any
        change (the gap on the sampled peaks is printed). The positions of the modes depend on open inputs (stabiliser
        positions and stiffness, docs/model_notes.md §2), so a gap "near 2 Hz" in the dissertation may
        be an anti-resonance of its own model that ours places elsewhere.
      - *Bellos-Inman.* Its largest error against the exact solution is
        {{ figure.summary.0.5.bellos_inman_max_relative_error | .1% }} at $\delta$ = 0.5 in this run (printed for
        every $\delta$); compare it with the gap it is meant to capture. The decoupling can work because the off-diagonal terms are small: their standard deviation is
        $\sigma = \delta/\sqrt{m+1}$ times the geometric mean of the two diagonal terms, about
        2 % for $\delta$ = 0.3 and the $m$ = {{ figure.m | d }} modes of this band.
      - *Caveats.* The envelopes are over $N$ samples ({{ figure.samples | d }} in this run, 50 in the
        dissertation) and widen with $N$. The frequency grid does not resolve the resonances
        below about 1 Hz, whose half-power bandwidths ($2\xi_i f_i$, well under 1 mHz at
        0.1-0.3 Hz) are far narrower than the grid step: the highest sampled peak shows only a
        fraction of the resonant amplitude (printed one-mode estimate), and the band width at
        the true peaks, where $|v| \propto 1/\xi$ and the damping matters most, is not seen.
        The `paper` profile's 0.01 Hz step improves but does not remove this.
fig_5_20_frf_adapted:
  number: "Fig. 5.20"
  chapter: "Chapter 5: results"
  caption: "FRF band around the adapted Rayleigh damping."
  family: frf_band
  member: {damping: adapted}
  text:
    title: "Fig. 5.20 — stochastic frequency response with the adapted Rayleigh lateral damping ($C_{L_2}$)"
    claims: |-
      - *The dissertation's reading.* Fig. 5.20 repeats Fig. 5.19: neither a larger
        dispersion nor the off-diagonal terms change the response in the interval.
      - *Ours.* On the logarithmic scale of the upper row this holds: the three envelopes
        coincide. Relative to the deterministic response, however, the adapted law shows the
        largest Non-prop/Prop gap of the three laws: in this run
        {{ figure.summary.0.1.nonprop_vs_prop_max_band_gap | .1% }}, {{ figure.summary.0.3.nonprop_vs_prop_max_band_gap | .1% }}
        and {{ figure.summary.0.5.nonprop_vs_prop_max_band_gap | .1% }} for $\delta$ = 0.1, 0.3, 0.5 (the
        Fig. 5.19 notebook prints those of $C_{L_1}$). As for $C_{L_1}$ it sits at
        {{ figure.summary.0.5.max_gap_at_hz | .2f }} Hz, and the gap on the sampled peaks is small (printed).
        The reason it is larger than with $C_{L_1}$: near the anti-resonance this law damps more
        than the Rayleigh law (printed ratio), and the off-diagonal terms
        scale with the diagonal ones ($\hat C_{ij} = \sqrt{c_i c_j}\,G_{ij}$), so the coupling
        of the modes around the anti-resonance is stronger. Above 1.5 Hz the adapted law damps
        less than $C_{L_1}$ (printed ratios), so there the bands are even narrower:
        the flat part of the response is as insensitive as in Fig. 5.19.
      - *So we agree with the dissertation only in the upper row*: the effect exists but is a
        few per cent of a small response at one anti-resonance, invisible on a log scale.
      - *Bellos-Inman* departs from the exact response by at most
        {{ figure.summary.0.5.bellos_inman_max_relative_error | .1% }} at $\delta$ = 0.5 (printed for every $\delta$).
      - *Caveats* as in Fig. 5.19: $N$ = {{ figure.samples | d }} samples in this run (50 in the
        dissertation); the grid is too coarse for the narrow low-frequency resonances (printed
        one-mode estimate of how much of the highest peak is seen).
fig_5_21_frf_polynomial:
  number: "Fig. 5.21"
  chapter: "Chapter 5: results"
  caption: "FRF band around the polynomial damping."
  family: frf_band
  member: {damping: polynomial}
  text:
    title: "Fig. 5.21 — stochastic frequency response with the polynomial lateral damping ($C_{L_3}$)"
    claims: |-
      - *The dissertation's reading.* With the third law the response near the end of the
        interval becomes sensitive to the uncertainty: the Prop band already widens there, and
        the off-diagonal terms widen it visibly more, which the text relates to the size of
        the damping terms. (The caption of Fig. 5.21 in the text names the second model; the
        text and the figure order show it is the third.)
      - *Ours.* Claim `frf_model3_end_of_interval` (verdict: {{ verdicts.frf_model3_end_of_interval }}). With the
        interpolated law the end of the interval is where the laws part: near 3 Hz model 3
        damps several times more than model 1 (printed ratios), and the
        off-diagonal terms of its random damping, $\hat C_{ij} = \sqrt{c_i c_j}\,G_{ij}$, grow
        with those large diagonal terms. In this run at $\delta$ = 0.5 the non-proportional
        band at 2.6-3 Hz is {{ claims.frf_model3_end_of_interval.wider than model 1 at the end.polynomial | .1% }}
        wide on average against {{ claims.frf_model3_end_of_interval.wider than model 1 at the end.rayleigh | .1% }}
        for model 1, {{ claims.frf_model3_end_of_interval.off-diagonal terms widen the band | .1f }} times its own
        proportional band, and {{ claims.frf_model3_end_of_interval.wider at the end than below 1.8 Hz | .2f }}
        times as wide as below 1.8 Hz. A band a few per cent wide stays thin on the logarithmic
        scale of the upper row.
      - *Bellos-Inman* departs from the exact response by at most
        {{ figure.summary.0.5.bellos_inman_max_relative_error | .1% }} at $\delta$ = 0.5 (printed for every $\delta$).
      - *Caveats* as in Fig. 5.19: $N$ = {{ figure.samples | d }} samples in this run (50 in the
        dissertation); the grid is too coarse for the narrow low-frequency resonances (printed
        one-mode estimate of how much of the highest peak is seen). Near 3 Hz the half-power
        bandwidths (several tens of mHz) exceed the grid step, so the end of the interval is
        resolved, and the absence of a sensitive region there is not a sampling artefact.
fig_5_22_probability_rayleigh:
  number: "Fig. 5.22"
  chapter: "Chapter 5: results"
  caption: "Monte Carlo probability of severe stick-slip and backward whirl, Rayleigh mean damping."
  family: probability_map
  member: {damping: rayleigh}
  text:
    title: "Fig. 5.22 — probability maps with the random Rayleigh lateral damping ($C_{L_1}$)"
    claims: |-
      The dissertation reads four features from Fig. 5.22; the registry judges each (claims
      `pmap_two_zones`, `pmap_severe_near_resonance`, `pmap_impact_severe`,
      `pmap_backward_resonance`, verdicts printed above), and the printed statistics add detail.
      In this run ({{ figure.summary.points | d }} points, {{ figure.summary.samples | d }} runs each) the map
      has {{ figure.summary.severe.never | d }} points never severe, {{ figure.summary.severe.always | d }} always and
      {{ figure.summary.severe.mixed | d }} mixed (verdict of `pmap_two_zones`: {{ verdicts.pmap_two_zones }}), and
      {{ figure.summary.share_of_always_severe_points_in_corner | .0% }} of the always-severe points lie in the
      stick-slip corner. What the contact does to the torsion is read at one point at a time, between
      its samples that touch the wall and those that do not: at 40-70 rpm the contact changes P(severe) by
      {{ claims.pmap_impact_severe.contact raises P(severe) at low speed | .3f }} on average, by
      {{ claims.pmap_impact_severe.it raises it more at low than at high speed | .3f }} more than at
      110-140 rpm, and at heavy W_ob by {{ claims.pmap_impact_severe.impact lowers P(severe) at high W_ob | .3f }}
      (verdict of `pmap_impact_severe`: {{ verdicts.pmap_impact_severe }}). Whether a resonance point can
      have a small chance of severe torsion (`pmap_severe_near_resonance`:
      {{ verdicts.pmap_severe_near_resonance }}) depends on how far the random damping moves a run: the
      modal ratios move by a few per cent at delta = 0.3 (Fig. 5.17), and the median spread of S
      between the runs of a point is {{ figure.summary.median_spread_of_S_over_runs | .2g }}, so only a
      point within that distance of S = 0.8 can be mixed. Backward whirl (`pmap_backward_resonance`:
      {{ verdicts.pmap_backward_resonance }}): its mean P on the resonance points exceeds that off them
      by {{ claims.pmap_backward_resonance.backward whirl on the resonances | .2f }};
      where the stick-slip drives the string into the wall, backward whirl follows the contact rather
      than the resonances (compare the deterministic map's contact and resonance shares per speed
      band, Fig. 5.14 notebook).

      - *Two well-defined zones, one always and one never severe.* Expected: many points
        with P(severe) = 0 or 1 and few mixed ones, the always-severe points in the
        stick-slip corner (heavy $W_{ob}$, slow $\Omega$). See the never/always/mixed counts,
        the mean P(severe) inside and outside the corner, and the share of always-severe points
        that lie in it.
      - *Impact-driven torsional vibration near lateral resonances.* Outside the stick-slip
        zone the text sees small probabilities of severe vibration at points close to lateral
        natural frequencies, larger at slower speeds, and lower again at heavy $W_{ob}$. The
        per-run P(severe | contact) against P(severe | no contact) outside the corner tests the
        link to wall contact.
      - *Backward whirl near resonances, fading towards the stick-slip zone.* See the mean
        P(backward) with and without wall contact, and P(backward | severe) against
        P(backward | not severe): the text implies the first is the smaller.
      - *How much the random damping moves a run.* The printed spread of $S$ over the runs of
        one point and the CV of the radial RMS say whether a mixed cell can occur at all: with
        $\delta$ = 0.3 the diagonal of the modal damping moves by only a few per cent per mode
        (Fig. 5.17), so points far from a regime boundary stay at 0 or 1.

      *Which profile can test this.* A run whose steady window is shorter than one torsional
      period (the `quick` profile) cannot be severe, and its random damping hardly moves the
      regime: the printed spread of $S$ and the printed interval widths say so for the run at
      hand. With few runs per point a share of 0 or 1 keeps a wide 95 % interval (printed), so
      only the `paper` and `full` profiles (50 runs a point) allow a comparison; even there a
      share near 0.5 keeps the half-width printed above, as large as some of the differences
      the text describes.
fig_5_23_probability_adapted:
  number: "Fig. 5.23"
  chapter: "Chapter 5: results"
  caption: "Probability maps with the adapted Rayleigh mean damping."
  family: probability_map
  member: {damping: adapted, reference: rayleigh}
  text:
    title: "Fig. 5.23 — probability maps with the random adapted Rayleigh lateral damping ($C_{L_2}$)"
    claims: |-
      The dissertation reads Fig. 5.23 as Fig. 5.22 on a larger scale: the same zones, more
      points with impact-driven severe torsional vibration at the slower speeds, which it
      explains by the interplay of stick-slip and backward whirl (backward whirl brings high
      excitation frequencies into the lateral model), although this law damps the low modes
      slightly more and the high ones less than $C_{L_1}$.

      - *Zones.* Tested as for Fig. 5.22: never/always/mixed counts, mean P(severe) inside and
        outside the stick-slip corner, share of the always-severe points in the corner.
      - *More impact-driven severity at slow speeds.* Outside the corner, compare
        P(severe | contact) with P(severe | no contact), and with the same numbers printed by
        the notebook of Fig. 5.22: "larger scale" means larger values here.
      - *Backward whirl and severity together.* P(backward | severe) against
        P(backward | not severe): the text's explanation needs the first to be substantial.
      - *Against Fig. 5.22.* This figure reads the Rayleigh map too (section "Against the
        Rayleigh map"): both laws' never / always / mixed counts and their mean probabilities
        per speed band. Claim `pmap_model2_larger` (verdict: {{ verdicts.pmap_model2_larger }}) asks for more
        backward whirl, more mixed points and more contact-driven severe torsion at 40-70 rpm
        than with $C_{L_1}$. In this run the mean P(backward) is
        {{ claims.pmap_model2_larger.more backward whirl.adapted | .3f }} against
        {{ claims.pmap_model2_larger.more backward whirl.rayleigh | .3f }}, the mixed points number
        {{ claims.pmap_model2_larger.more mixed points.adapted | d }} against
        {{ claims.pmap_model2_larger.more mixed points.rayleigh | d }}, and the mean P(severe and contact) at
        40-70 rpm is {{ claims.pmap_model2_larger.more contact-driven severe torsion at low speed.adapted | .3f }}
        against {{ claims.pmap_model2_larger.more contact-driven severe torsion at low speed.rayleigh | .3f }}. At the
        grid's top speeds the adapted law damps close to the Rayleigh law (Fig. 5.10), and the
        severe points are the bit-rock stick-slip that every lateral law shares, so the two maps
        can differ only a little.

      *What a short run shows.* A run whose steady window is shorter than one torsional period
      cannot be severe, and the spread of $S$ between the runs of a point
      ({{ figure.summary.median_spread_of_S_over_runs | .2g }} in this run, median) says how far the random
      damping moves a run. With few runs per point the Wilson half-width stays large
      ({{ figure.summary.largest_wilson_half_width | .2f }} at most in this run), and nothing can confirm or
      refute "a larger scale"; that needs the `paper` profile.
fig_5_24_probability_polynomial:
  number: "Fig. 5.24"
  chapter: "Chapter 5: results"
  caption: "Probability maps with the polynomial mean damping."
  family: probability_map
  member: {damping: polynomial, reference: rayleigh}
  text:
    title: "Fig. 5.24 — probability maps with the random polynomial lateral damping ($C_{L_3}$)"
    claims: |-
      The dissertation reads three features from Fig. 5.24:

      - *A high-probability zone of severe torsional vibration that goes with backward
        whirl.* Tested by the never/always/mixed counts, the mean P(severe) in the stick-slip
        corner, and by P(backward | severe) against P(backward | not severe).
      - *Little impact-driven severity, despite frequent backward whirl*, unlike Figs. 5.22
        and 5.23: outside the corner P(severe | contact) should be close to
        P(severe | no contact) here, while it is larger in the other two maps.
      - *Backward whirl less frequent at high speeds, as in the deterministic map (Fig. 5.16),
        slightly more frequent at low speeds.* Read from panel (b) and the text map along the
        rows.

      Claim `pmap_model3` judges the second and third features against Fig. 5.22 (verdict:
      {{ verdicts.pmap_model3 }}; section "Against the Rayleigh map" prints both laws per speed band). In
      this run the largest P(backward) of the interpolated law is
      {{ claims.pmap_model3.a high chance of backward whirl somewhere | .2f }}; at 110-140 rpm its mean is
      {{ claims.pmap_model3.less backward whirl at 110-140 rpm.polynomial | .3f }} against
      {{ claims.pmap_model3.less backward whirl at 110-140 rpm.rayleigh | .3f }} with $C_{L_1}$; and the mean
      P(severe and contact) is {{ claims.pmap_model3.less contact-induced severe torsion.polynomial | .4f }}
      against {{ claims.pmap_model3.less contact-induced severe torsion.rayleigh | .4f }}. The mechanism: the
      severe points are the bit-rock law's stick-slip (the never / always / mixed counts of both laws
      are printed above), shared by every lateral law. Model 3
      over-damps only above about 2 Hz (Fig. 5.10), above the top speeds of the grid, so it can
      thin out the backward whirl at the fast end but not the stick-slip. The random damping
      perturbs each law by the same relative amount (the diagonal moves by $G_{ii}$, Fig. 5.17), so
      differences between Figs. 5.22-5.24 come from the deterministic laws, not from the randomness.

      *What a short run shows.* As for Figs. 5.22 and 5.23: a steady window shorter than a
      torsional period holds no severe run, the spread of $S$ between the runs of one point is
      printed above ({{ figure.summary.median_spread_of_S_over_runs | .2g }}, median), and with few runs per point
      every share carries a wide Wilson interval ({{ figure.summary.largest_wilson_half_width | .2f }} at most
      in this run); the `paper` profile is needed for the comparison.
fig_mc_convergence: {number: "Sec. 5.4", chapter: "Chapter 5: results", caption: "Convergence of the Monte Carlo statistics with the number of samples."}
tables: {number: "Tables 4.1, 5.1, 5.2", chapter: "Tables", caption: "Reference damping ratios, the string's properties and the meshes."}
torque_budget: {number: "(not in the dissertation)", chapter: "Identification of the open values", caption: "Torque budget of the two contact cases (160 kN, 105 rpm; 220 kN, 60 rpm) and the linear check of the torsional response."}
identification: {number: "(not in the dissertation)", chapter: "Identification of the open values", caption: "Stabilizer layouts and stiffnesses scored against the dissertation's stated regimes."}
mechanisms: {number: "(not in the dissertation)", chapter: "Identification of the open values", caption: "The contact and backward whirl of the model-1 map with the torsion locked: stick-slip-driven, resonance-driven or other, per speed band."}
# The figures the README shows (small copies of the paper profile in docs/figures/, made by the rule readme_figures).
readme: [fig_5_2_natural_frequencies, fig_5_8_bit_speed_cases, fig_5_14_map_rayleigh, fig_5_19_frf_rayleigh, fig_5_22_probability_rayleigh, identification]
