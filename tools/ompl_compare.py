#!/usr/bin/env python3
"""Solves rrt-planner problem files with OMPL + FCL, the way OMPL.app does,
and re-checks every OMPL path with `rrt-planner verify` (certified).

Written for this project (MIT OR Apache-2.0).

Usage
-----
    pip install ompl python-fcl trimesh pycollada      # ompl 2.0.1 (nanobind)
    cargo build --release                               # for verify (+ box check)
    nice -n 19 python3 tools/ompl_compare.py problems/sm465-pose.toml \
        [more.toml ...] [--planners RRTConnect,RRT,KPIECE1,BKPIECE1,LBKPIECE1 |
        --planner KPIECE1] [--runs 10] [--time-limit 10] [--resolution M]
        [--pivot centre|root] [--out /tmp/ompl_compare] [--csv FILE]
        [--no-verify] [--bin target/release/rrt-planner]

For each problem and planner: runs seeds 1..N (ompl.util.RNG.setSeed(seed)
before the space, the setup and the planner are created; every run builds
them afresh), prints one row per run and a table per problem: solved
(exact solutions only; approximate ones count as unsolved), median and
90th percentile (nearest rank) of OMPL's reported planning time
(SimpleSetup.getLastPlanComputationTime) and of the wall time of
solve() + simplifySolution(), the median simplification time, and how many
of the solved runs' paths `rrt-planner verify` accepts (exit 0: every edge
between consecutive rows certified collision-free) or rejects (exit 1).
Every solved run's simplified, interpolated path is written to
OUT/PROBLEM/PLANNER-seedN.csv in this project's path format (README "The
path file": header x,y,z,qx,qy,qz,qw, one root-link pose per row), and
`--csv FILE` appends the per-run rows as CSV.

What it does (as OMPL.app's SE3RigidBodyPlanning + FCL does)
--------------------------------------------------------------
- State space: ompl.base.SE3StateSpace (translation weight 1, SO(3)
  weight 1: OMPL's SE(3) distance = |dp| + acos|q1.q2|) with the bounds
  below; og.SimpleSetup; the planner with OMPL's default parameters
  (range, goal bias, KPIECE's default projection: all as OMPL sets them).
- Validity: inside the bounds (SpaceInformation.satisfiesBounds), and
  no robot collision shape touching any world collision shape, tested with
  FCL (python-fcl; fcl.collide per pair found by a DynamicAABBTree manager
  over the world's shapes). Primitives stay primitives (fcl.Box,
  fcl.Cylinder along local z, fcl.Sphere, fcl.Capsule); meshes are
  fcl.BVHModel (OBBRSS) of the file's triangles, scaled.
- Motions: OMPL's DiscreteMotionValidator at OMPL's default longest valid
  segment fraction, 0.01 of the space's maximum extent, unless
  `--resolution M` is given: then the fraction is M / maximum extent, i.e.
  M is in the state space's own distance (metres of translation plus
  acos|q1.q2| radians of rotation, which is half the turn angle: a turn
  moves a point at distance r from the pivot up to 2 r times that much).
- solve(time limit), then SimpleSetup.simplifySolution() (no time limit,
  OMPL's default simplifier), then PathGeometric.interpolate() (OMPL's
  default: each segment cut into validSegmentCount pieces, i.e. states one
  longest-valid-segment apart, the states the validator checked). That
  path, converted to root-link poses, is what is written and verified.

Geometry
--------
URDFs are parsed here with xml.etree: links joined by joints (fixed
joints; other joint types are taken at position 0, with a warning),
joint origins composed from the root link (the link that is no joint's
child) down; each <collision> with its <origin xyz rpy> (fixed-axis
roll-pitch-yaw, R = Rz(yaw) Ry(pitch) Rx(roll)) and a <box size>,
<cylinder radius length> (along local z), <sphere radius>, <capsule radius
length> (length between the cap centres, along z) or <mesh filename
scale> (STL/OBJ/DAE through trimesh.load(force="mesh"); relative to the
URDF, file://, or package:// looked up in the problem's package_paths).
The problem's `joints` must be empty (no joint values are applied).

Pivot (what the SE(3) state places and rotates about)
-----------------------------------------------------
`--pivot centre` (default): the centre of the robot's bounding box as
modelled (root-link frame), as rrt-planner's state does; OMPL.app's robot
frame is its vertex mean, which tools/omplapp_problems.py makes the root
link's origin, so for those problems use `--pivot root` (the state is the
root link's pose, as in OMPL.app). The path file is always root-link
poses.

Bounds
------
The problem file's `bounds` if it has them (OMPL's SE(3) bounds on the
pivot's position, as OMPL.app's `volume` bounds its robot frame). Else
the bounds rrt-planner uses by default: its `--json` report does not
print them, so they are computed here by its rule (src/problem.rs
Problem::new): the world's box (joined by the part's world boxes at the
start and a goal pose when the grown box would not hold their centres),
grown on every side by the part's largest box dimension; they bound the
part's centre, i.e. the pivot under `--pivot centre` (under `--pivot
root` they are shifted by the centre's offset at the start's rotation,
with a warning). The robot's and world's boxes this script computes are
compared with those rrt-planner's `--json` reports (robot at the start)
and printed as "agree" or "DIFFER", which checks the URDF/mesh parsing.
The bounds used are printed per problem.

Goals
-----
- a pose (`goal = [x, y, z, roll, pitch, yaw]`, root link): an exact
  GoalState (SimpleSetup.setStartAndGoalStates, OMPL's default threshold),
  as OMPL.app does; the project's position/angle tolerance is not used
  (OMPL paths end exactly at the pose).
- `extracted` (sm465.toml, blind-peg.toml): an ob.GoalSampleableRegion
  subclass with this project's predicate (src/goal.rs ExtractedGoal): the
  robot's world AABB (union of its shapes' tight boxes at the state)
  strictly clear, on some axis, of the world's AABB grown by the margin
  (the problem's goal_margin, else 0.026 r, r the part's radius about its
  box centre, as rrt-planner computes it). distanceGoal is 0 inside, else
  the smallest shift along one world axis that would clear it;
  sampleGoal draws uniform SE(3) states in the bounds (OMPL's sampler,
  seeded) until one satisfies the predicate (at most 10,000 tries;
  validity is the planner's business, as in OMPL). This project's extra
  goal-sampling heuristics (straight ways out, samples with a near state's
  orientation) are planner heuristics, not part of the region, and are
  not reproduced.

Verification
------------
Each written path is checked with `rrt-planner verify --robot R --world W
--path P --start S --goal G [--goal-margin M] --bounds B --json`, B the
pivot's bounds widened by the pivot's distance from the part's centre
(verify bounds the centre), so that only collisions, start and goal
decide. verify certifies every motion between consecutive rows (slerp
about the part's centre and a straight centre line: OMPL's own SE(3)
interpolation when the pivot is the centre) to keep its default floor of
clearance (0.00026 r); exit 0 = certified. When it fails on a motion that
does not collide (clearance below the floor only), the path is verified
again with `--floor 0` to tell "touches an obstacle" from "comes closer
than the floor". The table counts the paths not certified even at floor
0, and among them those where verify found a motion that collides (the
others graze an obstacle too closely to be proven apart).

Known differences from OMPL.app
-------------------------------
- OMPL 2.0.1 from PyPI (nanobind bindings), FCL 0.7.0 through python-fcl
  0.7.0.11, not OMPL.app's C++ build: the validity checker and the goal
  region are Python callbacks, so every state check pays Python overhead
  (some 15-90 us per check here; the script prints checks per second and
  per run, which do not depend on that overhead); OMPL.app's checker is
  C++, so its times per run are lower by about that factor.
- OMPL.app merges the environment into one BVH (and the robot into
  another); here each <collision> element is its own FCL object, world
  elements behind a DynamicAABBTree (same verdict, different cost); the
  converted OMPL.app problems are one mesh each, as in OMPL.app.
- OMPL.app reads COLLADA with assimp; here trimesh/pycollada (the boxes
  agree with rrt-planner's own loader to ~1e-6 relative).
- The pivot: OMPL.app's robot frame is the mean of its vertices; with
  `--pivot root` on tools/omplapp_problems.py's output that is the same
  frame; rrt-planner itself (and `--pivot centre`) rotates about the box
  centre. verify interpolates about the box centre, so under `--pivot
  root` the motions it certifies between rows differ slightly from OMPL's
  (by at most the pivot offset times the square of the small turn between
  rows).
- Pose goals are exact GoalStates in both; the `extracted` goal does not
  exist in OMPL.app (see Goals).
- The problem's `dof`, `joints`, `range`, `goal_tolerance` and the
  project's planner options are not used: OMPL plans in full SE(3) with its
  own defaults (OMPL.app's SE3RigidBodyPlanning demo sets the same 0.01
  resolution and calls solve, then simplifySolution()).
- One process runs every seed: OMPL logs "Random number generation already
  started" when setSeed is called again, but reseeds all the same (the
  same seed gives the same checks and path whether run first or later in
  a process: checked on blind-peg KPIECE1); that message is silenced.
"""

import argparse
import csv
import json
import math
import os
import subprocess
import sys
import time
import tomllib
import xml.etree.ElementTree as ET

import numpy as np

PLANNERS = ["RRTConnect", "RRT", "KPIECE1", "BKPIECE1", "LBKPIECE1"]
GOAL_MARGIN_PER_RADIUS = 0.026  # src/problem.rs
HERE = os.path.dirname(os.path.abspath(__file__))
DEFAULT_BIN = os.path.join(HERE, "..", "target", "release", "rrt-planner")


# ---------------------------------------------------------------- geometry


def rpy_matrix(r, p, y):
    """URDF fixed-axis roll, pitch, yaw: Rz(yaw) Ry(pitch) Rx(roll)."""
    cr, sr, cp, sp, cy, sy = math.cos(r), math.sin(r), math.cos(p), math.sin(p), math.cos(y), math.sin(y)
    return np.array([
        [cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr],
        [sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr],
        [-sp, cp * sr, cp * cr],
    ])


def tf(xyz=(0, 0, 0), rpy=(0, 0, 0)):
    T = np.eye(4)
    T[:3, :3] = rpy_matrix(*rpy)
    T[:3, 3] = xyz
    return T


def quat_to_matrix(x, y, z, w):
    n = math.sqrt(x * x + y * y + z * z + w * w)
    x, y, z, w = x / n, y / n, z / n, w / n
    return np.array([
        [1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
        [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
        [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)],
    ])


def matrix_to_quat(m):
    """(x, y, z, w), w >= 0."""
    t = m[0, 0] + m[1, 1] + m[2, 2]
    if t > 0:
        s = math.sqrt(t + 1.0) * 2
        w, x, y, z = 0.25 * s, (m[2, 1] - m[1, 2]) / s, (m[0, 2] - m[2, 0]) / s, (m[1, 0] - m[0, 1]) / s
    elif m[0, 0] > m[1, 1] and m[0, 0] > m[2, 2]:
        s = math.sqrt(1.0 + m[0, 0] - m[1, 1] - m[2, 2]) * 2
        w, x, y, z = (m[2, 1] - m[1, 2]) / s, 0.25 * s, (m[0, 1] + m[1, 0]) / s, (m[0, 2] + m[2, 0]) / s
    elif m[1, 1] > m[2, 2]:
        s = math.sqrt(1.0 + m[1, 1] - m[0, 0] - m[2, 2]) * 2
        w, x, y, z = (m[0, 2] - m[2, 0]) / s, (m[0, 1] + m[1, 0]) / s, 0.25 * s, (m[1, 2] + m[2, 1]) / s
    else:
        s = math.sqrt(1.0 + m[2, 2] - m[0, 0] - m[1, 1]) * 2
        w, x, y, z = (m[1, 0] - m[0, 1]) / s, (m[0, 2] + m[2, 0]) / s, (m[1, 2] + m[2, 1]) / s, 0.25 * s
    q = np.array([x, y, z, w])
    q /= np.linalg.norm(q)
    return q if q[3] >= 0 else -q


def floats(text, n, default):
    if text is None:
        return list(default)
    v = [float(t) for t in text.split()]
    if len(v) != n:
        raise ValueError(f"expected {n} numbers, got {text!r}")
    return v


class Shape:
    """One collision element: kind, parameters, pose in the root-link frame."""

    def __init__(self, kind, params, T, link):
        self.kind, self.params, self.T, self.link = kind, params, T, link

    def support_sets(self):
        """(points, spheres, cylinders) in the root frame, for tight AABBs
        and the radius: points (N,3); spheres [(c, r)]; cylinders
        [(c, axis, half_height, radius)]."""
        R, t = self.T[:3, :3], self.T[:3, 3]
        if self.kind == "box":
            h = np.array(self.params["size"]) / 2
            corners = np.array([[sx * h[0], sy * h[1], sz * h[2]] for sx in (-1, 1) for sy in (-1, 1) for sz in (-1, 1)])
            return corners @ R.T + t, [], []
        if self.kind == "sphere":
            return np.zeros((0, 3)), [(t.copy(), self.params["radius"])], []
        if self.kind == "cylinder":
            return np.zeros((0, 3)), [], [(t.copy(), R[:, 2].copy(), self.params["length"] / 2, self.params["radius"])]
        if self.kind == "capsule":
            a = R[:, 2] * self.params["length"] / 2
            r = self.params["radius"]
            return np.zeros((0, 3)), [(t + a, r), (t - a, r)], []
        if self.kind == "mesh":
            v = self.params["vertices"]
            try:
                import trimesh

                hull = trimesh.Trimesh(v, self.params["faces"]).convex_hull.vertices
                v = np.asarray(hull)
            except Exception:
                pass
            return v @ R.T + t, [], []
        raise ValueError(self.kind)


def resolve_mesh(filename, urdf_dir, package_paths):
    if filename.startswith("file://"):
        return filename[len("file://"):]
    if filename.startswith("package://"):
        rest = filename[len("package://"):]
        for base in package_paths:
            for cand in (os.path.join(base, rest), os.path.join(base, rest.split("/", 1)[1] if "/" in rest else rest)):
                if os.path.exists(cand):
                    return cand
        raise FileNotFoundError(f"{filename}: not found under package paths {package_paths}")
    return filename if os.path.isabs(filename) else os.path.join(urdf_dir, filename)


def load_urdf(path, package_paths=()):
    """Collision shapes of a URDF in its root link's frame."""
    import trimesh

    root_el = ET.parse(path).getroot()
    urdf_dir = os.path.dirname(os.path.abspath(path))
    links = {l.get("name"): l for l in root_el.findall("link")}
    children = {}
    child_names = set()
    for j in root_el.findall("joint"):
        parent = j.find("parent").get("link")
        child = j.find("child").get("link")
        if j.get("type") != "fixed":
            print(f"warning: {path}: joint {j.get('name')} is {j.get('type')}, taken at 0", file=sys.stderr)
        o = j.find("origin")
        T = tf(floats(o.get("xyz") if o is not None else None, 3, (0, 0, 0)),
               floats(o.get("rpy") if o is not None else None, 3, (0, 0, 0)))
        children.setdefault(parent, []).append((child, T))
        child_names.add(child)
    roots = [n for n in links if n not in child_names]
    if len(roots) != 1:
        raise ValueError(f"{path}: {len(roots)} root links")
    shapes = []
    stack = [(roots[0], np.eye(4))]
    mesh_cache = {}
    while stack:
        name, T_link = stack.pop()
        for c in links[name].findall("collision"):
            o = c.find("origin")
            T = T_link @ tf(floats(o.get("xyz") if o is not None else None, 3, (0, 0, 0)),
                            floats(o.get("rpy") if o is not None else None, 3, (0, 0, 0)))
            g = c.find("geometry")
            el = list(g)[0]
            if el.tag == "box":
                shapes.append(Shape("box", {"size": floats(el.get("size"), 3, None)}, T, name))
            elif el.tag == "cylinder":
                shapes.append(Shape("cylinder", {"radius": float(el.get("radius")), "length": float(el.get("length"))}, T, name))
            elif el.tag == "sphere":
                shapes.append(Shape("sphere", {"radius": float(el.get("radius"))}, T, name))
            elif el.tag == "capsule":
                shapes.append(Shape("capsule", {"radius": float(el.get("radius")), "length": float(el.get("length"))}, T, name))
            elif el.tag == "mesh":
                f = resolve_mesh(el.get("filename"), urdf_dir, package_paths)
                scale = floats(el.get("scale"), 3, (1, 1, 1))
                if f not in mesh_cache:
                    m = trimesh.load(f, force="mesh", process=False)
                    mesh_cache[f] = (np.asarray(m.vertices, float), np.asarray(m.faces, np.int64))
                v, faces = mesh_cache[f]
                shapes.append(Shape("mesh", {"vertices": v * np.array(scale), "faces": faces, "file": f}, T, name))
            else:
                raise ValueError(f"{path}: link {name}: unsupported geometry <{el.tag}>")
        for child, T in children.get(name, []):
            stack.append((child, T_link @ T))
    if not shapes:
        raise ValueError(f"{path}: no collision geometry")
    return shapes


class BoxModel:
    """Tight world AABB of a set of shapes at a rigid transform (R, t)."""

    def __init__(self, shapes):
        pts, sph, cyl = [np.zeros((0, 3))], [], []
        for s in shapes:
            p, sp, cy = s.support_sets()
            pts.append(p)
            sph += sp
            cyl += cy
        self.pts = np.vstack(pts)
        self.sph = sph
        self.cyl = cyl

    def aabb(self, R=np.eye(3), t=np.zeros(3)):
        lo, hi = np.full(3, np.inf), np.full(3, -np.inf)
        if len(self.pts):
            w = self.pts @ R.T + t
            lo, hi = np.minimum(lo, w.min(0)), np.maximum(hi, w.max(0))
        for c, r in self.sph:
            cw = R @ c + t
            lo, hi = np.minimum(lo, cw - r), np.maximum(hi, cw + r)
        for c, a, hh, r in self.cyl:
            cw, aw = R @ c + t, R @ a
            ext = hh * np.abs(aw) + r * np.sqrt(np.maximum(0.0, 1.0 - aw * aw))
            lo, hi = np.minimum(lo, cw - ext), np.maximum(hi, cw + ext)
        return lo, hi

    def radius_about(self, c):
        """Largest |x - c| over the shapes' points (rrt-planner's reach:
        primitives by their bounding sphere, meshes by their vertices)."""
        r = 0.0
        if len(self.pts):
            r = max(r, float(np.linalg.norm(self.pts - c, axis=1).max()))
        for cc, rr in self.sph:
            r = max(r, float(np.linalg.norm(cc - c)) + rr)
        for cc, a, hh, rr in self.cyl:
            r = max(r, float(np.linalg.norm(cc - c)) + math.hypot(rr, hh))
        return r


def part_radius(shapes, centre):
    """rrt-planner's r (src/collision/part.rs): max over shapes of
    |shape origin - centre| + own bounding radius (boxes: half diagonal;
    cylinders: hypot(r, h/2); spheres: r; capsules: h/2 + r), meshes:
    farthest vertex."""
    r = 0.0
    for s in shapes:
        t = s.T[:3, 3]
        if s.kind == "box":
            own = float(np.linalg.norm(np.array(s.params["size"]) / 2))
        elif s.kind == "cylinder":
            own = math.hypot(s.params["radius"], s.params["length"] / 2)
        elif s.kind == "sphere":
            own = s.params["radius"]
        elif s.kind == "capsule":
            own = s.params["length"] / 2 + s.params["radius"]
        else:
            v = s.params["vertices"] @ s.T[:3, :3].T + t
            r = max(r, float(np.linalg.norm(v - centre, axis=1).max()))
            continue
        r = max(r, float(np.linalg.norm(t - centre)) + own)
    return r


def fcl_geometry(s):
    import fcl

    if s.kind == "box":
        return fcl.Box(*s.params["size"])
    if s.kind == "cylinder":
        return fcl.Cylinder(s.params["radius"], s.params["length"])
    if s.kind == "sphere":
        return fcl.Sphere(s.params["radius"])
    if s.kind == "capsule":
        return fcl.Capsule(s.params["radius"], s.params["length"])
    m = fcl.BVHModel()
    v, f = s.params["vertices"], s.params["faces"]
    m.beginModel(len(v), len(f))
    m.addSubModel(np.ascontiguousarray(v, float), np.ascontiguousarray(f, int))
    m.endModel()
    return m


def fcl_transform(T):
    import fcl

    return fcl.Transform(np.ascontiguousarray(T[:3, :3]), np.ascontiguousarray(T[:3, 3]))


class Collision:
    """Robot shapes against world shapes with FCL."""

    def __init__(self, robot, world):
        import fcl

        self.fcl = fcl
        self.world_objs = [fcl.CollisionObject(fcl_geometry(s), fcl_transform(s.T)) for s in world]
        self.manager = fcl.DynamicAABBTreeCollisionManager()
        self.manager.registerObjects(self.world_objs)
        self.manager.setup()
        self.robot = [(s.T, fcl.CollisionObject(fcl_geometry(s), fcl.Transform())) for s in robot]
        self.robot_rt = [(np.ascontiguousarray(T[:3, :3]), np.ascontiguousarray(T[:3, 3]), o) for T, o in self.robot]
        self.checks = 0
        self.request = fcl.CollisionRequest()
        self.single = self.world_objs[0] if len(self.world_objs) == 1 else None

    def in_collision_pq(self, p, q, pivot):
        """in_collision for the state (pivot position p, quaternion q
        x, y, z, w), without the 4x4 products (the checker's hot path)."""
        fcl = self.fcl
        self.checks += 1
        x, y, z, w = q
        n = 1.0 / math.sqrt(x * x + y * y + z * z + w * w)
        x, y, z, w = x * n, y * n, z * n, w * n
        R = np.array([
            [1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
            [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
            [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)],
        ])
        t = np.array(p) - R @ pivot
        for Rl, tl, obj in self.robot_rt:
            obj.setTransform(fcl.Transform(R @ Rl, R @ tl + t))
            if self._touches(obj):
                return True
        return False

    def _touches(self, obj):
        """Does the placed robot shape `obj` touch any world shape?"""
        fcl = self.fcl
        if self.single is not None:
            return fcl.collide(obj, self.single, self.request, fcl.CollisionResult()) > 0
        data = fcl.CollisionData(request=self.request)
        self.manager.collide(obj, data, fcl.defaultCollisionCallback)
        return data.result.is_collision

    def in_collision(self, T_root):
        """Does any robot shape touch any world shape at root pose T_root?"""
        fcl = self.fcl
        self.checks += 1
        for T_local, obj in self.robot:
            T = T_root @ T_local
            obj.setTransform(fcl.Transform(T[:3, :3], T[:3, 3]))
            if self._touches(obj):
                return True
        return False


# ---------------------------------------------------------------- problem


def parse_pose(v, what):
    if not (isinstance(v, list) and len(v) == 6):
        raise ValueError(f"{what}: expected [x, y, z, roll, pitch, yaw], got {v!r}")
    return [float(x) for x in v]


class Problem:
    def __init__(self, path, args):
        with open(path, "rb") as f:
            raw = tomllib.load(f)
        base = os.path.dirname(os.path.abspath(path))
        rel = lambda p: os.path.expandvars(p) if os.path.isabs(os.path.expandvars(p)) else os.path.join(base, os.path.expandvars(p))
        self.path = path
        self.name = raw.get("name", os.path.splitext(os.path.basename(path))[0])
        self.robot_path, self.world_path = rel(raw["robot"]), rel(raw["world"])
        self.package_paths = [rel(p) for p in raw.get("package_paths", [])]
        if raw.get("joints"):
            raise ValueError(f"{path}: joint values are not supported by this script")
        if raw.get("dof", "x,y,z,roll,pitch,yaw").replace(" ", "") != "x,y,z,roll,pitch,yaw":
            print(f"warning: {path}: dof {raw['dof']!r} ignored: OMPL plans in full SE(3)", file=sys.stderr)
        self.start = parse_pose(raw.get("start", [0, 0, 0, 0, 0, 0]), "start")
        goal = raw.get("goal", "extracted")
        self.goal_pose = None if goal == "extracted" else parse_pose(goal, "goal")
        self.robot = load_urdf(self.robot_path, self.package_paths)
        self.world = load_urdf(self.world_path, self.package_paths)
        self.robot_box = BoxModel(self.robot)
        self.world_box = BoxModel(self.world)
        lo, hi = self.robot_box.aabb()
        self.centre = (lo + hi) / 2
        self.radius = part_radius(self.robot, self.centre)
        self.pivot = self.centre if args.pivot == "centre" else np.zeros(3)
        self.goal_margin = raw.get("goal_margin", GOAL_MARGIN_PER_RADIUS * self.radius)
        self.world_lo, self.world_hi = self.world_box.aabb()
        if "bounds" in raw:
            b = [float(x) for x in raw["bounds"]]
            self.bounds, self.bounds_from = (np.array(b[:3]), np.array(b[3:])), "problem file"
        else:
            self.bounds, self.bounds_from = self.planner_bounds(), "rrt-planner's rule (src/problem.rs)"
        if args.bin and os.path.exists(args.bin):
            self.cross_check(args.bin)
        self.extent_note = None

    def planner_bounds(self):
        """rrt-planner's default centre bounds (src/problem.rs Problem::new;
        its --json does not print them): the world's box, joined by the
        part's world boxes at the start and a goal pose when the grown box
        would not hold their centres, grown on every side by the part's
        largest dimension. Shifted to bound the pivot."""
        plo, phi = self.robot_box.aabb()
        grow = float(np.max(phi - plo))
        lo, hi = self.world_lo.copy(), self.world_hi.copy()
        poses = [self.start] + ([self.goal_pose] if self.goal_pose is not None else [])
        Ts = [tf(p[:3], p[3:]) for p in poses]
        centres = [T[:3, :3] @ self.centre + T[:3, 3] for T in Ts]
        if not all(np.all(c >= lo - grow) and np.all(c <= hi + grow) for c in centres):
            for T in Ts:
                a, b = self.robot_box.aabb(T[:3, :3], T[:3, 3])
                lo, hi = np.minimum(lo, a), np.maximum(hi, b)
        lo, hi = lo - grow, hi + grow
        if np.any(self.pivot != self.centre):
            off = rpy_matrix(*self.start[3:]) @ (self.centre - self.pivot)
            lo, hi = lo - off, hi - off
            print("warning: rrt-planner's bounds bound the part's centre; shifted by the start's centre offset for --pivot root", file=sys.stderr)
        return lo, hi

    def cross_check(self, binary):
        """Compares this script's robot and world boxes with rrt-planner's
        (its --json report), to catch geometry parsed differently."""
        cmd = ["nice", "-n", "19", binary, "--problem", self.path, "--json", "--quiet", "--max-iterations", "1",
               "--searches", "1", "--no-simplify", "--time-limit", "60"]
        out = subprocess.run(cmd, capture_output=True, text=True)
        try:
            info = json.loads(out.stdout)
        except json.JSONDecodeError:
            print(f"warning: could not read rrt-planner's JSON ({' '.join(cmd)}): {out.stderr.strip()}", file=sys.stderr)
            return
        T = tf(self.start[:3], self.start[3:])  # its robot box is at the start
        rlo, rhi = self.robot_box.aabb(T[:3, :3], T[:3, 3])
        for what, (lo, hi) in (("robot", (rlo, rhi)), ("world", (self.world_lo, self.world_hi))):
            theirs = np.array(info[what]["bounds_min"] + info[what]["bounds_max"], float)
            ours = np.concatenate([lo, hi])
            d = float(np.max(np.abs(theirs - ours)))
            scale = float(np.max(np.abs(theirs))) or 1.0
            flag = "agree" if d <= 1e-6 * scale else "DIFFER"
            print(f"#   {what} box vs rrt-planner's: {flag} (largest difference {d:.3g})")

    # State <-> root pose. The state is the pose of the pivot frame: the
    # root link's frame moved to `pivot` (root-link coordinates).
    def state_of_root(self, pose6):
        R = rpy_matrix(*pose6[3:])
        p = np.array(pose6[:3]) + R @ self.pivot
        return p, matrix_to_quat(R)

    def root_of_state(self, p, q):
        R = quat_to_matrix(*q)
        T = np.eye(4)
        T[:3, :3] = R
        T[:3, 3] = np.asarray(p) - R @ self.pivot
        return T

    def outside_world(self, T_root):
        lo, hi = self.robot_box.aabb(T_root[:3, :3], T_root[:3, 3])
        m = self.goal_margin
        wlo, whi = self.world_lo - m, self.world_hi + m
        return bool(np.any(lo > whi) or np.any(hi < wlo)), lo, hi, wlo, whi

    def extraction_shift(self, T_root):
        """0 when the extracted goal holds, else the least one-axis shift
        that would make it hold."""
        ok, lo, hi, wlo, whi = self.outside_world(T_root)
        if ok:
            return 0.0
        return float(min(np.min(whi - lo), np.min(hi - wlo)))


# ---------------------------------------------------------------- OMPL


def state_pq(s):
    r = s.rotation()
    return (s.getX(), s.getY(), s.getZ()), (r.x, r.y, r.z, r.w)


def set_state(s, p, q):
    s.setXYZ(float(p[0]), float(p[1]), float(p[2]))
    r = s.rotation()
    r.x, r.y, r.z, r.w = (float(c) for c in q)


def plan_once(prob, coll, planner_name, seed, args):
    import ompl.base as ob
    import ompl.geometric as og
    import ompl.util as ou

    # Before anything that owns an RNG is made. After the first run OMPL
    # logs "Random number generation already started" but reseeds its seed
    # generator all the same: a seed gives the same run in one process or
    # many (checked), so that error message is silenced here.
    level = ou.getLogLevel()
    ou.setLogLevel(ou.LOG_NONE)
    ou.RNG.setSeed(seed)
    ou.setLogLevel(level)
    space = ob.SE3StateSpace()
    b = ob.RealVectorBounds(3)
    for i in range(3):
        b.setLow(i, float(prob.bounds[0][i]))
        b.setHigh(i, float(prob.bounds[1][i]))
    space.setBounds(b)
    ss = og.SimpleSetup(space)
    si = ss.getSpaceInformation()

    def valid(s):
        if not si.satisfiesBounds(s):
            return False
        r = s.rotation()
        return not coll.in_collision_pq((s.getX(), s.getY(), s.getZ()), (r.x, r.y, r.z, r.w), prob.pivot)

    ss.setStateValidityChecker(valid)
    if args.resolution is not None:
        si.setStateValidityCheckingResolution(args.resolution / space.getMaximumExtent())
    start = space.allocState()
    set_state(start, *prob.state_of_root(prob.start))
    goal_obj = None
    if prob.goal_pose is not None:
        goal = space.allocState()
        set_state(goal, *prob.state_of_root(prob.goal_pose))
        ss.setStartAndGoalStates(start, goal)
    else:
        ss.setStartState(start)
        sampler = si.allocStateSampler()

        class Extracted(ob.GoalSampleableRegion):
            def distanceGoal(self, s):
                p, q = state_pq(s)
                return prob.extraction_shift(prob.root_of_state(p, q))

            def sampleGoal(self, s):
                for _ in range(10000):
                    sampler.sampleUniform(s)
                    if self.distanceGoal(s) == 0.0:
                        return
                # leave the last sample: the planner rejects it

            def maxSampleCount(self):
                return 1 << 30

        goal_obj = Extracted(si)
        ss.setGoal(goal_obj)
    planner = getattr(og, planner_name)(si)
    ss.setPlanner(planner)
    ss.setup()
    checks0 = coll.checks
    t0 = time.perf_counter()
    status = ss.solve(float(args.time_limit))
    t1 = time.perf_counter()
    exact = bool(ss.haveExactSolutionPath())
    plan_time = ss.getLastPlanComputationTime()
    row = {"problem": prob.name, "planner": planner_name, "seed": seed, "status": str(status), "solved": exact,
           "plan_s": plan_time, "solve_wall_s": t1 - t0, "checks_solve": coll.checks - checks0,
           "resolution_fraction": si.getStateValidityCheckingResolution(),
           "max_extent": space.getMaximumExtent()}
    if not exact:
        row.update(wall_s=t1 - t0, simplify_s=None, states=None, path=None)
        return row
    ss.simplifySolution()
    t2 = time.perf_counter()
    path = ss.getSolutionPath()
    simplified_states = path.getStateCount()
    path.interpolate()
    row.update(simplify_s=ss.getLastSimplificationTime(), wall_s=t2 - t0, simplified_states=simplified_states,
               states=path.getStateCount(), checks_all=coll.checks - checks0)
    rows = []
    for i in range(path.getStateCount()):
        p, q = state_pq(path.getState(i))
        T = prob.root_of_state(p, q)
        rows.append(list(T[:3, 3]) + list(matrix_to_quat(T[:3, :3])))
    if prob.goal_pose is None:
        row["end_in_goal"] = prob.outside_world(prob.root_of_state(*state_pq(path.getState(path.getStateCount() - 1))))[0]
    row["rows"] = rows
    return row


def write_path(rows, file):
    os.makedirs(os.path.dirname(file), exist_ok=True)
    with open(file, "w") as f:
        f.write("x,y,z,qx,qy,qz,qw\n")
        for r in rows:
            f.write(",".join(repr(float(v)) for v in r) + "\n")


def verify(prob, file, args, floor=None):
    """`rrt-planner verify` on a written path: exit 0 when every motion
    between consecutive rows is certified to keep `floor` (default: the
    planner's 0.00026 r) of clearance, the first row is the start and the
    last is in the goal; exit 1 otherwise. The bounds passed are the
    centre's box the OMPL states stay in (the planning bounds, widened by
    the pivot's distance from the centre when they bound another point),
    so only collisions, start and goal decide."""
    pose = lambda v: ",".join(repr(float(x)) for x in v)
    off = float(np.linalg.norm(prob.centre - prob.pivot))
    lo, hi = prob.bounds[0] - off, prob.bounds[1] + off
    cmd = ["nice", "-n", "19", args.bin, "verify", "--robot", prob.robot_path, "--world", prob.world_path,
           "--path", file, "--start", pose(prob.start),
           "--goal", "extracted" if prob.goal_pose is None else pose(prob.goal_pose),
           "--bounds", pose(list(lo) + list(hi))]
    if prob.goal_pose is None:
        cmd += ["--goal-margin", repr(float(prob.goal_margin))]
    if floor is not None:
        cmd += ["--floor", repr(float(floor))]
    for p in prob.package_paths:
        cmd += ["--package-path", p]
    out = subprocess.run(cmd + ["--json"], capture_output=True, text=True)
    kind = ""
    try:
        rep = json.loads(out.stdout)
        if rep.get("valid"):
            kind = "certified"
        elif rep.get("collision") and rep["collision"].get("in_collision"):
            c = rep["collision"]
            kind = (f"collides: rows {c['from_row']}-{c['to_row']} at {100 * c['fraction']:.1f}%: "
                    + ", ".join(f"{a} touches {b}" for a, b in c.get("contacts", [])))
        elif rep.get("collision"):
            kind = "below the floor (motion rows %d-%d)" % (rep["collision"]["from_row"], rep["collision"]["to_row"])
        else:
            kind = "other: " + (out.stderr.strip().splitlines() or [""])[-1]
    except json.JSONDecodeError:
        kind = "no report: " + (out.stdout + out.stderr).strip()[-200:]
    return out.returncode, kind, cmd


def pct(values, q):
    """Nearest-rank percentile (q in 0..100)."""
    v = sorted(values)
    if not v:
        return None
    k = max(1, math.ceil(q / 100 * len(v)))
    return v[k - 1]


def median(values):
    v = sorted(values)
    if not v:
        return None
    n = len(v)
    return v[n // 2] if n % 2 else 0.5 * (v[n // 2 - 1] + v[n // 2])


def fmt_t(s):
    if s is None:
        return "-"
    return f"{s * 1000:.1f} ms" if s < 1 else f"{s:.2f} s"


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0], formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("problems", nargs="+", help="problem TOML files")
    ap.add_argument("--planner", help="one planner")
    ap.add_argument("--planners", default=",".join(PLANNERS), help="comma-separated planners (default: all)")
    ap.add_argument("--runs", type=int, default=10, help="seeds 1..N")
    ap.add_argument("--first-seed", type=int, default=1)
    ap.add_argument("--time-limit", type=float, default=10.0)
    ap.add_argument("--resolution", type=float, default=None,
                    help="longest valid segment in state-space distance (metres); default OMPL's 0.01 x max extent")
    ap.add_argument("--pivot", choices=["centre", "root"], default="centre")
    ap.add_argument("--out", default="/tmp/ompl_compare", help="directory for path CSVs")
    ap.add_argument("--csv", help="append per-run rows to this CSV")
    ap.add_argument("--no-verify", action="store_true")
    ap.add_argument("--bin", default=os.path.normpath(DEFAULT_BIN))
    args = ap.parse_args()
    planners = [args.planner] if args.planner else [p for p in args.planners.split(",") if p]
    for p in planners:
        if p not in PLANNERS:
            ap.error(f"unknown planner {p}; one of {', '.join(PLANNERS)}")

    import fcl
    import ompl
    import ompl.util as ou

    ou.setLogLevel(ou.LOG_WARN)
    try:
        from importlib.metadata import version
        vers = f"ompl {version('ompl')}, python-fcl {version('python-fcl')}"
    except Exception:
        vers = "?"
    print(f"# {vers}; time limit {args.time_limit} s; seeds {args.first_seed}..{args.first_seed + args.runs - 1}; pivot {args.pivot}")
    summary = []
    for pf in args.problems:
        prob = Problem(pf, args)
        coll = Collision(prob.robot, prob.world)
        rlo, rhi = prob.robot_box.aabb()
        print(f"# problem {prob.name} ({pf}): robot {len(prob.robot)} shapes, box {np.round(rlo, 4).tolist()} to {np.round(rhi, 4).tolist()}; "
              f"world {len(prob.world)} shapes, box {np.round(prob.world_lo, 4).tolist()} to {np.round(prob.world_hi, 4).tolist()}")
        print(f"#   r {prob.radius:.6g}, pivot {np.round(prob.pivot, 6).tolist()} (root frame), bounds {prob.bounds[0].tolist()} "
              f"to {prob.bounds[1].tolist()} (from {prob.bounds_from}); goal "
              + ("extracted, margin %.6g" % prob.goal_margin if prob.goal_pose is None else f"pose {prob.goal_pose} (exact)"))
        T0 = prob.root_of_state(*prob.state_of_root(prob.start))
        if coll.in_collision(T0):
            print("#   start in collision (FCL): skipped")
            continue
        for planner in planners:
            runs = []
            for seed in range(args.first_seed, args.first_seed + args.runs):
                row = plan_once(prob, coll, planner, seed, args)
                if row["solved"]:
                    f = os.path.join(args.out, prob.name, f"{planner}-seed{seed}.csv")
                    write_path(row.pop("rows"), f)
                    row["path"] = f
                    if not args.no_verify:
                        rc, msg, cmd = verify(prob, f, args)
                        row["verify_rc"] = rc
                        row["verify_msg"] = msg
                        if rc == 1 and not msg.startswith("collides"):
                            # Not a collision at the first failing motion: does the path touch anywhere?
                            rc0, msg0, _ = verify(prob, f, args, floor=0.0)
                            row["verify_floor0_rc"] = rc0
                            row["verify_msg"] += f"; with --floor 0: exit {rc0} ({msg0})"
                            row["collides"] = msg0.startswith("collides")
                        else:
                            row["verify_floor0_rc"] = rc if rc == 1 else 0
                            row["collides"] = msg.startswith("collides")
                        if seed == args.first_seed:
                            print("#   verify: " + " ".join(cmd))
                rps = row["checks_solve"] / row["solve_wall_s"] if row["solve_wall_s"] > 0 else 0
                print(f"{prob.name},{planner},seed {seed}: {'solved' if row['solved'] else row['status']}, plan {fmt_t(row['plan_s'])}, "
                      f"solve+simplify {fmt_t(row['wall_s'])}, {row['checks_solve']} checks ({rps:.0f}/s)"
                      + (f", {row['states']} path states, verify exit {row.get('verify_rc')}: {row.get('verify_msg', '')}" if row["solved"] else ""),
                      flush=True)
                runs.append(row)
                if args.csv:
                    new = not os.path.exists(args.csv)
                    with open(args.csv, "a", newline="") as fh:
                        keys = ["problem", "planner", "seed", "solved", "plan_s", "solve_wall_s", "simplify_s", "wall_s",
                                "checks_solve", "states", "verify_rc", "verify_floor0_rc", "collides", "resolution_fraction",
                                "max_extent", "path", "verify_msg"]
                        w = csv.DictWriter(fh, keys, extrasaction="ignore")
                        if new:
                            w.writeheader()
                        w.writerow(row)
            solved = [r for r in runs if r["solved"]]
            ok = sum(1 for r in solved if r.get("verify_rc") == 0)
            bad = sum(1 for r in solved if r.get("verify_rc") == 1)
            other = len(solved) - ok - bad
            summary.append({
                "problem": prob.name, "planner": planner, "solved": f"{len(solved)}/{len(runs)}",
                "plan_med": median([r["plan_s"] for r in solved]), "plan_p90": pct([r["plan_s"] for r in solved], 90),
                "wall_med": median([r["wall_s"] for r in solved]), "wall_p90": pct([r["wall_s"] for r in solved], 90),
                "simp_med": median([r["simplify_s"] for r in solved]),
                "checks_med": median([r["checks_solve"] for r in runs]),
                "floor0": sum(1 for r in solved if r.get("verify_floor0_rc") == 1),
                "collide": sum(1 for r in solved if r.get("collides")),
                "verified": "-" if args.no_verify else f"{ok}/{len(solved)}" + (f" ({other} other exit)" if other else ""),
                "res": runs[0]["resolution_fraction"] * runs[0]["max_extent"] if runs else None,
            })
            s = summary[-1]
            print(f"# {s['problem']} {s['planner']}: solved {s['solved']}, plan median {fmt_t(s['plan_med'])} p90 {fmt_t(s['plan_p90'])}, "
                  f"solve+simplify median {fmt_t(s['wall_med'])} p90 {fmt_t(s['wall_p90'])}, verified {s['verified']}", flush=True)
    print()
    print("| problem | planner | solved | plan median | plan p90 | solve+simplify median | p90 | simplify median | verify exit 0 / solved | not certified at floor 0 | of which a motion collides | checks/run (median, all runs) | segment (state-space m) |")
    print("|---|---|---|---|---|---|---|---|---|---|---|---|---|")
    for s in summary:
        print(f"| {s['problem']} | {s['planner']} | {s['solved']} | {fmt_t(s['plan_med'])} | {fmt_t(s['plan_p90'])} | "
              f"{fmt_t(s['wall_med'])} | {fmt_t(s['wall_p90'])} | {fmt_t(s['simp_med'])} | {s['verified']} | {s['floor0']} | {s['collide']} | {s['checks_med']:.0f} | {s['res']:.4g} |")


if __name__ == "__main__":
    main()
