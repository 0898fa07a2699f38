//! Turning less: a local search that lowers each interior waypoint's share
//! of the path's rotation. A shortcut straightens a whole segment and keeps
//! nothing when the straight version collides anywhere; but the turn a
//! planner leaves at its highest waypoint is usually more than the geometry
//! needs, and a smaller one fits once the centre gives way a little (a part
//! tilted less to clear a wall must sit a little higher or further back).
//! So each try turns the waypoint part of the way towards the rotation its
//! neighbours imply, first in place, then with its centre moved in random
//! directions by up to what that turn moved the part's far points (a move
//! that collides is tried reversed); a try is kept when the path gets
//! shorter in the metric and both new edges are `Free`. The ends never
//! move.
//!
//! Effort: four shares of the turn, twelve moves per share (with their
//! reversals), three passes. Measured on the SM-465's reference pose
//! (rrt-connect, 100 seeds): three shares, eight moves and six passes
//! left a median of 0.913 rad (20 seeds: 0.948), twelve moves 0.898,
//! reversing collided moves as well 0.889 (0.861); three passes instead
//! of six 0.898 (0.870) for 2 % fewer instructions per run; a fourth share
//! (3/4) 0.905 -> 0.892 (0.911 -> 0.873) at the same instructions, +5 % on
//! clutter-room (whose rotation it leaves as it was). The extracted goal
//! and the other problems of `problems/` do not change beyond seed noise.

use std::time::Instant;

use nalgebra::Vector3;
use rand::Rng;

use super::{first_blocked, metric_length, unit};
use crate::space::{State, StateSpace, uniform_rotation};
use crate::validity::Checker;

/// Shares of the excess turn removed, tried in this order per waypoint.
const SHARES: [f64; 4] = [1.0, 0.75, 0.5, 0.25];
/// Centre moves tried per share (besides keeping the centre).
const MOVES: usize = 12;
/// Passes over the path at most.
const PASSES: usize = 3;
/// A waypoint is worth trying when it turns the part this much (radians)
/// beyond the shortest turn between its neighbours.
const MIN_EXCESS: f64 = 1e-3;
/// A pass that shortens the path by less than this share of it ends the
/// step.
const MIN_PASS_GAIN: f64 = 1e-5;

/// Lowers the path's rotation waypoint by waypoint (see the module notes);
/// stops after `PASSES` passes, a pass that gains little, or `deadline`.
pub fn deflate<R: Rng>(
    checker: &mut Checker<'_>,
    mut path: Vec<State>,
    rng: &mut R,
    deadline: Instant,
) -> Vec<State> {
    let space = checker.space();
    for _ in 0..PASSES {
        let before = metric_length(space, &path);
        for k in 1..path.len().saturating_sub(1) {
            if Instant::now() >= deadline {
                return path;
            }
            if let Some(s) = improve(checker, space, &path, k, rng) {
                path[k] = s;
            }
        }
        if before - metric_length(space, &path) < MIN_PASS_GAIN * before {
            break;
        }
    }
    path
}

/// A better waypoint `k`, if one of the tries finds it.
fn improve<R: Rng>(
    checker: &mut Checker<'_>,
    space: &StateSpace,
    path: &[State],
    k: usize,
    rng: &mut R,
) -> Option<State> {
    let (p, v, n) = (path[k - 1], path[k], path[k + 1]);
    let excess =
        space.angle_between(&p, &v) + space.angle_between(&v, &n) - space.angle_between(&p, &n);
    if excess < MIN_EXCESS {
        return None;
    }
    // The neighbours' shortest turn, at the share of the way v lies along
    // the centre's travel (or halfway when the centre stays put).
    let (dp, dn) = ((v.centre - p.centre).norm(), (n.centre - v.centre).norm());
    let s = if dp + dn > 0.0 { dp / (dp + dn) } else { 0.5 };
    let chord = space.interpolate(&p, &n, s);
    let old = space.distance(&p, &v) + space.distance(&v, &n);
    for share in SHARES {
        let turned = unit(space.with_orientation_of(
            &v,
            &space.interpolate(&v, &space.with_orientation_of(&v, &chord), share),
        ));
        let reach = space.radius() * space.angle_between(&v, &turned);
        for m in 0..=MOVES {
            let (cand, mirror) = if m == 0 {
                (turned, None)
            } else {
                let c = shifted(space, &turned, reach * rng.random::<f64>(), rng);
                let back = turned.centre * 2.0 - c.centre;
                (c, Some(State { centre: back, ..c }))
            };
            // A move that is out of bounds, longer, or into an obstacle is
            // often fine reversed (a wall is usually on one side): the
            // mirrored move is tried then. One whose edges are blocked is
            // not (the edges, not the state, were the trouble).
            for cand in std::iter::once(cand).chain(mirror) {
                let new = space.distance(&p, &cand) + space.distance(&cand, &n);
                if !space.in_bounds(&cand) || new >= old * (1.0 - 1e-9) || !checker.is_valid(&cand)
                {
                    continue;
                }
                if first_blocked(checker, &[p, cand, n], 0).is_none() {
                    return Some(cand);
                }
                break;
            }
        }
    }
    None
}

/// `s` with its centre moved by `step` in a random direction (locked axes
/// stay).
fn shifted<R: Rng>(space: &StateSpace, s: &State, step: f64, rng: &mut R) -> State {
    let dir: Vector3<f64> = uniform_rotation(rng) * Vector3::x();
    let mut out = State {
        centre: s.centre + dir * step,
        ..*s
    };
    for (i, free) in space.free_position().iter().enumerate() {
        if !free {
            out.centre[i] = s.centre[i];
        }
    }
    out
}
