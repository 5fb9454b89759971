"""Writing generated pages into the docs: one helper for every page generator here.

:func:`write_pages` writes each page whose text changed (so that Sphinx rebuilds only
those) and removes the pages of a folder that the generator no longer makes (a module
or an example removed or renamed).
"""

from __future__ import annotations

from pathlib import Path

__all__ = ["write_pages"]


def write_pages(docs: Path, folder: str, pages: dict) -> list[str]:
    """Write ``pages`` (relative path -> text) under ``docs``; remove the stale ``*.md``
    of ``docs / folder``.  Returns the relative paths written."""
    (docs / folder).mkdir(exist_ok=True)
    written, keep = [], set()
    for rel, text in pages.items():
        path = docs / rel
        keep.add(path)
        if not path.exists() or path.read_text(encoding="utf-8") != text:
            path.write_text(text, encoding="utf-8")
            written.append(rel)
    for stale in (docs / folder).glob("*.md"):
        if stale not in keep:
            stale.unlink()
    return written
