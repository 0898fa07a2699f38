//! Problem files: one TOML file names the robot and world URDFs (relative
//! to the file), package paths, start, goal, bounds, free degrees of
//! freedom and planner settings. Every field but `robot` and `world` is
//! optional; what a file leaves out takes the library's default, and the
//! command line overrides what it gives. The format is documented in the
//! README ("Problem files").

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

use nalgebra::Vector3;
use serde::Deserialize;
use thiserror::Error;

use crate::math::pose_from_xyz_rpy;
use crate::planner::Params;
use crate::problem::Dof;
use crate::setup::{Edges, GoalChoice, Options};

/// A problem file, its paths made absolute (relative to the file).
#[derive(Debug, Clone, PartialEq)]
pub struct ProblemFile {
    /// Where it was read from.
    pub source: PathBuf,
    /// The problem's name: the file's `name`, else the file name without
    /// extension.
    pub name: String,
    /// Free text describing the problem, for reports.
    pub description: Option<String>,
    /// The robot (moving part) URDF, joined to the problem file's directory
    /// when the file gives a relative path.
    pub robot: PathBuf,
    /// The world (obstacles) URDF.
    pub world: PathBuf,
    /// Directories searched first for `package://` meshes, in order.
    pub package_paths: Vec<PathBuf>,
    /// Joint values of the robot (radians, or metres for prismatic joints),
    /// by joint name, sorted by name; the robot is rigid at them.
    pub joints: Vec<(String, f64)>,
    /// X,Y,Z,ROLL,PITCH,YAW of the robot's root link.
    pub start: Option<[f64; 6]>,
    /// `None`: extracted.
    pub goal_pose: Option<[f64; 6]>,
    /// Growth of the world's box for the extracted goal, in metres.
    pub goal_margin: Option<f64>,
    /// Pose goal tolerances: position in metres and, optionally, angle in
    /// radians.
    pub goal_tolerance: Option<(f64, Option<f64>)>,
    /// Bounds of the part's centre, (minimum, maximum) in the world frame,
    /// metres.
    pub bounds: Option<(Vector3<f64>, Vector3<f64>)>,
    /// The free coordinates.
    pub dof: Option<Dof>,
    /// A registered planner name (see [`crate::planner::registry`]).
    pub planner: Option<String>,
    /// Planner settings: `range` (state-space metric), `goal-bias`,
    /// `axis-samples`, `bridge-samples`, `bridge-trees` and
    /// `square-bridges` (probabilities) when the file gives them.
    pub planner_params: Params,
    /// `Some(true)`: certified, `Some(false)`: discrete.
    pub certified: Option<bool>,
    /// Clearance floor of certified edges, in metres.
    pub floor: Option<f64>,
    /// Resolution of discrete edges, in metres.
    pub resolution: Option<f64>,
    /// Budget of the whole run, in seconds.
    pub time_limit: Option<f64>,
    /// Most search iterations.
    pub max_iterations: Option<u64>,
    /// Random shortcut attempts (0: no post-processing).
    pub shortcuts: Option<usize>,
}

/// What is wrong with a problem file; each names the file.
#[derive(Debug, Error)]
pub enum ProblemFileError {
    /// The file could not be read.
    #[error("{}: cannot read: {source}", path.display())]
    Read {
        /// The problem file.
        path: PathBuf,
        /// The underlying error.
        source: std::io::Error,
    },
    /// The file is not valid TOML or has an unknown key or a value of the
    /// wrong type.
    #[error("{}: {message}", path.display())]
    Parse {
        /// The problem file.
        path: PathBuf,
        /// What is wrong, with the line and the text written there.
        message: String,
    },
    /// A field parsed but its value is unusable (e.g. not finite, an unknown
    /// `edges` mode, an unset environment variable in a path).
    #[error("{}: `{field}`: {message}", path.display())]
    Field {
        /// The problem file.
        path: PathBuf,
        /// The field, as written in the file.
        field: &'static str,
        /// What is wrong with its value.
        message: String,
    },
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct Raw {
    name: Option<String>,
    description: Option<String>,
    robot: PathBuf,
    world: PathBuf,
    #[serde(default)]
    package_paths: Vec<PathBuf>,
    #[serde(default)]
    joints: BTreeMap<String, f64>,
    start: Option<[f64; 6]>,
    goal: Option<RawGoal>,
    goal_margin: Option<f64>,
    goal_tolerance: Option<Vec<f64>>,
    bounds: Option<[f64; 6]>,
    dof: Option<String>,
    planner: Option<String>,
    range: Option<f64>,
    goal_bias: Option<f64>,
    axis_samples: Option<f64>,
    bridge_samples: Option<f64>,
    bridge_trees: Option<f64>,
    square_bridges: Option<f64>,
    edges: Option<String>,
    floor: Option<f64>,
    resolution: Option<f64>,
    time_limit: Option<f64>,
    max_iterations: Option<u64>,
    shortcuts: Option<usize>,
}

#[derive(Debug, Deserialize)]
#[serde(untagged)]
enum RawGoal {
    Name(String),
    Pose([f64; 6]),
}

impl ProblemFile {
    /// Reads and parses the problem file at `path`; relative paths in it
    /// resolve against its directory and `${VAR}` in them is replaced by the
    /// environment variable's value.
    pub fn read(path: &Path) -> Result<ProblemFile, ProblemFileError> {
        let text = std::fs::read_to_string(path).map_err(|source| ProblemFileError::Read {
            path: path.to_path_buf(),
            source,
        })?;
        Self::parse(&text, path)
    }

    /// Parses `text` as if read from `path` (relative paths resolve
    /// against its directory).
    pub fn parse(text: &str, path: &Path) -> Result<ProblemFile, ProblemFileError> {
        let raw: Raw = toml::from_str(text).map_err(|e| {
            // toml's own text spans several lines with a source excerpt:
            // keep its message, and say where, with the key written there.
            let at = e.span().map(|span| {
                let line = text[..span.start.min(text.len())].matches('\n').count();
                let source = text.lines().nth(line).unwrap_or("").trim();
                format!("line {}: `{source}`: ", line + 1)
            });
            ProblemFileError::Parse {
                path: path.to_path_buf(),
                message: format!(
                    "{}{}",
                    at.unwrap_or_default(),
                    e.message().trim().replace('\n', " ")
                ),
            }
        })?;
        let field = |field, message: String| ProblemFileError::Field {
            path: path.to_path_buf(),
            field,
            message,
        };
        let dir = path.parent().unwrap_or(Path::new(""));
        let near = |name: &'static str, p: &Path| -> Result<PathBuf, ProblemFileError> {
            let p = expand_env(p).map_err(|var| {
                field(
                    name,
                    format!("environment variable {var} is not set (the path names ${{{var}}})"),
                )
            })?;
            Ok(if p.is_absolute() { p } else { dir.join(p) })
        };
        let finite = |name, v: &[f64]| {
            if v.iter().all(|x| x.is_finite()) {
                Ok(())
            } else {
                Err(field(name, "numbers must be finite".into()))
            }
        };
        if let Some(s) = &raw.start {
            finite("start", s)?;
        }
        let goal_pose = match &raw.goal {
            None => None,
            Some(RawGoal::Name(n)) if n == "extracted" => None,
            Some(RawGoal::Name(n)) => {
                return Err(field(
                    "goal",
                    format!("'{n}': use \"extracted\" or [x, y, z, roll, pitch, yaw]"),
                ));
            }
            Some(RawGoal::Pose(p)) => {
                finite("goal", p)?;
                Some(*p)
            }
        };
        let goal_tolerance = match raw.goal_tolerance.as_deref() {
            None => None,
            Some([p]) => Some((*p, None)),
            Some([p, a]) => Some((*p, Some(*a))),
            Some(_) => {
                return Err(field(
                    "goal_tolerance",
                    "give [position] or [position, angle]".into(),
                ));
            }
        };
        let bounds = match raw.bounds {
            None => None,
            Some(b) => {
                finite("bounds", &b)?;
                Some((
                    Vector3::new(b[0], b[1], b[2]),
                    Vector3::new(b[3], b[4], b[5]),
                ))
            }
        };
        let dof = match &raw.dof {
            None => None,
            Some(d) => Some(d.parse::<Dof>().map_err(|e| field("dof", e))?),
        };
        let certified = match raw.edges.as_deref() {
            None => None,
            Some("certified") => Some(true),
            Some("discrete") => Some(false),
            Some(other) => {
                return Err(field(
                    "edges",
                    format!("'{other}': use \"certified\" or \"discrete\""),
                ));
            }
        };
        // Settings that would not apply are errors, as on the command line.
        if raw.resolution.is_some() && certified != Some(false) {
            return Err(field(
                "resolution",
                "applies to edges = \"discrete\" only".into(),
            ));
        }
        if raw.floor.is_some() && certified == Some(false) {
            return Err(field("floor", "applies to certified edges only".into()));
        }
        if raw.goal_margin.is_some() && goal_pose.is_some() {
            return Err(field(
                "goal_margin",
                "applies to goal = \"extracted\", not to a goal pose".into(),
            ));
        }
        if goal_tolerance.is_some() && goal_pose.is_none() {
            return Err(field(
                "goal_tolerance",
                "applies to a goal pose, not to goal = \"extracted\"".into(),
            ));
        }
        if raw.goal_bias.is_some() && raw.planner.as_deref().is_some_and(|p| p != "rrt") {
            return Err(field(
                "goal_bias",
                "applies to planner = \"rrt\" only".into(),
            ));
        }
        let mut planner_params = Params::new();
        if let Some(r) = raw.range {
            planner_params.insert("range".into(), r);
        }
        if let Some(b) = raw.goal_bias {
            planner_params.insert("goal-bias".into(), b);
        }
        if let Some(a) = raw.axis_samples {
            planner_params.insert("axis-samples".into(), a);
        }
        if let Some(b) = raw.bridge_samples {
            planner_params.insert("bridge-samples".into(), b);
        }
        if let Some(b) = raw.bridge_trees {
            planner_params.insert("bridge-trees".into(), b);
        }
        if let Some(b) = raw.square_bridges {
            planner_params.insert("square-bridges".into(), b);
        }
        let name = raw.name.unwrap_or_else(|| {
            path.file_stem()
                .map(|s| s.to_string_lossy().into_owned())
                .unwrap_or_default()
        });
        Ok(ProblemFile {
            source: path.to_path_buf(),
            name,
            description: raw.description,
            robot: near("robot", &raw.robot)?,
            world: near("world", &raw.world)?,
            package_paths: raw
                .package_paths
                .iter()
                .map(|p| near("package_paths", p))
                .collect::<Result<_, _>>()?,
            joints: raw.joints.into_iter().collect(),
            start: raw.start,
            goal_pose,
            goal_margin: raw.goal_margin,
            goal_tolerance,
            bounds,
            dof,
            planner: raw.planner,
            planner_params,
            certified,
            floor: raw.floor,
            resolution: raw.resolution,
            time_limit: raw.time_limit,
            max_iterations: raw.max_iterations,
            shortcuts: raw.shortcuts,
        })
    }

    /// The file's options on top of the library's defaults.
    pub fn options(&self) -> Options {
        let d = Options::default();
        let pose = |v: [f64; 6]| pose_from_xyz_rpy([v[0], v[1], v[2]], [v[3], v[4], v[5]]);
        let goal = match self.goal_pose {
            None => GoalChoice::Extracted {
                margin: self.goal_margin,
            },
            Some(p) => GoalChoice::Pose {
                pose: pose(p),
                position: self.goal_tolerance.map(|t| t.0),
                angle: self.goal_tolerance.and_then(|t| t.1),
            },
        };
        let edges = match self.certified {
            Some(false) => Edges::Discrete {
                resolution: self.resolution,
            },
            _ => Edges::Certified { floor: self.floor },
        };
        Options {
            start: self.start.map(pose).unwrap_or(d.start),
            goal,
            bounds: self.bounds,
            dof: self.dof.unwrap_or(d.dof),
            planner: self.planner.clone().unwrap_or(d.planner),
            planner_params: self.planner_params.clone(),
            edges,
            time_limit: self.time_limit.unwrap_or(d.time_limit),
            max_iterations: self.max_iterations,
            shortcuts: self.shortcuts.unwrap_or(d.shortcuts),
            ..d
        }
    }
}

/// Replaces each `${VAR}` in a path with the variable's value (data that
/// lives where a package manager put it, e.g. example-robot-data); the
/// name of the first unset variable otherwise.
fn expand_env(p: &Path) -> Result<PathBuf, String> {
    let text = p.to_string_lossy();
    let mut out = String::new();
    let mut rest = text.as_ref();
    while let Some(i) = rest.find("${") {
        out.push_str(&rest[..i]);
        let Some(j) = rest[i..].find('}') else {
            out.push_str(&rest[i..]);
            rest = "";
            break;
        };
        let var = &rest[i + 2..i + j];
        out.push_str(&std::env::var(var).map_err(|_| var.to_string())?);
        rest = &rest[i + j + 1..];
    }
    out.push_str(rest);
    Ok(PathBuf::from(out))
}
