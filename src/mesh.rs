//! Triangle meshes as the model holds them: read from a mesh file, scaled
//! (mirrored when a scale is negative), in the frame of the link's
//! `<collision>`/`<visual>` origin. Collision shapes and pictures are built
//! from this one representation.

use nalgebra::Point3;

/// A triangle surface, metres, in the geometry element's frame.
#[derive(Debug, Clone, PartialEq)]
pub struct TriangleMesh {
    /// Vertex positions, metres, scale already applied.
    pub vertices: Vec<Point3<f64>>,
    /// Counter-clockwise seen from outside (after any mirroring).
    pub triangles: Vec<[u32; 3]>,
}

mod collada;
mod library;
mod load;
mod quiet_panic;
mod resolve;

pub use library::MeshLibrary;
pub use load::load_mesh;
pub use resolve::MeshResolver;
