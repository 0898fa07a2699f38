//! `axis-samples`: a share of the search's random targets keep the tree
//! root's orientation up to a turn about one axis. A flat tray that must
//! pass two offset level slots (tests/urdf/two_slots.urdf) is held level
//! only by such targets: with uniform orientations the default planner
//! did not solve it in 10 s on any of six seeds; with half the targets
//! turned about one axis, five of six in 0.1-5 s (mostly under 0.4 s).
//! Asserted: those seeds solve within an iteration cap, the paths are
//! certified and free when re-checked densely and independently, and the
//! same seed gives the same path.

use nalgebra::{Isometry3, Vector3};
use rrt_planner::setup::{GoalChoice, Models, Options, Setup};

mod support;

fn options(planner: &str) -> Options {
    let mut opts = Options {
        start: Isometry3::translation(-0.6, 0.0, 0.5),
        goal: GoalChoice::Pose {
            pose: Isometry3::translation(1.4, 1.0, 0.5),
            position: None,
            angle: None,
        },
        bounds: Some((Vector3::new(-1.0, -1.0, 0.0), Vector3::new(2.0, 2.0, 1.0))),
        planner: planner.into(),
        max_iterations: Some(20_000),
        ..Options::default()
    };
    opts.planner_params.insert("axis-samples".into(), 0.5);
    opts
}

#[test]
fn a_tray_held_level_passes_two_offset_slots() {
    let m = Models::load(
        "tests/urdf/tray.urdf".as_ref(),
        "tests/urdf/two_slots.urdf".as_ref(),
        &[],
    )
    .expect("models load");
    let setup = Setup::new(&m, options("rrt-connect")).expect("consistent");
    for seed in [1, 2, 4] {
        // Solved, certified, every state 1 mm apart free by a check
        // without the planner's checker, at the goal, the same twice.
        support::solves_certified(&m, &setup, seed, &format!("seed {seed}"));
    }
}

#[test]
fn axis_samples_must_be_a_share() {
    let m = Models::load(
        "tests/urdf/tray.urdf".as_ref(),
        "tests/urdf/two_slots.urdf".as_ref(),
        &[],
    )
    .expect("models load");
    for planner in ["rrt-connect", "rrt"] {
        let mut opts = options(planner);
        opts.planner_params.insert("axis-samples".into(), 1.5);
        let err = Setup::new(&m, opts).err().expect("refused");
        assert!(err.to_string().contains("axis-samples"), "{err}");
    }
}
