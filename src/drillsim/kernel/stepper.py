"""One classical Runge-Kutta step of the model, with the delayed term looked up per stage."""

from .._jit import njit, njit_inline
from .systems import delayed_term, rhs

__all__ = ["rk4", "moved", "stage", "stepped"]


@njit_inline
def moved(y, c, k):
    """``y + c k`` for the state and a derivative tuple (:data:`~drillsim.kernel.layout.NSTATE`)."""
    return (y[0] + c * k[0], y[1] + c * k[1], y[2] + c * k[2], y[3] + c * k[3],
            y[4] + c * k[4], y[5] + c * k[5], y[6] + c * k[6], y[7] + c * k[7],
            y[8] + c * k[8], y[9] + c * k[9], y[10] + c * k[10], y[11] + c * k[11])


@njit_inline
def stage(y, c, k):
    """The state of an inner stage, ``y + c k`` where a vector field may read it: the
    integrals (``Q*`` and the system's last state, the motor's work) are outputs no
    vector field reads, and keep their value at the step start."""
    return (y[0] + c * k[0], y[1] + c * k[1], y[2] + c * k[2], y[3] + c * k[3],
            y[4], y[5], y[6], y[7], y[8] + c * k[8], y[9] + c * k[9], y[10] + c * k[10], y[11])


@njit_inline
def stepped(y, h, acc):
    """``y + h acc / 6``: the end of an RK4 step from the weighted sum ``acc`` of its stages."""
    return (y[0] + h * acc[0] / 6.0, y[1] + h * acc[1] / 6.0, y[2] + h * acc[2] / 6.0,
            y[3] + h * acc[3] / 6.0, y[4] + h * acc[4] / 6.0, y[5] + h * acc[5] / 6.0,
            y[6] + h * acc[6] / 6.0, y[7] + h * acc[7] / 6.0, y[8] + h * acc[8] / 6.0,
            y[9] + h * acc[9] / 6.0, y[10] + h * acc[10] / 6.0, y[11] + h * acc[11] / 6.0)


@njit
def rk4(H, hidx, p, tab, mode, t, y, nD0, h):
    """One classical RK4 step of length ``h`` from ``(t, y)`` in mode ``mode``.

    Parameters
    ----------
    H, hidx : ndarray
        The history (:mod:`drillsim.history`), read for the delayed term.
    p : tuple of float
        The parameters (:func:`~drillsim.kernel.layout.parameter_vector`).
    tab : ndarray, shape (m, 2)
        The table of an imposed function or friction law.
    mode : int
        The Filippov mode, held over the step.
    t : float
        Start of the step.
    y : tuple of float
        The state ``(u, u', phi, phi', Q2, Qg, Qd, Qp, x0, x1, x2, x3)`` at ``t``
        (:data:`~drillsim.kernel.layout.NSTATE`).
    nD0 : float
        ``n Delta`` at ``(t, y)`` (known from the previous step).
    h : float
        Step length.

    Returns
    -------
    ok : bool
        False when a delayed point left the stored history.
    nD : float
        ``n Delta`` at the end of the step (the next step's first stage reuses it).
    s : float
        The delayed time of the end of the step (the record reuses it).
    y1 : tuple of float
        The state at ``t + h``.

    Notes
    -----
    The stages are ``(0, 1/2, 1/2, 1)`` with weights ``(1, 2, 2, 1)/6``; the three
    later stages and the end of the step look the delayed state up in the history
    (the delayed term depends on the bit's ``u`` and ``phi`` only).
    """
    half = 0.5 * h
    nD = nD0
    s = 0.0
    ys = y
    acc = y
    # stages 0..3, then the lookup at the end of the step (one lookup site, compiled once)
    for i in range(5):
        ts = t if i == 0 else (t + half if i < 3 else t + h)
        if i > 0:
            nD, s = delayed_term(H, hidx, p, tab, ts, ys[0], ys[2])
            if s != s:
                return False, 0.0, 0.0, y
        if i == 4:
            break
        k = rhs(mode, p, tab, ts, ys, nD)
        if i == 0:
            acc = k
        else:
            acc = moved(acc, 1.0 if i == 3 else 2.0, k)
        if i < 3:
            ys = stage(y, h if i == 2 else half, k)
        else:
            ys = stepped(y, h, acc)
    return True, nD, s, ys
