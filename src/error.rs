//! Typed errors of the library. Every message names the file (or flag) and
//! the element that is wrong, so the binary can print it as one line.

use std::path::PathBuf;

use thiserror::Error;

/// Why a URDF file could not be turned into a [`crate::robot::RigidBodyTree`].
#[derive(Debug, Error)]
pub enum UrdfError {
    /// The file could not be read.
    #[error("{path}: cannot read file: {source}", path = .path.display())]
    Read {
        /// The URDF file.
        path: PathBuf,
        /// The underlying error.
        source: std::io::Error,
    },
    /// The text is not well-formed XML (including nesting deeper than
    /// 64 levels) or urdf-rs rejected it.
    #[error("{path}: malformed URDF: {message}", path = .path.display())]
    Parse {
        /// The URDF file.
        path: PathBuf,
        /// What is wrong, in the parser's words.
        message: String,
    },
    /// The URDF structure check (run before urdf-rs) rejected an element,
    /// e.g. a missing required attribute or a wrong number of values.
    #[error("{path}:{line}: {element}: {message}", path = .path.display())]
    Invalid {
        /// The URDF file.
        path: PathBuf,
        /// The 1-based line of the element in the file.
        line: usize,
        /// The element, as the message names it (e.g. `joint 'j1'`).
        element: String,
        /// What is wrong.
        message: String,
    },
    /// A length or coordinate exceeds [`crate::geometry::MAX_COORDINATE`] metres.
    #[error("{path}: {element}: {what} {value} is beyond the model's limit of {limit} m", path = .path.display(), limit = crate::geometry::show(crate::geometry::MAX_COORDINATE), value = crate::geometry::show(*.value))]
    BeyondLimit {
        /// The URDF file.
        path: PathBuf,
        /// The element, as the message names it (e.g. `joint 'j1'`).
        element: String,
        /// Which quantity (e.g. "origin coordinate", "radius").
        what: String,
        /// The offending value, in metres.
        value: f64,
    },
    /// The robot declares no `<link>`.
    #[error("{path}: robot has no <link> elements", path = .path.display())]
    NoLinks {
        /// The URDF file.
        path: PathBuf,
    },
    /// Two links share a name.
    #[error("{path}: duplicate link name '{name}'", path = .path.display())]
    DuplicateLink {
        /// The URDF file.
        path: PathBuf,
        /// The name used twice.
        name: String,
    },
    /// Two joints share a name.
    #[error("{path}: duplicate joint name '{name}'", path = .path.display())]
    DuplicateJoint {
        /// The URDF file.
        path: PathBuf,
        /// The name used twice.
        name: String,
    },
    /// A joint's `<parent link>` names no link of the file.
    #[error("{path}: joint '{joint}' names parent link '{link}', which does not exist", path = .path.display())]
    MissingParent {
        /// The URDF file.
        path: PathBuf,
        /// The joint, by name.
        joint: String,
        /// The parent link named by the joint.
        link: String,
    },
    /// A joint's `<child link>` names no link of the file.
    #[error("{path}: joint '{joint}' names child link '{link}', which does not exist", path = .path.display())]
    MissingChild {
        /// The URDF file.
        path: PathBuf,
        /// The joint, by name.
        joint: String,
        /// The child link named by the joint.
        link: String,
    },
    /// A link is the child of two joints, so the links do not form a tree.
    #[error("{path}: link '{link}' has two parents (joints '{first}' and '{second}')", path = .path.display())]
    TwoParents {
        /// The URDF file.
        path: PathBuf,
        /// The link with two parents.
        link: String,
        /// The first joint that names the link as its child.
        first: String,
        /// The second joint that names the link as its child.
        second: String,
    },
    /// More than one link has no parent joint.
    #[error("{path}: more than one root link: {}", .roots.join(", "), path = .path.display())]
    MultipleRoots {
        /// The URDF file.
        path: PathBuf,
        /// Every parentless link, by name.
        roots: Vec<String>,
    },
    /// Every link has a parent joint, so there is no root link.
    #[error("{path}: no root link: every link has a parent", path = .path.display())]
    NoRoot {
        /// The URDF file.
        path: PathBuf,
    },
    /// The joints form a cycle.
    #[error("{path}: joints form a cycle through links {}", .links.join(", "), path = .path.display())]
    Cycle {
        /// The URDF file.
        path: PathBuf,
        /// The links on the cycle, by name.
        links: Vec<String>,
    },
    /// A `<mimic>` names a joint that does not exist.
    #[error("{path}: joint '{joint}' mimics joint '{target}', which does not exist", path = .path.display())]
    MimicMissing {
        /// The URDF file.
        path: PathBuf,
        /// The mimic joint.
        joint: String,
        /// The joint the mimic names.
        target: String,
    },
    /// A `<mimic>` follows a joint that is itself a mimic or is fixed.
    #[error("{path}: joint '{joint}' mimics joint '{target}', which is itself a mimic or not movable", path = .path.display())]
    MimicChain {
        /// The URDF file.
        path: PathBuf,
        /// The mimic joint.
        joint: String,
        /// The joint the mimic names.
        target: String,
    },
    /// A geometry dimension (box size, radius, length) is zero, negative or not finite.
    #[error("{path}: link '{link}': {what} must be positive and finite, got {value}", path = .path.display())]
    BadDimension {
        /// The URDF file.
        path: PathBuf,
        /// The link, by name.
        link: String,
        /// Which quantity (e.g. "origin coordinate", "radius").
        what: String,
        /// The offending value.
        value: f64,
    },
    /// A mesh `scale` factor is zero or not finite.
    #[error("{path}: link '{link}': {what} must be finite and non-zero, got {value}", path = .path.display())]
    BadScale {
        /// The URDF file.
        path: PathBuf,
        /// The link, by name.
        link: String,
        /// Which quantity (e.g. "origin coordinate", "radius").
        what: String,
        /// The offending value.
        value: f64,
    },
    /// An origin, axis, limit or mimic value is NaN or infinite.
    #[error("{path}: {element}: {what} is not finite", path = .path.display())]
    NonFinite {
        /// The URDF file.
        path: PathBuf,
        /// The element, as the message names it (e.g. `joint 'j1'`).
        element: String,
        /// Which quantity (e.g. "origin coordinate", "radius").
        what: String,
    },
    /// A joint's `<axis>` has zero length, so it has no direction.
    #[error("{path}: joint '{joint}' has a zero-length axis", path = .path.display())]
    ZeroAxis {
        /// The URDF file.
        path: PathBuf,
        /// The joint, by name.
        joint: String,
    },
    /// A joint's lower limit is above its upper limit.
    #[error("{path}: joint '{joint}' has lower limit {lower} above upper limit {upper}", path = .path.display())]
    BadLimits {
        /// The URDF file.
        path: PathBuf,
        /// The joint, by name.
        joint: String,
        /// The lower limit (radians, or metres for prismatic joints).
        lower: f64,
        /// The upper limit (radians, or metres for prismatic joints).
        upper: f64,
    },
    /// A joint type other than fixed, revolute, continuous or prismatic (e.g. floating, planar).
    #[error("{path}: joint '{joint}' is of type {kind}, which is unsupported (use fixed, revolute, continuous or prismatic)", path = .path.display())]
    UnsupportedJoint {
        /// The URDF file.
        path: PathBuf,
        /// The joint, by name.
        joint: String,
        /// The kind found in the file.
        kind: String,
    },
    /// A geometry kind the loader does not know.
    #[error("{path}: link '{link}': {kind} geometry is unsupported (use box, cylinder, sphere, capsule or mesh)", path = .path.display())]
    UnsupportedGeometry {
        /// The URDF file.
        path: PathBuf,
        /// The link, by name.
        link: String,
        /// The kind found in the file.
        kind: String,
    },
}

/// Errors of joint configurations and collision-geometry building.
#[derive(Debug, Error)]
pub enum ModelError {
    /// A configuration names a joint the robot does not have (or that is not movable).
    #[error("unknown joint '{name}' ({})", known_joints(.known))]
    UnknownJoint {
        /// The name given.
        name: String,
        /// The robot's movable joints, for the message.
        known: Vec<String>,
    },
    /// A configuration sets a mimic joint directly.
    #[error("joint '{name}' is a mimic joint; set the joint it follows instead")]
    MimicJointSet {
        /// The joint, by name.
        name: String,
    },
    /// A joint value lies outside the joint's `<limit>`.
    #[error("joint '{name}' value {value} is outside its limits [{lower}, {upper}]")]
    OutOfLimits {
        /// The joint, by name.
        name: String,
        /// The value given (radians, or metres for prismatic joints).
        value: f64,
        /// The joint's lower limit (radians, or metres for prismatic joints).
        lower: f64,
        /// The joint's upper limit (radians, or metres for prismatic joints).
        upper: f64,
    },
    /// A joint value is NaN or infinite.
    #[error("joint '{name}' value {value} is not finite")]
    NonFiniteJoint {
        /// The joint, by name.
        name: String,
        /// The offending value.
        value: f64,
    },
    /// A configuration vector has the wrong number of values.
    #[error("configuration has {got} values, the robot has {expected} movable joints")]
    ConfigLength {
        /// The robot's number of movable (non-mimic) joints.
        expected: usize,
        /// The number of values given.
        got: usize,
    },
    /// A link has mesh collision geometry where meshes are not accepted (no mesh library was given).
    #[error("{path}: link '{link}' has mesh collision geometry '{filename}': this loader was given no mesh files (use `Models::load` or `RigidPart::with_meshes`)", path = .path.display())]
    MeshUnsupported {
        /// The URDF file the model was loaded from.
        path: PathBuf,
        /// The link, by name.
        link: String,
        /// The mesh `filename` as written in the URDF.
        filename: String,
    },
    /// A collision mesh was loaded but cannot be used for collision queries.
    #[error("{path}: link '{link}' has mesh collision geometry '{filename}' that cannot be used: {defect}", path = .path.display())]
    InvalidMesh {
        /// The URDF file the model was loaded from.
        path: PathBuf,
        /// The link, by name.
        link: String,
        /// The mesh `filename` as written in the URDF.
        filename: String,
        /// Why the mesh cannot be used.
        defect: MeshDefect,
    },
    /// A collision shape, placed by composing the joint transforms, lies beyond [`crate::geometry::MAX_COORDINATE`] metres or is not finite.
    #[error("{path}: link '{link}': collision shape {what} is {value} after composing the joint transforms, beyond the model's limit of {limit} m", path = .path.display(), limit = crate::geometry::show(crate::geometry::MAX_COORDINATE), value = crate::geometry::show(*.value))]
    BeyondLimit {
        /// The URDF file the model was loaded from.
        path: PathBuf,
        /// The link, by name.
        link: String,
        /// Which quantity is out of range (e.g. "translation", "extent").
        what: &'static str,
        /// The offending value, in metres in the world frame.
        value: f64,
    },
    /// The model has no `<collision>` element at all, so nothing can be checked.
    #[error("{path}: the robot has no collision geometry", path = .path.display())]
    NoCollisionGeometry {
        /// The URDF file the model was loaded from.
        path: PathBuf,
    },
    /// A collision geometry kind the collision checker cannot build.
    #[error("{path}: link '{link}': {kind} collision geometry is not supported by the collision checker yet", path = .path.display())]
    CollisionShapeUnsupported {
        /// The URDF file the model was loaded from.
        path: PathBuf,
        /// The link, by name.
        link: String,
        /// The kind found in the file.
        kind: String,
    },
    /// A collision mesh URI could not be resolved to a file.
    #[error("{path}: link '{link}': mesh '{uri}': {source}", path = .path.display())]
    MeshNotFound {
        /// The URDF file the model was loaded from.
        path: PathBuf,
        /// The link, by name.
        link: String,
        /// The mesh `filename` as written in the URDF.
        uri: String,
        /// The underlying error.
        source: Box<ResolveError>,
    },
    /// A collision mesh file was found but could not be loaded.
    #[error("{path}: link '{link}': mesh '{uri}': {source}", path = .path.display())]
    MeshFile {
        /// The URDF file the model was loaded from.
        path: PathBuf,
        /// The link, by name.
        link: String,
        /// The mesh `filename` as written in the URDF.
        uri: String,
        /// The underlying error.
        source: Box<MeshError>,
    },
}

/// Why a mesh file could not be turned into a [`crate::mesh::TriangleMesh`].
/// Each message starts with the file.
#[derive(Debug, Error)]
pub enum MeshError {
    /// The file could not be read.
    #[error("{path}: cannot read file: {source}", path = .path.display())]
    Read {
        /// The mesh file.
        path: PathBuf,
        /// The underlying error.
        source: std::io::Error,
    },
    /// The file's extension is not `.stl`, `.obj` or `.dae`.
    #[error("{path}: unknown mesh format '{extension}' (use .stl, .obj or .dae)", path = .path.display())]
    UnknownFormat {
        /// The mesh file.
        path: PathBuf,
        /// The extension found (empty when there is none).
        extension: String,
    },
    /// The reader of the format rejected the file.
    #[error("{path}: malformed {format} file: {message}", path = .path.display())]
    Parse {
        /// The mesh file.
        path: PathBuf,
        /// The format tried ("STL", "OBJ" or "COLLADA").
        format: &'static str,
        /// What the reader reported.
        message: String,
    },
    /// The file holds no triangles.
    #[error("{path}: the mesh has no triangles", path = .path.display())]
    Empty {
        /// The mesh file.
        path: PathBuf,
    },
    /// Every triangle has zero area.
    #[error("{path}: every triangle of the mesh has zero area", path = .path.display())]
    Degenerate {
        /// The mesh file.
        path: PathBuf,
    },
    /// A vertex coordinate is NaN or infinite (after scaling).
    #[error("{path}: vertex {index} is not finite", path = .path.display())]
    NonFiniteVertex {
        /// The mesh file.
        path: PathBuf,
        /// The 0-based vertex index.
        index: usize,
    },
    /// A triangle refers to a vertex the mesh does not have.
    #[error("{path}: triangle {triangle} uses vertex {vertex}, but the mesh has {count} vertices", path = .path.display())]
    IndexOutOfRange {
        /// The mesh file.
        path: PathBuf,
        /// The 0-based triangle index.
        triangle: usize,
        /// The vertex index it uses.
        vertex: u32,
        /// The number of vertices the mesh has.
        count: usize,
    },
    /// The URDF `scale` of the mesh has a zero or non-finite factor.
    #[error("{path}: mesh scale {x} {y} {z}: every factor must be finite and non-zero", path = .path.display(), x = .scale[0], y = .scale[1], z = .scale[2])]
    BadScale {
        /// The mesh file.
        path: PathBuf,
        /// The scale factors along x, y and z.
        scale: [f64; 3],
    },
}

/// Why a URDF mesh `filename` could not be turned into a file path.
#[derive(Debug, Error)]
pub enum ResolveError {
    /// Every candidate, in the order tried, is in `looked_in`.
    #[error("not found; looked in: {}{}", list(.looked_in), package_hint(.package))]
    NotFound {
        /// The package a `package://` URI names.
        package: Option<String>,
        /// Every candidate path, in the order tried.
        looked_in: Vec<String>,
    },
    /// The filename cannot be a file: an unknown scheme (`http://`), a
    /// relative `file://`, a `package://` without package or path, or empty.
    #[error("unsupported URI ({reason})")]
    BadUri {
        /// Why the URI is not supported.
        reason: String,
    },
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
    /// The mesh has no triangles.
    #[error("it has no triangles")]
    NoTriangles,
    /// A vertex coordinate is NaN or infinite.
    #[error("vertex {index} is not finite")]
    NonFiniteVertex {
        /// The 0-based vertex index.
        index: usize,
    },
    /// A triangle refers to a vertex the mesh does not have.
    #[error("triangle {triangle} refers to vertex {index}, but there are only {vertices}")]
    IndexOutOfRange {
        /// The 0-based triangle index.
        triangle: usize,
        /// The vertex index it uses.
        index: u32,
        /// The number of vertices the mesh has.
        vertices: usize,
    },
    /// parry3d refused to build a triangle mesh from it; the message is parry's.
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
    /// The URDF file could not be loaded.
    #[error(transparent)]
    Urdf(#[from] UrdfError),
    /// The model loaded, but its collision geometry could not be built.
    #[error(transparent)]
    Model(#[from] ModelError),
}
