//! The shortest straight ways out of a region goal: each shift along an
//! axis lands in the goal, and a shade less does not (so the closed form
//! the extracted goal uses is both sufficient and minimal).

use nalgebra::Isometry3;
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use rrt_planner::goal::{ExtractedGoal, Goal, ways_out};
use rrt_planner::setup::{GoalChoice, Models, Options, Setup};
use rrt_planner::space::State;

#[test]
fn ways_out_of_the_case_are_just_long_enough() {
    let models = Models::load(
        "urdf/mainshaft.urdf".as_ref(),
        "urdf/case.urdf".as_ref(),
        &[],
    )
    .expect("models load");
    let options = Options {
        start: Isometry3::identity(),
        goal: GoalChoice::Extracted { margin: Some(0.01) },
        ..Options::default()
    };
    let setup = Setup::new(&models, options).expect("problem is consistent");
    let mut checker = setup.checker();
    let space = setup.problem().space.clone();
    let goal = ExtractedGoal { margin: 0.01 };
    let mut rng = ChaCha8Rng::seed_from_u64(3);
    let mut seen = 0;
    for _ in 0..300 {
        let p = space.sample(&mut rng);
        if goal.is_satisfied(&mut checker, &p) {
            continue;
        }
        for (shift, g) in ways_out(&mut checker, &goal, &p) {
            seen += 1;
            assert!(
                goal.is_satisfied(&mut checker, &g),
                "shift {shift} lands outside the goal"
            );
            let d = g.centre - p.centre;
            assert!((d.norm() - shift).abs() < 1e-12 && g.rotation == p.rotation);
            let short = State {
                centre: p.centre + d * (1.0 - 1e-6),
                ..p
            };
            assert!(
                !goal.is_satisfied(&mut checker, &short),
                "shift {shift} is longer than needed"
            );
        }
    }
    assert!(seen > 100, "only {seen} ways out found");
}
