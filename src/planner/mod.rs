//! Planners: they see only the problem (state space, start, goal) and the
//! checker (state validity, edge validation), through the [`Planner`] trait.

pub mod nn;
pub mod rrt;
pub mod rrt_connect;

use crate::geometry::show;
use std::collections::BTreeMap;
use std::time::Instant;

use nalgebra::Vector3;
use rand::RngCore;
use thiserror::Error;

use crate::problem::Problem;
use crate::space::State;
use crate::validity::{Checker, EdgeCheck, QueryCounts};
use nn::NearestIndex;

/// A planner: it sees only the problem (state space, start, goal), the
/// checker (state validity, edge validation), a random stream and a budget.
/// Adding one means a file implementing this trait and an entry in
/// [`registry`].
pub trait Planner: Send {
    /// The name it is registered under.
    fn name(&self) -> &'static str;
    /// Searches until solved or out of budget.
    fn solve(&mut self, ctx: &mut Context<'_, '_>) -> Outcome;
}

/// What a planner works with during one search.
pub struct Context<'a, 'c> {
    pub problem: &'a Problem,
    pub checker: &'a mut Checker<'c>,
    pub rng: &'a mut dyn RngCore,
    pub budget: Budget,
    /// Keep every random sample's centre (for pictures).
    pub record_samples: bool,
    /// Called now and then with (iterations, total nodes).
    pub progress: Progress<'a>,
}

/// When a search must stop: a deadline and an iteration cap.
#[derive(Debug, Clone, Copy)]
pub struct Budget {
    pub deadline: Instant,
    pub max_iterations: u64,
}

impl Budget {
    pub fn exhausted(&self, iterations: u64) -> bool {
        iterations >= self.max_iterations || Instant::now() >= self.deadline
    }

    /// Past the deadline (for inner loops that count no iterations).
    pub fn expired(&self) -> bool {
        Instant::now() >= self.deadline
    }
}

/// Named numeric settings handed to a planner's constructor (`range`,
/// `goal-bias`, ...); each planner says which it takes.
pub type Params = BTreeMap<String, f64>;

/// A registered planner.
pub struct Entry {
    pub name: &'static str,
    pub about: &'static str,
    /// The parameters it accepts.
    pub params: &'static [&'static str],
    pub build: fn(&Params) -> Result<Box<dyn Planner>, PlannerError>,
}

/// Every planner, by name; the first is the default.
pub fn registry() -> &'static [Entry] {
    &[rrt_connect::ENTRY, rrt::ENTRY]
}

/// Builds the planner registered as `name`, checking its parameters.
pub fn create(name: &str, params: &Params) -> Result<Box<dyn Planner>, PlannerError> {
    let entry =
        registry()
            .iter()
            .find(|e| e.name == name)
            .ok_or_else(|| PlannerError::Unknown {
                name: name.into(),
                known: registry()
                    .iter()
                    .map(|e| e.name)
                    .collect::<Vec<_>>()
                    .join(", "),
            })?;
    if let Some(p) = params.keys().find(|p| !entry.params.contains(&p.as_str())) {
        return Err(PlannerError::UnknownParam {
            planner: entry.name,
            param: p.clone(),
            accepted: entry.params.join(", "),
        });
    }
    (entry.build)(params)
}

/// Problems with a planner's name or settings.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum PlannerError {
    #[error("unknown planner '{name}' (planners: {known})")]
    Unknown { name: String, known: String },
    #[error("planner {planner} has no setting '{param}' (it takes: {accepted})")]
    UnknownParam {
        planner: &'static str,
        param: String,
        accepted: String,
    },
    #[error("planner {planner}: {param} = {} must be {expected}", show(*.value))]
    BadParam {
        planner: &'static str,
        param: &'static str,
        value: f64,
        expected: &'static str,
    },
}

/// Reads an optional parameter, checking it with `ok`.
pub(crate) fn param(
    params: &Params,
    planner: &'static str,
    name: &'static str,
    expected: &'static str,
    ok: impl Fn(f64) -> bool,
) -> Result<Option<f64>, PlannerError> {
    match params.get(name) {
        None => Ok(None),
        Some(&v) if ok(v) => Ok(Some(v)),
        Some(&v) => Err(PlannerError::BadParam {
            planner,
            param: name,
            value: v,
            expected,
        }),
    }
}

/// The extension step: the given range, or by default a fraction of the
/// space's extent (its largest distance, see
/// [`crate::space::StateSpace::extent`]), in the spirit of OMPL's 0.2 of
/// the maximum extent; ours are smaller because long certified edges
/// stall near contact. A range beyond the extent means the extent.
pub(crate) fn effective_range(
    space: &crate::space::StateSpace,
    range: Option<f64>,
    fraction: f64,
) -> f64 {
    let extent = space.extent();
    range.unwrap_or(extent * fraction).min(extent)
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

pub type Progress<'p> = &'p mut dyn FnMut(u64, usize);

/// Runs a planner and fills in the statistics every planner reports.
pub fn run(planner: &mut dyn Planner, ctx: &mut Context<'_, '_>) -> Outcome {
    let started = Instant::now();
    let before = ctx.checker.counts;
    let mut outcome = planner.solve(ctx);
    outcome.stats.seconds = started.elapsed().as_secs_f64();
    outcome.stats.queries = ctx.checker.counts.since(&before);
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
    let length = problem.space.distance(&a, &b);
    let report = checker.check_edge_from(&a, tree.clearance[from], &b);
    match report.check {
        EdgeCheck::Free => Some((tree.add(b, Some(from), report.end_clearance), reached)),
        EdgeCheck::Prefix(t) => {
            let s = problem.space.interpolate(&a, &b, t);
            // A sliver of progress only clutters the tree. (Relative to this
            // step, not the range: a range beyond the space's extent must not
            // make every prefix a sliver.)
            (problem.space.distance(&a, &s) > length.min(range) * 1e-3)
                .then(|| (tree.add(s, Some(from), report.end_clearance), false))
        }
        EdgeCheck::Blocked => None,
    }
}
