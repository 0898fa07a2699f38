//! Relabelling stretches of a path by the part's symmetries. A symmetric
//! part (a cube, a brick, a square peg) may pass a narrow place in any of
//! its equivalent attitudes, and the search passes it in whichever it met
//! first: a cube through a square window may arrive turned half a turn
//! from the start and leave half a turn from the goal, where a person
//! would have turned it a fifth as much. No shortcut can undo that, since
//! the stretch between is the only way through. Turning every state of the
//! stretch by the same symmetry `A` (rotation `R` to `R·A`) keeps every
//! point of the part where it was along the stretch, slerp included
//! (`slerp(R₁A, R₂A, t) = slerp(R₁, R₂, t)·A`), so only the edges joining
//! it to the rest are new motions: straight to its end waypoints, or to
//! points a little way out along the old joining edges (the old motion
//! from there on, relabelled). The whole new stretch is certified anyway,
//! and the shortcuts run again after it.

use std::time::Instant;

use nalgebra::UnitQuaternion;

use super::{first_blocked, metric_length, unit};
use crate::goal::Goal;
use crate::space::{Rotations, State};
use crate::validity::Checker;

/// Candidates certified per round (best gain first) before giving up.
const TRIES_PER_ROUND: usize = 8;
/// Rounds of relabelling (each accepted stretch may open another).
const ROUNDS: usize = 4;
/// Least gain worth a certification, as a fraction of the path's length
/// (the shortcuts' threshold).
const MIN_GAIN: f64 = 3e-3;

/// `path` with stretches of waypoints relabelled by `symmetries` where that
/// shortens it in the space's metric and the new edges are `Free`. The
/// start never changes, nor the end of a single-state goal; a region
/// goal's end may, if it stays in the goal.
pub fn relabel_symmetric(
    checker: &mut Checker<'_>,
    goal: &dyn Goal,
    mut path: Vec<State>,
    symmetries: &[UnitQuaternion<f64>],
    deadline: Instant,
) -> Vec<State> {
    let space = checker.space();
    if symmetries.is_empty() || !matches!(space.rotations(), Rotations::Full) {
        return path;
    }
    let turned = |s: &State, a: &UnitQuaternion<f64>| {
        unit(State {
            rotation: s.rotation * a,
            ..*s
        })
    };
    for _ in 0..ROUNDS {
        let n = path.len();
        if n < 2 {
            break;
        }
        let length = metric_length(space, &path);
        let least = MIN_GAIN * length;
        // Every stretch i..=j of waypoints after the start: only its two
        // joining edges change length.
        let mut candidates = Vec::new();
        for i in 1..n {
            for j in i..n {
                if j == n - 1 && !goal.is_region() {
                    continue;
                }
                let before = space.distance(&path[i - 1], &path[i])
                    + path.get(j + 1).map_or(0.0, |b| space.distance(&path[j], b));
                for (k, a) in symmetries.iter().enumerate() {
                    let after = space.distance(&path[i - 1], &turned(&path[i], a))
                        + path
                            .get(j + 1)
                            .map_or(0.0, |b| space.distance(&turned(&path[j], a), b));
                    if before - after > least {
                        candidates.push((before - after, i, j, k));
                    }
                }
            }
        }
        // Best first; ties in a fixed order, so a seed gives one path.
        candidates.sort_by(|x, y| {
            y.0.total_cmp(&x.0)
                .then((x.1, x.2, x.3).cmp(&(y.1, y.2, y.3)))
        });
        let mut accepted = None;
        'tries: for &(_, i, j, k) in candidates.iter().take(TRIES_PER_ROUND) {
            let a = &symmetries[k];
            if j == n - 1 && !goal.is_satisfied(checker, &turned(&path[j], a)) {
                continue;
            }
            // Joined straight; else from a point on each joining edge, a
            // quarter or half of the way out from the stretch: its end
            // waypoints are often where the search found the narrow place,
            // pressed against it, and only the old way in reaches them
            // (the relabelled stretch then begins with the rest of it).
            for join in [None, Some(0.25), Some(0.5)] {
                if Instant::now() >= deadline {
                    return path;
                }
                let split = |from: &State, to: &State| {
                    join.map(|t| turned(&space.interpolate(to, from, t), a))
                };
                let mut next = path[..i].to_vec();
                next.extend(split(&path[i - 1], &path[i]));
                next.extend(path[i..=j].iter().map(|s| turned(s, a)));
                if j + 1 < n {
                    next.extend(split(&path[j + 1], &path[j]));
                }
                next.extend_from_slice(&path[j + 1..]);
                // The new stretch and both joins: up to the old w[j+1].
                let last = (next.len() - (n - j - 1)).min(next.len() - 1);
                // A split join keeps part of the old join's turn: worth it
                // only while still shorter.
                if metric_length(space, &next) > length - least {
                    continue;
                }
                if first_blocked(checker, &next[i - 1..=last], 0).is_none() {
                    accepted = Some(next);
                    break 'tries;
                }
            }
        }
        match accepted {
            Some(next) => path = next,
            None => break,
        }
    }
    path
}
