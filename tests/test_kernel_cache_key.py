"""The compiled kernels' cache is keyed by every source compiled into them
(``drillsim._jit``): numba checks a cached function against its own file only, so a
source missing from the key would leave stale code inlined into the cached loop.  What the
kernel may import at all (the history, the compiler, the vocabulary) is pyproject.toml's
import contract."""

from pathlib import Path

import drillsim
from drillsim import _jit

PACKAGE = Path(drillsim.__file__).resolve().parent


def test_the_key_reads_every_kernel_source_with_the_systems_subpackage():
    keyed = {Path(f).resolve() for f in _jit.kernel_source_files()}
    expected = set((PACKAGE / "kernel").rglob("*.py"))
    expected |= {PACKAGE / "_jit.py", PACKAGE / "events.py", PACKAGE / "history.py"}
    assert keyed == expected
    # the systems, which numba inlines into the stepper and the loop, are keyed
    assert PACKAGE / "kernel" / "systems" / "string.py" in keyed

