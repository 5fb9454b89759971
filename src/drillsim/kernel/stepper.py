"""One classical Runge-Kutta step of the model, with the delayed term looked up per stage."""

from .._jit import njit
from .systems import delayed_term, rhs

__all__ = ["rk4"]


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
        The state ``(u, u', phi, phi', Q2, Qg, Qd, Qp)`` at ``t``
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
    later stages and the end of the step look the delayed state up in the history.
    """
    half = 0.5 * h
    u, du, phi, dphi = y[0], y[1], y[2], y[3]
    su, sdu, sphi, sdphi = u, du, phi, dphi
    nD = nD0
    s = 0.0
    y1 = y
    acc0 = acc1 = acc2 = acc3 = acc4 = acc5 = acc6 = acc7 = 0.0
    # stages 0..3, then the lookup at the end of the step (one lookup site, compiled once)
    for stage in range(5):
        ts = t if stage == 0 else (t + half if stage < 3 else t + h)
        if stage > 0:
            nD, s = delayed_term(H, hidx, p, tab, ts, su, sphi)
            if s != s:
                return False, 0.0, 0.0, y
        if stage == 4:
            break
        k0, k1, k2, k3, k4, k5, k6, k7 = rhs(mode, p, tab, ts, su, sdu, sphi, sdphi, nD)
        if stage == 0:
            acc0, acc1, acc2, acc3, acc4, acc5, acc6, acc7 = k0, k1, k2, k3, k4, k5, k6, k7
        else:
            w = 1.0 if stage == 3 else 2.0
            acc0 += w * k0
            acc1 += w * k1
            acc2 += w * k2
            acc3 += w * k3
            acc4 += w * k4
            acc5 += w * k5
            acc6 += w * k6
            acc7 += w * k7
        if stage < 3:
            c = h if stage == 2 else half
            su, sdu, sphi, sdphi = u + c * k0, du + c * k1, phi + c * k2, dphi + c * k3
        else:
            y1 = (u + h * acc0 / 6.0, du + h * acc1 / 6.0, phi + h * acc2 / 6.0,
                  dphi + h * acc3 / 6.0, y[4] + h * acc4 / 6.0, y[5] + h * acc5 / 6.0,
                  y[6] + h * acc6 / 6.0, y[7] + h * acc7 / 6.0)
            su, sphi = y1[0], y1[2]
    return True, nD, s, y1
