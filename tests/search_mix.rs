//! The default search mix: every second search of a run also roots local
//! trees in narrow passages (`planner::mix`). Asserted: problems/cube-window
//! (a cube through a window 15 % wider than itself, which two plain
//! searches solve on 2 of 16 seeds in 60 k rounds each) is solved with the
//! default options, by that second search, certified and free when
//! re-checked densely here; search 0 is the plain search whatever the mix,
//! so one search plans the same path either way; a strategy flag makes
//! every search alike; `--search-mix` is a documented flag, refused with
//! a one-line error when its value is unknown; bench's CSV names the
//! winning search and its local trees. And a peg threaded through a
//! plate's hole from free space, by a local tree rooted in the hole.

use predicates::prelude::*;
use rrt_planner::planner::mix::SearchMix;
use rrt_planner::problem_file::ProblemFile;
use rrt_planner::setup::{GoalChoice, Models, Options, Setup};

mod support;

fn cube_window() -> (Models, Options) {
    let file = ProblemFile::read("problems/cube-window.toml".as_ref()).expect("reads");
    let m = Models::load(&file.robot, &file.world, &file.joints).expect("models load");
    let mut opts = file.options();
    assert!(
        opts.planner_params.is_empty(),
        "the file must not choose a strategy: it tests the default"
    );
    opts.max_iterations = Some(60_000);
    (m, opts)
}

#[test]
fn the_default_mix_takes_the_cube_through_a_window_15_percent_wider() {
    let (m, opts) = cube_window();
    let setup = Setup::new(&m, opts).expect("consistent");
    assert!(!setup.varies(0) && setup.varies(1));
    for seed in [1, 2] {
        let sol = support::solves_certified(&m, &setup, seed, &format!("seed {seed}"));
        assert!(
            sol.searches.varied,
            "seed {seed}: won by search {}",
            sol.searches.winner
        );
        assert!(sol.stats().local_trees > 0, "seed {seed}");
    }
}

/// A peg threaded through a hole in a plate, from free space on one side
/// to a pose on the other, turned differently at either end: 2 mm to spare
/// all round, so it must be within about 0.13 rad of the hole's axis and 2
/// mm of it all the way through. Two plain searches, and the bridge-rooted
/// local trees, solved 3 of 10 seeds in 10 s (a few hundred thousand
/// rounds); the varied search roots a local tree in the hole, square to
/// the plate, with straight branches along the axis out of both sides,
/// and the trees meet within a few hundred rounds.
#[test]
fn the_default_mix_threads_a_peg_through_a_plates_hole_from_free_space() {
    let m = Models::load(
        "tests/urdf/peg_round_36_150.urdf".as_ref(),
        "tests/urdf/plate_hole_40.urdf".as_ref(),
        &[],
    )
    .expect("models load");
    threads_through(&m, 1..=4, "plate");
}

/// Each seed solves, certified, by the varied search through a local tree.
fn threads_through(m: &Models, seeds: std::ops::RangeInclusive<u64>, what: &str) {
    let setup = Setup::new(m, threading_options()).expect("consistent");
    for seed in seeds {
        let label = format!("{what} seed {seed}");
        let sol = support::solves_certified(m, &setup, seed, &label);
        assert!(sol.searches.varied, "{label}: won by the plain search");
        assert!(sol.stats().grafted > 0, "{label}: no local tree met");
    }
}

/// The start and goal on either side of the plate in the x = 0 plane.
fn threading_options() -> Options {
    let pose = |x, y, z, r, p, w| {
        nalgebra::Isometry3::from_parts(
            nalgebra::Translation3::new(x, y, z),
            nalgebra::UnitQuaternion::from_euler_angles(r, p, w),
        )
    };
    Options {
        start: pose(-0.25, 0.1, 0.05, 0.3, 1.2, 0.2),
        goal: GoalChoice::Pose {
            pose: pose(0.25, -0.1, -0.05, -0.2, 1.4, 0.3),
            position: None,
            angle: None,
        },
        bounds: Some((
            nalgebra::Vector3::repeat(-0.5),
            nalgebra::Vector3::repeat(0.5),
        )),
        max_iterations: Some(5_000),
        ..Options::default()
    }
}

/// The same plate as one closed triangle mesh, the way a CAD export
/// comes: a 16-gon annulus 30 mm thick, the hole's apothem 20 mm. Its
/// gaps come from rays across the mesh's own walls.
#[test]
fn the_default_mix_threads_a_peg_through_a_mesh_plates_hole() {
    use nalgebra::Point3;
    let (n, apothem, outer, half) = (16, 0.020, 0.5, 0.015);
    let corner = |radius: f64, x: f64, k: usize| {
        let a = std::f64::consts::TAU * (k as f64 + 0.5) / n as f64;
        Point3::new(x, radius * a.cos(), radius * a.sin())
    };
    let inner = apothem / (std::f64::consts::PI / n as f64).cos();
    let mut triangles = Vec::new();
    for k in 0..n {
        let j = (k + 1) % n;
        let (fi, fo) = (|k| corner(inner, half, k), |k| corner(outer, half, k));
        let (bi, bo) = (|k| corner(inner, -half, k), |k| corner(outer, -half, k));
        triangles.extend([
            [fi(k), fo(k), fo(j)],
            [fi(k), fo(j), fi(j)],
            [bi(k), bo(j), bo(k)],
            [bi(k), bi(j), bo(j)],
            [fo(k), bo(k), bo(j)],
            [fo(k), bo(j), fo(j)],
            [fi(k), bi(j), bi(k)],
            [fi(k), fi(j), bi(j)],
        ]);
    }
    let dir = tempfile::tempdir().expect("temp dir");
    support::write_stl(&dir.path().join("plate.stl"), &triangles);
    let world = dir.path().join("plate.urdf");
    std::fs::write(
        &world,
        r#"<robot name="plate"><link name="plate"><collision>
        <geometry><mesh filename="plate.stl"/></geometry></collision></link></robot>"#,
    )
    .expect("writes the URDF");
    let m = Models::load("tests/urdf/peg_round_36_150.urdf".as_ref(), &world, &[])
        .expect("models load");
    threads_through(&m, 1..=2, "mesh plate");
}

#[test]
fn one_search_is_the_plain_search_in_either_mix_and_flags_make_searches_alike() {
    let m = Models::load(
        "urdf/mainshaft.urdf".as_ref(),
        "urdf/case.urdf".as_ref(),
        &[],
    )
    .expect("models load");
    let path = |mix, searches| {
        let opts = Options {
            search_mix: mix,
            searches,
            max_iterations: Some(100_000),
            ..Options::default()
        };
        let setup = Setup::new(&m, opts).expect("consistent");
        let sol = setup.solve(3, &mut |_, _| {}).expect("runs");
        assert!(sol.verified);
        sol.simplified
    };
    assert_eq!(path(SearchMix::Varied, 1), path(SearchMix::Alike, 1));
    let mut opts = Options::default();
    opts.planner_params.insert("bridge-trees".into(), 0.1);
    let setup = Setup::new(&m, opts).expect("consistent");
    assert!(!setup.varies(1), "a strategy given applies to every search");
    let rrt = Options {
        planner: "rrt".into(),
        ..Options::default()
    };
    assert!(!Setup::new(&m, rrt).expect("consistent").varies(1));
}

#[test]
fn search_mix_is_a_flag_and_an_unknown_mix_is_refused() {
    let base = [
        "--robot",
        "urdf/mainshaft.urdf",
        "--world",
        "urdf/case.urdf",
    ];
    let line = support::input_error(&[&base[..], &["--search-mix", "random"]].concat());
    assert!(line.contains("--search-mix"), "{line}");
    assert_cmd::Command::cargo_bin("rrt-planner")
        .expect("binary builds")
        .args(base)
        .args(["--search-mix", "alike", "--seed", "2"])
        .assert()
        .success()
        .stdout(predicate::str::contains("with local trees").not());
    // bench's CSV says which search won and what its local trees did.
    let csv = tempfile::NamedTempFile::new().expect("temp file");
    let csv_path = csv.path().to_str().expect("utf-8 path");
    assert_cmd::Command::cargo_bin("rrt-planner")
        .expect("binary builds")
        .args([
            "bench",
            "--problem",
            "problems/cube-window.toml",
            "--runs",
            "1",
        ])
        .args(["--planner", "rrt-connect", "--csv", csv_path])
        .assert()
        .success();
    let text = std::fs::read_to_string(csv.path()).expect("csv written");
    let mut lines = text.lines();
    let header: Vec<&str> = lines.next().expect("header").split(',').collect();
    let row: Vec<&str> = lines.next().expect("one run").split(',').collect();
    // Counted from the end: the quoted goal holds commas.
    let field = |name: &str| {
        let i = header.iter().position(|h| *h == name).expect(name);
        row[row.len() - (header.len() - i)]
    };
    assert_eq!(field("solved"), "true");
    assert_eq!((field("search"), field("varied")), ("2", "true"));
    assert!(field("local_trees").parse::<usize>().expect("a count") > 0);
    assert!(field("grafted").parse::<usize>().is_ok());
    assert_cmd::Command::cargo_bin("rrt-planner")
        .expect("binary builds")
        .arg("--help")
        .assert()
        .success()
        .stdout(predicate::str::contains("--search-mix"));
}
