//! Playing a path back evenly: arc length along the poses, and the pose at
//! any arc length, for the animation's frames and the figures' ghosts.

use nalgebra::{Isometry3, Point3, Translation3, UnitQuaternion};

use super::scene::{Scene, Solid};
use crate::geometry::Geometry;

/// Largest distance of the robot's surface from its centre (at least 1 mm):
/// turns a rotation angle into a travel.
pub(crate) fn robot_radius(scene: &Scene) -> f64 {
    let mut r: f64 = 0.0;
    for shape in &scene.robot {
        let reach = match &shape.solid {
            Solid::Primitive(Geometry::Box { size }) => size.norm() / 2.0,
            Solid::Primitive(Geometry::Cylinder { radius, length }) => radius.hypot(length / 2.0),
            Solid::Primitive(Geometry::Sphere { radius }) => radius.abs(),
            Solid::Primitive(Geometry::Capsule { radius, length }) => radius.abs() + length / 2.0,
            Solid::Primitive(Geometry::Mesh { .. }) => 0.0,
            Solid::Mesh(m) => m
                .vertices
                .iter()
                .map(|v| v.coords.norm())
                .filter(|d| d.is_finite())
                .fold(0.0, f64::max),
        };
        let d = (shape.pose.translation.vector - scene.robot_centre.coords).norm();
        r = r.max(d + reach);
    }
    r.max(1e-3)
}

/// Cumulative arc length along the poses: centre travel plus the rotation
/// angle times the part's radius about its centre, so that turning on the
/// spot still counts as motion. `result[i]` is the length up to pose `i`.
pub(crate) fn arc_lengths(scene: &Scene, poses: &[Isometry3<f64>]) -> Vec<f64> {
    let radius = robot_radius(scene);
    let mut acc = 0.0;
    let mut out = Vec::with_capacity(poses.len());
    for (i, p) in poses.iter().enumerate() {
        if i > 0 {
            let q = &poses[i - 1];
            let travel = (p * scene.robot_centre - q * scene.robot_centre).norm();
            let turn = q.rotation.angle_to(&p.rotation);
            acc += travel + radius * turn;
        }
        out.push(acc);
    }
    out
}

/// The pose at arc length `s` (clamped), interpolating between neighbouring
/// path poses: the part's centre moves on a straight line and the rotation is
/// slerped about the centre. `poses` must not be empty.
pub(crate) fn pose_at(
    scene: &Scene,
    poses: &[Isometry3<f64>],
    cum: &[f64],
    s: f64,
) -> Isometry3<f64> {
    let n = poses.len().min(cum.len());
    if n == 0 {
        return Isometry3::identity();
    }
    let total = cum[n - 1];
    if n == 1 || s.is_nan() || s <= 0.0 {
        return poses[0];
    }
    if s >= total {
        return poses[n - 1];
    }
    // First index with cum > s; s lies in the segment before it.
    let j = cum[..n].partition_point(|&c| c <= s).clamp(1, n - 1);
    let (a, b) = (&poses[j - 1], &poses[j]);
    let len = cum[j] - cum[j - 1];
    let t = if len > 0.0 {
        ((s - cum[j - 1]) / len).clamp(0.0, 1.0)
    } else {
        0.0
    };
    let ca = a * scene.robot_centre;
    let cb = b * scene.robot_centre;
    let c: Point3<f64> = ca + (cb - ca) * t;
    let rot: UnitQuaternion<f64> = a
        .rotation
        .try_slerp(&b.rotation, t, 1e-9)
        .unwrap_or(if t < 0.5 { a.rotation } else { b.rotation });
    let trans = c - rot * scene.robot_centre;
    Isometry3::from_parts(Translation3::from(trans), rot)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::viz::test_scene;

    #[test]
    fn arc_length_resampling_hits_the_ends() {
        let scene = test_scene::scene();
        let path = test_scene::path();
        let cum = arc_lengths(&scene, &path.poses);
        let total = *cum.last().unwrap_or(&0.0);
        assert!(total > 0.24, "total {total}");
        assert!(cum.windows(2).all(|w| w[1] >= w[0]));
        let first = pose_at(&scene, &path.poses, &cum, 0.0);
        let last = pose_at(&scene, &path.poses, &cum, total);
        assert!((first.translation.vector - path.poses[0].translation.vector).norm() < 1e-12);
        assert!((last.translation.vector - path.poses[19].translation.vector).norm() < 1e-12);
        // Midway the centre is between the neighbouring poses' centres.
        let mid = pose_at(&scene, &path.poses, &cum, total / 2.0) * scene.robot_centre;
        assert!(mid.z > 0.1 && mid.z < 0.25, "{mid}");
    }
}
