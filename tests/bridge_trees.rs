//! `bridge-trees` (rrt-connect): local trees rooted at bridge-test states
//! whose two ends differ in position only, grown from inside the gap and
//! linked to the start and goal trees. Fixture: a 0.1 m cube and a 1 cm
//! wall with a 0.13 m window (tests/urdf/cube_100.urdf,
//! tests/urdf/window_wall_130.urdf; uniform targets alone solve it on 6
//! of 8 seeds in 10 s, local trees on 8 of 8 in a median of 0.1 s).
//! Asserted: such bridge states are free and lie in the window's mouth,
//! where bridges with turned ends mostly lie beside the wall instead; with
//! local trees the planner passes the window, certified, free when
//! re-checked densely and independently, the same path for the same seed,
//! and the local trees are there; shares out of range, and the setting on
//! rrt, are refused.

use rrt_planner::planner::targets::{BRIDGE_SPREAD, bridge, translation_bridge};
use rrt_planner::setup::{Models, Options, Setup};
use rrt_planner::space::State;

mod support;

fn models() -> Models {
    support::cube_and_wall("tests/urdf/window_wall_130.urdf")
}

fn options(planner: &str, share: f64) -> Options {
    let mut opts = support::through_the_window(planner);
    opts.planner_params.insert("bridge-trees".into(), share);
    opts
}

/// In the window's mouth: the cube's centre within its half-diagonal
/// (87 mm) of the wall and within the window's square (0.13 m).
fn in_mouth(s: &State) -> bool {
    s.centre.x.abs() < 0.0866 + 0.005 && s.centre.y.abs() < 0.065 && s.centre.z.abs() < 0.065
}

#[test]
fn translation_bridges_lie_in_the_window_where_turned_ones_do_not() {
    let m = models();
    let setup = Setup::new(&m, options("rrt-connect", 0.1)).expect("consistent");
    let problem = setup.problem();
    let mut checker = setup.checker();
    let spread = BRIDGE_SPREAD * 0.045 * problem.space.extent();
    let mut share = |sliding: bool| {
        let mut rng = support::rng(11);
        let (mut found, mut mouth) = (0, 0);
        for _ in 0..8000 {
            let s = if sliding {
                translation_bridge(problem, &mut checker, &mut rng, spread)
            } else {
                bridge(problem, &mut checker, &mut rng, spread)
            };
            if let Some(s) = s {
                assert!(checker.is_valid(&s), "a bridge state collides: {s:?}");
                found += 1;
                mouth += in_mouth(&s) as usize;
            }
        }
        assert!(found >= 10, "only {found} of 8000 bridges found");
        mouth as f64 / found as f64
    };
    let (sliding, turned) = (share(true), share(false));
    assert!(
        sliding > 0.8 && sliding > 2.0 * turned,
        "in the window's mouth: {sliding:.3} of translation bridges, {turned:.3} of turned ones"
    );
}

#[test]
fn the_cube_passes_the_window_with_local_trees() {
    let m = models();
    let setup = Setup::new(&m, options("rrt-connect", 0.3)).expect("consistent");
    let space = &setup.problem().space;
    let mut locals = 0;
    for seed in [1, 2, 3] {
        let what = format!("seed {seed}");
        let sol = setup.solve(seed, &mut |_, _| {}).expect("runs");
        let path = sol
            .simplified
            .as_ref()
            .unwrap_or_else(|| panic!("{what}: not solved"));
        assert!(sol.verified, "{what}: not certified");
        support::assert_densely_free(&m, space, path, &what);
        let last = path.last().expect("states");
        assert!(
            setup.problem().is_goal(&mut setup.checker(), last),
            "{what}: not at the goal"
        );
        locals += sol.outcome.trees.len().saturating_sub(2);
        let again = setup.solve(seed, &mut |_, _| {}).expect("runs");
        assert_eq!(again.simplified, sol.simplified, "{what} twice");
    }
    assert!(locals > 0, "no local tree was rooted on any seed");
}

#[test]
fn bridge_trees_must_be_a_share_and_rrt_connects() {
    let m = models();
    for bad in [1.5, -0.1, f64::NAN] {
        let err = Setup::new(&m, options("rrt-connect", bad))
            .err()
            .expect("refused");
        assert!(err.to_string().contains("bridge-trees"), "{err}");
    }
    let err = Setup::new(&m, options("rrt", 0.1)).err().expect("refused");
    assert!(err.to_string().contains("bridge-trees"), "{err}");
}
