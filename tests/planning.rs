//! End-to-end planning: the SM-465 mainshaft comes out of its case, with
//! both planners, and every path a planner returns is re-checked here,
//! independently of the planner's own checker, by dense sampling with plain
//! `World::in_collision`.

use std::str::FromStr;
use std::time::{Duration, Instant};

use nalgebra::{Isometry3, Vector3};
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use rrt_planner::collision::{QueryScratch, RigidPart};
use rrt_planner::path::{self, DEFAULT_SHORTCUTS};
use rrt_planner::planner::{self, Outcome, PlannerKind, Settings};
use rrt_planner::problem::{
    DEFAULT_GOAL_ANGLE_TOLERANCE, DEFAULT_GOAL_MARGIN, DEFAULT_GOAL_POSITION_TOLERANCE, Dof,
    GoalSpec, Problem, ProblemError, ProblemSpec,
};
use rrt_planner::robot::RigidBodyTree;
use rrt_planner::space::State;
use rrt_planner::validity::{Checker, DEFAULT_FLOOR, EdgeMode};
use rrt_planner::world::World;

/// Largest point displacement between two states of the dense check (m)
/// of certified paths.
const DENSE_STEP: f64 = 0.0002;

/// How densely a path is re-checked: certified edges are free everywhere,
/// so finely; discrete edges only promise their states `resolution` apart
/// (between them a discrete path can and does touch: see
/// `discrete_edges_also_solve`).
fn dense_step(mode: EdgeMode) -> f64 {
    match mode {
        EdgeMode::Certified { .. } => DENSE_STEP,
        EdgeMode::Discrete { resolution } => resolution,
    }
}

const CERTIFIED: EdgeMode = EdgeMode::Certified {
    floor: DEFAULT_FLOOR,
};

fn sm465() -> (RigidPart, World) {
    load("urdf/mainshaft.urdf", "urdf/case.urdf")
}

fn load(robot: &str, world: &str) -> (RigidPart, World) {
    let tree = RigidBodyTree::from_urdf_file(robot).expect("robot loads");
    let part = RigidPart::new(&tree, &tree.home()).expect("robot has primitives");
    let world = World::from_urdf_file(world).expect("world loads");
    (part, world)
}

fn extracted() -> GoalSpec {
    GoalSpec::Extracted {
        margin: DEFAULT_GOAL_MARGIN,
    }
}

/// The reference goal pose: the root link 0.37 m up and 0.16 m towards -y,
/// unrotated (the part above the case, clear of it).
fn reference_pose() -> GoalSpec {
    GoalSpec::Pose {
        pose: Isometry3::translation(0.0, -0.160, 0.370),
        position: DEFAULT_GOAL_POSITION_TOLERANCE,
        angle: DEFAULT_GOAL_ANGLE_TOLERANCE,
    }
}

fn spec(goal: GoalSpec, dof: Dof) -> ProblemSpec {
    ProblemSpec {
        start: Isometry3::identity(),
        goal,
        bounds: None,
        dof,
    }
}

/// 10 s, and an iteration cap far above what a solvable run needs, so a
/// test can never hang.
fn settings() -> Settings {
    Settings {
        time_limit: Duration::from_secs(10),
        max_iterations: 2_000_000,
        ..Settings::default()
    }
}

/// One planning run, the way the example does it: plan, shortcut, and
/// re-validate both paths with the library's own checker.
struct Run {
    problem: Problem,
    outcome: Outcome,
    simplified: Option<Vec<State>>,
    raw_valid: bool,
    simplified_valid: bool,
}

fn run(
    part: &RigidPart,
    world: &World,
    spec: &ProblemSpec,
    kind: PlannerKind,
    mode: EdgeMode,
    settings: &Settings,
    seed: u64,
) -> Run {
    let problem = Problem::new(world, part, spec).expect("problem is consistent");
    let mut checker = Checker::new(world, part, &problem.space, mode);
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let outcome = planner::plan(
        kind,
        &problem,
        &mut checker,
        settings,
        &mut rng,
        &mut |_, _| {},
    );
    let (mut raw_valid, mut simplified_valid) = (false, false);
    let simplified = outcome.path.as_ref().map(|raw| {
        raw_valid = path::validate(&mut checker, raw);
        let simplified = path::simplify(&mut checker, raw, DEFAULT_SHORTCUTS, &mut rng);
        simplified_valid = path::validate(&mut checker, &simplified);
        simplified
    });
    drop(checker);
    Run {
        problem,
        outcome,
        simplified,
        raw_valid,
        simplified_valid,
    }
}

/// Checks a path without the planner's checker: it starts at the start,
/// every state of a subdivision at most `step` apart (in point
/// displacement) is collision-free and has its centre inside the bounds,
/// and the last state satisfies the goal. Returns the number of states
/// checked.
fn verify(
    part: &RigidPart,
    world: &World,
    spec: &ProblemSpec,
    problem: &Problem,
    path: &[State],
    step: f64,
    label: &str,
) -> usize {
    let space = &problem.space;
    assert!(path.len() >= 2, "{label}: path has {} states", path.len());
    assert_eq!(
        path[0], problem.start,
        "{label}: path does not begin at the start"
    );
    let first = space.root_pose(&path[0]);
    assert!(
        (first.translation.vector - spec.start.translation.vector).norm() < 1e-12
            && first.rotation.angle_to(&spec.start.rotation) < 1e-9,
        "{label}: first root pose {first} is not the start"
    );

    let (lo, hi) = space.bounds();
    // Points of the part (its shapes' centres, in the root frame), to check
    // that the metric really bounds how far they move between dense states.
    let probes: Vec<_> = part
        .shapes()
        .iter()
        .map(|s| {
            let t = s.pose.translation;
            nalgebra::Point3::new(t.x, t.y, t.z)
        })
        .collect();
    let mut checked = 0;
    let mut check = |s: &State, what: &str| {
        assert!(
            (0..3).all(|i| s.centre[i] >= lo[i] && s.centre[i] <= hi[i]),
            "{label}: centre {:?} {what} is outside the bounds {lo:?}..{hi:?}",
            s.centre.as_slice()
        );
        let mut scratch = QueryScratch::new();
        assert!(
            !world.in_collision(part, &space.root_pose(s), &mut scratch),
            "{label}: state {what} (centre {:?}) is in collision: {:?}",
            s.centre.as_slice(),
            world.contacts(part, &space.root_pose(s))
        );
        checked += 1;
    };
    for (e, w) in path.windows(2).enumerate() {
        let d = space.distance(&w[0], &w[1]);
        let n = (d / step).ceil().max(1.0) as usize;
        let mut previous = space.root_pose(&w[0]);
        for k in 0..n {
            let s = space.interpolate(&w[0], &w[1], k as f64 / n as f64);
            let pose = space.root_pose(&s);
            for p in &probes {
                let moved = (pose * p - previous * p).norm();
                assert!(
                    moved <= d / n as f64 + 1e-9,
                    "{label}: edge {e} moves a point {moved} m in one step of {} m",
                    d / n as f64
                );
            }
            previous = pose;
            check(&s, &format!("{k}/{n} along edge {e}"));
        }
    }
    let last = path.last().unwrap();
    check(last, "at the end");

    // The goal, computed from the spec rather than through Problem::is_goal.
    let end = space.root_pose(last);
    match &spec.goal {
        GoalSpec::Extracted { margin } => {
            let aabb = part.world_aabb(&end);
            let (wlo, whi) = world.bounds();
            assert!(
                (0..3).any(|i| aabb.mins[i] > whi[i] + margin || aabb.maxs[i] < wlo[i] - margin),
                "{label}: the part's box {aabb:?} at the end still meets the world's box grown by {margin}"
            );
        }
        GoalSpec::Pose {
            pose,
            position,
            angle,
        } => {
            let centre = (pose * part.centre()).coords;
            let dc = (last.centre - centre).norm();
            let da = end.rotation.angle_to(&pose.rotation);
            assert!(dc <= *position, "{label}: ends {dc} m from the goal centre");
            assert!(
                da <= *angle,
                "{label}: ends {da} rad from the goal rotation"
            );
        }
    }
    checked
}

/// Plans, and checks the raw and the simplified path; returns the run.
fn solve_and_verify(
    part: &RigidPart,
    world: &World,
    spec: &ProblemSpec,
    kind: PlannerKind,
    mode: EdgeMode,
    seed: u64,
) -> Run {
    let label = format!("{} seed {seed}", kind.name());
    let step = dense_step(mode);
    let started = Instant::now();
    // The command line's default step for this planner.
    let settings = Settings {
        range: kind.default_range(),
        ..settings()
    };
    let r = run(part, world, spec, kind, mode, &settings, seed);
    let Some(raw) = &r.outcome.path else {
        panic!(
            "{label}: no path after {} iterations, {:.2} s",
            r.outcome.stats.iterations, r.outcome.stats.seconds
        );
    };
    let simplified = r.simplified.as_ref().unwrap();
    assert!(r.raw_valid, "{label}: path::validate rejects the raw path");
    assert!(
        r.simplified_valid,
        "{label}: path::validate rejects the simplified path"
    );
    let n_raw = verify(
        part,
        world,
        spec,
        &r.problem,
        raw,
        step,
        &format!("{label} raw"),
    );
    let n_simple = verify(
        part,
        world,
        spec,
        &r.problem,
        simplified,
        step,
        &format!("{label} simplified"),
    );
    let metric = |p: &[State]| -> f64 {
        p.windows(2)
            .map(|w| r.problem.space.distance(&w[0], &w[1]))
            .sum()
    };
    assert!(
        metric(simplified) <= metric(raw) * (1.0 + 1e-9),
        "{label}: simplifying lengthened the path ({} > {})",
        metric(simplified),
        metric(raw)
    );
    eprintln!(
        "{label}: planned in {:.3} s ({} iterations, trees {:?}), {} -> {} waypoints, \
         dense check {} + {} states, {:.3} s in all",
        r.outcome.stats.seconds,
        r.outcome.stats.iterations,
        r.outcome.stats.tree_sizes,
        raw.len(),
        simplified.len(),
        n_raw,
        n_simple,
        started.elapsed().as_secs_f64()
    );
    r
}

const SEEDS: [u64; 3] = [1, 2, 3];

#[test]
fn rrt_connect_extracts_the_mainshaft() {
    let (part, world) = sm465();
    let spec = spec(extracted(), Dof::ALL);
    for seed in SEEDS {
        solve_and_verify(
            &part,
            &world,
            &spec,
            PlannerKind::RrtConnect,
            CERTIFIED,
            seed,
        );
    }
}

#[test]
fn rrt_connect_reaches_the_reference_pose() {
    let (part, world) = sm465();
    let spec = spec(reference_pose(), Dof::ALL);
    for seed in SEEDS {
        solve_and_verify(
            &part,
            &world,
            &spec,
            PlannerKind::RrtConnect,
            CERTIFIED,
            seed,
        );
    }
}

#[test]
fn rrt_extracts_the_mainshaft() {
    let (part, world) = sm465();
    let spec = spec(extracted(), Dof::ALL);
    for seed in SEEDS {
        solve_and_verify(&part, &world, &spec, PlannerKind::Rrt, CERTIFIED, seed);
    }
}

/// Plain RRT reaches the reference pose slowly on many seeds: its nearest
/// node to the goal is a blocked one next to the start, 0.4 m away, and
/// nodes outside the case rarely come closer in the metric, their rotations
/// being uniform. Measured with a 10 s limit and
/// `range` 0.4 (rrt's default): all 50 of seeds 1..=50 solve, median
/// 0.49 s, 90th percentile 2.0 s. These seeds solve in under 0.05 s
/// (`rrt-planner bench` reports the rest).
const RRT_POSE_SEEDS: [u64; 3] = [2, 17, 20];

#[test]
fn rrt_reaches_the_reference_pose() {
    let (part, world) = sm465();
    let spec = spec(reference_pose(), Dof::ALL);
    for seed in RRT_POSE_SEEDS {
        solve_and_verify(&part, &world, &spec, PlannerKind::Rrt, CERTIFIED, seed);
    }
}

fn contains_pair(contacts: &[(String, String)], a: &str, b: &str) -> bool {
    contacts.iter().any(|(x, y)| x == a && y == b)
}

#[test]
fn start_in_collision_names_the_touching_links() {
    let (part, world) = sm465();
    let spec = ProblemSpec {
        start: Isometry3::translation(0.0, 0.0, -0.001),
        ..spec(extracted(), Dof::ALL)
    };
    let err = Problem::new(&world, &part, &spec).expect_err("the lowered start touches");
    let msg = err.to_string();
    let ProblemError::StartInCollision(contacts) = &err else {
        panic!("expected StartInCollision, got {err:?}");
    };
    assert!(
        contains_pair(contacts, "mainshaft_hub_3", "countershaft_gear_4"),
        "{contacts:?}"
    );
    assert!(
        msg.contains("start")
            && msg.contains("mainshaft_hub_3")
            && msg.contains("countershaft_gear_4"),
        "{msg}"
    );
}

#[test]
fn goal_in_collision_names_the_touching_links() {
    let (part, world) = sm465();
    let spec = spec(
        GoalSpec::Pose {
            pose: Isometry3::translation(0.0, 0.0, -0.001),
            position: DEFAULT_GOAL_POSITION_TOLERANCE,
            angle: DEFAULT_GOAL_ANGLE_TOLERANCE,
        },
        Dof::ALL,
    );
    let err = Problem::new(&world, &part, &spec).expect_err("the lowered goal touches");
    let msg = err.to_string();
    let ProblemError::GoalInCollision(contacts) = &err else {
        panic!("expected GoalInCollision, got {err:?}");
    };
    assert!(
        contains_pair(contacts, "mainshaft_hub_3", "countershaft_gear_4"),
        "{contacts:?}"
    );
    assert!(
        msg.contains("goal") && msg.contains("mainshaft_hub_3"),
        "{msg}"
    );
}

/// The inside of `tests/urdf/closed_box.urdf`.
const BOX_INSIDE: ([f64; 3], [f64; 3]) = ([-0.15, 0.13, 0.33], [0.15, 0.85, 0.63]);

#[test]
fn a_sealed_box_ends_without_a_path_at_the_time_limit() {
    let (part, world) = load("urdf/mainshaft.urdf", "tests/urdf/closed_box.urdf");
    let spec = spec(extracted(), Dof::ALL);
    let settings = Settings {
        time_limit: Duration::from_secs(1),
        ..Settings::default()
    };
    for kind in [PlannerKind::Rrt, PlannerKind::RrtConnect] {
        let started = Instant::now();
        let r = run(&part, &world, &spec, kind, CERTIFIED, &settings, 1);
        let wall = started.elapsed().as_secs_f64();
        let stats = &r.outcome.stats;
        eprintln!(
            "closed box, {}: {} iterations, trees {:?}, {:.3} s ({wall:.3} s wall)",
            kind.name(),
            stats.iterations,
            stats.tree_sizes,
            stats.seconds
        );
        assert!(
            r.outcome.path.is_none(),
            "{}: found a way out of a sealed box",
            kind.name()
        );
        assert!(stats.iterations > 0, "{}: never searched", kind.name());
        assert!(
            stats.seconds >= 1.0 && stats.seconds < 3.0 && wall < 3.0,
            "{}: stopped after {} s ({wall} s wall) with a 1 s limit",
            kind.name(),
            stats.seconds
        );
        // The start tree searched, and stayed inside: no edge went through
        // a wall.
        let start_tree = &r.outcome.trees[0];
        assert!(
            start_tree.len() > 1,
            "{}: the start tree never grew",
            kind.name()
        );
        let (lo, hi) = BOX_INSIDE;
        for s in &start_tree.states {
            assert!(
                (0..3).all(|i| s.centre[i] > lo[i] && s.centre[i] < hi[i]),
                "{}: a start-tree node has its centre {:?} outside the box",
                kind.name(),
                s.centre.as_slice()
            );
        }
        if kind == PlannerKind::RrtConnect {
            // The goal region lies outside the box, inside the bounds.
            assert!(
                !r.outcome.trees[1].is_empty(),
                "rrt-connect: no goal state was sampled outside the box"
            );
        }
    }
}

fn csv_of(run: &Run, dir: &std::path::Path, name: &str) -> Vec<u8> {
    let file = dir.join(name);
    let space = &run.problem.space;
    let raw = run.outcome.path.as_ref().expect("solved");
    let simplified = run.simplified.as_ref().unwrap();
    let mut bytes = Vec::new();
    for (suffix, p) in [("raw", raw), ("simplified", simplified)] {
        let f = file.with_extension(format!("{suffix}.csv"));
        path::write_csv(&f, space, &path::resample(space, p, 0.001)).expect("csv written");
        bytes.extend(std::fs::read(&f).expect("csv read"));
    }
    bytes
}

#[test]
fn the_same_seed_gives_the_same_path() {
    let (part, world) = sm465();
    let spec = spec(extracted(), Dof::ALL);
    let dir = tempfile::tempdir().expect("temp dir");
    let plan = |seed| {
        run(
            &part,
            &world,
            &spec,
            PlannerKind::RrtConnect,
            CERTIFIED,
            &settings(),
            seed,
        )
    };
    let (a, b, c) = (plan(7), plan(7), plan(8));
    let (a, b, c) = (
        csv_of(&a, dir.path(), "a"),
        csv_of(&b, dir.path(), "b"),
        csv_of(&c, dir.path(), "c"),
    );
    assert!(a.len() > 1000, "suspiciously short CSV ({} bytes)", a.len());
    assert!(a == b, "two plans with seed 7 differ");
    assert!(a != c, "seeds 7 and 8 give the same path");
}

#[test]
fn locked_pitch_and_yaw_stay_at_the_start_values() {
    let dof = Dof::from_str("x,y,z,roll").expect("dof parses");
    assert_eq!(dof.free, [true, true, true, true, false, false]);
    let (part, world) = sm465();
    let spec = spec(extracted(), dof);
    for seed in SEEDS {
        let r = solve_and_verify(
            &part,
            &world,
            &spec,
            PlannerKind::RrtConnect,
            CERTIFIED,
            seed,
        );
        let space = &r.problem.space;
        let start = r.problem.start;
        let keeps_locks = |s: &State, what: &str| {
            assert_eq!(
                &s.angles[1..],
                &start.angles[1..],
                "seed {seed}: {what} changes pitch/yaw"
            );
            // Identity start: only a turn about the world x axis is allowed.
            let x = Vector3::x();
            let turned = s.rotation * x;
            assert!(
                (turned - x).norm() < 1e-12,
                "seed {seed}: {what} turns the x axis to {turned:?}"
            );
            let (_, pitch, yaw) = s.rotation.euler_angles();
            assert!(
                pitch.abs() < 1e-12 && yaw.abs() < 1e-12,
                "seed {seed}: {what}: {pitch}, {yaw}"
            );
        };
        let raw = r.outcome.path.as_ref().unwrap();
        let simplified = r.simplified.as_ref().unwrap();
        for (name, p) in [("raw", raw), ("simplified", simplified)] {
            for (i, s) in path::resample(space, p, 0.01).iter().enumerate() {
                keeps_locks(s, &format!("{name} state {i}"));
            }
        }
        let rolled = raw.iter().map(|s| s.angles[0].abs()).fold(0.0, f64::max);
        eprintln!("seed {seed}: largest roll {rolled:.3} rad");
    }
}

/// Discrete edges solve too; their paths are free at the states the mode
/// checks (1 mm apart), which is all the mode promises. Finer than that
/// they can touch (with `range` 0.1 and seed 1, 6 of the ~17000 states
/// 0.2 mm apart on RRT-Connect's raw path are in collision), so the count
/// is printed, not asserted.
#[test]
fn discrete_edges_also_solve() {
    let (part, world) = sm465();
    let mode = EdgeMode::Discrete { resolution: 0.001 };
    let spec = spec(extracted(), Dof::ALL);
    for kind in [PlannerKind::RrtConnect, PlannerKind::Rrt] {
        let r = solve_and_verify(&part, &world, &spec, kind, mode, 1);
        let space = &r.problem.space;
        for (name, p) in [
            ("raw", r.outcome.path.as_ref().unwrap()),
            ("simplified", r.simplified.as_ref().unwrap()),
        ] {
            let dense = path::resample(space, p, DENSE_STEP);
            let touching = dense
                .iter()
                .filter(|s| {
                    world.in_collision(&part, &space.root_pose(s), &mut QueryScratch::new())
                })
                .count();
            eprintln!(
                "{} discrete {name}: {touching} of {} states {DENSE_STEP} m apart touch",
                kind.name(),
                dense.len()
            );
        }
    }
}
