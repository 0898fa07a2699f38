//! Helpers shared by the tests: seeded random poses, a closed-form
//! triangle-triangle distance (independent of GJK), a minimal binary
//! STL reader for the generated SM-465 meshes, and where example-robot-data
//! is installed.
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
