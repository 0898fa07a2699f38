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

use nalgebra::{Isometry3, Vector3};
use rrt_planner::path;
use rrt_planner::planner::Params;
use rrt_planner::setup::{Edges, GoalChoice, Models, Options, Setup};

const SEED: u64 = 1;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let models = Models::load(
        "tests/urdf/point.urdf".as_ref(),
        "tests/urdf/room.urdf".as_ref(),
        &[],
    )?;
    let options = Options {
        start: Isometry3::translation(0.0, 0.0, 0.0),
        goal: GoalChoice::Pose {
            pose: Isometry3::translation(5.0, 5.0, 5.0),
            position: Some(0.01),
            angle: None,
        },
        bounds: Some((Vector3::zeros(), Vector3::repeat(5.0))),
        dof: "x,y,z".parse()?,
        planner: "rrt".into(),
        planner_params: Params::from([("range".into(), 0.5), ("goal-bias".into(), 0.05)]),
        edges: Edges::Certified { floor: None },
        time_limit: 1.0,
        shortcuts: 0,
        ..Options::default()
    };
    let setup = Setup::new(&models, options)?;
    let problem = setup.problem();
    let solution = setup.solve(SEED, &mut |_, _| {})?;
    let outcome = &solution.outcome;
    println!(
        "rrt, seed {SEED}: tree of {} nodes after {} iterations, {:.2} ms",
        outcome.trees[0].len(),
        outcome.stats.iterations,
        outcome.stats.seconds * 1e3
    );
    let Some(path) = &outcome.path else {
        println!("no path found");
        return Ok(());
    };
    assert!(solution.verified, "every edge is certified");
    let length = path::length(&problem.space, path);
    println!(
        "path: {} waypoints, {:.3} m (straight line {:.3} m)",
        path.len(),
        length.centre_m,
        (Vector3::repeat(5.0) - Vector3::zeros()).norm()
    );
    for s in path {
        // For the point, the part's centre is the root link's position.
        let p = problem.space.root_pose(s).translation.vector;
        println!("  ({:.3}, {:.3}, {:.3})", p.x, p.y, p.z);
    }
    Ok(())
}
