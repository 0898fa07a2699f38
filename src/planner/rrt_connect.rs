//! RRT-Connect (Kuffner & LaValle, 2000): a tree from the start and one from
//! the goal; each round one tree EXTENDs towards a random sample and the
//! other CONNECTs (extends repeatedly) towards the new node. For a goal
//! region the goal tree has several roots, valid states sampled from it.

use rand::Rng;

use super::local::LocalTrees;
use super::targets::Targets;
use super::{
    Context, Entry, Outcome, Params, Planner, PlannerError, Stats, Tree, connect, direct, escape,
    extend, join, meet, param, probe_out, share, straight_out,
};
use crate::space::State;

/// Registration: `rrt-connect`, settings `range`, `axis-samples`,
/// `bridge-samples`, `bridge-trees`, `square-bridges` and
/// `bridge-trees-after` (rounds before local trees are sought; set by the
/// search mix, [`super::mix`], and by library callers; no flag).
pub const ENTRY: Entry = Entry {
    name: "rrt-connect",
    about: "bidirectional RRT with the CONNECT heuristic (the default)",
    params: &[
        "range",
        "axis-samples",
        "bridge-samples",
        "bridge-trees",
        "square-bridges",
        "bridge-trees-after",
    ],
    build: |p| Ok(Box::new(RrtConnect::from_params(p)?)),
};

/// Default range as a fraction of the space's extent (about 0.2 m on the
/// SM-465).
pub const RANGE_FRACTION: f64 = 0.045;

/// Goal roots kept at most (a region goal adds them as the search goes).
const MAX_GOAL_ROOTS: usize = 8;
/// Goal states drawn per new root (the nearest to the start is kept).
const ROOT_CANDIDATES: usize = 8;
/// Chance per round of adding another goal root while below the maximum.
const NEW_ROOT_CHANCE: f64 = 0.05;
/// Chance per round (region goals) of trying a random start-tree node's
/// straight ways out.
const WAY_OUT_PROBE_CHANCE: f64 = 0.05;
/// A tree with more than this many times the other's nodes stops taking
/// turns until the other catches up. Why: when one end sits in a confined
/// space (a part inside its case) and the other in the open, the open tree
/// grows at every turn while the confined one's extensions mostly stop at
/// a wall, and strict alternation then spends half the search filling the
/// open space. (Measured, 100 seeds, back to back: SM-465 planning median
/// -20 to -35 %, 90th percentile -15 to -47 % over several runs; always
/// extending the smaller tree did as well there but solved fewer
/// symmetric puzzles, twist-key 21 of 40 against 29.)
pub const BALANCE: f64 = 2.0;

/// RRT-Connect's own settings.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct RrtConnect {
    /// Longest extension in the state-space metric; `None`: scaled to the
    /// problem ([`RANGE_FRACTION`] of the space's extent).
    pub range: Option<f64>,
    /// The mix of random targets: shares of the extending tree's root
    /// turned about one axis
    /// ([`crate::space::StateSpace::sample_axis_turn`]) and of bridge-test
    /// states ([`super::targets`]); both 0 by default (uniform targets).
    pub targets: Targets,
    /// Chance per round, in [0, 1], of seeking a bridge-test state to root
    /// a local tree at ([`super::local`]); 0 by default (no local trees).
    pub bridge_trees: f64,
    /// Share, in [0, 1], of the local trees' bridge tries whose first end
    /// is turned square to a nearby obstacle
    /// ([`super::targets::translation_bridge`]); 0 by default.
    pub square_bridges: f64,
    /// Rounds before local trees are sought (0 by default): they cost a
    /// share of every round, which a search that solves early never needs.
    pub bridge_trees_after: u64,
}

impl RrtConnect {
    /// Settings from `range` (positive, finite; absent: scaled to the
    /// problem), `axis-samples` and `bridge-samples` (in [0, 1], summing to
    /// at most 1; absent: 0), `bridge-trees` and `square-bridges` (in
    /// [0, 1], the second only with the first; absent: 0) and
    /// `bridge-trees-after` (a whole number; absent: 0). Errs on a value
    /// out of range.
    pub fn from_params(p: &Params) -> Result<Self, PlannerError> {
        let s = RrtConnect {
            range: param(p, "rrt-connect", "range", "positive and finite", |v| {
                v.is_finite() && v > 0.0
            })?,
            targets: Targets::from_params(p, "rrt-connect")?,
            bridge_trees: share(p, "rrt-connect", "bridge-trees")?,
            square_bridges: share(p, "rrt-connect", "square-bridges")?,
            bridge_trees_after: param(
                p,
                "rrt-connect",
                "bridge-trees-after",
                "a whole number of rounds, 0 or more",
                |v| v >= 0.0 && v.fract() == 0.0 && v <= 1e15,
            )?
            .map_or(0, |v| v as u64),
        };
        if s.square_bridges > 0.0 && s.bridge_trees == 0.0 {
            return Err(PlannerError::BadParam {
                planner: "rrt-connect",
                param: "square-bridges",
                value: s.square_bridges,
                expected: "0 unless bridge-trees is above 0 (it shapes the local trees' bridges)",
            });
        }
        Ok(s)
    }
}

impl Planner for RrtConnect {
    fn name(&self) -> &'static str {
        "rrt-connect"
    }

    fn solve(&mut self, ctx: &mut Context<'_, '_>) -> Outcome {
        let problem = ctx.problem;
        let range = super::effective_range(&problem.space, self.range, RANGE_FRACTION);
        let checker = &mut *ctx.checker;
        let rng = &mut *ctx.rng;
        let budget = ctx.budget.clone();
        let mut trees = [
            Tree::with_root(&problem.space, problem.start),
            Tree::new(&problem.space),
        ];
        let mut locals = LocalTrees::new(
            self.bridge_trees,
            self.square_bridges,
            self.bridge_trees_after,
        );
        let mut roots = 0;
        let mut samples = Vec::new();
        let mut iterations = 0;
        let mut solution = None;
        let region = problem.goal.is_region();
        // A pose goal in straight sight of the start is one edge (a region
        // goal's straight ways out are tried with its first root, below).
        if let Some(g) = problem.goal.target() {
            solution = direct(problem, checker, &mut trees[0], 0, &g);
        }
        // Tree 0 grows from the start; `a` is the tree that extends this round.
        let mut a = 0;
        while solution.is_none() && !budget.exhausted(iterations, checker.counts.total()) {
            iterations += 1;
            if iterations % 256 == 0 {
                (ctx.progress)(iterations, trees[0].len() + trees[1].len());
            }
            if roots == 0
                || (region && roots < MAX_GOAL_ROOTS && rng.random::<f64>() < NEW_ROOT_CHANCE)
            {
                // Of a few valid goal states, root the one nearest the start:
                // for a region goal far roots only lengthen every CONNECT.
                let mut candidates: Vec<State> = (0..ROOT_CANDIDATES)
                    .filter_map(|_| problem.goal.sample(checker, rng, Some(&problem.start), 100))
                    .collect();
                // The start's straight ways out are tried first (a peg
                // lifted out of its hole: then that is the whole search),
                // and the free ones join the candidate roots. A random
                // sample finds them only by chance, and from anywhere else
                // the goal tree must thread the hole's fit (30 um for
                // mm-pin) to meet the start.
                if roots == 0 && region {
                    match straight_out(problem, checker, &mut trees[0], 0, range, &budget) {
                        Ok(path) => {
                            solution = Some(path);
                            break;
                        }
                        Err(free) => candidates.extend(free),
                    }
                }
                let best = candidates
                    .into_iter()
                    .map(|g| (problem.space.distance(&problem.start, &g), g))
                    .min_by(|a, b| a.0.total_cmp(&b.0));
                if let Some((_, g)) = best {
                    let id = trees[1].add(g, None, f64::NAN);
                    roots += 1;
                    // A start or goal in a hole gets straight branches to
                    // its mouth: the trees then meet in the open.
                    if roots == 1 {
                        let since = [trees[0].len(), trees[1].len()];
                        escape(problem, checker, &mut trees[0], 0, range, &budget);
                        escape(problem, checker, &mut trees[1], id, range, &budget);
                        solution = meet(problem, checker, [&trees[0], &trees[1]], since);
                        if solution.is_some() {
                            break;
                        }
                    }
                }
                if roots == 0 {
                    continue;
                }
            }
            // Now and then a start-tree node's own straight ways out: a
            // part slid along a tunnel to below its shaft leaves straight up
            // it, which random extensions thread only by chance.
            if region && trees[0].len() > 1 && rng.random::<f64>() < WAY_OUT_PROBE_CHANCE {
                let n = rng.random_range(1..trees[0].len());
                if let Some(path) = probe_out(problem, checker, &trees[0], n) {
                    solution = Some(path);
                    break;
                }
            }
            let root = trees[a].states.first().unwrap_or(&problem.start);
            let target = self.targets.draw(problem, checker, rng, root, range);
            if ctx.record_samples {
                samples.push(target.centre);
            }
            let Some((near, _)) = trees[a].nearest(problem, &target) else {
                continue;
            };
            if let Some((new, _)) = extend(problem, checker, &mut trees[a], near, &target, range) {
                let q = trees[a].states[new];
                let b = 1 - a;
                if let Some(other) = connect(problem, checker, &mut trees[b], &q, range, &budget) {
                    let (from_start, from_goal) = if a == 0 { (new, other) } else { (other, new) };
                    solution = Some(join(&trees[0], from_start, &trees[1], from_goal));
                    break;
                }
                // A start-tree node may already lie in the goal region.
                if a == 0 && region && problem.is_goal(checker, &q) {
                    solution = Some(trees[0].branch(new));
                    break;
                }
            }
            // A graft puts a local tree's nodes into a main tree, which the
            // next rounds' extensions and CONNECTs then use.
            locals.step(problem, checker, rng, &mut trees, &target, range, &budget);
            a = next_to_extend(a, trees[0].len(), trees[1].len());
        }
        let (local_trees, grafted) = locals.counts();
        Outcome {
            path: solution,
            stats: Stats {
                iterations,
                local_trees,
                grafted,
                ..Stats::default()
            },
            trees: trees.into_iter().chain(locals.trees()).collect(),
            samples,
        }
    }
}

/// Which tree extends next after tree `a` did: the other one, unless the
/// trees' sizes differ by more than [`BALANCE`] times.
fn next_to_extend(a: usize, n0: usize, n1: usize) -> usize {
    let (n0, n1) = (n0 as f64, n1 as f64);
    if n0 > BALANCE * n1 {
        1
    } else if n1 > BALANCE * n0 {
        0
    } else {
        1 - a
    }
}
