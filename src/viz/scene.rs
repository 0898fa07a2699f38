//! What the picture writers draw: plain data, no planner types, so the
//! figures, the animation and the glTF export stay independent of the search.

use std::sync::Arc;

use nalgebra::{Isometry3, Point3};

use crate::geometry::Geometry;
use crate::mesh::TriangleMesh;

/// Colour of a robot solid whose URDF visual gives none: steel blue.
pub const DEFAULT_ROBOT_RGBA: [f64; 4] = [70.0 / 255.0, 130.0 / 255.0, 180.0 / 255.0, 1.0];
/// Colour of a world solid whose URDF visual gives none: a mid grey, half
/// transparent, so a robot among unpainted obstacles stays visible.
pub const DEFAULT_WORLD_RGBA: [f64; 4] = [128.0 / 255.0, 128.0 / 255.0, 128.0 / 255.0, 0.5];

/// How a solid is painted: a URDF `<material>` reduced to what pictures
/// use.
#[derive(Debug, Clone, PartialEq)]
pub struct Material {
    /// The material's name, shown in legends; `None` for an inline colour
    /// or the default colour (the legend then says "robot" or "world").
    pub name: Option<String>,
    /// sRGB red, green, blue and opacity, each 0..=1 (URDF `rgba`).
    pub rgba: [f64; 4],
}

impl Material {
    /// An unnamed material of the given colour.
    pub fn rgba(rgba: [f64; 4]) -> Material {
        Material { name: None, rgba }
    }

    /// The colour as 8-bit sRGB.
    pub fn rgb8(&self) -> (u8, u8, u8) {
        let f = |c: f64| (c * 255.0).round().clamp(0.0, 255.0) as u8;
        (f(self.rgba[0]), f(self.rgba[1]), f(self.rgba[2]))
    }

    /// Opacity clamped into 0..=1 (non-finite counts as opaque).
    pub fn alpha(&self) -> f64 {
        let a = self.rgba[3];
        if a.is_finite() {
            a.clamp(0.0, 1.0)
        } else {
            1.0
        }
    }
}

/// The surface of a solid.
#[derive(Debug, Clone)]
pub enum Solid {
    /// A URDF box, cylinder or sphere. A `Geometry::Mesh` here has no
    /// triangles to draw and is refused with [`super::VizError::MeshUnsupported`].
    Primitive(Geometry),
    /// Triangles loaded from a mesh file, in the shape's frame, scale applied.
    Mesh(Arc<TriangleMesh>),
}

/// One solid: a URDF geometry placed in some frame, with its colour.
#[derive(Debug, Clone)]
pub struct SceneShape {
    /// The link the shape belongs to (one glTF node per link).
    pub link: String,
    /// The surface.
    pub solid: Solid,
    /// Pose of the shape (its URDF visual or collision origin composed with
    /// the link pose). World shapes: in the world frame. Robot shapes: in the
    /// robot's root-link frame, so a root-link pose from the path places them.
    pub pose: Isometry3<f64>,
    /// Its colour and legend name.
    pub material: Material,
}

/// What is drawn in every output.
#[derive(Debug, Clone)]
pub struct Scene {
    /// The static obstacles, in the world frame.
    pub world: Vec<SceneShape>,
    /// The moving part, in its root-link frame.
    pub robot: Vec<SceneShape>,
    /// Name of the robot's root link (the glTF node the animation moves).
    pub robot_root: String,
    /// The part's centre in the root-link frame (the pivot the planner uses);
    /// the tree and the path are drawn at this point.
    pub robot_centre: Point3<f64>,
}

/// The path as root-link world poses, first = start, last = in the goal,
/// dense enough to be drawn as a polyline and played back.
#[derive(Debug, Clone)]
pub struct PathView {
    /// Root-link poses in the world frame.
    pub poses: Vec<Isometry3<f64>>,
}

/// One search tree: node centres (world frame) and parent indices.
#[derive(Debug, Clone, Default)]
pub struct TreeView {
    /// World-frame centre of each node.
    pub centres: Vec<Point3<f64>>,
    /// Index of each node's parent; `None` for the root.
    pub parents: Vec<Option<usize>>,
}

/// Everything the search left behind for the tree figures.
#[derive(Debug, Clone, Default)]
pub struct SearchView {
    /// One tree for RRT, two (start tree first, goal tree second) for
    /// RRT-Connect.
    pub trees: Vec<TreeView>,
    /// The sampled points (world-frame centres of the random samples).
    pub samples: Vec<Point3<f64>>,
}
