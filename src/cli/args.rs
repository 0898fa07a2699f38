//! Command-line flags (clap derive) and their value parsers.

use std::path::PathBuf;

use clap::{Args, Parser, Subcommand, ValueEnum};
use nalgebra::{Isometry3, Vector3};

use rrt_planner::geometry::{MAX_COORDINATE, show, within_limit};
use rrt_planner::math::pose_from_xyz_rpy;
use rrt_planner::problem::Dof;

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
    ///
    /// Table columns (medians over the runs): plan ms is the search, total
    /// ms the run after loading (search, post-processing, certification,
    /// resampling), post ms the part after the search, load ms reading the
    /// problem file and models and setting the problem up, and whole ms
    /// what one `rrt-planner --problem FILE --path FILE.csv` waits for short
    /// of starting the process: load + total + writing the path CSV. The
    /// CSV has each run's planning_s, post_s and total_s, then
    /// load_s, write_s and whole_s, then the winning search (from 1),
    /// whether it was the search mix's varied one, and the local trees it
    /// rooted and grafted.
    Bench(Box<BenchArgs>),
    /// Certify a path file (x,y,z,qx,qy,qz,qw rows) as the planner certifies its edges.
    Verify(Box<VerifyArgs>),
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

/// A registered planner's name.
pub fn parse_planner(s: &str) -> Result<String, String> {
    let names: Vec<&str> = rrt_planner::planner::registry()
        .iter()
        .map(|e| e.name)
        .collect();
    if names.contains(&s) {
        Ok(s.to_string())
    } else {
        Err(format!(
            "unknown planner '{s}' (planners: {})",
            names.join(", ")
        ))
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
pub enum SearchMixArg {
    /// Every second search also roots local trees in narrow passages.
    Varied,
    /// Every search with the flags given.
    Alike,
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
    /// Directory searched for `package://NAME/...` mesh URIs (repeatable),
    /// before ROS_PACKAGE_PATH and AMENT_PREFIX_PATH: DIR/NAME, or DIR
    /// itself when its package.xml is named NAME.
    #[arg(long = "package-path", value_name = "DIR")]
    pub package_paths: Vec<PathBuf>,
}

/// The models of planning, `bench` and `verify`, each file given by a flag
/// or by a problem file.
#[derive(Debug, Args, Clone)]
pub struct ModelFiles {
    /// Robot URDF (the part that moves) [default: the --problem file's].
    #[arg(long, value_name = "FILE")]
    pub robot: Option<PathBuf>,
    /// World URDF (the static obstacles), used at its home configuration
    /// [default: the --problem file's].
    #[arg(long, value_name = "FILE")]
    pub world: Option<PathBuf>,
    /// Robot joint value (repeatable); other joints at home (0, clamped).
    #[arg(long = "joint", value_name = "NAME=VALUE", value_parser = parse_joint, allow_hyphen_values = true)]
    pub joints: Vec<(String, f64)>,
    /// Directory searched for `package://NAME/...` mesh URIs (repeatable),
    /// before ROS_PACKAGE_PATH and AMENT_PREFIX_PATH: DIR/NAME, or DIR
    /// itself when its package.xml is named NAME.
    #[arg(long = "package-path", value_name = "DIR")]
    pub package_paths: Vec<PathBuf>,
}

/// Search flags shared by planning and the benchmark.
#[derive(Debug, Args, Clone)]
pub struct SearchArgs {
    /// Planner: rrt-connect (bidirectional, the default) or rrt (single
    /// tree with goal bias).
    #[arg(long, value_name = "PLANNER", value_parser = parse_planner)]
    pub planner: Option<String>,
    /// Start: root-link pose X,Y,Z,ROLL,PITCH,YAW [default: 0,0,0,0,0,0, as modelled].
    #[arg(long, value_name = "POSE", value_parser = parse_pose, allow_hyphen_values = true)]
    pub start: Option<PoseArg>,
    /// Goal: `extracted` (the part's box clear of the world's box grown by
    /// --goal-margin) or a root-link pose X,Y,Z,ROLL,PITCH,YAW.
    #[arg(long, value_name = "extracted|POSE", value_parser = parse_goal, allow_hyphen_values = true)]
    pub goal: Option<GoalArg>,
    /// Growth of the world's box for the `extracted` goal (metres) [default:
    /// 0.026 × the part's radius, 1 cm for the SM-465].
    #[arg(long, value_name = "METRES", value_parser = parse_non_negative, allow_negative_numbers = true)]
    pub goal_margin: Option<f64>,
    /// Pose-goal tolerance: POSITION (metres) [,ANGLE (radians)] [default:
    /// 0.0026 × the part's radius (1 mm for the SM-465), 0.01 rad].
    #[arg(long, value_name = "POS[,ANG]", value_parser = parse_tolerance, allow_negative_numbers = true)]
    pub goal_tolerance: Option<(f64, Option<f64>)>,
    /// Bounds of the part's centre XMIN,YMIN,ZMIN,XMAX,YMAX,ZMAX [default:
    /// the world's box grown by the part's largest dimension, with the part
    /// at the start and a goal pose when they would fall outside].
    #[arg(long, value_name = "BOX", value_parser = parse_bounds, allow_hyphen_values = true)]
    pub bounds: Option<(Vector3<f64>, Vector3<f64>)>,
    /// Free degrees of freedom, any of x,y,z,roll,pitch,yaw; the others stay
    /// at the start's values.
    /// [default: x,y,z,roll,pitch,yaw]
    #[arg(long, value_name = "LIST")]
    pub dof: Option<Dof>,
    /// Longest extension step, in the state-space metric (metres) [default:
    /// 4.5% (rrt-connect) or 9% (rrt) of the space's extent: its bounds'
    /// diagonal plus π × the part's radius; 0.2 m and 0.4 m for the SM-465].
    #[arg(long, value_name = "METRES", value_parser = parse_positive, allow_negative_numbers = true)]
    pub range: Option<f64>,
    /// Probability of steering towards the goal (rrt only) [default: 0.05].
    #[arg(long, value_name = "P", value_parser = parse_fraction, allow_negative_numbers = true)]
    pub goal_bias: Option<f64>,
    /// Share of the random targets whose orientation is the growing tree's
    /// root's (the start's, or a goal root's) turned about one axis of its
    /// own frame or of the world's, by a random angle: for parts that must
    /// stay upright or turn about one axis through a narrow passage (a
    /// piano through doors) [default: 0, uniform orientations].
    #[arg(long, value_name = "P", value_parser = parse_fraction, allow_negative_numbers = true)]
    pub axis_samples: Option<f64>,
    /// Share of the random targets drawn by the bridge test: the free
    /// midpoint of two nearby states that both collide, so the targets
    /// fall in the gaps between obstacles, where narrow passages are (a
    /// few boolean checks each; a uniform target after 32 misses). The
    /// two ends are at most four --range steps apart. For short gaps
    /// uniform targets rarely hit (a slot in a wall); it and
    /// --axis-samples sum to at most 1 [default: 0].
    #[arg(long, value_name = "P", value_parser = parse_fraction, allow_negative_numbers = true)]
    pub bridge_samples: Option<f64>,
    /// Share of the rounds (rrt-connect) that seek a bridge-test state to
    /// root a local tree at: up to 8 such trees grow from inside the gaps
    /// between obstacles, one per round, and each tries to CONNECT to the
    /// start and goal trees; the first it meets takes its nodes over
    /// (then reaches into the gap) and the other tries to CONNECT to it.
    /// For a part through a tight gate (a cube through a window, a twisted
    /// part through a slot), which is easy to leave and hard to enter. The
    /// default search mix (--search-mix) runs every second search with 0.3
    /// [default: 0, no local trees].
    #[arg(long, value_name = "P", value_parser = parse_fraction, allow_negative_numbers = true)]
    pub bridge_trees: Option<f64>,
    /// Share of --bridge-trees' bridge tests whose first state is turned so
    /// that one of the part's frames (its root's, its shapes', a mesh's
    /// principal axes) lies square on a frame of an obstacle next to it:
    /// for a part that passes an opening only face-on (a cube through a
    /// window little wider than itself); wasted where the passing turn is
    /// not square (a twisted part through a slot). Needs --bridge-trees
    /// [default: 0].
    #[arg(long, value_name = "P", value_parser = parse_fraction, allow_negative_numbers = true)]
    pub square_bridges: Option<f64>,
    /// Time limit of one run (seconds): the search stops there, and
    /// post-processing gets what is left, at least a tenth of it
    /// [default: 10]
    #[arg(long, value_name = "SECONDS", value_parser = parse_positive, allow_negative_numbers = true)]
    pub time_limit: Option<f64>,
    /// Iteration limit of one plan (of each search).
    #[arg(long, value_name = "N", allow_negative_numbers = true)]
    pub max_iterations: Option<u64>,
    /// Independent searches per run, on as many threads as the machine
    /// has (1 to 64); the one that solves with the fewest queries wins,
    /// so the same seed gives the same path on any machine [default: 2].
    #[arg(long, value_name = "N", allow_negative_numbers = true)]
    pub searches: Option<usize>,
    /// How the searches differ: `varied` (every second search also roots
    /// local trees in narrow passages after 256 rounds, unless
    /// --axis-samples, --bridge-samples, --bridge-trees or
    /// --square-bridges is given; rrt-connect only) or `alike` (all with
    /// the flags given) [default: varied].
    #[arg(long, value_enum)]
    pub search_mix: Option<SearchMixArg>,
    /// Most searches running at a time: with fewer than --searches, they
    /// take turns every 1024 queries, so each advances within a time
    /// limit (the result is the same for any number) [default: one per
    /// core].
    #[arg(long, value_name = "N", allow_negative_numbers = true)]
    pub threads: Option<usize>,
    /// Edge validation [default: certified].
    #[arg(long, value_enum)]
    pub edges: Option<EdgesArg>,
    /// Discrete edges: largest point displacement between checked states
    /// (metres) [default: 0.0026 × the part's radius, 1 mm for the SM-465].
    #[arg(long, value_name = "METRES", value_parser = parse_positive, allow_negative_numbers = true)]
    pub resolution: Option<f64>,
    /// Certified edges: clearance every state keeps (metres); must be at
    /// most half the start's clearance [default: 0.00026 × the part's
    /// radius, 0.1 mm for the SM-465; a quarter of the start's clearance
    /// when the start is closer than twice that, with a warning].
    #[arg(long, value_name = "METRES", value_parser = parse_non_negative, allow_negative_numbers = true)]
    pub floor: Option<f64>,
    /// Skip path shortcutting.
    #[arg(long)]
    pub no_simplify: bool,
    /// Random shortcut attempts [default: 200].
    #[arg(long, value_name = "N", allow_negative_numbers = true)]
    pub shortcuts: Option<usize>,
    /// Prefer paths that keep at least this clearance (metres) where the
    /// geometry allows; the summary says where it could not [default: only
    /// the certified floor].
    #[arg(long, value_name = "METRES", value_parser = parse_positive, allow_negative_numbers = true)]
    pub clearance: Option<f64>,
    /// Keep improving the path's length for this many seconds after the
    /// first solution (within --time-limit); the summary gives the cost
    /// before and after.
    #[arg(long, value_name = "SECONDS", value_parser = parse_positive, allow_negative_numbers = true)]
    pub optimize: Option<f64>,
    /// A problem file (TOML: robot, world, start, goal, bounds, planner
    /// settings; see the README); flags given as well override it. `bench`
    /// takes several (a suite).
    #[arg(long = "problem", value_name = "FILE.toml")]
    pub problems: Vec<PathBuf>,
}

#[derive(Debug, Args)]
pub struct PlanArgs {
    #[command(flatten)]
    pub files: ModelFiles,
    #[command(flatten)]
    pub search: SearchArgs,
    /// Seed of every random choice [default: chosen and printed].
    #[arg(long, value_name = "N", allow_negative_numbers = true)]
    pub seed: Option<u64>,
    /// Write the path as CSV (x,y,z,qx,qy,qz,qw per row; root-link poses).
    #[arg(long, value_name = "FILE.csv")]
    pub path: Option<PathBuf>,
    /// Largest point displacement between rows of --path (metres) [default:
    /// 0.0026 × the part's radius, 1 mm for the SM-465].
    #[arg(long, value_name = "METRES", value_parser = parse_positive, allow_negative_numbers = true)]
    pub path_resolution: Option<f64>,
    /// Write --path even when the final path could not be certified (it is
    /// then reported as not verified, exit code 1).
    #[arg(long)]
    pub write_unverified: bool,
    /// Write the search tree(s) as CSV (id,parent,tree,x,y,z,qx,qy,qz,qw).
    #[arg(long, value_name = "FILE.csv")]
    pub tree: Option<PathBuf>,
    /// Write figures tree_iso, tree_yz, path_iso, path_yz (PNG and SVG) into DIR.
    #[arg(long, value_name = "DIR")]
    pub plot: Option<PathBuf>,
    /// Write an animated GIF of the part moving along the path.
    #[arg(long, value_name = "FILE.gif")]
    pub animate: Option<PathBuf>,
    /// Camera of --animate [default: iso].
    #[arg(long, value_enum, value_name = "VIEW")]
    pub animate_view: Option<ViewArg>,
    /// Frames of --animate (60-150) [default: 90].
    #[arg(long, value_name = "N", value_parser = clap::value_parser!(u32).range(60..=150), allow_negative_numbers = true)]
    pub animate_frames: Option<u32>,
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
    pub files: ModelFiles,
    #[command(flatten)]
    pub search: SearchArgs,
    /// Seeded runs per planner and goal (seeds --first-seed onwards, 1..=N
    /// by default); run with seed N is the plan `--seed N` gives.
    #[arg(long, value_name = "N", default_value = "50", value_parser = clap::value_parser!(u64).range(1..), allow_negative_numbers = true)]
    pub runs: u64,
    /// Seed of the first run (so a long benchmark can be split, or extended
    /// with new seeds) [default: 1].
    #[arg(
        long,
        value_name = "SEED",
        default_value = "1",
        allow_negative_numbers = true
    )]
    pub first_seed: u64,
    /// More planners to compare (repeatable), besides --planner [default:
    /// every planner].
    #[arg(long = "bench-planner", value_name = "PLANNER", value_parser = parse_planner)]
    pub planners: Vec<String>,
    /// More goals to bench (repeatable), besides --goal, `extracted` or a
    /// pose [default: the problem's own goal, `extracted`].
    #[arg(long = "bench-goal", value_name = "extracted|POSE", value_parser = parse_goal, allow_hyphen_values = true)]
    pub goals: Vec<GoalArg>,
    /// Also write the per-run results as CSV.
    #[arg(long, value_name = "FILE.csv")]
    pub csv: Option<PathBuf>,
}

impl PlanArgs {
    /// Whether an option of --animate was given.
    pub fn animate_frames_given(&self) -> bool {
        self.animate_frames.is_some() || self.animate_view.is_some()
    }

    /// Frames of the animation.
    pub fn frames(&self) -> u32 {
        self.animate_frames.unwrap_or(90)
    }

    /// Camera of the animation.
    pub fn view(&self) -> ViewArg {
        self.animate_view.unwrap_or(ViewArg::Iso)
    }
}

#[derive(Debug, Args)]
pub struct VerifyArgs {
    #[command(flatten)]
    pub files: ModelFiles,
    /// A problem file: its models, joints, bounds, dof and floor, and its
    /// start and goal, which are then checked (flags given as well
    /// override it).
    #[arg(long, value_name = "FILE.toml")]
    pub problem: Option<PathBuf>,
    /// The path file: one root-link world pose per row, header
    /// x,y,z,qx,qy,qz,qw (any order; roll,pitch,yaw for the rotation, other
    /// columns and separators, and OMPL's headerless printAsMatrix rows are
    /// read too: see the README's "The path file").
    #[arg(long, value_name = "FILE.csv")]
    pub path: PathBuf,
    /// Start: root-link pose X,Y,Z,ROLL,PITCH,YAW row 0 must be (checked
    /// when given here or by --problem; the problem is built from it,
    /// default as modelled).
    #[arg(long, value_name = "POSE", value_parser = parse_pose, allow_hyphen_values = true)]
    pub start: Option<PoseArg>,
    /// Goal the last row must be in: `extracted` or a root-link pose
    /// (checked when given here or by --problem).
    #[arg(long, value_name = "extracted|POSE", value_parser = parse_goal, allow_hyphen_values = true)]
    pub goal: Option<GoalArg>,
    /// Growth of the world's box for the `extracted` goal (metres) [default:
    /// as when planning].
    #[arg(long, value_name = "METRES", value_parser = parse_non_negative, allow_negative_numbers = true)]
    pub goal_margin: Option<f64>,
    /// Pose-goal tolerance: POSITION (metres) [,ANGLE (radians)] [default:
    /// as when planning].
    #[arg(long, value_name = "POS[,ANG]", value_parser = parse_tolerance, allow_negative_numbers = true)]
    pub goal_tolerance: Option<(f64, Option<f64>)>,
    /// Bounds every row's centre must keep XMIN,YMIN,ZMIN,XMAX,YMAX,ZMAX
    /// [default: none; the planning default grown to hold every row].
    #[arg(long, value_name = "BOX", value_parser = parse_bounds, allow_hyphen_values = true)]
    pub bounds: Option<(Vector3<f64>, Vector3<f64>)>,
    /// Free degrees of freedom (decides the interpolation: slerp, or Euler
    /// angles when a rotation is locked) [default: x,y,z,roll,pitch,yaw,
    /// or the --problem file's].
    #[arg(long, value_name = "LIST")]
    pub dof: Option<Dof>,
    /// Clearance every state of every motion must keep (metres) [default:
    /// the --problem file's, else 0.00026 × the part's radius, 0.1 mm for
    /// the SM-465].
    #[arg(long, value_name = "METRES", value_parser = parse_non_negative, allow_negative_numbers = true)]
    pub floor: Option<f64>,
    /// Print the report as one JSON object.
    #[arg(long)]
    pub json: bool,
}
