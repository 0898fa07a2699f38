//! Validity checking (is this state free?) and, through a
//! [`MotionValidator`], motion validation (is this edge free?), with query
//! counters. The checker owns the per-query scratch; the world and the part
//! it reads are shared and immutable.

mod motion;

use std::sync::Arc;

pub use motion::{CertifiedValidator, DiscreteValidator, MotionValidator, ValidityError};

use crate::collision::{QueryScratch, RigidPart, STEP_GJK_BUDGET, Shape};
use crate::space::{Rotations, State, StateSpace};
use crate::world::{EdgeMotion, World};
use parry3d_f64::math::{Pose, Vector};

/// Relative convergence tolerance of parry's GJK, sqrt(10·ε); every
/// distance is shrunk by it before it is trusted.
pub const GJK_RELATIVE_TOLERANCE: f64 = crate::collision::GJK_EPS_REL;

/// Default clearance floor of certified edges, as a fraction of the part's
/// radius (0.1 mm for the SM-465 mainshaft): far above the numerical error
/// of f64 GJK near contact, small against any gap worth planning through.
pub const FLOOR_PER_RADIUS: f64 = 2.6e-4;

/// Default resolution of discrete edges, as a fraction of the part's radius
/// (1 mm for the SM-465 mainshaft).
pub const RESOLUTION_PER_RADIUS: f64 = 2.6e-3;

/// Clearance a kept prefix should end with when the edge offers it, as a
/// fraction of the part's radius (5 mm for the SM-465 mainshaft): a node
/// pressed against an obstacle can hardly be extended again.
pub const PREFIX_ROOM_PER_RADIUS: f64 = 0.013;

/// How edges are validated: the configuration a [`MotionValidator`] is
/// built from ([`EdgeMode::validator`]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum EdgeMode {
    /// Proven free: cover the edge with intervals on which no point of the
    /// part can move further than the clearance at the interval's start,
    /// keeping at least `floor` everywhere.
    Certified {
        /// Clearance in metres that every state of a certified edge keeps (0:
        /// only proven not to touch).
        floor: f64,
    },
    /// States at most `resolution` (point displacement) apart are checked.
    Discrete {
        /// Largest step between checked states, in the state-space metric
        /// (metres; bounds every point's displacement).
        resolution: f64,
    },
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
    /// How far the edge is free.
    pub check: EdgeCheck,
    /// Lower bound on the clearance at the edge's end (`Free`) or at the
    /// prefix's end (`Prefix`); NaN when unknown.
    pub end_clearance: f64,
}

/// Query counters, reported in the summary.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, serde::Serialize)]
pub struct QueryCounts {
    /// Collision (boolean intersection) queries of the part against the
    /// world.
    pub collision: u64,
    /// Distance (clearance) queries of the part against the world.
    pub distance: u64,
}

impl QueryCounts {
    /// Queries made since `before` was taken.
    pub fn since(&self, before: &QueryCounts) -> QueryCounts {
        QueryCounts {
            collision: self.collision - before.collision,
            distance: self.distance - before.distance,
        }
    }

    /// Collision and distance queries together.
    pub fn total(&self) -> u64 {
        self.collision + self.distance
    }
}

/// Validity and motion checker for one planning query.
pub struct Checker<'a> {
    world: &'a World,
    part: &'a RigidPart,
    space: &'a StateSpace,
    validator: Arc<dyn MotionValidator>,
    scratch: QueryScratch,
    /// The edge last given to `set_motion`, with the part's per-shape
    /// reaches (about the pivot, at most the space's radius, and about
    /// each shape's own origin).
    motion: EdgeMotion,
    /// Queries this checker has made so far.
    pub counts: QueryCounts,
    /// Whether a mesh is among the part's or the world's shapes.
    meshes: bool,
    /// Whether a mesh is among the part's shapes.
    part_meshes: bool,
}

impl EdgeMode {
    /// The validator for this mode (parameters checked when the problem is
    /// set up, see `Setup`).
    pub fn validator(&self) -> Arc<dyn MotionValidator> {
        match *self {
            EdgeMode::Certified { floor } => Arc::new(CertifiedValidator { floor }),
            EdgeMode::Discrete { resolution } => Arc::new(DiscreteValidator { resolution }),
        }
    }
}

impl<'a> Checker<'a> {
    /// A checker whose edges are validated as `mode` says (parameters not
    /// checked; see [`CertifiedValidator::new`] and
    /// [`DiscreteValidator::new`] for checked ones).
    pub fn new(
        world: &'a World,
        part: &'a RigidPart,
        space: &'a StateSpace,
        mode: EdgeMode,
    ) -> Self {
        Self::with_validator(world, part, space, mode.validator())
    }

    /// A checker whose edges `validator` checks.
    pub fn with_validator(
        world: &'a World,
        part: &'a RigidPart,
        space: &'a StateSpace,
        validator: Arc<dyn MotionValidator>,
    ) -> Self {
        // The part's own reaches are about its centre; about any other
        // pivot only the space's radius is known to bound them.
        let reach = if space.pivot() == part.centre() {
            part.shape_reach()
                .iter()
                .map(|r| r.min(space.radius()))
                .collect()
        } else {
            vec![space.radius(); part.shapes().len()]
        };
        let own = part
            .shapes()
            .iter()
            .map(|s| s.shape.reach_from(&Pose::IDENTITY, Vector::ZERO))
            .collect();
        let is_mesh = |s: &Shape| matches!(s, Shape::Mesh(_));
        let part_meshes = part.shapes().iter().any(|s| is_mesh(&s.shape));
        let meshes = part_meshes || world.shapes().iter().any(|s| is_mesh(&s.shape));
        Checker {
            meshes,
            part_meshes,
            world,
            part,
            space,
            validator,
            scratch: QueryScratch::new(),
            motion: EdgeMotion {
                reach,
                own,
                pivot: space.pivot(),
                ..EdgeMotion::default()
            },
            counts: QueryCounts::default(),
        }
    }

    /// The state space the checker's states belong to.
    pub fn space(&self) -> &'a StateSpace {
        self.space
    }

    /// The edge validator the checker uses.
    pub fn validator(&self) -> &Arc<dyn MotionValidator> {
        &self.validator
    }

    /// The same world, part and space with another edge validator (fresh
    /// scratch and counters).
    pub fn with_other_validator(&self, validator: Arc<dyn MotionValidator>) -> Checker<'a> {
        Checker::with_validator(self.world, self.part, self.space, validator)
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
    pub fn clearance_capped(&mut self, s: &State, cap: f64) -> (f64, bool) {
        self.counts.distance += 1;
        let d = self
            .world
            .distance(self.part, &self.space.root_pose(s), cap, &mut self.scratch);
        (d * (1.0 - GJK_RELATIVE_TOLERANCE), d >= cap)
    }

    /// [`Self::clearance_capped`] by [`World::distance_bound`]: a proven
    /// lower bound up to a tenth short beside part meshes, for growing
    /// trees, and for the clearance report's skips (never for a value reported).
    pub fn clearance_bound_capped(&mut self, s: &State, cap: f64) -> (f64, bool) {
        self.counts.distance += 1;
        let d =
            self.world
                .distance_bound(self.part, &self.space.root_pose(s), cap, &mut self.scratch);
        (d * (1.0 - GJK_RELATIVE_TOLERANCE), d >= cap)
    }

    /// For the motion from `s` along the edge last given to
    /// [`Self::set_motion`], `a`–`b`: the largest fraction `dt` of the edge
    /// such that every shape of the part provably keeps at least `floor` of
    /// clearance while the part moves `dt` of the edge from `s`, and
    /// whether `dt` reached `cap` (the query stopped there). The proofs are
    /// in [`World::step_bound`]; `dt` bounds the progress, not the
    /// clearance at `s` (sliding along a wall, a thin gap lasts long).
    ///
    /// GJK's distances are trusted shrunk by `1 − tol`: the step of
    /// `(1 − tol)·d − floor` is `(1 − tol)·(d − floor/(1 − tol))`, the
    /// world's step bound with margin `floor/(1 − tol)`, shrunk by
    /// `1 − tol` (for gaps along a plane as for distances).
    pub fn step_capped(&mut self, s: &State, floor: f64, cap: f64) -> (f64, bool) {
        self.step_capped_within(s, floor, cap, STEP_GJK_BUDGET)
    }

    /// [`Self::step_capped`] with mesh pairs allowed `gjk_budget` GJK calls
    /// for their triangle-by-triangle bound (see [`STEP_GJK_BUDGET`]): more
    /// where one step stands for many queries, as where the clearance
    /// report tries to skip the rest of an edge.
    pub fn step_capped_within(
        &mut self,
        s: &State,
        floor: f64,
        cap: f64,
        gjk_budget: u32,
    ) -> (f64, bool) {
        self.counts.distance += 1;
        let keep = 1.0 - GJK_RELATIVE_TOLERANCE;
        let raw_cap = cap / keep;
        let t = self.world.step_bound(
            self.part,
            &self.space.root_pose(s),
            &self.motion,
            (floor / keep, raw_cap),
            gjk_budget,
            &mut self.scratch,
        );
        (t * keep, t >= raw_cap)
    }

    /// Sets the motion [`Self::step_capped`] bounds, the edge from `a` to
    /// `b` (once per edge: the angle costs an atan2). Per shape, points
    /// within `reach_i` of the pivot move at most `|Δcentre| +
    /// reach_i·angle` per unit of edge; the centre moves linearly and a
    /// slerp turns about one fixed world axis (that of `b·a⁻¹`).
    pub fn set_motion(&mut self, a: &State, b: &State) {
        let shift = b.centre - a.centre;
        let angle = self.space.angle_between(a, b);
        let m = &mut self.motion;
        m.shift = Vector::new(shift.x, shift.y, shift.z);
        m.angle = angle;
        // Near a half turn slerp's axis is ill-conditioned (and opposite
        // rotations take a fallback path): any axis is assumed then.
        m.axis = match self.space.rotations() {
            Rotations::Full if angle < std::f64::consts::PI * 0.99 => (b.rotation
                * a.rotation.inverse())
            .axis()
            .map(|u| Vector::new(u.x, u.y, u.z)),
            _ => None,
        };
        // Rates are kept positive (a shape that does not move keeps its
        // clearance, and a tiny rate still asks for it to exceed the
        // floor): a larger rate only shortens the step.
        let norm = shift.norm();
        let least = (norm + self.space.radius() * angle) * 1e-12 + f64::MIN_POSITIVE;
        m.rates.clear();
        m.rates
            .extend(m.reach.iter().map(|r| (norm + r * angle).max(least)));
    }

    /// Whether a mesh is among the part's or the world's shapes. (A
    /// certified step beside a mesh costs some twenty collision queries, one
    /// among primitives a few: how many cheap pre-checks pay depends on it.)
    pub fn has_meshes(&self) -> bool {
        self.meshes
    }

    /// Whether a mesh is among the part's shapes: only then may
    /// [`Self::clearance_bound_capped`] answer without the exact distance.
    pub fn part_has_meshes(&self) -> bool {
        self.part_meshes
    }

    /// Checks the edge from `a` (assumed valid) to `b`.
    pub fn check_edge(&mut self, a: &State, b: &State) -> EdgeCheck {
        self.check_edge_from(a, f64::NAN, b).check
    }

    /// Checks the edge from `a`, whose clearance is known to be at least
    /// `a_clearance` (NaN: unknown), to `b`. A tree node's clearance is
    /// known from the edge that made it, which saves a query per extension.
    pub fn check_edge_from(&mut self, a: &State, a_clearance: f64, b: &State) -> EdgeReport {
        let v = Arc::clone(&self.validator);
        v.check(self, a, a_clearance, b)
    }

    /// Is the edge from `a` to `b` free? What post-processing asks of a
    /// candidate edge (no prefix, no end clearance).
    pub fn edge_is_free(&mut self, a: &State, b: &State) -> bool {
        let v = Arc::clone(&self.validator);
        v.check_free(self, a, b)
    }

    /// Re-validates an accepted edge, in either direction (the validator's
    /// own rule; for certified edges a proof that it is free).
    pub fn verify_edge(&mut self, a: &State, b: &State) -> bool {
        let v = Arc::clone(&self.validator);
        v.verify(self, a, b)
    }

    /// Links of the part touching the world at `s`, as (part link, world link).
    pub fn contacts(&self, s: &State) -> Vec<(String, String)> {
        self.world.contacts(self.part, &self.space.root_pose(s))
    }

    /// The part's world box at `s`.
    pub fn part_box(&self, s: &State) -> parry3d_f64::bounding_volume::Aabb {
        self.part.world_aabb(&self.space.root_pose(s))
    }

    /// Rotations of the frames near the part at `s` whose axes a straight
    /// way out may follow: the root link's, each part shape's, and each
    /// world shape's whose box comes within a tenth of the part's radius
    /// of the part's box (the walls of the hole it stands in), in that
    /// order; a mesh adds its surface's principal axes. A CAD part's own
    /// frame need not follow its shape, nor a block's frame its hole:
    /// their shapes' frames, or a mesh's axes, usually do.
    pub fn nearby_frames(&self, s: &State) -> Vec<nalgebra::UnitQuaternion<f64>> {
        let root = self.space.root_pose(s).rotation;
        let mut out: Vec<_> = self.part_frames().into_iter().map(|r| root * r).collect();
        out.extend(self.world_frames_near(s));
        out
    }

    /// The obstacles.
    pub fn world(&self) -> &'a World {
        self.world
    }

    /// The part.
    pub fn part(&self) -> &'a RigidPart {
        self.part
    }

    /// The part's symmetries about the space's pivot, as root-frame
    /// rotations `A`: a state's rotation `R` and `R·A` put the part's
    /// points in the same place (see `RigidPart::symmetries_about`).
    pub fn part_symmetries(&self) -> Vec<nalgebra::UnitQuaternion<f64>> {
        let p = self.space.pivot();
        self.part
            .symmetries_about(Vector::new(p.x, p.y, p.z))
            .into_iter()
            .map(|a| {
                let m = nalgebra::Matrix3::from_column_slice(&a.to_cols_array());
                nalgebra::UnitQuaternion::from_matrix(&m)
            })
            .collect()
    }

    /// The part's own frames as rotations in its root link's frame: the
    /// root's (the identity), then each shape's (a mesh adds its
    /// surface's principal axes).
    pub fn part_frames(&self) -> Vec<nalgebra::UnitQuaternion<f64>> {
        let mut out = vec![nalgebra::UnitQuaternion::identity()];
        for p in self.part.shapes() {
            out.extend(shape_frames(&p.shape, p.pose.rotation));
        }
        out
    }

    /// World rotations of the frames of the world shapes whose boxes come
    /// within a tenth of the part's radius of its box at `s` (a mesh adds
    /// its surface's principal axes).
    pub fn world_frames_near(&self, s: &State) -> Vec<nalgebra::UnitQuaternion<f64>> {
        let b = self.part_box(s);
        let grow = 0.1 * self.part.radius();
        let mut out = Vec::new();
        for w in self.world.shapes() {
            let near = (0..3)
                .all(|k| w.aabb.mins[k] <= b.maxs[k] + grow && w.aabb.maxs[k] >= b.mins[k] - grow);
            if near {
                out.extend(shape_frames(&w.shape, w.pose.rotation));
            }
        }
        out
    }

    /// The world's box (all obstacles).
    pub fn world_box(&self) -> (nalgebra::Point3<f64>, nalgebra::Point3<f64>) {
        self.world.bounds()
    }

    /// Is the part's box clear of the world's box grown by `margin`?
    pub fn outside_world(&self, s: &State, margin: f64) -> bool {
        let aabb = self.part.world_aabb(&self.space.root_pose(s));
        let (lo, hi) = self.world.bounds();
        (0..3).any(|i| aabb.mins[i] > hi[i] + margin || aabb.maxs[i] < lo[i] - margin)
    }
}

/// A shape's frame as a rotation, and a mesh's principal axes in the same
/// frame as the shape's.
fn shape_frames(
    shape: &Shape,
    r: parry3d_f64::math::Rotation,
) -> impl Iterator<Item = nalgebra::UnitQuaternion<f64>> {
    let r = nalgebra::UnitQuaternion::new_normalize(nalgebra::Quaternion::new(r.w, r.x, r.y, r.z));
    let principal = match shape {
        Shape::Mesh(m) => Some(r * m.principal_axes()),
        Shape::Convex(_) => None,
    };
    std::iter::once(r).chain(principal)
}
