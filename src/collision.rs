//! Exact robot-versus-world queries on primitives, calling parry's per-pair
//! GJK routines directly: with a few dozen shapes this beat parry's
//! `Compound` and its dynamic dispatch by about 2× (measured for the SM-465).

use nalgebra::{Isometry3, Point3};
use parry3d_f64::bounding_volume::{Aabb, BoundingVolume};
use parry3d_f64::math::{Pose, Vector};
use parry3d_f64::query::details::intersection_test_support_map_support_map_with_params;
use parry3d_f64::query::gjk::{self, CsoPoint, GJKResult, VoronoiSimplex};
use parry3d_f64::shape::{Ball, Cuboid, Cylinder, SupportMap};

use crate::error::ModelError;
use crate::geometry::{Geometry, within_limit};
use crate::math::{aabb_from_parry, to_parry};
use crate::robot::RigidBodyTree;

/// A convex primitive as parry holds it.
#[derive(Debug, Clone, Copy)]
pub enum Primitive {
    Cuboid(Cuboid),
    /// Parry cylinders run along local y; the URDF-z to parry-y turn lives in
    /// the shape's pose (see [`Primitive::from_geometry`]).
    Cylinder(Cylinder),
    Ball(Ball),
}

/// Relative convergence tolerance of parry's (f64) GJK: sqrt(10·ε).
pub const GJK_EPS_REL: f64 = 4.712e-8;

/// Expands `$body` once per pair of concrete shape types, so every GJK call
/// is monomorphised instead of going through `dyn SupportMap`.
macro_rules! with_pair {
    ($a:expr, $b:expr, |$g1:ident, $g2:ident| $body:expr) => {
        match ($a, $b) {
            (Primitive::Cuboid($g1), Primitive::Cuboid($g2)) => $body,
            (Primitive::Cuboid($g1), Primitive::Cylinder($g2)) => $body,
            (Primitive::Cuboid($g1), Primitive::Ball($g2)) => $body,
            (Primitive::Cylinder($g1), Primitive::Cuboid($g2)) => $body,
            (Primitive::Cylinder($g1), Primitive::Cylinder($g2)) => $body,
            (Primitive::Cylinder($g1), Primitive::Ball($g2)) => $body,
            (Primitive::Ball($g1), Primitive::Cuboid($g2)) => $body,
            (Primitive::Ball($g1), Primitive::Cylinder($g2)) => $body,
            (Primitive::Ball($g1), Primitive::Ball($g2)) => $body,
        }
    };
}

impl Primitive {
    /// The parry shape for a URDF geometry, and the pose correction to
    /// compose after the URDF shape pose. `None` for meshes.
    pub fn from_geometry(g: &Geometry) -> Option<(Primitive, Isometry3<f64>)> {
        match g {
            Geometry::Box { size } => Some((
                Primitive::Cuboid(Cuboid::new(Vector::new(
                    size.x / 2.0,
                    size.y / 2.0,
                    size.z / 2.0,
                ))),
                Isometry3::identity(),
            )),
            Geometry::Cylinder { radius, length } => Some((
                Primitive::Cylinder(Cylinder::new(length / 2.0, *radius)),
                // Rx(+90°) maps parry's y axis onto URDF's z axis.
                Isometry3::rotation(nalgebra::Vector3::x() * std::f64::consts::FRAC_PI_2),
            )),
            Geometry::Sphere { radius } => {
                Some((Primitive::Ball(Ball::new(*radius)), Isometry3::identity()))
            }
            Geometry::Mesh { .. } => None,
        }
    }

    pub fn aabb(&self, pose: &Pose) -> Aabb {
        match self {
            Primitive::Cuboid(s) => s.aabb(pose),
            // Exact and closed-form: along each world axis k the cylinder
            // reaches h·|a_k| + r·sqrt(1 − a_k²) from its centre. (Parry's
            // version goes through six support-point queries.)
            Primitive::Cylinder(s) => {
                let a = pose.rotation * Vector::Y;
                let reach =
                    |ak: f64| s.half_height * ak.abs() + s.radius * (1.0 - ak * ak).max(0.0).sqrt();
                let half = Vector::new(reach(a.x), reach(a.y), reach(a.z));
                Aabb::new(pose.translation - half, pose.translation + half)
            }
            Primitive::Ball(s) => s.aabb(pose),
        }
    }
}

/// Reusable per-query scratch (the `Data` half of a model/data split).
#[derive(Debug, Default)]
pub struct QueryScratch {
    poses: Vec<Pose>,
    aabbs: Vec<Aabb>,
    pairs: Vec<u128>,
    /// Per (robot shape, world shape) pair, row-major.
    warm: Vec<WarmStart>,
    simplex: Option<VoronoiSimplex>,
}

impl QueryScratch {
    pub fn new() -> Self {
        Self::default()
    }
}

/// Do two placed primitives overlap (touching counts)?
pub fn intersects(
    a: &Primitive,
    pa: &Pose,
    b: &Primitive,
    pb: &Pose,
    simplex: &mut VoronoiSimplex,
) -> bool {
    let pos12 = pa.inv_mul(pb);
    with_pair!(a, b, |g1, g2| {
        let dir = initial_dir(&pos12);
        simplex.reset(CsoPoint::from_shapes(&pos12, g1, g2, dir));
        intersection_test_support_map_support_map_with_params(&pos12, g1, g2, simplex, Some(dir)).0
    })
}

/// A lower bound on the distance between two placed primitives (tight to
/// f64 rounding when GJK converges): 0 when they touch or overlap, and `cap`
/// whenever the distance is at least `cap` (GJK stops early).
pub fn distance_capped(
    a: &Primitive,
    pa: &Pose,
    b: &Primitive,
    pb: &Pose,
    cap: f64,
    simplex: &mut VoronoiSimplex,
    warm: &mut WarmStart,
) -> f64 {
    let WarmStart { axis, last } = warm;
    let pos12 = pa.inv_mul(pb);
    with_pair!(a, b, |g1, g2| {
        // Along any unit axis n, the support points of the two shapes give
        // a proven lower bound (the separating-axis gap) and an upper bound
        // (their distance: both are points of the shapes).
        let probe = |n: Vector| {
            let (s1, s2) = (g1.local_support_point(n), g2.support_point(&pos12, -n));
            (n.dot(s2) - n.dot(s1), (s2 - s1).length())
        };
        // The axis that separated this pair at the previous query usually
        // still brackets the distance tightly after the small moves along
        // an edge; then GJK is not needed at all.
        if *axis != Vector::ZERO {
            let (lower, upper) = probe(*axis);
            if lower >= cap {
                return cap;
            }
            // Accepted when the bracket is tight, or, away from contact,
            // when the bound has not dropped since this pair's last answer.
            // Both are proven bounds; a loose one only shortens steps, which
            // near contact could stall an edge, hence GJK there.
            let slack = 1.0 - WARM_AXIS_SLACK;
            if lower > 0.0
                && (lower >= upper * slack || (lower >= WARM_FAR && lower >= *last * slack))
            {
                *last = lower;
                return lower;
            }
        }
        let start = if *axis != Vector::ZERO {
            *axis
        } else {
            initial_dir(&pos12)
        };
        simplex.reset(CsoPoint::from_shapes(&pos12, g1, g2, start));
        match gjk::closest_points(&pos12, g1, g2, cap, true, simplex) {
            GJKResult::Intersection => 0.0,
            // GJK's witness distance is an upper bound, and parry returns
            // it unconverged when GJK stalls (up to 1.2 % high in f64 on
            // near-parallel cylinder faces; millimetres in f32, which is why
            // queries run in f64). The separating-axis bound along GJK's
            // axis, or along the witness direction, is a proven lower bound
            // and, in f64, tight to ~1e-7 m in those cases.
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
            GJKResult::Proximity(dir) | GJKResult::NoIntersection(dir) => {
                *axis = dir;
                *last = f64::INFINITY;
                cap
            }
        }
    })
}

/// Below this gap (metres) a cached axis is used only when its bracket is
/// tight.
const WARM_FAR: f64 = 1e-3;

/// What the previous query of one shape pair left for the next: its
/// separating axis (in the first shape's frame; zero when unknown) and its
/// answer.
#[derive(Debug, Clone, Copy)]
pub struct WarmStart {
    pub axis: Vector,
    pub last: f64,
}

impl Default for WarmStart {
    fn default() -> Self {
        WarmStart {
            axis: Vector::ZERO,
            last: f64::INFINITY,
        }
    }
}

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

/// Lower bound on the distance between anything inside two boxes.
pub fn aabb_distance(a: &Aabb, b: &Aabb) -> f64 {
    let gap = (a.mins - b.maxs).max(b.mins - a.maxs).max(Vector::ZERO);
    gap.length()
}

/// One collision shape of the robot, posed relative to the root link.
#[derive(Debug, Clone)]
pub struct PartShape {
    /// Name of the body (link) the shape belongs to.
    pub link: String,
    pub primitive: Primitive,
    /// Pose in the root-link frame, parry convention (cylinder along y).
    pub pose: Pose,
}

/// The robot as one rigid part: its collision shapes at a fixed joint
/// configuration, relative to the root link. Immutable and shareable.
#[derive(Debug, Clone)]
pub struct RigidPart {
    shapes: Vec<PartShape>,
    /// Centre of the shapes' bounding box in the root-link frame.
    centre: Point3<f64>,
    /// Largest distance from the centre to any point of the part.
    radius: f64,
    /// Bounding box in the root-link frame.
    bounds: (Point3<f64>, Point3<f64>),
}

impl RigidPart {
    /// Collision shapes of `tree` at configuration `q`; meshes are an error
    /// naming the link and file, until mesh support arrives.
    pub fn new(tree: &RigidBodyTree, q: &[f64]) -> Result<Self, ModelError> {
        let mut poses = Vec::new();
        tree.body_poses(&Isometry3::identity(), q, &mut poses)?;
        let mut shapes = Vec::new();
        for spec in tree.collisions() {
            let link = tree.bodies()[spec.body].name.clone();
            let Some((primitive, fix)) = Primitive::from_geometry(&spec.geometry) else {
                let Geometry::Mesh { filename, .. } = &spec.geometry else {
                    unreachable!()
                };
                return Err(ModelError::MeshUnsupported {
                    path: tree.source().to_path_buf(),
                    link,
                    filename: filename.clone(),
                });
            };
            let pose = to_parry(&(poses[spec.body] * spec.origin * fix));
            check_placement(tree, &link, &primitive, &pose)?;
            shapes.push(PartShape {
                link,
                primitive,
                pose,
            });
        }
        if shapes.is_empty() {
            return Err(ModelError::NoCollisionGeometry {
                path: tree.source().to_path_buf(),
            });
        }
        let mut aabb = shapes[0].primitive.aabb(&shapes[0].pose);
        for s in &shapes[1..] {
            aabb.merge(&s.primitive.aabb(&s.pose));
        }
        let (lo, hi) = aabb_from_parry(&aabb);
        let centre = nalgebra::center(&lo, &hi);
        let c = to_parry(&Isometry3::translation(centre.x, centre.y, centre.z)).translation;
        let radius = shapes
            .iter()
            .map(|s| bounding_radius(&s.primitive, &s.pose, c))
            .fold(0.0_f64, f64::max);
        Ok(RigidPart {
            shapes,
            centre,
            radius,
            bounds: (lo, hi),
        })
    }

    pub fn shapes(&self) -> &[PartShape] {
        &self.shapes
    }

    pub fn centre(&self) -> Point3<f64> {
        self.centre
    }

    pub fn radius(&self) -> f64 {
        self.radius
    }

    /// Bounding box in the root-link frame (min, max).
    pub fn local_bounds(&self) -> (Point3<f64>, Point3<f64>) {
        self.bounds
    }

    /// World bounding box of the part at a root-link pose.
    pub fn world_aabb(&self, base: &Isometry3<f64>) -> Aabb {
        let b = to_parry(base);
        let mut aabb = Aabb::new_invalid();
        for s in &self.shapes {
            aabb.merge(&s.primitive.aabb(&(b * s.pose)));
        }
        aabb
    }

    /// Fills the scratch with world poses and boxes of every shape.
    pub(crate) fn place(&self, base: &Isometry3<f64>, scratch: &mut QueryScratch) {
        let b = to_parry(base);
        scratch.poses.clear();
        scratch.aabbs.clear();
        for s in &self.shapes {
            let p = b * s.pose;
            scratch.aabbs.push(s.primitive.aabb(&p));
            scratch.poses.push(p);
        }
    }
}

/// Rejects a shape whose composed pose is not finite or lies, with its
/// extent, beyond [`crate::geometry::MAX_COORDINATE`]: every query after
/// this may then assume coordinates whose squares neither overflow nor
/// lose the clearance floor to rounding.
fn check_placement(
    tree: &RigidBodyTree,
    link: &str,
    primitive: &Primitive,
    pose: &Pose,
) -> Result<(), ModelError> {
    let fail = |what, value| ModelError::BeyondLimit {
        path: tree.source().to_path_buf(),
        link: link.to_string(),
        what,
        value,
    };
    let t = pose.translation;
    if let Some(&v) = [t.x, t.y, t.z].iter().find(|v| !within_limit(**v)) {
        return Err(fail("position coordinate", v));
    }
    let r = pose.rotation;
    if let Some(&v) = [r.x, r.y, r.z, r.w].iter().find(|v| !v.is_finite()) {
        return Err(fail("rotation", v));
    }
    let reach = bounding_radius(primitive, &Pose::IDENTITY, Vector::ZERO);
    let far = t.abs().max_element() + reach;
    if !within_limit(far) {
        return Err(fail("extent", far));
    }
    Ok(())
}

/// Upper bound of |x − c| over the shape, conservative (bounding sphere of
/// each primitive about its own centre, plus the centre offset).
fn bounding_radius(p: &Primitive, pose: &Pose, c: Vector) -> f64 {
    let own = match p {
        Primitive::Cuboid(s) => s.half_extents.length(),
        Primitive::Cylinder(s) => (s.radius * s.radius + s.half_height * s.half_height).sqrt(),
        Primitive::Ball(s) => s.radius,
    };
    (pose.translation - c).length() + own
}

/// The scratch split into the parts one query uses at once.
pub(crate) struct ScratchParts<'a> {
    pub poses: &'a [Pose],
    pub aabbs: &'a [Aabb],
    pub pairs: &'a mut Vec<u128>,
    pub warm: &'a mut Vec<WarmStart>,
    pub simplex: &'a mut VoronoiSimplex,
}

impl QueryScratch {
    pub(crate) fn aabbs(&self) -> &[Aabb] {
        &self.aabbs
    }

    pub(crate) fn split(&mut self) -> ScratchParts<'_> {
        ScratchParts {
            poses: &self.poses,
            aabbs: &self.aabbs,
            pairs: &mut self.pairs,
            warm: &mut self.warm,
            simplex: self.simplex.get_or_insert_with(VoronoiSimplex::new),
        }
    }
}
