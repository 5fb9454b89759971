"""The package's floors: no import circle, no private name imported across modules, and the
result protocol that lets export and plotting read any result type (docs/architecture.md)."""

import importlib.util
from pathlib import Path

import numpy as np
import pytest

import drillsim
from drillsim import export
from drillsim.axial import simulate_fast
from drillsim.protocol import FAST, Run

ROOT = Path(__file__).resolve().parent.parent


def _floors():
    spec = importlib.util.spec_from_file_location("floors", ROOT / ".ci" / "floors.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def test_no_private_name_is_imported_across_modules():
    assert _floors().private_imports(Path(drillsim.__file__).parent.parent) == []


def test_the_private_name_check_sees_one(tmp_path):
    package = tmp_path / "pkg"
    (package / "sub").mkdir(parents=True)
    (package / "__init__.py").write_text("from . import _own\n")     # its own private module
    (package / "_own.py").write_text("")
    (package / "a.py").write_text("def _helper():\n    pass\n")
    (package / "sub" / "__init__.py").write_text("from .b import _local\n")
    (package / "sub" / "b.py").write_text("from ..a import _helper\n_local = 1\n")
    found = _floors().private_imports(tmp_path, "pkg")
    assert found == ["pkg.sub: pkg.sub.b._local", "pkg.sub.b: pkg.a._helper"]


def test_no_import_circle_among_the_top_level_modules():
    pytest.importorskip("grimp")
    floors = _floors()
    assert floors.components(floors.top_level_graph(type_checking=False)) == []


def test_the_circle_check_sees_one():
    edges = {"a": {"b"}, "b": {"c"}, "c": {"a", "d"}, "d": set(), "e": {"d"}}
    assert _floors().components(edges) == [["a", "b", "c"]]


def test_every_result_type_says_what_it_is():
    params = drillsim.Params.preset("fig11")
    run = drillsim.simulate(params, 2.0)
    fast = simulate_fast(1.2, 1.0, 1.0, 0.5, 5.0)
    assert isinstance(run, Run) and run.kind == "full" and run.run is run
    assert isinstance(fast, Run) and fast.kind == FAST and fast.run.run is fast.run
    assert not isinstance(object(), Run)


def test_export_reads_any_result_of_the_protocol():
    # a result type export has never heard of: the protocol's three members, nothing else
    run = drillsim.simulate(drillsim.Params.preset("fig11"), 2.0)

    class Rescaled:
        kind = "full"

        def __init__(self, run):
            self.run = run

        def time_series(self):
            coord, coordinates, variables = run.time_series()
            return coord, coordinates, [v for v in variables if v.name == "dphi"]

    frame = export.to_dataframe(Rescaled(run))
    assert list(frame.columns) == ["dphi"]
    np.testing.assert_array_equal(frame["dphi"].to_numpy(), run.dphi)
    with pytest.raises(ValueError, match="takes a drillsim.SimulationResult or a "
                                         "drillsim.axial.FastResult"):
        export.to_dataframe(object())


def test_a_result_is_built_with_its_estimate_not_changed():
    params = drillsim.Params.preset("fig11")
    run, a, b = (drillsim.simulate(params, 2.0, dt=0.01 * k) for k in (1, 2, 4))
    estimate = object()
    estimated = run.with_estimate(estimate, (a, b))
    assert run.error_estimate is None and run._companions is None
    assert estimated is not run and estimated.error_estimate is estimate
    assert estimated._companions == (a, b)
    assert estimated.t is run.t            # the arrays are shared, not copied
