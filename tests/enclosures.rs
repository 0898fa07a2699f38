//! Meshes are surfaces: a part wholly inside a closed mesh touches none of
//! its triangles and is free. When that mesh is meant as a solid (a CAD
//! block, a part given in the wrong unit), a start or goal inside it is a
//! mistake the user should hear of: the setup warns, and plans as before.

use std::path::Path;

use assert_cmd::Command;
use nalgebra::{Isometry3, Vector3};
use rrt_planner::setup::{GoalChoice, Models, Options, Setup};

mod support;

/// A closed 1 m cube mesh as the world, a 0.1 m box or a closed 0.3 m cube
/// mesh as the part, in `dir`; returns (box part, mesh part, world).
fn models(dir: &Path) -> (std::path::PathBuf, std::path::PathBuf, std::path::PathBuf) {
    let cube = |size: f64, name: &str| {
        let m = rrt_planner::tessellate::box_mesh(&Vector3::repeat(size));
        support::write_binary_stl(&dir.join(format!("{name}.stl")), &m);
        let urdf = dir.join(format!("{name}.urdf"));
        std::fs::write(
            &urdf,
            format!(
                "<robot name=\"{name}\"><link name=\"{name}\"><collision><geometry>\
                 <mesh filename=\"{name}.stl\"/></geometry></collision></link></robot>"
            ),
        )
        .expect("writes the URDF");
        urdf
    };
    let world = cube(1.0, "block");
    let shell = cube(0.3, "shell");
    let part = dir.join("part.urdf");
    std::fs::write(
        &part,
        "<robot name=\"part\"><link name=\"part\"><collision><geometry>\
         <box size=\"0.1 0.1 0.1\"/></geometry></collision></link></robot>",
    )
    .expect("writes the URDF");
    (part, shell, world)
}

fn warnings(robot: &Path, world: &Path, start: [f64; 3], goal: Option<[f64; 3]>) -> Vec<String> {
    let m = Models::load(robot, world, &[]).expect("loads");
    let at = |p: [f64; 3]| Isometry3::translation(p[0], p[1], p[2]);
    let mut options = Options {
        start: at(start),
        ..Options::default()
    };
    if let Some(g) = goal {
        options.goal = GoalChoice::Pose {
            pose: at(g),
            position: None,
            angle: None,
        };
    }
    Setup::new(&m, options)
        .expect("sets up")
        .warnings()
        .to_vec()
}

#[test]
fn a_start_or_goal_inside_a_closed_mesh_is_warned_of() {
    let dir = tempfile::tempdir().expect("temp dir");
    let (part, shell, world) = models(dir.path());
    // The box inside the block: free (no triangle touched), but inside.
    let w = warnings(&part, &world, [0.0; 3], None);
    assert_eq!(w.len(), 1, "{w:?}");
    assert!(
        w[0].contains("start") && w[0].contains("'part'") && w[0].contains("'block'"),
        "{}",
        w[0]
    );
    // Beside it, nothing; a pose goal inside it, the goal.
    assert!(warnings(&part, &world, [2.0, 0.0, 0.0], Some([3.0, 0.0, 0.0])).is_empty());
    let w = warnings(&part, &world, [2.0, 0.0, 0.0], Some([0.1, 0.0, 0.0]));
    assert!(w.len() == 1 && w[0].contains("goal pose"), "{w:?}");
    // A closed part mesh holding a world shape: the other way round.
    let (small, _, _) = models(dir.path());
    let w = warnings(&shell, &small, [0.0; 3], Some([2.0, 0.0, 0.0]));
    assert!(
        w.len() == 1
            && w[0].contains("world link 'part' inside the closed mesh of robot link 'shell'"),
        "{w:?}"
    );
}

/// The command line prints the warning and plans on; the SM-465's meshes
/// (the shaft in its case's cavity) and the bores give none.
#[test]
fn the_command_line_warns_and_mesh_problems_do_not() {
    let dir = tempfile::tempdir().expect("temp dir");
    let (part, _, world) = models(dir.path());
    let out = Command::cargo_bin("rrt-planner")
        .expect("binary")
        .arg("--robot")
        .arg(&part)
        .arg("--world")
        .arg(&world)
        .args(["--seed", "1", "--time-limit", "0.2", "--quiet"])
        .output()
        .expect("runs");
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        err.contains("warning: the start pose puts robot link 'part'"),
        "{err}"
    );
    // And `--json` carries it.
    let json = Command::cargo_bin("rrt-planner")
        .expect("binary")
        .arg("--robot")
        .arg(&part)
        .arg("--world")
        .arg(&world)
        .args(["--seed", "1", "--time-limit", "0.2", "--json"])
        .output()
        .expect("runs");
    let v: serde_json::Value = serde_json::from_slice(&json.stdout).expect("json");
    assert_eq!(v["warnings"].as_array().map(Vec::len), Some(1), "{v}");
    for problem in ["problems/sm465-mesh.toml", "problems/bore-cad.toml"] {
        let file = rrt_planner::problem_file::ProblemFile::read(Path::new(problem)).expect("reads");
        let m = Models::load(&file.robot, &file.world, &[]).expect("loads");
        let s = Setup::new(&m, Options::default()).expect("sets up");
        assert!(s.warnings().is_empty(), "{problem}: {:?}", s.warnings());
    }
}

/// `verify` warns of a path inside a closed mesh (its first row decides:
/// a certified motion cannot cross the surface), and `bench` of a
/// problem whose start is inside one; a path beside the block, nothing.
#[test]
fn verify_and_bench_warn_too() {
    let dir = tempfile::tempdir().expect("temp dir");
    let (part, _, world) = models(dir.path());
    let verify = |rows: &str, json: bool| {
        let file = dir.path().join("path.csv");
        std::fs::write(&file, format!("x,y,z,qx,qy,qz,qw\n{rows}")).expect("writes");
        let mut c = Command::cargo_bin("rrt-planner").expect("binary");
        c.arg("verify")
            .arg("--robot")
            .arg(&part)
            .arg("--world")
            .arg(&world)
            .arg("--path")
            .arg(&file);
        if json {
            c.arg("--json");
        }
        c.output().expect("runs")
    };
    let inside = "0,0,0,0,0,0,1\n0.1,0,0,0,0,0,1\n";
    let out = verify(inside, false);
    assert!(out.status.success(), "{out:?}");
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        err.contains("warning: row 0 (line 2) puts robot link 'part' inside the closed mesh of world link 'block'"),
        "{err}"
    );
    let v: serde_json::Value = serde_json::from_slice(&verify(inside, true).stdout).expect("json");
    assert_eq!(v["valid"], true);
    assert_eq!(v["warnings"].as_array().map(Vec::len), Some(1), "{v}");
    let beside = verify("2,0,0,0,0,0,1\n2.1,0,0,0,0,0,1\n", true);
    let v: serde_json::Value = serde_json::from_slice(&beside.stdout).expect("json");
    assert_eq!(v["warnings"].as_array().map(Vec::len), Some(0), "{v}");
    let bench = Command::cargo_bin("rrt-planner")
        .expect("binary")
        .arg("bench")
        .arg("--robot")
        .arg(&part)
        .arg("--world")
        .arg(&world)
        .args([
            "--runs",
            "1",
            "--time-limit",
            "0.2",
            "--planner",
            "rrt-connect",
        ])
        .output()
        .expect("runs");
    let err = String::from_utf8_lossy(&bench.stderr);
    assert_eq!(
        err.matches("warning:").count(),
        1,
        "one warning per problem: {err}"
    );
    assert!(
        err.contains("the start pose puts robot link 'part'"),
        "{err}"
    );
}
