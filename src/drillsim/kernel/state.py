"""The state tuple of any length: the elementwise steps of RK4, and its home in ``fs``.

Each system has a state of its own length (``NSTATE`` of its parameter class,
:data:`~drillsim.kernel.layout.PARAMETER_CLASSES`), carried as a tuple of floats.  The
operations here are written once for any length; numba compiles each written out for
the length it is called with (``drillsim._jit.unrolled``).
"""

from .._jit import njit_inline, unrolled

__all__ = ["moved", "stepped", "tail", "read_state", "write_state"]


@unrolled("y[{i}] + c * k[{i}]", length=lambda y, c, k: len(y))
def moved(y, c, k):
    """``y + c k`` for a state and a derivative tuple of the same length."""
    return tuple([a + c * b for a, b in zip(y, k)])


@unrolled("y[{i}] + h * acc[{i}] / 6.0", length=lambda y, h, acc: len(y))
def stepped(y, h, acc):
    """``y + h acc / 6``: the end of an RK4 step from the weighted sum ``acc`` of its stages."""
    return tuple([a + h * b / 6.0 for a, b in zip(y, acc)])


def tail(start):
    """A compiled ``y[start:]`` of a state tuple of any length, ``start`` fixed (numba
    slices a tuple by literal bounds only)."""
    def part(y):
        return tuple(y[start:])
    part.__name__ = part.__qualname__ = f"tail_{start}"
    return unrolled(f"y[{start} + {{i}}]", length=lambda y: len(y) - start)(part)


@unrolled("fs[start + {i}]", length=lambda fs, start, p: p.instance_class.NSTATE)
def read_state(fs, start, p):
    """The state of the system of ``p`` kept in ``fs`` from ``start`` on, as a tuple."""
    return tuple(fs[start:start + type(p).NSTATE])


@njit_inline
def write_state(fs, start, y):
    """Keep the state ``y`` in ``fs`` from ``start`` on."""
    for i in range(len(y)):
        fs[start + i] = y[i]
