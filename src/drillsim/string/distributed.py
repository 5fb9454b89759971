r"""The bit on the distributed string linearised with its delay: the roots and a Nyquist count.

:mod:`drillsim.string.linear` linearises the bit on the *reduced* string; here the string
is the wave equation itself (``docs/string.md``, "The model" and "Damping"): on each
uniform piece of a :class:`~drillsim.string.line.Line` (the torsional string, top
clamped; optionally the axial line too, top free under the hook load or clamped)

.. math::

    m\,u_{tt} = \bigl(R\,(u_x + t_v\,u_{xt})\bigr)_x - k\,m\,u_t .

**The pipe's dynamic stiffness at the bit.** A motion ``e^{\sigma t}`` (``sigma`` in 1/s)
of a piece solves ``R^* u_xx = m sigma (sigma + k) u`` with ``R^* = R (1 + t_v sigma)``,
so ``u = A cosh(gamma x) + B sinh(gamma x)`` with the complex wavenumber

.. math::

    \gamma(\sigma) = \sigma \sqrt{\frac{(1 + k/\sigma)\, m}{R\,(1 + t_v \sigma)}} ,

and the state ``(u, T)``, ``T = R^* u_x``, crosses a piece of length ``L`` by the
transfer matrix ``[[cosh gamma L, sinh(gamma L) / (R^* gamma)], [R^* gamma sinh gamma L,
cosh gamma L]]`` (``[[1, L / R^*], [0, 1]]`` for a massless piece).  Only the ratio
``T / u`` at the bit matters, so the state is carried across by that matrix over
``cosh gamma L``,

.. math::

    (u, T) \mapsto \bigl(u + \tanh(\gamma L)\, T / (R^*\gamma),\;
    R^*\gamma \tanh(\gamma L)\, u + T\bigr),

and normalised after each piece (every entry is even in ``gamma``, so its branch does
not matter, and ``tanh`` stays bounded where ``cosh`` and ``sinh`` overflow), from
``(0, 1)`` at a clamped top and ``(1, 0)`` at a free one.  In the paper's units (the body
``I`` or ``M``, the time ``sqrt(I/C)``, ``s = sigma sqrt(I/C)``; torsionally the
stiffness over ``C = 1 / sum L_i / R_i``, as :class:`~drillsim.string.system.StringSystem`
scales, axially over ``M / (I/C)``, as :class:`~drillsim.string.axial.AxialString`) the
pipe's torque (force) at the bit per unit angle (displacement) of the bit is ``S(s) = T /
u`` over that unit: for one uniform piece with its top clamped ``S = (1 + t_v sigma)\,
gamma L \coth \gamma L`` (``1 + t_v sigma`` without inertia: the paper's spring ``C``
with the steel's damper), with its top free ``S = (R / L) (1 + t_v sigma)\, gamma L \tanh
gamma L`` over ``M / (I/C)`` (0 without inertia: the paper's free bit).  With the body the
bit's dynamic stiffness is

.. math::

    H(s) = s^2 + k\sqrt{I/C}\, s + S(s),

the bit's equation ``H(s) phi = F`` (``F`` the contact's torque, ``docs/string.md``, "The
bit on the string"; ``H_a(s) u`` the axial one's).  For a reduction
(:class:`~drillsim.string.reduction.Reduction`, a
:class:`~drillsim.string.system.StringSystem` or an
:class:`~drillsim.string.axial.AxialString`) ``H`` is the Schur complement of ``s^2 M +
s D + K`` onto the bit's coordinate, the modes condensed out; keeping every interior
mode is the chain itself.

**The characteristic function.** The axial equation (the paper's ``u'' = -psi n Delta``,
``H_a = s^2``, or the axial line's ``H_a(s) u = -psi n Delta``) and the bit's ``H(s) phi
= -n Delta`` with the depth of cut linearised through the angle condition (2.12)
(:mod:`drillsim.orbits.equilibrium`) have the solution ``e^{s tau}`` iff

.. math::

    \det Z(s) = 0, \qquad
    Z(s) = \begin{pmatrix} H_a(s) + \psi n E & -\psi n \kappa E \\
    n E & H(s) - n\kappa E \end{pmatrix}, \qquad
    \det Z = H_a H + n E\,(\psi H - \kappa H_a),

``E = 1 - e^{-s tau_no}``, ``kappa = v0 / omega0``:
:func:`drillsim.string.linear.characteristic_matrix` with the reduced blocks replaced by
``H`` and ``H_a``.  For the paper's string (``H = s^2 + 1``, ``H_a = s^2``) it is the
lumped ``chi(s)``.  ``det Z(0) = 0`` with the axial top free (the axial translation the
model does not see, as for ``chi``); it is left out of every count, and deflated from the
secant method of :func:`torsional_root`.

**The Nyquist count** (:func:`right_half_plane_roots`): ``det Z`` is analytic in the
closed right half-plane when the lines are damped (its poles are the zeros of ``u`` at
the bit, the pipe's modes with the bit held, and ``R^* = 0`` at ``sigma = -1 / t_v``: all
in the left half-plane), so by the argument principle the number of its roots with ``Re
s > 0`` is the winding number of ``det Z`` along the D-contour: the arc ``|s| = radius``
through ``Re s > 0``, the imaginary axis down, indented to the right of ``s = 0`` by a
half circle of radius ``indent``.  The argument is sampled until no step turns it by more
than :data:`MAX_TURN`.  On the arc ``det Z ~ s^4`` (``|S| = O(|s|^{3/2})`` with the
steel's damping, ``O(|s|)`` without), so the roots in the right half-plane are bounded
and a large enough radius holds them all (the default, :func:`default_radius`; the tests
check that three times it counts the same).
"""

from __future__ import annotations

import cmath
import math
import numbers

import numpy as np
from scipy.optimize import newton

from .. import _validation as V
from ..params import Params
from .axial import AxialString
from .continuum import continuum_modes
from .line import Line
from .reduction import Reduction
from .system import StringSystem

__all__ = ["pipe_stiffness", "bit_stiffness", "characteristic_matrix",
           "characteristic_function", "torsional_root", "right_half_plane_roots",
           "default_radius", "MAX_TURN"]

#: The largest turn of ``det Z``'s argument between two samples of the contour.
MAX_TURN = math.pi / 8
_START_SAMPLES = 256
_MAX_SAMPLES = 400_000
_INDENT = 1e-6
_SECANT_TOL = 1e-14
_SECANT_STEPS = 100

#: What a string argument may be: the continuum, or a reduction of it.
StringLike = Line | Reduction | StringSystem | AxialString
#: A point or points of the complex plane.
Points = complex | np.ndarray

_WHAT = {"torsional": "a torsional drillsim.string.Line with its top clamped (the "
                      "continuum), or a Reduction or StringSystem of one",
         "axial": "an axial drillsim.string.Line with its top free or clamped (the "
                  "continuum), or a Reduction or AxialString of one"}


def _line_of(x, name, motion=None):
    """``(x as a Line or a Reduction, its line)``, checked: a torsional line's top clamped,
    an axial line's free or clamped; of ``motion`` if given."""
    if isinstance(x, (StringSystem, AxialString)):
        x = x.reduction
    if isinstance(x, Reduction):
        line = x.chain.line
    elif isinstance(x, Line):
        line = x
    else:
        what = _WHAT[motion] if motion else f"{_WHAT['torsional']}; or {_WHAT['axial']}"
        raise ValueError(f"{name} must be {what}, got {type(x).__name__}")
    top = line.top
    ok = top.is_clamped or (line.motion == "axial" and top.is_free)
    if (motion and line.motion != motion) or not ok:
        state = "clamped" if top.is_clamped else "free" if top.is_free else "on a drive"
        raise ValueError(f"{name} must be {_WHAT[motion or line.motion]}; got the "
                         f"{line.motion} line, its top {state}")
    return x, line


def _strings(string, axial):
    """The torsional string and the axial line (None: the paper's axial equation), each a
    Line or a Reduction, checked; a StringSystem's own axial line unless ``axial`` is given."""
    if isinstance(string, StringSystem) and string.axial is not None:
        if axial is not None:
            raise ValueError("axial: the StringSystem has its own axial line; give one of "
                             "them, not both")
        axial = string.axial
    torsional, _ = _line_of(string, "string", "torsional")
    return torsional, None if axial is None else _line_of(axial, "axial", "axial")[0]


def _units(line):
    """``(I / time^2, time)``: the paper's unit of stiffness and its time [s]: torsionally
    ``C`` and ``sqrt(I/C)`` from the line (as :class:`StringSystem`), axially ``M`` over the
    line's ``time_scale`` squared (as :class:`AxialString`)."""
    if line.motion == "torsional":
        time = math.sqrt(line.body * line.flexibility)
    else:
        time = line.time_scale
    return line.body / time ** 2, time


def _check_params(params):
    V.instance("params", params, Params, "a drillsim.Params")
    if not params.drilling:
        raise ValueError(f"W0 = {params.W0:g} <= lam = {params.lam:g}: the bit does not drill, "
                         "there is no nominal drilling to linearise about")


def pipe_stiffness(line: Line, s: Points) -> np.ndarray:
    """``S(s)``: the force (torque) of the continuum's pipe at the bit per unit motion of
    the bit, in the paper's units, at ``s`` in the paper's time (module docstring; the body
    left out).

    Parameters
    ----------
    line : Line
        Torsional with its top clamped, or axial with its top free or clamped.
    s : complex or array_like of complex
    """
    V.instance("line", line, Line, "a drillsim.string.Line (the continuum)")
    _line_of(line, "line")
    unit, time = _units(line)
    sigma = np.asarray(s, dtype=complex) / time
    d, top = line.damping, line.top
    u = np.full_like(sigma, 0.0 if top.is_clamped else 1.0)
    T = np.full_like(sigma, 1.0 if top.is_clamped else 0.0)
    with np.errstate(invalid="ignore", divide="ignore"):
        for piece in line.pieces:
            rigidity = piece.rigidity * (1.0 + d.internal * sigma)
            if piece.inertia == 0.0:
                u = u + piece.length * T / rigidity
                continue
            g = np.sqrt(piece.inertia * sigma * (sigma + d.mud) / rigidity)
            th = np.tanh(g * piece.length)
            at_rest = g == 0.0
            across = np.where(at_rest, piece.length / rigidity, th / (rigidity * g))
            back = np.where(at_rest, 0.0, rigidity * g * th)
            u, T = u + across * T, back * u + T
            size = np.abs(u) + np.abs(T)
            u, T = u / size, T / size
        return T / (unit * u)


def _reduced_stiffness(reduction, s):
    """``H(s)`` of a reduction: the Schur complement onto the bit (module docstring)."""
    unit, time = _units(reduction.chain.line)
    sigma = np.asarray(s, dtype=complex)[..., None, None] / time
    A = sigma * sigma * reduction.mass + sigma * reduction.damping + reduction.stiffness
    H = A[..., 0, 0]
    if reduction.modes:
        H = H - (A[..., :1, 1:] @ np.linalg.solve(A[..., 1:, 1:], A[..., 1:, :1]))[..., 0, 0]
    return H / unit


def bit_stiffness(string: StringLike, s: Points) -> np.ndarray:
    """``H(s)``: the bit's dynamic stiffness on one line with its body, in the paper's
    units (module docstring): ``s^2 + k sqrt(I/C) s + S(s)`` on the continuum, the Schur
    complement of the reduced matrices on a reduction.

    Parameters
    ----------
    string : Line, Reduction, StringSystem or AxialString
        The torsional string, top clamped (a StringSystem: its torsional string), or the
        axial line, top free or clamped.
    s : complex or array_like of complex
    """
    string, line = _line_of(string, "string")
    s = np.asarray(s, dtype=complex)
    if isinstance(string, Reduction):
        return _reduced_stiffness(string, s)
    _, time = _units(line)
    return s * s + line.damping.mud * time * s + pipe_stiffness(line, s)


def _matrix(s, params, torsional, axial):
    n, psi, kappa = params.n, params.psi, params.v0 / params.omega0
    s = np.asarray(s, dtype=complex)
    E = -np.expm1(-s * params.tau_n0)
    Z = np.empty(s.shape + (2, 2), dtype=complex)
    Z[..., 0, 0] = (s * s if axial is None else bit_stiffness(axial, s)) + psi * n * E
    Z[..., 0, 1] = -psi * n * kappa * E
    Z[..., 1, 0] = n * E
    Z[..., 1, 1] = bit_stiffness(torsional, s) - n * kappa * E
    return Z


def characteristic_matrix(s: Points, params: Params, string: StringLike,
                          axial: StringLike | None = None) -> np.ndarray:
    """``Z(s)`` of the module docstring, shape ``s.shape + (2, 2)``.

    Parameters
    ----------
    s : complex or array_like of complex
    params : Params
    string : Line, Reduction or StringSystem
        The torsional string, top clamped.
    axial : Line, Reduction or AxialString, optional
        The axial line, top free or clamped (default: a StringSystem's own, or none: the
        paper's ``u'' = -psi n Delta``).
    """
    _check_params(params)
    return _matrix(s, params, *_strings(string, axial))


def characteristic_function(s: Points, params: Params, string: StringLike,
                            axial: StringLike | None = None) -> np.ndarray:
    """``det Z(s)``: zero at the roots of the bit on the string linearised with its delay
    (module docstring; arguments as :func:`characteristic_matrix`); for the paper's string
    the lumped ``chi(s)``."""
    return np.linalg.det(characteristic_matrix(s, params, string, axial))


def _first_frequency(string, line):
    """The string's first undamped frequency in the paper's time (the bit free of the rock)."""
    _, time = _units(line)
    if isinstance(string, Reduction):
        return float(string.frequencies()[0]) * time
    if line.distributed_inertia == 0.0:
        return 1.0                               # the paper's spring on the body
    return float(continuum_modes(line, 1).rad_per_s[0]) * time


def torsional_root(params: Params, string: StringLike, start: complex | None = None,
                   axial: StringLike | None = None) -> complex:
    """A root of ``det Z`` by the secant method on ``det Z / s`` (the translation's root
    ``s = 0`` deflated) from ``start`` (default: ``i`` times the torsional string's first
    undamped frequency, so the first torsional mode's root); ``string`` and ``axial`` as
    :func:`characteristic_matrix`.

    Raises
    ------
    RuntimeError
        If the secant method does not converge.
    """
    _check_params(params)
    torsional, axial = _strings(string, axial)
    if start is None:
        start = 1j * _first_frequency(torsional, _line_of(torsional, "string")[1])
    if not isinstance(start, numbers.Number) or start == 0 or not cmath.isfinite(start):
        raise ValueError(f"start must be a finite nonzero complex number, got {start!r}")
    start = complex(start)

    def f(s):                      # the translation's root s = 0 deflated
        return complex(np.linalg.det(_matrix(s, params, torsional, axial))) / s

    root, info = newton(f, start, x1=start * (1.0 + 1e-3), tol=_SECANT_TOL * abs(start),
                        maxiter=_SECANT_STEPS, full_output=True, disp=False)
    if not info.converged:
        raise RuntimeError(f"the secant method from s = {start} did not converge")
    return complex(root)


def default_radius(params: Params) -> float:
    """The D-contour's radius :func:`right_half_plane_roots` takes by default,
    ``8 (sqrt(2 n (psi + kappa)) + 2)``: several times the axial roots' scale
    ``sqrt(n psi)`` and the torsional ones' (order 1)."""
    _check_params(params)
    kappa = params.v0 / params.omega0
    return 8.0 * (math.sqrt(2.0 * params.n * (params.psi + kappa)) + 2.0)


def _contour(t, radius, indent):
    """The D-contour, counterclockwise from ``-i radius``, at parameters ``t`` in [0, 4]:
    the arc, the axis down to ``i indent``, the half circle through ``indent``, the axis
    down to ``-i radius``."""
    piece = np.minimum(np.floor(t), 3.0)
    u = t - piece
    ratio = indent / radius
    return np.select(
        [piece == 0, piece == 1, piece == 2],
        [radius * np.exp(1j * np.pi * (u - 0.5)),
         1j * radius * ratio ** u,
         indent * np.exp(1j * np.pi * (0.5 - u))],
        -1j * indent * ratio ** -u)


def _check_damped(x, name):
    """Refuse a line with modes of its own (the bit held) and no damping."""
    line = _line_of(x, name)[1]
    has_modes = x.modes > 0 if isinstance(x, Reduction) else line.distributed_inertia > 0.0
    if has_modes and line.damping.is_zero:
        raise ValueError(f"{name}: the count needs a damped {line.motion} line (StringDamping "
                         "with internal > 0 or mud > 0): undamped, the pipe's modes with the "
                         "bit held are poles of det Z on the imaginary axis")


def right_half_plane_roots(params: Params, string: StringLike, radius: float | None = None,
                           indent: float = _INDENT, axial: StringLike | None = None) -> int:
    """The number of roots of ``det Z`` with ``Re s > 0`` (``s = 0`` left out), by the
    argument principle along the D-contour (module docstring).

    Parameters
    ----------
    params : Params
    string : Line, Reduction or StringSystem
        The torsional string (as :func:`characteristic_matrix`), damped if it has pipe
        inertia (or modes): the undamped pipe's poles lie on the imaginary axis.
    radius : float, optional
        The D-contour's radius (default :func:`default_radius`), ``radius > 10 indent``.
    indent : float
        The radius of the half circle that leaves ``s = 0`` out, ``0 < indent <= 1e-2``.
    axial : Line, Reduction or AxialString, optional
        The axial line (as :func:`characteristic_matrix`), damped likewise.

    Raises
    ------
    RuntimeError
        If the argument cannot be resolved (a root on the contour).
    """
    _check_params(params)
    torsional, axial = _strings(string, axial)
    for name, line in (("string", torsional), ("axial", axial)):
        if line is not None:
            _check_damped(line, name)
    indent = V.real("indent", indent, gt=0.0, le=1e-2, valid="0 < indent <= 1e-2")
    if radius is None:
        radius = default_radius(params)
    radius = V.real("radius", radius, gt=10.0 * indent, valid=f"radius > 10 indent = "
                    f"{10.0 * indent:g}")

    def det(t):
        return np.linalg.det(_matrix(_contour(t, radius, indent), params, torsional, axial))

    t = np.linspace(0.0, 4.0, 4 * _START_SAMPLES + 1)
    f = det(t)
    while True:
        if not np.all(np.isfinite(f)) or np.any(f == 0.0):
            raise RuntimeError("det Z is zero or not finite on the D-contour: a root or a "
                               "pole lies on it (move radius or indent)")
        turn = np.angle(f[1:] / f[:-1])
        coarse = np.abs(turn) > MAX_TURN
        if not coarse.any():
            break
        if len(t) + coarse.sum() > _MAX_SAMPLES:
            raise RuntimeError("the argument of det Z along the D-contour did not resolve in "
                               f"{_MAX_SAMPLES} samples: a root lies on or very near it")
        middle = 0.5 * (t[:-1] + t[1:])[coarse]
        t = np.concatenate([t, middle])
        order = np.argsort(t, kind="stable")
        t, f = t[order], np.concatenate([f, det(middle)])[order]
    return round(turn.sum() / (2.0 * math.pi))
