"""Command line: ``drillsim simulate | sweep | figures | advise`` (also ``python -m drillsim``).

Every user error -- a bad value, a bad path, an empty selection, a busy or
foreign store -- is reported as one line on stderr, ``drillsim: error: ...``, with
exit status 2, and is found before anything is written.  Output paths are
checked first: a file must be named in an existing folder (``--plot``, ``--out``),
and an output directory may be new but not an existing file (``figures --out``,
``sweep --store``).

The parameters of a run come from :func:`_base_params` (a preset and the six
dimensionless groups) or, for ``simulate``, from a rig file and a surface speed
and weight on bit in field units (:func:`_simulate_params`).  The files a command
writes are checked first (:func:`_check_outputs`, :func:`_simulate_outputs`) and
written last (:func:`_write_sweep`, :func:`_write_run`).
"""

from __future__ import annotations

import argparse
import json
import math
import os
import re
import sys
from pathlib import Path
from typing import TYPE_CHECKING

from . import _validation as V
from ._version import __version__
from .events import Status
from .integrator import DEFAULT_TIME_LIMIT

if TYPE_CHECKING:
    from collections.abc import Sequence

__all__ = ["main"]

GROUPS = ("n", "psi", "beta", "lam", "W0", "omega0")
_GROUP_HELP = {
    "n": "number of blades (integer >= 1)",
    "psi": "drill-string group psi > 0",
    "beta": "bit geometry group beta >= 0",
    "lam": "bluntness lambda >= 0",
    "W0": "weight on bit W0 >= 0 (W0 <= lam: not drilling)",
    "omega0": "rotary speed omega0 > 0",
}
#: The top drive's groups a sweep takes (docs/control.md), each a value or an axis
DRIVE_GROUPS = ("inertia", "kp", "ki", "kt", "torque_limit")
_DRIVE_HELP = {
    "inertia": "top drive inertia over the bit's, j = J / I > 0",
    "kp": "proportional gain on the top's speed error, kp = K_p / sqrt(C I) > 0",
    "ki": "integral gain, ki = K_i / C >= 0",
    "kt": "torque feedback gain, kt = K_t sqrt(C I) >= 0 (pi only)",
    "torque_limit": "the motor's torque limit in units of C (default: none)",
}
_SWEEP_OUT = (".nc", ".npz")
#: The most values of one START:STOP:NUM axis (a grid is also limited by --max-cells).
MAX_AXIS_VALUES = 10 ** 6


class _Parser(argparse.ArgumentParser):
    """An argument parser whose errors are one line on stderr, exit status 2."""

    def error(self, message):
        self.exit(2, f"{self.prog}: error: {message} (see {self.prog} --help)\n")


# -- parameters -----------------------------------------------------------------------

def _add_param_options(parser, *, sweep=False):
    """``--preset`` and the six groups; for ``sweep`` each group takes an axis too."""
    from .params import PRESETS

    group = parser.add_argument_group(
        "model parameters", "Dimensionless groups of (2.10)-(2.12); those not given come from "
        "--preset." + (" Each takes one value (fixed) or an axis to sweep: START:STOP:NUM "
                       "(NUM values, both ends included) or a list V1,V2,..." if sweep else ""))
    group.add_argument("--preset", choices=sorted(PRESETS), metavar="NAME",
                       help="named parameter set of the paper: " + ", ".join(sorted(PRESETS))
                            + " (default: " + ("the config file's, else fig11" if sweep
                                               else "fig11") + ")")
    for name in GROUPS:
        if sweep:
            group.add_argument(f"--{name}", type=_axis_spec(name), metavar="VALUE|AXIS",
                               help=_GROUP_HELP[name])
        else:
            group.add_argument(f"--{name}", type=int if name == "n" else float,
                               help=_GROUP_HELP[name])


def _add_field_options(parser):
    """``--rig``, ``--rpm`` and ``--wob``: the operating point in field units."""
    group = parser.add_argument_group(
        "field units", "A rig file (drill string, bit, rock; docs/units.md, e.g. "
        "the bundled pdc-8.5in-5in-dp) and the operating point give the six groups "
        "and the physical scales, so that the summary, --plot and --out are in field units "
        "too. --duration takes seconds, minutes or revolutions (60s, 2min, 300rev); --t-end "
        "stays dimensionless (tau).")
    group.add_argument("--rig", metavar="FILE.toml", help="rig file (TOML, values with units)")
    group.add_argument("--rpm", metavar="SPEED",
                       help="surface rotary speed: RPM, or with a unit (120rpm, '12 rad/s'; "
                            "needs --rig)")
    group.add_argument("--wob", metavar="WEIGHT",
                       help="weight on bit: kN, or with a unit (20klbf, '200 daN'; needs --rig)")
    group.add_argument("--units", choices=("si", "imperial"), default="si",
                       help="units of the summary in field units: si (kN, kN m, m/h, mm) or "
                            "imperial (klbf, ft lbf, ft/h, in); default %(default)s")
    return group


def _simulate_params(args):
    """The run's :class:`~drillsim.Params`, its rig and ``(rpm, wob_kn)``: from ``--rig --rpm
    --wob`` (in RPM and kN, or with their units), or from the groups (rig and point None)."""
    given = [f"--{k}" for k in GROUPS if getattr(args, k) is not None]
    given += ["--preset"] if args.preset is not None else []
    if args.rig is None:
        if args.rpm is not None or args.wob is not None:
            raise ValueError("--rpm and --wob are in field units and need the physical scales "
                             "of a rig: give --rig FILE.toml (or the name of a rig that "
                             "comes with drillsim, e.g. pdc-8.5in-5in-dp), or the "
                             "dimensionless --omega0 and --W0 instead")
        return _base_params(args.preset, {k: getattr(args, k) for k in GROUPS}), None, None
    if given:
        raise ValueError(f"--rig gives the six groups; {', '.join(given)} cannot be given with "
                         "it (set the operating point with --rpm and --wob)")
    missing = [o for o in ("--rpm", "--wob") if getattr(args, o[2:]) is None]
    if missing:
        raise ValueError(f"--rig needs the operating point: give {' and '.join(missing)} (e.g. "
                         "--rpm 60 --wob 25, in rev/min and kN)")
    from .field import load_rig
    from .field.run import operating_value

    rpm = V.real("--rpm", operating_value("--rpm", _number_or_text(args.rpm), "rotary_speed",
                                          "rpm"), gt=0, valid="--rpm > 0 (rev/min)")
    wob = V.real("--wob", operating_value("--wob", _number_or_text(args.wob), "force", "kN"),
                 ge=0, valid="--wob >= 0 (kN)")

    rig = load_rig(_rig_source("--rig", args.rig))
    try:
        return rig.params(rpm=rpm, wob_kn=wob), rig, (rpm, wob)
    except ValueError as exc:
        raise ValueError(f"--rpm {rpm:g} --wob {wob:g} with the rig {args.rig!r}: {exc}") from None


def _number_or_text(text):
    """An option's value: a number (in the option's default unit), else the text with its unit."""
    try:
        return float(text)
    except ValueError:
        return text


def _base_params(preset, values):
    """The :class:`~drillsim.Params` of ``preset`` (default fig11) with some groups replaced."""
    from .params import Params

    base = Params.preset(preset or "fig11")
    return base.replace(**{k: v for k, v in values.items() if v is not None})


def _axis_spec(name):
    """argparse type: a number, ``START:STOP:NUM`` or ``V1,V2,...`` (a list means an axis)."""
    def parse(text):
        try:
            return _parse_axis(name, text)
        except ValueError as exc:
            raise argparse.ArgumentTypeError(str(exc)) from None
    parse.__name__ = f"{name} value or axis"
    return parse


def _parse_axis(name, text):
    """One option's value: a number, or an axis (``START:STOP:NUM`` or ``V1,V2,...``)."""
    text = str(text).strip()
    form = f"--{name}: expected a number, START:STOP:NUM or V1,V2,...; got {text!r}"
    if ":" in text:
        parts = text.split(":")
        if len(parts) != 3:
            raise ValueError(form)
        start, stop = (_number(name, part, form) for part in parts[:2])
        try:
            num = int(parts[2])
        except ValueError:
            num = 0
        if num < 1:
            raise ValueError(f"--{name}: NUM of START:STOP:NUM must be an integer >= 1 (the "
                             f"number of values), got {parts[2].strip()!r}")
        return _linspace(name, start, stop, num, text)
    if "," in text:
        items = [part.strip() for part in text.split(",")]
        if not all(items):
            raise ValueError(f"--{name}: an empty value in the list {text!r}")
        return [_number(name, item, form) for item in items]
    return _number(name, text, form)


def _number(name, text, form):
    """A number of the option ``--name``; the blade count ``n`` takes integers only."""
    try:
        value = float(text)
    except ValueError:
        raise ValueError(form) from None
    if name == "n":
        if value != int(value):
            raise ValueError(f"--n: the number of blades is an integer, got {text.strip()!r}")
        return int(value)
    return value


def _linspace(name, start, stop, num, text=None):
    """``num`` values from ``start`` to ``stop`` (the axis ``text`` of the option)."""
    import numpy as np

    start = V.real(f"{name} axis start", start)
    stop = V.real(f"{name} axis stop", stop)
    num = V.integer(f"{name} axis NUM", num, ge=1, le=MAX_AXIS_VALUES)
    text = f"{start:g}:{stop:g}:{num}" if text is None else text
    values = [float(v) for v in np.round(np.linspace(start, stop, num), 12)]
    if name == "n":
        if any(v != int(v) for v in values):
            raise ValueError(f"--n: the number of blades is an integer; {text!r} gives "
                             f"{', '.join(f'{v:g}' for v in values)}")
        return [int(v) for v in values]
    return values


#: What a summary value is, where its name alone could mislead (docs/model.md).
_SUMMARY_NOTES = {"std_dphi": "   (the paper's 'std': the mean of phi'^2, rms_dphi squared)"}


def _rig_source(option, value):
    """A rig file that exists, or the name of a bundled rig (listed when neither)."""
    from .field import bundled_rigs, is_bundled_name

    if is_bundled_name(value):
        return value
    try:
        return V.input_file(option, value)
    except ValueError as exc:
        raise ValueError(f"{exc}, or one of the rigs that come with drillsim: "
                         f"{', '.join(bundled_rigs())}") from None


def _rig_file(source):
    """The path of the file a rig was read from: a bundled rig's in the package."""
    from .field import bundled_rig_path, is_bundled_name

    return str(bundled_rig_path(source) if is_bundled_name(source) else Path(source).resolve())


# -- simulate ----------------------------------------------------------------------------

def _add_simulate(sub):
    sim = sub.add_parser(
        "simulate", help="simulate the full model (2.10)-(2.12)",
        description="Simulate the full model and print its summary. Parameters not given "
        "come from --preset (default: fig11).",
    )
    _add_param_options(sim)
    field = _add_field_options(sim)
    field.add_argument("--rig-top-drive", action="store_true",
                       help="turn the string by the rig's [top_drive] (its controller and "
                            "gains, docs/control.md; at the top of its [string] when it has "
                            "one) instead of the paper's stiff drive")
    run = sim.add_argument_group("the run")
    run.add_argument("--t-end", type=float,
                     help="end time tau (default: 100, or no limit with --revolutions)")
    run.add_argument("--duration", metavar="TIME|REVS",
                     help="how long to drill, with its unit: 60s, 2min, 1h (needs --rig) or "
                          "300rev; instead of --t-end and --revolutions")
    run.add_argument("--revolutions", type=float,
                     help="run until the bit has turned this many revolutions (and stop at "
                          "--t-end only if that is given too)")
    step = run.add_mutually_exclusive_group()
    step.add_argument("--tol", type=float,
                      help="relative accuracy of the summary values; the step is chosen for "
                           "it (default: 1e-4, see docs/numerics.md)")
    step.add_argument("--dt", type=float,
                      help="a fixed step instead of a tolerance (no error estimate)")
    run.add_argument("--dphi0", type=float,
                     help="initial rotary kick phi'(0) (default 1e-3 omega0)")
    run.add_argument("--state0", type=float, nargs=4, metavar=("U", "DU", "PHI", "DPHI"),
                     help="full initial state; overrides --dphi0")
    run.add_argument("--record-every", type=int, default=1,
                     help="keep one sample every this many steps (default: %(default)s)")
    run.add_argument("--time-limit", type=float, default=DEFAULT_TIME_LIMIT, metavar="SECONDS",
                     help="refuse a run estimated to take longer (default: %(default)g s; "
                          "inf: no limit)")
    out = sim.add_argument_group("output")
    out.add_argument("--json", action="store_true",
                     help="print summary() and parameters as JSON")
    out.add_argument("--plot", metavar="FILE",
                     help="save a plot of u', phi' and the delay against time to FILE "
                          "(.png, .pdf, .svg, ...; in an existing folder)")
    out.add_argument("--out", metavar="FILE",
                     help="write the time series to FILE.nc (netCDF with the parameters, the "
                          "summary and the events; needs xarray) or FILE.csv (one column per "
                          "quantity, units in the header)")


def _rig_top_drive(args, rig):
    """The :class:`~drillsim.TopDrive` of ``--rig-top-drive`` (None without it), checked
    before the run."""
    if not args.rig_top_drive:
        return None
    if rig is None:
        raise ValueError("--rig-top-drive turns the string by a rig file's [top_drive]: give "
                         "--rig FILE.toml with one")
    if rig.top_drive is None:
        raise ValueError(f"--rig-top-drive: the rig {rig.name or args.rig!r} has no "
                         "[top_drive] table (docs/control.md says what it holds)")
    return rig.top_drive.model(rig)


def _plot_suffixes():
    from matplotlib.figure import Figure

    return tuple(f".{s}" for s in Figure().canvas.get_supported_filetypes())


def _simulate_outputs(args):
    """``--plot`` and ``--out`` checked before the run: ``(plot, out)`` paths or None."""
    plot = (V.output_file("--plot", args.plot, suffixes=_plot_suffixes())
            if args.plot is not None else None)
    out = (V.output_file("--out", args.out, suffixes=_RUN_OUT)
           if args.out is not None else None)
    if out is not None and out.suffix.lower() == ".nc":
        try:
            import xarray  # noqa: F401
        except ImportError:
            raise ValueError(f"--out {str(out)!r}: netCDF needs xarray (pip install "
                             "'drillsim[xarray]'); or write --out with a .csv name") from None
    return plot, out


def _simulate(args):
    from .model import simulate

    params, rig, point = _simulate_params(args)
    plot, out = _simulate_outputs(args)
    t_end, revolutions = args.t_end, args.revolutions
    if args.duration is not None:
        from .field.run import parse_duration

        if t_end is not None or revolutions is not None:
            raise ValueError("--duration sets the run's length: give it, or --t-end and "
                             "--revolutions, not both")
        length = parse_duration(params, args.duration, "--duration")
        t_end, revolutions = length.get("t_end"), length.get("revolutions")
    if t_end is None and revolutions is None:
        t_end = 100.0
    top_drive = _rig_top_drive(args, rig)
    string = None
    if rig is not None and rig.string_model is not None:       # the rig's [string] table
        from .string.system import StringSystem

        string = StringSystem.of_rig(rig)
    if rig is not None:           # the options checked: a point far outside is said, and run
        from .field.operating import far_outside

        for message in far_outside(rig, rpm=point[0], wob_kn=point[1], names=("--rpm", "--wob")):
            print(f"drillsim: warning: {message}", file=sys.stderr)
    result = simulate(params, t_end, dt=args.dt, tol=args.tol, dphi0=args.dphi0,
                      state0=args.state0, record_every=args.record_every,
                      revolutions=revolutions, time_limit=args.time_limit, string=string,
                      top_drive=top_drive)
    for option, path in (("--plot", plot), ("--out", out)):
        if path is not None and result.t.size < 2:
            raise ValueError(f"{option}: nothing to {'plot' if option == '--plot' else 'write'}, "
                             "the run has fewer than two samples (a bit that does not drill)")
    summary = result.summary()
    reached = _revolutions(result)
    field = result.to_physical().summary if rig is not None else None
    readings = None
    if field is not None:
        from .field.instruments import TopReadings

        readings = TopReadings.of(result)      # what the rig floor reads, in field units too
    if args.json:
        document = {"params": params.as_dict(), "dt": result.dt, "status": result.status,
                    "message": result.message, "t_final": result.t_final,
                    "revolutions": reached, "summary": summary}
        if rig is not None:
            document["rig"] = {"file": _rig_file(args.rig), "name": rig.name,
                               "rpm": point[0], "wob_kn": point[1]}
            document["field"] = None if field is None else field.as_dict()
            if readings is not None:
                document["field"].update(readings.as_dict())
            if string is not None:
                document["string"] = _describe_run_string(string, top_drive)
            if top_drive is not None:
                document["top_drive"] = rig.top_drive.text()
            if field is not None and args.units != "si":
                converted = {**field.converted(args.units),
                             **(readings.converted(args.units) if readings else {})}
                document["field_" + args.units] = {
                    k: {"value": v, "unit": u} for k, (v, u) in converted.items()}
        print(json.dumps(_json_safe(document), indent=2))
    else:
        print(f"drillsim: {params}")
        if rig is not None:
            from .units import to_display

            wob, unit = to_display("force", point[1], args.units, "kN")
            print(f"  rig {rig.name!r} at {point[0]:g} rpm and {wob:.6g} {unit}")
            if string is not None:
                line = string.axial
                axially = ("" if line is None else
                           f"; its axial line {line.reduction.chain.elements} elements, "
                           f"{line.modes} modes kept")
                print(f"  on its [string]: {string.reduction.chain.elements} elements, "
                      f"{string.modes} modes kept{axially} (docs/string.md)")
            if top_drive is not None:
                print(f"  turned by its [top_drive]: {rig.top_drive.text()}")
        print(f"  dt = {result.dt:.6g}, {summary['steps']} steps, {summary['events']} mode "
              f"switches; {result.message}")
        est = result.error_estimate
        if est is not None:
            print(f"  error estimate {est.value:.2g} of {est.worst} (tol {est.tol:g})"
                  + ("" if est.met else f"; not met: {est.note}"))
        line = f"  {'revolutions':25s} {reached:.6g}"
        if revolutions is not None:
            line += f" of {revolutions:g} asked"
            if reached < revolutions * (1 - 1e-9) and result.status == Status.FINISHED:
                line += f" (stopped at --t-end {t_end:g})"
        print(line)
        for key in ("std_dphi", "rms_dphi", "mean_lambda_n_g", "axial_stick_fraction",
                    "torsional_stick_fraction", "t_bounce"):
            if summary.get(key) is not None:
                print(f"  {key:25s} {summary[key]:.6g}{_SUMMARY_NOTES.get(key, '')}")
        if field is not None:
            print(f"  in field units, over {field.duration_s:.4g} s:")
            converted = field.converted(args.units)
            for text, key in _FIELD_LINES:
                value, unit = converted.get(key, (getattr(field, key), ""))
                print(f"  {text:25s} {value:.4g} {unit}".rstrip())
            if readings is not None:
                converted = readings.converted(args.units)
                for text, key in _TOP_LINES:
                    if key in converted:
                        print(f"  {text:25s} {converted[key][0]:.4g} {converted[key][1]}")
            if field.notes():
                print(f"  {'note':25s} {field.notes()}")
    written = _write_run(result, plot, out, units=args.units if rig is not None else None)
    for path in written:
        print(f"wrote {path}", file=sys.stderr if args.json else sys.stdout)
    return 0 if result.success else 1


def _describe_run_string(string, top_drive):
    """The JSON ``string`` block: the string the run integrates, its top held (the stiff
    drive) or turned by the rig's controlled top drive (the driven string, as
    :func:`drillsim.simulate` builds it)."""
    from .string.driven import DrivenString
    from .string.maps import describe_driven_string, describe_string

    if top_drive is None or top_drive.is_stiff:
        return {**describe_string(string), "top": "stiff"}
    return describe_driven_string(DrivenString.of(string, top_drive))


_RUN_OUT = (".nc", ".csv")
#: The field summary lines of ``simulate`` (text, FieldResults field, unit).
_FIELD_LINES = (("rate of penetration", "rop_m_per_h"), ("bit speed (mean)", "bit_speed_rpm"),
                ("depth of cut (per rev)", "depth_of_cut_mm"),
                ("weight on bit (mean)", "mean_wob_kn"),
                ("torque on bit (mean)", "mean_torque_kn_m"), ("MSE", "mse_mpa"),
                ("stick-slip severity", "severity"))
#: The readings at the top of the string (TopReadings) ``simulate`` prints after them.
_TOP_LINES = (("surface torque (least)", "min_surface_torque_kn_m"),
              ("surface torque (largest)", "max_surface_torque_kn_m"),
              ("top drive speed (least)", "min_top_speed_rpm"),
              ("top drive speed (largest)", "max_top_speed_rpm"),
              ("motor power (mean)", "mean_motor_power_kw"))


def _json_safe(value):
    """``value`` with every non-finite float as None (JSON has no inf or NaN)."""
    if isinstance(value, dict):
        return {k: _json_safe(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [_json_safe(v) for v in value]
    if isinstance(value, float) and not math.isfinite(value):
        return None
    return value


def _write_run(result, plot, out, units=None):
    """Write ``--plot`` (in field units of the system ``units`` with a rig: envelopes and a
    zoom on the end, :func:`drillsim.field.plot.plot_field_run`) and ``--out`` (its netCDF
    attributes hold the summary in ``units`` too: :meth:`~drillsim.field.FieldResults.attributes`;
    each complete or not at all); returns the paths."""
    written = []
    if plot is not None:
        if units is None:
            result.plot().savefig(plot, dpi=130)
        else:
            from .field.plot import plot_field_run

            plot_field_run(result, units).savefig(plot, dpi=130)
        written.append(plot.resolve())
    if out is not None:
        if out.suffix.lower() == ".nc":
            tmp = out.with_name(f".tmp-{os.getpid()}-{out.name}")
            try:
                ds = result.to_xarray()
                if units not in (None, "si"):      # the summary in --units too
                    ds.attrs.update(result.to_physical().summary.attributes(units))
                ds.to_netcdf(tmp)
                os.replace(tmp, out)
            finally:
                tmp.unlink(missing_ok=True)
        else:
            from .export import write_csv

            write_csv(result, out)
        written.append(out.resolve())
    return written


def _revolutions(result):
    """Bit revolutions done by a run: ``(omega0 t + phi) / (2 pi)`` at its end."""
    theta = result.params.omega0 * result.t_final + result.final_state[2]
    return theta / (2.0 * math.pi)


# -- sweep -------------------------------------------------------------------------------

def _add_sweep(sub):
    sw = sub.add_parser(
        "sweep", help="a stability map: the full model on a grid of parameters",
        description="Run the full model on every cell of a parameter grid, classify the axial "
        "and torsional regimes (docs/maps.md) and write the map. The grid is given by the "
        "parameter options (an axis: START:STOP:NUM or V1,V2,...) and/or a TOML file "
        "(--config); options given on the command line win over the file.",
        epilog="Example: drillsim sweep --preset fig06 --W0 0.1:10:100 --lam 0.1:10:100 "
        "--store fig06.store --out fig06.nc --plot fig06.png",
    )
    sw.add_argument("--config", metavar="FILE.toml",
                    help="a TOML file with the sweep (keys: preset, params, axes, starts, "
                         "revolutions, transient, dt, chunk_size, workers, max_cells, store, "
                         "out, plot, quantity; see docs/maps.md); its paths are relative to "
                         "its folder")
    _add_param_options(sw, sweep=True)
    drive = sw.add_argument_group(
        "top drive", "The drive at the top of the string (docs/control.md); without "
        "--top-drive the paper's stiff drive. Its groups take one value or an axis, as the "
        "parameters do.")
    drive.add_argument("--top-drive", choices=_sweep_controllers(), metavar="CONTROLLER",
                       help="pi (needs --inertia, --kp, --ki), soft_torque (--inertia: its "
                            "gains are the tuning) or torque_feedback (--inertia, --kp: kt is "
                            "the tuning's)")
    for name in DRIVE_GROUPS:
        option = name.replace("_", "-")
        drive.add_argument(f"--{option}", dest=name, type=_axis_spec(option),
                           metavar="VALUE|AXIS", help=_DRIVE_HELP[name])
    run = sw.add_argument_group("the sweep")
    run.add_argument("--revolutions", type=float, metavar="N",
                     help="bit revolutions per cell (default 300)")
    run.add_argument("--transient", type=float, metavar="N",
                     help="revolutions discarded before the measured window (default "
                          "revolutions/6)")
    run.add_argument("--dt", type=float,
                     help="integrator step of every cell (default: the map step, docs/maps.md)")
    run.add_argument("--start", action="append", metavar="NAME=KICK",
                     help="run every point from this named start, KICK = dphi0/omega0 "
                          "(e.g. nearly_stopped=-0.95); repeat for several; adds a start "
                          "dimension (the default start is near_equilibrium=1e-3)")
    run.add_argument("--chunk-size", type=int, metavar="N",
                     help="cells per chunk (default: from the grid)")
    run.add_argument("--workers", type=int, metavar="N",
                     help="processes (default: every usable core; 1: in this process)")
    run.add_argument("--store", metavar="DIR",
                     help="keep finished chunks in DIR and resume from it")
    run.add_argument("--max-cells", type=int, metavar="N",
                     help="the largest grid run (default 1000000); a larger one is refused "
                          "before its set-up")
    out = sw.add_argument_group("output")
    out.add_argument("--out", metavar="FILE",
                     help="write the result: FILE.nc (netCDF, needs xarray; otherwise a "
                          ".npz is written instead, and said so) or FILE.npz")
    out.add_argument("--plot", metavar="FILE", help="draw the map to FILE (.png, .pdf, ...)")
    out.add_argument("--quantity", metavar="NAME",
                     help="what --plot draws: axial_regime (default), torsional_regime or a "
                          "figure (std_dphi, t_bounce, ...)")
    out.add_argument("--json", action="store_true", help="print the counts and files as JSON")
    out.add_argument("--quiet", action="store_true", help="no progress")


_CONFIG_KEYS = ("preset", "params", "axes", "starts", "top_drive", "revolutions", "transient",
                "dt", "chunk_size", "workers", "store", "out", "plot", "quantity", "max_cells")


def _read_config(path):
    """The sweep's TOML file as a dict (keys checked; paths made relative to its folder)."""
    from ._untrusted import loads_toml, read_text

    path = V.input_file("--config", path)
    try:
        config = loads_toml(read_text(path))
    except ValueError as exc:
        raise ValueError(f"--config {str(path)!r}: {exc}") from None
    unknown = sorted(set(config) - set(_CONFIG_KEYS))
    if unknown:
        raise ValueError(f"--config {str(path)!r}: unknown key(s) {', '.join(unknown)}; valid: "
                         f"{', '.join(_CONFIG_KEYS)}")
    valid = {"params": GROUPS, "axes": GROUPS + DRIVE_GROUPS,
             "top_drive": ("controller",) + DRIVE_GROUPS}
    for table in ("params", "axes", "starts", "top_drive"):
        if not isinstance(config.get(table, {}), dict):
            raise ValueError(f"--config {str(path)!r}: [{table}] must be a table")
        bad = sorted(set(config.get(table, {})) - set(valid[table])) if table in valid else []
        if bad:
            raise ValueError(f"--config {str(path)!r}: unknown key(s) in [{table}]: "
                             f"{', '.join(bad)}; valid: {', '.join(valid[table])}")
    for key in ("store", "out", "plot"):
        if key in config:
            if not isinstance(config[key], str):
                raise ValueError(f"--config {str(path)!r}: {key} must be a path string")
            config[key] = str(path.parent / config[key])
    axes = {}
    for name, spec in config.get("axes", {}).items():
        if isinstance(spec, dict):
            keys = {"start", "stop", "num"}
            if set(spec) != keys:
                raise ValueError(f"--config: axes.{name} needs the keys start, stop, num")
            axes[name] = _linspace(name, spec["start"], spec["stop"], spec["num"])
        elif isinstance(spec, str):
            axes[name] = _parse_axis(name, spec)
        elif isinstance(spec, list):
            axes[name] = spec
        else:
            raise ValueError(f"--config: axes.{name} must be a list, \"START:STOP:NUM\" or "
                             f"{{start, stop, num}}, got {spec!r}")
        if not isinstance(axes[name], list):
            raise ValueError(f"--config: axes.{name} = {spec!r} is one value, not an axis; put "
                             "it in [params]")
    config["axes"] = axes
    return config


def _sweep_settings(args):
    """Everything the sweep command needs, from the config file and the options."""
    config = _read_config(args.config) if args.config is not None else {}
    fixed = dict(config.get("params", {}))
    axes = dict(config.get("axes", {}))
    drive = dict(config.get("top_drive", {}))
    controller = args.top_drive or drive.pop("controller", None)
    drive.pop("controller", None)
    # the options' order on the command line is the order of the result's dimensions
    given = sorted((n for n in GROUPS + DRIVE_GROUPS if getattr(args, n) is not None),
                   key=lambda n: _position(args.argv, f"--{n.replace('_', '-')}"))
    for name in given:
        value = getattr(args, name)
        fixed.pop(name, None)
        drive.pop(name, None)
        axes.pop(name, None)
        (axes if isinstance(value, list) else drive if name in DRIVE_GROUPS
         else fixed)[name] = value
    if not axes:
        raise ValueError("give at least one parameter to sweep over, e.g. --W0 0.1:10:100 or "
                         "--lam 1,2,3 (or an [axes] table in --config)")
    both = sorted(set(fixed) & set(axes))
    if both:
        raise ValueError(f"{', '.join(both)}: both fixed and swept")
    starts = dict(config.get("starts", {}))
    given_starts = set()     # the command line's win over the file's, but not over itself
    for item in args.start or ():
        name, sep, kick = item.partition("=")
        if name.strip() in given_starts:
            raise ValueError(f"--start: the start {name.strip()!r} is given twice")
        given_starts.add(name.strip())
        try:
            starts[name.strip()] = float(kick) if sep else None
        except ValueError:
            starts[name.strip()] = kick
        if not sep or not name.strip():
            raise ValueError(f"--start: expected NAME=KICK (KICK = dphi0/omega0), got {item!r}")
    pick = lambda key: getattr(args, key) if getattr(args, key) is not None \
        else config.get(key)  # noqa: E731
    settings = {
        "base": _base_params(args.preset or config.get("preset"), fixed),
        "top_drive": _sweep_top_drive(controller, drive, axes),
        "axes": axes,
        "starts": starts or None,
        "revolutions": pick("revolutions"),
        "transient": pick("transient"),
        "dt": pick("dt"),
        "chunk_size": getattr(args, "chunk_size") if args.chunk_size is not None
        else config.get("chunk_size"),
        "workers": pick("workers"),
        "max_cells": pick("max_cells"),
        "store": pick("store"),
        "out": pick("out"),
        "plot": pick("plot"),
        "quantity": pick("quantity") or "axial_regime",
    }
    return settings


def _sweep_controllers():
    """The controllers ``--top-drive`` takes: every one but the stiff drive (the default)."""
    from .control.top_drive import CONTROLLER_GROUPS

    return tuple(sorted(c for c in CONTROLLER_GROUPS if c != "stiff"))


def _sweep_top_drive(controller, fixed, axes):
    """The sweep's :class:`~drillsim.TopDrive` from ``--top-drive`` and its groups (an axis's
    first value stands in for its group: every cell replaces it); None without a drive."""
    from .control.top_drive import CONTROLLER_GROUPS, TopDrive, tuned_gains

    values = {**fixed, **{k: v[0] for k, v in axes.items() if k in DRIVE_GROUPS}}
    if controller is None:
        if values:
            first = next(iter(values)).replace("_", "-")
            raise ValueError(f"--{first}: the top drive's groups need --top-drive "
                             f"({', '.join(_sweep_controllers())}; docs/control.md)")
        return None
    V.choice("--top-drive", controller, _sweep_controllers())
    needs = CONTROLLER_GROUPS[controller][0]
    missing = [k for k in needs if k not in values]
    if missing:
        raise ValueError(f"--top-drive {controller} needs "
                         f"{', '.join('--' + k for k in needs)}; missing "
                         f"--{missing[0]}")
    tuned = [k for k in tuned_gains(controller) if k in values]
    if tuned:
        raise ValueError(f"--{tuned[0]}: --top-drive {controller} sets it by its tuning "
                         "(docs/control.md); for gains of your own give --top-drive pi")
    limit = values.get("torque_limit", math.inf)
    if controller == "pi":
        return TopDrive.pi(values["inertia"], values["kp"], values["ki"],
                           kt=values.get("kt", 0.0), torque_limit=limit)
    if controller == "soft_torque":
        return TopDrive.soft_torque(values["inertia"], torque_limit=limit)
    return TopDrive.torque_feedback(values["inertia"], values["kp"], ki=values.get("ki", 0.0),
                                    torque_limit=limit)


def _drive_line(description, dims):
    """The sweep's top drive (its ``attrs["top_drive"]``) in one line: its fixed groups, and
    the gains its tuning sets in each cell where what they come from is swept."""
    from .control.top_drive import tuned_gains

    controller = description["controller"]
    tuned = tuned_gains(controller)
    per_cell = [k for k in tuned if any(d in DRIVE_GROUPS for d in dims)]
    shown = [f"{k} {v:g}" for k, v in description.items()
             if k != "controller" and v is not None and k not in dims and k not in per_cell]
    if per_cell:
        shown.append(f"{', '.join(per_cell)} tuned in each cell")
    return f"{controller}: " + ", ".join(shown)


def _position(argv, option):
    """Where ``option`` (or ``option=...``) first appears in ``argv``."""
    for i, word in enumerate(argv):
        if word == option or word.startswith(option + "="):
            return i
    return len(argv)


def _check_outputs(settings):
    """Validate every output path and the plotted quantity before any work."""
    from .sweeps import FIELDS, TEXT_FIELDS

    if settings["out"] is not None:
        settings["out"] = V.output_file("--out", settings["out"], suffixes=_SWEEP_OUT)
    if settings["plot"] is not None:
        settings["plot"] = V.output_file("--plot", settings["plot"], suffixes=_plot_suffixes())
        swept = len(settings["axes"])
        if swept > 2:
            raise ValueError(f"--plot draws a map of one or two swept parameters; {swept} are "
                             "swept (write --out and draw it with SweepResult.plot)")
    quantities = ("axial_regime", "torsional_regime") + tuple(
        k for k in FIELDS if k not in TEXT_FIELDS and k not in ("axial", "torsional", "status"))
    V.choice("--quantity", settings["quantity"], quantities)
    if settings["store"] is not None:
        settings["store"] = V.output_directory("--store", settings["store"])


def _sweep(args):
    from .sweeps import sweep

    s = _sweep_settings(args)
    _check_outputs(s)
    kwargs = {k: s[k] for k in ("transient", "dt", "chunk_size", "workers", "store",
                                "max_cells") if s[k] is not None}
    if s["revolutions"] is not None:
        kwargs["revolutions"] = s["revolutions"]
    result = sweep(s["base"], progress=not args.quiet, starts=s["starts"],
                   top_drive=s["top_drive"], **kwargs, **s["axes"])
    written = _write_sweep(result, s)
    counts = result.counts()
    failures = result.failures()
    if args.json:
        print(json.dumps({"dims": list(result.dims), "shape": list(result.shape),
                          "counts": counts, "failed": len(failures), "files": written,
                          "top_drive": result.attrs.get("top_drive"),
                          "stats": result.stats}, indent=2))
    else:
        print(f"drillsim sweep: {' x '.join(f'{len(result.coords[d])} {d}' for d in result.dims)}"
              f" = {result.size} cells ({result.stats['cells_computed']} computed, "
              f"{result.stats['cells_loaded']} from the store)")
        if s["top_drive"] is not None:
            print(f"  top drive  {_drive_line(result.attrs['top_drive'], result.dims)}")
        for kind in ("axial", "torsional"):
            present = ", ".join(f"{r} {c}" for r, c in counts[kind].items() if c)
            print(f"  {kind:10s} {present}")
        if failures:
            print(f"  {len(failures)} cell(s) failed, e.g. {failures[0]['params']}: "
                  f"{failures[0]['error']}")
        for path in written:
            print(f"wrote {path}")
    return 0


def _write_sweep(result, settings):
    """Write ``--out`` and ``--plot``; returns the paths written."""
    written = []
    out = settings["out"]
    if out is not None:
        if out.suffix.lower() == ".nc":
            written.append(_write_netcdf(result, out))
        else:
            written.append(str(Path(result.save(out)).resolve()))
    plot = settings["plot"]
    if plot is not None:
        from matplotlib.figure import Figure

        panels = list(result.starts) if result.starts else [None]
        fig = Figure(figsize=(6.0 * len(panels), 4.5), layout="constrained")
        for ax, start in zip(fig.subplots(1, len(panels), squeeze=False)[0], panels):
            result.plot(settings["quantity"], ax=ax, **({"start": start} if start else {}))
            if start:
                ax.set_title(f"start: {start} (dphi0/omega0 = {result.starts[start]:g})")
        fig.savefig(plot, dpi=130)
        written.append(str(plot.resolve()))
    return written


def _write_netcdf(result, out):
    """``result`` to netCDF through xarray, atomically; a ``.npz`` (said so) without xarray."""
    try:
        import xarray  # noqa: F401
    except ImportError:
        fallback = out.with_suffix(".npz")
        print(f"drillsim: xarray is not installed (pip install 'drillsim[xarray]'), so no "
              f"netCDF: writing {fallback.name} instead", file=sys.stderr)
        return str(Path(result.save(fallback)).resolve())
    tmp = out.with_name(f".tmp-{os.getpid()}-{out.name}")
    try:
        result.to_xarray().to_netcdf(tmp)
    except ValueError as exc:         # xarray without a netCDF engine
        fallback = out.with_suffix(".npz")
        print(f"drillsim: cannot write netCDF ({exc}); writing {fallback.name} instead",
              file=sys.stderr)
        tmp.unlink(missing_ok=True)
        return str(Path(result.save(fallback)).resolve())
    os.replace(tmp, out)
    return str(out.resolve())


# -- figures -----------------------------------------------------------------------------

def _add_figures(sub):
    figs = sub.add_parser(
        "figures", help="regenerate the paper's figures and an HTML gallery",
        description="Compute and draw every figure of the paper that drillsim reproduces, "
        "and write DIR/index.html with each figure beside the paper's caption and a verdict.",
    )
    figs.add_argument("--out", default="figures",
                      help="output directory, created if needed (default: %(default)s)")
    figs.add_argument("--quick", action="store_true", help="coarse resolutions (a few minutes)")
    figs.add_argument("--only", type=_figure_list, metavar="N,M,...",
                      help="only these figures: numbers of the paper's (e.g. 6,11) and keys of "
                           "the entries beyond the paper (e.g. operating-map)")
    figs.add_argument("--format", choices=("png", "svg", "pdf"), default="png",
                      help="picture format (default: %(default)s; a PDF comes with a PNG for "
                           "the page)")
    figs.add_argument("--docs", metavar="ADDRESS",
                      help="where the cards link to the docs: a URL, or the directory of a "
                           "built site (linked relatively; default: $DRILLSIM_DOCS_URL, or "
                           "docs/_build/html of a source checkout)")
    figs.add_argument("--redraw", action="store_true",
                      help="redraw from the data of a previous build in --out (DIR/data), "
                           "without computing")
    figs.add_argument("--workers", type=int, metavar="N",
                      help="processes computing the figures (default: every usable core; 1: "
                           "in this process)")


_FIGURE_KEY = re.compile(r"^[a-z0-9][a-z0-9-]*$")


def _figure_list(text):
    """argparse type: figure numbers and gallery keys, ``6,11,operating-map``."""
    parts = [part.strip() for part in text.split(",") if part.strip()]
    if not parts or not all(_FIGURE_KEY.match(part) for part in parts):
        raise argparse.ArgumentTypeError(f"expected figure numbers or keys like "
                                         f"6,11,operating-map; got {text!r}")
    return [int(part) if part.isdigit() else part for part in parts]


def _figures(args):
    from .figures import gallery
    from .gallery import build_gallery, docs_address

    out = V.output_directory("--out", args.out)
    if args.workers is not None:
        V.integer("--workers", args.workers, ge=1)
    if args.only is not None:
        entries = gallery()
        known = {e.number for e in entries if e.number is not None} | {e.key for e in entries}
        unknown = [w for w in dict.fromkeys(args.only) if w not in known]
        if unknown:
            raise ValueError(f"--only: no figure {', '.join(map(str, unknown))} in the gallery; "
                             "available: " + ", ".join(str(e.number) if e.number is not None
                                                       else e.key for e in entries))
    try:
        out.mkdir(parents=True, exist_ok=True)
    except OSError as exc:     # e.g. under /proc, which says it is writable
        raise ValueError(f"--out {str(out)!r}: cannot create the directory "
                         f"({exc.strerror})") from None
    docs = docs_address(args.docs, out)       # a directory without a site: refused here
    failed = build_gallery(out, quick=args.quick, only=args.only, log=sys.stdout,
                           fmt=args.format, redraw=args.redraw, docs=docs, workers=args.workers)
    if failed:
        print(f"drillsim: {failed} figure(s) failed; see the gallery for the tracebacks",
              file=sys.stderr)
    return 1 if failed else 0


# -- advise ------------------------------------------------------------------------------

def _add_advise(sub):
    adv = sub.add_parser(
        "advise", help="operating map, recommendation and report for a rig file",
        description="Map a rig's [operating] ranges of RPM and WOB (every point from two "
        "starts), recommend the fastest points without bouncing and within a stick-slip "
        "severity limit, tabulate how design changes move them, and write a one-page report "
        "(report.md, operating-map.png, operating-map.nc) into --out.",
    )
    adv.add_argument("rig", help="a rig file (TOML; see docs/drillers.md), or the name of a "
                     "rig that comes with drillsim (drillsim.field.bundled_rigs())")
    adv.add_argument("--severity", type=float, metavar="LIMIT",
                     help="largest stick-slip severity (max-min)/(2 mean) of the bit speed "
                          "allowed (default: the rig's [limits] severity, else 0.5)")
    adv.add_argument("--units", choices=("si", "imperial"), default="si",
                     help="units of the report and the picture: si (kN, kN m, m/h, MPa) or "
                          "imperial (klbf, ft lbf, ft/h, psi); default %(default)s")
    adv.add_argument("--out", default="advice", metavar="DIR",
                     help="output directory, created if needed (default: %(default)s)")
    adv.add_argument("--quick", action="store_true",
                     help="coarse maps, much faster, not the final numbers")
    adv.add_argument("--workers", type=int, help="processes (default: every usable core)")
    adv.add_argument("--quiet", action="store_true", help="no progress")
    adv.add_argument("--no-tuning", action="store_true",
                     help="skip the second map with the soft-torque tuning of the rig's "
                          "[top_drive] (made when the rig has one with an inertia)")


def _advise(args):
    from .advise import advise, write_report
    from .advise.report import HTML_NAME, IMAGE_NAME, MAP_NAME
    from .field import load_rig

    out = V.output_directory("--out", args.out)
    from .units import to_display

    limit = None if args.severity is None else V.real("--severity", args.severity, gt=0)
    rig = load_rig(_rig_source("rig", args.rig))
    advice = advise(rig, severity_limit=limit, quick=args.quick, workers=args.workers,
                    progress=not args.quiet, tuning=not args.no_tuning)
    path = write_report(advice, out, units=args.units)
    best = advice.recommendation.best
    if best:
        wob, w_unit = to_display("force", best.wob_kn, args.units, "kN")
        rop, r_unit = to_display("axial_speed", best.rop_m_per_h, args.units, "m/h")
    print(f"drillsim advise: {rig.name or args.rig}: " + (
        f"fastest safe point {best.rpm:.0f} RPM, {wob:.1f} {w_unit}, {rop:.1f} {r_unit}"
        if best else "no point is safe from every start (the report says what each start "
                     "allows)"))
    if advice.tuning is not None:
        tuned, stiff = advice.tuning["recommendation"], advice.recommendation
        best = tuned.best
        print(f"with the soft-torque tuning of the top drive "
              f"({advice.tuning['top_drive'].text()}): safe from every start "
              f"{100 * tuned.safe_share:.0f} % of the map (stiff drive: "
              f"{100 * stiff.safe_share:.0f} %); "
              + (f"fastest safe point {best.rpm:.0f} RPM, "
                 f"{to_display('force', best.wob_kn, args.units, 'kN')[0]:.1f} "
                 f"{to_display('force', 1.0, args.units, 'kN')[1]}, "
                 f"{to_display('axial_speed', best.rop_m_per_h, args.units, 'm/h')[0]:.1f} "
                 f"{to_display('axial_speed', 1.0, args.units, 'm/h')[1]}"
                 if best else "no point safe from every start"))
    print(f"wrote {path} (with {HTML_NAME}, {IMAGE_NAME} and {MAP_NAME} beside it)")
    return 0


# -- entry point -------------------------------------------------------------------------

def _build_parser():
    parser = _Parser(prog="drillsim",
                     description="Coupled axial-torsional drill-bit dynamics (Germay et al. "
                                 "2009).")
    parser.add_argument("--version", action="version", version=f"drillsim {__version__}")
    sub = parser.add_subparsers(dest="command", required=True, metavar="COMMAND")
    _add_simulate(sub)
    _add_sweep(sub)
    _add_figures(sub)
    _add_advise(sub)
    parser.commands = sub.choices
    return parser


def main(argv: Sequence[str] | None = None) -> int:
    """Entry point of the ``drillsim`` command; returns the exit status.

    0: done; 1: the run (or a figure) failed; 2: a user error, reported as one
    line on stderr before anything was written; 130: interrupted.
    """
    parser = _build_parser()
    argv = list(sys.argv[1:] if argv is None else argv)
    args, unknown = parser.parse_known_args(argv)
    if unknown:     # named against the options of the level they were given at
        before = argv.index(unknown[0]) < argv.index(args.command)
        owner = parser if before else parser.commands[args.command]
        owner.error(f"unrecognized arguments: {' '.join(unknown)}")
    args.argv = argv
    commands = {"simulate": _simulate, "sweep": _sweep, "figures": _figures,
                "advise": _advise}
    try:
        return commands[args.command](args)
    except ValueError as exc:
        print(f"drillsim: error: {_one_line(exc)}", file=sys.stderr)
        return 2
    except OSError as exc:
        print(f"drillsim: error: {_one_line(exc)}", file=sys.stderr)
        return 1
    except RuntimeError as exc:
        from .sweeps.engine import NoCellResult

        if not isinstance(exc, NoCellResult):
            raise
        # a map (sweep, advise) whose every cell failed: the first one's reason, one line
        print(f"drillsim: error: {_one_line(exc)}", file=sys.stderr)
        return 1
    except KeyboardInterrupt:
        print("drillsim: interrupted" + ("; the store keeps the finished chunks"
                                         if getattr(args, "store", None) else ""),
              file=sys.stderr)
        return 130


def _one_line(exc):
    return " ".join(str(exc).split())
