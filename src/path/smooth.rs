//! Corner cutting (Chaikin-style vertex replacement): a waypoint where the
//! path turns is replaced by two points on its edges, joined by a straight
//! edge. By the triangle inequality every cut shortens the path, the two
//! new points lie on already-certified edges, and only the new joining edge
//! needs a check; the ends never move, so the path still ends in the goal.

use std::time::Instant;

use crate::space::State;
use crate::validity::Checker;

/// Fractions of the adjacent edges cut away, tried largest first.
const CUTS: [f64; 3] = [0.5, 0.25, 0.1];
/// Cuts gaining less than this share of the path's length are not worth
/// their extra waypoint.
const MIN_GAIN: f64 = 1e-4;

/// Up to `passes` passes of corner cutting over every interior waypoint,
/// stopping early when a pass gains nothing or at `deadline`.
pub fn smooth(
    checker: &mut Checker<'_>,
    mut path: Vec<State>,
    passes: usize,
    deadline: Instant,
) -> Vec<State> {
    let space = checker.space();
    for _ in 0..passes {
        let total = super::metric_length(space, &path);
        let mut changed = false;
        let mut k = 1;
        while k + 1 < path.len() {
            if Instant::now() >= deadline {
                return path;
            }
            let (p, v, n) = (path[k - 1], path[k], path[k + 1]);
            let old = space.distance(&p, &v) + space.distance(&v, &n);
            let cut = CUTS.iter().find_map(|&h| {
                let c1 = super::unit(space.interpolate(&p, &v, 1.0 - h));
                let c2 = super::unit(space.interpolate(&v, &n, h));
                let new =
                    space.distance(&p, &c1) + space.distance(&c1, &c2) + space.distance(&c2, &n);
                // Collision queries at a few states of the cut first: a cut
                // across an obstacle's edge (a peg's corner at its bore's
                // rim) fails there for a fraction of a certification.
                (old - new > MIN_GAIN * total && super::all_free(checker, &[c1, c2]))
                    .then_some((c1, c2))
            });
            if let Some((c1, c2)) = cut {
                path.splice(k..=k, [c1, c2]);
                changed = true;
                k += 2;
            } else {
                k += 1;
            }
        }
        if !changed {
            break;
        }
    }
    path
}
