//! One mesh file to a checked, scaled [`TriangleMesh`]. The format comes from
//! the extension, as ROS tools choose it; mesh-loader does the parsing.

use std::io;
use std::path::{Path, PathBuf};

use nalgebra::{Point3, Vector3};

use super::{TriangleMesh, collada, quiet_panic};
use crate::error::MeshError;

/// Vertices and triangles as a parser produced them, not yet checked.
pub(super) struct RawMesh {
    pub vertices: Vec<Point3<f64>>,
    pub triangles: Vec<[u32; 3]>,
}

impl RawMesh {
    fn from_scene(scene: mesh_loader::Scene) -> Self {
        let mut raw = RawMesh {
            vertices: Vec::new(),
            triangles: Vec::new(),
        };
        for mesh in scene.meshes {
            raw.append(&mesh, |p| p);
        }
        raw
    }

    /// Adds one parsed mesh, each vertex mapped through `place`.
    pub fn append(&mut self, mesh: &mesh_loader::Mesh, place: impl Fn(Point3<f64>) -> Point3<f64>) {
        // Offsets past u32 are caught as out-of-range indices by `check`.
        let base = self.vertices.len() as u32;
        self.vertices.extend(mesh.vertices.iter().map(|v| {
            place(Point3::new(
                f64::from(v[0]),
                f64::from(v[1]),
                f64::from(v[2]),
            ))
        }));
        self.triangles.extend(
            mesh.faces
                .iter()
                .map(|f| [f[0], f[1], f[2]].map(|i| i.saturating_add(base))),
        );
    }
}

/// Reads `file` (STL binary or ASCII, OBJ, COLLADA), multiplies each axis by
/// `scale` and checks the result: at least one triangle of non-zero area,
/// finite vertices, indices in range. A scale with an odd number of negative
/// factors mirrors the mesh, so the winding is reversed to keep triangles
/// counter-clockwise seen from outside.
pub fn load_mesh(file: &Path, scale: &Vector3<f64>) -> Result<TriangleMesh, MeshError> {
    let path = || file.to_path_buf();
    if !scale.iter().all(|s| s.is_finite() && *s != 0.0) {
        return Err(MeshError::BadScale {
            path: path(),
            scale: [scale.x, scale.y, scale.z],
        });
    }
    let extension = file
        .extension()
        .and_then(|e| e.to_str())
        .unwrap_or("")
        .to_ascii_lowercase();
    let format = match extension.as_str() {
        "stl" => "STL",
        "obj" => "OBJ",
        "dae" => "COLLADA",
        _ => {
            return Err(MeshError::UnknownFormat {
                path: path(),
                extension: if extension.is_empty() {
                    "(none)".into()
                } else {
                    extension
                },
            });
        }
    };
    let bytes = std::fs::read(file).map_err(|source| MeshError::Read {
        path: path(),
        source,
    })?;
    // Parser messages go into one-line reports.
    let parse_error = |message: String| MeshError::Parse {
        path: path(),
        format,
        message: message.split_whitespace().collect::<Vec<_>>().join(" "),
    };
    let raw = quiet_panic::catch(|| parse(format, &bytes, file))
        .map_err(parse_error)?
        .map_err(|e| match e {
            Parsed::Io(e) => parse_error(e.to_string()),
            Parsed::Mesh(e) => e,
        })?;
    check(&raw, file)?;
    let mesh = scaled(raw, scale).welded();
    // A finite vertex times a finite scale can still overflow.
    if let Some(index) = mesh
        .vertices
        .iter()
        .position(|v| !v.coords.iter().all(|c| c.is_finite()))
    {
        return Err(MeshError::NonFiniteVertex {
            path: path(),
            index,
        });
    }
    Ok(mesh)
}

enum Parsed {
    Io(io::Error),
    Mesh(MeshError),
}

fn parse(format: &str, bytes: &[u8], file: &Path) -> Result<RawMesh, Parsed> {
    match format {
        "STL" => mesh_loader::stl::from_slice(&binary_stl_header_fixed(bytes))
            .map(RawMesh::from_scene)
            .map_err(Parsed::Io),
        // Materials (.mtl) only colour pictures: never read them, so a
        // missing or broken one cannot fail a collision model.
        "OBJ" => mesh_loader::obj::from_slice(bytes, Some(file), |_: &Path| {
            Err::<Vec<u8>, _>(io::Error::other("materials are not read"))
        })
        .map(RawMesh::from_scene)
        .map_err(Parsed::Io),
        _ => collada::read(bytes, file).map_err(Parsed::Mesh),
    }
}

/// Many exporters start a *binary* STL's free-form header with "solid",
/// which mesh-loader takes for ASCII. As assimp does, a file whose size is
/// exactly that of a binary STL with its declared triangle count is binary;
/// its header is then blanked (it carries no geometry) so the parser agrees.
fn binary_stl_header_fixed(bytes: &[u8]) -> std::borrow::Cow<'_, [u8]> {
    const HEADER: usize = 80;
    let binary_size = bytes
        .get(HEADER..HEADER + 4)
        .map(|n| u32::from_le_bytes([n[0], n[1], n[2], n[3]]) as u64 * 50 + 84);
    let starts_ascii = bytes.trim_ascii_start().starts_with(b"solid");
    if starts_ascii && binary_size == Some(bytes.len() as u64) {
        let mut fixed = bytes.to_vec();
        fixed[..HEADER].fill(0);
        std::borrow::Cow::Owned(fixed)
    } else {
        std::borrow::Cow::Borrowed(bytes)
    }
}

fn check(raw: &RawMesh, file: &Path) -> Result<(), MeshError> {
    let path = || -> PathBuf { file.to_path_buf() };
    if raw.triangles.is_empty() {
        return Err(MeshError::Empty { path: path() });
    }
    if let Some(index) = raw
        .vertices
        .iter()
        .position(|v| !v.iter().all(|c| c.is_finite()))
    {
        return Err(MeshError::NonFiniteVertex {
            path: path(),
            index,
        });
    }
    let count = raw.vertices.len();
    for (triangle, t) in raw.triangles.iter().enumerate() {
        if let Some(&vertex) = t.iter().find(|&&i| i as usize >= count) {
            return Err(MeshError::IndexOutOfRange {
                path: path(),
                triangle,
                vertex,
                count,
            });
        }
    }
    let has_area = raw.triangles.iter().any(|t| {
        let [a, b, c] = t.map(|i| raw.vertices[i as usize]);
        (b - a).cross(&(c - a)).norm_squared() > 0.0
    });
    if !has_area {
        return Err(MeshError::Degenerate { path: path() });
    }
    Ok(())
}

fn scaled(raw: RawMesh, scale: &Vector3<f64>) -> TriangleMesh {
    let vertices = raw
        .vertices
        .into_iter()
        .map(|v| Point3::from(v.coords.component_mul(scale)))
        .collect();
    let mirrored = scale.x * scale.y * scale.z < 0.0;
    let triangles = if mirrored {
        raw.triangles
            .into_iter()
            .map(|[a, b, c]| [a, c, b])
            .collect()
    } else {
        raw.triangles
    };
    TriangleMesh {
        vertices,
        triangles,
    }
}
