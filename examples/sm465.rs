//! The SM-465 extraction through the library pipeline: load, plan, verify.
//!
//! cargo run --release --example sm465

use rrt_planner::setup::{Models, Options, Setup};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let models = Models::load(
        "urdf/mainshaft.urdf".as_ref(),
        "urdf/case.urdf".as_ref(),
        &[],
    )?;
    // Defaults: start as installed, goal `extracted`, RRT-Connect,
    // certified edges, bounds the world's box grown by the part's length.
    let setup = Setup::new(&models, Options::default())?;
    let solution = setup.solve(1, &mut |_, _| {})?;
    let Some(path) = &solution.simplified else {
        println!("no path after {} iterations", solution.stats().iterations);
        return Ok(());
    };
    assert!(solution.verified, "every edge is certified");
    let space = &setup.problem().space;
    let length = rrt_planner::path::length(space, path);
    println!(
        "solved in {:.1} ms, {} waypoints, centre travel {:.3} m, rotation {:.3} rad, {} distance queries",
        solution.planning_seconds * 1e3,
        path.len(),
        length.centre_m,
        length.rotation_rad,
        solution.stats().queries.distance
    );
    for s in path {
        let p = space.root_pose(s);
        println!(
            "  {:.4?} {:.4?}",
            p.translation.vector.as_slice(),
            p.rotation.euler_angles()
        );
    }
    Ok(())
}
