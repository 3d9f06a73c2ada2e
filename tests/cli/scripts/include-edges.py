#!/usr/bin/env python3
"""The layering of ARCHITECTURE.md, checked: every `#include "scc/<layer>/..."` and
`#include "tools/..."` in the product's sources goes to a layer its own layer may use. A
forbidden edge fails the test, naming the file, the line and the rule; a source folder that the
table does not know fails too, so that a new layer gets its row.

usage: include-edges.py SOURCE_DIR
"""
import os
import re
import sys

# What each layer may include besides itself (ARCHITECTURE.md, "Layers").
BASE = {"support"}
RUNTIME = BASE | {"model", "json", "runtime", "runtime/components", "runtime/observers"}
ALLOWED = {
    "support": set(),
    "model": BASE,
    "json": BASE | {"model"},
    "io": BASE | {"model"},
    "resolve": BASE | {"model", "io"},
    "check": BASE | {"model", "json", "io", "resolve"},
    "gen": BASE | {"model", "json", "io", "resolve"},
    "clone": BASE | {"model", "io", "resolve"},
    "tooling": BASE,
    "usercode": BASE | {"model", "json", "io", "resolve", "gen", "clone", "tooling"},
    "runtime": BASE | {"model", "json"},
    "runtime/components": BASE | {"model", "json", "runtime"},
    "runtime/observers": BASE | {"model", "json", "runtime", "runtime/components"},
    "wire": RUNTIME,
    "sim": RUNTIME,
    "launch": RUNTIME | {"io", "resolve", "check", "wire", "sim", "monitor"},
    "testing": BASE | {"model", "json", "io", "resolve"},
    "dot": BASE | {"model", "json", "io", "resolve"},
    "monitor": RUNTIME | {"io", "resolve"},
    # The programs: every layer, and the Clang library only through its loader's interface.
    "tools": RUNTIME | {"io", "resolve", "check", "gen", "clone", "tooling", "usercode", "wire", "sim",
                        "launch", "testing", "dot", "monitor"},
}
INCLUDE = re.compile(r'^\s*#\s*include\s+"((?:scc/)?(?:[a-z_]+/)*)[A-Za-z0-9_.]+\.h"')


def layer_of_include(path):
    parts = path.rstrip("/").split("/")
    if parts[0] == "tools":
        return "tools"
    if parts[0] != "scc" or len(parts) < 2:
        return None
    if parts[1] == "runtime" and len(parts) > 2:
        return "runtime/" + parts[2]
    return parts[1]


def main(src):
    bad = []
    files = 0
    roots = [os.path.join(src, "scc"), os.path.join(src, "tools")]
    for root in roots:
        for folder, _, names in os.walk(root):
            rel = os.path.relpath(folder, src)
            layer = layer_of_include(rel + "/")
            if layer is None:
                continue
            for name in names:
                if not name.endswith((".h", ".cpp")):
                    continue
                if layer not in ALLOWED:
                    bad.append(f"{rel}/{name}: folder '{rel}' has no row in include-edges.py (ARCHITECTURE.md)")
                    break
                files += 1
                with open(os.path.join(folder, name), encoding="utf-8") as f:
                    for number, line in enumerate(f, 1):
                        m = INCLUDE.match(line)
                        if not m:
                            continue
                        target = layer_of_include(m.group(1))
                        if target is None or target == layer:
                            continue
                        if target not in ALLOWED[layer]:
                            bad.append(f"{rel}/{name}:{number}: {layer} includes {target} "
                                       f"({line.strip()}); {layer} may use {', '.join(sorted(ALLOWED[layer])) or 'nothing'}")
    for b in bad:
        print("FAIL:", b)
    print(f"{files} files checked")
    return 1 if bad or files == 0 else 0


sys.exit(main(sys.argv[1]))
