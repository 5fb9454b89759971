"""A run in field units: an operating point and a duration as drillers give them.

:func:`drillsim.simulate` takes the dimensionless groups and a dimensionless end time
``tau`` (one unit is ``sqrt(I/C)`` seconds).  :func:`simulate` takes a rig and its
operating point (``rpm="120 RPM"``, ``wob="20 klbf"``, or plain numbers in RPM and kN
as :meth:`Rig.params <drillsim.field.Rig.params>`), or groups with physical scales, and
a duration with its unit: seconds, minutes or hours of drilling (``"60 s"``,
``"2 min"``), converted to ``t_end`` with the rig's time scale, or bit revolutions
(``"300 rev"``), passed on as ``revolutions``.  :func:`parse_duration` is that conversion
alone (``drillsim simulate --rig ... --duration 60s`` uses it).
"""

from __future__ import annotations

from typing import TYPE_CHECKING

from ..params import Params
from .. import units as U
from ..string.system import StringSystem
from .operating import warn_far_outside
from .rig import Rig
from .top_drive import RigTopDrive

if TYPE_CHECKING:
    from ..result import SimulationResult

__all__ = ["REVOLUTION_UNITS", "parse_duration", "operating_value", "simulate"]

#: The spellings of a duration counted in bit revolutions (case ignored).
REVOLUTION_UNITS = ("rev", "revs", "revolution", "revolutions", "turns")


def parse_duration(params: Params | None, text: str, name: str = "duration") -> dict:
    """A duration with its unit as the keyword argument of :func:`drillsim.simulate`.

    Parameters
    ----------
    params : Params or None
        The run's groups; their physical scales convert a time (None is enough for
        revolutions).
    text : str
        ``"<number> <unit>"``: a time (``s``, ``min``, ``h`` and their spellings of
        :mod:`drillsim.units`, e.g. ``"60 s"``, ``"60s"``, ``"1.5 min"``) or bit
        revolutions (:data:`REVOLUTION_UNITS`, e.g. ``"300 rev"``).
    name : str
        The argument's name in error messages (``--duration`` on the command line).

    Returns
    -------
    dict
        ``{"t_end": tau}`` for a time, ``{"revolutions": n}`` for revolutions.

    Raises
    ------
    ValueError
        Naming ``name``: no unit, a unit that is neither a time nor revolutions, a
        duration that is not positive, or a time without physical scales.
    """
    valid = (f"units of time: {', '.join(U.UNITS['time'])}; or bit revolutions: "
             f"{', '.join(REVOLUTION_UNITS)}")
    read = U.parse_number(text) if isinstance(text, str) else None
    if read is None or not read[1]:
        raise ValueError(f"{name} = {text!r} is not '<number> <unit>', e.g. \"60 s\" or "
                         f"\"300 rev\" ({valid})")
    number, unit = read
    if not number > 0:
        raise ValueError(f"{name} = {text!r} is out of range; valid range: a duration > 0")
    if unit.lower() in REVOLUTION_UNITS:
        return {"revolutions": number}
    try:
        seconds = U.parse(name, text, "time")
    except ValueError:
        raise ValueError(f"{name} = {text!r}: {unit!r} is neither a time nor revolutions "
                         f"({valid})") from None
    if params is None or params.scales is None:
        raise ValueError(f"{name} = {text!r} is a time in seconds and needs the physical scales "
                         "of a rig (params from drillsim.field.load_rig(...).params(...)); or "
                         "give the duration in bit revolutions, e.g. \"300 rev\"")
    return {"t_end": params.scales.from_field("time", seconds, "s")}


def operating_value(name: str, value: float | str, kind: str, unit: str) -> float:
    """An operating value in ``unit``: a plain number is in ``unit``, a string carries its own.

    ``operating_value("wob", "20 klbf", "force", "kN")`` is 88.96 (kN), and
    ``operating_value("wob", 50, "force", "kN")`` is 50.
    """
    if isinstance(value, str):
        return U.parse(name, value, kind) / U.factor(kind, unit)
    return value


def simulate(point: Rig | Params, duration: str, *, rpm: float | str | None = None,
             wob: float | str | None = None, **kwargs) -> SimulationResult:
    """Simulate an operating point of a rig for a duration given with its unit.

    Parameters
    ----------
    point : Rig or Params
        A rig (then give ``rpm`` and ``wob``), or groups with physical scales
        (:meth:`Rig.params <drillsim.field.Rig.params>`, :func:`drillsim.field.from_physical`).
    duration : str
        ``"60 s"``, ``"2 min"``, ``"300 rev"`` (:func:`parse_duration`).
    rpm, wob : float or str
        With a rig: the surface rotary speed (a number in RPM, or a quantity such as
        ``"120 rev/min"``) and the weight on bit (a number in kN, or ``"20 klbf"``).
    **kwargs
        Passed to :func:`drillsim.simulate` (``dt``, ``tol``, ``dphi0``, ...), but not
        ``t_end`` or ``revolutions``, which the duration sets.  A rig with a ``[string]``
        table runs on its resolved string (``string=`` its
        :meth:`StringSystem.of_rig <drillsim.string.StringSystem.of_rig>`, as ``drillsim
        simulate --rig`` does) unless ``string`` is given (``string=None``: the paper's
        lumped string).  ``top_drive`` may be the rig's drive in field units
        (``top_drive=rig.top_drive``, a :class:`~drillsim.field.RigTopDrive`, in the rig's
        groups through :meth:`~drillsim.field.RigTopDrive.model`): at the top of the rig's
        string, resolved or lumped; without it the top is the paper's stiff drive.

    Warns
    -----
    drillsim.field.operating.OperatingRangeWarning
        When ``rpm`` or ``wob`` is far outside the rig's ``[operating]`` range
        (:func:`~drillsim.field.operating.far_outside`: beyond its ends by more than a
        factor 2); the point is run all the same.

    Returns
    -------
    SimulationResult
        Its parameters carry the rig's scales: ``result.to_physical()`` and
        ``result.plot(field=True)`` are in field units.

    Examples
    --------
    >>> from drillsim import field
    >>> rig = field.load_rig("well-b-pdc-8.5in")
    >>> run = field.simulate(rig, "60 s", rpm="200 RPM", wob="50 kN")
    >>> f"{run.to_physical().summary.duration_s:.6g} s"
    '60 s'
    """
    from ..model import simulate as simulate_groups

    taken = [k for k in ("t_end", "revolutions") if k in kwargs]
    if taken:
        raise ValueError(f"give the duration only (it sets t_end or revolutions), not "
                         f"{' and '.join(taken)}")
    if isinstance(point, Rig):
        missing = [n for n, v in (("rpm", rpm), ("wob", wob)) if v is None]
        if missing:
            raise ValueError(f"a rig needs its operating point: give {' and '.join(missing)} "
                             "(e.g. rpm=120, wob=50 in RPM and kN, or rpm=\"120 RPM\", "
                             "wob=\"20 klbf\")")
        speed = operating_value("rpm", rpm, "rotary_speed", "rpm")
        weight = operating_value("wob", wob, "force", "kN")
        params = point.params(rpm=speed, wob_kn=weight)
        warn_far_outside(point, rpm=speed, wob_kn=weight)
        if point.string_model is not None and "string" not in kwargs:
            kwargs["string"] = StringSystem.of_rig(point)
        if isinstance(kwargs.get("top_drive"), RigTopDrive):
            kwargs["top_drive"] = kwargs["top_drive"].model(point)
    elif isinstance(point, Params):
        if rpm is not None or wob is not None:
            raise ValueError("rpm and wob are for a rig; these groups have their operating "
                             "point already (params.replace(omega0=..., W0=...) to change it)")
        params = point
    else:
        raise ValueError(f"point must be a drillsim.field.Rig or a drillsim.Params, got "
                         f"{type(point).__name__}")
    return simulate_groups(params, **parse_duration(params, duration), **kwargs)
