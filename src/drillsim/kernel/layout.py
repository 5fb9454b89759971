"""The kernel's vocabulary: models, modes, event kinds and slots, and the layout of its data.

The compiled kernel passes plain numbers and arrays; this module names them.  Every
constant is a module-level ``int``, which numba folds into the compiled code.

The data of one trajectory (owned by :class:`drillsim.integrator.Integrator`):

``p``
    the parameters, a tuple of floats indexed by ``P_*`` (:func:`parameter_vector`);
``tab``
    a uniform cubic-Hermite table (values, slopes) of an imposed function or of the
    reduced model's friction law (:mod:`drillsim.tables`);
``fs``, ``iss``
    the float and integer scalars of the run, indexed by ``F_*`` and ``I_*``: the time, the
    grid, the end, ..., and last the state ``(u, u', phi, phi', Q2, Qg, Qd, Qp, ...)`` from
    ``F_U`` on; the current mode, the work counters, ...;
``H, hidx``
    the history ring buffer (:mod:`drillsim.history`);
``BP, bidx``
    the queue of past switches still to be seen through the delay;
``rec``
    recorded samples, one row per quantity (rows ``R_*``), one column per sample;
``ev_t, ev_k``
    stored events (times and kind codes ``EV_*``; ``EV_USER0 + i`` for threshold ``i``);
``th``
    the user's thresholds on recorded quantities, one row each (columns ``TH_*``).
"""

import collections
import math

import numpy as np

from .._jit import njit_inline
from ..events import EventKind, Mode, Model, Status

# -- models: which system the kernel integrates ------------------------------------
#: the kernel's code of each system (:class:`~drillsim.events.Model`) in ``p[P_MODEL]``
FULL, ROTATION, DELAY, REDUCED, TOP_DRIVE, STRING, DRIVEN_STRING = range(7)
MODEL_CODES = {Model.FULL: FULL, Model.ROTATION: ROTATION, Model.DELAY: DELAY,
               Model.REDUCED: REDUCED, Model.TOP_DRIVE: TOP_DRIVE, Model.STRING: STRING,
               Model.DRIVEN_STRING: DRIVEN_STRING}

# -- modes ---------------------------------------------------------------------------
SLIP_DOWN, SLIP_UP, AXIAL_STICK, TORSIONAL_STICK = (int(m) for m in Mode)
MODE_NAMES = tuple(m.label for m in Mode)

# -- event kinds (codes in ev_k) -------------------------------------------------------
EV_AXIAL_STICK = 1       # X' reached 0 and the bit sticks axially
EV_SLIP_DOWN = 2         # into downward slip (from stick, or crossing X' = 0)
EV_SLIP_UP = 3           # into upward slip: wearflat contact lost
EV_TORSIONAL_STICK = 4   # Theta' reached 0: the bit stops
EV_TORSIONAL_SLIP = 5    # torque overcomes the reaction: the bit turns again
EV_BOUNCE = 6            # depth of cut reached 0: bit bouncing, run stops
EV_BREAKPOINT = 7        # a past switch seen through the delay (internal, not stored)
EV_ANGLE_STOP = 8        # the requested number of revolutions is reached (not stored)
EV_CUTOFF = 9            # reduced model: the speed crossed the law's cutoff
EV_THRESHOLD = 10        # a quantity crossed a user's threshold (stored as EV_USER0 + row)
N_EVENT_CODES = 11
#: ``ev_k`` of an event of the user's threshold in row ``i`` of the table ``th``
EV_USER0 = 64
#: event code -> public kind (the internal codes have none)
EVENT_KINDS = {
    EV_AXIAL_STICK: EventKind.AXIAL_STICK,
    EV_SLIP_DOWN: EventKind.SLIP_DOWN,
    EV_SLIP_UP: EventKind.SLIP_UP,
    EV_TORSIONAL_STICK: EventKind.TORSIONAL_STICK,
    EV_TORSIONAL_SLIP: EventKind.TORSIONAL_SLIP,
    EV_BOUNCE: EventKind.BOUNCE,
    EV_CUTOFF: EventKind.CUTOFF,
}
EVENT_CODES = {kind: code for code, kind in EVENT_KINDS.items()}

# -- event slots: one event function each, positive inside the current mode ------------
SLOT_AXIAL = 0          # slip: X' = 0 reached; axial stick: n Delta = 0 (lower bound of (2.15))
SLOT_AXIAL_UPPER = 1    # axial stick: n Delta = lam (upper bound of (2.15))
SLOT_ROTATION = 2       # Theta' = 0: the bit stops; in an integrated stick, the bit turns again
SLOT_BOUNCE = 3         # delta = 0 (2.19)
SLOT_BREAKPOINT = 4     # the delayed key passes the key of the next past switch
SLOT_REVOLUTIONS = 5    # the angle reaches the requested stop
SLOT_CUTOFF = 6         # a kink of the vector field: the reduced law's cutoff, the torque limit
SLOT_THRESHOLD = 7      # a recorded quantity reaches a user's threshold (the nearest of all)
NSLOT = 8

# -- the table of user thresholds th: one row per threshold ------------------------------
#: The columns, in order, are the recorded row ``R_*`` of the quantity, its level, the
#: direction that counts (+1 rising, -1 falling, 0 either), terminal (1.0 when the run
#: stops there), the side the quantity is on (+1 below the level, -1 above, 0 not yet
#: known, decided at the start of a run), the crossings counted, and the band (a few
#: units of round-off of the level) by which the quantity must pass the level to change
#: side
TH_ROW, TH_LEVEL, TH_DIRECTION, TH_TERMINAL, TH_SIDE, TH_COUNT, TH_BAND = range(7)
NTH = 7

# -- run status --------------------------------------------------------------------------
RUNNING, FINISHED, BOUNCED, STOPPED, FAIL_HISTORY, FAIL_ZENO, FAIL_NONFINITE = range(7)
STATUS_MESSAGES = (
    "running",
    "finished: reached the requested end",
    "bit bouncing: the depth of cut reached zero (2.19); the model stops being valid",
    "stopped on a requested event",
    "failed: the delayed point left the stored history (the step is longer than the delay?)",
    "failed: more than 64 mode switches within one step (chattering)",
    "failed: the state became non-finite",
)
#: status code -> :class:`~drillsim.events.Status` (``RUNNING`` never reaches a result)
STATUS_NAMES = (None, Status.FINISHED, Status.BOUNCED, Status.STOPPED, Status.FAILED,
                Status.FAILED, Status.FAILED)

# -- the parameter tuple p ---------------------------------------------------------------
P_N, P_PSI, P_BETA, P_LAM, P_W0, P_OMEGA0, P_V0, P_KAPPA, P_DTHETA, P_D0, P_TAU_N0, \
    P_MODEL, P_TX0, P_TDX, P_WC, P_T0, P_J, P_KP, P_KI, P_KT, P_TLIM, P_SCHEDULE = range(22)
NP = 22
#: The top drive's slots (:mod:`drillsim.kernel.systems.top_drive`): the nominal torque
#: ``T0``, the inertia ratio ``J / I``, the controller's gains on the speed error
#: (``kp``, ``ki``) and on the surface torque (``kt``), the motor's torque limit, and 1.0
#: when the speed set-point follows the table ``tab`` (0.0: it is ``omega0``)
TOP_DRIVE_SLOTS = (P_J, P_KP, P_KI, P_KT, P_TLIM, P_SCHEDULE)
#: The most fixed-interface modes the string system keeps (unused ones are zero)
STRING_MODES = 6
#: How many modes its axial line keeps at most (the modes that matter reach past the bit's
#: own axial frequency ``sqrt(n psi)``, ``docs/string.md``, "The axial string")
AXIAL_MODES = 12
# the string's slots, after the others (in its class's tuple only); the couplings, the
# squared frequencies and the surface torque's coefficients on the modes from P_S_COUPLING,
# P_S_W2 and P_S_TOP + 1 on, one per mode
P_S_MASS, P_S_STIFFNESS, P_S_SCHUR, P_S_MUD, P_S_INTERNAL = range(NP, NP + 5)
P_S_COUPLING = NP + 5
P_S_W2 = P_S_COUPLING + STRING_MODES
P_S_TOP = P_S_W2 + STRING_MODES
#: The length of the string's parameter tuple
NP_STRING = P_S_TOP + 1 + STRING_MODES
#: The string's slots (:mod:`drillsim.kernel.systems.string`), in order the bit's reduced
#: inertia ``a`` and stiffness ``k_b`` (over ``I`` and ``C``), ``1 / (a - c.c)``, the mud's decay
#: rate and the steel's retardation time (in the paper's time), the modes' inertial
#: couplings to the bit ``c_j``, their squared frequencies ``w_j^2``, and the surface
#: torque's coefficients on the bit's angle and on each mode (``docs/string.md``)
STRING_SLOTS = tuple(range(NP, NP_STRING))
# the driven string's slots, after the string's (in its class's tuple only); the top's
# couplings to the modes from P_D_COUPLING on, one per mode
P_D_MASS, P_D_BIT = NP_STRING, NP_STRING + 1
P_D_COUPLING = NP_STRING + 2
P_D_INV_TOP, P_D_INV_CROSS, P_D_INV_BIT, P_D_HELD_CROSS, P_D_HELD_INV = range(
    P_D_COUPLING + STRING_MODES, P_D_COUPLING + STRING_MODES + 5)
#: The length of the driven string's parameter tuple
NP_DRIVEN_STRING = P_D_HELD_INV + 1
#: The driven string's own slots (:mod:`drillsim.kernel.systems.driven_string`), in order
#: the string's inertia carried by the top's static shape (over ``I``), its inertial
#: coupling to the bit's coordinate and to each mode, the inverse of the boundary's Schur
#: complement (its top-top, top-bit and bit-bit entries), and, for a held bit, the
#: top-bit entry of that complement and the inverse of its top-top entry
#: (``docs/string.md``, "A top drive on the string"); the top drive's own values are in
#: :data:`TOP_DRIVE_SLOTS`, the string's in :data:`STRING_SLOTS`
DRIVEN_STRING_SLOTS = tuple(range(NP_STRING, NP_DRIVEN_STRING))
# the axial line's slots, after the driven string's (in the classes of the strings with
# their axial line only, AXIAL_CLASSES): its bit's reduced mass and stiffness, its Schur
# complement's inverse, its mud and steel, then its modes' couplings and squared
# frequencies from P_A_COUPLING and P_A_W2 on, one per mode
P_A_MASS, P_A_STIFFNESS, P_A_SCHUR, P_A_MUD, P_A_INTERNAL = range(NP_DRIVEN_STRING,
                                                                  NP_DRIVEN_STRING + 5)
P_A_COUPLING = P_A_INTERNAL + 1
P_A_W2 = P_A_COUPLING + AXIAL_MODES
#: The length of the parameter tuple of a string with its axial line
NP_AXIAL = P_A_W2 + AXIAL_MODES
#: The axial line's slots (:mod:`drillsim.kernel.systems.axial_line`): in order the bit's
#: reduced mass ``a`` and stiffness ``k_b`` (over ``M`` and ``M / time^2``),
#: ``1 / (a - c.c)``, the mud's decay rate and the steel's retardation time, the modes'
#: couplings to the bit and their squared frequencies (``docs/string.md``, "The axial
#: string"; a stiff-top string's class has the driven string's slots too, unused, so that
#: these are at the same place in both)
AXIAL_SLOTS = tuple(range(NP_DRIVEN_STRING, NP_AXIAL))

# -- float scalars fs ----------------------------------------------------------------------
F_T, F_GRID0, F_DT, F_TEND, F_THETA_STOP, F_TEXIT, F_ND, F_TBOUNCE, F_T_AXIAL_STICK, \
    F_T_TORSIONAL_STICK, F_SIDE, F_DPHI_MIN, F_DPHI_MAX, F_W_MIN, F_W_MAX, F_ROOT0, F_ROOT1, \
    F_ROOT2, F_ROOT3, F_ROOT_NEXT, F_U = range(21)
#: ``F_ROOT0..F_ROOT3``: the keys of the last four torsional sticks entered while the bit
#: moved axially (a ring, ``F_ROOT_NEXT`` the next slot to write; NaN: empty).  The delay
#: brings each back as a square-root point of the delayed state, which the loop approaches
#: with graded steps (``graded_step`` of :mod:`drillsim.kernel.loop`)
N_ROOTS = 4
#: ``F_W_MIN``, ``F_W_MAX``: the extremes over a segment of the quantity the system watches
#: (:func:`~drillsim.kernel.systems.watched`: the top drive's surface torque)
#: The state ``y``, kept in ``fs`` from ``F_U`` on (so ``fs`` has ``F_U + NSTATE`` items for a
#: system with ``NSTATE`` states, :func:`state_length`): the bit's four ``(u, u', phi, phi')``,
#: the running integrals ``Q2 = int phi'^2``, ``Qg = int g``, ``Qd = int n Delta`` (the depth
#: of cut's excess) and ``Qp = int (torque on bit) Theta'`` (the rotary work at the bit), then
#: the system's own states from ``F_X0`` on (the top drive's angle and speed, its
#: controller's integral and the motor's work).  A vector field never reads the integrals
#: ``Q*`` (they are outputs).
F_DU, F_PHI, F_DPHI, F_Q2, F_QG, F_QD, F_QP, F_X0 = range(F_U + 1, F_U + 9)
#: The length of the states every system has (the bit's and the integrals), the whole
#: state of the paper's systems
NSTATE = 8
#: The length of the top drive's state, with its four own
NSTATE_TOP_DRIVE = 12
#: The length of the torsional string's states (the bit's and the integrals, the kept
#: modes' coordinates and rates, ``STRING_MODES`` each from ``F_X0`` on, the contact's
#: work on the string and the string's dissipation)
NSTATE_TORSIONAL = NSTATE + 2 * STRING_MODES + 2
#: The axial line's block (:mod:`drillsim.kernel.systems.axial_line`), in the state of a
#: string with its axial line, after the rest: three integrals (the contact's work on the
#: line, its dissipation, the work of the impulses that stop the bit), then the line's
#: modes' coordinates and rates, ``AXIAL_MODES`` each; a string without the line has none
AXIAL_INTEGRALS = 3
#: The length of the axial line's block (its three integrals, its modes)
NSTATE_AXIAL = AXIAL_INTEGRALS + 2 * AXIAL_MODES
#: The length of the string's state (without an axial line)
NSTATE_STRING = NSTATE_TORSIONAL
#: The length of the driven string's state (the torsional string's, then the top drive's
#: four, its angle and speed, the controller's integral and the motor's work, as
#: :data:`NSTATE_TOP_DRIVE`'s, from :data:`F_TOP_DRIVEN` on, and the motor's work on the
#: string about nominal drilling, ``int (T_m - T0) chi'``), without an axial line
NSTATE_DRIVEN_STRING = NSTATE_TORSIONAL + 5
#: Where the driven string's top-drive states start in ``fs``
F_TOP_DRIVEN = F_U + NSTATE_TORSIONAL
#: Where the axial block starts in the state of the string and of the driven string
AXIAL_STRING, AXIAL_DRIVEN_STRING = NSTATE_TORSIONAL, NSTATE_TORSIONAL + 5
# -- the kernels' classes of p ------------------------------------------------------------
#: The names of the parameter tuple's items, in order (the fields of its classes)
P_FIELDS = ("n", "psi", "beta", "lam", "W0", "omega0", "v0", "kappa", "dtheta", "d0", "tau_n0",
            "model", "table_x0", "table_dx", "cutoff", "T0", "j", "kp", "ki", "kt",
            "torque_limit", "schedule")


def _kernel_parameters(name, systems, nstate, fields=P_FIELDS):
    """The class of the parameter tuple of one compiled kernel: a named tuple whose type
    tells numba the systems compiled into that kernel (``SYSTEMS``, their codes; the one
    of a run is ``p[P_MODEL]``, ``MODEL_SLOT``) and their state's length (``NSTATE``), so
    that the kernel is compiled once per class (``drillsim._jit.per_system``)."""
    cls = collections.namedtuple(name, fields, module=__name__)
    cls.SYSTEMS = systems
    cls.MODEL_SLOT = P_MODEL
    cls.NSTATE = nstate
    return cls


#: One kernel for the paper's four systems, which share the state of 8 (the choice among
#: them, at run time, costs little), and one for the top drive with its 12
PaperParameters = _kernel_parameters("PaperParameters", (FULL, ROTATION, DELAY, REDUCED), NSTATE)
TopDriveParameters = _kernel_parameters("TopDriveParameters", (TOP_DRIVE,), NSTATE_TOP_DRIVE)
#: The string's kernel, its tuple longer by the string's slots (:data:`STRING_SLOTS`)
StringParameters = _kernel_parameters(
    "StringParameters", (STRING,), NSTATE_STRING,
    P_FIELDS + ("mass", "stiffness", "schur", "mud", "internal")
    + tuple(f"{name}{j}" for name in ("coupling", "w2") for j in range(STRING_MODES))
    + tuple(f"top{j}" for j in range(STRING_MODES + 1)))
#: The driven string's kernel, the string's tuple and its own slots
#: (:data:`DRIVEN_STRING_SLOTS`), with the top drive's state
DrivenStringParameters = _kernel_parameters(
    "DrivenStringParameters", (DRIVEN_STRING,), NSTATE_DRIVEN_STRING,
    StringParameters._fields + ("top_mass", "top_bit")
    + tuple(f"top_coupling{j}" for j in range(STRING_MODES))
    + ("inv_top", "inv_cross", "inv_bit", "held_cross", "held_inv"))
#: The two strings' kernels with their axial line: the tuples longer by its slots
#: (:data:`AXIAL_SLOTS`), the state by its block (:data:`NSTATE_AXIAL`).  Kernels of their
#: own (``AXIAL_LINE``, settled by ``drillsim._jit.per_system``), so that a string without
#: the line pays nothing for it (a longer tuple alone costs 14 % on a run)
_AXIAL_FIELDS = (DrivenStringParameters._fields
                 + ("axial_mass", "axial_stiffness", "axial_schur", "axial_mud", "axial_internal")
                 + tuple(f"axial_{name}{j}" for name in ("coupling", "w2")
                         for j in range(AXIAL_MODES)))
AxialStringParameters = _kernel_parameters(
    "AxialStringParameters", (STRING,), NSTATE_STRING + NSTATE_AXIAL, _AXIAL_FIELDS)
AxialDrivenStringParameters = _kernel_parameters(
    "AxialDrivenStringParameters", (DRIVEN_STRING,), NSTATE_DRIVEN_STRING + NSTATE_AXIAL,
    _AXIAL_FIELDS)
AxialStringParameters.AXIAL_LINE = AxialDrivenStringParameters.AXIAL_LINE = True
#: The parameter tuple's class of each system (indexed by its code), which sets the
#: kernel it is compiled into and its state's length.  A new system joins a kernel of its
#: state's length or has its own class (``docs/architecture.md``)
PARAMETER_CLASSES = (PaperParameters, PaperParameters, PaperParameters, PaperParameters,
                     TopDriveParameters, StringParameters, DrivenStringParameters)
#: The class of each string system with its axial line (:data:`PARAMETER_CLASSES`'s without)
AXIAL_CLASSES = {STRING: AxialStringParameters, DRIVEN_STRING: AxialDrivenStringParameters}

# -- integer scalars iss ------------------------------------------------------------------
I_MODE, I_STATUS, I_K, I_RECORD_EVERY, I_STOP_MASK, I_NREC, I_NEV, I_EV_MAX, I_BUDGET, \
    I_GROW, I_STEPS, I_RHS, I_SWITCHES, I_BREAKPOINTS, I_LOCATE_ITERS, I_EVENTS, \
    I_COUNT0 = range(17)
NI = I_COUNT0 + N_EVENT_CODES     # iss[I_COUNT0 + code]: events of each code

#: ``iss[I_MODE]`` before the first step: the kernel decides the initial mode itself
MODE_UNSET = -1

# -- recorded columns -----------------------------------------------------------------------
R_T, R_U, R_DU, R_PHI, R_DPHI, R_TAUN, R_G, R_DELTA, R_WOB, R_TORQUE, R_MODE, \
    R_TOP_SPEED, R_MOTOR_TORQUE, R_SURFACE_TORQUE, R_INTEGRAL = range(15)
#: The rows every system records; the top drive records the four after them too (its
#: speed, the motor torque, the surface torque and the controller's integral), so a
#: record has ``NR`` or ``NR_TOP_DRIVE`` rows (:func:`record_rows`)
NR = 11
#: The rows a top drive's record has (the bit's and its four)
NR_TOP_DRIVE = 15
# the string's own rows: the modes' coordinates and rates, its two integrals
R_MODAL = NR_TOP_DRIVE
R_STRING_WORK = R_MODAL + 2 * STRING_MODES
R_STRING_DISSIPATION = R_STRING_WORK + 1
#: The motor's work on the string about nominal drilling (a driven string's energy
#: balance's term, ``docs/string.md``; NaN under the stiff top)
R_TOP_WORK = R_STRING_DISSIPATION + 1
#: The rows a string's record has (the top drive's, with the surface torque and, for a
#: driven string, its controller's; the modes' coordinates and rates from ``R_MODAL`` on,
#: ``STRING_MODES`` each; the contact's work on the string and the string's dissipation;
#: the motor's work), without an axial line; with one, its block's :data:`NSTATE_AXIAL`
#: more (:func:`record_rows`), as its state
NR_STRING = R_TOP_WORK + 1
R_AXIAL_WORK, R_AXIAL_DISSIPATION, R_AXIAL_IMPULSES = range(NR_STRING, NR_STRING + 3)
R_AXIAL_MODAL = NR_STRING + AXIAL_INTEGRALS

#: more switches than this within one grid step is reported as chattering
MAX_SWITCHES_PER_STEP = 64
#: at most this many graded sub-steps towards a square-root point within one grid step
#: (``graded_step`` of :mod:`drillsim.kernel.loop`; about ``dt**-0.7 / 0.3`` are needed)
MAX_GRADED_PER_STEP = 512


def parameter_class(model, axial=False):
    """The parameter tuple's class of ``model`` (:data:`PARAMETER_CLASSES`; a string's with
    its axial line, ``axial``, :data:`AXIAL_CLASSES`)."""
    code = MODEL_CODES[Model(model)]
    if axial:
        if code not in AXIAL_CLASSES:
            raise ValueError(f"axial: {Model(model).value} has no axial line")
        return AXIAL_CLASSES[code]
    return PARAMETER_CLASSES[code]


def state_length(model, axial=False):
    """The length of the state of ``model`` (``NSTATE`` of :func:`parameter_class`)."""
    return parameter_class(model, axial).NSTATE


def record_rows(model, axial=False):
    """The rows a record of ``model`` has (:data:`NR`, :data:`NR_TOP_DRIVE` or, for the
    strings, :data:`NR_STRING` and with an axial line :data:`NSTATE_AXIAL` more)."""
    model = Model(model)
    if model in (Model.STRING, Model.DRIVEN_STRING):
        return NR_STRING + (NSTATE_AXIAL if axial else 0)
    return NR_TOP_DRIVE if model is Model.TOP_DRIVE else NR


def top_states(model):
    """Where the top drive's four states start in ``fs`` for ``model`` (``F_X0`` for
    the lumped top drive, :data:`F_TOP_DRIVEN` for the driven string), or None without a
    controlled top drive."""
    model = Model(model)
    if model is Model.TOP_DRIVE:
        return F_X0
    return F_TOP_DRIVEN if model is Model.DRIVEN_STRING else None


def parameter_vector(params, model=Model.FULL, table_x0=0.0, table_dx=1.0, cutoff=np.inf,
                     top_drive=None, string=None, axial=None):
    """The kernel's parameters for a :class:`~drillsim.params.Params`, as a tuple of the
    system's class (:data:`PARAMETER_CLASSES`).

    ``top_drive`` is ``(J / I, kp, ki, kt, torque limit, schedule)``
    (:data:`TOP_DRIVE_SLOTS`), read by the top-drive system only, or None (no top drive);
    ``string`` the string's values in the order of :data:`STRING_SLOTS`
    (:meth:`drillsim.string.StringSystem.kernel_values`), followed for the driven string
    by its own in the order of :data:`DRIVEN_STRING_SLOTS`
    (:meth:`drillsim.string.DrivenString.kernel_values`), or None; ``axial`` the axial
    line's values in the order of :data:`AXIAL_SLOTS`
    (:meth:`drillsim.string.AxialString.kernel_values`), which choose the string's kernel
    with its axial line (:func:`parameter_class`), or None.  A tuple of floats is
    passed to compiled functions by value; an array would cost a reference-count update
    at every call of the hot loop.
    """
    cls = parameter_class(model, axial is not None)
    p = np.zeros(len(cls._fields))
    p[P_N] = params.n
    p[P_PSI] = params.psi
    p[P_BETA] = params.beta
    p[P_LAM] = params.lam
    p[P_W0] = params.W0
    p[P_OMEGA0] = params.omega0
    p[P_V0] = params.v0
    p[P_KAPPA] = params.v0 / params.omega0
    p[P_DTHETA] = 2.0 * math.pi / params.n
    p[P_D0] = params.W0 - params.lam
    p[P_TAU_N0] = params.tau_n0
    p[P_MODEL] = MODEL_CODES[Model(model)]
    p[P_TX0] = table_x0
    p[P_TDX] = table_dx
    p[P_WC] = cutoff
    p[P_T0] = params.T0
    p[P_TLIM] = np.inf
    for slot, value in zip(TOP_DRIVE_SLOTS, top_drive or ()):
        p[slot] = value
    for slot, value in zip(STRING_SLOTS + DRIVEN_STRING_SLOTS, string or ()):
        p[slot] = value
    for slot, value in zip(AXIAL_SLOTS, axial or ()):
        p[slot] = value
    return cls(*(float(v) for v in p))


@njit_inline
def event_tol(dt):
    """Time tolerance to which events are located: ``dt**5``.

    Below the local error ``O(dt^5)`` of an RK4 step, so event location never
    limits the global order 4.  The bracket is floored at 4e-16 of the step.
    """
    return dt ** 5
