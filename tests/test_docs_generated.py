"""The docs' generated parts cover what the code has: every preset, group, module and example.

The generators of ``docs/tools`` run at every docs build; these checks run them without a
build (imports only, well under a second once drillsim is imported).
"""

import sys
import zlib
from pathlib import Path

import pytest

DOCS = Path(__file__).resolve().parents[1] / "docs"
sys.path.insert(0, str(DOCS / "tools"))

import apipages  # noqa: E402
import examples  # noqa: E402
import inventories  # noqa: E402
import tables  # noqa: E402

import drillsim  # noqa: E402
from drillsim.params import GROUPS  # noqa: E402


def _rows(markdown):
    """The first cell of every body row of a Markdown table."""
    rows = [line for line in markdown.splitlines() if line.startswith("|")][2:]
    return [row.split(" | ")[0].removeprefix("| ").strip("`") for row in rows]


def test_presets_table_has_every_preset_with_its_values():
    text = tables.presets_table()
    assert _rows(text) == list(drillsim.PRESETS)
    for line in text.splitlines()[2:]:
        cells = line.split(" | ")
        p = drillsim.Params.preset(cells[0].strip("| `"))
        assert [float(c) for c in cells[1:1 + len(GROUPS)]] == pytest.approx(
            [getattr(p, g) for g in GROUPS], rel=1e-5)


def test_parameters_table_defines_every_group_with_math_and_range():
    text = tables.parameters_table()
    assert _rows(text) == list(GROUPS)
    for line in text.splitlines()[2:]:
        definition, valid = line.split(" | ")[2:4]
        assert "{math}`" in definition
        assert valid.strip(" |")            # the words of the ValueError
    assert "psi > 0" in text and "integer >= 1" in text


def test_derived_table_lists_every_property_of_params():
    properties = [k for k, v in vars(drillsim.Params).items() if isinstance(v, property)]
    assert _rows(tables.derived_table()) == properties


def test_gallery_table_has_every_entry_and_reads_the_recorded_verdicts():
    from drillsim.claims import STATUSES
    from drillsim.figures import gallery

    text = tables.gallery_table()
    entries = gallery()
    assert len(_rows(text)) == len(entries)
    for e in entries:
        if e.verdict is not None:      # every figure with claims has its block in its page
            assert tables.recorded_status(e.docs, e.key) in STATUSES, e.key
    assert "no claims block yet" not in text


def test_every_public_module_has_one_api_page_in_a_named_group():
    listed = [m for _, _, modules in apipages.sections() for m in modules]
    assert len(listed) == len(set(listed))
    assert set(apipages.public_modules()) <= set(listed)
    unplaced = [m for h, _, modules in apipages.sections() if h == "Other modules"
                for m in modules]
    assert not unplaced, f"name {unplaced} in a group of docs/tools/apipages.py SECTIONS"
    pages = apipages.pages()
    assert set(pages) == {"api.md"} | {f"api/{m}.md" for m in listed}


def test_a_new_module_joins_the_group_of_its_package(monkeypatch):
    modules = apipages.public_modules() + ["drillsim.kernel.systems.new", "drillsim.brand_new"]
    monkeypatch.setattr(apipages, "public_modules", lambda: sorted(modules))
    groups = {h: m for h, _, m in apipages.sections()}
    core = groups["The integrator core"]
    assert core.index("drillsim.kernel.systems.new") > core.index("drillsim.kernel.systems")
    assert groups["Other modules"] == ["drillsim.brand_new"]


def test_api_pages_document_what_the_module_defines():
    page = apipages.module_page("drillsim.sweeps.result")
    assert ".. autoclass:: SweepResult" in page
    assert "   SweepResult" in page                  # in the summary table too
    # a re-export is documented where it is defined, not again in the package
    assert "SweepResult" not in apipages.members("drillsim.sweeps")
    assert ":no-value:" in apipages.module_page("drillsim.params")    # PRESETS, no repr


def test_every_example_script_has_a_page_with_download_and_source():
    pages = examples.pages()
    for script in examples.scripts():
        page = pages[f"examples/{script.stem}.md"]
        assert f"{{download}}`Download {script.name}" in page
        assert f"{{literalinclude}} ../../examples/{script.name}" in page
    assert examples.pictures(examples.EXAMPLES / "fig03_axial_cycle.py") == ["fig03.png"]
    assert examples.pictures(examples.EXAMPLES / "fig12_13_std_comparison.py") == [
        "fig12.png", "fig13.png"]


def test_written_inventories_name_their_pages():
    data = inventories.inventory("numpy")
    head, _, body = data.partition(b"zlib.\n")
    lines = zlib.decompress(body).decode().splitlines()
    assert "numpy.ndarray py:class 1 reference/generated/numpy.ndarray.html#$ -" in lines
    for name in ("python", "numpy", "scipy", "matplotlib", "xarray"):
        assert (DOCS / "_intersphinx" / f"{name}.inv").stat().st_size > 100
