"""One cell of a sweep: the full-model run, cut into windows, and its record.

:func:`run_cell` runs ``transient`` revolutions, then the measured window of
``revolutions - transient`` in two halves of equal revolutions (each a
:meth:`~drillsim.result.SimulationResult.continue_to` of the previous run, so
the trajectory is one and the same), with ``record_every=0`` throughout: only
the integrator's running integrals and the events are used.  It returns one
record (a dict of scalars, the fields of :data:`FIELDS`) which
:mod:`drillsim.classify` has labelled.
"""

from __future__ import annotations

import math

import numpy as np

from ..control.top_drive import TopDrive
from ..events import Status
from ..model import simulate
from ..params import Params
from ..result import SimulationResult
from ..classify import (AXIAL_EVENT_KINDS, AXIAL_REGIMES, TORSIONAL_REGIMES, classify_axial,
                        classify_torsional, rms_ratio)
from ..string.system import StringSystem

__all__ = ["FIELDS", "TEXT_FIELDS", "STATUSES", "MAP_STRETCHED_STEP", "run_cell",
           "empty_columns", "finish_columns", "failed_record", "map_dt"]

#: Run statuses of a cell (their index is the stored code).  ``failed``: the cell gave
#: no result -- the integrator failed, the cell raised an exception, or the measured
#: window was empty; the field ``error`` says which.
STATUSES = ("finished", "bounced", "not_drilling", "failed")

NAN = float("nan")

#: Every per-cell field, name -> (dtype, fill value, description).
FIELDS = {
    "axial": ("i1", -1, "axial regime code, index into AXIAL_REGIMES"),
    "torsional": ("i1", -1, "torsional regime code, index into TORSIONAL_REGIMES"),
    "status": ("i1", -1, "status of the cell's last run, index into STATUSES"),
    "t_bounce": ("f8", NAN, "time of bit bouncing (NaN if none)"),
    "revolutions_reached": ("f8", NAN, "bit revolutions done when the run ended"),
    "t_final": ("f8", NAN, "time at which the run ended"),
    "std_dphi": ("f8", NAN, "(1/T) int phi'^2 over the window (mean square, section 5.3)"),
    "rms_dphi": ("f8", NAN, "sqrt(std_dphi)"),
    "mean_lambda_n_g": ("f8", NAN, "lambda_n <g> over the window"),
    "axial_stick_fraction": ("f8", NAN, "share of the window in axial stick"),
    "torsional_stick_fraction": ("f8", NAN, "share of the window with the bit stopped"),
    "rms_dphi_first": ("f8", NAN, "rms(phi') over the first half of the window"),
    "rms_dphi_second": ("f8", NAN, "rms(phi') over the second half of the window"),
    "rms_ratio": ("f8", NAN, "rms_dphi_second / rms_dphi_first"),
    "axial_events": ("i4", -1, "axial stick and contact-loss events in the window"),
    "torsional_sticks": ("i4", -1, "torsional stick events in the window"),
    "steps": ("i8", -1, "integrator steps of the whole cell"),
    "dt": ("f8", NAN, "the step used"),
    "mean_axial_speed": ("f8", NAN, "<X'> = v0 + <u'> over the window, the rate of penetration"),
    "mean_weight_on_bit": ("f8", NAN, "<delta + lam c> over the window, the weight on bit"),
    "mean_torque_on_bit": ("f8", NAN, "<delta + beta lam c> over the window, the torque on bit"),
    "mean_rotary_power": ("f8", NAN, "<(delta + beta lam c) Theta'> over the window, the rate of "
                                     "work of the torque on bit"),
    "mean_dphi": ("f8", NAN, "<phi'> over the window (the bit's mean speed is omega0 + it)"),
    "min_dphi": ("f8", NAN, "least phi' over the window (bit speed omega0 + phi')"),
    "max_dphi": ("f8", NAN, "largest phi' over the window"),
    "min_surface_torque": ("f8", NAN, "with a controlled top drive: the least surface torque "
                                      "C (Theta_top - Theta_bit) over the window, in units of C "
                                      "(docs/control.md); on a string, its top's torque "
                                      "(docs/string.md); NaN with the paper's drive"),
    "max_surface_torque": ("f8", NAN, "with a controlled top drive: the largest surface torque "
                                      "over the window; NaN with the paper's drive"),
    "error_estimate": ("f8", NAN, "with a tolerance: the largest relative error estimate of the "
                                  "window's values (drillsim.accuracy); NaN at a fixed step"),
    "error": ("U", "", "why the cell failed (the integrator's message, or the exception the "
                       "cell raised); empty otherwise"),
}

#: The text fields of :data:`FIELDS` (numpy unicode arrays; the others are numbers).
TEXT_FIELDS = tuple(name for name, (dtype, _, _) in FIELDS.items() if dtype == "U")

_AVERAGED = ("std_dphi", "mean_lambda_n_g", "axial_stick_fraction", "torsional_stick_fraction",
             "mean_axial_speed", "mean_weight_on_bit", "mean_torque_on_bit", "mean_rotary_power")
#: Extremes over the window: the least of the segments' minima, the largest of their maxima
#: (the surface torque's only with a controlled top drive).
_EXTREMES = (("min_dphi", min), ("max_dphi", max), ("min_surface_torque", min),
             ("max_surface_torque", max))


def empty_columns(n: int) -> dict:
    """Arrays of length ``n`` for every field, filled with the fill values.

    Text fields are object arrays while they are filled; :func:`finish_columns`
    turns them into unicode arrays.
    """
    return {name: np.full(n, fill, dtype=object if dtype == "U" else dtype)
            for name, (dtype, fill, _) in FIELDS.items()}


def finish_columns(columns: dict) -> dict:
    """The columns with their text fields as numpy unicode arrays (storable without pickle)."""
    return {name: (np.array([str(v) for v in values], dtype=str)
                   if name in TEXT_FIELDS else values)
            for name, values in columns.items()}


def failed_record(dt: float, message: str) -> dict:
    """The record of a cell that gave no result: status and axial regime ``failed``."""
    rec = {name: fill for name, (_, fill, _) in FIELDS.items()}
    rec.update(dt=float(dt), status=STATUSES.index("failed"),
               axial=AXIAL_REGIMES.index("failed"), torsional=TORSIONAL_REGIMES.index("none"),
               error=str(message))
    return rec


def _combine(summaries, angles):
    """The window's figures from its consecutive run segments.

    Time averages are weighted by the segments' durations, the extremes of ``phi'`` (and
    of the surface torque, where the segments have it) are the extremes of the segments'
    extremes, and ``mean_dphi`` is the angle ``phi``
    gained over the segments divided by their total duration.  ``angles`` holds
    ``(phi at the start, phi at the end)`` of each segment.
    """
    total = gained = 0.0
    acc = dict.fromkeys(_AVERAGED, 0.0)
    extremes = {key: [] for key, _ in _EXTREMES}
    for s, (phi_start, phi_end) in zip(summaries, angles):
        T = s["averaged_until"] - s["t_start"]
        if T <= 0 or s["std_dphi"] is None:
            continue
        total += T
        gained += phi_end - phi_start
        for key in _AVERAGED:
            acc[key] += s[key] * T
        for key in extremes:
            if s.get(key) is not None:
                extremes[key].append(s[key])
    if total <= 0:
        return dict.fromkeys(_AVERAGED + tuple(extremes) + ("mean_dphi",), NAN)
    out = {key: value / total for key, value in acc.items()}
    out.update({key: float(pick(extremes[key])) if extremes[key] else NAN
                for key, pick in _EXTREMES})
    out["mean_dphi"] = gained / total
    return out


def run_cell(params: Params, dt: float | None, revolutions: float, transient: float,
             dphi0: float | None = None, tol: float | None = None,
             top_drive: TopDrive | None = None,
             start: dict | SimulationResult | None = None,
             string: StringSystem | None = None) -> dict:
    """Simulate and classify one cell.

    Parameters
    ----------
    params : Params
        The cell's parameters.
    dt : float or None
        Step of the integrator; None with ``tol``.
    revolutions : float
        Total bit revolutions (docs/model.md's "N bit revolutions").
    transient : float
        Revolutions discarded before the measured window, ``0 <= transient < revolutions``.
    dphi0 : float, optional
        Initial rotary kick ``phi'(0)``, as in :func:`drillsim.simulate` (default
        ``1e-3 omega0``).
    tol : float, optional
        Instead of ``dt``: the step is chosen for this tolerance over the first segment
        (:mod:`drillsim.accuracy`), the companion runs follow the whole cell, and
        ``error_estimate`` is the largest estimate of the window's segments.
    top_drive : drillsim.TopDrive, optional
        The drive at the top of the string (:func:`drillsim.simulate`); with a controlled
        one the record holds the surface torque's extremes over the window.
    start : dict or SimulationResult, optional
        A start other than a kick: :func:`drillsim.simulate`'s ``state0``, ``history``
        and ``top_state0`` for the first segment (``dphi0`` is then ignored); or a
        finished run to continue (:meth:`~drillsim.result.SimulationResult.continue_to`:
        its top drive and its string's modes carried on as they are, which a start state
        cannot give; ``t_final`` and ``revolutions_reached`` then count from its start).
    string : drillsim.string.StringSystem, optional
        The string above the bit (:func:`drillsim.simulate`'s ``string=``, the stiff top);
        the record then holds its surface torque's extremes over the window.

    Returns
    -------
    dict
        One value per name of :data:`FIELDS`.  Averaged figures are over the
        measured window; for a run that bounced (or failed) they are over
        ``[0, t_end]`` of the whole run, as docs/model.md asks of bouncing runs.
        A window whose halves are shorter than one step (``transient`` within
        rounding of ``revolutions``) gives a ``failed`` record that says so.

    Raises
    ------
    Exception
        Whatever the simulation raises; :func:`drillsim.sweep` records such a cell
        as ``failed`` with the exception's text and goes on.
    """
    rec = {name: fill for name, (_, fill, _) in FIELDS.items()}
    rec["dt"] = NAN if dt is None else float(dt)
    if not params.drilling:
        rec.update(axial=AXIAL_REGIMES.index("not_drilling"),
                   torsional=TORSIONAL_REGIMES.index("none"),
                   status=STATUSES.index("not_drilling"), revolutions_reached=0.0, t_final=0.0,
                   axial_events=0, torsional_sticks=0, steps=0)
        return rec
    half = 0.5 * (revolutions - transient)
    segments = ([transient] if transient > 0 else []) + [half, half]
    n_transient = len(segments) - 2
    summaries, events, angles = [], [], []
    run = None
    estimates = []
    if isinstance(start, SimulationResult):
        run, start = start, None
    for revs in segments:
        run = (simulate(params, dt=dt, tol=tol, revolutions=revs, record_every=0, dphi0=dphi0,
                        top_drive=top_drive, string=string, **(start or {}))
               if run is None
               else run.continue_to(revolutions=revs, record_every=0))
        dt = run.dt
        rec["dt"] = dt
        estimates.append(None if run.error_estimate is None else run.error_estimate.value)
        summaries.append(run.summary())
        events.append(run.events)
        angles.append((float(run.phi[0]), float(run.phi[-1])))
        if run.status != Status.FINISHED:
            break
    status = run.status
    rec["status"] = STATUSES.index(status)
    rec["t_final"] = run.t_final
    theta = params.omega0 * run.t_final + run.final_state[2]
    rec["revolutions_reached"] = theta / (2.0 * math.pi)
    rec["steps"] = sum(s["steps"] for s in summaries)
    if status == Status.BOUNCED:
        rec["t_bounce"] = float(run.t_bounce)
    if status == Status.FAILED:
        rec["error"] = run.message
    complete = status == Status.FINISHED and len(summaries) == len(segments)
    if complete and any(s["std_dphi"] is None or s["averaged_until"] - s["t_start"] < dt
                        for s in summaries[n_transient:]):
        empty = failed_record(dt, f"the measured window is empty: transient = {transient!r} "
                                  f"leaves halves of {half:.3g} revolutions, shorter than one "
                                  "step of the integrator; use a smaller transient")
        empty.update({k: rec[k] for k in ("t_final", "revolutions_reached", "steps")})
        return empty
    window = summaries[n_transient:] if complete else summaries
    window_estimates = [e for e in (estimates[n_transient:] if complete else estimates)
                        if e is not None]
    if window_estimates:
        rec["error_estimate"] = max(window_estimates)
    window_angles = angles[n_transient:] if complete else angles
    window_events = [e for evs in events[n_transient:] for e in evs] if complete else \
        [e for evs in events for e in evs]
    figures = _combine(window, window_angles)
    rec.update(figures)
    rec["rms_dphi"] = math.sqrt(figures["std_dphi"]) if figures["std_dphi"] >= 0 else NAN
    rec["axial_events"] = sum(1 for _, k in window_events if k in AXIAL_EVENT_KINDS)
    rec["torsional_sticks"] = sum(1 for _, k in window_events if k == "torsional_stick")
    if complete:
        first, second = summaries[n_transient]["rms_dphi"], summaries[n_transient + 1]["rms_dphi"]
        rec["rms_dphi_first"], rec["rms_dphi_second"] = first, second
        rec["rms_ratio"] = rms_ratio(first, second)
    axial = classify_axial(drilling=True, status=status, window_events=window_events,
                           axial_stick_fraction=figures["axial_stick_fraction"],
                           mean_lambda_n_g=figures["mean_lambda_n_g"])
    torsional = classify_torsional(axial=axial, window_events=window_events,
                                   torsional_stick_fraction=figures["torsional_stick_fraction"],
                                   rms_first=rec["rms_dphi_first"] if complete else 0.0,
                                   rms_second=rec["rms_dphi_second"] if complete else 0.0)
    rec["axial"] = AXIAL_REGIMES.index(axial)
    rec["torsional"] = TORSIONAL_REGIMES.index(torsional)
    return rec


#: Stretched step ``dt sqrt(n psi)`` of the maps (drillsim's default is 0.05); see docs/maps.md.
MAP_STRETCHED_STEP = 0.15


def map_dt(params: Params) -> float:
    """The maps' step: ``MAP_STRETCHED_STEP / sqrt(n psi)``, at most ``tau_n0 / 20``."""
    return min(MAP_STRETCHED_STEP / params.sqrt_npsi, params.tau_n0 / 20.0)
