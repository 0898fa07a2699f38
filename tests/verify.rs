//! `rrt-planner verify`: certifies path files as the planner certifies its
//! edges (and checks the start and the goal when they are given). Exit 0: valid; 1: not valid (the message names the rows and the
//! touching links); 2: bad input.

use assert_cmd::Command;
use predicates::prelude::*;

const ROBOT: &str = "urdf/mainshaft.urdf";
const WORLD: &str = "urdf/case.urdf";

fn bin() -> Command {
    Command::cargo_bin("rrt-planner").expect("binary builds")
}

fn verify(path: &std::path::Path) -> Command {
    let mut c = bin();
    c.args(["verify", "--robot", ROBOT, "--world", WORLD, "--path"])
        .arg(path);
    c
}

/// `verify --json` of `path` with `args`, expecting exit `code`.
fn verify_json(path: &std::path::Path, args: &[&str], code: i32) -> serde_json::Value {
    let out = verify(path)
        .args(args)
        .arg("--json")
        .assert()
        .code(code)
        .get_output()
        .stdout
        .clone();
    serde_json::from_slice(&out).expect("JSON")
}

/// A path written by the planner, seed 1, default flags.
fn planned(dir: &std::path::Path) -> std::path::PathBuf {
    let file = dir.join("planned.csv");
    bin()
        .args([
            "--robot", ROBOT, "--world", WORLD, "--seed", "1", "--quiet", "--path",
        ])
        .arg(&file)
        .assert()
        .success();
    file
}

#[test]
fn a_planned_path_is_valid() {
    let dir = tempfile::tempdir().expect("temp dir");
    let file = planned(dir.path());
    let v = verify_json(&file, &["--start", "0,0,0,0,0,0", "--goal", "extracted"], 0);
    assert_eq!(v["valid"], true);
    assert_eq!(v["motions_certified"], true);
    assert_eq!(v["starts_at_start"], true);
    assert_eq!(v["ends_in_goal"], true);
    assert!(v["collision"].is_null());
    // The start's 0.5 mm gap bounds the smallest clearance from above.
    let c = v["min_clearance_m"].as_f64().expect("number");
    assert!(c > 1e-4 && c <= 0.0005 + 1e-9, "{c}");
}

#[test]
fn a_path_through_the_case_wall_is_not_valid_and_names_the_links() {
    let dir = tempfile::tempdir().expect("temp dir");
    let file = dir.path().join("wall.csv");
    // From the start, lift 2 cm, then straight out sideways through the
    // rear wall's opening: the output shaft hits the opening's side.
    std::fs::write(
        &file,
        "x,y,z,qx,qy,qz,qw\n0,0,0,0,0,0,1\n0,0,0.02,0,0,0,1\n0.6,0,0.02,0,0,0,1\n",
    )
    .expect("write");
    verify(&file)
        .assert()
        .code(1)
        .stdout(predicate::str::contains("NOT valid"))
        .stderr(predicate::str::contains("rows 1-2 (lines 3-4) collides"))
        .stderr(predicate::str::contains("mainshaft_output_1 touches"));
    let v = verify_json(&file, &[], 1);
    assert_eq!(v["collision"]["from_row"], 1);
    assert_eq!(v["collision"]["in_collision"], true);
    assert!(
        !v["collision"]["contacts"]
            .as_array()
            .expect("array")
            .is_empty()
    );
}

#[test]
fn a_path_that_does_not_start_at_the_start_is_not_valid() {
    let dir = tempfile::tempdir().expect("temp dir");
    let file = planned(dir.path());
    // Drop the first rows: the rest is certified and ends in the goal, but
    // begins a few millimetres from the start.
    let text = std::fs::read_to_string(&file).expect("read");
    let mut lines: Vec<&str> = text.lines().collect();
    lines.drain(1..6);
    let moved = dir.path().join("moved.csv");
    std::fs::write(&moved, lines.join("\n")).expect("write");
    verify(&moved)
        .args(["--start", "0,0,0,0,0,0"])
        .assert()
        .code(1)
        .stdout(predicate::str::contains("row 0 is NOT the start"))
        .stdout(predicate::str::contains("every motion certified"))
        .stderr(predicate::str::contains("row 0 is not the start"));
    // Against the start it does begin at, it is valid.
    let first: Vec<f64> = lines[1]
        .split(',')
        .map(|v| v.parse().expect("number"))
        .collect();
    let q = nalgebra::UnitQuaternion::from_quaternion(nalgebra::Quaternion::new(
        first[6], first[3], first[4], first[5],
    ));
    let (r, p, y) = q.euler_angles();
    verify(&moved)
        .arg(format!(
            "--start={},{},{},{r},{p},{y}",
            first[0], first[1], first[2]
        ))
        .assert()
        .success();
}

/// A planned path as OMPL's `printAsMatrix` writes it (no header, spaces,
/// six significant digits) and as a spreadsheet would (a time column, roll,
/// pitch and yaw, semicolons, a comment): both certify, and a failure names
/// the row's own line.
#[test]
fn paths_in_other_tools_layouts_verify() {
    let dir = tempfile::tempdir().expect("temp dir");
    let text = std::fs::read_to_string(planned(dir.path())).expect("read");
    let rows: Vec<Vec<f64>> = text
        .lines()
        .skip(1)
        .map(|l| l.split(',').map(|v| v.parse().expect("number")).collect())
        .collect();
    let mut ompl = String::new();
    let mut sheet = String::from("# from a spreadsheet\ntime;x;y;z;roll;pitch;yaw\n");
    for (i, r) in rows.iter().enumerate() {
        // Six significant digits, as C++ streams print by default.
        let six: Vec<String> = r.iter().map(|v| format!("{:.5e}", v)).collect();
        ompl += &(six.join(" ") + " \n");
        let q = nalgebra::UnitQuaternion::from_quaternion(nalgebra::Quaternion::new(
            r[6], r[3], r[4], r[5],
        ));
        let (roll, pitch, yaw) = q.euler_angles();
        sheet += &format!(
            "{:.2};{};{};{};{roll};{pitch};{yaw}\n",
            i as f64 * 0.1,
            r[0],
            r[1],
            r[2]
        );
    }
    for (name, text, columns) in [
        ("ompl.txt", &ompl, "x,y,z,qx,qy,qz,qw (no header"),
        (
            "sheet.csv",
            &sheet,
            "x,y,z,roll,pitch,yaw, 1 other column ignored",
        ),
    ] {
        let file = dir.path().join(name);
        std::fs::write(&file, text).expect("write");
        let v = verify_json(&file, &["--start", "0,0,0,0,0,0"], 0);
        assert_eq!(v["valid"], true, "{name}");
        assert_eq!(v["rows"], rows.len(), "{name}");
        assert!(
            v["path_columns"]
                .as_str()
                .expect("columns")
                .starts_with(columns),
            "{name}: {}",
            v["path_columns"]
        );
    }
    // Row 1 moved into the case wall: the message gives its line, 4 (after
    // the comment and the header).
    let mut lines: Vec<String> = sheet.lines().map(String::from).collect();
    lines[3] = "0.1;0;0.2;0.3;0;0;0".into();
    let file = dir.path().join("wall.csv");
    std::fs::write(&file, lines.join("\n")).expect("write");
    verify(&file)
        .assert()
        .code(1)
        .stderr(predicate::str::contains("rows 0-1 (lines 3-4) collides"));
}

#[test]
fn bad_files_exit_2_naming_the_file_and_line() {
    let dir = tempfile::tempdir().expect("temp dir");
    let cases = [
        (
            "header.csv",
            "x,y,z\n0,0,0\n",
            "line 1: header 'x,y,z': no rotation columns",
        ),
        (
            "count.csv",
            "0 0 0 0 0 1\n",
            "line 1: no header, and 6 numbers in the first row",
        ),
        (
            "short.csv",
            "x,y,z,qx,qy,qz,qw\n0,0,0,0,0,0,1\n0,0,0,0,1\n",
            "line 3: expected 7",
        ),
        (
            "nan.csv",
            "x,y,z,qx,qy,qz,qw\n0,0,NaN,0,0,0,1\n",
            "line 2: z: 'NaN' is not a finite number",
        ),
        (
            "norm.csv",
            "x,y,z,qx,qy,qz,qw\n0,0,0,0,0,0,2\n",
            "line 2: quaternion (qx,qy,qz,qw) has norm 2",
        ),
        (
            "empty.csv",
            "x,y,z,qx,qy,qz,qw\n",
            "no rows after the header",
        ),
    ];
    for (name, text, message) in cases {
        let file = dir.path().join(name);
        std::fs::write(&file, text).expect("write");
        verify(&file)
            .assert()
            .code(2)
            .stderr(predicate::str::contains(name))
            .stderr(predicate::str::contains(message));
    }
    verify(&dir.path().join("missing.csv"))
        .assert()
        .code(2)
        .stderr(predicate::str::contains("missing.csv: cannot read file"));
    verify(&dir.path().join("x.csv"))
        .args(["--goal", "1,2,3"])
        .assert()
        .code(2);
}

/// A path is checked on its own rows: a default start (the identity) in
/// collision or already in the goal is no input error, and rows beyond
/// the default bounds are in bounds unless --bounds is given.
#[test]
fn a_path_away_from_the_default_start_is_checked_on_its_rows() {
    let dir = tempfile::tempdir().expect("temp dir");
    let urdf = |name: &str, size: f64| {
        let f = dir.path().join(format!("{name}.urdf"));
        std::fs::write(
            &f,
            format!(
                "<robot name=\"{name}\"><link name=\"{name}\"><collision><geometry>\
                 <box size=\"{size} {size} {size}\"/></geometry></collision></link></robot>"
            ),
        )
        .expect("write");
        f
    };
    let (robot, world) = (urdf("part", 0.1), urdf("block", 0.4));
    let file = dir.path().join("away.csv");
    std::fs::write(&file, "x,y,z,qx,qy,qz,qw\n1,0,0,0,0,0,1\n5,0,0,0,0,0,1\n").expect("write");
    let run = |extra: &[&str]| {
        let mut c = bin();
        c.arg("verify")
            .arg("--robot")
            .arg(&robot)
            .arg("--world")
            .arg(&world)
            .arg("--path")
            .arg(&file)
            .args(extra);
        c.assert()
    };
    run(&[])
        .success()
        .stdout(predicate::str::contains("verdict     valid"));
    run(&["--bounds", "-2,-2,-2,2,2,2"])
        .code(1)
        .stderr(predicate::str::contains(
            "row 1 (line 3) has its centre outside the bounds",
        ));
    // A start given in the block: row 0 is not it.
    run(&["--start", "0,0,0,0,0,0"])
        .code(1)
        .stderr(predicate::str::contains("row 0 is not the start"));
}

/// `--problem` gives the models, and the start and goal to check: the
/// planned path is valid for sm465.toml (extracted) and, ending nowhere
/// near the reference pose, not for sm465-pose.toml; a `--goal` flag
/// overrides the file's.
#[test]
fn a_problem_file_gives_the_models_start_and_goal() {
    let dir = tempfile::tempdir().expect("temp dir");
    let file = planned(dir.path());
    let run = |problem: &str, extra: &[&str]| {
        let mut c = bin();
        c.args(["verify", "--problem", problem, "--path"])
            .arg(&file)
            .args(extra);
        c.assert()
    };
    run("problems/sm465.toml", &[])
        .success()
        .stdout(predicate::str::contains("row 0 is the start"))
        .stdout(predicate::str::contains(
            "the last row is in the goal, extracted",
        ));
    run("problems/sm465-pose.toml", &[])
        .code(1)
        .stderr(predicate::str::contains("is not in the goal"));
    run("problems/sm465-pose.toml", &["--goal", "extracted"]).success();
    // Without robot and world, one of them or a problem file is asked for.
    bin()
        .args(["verify", "--path"])
        .arg(&file)
        .assert()
        .code(2)
        .stderr(predicate::str::contains("--robot FILE is required"));
}

/// A last row outside the goal is reported with how far it is: from a
/// pose goal, the centre's distance and the angle; from the extracted
/// goal, how much further the part's box must go.
#[test]
fn a_missed_goal_says_by_how_much() {
    let dir = tempfile::tempdir().expect("temp dir");
    let file = planned(dir.path());
    let text = std::fs::read_to_string(&file).expect("read");
    let last: Vec<f64> = text
        .lines()
        .last()
        .expect("rows")
        .split(',')
        .map(|v| v.parse().expect("number"))
        .collect();
    let q = nalgebra::UnitQuaternion::from_quaternion(nalgebra::Quaternion::new(
        last[6], last[3], last[4], last[5],
    ));
    let (r, p, y) = q.euler_angles();
    // The goal 5 mm beyond the last row along x (the default tolerance is
    // a fraction of a millimetre here).
    let goal = format!(
        "--goal={},{},{},{r},{p},{y}",
        last[0] + 0.005,
        last[1],
        last[2]
    );
    let v = verify_json(&file, &[goal.as_str()], 1);
    assert_eq!(v["ends_in_goal"], false);
    let miss = v["goal_shortfall"].as_str().expect("shortfall");
    assert!(
        miss.starts_with("it is 0.0050") && miss.contains("m and 0.0000"),
        "{miss}"
    );
    verify(&file)
        .arg(&goal)
        .assert()
        .code(1)
        .stderr(predicate::str::contains("is not in the goal: it is 0.0050"));
    // The first rows only, against the extracted goal: still in the case.
    let lines: Vec<&str> = text.lines().take(3).collect();
    let short = dir.path().join("short.csv");
    std::fs::write(&short, lines.join("\n")).expect("write");
    let v = verify_json(&short, &["--goal", "extracted"], 1);
    let miss = v["goal_shortfall"].as_str().expect("shortfall");
    assert!(miss.contains("short of clearing the world's box"), "{miss}");
    // A path in the goal has none.
    let v = verify_json(&file, &["--goal", "extracted"], 0);
    assert!(v["goal_shortfall"].is_null());
}
