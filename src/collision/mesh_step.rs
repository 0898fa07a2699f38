//! Step bounds for pairs with a mesh, triangle by triangle: the part
//! provably keeps its margin from a mesh while it keeps it from every
//! triangle, and each triangle has its own separating planes (its face,
//! the other triangle's face, the direction to a round shape's axis, for
//! two triangles the best plane along the motion across which they lie
//! side by side, the nearest direction that GJK or, for two triangles, the
//! closed form of [`super::tri_pair`] finds). Lifting a peg out of a mesh hole then counts against no wall's
//! gap: the walls' planes are parallel to the motion. (The whole-mesh
//! clearance, spent in every direction, allows steps of the thinnest gap,
//! a hundred per edge in a close-fitting bore.)

use std::cell::{Cell, RefCell};

use parry3d_f64::bounding_volume::Aabb;
use parry3d_f64::math::{Pose, Vector};
use parry3d_f64::query::gjk::VoronoiSimplex;
use parry3d_f64::shape::Triangle;

use super::convex::{support_maps_distance, with_one};
use super::facet::{Placed, across_motion, face_and_axis_gaps, pair_planes};
use super::{Convex, MeshShape, WarmStart, aabb_distance};

/// Closer looks (GJK calls; for two triangles, closed-form distances) one
/// directional step bound may make before it gives up and leaves the pair
/// to the isotropic bound of a distance query. Most triangles are settled
/// by their planes for a few dozen instructions; where many are about
/// equally near and no plane settles them (gear teeth against gear teeth)
/// each needs a closer look, and visiting every one whose box could limit
/// the step costs more than a best-first distance query. A count, so it is
/// the same at every scale; at least one per `STEP_TRIANGLES_PER_GJK`
/// triangles of the meshes involved.
pub const STEP_GJK_BUDGET: u32 = 64;

/// Closer looks a mesh step bound may make, at least, per this many
/// triangles of its meshes. Why: a finely tessellated peg has hundreds of
/// pairs beside its bore's rim that no plane settles, and the distance
/// query a spent budget falls back to visits every pair along the bore
/// (a 192-gon's: 4-5 M instructions, a hundred closer looks' worth).
pub const STEP_TRIANGLES_PER_GJK: u32 = 16;

/// Triangles (or triangle pairs) one directional step bound may examine
/// in all, however cheaply: a bound on its work, at least this and
/// `STEP_TRIANGLES_PER_TRIANGLE` per triangle of the meshes involved (a
/// finely tessellated peg in its bore has that many pairs within reach,
/// and a distance query there visits as many). It grows with the closer
/// looks allowed (a caller whose step stands for many queries allows more
/// of both).
pub const STEP_TRIANGLE_BUDGET: u32 = 4096;

/// See [`STEP_TRIANGLE_BUDGET`].
pub const STEP_TRIANGLES_PER_TRIANGLE: u32 = 2;

/// After a directional step bound ran over its budget, the pair's next
/// this many step bounds go straight to the distance query (the same
/// geometry nearby will not settle either), then it is tried again.
pub const STEP_SKIPS_AFTER_BUDGET: u32 = 8;

/// The motion of the part's shape, as a step bound needs it.
pub(crate) struct Approach<'a> {
    /// The most any point of the shape moves per unit of edge.
    pub iso: f64,
    /// How fast the shape's points move along a world unit vector
    /// (pointing from the part's shape to the world's), per unit of edge.
    pub along: &'a dyn Fn(Vector) -> f64,
    /// The clearance to keep.
    pub margin: f64,
    /// The largest fraction of the edge asked for.
    pub cap: f64,
    /// Closer looks allowed ([`STEP_GJK_BUDGET`] by default).
    pub gjk_budget: u32,
    /// The pivot's displacement over the edge (world frame): planes
    /// parallel to it are where a translation spends no gap.
    pub shift: Vector,
}

/// Step bounds from boxes in one frame: the isotropic bound of their
/// distance, and the directional bound of each axis they are apart along.
pub(crate) struct BoxBounds {
    /// The clearance to keep.
    pub margin: f64,
    /// The part's isotropic rate.
    pub iso: f64,
    /// Per axis `k`, the part's rates towards +e_k and −e_k.
    pub towards: [[f64; 2]; 3],
}

impl BoxBounds {
    /// With the part's rate towards each axis direction from `rate`.
    pub(crate) fn new(margin: f64, iso: f64, rate: impl Fn(Vector) -> f64) -> Self {
        let towards = [0, 1, 2].map(|k| {
            let mut e = Vector::ZERO;
            e[k] = 1.0;
            [rate(e), rate(-e)]
        });
        BoxBounds {
            margin,
            iso,
            towards,
        }
    }

    /// [`Self::between`] when it is below `cap`. Why: most pairs of a step
    /// bound are further apart than the whole part's rate could close
    /// within `cap` (three in four on the SM-465), and the squared box gap
    /// shows it without a root or a division. (The test's margin over
    /// rounding makes it reject only what `between` would put at `cap` or
    /// above.)
    #[inline]
    pub(crate) fn between_below(&self, part: &Aabb, world: &Aabb, cap: f64) -> Option<f64> {
        let gap = (part.mins - world.maxs)
            .max(world.mins - part.maxs)
            .max(Vector::ZERO);
        let reach = self.margin + cap * self.iso;
        if gap.length_squared() > reach * reach * (1.0 + 1e-9) {
            return None;
        }
        let t = self.between(part, world);
        (t < cap).then_some(t)
    }

    /// Anything of the part in box `part` against anything of the world in
    /// box `world`: clamped at 0.
    #[inline]
    pub(crate) fn between(&self, part: &Aabb, world: &Aabb) -> f64 {
        let margin = self.margin;
        let mut t = (aabb_distance(part, world) - margin) / self.iso;
        for (k, [plus, minus]) in self.towards.iter().enumerate() {
            let (up, down) = (world.mins[k] - part.maxs[k], part.mins[k] - world.maxs[k]);
            if up > margin {
                t = t.max((up - margin) / plus);
            } else if down > margin {
                t = t.max((down - margin) / minus);
            }
        }
        t.max(0.0)
    }
}

/// The triangles and closer looks of one step bound, against their
/// budgets.
struct Budget {
    triangles: Cell<u32>,
    gjk: Cell<u32>,
    gjk_budget: u32,
    triangle_budget: u32,
}

impl Budget {
    /// For closer looks `gjk_budget` and meshes of `triangles` in all.
    fn new(gjk_budget: u32, triangles: usize) -> Self {
        let scale = gjk_budget.div_ceil(STEP_GJK_BUDGET).max(1);
        let per_mesh = u32::try_from(triangles)
            .unwrap_or(u32::MAX)
            .saturating_mul(STEP_TRIANGLES_PER_TRIANGLE);
        Budget {
            triangles: Cell::new(0),
            gjk: Cell::new(0),
            gjk_budget: gjk_budget.max(
                (u32::try_from(triangles).unwrap_or(u32::MAX) / STEP_TRIANGLES_PER_GJK)
                    .saturating_mul(scale),
            ),
            triangle_budget: STEP_TRIANGLE_BUDGET.max(per_mesh).saturating_mul(scale),
        }
    }

    /// Counts one more triangle; false once a budget is spent.
    fn take(&self) -> bool {
        self.triangles.set(self.triangles.get() + 1);
        !self.spent()
    }

    /// Counts one more closer look; false once a budget is spent.
    fn take_gjk(&self) -> bool {
        self.gjk.set(self.gjk.get() + 1);
        !self.spent()
    }

    fn spent(&self) -> bool {
        self.triangles.get() > self.triangle_budget || self.gjk.get() > self.gjk_budget
    }

    /// A node's cost for a best-first search: `f64::MAX` (not opened) when
    /// it cannot beat `best` or the budget is spent.
    fn prune(&self, t: f64, best: f64) -> f64 {
        if t >= best || self.spent() {
            f64::MAX
        } else {
            t
        }
    }
}

/// One triangle pair's bound below `best`, or `None`: the better of its
/// `planes` (gap, unit axis from the part's side to the world's, mapped to
/// the part's approach rate by `rate`), then, when those leave it below
/// `best`, of a closer look (`gjk(limit)`: GJK, or for two triangles the
/// closed form; a capped distance and its axis, same orientation)
/// isotropically and along its axis, if the budget allows.
fn pair_bound(
    planes: impl IntoIterator<Item = (f64, Vector)>,
    best: f64,
    boxes: &BoxBounds,
    rate: &dyn Fn(Vector) -> f64,
    budget: &Budget,
    gjk: impl FnOnce(f64) -> (f64, Vector),
) -> Option<f64> {
    let margin = boxes.margin;
    let directional = |gap: f64, u: Vector| {
        if gap > margin {
            (gap - margin) / rate(u)
        } else {
            0.0
        }
    };
    let (mut bound, mut lower) = (0.0f64, f64::NEG_INFINITY);
    for (gap, u) in planes {
        bound = bound.max(directional(gap, u));
        lower = lower.max(gap);
        if bound >= best {
            return None;
        }
    }
    // Beyond this distance the isotropic bound alone reaches `best`.
    let limit = margin + best * boxes.iso;
    if lower >= limit || !budget.take_gjk() {
        return None;
    }
    let (d, axis) = gjk(limit);
    if d.max(lower) >= limit {
        return None;
    }
    bound = bound.max((d.max(lower) - margin) / boxes.iso);
    // The closer look's answer is the gap along its axis.
    if let Some(u) = axis.try_normalize() {
        bound = bound.max(directional(d, u));
    }
    (bound < best).then_some(bound.max(0.0))
}

/// The largest fraction of the edge, up to `cap`, over which the mesh
/// (pose `pm`) and the primitive (pose `pc`) provably stay more than
/// `margin` apart, one of them being the part's shape (`part_is_mesh`
/// says which) moving as `approach` says. 0 when they are within `margin`;
/// `None` past a budget ([`STEP_GJK_BUDGET`], [`STEP_TRIANGLE_BUDGET`]).
#[allow(clippy::too_many_arguments)]
pub(crate) fn mesh_convex_step(
    m: &MeshShape,
    pm: &Pose,
    c: &Convex,
    pc: &Pose,
    part_is_mesh: bool,
    approach: &Approach,
    simplex: &mut VoronoiSimplex,
    warm: &mut WarmStart,
) -> Option<f64> {
    let (margin, cap) = (approach.margin, approach.cap);
    // In the mesh's frame; axes point from the triangle to the primitive,
    // which `rate` turns into the world direction from part to world.
    let pm = &m.placed(pm);
    let pos = pm.inv_mul(pc);
    let bb = c.aabb(&pos);
    let placed = Placed::new(c, &pos);
    let rate = |u: Vector| {
        let n = pm.rotation * u;
        (approach.along)(if part_is_mesh { n } else { -n })
    };
    // Triangles' boxes go first in `between`, as `rate` takes its axes
    // from the triangles' side.
    let boxes = BoxBounds::new(margin, approach.iso, rate);
    // A node's box against the primitive's box, and across the plane
    // between the node and the primitive's core (`Placed::box_gap`: a round
    // part in a close-fitting hole has its box overlap every wall node's).
    let node_bound = |node: &Aabb, best: f64| match boxes.between_below(node, &bb, best) {
        Some(t) => {
            let (gap, u) = placed.box_gap(node);
            let t = if gap > margin {
                t.max((gap - margin) / rate(u))
            } else {
                t
            };
            if t < best { t } else { f64::MAX }
        }
        None => f64::MAX,
    };
    let simplex = RefCell::new(simplex);
    let budget = Budget::new(approach.gjk_budget, m.num_triangles());
    let triangle_bound = |t: u32, best: f64| -> Option<f64> {
        if !budget.take() {
            return None;
        }
        let tri = m.triangle(t);
        let planes = face_and_axis_gaps(&tri, &placed);
        pair_bound(planes, best, &boxes, &rate, &budget, |limit| {
            let mut w = WarmStart::default();
            let s = &mut **simplex.borrow_mut();
            let d = with_one!(c, |g| support_maps_distance(
                &pos, &tri, g, limit, s, &mut w
            ));
            (d, w.axis)
        })
    };
    let mut best = cap;
    let seed = warm.tri[0];
    if (seed as usize) < m.num_triangles()
        && let Some(t) = triangle_bound(seed, best)
    {
        best = t;
        if best <= 0.0 {
            return Some(0.0);
        }
    }
    let found = m.bvh().find_best(
        best,
        |node, best| budget.prune(node_bound(&node.aabb(), best), best),
        triangle_bound,
    );
    if budget.spent() {
        return None;
    }
    if let Some((t, bound)) = found
        && bound < best
    {
        best = bound;
        warm.tri[0] = t;
    }
    Some(best.max(0.0))
}

/// [`mesh_convex_step`] for two meshes, the part's (pose `pp`) and the
/// world's (pose `pw`): each part triangle near the world mesh, lowest
/// bound first, searches the world mesh's BVH; each triangle pair takes the
/// better of its two face planes, the nearest direction (closed form) and
/// the isotropic bound.
/// `warm.tri` holds the limiting pair of the last query, tried first.
/// `None` past a budget ([`STEP_GJK_BUDGET`], [`STEP_TRIANGLE_BUDGET`]).
#[allow(clippy::too_many_arguments)]
pub(crate) fn mesh_mesh_step(
    part: &MeshShape,
    pp: &Pose,
    world: &MeshShape,
    pw: &Pose,
    approach: &Approach,
    warm: &mut WarmStart,
) -> Option<f64> {
    let (margin, cap) = (approach.margin, approach.cap);
    // In the world mesh's frame; axes point from the part to the world.
    let (pp, pw) = (&part.placed(pp), &world.placed(pw));
    let pos = pw.inv_mul(pp);
    let rate = |u: Vector| (approach.along)(pw.rotation * u);
    let boxes = BoxBounds::new(margin, approach.iso, rate);
    let world_box = world.bvh_aabb(&Pose::IDENTITY);
    let budget = Budget::new(
        approach.gjk_budget,
        part.num_triangles() + world.num_triangles(),
    );
    let shift = (pw.rotation.inverse() * approach.shift).normalize_or_zero();
    let triangles = |(tp, np): &(Triangle, Option<Vector>), j: u32, best: f64| -> Option<f64> {
        if !budget.take() {
            return None;
        }
        let tw = world.triangle(j);
        // The face planes first; the plane along the motion only when they
        // leave the pair open (a part's end passing the rim of the hole it
        // leaves: its face and the rim's are parallel, the gap between them
        // lies across the motion).
        let planes = pair_planes(tp, *np, &tw, world.normal(j))
            .into_iter()
            .chain(std::iter::once_with(|| across_motion(tp, &tw, shift)))
            .flatten();
        pair_bound(planes, best, &boxes, &rate, &budget, |limit| {
            let (d, u) = super::tri_pair::distance(tp, &tw);
            (d.min(limit), u)
        })
    };
    let carry = super::trimesh::Carrier::new(&pos);
    // A part triangle in the world mesh's frame, with its unit normal.
    let placed = |i: u32| {
        let n = part.normal(i).map(|n| carry.vector(n));
        (carry.triangle(&part.triangle(i)), n)
    };
    let part_bound = |i: u32, best: f64| -> Option<(f64, u32)> {
        let tp = placed(i);
        let tp_box = Aabb::from_points([tp.0.a, tp.0.b, tp.0.c]);
        world
            .bvh()
            .find_best(
                best,
                |node, best| match boxes.between_below(&tp_box, &node.aabb(), best) {
                    Some(t) => budget.prune(t, best),
                    None => f64::MAX,
                },
                |j, best| triangles(&tp, j, best),
            )
            .map(|(j, t)| (t, j))
    };
    let mut best = cap;
    let [si, sj] = warm.tri;
    if (si as usize) < part.num_triangles()
        && (sj as usize) < world.num_triangles()
        && let Some(t) = triangles(&placed(si), sj, best)
    {
        best = t;
        if best <= 0.0 {
            return Some(0.0);
        }
    }
    let found = part.bvh().find_best(
        best,
        |node, best| {
            let b = carry.carry(&node.aabb());
            budget.prune(boxes.between(&b, &world_box), best)
        },
        part_bound,
    );
    if budget.spent() {
        return None;
    }
    if let Some((i, (t, j))) = found
        && t < best
    {
        best = t;
        warm.tri = [i, j];
    }
    Some(best.max(0.0))
}
