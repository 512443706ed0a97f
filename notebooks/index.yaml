# What each notebook shows: the dissertation's number, a one-line caption in our words and the
# chapter it belongs to.  Read by the browsable site (drillstring.site) and the README figures.
fig_3_4_bit_torque: {number: "Fig. 3.4", chapter: "Chapter 3: drill-string model", caption: "Bit-rock torque against bit speed (Eq. 3.52 with the squared denominator)."}
fig_3_5_friction: {number: "Fig. 3.5", chapter: "Chapter 3: drill-string model", caption: "Regularised tanh friction law against the sign function it replaces."}
fig_5_1_eccentricity: {number: "Fig. 5.1", chapter: "Chapter 5: results", caption: "Mass eccentricity and its phase along the bottom-hole assembly."}
fig_a_2_axial_force: {number: "Fig. A.2", chapter: "Appendix A: axial force", caption: "Axial force along the string for the weights on bit used in the study."}
fig_4_1_damping_fits: {number: "Fig. 4.1", chapter: "Chapter 4: damping models", caption: "The three lateral damping laws fitted to the damping ratios of Table 4.1."}
fig_5_10_damping_ratios: {number: "Fig. 5.10", chapter: "Chapter 5: results", caption: "Modal damping ratios of the three lateral damping models over frequency."}
fig_5_2_natural_frequencies: {number: "Fig. 5.2a/b", chapter: "Chapter 5: results", caption: "Lateral and torsional natural frequencies of the meshes of Table 5.2."}
fig_5_4_mac: {number: "Fig. 5.4", chapter: "Chapter 5: results", caption: "Modal assurance criterion between a mesh and the finest one."}
fig_5_5_complete_vs_simplified_220kN_40rpm: {number: "Fig. 5.5", chapter: "Chapter 5: results", caption: "Complete (geometric nonlinear) against simplified model, 220 kN and 40 rpm."}
fig_5_6_complete_vs_simplified_100kN_80rpm: {number: "Fig. 5.6", chapter: "Chapter 5: results", caption: "Complete against simplified model, 100 kN and 80 rpm."}
fig_5_7_complete_vs_simplified_220kN_60rpm: {number: "Fig. 5.7", chapter: "Chapter 5: results", caption: "Complete against simplified model, 220 kN and 60 rpm."}
fig_5_8_bit_speed_cases: {number: "Fig. 5.8", chapter: "Chapter 5: results", caption: "Bit speed of the reduced model in the three drilling cases of Sec. 5.3.1."}
fig_5_9_whirl_cases: {number: "Fig. 5.9", chapter: "Chapter 5: results", caption: "Whirl spectrum and radial displacement at the observation node, three cases."}
fig_5_11_damping_models_100kN_80rpm: {number: "Fig. 5.11", chapter: "Chapter 5: results", caption: "The three damping models at 100 kN and 80 rpm."}
fig_5_12_damping_models_220kN_40rpm: {number: "Fig. 5.12", chapter: "Chapter 5: results", caption: "The three damping models at 220 kN and 40 rpm."}
fig_5_13_damping_models_220kN_60rpm: {number: "Fig. 5.13", chapter: "Chapter 5: results", caption: "The three damping models at 220 kN and 60 rpm."}
fig_d_1_full_vs_reduced_100kN_80rpm: {number: "Fig. D.1", chapter: "Appendix D: modal reduction", caption: "Every-DOF model against the 500-mode reduced model, 100 kN and 80 rpm."}
fig_d_2_full_vs_reduced_220kN_40rpm: {number: "Fig. D.2", chapter: "Appendix D: modal reduction", caption: "Every-DOF model against the reduced model, 220 kN and 40 rpm."}
fig_d_3_full_vs_reduced_220kN_60rpm: {number: "Fig. D.3", chapter: "Appendix D: modal reduction", caption: "Every-DOF model against the reduced model, 220 kN and 60 rpm."}
fig_5_14_map_rayleigh: {number: "Fig. 5.14", chapter: "Chapter 5: results", caption: "Dynamic map (severity, whirl, contact) over weight on bit and top speed, Rayleigh damping."}
fig_5_15_map_adapted: {number: "Fig. 5.15", chapter: "Chapter 5: results", caption: "Dynamic map with the adapted Rayleigh damping."}
fig_5_16_map_polynomial: {number: "Fig. 5.16", chapter: "Chapter 5: results", caption: "Dynamic map with the polynomial damping."}
fig_5_17_dispersion_error: {number: "Fig. 5.17", chapter: "Chapter 5: results", caption: "Error of the diagonal (proportional) approximation of random damping ratios."}
fig_5_18_dispersion_ratios: {number: "Fig. 5.18", chapter: "Chapter 5: results", caption: "Samples of the random modal damping ratios for three dispersions."}
fig_5_19_frf_rayleigh: {number: "Fig. 5.19", chapter: "Chapter 5: results", caption: "Band of lateral frequency responses under random non-proportional damping, Rayleigh mean."}
fig_5_20_frf_adapted: {number: "Fig. 5.20", chapter: "Chapter 5: results", caption: "FRF band around the adapted Rayleigh damping."}
fig_5_21_frf_polynomial: {number: "Fig. 5.21", chapter: "Chapter 5: results", caption: "FRF band around the polynomial damping."}
fig_5_22_probability_rayleigh: {number: "Fig. 5.22", chapter: "Chapter 5: results", caption: "Monte Carlo probability of severe stick-slip and backward whirl, Rayleigh mean damping."}
fig_5_23_probability_adapted: {number: "Fig. 5.23", chapter: "Chapter 5: results", caption: "Probability maps with the adapted Rayleigh mean damping."}
fig_5_24_probability_polynomial: {number: "Fig. 5.24", chapter: "Chapter 5: results", caption: "Probability maps with the polynomial mean damping."}
fig_mc_convergence: {number: "Sec. 5.4", chapter: "Chapter 5: results", caption: "Convergence of the Monte Carlo statistics with the number of samples."}
tables: {number: "Tables 4.1, 5.1, 5.2", chapter: "Tables", caption: "Reference damping ratios, the string's properties and the meshes."}
identification: {number: "(not in the dissertation)", chapter: "Identification of the open values", caption: "Stabilizer layouts and stiffnesses scored against the dissertation's stated regimes."}
# The figures the README shows (small copies of the paper profile in docs/figures/, made by the rule readme_figures).
readme: [fig_5_2_natural_frequencies, fig_5_8_bit_speed_cases, fig_5_14_map_rayleigh, fig_5_19_frf_rayleigh, fig_5_22_probability_rayleigh, identification]
