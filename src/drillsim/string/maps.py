"""The string of a sweep or an operating map: checked once, described in its result.

A sweep on a string (``drillsim.sweep(..., string=)``) runs every cell with one
:class:`~drillsim.string.system.StringSystem`: the string is dimensionless (inertias
over the body's ``I``, stiffnesses over ``C``, time over ``sqrt(I/C)``,
``docs/string.md``), so the groups the sweep varies (``n, psi, beta, lam, W0,
omega0``) leave it unchanged, as they leave the paper's lumped spring unchanged.  An
operating map resolves its rig's ``[string]`` table once
(:func:`map_string`).  This module checks a sweep's ``string=``
(:func:`sweep_string`) and describes it in plain numbers for the result's attributes
and the store's key (:func:`describe_string`; a string under a controlled top drive:
:func:`describe_driven_string`).
"""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np

from .reduction import Reduction
from .system import StringSystem

if TYPE_CHECKING:
    from ..field.rig import Rig
    from .driven import DrivenString

__all__ = ["sweep_string", "describe_string", "describe_driven_string", "map_string", "LUMPED"]

#: How a map or a sweep without a string names its string (the paper's lumped spring).
LUMPED = "lumped (the paper's: one spring on the bit, no pipe inertia)"


def sweep_string(string: StringSystem | Reduction | None) -> StringSystem | None:
    """``string=`` of a sweep as a :class:`~drillsim.string.system.StringSystem` (a
    reduction is made one), or None.  A controlled top drive of the sweep goes on it as
    in :func:`drillsim.simulate` (:class:`~drillsim.string.driven.DrivenString`).

    Raises
    ------
    ValueError
        For anything else.
    """
    if string is None:
        return None
    if not isinstance(string, (StringSystem, Reduction)):
        raise ValueError(f"string must be a drillsim.string.StringSystem, a "
                         f"drillsim.string.Reduction or None, got {type(string).__name__}")
    return string if isinstance(string, StringSystem) else StringSystem.of(string)


def describe_string(system: StringSystem) -> dict:
    """The string of a sweep in plain numbers (JSON): its chain's elements, mass and
    inertia ratio, the modes kept, the damping in the paper's time, the RK4 step limit and
    the kernel's values (:meth:`~drillsim.string.system.StringSystem.kernel_values`,
    which decide the runs)."""
    return {**_chain(system), "first_frequency": float(system.frequencies()[0]),
            "step_limit": float(system.step_limit()),
            "kernel_values": list(system.kernel_values())}


def describe_driven_string(driven: DrivenString) -> dict:
    """A string turned by a controlled top drive in plain numbers (JSON): what the run
    on it integrates, not its string with the top held (:func:`describe_string`).

    The chain, the modes kept and the damping are the held string's; ``top`` is
    ``"top_drive"``, with the drive's groups (``top_drive``: ``inertia`` ``j = J / I``,
    ``kp``, ``ki``, ``kt``), the string's inertia ``top_mass`` carried by the top's static
    shape and its coupling ``top_bit`` to the bit; ``roots`` are those of the linear
    string with its controller, the bit free and the contact left out
    (:meth:`~drillsim.string.driven.DrivenString.eigenvalues`, ``[real, imag]`` pairs in
    the order of their modulus), ``first_frequency`` and ``first_damping_ratio`` those
    of the first oscillating root ``s`` (its imaginary part, and ``-Re(s) / |s|``; None
    when every root is real), and ``step_limit`` and ``kernel_values`` the driven string's
    (:meth:`~drillsim.string.driven.DrivenString.step_limit`,
    :meth:`~drillsim.string.driven.DrivenString.kernel_values`).
    """
    roots = driven.eigenvalues()
    roots = roots[np.lexsort((roots.imag, np.abs(roots)))]
    oscillating = sorted((r for r in roots if r.imag > 0.0), key=lambda r: r.imag)
    first = oscillating[0] if oscillating else None     # None: every root real
    return {**_chain(driven.string), "top": "top_drive",
            "top_drive": {"inertia": driven.inertia, "kp": driven.kp, "ki": driven.ki,
                          "kt": driven.kt},
            "top_mass": driven.top_mass, "top_bit": driven.top_bit,
            "roots": [[float(r.real), float(r.imag)] for r in roots],
            "first_frequency": None if first is None else float(first.imag),
            "first_damping_ratio": None if first is None else float(-first.real / abs(first)),
            "step_limit": float(driven.step_limit()),
            "kernel_values": list(driven.kernel_values())}


def _chain(system: StringSystem) -> dict:
    """The chain, the modes kept and the damping of a string (the descriptions' start), and
    its axial line's (``axial``: None for the paper's hook load on the bit)."""
    chain = system.reduction.chain
    axial = system.axial
    if axial is not None:
        line = axial.reduction.chain
        axial = {"elements": int(line.elements), "mass": line.mass_kind,
                 "mass_ratio": float(line.line.inertia_ratio), "modes": int(axial.modes),
                 "top": "free" if line.line.top.is_free else "clamped",
                 "frequencies": [float(w) for w in np.sqrt(axial.squared_frequencies)],
                 "kernel_values": list(axial.kernel_values())}
    return {"elements": int(chain.elements), "mass": chain.mass_kind,
            "inertia_ratio": float(chain.line.inertia_ratio), "modes": int(system.modes),
            "mud": float(system.mud), "internal": float(system.internal), "axial": axial}


def map_string(rig: Rig, string: StringSystem | Reduction | bool | None = None
               ) -> StringSystem | None:
    """The string an operating map of ``rig`` runs on.

    Parameters
    ----------
    rig : drillsim.field.Rig
    string : drillsim.string.StringSystem, drillsim.string.Reduction, bool or None
        ``None`` (default): the rig's ``[string]`` table resolved
        (:meth:`~drillsim.string.system.StringSystem.of_rig`: its ``N`` or ``"auto"``,
        mass and damping, up to six modes), or the paper's lumped string when the rig
        has no such table; ``False``: the lumped string whatever the rig says;
        ``True``: the rig's table, which must then exist; a system or a reduction: that
        string.

    Returns
    -------
    drillsim.string.StringSystem or None
        None for the lumped string.
    """
    if string is None:
        return None if getattr(rig, "string_model", None) is None else StringSystem.of_rig(rig)
    if string is True:
        return StringSystem.of_rig(rig)
    if string is False:
        return None
    return sweep_string(string)
