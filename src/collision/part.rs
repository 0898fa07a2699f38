//! The robot as one rigid part: its collision shapes at a fixed joint
//! configuration, relative to the root link.

use std::collections::HashMap;
use std::sync::Arc;

use nalgebra::{Isometry3, Point3};
use parry3d_f64::bounding_volume::{Aabb, BoundingVolume};
use parry3d_f64::math::{Mat3, Pose, Vector};

use super::{Convex, MeshShape, QueryScratch, Shape, next_model_id};
use crate::error::ModelError;
use crate::geometry::{Geometry, within_limit};
use crate::math::{aabb_from_parry, to_parry};
use crate::mesh::TriangleMesh;
use crate::robot::{RigidBodyTree, ShapeSpec};

/// Supplies the triangles of a `<mesh>` collision element, given the
/// element and its link's name (the file loader lives elsewhere).
pub type MeshSource<'a> = dyn FnMut(&ShapeSpec, &str) -> Result<Arc<TriangleMesh>, ModelError> + 'a;

/// One collision shape of the robot, posed relative to the root link.
#[derive(Debug, Clone)]
pub struct PartShape {
    /// Name of the body (link) the shape belongs to.
    pub link: String,
    /// The shape in its own frame (parry convention: cylinders along local
    /// y).
    pub shape: Shape,
    /// Pose in the root-link frame, parry convention (cylinder along y).
    pub pose: Pose,
}

/// The robot as one rigid part. Immutable and shareable.
#[derive(Debug, Clone)]
pub struct RigidPart {
    shapes: Vec<PartShape>,
    /// Centre of the shapes' bounding box in the root-link frame.
    centre: Point3<f64>,
    /// Largest distance from the centre to any point of the part.
    radius: f64,
    /// Per shape, the largest distance from the centre to its points.
    reach: Vec<f64>,
    /// Bounding box in the root-link frame.
    bounds: (Point3<f64>, Point3<f64>),
    /// Per shape, its pose as a rotation matrix: boxes are placed by a few
    /// matrix products, without quaternions.
    rot: Vec<Mat3>,
    /// Tells scratch caches which part filled them (clones share it: the
    /// part is immutable).
    id: u64,
    /// The symmetries about [`Self::centre`], found when first asked (see
    /// `symmetry.rs`): a mesh's matching costs a hash per vertex and
    /// triangle, and every plan's post-processing asks.
    pub(super) symmetries: std::sync::OnceLock<Vec<Mat3>>,
}

impl RigidPart {
    /// Collision shapes of a primitive-only `tree` at configuration `q`;
    /// a mesh is an error naming the link and file.
    pub fn new(tree: &RigidBodyTree, q: &[f64]) -> Result<Self, ModelError> {
        Self::with_meshes(tree, q, &mut |spec, link| {
            let Geometry::Mesh { filename, .. } = &spec.geometry else {
                unreachable!("asked for the triangles of a primitive")
            };
            Err(ModelError::MeshUnsupported {
                path: tree.source().to_path_buf(),
                link: link.to_string(),
                filename: filename.clone(),
            })
        })
    }

    /// Collision shapes of `tree` at configuration `q`, the triangles of
    /// each mesh element coming from `meshes`. A mesh handed out twice (the
    /// same `Arc`) gets one BVH.
    pub fn with_meshes(
        tree: &RigidBodyTree,
        q: &[f64],
        meshes: &mut MeshSource<'_>,
    ) -> Result<Self, ModelError> {
        let shapes = Self::shapes_of(tree, q, meshes)?;
        if shapes.is_empty() {
            return Err(ModelError::NoCollisionGeometry {
                path: tree.source().to_path_buf(),
            });
        }
        // A part mesh's proxy slack is what its first distance query asks
        // (the start's clearance): made here, it is made while the world
        // may still be loading on the other core.
        for s in &shapes {
            if let Shape::Mesh(m) = &s.shape {
                m.proxy_slack();
            }
        }
        let mut aabb = shapes[0].shape.aabb(&shapes[0].pose);
        for s in &shapes[1..] {
            aabb.merge(&s.shape.aabb(&s.pose));
        }
        let (lo, hi) = aabb_from_parry(&aabb);
        let centre = nalgebra::center(&lo, &hi);
        let c = to_parry(&Isometry3::translation(centre.x, centre.y, centre.z)).translation;
        let reach: Vec<f64> = shapes
            .iter()
            .map(|s| s.shape.reach_from(&s.pose, c))
            .collect();
        let radius = reach.iter().copied().fold(0.0_f64, f64::max);
        let rot = shapes
            .iter()
            .map(|s| Mat3::from_quat(s.pose.rotation))
            .collect();
        Ok(RigidPart {
            shapes,
            centre,
            radius,
            reach,
            bounds: (lo, hi),
            rot,
            id: next_model_id(),
            symmetries: std::sync::OnceLock::new(),
        })
    }

    /// The collision shapes of `tree` at `q`, relative to its root (none
    /// for a tree without collision geometry: an empty world is free space).
    pub(crate) fn shapes_of(
        tree: &RigidBodyTree,
        q: &[f64],
        meshes: &mut MeshSource<'_>,
    ) -> Result<Vec<PartShape>, ModelError> {
        let mut poses = Vec::new();
        tree.body_poses(&Isometry3::identity(), q, &mut poses)?;
        // Keyed by address; each entry keeps its mesh alive so that no later
        // mesh can be allocated at the same address.
        let mut built: HashMap<*const TriangleMesh, (Arc<TriangleMesh>, Arc<MeshShape>)> =
            HashMap::new();
        let mut shapes = Vec::new();
        for spec in tree.collisions() {
            let link = tree.bodies()[spec.body].name.clone();
            let (shape, fix) = match Convex::from_geometry(&spec.geometry) {
                Some((c, fix)) => (Shape::Convex(c), fix),
                None => {
                    let mesh = meshes(spec, &link)?;
                    let shape = match built.get(&Arc::as_ptr(&mesh)) {
                        Some((_, s)) => s.clone(),
                        None => {
                            let s = Arc::new(MeshShape::new(&mesh).map_err(|defect| {
                                ModelError::InvalidMesh {
                                    path: tree.source().to_path_buf(),
                                    link: link.clone(),
                                    filename: mesh_filename(&spec.geometry),
                                    defect,
                                }
                            })?);
                            built.insert(Arc::as_ptr(&mesh), (mesh.clone(), s.clone()));
                            s
                        }
                    };
                    (Shape::Mesh(shape), Isometry3::identity())
                }
            };
            let pose = to_parry(&(poses[spec.body] * spec.origin * fix));
            check_placement(tree, &link, &shape, &pose)?;
            shapes.push(PartShape { link, shape, pose });
        }
        Ok(shapes)
    }

    /// Every collision shape, posed in the root-link frame.
    pub fn shapes(&self) -> &[PartShape] {
        &self.shapes
    }

    /// Centre of the shapes' bounding box in the root-link frame: the pivot
    /// states rotate the part about.
    pub fn centre(&self) -> Point3<f64> {
        self.centre
    }

    /// Bounds |x − centre| over every point of the part (every mesh vertex
    /// included): the state-space metric and edge certification rely on it.
    pub fn radius(&self) -> f64 {
        self.radius
    }

    /// Per shape, a bound on |x − centre| over its points (the largest is
    /// [`Self::radius`]): per-shape motion bounds rely on it.
    pub fn shape_reach(&self) -> &[f64] {
        &self.reach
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
            aabb.merge(&s.shape.aabb(&(b * s.pose)));
        }
        aabb
    }

    /// Fills the scratch with world poses and boxes of every shape.
    pub(crate) fn place(&self, base: &Isometry3<f64>, scratch: &mut QueryScratch) {
        let b = self.place_boxes(base, scratch);
        scratch.poses.clear();
        scratch.poses.extend(self.shapes.iter().map(|s| b * s.pose));
    }

    /// Fills the scratch with the world boxes of every shape only, and
    /// returns the parry base pose: queries that reach few pairs place
    /// those shapes with [`Self::shape_pose`]. The base rotation becomes a
    /// matrix once, so that each primitive's box costs a matrix-vector
    /// product or two (quaternion products cost several times that).
    pub(crate) fn place_boxes(&self, base: &Isometry3<f64>, scratch: &mut QueryScratch) -> Pose {
        let b = to_parry(base);
        let r = Mat3::from_quat(b.rotation);
        scratch.aabbs.clear();
        for (s, m) in self.shapes.iter().zip(&self.rot) {
            let centre = r * s.pose.translation + b.translation;
            scratch.aabbs.push(match &s.shape {
                Shape::Convex(c) => c.aabb_rotated(&r, m, centre),
                Shape::Mesh(mesh) => mesh.aabb(&(b * s.pose)),
            });
        }
        b
    }

    /// World pose of shape `i` for a parry base pose (see
    /// [`Self::place_boxes`]).
    #[inline]
    pub(crate) fn shape_pose(&self, base: &Pose, i: usize) -> Pose {
        *base * self.shapes[i].pose
    }

    /// Which part this is, for scratch caches.
    pub(crate) fn id(&self) -> u64 {
        self.id
    }
}

fn mesh_filename(g: &Geometry) -> String {
    match g {
        Geometry::Mesh { filename, .. } => filename.clone(),
        _ => String::new(),
    }
}

/// Rejects a shape whose composed pose is not finite or lies, with its
/// extent, beyond [`crate::geometry::MAX_COORDINATE`]: every query after
/// this may then assume coordinates whose squares neither overflow nor
/// lose the clearance floor to rounding.
fn check_placement(
    tree: &RigidBodyTree,
    link: &str,
    shape: &Shape,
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
    let reach = shape.reach_from(&Pose::IDENTITY, Vector::ZERO);
    let far = t.abs().max_element() + reach;
    if !within_limit(far) {
        return Err(fail("extent", far));
    }
    Ok(())
}
