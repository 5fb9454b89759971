"""The bit-rock contact law: the one home of the wearflat friction and the forces on the bit.

Everything the kernel knows of the interface between the bit and the rock is here, in
the deviation variables of the kernel (``n Delta``, the excess of the depth of cut
over its nominal value ``W0 - lam``; ``docs/model.md``):

:func:`friction_g`
    ``g = 1 - c``, the lost share of the wearflat contact force in each mode (2.13),
    (2.16): 0 in downward slip, 1 in upward slip, ``n Delta / lam`` clipped to
    ``[0, 1]`` in axial stick;
:func:`bit_forces`
    the depth of cut ``delta``, the weight on bit ``delta + lam (1 - g)`` and the torque
    on bit ``delta + beta lam (1 - g)`` (2.4)-(2.9) made dimensionless;
:func:`stick_margins`
    the two bounds (2.15) of an axial stick, ``0 <= n Delta <= lam``, as event values;
:func:`axial_mode_at_rest`
    the mode of a bit with ``X' = 0``: stick inside the bounds, slip outside;
:func:`stick_reaction`
    the reaction torque that holds a torsionally stuck bit, frozen at the stick's entry
    (2.17)-(2.18), in the torsional equation's terms;
:func:`averaged_forces`, :func:`averaged_reaction`
    the same contact averaged over a cycle, for the reduced model (5.7).

Every kernel piece (vector field, record, events, switches, stick phases) asks these
functions instead of writing a formula; :mod:`drillsim.contact` is their numpy
counterpart for the analyses, tested to agree with them.  A new friction law is a
change of this module and of its counterpart (``docs/architecture.md``).
"""

from .._jit import njit_inline
from .layout import AXIAL_STICK, P_BETA, P_D0, P_LAM, P_W0, SLIP_DOWN, SLIP_UP

__all__ = ["friction_g", "bit_forces", "stick_margins", "axial_mode_at_rest",
           "stick_reaction", "averaged_forces", "averaged_reaction"]


@njit_inline
def friction_g(mode, nD, lam):
    """``g = 1 - c``: the lost share of the wearflat contact force (2.13), (2.16)."""
    if mode == SLIP_DOWN:
        return 0.0
    if mode == SLIP_UP:
        return 1.0
    if lam > 0.0:
        g = nD / lam
        if g < 0.0:
            return 0.0
        if g > 1.0:
            return 1.0
        return g
    return 0.0


@njit_inline
def bit_forces(mode, p, nD, held):
    """``(g, delta, wob, torque)`` of the contact in ``mode`` with depth-of-cut excess ``nD``.

    ``delta = W0 - lam + n Delta`` is the depth of cut (2.19), ``wob = delta + lam c`` the
    weight on bit and ``torque = delta + beta lam c`` the torque on bit, with
    ``c = 1 - g`` the wearflat's share in contact; in a stick ``g`` balances the held
    bit's ``held`` (``n Delta`` under the paper's constant hook load; shifted by the
    string's axial load, :func:`drillsim.kernel.systems.held_excess`).
    """
    lam = p[P_LAM]
    g = friction_g(mode, held, lam)
    delta = p[P_D0] + nD
    return g, delta, delta + lam * (1.0 - g), delta + p[P_BETA] * lam * (1.0 - g)


@njit_inline
def stick_margins(nD, lam):
    """The two bounds (2.15) of an axial stick as event values, positive inside.

    ``(n Delta, lam - n Delta)``: the lower bound (``W0 - delta <= lam``: below it the bit
    slips down) and the upper one (``W0 - delta >= 0``: beyond it the bit lifts).
    """
    return nD, lam - nD


@njit_inline
def axial_mode_at_rest(nD, lam):
    """Mode of a bit with ``X' = 0``: stick if ``0 <= W0 - delta <= lam`` (2.15), else slip."""
    lower, upper = stick_margins(nD, lam)
    if lower < 0.0:
        return SLIP_DOWN       # W0 - delta > lam: the bit moves down, contact kept
    if upper < 0.0:
        return SLIP_UP         # W0 - delta < 0: the bit lifts, contact lost
    return AXIAL_STICK


@njit_inline
def stick_reaction(p, nD):
    """The frozen reaction of a torsional stick entered with ``n Delta = nD`` (2.17)-(2.18).

    In the torsional equation ``phi'' = -phi + r`` the contact contributes
    ``r = -n Delta + beta lam g``; with Theta and X frozen it keeps its value at the
    entry, and the bit turns again once ``phi`` has fallen below it.
    """
    lam = p[P_LAM]
    return -nD + p[P_BETA] * lam * friction_g(AXIAL_STICK, nD, lam)


@njit_inline
def averaged_forces(p, gbar):
    """``(delta, wob, torque)`` of the reduced model (5.7): the contact averaged over a cycle.

    The averaged friction ``<g>`` comes from the law of section 5 (5.6); with
    ``<u''> = 0`` the averaged depth of cut is ``W0 - lam (1 - <g>)`` (5.2), the weight on
    bit is ``W0`` and the torque on bit ``W0 - (1 - beta) lam (1 - <g>)``.
    """
    lam = p[P_LAM]
    return (p[P_W0] - lam * (1.0 - gbar), p[P_W0],
            p[P_W0] - (1.0 - p[P_BETA]) * lam * (1.0 - gbar))


@njit_inline
def averaged_reaction(p, gbar):
    """The reduced model's contact term ``-(1 - beta) lam <g>`` in (5.7); at ``<g>(0)`` the
    reaction frozen through a torsional stick."""
    return -(1.0 - p[P_BETA]) * p[P_LAM] * gbar
