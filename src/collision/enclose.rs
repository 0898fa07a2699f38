//! Whether a point lies inside a closed triangle surface. Collision meshes
//! are surfaces (see the README, "Meshes"), so a part wholly inside a solid
//! modelled as a closed mesh touches nothing and counts as free; a start
//! placed there by mistake (a wrong unit, a wrong frame) would plan from
//! inside the solid. This test lets the setup say so.

use parry3d_f64::bounding_volume::Aabb;
use parry3d_f64::math::Vector;
use parry3d_f64::shape::Triangle;

/// Whether every edge is shared by exactly two triangles, none of which
/// repeats a vertex: a closed surface (indices as welded on loading).
pub(super) fn is_closed(triangles: &[[u32; 3]]) -> bool {
    // Each edge as one word, lower index high, counted in a map with the
    // mesh loader's keyed hash (see `TriangleMesh::welded`): two fifths of
    // what sorting the words cost on a 768-gon bore's 21 k edges.
    let mut edges: std::collections::HashMap<u64, u32, crate::mesh::PositionKeys> =
        std::collections::HashMap::with_capacity_and_hasher(
            triangles.len() * 3 / 2,
            crate::mesh::PositionKeys::new(),
        );
    for t in triangles {
        if t[0] == t[1] || t[1] == t[2] || t[0] == t[2] {
            return false;
        }
        for (a, b) in [(t[0], t[1]), (t[1], t[2]), (t[2], t[0])] {
            *edges
                .entry((u64::from(a.min(b)) << 32) | u64::from(a.max(b)))
                .or_insert(0) += 1;
        }
    }
    edges.values().all(|&n| n == 2)
}

/// Ray directions tried in turn: far from the axes and from each other, so
/// that a ray along a face or through an edge of a modelled part (most lie
/// along axes) is unlikely for more than one of them.
const RAYS: [[f64; 3]; 3] = [
    [0.5773, 0.6008, 0.5529],
    [-0.3217, 0.8422, -0.4327],
    [0.7061, -0.2269, -0.6709],
];

/// Barycentric coordinates and ray parameters within this of a triangle's
/// edge or of the ray's origin make a crossing count ambiguous.
const EDGE: f64 = 1e-9;

/// Whether `p` is inside the closed surface of `triangles` (boxed by
/// `aabb`), by the parity of a ray's crossings; `None` when no ray gives a
/// clean count (each passed within rounding of an edge, or `p` lies on
/// the surface).
pub(super) fn inside(
    triangles: impl Iterator<Item = Triangle> + Clone,
    aabb: &Aabb,
    p: Vector,
) -> Option<bool> {
    if !aabb.contains_local_point(p) {
        return Some(false);
    }
    RAYS.iter().find_map(|d| {
        let d = Vector::new(d[0], d[1], d[2]).normalize();
        let mut odd = false;
        for t in triangles.clone() {
            if crossing(&t, p, d)? {
                odd = !odd;
            }
        }
        Some(odd)
    })
}

/// Whether the ray from `p` along unit `d` crosses triangle `t`
/// (Möller-Trumbore); `None` when the answer is within rounding.
fn crossing(t: &Triangle, p: Vector, d: Vector) -> Option<bool> {
    let (e1, e2) = (t.b - t.a, t.c - t.a);
    let h = d.cross(e2);
    let det = e1.dot(h);
    let scale = e1.length() * e2.length();
    if scale.is_nan() || scale <= 0.0 {
        // A degenerate triangle bounds no area; a ray through it crosses
        // nothing that the triangles around it do not count.
        return Some(false);
    }
    if det.abs() <= EDGE * scale {
        // The ray runs along the triangle's plane: it misses it unless it
        // lies in it, which the neighbours' edges then reveal as ambiguous.
        return Some(false);
    }
    let s = p - t.a;
    let u = s.dot(h) / det;
    let q = s.cross(e1);
    let v = d.dot(q) / det;
    let w = 1.0 - u - v;
    let along = e2.dot(q) / det;
    if u < -EDGE || v < -EDGE || w < -EDGE {
        return Some(false);
    }
    let size = scale.sqrt();
    if along < -EDGE * size {
        return Some(false);
    }
    if u <= EDGE || v <= EDGE || w <= EDGE || along <= EDGE * size {
        return None;
    }
    Some(true)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A unit cube's twelve triangles, closed.
    fn cube() -> (Vec<Vector>, Vec<[u32; 3]>) {
        let m = crate::tessellate::box_mesh(&nalgebra::Vector3::new(1.0, 1.0, 1.0));
        let v = m
            .vertices
            .iter()
            .map(|p| Vector::new(p.x, p.y, p.z))
            .collect();
        (v, m.triangles)
    }

    fn tris<'a>(v: &'a [Vector], t: &'a [[u32; 3]]) -> impl Iterator<Item = Triangle> + Clone + 'a {
        t.iter()
            .map(|t| Triangle::new(v[t[0] as usize], v[t[1] as usize], v[t[2] as usize]))
    }

    #[test]
    fn a_cube_is_closed_and_holds_its_centre_not_points_beside_it() {
        let (v, t) = cube();
        assert!(is_closed(&t));
        assert!(!is_closed(&t[1..]));
        let aabb = Aabb::from_points(v.iter().copied());
        assert_eq!(inside(tris(&v, &t), &aabb, Vector::ZERO), Some(true));
        assert_eq!(
            inside(tris(&v, &t), &aabb, Vector::new(0.3, -0.2, 0.49)),
            Some(true)
        );
        assert_eq!(
            inside(tris(&v, &t), &aabb, Vector::new(0.51, 0.0, 0.0)),
            Some(false)
        );
        assert_eq!(
            inside(tris(&v, &t), &aabb, Vector::new(3.0, 0.0, 0.0)),
            Some(false)
        );
        // A point on a face is neither.
        assert_eq!(
            inside(tris(&v, &t), &aabb, Vector::new(0.5, 0.1, 0.2)),
            None
        );
    }

    #[test]
    fn a_cavity_is_outside_the_solid_around_it() {
        // A hollow cube: the outer surface and an inner one (a shell).
        let (v, t) = cube();
        let mut verts = v.clone();
        verts.extend(v.iter().map(|p| *p * 0.5));
        let mut all = t.clone();
        all.extend(t.iter().map(|t| [t[0] + 8, t[2] + 8, t[1] + 8]));
        assert!(is_closed(&all));
        let aabb = Aabb::from_points(verts.iter().copied());
        assert_eq!(inside(tris(&verts, &all), &aabb, Vector::ZERO), Some(false));
        assert_eq!(
            inside(tris(&verts, &all), &aabb, Vector::new(0.4, 0.0, 0.0)),
            Some(true)
        );
    }
}
