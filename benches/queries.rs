//! Collision and capped-distance queries per second: the primitive SM-465
//! near its start pose (the planner's hot path), and the SM-465 as triangle
//! meshes (mesh-vs-mesh and primitive part vs mesh case) at the committed
//! tessellation and at a ten times finer one (tens of thousands of
//! triangles). Poses are small seeded moves about the start, as along an
//! edge, so the per-pair caches are used as in planning.
//!
//! cargo bench --bench queries

use std::sync::Arc;

use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use nalgebra::{Isometry3, Translation3, UnitQuaternion, Vector3};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use rrt_planner::collision::{QueryScratch, RigidPart};
use rrt_planner::error::ModelError;
use rrt_planner::robot::RigidBodyTree;
use rrt_planner::tessellate::{Fit, geometry_mesh};
use rrt_planner::world::World;

/// Cap of the distance queries: about what edge certification asks for.
const CAP: f64 = 0.02;

fn poses() -> Vec<Isometry3<f64>> {
    let mut rng = ChaCha8Rng::seed_from_u64(1);
    // A random walk of sub-millimetre steps, lifted 1-3 mm off the gear.
    let (mut z, mut a): (f64, Vector3<f64>) = (0.002, Vector3::zeros());
    (0..256)
        .map(|_| {
            z = (z + rng.random_range(-2e-4..2e-4_f64)).clamp(0.001, 0.003);
            a = (a + Vector3::from_fn(|_, _| rng.random_range(-2e-4..2e-4)))
                .map(|c: f64| c.clamp(-1e-3, 1e-3));
            Isometry3::from_parts(
                Translation3::new(0.0, 0.0, z),
                UnitQuaternion::from_scaled_axis(a),
            )
        })
        .collect()
}

/// The tree of `mesh_urdf` with each mesh made from the primitive of the
/// same link in `primitive_urdf`, circumscribed within `tol`.
fn mesh_source(
    primitive_urdf: &str,
    tol: f64,
) -> impl FnMut(
    &rrt_planner::robot::ShapeSpec,
    &str,
) -> Result<Arc<rrt_planner::mesh::TriangleMesh>, ModelError> {
    let prim = RigidBodyTree::from_urdf_file(primitive_urdf).expect("primitive model");
    move |_, link| {
        let spec = prim
            .collisions()
            .iter()
            .find(|s| prim.bodies()[s.body].name == link)
            .expect("same links");
        Ok(Arc::new(
            geometry_mesh(&spec.geometry, tol, Fit::Circumscribed).expect("primitive"),
        ))
    }
}

fn mesh_models(tol: f64) -> (RigidPart, World) {
    let tree = RigidBodyTree::from_urdf_file("urdf/mesh/mainshaft_mesh.urdf").unwrap();
    let part = RigidPart::with_meshes(
        &tree,
        &tree.home(),
        &mut mesh_source("urdf/mainshaft.urdf", tol),
    )
    .unwrap();
    let wtree = RigidBodyTree::from_urdf_file("urdf/mesh/case_mesh.urdf").unwrap();
    let world =
        World::from_tree_with_meshes(wtree, &mut mesh_source("urdf/case.urdf", tol)).unwrap();
    (part, world)
}

fn primitive_part() -> RigidPart {
    let tree = RigidBodyTree::from_urdf_file("urdf/mainshaft.urdf").unwrap();
    RigidPart::new(&tree, &tree.home()).unwrap()
}

fn triangles(world: &World) -> usize {
    use rrt_planner::collision::Shape;
    world
        .shapes()
        .iter()
        .map(|s| match &s.shape {
            Shape::Mesh(m) => m.num_triangles(),
            Shape::Convex(_) => 0,
        })
        .sum()
}

fn group(c: &mut Criterion, name: &str, part: &RigidPart, world: &World) {
    let poses = poses();
    let mut g = c.benchmark_group(name);
    g.throughput(Throughput::Elements(poses.len() as u64));
    let mut s = QueryScratch::new();
    g.bench_function("in_collision", |b| {
        b.iter(|| {
            poses
                .iter()
                .filter(|p| world.in_collision(part, p, &mut s))
                .count()
        })
    });
    g.bench_function("distance_capped", |b| {
        b.iter(|| {
            poses
                .iter()
                .map(|p| world.distance(part, p, CAP, &mut s))
                .sum::<f64>()
        })
    });
    g.finish();
}

fn queries(c: &mut Criterion) {
    let part = primitive_part();
    let world = World::from_urdf_file("urdf/case.urdf").unwrap();
    group(c, "primitive SM-465", &part, &world);
    for (label, tol) in [("1e-5", 1e-5), ("1e-6", 1e-6)] {
        let (mesh_part, mesh_world) = mesh_models(tol);
        let n = triangles(&mesh_world);
        eprintln!("tolerance {label} m: case {n} triangles");
        group(
            c,
            &format!("mesh SM-465 tol {label} ({n} case triangles)"),
            &mesh_part,
            &mesh_world,
        );
        group(
            c,
            &format!("primitive part vs mesh case tol {label}"),
            &part,
            &mesh_world,
        );
    }
}

criterion_group! {
    name = benches;
    config = Criterion::default().sample_size(20).warm_up_time(std::time::Duration::from_millis(500)).measurement_time(std::time::Duration::from_secs(2));
    targets = queries
}
criterion_main!(benches);
