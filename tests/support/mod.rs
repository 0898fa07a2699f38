//! Helpers shared by the tests: seeded random poses, a closed-form
//! triangle-triangle distance (independent of GJK), a minimal binary
//! STL reader for the generated SM-465 meshes and a writer, a bored block, where
//! example-robot-data is installed, and a dense re-check of paths.
#![allow(dead_code)]

use nalgebra::{Isometry3, Point3, Translation3, UnitQuaternion, Vector3};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use rrt_planner::mesh::TriangleMesh;

pub fn rng(seed: u64) -> ChaCha8Rng {
    ChaCha8Rng::seed_from_u64(seed)
}

/// A pose with translation in [-t, t]³ and a uniformly random rotation.
pub fn random_pose(rng: &mut impl Rng, t: f64) -> Isometry3<f64> {
    let mut q = || rng.random_range(-1.0..1.0);
    let axis = Vector3::new(q(), q(), q());
    let trans = Translation3::new(t * q(), t * q(), t * q());
    let angle = std::f64::consts::PI * q();
    let rot = match nalgebra::Unit::try_new(axis, 1e-9) {
        Some(a) => UnitQuaternion::from_axis_angle(&a, angle),
        None => UnitQuaternion::identity(),
    };
    Isometry3::from_parts(trans, rot)
}

pub type Tri = [Point3<f64>; 3];

/// The triangles of a mesh placed at `pose`.
pub fn placed(m: &TriangleMesh, pose: &Isometry3<f64>) -> Vec<Tri> {
    m.triangles
        .iter()
        .map(|t| t.map(|i| pose * m.vertices[i as usize]))
        .collect()
}

/// Closest point of triangle `t` to `p` (Ericson, Real-Time Collision
/// Detection, 5.1.5), as a distance.
pub fn point_triangle(p: &Point3<f64>, t: &Tri) -> f64 {
    let [a, b, c] = *t;
    let (ab, ac, ap) = (b - a, c - a, p - a);
    let (d1, d2) = (ab.dot(&ap), ac.dot(&ap));
    if d1 <= 0.0 && d2 <= 0.0 {
        return (p - a).norm();
    }
    let bp = p - b;
    let (d3, d4) = (ab.dot(&bp), ac.dot(&bp));
    if d3 >= 0.0 && d4 <= d3 {
        return (p - b).norm();
    }
    let vc = d1 * d4 - d3 * d2;
    if vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0 {
        let v = d1 / (d1 - d3);
        return (p - (a + ab * v)).norm();
    }
    let cp = p - c;
    let (d5, d6) = (ab.dot(&cp), ac.dot(&cp));
    if d6 >= 0.0 && d5 <= d6 {
        return (p - c).norm();
    }
    let vb = d5 * d2 - d1 * d6;
    if vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0 {
        let w = d2 / (d2 - d6);
        return (p - (a + ac * w)).norm();
    }
    let va = d3 * d6 - d5 * d4;
    if va <= 0.0 && (d4 - d3) >= 0.0 && (d5 - d6) >= 0.0 {
        let w = (d4 - d3) / ((d4 - d3) + (d5 - d6));
        return (p - (b + (c - b) * w)).norm();
    }
    let denom = 1.0 / (va + vb + vc);
    let (v, w) = (vb * denom, vc * denom);
    (p - (a + ab * v + ac * w)).norm()
}

/// Distance between segments p1q1 and p2q2 (Ericson 5.1.9).
pub fn segment_segment(
    p1: &Point3<f64>,
    q1: &Point3<f64>,
    p2: &Point3<f64>,
    q2: &Point3<f64>,
) -> f64 {
    let (d1, d2, r) = (q1 - p1, q2 - p2, p1 - p2);
    let (a, e, f) = (d1.dot(&d1), d2.dot(&d2), d2.dot(&r));
    let eps = 1e-300;
    let (s, t);
    if a <= eps && e <= eps {
        return (p1 - p2).norm();
    }
    if a <= eps {
        s = 0.0;
        t = (f / e).clamp(0.0, 1.0);
    } else {
        let c = d1.dot(&r);
        if e <= eps {
            t = 0.0;
            s = (-c / a).clamp(0.0, 1.0);
        } else {
            let b = d1.dot(&d2);
            let denom = a * e - b * b;
            let mut s0 = if denom > 0.0 {
                ((b * f - c * e) / denom).clamp(0.0, 1.0)
            } else {
                0.0
            };
            let mut t0 = (b * s0 + f) / e;
            if t0 < 0.0 {
                t0 = 0.0;
                s0 = (-c / a).clamp(0.0, 1.0);
            } else if t0 > 1.0 {
                t0 = 1.0;
                s0 = ((b - c) / a).clamp(0.0, 1.0);
            }
            s = s0;
            t = t0;
        }
    }
    ((p1 + d1 * s) - (p2 + d2 * t)).norm()
}

/// Does segment pq cross triangle t (its interior or boundary)?
fn segment_crosses(p: &Point3<f64>, q: &Point3<f64>, t: &Tri) -> bool {
    let n = (t[1] - t[0]).cross(&(t[2] - t[0]));
    let (dp, dq) = (n.dot(&(p - t[0])), n.dot(&(q - t[0])));
    if dp * dq > 0.0 || dp == dq {
        return false;
    }
    let x = p + (q - p) * (dp / (dp - dq));
    let inside = |a: &Point3<f64>, b: &Point3<f64>| n.dot(&(b - a).cross(&(x - a))) >= 0.0;
    inside(&t[0], &t[1]) && inside(&t[1], &t[2]) && inside(&t[2], &t[0])
}

/// Exact triangle-triangle distance in closed form: 0 when an edge of one
/// crosses the other, else the least of the vertex-face and edge-edge
/// distances.
pub fn triangle_triangle(s: &Tri, t: &Tri) -> f64 {
    for (x, y) in [(s, t), (t, s)] {
        for k in 0..3 {
            if segment_crosses(&x[k], &x[(k + 1) % 3], y) {
                return 0.0;
            }
        }
    }
    let mut d = f64::INFINITY;
    for k in 0..3 {
        d = d
            .min(point_triangle(&s[k], t))
            .min(point_triangle(&t[k], s));
        for l in 0..3 {
            d = d.min(segment_segment(
                &s[k],
                &s[(k + 1) % 3],
                &t[l],
                &t[(l + 1) % 3],
            ));
        }
    }
    d
}

/// Exact mesh-mesh distance by every triangle pair.
pub fn brute_mesh_mesh(a: &[Tri], b: &[Tri]) -> f64 {
    let mut d = f64::INFINITY;
    for s in a {
        for t in b {
            d = d.min(triangle_triangle(s, t));
        }
    }
    d
}

/// Binary STL: 80-byte header, triangle count, 50 bytes per triangle. Only
/// what the tests need: vertices are not merged.
pub fn read_binary_stl(bytes: &[u8]) -> Result<TriangleMesh, String> {
    if bytes.len() < 84 {
        return Err("shorter than an STL header".into());
    }
    let n = u32::from_le_bytes(bytes[80..84].try_into().unwrap()) as usize;
    if bytes.len() != 84 + 50 * n {
        return Err(format!("{} bytes for {n} triangles", bytes.len()));
    }
    let f = |o: usize| f32::from_le_bytes(bytes[o..o + 4].try_into().unwrap()) as f64;
    let mut m = TriangleMesh {
        vertices: Vec::with_capacity(3 * n),
        triangles: Vec::with_capacity(n),
    };
    for i in 0..n {
        let o = 84 + 50 * i + 12;
        for k in 0..3 {
            let v = o + 12 * k;
            m.vertices.push(Point3::new(f(v), f(v + 4), f(v + 8)));
        }
        let b = 3 * i as u32;
        m.triangles.push([b, b + 1, b + 2]);
    }
    Ok(m)
}

/// Writes `m` as a binary STL (the inverse of [`read_binary_stl`]).
pub fn write_binary_stl(path: &std::path::Path, m: &TriangleMesh) {
    let mut out = vec![0u8; 80];
    out.extend((m.triangles.len() as u32).to_le_bytes());
    for t in &m.triangles {
        out.extend([0u8; 12]);
        for &i in t {
            let p = m.vertices[i as usize];
            for c in [p.x, p.y, p.z] {
                out.extend((c as f32).to_le_bytes());
            }
        }
        out.extend([0u8; 2]);
    }
    std::fs::write(path, out).expect("writes the STL");
}

/// The variable .ci/run sets to example-robot-data's directory (the one
/// holding `robots/`).
pub const EXAMPLE_ROBOT_DATA_ENV: &str = "EXAMPLE_ROBOT_DATA_DIR";

/// `.../share/example-robot-data`, from [`EXAMPLE_ROBOT_DATA_ENV`] or, when
/// it is unset, from python3's site-packages (pip's cmeel layout).
pub fn example_robot_data() -> Option<std::path::PathBuf> {
    if let Some(dir) = std::env::var_os(EXAMPLE_ROBOT_DATA_ENV) {
        return Some(dir.into());
    }
    let out = std::process::Command::new("python3")
        .args([
            "-c",
            "import sysconfig; print(sysconfig.get_paths()['purelib'])",
        ])
        .output()
        .ok()?;
    let site = String::from_utf8(out.stdout).ok()?;
    let dir = std::path::Path::new(site.trim()).join("cmeel.prefix/share/example-robot-data");
    dir.join("robots").is_dir().then_some(dir)
}

/// A block `2·half` square from z = −0.01 to `depth`, with a blind bore of
/// radius `radius` (a circumscribed 64-gon: its flats touch the circle)
/// from its top down to z = 0.
pub fn bored_block(radius: f64, depth: f64, half: f64) -> TriangleMesh {
    bored_block_n(radius, depth, half, 64)
}

/// [`bored_block`] with an `n`-gon bore (`n` a multiple of 8).
pub fn bored_block_n(radius: f64, depth: f64, half: f64, n: usize) -> TriangleMesh {
    let rv = radius / (std::f64::consts::PI / n as f64).cos();
    let mut m = TriangleMesh {
        vertices: Vec::new(),
        triangles: Vec::new(),
    };
    // A convex polygon, fanned from its first corner.
    let mut polygon = |p: &[Point3<f64>]| {
        let i = m.vertices.len() as u32;
        m.vertices.extend(p);
        for k in 1..p.len() as u32 - 1 {
            m.triangles.push([i, i + k, i + k + 1]);
        }
    };
    let angle = |k: usize| std::f64::consts::TAU * k as f64 / n as f64;
    let ring = |k: usize, z: f64| Point3::new(rv * angle(k).cos(), rv * angle(k).sin(), z);
    // The square's boundary point at ring point k's angle (n a multiple of
    // 8: the square's corners are ring angles).
    let square = |k: usize, z: f64| {
        let (c, s) = (angle(k).cos(), angle(k).sin());
        let scale = half / c.abs().max(s.abs());
        Point3::new(c * scale, s * scale, z)
    };
    for k in 0..n {
        let k1 = (k + 1) % n;
        // Bore wall, floor, and the top between the bore and the square.
        polygon(&[ring(k, 0.0), ring(k1, 0.0), ring(k1, depth), ring(k, depth)]);
        polygon(&[Point3::origin(), ring(k1, 0.0), ring(k, 0.0)]);
        polygon(&[
            ring(k, depth),
            ring(k1, depth),
            square(k1, depth),
            square(k, depth),
        ]);
    }
    // Outer sides and bottom.
    let c = |x: f64, y: f64, z: f64| Point3::new(x, y, z);
    let (h, lo) = (half, -0.01);
    for [x0, y0, x1, y1] in [
        [-h, -h, h, -h],
        [h, -h, h, h],
        [h, h, -h, h],
        [-h, h, -h, -h],
    ] {
        polygon(&[
            c(x0, y0, lo),
            c(x1, y1, lo),
            c(x1, y1, depth),
            c(x0, y0, depth),
        ]);
    }
    polygon(&[c(-h, -h, lo), c(-h, h, lo), c(h, h, lo), c(h, -h, lo)]);
    m
}

/// Edges from near `start`, mostly lifts along `axis` of up to 0.12 m, with
/// lateral and rotational jitter scaled to the `room` the gap leaves above
/// the floor so that many graze the walls; each edge proven with `floor`
/// is sampled at `samples` states, every one asserted to keep the floor.
/// Returns how many of the `edges` were proven.
#[allow(clippy::too_many_arguments)]
pub fn lifts_proven_densely(
    world: &rrt_planner::world::World,
    part: &rrt_planner::collision::RigidPart,
    space: &rrt_planner::space::StateSpace,
    start: rrt_planner::space::State,
    floor: f64,
    room: f64,
    axis: Vector3<f64>,
    (edges, samples): (usize, usize),
    seed: u64,
) -> usize {
    use rrt_planner::space::State;
    use rrt_planner::validity::{Checker, EdgeMode};
    let mut checker = Checker::new(world, part, space, EdgeMode::Certified { floor });
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    fn jitter(rng: &mut ChaCha8Rng, s: f64) -> Vector3<f64> {
        Vector3::new(
            rng.random_range(-s..s),
            rng.random_range(-s..s),
            rng.random_range(-s..s),
        )
    }
    let mut proven = 0;
    for k in 0..edges {
        // Turns that move the peg's ends by about the room, or ten times.
        let turn = if k % 2 == 0 { room } else { room * 10.0 };
        let a = State {
            centre: start.centre + jitter(&mut rng, room * 0.8),
            rotation: UnitQuaternion::from_scaled_axis(jitter(&mut rng, turn)),
            angles: [0.0; 3],
        };
        let lift = axis * rng.random_range(0.0..0.12);
        let b = State {
            centre: start.centre + lift + jitter(&mut rng, room * 3.0),
            rotation: UnitQuaternion::from_scaled_axis(jitter(&mut rng, turn)),
            angles: [0.0; 3],
        };
        if !checker.is_valid(&a) || !checker.edge_is_free(&a, &b) {
            continue;
        }
        proven += 1;
        for k in 0..=samples {
            let s = space.interpolate(&a, &b, k as f64 / samples as f64);
            let d = checker.clearance(&s, 2.0 * floor);
            assert!(
                d >= floor * 0.99,
                "state {k}/{samples} of a proven edge: {d} m"
            );
        }
    }
    proven
}

/// Independent of the planner's checker: every state of a subdivision of
/// `path` 1 mm apart (point displacement) is free.
pub fn assert_densely_free(
    m: &rrt_planner::setup::Models,
    space: &rrt_planner::space::StateSpace,
    path: &[rrt_planner::space::State],
    label: &str,
) {
    let mut scratch = rrt_planner::collision::QueryScratch::new();
    for (e, w) in path.windows(2).enumerate() {
        let n = (space.distance(&w[0], &w[1]) / 0.001).ceil().max(1.0) as usize;
        for k in 0..=n {
            let s = space.interpolate(&w[0], &w[1], k as f64 / n as f64);
            assert!(
                !m.world
                    .in_collision(&m.part, &space.root_pose(&s), &mut scratch),
                "{label}: edge {e} collides at {k}/{n}"
            );
        }
    }
}

/// The 0.1 m cube (tests/urdf/cube_100.urdf) and a wall with a window,
/// `wall` one of tests/urdf/window_wall*.urdf.
pub fn cube_and_wall(wall: &str) -> rrt_planner::setup::Models {
    rrt_planner::setup::Models::load("tests/urdf/cube_100.urdf".as_ref(), wall.as_ref(), &[])
        .expect("models load")
}

/// The cube from the left of the wall to the right of it, turned
/// differently at each end, in 1 m bounds, at most 50,000 iterations.
pub fn through_the_window(planner: &str) -> rrt_planner::setup::Options {
    use rrt_planner::setup::{GoalChoice, Options};
    Options {
        start: Isometry3::from_parts(
            Translation3::new(-0.3, 0.2, 0.1),
            UnitQuaternion::from_euler_angles(0.3, 0.2, 0.1),
        ),
        goal: GoalChoice::Pose {
            pose: Isometry3::from_parts(
                Translation3::new(0.3, -0.2, -0.1),
                UnitQuaternion::from_euler_angles(0.0, 0.5, 0.4),
            ),
            position: None,
            angle: None,
        },
        bounds: Some((Vector3::new(-0.5, -0.5, -0.5), Vector3::new(0.5, 0.5, 0.5))),
        planner: planner.into(),
        max_iterations: Some(50_000),
        ..Options::default()
    }
}

/// Solves `seed` and asserts what a planning test relies on: solved,
/// certified, free when re-checked densely here, ending in the goal, and
/// the same path when solved again.
pub fn solves_certified(
    m: &rrt_planner::setup::Models,
    setup: &rrt_planner::setup::Setup<'_>,
    seed: u64,
    what: &str,
) -> rrt_planner::setup::Solution {
    let sol = setup.solve(seed, &mut |_, _| {}).expect("runs");
    let path = sol
        .simplified
        .as_ref()
        .unwrap_or_else(|| panic!("{what}: not solved"));
    assert!(sol.verified, "{what}: not certified");
    assert_densely_free(m, &setup.problem().space, path, what);
    let last = path.last().expect("states");
    assert!(
        setup.problem().is_goal(&mut setup.checker(), last),
        "{what}: not at the goal"
    );
    let again = setup.solve(seed, &mut |_, _| {}).expect("runs");
    assert_eq!(again.simplified, sol.simplified, "{what} twice");
    sol
}

/// Runs the binary with `args`, which it must refuse as bad input: exit 2
/// with one line on stderr, not a panic. Returns that line.
pub fn input_error(args: &[&str]) -> String {
    let out = assert_cmd::Command::cargo_bin("rrt-planner")
        .expect("binary builds")
        .args(args)
        .assert()
        .code(2)
        .get_output()
        .stderr
        .clone();
    let text = String::from_utf8(out).expect("utf8");
    assert_eq!(text.trim_end().lines().count(), 1, "not one line: {text}");
    assert!(!text.contains("panicked"), "{text}");
    text
}

/// Writes a binary STL.
pub fn write_stl(path: &std::path::Path, triangles: &[[Point3<f64>; 3]]) {
    let mut out = vec![0u8; 80];
    out.extend((triangles.len() as u32).to_le_bytes());
    for t in triangles {
        out.extend([0u8; 12]);
        for p in t {
            for c in [p.x, p.y, p.z] {
                out.extend((c as f32).to_le_bytes());
            }
        }
        out.extend([0u8; 2]);
    }
    std::fs::write(path, out).expect("writes the STL");
}
