//! Closed-form brackets for one mesh triangle against a convex primitive
//! or another triangle, tried before GJK. A mesh hole that a part fits
//! leaves hundreds of triangles (a bore's wall, its floor) all about as
//! near as the nearest, and GJK on each cost thousands of instructions;
//! most of them are settled by a plane.
//!
//! Every answer is a separating-axis gap: along a unit axis `u` (from the
//! triangle towards the shape) the shape's least extent (closed form per
//! primitive, about its centre) less the triangle's greatest vertex, which
//! proves the distance at least that, to a few ulps of the coordinates (far
//! below any clearance floor). An upper bound comes from a point of the
//! shape and its nearest point on the triangle; when the two meet the gap
//! is the answer. The axes tried: the triangle's normal (a face against a
//! wall or a floor), for round shapes the direction between the triangle
//! and the shape's axis segment (an edge or a corner of the triangle
//! against a side) and for a cylinder the direction to its end face or
//! rim (the edge of a hole it passes), for boxes the face the triangle
//! lies most beyond, and for two triangles each one's normal and, for
//! faces apart across it, a sideways axis square to it. (What these leave of two triangles goes
//! to the closed form of [`super::tri_pair`], of a primitive to GJK.)

use parry3d_f64::bounding_volume::Aabb;
use parry3d_f64::math::{Mat3, Pose, Vector};
use parry3d_f64::shape::Triangle;

use super::Convex;
use super::round::{Round, TIGHT, closest_on_segments};

/// A direction component within this of zero counts as zero when picking a
/// shape point on a support face (a cylinder's side, a box's face): the
/// point nearest the triangle is taken there, not a corner. Only the upper
/// bound depends on it.
const FLAT: f64 = 1e-9;

/// What the closed forms learnt about a triangle-shape pair.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(super) enum Bracket {
    /// The distance, to [`TIGHT`]: a proven lower bound along the axis.
    Known(f64, Vector),
    /// A proven lower bound only (−∞: none).
    AtLeast(f64),
}

/// A primitive placed in a mesh's frame once per query, so that each
/// triangle costs a few dot products: its centre, its local axes as
/// matrix columns, and its round core when it has one.
pub(super) struct Placed<'a> {
    shape: &'a Convex,
    /// The shape's own origin, and the centre its extents are about (the
    /// same but for an off-centre capsule).
    origin: Vector,
    centre: Vector,
    rot: Mat3,
    /// A capsule's segment (end to end) in the mesh's frame; zero for
    /// other shapes.
    segment: Vector,
    round: Option<Round>,
}

impl<'a> Placed<'a> {
    /// The shape at `pos` (its pose in the mesh's frame).
    pub(super) fn new(shape: &'a Convex, pos: &Pose) -> Self {
        let own = match shape {
            Convex::Capsule(s) => s.center(),
            _ => Vector::ZERO,
        };
        let rot = Mat3::from_quat(pos.rotation);
        let segment = match shape {
            Convex::Capsule(s) => rot * (s.segment.b - s.segment.a),
            _ => Vector::ZERO,
        };
        Placed {
            shape,
            origin: pos.translation,
            centre: *pos * own,
            rot,
            segment,
            round: Round::of(shape).map(|r| r.placed(pos)),
        }
    }

    /// Half the shape's width along unit `n`: its points' largest
    /// `n·(x − centre)`.
    #[inline]
    fn extent(&self, n: Vector) -> f64 {
        // Round shapes need only `n` along their axis (a cylinder's local y,
        // a capsule's segment): one dot product, not the whole turn into
        // the shape's frame (this runs for every node and triangle a mesh
        // query looks at).
        match self.shape {
            Convex::Cuboid(s) => (self.rot.transpose() * n).abs().dot(s.half_extents),
            Convex::Cylinder(s) => {
                let y = self.rot.y_axis.dot(n);
                s.half_height * y.abs() + s.radius * (1.0 - y * y).max(0.0).sqrt()
            }
            Convex::Ball(s) => s.radius,
            Convex::Capsule(s) => self.segment.dot(n).abs() * 0.5 + s.radius,
        }
    }

    /// The gap along unit `u` (pointing from the triangle to the shape)
    /// between the triangle's farthest vertex and the shape's nearest
    /// point: a proven lower bound of their distance.
    #[inline]
    fn gap_along(&self, t: &Triangle, u: Vector) -> f64 {
        let top = u.dot(t.a).max(u.dot(t.b)).max(u.dot(t.c));
        u.dot(self.centre) - self.extent(u) - top
    }

    /// The gap across the triangle's plane (unit normal `n`), and the
    /// normal turned towards the shape: positive when the plane parts
    /// them. (Every primitive is symmetric about its centre, so one
    /// extent serves both sides.)
    #[inline]
    fn face_gap(&self, t: &Triangle, n: Vector) -> (f64, Vector) {
        let (a, b, c) = (n.dot(t.a), n.dot(t.b), n.dot(t.c));
        let (mid, e) = (n.dot(self.centre), self.extent(n));
        let (up, down) = (mid - e - a.max(b).max(c), a.min(b).min(c) - mid - e);
        if up >= down { (up, n) } else { (down, -n) }
    }

    /// A separating-axis gap between the shape and everything in box `b`
    /// (mesh frame), and its axis (from the box towards the shape): the
    /// direction from the box's point nearest the shape's round core (a
    /// cylinder's or capsule's axis, a ball's centre; a box's centre) to
    /// that core point, found by alternating nearest points once from the
    /// box's centre. Across that direction the box lies wholly behind its
    /// nearest point, so the gap is the shape's least extent beyond it: a
    /// proven lower bound of the distance to any triangle in the box, −∞
    /// when the core point lies in the box. Why: a round part in a
    /// close-fitting mesh hole has its own box overlap every box of the
    /// hole's wall, so boxes alone open every node down to the triangles;
    /// across the wall's nearest point to the axis most nodes are apart.
    #[inline]
    pub(super) fn box_gap(&self, b: &Aabb) -> (f64, Vector) {
        let core = match &self.round {
            Some(r) => r.nearest_on_core(r.nearest_on_core(b.center()).clamp(b.mins, b.maxs)),
            None => self.centre,
        };
        let near = core.clamp(b.mins, b.maxs);
        match (core - near).try_normalize() {
            Some(u) => (u.dot(self.centre) - self.extent(u) - u.dot(near), u),
            None => (f64::NEG_INFINITY, Vector::ZERO),
        }
    }

    /// A point of the shape on its support face towards `-u`, the one
    /// nearest `hint` where that face is flat (mesh frame).
    fn support_near(&self, u: Vector, hint: Vector) -> Vector {
        let d = self.rot.transpose() * -u;
        let h = self.rot.transpose() * (hint - self.origin);
        self.origin + self.rot * local_support_near(self.shape, d, h)
    }
}

/// The triangle's unit normal, `None` for a degenerate triangle.
#[inline]
pub(super) fn normal(t: &Triangle) -> Option<Vector> {
    (t.b - t.a).cross(t.c - t.a).try_normalize()
}

/// Proven: does the triangle's plane, or for a round shape the plane
/// across the direction to its axis (for a cylinder also to its end face
/// or rim), separate it from the shape? (Boolean checks skip GJK for such
/// triangles.)
#[inline]
pub(super) fn plane_separates(t: &Triangle, p: &Placed) -> bool {
    // The triangle's own plane first: it is a few dot products, the
    // shape's own axes (a segment-triangle search) only when that fails.
    face_and_axis_gaps(t, p).any(|(gap, _)| gap > 0.0)
}

/// The best bracket the closed forms give for the pair, stopping as soon
/// as a lower bound reaches `best` (the caller's nearest triangle so far).
pub(super) fn bracket(t: &Triangle, p: &Placed, best: f64) -> Bracket {
    let mut lower = f64::NEG_INFINITY;
    if let Some(n) = normal(t) {
        // The normal pointing at the shape, if the plane parts them.
        let (gap, u) = p.face_gap(t, n);
        if gap >= best {
            return Bracket::AtLeast(gap);
        }
        if gap > 0.0 {
            // On a flat support (a side along a wall) the point nearest the
            // triangle's middle usually projects inside it.
            let s = p.support_near(u, (t.a + t.b + t.c) / 3.0);
            let height = u.dot(s - t.a);
            if inside(s - u * height, t, n) && gap >= height * (1.0 - TIGHT) {
                return Bracket::Known(gap, u);
            }
            lower = gap;
        }
    }
    if let Some(r) = &p.round
        && let Some((on_seg, on_tri)) = segment_triangle(r.a, r.b, t)
        && let Some(u) = (on_seg - on_tri).try_normalize()
    {
        let gap = p.gap_along(t, u);
        if gap >= best {
            return Bracket::AtLeast(gap);
        }
        // Along the segment's nearest direction a capsule or a ball
        // reaches the triangle at `on_seg − r·u`; a cylinder at its
        // support point.
        let s = p.support_near(u, on_tri);
        if gap > 0.0 && gap >= point_triangle(s, t) * (1.0 - TIGHT) {
            return Bracket::Known(gap, u);
        }
        lower = lower.max(gap);
        if let Some((gap, u, upper)) = cylinder_end(r, p, t, on_tri) {
            if gap >= best {
                return Bracket::AtLeast(gap);
            }
            if gap > 0.0 && gap >= upper * (1.0 - TIGHT) {
                return Bracket::Known(gap, u);
            }
            lower = lower.max(gap);
        }
    }
    Bracket::AtLeast(lower)
}

/// For a cylinder, the gap along the direction between its solid and the
/// triangle found by alternating nearest points twice from `on_tri`, the
/// axis (from the triangle towards the shape) and the distance of the two
/// points (an upper bound). Why: past either end of its axis a cylinder's
/// nearest point lies on an end face or its rim, and the direction to the
/// axis there is loose (a peg's foot rising past the rim of its bore: a
/// tessellated rim's hundreds of triangles then each went to GJK).
fn cylinder_end(r: &Round, p: &Placed, t: &Triangle, on_tri: Vector) -> Option<(f64, Vector, f64)> {
    if !matches!(p.shape, Convex::Cylinder(_)) {
        return None;
    }
    let mut x = on_tri;
    for _ in 0..2 {
        x = closest_on_triangle(r.nearest(x), t);
    }
    let q = r.nearest(x);
    let u = (q - x).try_normalize()?;
    Some((p.gap_along(t, u), u, (q - x).length()))
}

/// The triangle's plane gap and, for a round shape, the gap along the
/// direction from the triangle to the shape's axis segment (for a
/// cylinder also towards its end face or rim, [`cylinder_end`]), or for a
/// box across its face that the triangle lies most beyond; each with its
/// unit axis (from the triangle towards the shape): proven lower bounds of
/// the distance, and planes a step bound can use (negative gaps: the plane
/// does not part them). Lazily, the plane first: a step bound that the
/// plane already settles (a bore's wall beside a peg lifted along it)
/// never pays for the others.
pub(super) fn face_and_axis_gaps<'a>(t: &'a Triangle, p: &'a Placed<'a>) -> Planes<'a> {
    Planes {
        t,
        p,
        stage: 0,
        near: None,
    }
}

/// The planes of [`face_and_axis_gaps`], each computed when asked for.
pub(super) struct Planes<'a> {
    t: &'a Triangle,
    p: &'a Placed<'a>,
    stage: u8,
    /// The nearest points of a round shape's axis segment and the
    /// triangle, once the axis plane has been asked for.
    near: Option<(Vector, Vector)>,
}

impl Iterator for Planes<'_> {
    type Item = (f64, Vector);

    fn next(&mut self) -> Option<(f64, Vector)> {
        let (t, p) = (self.t, self.p);
        loop {
            self.stage = self.stage.saturating_add(1);
            let plane = match (self.stage, &p.round) {
                (1, _) => normal(t).map(|n| p.face_gap(t, n)),
                (2, Some(r)) => {
                    self.near = segment_triangle(r.a, r.b, t);
                    self.near
                        .and_then(|(on_seg, on_tri)| round_axis(p, t, on_seg, on_tri))
                }
                (2, None) => box_axis(t, p),
                (3, Some(r)) => self
                    .near
                    .and_then(|(_, on_tri)| cylinder_end(r, p, t, on_tri))
                    .map(|(gap, u, _)| (gap, u)),
                (3, None) => None,
                _ => return None,
            };
            if plane.is_some() {
                return plane;
            }
        }
    }
}

/// The gap along the direction from `on_tri` to `on_seg` (the nearest
/// points of the triangle and a round shape's axis segment).
#[inline]
fn round_axis(p: &Placed, t: &Triangle, on_seg: Vector, on_tri: Vector) -> Option<(f64, Vector)> {
    (on_seg - on_tri)
        .try_normalize()
        .map(|u| (p.gap_along(t, u), u))
}

/// A box's own candidate axis against the triangle (unit, from the
/// triangle towards the box) and the gap along it: the face the
/// triangle's middle lies most beyond, or when that one does not part
/// them the best of its three faces on the triangle's side (a long
/// triangle beside a box, a tessellated peg's side along a wall, often has
/// its middle beyond the wrong face). `None` for other shapes (round
/// shapes have [`round_axis`] and [`cylinder_end`]).
fn box_axis(t: &Triangle, p: &Placed) -> Option<(f64, Vector)> {
    match (&p.round, p.shape) {
        (None, Convex::Cuboid(s)) => {
            let local = p.rot.transpose() * ((t.a + t.b + t.c) / 3.0 - p.centre);
            // From the triangle towards the box: against its outward faces.
            let face = |k: usize| {
                let u = p.rot.col(k) * -local[k].signum();
                (p.gap_along(t, u), u)
            };
            // The face the middle lies most beyond first: where it parts
            // them (most pairs), the others are not looked at.
            let first = (local / s.half_extents).abs().max_position();
            let best = face(first);
            if best.0 > 0.0 {
                return Some(best);
            }
            (0..3)
                .filter(|&k| k != first)
                .map(face)
                .chain([best])
                .max_by(|a, b| a.0.total_cmp(&b.0))
        }
        _ => None,
    }
}

/// The best bracket the two triangles' planes give (`b` in `a`'s frame),
/// the axis pointing from `a` to `b`: across either plane, the other's
/// nearest vertex; exact when that vertex projects inside. (Parallel faces
/// of two meshes, a tessellated peg in a bore, meet this way; crossing
/// edges are left to [`super::tri_pair`].)
#[cfg(test)]
pub(super) fn triangle_pair(a: &Triangle, b: &Triangle, best: f64) -> Bracket {
    triangle_pair_with(a, normal(a), b, normal(b), best)
}

/// [`triangle_pair`] with the triangles' unit normals given (`None`:
/// degenerate), as a mesh caches them.
pub(super) fn triangle_pair_with(
    a: &Triangle,
    na: Option<Vector>,
    b: &Triangle,
    nb: Option<Vector>,
    best: f64,
) -> Bracket {
    let mut lower = f64::NEG_INFINITY;
    for (p, np, q, towards_b) in [(a, na, b, 1.0), (b, nb, a, -1.0)] {
        let Some((gap, u, n)) = np.map(|n| across(p, n, q)) else {
            continue;
        };
        if gap >= best {
            return Bracket::AtLeast(gap);
        }
        if gap <= 0.0 {
            continue;
        }
        lower = lower.max(gap);
        for v in [q.a, q.b, q.c] {
            let height = u.dot(v - p.a);
            if height <= gap * (1.0 + TIGHT) && inside(v - u * height, p, n) {
                return Bracket::Known(gap, u * towards_b);
            }
        }
        // Not face to face: the pair is apart across the plane and, maybe,
        // sideways within it.
        let side = sideways(p, q, u);
        if side > 0.0 {
            lower = lower.max(gap.hypot(side));
            if lower >= best {
                return Bracket::AtLeast(lower);
            }
        }
    }
    Bracket::AtLeast(lower)
}

/// The best gap between the triangles along an axis square to unit `u`
/// (one of the six across `u` and an edge), 0 when none parts them. Two
/// gaps along square axes bound the distance by their hypotenuse: every
/// pair of points is at least that far apart along each. A peg's end cap
/// just below the rim of its bore is 0.66 mm under the face around the
/// mouth and 0.5 mm inside it: 0.83 mm apart, where the plane alone proves
/// 0.66 and every other closed form nothing.
#[inline]
fn sideways(p: &Triangle, q: &Triangle, u: Vector) -> f64 {
    sideways_axis(p, q, u).map_or(0.0, |(gap, _)| gap.max(0.0))
}

/// The best gap of [`sideways`] (negative when no axis parts the
/// triangles) and its axis, pointing from `p` to `q`; `None` when every
/// edge lies along `u` (or `u` is zero).
#[inline]
fn sideways_axis(p: &Triangle, q: &Triangle, u: Vector) -> Option<(f64, Vector)> {
    let mut best: Option<(f64, Vector)> = None;
    for e in [
        p.b - p.a,
        p.c - p.b,
        p.a - p.c,
        q.b - q.a,
        q.c - q.b,
        q.a - q.c,
    ] {
        if let Some(v) = u.cross(e).try_normalize() {
            let (lo_p, hi_p) = extent(p, v);
            let (lo_q, hi_q) = extent(q, v);
            for (gap, axis) in [(lo_q - hi_p, v), (lo_p - hi_q, -v)] {
                if best.is_none_or(|(g, _)| gap > g) {
                    best = Some((gap, axis));
                }
            }
        }
    }
    best
}

/// The triangle's least and greatest `v·x`.
#[inline]
fn extent(t: &Triangle, v: Vector) -> (f64, f64) {
    let (a, b, c) = (v.dot(t.a), v.dot(t.b), v.dot(t.c));
    (a.min(b).min(c), a.max(b).max(c))
}

/// The gaps across both triangles' planes (`b` in `a`'s frame; their unit
/// normals given, `None` when degenerate), each with its unit axis
/// pointing from `a` to `b` (negative gaps: that plane does not part them).
pub(super) fn pair_planes(
    a: &Triangle,
    na: Option<Vector>,
    b: &Triangle,
    nb: Option<Vector>,
) -> [Option<(f64, Vector)>; 2] {
    [
        na.map(|n| across(a, n, b)).map(|(gap, u, _)| (gap, u)),
        nb.map(|n| across(b, n, a)).map(|(gap, u, _)| (gap, -u)),
    ]
}

/// The best gap from triangle `p` to triangle `q` along an axis square to
/// `motion` (a unit vector) and to an edge of either ([`sideways_axis`]),
/// and that axis, pointing from `p` to `q`; `None` when `motion` is zero
/// or along every edge. Proven like any plane's gap. Why these planes: a
/// part translated along `motion` approaches no plane parallel to it, so
/// two triangles side by side across the motion (a part's end passing the
/// rim of the hole it leaves) keep their gap whatever their faces say.
#[inline]
pub(super) fn across_motion(p: &Triangle, q: &Triangle, motion: Vector) -> Option<(f64, Vector)> {
    sideways_axis(p, q, motion)
}

/// The gap from triangle `p`'s plane to triangle `q` (proven: `q`'s
/// nearest vertex less `p`'s farthest along the normal), the normal turned
/// towards `q`, and `p`'s unit normal `n` (given).
#[inline]
fn across(p: &Triangle, n: Vector, q: &Triangle) -> (f64, Vector, Vector) {
    let hp = [n.dot(p.a), n.dot(p.b), n.dot(p.c)];
    let hq = [n.dot(q.a), n.dot(q.b), n.dot(q.c)];
    let (p_lo, p_hi) = (hp[0].min(hp[1]).min(hp[2]), hp[0].max(hp[1]).max(hp[2]));
    let (q_lo, q_hi) = (hq[0].min(hq[1]).min(hq[2]), hq[0].max(hq[1]).max(hq[2]));
    if q_lo - p_hi >= p_lo - q_hi {
        (q_lo - p_hi, n, n)
    } else {
        (p_lo - q_hi, -n, n)
    }
}

/// Whether `q`, a point of the triangle's plane, lies in the triangle
/// (`n` its normal).
#[inline]
fn inside(q: Vector, t: &Triangle, n: Vector) -> bool {
    let side = |a: Vector, b: Vector| (b - a).cross(q - a).dot(n) >= 0.0;
    side(t.a, t.b) && side(t.b, t.c) && side(t.c, t.a)
}

/// A point of the shape (local frame) on its support face along `d`, the
/// one nearest `hint` where that face is flat; elsewhere the support point.
fn local_support_near(c: &Convex, d: Vector, hint: Vector) -> Vector {
    let d = d.normalize_or_zero();
    let pick = |di: f64, hi: f64, e: f64| {
        if di.abs() <= FLAT {
            hi.clamp(-e, e)
        } else {
            e.copysign(di)
        }
    };
    match c {
        Convex::Cuboid(s) => {
            let e = s.half_extents;
            Vector::new(
                pick(d.x, hint.x, e.x),
                pick(d.y, hint.y, e.y),
                pick(d.z, hint.z, e.z),
            )
        }
        // Parry's cylinder runs along local y.
        Convex::Cylinder(s) => {
            let y = pick(d.y, hint.y, s.half_height);
            let side = Vector::new(d.x, 0.0, d.z);
            let len = side.length();
            let across = if len <= FLAT {
                let h = Vector::new(hint.x, 0.0, hint.z);
                let l = h.length();
                if l > s.radius { h * (s.radius / l) } else { h }
            } else {
                side * (s.radius / len)
            };
            across + Vector::Y * y
        }
        Convex::Ball(s) => d * s.radius,
        Convex::Capsule(s) => {
            let (a, b) = (s.segment.a, s.segment.b);
            let axis = b - a;
            let len2 = axis.length_squared();
            let along = d.dot(axis);
            let centre = if len2 <= 0.0 {
                a
            } else if along.abs() <= FLAT * len2.sqrt() {
                a + axis * ((hint - a).dot(axis) / len2).clamp(0.0, 1.0)
            } else if along > 0.0 {
                b
            } else {
                a
            };
            centre + d * s.radius
        }
    }
}

/// Distance from `p` to the triangle.
fn point_triangle(p: Vector, t: &Triangle) -> f64 {
    (p - closest_on_triangle(p, t)).length()
}

/// The triangle's point nearest `p`, by the Voronoi region of `p`: a
/// vertex, an edge, or the face.
pub(super) fn closest_on_triangle(p: Vector, t: &Triangle) -> Vector {
    let (a, b, c) = (t.a, t.b, t.c);
    let (ab, ac) = (b - a, c - a);
    let (d1, d2) = (ab.dot(p - a), ac.dot(p - a));
    if d1 <= 0.0 && d2 <= 0.0 {
        return a;
    }
    let (d3, d4) = (ab.dot(p - b), ac.dot(p - b));
    if d3 >= 0.0 && d4 <= d3 {
        return b;
    }
    let (d5, d6) = (ab.dot(p - c), ac.dot(p - c));
    if d6 >= 0.0 && d5 <= d6 {
        return c;
    }
    let vc = d1 * d4 - d3 * d2;
    if vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0 {
        return a + ab * (d1 / (d1 - d3));
    }
    let vb = d5 * d2 - d1 * d6;
    if vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0 {
        return a + ac * (d2 / (d2 - d6));
    }
    let va = d3 * d6 - d5 * d4;
    if va <= 0.0 && d4 >= d3 && d5 >= d6 {
        let w = (d4 - d3) / ((d4 - d3) + (d5 - d6));
        return b + (c - b) * w;
    }
    let sum = va + vb + vc;
    if sum <= 0.0 {
        return a;
    }
    a + ab * (vb / sum) + ac * (vc / sum)
}

/// Closest points of segment p–q and the triangle (on the segment, on the
/// triangle); `None` when the segment crosses the triangle.
fn segment_triangle(p: Vector, q: Vector, t: &Triangle) -> Option<(Vector, Vector)> {
    if let Some(n) = normal(t) {
        let (dp, dq) = (n.dot(p - t.a), n.dot(q - t.a));
        if dp * dq <= 0.0 && dp != dq {
            let x = p + (q - p) * (dp / (dp - dq));
            if (closest_on_triangle(x, t) - x).length() <= 0.0 {
                return None;
            }
        }
    }
    let mut best = (p, closest_on_triangle(p, t));
    let mut consider = |pair: (Vector, Vector)| {
        if (pair.0 - pair.1).length_squared() < (best.0 - best.1).length_squared() {
            best = pair;
        }
    };
    consider((q, closest_on_triangle(q, t)));
    for (e0, e1) in [(t.a, t.b), (t.b, t.c), (t.c, t.a)] {
        consider(closest_on_segments(p, q, e0, e1));
    }
    Some(best)
}

#[cfg(test)]
pub(super) mod tests {
    use super::*;
    use crate::collision::WarmStart;
    use crate::collision::convex::support_maps_distance;
    use crate::collision::convex::with_one;
    use parry3d_f64::query;
    use parry3d_f64::query::gjk::VoronoiSimplex;
    use parry3d_f64::shape::{Ball, Capsule, Cuboid, Cylinder};
    use rand::{Rng, SeedableRng};

    /// A random unit vector (test data of the triangle closed forms).
    pub(in crate::collision) fn random_unit(rng: &mut impl Rng) -> Vector {
        loop {
            let v = Vector::new(
                rng.random_range(-1.0..1.0),
                rng.random_range(-1.0..1.0),
                rng.random_range(-1.0..1.0),
            );
            if let Some(u) = v.try_normalize() {
                return u;
            }
        }
    }

    /// A random triangle, its corners on the sphere of radius 0.05 m about
    /// `centre` (test data of the triangle closed forms).
    pub(in crate::collision) fn random_triangle(rng: &mut impl Rng, centre: Vector) -> Triangle {
        Triangle::new(
            random_unit(rng) * 0.05 + centre,
            random_unit(rng) * 0.05 + centre,
            random_unit(rng) * 0.05 + centre,
        )
    }

    // The gap across the motion is a true separation (every point of `q`
    // is at least that far beyond every point of `p` along the direction),
    // the direction is perpendicular to the motion, and it separates a
    // peg's end from the rim it passes, where both face planes are level
    // with each other.
    #[test]
    fn the_gap_across_the_motion_separates_and_ignores_the_motion() {
        let mut rng = rand::rngs::StdRng::seed_from_u64(11);
        let point = |t: &Triangle, rng: &mut rand::rngs::StdRng| {
            let (mut u, mut v) = (rng.random::<f64>(), rng.random::<f64>());
            if u + v > 1.0 {
                (u, v) = (1.0 - u, 1.0 - v);
            }
            t.a + (t.b - t.a) * u + (t.c - t.a) * v
        };
        let mut found = 0;
        for _ in 0..5_000 {
            let p = random_triangle(&mut rng, Vector::ZERO);
            let shift = random_unit(&mut rng) * rng.random_range(0.0..0.15);
            let q = random_triangle(&mut rng, shift);
            let motion = random_unit(&mut rng);
            let Some((gap, u)) = across_motion(&p, &q, motion) else {
                continue;
            };
            found += 1;
            assert!((u.length() - 1.0).abs() < 1e-12 && u.dot(motion).abs() < 1e-12);
            for _ in 0..20 {
                let (x, y) = (point(&p, &mut rng), point(&q, &mut rng));
                assert!(
                    u.dot(y - x) >= gap - 1e-12,
                    "gap {gap} exceeds a separation"
                );
            }
        }
        assert!(found > 4_900, "{found}");
        // A peg's end cap rising past the face around its bore's mouth:
        // level faces, the gap lies across the rise.
        let (cap, face) = cap_beside_face();
        let (gap, u) = across_motion(&cap, &face, Vector::Z).expect("a direction");
        assert!(
            (gap - 0.0005).abs() < 1e-12 && (u - Vector::X).length() < 1e-12,
            "{gap} {u:?}"
        );
    }

    // A box's gap never exceeds the distance from the shape to the box
    // (parry's, as a cuboid), and a round shape centred in a ring of small
    // boxes, as a close-fitting hole's wall, is parted from every one by
    // the whole distance.
    #[test]
    fn box_gaps_never_exceed_the_distance_and_part_a_ring() {
        let mut rng = rand::rngs::StdRng::seed_from_u64(5);
        let shapes = [
            Convex::Cuboid(Cuboid::new(Vector::new(0.02, 0.01, 0.03))),
            Convex::Cylinder(Cylinder::new(0.03, 0.018)),
            Convex::Ball(Ball::new(0.01)),
            Convex::Capsule(Capsule::new(
                Vector::new(0.0, 0.0, 0.01),
                Vector::new(0.0, 0.02, 0.03),
                0.006,
            )),
        ];
        let mut parted = 0;
        for i in 0..20_000 {
            let c = shapes[i % shapes.len()];
            let rot = parry3d_f64::math::Rotation::from_scaled_axis(random_unit(&mut rng) * 3.0);
            let pos = Pose::from_parts(random_unit(&mut rng) * rng.random_range(0.0..0.05), rot);
            let centre = random_unit(&mut rng) * rng.random_range(0.0..0.1);
            let half = Vector::new(
                rng.random_range(0.0..0.03),
                rng.random_range(0.0..0.03),
                rng.random_range(0.0..0.03),
            );
            let b = Aabb::new(centre - half, centre + half);
            let (gap, u) = Placed::new(&c, &pos).box_gap(&b);
            let cube = Cuboid::new(half);
            let exact = with_one!(&c, |g| query::distance(
                &Pose::from_translation(centre),
                &cube,
                &pos,
                g
            ))
            .expect("supported pair")
            .distance;
            assert!(gap <= exact + 1e-12, "gap {gap} above {exact} (case {i})");
            if gap > 0.0 {
                parted += 1;
                assert!((u.length() - 1.0).abs() < 1e-12);
            }
        }
        assert!(parted > 5_000, "{parted}");
        // A peg (radius 14.5 mm, along z) in a ring of 256 boxes just
        // outside 15 mm: its own box overlaps most of them, a plane parts
        // it from each.
        let peg = Convex::Cylinder(Cylinder::new(0.035, 0.0145));
        let upright = Pose::from_parts(
            Vector::ZERO,
            parry3d_f64::math::Rotation::from_rotation_arc(Vector::Y, Vector::Z),
        );
        let placed = Placed::new(&peg, &upright);
        for k in 0..256 {
            let a = std::f64::consts::TAU * k as f64 / 256.0;
            let at = |a: f64| Vector::new(0.015 * a.cos(), 0.015 * a.sin(), 0.0);
            let step = std::f64::consts::TAU / 256.0;
            let mut b = Aabb::from_points([at(a), at(a + step)]);
            b.maxs.z = 0.03;
            b.mins.z = -0.03;
            let (gap, _) = placed.box_gap(&b);
            // Across the box's point nearest the axis: the whole distance
            // (GJK's witness distance stops at or above it).
            let gjk = query::distance(
                &Pose::from_translation(b.center()),
                &Cuboid::new(b.half_extents()),
                &upright,
                &Cylinder::new(0.035, 0.0145),
            )
            .expect("supported pair")
            .distance;
            assert!(
                gap > 0.0 && gap >= gjk * (1.0 - 1e-6),
                "box {k}: gap {gap}, {gjk}"
            );
        }
    }

    // Against parry's distance (GJK's witness distance: at or above the
    // truth) no answer is higher; a `Known` answer is at most TIGHT below
    // GJK's proven bound.
    #[test]
    fn brackets_never_exceed_the_distance() {
        let mut rng = rand::rngs::StdRng::seed_from_u64(7);
        let shapes = [
            Convex::Cuboid(Cuboid::new(Vector::new(0.02, 0.01, 0.03))),
            Convex::Cylinder(Cylinder::new(0.03, 0.018)),
            Convex::Ball(Ball::new(0.01)),
            Convex::Capsule(Capsule::new_z(0.02, 0.008)),
            // Off its origin, as a capsule from two end points is.
            Convex::Capsule(Capsule::new(
                Vector::new(0.0, 0.0, 0.01),
                Vector::new(0.0, 0.02, 0.03),
                0.006,
            )),
        ];
        let (mut known, mut total) = (0, 0);
        for i in 0..40_000 {
            let c = shapes[i % shapes.len()];
            let t = random_triangle(&mut rng, Vector::ZERO);
            // Poses from touching to well apart, axis-aligned a quarter of
            // the time (where the flat support faces matter).
            let rot = if i % 4 == 0 {
                parry3d_f64::math::Rotation::IDENTITY
            } else {
                parry3d_f64::math::Rotation::from_scaled_axis(random_unit(&mut rng) * 3.0)
            };
            let pos = Pose::from_parts(random_unit(&mut rng) * rng.random_range(0.0..0.12), rot);
            let exact = with_one!(&c, |g| query::distance(&Pose::IDENTITY, &t, &pos, g))
                .expect("supported pair")
                .distance;
            let slack = 1e-12;
            match bracket(&t, &Placed::new(&c, &pos), f64::INFINITY) {
                Bracket::Known(d, u) => {
                    known += 1;
                    assert!(d <= exact + slack, "known {d} above {exact} (case {i})");
                    // GJK's own proven bound (what the query gives without
                    // the closed forms): at most TIGHT above the answer.
                    let mut simplex = VoronoiSimplex::new();
                    let mut warm = WarmStart::default();
                    let gjk = with_one!(&c, |g| support_maps_distance(
                        &pos,
                        &t,
                        g,
                        f64::INFINITY,
                        &mut simplex,
                        &mut warm
                    ));
                    assert!(
                        d >= gjk * (1.0 - TIGHT) - 1e-12,
                        "known {d} below GJK's bound {gjk} (case {i})"
                    );
                    assert!((u.length() - 1.0).abs() < 1e-12);
                }
                Bracket::AtLeast(d) => assert!(d <= exact + slack, "bound {d} above {exact}"),
            }
            if exact > 0.0 {
                total += 1;
            }
            if plane_separates(&t, &Placed::new(&c, &pos)) {
                assert!(exact > 0.0, "plane said apart, parry touching (case {i})");
            }
        }
        // Random triangles rarely face a shape squarely, but some do.
        assert!(known * 20 > total, "{known} of {total} known");
    }

    // Against parry's triangle-triangle distance, as for the primitives.
    #[test]
    fn triangle_pair_brackets_never_exceed_the_distance() {
        let mut rng = rand::rngs::StdRng::seed_from_u64(11);
        let mut known = 0;
        for i in 0..40_000 {
            let a = random_triangle(&mut rng, Vector::ZERO);
            // Half the time a parallel copy of `a`, shrunk and shifted
            // along its normal (facing faces, as in a bore).
            let b = if i % 2 == 0 {
                let n = (a.b - a.a).cross(a.c - a.a).normalize();
                let mid = (a.a + a.b + a.c) / 3.0;
                let shift = n * rng.random_range(-0.02..0.02) + random_unit(&mut rng) * 0.01;
                let f = rng.random_range(0.2..1.2);
                Triangle::new(
                    mid + (a.a - mid) * f + shift,
                    mid + (a.b - mid) * f + shift,
                    mid + (a.c - mid) * f + shift,
                )
            } else {
                let shift = random_unit(&mut rng) * rng.random_range(0.0..0.12);
                random_triangle(&mut rng, shift)
            };
            let exact = query::distance(&Pose::IDENTITY, &a, &Pose::IDENTITY, &b)
                .expect("supported pair")
                .distance;
            match triangle_pair(&a, &b, f64::INFINITY) {
                Bracket::Known(d, u) => {
                    known += 1;
                    assert!(d <= exact + 1e-12, "known {d} above {exact} (case {i})");
                    let mut simplex = VoronoiSimplex::new();
                    let mut warm = WarmStart::default();
                    let gjk = support_maps_distance(
                        &Pose::IDENTITY,
                        &a,
                        &b,
                        f64::INFINITY,
                        &mut simplex,
                        &mut warm,
                    );
                    assert!(
                        d >= gjk * (1.0 - TIGHT) - 1e-12,
                        "known {d} below {gjk} (case {i})"
                    );
                    // The axis points from `a` to `b`: its gap is the answer.
                    let top = u.dot(a.a).max(u.dot(a.b)).max(u.dot(a.c));
                    let bottom = u.dot(b.a).min(u.dot(b.b)).min(u.dot(b.c));
                    assert!((bottom - top - d).abs() < 1e-12, "axis gap (case {i})");
                }
                Bracket::AtLeast(d) => assert!(d <= exact + 1e-12, "bound {d} above {exact}"),
            }
        }
        assert!(known > 4000, "{known} known");
    }

    // A cylinder's foot just above the rim of the hole it leaves: the
    // rim's plane gives only the height, the direction to the axis a
    // diagonal; the direction to the foot's edge gives the distance.
    #[test]
    fn a_cylinders_foot_above_a_rim_is_known_in_closed_form() {
        let peg = Convex::Cylinder(Cylinder::new(0.035, 0.0145));
        // Along z, its foot 0.3 mm above z = 0.
        let pos = Pose::from_parts(
            Vector::new(0.0, 0.0, 0.0353),
            parry3d_f64::math::Rotation::from_rotation_arc(Vector::Y, Vector::Z),
        );
        // A rim triangle in z = 0 from radius 15 mm outwards.
        let rim = Triangle::new(
            Vector::new(0.015, -0.0002, 0.0),
            Vector::new(0.02, -0.001, 0.0),
            Vector::new(0.015, 0.0002, 0.0),
        );
        // From the rim's edge point (15 mm, 0, 0) to the foot's edge.
        let exact = 0.0005f64.hypot(0.0003);
        // (GJK's witness distance stops at or above the truth.)
        let gjk = query::distance(&Pose::IDENTITY, &rim, &pos, &Cylinder::new(0.035, 0.0145))
            .expect("supported pair")
            .distance;
        assert!(gjk >= exact * (1.0 - 1e-9), "{gjk}");
        match bracket(&rim, &Placed::new(&peg, &pos), f64::INFINITY) {
            Bracket::Known(d, _) => assert!(d <= exact + 1e-12 && d >= exact * (1.0 - 1e-6), "{d}"),
            other => panic!("{other:?}"),
        }
        // The step bound's planes include that direction.
        let placed = Placed::new(&peg, &pos);
        let planes: Vec<_> = face_and_axis_gaps(&rim, &placed).collect();
        let (gap, _) = planes[2];
        assert!(gap >= exact * (1.0 - 1e-6) && gap <= exact + 1e-12, "{gap}");
    }

    /// Parallel faces offset sideways: a peg's end cap (z = 0, to x =
    /// 0.0195) just under the face around its bore's mouth (z = 0.00066,
    /// from x = 0.02).
    fn cap_beside_face() -> (Triangle, Triangle) {
        let cap = Triangle::new(
            Vector::new(-0.01, -0.01, 0.0),
            Vector::new(0.0195, -0.01, 0.0),
            Vector::new(0.0195, 0.01, 0.0),
        );
        let face = Triangle::new(
            Vector::new(0.02, -0.01, 0.00066),
            Vector::new(0.05, -0.01, 0.00066),
            Vector::new(0.02, 0.01, 0.00066),
        );
        (cap, face)
    }

    // Parallel faces offset sideways: the plane and a sideways axis
    // together.
    #[test]
    fn parallel_faces_offset_sideways_are_bounded_by_both_gaps() {
        let (cap, face) = cap_beside_face();
        let exact = query::distance(&Pose::IDENTITY, &cap, &Pose::IDENTITY, &face)
            .expect("supported pair")
            .distance;
        let want = 0.00066f64.hypot(0.0005);
        assert!((exact - want).abs() < 1e-12, "{exact}");
        match triangle_pair(&cap, &face, f64::INFINITY) {
            Bracket::AtLeast(d) | Bracket::Known(d, _) => {
                assert!((d - want).abs() < 1e-12, "{d} for {want}")
            }
        }
    }

    // A long triangle beside a box (a tessellated peg's side along a wall
    // of its hole, reaching above the wall's top): its middle lies most
    // beyond the top face, which does not part them; the side face does,
    // by the 0.5 mm gap, and is the axis given.
    #[test]
    fn a_long_triangle_beside_a_box_gets_the_face_that_parts_them() {
        let wall = Convex::Cuboid(Cuboid::new(Vector::new(0.01, 0.035, 0.025)));
        let side = Triangle::new(
            Vector::new(-0.0105, -0.001, -0.02),
            Vector::new(-0.0105, 0.001, 0.07),
            Vector::new(-0.0105, -0.001, 0.07),
        );
        let placed = Placed::new(&wall, &Pose::IDENTITY);
        let (gap, u) = face_and_axis_gaps(&side, &placed)
            .nth(1)
            .expect("a box has faces");
        assert!(
            (gap - 0.0005).abs() < 1e-12 && (u - Vector::X).length() < 1e-12,
            "{gap} {u:?}"
        );
        assert!(plane_separates(&side, &placed));
    }

    // A cylinder standing in a square hole of four wall triangles and a
    // floor: every wall and the floor answered in closed form.
    #[test]
    fn a_peg_beside_a_wall_and_over_a_floor_needs_no_gjk() {
        let peg = Convex::Cylinder(Cylinder::new(0.03, 0.018));
        // URDF z up: parry's cylinder y turned onto z, centre 30.5 mm up.
        let pos = Pose::from_parts(
            Vector::new(0.0005, -0.0003, 0.0305),
            parry3d_f64::math::Rotation::from_rotation_x(std::f64::consts::FRAC_PI_2),
        );
        let wall = Triangle::new(
            Vector::new(0.02, -0.001, 0.0),
            Vector::new(0.02, 0.001, 0.0),
            Vector::new(0.02, 0.0, 0.05),
        );
        match bracket(&wall, &Placed::new(&peg, &pos), f64::INFINITY) {
            Bracket::Known(d, u) => {
                assert!((d - 0.0015).abs() < 1e-12, "{d}");
                assert!((u - Vector::new(-1.0, 0.0, 0.0)).length() < 1e-12);
            }
            b => panic!("wall not known: {b:?}"),
        }
        let floor = Triangle::new(
            Vector::new(0.0, 0.0, 0.0),
            Vector::new(0.02, 0.0, 0.0),
            Vector::new(0.0, 0.02, 0.0),
        );
        match bracket(&floor, &Placed::new(&peg, &pos), f64::INFINITY) {
            Bracket::Known(d, _) => assert!((d - 0.0005).abs() < 1e-12, "{d}"),
            b => panic!("floor not known: {b:?}"),
        }
    }
}
