//! The direct URDF reader (src/robot/reader.rs) against urdf-rs: on every
//! URDF of the repository, the fuzz corpus, and example-robot-data when it
//! is installed, a file it takes must come out exactly as urdf-rs reads it;
//! and the plain files it exists for must be taken, not left to urdf-rs.

use std::path::{Path, PathBuf};

use rrt_planner::fuzzing::readers_agree;

mod support;
use rrt_planner::robot::both_readers;

fn files_under(dir: &Path, keep: &dyn Fn(&Path) -> bool, out: &mut Vec<PathBuf>) {
    let Ok(entries) = std::fs::read_dir(dir) else {
        return;
    };
    for path in entries.filter_map(Result::ok).map(|e| e.path()) {
        if path.is_dir() {
            if path
                .file_name()
                .is_some_and(|n| n != "target" && n != ".git")
            {
                files_under(&path, keep, out);
            }
        } else if keep(&path) {
            out.push(path);
        }
    }
}

fn check(files: &[PathBuf]) -> usize {
    let mut taken = 0;
    for f in files {
        let text = String::from_utf8_lossy(&std::fs::read(f).expect("readable file")).into_owned();
        let agreed = std::panic::catch_unwind(|| readers_agree(&text));
        assert!(agreed.is_ok(), "readers disagree on {}", f.display());
        taken += usize::from(both_readers(&text).is_some());
    }
    taken
}

#[test]
fn the_direct_reader_reads_every_repository_urdf_and_the_fuzz_corpus_as_urdf_rs_does() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let mut urdfs = Vec::new();
    files_under(
        root,
        &|p| p.extension().is_some_and(|e| e == "urdf"),
        &mut urdfs,
    );
    assert!(urdfs.len() > 20, "{} URDFs", urdfs.len());
    let mut corpus = Vec::new();
    for dir in ["fuzz/corpus/urdf_text", "fuzz/regressions/urdf_text"] {
        files_under(&root.join(dir), &|p| p.is_file(), &mut corpus);
    }
    assert!(corpus.len() > 100, "{} corpus files", corpus.len());
    let taken = check(&urdfs);
    check(&corpus);
    // The shipped models are the plain files the reader is for.
    for model in ["urdf/mainshaft.urdf", "urdf/case.urdf"] {
        let text = std::fs::read_to_string(root.join(model)).expect("model");
        assert!(both_readers(&text).is_some(), "{model} left to urdf-rs");
    }
    assert!(
        taken * 2 > urdfs.len(),
        "only {taken} of {} taken",
        urdfs.len()
    );
}

#[test]
fn the_direct_reader_reads_example_robot_data_as_urdf_rs_does() {
    let Some(dir) = support::example_robot_data().map(|d| d.join("robots")) else {
        println!("skipped: example-robot-data not installed");
        return;
    };
    let mut urdfs = Vec::new();
    files_under(
        &dir,
        &|p| p.extension().is_some_and(|e| e == "urdf"),
        &mut urdfs,
    );
    assert!(!urdfs.is_empty(), "no URDFs under {}", dir.display());
    let taken = check(&urdfs);
    println!(
        "example-robot-data: {taken} of {} URDFs read directly",
        urdfs.len()
    );
    // Real robots (xacro output, comments, materials, joints of every
    // kind) are what the reader is for.
    assert!(
        taken * 2 > urdfs.len(),
        "only {taken} of {} taken",
        urdfs.len()
    );
}

/// A two-link robot with one mark to vary: `NAME` in the first link's
/// name, `ORIGIN` as the joint origin's attributes, `EXTRA` inside the
/// first link, `PROLOG` before the root.
const TEMPLATE: &str = r#"PROLOG<robot name="r" VERSION>
  <link name="NAME">
    EXTRA
    <collision><origin xyz="0 0 0.1"/><geometry><box size="0.1 0.2 0.3"/></geometry></collision>
  </link>
  <link name="tip">
    <collision><geometry><cylinder radius="0.05" length="0.4"/></geometry></collision>
  </link>
  <joint name="j" type="revolute">
    <parent link="NAME"/><child link="tip"/>
    <origin ORIGIN/>
    <axis xyz="0 0 1"/><limit lower="-1" upper="1" effort="1" velocity="1"/>
  </joint>
</robot>
"#;

fn variant(name: &str, origin: &str, extra: &str, prolog: &str, version: &str) -> String {
    TEMPLATE
        .replace("NAME", name)
        .replace("ORIGIN", origin)
        .replace("EXTRA", extra)
        .replace("PROLOG", prolog)
        .replace("VERSION", version)
}

/// What planning sees of a tree: body names and each collision's geometry
/// and pose.
fn summary(text: &str) -> String {
    let tree = rrt_planner::robot::RigidBodyTree::from_urdf_str(text, "variant.urdf")
        .unwrap_or_else(|e| panic!("{e}"));
    let names: Vec<&str> = tree.bodies().iter().map(|b| b.name.as_str()).collect();
    format!("{names:?} {:?}", tree.collisions())
}

#[test]
fn files_the_direct_reader_leaves_to_urdf_rs_still_load_the_same_robot() {
    const ORIGIN: &str = r#"xyz="0 0 0.2" rpy="0 0 0.5""#;
    let plain = variant("base", ORIGIN, "", "", "");
    assert!(both_readers(&plain).is_some(), "read directly");
    let expected = summary(&plain);
    // (link name, inside the link, before the root, root attributes)
    let unusual = [
        // An entity reference in a name.
        ("b&#97;se", "", "", ""),
        ("base", "", "<!DOCTYPE robot>\n", ""),
        // A processing instruction other than the XML declaration.
        ("base", "", "<?xml-stylesheet href=\"r.css\"?>\n", ""),
        // Text inside a link, which urdf-rs drops.
        ("base", "a note", "", ""),
        // A namespaced element inside a link (xacro leftovers).
        (
            "base",
            "<xacro:property name=\"p\" value=\"1\"/>",
            "",
            r#"xmlns:xacro="http://www.ros.org/wiki/xacro""#,
        ),
    ]
    .map(|(name, extra, prolog, root)| variant(name, ORIGIN, extra, prolog, root));
    for text in &unusual {
        assert!(both_readers(text).is_none(), "taken directly:\n{text}");
        assert_eq!(summary(text), expected, "{text}");
    }
    // URDF 1.1's quaternion origin: urdf-rs turns it into roll-pitch-yaw.
    let half = (0.25f64).sin();
    let quat = variant(
        "base",
        &format!(
            r#"xyz="0 0 0.2" quat_xyzw="0 0 {half} {}""#,
            (0.25f64).cos()
        ),
        "",
        "",
        r#"version="1.1""#,
    );
    assert!(both_readers(&quat).is_none());
    let tree = rrt_planner::robot::RigidBodyTree::from_urdf_str(&quat, "q.urdf").expect("loads");
    let direct = rrt_planner::robot::RigidBodyTree::from_urdf_str(&plain, "p.urdf").expect("loads");
    let (a, b) = (&tree.bodies()[1], &direct.bodies()[1]);
    let (ja, jb) = (
        a.joint.as_ref().expect("joint"),
        b.joint.as_ref().expect("joint"),
    );
    assert!(
        ja.origin.rotation.angle_to(&jb.origin.rotation) < 1e-12,
        "{:?} vs {:?}",
        ja.origin,
        jb.origin
    );
}
