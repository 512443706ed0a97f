# The former project default of the stabilizers: the four section junctions at k_bw = 1e6 N/m
# (the contact stiffness k_s of Table 5.1).  Candidate junctions-k6 of the identification study
# (its verdicts: notebooks/identification.py).  Run with
#   snakemake --cores 2 --config model=config/variants/stabilizers_k1e6.yaml
extends: ../model.yaml
overrides:
  stabilizers.stiffness: {value: 1.0e+6, unit: N/m, source: "former project default: k_s of Table 5.1 (identification candidate junctions-k6)"}
