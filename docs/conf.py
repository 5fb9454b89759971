"""Sphinx configuration of drillsim's documentation.

Build (warnings are errors, as in CI):

    python -m pip install ".[docs]"
    python -m sphinx -W --keep-going -b html docs docs/_build/html
"""

import drillsim

project = "drillsim"
author = "the drillsim developers"
release = drillsim.__version__
version = release

extensions = [
    "myst_parser",
    "sphinx.ext.autodoc",
    "sphinx.ext.napoleon",
    "sphinx.ext.mathjax",
]
source_suffix = {".md": "markdown"}
root_doc = "index"
exclude_patterns = ["_build", "README.md"]
myst_heading_anchors = 3
napoleon_numpy_docstring = True
napoleon_google_docstring = False
autodoc_member_order = "bysource"
autodoc_default_options = {"members": True, "undoc-members": False}
html_theme = "alabaster"
html_static_path = []
# myst.xref_missing: links to files outside the site (scripts, README) are meant for
# GitHub readers; ref.python: numpydoc attribute names shared by several result
# classes (w1, period, ...) make ambiguous implicit targets, never used as links.
suppress_warnings = ["myst.xref_missing", "ref.python"]
napoleon_use_ivar = True
