//! The SM-465 extraction through the library API: load, plan, verify.
//!
//! cargo run --release --example sm465

use nalgebra::Isometry3;
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use rrt_planner::collision::RigidPart;
use rrt_planner::planner::{self, PlannerKind, Settings};
use rrt_planner::problem::{DEFAULT_GOAL_MARGIN, Dof, GoalSpec, Problem, ProblemSpec};
use rrt_planner::robot::RigidBodyTree;
use rrt_planner::validity::{Checker, DEFAULT_FLOOR, EdgeMode};
use rrt_planner::world::World;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let robot = RigidBodyTree::from_urdf_file("urdf/mainshaft.urdf")?;
    let part = RigidPart::new(&robot, &robot.home())?;
    let world = World::from_urdf_file("urdf/case.urdf")?;

    let spec = ProblemSpec {
        start: Isometry3::identity(), // as installed
        goal: GoalSpec::Extracted {
            margin: DEFAULT_GOAL_MARGIN,
        },
        bounds: None, // the world's box grown by the part's length
        dof: Dof::ALL,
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
    let mut rng = ChaCha8Rng::seed_from_u64(1);

    let outcome = planner::plan(
        PlannerKind::RrtConnect,
        &problem,
        &mut checker,
        &Settings::default(),
        &mut rng,
        &mut |_, _| {},
    );
    let Some(path) = outcome.path else {
        println!("no path after {} iterations", outcome.stats.iterations);
        return Ok(());
    };
    let path = rrt_planner::path::simplify(&mut checker, &path, 200, &mut rng);
    assert!(
        rrt_planner::path::validate(&mut checker, &path),
        "every edge is certified"
    );
    let length = rrt_planner::path::length(&problem.space, &path);
    println!(
        "solved in {:.1} ms, {} waypoints, centre travel {:.3} m, rotation {:.3} rad, {} distance queries",
        outcome.stats.seconds * 1e3,
        path.len(),
        length.centre_m,
        length.rotation_rad,
        outcome.stats.queries.distance
    );
    for s in &path {
        let p = problem.space.root_pose(s);
        println!(
            "  {:.4?} {:.4?}",
            p.translation.vector.as_slice(),
            p.rotation.euler_angles()
        );
    }
    Ok(())
}
