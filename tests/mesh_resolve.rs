//! Finding mesh files (package://, file://, relative) and loading them once
//! through the library; a mesh not found names every place looked in.

use std::path::{Path, PathBuf};
use std::sync::Arc;

use nalgebra::Vector3;
use rrt_planner::error::{ModelError, ResolveError};
use rrt_planner::mesh::{MeshLibrary, MeshResolver};

const OBJ: &str = "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";

fn put(root: &Path, rel: &str, text: &str) -> PathBuf {
    let path = root.join(rel);
    std::fs::create_dir_all(path.parent().unwrap()).unwrap();
    std::fs::write(&path, text).unwrap();
    path
}

fn package_xml(name: &str) -> String {
    format!(
        "<?xml version=\"1.0\"?>\n<package format=\"2\">\n  <name>{name}</name>\n  <version>1.0.0</version>\n</package>\n"
    )
}

/// A tree of package directories of every kind the resolver searches.
struct Layout {
    _dir: tempfile::TempDir,
    root: PathBuf,
    urdf: PathBuf,
}

fn layout() -> Layout {
    let dir = tempfile::tempdir().unwrap();
    let root = dir.path().to_path_buf();
    put(&root, "pkgs/by_dir/meshes/a.obj", OBJ);
    put(&root, "named/package.xml", &package_xml("by_xml"));
    put(&root, "named/meshes/b.obj", OBJ);
    put(
        &root,
        "ros/src/group/deep/package.xml",
        &package_xml("ros_pkg"),
    );
    put(&root, "ros/src/group/deep/m/c.obj", OBJ);
    put(&root, "ament/share/ament_pkg/d.obj", OBJ);
    put(&root, "robot/meshes/e.obj", OBJ);
    let urdf = put(&root, "robot/urdf/r.urdf", "<robot name=\"r\"/>");
    Layout {
        _dir: dir,
        root,
        urdf,
    }
}

fn resolver(l: &Layout) -> MeshResolver {
    MeshResolver::new(vec![l.root.join("pkgs"), l.root.join("named")])
        .with_ros_package_path(vec![l.root.join("ros")])
        .with_ament_prefix_path(vec![l.root.join("ament")])
}

#[test]
fn every_kind_of_uri_resolves() {
    let l = layout();
    let r = resolver(&l);
    let found = |uri: &str| r.resolve(&l.urdf, uri).unwrap();
    assert_eq!(
        found("package://by_dir/meshes/a.obj"),
        l.root.join("pkgs/by_dir/meshes/a.obj")
    );
    assert_eq!(
        found("package://by_xml/meshes/b.obj"),
        l.root.join("named/meshes/b.obj")
    );
    assert_eq!(
        found("package://ros_pkg/m/c.obj"),
        l.root.join("ros/src/group/deep/m/c.obj")
    );
    assert_eq!(
        found("package://ament_pkg/d.obj"),
        l.root.join("ament/share/ament_pkg/d.obj")
    );
    // Three slashes, as pinocchio accepts.
    assert_eq!(
        found("package:///ament_pkg/d.obj"),
        l.root.join("ament/share/ament_pkg/d.obj")
    );
    let abs = l.root.join("robot/meshes/e.obj");
    assert_eq!(found(&format!("file://{}", abs.display())), abs);
    assert_eq!(found(&abs.display().to_string()), abs);
    assert_eq!(
        found("../meshes/e.obj"),
        l.root.join("robot/urdf/../meshes/e.obj")
    );
}

#[test]
fn user_package_paths_come_before_the_environment() {
    let l = layout();
    put(&l.root, "pkgs/ament_pkg/d.obj", OBJ);
    let r = resolver(&l);
    assert_eq!(
        r.resolve(&l.urdf, "package://ament_pkg/d.obj").unwrap(),
        l.root.join("pkgs/ament_pkg/d.obj")
    );
}

#[test]
fn a_missing_package_lists_every_place_looked_in() {
    let l = layout();
    let err = resolver(&l)
        .resolve(&l.urdf, "package://nowhere/meshes/x.stl")
        .unwrap_err();
    let ResolveError::NotFound { package, looked_in } = &err else {
        panic!("expected NotFound, got {err:?}");
    };
    assert_eq!(package.as_deref(), Some("nowhere"));
    let message = err.to_string();
    for place in [
        "pkgs/nowhere/meshes/x.stl",
        "named/nowhere/meshes/x.stl",
        "ros/nowhere/meshes/x.stl",
        "ament/share/nowhere/meshes/x.stl",
    ] {
        let full = l.root.join(place).display().to_string();
        assert!(looked_in.contains(&full), "{full} not in {looked_in:?}");
        assert!(message.contains(&full), "{message}");
    }
    // The crawl of ROS_PACKAGE_PATH is reported too.
    assert!(message.contains(&format!(
        "{} (no package.xml named 'nowhere'",
        l.root.join("ros").display()
    )));
    assert!(message.contains("--package-path"), "{message}");
}

#[test]
fn bad_uris_are_errors() {
    let l = layout();
    let r = resolver(&l);
    for uri in [
        "http://example.org/a.stl",
        "package://only_name",
        "file://host/a.stl",
        "",
    ] {
        assert!(
            matches!(r.resolve(&l.urdf, uri), Err(ResolveError::BadUri { .. })),
            "{uri}"
        );
    }
    assert!(matches!(
        r.resolve(&l.urdf, "meshes/absent.stl"),
        Err(ResolveError::NotFound { package: None, .. })
    ));
}

#[test]
fn library_loads_each_file_and_scale_once() {
    let l = layout();
    let lib = MeshLibrary::new(resolver(&l));
    let one = Vector3::new(1.0, 1.0, 1.0);
    let a = lib
        .mesh_for(&l.urdf, "base", "../meshes/e.obj", &one)
        .unwrap();
    // Another URI for the same file shares the entry.
    let uri = format!("file://{}", l.root.join("robot/meshes/e.obj").display());
    let b = lib.mesh_for(&l.urdf, "arm", &uri, &one).unwrap();
    assert!(Arc::ptr_eq(&a, &b));
    let mirrored = lib
        .mesh_for(&l.urdf, "arm", &uri, &Vector3::new(-1.0, 1.0, 1.0))
        .unwrap();
    assert!(!Arc::ptr_eq(&a, &mirrored));
    assert_eq!(mirrored.vertices[1].x, -1.0);
    assert_eq!(lib.cached(), 2);
}

#[test]
fn library_errors_name_the_urdf_link_uri_and_file() {
    let l = layout();
    put(
        &l.root,
        "robot/meshes/bad.stl",
        "solid x\n facet nonsense\n",
    );
    let garbage = l.root.join("robot/urdf/../meshes/bad.stl");
    let lib = MeshLibrary::new(resolver(&l));
    let one = Vector3::new(1.0, 1.0, 1.0);
    let err = lib
        .mesh_for(&l.urdf, "forearm", "package://gone/f.stl", &one)
        .unwrap_err();
    assert!(matches!(err, ModelError::MeshNotFound { .. }), "{err:?}");
    let m = err.to_string();
    assert!(
        m.contains("forearm") && m.contains("package://gone/f.stl") && m.contains("r.urdf"),
        "{m}"
    );
    assert!(!m.contains('\n'), "one line: {m}");

    let err = lib
        .mesh_for(&l.urdf, "forearm", "../meshes/bad.stl", &one)
        .unwrap_err();
    assert!(matches!(err, ModelError::MeshFile { .. }), "{err:?}");
    let m = err.to_string();
    assert!(
        m.contains("forearm") && m.contains("../meshes/bad.stl"),
        "{m}"
    );
    assert!(m.contains(&garbage.display().to_string()), "{m}");
    assert_eq!(lib.cached(), 0);
}

#[test]
fn library_is_shareable_between_threads() {
    fn shareable<T: Send + Sync>() {}
    shareable::<MeshLibrary>();
    let l = layout();
    let lib = MeshLibrary::new(resolver(&l));
    std::thread::scope(|s| {
        for _ in 0..4 {
            s.spawn(|| {
                lib.mesh_for(
                    &l.urdf,
                    "a",
                    "package://by_dir/meshes/a.obj",
                    &Vector3::new(1.0, 1.0, 1.0),
                )
                .unwrap()
            });
        }
    });
    assert_eq!(lib.cached(), 1);
}
