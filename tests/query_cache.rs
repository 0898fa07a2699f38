//! The per-shape candidate lists and the matrix-placed boxes of
//! `World::in_collision` / `World::distance` against a plain scan of every
//! pair: the same verdicts, and distances that stay proven lower bounds,
//! along small moves (lists reused), jumps (lists remade) and a scratch
//! handed between worlds.

use nalgebra::{Isometry3, Translation3, UnitQuaternion, Vector3};
use parry3d_f64::query;
use parry3d_f64::query::gjk::VoronoiSimplex;
use parry3d_f64::shape::Shape as ParryShape;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use rrt_planner::collision::{Convex, GJK_EPS_REL, QueryScratch, RigidPart, Shape, intersects};
use rrt_planner::math::to_parry;
use rrt_planner::robot::RigidBodyTree;
use rrt_planner::world::World;

fn sm465() -> (RigidPart, World) {
    let tree = RigidBodyTree::from_urdf_file("urdf/mainshaft.urdf").unwrap();
    let part = RigidPart::new(&tree, &tree.home()).unwrap();
    (part, World::from_urdf_file("urdf/case.urdf").unwrap())
}

fn parry(s: &Shape) -> &dyn ParryShape {
    match s {
        Shape::Convex(Convex::Cylinder(c)) => c,
        Shape::Convex(Convex::Capsule(c)) => c,
        Shape::Convex(Convex::Ball(c)) => c,
        Shape::Convex(Convex::Cuboid(c)) => c,
        Shape::Mesh(_) => panic!("the SM-465's primitives only"),
    }
}

/// Every pair, each with a fresh simplex: our verdicts, and parry's own
/// distance (converged to 5e-8, where ours may stop at 1e-3 below).
fn scan(part: &RigidPart, world: &World, base: &Isometry3<f64>, cap: f64) -> (bool, f64) {
    let b = to_parry(base);
    let mut simplex = VoronoiSimplex::new();
    let (mut hit, mut d) = (false, cap);
    for s in part.shapes() {
        let p = b * s.pose;
        for w in world.shapes() {
            hit |= intersects(&s.shape, &p, &w.shape, &w.pose, &mut simplex);
            let exact = query::distance(&p, parry(&s.shape), &w.pose, parry(&w.shape))
                .expect("primitives")
                .distance;
            d = d.min(exact);
        }
    }
    (hit, d)
}

/// Sub-millimetre to centimetre steps about the start, with a jump now and
/// then: some poses touch, some are centimetres clear.
fn walk(rng: &mut ChaCha8Rng, n: usize) -> Vec<Isometry3<f64>> {
    let (mut t, mut a) = (Vector3::zeros(), Vector3::zeros());
    (0..n)
        .map(|k| {
            let step = [1e-4, 1e-3, 1e-2][k % 3];
            if rng.random_bool(0.05) {
                t = Vector3::from_fn(|_, _| rng.random_range(-0.05..0.05));
                a = Vector3::from_fn(|_, _| rng.random_range(-0.2..0.2));
            }
            t += Vector3::from_fn(|_, _| rng.random_range(-step..step));
            a += Vector3::from_fn(|_, _| rng.random_range(-step..step));
            Isometry3::from_parts(Translation3::from(t), UnitQuaternion::from_scaled_axis(a))
        })
        .collect()
}

fn check(part: &RigidPart, world: &World, base: &Isometry3<f64>, s: &mut QueryScratch) -> bool {
    for cap in [1e-3, 0.02, 0.3] {
        let (hit, exact) = scan(part, world, base, cap);
        assert_eq!(world.in_collision(part, base, s), hit, "at {base}");
        let d = world.distance(part, base, cap, s);
        // A lower bound of parry's distance (a pair left out would show
        // here), 0 exactly on contact, and `cap` beyond.
        assert!(
            d <= exact * (1.0 + GJK_EPS_REL) + 1e-12,
            "{d} > {exact} at {base}"
        );
        assert_eq!(d == 0.0, hit, "at {base}");
        if exact >= cap {
            assert_eq!(d, cap);
        }
    }
    world.in_collision(part, base, s)
}

#[test]
fn cached_lists_answer_as_a_scan_of_every_pair() {
    let (part, world) = sm465();
    let mut rng = ChaCha8Rng::seed_from_u64(7);
    let mut s = QueryScratch::new();
    let hits = walk(&mut rng, 600)
        .iter()
        .filter(|p| check(&part, &world, p, &mut s))
        .count();
    // Both verdicts were exercised.
    assert!(hits > 30 && hits < 570, "{hits} of 600 in collision");
}

/// A second world with as many shapes as the case: one scratch, used with
/// both in turn, must never answer one with the other's lists.
#[test]
fn a_scratch_shared_between_worlds_keeps_their_lists_apart() {
    let (part, case) = sm465();
    let mut urdf = String::from(r#"<robot name="slabs"><link name="slabs">"#);
    for k in 0..case.shapes().len() {
        let z = 0.3 + 0.01 * k as f64;
        urdf += &format!(
            r#"<collision><origin xyz="0 0 {z}"/><geometry><box size="1 1 0.005"/></geometry></collision>"#
        );
    }
    urdf += "</link></robot>";
    let slabs =
        World::from_tree(RigidBodyTree::from_urdf_str(&urdf, "slabs.urdf").unwrap()).unwrap();
    assert_eq!(slabs.shapes().len(), case.shapes().len());
    let mut rng = ChaCha8Rng::seed_from_u64(8);
    let mut s = QueryScratch::new();
    for (k, p) in walk(&mut rng, 120).iter().enumerate() {
        let lifted =
            Isometry3::from_parts(Translation3::new(0.0, 0.0, 0.3), Default::default()) * p;
        check(&part, &case, p, &mut s);
        check(&part, &slabs, if k % 2 == 0 { &lifted } else { p }, &mut s);
    }
}
