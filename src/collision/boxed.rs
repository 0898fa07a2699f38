//! Closed-form distance brackets for pairs with a box: a round primitive
//! (cylinder, capsule, ball) or another box against a box. On the SM-465
//! nearly every GJK call was a shaft cylinder against a case wall, and GJK
//! spends most of its time on simplices that a box's flat faces make easy.
//!
//! Nearest points of a box are a clamp in its frame, and of a round shape a
//! clamp to its segment and radius, so alternating projections between the
//! two shapes find points of both whose distance bounds the shapes' from
//! above. Along their direction, the support-point gap bounds it from below
//! whatever the points' quality; each shape's support point projected onto
//! the other gives a second pair of points, exact when one side's nearest
//! feature is a face (the common case: a shaft beside a wall). When the two
//! bounds meet within [`TIGHT`], GJK is not needed.

use parry3d_f64::math::{Mat3, Pose, Vector};

use super::Convex;
use super::WarmStart;
use super::convex::convex_supports;
use super::round::{Known, PAD_ULPS, Round, TIGHT, verdict};

/// Rounds of (axis, support points, projections) before leaving the pair to
/// GJK. Faces converge in one; edges against edges in two or three.
const ROUNDS: usize = 3;

/// A primitive in shape 1's frame, as far as nearest points go.
enum Solid {
    Round(Round),
    /// A box: rotation and centre in shape 1's frame, half extents.
    Box {
        rot: Mat3,
        centre: Vector,
        half: Vector,
    },
}

impl Solid {
    /// `c` placed at `pose` in shape 1's frame (`None`: shape 1 itself).
    fn of(c: &Convex, pose: Option<&Pose>) -> Option<Solid> {
        match c {
            Convex::Cuboid(s) => {
                let (rot, centre) = match pose {
                    Some(p) => (Mat3::from_quat(p.rotation), p.translation),
                    None => (Mat3::IDENTITY, Vector::ZERO),
                };
                Some(Solid::Box {
                    rot,
                    centre,
                    half: s.half_extents,
                })
            }
            _ => {
                let r = Round::of(c)?;
                Some(Solid::Round(match pose {
                    Some(p) => r.placed(p),
                    None => r,
                }))
            }
        }
    }

    fn nearest(&self, x: Vector) -> Vector {
        match self {
            Solid::Round(r) => r.nearest(x),
            Solid::Box { rot, centre, half } => {
                let local = rot.transpose() * (x - *centre);
                *centre + *rot * local.clamp(-*half, *half)
            }
        }
    }

    fn centre(&self) -> Vector {
        match self {
            Solid::Round(r) => r.centre(),
            Solid::Box { centre, .. } => *centre,
        }
    }

    /// Size of the coordinates involved, for rounding allowances.
    fn scale(&self) -> f64 {
        match self {
            Solid::Round(r) => r.scale(),
            Solid::Box { centre, half, .. } => centre.abs().max_element() + half.max_element(),
        }
    }
}

/// The first pair of points of the two shapes. For a round shape and a
/// box: from the point of the round's segment nearest the box, exact when
/// the round's side is nearest (where alternating projections crawl, the
/// side being almost parallel to a face); else alternating projections from
/// the second shape's centre.
fn start(sa: &Solid, sb: &Solid) -> (Vector, Vector) {
    let from_segment = |r: &Round, rot: &Mat3, centre: Vector, half: Vector| {
        let t = segment_box_nearest(
            rot.transpose() * (r.a - centre),
            rot.transpose() * (r.b - centre),
            half,
        );
        r.a + (r.b - r.a) * t
    };
    match (sa, sb) {
        (Solid::Round(r), Solid::Box { rot, centre, half }) => {
            let q = sb.nearest(from_segment(r, rot, *centre, *half));
            let p1 = sa.nearest(q);
            (p1, sb.nearest(p1))
        }
        (Solid::Box { rot, centre, half }, Solid::Round(r)) => {
            let q = sa.nearest(from_segment(r, rot, *centre, *half));
            let p2 = sb.nearest(q);
            (sa.nearest(p2), p2)
        }
        _ => {
            let p1 = sa.nearest(sb.centre());
            let p2 = sb.nearest(p1);
            let p1 = sa.nearest(p2);
            (p1, sb.nearest(p1))
        }
    }
}

/// The parameter t in [0, 1] of the point of segment p–q (in the box's
/// frame) nearest the box of half extents `half`. The squared distance is
/// convex and piecewise quadratic in t, with pieces between the
/// parameters where a coordinate crosses a face's plane: each piece's
/// minimum is a candidate.
fn segment_box_nearest(p: Vector, q: Vector, half: Vector) -> f64 {
    let d = q - p;
    let sq = |t: f64| {
        let x = p + d * t;
        (x - x.clamp(-half, half)).length_squared()
    };
    let mut cuts = [0.0f64; 8];
    let mut n = 1;
    for k in 0..3 {
        if d[k] != 0.0 {
            for h in [-half[k], half[k]] {
                let t = (h - p[k]) / d[k];
                if t > 0.0 && t < 1.0 {
                    cuts[n] = t;
                    n += 1;
                }
            }
        }
    }
    cuts[n] = 1.0;
    n += 1;
    let cuts = &mut cuts[..n];
    cuts.sort_unstable_by(f64::total_cmp);
    let (mut best_t, mut best) = (0.0, sq(0.0));
    for w in cuts.windows(2) {
        let (t0, t1) = (w[0], w[1]);
        // On this piece each coordinate is below, inside or above the box
        // throughout; the midpoint says which.
        let x = p + d * (0.5 * (t0 + t1));
        let (mut a, mut b) = (0.0, 0.0);
        for k in 0..3 {
            let face = if x[k] > half[k] {
                half[k]
            } else if x[k] < -half[k] {
                -half[k]
            } else {
                continue;
            };
            a += d[k] * d[k];
            b += d[k] * (p[k] - face);
        }
        let t = if a > 0.0 { (-b / a).clamp(t0, t1) } else { t0 };
        let v = sq(t);
        if v < best {
            (best_t, best) = (t, v);
        }
    }
    best_t
}

/// [`super::round::distance_capped`] for pairs with a box (`Nothing` for
/// other pairs): the capped answer when the bounds meet within [`TIGHT`] or
/// the gap reaches `cap` (then `warm` is set as there), else the best
/// proven lower bound and its axis.
#[inline]
pub(crate) fn distance_capped(
    a: &Convex,
    b: &Convex,
    pos12: &Pose,
    cap: f64,
    warm: &mut WarmStart,
) -> Known {
    if !matches!(a, Convex::Cuboid(_)) && !matches!(b, Convex::Cuboid(_)) {
        return Known::Nothing;
    }
    let (Some(sa), Some(sb)) = (Solid::of(a, None), Solid::of(b, Some(pos12))) else {
        return Known::Nothing;
    };
    let pad = PAD_ULPS * (sa.scale() + sb.scale());
    let (mut p1, mut p2) = start(&sa, &sb);
    let mut upper = (p2 - p1).length();
    let (mut lower, mut axis) = (f64::NEG_INFINITY, Vector::ZERO);
    for _ in 0..ROUNDS {
        // Points of both shapes this close: 0 is a safe answer (the pair
        // touches, overlaps or is within rounding of it), as GJK's.
        if upper <= pad {
            return Known::Answer(0.0);
        }
        let n = (p2 - p1) / upper;
        let (s1, s2) = convex_supports(a, b, pos12, n);
        let gap = n.dot(s2) - n.dot(s1);
        if gap >= cap {
            warm.axis = n;
            return Known::Answer(cap);
        }
        if gap > lower {
            (lower, axis) = (gap, n);
        }
        if lower >= upper * (1.0 - TIGHT) {
            break;
        }
        // The next pair of points: the closest of one more alternating
        // projection and of each support point with its nearest point of
        // the other shape (exact when that shape's nearest feature is a
        // face: a shaft beside a wall).
        let x1 = sa.nearest(p2);
        let x2 = sb.nearest(x1);
        (p1, p2, upper) = (x1, x2, (x2 - x1).length());
        for (x1, x2) in [(s1, sb.nearest(s1)), (sa.nearest(s2), s2)] {
            let d = (x2 - x1).length();
            if d < upper {
                (p1, p2, upper) = (x1, x2, d);
            }
        }
    }
    verdict(lower, upper, axis, pad, warm)
}
