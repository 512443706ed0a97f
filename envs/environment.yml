# Conda environment equivalent to envs/requirements.txt, for `snakemake --use-conda`.
# The pins are the same; pip installs them inside the conda Python so both routes
# resolve to identical packages.
name: drillstring
channels:
  - conda-forge
dependencies:
  - python=3.11
  - pip
  - pip:
      - -r requirements.txt
      - -e ..
