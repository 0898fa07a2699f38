//! `bridge-trees` (rrt-connect): local trees rooted at bridge-test states
//! whose two ends differ in position only, grown from inside the gap and
//! grafted into the start or goal tree they meet. Fixture: a 0.1 m cube and a 1 cm
//! wall with a 0.13 m window (tests/urdf/cube_100.urdf,
//! tests/urdf/window_wall_130.urdf; uniform targets alone solve it on 6
//! of 8 seeds in 10 s, local trees on 8 of 8 in a median of 0.1 s).
//! Asserted: such bridge states are free and lie in the window's mouth,
//! where bridges with turned ends mostly lie beside the wall instead; with
//! local trees the planner passes the window, certified, free when
//! re-checked densely and independently, the same path for the same seed,
//! and the local trees are there and are grafted. `square-bridges`: about half such
//! bridges are square to the wall at 0.5, and with them the cube passes
//! problems/cube-window's window, only 15 % wider than itself. Shares out
//! of range, the setting on rrt, and square bridges without local trees
//! are refused.

use rrt_planner::planner::rrt_connect::RANGE_FRACTION;
use rrt_planner::planner::targets::{BRIDGE_SPREAD, bridge, translation_bridge};
use rrt_planner::problem::Problem;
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

/// How far apart the local trees' bridge ends may be at the default range.
fn local_spread(problem: &Problem) -> f64 {
    BRIDGE_SPREAD * RANGE_FRACTION * problem.space.extent()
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
    let (problem, mut checker) = (setup.problem(), setup.checker());
    let spread = local_spread(problem);
    let mut share = |sliding: bool| {
        let mut rng = support::rng(11);
        let (mut found, mut mouth) = (0, 0);
        for _ in 0..40_000 {
            let s = if sliding {
                translation_bridge(problem, &mut checker, &mut rng, spread, 0.0)
            } else {
                bridge(problem, &mut checker, &mut rng, spread)
            };
            if let Some(s) = s {
                assert!(checker.is_valid(&s), "a bridge state collides: {s:?}");
                found += 1;
                mouth += in_mouth(&s) as usize;
            }
        }
        assert!(found >= 10, "only {found} of 40,000 bridges found");
        mouth as f64 / found as f64
    };
    let (sliding, turned) = (share(true), share(false));
    assert!(
        sliding > 0.8 && sliding > 2.0 * turned,
        "in the window's mouth: {sliding:.3} of translation bridges, {turned:.3} of turned ones"
    );
}

/// Whether the cube is square to the wall: its rotation maps axes onto
/// axes.
fn square(s: &State) -> bool {
    let m = s.rotation.to_rotation_matrix();
    m.matrix()
        .iter()
        .all(|v| v.abs() < 1e-9 || (v.abs() - 1.0).abs() < 1e-9)
}

#[test]
fn square_bridges_are_square_to_the_wall() {
    let m = models();
    let setup = Setup::new(&m, options("rrt-connect", 0.1)).expect("consistent");
    let (problem, mut checker) = (setup.problem(), setup.checker());
    let spread = local_spread(problem);
    let mut rng = support::rng(5);
    let (mut found, mut squared, mut uniform_squared) = (0, 0, 0);
    for _ in 0..40_000 {
        if let Some(s) = translation_bridge(problem, &mut checker, &mut rng, spread, 0.5) {
            found += 1;
            squared += square(&s) as usize;
        }
        uniform_squared += square(&problem.space.sample(&mut rng)) as usize;
    }
    // Half the first ends are turned square, and a square first end makes
    // a square midpoint; random turns are never square.
    assert!(found >= 20, "only {found} of 40,000 bridges found");
    assert!(squared * 3 >= found, "{squared} of {found} square");
    assert_eq!(uniform_squared, 0);
}

#[test]
fn the_cube_passes_the_window_with_local_trees() {
    let m = models();
    let setup = Setup::new(&m, options("rrt-connect", 0.3)).expect("consistent");
    let (mut locals, mut grafted) = (0, 0);
    for seed in [1, 2, 3] {
        let sol = support::solves_certified(&m, &setup, seed, &format!("seed {seed}"));
        locals += sol.stats().local_trees;
        grafted += sol.stats().grafted;
    }
    assert!(locals > 0, "no local tree was rooted on any seed");
    assert!(grafted > 0, "no local tree was grafted on any seed");
}

/// problems/cube-window: the window only 15 % wider than the cube,
/// which must stay within a few degrees of face-on to pass. Without
/// square bridges 1 of 8 seeds solves in 10 s; with them 8 of 8.
#[test]
fn square_bridges_take_the_cube_through_a_window_15_percent_wider() {
    let m = Models::load(
        "problems/cube-window/cube.urdf".as_ref(),
        "problems/cube-window/wall.urdf".as_ref(),
        &[],
    )
    .expect("models load");
    let mut opts = options("rrt-connect", 0.3);
    opts.planner_params.insert("square-bridges".into(), 0.5);
    let setup = Setup::new(&m, opts).expect("consistent");
    for seed in [1, 2] {
        support::solves_certified(&m, &setup, seed, &format!("seed {seed}"));
    }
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
    // Square bridges shape the local trees' bridges: alone they are a
    // mistake, not a no-op.
    let mut opts = options("rrt-connect", 0.0);
    opts.planner_params.insert("square-bridges".into(), 0.5);
    let err = Setup::new(&m, opts).err().expect("refused");
    assert!(err.to_string().contains("square-bridges"), "{err}");
    let mut opts = options("rrt-connect", 0.1);
    opts.planner_params.insert("square-bridges".into(), 1.5);
    let err = Setup::new(&m, opts).err().expect("refused");
    assert!(err.to_string().contains("square-bridges"), "{err}");
    for bad in [-1.0, 0.5, f64::INFINITY] {
        let mut opts = options("rrt-connect", 0.1);
        opts.planner_params.insert("bridge-trees-after".into(), bad);
        let err = Setup::new(&m, opts).err().expect("refused");
        assert!(err.to_string().contains("bridge-trees-after"), "{err}");
    }
}
