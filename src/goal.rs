//! Goals own their predicate and their sampling, so planners never ask what
//! kind of goal they are working towards (OMPL's `GoalSampleableRegion`).

use std::fmt::Debug;

use nalgebra::{UnitQuaternion, Vector3};
use rand::{Rng, RngCore};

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

    /// How far `s` is from satisfying the goal, for reports (e.g. a path
    /// file whose last row was rounded just outside); `None` when it is
    /// satisfied or the goal cannot say.
    fn shortfall(&self, _checker: &Checker<'_>, _s: &State) -> Option<String> {
        None
    }

    /// For each unit direction `dirs[i]`, the least shift of `p` along it,
    /// at most `rooms[i]`, past which the goal holds (`None`: not within
    /// the room), when the goal knows them in closed form; `None` (the
    /// default): [`ways_out`] bisects its predicate instead. Answers must be
    /// checked: the goal holds at each shift given.
    fn exit_shifts(
        &self,
        _checker: &Checker<'_>,
        _p: &State,
        _dirs: &[Vector3<f64>],
        _rooms: &[f64],
    ) -> Option<Vec<Option<f64>>> {
        None
    }
}

/// The part's world box clear of the world's box grown by `margin`.
#[derive(Debug, Clone, PartialEq)]
pub struct ExtractedGoal {
    /// Growth of the world's box in metres before the part's box must clear
    /// it (not negative).
    pub margin: f64,
}

/// Fraction of region samples drawn with the `near` state's orientation: a
/// part pulled out without turning is what an engineer would do first.
const NEAR_ORIENTATION_SHARE: f64 = 0.5;

/// Fraction of region samples (with a `near` state) that take the shortest
/// straight way out from it: `near` moved along one axis, unturned, just
/// far enough to satisfy the goal. For a part that can be lifted out, a
/// goal tree rooted there connects at once.
const WAY_OUT_SHARE: f64 = 0.25;

impl Goal for ExtractedGoal {
    fn is_satisfied(&self, checker: &mut Checker<'_>, s: &State) -> bool {
        checker.outside_world(s, self.margin)
    }

    /// A translation moves the part's world box by itself, so the box
    /// clears the grown world box once it has passed one of its faces: on
    /// each axis the direction moves along, a difference of box faces over
    /// the direction's component; the least of those (plus a nudge past
    /// the strict inequality, a trillionth of the part's box, so that a
    /// problem scaled as a whole moves the same way). One box for all
    /// directions: along each the predicate flips once, and the shifted
    /// box is checked, not recomputed from the shapes.
    fn exit_shifts(
        &self,
        checker: &Checker<'_>,
        p: &State,
        dirs: &[Vector3<f64>],
        rooms: &[f64],
    ) -> Option<Vec<Option<f64>>> {
        let b = checker.part_box(p);
        let (lo, hi) = checker.world_box();
        let lo = lo.coords.add_scalar(-self.margin);
        let hi = hi.coords.add_scalar(self.margin);
        let mins = Vector3::new(b.mins.x, b.mins.y, b.mins.z);
        let maxs = Vector3::new(b.maxs.x, b.maxs.y, b.maxs.z);
        let clear =
            |v: Vector3<f64>| (0..3).any(|k| mins[k] + v[k] > hi[k] || maxs[k] + v[k] < lo[k]);
        let shift = |dir: &Vector3<f64>, room: f64| {
            let mut best = f64::INFINITY;
            for k in 0..3 {
                let gap = if dir[k] > 0.0 {
                    (hi[k] - mins[k]) / dir[k]
                } else if dir[k] < 0.0 {
                    (maxs[k] - lo[k]) / -dir[k]
                } else if mins[k] > hi[k] || maxs[k] < lo[k] {
                    // Already clear on an axis the shift keeps.
                    0.0
                } else {
                    continue;
                };
                best = best.min(gap.max(0.0));
            }
            let s = best * (1.0 + 1e-12) + (maxs - mins).norm() * 1e-12;
            (s.is_finite() && s <= room && clear(dir * s)).then_some(s)
        };
        Some(dirs.iter().zip(rooms).map(|(d, &r)| shift(d, r)).collect())
    }

    fn sample(
        &self,
        checker: &mut Checker<'_>,
        rng: &mut dyn RngCore,
        near: Option<&State>,
        tries: usize,
    ) -> Option<State> {
        let space = checker.space();
        if let Some(n) = near
            && rng.random::<f64>() < WAY_OUT_SHARE
        {
            let mut ways = ways_out(checker, self, n);
            ways.sort_by(|a, b| a.0.total_cmp(&b.0));
            // The shortest way half of the time, else any other.
            let pick = if ways.len() > 1 && rng.random::<bool>() {
                rng.random_range(1..ways.len())
            } else {
                0
            };
            if let Some(&(_, s)) = ways.get(pick)
                && checker.is_valid(&s)
            {
                return Some(s);
            }
        }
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
        format!(
            "extracted (margin {} m)",
            crate::geometry::show(self.margin)
        )
    }

    /// The least shift along a world axis that would take the part's box
    /// clear of the grown world box.
    fn shortfall(&self, checker: &Checker<'_>, s: &State) -> Option<String> {
        let b = checker.part_box(s);
        let (lo, hi) = checker.world_box();
        let (mut best, mut way) = (f64::INFINITY, "");
        for (k, (up, down)) in [("+x", "-x"), ("+y", "-y"), ("+z", "-z")]
            .into_iter()
            .enumerate()
        {
            for (gap, name) in [
                (hi[k] + self.margin - b.mins[k], up),
                (b.maxs[k] - (lo[k] - self.margin), down),
            ] {
                if gap < best {
                    (best, way) = (gap, name);
                }
            }
        }
        (best >= 0.0 && best.is_finite()).then(|| {
            format!(
                "its box is {} m short of clearing the world's box grown by {} m (along {way})",
                crate::geometry::fixed(best, 6),
                crate::geometry::show(self.margin)
            )
        })
    }
}

/// Within `position` metres (centre) and `angle` radians of `state`.
#[derive(Debug, Clone, PartialEq)]
pub struct PoseGoal {
    /// The goal state (the goal pose's centre and rotation).
    pub state: State,
    /// Largest centre distance from the goal state, in metres.
    pub position: f64,
    /// Largest rotation from the goal state, in radians (the state space's
    /// angle; in Euler mode the summed roll, pitch and yaw differences).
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
        format!(
            "pose (within {} m, {} rad)",
            crate::geometry::show(self.position),
            crate::geometry::show(self.angle)
        )
    }

    fn shortfall(&self, checker: &Checker<'_>, s: &State) -> Option<String> {
        let off = (s.centre - self.state.centre).norm();
        let turn = checker.space().angle_between(s, &self.state);
        (off > self.position || turn > self.angle).then(|| {
            format!(
                "it is {} m and {turn:.6} rad from the goal pose",
                crate::geometry::fixed(off, 6)
            )
        })
    }
}

/// Most distinct directions [`straight_directions`] gives (each way out
/// or escape costs a few queries).
const MAX_STRAIGHT_DIRECTIONS: usize = 48;

/// The directions a part at `p` may leave a tight spot along: ±x, ±y, ±z
/// of the world, then of the frames near the part
/// ([`Checker::nearby_frames`]: the part's own, its shapes', the nearby
/// obstacles'), for a peg in a tilted hole leaves along its own axis, not
/// a world axis; only those that move free position coordinates, each
/// once, at most `MAX_STRAIGHT_DIRECTIONS`.
pub fn straight_directions(checker: &Checker<'_>, p: &State) -> Vec<Vector3<f64>> {
    let free = checker.space().free_position();
    let mut dirs: Vec<Vector3<f64>> = Vec::with_capacity(12);
    let frames = std::iter::once(UnitQuaternion::identity()).chain(checker.nearby_frames(p));
    // Many shapes share a frame (a case's walls, a shaft's gears): each
    // distinct one is expanded once.
    let mut seen: Vec<UnitQuaternion<f64>> = Vec::new();
    'frames: for frame in frames {
        if seen
            .iter()
            .any(|q| q.coords.dot(&frame.coords).abs() > 1.0 - 1e-12)
        {
            continue;
        }
        seen.push(frame);
        for k in 0..3 {
            let axis = frame * Vector3::ith(k, 1.0);
            for dir in [axis, -axis] {
                // Locked coordinates must not move (up to rounding).
                let locked_move = (0..3).any(|k| !free[k] && dir[k].abs() > 1e-9);
                if !dir.iter().all(|c| c.is_finite()) {
                    continue;
                }
                if locked_move || dirs.iter().any(|d| d.dot(&dir) > 1.0 - 1e-9) {
                    continue;
                }
                if dirs.len() == MAX_STRAIGHT_DIRECTIONS {
                    break 'frames;
                }
                dirs.push(dir);
            }
        }
    }
    dirs
}

/// `p` moved along each of its [`straight_directions`] by the smallest
/// shift that satisfies `goal`, within the space's bounds: (shift, state).
pub fn ways_out(checker: &mut Checker<'_>, goal: &dyn Goal, p: &State) -> Vec<(f64, State)> {
    let space = checker.space();
    let dirs = straight_directions(checker, p);
    let rooms: Vec<f64> = dirs
        .iter()
        .map(|d| space.room_along(&p.centre, d))
        .collect();
    let at = |dir: &Vector3<f64>, s: f64| State {
        centre: p.centre + dir * s,
        ..*p
    };
    if let Some(shifts) = goal.exit_shifts(checker, p, &dirs, &rooms) {
        return dirs
            .iter()
            .zip(shifts)
            .filter_map(|(d, s)| s.map(|s| (s, at(d, s))))
            .collect();
    }
    dirs.iter()
        .zip(&rooms)
        .filter_map(|(&dir, &room)| shortest_shift(checker, goal, p, dir, room))
        .collect()
}

/// `p` moved by the smallest shift along `dir` (at most `room`) that
/// satisfies the goal, by bisection, or `None` when even `room` does not.
/// (A goal whose predicate flips more than once along a line gets some
/// boundary point, still satisfied.)
fn shortest_shift(
    checker: &mut Checker<'_>,
    goal: &dyn Goal,
    p: &State,
    dir: Vector3<f64>,
    room: f64,
) -> Option<(f64, State)> {
    let at = |s: f64| State {
        centre: p.centre + dir * s,
        ..*p
    };
    if !(room > 0.0 && room.is_finite() && goal.is_satisfied(checker, &at(room))) {
        return None;
    }
    let (mut lo, mut hi) = (0.0, room);
    // 24 halvings: ~1e-7 of the room, far below any goal tolerance.
    for _ in 0..24 {
        let mid = 0.5 * (lo + hi);
        if goal.is_satisfied(checker, &at(mid)) {
            hi = mid;
        } else {
            lo = mid;
        }
    }
    Some((hi, at(hi)))
}
