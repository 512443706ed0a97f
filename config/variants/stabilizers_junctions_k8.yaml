# Candidate junctions-k8 of the identification study: the four section junctions at k_bw = 1e8 N/m.
# It ties with the default (junctions-k7) and junctions-k9: the claims of config/claims.yaml
# cannot tell the three apart, and the study's tie-break rule (least_stiff) picked k7.  Run with
#   snakemake --cores 2 --config model=config/variants/stabilizers_junctions_k8.yaml
extends: ../model.yaml
overrides:
  stabilizers.stiffness: {value: 1.0e+8, unit: N/m, source: "identification candidate junctions-k8, tied with the default junctions-k7 (notebooks/identification.py)"}
