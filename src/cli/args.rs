//! Command-line flags (clap derive) and their value parsers.

use std::path::PathBuf;

use clap::{Args, Parser, Subcommand, ValueEnum};
use nalgebra::{Isometry3, Vector3};

use crate::geometry::{MAX_COORDINATE, show, within_limit};
use crate::math::pose_from_xyz_rpy;
use crate::planner::PlannerKind;
use crate::problem::Dof;

/// Plan a collision-free path for a rigid part (robot URDF) out of, or
/// through, a static world (world URDF). Without a subcommand: plan.
#[derive(Debug, Parser)]
#[command(
    name = "rrt-planner",
    version,
    about,
    args_conflicts_with_subcommands = true,
    subcommand_negates_reqs = true
)]
pub struct Cli {
    #[command(subcommand)]
    pub command: Option<Command>,
    #[command(flatten)]
    pub plan: PlanArgs,
}

#[derive(Debug, Subcommand)]
pub enum Command {
    /// Print the world pose of every link as JSON.
    Fk(FkArgs),
    /// Print whether the robot at a base pose collides, and its distance.
    Check(CheckArgs),
    /// Run many seeded plans per planner and goal; print a table and CSV.
    Bench(Box<BenchArgs>),
}

/// A 6-number pose flag: X,Y,Z,ROLL,PITCH,YAW (metres, radians).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PoseArg(pub [f64; 6]);

impl PoseArg {
    pub fn isometry(&self) -> Isometry3<f64> {
        let v = self.0;
        pose_from_xyz_rpy([v[0], v[1], v[2]], [v[3], v[4], v[5]])
    }
}

fn numbers<const N: usize>(s: &str, what: &str) -> Result<[f64; N], String> {
    let parts: Vec<&str> = s.split(',').map(str::trim).collect();
    if parts.len() != N {
        return Err(format!(
            "expected {N} comma-separated numbers ({what}), got {}",
            parts.len()
        ));
    }
    let mut out = [0.0; N];
    for (o, p) in out.iter_mut().zip(&parts) {
        let v: f64 = p.parse().map_err(|_| format!("'{p}' is not a number"))?;
        if !v.is_finite() {
            return Err(format!("'{p}' is not a finite number"));
        }
        *o = v;
    }
    Ok(out)
}

pub fn parse_pose(s: &str) -> Result<PoseArg, String> {
    numbers::<6>(s, "X,Y,Z,ROLL,PITCH,YAW")
        .and_then(within_model_limit)
        .map(PoseArg)
}

/// Poses and bounds beyond the model's coordinate limit would only reach
/// the queries as overflow (see [`MAX_COORDINATE`]).
fn within_model_limit<const N: usize>(v: [f64; N]) -> Result<[f64; N], String> {
    match v.iter().find(|x| !within_limit(**x)) {
        Some(x) => Err(format!(
            "{} is beyond the model's limit of {} (metres or radians)",
            show(*x),
            show(MAX_COORDINATE)
        )),
        None => Ok(v),
    }
}

/// `extracted` or a pose.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum GoalArg {
    Extracted,
    Pose(PoseArg),
}

pub fn parse_goal(s: &str) -> Result<GoalArg, String> {
    if s.trim() == "extracted" {
        Ok(GoalArg::Extracted)
    } else {
        parse_pose(s).map(GoalArg::Pose)
    }
}

/// XMIN,YMIN,ZMIN,XMAX,YMAX,ZMAX
pub fn parse_bounds(s: &str) -> Result<(Vector3<f64>, Vector3<f64>), String> {
    let v = within_model_limit(numbers::<6>(s, "XMIN,YMIN,ZMIN,XMAX,YMAX,ZMAX")?)?;
    Ok((
        Vector3::new(v[0], v[1], v[2]),
        Vector3::new(v[3], v[4], v[5]),
    ))
}

/// POSITION[,ANGLE]
pub fn parse_tolerance(s: &str) -> Result<(f64, Option<f64>), String> {
    let parts: Vec<&str> = s.split(',').collect();
    match parts.len() {
        1 => numbers::<1>(s, "POSITION").map(|v| (v[0], None)),
        2 => numbers::<2>(s, "POSITION,ANGLE").map(|v| (v[0], Some(v[1]))),
        n => Err(format!(
            "expected POSITION or POSITION,ANGLE, got {n} values"
        )),
    }
}

pub fn parse_positive(s: &str) -> Result<f64, String> {
    let v: f64 = s
        .trim()
        .parse()
        .map_err(|_| format!("'{s}' is not a number"))?;
    if v.is_finite() && v > 0.0 {
        Ok(v)
    } else {
        Err(format!("'{s}' must be a positive finite number"))
    }
}

/// A positive duration a `std::time::Duration` can hold (up to ~5.8e11
/// years; beyond it the conversion would panic).
pub fn parse_seconds(s: &str) -> Result<f64, String> {
    let v = parse_positive(s)?;
    std::time::Duration::try_from_secs_f64(v)
        .map(|_| v)
        .map_err(|_| format!("'{s}' seconds is too long a duration"))
}

pub fn parse_fraction(s: &str) -> Result<f64, String> {
    let v: f64 = s
        .trim()
        .parse()
        .map_err(|_| format!("'{s}' is not a number"))?;
    if (0.0..=1.0).contains(&v) {
        Ok(v)
    } else {
        Err(format!("'{s}' must be between 0 and 1"))
    }
}

pub fn parse_non_negative(s: &str) -> Result<f64, String> {
    let v: f64 = s
        .trim()
        .parse()
        .map_err(|_| format!("'{s}' is not a number"))?;
    if v.is_finite() && v >= 0.0 {
        Ok(v)
    } else {
        Err(format!("'{s}' must be a non-negative finite number"))
    }
}

/// NAME=VALUE
pub fn parse_joint(s: &str) -> Result<(String, f64), String> {
    let (name, value) = s
        .split_once('=')
        .ok_or_else(|| format!("expected NAME=VALUE, got '{s}'"))?;
    let v: f64 = value
        .trim()
        .parse()
        .map_err(|_| format!("'{value}' is not a number"))?;
    if !v.is_finite() {
        return Err(format!("'{value}' is not a finite number"));
    }
    Ok((name.trim().to_string(), v))
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum EdgesArg {
    /// Proven collision-free (clearance-certified intervals).
    Certified,
    /// States checked at most --resolution apart.
    Discrete,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum ViewArg {
    Iso,
    Yz,
    Xy,
}

/// The model flags shared by every command.
#[derive(Debug, Args, Clone)]
pub struct ModelArgs {
    /// Robot URDF (the part that moves).
    #[arg(long, value_name = "FILE")]
    pub robot: PathBuf,
    /// World URDF (the static obstacles), used at its home configuration.
    #[arg(long, value_name = "FILE")]
    pub world: PathBuf,
    /// Robot joint value (repeatable); other joints at home (0, clamped).
    #[arg(long = "joint", value_name = "NAME=VALUE", value_parser = parse_joint, allow_hyphen_values = true)]
    pub joints: Vec<(String, f64)>,
}

/// Search flags shared by planning and the benchmark.
#[derive(Debug, Args, Clone)]
pub struct SearchArgs {
    /// Planner.
    #[arg(long, value_enum, default_value = "rrt-connect")]
    pub planner: PlannerKind,
    /// Start: root-link pose X,Y,Z,ROLL,PITCH,YAW [default: 0,0,0,0,0,0, as modelled].
    #[arg(long, value_name = "POSE", value_parser = parse_pose, allow_hyphen_values = true)]
    pub start: Option<PoseArg>,
    /// Goal: `extracted` (the part's box clear of the world's box grown by
    /// --goal-margin) or a root-link pose X,Y,Z,ROLL,PITCH,YAW.
    #[arg(long, value_name = "extracted|POSE", value_parser = parse_goal, allow_hyphen_values = true)]
    pub goal: Option<GoalArg>,
    /// Growth of the world's box for the `extracted` goal (metres) [default: 0.01].
    #[arg(long, value_name = "METRES", value_parser = parse_non_negative, allow_negative_numbers = true)]
    pub goal_margin: Option<f64>,
    /// Pose-goal tolerance: POSITION (metres) [,ANGLE (radians)] [default: 0.001,0.01].
    #[arg(long, value_name = "POS[,ANG]", value_parser = parse_tolerance, allow_negative_numbers = true)]
    pub goal_tolerance: Option<(f64, Option<f64>)>,
    /// Bounds of the part's centre XMIN,YMIN,ZMIN,XMAX,YMAX,ZMAX [default:
    /// the world's box grown by the part's largest dimension].
    #[arg(long, value_name = "BOX", value_parser = parse_bounds, allow_hyphen_values = true)]
    pub bounds: Option<(Vector3<f64>, Vector3<f64>)>,
    /// Free degrees of freedom, any of x,y,z,roll,pitch,yaw; the others stay
    /// at the start's values.
    #[arg(long, value_name = "LIST", default_value = "x,y,z,roll,pitch,yaw")]
    pub dof: Dof,
    /// Longest extension step, in the state-space metric (metres) [default:
    /// 0.2 for rrt-connect, 0.4 for rrt].
    #[arg(long, value_name = "METRES", value_parser = parse_positive, allow_negative_numbers = true)]
    pub range: Option<f64>,
    /// Probability of steering towards the goal (rrt).
    #[arg(long, value_name = "P", default_value = "0.05", value_parser = parse_fraction, allow_negative_numbers = true)]
    pub goal_bias: f64,
    /// Time limit of one plan (seconds).
    #[arg(long, value_name = "SECONDS", default_value = "10", value_parser = parse_seconds, allow_negative_numbers = true)]
    pub time_limit: f64,
    /// Iteration limit of one plan.
    #[arg(long, value_name = "N", allow_negative_numbers = true)]
    pub max_iterations: Option<u64>,
    /// Edge validation.
    #[arg(long, value_enum, default_value = "certified")]
    pub edges: EdgesArg,
    /// Discrete edges: largest point displacement between checked states (metres) [default: 0.001].
    #[arg(long, value_name = "METRES", value_parser = parse_positive, allow_negative_numbers = true)]
    pub resolution: Option<f64>,
    /// Certified edges: clearance every state keeps (metres) [default: 0.0001].
    #[arg(long, value_name = "METRES", value_parser = parse_positive, allow_negative_numbers = true)]
    pub floor: Option<f64>,
    /// Skip path shortcutting.
    #[arg(long)]
    pub no_simplify: bool,
    /// Random shortcut attempts.
    #[arg(
        long,
        value_name = "N",
        default_value = "200",
        allow_negative_numbers = true
    )]
    pub shortcuts: usize,
}

#[derive(Debug, Args)]
pub struct PlanArgs {
    /// Robot URDF (the part that moves).
    #[arg(long, value_name = "FILE")]
    pub robot: Option<PathBuf>,
    /// World URDF (the static obstacles), used at its home configuration.
    #[arg(long, value_name = "FILE")]
    pub world: Option<PathBuf>,
    /// Robot joint value (repeatable); other joints at home (0, clamped).
    #[arg(long = "joint", value_name = "NAME=VALUE", value_parser = parse_joint, allow_hyphen_values = true)]
    pub joints: Vec<(String, f64)>,
    #[command(flatten)]
    pub search: SearchArgs,
    /// Seed of every random choice [default: chosen and printed].
    #[arg(long, value_name = "N", allow_negative_numbers = true)]
    pub seed: Option<u64>,
    /// Write the path as CSV (x,y,z,qx,qy,qz,qw per row; root-link poses).
    #[arg(long, value_name = "FILE.csv")]
    pub path: Option<PathBuf>,
    /// Largest point displacement between rows of --path (metres).
    #[arg(long, value_name = "METRES", default_value = "0.001", value_parser = parse_positive, allow_negative_numbers = true)]
    pub path_resolution: f64,
    /// Write the search tree(s) as CSV (id,parent,tree,x,y,z,qx,qy,qz,qw).
    #[arg(long, value_name = "FILE.csv")]
    pub tree: Option<PathBuf>,
    /// Write figures tree_iso, tree_yz, path_iso, path_yz (PNG and SVG) into DIR.
    #[arg(long, value_name = "DIR")]
    pub plot: Option<PathBuf>,
    /// Write an animated GIF of the part moving along the path.
    #[arg(long, value_name = "FILE.gif")]
    pub animate: Option<PathBuf>,
    /// Camera of --animate.
    #[arg(long, value_enum, default_value = "iso")]
    pub animate_view: ViewArg,
    /// Frames of --animate (60-150).
    #[arg(long, value_name = "N", default_value = "90", value_parser = clap::value_parser!(u32).range(60..=150), allow_negative_numbers = true)]
    pub animate_frames: u32,
    /// Write a binary glTF 2.0 scene with the path as an animation.
    #[arg(long, value_name = "FILE.glb")]
    pub gltf: Option<PathBuf>,
    /// Print the summary as one JSON object.
    #[arg(long)]
    pub json: bool,
    /// No progress output on stderr.
    #[arg(long)]
    pub quiet: bool,
}

#[derive(Debug, Args)]
pub struct FkArgs {
    /// Robot URDF.
    #[arg(long, value_name = "FILE")]
    pub robot: PathBuf,
    /// Joint value (repeatable).
    #[arg(long = "joint", value_name = "NAME=VALUE", value_parser = parse_joint, allow_hyphen_values = true)]
    pub joints: Vec<(String, f64)>,
    /// Pose of the root link X,Y,Z,ROLL,PITCH,YAW.
    #[arg(long, value_name = "POSE", value_parser = parse_pose, allow_hyphen_values = true, default_value = "0,0,0,0,0,0")]
    pub base: PoseArg,
}

#[derive(Debug, Args)]
pub struct CheckArgs {
    #[command(flatten)]
    pub model: ModelArgs,
    /// Pose of the robot's root link X,Y,Z,ROLL,PITCH,YAW.
    #[arg(long, value_name = "POSE", value_parser = parse_pose, allow_hyphen_values = true, default_value = "0,0,0,0,0,0")]
    pub pose: PoseArg,
}

#[derive(Debug, Args)]
pub struct BenchArgs {
    #[command(flatten)]
    pub model: ModelArgs,
    #[command(flatten)]
    pub search: SearchArgs,
    /// Seeded runs per planner and goal (seeds 1..=N).
    #[arg(
        long,
        value_name = "N",
        default_value = "50",
        allow_negative_numbers = true
    )]
    pub runs: u64,
    /// Planners to compare (repeatable) [default: rrt-connect and rrt].
    #[arg(long = "bench-planner", value_enum, value_name = "PLANNER")]
    pub planners: Vec<PlannerKind>,
    /// Goals to bench (repeatable), `extracted` or a pose [default:
    /// extracted and the SM-465 reference pose 0,-0.160,0.370,0,0,0].
    #[arg(long = "bench-goal", value_name = "extracted|POSE", value_parser = parse_goal, allow_hyphen_values = true)]
    pub goals: Vec<GoalArg>,
    /// Also write the per-run results as CSV.
    #[arg(long, value_name = "FILE.csv")]
    pub csv: Option<PathBuf>,
}
