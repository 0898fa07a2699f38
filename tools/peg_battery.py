#!/usr/bin/env python3
"""A battery of peg-in-hole problems none of the suite's files is tuned to,
and a table of how the planner does on them.

Written for this project (MIT OR Apache-2.0). Python standard library only.

    python3 tools/peg_battery.py DIR [--runs N] [--bin PATH] [--only SUBSTR] [--extracted] [--check]

writes each case under DIR/<case>/ (URDFs, STL meshes, a problem file),
runs `rrt-planner bench` on it and prints, per case: solved runs, median
whole-process time, median rotation and the centre travel as a share of
the straight way out, median and largest ("proven": solved with every
edge certified). Cases vary the shape (round or square peg, square,
octagonal or tessellated hole, a stepped shaft, a handle), the fit (2-7 %
of the peg's radius to spare on each side), the depth, the scale (radii
from 0.75 mm to 0.9 m), the representation (primitives, STL meshes, both) and the
assembly's attitude (upright, tilted, on its side).

Every case's goal is a pose: the start moved along the hole's axis until
the peg's foot clears the hole's mouth by a fifth of the peg's radius, so
the straight lift is the shortest path and its length is known. With
--check the script exits 1 unless every run of every case is proven,
turns less than 0.05 rad and, for pose goals, travels at most 5 % more
than the straight way (CI runs it; times are not checked). With
--extracted the goal is `extracted` instead (the peg's box clear of the
block's grown box) and the travel column is against that straight lift
(the way out of a tilted hole's box is longer than the lift out of the
hole: only upright cases are near 1).
"""

import csv
import math
import os
import subprocess
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import make_problems as mp  # noqa: E402


def matmul(a, b):
    return [[sum(a[i][k] * b[k][j] for k in range(3)) for j in range(3)] for i in range(3)]


def apply(m, v):
    return tuple(sum(m[i][k] * v[k] for k in range(3)) for i in range(3))


def rpy_of(m):
    """Fixed-axis roll-pitch-yaw of a rotation matrix (URDF's convention)."""
    p = math.asin(max(-1.0, min(1.0, -m[2][0])))
    if abs(math.cos(p)) > 1e-9:
        r = math.atan2(m[2][1], m[2][2])
        y = math.atan2(m[1][0], m[0][0])
    else:
        r, y = math.atan2(-m[1][2], m[1][1]), 0.0
    return (r, p, y)


class Assembly:
    """Places primitives and triangles in a tilted, shifted frame."""

    def __init__(self, rpy, shift):
        self.rot = mp.rpy_matrix(*rpy)
        self.shift = shift

    def point(self, p):
        q = apply(self.rot, p)
        return tuple(q[i] + self.shift[i] for i in range(3))

    def solid(self, xyz, rpy=(0, 0, 0)):
        return self.point(xyz), rpy_of(matmul(self.rot, mp.rpy_matrix(*rpy)))

    def axis(self):
        return apply(self.rot, (0.0, 0.0, 1.0))


def ngon(n, r, z, phase=0.0):
    return [(r * math.cos(2 * math.pi * k / n + phase), r * math.sin(2 * math.pi * k / n + phase), z)
            for k in range(n)]


def prism(n, r, z0, z1):
    """A closed n-gon prism (outward faces), vertices on radius r."""
    lo, hi = ngon(n, r, z0), ngon(n, r, z1)
    tris = []
    for k in range(n):
        k1 = (k + 1) % n
        tris += [(lo[k], lo[k1], hi[k1]), (lo[k], hi[k1], hi[k])]
        tris += [((0, 0, z0), lo[k1], lo[k]), ((0, 0, z1), hi[k], hi[k1])]
    return tris


def bore_block(n, r, depth, half, base):
    """A block [-half, half]^2 x [-base, depth] with a blind n-gon bore whose
    flats touch radius r, from z = 0 up (a closed surface)."""
    rv = r / math.cos(math.pi / n)
    ring0, ring1 = ngon(n, rv, 0.0), ngon(n, rv, depth)

    def square(k, z):
        a = 2 * math.pi * k / n
        c, s = math.cos(a), math.sin(a)
        f = half / max(abs(c), abs(s))
        return (c * f, s * f, z)

    tris = []
    for k in range(n):
        k1 = (k + 1) % n
        tris += mp.polygon([ring0[k], ring0[k1], ring1[k1], ring1[k]])
        tris += mp.polygon([(0.0, 0.0, 0.0), ring0[k1], ring0[k]])
        tris += mp.polygon([ring1[k], ring1[k1], square(k1, depth), square(k, depth)])
    lo, h = -base, half
    for x0, y0, x1, y1 in ((-h, -h, h, -h), (h, -h, h, h), (h, h, -h, h), (-h, h, -h, -h)):
        tris += mp.polygon([(x0, y0, lo), (x1, y1, lo), (x1, y1, depth), (x0, y0, depth)])
    tris += mp.polygon([(-h, -h, lo), (-h, h, lo), (h, h, lo), (h, -h, lo)])
    # The bore's floor sits at z = 0 and the block's solid below it, down to -base.
    return tris


def write_mesh_urdf(d, name, tris):
    mp.write_stl(os.path.join(d, name + ".stl"), tris)
    with open(os.path.join(d, name + ".urdf"), "w", newline="\n") as f:
        f.write(
            '<?xml version="1.0"?>\n<robot name="%s">\n  <link name="%s">\n'
            '    <collision><geometry><mesh filename="%s.stl"/></geometry></collision>\n'
            "  </link>\n</robot>\n" % (name, name, name)
        )


def square_hole(u, asm, side, depth, outer, base):
    """Four walls and a base around a blind square hole of `side` (boxes)."""
    wall = (outer - side) / 2
    xyz, rpy = asm.solid((0, 0, -base / 2))
    u.box("base", (outer, outer, base), xyz, rpy)
    for sgn, nm in ((-1, "neg"), (1, "pos")):
        xyz, rpy = asm.solid((sgn * (side / 2 + wall / 2), 0, depth / 2))
        u.box("wall_%s_x" % nm, (wall, outer, depth), xyz, rpy)
        xyz, rpy = asm.solid((0, sgn * (side / 2 + wall / 2), depth / 2))
        u.box("wall_%s_y" % nm, (side, wall, depth), xyz, rpy)


def octagon_hole(u, asm, apothem, depth, outer, base):
    """Eight wall boxes whose inner faces make a regular octagon."""
    t = outer / 2 - apothem
    chord = 2 * (apothem + t) * math.tan(math.pi / 8) + 1e-9
    xyz, rpy = asm.solid((0, 0, -base / 2))
    u.box("base", (outer, outer, base), xyz, rpy)
    for k in range(8):
        a = k * math.pi / 4
        c = apothem + t / 2
        xyz, rpy = asm.solid((c * math.cos(a), c * math.sin(a), depth / 2), (0, 0, a))
        u.box("wall_%d" % k, (t, chord, depth), xyz, rpy)


def case(root, name, scale, rpy, hole, peg, gap, depth, aside=0.0, foot=0.0005, extracted=False):
    """One problem: a peg of radius 15 mm x scale (round, square or stepped),
    `gap` x scale to spare on each side, in a hole `depth` x scale deep, its
    foot `foot` x scale above the floor; hole: 'square', 'octagon', 'mesh48',
    ... peg: 'cyl', 'box', 'mesh48', 'stepped', 'handle'."""
    s = scale
    r, g, dep, ft = 0.015 * s, gap * s, depth * s, foot * s
    outer, base = 0.080 * s, 0.010 * s
    shift = (0.3 * s, -0.2 * s, 0.5 * s)
    asm = Assembly(rpy, shift)
    d = os.path.join(root, name)
    os.makedirs(d, exist_ok=True)
    mp.ROOT = root

    length = dep + 0.020 * s
    if hole == "square":
        u = mp.Urdf("block", "Battery case %s: block with a square hole." % name, {})
        square_hole(u, asm, 2 * (r + g), dep, outer, base)
        u.write(name, "block.urdf")
    elif hole == "octagon":
        u = mp.Urdf("block", "Battery case %s: block with an octagonal hole." % name, {})
        octagon_hole(u, asm, r + g, dep, outer, base)
        u.write(name, "block.urdf")
    elif hole.startswith("mesh"):
        n = int(hole[4:])
        tris = bore_block(n, r + g, dep, outer / 2, base)
        write_mesh_urdf(d, "block", [tuple(asm.point(p) for p in t) for t in tris])
    else:
        raise ValueError(hole)

    if peg == "cyl":
        u = mp.Urdf("peg", "Battery case %s: round peg." % name, {})
        xyz, prpy = asm.solid((0, 0, ft + length / 2))
        u.cylinder("body", r, length, xyz, prpy)
        u.write(name, "peg.urdf")
    elif peg == "box":
        u = mp.Urdf("peg", "Battery case %s: square peg." % name, {})
        xyz, prpy = asm.solid((0, 0, ft + length / 2))
        u.box("body", (2 * r, 2 * r, length), xyz, prpy)
        u.write(name, "peg.urdf")
    elif peg == "stepped":
        # A shaft whose lower half is narrower: the wider upper half fits
        # the hole with the case's gap; the lower one with three times it.
        u = mp.Urdf("peg", "Battery case %s: stepped shaft." % name, {})
        xyz, prpy = asm.solid((0, 0, ft + length / 4))
        u.cylinder("foot", r - 2 * g, length / 2, xyz, prpy)
        xyz, prpy = asm.solid((0, 0, ft + 3 * length / 4))
        u.cylinder("upper", r, length / 2, xyz, prpy)
        u.write(name, "peg.urdf")
    elif peg == "handle":
        u = mp.Urdf("peg", "Battery case %s: square peg with a T handle." % name, {})
        xyz, prpy = asm.solid((0, 0, ft + length / 2))
        u.box("body", (2 * r, 2 * r, length), xyz, prpy)
        xyz, prpy = asm.solid((0, 0, ft + length + 0.3 * r), (0, math.pi / 2, 0))
        u.cylinder("handle", 0.3 * r, 6 * r, xyz, prpy)
        u.write(name, "peg.urdf")
    elif peg.startswith("mesh"):
        n = int(peg[4:])
        tris = prism(n, r, ft, ft + length)
        write_mesh_urdf(d, "peg", [tuple(asm.point(p) for p in t) for t in tris])
    else:
        raise ValueError(peg)

    # The straight way out: along the hole's axis until the foot is a fifth
    # of the radius above the mouth; then `aside` x the block's width along
    # the block's x axis.
    lift = dep - ft + 0.2 * r
    a = asm.axis()
    x = apply(asm.rot, (1.0, 0.0, 0.0))
    side = aside * outer
    goal = [lift * a[k] + side * x[k] for k in range(3)] + [0, 0, 0]
    with open(os.path.join(d, "problem.toml"), "w") as f:
        f.write('name = "%s"\nrobot = "peg.urdf"\nworld = "block.urdf"\n' % name)
        if extracted:
            f.write('goal = "extracted"\n')
        else:
            f.write("goal = [%s]\n" % ", ".join(mp.num(v) for v in goal))
    return os.path.join(d, "problem.toml"), lift + side


CASES = [
    # name, scale, attitude, hole, peg, gap (m at scale 1), depth
    ("cyl-square", 1, (0, 0, 0), "square", "cyl", 0.001, 0.050),
    ("cyl-square-tilted", 1, (0.3, 0.5, -0.4), "square", "cyl", 0.001, 0.050),
    ("box-square-tilted", 1, (0.7, -0.2, 1.1), "square", "box", 0.0005, 0.060),
    ("cyl-octagon", 1, (0, 0, 0.3), "octagon", "cyl", 0.0005, 0.050),
    ("cyl-octagon-side", 1, (math.pi / 2, 0, 0.2), "octagon", "cyl", 0.0005, 0.050),
    ("stepped-square", 1, (0.1, 0.2, 0.3), "square", "stepped", 0.0005, 0.080),
    ("handle-square", 1, (0, 0.3, 0), "square", "handle", 0.001, 0.040),
    ("pin-square-mm", 0.05, (0.2, 0.1, 0), "square", "cyl", 0.0008, 0.060),
    ("pile-octagon-2m", 60, (0, 0, 0.1), "octagon", "cyl", 0.0003, 0.050),
    ("cyl-mesh48", 1, (0.3, 0.5, -0.4), "mesh48", "cyl", 0.0005, 0.050),
    ("mesh24-mesh24", 1, (0, 0, 0), "mesh24", "mesh24", 0.001, 0.050),
    ("mesh96-mesh96", 1, (1.0, 0.2, 0.1), "mesh96", "mesh96", 0.0005, 0.050),
    ("mesh192-mesh192", 1, (0.3, 0.5, -0.4), "mesh192", "mesh192", 0.0005, 0.050),
    ("mesh384-mesh384", 1, (0.3, 0.5, -0.4), "mesh384", "mesh384", 0.0005, 0.050),
    ("mesh48-square", 1, (0.2, -0.6, 0.3), "square", "mesh48", 0.001, 0.050),
    ("mesh96-mesh96-deep", 1, (0, 0.4, 0), "mesh96", "mesh96", 0.0005, 0.150),
    ("mesh64-mesh64-mm", 0.1, (0.4, 0.2, 0.1), "mesh64", "mesh64", 0.0005, 0.050),
    # Goals beside the block: out, then across (shortest: an L).
    ("cyl-square-aside", 1, (0.3, 0.5, -0.4), "square", "cyl", 0.001, 0.050, 1.5),
    ("handle-square-aside", 1, (0, 0, 0.5), "square", "handle", 0.001, 0.040, 1.0),
    ("pin-octagon-aside-mm", 0.05, (0, 0.2, 0), "octagon", "cyl", 0.0005, 0.060, 2.0),
    ("mesh96-mesh96-aside", 1, (1.0, 0.2, 0.1), "mesh96", "mesh96", 0.0005, 0.050, 1.5),
    ("mesh192-mesh192-aside", 1, (0.3, 0.5, -0.4), "mesh192", "mesh192", 0.0005, 0.050, 1.5),
    ("cyl-mesh48-aside", 1, (0, 0, 0), "mesh48", "cyl", 0.0005, 0.050, 1.0),
]


def main():
    args = sys.argv[1:]
    if not args:
        sys.exit(__doc__)
    root = os.path.abspath(args[0])
    runs, binary, only, extracted, check = 20, "target/release/rrt-planner", None, False, False
    failures = []
    i = 1
    while i < len(args):
        if args[i] == "--runs":
            runs, i = int(args[i + 1]), i + 2
        elif args[i] == "--bin":
            binary, i = args[i + 1], i + 2
        elif args[i] == "--only":
            only, i = args[i + 1], i + 2
        elif args[i] == "--extracted":
            extracted, i = True, i + 1
        elif args[i] == "--check":
            check, i = True, i + 1
        else:
            sys.exit("unknown argument %s" % args[i])
    print("%-22s %7s %9s %9s %9s %9s %8s" % ("case", "proven", "plan ms", "whole ms", "max ms", "turn rad", "travel (max)"))
    for name, scale, rpy, hole, peg, gap, depth, *aside in CASES:
        if only and only not in name:
            continue
        if extracted and aside:
            continue
        problem, lift = case(root, name, scale, rpy, hole, peg, gap, depth, *aside, extracted=extracted)
        table = os.path.join(root, name, "bench.csv")
        out = subprocess.run(
            [binary, "bench", "--problem", problem, "--runs", str(runs), "--csv", table,
             "--planner", "rrt-connect"],
            capture_output=True, text=True,
        )
        if out.returncode != 0:
            print("%-22s failed: %s" % (name, out.stderr.strip().splitlines()[-1:]))
            failures.append("%s: bench failed" % name)
            continue
        rows = read_csv(table)
        whole = sorted(float(r["whole_s"]) * 1e3 for r in rows)
        plan = sorted(float(r["planning_s"]) * 1e3 for r in rows)
        turn = sorted(float(r["rotation_rad"]) for r in rows)
        travel = sorted(float(r["length_m"]) / lift for r in rows)
        solved = sum(1 for r in rows if r["solved"] == "true" and r["verified"] == "true")
        print("%-22s %3d/%-3d %9.2f %9.2f %9.2f %9.4f %5.3f (%5.3f)" % (
            name, solved, len(rows), median(plan), median(whole), whole[-1], median(turn) if turn else -1,
            median(travel), travel[-1]))
        sys.stdout.flush()
        if solved < len(rows):
            failures.append("%s: %d of %d runs proven" % (name, solved, len(rows)))
        if turn and turn[-1] >= 0.05:
            failures.append("%s: turned %.3f rad" % (name, turn[-1]))
        if not extracted and travel and travel[-1] > 1.05:
            failures.append("%s: travelled %.3f x the straight way" % (name, travel[-1]))
    if check and failures:
        sys.exit("peg battery: " + "; ".join(failures))


def median(v):
    return v[len(v) // 2] if v else float("nan")


def read_csv(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


if __name__ == "__main__":
    main()
