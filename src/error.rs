//! Typed errors of the library. Every message names the file (or flag) and
//! the element that is wrong, so the binary can print it as one line.

use std::path::PathBuf;

use thiserror::Error;

/// Why a URDF file could not be turned into a [`crate::robot::RigidBodyTree`].
#[derive(Debug, Error)]
pub enum UrdfError {
    #[error("{path}: cannot read file: {source}", path = .path.display())]
    Read {
        path: PathBuf,
        source: std::io::Error,
    },
    #[error("{path}: malformed URDF: {message}", path = .path.display())]
    Parse { path: PathBuf, message: String },
    #[error("{path}:{line}: {element}: {message}", path = .path.display())]
    Invalid {
        path: PathBuf,
        line: usize,
        element: String,
        message: String,
    },
    #[error("{path}: {element}: {what} {value} is beyond the model's limit of {limit} m", path = .path.display(), limit = crate::geometry::show(crate::geometry::MAX_COORDINATE), value = crate::geometry::show(*.value))]
    BeyondLimit {
        path: PathBuf,
        element: String,
        what: String,
        value: f64,
    },
    #[error("{path}: robot has no <link> elements", path = .path.display())]
    NoLinks { path: PathBuf },
    #[error("{path}: duplicate link name '{name}'", path = .path.display())]
    DuplicateLink { path: PathBuf, name: String },
    #[error("{path}: duplicate joint name '{name}'", path = .path.display())]
    DuplicateJoint { path: PathBuf, name: String },
    #[error("{path}: joint '{joint}' names parent link '{link}', which does not exist", path = .path.display())]
    MissingParent {
        path: PathBuf,
        joint: String,
        link: String,
    },
    #[error("{path}: joint '{joint}' names child link '{link}', which does not exist", path = .path.display())]
    MissingChild {
        path: PathBuf,
        joint: String,
        link: String,
    },
    #[error("{path}: link '{link}' has two parents (joints '{first}' and '{second}')", path = .path.display())]
    TwoParents {
        path: PathBuf,
        link: String,
        first: String,
        second: String,
    },
    #[error("{path}: more than one root link: {}", .roots.join(", "), path = .path.display())]
    MultipleRoots { path: PathBuf, roots: Vec<String> },
    #[error("{path}: no root link: every link has a parent", path = .path.display())]
    NoRoot { path: PathBuf },
    #[error("{path}: joints form a cycle through links {}", .links.join(", "), path = .path.display())]
    Cycle { path: PathBuf, links: Vec<String> },
    #[error("{path}: joint '{joint}' mimics joint '{target}', which does not exist", path = .path.display())]
    MimicMissing {
        path: PathBuf,
        joint: String,
        target: String,
    },
    #[error("{path}: joint '{joint}' mimics joint '{target}', which is itself a mimic or not movable", path = .path.display())]
    MimicChain {
        path: PathBuf,
        joint: String,
        target: String,
    },
    #[error("{path}: link '{link}': {what} must be positive and finite, got {value}", path = .path.display())]
    BadDimension {
        path: PathBuf,
        link: String,
        what: String,
        value: f64,
    },
    #[error("{path}: link '{link}': {what} must be finite and non-zero, got {value}", path = .path.display())]
    BadScale {
        path: PathBuf,
        link: String,
        what: String,
        value: f64,
    },
    #[error("{path}: {element}: {what} is not finite", path = .path.display())]
    NonFinite {
        path: PathBuf,
        element: String,
        what: String,
    },
    #[error("{path}: joint '{joint}' has a zero-length axis", path = .path.display())]
    ZeroAxis { path: PathBuf, joint: String },
    #[error("{path}: joint '{joint}' has lower limit {lower} above upper limit {upper}", path = .path.display())]
    BadLimits {
        path: PathBuf,
        joint: String,
        lower: f64,
        upper: f64,
    },
    #[error("{path}: joint '{joint}' is of type {kind}, which is unsupported (use fixed, revolute, continuous or prismatic)", path = .path.display())]
    UnsupportedJoint {
        path: PathBuf,
        joint: String,
        kind: String,
    },
    #[error("{path}: link '{link}': {kind} geometry is unsupported (use box, cylinder, sphere, capsule or mesh)", path = .path.display())]
    UnsupportedGeometry {
        path: PathBuf,
        link: String,
        kind: String,
    },
}

/// Errors of joint configurations and collision-geometry building.
#[derive(Debug, Error)]
pub enum ModelError {
    #[error("unknown joint '{name}' ({})", known_joints(.known))]
    UnknownJoint { name: String, known: Vec<String> },
    #[error("joint '{name}' is a mimic joint; set the joint it follows instead")]
    MimicJointSet { name: String },
    #[error("joint '{name}' value {value} is outside its limits [{lower}, {upper}]")]
    OutOfLimits {
        name: String,
        value: f64,
        lower: f64,
        upper: f64,
    },
    #[error("joint '{name}' value {value} is not finite")]
    NonFiniteJoint { name: String, value: f64 },
    #[error("configuration has {got} values, the robot has {expected} movable joints")]
    ConfigLength { expected: usize, got: usize },
    #[error("{path}: link '{link}' has mesh collision geometry '{filename}': meshes are not supported for collision checking yet", path = .path.display())]
    MeshUnsupported {
        path: PathBuf,
        link: String,
        filename: String,
    },
    #[error("{path}: link '{link}' has mesh collision geometry '{filename}' that cannot be used: {defect}", path = .path.display())]
    InvalidMesh {
        path: PathBuf,
        link: String,
        filename: String,
        defect: MeshDefect,
    },
    #[error("{path}: link '{link}': collision shape {what} is {value} after composing the joint transforms, beyond the model's limit of {limit} m", path = .path.display(), limit = crate::geometry::show(crate::geometry::MAX_COORDINATE), value = crate::geometry::show(*.value))]
    BeyondLimit {
        path: PathBuf,
        link: String,
        what: &'static str,
        value: f64,
    },
    #[error("{path}: the robot has no collision geometry", path = .path.display())]
    NoCollisionGeometry { path: PathBuf },
    #[error("{path}: link '{link}': {kind} collision geometry is not supported by the collision checker yet", path = .path.display())]
    CollisionShapeUnsupported {
        path: PathBuf,
        link: String,
        kind: String,
    },
    #[error("{path}: link '{link}': mesh '{uri}': {source}", path = .path.display())]
    MeshNotFound {
        path: PathBuf,
        link: String,
        uri: String,
        source: Box<ResolveError>,
    },
    #[error("{path}: link '{link}': mesh '{uri}': {source}", path = .path.display())]
    MeshFile {
        path: PathBuf,
        link: String,
        uri: String,
        source: Box<MeshError>,
    },
}

/// Why a mesh file could not be turned into a [`crate::mesh::TriangleMesh`].
/// Each message starts with the file.
#[derive(Debug, Error)]
pub enum MeshError {
    #[error("{path}: cannot read file: {source}", path = .path.display())]
    Read {
        path: PathBuf,
        source: std::io::Error,
    },
    #[error("{path}: unknown mesh format '{extension}' (use .stl, .obj or .dae)", path = .path.display())]
    UnknownFormat { path: PathBuf, extension: String },
    #[error("{path}: malformed {format} file: {message}", path = .path.display())]
    Parse {
        path: PathBuf,
        format: &'static str,
        message: String,
    },
    #[error("{path}: the mesh has no triangles", path = .path.display())]
    Empty { path: PathBuf },
    #[error("{path}: every triangle of the mesh has zero area", path = .path.display())]
    Degenerate { path: PathBuf },
    #[error("{path}: vertex {index} is not finite", path = .path.display())]
    NonFiniteVertex { path: PathBuf, index: usize },
    #[error("{path}: triangle {triangle} uses vertex {vertex}, but the mesh has {count} vertices", path = .path.display())]
    IndexOutOfRange {
        path: PathBuf,
        triangle: usize,
        vertex: u32,
        count: usize,
    },
    #[error("{path}: mesh scale {x} {y} {z}: every factor must be finite and non-zero", path = .path.display(), x = .scale[0], y = .scale[1], z = .scale[2])]
    BadScale { path: PathBuf, scale: [f64; 3] },
}

/// Why a URDF mesh `filename` could not be turned into a file path.
#[derive(Debug, Error)]
pub enum ResolveError {
    /// Every candidate, in the order tried, is in `looked_in`.
    #[error("not found; looked in: {}{}", list(.looked_in), package_hint(.package))]
    NotFound {
        /// The package a `package://` URI names.
        package: Option<String>,
        looked_in: Vec<String>,
    },
    #[error("unsupported URI ({reason})")]
    BadUri { reason: String },
}

fn package_hint(package: &Option<String>) -> String {
    match package {
        Some(name) => format!(
            " (give the directory that holds package '{name}' with --package-path, or set ROS_PACKAGE_PATH or AMENT_PREFIX_PATH)"
        ),
        None => String::new(),
    }
}

fn list(places: &[String]) -> String {
    if places.is_empty() {
        "nowhere (no package directories given)".into()
    } else {
        places.join(", ")
    }
}

/// What makes a triangle mesh unusable for collision checking.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum MeshDefect {
    #[error("it has no triangles")]
    NoTriangles,
    #[error("vertex {index} is not finite")]
    NonFiniteVertex { index: usize },
    #[error("triangle {triangle} refers to vertex {index}, but there are only {vertices}")]
    IndexOutOfRange {
        triangle: usize,
        index: u32,
        vertices: usize,
    },
    #[error("the collision library rejected it: {0}")]
    Rejected(String),
}

fn known_joints(known: &[String]) -> String {
    if known.is_empty() {
        "the robot has no movable joints".into()
    } else {
        format!("movable joints: {}", known.join(", "))
    }
}

/// Any error of loading a model for collision queries.
#[derive(Debug, Error)]
pub enum LoadError {
    #[error(transparent)]
    Urdf(#[from] UrdfError),
    #[error(transparent)]
    Model(#[from] ModelError),
}
