# For conda users: the same pins as requirements.lock (which is what the README and CI install).
name: continuum-replications
channels:
  - conda-forge
dependencies:
  - python=3.11
  - pip
  - pip:
      - -r requirements.lock
      - -e .
