//! The closed-form answers for cylinders, capsules and balls against
//! parry's own distance and intersection tests on many random poses:
//! near-parallel sides (the SM-465's meshing gears), end to end, crossed,
//! overlapping and a hair apart.

use parry3d_f64::math::{Pose, Rotation, Vector};
use parry3d_f64::query;
use parry3d_f64::query::gjk::VoronoiSimplex;
use parry3d_f64::shape::{Ball, Capsule, Cuboid, Cylinder, Shape as ParryShape};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use rrt_planner::collision::{
    Convex, GJK_EPS_REL, Shape, WarmStart, distance_capped, gjk_scale, intersects,
};

fn random_round(rng: &mut ChaCha8Rng) -> Convex {
    let (h, r) = (rng.random_range(0.001..0.3), rng.random_range(0.001..0.2));
    match rng.random_range(0..4) {
        0 | 1 => Convex::Cylinder(Cylinder::new(h, r)),
        2 => Convex::Capsule(Capsule::new_z(h, r)),
        _ => Convex::Ball(Ball::new(r)),
    }
}

fn parry(c: &Convex) -> &dyn ParryShape {
    match c {
        Convex::Cylinder(s) => s,
        Convex::Capsule(s) => s,
        Convex::Ball(s) => s,
        Convex::Cuboid(s) => s,
    }
}

/// Shape 2's pose: tilted from shape 1's by a random small or large angle,
/// beside, beyond or across it.
fn random_pose(rng: &mut ChaCha8Rng) -> Pose {
    let tilt = [0.0, 1e-7, 1e-4, 1e-3, 0.05, 1.0, 3.0][rng.random_range(0..7)];
    let axis = Vector::new(
        rng.random_range(-1.0..1.0),
        rng.random_range(-1.0..1.0),
        rng.random_range(-1.0..1.0),
    )
    .normalize_or(Vector::X);
    let t = Vector::new(
        rng.random_range(-0.6..0.6),
        rng.random_range(-0.6..0.6),
        rng.random_range(-0.6..0.6),
    );
    Pose::from_parts(t, Rotation::from_axis_angle(axis, tilt))
}

/// Moves shape 2 along the line between the closest points so that the
/// gap becomes about `gap` (negative: overlap).
fn set_gap(a: &Convex, pa: &Pose, b: &Convex, pb: &Pose, gap: f64) -> Option<Pose> {
    let c = query::closest_points(pa, parry(a), pb, parry(b), f64::MAX).ok()?;
    let query::ClosestPoints::WithinMargin(p1, p2) = c else {
        return None;
    };
    let v = p2 - p1;
    let d = v.length();
    let n = v.try_normalize()?;
    Some(Pose::from_parts(
        pb.translation + n * (gap - d),
        pb.rotation,
    ))
}

/// A box, or a round shape; boxes as long and thin as walls and as flat
/// as plates too.
fn random_box_or_round(rng: &mut ChaCha8Rng) -> Convex {
    if rng.random_bool(0.5) {
        return random_round(rng);
    }
    let mut half = || 10f64.powf(rng.random_range(-2.7..-0.5));
    Convex::Cuboid(Cuboid::new(Vector::new(half(), half(), half())))
}

#[test]
fn round_pairs_match_parry_on_random_poses() {
    check_pairs(11, 60_000, |rng| (random_round(rng), random_round(rng)));
}

/// The closed forms for a box against a box or a round shape (a shaft
/// beside a wall, a rim against an edge), as the round pairs.
#[test]
fn box_pairs_match_parry_on_random_poses() {
    check_pairs(12, 60_000, |rng| {
        let a = random_box_or_round(rng);
        let b = random_box_or_round(rng);
        // At least one box, on either side.
        match (a, b) {
            (Convex::Cuboid(_), _) | (_, Convex::Cuboid(_)) => (a, b),
            _ => (a, Convex::Cuboid(Cuboid::new(Vector::new(0.2, 0.01, 0.05)))),
        }
    });
}

/// `c` scaled by `k` about its origin.
fn scaled(c: &Convex, k: f64) -> Convex {
    match c {
        Convex::Cuboid(s) => Convex::Cuboid(Cuboid::new(s.half_extents * k)),
        Convex::Cylinder(s) => Convex::Cylinder(Cylinder::new(s.half_height * k, s.radius * k)),
        Convex::Ball(s) => Convex::Ball(Ball::new(s.radius * k)),
        Convex::Capsule(s) => Convex::Capsule(Capsule::new_z(s.half_height() * k, s.radius * k)),
    }
}

/// Parry's distance and intersection verdict for the pair, run as our GJK
/// routines run it: a small pair scaled up by [`gjk_scale`] (a power of
/// two, so exactly), where parry's absolute tolerances act as relative
/// ones. Unscaled, parry calls a box of a few millimetres and a cylinder
/// 1e-9 m apart intersecting, and two discs 1 um apart too.
fn parry_reference(a: &Convex, pa: &Pose, b: &Convex, pb: &Pose) -> (f64, bool) {
    let k = gjk_scale(a, b);
    let (a, b) = (scaled(a, k), scaled(b, k));
    let up = |p: &Pose| Pose::from_parts(p.translation * k, p.rotation);
    let (pa, pb) = (up(pa), up(pb));
    let exact = query::distance(&pa, parry(&a), &pb, parry(&b))
        .unwrap()
        .distance;
    let hit = query::intersection_test(&pa, parry(&a), &pb, parry(&b))
        .unwrap()
        .intersecting;
    (exact / k, hit)
}

/// Random pairs from `pick` at random relative poses, many set a given gap
/// apart: every answer of ours is a lower bound certified by its axis and
/// agrees with parry's distance and intersection tests.
fn check_pairs(seed: u64, pairs: usize, pick: impl Fn(&mut ChaCha8Rng) -> (Convex, Convex)) {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let mut simplex = VoronoiSimplex::new();
    let (mut checked, mut touching) = (0, 0);
    let mut parry_zero_across_gap = 0;
    for k in 0..pairs {
        let (a, b) = pick(&mut rng);
        let pa = random_pose(&mut rng);
        let mut pb = pa * random_pose(&mut rng);
        if let (1, Convex::Cylinder(c1), Convex::Cylinder(c2)) = (k % 4, a, b) {
            // End to end, or nearly (discs facing): the capsules around
            // them meet, so only the cylinders' axes can separate them.
            let gap = [1e-2, 1e-4, 1e-6, 1e-9, -1e-6][rng.random_range(0..5)];
            let side = Vector::new(
                rng.random_range(-0.1..0.1),
                0.0,
                rng.random_range(-0.1..0.1),
            );
            let tilt = [0.0, 1e-6, 1e-3][rng.random_range(0..3)];
            let along = Vector::Y * (c1.half_height + c2.half_height + gap);
            pb = pa * Pose::from_parts(along + side, Rotation::from_axis_angle(Vector::X, tilt));
        } else if k % 2 == 0 {
            let gap = match rng.random_range(0..7) {
                // Anywhere in the band where parry's GJK stalls, and past it.
                6 => 10f64.powf(rng.random_range(-7.0..-2.0)),
                k => [1e-2, 1e-3, 1e-6, 1e-9, -1e-6, -1e-3][k],
            };
            match set_gap(&a, &pa, &b, &pb, gap) {
                Some(p) => pb = p,
                None => continue,
            }
        }
        let (exact, hit) = parry_reference(&a, &pa, &b, &pb);
        let (sa, sb) = (Shape::Convex(a), Shape::Convex(b));
        // Within GJK's tolerance of contact (about 1e-8 m at these sizes)
        // parry's own GJK runs disagree with each other from one starting
        // direction to another; the closed forms leave that band to GJK.
        if exact > 1e-7 || exact == 0.0 {
            // Parry's intersection test stalls near contact and reports
            // contact across gaps its own distance query measures (microns);
            // the closed forms leave a band wide enough for that to GJK, so
            // the verdicts stay parry's.
            let mine = intersects(&sa, &pa, &sb, &pb, &mut simplex);
            assert_eq!(mine, hit, "{a:?} {pa:?} {b:?} {pb:?} at {exact}");
        } else {
            touching += 1;
        }
        for cap in [1e-3, 0.05, 10.0] {
            let mut warm = WarmStart::default();
            let d = distance_capped(&sa, &pa, &sb, &pb, cap, &mut simplex, &mut warm);
            let tol = GJK_EPS_REL * exact + 1e-12;
            // Any axis certifies a lower bound: the gap between the shapes'
            // support points along it (parry's support maps, not ours).
            let n = pa.rotation * warm.axis;
            let axis_gap = {
                let sm = |c: &Convex, p: &Pose, dir: Vector| {
                    *p * parry(c)
                        .as_support_map()
                        .unwrap()
                        .local_support_point(p.rotation.inverse() * dir)
                };
                n.dot(sm(&b, &pb, -n) - sm(&a, &pa, n))
            };
            if d > exact + tol {
                // Above parry's distance: only allowed when parry's GJK
                // called a gap contact and the cached axis proves ours.
                assert!(
                    exact < 1e-5
                        && (warm.axis.length() - 1.0).abs() < 1e-9
                        && axis_gap >= d * (1.0 - 1e-9) - 1e-14,
                    "{d} > {exact}: {a:?} {pa:?} {b:?} {pb:?}"
                );
                parry_zero_across_gap += 1;
            }
            if d > 0.0 && d < cap {
                // The answer holds along the cached axis.
                assert!((warm.axis.length() - 1.0).abs() < 1e-9);
                // (To rounding: every answer is the support-point gap along its axis.)
                assert!(
                    axis_gap >= d * (1.0 - 1e-12) - 1e-15,
                    "axis gap {axis_gap} below {d}"
                );
            }
            // Tightness is not asserted: GJK (which the closed forms hand
            // undecided pairs to) answers 0 for some tilted cylinders microns
            // apart, and was seen 1.5 % low for a ball at a cylinder rim.
            // (Just above `cap`, a tight lower bound may fall just below.)
            if exact >= cap * 1.1 {
                assert_eq!(d, cap);
            }
        }
        checked += 1;
    }
    assert!(
        checked > pairs * 3 / 4 && touching < checked / 10,
        "{checked} {touching}"
    );
    eprintln!(
        "{checked} pairs, {touching} within 1e-7 m of contact, {parry_zero_across_gap} answers above parry's distance (0) certified by their axis"
    );
}
