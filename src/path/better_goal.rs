//! Moving a path's end within a region goal (OMPL's `findBetterGoal` idea).

use std::time::Instant;

use rand::{Rng, RngCore};

use crate::goal::{Goal, ways_out};
use crate::space::State;
use crate::validity::Checker;

/// Points along the path from which a new end is tried.
const POINTS: usize = 32;
/// Certified connections tried before giving up (the candidates are tried
/// cheapest first, so later ones gain little).
const MAX_EDGE_CHECKS: usize = 48;

/// A shorter path to the same region goal, or `None` when no candidate
/// shortens it (or the goal is a single state, whose end cannot move).
///
/// How: the path is cut at `POINTS` points spread evenly along its
/// metric length (every waypoint among them). From each point `p` three
/// kinds of new ends are proposed:
/// - `p` itself, when it already satisfies the goal (the path is cut there);
/// - the shortest way out along each free axis direction: `p` moved along
///   ±x, ±y or ±z, keeping its orientation, by the smallest shift (found by
///   bisection up to the space's bounds) that satisfies the goal. A part in
///   a hole is lifted straight out this way;
/// - the path's end with `p`'s orientation, when that satisfies the goal
///   (the path then does not turn back to an orientation it need not keep);
/// - `samples` goal states drawn by the goal's own sampler near late path
///   points and near the start's orientation.
///
/// A candidate costs the path up to `p` plus the metric distance from `p`
/// to the new end. Points are visited from the path's end backwards (at
/// most two candidates each, cheapest first, `MAX_EDGE_CHECKS` edge
/// checks in all); a candidate whose edge from `p` is `Free` and which
/// beats the cheapest path so far becomes the new end.
pub fn improve_goal<R: Rng>(
    checker: &mut Checker<'_>,
    goal: &dyn Goal,
    path: &[State],
    samples: usize,
    rng: &mut R,
    deadline: Instant,
) -> Option<Vec<State>> {
    if !goal.is_region() || path.len() < 2 {
        return None;
    }
    let space = checker.space();
    let current = super::metric_length(space, path);
    let points = points_along(checker, path);

    // (cost, edge index, point, end)
    let mut candidates: Vec<(f64, usize, State, State)> = Vec::new();
    for &(cost, edge, p) in &points {
        if goal.is_satisfied(checker, &p) {
            candidates.push((cost, edge, p, p));
            continue;
        }
        for (_, g) in ways_out(checker, goal, &p) {
            candidates.push((cost + space.distance(&p, &g), edge, p, g));
        }
    }
    // The end's centre reached without turning from `p`: a region goal does
    // not care about the orientation the part leaves with.
    let end = path[path.len() - 1];
    for &(cost, edge, p) in &points {
        let g = space.with_orientation_of(&end, &p);
        if goal.is_satisfied(checker, &g) {
            candidates.push((cost + space.distance(&p, &g), edge, p, g));
        }
    }
    let start = path[0];
    for k in 0..samples {
        if Instant::now() >= deadline {
            break;
        }
        // Late points first: the last third of the path.
        let from = points.len() * 2 / 3 + rng.random_range(0..points.len().div_ceil(3));
        let (cost, edge, p) = points[from.min(points.len() - 1)];
        let near = if k % 2 == 0 {
            p
        } else {
            space.with_orientation_of(&p, &start)
        };
        if let Some(g) = goal.sample(checker, rng as &mut dyn RngCore, Some(&near), 4) {
            candidates.push((cost + space.distance(&p, &g), edge, p, g));
        }
    }
    // Late points first: their connections are short and usually free,
    // which gives an incumbent; earlier points are tried only with
    // candidates that beat it. At most two candidates per point.
    candidates.retain(|c| c.0 < current * (1.0 - 1e-9));
    let mut best: Option<(f64, usize, State, State)> = None;
    // The cheapest candidate first, once: when it joins (a part lifted
    // straight out of its hole from the start) nothing can beat it, and
    // the chain of ever better ends below, each a full certification, is
    // skipped.
    if let Some((i, &c)) = candidates
        .iter()
        .enumerate()
        .min_by(|a, b| a.1.0.total_cmp(&b.1.0))
    {
        if c.2 == c.3 || (space.in_bounds(&c.3) && super::all_free(checker, &[c.2, c.3])) {
            best = Some(c);
            candidates.clear();
        } else {
            // Not tried again below: the same edge, the same answer.
            candidates.swap_remove(i);
        }
    }
    candidates.sort_by(|a, b| b.1.cmp(&a.1).then(a.0.total_cmp(&b.0)));
    let (mut checks, mut tried_here, mut here) = (0, 0, None);
    for (cost, edge, p, g) in candidates {
        if checks >= MAX_EDGE_CHECKS || Instant::now() >= deadline {
            break;
        }
        if best.is_some_and(|b| cost >= b.0 * (1.0 - 1e-9)) {
            continue;
        }
        if here != Some(p) {
            (here, tried_here) = (Some(p), 0);
        }
        if tried_here >= 2 {
            continue;
        }
        tried_here += 1;
        let joined = p == g || {
            checks += 1;
            space.in_bounds(&g) && super::all_free(checker, &[p, g])
        };
        if joined {
            best = Some((cost, edge, p, g));
        }
    }
    best.map(|(_, edge, p, g)| {
        let mut out = path[..=edge].to_vec();
        out.push(p);
        out.push(g);
        out.dedup();
        out
    })
}

/// Evenly spread points along the path by metric length, with the path's
/// waypoints among them: (cost from the start, edge index, point).
fn points_along(checker: &Checker<'_>, path: &[State]) -> Vec<(f64, usize, State)> {
    let space = checker.space();
    let total = super::metric_length(space, path);
    let spacing = total / POINTS as f64;
    let mut out = Vec::new();
    let mut done = 0.0;
    for (e, w) in path.windows(2).enumerate() {
        let d = space.distance(&w[0], &w[1]);
        let n = if spacing > 0.0 {
            (d / spacing).ceil().max(1.0) as usize
        } else {
            1
        };
        for k in 0..n {
            let t = k as f64 / n as f64;
            out.push((
                done + d * t,
                e,
                super::unit(space.interpolate(&w[0], &w[1], t)),
            ));
        }
        done += d;
    }
    out
}
