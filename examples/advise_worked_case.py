"""The worked field case of docs/drillers.md, advised: map, recommendation, design table, report.

Reads the bundled rig ``well-b-pdc-8.5in`` (or the rig file given), runs
:func:`drillsim.advise.advise` (the 50 x 50 operating map from two starts, the
recommendation at the severity limit, the six design maps) and writes the report
(``report.md``, ``operating-map.png``, ``operating-map.nc``) into ``--out``; then
prints the report and, for docs/drillers.md, the paper's lines against the map
(:func:`drillsim.advise.boundary_agreement`) and where the bouncing line fails
(:func:`bouncing_edge_lines`), the regimes on each side of the axial-stability speed
(:func:`regime_table`, :func:`stick_slip_lines`), the safe windows at two severity limits
(:func:`window_lines`), two points above that speed run from several starts
(:func:`start_table`), and the claims of the paper's lines as the gallery entry
``operating-map`` states them (:func:`claims_markdown`).  This is
``drillsim advise`` with that print added::

    python examples/advise_worked_case.py                  # a few minutes on 2 cores
    python examples/advise_worked_case.py --quick          # a coarse look
    python examples/advise_worked_case.py my_rig.toml --severity 0.3 --out my_advice
    python examples/advise_worked_case.py --figure docs/img/operating-map.png

``--figure`` draws the map once more as the gallery does (120 dpi), for the docs.
"""

import argparse
import pathlib

import numpy as np

from drillsim import advise, field

RIG = field.bundled_rig_path("well-b-pdc-8.5in")


def agreement_lines(ds) -> list:
    """The paper's lines against the map, one line per start (Markdown)."""
    out = []
    for start, a in advise.boundary_agreement(ds).items():
        out.append(f"- from '{start}': not drilling exactly below the wearflat weight "
                   f"({a['not_drilling']['mismatch']} points differ); below the axial-stability "
                   f"speed, 'bounced' equals 'WOB >= 2 W_f' on {100 * a['bouncing']['agree']:.1f} "
                   f"% of {a['bouncing']['cells']} drilling points "
                   f"({a['bouncing']['bounced_not_predicted']} bounced below the line, "
                   f"{a['bouncing']['predicted_not_bounced']} did not above it); above it, "
                   f"{100 * a['equilibrium']['share']:.1f} % of {a['equilibrium']['cells']} "
                   "drilling points are in the axial equilibrium")
    return out


def regime_table(ds) -> list:
    """The regimes of the map per start, below and above the axial-stability speed, and
    where the starts disagree (Markdown rows)."""
    omega_s = ds.attrs["boundary_axial_stability_rpm"]
    rpm, regime = ds["rpm"].values, ds["regime"].values
    present = [r for r in advise.FIELD_REGIMES if np.any(regime == r)]
    rows = ["| start | speeds | " + " | ".join(r.replace("_", " ") for r in present)
            + " | the starts disagree |", "| --- | --- |" + " --- |" * (len(present) + 1)]
    sides = ((f"below {omega_s:.0f} RPM", rpm < omega_s), (f"above {omega_s:.0f} RPM",
                                                             rpm > omega_s))
    for k, start in enumerate(ds["start"].values):
        for name, side in sides:
            here = regime[side, :, k]
            rows.append(f"| {start} | {name} | "
                        + " | ".join(str(int((here == r).sum())) for r in present)
                        + f" | {int(ds['starts_differ'].values[side].sum())} |")
    return rows


def stick_slip_lines(ds) -> list:
    """Where each start sticks and slips, and how much the bit speed swings above the
    axial-stability speed (Markdown)."""
    omega_s = ds.attrs["boundary_axial_stability_rpm"]
    rpm, wob = ds["rpm"].values, ds["wob_kn"].values
    fast = np.broadcast_to((rpm > omega_s)[:, None], (rpm.size, wob.size))
    out = []
    for k, start in enumerate(ds["start"].values):
        regime = ds["regime"].values[..., k]
        stick = regime == "stick_slip"
        text = f"- from '{start}': stick-slip at {int(stick.sum())} points"
        if stick.any():
            i, _ = np.nonzero(stick)
            text += f", {rpm[i].min():.0f} to {rpm[i].max():.0f} RPM"
        if (stick & fast).any():
            i, j = np.nonzero(stick & fast)
            text += (f"; above {omega_s:.0f} RPM at {int((stick & fast).sum())}, {rpm[i].min():.0f}"
                     f" to {rpm[i].max():.0f} RPM and {wob[j].min():.1f} to {wob[j].max():.1f} kN")
        drilling = np.isin(regime, advise.DRILLING_REGIMES) & fast
        if drilling.any():
            sev = ds["severity_projected"].values[..., k][drilling]
            text += (f"; the severity of the {int(drilling.sum())} drilling points above "
                     f"{omega_s:.0f} RPM: {sev.min():.2f} to {sev.max():.2f}")
        out.append(text)
    return out


def window_lines(rig, ds, limits=(advise.DEFAULT_SEVERITY_LIMIT, 1.0)) -> list:
    """The safe window at each severity limit, from every start and from each start alone
    (Markdown): its share of the map, its points below the axial-stability speed, its
    lowest weight above that speed, its fastest point."""
    omega_s = ds.attrs["boundary_axial_stability_rpm"]
    rpm, wob = ds["rpm"].values, ds["wob_kn"].values
    slow = rpm < omega_s
    out = []
    for limit in limits:
        rec = advise.recommend(rig, ds, severity_limit=limit)
        for name, safe, best in [("every start", rec.safe, rec.best)] + [
                (f"'{s}' alone", rec.safe_by_start[s], rec.best_by_start[s])
                for s in rec.starts]:
            text = (f"- severity at most {limit:g}, safe from {name}: "
                    f"{100 * safe.mean():.0f} % of the map")
            if safe.any():
                below = safe[slow]
                text += f"; {int(below.sum())} points below {omega_s:.0f} RPM"
                if below.any():
                    i, j = np.nonzero(safe & slow[:, None])
                    text += f" (from {rpm[i].min():.0f} RPM, {wob[j].min():.1f} to {wob[j].max():.1f} kN)"
                above = safe & ~slow[:, None]
                if above.any():
                    text += f"; above it from {wob[np.nonzero(above)[1]].min():.1f} kN"
                text += (f"; fastest {best.rpm:.0f} RPM and {best.wob_kn:.1f} kN, "
                         f"{best.rop_m_per_h:.1f} m/h, severity {best.severity:.2f}")
            out.append(text)
    return out


def bouncing_edge_lines(ds, k=0, share=0.75) -> list:
    """Where the bouncing line (4.20) fails from start ``k`` (Markdown): the drilling points
    at or above ``2 W_f`` below the axial-stability speed that did not bounce, below and
    above ``share`` of that speed, with the lowest weight that bounced at each speed."""
    a = ds.attrs
    w_f, w_b = a["boundary_not_drilling_wob_kn"], a["boundary_bouncing_wob_kn"]
    omega_s = a["boundary_axial_stability_rpm"]
    rpm, wob = ds["rpm"].values, ds["wob_kn"].values
    axial = ds["axial_regime"].values[..., k]
    drilling = (axial != "not_drilling") & (axial != "failed")
    missed = drilling & (axial != "bouncing") & (wob[None, :] >= w_b)
    knee = share * omega_s

    def first(i):
        bounced = wob[axial[i] == "bouncing"]
        return bounced.min() if bounced.size else None

    start = str(ds["start"].values[k])
    low = [i for i in range(rpm.size) if rpm[i] < knee]
    high = [i for i in range(rpm.size) if knee <= rpm[i] < omega_s]
    onsets = [first(i) for i in low if first(i) is not None]
    lines = [f"- from '{start}', below {knee:.0f} RPM ({share:g} of the axial-stability speed): "
             f"{int(missed[low].sum())} drilling points at or above 2 W_f did not bounce; "
             + (f"the bit first bounces at {min(onsets):.1f} to {max(onsets):.1f} kN, "
                f"{min(onsets) / w_f:.2f} to {max(onsets) / w_f:.2f} times W_f" if onsets
                else "the bit does not bounce")]
    shown = [f"{first(i):.1f} kN at {rpm[i]:.0f} RPM" for i in high if first(i) is not None]
    never = [f"{rpm[i]:.0f}" for i in high if first(i) is None]
    lines.append(f"- from '{start}', from {knee:.0f} to {omega_s:.0f} RPM: "
                 f"{int(missed[high].sum())} drilling points at or above 2 W_f did not bounce; "
                 "the lowest weight that bounced: " + (", ".join(shown) or "none")
                 + (f"; no bouncing up to {wob[-1]:.1f} kN at " + ", ".join(never) + " RPM"
                    if never else ""))
    return lines


def claims_markdown(ds) -> str:
    """The paper's lines against the map as the claims table of the gallery entry
    ``operating-map`` (:func:`drillsim.figures.operating_map.operating_map_verdict`)."""
    from drillsim.figures.operating_map import operating_map_verdict, pack_map

    return operating_map_verdict(pack_map(ds)).to_markdown()


def probe_points(rig) -> tuple:
    """The two ``(rpm, wob_kn)`` of the start table, both 15 % above the rig's axial-stability
    speed (rounded to 10 RPM): at one and a half times its wearflat weight (below the
    bouncing weight) and at 1.4 times its bouncing weight (rounded to 5 kN)."""
    b = field.boundaries(rig)
    rpm = 10.0 * round(1.15 * b.axial_stability_rpm / 10.0)
    return ((rpm, 5.0 * round(1.5 * b.not_drilling_wob_kn / 5.0)),
            (rpm, 5.0 * round(1.4 * b.bouncing_wob_kn / 5.0)))


def start_table(rig, points=None, kicks=(1e-3, -0.2, -0.5, -0.8, -0.95),
                revolutions=(advise.MAP_REVOLUTIONS, 600)) -> list:
    """Points above the axial-stability speed (default :func:`probe_points`) run from
    several starts, for the map's run length and a longer one (Markdown rows)."""
    from drillsim.sweeps import map_dt, run_cell
    from drillsim.sweeps.classify import AXIAL_REGIMES, TORSIONAL_REGIMES

    head = " | ".join(f"{revs:g} revolutions: axial / torsional | severity" for revs in revolutions)
    rows = [f"| point | start: bit speed / nominal at tau = 0 | {head} |",
            "| --- | --- |" + " --- | --- |" * len(revolutions)]
    for rpm, wob_kn in probe_points(rig) if points is None else points:
        p = rig.params(rpm=rpm, wob_kn=wob_kn)
        for kick in kicks:
            cells = []
            for revs in revolutions:
                rec = run_cell(p, map_dt(p), revs, revs / 6, dphi0=kick * p.omega0)
                axial = AXIAL_REGIMES[rec["axial"]]
                sev = advise.severity(rec["max_dphi"], rec["min_dphi"], rec["mean_dphi"],
                                      p.omega0)
                shown = f"{sev:.3f}" if axial in ("equilibrium", "limit_cycle") else "-"
                cells.append(f"{axial} / {TORSIONAL_REGIMES[rec['torsional']]} | {shown}")
            rows.append(f"| {rpm:g} RPM, {wob_kn:g} kN | {1 + kick:g} | " + " | ".join(cells)
                        + " |")
    return rows


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("rig", nargs="?", default=str(RIG), help="a rig file (TOML)")
    parser.add_argument("--severity", type=float, default=advise.DEFAULT_SEVERITY_LIMIT,
                        help="severity limit (default: %(default)s)")
    parser.add_argument("--out", default="figures/advice", help="output directory")
    parser.add_argument("--quick", action="store_true", help="coarse maps")
    parser.add_argument("--workers", type=int, default=None, help="processes")
    parser.add_argument("--figure", help="also draw the map as the gallery does, into this PNG")
    args = parser.parse_args(argv)
    if args.figure and not pathlib.Path(args.figure).resolve().parent.is_dir():
        parser.error(f"--figure {args.figure}: its directory does not exist")
    try:
        rig = field.load_rig(args.rig)
        advice = advise.advise(rig, severity_limit=args.severity, quick=args.quick,
                               workers=args.workers, progress=False)
        path = advise.write_report(advice, args.out)
    except ValueError as err:
        parser.exit(2, f"error: {err}\n")
    print(advise.report_markdown(advice))
    print("\n".join(["The paper's lines against the map:", ""] + agreement_lines(advice.map)
                    + [""] + bouncing_edge_lines(advice.map)))
    print("\n".join(["", "The regimes on each side of the axial-stability speed:", ""]
                    + regime_table(advice.map) + [""] + stick_slip_lines(advice.map)))
    print("\n".join(["", "The safe windows:", ""] + window_lines(rig, advice.map)))
    print("\n".join(["", "Two points above the axial-stability speed from several starts:", ""]
                    + start_table(rig)))
    print("\n".join(["", "The claims of the paper's lines (the gallery's table):", "",
                     claims_markdown(advice.map)]))
    if args.figure:
        from drillsim.figures.operating_map import plot_operating_map

        plot_operating_map(advice.map).savefig(args.figure, dpi=120)
        print(f"\nwrote {args.figure}")
    print(f"\nwrote {path}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
