//! Round pegs in bored mesh holes, the way CAD parts arrive: a cylinder
//! (or a tessellated peg) standing in a blind bore of a block given as
//! triangles. A lift out along the bore's axis is proven in a few
//! queries whatever the gap (each triangle's plane is parallel to the
//! lift), and every state of every proven edge keeps the floor, checked
//! densely with distance queries, for the primitive in the mesh and for the
//! mesh peg in a hole of boxes.

use std::sync::Arc;

use nalgebra::{UnitQuaternion, Vector3};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use rrt_planner::collision::RigidPart;
use rrt_planner::mesh::TriangleMesh;
use rrt_planner::robot::RigidBodyTree;
use rrt_planner::space::{Rotations, State, StateSpace};
use rrt_planner::tessellate::{self, Fit};
use rrt_planner::validity::{Checker, EdgeMode};
use rrt_planner::world::World;

mod support;
use support::{bored_block, bored_block_n, lifts_proven_densely};

const FLOOR: f64 = 1e-4;

/// The mesh world: one link whose collision mesh is `m`.
fn mesh_world(m: TriangleMesh) -> World {
    let urdf = r#"<robot name="block"><link name="block"><collision>
        <geometry><mesh filename="block.stl"/></geometry></collision></link></robot>"#;
    let tree = RigidBodyTree::from_urdf_str(urdf, "block.urdf").expect("parses");
    let m = Arc::new(m);
    World::from_tree_with_meshes(tree, &mut |_, _| Ok(m.clone())).expect("world builds")
}

/// A peg 0.1 m long, its foot 0.5 mm above the floor (z = 0), modelled
/// with its foot on the floor (`lifted`: already 0.5 mm above it).
fn start_of(part: &RigidPart, lifted: bool) -> (StateSpace, State) {
    let up = if lifted { 0.0 } else { 0.0005 };
    let start = State {
        centre: part.centre().coords + Vector3::new(0.0, 0.0, up),
        rotation: UnitQuaternion::identity(),
        angles: [0.0; 3],
    };
    let space = StateSpace::checked(
        part.centre(),
        part.radius(),
        (Vector3::repeat(-1.0), Vector3::repeat(1.0)),
        [true; 3],
        Rotations::Full,
        start,
    )
    .expect("bounds are fine");
    (space, start)
}

/// A URDF cylinder peg of radius `r`.
fn cylinder_peg(r: f64) -> RigidPart {
    let urdf = format!(
        r#"<robot name="peg"><link name="peg"><collision><origin xyz="0 0 0.05"/>
        <geometry><cylinder radius="{r}" length="0.1"/></geometry></collision></link></robot>"#
    );
    let tree = RigidBodyTree::from_urdf_str(&urdf, "peg.urdf").expect("peg loads");
    RigidPart::new(&tree, &tree.home()).expect("part builds")
}

/// A tessellated peg of radius `r` (its flats on the circle) in a square
/// hole of side 0.04 m walled by boxes.
fn mesh_peg_in_box_hole(r: f64) -> (World, RigidPart) {
    let urdf = r#"<robot name="peg"><link name="peg"><collision><origin xyz="0 0 0.05"/>
        <geometry><mesh filename="peg.stl"/></geometry></collision></link></robot>"#;
    let tree = RigidBodyTree::from_urdf_str(urdf, "peg.urdf").expect("peg loads");
    let peg = Arc::new(tessellate::cylinder_mesh(r, 0.1, 32, Fit::Circumscribed));
    let part = RigidPart::with_meshes(&tree, &tree.home(), &mut |_, _| Ok(peg.clone()))
        .expect("part builds");
    let h = 0.02;
    let wall = |x: f64, y: f64, sx: f64, sy: f64| {
        format!(
            r#"<collision><origin xyz="{x} {y} 0.03"/><geometry><box size="{sx} {sy} 0.06"/></geometry></collision>"#
        )
    };
    let world = format!(
        r#"<robot name="block"><link name="block">{}{}{}{}
        <collision><origin xyz="0 0 -0.01"/><geometry><box size="0.2 0.2 0.02"/></geometry></collision>
        </link></robot>"#,
        wall(h + 0.025, 0.0, 0.05, 0.14),
        wall(-h - 0.025, 0.0, 0.05, 0.14),
        wall(0.0, h + 0.025, 0.04, 0.05),
        wall(0.0, -h - 0.025, 0.04, 0.05),
    );
    let world = World::from_tree(RigidBodyTree::from_urdf_str(&world, "block.urdf").unwrap())
        .expect("world builds");
    (world, part)
}

#[test]
fn a_lift_out_of_a_mesh_bore_takes_a_few_queries() {
    // Radial gaps of 2 mm, 0.5 mm and 0.2 mm (twice the floor).
    for gap in [0.002, 0.0005, 0.0002] {
        let world = mesh_world(bored_block(0.02, 0.06, 0.05));
        let part = cylinder_peg(0.02 - gap);
        let (space, a) = start_of(&part, false);
        let mode = EdgeMode::Certified { floor: FLOOR };
        let mut checker = Checker::new(&world, &part, &space, mode);
        let mut b = a;
        b.centre.z += 0.08;
        assert!(checker.edge_is_free(&a, &b), "gap {gap}: the lift is free");
        let queries = checker.counts.distance;
        assert!(
            queries <= 4,
            "gap {gap}: {queries} distance queries for the lift"
        );
    }
}

/// Dense checks of 150 mostly lifting edges from the start, at 1000
/// states each (see `support::lifts_proven_densely`).
fn check_dense(world: &World, part: &RigidPart, room: f64, seed: u64) -> usize {
    let (space, start) = start_of(part, false);
    let up = Vector3::z();
    lifts_proven_densely(
        world,
        part,
        &space,
        start,
        FLOOR,
        room,
        up,
        (150, 1000),
        seed,
    )
}

#[test]
fn every_state_of_a_proven_edge_keeps_the_floor_in_a_mesh_bore() {
    for (gap, seed) in [(0.002, 1), (0.0005, 2), (0.0002, 3)] {
        let world = mesh_world(bored_block(0.02, 0.06, 0.05));
        let part = cylinder_peg(0.02 - gap);
        let proven = check_dense(&world, &part, gap - FLOOR, seed);
        assert!(proven >= 10, "gap {gap}: only {proven} edges proven");
    }
}

#[test]
fn every_state_of_a_proven_edge_keeps_the_floor_for_a_mesh_peg() {
    for (gap, seed) in [(0.002, 4), (0.0005, 5)] {
        let (world, part) = mesh_peg_in_box_hole(0.02 - gap);
        let proven = check_dense(&world, &part, gap - FLOOR, seed);
        assert!(proven >= 10, "gap {gap}: only {proven} edges proven");
        // And the mesh peg's lift is proven in a few queries too.
        let (space, a) = start_of(&part, false);
        let mut checker = Checker::new(&world, &part, &space, EdgeMode::Certified { floor: FLOOR });
        let mut b = a;
        b.centre.z += 0.08;
        assert!(
            checker.edge_is_free(&a, &b),
            "gap {gap}: the mesh peg's lift is free"
        );
        let queries = checker.counts.distance;
        assert!(
            queries <= 4,
            "gap {gap}: {queries} distance queries for the lift"
        );
    }
}

/// A world of the mesh `block` and a part of the mesh `peg`, both with
/// their vertices moved by `tilt` (a CAD export in a tilted assembly's
/// frame), the peg's foot first lifted 0.5 mm above the floor.
fn tilted(
    block: TriangleMesh,
    peg: TriangleMesh,
    tilt: nalgebra::Isometry3<f64>,
) -> (World, RigidPart) {
    let turned = |mut m: TriangleMesh, at: nalgebra::Isometry3<f64>| {
        for v in &mut m.vertices {
            *v = at * *v;
        }
        m
    };
    let world = mesh_world(turned(block, tilt));
    let foot = tilt * nalgebra::Translation3::new(0.0, 0.0, 0.0505);
    let peg = Arc::new(turned(peg, foot));
    let urdf = r#"<robot name="peg"><link name="peg"><collision>
        <geometry><mesh filename="peg.stl"/></geometry></collision></link></robot>"#;
    let tree = RigidBodyTree::from_urdf_str(urdf, "peg.urdf").expect("peg loads");
    let part = RigidPart::with_meshes(&tree, &tree.home(), &mut |_, _| Ok(peg.clone()))
        .expect("part builds");
    (world, part)
}

/// Both parts meshes with their vertices in a tilted assembly's frame (a
/// CAD export): their BVHs are built along their principal axes, and every
/// state of every proven edge, mostly lifts along the tilted bore, keeps
/// the floor.
#[test]
fn every_state_of_a_proven_edge_keeps_the_floor_between_tilted_meshes() {
    let tilt = nalgebra::Isometry3::new(Vector3::new(0.3, 0.1, -0.2), Vector3::new(0.4, -0.3, 0.2));
    for (gap, seed) in [(0.002, 6), (0.0005, 7)] {
        let (world, part) = tilted(
            bored_block(0.02, 0.06, 0.05),
            tessellate::cylinder_mesh(0.02 - gap, 0.1, 32, Fit::Inscribed),
            tilt,
        );
        let (space, start) = start_of(&part, true);
        let axis = tilt.rotation * Vector3::z();
        // Lifts along the tilted bore from and to points up to 80 % of the
        // gap off its axis, turned by up to what moves the peg's ends a
        // tenth of the gap: many graze the walls.
        let mut rng = ChaCha8Rng::seed_from_u64(seed);
        let mut off = |reach: f64| {
            let v = Vector3::from_fn(|_, _| rng.random_range(-1.0..1.0));
            let side = v - axis * v.dot(&axis);
            side * (reach * rng.random_range(0.0..1.0) / side.norm().max(1e-12))
        };
        let mut checker = Checker::new(&world, &part, &space, EdgeMode::Certified { floor: FLOOR });
        let mut proven = 0;
        for _ in 0..30 {
            let turn = UnitQuaternion::from_scaled_axis(off(gap * 0.1 / 0.05));
            let a = State {
                centre: start.centre + off(gap * 0.8),
                rotation: turn,
                angles: [0.0; 3],
            };
            let lift = axis * (0.03 + 0.09 * off(1.0).norm());
            let b = State {
                centre: start.centre + lift + off(gap * 0.8),
                rotation: UnitQuaternion::from_scaled_axis(off(gap * 0.1 / 0.05)),
                angles: [0.0; 3],
            };
            if !checker.is_valid(&a) || !checker.edge_is_free(&a, &b) {
                continue;
            }
            proven += 1;
            for k in 0..=1000 {
                let s = space.interpolate(&a, &b, k as f64 / 1000.0);
                let d = checker.clearance(&s, 2.0 * FLOOR);
                assert!(
                    d >= FLOOR * 0.99,
                    "gap {gap}: state {k} of a proven edge: {d} m"
                );
            }
        }
        assert!(proven >= 10, "gap {gap}: only {proven} edges proven");
    }
}

/// A finely tessellated peg (a 192-gon, as CAD exports at a fine chord
/// tolerance) lifted out of its 192-gon bore, both in a tilted assembly's
/// frame: the clearance report proves the lift at (a hair below) its
/// smallest clearance in a few step bounds. Before, the end face rising
/// past the bore's rim left some thousand triangle pairs to closer looks
/// (their faces are level, the gap lies across the lift), the step bound
/// gave up, and the report measured the exact clearance at 388 of the
/// 900 states (0.7 s).
#[test]
fn the_report_of_a_lift_out_of_a_fine_mesh_bore_takes_a_few_queries() {
    let tilt = nalgebra::Isometry3::new(Vector3::new(0.3, 0.1, -0.2), Vector3::new(0.4, -0.3, 0.2));
    let gap = 0.0005;
    let (world, part) = tilted(
        bored_block_n(0.015, 0.05, 0.04, 192),
        tessellate::cylinder_mesh(0.015 - gap, 0.07, 192, Fit::Inscribed),
        tilt,
    );
    let (space, a) = start_of(&part, true);
    let mut b = a;
    b.centre += tilt.rotation * Vector3::new(0.0, 0.0, 0.09);
    let mut checker = Checker::new(&world, &part, &space, EdgeMode::Certified { floor: FLOOR });
    assert!(checker.edge_is_free(&a, &b), "the lift is free");
    let before = checker.counts.distance;
    let spacing = 1e-4;
    let report = rrt_planner::path::min_clearance_along(&mut checker, &[a, b], spacing);
    let queries = checker.counts.distance - before;
    assert!(queries <= 12, "{queries} distance queries for the report");
    // The smallest clearance is the seated peg's, a shade under the gap
    // (the peg's flats lie inside its circle).
    assert!(report > gap * 0.98 && report <= gap, "reported {report} m");
}

/// A 48-gon peg lifted out of its tilted bore with 2 mm to spare around
/// it, from a seat 1.5 mm off the axis (0.5 mm from the wall, the path's
/// smallest clearance): up along the axis while moving 1 mm back towards
/// it, then on up and out, back on the axis. The second edge starts a
/// millimetre above the smallest and keeps it: a room the clearance
/// report's step bound proves in one go, where the displacement rule
/// alone queried every ten states of its 600 (about 60 queries).
#[test]
fn the_report_skips_an_edge_that_stays_clear_of_the_smallest() {
    let tilt = nalgebra::Isometry3::new(Vector3::new(0.3, 0.1, -0.2), Vector3::new(0.4, -0.3, 0.2));
    let (world, part) = tilted(
        bored_block_n(0.015, 0.05, 0.04, 48),
        tessellate::cylinder_mesh(0.013, 0.07, 48, Fit::Inscribed),
        tilt,
    );
    let (space, a) = start_of(&part, true);
    let at = |x: f64, z: f64| State {
        centre: a.centre + tilt.rotation * Vector3::new(x, 0.0, z),
        ..a
    };
    let (a, b, c) = (at(-0.0015, 0.0), at(-0.0005, 0.02), at(0.0, 0.08));
    let mut checker = Checker::new(&world, &part, &space, EdgeMode::Certified { floor: FLOOR });
    assert!(checker.edge_is_free(&a, &b) && checker.edge_is_free(&b, &c));
    let before = checker.counts.distance;
    let report = rrt_planner::path::min_clearance_along(&mut checker, &[a, b, c], 1e-4);
    let queries = checker.counts.distance - before;
    assert!(queries <= 10, "{queries} distance queries for the report");
    let seated = checker.clearance(&a, 1.0);
    assert!(
        seated > 0.00045 && seated < 0.00055 && (report - seated).abs() < seated * 0.01,
        "reported {report} m, seated {seated} m"
    );
}

/// An upside-down fork of meshes (two tines and the bridge joining them
/// above) standing over a post with `gap` each side and above, the post
/// a URDF box (`mesh_post`: a mesh box). The fork's enclosing box holds
/// the post's top, so the triangles must decide.
fn fork_over_post(gap: f64, mesh_post: bool) -> (World, RigidPart) {
    let (post_x, post_y, post_z) = (0.01, 0.02, 0.2);
    let shifted = |size: Vector3<f64>, at: Vector3<f64>| {
        let mut m = tessellate::box_mesh(&size);
        for v in &mut m.vertices {
            v.coords += at;
        }
        m
    };
    let tine_x = post_x + gap + 0.005;
    let mut fork = TriangleMesh {
        vertices: Vec::new(),
        triangles: Vec::new(),
    };
    for piece in [
        shifted(
            Vector3::new(0.01, 0.06, 0.1),
            Vector3::new(tine_x, 0.0, post_z - 0.05),
        ),
        shifted(
            Vector3::new(0.01, 0.06, 0.1),
            Vector3::new(-tine_x, 0.0, post_z - 0.05),
        ),
        shifted(
            Vector3::new(2.0 * tine_x + 0.01, 0.06, 0.01),
            Vector3::new(0.0, 0.0, post_z + gap + 0.005),
        ),
    ] {
        let base = fork.vertices.len() as u32;
        fork.vertices.extend(piece.vertices);
        fork.triangles
            .extend(piece.triangles.iter().map(|t| t.map(|i| i + base)));
    }
    let urdf = r#"<robot name="fork"><link name="fork"><collision>
        <geometry><mesh filename="fork.stl"/></geometry></collision></link></robot>"#;
    let tree = RigidBodyTree::from_urdf_str(urdf, "fork.urdf").expect("fork loads");
    let fork = Arc::new(fork);
    let part = RigidPart::with_meshes(&tree, &tree.home(), &mut |_, _| Ok(fork.clone()))
        .expect("part builds");
    let world = if mesh_post {
        mesh_world(shifted(
            Vector3::new(2.0 * post_x, 2.0 * post_y, post_z),
            Vector3::new(0.0, 0.0, post_z / 2.0),
        ))
    } else {
        let urdf = format!(
            r#"<robot name="post"><link name="post"><collision><origin xyz="0 0 {}"/>
            <geometry><box size="{} {} {post_z}"/></geometry></collision></link></robot>"#,
            post_z / 2.0,
            2.0 * post_x,
            2.0 * post_y
        );
        World::from_tree(RigidBodyTree::from_urdf_str(&urdf, "post.urdf").expect("parses"))
            .expect("world builds")
    };
    (world, part)
}

/// A mesh part whose enclosing primitive holds world geometry (a fork over
/// a post, the post a box or a mesh): every state of every proven edge
/// keeps the floor, edges are still proven (the triangles decide where
/// the primitive cannot), and the lift off the post is free.
#[test]
fn a_fork_over_a_post_is_judged_by_its_triangles() {
    for (gap, mesh_post, seed) in [(0.002, false, 8), (0.0005, false, 9), (0.002, true, 10)] {
        let (world, part) = fork_over_post(gap, mesh_post);
        let proven = check_dense(&world, &part, gap - FLOOR, seed);
        assert!(
            proven >= 10,
            "gap {gap}, mesh post {mesh_post}: only {proven} edges proven"
        );
        let (space, a) = start_of(&part, false);
        let mut checker = Checker::new(&world, &part, &space, EdgeMode::Certified { floor: FLOOR });
        assert!(
            checker.is_valid(&a),
            "gap {gap}: the fork starts clear of the post"
        );
        let mut b = a;
        b.centre.z += 0.15;
        assert!(
            checker.edge_is_free(&a, &b),
            "gap {gap}, mesh post {mesh_post}: the lift is free"
        );
    }
}

/// A 48-gon peg lifted out of its tilted bore (0.5 mm to spare) while
/// drifting towards the wall, 0.6 mm over a 50 mm lift: the clearance
/// falls until the foot leaves the bore 34.5 mm up, then rises, so the
/// smallest is inside the edge and, up to it, every state is a new
/// smallest: neither the displacement rule nor a step bound at the
/// smallest so far skips any. The report looks ahead, measures the
/// clearance there, and proves the way to it with one step bound: a few
/// dozen queries for the 500 states (before, one or two per state), and
/// still the smallest clearance of the states it would have measured.
#[test]
fn the_report_of_a_lift_drifting_towards_a_wall_looks_ahead() {
    let tilt = nalgebra::Isometry3::new(Vector3::new(0.3, 0.1, -0.2), Vector3::new(0.4, -0.3, 0.2));
    let gap = 0.0005;
    let (world, part) = tilted(
        bored_block_n(0.015, 0.05, 0.04, 48),
        tessellate::cylinder_mesh(0.015 - gap, 0.07, 48, Fit::Inscribed),
        tilt,
    );
    let (space, a) = start_of(&part, true);
    let b = State {
        centre: a.centre + tilt.rotation * Vector3::new(0.0006, 0.0, 0.05),
        ..a
    };
    let mut checker = Checker::new(&world, &part, &space, EdgeMode::Certified { floor: FLOOR });
    assert!(checker.edge_is_free(&a, &b), "the lift is free");
    let spacing = 1e-4;
    let states = rrt_planner::path::resample(&space, &[a, b], spacing, 1 << 20).expect("states");
    let nearest = states
        .iter()
        .map(|s| checker.clearance(s, 1.0))
        .fold(f64::INFINITY, f64::min);
    let ends = checker.clearance(&a, 1.0).min(checker.clearance(&b, 1.0));
    assert!(nearest < 0.5 * ends, "the smallest is inside the edge");
    let before = checker.counts.distance;
    let report = rrt_planner::path::min_clearance_along(&mut checker, &[a, b], spacing);
    let queries = checker.counts.distance - before;
    assert!(queries <= 80, "{queries} distance queries for the report");
    assert!(
        report <= nearest && report > nearest * 0.99,
        "reported {report} m, nearest {nearest} m"
    );
}
