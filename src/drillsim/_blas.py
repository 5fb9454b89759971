"""One BLAS thread for the small dense eigenproblems of the analyses.

The collocation matrices of :mod:`drillsim.spectral` have a few hundred rows; on them a
multi-threaded BLAS (OpenBLAS, as numpy and scipy wheels ship it) spends more time
synchronising its threads than computing, and on a machine whose cores are busy (a
sweep's workers, a test run) its threads spin: measured on 2 cores with other work
running, ``scipy.linalg.eigvals`` of a 300 x 300 matrix took 3.8 s with two threads and
0.08 s with one (docs/performance.md).  :func:`one_thread` limits the BLAS to one thread
for the duration of a block, through threadpoolctl where it is installed (the ``fast``
extra); without it the block runs as it would anyway.
"""

from __future__ import annotations

import contextlib

__all__ = ["one_thread", "one_thread_from_now"]

_controller = None


def _limits():
    global _controller
    try:
        import threadpoolctl
    except ImportError:
        return contextlib.nullcontext()
    if _controller is None:
        _controller = threadpoolctl.ThreadpoolController()
    return _controller.limit(limits=1, user_api="blas")


@contextlib.contextmanager
def one_thread():
    """A block in which the BLAS uses one thread (a no-op without threadpoolctl)."""
    with _limits():
        yield


def one_thread_from_now() -> None:
    """Limit the BLAS to one thread for the rest of this process (a worker that shares the
    cores with others, :func:`drillsim.gallery.build_gallery`); a no-op without
    threadpoolctl."""
    try:
        import threadpoolctl
    except ImportError:
        return
    threadpoolctl.threadpool_limits(limits=1, user_api="blas")
