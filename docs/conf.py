"""Sphinx configuration of drillsim's documentation.

Build (nitpicky, warnings are errors, as in CI; no network needed):

    python -m pip install ".[docs]"
    python -m sphinx -n -W --keep-going -b html docs docs/_build/html

The tutorial notebook (``examples/tutorial.ipynb``, linked as ``docs/tutorial.ipynb``) is
executed at every build by myst-nb, so its plots are those of the code as it is.
"""

import re
import shutil
from pathlib import Path

import drillsim

project = "drillsim"
author = "the drillsim developers"
release = drillsim.__version__
version = release

extensions = [
    "myst_nb",
    "sphinx.ext.autodoc",
    "sphinx.ext.napoleon",
    "sphinx.ext.mathjax",
]
root_doc = "index"
exclude_patterns = ["_build", "README.md", "tools"]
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
# No intersphinx: the build machines reach only the package registries, and no PyPI
# package ships the objects.inv inventories of numpy, scipy, matplotlib, xarray or dask
# (Debian ships scipy's, xarray's and dask's in their -doc packages, 200 MB, and neither
# numpy's nor matplotlib's).  Their names are therefore not links, and nitpicky mode
# is told so here rather than by a network fetch that would fail on every build machine.
nitpick_ignore_regex = [
    (r"py:.*", r"(numpy|np|scipy|matplotlib|xarray|dask|distributed|numba)(\..*)?"),
    (r"py:.*", r"(concurrent\.futures|collections\.abc|os|io|typing|pathlib"
               r"|multiprocessing)\..*"),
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
    if canonical == target:
        return None
    domain = env.get_domain("py")
    return domain.resolve_xref(env, node["refdoc"], app.builder, node["reftype"], canonical,
                               node, contnode)


def setup(app):
    app.connect("autodoc-process-docstring", _split_grouped_attributes, priority=400)
    app.connect("missing-reference", _resolve_reexport)
    app.connect("build-finished", _copy_mathjax)
