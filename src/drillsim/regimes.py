"""One vocabulary for the regime of a run: :class:`Regime`.

Four analyses name what a run settled on: the stability maps
(:mod:`drillsim.classify`: an axial and a torsional label per cell), the
antiresonance study (:func:`drillsim.antiresonance.late_torsion`), the periodic orbits
(:func:`drillsim.orbits.attractor`) and the operating maps of the advisor
(:func:`drillsim.advise.field_regime`).  Each asks its own question, so each uses its
own subset of the labels (its ``REGIMES`` tuple), but a label means one thing
everywhere: ``stick_slip`` is always "the bit stopped turning", ``bouncing`` always
"the depth of cut reached zero (2.19)".

A :class:`Regime` is a ``str``: it equals, hashes and prints as its value
(``Regime.STICK_SLIP == "stick_slip"``), so the labels stored in sweep stores, netCDF
files and gallery data are these very strings, and code that compares with a string
keeps working.  :meth:`Regime.parse` also reads the labels that earlier versions of
the antiresonance study wrote (``"torsional stick-slip"``, ...).
"""

from __future__ import annotations

import enum

__all__ = ["Regime", "LEGACY_LABELS", "FIELD_REGIMES"]


class Regime(str, enum.Enum):
    """The regime of a run (or of a cell of a map), equal to its string value."""

    #: ``W0 <= lam``, the wearflats carry the whole weight and nothing is integrated (4.3).
    NOT_DRILLING = "not_drilling"
    #: The depth of cut reached zero, the bit left the rock (2.19).
    BOUNCING = "bouncing"
    #: The integrator failed or the run gave no result (never a physical regime).
    FAILED = "failed"
    #: The motion settled, with no variation beyond the analysis' tolerance.
    EQUILIBRIUM = "equilibrium"
    #: An axial limit cycle, axial stick or loss of wearflat contact goes on.
    LIMIT_CYCLE = "limit_cycle"
    #: No torsional regime to name (the cell did not drill on through the run).
    NONE = "none"
    #: The bit stopped turning (torsional stick) in the window.
    STICK_SLIP = "stick_slip"
    #: A torsional oscillation that neither grows nor decays with the axial equilibrium (5.4).
    QUASI_LIMIT_CYCLE = "quasi_limit_cycle"
    #: The torsional oscillation decays (or stays the ripple an axial cycle forces).
    STABLE = "stable"
    #: The torsional oscillation grows but has not reached a stick in the window.
    GROWING = "growing"
    #: The bit never stopped but its speed varies beyond the tolerance (a live torsional mode).
    OSCILLATION = "oscillation"
    #: Axial stick-slip goes on, no torsional stick, the torsional mode extinct (section 6.1).
    ANTIRESONANCE = "antiresonance"
    #: No torsional stick and (almost) no axial stick in the window looked at.
    NO_AXIAL_STICK_SLIP = "no_axial_stick_slip"
    #: Operating maps, the bit never stopped but its speed swings beyond the steady severity.
    TORSIONAL_VIBRATION = "torsional_vibration"
    #: Operating maps, steady rotation and axial vibration (an axial limit cycle).
    AXIAL_VIBRATION_ONLY = "axial_vibration_only"
    #: Operating maps, steady rotation and steady penetration.
    SMOOTH = "smooth"

    # equal to its value as a str, so it must hash and print as one too
    __hash__ = str.__hash__
    __format__ = str.__format__

    def __str__(self) -> str:
        return self.value

    @classmethod
    def parse(cls, label: str) -> Regime:
        """The regime named ``label``: a value of this enum or one of :data:`LEGACY_LABELS`.

        Raises
        ------
        ValueError
            For any other label, listing the valid ones.
        """
        if isinstance(label, cls):
            return label
        label = str(label)
        try:
            return cls(LEGACY_LABELS.get(label, label))
        except ValueError:
            raise ValueError(f"unknown regime {label!r}; valid: "
                             f"{', '.join(r.value for r in cls)}") from None


#: The regimes of an operating map (:func:`drillsim.advise.field_regime`), in the order
#: of its rules: their index is the code a map stores and draws.
FIELD_REGIMES = (Regime.NOT_DRILLING, Regime.BOUNCING, Regime.STICK_SLIP,
                 Regime.TORSIONAL_VIBRATION, Regime.AXIAL_VIBRATION_ONLY, Regime.SMOOTH,
                 Regime.FAILED)

#: Labels of earlier versions of :func:`drillsim.antiresonance.late_torsion` (kept in
#: saved gallery data), and the value each one now has.
LEGACY_LABELS = {"torsional stick-slip": Regime.STICK_SLIP.value,
                 "torsional oscillation": Regime.OSCILLATION.value,
                 "no axial stick-slip": Regime.NO_AXIAL_STICK_SLIP.value,
                 "bounced": Regime.BOUNCING.value}
