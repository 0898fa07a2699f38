//! A triangle mesh as a collision shape: parry's `TriMesh` with its BVH,
//! checked and built once per model.

use parry3d_f64::bounding_volume::Aabb;
use parry3d_f64::math::{Pose, Vector};
use parry3d_f64::partitioning::Bvh;
use parry3d_f64::shape::{TriMesh, Triangle};

use crate::error::MeshDefect;
use crate::mesh::TriangleMesh;

/// A triangle mesh with its BVH, in the geometry element's frame: built once
/// per model and shared (behind an `Arc`) by every query and thread.
#[derive(Debug, Clone)]
pub struct MeshShape {
    mesh: TriMesh,
    /// Centre of the vertices' box, and the largest vertex distance from it:
    /// a sphere around the surface, for tighter boxes of rotated meshes.
    centre: Vector,
    radius: f64,
}

impl MeshShape {
    /// Checks the mesh (at least one triangle, finite vertices, indices in
    /// range) and builds its BVH. Degenerate (zero-area) triangles are kept:
    /// a segment or a point is still part of the surface.
    pub fn new(m: &TriangleMesh) -> Result<Self, MeshDefect> {
        if m.triangles.is_empty() {
            return Err(MeshDefect::NoTriangles);
        }
        if let Some(index) = m
            .vertices
            .iter()
            .position(|v| !v.coords.iter().all(|c| c.is_finite()))
        {
            return Err(MeshDefect::NonFiniteVertex { index });
        }
        let n = m.vertices.len();
        for (triangle, t) in m.triangles.iter().enumerate() {
            if let Some(&index) = t.iter().find(|&&i| i as usize >= n) {
                return Err(MeshDefect::IndexOutOfRange {
                    triangle,
                    index,
                    vertices: n,
                });
            }
        }
        let vertices: Vec<Vector> = m
            .vertices
            .iter()
            .map(|p| Vector::new(p.x, p.y, p.z))
            .collect();
        let mesh = TriMesh::new(vertices, m.triangles.clone())
            .map_err(|e| MeshDefect::Rejected(e.to_string()))?;
        let centre = mesh.local_aabb().center();
        let radius = mesh
            .vertices()
            .iter()
            .map(|v| (*v - centre).length())
            .fold(0.0, f64::max);
        Ok(MeshShape {
            mesh,
            centre,
            radius,
        })
    }

    /// Number of triangles.
    pub fn num_triangles(&self) -> usize {
        self.mesh.num_triangles()
    }

    /// Triangle `i` in the mesh's frame (panics when out of range).
    pub fn triangle(&self, i: u32) -> Triangle {
        self.mesh.triangle(i)
    }

    /// The vertices in the mesh's frame, metres.
    pub fn vertices(&self) -> &[Vector] {
        self.mesh.vertices()
    }

    pub(super) fn bvh(&self) -> &Bvh {
        self.mesh.bvh()
    }

    /// Box of the placed mesh: the rotated local box, cut down to the box of
    /// the bounding sphere (both contain every vertex, so their overlap does).
    pub fn aabb(&self, pose: &Pose) -> Aabb {
        let rotated = self.mesh.local_aabb().transform_by(pose);
        let c = pose * self.centre;
        let r = Vector::splat(self.radius);
        let sphere = Aabb::new(c - r, c + r);
        rotated.intersection(&sphere).unwrap_or(rotated)
    }

    /// Largest |v − c| over the placed vertices: exact for a surface.
    pub fn reach_from(&self, pose: &Pose, c: Vector) -> f64 {
        self.vertices()
            .iter()
            .map(|v| (pose * *v - c).length())
            .fold(0.0, f64::max)
    }
}
