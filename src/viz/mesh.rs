//! Tessellation of the URDF primitives into planar convex faces, shared by
//! the figure renderer (which paints whole faces) and the glTF export (which
//! fans them into triangles), plus the colour scheme.

use nalgebra::{Isometry3, Point3, Vector3};

use super::VizError;
use super::scene::{Scene, SceneShape};
use crate::geometry::Geometry;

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
    let local = match &shape.geometry {
        Geometry::Box { size } => box_faces(size),
        Geometry::Cylinder { radius, length } => cylinder_faces(*radius, *length, detail.segments),
        Geometry::Sphere { radius } => sphere_faces(*radius, detail.segments, detail.rings),
        Geometry::Capsule { radius, length } => {
            capsule_faces(*radius, *length, detail.segments, detail.rings)
        }
        Geometry::Mesh { filename, .. } => {
            return Err(VizError::MeshUnsupported {
                link: shape.link.clone(),
                filename: filename.clone(),
            });
        }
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

/// A sphere (even ring count, so one ring is the equator) whose two halves
/// are pulled apart along z: the bands across the equator become the side.
fn capsule_faces(radius: f64, length: f64, segments: usize, rings: usize) -> Vec<Face> {
    let hz = length.abs() / 2.0;
    let mut faces = sphere_faces(radius, segments, rings.max(2).next_multiple_of(2));
    for f in &mut faces {
        for v in &mut f.verts {
            v.z += if v.z >= -1e-12 * radius.abs() {
                hz
            } else {
                -hz
            };
        }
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

/// Axis-aligned bounds, empty until a point is added.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Aabb {
    pub min: Point3<f64>,
    pub max: Point3<f64>,
}

impl Aabb {
    pub fn empty() -> Aabb {
        Aabb {
            min: Point3::new(f64::INFINITY, f64::INFINITY, f64::INFINITY),
            max: Point3::new(f64::NEG_INFINITY, f64::NEG_INFINITY, f64::NEG_INFINITY),
        }
    }

    pub fn is_empty(&self) -> bool {
        !(self.min.x <= self.max.x && self.min.y <= self.max.y && self.min.z <= self.max.z)
    }

    pub fn add(&mut self, p: &Point3<f64>) {
        if p.coords.iter().all(|c| c.is_finite()) {
            self.min = self.min.inf(p);
            self.max = self.max.sup(p);
        }
    }

    pub fn add_faces<'a>(&mut self, faces: impl IntoIterator<Item = &'a Face>) {
        for f in faces {
            for p in &f.verts {
                self.add(p);
            }
        }
    }

    pub fn union(&mut self, other: &Aabb) {
        if !other.is_empty() {
            self.add(&other.min);
            self.add(&other.max);
        }
    }

    pub fn corners(&self) -> [Point3<f64>; 8] {
        let (a, b) = (self.min, self.max);
        [
            Point3::new(a.x, a.y, a.z),
            Point3::new(b.x, a.y, a.z),
            Point3::new(a.x, b.y, a.z),
            Point3::new(b.x, b.y, a.z),
            Point3::new(a.x, a.y, b.z),
            Point3::new(b.x, a.y, b.z),
            Point3::new(a.x, b.y, b.z),
            Point3::new(b.x, b.y, b.z),
        ]
    }

    /// A box that is never degenerate: empty becomes a 10 cm cube at the
    /// origin, flat sides get a minimum thickness.
    pub fn padded(&self, fraction: f64) -> Aabb {
        if self.is_empty() {
            return Aabb {
                min: Point3::new(-0.05, -0.05, -0.05),
                max: Point3::new(0.05, 0.05, 0.05),
            };
        }
        let ext = self.max - self.min;
        let pad = (ext.max() * fraction).max(1e-3);
        let d = Vector3::repeat(pad);
        Aabb {
            min: self.min - d,
            max: self.max + d,
        }
    }
}

/// What a shape is, for its colour.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum Role {
    Case,
    Shaft,
    WorldOther,
    Robot,
}

impl Role {
    pub fn of(link: &str, robot: bool) -> Role {
        if robot {
            return Role::Robot;
        }
        let l = link.to_ascii_lowercase();
        // The parts a housing is made of, by the names URDFs give them.
        let case_words = ["case", "housing", "wall", "plate", "bar", "panel"];
        if case_words.iter().any(|w| l.contains(w)) {
            Role::Case
        } else if l.contains("shaft") || l.contains("gear") {
            Role::Shaft
        } else {
            Role::WorldOther
        }
    }

    /// sRGB base colour.
    pub fn rgb(self) -> (u8, u8, u8) {
        match self {
            Role::Case => (128, 128, 128),
            Role::Shaft => (214, 150, 40),
            Role::WorldOther => (70, 165, 110),
            Role::Robot => (70, 130, 180),
        }
    }

    pub fn label(self) -> &'static str {
        match self {
            Role::Case => "case",
            Role::Shaft => "countershaft",
            Role::WorldOther => "other world parts",
            Role::Robot => "part",
        }
    }
}

/// Largest distance of the robot's surface from its centre (at least 1 mm):
/// turns a rotation angle into a travel.
pub(crate) fn robot_radius(scene: &Scene) -> f64 {
    let mut r: f64 = 0.0;
    for shape in &scene.robot {
        let reach = match &shape.geometry {
            Geometry::Box { size } => size.norm() / 2.0,
            Geometry::Cylinder { radius, length } => radius.hypot(length / 2.0),
            Geometry::Sphere { radius } => radius.abs(),
            Geometry::Capsule { radius, length } => radius.abs() + length.abs() / 2.0,
            Geometry::Mesh { .. } => 0.0,
        };
        let d = (shape.pose.translation.vector - scene.robot_centre.coords).norm();
        r = r.max(d + reach);
    }
    r.max(1e-3)
}

/// Tessellates a list of shapes, keeping each shape's link and role.
pub(crate) fn tessellate_all(
    shapes: &[SceneShape],
    robot: bool,
    detail: Detail,
) -> Result<Vec<(Role, Vec<Face>)>, VizError> {
    shapes
        .iter()
        .map(|s| Ok((Role::of(&s.link, robot), tessellate(s, detail)?)))
        .collect()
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
    fn primitives_wind_outwards() {
        check_outward(&box_faces(&Vector3::new(0.1, 0.2, 0.3)));
        check_outward(&cylinder_faces(0.05, 0.2, 32));
        check_outward(&sphere_faces(0.05, 32, 16));
        assert_eq!(cylinder_faces(0.05, 0.2, 32).len(), 34);
    }
}
