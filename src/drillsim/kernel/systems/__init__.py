"""The systems the kernel integrates, and the one place where it chooses between them.

Each system is a small module that declares its physics: the vector field, the delayed
term and how the history is keyed, what is recorded, its event functions and what a
torsional stick does to it.  The integration loop, the stepper, the event location and
the buffers know none of it: they ask the functions below, which dispatch once on the
system's code ``p[P_MODEL]`` (:class:`~drillsim.events.Model`):

:mod:`.full`
    the full model (2.10)-(2.12);
:mod:`.rotation`
    its axial dynamics under an imposed bit speed (section 6.1);
:mod:`.delay`
    its axial dynamics under an imposed delay (section 6.1; the fast subsystem);
:mod:`.reduced`
    the reduced torsional model (5.7);

with what the three drilling systems share in :mod:`.drilling` and the contact law in
:mod:`drillsim.kernel.contact`.  A new system is a module here, its code in
:mod:`~drillsim.kernel.layout` and a branch in each function below
(``docs/architecture.md``).
"""

import numpy as np

from ... import history as hb
from ..._jit import njit, njit_inline
from ..layout import DELAY, FULL, P_MODEL, P_OMEGA0, P_V0, REDUCED, ROTATION, SLIP_DOWN
from . import delay, drilling, full, reduced, rotation

__all__ = ["delayed_term", "delayed_lookup", "delay_key", "switch_key", "history_key",
           "keeps_history", "turns", "rhs", "sample", "physical_events", "stick_entry",
           "stick_motion", "torsional_reaction", "stick_exit_mode", "axial_start_mode",
           "theta_of"]

theta_of = drilling.theta_of


@njit_inline
def keeps_history(p):
    """Whether the system has a delayed term (and so a history and past switches)."""
    return p[P_MODEL] != REDUCED


@njit_inline
def turns(p):
    """Whether the bit's speed is a state (so that the bit can stop: ``Theta' = 0``)."""
    model = p[P_MODEL]
    return model == FULL or model == REDUCED


@njit_inline
def history_key(p):
    """The column of the history its lookups are keyed by: the time or the angle."""
    return hb.T if p[P_MODEL] == DELAY else hb.THETA


@njit_inline
def delayed_term(H, hidx, p, tab, t, u, phi):
    """``(n Delta, s)``: the depth-of-cut excess and the delayed time.

    ``s`` is NaN when the delayed point is outside the stored history.  The reduced
    model has no delayed term (``(0, t)``; the history is not read).
    """
    model = p[P_MODEL]
    if model == REDUCED:
        return 0.0, t
    if model == DELAY:
        return delay.delayed_term(H, hidx, p, tab, t, u)
    return drilling.delayed_term_by_angle(H, hidx, p, t, u, phi)


@njit
def delayed_lookup(H, hidx, p, tab, t, u, phi):
    """:func:`delayed_term` as a compiled call (for the rare lookups outside a step)."""
    return delayed_term(H, hidx, p, tab, t, u, phi)


@njit_inline
def delay_key(p, tab, t, phi):
    """Key of the delayed point in the history: an angle, or a time for ``DELAY``."""
    if p[P_MODEL] == DELAY:
        return delay.delay_key(p, tab, t)
    return drilling.angle_key(p, t, phi)


@njit_inline
def switch_key(p, t, phi):
    """Key under which a switch at ``(t, phi)`` is remembered (see :func:`delay_key`)."""
    if p[P_MODEL] == DELAY:
        return delay.switch_key(t)
    return drilling.switch_angle(p, t, phi)


@njit_inline
def rhs(mode, p, tab, t, u, du, phi, dphi, nD):
    """Right-hand side in mode ``mode`` at ``(t; u, u', phi, phi')`` given ``n Delta``.

    Returns the derivatives of ``(u, u', phi, phi', Q2, Qg, Qd, Qp)`` as a tuple: the
    state, and the running integrals ``Q2 = int phi'^2``, ``Qg = int g``,
    ``Qd = int n Delta`` and ``Qp = int (torque on bit) Theta'``.
    """
    model = p[P_MODEL]
    if model == REDUCED:
        return reduced.rhs(mode, p, tab, t, u, du, phi, dphi, nD)
    # the drilling systems share the axial equation and the contact: computed once
    axial = drilling.axial(mode, p, du, nD)
    if model == FULL:
        return full.rhs(axial, p, phi, dphi, nD)
    if model == ROTATION:
        return rotation.rhs(axial, p, tab, t, nD)
    return delay.rhs(axial, p, nD)


@njit_inline
def sample(p, tab, t, y, mode, nD, s):
    """The recorded quantities at ``(t, y)`` in ``mode``, as a tuple indexed by ``R_*``."""
    if p[P_MODEL] == REDUCED:
        return reduced.sample(p, tab, t, y, mode)
    return drilling.sample(p, t, y, mode, nD, s)


@njit_inline
def physical_events(mode, p, y, nD, side):
    """The system's event values ``(axial, upper, rotation, bounce, cutoff)``, positive
    inside ``mode`` and ``inf`` where inactive (see :mod:`~drillsim.kernel.crossing`)."""
    inf = np.inf
    model = p[P_MODEL]
    if model == REDUCED:
        e_rotation, e_cutoff = reduced.events(mode, p, y[3], side)
        return inf, inf, e_rotation, inf, e_cutoff
    e_axial, e_upper, e_bounce = drilling.axial_events(mode, p, y[1], nD)
    e_rotation = full.rotation_event(mode, p, y[3]) if model == FULL else inf
    return e_axial, e_upper, e_rotation, e_bounce, inf


@njit_inline
def stick_entry(p, y):
    """The state at the entry of a torsional stick: ``Theta' = 0`` and, where the bit moves
    axially, ``X' = 0`` (2.17)-(2.18)."""
    du = y[1] if p[P_MODEL] == REDUCED else -p[P_V0]
    return (y[0], du, y[2], -p[P_OMEGA0], y[4], y[5], y[6], y[7])


@njit_inline
def stick_motion(p, tab, y, nD, dts):
    """The state ``dts`` into a torsional stick that was at ``y`` (exact: it is linear)."""
    if p[P_MODEL] == REDUCED:
        return reduced.stick_motion(p, tab, y, dts)
    return drilling.stick_motion(p, y, nD, dts)


@njit_inline
def torsional_reaction(p, tab, nD):
    """The reaction frozen through a torsional stick entered with ``n Delta = nD``."""
    if p[P_MODEL] == REDUCED:
        return reduced.torsional_reaction(p, tab)
    return drilling.torsional_reaction(p, nD)


@njit_inline
def stick_exit_mode(p, nD):
    """The mode in which the bit turns again after a torsional stick."""
    if p[P_MODEL] == REDUCED:
        return reduced.TURNING
    return drilling.stick_exit_mode(p, nD)


@njit_inline
def axial_start_mode(p, du, nD):
    """The mode of an initial state before the torsional stick test."""
    if p[P_MODEL] == REDUCED:
        return SLIP_DOWN
    return drilling.axial_start_mode(p, du, nD)
