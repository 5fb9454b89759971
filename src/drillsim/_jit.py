"""Optional numba compilation of the scalar kernels.

The integrator's kernels are written once, as plain scalar Python over numpy
arrays.  When numba is installed (``pip install drillsim[fast]``) they are
compiled in nopython mode and cached on disk, so a second process loads them
instead of compiling again.  Without numba, or with ``NUMBA_DISABLE_JIT=1`` or
``DRILLSIM_DISABLE_NUMBA=1`` in the environment, the very same functions run
as ordinary Python.
"""

import os

__all__ = ["njit", "NUMBA_ENABLED"]

_disabled = os.environ.get("DRILLSIM_DISABLE_NUMBA", "") not in ("", "0")

try:
    if _disabled:
        raise ImportError
    import numba as _numba
except ImportError:  # pure-Python path
    _numba = None

NUMBA_ENABLED = _numba is not None and not _numba.config.DISABLE_JIT


def njit(func):
    """Compile ``func`` with numba (nopython, cached) when available."""
    if _numba is None:
        return func
    return _numba.njit(cache=True, nogil=True)(func)
