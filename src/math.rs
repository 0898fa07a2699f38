//! The one place where nalgebra (used by `k`, the kinematics and the
//! planner) meets parry's glam types (used by the collision queries). Both
//! are f64: the collision backend is parry3d built in double precision.

use nalgebra::{Isometry3, Point3, Translation3, UnitQuaternion};
use parry3d_f64::bounding_volume::Aabb;
use parry3d_f64::math::{Pose, Rotation, Vector};

/// A pose from URDF-style numbers: translation and fixed-axis roll, pitch,
/// yaw, i.e. R = Rz(yaw)·Ry(pitch)·Rx(roll).
pub fn pose_from_xyz_rpy(xyz: [f64; 3], rpy: [f64; 3]) -> Isometry3<f64> {
    Isometry3::from_parts(
        Translation3::new(xyz[0], xyz[1], xyz[2]),
        UnitQuaternion::from_euler_angles(rpy[0], rpy[1], rpy[2]),
    )
}

/// nalgebra pose to parry pose.
pub fn to_parry(pose: &Isometry3<f64>) -> Pose {
    let t = pose.translation.vector;
    let q = pose.rotation.quaternion().coords; // [i, j, k, w]
    Pose::from_parts(
        Vector::new(t.x, t.y, t.z),
        Rotation::from_xyzw(q.x, q.y, q.z, q.w).normalize(),
    )
}

/// A parry box as (min corner, max corner) in nalgebra points.
pub fn aabb_from_parry(aabb: &Aabb) -> (Point3<f64>, Point3<f64>) {
    let p = |v: Vector| Point3::new(v.x, v.y, v.z);
    (p(aabb.mins), p(aabb.maxs))
}

/// The 24 rotations that permute the coordinate axes with signs (column
/// `k` is `±e_p(k)`), the identity first.
pub fn signed_axis_turns() -> Vec<nalgebra::Matrix3<f64>> {
    const PERMS: [[usize; 3]; 6] = [
        [0, 1, 2],
        [0, 2, 1],
        [1, 0, 2],
        [1, 2, 0],
        [2, 0, 1],
        [2, 1, 0],
    ];
    let mut out = Vec::with_capacity(24);
    for p in PERMS {
        for signs in 0..8u32 {
            let col = |k: usize| {
                let sign = if signs & (1 << k) == 0 { 1.0 } else { -1.0 };
                nalgebra::Vector3::ith(p[k], sign)
            };
            let m = nalgebra::Matrix3::from_columns(&[col(0), col(1), col(2)]);
            if m.determinant() > 0.0 {
                out.push(m);
            }
        }
    }
    out
}
