"""Optional numba compilation of the scalar kernels.

The integrator's kernels are written once, as plain scalar Python over numpy
arrays.  When numba is installed (``pip install drillsim[fast]``) they are
compiled in nopython mode and cached on disk (``~/.cache/drillsim/numba-<hash of
the kernel sources>``, or ``$NUMBA_CACHE_DIR/numba-<hash>`` when that is set), so a
second process loads them instead of compiling again.  Without numba, or with
``NUMBA_DISABLE_JIT=1`` or ``DRILLSIM_DISABLE_NUMBA=1`` in the environment, the very
same functions run as ordinary Python.

Two decorators specialise the kernel at compile time (``docs/numerics.md``):
``per_system`` compiles a function once per kernel (a class of the parameter tuple), the
other kernels' systems' branches removed before numba types them, and ``unrolled``
writes an elementwise operation on a tuple out for the tuple's length.  Both leave the
function an ordinary Python function that does the same thing without numba.
"""

import ast
import dis
import inspect
import os
import textwrap

__all__ = ["njit", "njit_inline", "per_system", "unrolled", "NUMBA_ENABLED"]

_disabled = os.environ.get("DRILLSIM_DISABLE_NUMBA", "") not in ("", "0")

try:
    if _disabled:
        raise ImportError
    import numba as _numba
    from numba import extending as _extending
except ImportError:  # pure-Python path
    _numba = None

NUMBA_ENABLED = _numba is not None and not _numba.config.DISABLE_JIT

#: the compiled sources, relative to the package: their hash keys the cache directory
_KERNEL_SOURCES = ("_jit.py", "events.py", "history.py", "kernel")


def kernel_source_files() -> list:
    """The compiled sources whose hash keys the cache directory: ``_KERNEL_SOURCES``, a
    folder with every ``.py`` file below it (its subpackages too, e.g. ``kernel/systems``),
    in a fixed order."""
    here = os.path.dirname(os.path.abspath(__file__))
    files = []
    for name in _KERNEL_SOURCES:
        path = os.path.join(here, name)
        if not os.path.isdir(path):
            files.append(path)
            continue
        for folder, subfolders, names in os.walk(path):
            subfolders.sort()
            files += [os.path.join(folder, f) for f in sorted(names) if f.endswith(".py")]
    return files


def _cache_dir():
    """A cache directory keyed by the kernels' sources, under ``NUMBA_CACHE_DIR`` if set.

    numba checks a cached function against its own file only: after an edit of
    ``history.py`` alone, the loop's cache would still hold the old history code, and
    a change of the compile options in this file (``KERNEL_OPTIONS``) would not be seen
    at all.  Keying the directory by a hash of all kernel sources rules that out.
    """
    import hashlib

    digest = hashlib.sha256()
    for file in kernel_source_files():
        with open(file, "rb") as f:
            digest.update(f.read())
    base = os.environ.get("NUMBA_CACHE_DIR") or os.path.join(
        os.environ.get("XDG_CACHE_HOME") or os.path.join(os.path.expanduser("~"), ".cache"),
        "drillsim")
    path = os.path.join(base, "numba-" + digest.hexdigest()[:16])
    try:
        os.makedirs(path, exist_ok=True)
        probe = os.path.join(path, ".writable")
        with open(probe, "w"):
            pass
    except OSError:
        return None
    return path


if NUMBA_ENABLED:
    _dir = _cache_dir()
    if _dir is not None:
        _numba.config.CACHE_DIR = _dir


#: Options of every compiled kernel function.  ``_nrt=False`` switches numba's reference
#: counting of arrays off: with it on, every array passed to a compiled call, or
#: assigned, costs an atomic increment and decrement, which took 60 % of the kernel's
#: time (profiled with perf: ``NRT_incref``/``NRT_decref``).  The kernel can do without:
#: it allocates no array (its buffers are grown by the driver between calls, see
#: :mod:`drillsim.kernel.buffers`), and the arrays it receives are kept alive by the
#: Python objects that own them for the whole call.
KERNEL_OPTIONS = dict(cache=True, nogil=True, _nrt=False)
#: The same for the implementations of :func:`per_system` and :func:`unrolled` (cached
#: within the kernel functions that call them)
_OVERLOAD_OPTIONS = dict(nogil=True, _nrt=False)


def njit(func):
    """Compile ``func`` with numba (nopython, cached, no reference counting) when available."""
    if _numba is None:
        return func
    return _numba.njit(**KERNEL_OPTIONS)(func)


def njit_inline(func):
    """Like :func:`njit`, and inlined by numba into every caller (at numba's IR level).

    For the small helpers of the hot loop, which LLVM would not always inline; numba's
    inlining costs compile time, so it is kept for what runs at every step.
    """
    if _numba is None:
        return func
    return _numba.njit(inline="always", **KERNEL_OPTIONS)(func)


def per_system(func):
    """Compile ``func`` once per kernel: its branches on the systems of other kernels removed.

    ``func`` takes the parameter tuple ``p`` (:func:`~drillsim.kernel.layout.parameter_vector`),
    whose class names the systems compiled into one kernel (``SYSTEMS``, their codes;
    ``MODEL_SLOT``, where ``p`` holds its system's code), and compares the system's code,
    written ``MODEL``, with the codes of the systems (``MODEL == FULL``).  A copy of
    ``func`` is made per class in which each such comparison is settled where it can be:
    ``True`` or ``False`` for a system of another kernel, or for the one system of a kernel
    of one, and ``p[MODEL_SLOT] == FULL`` (a choice at run time) among the systems of one
    kernel.  numba drops the dead branches before it types the copy, so a kernel never
    compiles, nor runs, the other kernels' code, and each kernel has its own state length.
    For numba the copy is the implementation (an ``overload``) of a call of ``func`` with
    that type of ``p``.  The name ``AXIAL_LINE`` is settled the same way, to the class's
    ``AXIAL_LINE`` (False if it has none): whether the kernel integrates a string's axial
    line, whose parameters only its classes have.

    Called from an ordinary compiled function, the copy is a compiled call (which LLVM
    inlines where it pays).  Called from another :func:`per_system` function, it is
    inlined by numba into that function's copy for the same class (the copy's global of
    the callee is the callee's copy, compiled ``inline="always"`` like :func:`njit_inline`):
    the hot path (:func:`drillsim.kernel.stepper.rk4` and the vector field, the delayed
    term it calls) is one function per kernel, as it was one function for all systems.
    Inlined instead by numba's ``overload(inline="always")``, the loop came out wrong
    (numba 0.68 warned that a variable was "not in scope", and a stick's end state went
    stale) and compiled twice as slowly.

    A closure over the system's functions would do the same but defeat the on-disk
    cache (numba keys a closure by a pickle of its cells, which for a compiled function
    holds a new id in every process); a type keyed by a class is found again
    (``docs/performance.md``).
    """
    signature = inspect.signature(func)
    at = list(signature.parameters).index("p")
    copies, inlined = {}, {}

    def specialised(cls):
        key = (cls.SYSTEMS, cls.MODEL_SLOT, _axial_line(cls))
        if key not in copies:
            scope = dict(func.__globals__)
            for name in _globals_read(func):
                inner = getattr(scope.get(name), "inlined_copy", None)
                if inner is not None:
                    scope[name] = inner(cls)
            copies[key] = _settled_copy(func, scope, cls.SYSTEMS, cls.MODEL_SLOT,
                                        _axial_line(cls))
        return copies[key]

    def inlined_copy(cls):
        key = (cls.SYSTEMS, cls.MODEL_SLOT, _axial_line(cls))
        if key not in inlined:
            inlined[key] = (_numba.njit(inline="always", **_OVERLOAD_OPTIONS)(specialised(cls))
                            if NUMBA_ENABLED else specialised(cls))
        return inlined[key]

    def dispatch(*args):
        return specialised(type(args[at]))(*args)

    dispatch.__signature__ = signature
    dispatch.__name__, dispatch.__qualname__ = func.__name__, func.__qualname__
    dispatch.__doc__, dispatch.__module__ = func.__doc__, func.__module__
    dispatch.inlined_copy = inlined_copy
    if NUMBA_ENABLED:
        def typer(*args):
            return specialised(args[at].instance_class)

        typer.__signature__ = signature
        _extending.overload(dispatch, jit_options=_OVERLOAD_OPTIONS)(typer)
    return dispatch


def _axial_line(cls):
    """Whether the kernel of ``cls`` integrates a string's axial line (``AXIAL_LINE``)."""
    return bool(getattr(cls, "AXIAL_LINE", False))


class _SettleModel(ast.NodeTransformer):
    """``MODEL == CODE`` settled for a kernel of ``systems``, and ``AXIAL_LINE`` for one
    with or without a string's axial line (see :func:`per_system`)."""

    def __init__(self, scope, systems, slot, axial_line):
        self.scope, self.systems, self.slot = scope, systems, slot
        self.axial_line = axial_line

    def visit_Compare(self, node):
        if (isinstance(node.left, ast.Name) and node.left.id == "MODEL"
                and len(node.ops) == 1 and isinstance(node.ops[0], (ast.Eq, ast.NotEq))
                and isinstance(node.comparators[0], ast.Name)):
            code = self.scope[node.comparators[0].id]
            if len(self.systems) == 1 or code not in self.systems:
                equal = code in self.systems
                return ast.copy_location(
                    ast.Constant(equal if isinstance(node.ops[0], ast.Eq) else not equal), node)
        return self.generic_visit(node)

    def visit_Name(self, node):
        if node.id == "AXIAL_LINE":
            return ast.copy_location(ast.Constant(self.axial_line), node)
        if node.id != "MODEL":
            return node
        return ast.copy_location(ast.Subscript(value=ast.Name("p", ast.Load()),
                                               slice=ast.Constant(self.slot), ctx=ast.Load()),
                                 node)


def _settled_copy(func, scope, systems, slot, axial_line):
    """``func`` compiled again from its source with ``MODEL`` settled for ``systems`` and
    ``AXIAL_LINE`` for ``axial_line``."""
    lines, first = inspect.getsourcelines(func)
    tree = ast.parse(textwrap.dedent("".join(lines)))
    ast.increment_lineno(tree, first - 1)
    tree.body[0].decorator_list = []
    tree = ast.fix_missing_locations(_SettleModel(scope, systems, slot, axial_line).visit(tree))
    exec(compile(tree, inspect.getsourcefile(func), "exec"), scope)
    copy = scope[func.__name__]
    copy.__qualname__ = func.__qualname__
    return copy


def _globals_read(func):
    """The global names ``func`` reads (not its attribute names, which share ``co_names``)."""
    return {ins.argval for ins in dis.get_instructions(func) if ins.opname == "LOAD_GLOBAL"}


def unrolled(element, length, summed=False):
    """Compile the decorated elementwise tuple operation written out for each length.

    ``element`` is the expression of item ``i`` of the result (``{i}`` where the index
    goes, e.g. ``"y[{i}] + c * k[{i}]"``) in the decorated function's arguments, and
    ``length(*types)`` gives the result's length from numba's types of the arguments.
    With ``summed`` the result is the items' sum ``0.0 + item_0 + item_1 + ...``, added
    in that order (a sum over a tuple of any length, none included, which a loop that
    indexes an empty tuple cannot be typed for).  numba has no tuple comprehension; the
    decorated function is the Python version.
    """
    def decorate(func):
        if NUMBA_ENABLED:
            names = ", ".join(inspect.signature(func).parameters)

            def typer(*args):
                items = [element.format(i=i) for i in range(length(*args))]
                body = (" + ".join(["0.0"] + items) if summed
                        else "(" + "".join(item + ", " for item in items) + ")")
                scope = {}
                exec(f"def written_out({names}):\n    return {body}\n", scope)
                return scope["written_out"]

            typer.__signature__ = inspect.signature(func)
            _extending.overload(func, inline="always", jit_options=_OVERLOAD_OPTIONS)(typer)
        return func
    return decorate
