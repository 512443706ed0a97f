# The former initial state: the string turning rigidly at Omega, the geometric centres at rest.
# Every eccentric mass centre then starts at e Omega, and the slowly decaying BHA span modes keep
# the start-up in the steady window.  Run with
#   snakemake --cores 2 --config model=config/variants/start_rigid_rotation.yaml
extends: ../model.yaml
overrides:
  analysis.initial_state: {value: rigid_rotation, unit: "-", source: "former project default"}
