//! Collision facts of the SM-465 model that everything else relies on.

use nalgebra::Isometry3;
use rrt_planner::collision::{QueryScratch, RigidPart};
use rrt_planner::robot::RigidBodyTree;
use rrt_planner::world::World;

fn load() -> (RigidPart, World) {
    let tree = RigidBodyTree::from_urdf_file("urdf/mainshaft.urdf").expect("mainshaft loads");
    let part = RigidPart::new(&tree, &tree.home()).expect("mainshaft has primitives");
    let world = World::from_urdf_file("urdf/case.urdf").expect("case loads");
    (part, world)
}

fn at(x: f64, y: f64, z: f64) -> Isometry3<f64> {
    Isometry3::translation(x, y, z)
}

#[test]
fn world_has_all_26_shapes_and_a_flat_broad_phase() {
    let (_, world) = load();
    assert_eq!(world.shapes().len(), 26);
    assert!(!world.uses_bvh());
}

#[test]
fn installed_pose_is_free_with_half_a_millimetre_clearance() {
    let (part, world) = load();
    let mut s = QueryScratch::new();
    assert!(!world.in_collision(&part, &Isometry3::identity(), &mut s));
    let d = world.distance(&part, &Isometry3::identity(), f64::INFINITY, &mut s);
    assert!((d - 0.0005).abs() < 1e-5, "distance {d}");
}

#[test]
fn lowering_by_a_millimetre_hits_the_countershaft() {
    let (part, world) = load();
    let mut s = QueryScratch::new();
    let pose = at(0.0, 0.0, -0.001);
    assert!(world.in_collision(&part, &pose, &mut s));
    assert_eq!(world.distance(&part, &pose, f64::INFINITY, &mut s), 0.0);
    let contacts = world.contacts(&part, &pose);
    assert!(
        contacts.contains(&("mainshaft_hub_3".into(), "countershaft_gear_4".into())),
        "{contacts:?}"
    );
}

#[test]
fn raising_by_30_mm_is_free() {
    let (part, world) = load();
    let mut s = QueryScratch::new();
    let pose = at(0.0, 0.0, 0.030);
    assert!(!world.in_collision(&part, &pose, &mut s));
    assert!(world.distance(&part, &pose, f64::INFINITY, &mut s) > 0.0);
}

#[test]
fn sliding_200_mm_towards_minus_y_hits_gear_4() {
    let (part, world) = load();
    let mut s = QueryScratch::new();
    let pose = at(0.0, -0.200, 0.0);
    assert!(world.in_collision(&part, &pose, &mut s));
    let contacts = world.contacts(&part, &pose);
    assert!(
        contacts.iter().any(|(r, w)| r == "mainshaft_gear_4"
            && (w.starts_with("front_wall") || w == "countershaft_gear_2")),
        "{contacts:?}"
    );
}

#[test]
fn far_above_the_case_is_free_and_distance_matches_the_gap() {
    let (part, world) = load();
    let mut s = QueryScratch::new();
    let pose = at(0.0, 0.0, 1.0);
    assert!(!world.in_collision(&part, &pose, &mut s));
    // Nearest pair: gear 2's bottom rim edge (y 0.584, z 1.36) and the rear
    // wall's top edge (y 0.635, z 0.65).
    let expected = (0.051_f64.powi(2) + 0.71_f64.powi(2)).sqrt();
    let d = world.distance(&part, &pose, f64::INFINITY, &mut s);
    assert!(
        (d - expected).abs() < 1e-6,
        "distance {d}, expected {expected}"
    );
}

#[test]
fn capped_distance_never_exceeds_the_cap_and_agrees_below_it() {
    let (part, world) = load();
    let mut s = QueryScratch::new();
    for dz in [0.0, 0.002, 0.01, 0.05, 0.2] {
        let pose = at(0.0, 0.0, dz);
        let full = world.distance(&part, &pose, f64::INFINITY, &mut s);
        for cap in [0.001, 0.005, 0.02, 1.0] {
            let capped = world.distance(&part, &pose, cap, &mut s);
            assert!(capped <= cap + 1e-9);
            assert!(
                (capped - full.min(cap)).abs() < 2e-5,
                "dz {dz} cap {cap}: {capped} vs {full}"
            );
        }
    }
}

/// A world of many small boxes gets the BVH broad phase, and its answers
/// agree with checking every pair.
#[test]
fn a_large_world_uses_the_bvh_and_agrees_with_every_pair() {
    use rrt_planner::collision::distance_capped;
    let mut urdf = String::from("<robot name=\"grid\"><link name=\"root\"/>");
    for i in 0..10 {
        for k in 0..10 {
            let (x, z) = (-0.45 + 0.1 * i as f64, 0.1 * k as f64);
            urdf += &format!(
                "<link name=\"b{i}_{k}\"><collision><geometry><box size=\"0.04 0.9 0.04\"/></geometry></collision></link>\
                 <joint name=\"j{i}_{k}\" type=\"fixed\"><parent link=\"root\"/><child link=\"b{i}_{k}\"/>\
                 <origin xyz=\"{x} 0.45 {z}\" rpy=\"0 0 0\"/></joint>"
            );
        }
    }
    urdf += "</robot>";
    let tree = RigidBodyTree::from_urdf_str(&urdf, "grid.urdf").expect("grid loads");
    let world = World::from_tree(tree).expect("grid has shapes");
    assert_eq!(world.shapes().len(), 100);
    assert!(world.uses_bvh());
    let (part, _) = load();
    let mut s = QueryScratch::new();
    let mut simplex = parry3d_f64::query::gjk::VoronoiSimplex::new();
    for (dx, dz) in [
        (0.0, -0.3),
        (0.02, -0.33),
        (0.05, -0.25),
        (0.5, 0.6),
        (0.0, -0.39),
    ] {
        let pose = at(dx, 0.0, dz);
        let hit = world.in_collision(&part, &pose, &mut s);
        assert_eq!(
            hit,
            !world.contacts(&part, &pose).is_empty(),
            "pose {dx} {dz}"
        );
        let d = world.distance(&part, &pose, 1.0, &mut s);
        let b = rrt_planner::math::to_parry(&pose);
        let mut brute = 1.0_f64;
        for r in part.shapes() {
            for w in world.shapes() {
                let mut warm = rrt_planner::collision::WarmStart::default();
                brute = brute.min(distance_capped(
                    &r.shape,
                    &(b * r.pose),
                    &w.shape,
                    &w.pose,
                    1.0,
                    &mut simplex,
                    &mut warm,
                ));
            }
        }
        assert!((d - brute).abs() < 1e-9, "pose {dx} {dz}: {d} vs {brute}");
    }
}
