//! Convex primitives and the GJK routines every exact query ends in: a pair
//! of convex shapes (a primitive or one mesh triangle on each side).

use nalgebra::Isometry3;
use parry3d_f64::bounding_volume::Aabb;
use parry3d_f64::math::{Mat3, Pose, Vector};
use parry3d_f64::query::details::intersection_test_support_map_support_map_with_params;
use parry3d_f64::query::gjk::{self, CsoPoint, GJKResult, VoronoiSimplex};
use parry3d_f64::shape::{Ball, Capsule, Cuboid, Cylinder, SupportMap, Triangle};

use super::WarmStart;
use super::round::Known;
use crate::geometry::Geometry;

/// A convex primitive as parry holds it. `Copy`, and matched in a closed
/// enum so every GJK call is monomorphised (no `dyn SupportMap`).
#[derive(Debug, Clone, Copy)]
pub enum Convex {
    /// A box, by its half extents.
    Cuboid(Cuboid),
    /// Parry cylinders run along local y; the URDF-z to parry-y turn lives in
    /// the shape's pose (see [`Convex::from_geometry`]).
    Cylinder(Cylinder),
    /// A sphere, centred on its origin.
    Ball(Ball),
    /// Along local z, as URDF capsules are (no pose correction).
    Capsule(Capsule),
}

/// Expands `$body` once per concrete shape type.
macro_rules! with_one {
    ($a:expr, |$g:ident| $body:expr) => {
        match $a {
            Convex::Cuboid($g) => $body,
            Convex::Cylinder($g) => $body,
            Convex::Ball($g) => $body,
            Convex::Capsule($g) => $body,
        }
    };
}
pub(crate) use with_one;

/// Expands `$body` once per pair of concrete shape types.
macro_rules! with_pair {
    ($a:expr, $b:expr, |$g1:ident, $g2:ident| $body:expr) => {
        with_one!($a, |$g1| with_one!($b, |$g2| $body))
    };
}

impl Convex {
    /// The parry shape for a URDF geometry, and the pose correction to
    /// compose after the URDF shape pose. `None` for meshes.
    pub fn from_geometry(g: &Geometry) -> Option<(Convex, Isometry3<f64>)> {
        let plain = |c| Some((c, Isometry3::identity()));
        match g {
            Geometry::Box { size } => plain(Convex::Cuboid(Cuboid::new(Vector::new(
                size.x / 2.0,
                size.y / 2.0,
                size.z / 2.0,
            )))),
            Geometry::Cylinder { radius, length } => Some((
                Convex::Cylinder(Cylinder::new(length / 2.0, *radius)),
                // Rx(+90°) maps parry's y axis onto URDF's z axis.
                Isometry3::rotation(nalgebra::Vector3::x() * std::f64::consts::FRAC_PI_2),
            )),
            Geometry::Sphere { radius } => plain(Convex::Ball(Ball::new(*radius))),
            Geometry::Capsule { radius, length } => {
                plain(Convex::Capsule(Capsule::new_z(length / 2.0, *radius)))
            }
            Geometry::Mesh { .. } => None,
        }
    }

    /// World box of the shape placed at `pose` (tight for each primitive).
    pub fn aabb(&self, pose: &Pose) -> Aabb {
        match self {
            Convex::Cuboid(s) => s.aabb(pose),
            // Exact and closed-form: along each world axis k the cylinder
            // reaches h·|a_k| + r·sqrt(1 − a_k²) from its centre. (Parry's
            // version goes through six support-point queries.)
            Convex::Cylinder(s) => {
                let a = pose.rotation * Vector::Y;
                let reach =
                    |ak: f64| s.half_height * ak.abs() + s.radius * (1.0 - ak * ak).max(0.0).sqrt();
                let half = Vector::new(reach(a.x), reach(a.y), reach(a.z));
                Aabb::new(pose.translation - half, pose.translation + half)
            }
            Convex::Ball(s) => s.aabb(pose),
            Convex::Capsule(s) => s.aabb(pose),
        }
    }

    /// World box of the shape with rotation `r·m` (`r` the base's, `m` the
    /// shape's own) and centre `centre`: [`Self::aabb`] without
    /// quaternions. Padded by a few ulps of its coordinates, so that the
    /// matrix and quaternion roundings (which differ) cannot leave a point
    /// of the shape outside.
    #[inline]
    pub(crate) fn aabb_rotated(&self, r: &Mat3, m: &Mat3, centre: Vector) -> Aabb {
        let mut centre = centre;
        let half = match self {
            Convex::Cuboid(s) => (*r * *m).abs() * s.half_extents,
            Convex::Cylinder(s) => {
                let a = *r * m.y_axis;
                let side = (Vector::ONE - a * a).max(Vector::ZERO);
                a.abs() * s.half_height
                    + Vector::new(side.x.sqrt(), side.y.sqrt(), side.z.sqrt()) * s.radius
            }
            Convex::Ball(s) => Vector::splat(s.radius),
            Convex::Capsule(s) => {
                let rm = *r * *m;
                centre += rm * s.center();
                (rm * (s.segment.b - s.segment.a)).abs() * 0.5 + s.radius
            }
        };
        let pad = (centre.abs().max_element() + half.max_element()) * AABB_PAD_ULPS;
        let half = half + pad;
        Aabb::new(centre - half, centre + half)
    }

    /// Upper bound of |x − c| over the placed shape: its bounding sphere
    /// about its own centre, plus the centre offset.
    pub fn reach_from(&self, pose: &Pose, c: Vector) -> f64 {
        let own = match self {
            Convex::Cuboid(s) => s.half_extents.length(),
            Convex::Cylinder(s) => s.radius.hypot(s.half_height),
            Convex::Ball(s) => s.radius,
            Convex::Capsule(s) => s.half_height() + s.radius,
        };
        (pose.translation - c).length() + own
    }

    /// The placed shape's farthest point along `d` (any length).
    pub fn support_point(&self, pose: &Pose, d: Vector) -> Vector {
        with_one!(self, |g| g.support_point(pose, d))
    }
}

/// [`intersects`] with the pair's separating axis from its last test
/// (zero: none), kept up to date. Why: between the nearby poses of a
/// search or an edge's checks, the axis that separated a pair last time
/// usually still does, and two support points prove it without GJK.
#[inline]
pub fn intersects_warm(
    a: &Convex,
    pa: &Pose,
    b: &Convex,
    pb: &Pose,
    simplex: &mut VoronoiSimplex,
    axis: &mut Vector,
) -> bool {
    let pos12 = pa.inv_mul(pb);
    if let Some(hit) = super::round::intersects(a, b, &pos12) {
        return hit;
    }
    with_pair!(a, b, |g1, g2| {
        // A positive gap along any axis proves the shapes apart.
        if *axis != Vector::ZERO && axis_bracket(&pos12, g1, g2, *axis).0 > 0.0 {
            return false;
        }
        let dir = if *axis != Vector::ZERO {
            *axis
        } else {
            initial_dir(&pos12)
        };
        let (hit, sep) = gjk_intersects(&pos12, g1, g2, simplex, dir);
        *axis = if hit { Vector::ZERO } else { sep };
        hit
    })
}

/// Do two placed primitives overlap (touching counts)?
#[inline]
pub fn intersects(
    a: &Convex,
    pa: &Pose,
    b: &Convex,
    pb: &Pose,
    simplex: &mut VoronoiSimplex,
) -> bool {
    let pos12 = pa.inv_mul(pb);
    if let Some(hit) = super::round::intersects(a, b, &pos12) {
        return hit;
    }
    with_pair!(a, b, |g1, g2| support_maps_intersect(
        &pos12, g1, g2, simplex
    ))
}

/// A lower bound on the distance between two placed primitives (tight to
/// f64 rounding when GJK converges): 0 when they touch or overlap, and `cap`
/// whenever the distance is at least `cap` (GJK stops early).
#[inline]
pub fn distance_capped(
    a: &Convex,
    pa: &Pose,
    b: &Convex,
    pb: &Pose,
    cap: f64,
    simplex: &mut VoronoiSimplex,
    warm: &mut WarmStart,
) -> f64 {
    let pos12 = pa.inv_mul(pb);
    // With a box, the cached axis (two support points) is cheaper than the
    // closed form and answers most queries along an edge; round pairs go
    // to their closed form first (it settles near-parallel sides, where a
    // cached axis would hand them to GJK).
    let boxed = matches!(a, Convex::Cuboid(_)) || matches!(b, Convex::Cuboid(_));
    let known = if boxed {
        if let Some(d) = with_pair!(a, b, |g1, g2| warm_axis_distance(&pos12, g1, g2, cap, warm)) {
            return d;
        }
        super::boxed::distance_capped(a, b, &pos12, cap, warm)
    } else {
        super::round::distance_capped(a, b, &pos12, cap, warm)
    };
    if let Known::Answer(d) = known {
        return d;
    }
    // (A box pair's cached axis was tried above.)
    // A round pair's cached axis next, bracketed by the last nearest
    // points too (see `warm_axis_distance`): the closed form leaves gears
    // side by side (their capsules meet) to GJK.
    let d = with_pair!(a, b, |g1, g2| if boxed {
        gjk_distance(&pos12, g1, g2, cap, simplex, warm, true)
    } else {
        warm_axis_distance(&pos12, g1, g2, cap, warm)
            .unwrap_or_else(|| gjk_distance(&pos12, g1, g2, cap, simplex, warm, true))
    });
    // GJK stalls on near-parallel cylinders, and may call a gap of microns
    // contact; the larger of two proven bounds stands.
    match known {
        Known::Bound(lower, n) if lower > d => {
            (warm.axis, warm.last) = (n, lower);
            lower
        }
        _ => d,
    }
}

/// Along a unit axis `n` (in `g1`'s frame), the support points of the two
/// shapes give a proven lower bound of their distance (the separating-axis
/// gap `n·s2 − n·s1`) and an upper bound (the distance of those two points
/// of the shapes). Every answer stored with an axis is this gap, so that
/// the axis certifies it.
#[inline]
pub(crate) fn axis_bracket<G1: SupportMap, G2: SupportMap>(
    pos12: &Pose,
    g1: &G1,
    g2: &G2,
    n: Vector,
) -> (f64, f64) {
    let (s1, s2) = (g1.local_support_point(n), g2.support_point(pos12, -n));
    (n.dot(s2) - n.dot(s1), (s2 - s1).length())
}

/// The support points of `a` along `n` and of `b` (at `pos12`) along
/// `-n`, in `a`'s frame: [`axis_bracket`]'s gap is `n·s2 − n·s1`.
#[inline]
pub(crate) fn convex_supports(a: &Convex, b: &Convex, pos12: &Pose, n: Vector) -> (Vector, Vector) {
    with_pair!(a, b, |g1, g2| (
        g1.local_support_point(n),
        g2.support_point(pos12, -n)
    ))
}

/// [`axis_bracket`] for two primitives, `b` at `pos12` from `a`.
#[inline]
pub(crate) fn convex_bracket(a: &Convex, b: &Convex, pos12: &Pose, n: Vector) -> (f64, f64) {
    with_pair!(a, b, |g1, g2| axis_bracket(pos12, g1, g2, n))
}

/// GJK intersection test of `g1` (at the identity) and `g2` at `pos12`.
#[inline]
pub(crate) fn support_maps_intersect<G1: SupportMap + Extent, G2: SupportMap + Extent>(
    pos12: &Pose,
    g1: &G1,
    g2: &G2,
    simplex: &mut VoronoiSimplex,
) -> bool {
    let dir = initial_dir(pos12);
    simplex.reset(CsoPoint::from_shapes(pos12, g1, g2, dir));
    gjk_intersects(pos12, g1, g2, simplex, dir).0
}

/// Parry's GJK intersection test from `dir`, on the pair scaled up by
/// [`upscale`] when it is small: (overlap, separating axis).
fn gjk_intersects<G1: SupportMap + Extent, G2: SupportMap + Extent>(
    pos12: &Pose,
    g1: &G1,
    g2: &G2,
    simplex: &mut VoronoiSimplex,
    dir: Vector,
) -> (bool, Vector) {
    let k = upscale(g1.extent().min(g2.extent()));
    if k == 1.0 {
        return intersection_test_support_map_support_map_with_params(
            pos12,
            g1,
            g2,
            simplex,
            Some(dir),
        );
    }
    let pos = scaled_pose(pos12, k);
    let (s1, s2) = (Scaled(g1, k), Scaled(g2, k));
    // The simplex holds points of the unscaled pair: start it afresh.
    simplex.reset(CsoPoint::from_shapes(&pos, &s1, &s2, dir));
    intersection_test_support_map_support_map_with_params(&pos, &s1, &s2, simplex, Some(dir))
}

/// [`distance_capped`] for any two convex support maps, `g1` at the
/// identity and `g2` at `pos12`; `warm` is this pair's cache.
#[inline]
pub(crate) fn support_maps_distance<G1: SupportMap + Extent, G2: SupportMap + Extent>(
    pos12: &Pose,
    g1: &G1,
    g2: &G2,
    cap: f64,
    simplex: &mut VoronoiSimplex,
    warm: &mut WarmStart,
) -> f64 {
    warm_axis_distance(pos12, g1, g2, cap, warm)
        .unwrap_or_else(|| gjk_distance(pos12, g1, g2, cap, simplex, warm, false))
}

/// The answer along the axis that separated this pair at its previous
/// query, when that axis still brackets the distance well enough; `None`
/// when GJK (or a closed form) must look.
#[inline]
fn warm_axis_distance<G1: SupportMap, G2: SupportMap>(
    pos12: &Pose,
    g1: &G1,
    g2: &G2,
    cap: f64,
    warm: &mut WarmStart,
) -> Option<f64> {
    let WarmStart {
        axis,
        last,
        far,
        near,
        ..
    } = warm;
    // The axis that separated this pair at the previous query usually still
    // brackets the distance tightly after the small moves along an edge;
    // then GJK is not needed at all.
    if *axis == Vector::ZERO {
        return None;
    }
    let (lower, mut upper) = axis_bracket(pos12, g1, g2, *axis);
    // The last nearest points, moved with their shapes, are points of both
    // too: on near-parallel faces far nearer each other than the support
    // points (anywhere on a rim) are.
    if let Some([p1, p2]) = *near {
        upper = upper.min((pos12.transform_point(p2) - p1).length());
    }
    if lower >= cap {
        return Some(cap);
    }
    // Accepted when the bracket is tight, or, away from contact, when
    // the bound has not dropped since this pair's last answer. Both are
    // proven bounds; a loose one only shortens steps, which near contact
    // could stall an edge, hence GJK there.
    let slack = 1.0 - WARM_AXIS_SLACK;
    if lower > 0.0 && (lower >= upper * slack || (lower >= *far && lower >= *last * slack)) {
        *last = lower;
        return Some(lower);
    }
    None
}

/// GJK's answer for the pair, with the separating-axis bound that
/// certifies it. Two primitives (`primitives`: a pair with its own cache)
/// start from their cached nearest points and stop at
/// [`CONVERGE_TOLERANCE`]; a mesh triangle against a primitive starts from
/// the cached axis and goes to parry's GJK, which measured faster there
/// (criterion, the SM-465 shaft against its STL case: 96 k against 64 k
/// capped distance queries per second).
///
/// A small pair runs scaled up by [`upscale`] (exactly: a power of two),
/// its cache's lengths with it.
#[inline]
fn gjk_distance<G1: SupportMap + Extent, G2: SupportMap + Extent>(
    pos12: &Pose,
    g1: &G1,
    g2: &G2,
    cap: f64,
    simplex: &mut VoronoiSimplex,
    warm: &mut WarmStart,
    primitives: bool,
) -> f64 {
    let k = upscale(g1.extent().min(g2.extent()));
    if k == 1.0 {
        return gjk_distance_at(pos12, g1, g2, cap, simplex, warm, primitives);
    }
    let scale = |warm: &mut WarmStart, k: f64| {
        warm.last *= k;
        warm.near = warm.near.map(|[p1, p2]| [p1 * k, p2 * k]);
    };
    scale(warm, k);
    let (s1, s2) = (Scaled(g1, k), Scaled(g2, k));
    let d = gjk_distance_at(
        &scaled_pose(pos12, k),
        &s1,
        &s2,
        cap * k,
        simplex,
        warm,
        primitives,
    );
    scale(warm, 1.0 / k);
    d / k
}

/// [`gjk_distance`] at the pair's own scale.
#[inline]
fn gjk_distance_at<G1: SupportMap, G2: SupportMap>(
    pos12: &Pose,
    g1: &G1,
    g2: &G2,
    cap: f64,
    simplex: &mut VoronoiSimplex,
    warm: &mut WarmStart,
    primitives: bool,
) -> f64 {
    let WarmStart {
        axis, last, near, ..
    } = warm;
    let probe = |n: Vector| axis_bracket(pos12, g1, g2, n);
    let start = if *axis != Vector::ZERO {
        *axis
    } else {
        initial_dir(pos12)
    };
    // Any point of each shape makes a point of their difference, so the
    // last nearest pair (moved with its shapes) is a valid start.
    match (*near, primitives) {
        (Some([p1, p2]), true) => simplex.reset(CsoPoint::new(p1, pos12.transform_point(p2))),
        _ => simplex.reset(CsoPoint::from_shapes(pos12, g1, g2, start)),
    }
    *near = None;
    let converged = primitives
        .then(|| converge(pos12, g1, g2, cap, simplex))
        .flatten();
    if let Some((lower, n, pair)) = converged {
        *axis = n;
        if lower >= cap {
            *last = f64::INFINITY;
            return cap;
        }
        *near = Some([pair[0], pos12.inverse_transform_point(pair[1])]);
        *last = lower;
        return lower;
    }
    if primitives {
        // `converge` gave up: parry's GJK afresh.
        simplex.reset(CsoPoint::from_shapes(pos12, g1, g2, start));
    }
    match gjk::closest_points(pos12, g1, g2, cap, true, simplex) {
        GJKResult::Intersection => 0.0,
        // GJK's witness distance is an upper bound, and parry returns it
        // unconverged when GJK stalls (up to 1.2 % high in f64 on
        // near-parallel cylinder faces; millimetres in f32, which is why
        // queries run in f64). The separating-axis bound along GJK's axis,
        // or along the witness direction, is a proven lower bound and, in
        // f64, tight to ~1e-7 m in those cases.
        GJKResult::ClosestPoints(p1, p2, dir) => {
            let upper = (p2 - p1).length();
            let (mut lower, _) = probe(dir);
            *axis = dir;
            if let Some(n) = (p2 - p1).try_normalize() {
                let (l, _) = probe(n);
                if l > lower {
                    (lower, *axis) = (l, n);
                }
            }
            *last = lower.clamp(0.0, upper);
            lower.clamp(0.0, upper).min(cap)
        }
        // Beyond the cap: the gap along `dir` exceeded it. Except that
        // parry also answers `NoIntersection` when it gives up after 100
        // iterations, with the x axis whatever the shapes: that answer
        // stands only as far as the gap along the axis proves it. (Probing
        // every answer cost a mesh-heavy run 4 % more instructions.)
        GJKResult::Proximity(dir) | GJKResult::NoIntersection(dir) => {
            *axis = dir;
            let gap = if dir == Vector::X { probe(dir).0 } else { cap };
            if gap >= cap {
                *last = f64::INFINITY;
                cap
            } else {
                *last = gap.max(0.0);
                gap.max(0.0)
            }
        }
    }
}

/// GJK iterations of [`converge`] before leaving the pair to parry's.
const CONVERGE_ITERATIONS: usize = 32;

/// Relative gap between GJK's bounds at which [`converge`] stops. What it
/// costs: a certified step spends the clearance above the floor, so an
/// answer this fraction low shortens a step by this fraction of the
/// clearance, 1 % of the step where the clearance is 1.1 floors.
/// Measured on the SM-465 (callgrind, seeds 1-3, one thread): 1e-4 (the
/// closed forms' [`super::round::TIGHT`]) 94/245/108 M instructions,
/// 1e-3 92/178/105 M, 1e-2 90/178/95 M.
const CONVERGE_TOLERANCE: f64 = 1e-3;

/// GJK from `simplex` (holding one point of the CSO) that stops as soon as
/// the best separating-axis gap seen, a proven lower bound, is within
/// [`CONVERGE_TOLERANCE`] of the simplex's distance, an upper bound, or
/// reaches `cap`. Parry's GJK goes on to a relative 5e-8, and near-parallel
/// faces (gears side by side, a shaft along a wall) converge slowly: each
/// support point is anywhere on a face's rim, and the simplex crawls
/// across the face (30,000 instructions a call on the SM-465, 16
/// iterations to 1e-4). `None` near contact (no positive gap found) or when
/// the simplex stops improving: parry's GJK decides those.
fn converge<G1: SupportMap, G2: SupportMap>(
    pos12: &Pose,
    g1: &G1,
    g2: &G2,
    cap: f64,
    simplex: &mut VoronoiSimplex,
) -> Option<(f64, Vector, [Vector; 2])> {
    let mut proj = simplex.project_origin_and_reduce();
    let mut best: Option<(f64, Vector)> = None;
    for _ in 0..CONVERGE_ITERATIONS {
        // The simplex point nearest the origin is a difference of points
        // of the two shapes: its length bounds the distance from above.
        let (dir, upper) = (-proj).normalize_and_length();
        if !(upper > 0.0 && upper.is_finite()) {
            return None;
        }
        let w = CsoPoint::from_shapes(pos12, g1, g2, dir);
        // The support-point gap along `dir`, shape 1 to shape 2.
        let gap = -dir.dot(w.point);
        if best.is_none_or(|(b, _)| gap > b) {
            best = Some((gap, dir));
        }
        let (lower, n) = best?;
        if lower >= cap {
            return Some((cap, n, nearest_pair(simplex)));
        }
        if lower > 0.0 && upper - lower <= CONVERGE_TOLERANCE * upper {
            return Some((lower, n, nearest_pair(simplex)));
        }
        if !simplex.add_point(w) {
            return None;
        }
        proj = simplex.project_origin_and_reduce();
        if simplex.dimension() == 3 {
            return None;
        }
    }
    None
}

/// The points of the two shapes (shape 1's frame) whose difference is the
/// simplex's point nearest the origin, by its barycentric coordinates.
fn nearest_pair(simplex: &VoronoiSimplex) -> [Vector; 2] {
    let (mut p1, mut p2) = (Vector::ZERO, Vector::ZERO);
    for i in 0..=simplex.dimension() {
        let (w, p) = (simplex.proj_coord(i), simplex.point(i));
        p1 += p.orig1 * w;
        p2 += p.orig2 * w;
    }
    [p1, p2]
}

/// Relative padding of [`Convex::aabb_rotated`]: a few rotations and
/// products, each within an ulp or so.
const AABB_PAD_ULPS: f64 = 16.0 * f64::EPSILON;

/// How far below the upper bound a cached axis's lower bound may be and
/// still be used without GJK (a relative loss of step length, never of
/// safety).
const WARM_AXIS_SLACK: f64 = 0.02;

/// The CSO (A − B) point nearest the origin is its support point along the
/// direction from A to B, so start GJK there.
fn initial_dir(pos12: &Pose) -> Vector {
    let d = pos12.translation;
    d.try_normalize().unwrap_or(Vector::X)
}

/// Pairs whose smaller shape is under this size (metres) run parry's GJK
/// scaled up: its simplex drops a new point within an absolute 2.2e-15 (in
/// squared length, squared area and volume) of the others, which for a
/// part a millimetre across rejects well-formed simplices, so GJK stops
/// early and the proven bound along its axis falls far short (a tenth of
/// the distance, measured on the SM-465 at 1/1000 scale). At this size a
/// triangle of support points is dropped only when its angles are under
/// about 1e-4 rad.
const UPSCALE_BELOW: f64 = 1.0 / 32.0;

/// The power of two by which the GJK routines scale the pair `a`, `b` up
/// (1 for pairs whose smaller shape is at least 1/32 m: parry's GJK has
/// absolute tolerances, which the scaling makes relative for small parts).
pub fn gjk_scale(a: &Convex, b: &Convex) -> f64 {
    with_pair!(a, b, |g1, g2| upscale(g1.extent().min(g2.extent())))
}

/// The power of two that brings `size` into [1, 2) when it is under
/// [`UPSCALE_BELOW`], else 1. Scaling by a power of two is exact, so the
/// scaled query is the same arithmetic with parry's tolerances relative.
pub(crate) fn upscale(size: f64) -> f64 {
    if !(size > 0.0 && size < UPSCALE_BELOW) {
        return 1.0;
    }
    // size in [2^e, 2^(e+1)); far below any model, the exponent is bounded
    // so that the factor stays finite.
    let e = size.log2().floor().max(-1000.0) as i32;
    2f64.powi(-e)
}

fn scaled_pose(pos: &Pose, k: f64) -> Pose {
    Pose::from_parts(pos.translation * k, pos.rotation)
}

/// A support map scaled by a factor about its origin.
struct Scaled<'a, G>(&'a G, f64);

impl<G: SupportMap> SupportMap for Scaled<'_, G> {
    fn local_support_point(&self, dir: Vector) -> Vector {
        self.0.local_support_point(dir) * self.1
    }

    fn local_support_point_toward(&self, dir: Vector) -> Vector {
        self.0.local_support_point_toward(dir) * self.1
    }
}

/// A length typical of a convex shape: the scale at which parry's absolute
/// tolerances meet it (see [`UPSCALE_BELOW`]).
pub(crate) trait Extent {
    fn extent(&self) -> f64;
}

impl Extent for Cuboid {
    fn extent(&self) -> f64 {
        self.half_extents.max_element()
    }
}

impl Extent for Cylinder {
    fn extent(&self) -> f64 {
        self.radius.max(self.half_height)
    }
}

impl Extent for Ball {
    fn extent(&self) -> f64 {
        self.radius
    }
}

impl Extent for Capsule {
    fn extent(&self) -> f64 {
        self.radius + self.half_height()
    }
}

impl Extent for Triangle {
    // The widest side of its box: within a factor of 1.8 of its longest
    // edge, and no root on the way to every mesh triangle's GJK.
    fn extent(&self) -> f64 {
        (self.a.max(self.b).max(self.c) - self.a.min(self.b).min(self.c)).max_element()
    }
}
