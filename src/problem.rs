//! The planning problem handed to a planner: state space (with bounds),
//! start and goal, checked for consistency before any search starts.

use nalgebra::{Isometry3, Vector3};
use std::sync::Arc;

use thiserror::Error;

use crate::collision::RigidPart;
use crate::goal::{ExtractedGoal, Goal, PoseGoal};
use crate::space::{Rotations, State, StateSpace};
use crate::validity::Checker;
use crate::world::World;

/// Default growth of the world's box for the `extracted` goal, as a
/// fraction of the part's radius (1 cm for the SM-465 mainshaft).
pub const GOAL_MARGIN_PER_RADIUS: f64 = 0.026;
/// Default position tolerance of a goal pose, as a fraction of the part's
/// radius (1 mm for the SM-465 mainshaft), and its angle tolerance.
pub const GOAL_POSITION_TOLERANCE_PER_RADIUS: f64 = 2.6e-3;
/// Default angle tolerance of a goal pose, in radians (about 0.57°), whatever
/// the part's size.
pub const DEFAULT_GOAL_ANGLE_TOLERANCE: f64 = 1e-2;

/// Samples tried before the `extracted` region is declared empty.
const GOAL_PROBES: usize = 20_000;

/// Which of the six coordinates the search may change.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Dof {
    /// x, y, z, roll, pitch, yaw
    pub free: [bool; 6],
}

impl Dof {
    /// All six coordinates free: full SE(3) planning.
    pub const ALL: Dof = Dof { free: [true; 6] };
    /// The coordinates' names in the order of [`Dof::free`], as `--dof` and
    /// problem files spell them; parsing a comma-separated list of them gives
    /// a `Dof`.
    pub const NAMES: [&'static str; 6] = ["x", "y", "z", "roll", "pitch", "yaw"];
}

impl std::str::FromStr for Dof {
    type Err = String;
    fn from_str(s: &str) -> Result<Self, String> {
        let mut free = [false; 6];
        for name in s.split(',').map(str::trim) {
            let i = Self::NAMES.iter().position(|n| *n == name).ok_or_else(|| {
                format!("unknown degree of freedom '{name}' (use x,y,z,roll,pitch,yaw)")
            })?;
            if free[i] {
                return Err(format!("'{name}' is listed twice"));
            }
            free[i] = true;
        }
        Ok(Dof { free })
    }
}

/// What the user asked for, in root-link poses.
#[derive(Debug, Clone)]
pub struct ProblemSpec {
    /// Start pose of the root link in the world frame.
    pub start: Isometry3<f64>,
    /// The goal, with tolerances already filled in.
    pub goal: GoalSpec,
    /// Centre bounds (min, max); `None`: the world's box grown by the part's
    /// largest dimension on every side; when that leaves out the part's
    /// centre at the start or a goal pose, the part's boxes there join the
    /// world's box before it grows.
    pub bounds: Option<(Vector3<f64>, Vector3<f64>)>,
    /// Which coordinates may change; the others keep the start's values.
    pub dof: Dof,
}

/// A goal as the user gave it, before it is turned into a [`Goal`] over
/// states.
#[derive(Debug, Clone)]
pub enum GoalSpec {
    /// Any collision-free state whose part box is clear of the world's box
    /// grown by `margin` (see [`ExtractedGoal`]).
    Extracted {
        /// Growth of the world's box, in metres (finite, not negative).
        margin: f64,
    },
    /// A root-link pose, reached within the tolerances (see [`PoseGoal`]).
    Pose {
        /// The goal pose of the root link in the world frame.
        pose: Isometry3<f64>,
        /// Largest distance of the part's centre from the goal's, in metres.
        position: f64,
        /// Largest rotation from the goal's orientation, in radians (in Euler
        /// mode the summed roll, pitch and yaw differences).
        angle: f64,
    },
}

/// Why a [`ProblemSpec`] does not make a problem worth planning.
#[derive(Debug, Error)]
pub enum ProblemError {
    /// The start touches the world; the (part link, world link) pairs in
    /// contact (empty when the touching pair could not be named).
    #[error("the start pose is in collision: {}", contacts_text(.0))]
    StartInCollision(Vec<(String, String)>),
    /// The goal pose touches the world; the (part link, world link) pairs in
    /// contact.
    #[error("the goal pose is in collision: {}", contacts_text(.0))]
    GoalInCollision(Vec<(String, String)>),
    /// The start or goal pose puts the part's centre outside the bounds.
    #[error("the {which} pose puts the part's centre ({x:.4}, {y:.4}, {z:.4}) outside the bounds")]
    OutOfBounds {
        /// `"start"` or `"goal"`.
        which: &'static str,
        /// The centre's world x, in metres.
        x: f64,
        /// The centre's world y, in metres.
        y: f64,
        /// The centre's world z, in metres.
        z: f64,
    },
    /// A bounds value is NaN or infinite: no box, empty or not.
    #[error("the bounds' {which} {axis} is {}, not a finite number", crate::geometry::show(*.value))]
    NonFiniteBounds {
        /// `"minimum"` or `"maximum"`.
        which: &'static str,
        /// The axis, `'x'`, `'y'` or `'z'`.
        axis: char,
        /// The value given.
        value: f64,
    },
    /// A bounds minimum is not below its maximum.
    #[error("the bounds' minimum {axis} {min} is not below its maximum {max}")]
    EmptyBounds {
        /// The axis, `'x'`, `'y'` or `'z'`.
        axis: char,
        /// The minimum, in metres.
        min: f64,
        /// The maximum, in metres.
        max: f64,
    },
    /// The bounds or the part's radius cannot make a state space.
    #[error(transparent)]
    Space(#[from] crate::space::SpaceError),
    /// Every coordinate is locked.
    #[error("at least one degree of freedom must be free")]
    NoDof,
    /// The goal pose differs from the start in locked coordinates (named,
    /// comma-separated), so it cannot be reached.
    #[error("the goal pose differs from the start in {0}, which the free degrees of freedom lock")]
    GoalOnLockedAxis(String),
    /// A goal margin or tolerance is negative or not finite.
    #[error("goal margins and tolerances must be finite and not negative")]
    BadTolerance,
    /// The start already satisfies the goal: there is nothing to plan.
    #[error("the start already satisfies the goal")]
    StartIsGoal,
    #[error(
        "the extracted goal region has no collision-free state inside the bounds (tried {0} samples)"
    )]
    /// No collision-free goal state was found in the `extracted` region
    /// inside the bounds; the number of samples tried.
    NoGoalStates(usize),
}

fn contacts_text(contacts: &[(String, String)]) -> String {
    if contacts.is_empty() {
        return "touches the world".into();
    }
    contacts
        .iter()
        .map(|(a, b)| format!("{a} touches {b}"))
        .collect::<Vec<_>>()
        .join(", ")
}

/// A consistent planning problem.
#[derive(Debug, Clone)]
pub struct Problem {
    /// The state space: bounds, metric, free coordinates, the start's locked
    /// values.
    pub space: StateSpace,
    /// The start state (valid, in bounds, not a goal).
    pub start: State,
    /// The goal the planner must reach.
    pub goal: Arc<dyn Goal>,
}

impl Problem {
    /// Builds the state space and checks start and goal against the world.
    pub fn new(
        world: &World,
        part: &RigidPart,
        spec: &ProblemSpec,
    ) -> Result<Problem, ProblemError> {
        let problem = Self::unchecked(world, part, spec)?;
        problem.check_query(world, part)?;
        Ok(problem)
    }

    /// Builds the state space and the goal, checking the numbers (bounds,
    /// tolerances, locked axes) but not whether start and goal make a
    /// query worth planning (in bounds, free, apart, a non-empty goal
    /// region): for certifying a given path, whose rows are what is
    /// checked, and whose start the identity pose stands in for when none
    /// is given.
    pub fn unchecked(
        world: &World,
        part: &RigidPart,
        spec: &ProblemSpec,
    ) -> Result<Problem, ProblemError> {
        if !spec.dof.free.iter().any(|&f| f) {
            return Err(ProblemError::NoDof);
        }
        let bounds = match spec.bounds {
            Some(b) => b,
            None => {
                let (plo, phi) = part.local_bounds();
                let grow = (phi - plo).max();
                // The part's boxes at the start and at a goal pose join the
                // world's box when its grown box would not hold their
                // centres (an empty world has no box at all): a part
                // started above the obstacles, to be put into a hole, must
                // not be out of bounds where nobody chose the bounds.
                let (mut lo, mut hi) = world.bounds();
                let mut poses = vec![spec.start];
                if let GoalSpec::Pose { pose, .. } = &spec.goal {
                    poses.push(*pose);
                }
                let inside = |p: &nalgebra::Isometry3<f64>| {
                    let c = p * part.centre();
                    (0..3).all(|k| c[k] >= lo[k] - grow && c[k] <= hi[k] + grow)
                };
                if world.is_empty() || !poses.iter().all(inside) {
                    for p in poses {
                        let b = crate::math::aabb_from_parry(&part.world_aabb(&p));
                        lo = lo.inf(&b.0);
                        hi = hi.sup(&b.1);
                    }
                }
                (
                    lo.coords - Vector3::repeat(grow),
                    hi.coords + Vector3::repeat(grow),
                )
            }
        };
        for (i, axis) in ['x', 'y', 'z'].into_iter().enumerate() {
            for (which, value) in [("minimum", bounds.0[i]), ("maximum", bounds.1[i])] {
                if !value.is_finite() {
                    return Err(ProblemError::NonFiniteBounds { which, axis, value });
                }
            }
            if bounds.0[i].partial_cmp(&bounds.1[i]) != Some(std::cmp::Ordering::Less) {
                return Err(ProblemError::EmptyBounds {
                    axis,
                    min: bounds.0[i],
                    max: bounds.1[i],
                });
            }
        }
        let f = spec.dof.free;
        let rotations = if f[3] && f[4] && f[5] {
            Rotations::Full
        } else {
            Rotations::Euler {
                free: [f[3], f[4], f[5]],
            }
        };
        // Build with a provisional start to convert poses, then for real.
        let provisional = StateSpace::checked(
            part.centre(),
            part.radius(),
            bounds,
            [f[0], f[1], f[2]],
            rotations.clone(),
            State {
                centre: Vector3::zeros(),
                rotation: spec.start.rotation,
                angles: [0.0; 3],
            },
        )?;
        let start = provisional.state_from_root_pose(&spec.start);
        let space = StateSpace::new(
            part.centre(),
            part.radius(),
            bounds,
            [f[0], f[1], f[2]],
            rotations,
            start,
        );

        let goal: Arc<dyn Goal> = match &spec.goal {
            GoalSpec::Extracted { margin } => {
                if !(margin.is_finite() && *margin >= 0.0) {
                    return Err(ProblemError::BadTolerance);
                }
                Arc::new(ExtractedGoal { margin: *margin })
            }
            GoalSpec::Pose {
                pose,
                position,
                angle,
            } => {
                if !(position.is_finite() && *position >= 0.0 && angle.is_finite() && *angle >= 0.0)
                {
                    return Err(ProblemError::BadTolerance);
                }
                let state = space.state_from_root_pose(pose);
                check_locked_axes(&space, &spec.dof, &start, &state)?;
                Arc::new(PoseGoal {
                    state,
                    position: *position,
                    angle: *angle,
                })
            }
        };
        Ok(Problem { space, start, goal })
    }

    /// The start and a goal pose in bounds and free, the start not already
    /// in the goal, and a goal region that has free states.
    fn check_query(&self, world: &World, part: &RigidPart) -> Result<(), ProblemError> {
        let (problem, start) = (self, self.start);
        let mut checker = Checker::new(
            world,
            part,
            &problem.space,
            crate::validity::EdgeMode::Discrete { resolution: 1.0 },
        );
        let oob = |which, s: &State| ProblemError::OutOfBounds {
            which,
            x: s.centre.x,
            y: s.centre.y,
            z: s.centre.z,
        };
        if !problem.space.in_bounds(&start) {
            return Err(oob("start", &start));
        }
        if !checker.is_valid(&start) {
            return Err(ProblemError::StartInCollision(checker.contacts(&start)));
        }
        if let Some(state) = problem.goal.target() {
            if !problem.space.in_bounds(&state) {
                return Err(oob("goal", &state));
            }
            if !checker.is_valid(&state) {
                return Err(ProblemError::GoalInCollision(checker.contacts(&state)));
            }
        }
        if problem.is_goal(&mut checker, &start) {
            return Err(ProblemError::StartIsGoal);
        }
        if problem.goal.is_region() {
            // A fixed seed: this only asks whether the region is empty, and
            // must not disturb the planner's random stream.
            let mut rng = <rand_chacha::ChaCha8Rng as rand::SeedableRng>::seed_from_u64(0);
            if problem
                .goal
                .sample(&mut checker, &mut rng, Some(&start), GOAL_PROBES)
                .is_none()
            {
                return Err(ProblemError::NoGoalStates(GOAL_PROBES));
            }
        }
        Ok(())
    }

    /// Does `s` satisfy the goal? (Validity is checked separately.)
    pub fn is_goal(&self, checker: &mut Checker<'_>, s: &State) -> bool {
        self.goal.is_satisfied(checker, s)
    }
}

fn check_locked_axes(
    space: &StateSpace,
    dof: &Dof,
    start: &State,
    goal: &State,
) -> Result<(), ProblemError> {
    let mut locked = Vec::new();
    for i in 0..3 {
        if !dof.free[i] && (goal.centre[i] - start.centre[i]).abs() > 1e-9 {
            locked.push(Dof::NAMES[i]);
        }
    }
    if let Rotations::Euler { free } = space.rotations() {
        for (i, free) in free.iter().enumerate() {
            let diff = (goal.angles[i] - start.angles[i]).rem_euclid(std::f64::consts::TAU);
            if !free && diff.min(std::f64::consts::TAU - diff) > 1e-9 {
                locked.push(Dof::NAMES[3 + i]);
            }
        }
    }
    if locked.is_empty() {
        Ok(())
    } else {
        Err(ProblemError::GoalOnLockedAxis(locked.join(", ")))
    }
}
