//! Two triangles' distance in closed form, in place of GJK. Two meshes
//! meeting along a bore's wall, or a shaft's gears against a case's ribs,
//! leave hundreds of triangle pairs about as near as the nearest; the
//! planes of [`super::facet::triangle_pair_with`] settle the facing ones, and
//! before this every crossing pair cost a GJK run (the tilted bore's
//! booleans were a third of its run time in parry's GJK).
//!
//! The nearest points of two disjoint triangles are a vertex of one and
//! its nearest point on the other, or the nearest points of an edge of
//! each: fifteen candidates. The answer is not the candidates' length but
//! the separating-axis gap along the best candidate's direction (the
//! other triangle's least extent less this one's greatest), a proven lower
//! bound whatever rounding did to the candidates; for the true nearest pair
//! it equals the distance. Triangles that meet have no positive gap along
//! any axis, so they come out at 0 without a crossing test of their own.

use parry3d_f64::math::Vector;
use parry3d_f64::shape::Triangle;

use super::facet::closest_on_triangle;
use super::round::closest_on_segments;

/// The proven gap between the triangles (0 when they touch or cross) and
/// its unit axis from `a` towards `b` (zero when they touch).
pub(super) fn distance(a: &Triangle, b: &Triangle) -> (f64, Vector) {
    let (p, q) = nearest_candidates(a, b);
    match (q - p).try_normalize() {
        Some(u) => {
            let gap = gap_along(a, b, u);
            if gap > 0.0 {
                (gap, u)
            } else {
                (0.0, Vector::ZERO)
            }
        }
        None => (0.0, Vector::ZERO),
    }
}

/// Proven: are the triangles apart? The separating-axis test: either
/// one's plane, or an axis across an edge of each, has them strictly
/// apart. For two proper triangles with no parallel edges those eleven
/// axes are complete, so none parting them means they touch; otherwise
/// (a degenerate triangle, parallel edges, coplanar faces) the nearest
/// candidates' direction decides. `false` for disjoint triangles happens
/// only within rounding of contact.
pub(super) fn apart(a: &Triangle, b: &Triangle) -> bool {
    let na = (a.b - a.a).cross(a.c - a.a);
    let nb = (b.b - b.a).cross(b.c - b.a);
    if parts(a, b, na) || parts(a, b, nb) {
        return true;
    }
    let ea = [a.b - a.a, a.c - a.b, a.a - a.c];
    let eb = [b.b - b.a, b.c - b.b, b.a - b.c];
    // A cross product this small against its edges' lengths is taken as
    // parallel (its axis's gaps would be rounding).
    let mut complete = na != Vector::ZERO && nb != Vector::ZERO;
    for e in ea {
        for f in eb {
            let n = e.cross(f);
            if n.length_squared() <= PARALLEL * e.length_squared() * f.length_squared() {
                complete = false;
            } else if parts(a, b, n) {
                return true;
            }
        }
    }
    !complete && distance(a, b).0 > 0.0
}

/// Squared sine of the angle below which two edges count as parallel.
const PARALLEL: f64 = 1e-20;

/// Are the triangles strictly apart along axis `n` (any length)?
#[inline]
fn parts(a: &Triangle, b: &Triangle, n: Vector) -> bool {
    let ha = [n.dot(a.a), n.dot(a.b), n.dot(a.c)];
    let hb = [n.dot(b.a), n.dot(b.b), n.dot(b.c)];
    let (a_lo, a_hi) = (ha[0].min(ha[1]).min(ha[2]), ha[0].max(ha[1]).max(ha[2]));
    let (b_lo, b_hi) = (hb[0].min(hb[1]).min(hb[2]), hb[0].max(hb[1]).max(hb[2]));
    b_lo > a_hi || a_lo > b_hi
}

/// Along unit `u`: `b`'s least extent less `a`'s greatest.
#[inline]
pub(super) fn gap_along(a: &Triangle, b: &Triangle, u: Vector) -> f64 {
    let top = u.dot(a.a).max(u.dot(a.b)).max(u.dot(a.c));
    let bottom = u.dot(b.a).min(u.dot(b.b)).min(u.dot(b.c));
    bottom - top
}

/// The nearest of the fifteen candidate point pairs (on `a`, on `b`).
fn nearest_candidates(a: &Triangle, b: &Triangle) -> (Vector, Vector) {
    let mut best = (a.a, b.a);
    let mut best_d2 = f64::INFINITY;
    let mut consider = |p: Vector, q: Vector| {
        let d2 = (q - p).length_squared();
        if d2 < best_d2 {
            best_d2 = d2;
            best = (p, q);
        }
    };
    for v in [a.a, a.b, a.c] {
        consider(v, closest_on_triangle(v, b));
    }
    for v in [b.a, b.b, b.c] {
        consider(closest_on_triangle(v, a), v);
    }
    let ea = [(a.a, a.b), (a.b, a.c), (a.c, a.a)];
    let eb = [(b.a, b.b), (b.b, b.c), (b.c, b.a)];
    for &(p0, p1) in &ea {
        for &(q0, q1) in &eb {
            let (p, q) = closest_on_segments(p0, p1, q0, q1);
            consider(p, q);
        }
    }
    best
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::collision::facet::tests::random_unit;
    use parry3d_f64::math::Pose;
    use parry3d_f64::query;
    use rand::{Rng, SeedableRng};

    fn random_pair(rng: &mut impl Rng, i: usize) -> (Triangle, Triangle) {
        let a = Triangle::new(
            random_unit(rng) * 0.05,
            random_unit(rng) * 0.05,
            random_unit(rng) * 0.05,
        );
        let b = match i % 4 {
            // A parallel copy, shrunk and shifted (facing faces).
            0 => {
                let n = (a.b - a.a).cross(a.c - a.a).normalize();
                let mid = (a.a + a.b + a.c) / 3.0;
                let shift = n * rng.random_range(-0.02..0.02) + random_unit(rng) * 0.01;
                let f = rng.random_range(0.2..1.2);
                Triangle::new(
                    mid + (a.a - mid) * f + shift,
                    mid + (a.b - mid) * f + shift,
                    mid + (a.c - mid) * f + shift,
                )
            }
            // Sharing an edge's line, turned about it (a mesh's
            // neighbours, a hinge).
            1 => {
                let axis = (a.b - a.a).normalize();
                let turn =
                    parry3d_f64::math::Rotation::from_axis_angle(axis, rng.random_range(-3.0..3.0));
                let off = axis * rng.random_range(-0.03..0.03) + random_unit(rng) * 1e-3;
                Triangle::new(a.a + off, a.b + off, a.a + turn * (a.c - a.a) + off)
            }
            _ => {
                let shift = random_unit(rng) * rng.random_range(0.0..0.12);
                Triangle::new(
                    random_unit(rng) * 0.05 + shift,
                    random_unit(rng) * 0.05 + shift,
                    random_unit(rng) * 0.05 + shift,
                )
            }
        };
        (a, b)
    }

    // Never above parry's distance (its witness distance is at or above
    // the truth), within a hair below it, and the axis's gap is the
    // answer.
    #[test]
    fn matches_parry_from_below() {
        let mut rng = rand::rngs::StdRng::seed_from_u64(5);
        let (mut touching, mut apart_count) = (0, 0);
        for i in 0..40_000 {
            let (a, b) = random_pair(&mut rng, i);
            let exact = query::distance(&Pose::IDENTITY, &a, &Pose::IDENTITY, &b)
                .expect("supported pair")
                .distance;
            let (d, u) = distance(&a, &b);
            assert!(d <= exact + 1e-12, "{d} above parry's {exact} (case {i})");
            assert!(
                d >= exact * (1.0 - 1e-6) - 1e-10,
                "{d} below parry's {exact} (case {i})"
            );
            if d > 0.0 {
                assert!((u.length() - 1.0).abs() < 1e-12);
                assert!((gap_along(&a, &b, u) - d).abs() < 1e-15, "case {i}");
                apart_count += 1;
            } else {
                touching += 1;
            }
            if d > 0.0 {
                assert!(apart(&a, &b), "a gap but not apart (case {i})");
            }
            if apart(&a, &b) {
                assert!(exact > 0.0, "apart but parry touching (case {i})");
            } else {
                assert!(exact < 1e-12, "touch but parry {exact} apart (case {i})");
            }
        }
        // Both outcomes are exercised.
        assert!(
            touching > 2000 && apart_count > 20_000,
            "{touching} {apart_count}"
        );
    }

    // Zero-area triangles (a repeated vertex, three points on a line), as
    // CAD exports leave among their slivers: never above the distance of
    // sampled point pairs (an upper bound of the truth), and apart only
    // when that is positive.
    #[test]
    fn degenerate_triangles_stay_below_the_distance() {
        let mut rng = rand::rngs::StdRng::seed_from_u64(9);
        let sample = |t: &Triangle, n: usize| {
            let mut out = Vec::new();
            for i in 0..=n {
                for j in 0..=n - i {
                    let (u, v) = (i as f64 / n as f64, j as f64 / n as f64);
                    out.push(t.a + (t.b - t.a) * u + (t.c - t.a) * v);
                }
            }
            out
        };
        for i in 0..2_000 {
            let (a, b) = random_pair(&mut rng, i);
            let a = match i % 3 {
                0 => Triangle::new(a.a, a.b, a.b),
                1 => Triangle::new(a.a, a.b, a.a + (a.b - a.a) * rng.random_range(-1.0..2.0)),
                _ => Triangle::new(a.a, a.a, a.a),
            };
            let (d, _) = distance(&a, &b);
            let (pa, pb) = (sample(&a, 12), sample(&b, 12));
            let upper = pa
                .iter()
                .flat_map(|p| pb.iter().map(move |q| (*q - *p).length()))
                .fold(f64::INFINITY, f64::min);
            assert!(d <= upper + 1e-12, "{d} above sampled {upper} (case {i})");
            if apart(&a, &b) {
                assert!(upper > 0.0, "apart but sampled touching (case {i})");
            }
        }
    }

    // Crossing triangles: one pierces the other's middle, no vertex or edge
    // near the other's edges.
    #[test]
    fn a_triangle_through_another_touches() {
        let a = Triangle::new(
            Vector::new(-1.0, -1.0, 0.0),
            Vector::new(1.0, -1.0, 0.0),
            Vector::new(0.0, 1.0, 0.0),
        );
        let b = Triangle::new(
            Vector::new(0.0, -0.1, -0.5),
            Vector::new(0.0, 0.1, -0.5),
            Vector::new(0.0, 0.0, 0.5),
        );
        assert_eq!(distance(&a, &b).0, 0.0);
        assert!(!apart(&a, &b));
        let lifted = Triangle::new(b.a + Vector::Z, b.b + Vector::Z, b.c + Vector::Z);
        let (d, u) = distance(&a, &lifted);
        assert!((d - 0.5).abs() < 1e-15 && (u - Vector::Z).length() < 1e-15);
        assert!(apart(&a, &lifted));
    }
}
