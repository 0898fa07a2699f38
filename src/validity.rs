//! Validity checking (is this state free?) and motion validation (is this
//! edge free?), with query counters. The checker owns the per-query scratch;
//! the world and the part it reads are shared and immutable.

use crate::collision::{QueryScratch, RigidPart};
use crate::space::{State, StateSpace};
use crate::world::World;

/// Relative convergence tolerance of parry's GJK, sqrt(10·ε); every
/// distance is shrunk by it before it is trusted.
pub const GJK_RELATIVE_TOLERANCE: f64 = crate::collision::GJK_EPS_REL;

/// Default clearance floor of certified edges (metres): far above the
/// numerical error of GJK near contact (~1e-5 m in f32, which is why the
/// queries run in f64).
pub const DEFAULT_FLOOR: f64 = 1e-4;

/// Clearance a kept prefix should end with, when the edge offers it (m).
pub const PREFIX_ROOM: f64 = 0.005;

/// How edges are validated.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum EdgeMode {
    /// Proven free: cover the edge with intervals on which no point of the
    /// part can move further than the clearance at the interval's start,
    /// keeping at least `floor` everywhere.
    Certified { floor: f64 },
    /// States at most `resolution` (point displacement) apart are checked.
    Discrete { resolution: f64 },
}

/// How far an edge got.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum EdgeCheck {
    /// The whole edge is free.
    Free,
    /// Free from the start up to this fraction (> 0), blocked beyond.
    Prefix(f64),
    /// Blocked at once.
    Blocked,
}

/// An edge check and what it learnt about the clearance where it ended.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct EdgeReport {
    pub check: EdgeCheck,
    /// Lower bound on the clearance at the edge's end (`Free`) or at the
    /// prefix's end (`Prefix`); NaN when unknown.
    pub end_clearance: f64,
}

/// Query counters, reported in the summary.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, serde::Serialize)]
pub struct QueryCounts {
    pub collision: u64,
    pub distance: u64,
}

/// Validity and motion checker for one planning query.
pub struct Checker<'a> {
    world: &'a World,
    part: &'a RigidPart,
    space: &'a StateSpace,
    mode: EdgeMode,
    scratch: QueryScratch,
    pub counts: QueryCounts,
}

impl<'a> Checker<'a> {
    pub fn new(
        world: &'a World,
        part: &'a RigidPart,
        space: &'a StateSpace,
        mode: EdgeMode,
    ) -> Self {
        Checker {
            world,
            part,
            space,
            mode,
            scratch: QueryScratch::new(),
            counts: QueryCounts::default(),
        }
    }

    pub fn space(&self) -> &'a StateSpace {
        self.space
    }

    pub fn mode(&self) -> EdgeMode {
        self.mode
    }

    /// In bounds and not touching the world.
    pub fn is_valid(&mut self, s: &State) -> bool {
        if !self.space.in_bounds(s) {
            return false;
        }
        self.counts.collision += 1;
        !self
            .world
            .in_collision(self.part, &self.space.root_pose(s), &mut self.scratch)
    }

    /// Proven lower bound on the clearance of a state, capped at `cap`.
    pub fn clearance(&mut self, s: &State, cap: f64) -> f64 {
        self.clearance_capped(s, cap).0
    }

    /// The clearance, and whether it is at least `cap` (the query stopped
    /// there).
    fn clearance_capped(&mut self, s: &State, cap: f64) -> (f64, bool) {
        self.counts.distance += 1;
        let d = self
            .world
            .distance(self.part, &self.space.root_pose(s), cap, &mut self.scratch);
        (d * (1.0 - GJK_RELATIVE_TOLERANCE), d >= cap)
    }

    /// Checks the edge from `a` (assumed valid) to `b`.
    pub fn check_edge(&mut self, a: &State, b: &State) -> EdgeCheck {
        self.check_edge_from(a, f64::NAN, b).check
    }

    /// Checks the edge from `a`, whose clearance is known to be at least
    /// `a_clearance` (NaN: unknown), to `b`. A tree node's clearance is
    /// known from the edge that made it, which saves a query per extension.
    pub fn check_edge_from(&mut self, a: &State, a_clearance: f64, b: &State) -> EdgeReport {
        match self.mode {
            // While planning, a step must gain at least `floor` of point
            // displacement, so an edge grazing an obstacle fails fast.
            EdgeMode::Certified { floor } => self.certify(a, a_clearance, b, floor, floor),
            EdgeMode::Discrete { resolution } => EdgeReport {
                check: self.discrete(a, b, resolution),
                end_clearance: f64::NAN,
            },
        }
    }

    /// Re-validates an accepted edge, in either direction. A planned edge
    /// only guarantees `floor` between its own checked states, so the
    /// re-check (whose states differ) accepts any step that still keeps
    /// `floor`, down to a hundredth of it.
    pub fn verify_edge(&mut self, a: &State, b: &State) -> bool {
        match self.mode {
            EdgeMode::Certified { floor } => {
                self.certify(a, f64::NAN, b, floor, floor * 0.01).check == EdgeCheck::Free
                    || self.certify(b, f64::NAN, a, floor, floor * 0.01).check == EdgeCheck::Free
            }
            EdgeMode::Discrete { resolution } => self.discrete(a, b, resolution) == EdgeCheck::Free,
        }
    }

    fn certify(
        &mut self,
        a: &State,
        a_clearance: f64,
        b: &State,
        floor: f64,
        min_step: f64,
    ) -> EdgeReport {
        let report = |check, end_clearance| EdgeReport {
            check,
            end_clearance,
        };
        let length = self.space.distance(a, b);
        if length <= 0.0 {
            return report(EdgeCheck::Free, a_clearance);
        }
        let (mut t, mut last_good, mut last_d) = (0.0, 0.0, f64::NAN);
        // The last checked state with some room, where a kept prefix ends:
        // a node pressed against an obstacle can hardly be extended again.
        let (mut roomy, mut roomy_d) = (0.0, f64::NAN);
        loop {
            // No need to know the clearance beyond what the rest of the edge
            // uses: the cap lets GJK and the pair loop stop early. (Asked
            // above the need by the shrink factor: a capped answer then
            // proves the rest of the edge.)
            let cap = ((1.0 - t) * length + floor) / (1.0 - GJK_RELATIVE_TOLERANCE);
            let (d, capped) = if t == 0.0 && a_clearance >= floor + min_step {
                (a_clearance, a_clearance >= cap)
            } else {
                let s = if t == 0.0 {
                    *a
                } else {
                    self.space.interpolate(a, b, t)
                };
                self.clearance_capped(&s, cap)
            };
            if capped {
                return report(EdgeCheck::Free, d - (1.0 - t) * length);
            }
            if d < floor + min_step {
                return if roomy > 0.0 {
                    report(EdgeCheck::Prefix(roomy), roomy_d)
                } else if last_good > 0.0 {
                    report(EdgeCheck::Prefix(last_good), last_d)
                } else {
                    report(EdgeCheck::Blocked, f64::NAN)
                };
            }
            (last_good, last_d) = (t, d);
            if d >= PREFIX_ROOM {
                (roomy, roomy_d) = (t, d);
            }
            // Every state within (d - floor) of s, in point displacement,
            // keeps at least `floor` of clearance.
            t += (d - floor) / length;
            if t >= 1.0 {
                return report(EdgeCheck::Free, d - (1.0 - last_good) * length);
            }
        }
    }

    fn discrete(&mut self, a: &State, b: &State, resolution: f64) -> EdgeCheck {
        let length = self.space.distance(a, b);
        let n = (length / resolution).ceil().max(1.0) as usize;
        let mut last_good = 0.0;
        for i in 1..=n {
            let t = i as f64 / n as f64;
            if !self.is_valid(&self.space.interpolate(a, b, t)) {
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

    /// Links of the part touching the world at `s`, as (part link, world link).
    pub fn contacts(&self, s: &State) -> Vec<(String, String)> {
        self.world.contacts(self.part, &self.space.root_pose(s))
    }

    /// Is the part's box clear of the world's box grown by `margin`?
    pub fn outside_world(&self, s: &State, margin: f64) -> bool {
        let aabb = self.part.world_aabb(&self.space.root_pose(s));
        let (lo, hi) = self.world.bounds();
        (0..3).any(|i| aabb.mins[i] > hi[i] + margin || aabb.maxs[i] < lo[i] - margin)
    }
}
