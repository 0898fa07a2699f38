//! Certifying any path, planned here or written by hand: the motion between
//! two consecutive states is the planner's interpolation (the part's centre
//! moves on a straight line while the part turns about that centre by
//! slerp, at proportional rates; with locked rotations, the free roll,
//! pitch and yaw angles change linearly), and each such motion is proven
//! collision-free like a planned edge ([`Checker::verify_edge`]).

use crate::goal::Goal;
use crate::space::State;
use crate::validity::{Checker, EdgeCheck};

/// Row 0 is the start when its centre is within this fraction of the
/// part's radius of the start's (1 um for the SM-465 mainshaft, 8 nm for a
/// 1 mm pin: path files store shortest round-trip decimals, so a written
/// path matches to rounding, and a fixed distance would be loose on a small
/// part and strict on a large one) ...
pub const START_TOLERANCE_PER_RADIUS: f64 = 2.6e-6;
/// ... and its rotation within this angle (radians).
pub const START_TOLERANCE_RAD: f64 = 1e-6;

/// The first motion that could not be certified.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct Collision {
    /// The motion from row `from_row` to row `from_row + 1` (both 0-based);
    /// equal rows when row 0 itself is in collision.
    pub from_row: usize,
    /// The row the motion ends at (`from_row + 1`, or `from_row` when row 0
    /// itself collides).
    pub to_row: usize,
    /// Fraction along the motion of the first colliding state found, or of
    /// where the proof stopped when no state collides (closer than the
    /// checker's floor).
    pub fraction: f64,
    /// Whether a colliding state was found (else: too close to prove).
    pub in_collision: bool,
    /// (part link, world link) pairs touching at that state.
    pub contacts: Vec<(String, String)>,
}

/// What [`certify`] found.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct Certificate {
    /// Number of rows (states) in the path.
    pub rows: usize,
    /// Every row in bounds and every motion certified.
    pub motions_certified: bool,
    /// Smallest clearance over the rows (metres) and its row.
    pub min_clearance_m: f64,
    /// The 0-based row where the smallest clearance is.
    pub min_clearance_row: usize,
    /// First row whose centre is outside the space's bounds.
    pub out_of_bounds_row: Option<usize>,
    /// The first motion (or row 0) that could not be certified, if any.
    pub collision: Option<Collision>,
    /// Whether row 0 is the given start (`None`: no start given).
    pub starts_at_start: Option<bool>,
    /// Whether the last row satisfies the given goal (`None`: no goal).
    pub ends_in_goal: Option<bool>,
}

impl Certificate {
    /// A valid path: certified, from the start, into the goal (for the ones
    /// given).
    pub fn is_valid(&self) -> bool {
        self.motions_certified
            && self.starts_at_start != Some(false)
            && self.ends_in_goal != Some(false)
    }
}

/// Most states a failed motion is scanned at for its first collision.
const SCAN_LIMIT: f64 = 200_000.0;
/// Spacing of that scan, as a fraction of the part's radius.
const SCAN_STEP_PER_RADIUS: f64 = 2.6e-5;

/// Certifies `states` as one path. Stops at the first motion that cannot be
/// certified and reports which links touch there.
pub fn certify(
    checker: &mut Checker<'_>,
    states: &[State],
    start: Option<&State>,
    goal: Option<&dyn Goal>,
) -> Certificate {
    let space = checker.space();
    let mut c = Certificate {
        rows: states.len(),
        motions_certified: false,
        min_clearance_m: f64::INFINITY,
        min_clearance_row: 0,
        out_of_bounds_row: states.iter().position(|s| !space.in_bounds(s)),
        collision: None,
        starts_at_start: start.map(|s| {
            states.first().is_some_and(|r| {
                (r.centre - s.centre).norm() <= START_TOLERANCE_PER_RADIUS * space.radius()
                    && r.rotation.angle_to(&s.rotation) <= START_TOLERANCE_RAD
            })
        }),
        ends_in_goal: goal.map(|g| states.last().is_some_and(|s| g.is_satisfied(checker, s))),
    };
    let Some(first) = states.first() else {
        return c;
    };
    for (i, s) in states.iter().enumerate() {
        let d = checker.clearance(s, f64::INFINITY);
        if d < c.min_clearance_m {
            (c.min_clearance_m, c.min_clearance_row) = (d, i);
        }
    }
    if !checker.is_valid(first) && c.out_of_bounds_row != Some(0) {
        c.collision = Some(Collision {
            from_row: 0,
            to_row: 0,
            fraction: 0.0,
            in_collision: true,
            contacts: checker.contacts(first),
        });
        return c;
    }
    for (i, w) in states.windows(2).enumerate() {
        if !checker.verify_edge(&w[0], &w[1]) {
            c.collision = Some(first_collision(checker, i, &w[0], &w[1]));
            return c;
        }
    }
    c.motions_certified = c.out_of_bounds_row.is_none();
    c
}

/// Scans a motion that failed certification for its first colliding
/// state, from where the checker's proof stopped.
fn first_collision(checker: &mut Checker<'_>, row: usize, a: &State, b: &State) -> Collision {
    let space = checker.space();
    let from = match checker.check_edge(a, b) {
        EdgeCheck::Prefix(t) => t,
        _ => 0.0,
    };
    let length = space.distance(a, b);
    // States 2.6e-5 of the part's radius apart (a hundredth of a millimetre
    // on the SM-465; fewer on long motions).
    let step = SCAN_STEP_PER_RADIUS * space.radius();
    let n = ((1.0 - from) * length / step).ceil().clamp(1.0, SCAN_LIMIT) as usize;
    for k in 0..=n {
        let t = from + (1.0 - from) * k as f64 / n as f64;
        let s = space.interpolate(a, b, t);
        if !checker.is_valid(&s) {
            return Collision {
                from_row: row,
                to_row: row + 1,
                fraction: t,
                in_collision: true,
                contacts: checker.contacts(&s),
            };
        }
    }
    Collision {
        from_row: row,
        to_row: row + 1,
        fraction: from,
        in_collision: false,
        contacts: Vec::new(),
    }
}
