"""The one thread setter that every stage uses."""
import numba
import pytest

from galsph.errors import InputError
from galsph.parallel import set_threads


@pytest.mark.parametrize("bad", [0, -1, numba.config.NUMBA_NUM_THREADS + 1, 1.5, True, "2"])
def test_bad_thread_counts_are_input_errors(bad):
    before = numba.get_num_threads()
    with pytest.raises(InputError, match="NUMBA_NUM_THREADS"):
        set_threads(bad)
    assert numba.get_num_threads() == before


def test_thread_count_is_set_and_none_leaves_it():
    try:
        set_threads(1)
        assert numba.get_num_threads() == 1
        set_threads(None)
        assert numba.get_num_threads() == 1
    finally:
        numba.set_num_threads(numba.config.NUMBA_NUM_THREADS)


def test_numba_pool_follows_omp_num_threads_as_snakemake_sets_it():
    import os
    import subprocess
    import sys

    env = {k: v for k, v in os.environ.items() if k != "NUMBA_NUM_THREADS"}
    code = "import galsph, numba; print(numba.config.NUMBA_NUM_THREADS)"
    out = subprocess.run([sys.executable, "-c", code], env={**env, "OMP_NUM_THREADS": "1"},
                         capture_output=True, text=True, check=True).stdout
    assert out.strip() == "1"
    out = subprocess.run([sys.executable, "-c", code],
                         env={**env, "OMP_NUM_THREADS": "1", "NUMBA_NUM_THREADS": "2"},
                         capture_output=True, text=True, check=True).stdout
    assert out.strip() == "2"
