//! The static world: every collision shape of a world URDF at its home
//! configuration, in world coordinates, with a broad phase.

mod step;

pub use step::EdgeMotion;

use std::path::Path;

use nalgebra::{Isometry3, Point3};
use parry3d_f64::bounding_volume::{Aabb, BoundingVolume};
use parry3d_f64::math::{Pose, Vector};
use parry3d_f64::partitioning::{Bvh, BvhBuildStrategy};

use crate::collision::{
    HitWarm, MeshSource, NearParts, PROXY_DISTANCE_SLACKS, QueryScratch, RigidPart, ScratchParts,
    Shape, WARM_FAR_PER_RADIUS, WarmStart, aabb_distance, distance_split, intersects,
    intersects_warm, next_model_id, proxy_distance,
};

/// [`World::distance`] answers a part mesh by its enclosing primitive
/// when that is at least this many times its slack away: within a
/// hundredth of the triangles' distance (for a convex mesh the surface is
/// within the slack of the primitive's), the tolerance the triangle walk
/// itself keeps ([`crate::collision::MESH_PRUNE_SLACK`]), and a finely
/// tessellated peg seated in its bore (hundreds of triangle pairs about
/// as near) costs one primitive's walk of the bore.
pub const EXACT_PROXY_SLACKS: f64 = 100.0;
use crate::error::{LoadError, ModelError};
use crate::geometry::within_limit;
use crate::math::aabb_from_parry;
use crate::robot::RigidBodyTree;

/// Above this many shapes the world gets a BVH; below it a flat loop with an
/// AABB pre-filter is faster (measured on the 26-shape SM-465 case).
pub const BVH_MIN_SHAPES: usize = 64;

/// How far beyond a part shape's box its list of nearby world shapes
/// looks, relative to the part's radius: a list outlives moves of about
/// this much (a few edge-validation steps of a part among close
/// obstacles), and costs one scan of the world to make. Any positive value
/// gives the same answers.
const NEAR_GROW_REL: f64 = 0.05;

/// Can the geometry represent the part at this pose? Queries answer "in
/// contact" (collision, zero distance) for poses that are not finite or
/// beyond [`crate::geometry::MAX_COORDINATE`]: the safe verdict, never a
/// NaN. Callers that take poses from users reject them first, with a
/// message.
fn representable(base: &Isometry3<f64>) -> bool {
    base.translation.vector.iter().all(|&v| within_limit(v))
        && base.rotation.coords.iter().all(|v| v.is_finite())
}

/// One world shape, placed. A mesh is one shape here, with its own BVH
/// inside.
#[derive(Debug, Clone)]
pub struct WorldShape {
    /// Name of the world link the shape belongs to.
    pub link: String,
    /// The shape in its own frame (parry convention: cylinders along local
    /// y).
    pub shape: Shape,
    /// Pose of the shape in the world frame (including the URDF-z to parry-y
    /// turn of cylinders).
    pub pose: Pose,
    /// World-frame bounding box of the placed shape (conservative for
    /// meshes).
    pub aabb: Aabb,
}

enum BroadPhase {
    Flat,
    Bvh(Bvh),
}

/// The world model: immutable once built, shareable across threads.
pub struct World {
    tree: RigidBodyTree,
    shapes: Vec<WorldShape>,
    aabb: Aabb,
    broad: BroadPhase,
    /// Tells scratch caches which world filled them.
    id: u64,
}

impl std::fmt::Debug for World {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("World")
            .field("source", &self.tree.source())
            .field("shapes", &self.shapes.len())
            .finish()
    }
}

impl World {
    /// Loads a primitive-only world URDF (see [`World::from_tree`]); a mesh
    /// collision element is an error.
    pub fn from_urdf_file(path: impl AsRef<Path>) -> Result<Self, LoadError> {
        let tree = RigidBodyTree::from_urdf_file(path)?;
        Self::from_tree(tree)
    }

    /// The world of a primitive-only tree at its home configuration with
    /// its root at the origin; a mesh is an error naming the link and file.
    pub fn from_tree(tree: RigidBodyTree) -> Result<Self, LoadError> {
        let mut refuse = |spec: &crate::robot::ShapeSpec, link: &str| {
            Err(ModelError::MeshUnsupported {
                path: tree.source().to_path_buf(),
                link: link.to_string(),
                filename: match &spec.geometry {
                    crate::geometry::Geometry::Mesh { filename, .. } => filename.clone(),
                    _ => String::new(),
                },
            })
        };
        let shapes = RigidPart::shapes_of(&tree, &tree.home(), &mut refuse)?;
        Ok(Self::from_shapes(tree, shapes))
    }

    /// The world at its home configuration, the triangles of each mesh
    /// element coming from `meshes` (see [`RigidPart::with_meshes`]).
    pub fn from_tree_with_meshes(
        tree: RigidBodyTree,
        meshes: &mut MeshSource<'_>,
    ) -> Result<Self, LoadError> {
        let shapes = RigidPart::shapes_of(&tree, &tree.home(), meshes)?;
        Ok(Self::from_shapes(tree, shapes))
    }

    /// A world of no shapes is free space: nothing collides, and distances
    /// are capped answers.
    fn from_shapes(tree: RigidBodyTree, shapes: Vec<crate::collision::PartShape>) -> Self {
        let shapes: Vec<WorldShape> = shapes
            .into_iter()
            .map(|s| WorldShape {
                aabb: s.shape.aabb(&s.pose),
                link: s.link,
                shape: s.shape,
                pose: s.pose,
            })
            .collect();
        // Invalid (empty) for an empty world: it meets no box.
        let mut aabb = Aabb::new_invalid();
        for s in &shapes {
            aabb.merge(&s.aabb);
        }
        // The one place the broad phase is chosen.
        let broad = if shapes.len() >= BVH_MIN_SHAPES {
            let leaves: Vec<Aabb> = shapes.iter().map(|s| s.aabb).collect();
            BroadPhase::Bvh(Bvh::from_leaves(BvhBuildStrategy::default(), &leaves))
        } else {
            BroadPhase::Flat
        };
        World {
            tree,
            shapes,
            aabb,
            broad,
            id: next_model_id(),
        }
    }

    /// The world's kinematic tree, as loaded.
    pub fn tree(&self) -> &RigidBodyTree {
        &self.tree
    }

    /// Every collision shape, placed in the world frame.
    pub fn shapes(&self) -> &[WorldShape] {
        &self.shapes
    }

    /// Whether the world has no collision geometry at all.
    pub fn is_empty(&self) -> bool {
        self.shapes.is_empty()
    }

    /// World bounding box (min, max); inverted (min +inf, max -inf) for an
    /// empty world.
    pub fn bounds(&self) -> (Point3<f64>, Point3<f64>) {
        aabb_from_parry(&self.aabb)
    }

    /// Whether the broad phase is a BVH (at least [`BVH_MIN_SHAPES`] shapes)
    /// rather than a flat loop.
    pub fn uses_bvh(&self) -> bool {
        matches!(self.broad, BroadPhase::Bvh(_))
    }

    /// Pushes every world shape whose box is within `reach` of `aabb`.
    fn fill_near(&self, aabb: &Aabb, reach: f64, out: &mut Vec<u32>) {
        // Squared, without a root per shape: this runs for a third of all
        // distance queries' shapes (the part moves on, or asks further).
        // (Padded a few ulps, so a shape the rooted test would keep is
        // never dropped by the square's rounding.)
        let reach2 = (reach * (1.0 + 8.0 * f64::EPSILON)).powi(2);
        let near = |j: usize| {
            let b = &self.shapes[j].aabb;
            let gap = (aabb.mins - b.maxs)
                .max(b.mins - aabb.maxs)
                .max(Vector::ZERO);
            gap.length_squared() <= reach2
        };
        match &self.broad {
            BroadPhase::Flat => {
                for j in 0..self.shapes.len() {
                    if near(j) {
                        out.push(j as u32);
                    }
                }
            }
            BroadPhase::Bvh(bvh) => out.extend(
                bvh.intersect_aabb(&aabb.loosened(reach))
                    .filter(|&j| near(j as usize)),
            ),
        }
    }

    /// Does the part at this root-link pose touch or overlap the world?
    /// (Self-collision is ignored: a rigid part cannot hit itself.)
    pub fn in_collision(
        &self,
        part: &RigidPart,
        base: &Isometry3<f64>,
        scratch: &mut QueryScratch,
    ) -> bool {
        if !representable(base) {
            return true;
        }
        let b = part.place_boxes(base, scratch);
        let grow = NEAR_GROW_REL * part.radius();
        let NearParts {
            aabbs,
            hits,
            simplex,
            near,
            ..
        } = scratch.near_parts();
        near.keep_for(self.id, part.id(), aabbs.len());
        let n_world = self.shapes.len();
        if hits.len() != aabbs.len() * n_world {
            hits.clear();
            hits.resize(aabbs.len() * n_world, HitWarm::default());
        }
        let shapes = part.shapes();
        (0..shapes.len()).any(|i| {
            let a = &aabbs[i];
            let list = near.near(i, a, 0.0, grow, |f, r, out| self.fill_near(f, r, out));
            // Most shapes meet no world box: place them only when one does.
            let mut pose = None;
            list.iter().any(|&j| {
                let w = &self.shapes[j as usize];
                w.aabb.intersects(a) && {
                    let p = pose.get_or_insert_with(|| part.shape_pose(&b, i));
                    let hit = &mut hits[i * n_world + j as usize];
                    intersects_warm(&shapes[i].shape, p, &w.shape, &w.pose, simplex, hit)
                }
            })
        })
    }

    /// Places the part's shapes in `scratch` and returns a distance no
    /// pair can exceed: twice the diagonal of the box around the world and
    /// the part, a finite stand-in for "no limit" (GJK misreports contact
    /// when handed a huge one).
    pub(crate) fn place_within_reach(
        &self,
        part: &RigidPart,
        base: &Isometry3<f64>,
        scratch: &mut QueryScratch,
    ) -> f64 {
        part.place(base, scratch);
        self.reach_around(scratch.aabbs())
    }

    /// [`Self::place_within_reach`]'s distance, for placed boxes.
    fn reach_around(&self, aabbs: &[Aabb]) -> f64 {
        let mut around = self.aabb;
        for a in aabbs {
            around.merge(a);
        }
        (around.maxs - around.mins).length() * 2.0 + 1.0
    }

    /// Smallest distance between the part and the world (0 when touching),
    /// or `cap` if it is at least `cap`. Pairs are visited in order of their
    /// box distance, which bounds the true distance from below, so most of
    /// them are never handed to GJK. A part mesh may be answered by its
    /// enclosing primitive ([`EXACT_PROXY_SLACKS`]): within a hundredth,
    /// as the triangles' walk is.
    pub fn distance(
        &self,
        part: &RigidPart,
        base: &Isometry3<f64>,
        cap: f64,
        scratch: &mut QueryScratch,
    ) -> f64 {
        self.distance_with(part, base, cap, scratch, EXACT_PROXY_SLACKS)
    }

    /// A proven lower bound on [`Self::distance`] that may fall short of it
    /// by up to a tenth: a part mesh whose enclosing primitive is many
    /// times further than it stands proud of the surface is answered by
    /// the primitive ([`crate::collision::PROXY_DISTANCE_SLACKS`]), without
    /// the triangles. What planning asks while it grows its trees: a step
    /// a tenth shorter costs less than the walk (sm465-mesh: whole runs
    /// 195 -> 92 ms median); reports keep [`Self::distance`]'s hundredth.
    pub fn distance_bound(
        &self,
        part: &RigidPart,
        base: &Isometry3<f64>,
        cap: f64,
        scratch: &mut QueryScratch,
    ) -> f64 {
        self.distance_with(part, base, cap, scratch, PROXY_DISTANCE_SLACKS)
    }

    fn distance_with(
        &self,
        part: &RigidPart,
        base: &Isometry3<f64>,
        cap: f64,
        scratch: &mut QueryScratch,
        slacks: f64,
    ) -> f64 {
        if !representable(base) {
            return 0.0;
        }
        let b = part.place_boxes(base, scratch);
        let reach = self.reach_around(scratch.aabbs());
        let cap = if cap.is_finite() {
            cap.min(reach)
        } else {
            reach
        };
        let far = WARM_FAR_PER_RADIUS * part.radius();
        let grow = NEAR_GROW_REL * part.radius();
        let NearParts {
            aabbs,
            pairs,
            warm,
            proxy_warm,
            simplex,
            near,
            ..
        } = scratch.near_parts();
        near.keep_for(self.id, part.id(), aabbs.len());
        pairs.clear();
        let n_world = self.shapes.len();
        if warm.len() != aabbs.len() * n_world {
            warm.clear();
            warm.resize(aabbs.len() * n_world, WarmStart::default());
        }
        if proxy_warm.len() != aabbs.len() * n_world {
            proxy_warm.clear();
            proxy_warm.resize(aabbs.len() * n_world, WarmStart::default());
        }
        // Keys sort by box distance: a non-negative f64's bits order like
        // the float, and the shape indices ride in the low bits.
        let key = |lb: f64, i: usize, j: usize| {
            ((lb.to_bits() as u128) << 64) | ((i as u128) << 32) | j as u128
        };
        for (i, a) in aabbs.iter().enumerate() {
            let list = near.near(i, a, cap, grow, |f, r, out| self.fill_near(f, r, out));
            for &j in list {
                let lb = aabb_distance(a, &self.shapes[j as usize].aabb);
                if lb < cap {
                    pairs.push(key(lb, i, j as usize));
                }
            }
        }
        let shapes = part.shapes();
        let mut best = cap;
        // What mesh traversals skipped as unable to improve much (see
        // `MESH_PRUNE_SLACK`): part of the answer, never a cap for others.
        let mut skipped = f64::INFINITY;
        let mut eval = |k: u128, best: f64, simplex: &mut _| {
            let (i, j) = (((k >> 32) as u32) as usize, (k as u32) as usize);
            let w = &self.shapes[j];
            let cache = &mut warm[i * n_world + j];
            cache.far = far;
            let pose = part.shape_pose(&b, i);
            // A part mesh's enclosing primitive first: where its distance is
            // many times what it stands proud of the surface, it answers for
            // the mesh (a lower bound, at most a tenth short) for a fraction
            // of the cost of the triangles' walk.
            if let Shape::Mesh(m) = &shapes[i].shape {
                let pw = &mut proxy_warm[i * n_world + j];
                pw.far = far;
                if let Some(split) =
                    proxy_distance(m, &pose, &w.shape, &w.pose, (best, slacks), simplex, pw)
                {
                    return split;
                }
            }
            distance_split(
                &shapes[i].shape,
                &pose,
                &w.shape,
                &w.pose,
                best,
                simplex,
                cache,
            )
        };
        // The nearest box first: its distance usually rules out most other
        // pairs, so only the few left need sorting.
        let Some(first) = pairs.iter().copied().min() else {
            return best;
        };
        let (seen, skip) = eval(first, best, simplex);
        (best, skipped) = (best.min(seen), skipped.min(skip));
        if best <= 0.0 {
            return 0.0;
        }
        let lb_of = |k: u128| f64::from_bits((k >> 64) as u64);
        pairs.retain(|&k| k != first && lb_of(k) < best);
        pairs.sort_unstable();
        for &k in pairs.iter() {
            if lb_of(k) >= best {
                break;
            }
            let (seen, skip) = eval(k, best, simplex);
            (best, skipped) = (best.min(seen), skipped.min(skip));
            if best <= 0.0 {
                return 0.0;
            }
        }
        // Unreachable for representable inputs; if rounding ever made a
        // NaN, no clearance is the only safe answer.
        let best = best.min(skipped);
        if best.is_nan() { 0.0 } else { best }
    }

    /// The (part link, world link) pairs of which one lies wholly inside
    /// the other's closed mesh at `base`, with `true` when the part's shape
    /// is the one inside. Meant for a free pose: a shape that touches no
    /// triangle of a closed surface is all inside it or all outside, so
    /// one point of it decides. Collisions count triangles only (meshes
    /// are surfaces), so these pairs are free; a closed mesh may still be
    /// meant as a solid, and a start inside one is usually a mistake.
    pub fn enclosures(
        &self,
        part: &RigidPart,
        base: &Isometry3<f64>,
    ) -> Vec<(String, String, bool)> {
        if !representable(base) {
            return Vec::new();
        }
        let mut scratch = QueryScratch::new();
        part.place(base, &mut scratch);
        let poses = &scratch.split().poses;
        let point = |shape: &Shape, pose: &Pose| match shape {
            // A primitive's centre is a point of the solid it is.
            Shape::Convex(_) => pose.translation,
            Shape::Mesh(m) => m.some_point(pose),
        };
        let mut out = Vec::new();
        for (i, s) in part.shapes().iter().enumerate() {
            for w in &self.shapes {
                let (p, q) = (&poses[i], &w.pose);
                let part_inside = matches!(&w.shape, Shape::Mesh(m)
                    if m.encloses(q, point(&s.shape, p)) == Some(true));
                let world_inside = matches!(&s.shape, Shape::Mesh(m)
                    if m.encloses(p, point(&w.shape, q)) == Some(true));
                if part_inside || world_inside {
                    out.push((s.link.clone(), w.link.clone(), part_inside));
                }
            }
        }
        out.dedup();
        out
    }

    /// Every (robot link, world link) pair in contact at this pose, for
    /// error messages.
    pub fn contacts(&self, part: &RigidPart, base: &Isometry3<f64>) -> Vec<(String, String)> {
        if !representable(base) {
            return Vec::new();
        }
        let mut scratch = QueryScratch::new();
        part.place(base, &mut scratch);
        let ScratchParts { poses, simplex, .. } = scratch.split();
        let mut out = Vec::new();
        for (i, s) in part.shapes().iter().enumerate() {
            for w in &self.shapes {
                if intersects(&s.shape, &poses[i], &w.shape, &w.pose, simplex) {
                    out.push((s.link.clone(), w.link.clone()));
                }
            }
        }
        out.dedup();
        out
    }
}
