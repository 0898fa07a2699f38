//! The part's turns about its pivot that leave it where it was: rotations
//! mapping every collision shape onto one of the same kind and size (a
//! cube has 24, a brick 4, a shaft of coaxial cylinders 4 of the quarter
//! turns about its axis that are looked for). A state turned by one puts
//! every point of the part where it was, so post-processing may relabel a
//! stretch of a path with it: a cube through a square window then passes
//! in whichever of its attitudes is nearest the path's ends, not in the
//! one the random search happened on.
//!
//! Candidates are the 24 signed-axis turns in the root frame and in the
//! frames of the part's shapes (a symmetry of a union of boxes and
//! cylinders nearly always permutes some shape's axes); continuous
//! symmetries (about a cylinder's axis) are represented by their quarter
//! turns. A mesh must map onto itself, vertex onto vertex (to a millionth
//! of the part's radius: STL files are single precision) and triangle onto
//! triangle, so a CAD export's irregular tessellation has none.

use std::collections::{HashMap, HashSet};

use parry3d_f64::math::{Mat3, Vector};

use super::{Convex, MeshShape, RigidPart, Shape};

/// Shapes beyond which no symmetry is looked for (the test is quadratic in
/// them, and parts of hundreds of primitives are seldom symmetric).
const MAX_SHAPES: usize = 256;
/// Distinct shape frames tried as candidate frames, besides the root's.
const MAX_FRAMES: usize = 8;
/// Meshes beyond this many triangles are not matched (nor is the part).
const MAX_MESH_TRIANGLES: usize = 20_000;
/// Matching tolerance of mesh vertices, relative to the part's radius:
/// STL files hold single-precision coordinates (rounded to about 6e-8 of
/// them).
const MESH_TOL: f64 = 1e-6;
/// Matching tolerance: positions relative to the part's radius, directions
/// and sizes relative to 1 and to the sizes. Far above the rounding of
/// URDF angles (1e-16) and far below any gap a certified edge keeps.
const TOL: f64 = 1e-9;

impl RigidPart {
    /// Rotations `A` (root-link frame, not the identity) such that
    /// `x ↦ pivot + A (x − pivot)` maps each collision shape onto a shape
    /// of the part: a root rotation `R` and `R·A` place the part's points
    /// in the same set. A mesh must map onto itself, vertex onto vertex
    /// and triangle onto triangle. Empty for parts with more than
    /// `MAX_SHAPES` (256) shapes, or a mesh of more than 20,000 triangles.
    pub fn symmetries_about(&self, pivot: Vector) -> Vec<Mat3> {
        let c = self.centre();
        if pivot == Vector::new(c.x, c.y, c.z) {
            return self
                .symmetries
                .get_or_init(|| self.find_symmetries(pivot))
                .clone();
        }
        self.find_symmetries(pivot)
    }

    fn find_symmetries(&self, pivot: Vector) -> Vec<Mat3> {
        let shapes = self.shapes();
        if shapes.is_empty() || shapes.len() > MAX_SHAPES {
            return Vec::new();
        }
        let tol = TOL * self.radius().max(f64::MIN_POSITIVE);
        // Meshes as vertex sets (root frame), looked up by cell.
        let mut meshes = Vec::new();
        for s in shapes {
            if let Shape::Mesh(m) = &s.shape {
                if m.num_triangles() > MAX_MESH_TRIANGLES {
                    return Vec::new();
                }
                meshes.push(MeshPoints::new(m, &s.pose, MESH_TOL * self.radius()));
            }
        }
        let turns: Vec<Mat3> = crate::math::signed_axis_turns()
            .iter()
            .map(|m| Mat3::from_cols_slice(m.as_slice()))
            .collect();
        let mut frames = vec![Mat3::IDENTITY];
        for s in shapes {
            if frames.len() > MAX_FRAMES {
                break;
            }
            let mut f = Mat3::from_quat(s.pose.rotation);
            if let Shape::Mesh(m) = &s.shape {
                // A CAD mesh's own frame need not follow its faces; its
                // surface's principal axes may.
                let axes = m.principal_axes();
                let q = parry3d_f64::math::Rotation::from_xyzw(axes.i, axes.j, axes.k, axes.w);
                f = Mat3::from_quat(s.pose.rotation * q);
            }
            if !frames
                .iter()
                .any(|g| signed_permutation(&(g.transpose() * f)).is_some())
            {
                frames.push(f);
            }
        }
        let mut found: Vec<Mat3> = Vec::new();
        for f in &frames {
            for g in &turns {
                let a = *f * *g * f.transpose();
                let near = |b: &Mat3| (a - *b).abs().to_cols_array().iter().all(|&d| d <= TOL);
                if near(&Mat3::IDENTITY) || found.iter().any(near) {
                    continue;
                }
                let maps = meshes.iter().all(|m| m.maps_onto_itself(&a, pivot))
                    && shapes
                        .iter()
                        .filter(|s| !matches!(s.shape, Shape::Mesh(_)))
                        .all(|s| {
                            let centre = pivot + a * (s.pose.translation - pivot);
                            let rot = a * Mat3::from_quat(s.pose.rotation);
                            shapes.iter().any(|t| {
                                (t.pose.translation - centre).abs().max_element() <= tol
                                    && same_shape(
                                        &s.shape,
                                        &rot,
                                        &t.shape,
                                        &Mat3::from_quat(t.pose.rotation),
                                    )
                            })
                        });
                if maps {
                    found.push(a);
                }
            }
        }
        found
    }
}

/// A part mesh's vertices in the root frame, bucketed by cells of the
/// matching tolerance, and its triangles as sorted vertex triples.
struct MeshPoints {
    vertices: Vec<Vector>,
    cells: HashMap<[i64; 3], Vec<u32>>,
    triangles: HashSet<[u32; 3]>,
    tol: f64,
}

impl MeshPoints {
    fn new(m: &MeshShape, pose: &parry3d_f64::math::Pose, tol: f64) -> Self {
        let placed = m.placed(pose);
        let vertices: Vec<Vector> = m.vertices().iter().map(|v| placed * *v).collect();
        let tol = tol.max(f64::MIN_POSITIVE);
        let mut cells: HashMap<[i64; 3], Vec<u32>> = HashMap::new();
        for (i, v) in vertices.iter().enumerate() {
            cells.entry(cell(*v, tol)).or_default().push(i as u32);
        }
        let triangles = m.indices().iter().map(|t| sorted(*t)).collect();
        MeshPoints {
            vertices,
            cells,
            triangles,
            tol,
        }
    }

    /// The vertex within the tolerance of `x`, if any.
    fn find(&self, x: Vector) -> Option<u32> {
        let c = cell(x, self.tol);
        for d in 0..27i64 {
            let key = [c[0] + d % 3 - 1, c[1] + (d / 3) % 3 - 1, c[2] + d / 9 - 1];
            for &i in self.cells.get(&key).into_iter().flatten() {
                if (self.vertices[i as usize] - x).abs().max_element() <= self.tol {
                    return Some(i);
                }
            }
        }
        None
    }

    /// Does `x ↦ pivot + A (x − pivot)` map every vertex onto a vertex and
    /// every triangle onto a triangle?
    fn maps_onto_itself(&self, a: &Mat3, pivot: Vector) -> bool {
        let mut to = Vec::with_capacity(self.vertices.len());
        for v in &self.vertices {
            match self.find(pivot + *a * (*v - pivot)) {
                Some(i) => to.push(i),
                None => return false,
            }
        }
        self.triangles
            .iter()
            .all(|t| self.triangles.contains(&sorted(t.map(|i| to[i as usize]))))
    }
}

fn cell(x: Vector, size: f64) -> [i64; 3] {
    [x.x, x.y, x.z].map(|c| (c / size).floor() as i64)
}

fn sorted(mut t: [u32; 3]) -> [u32; 3] {
    t.sort_unstable();
    t
}

/// For a matrix that permutes the axes with signs (within [`TOL`]), the
/// axis each column lands on.
fn signed_permutation(m: &Mat3) -> Option<[usize; 3]> {
    let mut to = [0; 3];
    for (k, slot) in to.iter_mut().enumerate() {
        let c = m.col(k).abs();
        let i = (0..3).find(|&i| c[i] >= 1.0 - TOL)?;
        if (0..3).any(|j| j != i && c[j] > TOL) {
            return None;
        }
        *slot = i;
    }
    Some(to)
}

/// Is shape `a` at rotation `ra` the same set as shape `b` at rotation
/// `rb` (same centre assumed)?
fn same_shape(a: &Shape, ra: &Mat3, b: &Shape, rb: &Mat3) -> bool {
    let close = |x: f64, y: f64| (x - y).abs() <= TOL * x.abs().max(y.abs());
    let parallel = |u: Vector, v: Vector| u.dot(v).abs() >= 1.0 - TOL;
    match (a, b) {
        (Shape::Convex(Convex::Cuboid(x)), Shape::Convex(Convex::Cuboid(y))) => {
            // Box y's axes, in box x's frame, must be x's axes up to signs,
            // each of the same half extent.
            let Some(to) = signed_permutation(&(rb.transpose() * *ra)) else {
                return false;
            };
            (0..3).all(|k| close(x.half_extents[k], y.half_extents[to[k]]))
        }
        (Shape::Convex(Convex::Cylinder(x)), Shape::Convex(Convex::Cylinder(y))) => {
            close(x.radius, y.radius)
                && close(x.half_height, y.half_height)
                && parallel(ra.y_axis, rb.y_axis)
        }
        (Shape::Convex(Convex::Capsule(x)), Shape::Convex(Convex::Capsule(y))) => {
            // Capsules about their own centres (the centres matched).
            let (ua, ub) = (x.segment.b - x.segment.a, y.segment.b - y.segment.a);
            let (ca, cb) = (x.center(), y.center());
            close(x.radius, y.radius)
                && close(ua.length(), ub.length())
                && (ca.length() <= TOL * x.radius && cb.length() <= TOL * y.radius)
                && (ua.length() == 0.0 || parallel((*ra * ua).normalize(), (*rb * ub).normalize()))
        }
        (Shape::Convex(Convex::Ball(x)), Shape::Convex(Convex::Ball(y))) => {
            close(x.radius, y.radius)
        }
        _ => false,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::robot::RigidBodyTree;

    /// A part of one link with these `<collision>` bodies.
    fn part(collisions: &str) -> RigidPart {
        let text = format!(r#"<robot name="p"><link name="a">{collisions}</link></robot>"#);
        let tree = RigidBodyTree::from_urdf_str(&text, "p.urdf").expect("parses");
        RigidPart::new(&tree, &tree.home()).expect("primitives")
    }

    fn count(collisions: &str) -> usize {
        let p = part(collisions);
        let c = p.centre();
        p.symmetries_about(Vector::new(c.x, c.y, c.z)).len()
    }

    fn body(origin: &str, geometry: &str) -> String {
        format!(r#"<collision><origin {origin}/><geometry>{geometry}</geometry></collision>"#)
    }

    #[test]
    fn boxes_and_cylinders_have_their_symmetries() {
        let none = r#"xyz="0 0 0""#;
        // Proper rotations only: a cube's 24, a square prism's 8, a
        // brick's 4, a cylinder's quarter turns and flips 8 (less the
        // identity each time).
        assert_eq!(count(&body(none, r#"<box size="0.1 0.1 0.1"/>"#)), 23);
        assert_eq!(count(&body(none, r#"<box size="0.1 0.1 0.3"/>"#)), 7);
        assert_eq!(count(&body(none, r#"<box size="0.1 0.2 0.3"/>"#)), 3);
        assert_eq!(
            count(&body(none, r#"<cylinder radius="0.05" length="0.3"/>"#)),
            7
        );
        // Tilted and away from the root's origin: the same.
        let tilted = r#"xyz="1 2 3" rpy="0.3 -0.2 0.7""#;
        assert_eq!(count(&body(tilted, r#"<box size="0.1 0.2 0.3"/>"#)), 3);
        assert_eq!(
            count(&body(tilted, r#"<cylinder radius="0.05" length="0.3"/>"#)),
            7
        );
    }

    #[test]
    fn a_ball_on_a_bricks_face_leaves_the_half_turn_about_their_axis() {
        let brick = body(r#"xyz="0 0 0""#, r#"<box size="0.1 0.2 0.3"/>"#);
        let ball = body(r#"xyz="0.05 0 0""#, r#"<sphere radius="0.02"/>"#);
        let p = part(&format!("{brick}{ball}"));
        let c = p.centre();
        let found = p.symmetries_about(Vector::new(c.x, c.y, c.z));
        assert_eq!(found.len(), 1);
        let a = found[0];
        assert!((a * Vector::X - Vector::X).length() < 1e-12, "{a:?}");
        // About another point nothing maps the part onto itself.
        assert!(
            p.symmetries_about(Vector::new(c.x, c.y + 0.01, c.z))
                .is_empty()
        );
    }

    /// A cube of half side 0.05 as 12 triangles (each face split along one
    /// diagonal), with `moved` vertex nudged by 1 mm along x.
    fn mesh_cube(moved: Option<usize>) -> RigidPart {
        let mut vertices: Vec<_> = (0..8)
            .map(|i| {
                let c = |b: usize| if i & (1 << b) == 0 { -0.05 } else { 0.05 };
                nalgebra::Point3::new(c(0), c(1), c(2))
            })
            .collect();
        if let Some(k) = moved {
            vertices[k].x += 0.001;
        }
        let triangles = vec![
            [0, 1, 3],
            [0, 3, 2],
            [4, 6, 7],
            [4, 7, 5],
            [0, 4, 5],
            [0, 5, 1],
            [2, 3, 7],
            [2, 7, 6],
            [0, 2, 6],
            [0, 6, 4],
            [1, 5, 7],
            [1, 7, 3],
        ];
        let m = std::sync::Arc::new(crate::mesh::TriangleMesh {
            vertices,
            triangles,
        });
        let text = r#"<robot name="p"><link name="a"><collision><geometry>
            <mesh filename="cube.stl"/></geometry></collision></link></robot>"#;
        let tree = RigidBodyTree::from_urdf_str(text, "p.urdf").expect("parses");
        RigidPart::with_meshes(&tree, &tree.home(), &mut |_, _| Ok(m.clone())).expect("mesh part")
    }

    #[test]
    fn a_mesh_keeps_the_turns_that_map_its_triangles_onto_its_triangles() {
        let p = mesh_cube(None);
        let c = p.centre();
        let pivot = Vector::new(c.x, c.y, c.z);
        let found = p.symmetries_about(pivot);
        // Brute force: the signed-axis turns (the cube is axis-aligned)
        // that map each triangle, as three points, onto a triangle.
        let Shape::Mesh(m) = &p.shapes()[0].shape else {
            panic!("a mesh part")
        };
        let placed = m.placed(&p.shapes()[0].pose);
        let tri = |t: &[u32; 3]| t.map(|i| placed * m.vertices()[i as usize]);
        let same = |x: &[Vector; 3], y: &[Vector; 3]| {
            x.iter()
                .all(|a| y.iter().any(|b| (*a - *b).length() < 1e-9))
        };
        let expected: Vec<Mat3> = crate::math::signed_axis_turns()
            .iter()
            .map(|t| Mat3::from_cols_slice(t.as_slice()))
            .filter(|a| !a.abs_diff_eq(Mat3::IDENTITY, 1e-9))
            .filter(|a| {
                m.indices().iter().all(|t| {
                    let mapped = tri(t).map(|v| pivot + *a * (v - pivot));
                    m.indices().iter().any(|u| same(&mapped, &tri(u)))
                })
            })
            .collect();
        // The diagonals that split the faces keep some turns out: a
        // quarter turn about a face's normal maps its two triangles onto
        // the other diagonal's, though the point set is the same.
        assert!(!expected.is_empty() && expected.len() < 23);
        assert_eq!(found.len(), expected.len(), "{found:?}");
        for a in &expected {
            assert!(
                found.iter().any(|f| f.abs_diff_eq(*a, 1e-9)),
                "{a:?} missing"
            );
        }
        // One vertex off, and nothing maps the surface onto itself.
        let p = mesh_cube(Some(7));
        let c = p.centre();
        assert!(p.symmetries_about(Vector::new(c.x, c.y, c.z)).is_empty());
    }

    #[test]
    fn coaxial_cylinders_of_different_sizes_turn_only_about_their_axis() {
        let a = body(
            r#"xyz="0 0 0""#,
            r#"<cylinder radius="0.05" length="0.3"/>"#,
        );
        let b = body(
            r#"xyz="0 0 0.1""#,
            r#"<cylinder radius="0.08" length="0.05"/>"#,
        );
        let p = part(&format!("{a}{b}"));
        let c = p.centre();
        let found = p.symmetries_about(Vector::new(c.x, c.y, c.z));
        assert_eq!(found.len(), 3, "quarter, half and three-quarter turns");
        for m in found {
            assert!((m * Vector::Z - Vector::Z).length() < 1e-12, "{m:?}");
        }
    }
}
