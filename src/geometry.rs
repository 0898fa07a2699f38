//! Collision and visual geometry as URDF describes it, before any collision
//! library sees it. Cylinders run along their local z axis (URDF convention).

use nalgebra::Vector3;

/// One URDF `<geometry>` element.
#[derive(Debug, Clone, PartialEq)]
pub enum Geometry {
    /// Full extents along x, y, z (metres).
    Box {
        size: Vector3<f64>,
    },
    /// Axis along local z, centred on the origin.
    Cylinder {
        radius: f64,
        length: f64,
    },
    Sphere {
        radius: f64,
    },
    /// A cylinder of `length` capped by hemispheres of `radius`, along local
    /// z, centred on the origin (total extent `length + 2 radius`).
    Capsule {
        radius: f64,
        length: f64,
    },
    /// A mesh file as the URDF names it; [`crate::mesh::MeshLibrary`] finds
    /// and reads it. Scale factors are non-zero; negative ones mirror.
    Mesh {
        filename: String,
        scale: Vector3<f64>,
    },
}
