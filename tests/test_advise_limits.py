"""The rig's limits (issue 22, item 2): the [limits] table, and recommendations that never
exceed them, on three rigs drawn from published ranges."""

import math

import numpy as np
import pytest

xarray = pytest.importorskip("xarray")

from drillsim import advise, field  # noqa: E402
from drillsim.advise.recommend import default_severity  # noqa: E402
from drillsim.field.rig import RigFileError, bundled_rig_path  # noqa: E402

INCH, KW_PER_HP = 0.0254, 0.74569987158227022
WORKED = bundled_rig_path("well-b-pdc-8.5in").read_text(encoding="utf-8")


def drawn_rig(rng, k):
    """A rig of API tubulars and a PDC bit in published ranges, with limits in published ranges:
    land top drives of 20 to 60 kN m and 400 to 1300 hp, 0 to 220 RPM; PDC bits rated to 250
    to 400 RPM and 5 to 35 klbf for their size; an ROP cap of 30 to 90 m/h (hole cleaning)."""
    eps = rng.uniform(30e6, 150e6)
    string = field.DrillString((
        field.Segment("drill_pipe", 5 * INCH, 4.276 * INCH, rng.uniform(1500, 5000)),
        field.Segment("drill_collar", 6.75 * INCH, 2.8125 * INCH, rng.uniform(100, 250))))
    bit = field.Bit(radius=rng.choice([7.875, 8.5, 9.875, 12.25]) * INCH / 2,
                    blades=int(rng.integers(4, 9)), wearflat_length=rng.uniform(0.2e-3, 1e-3),
                    contact_stress=eps * rng.uniform(0.5, 1.5),
                    friction_coefficient=rng.uniform(0.4, 0.8), gamma=rng.uniform(0.6, 1.0))
    rig = field.Rig(string=string, bit=bit, rock=field.Rock(eps, rng.uniform(0.5, 0.8)),
                    name=f"drawn rig {k}")
    b = field.boundaries(rig)
    klbf = 4.4482216152605
    limits = field.Limits(
        top_drive_torque_kn_m=rng.uniform(20, 60), top_drive_power_kw=rng.uniform(400, 1300)
        * KW_PER_HP, rpm=(0.0 + rng.uniform(0, 40), rng.uniform(120, 220)),
        wob_kn=(5 * klbf, rng.uniform(15, 35) * klbf), bit_rpm=rng.uniform(250, 400),
        rop_m_per_h=rng.uniform(30, 90), severity=0.5)
    return rig.replace(limits=limits, operating=field.OperatingRange(
        rpm=(b.axial_stability_rpm / 3, 1.5 * b.axial_stability_rpm),
        wob_kn=(0.7 * b.not_drilling_wob_kn, 3 * b.not_drilling_wob_kn)))


def _within(rig, ds, i, j, starts):
    """The limits checked here, independently of drillsim.field.limits (a figure that is NaN,
    a point that bounced, exceeds nothing: it is not safe anyway)."""
    lim = rig.limits
    rpm, wob = float(ds["rpm"][i]), float(ds["wob_kn"][j])
    ok = lim.rpm[0] <= rpm <= lim.rpm[1] and lim.wob_kn[0] <= wob <= lim.wob_kn[1]
    for s in starts:
        cell = ds.sel(start=s).isel(rpm=i, wob_kn=j)
        torque = float(cell["mean_torque_kn_m"])
        ok &= not torque > lim.top_drive_torque_kn_m
        ok &= not torque * rpm * 2 * math.pi / 60 > lim.top_drive_power_kw
        ok &= not float(cell["max_bit_speed_rpm"]) > lim.bit_rpm
        ok &= not float(cell["rop_m_per_h"]) > lim.rop_m_per_h
    return bool(ok)


@pytest.mark.parametrize("k", range(3))
def test_a_recommendation_never_exceeds_the_rigs_limits(k):
    rig = drawn_rig(np.random.default_rng(2200 + k), k)
    ds = advise.operating_map(rig, resolution=(10, 8), revolutions=80, progress=False)
    rec = advise.recommend(rig, ds)
    assert rec.severity_limit == 0.5
    starts = rec.starts
    regime_safe = advise.safe_points(ds, 0.5)
    within = np.array([[[_within(rig, ds, i, j, (s,)) for s in starts]
                        for j in range(ds.sizes["wob_kn"])] for i in range(ds.sizes["rpm"])])
    assert np.array_equal(rec.exceeded == "", within)
    # the limits bind: some points the model calls safe exceed a limit
    assert (regime_safe & ~within).any()
    allowed = regime_safe & within
    assert np.array_equal(rec.safe, allowed.all(axis=-1))
    for s_k, s in enumerate(starts):
        p = rec.best_by_start[s]
        if p is None:
            assert not allowed[..., s_k].any()
            continue
        i, j = (int(np.flatnonzero(ds[c].values == v)[0])
                for c, v in (("rpm", p.rpm), ("wob_kn", p.wob_kn)))
        assert _within(rig, ds, i, j, (s,))
        rop = np.where(allowed[..., s_k], ds["rop_m_per_h"].values[..., s_k], -np.inf)
        assert p.rop_m_per_h == rop.max()
        assert all(m.value >= 0 for m in rec.margins_by_start[s])
    for p in rec.points:
        i, j = (int(np.flatnonzero(ds[c].values == v)[0])
                for c, v in (("rpm", p.rpm), ("wob_kn", p.wob_kn)))
        assert _within(rig, ds, i, j, starts)


def test_limits_table_reads_every_key_in_any_unit():
    rig = field.loads_rig(WORKED + '''
[limits]
top_drive_torque = "25,000 ft-lbf"
top_drive_power = "800 hp"
rpm = ["40 RPM", "220 rev/min"]
wob = ["5 klbf", "25 kip"]
bit_rpm = "250 rpm"
rop = "200 ft/hr"
severity = 0.4
''')
    lim = rig.limits
    assert lim.top_drive_torque_kn_m == pytest.approx(25000 * 0.3048 * 4.4482216152605e-3,
                                                      rel=1e-12)
    assert lim.top_drive_power_kw == pytest.approx(800 * KW_PER_HP, rel=1e-12)
    assert lim.rpm == (40.0, 220.0) and lim.bit_rpm == 250.0 and lim.severity == 0.4
    assert lim.wob_kn == pytest.approx((5 * 4.4482216152605, 25 * 4.4482216152605), rel=1e-12)
    assert lim.rop_m_per_h == pytest.approx(200 * 0.3048, rel=1e-12)
    assert default_severity(rig) == 0.4 and default_severity(rig, 0.7) == 0.7
    assert default_severity(field.load_rig("well-b-pdc-8.5in")) == 0.5


@pytest.mark.parametrize("line, fragment", [
    ('top_drive_torque = "5 kN"', "[limits]: top_drive_torque = '5 kN': 'kN' is not a unit of "
                                  "torque"),
    ('torque = "5 kN m"', "unknown key 'torque'"),
    ('severity = "0.4"', "severity = '0.4' must be a plain number"),
    ('rpm = ["200 rpm", "40 rpm"]', "the lowest value must be below the highest"),
    ('rop = 60', "rop = 60 has no unit"),
    ('bit_rpm = "0 rpm"', "bit_rpm = 0.0 is out of range"),
])
def test_bad_limits_are_refused_naming_the_key(line, fragment):
    with pytest.raises(RigFileError) as info:
        field.loads_rig(WORKED + "\n[limits]\n" + line + "\n")
    assert fragment in str(info.value)


def test_the_worked_case_best_point_on_the_maps_edge_is_flagged_and_limits_move_it():
    rig = field.load_rig("well-b-pdc-8.5in")
    ds = advise.operating_map(rig, resolution=(8, 6), revolutions=100, progress=False)
    free = advise.recommend(rig, ds)
    best = free.best_by_start["near_equilibrium"]
    assert (best.rpm, best.wob_kn) == (240.0, 120.0)          # the map's corner
    margins = free.margins_by_start["near_equilibrium"]
    assert {(m.axis, m.direction) for m in margins if m.open} == {("rpm", "up"), ("wob_kn", "up")}
    limited = rig.replace(limits=field.Limits(rpm=(40.0, 200.0), rop_m_per_h=60.0))
    ds_l = advise.operating_map(limited, resolution=(8, 6), revolutions=100, progress=False)
    rec = advise.recommend(limited, ds_l)
    best = rec.best_by_start["near_equilibrium"]
    assert best.rpm <= 200.0 and best.rop_m_per_h <= 60.0
    texts = [m.beyond for m in rec.margins_by_start["near_equilibrium"]]
    assert any("ROP cap 60 m/h" in t or "rotary-speed range 40 to 200 RPM" in t for t in texts)
    assert not any(m.open for m in rec.margins_by_start["near_equilibrium"]
                   if m.axis == "rpm" and m.direction == "up")


def test_design_notes_say_why_a_change_moves_nothing():
    import dataclasses

    rig = field.load_rig("well-b-pdc-8.5in")
    ds = advise.operating_map(rig, resolution=(6, 5), revolutions=60, progress=False)
    rec = advise.recommend(rig, ds)
    b = field.boundaries(rig)
    moved = dataclasses.replace(b, axial_stability_rpm=b.axial_stability_rpm * 0.95)
    other = dataclasses.replace(rec, safe_by_start={s: ~v for s, v in rec.safe_by_start.items()})
    rows = [advise.DesignRow("as designed", b, rec), advise.DesignRow("pipe", b, rec),
            advise.DesignRow("collars", moved, rec), advise.DesignRow("blades", b, other)]
    notes = advise.design_notes(rows)
    assert len(notes) == 2
    assert notes[0].startswith("**pipe** moves nothing: it leaves the lines where they are")
    assert notes[1].startswith("**collars** moves the lines, but by less than a step of this "
                               "6 x 5 grid")
    assert [name for name, _ in advise.COLUMN_NOTES][-1] == "its window's edges"
