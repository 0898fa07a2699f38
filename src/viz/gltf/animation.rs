//! The path as a glTF animation: translation and rotation keyframes of the
//! robot's root node, evenly spaced in time, interpolated linearly.

use gltf_json as json;
use json::Index;
use json::accessor::{ComponentType, Type};
use json::animation::{Interpolation, Property};
use json::validation::Checked;
use nalgebra::Vector4;

use super::ANIMATION_SECONDS;
use super::document::{Document, f32_bytes};
use crate::viz::scene::PathView;

/// Adds the animation "path" moving `node`, and puts the node at the first
/// pose so viewers that do not play animations show the start.
pub(crate) fn add_path(doc: &mut Document, node: Index<json::Node>, path: &PathView) {
    // Rotations kept on one hemisphere so linear interpolation takes the
    // short way.
    let n = path.poses.len();
    let mut times = Vec::with_capacity(n);
    let mut translations = Vec::with_capacity(n);
    let mut rotations: Vec<[f32; 4]> = Vec::with_capacity(n);
    for (i, pose) in path.poses.iter().enumerate() {
        let t = if n > 1 {
            ANIMATION_SECONDS * i as f32 / (n - 1) as f32
        } else {
            0.0
        };
        times.push(t);
        let v = pose.translation.vector.cast::<f32>();
        translations.push([v.x, v.y, v.z]);
        let q: Vector4<f64> = pose.rotation.coords;
        let mut q = q.cast::<f32>();
        q = q
            .try_normalize(1e-6)
            .unwrap_or(Vector4::new(0.0, 0.0, 0.0, 1.0));
        if let Some(prev) = rotations.last()
            && Vector4::from(*prev).dot(&q) < 0.0
        {
            q = -q;
        }
        rotations.push([q.x, q.y, q.z, q.w]);
    }
    if let (Some(t0), Some(r0)) = (translations.first(), rotations.first()) {
        let root_node = &mut doc.root.nodes[node.value()];
        root_node.translation = Some(*t0);
        root_node.rotation = Some(json::scene::UnitQuaternion(*r0));
    }

    let (tmin, tmax) = (
        times.first().copied().unwrap_or(0.0),
        times.last().copied().unwrap_or(0.0),
    );
    let time_bytes: Vec<u8> = times.iter().flat_map(|t| t.to_le_bytes()).collect();
    let input = doc.accessor(
        &time_bytes,
        None,
        n,
        ComponentType::F32,
        Type::Scalar,
        Some((vec![tmin], vec![tmax])),
        "path times",
    );
    // Both outputs are f32 arrays, one item per path pose.
    let mut output = |items: Vec<u8>, kind: Type, name: &str| {
        doc.accessor(&items, None, n, ComponentType::F32, kind, None, name)
    };
    let trans_out = output(f32_bytes(&translations), Type::Vec3, "path translations");
    let rot_out = output(f32_bytes(&rotations), Type::Vec4, "path rotations");
    let sampler = |input, output| json::animation::Sampler {
        extensions: None,
        extras: Default::default(),
        input,
        interpolation: Checked::Valid(Interpolation::Linear),
        output,
    };
    let channel = |s: u32, property| json::animation::Channel {
        sampler: Index::new(s),
        target: json::animation::Target {
            extensions: None,
            extras: Default::default(),
            node,
            path: Checked::Valid(property),
        },
        extensions: None,
        extras: Default::default(),
    };
    doc.root.push(json::Animation {
        extensions: None,
        extras: Default::default(),
        channels: vec![
            channel(0, Property::Translation),
            channel(1, Property::Rotation),
        ],
        name: Some("path".to_string()),
        samplers: vec![sampler(input, trans_out), sampler(input, rot_out)],
    });
}
