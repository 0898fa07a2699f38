//! Mesh-vs-mesh and mesh-vs-primitive verdicts and distances on seeded
//! random poses, as JSON on stdout, for an independent library to check
//! (tests/independent/fcl_compare.py does, with FCL).
//!
//! cargo run --release --example mesh_queries_json > cases.json
//!
//! Geometry and poses are in URDF convention (cylinders and capsules along
//! local z), poses as translation and unit quaternion [x, y, z, w].

use std::sync::Arc;

use nalgebra::{Isometry3, Translation3, UnitQuaternion, Vector3};
use parry3d_f64::query::gjk::VoronoiSimplex;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use rrt_planner::collision::{Convex, MeshShape, Shape, WarmStart, distance_capped, intersects};
use rrt_planner::geometry::Geometry;
use rrt_planner::math::to_parry;
use rrt_planner::mesh::TriangleMesh;
use rrt_planner::tessellate::{self, Fit};
use serde_json::{Value, json};

const POSES_PER_PAIR: usize = 24;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let meshes = [
        tessellate::cylinder_mesh(0.1, 0.4, 24, Fit::Circumscribed),
        tessellate::sphere_mesh(0.12, 12, 6, Fit::Inscribed),
        tessellate::box_mesh(&Vector3::new(0.2, 0.3, 0.1)),
    ];
    let primitives = [
        Geometry::Box {
            size: Vector3::new(0.3, 0.1, 0.2),
        },
        Geometry::Cylinder {
            radius: 0.08,
            length: 0.3,
        },
        Geometry::Sphere { radius: 0.1 },
        Geometry::Capsule {
            radius: 0.05,
            length: 0.2,
        },
    ];
    let mesh_shapes: Vec<Shape> = meshes
        .iter()
        .map(|m| MeshShape::new(m).map(|s| Shape::Mesh(Arc::new(s))))
        .collect::<Result<_, _>>()?;
    let mut rng = ChaCha8Rng::seed_from_u64(2024);
    let mut simplex = VoronoiSimplex::new();
    let mut cases = Vec::new();
    let mut query = |a: (&Shape, Isometry3<f64>), b: (&Shape, Isometry3<f64>, Isometry3<f64>)| {
        let (pa, pb) = (to_parry(&a.1), to_parry(&(b.1 * b.2)));
        let hit = intersects(a.0, &pa, b.0, &pb, &mut simplex);
        let mut warm = WarmStart::default();
        let d = distance_capped(a.0, &pa, b.0, &pb, 10.0, &mut simplex, &mut warm);
        (hit, d)
    };
    for (i, a) in mesh_shapes.iter().enumerate() {
        for (j, b) in mesh_shapes.iter().enumerate().skip(i) {
            for _ in 0..POSES_PER_PAIR {
                let (pa, pb) = (pose(&mut rng, 0.05), pose(&mut rng, 0.25));
                let (hit, d) = query((a, pa), (b, pb, Isometry3::identity()));
                cases.push(
                    json!({"a": {"mesh": i}, "b": {"mesh": j}, "pose_a": pose_json(&pa),
                    "pose_b": pose_json(&pb), "intersects": hit, "distance": d}),
                );
            }
        }
        for g in &primitives {
            let (c, fix) = Convex::from_geometry(g).ok_or("a primitive")?;
            let shape = Shape::Convex(c);
            for _ in 0..POSES_PER_PAIR {
                let (pa, pb) = (pose(&mut rng, 0.05), pose(&mut rng, 0.3));
                let (hit, d) = query((a, pa), (&shape, pb, fix));
                cases.push(
                    json!({"a": {"mesh": i}, "b": geometry_json(g), "pose_a": pose_json(&pa),
                    "pose_b": pose_json(&pb), "intersects": hit, "distance": d}),
                );
            }
        }
    }
    let out = json!({
        "meshes": meshes.iter().map(mesh_json).collect::<Vec<_>>(),
        "mesh_prune_slack": rrt_planner::collision::MESH_PRUNE_SLACK,
        "cases": cases,
    });
    println!("{}", serde_json::to_string(&out)?);
    Ok(())
}

fn pose(rng: &mut impl Rng, t: f64) -> Isometry3<f64> {
    let mut q = || rng.random_range(-1.0..1.0);
    let trans = Translation3::new(t * q(), t * q(), t * q());
    let axis = Vector3::new(q(), q(), q());
    let angle = std::f64::consts::PI * q();
    let rot = nalgebra::Unit::try_new(axis, 1e-9)
        .map(|a| UnitQuaternion::from_axis_angle(&a, angle))
        .unwrap_or_else(UnitQuaternion::identity);
    Isometry3::from_parts(trans, rot)
}

fn pose_json(p: &Isometry3<f64>) -> Value {
    let t = p.translation.vector;
    let q = p.rotation.quaternion().coords;
    json!({"t": [t.x, t.y, t.z], "q_xyzw": [q.x, q.y, q.z, q.w]})
}

fn mesh_json(m: &TriangleMesh) -> Value {
    json!({
        "vertices": m.vertices.iter().map(|v| [v.x, v.y, v.z]).collect::<Vec<_>>(),
        "triangles": m.triangles,
    })
}

fn geometry_json(g: &Geometry) -> Value {
    match g {
        Geometry::Box { size } => json!({"box": [size.x, size.y, size.z]}),
        Geometry::Cylinder { radius, length } => json!({"cylinder": [radius, length]}),
        Geometry::Sphere { radius } => json!({"sphere": radius}),
        Geometry::Capsule { radius, length } => json!({"capsule": [radius, length]}),
        Geometry::Mesh { .. } => Value::Null,
    }
}
