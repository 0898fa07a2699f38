//! COLLADA placed the way ROS tools place it. rviz (and gazebo, fcl,
//! OpenRAVE, which copied its loader) read a `.dae` through assimp, apply
//! every `<node>` transform, skip assimp's root node (which holds assimp's
//! conversion to Y-up) and multiply by `<asset><unit meter>` themselves. So:
//! the unit is honoured, node transforms are honoured, and `<up_axis>` does
//! not rotate the mesh; a Y_UP file's coordinates are used as written.
//! Unlike them, a mirroring node transform reverses its triangles' winding,
//! to keep them counter-clockwise seen from outside.
//!
//! mesh-loader 0.1.13 parses the geometry well but composes node transforms
//! child-first, applies the unit before node translations, treats any
//! transform within 0.01 of identity as identity, and keeps only one
//! instance per geometry. So the scene graph is walked here, in f64, and
//! mesh-loader is handed the document without its visual scenes, to give
//! each geometry untransformed.

use std::collections::HashMap;
use std::path::Path;

use nalgebra::{Matrix4, Point3, Rotation3, Unit, Vector3};
use roxmltree::{Document, Node, ParsingOptions};

use super::load::RawMesh;
use crate::error::MeshError;

/// A geometry id and where the scene places it.
type Instance = (String, Matrix4<f64>);

/// `<instance_node>` chains deeper than this are taken to be a cycle.
const MAX_NODE_DEPTH: usize = 64;

pub(super) fn read(bytes: &[u8], file: &Path) -> Result<RawMesh, MeshError> {
    let fail = |message: String| MeshError::Parse {
        path: file.to_path_buf(),
        format: "COLLADA",
        message,
    };
    let text = std::str::from_utf8(bytes)
        .map_err(|e| fail(format!("not UTF-8 text: {e}")))?
        .trim_start_matches('\u{feff}');
    let options = ParsingOptions {
        allow_dtd: true,
        ..ParsingOptions::default()
    };
    let doc = Document::parse_with_options(text, options).map_err(|e| fail(e.to_string()))?;
    let root = doc.root_element();
    if root.tag_name().name() != "COLLADA" {
        return Err(fail("the root element is not <COLLADA>".into()));
    }
    let unit = unit_meter(root).map_err(&fail)?;
    let instances = instances(root).map_err(&fail)?;

    let stripped = without_scenes(text, root);
    let scene =
        mesh_loader::collada::from_slice(stripped.as_bytes()).map_err(|e| fail(e.to_string()))?;
    let by_id: HashMap<&str, &mesh_loader::Mesh> =
        scene.meshes.iter().map(|m| (m.name.as_str(), m)).collect();

    let mut raw = RawMesh {
        vertices: Vec::new(),
        triangles: Vec::new(),
    };
    let placed: Vec<(&str, Matrix4<f64>)> = match &instances {
        Some(list) => list.iter().map(|(id, m)| (id.as_str(), *m)).collect(),
        // No visual scene: every geometry once, where it was modelled.
        None => scene
            .meshes
            .iter()
            .map(|m| (m.name.as_str(), Matrix4::identity()))
            .collect(),
    };
    for (id, matrix) in placed {
        // A reference to a geometry that is not a triangle mesh (lines, a
        // spline) or does not exist draws nothing, as in assimp.
        if let Some(mesh) = by_id.get(id) {
            let first = raw.triangles.len();
            raw.append(mesh, |p| {
                Point3::from(matrix.transform_point(&p).coords * unit)
            });
            // A mirroring node (say, a right part made from a left one)
            // would turn its triangles inside out; assimp leaves them so,
            // but the collision side relies on outward winding.
            if matrix.fixed_slice::<3, 3>(0, 0).determinant() < 0.0 {
                for t in &mut raw.triangles[first..] {
                    t.swap(1, 2);
                }
            }
        }
    }
    Ok(raw)
}

fn unit_meter(root: Node) -> Result<f64, String> {
    let unit = child(root, "asset").and_then(|a| child(a, "unit"));
    let Some(meter) = unit.and_then(|u| u.attribute("meter")) else {
        return Ok(1.0);
    };
    match meter.trim().parse::<f64>() {
        Ok(v) if v.is_finite() && v > 0.0 => Ok(v),
        _ => Err(format!(
            "<unit meter=\"{meter}\"> must be a positive number"
        )),
    }
}

/// (geometry id, transform from geometry to file coordinates) for each
/// `<instance_geometry>` of the scene's visual scene; `None` when the file
/// has no visual scene.
fn instances(root: Node) -> Result<Option<Vec<Instance>>, String> {
    let scenes: Vec<Node> = child(root, "library_visual_scenes")
        .map(|l| elements(l, "visual_scene").collect())
        .unwrap_or_default();
    let wanted = child(root, "scene")
        .and_then(|s| child(s, "instance_visual_scene"))
        .and_then(|i| i.attribute("url"))
        .map(|u| u.trim_start_matches('#'));
    let scene = match wanted {
        Some(id) => scenes.iter().find(|s| s.attribute("id") == Some(id)),
        None => scenes.first(),
    };
    let Some(scene) = scene else {
        return Ok(None);
    };
    let library: HashMap<&str, Node> = child(root, "library_nodes")
        .into_iter()
        .flat_map(|l| l.descendants())
        .filter(|n| n.has_tag_name("node"))
        .filter_map(|n| n.attribute("id").map(|id| (id, n)))
        .collect();
    let mut out = Vec::new();
    for node in elements(*scene, "node") {
        walk(node, &Matrix4::identity(), &library, 0, &mut out)?;
    }
    Ok(Some(out))
}

fn walk(
    node: Node,
    parent: &Matrix4<f64>,
    library: &HashMap<&str, Node>,
    depth: usize,
    out: &mut Vec<Instance>,
) -> Result<(), String> {
    if depth > MAX_NODE_DEPTH {
        return Err(format!(
            "<node> nesting deeper than {MAX_NODE_DEPTH} (an <instance_node> cycle?)"
        ));
    }
    let mut m = *parent;
    for t in node.children().filter(Node::is_element) {
        m *= match t.tag_name().name() {
            "matrix" => {
                let v = numbers::<16>(t)?;
                Matrix4::from_row_slice(&v)
            }
            "translate" => Matrix4::new_translation(&Vector3::from(numbers::<3>(t)?)),
            "scale" => Matrix4::new_nonuniform_scaling(&Vector3::from(numbers::<3>(t)?)),
            "rotate" => {
                let [x, y, z, degrees] = numbers::<4>(t)?;
                let axis = Unit::try_new(Vector3::new(x, y, z), 1e-12)
                    .ok_or("<rotate> has a zero axis")?;
                Rotation3::from_axis_angle(&axis, degrees.to_radians()).to_homogeneous()
            }
            "lookat" | "skew" => {
                return Err(format!(
                    "<{}> transforms are not supported",
                    t.tag_name().name()
                ));
            }
            _ => continue,
        };
    }
    for c in node.children().filter(Node::is_element) {
        match c.tag_name().name() {
            "instance_geometry" => {
                let url = c.attribute("url").unwrap_or("");
                out.push((url.trim_start_matches('#').to_string(), m));
            }
            "node" => walk(c, &m, library, depth + 1, out)?,
            "instance_node" => {
                let url = c.attribute("url").unwrap_or("").trim_start_matches('#');
                let target = library
                    .get(url)
                    .ok_or_else(|| format!("<instance_node url=\"#{url}\"> names no node"))?;
                walk(*target, &m, library, depth + 1, out)?;
            }
            _ => {}
        }
    }
    Ok(())
}

fn numbers<const N: usize>(element: Node) -> Result<[f64; N], String> {
    let name = element.tag_name().name();
    let text = element.text().unwrap_or("");
    let values: Vec<f64> = text
        .split_ascii_whitespace()
        .map(|w| w.parse::<f64>())
        .collect::<Result<_, _>>()
        .map_err(|_| format!("<{name}> holds a value that is not a number"))?;
    let array: [f64; N] = values
        .try_into()
        .map_err(|v: Vec<f64>| format!("<{name}> has {} numbers, expected {N}", v.len()))?;
    if array.iter().all(|v| v.is_finite()) {
        Ok(array)
    } else {
        Err(format!("<{name}> holds a non-finite number"))
    }
}

/// The document with `<library_visual_scenes>` and `<scene>` cut out.
fn without_scenes(text: &str, root: Node) -> String {
    let mut cut: Vec<std::ops::Range<usize>> = root
        .children()
        .filter(|n| n.has_tag_name("library_visual_scenes") || n.has_tag_name("scene"))
        .map(|n| n.range())
        .collect();
    cut.sort_by_key(|r| r.start);
    let mut out = String::with_capacity(text.len());
    let mut at = 0;
    for r in cut {
        out.push_str(&text[at..r.start]);
        at = r.end;
    }
    out.push_str(&text[at..]);
    out
}

fn child<'a, 'i>(node: Node<'a, 'i>, name: &str) -> Option<Node<'a, 'i>> {
    node.children().find(|n| n.has_tag_name(name))
}

fn elements<'a, 'i>(node: Node<'a, 'i>, name: &'a str) -> impl Iterator<Item = Node<'a, 'i>> {
    node.children().filter(move |n| n.has_tag_name(name))
}
