//! Inputs that once crashed, hung or misled the binary (found by fuzzing
//! and by testers): each must now end with exit code 2 and one line on
//! stderr naming the file or flag and what is wrong, or load cleanly
//! where the input is in fact fine.

use std::path::{Path, PathBuf};

use assert_cmd::Command;

const ROBOT: &str = "urdf/mainshaft.urdf";
const WORLD: &str = "urdf/case.urdf";

mod support;
use support::input_error;

fn bin() -> Command {
    Command::cargo_bin("rrt-planner").expect("binary builds")
}

/// A URDF written into `dir`.
fn urdf(dir: &Path, name: &str, text: &str) -> PathBuf {
    let path = dir.join(name);
    std::fs::write(&path, text).expect("write urdf");
    path
}

/// One link `a` with a sphere, plus `extra` inside <robot>.
fn sphere_robot(radius: &str, xyz: &str, extra: &str) -> String {
    format!(
        r#"<robot name="r"><link name="a"><collision><origin xyz="{xyz}"/><geometry><sphere radius="{radius}"/></geometry></collision></link>{extra}</robot>"#
    )
}

fn check_robot(file: &Path) -> String {
    input_error(&["check", "--robot", file.to_str().unwrap(), "--world", WORLD])
}

fn assert_names(text: &str, parts: &[&str]) {
    for p in parts {
        assert!(text.contains(p), "'{p}' missing from: {text}");
    }
}

#[test]
fn limits_on_fixed_and_continuous_joints_do_not_reach_k() {
    let dir = tempfile::tempdir().unwrap();
    let joint = |kind: &str, lower: &str| {
        format!(
            r#"<link name="b"/><joint name="j" type="{kind}"><parent link="a"/><child link="b"/><axis xyz="0 0 1"/><limit lower="{lower}" upper="-1" effort="1" velocity="1"/></joint>"#
        )
    };
    // An inverted limit on a fixed joint is unused: the file loads.
    let fixed = urdf(
        dir.path(),
        "fixed.urdf",
        &sphere_robot("0.01", "0 0 2", &joint("fixed", "1")),
    );
    bin()
        .args([
            "check",
            "--robot",
            fixed.to_str().unwrap(),
            "--world",
            WORLD,
        ])
        .assert()
        .success();
    // A NaN is an error like any other non-finite number.
    let nan = urdf(
        dir.path(),
        "nan_limit.urdf",
        &sphere_robot("0.01", "0 0 2", &joint("continuous", "NaN")),
    );
    assert_names(
        &check_robot(&nan),
        &["nan_limit.urdf", "joint 'j'", "limit"],
    );
}

#[test]
fn xml_the_parser_would_crash_on_is_rejected() {
    let dir = tempfile::tempdir().unwrap();
    let ns = urdf(
        dir.path(),
        "xmlns.urdf",
        r#"<robot name="r" xmlns:xmlns="x"><link name="a"/></robot>"#,
    );
    assert_names(&check_robot(&ns), &["xmlns.urdf", "xmlns:xmlns"]);
    let depth = 5000;
    let deep = urdf(
        dir.path(),
        "deep.urdf",
        &format!(
            r#"<robot name="r"><link name="a">{}{}</link></robot>"#,
            "<x>".repeat(depth),
            "</x>".repeat(depth)
        ),
    );
    assert_names(&check_robot(&deep), &["deep.urdf", "deeper than"]);
}

#[test]
fn structural_errors_name_the_line_link_and_element() {
    let dir = tempfile::tempdir().unwrap();
    let empty = urdf(
        dir.path(),
        "empty_geometry.urdf",
        "<robot name=\"r\">\n<link name=\"shaft\"><collision>\n<geometry></geometry></collision></link></robot>",
    );
    assert_names(
        &check_robot(&empty),
        &["empty_geometry.urdf:3", "link 'shaft'", "<geometry>"],
    );
    let short = urdf(
        dir.path(),
        "short_box.urdf",
        r#"<robot name="r"><link name="shaft"><collision><geometry><box size="0.1 0.1"/></geometry></collision></link></robot>"#,
    );
    assert_names(
        &check_robot(&short),
        &[
            "short_box.urdf",
            "link 'shaft'",
            "<box>",
            "size",
            "expected 3",
        ],
    );
    let unclosed = urdf(
        dir.path(),
        "unclosed.urdf",
        "<robot name=\"r\">\n<link name=\"a\"/>\n",
    );
    assert_names(
        &check_robot(&unclosed),
        &["unclosed.urdf", "<robot>", "never closed"],
    );
}

/// A robot whose last link sits 1.2e9 m out, by two joints of 6e8 each.
fn far_chain() -> String {
    let link = |n: &str| {
        format!(
            r#"<link name="{n}"><collision><geometry><sphere radius="0.01"/></geometry></collision></link>"#
        )
    };
    let joint = |n: &str, p: &str, c: &str| {
        format!(
            r#"<joint name="{n}" type="fixed"><parent link="{p}"/><child link="{c}"/><origin xyz="6e8 0 0"/></joint>"#
        )
    };
    format!(
        r#"<robot name="far">{}{}{}{}{}</robot>"#,
        link("a"),
        link("b"),
        link("c"),
        joint("ab", "a", "b"),
        joint("bc", "b", "c")
    )
}

/// 70 spheres: more than the BVH threshold.
fn grid_world() -> String {
    let mut s = String::from(r#"<robot name="grid"><link name="base"/>"#);
    for i in 0..70 {
        s += &format!(
            r#"<link name="s{i}"><collision><geometry><sphere radius="0.05"/></geometry></collision></link><joint name="j{i}" type="fixed"><parent link="base"/><child link="s{i}"/><origin xyz="{} {} 0"/></joint>"#,
            (i % 10) as f64 * 0.2,
            (i / 10) as f64 * 0.2
        );
    }
    s + "</robot>"
}

#[test]
fn geometry_beyond_the_coordinate_limit_is_rejected_at_model_build() {
    let dir = tempfile::tempdir().unwrap();
    let origin = urdf(
        dir.path(),
        "far_origin.urdf",
        &sphere_robot("0.01", "1e308 0 0", ""),
    );
    assert_names(
        &check_robot(&origin),
        &["far_origin.urdf", "link 'a'", "origin", "1e308"],
    );
    let huge = urdf(
        dir.path(),
        "huge_sphere.urdf",
        &sphere_robot("1e308", "1e308 0 0", ""),
    );
    assert_names(&check_robot(&huge), &["huge_sphere.urdf", "link 'a'"]);
    // Composed transforms overflow the limit though each origin is within
    // it; against a world big enough for the BVH broad phase.
    let chain = urdf(dir.path(), "far_chain.urdf", &far_chain());
    let grid = urdf(dir.path(), "grid.urdf", &grid_world());
    let text = input_error(&[
        "check",
        "--robot",
        chain.to_str().unwrap(),
        "--world",
        grid.to_str().unwrap(),
    ]);
    assert_names(&text, &["far_chain.urdf", "link 'c'", "limit"]);
    // An axis whose norm overflows would normalise to zero.
    let axis = urdf(
        dir.path(),
        "huge_axis.urdf",
        &sphere_robot(
            "0.01",
            "0 0 2",
            r#"<link name="b"/><joint name="j" type="continuous"><parent link="a"/><child link="b"/><axis xyz="1e308 1e308 0"/></joint>"#,
        ),
    );
    assert_names(
        &check_robot(&axis),
        &["huge_axis.urdf", "joint 'j'", "axis"],
    );
    // A world shape out at 1e308 would make the default bounds infinite.
    let far_world = urdf(
        dir.path(),
        "far_world.urdf",
        &sphere_robot("1", "1e308 0 0", ""),
    );
    let text = input_error(&[
        "--robot",
        ROBOT,
        "--world",
        far_world.to_str().unwrap(),
        "--seed",
        "1",
    ]);
    assert_names(&text, &["far_world.urdf", "origin"]);
}

#[test]
fn poses_and_bounds_beyond_the_limit_are_flag_errors() {
    for pose in ["1e300,0,0,0,0,0", "1e155,0,0,0,0,0", "0,0,0,1e300,0,0"] {
        let text = input_error(&["check", "--robot", ROBOT, "--world", WORLD, "--pose", pose]);
        assert_names(&text, &["--pose", "limit"]);
    }
    let text = input_error(&[
        "--robot",
        ROBOT,
        "--world",
        WORLD,
        "--bounds",
        "-1e308,-1,-1,1e308,1,1",
    ]);
    assert_names(&text, &["--bounds", "limit"]);
    let text = input_error(&[
        "--robot",
        ROBOT,
        "--world",
        WORLD,
        "--bounds",
        "-1,-1,-1,-1,1,1",
    ]);
    assert_names(&text, &["--bounds", "not below"]);
}

#[test]
fn negative_scalars_reach_the_value_parser() {
    for (flag, value) in [
        ("--time-limit", "-1"),
        ("--range", "-0.5"),
        ("--goal-bias", "-0.1"),
        ("--seed", "-3"),
    ] {
        let text = input_error(&["--robot", ROBOT, "--world", WORLD, flag, value]);
        assert_names(&text, &[flag, value]);
        assert!(!text.contains("unexpected argument"), "{text}");
    }
    // Too long for a Duration: once a panic in the conversion.
    let text = input_error(&["--robot", ROBOT, "--world", WORLD, "--time-limit", "1e300"]);
    assert_names(&text, &["--time-limit", "1e300"]);
}

/// A point robot in the closed room `tests/urdf/room.urdf`, planning with
/// rrt in 1e-5 m steps for at most 5000 iterations (seed 1); the caller
/// adds the goal and the rest.
fn tiny_steps_in_the_room() -> Command {
    let mut cmd = bin();
    cmd.args([
        "--robot",
        "tests/urdf/point.urdf",
        "--world",
        "tests/urdf/room.urdf",
        "--start",
        "0.5,0.5,0.5,0,0,0",
        "--planner",
        "rrt",
        "--range",
        "1e-5",
        "--max-iterations",
        "5000",
        "--seed",
        "1",
    ]);
    cmd
}

/// A point robot taking 1e-5 m steps in an empty closed room grows a tree
/// of nearly collinear centres; the run must end at its iteration limit (no
/// path: exit 1) rather than slow down quadratically. (The goal is outside
/// the room, which no path reaches: a goal in the room would be in straight
/// sight of the start, and one edge would solve it.)
#[test]
fn tiny_range_in_an_empty_room_terminates() {
    tiny_steps_in_the_room()
        .args(["--goal", "5.5,2,2,0,0,0", "--bounds", "-1,-1,-1,6,6,6"])
        .args(["--time-limit", "600", "--quiet"])
        .assert()
        .code(1);
}

/// The same tiny range towards the `extracted` goal, out of the closed
/// room: the straight ways out are blocked by the walls 4-5 m away, and
/// they grow in steps of at least a hundredth of the space's extent, not
/// the range. (Before, each grew 400,000 certified 1e-5 m steps, one tree
/// node each: 1.5 M nodes and 142 s for 5000 iterations.)
#[test]
fn tiny_range_straight_ways_out_step_at_a_share_of_the_extent() {
    let out = tiny_steps_in_the_room()
        .args(["--goal", "extracted", "--time-limit", "20", "--json"])
        .output()
        .expect("runs");
    assert_eq!(out.status.code(), Some(1), "{out:?}");
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).expect("json");
    let nodes = v["tree_sizes"][0].as_u64().expect("tree size");
    assert_eq!(v["iterations"].as_u64(), Some(5000), "{v}");
    assert!(nodes < 20_000, "{nodes} nodes for 5000 iterations");
}

#[test]
fn queries_at_unrepresentable_poses_answer_contact_never_nan() {
    use nalgebra::{Isometry3, Translation3, UnitQuaternion};
    use rrt_planner::collision::{QueryScratch, RigidPart};
    use rrt_planner::robot::RigidBodyTree;
    use rrt_planner::world::World;

    let tree = RigidBodyTree::from_urdf_file(ROBOT).unwrap();
    let part = RigidPart::new(&tree, &tree.home()).unwrap();
    let world = World::from_urdf_file(WORLD).unwrap();
    let mut scratch = QueryScratch::new();
    for x in [f64::NAN, f64::INFINITY, 1e300, 1e155, 2e9] {
        let pose =
            Isometry3::from_parts(Translation3::new(x, 0.0, 0.0), UnitQuaternion::identity());
        assert!(world.in_collision(&part, &pose, &mut scratch), "{x}");
        assert_eq!(
            world.distance(&part, &pose, f64::INFINITY, &mut scratch),
            0.0,
            "{x}"
        );
    }
    // Within the limit, far away is far away.
    let pose = Isometry3::translation(1e8, 0.0, 0.0);
    assert!(!world.in_collision(&part, &pose, &mut scratch));
    assert!(world.distance(&part, &pose, f64::INFINITY, &mut scratch) > 9e7);
}

#[test]
fn state_space_bounds_are_checked_with_typed_errors() {
    use nalgebra::{Point3, UnitQuaternion, Vector3};
    use rrt_planner::space::{Rotations, SpaceError, State, StateSpace};

    let start = State {
        centre: Vector3::zeros(),
        rotation: UnitQuaternion::identity(),
        angles: [0.0; 3],
    };
    let make = |lo: f64, hi: f64| {
        StateSpace::checked(
            Point3::origin(),
            0.1,
            (Vector3::new(lo, -1.0, -1.0), Vector3::new(hi, 1.0, 1.0)),
            [true; 3],
            Rotations::Full,
            start,
        )
    };
    assert!(make(-1.0, 1.0).is_ok());
    for (lo, hi) in [(-1e308, 1e308), (f64::NEG_INFINITY, 0.0), (0.0, f64::NAN)] {
        assert!(
            matches!(
                make(lo, hi),
                Err(SpaceError::BoundBeyondLimit { axis: 'x', .. })
            ),
            "{lo} {hi}"
        );
    }
    assert!(matches!(
        make(1.0, 1.0),
        Err(SpaceError::EmptyBounds { axis: 'x', .. })
    ));
}

/// Resolutions so fine that a walk along an edge, or the resampled path,
/// would never finish: flag errors instead of a hang.
#[test]
fn absurdly_fine_resolutions_are_flag_errors() {
    let text = input_error(&[
        "--robot",
        ROBOT,
        "--world",
        WORLD,
        "--seed",
        "1",
        "--edges",
        "discrete",
        "--resolution",
        "1e-300",
    ]);
    assert_names(&text, &["--resolution", "1e-300", "checks"]);
    let text = input_error(&[
        "--robot",
        ROBOT,
        "--world",
        WORLD,
        "--seed",
        "1",
        "--quiet",
        "--path",
        "/tmp/rrt-planner-robustness-unwritten.csv",
        "--path-resolution",
        "1e-300",
    ]);
    assert_names(&text, &["--path-resolution", "1e-300", "rows"]);
}

/// A range far below the space's extent once filled the trees with copies
/// of their roots until the time limit.
#[test]
fn a_range_too_short_to_move_is_refused_naming_the_flag() {
    let text = input_error(&["--robot", ROBOT, "--world", WORLD, "--range", "5e-324"]);
    assert_names(&text, &["--range", "5e-324", "extent"]);
}

/// NaN bounds (possible through the library) once read "not below its
/// maximum".
#[test]
fn non_finite_bounds_are_reported_as_such() {
    use nalgebra::Vector3;
    use rrt_planner::problem::ProblemError;
    use rrt_planner::setup::{Models, Options, Setup, SetupError};

    let models = Models::load(Path::new(ROBOT), Path::new(WORLD), &[]).expect("loads");
    for (lo, hi) in [
        (Vector3::new(f64::NAN, -1.0, -1.0), Vector3::repeat(1.0)),
        (Vector3::repeat(-1.0), Vector3::new(1.0, f64::INFINITY, 1.0)),
    ] {
        let options = Options {
            bounds: Some((lo, hi)),
            ..Options::default()
        };
        match Setup::new(&models, options) {
            Err(e @ SetupError::Problem(ProblemError::NonFiniteBounds { .. })) => {
                assert!(e.to_string().contains("not a finite number"), "{e}");
            }
            Err(e) => panic!("expected NonFiniteBounds, got: {e}"),
            Ok(_) => panic!("accepted bounds {lo:?} to {hi:?}"),
        }
    }
}

/// Runs the binary with its stdout a pipe already closed (as `| head -1`
/// leaves it); returns the exit code after checking it did not panic.
fn with_closed_stdout(args: &[&str]) -> Option<i32> {
    let (reader, writer) = std::io::pipe().expect("pipe");
    drop(reader);
    let out = std::process::Command::new(assert_cmd::cargo::cargo_bin("rrt-planner"))
        .args(args)
        .stdout(writer)
        .stderr(std::process::Stdio::piped())
        .output()
        .expect("runs");
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(!stderr.contains("panicked"), "{args:?}: {stderr}");
    assert_ne!(out.status.code(), Some(101), "{args:?}: {stderr}");
    out.status.code()
}

#[test]
fn a_closed_stdout_ends_output_without_a_panic() {
    assert_eq!(with_closed_stdout(&["--help"]), Some(0));
    assert_eq!(with_closed_stdout(&["--version"]), Some(0));
    let no_time = [
        "--robot",
        ROBOT,
        "--world",
        WORLD,
        "--time-limit",
        "0.000001",
    ];
    // Not solved in a microsecond: exit 1, after the summary is printed.
    assert_eq!(with_closed_stdout(&no_time), Some(1));
    assert_eq!(
        with_closed_stdout(&[&no_time[..], &["--json"]].concat()),
        Some(1)
    );
    let bench = [
        "bench",
        "--problem",
        "problems/blind-peg.toml",
        "--runs",
        "1",
    ];
    assert_eq!(with_closed_stdout(&bench), Some(0));
    assert_eq!(
        with_closed_stdout(&["check", "--robot", ROBOT, "--world", WORLD]),
        Some(0)
    );
}
