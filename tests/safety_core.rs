//! The safety core through the public API: what certified and discrete
//! edges promise, and what path resampling promises the exported path.

use nalgebra::{Point3, UnitQuaternion, Vector3};
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use rrt_planner::collision::RigidPart;
use rrt_planner::path;
use rrt_planner::robot::RigidBodyTree;
use rrt_planner::space::{Rotations, State, StateSpace};
use rrt_planner::validity::{Checker, EdgeCheck, EdgeMode};

/// The clearance floor of these tests' certified edges (metres).
const DEFAULT_FLOOR: f64 = 1e-4;
use rrt_planner::world::World;

/// A plate 0.2 mm thick in the plane x = 0, 1 m square.
const PLATE: &str = r#"<robot name="plate"><link name="plate"><collision>
  <geometry><box size="0.0002 1 1"/></geometry></collision></link></robot>"#;

/// A ball of radius 0.2 mm: with the plate, a 0.6 mm window of contact,
/// which 1 mm discrete steps can jump over.
const BALL: &str = r#"<robot name="ball"><link name="ball"><collision>
  <geometry><sphere radius="0.0002"/></geometry></collision></link></robot>"#;

struct Scene {
    world: World,
    part: RigidPart,
    space: StateSpace,
}

fn scene(robot: &str, world: &str) -> Scene {
    let tree = RigidBodyTree::from_urdf_str(robot, "robot.urdf").expect("robot loads");
    let part = RigidPart::new(&tree, &tree.home()).expect("part builds");
    let world = World::from_tree(RigidBodyTree::from_urdf_str(world, "world.urdf").unwrap())
        .expect("world builds");
    let space = StateSpace::checked(
        part.centre(),
        part.radius(),
        (Vector3::repeat(-1.0), Vector3::repeat(1.0)),
        [true; 3],
        Rotations::Full,
        at(0.0),
    )
    .expect("bounds are fine");
    Scene { world, part, space }
}

fn at(x: f64) -> State {
    State {
        centre: Vector3::new(x, 0.0, 0.0),
        rotation: UnitQuaternion::identity(),
        angles: [0.0; 3],
    }
}

const CERTIFIED: EdgeMode = EdgeMode::Certified {
    floor: DEFAULT_FLOOR,
};
const DISCRETE: EdgeMode = EdgeMode::Discrete { resolution: 0.001 };

#[test]
fn certified_edges_catch_a_plate_discrete_steps_jump_over() {
    let s = scene(BALL, PLATE);
    // Samples fall at x = ±0.0005, either side of the plate's window.
    let (a, b) = (at(-0.5005), at(0.4995));
    let mut discrete = Checker::new(&s.world, &s.part, &s.space, DISCRETE);
    assert!(discrete.is_valid(&a) && discrete.is_valid(&b));
    assert_eq!(discrete.check_edge(&a, &b), EdgeCheck::Free, "the premise");
    assert!(
        !discrete.is_valid(&at(0.0)),
        "the edge does cross the plate"
    );
    let mut certified = Checker::new(&s.world, &s.part, &s.space, CERTIFIED);
    // Head-on, the first step lands at the floor: Blocked, not a prefix.
    assert_ne!(
        certified.check_edge(&a, &b),
        EdgeCheck::Free,
        "certified edge passed through the plate"
    );
}

#[test]
fn an_edge_starting_against_the_plate_is_blocked() {
    let s = scene(BALL, PLATE);
    // 50 µm from the plate, below the floor, moving into it.
    let a = at(-(0.0001 + 0.0002 + 0.00005));
    let b = at(0.0);
    for mode in [CERTIFIED, DISCRETE] {
        let mut checker = Checker::new(&s.world, &s.part, &s.space, mode);
        assert!(checker.is_valid(&a));
        assert_eq!(checker.check_edge(&a, &b), EdgeCheck::Blocked, "{mode:?}");
    }
}

#[test]
fn a_partly_free_edge_reports_a_prefix_that_is_itself_free() {
    let s = scene(BALL, PLATE);
    // Oblique, so each certified step keeps some clearance to go on from.
    let a = State {
        centre: Vector3::new(-0.5, -0.3, 0.0),
        ..at(0.0)
    };
    let b = State {
        centre: Vector3::new(0.5, 0.3, 0.0),
        ..at(0.0)
    };
    let fine = EdgeMode::Discrete { resolution: 1e-4 };
    for mode in [CERTIFIED, fine] {
        let mut checker = Checker::new(&s.world, &s.part, &s.space, mode);
        let EdgeCheck::Prefix(t) = checker.check_edge(&a, &b) else {
            panic!("{mode:?}: expected a prefix");
        };
        assert!(t > 0.0 && t < 1.0, "{t}");
        let end = s.space.interpolate(&a, &b, t);
        // The prefix stops short of the plate (x < -0.3 mm)...
        assert!(
            end.centre.x < -0.0003,
            "{mode:?}: prefix ends at {}",
            end.centre.x
        );
        // ...every state on it is free, at 10 µm spacing...
        let n = ((end.centre - a.centre).norm() / 1e-5).ceil() as usize;
        for k in 0..=n {
            let st = s.space.interpolate(&a, &end, k as f64 / n as f64);
            assert!(checker.is_valid(&st), "{mode:?}: prefix state {k} collides");
        }
        // ...and re-checking the prefix as an edge accepts it whole.
        assert_eq!(checker.check_edge(&a, &end), EdgeCheck::Free, "{mode:?}");
    }
    // Clearance is a lower bound: never above the true gap.
    let mut checker = Checker::new(&s.world, &s.part, &s.space, CERTIFIED);
    let gap = 0.1 - 0.0001 - 0.0002;
    let c = checker.clearance(&at(-0.1), f64::INFINITY);
    assert!(c <= gap && c > gap * 0.999, "{c} vs {gap}");
}

/// An off-centre box: the pivot is not the root link's origin.
const BOX: &str = r#"<robot name="box"><link name="box"><collision>
  <origin xyz="0.3 0 0" rpy="0.1 0.2 0.3"/>
  <geometry><box size="0.2 0.1 0.05"/></geometry></collision></link></robot>"#;

#[test]
fn resampling_moves_no_point_more_than_the_resolution_and_keeps_the_ends() {
    let s = scene(BOX, PLATE);
    let mut rng = ChaCha8Rng::seed_from_u64(7);
    let waypoints: Vec<State> = (0..6).map(|_| s.space.sample(&mut rng)).collect();
    // Corners of the box in the root-link frame: points of the part.
    let rot = UnitQuaternion::from_euler_angles(0.1, 0.2, 0.3);
    let corners: Vec<Point3<f64>> = (0..8)
        .map(|k| {
            let sign = |bit: usize| if k & bit == 0 { -1.0 } else { 1.0 };
            Point3::new(0.3, 0.0, 0.0)
                + rot * Vector3::new(0.1 * sign(1), 0.05 * sign(2), 0.025 * sign(4))
        })
        .collect();
    for resolution in [0.05, 0.003] {
        let out = path::resample(&s.space, &waypoints, resolution, 10_000_000).expect("resampled");
        assert_eq!(out.first(), waypoints.first());
        assert_eq!(out.last(), waypoints.last());
        assert!(out.len() > waypoints.len());
        for w in out.windows(2) {
            let (p0, p1) = (s.space.root_pose(&w[0]), s.space.root_pose(&w[1]));
            for c in &corners {
                let moved = (p1 * c - p0 * c).norm();
                assert!(moved <= resolution + 1e-12, "{moved} > {resolution}");
            }
        }
    }
}
