//! One conformance test run for every registered planner (as OMPL's planner
//! tests do): each solves easy problems of both goal kinds with paths that
//! begin at the start, end in the goal and are free when re-checked
//! densely and independently; each stops at its iteration cap and at its
//! deadline; each is deterministic for a seed and keeps locked axes locked.

use nalgebra::{Isometry3, Vector3};
use rrt_planner::planner::registry;
use rrt_planner::setup::{GoalChoice, Models, Options, Setup, Solution};
use rrt_planner::space::State;

mod support;

fn models(robot: &str, world: &str) -> Models {
    Models::load(robot.as_ref(), world.as_ref(), &[]).expect("models load")
}

fn room() -> Models {
    models("tests/urdf/small_box.urdf", "tests/urdf/room.urdf")
}

fn corner_to_corner(planner: &str) -> Options {
    Options {
        start: Isometry3::translation(0.5, 0.5, 0.5),
        goal: GoalChoice::Pose {
            pose: Isometry3::translation(4.5, 4.5, 4.5),
            position: None,
            angle: None,
        },
        bounds: Some((Vector3::repeat(0.0), Vector3::repeat(5.0))),
        planner: planner.into(),
        max_iterations: Some(200_000),
        ..Options::default()
    }
}

fn assert_free(m: &Models, setup: &Setup<'_>, path: &[State], label: &str) {
    support::assert_densely_free(m, &setup.problem().space, path, label);
}

fn solve(setup: &Setup<'_>, seed: u64) -> Solution {
    setup.solve(seed, &mut |_, _| {}).expect("runs")
}

fn check_solution(m: &Models, setup: &Setup<'_>, sol: &Solution, label: &str) {
    let path = sol
        .simplified
        .as_ref()
        .unwrap_or_else(|| panic!("{label}: no path"));
    assert!(sol.verified, "{label}: not certified");
    assert_eq!(
        path[0],
        setup.problem().start,
        "{label}: not from the start"
    );
    let mut checker = setup.checker();
    let last = path.last().expect("states");
    assert!(
        setup.problem().is_goal(&mut checker, last),
        "{label}: does not end in the goal"
    );
    assert_free(m, setup, path, label);
    assert_free(m, setup, sol.outcome.path.as_ref().unwrap(), label);
}

#[test]
fn every_planner_solves_a_pose_goal_in_an_empty_room() {
    let m = room();
    for entry in registry() {
        let setup = Setup::new(&m, corner_to_corner(entry.name)).expect("consistent");
        for seed in [1, 2] {
            let sol = solve(&setup, seed);
            check_solution(&m, &setup, &sol, &format!("{} seed {seed}", entry.name));
        }
    }
}

#[test]
fn every_planner_extracts_the_mainshaft() {
    let m = models("urdf/mainshaft.urdf", "urdf/case.urdf");
    for entry in registry() {
        let opts = Options {
            planner: entry.name.into(),
            max_iterations: Some(500_000),
            ..Options::default()
        };
        let setup = Setup::new(&m, opts).expect("consistent");
        let sol = solve(&setup, 1);
        check_solution(&m, &setup, &sol, &format!("{} sm465", entry.name));
    }
}

#[test]
fn every_planner_stops_at_its_iteration_cap_and_its_deadline() {
    let m = models("urdf/mainshaft.urdf", "tests/urdf/closed_box.urdf");
    for entry in registry() {
        let capped = Options {
            planner: entry.name.into(),
            max_iterations: Some(500),
            ..Options::default()
        };
        let setup = Setup::new(&m, capped).expect("consistent");
        let sol = solve(&setup, 1);
        assert!(sol.outcome.path.is_none(), "{}: escaped", entry.name);
        assert_eq!(sol.stats().iterations, 500, "{}", entry.name);
        // Without a cap, the deadline ends the search (a hang would fail
        // the suite; the time is not asserted).
        let timed = Options {
            planner: entry.name.into(),
            time_limit: 0.3,
            ..Options::default()
        };
        let setup = Setup::new(&m, timed).expect("consistent");
        let sol = solve(&setup, 1);
        assert!(sol.outcome.path.is_none() && sol.stats().iterations > 0);
    }
}

#[test]
fn every_planner_is_deterministic_for_a_seed() {
    let m = models("urdf/mainshaft.urdf", "urdf/case.urdf");
    for entry in registry() {
        let opts = Options {
            planner: entry.name.into(),
            max_iterations: Some(500_000),
            ..Options::default()
        };
        let setup = Setup::new(&m, opts).expect("consistent");
        let (a, b, c) = (solve(&setup, 5), solve(&setup, 5), solve(&setup, 6));
        assert_eq!(
            a.outcome.path, b.outcome.path,
            "{}: seed 5 twice",
            entry.name
        );
        assert_eq!(a.dense, b.dense, "{}: seed 5 twice differs", entry.name);
        assert_ne!(
            a.outcome.path, c.outcome.path,
            "{}: seeds 5, 6 agree",
            entry.name
        );
    }
}

/// Several searches per run: the path is the same on one thread or many
/// (so on any machine), and it is the search's that solved with the fewest
/// queries, so never one that took more than a lone search with the same
/// seed.
#[test]
fn every_planner_races_searches_to_the_same_path_on_any_number_of_threads() {
    let m = models("urdf/mainshaft.urdf", "urdf/case.urdf");
    for entry in registry() {
        let with = |searches, threads| {
            let opts = Options {
                planner: entry.name.into(),
                max_iterations: Some(500_000),
                searches,
                threads,
                ..Options::default()
            };
            Setup::new(&m, opts).expect("consistent")
        };
        let mut winners = Vec::new();
        for seed in [5, 6, 7] {
            let alone = solve(&with(1, None), seed);
            let one = solve(&with(3, Some(1)), seed);
            let many = solve(&with(3, Some(3)), seed);
            let label = format!("{} seed {seed}", entry.name);
            check_solution(&m, &with(3, Some(3)), &many, &label);
            assert_eq!(one.outcome.path, many.outcome.path, "{label}: threads");
            assert_eq!(one.dense, many.dense, "{label}: threads");
            assert_eq!(one.searches.winner, many.searches.winner, "{label}");
            assert!(
                many.stats().queries.total() <= alone.stats().queries.total(),
                "{label}: {} queries raced, {} alone",
                many.stats().queries.total(),
                alone.stats().queries.total()
            );
            if many.searches.winner == 0 {
                assert_eq!(many.outcome.path, alone.outcome.path, "{label}");
            }
            winners.push(many.searches.winner);
        }
        // Not every seed's winner is the first search (else the race would
        // not be tested).
        assert!(
            winners.iter().any(|&w| w > 0),
            "{}: {winners:?}",
            entry.name
        );
    }
}

#[test]
fn every_planner_keeps_locked_axes_locked() {
    let m = room();
    for entry in registry() {
        let opts = Options {
            start: Isometry3::translation(0.5, 0.5, 2.0),
            goal: GoalChoice::Pose {
                pose: Isometry3::translation(4.5, 4.5, 2.0),
                position: None,
                angle: None,
            },
            dof: "x,y,yaw".parse().expect("dof"),
            ..corner_to_corner(entry.name)
        };
        let setup = Setup::new(&m, opts).expect("consistent");
        let sol = solve(&setup, 3);
        check_solution(&m, &setup, &sol, entry.name);
        for s in &sol.dense {
            assert!((s.centre.z - 2.0).abs() < 1e-12, "{}: z moved", entry.name);
            let up = s.rotation * Vector3::z();
            assert!((up - Vector3::z()).norm() < 1e-9, "{}: tilted", entry.name);
        }
    }
}
