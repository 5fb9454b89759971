"""Dimensionless parameters of the drill-bit model and their physical meaning.

The model (2.10)-(2.12) of Germay et al. (2009) has six dimensionless groups;
:class:`Params` holds them, validates them and derives the quantities that the
paper and ``docs/model.md`` name.  :meth:`Params.from_physical` builds them from
field quantities through the definitions below (2.13) and (2.9), and
:class:`PhysicalScales` converts dimensionless results back to seconds, metres,
newtons and RPM.
"""

from __future__ import annotations

import collections.abc
import dataclasses
import math
from typing import Any

from . import _validation as V, contact
from .groups import physical_groups
from .scales import PhysicalScales


__all__ = ["Params", "PhysicalScales", "PRESETS"]

TWO_PI = 2.0 * math.pi


#: The six dimensionless groups, in the order of :class:`Params`.
GROUPS = ("n", "psi", "beta", "lam", "W0", "omega0")


def _scales(value: Any) -> "PhysicalScales | None":
    """``scales`` as given to :class:`Params`: None, a PhysicalScales or a mapping of its fields."""
    if value is None or isinstance(value, PhysicalScales):
        return value
    if isinstance(value, collections.abc.Mapping):
        names = [f.name for f in dataclasses.fields(PhysicalScales)]
        if set(value) != set(names):
            raise ValueError(f"scales: expected the fields {', '.join(names)}, got "
                             f"{', '.join(map(str, value))}")
        return PhysicalScales(**value)
    raise ValueError(f"scales must be None, a PhysicalScales or a dict of its fields, "
                     f"got {value!r}")


@dataclasses.dataclass(frozen=True)
class Params:
    r"""The six dimensionless groups of the model (2.10)-(2.12).

    Parameters
    ----------
    n : int
        Number of blades, :math:`n \ge 1`.
    psi : float
        Drill-string design group :math:`\psi = \zeta\varepsilon a I/(MC) > 0`; large
        (10..1000).
    beta : float
        Bit geometry group :math:`\beta = \mu\gamma\zeta \ge 0` (bits in use have
        :math:`\beta < 1`).
    lam : float
        Bluntness :math:`\lambda = n a^2 \ell_n \sigma/(2\zeta C) \ge 0` (wearflat contact
        force).
    W0 : float
        Weight on bit :math:`\mathcal{W}_o = a W_o/(2\zeta C) \ge 0`.  ``W0 <= lam`` is
        valid and means that the bit does not drill (frictional contact only).
    omega0 : float
        Imposed rotary speed :math:`\omega_o = \Omega_o\sqrt{I/C} > 0`.
    scales : PhysicalScales, dict or None
        Optional physical scales (set by :meth:`from_physical`; a dict of its fields
        is accepted, as :meth:`as_dict` writes it); not part of equality.  They are
        kept by :meth:`replace`, written by :meth:`as_dict`, read by :meth:`from_dict`,
        and carried by sweeps to their results (:func:`drillsim.sweep`).

    Notes
    -----
    The derived quantities follow ``docs/model.md``: :math:`\lambda_n = \lambda/n`,
    :math:`v_o = \omega_o(\mathcal{W}_o - \lambda)/(2\pi)` (nominal axial speed, below
    (2.13)), :math:`\tau_{no} = 2\pi/(n\omega_o)` (nominal delay),
    :math:`\epsilon = 1/\sqrt{n\psi}` (3.1), :math:`\omega_o^s = 2\sqrt{2\psi/n}` (axial
    bifurcation speed, section 4.3) and the nominal torque
    :math:`T_o = \mathcal{W}_o - \lambda + \beta\lambda`.
    """

    n: int
    psi: float
    beta: float
    lam: float
    W0: float
    omega0: float
    scales: PhysicalScales | None = dataclasses.field(default=None, compare=False, repr=False)

    def __post_init__(self):
        set_ = object.__setattr__
        set_(self, "n", V.positive_int("n", self.n))
        set_(self, "psi", V.real("psi", self.psi, gt=0))
        set_(self, "beta", V.real("beta", self.beta, ge=0))
        set_(self, "lam", V.real("lam", self.lam, ge=0))
        set_(self, "W0", V.real("W0", self.W0, ge=0))
        set_(self, "omega0", V.real("omega0", self.omega0, gt=0))
        set_(self, "scales", _scales(self.scales))

    def __repr__(self) -> str:
        """The groups, each rounded to 12 significant digits (``beta=0.72``, not
        ``0.7200000000000001``) in the shortest form that reads back as that rounded value:
        ``eval(repr(p))`` is ``p`` to 5e-12, relative (the scales are not shown)."""
        def short(v):
            return repr(float(f"{v:.12g}"))
        return (f"Params(n={self.n}, psi={short(self.psi)}, beta={short(self.beta)}, "
                f"lam={short(self.lam)}, W0={short(self.W0)}, omega0={short(self.omega0)})")

    # -- derived quantities (docs/model.md) ---------------------------------
    @property
    def drilling(self) -> bool:
        r"""True when :math:`\mathcal{W}_o > \lambda`: the bit cuts rock.

        Otherwise its contact with the rock is frictional only.
        """
        return self.W0 > self.lam

    @property
    def lam_n(self) -> float:
        r"""Per-blade bluntness :math:`\lambda_n = \lambda/n`."""
        return self.lam / self.n

    @property
    def v0(self) -> float:
        r"""Nominal axial speed :math:`v_o = \omega_o(\mathcal{W}_o - \lambda)/(2\pi)`."""
        return self.omega0 * (self.W0 - self.lam) / TWO_PI

    @property
    def tau_n0(self) -> float:
        r"""Nominal delay :math:`\tau_{no} = 2\pi/(n\omega_o)`."""
        return TWO_PI / (self.n * self.omega0)

    @property
    def sqrt_npsi(self) -> float:
        r"""Time stretch :math:`\sqrt{n\psi}` of the fast axial subsystem (section 4)."""
        return math.sqrt(self.n * self.psi)

    @property
    def eps(self) -> float:
        r"""Singular-perturbation parameter :math:`\epsilon = 1/\sqrt{n\psi}` (3.1)."""
        return 1.0 / self.sqrt_npsi

    @property
    def omega_s(self) -> float:
        r"""Axial bifurcation speed :math:`\omega_o^s = 2\sqrt{2\psi/n}` (section 4.3)."""
        return 2.0 * math.sqrt(2.0 * self.psi / self.n)

    @property
    def T0(self) -> float:
        r"""Nominal torque on bit :math:`T_o = \mathcal{W}_o - \lambda + \beta\lambda`.

        The same as :func:`drillsim.contact.nominal_torque`.
        """
        return contact.nominal_torque(self)

    @property
    def vb0(self) -> float:
        r"""Stretched nominal axial speed :math:`\bar v_o = v_o/\sqrt{n\psi}` (section 4)."""
        return self.v0 / self.sqrt_npsi

    @property
    def tb_n0(self) -> float:
        r"""Stretched nominal delay :math:`\bar\tau_{no} = \tau_{no}\sqrt{n\psi}` (section 4)."""
        return self.tau_n0 * self.sqrt_npsi

    def replace(self, **changes) -> "Params":
        """Return a copy with some groups changed (validated again).

        The physical :attr:`scales` are kept (they depend on the inertia, the
        stiffness, the bit radius, the rock and the cutter orientation, none of
        which is one of the six groups); pass ``scales=None`` to drop them.
        """
        unknown = sorted(set(changes) - set(GROUPS) - {"scales"})
        if unknown:
            raise ValueError(f"replace: unknown parameter(s) {', '.join(unknown)}; valid names: "
                             f"{', '.join(GROUPS)}, scales")
        return dataclasses.replace(self, **changes)

    def as_dict(self, *, scales: bool = True) -> dict:
        """The six groups as a plain dict (JSON-friendly), and the scales if set.

        Parameters
        ----------
        scales : bool
            Include ``"scales"`` (a dict of the :class:`PhysicalScales` fields) when
            :attr:`scales` is set.  ``False`` gives the six groups only, e.g. for a
            hashable key of the dimensionless problem.

        Returns
        -------
        dict
            ``{"n": ..., "psi": ..., "beta": ..., "lam": ..., "W0": ..., "omega0": ...}``
            plus ``"scales": {...}`` when set; :meth:`from_dict` (or ``Params(**d)``)
            gives the parameters back.
        """
        out = {k: getattr(self, k) for k in GROUPS}
        if scales and self.scales is not None:
            out["scales"] = dataclasses.asdict(self.scales)
        return out

    @classmethod
    def from_dict(cls, values: collections.abc.Mapping) -> "Params":
        """The inverse of :meth:`as_dict`: the six groups and an optional ``"scales"``.

        ``scales`` may be a :class:`PhysicalScales`, a mapping of its fields, or
        ``None``.  Unknown or missing keys are refused, naming them.
        """
        if not isinstance(values, collections.abc.Mapping):
            raise ValueError(f"Params.from_dict needs a mapping, got {type(values).__name__}")
        unknown = sorted(set(values) - set(GROUPS) - {"scales"})
        missing = [k for k in GROUPS if k not in values]
        if unknown or missing:
            raise ValueError("Params.from_dict: "
                             + (f"unknown key(s) {', '.join(map(str, unknown))}" if unknown else "")
                             + ("; " if unknown and missing else "")
                             + (f"missing {', '.join(missing)}" if missing else "")
                             + f"; valid keys: {', '.join(GROUPS)}, scales")
        return cls(**dict(values))

    @classmethod
    def preset(cls, name: str) -> "Params":
        """A named parameter set of the paper; see :data:`PRESETS`."""
        if not isinstance(name, str) or name not in PRESETS:
            raise ValueError(
                f"unknown preset {name!r}; valid presets: {', '.join(sorted(PRESETS))}")
        return cls(**PRESETS[name]["params"])

    @classmethod
    def from_physical(cls, **quantities) -> "Params":
        """Dimensionless groups from field quantities (SI units), with physical scales.

        As :func:`drillsim.field.from_physical` (:func:`drillsim.groups.physical_groups`),
        which documents the keywords (``n``, ``inertia``, ``stiffness``, ``mass``, ``radius``,
        ``specific_energy``, ``zeta``, ``contact_stress``, ``wearflat_length``,
        ``friction_coefficient``, ``gamma``, ``weight_on_bit`` and one of ``rpm``,
        ``rotary_speed``), their valid ranges and the formulas.
        """
        groups, scales = physical_groups(**quantities)
        return cls(**groups, scales=scales)


def _preset(params, source, **extra):
    return {"params": params, "source": source, **extra}


_FIG11 = dict(n=6, psi=63.1, beta=0.276, lam=2.3, W0=3.44, omega0=4.0)
_FIG16 = dict(n=6, psi=63.1, beta=0.276, lam=4.0, W0=4.0 + 3.44, omega0=1.0)
_FAST_CASE = dict(tb_n=6.8, vb0=0.063, tb_n0=6.8, lam_n=0.5)

#: The paper's named parameter sets, one per figure (and per panel where the panels
#: differ).  Each entry gives the groups (``"params"``) and where they come from
#: (``"source"``: the caption's values and what drillsim chose where the caption is
#: silent, as the figure modules of :mod:`drillsim.figures` state).  The values are
#: those the figures use; ``tests/test_params.py`` checks them against the figure modules.
#: Figure 5 has none: it sweeps the fast subsystem's own arguments around three different
#: fixed sets (``drillsim.figures.axial.SWEEPS``).
PRESETS = {
    "fig03": _preset(
        dict(n=1, psi=1.0, beta=0.0, lam=_FAST_CASE["lam_n"],
             W0=_FAST_CASE["lam_n"] + _FAST_CASE["vb0"] * _FAST_CASE["tb_n0"],
             omega0=TWO_PI / _FAST_CASE["tb_n0"]),
        "Figures 3 and 4: the fast axial subsystem (4.3)-(4.5) with tb_n = tb_n0 = 6.8, "
        "vb0 = 0.063 (Figure 5's first sweep at the nominal delay) and lam_n = 0.5 (chosen: "
        "the paper gives none). The groups are drillsim.axial.fast_params(vb0, tb_n0, lam_n) "
        "(n = 1, psi = 1: stretched time is the model's time); the figures run them with the "
        "delay frozen at tb_n, see 'fast' and drillsim.axial.simulate_fast.",
        fast=dict(_FAST_CASE)),
    "fig06": _preset(
        dict(n=6, psi=63.1, beta=0.276, lam=2.0, W0=3.0, omega0=4.0),
        "Figure 6 (caption: n = 6, beta = 0.276, omega0 = 4, psi = 63.1); W0 and lam are "
        "swept (0.1 to 10), the values here are only the base of the map."),
    "fig07": _preset(
        dict(n=6, psi=63.1, beta=0.43, lam=4.2, W0=6.0, omega0=4.0),
        "Figure 7 (caption: n = 6, beta = 0.43, lam = 4.2); psi (30, 63.1, 120), omega0 "
        "and W0 are swept, the values here are only the base of the map."),
    "fig08": _preset(dict(_FIG11), "Figure 8: the fig11 set (the caption gives none)."),
    "fig09": _preset(
        dict(n=6, psi=63.1, beta=0.3, lam=5.4, W0=8.0, omega0=4.0),
        "Figure 9 (caption: n = 6, omega = 4, W0 = 8, lam = 5.4); psi = 63.1 for the right "
        "panel (omega_s = 9.17, as the caption says); beta = 0.3 (chosen)."),
    "fig10": _preset(dict(_FIG11), "Figure 10: the fig11 set with omega0 swept (the caption "
                     "gives no values)."),
    "fig11": _preset(
        dict(_FIG11),
        "Figure 11 (caption: n=6, psi=63.1, beta=0.276, omega0=4, W0=3.44); "
        "the caption gives no lam: drillsim uses lam=2.3 (W0/lam=1.50 < 2, no bouncing). "
        "Axial and torsional stick-slip."),
    "fig11_bouncing": _preset(
        dict(_FIG11, lam=1.5),
        "Figure 11's case with lam=1.5 (W0/lam=2.29 > 2): the bit bounces "
        "near tau = 3.9 (section 4.3)."),
    "fig12": _preset(
        dict(n=6, psi=63.1, beta=0.3, lam=5.2, W0=7.8, omega0=3.0),
        "Figures 12 and 13 (captions: n = 6, beta = 0.3, psi = 63.1, W0 - lam = 2.6, "
        "omega0 = 3); lam = 5.2, W0 = 7.8 chosen (W0/lam = 1.5)."),
    "fig14a": _preset(
        dict(n=6, psi=50.0, beta=0.3, lam=4.0, W0=6.0, omega0=5.0),
        "Figure 14(a) (caption: n = 6, psi = 50, W0 - lam = 2, omega0 = 5, beta = 0.3); "
        "lam = 4 chosen. Torsional stick-slip."),
    "fig14b": _preset(
        dict(n=6, psi=50.0, beta=1.3, lam=4.0, W0=6.0, omega0=5.0),
        "Figure 14(b): Figure 14(a) with beta = 1.3 (caption). The torsional oscillation "
        "decays (section 5.3)."),
    "fig15": _preset(
        dict(n=6, psi=63.1, beta=0.276, lam=6.88, W0=10.32, omega0=10.0),
        "Figure 15 (caption: n = 6, psi = 63.1, beta = 0.276, omega0 = 10, W0 - lam = 3.44); "
        "lam = 6.88 chosen (W0/lam = 1.5). Quasi-limit cycle above omega_s (section 5.4)."),
    "fig16": _preset(
        dict(_FIG16),
        "Figure 16 (caption: n = 6, psi = 63.1, beta = 0.276, omega0 = 1, W0 - lam = 3.44); "
        "lam = 4 chosen (W0/lam = 1.86 < 2). Figures 17-20 use the same set, at omega0 = 1 "
        "and 3 for Figures 17-18."),
    "fig21": _preset(
        dict(_FIG11),
        "Figure 21 (caption: n = 6, beta = 0.276, psi = 63.1); the caption gives no lam: "
        "the fig11 set; omega0 and W0/lam are swept, the values here are only the base."),
    "fig22": _preset(dict(_FIG11), "Figure 22: the fig11 set with omega0 swept (the caption "
                     "gives none)."),
}
for _same, _as in (("fig04", "fig03"), ("fig13", "fig12"), ("fig17", "fig16"),
                   ("fig18", "fig16"), ("fig19", "fig16"), ("fig20", "fig16")):
    PRESETS[_same] = dict(PRESETS[_as], source=f"The {_as} set. " + PRESETS[_as]["source"])
PRESETS = dict(sorted(PRESETS.items()))
