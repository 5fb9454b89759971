"""The declared minimum versions of drillsim's dependencies, for CI's second venv.

``python .ci/min_versions.py`` prints one requirement per line, ``NAME==FLOOR``, for
every ``NAME>=FLOOR`` of ``[project] dependencies`` and of the extras named on the
command line (default: every extra that adds a runtime feature, :data:`EXTRAS`) whose
environment marker holds here; a package named by several of them gets the highest of
their floors.
``--check`` instead verifies that the installed versions are exactly those floors.
"""

import sys
from pathlib import Path

from packaging.requirements import Requirement
from packaging.version import Version

try:
    import tomllib
except ImportError:      # Python 3.10
    import tomli as tomllib


#: The extras the minimum-version job installs: each one's feature is exercised by a test
#: marked mindeps (tests/test_min_versions.py).
EXTRAS = ["fast", "progress", "notebook", "xarray", "dask"]


def floors(extras):
    project = tomllib.loads((Path(__file__).parent.parent / "pyproject.toml").read_text())
    project = project["project"]
    requirements = list(project["dependencies"])
    for extra in extras:
        requirements += project["optional-dependencies"][extra]
    out = {}
    for text in requirements:
        req = Requirement(text)
        if req.marker is not None and not req.marker.evaluate():
            continue
        lower = [s.version for s in req.specifier if s.operator == ">="]
        if len(lower) != 1:
            raise SystemExit(f"{text!r}: give exactly one floor (>=)")
        if req.name not in out or Version(lower[0]) > Version(out[req.name]):
            out[req.name] = lower[0]
    return out


def main(argv):
    check = "--check" in argv
    extras = [a for a in argv if a != "--check"] or EXTRAS
    wanted = floors(extras)
    if not check:
        print("\n".join(f"{name}=={version}" for name, version in wanted.items()))
        return 0
    from importlib.metadata import version

    wrong = [f"{name} {version(name)} (floor {floor})" for name, floor in wanted.items()
             if Version(version(name)) != Version(floor)]
    if wrong:
        print("not at the declared floors: " + ", ".join(wrong))
        return 1
    print("installed at the declared floors: "
          + ", ".join(f"{n} {v}" for n, v in wanted.items()))
    return 0


if __name__ == "__main__":
    raise SystemExit(main(sys.argv[1:]))
