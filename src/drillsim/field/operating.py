"""An operating point against its rig's ``[operating]`` window: a warning when far outside.

A rig file's ``[operating]`` table gives the surface RPM and the weight on bit the rig
drills at (``docs/drillers.md``).  A run outside that window is allowed (the model holds
there too, and the user may mean it), but a point *far* outside it is more often a slip
of units (a weight in klbf or tonnes given as kN, a speed in rad/s given as RPM).
:func:`far_outside` names the values that are: below the lowest value over
:data:`FAR_FACTOR` or above the highest times it.  :func:`drillsim.field.simulate` warns
of them (:class:`OperatingRangeWarning`), ``drillsim simulate --rig`` prints them once,
and both run the point.  A rig without an ``[operating]`` table has no window to compare
with.
"""

from __future__ import annotations

import warnings
from typing import TYPE_CHECKING

if TYPE_CHECKING:
    from .rig import Rig

__all__ = ["FAR_FACTOR", "OperatingRangeWarning", "far_outside", "warn_far_outside"]

#: How far outside the ``[operating]`` window a value is "far": beyond its ends by more
#: than this factor (below ``low / FAR_FACTOR`` or above ``high * FAR_FACTOR``).
FAR_FACTOR = 2.0


class OperatingRangeWarning(UserWarning):
    """An operating point far outside its rig's ``[operating]`` window (:func:`far_outside`)."""


def far_outside(rig: Rig, *, rpm: float, wob_kn: float,
                names: tuple = ("rpm", "wob")) -> tuple:
    """What is far outside the ``[operating]`` window of ``rig`` at an operating point.

    Parameters
    ----------
    rig : drillsim.field.Rig
    rpm, wob_kn : float
        The surface rotary speed [RPM] and the weight on bit [kN].
    names : (str, str)
        The names of the two values in the messages (``("--rpm", "--wob")`` on the
        command line).

    Returns
    -------
    tuple of str
        One message per value below ``low / FAR_FACTOR`` or above ``high * FAR_FACTOR`` of
        its range, naming the value, the range and the rule; empty when none is, or when
        the rig has no ``[operating]`` table.
    """
    window = rig.operating
    if window is None:
        return ()
    messages = []
    for name, value, (low, high), unit in ((names[0], rpm, window.rpm, "RPM"),
                                           (names[1], wob_kn, window.wob_kn, "kN")):
        if low / FAR_FACTOR <= value <= high * FAR_FACTOR:
            continue
        messages.append(
            f"{name} {value:g} {unit} is far outside the rig's [operating] range {low:g} to "
            f"{high:g} {unit} (far: below {low / FAR_FACTOR:g} or above "
            f"{high * FAR_FACTOR:g} {unit}, a factor {FAR_FACTOR:g} beyond its ends); running "
            f"it as given (check its unit)")
    return tuple(messages)


def warn_far_outside(rig: Rig, *, rpm: float, wob_kn: float, stacklevel: int = 3) -> None:
    """Warn (:class:`OperatingRangeWarning`) of each message of :func:`far_outside`.

    ``stacklevel`` 3 names the caller of the function that calls this one.
    """
    for message in far_outside(rig, rpm=rpm, wob_kn=wob_kn):
        warnings.warn(message, OperatingRangeWarning, stacklevel=stacklevel)
