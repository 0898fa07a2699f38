//! Tessellation of solids into planar convex faces (the URDF primitives
//! finely cut, meshes triangle by triangle), shared by the figure renderer
//! (which paints whole faces) and the glTF export (which fans them into
//! triangles).

use nalgebra::{Isometry3, Point3, Vector3};

use super::VizError;
use super::scene::{SceneShape, Solid};
use crate::geometry::Geometry;
use crate::mesh::TriangleMesh;

/// One planar convex polygon of a tessellated solid, counter-clockwise seen
/// from outside.
#[derive(Debug, Clone)]
pub(crate) struct Face {
    pub verts: Vec<Point3<f64>>,
    /// Per-vertex normals (smooth on curved surfaces), unit length.
    pub normals: Vec<Vector3<f64>>,
    /// Outward face normal, unit length.
    pub normal: Vector3<f64>,
    /// Whether the face's boundary is a feature edge worth outlining (box
    /// faces, cylinder caps; not the facets of curved surfaces).
    pub outline: bool,
}

impl Face {
    /// The face moved by `iso`.
    pub fn transformed(&self, iso: &Isometry3<f64>) -> Face {
        Face {
            verts: self.verts.iter().map(|p| iso * p).collect(),
            normals: self.normals.iter().map(|n| iso.rotation * n).collect(),
            normal: iso.rotation * self.normal,
            outline: self.outline,
        }
    }

    #[cfg(test)]
    pub fn centroid(&self) -> Point3<f64> {
        let n = self.verts.len().max(1) as f64;
        let sum = self
            .verts
            .iter()
            .fold(Vector3::zeros(), |acc, p| acc + p.coords);
        Point3::from(sum / n)
    }
}

/// How finely curved surfaces are cut.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Detail {
    /// Segments around a cylinder or sphere.
    pub segments: usize,
    /// Latitude bands of a sphere.
    pub rings: usize,
}

/// For the figures and the animation: light enough to paint quickly.
pub(crate) const FIGURE_DETAIL: Detail = Detail {
    segments: 32,
    rings: 16,
};

/// For the glTF export: smooth enough to look round in a viewer.
pub(crate) const GLTF_DETAIL: Detail = Detail {
    segments: 48,
    rings: 24,
};

/// The shape's faces in the frame its pose is given in.
pub(crate) fn tessellate(shape: &SceneShape, detail: Detail) -> Result<Vec<Face>, VizError> {
    let local = match &shape.solid {
        Solid::Primitive(Geometry::Box { size }) => box_faces(size),
        Solid::Primitive(Geometry::Cylinder { radius, length }) => {
            cylinder_faces(*radius, *length, detail.segments)
        }
        Solid::Primitive(Geometry::Sphere { radius }) => {
            sphere_faces(*radius, detail.segments, detail.rings)
        }
        Solid::Primitive(Geometry::Capsule { radius, length }) => {
            capsule_faces(*radius, *length, detail)
        }
        Solid::Primitive(Geometry::Mesh { filename, .. }) => {
            return Err(VizError::MeshUnsupported {
                link: shape.link.clone(),
                filename: filename.clone(),
            });
        }
        Solid::Mesh(mesh) => triangle_faces(mesh).ok_or_else(|| VizError::BadMesh {
            link: shape.link.clone(),
        })?,
    };
    Ok(local.iter().map(|f| f.transformed(&shape.pose)).collect())
}

fn flat(verts: Vec<Point3<f64>>, normal: Vector3<f64>, outline: bool) -> Face {
    let normals = vec![normal; verts.len()];
    Face {
        verts,
        normals,
        normal,
        outline,
    }
}

fn box_faces(size: &Vector3<f64>) -> Vec<Face> {
    let h = size.abs() / 2.0;
    let mut faces = Vec::with_capacity(6);
    for a in 0..3 {
        for s in [1.0, -1.0] {
            // (u, v, n) right-handed: e_u x e_v = n.
            let (u, v) = if s > 0.0 {
                ((a + 1) % 3, (a + 2) % 3)
            } else {
                ((a + 2) % 3, (a + 1) % 3)
            };
            let mut n = Vector3::zeros();
            n[a] = s;
            let corner = |su: f64, sv: f64| {
                let mut p = Vector3::zeros();
                p[a] = s * h[a];
                p[u] = su * h[u];
                p[v] = sv * h[v];
                Point3::from(p)
            };
            let verts = vec![
                corner(-1.0, -1.0),
                corner(1.0, -1.0),
                corner(1.0, 1.0),
                corner(-1.0, 1.0),
            ];
            faces.push(flat(verts, n, true));
        }
    }
    faces
}

fn cylinder_faces(radius: f64, length: f64, segments: usize) -> Vec<Face> {
    let n = segments.max(3);
    let (r, hz) = (radius.abs(), length.abs() / 2.0);
    let angle = |k: usize| std::f64::consts::TAU * (k % n) as f64 / n as f64;
    let radial = |a: f64| Vector3::new(a.cos(), a.sin(), 0.0);
    let mut faces = Vec::with_capacity(n + 2);
    for k in 0..n {
        let (a0, a1) = (angle(k), angle(k + 1));
        let (r0, r1) = (radial(a0), radial(a1));
        let verts = vec![
            Point3::from(r0 * r - Vector3::z() * hz),
            Point3::from(r1 * r - Vector3::z() * hz),
            Point3::from(r1 * r + Vector3::z() * hz),
            Point3::from(r0 * r + Vector3::z() * hz),
        ];
        let mid = a0 + std::f64::consts::PI / n as f64;
        faces.push(Face {
            verts,
            normals: vec![r0, r1, r1, r0],
            normal: radial(mid),
            outline: false,
        });
    }
    let top = (0..n)
        .map(|k| Point3::from(radial(angle(k)) * r + Vector3::z() * hz))
        .collect();
    faces.push(flat(top, Vector3::z(), true));
    let bottom = (0..n)
        .rev()
        .map(|k| Point3::from(radial(angle(k)) * r - Vector3::z() * hz))
        .collect();
    faces.push(flat(bottom, -Vector3::z(), true));
    faces
}

/// A capsule: its cylinder and a sphere at each end (the spheres' inner
/// halves are hidden inside, which a painter's renderer does not mind).
fn capsule_faces(radius: f64, length: f64, detail: Detail) -> Vec<Face> {
    let mut faces = cylinder_faces(radius, length, detail.segments);
    for z in [-length / 2.0, length / 2.0] {
        let at = Isometry3::translation(0.0, 0.0, z);
        faces.extend(
            sphere_faces(radius, detail.segments, detail.rings)
                .iter()
                .map(|f| f.transformed(&at)),
        );
    }
    faces
}

fn sphere_faces(radius: f64, segments: usize, rings: usize) -> Vec<Face> {
    let (ns, nr) = (segments.max(3), rings.max(2));
    let r = radius.abs();
    // theta from the north pole (0) to the south pole (pi).
    let dir = |i: usize, j: usize| {
        let theta = std::f64::consts::PI * i as f64 / nr as f64;
        let phi = std::f64::consts::TAU * (j % ns) as f64 / ns as f64;
        Vector3::new(
            theta.sin() * phi.cos(),
            theta.sin() * phi.sin(),
            theta.cos(),
        )
    };
    let mid_dir = |i: usize, j: usize| {
        let theta = std::f64::consts::PI * (i as f64 + 0.5) / nr as f64;
        let phi = std::f64::consts::TAU * (j as f64 + 0.5) / ns as f64;
        Vector3::new(
            theta.sin() * phi.cos(),
            theta.sin() * phi.sin(),
            theta.cos(),
        )
    };
    let mut faces = Vec::with_capacity(ns * nr);
    for i in 0..nr {
        for j in 0..ns {
            let ring = if i == 0 {
                // North cap triangle: pole, then down the two meridians.
                vec![dir(0, j), dir(1, j), dir(1, j + 1)]
            } else if i == nr - 1 {
                vec![dir(i, j), dir(nr, j), dir(i, j + 1)]
            } else {
                vec![dir(i, j), dir(i + 1, j), dir(i + 1, j + 1), dir(i, j + 1)]
            };
            faces.push(Face {
                verts: ring.iter().map(|d| Point3::from(d * r)).collect(),
                normals: ring,
                normal: mid_dir(i, j),
                outline: false,
            });
        }
    }
    faces
}

/// One flat face per triangle; degenerate triangles are dropped. `None`
/// when a triangle names a vertex the mesh does not have.
fn triangle_faces(mesh: &TriangleMesh) -> Option<Vec<Face>> {
    let mut faces = Vec::with_capacity(mesh.triangles.len());
    for t in &mesh.triangles {
        let corner = |i: u32| mesh.vertices.get(usize::try_from(i).ok()?).copied();
        let verts = vec![corner(t[0])?, corner(t[1])?, corner(t[2])?];
        let n = (verts[1] - verts[0]).cross(&(verts[2] - verts[0]));
        if let Some(normal) = n.try_normalize(1e-300)
            && verts.iter().all(|p| p.coords.iter().all(|c| c.is_finite()))
        {
            faces.push(flat(verts, normal, false));
        }
    }
    Some(faces)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn check_outward(faces: &[Face]) {
        for f in faces {
            // Winding agrees with the stated normal and the normal points
            // away from the shape's centre.
            let e1 = f.verts[1] - f.verts[0];
            let e2 = f.verts[2] - f.verts[1];
            assert!(e1.cross(&e2).dot(&f.normal) > 0.0);
            assert!(f.centroid().coords.dot(&f.normal) > 0.0);
            assert!((f.normal.norm() - 1.0).abs() < 1e-9);
            for n in &f.normals {
                assert!((n.norm() - 1.0).abs() < 1e-9);
            }
        }
    }

    #[test]
    fn mesh_triangles_become_faces() {
        use nalgebra::Point3;
        let mesh = TriangleMesh {
            vertices: vec![
                Point3::new(0.0, 0.0, 0.0),
                Point3::new(1.0, 0.0, 0.0),
                Point3::new(0.0, 1.0, 0.0),
                Point3::new(2.0, 0.0, 0.0),
            ],
            // The second triangle is degenerate (collinear corners).
            triangles: vec![[0, 1, 2], [0, 1, 3]],
        };
        let faces = triangle_faces(&mesh).expect("faces");
        assert_eq!(faces.len(), 1);
        assert!((faces[0].normal - Vector3::z()).norm() < 1e-12);
        let broken = TriangleMesh {
            triangles: vec![[0, 1, 9]],
            ..mesh
        };
        assert!(triangle_faces(&broken).is_none());
    }

    #[test]
    fn primitives_wind_outwards() {
        check_outward(&box_faces(&Vector3::new(0.1, 0.2, 0.3)));
        check_outward(&cylinder_faces(0.05, 0.2, 32));
        check_outward(&sphere_faces(0.05, 32, 16));
        assert_eq!(cylinder_faces(0.05, 0.2, 32).len(), 34);
    }
}
