//! Planners: they see only the problem (state space, start, goal) and the
//! checker (state validity, edge validation), through the [`Planner`] trait.

/// Local trees rooted in narrow passages (RRT-Connect's `bridge-trees`).
pub mod gaps;
pub mod local;
pub mod mix;
/// Nearest-neighbour index of a search tree.
pub mod nn;
/// Several searches of one run on several threads, one deterministic winner.
pub mod race;
/// The classic single-tree RRT with goal bias.
pub mod rrt;
/// Bidirectional RRT-Connect, the default planner.
pub mod rrt_connect;
mod straight;
/// Where random targets come from: uniform, one-axis turns, bridge tests.
pub mod targets;

use crate::geometry::show;
use std::collections::BTreeMap;
use std::time::Instant;

use nalgebra::Vector3;
use rand::RngCore;
use thiserror::Error;

use crate::problem::Problem;
use crate::space::{State, StateSpace};
use crate::validity::{Checker, EdgeCheck, QueryCounts};
use nn::NearestIndex;
pub(crate) use straight::{direct, escape, meet, probe_out, straight_out};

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
    /// The problem: state space, start and goal.
    pub problem: &'a Problem,
    /// State and edge validity; its counters become the outcome's query
    /// statistics.
    pub checker: &'a mut Checker<'c>,
    /// The only source of randomness, so a seed fixes the search.
    pub rng: &'a mut dyn RngCore,
    /// When to stop.
    pub budget: Budget,
    /// Keep every random sample's centre (for pictures).
    pub record_samples: bool,
    /// Called now and then with (iterations, total nodes).
    pub progress: Progress<'a>,
}

/// When a search must stop: a deadline, an iteration cap, and (one of
/// several searches of a run) another search that has already won.
#[derive(Debug, Clone)]
pub struct Budget {
    /// Wall-clock instant after which the search stops.
    pub deadline: Instant,
    /// Most iterations (`u64::MAX`: no cap).
    pub max_iterations: u64,
    /// The race this search runs in, and its index there (`None`: alone).
    pub race: Option<(std::sync::Arc<race::Race>, usize)>,
    /// When it runs in turns with other searches: the turns, and the query
    /// count at which it next lets another run.
    pub turns: Option<(std::sync::Arc<race::Turns>, std::cell::Cell<u64>)>,
}

impl Budget {
    /// A lone search's budget.
    pub fn new(deadline: Instant, max_iterations: u64) -> Self {
        Budget {
            deadline,
            max_iterations,
            race: None,
            turns: None,
        }
    }

    /// Whether a search that has made `iterations` iterations and
    /// `queries` collision and distance queries must stop: the cap is
    /// reached, the deadline passed, or it can no longer win its race.
    /// Taking turns, it may first wait for its next turn.
    pub fn exhausted(&self, iterations: u64, queries: u64) -> bool {
        if let (Some((turns, next)), Some((_, i))) = (&self.turns, &self.race)
            && queries >= next.get()
        {
            turns.pass(*i);
            next.set(queries + race::TURN_QUERIES);
        }
        iterations >= self.max_iterations
            || Instant::now() >= self.deadline
            || self.race.as_ref().is_some_and(|(r, i)| r.lost(*i, queries))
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
    /// The name `--planner` and [`create`] take.
    pub name: &'static str,
    /// One line describing it, for `--help` and listings.
    pub about: &'static str,
    /// The parameters it accepts.
    pub params: &'static [&'static str],
    /// Builds it from its settings, checking their values.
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
    /// No planner is registered under the name.
    #[error("unknown planner '{name}' (planners: {known})")]
    Unknown {
        /// The name given.
        name: String,
        /// The registered names, comma-separated.
        known: String,
    },
    /// A setting the planner does not take (e.g. `goal-bias` for
    /// rrt-connect).
    #[error("planner {planner} has no setting '{param}' (it takes: {accepted})")]
    UnknownParam {
        /// The planner's name.
        planner: &'static str,
        /// The setting given.
        param: String,
        /// The settings it takes, comma-separated.
        accepted: String,
    },
    /// A setting's value is out of range.
    #[error("planner {planner}: {param} = {} must be {expected}", show(*.value))]
    BadParam {
        /// The planner's name.
        planner: &'static str,
        /// The setting.
        param: &'static str,
        /// The offending value.
        value: f64,
        /// What the value must be, e.g. "between 0 and 1".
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

/// Reads an optional share, a probability in [0, 1]; 0 when absent.
pub(crate) fn share(
    params: &Params,
    planner: &'static str,
    name: &'static str,
) -> Result<f64, PlannerError> {
    Ok(param(params, planner, name, "between 0 and 1", |v| {
        (0.0..=1.0).contains(&v)
    })?
    .unwrap_or(0.0))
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
    /// The nodes' states; a node's id is its index (the root is 0).
    pub states: Vec<State>,
    /// Each node's parent id; `None` for the root.
    pub parents: Vec<Option<usize>>,
    /// Lower bound on each node's clearance, from the edge that made it
    /// (NaN: unknown).
    pub clearance: Vec<f64>,
    index: NearestIndex,
}

impl Tree {
    /// An empty tree whose nearest-neighbour index is keyed for `space`.
    pub fn new(space: &StateSpace) -> Self {
        Tree {
            index: NearestIndex::for_space(space),
            ..Tree::default()
        }
    }

    /// A tree of one node, `root`, whose clearance is unknown.
    pub fn with_root(space: &StateSpace, root: State) -> Self {
        let mut t = Tree::new(space);
        t.add(root, None, f64::NAN);
        t
    }

    /// Adds `s` as a child of `parent` with known clearance lower bound
    /// `clearance` (metres, NaN: unknown); returns its id. The edge is not
    /// checked here.
    pub fn add(&mut self, s: State, parent: Option<usize>, clearance: f64) -> usize {
        self.states.push(s);
        self.parents.push(parent);
        self.clearance.push(clearance);
        self.index.insert(&self.states);
        self.states.len() - 1
    }

    /// Number of nodes.
    pub fn len(&self) -> usize {
        self.states.len()
    }

    /// Whether the tree has no node (only a default tree).
    pub fn is_empty(&self) -> bool {
        self.states.is_empty()
    }

    /// The id of the node nearest to `q` in the state-space metric, and its
    /// distance; `None` for an empty tree (or a query no node is a finite
    /// distance from).
    pub fn nearest(&self, problem: &Problem, q: &State) -> Option<(usize, f64)> {
        self.index.nearest(&problem.space, &self.states, q)
    }

    /// Adds `other`'s nodes to this tree, where `other`'s node `at`
    /// coincides with this tree's node `onto` (a CONNECT that reached it):
    /// the rest hang from `onto` as they hung from `at` in `other`, edges
    /// turned where the way to `at` runs towards `other`'s root. Each
    /// edge is one `other` had, so it was checked there. Clearances stay
    /// with their nodes. Returns the new id of each of `other`'s nodes.
    pub fn graft(&mut self, other: &Tree, at: usize, onto: usize) -> Vec<usize> {
        let n = other.len();
        let mut children: Vec<Vec<usize>> = vec![Vec::new(); n];
        for (c, p) in other.parents.iter().enumerate() {
            if let Some(p) = *p {
                children[p].push(c);
            }
        }
        let mut ids = vec![usize::MAX; n];
        ids[at] = onto;
        let mut queue = std::collections::VecDeque::from([at]);
        while let Some(o) = queue.pop_front() {
            for &m in children[o].iter().chain(other.parents[o].as_ref()) {
                if ids[m] == usize::MAX {
                    ids[m] = self.add(other.states[m], Some(ids[o]), other.clearance[m]);
                    queue.push_back(m);
                }
            }
        }
        ids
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
    /// Search iterations made (one sample each).
    pub iterations: u64,
    /// Node count of each tree, in the order of [`Outcome::trees`].
    pub tree_sizes: Vec<usize>,
    /// Collision and distance queries of the search.
    pub queries: QueryCounts,
    /// Wall-clock seconds of the search.
    pub seconds: f64,
    /// Local trees rooted in narrow passages (RRT-Connect), and how many
    /// of them were grafted into a main tree.
    pub local_trees: usize,
    /// See `local_trees`.
    pub grafted: usize,
}

/// What a planner returns.
#[derive(Debug, Clone)]
pub struct Outcome {
    /// Start first, last state in the goal; `None` when unsolved.
    pub path: Option<Vec<State>>,
    /// Search statistics (filled in by [`run`]).
    pub stats: Stats,
    /// The trees (RRT: one; RRT-Connect: the start tree, the goal tree,
    /// then any local trees).
    pub trees: Vec<Tree>,
    /// Centres of the random samples, when recorded.
    pub samples: Vec<Vector3<f64>>,
}

/// A progress callback, called now and then with (iterations, total nodes).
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

/// Extends `tree` towards `target` until it reaches it (returns the node
/// that coincides with it), is blocked, or the budget runs out.
pub(crate) fn connect(
    problem: &Problem,
    checker: &mut Checker<'_>,
    tree: &mut Tree,
    target: &State,
    range: f64,
    budget: &Budget,
) -> Option<usize> {
    let (from, _) = tree.nearest(problem, target)?;
    connect_from(problem, checker, tree, from, target, range, budget)
}

/// [`connect`] from the node `from`.
pub(crate) fn connect_from(
    problem: &Problem,
    checker: &mut Checker<'_>,
    tree: &mut Tree,
    mut from: usize,
    target: &State,
    range: f64,
    budget: &Budget,
) -> Option<usize> {
    loop {
        // Each step is bounded, but their number is not (a tiny range in a
        // large space), so the deadline is checked here too.
        if budget.expired() {
            return None;
        }
        let (id, reached) = extend(problem, checker, tree, from, target, range)?;
        if reached {
            return Some(id);
        }
        // A prefix stops short of the step: blocked.
        if problem.space.distance(&tree.states[from], &tree.states[id]) < range * (1.0 - 1e-9) {
            return None;
        }
        from = id;
    }
}

/// Start tree's branch to `s`, then the goal tree's branch from `g` back to
/// its root (`s` and `g` are the same state; it appears once).
pub(crate) fn join(start_tree: &Tree, s: usize, goal_tree: &Tree, g: usize) -> Vec<State> {
    let mut path = start_tree.branch(s);
    let mut back = goal_tree.branch(g);
    back.reverse();
    path.extend(back.into_iter().skip(1));
    path
}
