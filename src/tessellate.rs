//! Triangle meshes of the URDF primitives, for mesh models of primitive
//! scenes (test worlds, the SM-465 from STL files) and for checking mesh
//! queries against the exact primitives.
//!
//! How a polygon of n sides changes a gap to a round surface of radius r:
//! an *inscribed* polygon's flats sit r·(1 − cos(π/n)) inside the circle
//! (gaps grow by up to that), a *circumscribed* polygon's vertices stand
//! r·(1/cos(π/n) − 1) outside it (gaps shrink by up to that). A model that
//! must contain the primitive, so that a path free for the mesh is free for
//! the primitive, is circumscribed.

use nalgebra::{Point3, Vector3};

use crate::geometry::Geometry;
use crate::mesh::TriangleMesh;

/// Which side of the true round surface the facets lie on.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Fit {
    /// Vertices on the surface, facets inside it.
    Inscribed,
    /// Facets touching or outside the surface: the mesh contains the solid.
    Circumscribed,
}

/// How far a round surface may be moved by its polygon, and the smallest
/// polygon for it: n sides keep a circumscribed polygon's vertices within
/// `tolerance` of a circle of `radius` (and an inscribed one's flats).
pub fn segments_for(radius: f64, tolerance: f64) -> usize {
    let r = radius.abs();
    if tolerance.is_nan() || tolerance <= 0.0 || r == 0.0 {
        return 8;
    }
    // r·(1/cos(π/n) − 1) <= tol  <=>  n >= π / acos(r / (r + tol)).
    let n = (std::f64::consts::PI / (r / (r + tolerance)).acos()).ceil();
    (n as usize).max(8)
}

/// Worst-case change of a gap to a circle of `radius` drawn as a polygon of
/// `segments` sides (see the module notes).
pub fn polygon_deviation(radius: f64, segments: usize, fit: Fit) -> f64 {
    let c = (std::f64::consts::PI / segments as f64).cos();
    match fit {
        Fit::Inscribed => radius.abs() * (1.0 - c),
        Fit::Circumscribed => radius.abs() * (1.0 / c - 1.0),
    }
}

/// A box of full extents `size`, centred: 12 triangles.
pub fn box_mesh(size: &Vector3<f64>) -> TriangleMesh {
    let h = size.abs() / 2.0;
    let vertices = (0..8)
        .map(|i| {
            let s = |bit: usize| if i & bit != 0 { 1.0 } else { -1.0 };
            Point3::new(s(1) * h.x, s(2) * h.y, s(4) * h.z)
        })
        .collect();
    // Quads as corner indices (bit 1 = +x, 2 = +y, 4 = +z), counter-
    // clockwise seen from outside.
    let quads = [
        [0, 2, 3, 1], // -z
        [4, 5, 7, 6], // +z
        [0, 1, 5, 4], // -y
        [2, 6, 7, 3], // +y
        [0, 4, 6, 2], // -x
        [1, 3, 7, 5], // +x
    ];
    let triangles = quads
        .iter()
        .flat_map(|q| [[q[0], q[1], q[2]], [q[0], q[2], q[3]]])
        .collect();
    TriangleMesh {
        vertices,
        triangles,
    }
}

/// A cylinder along z, centred, as an n-gon prism with fan-triangulated caps
/// (4n triangles).
pub fn cylinder_mesh(radius: f64, length: f64, segments: usize, fit: Fit) -> TriangleMesh {
    let n = segments.max(3);
    let rv = match fit {
        Fit::Inscribed => radius.abs(),
        Fit::Circumscribed => radius.abs() / (std::f64::consts::PI / n as f64).cos(),
    };
    let hz = length.abs() / 2.0;
    let mut vertices = Vec::with_capacity(2 * n + 2);
    for z in [-hz, hz] {
        for k in 0..n {
            let a = std::f64::consts::TAU * k as f64 / n as f64;
            vertices.push(Point3::new(rv * a.cos(), rv * a.sin(), z));
        }
    }
    let (bottom, top) = (2 * n as u32, 2 * n as u32 + 1);
    vertices.push(Point3::new(0.0, 0.0, -hz));
    vertices.push(Point3::new(0.0, 0.0, hz));
    let mut triangles = Vec::with_capacity(4 * n);
    for k in 0..n as u32 {
        let k1 = (k + 1) % n as u32;
        let (b0, b1, t0, t1) = (k, k1, k + n as u32, k1 + n as u32);
        triangles.push([b0, b1, t1]);
        triangles.push([b0, t1, t0]);
        triangles.push([bottom, b1, b0]);
        triangles.push([top, t0, t1]);
    }
    TriangleMesh {
        vertices,
        triangles,
    }
}

/// A UV sphere, centred. Circumscribed: vertices pushed out so that every
/// facet plane is at least `radius` from the centre (each facet's vertices
/// lie within an angle α = (Δθ + Δφ)/2 of its mid-direction, so radius /
/// cos α suffices).
pub fn sphere_mesh(radius: f64, segments: usize, rings: usize, fit: Fit) -> TriangleMesh {
    rounded(radius, 0.0, segments, rings, fit)
}

/// A capsule along z (`length` between the cap centres): a UV sphere with
/// an even ring count cut at its equator, the halves `length` apart and
/// joined by an n-gon band (facet planes at least `radius` from the axis
/// when circumscribed, as for the sphere).
pub fn capsule_mesh(
    radius: f64,
    length: f64,
    segments: usize,
    rings: usize,
    fit: Fit,
) -> TriangleMesh {
    rounded(
        radius,
        length.abs(),
        segments,
        rings.max(2).next_multiple_of(2),
        fit,
    )
}

fn rounded(radius: f64, length: f64, segments: usize, rings: usize, fit: Fit) -> TriangleMesh {
    let (ns, nr) = (segments.max(3), rings.max(2));
    let (dt, dp) = (
        std::f64::consts::PI / nr as f64,
        std::f64::consts::TAU / ns as f64,
    );
    let rv = match fit {
        Fit::Inscribed => radius.abs(),
        Fit::Circumscribed => radius.abs() / ((dt + dp) / 2.0).cos(),
    };
    // Interior rings as (polar angle, z offset); a capsule's equator twice.
    let hz = length / 2.0;
    let mut rings_at = Vec::new();
    for i in 1..nr {
        let t = dt * i as f64;
        if length > 0.0 && 2 * i == nr {
            rings_at.push((t, hz));
            rings_at.push((t, -hz));
        } else {
            rings_at.push((t, if 2 * i < nr { hz } else { -hz }));
        }
    }
    let mut vertices = vec![Point3::new(0.0, 0.0, rv + hz)];
    for &(t, z) in &rings_at {
        for j in 0..ns {
            let p = dp * j as f64;
            vertices.push(Point3::new(
                rv * t.sin() * p.cos(),
                rv * t.sin() * p.sin(),
                rv * t.cos() + z,
            ));
        }
    }
    vertices.push(Point3::new(0.0, 0.0, -rv - hz));
    let south = vertices.len() as u32 - 1;
    let last = rings_at.len();
    let at = |i: usize, j: usize| (1 + (i - 1) * ns + j % ns) as u32;
    let mut triangles = Vec::new();
    for j in 0..ns {
        triangles.push([0, at(1, j), at(1, j + 1)]);
        triangles.push([south, at(last, j + 1), at(last, j)]);
    }
    for i in 1..last {
        for j in 0..ns {
            let (a, b, c, d) = (at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j + 1));
            triangles.push([a, b, c]);
            triangles.push([a, c, d]);
        }
    }
    TriangleMesh {
        vertices,
        triangles,
    }
}

/// A mesh of a URDF primitive, round surfaces within `tolerance` of the
/// truth and on the `fit` side of it; `None` for a mesh element.
pub fn geometry_mesh(g: &Geometry, tolerance: f64, fit: Fit) -> Option<TriangleMesh> {
    Some(match g {
        Geometry::Box { size } => box_mesh(size),
        Geometry::Cylinder { radius, length } => {
            cylinder_mesh(*radius, *length, segments_for(*radius, tolerance), fit)
        }
        Geometry::Sphere { radius } => {
            let n = segments_for(*radius, tolerance);
            sphere_mesh(*radius, n, n.div_ceil(2), fit)
        }
        Geometry::Capsule { radius, length } => {
            let n = segments_for(*radius, tolerance);
            capsule_mesh(*radius, *length, n, n.div_ceil(2), fit)
        }
        Geometry::Mesh { .. } => return None,
    })
}
