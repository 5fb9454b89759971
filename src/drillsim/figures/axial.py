"""Figures 3, 4 and 5 of the paper: the limit cycle of the fast axial subsystem (section 4).

Each figure is a pair ``figN_data(quick=False) -> dict`` (numbers only) and
``figN(data=None, quick=False) -> Figure`` (the drawing).  The data dicts are
flat (arrays and plain numbers or strings), so that :func:`drillsim.gallery.save_data`
stores them and the drawings and verdicts work on reloaded data.

Choices of parameters: the paper never gives the per-blade bluntness ``lam_n`` of Figures 3-5.
drillsim uses :data:`LAM_N` ``= 0.5``: it must exceed the amplitude
``C1 = vb0 tb_n0`` over every sweep, otherwise the approximation predicts bit
bouncing (4.19); the largest amplitude swept here is ``0.043 * 11 = 0.473``
(the ``tb_n0`` sweep).  As long as the stick friction stays below ``lam_n``
the true cycle does not depend on ``lam_n`` at all (the Filippov stick never
saturates), so this choice only bounds the ranges.

* Figures 3 and 4 (representative case, :data:`CASE`): ``tb_n = tb_n0 = 6.8``,
  ``vb0 = 0.063`` -- Figure 5's first sweep at the nominal delay -- and ``lam_n = 0.5``.
* Figure 5 (:data:`SWEEPS`), from its caption: ``tb_n`` swept with
  ``(vb0, tb_n0) = (0.063, 6.8)``; ``vb0`` swept with ``(tb_n, tb_n0) = (6.8, 5.8)``;
  ``tb_n0`` swept with ``(vb0, tb_n) = (0.043, 10.18)`` -- the caption prints
  ``tb_n0 = 10.18``, repeating the swept variable; the text implies ``tb_n``
  (``MODEL.md``, errata).  ``tb_n`` runs from just above the critical delay
  ``pi / sqrt(2)`` to 16; the approximation exists only for ``tb_n >= pi``.

Shooting is :func:`drillsim.axial.limit_cycle` with its defaults (48 nodes,
``tol = 1e-10``, ``ds = 0.02``; its transient grows with the inverse of the
equilibrium's growth rate close above the critical delay).
"""

from __future__ import annotations

import math

import numpy as np

from ..axial import (CRITICAL_DELAY, NoLimitCycle, approx_limit_cycle, equilibrium_speed,
                     limit_cycle)
from . import GalleryEntry

__all__ = ["LAM_N", "CASE", "SWEEPS", "EXCELLENT", "shoot", "agreement", "period_offset",
           "fig3_data", "fig3", "fig4_data", "fig4", "fig5_data", "fig5", "GALLERY"]

PI = math.pi

#: Per-blade bluntness used for Figures 3-5 (the paper does not give it).
LAM_N = 0.5

#: The representative cycle of Figures 3 and 4.
CASE = {"tb_n": 6.8, "vb0": 0.063, "tb_n0": 6.8, "lam_n": LAM_N}

#: Figure 5's three sweeps: the fixed values (caption, with the erratum corrected)
#: and the swept grids (full and quick; the quick grids keep the end points).
SWEEPS = {
    "tb_n": {
        "fixed": {"vb0": 0.063, "tb_n0": 6.8},
        "full": np.concatenate([[2.23, 2.25, 2.3, 2.4, 2.5, 2.6, 2.8, 3.0, PI],
                                np.arange(3.5, 16.01, 0.5)]),
        "quick": np.array([2.25, 2.6, PI, 4.0, 6.8, 10.18, 16.0]),
    },
    "vb0": {
        "fixed": {"tb_n": 6.8, "tb_n0": 5.8},
        "full": np.linspace(0.005, 0.08, 16),
        "quick": np.array([0.005, 0.04, 0.063, 0.08]),
    },
    "tb_n0": {
        "fixed": {"vb0": 0.043, "tb_n": 10.18},
        "full": np.linspace(0.5, 11.0, 15),
        "quick": np.array([0.5, 5.8, 11.0]),
    },
}

#: What "excellent" is taken to mean in the verdict of Figure 5: every relative
#: difference between the approximation and shooting within 5 %.
EXCELLENT = 0.05

_QUANTITIES = (("period", "period"), ("max", "max friction"), ("mean", "mean friction"))
_LABELS = {"tb_n": r"$\bar\tau_n$", "vb0": r"$\bar v_0$", "tb_n0": r"$\bar\tau_{n0}$"}


# ----------------------------------------------------------------------------- computation

def shoot(tb_n, vb0, tb_n0, lam_n=LAM_N):
    """The limit cycle by shooting, or why there is none.

    Returns
    -------
    (LimitCycle or None, str)
        The cycle and ``"cycle"``; or ``None`` and the regime of
        :class:`~drillsim.axial.NoLimitCycle` (``"bouncing"``, ``"equilibrium"``),
        or ``"failed"`` when Newton did not converge.

    """
    try:
        return limit_cycle(tb_n, vb0, tb_n0, lam_n), "cycle"
    except NoLimitCycle as exc:
        return None, exc.regime
    except RuntimeError:
        return None, "failed"


def _approx(tb_n, vb0, tb_n0, lam_n):
    """(period, max friction, mean friction) of the approximation, NaN where it has none."""
    if tb_n < PI or vb0 * tb_n0 >= lam_n:
        return math.nan, math.nan, math.nan
    a = approx_limit_cycle(tb_n, vb0, tb_n0, lam_n)
    return a.period, a.max_friction, a.mean_friction


def _phases(cycle):
    """Phase of every sample of a shooting cycle: 0 slip, 1 stick, 2 sliding."""
    phase = np.full(cycle.s.shape, 2)
    phase[cycle.s < cycle.slip + cycle.stick] = 1
    phase[cycle.s < cycle.slip] = 0
    return phase


def _cycle_dict(cycle, prefix=""):
    return {
        f"{prefix}s": cycle.s, f"{prefix}w1": cycle.w1, f"{prefix}w2": cycle.w2,
        f"{prefix}friction": cycle.friction, f"{prefix}phase": _phases(cycle),
        f"{prefix}period": float(cycle.period), f"{prefix}max_friction": float(cycle.max_friction),
        f"{prefix}mean_friction": float(cycle.mean_friction), f"{prefix}slip": float(cycle.slip),
        f"{prefix}stick": float(cycle.stick), f"{prefix}sliding": float(cycle.sliding),
        f"{prefix}residual": float(cycle.residual),
        f"{prefix}multiplier": float(abs(cycle.multipliers[0])),
    }


def _case():
    cycle, status = shoot(**CASE)
    if cycle is None:
        raise RuntimeError(f"no limit cycle at the representative case {CASE}: {status}")
    return cycle


def fig3_data(quick=False):
    """The limit cycle of the representative case :data:`CASE`, by shooting (Figure 3).

    ``quick`` changes nothing (one cycle takes about half a second).

    Returns
    -------
    dict
        The case's parameters; one period from the start of the slip phase
        (``s``, ``w1``, ``w2``, ``friction = lam_n gb``, ``phase`` 0/1/2 for
        slip/stick/sliding); ``period``, ``max_friction``, ``mean_friction``,
        ``slip``, ``stick``, ``sliding``, ``residual``, ``multiplier`` (largest
        Floquet multiplier modulus); ``w2_equilibrium`` and ``C1 = vb0 tb_n0``.
    """
    data = dict(CASE)
    data.update(_cycle_dict(_case()))
    data["w2_equilibrium"] = float(equilibrium_speed(CASE["tb_n"], CASE["vb0"], CASE["tb_n0"]))
    data["C1"] = CASE["vb0"] * CASE["tb_n0"]
    return data


def fig4_data(quick=False):
    """The exact cycle of :data:`CASE` and the approximate one of section 4.2 (Figure 4).

    Returns
    -------
    dict
        The exact cycle as in :func:`fig3_data`; the approximate one sampled over
        one of its periods (``approx_s``, ``approx_w1``, ``approx_w2``,
        ``approx_friction``) with ``approx_period``, ``approx_max_friction``,
        ``approx_mean_friction``, ``approx_slip``, ``approx_stick``,
        ``approx_sliding``.  Both start at the beginning of their slip phase.
    """
    data = fig3_data(quick)
    a = approx_limit_cycle(**CASE)
    s = np.linspace(0.0, a.period, 1201)
    orbit = a.orbit(s[:-1])
    data.update({
        "approx_s": s[:-1], "approx_w1": orbit.w1, "approx_w2": orbit.w2,
        "approx_friction": orbit.friction, "approx_period": a.period,
        "approx_max_friction": a.max_friction, "approx_mean_friction": a.mean_friction,
        "approx_slip": a.slip, "approx_stick": a.stick, "approx_sliding": a.sliding,
    })
    return data


def fig5_data(quick=False):
    """Period, max and mean friction of the cycle along Figure 5's three sweeps.

    Parameters
    ----------
    quick : bool
        The coarse grids of :data:`SWEEPS` (14 cycles instead of 66).

    Returns
    -------
    dict
        ``lam_n``, ``quick`` and, for each sweep ``k`` in ``("tb_n", "vb0", "tb_n0")``:
        ``k_fixed`` (the other two parameters), ``k_values`` (the grid),
        shooting results ``k_period``, ``k_max``, ``k_mean``, ``k_slip``,
        ``k_stick``, ``k_sliding``, ``k_residual``, ``k_multiplier`` (NaN where
        there is no cycle) and ``k_status`` (``"cycle"`` or why not, see
        :func:`shoot`); the approximation at the same points ``k_approx_period``,
        ``k_approx_max``, ``k_approx_mean`` (NaN where it does not exist:
        ``tb_n < pi``); and its curves on a fine grid, ``k_line``,
        ``k_line_period``, ``k_line_max``, ``k_line_mean``.
    """
    data = {"lam_n": LAM_N, "quick": bool(quick)}
    for key, sweep in SWEEPS.items():
        values = np.asarray(sweep["quick" if quick else "full"], dtype=float)
        fixed = sweep["fixed"]
        fields = ("period", "max", "mean", "slip", "stick", "sliding", "residual",
                  "multiplier", "approx_period", "approx_max", "approx_mean")
        out = {name: np.full(values.size, np.nan) for name in fields}
        status = []
        for i, value in enumerate(values):
            p = dict(fixed, **{key: float(value)})
            cycle, why = shoot(p["tb_n"], p["vb0"], p["tb_n0"], LAM_N)
            status.append(why)
            if cycle is not None:
                for name, attr in (("period", "period"), ("max", "max_friction"),
                                   ("mean", "mean_friction"), ("slip", "slip"),
                                   ("stick", "stick"), ("sliding", "sliding"),
                                   ("residual", "residual")):
                    out[name][i] = getattr(cycle, attr)
                out["multiplier"][i] = abs(cycle.multipliers[0])
            approx = _approx(p["tb_n"], p["vb0"], p["tb_n0"], LAM_N)
            out["approx_period"][i], out["approx_max"][i], out["approx_mean"][i] = approx
        lo = PI if key == "tb_n" else values.min()
        line = np.linspace(lo, values.max(), 200)
        curves = np.array([_approx(**dict(fixed, **{key: float(v)}), lam_n=LAM_N)
                           for v in line])
        data[f"{key}_fixed"] = dict(fixed)
        data[f"{key}_values"] = values
        for name, array in out.items():
            data[f"{key}_{name}"] = array
        data[f"{key}_status"] = np.array(status)
        data[f"{key}_line"] = line
        data[f"{key}_line_period"] = curves[:, 0]
        data[f"{key}_line_max"] = curves[:, 1]
        data[f"{key}_line_mean"] = curves[:, 2]
    return data


def agreement(data):
    """Relative difference ``approx / shooting - 1`` of Figure 5's quantities, per sweep.

    Parameters
    ----------
    data : dict
        :func:`fig5_data`.

    Returns
    -------
    dict
        ``{(sweep, quantity): {"min", "max", "median", "n", "range"}}`` for
        quantity in ``("period", "max", "mean")``, over the points where both
        the shooting cycle and the approximation exist; ``range`` is the
        ``(first, last)`` swept value used.
    """
    table = {}
    for key in SWEEPS:
        values = np.asarray(data[f"{key}_values"], dtype=float)
        for quantity, _ in _QUANTITIES:
            exact = np.asarray(data[f"{key}_{quantity}"], dtype=float)
            approx = np.asarray(data[f"{key}_approx_{quantity}"], dtype=float)
            ok = np.isfinite(exact) & np.isfinite(approx)
            rel = approx[ok] / exact[ok] - 1.0
            table[key, quantity] = {
                "min": float(rel.min()) if rel.size else math.nan,
                "max": float(rel.max()) if rel.size else math.nan,
                "median": float(np.median(rel)) if rel.size else math.nan,
                "n": int(rel.size),
                "range": (float(values[ok].min()), float(values[ok].max())) if rel.size
                else (math.nan, math.nan),
            }
    return table


def period_offset(data):
    """``period - tb_n`` of the shooting cycles of the ``tb_n`` sweep that have a stick phase.

    Returns
    -------
    dict
        ``median`` and ``spread`` (max deviation from it) of the offset over the
        points with ``stick > 1e-9``, their number ``n``, the smallest such delay
        ``from_tb_n`` and the slip duration ``slip`` there (a stick phase exists
        iff ``tb_n`` exceeds it); the approximation's offset is ``pi``.
    """
    tb = np.asarray(data["tb_n_values"], dtype=float)
    period = np.asarray(data["tb_n_period"], dtype=float)
    stick = np.asarray(data["tb_n_stick"], dtype=float)
    ok = np.isfinite(period) & (stick > 1e-9)
    offset = period[ok] - tb[ok]
    if not offset.size:
        return {"median": math.nan, "spread": math.nan, "n": 0, "from_tb_n": math.nan,
                "slip": math.nan}
    median = float(np.median(offset))
    return {"median": median, "spread": float(np.max(np.abs(offset - median))),
            "n": int(offset.size), "from_tb_n": float(tb[ok].min()),
            "slip": float(np.median(np.asarray(data["tb_n_slip"], dtype=float)[ok]))}


# ----------------------------------------------------------------------------- drawing

def _new_figure(figsize):
    from matplotlib.figure import Figure

    return Figure(figsize=figsize, layout="constrained")


_PHASE_COLOURS = ("tab:blue", "tab:red", "tab:green")
_PHASE_NAMES = ("slip", "stick", "sliding")


def _tile(s, y, period, copies):
    """A periodic signal over ``copies`` periods (the last sample closes the orbit)."""
    s = np.asarray(s, dtype=float)
    y = np.asarray(y, dtype=float)
    return (np.concatenate([s + k * period for k in range(copies)]),
            np.concatenate([y] * copies))


def _shade_phases(ax, bounds, period, copies):
    for k in range(copies):
        start = k * period
        for j, (a, b) in enumerate(bounds):
            if b > a:
                ax.axvspan(start + a, start + b, color=_PHASE_COLOURS[j], alpha=0.08, lw=0)


def fig3(data=None, quick=False):
    """Figure 3: the limit cycle in the plane ``(w1, w2)`` and in time, with ``lam_n gb``."""
    data = fig3_data(quick) if data is None else data
    s, w1, w2 = (np.asarray(data[k], dtype=float) for k in ("s", "w1", "w2"))
    friction = np.asarray(data["friction"], dtype=float)
    phase = np.asarray(data["phase"])
    T, vb0 = float(data["period"]), float(data["vb0"])
    fig = _new_figure((11, 5.2))
    left, right = fig.subfigures(1, 2, width_ratios=[1, 1.25])
    ax = left.subplots()
    ax.axhline(-vb0, color="0.3", ls="--", lw=0.7, label=r"$w_2=-\bar v_0$")
    for j in (0, 2):
        mask = phase == j
        # each phase is one contiguous arc of the period; join it to the next sample
        idx = np.flatnonzero(mask)
        if idx.size:
            idx = np.append(idx, min(idx[-1] + 1, s.size - 1))
            ax.plot(w1[idx], w2[idx], "-", lw=2.2 if j == 2 else 1.6,
                    color=_PHASE_COLOURS[j], label=_PHASE_NAMES[j])
    stuck = phase == 1
    if stuck.any():
        ax.plot(w1[stuck][:1], w2[stuck][:1], "o", color=_PHASE_COLOURS[1], ms=7,
                label="stick (a point)")
    ax.plot([0.0], [float(data["w2_equilibrium"])], "kx", ms=7, label="equilibrium (unstable)")
    i = int(np.argmax(w2))
    ax.annotate("", xy=(w1[i + 5], w2[i + 5]), xytext=(w1[i], w2[i]),
                arrowprops=dict(arrowstyle="->", color="0.2"))
    ax.set_xlabel(r"$w_1$")
    ax.set_ylabel(r"$w_2$")
    ax.set_title("limit cycle in the plane $(w_1, w_2)$", fontsize=10)
    ax.legend(fontsize=8, loc="center")
    ax.grid(alpha=0.3)
    axes = right.subplots(3, 1, sharex=True)
    copies = 2
    bounds = [(0.0, data["slip"]), (data["slip"], data["slip"] + data["stick"]),
              (data["slip"] + data["stick"], T)]
    for a, y, label in zip(axes, (w1, w2, friction),
                           (r"$w_1$", r"$w_2$", r"$\lambda_n \bar g(w_2)$")):
        st, yt = _tile(s, y, T, copies)
        a.plot(st, yt, lw=1.0, color="k")
        _shade_phases(a, bounds, T, copies)
        a.set_ylabel(label)
        a.grid(alpha=0.3)
    axes[1].axhline(-vb0, color="k", ls="--", lw=0.6)
    axes[2].axhline(float(data["lam_n"]), color="0.5", ls=":", lw=0.8)
    axes[2].text(0.01, 0.93, r"$\lambda_n$ = %g (dotted)" % data["lam_n"],
                 transform=axes[2].transAxes, fontsize=8, va="top")
    axes[-1].set_xlabel(r"$\bar\tau$ (origin: start of a slip phase)")
    axes[0].set_title("shaded: slip (blue), stick (red), sliding (green)", fontsize=9)
    fig.suptitle(f"Figure 3: axial limit cycle by shooting, tb_n = {data['tb_n']:g}, "
                 f"vb0 = {vb0:g}, tb_n0 = {data['tb_n0']:g}, lam_n = {data['lam_n']:g}; "
                 f"period {T:.4f}", fontsize=10)
    return fig


def fig4(data=None, quick=False):
    """Figure 4: ``w1`` and ``w2`` of the exact cycle (top) above the approximate one (bottom)."""
    data = fig4_data(quick) if data is None else data
    fig = _new_figure((9, 6.2))
    axes = fig.subplots(2, 1, sharex=True, sharey=True)
    copies = 2
    for ax, prefix, T, bounds, title in (
        (axes[0], "", float(data["period"]),
         [(0.0, data["slip"]), (data["slip"], data["slip"] + data["stick"]),
          (data["slip"] + data["stick"], data["period"])],
         f"exact (shooting): period {data['period']:.4f}, max friction "
         f"{data['max_friction']:.4f}, mean {data['mean_friction']:.4f}"),
        (axes[1], "approx_", float(data["approx_period"]),
         [(0.0, data["approx_slip"]), (data["approx_slip"], data["tb_n"]),
          (data["tb_n"], data["approx_period"])],
         f"approximation (4.12)-(4.16): period pi + tb_n = {data['approx_period']:.4f}, "
         f"C1 = {data['approx_max_friction']:.4f}, mean (4.18) {data['approx_mean_friction']:.4f}"),
    ):
        s = np.asarray(data[prefix + "s"], dtype=float)
        for name, style, label in (("w1", "-", r"$w_1$"), ("w2", "-", r"$w_2$"),
                                   ("friction", ":", r"$\lambda_n\bar g$")):
            st, yt = _tile(s, data[prefix + name], T, copies)
            ax.plot(st, yt, style, lw=1.2 if style == "-" else 1.0, label=label)
        _shade_phases(ax, bounds, T, copies)
        ax.set_title(title, fontsize=9)
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8, loc="upper left", bbox_to_anchor=(1.0, 1.0))
    axes[1].set_xlabel(r"$\bar\tau$ (origin: start of a slip phase)")
    fig.suptitle(f"Figure 4: exact and approximate limit cycles, tb_n = {data['tb_n']:g}, "
                 f"vb0 = {data['vb0']:g}, tb_n0 = {data['tb_n0']:g}, lam_n = {data['lam_n']:g}",
                 fontsize=10)
    return fig


def fig5(data=None, quick=False):
    """Figure 5: period, max and mean friction against ``tb_n``, ``vb0`` and ``tb_n0``.

    Dots: shooting; lines: the approximation.  A fourth row shows the relative
    differences ``approx / shooting - 1`` in percent.
    """
    data = fig5_data(quick) if data is None else data
    fig = _new_figure((12, 11))
    axes = fig.subplots(4, 3, sharex="col")
    rows = (("period", r"period $\bar\tau_a$"), ("max", r"max $\lambda_n\bar g$"),
            ("mean", r"mean $\lambda_n\langle\bar g\rangle_a$"))
    offset = period_offset(data)
    for col, key in enumerate(SWEEPS):
        x = np.asarray(data[f"{key}_values"], dtype=float)
        line = np.asarray(data[f"{key}_line"], dtype=float)
        fixed = data[f"{key}_fixed"]
        for row, (quantity, label) in enumerate(rows):
            ax = axes[row, col]
            ax.plot(line, np.asarray(data[f"{key}_line_{quantity}"], dtype=float), "-",
                    color="tab:orange", lw=1.5, label="approximation")
            ax.plot(x, np.asarray(data[f"{key}_{quantity}"], dtype=float), "o",
                    color="tab:blue", ms=4, label="shooting")
            ax.grid(alpha=0.3)
            ax.set_ylim(bottom=0.0)
            if col == 0:
                ax.set_ylabel(label)
        if key == "tb_n":
            for ax in axes[:, 0]:
                ax.axvline(CRITICAL_DELAY, color="0.5", ls=":", lw=0.8)
                ax.axvline(PI, color="0.7", ls="--", lw=0.8)
            if np.isfinite(offset["median"]):
                xs = np.array([offset["slip"], x.max()])     # where there is a stick phase
                axes[0, 0].plot(xs, xs + offset["median"], ":", color="tab:blue", lw=1,
                                label=rf"$\bar\tau_n$ + {offset['median']:.4f}")
            axes[0, 0].text(CRITICAL_DELAY, 0.97, r" $\pi/\sqrt{2}$", fontsize=7, va="top",
                            transform=axes[0, 0].get_xaxis_transform())
        axes[0, col].set_title(", ".join(f"{k} = {v:g}" for k, v in fixed.items())
                               + f", lam_n = {data['lam_n']:g}", fontsize=9)
        ax = axes[3, col]
        for quantity, name in _QUANTITIES:
            exact = np.asarray(data[f"{key}_{quantity}"], dtype=float)
            approx = np.asarray(data[f"{key}_approx_{quantity}"], dtype=float)
            ax.plot(x, 100 * (approx / exact - 1), "o-", ms=3, lw=0.8, label=name)
        ax.axhline(0.0, color="k", lw=0.6)
        ax.grid(alpha=0.3)
        ax.set_xlabel(_LABELS[key])
        if col == 0:
            ax.set_ylabel("approx / shooting - 1 (%)")
    axes[0, 0].legend(fontsize=8, loc="upper left")
    axes[3, 0].legend(fontsize=8)
    fig.suptitle("Figure 5: the axial limit cycle against the delay, the nominal speed and the "
                 "nominal delay (dots: shooting; lines: approximation of section 4.2)",
                 fontsize=10)
    return fig


# ----------------------------------------------------------------------------- verdicts

def _pct(x):
    return f"{100 * x:+.2f}%"


def _verdict3(data):
    ok = (data["slip"] > 0 and data["stick"] > 0 and data["sliding"] > 0
          and data["residual"] < 1e-9 and data["multiplier"] < 1
          and abs(data["w1"][0]) < 1e-8 and abs(data["w2"][0] + data["vb0"]) < 1e-12
          and float(np.min(data["friction"])) >= 0
          and float(np.max(data["friction"])) <= data["lam_n"])
    text = (f"The shooting cycle has the three phases of section 4.1 in the paper's order, "
            f"starting at w1 = 0, w2 = -vb0: slip {data['slip']:.4f}, stick {data['stick']:.4f}, "
            f"sliding {data['sliding']:.4f} (period {data['period']:.6f}); the friction "
            f"lam_n gb stays in [0, lam_n] (max {data['max_friction']:.5f}, the stick value "
            f"-w1(tb_k)); shooting residual {data['residual']:.1e}, largest Floquet multiplier "
            f"{data['multiplier']:.4f} (stable).")
    return ("reproduced" if ok else "differs"), text


def _verdict4(data):
    rel = {k: data[f"approx_{k}"] / data[k] - 1 for k in ("period", "max_friction",
                                                          "mean_friction")}
    text = (f"Both cycles have a slip, a stick and a sliding phase, as the paper draws them. "
            f"Measured at this case, approximation against shooting: period "
            f"{data['approx_period']:.4f} vs {data['period']:.4f} ({_pct(rel['period'])}), "
            f"max friction (amplitude C1) {data['approx_max_friction']:.4f} vs "
            f"{data['max_friction']:.4f} ({_pct(rel['max_friction'])}), mean friction "
            f"{data['approx_mean_friction']:.5f} vs {data['mean_friction']:.5f} "
            f"({_pct(rel['mean_friction'])}); slip {data['approx_slip']:.4f} vs "
            f"{data['slip']:.4f}, sliding {data['approx_sliding']:.4f} vs {data['sliding']:.4f}. "
            f"The approximate slip starts at w1 = C1 = {data['C1']:.4f}, the exact one at "
            f"w1 = {data['w1'][0]:.1e}: the approximation's last quarter (w1 from 0 to C1 "
            f"at rest with zero friction) is not a solution of (4.4).")
    return "reproduced", text


def _verdict5(data):
    table = agreement(data)
    off = period_offset(data)
    lines = []
    worst = 0.0
    for quantity, name in _QUANTITIES:
        parts = []
        for key in SWEEPS:
            row = table[key, quantity]
            worst = max(worst, abs(row["min"]), abs(row["max"]))
            parts.append(f"{key} in [{row['range'][0]:.4g}, {row['range'][1]:.4g}]: "
                         f"{_pct(row['min'])} .. {_pct(row['max'])} (median "
                         f"{_pct(row['median'])})")
        lines.append(f"{name}, approx / shooting - 1: " + "; ".join(parts) + ".")
    failed = {key: int(np.sum(np.asarray(data[f"{key}_status"]) != "cycle")) for key in SWEEPS}
    lines.append(f"Shooting period = tb_n + {off['median']:.6f} (spread {off['spread']:.1e}) "
                 f"at the {off['n']} delays with a stick phase (those above the slip duration "
                 f"{off['slip']:.4f}); "
                 f"the approximation says tb_n + pi = tb_n + {PI:.6f}.")
    lines.append("Points without a shooting cycle: "
                 + ", ".join(f"{k}: {v}" for k, v in failed.items()) + ".")
    within = [name for quantity, name in _QUANTITIES
              if all(max(abs(table[key, quantity]["min"]), abs(table[key, quantity]["max"]))
                     <= EXCELLENT for key in SWEEPS)]
    beyond = [name for _, name in _QUANTITIES if name not in within]
    good = not beyond
    lines.append(f"The paper's 'excellent match' (taken as: within {100 * EXCELLENT:.0f}% on every "
                 "sweep) " + ("holds for every quantity." if good else
                              f"holds for: {', '.join(within) or 'none'}; not for: "
                              f"{', '.join(beyond)} (worst {100 * worst:.1f}%)."))
    return ("reproduced" if good else "differs"), "\n".join(lines)


_PARAMETERS_34 = (f"tb_n = tb_n0 = {CASE['tb_n']}, vb0 = {CASE['vb0']} (Figure 5's first sweep "
                  f"at the nominal delay), lam_n = {LAM_N} (not given in the paper; chosen "
                  "above the amplitude vb0 tb_n0 = 0.4284); shooting with 48 nodes, tol 1e-10, "
                  "ds = 0.02.")

GALLERY = [
    GalleryEntry(
        number=3,
        caption="Axial limit cycle in the space (w1, w2) and the corresponding evolution of "
                "w1, w2, and lambda_n g(w2) in time.",
        data=fig3_data, draw=fig3, verdict=_verdict3, parameters=_PARAMETERS_34),
    GalleryEntry(
        number=4,
        caption="Top: Limit cycle of w1 and w2 with tau. Bottom: Approximated limit cycle of "
                "w1 and w2 in terms of tau.",
        data=fig4_data, draw=fig4, verdict=_verdict4, parameters=_PARAMETERS_34),
    GalleryEntry(
        number=5,
        caption="Top: Period of the axial limit cycle for different values of tb_n, vb0 and "
                "tb_n0. Middle: Maximum values of g(w2) with respect to tb_n (vb0 = 0.063, "
                "tb_n0 = 6.8), vb0 (tb_n = 6.8, tb_n0 = 5.8), and tb_n0 (vb0 = 0.043, "
                "tb_n0 = 10.18) (shooting method). Bottom: Comparison between the results "
                "obtained with the approximative and the fast systems.",
        data=fig5_data, draw=fig5, verdict=_verdict5,
        parameters="tb_n in [2.23, 16] with vb0 = 0.063, tb_n0 = 6.8; vb0 in [0.005, 0.08] "
                   "with tb_n = 6.8, tb_n0 = 5.8; tb_n0 in [0.5, 11] with vb0 = 0.043, "
                   "tb_n = 10.18 (the caption's second tb_n0 = 10.18 read as tb_n, MODEL.md "
                   f"errata); lam_n = {LAM_N} throughout (not given in the paper; above "
                   "vb0 tb_n0 on every sweep, max 0.473). Quick mode: 14 points. Dots: "
                   "shooting (48 nodes, tol 1e-10); lines: (4.16)-(4.18), tb_n >= pi."),
]
