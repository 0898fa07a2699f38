use super::*;
use crate::viz::test_scene;

#[test]
fn glb_parses_with_nodes_materials_and_animation() {
    let dir = tempfile::tempdir().expect("tempdir");
    let file = dir.path().join("scene.glb");
    let scene = test_scene::scene();
    let path = test_scene::path();
    write_glb(&file, &scene, &path).expect("glb");
    let bytes = std::fs::read(&file).expect("read");
    assert_eq!(&bytes[0..4], b"glTF");
    assert_eq!(bytes.len() % 4, 0);
    assert_eq!(
        u32::from_le_bytes([bytes[8], bytes[9], bytes[10], bytes[11]]) as usize,
        bytes.len()
    );

    let doc = ::gltf::Gltf::from_slice(&bytes).expect("valid glTF");
    let names: Vec<&str> = doc.nodes().filter_map(|n| n.name()).collect();
    for s in scene.world.iter().chain(&scene.robot) {
        assert!(names.contains(&s.link.as_str()), "no node {}", s.link);
    }
    assert!(names.contains(&"world"));
    let root = doc
        .nodes()
        .find(|n| n.name() == Some(scene.robot_root.as_str()))
        .expect("robot root node");
    assert_eq!(root.children().count(), 2);
    let world = doc
        .nodes()
        .find(|n| n.name() == Some("world"))
        .expect("world");
    assert_eq!(world.children().count(), scene.world.len());
    let top: Vec<_> = doc.default_scene().expect("scene").nodes().collect();
    assert_eq!(top.len(), 1);
    assert_eq!(top[0].name(), Some(Z_UP_NODE));
    let under: Vec<_> = top[0].children().map(|n| n.index()).collect();
    assert_eq!(under, vec![world.index(), root.index()]);

    let anims: Vec<_> = doc.animations().collect();
    assert_eq!(anims.len(), 1);
    let channels: Vec<_> = anims[0].channels().collect();
    assert_eq!(channels.len(), 2);
    let mut props = Vec::new();
    for c in &channels {
        assert_eq!(c.target().node().index(), root.index());
        assert_eq!(
            c.sampler().interpolation(),
            ::gltf::animation::Interpolation::Linear
        );
        assert_eq!(c.sampler().input().count(), path.poses.len());
        assert_eq!(c.sampler().output().count(), path.poses.len());
        props.push(c.target().property());
    }
    assert!(props.contains(&::gltf::animation::Property::Translation));
    assert!(props.contains(&::gltf::animation::Property::Rotation));

    // Decode the buffers and check the data itself.
    let (doc, buffers, _) = ::gltf::import_slice(&bytes).expect("import");
    let mut triangles = 0;
    for m in doc.meshes() {
        for p in m.primitives() {
            let r = p.reader(|b| Some(&buffers[b.index()]));
            let n: Vec<_> = r.read_normals().expect("normals").collect();
            assert!(n.iter().all(|v| {
                ((v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt() - 1.0).abs() < 1e-4
            }));
            triangles += r.read_indices().expect("indices").into_u32().count() / 3;
            assert!(p.material().pbr_metallic_roughness().base_color_factor()[3] > 0.0);
        }
    }
    // One material per scene material: the translucent case blends.
    let materials: Vec<_> = doc.materials().collect();
    let names: Vec<&str> = materials.iter().filter_map(|m| m.name()).collect();
    assert_eq!(names, ["case", "countershaft", "robot"]);
    assert_eq!(
        materials[0].alpha_mode(),
        ::gltf::material::AlphaMode::Blend
    );
    assert_eq!(
        materials[1].alpha_mode(),
        ::gltf::material::AlphaMode::Opaque
    );
    // 5 boxes (12 each) + 3 cylinders of 48 segments (4 * 48 - 4 each).
    assert_eq!(triangles, 5 * 12 + 3 * (4 * 48 - 4));
    let ch = doc
        .animations()
        .next()
        .expect("animation")
        .channels()
        .collect::<Vec<_>>();
    for c in ch {
        let r = c.reader(|b| Some(&buffers[b.index()]));
        let times: Vec<f32> = r.read_inputs().expect("times").collect();
        assert!(times.windows(2).all(|w| w[1] > w[0]));
        assert_eq!(times.last().copied(), Some(ANIMATION_SECONDS));
        if let Some(::gltf::animation::util::ReadOutputs::Rotations(rot)) = r.read_outputs() {
            let q: Vec<[f32; 4]> = rot.into_f32().collect();
            for w in q.windows(2) {
                let d: f32 = (0..4).map(|k| w[0][k] * w[1][k]).sum();
                assert!(d >= 0.0);
            }
        }
    }
    if let Ok(keep) = std::env::var("VIZ_KEEP") {
        let _ = std::fs::create_dir_all(&keep);
        let _ = std::fs::copy(&file, Path::new(&keep).join("scene.glb"));
    }
}

#[test]
fn quaternions_stay_on_one_hemisphere() {
    // Poses whose stored quaternions flip sign between neighbours.
    let scene = test_scene::scene();
    let q = nalgebra::UnitQuaternion::from_euler_angles(0.0, 0.0, 3.0);
    let flipped = nalgebra::UnitQuaternion::new_unchecked(-q.into_inner());
    let poses = vec![
        nalgebra::Isometry3::from_parts(nalgebra::Translation3::identity(), q),
        nalgebra::Isometry3::from_parts(nalgebra::Translation3::new(0.0, 0.0, 0.1), flipped),
    ];
    let (root, bin) = build(&scene, &PathView { poses }).expect("build");
    let acc = root
        .accessors
        .iter()
        .position(|a| a.name.as_deref() == Some("path rotations"))
        .expect("rotation accessor");
    let view = root.accessors[acc].buffer_view.expect("view").value();
    let off = root.buffer_views[view]
        .byte_offset
        .map(|o| o.0 as usize)
        .unwrap_or(0);
    let f = |i: usize| {
        let b = &bin[off + 4 * i..off + 4 * i + 4];
        f32::from_le_bytes([b[0], b[1], b[2], b[3]])
    };
    let dot: f32 = (0..4).map(|k| f(k) * f(4 + k)).sum();
    assert!(dot > 0.99, "dot {dot}");
}

#[test]
fn glb_with_spheres_own_links_and_one_pose() {
    use crate::geometry::Geometry;
    use crate::viz::scene::Solid;
    let mut scene = test_scene::scene();
    let ball = |link: &str| SceneShape {
        link: link.to_string(),
        solid: Solid::Primitive(Geometry::Sphere { radius: 0.02 }),
        pose: nalgebra::Isometry3::translation(0.0, 0.0, 0.2),
        material: Material::rgba([0.2, 0.8, 0.2, 1.0]),
    };
    scene.world.push(ball("world"));
    scene.world.push(ball("fixture_ball"));
    scene.robot.push(ball("part_root"));
    let path = PathView {
        poses: vec![test_scene::path().poses[3]],
    };
    let dir = tempfile::tempdir().expect("tempdir");
    let file = dir.path().join("one.glb");
    write_glb(&file, &scene, &path).expect("glb");
    let bytes = std::fs::read(&file).expect("read");
    let doc = ::gltf::Gltf::from_slice(&bytes).expect("valid glTF");
    let named = |name: &str| doc.nodes().filter(|n| n.name() == Some(name)).count();
    // The root link's and the world link's shapes sit on the parent
    // nodes themselves.
    assert_eq!(named("part_root"), 1);
    assert_eq!(named("world"), 1);
    assert_eq!(named("fixture_ball"), 1);
    let root = doc
        .nodes()
        .find(|n| n.name() == Some("part_root"))
        .expect("root");
    assert!(root.mesh().is_some());
    let (t, r, _) = root.transform().decomposed();
    let p = path.poses[0];
    assert!((t[2] - p.translation.z as f32).abs() < 1e-6);
    assert!((r[3] - p.rotation.w as f32).abs() < 1e-6);
    let anim = doc.animations().next().expect("animation");
    for c in anim.channels() {
        assert_eq!(c.sampler().input().count(), 1);
    }
    if let Ok(keep) = std::env::var("VIZ_KEEP") {
        let _ = std::fs::create_dir_all(&keep);
        let _ = std::fs::copy(&file, Path::new(&keep).join("one_pose.glb"));
    }
}

#[test]
fn glb_needs_a_path() {
    let dir = tempfile::tempdir().expect("tempdir");
    let err = write_glb(
        &dir.path().join("x.glb"),
        &test_scene::scene(),
        &PathView { poses: Vec::new() },
    )
    .expect_err("no poses");
    assert!(matches!(err, VizError::EmptyPath { .. }));
}

/// A link made of a triangle mesh and a box in two materials: one glTF mesh
/// with a primitive per material, the mesh's triangles as given.
#[test]
fn mesh_solids_export_with_one_primitive_per_material() {
    use crate::geometry::Geometry;
    use crate::mesh::TriangleMesh;
    use crate::viz::scene::Solid;
    use nalgebra::{Isometry3, Point3, Vector3};
    let tetra = TriangleMesh {
        vertices: vec![
            Point3::new(0.0, 0.0, 0.0),
            Point3::new(0.1, 0.0, 0.0),
            Point3::new(0.0, 0.1, 0.0),
            Point3::new(0.0, 0.0, 0.1),
        ],
        triangles: vec![[0, 2, 1], [0, 1, 3], [0, 3, 2], [1, 2, 3]],
    };
    let mut scene = test_scene::scene();
    let bracket = |solid, material| SceneShape {
        link: "bracket".to_string(),
        solid,
        pose: Isometry3::translation(0.0, 0.0, 0.2),
        material,
    };
    scene.world.push(bracket(
        Solid::Mesh(std::sync::Arc::new(tetra)),
        Material::rgba([0.9, 0.1, 0.1, 1.0]),
    ));
    scene.world.push(bracket(
        Solid::Primitive(Geometry::Box {
            size: Vector3::repeat(0.02),
        }),
        test_scene::case_material(),
    ));
    let dir = tempfile::tempdir().expect("tempdir");
    let file = dir.path().join("mesh.glb");
    write_glb(&file, &scene, &test_scene::path()).expect("glb");
    let bytes = std::fs::read(&file).expect("read");
    let (doc, buffers, _) = ::gltf::import_slice(&bytes).expect("import");
    let mesh = doc
        .meshes()
        .find(|m| m.name() == Some("bracket"))
        .expect("bracket mesh");
    let prims: Vec<_> = mesh.primitives().collect();
    assert_eq!(prims.len(), 2);
    let r = prims[0].reader(|b| Some(&buffers[b.index()]));
    assert_eq!(r.read_indices().expect("indices").into_u32().count(), 12);
    assert_eq!(prims[0].material().name(), Some("world"));
    assert_eq!(prims[1].material().name(), Some("case"));
    // The case material is shared with the case's own links.
    assert_eq!(doc.materials().count(), 4);
    if let Ok(keep) = std::env::var("VIZ_KEEP") {
        let _ = std::fs::create_dir_all(&keep);
        let _ = std::fs::copy(&file, Path::new(&keep).join("mesh.glb"));
    }
}
