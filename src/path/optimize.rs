//! Anytime improvement: after the first solution, keep lowering the path's
//! cost (metric length) until a time budget runs out, by perturbing the
//! best path found so far and shortcutting it again (random restarts of the
//! shortcut search from nearby paths, which escape the local minima a
//! single shortcutting run stops in).

use std::time::Instant;

use nalgebra::Vector3;
use rand::Rng;

use super::{all_free, metric_length, partial_shortcuts};
use crate::goal::Goal;
use crate::space::{State, uniform_rotation};
use crate::validity::Checker;

/// Shortcut attempts per round.
const ROUND_SHORTCUTS: usize = 60;

/// Cost before and after the anytime rounds.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct OptimizeReport {
    /// Metric length of the path before the rounds (|Δcentre| + r·angle,
    /// metres).
    pub cost_before: f64,
    /// Metric length of the best path found, in metres (never above
    /// `cost_before`).
    pub cost_after: f64,
    /// Rounds run before the deadline.
    pub rounds: usize,
    /// Rounds that found a cheaper path.
    pub improved: usize,
}

/// Rounds of perturb, shortcut, move the goal and keep-if-cheaper until
/// `deadline`. The ends only move as [`super::improve_goal`] moves them.
pub fn optimize<R: Rng>(
    checker: &mut Checker<'_>,
    goal: &dyn Goal,
    path: Vec<State>,
    rng: &mut R,
    deadline: Instant,
) -> (Vec<State>, OptimizeReport) {
    let space = checker.space();
    let cost_before = metric_length(space, &path);
    let mut best = path;
    let mut best_cost = cost_before;
    let (mut rounds, mut improved) = (0, 0);
    while Instant::now() < deadline {
        rounds += 1;
        let mut cand = perturb(checker, &best, rng);
        cand = partial_shortcuts(checker, cand, ROUND_SHORTCUTS, rng, deadline);
        if let Some(g) = super::improve_goal(checker, goal, &cand, 4, rng, deadline) {
            cand = g;
        }
        cand = super::shortcut::remove_redundant_until(checker, cand, Some(deadline));
        let cost = metric_length(space, &cand);
        if cost < best_cost * (1.0 - 1e-9) {
            best = cand;
            best_cost = cost;
            improved += 1;
        }
    }
    let report = OptimizeReport {
        cost_before,
        cost_after: best_cost,
        rounds,
        improved,
    };
    (best, report)
}

/// The path with one interior point moved at random by up to a fifth of
/// its edges' length (a straight path gets a midpoint first); unchanged
/// when the moved point's edges are not `Free`.
fn perturb<R: Rng>(checker: &mut Checker<'_>, path: &[State], rng: &mut R) -> Vec<State> {
    let space = checker.space();
    let mut out = path.to_vec();
    if out.len() < 2 {
        return out;
    }
    if out.len() == 2 {
        out.insert(
            1,
            super::unit(space.interpolate(&path[0], &path[1], rng.random::<f64>())),
        );
    }
    let k = rng.random_range(1..out.len() - 1);
    let local = space
        .distance(&out[k - 1], &out[k])
        .min(space.distance(&out[k], &out[k + 1]));
    let size = 0.2 * local * rng.random::<f64>();
    let dir: Vector3<f64> = uniform_rotation(rng) * Vector3::x();
    let mut moved = State {
        centre: out[k].centre + dir * size,
        ..out[k]
    };
    for (i, free) in space.free_position().iter().enumerate() {
        if !free {
            moved.centre[i] = out[k].centre[i];
        }
    }
    let moved = super::unit(moved);
    if space.in_bounds(&moved) && all_free(checker, &[out[k - 1], moved, out[k + 1]]) {
        out[k] = moved;
    }
    out
}
