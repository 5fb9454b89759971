"""A stability boundary of the bit on the string against the linear analysis (docs/string.md).

The nominal drilling of the bit on a damped string is stable while the steel's damping of
the string's first torsional mode outweighs the slow negative damping that the angle
condition (2.12) gives it (``drillsim.orbits.equilibrium``: a growth rate that grows with
``W0 - lam``).  In the one parameter ``W0`` the boundary is where the first torsional
root of the linearisation crosses the imaginary axis:

- **linear**: the root of ``det Z(s)`` (:mod:`drillsim.string.linear`, the delay kept),
  its real part brought to zero in ``W0`` by Brent's method;
- **simulated**: the full nonlinear runs from a small kick (``1e-6 omega0``) on the same
  string, the growth rate of the bit speed's peaks after the axial and the higher modes'
  transients (:func:`~drillsim.string.linear.peak_growth_rate`), brought to zero in ``W0``
  by the secant method.

The case (``BASE``): ``n = 6``, ``psi = 20`` (so that the boundary lies at a moderate
``W0``), ``beta = 0.276``, ``lam = 2.3``, a uniform pipe of inertia 1.5 on 8 elements
with two modes kept and the steel's damping at a ratio of 0.001 on the first mode; the
three points are ``omega0`` = 8, 10, 12, above the axial-stability speed ``omega_s =
5.16`` (below it the axial roots are unstable first).  Run::

    python examples/string_stability_boundary.py          # about 10 s
"""

import math

import numpy as np
import scipy.optimize

import drillsim
from drillsim import string
from drillsim.string.linear import peak_growth_rate, torsional_root

BASE = drillsim.Params(n=6, psi=20.0, beta=0.276, lam=2.3, W0=10.0, omega0=8.0)
SPEEDS = (8.0, 10.0, 12.0)
BRACKET = (6.0, 16.0)
RATIO = 1e-3
T_END, AFTER = 4000.0, 1000.0


def system():
    """The damped pipe of inertia 1.5, 8 elements, two modes."""
    first = string.continuum_modes(string.uniform_line(1.5), 1).rad_per_s[0]
    line = string.uniform_line(1.5, damping=string.StringDamping.from_ratios(first,
                                                                             internal=RATIO))
    return string.StringSystem.of(string.craig_bampton(string.chain(line, 8), 2))


def linear_boundary(params, s):
    """``W0`` where the first torsional root's real part is zero."""
    return scipy.optimize.brentq(lambda w: torsional_root(params.replace(W0=w), s).real,
                                 *BRACKET, xtol=1e-12)


def simulated_growth(params, s):
    """The growth rate of the bit speed's peaks of a run from a small kick."""
    dt = min(drillsim.sweeps.map_dt(params), params.tau_n0 / 20.0)
    run = drillsim.simulate(params, T_END, dt=dt, dphi0=1e-6 * params.omega0, string=s,
                            record_every=5)
    if run.status != "finished":
        raise RuntimeError(f"the run at W0 = {params.W0:g} ended {run.status}")
    return peak_growth_rate(run.t, run.dphi, AFTER)


def simulated_boundary(params, s, tol=1e-6, steps=12):
    """``W0`` where the simulated growth rate is zero, by the secant method from the
    bracket's ends; returns it and the number of runs."""
    a, b = BRACKET
    fa, fb = (simulated_growth(params.replace(W0=w), s) for w in (a, b))
    runs = 2
    for _ in range(steps):
        c = b - fb * (b - a) / (fb - fa)
        a, fa = b, fb
        b, fb = c, simulated_growth(params.replace(W0=c), s)
        runs += 1
        if abs(b - a) <= tol * abs(b):
            return b, runs
    raise RuntimeError("the secant method on the simulated growth rate did not converge")


def boundaries():
    """``[(omega0, linear W0, simulated W0, runs)]`` at the three speeds."""
    s = system()
    out = []
    for omega0 in SPEEDS:
        params = BASE.replace(omega0=omega0)
        linear = linear_boundary(params, s)
        simulated, runs = simulated_boundary(params, s)
        out.append((omega0, linear, simulated, runs))
    return out


def main():
    print(f"omega_s = {BASE.omega_s:.4f}; the string's first frequency "
          f"{system().frequencies()[0]:.5f}; the steel's ratio {RATIO:g}")
    print("| omega0 | W0 at the boundary, linear | simulated | difference | runs |")
    print("| --- | --- | --- | --- | --- |")
    for omega0, linear, simulated, runs in boundaries():
        print(f"| {omega0:g} | {linear:.6f} | {simulated:.6f} | "
              f"{100 * (simulated / linear - 1):+.1e} % | {runs} |")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
