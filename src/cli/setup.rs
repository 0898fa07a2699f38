//! Flags (and problem files) to the library's setup options; nothing here
//! plans.

use std::path::{Path, PathBuf};

use rrt_planner::mesh::{MeshLibrary, MeshResolver};
use rrt_planner::planner::mix::SearchMix;
use rrt_planner::problem_file::ProblemFile;
pub use rrt_planner::setup::Models;
use rrt_planner::setup::{Edges, GoalChoice, Options, SetupError};

use super::CliError;
use super::args::{EdgesArg, GoalArg, ModelFiles, SearchArgs, SearchMixArg};

/// Loads the models; `package://` meshes are looked for in
/// `package_paths` first, then where ROS's environment variables say; on
/// at most `threads` threads (`None`: one per core).
pub fn load(
    robot: &Path,
    world: &Path,
    joints: &[(String, f64)],
    package_paths: &[PathBuf],
    threads: Option<usize>,
) -> Result<Models, CliError> {
    let meshes = MeshLibrary::new(MeshResolver::from_env(package_paths.to_vec()));
    Models::load_on(robot, world, joints, meshes, threads).map_err(CliError::from_setup)
}

/// What to load: from the flags, else from the problem file.
pub struct Inputs {
    pub robot: PathBuf,
    pub world: PathBuf,
    pub joints: Vec<(String, f64)>,
    /// The flags' package paths, then the problem file's.
    pub package_paths: Vec<PathBuf>,
    pub file: Option<ProblemFile>,
}

/// Robot, world and joints from the flags over the problem file.
pub fn inputs(flags: &ModelFiles, problem: Option<&Path>) -> Result<Inputs, CliError> {
    let ModelFiles {
        robot,
        world,
        joints,
        package_paths,
    } = flags;
    let file = problem
        .map(ProblemFile::read)
        .transpose()
        .map_err(|e| CliError::Input(format!("--problem {e}")))?;
    let pick = |flag: &Option<PathBuf>, of_file: Option<&PathBuf>, name: &str| {
        flag.clone().or_else(|| of_file.cloned()).ok_or_else(|| {
            CliError::Input(format!(
                "--{name} FILE is required (or a --problem file that names it; see --help)"
            ))
        })
    };
    let robot = pick(robot, file.as_ref().map(|f| &f.robot), "robot")?;
    let world = pick(world, file.as_ref().map(|f| &f.world), "world")?;
    // Joint flags override the file's values of the same joint.
    let mut all: Vec<(String, f64)> = file
        .as_ref()
        .map(|f| f.joints.clone())
        .unwrap_or_default()
        .into_iter()
        .filter(|(n, _)| !joints.iter().any(|(m, _)| m == n))
        .collect();
    all.extend(joints.iter().cloned());
    let mut paths = package_paths.to_vec();
    if let Some(f) = &file {
        paths.extend(f.package_paths.iter().cloned());
    }
    Ok(Inputs {
        robot,
        world,
        joints: all,
        package_paths: paths,
        file,
    })
}

/// The run's options: the problem file's (or the defaults), each flag given
/// overriding it; `goal` (the flag's or a bench goal) and `planner` are the
/// caller's.
pub fn options(
    s: &SearchArgs,
    goal: Option<GoalArg>,
    planner: &str,
    file: Option<&ProblemFile>,
) -> Result<Options, CliError> {
    let mut o = file.map(ProblemFile::options).unwrap_or_default();
    o.goal = match (goal, o.goal) {
        (Some(GoalArg::Extracted), _) => GoalChoice::Extracted { margin: None },
        (Some(GoalArg::Pose(p)), _) => GoalChoice::Pose {
            pose: p.isometry(),
            position: None,
            angle: None,
        },
        (None, g) => g,
    };
    o.goal = match o.goal {
        GoalChoice::Extracted { margin } => {
            if s.goal_tolerance.is_some() {
                return Err(CliError::Input(
                    "--goal-tolerance applies to a goal pose, not to --goal extracted".into(),
                ));
            }
            GoalChoice::Extracted {
                margin: s.goal_margin.or(margin),
            }
        }
        GoalChoice::Pose {
            pose,
            position,
            angle,
        } => {
            if s.goal_margin.is_some() {
                return Err(CliError::Input(
                    "--goal-margin applies to --goal extracted, not to a goal pose".into(),
                ));
            }
            GoalChoice::Pose {
                pose,
                position: s.goal_tolerance.map(|t| t.0).or(position),
                angle: s.goal_tolerance.and_then(|t| t.1).or(angle),
            }
        }
    };
    let certified = match s.edges {
        Some(e) => e == EdgesArg::Certified,
        None => matches!(o.edges, Edges::Certified { .. }),
    };
    o.edges = if certified {
        if s.resolution.is_some() {
            return Err(CliError::Input(
                "--resolution applies to --edges discrete only".into(),
            ));
        }
        let floor = match o.edges {
            Edges::Certified { floor } => floor,
            Edges::Discrete { .. } => None,
        };
        Edges::Certified {
            floor: s.floor.or(floor),
        }
    } else {
        if s.floor.is_some() {
            return Err(CliError::Input(
                "--floor applies to --edges certified only".into(),
            ));
        }
        let resolution = match o.edges {
            Edges::Discrete { resolution } => resolution,
            Edges::Certified { .. } => None,
        };
        Edges::Discrete {
            resolution: s.resolution.or(resolution),
        }
    };
    if let Some(start) = s.start {
        o.start = start.isometry();
    }
    if let Some(b) = s.bounds {
        o.bounds = Some(b);
    }
    if let Some(d) = s.dof {
        o.dof = d;
    }
    // The file's settings are for its own planner.
    if o.planner != planner {
        o.planner_params.clear();
    }
    o.planner = planner.to_string();
    if let Some(r) = s.range {
        o.planner_params.insert("range".into(), r);
    }
    if let Some(b) = s.goal_bias {
        o.planner_params.insert("goal-bias".into(), b);
    }
    if let Some(a) = s.axis_samples {
        o.planner_params.insert("axis-samples".into(), a);
    }
    if let Some(b) = s.bridge_samples {
        o.planner_params.insert("bridge-samples".into(), b);
    }
    if let Some(b) = s.bridge_trees {
        o.planner_params.insert("bridge-trees".into(), b);
    }
    if let Some(b) = s.square_bridges {
        o.planner_params.insert("square-bridges".into(), b);
    }
    if let Some(t) = s.time_limit {
        o.time_limit = t;
    }
    if s.max_iterations.is_some() {
        o.max_iterations = s.max_iterations;
    }
    if let Some(n) = s.searches {
        o.searches = n;
    }
    if let Some(m) = s.search_mix {
        o.search_mix = match m {
            SearchMixArg::Varied => SearchMix::Varied,
            SearchMixArg::Alike => SearchMix::Alike,
        };
    }
    if s.threads.is_some() {
        o.threads = s.threads;
    }
    if s.no_simplify {
        o.shortcuts = 0;
    } else if let Some(n) = s.shortcuts {
        o.shortcuts = n;
    }
    if s.no_simplify && (s.clearance.is_some() || s.optimize.is_some() || s.shortcuts.is_some()) {
        return Err(CliError::Input(
            "--shortcuts/--clearance/--optimize are post-processing, which --no-simplify turns off"
                .into(),
        ));
    }
    o.clearance = s.clearance;
    o.optimize = s.optimize;
    Ok(o)
}

/// The planner the flags name, else the problem file's, else the default.
pub fn planner_name(s: &SearchArgs, file: Option<&ProblemFile>) -> String {
    s.planner
        .clone()
        .or_else(|| file.and_then(|f| f.planner.clone()))
        .unwrap_or_else(|| rrt_planner::planner::registry()[0].name.to_string())
}

/// `SetupError`s as flags: the one place library errors meet flag names.
pub fn flag_of(e: &SetupError) -> Option<&'static str> {
    use rrt_planner::planner::PlannerError;
    use rrt_planner::problem::ProblemError as P;
    use rrt_planner::validity::ValidityError as V;
    Some(match e {
        SetupError::Load(_) => return None,
        SetupError::Path(_) => "--path-resolution",
        SetupError::Joint(_) => "--joint",
        SetupError::Problem(p) => match p {
            P::StartInCollision(_) | P::StartIsGoal => "--start",
            P::OutOfBounds { which: "start", .. } => "--start",
            P::GoalInCollision(_) | P::OutOfBounds { .. } | P::GoalOnLockedAxis(_) => "--goal",
            P::EmptyBounds { .. }
            | P::NonFiniteBounds { .. }
            | P::NoGoalStates(_)
            | P::Space(_) => "--bounds",
            P::NoDof => "--dof",
            P::BadTolerance => "--goal-margin/--goal-tolerance",
        },
        SetupError::Planner(PlannerError::UnknownParam { param, .. }) => match param.as_str() {
            "goal-bias" => "--goal-bias",
            "axis-samples" => "--axis-samples",
            "bridge-samples" => "--bridge-samples",
            "bridge-trees" => "--bridge-trees",
            "square-bridges" => "--square-bridges",
            "range" => "--range",
            _ => "--planner",
        },
        SetupError::Planner(PlannerError::BadParam { param, .. }) => match *param {
            "goal-bias" => "--goal-bias",
            "axis-samples" => "--axis-samples",
            "bridge-samples" => "--bridge-samples",
            "bridge-trees" => "--bridge-trees",
            "square-bridges" => "--square-bridges",
            _ => "--range",
        },
        SetupError::Planner(_) => "--planner",
        SetupError::Edges(V::BadFloor(_)) | SetupError::FloorAboveStart { .. } => "--floor",
        SetupError::Edges(_) => "--resolution",
        SetupError::TimeLimit(_) => "--time-limit",
        SetupError::PathResolution(_) => "--path-resolution",
        SetupError::Optimize(_) => "--optimize",
        SetupError::Clearance(_) => "--clearance",
        SetupError::Searches(_) => "--searches",
        SetupError::Threads => "--threads",
        SetupError::RangeTooShort { .. } => "--range",
    })
}
