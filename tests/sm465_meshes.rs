//! The SM-465 from the STL files examples/sm465_meshes.rs writes, read with
//! the test's own minimal STL reader (mesh file loading proper belongs to
//! the model loader): the mesh model contains the primitive one and keeps
//! its half-millimetre gap, less the documented tessellation tolerance.

mod support;

use std::path::Path;
use std::sync::Arc;

use nalgebra::Isometry3;
use rrt_planner::collision::{MESH_PRUNE_SLACK, QueryScratch, RigidPart};
use rrt_planner::error::ModelError;
use rrt_planner::geometry::Geometry;
use rrt_planner::robot::{RigidBodyTree, ShapeSpec};
use rrt_planner::world::World;

/// What the generator promises: no vertex more than this outside a circle.
const TOLERANCE: f64 = 1e-5;

fn stl_source(
    urdf: &Path,
) -> impl FnMut(&ShapeSpec, &str) -> Result<Arc<rrt_planner::mesh::TriangleMesh>, ModelError> {
    let dir = urdf.parent().expect("a directory").to_path_buf();
    move |spec, link| {
        let Geometry::Mesh { filename, .. } = &spec.geometry else {
            unreachable!()
        };
        let bytes = std::fs::read(dir.join(filename)).expect("generated STL exists");
        let mesh =
            support::read_binary_stl(&bytes).unwrap_or_else(|e| panic!("{link}: {filename}: {e}"));
        Ok(Arc::new(mesh))
    }
}

fn meshes() -> (RigidPart, World) {
    let r = Path::new("urdf/mesh/mainshaft_mesh.urdf");
    let tree = RigidBodyTree::from_urdf_file(r).expect("mesh mainshaft parses");
    let part = RigidPart::with_meshes(&tree, &tree.home(), &mut stl_source(r)).expect("part");
    let w = Path::new("urdf/mesh/case_mesh.urdf");
    let wtree = RigidBodyTree::from_urdf_file(w).expect("mesh case parses");
    let world = World::from_tree_with_meshes(wtree, &mut stl_source(w)).expect("world");
    (part, world)
}

fn primitives() -> (RigidPart, World) {
    let tree = RigidBodyTree::from_urdf_file("urdf/mainshaft.urdf").unwrap();
    let part = RigidPart::new(&tree, &tree.home()).unwrap();
    (part, World::from_urdf_file("urdf/case.urdf").unwrap())
}

#[test]
fn installed_mesh_mainshaft_keeps_its_gap_less_the_tolerance() {
    let (part, world) = meshes();
    assert_eq!(world.shapes().len(), 26);
    let mut s = QueryScratch::new();
    let home = Isometry3::identity();
    assert!(!world.in_collision(&part, &home, &mut s));
    let d = world.distance(&part, &home, f64::INFINITY, &mut s);
    // Two round surfaces face each other across the gap; STL's f32
    // vertices add ~1e-7 m.
    let allowed = 0.0005 - 2.0 * TOLERANCE - 1e-7..=0.0005 + 1e-7;
    assert!(allowed.contains(&d), "gap {d}");
    println!("installed gap on the meshes: {d:.7} m");
    let down = Isometry3::translation(0.0, 0.0, -0.001);
    assert!(world.in_collision(&part, &down, &mut s));
    assert!(world.contacts(&part, &down).contains(&(
        "mainshaft_hub_3".to_string(),
        "countershaft_gear_4".to_string()
    )));
}

/// Pose `k` of 200 around the installed one and on the way out (lifted
/// up to 0.4 m, turned a little).
fn on_the_way_out(rng: &mut impl rand::Rng, k: usize) -> Isometry3<f64> {
    let mut pose = support::random_pose(rng, 0.05);
    pose.rotation = nalgebra::UnitQuaternion::from_scaled_axis(pose.rotation.scaled_axis() * 0.05);
    pose.translation.vector.z += 0.4 * (k as f64 / 200.0);
    pose
}

#[test]
fn mesh_distances_bracket_the_primitive_ones() {
    let (mp, mw) = meshes();
    let (pp, pw) = primitives();
    let (mut s1, mut s2) = (QueryScratch::new(), QueryScratch::new());
    let mut rng = support::rng(5);
    let mut compared = 0;
    for k in 0..200 {
        let pose = on_the_way_out(&mut rng, k);
        // Cold scratch: after a random jump a cached axis gives a valid but
        // possibly loose bound.
        let dp = pw.distance(&pp, &pose, 0.05, &mut QueryScratch::new());
        let dm = mw.distance(&mp, &pose, 0.05, &mut QueryScratch::new());
        // The meshes stand within the tessellation tolerance of the
        // primitives, either side: polygon vertices up to TOLERANCE outside
        // the circle, flats up to about as much inside (and the case's top
        // bar 1.5 um inside its box, measured). The triangles' walk, up to
        // a hundredth short, used to hide the outward side; an enclosing
        // cylinder within a hundredth of the distance answers now.
        assert!(
            dm <= dp + 2.0 * TOLERANCE,
            "pose {k}: mesh {dm} > primitive {dp}"
        );
        if dp < 0.05 {
            assert!(
                dm >= (dp - 2.0 * TOLERANCE) * (1.0 - MESH_PRUNE_SLACK) - 1e-6
                    || dm == 0.0 && dp < 2.0 * TOLERANCE + 1e-6,
                "pose {k}: mesh {dm} primitive {dp}"
            );
        }
        if dp > 0.0 {
            compared += 1;
        }
        if pw.in_collision(&pp, &pose, &mut s1) {
            assert!(mw.in_collision(&mp, &pose, &mut s2), "pose {k}");
        }
    }
    assert!(compared > 20, "{compared}");
}

/// The bound planning grows its trees with: never above the distance,
/// at most a tenth below it (part meshes answered by their enclosing
/// cylinders where those are far), and exact near contact, where the
/// cylinders stand proud of the facets by a noticeable share of the gap.
#[test]
fn the_planning_bound_is_within_a_tenth_below_the_distance() {
    let (mp, mw) = meshes();
    let mut rng = support::rng(11);
    let (mut answered, mut below) = (0, 0);
    for k in 0..200 {
        let pose = on_the_way_out(&mut rng, k);
        let d = mw.distance(&mp, &pose, 0.05, &mut QueryScratch::new());
        let b = mw.distance_bound(&mp, &pose, 0.05, &mut QueryScratch::new());
        // The exact query itself may stop up to MESH_PRUNE_SLACK short of
        // the triangles' distance, the bound may not exceed that distance.
        assert!(
            b <= d / (1.0 - MESH_PRUNE_SLACK) + 1e-9,
            "pose {k}: bound {b} above {d}"
        );
        assert!(
            b >= 0.9 * d * (1.0 - MESH_PRUNE_SLACK) - 1e-9,
            "pose {k}: bound {b} for {d}"
        );
        if d > 0.0 && d < 0.05 {
            answered += 1;
            below += usize::from(b < d);
        }
    }
    // The cylinders answered for some of them (else the test shows nothing).
    assert!(
        answered > 20 && below > 0,
        "{answered} answered, {below} below"
    );
}

/// The whole pipeline on the STL model, read by the library's own mesh
/// loader: a certified extraction, which is then also a certified path for
/// the primitive model the meshes contain.
#[test]
fn the_mesh_sm465_plans_a_certified_extraction() {
    use rrt_planner::setup::{Models, Options, Setup};
    let mesh = Models::load(
        "urdf/mesh/mainshaft_mesh.urdf".as_ref(),
        "urdf/mesh/case_mesh.urdf".as_ref(),
        &[],
    )
    .expect("the STL model loads through the mesh library");
    // The loader's triangles are the test reader's.
    let (part, _) = meshes();
    assert_eq!(mesh.part.radius(), part.radius());
    let options = Options {
        time_limit: 60.0,
        ..Options::default()
    };
    let setup = Setup::new(&mesh, options.clone()).expect("problem");
    let sol = setup.solve(1, &mut |_, _| {}).expect("runs");
    let path = sol
        .simplified
        .as_ref()
        .expect("the mesh mainshaft comes out");
    assert!(sol.verified, "certified on the meshes");
    println!(
        "planned on meshes in {:.2} s, {} distance queries",
        sol.planning_seconds,
        sol.stats().queries.distance
    );
    let prim = Models::load(
        "urdf/mainshaft.urdf".as_ref(),
        "urdf/case.urdf".as_ref(),
        &[],
    )
    .expect("primitives");
    let psetup = Setup::new(&prim, options).expect("problem");
    assert!(rrt_planner::path::validate(&mut psetup.checker(), path));
}
