//! Triangle meshes as the model holds them: read from a mesh file, scaled
//! (mirrored when a scale is negative), in the frame of the link's
//! `<collision>`/`<visual>` origin. Collision shapes and pictures are built
//! from this one representation.

use nalgebra::Point3;

/// A triangle surface, metres, in the geometry element's frame.
#[derive(Debug, Clone, PartialEq)]
pub struct TriangleMesh {
    pub vertices: Vec<Point3<f64>>,
    /// Counter-clockwise seen from outside (after any mirroring).
    pub triangles: Vec<[u32; 3]>,
}
