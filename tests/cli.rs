//! The binary as a user runs it: output formats, exit codes, bad flags.

use assert_cmd::Command;
use predicates::prelude::*;

const ROBOT: &str = "urdf/mainshaft.urdf";
const WORLD: &str = "urdf/case.urdf";

mod support;

fn bin() -> Command {
    Command::cargo_bin("rrt-planner").expect("binary builds")
}

fn json_of(out: &[u8]) -> serde_json::Value {
    serde_json::from_slice(out).expect("stdout is JSON")
}

#[test]
fn fk_prints_every_link_pose_as_json() {
    let out = bin()
        .args(["fk", "--robot", ROBOT, "--base", "0,0,0.1,0,0,0"])
        .assert()
        .success()
        .get_output()
        .stdout
        .clone();
    let v = json_of(&out);
    let obj = v.as_object().expect("object");
    assert_eq!(obj.len(), 6);
    let gear = &v["mainshaft_gear_2"];
    let t: Vec<f64> = gear["translation"]
        .as_array()
        .expect("array")
        .iter()
        .map(|x| x.as_f64().expect("number"))
        .collect();
    assert!(
        (t[0]).abs() < 1e-12 && (t[1] - 0.477).abs() < 1e-12 && (t[2] - 0.58).abs() < 1e-12,
        "{t:?}"
    );
    let q: Vec<f64> = gear["rotation"]
        .as_array()
        .expect("array")
        .iter()
        .map(|x| x.as_f64().expect("number"))
        .collect();
    assert_eq!(q.len(), 4);
    assert!(
        (q.iter().map(|x| x * x).sum::<f64>() - 1.0).abs() < 1e-15,
        "unit quaternion at full precision"
    );
}

#[test]
fn fk_with_joints_and_their_errors() {
    let out = bin()
        .args([
            "fk",
            "--robot",
            "tests/urdf/joints.urdf",
            "--joint",
            "shoulder=1",
            "--joint",
            "slider=0.3",
        ])
        .assert()
        .success()
        .get_output()
        .stdout
        .clone();
    let v = json_of(&out);
    assert!((v["tool"]["translation"][0].as_f64().expect("x") - 1.5 * 1.0_f64.cos()).abs() < 1e-12);
    bin()
        .args([
            "fk",
            "--robot",
            "tests/urdf/joints.urdf",
            "--joint",
            "elbow=1",
        ])
        .assert()
        .code(2)
        .stderr(predicate::str::contains("unknown joint 'elbow'"));
    bin()
        .args([
            "fk",
            "--robot",
            "tests/urdf/joints.urdf",
            "--joint",
            "shoulder=2",
        ])
        .assert()
        .code(2)
        .stderr(predicate::str::contains("outside its limits"));
}

#[test]
fn check_reports_collision_and_distance() {
    let out = bin()
        .args(["check", "--robot", ROBOT, "--world", WORLD])
        .assert()
        .success()
        .get_output()
        .stdout
        .clone();
    let v = json_of(&out);
    assert_eq!(v["collision"], false);
    assert!((v["distance"].as_f64().expect("distance") - 0.0005).abs() < 1e-5);
    // Negative numbers with and without `=`.
    for args in [
        vec!["--pose", "0,0,-0.001,0,0,0"],
        vec!["--pose=0,0,-0.001,0,0,0"],
    ] {
        let out = bin()
            .args(["check", "--robot", ROBOT, "--world", WORLD])
            .args(args)
            .assert()
            .success()
            .get_output()
            .stdout
            .clone();
        let v = json_of(&out);
        assert_eq!(v["collision"], true);
        assert_eq!(v["distance"], 0.0);
    }
}

/// Runs the binary with `args`, which it must refuse: exit 2 and one line
/// naming `flag`.
fn refused(args: &[&str], flag: &str) {
    let text = support::input_error(args);
    assert!(text.contains(flag), "{text}");
}

#[test]
fn bad_flags_exit_2_with_one_line_naming_the_flag() {
    for bad in ["0,0,0", "0,0,x,0,0,0", "NaN,0,0,0,0,0", "0,0,0,0,0,0,0"] {
        refused(
            &["check", "--robot", ROBOT, "--world", WORLD, "--pose", bad],
            "--pose",
        );
    }
    bin()
        .args(["--robot", ROBOT, "--world", WORLD, "--start", "1,2"])
        .assert()
        .code(2)
        .stderr(predicate::str::contains("--start"));
    bin()
        .args(["--robot", ROBOT, "--world", WORLD, "--dof", "x,w"])
        .assert()
        .code(2)
        .stderr(predicate::str::contains("--dof"));
    fn with(more: &[&'static str]) -> Vec<&'static str> {
        [&["--robot", ROBOT, "--world", WORLD], more].concat()
    }
    // Shares of one draw: each in [0, 1], and together at most 1.
    for [bridge, axis] in [["2", "0"], ["0.6", "0.5"]] {
        refused(
            &with(&["--bridge-samples", bridge, "--axis-samples", axis]),
            "--bridge-samples",
        );
    }
    // Local trees: a share, and rrt-connect's alone; square bridges only
    // with them.
    for args in [
        ["--bridge-trees", "2", "--planner", "rrt-connect"],
        ["--bridge-trees", "0.1", "--planner", "rrt"],
        ["--square-bridges", "0.5", "--planner", "rrt-connect"],
    ] {
        refused(&with(&args), args[0]);
    }
}

#[test]
fn bad_files_exit_2_naming_the_file() {
    bin()
        .args(["check", "--robot", "nope.urdf", "--world", WORLD])
        .assert()
        .code(2)
        .stderr(predicate::str::contains("nope.urdf"));
    bin()
        .args(["--robot", ROBOT, "--world", "tests/urdf/bad/cycle.urdf"])
        .assert()
        .code(2)
        .stderr(predicate::str::contains("cycle.urdf").and(predicate::str::contains("cycle")));
    bin()
        .args([
            "check",
            "--robot",
            "tests/urdf/mesh_arm.urdf",
            "--world",
            WORLD,
        ])
        .assert()
        .code(2)
        .stderr(predicate::str::contains("forearm").and(predicate::str::contains("mesh")));
}

/// The two models load side by side; when both are bad, the robot's error
/// is the one reported, in one line, as when they loaded in turn.
#[test]
fn a_bad_robot_and_a_bad_world_report_the_robot() {
    let out = bin()
        .args([
            "--robot",
            "tests/urdf/bad/cycle.urdf",
            "--world",
            "nope-world.urdf",
        ])
        .assert()
        .code(2)
        .get_output()
        .stderr
        .clone();
    let err = String::from_utf8_lossy(&out);
    assert!(
        err.contains("cycle.urdf") && !err.contains("nope-world"),
        "{err}"
    );
    assert_eq!(err.trim_end().lines().count(), 1, "{err}");
}

#[test]
fn plan_summarises_and_writes_a_csv_path() {
    let dir = tempfile::tempdir().expect("tempdir");
    let csv = dir.path().join("out/path.csv");
    let out = bin()
        .args([
            "--robot", ROBOT, "--world", WORLD, "--seed", "3", "--quiet", "--path",
        ])
        .arg(&csv)
        .assert()
        .success()
        .get_output()
        .stdout
        .clone();
    let text = String::from_utf8(out).expect("utf8");
    for word in [
        "solved",
        "seed 3",
        "rrt-connect",
        "queries",
        "final",
        "clearance",
        "path.csv",
    ] {
        assert!(text.contains(word), "summary lacks {word}: {text}");
    }
    let rows = std::fs::read_to_string(&csv).expect("csv written");
    let mut lines = rows.lines();
    assert_eq!(lines.next(), Some("x,y,z,qx,qy,qz,qw"));
    let first: Vec<f64> = lines
        .next()
        .expect("row")
        .split(',')
        .map(|v| v.parse().expect("number"))
        .collect();
    let start = [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0];
    assert!(
        first.iter().zip(start).all(|(a, b)| (a - b).abs() < 1e-12),
        "first row is the start: {first:?}"
    );
    assert!(rows.lines().count() > 100);
}

#[test]
fn plan_json_has_the_summary_fields() {
    let out = bin()
        .args([
            "--robot",
            ROBOT,
            "--world",
            WORLD,
            "--seed",
            "5",
            "--json",
            "--goal",
            "0,-0.160,0.370,0,0,0",
        ])
        .assert()
        .success()
        .get_output()
        .stdout
        .clone();
    let v = json_of(&out);
    assert_eq!(v["solved"], true);
    assert_eq!(v["verified"], true);
    assert_eq!(v["seed"], 5);
    // Searches count from 1, as in the text output and bench's CSV.
    let w = v["winning_search"].as_u64().expect("winner");
    assert!(
        w >= 1 && w <= v["searches"].as_u64().expect("searches"),
        "{w}"
    );
    assert!(v["min_clearance_m"].as_f64().expect("clearance") >= 1e-4 * 0.99);
    assert!(v["planning_queries"]["distance"].as_u64().expect("count") > 0);
}

#[test]
fn start_in_collision_is_an_input_error_naming_the_links() {
    bin()
        .args([
            "--robot",
            ROBOT,
            "--world",
            WORLD,
            "--start=0,0,-0.001,0,0,0",
        ])
        .assert()
        .code(2)
        .stderr(
            predicate::str::contains("mainshaft_hub_3")
                .and(predicate::str::contains("countershaft_gear_4")),
        );
}

#[test]
fn contradictory_flags_are_rejected() {
    bin()
        .args(["--robot", ROBOT, "--world", WORLD, "--resolution", "0.002"])
        .assert()
        .code(2)
        .stderr(predicate::str::contains("--resolution"));
    bin()
        .args([
            "--robot", ROBOT, "--world", WORLD, "--edges", "discrete", "--floor", "0.001",
        ])
        .assert()
        .code(2)
        .stderr(predicate::str::contains("--floor"));
    bin()
        .args([
            "--robot",
            ROBOT,
            "--world",
            WORLD,
            "--goal",
            "0,-0.16,0.37,0,0,0",
            "--goal-margin",
            "0.1",
        ])
        .assert()
        .code(2)
        .stderr(predicate::str::contains("--goal-margin"));
}

#[test]
fn unwritable_output_fails_before_planning() {
    bin()
        .args([
            "--robot",
            ROBOT,
            "--world",
            WORLD,
            "--path",
            "/proc/nope/path.csv",
        ])
        .assert()
        .code(2)
        .stderr(predicate::str::contains("--path"));
}

#[test]
fn no_path_exits_1_with_statistics() {
    bin()
        .args([
            "--robot",
            ROBOT,
            "--world",
            WORLD,
            "--seed",
            "1",
            "--max-iterations",
            "3",
            "--quiet",
        ])
        .assert()
        .code(1)
        .stderr(
            predicate::str::contains("no path found").and(predicate::str::contains("iterations")),
        );
}

#[test]
fn an_empty_goal_region_is_an_input_error() {
    bin()
        .args([
            "--robot",
            ROBOT,
            "--world",
            WORLD,
            "--bounds=-0.2,0,0.3,0.2,0.7,0.6",
        ])
        .assert()
        .code(2)
        .stderr(predicate::str::contains("extracted goal region"));
}

#[test]
fn one_seed_writes_a_byte_identical_path_file() {
    let dir = tempfile::tempdir().expect("tempdir");
    let files: Vec<_> = (0..2)
        .map(|i| dir.path().join(format!("p{i}.csv")))
        .collect();
    for f in &files {
        bin()
            .args([
                "--robot", ROBOT, "--world", WORLD, "--seed", "11", "--quiet", "--path",
            ])
            .arg(f)
            .assert()
            .success();
    }
    let a = std::fs::read(&files[0]).expect("first");
    let b = std::fs::read(&files[1]).expect("second");
    assert!(!a.is_empty());
    assert_eq!(a, b);
}

#[test]
fn without_a_seed_one_is_chosen_and_printed() {
    let out = bin()
        .args(["--robot", ROBOT, "--world", WORLD, "--json", "--quiet"])
        .assert()
        .success()
        .get_output()
        .stdout
        .clone();
    assert!(json_of(&out)["seed"].as_u64().is_some());
}
