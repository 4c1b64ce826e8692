#!/usr/bin/env python3
"""check.py - the floors of the code: no include points up a floor, no circle of files.

Reads every #include "..." line of core/, api/ and service/ (the files git tracks, or all when
this is not a checkout) and fails when
- a file includes a header of a floor above its own;
- a file includes a header of another folder that is not that folder's one header (the headers
  a folder offers are listed in PUBLIC; everything else in a folder is its own business);
- headers include each other in a circle;
- a folder that is not one of FLOORS holds C files (a new folder must take its place here);
- the README's layout section does not list every floor, one line a folder.
Then, when release objects are built (build/, as `make test` builds them first), it reads the
symbols each object defines and uses (nm) and fails on a circle of files that call each other,
which includes alone cannot show (one header per folder hides who calls whom inside it).
Prints what it found; exit status 0 clean, 1 otherwise.
"""
import os
import subprocess
import sys

# Bottom to top: a file may include its own folder's headers and the offered headers of the
# folders before its own.
FLOORS = [
    "core",
    "api/base",
    "api/json",
    "api/problems",
    "api/request",
    "api/encode",
    "api/render",
    "api/endpoints",
    "api",
    "service/base",
    "service/server",
    "service/cli",
    "service",
]
# What each folder offers the floors above it.
PUBLIC = {
    "core": {"sync.h", "sync_limits.h", "sync_assert.h"},
    "api/base": {"api_base.h"},
    "api/json": {"api_json.h"},
    "api/problems": {"api_problems.h"},
    "api/request": {"api_request.h"},
    "api/encode": {"api_encode.h"},
    "api/endpoints": {"api_endpoints.h"},
    "api/render": {"api_render.h"},
    "api": {"api.h"},
    "service/base": {"svc_base.h"},
    "service/server": {"svc_server.h"},
    "service/cli": {"svc_cli.h"},
    "service": set(),
}


def sources(root):
    try:
        out = subprocess.run(["git", "ls-files", "core", "api", "service"], cwd=root,
                             capture_output=True, text=True, check=True).stdout.split()
    except (OSError, subprocess.CalledProcessError):
        out = []
        for top in ("core", "api", "service"):
            for d, _, files in os.walk(os.path.join(root, top)):
                out += [os.path.relpath(os.path.join(d, f), root) for f in files]
    return sorted(f for f in out if f.endswith((".c", ".h")))


def includes(root, path):
    found = []
    with open(os.path.join(root, path), encoding="utf-8") as f:
        for n, line in enumerate(f, 1):
            s = line.strip()
            if s.startswith("#include \""):
                found.append((n, s.split('"')[1]))
    return found


def check_includes(root):
    problems = []
    files = sources(root)
    graph = {}
    for f in files:
        folder = os.path.dirname(f)
        if folder not in FLOORS:
            problems.append(f"{f}: folder {folder}/ is not a floor of tests/layers/check.py")
            continue
        mine = FLOORS.index(folder)
        graph.setdefault(f, [])
        for n, inc in includes(root, f):
            target = os.path.normpath(os.path.join(folder, inc))
            tfolder = os.path.dirname(target)
            where = f"{f}:{n}: #include \"{inc}\""
            if not os.path.exists(os.path.join(root, target)):
                problems.append(f"{where} names no file")
                continue
            if tfolder not in FLOORS:
                problems.append(f"{where} points outside the floors")
                continue
            theirs = FLOORS.index(tfolder)
            if theirs > mine:
                problems.append(f"{where} points up, from {folder}/ to {tfolder}/")
            elif tfolder != folder and os.path.basename(target) not in PUBLIC[tfolder]:
                problems.append(f"{where} reaches into {tfolder}/, which offers only "
                                + ", ".join(sorted(PUBLIC[tfolder])))
            if target.endswith(".h"):
                graph[f].append(target)
    for circle in circles(graph):
        problems.append("headers in a circle: " + " -> ".join(circle + [circle[0]]))
    return problems, len(files)


def circles(graph):
    """Strongly connected components of more than one node, or a node that reaches itself."""
    index, low, stack, on, out = {}, {}, [], set(), []
    counter = [0]

    def visit(v):
        index[v] = low[v] = counter[0]
        counter[0] += 1
        stack.append(v)
        on.add(v)
        for w in graph.get(v, ()):
            if w not in index:
                visit(w)
                low[v] = min(low[v], low[w])
            elif w in on:
                low[v] = min(low[v], index[w])
        if low[v] == index[v]:
            comp = []
            while True:
                w = stack.pop()
                on.discard(w)
                comp.append(w)
                if w == v:
                    break
            if len(comp) > 1 or v in graph.get(v, ()):
                out.append(sorted(comp))

    sys.setrecursionlimit(10000)
    for v in sorted(graph):
        if v not in index:
            visit(v)
    return out


def check_calls(root, build):
    """Circles of release objects that call each other, from nm's defined and undefined symbols."""
    objs = []
    for top in ("core", "api", "service"):
        for d, _, files in os.walk(os.path.join(root, build, top)):
            for f in files:
                o = os.path.join(d, f)
                src = os.path.relpath(o, os.path.join(root, build))[:-2] + ".c"
                if f.endswith(".o") and os.path.exists(os.path.join(root, src)):
                    objs.append(o)  # an object whose source is gone is stale: not read
    if not objs:
        return None, 0
    defines, uses = {}, {}
    for o in objs:
        out = subprocess.run(["nm", o], capture_output=True, text=True, check=True).stdout
        d, u = set(), set()
        for line in out.splitlines():
            f = line.split()
            if len(f) >= 2 and f[-2] == "U":
                u.add(f[-1])
            elif len(f) >= 3 and f[-2] in "TDBRCGSVW":
                d.add(f[-1])
        defines[o], uses[o] = d, u
    owner = {}
    for o, syms in defines.items():
        for s in syms:
            owner.setdefault(s, set()).add(o)
    graph = {o: sorted({b for s in uses[o] for b in owner.get(s, ()) if b != o}) for o in objs}
    problems = []
    for c in circles(graph):
        names = [os.path.relpath(x, os.path.join(root, build)) for x in c]
        ties = []
        for a in c:
            for b in c:
                shared = sorted(s for s in uses[a] if b in owner.get(s, ())) if a != b else []
                if shared:
                    ties.append(f"{os.path.basename(a)} -> {os.path.basename(b)}: "
                                + ", ".join(shared[:4]))
        problems.append("files that call each other in a circle: " + ", ".join(names)
                        + "\n    " + "\n    ".join(ties))
    return problems, len(objs)


def check_readme(root):
    """The README's layout section lists every floor, one line a folder, and no other folder."""
    try:
        text = open(os.path.join(root, "README.md"), encoding="utf-8").read()
    except OSError:
        return ["README.md is missing"]
    if "## Layout" not in text:
        return ["README.md has no ## Layout section"]
    section = text.split("## Layout", 1)[1].split("\n## ", 1)[0]
    listed = [line.split()[0].rstrip("/") for line in section.splitlines()
              if line[:1].isalpha() and line.split()[0].endswith("/")]
    problems = [f"README's layout lists no line for {fl}/" for fl in FLOORS if fl not in listed]
    problems += [f"README's layout lists {fl}/, which is not a floor" for fl in listed
                 if fl.split("/")[0] in ("core", "api", "service") and fl not in FLOORS]
    return problems


def main():
    root = os.path.abspath(sys.argv[1] if len(sys.argv) > 1 else ".")
    build = sys.argv[2] if len(sys.argv) > 2 else "build"
    problems, n_files = check_includes(root)
    problems += check_readme(root)
    calls, n_objs = check_calls(root, build)
    if calls is None:
        problems.append(f"no release objects under {build}/: build first (make all)")
    else:
        problems += calls
    for p in problems:
        print("layers: " + p)
    print(f"layers: {n_files} files on {len(FLOORS)} floors, {n_objs} objects: "
          f"{len(problems)} problems")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
