//! Axis-aligned bounds of what a picture must keep in frame.

use nalgebra::{Point3, Vector3};

use super::tessellate::Face;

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
