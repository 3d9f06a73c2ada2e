#!/usr/bin/env python3
"""Where a simulated robot's camera looks, from the URDF and the last row of an
`scc run --sim-record` file: forward kinematics written here from the URDF's joint origins and
axes (not the robot's own code), so a test of LookTo checks the head, not LookTo's own claim.
Usage: gaze.py URDF RECORD.csv CAMERA_LINK X Y Z [PLATFORM_X PLATFORM_Y PLATFORM_YAW]
Prints the angle (rad) between the camera's x axis and the direction to (X, Y, Z) mm."""
import csv, math, sys
import xml.etree.ElementTree as ET

def rot(axis, a):
    x, y, z = axis
    c, s, t = math.cos(a), math.sin(a), 1 - math.cos(a)
    return [[t*x*x + c, t*x*y - s*z, t*x*z + s*y],
            [t*x*y + s*z, t*y*y + c, t*y*z - s*x],
            [t*x*z - s*y, t*y*z + s*x, t*z*z + c]]

def rpy(r, p, y):
    return mul(rot((0, 0, 1), y), mul(rot((0, 1, 0), p), rot((1, 0, 0), r)))

def mul(a, b):
    return [[sum(a[i][k] * b[k][j] for k in range(3)) for j in range(3)] for i in range(3)]

def apply(m, v):
    return [sum(m[i][k] * v[k] for k in range(3)) for i in range(3)]

def main():
    urdf, record, camera = sys.argv[1:4]
    target = [float(v) / 1000 for v in sys.argv[4:7]]
    px, py, pyaw = (float(v) for v in sys.argv[7:10]) if len(sys.argv) > 9 else (0, 0, 0)
    last = list(csv.DictReader(open(record)))[-1]
    joints = {}
    for j in ET.parse(urdf).getroot().iter("joint"):
        o = j.find("origin")
        a = j.find("axis")
        joints[j.find("child").get("link")] = dict(
            name=j.get("name"), type=j.get("type"), parent=j.find("parent").get("link"),
            xyz=[float(v) for v in (o.get("xyz", "0 0 0") if o is not None else "0 0 0").split()],
            rpy=[float(v) for v in (o.get("rpy", "0 0 0") if o is not None else "0 0 0").split()],
            axis=[float(v) for v in (a.get("xyz") if a is not None else "1 0 0").split()])
    chain, link = [], camera
    while link in joints:
        chain.append(joints[link])
        link = joints[link]["parent"]
    R, p = rot((0, 0, 1), pyaw), [px / 1000, py / 1000, 0]
    for j in reversed(chain):
        p = [p[i] + d for i, d in enumerate(apply(R, j["xyz"]))]
        R = mul(R, rpy(*j["rpy"]))
        if j["type"] in ("revolute", "continuous"):
            R = mul(R, rot(j["axis"], float(last[j["name"]])))
    gaze = [R[i][0] for i in range(3)]
    to = [target[i] - p[i] for i in range(3)]
    cross = [gaze[1]*to[2] - gaze[2]*to[1], gaze[2]*to[0] - gaze[0]*to[2], gaze[0]*to[1] - gaze[1]*to[0]]
    print("%.4f" % math.atan2(math.sqrt(sum(c * c for c in cross)), sum(g * t for g, t in zip(gaze, to))))

main()
