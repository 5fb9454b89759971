"""The report's numbers recomputed from its own netCDF file (issue 22, evidence).

`drillsim advise` writes the report and, beside it, the operating map it was made from.
Reading that file back, with nothing of drillsim but the file, gives the same counts per
regime, the same share of safe points and the same fastest point per start as the text.
"""

import numpy as np
import pytest

xarray = pytest.importorskip("xarray")

from drillsim import advise  # noqa: E402

DRILLING = ("stick_slip", "torsional_vibration", "axial_vibration_only", "smooth")


@pytest.fixture(scope="module")
def written(tmp_path_factory, quick_advice):
    rec = quick_advice.recommendation
    out = tmp_path_factory.mktemp("advice")
    path = advise.write_report(quick_advice, out)
    text = path.read_text(encoding="utf-8")
    with xarray.open_dataset(out / "operating-map.nc") as back:
        data = back.load()
    return text, data, rec.severity_limit


def test_the_counts_of_each_regime_are_the_files(written):
    text, data, _ = written
    regime = data["regime"].values.astype(str)
    for k, start in enumerate(data["start"].values.astype(str)):
        kinds, counts = np.unique(regime[..., k], return_counts=True)
        line = next(t for t in text.splitlines() if t.startswith(f"- From '{start}':"))
        for kind, count in zip(kinds, counts):
            assert f"{kind.replace('_', ' ')} {count}" in line, (kind, count, line)
    differ = np.any(regime != regime[..., :1], axis=-1)
    assert (f"The starts' regimes differ at {int(differ.sum())} of {differ.size} points"
            in text)


def test_the_safe_share_and_the_fastest_point_of_each_start_are_the_files(written):
    text, data, limit = written
    regime = data["regime"].values.astype(str)
    with np.errstate(invalid="ignore"):
        safe = np.isin(regime, DRILLING) & (data["severity_projected"].values <= limit)
    if "limit_exceeded" in data:
        safe &= data["limit_exceeded"].values.astype(str) == ""
    rop = data["rop_m_per_h"].values
    for k, start in enumerate(data["start"].values.astype(str)):
        line = next(t for t in text.splitlines() if t.startswith(f"- From '{start}' alone"))
        if not safe[..., k].any():
            assert "no safe point" in line
            continue
        assert f"{100 * safe[..., k].mean():.0f} % of the map is safe" in line
        i, j = np.unravel_index(np.argmax(np.where(safe[..., k], rop[..., k], -np.inf)),
                                safe.shape[:2])
        rpm, wob = data["rpm"].values[i], data["wob_kn"].values[j]
        assert f"**{rpm:.0f} RPM and {wob:.1f} kN**" in line, line
        assert f"{rop[i, j, k]:.1f} m/h" in line, line
