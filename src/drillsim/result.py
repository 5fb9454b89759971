"""The result of a simulation: sampled arrays, events, status and summary figures."""

from __future__ import annotations

import math

import numpy as np

from . import kernel as K

__all__ = ["SimulationResult"]


class SimulationResult:
    """One trajectory of the drill-bit model.

    Attributes
    ----------
    params : Params
        The parameters simulated.
    dt : float
        Nominal step of the fixed grid.
    t, u, du, phi, dphi : ndarray, shape (m,)
        Samples on the grid (every ``record_every`` steps; the initial and the final
        state are always included): time ``tau``, axial and angular deviations from
        nominal drilling and their rates (2.10)-(2.11).
    tau_n : ndarray, shape (m,)
        The state-dependent delay (2.12).
    g : ndarray, shape (m,)
        Lost share of the wearflat contact, ``g = 1 - c`` in [0, 1] (2.13), (2.16).
    delta : ndarray, shape (m,)
        Depth of cut of the bit (2.19).
    wob, torque : ndarray, shape (m,)
        Dimensionless weight on bit ``delta + lam c`` and torque on bit
        ``delta + beta lam c``.
    mode : ndarray of int, shape (m,)
        Mode at each sample, an index into :data:`MODE_NAMES`.
    events : list of (float, str)
        Mode switches ``(time, kind)``; kinds are ``axial_stick``, ``slip_down``,
        ``slip_up``, ``torsional_stick``, ``torsional_slip`` and ``bounce``.
    status : str
        ``finished``, ``bounced``, ``stopped``, ``not_drilling`` or ``failed``.
    message : str
        Human-readable explanation of the status.
    bounced : bool
        True when the run stopped on bit bouncing (the depth of cut reached 0).
    t_bounce : float or None
        The located bouncing time.
    """

    MODE_NAMES = K.MODE_NAMES

    def __init__(self, params, dt, t_start, status, message, rec, events, kernel_state,
                 model="full"):
        self.params = params
        self.dt = dt
        self.t_start = t_start
        self.model = model
        self.status = status
        self.message = message
        self.events = events
        names = ("t", "u", "du", "phi", "dphi", "tau_n", "g", "delta", "wob", "torque")
        for col, name in enumerate(names):
            setattr(self, name, np.ascontiguousarray(rec[:, col]))
        self.mode = rec[:, K.R_MODE].astype(np.int8)
        self._kernel_state = kernel_state

    # -- status ---------------------------------------------------------------
    @property
    def success(self) -> bool:
        """True unless the integration failed (bouncing is a result, not a failure)."""
        return self.status != "failed"

    @property
    def bounced(self) -> bool:
        return self.status == "bounced"

    @property
    def t_bounce(self):
        return self._kernel_state["fs"][K.F_TBOUNCE] if self.bounced else None

    @property
    def t_final(self) -> float:
        """Time at which the run ended."""
        return float(self._kernel_state["fs"][K.F_T])

    @property
    def final_state(self):
        """``(u, du, phi, dphi)`` at :attr:`t_final`."""
        return tuple(float(v) for v in self._kernel_state["y"][:4])

    def mode_names(self):
        """The recorded modes as strings (the reduced model: "turning" or "torsional_stick")."""
        names = K.MODE_NAMES
        if self.model == "reduced":
            names = ("turning",) + names[1:]
        return [names[m] for m in self.mode]

    # -- figures --------------------------------------------------------------
    def summary(self) -> dict:
        """Time averages over the run, computed by the integrator itself.

        The integrals are carried by the integrator through every step and
        every event, so they do not depend on ``record_every``.  A run that
        bounced averages over ``[t_start, t_bounce]`` (``averaged_until`` says so).

        Returns
        -------
        dict
            ``bounced``, ``t_bounce``, ``std_dphi`` -- the paper's
            ``(1/T) int phi'^2`` (a mean square, section 5.3), ``rms_dphi`` (its
            root), ``mean_lambda_n_g`` (``lambda_n <g>``), ``axial_stick_fraction``
            (share of time with ``X' = 0`` while turning), ``torsional_stick_fraction``
            (share of time with the bit stopped), ``steps``, ``events``,
            ``status``, ``message``, ``t_start``, ``averaged_until``.
        """
        ks = self._kernel_state
        fs, iss, y = ks["fs"], ks["iss"], ks["y"]
        T = fs[K.F_T] - self.t_start
        out = {
            "status": self.status,
            "message": self.message,
            "bounced": self.bounced,
            "t_bounce": None if self.t_bounce is None else float(self.t_bounce),
            "t_start": float(self.t_start),
            "averaged_until": float(fs[K.F_T]),
            "steps": int(iss[K.I_STEPS]),
            "events": len(self.events),
        }
        if T > 0:
            q2 = y[4] - ks["q0"][0]
            qg = y[5] - ks["q0"][1]
            out.update(
                std_dphi=float(q2 / T),
                rms_dphi=float(math.sqrt(max(q2, 0.0) / T)),
                mean_lambda_n_g=float(self.params.lam_n * qg / T),
                axial_stick_fraction=(None if self.model == "reduced" else
                                      float((fs[K.F_T_AXIAL_STICK] - ks["stick0"][0]) / T)),
                torsional_stick_fraction=float((fs[K.F_T_TORSIONAL_STICK] - ks["stick0"][1]) / T),
            )
        else:
            out.update(std_dphi=None, rms_dphi=None, mean_lambda_n_g=None,
                       axial_stick_fraction=None, torsional_stick_fraction=None)
        return out

    def continue_to(self, t_end=None, record_every=None, revolutions=None, stop_on=None):
        """Continue this run on the same grid; returns a new result.

        The new result covers ``[t_final, end]``: its arrays start at this
        run's last state and its summary averages over that interval only.

        Parameters
        ----------
        t_end : float, optional
            New end time (> :attr:`t_final`).
        record_every : int, optional
            Sampling of the continuation (default: as this run).
        revolutions : float, optional
            Stop when the bit has turned by ``2 pi revolutions`` more (the end
            time is then ``t_end`` or unbounded).
        stop_on : iterable of str, optional
            Event kinds that end the continuation (default: as this run).
        """
        from .model import continue_run

        return continue_run(self, t_end, record_every=record_every, revolutions=revolutions,
                            stop_on=stop_on)

    def __repr__(self):
        return (f"SimulationResult(status={self.status!r}, t=[{self.t_start:g}, "
                f"{self.t_final:g}], samples={self.t.size}, events={len(self.events)})")
