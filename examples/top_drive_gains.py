"""The top drive's gains against the torsional mode's growth (docs/control.md).

Two linear analyses and the simulations that check them, on Figure 11's base:

1. the linear string with a free bit under a PI of inertia ratio ``j``: the damping
   ratio of its least damped torsional pair against ``kp`` (``ki = j``), with its
   maximum ``1 / (2 sqrt(j))`` at the soft-torque tuning ``kp = 2 sqrt(j)``;
2. the full model's controlled equilibrium at ``omega0 = 10`` (above ``omega_s``, so the
   axial roots are stable): the rightmost root's real part (the growth rate, negative
   when the controller damps the mode) against ``kp``, and at a few gains the decay
   measured in a long run from a small kick.

It prints both tables and draws ``docs/img/top-drive-growth.png``.

Run::

    python examples/top_drive_gains.py                # the tables and the picture
    python examples/top_drive_gains.py --no-runs      # without the long runs (seconds)
"""

import argparse

import numpy as np

import drillsim
from drillsim import TopDrive
from drillsim.control import controlled_roots, linear_string_damping, soft_torque_damping

BASE = drillsim.Params.preset("fig11").replace(omega0=10.0)
INERTIA = 5.0


def measured_decay(top, rate):
    """The slope of log |phi'| at its peaks over the last 60 % of a run of 10 / |rate|."""
    t_end = min(10.0 / abs(rate), 600.0)
    r = drillsim.simulate(BASE, t_end, dt=drillsim.default_dt(BASE),
                          state0=(0.0, 0.0, 0.0, 1e-4), top_drive=top)
    x = r.dphi
    peaks = np.flatnonzero((x[1:-1] > x[:-2]) & (x[1:-1] >= x[2:])) + 1
    peaks = peaks[r.t[peaks] > 0.4 * t_end]
    return np.polyfit(r.t[peaks], np.log(x[peaks]), 1)[0]


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--no-runs", action="store_true", help="skip the long runs")
    parser.add_argument("--out", default="docs/img", help="directory of the picture")
    args = parser.parse_args(argv)

    gains = 2.0 * np.sqrt(INERTIA) * np.logspace(-1.5, 1.5, 31)
    damping = np.array([linear_string_damping(TopDrive.pi(INERTIA, kp, INERTIA))[0]
                        for kp in gains])
    print(f"linear string, j = {INERTIA:g}, ki = j: the damping ratio peaks at "
          f"kp = {gains[np.argmax(damping)]:.4g} (grid) with {damping.max():.5f}; the "
          f"soft-torque tuning kp = {2 * np.sqrt(INERTIA):.4g} gives "
          f"{soft_torque_damping(INERTIA):.5f}")

    print(f"\ncontrolled equilibrium, {BASE}, j = {INERTIA:g}, ki = j")
    print(f"{'kp':>10} {'rightmost root':>28} {'decay measured':>16}")
    rates = []
    for i, kp in enumerate(gains):
        top = TopDrive.pi(INERTIA, kp, INERTIA)
        root = controlled_roots(BASE, top, 1)[0]
        rates.append(root.real)
        measured = ""
        if not args.no_runs and i % 6 == 0:
            measured = f"{measured_decay(top, root.real):.6g}"
        print(f"{kp:10.4g} {root.real:14.6g} {root.imag:+12.6g}i {measured:>16}")

    from drillsim.figures.style import finish_axes, new_figure

    fig = new_figure((6.4, 3.4), f"Top drive gains on Figure 11's base, $J/I = {INERTIA:g}$, "
                     r"$k_i = J/I$")
    ax1, ax2 = fig.subplots(1, 2)
    ax1.semilogx(gains, damping, color="C0")
    ax1.axvline(2.0 * np.sqrt(INERTIA), color="0.5", ls=":", lw=0.8)
    ax1.set_xlabel(r"$k_p$")
    ax1.set_ylabel("damping ratio, linear string")
    ax2.semilogx(gains, rates, color="C3")
    ax2.axhline(0.0, color="0.5", lw=0.6)
    ax2.axvline(2.0 * np.sqrt(INERTIA), color="0.5", ls=":", lw=0.8)
    ax2.set_xlabel(r"$k_p$")
    ax2.set_ylabel(r"growth rate, $\omega_o = 10$")
    finish_axes(ax1, ax2)
    path = f"{args.out}/top-drive-growth.png"
    fig.savefig(path, dpi=150)
    print(f"\nwrote {path}")


if __name__ == "__main__":
    main()
