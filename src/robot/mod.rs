//! The kinematic rigid-body tree, as MATLAB's `rigidBodyTree` holds a robot:
//! bodies, the joints between them, and each body's geometry.
//!
//! The tree is immutable once loaded (and so `Send + Sync`); forward
//! kinematics writes into buffers the caller owns, the way pinocchio keeps
//! `Model` apart from `Data`.

mod guard;
mod load;
mod minify;
mod reader;
mod sanitize;

pub use guard::MAX_DEPTH;

/// For `fuzzing` and tests: the robots the direct reader and urdf-rs make
/// of the same URDF text, as `Debug` text (urdf-rs's types have no
/// equality), when the guard passes the file and the direct reader takes
/// it; urdf-rs's side is its error message when it rejects the file.
#[doc(hidden)]
pub fn both_readers(text: &str) -> Option<(String, Result<String, String>)> {
    let path = Path::new("input.urdf");
    let scan = guard::scan_xml(text, path).ok()?;
    let sanitize::Cuts { cut, .. } = sanitize::cuts(&scan.elements, path).ok()?;
    guard::validate_scan(&scan.elements, &cut, path).ok()?;
    let direct = reader::read(text, &scan, &cut)?;
    let slow = minify::parse_urdf_rs(text, &scan, &cut, path);
    Some((
        format!("{direct:?}"),
        slow.map(|r| format!("{r:?}")).map_err(|e| e.to_string()),
    ))
}

use std::path::{Path, PathBuf};

use nalgebra::{Isometry3, Translation3, Unit, UnitQuaternion, Vector3};

use crate::error::{ModelError, UrdfError};
use crate::geometry::Geometry;

/// How a joint moves its child body.
#[derive(Debug, Clone, PartialEq)]
pub enum JointKind {
    /// Rigidly attached: no joint variable.
    Fixed,
    /// Rotation about `axis` (in the joint frame), within limits.
    Revolute {
        /// Unit rotation axis in the joint frame; positive values turn
        /// counter-clockwise about it (radians).
        axis: Unit<Vector3<f64>>,
    },
    /// Rotation about `axis` without limits.
    Continuous {
        /// Unit rotation axis in the joint frame (radians about it).
        axis: Unit<Vector3<f64>>,
    },
    /// Translation along `axis`, within limits.
    Prismatic {
        /// Unit translation direction in the joint frame (metres along it).
        axis: Unit<Vector3<f64>>,
    },
}

/// A mimic joint follows another joint: value = multiplier · other + offset.
#[derive(Debug, Clone, PartialEq)]
pub struct Mimic {
    /// Index of the followed joint's variable in a configuration.
    pub variable: usize,
    /// Factor applied to the followed joint's value.
    pub multiplier: f64,
    /// Added after the multiplier (radians, or metres for prismatic joints).
    pub offset: f64,
}

/// The joint that attaches a body to its parent.
#[derive(Debug, Clone)]
pub struct Joint {
    /// The joint's name in the URDF (unique in the file).
    pub name: String,
    /// How it moves, with its axis.
    pub kind: JointKind,
    /// Pose of the joint frame in the parent body's frame.
    pub origin: Isometry3<f64>,
    /// (lower, upper); `None` when unlimited (continuous joints, and, as in
    /// `k`, joints whose lower and upper limits are equal).
    pub limits: Option<(f64, f64)>,
    /// Index into a configuration vector, for independent movable joints.
    pub variable: Option<usize>,
    /// Set when the joint follows another (then `variable` is `None`).
    pub mimic: Option<Mimic>,
}

/// One `<collision>` or `<visual>` element of a body.
#[derive(Debug, Clone)]
pub struct ShapeSpec {
    /// Index of the body the shape belongs to.
    pub body: usize,
    /// Pose of the shape in its body's frame.
    pub origin: Isometry3<f64>,
    /// The shape, in metres, in the shape's own frame (`origin`).
    pub geometry: Geometry,
    /// RGBA colour of a visual, when the URDF gives one.
    pub rgba: Option<[f64; 4]>,
    /// Name of a visual's `<material>`, when it has a non-empty one.
    pub material: Option<String>,
}

/// One link of the tree.
#[derive(Debug, Clone)]
pub struct Body {
    /// The link's name in the URDF (unique in the file).
    pub name: String,
    /// Parent body index; `None` only for the root (index 0).
    pub parent: Option<usize>,
    /// The joint from the parent; `None` only for the root.
    pub joint: Option<Joint>,
}

/// A robot loaded from URDF: bodies in topological order (parents before
/// children, the root first), collision and visual shapes.
#[derive(Debug, Clone)]
pub struct RigidBodyTree {
    source: PathBuf,
    name: String,
    bodies: Vec<Body>,
    variables: Vec<usize>,
    collisions: Vec<ShapeSpec>,
    visuals: Vec<ShapeSpec>,
    warnings: Vec<String>,
}

impl RigidBodyTree {
    /// Loads and validates a URDF file.
    pub fn from_urdf_file(path: impl AsRef<Path>) -> Result<Self, UrdfError> {
        let path = path.as_ref();
        let text = std::fs::read_to_string(path).map_err(|source| UrdfError::Read {
            path: path.to_path_buf(),
            source,
        })?;
        Self::from_urdf_str(&text, path)
    }

    /// Loads and validates URDF text; `source` names it in errors.
    pub fn from_urdf_str(text: &str, source: impl AsRef<Path>) -> Result<Self, UrdfError> {
        load::build(text, source.as_ref())
    }

    /// The file the tree was loaded from.
    pub fn source(&self) -> &Path {
        &self.source
    }

    /// What loading left out (visuals it cannot draw), one line each,
    /// naming the file and element.
    pub fn warnings(&self) -> &[String] {
        &self.warnings
    }

    /// The URDF robot name.
    pub fn name(&self) -> &str {
        &self.name
    }

    /// Every body, parents before children, the root first.
    pub fn bodies(&self) -> &[Body] {
        &self.bodies
    }

    /// The root body (the one with no parent): the link whose pose the
    /// planner moves.
    pub fn root(&self) -> &Body {
        &self.bodies[0]
    }

    /// Index in [`Self::bodies`] of the link named `name`.
    pub fn body_index(&self, name: &str) -> Option<usize> {
        self.bodies.iter().position(|b| b.name == name)
    }

    /// Every `<collision>` shape, each in its body's frame.
    pub fn collisions(&self) -> &[ShapeSpec] {
        &self.collisions
    }

    /// Every `<visual>` shape it can draw, each in its body's frame.
    pub fn visuals(&self) -> &[ShapeSpec] {
        &self.visuals
    }

    /// Number of independent joint variables (mimic joints excluded).
    pub fn dof(&self) -> usize {
        self.variables.len()
    }

    /// The joints behind each configuration entry, in order.
    pub fn variable_joints(&self) -> impl Iterator<Item = &Joint> {
        self.variables
            .iter()
            .filter_map(|&b| self.bodies[b].joint.as_ref())
    }

    /// All joints 0, clamped into their limits.
    pub fn home(&self) -> Vec<f64> {
        self.variable_joints()
            .map(|j| match j.limits {
                Some((lo, hi)) => 0.0_f64.clamp(lo, hi),
                None => 0.0,
            })
            .collect()
    }

    /// The home configuration with some joints set by name; unknown names,
    /// mimic joints, non-finite values and values outside limits are errors.
    pub fn configuration(&self, assignments: &[(String, f64)]) -> Result<Vec<f64>, ModelError> {
        let mut q = self.home();
        for (name, value) in assignments {
            let Some(joint) = self
                .bodies
                .iter()
                .filter_map(|b| b.joint.as_ref())
                .find(|j| &j.name == name)
            else {
                return Err(ModelError::UnknownJoint {
                    name: name.clone(),
                    known: self.variable_joints().map(|j| j.name.clone()).collect(),
                });
            };
            if joint.mimic.is_some() {
                return Err(ModelError::MimicJointSet { name: name.clone() });
            }
            let Some(var) = joint.variable else {
                return Err(ModelError::UnknownJoint {
                    name: name.clone(),
                    known: self.variable_joints().map(|j| j.name.clone()).collect(),
                });
            };
            if !value.is_finite() {
                return Err(ModelError::NonFiniteJoint {
                    name: name.clone(),
                    value: *value,
                });
            }
            if let Some((lower, upper)) = joint.limits
                && (*value < lower || *value > upper)
            {
                return Err(ModelError::OutOfLimits {
                    name: name.clone(),
                    value: *value,
                    lower,
                    upper,
                });
            }
            q[var] = *value;
        }
        Ok(q)
    }

    /// Forward kinematics: the world pose of every body (indexed like
    /// [`Self::bodies`]) for a base pose applied to the root and a
    /// configuration. `poses` is the caller's buffer, reused across calls.
    pub fn body_poses(
        &self,
        base: &Isometry3<f64>,
        q: &[f64],
        poses: &mut Vec<Isometry3<f64>>,
    ) -> Result<(), ModelError> {
        if q.len() != self.dof() {
            return Err(ModelError::ConfigLength {
                expected: self.dof(),
                got: q.len(),
            });
        }
        poses.clear();
        poses.push(*base);
        for body in &self.bodies[1..] {
            // Validation guarantees both are present for non-root bodies.
            let (Some(parent), Some(joint)) = (body.parent, body.joint.as_ref()) else {
                unreachable!("non-root body without a parent joint")
            };
            let value = match (&joint.mimic, joint.variable) {
                (Some(m), _) => m.multiplier * q[m.variable] + m.offset,
                (None, Some(v)) => q[v],
                (None, None) => 0.0,
            };
            let pose = poses[parent] * joint.origin * joint_motion(&joint.kind, value);
            poses.push(pose);
        }
        Ok(())
    }

    /// MATLAB's `getTransform`: world pose of one body.
    pub fn transform(
        &self,
        base: &Isometry3<f64>,
        q: &[f64],
        body: &str,
    ) -> Option<Isometry3<f64>> {
        let index = self.body_index(body)?;
        let mut poses = Vec::with_capacity(self.bodies.len());
        self.body_poses(base, q, &mut poses).ok()?;
        Some(poses[index])
    }

    /// World pose of every collision shape, given body poses from
    /// [`Self::body_poses`].
    pub fn collision_poses(&self, body_poses: &[Isometry3<f64>]) -> Vec<Isometry3<f64>> {
        self.collisions
            .iter()
            .map(|s| body_poses[s.body] * s.origin)
            .collect()
    }
}

fn joint_motion(kind: &JointKind, value: f64) -> Isometry3<f64> {
    match kind {
        JointKind::Fixed => Isometry3::identity(),
        JointKind::Revolute { axis } | JointKind::Continuous { axis } => Isometry3::from_parts(
            Translation3::identity(),
            UnitQuaternion::from_axis_angle(axis, value),
        ),
        JointKind::Prismatic { axis } => Isometry3::from_parts(
            Translation3::from(axis.into_inner() * value),
            UnitQuaternion::identity(),
        ),
    }
}

#[cfg(test)]
mod tests;
