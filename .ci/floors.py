"""The package's floors, measured: import circles and private names imported across modules.

``python .ci/floors.py`` prints, among drillsim's top-level modules (``drillsim.<name>``
with everything under it), each strongly connected component of more than one module
with the edges inside it, then every ``from X import _name`` whose ``X`` is another
module than the importer (a package's ``__init__`` re-exporting a private name of one of
its submodules counts; importing a private module, ``from . import _jit``, does not).  It
exits 1 when either list is not empty.  Imports under ``TYPE_CHECKING`` are left out,
as in pyproject.toml's import-linter contracts (an annotation is no dependency at run
time); ``--type-checking`` counts them too.
"""

from __future__ import annotations

import ast
import sys
from collections import defaultdict
from pathlib import Path

SRC = Path(__file__).resolve().parent.parent / "src"


def top_level_graph(type_checking: bool) -> dict[str, set[str]]:
    """Edges between the top-level modules of drillsim (grimp, function-level imports too)."""
    import grimp

    graph = grimp.build_graph("drillsim", include_external_packages=False,
                              exclude_type_checking_imports=not type_checking)
    edges = defaultdict(set)
    for module in graph.modules:
        parts = module.split(".")
        for imported in graph.find_modules_directly_imported_by(module):
            a = parts[1] if len(parts) > 1 else "<root>"
            b = imported.split(".")[1] if "." in imported else "<root>"
            if a != b:
                edges[a].add(b)
    return edges


def components(edges: dict[str, set[str]]) -> list[list[str]]:
    """Strongly connected components of more than one node (Tarjan, iterative)."""
    index, low, stack, on, out = {}, {}, [], set(), []
    nodes = set(edges) | {b for bs in edges.values() for b in bs}
    for root in sorted(nodes):
        if root in index:
            continue
        work = [(root, iter(sorted(edges.get(root, ()))))]
        index[root] = low[root] = len(index)
        stack.append(root)
        on.add(root)
        while work:
            v, children = work[-1]
            for w in children:
                if w not in index:
                    index[w] = low[w] = len(index)
                    stack.append(w)
                    on.add(w)
                    work.append((w, iter(sorted(edges.get(w, ())))))
                    break
                if w in on:
                    low[v] = min(low[v], index[w])
            else:
                work.pop()
                if work:
                    low[work[-1][0]] = min(low[work[-1][0]], low[v])
                if low[v] == index[v]:
                    comp = []
                    while True:
                        w = stack.pop()
                        on.discard(w)
                        comp.append(w)
                        if w == v:
                            break
                    if len(comp) > 1:
                        out.append(sorted(comp))
    return out


def _module_name(path: Path, src: Path) -> tuple[str, bool]:
    parts = list(path.relative_to(src).with_suffix("").parts)
    package = parts[-1] == "__init__"
    if package:
        parts.pop()
    return ".".join(parts), package


def private_imports(src: Path = SRC, package_name: str = "drillsim") -> list[str]:
    """``from X import _name`` across modules: ``importer: X._name`` for each (the modules
    of the package ``package_name`` under the directory ``src``)."""
    found = []
    for path in sorted((src / package_name).rglob("*.py")):
        importer, package = _module_name(path, src)
        base = importer.split(".") if package else importer.split(".")[:-1]
        for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
            if not isinstance(node, ast.ImportFrom):
                continue
            if node.level:
                parent = base[:len(base) - node.level + 1]
                source = ".".join(parent + ([node.module] if node.module else []))
            else:
                source = node.module or ""
            if source == importer:
                continue
            for alias in node.names:
                name = alias.name
                if not name.startswith("_") or name.startswith("__"):
                    continue
                if (src / Path(*source.split("."), name)).is_dir() or \
                        (src / Path(*source.split("."), name + ".py")).is_file():
                    continue          # a private submodule, not a private name
                found.append(f"{importer}: {source}.{name}")
    return found


def main(argv: list[str]) -> int:
    sys.path.insert(0, str(SRC))
    edges = top_level_graph("--type-checking" in argv)
    cycles = components(edges)
    for comp in cycles:
        members = set(comp)
        print(f"import circle of {len(comp)} top-level modules:")
        for a in comp:
            print(f"  {a} -> {', '.join(sorted(edges[a] & members))}")
    private = private_imports()
    for line in private:
        print("private name imported across modules:", line)
    print(f"{len(cycles)} import circle(s), {len(private)} private name(s) imported across modules")
    return 1 if cycles or private else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
