//! Turning flags into loaded models and a planning problem.

use std::path::Path;
use std::time::Duration;

use crate::collision::RigidPart;
use crate::planner::Settings;
use crate::problem::{
    DEFAULT_GOAL_ANGLE_TOLERANCE, DEFAULT_GOAL_MARGIN, DEFAULT_GOAL_POSITION_TOLERANCE, GoalSpec,
    Problem, ProblemSpec,
};
use crate::robot::RigidBodyTree;
use crate::validity::EdgeMode;
use crate::world::World;

use super::CliError;
use super::args::{EdgesArg, GoalArg, SearchArgs};

/// Default resolution of discrete edges (metres of point displacement).
pub const DEFAULT_RESOLUTION: f64 = 0.001;

/// Most states a discrete check of one edge may visit (a collision query
/// each: seconds of work).
const MAX_DISCRETE_STEPS: f64 = 1e7;

pub struct Models {
    pub tree: RigidBodyTree,
    pub part: RigidPart,
    pub world: World,
}

pub fn load(robot: &Path, world: &Path, joints: &[(String, f64)]) -> Result<Models, CliError> {
    let tree = RigidBodyTree::from_urdf_file(robot)?;
    let q = tree
        .configuration(joints)
        .map_err(|e| CliError::Input(format!("--joint: {e}")))?;
    let part = RigidPart::new(&tree, &q)?;
    let world = World::from_urdf_file(world)?;
    Ok(Models { tree, part, world })
}

pub fn problem(
    models: &Models,
    s: &SearchArgs,
    goal: Option<GoalArg>,
) -> Result<(Problem, EdgeMode, Settings), CliError> {
    let goal = match goal.unwrap_or(GoalArg::Extracted) {
        GoalArg::Extracted => {
            if s.goal_tolerance.is_some() {
                return Err(CliError::Input(
                    "--goal-tolerance applies to a goal pose, not to --goal extracted".into(),
                ));
            }
            GoalSpec::Extracted {
                margin: s.goal_margin.unwrap_or(DEFAULT_GOAL_MARGIN),
            }
        }
        GoalArg::Pose(p) => {
            if s.goal_margin.is_some() {
                return Err(CliError::Input(
                    "--goal-margin applies to --goal extracted, not to a goal pose".into(),
                ));
            }
            let (position, angle) = s
                .goal_tolerance
                .unwrap_or((DEFAULT_GOAL_POSITION_TOLERANCE, None));
            GoalSpec::Pose {
                pose: p.isometry(),
                position,
                angle: angle.unwrap_or(DEFAULT_GOAL_ANGLE_TOLERANCE),
            }
        }
    };
    let spec = ProblemSpec {
        start: s
            .start
            .map(|p| p.isometry())
            .unwrap_or_else(nalgebra::Isometry3::identity),
        goal,
        bounds: s.bounds,
        dof: s.dof,
    };
    let problem = Problem::new(&models.world, &models.part, &spec)?;
    let mode = match s.edges {
        EdgesArg::Certified => {
            if s.resolution.is_some() {
                return Err(CliError::Input(
                    "--resolution applies to --edges discrete only".into(),
                ));
            }
            EdgeMode::Certified {
                floor: s.floor.unwrap_or(crate::validity::DEFAULT_FLOOR),
            }
        }
        EdgesArg::Discrete => {
            if s.floor.is_some() {
                return Err(CliError::Input(
                    "--floor applies to --edges certified only".into(),
                ));
            }
            EdgeMode::Discrete {
                resolution: s.resolution.unwrap_or(DEFAULT_RESOLUTION),
            }
        }
    };
    // A discrete walk checks one state per `resolution` of motion: bound
    // the longest edge's walk so no resolution can stall a plan.
    if let EdgeMode::Discrete { resolution } = mode {
        let steps = problem.space.longest_edge() / resolution;
        if steps > MAX_DISCRETE_STEPS {
            return Err(CliError::Input(format!(
                "--resolution: {} m would need {steps:.3e} checks on an edge across --bounds (at most {MAX_DISCRETE_STEPS:e}); use a coarser resolution",
                crate::geometry::show(resolution)
            )));
        }
    }
    let settings = Settings {
        range: s.range.unwrap_or_else(|| s.planner.default_range()),
        goal_bias: s.goal_bias,
        time_limit: Duration::from_secs_f64(s.time_limit),
        max_iterations: s.max_iterations.unwrap_or(u64::MAX),
        record_samples: false,
    };
    Ok((problem, mode, settings))
}
