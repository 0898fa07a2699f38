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
    /// Axis along local z, centred on the origin; `length` excludes the caps.
    Capsule {
        radius: f64,
        length: f64,
    },
    /// Kept as a reference only: kinematics work, collision shapes do not yet.
    Mesh {
        filename: String,
        scale: Vector3<f64>,
    },
}
