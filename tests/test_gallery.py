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
