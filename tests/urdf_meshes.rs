//! URDF loading around meshes: mirrored scales, capsules, visuals that only
//! pictures need (they become warnings), and the binary's behaviour.

use assert_cmd::Command;
use predicates::prelude::*;
use rrt_planner::error::UrdfError;
use rrt_planner::geometry::Geometry;
use rrt_planner::robot::RigidBodyTree;

fn urdf(link_body: &str) -> String {
    format!(
        r#"<?xml version="1.0"?>
<robot name="r">
  <material name="skin"><color rgba="1 0 0 1"/><texture/></material>
  <link name="base">{link_body}</link>
</robot>"#
    )
}

fn collision(geometry: &str) -> String {
    format!("<collision><geometry>{geometry}</geometry></collision>")
}

#[test]
fn negative_mesh_scale_loads_and_zero_is_an_error() {
    let text = urdf(&collision(r#"<mesh filename="m.stl" scale="-1 1 0.5"/>"#));
    let tree = RigidBodyTree::from_urdf_str(&text, "r.urdf").unwrap();
    let Geometry::Mesh { filename, scale } = &tree.collisions()[0].geometry else {
        panic!("mesh expected");
    };
    assert_eq!(filename, "m.stl");
    assert_eq!((scale.x, scale.y, scale.z), (-1.0, 1.0, 0.5));

    let text = urdf(&collision(r#"<mesh filename="m.stl" scale="1 0 1"/>"#));
    match RigidBodyTree::from_urdf_str(&text, "r.urdf") {
        Err(e @ UrdfError::BadScale { .. }) => {
            let m = e.to_string();
            assert!(
                m.contains("r.urdf") && m.contains("'base'") && m.contains("mesh scale y"),
                "{m}"
            );
        }
        other => panic!("expected BadScale, got {other:?}"),
    }
}

#[test]
fn capsule_collision_geometry_is_kept() {
    let text = urdf(&collision(r#"<capsule radius="0.05" length="0.3"/>"#));
    let tree = RigidBodyTree::from_urdf_str(&text, "r.urdf").unwrap();
    assert_eq!(
        tree.collisions()[0].geometry,
        Geometry::Capsule {
            radius: 0.05,
            length: 0.3
        }
    );
    let text = urdf(&collision(r#"<capsule radius="-0.05" length="0.3"/>"#));
    assert!(matches!(
        RigidBodyTree::from_urdf_str(&text, "r.urdf"),
        Err(UrdfError::BadDimension { .. })
    ));
}

#[test]
fn visuals_pictures_cannot_use_are_left_out_with_a_warning_each() {
    let body = r#"
    <visual><geometry><cone radius="1" length="1"/></geometry></visual>
    <visual>
      <geometry><capsule radius="0.1" length="0.2"/></geometry>
      <material name="m"><texture/></material>
    </visual>
    <visual><geometry><mesh/></geometry></visual>
    <collision><geometry><box size="1 1 1"/></geometry></collision>"#;
    let tree = RigidBodyTree::from_urdf_str(&urdf(body), "r.urdf").unwrap();
    assert_eq!(tree.visuals().len(), 1, "only the capsule visual stays");
    assert!(matches!(
        tree.visuals()[0].geometry,
        Geometry::Capsule { .. }
    ));
    let w = tree.warnings();
    assert_eq!(w.len(), 4, "{w:?}");
    assert!(
        w.iter()
            .all(|w| w.starts_with("r.urdf: ") && !w.contains('\n'))
    );
    assert!(w[0].contains("material 'skin'") && w[0].contains("<texture>"));
    assert!(
        w.iter()
            .any(|w| w.contains("link 'base'") && w.contains("<cone>"))
    );
    assert!(w.iter().any(|w| w.contains("<mesh> has no filename")));

    let clean = urdf(&collision(r#"<box size="1 1 1"/>"#)).replace("<texture/>", "");
    assert!(
        RigidBodyTree::from_urdf_str(&clean, "r.urdf")
            .unwrap()
            .warnings()
            .is_empty()
    );
}

#[test]
fn unknown_collision_geometry_names_the_link() {
    let text = urdf(&collision(r#"<cone radius="1" length="1"/>"#));
    match RigidBodyTree::from_urdf_str(&text, "r.urdf") {
        Err(e @ UrdfError::UnsupportedGeometry { .. }) => {
            let m = e.to_string();
            assert!(m.contains("'base'") && m.contains("cone"), "{m}");
        }
        other => panic!("expected UnsupportedGeometry, got {other:?}"),
    }
}

fn bin() -> Command {
    Command::cargo_bin("rrt-planner").expect("binary builds")
}

#[test]
fn fk_needs_no_mesh_files_and_prints_warnings_on_stderr() {
    // The meshes of mesh_arm.urdf are not shipped: fk must not look.
    bin()
        .args(["fk", "--robot", "tests/urdf/mesh_arm.urdf"])
        .assert()
        .success()
        .stdout(predicate::str::contains("forearm"));

    let dir = tempfile::tempdir().unwrap();
    let file = dir.path().join("r.urdf");
    let body = format!(
        "{}<visual><geometry><cone radius=\"1\" length=\"1\"/></geometry></visual>",
        collision(r#"<mesh filename="package://absent/m.stl" scale="-1 1 1"/>"#)
    );
    std::fs::write(&file, urdf(&body)).unwrap();
    let out = bin()
        .args(["fk", "--robot"])
        .arg(&file)
        .assert()
        .success()
        .get_output()
        .clone();
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).expect("stdout is JSON");
    assert!(v.get("base").is_some());
    let stderr = String::from_utf8(out.stderr).unwrap();
    assert_eq!(stderr.lines().count(), 2, "{stderr}");
    assert!(
        stderr.lines().all(|l| l.starts_with("warning: ")),
        "{stderr}"
    );
}

#[test]
fn check_prints_the_robots_warnings_on_stderr() {
    let dir = tempfile::tempdir().unwrap();
    let file = dir.path().join("r.urdf");
    let body = format!(
        "{}<visual><geometry><cone radius=\"1\" length=\"1\"/></geometry></visual>",
        collision(r#"<box size="0.01 0.01 0.01"/>"#)
    );
    std::fs::write(&file, urdf(&body)).unwrap();
    let out = bin()
        .args([
            "check",
            "--world",
            "urdf/case.urdf",
            "--pose",
            "5,5,5,0,0,0",
            "--robot",
        ])
        .arg(&file)
        .assert()
        .success()
        .get_output()
        .clone();
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).expect("stdout is JSON");
    assert_eq!(v["collision"], false);
    let stderr = String::from_utf8(out.stderr).unwrap();
    assert_eq!(stderr.lines().count(), 2, "{stderr}");
    assert!(
        stderr.contains("<cone>") && stderr.contains("<texture>"),
        "{stderr}"
    );
}

#[test]
fn a_zero_mesh_scale_exits_2_with_one_line() {
    let dir = tempfile::tempdir().unwrap();
    let file = dir.path().join("r.urdf");
    std::fs::write(
        &file,
        urdf(&collision(r#"<mesh filename="m.stl" scale="0 1 1"/>"#)),
    )
    .unwrap();
    let out = bin()
        .args(["fk", "--robot"])
        .arg(&file)
        .assert()
        .code(2)
        .get_output()
        .clone();
    let stderr = String::from_utf8(out.stderr).unwrap();
    assert_eq!(stderr.trim_end().lines().count(), 1, "{stderr}");
    assert!(
        stderr.contains("r.urdf") && stderr.contains("'base'") && stderr.contains("scale"),
        "{stderr}"
    );
}

#[test]
fn package_path_is_a_model_flag_of_plan_check_and_bench() {
    for command in [&[][..], &["check"][..], &["bench"][..]] {
        bin()
            .args(command)
            .arg("--help")
            .assert()
            .success()
            .stdout(predicate::str::contains("--package-path <DIR>"));
    }
}
