#!/usr/bin/python3
"""The web face's modules import only downwards (docs/web.md#built-without-a-framework): no
circle in the graph of relative imports among server/web/*.js, and every import names a file
that is there. Usage: check_imports.py WEB_DIR (first the checker's own test: it must find the
circles it is given and pass a graph without one, or a broken pattern would pass any folder)."""
import pathlib
import re
import sys
import tempfile

# `import ... from './x.js'`, `import './x.js'`, `export ... from './x.js'` at a statement's start
# (a comment line never matches), and `import('./x.js')` anywhere.
STATIC = re.compile(r"^\s*(?:import|export)\b[^;'\"]*?(?:\bfrom\s*)?['\"](\./[^'\"]+)['\"]", re.M)
DYNAMIC = re.compile(r"\bimport\(\s*['\"](\./[^'\"]+)['\"]\s*\)")


def graph(folder: pathlib.Path) -> dict:
    edges = {}
    for path in sorted(folder.glob("*.js")):
        text = path.read_text(encoding="utf-8")
        edges[path.name] = sorted({pathlib.PurePosixPath(m).name
                                   for m in STATIC.findall(text) + DYNAMIC.findall(text)})
    return edges


def problems(edges: dict) -> list:
    found = [f"{a} imports {b}, which is not in the folder"
             for a, targets in edges.items() for b in targets if b not in edges]
    state = {}  # absent: unvisited; 1: on the current path; 2: done
    path = []

    def visit(node):
        state[node] = 1
        path.append(node)
        for nxt in edges.get(node, []):
            if nxt not in edges:
                continue
            if state.get(nxt) == 1:
                found.append("import circle: " + " -> ".join(path[path.index(nxt):] + [nxt]))
            elif nxt not in state:
                visit(nxt)
        path.pop()
        state[node] = 2

    for node in edges:
        if node not in state:
            visit(node)
    return found


def self_test() -> int:
    with tempfile.TemporaryDirectory() as tmp:
        d = pathlib.Path(tmp)
        (d / "app.js").write_text("import { a } from './page.js';\nimport {\n  b,\n} from './view.js';\n")
        (d / "page.js").write_text("// import { x } from './app.js';\nexport const a = 1;\n")
        (d / "view.js").write_text("import { a } from './page.js';\nexport const b = a;\n")
        clean = problems(graph(d))
        (d / "page.js").write_text("export const a = 1;\nconst later = () => import('./view.js');\n")
        (d / "view.js").write_text("import { a } from './page.js';\nexport const b = a;\n")
        dynamic = problems(graph(d))
        (d / "view.js").write_text("import { a } from './page.js';\nimport { c } from './app.js';\nexport const b = a;\n")
        static = problems(graph(d))
    ok = (clean == [] and any("page.js -> view.js -> page.js" in p for p in dynamic)
          and any("circle" in p and "app.js" in p for p in static))
    print("ok   the checker passes a tree and finds circles" if ok else
          f"FAIL the checker: clean={clean} dynamic={dynamic} static={static}")
    return 0 if ok else 1


def main() -> int:
    if self_test():
        return 1
    folder = pathlib.Path(sys.argv[1])
    edges = graph(folder)
    if "app.js" not in edges or not any(edges.values()):
        print(f"FAIL {folder}: no modules with imports found (wrong folder?)")
        return 1
    found = problems(edges)
    for p in found:
        print("FAIL " + p)
    if not found:
        print(f"ok   {len(edges)} modules, {sum(map(len, edges.values()))} imports, no circle")
    return 1 if found else 0


if __name__ == "__main__":
    sys.exit(main())
