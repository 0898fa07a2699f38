//! A problem scaled as a whole is the same problem: every length default
//! (floor, resolution, goal margin and tolerance, near-list reach, the
//! distance cache's idea of "far from contact", the exit shift's nudge)
//! follows the part's size, so a model scaled by a power of two (exact in
//! floating point) must plan the same path, scaled, row for row. A length
//! fixed in metres anywhere on the way shows up here as a path that
//! differs (an absolute 1 mm in the distance cache did, on every SM-465
//! seed; a 1e-12 m nudge in the exit shift, on the millimetre pin).

use assert_cmd::Command;
use std::path::{Path, PathBuf};

/// Every length attribute of `urdf` multiplied by `k` (written back in
/// shortest round-trip form, so a power of two scales them exactly).
fn scaled_urdf(urdf: &str, k: f64) -> String {
    let mut out = String::with_capacity(urdf.len());
    let mut rest = urdf;
    'scan: while !rest.is_empty() {
        for attr in [" xyz=\"", " size=\"", " radius=\"", " length=\""] {
            if let Some(tail) = rest.strip_prefix(attr) {
                let end = tail.find('"').expect("closed attribute");
                let values: Vec<String> = tail[..end]
                    .split_whitespace()
                    .map(|v| format!("{:?}", v.parse::<f64>().expect("number") * k))
                    .collect();
                out.push_str(attr);
                out.push_str(&values.join(" "));
                rest = &tail[end..];
                continue 'scan;
            }
        }
        let c = rest.chars().next().expect("non-empty");
        out.push(c);
        rest = &rest[c.len_utf8()..];
    }
    out
}

fn write_scaled(dir: &Path, file: &str, k: f64) -> PathBuf {
    let text = std::fs::read_to_string(file).expect("urdf");
    assert!(
        !text.contains("<mesh"),
        "{file}: meshes are not scaled here"
    );
    let name = Path::new(file).file_name().expect("name").to_string_lossy();
    let out = dir.join(format!("{k}-{name}"));
    std::fs::write(&out, scaled_urdf(&text, k)).expect("write");
    out
}

/// The path rows (x, y, z, qx, qy, qz, qw) planned for `args` with `seed`.
fn plan_rows(args: &[String], seed: u64, csv: &Path) -> Vec<[f64; 7]> {
    let out = Command::cargo_bin("rrt-planner")
        .expect("binary")
        .args(args)
        .args(["--seed", &seed.to_string(), "--quiet", "--path"])
        .arg(csv)
        .output()
        .expect("runs");
    assert!(out.status.success(), "{args:?} seed {seed}: {out:?}");
    let text = std::fs::read_to_string(csv).expect("path csv");
    text.lines()
        .skip(1)
        .map(|line| {
            let v: Vec<f64> = line
                .split(',')
                .map(|x| x.parse().expect("number"))
                .collect();
            v.try_into().expect("seven columns")
        })
        .collect()
}

/// A pose flag value with its position scaled by `k`.
fn scaled_pose(pose: [f64; 6], k: f64) -> String {
    let p = [
        pose[0] * k,
        pose[1] * k,
        pose[2] * k,
        pose[3],
        pose[4],
        pose[5],
    ];
    p.map(|v| format!("{v:?}")).join(",")
}

/// Largest difference between the unscaled path and the scaled one brought
/// back (centres divided by `k`), relative to the part's size; infinity
/// when the row counts differ.
fn deviation(a: &[[f64; 7]], b: &[[f64; 7]], k: f64, size: f64) -> f64 {
    if a.len() != b.len() {
        return f64::INFINITY;
    }
    let mut worst = 0.0f64;
    for (r, s) in a.iter().zip(b) {
        for i in 0..3 {
            worst = worst.max((s[i] / k - r[i]).abs() / size);
        }
        for i in 3..7 {
            worst = worst.max((s[i] - r[i]).abs());
        }
    }
    worst
}

struct Case {
    robot: &'static str,
    world: &'static str,
    /// Start and goal poses, when not the defaults (as modelled, extracted).
    poses: Option<([f64; 6], [f64; 6])>,
    /// The part's size, for relative differences (metres).
    size: f64,
}

fn args(robot: &Path, world: &Path, poses: Option<([f64; 6], [f64; 6])>, k: f64) -> Vec<String> {
    let mut a = vec![
        "--robot".to_string(),
        robot.display().to_string(),
        "--world".to_string(),
        world.display().to_string(),
    ];
    if let Some((start, goal)) = poses {
        a.extend([
            "--start".into(),
            scaled_pose(start, k),
            "--goal".into(),
            scaled_pose(goal, k),
        ]);
    }
    a
}

/// Deviations of the paths scaled by each of `ks`, per seed.
fn deviations(case: &Case, seeds: &[u64], ks: &[f64]) -> Vec<f64> {
    let dir = tempfile::tempdir().expect("temp dir");
    let base = args(case.robot.as_ref(), case.world.as_ref(), case.poses, 1.0);
    let mut out = Vec::new();
    for &seed in seeds {
        let plain = plan_rows(&base, seed, &dir.path().join("plain.csv"));
        for &k in ks {
            let robot = write_scaled(dir.path(), case.robot, k);
            let world = write_scaled(dir.path(), case.world, k);
            let scaled = plan_rows(
                &args(&robot, &world, case.poses, k),
                seed,
                &dir.path().join("scaled.csv"),
            );
            out.push(deviation(&plain, &scaled, k, case.size));
        }
    }
    out
}

/// Boxes and cylinders in holes and through a slot, millimetres to
/// decimetres: the same path bit for bit at 8 times and an eighth the size.
#[test]
fn scaled_pegs_and_keys_plan_the_same_path_bit_for_bit() {
    let cases = [
        Case {
            robot: "problems/blind-peg/peg.urdf",
            world: "problems/blind-peg/block.urdf",
            poses: None,
            size: 0.1,
        },
        Case {
            robot: "problems/mm-pin/pin.urdf",
            world: "problems/mm-pin/block.urdf",
            poses: None,
            size: 0.003,
        },
        Case {
            robot: "problems/twist-key/key.urdf",
            world: "problems/twist-key/chamber.urdf",
            poses: Some((
                [0.0, 0.0, 0.25, 0.0, 0.0, 0.0],
                [0.0, 0.0, -0.25, 0.0, 0.0, 0.0],
            )),
            size: 0.1,
        },
    ];
    for case in &cases {
        let d = deviations(case, &[1, 2], &[8.0, 0.125]);
        assert!(
            d.iter().all(|&x| x == 0.0),
            "{}: scaled paths deviate by {d:?} of the part's size",
            case.robot
        );
    }
}

/// The SM-465 at 4 times and a quarter the size. Its gear pairs (cylinders
/// side by side) go through GJK, whose tolerances are not all relative:
/// answers can differ in the last bits, and a search that branches on one
/// goes its own way from there (seed 2 does at 4 times). So most seeds, not
/// all, must give the same path to a millionth of the part's size.
#[test]
fn the_scaled_sm465_mostly_plans_the_same_path() {
    let case = Case {
        robot: "urdf/mainshaft.urdf",
        world: "urdf/case.urdf",
        poses: None,
        size: 0.385,
    };
    let d = deviations(&case, &[1, 2, 3, 4, 5], &[4.0, 0.25]);
    let same = d.iter().filter(|&&x| x < 1e-6).count();
    assert!(same >= 7, "{same} of 10 scaled paths match: {d:?}");
}

/// The distance `check` reports for `robot` in `world` at `pose`.
fn checked_distance(robot: &Path, world: &Path, pose: &str) -> f64 {
    let out = Command::cargo_bin("rrt-planner")
        .expect("binary")
        .arg("check")
        .arg("--robot")
        .arg(robot)
        .arg("--world")
        .arg(world)
        .arg(format!("--pose={pose}"))
        .output()
        .expect("runs");
    assert!(out.status.success(), "{out:?}");
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).expect("json");
    v["distance"].as_f64().expect("a distance")
}

/// A part a millimetre across (the SM-465 at 1/1024, its smallest shape
/// 35 um) measures the distances it measures at full size. Parry's GJK
/// drops simplex points within an absolute 2.2e-15 (squared length, area
/// and volume), which at that size stopped it early on the gears side by
/// side: the proven bound along its axis was a thirteenth of the distance.
#[test]
fn a_thousandth_of_the_sm465_measures_the_same_distances() {
    let dir = tempfile::tempdir().expect("temp dir");
    let k = 1.0 / 1024.0;
    let robot = write_scaled(dir.path(), "urdf/mainshaft.urdf", k);
    let world = write_scaled(dir.path(), "urdf/case.urdf", k);
    // Lifted 10 mm and tilted 10 mrad: a gear face 1.3 mm from the
    // countershaft's.
    let pose = [0.0016, -0.0042, 0.0097, -0.0097, -0.0001, 0.0];
    let full = checked_distance(
        Path::new("urdf/mainshaft.urdf"),
        Path::new("urdf/case.urdf"),
        &scaled_pose(pose, 1.0),
    );
    let small = checked_distance(&robot, &world, &scaled_pose(pose, k));
    assert!(full > 1e-3 && full < 2e-3, "{full}");
    assert!(
        (small / k - full).abs() <= 1e-6 * full,
        "{small} m at 1/1024 against {full} m"
    );
}
