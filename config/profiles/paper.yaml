# Workflow sizes of the default profile: the dissertation's resolution.
profile: paper
mesh:
  simulation: {value: 4n, unit: "-", source: "Sec. 5.1: mesh 4n is the converged choice"}
  convergence: {value: [n, 2n, 3n, 4n, 5n], unit: "-", source: "Table 5.2"}
  mac_reference: {value: 5n, unit: "-", source: "Sec. 5.1 / Fig. 5.4"}
  mac_modes: {value: 200, unit: "-", source: "Fig. 5.4: first 200 lateral modes"}
wob_reference: {value: 220.0, unit: kN, source: "Sec. 5.1: convergence shown for W_ob = 220 kN"}
