"""The version of drillsim (the one of ``pyproject.toml``), importable from any module.

Stored in sweep stores, result files and netCDF attributes; a module below the
package root imports it from here, so that it need not import the package itself.
"""

__version__ = "0.1.0"
