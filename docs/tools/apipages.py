"""The API reference: one page per module, written from the modules themselves.

``docs/conf.py`` calls :func:`write` when a build starts; it writes ``docs/api.md`` (the
index: the top-level names, then each group of modules as a summary table) and
``docs/api/<module>.md`` (one page per module: its docstring, a summary table of its
members, then each member).  The files are build products (``.gitignore``): what a page
lists is read from the module at every build, so a new function, class or module is on
its page without an edit here.  A new module goes into the group of its package
(:func:`sections`); a new top-level module into a last group, "Other modules", until it is
named in a group of :data:`SECTIONS` (``tests/test_docs_generated.py`` asks for that).

A page documents the names a module defines and documents (a docstring, or a ``#:``
comment for data), in the order of ``__all__`` where the module has one and of the
source otherwise, as autodoc would; a re-exported name is documented where it is
defined.  :data:`MEMBERS` narrows a few modules to the names meant for readers.
"""

from __future__ import annotations

import ast
import importlib
import inspect
import pkgutil
import re
from pathlib import Path

from pagefiles import write_pages

#: The groups of the index, in order: (heading, one sentence, modules).
SECTIONS = [
    ("Parameters and simulation", "A parameter set, a run and what it returns.",
     ["drillsim.params", "drillsim.model", "drillsim.result", "drillsim.dense",
      "drillsim.events", "drillsim.contact"]),
    ("Results as data", "A run as an xarray Dataset, a DataFrame, CSV or field units.",
     ["drillsim.export", "drillsim.protocol"]),
    ("Field units", "A rig (drill string, bit, rock) to the groups, and results back.",
     ["drillsim.field", "drillsim.units", "drillsim.scales", "drillsim.groups",
      "drillsim.field_results", "drillsim.growth", "drillsim.field.units", "drillsim.field.scales",
      "drillsim.field.groups", "drillsim.field.string", "drillsim.field.bit",
      "drillsim.field.rig", "drillsim.field.limits", "drillsim.field.results",
      "drillsim.field.growth", "drillsim.field.run", "drillsim.field.plot",
      "drillsim.field.boundaries", "drillsim.field.sensitivity"]),
    ("The fast axial subsystem", "Section 4: stability, the limit cycle and its approximation.",
     ["drillsim.axial", "drillsim.axial.stability", "drillsim.spectral",
      "drillsim.axial.approximation", "drillsim.axial.fast", "drillsim.axial.shooting",
      "drillsim.axial.agreement"]),
    ("The torsional dynamics", "Section 5: the friction law, linear damping, the reduced model.",
     ["drillsim.torsional", "drillsim.torsional.law", "drillsim.torsional.linear",
      "drillsim.torsional.reduced", "drillsim.torsional.diagnostics",
      "drillsim.torsional.comparison"]),
    ("Prescribed rotation and antiresonance", "Section 6.1.", ["drillsim.antiresonance"]),
    ("Regimes and cycles", "One vocabulary for what a run does.",
     ["drillsim.regimes", "drillsim.classify", "drillsim.cycles"]),
    ("Maps", "Sweeps over parameter grids, resumable and parallel, and their maps.",
     ["drillsim.sweeps", "drillsim.sweeps.engine", "drillsim.sweeps.grid",
      "drillsim.sweeps.cell", "drillsim.sweeps.store", "drillsim.sweeps.classify",
      "drillsim.sweeps.result", "drillsim.maps", "drillsim.boundaries"]),
    ("Periodic orbits, continuation and hysteresis", "Beyond the paper: docs/orbits.md.",
     ["drillsim.orbits", "drillsim.orbits.shooting", "drillsim.orbits.section",
      "drillsim.orbits.profile", "drillsim.orbits.krylov", "drillsim.orbits.measure",
      "drillsim.orbits.continuation", "drillsim.orbits.switching",
      "drillsim.orbits.equilibrium", "drillsim.orbits.hysteresis",
      "drillsim.orbits.attractors", "drillsim.orbits.diagram", "drillsim.orbits.findings"]),
    ("The top drive and its controller", "Beyond the paper: docs/control.md.",
     ["drillsim.control", "drillsim.control.top_drive", "drillsim.control.linear"]),
    ("The string above the bit", "Beyond the paper: docs/string.md.",
     ["drillsim.string", "drillsim.string.damping", "drillsim.string.line",
      "drillsim.string.build", "drillsim.string.chain", "drillsim.string.modes",
      "drillsim.string.continuum", "drillsim.string.damped", "drillsim.string.convergence",
      "drillsim.string.reduction", "drillsim.string.settings", "drillsim.string.system",
      "drillsim.string.driven", "drillsim.string.tuning", "drillsim.string.maps",
      "drillsim.string.profile",
      "drillsim.string.plot",
      "drillsim.string.linear"]),
    ("For drillers", "Operating maps, recommendations and reports.",
     ["drillsim.advise", "drillsim.advise.operating_map", "drillsim.advise.regimes",
      "drillsim.advise.recommend", "drillsim.advise.sensitivity",
      "drillsim.advise.startup", "drillsim.advise.agreement", "drillsim.advise.report",
      "drillsim.advise.plot", "drillsim.advise.html"]),
    ("The integrator core", "How a run is computed: docs/numerics.md and docs/architecture.md.",
     ["drillsim.integrator", "drillsim.arguments", "drillsim.driver", "drillsim.accuracy",
      "drillsim.kernel",
      "drillsim.kernel.layout", "drillsim.kernel.contact", "drillsim.kernel.systems",
      "drillsim.kernel.systems.drilling", "drillsim.kernel.systems.full",
      "drillsim.kernel.systems.rotation", "drillsim.kernel.systems.delay",
      "drillsim.kernel.systems.reduced", "drillsim.kernel.systems.top_drive",
      "drillsim.kernel.systems.string", "drillsim.kernel.systems.driven_string",
      "drillsim.kernel.table", "drillsim.kernel.state",
      "drillsim.kernel.thresholds", "drillsim.kernel.stepper", "drillsim.kernel.crossing",
      "drillsim.kernel.switching", "drillsim.kernel.buffers", "drillsim.kernel.loop",
      "drillsim.history", "drillsim.tables", "drillsim._jit"]),
    ("Claims, figures and the gallery", "The paper's figures, their claims and the gallery.",
     ["drillsim.drawing", "drillsim.drawing.style", "drillsim.drawing.notation",
      "drillsim.drawing.time_series", "drillsim.drawing.results", "drillsim.drawing.diagram",
      "drillsim.drawing.operating_map",
      "drillsim.claims", "drillsim.figures", "drillsim.figures.notation",
      "drillsim.figures.style", "drillsim.figures.axial", "drillsim.figures.maps",
      "drillsim.figures.torsional", "drillsim.figures.torsional.runs",
      "drillsim.figures.torsional.law", "drillsim.figures.torsional.std",
      "drillsim.figures.antiresonance", "drillsim.figures.orbits",
      "drillsim.figures.operating_map", "drillsim.figures.results", "drillsim.gallery",
      "drillsim.plotting"]),
]

#: Modules whose page shows only some of their documented names (the rest are
#: implementation pieces that the page's prose describes).
MEMBERS = {
    "drillsim.params": ["Params", "PRESETS"],
    "drillsim.model": ["simulate", "default_dt"],
    "drillsim.result": ["SimulationResult"],
    "drillsim.kernel.loop": ["run", "advance_to_grid", "advance_stick", "commit",
                             "apply_switch", "grid_target"],
    "drillsim.figures.torsional": ["GALLERY"],
    "drillsim._jit": [],
}

#: Modules left out: the command line (``drillsim --help``) and the private helpers.
LEFT_OUT = ("drillsim.__main__", "drillsim.cli")


def public_modules() -> list[str]:
    """Every module of drillsim that should have a page (no private module, no CLI)."""
    import drillsim

    names = []
    for info in pkgutil.walk_packages(drillsim.__path__, "drillsim."):
        parts = info.name.split(".")
        if info.name in LEFT_OUT or any(p.startswith("_") for p in parts[1:]):
            continue
        names.append(info.name)
    return sorted(names)


def sections() -> list[tuple[str, str, list[str]]]:
    """:data:`SECTIONS` with every public module not named there placed in a group.

    A module goes after the nearest package of it that a group names (a new system of
    the kernel joins the integrator core); one with none goes to "Other modules".
    """
    out = [(heading, sentence, list(modules)) for heading, sentence, modules in SECTIONS]
    listed = {m for _, _, modules in out for m in modules}
    other = []
    for name in public_modules():
        if name in listed:
            continue
        parents = [name.rsplit(".", k)[0] for k in range(1, name.count("."))]
        home = next((p for p in parents if p in listed), None)
        if home is None:
            other.append(name)
            continue
        modules = next(modules for _, _, modules in out if home in modules)
        modules.insert(modules.index(home) + 1 + sum(
            1 for m in modules[modules.index(home) + 1:] if m.startswith(home + ".")), name)
        listed.add(name)
    if other:
        out.append(("Other modules", "Modules not yet placed in a group.", other))
    return out


def _source(module) -> tuple[dict[str, int], dict[str, str]]:
    """The order of the module's top-level definitions and its documented data.

    Data is documented as autodoc reads it: ``#:`` comment lines just above the
    assignment, or a string just below it.  Returns ``name -> position`` and
    ``name -> documentation``.
    """
    path = inspect.getsourcefile(module)
    text = Path(path).read_text(encoding="utf-8")
    lines = text.splitlines()
    order, docs = {}, {}
    body = ast.parse(text).body
    for i, node in enumerate(body):
        if isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef, ast.ClassDef)):
            order.setdefault(node.name, len(order))
            continue
        targets = (node.targets if isinstance(node, ast.Assign) else
                   [node.target] if isinstance(node, ast.AnnAssign) else [])
        names = [e.id for t in targets for e in (t.elts if isinstance(t, ast.Tuple) else [t])
                 if isinstance(e, ast.Name)]
        for name in names:
            order.setdefault(name, len(order))
        comment, k = [], node.lineno - 2
        while k >= 0 and lines[k].strip().startswith("#:"):
            comment.insert(0, lines[k].strip()[2:].strip())
            k -= 1
        after = body[i + 1] if i + 1 < len(body) else None
        if not comment and isinstance(after, ast.Expr) and isinstance(
                getattr(after, "value", None), ast.Constant) and isinstance(after.value.value, str):
            comment = [inspect.cleandoc(after.value.value)]
        if comment:
            docs.update({name: "\n".join(comment) for name in names})
    return order, docs


def kind(obj) -> str:
    """The autodoc directive that documents ``obj``."""
    if inspect.isclass(obj):
        return "autoexception" if issubclass(obj, BaseException) else "autoclass"
    if inspect.isroutine(obj) or hasattr(obj, "py_func"):     # a numba dispatcher too
        return "autofunction"
    return "autodata"


def members(name: str) -> list[str]:
    """The names the page of module ``name`` documents, in autodoc's order."""
    module = importlib.import_module(name)
    if name in MEMBERS:
        return list(MEMBERS[name])
    order, documented = _source(module)
    candidates = getattr(module, "__all__", None)
    if candidates is None:
        candidates = [k for k in vars(module) if not k.startswith("_")]
        candidates.sort(key=lambda k: order.get(k, len(order)))
    chosen = []
    for member in candidates:
        obj = getattr(module, member, None)
        if inspect.ismodule(obj):
            continue
        if kind(obj) == "autodata":
            if member in documented:
                chosen.append(member)
        elif getattr(obj, "__module__", None) == name and (obj.__doc__ or "").strip():
            chosen.append(member)
    return chosen


def submodules(name: str) -> list[str]:
    """The modules of package ``name`` that have a page (its direct children)."""
    depth = name.count(".") + 1
    return [m for m in public_modules() if m.startswith(name + ".") and m.count(".") == depth]


def _sentence(text: str) -> str:
    """The first sentence of a docstring's first paragraph (the whole line if it has none)."""
    paragraph = " ".join(text.strip().split("\n\n")[0].split())
    match = re.match(r"(.+?[.!?])(?=\s+[A-Z(`:]|$)", paragraph)
    return match.group(1) if match else paragraph


def _first_line(obj) -> str:
    return _sentence(inspect.getdoc(obj) or "")


def module_page(name: str) -> str:
    """The Markdown (MyST) of module ``name``'s page."""
    module = importlib.import_module(name)
    lines = [f"# {name}", "", "```{eval-rst}", f".. automodule:: {name}", "   :no-members:", ""]
    children = submodules(name)
    if children:
        lines += [".. rubric:: Modules", ""] + module_table(children)
    names = members(name)
    if names:
        lines += [".. rubric:: Summary", "", ".. autosummary::", "   :nosignatures:", ""]
        lines += [f"   {member}" for member in names]
        lines.append("")
    for member in names:
        obj = getattr(module, member)
        lines.append(f".. {kind(obj)}:: {member}")
        if kind(obj) == "autodata" and len(repr(obj)) > 60:
            lines.append("   :no-value:")        # a table's repr is no documentation
        lines.append("")
    lines.append("```")
    return "\n".join(lines) + "\n"


def _qualified(line: str, module: str) -> str:
    """A docstring's first line with its roles' relative targets made absolute.

    ``:func:`from_physical``` in :mod:`drillsim.field.groups` is read there; in a table
    of another page it must say ``drillsim.field.groups.from_physical``.
    """
    def absolute(match):
        role, tilde, target = match.groups()
        if role in ("math", "ref", "doc", "term") or "." in target.split("(")[0][:1] or \
                target.startswith(("drillsim", "numpy", "scipy", "matplotlib", "xarray")):
            return match.group(0)
        return f":{role}:`{tilde or '~'}{module}.{target}`"

    return re.sub(r":(\w+):`(~?)([^`<]+)`", absolute, line)


def module_table(modules: list[str]) -> list[str]:
    """reST lines of a table of ``modules``: each linked, with its docstring's first line."""
    lines = [".. list-table::", "   :widths: 30 70", "   :class: api-table", ""]
    for name in modules:
        summary = _qualified(_first_line(importlib.import_module(name)), name)
        lines += [f"   * - :mod:`{name}`", f"     - {summary}"]
    return lines + [""]


def _documented_as(name: str) -> str | None:
    """Where the top-level name ``drillsim.<name>`` is documented (None: nowhere)."""
    import drillsim

    obj = getattr(drillsim, name)
    if kind(obj) != "autodata":
        return f"{obj.__module__}.{name}"
    for _, _, modules in sections():
        for module in modules:
            if getattr(importlib.import_module(module), name, None) is obj \
                    and name in members(module):
                return f"{module}.{name}"
    return None


_ROLES = {"autoclass": "class", "autoexception": "exc", "autofunction": "func", "autodata": "data"}


def names_table(names: list[str]) -> list[str]:
    """reST lines of a table of the top-level names: each linked to where it is documented,
    with its docstring's first line (or its ``#:`` comment's)."""
    import drillsim

    lines = [".. list-table::", "   :widths: 30 70", "   :class: api-table", ""]
    for name in names:
        where = _documented_as(name)
        if where is None:
            continue
        module = where.rpartition(".")[0]
        obj = getattr(drillsim, name)
        if kind(obj) == "autodata":
            summary = _sentence(_source(importlib.import_module(module))[1][name])
        else:
            summary = _first_line(obj)
        role = _ROLES[kind(obj)]
        lines += [f"   * - :{role}:`drillsim.{name}`", f"     - {_qualified(summary, module)}"]
    return lines + [""]


def index_page() -> str:
    """The Markdown of ``docs/api.md``: the top-level names and the groups of modules."""
    import drillsim

    top = [n for n in drillsim.__all__ if not inspect.ismodule(getattr(drillsim, n))]
    lines = ["# API reference", "",
             "One page per module, written from the docstrings at every build. The names "
             "most programs need are importable from the package itself:", "",
             "```{eval-rst}"] + names_table(top) + ["```", ""]
    for heading, sentence, modules in sections():
        lines += [f"## {heading}", "", sentence, "", "```{eval-rst}"]
        lines += module_table(modules)
        lines += ["```", ""]
    lines += ["```{toctree}", ":hidden:", ""]
    lines += [f"api/{m}" for _, _, modules in sections() for m in modules]
    lines += ["```", ""]
    return "\n".join(lines)


def pages() -> dict[str, str]:
    """Every generated file: its path relative to ``docs/`` and its text."""
    out = {"api.md": index_page()}
    for _, _, modules in sections():
        for name in modules:
            out[f"api/{name}.md"] = module_page(name)
    return out


def write(docs: Path) -> list[str]:
    """Write :func:`pages` under ``docs`` (a file only where its text changed); the paths."""
    return write_pages(docs, "api", pages())
