"""The worked case's top drive: the safe window with the stiff drive, the soft-torque tuning
and the rig's own PI, from both starts (docs/control.md "For drillers").

``drillsim advise well-b-pdc-8.5in --out advice`` maps the rig with the paper's stiff drive
and with the soft-torque tuning of its ``[top_drive]`` and writes both maps beside its
report; this script reads them back (``--from advice``) or computes them (the advise
maps' 50 x 50 points, 150 revolutions, two starts), maps the rig's own PI too (its
``[top_drive]`` gains, ``--own``), and prints for each drive, at the severity limits 0.5
and 1: the share of the map safe from every start and from each start alone, the fastest
safe point with its severity and its surface-torque swing; then one point run longer from
the nearly stopped bit with each drive (``--longer RPM,WOB``), and a ``(kp, ki)`` map at
one operating point (``--gains RPM,WOB``), from both starts; and with ``--drawn N`` the
same comparison on N rigs drawn at random (those of ``examples/advise_checks.py``, each
with a top drive of an inertia drawn from 500 to 3000 kg m^2 and its soft-torque tuning,
12 x 12 points)::

    drillsim advise well-b-pdc-8.5in --out advice
    python examples/top_drive_worked_case.py --from advice --own --longer 240,120 --gains 100,50
    python examples/top_drive_worked_case.py --from advice --drawn 4
"""

import argparse
import pathlib
import sys

import numpy as np

from drillsim import TopDrive, advise, field, sweep
from drillsim.sweeps import map_dt, run_cell
from drillsim.sweeps.engine import MAP_TOP_DRIVE_SHARE

RIG = "well-b-pdc-8.5in"
LIMITS = (0.5, 1.0)


def drive_lines(rig, name, ds) -> list:
    """The safe shares and fastest safe points of one map at the severity limits (Markdown)."""
    out = []
    for limit in LIMITS:
        rec = advise.recommend(rig, ds, severity_limit=limit)
        shares = ", ".join(f"'{s}' alone {100 * rec.safe_by_start[s].mean():.0f} %"
                           for s in rec.starts)
        best = rec.best
        point = ("no point safe from every start" if best is None else
                 f"fastest safe {best.rpm:.0f} RPM and {best.wob_kn:.1f} kN, "
                 f"{best.rop_m_per_h:.1f} m/h, severity {best.severity:.2f}, surface-torque "
                 + ("swing not modelled" if not np.isfinite(best.surface_torque_swing_kn_m)
                    else f"swing {best.surface_torque_swing_kn_m:.2f} kN m"))
        out.append(f"- {name}, severity at most {limit:g}: safe from every start "
                   f"{100 * rec.safe_share:.0f} % of the map ({shares}); {point}")
    return out


def longer_lines(rig, rpm, wob, revolutions=(150, 300, 600)) -> list:
    """One point run from the nearly stopped start for longer and longer, with each drive: the
    severity and the surface-torque swing over the window (the last five sixths), and the
    rms ratio of its halves (below 1: the oscillation decays)."""
    p = rig.params(rpm=rpm, wob_kn=wob)
    kick = advise.DEFAULT_STARTS["nearly_stopped"] * p.omega0
    drives = {"stiff": None, "soft-torque tuning": rig.top_drive.tuned(rig).model(rig),
              "the rig's own PI": rig.model_top_drive()}
    out = [f"- at {rpm:g} RPM and {wob:g} kN from the nearly stopped bit (revolutions: "
           "severity, surface-torque swing, rms ratio of the window's halves):"]
    for name, drive in drives.items():
        dt = map_dt(p) if drive is None else min(map_dt(p),
                                                   MAP_TOP_DRIVE_SHARE * drive.stability_limit())
        parts = []
        for revs in revolutions:
            rec = run_cell(p, dt, revs, revs / 6.0, dphi0=kick,
                           **({} if drive is None else {"top_drive": drive}))
            sev = float(advise.severity(rec["max_dphi"], rec["min_dphi"], rec["mean_dphi"],
                                        p.omega0))
            swing = (rec["max_surface_torque"] - rec["min_surface_torque"]) * rig.stiffness / 1e3
            parts.append(f"{revs}: {sev:.3f}, "
                         + ("-" if drive is None else f"{swing:.2f} kN m")
                         + f", {rec['rms_ratio']:.3f}")
        out.append(f"  - {name}: " + "; ".join(parts))
    return out


def gain_lines(rig, rpm, wob, kp, ki, revolutions) -> list:
    """A (kp, ki) map at one operating point from both starts: where the bit never sticks."""
    base = rig.params(rpm=rpm, wob_kn=wob)
    j = rig.top_drive.inertia / rig.inertia
    res = sweep(base, top_drive=TopDrive.pi(j, 1.0, 1.0), kp=kp, ki=ki,
                starts=advise.DEFAULT_STARTS, revolutions=revolutions, progress=False)
    finished = np.all(res.status == "finished", axis=-1)
    free = np.all(res.torsional_stick_fraction == 0.0, axis=-1) & finished
    sev = advise.severity(res.max_dphi, res.min_dphi, res.mean_dphi, base.omega0)
    calm = free & np.all(sev <= LIMITS[0], axis=-1)
    soft = TopDrive.soft_torque(j)
    out = [f"- the (kp, ki) map at {rpm:g} RPM and {wob:g} kN (j = {j:.3g}, {len(kp)} x "
           f"{len(ki)} gains, {revolutions:g} revolutions from both starts): the bit never "
           f"sticks from either start at {int(free.sum())} of {free.size} gain pairs, and its "
           f"severity is at most {LIMITS[0]:g} from both at {int(calm.sum())}"]
    out.append("  - ki = " + ", ".join(f"{b:.3g}" for b in ki) + " (the columns)")
    for i, a in enumerate(kp):
        row = "".join("b" if not finished[i, k] else "o" if calm[i, k] else
                      "s" if free[i, k] else "x" for k in range(len(ki)))
        out.append(f"  - kp = {a:8.3g}: {row}")
    out.append(f"  - (o: no stick and severity at most {LIMITS[0]:g} from both starts, s: no "
               f"stick but a larger swing, x: stick-slip from one start at least, b: a bounce "
               f"or a failure from one start at least; ki from "
               f"{ki[0]:.3g} to {ki[-1]:.3g}; the soft-torque tuning is kp = {soft.kp:.3g}, "
               f"ki = {soft.ki:.3g}; the rig's own PI kp = {rig.model_top_drive().kp:.3g}, "
               f"ki = {rig.model_top_drive().ki:.3g})")
    return out


def drawn_lines(count, resolution=12, seed=2009) -> list:
    """Stiff against the soft-torque tuning on ``count`` drawn rigs (module docstring)."""
    sys.path.insert(0, str(pathlib.Path(__file__).parent))
    from advise_checks import drawn_rig

    rng = np.random.default_rng(seed)          # the rigs of advise_checks.py, in its order
    inertias = np.random.default_rng(seed + 1)
    out = []
    for k in range(count):
        rig = drawn_rig(rng, k + 1)
        inertia = float(inertias.uniform(500.0, 3000.0))
        rig = rig.replace(top_drive=field.RigTopDrive("soft_torque", inertia))
        j = inertia / rig.inertia
        shares = []
        for drive in (None, rig.top_drive):
            ds = advise.operating_map(rig, resolution=resolution, top_drive=drive,
                                      progress=False)
            rec = advise.recommend(rig, ds, severity_limit=LIMITS[0])
            best = rec.best
            shares.append(f"{100 * rec.safe_share:.0f} % ("
                          + ", ".join(f"{100 * rec.safe_by_start[s].mean():.0f} %"
                                      for s in rec.starts)
                          + "; fastest " + ("none" if best is None else
                                            f"{best.rpm:.0f} RPM, {best.wob_kn:.1f} kN, "
                                            f"{best.rop_m_per_h:.1f} m/h") + ")")
        out.append(f"- {rig.name} (J = {inertia:.0f} kg m^2, j = {j:.3g}): safe from both "
                   f"starts (from each alone) with the stiff drive {shares[0]}, with the "
                   f"tuning {shares[1]}")
    return out


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--from", dest="source", metavar="DIR",
                        help="read the maps of a `drillsim advise` output directory")
    parser.add_argument("--own", action="store_true", help="map the rig's own PI too")
    parser.add_argument("--longer", metavar="RPM,WOB",
                        help="this point run longer from the nearly stopped bit")
    parser.add_argument("--gains", metavar="RPM,WOB", help="a (kp, ki) map at this point")
    parser.add_argument("--drawn", type=int, default=0, metavar="N",
                        help="the comparison on N drawn rigs")
    parser.add_argument("--resolution", type=int, default=advise.DEFAULT_RESOLUTION)
    args = parser.parse_args(argv)
    rig = field.load_rig(RIG)
    rpm = np.linspace(*rig.operating.rpm, args.resolution)
    wob = np.linspace(*rig.operating.wob_kn, args.resolution)
    run = dict(rpm=rpm, wob=wob, progress=False)
    if args.source:
        import xarray

        folder = pathlib.Path(args.source)
        maps = {"stiff": xarray.load_dataset(folder / advise.report.MAP_NAME),
                "soft-torque tuning": xarray.load_dataset(folder / advise.report.TUNED_MAP_NAME)}
    else:
        maps = {"stiff": advise.operating_map(rig, **run),
                "soft-torque tuning": advise.operating_map(
                    rig, top_drive=rig.top_drive.tuned(rig), **run)}
    if args.own:
        maps["the rig's own PI"] = advise.operating_map(rig, top_drive=rig.top_drive, **run)
    print(f"The top drive: {rig.top_drive.text()}; its tuning: "
          f"{rig.top_drive.tuned(rig).text()}")
    for name, ds in maps.items():
        print("\n".join(drive_lines(rig, name, ds)))
    if args.longer:
        at_rpm, at_wob = (float(v) for v in args.longer.split(","))
        print("\n".join(longer_lines(rig, at_rpm, at_wob)))
    if args.gains:
        at_rpm, at_wob = (float(v) for v in args.gains.split(","))
        kp = np.geomspace(0.5, 200.0, 12)
        ki = np.concatenate([[0.0], np.geomspace(0.5, 200.0, 11)])
        print("\n".join(gain_lines(rig, at_rpm, at_wob, kp, ki, advise.MAP_REVOLUTIONS)))
    if args.drawn:
        print("\n".join(drawn_lines(args.drawn)))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
