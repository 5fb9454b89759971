"""Figures 6, 7, 21 and 22: stability maps (section 4.3) and delayed bifurcations (6.2).

Figures 6, 7 and 21 are the sweeps of :mod:`drillsim.maps`; this module adds
their gallery entries and Figure 22, the mean wearflat friction over a
torsional limit cycle against the rotary speed, full model against the fast
subsystem (section 6.2.2).
"""

from __future__ import annotations

import math

import numpy as np

from .. import maps, simulate
from ..axial import NoLimitCycle, limit_cycle
from ..params import Params
from ..sweep import SweepResult
from . import GalleryEntry

__all__ = ["FIG22_BASE", "run_map_example", "fig6_data", "fig6", "fig7_data", "fig7", "fig21_data", "fig21",
           "fig22_data", "fig22", "GALLERY"]

#: Figure 22: the caption gives no parameters; drillsim uses Figure 11's preset
#: (n=6, psi=63.1, beta=0.276, lam=2.3, W0=3.44), whose omega_s is 9.17.
FIG22_BASE = Params.preset("fig11")


# -- a sweep result in a figure's data dict ---------------------------------------

def _pack(result: SweepResult) -> dict:
    data = {"dims": list(result.dims), "base": result.base.as_dict(), "attrs": result.attrs}
    data.update({f"coord_{d}": result.coords[d] for d in result.dims})
    data.update({f"data_{k}": v for k, v in result.data.items()})
    return data


def _unpack(data) -> SweepResult:
    dims = list(data["dims"])
    fields = {k[5:]: np.asarray(v) for k, v in data.items() if k.startswith("data_")}
    return SweepResult(Params(**data["base"]), dims, [data[f"coord_{d}"] for d in dims], fields,
                       attrs=data.get("attrs"))


#: Per map: the sweep, its quick and full resolutions, the drawing of a SweepResult.
_MAPS = {
    6: (maps.fig06_data, maps.QUICK["fig06"], 100, lambda r: maps.plot_fig06(r).figure),
    7: (maps.fig07_data, maps.QUICK["fig07"], (40, 40), maps.plot_fig07),
    21: (maps.fig21_data, maps.QUICK["fig21"], (45, 40), maps.plot_fig21),
}


def _map_data(number, quick, **sweep_kwargs):
    compute, coarse, full, _ = _MAPS[number]
    return compute(coarse if quick else full, **sweep_kwargs)


# -- Figure 6 ---------------------------------------------------------------------

def fig6_data(quick=False):
    """Figure 6's map: 100 x 100 cells (``quick``: 20 x 20), 300 revolutions each."""
    return _pack(_map_data(6, quick, progress=False))


def fig6(data=None, quick=False):
    data = fig6_data(quick) if data is None else data
    return _MAPS[6][3](_unpack(data))


def _verdict6(data):
    result = _unpack(data)
    a = maps.prediction_agreement(result)
    tr = maps.bouncing_transition(result, "lam")
    ok = np.isfinite(tr.estimate)
    where = (f"; the first bouncing W0/lam is {np.nanmin(tr.first_bouncing):.3f} to "
             f"{np.nanmax(tr.first_bouncing):.3f} over {int(ok.sum())} values of lam" if ok.any()
             else "")
    status = "reproduced" if a["agree"] > 0.9 and a["bounced_not_predicted"] == 0 else "differs"
    return status, (f"The bouncing region agrees with the prediction W0/lam >= 2 (4.20) on "
                    f"{100 * a['agree']:.1f} % of {a['cells']} drilling cells; "
                    f"{a['bounced_not_predicted']} cells bounced below W0/lam = 2 and "
                    f"{a['predicted_not_bounced']} did not bounce above it (the boundary lies "
                    f"slightly above 2){where}. Not drilling exactly where W0 <= lam.")


# -- Figure 7 ---------------------------------------------------------------------

def fig7_data(quick=False):
    """Figure 7's maps for psi = 30, 63.1, 120: 40 x 40 cells each (``quick``: 10 x 8)."""
    return _pack(_map_data(7, quick, progress=False))


def fig7(data=None, quick=False):
    data = fig7_data(quick) if data is None else data
    return _MAPS[7][3](_unpack(data))


def _verdict7(data):
    result = _unpack(data)
    above = eq_above = 0
    for psi in result.coords["psi"]:
        sub = result.select(psi=psi)
        omega_s = 2 * math.sqrt(2 * psi / result.base.n)
        for i, w in enumerate(sub.coords["omega0"]):
            regimes = sub.axial_regime[i]
            drilling = regimes[(regimes != "not_drilling") & (regimes != "failed")]
            if w > omega_s:
                above += drilling.size
                eq_above += int(np.sum(drilling == "equilibrium"))
    a = maps.prediction_agreement(result)
    share = eq_above / above if above else float("nan")
    status = "reproduced" if share > 0.95 else "differs"
    return status, (f"Above omega_s every drilling cell but {above - eq_above} of {above} is in "
                    f"the stable axial equilibrium ({100 * share:.1f} %); below omega_s the "
                    f"bouncing region agrees with W0 >= 2 lam on {100 * a['agree']:.1f} % of "
                    f"{a['cells']} cells, the boundary moving up as omega0 approaches omega_s "
                    "(Figure 21).")


# -- Figure 21 --------------------------------------------------------------------

def fig21_data(quick=False):
    """Figure 21's map: 45 omega0 x 40 W0/lam cells (``quick``: 12 x 10)."""
    return _pack(_map_data(21, quick, progress=False))


def fig21(data=None, quick=False):
    data = fig21_data(quick) if data is None else data
    return _MAPS[21][3](_unpack(data))


def _verdict21(data):
    result = _unpack(data)
    tr = maps.bouncing_transition(result, "omega0")
    omega_s = result.base.omega_s
    low = tr.first_bouncing[tr.values < 0.6 * omega_s]
    high = tr.first_bouncing[(tr.values > 0.75 * omega_s) & (tr.values < omega_s)]
    low_text = f"{np.nanmedian(low):.2f}" if np.isfinite(low).any() else "none"
    high_text = (f"{np.nanmin(high):.2f} or none" if np.isfinite(high).any()
                 else "none up to the largest W0/lam of the map")
    moved = (not np.isfinite(high).any()) or np.nanmin(high) > np.nanmedian(low) + 0.1
    ratios = result.coords["W0"] / result.base.lam
    step = float(np.median(np.diff(np.sort(ratios))))
    conclusion = ("the transition moves away from W0 = 2 lam as omega0 approaches omega_s, as "
                  "section 6.2.1 says" if moved else
                  f"no shift is resolved at this grid's W0/lam step of {step:.2f} (the full "
                  "resolution resolves it)")
    return ("reproduced" if moved else "differs"), (
        f"At low speed (omega0 < 0.6 omega_s) the bit first bounces at W0/lam = {low_text} "
        f"(prediction 2); for 0.75 omega_s < omega0 < omega_s = {omega_s:.2f} the first "
        f"bouncing W0/lam is {high_text}: {conclusion}.")


# -- Figure 22 --------------------------------------------------------------------

def _full_model_mean(params, transient_revolutions=100, window=12):
    """lam_n <g> over whole torsional periods after a transient, and the peak bit speed.

    NaN where the bit bounced.
    """
    run = simulate(params, revolutions=transient_revolutions, record_every=0)
    if run.status != "finished":
        return math.nan, math.nan, run.status
    look = run.continue_to(run.t_final + window * 2 * math.pi, record_every=5)
    if look.status != "finished":
        return math.nan, math.nan, look.status
    peak = params.omega0 + float(np.max(look.dphi))
    d, t = look.dphi, look.t
    ups = t[1:][(d[:-1] < 0) & (d[1:] >= 0)]
    if ups.size >= 3 and np.ptp(d) > 1e-3 * params.omega0:
        start = run.continue_to(ups[0], record_every=0)      # to the first whole period
        whole = start.continue_to(ups[-1], record_every=0)   # whole torsional periods
        return whole.summary()["mean_lambda_n_g"], peak, "periods"
    return look.summary()["mean_lambda_n_g"], peak, "window"


def _fast_subsystem_mean(params):
    """lam_n <g> of the fast subsystem's cycle at the nominal delay (0 if none)."""
    try:
        return limit_cycle(params.tb_n0, params.vb0, params.tb_n0, params.lam_n).mean_friction
    except NoLimitCycle as exc:
        return 0.0 if exc.regime == "equilibrium" else math.nan


def fig22_data(quick=False):
    """Mean friction over a torsional limit cycle against omega0 (Figure 22).

    The full model is run 100 revolutions, then averaged over the whole torsional
    periods (upward zero crossings of phi') of the next 12 x 2 pi time units
    (over the whole window when phi' does not oscillate); the fast subsystem's
    value is the mean friction of its limit cycle at the nominal delay ``tb_n0``
    (zero where the axial equilibrium is stable).  Figure 11's parameters
    (:data:`FIG22_BASE`, the caption gives none), omega0 from 0.5 to 11.5.
    """
    omegas = np.linspace(0.5, 11.5, 12 if quick else 34)
    full = np.empty(omegas.size)
    peak = np.empty(omegas.size)
    fast = np.empty(omegas.size)
    how = []
    for i, w in enumerate(omegas):
        p = FIG22_BASE.replace(omega0=float(w))
        full[i], peak[i], mode = _full_model_mean(p)
        fast[i] = _fast_subsystem_mean(p)
        how.append(mode)
    return {"omega0": omegas, "full": full, "fast": fast, "peak_speed": peak,
            "averaged_over": how,
            "omega_s": FIG22_BASE.omega_s, "lam_n": FIG22_BASE.lam_n}


def fig22(data=None, quick=False):
    """Figure 22: black dots the full model, white dots the fast subsystem."""
    import matplotlib.pyplot as plt

    data = fig22_data(quick) if data is None else data
    fig, ax = plt.subplots(figsize=(7, 4.2), layout="constrained")
    ax.plot(data["omega0"], data["full"], "ko", label="full model (2.10)-(2.12)")
    ax.plot(data["omega0"], data["fast"], "o", mfc="white", mec="k",
            label="fast subsystem at the nominal delay")
    ax.axvline(data["omega_s"], color="0.5", ls=":", label=r"$\omega_o^s$")
    ax.set_xlabel(r"$\omega_o$")
    ax.set_ylabel(r"$\lambda_n \langle g \rangle_t$")
    ax.set_title("Figure 22: mean friction over a torsional limit cycle", fontsize=10)
    ax.legend(fontsize=8)
    ax.grid(alpha=0.3)
    return fig


def _verdict22(data):
    w, full, fast, ws = data["omega0"], data["full"], data["fast"], data["omega_s"]
    ok = np.isfinite(full) & (fast > 0)
    far = ok & (w < 0.5 * ws)
    near = ok & (w >= 0.5 * ws) & (w < ws)
    ratio_far = float(np.median(full[far] / fast[far])) if far.any() else math.nan
    if near.any():
        ratios = full[near] / fast[near]
        k = int(np.argmin(ratios))
        low, at, peak = float(ratios[k]), float(w[near][k]), float(data["peak_speed"][near][k])
    else:
        low = at = peak = math.nan
    above = (w > ws) & np.isfinite(full)
    status = "reproduced" if low < 0.7 else "differs"
    return status, (
        f"Full model / fast subsystem ratio of the mean friction: median {ratio_far:.2f} for "
        f"omega0 < omega_s/2 (torsional stick-slip, where the delay swings far from tb_n0); "
        f"for omega_s/2 <= omega0 < omega_s = {ws:.2f} it falls to {low:.2f} at omega0 = "
        f"{at:.2f}, where the torsional oscillation carries the bit up to {peak:.2f}"
        + (" > omega_s, into the speeds at which the axial equilibrium is stable, so the axial "
           "motion does not keep its limit cycle and the mean friction drops (the mechanism of "
           "section 6.2.2)" if peak > ws else " (below omega_s)")
        + "; drillsim finds this dip at mid speeds rather than right below omega_s, where the "
        f"two agree. Above omega_s both vanish (full model "
        f"at most {np.nanmax(full[above]) if above.any() else math.nan:.2g}).")


GALLERY = [
    GalleryEntry(6, "Map of stability for values of (W0, lam) (n = 6, beta = 0.276, omega0 = 4, "
                 "psi = 63.1); after [9].", fig6_data, fig6, _verdict6,
                 "n=6, beta=0.276, omega0=4, psi=63.1 (caption); W0 and lam from 0.1 to 10; 300 "
                 "bit revolutions per cell (section 4.3); map step 0.15/sqrt(n psi) "
                 "(docs/maps.md)."),
    GalleryEntry(7, "Numerical map of stability for different rotational speeds omega0 and psi "
                 "when n = 6, beta = 0.43, and lam = 4.2; after [18].", fig7_data, fig7,
                 _verdict7,
                 "n=6, beta=0.43, lam=4.2 (caption); psi = 30, 63.1, 120 (chosen); omega0 from 1 "
                 "to 16, W0 from 2.1 to 14.7; 300 revolutions per cell."),
    GalleryEntry(21, "Map of stability for different rotational speeds omega0 (n = 6, beta = "
                 "0.276, psi = 63.1); after [9].", fig21_data, fig21, _verdict21,
                 "n=6, beta=0.276, psi=63.1 (caption); lam=2.3 (chosen, the caption gives none); "
                 "omega0 from 1 to 12, W0/lam from 1.05 to 4; 300 revolutions per cell."),
    GalleryEntry(22, "Mean value of the friction term over one limit cycle in torsion in terms "
                 "of omega0. The black dots are the solutions of the full model, while the white "
                 "dots are the solutions of the fast subsystem.", fig22_data, fig22, _verdict22,
                 "Figure 11's preset (n=6, psi=63.1, beta=0.276, lam=2.3, W0=3.44; the caption "
                 "gives none); omega0 from 0.5 to 11.5; full model: 100 revolutions of transient, "
                 "then whole torsional periods."),
]


# -- the command line of the map examples ------------------------------------------



def run_map_example(number, name, doc, argv=None):
    """Command line of the map examples: compute (or reload) a map, print its verdict, save it.

    Besides ``--out`` and ``--quick`` it takes ``--workers`` (processes),
    ``--store`` (a directory that makes the sweep resumable) and ``--load`` (draw a
    result saved before).  Writes ``NAME.npz`` (a :class:`~drillsim.SweepResult`)
    and ``NAME.png`` into ``--out``.
    """
    import argparse
    import concurrent.futures as cf
    from pathlib import Path

    import matplotlib

    matplotlib.use("Agg")
    _, quick, full, draw = _MAPS[number]
    parser = argparse.ArgumentParser(description=doc.strip().splitlines()[0])
    parser.add_argument("--quick", action="store_true",
                        help=f"resolution {quick} instead of {full}")
    parser.add_argument("--out", default="figures", help="output directory (default: %(default)s)")
    parser.add_argument("--workers", type=int, default=None, help="processes (default: all cores)")
    parser.add_argument("--store", default=None, help="directory to keep finished chunks in")
    parser.add_argument("--load", default=None, metavar="NPZ",
                        help=f"draw a result saved before (a {name}.npz) instead of computing")
    args = parser.parse_args(argv)
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    if args.load:
        result = SweepResult.load(args.load)
    else:
        executor = cf.ProcessPoolExecutor(args.workers) if args.workers else None
        try:
            result = _map_data(number, args.quick, executor=executor, store=args.store)
        finally:
            if executor is not None:
                executor.shutdown()
        print(f"wrote {Path(result.save(out / f'{name}.npz')).resolve()}")
    entry = next(e for e in GALLERY if e.number == number)
    status, text = entry.verdict(_pack(result))
    print(f"Figure {number}: {status}. {text}")
    png = out / f"{name}.png"
    draw(result).savefig(png, dpi=150)
    print(f"wrote {png.resolve()}")
    return 0
