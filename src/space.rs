//! The SE(3) state space of a rigid part: sampling, distance and
//! interpolation of poses about the part's own centre.
//!
//! A state is the world position of the part's centre and its rotation, so
//! rotating a state turns the part in place. The distance
//! `|Δcentre| + r·angle` (r: the part's radius about its centre) bounds how
//! far any point of the part moves along the interpolated motion, which is
//! what the certified edge checker relies on.

use std::f64::consts::{PI, TAU};

use nalgebra::{Isometry3, Point3, Translation3, UnitQuaternion, Vector3};
use rand::Rng;

use crate::geometry::{MAX_COORDINATE, within_limit};

/// Absolute rounding allowance (radians) of [`StateSpace::angle_lower_bound`]
/// for the angle it bounds.
const ANGLE_ROUNDING: f64 = 1e-14;
/// Allowance for the rounding of a dot product of unit quaternions (each
/// normalised within a few ulps) as the cosine of their half angle.
const COS_ROUNDING: f64 = 1e-15;

/// A pose of the part: centre position (world) and rotation. `angles` holds
/// roll, pitch, yaw in Euler mode (see [`Rotations::Euler`]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct State {
    /// World-frame position of the part's centre (the space's pivot), in
    /// metres.
    pub centre: Vector3<f64>,
    /// Orientation of the root link in the world frame (the part turns about
    /// its centre).
    pub rotation: UnitQuaternion<f64>,
    /// Fixed-axis roll, pitch, yaw in radians, the source of `rotation` in
    /// Euler mode; unused (usually zero) in a [`Rotations::Full`] space.
    pub angles: [f64; 3],
}

/// Which rotations the planner may use.
#[derive(Debug, Clone, PartialEq)]
pub enum Rotations {
    /// All of SO(3): uniform sampling, slerp.
    Full,
    /// Fixed-axis roll, pitch, yaw, some of them locked at the start value;
    /// angles interpolate linearly (wrapped), as the seed study searched.
    Euler {
        /// Which of roll, pitch, yaw may change; a locked angle keeps the
        /// start's value.
        free: [bool; 3],
    },
}

/// Bounds and metric of the search.
#[derive(Debug, Clone)]
pub struct StateSpace {
    /// The part's centre in its root-link frame (the pivot).
    pivot: Point3<f64>,
    radius: f64,
    lower: Vector3<f64>,
    upper: Vector3<f64>,
    /// Free translation axes; locked ones keep the start's value.
    free_position: [bool; 3],
    rotations: Rotations,
    start: State,
}

/// Why bounds cannot make a state space.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum SpaceError {
    /// A bound is NaN, infinite or beyond [`MAX_COORDINATE`] metres.
    #[error("the bounds' {axis} bound {value} is not finite or is beyond the model's limit of {limit} m", limit = crate::geometry::show(MAX_COORDINATE), value = crate::geometry::show(*.value))]
    BoundBeyondLimit {
        /// The axis, `'x'`, `'y'` or `'z'`.
        axis: char,
        /// The offending bound, in metres.
        value: f64,
    },
    /// A minimum is not below its maximum, so no centre fits.
    #[error("the bounds' minimum {axis} {min} is not below their maximum {max}")]
    EmptyBounds {
        /// The axis, `'x'`, `'y'` or `'z'`.
        axis: char,
        /// The minimum given, in metres.
        min: f64,
        /// The maximum given, in metres.
        max: f64,
    },
    /// The part's radius is zero, negative or not finite.
    #[error("the part's radius {0} is not positive and finite")]
    BadRadius(f64),
}

impl StateSpace {
    /// [`Self::new`] for bounds that come from users or from the world:
    /// finite, within [`MAX_COORDINATE`], and of positive width on every
    /// axis, so uniform sampling inside them is always defined.
    pub fn checked(
        pivot: Point3<f64>,
        radius: f64,
        bounds: (Vector3<f64>, Vector3<f64>),
        free_position: [bool; 3],
        rotations: Rotations,
        start: State,
    ) -> Result<Self, SpaceError> {
        for (i, axis) in ['x', 'y', 'z'].into_iter().enumerate() {
            let (min, max) = (bounds.0[i], bounds.1[i]);
            for value in [min, max] {
                if !within_limit(value) {
                    return Err(SpaceError::BoundBeyondLimit { axis, value });
                }
            }
            if min >= max {
                return Err(SpaceError::EmptyBounds { axis, min, max });
            }
        }
        if !(radius.is_finite() && radius > 0.0) {
            return Err(SpaceError::BadRadius(radius));
        }
        Ok(Self::new(
            pivot,
            radius,
            bounds,
            free_position,
            rotations,
            start,
        ))
    }

    /// `radius` must bound the distance from `pivot` to every point of the part.
    pub fn new(
        pivot: Point3<f64>,
        radius: f64,
        bounds: (Vector3<f64>, Vector3<f64>),
        free_position: [bool; 3],
        rotations: Rotations,
        start: State,
    ) -> Self {
        StateSpace {
            pivot,
            radius,
            lower: bounds.0,
            upper: bounds.1,
            free_position,
            rotations,
            start,
        }
    }

    /// The part's radius about its centre, in metres: it weighs rotation
    /// against translation in [`Self::distance`].
    pub fn radius(&self) -> f64 {
        self.radius
    }

    /// The part's centre in its root-link frame: the point states place and
    /// rotate about.
    pub fn pivot(&self) -> Point3<f64> {
        self.pivot
    }

    /// The (minimum, maximum) corners of the box the centre may be in, world
    /// frame, metres.
    pub fn bounds(&self) -> (Vector3<f64>, Vector3<f64>) {
        (self.lower, self.upper)
    }

    /// Which centre coordinates may change (locked ones keep the start's).
    pub fn free_position(&self) -> [bool; 3] {
        self.free_position
    }

    /// Which rotations states may have.
    pub fn rotations(&self) -> &Rotations {
        &self.rotations
    }

    /// How far a centre at `c` can move along the unit direction `dir`
    /// and stay within the bounds (infinite for a zero direction).
    pub fn room_along(&self, c: &Vector3<f64>, dir: &Vector3<f64>) -> f64 {
        let (lo, hi) = self.bounds();
        (0..3)
            .filter_map(|k| {
                if dir[k] > 1e-12 {
                    Some((hi[k] - c[k]) / dir[k])
                } else if dir[k] < -1e-12 {
                    Some((c[k] - lo[k]) / -dir[k])
                } else {
                    None
                }
            })
            .fold(f64::INFINITY, f64::min)
    }

    /// Whether the state's centre is inside the bounds (boundary included).
    pub fn in_bounds(&self, s: &State) -> bool {
        (0..3).all(|i| s.centre[i] >= self.lower[i] && s.centre[i] <= self.upper[i])
    }

    /// The state whose root-link pose is `pose`.
    pub fn state_from_root_pose(&self, pose: &Isometry3<f64>) -> State {
        let rotation = pose.rotation;
        let centre = pose * self.pivot;
        let (r, p, y) = rotation.euler_angles();
        State {
            centre: centre.coords,
            rotation,
            angles: [r, p, y],
        }
    }

    /// The root-link pose that puts the part's centre at the state's centre.
    pub fn root_pose(&self, s: &State) -> Isometry3<f64> {
        let t = s.centre - s.rotation * self.pivot.coords;
        Isometry3::from_parts(Translation3::from(t), s.rotation)
    }

    /// Euler-mode states are rebuilt from their angles; full-mode states
    /// from their quaternion.
    fn with_angles(&self, centre: Vector3<f64>, angles: [f64; 3]) -> State {
        State {
            centre,
            rotation: UnitQuaternion::from_euler_angles(angles[0], angles[1], angles[2]),
            angles,
        }
    }

    /// Uniform in the bounds (free axes) and over the allowed rotations.
    pub fn sample<R: Rng + ?Sized>(&self, rng: &mut R) -> State {
        let mut centre = self.start.centre;
        for i in 0..3 {
            if self.free_position[i] {
                centre[i] = rng.random_range(self.lower[i]..=self.upper[i]);
            }
        }
        match &self.rotations {
            Rotations::Full => State {
                centre,
                rotation: uniform_rotation(rng),
                angles: [0.0; 3],
            },
            Rotations::Euler { free } => {
                let mut angles = self.start.angles;
                for i in 0..3 {
                    if free[i] {
                        // Pitch beyond ±90° repeats orientations reached
                        // with roll and yaw turned by 180°.
                        let half = if i == 1 { PI / 2.0 } else { PI };
                        angles[i] = rng.random_range(-half..=half);
                    }
                }
                self.with_angles(centre, angles)
            }
        }
    }

    /// A sample whose orientation is `reference`'s turned about one axis:
    /// one of its own frame's three or the world's three, chosen uniformly,
    /// by an angle uniform in [-π, π); the centre as in [`Self::sample`].
    /// Uniform rotations almost never keep a part upright, or turned about
    /// its own axis only, which is what a piano carried through doors or a
    /// key turned in its slot must do: those turns are a set of measure
    /// zero among all rotations, and here a sixth of the samples each.
    /// With Euler rotations (some angles locked) it is [`Self::sample`].
    pub fn sample_axis_turn<R: Rng + ?Sized>(&self, rng: &mut R, reference: &State) -> State {
        let mut s = self.sample(rng);
        if matches!(self.rotations, Rotations::Full) {
            let axis = rng.random_range(0..6);
            let angle = rng.random_range(-PI..PI);
            let turn = UnitQuaternion::from_axis_angle(&Vector3::ith_axis(axis % 3), angle);
            s.rotation = if axis < 3 {
                reference.rotation * turn
            } else {
                turn * reference.rotation
            };
        }
        s
    }

    /// The largest distance between two states of the space, about: the
    /// bounds' diagonal (free axes) plus the radius times the largest
    /// rotation. Size-dependent defaults (planner ranges) scale with it.
    pub fn extent(&self) -> f64 {
        let mut d2 = 0.0;
        for i in 0..3 {
            if self.free_position[i] {
                d2 += (self.upper[i] - self.lower[i]).powi(2);
            }
        }
        let turn = match &self.rotations {
            Rotations::Full => PI,
            Rotations::Euler { free } => free.iter().filter(|f| **f).count() as f64 * PI,
        };
        d2.sqrt() + self.radius * turn
    }

    /// The metric length of the longest edge the space allows (its
    /// [`Self::extent`]): bounds the work of any fixed-resolution walk.
    pub fn longest_edge(&self) -> f64 {
        self.extent()
    }

    /// Rotation part of the distance, in radians.
    pub fn angle_between(&self, a: &State, b: &State) -> f64 {
        match &self.rotations {
            Rotations::Full => a.rotation.angle_to(&b.rotation),
            Rotations::Euler { .. } => (0..3).map(|i| wrap(b.angles[i] - a.angles[i]).abs()).sum(),
        }
    }

    /// At most [`Self::angle_between`], without trigonometry and without
    /// composing the rotations. With full rotations the angle θ is 2φ,
    /// φ ∈ [0, π/2] with cos φ = |p·q| for the unit quaternions p and q,
    /// and by the Cusa-Huygens inequality (sin φ / φ ≤ (2 + cos φ) / 3
    /// there) φ ≥ 3·sin φ / (2 + cos φ): below φ by at most 4.5 % (at
    /// π/2) and by φ⁴/180 of it for small φ, so it settles almost every
    /// comparison that would otherwise need the atan2 (the plain φ ≥ sin φ
    /// is 36 % low at π/2). Rounding: the dot product of two quaternions
    /// normalised to within a few ulps is cos φ within `COS_ROUNDING`,
    /// so sin² is taken four times that low (near φ = 0 this loses 1.3e-7
    /// rad of bound, harmless: it only decides which candidates get the
    /// exact angle); then the factor 1 − 1e-12 and `ANGLE_ROUNDING`
    /// cover the rounding of atan2 and of the angle's own quaternion
    /// product, an absolute error of a few ulps of 1 however small the
    /// angle.
    #[inline]
    pub fn angle_lower_bound(&self, a: &State, b: &State) -> f64 {
        match &self.rotations {
            Rotations::Full => {
                let cos = a.rotation.coords.dot(&b.rotation.coords).abs();
                let sin2 = 1.0 - cos * cos - 4.0 * COS_ROUNDING;
                if sin2 <= 0.0 {
                    return 0.0;
                }
                let phi = 3.0 * sin2.sqrt() / (2.0 + (cos + COS_ROUNDING).min(1.0));
                (2.0 * phi * (1.0 - 1e-12) - ANGLE_ROUNDING).max(0.0)
            }
            Rotations::Euler { .. } => self.angle_between(a, b),
        }
    }

    /// |Δcentre| + r·(rotation angle): an upper bound on the displacement
    /// of every point of the part along [`Self::interpolate`].
    pub fn distance(&self, a: &State, b: &State) -> f64 {
        (b.centre - a.centre).norm() + self.radius * self.angle_between(a, b)
    }

    /// The state a fraction `t` of the way from `a` to `b`: centre
    /// linearly, rotation by slerp (or wrapped linear Euler angles).
    pub fn interpolate(&self, a: &State, b: &State, t: f64) -> State {
        let centre = a.centre + (b.centre - a.centre) * t;
        match &self.rotations {
            Rotations::Full => {
                let rotation = a
                    .rotation
                    .try_slerp(&b.rotation, t, 1e-12)
                    .unwrap_or_else(|| {
                        // Opposite rotations: any geodesic of angle π will do;
                        // take the one about a's x axis.
                        a.rotation * UnitQuaternion::from_axis_angle(&Vector3::x_axis(), PI * t)
                    });
                // Rounding lets a quaternion's norm drift over generations
                // of derived states; past 1 + 1e-12 nalgebra's slerp sees
                // "the same rotation" and would not turn at all, so the
                // motion checked would not be the one taken.
                let rotation = UnitQuaternion::new_normalize(rotation.into_inner());
                State {
                    centre,
                    rotation,
                    angles: [0.0; 3],
                }
            }
            Rotations::Euler { .. } => {
                let mut angles = a.angles;
                for (i, angle) in angles.iter_mut().enumerate() {
                    *angle += wrap(b.angles[i] - a.angles[i]) * t;
                }
                self.with_angles(centre, angles)
            }
        }
    }

    /// `s` with the orientation of `n` (both states of this space).
    pub fn with_orientation_of(&self, s: &State, n: &State) -> State {
        State {
            centre: s.centre,
            rotation: n.rotation,
            angles: n.angles,
        }
    }

    /// A random state near `s`: on the way from `s` to a uniform sample,
    /// at a distance uniform in [0, `spread`] (in the metric) or at that
    /// sample when it is nearer. So it keeps the locked axes and, by the
    /// uniform sample, leaves `s` in any direction the space allows.
    pub fn sample_near<R: Rng + ?Sized>(&self, rng: &mut R, s: &State, spread: f64) -> State {
        let far = self.sample(rng);
        let step = rng.random_range(0.0..=spread.max(0.0));
        self.steer(s, &far, step)
    }

    /// Moves at most `step` (in the metric) from `a` towards `b`.
    pub fn steer(&self, a: &State, b: &State, step: f64) -> State {
        let d = self.distance(a, b);
        if d <= step {
            *b
        } else {
            self.interpolate(a, b, step / d)
        }
    }
}

/// Angle difference wrapped into (-π, π].
fn wrap(a: f64) -> f64 {
    let w = a.rem_euclid(TAU);
    if w > PI { w - TAU } else { w }
}

/// Uniform random rotation (Shoemake's subgroup algorithm).
pub fn uniform_rotation<R: Rng + ?Sized>(rng: &mut R) -> UnitQuaternion<f64> {
    let (u1, u2, u3): (f64, f64, f64) = (rng.random(), rng.random(), rng.random());
    let (a, b) = ((1.0 - u1).sqrt(), u1.sqrt());
    let (t2, t3) = (TAU * u2, TAU * u3);
    UnitQuaternion::new_normalize(nalgebra::Quaternion::new(
        b * t3.cos(),
        a * t2.sin(),
        a * t2.cos(),
        b * t3.sin(),
    ))
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::Unit;
    use rand::SeedableRng;
    use rand_chacha::ChaCha8Rng;

    fn space(rotations: Rotations) -> StateSpace {
        let start = State {
            centre: Vector3::zeros(),
            rotation: UnitQuaternion::identity(),
            angles: [0.0; 3],
        };
        StateSpace::new(
            Point3::new(0.1, 0.2, 0.3),
            0.5,
            (Vector3::repeat(-1.0), Vector3::repeat(1.0)),
            [true; 3],
            rotations,
            start,
        )
    }

    /// Axis-turn samples keep one of six axes where the reference has it
    /// (the turn's own), use all six and angles of both signs, stay in
    /// bounds, and leave Euler spaces to plain sampling.
    #[test]
    fn axis_turn_samples_turn_the_reference_about_one_axis() {
        let sp = space(Rotations::Full);
        let mut rng = ChaCha8Rng::seed_from_u64(11);
        let reference = State {
            rotation: UnitQuaternion::from_euler_angles(0.4, -0.3, 1.1),
            ..sp.sample(&mut rng)
        };
        let (mut own, mut world, mut negative) = ([0; 3], [0; 3], 0);
        for _ in 0..3000 {
            let s = sp.sample_axis_turn(&mut rng, &reference);
            assert!(sp.in_bounds(&s));
            // The turn between them, in the reference's frame and in the
            // world's: one of the two is about a coordinate axis.
            let local = reference.rotation.inverse() * s.rotation;
            let global = s.rotation * reference.rotation.inverse();
            let on_axis = |q: &UnitQuaternion<f64>| {
                let v = q.quaternion().imag();
                (0..3).find(|&k| (0..3).all(|j| j == k || v[j].abs() < 1e-12))
            };
            match (on_axis(&local), on_axis(&global)) {
                (Some(k), _) => own[k] += 1,
                (None, Some(k)) => world[k] += 1,
                (None, None) => panic!("{:?} is not one turn about an axis", local),
            }
            negative += usize::from(local.scaled_axis().sum() < 0.0);
        }
        // Each of the six axes gets about a sixth (500) of the samples.
        for n in own.iter().chain(&world) {
            assert!((380..620).contains(n), "{own:?} {world:?}");
        }
        assert!((1200..1800).contains(&negative), "{negative}");
        let euler = space(Rotations::Euler {
            free: [false, false, true],
        });
        let (mut a, mut b) = (ChaCha8Rng::seed_from_u64(3), ChaCha8Rng::seed_from_u64(3));
        assert_eq!(
            euler.sample_axis_turn(&mut a, &reference),
            euler.sample(&mut b)
        );
    }

    /// The trigonometry-free bound never exceeds the angle, at any size
    /// (random pairs, pairs a hair apart, nearly opposite pairs), and stays
    /// within 4.6 % of it, less 1.3e-7 rad (what lets nearest-neighbour
    /// search skip atan2).
    #[test]
    fn angle_lower_bound_is_below_the_angle_and_close_to_it() {
        let sp = space(Rotations::Full);
        let mut rng = ChaCha8Rng::seed_from_u64(7);
        for i in 0..30_000 {
            let a = sp.sample(&mut rng);
            let b = match i % 3 {
                0 => sp.sample(&mut rng),
                1 => {
                    let axis = Vector3::new(rng.random(), rng.random(), 0.5).normalize();
                    let tiny = 10f64.powf(-rng.random_range(2.0..12.0));
                    let turn = UnitQuaternion::from_axis_angle(&Unit::new_normalize(axis), tiny);
                    State {
                        rotation: a.rotation * turn,
                        ..a
                    }
                }
                _ => {
                    let axis = Vector3::new(0.3, rng.random(), rng.random()).normalize();
                    let near_pi = PI - 10f64.powf(-rng.random_range(1.0..9.0));
                    let turn = UnitQuaternion::from_axis_angle(&Unit::new_normalize(axis), near_pi);
                    State {
                        rotation: a.rotation * turn,
                        ..a
                    }
                }
            };
            let (lb, angle) = (sp.angle_lower_bound(&a, &b), sp.angle_between(&a, &b));
            assert!(lb <= angle, "bound {lb} above angle {angle}");
            let close = angle * (1.0 - 0.046) - 1.3e-7;
            assert!(lb >= close, "bound {lb} far below angle {angle}");
        }
    }

    #[test]
    fn interpolation_hits_both_ends() {
        for rot in [
            Rotations::Full,
            Rotations::Euler {
                free: [true, true, true],
            },
        ] {
            let sp = space(rot);
            let mut rng = ChaCha8Rng::seed_from_u64(1);
            for _ in 0..100 {
                let (a, b) = (sp.sample(&mut rng), sp.sample(&mut rng));
                let s0 = sp.interpolate(&a, &b, 0.0);
                let s1 = sp.interpolate(&a, &b, 1.0);
                assert!(sp.distance(&s0, &a) < 1e-9 && sp.distance(&s1, &b) < 1e-9);
                assert!(
                    s0.rotation.angle_to(&a.rotation) < 1e-9
                        && s1.rotation.angle_to(&b.rotation) < 1e-9
                );
            }
        }
    }

    #[test]
    fn distance_bounds_the_displacement_of_every_point() {
        for rot in [
            Rotations::Full,
            Rotations::Euler {
                free: [true, false, true],
            },
        ] {
            let sp = space(rot);
            let mut rng = ChaCha8Rng::seed_from_u64(2);
            for _ in 0..300 {
                let (a, b) = (sp.sample(&mut rng), sp.sample(&mut rng));
                // A point of the part at most `radius` from the pivot.
                let dir = uniform_rotation(&mut rng) * Vector3::x();
                let local = sp.pivot() + dir * sp.radius() * rng.random::<f64>();
                let (t0, t1) = (rng.random::<f64>() * 0.5, 0.5 + rng.random::<f64>() * 0.5);
                let p = |t: f64| sp.root_pose(&sp.interpolate(&a, &b, t)) * local;
                // Along a fine subdivision, the point's path length stays
                // within (t1 - t0) times the metric distance.
                let mut travelled = 0.0;
                let n = 200;
                for k in 0..n {
                    let (u, v) = (
                        t0 + (t1 - t0) * k as f64 / n as f64,
                        t0 + (t1 - t0) * (k + 1) as f64 / n as f64,
                    );
                    travelled += (p(v) - p(u)).norm();
                }
                assert!(
                    travelled <= (t1 - t0) * sp.distance(&a, &b) + 1e-9,
                    "{travelled}"
                );
            }
        }
    }

    #[test]
    fn root_pose_round_trips_and_turns_about_the_centre() {
        let sp = space(Rotations::Full);
        let mut rng = ChaCha8Rng::seed_from_u64(3);
        let s = sp.sample(&mut rng);
        let pose = sp.root_pose(&s);
        assert!(((pose * sp.pivot()).coords - s.centre).norm() < 1e-12);
        let back = sp.state_from_root_pose(&pose);
        assert!(sp.distance(&back, &s) < 1e-9);
    }

    #[test]
    fn rotation_sampling_is_uniform_enough() {
        // For uniform rotations the angle has density (1 - cos θ)/π on
        // [0, π]: mean π/2 + 2/π, and P(θ < π/2) = 1/2 - 1/π.
        let mut rng = ChaCha8Rng::seed_from_u64(4);
        let n = 20000;
        let angles: Vec<f64> = (0..n).map(|_| uniform_rotation(&mut rng).angle()).collect();
        let mean = angles.iter().sum::<f64>() / n as f64;
        assert!((mean - (PI / 2.0 + 2.0 / PI)).abs() < 0.02, "mean {mean}");
        let below = angles.iter().filter(|&&a| a < PI / 2.0).count() as f64 / n as f64;
        assert!((below - (0.5 - 1.0 / PI)).abs() < 0.015, "fraction {below}");
        // And the rotated x axis covers the sphere evenly: mean near zero.
        let m: Vector3<f64> = (0..n)
            .map(|_| uniform_rotation(&mut rng) * Vector3::x())
            .sum::<Vector3<f64>>()
            / n as f64;
        assert!(m.norm() < 0.03, "{m}");
    }

    #[test]
    fn locked_axes_keep_their_start_values() {
        let start = State {
            centre: Vector3::new(0.5, 0.0, 0.0),
            rotation: UnitQuaternion::from_euler_angles(0.0, 0.2, 0.3),
            angles: [0.0, 0.2, 0.3],
        };
        let sp = StateSpace::new(
            Point3::origin(),
            1.0,
            (Vector3::repeat(-1.0), Vector3::repeat(1.0)),
            [false, true, true],
            Rotations::Euler {
                free: [true, false, false],
            },
            start,
        );
        let mut rng = ChaCha8Rng::seed_from_u64(5);
        for _ in 0..50 {
            let s = sp.sample(&mut rng);
            assert_eq!(s.centre.x, 0.5);
            assert_eq!(&s.angles[1..], &[0.2, 0.3]);
        }
    }
}
