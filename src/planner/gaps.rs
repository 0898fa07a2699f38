//! States in the gaps between obstacles, as roots for local trees. A hole
//! through a plate, a window in a wall, a door: the free space a part
//! passes is between obstacle shapes that face each other across it, with
//! the part square to them. Random states land there about as often as the
//! gap is thin and the attitude rare (a 36 mm peg through a 40 mm hole in
//! a 30 mm plate must be within about 0.1 rad of the hole's axis, and
//! within 2 mm of it), bridge-test states hardly more often. Here each
//! pair of world primitives a little apart gives the midpoint of their
//! closest points, and each world mesh the midpoints of rays cast across
//! its free side from its triangles (a hole's walls face each other
//! across its axis); there the part is tried in the attitudes that put
//! one of its frames square to one of the shapes' (the signed-axis
//! turns); the free ones are the candidates, narrowest gaps first.

use nalgebra::{UnitQuaternion, Vector3};
use parry3d_f64::query::{ClosestPoints, closest_points};

use super::straight::hemmed_in;
use crate::collision::{Convex, Shape};
use crate::math::to_parry;
use crate::problem::Problem;
use crate::space::{Rotations, State};
use crate::validity::Checker;

/// Gap midpoints tried at most (the narrowest gaps' first): each costs a
/// boolean check per attitude until one is free.
const MAX_POINTS: usize = 12;
/// Gap states kept at most.
pub const MAX_GAP_STATES: usize = 16;
/// World pairs looked at at most (a world of hundreds of primitives has
/// tens of thousands of pairs; the ones whose boxes are near go first).
const MAX_PAIRS: usize = 4096;
/// Distinct part frames, and frames per pair, tried.
const MAX_FRAMES: usize = 3;
/// Triangles of each world mesh whose gaps are looked for, at most.
const MAX_MESH_RAYS: usize = 512;
/// Midpoints closer than this share of the part's radius are one gap.
const SAME_POINT_PER_RADIUS: f64 = 0.05;

/// Free states in gaps between world primitives, or across a world mesh,
/// wider than the part's least width and at most its diameter:
/// at most [`MAX_GAP_STATES`], narrowest gaps first, in a fixed order.
/// Empty where rotations are not free or a coordinate is locked (the
/// attitudes and midpoints would leave the space), and where the start or
/// a pose goal is hemmed in.
pub fn gap_states(problem: &Problem, checker: &mut Checker<'_>) -> Vec<State> {
    let space = &problem.space;
    if !matches!(space.rotations(), Rotations::Full) || space.free_position().contains(&false) {
        return Vec::new();
    }
    let r = space.radius();
    // A start or pose goal hemmed in has its straight escapes already
    // (see `super::straight::escape`): there the narrow place is most
    // likely where the part starts or ends (a shaft in its case), and the
    // gaps elsewhere in the world are seldom the way.
    let ends = std::iter::once(problem.start).chain(problem.goal.target());
    for end in ends {
        if hemmed_in(problem, checker, &end).is_some() {
            return Vec::new();
        }
    }
    let part_frames = distinct(checker.part_frames());
    // The part's least width: the smallest side of its box square to any
    // of its frames. A gap narrower than that holds it in no attitude
    // tried here (the narrowest gaps are often slivers between shapes).
    let width = part_frames
        .iter()
        .map(|f| {
            let b = checker.part_box(&State {
                centre: Vector3::zeros(),
                rotation: f.inverse(),
                angles: [0.0; 3],
            });
            (0..3)
                .map(|k| b.maxs[k] - b.mins[k])
                .fold(f64::INFINITY, f64::min)
        })
        .fold(f64::INFINITY, f64::min);
    let world = checker.world();
    let (indices, shapes): (Vec<usize>, Vec<_>) = world
        .shapes()
        .iter()
        .enumerate()
        .filter(|(_, s)| matches!(s.shape, Shape::Convex(_)))
        .unzip();
    // Pairs whose boxes are apart by at most the part's diameter, nearest
    // boxes first.
    let boxes: Vec<_> = shapes.iter().map(|s| s.shape.aabb(&s.pose)).collect();
    let mut pairs = Vec::new();
    for a in 0..shapes.len() {
        for b in a + 1..shapes.len() {
            let gap = box_gap(&boxes[a], &boxes[b]);
            if gap <= 2.0 * r {
                pairs.push((gap, a, b));
            }
        }
    }
    pairs.sort_by(|x, y| x.0.total_cmp(&y.0).then((x.1, x.2).cmp(&(y.1, y.2))));
    pairs.truncate(MAX_PAIRS);
    // Midpoints of the pairs' closest points, narrowest gaps first.
    let mut points: Vec<Gap> = Vec::new();
    for (_, a, b) in pairs {
        let (sa, sb) = (shapes[a], shapes[b]);
        let (Shape::Convex(ca), Shape::Convex(cb)) = (&sa.shape, &sb.shape) else {
            continue;
        };
        let Some((pa, pb)) = closest(ca, &sa.pose, cb, &sb.pose, 2.0 * r) else {
            continue;
        };
        let d = (pb - pa).length();
        if d <= width {
            continue;
        }
        let n = (pb - pa) / d;
        let m = centred((pa + pb) * 0.5, n, (ca, &sa.pose), (cb, &sb.pose));
        let mut frames = frames_of(&sa.shape, sa.pose.rotation);
        frames.extend(frames_of(&sb.shape, sb.pose.rotation));
        points.push(Gap {
            width: d,
            mid: Vector3::new(m.x, m.y, m.z),
            across: Vector3::new(n.x, n.y, n.z),
            frames,
            pair: (indices[a], indices[b]),
        });
    }
    // Across world meshes: their surfaces' own facing walls.
    for (k, w) in world.shapes().iter().enumerate() {
        let Shape::Mesh(mesh) = &w.shape else {
            continue;
        };
        for (m, n, d) in mesh.gaps_across(&w.pose, 2.0 * r, MAX_MESH_RAYS) {
            if d > width {
                points.push(Gap {
                    width: d,
                    mid: Vector3::new(m.x, m.y, m.z),
                    across: Vector3::new(n.x, n.y, n.z),
                    frames: frames_of(&w.shape, w.pose.rotation),
                    pair: (k, k),
                });
            }
        }
    }
    points.sort_by(|x, y| x.width.total_cmp(&y.width).then(x.pair.cmp(&y.pair)));
    let mut kept_points: Vec<Vector3<f64>> = Vec::new();
    let mut out = Vec::new();
    let turns = signed_axis_turns();
    for Gap {
        width: d,
        mid: m,
        across: n,
        frames,
        ..
    } in points
    {
        if kept_points.len() == MAX_POINTS || out.len() == MAX_GAP_STATES {
            break;
        }
        if kept_points
            .iter()
            .any(|p| (p - m).norm() < SAME_POINT_PER_RADIUS * r)
        {
            continue;
        }
        kept_points.push(m);
        let pair_frames = distinct(frames);
        // The first free attitude at this gap (more would be one local
        // tree's worth of the same gap).
        'attitudes: for fw in &pair_frames {
            for g in &turns {
                for fp in &part_frames {
                    let rotation = fw * g * fp.inverse();
                    let s = State {
                        centre: m,
                        rotation,
                        angles: [0.0; 3],
                    };
                    // As wide across the gap as the gap: not worth a query.
                    if hull_width(checker, &s, &n).is_some_and(|w| w >= d) {
                        continue;
                    }
                    if space.in_bounds(&s) && checker.is_valid(&s) {
                        out.push(s);
                        break 'attitudes;
                    }
                }
            }
        }
    }
    out
}

/// The gap between two world primitives, or across a world mesh.
struct Gap {
    /// Distance between them.
    width: f64,
    /// Midpoint of their closest points (see [`centred`]), or of a ray
    /// across the mesh.
    mid: Vector3<f64>,
    /// Unit direction from the first's closest point to the second's.
    across: Vector3<f64>,
    /// The frames of the shapes on either side (a mesh's: its own and its
    /// surface's principal axes), to turn the part square to.
    frames: Vec<UnitQuaternion<f64>>,
    /// Their indices among the world's shapes (a mesh's twice).
    pair: (usize, usize),
}

/// A world shape's frames as rotations (world frame): its own, and a
/// mesh's surface's principal axes.
fn frames_of(shape: &Shape, r: parry3d_f64::math::Rotation) -> Vec<UnitQuaternion<f64>> {
    let r = UnitQuaternion::new_normalize(nalgebra::Quaternion::new(r.w, r.x, r.y, r.z));
    match shape {
        Shape::Mesh(m) => vec![r, r * m.principal_axes()],
        Shape::Convex(_) => vec![r],
    }
}

/// Width along unit `n` of the convex hull of the part's primitives at
/// `s`; `None` when the part has a mesh.
fn hull_width(checker: &Checker<'_>, s: &State, n: &Vector3<f64>) -> Option<f64> {
    let base = to_parry(&checker.space().root_pose(s));
    let n = parry3d_f64::math::Vector::new(n.x, n.y, n.z);
    let (mut hi, mut lo) = (f64::NEG_INFINITY, f64::INFINITY);
    for p in checker.part().shapes() {
        let Shape::Convex(c) = &p.shape else {
            return None;
        };
        let pose = base * p.pose;
        hi = hi.max(c.support_point(&pose, n).dot(n));
        lo = lo.min(c.support_point(&pose, -n).dot(n));
    }
    Some(hi - lo)
}

/// `m` moved, square to `n`, to the middle of where the two shapes face
/// each other: two walls beside a door have closest points anywhere on
/// their facing ends (parry returns a corner's), and the part fits the
/// door halfway up it, not at the floor. Along each axis of the first
/// shape's frame that is roughly square to `n` (made square), to the
/// middle of the overlap of the two shapes' extents, where they overlap.
fn centred(
    m: parry3d_f64::math::Vector,
    n: parry3d_f64::math::Vector,
    (ca, pa): (&Convex, &parry3d_f64::math::Pose),
    (cb, pb): (&Convex, &parry3d_f64::math::Pose),
) -> parry3d_f64::math::Vector {
    let mut m = m;
    for k in 0..3 {
        let axis = pa.rotation * parry3d_f64::math::Vector::AXES[k];
        if axis.dot(n).abs() > 0.5 {
            continue;
        }
        let u = (axis - n * axis.dot(n)).normalize();
        let extent = |c: &Convex, p| (c.support_point(p, -u).dot(u), c.support_point(p, u).dot(u));
        let ((la, ha), (lb, hb)) = (extent(ca, pa), extent(cb, pb));
        let (lo, hi) = (la.max(lb), ha.min(hb));
        if lo <= hi {
            m += u * ((lo + hi) * 0.5 - m.dot(u));
        }
    }
    m
}

/// Closest points of two placed primitives within `margin` (world frame).
fn closest(
    a: &Convex,
    pa: &parry3d_f64::math::Pose,
    b: &Convex,
    pb: &parry3d_f64::math::Pose,
    margin: f64,
) -> Option<(parry3d_f64::math::Vector, parry3d_f64::math::Vector)> {
    let shape = |c: &Convex| -> Box<dyn parry3d_f64::shape::Shape> {
        match *c {
            Convex::Cuboid(s) => Box::new(s),
            Convex::Cylinder(s) => Box::new(s),
            Convex::Ball(s) => Box::new(s),
            Convex::Capsule(s) => Box::new(s),
        }
    };
    match closest_points(pa, &*shape(a), pb, &*shape(b), margin) {
        Ok(ClosestPoints::WithinMargin(p, q)) => Some((p, q)),
        _ => None,
    }
}

/// Gap between two boxes (0 when they overlap).
fn box_gap(a: &parry3d_f64::bounding_volume::Aabb, b: &parry3d_f64::bounding_volume::Aabb) -> f64 {
    let d = (a.mins - b.maxs)
        .max(b.mins - a.maxs)
        .max(parry3d_f64::math::Vector::ZERO);
    d.length()
}

/// The frames, one of each set equal up to a signed-axis turn.
fn distinct(frames: Vec<UnitQuaternion<f64>>) -> Vec<UnitQuaternion<f64>> {
    let turns = signed_axis_turns();
    let mut out: Vec<UnitQuaternion<f64>> = Vec::new();
    for f in frames {
        if out.len() == MAX_FRAMES {
            break;
        }
        let same = out.iter().any(|g| {
            let rel = g.inverse() * f;
            turns.iter().any(|t| t.angle_to(&rel) < 1e-9)
        });
        if !same {
            out.push(f);
        }
    }
    out
}

/// The signed-axis turns as rotations.
fn signed_axis_turns() -> Vec<UnitQuaternion<f64>> {
    crate::math::signed_axis_turns()
        .iter()
        .map(UnitQuaternion::from_matrix)
        .collect()
}
