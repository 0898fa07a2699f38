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
/// Straight branches (blocked ways out, escapes) step at least this share
/// of the space's extent, whatever the planner's range: a range of 1e-5 m
/// grew a way out of a closed room 4 m long in 400,000 certified steps,
/// each a tree node. (The defaults, 4.5 % and 9 % of the extent, are
/// longer.)
const MIN_BRANCH_STEP: f64 = 0.01;

/// The step of straight branches: `range`, or [`MIN_BRANCH_STEP`] of the
/// extent if that is longer.
fn branch_step(problem: &Problem, range: f64) -> f64 {
    range.max(MIN_BRANCH_STEP * problem.space.extent())
}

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
        if in_sight(problem, checker, &a, g) {
            let id = tree.add(*g, Some(from), f64::NAN);
            return Ok(tree.branch(id));
        }
    }
    let mut free = Vec::new();
    let step = branch_step(problem, range);
    for (_, g) in ways {
        if let Some(id) = connect_from(problem, checker, tree, from, &g, step, budget) {
            return Ok(tree.branch(id));
        }
        free.push(g);
    }
    Err(free)
}

/// The edge from `tree`'s node `from` straight to a pose goal `goal`, tried
/// as one edge ([`in_sight`]) as [`straight_out`] tries a region's ways
/// out: the branch ending at the goal when it is free. A part lifted
/// straight out of its hole to a pose above it is then proven in a few
/// queries, where escape branches and CONNECT's steps (each only as long
/// as the part's clearance in the hole) take one query per gap's width; a
/// goal not in straight sight costs a boolean check or two.
pub(crate) fn direct(
    problem: &Problem,
    checker: &mut Checker<'_>,
    tree: &mut Tree,
    from: usize,
    goal: &State,
) -> Option<Vec<State>> {
    let a = tree.states[from];
    if problem.space.in_bounds(goal) && in_sight(problem, checker, &a, goal) {
        let id = tree.add(*goal, Some(from), f64::NAN);
        return Some(tree.branch(id));
    }
    None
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

/// Whether the edge from `a` (valid) to `b` is free, by a proof: first
/// [`plausible`] (most straight edges near a hole hit a wall, and a few
/// boolean checks see it cheaply), then certified as one edge with the
/// per-shape and per-plane bounds, which prove a slide along a hole's
/// walls in a query or two.
fn in_sight(problem: &Problem, checker: &mut Checker<'_>, a: &State, b: &State) -> bool {
    plausible(problem, checker, a, b) && checker.edge_is_free(a, b)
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
        if problem.space.in_bounds(&g) && in_sight(problem, checker, &a, &g) {
            let mut path = tree.branch(from);
            path.push(g);
            return Some(path);
        }
    }
    None
}

/// For a state in a tight spot (clearance below [`TIGHT_PER_RADIUS`] of
/// the part's radius) that is hemmed in, not merely near one surface (a
/// piano on its casters): at least half its straight directions blocked a
/// tight clearance's length away. Then the directions that are free there
/// (a direction blocked that near would grow a stub that reaches no mouth,
/// and costs a distance query per gap's width to find its end).
pub(super) fn hemmed_in(
    problem: &Problem,
    checker: &mut Checker<'_>,
    s: &State,
) -> Option<Vec<nalgebra::Vector3<f64>>> {
    let tight = TIGHT_PER_RADIUS * problem.space.radius();
    let (d, capped) = checker.clearance_capped(s, tight);
    if capped || d >= tight {
        return None;
    }
    let mut dirs = straight_directions(checker, s);
    let all = dirs.len();
    dirs.retain(|dir| {
        let probe = State {
            centre: s.centre + *dir * tight,
            ..*s
        };
        checker.is_valid(&probe)
    });
    (2 * (all - dirs.len()) >= all).then_some(dirs)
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
    let Some(dirs) = hemmed_in(problem, checker, &s) else {
        return;
    };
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
        // A branch free all the way is one edge (the per-shape and
        // per-plane bounds prove a slide along a hole's walls in a query
        // or two); one blocked on the way grows in steps up to the block.
        if in_sight(problem, checker, &s, &target) {
            tree.add(target, Some(root), f64::NAN);
            continue;
        }
        connect_from(
            problem,
            checker,
            tree,
            root,
            &target,
            branch_step(problem, range),
            budget,
        );
    }
}

/// After escape branches: each new branch end of either tree (nodes from
/// `since[k]` on in `trees[k]`, the start's tree first, that no node grew
/// from) tried as one edge from the other tree's nearest node
/// ([`in_sight`]). The branches end at the mouths of the holes the start
/// and goal sit in, where the trees meet in the open; left to random
/// targets, each round's extension from a mouth heads into the block about
/// as often as not. The joined path when an edge is free; a failed try
/// adds nothing.
pub(crate) fn meet(
    problem: &Problem,
    checker: &mut Checker<'_>,
    trees: [&Tree; 2],
    since: [usize; 2],
) -> Option<Vec<State>> {
    for k in 0..2 {
        let (mine, other) = (trees[k], trees[1 - k]);
        // Which new nodes have a child (in one pass: a tiny range makes
        // branches of thousands of nodes).
        let mut grown = vec![false; mine.len().saturating_sub(since[k])];
        for p in mine.parents[since[k]..].iter().flatten() {
            if let Some(g) = p.checked_sub(since[k]).and_then(|i| grown.get_mut(i)) {
                *g = true;
            }
        }
        for i in since[k]..mine.len() {
            if grown[i - since[k]] {
                continue;
            }
            let q = mine.states[i];
            let Some((j, _)) = other.nearest(problem, &q) else {
                continue;
            };
            let p = other.states[j];
            if in_sight(problem, checker, &p, &q) {
                // The branch up to the lowest corner found, then the other
                // tree's branch back to its root.
                let mut mine_part = mine.branch(i);
                let mut corner = q;
                if let Some(&Some(parent)) = mine.parents.get(i) {
                    corner = lowest_corner(problem, checker, &mine.states[parent], &q, &p);
                    *mine_part.last_mut()? = corner;
                }
                // And the other end likewise, towards its own parent.
                let mut theirs = other.branch(j);
                if let Some(&Some(parent)) = other.parents.get(j) {
                    *theirs.last_mut()? =
                        lowest_corner(problem, checker, &other.states[parent], &p, &corner);
                }
                let path = if k == 0 {
                    theirs.reverse();
                    mine_part.extend(theirs);
                    mine_part
                } else {
                    mine_part.reverse();
                    theirs.extend(mine_part);
                    theirs
                };
                return Some(path);
            }
        }
    }
    None
}

/// Halvings of a branch's last edge in [`lowest_corner`].
const CORNER_HALVINGS: usize = 6;

/// The point of the edge from `from` to `end` (a tree edge, free) nearest
/// `from`, to a sixty-fourth of the edge, from which the edge to `to` is
/// still free, given that it is from `end` (else `end`). An escape branch
/// runs up to twice the part's size out of the hole's mouth; turning off
/// it just above the mouth is the shorter path, which post-processing
/// otherwise has to find by random shortcuts.
fn lowest_corner(
    problem: &Problem,
    checker: &mut Checker<'_>,
    from: &State,
    end: &State,
    to: &State,
) -> State {
    let space = &problem.space;
    let (mut lo, mut hi) = (0.0, 1.0);
    for _ in 0..CORNER_HALVINGS {
        let mid = 0.5 * (lo + hi);
        let c = space.interpolate(from, end, mid);
        if in_sight(problem, checker, &c, to) {
            hi = mid;
        } else {
            lo = mid;
        }
    }
    if hi < 1.0 {
        space.interpolate(from, end, hi)
    } else {
        *end
    }
}
