"""Find import cycles inside a package (default: gaitplan), counting every import statement.

    python tools/check_imports.py [PACKAGE_DIR]

Reads the source (nothing is imported): every `import` / `from ... import`, at module level or
inside a function, is an edge from the importing module to the imported one. `from pkg import
name` is an edge to `pkg.name` when that is a module, else to `pkg`; importing `a.b.c` from
outside package `a.b` also runs `a/b/__init__.py`, so it adds an edge to `a.b` (and to `a`).
Prints each cycle as a chain of modules and exits 1 if there is any, else prints
`no import cycle in N modules` and exits 0.
"""

from __future__ import annotations

import argparse
import ast
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def module_names(package_dir: Path) -> dict[str, Path]:
    """Dotted module name -> file, for every .py below `package_dir` (packages as `a.b`)."""
    base = package_dir.parent
    modules = {}
    for path in sorted(package_dir.rglob("*.py")):
        parts = list(path.relative_to(base).with_suffix("").parts)
        if parts[-1] == "__init__":
            parts.pop()
        modules[".".join(parts)] = path
    return modules


def imports_of(name: str, path: Path, modules: dict[str, Path]) -> set[str]:
    """Modules of `modules` that module `name` imports, directly or through package inits."""
    is_package = path.name == "__init__.py"
    package = name if is_package else name.rpartition(".")[0]
    found: set[str] = set()
    for node in ast.walk(ast.parse(path.read_text(), str(path))):
        if isinstance(node, ast.Import):
            targets = [alias.name for alias in node.names]
        elif isinstance(node, ast.ImportFrom):
            if node.level:
                base = package.split(".")
                base = base[: len(base) - node.level + 1]
                source = ".".join(base + ([node.module] if node.module else []))
            else:
                source = node.module or ""
            targets = [
                f"{source}.{a.name}" if f"{source}.{a.name}" in modules else source
                for a in node.names
            ]
        else:
            continue
        for target in targets:
            found |= _with_parent_packages(target, name, modules)
    found.discard(name)
    return found


def _with_parent_packages(target: str, importer: str, modules: dict[str, Path]) -> set[str]:
    """`target` and the package inits that importing it runs, as seen from `importer`."""
    out = set()
    parts = target.split(".")
    for i in range(1, len(parts) + 1):
        prefix = ".".join(parts[:i])
        inside = importer == prefix or importer.startswith(prefix + ".")
        if prefix in modules and (i == len(parts) or not inside):
            out.add(prefix)
    return out


def find_cycles(graph: dict[str, set[str]]) -> list[list[str]]:
    """Strongly connected components with more than one module (Tarjan), each as a cycle path."""
    index: dict[str, int] = {}
    low: dict[str, int] = {}
    stack: list[str] = []
    on_stack: set[str] = set()
    components: list[list[str]] = []

    def visit(v: str) -> None:
        index[v] = low[v] = len(index)
        stack.append(v)
        on_stack.add(v)
        for w in sorted(graph[v]):
            if w not in index:
                visit(w)
                low[v] = min(low[v], low[w])
            elif w in on_stack:
                low[v] = min(low[v], index[w])
        if low[v] == index[v]:
            component = []
            while True:
                w = stack.pop()
                on_stack.discard(w)
                component.append(w)
                if w == v:
                    break
            if len(component) > 1:
                components.append(sorted(component))

    sys.setrecursionlimit(max(sys.getrecursionlimit(), 10 * len(graph) + 100))
    for v in sorted(graph):
        if v not in index:
            visit(v)
    return [_cycle_path(graph, set(c)) for c in components]


def _cycle_path(graph: dict[str, set[str]], component: set[str]) -> list[str]:
    """One cycle through the component's first module, found by breadth-first search."""
    start = min(component)
    previous: dict[str, str] = {}
    frontier = [start]
    while frontier:
        nxt = []
        for v in frontier:
            for w in sorted(graph[v] & component):
                if w == start:
                    path = [v]
                    while path[-1] != start:
                        path.append(previous[path[-1]])
                    return [start, *reversed(path[:-1]), start]
                if w not in previous:
                    previous[w] = v
                    nxt.append(w)
        frontier = nxt
    return sorted(component)


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("package_dir", nargs="?", default=str(ROOT / "gaitplan"))
    args = parser.parse_args(argv)
    package_dir = Path(args.package_dir).resolve()
    if not (package_dir / "__init__.py").is_file():
        print(f"error: {args.package_dir}: not a package folder (no __init__.py)", file=sys.stderr)
        return 1
    modules = module_names(package_dir)
    graph = {name: imports_of(name, path, modules) for name, path in modules.items()}
    cycles = find_cycles(graph)
    for cycle in cycles:
        print("import cycle: " + " -> ".join(cycle))
    if cycles:
        return 1
    print(f"no import cycle in {len(modules)} modules")
    return 0


if __name__ == "__main__":
    sys.exit(main())
