#!/usr/bin/env python3
"""Checks the planner's mesh queries against FCL (python-fcl), an
independent collision library: reads the JSON that
`cargo run --release --example mesh_queries_json` prints and, for every
case, compares the intersection verdict and the distance.

Ours must be a lower bound on the distance (never above FCL's beyond
rounding) and close to it: within the mesh pruning slack the JSON states
plus GJK's tolerance on round primitives. Verdicts must agree except when
FCL's distance is within rounding of contact. Exit 1 on any disagreement.

usage: fcl_compare.py CASES.json
"""

import json
import sys

import fcl
import numpy as np

ROUND_REL = 0.015  # parry's GJK on round shapes (see tests/mesh_collision.rs)
ABS = 1e-6
TIE = 1e-6


def transform(pose):
    x, y, z, w = pose["q_xyzw"]
    return fcl.Transform(np.array([w, x, y, z]), np.array(pose["t"]))


def geometry(spec, meshes):
    if "mesh" in spec:
        m = meshes[spec["mesh"]]
        model = fcl.BVHModel()
        model.beginModel(len(m["vertices"]), len(m["triangles"]))
        model.addSubModel(np.array(m["vertices"], dtype=float), np.array(m["triangles"], dtype=int))
        model.endModel()
        return model
    if "box" in spec:
        return fcl.Box(*spec["box"])
    if "cylinder" in spec:
        return fcl.Cylinder(*spec["cylinder"])  # radius, length; along z
    if "sphere" in spec:
        return fcl.Sphere(spec["sphere"])
    if "capsule" in spec:
        return fcl.Capsule(*spec["capsule"])  # radius, length between centres
    raise ValueError(f"unknown geometry {spec}")


def main(path):
    with open(path) as f:
        data = json.load(f)
    meshes, slack = data["meshes"], data["mesh_prune_slack"]
    failures, checked, hits, worst = [], 0, 0, 0.0
    for k, case in enumerate(data["cases"]):
        a = fcl.CollisionObject(geometry(case["a"], meshes), transform(case["pose_a"]))
        b = fcl.CollisionObject(geometry(case["b"], meshes), transform(case["pose_b"]))
        creq, cres = fcl.CollisionRequest(), fcl.CollisionResult()
        hit = fcl.collide(a, b, creq, cres) > 0
        dreq = fcl.DistanceRequest(enable_nearest_points=True, enable_signed_distance=False)
        dres = fcl.DistanceResult()
        d = max(fcl.distance(a, b, dreq, dres), 0.0)
        ours_hit, ours = case["intersects"], case["distance"]
        round_b = "mesh" not in case["b"]
        rel = slack + (ROUND_REL if round_b else 0.0)
        what = f"case {k} ({case['a']} vs {list(case['b'])[0]})"
        if (hit != ours_hit) and d > TIE:
            failures.append(f"{what}: FCL says {'touching' if hit else 'free'} at distance {d}, ours {ours_hit}")
        if ours > d + ABS:
            failures.append(f"{what}: our distance {ours} is above FCL's {d}: not a lower bound")
        if ours < d * (1.0 - rel) - ABS:
            failures.append(f"{what}: our distance {ours} is more than {rel:.3f} below FCL's {d}")
        checked += 1
        hits += hit
        if d > TIE:
            worst = max(worst, abs(ours - d))
    print(
        f"fcl_compare: {checked} cases ({hits} touching), largest distance difference "
        f"{worst:.3g} m, {len(failures)} disagreements"
    )
    for line in failures[:20]:
        print("  " + line)
    return 1 if failures or checked == 0 else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1]))
