# The former project default of damping model 3: Eq. 4.12 (k = 3) fitted to the four kept points of
# Table 4.1 by non-negative least squares.  The constraint c_n >= 0 drives c2* and c3* to zero, so the
# law is a Rayleigh law fitted to four points, without the high-frequency over-damping of the text's
# model 3 (README, Deviations).  Run with
#   snakemake --cores 2 --config model=config/variants/polynomial_nonnegative.yaml
extends: ../model.yaml
overrides:
  damping.polynomial_fit: {value: nonnegative, unit: "-", source: "former project default: non-negative least squares (c2* = c3* = 0)"}
