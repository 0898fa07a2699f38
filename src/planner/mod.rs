//! Planners: they see only the problem (state space, start, goal) and the
//! checker (state validity, edge validation).

pub mod nn;
pub mod rrt;
pub mod rrt_connect;

use std::time::{Duration, Instant};

use nalgebra::Vector3;
use rand::Rng;

use crate::problem::Problem;
use crate::space::State;
use crate::validity::{Checker, EdgeCheck, QueryCounts};
use nn::NearestIndex;

/// Which planner to run.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum, serde::Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum PlannerKind {
    /// Classic single-tree RRT with goal bias.
    Rrt,
    /// Bidirectional RRT with the CONNECT heuristic.
    RrtConnect,
}

impl PlannerKind {
    /// Extension step that benchmarked best on the SM-465 problem: RRT's
    /// single tree gains from longer steps towards its goal bias.
    pub fn default_range(self) -> f64 {
        match self {
            PlannerKind::Rrt => 0.4,
            PlannerKind::RrtConnect => 0.2,
        }
    }

    pub fn name(self) -> &'static str {
        match self {
            PlannerKind::Rrt => "rrt",
            PlannerKind::RrtConnect => "rrt-connect",
        }
    }
}

/// Search settings shared by the planners.
#[derive(Debug, Clone)]
pub struct Settings {
    /// Longest single extension, in the state-space metric (metres).
    pub range: f64,
    /// Probability of steering towards the goal (RRT).
    pub goal_bias: f64,
    pub time_limit: Duration,
    pub max_iterations: u64,
    /// Keep every random sample's centre (for pictures); off by default.
    pub record_samples: bool,
}

impl Default for Settings {
    fn default() -> Self {
        Settings {
            range: 0.2,
            goal_bias: 0.05,
            time_limit: Duration::from_secs(10),
            max_iterations: u64::MAX,
            record_samples: false,
        }
    }
}

/// One search tree.
#[derive(Debug, Clone, Default)]
pub struct Tree {
    pub states: Vec<State>,
    pub parents: Vec<Option<usize>>,
    /// Lower bound on each node's clearance, from the edge that made it
    /// (NaN: unknown).
    pub clearance: Vec<f64>,
    index: NearestIndex,
}

impl Tree {
    pub fn with_root(root: State) -> Self {
        let mut t = Tree::default();
        t.add(root, None, f64::NAN);
        t
    }

    pub fn add(&mut self, s: State, parent: Option<usize>, clearance: f64) -> usize {
        self.states.push(s);
        self.parents.push(parent);
        self.clearance.push(clearance);
        self.index.insert(&self.states);
        self.states.len() - 1
    }

    pub fn len(&self) -> usize {
        self.states.len()
    }

    pub fn is_empty(&self) -> bool {
        self.states.is_empty()
    }

    pub fn nearest(&self, problem: &Problem, q: &State) -> (usize, f64) {
        self.index.nearest(&problem.space, &self.states, q)
    }

    /// States from the root to `id`.
    pub fn branch(&self, mut id: usize) -> Vec<State> {
        let mut out = vec![self.states[id]];
        while let Some(p) = self.parents[id] {
            out.push(self.states[p]);
            id = p;
        }
        out.reverse();
        out
    }
}

/// Search statistics, reported in the summary.
#[derive(Debug, Clone, Default, serde::Serialize)]
pub struct Stats {
    pub iterations: u64,
    pub tree_sizes: Vec<usize>,
    pub queries: QueryCounts,
    pub seconds: f64,
}

/// What a planner returns.
#[derive(Debug, Clone)]
pub struct Outcome {
    /// Start first, last state in the goal; `None` when unsolved.
    pub path: Option<Vec<State>>,
    pub stats: Stats,
    /// The trees (RRT: one; RRT-Connect: start tree first).
    pub trees: Vec<Tree>,
    /// Centres of the random samples, when recorded.
    pub samples: Vec<Vector3<f64>>,
}

/// Called now and then with (iterations, total nodes).
pub type Progress<'p> = &'p mut dyn FnMut(u64, usize);

/// Runs one planner on a problem.
pub fn plan<R: Rng>(
    kind: PlannerKind,
    problem: &Problem,
    checker: &mut Checker<'_>,
    settings: &Settings,
    rng: &mut R,
    progress: Progress<'_>,
) -> Outcome {
    let started = Instant::now();
    let mut outcome = match kind {
        PlannerKind::Rrt => rrt::solve(problem, checker, settings, rng, started, progress),
        PlannerKind::RrtConnect => {
            rrt_connect::solve(problem, checker, settings, rng, started, progress)
        }
    };
    outcome.stats.seconds = started.elapsed().as_secs_f64();
    outcome.stats.queries = checker.counts;
    outcome.stats.tree_sizes = outcome.trees.iter().map(Tree::len).collect();
    outcome
}

/// Extends `tree` from its node `from` towards `target` by at most `range`;
/// returns the new node's id, and whether it reached the (steered) target.
/// With certified edges a blocked extension keeps its proven prefix.
pub(crate) fn extend(
    problem: &Problem,
    checker: &mut Checker<'_>,
    tree: &mut Tree,
    from: usize,
    target: &State,
    range: f64,
) -> Option<(usize, bool)> {
    let a = tree.states[from];
    let b = problem.space.steer(&a, target, range);
    let reached = b == *target;
    let report = checker.check_edge_from(&a, tree.clearance[from], &b);
    match report.check {
        EdgeCheck::Free => Some((tree.add(b, Some(from), report.end_clearance), reached)),
        EdgeCheck::Prefix(t) => {
            let s = problem.space.interpolate(&a, &b, t);
            // A sliver of progress only clutters the tree.
            (problem.space.distance(&a, &s) > range * 1e-3)
                .then(|| (tree.add(s, Some(from), report.end_clearance), false))
        }
        EdgeCheck::Blocked => None,
    }
}

pub(crate) fn out_of_budget(settings: &Settings, started: Instant, iterations: u64) -> bool {
    iterations >= settings.max_iterations || started.elapsed() >= settings.time_limit
}
