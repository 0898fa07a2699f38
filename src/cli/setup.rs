//! Flags to the library's setup options; nothing here plans.

use std::path::Path;

use rrt_planner::planner::Params;
pub use rrt_planner::setup::Models;
use rrt_planner::setup::{Edges, GoalChoice, Options, SetupError};

use super::CliError;
use super::args::{EdgesArg, GoalArg, SearchArgs};

pub fn load(robot: &Path, world: &Path, joints: &[(String, f64)]) -> Result<Models, CliError> {
    Models::load(robot, world, joints).map_err(CliError::from_setup)
}

/// The run's options from the search flags, with `goal` (the flag's or a
/// bench goal) and `planner` chosen by the caller.
pub fn options(s: &SearchArgs, goal: Option<GoalArg>, planner: &str) -> Result<Options, CliError> {
    let goal = match goal.unwrap_or(GoalArg::Extracted) {
        GoalArg::Extracted => {
            if s.goal_tolerance.is_some() {
                return Err(CliError::Input(
                    "--goal-tolerance applies to a goal pose, not to --goal extracted".into(),
                ));
            }
            GoalChoice::Extracted {
                margin: s.goal_margin,
            }
        }
        GoalArg::Pose(p) => {
            if s.goal_margin.is_some() {
                return Err(CliError::Input(
                    "--goal-margin applies to --goal extracted, not to a goal pose".into(),
                ));
            }
            GoalChoice::Pose {
                pose: p.isometry(),
                position: s.goal_tolerance.map(|t| t.0),
                angle: s.goal_tolerance.and_then(|t| t.1),
            }
        }
    };
    let edges = match s.edges {
        EdgesArg::Certified => {
            if s.resolution.is_some() {
                return Err(CliError::Input(
                    "--resolution applies to --edges discrete only".into(),
                ));
            }
            Edges::Certified { floor: s.floor }
        }
        EdgesArg::Discrete => {
            if s.floor.is_some() {
                return Err(CliError::Input(
                    "--floor applies to --edges certified only".into(),
                ));
            }
            Edges::Discrete {
                resolution: s.resolution,
            }
        }
    };
    let mut planner_params = Params::new();
    if let Some(r) = s.range {
        planner_params.insert("range".into(), r);
    }
    if let Some(b) = s.goal_bias {
        planner_params.insert("goal-bias".into(), b);
    }
    Ok(Options {
        start: s
            .start
            .map(|p| p.isometry())
            .unwrap_or_else(nalgebra::Isometry3::identity),
        goal,
        bounds: s.bounds,
        dof: s.dof,
        planner: planner.to_string(),
        planner_params,
        edges,
        time_limit: s.time_limit,
        max_iterations: s.max_iterations,
        shortcuts: if s.no_simplify { 0 } else { s.shortcuts },
        path_resolution: None,
        record_samples: false,
    })
}

/// The planner the flags name, or the default.
pub fn planner_name(s: &SearchArgs) -> String {
    s.planner
        .clone()
        .unwrap_or_else(|| rrt_planner::planner::registry()[0].name.to_string())
}

/// `SetupError`s as flags: the one place library errors meet flag names.
pub fn flag_of(e: &SetupError) -> Option<&'static str> {
    use rrt_planner::planner::PlannerError;
    use rrt_planner::problem::ProblemError as P;
    use rrt_planner::validity::ValidityError as V;
    Some(match e {
        SetupError::Load(_) | SetupError::Path(_) => return None,
        SetupError::Joint(_) => "--joint",
        SetupError::Problem(p) => match p {
            P::StartInCollision(_) | P::StartIsGoal => "--start",
            P::OutOfBounds { which: "start", .. } => "--start",
            P::GoalInCollision(_) | P::OutOfBounds { .. } | P::GoalOnLockedAxis(_) => "--goal",
            P::EmptyBounds { .. } | P::NoGoalStates(_) => "--bounds",
            P::NoDof => "--dof",
            P::BadTolerance => "--goal-margin/--goal-tolerance",
        },
        SetupError::Planner(PlannerError::UnknownParam { param, .. }) => match param.as_str() {
            "goal-bias" => "--goal-bias",
            "range" => "--range",
            _ => "--planner",
        },
        SetupError::Planner(PlannerError::BadParam { param, .. }) => match *param {
            "goal-bias" => "--goal-bias",
            _ => "--range",
        },
        SetupError::Planner(_) => "--planner",
        SetupError::Edges(V::BadFloor(_)) | SetupError::FloorAboveStart { .. } => "--floor",
        SetupError::Edges(_) => "--resolution",
        SetupError::TimeLimit(_) => "--time-limit",
        SetupError::PathResolution(_) => "--path-resolution",
    })
}
