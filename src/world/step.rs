//! Step bounds: how far along an edge the part can move before any of its
//! shapes could come within a margin of the world.
//!
//! Two proofs, and each pair of shapes takes the better:
//! - *Isotropic, per shape*: a shape whose points are within `reach_i` of
//!   the pivot moves at most `|Δcentre| + reach_i·angle` per unit of edge
//!   (its rate), so its clearance `d_i` lasts `(d_i − margin) / rate_i`.
//! - *Directional, per pair* (conservative advancement against a
//!   separating plane): when a plane with unit normal `n` (pointing from
//!   the part's shape to the world's) separates the two shapes with gap
//!   `g`, they stay separated by more than `margin` while no point of the
//!   part's shape moves more than `g − margin` *along `n`*. Along an edge a
//!   point moves along `n` by at most `Δcentre·n + angle·ρ·|n × u|` per unit
//!   (`u` the fixed rotation axis of a slerp, `ρ` the shape's distance from
//!   the axis line through the pivot: a rotation about `u` moves points
//!   only perpendicular to `u`, by at most the angle times their distance
//!   from the axis). Sliding along a wall, or lifting a peg out of its
//!   hole, then barely counts against the gap, however thin it is.
//!
//! Planes come from two places: the axes along which the boxes of a pair
//! are apart (free: no GJK at all), and the separating axis GJK leaves for
//! a convex pair. A mesh is not convex (one plane separates one triangle
//! only), so a pair with a mesh is bounded triangle by triangle, each with
//! its own planes (`collision::mesh_convex_step`,
//! `collision::mesh_mesh_step`), within a budget past which it
//! keeps the isotropic bound of its distance.

use nalgebra::{Isometry3, Point3};
use parry3d_f64::bounding_volume::BoundingVolume;
use parry3d_f64::math::{Pose, Vector};
use parry3d_f64::query::gjk::VoronoiSimplex;

use super::{BroadPhase, World, representable};
use crate::collision::{
    Approach, BoxBounds, MeshShape, QueryScratch, RigidPart, STEP_SKIPS_AFTER_BUDGET, ScratchParts,
    Shape, WARM_FAR_PER_RADIUS, WarmStart, distance_capped, distance_split, mesh_convex_step,
    mesh_mesh_step,
};

/// A part mesh's enclosing primitive answers a step bound alone when it
/// proves at least this fraction of the step still asked for (else the
/// triangle pairs are looked at too, and the better bound stands).
const PROXY_ENOUGH: f64 = 0.5;
/// An enclosing primitive within this fraction of the triangles' bound is
/// trusted for the pair's next [`PROXY_RUNS`] step bounds (it is
/// proud of the facets by little there); one further below is set aside
/// for as many (a gear's tip cylinder beside another gear).
const PROXY_CLOSE: f64 = 0.8;
/// See [`PROXY_CLOSE`].
const PROXY_RUNS: u32 = 8;
/// An enclosing primitive's step bound stands alone when the part moves
/// at least this many times the primitive's slack over it.
const PROXY_STEP_SLACKS: f64 = 10.0;

/// The motion of one edge per unit of its parameter, as step bounds need
/// it (see [`crate::validity::Checker::set_motion`]).
#[derive(Debug, Clone, Default)]
pub struct EdgeMotion {
    /// Per part shape, `|Δcentre| + reach_i·angle` (positive): the most
    /// any of its points moves per unit of edge, in any direction.
    pub rates: Vec<f64>,
    /// Per part shape, a bound on the distance of its points from the
    /// pivot.
    pub reach: Vec<f64>,
    /// Per part shape, a bound on the distance of its points from the
    /// origin of its own pose.
    pub own: Vec<f64>,
    /// The pivot's displacement over the edge (world frame, metres).
    pub shift: Vector,
    /// The rotation over the edge (radians; for Euler-angle edges a bound
    /// on the angle turned).
    pub angle: f64,
    /// The world axis the edge turns about, when it is fixed (slerp);
    /// `None` when it may change along the edge.
    pub axis: Option<Vector>,
    /// The point the part turns about, in its root-link frame.
    pub pivot: Point3<f64>,
}

impl EdgeMotion {
    /// How fast shape `i`'s points approach a plane of unit normal `n`,
    /// per unit of edge, with `rho` its distance from the rotation axis
    /// (kept positive: a tiny rate still asks the gap to exceed the
    /// margin, and absorbs the rounding of the axis and of `n`).
    #[inline]
    fn rate_along(&self, i: usize, n: Vector, rho: f64) -> f64 {
        self.rate_along_at(self.rates[i], n, rho)
    }

    /// A bound on the distance from the rotation axis (through the pivot)
    /// of a shape's points: its origin at `q` from the pivot, its points
    /// within `own` of its origin and `reach` of the pivot.
    #[inline]
    fn axis_distance(&self, q: Vector, own: f64, reach: f64) -> f64 {
        match self.axis {
            Some(u) => ((q - u * q.dot(u)).length() + own).min(reach),
            None => reach,
        }
    }

    /// [`Self::rate_along`] for a shape whose isotropic rate is `rate`.
    #[inline]
    fn rate_along_at(&self, rate: f64, n: Vector, rho: f64) -> f64 {
        let turn = match self.axis {
            Some(u) => self.angle * rho * n.cross(u).length(),
            None => self.angle * rho,
        };
        (self.shift.dot(n) + turn).max(0.0) + rate * 1e-9 + f64::MIN_POSITIVE
    }
}

impl World {
    /// The largest fraction `t` (up to `cap`) of the edge described by
    /// `motion`, from the root-link pose `base`, over
    /// which every shape of the part provably stays more than `margin` from
    /// the world (using GJK's answers before any tolerance shrink). 0 when
    /// a shape is within `margin` (or touching), and for unrepresentable
    /// poses.
    ///
    /// One search over all pairs: each pair's box gives a bound first (its
    /// box distance, and every axis its boxes are apart along), and a pair
    /// is handed to GJK only when that bound could still lower the minimum,
    /// with the limit beyond which its isotropic bound could not; its
    /// separating axis then gives the directional bound too.
    pub fn step_bound(
        &self,
        part: &RigidPart,
        base: &Isometry3<f64>,
        motion: &EdgeMotion,
        (margin, cap): (f64, f64),
        gjk_budget: u32,
        scratch: &mut QueryScratch,
    ) -> f64 {
        if !representable(base) {
            return 0.0;
        }
        let reach = self.place_within_reach(part, base, scratch);
        let far = WARM_FAR_PER_RADIUS * part.radius();
        let ScratchParts {
            poses,
            aabbs,
            pairs,
            warm,
            simplex,
        } = scratch.split();
        pairs.clear();
        let n_world = self.shapes.len();
        if warm.len() != aabbs.len() * n_world {
            warm.clear();
            warm.resize(aabbs.len() * n_world, WarmStart::default());
        }
        let rates = &motion.rates;
        let p = base * motion.pivot;
        let pivot = Vector::new(p.x, p.y, p.z);
        // Each shape's distance from the rotation axis line.
        let rho = |i: usize| {
            motion.axis_distance(poses[i].translation - pivot, motion.own[i], motion.reach[i])
        };
        let key = |t: f64, i: usize, j: usize| {
            ((t.to_bits() as u128) << 64) | ((i as u128) << 32) | j as u128
        };
        for (i, a) in aabbs.iter().enumerate() {
            // A pair's bound from its boxes alone, with shape `i`'s rates
            // towards the planes x_k = const.
            let rho_i = rho(i);
            let boxes = BoxBounds::new(margin, rates[i], |n| motion.rate_along(i, n, rho_i));
            let mut consider = |j: usize| {
                if let Some(t) = boxes.between_below(a, &self.shapes[j].aabb, cap) {
                    pairs.push(key(t, i, j));
                }
            };
            match &self.broad {
                BroadPhase::Flat => (0..n_world).for_each(&mut consider),
                BroadPhase::Bvh(bvh) => {
                    // Beyond this box distance the isotropic bound alone
                    // reaches the cap.
                    let grow = (margin + cap * rates[i]).min(reach);
                    bvh.intersect_aabb(&a.loosened(grow))
                        .for_each(|j| consider(j as usize));
                }
            }
        }
        let shapes = part.shapes();
        let t_of = |k: u128| f64::from_bits((k >> 64) as u64);
        let mut best = cap;
        let mut eval = |k: u128, best: f64, simplex: &mut _| {
            let (i, j) = (((k >> 32) as u32) as usize, (k as u32) as usize);
            let w = &self.shapes[j];
            let limit = (margin + best * rates[i]).min(reach);
            let cache = &mut warm[i * n_world + j];
            // A bound the part mesh's enclosing primitive proved.
            let mut floor = 0.0f64;
            cache.far = far;
            // A pair with a mesh: triangle by triangle, each with its own
            // planes, within a budget (past it, the distance query below).
            // Past a spent budget the pair's triangles sit out a few
            // bounds; a part mesh's enclosing primitive is still asked.
            let triangles = cache.skip == 0;
            let directional = match (&shapes[i].shape, &w.shape) {
                (Shape::Convex(_), Shape::Convex(_)) => None,
                (Shape::Convex(_), Shape::Mesh(_)) if !triangles => {
                    cache.skip -= 1;
                    None
                }
                (a, b) => {
                    if !triangles {
                        cache.skip -= 1;
                    }
                    let rho_i = rho(i);
                    let along = |n: Vector| motion.rate_along(i, n, rho_i);
                    let approach = Approach {
                        iso: rates[i],
                        along: &along,
                        margin,
                        cap: best,
                        gjk_budget,
                        shift: motion.shift,
                    };
                    let (pa, pb) = (&poses[i], &w.pose);
                    let t = match (a, b) {
                        (Shape::Mesh(p), other) => {
                            let (t, proven) = mesh_part_step(
                                (p, pa),
                                (other, pb),
                                &approach,
                                (motion, pivot),
                                triangles,
                                simplex,
                                cache,
                            );
                            floor = proven;
                            t
                        }
                        (Shape::Convex(c), Shape::Mesh(m)) => {
                            mesh_convex_step(m, pb, c, pa, false, &approach, simplex, cache)
                        }
                        (Shape::Convex(_), Shape::Convex(_)) => None,
                    };
                    if t.is_none() && triangles {
                        cache.skip = STEP_SKIPS_AFTER_BUDGET;
                    }
                    t
                }
            };
            if let Some(t) = directional {
                return t.max(t_of(k));
            }
            let (seen, skipped) = distance_split(
                &shapes[i].shape,
                &poses[i],
                &w.shape,
                &w.pose,
                limit,
                simplex,
                cache,
            );
            // What a mesh traversal skipped is part of the answer too.
            let d = seen.min(skipped);
            if d >= limit {
                return best;
            }
            let mut t = ((d - margin) / rates[i]).max(t_of(k)).max(floor);
            // GJK's axis (in the part shape's frame) separates a convex
            // pair with gap `d`: the plane through its support points does.
            let convex = matches!(
                (&shapes[i].shape, &w.shape),
                (Shape::Convex(_), Shape::Convex(_))
            );
            if convex
                && d > margin
                && let Some(n) = (poses[i].rotation * cache.axis).try_normalize()
            {
                t = t.max((d - margin) / motion.rate_along(i, n, rho(i)));
            }
            t
        };
        // The most promising pair first: its answer usually rules out most
        // others, so only the few left need sorting.
        let Some(first) = pairs.iter().copied().min() else {
            return best;
        };
        best = best.min(eval(first, best, simplex));
        // NaN (never for representable inputs) is no clearance.
        if best.is_nan() || best <= 0.0 {
            return 0.0;
        }
        pairs.retain(|&k| k != first && t_of(k) < best);
        pairs.sort_unstable();
        for &k in pairs.iter() {
            if t_of(k) >= best {
                break;
            }
            best = best.min(eval(k, best, simplex));
            if best.is_nan() || best <= 0.0 {
                return 0.0;
            }
        }
        best
    }
}

/// The step bound of a part mesh (`p` at `pa`) against a world shape (at
/// `pb`), and a bound proven on the way (0: none) for the caller to keep
/// if this one gives up. The mesh's enclosing primitive goes first, with
/// its own motion bounds (it may reach beyond the vertices): when it
/// proves [`PROXY_ENOUGH`] of the step asked for, a step over which the
/// part moves [`PROXY_STEP_SLACKS`] times the primitive's slack, or the
/// margin's worth where it lately matched the triangles ([`PROXY_CLOSE`]),
/// no triangle is looked at; a tessellated peg in its bore, or in a hole
/// of boxes, is answered by the cylinder around it. Otherwise the
/// triangles decide ([`mesh_mesh_step`], [`mesh_convex_step`]) unless
/// `triangles` is false (they sit out after a spent budget: the bound is
/// then `None`, the primitive's proof still returned), and the primitive
/// is judged against them where they answered.
fn mesh_part_step(
    (p, pa): (&MeshShape, &Pose),
    (other, pb): (&Shape, &Pose),
    approach: &Approach,
    (motion, pivot): (&EdgeMotion, Vector),
    triangles: bool,
    simplex: &mut VoronoiSimplex,
    cache: &mut WarmStart,
) -> (Option<f64>, f64) {
    let exact = |cache: &mut WarmStart, simplex: &mut VoronoiSimplex| match other {
        Shape::Mesh(m) => mesh_mesh_step(p, pa, m, pb, approach, cache),
        Shape::Convex(c) => mesh_convex_step(p, pa, c, pb, true, approach, simplex, cache),
    };
    if cache.proxy_skip > 0 {
        cache.proxy_skip -= 1;
        return (triangles.then(|| exact(cache, simplex)).flatten(), 0.0);
    }
    let (c, pc) = p.proxy(pa);
    let reach = c.reach_from(&pc, pivot);
    let rate = (motion.shift.length() + reach * motion.angle).max(approach.iso);
    let own = c.reach_from(&Pose::IDENTITY, Vector::ZERO);
    let rho = motion.axis_distance(pc.translation - pivot, own, reach);
    let along = |n: Vector| motion.rate_along_at(rate, n, rho);
    let by_proxy = match other {
        Shape::Mesh(m) => {
            let mut w = WarmStart {
                tri: [cache.proxy_tri, u32::MAX],
                ..WarmStart::default()
            };
            let approach = Approach {
                iso: rate,
                along: &along,
                ..*approach
            };
            let t = mesh_convex_step(m, pb, c, &pc, false, &approach, simplex, &mut w);
            cache.proxy_tri = w.tri[0];
            t
        }
        // Two primitives: their distance spent at the primitive's rate,
        // and along GJK's separating axis.
        Shape::Convex(_) => {
            let (margin, asked) = (approach.margin, approach.cap);
            let limit = margin + asked * rate;
            let mut w = WarmStart::default();
            let d = distance_capped(&Shape::Convex(*c), &pc, other, pb, limit, simplex, &mut w);
            if d >= limit {
                Some(asked)
            } else {
                let mut t = ((d - margin) / rate).max(0.0);
                if d > margin
                    && let Some(n) = (pc.rotation * w.axis).try_normalize()
                {
                    t = t.max((d - margin) / along(n));
                }
                Some(t.min(asked))
            }
        }
    };
    let (margin, asked) = (approach.margin, approach.cap);
    match by_proxy {
        Some(t) if t >= asked * PROXY_ENOUGH => return (Some(t), t),
        // A step over which the part moves many times the primitive's
        // slack: the triangles' own planes could add about the slack's
        // worth to it, not worth their walk.
        Some(t) if t * rate >= PROXY_STEP_SLACKS * p.proxy_slack() && t * rate >= margin => {
            return (Some(t), t);
        }
        // (A step short of the margin's worth would stall an edge the
        // triangles may still pass.)
        Some(t) if cache.proxy_trust > 0 && t * rate >= margin => {
            cache.proxy_trust -= 1;
            return (Some(t), t);
        }
        _ => {}
    }
    let floor = by_proxy.unwrap_or(0.0);
    if !triangles {
        return (None, floor);
    }
    let exact = exact(cache, simplex);
    // Close to the triangles' bound, or both short of the margin's worth
    // (a blocked edge): trusted for a while; else set aside. Triangles
    // that gave up (their budget spent) say nothing of the primitive.
    match (by_proxy, exact) {
        (Some(_), Some(e)) if floor >= e * PROXY_CLOSE || e * rate <= margin => {
            cache.proxy_trust = PROXY_RUNS;
        }
        (Some(_), None) => {}
        _ => cache.proxy_skip = PROXY_RUNS,
    }
    (exact.map(|t| t.max(floor)), floor)
}
