#!/usr/bin/env python3
"""The component catalogue stays whole: scc/model/Components.def is the one table of the robot
components scc knows, and the places that cannot be made from it are checked against it here:
- every row with OVER_ICE 1 has a Slice interface in scc/wire/Components.ice, and every
  interface there is such a row (or a base listed in SLICE_ONLY);
- scc-generate(1) lists exactly the rows' getters, scc-format(5) exactly their members, in
  the table's order.
A mismatch fails, naming the component and the file.

usage: component-catalogue.py SOURCE_DIR
"""
import re
import sys

SLICE_ONLY = {"Observer"}  # the observers' common base, not a component of its own
ROW = re.compile(r'^SCC_COMPONENT\((\w+),\s*(\w+),\s*(\w+),\s*"([^"]+)",\s*([01]),', re.M)


def main(src):
    text = open(f"{src}/scc/model/Components.def", encoding="utf-8").read()
    rows = [dict(member=m[0], component=m[1], getter=m[2], header=m[3], ice=m[4] == "1")
            for m in ROW.findall(re.sub(r"\s+", " ", text).replace("SCC_COMPONENT", "\nSCC_COMPONENT"))]
    bad = []
    if not rows:
        bad.append("no row read from scc/model/Components.def")
    ice = open(f"{src}/scc/wire/Components.ice", encoding="utf-8").read()
    interfaces = set(re.findall(r"^\s*interface\s+(\w+)", ice, re.M))
    over_ice = {r["component"] for r in rows if r["ice"]}
    for c in sorted(over_ice - interfaces):
        bad.append(f"{c} travels over Ice (Components.def) but scc/wire/Components.ice has no interface {c}")
    for c in sorted(interfaces - over_ice - SLICE_ONLY):
        bad.append(f"scc/wire/Components.ice has interface {c}, which Components.def does not list with OVER_ICE 1")
    for r in rows:
        try:
            open(f"{src}/{r['header']}", encoding="utf-8").close()
        except OSError:
            bad.append(f"{r['member']}: header {r['header']} does not exist")

    generate = open(f"{src}/man/scc-generate.1", encoding="utf-8").read()
    context = generate[generate.find(".SS The group's context"):]
    context = context[:context.find(".SS ", 4)]
    getters = re.findall(r"^\.BR (get\w+)\(\) [,;]", context, re.M)
    if getters != [r["getter"] for r in rows]:
        bad.append(f"man/scc-generate.1 lists the getters {getters}; Components.def has "
                   f"{[r['getter'] for r in rows]}")
    fmt = open(f"{src}/man/scc-format.5", encoding="utf-8").read()
    start = fmt.find(".BR " + rows[0]["member"] + " ,") if rows else -1
    members = re.findall(r"^\.BR? (\w+)(?: [,;])?$", fmt[start:start + 2000], re.M) if start >= 0 else []
    members = [m for m in members if m != "and"][:len(rows)]
    if members != [r["member"] for r in rows]:
        bad.append(f"man/scc-format.5 lists the members {members}; Components.def has "
                   f"{[r['member'] for r in rows]}")
    for b in bad:
        print("FAIL:", b)
    print(f"{len(rows)} components checked")
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1] if len(sys.argv) > 1 else "."))
