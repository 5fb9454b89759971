"""The string's axial line above the bit: its reduced modes and what it does to the contact.

The paper moves the bit axially under a constant hook load (``M X'' = W0 - W``, (2.10)):
the string above the bit has no axial inertia or compliance.  Resolved, the axial line is
a Craig-Bampton reduction of its chain like the torsional one (``docs/string.md``, "The
axial string"): the bit's position ``u`` and the first ``m <= STRING_MODES``
fixed-interface modes of the pipe (the bit held), each scaled to a unit modal mass, in the
paper's units (masses over ``M``, time ``sqrt(I/C)``, positions over ``L_*``, so that the
contact's force is the paper's ``psi (lam g - n Delta)`` about nominal drilling):

    [[a, c^T], [c, 1]] (u, eta)'' + D (u, eta)' + diag(k_b, w_j^2) (u, eta) = e_bit F

with ``D = k M + t_v K``.  With the top free under the hook load (the default, the
paper's) the bit's static shape is the whole line moving rigidly: ``k_b = 0`` and ``a``
is the bit's mass with the pipe's; a clamped top (the line fed at ``v0``) has ``k_b > 0``.
With no mode and no pipe mass (``a = 1``, ``k_b = 0``, no damping) the bit's equation is
the paper's (2.10), evaluated to the same bits.

Everything the line changes at the bit is the force a **held** bit needs from the rock:
with ``u'' = 0`` the modes move with ``eta'' = r_e`` and the contact must give
``psi (lam g - n Delta) = c.r_e - r_s`` (:func:`forces`, ``r_s`` the line's own force on the
bit's coordinate), so the axial stick's friction and its bounds (2.15) read the depth of
cut's excess shifted by the string's load, ``n Delta + load / psi`` (:func:`held`), where
the paper's read ``n Delta``.  A torsional stick stops the bit axially as in (2.18):
setting ``X' = 0`` is an impulse at the bit, which changes the modes' rates by
``-c Delta u'`` (the only share an impulse at the bit can have: the modes' rows of the
mass matrix) and does the work ``(a - c.c) Delta u' (u'_before + u'_after) / 2``
(:func:`stop`).  The line's energy ``E = q'^T M q' / 2 + q^T K q / 2`` on
``q = (u, eta)`` obeys ``E(t) - E(0) = W + J - dissipation`` with the contact's work ``W``
(the holding force's in a stick), the impulses' ``J`` and ``int q'^T D q'``.

A string with its axial line (its own kernel class,
:data:`~drillsim.kernel.layout.AXIAL_CLASSES`) keeps the line's block in its state and
passes it here as a tuple ``b``: ``W``, the dissipation and ``J``, then the modes'
coordinates and their rates, ``m = (len(b) - 3) / 2`` each
(:data:`~drillsim.kernel.layout.NSTATE_AXIAL`).  A string without it passes an empty block
(``m = 0``): the same functions are then the paper's (2.10) on the bit's own mass, and
keep nothing.  ``u`` and ``u'`` are the bit's ``y[0]`` and ``y[1]``.
"""

from ..._jit import njit_inline, unrolled
from ..layout import (AXIAL_INTEGRALS, P_A_COUPLING, P_A_INTERNAL, P_A_MASS, P_A_MUD,
                      P_A_SCHUR, P_A_STIFFNESS, P_A_W2, P_PSI, P_V0)
from ..state import moved
from .modal import less

__all__ = ["coordinates", "rates_of", "coupled", "modal_forces", "own_force", "forces", "held",
           "integrals", "rates", "integrals_of", "staged", "stop", "kept_work", "finite"]

#: Where the block's modes start (after its three integrals: the contact's work, the
#: dissipation, the impulses' work)
MODES = AXIAL_INTEGRALS
#: The block's number of modes, from its type's length (numba's or Python's; 0 for the
#: empty block of a string without the line)
_modes = lambda b, *rest: max(0, (len(b) - MODES) // 2)     # noqa: E731
#: Its integrals' count: none in the empty block
_integrals = lambda b, *rest: min(len(b), MODES)     # noqa: E731
#: Where its rates start, as an expression of the block (its length is a constant)
_RATE = f"({MODES} + (len(b) - {MODES}) // 2)"


@unrolled(f"b[{MODES} + {{i}}]", length=_modes)
def coordinates(b):
    """The block's modes' coordinates ``eta``."""
    return tuple(b[MODES:MODES + _modes(b)])


@unrolled(f"b[{_RATE} + {{i}}]", length=_modes)
def rates_of(b):
    """The block's modes' rates ``eta'``."""
    return tuple(b[MODES + _modes(b):])


@unrolled(f"p[{P_A_COUPLING} + {{i}}] * values[{{i}}]", length=lambda p, values: len(values),
          summed=True)
def coupled(p, values):
    """``c.values``: the modes' couplings to the bit times ``values`` (0 without a mode)."""
    return sum((p[P_A_COUPLING + j] * v for j, v in enumerate(values)), 0.0)


@unrolled(f"-p[{P_A_W2} + {{i}}] * (b[{MODES} + {{i}}] + p[{P_A_INTERNAL}] * b[{_RATE} + {{i}}])"
          f" - p[{P_A_MUD}] * (p[{P_A_COUPLING} + {{i}}] * du + b[{_RATE} + {{i}}])",
          length=lambda p, b, du: _modes(b))
def modal_forces(p, b, du):
    """``r_j = -w_j^2 (eta_j + t_v eta_j') - k (c_j u' + eta_j')``: the rows ``r_e`` of
    every mode."""
    eta, rate = coordinates(b), rates_of(b)
    return tuple([-p[P_A_W2 + j] * (e + p[P_A_INTERNAL] * r)
                  - p[P_A_MUD] * (p[P_A_COUPLING + j] * du + r)
                  for j, (e, r) in enumerate(zip(eta, rate))])


@njit_inline
def own_force(p, b, u, du):
    """``r_s = -k_b (u + t_v u') - k (a u' + c.eta')``: the line's own force on the bit's
    coordinate (its stiffness and its damping)."""
    return (-(p[P_A_STIFFNESS] * (u + p[P_A_INTERNAL] * du))
            - p[P_A_MUD] * (p[P_A_MASS] * du + coupled(p, rates_of(b))))


@njit_inline
def forces(p, b, u, du):
    """``(r_e, c.r_e, r_s)``: the modes' rows, their coupled sum and the line's own force
    on the bit, what :func:`held` and :func:`rates` read (computed once per vector field)."""
    r_e = modal_forces(p, b, du)
    return r_e, coupled(p, r_e), own_force(p, b, u, du)


@njit_inline
def held(p, line, nD):
    """``n Delta + (c.r_e - r_s) / psi``: the depth of cut's excess an axially held bit's
    contact balances, for the line's :func:`forces` ``line`` (``c.r_e - r_s`` is the force
    the contact must give the bit to hold it, ``u'' = 0``; ``n Delta`` itself without an
    axial line, as in (2.15))."""
    return nD + (line[1] - line[2]) / p[P_PSI]


@unrolled(f"(2.0 * p[{P_A_COUPLING} + {{i}}] * du + rates[{{i}}]) * rates[{{i}}]",
          length=lambda p, rates, du: len(rates), summed=True)
def modal_inertial(p, rates, du):
    """``2 u' c.eta' + eta'.eta'``: the modes' share of ``q'^T M q'``."""
    return sum(((2.0 * p[P_A_COUPLING + j] * du + r) * r for j, r in enumerate(rates)), 0.0)


@unrolled(f"p[{P_A_W2} + {{i}}] * rates[{{i}}] * rates[{{i}}]",
          length=lambda p, rates: len(rates), summed=True)
def modal_elastic(p, rates):
    """``sum w_j^2 eta_j'^2``: the modes' share of ``q'^T K q'``."""
    return sum((p[P_A_W2 + j] * r * r for j, r in enumerate(rates)), 0.0)


@njit_inline
def dissipation(p, b, du):
    """``q'^T D q' = k q'^T M q' + t_v q'^T K q'``: the line's damping's power."""
    rates = rates_of(b)
    inertial = p[P_A_MASS] * du * du + modal_inertial(p, rates, du)
    elastic = p[P_A_STIFFNESS] * du * du + modal_elastic(p, rates)
    return p[P_A_MUD] * inertial + p[P_A_INTERNAL] * elastic


@unrolled("(work, power, impulses)[{i}]", length=_integrals)
def integrals(b, work, power, impulses):
    """``(work, power, impulses)``: the integrals' rates or values of a block that has them
    (none for the empty block)."""
    return (work, power, impulses)[:_integrals(b)]


@njit_inline
def rates(p, b, du, line, contact, stuck):
    """``(u'', b')``: the bit's axial acceleration and the block's derivatives.

    ``line`` is the line's :func:`forces`; ``contact`` the contact's force
    ``psi (lam g - n Delta)`` on a moving bit (:func:`.drilling.axial`); ``stuck`` holds
    the bit (axial or torsional stick: ``u'' = 0``, the contact gives the holding force
    ``c.r_e - r_s``).
    """
    forces, on_modes, own = line
    power = dissipation(p, b, du)
    if stuck:
        return 0.0, integrals(b, du * (on_modes - own), power, 0.0) + rates_of(b) + forces
    ddu = (contact + own - on_modes) * p[P_A_SCHUR]
    return ddu, (integrals(b, du * contact, power, 0.0) + rates_of(b)
                 + less(p, forces, P_A_COUPLING, ddu))


@njit_inline
def stop(p, b, du):
    """The block after the impulse that sets ``X' = 0`` (``u'`` from ``du`` to ``-v0``):
    the modes' rates less ``c Delta u'``, the impulse's work added (module docstring)."""
    jump = -p[P_V0] - du
    return (kept_work(b, jump * (du + 0.5 * jump) / p[P_A_SCHUR]) + coordinates(b)
            + less(p, rates_of(b), P_A_COUPLING, jump))


@unrolled("b[{i}]", length=_integrals)
def integrals_of(b):
    """The block's three integrals (none for the empty block)."""
    return tuple(b[:_integrals(b)])


@njit_inline
def staged(b, c, kb):
    """The block of an inner RK4 stage, ``b + c kb`` on the modes, its integrals kept (they
    are outputs, :func:`drillsim.kernel.systems.stage`)."""
    return integrals_of(b) + moved(coordinates(b) + rates_of(b), c,
                                   coordinates(kb) + rates_of(kb))


@unrolled("(b[0], b[1], b[2] + work)[{i}]", length=_integrals)
def kept_work(b, work):
    """The block's integrals with ``work`` added to the impulses' (none for the empty
    block)."""
    return (b[0], b[1], b[2] + work) if len(b) else ()


@unrolled(f"(0.0 if abs(b[{MODES} + {{i}}]) < 1e300 else 1.0)",
          length=lambda b: 2 * _modes(b), summed=True)
def not_finite(b):
    """How many of the line's modes' coordinates and rates are not finite (above
    ``1e300``, or NaN)."""
    return sum((0.0 if abs(v) < 1e300 else 1.0 for v in b[MODES:]), 0.0)


@njit_inline
def finite(b):
    """Whether the line's modes' coordinates and rates are finite (below ``1e300``)."""
    return not_finite(b) == 0.0
