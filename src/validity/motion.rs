//! Motion validators: is the edge between two states free? The certified
//! validator proves it; the discrete one samples it (and is never the last
//! word: final paths are certified whatever the planning mode).

use crate::geometry::show;
use std::fmt::Debug;

use thiserror::Error;

use super::{Checker, EdgeCheck, EdgeReport, GJK_RELATIVE_TOLERANCE, PREFIX_ROOM_PER_RADIUS};
use crate::space::State;

/// Checks edges through a checker's state queries.
pub trait MotionValidator: Debug + Send + Sync {
    /// Checks the edge from `a` (valid, clearance at least `a_clearance`,
    /// NaN when unknown) to `b` while planning.
    fn check(&self, c: &mut Checker<'_>, a: &State, a_clearance: f64, b: &State) -> EdgeReport;

    /// Is the edge from `a` to `b` free (the `Free` answer of
    /// [`Self::check`], by whatever proof the validator has)?
    fn check_free(&self, c: &mut Checker<'_>, a: &State, b: &State) -> bool {
        self.check(c, a, f64::NAN, b).check == EdgeCheck::Free
    }

    /// Re-checks an accepted edge, in either direction.
    fn verify(&self, c: &mut Checker<'_>, a: &State, b: &State) -> bool;

    /// Whether a `Free` answer is a proof.
    fn is_certified(&self) -> bool;

    /// The clearance every checked state keeps, for certified validators.
    fn floor(&self) -> Option<f64> {
        None
    }

    /// For reports, e.g. `certified (floor 0.0001 m)`.
    fn describe(&self) -> String;
}

/// Bad validator settings.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum ValidityError {
    /// The floor (metres) is negative or not finite.
    #[error("the clearance floor {} m must be finite and not negative", show(*.0))]
    BadFloor(f64),
    /// The discrete resolution (metres) is not positive and finite.
    #[error("the edge resolution {} m must be positive and finite", show(*.0))]
    BadResolution(f64),
    #[error(
        "the edge resolution {} m is below {} m (a billionth of the space's extent): an edge could need more checks than any budget allows", show(*.resolution), show(*.min)
    )]
    /// The resolution asks for more than a billion checks across the space's
    /// extent.
    ResolutionTooFine {
        /// The resolution given, in metres.
        resolution: f64,
        /// The smallest accepted, a billionth of the extent, in metres.
        min: f64,
    },
}

/// No certified step is shorter than this fraction of its edge, so an edge
/// needs at most a million distance queries whatever the floor. (A larger
/// minimum step only makes the test stricter: never less safe.)
const MIN_STEP_OF_EDGE: f64 = 1e-6;

/// Proven free: the edge is covered with intervals on which no point of any
/// shape of the part moves further than that shape's clearance at the
/// interval's start (less `floor`), or further towards a world shape than
/// a plane separating them allows, keeping at least `floor` everywhere.
#[derive(Debug, Clone, PartialEq)]
pub struct CertifiedValidator {
    /// Clearance in metres that every state of an accepted edge keeps; 0
    /// proves only that the part never touches.
    pub floor: f64,
}

impl CertifiedValidator {
    /// A certified validator with clearance floor `floor` (metres); errs with
    /// [`ValidityError::BadFloor`] unless it is finite and not negative.
    pub fn new(floor: f64) -> Result<Self, ValidityError> {
        if floor.is_finite() && floor >= 0.0 {
            Ok(CertifiedValidator { floor })
        } else {
            Err(ValidityError::BadFloor(floor))
        }
    }

    fn certify(
        &self,
        c: &mut Checker<'_>,
        a: &State,
        a_clearance: f64,
        b: &State,
        min_step: f64,
        per_shape: bool,
    ) -> EdgeReport {
        let floor = self.floor;
        let report = |check, end_clearance| EdgeReport {
            check,
            end_clearance,
        };
        let space = c.space();
        let length = space.distance(a, b);
        if length <= 0.0 {
            return report(EdgeCheck::Free, a_clearance);
        }
        let min_step = min_step.max(length * MIN_STEP_OF_EDGE);
        let prefix_room = PREFIX_ROOM_PER_RADIUS * space.radius();
        let (mut t, mut last_good, mut last_d) = (0.0, 0.0, f64::NAN);
        // The last checked state with some room, where a kept prefix ends.
        let (mut roomy, mut roomy_d) = (0.0, f64::NAN);
        if per_shape {
            c.set_motion(a, b);
        }
        loop {
            // Each step is a fraction `dt` of the edge on which the clearance
            // provably stays at least `floor + (dt − u)·rate` a fraction `u`
            // further on. No need to look beyond the rest of the edge: the
            // cap lets the pair search stop early.
            let cap = 1.0 - t;
            let (dt, capped, rate, d, gain) = if t == 0.0 && a_clearance >= floor + min_step {
                // The known clearance, spent at the whole part's rate.
                let dt = (a_clearance - floor) / length;
                (dt, dt >= cap, length, a_clearance, a_clearance - floor)
            } else {
                let s = if t == 0.0 {
                    *a
                } else {
                    space.interpolate(a, b, t)
                };
                if per_shape {
                    // Per shape and per separating plane (see
                    // `Checker::step_capped`): the step proves the floor
                    // only, so the clearance known is the floor.
                    // Asked for a minimum step beyond the rest: near the
                    // edge's end the rest is below the rounding of a
                    // distance, and a bound asked for just the rest could
                    // fall short of it by rounding, step after step.
                    let ask = cap + min_step / length;
                    let (dt, _) = c.step_capped(&s, floor, ask);
                    (dt, dt >= cap, 0.0, floor, dt * length)
                } else {
                    // Every point moves at most `length` per unit of edge.
                    // (Asked above the need by the shrink factor: a capped
                    // answer then proves the rest of the edge.) Beside part
                    // meshes the bound may be a tenth short: a shorter step,
                    // for a query that skips the triangles.
                    let want = (cap * length + floor) / (1.0 - GJK_RELATIVE_TOLERANCE);
                    let (d, capped) = c.clearance_bound_capped(&s, want);
                    ((d - floor) / length, capped, length, d, d - floor)
                }
            };
            if capped {
                return report(EdgeCheck::Free, floor + (dt - cap) * rate);
            }
            if gain < min_step {
                return if roomy > 0.0 {
                    report(EdgeCheck::Prefix(roomy), roomy_d)
                } else if last_good > 0.0 {
                    report(EdgeCheck::Prefix(last_good), last_d)
                } else {
                    report(EdgeCheck::Blocked, f64::NAN)
                };
            }
            (last_good, last_d) = (t, d);
            // Room is judged by the step the state allows in the edge's own
            // metric (for the whole-part bound: its clearance); only where a
            // prefix ends depends on it, never a proof.
            if floor + dt * length >= prefix_room {
                (roomy, roomy_d) = (t, d);
            }
            t += dt;
            if t >= 1.0 {
                return report(EdgeCheck::Free, floor + (t - 1.0) * rate);
            }
        }
    }
}

impl MotionValidator for CertifiedValidator {
    // While planning, a step must gain at least `floor` of point
    // displacement, so an edge grazing an obstacle fails fast. Planning
    // keeps the whole-part bound: where a blocked edge's prefix ends
    // follows its clearance, and the per-shape and per-plane bounds
    // (which prove more, for fewer queries) moved those ends and with them
    // the raw paths, with no gain overall (measured on the SM-465).
    fn check(&self, c: &mut Checker<'_>, a: &State, a_clearance: f64, b: &State) -> EdgeReport {
        self.certify(c, a, a_clearance, b, self.floor, false)
    }

    // Post-processing only asks whether an edge is free: the per-shape and
    // per-plane bounds, with the planner's minimum step.
    fn check_free(&self, c: &mut Checker<'_>, a: &State, b: &State) -> bool {
        self.certify(c, a, f64::NAN, b, self.floor, true).check == EdgeCheck::Free
    }

    // A planned edge only guarantees `floor` between its own checked
    // states, so the re-check (whose states differ) accepts any step that
    // still keeps `floor`, down to a hundredth of it.
    fn verify(&self, c: &mut Checker<'_>, a: &State, b: &State) -> bool {
        let min_step = self.floor * 0.01;
        self.certify(c, a, f64::NAN, b, min_step, true).check == EdgeCheck::Free
            || self.certify(c, b, f64::NAN, a, min_step, true).check == EdgeCheck::Free
    }

    fn is_certified(&self) -> bool {
        true
    }

    fn floor(&self) -> Option<f64> {
        Some(self.floor)
    }

    fn describe(&self) -> String {
        format!(
            "certified (floor {} mm)",
            crate::geometry::fixed(self.floor * 1e3, 4)
        )
    }
}

/// States at most `resolution` (point displacement) apart are checked.
#[derive(Debug, Clone, PartialEq)]
pub struct DiscreteValidator {
    /// Largest step between checked states, in the state-space metric
    /// (metres).
    pub resolution: f64,
}

impl DiscreteValidator {
    /// `extent` is the state space's extent: the resolution must not ask
    /// for more than a billion checks across it.
    pub fn new(resolution: f64, extent: f64) -> Result<Self, ValidityError> {
        if !(resolution.is_finite() && resolution > 0.0) {
            return Err(ValidityError::BadResolution(resolution));
        }
        let min = extent * 1e-9;
        if resolution < min {
            return Err(ValidityError::ResolutionTooFine { resolution, min });
        }
        Ok(DiscreteValidator { resolution })
    }

    fn sweep(&self, c: &mut Checker<'_>, a: &State, b: &State) -> EdgeCheck {
        let space = c.space();
        let length = space.distance(a, b);
        let n = (length / self.resolution).ceil().max(1.0) as usize;
        let mut last_good = 0.0;
        for i in 1..=n {
            let t = i as f64 / n as f64;
            if !c.is_valid(&space.interpolate(a, b, t)) {
                return if last_good > 0.0 {
                    EdgeCheck::Prefix(last_good)
                } else {
                    EdgeCheck::Blocked
                };
            }
            last_good = t;
        }
        EdgeCheck::Free
    }
}

impl MotionValidator for DiscreteValidator {
    fn check(&self, c: &mut Checker<'_>, a: &State, _: f64, b: &State) -> EdgeReport {
        EdgeReport {
            check: self.sweep(c, a, b),
            end_clearance: f64::NAN,
        }
    }

    fn verify(&self, c: &mut Checker<'_>, a: &State, b: &State) -> bool {
        self.sweep(c, a, b) == EdgeCheck::Free
    }

    fn is_certified(&self) -> bool {
        false
    }

    fn describe(&self) -> String {
        format!(
            "discrete (resolution {} mm)",
            crate::geometry::fixed(self.resolution * 1e3, 4)
        )
    }
}
