//! Paths: shortcutting, whole-path re-validation, resampling and export.

use std::io::Write;

use std::time::Instant;

use rand::Rng;

use crate::space::{State, StateSpace};
use crate::validity::{Checker, EdgeCheck};

/// Default number of random shortcut attempts.
pub const DEFAULT_SHORTCUTS: usize = 200;

/// Centre travel (metres) and total rotation (radians) of a path.
#[derive(Debug, Clone, Copy, Default, PartialEq, serde::Serialize)]
pub struct PathLength {
    pub centre_m: f64,
    pub rotation_rad: f64,
}

pub fn length(space: &StateSpace, path: &[State]) -> PathLength {
    let mut l = PathLength::default();
    for w in path.windows(2) {
        l.centre_m += (w[1].centre - w[0].centre).norm();
        l.rotation_rad += space.angle_between(&w[0], &w[1]);
    }
    l
}

fn metric_length(space: &StateSpace, path: &[State]) -> f64 {
    path.windows(2).map(|w| space.distance(&w[0], &w[1])).sum()
}

/// Random shortcuts (each new edge checked by the checker's edge mode),
/// then removal of waypoints whose neighbours see each other.
/// Stops at `deadline` (the run's time limit covers post-processing).
pub fn simplify<R: Rng>(
    checker: &mut Checker<'_>,
    path: &[State],
    attempts: usize,
    rng: &mut R,
    deadline: Instant,
) -> Vec<State> {
    let space = checker.space();
    let mut path = path.to_vec();
    for _ in 0..attempts {
        if path.len() < 3 || Instant::now() >= deadline {
            break;
        }
        // Pick two points on the path (by edge and fraction), and try to
        // join them directly.
        let n = path.len() - 1;
        let (mut i, mut j) = (rng.random_range(0..n), rng.random_range(0..n));
        if i == j {
            continue;
        }
        if i > j {
            std::mem::swap(&mut i, &mut j);
        }
        let (ti, tj) = (rng.random::<f64>(), rng.random::<f64>());
        let a = space.interpolate(&path[i], &path[i + 1], ti);
        let b = space.interpolate(&path[j], &path[j + 1], tj);
        let old = space.distance(&a, &path[i + 1])
            + metric_length(space, &path[i + 1..=j])
            + space.distance(&path[j], &b);
        if space.distance(&a, &b) >= old * (1.0 - 1e-9) {
            continue;
        }
        // The split points lie on already-validated edges; the two partial
        // edges from them are sub-segments of validated edges.
        if checker.check_edge(&a, &b) == EdgeCheck::Free {
            let mut next = path[..=i].to_vec();
            next.push(a);
            next.push(b);
            next.extend_from_slice(&path[j + 1..]);
            next.dedup();
            path = next;
        }
    }
    remove_redundant(checker, path, deadline)
}

fn remove_redundant(
    checker: &mut Checker<'_>,
    mut path: Vec<State>,
    deadline: Instant,
) -> Vec<State> {
    let mut i = 0;
    while i + 2 < path.len() && Instant::now() < deadline {
        if checker.check_edge(&path[i], &path[i + 2]) == EdgeCheck::Free {
            path.remove(i + 1);
        } else {
            i += 1;
        }
    }
    path
}

/// Re-validates every edge of the path with the checker's edge mode.
pub fn validate(checker: &mut Checker<'_>, path: &[State]) -> bool {
    path.first().is_some_and(|s| checker.is_valid(s))
        && path.windows(2).all(|w| checker.verify_edge(&w[0], &w[1]))
}

/// Why a path could not be resampled.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum PathError {
    #[error("the path resolution {0} m must be positive and finite")]
    BadResolution(f64),
    #[error(
        "a path resolution of {resolution} m would need {rows:.3e} rows (at most {max}): use a coarser resolution"
    )]
    TooManyRows {
        resolution: f64,
        rows: f64,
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

/// Smallest clearance over the given states.
pub fn min_clearance(checker: &mut Checker<'_>, states: &[State]) -> f64 {
    states
        .iter()
        .map(|s| checker.clearance(s, f64::INFINITY))
        .fold(f64::INFINITY, f64::min)
}

/// Writes `x,y,z,qx,qy,qz,qw` rows: the world pose of the robot's root link.
pub fn write_csv(out: &mut dyn Write, space: &StateSpace, states: &[State]) -> std::io::Result<()> {
    writeln!(out, "x,y,z,qx,qy,qz,qw")?;
    for s in states {
        let pose = space.root_pose(s);
        let t = pose.translation.vector;
        let q = pose.rotation.quaternion().coords;
        // Rust's float Display is the shortest string that round-trips.
        writeln!(
            out,
            "{},{},{},{},{},{},{}",
            t.x, t.y, t.z, q.x, q.y, q.z, q.w
        )?;
    }
    Ok(())
}
