//! Straight moves tried before (or beside) random search: the start's
//! shortest straight ways out of a region goal, and straight escapes from a
//! root in a tight spot. Random extensions leave a hole with 2 mm to spare
//! only by chance (nearly every one hits the wall at once); along the
//! hole's axis a part slides out in a few certified steps.

use super::{Budget, Tree, connect_from};
use crate::goal::{straight_directions, ways_out};
use crate::problem::Problem;
use crate::space::State;
use crate::validity::Checker;

/// A root whose clearance is below this fraction of the part's radius,
/// and which is blocked this far away along at least half its straight
/// directions, is in a tight spot and gets escape branches.
const TIGHT_PER_RADIUS: f64 = 0.1;
/// Escape branches reach at most this many times the part's largest
/// dimension (its box's longest side at the root): a part is rarely
/// sunk deeper than its own length, and past that the search does better.
const ESCAPE_PER_SIZE: f64 = 2.0;

/// The straight ways out of a region goal ([`ways_out`]) from `tree`'s
/// node `from`, shortest first, each grown from it by CONNECT: the branch
/// to the first one reached, or else the valid ways out (as goal roots)
/// that were not. Most directions are blocked within a step, so this costs
/// a few queries when it fails; from the start of a part that can simply be
/// pulled out it is the whole search, whichever random states would come
/// nearer.
pub(crate) fn straight_out(
    problem: &Problem,
    checker: &mut Checker<'_>,
    tree: &mut Tree,
    from: usize,
    range: f64,
    budget: &Budget,
) -> Result<Vec<State>, Vec<State>> {
    let mut ways = ways_out(checker, &*problem.goal, &tree.states[from]);
    ways.sort_by(|a, b| a.0.total_cmp(&b.0));
    let a = tree.states[from];
    ways.retain(|(_, g)| problem.space.in_bounds(g) && checker.is_valid(g));
    // Each way free at a few states is first tried as one edge, with the
    // per-shape and per-plane bounds: a peg lifted along its hole's walls
    // is proven in a query or two, where CONNECT's steps (the whole part's
    // clearance spent in every direction) take one per gap's width. Only
    // when none is free do the blocked ones grow branches.
    for (_, g) in &ways {
        if plausible(problem, checker, &a, g) && checker.edge_is_free(&a, g) {
            let id = tree.add(*g, Some(from), f64::NAN);
            return Ok(tree.branch(id));
        }
    }
    let mut free = Vec::new();
    for (_, g) in ways {
        if let Some(id) = connect_from(problem, checker, tree, from, &g, range, budget) {
            return Ok(tree.branch(id));
        }
        free.push(g);
    }
    Err(free)
}

/// Boolean checks along a probed way out before it is certified.
const PROBE_CHECKS: usize = 8;

/// Whether the edge from `a` (valid) to `b` is collision-free at
/// [`PROBE_CHECKS`] evenly spaced states: the one nearest `a` first (a
/// way blocked at once, as most are from a close hole, costs one check),
/// then from the far end back.
fn plausible(problem: &Problem, checker: &mut Checker<'_>, a: &State, b: &State) -> bool {
    (0..PROBE_CHECKS).all(|k| {
        let k = if k == 0 { PROBE_CHECKS - 1 } else { k - 1 };
        let t = 1.0 - k as f64 / PROBE_CHECKS as f64;
        checker.is_valid(&problem.space.interpolate(a, b, t))
    })
}

/// A node's straight ways out, each tried as one edge: collision-free at
/// [`PROBE_CHECKS`] evenly spaced states first (most ways from deep inside
/// a case hit a wall, and a boolean check is the cheapest way to see it),
/// then certified. The branch to `from` plus the first free way out, or
/// `None`. Adds nothing to the tree: a failed probe leaves no trace.
pub(crate) fn probe_out(
    problem: &Problem,
    checker: &mut Checker<'_>,
    tree: &Tree,
    from: usize,
) -> Option<Vec<State>> {
    let a = tree.states[from];
    let mut ways = ways_out(checker, &*problem.goal, &a);
    ways.sort_by(|x, y| x.0.total_cmp(&y.0));
    for (_, g) in ways {
        if problem.space.in_bounds(&g)
            && plausible(problem, checker, &a, &g)
            && checker.edge_is_free(&a, &g)
        {
            let mut path = tree.branch(from);
            path.push(g);
            return Some(path);
        }
    }
    None
}

/// Straight escape branches from `tree`'s node `root` when it is in a
/// tight spot: along each straight direction ([`straight_directions`]),
/// certified steps towards a point [`ESCAPE_PER_SIZE`] part sizes away,
/// each branch kept up to where it is blocked. A part in a hole then has a
/// node at the hole's mouth in each tree it starts, which RRT-Connect's
/// trees meet through; a part with room needs no such help, and pays only
/// a distance query and a collision check per direction.
pub(crate) fn escape(
    problem: &Problem,
    checker: &mut Checker<'_>,
    tree: &mut Tree,
    root: usize,
    range: f64,
    budget: &Budget,
) {
    let s = tree.states[root];
    let r = problem.space.radius();
    let (d, capped) = checker.clearance_capped(&s, TIGHT_PER_RADIUS * r);
    if capped || d >= TIGHT_PER_RADIUS * r {
        return;
    }
    // Hemmed in, not merely near one surface (a piano on its casters): at
    // least half the directions blocked a tight clearance's length away.
    let dirs = straight_directions(checker, &s);
    let blocked = dirs
        .iter()
        .filter(|dir| {
            let probe = State {
                centre: s.centre + *dir * (TIGHT_PER_RADIUS * r),
                ..s
            };
            !checker.is_valid(&probe)
        })
        .count();
    if 2 * blocked < dirs.len() {
        return;
    }
    let b = checker.part_box(&s);
    let size = (0..3).map(|k| b.maxs[k] - b.mins[k]).fold(0.0, f64::max);
    for dir in dirs {
        // Shortened to stay within the bounds, along the same line.
        let room = problem.space.room_along(&s.centre, &dir);
        let length = (ESCAPE_PER_SIZE * size).min(room);
        if length.is_nan() || length <= 0.0 {
            continue;
        }
        let target = State {
            centre: s.centre + dir * length,
            ..s
        };
        connect_from(problem, checker, tree, root, &target, range, budget);
    }
}
