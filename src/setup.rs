//! One pipeline for every caller (the command line, `bench`, tests,
//! examples), in the spirit of OMPL's `SimpleSetup`: models and options in,
//! a typed [`Solution`] out (load -> problem -> plan -> simplify -> certify
//! -> resample). Every parameter is checked here, not only by the CLI.

use crate::geometry::show;
use std::path::Path;
use std::sync::Arc;
use std::time::{Duration, Instant};

use nalgebra::{Isometry3, Vector3};
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use thiserror::Error;

use crate::collision::RigidPart;
use crate::error::{LoadError, ModelError};
use crate::geometry::Geometry;
use crate::mesh::{MeshLibrary, MeshResolver, TriangleMesh};
use crate::path::{self, PathError, PostOptions, Processed};
use crate::planner::{self, Budget, Context, Outcome, Params, Planner, PlannerError, Stats};
use crate::problem::{Dof, GoalSpec, Problem, ProblemError, ProblemSpec};
use crate::robot::{RigidBodyTree, ShapeSpec};
use crate::space::State;
use crate::validity::{
    CertifiedValidator, Checker, DiscreteValidator, MotionValidator, QueryCounts, ValidityError,
};
use crate::world::World;

/// The loaded robot and world: immutable, shareable across threads.
pub struct Models {
    /// The robot's kinematic tree, as loaded from its URDF.
    pub tree: RigidBodyTree,
    /// The robot as one rigid part: its collision shapes at the configuration
    /// given to [`Models::load`], in the root-link frame.
    pub part: RigidPart,
    /// The static obstacles, placed in the world frame at the world model's
    /// home configuration.
    pub world: World,
    /// The mesh files read so far (pictures reuse them).
    pub meshes: MeshLibrary,
}

/// The cores this process may use.
fn cores() -> usize {
    // Asked once per process: the answer reads the scheduler's affinity and
    // cgroup files, which costs about as much as a small plan.
    static CORES: std::sync::OnceLock<usize> = std::sync::OnceLock::new();
    *CORES.get_or_init(|| std::thread::available_parallelism().map_or(1, |c| c.get()))
}

/// The triangles of a `<mesh>` element, through the library's cache.
pub fn mesh_of(
    meshes: &MeshLibrary,
    source: &Path,
    spec: &ShapeSpec,
    link: &str,
) -> Result<Arc<TriangleMesh>, ModelError> {
    match &spec.geometry {
        Geometry::Mesh { filename, scale } => meshes.mesh_for(source, link, filename, scale),
        _ => Err(ModelError::MeshUnsupported {
            path: source.to_path_buf(),
            link: link.to_string(),
            filename: String::new(),
        }),
    }
}

impl Models {
    /// Loads both URDF files; the robot is one rigid part at `joints` (the
    /// others at their home values). Mesh files are found as
    /// [`MeshResolver::from_env`] says (relative to the URDF, `file://`,
    /// and `package://` through `ROS_PACKAGE_PATH` and `AMENT_PREFIX_PATH`).
    pub fn load(
        robot: &Path,
        world: &Path,
        joints: &[(String, f64)],
    ) -> Result<Models, SetupError> {
        Self::load_with(
            robot,
            world,
            joints,
            MeshLibrary::new(MeshResolver::from_env(Vec::new())),
        )
    }

    /// [`Models::load`] with mesh files found and cached by `meshes` (e.g.
    /// with the user's package paths first).
    pub fn load_with(
        robot: &Path,
        world: &Path,
        joints: &[(String, f64)],
        meshes: MeshLibrary,
    ) -> Result<Models, SetupError> {
        Self::load_on(robot, world, joints, meshes, None)
    }

    /// [`Models::load_with`] on at most `threads` threads (`None`: one per
    /// core, as [`Options::threads`]); with one, the two files are read in
    /// turn.
    pub fn load_on(
        robot: &Path,
        world: &Path,
        joints: &[(String, f64)],
        meshes: MeshLibrary,
        threads: Option<usize>,
    ) -> Result<Models, SetupError> {
        let load_robot = || -> Result<(RigidBodyTree, RigidPart), SetupError> {
            let tree = RigidBodyTree::from_urdf_file(robot).map_err(LoadError::from)?;
            let q = tree.configuration(joints).map_err(SetupError::Joint)?;
            let part = RigidPart::with_meshes(&tree, &q, &mut |spec, link| {
                mesh_of(&meshes, tree.source(), spec, link)
            })
            .map_err(LoadError::from)?;
            Ok((tree, part))
        };
        let load_world = || -> Result<World, SetupError> {
            let wtree = RigidBodyTree::from_urdf_file(world).map_err(LoadError::from)?;
            let source = wtree.source().to_path_buf();
            Ok(World::from_tree_with_meshes(wtree, &mut |spec, link| {
                mesh_of(&meshes, &source, spec, link)
            })?)
        };
        // The two models are read side by side where there is a second core:
        // a mesh's BVH build is most of a mesh problem's load. The robot's
        // error, if any, is the one reported, as when they were read in turn.
        let (robot, world) = if threads.unwrap_or_else(cores) > 1 {
            std::thread::scope(|s| {
                match std::thread::Builder::new().spawn_scoped(s, load_world) {
                    Ok(w) => {
                        let r = load_robot();
                        // A panic while loading is a bug; pass it on.
                        let w = w.join().unwrap_or_else(|e| std::panic::resume_unwind(e));
                        (r, w)
                    }
                    // No thread to be had (a process limit) only means waiting.
                    Err(_) => (load_robot(), load_world()),
                }
            })
        } else {
            (load_robot(), load_world())
        };
        let (tree, part) = robot?;
        Ok(Models {
            tree,
            part,
            world: world?,
            meshes,
        })
    }

    /// A warning for each shape that the part at `pose` puts wholly inside
    /// a closed mesh, or that lies inside a closed mesh of the part: free,
    /// since meshes are surfaces, but usually a mistake (a solid block, a
    /// part in the wrong unit). `subject` names the pose ("the start
    /// pose"). A path whose every motion is certified keeps this the same
    /// all along (it cannot cross a surface), so its first pose decides.
    pub fn enclosure_warnings(&self, pose: &Isometry3<f64>, subject: &str) -> Vec<String> {
        let link = |robot: bool, name: &str| {
            format!("{} link '{name}'", if robot { "robot" } else { "world" })
        };
        self.world
            .enclosures(&self.part, pose)
            .into_iter()
            .map(|(part, world, part_inside)| {
                let (inner, outer) = if part_inside {
                    (link(true, &part), link(false, &world))
                } else {
                    (link(false, &world), link(true, &part))
                };
                format!(
                    "{subject} puts {inner} inside the closed mesh of {outer}: meshes are surfaces here, so that is no collision, but if the mesh is a solid's, the link is inside the solid"
                )
            })
            .collect()
    }

    /// The part's radius about its centre: the length unit every
    /// size-dependent default is a fraction of.
    pub fn scale(&self) -> f64 {
        self.part.radius()
    }
}

/// Which edges to plan with. `None` values default to fractions of the
/// part's radius (see [`crate::validity::FLOOR_PER_RADIUS`]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Edges {
    /// Every edge is proven collision-free: the part keeps at least the
    /// floor's clearance along it.
    Certified {
        /// Clearance in metres every state of a certified edge keeps; `None`:
        /// [`crate::validity::FLOOR_PER_RADIUS`] times the part's radius, or
        /// [`START_CLEARANCE_SHARE`] of the start's clearance when the
        /// start is closer than twice that (a warning says so). Must not
        /// exceed half the start's clearance
        /// ([`SetupError::FloorAboveStart`]).
        floor: Option<f64>,
    },
    /// Edges are sampled at a fixed resolution and each sample checked
    /// (faster, no proof; the final path is still certified with a floor of
    /// 0).
    Discrete {
        /// Largest step in metres (of any point of the part) between checked
        /// samples; `None`: [`crate::validity::RESOLUTION_PER_RADIUS`] times
        /// the part's radius.
        resolution: Option<f64>,
    },
}

/// Goal choice; `None` tolerances scale with the part.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum GoalChoice {
    /// Out of the world's box grown by `margin` metres.
    Extracted {
        /// Metres the world's box is grown by; `None`:
        /// [`crate::problem::GOAL_MARGIN_PER_RADIUS`] times the part's
        /// radius.
        margin: Option<f64>,
    },
    /// A root-link pose, within `position` metres and `angle` radians.
    Pose {
        /// The goal pose of the root link in the world frame.
        pose: Isometry3<f64>,
        /// Largest centre distance in metres; `None`:
        /// [`crate::problem::GOAL_POSITION_TOLERANCE_PER_RADIUS`] times the
        /// part's radius.
        position: Option<f64>,
        /// Largest rotation angle in radians; `None`:
        /// [`crate::problem::DEFAULT_GOAL_ANGLE_TOLERANCE`].
        angle: Option<f64>,
    },
}

/// Everything a run needs besides the models.
#[derive(Debug, Clone)]
pub struct Options {
    /// Start pose of the root link in the world frame (identity: the part as
    /// modelled).
    pub start: Isometry3<f64>,
    /// Where the part should end up.
    pub goal: GoalChoice,
    /// Centre bounds; `None`: the world's box grown by the part's size (with
    /// the part at the start and goal pose when they would fall outside).
    pub bounds: Option<(Vector3<f64>, Vector3<f64>)>,
    /// Which of the six pose coordinates may change; the others stay at the
    /// start's values.
    pub dof: Dof,
    /// A registered planner name (see [`planner::registry`]).
    pub planner: String,
    /// Planner settings by name (e.g. range, goal bias); checked by
    /// [`planner::create`].
    pub planner_params: Params,
    /// How edges are validated while planning.
    pub edges: Edges,
    /// Seconds for the whole run: search and post-processing.
    pub time_limit: f64,
    /// Most search iterations; `None`: only the time limit stops the search.
    pub max_iterations: Option<u64>,
    /// Random shortcut attempts; 0 keeps the raw path (no post-processing).
    pub shortcuts: usize,
    /// Keep at least this clearance (metres) where the geometry allows.
    pub clearance: Option<f64>,
    /// Seconds of anytime improvement after the first solution.
    pub optimize: Option<f64>,
    /// Largest point displacement between rows of the resampled path;
    /// `None`: a fraction of the part's radius.
    pub path_resolution: Option<f64>,
    /// Keep the random samples' centres (for pictures).
    pub record_samples: bool,
    /// Independent searches per run, on as many threads as the machine
    /// has; the one that solved with the fewest queries wins (see
    /// [`planner::race`]), so the path depends on the seed only.
    pub searches: usize,
    /// Whether every second search also roots local trees in narrow
    /// passages (see [`planner::mix`]).
    pub search_mix: planner::mix::SearchMix,
    /// Most searches running at a time (more take turns, every
    /// [`planner::race::TURN_QUERIES`] queries); `None`: one per core.
    /// Never changes the result, only how long it takes.
    pub threads: Option<usize>,
}

impl Default for Options {
    fn default() -> Self {
        Options {
            start: Isometry3::identity(),
            goal: GoalChoice::Extracted { margin: None },
            bounds: None,
            dof: Dof::ALL,
            planner: planner::registry()[0].name.into(),
            planner_params: Params::new(),
            edges: Edges::Certified { floor: None },
            time_limit: DEFAULT_TIME_LIMIT,
            max_iterations: None,
            shortcuts: path::DEFAULT_SHORTCUTS,
            clearance: None,
            optimize: None,
            path_resolution: None,
            record_samples: false,
            searches: DEFAULT_SEARCHES,
            search_mix: planner::mix::SearchMix::default(),
            threads: None,
        }
    }
}

/// Default number of searches per run: one per core of the machines this
/// is built on (two), fixed so that a seed gives the same path anywhere.
pub const DEFAULT_SEARCHES: usize = 2;

/// Default time limit of a run (seconds).
pub const DEFAULT_TIME_LIMIT: f64 = 10.0;
/// Longest time limit accepted (a year): anything longer is a typo.
pub const MAX_TIME_LIMIT: f64 = 3.2e7;
/// Resampled paths longer than this many rows are refused.
pub const MAX_PATH_ROWS: usize = 10_000_000;

/// Post-processing's least share of the time limit: a path found in the
/// limit's last moments still gets this long (the run then overruns the
/// limit by at most this share), instead of going out raw.
pub const POST_TIME_SHARE: f64 = 0.1;
/// Shortest planner range accepted, as a fraction of the search space's
/// extent: a shorter step would need more than ten million steps to cross
/// the space, and steps far shorter than that round to no move at all (the
/// trees fill with copies of their roots until the time limit). The tiny
/// ranges tests use on purpose (10 µm in a room) stay above it.
pub const MIN_RANGE_PER_EXTENT: f64 = 1e-7;
/// Default path resolution, as a fraction of the part's radius (1 mm for
/// the SM-465 mainshaft).
pub const PATH_RESOLUTION_PER_RADIUS: f64 = 2.6e-3;

/// Without `--floor`, a start closer to an obstacle than twice the default
/// floor ([`crate::validity::FLOOR_PER_RADIUS`] of the part's radius) plans
/// with this share of the start's clearance as the floor instead (said in
/// the setup's warnings).
pub const START_CLEARANCE_SHARE: f64 = 0.25;

/// ... unless that floor would be below this fraction of the part's radius:
/// the start then counts as touching, and the setup fails with
/// [`SetupError::FloorAboveStart`].
pub const MIN_FLOOR_PER_RADIUS: f64 = 1e-6;

/// Why a run could not be set up or finished.
#[derive(Debug, Error)]
pub enum SetupError {
    /// A model file could not be loaded.
    #[error(transparent)]
    Load(#[from] LoadError),
    /// A joint assignment the robot does not accept.
    #[error("{0}")]
    Joint(ModelError),
    /// The start, goal, bounds or degrees of freedom are unusable (e.g. the
    /// start in collision).
    #[error(transparent)]
    Problem(#[from] ProblemError),
    /// An unknown planner name or a bad planner setting.
    #[error(transparent)]
    Planner(#[from] PlannerError),
    /// A bad floor or resolution of the edge validator.
    #[error(transparent)]
    Edges(#[from] ValidityError),
    /// The time limit (seconds) is not positive, not finite or above
    /// [`MAX_TIME_LIMIT`].
    #[error("the time limit {} s must be positive and at most {MAX_TIME_LIMIT} s", show(*.0))]
    TimeLimit(f64),
    /// The path resolution (metres) is not positive and finite.
    #[error("the path resolution {} m must be positive and finite", show(*.0))]
    PathResolution(f64),
    /// The optimisation budget (seconds) is not positive or exceeds the time
    /// limit.
    #[error("the optimisation budget {} s must be positive and within the time limit", show(*.0))]
    Optimize(f64),
    /// The planner's range is below [`MIN_RANGE_PER_EXTENT`] of the search
    /// space's extent.
    #[error("the range {} is below a ten-millionth of the search space's extent (at least {}): steps that short cannot cross it", show(*.range), show(*.min))]
    RangeTooShort {
        /// The range given (state-space distance: metres, with rotations
        /// as the part's radius times the angle).
        range: f64,
        /// The shortest accepted for this problem.
        min: f64,
    },
    /// The number of searches is 0 or above [`planner::race::MAX_SEARCHES`].
    #[error("the number of searches {0} must be between 1 and {max}", max = planner::race::MAX_SEARCHES)]
    Searches(usize),
    /// Zero threads were asked for.
    #[error("the number of threads must be at least 1")]
    Threads,
    /// The clearance target (metres) is not positive and finite.
    #[error("the clearance target {} m must be positive and finite", show(*.0))]
    Clearance(f64),
    #[error(
        "the clearance floor {} m is above half the start's clearance ({} m): no certified step could leave the start", show(*.floor), show(*.start)
    )]
    /// The certified floor is above half the start's clearance, so no
    /// certified edge could leave the start.
    FloorAboveStart {
        /// The floor asked for, in metres.
        floor: f64,
        /// The start's clearance, in metres (a lower bound).
        start: f64,
    },
    /// The final path could not be resampled (e.g. more than
    /// [`MAX_PATH_ROWS`] rows).
    #[error(transparent)]
    Path(#[from] PathError),
}

/// A run set up and ready to solve, any number of times (one per seed).
pub struct Setup<'m> {
    models: &'m Models,
    problem: Problem,
    options: Options,
    planning: Arc<dyn MotionValidator>,
    /// What "verified" means: a certified re-check, whatever the planning
    /// mode.
    certifier: Arc<dyn MotionValidator>,
    time_limit: Duration,
    path_resolution: f64,
    start_clearance: f64,
    warnings: Vec<String>,
}

/// What a run found.
#[derive(Debug, Clone)]
pub struct Solution {
    /// The seed the run was given.
    pub seed: u64,
    /// The name of the planner that ran.
    pub planner: &'static str,
    /// The search: statistics, trees, samples, raw path.
    pub outcome: Outcome,
    /// After post-processing (equal to the raw path when it was not run).
    pub simplified: Option<Vec<State>>,
    /// What post-processing did, step by step (`None` when not run).
    pub processed: Option<Processed>,
    /// Every edge of the final path proven free.
    pub verified: bool,
    /// The final path resampled at the path resolution (empty unless
    /// verified).
    pub dense: Vec<State>,
    /// Smallest clearance over `dense`.
    pub min_clearance: Option<f64>,
    /// Queries after the search (shortcuts, certification, clearance).
    pub post_queries: QueryCounts,
    /// The run's searches (the outcome is the winner's).
    pub searches: Searches,
    /// Wall-clock seconds of the search.
    pub planning_seconds: f64,
    /// Wall-clock seconds after the search: shortcutting, certification,
    /// resampling, clearance.
    pub post_seconds: f64,
    /// Wall-clock seconds of the whole run.
    pub total_seconds: f64,
}

impl Solution {
    /// Whether the search found a path (whether it was verified is
    /// [`Solution::verified`]).
    pub fn solved(&self) -> bool {
        self.outcome.path.is_some()
    }

    /// The search's statistics (iterations, tree sizes, queries).
    pub fn stats(&self) -> &Stats {
        &self.outcome.stats
    }
}

impl<'m> Setup<'m> {
    /// Checks every option against the models and builds the problem.
    pub fn new(models: &'m Models, options: Options) -> Result<Setup<'m>, SetupError> {
        Self::build(models, options, true)
    }

    /// [`Setup::new`] for certifying given paths (`verify`): the options'
    /// numbers are checked as for planning, but the start and goal need
    /// not make a query worth planning (free, apart, clear of the floor;
    /// see [`Problem::unchecked`]), and no warnings are gathered: the
    /// path's own rows are what is checked.
    pub fn for_paths(models: &'m Models, options: Options) -> Result<Setup<'m>, SetupError> {
        Self::build(models, options, false)
    }

    fn build(
        models: &'m Models,
        options: Options,
        plannable: bool,
    ) -> Result<Setup<'m>, SetupError> {
        let scale = models.scale();
        if !(options.time_limit.is_finite()
            && options.time_limit > 0.0
            && options.time_limit <= MAX_TIME_LIMIT)
        {
            return Err(SetupError::TimeLimit(options.time_limit));
        }
        let time_limit = Duration::from_secs_f64(options.time_limit);
        if let Some(t) = options.optimize
            && !(t.is_finite() && t > 0.0 && t <= options.time_limit)
        {
            return Err(SetupError::Optimize(t));
        }
        if let Some(c) = options.clearance
            && !(c.is_finite() && c > 0.0)
        {
            return Err(SetupError::Clearance(c));
        }
        if !(1..=planner::race::MAX_SEARCHES).contains(&options.searches) {
            return Err(SetupError::Searches(options.searches));
        }
        if options.threads == Some(0) {
            return Err(SetupError::Threads);
        }
        let goal = match options.goal {
            GoalChoice::Extracted { margin } => GoalSpec::Extracted {
                margin: margin.unwrap_or(crate::problem::GOAL_MARGIN_PER_RADIUS * scale),
            },
            GoalChoice::Pose {
                pose,
                position,
                angle,
            } => GoalSpec::Pose {
                pose,
                position: position
                    .unwrap_or(crate::problem::GOAL_POSITION_TOLERANCE_PER_RADIUS * scale),
                angle: angle.unwrap_or(crate::problem::DEFAULT_GOAL_ANGLE_TOLERANCE),
            },
        };
        let spec = ProblemSpec {
            start: options.start,
            goal,
            bounds: options.bounds,
            dof: options.dof,
        };
        // The planner's settings are checked before the (slower) problem.
        planner::create(&options.planner, &options.planner_params)?;
        let problem = if plannable {
            Problem::new(&models.world, &models.part, &spec)?
        } else {
            Problem::unchecked(&models.world, &models.part, &spec)?
        };
        let extent = problem.space.extent();
        if let Some(&range) = options.planner_params.get("range")
            && range < extent * MIN_RANGE_PER_EXTENT
        {
            return Err(SetupError::RangeTooShort {
                range,
                min: extent * MIN_RANGE_PER_EXTENT,
            });
        }
        let default_floor = crate::validity::FLOOR_PER_RADIUS * scale;
        let (mut planning, mut certifier): (Arc<dyn MotionValidator>, Arc<dyn MotionValidator>) =
            match options.edges {
                Edges::Certified { floor } => {
                    let v = Arc::new(CertifiedValidator::new(floor.unwrap_or(default_floor))?);
                    (v.clone(), v)
                }
                Edges::Discrete { resolution } => (
                    Arc::new(DiscreteValidator::new(
                        resolution.unwrap_or(crate::validity::RESOLUTION_PER_RADIUS * scale),
                        extent,
                    )?),
                    // Sampled edges may pass closer than any floor: the
                    // proof asks only that the part never touches.
                    Arc::new(CertifiedValidator::new(0.0)?),
                ),
            };
        let path_resolution = options
            .path_resolution
            .unwrap_or(PATH_RESOLUTION_PER_RADIUS * scale);
        if !(path_resolution.is_finite() && path_resolution > 0.0) {
            return Err(SetupError::PathResolution(path_resolution));
        }
        let mut checker = Checker::with_validator(
            &models.world,
            &models.part,
            &problem.space,
            planning.clone(),
        );
        let start_clearance = checker.clearance(&problem.start, f64::INFINITY);
        let mut warnings = Vec::new();
        if plannable && let Edges::Certified { floor: given } = options.edges {
            let floor = planning.floor().unwrap_or(0.0);
            // The default floor scales with the part, and a large part may
            // start closer than that to an obstacle (a casting resting on
            // its fixture): a floor the start allows serves better than an
            // error. Never below a millionth of the part's radius, where
            // steps would shrink to nothing.
            let lowered = start_clearance * START_CLEARANCE_SHARE;
            if given.is_none()
                && start_clearance < 2.0 * floor
                && lowered >= MIN_FLOOR_PER_RADIUS * scale
            {
                let v = Arc::new(CertifiedValidator::new(lowered)?);
                (planning, certifier) = (v.clone(), v);
                let mm = |v: f64| crate::geometry::fixed(v * 1e3, 4);
                warnings.push(format!(
                    "the start is {} mm from the nearest obstacle, under twice the default clearance floor ({} mm, {} of the part's radius): edges keep {} mm (a quarter of the start's clearance) instead; --floor sets it",
                    mm(start_clearance),
                    mm(floor),
                    crate::validity::FLOOR_PER_RADIUS,
                    mm(lowered)
                ));
            } else if start_clearance < 2.0 * floor {
                return Err(SetupError::FloorAboveStart {
                    floor,
                    start: start_clearance,
                });
            }
        }
        if plannable {
            warnings.extend(models.enclosure_warnings(&options.start, "the start pose"));
            if let GoalChoice::Pose { pose, .. } = &options.goal {
                warnings.extend(models.enclosure_warnings(pose, "the goal pose"));
            }
        }
        Ok(Setup {
            models,
            problem,
            options,
            planning,
            certifier,
            time_limit,
            path_resolution,
            start_clearance,
            warnings,
        })
    }

    /// What the setup noticed that is allowed but usually a mistake: a
    /// start or pose goal that puts a shape inside another's closed mesh
    /// (free, since meshes are surfaces, but inside a solid if the mesh is
    /// one's).
    pub fn warnings(&self) -> &[String] {
        &self.warnings
    }

    /// The models the run was set up with.
    pub fn models(&self) -> &'m Models {
        self.models
    }

    /// The problem built from the options: state space, start and goal.
    pub fn problem(&self) -> &Problem {
        &self.problem
    }

    /// The options as given (defaults not filled in).
    pub fn options(&self) -> &Options {
        &self.options
    }

    /// Lower bound on the start's clearance (metres).
    pub fn start_clearance(&self) -> f64 {
        self.start_clearance
    }

    /// Largest point displacement in metres between rows of the resampled
    /// path (the option or its default).
    pub fn path_resolution(&self) -> f64 {
        self.path_resolution
    }

    /// The planning edge validator's description.
    pub fn edges(&self) -> String {
        self.planning.describe()
    }

    /// A fresh planner as configured (search 0's, which never varies).
    pub fn planner(&self) -> Box<dyn Planner> {
        self.planner_for(0)
    }

    /// The planner of search `index`: the settings given, or for a varied
    /// search those and the narrow-passage ones ([`planner::mix`]).
    fn planner_for(&self, index: usize) -> Box<dyn Planner> {
        let o = &self.options;
        let params = planner::mix::params(o.search_mix, &o.planner, &o.planner_params, index);
        // The settings given are checked in `new`, the mix's by its tests,
        // so this cannot fail now.
        planner::create(&o.planner, &params)
            .unwrap_or_else(|_| Box::new(planner::rrt_connect::RrtConnect::default()))
    }

    /// Whether search `index` plans with the narrow-passage settings.
    pub fn varies(&self, index: usize) -> bool {
        let o = &self.options;
        planner::mix::varies(o.search_mix, &o.planner, &o.planner_params, index)
    }

    /// A checker with the planning validator, for callers' own queries.
    pub fn checker(&self) -> Checker<'_> {
        Checker::with_validator(
            &self.models.world,
            &self.models.part,
            &self.problem.space,
            self.planning.clone(),
        )
    }

    /// One run: every random choice flows from `seed`.
    pub fn solve(
        &self,
        seed: u64,
        progress: &mut dyn FnMut(u64, usize),
    ) -> Result<Solution, SetupError> {
        let started = Instant::now();
        let deadline = started + self.time_limit;
        let (outcome, mut checker, mut rng, searches) = self.search(seed, deadline, progress);
        let planning_seconds = started.elapsed().as_secs_f64();
        let post_started = Instant::now();
        let before = checker.counts;
        let mut solution = Solution {
            seed,
            planner: self.planner().name(),
            outcome,
            simplified: None,
            processed: None,
            verified: false,
            dense: Vec::new(),
            min_clearance: None,
            post_queries: QueryCounts::default(),
            searches,
            planning_seconds,
            post_seconds: 0.0,
            total_seconds: 0.0,
        };
        if let Some(raw) = &solution.outcome.path {
            let simplified = if self.options.shortcuts > 0 {
                let post = PostOptions {
                    shortcuts: self.options.shortcuts,
                    clearance: self.options.clearance,
                    optimize: self.options.optimize.map(Duration::from_secs_f64),
                    ..PostOptions::default()
                };
                let until = deadline.max(Instant::now() + self.time_limit.mul_f64(POST_TIME_SHARE));
                let p =
                    path::post_process(&mut checker, &self.problem, raw, &post, &mut rng, until);
                let path = p.path.clone();
                solution.processed = Some(p);
                path
            } else {
                raw.clone()
            };
            let mut certifier = checker.with_other_validator(self.certifier.clone());
            let resampled = path::resample(
                &self.problem.space,
                &simplified,
                self.path_resolution,
                MAX_PATH_ROWS,
            );
            // The clearance report does not depend on the proof, so with a
            // second thread the two run side by side (the report is dropped
            // when the proof fails). It gets its own checker, and hands back
            // its query counts.
            let clearance = |mut c: Checker<'_>| {
                // The path starts at the start, whose clearance is known.
                let start =
                    Some(self.start_clearance).filter(|_| simplified[0] == self.problem.start);
                let m = path::min_clearance_along_from(
                    &mut c,
                    &simplified,
                    self.path_resolution,
                    start,
                );
                (m, c.counts)
            };
            let clearer = || checker.with_other_validator(self.certifier.clone());
            // A path too long to resample is refused below, report or not.
            let beside = resampled.is_ok() && self.threads() > 1;
            let (verified, report) = std::thread::scope(|s| {
                let c = clearer();
                // No thread to be had (a process limit) only means waiting.
                let thread = beside
                    .then(|| std::thread::Builder::new().spawn_scoped(s, move || clearance(c)))
                    .and_then(Result::ok);
                let verified = path::validate(&mut certifier, &simplified);
                let report = match thread {
                    // A panic in the report is a bug; pass it on.
                    Some(t) => Some(t.join().unwrap_or_else(|e| std::panic::resume_unwind(e))),
                    None => (verified && resampled.is_ok()).then(|| clearance(clearer())),
                };
                (verified, report)
            });
            solution.verified = verified;
            if verified {
                solution.dense = resampled?;
                solution.min_clearance = report.map(|(m, _)| m);
            }
            solution.post_queries = checker.counts.since(&before);
            let reported = report.map(|(_, q)| q).unwrap_or_default();
            for c in [&certifier.counts, &reported] {
                solution.post_queries.collision += c.collision;
                solution.post_queries.distance += c.distance;
            }
            solution.simplified = Some(simplified);
        }
        solution.post_seconds = post_started.elapsed().as_secs_f64();
        solution.total_seconds = started.elapsed().as_secs_f64();
        Ok(solution)
    }

    /// Threads a run may use: the option, else one per core.
    fn threads(&self) -> usize {
        self.options.threads.unwrap_or_else(cores).max(1)
    }

    /// Search `index` of a run with `seed`: its own random stream (search
    /// 0's is the seed's first, so one search is the plain single search).
    fn one_search(
        &self,
        seed: u64,
        index: usize,
        deadline: Instant,
        race: &Arc<planner::race::Race>,
        turns: Option<&Arc<planner::race::Turns>>,
        progress: Progress<'_>,
    ) -> Searched<'_> {
        // Ends the turn however the search ends, so no other waits forever.
        struct Turn<'t>(Option<&'t planner::race::Turns>);
        impl Drop for Turn<'_> {
            fn drop(&mut self) {
                if let Some(t) = self.0 {
                    t.end();
                }
            }
        }
        // Search 0's turn was taken before the others' threads began.
        if let Some(t) = turns.filter(|_| index > 0) {
            t.begin(index);
        }
        let turn = Turn(turns.map(|t| &**t));
        let mut rng = ChaCha8Rng::seed_from_u64(seed);
        if index > 0 {
            rng.set_stream(index as u64);
        }
        let mut checker = self.checker();
        let mut planner = self.planner_for(index);
        let mut budget = Budget::new(deadline, self.options.max_iterations.unwrap_or(u64::MAX));
        budget.race = Some((race.clone(), index));
        budget.turns =
            turns.map(|t| (t.clone(), std::cell::Cell::new(planner::race::TURN_QUERIES)));
        let mut ctx = Context {
            problem: &self.problem,
            checker: &mut checker,
            rng: &mut rng,
            budget,
            record_samples: self.options.record_samples,
            progress,
        };
        let outcome = planner::run(&mut *planner, &mut ctx);
        if outcome.path.is_some() {
            race.solved(index, outcome.stats.queries.total());
        }
        drop(turn);
        (outcome, checker, rng)
    }

    /// The run's searches, each on its own thread, at most `threads` of
    /// them running at a time (the others wait their turn); returns the winner (search 0 when none solved) with its
    /// checker and random stream, and what the searches did (one search is
    /// a race nobody else runs in).
    fn search(
        &self,
        seed: u64,
        deadline: Instant,
        progress: Progress<'_>,
    ) -> (Outcome, Checker<'_>, ChaCha8Rng, Searches) {
        let n = self.options.searches;
        let race = Arc::new(planner::race::Race::new());
        // Every search has a thread; with fewer threads allowed than
        // searches, they take turns (the rule of the race makes the
        // schedule irrelevant to the result).
        let threads = self.threads();
        let turns = (threads < n).then(|| Arc::new(planner::race::Turns::new(threads)));
        // Search 0 goes first: a run it solves within its first turn (a peg
        // lifted out) then never waits for another thread.
        if let Some(t) = &turns {
            t.begin(0);
        }
        let mut results: Vec<Option<Searched<'_>>> = (0..n).map(|_| None).collect();
        std::thread::scope(|s| {
            let (race, turns) = (&race, turns.as_ref());
            let mut workers = Vec::new();
            // A thread that cannot be had (a process limit) leaves its
            // search to this one, after its own.
            let mut left = Vec::new();
            for i in 1..n {
                let spawned = std::thread::Builder::new().spawn_scoped(s, move || {
                    self.one_search(seed, i, deadline, race, turns, &mut |_, _| {})
                });
                match spawned {
                    Ok(w) => workers.push((i, w)),
                    Err(_) => left.push(i),
                }
            }
            results[0] = Some(self.one_search(seed, 0, deadline, race, turns, progress));
            for i in left {
                results[i] = Some(self.one_search(seed, i, deadline, race, turns, &mut |_, _| {}));
            }
            for (i, w) in workers {
                // A search that panicked is a bug; pass the panic on.
                results[i] = Some(w.join().unwrap_or_else(|e| std::panic::resume_unwind(e)));
            }
        });
        let mut results: Vec<Searched<'_>> = results.into_iter().flatten().collect();
        let solved: Vec<Option<u64>> = results
            .iter()
            .map(|(o, _, _)| o.path.as_ref().map(|_| o.stats.queries.total()))
            .collect();
        let total = results
            .iter()
            .fold(QueryCounts::default(), |mut t, (o, _, _)| {
                t.collision += o.stats.queries.collision;
                t.distance += o.stats.queries.distance;
                t
            });
        let w = planner::race::winner(&solved).unwrap_or(0);
        let (outcome, checker, rng) = results.swap_remove(w);
        (
            outcome,
            checker,
            rng,
            Searches {
                n,
                winner: w,
                varied: self.varies(w),
                queries: total,
            },
        )
    }
}

/// The independent searches of a run (see [`planner::race`]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Searches {
    /// How many ran.
    pub n: usize,
    /// The index of the one whose outcome the solution holds (0 when none
    /// solved).
    pub winner: usize,
    /// Whether that search also rooted local trees in narrow passages
    /// ([`planner::mix`]).
    pub varied: bool,
    /// Queries of all of them. Unlike the winner's own (in its statistics),
    /// this depends on timing: a losing search stops wherever it is when it
    /// learns it has lost.
    pub queries: QueryCounts,
}

/// One search's outcome, with the checker and random stream it ended with.
type Searched<'a> = (Outcome, Checker<'a>, ChaCha8Rng);
/// A progress callback (iterations, nodes).
type Progress<'p> = &'p mut dyn FnMut(u64, usize);
