//! The directional (separating-plane) motion bound of certified edges:
//! every state of a proven edge keeps the floor, checked densely with exact
//! distances, on thin gaps where motion along the gap is what the bound
//! lets through; and a straight lift out of a close-fitting hole is proven
//! in a handful of queries, whatever the gap.

use nalgebra::{UnitQuaternion, Vector3};
mod support;
use rrt_planner::collision::RigidPart;
use rrt_planner::robot::RigidBodyTree;
use rrt_planner::space::{Rotations, State, StateSpace};
use rrt_planner::validity::{Checker, EdgeMode};
use rrt_planner::world::World;
use support::lifts_proven_densely;

const FLOOR: f64 = 1e-4;

/// A peg of radius `r` and length 0.1 m standing in a square hole of side
/// `side`, 0.06 m deep (walls are boxes; the floor of the hole is at z = 0).
fn peg_in_hole(r: f64, side: f64) -> (World, RigidPart, StateSpace, State) {
    let robot = format!(
        r#"<robot name="peg"><link name="peg"><collision><origin xyz="0 0 0.05"/>
        <geometry><cylinder radius="{r}" length="0.1"/></geometry></collision>
        <collision><origin xyz="0 0 0.1"/><geometry><box size="{b} {b} 0.004"/></geometry></collision>
        </link></robot>"#,
        b = r * 1.2
    );
    let h = side / 2.0;
    let wall = |x: f64, y: f64, sx: f64, sy: f64| {
        format!(
            r#"<collision><origin xyz="{x} {y} 0.03"/><geometry><box size="{sx} {sy} 0.06"/></geometry></collision>"#
        )
    };
    let world = format!(
        r#"<robot name="block"><link name="block">{}{}{}{}
        <collision><origin xyz="0 0 -0.01"/><geometry><box size="0.2 0.2 0.02"/></geometry></collision>
        </link></robot>"#,
        wall(h + 0.025, 0.0, 0.05, side + 0.1),
        wall(-h - 0.025, 0.0, 0.05, side + 0.1),
        wall(0.0, h + 0.025, side, 0.05),
        wall(0.0, -h - 0.025, side, 0.05),
    );
    let tree = RigidBodyTree::from_urdf_str(&robot, "peg.urdf").expect("peg loads");
    let part = RigidPart::new(&tree, &tree.home()).expect("part builds");
    let world = World::from_tree(RigidBodyTree::from_urdf_str(&world, "block.urdf").unwrap())
        .expect("world builds");
    let start = State {
        centre: part.centre().coords + Vector3::new(0.0, 0.0, 0.0005),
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
    (world, part, space, start)
}

#[test]
fn every_state_of_a_proven_edge_keeps_the_floor_in_thin_gaps() {
    for (r, side, seed) in [(0.018, 0.040, 1), (0.0195, 0.040, 2), (0.0198, 0.040, 3)] {
        let (world, part, space, start) = peg_in_hole(r, side);
        let room = side / 2.0 - r - FLOOR;
        let proven = lifts_proven_densely(
            &world,
            &part,
            &space,
            start,
            FLOOR,
            room,
            Vector3::z(),
            (400, 3000),
            seed,
        );
        assert!(
            proven >= 20,
            "gap {}: only {proven} edges proven",
            side / 2.0 - r
        );
    }
}

#[test]
fn a_straight_lift_out_of_a_close_fit_takes_a_few_queries() {
    // Radial gaps of 2 mm, 0.5 mm and 0.2 mm (the last twice the floor):
    // the walls are parallel to the lift, so they never count.
    for r in [0.018, 0.0195, 0.0198] {
        let (world, part, space, a) = peg_in_hole(r, 0.040);
        let mode = EdgeMode::Certified { floor: FLOOR };
        let mut checker = Checker::new(&world, &part, &space, mode);
        let mut b = a;
        b.centre.z += 0.08;
        assert!(checker.edge_is_free(&a, &b), "radius {r}: the lift is free");
        let queries = checker.counts.distance;
        assert!(
            queries <= 4,
            "radius {r}: {queries} distance queries for the lift"
        );
    }
}
