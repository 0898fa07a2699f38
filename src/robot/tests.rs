use std::f64::consts::FRAC_PI_2;

use nalgebra::{Isometry3, Matrix3, Point3, Vector3};

use super::*;
use crate::math::pose_from_xyz_rpy;

fn fixture(name: &str) -> RigidBodyTree {
    RigidBodyTree::from_urdf_file(format!("{}/{name}", env!("CARGO_MANIFEST_DIR")))
        .unwrap_or_else(|e| panic!("{name}: {e}"))
}

fn position(tree: &RigidBodyTree, base: &Isometry3<f64>, q: &[f64], link: &str) -> Point3<f64> {
    let pose = tree.transform(base, q, link).expect("link exists");
    Point3::from(pose.translation.vector)
}

fn assert_near(a: Point3<f64>, b: Point3<f64>) {
    assert!((a - b).norm() < 1e-9, "{a} != {b}");
}

#[test]
fn every_mainshaft_link_frame_sits_at_its_cylinder_centre() {
    let tree = fixture("urdf/mainshaft.urdf");
    let q = tree.home();
    assert_eq!(tree.dof(), 0);
    assert_eq!(tree.root().name, "mainshaft");
    // Spec: cylinders from y 0.820 towards -y with these lengths.
    let lengths = [0.236, 0.214, 0.100, 0.070, 0.040];
    let names = [
        "mainshaft_output_1",
        "mainshaft_gear_2",
        "mainshaft_hub_3",
        "mainshaft_gear_4",
        "mainshaft_pilot_5",
    ];
    let mut y = 0.820;
    for (len, name) in lengths.iter().zip(names) {
        let centre = y - len / 2.0;
        assert_near(
            position(&tree, &Isometry3::identity(), &q, name),
            Point3::new(0.0, centre, 0.48),
        );
        // The cylinder axis (local z) lies along world -y.
        let pose = tree
            .transform(&Isometry3::identity(), &q, name)
            .expect("link");
        assert!((pose.rotation * Vector3::z() - (-Vector3::y())).norm() < 1e-12);
        y -= len;
    }
}

#[test]
fn base_pose_moves_the_whole_tree() {
    let tree = fixture("urdf/mainshaft.urdf");
    let base = pose_from_xyz_rpy([0.1, -0.2, 0.3], [0.0, 0.0, FRAC_PI_2]);
    // Yaw 90° maps (0, 0.702, 0.48) to (-0.702, 0, 0.48), then the offset.
    assert_near(
        position(&tree, &base, &[], "mainshaft_output_1"),
        Point3::new(0.1 - 0.702, -0.2, 0.78),
    );
}

#[test]
fn rotated_fixed_joints_compose_parent_first() {
    let tree = fixture("tests/urdf/rotated_chain.urdf");
    let id = Isometry3::identity();
    assert_near(position(&tree, &id, &[], "l1"), Point3::new(1.0, 0.0, 0.0));
    assert_near(position(&tree, &id, &[], "l2"), Point3::new(1.0, 1.0, 0.0));
    assert_near(position(&tree, &id, &[], "l3"), Point3::new(2.0, 1.0, 0.0));
    let r = tree
        .transform(&id, &[], "l3")
        .expect("l3")
        .rotation
        .to_rotation_matrix();
    let expected = Matrix3::new(0.0, 0.0, 1.0, 1.0, 0.0, 0.0, 0.0, 1.0, 0.0);
    assert!((r.matrix() - expected).norm() < 1e-12);
}

#[test]
fn revolute_and_prismatic_joints_move_their_children() {
    let tree = fixture("tests/urdf/joints.urdf");
    let names: Vec<&str> = tree.variable_joints().map(|j| j.name.as_str()).collect();
    assert_eq!(names, ["shoulder", "slider", "wrist"]);
    let q = tree
        .configuration(&[("shoulder".into(), 1.0), ("slider".into(), 0.3)])
        .expect("within limits");
    let id = Isometry3::identity();
    let (c, s) = (1.0_f64.cos(), 1.0_f64.sin());
    assert_near(
        position(&tree, &id, &q, "upper"),
        Point3::new(0.0, 0.0, 1.0),
    );
    assert_near(
        position(&tree, &id, &q, "lower"),
        Point3::new(1.3 * c, 1.3 * s, 1.0),
    );
    assert_near(
        position(&tree, &id, &q, "tool"),
        Point3::new(1.5 * c, 1.5 * s, 1.0),
    );
    // The continuous wrist about y swings the tool down.
    let q = tree
        .configuration(&[
            ("shoulder".into(), 1.0),
            ("slider".into(), 0.3),
            ("wrist".into(), FRAC_PI_2),
        ])
        .expect("continuous");
    assert_near(
        position(&tree, &id, &q, "tool"),
        Point3::new(1.3 * c, 1.3 * s, 0.8),
    );
}

#[test]
fn home_is_zero_clamped_into_limits_and_limits_are_kept() {
    let tree = fixture("tests/urdf/joints.urdf");
    assert_eq!(tree.home(), vec![0.0, 0.0, 0.0]);
    let shoulder = tree.variable_joints().next().expect("shoulder");
    assert_eq!(shoulder.limits, Some((-1.5, 1.5)));
    assert!(matches!(
        tree.configuration(&[("shoulder".into(), 2.0)]),
        Err(ModelError::OutOfLimits { .. })
    ));
    assert!(matches!(
        tree.configuration(&[("nope".into(), 0.0)]),
        Err(ModelError::UnknownJoint { .. })
    ));
}

#[test]
fn collision_poses_follow_the_links() {
    let tree = fixture("urdf/mainshaft.urdf");
    let mut poses = Vec::new();
    tree.body_poses(&Isometry3::translation(0.0, 0.0, 0.1), &[], &mut poses)
        .expect("fk");
    let shapes = tree.collision_poses(&poses);
    assert_eq!(shapes.len(), 5);
    assert!((shapes[0].translation.vector - Vector3::new(0.0, 0.702, 0.58)).norm() < 1e-12);
}

#[test]
fn a_mesh_file_loads_for_kinematics_but_not_for_collision() {
    let tree = fixture("tests/urdf/mesh_arm.urdf");
    assert_eq!(tree.dof(), 1);
    let err = crate::collision::RigidPart::new(&tree, &tree.home()).expect_err("mesh");
    let msg = err.to_string();
    assert!(
        msg.contains("forearm") && msg.contains("package://") && msg.contains("mesh_arm.urdf"),
        "{msg}"
    );
}

#[test]
fn the_tree_is_send_and_sync() {
    fn check<T: Send + Sync>() {}
    check::<RigidBodyTree>();
    check::<crate::world::World>();
    check::<crate::collision::RigidPart>();
}
