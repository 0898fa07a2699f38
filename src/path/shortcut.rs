//! Shortcuts: join two points of the path directly (whole-state), or
//! straighten only the centre's motion or only the rotation between them
//! (partial shortcuts, after Geraerts & Overmars 2007, "Creating high-quality
//! paths for motion planning"). A whole-state shortcut cannot remove a turn
//! the part makes while it also has to move sideways through a gap; a
//! rotation-only shortcut keeps the centres (so the part still threads the
//! gap) and spreads a single, shortest turn over the segment.

use std::time::Instant;

use rand::Rng;

use super::{all_free, metric_length};
use crate::space::{State, StateSpace};
use crate::validity::{Checker, EdgeCheck};

/// Which coordinates a shortcut straightens.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ShortcutKind {
    /// One straight edge between the two points.
    Whole,
    /// Centres on the straight line, rotations kept.
    Translation,
    /// Rotations on the shortest arc, centres kept.
    Rotation,
}

/// Random shortcuts (each new edge checked by the checker's edge mode),
/// then removal of waypoints whose neighbours see each other.
pub fn simplify<R: Rng>(
    checker: &mut Checker<'_>,
    path: &[State],
    attempts: usize,
    rng: &mut R,
) -> Vec<State> {
    let space = checker.space();
    let mut path = path.to_vec();
    for _ in 0..attempts {
        if path.len() < 3 {
            break;
        }
        let Some((i, a, j, b)) = pick(space, &path, rng) else {
            continue;
        };
        let old = space.distance(&a, &path[i + 1])
            + metric_length(space, &path[i + 1..=j])
            + space.distance(&path[j], &b);
        if space.distance(&a, &b) >= old * (1.0 - 1e-9) {
            continue;
        }
        // The split points lie on already-validated edges; the two partial
        // edges from them are sub-segments of validated edges.
        if checker.check_edge(&a, &b) == EdgeCheck::Free {
            path = splice(&path, i, &[a, b], j);
        }
    }
    remove_redundant(checker, path)
}

/// Two points on different edges of the path, by edge and fraction: edge
/// `i` (from `path[i]`) holds `a`, edge `j > i` holds `b`.
fn pick<R: Rng>(
    space: &StateSpace,
    path: &[State],
    rng: &mut R,
) -> Option<(usize, State, usize, State)> {
    let n = path.len() - 1;
    let (mut i, mut j) = (rng.random_range(0..n), rng.random_range(0..n));
    if i == j {
        return None;
    }
    if i > j {
        std::mem::swap(&mut i, &mut j);
    }
    let (ti, tj) = (rng.random::<f64>(), rng.random::<f64>());
    let a = space.interpolate(&path[i], &path[i + 1], ti);
    let b = space.interpolate(&path[j], &path[j + 1], tj);
    Some((i, a, j, b))
}

/// `path[..=i]`, then `middle`, then `path[j + 1..]`, without repeats.
fn splice(path: &[State], i: usize, middle: &[State], j: usize) -> Vec<State> {
    let mut next = path[..=i].to_vec();
    next.extend_from_slice(middle);
    next.extend_from_slice(&path[j + 1..]);
    next.dedup();
    next
}

/// Random whole-state, translation-only and rotation-only shortcuts, in
/// equal shares, `attempts` of them or until `deadline`. A candidate is
/// kept when it is shorter in the metric and every new edge is `Free`.
/// The path's ends never move.
pub fn partial_shortcuts<R: Rng>(
    checker: &mut Checker<'_>,
    mut path: Vec<State>,
    attempts: usize,
    rng: &mut R,
    deadline: Instant,
) -> Vec<State> {
    let space = checker.space();
    for _ in 0..attempts {
        if path.len() < 3 || Instant::now() >= deadline {
            break;
        }
        let kind = match rng.random_range(0..3) {
            0 => ShortcutKind::Whole,
            1 => ShortcutKind::Translation,
            _ => ShortcutKind::Rotation,
        };
        let Some((i, a, j, b)) = pick(space, &path, rng) else {
            continue;
        };
        let mut old = vec![a];
        old.extend_from_slice(&path[i + 1..=j]);
        old.push(b);
        let new = straighten(space, &old, kind);
        if metric_length(space, &new) >= metric_length(space, &old) * (1.0 - 1e-9) {
            continue;
        }
        if all_free(checker, &new) {
            path = splice(&path, i, &new, j);
        }
    }
    path
}

/// The segment `pts` (first and last kept) with the chosen coordinates
/// straightened: interior point k gets the straight line's value at the
/// fraction of the old segment's metric length it had reached.
fn straighten(space: &StateSpace, pts: &[State], kind: ShortcutKind) -> Vec<State> {
    let (a, b) = (pts[0], pts[pts.len() - 1]);
    if kind == ShortcutKind::Whole {
        return vec![a, b];
    }
    let total = metric_length(space, pts);
    let mut done = 0.0;
    let mut out = vec![a];
    for w in pts.windows(2).take(pts.len() - 2) {
        done += space.distance(&w[0], &w[1]);
        let s = if total > 0.0 { done / total } else { 0.0 };
        let line = space.interpolate(&a, &b, s);
        out.push(match kind {
            ShortcutKind::Translation => space.with_orientation_of(&line, &w[1]),
            _ => space.with_orientation_of(&w[1], &line),
        });
    }
    out.push(b);
    out
}

/// Drops waypoints whose neighbours are joined by a `Free` edge.
pub fn remove_redundant(checker: &mut Checker<'_>, mut path: Vec<State>) -> Vec<State> {
    let mut i = 0;
    while i + 2 < path.len() {
        if checker.check_edge(&path[i], &path[i + 2]) == EdgeCheck::Free {
            path.remove(i + 1);
        } else {
            i += 1;
        }
    }
    path
}
