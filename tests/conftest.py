import pytest


def pytest_addoption(parser):
    parser.addoption("--runslow", action="store_true", default=False,
                     help="also run the tests marked slow (long convergence studies)")


def pytest_collection_modifyitems(config, items):
    if config.getoption("--runslow"):
        return
    skip = pytest.mark.skip(reason="slow: run with --runslow")
    for item in items:
        if "slow" in item.keywords:
            item.add_marker(skip)


@pytest.fixture(scope="session")
def quick_advice():
    """The worked rig's advice on a small map (8 x 6 points, 100 revolutions), without
    design changes: what the report tests read (made once for the session)."""
    pytest.importorskip("xarray")
    from drillsim import advise, field

    rig = field.load_rig("well-b-pdc-8.5in")
    ds = advise.operating_map(rig, resolution=(8, 6), revolutions=100, progress=False)
    rec = advise.recommend(rig, ds)
    settings = dict(advise.report.QUICK, severity_limit=rec.severity_limit, quick=True,
                    starts=dict(advise.DEFAULT_STARTS))
    return advise.Advice(rig, ds, rec, [], settings)
