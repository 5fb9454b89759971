import numpy as np
import pytest

from drillsim.gallery import build_gallery, load_data, save_data


def test_figure_data_round_trips(tmp_path):
    data = {"t": np.linspace(0, 1, 5), "std": 3.5, "label": "fig11", "n": 6,
            "values": [1.0, 2.0], "scalar": np.float64(2.5)}
    save_data(tmp_path / "d.npz", data)
    back = load_data(tmp_path / "d.npz")
    assert np.array_equal(back["t"], data["t"])
    assert back["std"] == 3.5 and back["label"] == "fig11" and back["n"] == 6
    assert back["values"] == [1.0, 2.0] and back["scalar"] == 2.5


def test_unknown_figure_is_refused(tmp_path):
    with pytest.raises(ValueError, match="no figure"):
        build_gallery(tmp_path, quick=True, only=[99])


def _example_calls():
    import ast
    from pathlib import Path

    examples = Path(__file__).resolve().parents[1] / "examples"
    for path in sorted(examples.glob("fig*.py")):
        tree = ast.parse(path.read_text())
        calls = [n for n in ast.walk(tree) if isinstance(n, ast.Call)
                 and getattr(n.func, "id", None) == "run_example"]
        yield path, calls


def test_every_example_script_runs_a_registered_figure():
    from drillsim.figures import entry

    seen = 0
    for path, calls in _example_calls():
        if not calls:
            continue            # a script with its own command line (the maps)
        number, filename = calls[0].args[0].value, calls[0].args[1].value
        assert entry(number).number == number
        assert filename.startswith(f"fig{number:02d}") and filename.endswith(".png")
        seen += 1
    assert seen >= 10


def test_run_example_writes_the_png_and_says_where(tmp_path, capsys):
    from drillsim.figures import run_example

    assert run_example(3, "fig03_axial_cycle.png", "Figure 3.", ["--quick", "--out",
                                                                  str(tmp_path)]) == 0
    out = capsys.readouterr().out
    assert (tmp_path / "fig03_axial_cycle.png").stat().st_size > 10_000
    assert out.strip().splitlines()[-1] == f"wrote {(tmp_path / 'fig03_axial_cycle.png').resolve()}"
