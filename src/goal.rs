//! Goals own their predicate and their sampling, so planners never ask what
//! kind of goal they are working towards (OMPL's `GoalSampleableRegion`).

use std::fmt::Debug;

use rand::RngCore;

use crate::space::State;
use crate::validity::Checker;

/// Where a path must end.
pub trait Goal: Debug + Send + Sync {
    /// Does `s` satisfy the goal? (Validity is checked separately.)
    fn is_satisfied(&self, checker: &mut Checker<'_>, s: &State) -> bool;

    /// A valid state in the goal, after at most `tries` candidates. `near`
    /// asks for a state cheap to reach from there (a region samples around
    /// its orientation first); `None` when nothing valid was found.
    fn sample(
        &self,
        checker: &mut Checker<'_>,
        rng: &mut dyn RngCore,
        near: Option<&State>,
        tries: usize,
    ) -> Option<State>;

    /// The one state of a single-state goal (a pose); `None` for regions.
    fn target(&self) -> Option<State> {
        None
    }

    /// Whether the goal holds many states (planners may root several goal
    /// trees, and a path's end may move within it).
    fn is_region(&self) -> bool {
        self.target().is_none()
    }

    /// A short description for reports, e.g. `extracted (margin 0.01 m)`.
    fn describe(&self) -> String;
}

/// The part's world box clear of the world's box grown by `margin`.
#[derive(Debug, Clone, PartialEq)]
pub struct ExtractedGoal {
    pub margin: f64,
}

/// Fraction of region samples drawn with the `near` state's orientation: a
/// part pulled out without turning is what an engineer would do first.
const NEAR_ORIENTATION_SHARE: f64 = 0.5;

impl Goal for ExtractedGoal {
    fn is_satisfied(&self, checker: &mut Checker<'_>, s: &State) -> bool {
        checker.outside_world(s, self.margin)
    }

    fn sample(
        &self,
        checker: &mut Checker<'_>,
        rng: &mut dyn RngCore,
        near: Option<&State>,
        tries: usize,
    ) -> Option<State> {
        let space = checker.space();
        (0..tries).find_map(|_| {
            let mut s = space.sample(rng);
            if let Some(n) = near
                && rand::Rng::random::<f64>(rng) < NEAR_ORIENTATION_SHARE
            {
                s = space.with_orientation_of(&s, n);
            }
            (self.is_satisfied(checker, &s) && checker.is_valid(&s)).then_some(s)
        })
    }

    fn describe(&self) -> String {
        format!("extracted (margin {} m)", self.margin)
    }
}

/// Within `position` metres (centre) and `angle` radians of `state`.
#[derive(Debug, Clone, PartialEq)]
pub struct PoseGoal {
    pub state: State,
    pub position: f64,
    pub angle: f64,
}

impl Goal for PoseGoal {
    fn is_satisfied(&self, checker: &mut Checker<'_>, s: &State) -> bool {
        (s.centre - self.state.centre).norm() <= self.position
            && checker.space().angle_between(s, &self.state) <= self.angle
    }

    fn sample(
        &self,
        _checker: &mut Checker<'_>,
        _rng: &mut dyn RngCore,
        _near: Option<&State>,
        _tries: usize,
    ) -> Option<State> {
        // Its validity is established once, when the problem is built.
        Some(self.state)
    }

    fn target(&self) -> Option<State> {
        Some(self.state)
    }

    fn describe(&self) -> String {
        format!("pose (within {} m, {} rad)", self.position, self.angle)
    }
}
