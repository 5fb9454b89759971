"""The intersphinx inventories of ``docs/_intersphinx``: kept in the repository, read offline.

The build reaches no web site, so ``docs/conf.py`` reads each project's ``objects.inv``
from ``docs/_intersphinx``:

- ``python.inv`` and ``scipy.inv`` are the projects' own, as Debian ships them
  (``/usr/share/doc/python3.11/html/objects.inv`` of ``python3.11-doc`` 3.11.2 and
  ``/usr/share/doc/python-scipy-doc/html/objects.inv`` of ``python-scipy-doc`` 1.10.1);
- ``numpy.inv``, ``matplotlib.inv`` and ``xarray.inv`` are written by this script
  (``python docs/tools/inventories.py``): no package registry reached here ships
  those projects' inventories (Debian's xarray docs are built without their API pages).
  They list the names that drillsim's docs link to (:data:`NAMES`), each at the page
  where the project's stable docs document it.  A name the docs link to and that is
  missing here fails the nitpicky build, which is how this list is kept complete.

Where the web is reachable, ``python docs/tools/inventories.py --download`` replaces all
five by the projects' current inventories.
"""

from __future__ import annotations

import argparse
import sys
import urllib.request
import zlib
from pathlib import Path

OUT = Path(__file__).resolve().parents[1] / "_intersphinx"

#: The project, version and base address of each inventory (the base as docs/conf.py has it).
PROJECTS = {
    "python": ("Python", "3", "https://docs.python.org/3/"),
    "numpy": ("NumPy", "2", "https://numpy.org/doc/stable/"),
    "scipy": ("SciPy", "1", "https://docs.scipy.org/doc/scipy/"),
    "matplotlib": ("Matplotlib", "3", "https://matplotlib.org/stable/"),
    "xarray": ("xarray", "2024", "https://docs.xarray.dev/en/stable/"),
}

#: The names written for the projects without a shipped inventory: ``name -> (role, page)``,
#: the page relative to the project's base address (its stable docs' layout: numpy's and
#: matplotlib's autosummary pages under ``reference/generated`` and ``api/_as_gen``,
#: xarray's under ``generated``), the anchor the name itself unless the page gives one.
NAMES = {
    "numpy": {
        "numpy.ndarray": ("class", "reference/generated/numpy.ndarray.html"),
        "numpy.typing.ArrayLike": ("class", "reference/typing.html"),     # a type alias
        "numpy.random.Generator": ("class", "reference/random/generator.html"),
        "numpy.dtype": ("class", "reference/generated/numpy.dtype.html"),
        "numpy.float64": ("class", "reference/arrays.scalars.html"),
        "numpy.int64": ("class", "reference/arrays.scalars.html"),
        "numpy.int8": ("class", "reference/arrays.scalars.html"),
        "numpy.bool_": ("class", "reference/arrays.scalars.html"),
        "numpy.save": ("function", "reference/generated/numpy.save.html"),
        "numpy.load": ("function", "reference/generated/numpy.load.html"),
        "numpy.savez": ("function", "reference/generated/numpy.savez.html"),
        "numpy.savez_compressed": ("function", "reference/generated/numpy.savez_compressed.html"),
        "numpy.interp": ("function", "reference/generated/numpy.interp.html"),
    },
    "matplotlib": {
        "matplotlib.figure.Figure": ("class", "api/_as_gen/matplotlib.figure.Figure.html"),
        "matplotlib.axes.Axes": ("class", "api/_as_gen/matplotlib.axes.Axes.html"),
        "matplotlib.axes.Axes.legend": ("method", "api/_as_gen/matplotlib.axes.Axes.legend.html"),
        "matplotlib.transforms.Bbox": ("class", "transformations.html"),
        "matplotlib.colors.Colormap": ("class", "api/_as_gen/matplotlib.colors.Colormap.html"),
        "matplotlib.pyplot.show": ("function", "api/_as_gen/matplotlib.pyplot.show.html"),
        "matplotlib.pyplot": ("module", "api/pyplot_summary.html#module-matplotlib.pyplot"),
    },
    "xarray": {
        "xarray.Dataset": ("class", "generated/xarray.Dataset.html"),
        "xarray.DataArray": ("class", "generated/xarray.DataArray.html"),
        "xarray.open_dataset": ("function", "generated/xarray.open_dataset.html"),
        "xarray.Dataset.to_netcdf": ("method", "generated/xarray.Dataset.to_netcdf.html"),
    },
}


def inventory(project: str) -> bytes:
    """The ``objects.inv`` (version 2) of ``project``'s :data:`NAMES`."""
    title, version, _ = PROJECTS[project]
    head = (f"# Sphinx inventory version 2\n# Project: {title}\n# Version: {version}\n"
            "# The remainder of this file is compressed using zlib.\n")
    body = "".join(f"{name} py:{role} 1 {page if '#' in page else page + '#$'} -\n"
                   for name, (role, page) in sorted(NAMES[project].items()))
    return head.encode() + zlib.compress(body.encode())


def download(project: str) -> bytes:
    """The project's own inventory, from its docs' web site."""
    with urllib.request.urlopen(PROJECTS[project][2] + "objects.inv", timeout=30) as answer:
        return answer.read()


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--download", action="store_true",
                        help="fetch every project's own inventory (needs the web)")
    args = parser.parse_args(argv)
    OUT.mkdir(exist_ok=True)
    for project in (PROJECTS if args.download else NAMES):
        data = download(project) if args.download else inventory(project)
        (OUT / f"{project}.inv").write_bytes(data)
        print(f"{OUT / project}.inv: {len(data)} bytes")
    return 0


if __name__ == "__main__":
    sys.exit(main())
