//! The classic RRT (LaValle, 1998), as the seed study used it: sample, find
//! the nearest node, extend a bounded step towards the sample, keep it when
//! the edge is free; with goal bias; stop when a node reaches the goal.

use std::time::Instant;

use rand::Rng;

use super::{Outcome, Progress, Settings, Stats, Tree, extend, out_of_budget};
use crate::problem::Problem;
use crate::validity::Checker;

pub(crate) fn solve<R: Rng>(
    problem: &Problem,
    checker: &mut Checker<'_>,
    settings: &Settings,
    rng: &mut R,
    started: Instant,
    progress: Progress<'_>,
) -> Outcome {
    let mut tree = Tree::with_root(problem.start);
    let mut samples = Vec::new();
    let mut iterations = 0;
    let mut solution = None;
    while !out_of_budget(settings, started, iterations) {
        iterations += 1;
        if iterations % 256 == 0 {
            progress(iterations, tree.len());
        }
        let target = if rng.random::<f64>() < settings.goal_bias {
            match problem.goal.sample(checker, rng, None, 1) {
                Some(g) => g,
                None => continue,
            }
        } else {
            problem.space.sample(rng)
        };
        if settings.record_samples {
            samples.push(target.centre);
        }
        let (near, _) = tree.nearest(problem, &target);
        if let Some((id, _)) = extend(problem, checker, &mut tree, near, &target, settings.range)
            && problem.is_goal(checker, &tree.states[id])
        {
            solution = Some(tree.branch(id));
            break;
        }
    }
    Outcome {
        path: solution,
        stats: Stats {
            iterations,
            ..Stats::default()
        },
        trees: vec![tree],
        samples,
    }
}
