"""galsph: reproducing Dobbs (2007), The formation of molecular clouds in spiral galaxies."""
import os

__version__ = "0.1.0"

# Numba's thread pool follows OMP_NUM_THREADS, which Snakemake sets to each job's `threads`
# (an explicit NUMBA_NUM_THREADS wins); read by numba when it is first imported, after this.
if "NUMBA_NUM_THREADS" not in os.environ and os.environ.get("OMP_NUM_THREADS", "").isdigit():
    os.environ["NUMBA_NUM_THREADS"] = os.environ["OMP_NUM_THREADS"]
