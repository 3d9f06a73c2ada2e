#!/usr/bin/env bash
# Builds the seed corpora of the fuzz targets (see README.md) from every statechart file we
# have: the real ArmarX samples, the packages scc ships, the examples, and the test data (which
# holds the broken variants).
#
#   tests/fuzz/make-corpus.sh OUT [SAMPLES]
#
# OUT/read_validate  seeds of fuzz_read_validate: state files as they are, group files with a
#                    'G' in front, profiles files with 'P', and every group folder as a 'B'
#                    bundle ("\x01<name>\n<contents>" per file: the group file, its state files
#                    and its package's profiles)
# OUT/values         seeds of fuzz_values: every default value and condition expression found,
#                    behind the byte that selects its type
# OUT/conditions     seeds of fuzz_conditions: every condition expression found, as it is
# OUT/profiles       seeds of fuzz_profiles: every profiles file, as it is
# OUT/ice_params     seeds of fuzz_ice_params: each default value as the inputs of an Ice
#                    request (enter, sendEvent, VisitCallback::finished), in the Ice 1.1
#                    encoding, behind the byte that selects the operation
# Files are named by the SHA-1 of their contents, so the same seed is kept once.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
src=$(cd "$here/../.." && pwd)
out=${1:?usage: make-corpus.sh OUT [SAMPLES]}
samples=${2:-$src/../shared/armarx-samples}
[[ -f "$samples/MANIFEST.txt" ]] || { echo "make-corpus.sh: no ArmarX samples at $samples" >&2; exit 2; }
mkdir -p "$out/read_validate" "$out/values" "$out/conditions" "$out/profiles" "$out/ice_params"

python3 - "$out" "$samples" "$src/packages" "$src/examples" "$src/tests/cli" "$src/tests/unit/data" <<'EOF'
import hashlib, os, sys, xml.etree.ElementTree as ET

out, roots = sys.argv[1], sys.argv[2:]

def save(kind, data):
    path = os.path.join(out, kind, hashlib.sha1(data).hexdigest())
    if not os.path.exists(path):
        with open(path, "wb") as f:
            f.write(data)

def read(path):
    with open(path, "rb") as f:
        return f.read()

# fuzz_values selects the type with its first byte: the 15 single kinds in scc's TypeKind
# order, then List(T) of them, then Map(T); 45 is a condition expression.
SINGLES = ["Bool", "Int", "Float", "Double", "String", "Vector3Base", "QuaternionBase", "PoseBase",
           "FramedPositionBase", "FramedDirectionBase", "FramedOrientationBase", "FramedPoseBase",
           "MatrixFloatBase", "ChannelRefBase", "DatafieldRefBase"]
SHORT = ["bool", "int", "float", "double", "string", "Vector3", "Quaternion", "Pose", "FramedPosition",
         "FramedDirection", "FramedOrientation", "FramedPose", "Matrix", "ChannelRef", "DatafieldRef"]

def single_index(name):
    name = name.strip().removeprefix("::").removeprefix("armarx::")
    for i, s in enumerate(SINGLES):
        if name in (s, s + "VariantData", SHORT[i]):
            return i
    return None

def type_index(text):
    text = text.strip()
    if "(" in text and text.endswith(")"):
        head, inner = text[:-1].split("(", 1)
        i = single_index(inner)
        if i is None:
            return None
        if head.strip().endswith("SingleTypeVariantListBase") or head.strip() == "List":
            return 15 + i
        if head.strip().endswith("StringValueMapBase") or head.strip() == "Map":
            return 30 + i
        return None
    return single_index(text)

# The Ice 1.1 encoding of the operations' parameters (see fuzz_ice_params.cpp).
def ice_size(n):
    return bytes([n]) if n < 255 else b"\xff" + n.to_bytes(4, "little")

def ice_string(text):
    data = text.encode()
    return ice_size(len(data)) + data

def ice_params(params):
    return ice_size(len(params)) + b"".join(ice_string(n) + ice_string(t) + ice_string(j) for n, t, j in params)

def type_name(i):
    short = SHORT[i % 15]
    return short if i < 15 else ("List(%s)" if i < 30 else "Map(%s)") % short

def ice_requests(i, json):
    params = ice_params([("p", type_name(i), json)])
    visit = (7).to_bytes(8, "little")
    # enter with a null callback proxy, then with an indirect one ("cb" @ adapter "A")
    save("ice_params", b"\x00" + visit + ice_string("S") + params + b"\x00\x00")
    save("ice_params", b"\x00" + visit + ice_string("S") + params + ice_string("cb") + ice_string("")
         + b"\x00\x00\x00\x01\x00\x01\x01\x00" + ice_string("A"))
    save("ice_params", b"\x01" + visit + ice_string("Go") + params)
    save("ice_params", b"\x04" + visit + ice_string("Success") + params + ice_string(""))

def values_of(data):
    try:
        root = ET.fromstring(data)
    except ET.ParseError:
        return
    for p in root.iter("Parameter"):
        i = type_index(p.get("type", ""))
        for d in p.iter("DefaultValue"):
            if i is not None and d.get("value") is not None:
                save("values", bytes([i]) + d.get("value").encode())
                ice_requests(i, d.get("value"))
    for c in root.iter("Condition"):
        if c.get("expression") is not None:
            save("values", bytes([45]) + c.get("expression").encode())
            save("conditions", c.get("expression").encode())

def package_root(group_dir):
    # <Package>/source/<Package>/statecharts/<Group>, as scc's Workspace sees it.
    statecharts = os.path.dirname(group_dir)
    inner = os.path.dirname(statecharts)
    source = os.path.dirname(inner)
    if (os.path.basename(statecharts) == "statecharts" and os.path.basename(source) == "source"
            and os.path.basename(os.path.dirname(source)) == os.path.basename(inner)):
        return os.path.dirname(source)
    return None

for root in roots:
    for dirpath, dirnames, filenames in os.walk(root):
        dirnames.sort()
        for name in sorted(filenames):
            path = os.path.join(dirpath, name)
            if not os.path.isfile(path):
                continue
            if name.endswith(".scgxml"):
                data = read(path)
                save("read_validate", b"G" + data)
                bundle = b"B\x01" + name.encode() + b"\n" + data
                for other in sorted(os.listdir(dirpath)):
                    if other.endswith(".xml") and os.path.isfile(os.path.join(dirpath, other)):
                        bundle += b"\x01" + other.encode() + b"\n" + read(os.path.join(dirpath, other))
                pkg = package_root(dirpath)
                if pkg is not None:
                    for pdir, _, pfiles in os.walk(os.path.join(pkg, "data")):
                        for p in sorted(pfiles):
                            if p.startswith("StatechartProfiles-") and p.endswith(".xml"):
                                bundle += b"\x01" + p.encode() + b"\n" + read(os.path.join(pdir, p))
                save("read_validate", bundle)
            elif name.endswith(".xml"):
                data = read(path)
                if name.startswith("StatechartProfiles-"):
                    save("read_validate", b"P" + data)
                    save("profiles", data)
                else:
                    save("read_validate", data)
                    values_of(data)
EOF
for kind in read_validate values conditions profiles ice_params; do
  echo "make-corpus.sh: $(ls "$out/$kind" | wc -l) seeds for fuzz_$kind in $out/$kind"
done
