//! Bad mesh input through the binary: a clear one-line error naming the
//! link and the file, exit code 2, never a panic.

use assert_cmd::Command;

fn robot_with_mesh(dir: &std::path::Path, file: &str, scale: &str) -> std::path::PathBuf {
    let urdf = dir.join("r.urdf");
    std::fs::write(
        &urdf,
        format!(
            r#"<robot name="r"><link name="part"><collision><geometry>
               <mesh filename="{file}" scale="{scale}"/></geometry></collision></link></robot>"#
        ),
    )
    .unwrap();
    urdf
}

fn check_fails(urdf: &std::path::Path, needles: &[&str]) {
    let out = Command::cargo_bin("rrt-planner")
        .unwrap()
        .args([
            "check",
            "--world",
            "urdf/case.urdf",
            "--pose",
            "0,0,2,0,0,0",
            "--robot",
        ])
        .arg(urdf)
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2), "{err}");
    assert_eq!(err.trim_end().lines().count(), 1, "{err}");
    for n in needles {
        assert!(err.contains(n), "{needles:?}: {err}");
    }
}

#[test]
fn bad_meshes_are_one_line_input_errors() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    std::fs::write(d.join("empty.stl"), b"").unwrap();
    std::fs::write(
        d.join("garbage.stl"),
        [0xff_u8, 0x00, 0x13, 0x37, 0x42].repeat(40),
    )
    .unwrap();
    std::fs::write(d.join("shape.xyz"), b"1 2 3\n").unwrap();
    std::fs::write(
        d.join("nan.stl"),
        b"solid t\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex nan 0 0\nvertex 0 1 0\nendloop\nendfacet\nendsolid t\n",
    )
    .unwrap();
    std::fs::write(
        d.join("ok.stl"),
        b"solid t\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 0 1 0\nendloop\nendfacet\nendsolid t\n",
    )
    .unwrap();
    for (file, scale) in [
        ("missing.stl", "1 1 1"),
        ("empty.stl", "1 1 1"),
        ("garbage.stl", "1 1 1"),
        ("shape.xyz", "1 1 1"),
        ("nan.stl", "1 1 1"),
    ] {
        let urdf = robot_with_mesh(d, file, scale);
        check_fails(&urdf, &["part", file]);
    }
    let urdf = robot_with_mesh(d, "ok.stl", "1 0 1");
    check_fails(&urdf, &["part", "scale"]);
    // The same file, well formed, loads and is queried.
    let urdf = robot_with_mesh(d, "ok.stl", "0.1 0.1 -0.1");
    Command::cargo_bin("rrt-planner")
        .unwrap()
        .args([
            "check",
            "--world",
            "urdf/case.urdf",
            "--pose",
            "0,0,2,0,0,0",
            "--robot",
        ])
        .arg(&urdf)
        .assert()
        .success();
}
