//! Shortcuts: join two points of the path directly (whole-state), or
//! straighten only the centre's motion or only the rotation between them
//! (partial shortcuts, after Geraerts & Overmars 2007, "Creating high-quality
//! paths for motion planning"). A whole-state shortcut cannot remove a turn
//! the part makes while it also has to move sideways through a gap; a
//! rotation-only shortcut keeps the centres (so the part still threads the
//! gap) and spreads a single, shortest turn over the segment.

use std::time::Instant;

use rand::Rng;

use super::{all_free, first_blocked, metric_length, unit};
use nalgebra::{Quaternion, UnitQuaternion, Vector3};

use crate::goal::Goal;
use crate::space::{Rotations, State, StateSpace};
use crate::validity::Checker;

/// A partial shortcut must shorten the path by at least this fraction of
/// its metric length to be certified: certifying costs the same whatever
/// the gain, and the many tiny gains late in the loop add up to little.
const MIN_GAIN_OF_PATH: f64 = 3e-3;
/// Partial shortcuts stop after this many attempts in a row, per waypoint
/// of the path, find nothing to keep (and at least [`MIN_STALL`]): a
/// shortened path has few places left to improve, and random attempts
/// there mostly repeat failures, each a certification or its start.
const STALL_PER_WAYPOINT: usize = 4;
/// The least run of fruitless attempts before partial shortcuts stop.
const MIN_STALL: usize = 40;
/// ... and the most, per pair of the path's edges that a shortcut can join:
/// a path of three waypoints (a peg lifted, then moved sideways) has one
/// such pair, whose corner random attempts keep failing to cut where an
/// obstacle's rim holds it (corner cutting tries it in order afterwards).
const STALL_PER_EDGE_PAIR: usize = 16;

/// Which coordinates a shortcut straightens.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum ShortcutKind {
    /// One straight edge between the two points.
    Whole,
    /// Centres moved onto the straight line, rotations kept. The value is
    /// the share of each centre's offset from the line that is kept (0:
    /// onto the line; between 0 and 1: part of the way, which often still
    /// fits where the full move does not).
    Translation(f64),
    /// Rotations turned towards the shortest arc, centres kept; the value
    /// is the share of each rotation's deviation from the arc kept.
    Rotation(f64),
    /// Each rotation loses its twist about one axis of the part's own
    /// frame (0: x, 1: y, 2: z) relative to the shortest arc, keeping the
    /// swing that tilts that axis; centres kept. A shaft spun about its own
    /// axis gains nothing from the spin, which a plain rotation shortcut
    /// keeps whenever the segment's ends carry it.
    Twist(usize),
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
        if checker.edge_is_free(&a, &b) {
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
    let a = unit(space.interpolate(&path[i], &path[i + 1], ti));
    let b = unit(space.interpolate(&path[j], &path[j + 1], tj));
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

/// Random whole-state, translation-only, rotation-only and (with full
/// rotations) twist-removing shortcuts, in equal shares: at most
/// `attempts` of them, fewer when a run of attempts (scaled with the
/// path's waypoints) keeps nothing, or until `deadline`. A candidate is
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
    // Twists are taken in SO(3); with locked Euler angles they could leave
    // the allowed rotations.
    let full = matches!(space.rotations(), Rotations::Full);
    let mut fruitless = 0;
    let stall = |n: usize| {
        let pairs = (n - 1) * (n - 2) / 2;
        (STALL_PER_WAYPOINT * n)
            .max(MIN_STALL)
            .min(STALL_PER_EDGE_PAIR * pairs)
    };
    for _ in 0..attempts {
        if path.len() < 3 || Instant::now() >= deadline || fruitless >= stall(path.len()) {
            break;
        }
        fruitless += 1;
        // Half the partial moves go all the way, half part of the way.
        let keep = if rng.random::<bool>() {
            0.0
        } else {
            rng.random_range(0.2..0.8)
        };
        let kind = match rng.random_range(0..if full { 4 } else { 3 }) {
            0 => ShortcutKind::Whole,
            1 => ShortcutKind::Translation(keep),
            2 => ShortcutKind::Rotation(keep),
            _ => ShortcutKind::Twist(rng.random_range(0..3)),
        };
        let Some((i, a, j, b)) = pick(space, &path, rng) else {
            continue;
        };
        let mut old = vec![a];
        old.extend_from_slice(&path[i + 1..=j]);
        old.push(b);
        let new = straighten(space, &old, kind);
        let gain = metric_length(space, &old) - metric_length(space, &new);
        if gain <= metric_length(space, &old) * 1e-9
            || gain < MIN_GAIN_OF_PATH * metric_length(space, &path)
        {
            continue;
        }
        if all_free(checker, &new) {
            path = splice(&path, i, &new, j);
            fruitless = 0;
        }
    }
    path
}

/// The segment `pts` (first and last kept) with the chosen coordinates
/// straightened: interior point k gets the straight line's value at the
/// fraction of the old segment's metric length it had reached.
pub(super) fn straighten(space: &StateSpace, pts: &[State], kind: ShortcutKind) -> Vec<State> {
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
        out.push(unit(match kind {
            ShortcutKind::Translation(keep) => State {
                centre: line.centre + (w[1].centre - line.centre) * keep,
                ..w[1]
            },
            ShortcutKind::Rotation(keep) if keep > 0.0 => {
                let part = space.interpolate(&line, &space.with_orientation_of(&line, &w[1]), keep);
                space.with_orientation_of(&w[1], &part)
            }
            ShortcutKind::Twist(axis) => State {
                rotation: line.rotation * swing(line.rotation.inverse() * w[1].rotation, axis),
                ..w[1]
            },
            _ => space.with_orientation_of(&w[1], &line),
        }));
    }
    out.push(b);
    out
}

/// Removes twist about each axis of the part's frame from whole suffixes
/// of the path, including its end when the goal still holds there: from
/// waypoint `i` on, every rotation keeps only its swing relative to
/// waypoint `i`'s rotation. This is how a spin the planner picked up on
/// the way to a region goal, and carried into the goal, goes away (a
/// partial shortcut never moves the path's end). Kept when cheaper and
/// every edge of the new suffix is `Free`; with locked rotations, nothing.
pub fn untwist_suffixes(
    checker: &mut Checker<'_>,
    goal: &dyn Goal,
    mut path: Vec<State>,
    deadline: Instant,
) -> Vec<State> {
    let space = checker.space();
    if !matches!(space.rotations(), Rotations::Full) {
        return path;
    }
    for axis in 0..3 {
        let mut i = 0;
        // Where the last suffix failed (a path edge index): the next
        // suffix, much like it, is checked there first.
        let mut hint = 0usize;
        while i + 1 < path.len() {
            if Instant::now() >= deadline {
                return path;
            }
            let base = path[i].rotation;
            let mut suffix: Vec<State> = path[i..]
                .iter()
                .map(|s| {
                    unit(State {
                        rotation: base * swing(base.inverse() * s.rotation, axis),
                        ..*s
                    })
                })
                .collect();
            suffix[0] = path[i];
            // A single-state goal's end never moves, even within tolerance.
            let end_ok =
                goal.is_region() && suffix.last().is_some_and(|e| goal.is_satisfied(checker, e));
            if !end_ok {
                // Keep the end as it is; the edge into it changes instead.
                if let (Some(e), Some(&old)) = (suffix.last_mut(), path.last()) {
                    *e = old;
                }
            }
            // Once a suffix is untwisted, the later suffixes of the same axis
            // differ from it by rounding only: the gain threshold keeps them
            // from being certified again for nothing.
            let gain = metric_length(space, &path[i..]) - metric_length(space, &suffix);
            let worth = gain > 0.0 && gain >= MIN_GAIN_OF_PATH * metric_length(space, &path);
            let blocked = if worth {
                first_blocked(checker, &suffix, hint.saturating_sub(i))
            } else {
                Some(0)
            };
            if let (true, Some(k)) = (worth, blocked) {
                hint = i + k;
            }
            if blocked.is_none() {
                path.truncate(i);
                path.extend(suffix);
            }
            i += 1;
        }
    }
    path
}

/// The swing of `q` about the unit axis `axis` (of the frame `q` acts in):
/// `q` = swing · twist with the twist about `axis` (swing-twist
/// decomposition). A twist of exactly a half turn has no unique swing; the
/// rotation is then kept.
fn swing(q: UnitQuaternion<f64>, axis: usize) -> UnitQuaternion<f64> {
    let c = q.quaternion();
    let mut v = Vector3::zeros();
    v[axis] = c.imag()[axis];
    match UnitQuaternion::try_new(Quaternion::from_parts(c.w, v), 1e-12) {
        Some(twist) => q * twist.inverse(),
        None => q,
    }
}

/// Drops waypoints a `Free` edge can skip: from each kept waypoint, the
/// furthest later waypoint it joins, found by bisection.
pub fn remove_redundant(checker: &mut Checker<'_>, path: Vec<State>) -> Vec<State> {
    remove_redundant_until(checker, path, None)
}

/// [`remove_redundant`], stopping at `deadline` if given.
///
/// Why bisection: a raw path has dozens of waypoints, and trying to skip
/// them one at a time certifies ever longer edges from the same waypoint,
/// each from scratch. The direct edge to the path's end is tried first
/// (it often collides, found in a query or two), then bisection between
/// the furthest waypoint known to join and the nearest known not to:
/// about log2(n) certifications per kept waypoint. (Visibility is not
/// monotone along the path, so this finds a furthest joinable waypoint
/// before a blocked one, not always the furthest of all; either way every
/// new edge is certified.)
pub(super) fn remove_redundant_until(
    checker: &mut Checker<'_>,
    mut path: Vec<State>,
    deadline: Option<Instant>,
) -> Vec<State> {
    let mut i = 0;
    while i + 2 < path.len() && deadline.is_none_or(|d| Instant::now() < d) {
        let last = path.len() - 1;
        // `ok` is joined to `i` (the next waypoint always is); `bad` is not,
        // or lies past the end.
        let (mut ok, mut bad) = (i + 1, last + 1);
        while bad - ok > 1 && deadline.is_none_or(|d| Instant::now() < d) {
            let j = if bad > last { last } else { (ok + bad) / 2 };
            if first_blocked(checker, &[path[i], path[j]], 0).is_none() {
                ok = j;
            } else {
                bad = j;
            }
        }
        path.drain(i + 1..ok);
        i += 1;
    }
    path
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::SeedableRng;

    #[test]
    fn swing_and_twist_recompose_and_the_twist_keeps_the_axis() {
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(7);
        for _ in 0..200 {
            let q = crate::space::uniform_rotation(&mut rng);
            for axis in 0..3 {
                let s = swing(q, axis);
                let twist = s.inverse() * q;
                let mut e = Vector3::zeros();
                e[axis] = 1.0;
                // The twist turns about the axis only, so it leaves it be;
                // swing and twist give back q.
                assert!((twist * e - e).norm() < 1e-9);
                assert!((s * twist).angle_to(&q) < 1e-9);
                // The swing moves the axis where q moves it, by the least
                // rotation that does (never more than q's own angle).
                assert!((s * e - q * e).norm() < 1e-9);
                assert!(s.angle() <= q.angle() + 1e-9);
            }
        }
    }
}
