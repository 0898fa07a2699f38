//! The per-shape motion bound of certified edges: what it proves holds at
//! every state of the edge, and a shape near the pivot earns longer steps.

use nalgebra::{UnitQuaternion, Vector3};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use rrt_planner::collision::RigidPart;
use rrt_planner::robot::RigidBodyTree;
use rrt_planner::space::{Rotations, State, StateSpace};
use rrt_planner::validity::{Checker, EdgeCheck, EdgeMode};
use rrt_planner::world::World;

const FLOOR: f64 = 1e-4;

/// A dumbbell: a 1 cm ball at the centre and two on arms 0.5 m out along y.
const DUMBBELL: &str = r#"<robot name="dumbbell">
  <link name="hub"><collision><geometry><sphere radius="0.01"/></geometry></collision></link>
  <joint name="a" type="fixed"><parent link="hub"/><child link="left"/><origin xyz="0 0.5 0"/></joint>
  <link name="left"><collision><geometry><sphere radius="0.01"/></geometry></collision></link>
  <joint name="b" type="fixed"><parent link="hub"/><child link="right"/><origin xyz="0 -0.5 0"/></joint>
  <link name="right"><collision><geometry><sphere radius="0.01"/></geometry></collision></link>
</robot>"#;

/// A small plate 0.5 mm beyond the hub (x = 0.0105 to 0.0107), clear of
/// the arms' reach.
const PLATE: &str = r#"<robot name="plate"><link name="plate">
  <collision><origin xyz="0.0106 0 0"/><geometry><box size="0.0002 0.1 0.1"/></geometry></collision>
</link></robot>"#;

fn models() -> (World, RigidPart, StateSpace) {
    let tree = RigidBodyTree::from_urdf_str(DUMBBELL, "dumbbell.urdf").expect("robot loads");
    let part = RigidPart::new(&tree, &tree.home()).expect("part builds");
    let world = World::from_tree(RigidBodyTree::from_urdf_str(PLATE, "plate.urdf").unwrap())
        .expect("world builds");
    let space = StateSpace::checked(
        part.centre(),
        part.radius(),
        (Vector3::repeat(-2.0), Vector3::repeat(2.0)),
        [true; 3],
        Rotations::Full,
        state(Vector3::zeros(), UnitQuaternion::identity()),
    )
    .expect("bounds are fine");
    (world, part, space)
}

fn state(centre: Vector3<f64>, rotation: UnitQuaternion<f64>) -> State {
    State {
        centre,
        rotation,
        angles: [0.0; 3],
    }
}

#[test]
fn a_turn_about_the_hub_takes_far_fewer_queries_per_shape() {
    let (world, part, space) = models();
    let mode = EdgeMode::Certified { floor: FLOOR };
    let a = state(Vector3::zeros(), UnitQuaternion::identity());
    let b = state(
        Vector3::zeros(),
        UnitQuaternion::from_axis_angle(&Vector3::z_axis(), 0.02),
    );
    let mut whole = Checker::new(&world, &part, &space, mode);
    assert_eq!(whole.check_edge(&a, &b), EdgeCheck::Free);
    let mut shapes = Checker::new(&world, &part, &space, mode);
    assert!(shapes.edge_is_free(&a, &b));
    // The hub moves at most 1 cm · 0.02 = 0.2 mm, inside its 0.4 mm of
    // room: one step; the whole part's radius (0.51 m) asks for ~25.
    assert!(
        shapes.counts.distance * 5 <= whole.counts.distance,
        "per shape {} queries, whole part {}",
        shapes.counts.distance,
        whole.counts.distance
    );
}

#[test]
fn every_state_of_an_edge_proven_per_shape_keeps_the_floor() {
    let (world, part, space) = models();
    let mode = EdgeMode::Certified { floor: FLOOR };
    let mut checker = Checker::new(&world, &part, &space, mode);
    let mut rng = ChaCha8Rng::seed_from_u64(3);
    let mut proven = 0;
    for _ in 0..300 {
        let jitter = |rng: &mut ChaCha8Rng, s: f64| {
            Vector3::new(
                rng.random_range(-s..s),
                rng.random_range(-s..s),
                rng.random_range(-s..s),
            )
        };
        let a = state(
            jitter(&mut rng, 0.0003),
            UnitQuaternion::from_scaled_axis(jitter(&mut rng, 0.05)),
        );
        let b = state(
            jitter(&mut rng, 0.002),
            UnitQuaternion::from_scaled_axis(jitter(&mut rng, 0.05)),
        );
        if !checker.is_valid(&a) || !checker.edge_is_free(&a, &b) {
            continue;
        }
        proven += 1;
        for k in 0..=2000 {
            let s = space.interpolate(&a, &b, k as f64 / 2000.0);
            let d = checker.clearance(&s, f64::INFINITY);
            // The bound is proven for the exact motion; the sampled
            // clearance is itself a slightly shrunk lower bound.
            assert!(d >= FLOOR * 0.99, "state {k} of a proven edge: {d} m");
        }
    }
    assert!(proven >= 20, "only {proven} edges proven");
}
