//! Triangle meshes as the model holds them: read from a mesh file, scaled
//! (mirrored when a scale is negative), in the frame of the link's
//! `<collision>`/`<visual>` origin. Collision shapes and pictures are built
//! from this one representation.

use nalgebra::Point3;

/// A triangle surface, metres, in the geometry element's frame.
#[derive(Debug, Clone, PartialEq)]
pub struct TriangleMesh {
    /// Vertex positions, metres, scale already applied.
    pub vertices: Vec<Point3<f64>>,
    /// Counter-clockwise seen from outside (after any mirroring).
    pub triangles: Vec<[u32; 3]>,
}

impl TriangleMesh {
    /// The same triangles with the vertices at identical positions (bit
    /// for bit) merged into one, in the order they first appear. STL
    /// stores three corners per triangle, so a closed surface arrives with
    /// about six copies of each vertex, and every pass over the vertices
    /// (the enclosing primitive, its slack, a part's reach from a pivot
    /// on every edge) costs six times what it must.
    pub fn welded(self) -> Self {
        // Each position's first copy takes the next new index. (A hash map
        // of the positions' bits, with a hash keyed per process so no input
        // can make it quadratic: 0.66 -> 0.36 ms against sorting the copies
        // on a 3,850-triangle STL, and the folded multiply of
        // `PositionHasher` cuts the map's cost to about a third of the
        // standard SipHash's; the result depends only on the order of the
        // vertices.)
        let mut index: std::collections::HashMap<[u64; 3], u32, PositionKeys> =
            std::collections::HashMap::with_capacity_and_hasher(
                self.vertices.len() / 2,
                PositionKeys::new(),
            );
        let mut vertices = Vec::new();
        let new_index: Vec<u32> = self
            .vertices
            .iter()
            .map(|v| {
                let key = [v.x.to_bits(), v.y.to_bits(), v.z.to_bits()];
                *index.entry(key).or_insert_with(|| {
                    vertices.push(*v);
                    (vertices.len() - 1) as u32
                })
            })
            .collect();
        let triangles = self
            .triangles
            .iter()
            .map(|t| t.map(|i| new_index[i as usize]))
            .collect();
        TriangleMesh {
            vertices,
            triangles,
        }
    }
}

/// Per-process random keys of [`PositionHasher`]: the hash for maps keyed
/// by words from a model file (vertex positions, edges).
#[derive(Clone, Copy)]
pub(crate) struct PositionKeys([u64; 2]);

impl PositionKeys {
    pub(crate) fn new() -> Self {
        use std::hash::{BuildHasher, Hasher};
        // The standard library's random per-process keys, drawn through
        // two hashers of its own.
        let draw = |salt: u64| {
            let mut h = std::collections::hash_map::RandomState::new().build_hasher();
            h.write_u64(salt);
            h.finish()
        };
        PositionKeys([draw(1) | 1, draw(2)])
    }
}

impl std::hash::BuildHasher for PositionKeys {
    type Hasher = PositionHasher;
    fn build_hasher(&self) -> PositionHasher {
        PositionHasher {
            state: self.0[1],
            key: self.0[0],
        }
    }
}

/// A keyed hash of a vertex position's bits: each word mixed in by a
/// folded 64 x 64 -> 128-bit multiply with the key (as aHash's fallback
/// does), far cheaper than SipHash on the millions of words a large CAD
/// mesh brings.
pub(crate) struct PositionHasher {
    state: u64,
    key: u64,
}

impl std::hash::Hasher for PositionHasher {
    fn write(&mut self, bytes: &[u8]) {
        for chunk in bytes.chunks(8) {
            let mut word = [0u8; 8];
            word[..chunk.len()].copy_from_slice(chunk);
            self.write_u64(u64::from_le_bytes(word));
        }
    }

    #[inline]
    fn write_u64(&mut self, x: u64) {
        let p = u128::from(self.state ^ x) * u128::from(self.key);
        self.state = (p as u64) ^ ((p >> 64) as u64);
    }

    #[inline]
    fn write_usize(&mut self, x: usize) {
        self.write_u64(x as u64);
    }

    fn finish(&self) -> u64 {
        self.state
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A box as STL stores it: 12 triangles, 36 corners.
    fn stl_cube() -> TriangleMesh {
        let indexed = crate::tessellate::box_mesh(&nalgebra::Vector3::new(1.0, 2.0, 3.0));
        let mut m = TriangleMesh {
            vertices: Vec::new(),
            triangles: Vec::new(),
        };
        for t in &indexed.triangles {
            let i = m.vertices.len() as u32;
            m.vertices.extend(t.map(|k| indexed.vertices[k as usize]));
            m.triangles.push([i, i + 1, i + 2]);
        }
        m
    }

    #[test]
    fn welding_keeps_every_triangle_and_merges_the_copies() {
        let m = stl_cube();
        let w = m.clone().welded();
        assert_eq!((m.vertices.len(), w.vertices.len()), (36, 8));
        assert_eq!(w.triangles.len(), 12);
        for (a, b) in m.triangles.iter().zip(&w.triangles) {
            assert_eq!(
                a.map(|i| m.vertices[i as usize]),
                b.map(|i| w.vertices[i as usize]),
                "same corners, same winding"
            );
        }
        // The first vertex stays first (moments are taken about it).
        assert_eq!(w.vertices[0], m.vertices[0]);
        // Positions a rounding apart stay apart.
        let mut near = stl_cube();
        near.vertices[1].x += 1e-12;
        assert_eq!(near.welded().vertices.len(), 9);
    }
}

mod collada;
mod library;
mod load;
mod quiet_panic;
mod resolve;

pub use library::MeshLibrary;
pub use load::load_mesh;
pub use resolve::MeshResolver;
