//! Closed-form answers for pairs of round primitives (cylinders, capsules,
//! balls), which GJK handles worst: near-parallel cylinder sides stall it.
//! Each such shape is a segment swept by a disc (cylinder) or a ball
//! (capsule, ball), so the direction between the two segments' closest
//! points is a good separating axis; the gap between the shapes' support
//! points along it (parry's support maps, as every cached axis is checked)
//! is a proven lower bound of their distance whatever the rounding in that
//! direction. Points of both shapes found by alternating closest-point
//! projections give an upper bound; when the two meet, GJK is not needed.

use parry3d_f64::math::{Pose, Vector};

use super::convex::convex_bracket;
use super::{Convex, WarmStart};

/// Relative gap below which a bracket counts as tight: the answer is then
/// at most this fraction below the exact distance (a shorter step, never a
/// lost proof). Tilted cylinders keep a second-order gap (radius · tilt²)
/// between the bounds; this accepts it for sub-milliradian tilts.
pub(super) const TIGHT: f64 = 1e-4;

/// Rounding allowance, relative to the coordinates involved (a few dozen
/// operations, each within an ulp): gaps within it of zero are left to GJK,
/// and it pads the capsule-overlap proof.
pub(super) const PAD_ULPS: f64 = 32.0 * f64::EPSILON;

/// Proven gaps below this fraction of the coordinates involved are left to
/// GJK by the boolean test. Parry's GJK intersection test stalls near
/// contact and reports contact across gaps far above its convergence
/// tolerance: up to 1.6e-5 of the coordinates on 95,000 random cylinder
/// pairs with gaps from 1e-7 to 1e-2 (about 2 % of them). Six times that
/// keeps every verdict outside the band parry's (tests/round_bounds.rs).
const INTERSECT_BAND: f64 = 1e-4;

/// Alternating projections after the first pair. They only tighten the
/// upper bound (more answers without GJK), never the proof; the first pair
/// is already exact for parallel sides that overlap lengthwise.
const PROJECTIONS: usize = 2;

/// A round primitive in shape 1's frame: segment `a`–`b`, radius, and
/// whether its ends are flat (a cylinder) rather than round.
#[derive(Clone, Copy)]
pub(super) struct Round {
    pub(super) a: Vector,
    pub(super) b: Vector,
    r: f64,
    flat: bool,
}

impl Round {
    pub(super) fn of(c: &Convex) -> Option<Round> {
        Some(match c {
            Convex::Cylinder(s) => Round {
                a: -Vector::Y * s.half_height,
                b: Vector::Y * s.half_height,
                r: s.radius,
                flat: true,
            },
            Convex::Capsule(s) => Round {
                a: s.segment.a,
                b: s.segment.b,
                r: s.radius,
                flat: false,
            },
            Convex::Ball(s) => Round {
                a: Vector::ZERO,
                b: Vector::ZERO,
                r: s.radius,
                flat: false,
            },
            Convex::Cuboid(_) => return None,
        })
    }

    pub(super) fn placed(self, pose: &Pose) -> Round {
        Round {
            a: *pose * self.a,
            b: *pose * self.b,
            ..self
        }
    }

    /// The point of the core segment (a ball's: its centre) nearest to `x`.
    pub(super) fn nearest_on_core(&self, x: Vector) -> Vector {
        let u = self.b - self.a;
        let uu = u.length_squared();
        if uu > 0.0 {
            self.a + u * ((x - self.a).dot(u) / uu).clamp(0.0, 1.0)
        } else {
            self.a
        }
    }

    /// The point of the (solid) shape nearest to `x`.
    pub(super) fn nearest(&self, x: Vector) -> Vector {
        let u = self.b - self.a;
        let uu = u.length_squared();
        let t = if uu > 0.0 {
            ((x - self.a).dot(u) / uu).clamp(0.0, 1.0)
        } else {
            0.0
        };
        let s = self.a + u * t;
        // A cylinder is a slab times a disc: clamp the axial and the radial
        // parts on their own. A capsule or ball: clamp the offset from the
        // segment's nearest point.
        let w = if self.flat && uu > 0.0 {
            let v = x - self.a;
            v - u * (v.dot(u) / uu)
        } else {
            x - s
        };
        let len = w.length();
        if len > self.r {
            s + w * (self.r / len)
        } else {
            s + w
        }
    }

    pub(super) fn centre(&self) -> Vector {
        (self.a + self.b) * 0.5
    }

    pub(super) fn scale(&self) -> f64 {
        self.a.abs().max_element() + self.b.abs().max_element() + self.r
    }
}

/// Closest points of segments p1–q1 and p2–q2. Near-parallel segments make
/// the solve cancel, so they may be off; they are always points of the
/// segments (parameters clamped), which is all the overlap proof uses.
pub(super) fn closest_on_segments(
    p1: Vector,
    q1: Vector,
    p2: Vector,
    q2: Vector,
) -> (Vector, Vector) {
    let (d1, d2, r) = (q1 - p1, q2 - p2, p1 - p2);
    let (a, e, f) = (d1.length_squared(), d2.length_squared(), d2.dot(r));
    let (s, t) = if a <= 0.0 && e <= 0.0 {
        (0.0, 0.0)
    } else if a <= 0.0 {
        (0.0, (f / e).clamp(0.0, 1.0))
    } else {
        let c = d1.dot(r);
        if e <= 0.0 {
            ((-c / a).clamp(0.0, 1.0), 0.0)
        } else {
            let b = d1.dot(d2);
            let denom = a * e - b * b;
            // Parallel segments: any s works; the clamps below find t and
            // then the best s for it.
            let s = if denom > 0.0 {
                ((b * f - c * e) / denom).clamp(0.0, 1.0)
            } else {
                0.0
            };
            let t = (b * s + f) / e;
            if t < 0.0 {
                ((-c / a).clamp(0.0, 1.0), 0.0)
            } else if t > 1.0 {
                (((b - c) / a).clamp(0.0, 1.0), 1.0)
            } else {
                (s, t)
            }
        }
    };
    (p1 + d1 * s, p2 + d2 * t)
}

/// A separating axis of shapes 1 (at the identity) and 2 (at `pos12`) and
/// the support-point gap along it, with both shapes as rounds and the
/// segments' closest points; `None` for boxes, or when the capsules around
/// the shapes meet (then the segments give no direction worth trying).
struct Apart {
    r1: Round,
    r2: Round,
    /// Shape 2's segment point closest to shape 1's segment (shape 1's
    /// frame): where the search for nearest points starts.
    s2: Vector,
    /// Unit axis from shape 1 to shape 2.
    n: Vector,
    /// `n·s2 − n·s1` over the shapes' support points: a proven lower bound
    /// of their distance when positive.
    gap: f64,
    /// Rounding allowance of the coordinates involved.
    pad: f64,
}

fn apart(a: &Convex, b: &Convex, pos12: &Pose) -> Option<Apart> {
    let r1 = Round::of(a)?;
    let r2 = Round::of(b)?.placed(pos12);
    let (s1, s2) = closest_on_segments(r1.a, r1.b, r2.a, r2.b);
    let v = s2 - s1;
    let len = v.length();
    let pad = PAD_ULPS * (r1.scale() + r2.scale());
    if len - pad <= r1.r + r2.r {
        return None;
    }
    // The segments' closest points are only as good as the near-parallel
    // solve allows (it cancels), so `len − r1 − r2` is no bound by itself;
    // the support gap along the direction found is one for any direction.
    let n = v / len;
    let (gap, _) = convex_bracket(a, b, pos12, n);
    Some(Apart {
        r1,
        r2,
        s2,
        n,
        gap,
        pad,
    })
}

/// Does a proof of separation or overlap exist in closed form?
/// `Some(false)` when the round shapes are proven apart by more than GJK's
/// tolerance, `Some(true)` when two capsules or balls overlap by more than
/// the rounding; `None` when GJK must decide (boxes, cylinders whose
/// capsules meet, and the band around contact).
#[inline]
pub(crate) fn intersects(a: &Convex, b: &Convex, pos12: &Pose) -> Option<bool> {
    if let Some(p) = apart(a, b, pos12) {
        // Near contact parry's GJK test stalls and reports contact where
        // the shapes are apart; leaving that band to GJK keeps the verdicts
        // parry's there (and errs towards contact).
        let band = INTERSECT_BAND * (p.r1.scale() + p.r2.scale());
        return (p.gap > band).then_some(false);
    }
    let (Some(r1), Some(r2)) = (Round::of(a), Round::of(b)) else {
        return None;
    };
    if r1.flat || r2.flat {
        return None;
    }
    // Capsules and balls are exactly their segments' neighbourhoods, and
    // any two points of the segments are at least as far apart as the
    // closest ones: overlap is proven when these are within the radii.
    let r2 = r2.placed(pos12);
    let (s1, s2) = closest_on_segments(r1.a, r1.b, r2.a, r2.b);
    let pad = PAD_ULPS * (r1.scale() + r2.scale());
    ((s2 - s1).length() + pad < r1.r + r2.r).then_some(true)
}

/// What the closed forms know of a round pair's distance.
pub(crate) enum Known {
    /// The capped answer: tight (within [`TIGHT`]) or `cap`. `warm` is set.
    Answer(f64),
    /// A proven lower bound below `cap`, the support-point gap along the
    /// unit axis (shape 1's frame), not known to be tight: GJK may do
    /// better.
    Bound(f64, Vector),
    /// Nothing (boxes, overlapping capsules, or no positive gap).
    Nothing,
}

/// The capped distance of two round shapes when a closed form proves it
/// tightly (within [`TIGHT`]) or proves it at least `cap`. On an answer
/// below `cap`, `warm.axis` is the unit axis in shape 1's frame along
/// which the answer is the support-point gap, and `warm.last` the answer;
/// at `cap` the axis is one along which the gap reaches `cap` (and `last`
/// is left alone, as the cached-axis test does).
#[inline]
pub(crate) fn distance_capped(
    a: &Convex,
    b: &Convex,
    pos12: &Pose,
    cap: f64,
    warm: &mut WarmStart,
) -> Known {
    let Some(p) = apart(a, b, pos12) else {
        return Known::Nothing;
    };
    let (mut n, mut lower) = (p.n, p.gap);
    if lower >= cap {
        warm.axis = n;
        return Known::Answer(cap);
    }
    // Points of both shapes, each the other's nearest: their distance
    // bounds the shapes' from above, and their direction is a second axis
    // to try (better than the segments' at cylinder rims and ends).
    let mut p1 = p.r1.nearest(p.s2);
    let mut p2 = p.r2.nearest(p1);
    for _ in 0..PROJECTIONS {
        p1 = p.r1.nearest(p2);
        p2 = p.r2.nearest(p1);
    }
    let upper = (p2 - p1).length();
    if let Some(m) = (p2 - p1).try_normalize() {
        let (gap, _) = convex_bracket(a, b, pos12, m);
        if gap > lower {
            (n, lower) = (m, gap);
        }
    }
    if lower >= cap {
        warm.axis = n;
        return Known::Answer(cap);
    }
    verdict(lower, upper, n, p.pad, warm)
}

/// What a proven lower bound (the support-point gap along unit `axis`)
/// and the distance `upper` of two points of the shapes say, below the
/// cap: an answer when they meet within [`TIGHT`] (`warm` set), a bound
/// for GJK to improve on, or nothing when the gap is within rounding
/// (`pad`) of contact.
pub(super) fn verdict(
    lower: f64,
    upper: f64,
    axis: Vector,
    pad: f64,
    warm: &mut WarmStart,
) -> Known {
    if lower <= pad {
        return Known::Nothing;
    }
    // Both are points of the shapes up to rounding, so an upper bound
    // below the lower one is rounding too; the smaller stands (still
    // certified by the axis, along which the gap is the larger).
    let lower = lower.min(upper);
    if lower < upper * (1.0 - TIGHT) {
        return Known::Bound(lower, axis);
    }
    warm.axis = axis;
    warm.last = lower;
    Known::Answer(lower)
}
