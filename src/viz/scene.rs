//! What the picture writers draw: plain data, no planner types, so the
//! figures, the animation and the glTF export stay independent of the search.

use nalgebra::{Isometry3, Point3};

use crate::geometry::Geometry;

/// One solid: a URDF geometry placed in some frame.
#[derive(Debug, Clone)]
pub struct SceneShape {
    /// The link the shape belongs to (one glTF node per link).
    pub link: String,
    pub geometry: Geometry,
    /// Pose of the shape (its URDF collision origin composed with the link
    /// pose). World shapes: in the world frame. Robot shapes: in the robot's
    /// root-link frame, so a root-link pose from the path places them.
    pub pose: Isometry3<f64>,
}

/// What is drawn in every output.
#[derive(Debug, Clone)]
pub struct Scene {
    pub world: Vec<SceneShape>,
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
    pub poses: Vec<Isometry3<f64>>,
}

/// One search tree: node centres (world frame) and parent indices.
#[derive(Debug, Clone, Default)]
pub struct TreeView {
    pub centres: Vec<Point3<f64>>,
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
