"""How many cores drillsim may use: the process's CPU affinity, or ``DRILLSIM_WORKERS``.

Read by the sweeps' default number of processes (:func:`drillsim.sweeps.default_workers`)
and by the tolerance's companion runs (:mod:`drillsim.accuracy`, a second thread only
where a second core is there).  ``DRILLSIM_WORKERS=N`` (a positive integer) caps both: a
batch job given one core of a node, or a worker of a parallel gallery build
(:func:`drillsim.gallery.build_gallery`), sets it to 1.
"""

import os

__all__ = ["usable_cores", "ENVIRONMENT_VARIABLE"]

#: The environment variable that caps the cores drillsim uses.
ENVIRONMENT_VARIABLE = "DRILLSIM_WORKERS"


def usable_cores() -> int:
    """The cores this process may use, at most ``DRILLSIM_WORKERS`` when that is set."""
    try:
        cores = len(os.sched_getaffinity(0))
    except AttributeError:
        cores = os.cpu_count() or 1
    cap = os.environ.get(ENVIRONMENT_VARIABLE, "").strip()
    if not cap:
        return cores
    if not cap.isdigit() or int(cap) < 1:
        raise ValueError(f"the environment variable {ENVIRONMENT_VARIABLE} = {cap!r} is not "
                         "valid: a positive integer (the cores drillsim may use)")
    return min(cores, int(cap))
