//! Collision and visual geometry as URDF describes it, before any collision
//! library sees it. Cylinders run along their local z axis (URDF convention).

use nalgebra::Vector3;

/// One URDF `<geometry>` element.
#[derive(Debug, Clone, PartialEq)]
pub enum Geometry {
    /// Full extents along x, y, z (metres).
    Box {
        /// Edge lengths along the local x, y, z axes, metres (positive).
        size: Vector3<f64>,
    },
    /// Axis along local z, centred on the origin.
    Cylinder {
        /// Radius in metres (positive).
        radius: f64,
        /// Full length along the axis, metres (positive).
        length: f64,
    },
    /// A ball centred on the origin.
    Sphere {
        /// Radius in metres (positive).
        radius: f64,
    },
    /// A cylinder of `length` capped by hemispheres of `radius`, along local
    /// z, centred on the origin (total extent `length + 2 radius`).
    Capsule {
        /// Radius of the cylinder and of its caps, metres (positive).
        radius: f64,
        /// Length of the cylindrical part, caps excluded, metres (positive).
        length: f64,
    },
    /// A mesh file as the URDF names it; [`crate::mesh::MeshLibrary`] finds
    /// and reads it. Scale factors are non-zero; negative ones mirror.
    Mesh {
        /// The `filename` attribute as written: a relative path, an absolute
        /// path, a `file://` or a `package://` URI.
        filename: String,
        /// Scale factors along x, y, z (URDF `scale`, 1 when absent), applied
        /// to the file's coordinates.
        scale: Vector3<f64>,
    },
}

/// Largest coordinate or size (metres) the model accepts, anywhere: URDF
/// origins and dimensions, composed shape poses, query poses and bounds.
///
/// Not a statement about any particular part: it is where f64 geometry
/// stops being trustworthy for clearance proofs. At 1e9 m consecutive f64
/// values are 1.2e-7 m apart, still well below the certified edges'
/// default 1e-4 m floor, and squared distances (GJK, box distances) stay
/// near 1e18, far from overflow. Much beyond it, rounding alone exceeds
/// the floor, and at ~1e154 squares overflow to infinity and NaN.
pub const MAX_COORDINATE: f64 = 1e9;

/// Is `v` finite and within [`MAX_COORDINATE`] in magnitude?
pub fn within_limit(v: f64) -> bool {
    v.is_finite() && v.abs() <= MAX_COORDINATE
}

/// A number for a message: plain when it reads well, in exponent form
/// when huge or tiny (1e308 would otherwise print 309 digits).
pub fn show(v: f64) -> String {
    if v != 0.0 && v.is_finite() && !(1e-4..1e6).contains(&v.abs()) {
        format!("{v:e}")
    } else {
        format!("{v}")
    }
}
