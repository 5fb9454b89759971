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
``psi (lam g - n Delta) = c.r_e - r_s`` (:func:`load`, ``r_s`` the line's own force on the
bit's coordinate), so the axial stick's friction and its bounds (2.15) read the depth of
cut's excess shifted by the string's load, ``n Delta + load / psi`` (:func:`held`), where
the paper's read ``n Delta``.  A torsional stick stops the bit axially as in (2.18):
setting ``X' = 0`` is an impulse at the bit, which changes the modes' rates by
``-c Delta u'`` (the only share an impulse at the bit can have: the modes' rows of the
mass matrix) and does the work ``(a - c.c) Delta u' (u'_before + u'_after) / 2``
(:func:`stop`).  The line's energy ``E = q'^T M q' / 2 + q^T K q / 2`` on
``q = (u, eta)`` obeys ``E(t) - E(0) = W + J - dissipation`` with the contact's work ``W``
(the holding force's in a stick), the impulses' ``J`` and ``int q'^T D q'``.

A system with an axial line keeps its block of :data:`~drillsim.kernel.layout.NSTATE_AXIAL`
states (the modes' coordinates, their rates, ``W``, the dissipation, ``J``) and passes it
here as a tuple ``b``; ``u`` and ``u'`` are the bit's ``y[0]`` and ``y[1]``.
"""

from ..._jit import njit_inline, unrolled
from ..layout import (AXIAL_MODES, P_A_COUPLING, P_A_INTERNAL, P_A_MASS, P_A_MUD, P_A_SCHUR,
                      P_A_STIFFNESS, P_A_W2, P_PSI, P_V0)
from ..state import window
from .modal import coupled, less

__all__ = ["coordinates", "rates_of", "modal_forces", "own_force", "load", "held", "rates",
           "stop", "finite"]

#: The block's modes' coordinates and their rates (``AXIAL_MODES`` each)
coordinates = window(0, AXIAL_MODES)
rates_of = window(AXIAL_MODES, AXIAL_MODES)
#: Where the block's integrals are: the contact's work, the dissipation, the impulses' work
WORK, DISSIPATION, IMPULSES = 2 * AXIAL_MODES, 2 * AXIAL_MODES + 1, 2 * AXIAL_MODES + 2


@unrolled(f"-p[{P_A_W2} + {{i}}] * (b[{{i}}] + p[{P_A_INTERNAL}] * b[{AXIAL_MODES} + {{i}}])"
          f" - p[{P_A_MUD}] * (p[{P_A_COUPLING} + {{i}}] * du + b[{AXIAL_MODES} + {{i}}])",
          length=lambda p, b, du: AXIAL_MODES)
def modal_forces(p, b, du):
    """``r_j = -w_j^2 (eta_j + t_v eta_j') - k (c_j u' + eta_j')``: the rows ``r_e`` of
    every mode."""
    m = AXIAL_MODES
    return tuple([-p[P_A_W2 + j] * (b[j] + p[P_A_INTERNAL] * b[m + j])
                  - p[P_A_MUD] * (p[P_A_COUPLING + j] * du + b[m + j]) for j in range(m)])


@njit_inline
def own_force(p, b, u, du):
    """``r_s = -k_b (u + t_v u') - k (a u' + c.eta')``: the line's own force on the bit's
    coordinate (its stiffness and its damping)."""
    return (-(p[P_A_STIFFNESS] * (u + p[P_A_INTERNAL] * du))
            - p[P_A_MUD] * (p[P_A_MASS] * du + coupled(p, rates_of(b), P_A_COUPLING)))


@njit_inline
def load(p, b, u, du):
    """``c.r_e - r_s``: the force the contact must give the bit to hold it (``u'' = 0``)."""
    return coupled(p, modal_forces(p, b, du), P_A_COUPLING) - own_force(p, b, u, du)


@njit_inline
def held(p, b, u, du, nD):
    """``n Delta + load / psi``: the depth of cut's excess an axially held bit's contact
    balances (``n Delta`` itself without an axial line, as in (2.15))."""
    return nD + load(p, b, u, du) / p[P_PSI]


@njit_inline
def dissipation(p, b, du):
    """``q'^T D q' = k q'^T M q' + t_v q'^T K q'``: the line's damping's power."""
    inertial = p[P_A_MASS] * du * du
    elastic = p[P_A_STIFFNESS] * du * du
    for j in range(AXIAL_MODES):
        rate = b[AXIAL_MODES + j]
        inertial += 2.0 * p[P_A_COUPLING + j] * du * rate + rate * rate
        elastic += p[P_A_W2 + j] * rate * rate
    return p[P_A_MUD] * inertial + p[P_A_INTERNAL] * elastic


@njit_inline
def rates(p, b, u, du, contact, stuck):
    """``(u'', b')``: the bit's axial acceleration and the block's derivatives.

    ``contact`` is the contact's force ``psi (lam g - n Delta)`` on a moving bit
    (:func:`.drilling.axial`); ``stuck`` holds the bit (axial or torsional stick:
    ``u'' = 0``, the contact gives the holding force :func:`load`).
    """
    forces = modal_forces(p, b, du)
    on_modes = coupled(p, forces, P_A_COUPLING)
    own = own_force(p, b, u, du)
    power = dissipation(p, b, du)
    if stuck:
        return 0.0, rates_of(b) + forces + (du * (on_modes - own), power, 0.0)
    ddu = (contact + own - on_modes) * p[P_A_SCHUR]
    return ddu, rates_of(b) + less(p, forces, P_A_COUPLING, ddu) + (du * contact, power, 0.0)


@njit_inline
def stop(p, b, du):
    """The block after the impulse that sets ``X' = 0`` (``u'`` from ``du`` to ``-v0``):
    the modes' rates less ``c Delta u'``, the impulse's work added (module docstring)."""
    jump = -p[P_V0] - du
    work = jump * (du + 0.5 * jump) / p[P_A_SCHUR]
    return (coordinates(b) + less(p, rates_of(b), P_A_COUPLING, jump)
            + (b[WORK], b[DISSIPATION], b[IMPULSES] + work))


@njit_inline
def finite(b):
    """Whether the line's modes' coordinates and rates are finite (below ``1e300``)."""
    for i in range(2 * AXIAL_MODES):
        if not abs(b[i]) < 1e300:
            return False
    return True
