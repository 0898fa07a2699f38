//! Paths: shortcutting, whole-path re-validation, resampling and export.

use std::io::Write;
use std::path::Path;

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
    remove_redundant(checker, path)
}

fn remove_redundant(checker: &mut Checker<'_>, mut path: Vec<State>) -> Vec<State> {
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

/// Re-validates every edge of the path with the checker's edge mode.
pub fn validate(checker: &mut Checker<'_>, path: &[State]) -> bool {
    path.first().is_some_and(|s| checker.is_valid(s))
        && path.windows(2).all(|w| checker.verify_edge(&w[0], &w[1]))
}

/// Most states [`resample`] is asked to produce by the binary (about
/// 160 MB, and a clearance query each): finer resolutions are an input
/// error rather than a run that exhausts memory or never ends.
pub const MAX_RESAMPLED: f64 = 2e6;

/// How many states [`resample`] returns for this path and resolution, as
/// a float so that absurd resolutions cannot overflow the count.
pub fn resampled_len(space: &StateSpace, path: &[State], resolution: f64) -> f64 {
    let edges: f64 = path
        .windows(2)
        .map(|w| edge_steps(space, &w[0], &w[1], resolution))
        .sum();
    edges + if path.is_empty() { 0.0 } else { 1.0 }
}

fn edge_steps(space: &StateSpace, a: &State, b: &State, resolution: f64) -> f64 {
    (space.distance(a, b) / resolution).ceil().max(1.0)
}

/// Subdivides each edge so no point of the part moves more than
/// `resolution` between consecutive states.
pub fn resample(space: &StateSpace, path: &[State], resolution: f64) -> Vec<State> {
    let mut out = Vec::new();
    for w in path.windows(2) {
        let n = edge_steps(space, &w[0], &w[1], resolution) as usize;
        for k in 0..n {
            out.push(space.interpolate(&w[0], &w[1], k as f64 / n as f64));
        }
    }
    if let Some(last) = path.last() {
        out.push(*last);
    }
    out
}

/// Smallest clearance over the given states.
pub fn min_clearance(checker: &mut Checker<'_>, states: &[State]) -> f64 {
    states
        .iter()
        .map(|s| checker.clearance(s, f64::INFINITY))
        .fold(f64::INFINITY, f64::min)
}

/// Writes `x,y,z,qx,qy,qz,qw` rows: the world pose of the robot's root link.
pub fn write_csv(file: &Path, space: &StateSpace, states: &[State]) -> std::io::Result<()> {
    let mut out = std::io::BufWriter::new(std::fs::File::create(file)?);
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
    out.flush()
}
