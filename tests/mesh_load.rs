//! Mesh files to triangle meshes: each format with vertices known in
//! advance, COLLADA units and node transforms, mirroring, and every kind of
//! bad file as a typed error.

use std::path::{Path, PathBuf};

use nalgebra::{Point3, Vector3};
use rrt_planner::error::MeshError;
use rrt_planner::mesh::{TriangleMesh, load_mesh};

/// A tetrahedron, triangles counter-clockwise seen from outside.
const TETRA: [[f64; 3]; 4] = [
    [0.0, 0.0, 0.0],
    [1.0, 0.0, 0.0],
    [0.0, 1.0, 0.0],
    [0.0, 0.0, 1.0],
];
const FACES: [[usize; 3]; 4] = [[0, 2, 1], [0, 1, 3], [0, 3, 2], [1, 2, 3]];

fn write(dir: &Path, name: &str, bytes: impl AsRef<[u8]>) -> PathBuf {
    let path = dir.join(name);
    std::fs::write(&path, bytes).expect("write fixture");
    path
}

fn binary_stl(triangles: &[[[f32; 3]; 3]]) -> Vec<u8> {
    let mut out = vec![0u8; 80];
    out.extend((triangles.len() as u32).to_le_bytes());
    for t in triangles {
        out.extend([0f32; 3].iter().flat_map(|v| v.to_le_bytes()));
        for v in t {
            out.extend(v.iter().flat_map(|c| c.to_le_bytes()));
        }
        out.extend(0u16.to_le_bytes());
    }
    out
}

fn tetra_triangles() -> Vec<[[f32; 3]; 3]> {
    FACES
        .iter()
        .map(|f| f.map(|i| TETRA[i].map(|c| c as f32)))
        .collect()
}

fn ascii_stl() -> String {
    let mut s = String::from("solid tetra\n");
    for t in tetra_triangles() {
        s += "  facet normal 0 0 0\n    outer loop\n";
        for v in t {
            s += &format!("      vertex {} {} {}\n", v[0], v[1], v[2]);
        }
        s += "    endloop\n  endfacet\n";
    }
    s + "endsolid tetra\n"
}

fn one() -> Vector3<f64> {
    Vector3::new(1.0, 1.0, 1.0)
}

/// The mesh's triangles as vertex triples, for comparing with expectations
/// whatever the vertex order or sharing.
fn corners(m: &TriangleMesh) -> Vec<[Point3<f64>; 3]> {
    m.triangles
        .iter()
        .map(|t| t.map(|i| m.vertices[i as usize]))
        .collect()
}

fn close(a: &Point3<f64>, b: &Point3<f64>) -> bool {
    (a - b).norm() < 1e-9
}

/// Every triangle's normal points away from the solid's centroid.
fn outward(m: &TriangleMesh) -> bool {
    let centroid = m
        .vertices
        .iter()
        .fold(Vector3::zeros(), |s, v| s + v.coords)
        / m.vertices.len() as f64;
    corners(m).iter().all(|[a, b, c]| {
        let n = (b - a).cross(&(c - a));
        n.dot(&(a.coords - centroid)) > 0.0
    })
}

fn assert_tetra(m: &TriangleMesh, scale: [f64; 3]) {
    assert_eq!(m.triangles.len(), 4);
    let expected: Vec<Point3<f64>> = TETRA
        .iter()
        .map(|v| Point3::new(v[0] * scale[0], v[1] * scale[1], v[2] * scale[2]))
        .collect();
    for v in &m.vertices {
        assert!(
            expected.iter().any(|e| close(e, v)),
            "unexpected vertex {v}"
        );
    }
    for e in &expected {
        assert!(m.vertices.iter().any(|v| close(e, v)), "missing vertex {e}");
    }
    assert!(outward(m), "triangles wound clockwise seen from outside");
}

#[test]
fn binary_and_ascii_stl_give_the_written_triangles() {
    let dir = tempfile::tempdir().unwrap();
    let binary = write(dir.path(), "t.stl", binary_stl(&tetra_triangles()));
    assert_tetra(&load_mesh(&binary, &one()).unwrap(), [1.0; 3]);
    // A binary STL whose header starts "solid", as many exporters write.
    let mut solid = binary_stl(&tetra_triangles());
    solid[..20].copy_from_slice(b"solid exported by X ");
    let solid = write(dir.path(), "solid_binary.stl", solid);
    assert_tetra(&load_mesh(&solid, &one()).unwrap(), [1.0; 3]);
    // Upper-case extension, as many CAD exports write it.
    let ascii = write(dir.path(), "t_ascii.STL", ascii_stl());
    assert_tetra(&load_mesh(&ascii, &one()).unwrap(), [1.0; 3]);
}

#[test]
fn obj_quads_are_split_and_missing_materials_are_not_needed() {
    let dir = tempfile::tempdir().unwrap();
    let obj = "mtllib absent.mtl\nv 0 0 0\nv 2 0 0\nv 2 3 0\nv 0 3 0\nusemtl nothing\nf 1 2 3 4\n";
    let m = load_mesh(&write(dir.path(), "quad.obj", obj), &one()).unwrap();
    assert_eq!(m.triangles.len(), 2);
    let area: f64 = corners(&m)
        .iter()
        .map(|[a, b, c]| (b - a).cross(&(c - a)).norm() / 2.0)
        .sum();
    assert!((area - 6.0).abs() < 1e-9, "area {area}");
    // Counter-clockwise in the file, so normals along +z.
    assert!(
        corners(&m)
            .iter()
            .all(|[a, b, c]| (b - a).cross(&(c - a)).z > 0.0)
    );
}

#[test]
fn per_axis_scale_multiplies_vertices() {
    let dir = tempfile::tempdir().unwrap();
    let stl = write(dir.path(), "t.stl", binary_stl(&tetra_triangles()));
    let m = load_mesh(&stl, &Vector3::new(0.001, 2.0, 3.0)).unwrap();
    assert_tetra(&m, [0.001, 2.0, 3.0]);
}

#[test]
fn negative_scale_mirrors_and_keeps_triangles_facing_out() {
    let dir = tempfile::tempdir().unwrap();
    let stl = write(dir.path(), "t.stl", binary_stl(&tetra_triangles()));
    let plain = load_mesh(&stl, &one()).unwrap();
    for scale in [[-1.0, 1.0, 1.0], [1.0, -2.0, 1.0], [-1.0, -1.0, -1.0]] {
        let m = load_mesh(&stl, &Vector3::from(scale)).unwrap();
        assert_tetra(&m, scale);
        // An odd number of mirrors reverses each triangle's corner order.
        let flipped = scale.iter().filter(|s| **s < 0.0).count() % 2 == 1;
        let first = m.triangles[0];
        let expected = plain.triangles[0];
        if flipped {
            assert_eq!(first, [expected[0], expected[2], expected[1]]);
        } else {
            assert_eq!(first, expected);
        }
    }
}

fn collada(unit: &str, up: &str) -> String {
    format!(
        r##"<?xml version="1.0" encoding="utf-8"?>
<COLLADA xmlns="http://www.collada.org/2005/11/COLLADASchema" version="1.4.1">
  <asset>{unit}<up_axis>{up}</up_axis></asset>
  <library_geometries>
    <geometry id="tri" name="tri">
      <mesh>
        <source id="tri-pos">
          <float_array id="tri-pos-array" count="9">0 0 0 1 0 0 0 1 0</float_array>
          <technique_common>
            <accessor source="#tri-pos-array" count="3" stride="3">
              <param name="X" type="float"/><param name="Y" type="float"/><param name="Z" type="float"/>
            </accessor>
          </technique_common>
        </source>
        <vertices id="tri-vtx"><input semantic="POSITION" source="#tri-pos"/></vertices>
        <triangles count="1"><input semantic="VERTEX" source="#tri-vtx" offset="0"/><p>0 1 2</p></triangles>
      </mesh>
    </geometry>
  </library_geometries>
  <library_visual_scenes>
    <visual_scene id="Scene">
      <node id="outer">
        <translate>100 0 0</translate>
        <rotate>0 0 1 90</rotate>
        <node id="inner"><scale>2 2 2</scale><instance_geometry url="#tri"/></node>
      </node>
      <node id="small"><translate>5 0 0</translate><instance_geometry url="#tri"/></node>
    </visual_scene>
  </library_visual_scenes>
  <scene><instance_visual_scene url="#Scene"/></scene>
</COLLADA>
"##
    )
}

fn p(x: f64, y: f64, z: f64) -> Point3<f64> {
    Point3::new(x, y, z)
}

fn assert_triangles(m: &TriangleMesh, expected: &[[Point3<f64>; 3]]) {
    let got = corners(m);
    assert_eq!(got.len(), expected.len(), "{got:?}");
    for e in expected {
        assert!(
            got.iter().any(|g| (0..3).all(|i| close(&g[i], &e[i]))),
            "missing triangle {e:?} in {got:?}"
        );
    }
}

#[test]
fn collada_applies_unit_and_node_transforms_parent_first() {
    let dir = tempfile::tempdir().unwrap();
    let dae = write(
        dir.path(),
        "tri.dae",
        collada(r#"<unit name="millimeter" meter="0.001"/>"#, "Z_UP"),
    );
    let m = load_mesh(&dae, &one()).unwrap();
    // outer: translate then rotate 90° about z; inner: scale 2; then mm→m.
    // Each instance of the one geometry is placed on its own, and a 5 mm
    // offset is kept (not taken for identity).
    assert_triangles(
        &m,
        &[
            [p(0.1, 0.0, 0.0), p(0.1, 0.002, 0.0), p(0.098, 0.0, 0.0)],
            [p(0.005, 0.0, 0.0), p(0.006, 0.0, 0.0), p(0.005, 0.001, 0.0)],
        ],
    );
}

#[test]
fn collada_up_axis_does_not_rotate_the_mesh_as_in_rviz() {
    let dir = tempfile::tempdir().unwrap();
    let z_up = load_mesh(&write(dir.path(), "z.dae", collada("", "Z_UP")), &one()).unwrap();
    let y_up = load_mesh(&write(dir.path(), "y.dae", collada("", "Y_UP")), &one()).unwrap();
    assert_eq!(z_up, y_up);
    // No <unit>: metres.
    assert_triangles(
        &z_up,
        &[
            [p(100.0, 0.0, 0.0), p(100.0, 2.0, 0.0), p(98.0, 0.0, 0.0)],
            [p(5.0, 0.0, 0.0), p(6.0, 0.0, 0.0), p(5.0, 1.0, 0.0)],
        ],
    );
}

#[test]
fn collada_instance_nodes_place_library_nodes() {
    let dir = tempfile::tempdir().unwrap();
    let scene = r##"<library_nodes><node id="lib"><translate>0 0 3</translate><instance_geometry url="#tri"/></node></library_nodes>
  <library_visual_scenes>
    <visual_scene id="Scene">
      <node id="holder"><translate>1 0 0</translate><instance_node url="#lib"/></node>
    </visual_scene>
  </library_visual_scenes>"##;
    let text = collada("", "Z_UP");
    let start = text.find("<library_visual_scenes>").unwrap();
    let end = text.find("<scene>").unwrap();
    let with_library = format!("{}{scene}\n  {}", &text[..start], &text[end..]);
    let m = load_mesh(&write(dir.path(), "lib.dae", &with_library), &one()).unwrap();
    assert_triangles(
        &m,
        &[[p(1.0, 0.0, 3.0), p(2.0, 0.0, 3.0), p(1.0, 1.0, 3.0)]],
    );

    // A node that instantiates itself is an error, not a stack overflow.
    let cycle = with_library.replace(
        r##"<instance_geometry url="#tri"/></node></library_nodes>"##,
        r##"<instance_node url="#lib"/></node></library_nodes>"##,
    );
    let e = load_mesh(&write(dir.path(), "cycle.dae", cycle), &one()).unwrap_err();
    assert!(matches!(e, MeshError::Parse { .. }), "{e}");
}

#[test]
fn collada_mirroring_node_keeps_the_triangle_facing_its_mirrored_way() {
    let dir = tempfile::tempdir().unwrap();
    let text = collada("", "Z_UP").replace("<scale>2 2 2</scale>", "<scale>-1 1 1</scale>");
    let m = load_mesh(&write(dir.path(), "mirror.dae", text), &one()).unwrap();
    // (0,0,0) (1,0,0) (0,1,0) faces +z; its mirror image in x faces +z too.
    for [a, b, c] in corners(&m) {
        assert!((b - a).cross(&(c - a)).z > 0.0, "{a} {b} {c}");
    }
}

#[test]
fn collada_without_a_scene_gives_each_geometry_as_modelled() {
    let dir = tempfile::tempdir().unwrap();
    let text = collada("", "Z_UP");
    let start = text.find("<library_visual_scenes>").unwrap();
    let end = text.find("</COLLADA>").unwrap();
    let bare = format!("{}{}", &text[..start], &text[end..]);
    let m = load_mesh(&write(dir.path(), "bare.dae", bare), &one()).unwrap();
    assert_triangles(
        &m,
        &[[p(0.0, 0.0, 0.0), p(1.0, 0.0, 0.0), p(0.0, 1.0, 0.0)]],
    );
}

fn error_of(name: &str, bytes: impl AsRef<[u8]>) -> MeshError {
    let dir = tempfile::tempdir().unwrap();
    let file = write(dir.path(), name, bytes);
    let e = load_mesh(&file, &one()).expect_err("bad mesh must be an error");
    assert!(
        e.to_string().contains(&file.display().to_string()),
        "message names the file: {e}"
    );
    e
}

#[test]
fn bad_mesh_files_are_typed_errors_naming_the_file() {
    assert!(matches!(
        error_of("empty.stl", binary_stl(&[])),
        MeshError::Empty { .. }
    ));
    assert!(matches!(
        error_of("empty.obj", "# nothing\nv 0 0 0\n"),
        MeshError::Empty { .. }
    ));
    let nan = [[f32::NAN, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]];
    assert!(matches!(
        error_of("nan.stl", binary_stl(&[nan])),
        MeshError::NonFiniteVertex { .. }
    ));
    let inf = [[0.0, 0.0, 0.0], [f32::INFINITY, 0.0, 0.0], [0.0, 1.0, 0.0]];
    assert!(matches!(
        error_of("inf.stl", binary_stl(&[inf])),
        MeshError::NonFiniteVertex { .. }
    ));
    let line = [[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [2.0, 0.0, 0.0]];
    assert!(matches!(
        error_of("flat.stl", binary_stl(&[line, line])),
        MeshError::Degenerate { .. }
    ));
    // Index 9 of 3 vertices: mesh-loader or our check refuses it.
    assert!(matches!(
        error_of("index.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 9\n"),
        MeshError::Parse { .. } | MeshError::IndexOutOfRange { .. }
    ));
    // A binary STL cut inside its second triangle. (A wrong triangle count
    // alone is tolerated, as by mesh-loader and assimp: exporters get it
    // wrong, and the size tells.)
    let short = binary_stl(&tetra_triangles())[..84 + 50 + 17].to_vec();
    assert!(matches!(
        error_of("short.stl", short),
        MeshError::Parse { .. }
    ));
    let garbage: Vec<u8> = (0..=255u8).cycle().take(3000).collect();
    assert!(matches!(
        error_of("garbage.dae", &garbage),
        MeshError::Parse { .. }
    ));
    assert!(matches!(
        error_of("garbage.obj", &garbage),
        MeshError::Parse { .. } | MeshError::Empty { .. }
    ));
    assert!(matches!(
        error_of("garbage.stl", &garbage[..50]),
        MeshError::Parse { .. }
    ));
    assert!(matches!(
        error_of("tri.dae", "<COLLADA version=\"1.4.1\"><library_geometries>"),
        MeshError::Parse { .. }
    ));
    // mesh-loader 0.1.13 panics on this index; the panic is contained.
    let text = collada("", "Z_UP").replace("<p>0 1 2</p>", "<p>0 1 5</p>");
    match error_of("index.dae", text) {
        MeshError::Parse { message, .. } => assert!(message.contains("parser failed"), "{message}"),
        other => panic!("expected Parse, got {other:?}"),
    }
    assert!(matches!(
        error_of("unit.dae", collada(r#"<unit meter="-1"/>"#, "Z_UP")),
        MeshError::Parse { .. }
    ));
    assert!(matches!(
        error_of("part.ply", "ply\n"),
        MeshError::UnknownFormat { extension, .. } if extension == "ply"
    ));
    assert!(matches!(
        error_of("noext", "solid x\n"),
        MeshError::UnknownFormat { .. }
    ));
}

#[test]
fn missing_file_and_bad_scale_are_typed_errors() {
    let dir = tempfile::tempdir().unwrap();
    let missing = dir.path().join("absent.stl");
    assert!(matches!(
        load_mesh(&missing, &one()),
        Err(MeshError::Read { .. })
    ));
    let stl = write(dir.path(), "t.stl", binary_stl(&tetra_triangles()));
    for scale in [
        [0.0, 1.0, 1.0],
        [1.0, f64::NAN, 1.0],
        [1.0, 1.0, f64::INFINITY],
    ] {
        assert!(matches!(
            load_mesh(&stl, &Vector3::from(scale)),
            Err(MeshError::BadScale { .. })
        ));
    }
}
