//! Every URDF of example-robot-data (PyPI, BSD-3-Clause; installed by
//! .ci/run) that ROS's `check_urdf` accepts must load, compute forward
//! kinematics, and have every collision and visual mesh found and read.
//!
//! The data directory is `$EXAMPLE_ROBOT_DATA_DIR` (.ci/run sets it, and
//! then a missing directory or `check_urdf` is a failure), else found
//! through python3; without either, the test says it skipped.

mod support;

use std::path::{Path, PathBuf};
use std::process::Command;

use nalgebra::Isometry3;
use rrt_planner::geometry::Geometry;
use rrt_planner::mesh::{MeshLibrary, MeshResolver};
use rrt_planner::robot::RigidBodyTree;

use support::EXAMPLE_ROBOT_DATA_ENV as ENV;

/// Files check_urdf accepts that cannot load, and the error each must give.
/// Each entry must still fail that way, so the list cannot go stale.
const KNOWN: [(&str, &str); 2] = [
    // urdfdom does not check mimic targets; a joint that follows no joint
    // has no defined motion, so the loader refuses it.
    (
        "alex_description/urdf/alex_psyonic_hands.urdf",
        "mimics joint 'index_q1', which does not exist",
    ),
    // Its meshes are Ogre .mesh files at an absolute path on the authors'
    // machine (file:///usr/Romeo/...), not shipped in the package.
    (
        "romeo_description/urdf/romeo_laas_small.urdf",
        "TrunkYaw.mesh': not found",
    ),
];

fn urdfs(dir: &Path, out: &mut Vec<PathBuf>) {
    let Ok(entries) = std::fs::read_dir(dir) else {
        return;
    };
    for path in entries.filter_map(Result::ok).map(|e| e.path()) {
        if path.is_dir() {
            urdfs(&path, out);
        } else if path.extension().is_some_and(|e| e == "urdf") {
            out.push(path);
        }
    }
}

fn check_urdf_accepts(file: &Path) -> bool {
    Command::new("check_urdf")
        .arg(file)
        .output()
        .is_ok_and(|o| o.status.success())
}

/// (meshes loaded, warnings), or why the model or one of its meshes failed.
fn load_everything(file: &Path, library: &MeshLibrary) -> Result<(usize, usize), String> {
    let tree = RigidBodyTree::from_urdf_file(file).map_err(|e| e.to_string())?;
    let mut poses = Vec::new();
    tree.body_poses(&Isometry3::identity(), &tree.home(), &mut poses)
        .map_err(|e| e.to_string())?;
    let mut meshes = 0;
    for spec in tree.collisions().iter().chain(tree.visuals()) {
        if let Geometry::Mesh { filename, scale } = &spec.geometry {
            let link = &tree.bodies()[spec.body].name;
            library
                .mesh_for(file, link, filename, scale)
                .map_err(|e| e.to_string())?;
            meshes += 1;
        }
    }
    Ok((meshes, tree.warnings().len()))
}

#[test]
fn every_urdf_check_urdf_accepts_loads_with_its_meshes() {
    let required = std::env::var_os(ENV).is_some();
    let Some(dir) = support::example_robot_data() else {
        println!(
            "skipped: example-robot-data not installed (pip install example-robot-data, or set {ENV})"
        );
        return;
    };
    assert!(
        dir.join("robots").is_dir(),
        "{ENV}={} has no robots/",
        dir.display()
    );
    if Command::new("check_urdf").output().is_err() {
        assert!(
            !required,
            "check_urdf is not installed (apt-get install liburdfdom-tools)"
        );
        println!("skipped: check_urdf not installed");
        return;
    }
    // URIs are package://example-robot-data/robots/... (a package under
    // share/) and package://b1_description/... (a directory of robots/).
    let share = dir.parent().expect("share directory").to_path_buf();
    let library = MeshLibrary::new(MeshResolver::new(vec![share, dir.join("robots")]));

    let mut files = Vec::new();
    urdfs(&dir.join("robots"), &mut files);
    files.sort();
    let accepted: Vec<&PathBuf> = files.iter().filter(|f| check_urdf_accepts(f)).collect();
    let mut failures = Vec::new();
    let mut meshes = 0;
    let mut warned = 0;
    for file in &accepted {
        match load_everything(file, &library) {
            Ok((n, w)) => {
                meshes += n;
                warned += usize::from(w > 0);
            }
            Err(e) => failures.push((file.strip_prefix(dir.join("robots")).unwrap_or(file), e)),
        }
    }
    println!(
        "example-robot-data: {} URDFs, {} accepted by check_urdf, {} load with all their meshes \
         ({meshes} mesh references, {} distinct files and scales; {warned} with warnings)",
        files.len(),
        accepted.len(),
        accepted.len() - failures.len(),
        library.cached()
    );
    for (file, e) in &failures {
        println!("  {}: {e}", file.display());
    }
    assert!(!files.is_empty(), "no URDFs under {}", dir.display());
    let unexpected: Vec<_> = failures
        .iter()
        .filter(|(file, e)| {
            !KNOWN
                .iter()
                .any(|(name, why)| Path::new(name) == *file && e.contains(why))
        })
        .collect();
    assert!(
        unexpected.is_empty(),
        "unexpected failures: {unexpected:#?}"
    );
    for (name, why) in KNOWN {
        let known_present = files.iter().any(|f| f.ends_with(name));
        assert!(
            !known_present || failures.iter().any(|(f, _)| Path::new(name) == *f),
            "{name} now loads: remove it from KNOWN ({why})"
        );
    }
}
