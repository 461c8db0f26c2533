#!/usr/bin/python3
"""Layering check of the project's own #include "..." lines (ctest: layout.includes).

Scans sim/, planners/, eval/, render/ and tools/ and exits 1, naming every offending
file:line, when

  * a library includes a header of a library it may not depend on. The order is
    sim < planners < eval < tools, and render depends on sim only:
      sim       includes only sim
      planners  includes sim and planners
      eval      includes sim, planners and eval (not render, not tools)
      render    includes sim and render
      tools     includes anything of ours
    and nothing includes a trackcover/tools/ header (there is no such public header);
  * two folders include each other, directly or around a longer loop. A folder is a
    library's public include dir (<lib>/include/), its src/ root, each folder under src/
    (planners/src/greedy, sim/src/coverage, ...) on its own, or tools/;
  * a quoted include resolves to no file in the tree (it would escape the check).

An include is resolved as the compiler does: beside the including file first, then in the
library's own include/ and src/, then in every library's public include/ (a wrong one is
still reported, even though the build would then fail to find it).

Usage: check_includes.py [SOURCE_DIR]   (the repository root; default: two levels up)
"""
import os
import re
import sys

LIBRARIES = ("sim", "planners", "eval", "render", "tools")
ALLOWED = {
    "sim": {"sim"},
    "planners": {"sim", "planners"},
    "eval": {"sim", "planners", "eval"},
    "render": {"sim", "render"},
    "tools": {"sim", "planners", "eval", "render", "tools"},
}
SOURCE_SUFFIXES = (".hpp", ".cpp", ".h", ".hh", ".cc", ".cxx", ".ipp", ".inl")
INCLUDE = re.compile(r'^\s*#\s*include\s*"([^"]+)"')


def library_of(root, path):
    rel = os.path.relpath(path, root).split(os.sep)
    return rel[0] if rel and rel[0] in LIBRARIES else None


def folder_of(root, path):
    """The layering folder of a file: <lib>/include, <lib>/src[/sub...], or tools."""
    rel = os.path.relpath(os.path.dirname(path), root).split(os.sep)
    if len(rel) >= 2 and rel[1] == "include":
        return "/".join(rel[:2])
    return "/".join(rel)


def include_lines(path):
    """(line number, included text) of each quoted include. Block comments are not skipped:
    an include line inside one is checked too (a false alarm is seen, a miss is not)."""
    with open(path, encoding="utf-8", errors="replace") as f:
        for number, line in enumerate(f, 1):
            match = INCLUDE.match(line)
            if match:
                yield number, match.group(1)


def resolve(root, path, included):
    lib = library_of(root, path)
    candidates = [os.path.join(os.path.dirname(path), included)]
    if lib != "tools":
        candidates += [os.path.join(root, lib, "include", included),
                       os.path.join(root, lib, "src", included)]
    else:
        candidates.append(os.path.join(root, "tools", included))
    candidates += [os.path.join(root, other, "include", included) for other in LIBRARIES]
    for candidate in candidates:
        if os.path.isfile(candidate):
            return os.path.normpath(candidate)
    return None


def sources(root):
    for lib in LIBRARIES:
        for dirpath, dirnames, filenames in os.walk(os.path.join(root, lib)):
            dirnames[:] = sorted(d for d in dirnames if not d.startswith("."))
            for name in sorted(filenames):
                if name.endswith(SOURCE_SUFFIXES):
                    yield os.path.join(dirpath, name)


def strongly_connected(edges):
    """Tarjan's components of the folder graph (dict: folder -> set of folders)."""
    index, low, stack, on_stack, components = {}, {}, [], set(), []
    counter = [0]

    def visit(v):
        index[v] = low[v] = counter[0]
        counter[0] += 1
        stack.append(v)
        on_stack.add(v)
        for w in sorted(edges.get(v, ())):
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
            components.append(sorted(component))

    for v in sorted(edges):
        if v not in index:
            visit(v)
    return components


def main():
    root = os.path.abspath(sys.argv[1] if len(sys.argv) > 1 else
                           os.path.join(os.path.dirname(__file__), "..", ".."))
    errors = []
    edges = {}  # folder -> {folder: [file:line, ...]}
    scanned = 0
    for path in sources(root):
        scanned += 1
        lib = library_of(root, path)
        where_from = folder_of(root, path)
        for number, included in include_lines(path):
            where = f"{os.path.relpath(path, root)}:{number}"
            if included.startswith("trackcover/tools/"):
                errors.append(f"{where}: includes \"{included}\": nothing includes trackcover/tools")
                continue
            target = resolve(root, path, included)
            if target is None:
                errors.append(f"{where}: \"{included}\" resolves to no file of the tree")
                continue
            target_lib = library_of(root, target)
            if target_lib is None:
                errors.append(f"{where}: \"{included}\" resolves outside the libraries "
                              f"({os.path.relpath(target, root)})")
                continue
            if target_lib not in ALLOWED[lib]:
                errors.append(f"{where}: {lib} includes \"{included}\" of {target_lib} "
                              f"({lib} may include {', '.join(sorted(ALLOWED[lib]))})")
            where_to = folder_of(root, target)
            if where_to != where_from:
                edges.setdefault(where_from, {}).setdefault(where_to, []).append(where)
    graph = {a: set(b) for a, b in edges.items()}
    for component in strongly_connected(graph):
        if len(component) < 2:
            continue
        members = set(component)
        errors.append("folders include each other: " + ", ".join(component))
        for a in component:
            for b in sorted(graph.get(a, ())):
                if b in members:
                    shown = edges[a][b][:3]
                    more = len(edges[a][b]) - len(shown)
                    errors.append(f"  {a} includes {b}: " + ", ".join(shown) +
                                  (f" and {more} more" if more else ""))
    for error in errors:
        print(error)
    if errors:
        print(f"check_includes: {len(errors)} problem(s) in {scanned} files", file=sys.stderr)
        return 1
    print(f"check_includes: {scanned} files, {sum(len(b) for b in graph.values())} folder "
          f"dependencies, no layering problem")
    return 0


if __name__ == "__main__":
    sys.exit(main())
