"""Peer: ``ddeint`` (a DDE layer over ``scipy.integrate.ode``) with the smooth law.

ddeint's interface is ``ddeint(func, g, tt)``: ``func(Y, t)`` returns the derivative,
where ``Y`` is a callable holding the solution at the output times ``tt`` (linear
interpolation, rebuilt at every output time) and ``g`` the past.  A ddeint user writes
the model as its documentation's example does:

* the same regularised model as the JiTCDDE peer (smooth contact and rotation laws of
  ``common``, the delay ``tau`` as a state variable with the differentiated, Baumgarte-
  stabilised constraint, ``Q = int phi'^2`` as a state variable);
* the current state read as ``Y(t)`` and the delayed one as ``Y(t - tau)``.

What ddeint does with it, and what this peer therefore measures: between two output
times ``Y(t)`` beyond the last stored time returns the last stored value, so inside
each interval of ``tt`` the right-hand side is frozen at its start: whatever the
tolerances of the underlying ``ode`` solver, the scheme is the explicit Euler method
with step ``tt[1] - tt[0]`` (first order, and unstable for steps beyond the stiffness
limit of the smooth law), and the history is linear in time.  Every output time
rebuilds the interpolator from all the past (``np.hstack``), so a run of ``N`` output
times costs ``O(N^2)``.  The precision knob is the output step.  The bouncing time is
read from the output by linear interpolation of ``delta`` between output times.
"""

from __future__ import annotations

import math
import time
import warnings

import numpy as np

from .common import K_AXIAL, K_ROTATION, PeerRun

NAME = "ddeint (smooth law)"

KC = 20.0
FLOOR = 1e-3


def simulate(params, t_end, step, dphi0, k_a=K_AXIAL, k_r=K_ROTATION, bounce=False,
             trace=False):
    """Integrate the regularised model with ddeint on the output grid ``0, step, ...``."""
    from ddeint import ddeint

    p = params
    n, psi, beta, lam, W0, omega0, v0 = p.n, p.psi, p.beta, p.lam, p.W0, p.omega0, p.v0
    T0 = W0 - lam + beta * lam
    dtheta = 2.0 * math.pi / n
    tau0 = p.tau_n0
    e = FLOOR * omega0

    nominal = np.array([0.0, 0.0, 0.0, 0.0, tau0, 0.0])
    start = np.array([0.0, 0.0, 0.0, dphi0, tau0, 0.0])

    def past(t):
        return start if t >= 0.0 else nominal

    def model(Y, t):
        u, du, phi, dphi, tau, _ = Y(t)
        u_d, _, phi_d, dphi_d, _, _ = Y(t - tau)
        delta = n * (v0 * tau + u - u_d)
        c = 0.5 * (1.0 + math.tanh(k_a * (v0 + du) / v0))
        turning = math.tanh(k_r * (omega0 + dphi) / omega0)
        r = omega0 * tau + phi - phi_d - dtheta
        w_d = omega0 + dphi_d
        D = 0.5 * (w_d + math.sqrt(w_d * w_d + e * e))
        return np.array([du, psi * (W0 - delta - lam * c), dphi,
                         T0 - phi - (delta + beta * lam * c) * turning,
                         1.0 - (omega0 + dphi + KC * r) / D, dphi * dphi])

    m = int(round(t_end / step))
    tt = np.linspace(0.0, m * step, m + 1)
    status = "finished"
    wall0 = time.perf_counter()
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        with np.errstate(all="ignore"):
            yy = ddeint(model, past, tt)
    seconds = time.perf_counter() - wall0
    bad = ~np.all(np.isfinite(yy), axis=1)
    if bad.any() or np.abs(yy[:, 3]).max() > 1e6:
        status = "failed"
        return PeerRun(NAME, f"step = {step:.3g}", step, None, None, seconds, status=status,
                       message="the explicit scheme went unstable (step beyond the "
                               "stiffness limit of the smooth law)")

    # delta at the output times, from the output itself (linear in time, as ddeint)
    tau = yy[:, 4]
    u_d = np.interp(tt - tau, tt, yy[:, 0], left=0.0)
    delta = n * (v0 * tau + yy[:, 0] - u_d)
    t_bounce = None
    std = yy[-1, 5] / tt[-1]
    if bounce:
        neg = np.nonzero(delta <= 0.0)[0]
        if len(neg) and neg[0] > 0:
            i = neg[0]
            w = delta[i - 1] / (delta[i - 1] - delta[i])
            t_bounce = tt[i - 1] + w * step
            q = yy[i - 1, 5] + w * (yy[i, 5] - yy[i - 1, 5])
            std = q / t_bounce
            status = "bounced"
    tr = None
    if trace:
        g = 0.5 * (1.0 - np.tanh(k_a * (v0 + yy[:, 1]) / v0))
        tr = {"t": tt, "du": yy[:, 1], "dphi": yy[:, 3], "g": g, "delta": delta}
    return PeerRun(NAME, f"step = {step:.3g}", step, std, t_bounce, seconds, status=status,
                   work={"output_times": m + 1}, trace=tr)
