//! Exact queries on triangle meshes: every answer comes from the actual
//! triangles (closed forms, then per-triangle GJK against a primitive; two
//! triangles are settled in closed form, [`super::tri_pair`]), with the
//! mesh's own BVH only deciding which triangles to look at. A mesh is a
//! surface, not a solid: a shape wholly inside a closed mesh touches no
//! triangle and so does not collide.

use std::cell::{Cell, RefCell};

use parry3d_f64::bounding_volume::{Aabb, BoundingVolume};
use parry3d_f64::math::{Mat3, Pose, Vector};
use parry3d_f64::query::gjk::VoronoiSimplex;
use parry3d_f64::shape::{SupportMap, Triangle};

use super::convex::{Convex, support_maps_distance, support_maps_intersect, with_one};
use super::facet::{self, Bracket, Placed};
use super::mesh_shape::{CLUSTER, Cluster};
use super::tri_pair;
use super::{MeshShape, WarmStart, aabb_distance};

/// No triangle is "unknown" in a warm start.
pub(crate) const NO_TRIANGLE: u32 = u32::MAX;

/// Does any triangle of the mesh touch the convex shape? Triangle `hint`
/// is tried first (any index; [`NO_TRIANGLE`]: none), and the one that
/// touched is left there.
pub(crate) fn mesh_convex_intersects_from(
    m: &MeshShape,
    pm: &Pose,
    c: &Convex,
    pc: &Pose,
    simplex: &mut VoronoiSimplex,
    hint: &mut u32,
) -> bool {
    // Everything in the mesh's frame: the triangles are used as stored.
    let pm = &m.placed(pm);
    let pos = pm.inv_mul(pc);
    let placed = Placed::new(c, &pos);
    with_one!(c, |g| {
        let mut touches = |t: u32| {
            let tri = m.triangle(t);
            !facet::plane_separates(&tri, &placed) && support_maps_intersect(&pos, &tri, g, simplex)
        };
        if (*hint as usize) < m.num_triangles() && touches(*hint) {
            return true;
        }
        let bb = c.aabb(&pos);
        // A node whose box a plane parts from the shape is not opened (see
        // `Placed::box_gap`).
        let near = |node: &parry3d_f64::partitioning::BvhNode| {
            let b = node.aabb();
            b.intersects(&bb) && placed.box_gap(&b).0 <= 0.0
        };
        match m.bvh().leaves(near).find(|&t| touches(t)) {
            Some(t) => {
                *hint = t;
                true
            }
            None => false,
        }
    })
}

/// Proven lower bound on the mesh-to-shape distance, capped like
/// [`super::convex::distance_capped`]. Best-first over the BVH: a node is
/// opened only while its box is nearer than the best triangle so far, and
/// the triangle that was nearest at the previous query is tried first.
pub fn mesh_convex_distance(
    m: &MeshShape,
    pm: &Pose,
    c: &Convex,
    pc: &Pose,
    cap: f64,
    simplex: &mut VoronoiSimplex,
    warm: &mut WarmStart,
) -> Split {
    let pm = &m.placed(pm);
    let pos = pm.inv_mul(pc);
    let bb = c.aabb(&pos);
    let placed = Placed::new(c, &pos);
    with_one!(c, |g| {
        let mut best = cap;
        let seed = warm.tri[0];
        if seed != NO_TRIANGLE && (seed as usize) < m.num_triangles() {
            forget_last(warm);
            best = support_maps_distance(&pos, &m.triangle(seed), g, best, simplex, warm);
            if best <= 0.0 {
                return (0.0, f64::INFINITY);
            }
        }
        let scratch = RefCell::new((simplex, WarmStart::default()));
        let pruned = Cell::new(f64::INFINITY);
        let axis = Cell::new(warm.axis);
        let found = m.bvh().find_best(
            best,
            |node, best| {
                // The plane only where the boxes leave the node open.
                let b = node.aabb();
                let lb = aabb_distance(&b, &bb);
                let lb = if lb < best {
                    lb.max(placed.box_gap(&b).0)
                } else {
                    lb
                };
                prune(lb, best, &pruned)
            },
            |t, best| {
                let tri = m.triangle(t);
                if axis_gap(&pos, &tri, g, axis.get()) >= best {
                    return None;
                }
                let lower = match facet::bracket(&tri, &placed, best) {
                    Bracket::Known(d, u) => {
                        if d < best {
                            axis.set(u);
                        }
                        return Some((d, u));
                    }
                    Bracket::AtLeast(l) if l >= best => return None,
                    Bracket::AtLeast(l) => l,
                };
                let (simplex, w) = &mut *scratch.borrow_mut();
                *w = WarmStart::default();
                // GJK may stop short of converging; the closed form's
                // bound, when higher, stands as well.
                let d = support_maps_distance(&pos, &tri, g, best, simplex, w).max(lower.min(best));
                if d < best {
                    axis.set(w.axis);
                }
                Some((d, w.axis))
            },
        );
        if let Some((t, (d, axis))) = found
            && d < best
        {
            best = d;
            *warm = WarmStart {
                axis,
                last: d,
                tri: [t, NO_TRIANGLE],
                ..*warm
            };
        }
        (best, pruned.get())
    })
}

/// Does any triangle of `a` touch any triangle of `b`? Each triangle of
/// `a` whose box meets `b`'s is carried into `b`'s frame, and its own box
/// searches `b`'s BVH. Why not a walk of both BVHs together (as before):
/// one BVH's boxes carried into the other's frame grow with the meshes'
/// relative turn, and a part seated in a close-fitting hole then has
/// nearly every box meet nearly every other. Measured on bore-cad's start
/// (a 48-gon peg in its bore, 0.5 mm to spare): 1,576 triangle pairs
/// tested and 1.45 M instructions before, 648 and 0.38 M now.
///
/// The triangle pair `hint` is tried first (any indices; [`NO_TRIANGLE`]:
/// none), and the pair that touched is left there.
pub(crate) fn mesh_mesh_intersects_from(
    a: &MeshShape,
    pa: &Pose,
    b: &MeshShape,
    pb: &Pose,
    hint: &mut [u32],
) -> bool {
    let (pa, pb) = (&a.placed(pa), &b.placed(pb));
    let pos = pa.inv_mul(pb);
    let inv = Carrier::new(&pos.inverse());
    let (hi, hj) = (hint[0], hint[1]);
    if (hi as usize) < a.num_triangles()
        && (hj as usize) < b.num_triangles()
        && !tri_pair::apart(&inv.triangle(&a.triangle(hi)), &b.triangle(hj))
    {
        return true;
    }
    let b_box = b.bvh_aabb(&pos);
    // A cluster at a time (see `MeshShape::clusters`): one search of `b`'s
    // BVH per cluster, each triangle met tried against the cluster's by
    // their boxes first.
    let mut group = Vec::with_capacity(CLUSTER);
    let found = a
        .clusters()
        .iter()
        .filter(|c| c.aabb.intersects(&b_box))
        .find_map(|c| {
            let group_box = carry_cluster(a, c, &inv, &mut group);
            b.bvh().intersect_aabb(&group_box).find_map(|j| {
                let tb = b.triangle(j);
                let tb_box = Aabb::from_points([tb.a, tb.b, tb.c]);
                group
                    .iter()
                    .find(|(_, ta, _, ta_box)| {
                        ta_box.intersects(&tb_box) && !tri_pair::apart(ta, &tb)
                    })
                    .map(|(i, ..)| (*i, j))
            })
        });
    match found {
        Some((i, j)) => {
            (hint[0], hint[1]) = (i, j);
            true
        }
        None => false,
    }
}

/// Best-first mesh-mesh distance: each cluster of `a`'s triangles
/// ([`MeshShape::clusters`]) near `b`'s box, nearest first, searches `b`'s
/// BVH best-first with its triangles carried into `b`'s frame (so `b`'s
/// triangles and their cached normals are used as stored), each of `b`'s
/// triangles met tried against the cluster's by their boxes first. Why
/// clusters, not single triangles: a part inside a large world's box (a
/// piano in an apartment) or interlocked with another part (the alpha
/// puzzle) has every triangle near the other mesh's box, and one search
/// per triangle went down the other's BVH thousands of times a query.
/// Seeded with the pair in `warm`. The poses are the BVHs'
/// ([`MeshShape::placed`]).
fn mesh_mesh_nested(
    a: &MeshShape,
    pa: &Pose,
    b: &MeshShape,
    pb: &Pose,
    cap: f64,
    simplex: &mut VoronoiSimplex,
    warm: &mut WarmStart,
) -> Split {
    let pos = pa.inv_mul(pb);
    let mut best = cap;
    let [si, sj] = warm.tri;
    if si != NO_TRIANGLE && (si as usize) < a.num_triangles() && (sj as usize) < b.num_triangles() {
        forget_last(warm);
        best = support_maps_distance(&pos, &a.triangle(si), &b.triangle(sj), best, simplex, warm);
        if best <= 0.0 {
            return (0.0, f64::INFINITY);
        }
    }
    let b_box = b.bvh_aabb(&pos);
    let inv = Carrier::new(&pos.inverse());
    // The best pair's axis, in `b`'s frame (from `a` towards `b`).
    let axis = Cell::new(inv.vector(warm.axis));
    let pruned = Cell::new(f64::INFINITY);
    let mut order: Vec<(f64, usize)> = a
        .clusters()
        .iter()
        .enumerate()
        .filter_map(|(k, c)| {
            let lb = aabb_distance(&c.aabb, &b_box);
            (prune(lb, best, &pruned) < f64::MAX).then_some((lb, k))
        })
        .collect();
    order.sort_unstable_by(|p, q| p.0.total_cmp(&q.0).then(p.1.cmp(&q.1)));
    let mut found: Option<(f64, u32, u32, Vector)> = None;
    let mut group = Vec::with_capacity(CLUSTER);
    for (lb, k) in order {
        if prune(lb, best, &pruned) == f64::MAX {
            continue;
        }
        let group_box = carry_cluster(a, &a.clusters()[k], &inv, &mut group);
        let hit = b.bvh().find_best(
            best,
            |node, best| prune(aabb_distance(&node.aabb(), &group_box), best, &pruned),
            |j, best| {
                let tb = b.triangle(j);
                let tb_box = Aabb::from_points([tb.a, tb.b, tb.c]);
                let mut limit = best;
                let mut hit = None;
                for (i, ta, na, tbox) in &group {
                    // The slack too, as for a node: near-parallel faces
                    // (a peg in its bore) put many pairs within it.
                    if prune(aabb_distance(tbox, &tb_box), limit, &pruned) == f64::MAX
                        || gap_along(ta, &tb, axis.get()) >= limit
                    {
                        continue;
                    }
                    let (d, u) = match facet::triangle_pair_with(ta, *na, &tb, b.normal(j), limit) {
                        Bracket::Known(d, u) => (d, u),
                        Bracket::AtLeast(l) if l >= limit => continue,
                        Bracket::AtLeast(_) => tri_pair::distance(ta, &tb),
                    };
                    if d < limit {
                        limit = d;
                        axis.set(u);
                        hit = Some((d, (*i, u)));
                    }
                }
                hit
            },
        );
        if let Some((j, (d, (i, u)))) = hit
            && d < best
        {
            best = d;
            found = Some((d, i, j, u));
            if d <= 0.0 {
                break;
            }
        }
    }
    if let Some((d, i, j, axis)) = found {
        *warm = WarmStart {
            axis: pos.rotation * axis,
            last: d,
            tri: [i, j],
            ..*warm
        };
    }
    (best, pruned.get())
}

/// A triangle of a cluster carried into the other mesh's frame: index,
/// triangle, unit normal (`None`: degenerate), box.
type Carried = (u32, Triangle, Option<Vector>, Aabb);

/// `group` filled with cluster `c` of `a` carried by `inv`; returns the
/// box of them all.
fn carry_cluster(a: &MeshShape, c: &Cluster, inv: &Carrier, group: &mut Vec<Carried>) -> Aabb {
    group.clear();
    let mut group_box = Aabb::new_invalid();
    for &i in a.cluster_triangles(c) {
        let t = inv.triangle(&a.triangle(i));
        let b = Aabb::from_points([t.a, t.b, t.c]);
        group_box = group_box.merged(&b);
        group.push((i, t, a.normal(i).map(|n| inv.vector(n)), b));
    }
    group_box
}

/// Along unit `n` (zero: none), `b`'s least extent less `a`'s greatest: the
/// best pair's axis rules out most neighbouring triangles at once.
#[inline]
fn gap_along(a: &Triangle, b: &Triangle, n: Vector) -> f64 {
    if n == Vector::ZERO {
        return f64::NEG_INFINITY;
    }
    tri_pair::gap_along(a, b, n)
}

/// A pose's rotation as a matrix (and its absolute value), made once per
/// query: carrying a point by a matrix costs about a third of carrying it
/// by the quaternion, and mesh pairs carry thousands of triangles and boxes
/// per query. Boxes are carried as [`Aabb::transform_by`] carries them.
pub(super) struct Carrier {
    rot: Mat3,
    abs: Mat3,
    shift: Vector,
}

impl Carrier {
    pub(super) fn new(pos: &Pose) -> Self {
        let rot = Mat3::from_quat(pos.rotation);
        Carrier {
            rot,
            abs: Mat3::from_cols(rot.x_axis.abs(), rot.y_axis.abs(), rot.z_axis.abs()),
            shift: pos.translation,
        }
    }

    #[inline]
    pub(super) fn carry(&self, b: &Aabb) -> Aabb {
        let centre = self.point(b.center());
        let half = self.abs * b.half_extents();
        Aabb::new(centre - half, centre + half)
    }

    #[inline]
    pub(super) fn point(&self, p: Vector) -> Vector {
        self.rot * p + self.shift
    }

    #[inline]
    pub(super) fn vector(&self, v: Vector) -> Vector {
        self.rot * v
    }

    /// Triangle `t` carried (into the other mesh's frame).
    #[inline]
    pub(super) fn triangle(&self, t: &Triangle) -> Triangle {
        Triangle::new(self.point(t.a), self.point(t.b), self.point(t.c))
    }
}

/// Leaf pairs the joint walk of two BVHs may visit before handing over to
/// the best-first search. The joint walk is depth-first, so it is fast only
/// when the seed (last query's nearest pair) already bounds the answer
/// tightly, which shows as few pairs; after a jump elsewhere it would visit
/// pairs in no useful order.
const DUAL_WALK_BUDGET: usize = 16;

/// Proven lower bound on the distance between two meshes, capped. Small
/// moves (an edge being certified): the previous nearest pair seeds the
/// bound and both BVHs are walked together, node pairs pruned against it.
/// When that takes more than [`DUAL_WALK_BUDGET`] leaf pairs, the rest is
/// left to [`mesh_mesh_nested`]'s best-first search. Measured on the SM-465
/// meshes: near the start pose the joint walk was 4 to 20 times faster
/// than best-first; in planning (jumps between tree nodes) best-first was
/// 5 times faster than the joint walk.
pub fn mesh_mesh_distance(
    a: &MeshShape,
    pa: &Pose,
    b: &MeshShape,
    pb: &Pose,
    cap: f64,
    simplex: &mut VoronoiSimplex,
    warm: &mut WarmStart,
) -> Split {
    let (pa, pb) = (&a.placed(pa), &b.placed(pb));
    let pos = pa.inv_mul(pb);
    let mut best = cap;
    let [si, sj] = warm.tri;
    if si != NO_TRIANGLE && (si as usize) < a.num_triangles() && (sj as usize) < b.num_triangles() {
        forget_last(warm);
        best = support_maps_distance(&pos, &a.triangle(si), &b.triangle(sj), best, simplex, warm);
        if best <= 0.0 {
            return (0.0, f64::INFINITY);
        }
    }
    let bound = Cell::new(best);
    let pruned = Cell::new(f64::INFINITY);
    let mut axis = warm.axis;
    let carry = Carrier::new(&pos);
    let pairs = a.bvh().leaf_pairs(b.bvh(), |na, nb| {
        let lb = aabb_distance(&na.aabb(), &carry.carry(&nb.aabb()));
        prune(lb, bound.get(), &pruned) < f64::MAX
    });
    for (n, (i, j)) in pairs.enumerate() {
        if n == DUAL_WALK_BUDGET {
            let (d, skipped) = mesh_mesh_nested(a, pa, b, pb, bound.get(), simplex, warm);
            return (d.min(bound.get()), skipped.min(pruned.get()));
        }
        // Carried first: three matrix products, cheaper than the axis test
        // through the pose's quaternion it then makes.
        let (ta, tb) = (a.triangle(i), carry.triangle(&b.triangle(j)));
        if gap_along(&ta, &tb, axis) >= bound.get() {
            continue;
        }
        let nb = b.normal(j).map(|n| carry.vector(n));
        let pair = facet::triangle_pair_with(&ta, a.normal(i), &tb, nb, bound.get());
        let (d, u) = match pair {
            Bracket::Known(d, u) => (d, u),
            Bracket::AtLeast(l) if l >= bound.get() => continue,
            Bracket::AtLeast(_) => tri_pair::distance(&ta, &tb),
        };
        if d < bound.get() {
            bound.set(d);
            axis = u;
            *warm = WarmStart {
                axis: u,
                last: d,
                tri: [i, j],
                ..*warm
            };
            if d <= 0.0 {
                return (0.0, f64::INFINITY);
            }
        }
    }
    (bound.get(), pruned.get())
}

/// A mesh distance in two parts: the least bound of the triangles looked at
/// (capped) and the least box distance of the nodes skipped in the slack
/// band (infinite if none). The distance is at least the smaller of the two.
/// Callers that go on to other shapes cap them with the first part only, so
/// the slack never compounds from one shape to the next.
pub type Split = (f64, f64);

/// Nodes whose box is nearly as far as the best triangle so far are not
/// opened: near-parallel faces (a cylinder's end cap against a wall) put
/// hundreds of triangles within rounding of the same distance. Their box
/// distance is remembered, so the answer stays a proven lower bound, at
/// most this fraction below the nearest triangle's. (Triangle pairs are
/// not skipped this way: a skipped pair may be the nearest, and the warm
/// start would then never learn it; on the mesh SM-465 that made distance
/// queries five times slower.)
pub const MESH_PRUNE_SLACK: f64 = 0.01;

/// The cost of opening a node with box distance `lb` against the best
/// answer so far: `lb`, or `f64::MAX` (do not open) when it cannot improve
/// the answer by more than the slack.
#[inline]
fn prune(lb: f64, best: f64, pruned: &Cell<f64>) -> f64 {
    if lb >= best {
        f64::MAX
    } else if lb >= best * (1.0 - MESH_PRUNE_SLACK) {
        pruned.set(pruned.get().min(lb));
        f64::MAX
    } else {
        lb
    }
}

/// The seed triangle's bound prunes the whole search, so its cached axis is
/// trusted only when it brackets the distance tightly, never merely because
/// the answer has not dropped since the last query (which the primitive
/// pairs allow, and which after a large move can be far below the truth).
fn forget_last(warm: &mut WarmStart) {
    warm.last = f64::INFINITY;
}

/// The separating-axis lower bound on the distance of `g1` (identity) and
/// `g2` (at `pos12`) along the unit axis `n` of the best pair so far: it
/// rules out most neighbouring triangles without GJK. −∞ for no axis.
#[inline]
fn axis_gap<G1: SupportMap, G2: SupportMap>(pos12: &Pose, g1: &G1, g2: &G2, n: Vector) -> f64 {
    if n == Vector::ZERO {
        return f64::NEG_INFINITY;
    }
    n.dot(g2.support_point(pos12, -n)) - n.dot(g1.local_support_point(n))
}
