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

/// `v` with `decimals` decimals, or with three significant digits where
/// the fixed decimals would show fewer than two: a part a few micrometres
/// across, printed in millimetres at a fixed precision, reads as zeros.
pub fn fixed(v: f64, decimals: usize) -> String {
    let a = v.abs();
    if a == 0.0 || !a.is_finite() || a >= 10f64.powi(1 - decimals as i32) {
        return format!("{v:.decimals$}");
    }
    // The first significant digit's place after the point, two more.
    let d = (2.0 - a.log10().floor()) as usize;
    if d > 15 {
        format!("{v:.2e}")
    } else {
        format!("{v:.d$}")
    }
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

#[cfg(test)]
mod tests {
    use super::fixed;

    #[test]
    fn fixed_keeps_its_decimals_until_they_would_hide_the_value() {
        assert_eq!(fixed(0.4323, 4), "0.4323");
        assert_eq!(fixed(0.5, 3), "0.500");
        assert_eq!(fixed(-0.12, 3), "-0.120");
        assert_eq!(fixed(0.0, 3), "0.000");
        assert_eq!(fixed(500.0, 3), "500.000");
        assert_eq!(fixed(0.05, 3), "0.050");
        // Fewer than two significant digits at 3 decimals: three of them.
        assert_eq!(fixed(0.00439, 3), "0.00439");
        assert_eq!(fixed(-0.000123456, 3), "-0.000123");
        assert_eq!(fixed(4.39e-4, 4), "0.000439");
        assert_eq!(fixed(1.5e-20, 4), "1.50e-20");
        assert_eq!(fixed(f64::INFINITY, 4), "inf");
    }
}
