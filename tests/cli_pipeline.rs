//! The planning command's contract where it used to crash, hang or
//! mislead: every parameter checked, the time limit covering the whole run,
//! "verified" meaning certified, outputs written whole or not at all.

use std::time::Duration;

use assert_cmd::Command;
use predicates::prelude::*;

const ROBOT: &str = "urdf/mainshaft.urdf";
const WORLD: &str = "urdf/case.urdf";

/// A hang guard, not a timing assertion: a run that should end within its
/// own limits is killed if it does not.
const GUARD: Duration = Duration::from_secs(120);

fn bin() -> Command {
    let mut c = Command::cargo_bin("rrt-planner").expect("binary builds");
    c.timeout(GUARD);
    c
}

fn one_line(stderr: &[u8]) -> String {
    let text = String::from_utf8_lossy(stderr).to_string();
    assert_eq!(text.trim_end().lines().count(), 1, "not one line: {text}");
    text
}

/// A 40 mm cube in front of a 2 mm plate it cannot go around.
fn thin_wall() -> Command {
    let mut c = bin();
    c.args([
        "--robot",
        "tests/urdf/small_box.urdf",
        "--world",
        "tests/urdf/thin_wall.urdf",
        "--start",
        "-0.52,0,0,0,0,0",
        "--goal",
        "0.52,0,0,0,0,0",
        "--bounds",
        "-1,-0.9,-0.9,1,0.9,0.9",
        "--dof",
        "x,y,z",
        "--seed",
        "1",
    ]);
    c
}

fn point_in_room() -> Command {
    let mut c = bin();
    c.args([
        "--robot",
        "tests/urdf/point.urdf",
        "--world",
        "tests/urdf/room.urdf",
        "--start",
        "0.5,0.5,0.5,0,0,0",
        "--goal",
        "4.5,4.5,4.5,0,0,0",
        "--dof",
        "x,y,z",
        "--seed",
        "1",
    ]);
    c
}

#[test]
fn a_huge_time_limit_is_an_input_error() {
    for cmd in [vec![], vec!["bench", "--runs", "1"]] {
        let out = bin()
            .args(&cmd)
            .args(["--robot", ROBOT, "--world", WORLD, "--time-limit", "1e20"])
            .assert()
            .code(2)
            .get_output()
            .stderr
            .clone();
        let msg = one_line(&out);
        assert!(msg.contains("--time-limit"), "{msg}");
    }
}

#[test]
fn a_path_resolution_that_needs_too_many_rows_is_refused() {
    let dir = tempfile::tempdir().unwrap();
    let file = dir.path().join("p.csv");
    let out = point_in_room()
        .args([
            "--path",
            file.to_str().unwrap(),
            "--path-resolution",
            "1e-9",
        ])
        .assert()
        .code(2)
        .get_output()
        .stderr
        .clone();
    let msg = one_line(&out);
    assert!(msg.contains("rows"), "{msg}");
    assert!(!file.exists(), "a file was written");
}

/// The run with `args` fails at once with one line naming `--floor` and
/// the start.
fn assert_floor_refused(args: &[&str]) {
    let out = bin()
        .args(args)
        .assert()
        .code(2)
        .get_output()
        .stderr
        .clone();
    let msg = one_line(&out);
    assert!(msg.contains("--floor") && msg.contains("start"), "{msg}");
}

#[test]
fn a_floor_above_half_the_start_clearance_is_said_at_once() {
    assert_floor_refused(&["--robot", ROBOT, "--world", WORLD, "--floor", "0.001"]);
}

/// A 2 m cube resting 0.4 mm above a slab: the default floor (0.00026 of
/// its radius, 0.45 mm) is above half that, so the run plans with a
/// quarter of the start's clearance and says so; a floor given by flag is
/// held to as given.
#[test]
fn a_large_part_close_to_its_support_plans_with_a_lower_default_floor() {
    let dir = tempfile::tempdir().unwrap();
    let urdf = |name: &str, size: &str, z: &str| {
        let f = dir.path().join(format!("{name}.urdf"));
        std::fs::write(
            &f,
            format!(
                r#"<robot name="{name}"><link name="{name}"><collision><origin xyz="0 0 {z}"/><geometry><box size="{size}"/></geometry></collision></link></robot>"#
            ),
        )
        .unwrap();
        f
    };
    let robot = urdf("cube", "2 2 2", "1.0004");
    let world = urdf("slab", "6 6 0.2", "-0.1");
    let (r, w) = (robot.to_str().unwrap(), world.to_str().unwrap());
    let out = bin()
        .args(["--robot", r, "--world", w, "--seed", "3", "--json"])
        .assert()
        .success()
        .get_output()
        .clone();
    let json: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(json["verified"], true, "{json}");
    let warnings = json["warnings"].to_string();
    assert!(warnings.contains("a quarter of the start"), "{warnings}");
    assert!(
        json["edges"].to_string().contains("0.1000 mm"),
        "{}",
        json["edges"]
    );
    assert_floor_refused(&["--robot", r, "--world", w, "--floor", "0.0003"]);
}

/// Sampled every 100 mm, the straight edge through the plate looks free;
/// the certified re-check of the final path says it is not.
#[test]
fn a_discrete_path_through_a_wall_is_not_verified_and_not_written() {
    let dir = tempfile::tempdir().unwrap();
    let file = dir.path().join("p.csv");
    std::fs::write(&file, "old contents\n").unwrap();
    let out = thin_wall()
        .args(["--edges", "discrete", "--resolution", "0.1"])
        .args(["--path", file.to_str().unwrap()])
        .assert()
        .code(1)
        .get_output()
        .clone();
    let stdout = String::from_utf8_lossy(&out.stdout);
    assert!(stdout.contains("verified    NO"), "{stdout}");
    assert!(stdout.contains("not written"), "{stdout}");
    assert!(stdout.contains("left as it was"), "{stdout}");
    assert_eq!(std::fs::read_to_string(&file).unwrap(), "old contents\n");
    // Asked for explicitly, the uncertified path is written.
    thin_wall()
        .args([
            "--edges",
            "discrete",
            "--resolution",
            "0.1",
            "--write-unverified",
        ])
        .args(["--path", file.to_str().unwrap()])
        .assert()
        .code(1);
    let text = std::fs::read_to_string(&file).unwrap();
    assert!(text.starts_with("x,y,z,qx,qy,qz,qw"), "{text}");
}

#[test]
fn a_failed_plan_leaves_no_empty_files() {
    let dir = tempfile::tempdir().unwrap();
    let (p, g) = (dir.path().join("p.csv"), dir.path().join("s.glb"));
    thin_wall()
        .args(["--time-limit", "0.2"])
        .args(["--path", p.to_str().unwrap(), "--gltf", g.to_str().unwrap()])
        .assert()
        .code(1);
    assert!(!p.exists() && !g.exists(), "a failed run created files");
}

#[test]
fn the_time_limit_covers_shortcutting() {
    let out = point_in_room()
        .args(["--shortcuts", "18446744073709551615", "--time-limit", "1"])
        .assert()
        .success()
        .get_output()
        .stdout
        .clone();
    let text = String::from_utf8_lossy(&out);
    assert!(text.contains("verified    yes"), "{text}");
}

/// RRT-Connect's CONNECT loop takes millions of 10 µm steps here: it must
/// end (solved, or out of time), not hang.
#[test]
fn a_tiny_range_in_an_empty_room_ends_within_its_budget() {
    let out = point_in_room()
        .args(["--range", "1e-5", "--time-limit", "1", "--quiet"])
        .output()
        .expect("runs");
    let code = out.status.code();
    assert!(code == Some(0) || code == Some(1), "{out:?}");
    let text = String::from_utf8_lossy(&out.stdout);
    assert!(text.contains("iterations"), "{text}");
}

#[test]
fn a_range_beyond_the_extent_is_explained_and_still_plans() {
    point_in_room()
        .args(["--range", "1000"])
        .assert()
        .success()
        .stderr(predicate::str::contains("beyond the space's extent"));
}

#[test]
fn flags_that_do_not_apply_are_errors() {
    let cases: [(&[&str], &str); 5] = [
        (&["--goal-bias", "0.1"], "--goal-bias"),
        (&["--animate-frames", "80"], "--animate"),
        (&["--path", "same.csv", "--tree", "same.csv"], "same file"),
        (&["--animate", "movie.png"], "GIF"),
        (&["--path-resolution", "0.01"], "--path"),
    ];
    for (flags, needle) in cases {
        let out = bin()
            .args(["--robot", ROBOT, "--world", WORLD])
            .args(flags)
            .assert()
            .code(2)
            .get_output()
            .stderr
            .clone();
        let msg = one_line(&out);
        assert!(msg.contains(needle), "{flags:?}: {msg}");
    }
}

/// The CSV part of bench's output: its header's fields and its rows' (a
/// quoted goal's commas split it too).
fn bench_csv(text: &str) -> (Vec<&str>, Vec<Vec<&str>>) {
    let mut lines = text
        .lines()
        .skip_while(|l| !l.starts_with("problem,planner,"));
    let header = lines.next().expect("csv header").split(',').collect();
    let rows = lines
        .filter(|l| !l.is_empty())
        .map(|l| l.split(',').collect())
        .collect();
    (header, rows)
}

#[test]
fn bench_runs_the_planner_and_goal_it_is_given() {
    let out = bin()
        .args(["bench", "--robot", ROBOT, "--world", WORLD, "--runs", "2"])
        .args(["--planner", "rrt", "--goal", "0,-0.160,0.370,0,0,0"])
        .args(["--time-limit", "2"])
        .assert()
        .success()
        .get_output()
        .stdout
        .clone();
    let text = String::from_utf8_lossy(&out);
    let (header, csv) = bench_csv(&text);
    assert_eq!(csv.len(), 2, "{text}");
    assert!(
        csv.iter().all(|r| r[1] == "rrt" && r[2].contains("pose")),
        "{text}"
    );
    // What a user waits for beyond the search: loading and writing, in the
    // table and (last, by name) in the CSV.
    assert!(
        text.contains("load ms") && text.contains("whole ms"),
        "{text}"
    );
    let column = |name: &str| header.iter().position(|h| *h == name).expect(name);
    let (total, load, write, whole) = (
        column("total_s"),
        column("load_s"),
        column("write_s"),
        column("whole_s"),
    );
    for r in &csv {
        // Counted from the end: the quoted goal holds commas.
        let v = |i: usize| -> f64 { r[r.len() - (header.len() - i)].parse().expect("a number") };
        assert!(v(load) > 0.0 && v(write) >= 0.0, "{r:?}");
        assert!(
            (v(whole) - (v(load) + v(total) + v(write))).abs() < 1e-9,
            "{r:?}"
        );
    }
    assert!(!text.contains("extracted"), "{text}");
    bin()
        .args(["bench", "--robot", ROBOT, "--world", WORLD, "--runs", "0"])
        .assert()
        .code(2);
}

/// Run N of the bench is the plan `--seed N` gives: same queries.
#[test]
fn bench_seed_n_is_the_plan_with_seed_n() {
    let bench = bin()
        .args(["bench", "--robot", ROBOT, "--world", WORLD, "--runs", "1"])
        .args(["--planner", "rrt-connect"])
        .assert()
        .success()
        .get_output()
        .stdout
        .clone();
    let bench = String::from_utf8_lossy(&bench);
    let row = bench
        .lines()
        .find(|l| l.contains(",rrt-connect,"))
        .expect("csv row");
    let queries: u64 = row.split(',').nth(9).unwrap().parse().unwrap();
    let plan = bin()
        .args(["--robot", ROBOT, "--world", WORLD, "--seed", "1", "--json"])
        .assert()
        .success()
        .get_output()
        .stdout
        .clone();
    let v: serde_json::Value = serde_json::from_slice(&plan).unwrap();
    let q = &v["planning_queries"];
    let post = &v["post_queries"];
    let total = q["collision"].as_u64().unwrap()
        + q["distance"].as_u64().unwrap()
        + post["collision"].as_u64().unwrap()
        + post["distance"].as_u64().unwrap();
    assert_eq!(queries, total, "bench: {row}\nplan: {v}");
}

/// A world without collision geometry is free space, not an error.
#[test]
fn an_empty_world_is_free_space() {
    bin()
        .args(["--robot", "tests/urdf/small_box.urdf"])
        .args(["--world", "tests/urdf/empty_world.urdf"])
        .args(["--goal", "1,2,3,0,0,1", "--seed", "1"])
        .assert()
        .success()
        .stdout(predicate::str::contains("verified    yes"));
    // Out of nothing, the part is out already.
    let out = bin()
        .args(["--robot", "tests/urdf/small_box.urdf"])
        .args(["--world", "tests/urdf/empty_world.urdf"])
        .assert()
        .code(2)
        .get_output()
        .stderr
        .clone();
    assert!(one_line(&out).contains("already satisfies the goal"));
}

#[test]
fn bench_runs_from_its_first_seed_the_plans_those_seeds_give() {
    let out = bin()
        .args(["bench", "--problem", "problems/sm465.toml", "--runs", "2"])
        .args(["--first-seed", "7", "--planner", "rrt-connect"])
        .assert()
        .success()
        .get_output()
        .stdout
        .clone();
    let text = String::from_utf8_lossy(&out);
    let (header, rows) = bench_csv(&text);
    let column = |r: &Vec<&str>, name: &str| -> String {
        let i = header.iter().position(|h| *h == name).expect(name);
        r[i].to_string()
    };
    let seeds: Vec<String> = rows.iter().map(|r| column(r, "seed")).collect();
    assert_eq!(seeds, ["7", "8"], "{text}");
    let plan = bin()
        .args(["--problem", "problems/sm465.toml", "--seed", "7", "--json"])
        .assert()
        .success()
        .get_output()
        .stdout
        .clone();
    let v: serde_json::Value = serde_json::from_slice(&plan).expect("json");
    let centre: f64 = column(&rows[0], "length_m").parse().expect("a number");
    assert_eq!(
        Some(centre),
        v["simplified"]["quality"]["centre_m"].as_f64(),
        "{text}"
    );
}
