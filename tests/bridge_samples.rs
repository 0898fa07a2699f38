//! `bridge-samples`: a share of the search's random targets come from the
//! bridge test (the free midpoint of two nearby colliding states), so they
//! fall in the gaps between obstacles, where narrow passages are. Fixture:
//! a 0.1 m cube that must pass a 0.16 m window in a wall
//! (tests/urdf/cube_100.urdf, tests/urdf/window_wall.urdf).
//! Asserted: bridge states are free and crowd the wall as uniform free
//! states do not; with them the planners pass the window within an
//! iteration cap, certified, free when re-checked densely and
//! independently, the same path for the same seed; out-of-range shares
//! are refused.

use rrt_planner::planner::targets::{BRIDGE_SPREAD, bridge};
use rrt_planner::setup::{Models, Options, Setup};

mod support;

fn models() -> Models {
    support::cube_and_wall("tests/urdf/window_wall.urdf")
}

fn options(planner: &str, share: f64) -> Options {
    let mut opts = support::through_the_window(planner);
    if share > 0.0 {
        opts.planner_params.insert("bridge-samples".into(), share);
    }
    opts
}

const ITERATIONS: u64 = 50_000; // support::through_the_window's cap

#[test]
fn bridge_states_are_free_and_crowd_the_wall() {
    let m = models();
    let setup = Setup::new(&m, options("rrt-connect", 0.3)).expect("consistent");
    let problem = setup.problem();
    let space = &problem.space;
    let mut checker = setup.checker();
    let mut rng = support::rng(7);
    // Within 0.1 m of the wall's mid-plane, where a cube (half-diagonal
    // 87 mm) touching the wall is: a fifth of the bounds along x, fewer of
    // the free states (most of those near the wall collide).
    let near_wall = |s: &rrt_planner::space::State| s.centre.x.abs() < 0.1;
    let spread = BRIDGE_SPREAD * 0.045 * space.extent();
    let (mut found, mut near) = (0, 0);
    for _ in 0..3000 {
        if let Some(s) = bridge(problem, &mut checker, &mut rng, spread) {
            assert!(checker.is_valid(&s), "a bridge state collides: {s:?}");
            found += 1;
            near += near_wall(&s) as usize;
        }
    }
    let (mut free, mut free_near) = (0, 0);
    while free < 2000 {
        let s = space.sample(&mut rng);
        if checker.is_valid(&s) {
            free += 1;
            free_near += near_wall(&s) as usize;
        }
    }
    // Few: a wall is a convex obstacle but for its window, and the
    // midpoint of two states that both touch a convex obstacle mostly
    // touches it too.
    assert!(found >= 15, "only {found} of 3000 bridges found");
    let (bridged, uniform) = (near as f64 / found as f64, free_near as f64 / free as f64);
    assert!(
        bridged > 0.9 && bridged > 3.0 * uniform,
        "bridge states near the wall {bridged:.3}, uniform free states {uniform:.3}"
    );
}

#[test]
fn the_cube_passes_the_window_with_bridge_targets() {
    let m = models();
    for planner in ["rrt-connect", "rrt"] {
        let setup = Setup::new(&m, options(planner, 0.3)).expect("consistent");
        for seed in [1, 2, 3] {
            let what = format!("{planner} seed {seed} ({ITERATIONS} iterations)");
            support::solves_certified(&m, &setup, seed, &what);
        }
    }
}

#[test]
fn bridge_samples_must_be_a_share_beside_axis_samples() {
    let m = models();
    for planner in ["rrt-connect", "rrt"] {
        for (bridge, axis) in [(1.5, 0.0), (-0.1, 0.0), (0.6, 0.5)] {
            let mut opts = options(planner, bridge);
            opts.planner_params.insert("bridge-samples".into(), bridge);
            opts.planner_params.insert("axis-samples".into(), axis);
            let err = Setup::new(&m, opts).err().expect("refused");
            assert!(err.to_string().contains("bridge-samples"), "{err}");
        }
        let mut opts = options(planner, 0.5);
        opts.planner_params.insert("axis-samples".into(), 0.5);
        assert!(Setup::new(&m, opts).is_ok(), "{planner}: 0.5 + 0.5 refused");
    }
}
