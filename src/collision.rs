//! Exact robot-versus-world queries. Primitives go straight to parry's
//! per-pair GJK routines (with a few dozen shapes this beat parry's
//! `Compound` and its dynamic dispatch by about 2×, measured for the
//! SM-465); triangle meshes are walked through their own BVH down to
//! single triangles (closed forms, GJK against a primitive). Every
//! distance is a proven lower bound.

mod boxed;
mod convex;
mod enclose;
mod facet;
mod mesh_shape;
mod mesh_step;
mod near;
mod part;
mod round;
mod symmetry;
mod tri_pair;
mod trimesh;

use std::sync::Arc;
use std::sync::atomic::{AtomicU64, Ordering};

use parry3d_f64::bounding_volume::Aabb;
use parry3d_f64::math::{Pose, Vector};
use parry3d_f64::query::gjk::VoronoiSimplex;

pub use convex::{Convex, gjk_scale};
pub use mesh_shape::MeshShape;
pub(crate) use mesh_step::{Approach, BoxBounds, mesh_convex_step, mesh_mesh_step};
pub use mesh_step::{STEP_GJK_BUDGET, STEP_SKIPS_AFTER_BUDGET, STEP_TRIANGLE_BUDGET};
pub(crate) use near::NearLists;
pub use part::{MeshSource, PartShape, RigidPart};
pub use trimesh::MESH_PRUNE_SLACK;

/// One collision shape: a convex primitive, or a triangle surface shared by
/// every copy of the model.
#[derive(Debug, Clone)]
pub enum Shape {
    /// A convex primitive (box, cylinder, ball, capsule).
    Convex(Convex),
    /// A triangle surface with its BVH, shared by every copy of the model;
    /// only its triangles count, not its inside.
    Mesh(Arc<MeshShape>),
}

/// Relative convergence tolerance of parry's (f64) GJK: sqrt(10·ε).
pub const GJK_EPS_REL: f64 = 4.712e-8;

impl Shape {
    /// World box of the placed shape (conservative for meshes).
    pub fn aabb(&self, pose: &Pose) -> Aabb {
        match self {
            Shape::Convex(c) => c.aabb(pose),
            Shape::Mesh(m) => m.aabb(pose),
        }
    }

    /// Upper bound of |x − c| over the placed shape.
    pub fn reach_from(&self, pose: &Pose, c: Vector) -> f64 {
        match self {
            Shape::Convex(s) => s.reach_from(pose, c),
            Shape::Mesh(m) => m.reach_from(pose, c),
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
    /// Per pair, what its last boolean test found (see [`HitWarm`]); apart
    /// from `warm` so that booleans never change distance answers.
    hits: Vec<HitWarm>,
    /// Per pair, the warm start of a part mesh's enclosing primitive (see
    /// [`proxy_distance`]): `warm` describes the mesh's triangles.
    proxy_warm: Vec<WarmStart>,
    simplex: Option<VoronoiSimplex>,
    near: NearLists,
}

/// A fresh identity for an immutable model (part or world), so that
/// scratch caches made for one are never used for another.
pub(crate) fn next_model_id() -> u64 {
    static NEXT: AtomicU64 = AtomicU64::new(0);
    NEXT.fetch_add(1, Ordering::Relaxed)
}

impl QueryScratch {
    /// Empty scratch; it grows to the models' sizes on first use.
    pub fn new() -> Self {
        Self::default()
    }
}

/// Do two placed shapes touch or overlap? For meshes this means a triangle
/// touches: a shape enclosed by a mesh does not. The first is the part's
/// (a mesh there is tried as its enclosing primitive first).
#[inline]
pub fn intersects(
    a: &Shape,
    pa: &Pose,
    b: &Shape,
    pb: &Pose,
    simplex: &mut VoronoiSimplex,
) -> bool {
    match (a, b) {
        (Shape::Convex(a), Shape::Convex(b)) => convex::intersects(a, pa, b, pb, simplex),
        // With meshes: as with a cache that remembers nothing.
        _ => intersects_warm(a, pa, b, pb, simplex, &mut HitWarm::default()),
    }
}

/// What a pair's last boolean test found, to look at first next time:
/// for two primitives their separating axis (zero: none), with meshes the
/// triangles that touched. Either only orders the work: the answer is the
/// same whatever it holds.
#[derive(Debug, Clone, Copy)]
pub(crate) struct HitWarm {
    /// Separating axis of two primitives, in the first one's frame.
    pub axis: Vector,
    /// Touching triangles, [`trimesh::NO_TRIANGLE`] when unknown: `[0]`
    /// the part mesh's (against a primitive, or its pair's with a world
    /// mesh), `[1]` the world mesh's of that pair, `[2]` the world mesh's
    /// that a primitive (the part, or a part mesh's enclosing one) touched.
    pub tris: [u32; 3],
}

impl Default for HitWarm {
    fn default() -> Self {
        HitWarm {
            axis: Vector::ZERO,
            tris: [trimesh::NO_TRIANGLE; 3],
        }
    }
}

/// [`intersects`] looking first where the pair's last test found its
/// answer ([`HitWarm`]; for primitives see [`convex::intersects_warm`]).
/// A part nudged along an edge, or a candidate beside the last one, mostly
/// meets the world where it met it before: among a seated peg's
/// thousand triangle pairs, the one that touched usually touches again.
pub(crate) fn intersects_warm(
    a: &Shape,
    pa: &Pose,
    b: &Shape,
    pb: &Pose,
    simplex: &mut VoronoiSimplex,
    hit: &mut HitWarm,
) -> bool {
    let tris = &mut hit.tris;
    match (a, b) {
        (Shape::Convex(a), Shape::Convex(b)) => {
            convex::intersects_warm(a, pa, b, pb, simplex, &mut hit.axis)
        }
        (Shape::Mesh(m), Shape::Convex(c)) => {
            let (p, pp) = m.proxy(pa);
            convex::intersects(p, &pp, c, pb, simplex)
                && trimesh::mesh_convex_intersects_from(m, pa, c, pb, simplex, &mut tris[0])
        }
        (Shape::Convex(c), Shape::Mesh(m)) => {
            trimesh::mesh_convex_intersects_from(m, pb, c, pa, simplex, &mut tris[2])
        }
        (Shape::Mesh(a), Shape::Mesh(b)) => {
            // Clear of one mesh's enclosing primitive is clear of the mesh:
            // a tessellated peg in its bore is decided by the primitive
            // against the bore's triangles, not by its triangles' pairs.
            let (c, pc) = a.proxy(pa);
            let (first, pair) = tris.split_at_mut(2);
            trimesh::mesh_convex_intersects_from(b, pb, c, &pc, simplex, &mut pair[0])
                && trimesh::mesh_mesh_intersects_from(a, pa, b, pb, first)
        }
    }
}

/// A proven lower bound on the distance between two placed shapes (tight
/// to f64 rounding when GJK converges, and for meshes within
/// [`MESH_PRUNE_SLACK`] of it): 0 when they touch or overlap, and `cap`
/// whenever the distance is at least `cap`.
pub fn distance_capped(
    a: &Shape,
    pa: &Pose,
    b: &Shape,
    pb: &Pose,
    cap: f64,
    simplex: &mut VoronoiSimplex,
    warm: &mut WarmStart,
) -> f64 {
    let (seen, skipped) = distance_split(a, pa, b, pb, cap, simplex, warm);
    seen.min(skipped)
}

/// [`distance_capped`] as a [`trimesh::Split`]: what GJK saw, and the
/// bound of what the mesh traversal skipped.
#[inline]
pub(crate) fn distance_split(
    a: &Shape,
    pa: &Pose,
    b: &Shape,
    pb: &Pose,
    cap: f64,
    simplex: &mut VoronoiSimplex,
    warm: &mut WarmStart,
) -> trimesh::Split {
    match (a, b) {
        (Shape::Convex(a), Shape::Convex(b)) => (
            convex::distance_capped(a, pa, b, pb, cap, simplex, warm),
            f64::INFINITY,
        ),
        (Shape::Mesh(m), Shape::Convex(c)) => {
            trimesh::mesh_convex_distance(m, pa, c, pb, cap, simplex, warm)
        }
        (Shape::Convex(c), Shape::Mesh(m)) => {
            trimesh::mesh_convex_distance(m, pb, c, pa, cap, simplex, warm)
        }
        (Shape::Mesh(a), Shape::Mesh(b)) => {
            trimesh::mesh_mesh_distance(a, pa, b, pb, cap, simplex, warm)
        }
    }
}

/// A part mesh's enclosing primitive answers a distance query for it when
/// its distance (capped) is at least this many times the primitive's slack
/// ([`MeshShape::proxy_slack`]): the answer is then at most a tenth below
/// the mesh's (for convex meshes; loose proxies are rarely asked).
pub const PROXY_DISTANCE_SLACKS: f64 = 10.0;

/// The distance between part mesh `m`'s enclosing primitive and `b` (up
/// to `cap`), when it is capped or at least `slacks` slacks; `None`: ask
/// the mesh. (Measured on sm465-mesh: whole runs 195 -> 92 ms median, the
/// mesh pair walks answered by the cylinder they are tessellated from.)
pub(crate) fn proxy_distance(
    m: &MeshShape,
    pm: &Pose,
    b: &Shape,
    pb: &Pose,
    (cap, slacks): (f64, f64),
    simplex: &mut VoronoiSimplex,
    warm: &mut WarmStart,
) -> Option<trimesh::Split> {
    let slack = m.proxy_slack();
    if !slack.is_finite() {
        return None;
    }
    let (c, pc) = m.proxy(pm);
    let (d, skipped) = match b {
        Shape::Convex(w) => (
            convex::distance_capped(c, &pc, w, pb, cap, simplex, warm),
            f64::INFINITY,
        ),
        Shape::Mesh(w) => trimesh::mesh_convex_distance(w, pb, c, &pc, cap, simplex, warm),
    };
    // Touching the primitive says nothing of the mesh (an obstacle in a
    // fork's gap): the triangles decide.
    let least = d.min(skipped);
    (least >= cap || (least > 0.0 && least >= slacks * slack)).then_some((d, skipped))
}

/// What the previous query of one shape pair left for the next: its
/// separating axis (in the first shape's frame, or the mesh's; zero when
/// unknown), its answer, and for meshes the nearest triangle(s).
#[derive(Debug, Clone, Copy)]
pub struct WarmStart {
    /// Separating axis found last time, in the first shape's (or the mesh's)
    /// frame; zero when unknown.
    pub axis: Vector,
    /// The distance answered last time, in metres (infinity: none yet).
    pub last: f64,
    /// Nearest triangles found last time: the mesh's in `[0]` for a mesh and
    /// a primitive, one per mesh for two meshes; `u32::MAX` when unknown.
    pub tri: [u32; 2],
    /// Gaps from this far (metres) count as far from contact: there a
    /// cached axis's bound is used, without GJK, whenever it has not
    /// dropped since the pair's last answer (near contact only when it is
    /// tight). An acceptance rule, never a matter of safety (every answer
    /// is a proven bound), but one that must follow the problem's scale:
    /// the world sets it on each query from the part's size
    /// ([`WARM_FAR_PER_RADIUS`]); infinity (the default) accepts tight
    /// bounds only.
    pub far: f64,
    /// The nearest points GJK found last time for two primitives: shape
    /// 1's in its frame, shape 2's in its own (`None`: unknown, or a mesh
    /// pair, whose triangles share the cache). Their difference starts the
    /// next GJK: near-parallel faces give support points anywhere on a
    /// rim, far from the nearest points, and the simplex then has to crawl
    /// back across the face.
    pub near: Option<[Vector; 2]>,
    /// Directional mesh step bounds this pair still skips (going straight
    /// to the distance query) since its last one ran over its budget
    /// ([`STEP_GJK_BUDGET`], [`STEP_TRIANGLE_BUDGET`]).
    pub skip: u32,
    /// The world triangle that limited the part mesh's enclosing primitive
    /// last time (see [`MeshShape::proxy`]; `u32::MAX`: unknown).
    pub proxy_tri: u32,
    /// Step bounds this pair still takes without the enclosing primitive
    /// since it last proved too little.
    pub proxy_skip: u32,
    /// Step bounds this pair still takes from the enclosing primitive
    /// alone since it last came close to the triangles' bound.
    pub proxy_trust: u32,
}

/// [`WarmStart::far`] as a fraction of the part's radius: 1 mm for the
/// SM-465 mainshaft, ten clearance floors at the default floor. A bound
/// that is 2 % loose there shortens a certified step by about 2 %; nearer
/// contact, where a step is the gap less the floor, it could stall an edge.
pub const WARM_FAR_PER_RADIUS: f64 = 2.6e-3;

impl Default for WarmStart {
    fn default() -> Self {
        WarmStart {
            axis: Vector::ZERO,
            last: f64::INFINITY,
            tri: [u32::MAX; 2],
            far: f64::INFINITY,
            near: None,
            skip: 0,
            proxy_tri: u32::MAX,
            proxy_skip: 0,
            proxy_trust: 0,
        }
    }
}

/// Lower bound on the distance between anything inside two boxes.
pub fn aabb_distance(a: &Aabb, b: &Aabb) -> f64 {
    let gap = (a.mins - b.maxs).max(b.mins - a.maxs).max(Vector::ZERO);
    gap.length()
}

/// The scratch split into the parts one query uses at once.
pub(crate) struct ScratchParts<'a> {
    pub poses: &'a [Pose],
    pub aabbs: &'a [Aabb],
    pub pairs: &'a mut Vec<u128>,
    pub warm: &'a mut Vec<WarmStart>,
    pub simplex: &'a mut VoronoiSimplex,
}

/// The scratch split for queries that go through [`NearLists`] and place
/// shapes one at a time.
pub(crate) struct NearParts<'a> {
    pub aabbs: &'a [Aabb],
    pub pairs: &'a mut Vec<u128>,
    pub warm: &'a mut Vec<WarmStart>,
    pub hits: &'a mut Vec<HitWarm>,
    pub proxy_warm: &'a mut Vec<WarmStart>,
    pub simplex: &'a mut VoronoiSimplex,
    pub near: &'a mut NearLists,
}

impl QueryScratch {
    pub(crate) fn near_parts(&mut self) -> NearParts<'_> {
        NearParts {
            aabbs: &self.aabbs,
            pairs: &mut self.pairs,
            warm: &mut self.warm,
            hits: &mut self.hits,
            proxy_warm: &mut self.proxy_warm,
            simplex: self.simplex.get_or_insert_with(VoronoiSimplex::new),
            near: &mut self.near,
        }
    }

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
