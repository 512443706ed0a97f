# The contact torque with the lever arm from the geometric centre, b = R_0 (R_0 x f), instead of
# Eq. 3.61's b = R_0 - e.  Run with
#   snakemake --cores 2 --config model=config/variants/lever_arm_geometric_centre.yaml
extends: ../model.yaml
overrides:
  contact.lever_arm: {value: geometric_centre, unit: "-", source: "the torque that does work on the section's rotation about its geometric centre"}
