"""The provenance of drillsim's results: its version (``pyproject.toml``'s) and the paper.

Stored in sweep stores, result files and netCDF attributes; a module below the
package root imports them from here, so that it need not import the package itself.
"""

__version__ = "0.1.0"

#: The paper, as the datasets' ``references`` attribute.
REFERENCE = ("B. Germay, N. van de Wouw, H. Nijmeijer, R. Sepulchre, Nonlinear drillstring "
             "dynamics analysis, SIAM J. Applied Dynamical Systems 8(2), 2009")
