"""The one place that sets how many threads numba's parallel loops use."""
from galsph.errors import InputError


def set_threads(threads):
    """Run numba's parallel loops on `threads` threads (None leaves the count as it is).

    Snakemake sets OMP_NUM_THREADS, not numba's count, so every stage passes its `threads` here.
    InputError unless 1 <= threads <= NUMBA_NUM_THREADS (the pool numba was started with).
    """
    if threads is None:
        return
    import numba

    limit = numba.config.NUMBA_NUM_THREADS
    if isinstance(threads, bool) or not isinstance(threads, int) or not 1 <= threads <= limit:
        raise InputError(f"threads={threads!r}: must be an integer in 1..{limit} "
                         "(NUMBA_NUM_THREADS)")
    numba.set_num_threads(threads)
