//! Problem files: parsed with their paths relative to the file, flags
//! override them, bad files are one-line errors naming the file and field.

use std::path::Path;

use assert_cmd::Command;
use rrt_planner::problem_file::{ProblemFile, ProblemFileError};
use rrt_planner::setup::{Edges, GoalChoice};

fn bin() -> Command {
    Command::cargo_bin("rrt-planner").expect("binary builds")
}

#[test]
fn the_shipped_sm465_file_names_its_models_relative_to_itself() {
    let f = ProblemFile::read(Path::new("problems/sm465.toml")).expect("parses");
    assert_eq!(f.name, "sm465");
    assert_eq!(f.robot, Path::new("problems/../urdf/mainshaft.urdf"));
    assert!(f.robot.exists() && f.world.exists());
    let o = f.options();
    assert_eq!(o.planner, "rrt-connect");
    assert!(matches!(o.goal, GoalChoice::Extracted { margin: None }));
    assert!(matches!(o.edges, Edges::Certified { floor: None }));
}

#[test]
fn every_field_is_read() {
    let text = r#"
        robot = "r.urdf"
        world = "/abs/w.urdf"
        package_paths = ["pkgs"]
        joints = { elbow = 0.5 }
        start = [0.1, 0, 0, 0, 0, 0.2]
        goal = [1, 2, 3, 0, 0, 0]
        goal_tolerance = [0.002, 0.05]
        bounds = [-1, -1, -1, 4, 4, 4]
        dof = "x,y,z,yaw"
        planner = "rrt"
        range = 0.3
        goal_bias = 0.1
        edges = "discrete"
        resolution = 0.002
        time_limit = 3
        max_iterations = 1000
        shortcuts = 50
    "#;
    let f = ProblemFile::parse(text, Path::new("dir/p.toml")).expect("parses");
    assert_eq!(f.robot, Path::new("dir/r.urdf"));
    assert_eq!(f.world, Path::new("/abs/w.urdf"));
    assert_eq!(f.package_paths, vec![Path::new("dir/pkgs").to_path_buf()]);
    assert_eq!(f.joints, vec![("elbow".to_string(), 0.5)]);
    let o = f.options();
    assert_eq!(o.planner, "rrt");
    assert_eq!(o.planner_params.get("range"), Some(&0.3));
    assert_eq!(o.planner_params.get("goal-bias"), Some(&0.1));
    assert_eq!(
        o.edges,
        Edges::Discrete {
            resolution: Some(0.002)
        }
    );
    assert_eq!(
        (o.time_limit, o.max_iterations, o.shortcuts),
        (3.0, Some(1000), 50)
    );
    let GoalChoice::Pose {
        pose,
        position,
        angle,
    } = o.goal
    else {
        panic!("pose goal expected");
    };
    assert_eq!(
        pose.translation.vector,
        nalgebra::Vector3::new(1.0, 2.0, 3.0)
    );
    assert_eq!((position, angle), (Some(0.002), Some(0.05)));
    assert_eq!(o.dof.free, [true, true, true, false, false, true]);
}

#[test]
fn bad_files_name_the_file_and_the_field() {
    let cases = [
        ("robot = \"r\"\nworld = \"w\"\nspeed = 3\n", "speed"),
        ("robot = \"r\"\nworld = \"w\"\ngoal = \"out\"\n", "goal"),
        ("robot = \"r\"\nworld = \"w\"\nedges = \"fast\"\n", "edges"),
        ("robot = \"r\"\nworld = \"w\"\ndof = \"x,q\"\n", "dof"),
        ("world = \"w\"\n", "robot"),
        ("robot = \"r\"\nworld = \"w\"\nstart = [1, 2]\n", "start"),
        (
            "robot = \"r\"\nworld = \"w\"\nresolution = 0.001\n",
            "resolution",
        ),
        (
            "robot = \"r\"\nworld = \"w\"\ngoal = [0, 0, 1, 0, 0, 0]\ngoal_margin = 0.1\n",
            "goal_margin",
        ),
    ];
    for (text, needle) in cases {
        let err = ProblemFile::parse(text, Path::new("bad.toml")).expect_err(text);
        let msg = err.to_string();
        assert!(
            msg.starts_with("bad.toml") && msg.contains(needle) && !msg.contains('\n'),
            "{text}: {msg}"
        );
        assert!(
            matches!(
                err,
                ProblemFileError::Parse { .. } | ProblemFileError::Field { .. }
            ),
            "{err:?}"
        );
    }
}

/// The stderr of a run of the problem file `file` that must exit 2.
fn refused(file: &Path) -> String {
    let out = bin()
        .arg("--problem")
        .arg(file)
        .assert()
        .code(2)
        .get_output()
        .stderr
        .clone();
    String::from_utf8_lossy(&out).into_owned()
}

#[test]
fn flags_override_the_file_and_a_bad_file_exits_2() {
    // The file's goal is `extracted`; the flag's pose wins.
    let out = bin()
        .args(["--problem", "problems/sm465.toml", "--seed", "1", "--json"])
        .args(["--goal", "0,-0.160,0.370,0,0,0", "--planner", "rrt"])
        .assert()
        .success()
        .get_output()
        .stdout
        .clone();
    let v: serde_json::Value = serde_json::from_slice(&out).expect("json");
    assert_eq!(v["planner"], "rrt");
    let dir = tempfile::tempdir().unwrap();
    let bad = dir.path().join("bad.toml");
    std::fs::write(&bad, "robot = 3\n").unwrap();
    let msg = refused(&bad);
    assert!(
        msg.contains("bad.toml") && msg.trim_end().lines().count() == 1,
        "{msg}"
    );
    // A well-formed file with a setting the problem refuses: the setting
    // may be the file's or a flag's, so the report names both.
    let sm465 = std::fs::canonicalize("urdf").expect("urdf/");
    for (key, flag) in [
        ("bridge_samples", "--bridge-samples"),
        ("bridge_trees", "--bridge-trees"),
        ("square_bridges", "--square-bridges"),
    ] {
        let odd = dir.path().join("odd.toml");
        std::fs::write(
            &odd,
            format!(
                "robot = \"{0}/mainshaft.urdf\"\nworld = \"{0}/case.urdf\"\n{key} = 1.5\n",
                sm465.display()
            ),
        )
        .unwrap();
        let msg = refused(&odd);
        assert!(
            msg.contains(&format!("{flag} or "))
                && msg.contains("odd.toml")
                && msg.trim_end().lines().count() == 1,
            "{msg}"
        );
    }
}

#[test]
fn paths_may_name_environment_variables() {
    let Ok(home) = std::env::var("HOME") else {
        return;
    };
    let f = ProblemFile::parse(
        "robot = \"${HOME}/r.urdf\"\nworld = \"w.urdf\"\n",
        Path::new("p.toml"),
    )
    .expect("parses");
    assert_eq!(f.robot, Path::new(&home).join("r.urdf"));
    let err = ProblemFile::parse(
        "robot = \"${RRT_PLANNER_UNSET_TEST_VARIABLE}/r.urdf\"\nworld = \"w\"\n",
        Path::new("p.toml"),
    )
    .expect_err("unset variable");
    assert!(
        err.to_string().contains("RRT_PLANNER_UNSET_TEST_VARIABLE"),
        "{err}"
    );
}
