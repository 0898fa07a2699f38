//! Mesh collision and distance against brute force (every triangle, or
//! every triangle pair in closed form) on random poses, and the facts of
//! surfaces that planning relies on.

mod support;

use rand::Rng;

use std::sync::Arc;

use nalgebra::{Isometry3, Point3, Vector3};
use parry3d_f64::query::gjk::VoronoiSimplex;
use parry3d_f64::shape::{Ball, Capsule, Cuboid, Cylinder, Shape as ParryShape};
use rrt_planner::collision::{
    Convex, MeshShape, QueryScratch, RigidPart, Shape, WarmStart, distance_capped, intersects,
};
use rrt_planner::error::{LoadError, MeshDefect, ModelError};
use rrt_planner::geometry::Geometry;
use rrt_planner::math::to_parry;
use rrt_planner::mesh::TriangleMesh;
use rrt_planner::robot::RigidBodyTree;
use rrt_planner::tessellate::{self, Fit};
use rrt_planner::world::World;
use support::*;

/// Distances from parry's GJK, used as the reference for triangle-vs-
/// primitive pairs, may stop up to 1.2 % high on round shapes; ours are
/// proven lower bounds, so they may sit below it by that much, never above.
const GJK_REL: f64 = 0.015;
const ABS: f64 = 1e-7;
/// How far below the nearest triangle a mesh answer may be by design.
const SLACK: f64 = rrt_planner::collision::MESH_PRUNE_SLACK;

fn convex(g: &Geometry) -> (Shape, Isometry3<f64>) {
    let (c, fix) = Convex::from_geometry(g).expect("a primitive");
    (Shape::Convex(c), fix)
}

fn mesh(m: &TriangleMesh) -> Shape {
    Shape::Mesh(Arc::new(MeshShape::new(m).expect("a valid mesh")))
}

fn parry_of(g: &Geometry) -> Box<dyn ParryShape> {
    match g {
        Geometry::Box { size } => Box::new(Cuboid::new(to_parry_vec(&(size / 2.0)))),
        Geometry::Cylinder { radius, length } => Box::new(Cylinder::new(length / 2.0, *radius)),
        Geometry::Sphere { radius } => Box::new(Ball::new(*radius)),
        Geometry::Capsule { radius, length } => Box::new(Capsule::new_z(length / 2.0, *radius)),
        Geometry::Mesh { .. } => unreachable!(),
    }
}

fn to_parry_vec(v: &Vector3<f64>) -> parry3d_f64::math::Vector {
    parry3d_f64::math::Vector::new(v.x, v.y, v.z)
}

fn primitives() -> Vec<Geometry> {
    vec![
        Geometry::Box {
            size: Vector3::new(0.3, 0.1, 0.2),
        },
        Geometry::Cylinder {
            radius: 0.08,
            length: 0.3,
        },
        Geometry::Sphere { radius: 0.1 },
        Geometry::Capsule {
            radius: 0.05,
            length: 0.2,
        },
    ]
}

/// Level tessellations, and a cylinder and a box with their vertices
/// turned and moved (a CAD export's): their BVHs are built along their
/// principal axes, not the meshes' frame.
fn meshes() -> Vec<TriangleMesh> {
    let tilted = |mut m: TriangleMesh| {
        let turn = Isometry3::new(
            Vector3::new(0.03, -0.02, 0.01),
            Vector3::new(0.4, -0.3, 0.2),
        );
        for v in &mut m.vertices {
            *v = turn * *v;
        }
        m
    };
    vec![
        tessellate::cylinder_mesh(0.1, 0.4, 16, Fit::Circumscribed),
        tessellate::sphere_mesh(0.12, 12, 6, Fit::Inscribed),
        tessellate::box_mesh(&Vector3::new(0.2, 0.3, 0.1)),
        tilted(tessellate::cylinder_mesh(0.05, 0.4, 16, Fit::Circumscribed)),
        tilted(tessellate::box_mesh(&Vector3::new(0.1, 0.3, 0.05))),
    ]
}

#[test]
fn mesh_versus_primitive_agrees_with_every_triangle() {
    let mut rng = rng(7);
    let mut simplex = VoronoiSimplex::new();
    let (mut hits, mut misses) = (0, 0);
    for m in meshes() {
        let ms = mesh(&m);
        for g in primitives() {
            let (shape, fix) = convex(&g);
            let reference = parry_of(&g);
            let mut warm = WarmStart::default();
            for k in 0..100 {
                let pm = random_pose(&mut rng, 0.05);
                let pg = random_pose(&mut rng, 0.3) * fix;
                let (ppm, ppg) = (to_parry(&pm), to_parry(&pg));
                let tris = placed(&m, &Isometry3::identity());
                let (mut brute, mut brute_hit) = (f64::INFINITY, false);
                for t in &tris {
                    let tri = parry3d_f64::shape::Triangle::new(
                        to_parry_vec(&t[0].coords),
                        to_parry_vec(&t[1].coords),
                        to_parry_vec(&t[2].coords),
                    );
                    let d = parry3d_f64::query::distance(&ppm, &tri, &ppg, reference.as_ref())
                        .expect("supported")
                        .distance;
                    brute = brute.min(d);
                    brute_hit |=
                        parry3d_f64::query::intersection_test(&ppm, &tri, &ppg, reference.as_ref())
                            .expect("supported")
                            .intersecting;
                }
                let hit = intersects(&ms, &ppm, &shape, &ppg, &mut simplex);
                if brute > 1e-9 || brute_hit {
                    assert_eq!(hit, brute_hit, "{g:?} pose {k}: brute distance {brute}");
                }
                if hit {
                    hits += 1
                } else {
                    misses += 1
                }
                // Both argument orders, warm and cold, capped and not.
                let cap = if k % 3 == 0 { 0.05 } else { 10.0 };
                let d1 = distance_capped(&ms, &ppm, &shape, &ppg, cap, &mut simplex, &mut warm);
                let mut cold = WarmStart::default();
                let d2 = distance_capped(&shape, &ppg, &ms, &ppm, cap, &mut simplex, &mut cold);
                for d in [d1, d2] {
                    assert!(d <= cap, "{g:?} pose {k}: {d} above cap {cap}");
                    assert!(
                        d <= brute + ABS,
                        "{g:?} pose {k}: {d} above the truth {brute}"
                    );
                    if brute < cap {
                        assert!(
                            d >= brute * (1.0 - GJK_REL - SLACK) - ABS,
                            "{g:?} pose {k}: {d} far below {brute}"
                        );
                    } else {
                        assert!(
                            d >= cap * (1.0 - GJK_REL - SLACK) - ABS,
                            "{g:?} pose {k}: {d}"
                        );
                    }
                    if brute_hit {
                        assert_eq!(d, 0.0);
                    }
                }
            }
        }
    }
    assert!(hits > 100 && misses > 100, "{hits} hits, {misses} misses");
}

#[test]
fn mesh_versus_mesh_agrees_with_closed_form_triangle_pairs() {
    let mut rng = rng(11);
    let mut simplex = VoronoiSimplex::new();
    let ms = meshes();
    let (mut hits, mut misses) = (0, 0);
    for (ia, a) in ms.iter().enumerate() {
        for b in &ms[ia..] {
            let (sa, sb) = (mesh(a), mesh(b));
            let mut warm = WarmStart::default();
            for k in 0..60 {
                let pa = random_pose(&mut rng, 0.05);
                let pb = random_pose(&mut rng, 0.25);
                let brute = brute_mesh_mesh(&placed(a, &pa), &placed(b, &pb));
                let (ppa, ppb) = (to_parry(&pa), to_parry(&pb));
                let hit = intersects(&sa, &ppa, &sb, &ppb, &mut simplex);
                if brute > 1e-9 || brute == 0.0 {
                    assert_eq!(hit, brute == 0.0, "pose {k}: closed form {brute}");
                }
                if hit {
                    hits += 1
                } else {
                    misses += 1
                }
                let d = distance_capped(&sa, &ppa, &sb, &ppb, 10.0, &mut simplex, &mut warm);
                assert!(d <= brute + ABS, "pose {k}: {d} above the truth {brute}");
                assert!(
                    d >= brute * (1.0 - SLACK) - 1e-6,
                    "pose {k}: {d} far below the truth {brute}"
                );
                let capped = distance_capped(&sb, &ppb, &sa, &ppa, 0.03, &mut simplex, &mut warm);
                let truth = brute.min(0.03);
                assert!(
                    capped <= truth + ABS && capped >= truth * (1.0 - SLACK) - 1e-6,
                    "pose {k}: {capped} vs {brute}"
                );
            }
        }
    }
    assert!(hits > 50 && misses > 50, "{hits} hits, {misses} misses");
}

/// A part inside a large closed world, and two interlocked rings: every
/// triangle of one mesh lies within the other's box, where the distance
/// walk goes cluster by cluster (`MeshShape::clusters`). Both ways round,
/// seeded and cold, against every triangle pair.
#[test]
fn meshes_inside_each_others_boxes_agree_with_closed_form_triangle_pairs() {
    let mut rng = rng(23);
    let mut simplex = VoronoiSimplex::new();
    let room = tessellate::sphere_mesh(1.0, 24, 12, Fit::Inscribed);
    let peg = tessellate::cylinder_mesh(0.08, 0.5, 24, Fit::Circumscribed);
    // A ring: a torus-like band, a short wide tube's side wall alone.
    let band = |r: f64| {
        let mut m = tessellate::cylinder_mesh(r, 0.05, 32, Fit::Circumscribed);
        m.triangles.retain(|t| {
            let zs = t.map(|i| m.vertices[i as usize].z);
            !(zs.iter().all(|z| (*z - zs[0]).abs() < 1e-12))
        });
        m
    };
    let (ring_a, ring_b) = (band(0.3), band(0.25));
    for (a, b, reach) in [(&peg, &room, 0.5), (&ring_a, &ring_b, 0.3)] {
        let (sa, sb) = (mesh(a), mesh(b));
        let mut warm = WarmStart::default();
        let mut checked = 0;
        for k in 0..30 {
            let pa = random_pose(&mut rng, reach);
            let pb = Isometry3::identity();
            let brute = brute_mesh_mesh(&placed(a, &pa), &placed(b, &pb));
            if brute == 0.0 {
                continue;
            }
            checked += 1;
            let (ppa, ppb) = (to_parry(&pa), to_parry(&pb));
            for w in [&mut warm, &mut WarmStart::default()] {
                let d = distance_capped(&sa, &ppa, &sb, &ppb, 10.0, &mut simplex, w);
                assert!(d <= brute + ABS, "pose {k}: {d} above the truth {brute}");
                assert!(
                    d >= brute * (1.0 - SLACK) - 1e-6,
                    "pose {k}: {d} vs {brute}"
                );
                let e = distance_capped(&sb, &ppb, &sa, &ppa, 10.0, &mut simplex, w);
                assert!(e <= brute + ABS && e >= brute * (1.0 - SLACK) - 1e-6);
            }
        }
        assert!(checked >= 10, "only {checked} free poses");
    }
}

/// A URDF with one link per (name, geometry, xyz): meshes by filename.
fn urdf(links: &[(&str, &str, [f64; 3])]) -> String {
    let mut s = String::from("<robot name=\"t\"><link name=\"root\"/>");
    for (name, geometry, xyz) in links {
        s += &format!(
            "<link name=\"{name}\"><collision><geometry>{geometry}</geometry></collision></link>\
             <joint name=\"j_{name}\" type=\"fixed\"><parent link=\"root\"/><child link=\"{name}\"/>\
             <origin xyz=\"{} {} {}\"/></joint>",
            xyz[0], xyz[1], xyz[2]
        );
    }
    s + "</robot>"
}

fn world_with(links: &[(&str, &str, [f64; 3])], m: &TriangleMesh) -> Result<World, LoadError> {
    let tree = RigidBodyTree::from_urdf_str(&urdf(links), "world.urdf").expect("parses");
    let m = Arc::new(m.clone());
    World::from_tree_with_meshes(tree, &mut |_, _| Ok(m.clone()))
}

fn part(geometry: &str) -> RigidPart {
    let tree = RigidBodyTree::from_urdf_str(&urdf(&[("p", geometry, [0.0; 3])]), "part.urdf")
        .expect("parses");
    RigidPart::new(&tree, &tree.home()).expect("primitive part")
}

#[test]
fn a_mesh_box_agrees_with_the_primitive_box() {
    let size = Vector3::new(0.2, 0.3, 0.1);
    let boxed = "<box size=\"0.2 0.3 0.1\"/>";
    let solid = world_with(
        &[("b", boxed, [0.1, 0.0, 0.0])],
        &TriangleMesh::default_empty(),
    )
    .unwrap();
    let surface = world_with(
        &[("b", "<mesh filename=\"box.stl\"/>", [0.1, 0.0, 0.0])],
        &tessellate::box_mesh(&size),
    )
    .unwrap();
    // Too big to fit inside the box, so solid and surface must agree.
    let robot = part("<cylinder radius=\"0.2\" length=\"0.5\"/>");
    let (mut s1, mut s2) = (QueryScratch::new(), QueryScratch::new());
    let mut rng = rng(3);
    let mut hits = 0;
    for k in 0..300 {
        let pose = random_pose(&mut rng, 0.45);
        let a = solid.in_collision(&robot, &pose, &mut s1);
        assert_eq!(a, surface.in_collision(&robot, &pose, &mut s2), "pose {k}");
        hits += a as usize;
        // Cold: after a random jump a primitive pair's cached axis may give
        // a valid but loose bound (it only has to hold, not be tight).
        let (d1, d2) = (
            solid.distance(&robot, &pose, 1.0, &mut QueryScratch::new()),
            surface.distance(&robot, &pose, 1.0, &mut QueryScratch::new()),
        );
        // Both are lower bounds on the same distance; GJK on a round shape
        // converges to within ~1e-4 relative here (see GJK_REL for the worst).
        assert!(
            (d1 - d2).abs() < (1e-4 + SLACK) * d1 + ABS,
            "pose {k}: {d1} vs {d2}"
        );
    }
    assert!(hits > 30 && hits < 270, "{hits} hits");
}

trait Empty {
    fn default_empty() -> Self;
}

impl Empty for TriangleMesh {
    fn default_empty() -> Self {
        TriangleMesh {
            vertices: vec![],
            triangles: vec![],
        }
    }
}

#[test]
fn a_part_inside_a_closed_surface_does_not_touch_it() {
    let surface = world_with(
        &[("shell", "<mesh filename=\"shell.stl\"/>", [0.0; 3])],
        &tessellate::box_mesh(&Vector3::new(1.0, 1.0, 1.0)),
    )
    .unwrap();
    let ball = part("<sphere radius=\"0.1\"/>");
    let mut s = QueryScratch::new();
    for x in [0.0, 0.2, 0.35, 0.39] {
        let pose = Isometry3::translation(x, 0.0, 0.0);
        assert!(!surface.in_collision(&ball, &pose, &mut s), "x {x}");
        let d = surface.distance(&ball, &pose, f64::INFINITY, &mut s);
        assert!((d - (0.4 - x)).abs() < 1e-7, "x {x}: {d}");
    }
    // Through the wall it touches.
    assert!(surface.in_collision(&ball, &Isometry3::translation(0.45, 0.0, 0.0), &mut s));
}

#[test]
fn circumscribed_cylinders_contain_the_primitive_within_the_documented_deviation() {
    let (r, n) = (0.1, 24);
    let dev = tessellate::polygon_deviation(r, n, Fit::Circumscribed);
    assert!((dev - r * (1.0 / (std::f64::consts::PI / n as f64).cos() - 1.0)).abs() < 1e-15);
    let m = tessellate::cylinder_mesh(r, 0.4, n, Fit::Circumscribed);
    for v in &m.vertices {
        let rho = v.x.hypot(v.y);
        assert!(rho == 0.0 || (rho - (r + dev)).abs() < 1e-12);
    }
    let world = world_with(&[("c", "<mesh filename=\"c.stl\"/>", [0.0; 3])], &m).unwrap();
    let ball = part("<sphere radius=\"0.02\"/>");
    let mut s = QueryScratch::new();
    let gap = 0.01;
    for k in 0..50 {
        let a = std::f64::consts::TAU * k as f64 / 50.0;
        let c = r + gap + 0.02;
        let pose = Isometry3::translation(c * a.cos(), c * a.sin(), 0.05);
        let d = world.distance(&ball, &pose, f64::INFINITY, &mut s);
        assert!(d <= gap + 1e-12 && d >= gap - dev - 1e-7, "angle {a}: {d}");
    }
}

#[test]
fn the_radius_covers_every_mesh_vertex_and_world_bounds_include_meshes() {
    let m = tessellate::sphere_mesh(0.1, 16, 8, Fit::Circumscribed);
    let text = urdf(&[
        ("s", "<mesh filename=\"s.stl\"/>", [0.5, 0.0, 0.0]),
        ("b", "<box size=\"0.1 0.1 0.1\"/>", [0.0; 3]),
    ]);
    let tree = RigidBodyTree::from_urdf_str(&text, "part.urdf").unwrap();
    let shared = Arc::new(m.clone());
    let p = RigidPart::with_meshes(&tree, &tree.home(), &mut |_, _| Ok(shared.clone())).unwrap();
    let c = p.centre();
    for v in &m.vertices {
        let x = Point3::new(v.x + 0.5, v.y, v.z);
        assert!((x - c).norm() <= p.radius() + 1e-12);
    }
    let top = m.vertices.iter().map(|v| v.z).fold(0.0, f64::max);
    assert!(p.radius() >= (Point3::new(0.5, 0.0, top) - c).norm());
    let world = World::from_tree_with_meshes(tree, &mut |_, _| Ok(shared.clone())).unwrap();
    let (lo, hi) = world.bounds();
    assert!(hi.x >= 0.5 + 0.1 && lo.x <= -0.05, "{lo} {hi}");
}

#[test]
fn defective_meshes_are_typed_errors_naming_the_link() {
    let text = urdf(&[("bad_link", "<mesh filename=\"bad.stl\"/>", [0.0; 3])]);
    let tree = RigidBodyTree::from_urdf_str(&text, "part.urdf").unwrap();
    let p = |x: f64| Point3::new(x, 0.0, 1.0);
    let cases = [
        (TriangleMesh::default_empty(), MeshDefect::NoTriangles),
        (
            TriangleMesh {
                vertices: vec![p(0.0), p(1.0), p(f64::NAN)],
                triangles: vec![[0, 1, 2]],
            },
            MeshDefect::NonFiniteVertex { index: 2 },
        ),
        (
            TriangleMesh {
                vertices: vec![p(0.0), p(1.0), p(2.0)],
                triangles: vec![[0, 1, 2], [0, 1, 3]],
            },
            MeshDefect::IndexOutOfRange {
                triangle: 1,
                index: 3,
                vertices: 3,
            },
        ),
    ];
    for (m, expected) in cases {
        let m = Arc::new(m);
        let err = RigidPart::with_meshes(&tree, &tree.home(), &mut |_, _| Ok(m.clone()))
            .expect_err("defective");
        let msg = err.to_string();
        match err {
            ModelError::InvalidMesh {
                link,
                filename,
                defect,
                ..
            } => {
                assert_eq!((link.as_str(), filename.as_str()), ("bad_link", "bad.stl"));
                assert_eq!(defect, expected);
            }
            other => panic!("unexpected {other:?}"),
        }
        assert!(
            msg.contains("part.urdf") && msg.contains("bad_link"),
            "{msg}"
        );
    }
    // Without a mesh source the old refusal stands.
    let err = RigidPart::new(&tree, &tree.home()).expect_err("no meshes");
    assert!(matches!(err, ModelError::MeshUnsupported { .. }), "{err}");
}

#[test]
fn contacts_name_mesh_links() {
    let world = world_with(
        &[
            ("plate", "<mesh filename=\"plate.stl\"/>", [0.0, 0.0, -0.05]),
            (
                "post",
                "<cylinder radius=\"0.01\" length=\"0.1\"/>",
                [0.3, 0.0, 0.0],
            ),
        ],
        &tessellate::box_mesh(&Vector3::new(0.4, 0.4, 0.02)),
    )
    .unwrap();
    let robot = part("<box size=\"0.05 0.05 0.05\"/>");
    let pose = Isometry3::translation(0.0, 0.0, -0.02);
    let mut s = QueryScratch::new();
    assert!(world.in_collision(&robot, &pose, &mut s));
    assert_eq!(
        world.contacts(&robot, &pose),
        vec![("p".to_string(), "plate".to_string())]
    );
    let up = Isometry3::translation(0.0, 0.0, 0.1);
    let d = world.distance(&robot, &up, f64::INFINITY, &mut s);
    assert!((d - (0.1 - 0.025 - (-0.05 + 0.01))).abs() < 1e-9, "{d}");
}

/// Each mesh element gets its own triangles even when the source hands out
/// a fresh `Arc` per element (the allocator may reuse a freed address).
#[test]
fn every_link_gets_its_own_mesh() {
    let text = urdf(&[
        ("small", "<mesh filename=\"small.stl\"/>", [0.0; 3]),
        ("big", "<mesh filename=\"big.stl\"/>", [1.0, 0.0, 0.0]),
        ("other", "<mesh filename=\"other.stl\"/>", [2.0, 0.0, 0.0]),
    ]);
    let tree = RigidBodyTree::from_urdf_str(&text, "part.urdf").unwrap();
    let p = RigidPart::with_meshes(&tree, &tree.home(), &mut |_, link| {
        Ok(Arc::new(match link {
            "small" => tessellate::box_mesh(&Vector3::new(0.1, 0.1, 0.1)),
            "big" => tessellate::cylinder_mesh(0.1, 0.2, 20, Fit::Inscribed),
            _ => tessellate::sphere_mesh(0.1, 8, 4, Fit::Inscribed),
        }))
    })
    .unwrap();
    let counts: Vec<(String, usize)> = p
        .shapes()
        .iter()
        .map(|s| match &s.shape {
            Shape::Mesh(m) => (s.link.clone(), m.num_triangles()),
            Shape::Convex(_) => (s.link.clone(), 0),
        })
        .collect();
    assert_eq!(
        counts,
        vec![
            ("small".to_string(), 12),
            ("big".to_string(), 80),
            ("other".to_string(), 48)
        ]
    );
}

/// Zero-area triangles (a segment, a point) are still part of the surface:
/// accepted, and measured like the segment or point they are.
#[test]
fn degenerate_triangles_are_measured_as_what_they_are() {
    let p = |x: f64, y: f64, z: f64| Point3::new(x, y, z);
    let m = TriangleMesh {
        vertices: vec![
            p(0.0, 0.0, 0.0),
            p(1.0, 0.0, 0.0),
            p(0.5, 0.0, 0.0),
            p(0.0, 2.0, 0.0),
        ],
        // A segment along x (collinear), and the point (0, 2, 0).
        triangles: vec![[0, 1, 2], [3, 3, 3]],
    };
    let world = world_with(&[("wire", "<mesh filename=\"wire.stl\"/>", [0.0; 3])], &m).unwrap();
    let ball = part("<sphere radius=\"0.1\"/>");
    let mut s = QueryScratch::new();
    let d = |x: f64, y: f64, s: &mut QueryScratch| {
        world.distance(&ball, &Isometry3::translation(x, y, 0.0), f64::INFINITY, s)
    };
    assert!((d(0.5, 0.5, &mut s) - 0.4).abs() < 1e-7);
    assert!((d(0.0, 2.5, &mut s) - 0.4).abs() < 1e-7);
    assert!(world.in_collision(&ball, &Isometry3::translation(0.3, 0.05, 0.0), &mut s));
    assert!(world.in_collision(&ball, &Isometry3::translation(0.0, 2.05, 0.0), &mut s));
    assert!(!world.in_collision(&ball, &Isometry3::translation(0.0, 1.0, 0.0), &mut s));
}

/// Mesh booleans look first at the triangles that touched at the pair's
/// last test (a remembered hint, never part of the answer): along walks
/// of small moves with one scratch, and jumps now and then, the verdicts
/// are those of a fresh scratch at every pose, for a mesh part in a mesh
/// world, a mesh part among primitives and a primitive part in a mesh
/// world. Both verdicts occur on each walk.
#[test]
fn remembered_touching_triangles_never_change_a_boolean() {
    let cases = [
        ("problems/bore-cad/peg.urdf", "problems/bore-cad/block.urdf"),
        ("urdf/mesh/mainshaft_mesh.urdf", "urdf/case.urdf"),
        ("urdf/mainshaft.urdf", "urdf/mesh/case_mesh.urdf"),
    ];
    let mut rng = support::rng(17);
    for (robot, world) in cases {
        let m = rrt_planner::setup::Models::load(robot.as_ref(), world.as_ref(), &[])
            .expect("models load");
        let (part, world) = (&m.part, &m.world);
        let mut warm = QueryScratch::new();
        let (mut t, mut a) = (Vector3::zeros(), Vector3::zeros());
        let mut hits = 0;
        for k in 0..300 {
            if k % 25 == 0 {
                (t, a) = (Vector3::zeros(), Vector3::zeros());
            }
            // Turns about the root frame's origin, up to a metre from the
            // part: a tenth of the shift in radians moves it about as far.
            let step = [1e-4, 5e-4, 1e-3][k % 3];
            t += Vector3::from_fn(|_, _| rng.random_range(-step..step));
            a += Vector3::from_fn(|_, _| rng.random_range(-step..step)) * 0.1;
            let pose = Isometry3::from_parts(
                nalgebra::Translation3::from(t),
                nalgebra::UnitQuaternion::from_scaled_axis(a),
            );
            let hit = world.in_collision(part, &pose, &mut warm);
            let fresh = world.in_collision(part, &pose, &mut QueryScratch::new());
            assert_eq!(hit, fresh, "{robot} at step {k}");
            hits += usize::from(hit);
        }
        assert!(hits > 15 && hits < 285, "{robot}: {hits} of 300 touch");
    }
}
