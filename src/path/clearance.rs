//! A clearance margin: push waypoints away from obstacles so the path keeps
//! at least `target` where the geometry allows, and report where it could
//! not. Every moved waypoint keeps both its edges `Free`.

use std::time::Instant;

use nalgebra::Vector3;
use rand::Rng;

use crate::space::{State, StateSpace, uniform_rotation};
use crate::validity::{Checker, GJK_RELATIVE_TOLERANCE};

/// Random moves tried per waypoint and round.
const TRIES: usize = 12;
/// Rounds over the path.
const ROUNDS: usize = 4;
/// Edges are split at most this many times per round (the new midpoints
/// are pushed like waypoints).
const MAX_SPLITS: usize = 64;

/// What the clearance step achieved.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct ClearanceReport {
    /// The clearance asked for, in metres.
    pub target_m: f64,
    /// Smallest waypoint clearance before and after (metres).
    pub before_m: f64,
    /// Smallest waypoint clearance after the step, in metres.
    pub after_m: f64,
    /// Waypoints of the final path closer than the target.
    pub waypoints_below: Vec<usize>,
    /// Edges (from waypoint i to i + 1) along which the target is not proven.
    pub edges_below: Vec<usize>,
}

/// Does every state of the edge keep at least `margin`? Proven like a
/// certified edge (intervals on which no point moves further than the
/// clearance above the margin), from the checker's clearance queries.
pub fn edge_keeps(checker: &mut Checker<'_>, a: &State, b: &State, margin: f64) -> bool {
    let space = checker.space();
    let length = space.distance(a, b);
    let min_step = margin * 0.01;
    let mut t: f64 = 0.0;
    loop {
        let s = space.interpolate(a, b, t.min(1.0));
        let cap = (1.0 - t).max(0.0) * length + margin + min_step;
        // Asked above the need by the checker's shrink factor, so that a
        // capped answer (shrunk like any other) still reaches `cap`.
        let d = checker.clearance(&s, cap / (1.0 - GJK_RELATIVE_TOLERANCE));
        if d >= cap {
            return true;
        }
        if d < margin + min_step {
            return false;
        }
        if t >= 1.0 || length <= 0.0 {
            return true;
        }
        t += (d - margin) / length;
        if t >= 1.0 {
            // The last interval reaches past b: b itself is covered.
            return true;
        }
    }
}

/// Pushes the path's interior waypoints (and midpoints of edges that come
/// too close) away from obstacles by sampling small moves, keeping each
/// move only when it raises the waypoint's clearance and both its edges
/// stay `Free`. The ends never move.
pub fn push_clearance<R: Rng>(
    checker: &mut Checker<'_>,
    mut path: Vec<State>,
    target: f64,
    rng: &mut R,
    deadline: Instant,
) -> (Vec<State>, ClearanceReport) {
    let space = checker.space();
    let before = waypoint_min(checker, &path);
    for _ in 0..ROUNDS {
        if Instant::now() >= deadline {
            break;
        }
        let mut splits = 0;
        let mut k = 0;
        while k + 1 < path.len() && splits < MAX_SPLITS {
            if Instant::now() >= deadline {
                break;
            }
            // Only edges between waypoints that keep the target are split:
            // elsewhere pushing the waypoints comes first.
            if above(checker, &path[k], target)
                && above(checker, &path[k + 1], target)
                && !edge_keeps(checker, &path[k], &path[k + 1], target)
            {
                // The midpoint lies on a certified edge: a valid waypoint
                // to push.
                let mid = super::unit(space.interpolate(&path[k], &path[k + 1], 0.5));
                if space.distance(&path[k], &mid) > target * 0.5 {
                    path.insert(k + 1, mid);
                    splits += 1;
                }
            }
            k += 1;
        }
        let mut moved = false;
        for k in 1..path.len().saturating_sub(1) {
            if Instant::now() >= deadline {
                break;
            }
            moved |= push(checker, space, &mut path, k, target, rng);
        }
        if !moved && splits == 0 {
            break;
        }
    }
    let after = waypoint_min(checker, &path);
    let waypoints_below = (0..path.len())
        .filter(|&k| !above(checker, &path[k], target))
        .collect();
    let edges_below = (0..path.len().saturating_sub(1))
        .filter(|&k| !edge_keeps(checker, &path[k], &path[k + 1], target))
        .collect();
    let report = ClearanceReport {
        target_m: target,
        before_m: before,
        after_m: after,
        waypoints_below,
        edges_below,
    };
    (path, report)
}

/// Does `s` keep at least `target`? (The query may stop at twice that.)
fn above(checker: &mut Checker<'_>, s: &State, target: f64) -> bool {
    checker.clearance(s, 2.0 * target) >= target
}

fn waypoint_min(checker: &mut Checker<'_>, path: &[State]) -> f64 {
    super::min_clearance(checker, path)
}

/// One waypoint: the best of [`TRIES`] random moves of the size of the
/// missing clearance (rotations turn the part's far points by as much).
fn push<R: Rng>(
    checker: &mut Checker<'_>,
    space: &StateSpace,
    path: &mut [State],
    k: usize,
    target: f64,
    rng: &mut R,
) -> bool {
    let current = checker.clearance(&path[k], 2.0 * target);
    if current >= target {
        return false;
    }
    let step = target - current;
    let mut best: Option<(f64, State)> = None;
    for _ in 0..TRIES {
        let dir = uniform_rotation(rng) * Vector3::x();
        let mut cand = State {
            centre: path[k].centre + dir * step * rng.random::<f64>(),
            ..path[k]
        };
        // Keep locked axes where they are.
        for (i, free) in space.free_position().iter().enumerate() {
            if !free {
                cand.centre[i] = path[k].centre[i];
            }
        }
        // Half the tries also turn the part a little, by at most `step`
        // at its far points.
        if rng.random::<bool>() {
            let turn = space.sample(rng);
            let with_turn = space.with_orientation_of(&cand, &turn);
            let angle = space.angle_between(&cand, &with_turn).max(1e-12);
            let t = (step / space.radius() / angle).min(1.0) * rng.random::<f64>();
            cand = space.with_orientation_of(&cand, &space.interpolate(&cand, &with_turn, t));
        }
        let cand = super::unit(cand);
        if !space.in_bounds(&cand) {
            continue;
        }
        let d = checker.clearance(&cand, 2.0 * target);
        if d > current && best.is_none_or(|(b, _)| d > b) {
            best = Some((d, cand));
        }
    }
    let Some((_, cand)) = best else {
        return false;
    };
    let ok = checker.edge_is_free(&path[k - 1], &cand) && checker.edge_is_free(&cand, &path[k + 1]);
    if ok {
        path[k] = cand;
    }
    ok
}
