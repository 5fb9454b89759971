"""A reduced line made dimensionless for the kernel: its units, its modes at unit inertia.

The torsional string (:class:`~drillsim.string.system.StringSystem`) and the axial line
(:class:`~drillsim.string.axial.AxialString`) both hand the kernel a Craig-Bampton
reduction in the paper's units, each kept mode scaled to a unit modal inertia, the
reduced stiffness diagonal (the static shapes and the fixed-interface modes are
orthogonal in stiffness; its coupling terms, zero but for round-off, are checked and
dropped).
"""

from __future__ import annotations

import numpy as np

from .reduction import Reduction

__all__ = ["MAX_MODES", "MAX_AXIAL_MODES", "RK4_RADIUS", "ROUNDOFF", "scaled"]

#: The most fixed-interface modes the kernel's torsional string keeps (the kernel's
#: ``STRING_MODES``; ``tests/test_string_kernel.py`` checks they agree).
MAX_MODES = 6
#: The most its axial line keeps (the kernel's ``AXIAL_MODES``): the axial modes that
#: matter reach past the bit's own axial frequency ``sqrt(n psi)`` (``docs/string.md``).
MAX_AXIAL_MODES = 12
#: The radius of the largest half-disc in the left half-plane inside RK4's stability
#: region (2.6156, computed along every ray; on the imaginary axis it is ``2 sqrt 2``,
#: on the real axis 2.785).
RK4_RADIUS = 2.6155
#: The relative size of the reduced stiffness's coupling terms (and of the modal
#: inertias' departure from 1) accepted as round-off.
ROUNDOFF = 1e-9


def scaled(reduction: Reduction, name: str, inertia: float, stiffness: float,
           most: int = MAX_MODES) -> tuple:
    """``(M, K, scale)``: the reduced inertia and stiffness over ``inertia`` and
    ``stiffness``, each mode scaled to a unit modal inertia (``(u_b, eta) = scale * q``).

    Refuses, naming ``name``, more than ``most`` modes, or a reduction whose
    stiffness is not diagonal or whose modes are not orthogonal in inertia (not one of
    :func:`~drillsim.string.reduction.craig_bampton`).
    """
    if reduction.modes > most:
        raise ValueError(f"{name}: {reduction.modes} modes kept; valid range: 0 <= modes <= "
                         f"{most} (the kernel's string state)")
    m = reduction.modes
    mass = reduction.mass / inertia
    rigidity = reduction.stiffness / stiffness
    scale = np.concatenate([[1.0], 1.0 / np.sqrt(np.diag(mass)[1:])])
    mass = scale[:, None] * mass * scale[None, :]
    rigidity = scale[:, None] * rigidity * scale[None, :]
    off = rigidity - np.diag(np.diag(rigidity))
    if np.abs(off).max(initial=0.0) > ROUNDOFF * np.abs(np.diag(rigidity)).max():
        raise ValueError(f"{name}: the reduced stiffness is not diagonal (not a Craig-Bampton "
                         "reduction of string.craig_bampton)")
    if np.abs(mass[1:, 1:] - np.eye(m)).max(initial=0.0) > ROUNDOFF:
        raise ValueError(f"{name}: the kept modes are not orthogonal in inertia (not a "
                         "Craig-Bampton reduction of string.craig_bampton)")
    return mass, rigidity, scale
