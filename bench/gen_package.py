#!/usr/bin/env python3
"""Generate a synthetic ArmarX statechart package for benchmarks.

    gen_package.py --states N --groups G --seed S [--user-code] OUTDIR

writes OUTDIR/<Pkg>/source/<Pkg>/statecharts/<Group>/<Group>.scgxml, one <State>.xml per state and
OUTDIR/<Pkg>/data/<Pkg>/StatechartProfiles-<Pkg>.xml, in the ArmarX editor's style (tabs, the element
order of scc-format(5), parameters and substates sorted by name, a blank line at the end).

The charts are meant to be valid, so that `scc validate OUTDIR` reports nothing:
- every state has an upper-case unique uuid; parameters of several types, with ArmarX-JSON defaults
  (general and per profile) in the shapes the editor writes;
- states nest several levels deep inside a group (a composite state contains at least one state of
  the level below), and composite states use public states of earlier groups as RemoteStates, so
  the hierarchy continues across groups; substates only refer "downwards", so there are no cycles;
- every composite state has EndStates Success and Failure (sometimes one more); every event a
  substate can raise has a transition (Failure usually does too), every substate and end state is
  reachable from the start state;
- every required input without a default is mapped on every way into its substate, from a
  parameter of the parent or an output of the substate the transition leaves, always of the same
  type (a parameter name fixes its type).
Same arguments, same bytes.
"""
from __future__ import annotations

import argparse
import json
import os
import random
import struct
import sys
import uuid as uuidlib

# --------------------------------------------------------------------------------------------
# Types and values (JSON shapes copied from the editor's files in armarx-samples)

SINGLE = "::armarx::SingleVariantBase"
LIST = "::armarx::SingleTypeVariantListBase"
MAP = "::armarx::StringValueMapBase"

ICE = {
    "bool": "::armarx::BoolVariantData",
    "int": "::armarx::IntVariantData",
    "float": "::armarx::FloatVariantData",
    "double": "::armarx::DoubleVariantData",
    "string": "::armarx::StringVariantData",
    "Vector3": "::armarx::Vector3Base",
    "Quaternion": "::armarx::QuaternionBase",
    "FramedPosition": "::armarx::FramedPositionBase",
    "FramedPose": "::armarx::FramedPoseBase",
    "ChannelRef": "::armarx::ChannelRefBase",
}


def ice_type(doc: str) -> str:
    if doc.startswith("List("):
        return f"{LIST}({ICE[doc[5:-1]]})"
    if doc.startswith("Map("):
        return f"{MAP}({ICE[doc[4:-1]]})"
    return ICE[doc]


def f32(x: float) -> float:
    """The double closest to the float32 nearest x (the editor stores floats like that)."""
    return struct.unpack("f", struct.pack("f", x))[0]


def g15(x: float) -> str:
    return "%.15g" % x


def g6(x: float) -> str:
    return "%g" % x


WORDS = ["Armar3_Base", "TCP R", "Grasp0", "vitaliscereal", "RiceBox", "handright3a", "HipYawRightArm",
         "Open Preshape", "Close Preshape", "cup", "sponge", "LeftArm", "RightArm", "table", "shelf"]
JOINTS = ["Shoulder 1 L", "Shoulder 2 L", "Elbow L", "Underarm L", "Wrist 1 L", "Hip Yaw", "Neck 1 Pitch",
          "LeftFrontalShoulder", "LeftSaggitalShoulder", "LeftAxialShoulder", "LeftFrontalElbow"]


class Values:
    """Random values and their ArmarX JSON and docValue texts."""

    def __init__(self, rng: random.Random):
        self.rng = rng

    def _num(self, lo: float, hi: float, step: float) -> float:
        return f32(round(self.rng.uniform(lo, hi) / step) * step)

    def plain(self, doc: str):
        """(JSON value of the variant, docValue text) for a single type."""
        r = self.rng
        if doc == "bool":
            b = r.random() < 0.5
            return b, "True" if b else "False"
        if doc == "int":
            v = r.choice([0, 1, 3, 4, 5, 10, 50, 100, 1000, 5000, 50000])
            return v, str(v)
        if doc == "float":
            v = r.choice([f32(r.choice([0.25, 0.5, 1.0, 2.0, 10.0, 25.0, 27.0, 60.0, 100000.0])),
                          self._num(0.0, 3.0, 0.0001)])
            return v, g15(v)
        if doc == "double":
            v = round(r.uniform(0, 10), r.choice([1, 3, 6]))
            return v, g15(v)
        if doc == "string":
            v = r.choice(WORDS)
            return v, v
        if doc == "Vector3":
            v = {"x": self._num(-5000, 5000, 1), "y": self._num(-5000, 5000, 1), "z": self._num(-3, 3, 0.01)}
            return v, "\\n".join(g6(v[k]) for k in "xyz")
        if doc == "Quaternion":
            v = {"qw": 1.0, "qx": 0.0, "qy": 0.0, "qz": 0.0}
            return v, "1\\n0\\n0\\n0"
        if doc == "FramedPosition":
            v = {"agent": "Armar3", "frame": "Armar3_Base", "x": self._num(0, 1000, 10),
                 "y": self._num(0, 1000, 10), "z": self._num(500, 1500, 10)}
            return v, "\\n".join(g6(v[k]) for k in "xyz") + "\\nframe: Armar3_Base agent: Armar3"
        if doc == "FramedPose":
            v = {"agent": "Armar3", "frame": "Armar3_Base", "qw": 1.0, "qx": 0.0, "qy": 0.0, "qz": 0.0,
                 "x": self._num(0, 1000, 10), "y": self._num(0, 1000, 10), "z": self._num(500, 1500, 10)}
            return v, "\\n".join(g6(v[k]) for k in "xyz") + "\\n1\\n0\\n0\\n0\\nframe: Armar3_Base agent: Armar3"
        raise ValueError(doc)

    def single(self, doc: str):
        v, text = self.plain(doc)
        return {"type": SINGLE, "variant": {"typeName": ICE[doc], "value": v}}, text

    def armarx(self, doc: str):
        """(value attribute, docValue attribute) of a DefaultValue."""
        if doc.startswith("List("):
            inner = doc[5:-1]
            items = [self.single(inner) for _ in range(self.rng.randint(1, 3))]
            obj = {"array": [i[0] for i in items], "type": LIST}
            text = "\\n".join(i[1] for i in items)
        elif doc.startswith("Map("):
            inner = doc[4:-1]
            keys = sorted(self.rng.sample(JOINTS, self.rng.randint(1, 4)))
            items = {k: self.single(inner) for k in keys}
            obj = {"map": {k: v[0] for k, v in items.items()}, "type": MAP}
            text = "".join(f"{k}: {items[k][1]}\\n" for k in keys)
        else:
            obj, text = self.single(doc)
        return json.dumps(obj, separators=(",", ":")), text


# --------------------------------------------------------------------------------------------
# Names. A parameter's name fixes its type: <base><suffix>, the type is the base's.

PARAM_BASES = [
    ("ObjectName", "string"), ("GraspName", "string"), ("GraspPreposeName", "string"), ("HandName", "string"),
    ("KinematicChainName", "string"), ("FrameName", "string"), ("HandShapeName", "string"),
    ("TimeoutMs", "int"), ("TimeToWait", "int"), ("MaxIterations", "int"), ("RetryCount", "int"),
    ("CounterMaxValue", "int"),
    ("PositionalAccuracy", "float"), ("OrientationalAccuracy", "float"), ("ForceThreshold", "float"),
    ("TorqueThreshold", "float"), ("MaxVelocity", "float"),
    ("Tolerance", "double"), ("Gain", "double"),
    ("ResetSimObjectPose", "bool"), ("UseCollisionCheck", "bool"), ("Verbose", "bool"),
    ("TargetPosition", "Vector3"), ("Offset", "Vector3"), ("TargetOrientation", "Quaternion"),
    ("TcpTargetPose", "FramedPosition"), ("PlacePosition", "FramedPosition"), ("ObjectPose", "FramedPose"),
    ("Waypoints", "List(Vector3)"), ("TargetPositions", "List(Vector3)"), ("ObjectNames", "List(string)"),
    ("Weights", "List(float)"),
    ("JointTargetPose", "Map(float)"), ("JointTargetVelocity", "Map(float)"),
    ("CounterId", "ChannelRef"),
]
SUFFIXES = ["Pick", "Place", "Final", "Init", "Pre", "Left", "Right", "Main"]

VERBS = ["Move", "Grasp", "Place", "Open", "Close", "Look", "Find", "Lift", "Lower", "Push", "Pull", "Rotate",
         "Align", "Approach", "Retreat", "Wait", "Check", "Localize", "Detect", "Track", "Pour", "Wipe",
         "Reach", "Scan", "Calibrate", "Init", "Reset", "Measure", "Select", "Hold"]
NOUNS = ["Object", "Hand", "Arm", "Platform", "Head", "Joints", "Pose", "Tcp", "Gripper", "Table", "Cup", "Box",
         "Door", "Drawer", "Handle", "Shelf", "Target", "Marker", "Bottle", "Sponge"]
TOPICS = ["Grasping", "Placing", "Platform", "HeadControl", "HandControl", "ArmMotion", "Vision", "Memory",
          "Navigation", "Handover", "Pouring", "Wiping", "Opening", "Inspection", "Calibration", "Teleop",
          "Bimanual", "Drawer", "Door", "Kitchen"]
LEAF_EVENTS = ["Success", "OnPoseReached", "TargetReached", "Done", "ObjectNotFound", "MaxCountReached",
               "MaxCountNotReached", "Timeout", "GraspFinished", "ObjectLost", "Collision"]
EXTRA_END = ["ObjectNotFound", "Timeout", "Aborted", "NotReachable"]
FAILURE_DESCRIPTION = "Event for statechart-internal failures or optionally user-code failures"
PROXIES = [
    "ArmarXCoreInterfaces.systemObserver", "ArmarXCoreInterfaces.conditionHandler",
    "RobotAPIInterfaces.kinematicUnit", "RobotAPIInterfaces.kinematicUnitObserver",
    "RobotAPIInterfaces.robotStateComponent", "RobotAPIInterfaces.tcpControlUnit",
    "RobotAPIInterfaces.handUnit", "RobotAPIInterfaces.platformUnit", "RobotAPIInterfaces.forceTorqueObserver",
    "MemoryXInterfaces.objectMemoryObserver", "MemoryXInterfaces.priorKnowledge",
    "MemoryXInterfaces.workingMemory", "ArmarXSimulationInterfaces.simulatorInterface",
]
# Two profile trees, as in real workspaces (Armar3 like the tutorials, TEO like TEOWaving).
PROFILES = [("Armar3Base", ["Armar3Simulation", "Armar3Real"]), ("TEO", ["TEOSimulation", "TEOReal"])]
ALL_PROFILES = [p for base, children in PROFILES for p in [base] + children]

TYPE_OF = dict(PARAM_BASES)  # name -> docType, grows as names are derived


def derived(name: str, suffix: str) -> str | None:
    new = name + suffix
    if TYPE_OF.setdefault(new, TYPE_OF[name]) != TYPE_OF[name]:
        return None
    return new


# --------------------------------------------------------------------------------------------
# Model

class Param:
    __slots__ = ("name", "doc", "optional", "defaults", "description")

    def __init__(self, name, doc, optional=False, defaults=None, description=None):
        self.name, self.doc, self.optional = name, doc, optional
        self.defaults = defaults or []  # [(profile or None, value, docValue)]
        self.description = description

    @property
    def needs_mapping(self) -> bool:
        return not self.optional and not any(p is None for p, _, _ in self.defaults)


class Sub:
    __slots__ = ("name", "kind", "target", "event", "layout")

    def __init__(self, name, kind, target=None, event=None, layout=None):
        self.name, self.kind, self.target, self.event, self.layout = name, kind, target, event, layout


class Transition:
    __slots__ = ("frm", "to", "event", "mappings", "to_local", "to_output", "support")

    def __init__(self, frm, to, event):
        self.frm, self.to, self.event = frm, to, event
        self.mappings, self.to_local, self.to_output = [], [], []  # [(sourceType, from, to)]
        self.support = []


class State:
    def __init__(self, name, uid, group, level):
        self.name, self.uuid, self.group, self.level = name, uid, group, level
        self.inputs: dict[str, Param] = {}
        self.outputs: dict[str, Param] = {}
        self.locals: dict[str, Param] = {}
        self.events: list[tuple[str, str | None]] = []
        self.substates: list[Sub] = []
        self.start: str | None = None
        self.start_mappings: list = []
        self.start_support: list = []
        self.transitions: list[Transition] = []
        self.public = False
        self.width, self.height = "800", "600"

    def raisable(self) -> list[str]:
        out = []
        for e, _ in self.events:
            if e not in out:
                out.append(e)
        for s in self.substates:
            if s.kind == "End" and s.event not in out:
                out.append(s.event)
        if "Failure" not in out:
            out.append("Failure")
        return out


class Group:
    def __init__(self, name, package, index):
        self.name, self.package, self.index = name, package, index
        self.states: list[State] = []
        self.proxies: list[str] = []
        self.configurations: list[tuple[str, str]] = []

    @property
    def offerer(self) -> str:
        return self.name + "RemoteStateOfferer"


# --------------------------------------------------------------------------------------------
# Generation

class Generator:
    def __init__(self, args):
        self.args = args
        self.rng = random.Random(args.seed)
        self.values = Values(self.rng)
        self.uuids: set[str] = set()
        self.groups: list[Group] = []
        self.public_pool: list[State] = []  # public states of the groups made so far

    def uuid(self) -> str:
        while True:
            u = str(uuidlib.UUID(int=self.rng.getrandbits(128), version=4)).upper()
            if u not in self.uuids:
                self.uuids.add(u)
                return u

    def coord(self, lo=20.0, hi=900.0) -> str:
        v = round(self.rng.uniform(lo, hi), self.rng.choice([0, 2, 3]))
        return f"{v:.3f}".rstrip("0").rstrip(".")

    def layout(self):
        size = self.rng.choice(["100.002", "200", "200", "150"])
        return (self.coord(), self.coord(), size)

    def support(self):
        return [(self.coord(), self.coord()) for _ in range(self.rng.choice([1, 1, 1, 2, 4, 7]))]

    def param(self, name: str, kind: str = "input") -> Param:
        """A new parameter of type TYPE_OF[name] with a random default policy."""
        r = self.rng
        doc = TYPE_OF[name]
        p = Param(name, doc)
        if doc == "ChannelRef" or kind == "output":
            return p  # no defaults for references and outputs (as the editor's files)
        if kind == "local":
            return p
        x = r.random()
        if x < 0.30:  # required, no default: every way in must map it
            pass
        elif x < 0.70:  # general default, sometimes a profile-specific one too
            p.defaults.append((None, *self.values.armarx(doc)))
            if r.random() < 0.3:
                p.defaults.append((r.choice(ALL_PROFILES), *self.values.armarx(doc)))
        elif x < 0.85:  # defaults only for some profiles (not for Root): still must be mapped
            for prof in sorted(r.sample(["Armar3Base", "Armar3Simulation", "TEOSimulation"], r.randint(1, 2))):
                p.defaults.append((prof, *self.values.armarx(doc)))
        else:  # optional, with a default
            p.optional = True
            p.defaults.append((r.choice([None, "Armar3Base"]), *self.values.armarx(doc)))
        if r.random() < 0.1:
            p.description = f"{name} of the {r.choice(NOUNS).lower()}"
        return p

    # ---- leaves ------------------------------------------------------------------------

    def fill_leaf(self, s: State):
        r = self.rng
        bases = r.sample(PARAM_BASES, r.randint(1, 7))
        n_in = max(1, len(bases) - r.randint(0, 3))
        for name, _ in bases[:n_in]:
            if r.random() < 0.2:
                name = derived(name, r.choice(SUFFIXES)) or name
            s.inputs.setdefault(name, self.param(name))
        for name, _ in bases[n_in:]:
            s.outputs.setdefault(name, self.param(name, "output"))
        if r.random() < 0.2:
            s.locals["CounterId"] = self.param("CounterId", "local")
        if r.random() < 0.8:
            s.events.append(("Failure", FAILURE_DESCRIPTION))
        for e in r.sample(LEAF_EVENTS, r.choice([1, 1, 2, 2, 3])):
            s.events.append((e, None))

    # ---- composite states -----------------------------------------------------------------

    def parent_source(self, P: State, need: Param) -> str:
        """The name of a parameter of P (input or local) that feeds `need` (same type)."""
        r = self.rng
        for pool in (P.locals, P.inputs):
            if need.name in pool:
                return need.name
        if r.random() < 0.15:  # reuse a parent parameter of the same type under another name
            same = [p.name for p in list(P.inputs.values()) + list(P.locals.values()) if p.doc == need.doc]
            if same:
                return r.choice(same)
        name = need.name
        if r.random() < 0.15:
            name = derived(need.name, r.choice(SUFFIXES)) or need.name
            for pool in (P.locals, P.inputs):
                if name in pool:
                    return name
        if need.doc == "ChannelRef":
            P.locals[name] = self.param(name, "local")
        else:
            p = self.param(name)
            if len(P.inputs) >= self.args.max_inputs and p.needs_mapping:
                p.defaults = [(None, *self.values.armarx(p.doc))]
                p.optional = False
            P.inputs[name] = p
        return name

    def mappings_into(self, P: State, target: State, source: State | None) -> list:
        """Mappings for a way into a substate of state `target` (from `source`, None for the start)."""
        r = self.rng
        out = []
        for p in sorted(target.inputs.values(), key=lambda q: q.name):
            if not p.needs_mapping and r.random() > 0.25:
                continue
            if source is not None:
                outs = [o for o in source.outputs.values() if o.doc == p.doc]
                named = [o for o in outs if o.name == p.name]
                if outs and r.random() < 0.8:
                    out.append(("Output", (named or [r.choice(outs)])[0].name, p.name))
                    continue
            out.append(("Parent", self.parent_source(P, p), p.name))
        return out

    def instance_name(self, target: State, used: set[str]) -> str:
        name = target.name
        for suffix in [""] + SUFFIXES + [str(i) for i in range(2, 1000)]:
            if name + suffix not in used:
                return name + suffix
        raise RuntimeError("no free substate name")

    def fill_composite(self, s: State, below: list[State], lower: list[State]):
        """below: states of level s.level-1 of the group; lower: all states of lower levels."""
        r = self.rng
        k = r.randint(2, self.args.max_substates)
        targets = [(r.choice(below), "Local")]
        remote_pool = self.public_pool
        for _ in range(k - 1):
            if remote_pool and r.random() < self.args.remote_ratio:
                targets.append((r.choice(remote_pool), "Remote"))
            else:
                targets.append((r.choice(lower), "Local"))
        used = {"Success", "Failure"}
        chain: list[Sub] = []
        for t, kind in targets:
            name = self.instance_name(t, used)
            used.add(name)
            chain.append(Sub(name, kind, target=t, layout=self.layout()))
        r.shuffle(chain)  # the start state is any of them
        ends = {"Success": Sub("Success", "End", event="Success", layout=self.layout()),
                "Failure": Sub("Failure", "End", event="Failure", layout=self.layout())}

        # Events and where they go: the first event of a substate continues the chain, the others
        # go anywhere (another substate, back to itself, an end state), Failure mostly to Failure.
        plan: list[tuple[Sub, str, str | None]] = []
        secondary = []
        for i, sub in enumerate(chain):
            events = sub.target.raisable()
            first = next(e for e in events if e != "Failure") if any(e != "Failure" for e in events) else None
            for e in events:
                if e == "Failure":
                    plan.append((sub, e, "Failure" if r.random() < 0.85 else None))
                elif e == first:
                    plan.append((sub, e, chain[i + 1].name if i + 1 < len(chain) else "Success"))
                else:
                    x = r.random()
                    to = "Success" if x < 0.3 else "Failure" if x < 0.45 else r.choice(chain).name
                    secondary.append(len(plan))
                    plan.append((sub, e, to))
        if not any(to == "Failure" for _, _, to in plan):
            i = next(i for i, (_, e, _) in enumerate(plan) if e == "Failure")
            plan[i] = (plan[i][0], "Failure", "Failure")
        if secondary and r.random() < 0.2:
            extra = r.choice([e for e in EXTRA_END if e not in used] or ["Aborted"])
            if extra not in used:
                ends[extra] = Sub(extra, "End", event=extra, layout=self.layout())
                i = r.choice(secondary)
                plan[i] = (plan[i][0], plan[i][1], extra)
        by_name = {c.name: c for c in chain}

        # Mappings, in plan order so that locals set by ToParentsLocal can feed later substates.
        s.start = chain[0].name
        s.start_mappings = self.mappings_into(s, chain[0].target, None)
        if r.random() < 0.5:
            s.start_support = self.support()
        for sub, event, to in plan:
            if to is None:
                continue
            t = Transition(sub.name, to, event)
            src = sub.target
            if to in by_name:
                t.mappings = self.mappings_into(s, by_name[to].target, src)
                if src.outputs and r.random() < 0.3:
                    o = r.choice(sorted(src.outputs))
                    s.locals.setdefault(o, self.param(o, "local"))
                    t.to_local.append(("Output", o, o))
            elif to == "Success" and src.outputs and r.random() < 0.7:
                for o in sorted(r.sample(sorted(src.outputs), min(2, len(src.outputs)))):
                    s.outputs.setdefault(o, self.param(o, "output"))
                    t.to_output.append(("Output", o, o))
            t.support = self.support()
            s.transitions.append(t)
        s.substates = sorted(chain + list(ends.values()), key=lambda x: x.name)
        if r.random() < 0.8:
            s.events.append(("Failure", FAILURE_DESCRIPTION))
        s.width, s.height = r.choice([("800", "600"), (self.coord(800, 1200), self.coord(600, 900))])

    # ---- groups ---------------------------------------------------------------------------

    def state_name(self, used: set[str]) -> str:
        r = self.rng
        for _ in range(20):
            n = r.choice(VERBS) + r.choice(NOUNS)
            if r.random() < 0.2:
                n += r.choice(["Left", "Right", "Bimanual", "Fast", "Safe"])
            if n not in used:
                return n
        base = r.choice(VERBS) + r.choice(NOUNS)
        i = 2
        while f"{base}{i}" in used:
            i += 1
        return f"{base}{i}"

    def make_group(self, index: int, package: str, n: int) -> Group:
        r = self.rng
        g = Group(f"{TOPICS[index % len(TOPICS)]}{index:03d}Group", package, index)
        n_leaves = max(1, round(n * self.args.leaf_ratio)) if n > 1 else 1
        m = n - n_leaves
        depth = min(self.args.max_depth, m)
        levels = [0] * n_leaves + [1 + (j * depth) // m for j in range(m)]
        used: set[str] = set()
        by_level: dict[int, list[State]] = {}
        for lvl in levels:
            s = State(self.state_name(used), self.uuid(), g, lvl)
            used.add(s.name)
            if lvl == 0:
                self.fill_leaf(s)
            else:
                lower = [x for l2 in range(lvl) for x in by_level.get(l2, [])]
                self.fill_composite(s, by_level[lvl - 1], lower)
            by_level.setdefault(lvl, []).append(s)
            g.states.append(s)
        top = max(levels)
        for s in g.states:
            s.public = s.level == top or r.random() < self.args.public_ratio
        g.states.sort(key=lambda s: s.name)
        g.proxies = sorted(r.sample(PROXIES, r.randint(0, 4)))
        if g.proxies and r.random() < 0.5:
            lines = []
            for p in g.proxies:
                member = p.split(".")[1]
                key = member[0].upper() + member[1:] + "Name"
                lines.append(f"\n# Required Property\nArmarX.{g.offerer}.{key} = Armar3{member[0].upper() + member[1:]}\n")
            g.configurations.append(("Root", "".join(lines)))
            if r.random() < 0.3:
                g.configurations.append(("Armar3Simulation", lines[0]))
        return g

    def generate(self):
        a = self.args
        per, extra = divmod(a.states, a.groups)
        packages = [a.package] if a.packages == 1 else [f"{a.package}{i + 1}" for i in range(a.packages)]
        for i in range(a.groups):
            pkg = packages[i * len(packages) // a.groups]
            g = self.make_group(i, pkg, per + (1 if i < extra else 0))
            self.groups.append(g)
            self.public_pool.extend(s for s in g.states if s.public)
        return packages


# --------------------------------------------------------------------------------------------
# Writing, in the editor's style (see scc/io/WriteState.cpp)

def esc(v: str, quote: str = '"') -> str:
    v = v.replace("&", "&amp;").replace("<", "&lt;").replace(">", "&gt;")
    return v.replace('"', "&quot;") if quote == '"' else v.replace("'", "&apos;")


def write_params(out: list, tag: str, params: dict):
    if not params:
        out.append(f"\t<{tag}/>")
        return
    out.append(f"\t<{tag}>")
    for p in sorted(params.values(), key=lambda q: q.name):
        head = (f'\t\t<Parameter name="{p.name}" type="{ice_type(p.doc)}" docType="{p.doc}" '
                f'optional="{"yes" if p.optional else "no"}"')
        if not p.defaults and not p.description:
            out.append(head + "/>")
            continue
        out.append(head + ">")
        if p.description:
            out.append(f"\t\t\t<Description>{esc(p.description)}</Description>")
        for prof, value, doc in p.defaults:
            pa = f' profile="{prof}"' if prof else ""
            out.append(f"\t\t\t<DefaultValue{pa} value='{esc(value, chr(39))}' docValue=\"{esc(doc)}\"/>")
        out.append("\t\t</Parameter>")
    out.append(f"\t</{tag}>")


def write_mappings(out: list, tag: str, mappings: list, indent: str):
    if not mappings:
        out.append(f"{indent}<{tag}/>")
        return
    out.append(f"{indent}<{tag}>")
    for st, frm, to in mappings:
        out.append(f'{indent}\t<ParameterMapping sourceType="{st}" from="{frm}" to="{to}"/>')
    out.append(f"{indent}</{tag}>")


def write_support(out: list, points: list, indent: str):
    if not points:
        return
    out.append(f"{indent}<SupportPoints>")
    for x, y in points:
        out.append(f'{indent}\t<SupportPoint posX="{x}" posY="{y}"/>')
    out.append(f"{indent}</SupportPoints>")


def state_xml(s: State) -> str:
    out = ['<?xml version="1.0" encoding="utf-8"?>',
           f'<State version="1.2" name="{s.name}" uuid="{s.uuid}" width="{s.width}" height="{s.height}" '
           f'type="Normal State">']
    write_params(out, "InputParameters", s.inputs)
    write_params(out, "OutputParameters", s.outputs)
    write_params(out, "LocalParameters", s.locals)
    if not s.substates:
        out.append("\t<Substates/>")
    else:
        out.append("\t<Substates>")
        for sub in s.substates:
            left, top, size = sub.layout
            lay = f' left="{left}" top="{top}" boundingSquareSize="{size}"'
            if sub.kind == "End":
                out.append(f'\t\t<EndState name="{sub.name}" event="{sub.event}"{lay}/>')
            elif sub.kind == "Local":
                out.append(f'\t\t<LocalState name="{sub.name}" refuuid="{sub.target.uuid}"{lay}/>')
            else:
                out.append(f'\t\t<RemoteState name="{sub.name}" refuuid="{sub.target.uuid}" '
                           f'proxyName="{sub.target.group.offerer}"{lay}/>')
        out.append("\t</Substates>")
    if not s.events:
        out.append("\t<Events/>")
    else:
        out.append("\t<Events>")
        for name, desc in s.events:
            if desc is None:
                out.append(f'\t\t<Event name="{name}"/>')
            else:
                out.append(f'\t\t<Event name="{name}">')
                out.append(f"\t\t\t<Description>{esc(desc)}</Description>")
                out.append("\t\t</Event>")
        out.append("\t</Events>")
    if s.start is not None:
        out.append(f'\t<StartState substateName="{s.start}">')
        write_mappings(out, "ParameterMappings", s.start_mappings, "\t\t")
        write_support(out, s.start_support, "\t\t")
        out.append("\t</StartState>")
    if not s.transitions:
        out.append("\t<Transitions/>")
    else:
        out.append("\t<Transitions>")
        for t in s.transitions:
            out.append(f'\t\t<Transition from="{t.frm}" to="{t.to}" eventName="{t.event}">')
            write_mappings(out, "ParameterMappings", t.mappings, "\t\t\t")
            write_mappings(out, "ParameterMappingsToParentsLocal", t.to_local, "\t\t\t")
            write_mappings(out, "ParameterMappingsToParentsOutput", t.to_output, "\t\t\t")
            write_support(out, t.support, "\t\t\t")
            out.append("\t\t</Transition>")
        out.append("\t</Transitions>")
    out.append("</State>")
    return "\n".join(out) + "\n\n"


def group_xml(g: Group) -> str:
    out = ['<?xml version="1.0" encoding="utf-8"?>',
           f'<StatechartGroup name="{g.name}" package="{g.package}" generateContext="true">']
    if not g.proxies:
        out.append("\t<Proxies/>")
    else:
        out.append("\t<Proxies>")
        out.extend(f'\t\t<Proxy value="{p}"/>' for p in g.proxies)
        out.append("\t</Proxies>")
    if g.configurations:
        out.append("\t<Configurations>")
        for prof, text in g.configurations:
            out.append(f'\t\t<Configuration profileName="{prof}">{esc(text)}</Configuration>')
        out.append("\t</Configurations>")
    for s in g.states:
        vis = ' visibility="public"' if s.public else ""
        out.append(f'\t<State filename="{s.name}.xml"{vis}/>')
    out.append("</StatechartGroup>")
    return "\n".join(out) + "\n\n"


def profiles_xml(package: str) -> str:
    out = ['<?xml version="1.0" encoding="utf-8"?>', "<Profiles>"]
    for base, children in PROFILES:
        out.append(f'\t<Profile name="{base}">')
        out.append(f'\t\t<Package name="{package}"/>')
        out.extend(f'\t\t<Profile name="{c}"/>' for c in children)
        out.append("\t</Profile>")
    out.append("</Profiles>")
    return "\n".join(out) + "\n\n"


def user_code(group: str, state: str) -> tuple[str, str]:
    """<State>.h and <State>.cpp as a user writes them against the generated base (--user-code)."""
    h = (f'#pragma once\n\n#include "{state}.generated.h"\n\nnamespace {group} {{\n\n'
         f'// Uses the group name {group} in a comment and a string, as user code does.\n'
         f'class {state} : public {state}GeneratedBase<{state}> {{\n public:\n'
         f'  void onEnter() override;\n}};\n\n}}  // namespace {group}\n')
    cpp = (f'#include "{state}.h"\n\nnamespace {group} {{\n\n'
           f'void {state}::onEnter() {{ (void)"{group} state {state}"; }}\n\n}}  // namespace {group}\n')
    return h, cpp


def write_file(path: str, text: str):
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with open(path, "w", encoding="utf-8", newline="\n") as f:
        f.write(text)


def depth_of(s: State, memo: dict) -> int:
    """Nesting depth of a state: 1 for a leaf, across groups."""
    if id(s) not in memo:
        memo[id(s)] = 1 + max([depth_of(c.target, memo) for c in s.substates if c.target is not None], default=0)
    return memo[id(s)]


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0],
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--states", type=int, required=True, help="number of states in all")
    ap.add_argument("--groups", type=int, required=True, help="number of statechart groups")
    ap.add_argument("--seed", type=int, default=1, help="random seed (same seed, same files)")
    ap.add_argument("--package", default="SccBench", help="package name (prefix when --packages > 1)")
    ap.add_argument("--packages", type=int, default=1, help="spread the groups over this many packages")
    ap.add_argument("--max-depth", type=int, default=6, help="nesting levels of composite states in a group")
    ap.add_argument("--max-substates", type=int, default=6, help="most substates (besides end states) per state")
    ap.add_argument("--remote-ratio", type=float, default=0.2, help="share of substates that are RemoteStates")
    ap.add_argument("--leaf-ratio", type=float, default=0.45, help="share of states without substates")
    ap.add_argument("--public-ratio", type=float, default=0.25, help="share of non-top states that are public")
    ap.add_argument("--max-inputs", type=int, default=12, help="inputs a composite state collects before "
                                                               "it gives them defaults")
    ap.add_argument("--user-code", action="store_true", help="also write <State>.h/.cpp user code per state")
    ap.add_argument("--quiet", action="store_true", help="print no summary")
    ap.add_argument("outdir")
    a = ap.parse_args(argv)
    if a.states < a.groups or a.groups < 1 or a.packages < 1 or a.packages > a.groups:
        ap.error("need states >= groups >= packages >= 1")

    gen = Generator(a)
    packages = gen.generate()
    for pkg in packages:
        write_file(os.path.join(a.outdir, pkg, "data", pkg, f"StatechartProfiles-{pkg}.xml"), profiles_xml(pkg))
    n_files = len(packages)
    for g in gen.groups:
        d = os.path.join(a.outdir, g.package, "source", g.package, "statecharts", g.name)
        write_file(os.path.join(d, g.name + ".scgxml"), group_xml(g))
        for s in g.states:
            write_file(os.path.join(d, s.name + ".xml"), state_xml(s))
            if a.user_code:
                h, cpp = user_code(g.name, s.name)
                write_file(os.path.join(d, s.name + ".h"), h)
                write_file(os.path.join(d, s.name + ".cpp"), cpp)
        n_files += 1 + len(g.states) * (3 if a.user_code else 1)
    if not a.quiet:
        states = [s for g in gen.groups for s in g.states]
        subs = [c for s in states for c in s.substates]
        memo: dict = {}
        print(f"{a.outdir}: {len(packages)} package(s), {len(gen.groups)} groups, {len(states)} states, "
              f"{n_files} files, {sum(os.path.getsize(os.path.join(dp, f)) for dp, _, fs in os.walk(a.outdir) for f in fs)} bytes")
        print(f"  composite states {sum(1 for s in states if s.substates)}, "
              f"in-group levels <= {max(s.level for s in states) + 1}, "
              f"deepest hierarchy (across groups) {max(depth_of(s, memo) for s in states)}")
        print(f"  substates {len(subs)} (local {sum(c.kind == 'Local' for c in subs)}, "
              f"remote {sum(c.kind == 'Remote' for c in subs)}, end {sum(c.kind == 'End' for c in subs)}), "
              f"transitions {sum(len(s.transitions) for s in states)}, "
              f"parameters {sum(len(s.inputs) + len(s.outputs) + len(s.locals) for s in states)}, "
              f"mappings {sum(len(s.start_mappings) + sum(len(t.mappings) + len(t.to_local) + len(t.to_output) for t in s.transitions) for s in states)}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
