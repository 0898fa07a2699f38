//! Bodies of the cargo-fuzz targets in `fuzz/`, kept in the library so the
//! targets and `tests/fuzz_replay.rs` (which replays the corpus and every
//! saved crash on stable Rust) run the very same code. Not a public API.
//!
//! Each body loads whatever the input makes of a URDF and runs it through
//! model building, forward kinematics and a collision and a distance query,
//! as the robot against the SM-465 case, as a world under the SM-465
//! mainshaft, and against a world big enough for the BVH broad phase. An
//! input may be rejected with an error; it must never panic, hang, or get
//! a NaN out of a query.

use std::sync::OnceLock;

use nalgebra::Isometry3;

use crate::collision::{QueryScratch, RigidPart};
use crate::math::pose_from_xyz_rpy;
use crate::robot::RigidBodyTree;
use crate::world::{BVH_MIN_SHAPES, World};

const CASE: &str = include_str!("../urdf/case.urdf");
const MAINSHAFT: &str = include_str!("../urdf/mainshaft.urdf");

/// The URDFs whose numbers [`urdf_numbers`] mutates: the shipped models
/// and the test models with joints (fixed, revolute, prismatic, mimic).
pub const SEEDS: [(&str, &str); 5] = [
    ("urdf/mainshaft.urdf", MAINSHAFT),
    ("urdf/case.urdf", CASE),
    (
        "tests/urdf/joints.urdf",
        include_str!("../tests/urdf/joints.urdf"),
    ),
    (
        "tests/urdf/rotated_chain.urdf",
        include_str!("../tests/urdf/rotated_chain.urdf"),
    ),
    (
        "tests/urdf/point.urdf",
        include_str!("../tests/urdf/point.urdf"),
    ),
];

struct Fixtures {
    case: World,
    mainshaft: RigidPart,
    /// A grid of spheres, one more than the BVH threshold.
    grid: World,
}

fn fixtures() -> &'static Fixtures {
    static FIXTURES: OnceLock<Fixtures> = OnceLock::new();
    FIXTURES.get_or_init(|| {
        let load = |text: &str, name: &str| {
            RigidBodyTree::from_urdf_str(text, name)
                .unwrap_or_else(|e| panic!("shipped model fails to load: {e}"))
        };
        let case = World::from_tree(load(CASE, "urdf/case.urdf")).expect("case builds");
        let shaft = load(MAINSHAFT, "urdf/mainshaft.urdf");
        let mainshaft = RigidPart::new(&shaft, &shaft.home()).expect("mainshaft builds");
        let grid = World::from_tree(load(&grid_urdf(BVH_MIN_SHAPES + 1), "grid.urdf"))
            .expect("grid builds");
        assert!(grid.uses_bvh());
        Fixtures {
            case,
            mainshaft,
            grid,
        }
    })
}

/// `n` spheres of radius 0.05 on a 0.2 m grid, as one link each.
fn grid_urdf(n: usize) -> String {
    let mut s = String::from("<robot name=\"grid\"><link name=\"base\"/>");
    for i in 0..n {
        let (x, y, z) = (i % 5, (i / 5) % 5, i / 25);
        s += &format!(
            "<link name=\"s{i}\"><collision><geometry><sphere radius=\"0.05\"/></geometry>\
             </collision></link><joint name=\"j{i}\" type=\"fixed\"><parent link=\"base\"/>\
             <child link=\"s{i}\"/><origin xyz=\"{} {} {}\"/></joint>",
            x as f64 * 0.2,
            y as f64 * 0.2,
            z as f64 * 0.2
        );
    }
    s + "</robot>"
}

/// Target `urdf_text`: the input, as UTF-8 (lossily), is a URDF file.
pub fn urdf_text(data: &[u8]) {
    let text = String::from_utf8_lossy(data);
    readers_agree(&text);
    exercise(&text, &Isometry3::identity());
}

/// Panics when the direct URDF reader takes a file and makes of it other
/// than what urdf-rs makes (or takes a file urdf-rs rejects).
pub fn readers_agree(text: &str) {
    if let Some((direct, slow)) = crate::robot::both_readers(text) {
        match slow {
            Ok(slow) => assert_eq!(
                direct, slow,
                "the direct URDF reader disagrees with urdf-rs"
            ),
            Err(e) => panic!("the direct URDF reader took a file urdf-rs rejects: {e}"),
        }
    }
}

/// Target `urdf_numbers`: the first byte picks one of [`SEEDS`]; the
/// rest decide, number by number, which of its numbers become extreme
/// values (NaN, infinities, 1e308, -0, denormals, values at and beyond the
/// coordinate limit) or arbitrary bit patterns. The first six numbers also
/// form the query pose, so the queries' own guards are exercised too.
pub fn urdf_numbers(data: &[u8]) {
    let Some((&pick, mut bytes)) = data.split_first() else {
        return;
    };
    let (_, seed) = SEEDS[pick as usize % SEEDS.len()];
    let next = |bytes: &mut &[u8]| -> Option<u8> {
        let (&b, rest) = bytes.split_first()?;
        *bytes = rest;
        Some(b)
    };
    let mut pose = [0.0; 6];
    for p in &mut pose {
        if let Some(b) = next(&mut bytes) {
            *p = extreme(b, &mut bytes).unwrap_or(0.0);
        }
    }
    let text = mutate_numbers(
        seed,
        |bytes_left| {
            let b = next(bytes_left)?;
            extreme(b, bytes_left).map(|v| format!("{v:e}"))
        },
        &mut bytes,
    );
    let pose = pose_from_xyz_rpy([pose[0], pose[1], pose[2]], [pose[3], pose[4], pose[5]]);
    exercise(&text, &pose);
}

/// The values numbers are replaced by: those that break floating-point
/// geometry, and the edges of the accepted range.
const EXTREMES: [f64; 24] = [
    f64::NAN,
    f64::INFINITY,
    f64::NEG_INFINITY,
    f64::MAX,
    f64::MIN,
    1e308,
    -1e308,
    -0.0,
    0.0,
    f64::MIN_POSITIVE,
    5e-324,
    -5e-324,
    1e-300,
    1e-12,
    1e9,
    -1e9,
    1.000_000_1e9,
    1e10,
    1e155,
    -1e155,
    1.0,
    -1.0,
    std::f64::consts::PI,
    0.5,
];

/// For a control byte: `None` keeps the number; 0xFF reads the next
/// eight bytes as the bits of an f64; other high bytes pick an extreme.
fn extreme(b: u8, bytes: &mut &[u8]) -> Option<f64> {
    match b {
        0..=0x7F => None,
        0xFF => {
            let (head, rest) = bytes.split_at_checked(8)?;
            *bytes = rest;
            let mut bits = [0u8; 8];
            bits.copy_from_slice(head);
            Some(f64::from_le_bytes(bits))
        }
        _ => Some(EXTREMES[b as usize % EXTREMES.len()]),
    }
}

/// `text` with each number (a token of an attribute value that parses as
/// f64) replaced by what `replace` returns for it, if anything.
fn mutate_numbers<S>(
    text: &str,
    mut replace: impl FnMut(&mut S) -> Option<String>,
    state: &mut S,
) -> String {
    let mut out = String::with_capacity(text.len());
    let mut in_value: Option<char> = None;
    let mut token = String::new();
    let flush = |token: &mut String,
                 out: &mut String,
                 replace: &mut dyn FnMut(&mut S) -> Option<String>,
                 state: &mut S| {
        if token.is_empty() {
            return;
        }
        match token.parse::<f64>().ok().and_then(|_| replace(state)) {
            Some(v) => out.push_str(&v),
            None => out.push_str(token),
        }
        token.clear();
    };
    for c in text.chars() {
        match in_value {
            Some(q) if c == q => {
                flush(&mut token, &mut out, &mut replace, state);
                in_value = None;
                out.push(c);
            }
            Some(_) if c.is_whitespace() => {
                flush(&mut token, &mut out, &mut replace, state);
                out.push(c);
            }
            Some(_) => token.push(c),
            None => {
                if c == '"' || c == '\'' {
                    in_value = Some(c);
                }
                out.push(c);
            }
        }
    }
    out.push_str(&token);
    out
}

/// Loads `text` and runs every query the models support on it.
fn exercise(text: &str, pose: &Isometry3<f64>) {
    let Ok(tree) = RigidBodyTree::from_urdf_str(text, "fuzz.urdf") else {
        return;
    };
    let q = tree.home();
    let mut poses = Vec::new();
    if tree
        .body_poses(&Isometry3::identity(), &q, &mut poses)
        .is_err()
    {
        return;
    }
    let fx = fixtures();
    let mut scratch = QueryScratch::new();
    if let Ok(part) = RigidPart::new(&tree, &q) {
        for world in [&fx.case, &fx.grid] {
            query(world, &part, pose, &mut scratch);
        }
    }
    if let Ok(world) = World::from_tree(tree) {
        query(&world, &fx.mainshaft, pose, &mut scratch);
    }
}

fn query(world: &World, part: &RigidPart, pose: &Isometry3<f64>, scratch: &mut QueryScratch) {
    let _ = world.in_collision(part, pose, scratch);
    let d = world.distance(part, pose, f64::INFINITY, scratch);
    assert!(d >= 0.0, "distance {d} is negative or NaN");
    let _ = world.contacts(part, pose);
}

/// Target `mesh_load`: the first byte picks the file extension, the next
/// three the scale, the rest is the file. Loading may fail; a loaded mesh
/// must have finite vertices and triangles that index them.
pub fn mesh_file(data: &[u8]) {
    let Some((&kind, rest)) = data.split_first() else {
        return;
    };
    let (scale, body) = match rest.split_at_checked(3) {
        Some((s, body)) => (s, body),
        None => return,
    };
    let factor = |b: u8| match b {
        0..=0x7F => 1.0,
        _ => EXTREMES[b as usize % EXTREMES.len()],
    };
    let scale = nalgebra::Vector3::new(factor(scale[0]), factor(scale[1]), factor(scale[2]));
    let ext = ["stl", "obj", "dae", "STL"][kind as usize % 4];
    let Ok(dir) = tempfile_dir() else { return };
    let path = dir.join(format!("fuzz.{ext}"));
    if std::fs::write(&path, body).is_err() {
        return;
    }
    if let Ok(mesh) = crate::mesh::load_mesh(&path, &scale) {
        assert!(
            mesh.vertices
                .iter()
                .all(|v| v.coords.iter().all(|c| c.is_finite()))
        );
        let n = mesh.vertices.len() as u32;
        assert!(mesh.triangles.iter().flatten().all(|&i| i < n));
    }
    let _ = std::fs::remove_file(&path);
}

/// Target `path_file`: the input, as UTF-8 (lossily), is a path file for
/// `verify`, read into states of a space about the SM-465 mainshaft. It
/// may be refused; states read must be finite with unit quaternions, one
/// line number each, in increasing order.
pub fn path_file(data: &[u8]) {
    use crate::space::{Rotations, State, StateSpace};
    let text = String::from_utf8_lossy(data);
    let start = State {
        centre: nalgebra::Vector3::zeros(),
        rotation: nalgebra::UnitQuaternion::identity(),
        angles: [0.0; 3],
    };
    let space = StateSpace::new(
        nalgebra::Point3::new(0.1, 0.0, 0.2),
        0.4,
        (
            nalgebra::Vector3::repeat(-1.0),
            nalgebra::Vector3::repeat(1.0),
        ),
        [true; 3],
        Rotations::Full,
        start,
    );
    if let Ok(p) = crate::path::parse_path_text(&text, &space) {
        assert_eq!(p.states.len(), p.lines.len());
        assert!(p.lines.windows(2).all(|w| w[0] < w[1]));
        for s in &p.states {
            assert!(s.centre.iter().all(|c| c.is_finite()));
            assert!((s.rotation.quaternion().norm() - 1.0).abs() < 1e-9);
        }
    }
}

/// Target `problem_file`: the input, as UTF-8 (lossily), is a problem
/// file. When it parses, its options (robot, world and joints aside: the
/// SM-465's are used) set up a run, and a run of at most 20 search
/// iterations is made, so odd numbers reach the setup's checks and the
/// planner, never a panic.
pub fn problem_file(data: &[u8]) {
    use crate::problem_file::ProblemFile;
    use crate::setup::{Models, Setup};
    static MODELS: OnceLock<Models> = OnceLock::new();
    let models = MODELS.get_or_init(|| {
        let load = |text: &str, name: &str| {
            RigidBodyTree::from_urdf_str(text, name)
                .unwrap_or_else(|e| panic!("shipped model fails to load: {e}"))
        };
        let tree = load(MAINSHAFT, "urdf/mainshaft.urdf");
        let part = RigidPart::new(&tree, &tree.home()).expect("mainshaft builds");
        let world = World::from_tree(load(CASE, "urdf/case.urdf")).expect("case builds");
        let meshes = crate::mesh::MeshLibrary::new(crate::mesh::MeshResolver::from_env(Vec::new()));
        Models {
            tree,
            part,
            world,
            meshes,
        }
    });
    let text = String::from_utf8_lossy(data);
    let Ok(file) = ProblemFile::parse(&text, std::path::Path::new("fuzz/problem.toml")) else {
        return;
    };
    let mut options = file.options();
    // Iterations, not time, bound the run: a crash must replay the same.
    options.max_iterations = Some(options.max_iterations.unwrap_or(20).min(20));
    options.time_limit = 1e3;
    if let Ok(setup) = Setup::new(models, options)
        && let Ok(sol) = setup.solve(1, &mut |_, _| {})
        && let Some(path) = &sol.simplified
    {
        let finite = |s: &crate::space::State| s.centre.iter().all(|c| c.is_finite());
        assert!(path.iter().chain(&sol.dense).all(finite));
    }
}

/// A per-process scratch directory (the library has no tempfile crate).
fn tempfile_dir() -> std::io::Result<std::path::PathBuf> {
    let dir = std::env::temp_dir().join(format!("rrt-planner-fuzz-{}", std::process::id()));
    std::fs::create_dir_all(&dir)?;
    Ok(dir)
}
