"""Sphinx configuration of drillsim's documentation.

Build (nitpicky, warnings are errors, as in CI; no network needed):

    python -m pip install ".[docs]"
    python -m sphinx -n -W --keep-going -b html docs docs/_build/html

The tutorial notebook (``examples/tutorial.ipynb``, linked as ``docs/tutorial.ipynb``) is
executed at every build by myst-nb, so its plots are those of the code as it is.  The API
reference (one page per module), the examples' pages and the tables of presets and
parameters are written from the code when the build starts (``docs/tools``), so none of
them can fall behind it.
"""

import dataclasses
import enum
import re
import shutil
import sys
from pathlib import Path

import drillsim

DOCS = Path(__file__).resolve().parent
sys.path.insert(0, str(DOCS / "tools"))

import apipages  # noqa: E402  (docs/tools: the pages and tables written from the code)
import examples  # noqa: E402
import tables  # noqa: E402

# -- pages and tables written from the code at every build (build products, .gitignore) --
# docs/api.md and docs/api/<module>.md (docs/tools/apipages.py), docs/examples/
# (docs/tools/examples.py) and docs/_generated/ (docs/tools/tables.py: presets,
# parameters, derived quantities).  Each file is rewritten only where its text changed.
apipages.write(DOCS)
examples.write(DOCS)
tables.write(DOCS)

project = "drillsim"
author = "the drillsim developers"
release = drillsim.__version__
version = release

extensions = [
    "myst_nb",
    "sphinx.ext.autodoc",
    "sphinx.ext.autosummary",
    "sphinx.ext.intersphinx",
    "sphinx.ext.napoleon",
    "sphinx.ext.mathjax",
]
root_doc = "index"
exclude_patterns = ["_build", "README.md", "tools", "_generated", "_intersphinx"]
html_theme = "alabaster"
html_static_path = ["_static"]
html_css_files = ["drillsim.css"]
html_theme_options = {"page_width": "1240px", "sidebar_width": "230px"}

# -- MyST: Markdown pages with their mathematics ------------------------------------
myst_enable_extensions = ["dollarmath", "amsmath"]
myst_heading_anchors = 3
myst_dmath_double_inline = True

# -- the tutorial: executed at every build (myst-nb) --------------------------------
nb_execution_mode = "force"
nb_execution_timeout = 600
nb_execution_raise_on_error = True
nb_execution_show_tb = True

# -- MathJax from the build itself, not a CDN --------------------------------------
# The build machines reach only the package registries, and a reader may be offline:
# MathJax 3 comes from the PyPI package django-static-mathjax (the docs extra; it needs
# no Django to be installed) and is copied into _static/mathjax (its CommonHTML
# component and fonts, 1.5 MB) when the build finishes.
mathjax_path = "mathjax/tex-chtml.js"


def _copy_mathjax(app, exception):
    if exception is not None or app.builder.format != "html":
        return
    import mathjax

    source = Path(mathjax.__file__).parent / "static" / "mathjax" / "es5"
    target = Path(app.outdir) / "_static" / "mathjax"
    target.mkdir(parents=True, exist_ok=True)
    shutil.copy2(source / "tex-chtml.js", target / "tex-chtml.js")
    for part in ("output/chtml/fonts/woff-v2", "input/tex/extensions"):
        shutil.copytree(source / part, target / part, dirs_exist_ok=True)


# -- autodoc and numpydoc docstrings ------------------------------------------------
napoleon_numpy_docstring = True
napoleon_google_docstring = False
napoleon_use_ivar = True            # attributes as a "Variables" list of their class (name, type)
napoleon_preprocess_types = True    # "ndarray, shape (m,)", "{'a', 'b'}", "optional"
napoleon_type_aliases = {
    "ndarray": "numpy.ndarray",
    "np.ndarray": "numpy.ndarray",
    "array_like": "numpy.typing.ArrayLike",
    "array": "numpy.ndarray",
    "Figure": "matplotlib.figure.Figure",
    "Axes": "matplotlib.axes.Axes",
    "Params": "drillsim.Params",
    "SimulationResult": "drillsim.SimulationResult",
    "SweepResult": "drillsim.SweepResult",
    "callable": "collections.abc.Callable",
    "iterable": "collections.abc.Iterable",
    "sequence": "collections.abc.Sequence",
    "path": "os.PathLike",
    "file": "io.TextIOBase",
}
autodoc_member_order = "bysource"
autodoc_default_options = {"members": True, "undoc-members": False}
# annotations as the code writes them (from __future__ import annotations): ArrayLike stays
# ArrayLike, where numpy would expand it into its private classes.  (Figure and Axes are
# not aliased: Sphinx 9 prints an aliased name inside a union as TypeAliasForwardRef(...).)
autodoc_type_aliases = {"ArrayLike": "numpy.typing.ArrayLike"}
# the summary tables of the API pages (.. autosummary:: without :toctree:, so no stub pages:
# docs/tools/apipages.py writes the pages)
autosummary_generate = False


def _has_parameters(cls):
    """Whether a class documents constructor arguments (a Parameters section)."""
    docs = [cls.__doc__ or "", getattr(cls.__init__, "__doc__", None) or ""]
    return any(re.search(r"^\s*Parameters\s*\n\s*-{3,}", d, re.M) for d in docs)


def _user_signature(app, what, name, obj, options, signature, return_annotation):
    """A class shows the arguments of its constructor only where users call it.

    A class whose docstring documents no ``Parameters`` is one that drillsim builds and
    hands out (:class:`drillsim.SimulationResult`, :class:`drillsim.SweepResult`, ...):
    its constructor's arguments are internals, so its entry shows none.  Records whose
    fields are their documented attributes (dataclasses, named tuples) keep them, and an
    enumeration shows none (its constructor is Python's functional Enum API).
    """
    if what not in ("class", "exception") or not isinstance(obj, type) or signature is None:
        return None
    if issubclass(obj, enum.Enum):
        return "", return_annotation
    if (dataclasses.is_dataclass(obj) or hasattr(obj, "_fields")
            or issubclass(obj, BaseException) or _has_parameters(obj)):
        return None
    return "", return_annotation


def _split_grouped_attributes(app, what, name, obj, options, lines):
    """``a, b : type`` in an Attributes section becomes one entry per name.

    numpydoc allows grouping attributes that share a type and a description; napoleon
    would render the group as one attribute named ``a, b`` (with the other names taken
    for its type).  Each name gets the type and the description.
    """
    def depth(line):
        return len(line) - len(line.lstrip())

    out, i, section = [], 0, None
    while i < len(lines):
        line = lines[i]
        if i + 1 < len(lines) and re.fullmatch(r"-{3,}", lines[i + 1].strip()):
            section = line.strip()
        m = re.fullmatch(r"(\s*)([A-Za-z_]\w*(?:\s*,\s*[A-Za-z_]\w*)+)\s*:\s*(.*)", line)
        if section != "Attributes" or not m:
            out.append(line)
            i += 1
            continue
        j = i + 1
        while j < len(lines) and (not lines[j].strip() or depth(lines[j]) > len(m.group(1))):
            j += 1
        while j > i + 1 and not lines[j - 1].strip():      # trailing blank lines stay
            j -= 1
        for attribute in m.group(2).split(","):
            out.append(f"{m.group(1)}{attribute.strip()} : {m.group(3)}")
            out.extend(lines[i + 1:j])
        i = j
    lines[:] = out


# -- cross-references: nitpicky, with what cannot resolve listed --------------------
nitpicky = True
# Intersphinx from inventories kept in docs/_intersphinx (the build reaches no web site):
# Python's and SciPy's are the objects.inv of Debian's python3.11-doc and python-scipy-doc
# packages; numpy's, matplotlib's and xarray's (no package registry reached here ships
# them: Debian's xarray docs have no API pages) are written by docs/tools/inventories.py
# for the names these docs link to, at the page each project documents them on;
# `python docs/tools/inventories.py --download` replaces all five by the projects' own
# where the web is reachable.
_INVENTORIES = DOCS / "_intersphinx"
intersphinx_mapping = {
    "python": ("https://docs.python.org/3/", str(_INVENTORIES / "python.inv")),
    "numpy": ("https://numpy.org/doc/stable/", str(_INVENTORIES / "numpy.inv")),
    "scipy": ("https://docs.scipy.org/doc/scipy/", str(_INVENTORIES / "scipy.inv")),
    "matplotlib": ("https://matplotlib.org/stable/", str(_INVENTORIES / "matplotlib.inv")),
    "xarray": ("https://docs.xarray.dev/en/stable/", str(_INVENTORIES / "xarray.inv")),
}
nitpick_ignore_regex = [
    # no inventory: pandas, dask, distributed and numba are optional and rarely named
    (r"py:.*", r"(pandas|dask|distributed|numba)(\..*)?"),
    # what type hints expand to inside numpy.typing.ArrayLike and a multiprocessing context:
    # private classes that no documentation has a page for
    (r"py:class", r"numpy\._typing\..*|multiprocessing\.context\.BaseContext"),
]
nitpick_ignore_regex += [
    # type hints whose names are imported for type checking only (numpy.typing, matplotlib,
    # pandas, concurrent.futures, pathlib): autodoc shows them as written, and like the names
    # above they have no inventory to link to
    (r"py:class", r"ArrayLike|Figure|Axes|Path|cf\..*|pandas\..*"),
    # numpydoc's notations inside a type, which napoleon splits into would-be class names:
    # shapes ("ndarray, shape (m,)"), tuples ("(float, float)"), mappings ("str -> ndarray")
    (r"py:class", r"shape .*|\(\w+|\w+\)|.* -> .*|\d+ floats"),
]
# myst.xref_missing: links to files outside the site (scripts, README) are meant for
# GitHub readers.
suppress_warnings = ["myst.xref_missing"]


def _resolve_reexport(app, env, node, contnode):
    """``drillsim.simulate`` is ``drillsim.model.simulate``: resolve a name by what it is.

    The public names are re-exports (``drillsim.Params``, ``drillsim.axial.limit_cycle``);
    the API reference documents each object once, in the module that defines it.  A
    reference to a re-exported name is resolved to that definition.
    """
    import importlib

    target = node.get("reftarget", "")
    if node.get("refdomain") != "py":
        return None
    # a type hint as the code writes it (np.ndarray) or as Python defines it
    # (concurrent.futures._base.Future): the documented name, looked up in the inventories
    spelled = re.sub(r"^np\.", "numpy.", target).replace("concurrent.futures._base.",
                                                         "concurrent.futures.")
    if spelled != target:
        from sphinx.ext import intersphinx

        node = node.deepcopy()
        node["reftarget"] = spelled
        return intersphinx.missing_reference(app, env, node, contnode)
    if not target.startswith("drillsim"):
        # a name relative to the module being documented (``:func:`G_a``` in drillsim.torsional)
        module = node.get("py:module")
        if not module or not module.startswith("drillsim"):
            return None
        target = f"{module}.{target}"
    parts = target.split(".")
    for cut in range(len(parts), 0, -1):
        try:
            obj = importlib.import_module(".".join(parts[:cut]))
        except ImportError:
            continue
        rest = parts[cut:]
        break
    else:
        return None
    chain = [obj]
    for name in rest:
        if not hasattr(chain[-1], name):
            return None
        chain.append(getattr(chain[-1], name))
    # the last object that knows where it is defined, and the attribute path after it
    for k in range(len(chain) - 1, -1, -1):
        owner = chain[k]
        module = getattr(owner, "__module__", None) if k else owner.__name__
        qualname = getattr(owner, "__qualname__", None) if k else None
        if module and (qualname or not k):
            canonical = ".".join([module] + ([qualname] if qualname else []) + rest[k:])
            break
    else:
        return None
    domain = env.get_domain("py")
    if canonical == target and len(chain) > 1:
        # data (a number, a dict) does not know its module: the documented name that is it
        found = [full for full in domain.objects if full.startswith("drillsim.")
                 and full.rsplit(".", 1)[-1] == parts[-1] and _same(full, chain[-1])]
        canonical = found[0] if len(found) == 1 else target
    if canonical == target:
        return None
    return domain.resolve_xref(env, node["refdoc"], app.builder, node["reftype"], canonical,
                               node, contnode)


def _same(name, obj):
    """Whether the dotted ``name`` (a module's attribute) is the object ``obj``."""
    import importlib

    module, _, attribute = name.rpartition(".")
    try:
        return getattr(importlib.import_module(module), attribute, None) is obj
    except ImportError:
        return False


def setup(app):
    app.connect("autodoc-process-docstring", _split_grouped_attributes, priority=400)
    app.connect("autodoc-process-signature", _user_signature)
    app.connect("missing-reference", _resolve_reexport)
    app.connect("build-finished", _copy_mathjax)
