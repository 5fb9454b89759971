"""The report as one self-contained HTML page, its picture embedded.

:func:`markdown_to_html` turns the Markdown of :func:`~drillsim.advise.report_markdown`
into HTML: it reads the few forms that report uses (headings ``#`` and ``##``,
paragraphs, lists ``- ``, tables of ``| ... |`` rows with a rule below the header,
``**bold**``, ``*italic*``, ``code`` and images ``![text](name)``), escapes every other
character, and embeds each image it is given as a ``data:`` URI, so that the page can be
mailed or opened anywhere without the files beside it.  It is not a general Markdown
reader: drillsim's core takes no Markdown dependency, and the report's text is written
for it.
"""

from __future__ import annotations

import base64
import html
import re

__all__ = ["markdown_to_html", "STYLE"]

#: The page's style sheet, readable on a screen and on paper.
STYLE = """
body { font-family: sans-serif; max-width: 70em; margin: 2em auto; padding: 0 1em;
       line-height: 1.45; color: #222; }
h1 { font-size: 1.5em; } h2 { font-size: 1.2em; margin-top: 1.6em; }
table { border-collapse: collapse; margin: 1em 0; font-size: 0.9em; }
th, td { border: 1px solid #bbb; padding: 0.25em 0.5em; text-align: left; }
th { background: #eee; }
img { max-width: 100%; }
code { background: #f3f3f3; padding: 0 0.2em; }
"""


def _inline(text, images):
    """Inline Markdown of one line: escaped text, bold, italic, code and images."""
    out, pos = [], 0
    for m in re.finditer(r"!\[([^\]]*)\]\(([^)]+)\)", text):
        out.append(_emphasis(text[pos:m.start()]))
        alt, name = m.groups()
        src = images.get(name)
        src = (f"data:image/png;base64,{base64.b64encode(src).decode('ascii')}"
               if src is not None else name)
        out.append(f'<img alt="{html.escape(alt)}" src="{html.escape(src)}">')
        pos = m.end()
    out.append(_emphasis(text[pos:]))
    return "".join(out)


def _emphasis(text):
    text = html.escape(text, quote=False)
    text = re.sub(r"`([^`]+)`", r"<code>\1</code>", text)
    text = re.sub(r"\*\*(.+?)\*\*", r"<strong>\1</strong>", text)
    return re.sub(r"(?<![\w*])\*(?!\s)(.+?)(?<!\s)\*(?![\w*])", r"<em>\1</em>", text)


def _cells(row):
    return [c.strip() for c in row.strip().strip("|").split("|")]


def markdown_to_html(markdown: str, title: str, images: dict | None = None) -> str:
    """The Markdown of the report as a self-contained HTML page.

    Parameters
    ----------
    markdown : str
        The report (:func:`~drillsim.advise.report_markdown`).
    title : str
        The page's title.
    images : dict of str -> bytes, optional
        PNG files by the name the Markdown gives them, embedded in the page.

    Returns
    -------
    str
        An HTML5 document.
    """
    images = images or {}
    body, lines, i = [], markdown.splitlines(), 0
    while i < len(lines):
        line = lines[i]
        if not line.strip():
            i += 1
        elif line.startswith("#"):
            level = len(line) - len(line.lstrip("#"))
            body.append(f"<h{level}>{_inline(line[level:].strip(), images)}</h{level}>")
            i += 1
        elif line.startswith("|"):
            rows = []
            while i < len(lines) and lines[i].startswith("|"):
                rows.append(_cells(lines[i]))
                i += 1
            head, rest = rows[0], [r for r in rows[1:] if not all(set(c) <= set("-: ")
                                                                  for c in r)]
            body.append("<table><thead><tr>" + "".join(f"<th>{_inline(c, images)}</th>"
                                                        for c in head) + "</tr></thead><tbody>"
                        + "".join("<tr>" + "".join(f"<td>{_inline(c, images)}</td>" for c in r)
                                  + "</tr>" for r in rest) + "</tbody></table>")
        elif line.startswith("- "):
            items = []
            while i < len(lines) and lines[i].startswith("- "):
                items.append(lines[i][2:])
                i += 1
                while i < len(lines) and lines[i].startswith("  ") and lines[i].strip():
                    items[-1] += " " + lines[i].strip()
                    i += 1
            body.append("<ul>" + "".join(f"<li>{_inline(t, images)}</li>" for t in items)
                        + "</ul>")
        else:
            para = []
            while i < len(lines) and lines[i].strip() and not lines[i].startswith(("#", "|",
                                                                                      "- ")):
                para.append(lines[i].strip())
                i += 1
            body.append(f"<p>{_inline(' '.join(para), images)}</p>")
    return ("<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
            f"<title>{html.escape(title)}</title>\n<style>{STYLE}</style>\n</head>\n<body>\n"
            + "\n".join(body) + "\n</body>\n</html>\n")
