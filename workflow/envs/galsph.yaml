# The software of every rule (`conda:` in workflow/rules/*.smk), for
#   snakemake --software-deployment-method conda ...
# The compiled dependencies come from conda-forge, with the lower bounds of pyproject.toml;
# galsph itself (and what conda-forge does not carry here: snakemake, which pip takes from
# galsph's own dependencies) is installed by pip from this checkout, editable, so the rules run
# the code of the checkout. `-e ../..` is resolved from the folder conda reads the file in:
# workflow/envs/ for `conda env create -f workflow/envs/galsph.yaml`, and Snakemake's copy
# .snakemake/conda/<hash>.yaml for the workflow: both the repository root when snakemake runs
# there with the default --conda-prefix (with another prefix, install galsph into the
# environment by hand).
channels:
  - conda-forge
  - nodefaults
dependencies:
  - python>=3.11
  - pip
  - numpy>=2.0
  - numba>=0.60
  - h5py>=3.11
  - xarray>=2024.6
  - netcdf4>=1.7
  - pandas>=2.2.2
  - matplotlib-base>=3.8.4
  - scipy>=1.13
  - tqdm>=4.60
  - pyyaml>=6.0
  - pytest>=8
  - pip:
      - -e ../..
