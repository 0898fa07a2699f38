//! The seed study's sanity check: plain RRT for a point in an empty 5 m box,
//! from corner (0, 0, 0) to corner (5, 5, 5), through the library API.
//!
//! cargo run --release --example simple_rrt
//!
//! The robot is `tests/urdf/point.urdf` (a 1 mm sphere at its link origin,
//! so the part's centre is the root position) and the world is
//! `tests/urdf/room.urdf` (six walls just outside the cube [0, 5]^3). Only
//! x, y, z are free; the extension range is 0.5 m and the seed is fixed, so
//! every run prints the same tree and path.

use std::time::Duration;

use nalgebra::{Isometry3, Vector3};
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use rrt_planner::collision::RigidPart;
use rrt_planner::path;
use rrt_planner::planner::{self, PlannerKind, Settings};
use rrt_planner::problem::{DEFAULT_GOAL_ANGLE_TOLERANCE, GoalSpec, Problem, ProblemSpec};
use rrt_planner::robot::RigidBodyTree;
use rrt_planner::validity::{Checker, DEFAULT_FLOOR, EdgeMode};
use rrt_planner::world::World;

const SEED: u64 = 1;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let robot = RigidBodyTree::from_urdf_file("tests/urdf/point.urdf")?;
    let part = RigidPart::new(&robot, &robot.home())?;
    let world = World::from_urdf_file("tests/urdf/room.urdf")?;

    let spec = ProblemSpec {
        start: Isometry3::translation(0.0, 0.0, 0.0),
        goal: GoalSpec::Pose {
            pose: Isometry3::translation(5.0, 5.0, 5.0),
            position: 0.01,
            angle: DEFAULT_GOAL_ANGLE_TOLERANCE,
        },
        bounds: Some((Vector3::zeros(), Vector3::repeat(5.0))),
        dof: "x,y,z".parse()?,
    };
    let problem = Problem::new(&world, &part, &spec)?;
    let mut checker = Checker::new(
        &world,
        &part,
        &problem.space,
        EdgeMode::Certified {
            floor: DEFAULT_FLOOR,
        },
    );
    let settings = Settings {
        range: 0.5,
        goal_bias: 0.05,
        time_limit: Duration::from_secs(1),
        ..Settings::default()
    };
    let mut rng = ChaCha8Rng::seed_from_u64(SEED);
    let outcome = planner::plan(
        PlannerKind::Rrt,
        &problem,
        &mut checker,
        &settings,
        &mut rng,
        &mut |_, _| {},
    );

    println!(
        "rrt, seed {SEED}: tree of {} nodes after {} iterations, {:.2} ms",
        outcome.trees[0].len(),
        outcome.stats.iterations,
        outcome.stats.seconds * 1e3
    );
    let Some(path) = outcome.path else {
        println!("no path found");
        return Ok(());
    };
    assert!(
        path::validate(&mut checker, &path),
        "every edge is certified"
    );
    let length = path::length(&problem.space, &path);
    println!(
        "path: {} waypoints, {:.3} m (straight line {:.3} m)",
        path.len(),
        length.centre_m,
        (Vector3::repeat(5.0) - Vector3::zeros()).norm()
    );
    for s in &path {
        // For the point, the part's centre is the root link's position.
        let p = problem.space.root_pose(s).translation.vector;
        println!("  ({:.3}, {:.3}, {:.3})", p.x, p.y, p.z);
    }
    Ok(())
}
