//! The classic RRT (LaValle, 1998), as the seed study used it: sample, find
//! the nearest node, extend a bounded step towards the sample, keep it when
//! the edge is free; with goal bias; stop when a node reaches the goal.

use rand::Rng;

use super::targets::Targets;
use super::{
    Context, Entry, Outcome, Params, Planner, PlannerError, Stats, Tree, direct, escape, extend,
    join, meet, param, straight_out,
};

/// Registration: `rrt`, settings `range`, `goal-bias`, `axis-samples` and
/// `bridge-samples`.
pub const ENTRY: Entry = Entry {
    name: "rrt",
    about: "classic single-tree RRT with goal bias",
    params: &["range", "goal-bias", "axis-samples", "bridge-samples"],
    build: |p| Ok(Box::new(Rrt::from_params(p)?)),
};

/// Default goal bias: the probability of steering towards a goal sample.
pub const DEFAULT_GOAL_BIAS: f64 = 0.05;
/// Default range as a fraction of the space's extent (about 0.4 m on the
/// SM-465; a single tree gains from longer steps towards its goal bias).
pub const RANGE_FRACTION: f64 = 0.09;

/// RRT's own settings.
#[derive(Debug, Clone, PartialEq)]
pub struct Rrt {
    /// Longest extension in the state-space metric; `None`: scaled to the
    /// problem ([`RANGE_FRACTION`] of the space's extent).
    pub range: Option<f64>,
    /// Probability, in [0, 1], that an iteration steers towards a goal sample
    /// instead of a uniform one.
    pub goal_bias: f64,
    /// The mix of the targets that are not goal-biased: shares of the
    /// start turned about one axis
    /// ([`crate::space::StateSpace::sample_axis_turn`]) and of bridge-test
    /// states ([`super::targets`]); both 0 by default (uniform targets).
    pub targets: Targets,
}

impl Default for Rrt {
    fn default() -> Self {
        Rrt {
            range: None,
            goal_bias: DEFAULT_GOAL_BIAS,
            targets: Targets::default(),
        }
    }
}

impl Rrt {
    /// Settings from `range` (positive, finite), `goal-bias`,
    /// `axis-samples` and `bridge-samples` (in [0, 1]; the last two sum to
    /// at most 1), each defaulted when absent. Errs on a
    /// value out of range.
    pub fn from_params(p: &Params) -> Result<Self, PlannerError> {
        let positive = |v: f64| v.is_finite() && v > 0.0;
        Ok(Rrt {
            range: param(p, "rrt", "range", "positive and finite", positive)?,
            goal_bias: param(p, "rrt", "goal-bias", "between 0 and 1", |v| {
                (0.0..=1.0).contains(&v)
            })?
            .unwrap_or(DEFAULT_GOAL_BIAS),
            targets: Targets::from_params(p, "rrt")?,
        })
    }
}

impl Planner for Rrt {
    fn name(&self) -> &'static str {
        "rrt"
    }

    fn solve(&mut self, ctx: &mut Context<'_, '_>) -> Outcome {
        let problem = ctx.problem;
        let range = super::effective_range(&problem.space, self.range, RANGE_FRACTION);
        let checker = &mut *ctx.checker;
        let rng = &mut *ctx.rng;
        let mut tree = Tree::with_root(&problem.space, problem.start);
        let mut samples = Vec::new();
        let mut iterations = 0;
        let mut solution = None;
        // Straight out first, as RRT-Connect does; then the free ways out
        // are half the goal-biased targets.
        let mut ways = Vec::new();
        if problem.goal.is_region() {
            match straight_out(problem, checker, &mut tree, 0, range, &ctx.budget) {
                Ok(path) => solution = Some(path),
                Err(free) => ways = free,
            }
        } else if let Some(g) = problem.goal.target() {
            solution = direct(problem, checker, &mut tree, 0, &g);
        }
        let since = tree.len();
        if solution.is_none() {
            escape(problem, checker, &mut tree, 0, range, &ctx.budget);
        }
        // A pose goal in a tight spot (a peg to be put into a hole) is hit
        // by chance only: its straight escape branches, a second tree that
        // never grows, are half the goal-biased targets, and reaching any
        // of their nodes ends the search along the branch.
        let mut approach = None;
        if let Some(g) = problem.goal.target().filter(|_| solution.is_none()) {
            let mut t = Tree::with_root(&problem.space, g);
            escape(problem, checker, &mut t, 0, range, &ctx.budget);
            // Branch ends in sight of each other (out of the start's hole
            // and above the goal's, or the goal itself) are one edge.
            solution = meet(problem, checker, [&tree, &t], [since, 0]);
            approach = (t.len() > 1).then_some(t);
        }
        while solution.is_none() && !ctx.budget.exhausted(iterations, checker.counts.total()) {
            iterations += 1;
            if iterations % 256 == 0 {
                (ctx.progress)(iterations, tree.len());
            }
            let mut on_approach = None;
            let target = if rng.random::<f64>() < self.goal_bias {
                // Half the start's free ways out, half goal samples near a
                // random node (so they come near what the tree reaches).
                if !ways.is_empty() && rng.random::<bool>() {
                    ways[rng.random_range(0..ways.len())]
                } else if let Some(t) = approach.as_ref().filter(|_| rng.random::<bool>()) {
                    let k = rng.random_range(0..t.len());
                    on_approach = Some(k);
                    t.states[k]
                } else {
                    let near = tree.states[rng.random_range(0..tree.len())];
                    match problem.goal.sample(checker, rng, Some(&near), 1) {
                        Some(g) => g,
                        None => continue,
                    }
                }
            } else {
                self.targets
                    .draw(problem, checker, rng, &problem.start, range)
            };
            if ctx.record_samples {
                samples.push(target.centre);
            }
            let Some((near, _)) = tree.nearest(problem, &target) else {
                continue;
            };
            let Some((id, reached)) = extend(problem, checker, &mut tree, near, &target, range)
            else {
                continue;
            };
            if let (true, Some(k), Some(t)) = (reached, on_approach, &approach) {
                solution = Some(join(&tree, id, t, k));
                break;
            }
            if problem.is_goal(checker, &tree.states[id]) {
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
}
