//! Binary glTF 2.0 export: the world and the part as triangle meshes, one
//! node per link, and the path as an animation of the part's root node.
//!
//! The JSON document is built with `gltf-json`; only the GLB container
//! framing is written by hand (`container`).

mod animation;
mod container;
mod document;

use std::path::Path;

use gltf_json as json;
use json::validation::USize64;
use json::{Index, Root};

use self::document::Document;
use super::VizError;
use super::scene::{Material, PathView, Scene, SceneShape};
use super::tessellate::{GLTF_DETAIL, tessellate};

/// Length of the path animation in seconds; keyframes are evenly spaced.
pub const ANIMATION_SECONDS: f32 = 6.0;
/// Name of the node that holds the world's links.
pub const WORLD_NODE: &str = "world";
/// Name of the scene's top node, which turns the planner's z-up frame into
/// glTF's y-up convention (viewers then show z up); the "world" node and the
/// robot root node are its children, so both keep world-frame coordinates.
pub const Z_UP_NODE: &str = "z_up";

fn node(name: &str) -> json::Node {
    json::Node {
        name: Some(name.to_string()),
        ..Default::default()
    }
}

/// Items grouped by a key, groups and items in order of first appearance.
fn grouped<'a, K: PartialEq, T>(items: &'a [T], key: impl Fn(&'a T) -> K) -> Vec<(K, Vec<&'a T>)> {
    let mut out: Vec<(K, Vec<&T>)> = Vec::new();
    for item in items {
        let k = key(item);
        match out.iter_mut().find(|(g, _)| *g == k) {
            Some((_, list)) => list.push(item),
            None => out.push((k, vec![item])),
        }
    }
    out
}

/// Adds one node per link under a new parent node named `parent_name`, each
/// link's mesh with one primitive per material. A link with the parent's own
/// name puts its mesh on the parent itself.
fn link_nodes(
    doc: &mut Document,
    shapes: &[SceneShape],
    robot: bool,
    parent_name: &str,
) -> Result<Index<json::Node>, VizError> {
    let mut children = Vec::new();
    let mut own_mesh = None;
    for (link, list) in grouped(shapes, |s| s.link.as_str()) {
        let mut primitives = Vec::new();
        for (material, same) in grouped(&list, |s: &&SceneShape| &s.material) {
            let mut faces = Vec::new();
            for s in same {
                faces.extend(tessellate(s, GLTF_DETAIL)?);
            }
            let material: &Material = material;
            let p = doc
                .primitive(link, &faces, material, robot)
                .map_err(|message| VizError::Gltf {
                    path: Default::default(),
                    message,
                })?;
            primitives.push(p);
        }
        let mesh = doc.root.push(json::Mesh {
            extensions: None,
            extras: Default::default(),
            name: Some(link.to_string()),
            primitives,
            weights: None,
        });
        if link == parent_name {
            own_mesh = Some(mesh);
        } else {
            let mut n = node(link);
            n.mesh = Some(mesh);
            children.push(doc.root.push(n));
        }
    }
    let mut parent = node(parent_name);
    parent.mesh = own_mesh;
    parent.children = (!children.is_empty()).then_some(children);
    Ok(doc.root.push(parent))
}

/// Builds the glTF document and its binary buffer.
fn build(scene: &Scene, path: &PathView) -> Result<(Root, Vec<u8>), VizError> {
    let mut doc = Document::new(Root {
        asset: json::Asset {
            generator: Some(format!("rrt-planner viz {}", env!("CARGO_PKG_VERSION"))),
            ..Default::default()
        },
        ..Default::default()
    });
    let world = link_nodes(&mut doc, &scene.world, false, WORLD_NODE)?;
    let robot = link_nodes(&mut doc, &scene.robot, true, &scene.robot_root)?;
    animation::add_path(&mut doc, robot, path);

    // -90 degrees about x: world z becomes glTF y, world y becomes -z.
    let h = std::f32::consts::FRAC_1_SQRT_2;
    let mut z_up = node(Z_UP_NODE);
    z_up.rotation = Some(json::scene::UnitQuaternion([-h, 0.0, 0.0, h]));
    z_up.children = Some(vec![world, robot]);
    let z_up = doc.root.push(z_up);
    let scene_ix = doc.root.push(json::Scene {
        extensions: None,
        extras: Default::default(),
        name: Some("scene".to_string()),
        nodes: vec![z_up],
    });
    doc.root.scene = Some(scene_ix);
    doc.bin.resize(doc.bin.len().next_multiple_of(4), 0);
    let len = doc.bin.len();
    doc.root.push(json::Buffer {
        byte_length: USize64::from(len),
        name: None,
        uri: None,
        extensions: None,
        extras: Default::default(),
    });
    Ok((doc.root, doc.bin))
}

/// Binary glTF 2.0 (.glb): world and robot shapes as triangle meshes, one
/// node per link (world links under a node "world", robot links under a
/// node named `scene.robot_root`, both under a z-up to y-up node "z_up"),
/// one glTF material per scene material (translucent ones blended), and one
/// animation "path" moving the robot root node along the path (translation
/// and rotation, LINEAR, keyframes evenly spaced over 6 s). The file holds
/// nothing but the scene, so the same scene gives the same bytes.
pub fn write_glb(file: &Path, scene: &Scene, path: &PathView) -> Result<(), VizError> {
    if path.poses.is_empty() {
        return Err(VizError::EmptyPath {
            path: file.to_path_buf(),
        });
    }
    let gltf_err = |message: String| VizError::Gltf {
        path: file.to_path_buf(),
        message,
    };
    let (root, bin) = build(scene, path).map_err(|e| match e {
        VizError::Gltf { message, .. } => gltf_err(message),
        other => other,
    })?;
    let doc = json::serialize::to_vec(&root).map_err(|e| gltf_err(e.to_string()))?;
    let bytes = container::glb_bytes(doc, bin).map_err(gltf_err)?;
    std::fs::write(file, bytes).map_err(|source| VizError::Io {
        path: file.to_path_buf(),
        source,
    })
}

#[cfg(test)]
mod tests;
