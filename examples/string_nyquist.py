"""The bit on the distributed string against the reduced one: roots, Nyquist counts, boundary.

``drillsim.string.distributed`` linearises the bit on the wave equation itself (the
continuum's dynamic stiffness at the bit in place of the reduced string's block of
``drillsim.string.linear``).  On the case of ``examples/string_stability_boundary.py``
(``n = 6``, ``psi = 20``, ``beta = 0.276``, ``lam = 2.3``, a uniform pipe of inertia 1.5
with the steel's ratio 0.001 on its first mode) this script prints, for
``docs/string.md`` ("The distributed string's linear analysis"):

- the first torsional root at ``W0 = 10``, ``omega0 = 8`` of the continuum and of chains
  of ``N`` = 4, 8, 16, 32 elements with every mode kept, their errors and the observed
  order, and of the table's reduction (8 elements, two modes);
- the argument principle's count of right half-plane roots against the Chebyshev
  collocation's for the reduction at a few points, and the continuum's count;
- the stability boundary in ``W0`` at ``omega0`` = 8, 10, 12 of the continuum against the
  reduction's (the table's), with the counts on either side, and at ``omega0 = 8`` that
  of finer chains and reductions;
- the same boundary with the axial line distributed too (a uniform axial pipe with Well
  B's axial groups, the top free under the hook load) in place of the paper's axial
  equation.

With ``--run`` it also runs the nonlinear model once on the reduced string with its
reduced axial line, against that linear root.  Run::

    python examples/string_nyquist.py          # about 5 s
    python examples/string_nyquist.py --run    # and a run: about 2 minutes (its compile)
"""

import pathlib
import sys

import numpy as np
import scipy.optimize

import drillsim
from drillsim import string
from drillsim.spectral import generator_eigenvalues
from drillsim.string import distributed, linear

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
import string_stability_boundary as reference  # the table's case

BASE = reference.BASE.replace(W0=10.0)
ELEMENTS = (4, 8, 16, 32)
#: Points ``(omega0, W0)`` where the counts are compared (below and above omega_s).
POINTS = ((4.0, 10.0), (4.0, 30.0), (8.0, 9.0), (8.0, 12.0), (8.0, 40.0), (12.0, 80.0))
#: The relative step in ``W0`` either side of a boundary at which it is counted.
SIDE = 1e-3
COLLOCATION_NODES = 60


def reduced():
    """The table's reduction: 8 elements, two modes (a StringSystem)."""
    return reference.system()


def continuum():
    """The same pipe as the wave equation (the reduction's line)."""
    return reduced().reduction.chain.line


def full_chain(elements):
    """The chain of ``elements`` elements with every interior mode kept (the chain itself)."""
    chain = string.chain(continuum(), elements)
    return string.craig_bampton(chain, len(chain.mass) - 1)


def convergence(params=BASE):
    """``(root of the continuum, [(N, root, |error|)], observed order, the table's root)``;
    the order is the least-squares slope of ``-log |error|`` against ``log N``."""
    exact = distributed.torsional_root(params, continuum())
    rows = []
    for n in ELEMENTS:
        root = distributed.torsional_root(params, full_chain(n))
        rows.append((n, root, abs(root - exact)))
    order = -np.polyfit(np.log(ELEMENTS), np.log([e for *_, e in rows]), 1)[0]
    return exact, rows, float(order), distributed.torsional_root(params, reduced())


def collocation_count(params, system, nodes=COLLOCATION_NODES):
    """The reduced string's roots with ``Re s > 0`` (``s = 0`` left out) among the
    eigenvalues of the delay equation's Chebyshev collocation (``drillsim.spectral``)."""
    e = generator_eigenvalues(*linear.linearisation(params, system), nodes)
    return int(np.sum((e.real > 1e-9) & (np.abs(e) > 1e-6)))


def counts():
    """``[(omega0, W0, reduction's count, collocation's count, continuum's count)]``."""
    system, line = reduced(), continuum()
    out = []
    for omega0, w in POINTS:
        params = BASE.replace(omega0=omega0, W0=w)
        out.append((omega0, w, distributed.right_half_plane_roots(params, system),
                    collocation_count(params, system),
                    distributed.right_half_plane_roots(params, line)))
    return out


def boundary(params, string_, axial=None, bracket=reference.BRACKET):
    """``W0`` where the first torsional root of ``string_`` (a Line or a StringSystem; with
    the axial line ``axial`` if given) crosses the imaginary axis, by Brent's method in
    ``bracket`` (default: the table's)."""
    return scipy.optimize.brentq(
        lambda w: distributed.torsional_root(params.replace(W0=w), string_, axial=axial).real,
        *bracket, xtol=1e-12)


def axial_line():
    """A uniform axial pipe with Well B's axial groups (``docs/string.md``, "The model"):
    its mass 2.14780 times the body's, its travel time 0.7543 in the paper's time, the top
    free under the hook load, the torsional pipe's damping (the same steel and mud)."""
    ratio, travel = 2.14780, 0.7543
    return string.Line("axial", (string.Piece(1.0, ratio / travel ** 2, ratio),), 1.0,
                       string.Top.free(), continuum().damping, 1.0)


def axial_boundaries():
    """``[(omega0, W0, the counts below and above)]``: the boundary of the continuum with
    its axial line distributed too (:func:`axial_line`), at the table's speeds."""
    line, axial = continuum(), axial_line()
    out = []
    for omega0 in reference.SPEEDS:
        params = BASE.replace(omega0=omega0)
        w = boundary(params, line, axial, (BASE.lam + 0.05, reference.BRACKET[1]))
        sides = tuple(distributed.right_half_plane_roots(params.replace(W0=w * (1 + f)), line,
                                                         axial=axial) for f in (-SIDE, SIDE))
        out.append((omega0, w, sides))
    return out


def boundaries():
    """``[(omega0, continuum's W0, reduction's W0, the continuum's counts below and
    above)]`` at the table's three speeds."""
    system, line = reduced(), continuum()
    out = []
    for omega0 in reference.SPEEDS:
        params = BASE.replace(omega0=omega0)
        exact, approx = boundary(params, line), boundary(params, system)
        sides = tuple(distributed.right_half_plane_roots(params.replace(W0=exact * (1 + f)),
                                                         line) for f in (-SIDE, SIDE))
        out.append((omega0, exact, approx, sides))
    return out


def boundary_convergence(omega0=8.0):
    """``[(label, W0)]``: the boundary at ``omega0`` of chains of 8, 16 and 32 elements
    with every mode, and of the 32 elements' reductions to two and six modes."""
    params = BASE.replace(omega0=omega0)
    out = [(f"{n} elements, every mode", boundary(params, full_chain(n))) for n in (8, 16, 32)]
    for modes in (2, 6):
        reduction = string.craig_bampton(string.chain(continuum(), 32), modes)
        out.append((f"32 elements, {modes} modes", boundary(params, reduction)))
    return out


def axial_run(t_end=700.0, after=200.0):
    """``(the linear root, the run's growth rate)`` at ``W0 = 10``, ``omega0 = 8`` on the
    table's reduction with the axial line reduced beside it (32 elements, 12 modes): the
    full nonlinear run from a kick of ``1e-6 omega0``, the growth rate of the bit speed's
    peaks after ``after`` (``drillsim.string.linear.peak_growth_rate``)."""
    axial = string.craig_bampton(string.chain(axial_line(), 32), string.MAX_AXIAL_MODES)
    system = string.StringSystem.of(reduced().reduction, axial=axial)
    params = BASE.replace(omega0=8.0)
    dt = min(drillsim.sweeps.map_dt(params), params.tau_n0 / 20.0, 0.5 * system.step_limit())
    run = drillsim.simulate(params, t_end, dt=dt, dphi0=1e-6 * params.omega0, string=system,
                            record_every=5)
    if run.status != "finished":
        raise RuntimeError(f"the run ended {run.status}")
    return (distributed.torsional_root(params, system),
            linear.peak_growth_rate(run.t, run.dphi, after))


def main():
    first, rows, order, table = convergence()
    print(f"the first torsional root at W0 = {BASE.W0:g}, omega0 = {BASE.omega0:g}: "
          f"continuum {first.real:.6e} {first.imag:+.9f}i")
    print("| N (every mode) | root | error |")
    print("| --- | --- | --- |")
    for n, root, error in rows:
        print(f"| {n} | {root.real:.6e} {root.imag:+.9f}i | {error:.2e} |")
    print(f"observed order {order:.3f}; the table's reduction (8 elements, 2 modes): "
          f"{table.real:.6e} {table.imag:+.9f}i, error {abs(table - first):.2e}")
    print()
    print("| omega0 | W0 | reduction, Nyquist | reduction, collocation | continuum, Nyquist |")
    print("| --- | --- | --- | --- | --- |")
    for omega0, w, nyquist, roots, line in counts():
        print(f"| {omega0:g} | {w:g} | {nyquist} | {roots} | {line} |")
    print()
    print("| omega0 | W0 at the boundary, continuum | reduction (the table) | difference "
          f"| continuum's count at W0 (1 -+ {SIDE:g}) |")
    print("| --- | --- | --- | --- | --- |")
    for omega0, exact, approx, sides in boundaries():
        print(f"| {omega0:g} | {exact:.6f} | {approx:.6f} | {100 * (approx / exact - 1):+.3f} % "
              f"| {sides[0]}, {sides[1]} |")
    print()
    exact = boundary(BASE, continuum())
    print(f"| the string (omega0 = {BASE.omega0:g}) | W0 at the boundary | difference |")
    print("| --- | --- | --- |")
    for label, w in boundary_convergence(BASE.omega0):
        print(f"| {label} | {w:.6f} | {100 * (w / exact - 1):+.3f} % |")
    print()
    root = distributed.torsional_root(BASE, continuum(), axial=axial_line())
    print(f"with the axial line distributed the first torsional root at W0 = {BASE.W0:g}, "
          f"omega0 = {BASE.omega0:g} is {root.real:.5f} {root.imag:+.4f}i, its growth rate "
          f"{root.real / first.real:.0f} times the paper's axial equation's")
    print("| omega0 | W0 at the boundary, with the axial line distributed | its count at W0 "
          f"(1 -+ {SIDE:g}) |")
    print("| --- | --- | --- |")
    for omega0, w, sides in axial_boundaries():
        print(f"| {omega0:g} | {w:.6f} | {sides[0]}, {sides[1]} |")
    if "--run" in sys.argv[1:]:
        root, growth = axial_run()
        print(f"\nthe run with the reduced axial line: growth rate {growth:.7f}, its linear "
              f"root's real part {root.real:.7f}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
