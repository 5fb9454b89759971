"""Tables of the docs written from the code at every build: presets, parameters, gallery.

``docs/conf.py`` calls :func:`write` when a build starts; it writes
``docs/_generated/presets.md``, ``parameters.md`` and ``derived.md``, which
``docs/model.md`` includes (``{include}``), and ``docs/tools/examples.py`` puts
:func:`gallery_table` on the examples' page.  Nothing in them is typed by hand:

- the presets are :data:`drillsim.PRESETS`, their groups as :meth:`drillsim.Params.preset`
  returns them and the source each states;
- the groups' definitions are the ``Parameters`` section of :class:`drillsim.Params` (one
  place for them, with their mathematics), their symbols
  :data:`drillsim.figures.notation.SYMBOLS` and their valid ranges the words of the
  ``ValueError`` that :class:`~drillsim.Params` raises for a value outside;
- the derived quantities are the properties of :class:`~drillsim.Params`;
- the gallery table is :func:`drillsim.figures.gallery`, with the verdict that each
  figure's claims block in the docs records (written there from a gallery's data by
  ``docs/tools/claims_tables.py``).
"""

from __future__ import annotations

import dataclasses
import inspect
import re
from pathlib import Path

DOCS = Path(__file__).resolve().parents[1]


def _cell(text: str) -> str:
    """``text`` as one cell of a Markdown table (no bar, no emphasis by accident)."""
    return " ".join(text.split()).replace("|", "\\|").replace("*", "\\*")


def _number(x) -> str:
    return f"{x:g}" if isinstance(x, float) else str(x)


def presets_table() -> str:
    """Every preset: its groups and where they come from."""
    import drillsim
    from drillsim.params import GROUPS
    from drillsim.figures.notation import SYMBOLS

    head = ["preset"] + [f"${SYMBOLS[g]}$" for g in GROUPS] + ["source"]
    lines = ["| " + " | ".join(head) + " |", "|" + " --- |" * len(head)]
    for name, entry in drillsim.PRESETS.items():
        p = drillsim.Params.preset(name)
        values = [_number(getattr(p, g)) for g in GROUPS]
        lines.append(f"| `{name}` | " + " | ".join(values) + f" | {_cell(entry['source'])} |")
    return "\n".join(lines) + "\n"


def _parameters_section(doc: str) -> dict[str, str]:
    """``name -> description`` of a numpydoc ``Parameters`` section (descriptions joined)."""
    match = re.search(r"^Parameters\n-+\n(.*?)(?:\n\n[A-Z][a-z]+\n-+\n|\Z)", doc, re.S | re.M)
    entries, name = {}, None
    for line in (match.group(1) if match else "").splitlines():
        head = re.fullmatch(r"(\w+) : .*", line)
        if head:
            name = head.group(1)
            entries[name] = ""
        elif name and line.strip():
            entries[name] = (entries[name] + " " + line.strip()).strip()
    return entries


def _valid_range(name: str) -> str:
    """The valid range of group ``name``, as :class:`~drillsim.Params` states it in its error."""
    import drillsim

    try:
        dataclasses.replace(drillsim.Params.preset("fig11"), **{name: -1})
    except ValueError as error:
        return str(error).split("valid range: ", 1)[-1]
    raise AssertionError(f"Params accepts {name} = -1")


def _rst_to_myst(text: str) -> str:
    """Inline reST roles of a docstring as MyST roles (``:math:`x``` -> ``{math}`x```)."""
    return re.sub(r":(\w+(?::\w+)?):`", r"{\1}`", text)


def parameters_table() -> str:
    """The six groups: symbol, definition (from the docstring of Params) and valid range."""
    from drillsim.params import GROUPS, Params
    from drillsim.figures.notation import SYMBOLS

    described = _parameters_section(inspect.getdoc(Params))
    lines = ["| name | symbol | definition | valid |", "| --- | --- | --- | --- |"]
    for g in GROUPS:
        lines.append(f"| `{g}` | ${SYMBOLS[g]}$ | {_cell(_rst_to_myst(described[g]))} "
                     f"| {_cell(_valid_range(g))} |")
    return "\n".join(lines) + "\n"


def derived_table() -> str:
    """The derived quantities: every property of Params, its definition and Figure 11's value."""
    import drillsim
    from drillsim.params import Params

    p = drillsim.Params.preset("fig11")
    lines = ["| property | definition | `fig11` |", "| --- | --- | --- |"]
    for name, prop in vars(Params).items():
        if isinstance(prop, property) and not name.startswith("_"):
            doc = inspect.getdoc(prop) or ""
            lines.append(f"| `{name}` | {_cell(_rst_to_myst(doc))} "
                         f"| {_number(getattr(p, name))} |")
    return "\n".join(lines) + "\n"


def recorded_status(page: str, key: str) -> str | None:
    """The verdict recorded in the ``claims-<key>`` block of ``docs/<page>.md``, if any."""
    path = DOCS / f"{page.split('#')[0]}.md"
    text = path.read_text(encoding="utf-8") if path.exists() else ""
    block = re.search(rf"<!-- BEGIN claims-{re.escape(key)} -->(.*?)<!-- END claims-", text, re.S)
    if block is None:
        return None
    status = re.search(r" is \*\*(\w+)\*\*", block.group(1))
    return status.group(1) if status else None


def gallery_table(prefix: str = "") -> str:
    """Every gallery entry: where it is in the docs, what it shows, its parameters, its verdict.

    ``prefix`` is the path from the including page to ``docs/`` (``"../"`` from a folder).
    """
    from drillsim.figures import gallery

    lines = ["| figure | shows | parameters | verdict in the docs |",
             "| --- | --- | --- | --- |"]
    for e in gallery():
        page, _, anchor = e.docs.partition("#")
        link = f"{prefix}{page}.md" + (f"#{anchor}" if anchor else "")
        if e.verdict is None:
            verdict = "shown (no claims: beyond the paper)"
        else:
            verdict = recorded_status(e.docs, e.key) or "no claims block yet"
        lines.append(f"| [{_cell(e.title)}]({link}) | {_cell(e.shows)} "
                     f"| {_cell(e.parameters)} | {verdict} |")
    return "\n".join(lines) + "\n"


def tables() -> dict[str, str]:
    """Every generated table: its file name under ``docs/_generated/`` and its Markdown."""
    return {"presets.md": presets_table(), "parameters.md": parameters_table(),
            "derived.md": derived_table()}


def write(docs: Path = DOCS) -> list[str]:
    """Write :func:`tables` into ``docs/_generated`` (a file only where it changed)."""
    out = docs / "_generated"
    out.mkdir(exist_ok=True)
    written = []
    for name, text in tables().items():
        path = out / name
        if not path.exists() or path.read_text(encoding="utf-8") != text:
            path.write_text(text, encoding="utf-8")
            written.append(name)
    return written
