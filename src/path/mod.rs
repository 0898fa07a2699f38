//! Paths: post-processing (shortcuts, a better goal, smoothing, clearance,
//! anytime improvement), whole-path re-validation and certification,
//! resampling, quality measures and the CSV path file.
//!
//! A path is a list of states; consecutive states are joined by the space's
//! interpolation (centre linearly, rotation by slerp about the part's
//! centre), exactly as the planner's edges are. Every step here that
//! changes a path keeps only edges the checker's edge mode returns `Free`
//! for, so the result is certified like a planned path.

mod better_goal;
mod certify;
mod clearance;
mod csv;
mod deflate;
mod optimize;
mod post;
mod quality;
mod relabel;
mod shortcut;
mod smooth;

pub use better_goal::improve_goal;
pub use certify::{
    Certificate, Collision, START_TOLERANCE_PER_RADIUS, START_TOLERANCE_RAD, certify,
};
pub use clearance::{ClearanceReport, edge_keeps, push_clearance};
pub use csv::{
    PathFile, PathFileError, QUATERNION_NORM_TOLERANCE, parse_path_text, read_csv, read_path_file,
    write_csv,
};
pub use deflate::deflate;
pub use optimize::{OptimizeReport, optimize};
pub use post::{PostOptions, Processed, StepReport, post_process};
pub use quality::{PathQuality, quality};
pub use relabel::relabel_symmetric;
pub use shortcut::{ShortcutKind, partial_shortcuts, remove_redundant, simplify, untwist_suffixes};
pub use smooth::smooth;

use crate::geometry::show;
use crate::space::{State, StateSpace};
use crate::validity::Checker;

/// Default number of random shortcut attempts.
pub const DEFAULT_SHORTCUTS: usize = 200;

/// Centre travel (metres) and total rotation (radians) of a path.
#[derive(Debug, Clone, Copy, Default, PartialEq, serde::Serialize)]
pub struct PathLength {
    /// Distance the part's centre travels, summed over the edges, in metres.
    pub centre_m: f64,
    /// Rotation summed over the edges, in radians (the state space's angle
    /// per edge).
    pub rotation_rad: f64,
}

/// Centre travel and total rotation of `path` in `space` (zero for fewer than
/// two states).
pub fn length(space: &StateSpace, path: &[State]) -> PathLength {
    let mut l = PathLength::default();
    for w in path.windows(2) {
        l.centre_m += (w[1].centre - w[0].centre).norm();
        l.rotation_rad += space.angle_between(&w[0], &w[1]);
    }
    l
}

/// Path cost: its length in the state-space metric (|Δcentre| + r·angle
/// per edge), the quantity every post-processing step lowers.
pub fn metric_length(space: &StateSpace, path: &[State]) -> f64 {
    path.windows(2).map(|w| space.distance(&w[0], &w[1])).sum()
}

/// Re-validates every edge of the path with the checker's edge mode.
pub fn validate(checker: &mut Checker<'_>, path: &[State]) -> bool {
    path.first().is_some_and(|s| checker.is_valid(s))
        && path.windows(2).all(|w| checker.verify_edge(&w[0], &w[1]))
}

/// Why a path could not be resampled.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum PathError {
    /// The resolution (metres) is not positive and finite.
    #[error("the path resolution {} m must be positive and finite", show(*.0))]
    BadResolution(f64),
    #[error(
        "a path resolution of {} m would need {rows:.3e} rows (at most {max}): use a coarser resolution", show(*.resolution)
    )]
    /// The resampled path would have more rows than allowed.
    TooManyRows {
        /// The resolution asked for, in metres.
        resolution: f64,
        /// The rows it would need.
        rows: f64,
        /// The most rows allowed.
        max: usize,
    },
}

/// Subdivides each edge so no point of the part moves more than
/// `resolution` between consecutive states; refuses to make more than
/// `max_rows` states.
pub fn resample(
    space: &StateSpace,
    path: &[State],
    resolution: f64,
    max_rows: usize,
) -> Result<Vec<State>, PathError> {
    if !(resolution.is_finite() && resolution > 0.0) {
        return Err(PathError::BadResolution(resolution));
    }
    let pieces = |w: &[State]| (space.distance(&w[0], &w[1]) / resolution).ceil().max(1.0);
    let rows = path.windows(2).map(pieces).sum::<f64>() + 1.0;
    if rows > max_rows as f64 {
        return Err(PathError::TooManyRows {
            resolution,
            rows,
            max: max_rows,
        });
    }
    let mut out = Vec::with_capacity(rows as usize);
    for w in path.windows(2) {
        let n = pieces(w) as usize;
        for k in 0..n {
            out.push(space.interpolate(&w[0], &w[1], k as f64 / n as f64));
        }
    }
    if let Some(last) = path.last() {
        out.push(*last);
    }
    Ok(out)
}

/// Smallest clearance over the given states. Each query is capped at the
/// smallest so far (a capped answer means "at least the cap", which cannot
/// lower the minimum), so most stop early.
pub fn min_clearance(checker: &mut Checker<'_>, states: &[State]) -> f64 {
    let mut best = f64::INFINITY;
    for s in states {
        let (d, capped) = checker.clearance_capped(s, best);
        if !capped {
            best = best.min(d);
        }
    }
    best
}

/// States skipped at most after one query of [`min_clearance_spaced`].
const MAX_SKIP: usize = 16;
/// States the clearance report looks ahead where its step bound proves
/// little ([`min_clearance_along`]).
const LOOK_AHEAD: usize = 64;

/// [`min_clearance`] of `states` no two consecutive of which are more than
/// `spacing` apart (point displacement, as [`resample`] makes them), for
/// fewer queries: a state whose clearance is at least `d` leaves at least
/// `d − k·spacing` to the state `k` further on (no point moved further), so
/// while that stays at or above the smallest so far, those states cannot
/// lower it and are not queried. The answer is still a lower bound on
/// every state's clearance (it can only be the same as or above
/// [`min_clearance`]'s, which also bounds the skipped states' shrunk GJK
/// answers). Each query asks for up to `MAX_SKIP` spacings above the
/// smallest so far.
pub fn min_clearance_spaced(checker: &mut Checker<'_>, states: &[State], spacing: f64) -> f64 {
    let mut best = f64::INFINITY;
    let mut i = 0;
    while i < states.len() {
        let cap = best + MAX_SKIP as f64 * spacing;
        let (d, capped) = checker.clearance_capped(&states[i], cap);
        if !capped {
            best = best.min(d);
        }
        // The states i + 1 ..= i + skip keep at least d − skip·spacing ≥ best.
        let skip = if best.is_finite() && spacing > 0.0 {
            (((d - best) / spacing).floor().max(0.0) as usize).min(MAX_SKIP)
        } else {
            0
        };
        i += 1 + skip;
    }
    best
}

/// [`min_clearance_spaced`] of the states [`resample`] makes of `path`
/// at `spacing` (the same states, without building them), with two more
/// ways to skip:
/// - the waypoints are queried first: a path comes closest at its corners
///   as often as not, and a low smallest-so-far early lets the
///   displacement rule skip more on the way to them;
/// - from any state, the per-shape and per-plane motion bound of certified
///   edges ([`Checker::step_capped`]) proves how far along its edge every
///   shape keeps at least (a hair below) the smallest so far, and the
///   states up to there are skipped. Sliding along a wall does not count
///   against the gap to it, so a peg lifted along the walls of its hole
///   costs a query or two per edge, not one per state (a constant
///   clearance is where the displacement rule of [`min_clearance_spaced`]
///   skips nothing). Tried at an edge's first state, and again wherever
///   the clearance is back above the query's cap after a try that skipped
///   no further than the displacement rule.
///
/// Beside part meshes each state is first bounded cheaply
/// ([`Checker::clearance_bound_capped`]); the exact distance is measured
/// only where that bound could be a new smallest.
///
/// The answer is a lower bound on every one of those states' clearance.
pub fn min_clearance_along(checker: &mut Checker<'_>, path: &[State], spacing: f64) -> f64 {
    min_clearance_along_from(checker, path, spacing, None)
}

/// [`min_clearance_along`] with the first state's clearance known (the
/// start's, which setting a problem up measures): one query fewer, and
/// near contact it is the dearest of them.
pub fn min_clearance_along_from(
    checker: &mut Checker<'_>,
    path: &[State],
    spacing: f64,
    first: Option<f64>,
) -> f64 {
    let space = checker.space();
    // The smallest clearance queried, and the least floor a skip proved.
    let (mut best, mut proved) = (f64::INFINITY, f64::INFINITY);
    let Some(last) = path.len().checked_sub(1) else {
        return best;
    };
    if last == 0 {
        return first.unwrap_or_else(|| checker.clearance(&path[0], f64::INFINITY));
    }
    let cap_of = |best: f64| best + MAX_SKIP as f64 * spacing;
    // Beside part meshes a cheap lower bound goes first: where it cannot
    // be a new smallest (a tessellated peg's foot above its bore's rim,
    // hundreds of triangle pairs all about as near), it serves for the
    // skips, and only states that may lower the smallest pay for the exact
    // distance.
    let bounded = checker.part_has_meshes();
    let query = |checker: &mut Checker<'_>, s: &State, best: f64| {
        let cap = cap_of(best);
        if bounded {
            let (lb, capped) = checker.clearance_bound_capped(s, cap);
            if capped || lb >= best {
                return (lb, capped);
            }
        }
        checker.clearance_capped(s, cap)
    };
    // Each waypoint's (clearance, capped), the first one's known.
    let mut corners = Vec::with_capacity(path.len());
    for (i, w) in path.iter().enumerate() {
        let (d, capped) = match first {
            Some(d) if i == 0 => (d, false),
            _ => query(checker, w, best),
        };
        if !capped {
            best = best.min(d);
        }
        corners.push((d, capped));
    }
    for (e, w) in path.windows(2).enumerate() {
        let n = (space.distance(&w[0], &w[1]) / spacing).ceil().max(1.0) as usize;
        // Each edge's states k/n for k < n; the path's last state closes it
        // (both waypoints, queried above).
        let end = if e + 1 == last { n } else { n - 1 };
        let (mut moving, mut paying) = (false, true);
        // A state measured ahead of the walk (index, answer).
        let mut ahead: Option<(usize, (f64, bool))> = None;
        let mut look = LOOK_AHEAD;
        // The last state measured on this edge (index, clearance).
        let mut last: Option<(usize, f64)> = None;
        let mut k = 0;
        while k <= end {
            let at = |k: usize| space.interpolate(&w[0], &w[1], k as f64 / n as f64);
            let (s, (d, capped)) = if k == 0 {
                (w[0], corners[e])
            } else if k == n {
                (w[1], corners[e + 1])
            } else if let Some((_, known)) = ahead.filter(|&(j, _)| j == k) {
                (at(k), known)
            } else {
                let s = at(k);
                let (d, capped) = query(checker, &s, best);
                if !capped {
                    best = best.min(d);
                }
                (s, (d, capped))
            };
            let mut skip = if best.is_finite() && spacing > 0.0 {
                (((d - best) / spacing).floor().max(0.0) as usize).min(MAX_SKIP)
            } else {
                0
            };
            // Where room came back (a capped answer), a bound that failed
            // before may pay again.
            paying |= capped;
            if paying && best.is_finite() && best > 0.0 && k < end {
                if !moving {
                    checker.set_motion(&w[0], &w[1]);
                    moving = true;
                }
                // A hair below the smallest so far: at exactly it the gap
                // to spend would be zero, and rounding decides.
                let floor = best * (1.0 - 1e-6);
                // One try stands for the rest of the edge's states: mesh
                // pairs may look at many more triangles for it.
                let budget = 16 * crate::collision::STEP_GJK_BUDGET;
                let t = k as f64 / n as f64;
                let step = |checker: &mut Checker<'_>, floor: f64| {
                    let (dt, _) = checker.step_capped_within(&s, floor, 1.0 - t, budget);
                    ((dt * n as f64).floor() as usize).min(end - k)
                };
                let mut more = step(checker, floor);
                // Sliding slowly towards a wall, every state is a new
                // smallest and a bound at it proves next to nothing; one
                // at the clearance some states on proves the way there
                // (measured first) in one go.
                // Where the clearance dips and comes back before there, a
                // nearer look follows (halved at each miss, doubled back
                // at each hit). Not where it falls by more than a quarter
                // of a spacing a state (heading into a rim): the dip is
                // then a few states on, and measuring them is cheaper
                // than looking past it.
                let j = (k + look).min(end);
                let slow = last
                    .is_none_or(|(i, di): (usize, f64)| di - d < 0.25 * spacing * (k - i) as f64);
                let looked = slow && more < MAX_SKIP && j > k + 1 + skip.max(more) && j < n;
                if looked {
                    let (dj, cj) = query(checker, &at(j), best);
                    if !cj {
                        best = best.min(dj);
                    }
                    ahead = Some((j, (dj, cj)));
                    more = more.max(step(checker, best * (1.0 - 1e-6)));
                    look = if k + more >= j {
                        (2 * look).min(LOOK_AHEAD)
                    } else {
                        look / 2
                    };
                }
                let floor = best * (1.0 - 1e-6);
                if more > skip {
                    proved = proved.min(floor);
                    skip = more;
                } else if !looked || look < 2 {
                    paying = false;
                }
            }
            last = Some((k, d));
            k += 1 + skip;
        }
    }
    best.min(proved)
}

/// `s` with its quaternion re-normalised. Slerp and quaternion products
/// let the norm drift by rounding, and the drift compounds over generations
/// of derived states; nalgebra's slerp treats a dot product >= 1 as "same
/// rotation" and would then not turn at all, so the checked motion would
/// differ from the intended one. Every state a step creates goes through
/// here before it is checked.
pub(crate) fn unit(s: State) -> State {
    State {
        rotation: nalgebra::UnitQuaternion::new_normalize(s.rotation.into_inner()),
        ..s
    }
}

/// Are all edges from `states[0]` through the rest `Free`? (Each new edge
/// of a post-processing step goes through here.)
fn all_free(checker: &mut Checker<'_>, states: &[State]) -> bool {
    first_blocked(checker, states, 0).is_none()
}

/// The index of an edge of `states` that is not `Free` (edge `k` joins
/// `states[k]` and `states[k + 1]`), or `None` when every edge is.
///
/// Most candidate edges of a shortcut collide, and a collision query at a
/// few interior states finds that far cheaper than certification, so
/// those go first; only edges that pass them are certified. Edge `hint`
/// is looked at first at every stage: a caller trying a run of similar
/// candidates passes where the last one failed, which is where the next
/// one most likely fails too (the order decides only the cost, never the
/// answer).
fn first_blocked(checker: &mut Checker<'_>, states: &[State], hint: usize) -> Option<usize> {
    let edges = states.len().saturating_sub(1);
    if edges == 0 {
        return None;
    }
    let hint = hint.min(edges - 1);
    let space = checker.space();
    // No collision at the middle, quarter and three-quarter states of an
    // edge (and the eighths, a sixteenth and a thirty-second beside
    // meshes): a necessary condition for `Free`, not a proof.
    let plausible = |checker: &mut Checker<'_>, k: usize, t: f64| {
        checker.is_valid(&space.interpolate(&states[k], &states[k + 1], t))
    };
    // Beside meshes, where a certified step costs some twenty collision
    // queries (among primitives a few), the eighths too: callgrind, the
    // same paths, bore-cad -26 to -31 %, bore-fine -15 %, while on the
    // SM-465's primitives they cost about 1 %. Then near the start, last
    // (only edges that passed the rest pay for them): a new end tried from
    // a point on the path leaves it sideways and meets a bore's rim within
    // a few hundredths of the edge, where the step bound beside the
    // contact spends its whole budget (a 384-gon: 4 ms for one edge);
    // bore-cad -16 %, 96-gons -27 %, 384-gons -29 %, sm465-mesh level.
    const AT: [f64; 9] = [0.5, 0.25, 0.75, 0.125, 0.375, 0.625, 0.875, 0.0625, 0.03125];
    let at = &AT[..if checker.has_meshes() { 9 } else { 3 }];
    if !at.iter().all(|&t| plausible(checker, hint, t))
        || !checker.edge_is_free(&states[hint], &states[hint + 1])
    {
        return Some(hint);
    }
    let rest = || (0..edges).filter(|&k| k != hint);
    for &t in at {
        if let Some(k) = rest().find(|&k| !plausible(checker, k, t)) {
            return Some(k);
        }
    }
    rest().find(|&k| !checker.edge_is_free(&states[k], &states[k + 1]))
}
