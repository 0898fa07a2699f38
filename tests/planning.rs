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

/// Largest point displacement between two states of the dense check (m).
const DENSE_STEP: f64 = 0.0002;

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

/// The reference goal pose: the part lifted and slid back, unrotated.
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
/// every state of a subdivision at most `DENSE_STEP` apart (in point
/// displacement) is collision-free and has its centre inside the bounds,
/// and the last state satisfies the goal. Returns the number of states
/// checked.
fn verify(
    part: &RigidPart,
    world: &World,
    spec: &ProblemSpec,
    problem: &Problem,
    path: &[State],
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
            nalgebra::Point3::new(t.x as f64, t.y as f64, t.z as f64)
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
        let n = (d / DENSE_STEP).ceil().max(1.0) as usize;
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
                (0..3).any(|i| aabb.mins[i] as f64 > whi[i] + margin
                    || (aabb.maxs[i] as f64) < wlo[i] - margin),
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
    let started = Instant::now();
    let r = run(part, world, spec, kind, mode, &settings(), seed);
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
    let n_raw = verify(part, world, spec, &r.problem, raw, &format!("{label} raw"));
    let n_simple = verify(
        part,
        world,
        spec,
        &r.problem,
        simplified,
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

#[test]
fn rrt_reaches_the_reference_pose() {
    let (part, world) = sm465();
    let spec = spec(reference_pose(), Dof::ALL);
    for seed in SEEDS {
        solve_and_verify(&part, &world, &spec, PlannerKind::Rrt, CERTIFIED, seed);
    }
}
