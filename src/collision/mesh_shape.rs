//! A triangle mesh as a collision shape: parry's `TriMesh` with its BVH,
//! checked and built once per model.

use parry3d_f64::bounding_volume::{Aabb, BoundingVolume};
use parry3d_f64::math::{Pose, Vector};
use parry3d_f64::partitioning::Bvh;
use parry3d_f64::shape::{TriMesh, Triangle};

use super::Convex;
use crate::error::MeshDefect;
use crate::mesh::TriangleMesh;

/// A triangle mesh with its BVH: built once per model and shared (behind
/// an `Arc`) by every query and thread. The triangles are stored in the
/// BVH's own frame (`Self::frame`), which is the surface's principal
/// axes when they box it tighter than the geometry element's frame: a CAD
/// export of a tilted part keeps its vertices in the assembly's frame, and
/// boxes along the assembly's axes around tilted walls hold many more
/// triangles than boxes along the walls.
#[derive(Debug, Clone)]
pub struct MeshShape {
    mesh: TriMesh,
    /// The BVH's frame in the element's frame (a rotation).
    frame: Pose,
    /// The vertices' box in the element's frame (where it may be tighter
    /// than the BVH's, turned: principal axes of a round part).
    element_box: Aabb,
    /// Centre of the vertices' box (BVH frame), and the largest vertex
    /// distance from it: a sphere around the surface, for tighter boxes of
    /// rotated meshes.
    centre: Vector,
    radius: f64,
    /// Principal axes of the surface, in the mesh's frame (see
    /// [`principal_axes`]).
    axes: nalgebra::UnitQuaternion<f64>,
    /// Each triangle's unit normal (BVH frame), `None` when degenerate:
    /// pair checks use them thousands of times per query.
    normals: Vec<Option<Vector>>,
    /// A primitive enclosing every vertex (and so the surface), the
    /// smaller of the BVH-frame box and the cylinders along its axes, with
    /// its pose in the BVH's frame: see [`Self::proxy`].
    proxy: (Convex, Pose),
    /// How far the proxy stands proud of the surface: see
    /// [`Self::proxy_slack`]. Measured when first asked: only a part's
    /// meshes are answered by their proxies, and for a world's the
    /// measurement (a point query per direction) would be wasted.
    proxy_slack: std::sync::OnceLock<f64>,
    /// Spatially compact groups of at most [`CLUSTER`] triangles, each with
    /// its box (BVH frame), and the triangles group by group: see
    /// [`Self::clusters`].
    clusters: std::sync::OnceLock<(Vec<Cluster>, Vec<u32>)>,
    /// Every edge shared by exactly two triangles: a closed surface, which
    /// may be a solid's (see [`Self::encloses`]).
    closed: bool,
}

/// The most triangles of one cluster ([`MeshShape::clusters`]).
pub(super) const CLUSTER: usize = 8;

/// A group of triangles (see [`MeshShape::cluster_triangles`]) and their
/// box in the BVH's frame.
#[derive(Debug, Clone, Copy)]
pub(super) struct Cluster {
    pub aabb: Aabb,
    start: u32,
    len: u32,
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
        let axes = principal_axes(m);
        let (frame, vertices) = bvh_frame(m, &axes);
        let mesh = TriMesh::new(vertices, m.triangles.clone())
            .map_err(|e| MeshDefect::Rejected(e.to_string()))?;
        let centre = mesh.local_aabb().center();
        let radius = mesh
            .vertices()
            .iter()
            .map(|v| (*v - centre).length())
            .fold(0.0, f64::max);
        let element_box = Aabb::from_points(m.vertices.iter().map(|p| Vector::new(p.x, p.y, p.z)));
        let normals = (0..mesh.num_triangles() as u32)
            .map(|i| super::facet::normal(&mesh.triangle(i)))
            .collect();
        let proxy = enclosing_primitive(mesh.vertices(), &mesh.local_aabb());
        Ok(MeshShape {
            closed: super::enclose::is_closed(&m.triangles),
            clusters: std::sync::OnceLock::new(),
            proxy,
            proxy_slack: std::sync::OnceLock::new(),
            mesh,
            frame,
            element_box,
            centre,
            radius,
            axes,
            normals,
        })
    }

    /// The pose of the BVH's frame for the element at `pose`: every query
    /// places the triangles ([`Self::triangle`]) there.
    #[inline]
    pub fn placed(&self, pose: &Pose) -> Pose {
        *pose * self.frame
    }

    /// Rotation from the mesh's frame to its surface's principal axes: a
    /// CAD export often leaves a part's vertices in the assembly's frame,
    /// so the mesh's own frame says nothing of where a peg points; the
    /// axes of its surface's spread do (a peg's long axis, a symmetric
    /// hole's axis).
    pub fn principal_axes(&self) -> nalgebra::UnitQuaternion<f64> {
        self.axes
    }

    /// A convex primitive that encloses the surface, placed for the
    /// element at `pose`: nothing of the mesh lies outside it, so what
    /// keeps clear of it keeps clear of the mesh (a tessellated peg's
    /// cylinder, a few hundredths of a millimetre proud of its facets,
    /// answers for its hundreds of triangles; a loose one, around a gear's
    /// teeth, only far from contact).
    pub fn proxy(&self, pose: &Pose) -> (&Convex, Pose) {
        (&self.proxy.0, self.placed(pose) * self.proxy.1)
    }

    /// How far (metres) the enclosing primitive ([`Self::proxy`]) stands
    /// proud of the surface, over `SLACK_DIRECTIONS` directions spread
    /// over the sphere and the six axis directions: the larger of the
    /// difference of their support functions and the distance to the
    /// surface from where the ray from the primitive's centre leaves it (a
    /// tessellated cylinder's is its sagitta, some hundredths of a
    /// millimetre; a fork's, half the gap between its tines). An estimate
    /// that only decides how a query is answered, never a bound.
    pub fn proxy_slack(&self) -> f64 {
        *self
            .proxy_slack
            .get_or_init(|| slack_of(&self.proxy, &self.mesh))
    }

    /// Whether the surface is closed (every edge shared by two triangles).
    pub fn is_closed(&self) -> bool {
        self.closed
    }

    /// Whether the point `p` lies inside the closed surface of the element
    /// at `pose`, by a ray's crossings; `None` for an open surface, or when
    /// no ray gives a clean count (`p` on the surface). Collisions count
    /// triangles only, so this is how a part wholly inside a solid that is
    /// modelled as a closed mesh can be told apart from one outside it.
    pub fn encloses(&self, pose: &Pose, p: Vector) -> Option<bool> {
        if !self.closed {
            return None;
        }
        let local = self.placed(pose).inverse_transform_point(p);
        let triangles = (0..self.mesh.num_triangles() as u32).map(|i| self.mesh.triangle(i));
        super::enclose::inside(triangles, &self.mesh.local_aabb(), local)
    }

    /// A point of the surface of the element at `pose` (its first vertex).
    pub fn some_point(&self, pose: &Pose) -> Vector {
        self.placed(pose) * self.vertices()[0]
    }

    /// Gaps across the surface's free side: from the centroids of up to
    /// `max` triangles (evenly spaced through the list), a ray along each
    /// side of the normal to the first triangle it meets within `reach`.
    /// Each hit is `(midpoint, unit direction, width)` placed at `pose`
    /// (the element's): the walls of a hole through a plate face each
    /// other across it, and the midpoints lie on its axis.
    pub fn gaps_across(&self, pose: &Pose, reach: f64, max: usize) -> Vec<(Vector, Vector, f64)> {
        use parry3d_f64::query::{Ray, RayCast};
        let placed = self.placed(pose);
        let n = self.num_triangles();
        let stride = n.div_ceil(max.max(1)).max(1);
        // Off the surface by a hair, so the ray does not meet its own
        // triangle; hits within the same hair are that triangle's edges.
        let hair = 1e-9 * self.radius.max(f64::MIN_POSITIVE);
        let mut out = Vec::new();
        for i in (0..n).step_by(stride) {
            let Some(normal) = self.normals[i] else {
                continue;
            };
            let t = self.mesh.triangle(i as u32);
            let c = (t.a + t.b + t.c) / 3.0;
            for dir in [normal, -normal] {
                let ray = Ray::new(c + dir * hair, dir);
                if let Some(toi) = self.mesh.cast_local_ray(&ray, reach, false)
                    && toi > hair
                {
                    let width = toi + hair;
                    let mid = c + dir * (width * 0.5);
                    out.push((placed * mid, placed.rotation * dir, width));
                }
            }
        }
        out
    }

    /// The triangles' vertex indices.
    pub fn indices(&self) -> &[[u32; 3]] {
        self.mesh.indices()
    }

    /// Number of triangles.
    pub fn num_triangles(&self) -> usize {
        self.mesh.num_triangles()
    }

    /// Triangle `i` in the BVH's frame (see [`Self::placed`]; panics when
    /// out of range).
    pub fn triangle(&self, i: u32) -> Triangle {
        self.mesh.triangle(i)
    }

    /// Triangle `i`'s unit normal in the BVH's frame (`None`: degenerate).
    #[inline]
    pub(super) fn normal(&self, i: u32) -> Option<Vector> {
        self.normals[i as usize]
    }

    /// The vertices in the BVH's frame, metres.
    pub fn vertices(&self) -> &[Vector] {
        self.mesh.vertices()
    }

    pub(super) fn bvh(&self) -> &Bvh {
        self.mesh.bvh()
    }

    /// The triangles in spatially compact groups (split at the median of
    /// their centroids' widest spread until at most [`CLUSTER`] are left),
    /// each with its box: a mesh walked against another one group at a
    /// time searches the other's BVH once per group, not per triangle.
    /// Made when first asked: only a part's meshes are walked this way.
    pub(super) fn clusters(&self) -> &[Cluster] {
        &self.clusters.get_or_init(|| clusters_of(&self.mesh)).0
    }

    /// The triangles of cluster `c` (one of [`Self::clusters`]).
    pub(super) fn cluster_triangles(&self, c: &Cluster) -> &[u32] {
        let order = &self.clusters.get_or_init(|| clusters_of(&self.mesh)).1;
        &order[c.start as usize..(c.start + c.len) as usize]
    }

    /// Box of the placed mesh (`pose` the element's): the rotated boxes of
    /// the vertices in the BVH's and the element's frames, cut down to the
    /// box of the bounding sphere (each contains every vertex, so their
    /// overlap does).
    pub fn aabb(&self, pose: &Pose) -> Aabb {
        let placed = self.placed(pose);
        self.bvh_aabb(&placed)
            .intersection(&self.element_box.transform_by(pose))
            .unwrap_or_else(|| self.bvh_aabb(&placed))
    }

    /// Box of the mesh with its BVH's frame at `placed` (a pose from
    /// [`Self::placed`], or relative to another BVH's frame): the rotated
    /// box of the triangles as stored, cut down to the bounding sphere's.
    pub fn bvh_aabb(&self, placed: &Pose) -> Aabb {
        let rotated = self.mesh.local_aabb().transform_by(placed);
        let c = placed * self.centre;
        let r = Vector::splat(self.radius);
        rotated
            .intersection(&Aabb::new(c - r, c + r))
            .unwrap_or(rotated)
    }

    /// Largest |v − c| over the placed vertices: exact for a surface.
    pub fn reach_from(&self, pose: &Pose, c: Vector) -> f64 {
        let pose = &self.placed(pose);
        self.vertices()
            .iter()
            .map(|v| (pose * *v - c).length())
            .fold(0.0, f64::max)
    }
}

/// [`MeshShape::clusters`]: the groups and their triangles in order.
fn clusters_of(mesh: &TriMesh) -> (Vec<Cluster>, Vec<u32>) {
    let mut items: Vec<(u32, Vector)> = (0..mesh.num_triangles() as u32)
        .map(|i| {
            let t = mesh.triangle(i);
            (i, (t.a + t.b + t.c) / 3.0)
        })
        .collect();
    let mut clusters = Vec::with_capacity(items.len() / CLUSTER + 1);
    let mut todo = vec![(0usize, items.len())];
    while let Some((lo, hi)) = todo.pop() {
        let part = &mut items[lo..hi];
        if part.len() <= CLUSTER {
            let aabb = part.iter().fold(Aabb::new_invalid(), |b, (i, _)| {
                let t = mesh.triangle(*i);
                b.merged(&Aabb::from_points([t.a, t.b, t.c]))
            });
            clusters.push(Cluster {
                aabb,
                start: lo as u32,
                len: part.len() as u32,
            });
            continue;
        }
        let (min, max) = part.iter().fold(
            (
                Vector::splat(f64::INFINITY),
                Vector::splat(f64::NEG_INFINITY),
            ),
            |(a, b), (_, c)| (a.min(*c), b.max(*c)),
        );
        let spread = max - min;
        let k = if spread.x >= spread.y && spread.x >= spread.z {
            0
        } else if spread.y >= spread.z {
            1
        } else {
            2
        };
        let mid = part.len() / 2;
        // Ties by index: the same mesh gives the same groups.
        part.select_nth_unstable_by(mid, |p, q| p.1[k].total_cmp(&q.1[k]).then(p.0.cmp(&q.0)));
        todo.push((lo + mid, hi));
        todo.push((lo, lo + mid));
    }
    (clusters, items.into_iter().map(|(i, _)| i).collect())
}

/// The smallest by volume of the vertices' box and the cylinders along
/// its three axes (each about the box's centre line, as wide as the
/// farthest vertex from it), with its pose: all in the BVH's frame.
/// Directions [`MeshShape::proxy_slack`] compares the support functions
/// along (a Fibonacci lattice on the sphere, and the six axis directions).
pub const SLACK_DIRECTIONS: usize = 128;

fn slack_of(proxy: &(Convex, Pose), mesh: &TriMesh) -> f64 {
    use parry3d_f64::query::PointQuery;
    let golden = std::f64::consts::PI * (3.0 - 5.0f64.sqrt());
    let lattice = (0..SLACK_DIRECTIONS).map(|k| {
        let z = 1.0 - (2.0 * k as f64 + 1.0) / SLACK_DIRECTIONS as f64;
        let r = (1.0 - z * z).max(0.0).sqrt();
        let a = golden * k as f64;
        Vector::new(r * a.cos(), r * a.sin(), z)
    });
    let axes = (0..6).map(|k| {
        let mut v = Vector::ZERO;
        v[k / 2] = if k % 2 == 0 { 1.0 } else { -1.0 };
        v
    });
    let (shape, pose) = proxy;
    let vertices = mesh.vertices();
    let mut slack = 0.0f64;
    for d in lattice.chain(axes) {
        // Along `d`, by the support functions: how far the primitive
        // reaches beyond the surface (a convex surface's whole slack).
        let outer = d.dot(shape.support_point(pose, d));
        let inner = vertices
            .iter()
            .map(|v| d.dot(*v))
            .fold(f64::NEG_INFINITY, f64::max);
        slack = slack.max(outer - inner);
        // Where the ray from the primitive's centre along `d` leaves it,
        // how far the surface is: a hollow (a fork's gap, a cup's mouth)
        // leaves the primitive's face far from the surface, which the
        // support functions cannot see.
        let Some(exit) = exit_point(shape, d) else {
            return f64::INFINITY;
        };
        let p = *pose * exit;
        let on = mesh.project_local_point(p, false).point;
        slack = slack.max((p - on).length());
    }
    slack
}

/// Where the ray from a box's or a cylinder's centre along unit `d` (in
/// its frame) leaves it; `None` for other primitives.
fn exit_point(shape: &Convex, d: Vector) -> Option<Vector> {
    let along = |extent: f64, component: f64| {
        if component.abs() > 0.0 {
            extent / component.abs()
        } else {
            f64::INFINITY
        }
    };
    let t = match shape {
        Convex::Cuboid(c) => (0..3)
            .map(|k| along(c.half_extents[k], d[k]))
            .fold(f64::INFINITY, f64::min),
        // Parry's cylinders run along local y.
        Convex::Cylinder(c) => along(c.radius, d.x.hypot(d.z)).min(along(c.half_height, d.y)),
        Convex::Ball(_) | Convex::Capsule(_) => return None,
    };
    t.is_finite().then_some(d * t)
}

fn enclosing_primitive(vertices: &[Vector], b: &Aabb) -> (Convex, Pose) {
    use parry3d_f64::shape::{Cuboid, Cylinder};
    let (centre, half) = (b.center(), b.half_extents());
    // A hair beyond the vertices' box, against the rounding of its centre.
    let pad = (centre.abs().max_element() + half.max_element()) * 1e-12 + f64::MIN_POSITIVE;
    let boxed = (
        Convex::Cuboid(Cuboid::new(half + pad)),
        Pose::from_parts(centre, Default::default()),
        8.0 * half.x * half.y * half.z,
    );
    // Parry's cylinders run along their local y: turn y onto axis k.
    let turns = [
        parry3d_f64::math::Rotation::from_rotation_z(-std::f64::consts::FRAC_PI_2),
        parry3d_f64::math::Rotation::IDENTITY,
        parry3d_f64::math::Rotation::from_rotation_x(std::f64::consts::FRAC_PI_2),
    ];
    let cylinders = (0..3).map(|k| {
        let radius2 = vertices
            .iter()
            .map(|v| {
                let mut d = *v - centre;
                d[k] = 0.0;
                d.length_squared()
            })
            .fold(0.0, f64::max);
        // A hair wider than the farthest vertex, against the rounding of
        // the cylinder's own support points.
        let radius = radius2.sqrt() * (1.0 + 1e-12) + pad;
        let h = half[k] + pad;
        (
            Convex::Cylinder(Cylinder::new(h, radius)),
            Pose::from_parts(centre, turns[k]),
            std::f64::consts::PI * radius * radius * 2.0 * h,
        )
    });
    let (shape, pose, _) = cylinders.fold(boxed, |best, c| if c.2 < best.2 { c } else { best });
    (shape, pose)
}

/// The BVH's frame (a rotation in the element's frame) and the vertices in
/// it: the principal axes when the vertices' box is smaller there (by
/// volume, less a hundredth so that near-ties keep the element's frame),
/// the element's frame otherwise (an axis-aligned part, or one whose
/// principal axes are not unique, such as a cube's, where they may lie
/// anywhere between its faces).
fn bvh_frame(m: &TriangleMesh, axes: &nalgebra::UnitQuaternion<f64>) -> (Pose, Vec<Vector>) {
    let plain: Vec<Vector> = m
        .vertices
        .iter()
        .map(|p| Vector::new(p.x, p.y, p.z))
        .collect();
    let inv = axes.inverse();
    let turned: Vec<Vector> = m
        .vertices
        .iter()
        .map(|p| {
            let v = inv * p.coords;
            Vector::new(v.x, v.y, v.z)
        })
        .collect();
    let volume = |vs: &[Vector]| {
        let b = Aabb::from_points(vs.iter().copied());
        let e = b.maxs - b.mins;
        e.x * e.y * e.z
    };
    if volume(&turned) < 0.99 * volume(&plain) {
        let q = axes.quaternion();
        let rotation = parry3d_f64::math::Rotation::from_xyzw(q.i, q.j, q.k, q.w);
        (Pose::from_parts(Vector::ZERO, rotation), turned)
    } else {
        (Pose::IDENTITY, plain)
    }
}

/// Eigenvectors of the second moment of the surface (uniform over its
/// area) about its centroid, as a right-handed rotation; the identity when
/// the surface has no area. A triangle with corners a, b, c and area A has
/// moment A/12·(aaᵀ + bbᵀ + ccᵀ + ssᵀ), s = a + b + c, about the origin
/// (here the first vertex, against cancellation far from the origin).
fn principal_axes(m: &TriangleMesh) -> nalgebra::UnitQuaternion<f64> {
    use nalgebra::{Matrix3, Rotation3, SymmetricEigen, UnitQuaternion, Vector3};
    let origin = m.vertices.first().map_or(Vector3::zeros(), |v| v.coords);
    let (mut total, mut first, mut second) = (0.0, Vector3::zeros(), Matrix3::zeros());
    for t in &m.triangles {
        let c = t.map(|i| m.vertices[i as usize].coords - origin);
        let a = 0.5 * (c[1] - c[0]).cross(&(c[2] - c[0])).norm();
        let s = c[0] + c[1] + c[2];
        total += a;
        first += s * (a / 3.0);
        second += (c[0] * c[0].transpose()
            + c[1] * c[1].transpose()
            + c[2] * c[2].transpose()
            + s * s.transpose())
            * (a / 12.0);
    }
    if !(total > 0.0 && total.is_finite()) {
        return UnitQuaternion::identity();
    }
    let mean = first / total;
    let moment = second - mean * mean.transpose() * total;
    // Coordinates near f64's limits overflow the squares: no axes then.
    if !moment.iter().all(|m| m.is_finite()) {
        return UnitQuaternion::identity();
    }
    let mut e = SymmetricEigen::new(moment).eigenvectors;
    if e.determinant() < 0.0 {
        e.set_column(2, &-e.column(2));
    }
    UnitQuaternion::from_rotation_matrix(&Rotation3::from_matrix(&e))
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::{Point3, UnitQuaternion, Vector3};

    #[test]
    fn clusters_hold_every_triangle_once_within_their_boxes() {
        for m in [
            crate::tessellate::sphere_mesh(0.3, 24, 12, crate::tessellate::Fit::Inscribed),
            crate::tessellate::box_mesh(&Vector3::new(0.2, 0.1, 0.3)),
        ] {
            let shape = MeshShape::new(&m).unwrap();
            let mut seen = vec![0; shape.num_triangles()];
            for c in shape.clusters() {
                let tris = shape.cluster_triangles(c);
                assert!(!tris.is_empty() && tris.len() <= CLUSTER);
                for &t in tris {
                    seen[t as usize] += 1;
                    let tri = shape.triangle(t);
                    for v in [tri.a, tri.b, tri.c] {
                        assert!(c.aabb.contains_local_point(v));
                    }
                }
            }
            assert!(seen.iter().all(|&n| n == 1));
        }
    }

    /// A tessellated peg's cylinder stands proud of its facets by their
    /// sagitta; a fork's box spans the gap between its tines, and its slack
    /// says so (the box's face across the gap lies far from any triangle),
    /// which the support functions alone would not.
    #[test]
    fn the_proxy_slack_is_a_pegs_sagitta_and_a_forks_gap() {
        use crate::tessellate::{Fit, box_mesh, cylinder_mesh};
        let (r, n) = (0.015, 48);
        let peg = MeshShape::new(&cylinder_mesh(r, 0.07, n, Fit::Inscribed)).expect("peg");
        let sagitta = r * (1.0 - (std::f64::consts::PI / n as f64).cos());
        assert!(
            peg.proxy_slack() <= sagitta * 1.01 + 1e-12,
            "{}",
            peg.proxy_slack()
        );
        assert!(peg.proxy_slack() >= sagitta * 0.5, "{}", peg.proxy_slack());
        let mut fork = TriangleMesh {
            vertices: Vec::new(),
            triangles: Vec::new(),
        };
        // Two 10 mm tines 40 mm apart (centres), joined at the top.
        for (size, at) in [
            (Vector3::new(0.01, 0.06, 0.1), Vector3::new(0.02, 0.0, 0.0)),
            (Vector3::new(0.01, 0.06, 0.1), Vector3::new(-0.02, 0.0, 0.0)),
            (
                Vector3::new(0.05, 0.06, 0.01),
                Vector3::new(0.0, 0.0, 0.055),
            ),
        ] {
            let mut m = box_mesh(&size);
            m.vertices.iter_mut().for_each(|v| v.coords += at);
            let base = fork.vertices.len() as u32;
            fork.vertices.extend(m.vertices);
            fork.triangles
                .extend(m.triangles.iter().map(|t| t.map(|i| i + base)));
        }
        let fork = MeshShape::new(&fork).expect("fork");
        // The gap's half width (15 mm) at the least.
        assert!(fork.proxy_slack() >= 0.0149, "{}", fork.proxy_slack());
    }

    /// The enclosing primitive holds every vertex of a tilted tessellated
    /// peg, a tilted box and a scattered surface, and for the peg it is a
    /// cylinder barely wider than the facets' corners.
    #[test]
    fn the_enclosing_primitive_holds_every_vertex() {
        use parry3d_f64::query::PointQuery;
        let turn = UnitQuaternion::from_euler_angles(0.3, 0.5, -0.4);
        let at = Vector3::new(0.5, -0.2, 0.8);
        let place = |p: Vector3<f64>| Point3::from(turn * p + at);
        let n = 48;
        let (r, len) = (0.015, 0.07);
        let mut peg = TriangleMesh {
            vertices: Vec::new(),
            triangles: Vec::new(),
        };
        for k in 0..n {
            let a = std::f64::consts::TAU * k as f64 / n as f64;
            for z in [0.0, len] {
                peg.vertices
                    .push(place(Vector3::new(r * a.cos(), r * a.sin(), z)));
            }
        }
        for k in 0..n as u32 {
            let (a, b) = (2 * k, 2 * ((k + 1) % n as u32));
            peg.triangles.push([a, b, b + 1]);
            peg.triangles.push([a, b + 1, a + 1]);
        }
        let cube = TriangleMesh {
            vertices: (0..8)
                .map(|k| {
                    let h = |bit: usize, s: f64| if k & (1 << bit) == 0 { -s } else { s };
                    place(Vector3::new(h(0, 0.01), h(1, 0.03), h(2, 0.02)))
                })
                .collect(),
            triangles: vec![
                [0, 1, 2],
                [1, 3, 2],
                [4, 6, 5],
                [5, 6, 7],
                [0, 4, 1],
                [1, 4, 5],
            ],
        };
        let mut state = 7u64;
        let mut next = || {
            state = state
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            (state >> 11) as f64 / (1u64 << 53) as f64 - 0.5
        };
        let scattered = TriangleMesh {
            vertices: (0..60)
                .map(|_| place(Vector3::new(next(), 0.3 * next(), 2.0 * next())))
                .collect(),
            triangles: (0..20).map(|k| [3 * k, 3 * k + 1, 3 * k + 2]).collect(),
        };
        let pose = Pose::from_parts(
            Vector::new(0.2, -0.1, 0.3),
            parry3d_f64::math::Rotation::from_rotation_y(0.7),
        );
        for (name, m) in [("peg", &peg), ("box", &cube), ("scattered", &scattered)] {
            let shape = MeshShape::new(m).expect("a valid mesh");
            let (c, pc) = shape.proxy(&pose);
            for v in &m.vertices {
                let p = pose * Vector::new(v.x, v.y, v.z);
                let inside = match c {
                    Convex::Cuboid(s) => s.contains_point(&pc, p),
                    Convex::Cylinder(s) => s.contains_point(&pc, p),
                    other => panic!("{name}: unexpected enclosing primitive {other:?}"),
                };
                assert!(
                    inside,
                    "{name}: vertex {v:?} outside its enclosing primitive"
                );
            }
        }
        let shape = MeshShape::new(&peg).expect("a valid mesh");
        let (c, _) = shape.proxy(&Pose::IDENTITY);
        match c {
            Convex::Cylinder(s) => {
                assert!(s.radius >= r && s.radius < r * 1.001, "radius {}", s.radius);
                assert!(
                    (s.half_height - len / 2.0).abs() < 1e-9,
                    "half height {}",
                    s.half_height
                );
            }
            other => panic!("the peg's enclosing primitive is {other:?}"),
        }
    }

    /// A long box's surface, turned: one principal axis is its long side,
    /// however the box is triangulated (both diagonals of each face here)
    /// and wherever it sits.
    #[test]
    fn principal_axes_follow_a_turned_box() {
        let turn = UnitQuaternion::from_euler_angles(0.4, -0.3, 0.2);
        let at = Vector3::new(5.0, -3.0, 2.0);
        let vertices: Vec<Point3<f64>> = (0..8)
            .map(|k| {
                let h = |bit: usize, size: f64| if k & (1 << bit) == 0 { -size } else { size };
                Point3::from(turn * Vector3::new(h(0, 0.5), h(1, 0.7), h(2, 2.0)) + at)
            })
            .collect();
        let mut triangles = Vec::new();
        for f in [
            [0, 2, 3, 1],
            [4, 5, 7, 6],
            [0, 1, 5, 4],
            [2, 6, 7, 3],
            [0, 4, 6, 2],
            [1, 3, 7, 5],
        ] {
            triangles.push([f[0], f[1], f[2]]);
            triangles.push([f[0], f[2], f[3]]);
            // The other diagonal too: the moment must not depend on it.
            triangles.push([f[0], f[1], f[3]]);
            triangles.push([f[1], f[2], f[3]]);
        }
        let axes = principal_axes(&TriangleMesh {
            vertices,
            triangles,
        });
        for local in [Vector3::x(), Vector3::y(), Vector3::z()] {
            let want = turn * local;
            let best = (0..3)
                .map(|k| (axes * Vector3::ith(k, 1.0)).dot(&want).abs())
                .fold(0.0, f64::max);
            assert!(best > 1.0 - 1e-9, "{local:?}: best alignment {best}");
        }
    }
}
