//! The problem suite: every problem file in `problems/` (the directory is
//! listed, so a new file is tested without editing this one) loads and is
//! solved on fixed seeds through the library pipeline (`Setup`, as the
//! command line and `bench` run it), and every final path is re-checked
//! here independently of the planner's checker: it begins at the start,
//! every state of a dense subdivision is free by plain
//! `World::in_collision`, and it ends in the goal as the file states it.
//!
//! Problems whose data is installed by a package manager name it as
//! `${EXAMPLE_ROBOT_DATA_DIR}`: when that variable is unset the data is
//! looked for through python3 (as tests/example_robot_data.rs does) and, if
//! absent, the problem is reported as skipped. With the variable set (CI
//! sets it), a problem that cannot load is a failure.

mod support;

use std::path::{Path, PathBuf};

use nalgebra::Isometry3;
use rrt_planner::collision::QueryScratch;
use rrt_planner::mesh::{MeshLibrary, MeshResolver};
use rrt_planner::problem::{
    DEFAULT_GOAL_ANGLE_TOLERANCE, Dof, GOAL_MARGIN_PER_RADIUS, GOAL_POSITION_TOLERANCE_PER_RADIUS,
};
use rrt_planner::problem_file::ProblemFile;
use rrt_planner::setup::{GoalChoice, Models, Options, Setup};
use rrt_planner::space::State;

use support::EXAMPLE_ROBOT_DATA_ENV as ENV;

/// Seeds every problem must be solved on.
const SEEDS: [u64; 2] = [1, 2];

/// Dense check step as a fraction of the part's radius: 0.5 mm for the
/// piano, 1.5 um for the 1 mm pin (whose gap is 30 um), so the check is
/// equally fine at every scale.
const DENSE_STEP_PER_RADIUS: f64 = 5e-4;

fn problem_files(dir: &str) -> Vec<PathBuf> {
    let mut files: Vec<PathBuf> = std::fs::read_dir(dir)
        .unwrap_or_else(|e| panic!("{dir}: {e}"))
        .filter_map(Result::ok)
        .map(|e| e.path())
        .filter(|p| p.extension().is_some_and(|e| e == "toml"))
        .collect();
    files.sort();
    files
}

/// The problem file with `${EXAMPLE_ROBOT_DATA_DIR}` resolved; `Err` with
/// the reason when its data is not installed (never when the variable is
/// set: then reading must succeed).
fn read(path: &Path) -> Result<ProblemFile, String> {
    let text = std::fs::read_to_string(path).expect("readable");
    let var = format!("${{{ENV}}}");
    if !text.contains(&var) || std::env::var_os(ENV).is_some() {
        return Ok(ProblemFile::read(path).unwrap_or_else(|e| panic!("{e}")));
    }
    let Some(dir) = support::example_robot_data() else {
        return Err(format!(
            "example-robot-data not installed (pip install example-robot-data, or set {ENV})"
        ));
    };
    // The variable is unset but the data was found: substitute it here
    // rather than set the variable for the whole (threaded) test binary.
    let text = text.replace(&var, &dir.to_string_lossy());
    Ok(ProblemFile::parse(&text, path).unwrap_or_else(|e| panic!("{e}")))
}

fn load(file: &ProblemFile) -> Models {
    // The file's package paths first, then ROS_PACKAGE_PATH and
    // AMENT_PREFIX_PATH, as the command line looks for meshes.
    let meshes = MeshLibrary::new(MeshResolver::from_env(file.package_paths.clone()));
    Models::load_with(&file.robot, &file.world, &file.joints, meshes)
        .unwrap_or_else(|e| panic!("{}: models do not load: {e}", file.source.display()))
}

/// Every state a subdivision at most `step` apart (point displacement) of
/// the path visits is free, by the world's boolean test alone.
fn assert_free(models: &Models, setup: &Setup<'_>, path: &[State], step: f64, label: &str) {
    let space = &setup.problem().space;
    let mut scratch = QueryScratch::new();
    for (e, w) in path.windows(2).enumerate() {
        let n = (space.distance(&w[0], &w[1]) / step).ceil().max(1.0) as usize;
        for k in 0..=n {
            let s = space.interpolate(&w[0], &w[1], k as f64 / n as f64);
            let pose = space.root_pose(&s);
            assert!(
                !models.world.in_collision(&models.part, &pose, &mut scratch),
                "{label}: edge {e} collides at {k}/{n}: {:?}",
                models.world.contacts(&models.part, &pose)
            );
        }
    }
}

/// The path's last state is in the goal as the file gives it, computed
/// here from the file and the defaults' documented fractions of the part's
/// radius, not through the planner's goal.
fn assert_in_goal(
    models: &Models,
    file: &ProblemFile,
    setup: &Setup<'_>,
    last: &State,
    label: &str,
) {
    let r = models.part.radius();
    let space = &setup.problem().space;
    let end = space.root_pose(last);
    match file.options().goal {
        GoalChoice::Extracted { margin } => {
            let margin = margin.unwrap_or(GOAL_MARGIN_PER_RADIUS * r);
            let aabb = models.part.world_aabb(&end);
            let (lo, hi) = models.world.bounds();
            assert!(
                (0..3).any(|i| aabb.mins[i] > hi[i] + margin || aabb.maxs[i] < lo[i] - margin),
                "{label}: the part's box {aabb:?} still meets the world's box grown by {margin}"
            );
        }
        GoalChoice::Pose {
            pose,
            position,
            angle,
        } => {
            let position = position.unwrap_or(GOAL_POSITION_TOLERANCE_PER_RADIUS * r);
            let angle = angle.unwrap_or(DEFAULT_GOAL_ANGLE_TOLERANCE);
            let centre = (pose * models.part.centre()).coords;
            let dc = (last.centre - centre).norm();
            let da = end.rotation.angle_to(&pose.rotation);
            assert!(dc <= position, "{label}: ends {dc} m from the goal centre");
            assert!(da <= angle, "{label}: ends {da} rad from the goal rotation");
        }
    }
}

fn assert_starts_at(file: &ProblemFile, setup: &Setup<'_>, first: &State, label: &str) {
    let start = file.options().start;
    let pose = setup.problem().space.root_pose(first);
    assert!(
        (pose.translation.vector - start.translation.vector).norm()
            <= 1e-9 * (1.0 + start.translation.vector.norm())
            && pose.rotation.angle_to(&start.rotation) < 1e-9,
        "{label}: begins at {pose}, not at the start {start}"
    );
}

#[test]
fn every_problem_loads_and_solves_on_fixed_seeds() {
    let files = problem_files("problems");
    assert!(files.len() >= 5, "the suite has {} problems", files.len());
    let mut skipped = Vec::new();
    for path in &files {
        let file = match read(path) {
            Ok(f) => f,
            Err(why) => {
                println!("skipped {}: {why}", path.display());
                skipped.push(path.clone());
                continue;
            }
        };
        let label = file.name.clone();
        assert!(
            file.description.as_deref().is_some_and(|d| !d.is_empty()),
            "{label}: no description"
        );
        let models = load(&file);
        let step = DENSE_STEP_PER_RADIUS * models.part.radius();
        let setup = Setup::new(&models, file.options())
            .unwrap_or_else(|e| panic!("{label}: not a consistent problem: {e}"));
        for seed in SEEDS {
            let label = format!("{label} seed {seed}");
            let sol = setup
                .solve(seed, &mut |_, _| {})
                .unwrap_or_else(|e| panic!("{label}: {e}"));
            let stats = sol.stats();
            let path = sol.simplified.as_ref().unwrap_or_else(|| {
                panic!(
                    "{label}: no path ({} iterations, {:.2} s, trees {:?})",
                    stats.iterations, stats.seconds, stats.tree_sizes
                )
            });
            assert!(sol.verified, "{label}: the final path is not certified");
            assert_starts_at(&file, &setup, &path[0], &label);
            assert_in_goal(&models, &file, &setup, path.last().unwrap(), &label);
            assert_free(&models, &setup, path, step, &label);
            // The resampled path is what --path writes.
            assert_starts_at(&file, &setup, &sol.dense[0], &label);
            assert_in_goal(&models, &file, &setup, sol.dense.last().unwrap(), &label);
            assert_free(&models, &setup, &sol.dense, step, &format!("{label} dense"));
            println!(
                "{label}: solved in {:.3} s ({} iterations), {} waypoints, {} dense poses",
                stats.seconds,
                stats.iterations,
                path.len(),
                sol.dense.len()
            );
        }
    }
    if std::env::var_os(ENV).is_some() {
        assert!(skipped.is_empty(), "{ENV} is set, yet skipped {skipped:?}");
    }
}

/// The twist-key needs rotation: with the key unrotated, its crossbar inside
/// the plate's slab overlaps the plate at every translation (checked on a
/// grid covering the chamber's cross-section), while turned 45 degrees
/// about z the key stands free in the hole. So every path changes the
/// key's rotation; a translation-only search finds none.
#[test]
fn the_twist_key_cannot_pass_without_turning() {
    let file = read(Path::new("problems/twist-key.toml")).expect("no external data");
    let models = load(&file);
    let mut scratch = QueryScratch::new();
    let start = file.options().start;
    // The crossbar's centre above the key's centre, and the plate's
    // half-thickness (tools/make_problems.py, key(): L / 2 - W / 2, D / 2).
    let bar = 0.094;
    let plate = 0.020;
    let n = 40;
    // Key centres that put the bar's centre at the plate's faces and middle.
    for &z in &[-bar - plate, -bar, -bar + plate] {
        for i in 0..=n {
            for j in 0..=n {
                let x = -0.3 + 0.6 * i as f64 / n as f64;
                let y = -0.3 + 0.6 * j as f64 / n as f64;
                let pose = Isometry3::translation(x, y, z) * start.rotation;
                assert!(
                    models.world.in_collision(&models.part, &pose, &mut scratch),
                    "unrotated key free at ({x}, {y}, {z}) with a bar in the plate"
                );
            }
        }
    }
    let turned = Isometry3::new(
        nalgebra::Vector3::zeros(),
        nalgebra::Vector3::z() * std::f64::consts::FRAC_PI_4,
    );
    for &z in &[-bar, 0.0, bar] {
        let pose = Isometry3::translation(0.0, 0.0, z) * turned;
        assert!(
            !models.world.in_collision(&models.part, &pose, &mut scratch),
            "turned key collides at z = {z}"
        );
    }
    // And the planner, confined to translations, stays above the plate.
    let options = Options {
        dof: "x,y,z".parse::<Dof>().expect("dof"),
        max_iterations: Some(20_000),
        ..file.options()
    };
    let setup = Setup::new(&models, options).expect("consistent");
    let sol = setup.solve(1, &mut |_, _| {}).expect("runs");
    assert!(
        sol.outcome.path.is_none(),
        "a translation-only path passed the plate"
    );
}

/// problems/open/ holds harder variants the default planner does not yet
/// solve within their time limits (problems/open/README.md): they are not
/// planned here, but each must stay a well-formed problem (models load,
/// start and goal free, options consistent) for whoever takes them on.
#[test]
fn every_open_problem_is_well_formed() {
    let files = problem_files("problems/open");
    assert!(!files.is_empty(), "problems/open/ has no problems");
    for path in &files {
        let file = read(path).unwrap_or_else(|why| panic!("{}: {why}", path.display()));
        assert!(
            file.description.as_deref().is_some_and(|d| !d.is_empty()),
            "{}: no description",
            file.name
        );
        let models = load(&file);
        Setup::new(&models, file.options())
            .unwrap_or_else(|e| panic!("{}: not a consistent problem: {e}", file.name));
    }
}
