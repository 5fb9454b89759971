"""The progress bar of a run and of a sweep, in physical units.

:func:`progress_bar` makes a ``tqdm`` bar (the ``progress`` extra): a widget in Jupyter
when ipywidgets is installed (the ``notebook`` extra), and tqdm's text bar everywhere
else -- in a notebook without ipywidgets too, where ``tqdm.auto`` would warn
(``TqdmWarning: IProgress not found``) before falling back to it.  A run counts its
time ``tau`` (or the bit's revolutions when it ends on a number of them), a sweep its
cells.
"""

from __future__ import annotations

import sys

__all__ = ["progress_bar", "in_notebook"]


def in_notebook() -> bool:
    """True inside a Jupyter kernel (IPython started by ipykernel)."""
    ipython = sys.modules.get("IPython")
    if ipython is None:
        return False
    shell = ipython.get_ipython()
    return shell is not None and "IPKernelApp" in getattr(shell, "config", {})


def _bar_class():
    """tqdm's notebook bar in Jupyter with ipywidgets, else its text bar; None without tqdm."""
    try:
        from tqdm.std import tqdm
    except ImportError:
        return None
    if in_notebook():
        try:
            import ipywidgets  # noqa: F401  (the widget tqdm.notebook draws)
            from tqdm.notebook import tqdm
        except ImportError:
            pass
    return tqdm


def progress_bar(total: float, *, unit: str, desc: str, initial: float = 0, decimals: int = 0,
                 **options):
    """A tqdm bar over ``total`` ``unit``\\ s, or None when tqdm is not installed.

    Parameters
    ----------
    total : float
        What the bar counts to (``tau_end - tau_start``, revolutions, cells).
    unit : str
        Its unit, shown after the counts and in the rate (``tau/s``, ``rev/s``, ``cell/s``).
    desc : str
        The bar's label.
    initial : float
        Already done (a sweep that resumes from its store).
    decimals : int
        Decimals of the counts (0 for cells, 1 for tau and revolutions).
    **options
        Passed to tqdm (``leave``, ``smoothing``, ``file``).
    """
    bar = _bar_class()
    if bar is None:
        return None
    fmt = ("{desc}: {percentage:3.0f}%|{bar}| {n:.DECf}/{total:.DECf} UNIT "
           "[{elapsed}<{remaining}, {rate_fmt}]").replace("DEC", str(decimals)).replace(
               "UNIT", unit)
    return bar(total=total, initial=initial, unit=unit, desc=desc, bar_format=fmt, **options)
