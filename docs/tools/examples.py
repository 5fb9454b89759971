"""The scripts of ``examples/`` on the site: one page each, with its picture and a download.

``docs/conf.py`` calls :func:`write` when a build starts; it writes ``docs/examples/index.md``
(every example with its picture, then the gallery's table of figures and verdicts) and
``docs/examples/<script>.md`` (the script's docstring, the pictures it draws, a download
link and its source).  No script is run by the build: several take minutes to hours at the
paper's resolution.  The pictures are those the gallery drew at that resolution, kept in
``docs/img`` (``docs/tools/claims_tables.py`` copies them there), so a page shows what
its script draws when run with ``--out docs/img``.
"""

from __future__ import annotations

import ast
import re
from pathlib import Path

from pagefiles import write_pages

DOCS = Path(__file__).resolve().parents[1]
EXAMPLES = DOCS.parent / "examples"

#: Pictures a script draws that its source does not name literally (the file name is built
#: from an argument).
PICTURES = {"orbits_bifurcation.py": ["orbits-fig11.png", "orbits-fig13.png"]}


def scripts() -> list[Path]:
    """Every example script (the notebook is the tutorial page)."""
    return sorted(EXAMPLES.glob("*.py"))


def pictures(script: Path) -> list[str]:
    """The pictures of ``docs/img`` that ``script`` draws: by figure number or by name."""
    from drillsim.figures import entry

    source = script.read_text(encoding="utf-8")
    found = []
    for number in re.findall(r"run_(?:map_)?example\((\d+)", source):
        found.append(f"{entry(int(number)).key}.png")
    found += [f"{stem}.png" for stem in re.findall(r"docs/img/([\w-]+)\.png", source)]
    found += PICTURES.get(script.name, [])
    unique = list(dict.fromkeys(found))
    return [name for name in unique if (DOCS / "img" / name).exists()]


def _docstring(script: Path) -> str:
    return ast.get_docstring(ast.parse(script.read_text(encoding="utf-8"))) or script.stem


def _local_roles(text: str, script: Path) -> str:
    """Roles naming the script's own functions (``:func:`regime_table```) as literals.

    They document the script, not drillsim, and have no API entry to link to.
    """
    tree = ast.parse(script.read_text(encoding="utf-8"))
    own = {node.name for node in tree.body if isinstance(node, (ast.FunctionDef, ast.ClassDef))}
    return re.sub(r":\w+:`~?(\w+)`",
                  lambda m: f"``{m.group(1)}()``" if m.group(1) in own else m.group(0), text)


def example_page(script: Path) -> str:
    """The Markdown (MyST) of one example's page."""
    title, _, body = _docstring(script).partition("\n")
    rel = f"../../examples/{script.name}"
    lines = [f"# {title.strip()}", "", f"`examples/{script.name}`", ""]
    if body.strip():
        lines += ["```{eval-rst}", _local_roles(body.strip(), script), "```", ""]
    for picture in pictures(script):
        lines += [f"```{{image}} ../img/{picture}", f":alt: {picture}", "```", ""]
    lines += [f"{{download}}`Download {script.name} <{rel}>`", "",
              f"```{{literalinclude}} {rel}", ":language: python", "```", ""]
    return "\n".join(lines)


def index_page() -> str:
    """The examples' index: each script, its picture, and the gallery's table."""
    from tables import gallery_table

    lines = ["# Examples", "",
             "The scripts of `examples/`, each runnable from anywhere after installing drillsim "
             "(`python examples/<script>.py --help`). A page shows the script, what it draws "
             "(the picture of the docs, drawn at the paper's resolution by the gallery, "
             "`python -m drillsim figures`) and a link to download it. The tutorial notebook "
             "is [its own page](../tutorial.ipynb).", ""]
    printing = []
    for script in scripts():
        title = _docstring(script).partition("\n")[0].strip()
        shown = pictures(script)
        if not shown:
            printing.append(f"- [{title}]({script.stem}.md)")
            continue
        lines += [f"```{{figure}} ../img/{shown[0]}", ":figclass: example-thumb",
                  f":target: {script.stem}.html", f":alt: {shown[0]}", "",
                  f"[{title}]({script.stem}.md)", "```", ""]
    lines += ["## Scripts that print their checks", ""] + printing + [""]
    lines += ["## Every figure of the gallery", "",
              "Each figure of `python -m drillsim figures`, where its docs are, its "
              "parameters and the verdict that its page's claims table records.", "",
              gallery_table("../"), "",
              "```{toctree}", ":hidden:", ""]
    lines += [script.stem for script in scripts()]
    lines += ["```", ""]
    return "\n".join(lines)


def pages() -> dict[str, str]:
    """Every generated page: its path relative to ``docs/`` and its text."""
    out = {"examples/index.md": index_page()}
    out.update({f"examples/{s.stem}.md": example_page(s) for s in scripts()})
    return out


def write(docs: Path = DOCS) -> list[str]:
    """Write :func:`pages` under ``docs`` (a file only where it changed)."""
    return write_pages(docs, "examples", pages())
