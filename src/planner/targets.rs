//! Where a search's random targets come from: uniform states, a root's
//! turns about one axis, and bridge-test states in narrow passages.
//!
//! The bridge test (Hsu, Jiang, Reif & Sun, 2003): draw a state; if it is
//! in collision, draw a second one near it; if that is in collision too and
//! the state halfway between is free, the midpoint lies in a gap between
//! two obstacles (or two walls of one), which is where a narrow passage
//! is. Uniform targets land in such a gap with a probability of the order
//! of its volume, so the trees grow into it by chance only; bridge targets
//! land there far more often, at the price of a few boolean checks (the
//! cheapest query) per target.

use rand::Rng;

use super::{Params, PlannerError, share};
use crate::problem::Problem;
use crate::space::{Rotations, State};
use crate::validity::Checker;
use nalgebra::UnitQuaternion;

/// Tries at a bridge per target before a uniform target is taken. Most
/// tries end at the first check (a free first end) in an open space, so a
/// miss costs about this many boolean checks. (8 tries did worse than 32
/// on Twistycool, 3.5 s against 2.6 s median.)
pub const BRIDGE_TRIES: usize = 32;

/// A bridge's ends are at most this many extension steps apart (the second
/// end's distance from the first is uniform up to it). In steps because
/// the range scales with the problem. Measured on OMPL.app's Twistycool
/// (20 seeds, share 0.3): 0.5 and 1 step helped least, 2 to 100 about
/// alike, 4 best (planning median 7.3 s uniform, 2.6 s at 4 steps).
pub const BRIDGE_SPREAD: f64 = 4.0;

/// The mix of target kinds one planner draws.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct Targets {
    /// Share, in [0, 1], of one-axis turns of the growing tree's root.
    pub axis: f64,
    /// Share, in [0, 1], of bridge-test states.
    pub bridge: f64,
}

impl Targets {
    /// The `axis-samples` and `bridge-samples` settings of `planner`, each
    /// in [0, 1] with a sum at most 1; 0 when absent.
    pub fn from_params(p: &Params, planner: &'static str) -> Result<Self, PlannerError> {
        let t = Targets {
            axis: share(p, planner, "axis-samples")?,
            bridge: share(p, planner, "bridge-samples")?,
        };
        if t.axis + t.bridge > 1.0 {
            return Err(PlannerError::BadParam {
                planner,
                param: "bridge-samples",
                value: t.bridge,
                expected: "at most 1 - axis-samples (shares of one draw)",
            });
        }
        Ok(t)
    }

    /// One random target for a tree whose root is `root`, steps of `range`.
    /// With both shares 0 it draws exactly what a uniform sample draws, so
    /// the default's searches do not change with this code.
    pub fn draw<R: Rng + ?Sized>(
        &self,
        problem: &Problem,
        checker: &mut Checker<'_>,
        rng: &mut R,
        root: &State,
        range: f64,
    ) -> State {
        let space = &problem.space;
        if self.axis == 0.0 && self.bridge == 0.0 {
            return space.sample(rng);
        }
        let u = rng.random::<f64>();
        if u < self.axis {
            space.sample_axis_turn(rng, root)
        } else if u < self.axis + self.bridge {
            bridge(problem, checker, rng, range * BRIDGE_SPREAD)
                .unwrap_or_else(|| space.sample(rng))
        } else {
            space.sample(rng)
        }
    }
}

/// A bridge-test state: the free midpoint of two in-bounds states in
/// collision at most `spread` apart in the metric; `None` after
/// [`BRIDGE_TRIES`] misses.
pub fn bridge<R: Rng + ?Sized>(
    problem: &Problem,
    checker: &mut Checker<'_>,
    rng: &mut R,
    spread: f64,
) -> Option<State> {
    let space = &problem.space;
    bridge_by(
        problem,
        checker,
        rng,
        |_, rng| space.sample(rng),
        |rng, a| space.sample_near(rng, a, spread),
    )
}

/// A bridge-test state whose two ends differ only in position, at most
/// `spread` apart: the midpoint lies between obstacles on either side of
/// it in the sense of translation. Why a second kind: with both ends
/// turned at random, most midpoints are states beside one wall that turn
/// into it either way (a cube's corners), not states in a gap; with one
/// orientation they are states in a slot or a window's mouth, which is
/// where [`super::local`] roots its trees (on OMPL.app's Twistycool, 20
/// seeds: planning median 3.7 s with either kind of end, 1.8 s with these).
///
/// In a share `square` of the tries (full rotations only) the first end
/// is turned so that one of the part's frames ([`Checker::part_frames`])
/// lies on one of the frames of the obstacles near it
/// ([`Checker::world_frames_near`]) by one of the 24 turns that map axes
/// onto axes: a part that fits an opening only face-on (a cube through a
/// window 15 % wider than itself, whose turn must stay within a few
/// degrees) then has its bridges, and local trees, in the opening with
/// the orientations that pass. It relies on the part and the opening
/// being square to some frame of theirs, as an assembly's mostly are;
/// where the passing turn is not square (a twisted part through a slot)
/// those tries are wasted.
pub fn translation_bridge<R: Rng + ?Sized>(
    problem: &Problem,
    checker: &mut Checker<'_>,
    rng: &mut R,
    spread: f64,
    square: f64,
) -> Option<State> {
    let space = &problem.space;
    let turn = square > 0.0 && matches!(space.rotations(), Rotations::Full);
    let part = if turn {
        checker.part_frames()
    } else {
        Vec::new()
    };
    bridge_by(
        problem,
        checker,
        rng,
        |checker, rng| {
            let mut a = space.sample(rng);
            if turn && rng.random::<f64>() < square {
                let near = checker.world_frames_near(&a);
                if !near.is_empty() {
                    let w = near[rng.random_range(0..near.len())];
                    let p = part[rng.random_range(0..part.len())];
                    a.rotation = w * square_turn(rng.random_range(0..24)) * p.inverse();
                }
            }
            a
        },
        |rng, a| {
            let mut far = space.sample(rng);
            far.rotation = a.rotation;
            far.angles = a.angles;
            let step = rng.random_range(0.0..=spread.max(0.0));
            space.steer(a, &far, step)
        },
    )
}

/// The bridge test with `first` drawing the first end and `second` the
/// second one near it.
fn bridge_by<R: Rng + ?Sized>(
    problem: &Problem,
    checker: &mut Checker<'_>,
    rng: &mut R,
    mut first: impl FnMut(&Checker<'_>, &mut R) -> State,
    mut second: impl FnMut(&mut R, &State) -> State,
) -> Option<State> {
    let space = &problem.space;
    for _ in 0..BRIDGE_TRIES {
        let a = first(checker, rng);
        if checker.is_valid(&a) {
            continue;
        }
        let b = second(rng, &a);
        // Out of bounds is not an obstacle: a bridge to beyond the bounds
        // would only find the bounds' faces.
        if !space.in_bounds(&b) || checker.is_valid(&b) {
            continue;
        }
        let m = space.interpolate(&a, &b, 0.5);
        if checker.is_valid(&m) {
            return Some(m);
        }
    }
    None
}

/// The `i`-th (of 24, `i` below 24) of the rotations that map the
/// coordinate axes onto the coordinate axes.
fn square_turn(i: usize) -> UnitQuaternion<f64> {
    use nalgebra::{Matrix3, Rotation3};
    let perms = [
        [0, 1, 2],
        [1, 2, 0],
        [2, 0, 1],
        [0, 2, 1],
        [2, 1, 0],
        [1, 0, 2],
    ];
    let mut k = 0;
    for p in perms {
        for signs in 0..8 {
            let mut m = Matrix3::zeros();
            for r in 0..3 {
                m[(r, p[r])] = if signs >> r & 1 == 1 { -1.0 } else { 1.0 };
            }
            if m.determinant() > 0.0 {
                if k == i {
                    return UnitQuaternion::from_rotation_matrix(
                        &Rotation3::from_matrix_unchecked(m),
                    );
                }
                k += 1;
            }
        }
    }
    UnitQuaternion::identity()
}
