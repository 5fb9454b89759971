"""The kernel's vector field where it is linear, as a matrix (a helper of the string tests)."""

import numpy as np

from drillsim.events import Mode
from drillsim.kernel import systems


def kernel_matrix(p, rows, nstate):
    """The vector field of the kernel's system ``p`` on the state entries ``rows``, in
    downward slip with the contact at its nominal value (``n Delta = 0``), as a matrix:
    column ``k`` is the response to a unit state in ``rows[k]`` (the field is linear
    there, so the columns are exact)."""
    zero = (0.0,) * nstate
    tab = np.zeros((2, 2))
    base = np.array(systems.rhs(int(Mode.SLIP_DOWN), p, tab, 0.0, zero, 0.0))
    A = np.zeros((len(rows), len(rows)))
    for k, row in enumerate(rows):
        y = list(zero)
        y[row] = 1.0
        A[:, k] = (np.array(systems.rhs(int(Mode.SLIP_DOWN), p, tab, 0.0, tuple(y), 0.0))
                   - base)[rows]
    return A
